/* Internal side of the traversal: the C instantiations of the shared source glsl/dacvox.glsl
 * (libdacvox/traverse_shared.h compiles it as C), one per buffer format and per counting mode:
 *   traverse_blob.c            .dacvox blob, fast          dv_trace_blob_*
 *   traverse_blob_counted.c    .dacvox blob, counts reads  dv_trace_blob_counted_*
 *   traverse_blob_checked.c    .dacvox blob, checked mode  dv_trace_blob_checked_*
 *                              (any words: DACVOX_BOUNDS_CHECK, glsl/README.md)
 *   traverse_svdag32.c         Kampe SVDAG32 baseline      dv_trace_svdag32_*
 *   traverse_svdag32_counted.c                             dv_trace_svdag32_counted_*
 *   traverse_thesis.c          the thesis DAC baseline     dv_trace_thesis_*
 *   traverse_thesis_counted.c                              dv_trace_thesis_counted_*
 * and the SVDAG32 and thesis entry points benchmarks compare against (traverse.c). */
#ifndef DACVOX_TRAVERSE_INTERNAL_H
#define DACVOX_TRAVERSE_INTERNAL_H

#include "baseline.h"
#include "dacvox/traverse.h"

/* What the shared source reads through: the words, the level descriptor table (blob only;
 * DACVOX_TRAVERSAL_LEVEL_WORDS words per inner level) and, in the counting copies, counters. */
typedef struct dvt_buf {
    const uint32_t *words;
    size_t num_words;      /* checked copies: reads at or past it give 0 (the others ignore it) */
    const uint32_t *level;
    uint64_t reads;        /* words of masks, pointers and leaves */
    uint64_t header_reads; /* header words */
    uint64_t steps;        /* loop iterations */
} dvt_buf;

/* Fills level[inner levels * DACVOX_TRAVERSAL_LEVEL_WORDS] (the rest zero) from a validated
 * blob's directory: what DVT_LEVEL reads. */
void dv_trace_blob_levels(const uint32_t *words, uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS]);

/* The loops over arrays, per instantiation: first hits, any hits, lookups. Each adds the
 * number of hits (or solid cells) to *hits_found. The buffer must be valid for its format. */
#define DV_TRACE_DECLARE(prefix)                                                                          \
    void prefix##_first(dvt_buf *buf, const dacvox_ray *rays, size_t count, dacvox_hit *hits,              \
                        uint64_t *hits_found);                                                           \
    void prefix##_any(dvt_buf *buf, const dacvox_ray *rays, size_t count, uint8_t *occluded,               \
                      uint64_t *hits_found);                                                             \
    void prefix##_lookup(dvt_buf *buf, const int32_t *cells, size_t count, uint8_t *values, uint64_t *hits_found)
DV_TRACE_DECLARE(dv_trace_blob);
DV_TRACE_DECLARE(dv_trace_blob_counted);
DV_TRACE_DECLARE(dv_trace_blob_checked);

/* The checked copy's buffer over any num_words words (validated or not): level is filled with
 * checked reads, and every query on *buf then reads only words [0, num_words), ends within its
 * step cap and is free of undefined behaviour; an impossible header answers misses. */
void dv_trace_blob_checked_init(dvt_buf *buf, uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS],
                                const uint32_t *words, size_t num_words);
DV_TRACE_DECLARE(dv_trace_svdag32);
DV_TRACE_DECLARE(dv_trace_svdag32_counted);
DV_TRACE_DECLARE(dv_trace_thesis);
DV_TRACE_DECLARE(dv_trace_thesis_counted);

/* ---- the SVDAG32 baseline (bench and tests): the same skeleton over its words ----
 * s must come from dv_svdag32_build (the array is trusted: it has no validator). Same
 * contracts as dacvox_trace_first_hits / _any_hits / _lookups (geometry only: colour 1). */
dacvox_status dv_svdag32_trace_first_hits(const dv_svdag32 *s, const dacvox_ray *rays, size_t count,
                                          dacvox_hit *hits, dacvox_trace_stats *stats);
dacvox_status dv_svdag32_trace_any_hits(const dv_svdag32 *s, const dacvox_ray *rays, size_t count,
                                        uint8_t *occluded, dacvox_trace_stats *stats);
dacvox_status dv_svdag32_trace_lookups(const dv_svdag32 *s, const int32_t *cells, size_t count, uint8_t *values,
                                       dacvox_trace_stats *stats);

/* ---- the thesis DAC baseline: the same skeleton, every word through the DAC ----
 * t must come from dv_thesis_trace_build (trusted, no validator). Same contracts; colours are
 * the palette indices baked into the thesis leaves. */
dacvox_status dv_thesis_trace_first_hits(const dv_thesis_trace *t, const dacvox_ray *rays, size_t count,
                                         dacvox_hit *hits, dacvox_trace_stats *stats);
dacvox_status dv_thesis_trace_any_hits(const dv_thesis_trace *t, const dacvox_ray *rays, size_t count,
                                       uint8_t *occluded, dacvox_trace_stats *stats);
dacvox_status dv_thesis_trace_lookups(const dv_thesis_trace *t, const int32_t *cells, size_t count, uint8_t *values,
                                      dacvox_trace_stats *stats);

#endif
