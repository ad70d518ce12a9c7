/* Compute programs, uniforms, shader storage buffers and timed dispatches. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "gpu_internal.h"
#include "gpu_log.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The shader's or program's info log into log (if any), its error line into err. */
static dacvox_status build_failure(dacvox_gpu *gpu, GLuint id, int is_program, const char *what, char *log,
                                   size_t log_size, dacvox_error *err)
{
    char line[200];
    GLint len = 0;
    char *text;
    dv_gl *gl = &gpu->gl;
    if (is_program) gl->GetProgramiv(id, GL_INFO_LOG_LENGTH, &len);
    else gl->GetShaderiv(id, GL_INFO_LOG_LENGTH, &len);
    text = (char *)calloc((size_t)(len > 0 ? len : 0) + 1, 1);
    if (text && len > 0) {
        if (is_program) gl->GetProgramInfoLog(id, len, NULL, text);
        else gl->GetShaderInfoLog(id, len, NULL, text);
    }
    dv_gpu_error_line(text ? text : "", line, sizeof line);
    if (log && log_size) {
        size_t n = text ? strlen(text) : 0;
        if (n >= log_size) n = log_size - 1;
        if (n) memcpy(log, text, n);
        log[n] = '\0';
    }
    free(text);
    return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "%s failed: %s", what, line[0] ? line : "(no log)");
}

void dv_gpu_write_file(const char *path, const void *const *parts, const size_t *sizes, size_t count)
{
    FILE *f = fopen(path, "wb");
    size_t i;
    int ok = 1;
    if (!f) return;
    for (i = 0; i < count && ok; i++) {
        size_t n = sizes ? sizes[i] : strlen((const char *)parts[i]);
        ok = fwrite(parts[i], 1, n, f) == n;
    }
    if (fclose(f) != 0 || !ok) remove(path);
}

/* DIR/program-N.SUFFIX holding parts[0..count) one after the other (sizes as for dv_gpu_write_file). */
static void dump_file(const char *dir, unsigned n, const char *suffix, const void *const *parts, const size_t *sizes,
                      size_t count)
{
    char path[4096];
    if ((size_t)snprintf(path, sizeof path, "%s/program-%u.%s", dir, n, suffix) >= sizeof path) return;
    dv_gpu_write_file(path, parts, sizes, count);
}

/* With DACVOX_GPU_DUMP_DIR set (a developer's switch, like DACVOX_GPU_PLATFORM), every program a
 * context links is written to that folder as program-N.glsl (its sources, concatenated) and
 * program-N.bin (glGetProgramBinary's answer: NVIDIA's holds the NV_gpu_program5 assembly), N
 * counting from 1 per context: what a driver made of a shader, to read beside another build's
 * (docs/PERFORMANCE.md). Files that cannot be written are skipped; the program is made anyway. */
static void dump_program(dacvox_gpu *gpu, const char *dir, GLuint prog, const char *const *sources, size_t count)
{
    dv_gl *gl = &gpu->gl;
    GLint len = 0;
    gpu->programs_dumped++;
    dump_file(dir, gpu->programs_dumped, "glsl", (const void *const *)sources, NULL, count);
    gl->GetProgramiv(prog, GL_PROGRAM_BINARY_LENGTH, &len);
    if (len > 0) {
        void *bin = malloc((size_t)len);
        GLsizei got = 0;
        GLenum format = 0;
        if (bin) {
            gl->GetProgramBinary(prog, len, &got, &format, bin);
            if (got > 0) {
                const void *part = bin;
                size_t size = (size_t)got;
                dump_file(dir, gpu->programs_dumped, "bin", &part, &size, 1);
            }
            free(bin);
        }
    }
    (void)gl->GetError(); /* a driver without binaries: nothing to keep */
}

