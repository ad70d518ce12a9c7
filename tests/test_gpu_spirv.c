/* DACVOX_GPU_SPIRV_DIR (tools/gpu/gpu_spirv.c): a program without a module in the folder is
 * compiled from GLSL and its sources are written there as KEY.comp; bench/gl_spirv.sh turns
 * that into KEY.spv; the next program of the same sources is made from it, its uniforms set by
 * name and its results the GLSL program's. A KEY.spv that is not SPIR-V is ignored, a broken
 * module is a compile error, not a crash. Skips (77) without an OpenGL 4.3 context; the SPIR-V
 * half skips without glslangValidator or a context that takes SPIR-V. */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "harness.h"

#ifdef DACVOX_NO_GPU
int main(void) { return tu_skip("test_gpu_spirv", "built without tools/gpu (no EGL or OSMesa found)"); }
#else
#include "dacvox_gpu.h"
#include "test_gpu_open.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* v[i] = u_base + i * u_step + u_scale.y, for 64 invocations */
static const char *const SOURCES[3] = {
    "#version 430\nlayout(local_size_x = 64) in;\n",
    "layout(std430, binding = 0) buffer B { uint v[]; };\n"
    "uniform uint u_base;\nuniform vec3 u_scale;\nuniform uint u_step;\n",
    "void main() { uint i = gl_GlobalInvocationID.x; v[i] = u_base + i * u_step + uint(u_scale.y); }\n"};

static char dir[4096];

/* The folder's files ending in suffix: how many, and the last one's path in path. */
static unsigned files_ending(const char *suffix, char *path, size_t size)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    unsigned n = 0;
    size_t ls = strlen(suffix);
    if (!d) return 0;
    while ((e = readdir(d)) != NULL) {
        size_t l = strlen(e->d_name);
        if (l > ls && strcmp(e->d_name + l - ls, suffix) == 0) {
            n++;
            if (path) snprintf(path, size, "%s/%s", dir, e->d_name);
        }
    }
    closedir(d);
    return n;
}

static void empty_dir(void)
{
    char path[4200];
    while (files_ending(".comp", path, sizeof path)) remove(path);
    while (files_ending(".spv", path, sizeof path)) remove(path);
}

/* Makes the program, runs it, checks v; returns the status of the program's creation. */
static dacvox_status run_program(dacvox_gpu *gpu, const char *what)
{
    dacvox_gpu_program *p = NULL;
    dacvox_gpu_buffer *b = NULL;
    dacvox_error err;
    char log[2048];
    uint32_t v[64];
    const float scale[3] = {1.0f, 5.0f, 9.0f};
    unsigned i, bad = 0;
    dacvox_status st = dacvox_gpu_program_create(gpu, SOURCES, 3, &p, log, sizeof log, &err);
    if (st != DACVOX_OK) return st;
    CHECK_STATUS(dacvox_gpu_set_uint(p, "u_base", 1000u, &err), DACVOX_OK);
    CHECK_STATUS(dacvox_gpu_set_uint(p, "u_step", 3u, &err), DACVOX_OK);
    CHECK_STATUS(dacvox_gpu_set_floats(p, "u_scale", scale, 3, &err), DACVOX_OK);
    CHECK_STATUS(dacvox_gpu_set_uint(p, "u_missing", 1u, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_gpu_buffer_create(gpu, NULL, sizeof v, &b, &err), DACVOX_OK);
    CHECK_STATUS(dacvox_gpu_dispatch(p, &b, 1, 1, 1, 1, NULL, &err), DACVOX_OK);
    CHECK_STATUS(dacvox_gpu_buffer_read(b, 0, v, sizeof v, &err), DACVOX_OK);
    for (i = 0; i < 64; i++) bad += v[i] != 1000u + 3u * i + 5u;
    CHECK_MSG(bad == 0, "%s: %u of 64 values wrong (v[1] = %u)", what, bad, v[1]);
    dacvox_gpu_buffer_destroy(b);
    dacvox_gpu_program_destroy(p);
    return DACVOX_OK;
}

static void write_file(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f) return;
    CHECK(fwrite(data, 1, size, f) == size);
    fclose(f);
}

int main(void)
{
    dacvox_gpu *gpu = NULL;
    char comp[4200], spv[4200], cmd[9000], want[1024];
    int rc;
    size_t size = 0;
    void *text;
    snprintf(dir, sizeof dir, "%s", tu_tmp_path("gpu_spirv"));
    mkdir(dir, 0777);
    empty_dir();
    CHECK(setenv("DACVOX_GPU_SPIRV_DIR", dir, 1) == 0);
    if (!tg_open("test_gpu_spirv", &gpu, &rc)) return rc;
    if (!strstr(dacvox_gpu_describe(gpu), "programs from SPIR-V")) {
        dacvox_gpu_destroy(gpu);
        return tu_skip("test_gpu_spirv", "the context takes no SPIR-V shaders");
    }

    /* no module: GLSL, and the sources written once */
    CHECK_STATUS(run_program(gpu, "GLSL"), DACVOX_OK);
    CHECK_STATUS(run_program(gpu, "GLSL again"), DACVOX_OK);
    CHECK(files_ending(".comp", comp, sizeof comp) == 1);
    snprintf(want, sizeof want, "%s%s%s", SOURCES[0], SOURCES[1], SOURCES[2]);
    text = tu_read_file(comp, &size);
    CHECK(text != NULL && size == strlen(want) && !memcmp(text, want, size));
    free(text);

    if (system("glslangValidator --version >/dev/null 2>&1") != 0) {
        dacvox_gpu_destroy(gpu);
        return tu_skip("test_gpu_spirv", "no glslangValidator for the SPIR-V half");
    }
    snprintf(cmd, sizeof cmd, "bash '%s/bench/gl_spirv.sh' '%s'", DACVOX_SOURCE_DIR, dir);
    CHECK(system(cmd) == 0);
    CHECK(files_ending(".spv", spv, sizeof spv) == 1);
    CHECK(strlen(spv) == strlen(comp) - 1 && strncmp(spv, comp, strlen(comp) - 4) == 0);

    /* the module: the same results, uniforms found by name */
    CHECK_STATUS(run_program(gpu, "SPIR-V"), DACVOX_OK);
    CHECK(files_ending(".comp", NULL, 0) == 1);

    /* a module the driver refuses (SPIR-V's magic, then nothing sane): a compile error */
    {
        uint32_t junk[8] = {0x07230203u, 0x00010000u, 0u, 100u, 0u, 0xFFFFFFFFu, 0u, 0u};
        text = tu_read_file(spv, &size);
        write_file(spv, junk, sizeof junk);
        CHECK_STATUS(run_program(gpu, "broken module"), DACVOX_ERROR_INVALID_ARGUMENT);
        /* not SPIR-V at all: ignored, the GLSL program is made */
        write_file(spv, "not a module, not a module", 24);
        CHECK_STATUS(run_program(gpu, "GLSL beside a file that is not SPIR-V"), DACVOX_OK);
        if (text) write_file(spv, text, size);
        free(text);
        CHECK_STATUS(run_program(gpu, "SPIR-V once more"), DACVOX_OK);
    }
    unsetenv("DACVOX_GPU_SPIRV_DIR");
    dacvox_gpu_destroy(gpu);
    return tu_finish("test_gpu_spirv");
}
#endif
