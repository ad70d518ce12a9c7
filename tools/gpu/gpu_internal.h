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
    /* optional (GL 4.6 or ARB_gl_spirv): NULL when the driver has no SPIR-V shaders */
    PFNGLSHADERBINARYPROC ShaderBinary;
    PFNGLSPECIALIZESHADERPROC SpecializeShader;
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

/* A uniform's location as a SPIR-V module declares it (OpName, OpDecorate Location): drivers
 * need not keep names for SPIR-V programs (Mesa does not), so lookups go through this table.
 * Up to 32 uniforms with names of up to 31 characters; others are not found by name. */
#define DV_GPU_SPIRV_UNIFORMS 32
typedef struct {
    unsigned count;
    struct {
        char name[32];
        GLint location;
    } entry[DV_GPU_SPIRV_UNIFORMS];
} dv_gpu_uniform_table;

struct dacvox_gpu_program {
    dacvox_gpu *gpu;
    GLuint id;
    int spirv; /* made from SPIR-V: uniforms by the table below */
    dv_gpu_uniform_table uniforms;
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

/* parts[0..count) one after the other into path, sizes[i] bytes each (sizes NULL: parts are
 * NUL-terminated strings, written without the NUL); a file that cannot be written whole is removed
 * again, so that no half file stays (the dumps of DACVOX_GPU_DUMP_DIR and DACVOX_GPU_SPIRV_DIR). */
void dv_gpu_write_file(const char *path, const void *const *parts, const size_t *sizes, size_t count);

/* gpu_spirv.c (DACVOX_GPU_SPIRV_DIR): 1 with DIR/KEY.spv's module in *code (malloc'd, *bytes
 * long) for these sources; 0 when there is none, after writing them to DIR/KEY.comp. */
int dv_gpu_spirv_find(const char *dir, const char *const *sources, size_t count, uint32_t **code, size_t *bytes);
/* The uniform table of a module, from its Location decorations and names. */
void dv_gpu_spirv_uniforms(dv_gpu_uniform_table *t, const uint32_t *code, size_t bytes);

#endif
