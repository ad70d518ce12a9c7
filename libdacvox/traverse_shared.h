/* The C99 side of the shared traversal source: defines the bridge glsl/dacvox.glsl expects in C
 * (the buffer accessors, the vector structs, the level table), includes it, and defines the
 * array loops under the names the including file chose. Included once per instantiation:
 *
 *   #define DVT_PREFIX dv_trace_blob   (names: DVT_PREFIX##_first, _any, _lookup)
 *   #define DVT_COUNT 1                (optional: count reads and steps in the dvt_buf)
 *   #define DACVOX_SVDAG32 1           (optional: the SVDAG32 format instead of the blob)
 *   #define DACVOX_BOUNDS_CHECK 1      (optional: checked mode, safe on any words: every read
 *                                       checked against buf->num_words, 0 out of range)
 *   #define DACVOX_THESIS 1            (optional: the thesis DAC trace buffer instead)
 *   #include "traverse_shared.h"
 */
#ifndef DACVOX_TRAVERSE_SHARED_H
#define DACVOX_TRAVERSE_SHARED_H

#include "blob_layout.h"
#include "traverse.h"
#include "traverse_vec.h"
#include "util.h"

#include <math.h>

/* x86-64 without -mpopcnt, with GCC or Clang 18+ on glibc: the batch functions below are built
 * twice, for CPUs with the POPCNT instruction and without, and the loader picks one (an ifunc;
 * our blob traced 1.10x-1.17x faster here). The traversal counts bits at every descent. Clang
 * before 18 names the ifunc "NAME.ifunc", which callers in other files (traverse.c's tables)
 * don't find: the link fails (Debian 12's clang 14), so those get the bit trick instead. */
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define DVT_TSAN 1
#endif
#endif
#if defined(__SANITIZE_THREAD__) && !defined(DVT_TSAN)
#define DVT_TSAN 1
#endif
/* Not under ThreadSanitizer: the loader runs an ifunc's resolver before TSan's runtime is up,
 * and the instrumented resolver crashed every program at start (GCC 12). */
#if defined(__x86_64__) && defined(__GLIBC__) && !defined(__POPCNT__) && !defined(DVT_TSAN) && \
    ((defined(__clang__) && __clang_major__ >= 18) || (!defined(__clang__) && defined(__GNUC__) && __GNUC__ >= 6))
#define DVT_CPU_CLONES __attribute__((target_clones("popcnt", "default")))
#define DVT_BUILTIN_POPCOUNT 1
#else
#define DVT_CPU_CLONES
#if defined(__GNUC__) && defined(__POPCNT__)
#define DVT_BUILTIN_POPCOUNT 1
#endif
#endif

/* Set bits of v, inline: __builtin_popcount is one instruction where the target (or the clone)
 * has POPCNT; in the clones' "default" copy it is a libgcc call, elsewhere the bit trick below. */
static inline uint32_t dvt_popcount(uint32_t v)
{
#ifdef DVT_BUILTIN_POPCOUNT
    return (uint32_t)__builtin_popcount(v);
#else
    v = v - ((v >> 1) & 0x55555555u);
    v = (v & 0x33333333u) + ((v >> 2) & 0x33333333u);
    return (((v + (v >> 4)) & 0x0F0F0F0Fu) * 0x01010101u) >> 24;
#endif
}

/* Set bits of an 8-bit value (a child mask): four operations, or POPCNT. */
static inline uint32_t dvt_popcount8(uint32_t v)
{
#ifdef DVT_BUILTIN_POPCOUNT
    return (uint32_t)__builtin_popcount(v);
#else
    return (((v * 0x08040201u) >> 3) & 0x11111111u) * 0x11111111u >> 28;
#endif
}

/* Index of the lowest set bit of v != 0 (GLSL findLSB). */
static inline uint32_t dvt_find_lsb(uint32_t v)
{
#if defined(__GNUC__)
    return (uint32_t)__builtin_ctz(v);
#else
    uint32_t i = 0;
    while (!(v >> i & 1u)) i++;
    return i;
#endif
}

/* The shared functions are small and called from one loop: inlined, the compiler keeps the
 * per-level and per-node structs in registers. */
#if defined(__GNUC__)
#define DVT_C_INLINE static inline __attribute__((always_inline))
#else
#define DVT_C_INLINE static inline
#endif

/* A header word as the int32 it stores, without implementation-defined conversions. */
static inline int32_t dvt_as_int(uint32_t v) { return v <= 0x7FFFFFFFu ? (int32_t)v : -(int32_t)(~v) - 1; }
#define DVT_AS_INT(v) dvt_as_int(v)