dacvox_status dacvox_gpu_program_create(dacvox_gpu *gpu, const char *const *sources, size_t count,
                                        dacvox_gpu_program **program, char *log, size_t log_size,
                                        dacvox_error *err)
{
    dv_gl *gl;
    GLuint shader, prog;
    GLint ok = 0;
    dacvox_status st;
    dacvox_gpu_program *p;
    const char *dump_dir = getenv("DACVOX_GPU_DUMP_DIR"), *spirv_dir = getenv("DACVOX_GPU_SPIRV_DIR");
    uint32_t *spirv = NULL;
    size_t spirv_bytes = 0;
    dv_gpu_uniform_table uniforms; /* a SPIR-V module's (its uniforms have no names in GL) */
    int from_spirv = 0;
    if (program) *program = NULL;
    if (dump_dir && !dump_dir[0]) dump_dir = NULL;
    if (log && log_size) log[0] = '\0';
    if (!gpu || !sources || !count || !program || count > 64)
        return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "bad program arguments");
    gl = &gpu->gl;
    uniforms.count = 0;
    if (spirv_dir && spirv_dir[0] && gl->SpecializeShader)
        dv_gpu_spirv_find(spirv_dir, sources, count, &spirv, &spirv_bytes);
    shader = gl->CreateShader(GL_COMPUTE_SHADER);
    if (!shader) {
        free(spirv);
        return dv_gpu_error(err, DACVOX_ERROR_INTERNAL, "glCreateShader failed");
    }
    if (spirv) {
        dv_gpu_spirv_uniforms(&uniforms, spirv, spirv_bytes);
        gl->ShaderBinary(1, &shader, GL_SHADER_BINARY_FORMAT_SPIR_V, spirv, (GLsizei)spirv_bytes);
        gl->SpecializeShader(shader, "main", 0, NULL, NULL);
        free(spirv); /* the driver has its copy */
        from_spirv = 1;
    } else {
        gl->ShaderSource(shader, (GLsizei)count, (const GLchar *const *)sources, NULL);
        gl->CompileShader(shader);
    }
    gl->GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        int i;
        st = build_failure(gpu, shader, 0, "compute shader compile", log, log_size, err);
        gl->DeleteShader(shader);
        /* a module the driver refused also raises GL errors: not the next call's */
        for (i = 0; i < 8 && gl->GetError() != GL_NO_ERROR; i++) {}
        return st;
    }
    prog = gl->CreateProgram();
    gl->AttachShader(prog, shader);
    if (dump_dir) gl->ProgramParameteri(prog, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
    gl->LinkProgram(prog);
    gl->DeleteShader(shader); /* stays alive while attached */
    gl->GetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        st = build_failure(gpu, prog, 1, "program link", log, log_size, err);
        gl->DeleteProgram(prog);
        return st;
    }
    p = (dacvox_gpu_program *)calloc(1, sizeof *p);
    if (!p) {
        gl->DeleteProgram(prog);
        return dv_gpu_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "out of memory");
    }
    p->gpu = gpu;
    p->id = prog;
    p->spirv = from_spirv;
    p->uniforms = uniforms;
    *program = p;
    if (dump_dir) dump_program(gpu, dump_dir, prog, sources, count);
    return dv_gpu_check(gpu, "program", err);
}

void dacvox_gpu_program_destroy(dacvox_gpu_program *program)
{
    if (!program) return;
    program->gpu->gl.DeleteProgram(program->id);
    free(program);
}

static dacvox_status location(dacvox_gpu_program *program, const char *name, GLint *loc, dacvox_error *err)
{
    if (!program || !name) return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "NULL argument");
    if (program->spirv) {
        unsigned i;
        *loc = -1;
        for (i = 0; i < program->uniforms.count && *loc < 0; i++)
            if (strcmp(program->uniforms.entry[i].name, name) == 0) *loc = program->uniforms.entry[i].location;
    } else {
        *loc = program->gpu->gl.GetUniformLocation(program->id, name);
    }
    if (*loc < 0) return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "no active uniform \"%.64s\"", name);
    return DACVOX_OK;
}

dacvox_status dacvox_gpu_set_uint(dacvox_gpu_program *program, const char *name, uint32_t value, dacvox_error *err)
{
    GLint loc = -1;
    dacvox_status st = location(program, name, &loc, err);
    if (st != DACVOX_OK) return st;
    program->gpu->gl.ProgramUniform1ui(program->id, loc, value);
    return dv_gpu_check(program->gpu, name, err);
}

dacvox_status dacvox_gpu_set_int(dacvox_gpu_program *program, const char *name, int32_t value, dacvox_error *err)
{
    GLint loc = -1;
    dacvox_status st = location(program, name, &loc, err);
    if (st != DACVOX_OK) return st;
    program->gpu->gl.ProgramUniform1i(program->id, loc, value);
    return dv_gpu_check(program->gpu, name, err);
}

dacvox_status dacvox_gpu_set_floats(dacvox_gpu_program *program, const char *name, const float *values,
                                    unsigned count, dacvox_error *err)
{
    GLint loc = -1;
    dv_gl *gl;
    dacvox_status st;
    if (!values || count < 1 || count > 4) return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "1 to 4 floats");
    if ((st = location(program, name, &loc, err)) != DACVOX_OK) return st;
    gl = &program->gpu->gl;
    if (count == 1) gl->ProgramUniform1fv(program->id, loc, 1, values);
    else if (count == 2) gl->ProgramUniform2fv(program->id, loc, 1, values);
    else if (count == 3) gl->ProgramUniform3fv(program->id, loc, 1, values);
    else gl->ProgramUniform4fv(program->id, loc, 1, values);
    return dv_gpu_check(program->gpu, name, err);
}

