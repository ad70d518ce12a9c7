/* Minimal test harness shared by the test executables: CHECK macros, a counting/failing
 * allocator, file helpers and a deterministic RNG. */
#ifndef DACVOX_TEST_HARNESS_H
#define DACVOX_TEST_HARNESS_H

#include "dacvox/dacvox.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

extern int tu_failures;

#define CHECK(cond)                                                                      \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);     \
            tu_failures++;                                                               \
        }                                                                                \
    } while (0)

#define CHECK_MSG(cond, ...)                                                             \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, #cond);     \
            fprintf(stderr, __VA_ARGS__);                                                \
            fputc('\n', stderr);                                                         \
            tu_failures++;                                                               \
        }                                                                                \
    } while (0)

#define CHECK_STATUS(expr, expected)                                                     \
    do {                                                                                 \
        dacvox_status tu_s_ = (expr);                                                    \
        if (tu_s_ != (expected)) {                                                       \
            fprintf(stderr, "%s:%d: %s returned %s, expected %s\n", __FILE__, __LINE__,  \
                    #expr, dacvox_status_string(tu_s_), dacvox_status_string(expected)); \
            tu_failures++;                                                               \
        }                                                                                \
    } while (0)

/* Prints a summary line and returns the process exit code (0 pass, 1 fail). */
int tu_finish(const char *name);
/* Prints why and returns 77 (CTest's skip code for these tests). */
int tu_skip(const char *name, const char *why);

/* Allocator that counts live blocks and can fail the Nth allocation (1-based; 0 = never). */
typedef struct tu_alloc {
    dacvox_allocator a;
    uint64_t calls;      /* allocations attempted */
    uint64_t fail_at;    /* fail the allocation with this call number */
    int64_t live;        /* allocations not yet freed */
} tu_alloc;
void tu_alloc_init(tu_alloc *t, uint64_t fail_at);

/* Allocator that tracks live and peak bytes (each block carries its size in a header). */
typedef struct tu_peak_alloc {
    dacvox_allocator a;
    uint64_t live, peak; /* bytes */
    int64_t blocks;      /* allocations not yet freed */
} tu_peak_alloc;
void tu_peak_alloc_init(tu_peak_alloc *p);

/* Builds a DAG of voxels with default options but leaf_side and geometry_only; a failure is
 * a failed check (and NULL). */
dacvox_dag *tu_build_dag(const dacvox_voxel *v, size_t n, uint32_t leaf_side, int geometry_only);

/* Deterministic xorshift64* RNG. */
typedef struct tu_rng { uint64_t s; } tu_rng;
void tu_rng_seed(tu_rng *r, uint64_t seed);
uint64_t tu_rng_next(tu_rng *r);
uint32_t tu_rng_below(tu_rng *r, uint32_t n); /* uniform in [0, n) for n > 0 */

/* Reads a whole file; returns NULL if absent (caller frees with free()). */
void *tu_read_file(const char *path, size_t *size);
int tu_write_file(const char *path, const void *data, size_t size);
/* DACVOX_CORPUS_DIR if it exists and holds MANIFEST.tsv, else NULL. */
const char *tu_corpus_dir(void);
/* Path in the per-build temporary directory (static buffer, overwritten each call). */
const char *tu_tmp_path(const char *name);

#endif
