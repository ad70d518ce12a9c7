/*
 * tools/gpu: a small headless OpenGL 4.3+ compute layer for libdacvox's tests, CLI (render
 * --gpu), benchmarks and examples. Not part of the core library (which is libc only).
 *
 * How to use:
 *   1. dacvox_gpu_create()        a context: EGL on a hardware device, EGL surfaceless (Mesa),
 *                                 the default EGL display, then OSMesa (core 4.5), in that order
 *                                 unless options.platform (or $DACVOX_GPU_PLATFORM) names one.
 *   2. dacvox_gpu_program_create() a compute shader from source strings (compiled and linked by
 *                                 the driver: its log comes back on failure), e.g.
 *                                 { "#version 430\n...", dacvox_gpu_glsl_source(), "void main..." }.
 *   3. dacvox_gpu_buffer_create()  shader storage buffers (a .dacvox blob is uploaded as it is).
 *   4. dacvox_gpu_dispatch()       bind buffers to bindings 0..n-1, run, optionally timed.
 *   5. dacvox_gpu_buffer_read()    results back; then the _destroy functions (NULL is a no-op).
 *
 * Thread safety: a context is current on the thread that created it; use it and everything
 * made from it on that thread only. Errors come back as a dacvox_status with a one-line
 * message in *err (where = "gpu"): UNSUPPORTED when no platform gives a GL 4.3 context,
 * INVALID_ARGUMENT for a shader that does not compile or link (or bad arguments), LIMIT past
 * the driver's buffer or dispatch limits, OUT_OF_MEMORY, INTERNAL for other GL errors.
 */
#ifndef DACVOX_GPU_H
#define DACVOX_GPU_H

#include "dacvox/dacvox.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dacvox_gpu dacvox_gpu;
typedef struct dacvox_gpu_program dacvox_gpu_program;
typedef struct dacvox_gpu_buffer dacvox_gpu_buffer;

typedef struct dacvox_gpu_options {
    size_t struct_size;           /* sizeof(dacvox_gpu_options) */
    /* NULL or "auto": every platform in the order above; else one of "device", "surfaceless",
     * "default", "osmesa". The environment variable DACVOX_GPU_PLATFORM overrides it. */
    const char *platform;
    /* Where Mesa keeps compiled shaders (sets MESA_SHADER_CACHE_DIR before the context is
     * made; tests point it into the build tree). NULL: leave the environment alone. */
    const char *shader_cache_dir;
} dacvox_gpu_options;

void dacvox_gpu_options_defaults(dacvox_gpu_options *options);

/* options may be NULL. On failure *gpu is NULL and err says what each platform answered. */
dacvox_status dacvox_gpu_create(const dacvox_gpu_options *options, dacvox_gpu **gpu, dacvox_error *err);
void dacvox_gpu_destroy(dacvox_gpu *gpu);

/* "EGL surfaceless: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6". */
const char *dacvox_gpu_describe(const dacvox_gpu *gpu);
/* Largest shader storage block the driver accepts, in bytes. */
uint64_t dacvox_gpu_max_buffer_bytes(const dacvox_gpu *gpu);

/* glsl/dacvox.glsl, the traversal include, as built into this library (NUL-terminated). */
const char *dacvox_gpu_glsl_source(void);

/* Compiles the concatenation of count source strings as one compute shader and links it. On a
 * compile or link failure: INVALID_ARGUMENT, the driver log's first line that names an error
 * (else its first line) in err, and the whole log in log[0..log_size) when log is not NULL.
 * With the environment variable DACVOX_GPU_DUMP_DIR set, each linked program is also written
 * there as program-N.glsl (the sources) and program-N.bin (the driver's program binary; NVIDIA's
 * holds the NV_gpu_program5 assembly), N counting from 1 per context. With DACVOX_GPU_SPIRV_DIR
 * set and a context that takes SPIR-V (GL 4.6 or GL_ARB_gl_spirv; dacvox_gpu_describe says so),
 * a program whose sources have a module DIR/KEY.spv there is made from it instead, and one that
 * has none writes its sources as DIR/KEY.comp for bench/gl_spirv.sh (tools/gpu/gpu_spirv.c). */
dacvox_status dacvox_gpu_program_create(dacvox_gpu *gpu, const char *const *sources, size_t count,
                                        dacvox_gpu_program **program, char *log, size_t log_size,
                                        dacvox_error *err);
void dacvox_gpu_program_destroy(dacvox_gpu_program *program);

/* Sets a uniform of the program (INVALID_ARGUMENT if it has no active uniform of that name).
 * set_floats: a float, vec2, vec3 or vec4 (count 1..4). */
dacvox_status dacvox_gpu_set_uint(dacvox_gpu_program *program, const char *name, uint32_t value,
                                  dacvox_error *err);
dacvox_status dacvox_gpu_set_int(dacvox_gpu_program *program, const char *name, int32_t value, dacvox_error *err);
dacvox_status dacvox_gpu_set_floats(dacvox_gpu_program *program, const char *name, const float *values,
                                    unsigned count, dacvox_error *err);

/* A buffer of bytes (> 0) bytes, initialised from data (NULL: zeros). LIMIT beyond
 * dacvox_gpu_max_buffer_bytes. */
dacvox_status dacvox_gpu_buffer_create(dacvox_gpu *gpu, const void *data, size_t bytes, dacvox_gpu_buffer **buffer,
                                       dacvox_error *err);
void dacvox_gpu_buffer_destroy(dacvox_gpu_buffer *buffer);
size_t dacvox_gpu_buffer_size(const dacvox_gpu_buffer *buffer);
dacvox_status dacvox_gpu_buffer_write(dacvox_gpu_buffer *buffer, size_t offset, const void *data, size_t bytes,
                                      dacvox_error *err);
/* Waits for the work that writes it, then copies bytes from offset into out. */
dacvox_status dacvox_gpu_buffer_read(dacvox_gpu_buffer *buffer, size_t offset, void *out, size_t bytes,
                                     dacvox_error *err);

/* Binds buffers[i] to shader storage binding i (NULL entries are skipped) and dispatches
 * groups_x * groups_y * groups_z work groups. seconds (may be NULL): the GPU time of the
 * dispatch from a GL_TIME_ELAPSED query or, on Mesa's software renderers (whose timer does not
 * time compute work), the wall time from a glFinish before to one after; it waits for the work. */
dacvox_status dacvox_gpu_dispatch(dacvox_gpu_program *program, dacvox_gpu_buffer *const *buffers, size_t count,
                                  uint32_t groups_x, uint32_t groups_y, uint32_t groups_z, double *seconds,
                                  dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif
