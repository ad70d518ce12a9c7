/* Context creation: tries the platforms in order until one gives a GL 4.3 core context, loads
 * the GL entry points through it, reads the limits; plus the error helpers. */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include "gpu_internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

dacvox_status dv_gpu_error(dacvox_error *err, dacvox_status status, const char *fmt, ...)
{
    va_list ap;
    if (!err) return status;
    err->status = status;
    snprintf(err->where, sizeof err->where, "gpu");
    err->offset = DACVOX_NO_OFFSET;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return status;
}

dacvox_status dv_gpu_check(dacvox_gpu *gpu, const char *what, dacvox_error *err)
{
    GLenum e = gpu->gl.GetError(), first = e;
    while (e != GL_NO_ERROR) e = gpu->gl.GetError(); /* clear them all */
    if (first == GL_NO_ERROR) return DACVOX_OK;
    if (first == GL_OUT_OF_MEMORY) return dv_gpu_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "%s: GL out of memory", what);
    return dv_gpu_error(err, DACVOX_ERROR_INTERNAL, "%s: GL error 0x%04x", what, (unsigned)first);
}

void dacvox_gpu_options_defaults(dacvox_gpu_options *options)
{
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
}

/* Loads every entry point; 0 with the first missing name in why. */
static int load_gl(dv_gl *gl, dv_gpu_proc (*get)(const char *), char *why, size_t why_size)
{
#define LOAD(type, name)                                                        \
    do {                                                                        \
        gl->name = (type)get("gl" #name);                                       \
        if (!gl->name) {                                                        \
            snprintf(why, why_size, "no gl%s", #name);                          \
            return 0;                                                           \
        }                                                                       \
    } while (0)
    LOAD(PFNGLGETSTRINGPROC, GetString);
    LOAD(PFNGLGETINTEGERVPROC, GetIntegerv);
    LOAD(PFNGLGETINTEGER64VPROC, GetInteger64v);
    LOAD(PFNGLGETINTEGERI_VPROC, GetIntegeri_v);
    LOAD(PFNGLGETERRORPROC, GetError);
    LOAD(PFNGLCREATESHADERPROC, CreateShader);
    LOAD(PFNGLSHADERSOURCEPROC, ShaderSource);
    LOAD(PFNGLCOMPILESHADERPROC, CompileShader);
    LOAD(PFNGLGETSHADERIVPROC, GetShaderiv);
    LOAD(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog);
    LOAD(PFNGLDELETESHADERPROC, DeleteShader);
    LOAD(PFNGLCREATEPROGRAMPROC, CreateProgram);
    LOAD(PFNGLATTACHSHADERPROC, AttachShader);
    LOAD(PFNGLLINKPROGRAMPROC, LinkProgram);
    LOAD(PFNGLGETPROGRAMIVPROC, GetProgramiv);
    LOAD(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog);
    LOAD(PFNGLDELETEPROGRAMPROC, DeleteProgram);
    LOAD(PFNGLUSEPROGRAMPROC, UseProgram);
    LOAD(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation);
    LOAD(PFNGLPROGRAMUNIFORM1UIPROC, ProgramUniform1ui);
    LOAD(PFNGLPROGRAMUNIFORM1IPROC, ProgramUniform1i);
    LOAD(PFNGLPROGRAMUNIFORM1FVPROC, ProgramUniform1fv);
    LOAD(PFNGLPROGRAMUNIFORM2FVPROC, ProgramUniform2fv);
    LOAD(PFNGLPROGRAMUNIFORM3FVPROC, ProgramUniform3fv);
    LOAD(PFNGLPROGRAMUNIFORM4FVPROC, ProgramUniform4fv);
    LOAD(PFNGLGENBUFFERSPROC, GenBuffers);
    LOAD(PFNGLDELETEBUFFERSPROC, DeleteBuffers);
    LOAD(PFNGLBINDBUFFERPROC, BindBuffer);
    LOAD(PFNGLBUFFERDATAPROC, BufferData);
    LOAD(PFNGLBUFFERSUBDATAPROC, BufferSubData);
    LOAD(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData);
    LOAD(PFNGLBINDBUFFERBASEPROC, BindBufferBase);
    LOAD(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute);
    LOAD(PFNGLMEMORYBARRIERPROC, MemoryBarrier);
    LOAD(PFNGLFINISHPROC, Finish);
    LOAD(PFNGLGENQUERIESPROC, GenQueries);
    LOAD(PFNGLDELETEQUERIESPROC, DeleteQueries);
    LOAD(PFNGLBEGINQUERYPROC, BeginQuery);
    LOAD(PFNGLENDQUERYPROC, EndQuery);
    LOAD(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v);
    LOAD(PFNGLPROGRAMPARAMETERIPROC, ProgramParameteri);
    LOAD(PFNGLGETPROGRAMBINARYPROC, GetProgramBinary);
#undef LOAD
    return 1;
}

/* SPIR-V shaders (DACVOX_GPU_SPIRV_DIR) where the context is 4.6 or has GL_ARB_gl_spirv: loaders
 * hand out stubs for any name, so the extension list decides. */
static void load_spirv(dv_gl *gl, dv_gpu_proc (*get)(const char *), GLint major, GLint minor)
{
    PFNGLGETSTRINGIPROC get_string_i = (PFNGLGETSTRINGIPROC)get("glGetStringi");
    GLint n = 0, i;
    int have = major > 4 || minor >= 6; /* major >= 4 here */
    if (!have && get_string_i) {
        gl->GetIntegerv(GL_NUM_EXTENSIONS, &n);
        for (i = 0; i < n && !have; i++) {
            const char *name = (const char *)get_string_i(GL_EXTENSIONS, (GLuint)i);
            have = name && strcmp(name, "GL_ARB_gl_spirv") == 0;
        }
    }
    if (!have) return;
    gl->ShaderBinary = (PFNGLSHADERBINARYPROC)get("glShaderBinary");
    gl->SpecializeShader =
        (PFNGLSPECIALIZESHADERPROC)get(major > 4 || minor >= 6 ? "glSpecializeShader" : "glSpecializeShaderARB");
    if (!gl->ShaderBinary || !gl->SpecializeShader) gl->ShaderBinary = NULL, gl->SpecializeShader = NULL;
}

static int open_platform(dv_gpu_platform *p, const char *name, char *why, size_t why_size)
{
    memset(p, 0, sizeof *p);
#ifdef DACVOX_GPU_HAVE_EGL
    if (strcmp(name, "device") == 0 || strcmp(name, "surfaceless") == 0 || strcmp(name, "default") == 0)
        return dv_gpu_egl_open(p, name, why, why_size);
#endif
#ifdef DACVOX_GPU_HAVE_OSMESA
    if (strcmp(name, "osmesa") == 0) return dv_gpu_osmesa_open(p, why, why_size);
#endif
    snprintf(why, why_size, "not built in");
    return 0;
}

/* The context on p made current: entry points, version 4.3+, limits. */
static int finish_context(dacvox_gpu *gpu, char *why, size_t why_size)
{
    dv_gl *gl = &gpu->gl;
    GLint major = 0, minor = 0, v = 0;
    GLint64 size = 0;
    unsigned i;
    const char *renderer, *spirv_dir;
    if (!load_gl(gl, gpu->platform.get_proc, why, why_size)) return 0;
    gl->GetIntegerv(GL_MAJOR_VERSION, &major);
    gl->GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major < 4 || (major == 4 && minor < 3)) {
        snprintf(why, why_size, "OpenGL %d.%d, compute shaders need 4.3", (int)major, (int)minor);
        return 0;
    }
    load_spirv(gl, gpu->platform.get_proc, major, minor);
    gl->GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &size);
    gpu->max_buffer_bytes = size > 0 ? (uint64_t)size : 0;
    for (i = 0; i < 3; i++) {
        gl->GetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, i, &v);
        gpu->max_groups[i] = v > 0 ? (uint32_t)v : 0;
    }
    renderer = (const char *)gl->GetString(GL_RENDERER);
    if (!renderer) renderer = "?";
    gpu->software_timer = strstr(renderer, "llvmpipe") || strstr(renderer, "softpipe") || strstr(renderer, "swrast");
    snprintf(gpu->description, sizeof gpu->description, "%s: %s, %s", gpu->platform.name, renderer,
             (const char *)gl->GetString(GL_VERSION));
    spirv_dir = getenv("DACVOX_GPU_SPIRV_DIR");
    if (spirv_dir && spirv_dir[0]) {
        size_t used = strlen(gpu->description);
        snprintf(gpu->description + used, sizeof gpu->description - used, ", %s",
                 gl->SpecializeShader ? "programs from SPIR-V where DACVOX_GPU_SPIRV_DIR has them"
                                      : "no SPIR-V shaders: DACVOX_GPU_SPIRV_DIR ignored");
    }
    return dv_gpu_check(gpu, "context", NULL) == DACVOX_OK;
}

