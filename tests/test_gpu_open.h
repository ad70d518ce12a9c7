/* The headless GL context of a tools/gpu test (test_gpu_dump.c, test_gpu_spirv.c): Mesa's shader
 * cache in the tests' scratch folder, the context's description printed. Header-only. */
#ifndef DACVOX_TEST_GPU_OPEN_H
#define DACVOX_TEST_GPU_OPEN_H

#include "dacvox_gpu.h"
#include "harness.h"

#include <stdio.h>

/* 1 with *gpu made; 0 when there is none, with *exit_code the test's exit status (a skip where
 * no GL 4.3 context can be made, a failure otherwise). */
static inline int tg_open(const char *test, dacvox_gpu **gpu, int *exit_code)
{
    dacvox_gpu_options go;
    dacvox_error err;
    dacvox_status st;
    char cache[4096];
    snprintf(cache, sizeof cache, "%s", tu_tmp_path("mesa_shader_cache"));
    dacvox_gpu_options_defaults(&go);
    go.shader_cache_dir = cache; /* read by dacvox_gpu_create only */
    st = dacvox_gpu_create(&go, gpu, &err);
    if (st == DACVOX_ERROR_UNSUPPORTED) {
        *exit_code = tu_skip(test, err.message);
        return 0;
    }
    CHECK_STATUS(st, DACVOX_OK);
    if (st != DACVOX_OK) {
        *exit_code = tu_finish(test);
        return 0;
    }
    printf("GPU: %s\n", dacvox_gpu_describe(*gpu));
    return 1;
}

#endif
