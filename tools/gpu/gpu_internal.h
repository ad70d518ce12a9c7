/* Internals of tools/gpu: the GL entry points, the objects, the error helpers. */
#ifndef DACVOX_GPU_INTERNAL_H
#define DACVOX_GPU_INTERNAL_H

#include "gpu_platform.h"

#include <GL/glcorearb.h>

/* The GL entry points the library uses (GL 4.3 core). */
typedef struct dv_gl {
    PFNGLGETSTRINGPROC GetString;
    PFNGLGETINTEGERVPROC GetIntegerv;
    PFNGLGETINTEGER64VPROC GetInteger64v;
    PFNGLGETINTEGERI_VPROC GetIntegeri_v;
    PFNGLGETERRORPROC GetError;
    PFNGLCREATESHADERPROC CreateShader;
    PFNGLSHADERSOURCEPROC ShaderSource;
    PFNGLCOMPILESHADERPROC CompileShader;
    PFNGLGETSHADERIVPROC GetShaderiv;
    PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog;
    PFNGLDELETESHADERPROC DeleteShader;
    PFNGLCREATEPROGRAMPROC CreateProgram;
    PFNGLATTACHSHADERPROC AttachShader;
    PFNGLLINKPROGRAMPROC LinkProgram;
    PFNGLGETPROGRAMIVPROC GetProgramiv;
    PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog;
    PFNGLDELETEPROGRAMPROC DeleteProgram;
    PFNGLUSEPROGRAMPROC UseProgram;
    PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
    PFNGLPROGRAMUNIFORM1UIPROC ProgramUniform1ui;
    PFNGLPROGRAMUNIFORM1IPROC ProgramUniform1i;
    PFNGLPROGRAMUNIFORM1FVPROC ProgramUniform1fv;
    PFNGLPROGRAMUNIFORM2FVPROC ProgramUniform2fv;
    PFNGLPROGRAMUNIFORM3FVPROC ProgramUniform3fv;
    PFNGLPROGRAMUNIFORM4FVPROC ProgramUniform4fv;
    PFNGLGENBUFFERSPROC GenBuffers;
    PFNGLDELETEBUFFERSPROC DeleteBuffers;
    PFNGLBINDBUFFERPROC BindBuffer;
    PFNGLBUFFERDATAPROC BufferData;
    PFNGLBUFFERSUBDATAPROC BufferSubData;
    PFNGLGETBUFFERSUBDATAPROC GetBufferSubData;
    PFNGLBINDBUFFERBASEPROC BindBufferBase;
    PFNGLDISPATCHCOMPUTEPROC DispatchCompute;
    PFNGLMEMORYBARRIERPROC MemoryBarrier;
    PFNGLFINISHPROC Finish;
    PFNGLGENQUERIESPROC GenQueries;
    PFNGLDELETEQUERIESPROC DeleteQueries;
    PFNGLBEGINQUERYPROC BeginQuery;
    PFNGLENDQUERYPROC EndQuery;
    PFNGLGETQUERYOBJECTUI64VPROC GetQueryObjectui64v;
    PFNGLPROGRAMPARAMETERIPROC ProgramParameteri;
    PFNGLGETPROGRAMBINARYPROC GetProgramBinary;
} dv_gl;

struct dacvox_gpu {
    dv_gpu_platform platform;
    dv_gl gl;
    char description[256];
    uint64_t max_buffer_bytes;
    uint32_t max_groups[3];
    int software_timer; /* a software renderer, whose timer queries do not time compute work */
    unsigned programs_dumped; /* DACVOX_GPU_DUMP_DIR: programs written so far */
};

struct dacvox_gpu_program {
    dacvox_gpu *gpu;
    GLuint id;
};

struct dacvox_gpu_buffer {
    dacvox_gpu *gpu;
    GLuint id;
    size_t bytes;
};

/* Fills *err (when not NULL) with where = "gpu" and returns status. */
dacvox_status dv_gpu_error(dacvox_error *err, dacvox_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* The pending GL error as a status (OUT_OF_MEMORY or INTERNAL), with what failed. */
dacvox_status dv_gpu_check(dacvox_gpu *gpu, const char *what, dacvox_error *err);

#endif