dacvox_status dacvox_gpu_buffer_create(dacvox_gpu *gpu, const void *data, size_t bytes, dacvox_gpu_buffer **buffer,
                                       dacvox_error *err)
{
    dacvox_gpu_buffer *b;
    dv_gl *gl;
    dacvox_status st;
    void *zeros = NULL;
    if (buffer) *buffer = NULL;
    if (!gpu || !buffer || bytes == 0) return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "bad buffer arguments");
    if ((uint64_t)bytes > gpu->max_buffer_bytes)
        return dv_gpu_error(err, DACVOX_ERROR_LIMIT, "%llu bytes: the driver's storage blocks hold at most %llu",
                            (unsigned long long)bytes, (unsigned long long)gpu->max_buffer_bytes);
    if (!data && !(data = zeros = calloc(bytes, 1))) return dv_gpu_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "out of memory");
    b = (dacvox_gpu_buffer *)calloc(1, sizeof *b);
    if (!b) {
        free(zeros);
        return dv_gpu_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "out of memory");
    }
    gl = &gpu->gl;
    b->gpu = gpu;
    b->bytes = bytes;
    gl->GenBuffers(1, &b->id);
    gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, b->id);
    /* a buffer made from data is the scene, a palette or rays: written once, read by shaders;
     * one made empty is an output, read back */
    gl->BufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)bytes, data, zeros ? GL_DYNAMIC_READ : GL_STATIC_DRAW);
    gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    free(zeros);
    if ((st = dv_gpu_check(gpu, "buffer", err)) != DACVOX_OK) {
        dacvox_gpu_buffer_destroy(b);
        return st;
    }
    *buffer = b;
    return DACVOX_OK;
}

void dacvox_gpu_buffer_destroy(dacvox_gpu_buffer *buffer)
{
    if (!buffer) return;
    buffer->gpu->gl.DeleteBuffers(1, &buffer->id);
    free(buffer);
}

size_t dacvox_gpu_buffer_size(const dacvox_gpu_buffer *buffer) { return buffer ? buffer->bytes : 0; }

static dacvox_status check_range(const dacvox_gpu_buffer *b, size_t offset, const void *p, size_t bytes,
                                 dacvox_error *err)
{
    if (!b || (bytes && !p) || offset > b->bytes || bytes > b->bytes - offset)
        return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "bad buffer range");
    return DACVOX_OK;
}

dacvox_status dacvox_gpu_buffer_write(dacvox_gpu_buffer *buffer, size_t offset, const void *data, size_t bytes,
                                      dacvox_error *err)
{
    dacvox_status st = check_range(buffer, offset, data, bytes, err);
    dv_gl *gl;
    if (st != DACVOX_OK || bytes == 0) return st;
    gl = &buffer->gpu->gl;
    gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer->id);
    gl->BufferSubData(GL_SHADER_STORAGE_BUFFER, (GLintptr)offset, (GLsizeiptr)bytes, data);
    gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return dv_gpu_check(buffer->gpu, "buffer write", err);
}

dacvox_status dacvox_gpu_buffer_read(dacvox_gpu_buffer *buffer, size_t offset, void *out, size_t bytes,
                                     dacvox_error *err)
{
    dacvox_status st = check_range(buffer, offset, out, bytes, err);
    dv_gl *gl;
    if (st != DACVOX_OK || bytes == 0) return st;
    gl = &buffer->gpu->gl;
    gl->MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer->id);
    gl->GetBufferSubData(GL_SHADER_STORAGE_BUFFER, (GLintptr)offset, (GLsizeiptr)bytes, out);
    gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return dv_gpu_check(buffer->gpu, "buffer read", err);
}

dacvox_status dacvox_gpu_dispatch(dacvox_gpu_program *program, dacvox_gpu_buffer *const *buffers, size_t count,
                                  uint32_t groups_x, uint32_t groups_y, uint32_t groups_z, double *seconds,
                                  dacvox_error *err)
{
    dacvox_gpu *gpu;
    dv_gl *gl;
    GLuint query = 0;
    double wall = 0.0;
    size_t i;
    if (!program || (count && !buffers))
        return dv_gpu_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "NULL argument");
    gpu = program->gpu;
    gl = &gpu->gl;
    if (groups_x > gpu->max_groups[0] || groups_y > gpu->max_groups[1] || groups_z > gpu->max_groups[2])
        return dv_gpu_error(err, DACVOX_ERROR_LIMIT, "%lu x %lu x %lu work groups: the driver allows %lu x %lu x %lu",
                            (unsigned long)groups_x, (unsigned long)groups_y, (unsigned long)groups_z,
                            (unsigned long)gpu->max_groups[0], (unsigned long)gpu->max_groups[1],
                            (unsigned long)gpu->max_groups[2]);
    gl->UseProgram(program->id);
    for (i = 0; i < count; i++)
        if (buffers[i]) gl->BindBufferBase(GL_SHADER_STORAGE_BUFFER, (GLuint)i, buffers[i]->id);
    if (seconds) {
        gl->Finish(); /* earlier work stays out of the wall time */
        wall = wall_seconds();
        gl->GenQueries(1, &query);
        gl->BeginQuery(GL_TIME_ELAPSED, query);
    }
    gl->DispatchCompute(groups_x, groups_y, groups_z);
    gl->MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    if (seconds) {
        GLuint64 ns = 0;
        gl->EndQuery(GL_TIME_ELAPSED);
        gl->Finish();
        wall = wall_seconds() - wall;
        gl->GetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
        gl->DeleteQueries(1, &query);
        /* Mesa's software renderers do not time compute work (llvmpipe answers 1 ns) */
        *seconds = gpu->software_timer ? wall : (double)ns * 1e-9;
    }
    gl->UseProgram(0);
    return dv_gpu_check(gpu, "dispatch", err);
}
