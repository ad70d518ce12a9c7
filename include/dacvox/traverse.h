/*
 * Ray queries on a .dacvox blob, on the CPU: first hit, any hit (shadow rays), point lookup.
 * They run glsl/dacvox.glsl - the GLSL include engines use on the GPU - compiled as C, so a
 * GPU shader that includes it gets the same hits, bit for bit on IEEE binary32 hardware.
 *
 * How to use:
 *   1. dacvox_traversal_init(&tr, words, num_words, &err)   validates the blob once and decodes
 *      its per-level descriptors into tr (no allocation; tr borrows words, which must outlive it).
 *   2. dacvox_trace_first_hit(&tr, origin, dir, t_max, &hit)   one ray, or
 *      dacvox_trace_first_hits(&tr, rays, count, hits, NULL)  an array of rays;
 *      dacvox_trace_any_hit(s) for shadow rays; dacvox_trace_lookups for cells.
 *   3. Pass a dacvox_trace_stats to the array functions to count the words each query reads.
 *
 * The rules (glsl/README.md has them in full, with the reasons):
 *   - World cells, MagicaVoxel axes: voxel (x, y, z) is the unit cube [x,x+1) x [y,y+1) x [z,z+1).
 *     A ray is o + t * d for t >= 0; d need not be unit length, t is in units of d.
 *   - The hit is the first solid cell the ray enters, t the parameter where it enters, normal
 *     the outward normal of the face it enters through (one axis, -1 or +1). A ray whose origin
 *     lies in a solid cell (half-open cubes: a point on a face belongs to the cell above it)
 *     hits that cell at t = 0 with normal (0, 0, 0).
 *   - Exact crossing times: with ol = o - (the blob's root corner, as float), plane P (an
 *     integer relative to that corner) of an axis is crossed at t = (P - ol) * (1 / d), every
 *     step in binary32. Crossings at equal t (the ray passes through an edge or a corner) are
 *     taken in the order x, then y, then z: the ray visits exactly the cells of an
 *     Amanatides-Woo walk that steps x before y before z on ties.
 *     (When a far origin or an extreme direction gives neighbouring planes of one axis the same
 *     float t, they are still crossed in order; a crossing at t = +inf never happens.)
 *   - A direction component of zero or subnormal size never crosses a plane of its axis.
 *     Rays with a NaN or infinite component miss. t_max: only hits with t <= t_max count
 *     (INFINITY: no limit; a NaN t_max is no limit either).
 *
 * Thread safety: a dacvox_traversal is read only after init; any number of threads may trace
 * through one at once. Nothing here allocates or prints.
 */
#ifndef DACVOX_TRAVERSE_H
#define DACVOX_TRAVERSE_H

#include "dacvox/base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most inner levels a blob has (DACVOX_DAG_MAX_LEVELS - 1), and descriptor words per level. */
#define DACVOX_TRAVERSAL_MAX_INNER 20
#define DACVOX_TRAVERSAL_LEVEL_WORDS 16

/* A blob prepared for tracing. Fill it with dacvox_traversal_init; read-only afterwards. The
 * descriptors are what the GLSL include keeps in shared memory with DACVOX_SHARED_LEVELS. */
typedef struct dacvox_traversal {
    const uint32_t *words; /* the blob (borrowed) */
    size_t num_words;
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
} dacvox_traversal;

/* Validates the blob (dacvox_blob_validate: linear time, CRCs included) and prepares tr. On
 * failure tr is zeroed (then every query misses) and the validator's status is returned. */
DACVOX_API dacvox_status dacvox_traversal_init(dacvox_traversal *tr, const uint32_t *words, size_t num_words,
                                               dacvox_error *err);

/* A ray for the array functions. */
typedef struct dacvox_ray {
    float origin[3]; /* world cells */
    float dir[3];    /* any length (not all zero for a useful ray) */
    float t_max;     /* hits with t <= t_max only; INFINITY for none */
} dacvox_ray;

/* A first-hit answer. */
typedef struct dacvox_hit {
    uint32_t hit;      /* 1: a hit; 0: none, and every other field is 0 */
    uint32_t color;    /* palette index 1..255 (1 in a geometry-only blob) */
    float t;           /* origin + t * dir is on the face entered (0: started inside) */
    int32_t cell[3];   /* the world cell hit */
    int32_t normal[3]; /* outward normal of that face, one axis -1 or +1; 0 0 0 when t = 0 inside */
} dacvox_hit;

/* Work counted by the array functions when given a dacvox_trace_stats (added to its fields;
 * zero it first). Counting runs a separately compiled copy of the traversal, so queries
 * without stats pay nothing for it. */
typedef struct dacvox_trace_stats {
    uint64_t queries;      /* rays traced or cells looked up */
    uint64_t hits;         /* rays that hit, or cells found solid */
    uint64_t reads;        /* 32-bit words read from the blob's masks, pointers and leaves */
    uint64_t header_reads; /* words read from the header (per query; GPU: uniform, cached) */
    uint64_t steps;        /* traversal loop iterations (children visited) */
} dacvox_trace_stats;

/* One ray: returns 1 and fills *hit (if not NULL) on a hit, else 0 (and *hit zeroed).
 * origin, dir: 3 floats each. tr must have been initialised (a zeroed tr misses). */
DACVOX_API int dacvox_trace_first_hit(const dacvox_traversal *tr, const float origin[3], const float dir[3],
                                      float t_max, dacvox_hit *hit);

/* One shadow ray: 1 when any solid cell is entered with 0 <= t <= t_max, else 0. */
DACVOX_API int dacvox_trace_any_hit(const dacvox_traversal *tr, const float origin[3], const float dir[3],
                                    float t_max);

/* count rays -> count hits. stats and err may be NULL. INVALID_ARGUMENT (the only failure) for
 * a NULL tr, or NULL arrays with count > 0. */
DACVOX_API dacvox_status dacvox_trace_first_hits(const dacvox_traversal *tr, const dacvox_ray *rays, size_t count,
                                                 dacvox_hit *hits, dacvox_trace_stats *stats,
                                                 dacvox_error *err);

/* count shadow rays -> occluded[i] = 1 if ray i meets a solid cell with t <= t_max, else 0. */
DACVOX_API dacvox_status dacvox_trace_any_hits(const dacvox_traversal *tr, const dacvox_ray *rays, size_t count,
                                               uint8_t *occluded, dacvox_trace_stats *stats,
                                               dacvox_error *err);

/* count cells (x, y, z triples, 3 * count int32) -> values[i] = palette index, 0 when empty
 * (1 for a solid cell of a geometry-only blob); the same answers as dacvox_blob_lookup, through
 * the traversal's readers (what the GLSL dacvox_lookup runs). */
DACVOX_API dacvox_status dacvox_trace_lookups(const dacvox_traversal *tr, const int32_t *cells, size_t count,
                                              uint8_t *values, dacvox_trace_stats *stats,
                                              dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_TRAVERSE_H */
