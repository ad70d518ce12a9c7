/* The platforms of tools/gpu that make an OpenGL context current: EGL (gpu_egl.c) and OSMesa
 * (gpu_osmesa.c). Kept apart from the GL declarations: osmesa.h brings GL/gl.h, which cannot
 * meet GL/glcorearb.h in one file. */
#ifndef DACVOX_GPU_PLATFORM_H
#define DACVOX_GPU_PLATFORM_H

#include "dacvox_gpu.h"

typedef void (*dv_gpu_proc)(void);

/* A context made current by one platform. */
typedef struct dv_gpu_platform {
    char name[48];                          /* "EGL surfaceless", ... */
    dv_gpu_proc (*get_proc)(const char *name);
    void (*close)(struct dv_gpu_platform *p); /* releases the context and the display */
    void *state;
} dv_gpu_platform;

/* Each opens its platform and makes a GL 4.3+ core context current, or returns 0 and writes
 * a one-line reason into why. which (EGL): "device", "surfaceless" or "default". */
int dv_gpu_egl_open(dv_gpu_platform *p, const char *which, char *why, size_t why_size);
int dv_gpu_osmesa_open(dv_gpu_platform *p, char *why, size_t why_size);

#endif