#ifdef DACVOX_BOUNDS_CHECK
/* Word w, or 0 past the buffer's end: what the GLSL's checked dacvox_read_u32 answers. */
static inline uint32_t dvt_checked_word(const dvt_buf *b, uint32_t w) { return w < b->num_words ? b->words[w] : 0u; }
#define DVT_WORD(b, w) dvt_checked_word((b), (w))
#else
#define DVT_WORD(b, w) ((b)->words[(w)])
#endif

#if defined(DVT_COUNT) && DVT_COUNT
static inline uint32_t dvt_count_read(dvt_buf *b, uint32_t w)
{
    b->reads++;
    return DVT_WORD(b, w);
}
static inline uint32_t dvt_count_header(dvt_buf *b, uint32_t w)
{
    b->header_reads++;
    return DVT_WORD(b, w);
}
#define DVT_READ(w) dvt_count_read(buf, (w))
#define DVT_READ_HDR(w) dvt_count_header(buf, (w))
#define DVT_STEP() (buf->steps++)
#else
#define DVT_READ(w) DVT_WORD(buf, (w))
#define DVT_READ_HDR(w) DVT_WORD(buf, (w))
#define DVT_STEP() ((void)0)
#endif
#define DVT_LEVEL(k, f) (buf->level[(k) * DVT_LEVEL_WORDS + (f)])

#define DACVOX_C 1
#include "../glsl/dacvox.glsl"

#ifndef DACVOX_SVDAG32
/* Fills level[DVT_MAX_INNER * DVT_LEVEL_WORDS] from the blob's directory (the rest zero): the
 * table DVT_LEVEL reads. In checked mode its reads are checked too, and at most DVT_MAX_INNER
 * levels exist whatever the header says. */
static inline void dvt_fill_levels(dvt_buf *buf, uint32_t *level)
{
    uint32_t inner = DVT_READ_HDR(DV_BLOB_HDR_INNER_LEVELS), k, f;
    for (k = 0; k < DVT_MAX_INNER; k++)
        for (f = 0; f < DVT_LEVEL_WORDS; f++) level[k * DVT_LEVEL_WORDS + f] = k < inner ? dvt_level_source(buf, k, f) : 0u;
}
#endif

#define DVT_CAT2(a, b) a##b
#define DVT_CAT(a, b) DVT_CAT2(a, b)

DVT_C_INLINE dvt_hit dvt_trace_ray(dvt_buf *buf, const dacvox_ray *ray, dvt_uint occlusion_only)
{
    dvt_vec3 o, d;
    o.x = ray->origin[0];
    o.y = ray->origin[1];
    o.z = ray->origin[2];
    d.x = ray->dir[0];
    d.y = ray->dir[1];
    d.z = ray->dir[2];
    return dvt_trace(buf, o, d, ray->t_max, occlusion_only);
}

DVT_CPU_CLONES void DVT_CAT(DVT_PREFIX, _first)(dvt_buf *buf, const dacvox_ray *rays, size_t count,
                                                dacvox_hit *hits, uint64_t *hits_found)
{
    size_t i;
    uint64_t found = 0;
    for (i = 0; i < count; i++) {
        dvt_hit r = dvt_trace_ray(buf, &rays[i], 0u);
        dacvox_hit *out = &hits[i];
        out->hit = r.hit;
        out->color = r.color;
        out->t = r.t;
        out->cell[0] = r.cell.x;
        out->cell[1] = r.cell.y;
        out->cell[2] = r.cell.z;
        out->normal[0] = r.normal.x;
        out->normal[1] = r.normal.y;
        out->normal[2] = r.normal.z;
        found += r.hit;
    }
    *hits_found += found;
}

DVT_CPU_CLONES void DVT_CAT(DVT_PREFIX, _any)(dvt_buf *buf, const dacvox_ray *rays, size_t count,
                                              uint8_t *occluded, uint64_t *hits_found)
{
    size_t i;
    uint64_t found = 0;
    for (i = 0; i < count; i++) {
        dvt_hit r = dvt_trace_ray(buf, &rays[i], 1u);
        occluded[i] = (uint8_t)r.hit;
        found += r.hit;
    }
    *hits_found += found;
}

DVT_CPU_CLONES void DVT_CAT(DVT_PREFIX, _lookup)(dvt_buf *buf, const int32_t *cells, size_t count,
                                                 uint8_t *values, uint64_t *hits_found)
{
    size_t i;
    uint64_t found = 0;
    for (i = 0; i < count; i++) {
        dvt_ivec3 c;
        uint32_t v;
        c.x = cells[3 * i];
        c.y = cells[3 * i + 1];
        c.z = cells[3 * i + 2];
        v = dvt_lookup(buf, c);
        values[i] = (uint8_t)v;
        found += v != 0u;
    }
    *hits_found += found;
}

#endif
