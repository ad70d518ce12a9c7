/* DACVOX_GPU_DUMP_DIR (tools/gpu): with it set, each program a context links is written as
 * program-N.glsl (the sources, concatenated) and program-N.bin (the driver's program binary,
 * where it gives one), N counting from 1 per context; unset, nothing is written, and a folder
 * that cannot be written to costs nothing but the files. Skips (77) when no OpenGL 4.3 context
 * can be made. */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "harness.h"

#ifdef DACVOX_NO_GPU
int main(void) { return tu_skip("test_gpu_dump", "built without tools/gpu (no EGL or OSMesa found)"); }
#else
#include "dacvox_gpu.h"
#include "test_gpu_open.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const char *const SOURCES[3] = {"#version 430\n", "layout(local_size_x = 1) in;\n",
                                       "layout(std430, binding = 0) buffer B { uint v[]; };\nvoid main() { v[0] = 7u; }\n"};

static char dump_dir[4096];

/* Compiles SOURCES once on gpu; 1 on success. */
static int make_program(dacvox_gpu *gpu)
{
    dacvox_gpu_program *p = NULL;
    dacvox_error err;
    char log[2048];
    dacvox_status st = dacvox_gpu_program_create(gpu, SOURCES, 3, &p, log, sizeof log, &err);
    CHECK_MSG(st == DACVOX_OK, "%s\n%s", err.message, log);
    dacvox_gpu_program_destroy(p);
    return st == DACVOX_OK;
}

static void *dumped(unsigned n, const char *suffix, size_t *size)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/program-%u.%s", dump_dir, n, suffix);
    return tu_read_file(path, size);
}

int main(void)
{
    dacvox_gpu *gpu = NULL;
    char want[512];
    int rc;
    size_t size = 0;
    void *text;
    snprintf(dump_dir, sizeof dump_dir, "%s", tu_tmp_path("gpu_dump"));
    mkdir(dump_dir, 0777);
    {
        /* no leftovers from an earlier run */
        unsigned n;
        char path[4200];
        for (n = 1; n <= 4; n++) {
            snprintf(path, sizeof path, "%s/program-%u.glsl", dump_dir, n);
            remove(path);
            snprintf(path, sizeof path, "%s/program-%u.bin", dump_dir, n);
            remove(path);
        }
    }
    if (!tg_open("test_gpu_dump", &gpu, &rc)) return rc;

    /* unset: nothing written */
    unsetenv("DACVOX_GPU_DUMP_DIR");
    make_program(gpu);
    text = dumped(1, "glsl", &size);
    CHECK(text == NULL);
    free(text);

    /* set: two programs, two pairs of files */
    CHECK(setenv("DACVOX_GPU_DUMP_DIR", dump_dir, 1) == 0);
    make_program(gpu);
    make_program(gpu);
    snprintf(want, sizeof want, "%s%s%s", SOURCES[0], SOURCES[1], SOURCES[2]);
    for (unsigned n = 1; n <= 2; n++) {
        void *bin;
        text = dumped(n, "glsl", &size);
        CHECK_MSG(text != NULL && size == strlen(want) && !memcmp(text, want, size), "program-%u.glsl", n);
        free(text);
        bin = dumped(n, "bin", &size);
        /* every driver this project runs on gives binaries (Mesa, NVIDIA) */
        CHECK_MSG(bin != NULL && size > 0, "program-%u.bin", n);
        free(bin);
    }
    text = dumped(3, "glsl", &size);
    CHECK(text == NULL);
    free(text);

    /* a folder that is not there: the program is still made */
    CHECK(setenv("DACVOX_GPU_DUMP_DIR", tu_tmp_path("gpu_dump/no/such/folder"), 1) == 0);
    CHECK(make_program(gpu));
    unsetenv("DACVOX_GPU_DUMP_DIR");
    dacvox_gpu_destroy(gpu);
    return tu_finish("test_gpu_dump");
}
#endif