dacvox_status dacvox_gpu_create(const dacvox_gpu_options *options, dacvox_gpu **out, dacvox_error *err)
{
    static const char *const order[] = {"device", "surfaceless", "default", "osmesa"};
    const char *want = NULL, *env = getenv("DACVOX_GPU_PLATFORM");
    char tried[256] = "", why[128];
    dacvox_gpu *gpu;
    size_t i;

    if (out) *out = NULL;
    if (!out) return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "NULL output");
    if (options && options->struct_size < sizeof *options)
        return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options.struct_size %lu, expected %lu",
                            (unsigned long)options->struct_size, (unsigned long)sizeof *options);
    if (options) want = options->platform;
    if (env && *env) want = env;
    if (want && strcmp(want, "auto") == 0) want = NULL;
    if (want) {
        for (i = 0; i < 4 && strcmp(want, order[i]) != 0; i++) {}
        if (i == 4)
            return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT,
                                "unknown platform \"%.40s\" (auto, device, surfaceless, default, osmesa)", want);
    }
    if (options && options->shader_cache_dir && setenv("MESA_SHADER_CACHE_DIR", options->shader_cache_dir, 1) != 0)
        return dv_gpu_error(err, DACVOX_ERROR_IO, "cannot set MESA_SHADER_CACHE_DIR");
    gpu = (dacvox_gpu *)calloc(1, sizeof *gpu);
    if (!gpu) return dv_gpu_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "out of memory");
    for (i = 0; i < 4; i++) {
        size_t used = strlen(tried);
        if (want && strcmp(want, order[i]) != 0) continue;
        if (open_platform(&gpu->platform, order[i], why, sizeof why)) {
            if (finish_context(gpu, why, sizeof why)) {
                *out = gpu;
                return DACVOX_OK;
            }
            gpu->platform.close(&gpu->platform);
        }
        snprintf(tried + used, sizeof tried - used, "%s%s: %s", used ? "; " : "", order[i], why);
    }
    free(gpu);
    return dv_gpu_error(err, DACVOX_ERROR_UNSUPPORTED, "no OpenGL 4.3 compute context (%s)", tried);
}

void dacvox_gpu_destroy(dacvox_gpu *gpu)
{
    if (!gpu) return;
    gpu->platform.close(&gpu->platform);
    free(gpu);
}

const char *dacvox_gpu_describe(const dacvox_gpu *gpu) { return gpu ? gpu->description : ""; }

uint64_t dacvox_gpu_max_buffer_bytes(const dacvox_gpu *gpu) { return gpu ? gpu->max_buffer_bytes : 0; }
