/* Internal helpers shared by every module: allocation, error reporting, overflow-checked
 * arithmetic, growable arrays. Not part of the public API. */
#ifndef DACVOX_UTIL_H
#define DACVOX_UTIL_H

#include "dacvox/dacvox.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__)
#  define DV_PRINTF(a, b) __attribute__((format(printf, a, b)))
#  define DV_LIKELY(x) __builtin_expect(!!(x), 1)
#  define DV_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
#  define DV_PRINTF(a, b)
#  define DV_LIKELY(x) (x)
#  define DV_UNLIKELY(x) (x)
#endif

/* ---- allocation (NULL allocator = malloc/free) ---- */
void *dv_alloc(const dacvox_allocator *a, size_t size);            /* size 0 -> 1 */
void *dv_alloc_array(const dacvox_allocator *a, size_t n, size_t elem); /* NULL on overflow too */
void *dv_calloc_array(const dacvox_allocator *a, size_t n, size_t elem);
void dv_free(const dacvox_allocator *a, void *p);
/* Grow-by-copy (the allocator has no realloc). Returns NULL and leaves p intact on failure. */
void *dv_realloc_array(const dacvox_allocator *a, void *p, size_t old_n, size_t new_n, size_t elem);
char *dv_strdup(const dacvox_allocator *a, const char *s, size_t len); /* NUL-terminates */

/* ---- errors ---- */
/* Fills *err (when non-NULL) and returns status. where may be NULL. */
dacvox_status dv_error(dacvox_error *err, dacvox_status status, const char *where, uint64_t offset,
                       const char *fmt, ...) DV_PRINTF(5, 6);

/* ---- checked arithmetic: return 0 on overflow ---- */
static inline int dv_mul_size(size_t a, size_t b, size_t *out)
{
    if (b != 0 && a > SIZE_MAX / b) return 0;
    *out = a * b;
    return 1;
}
static inline int dv_add_size(size_t a, size_t b, size_t *out)
{
    if (a > SIZE_MAX - b) return 0;
    *out = a + b;
    return 1;
}
static inline int dv_mul_u64(uint64_t a, uint64_t b, uint64_t *out)
{
    if (b != 0 && a > UINT64_MAX / b) return 0;
    *out = a * b;
    return 1;
}

/* ---- growable array of fixed-size elements ---- */
typedef struct dv_vec {
    void *data;
    size_t len, cap, elem;
    const dacvox_allocator *a;
} dv_vec;
void dv_vec_init(dv_vec *v, size_t elem, const dacvox_allocator *a);
int dv_vec_reserve(dv_vec *v, size_t cap);           /* 0 on OOM/overflow */
void *dv_vec_push(dv_vec *v);                        /* pointer to new zeroed slot, NULL on OOM */
int dv_vec_append(dv_vec *v, const void *src, size_t n); /* 0 on OOM */
void dv_vec_free(dv_vec *v);
/* Hands the buffer to the caller (may be NULL when empty) and resets v. */
void *dv_vec_take(dv_vec *v);

/* ---- little-endian loads and stores (any alignment) ---- */
static inline uint32_t dv_load_le32(const void *p)
{
    const uint8_t *b = (const uint8_t *)p;
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
}
static inline void dv_store_le32(void *p, uint32_t v)
{
    uint8_t *b = (uint8_t *)p;
    b[0] = (uint8_t)v; b[1] = (uint8_t)(v >> 8); b[2] = (uint8_t)(v >> 16); b[3] = (uint8_t)(v >> 24);
}

/* ---- bits ---- */
static inline unsigned dv_popcount32(uint32_t v)
{
#if defined(__GNUC__)
    return (unsigned)__builtin_popcount(v);
#else
    v = v - ((v >> 1) & 0x55555555u);
    v = (v & 0x33333333u) + ((v >> 2) & 0x33333333u);
    return (((v + (v >> 4)) & 0x0F0F0F0Fu) * 0x01010101u) >> 24;
#endif
}
/* Number of bits needed to write v (0 for v == 0). */
static inline unsigned dv_bit_width64(uint64_t v)
{
    unsigned n = 0;
    while (v) { n++; v >>= 1; }
    return n;
}

/* ---- CRC32C (Castagnoli), as used by the blob ---- */
uint32_t dv_crc32c(uint32_t crc, const void *data, size_t size); /* start with crc = 0 */

/* ---- whole-file I/O ---- */
/* Reads a file of at most max_size bytes into a buffer from a (free with dv_free). */
dacvox_status dv_read_file(const char *path, const dacvox_allocator *a, uint64_t max_size, void **out,
                           size_t *out_size, dacvox_error *err);
/* Writes data to path atomically: a temporary file in the same directory, flushed and fsynced,
 * then renamed over path. On failure no file is left behind and an existing path is intact. */
dacvox_status dv_write_file_atomic(const char *path, const void *data, size_t size, dacvox_error *err);

/* The same, streamed: open, write any number of times, then commit (rename) or abort (remove).
 * The temporary file is named PATH.tmp-XXXXXX (mkstemp's letters; PATH.tmp elsewhere), so a
 * stale one left by a killed process is recognisable. Nothing is allocated: the temporary name
 * lives in the struct (so a signal handler may unlink tmp_path), and path is borrowed until
 * commit or abort. A path longer than DV_ATOMIC_PATH_MAX bytes is INVALID_ARGUMENT. */
#define DV_ATOMIC_PATH_MAX 4096
typedef struct dv_atomic_file {
    void *file;                              /* FILE* */
    const char *path;                        /* the caller's, until commit or abort */
    char tmp_path[DV_ATOMIC_PATH_MAX + 16];  /* "" when no temporary file exists */
} dv_atomic_file;
dacvox_status dv_atomic_open(dv_atomic_file *f, const char *path, dacvox_error *err);
dacvox_status dv_atomic_write(dv_atomic_file *f, const void *data, size_t size, dacvox_error *err);
dacvox_status dv_atomic_commit(dv_atomic_file *f, dacvox_error *err);
void dv_atomic_abort(dv_atomic_file *f); /* safe after a failed open/commit, and twice */

#endif
