/* Public ray queries (dacvox/traverse.h) and the SVDAG32 and thesis baselines' entry points: argument
 * checks, then the fast or the counting instantiation of the shared traversal. */
#include "traverse.h"

#include <string.h>

/* The public table sizes are the shared source's (DVT_MAX_INNER, DVT_LEVEL_WORDS). */
typedef char dv_trace_table_matches[DACVOX_TRAVERSAL_MAX_INNER == 20 && DACVOX_TRAVERSAL_LEVEL_WORDS == 16 ? 1 : -1];

dacvox_status dacvox_traversal_init(dacvox_traversal *tr, const uint32_t *words, size_t num_words, dacvox_error *err)
{
    dacvox_status st;
    if (!tr) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "trace", DACVOX_NO_OFFSET, "NULL traversal");
    memset(tr, 0, sizeof *tr);
    if ((st = dacvox_blob_validate(words, num_words, err)) != DACVOX_OK) return st;
    tr->words = words;
    tr->num_words = num_words;
    dv_trace_blob_levels(words, tr->level);
    return DACVOX_OK;
}

/* One instantiation's three loops. */
typedef struct loops {
    void (*first)(dvt_buf *, const dacvox_ray *, size_t, dacvox_hit *, uint64_t *);
    void (*any)(dvt_buf *, const dacvox_ray *, size_t, uint8_t *, uint64_t *);
    void (*lookup)(dvt_buf *, const int32_t *, size_t, uint8_t *, uint64_t *);
} loops;

static const loops blob_fast = {dv_trace_blob_first, dv_trace_blob_any, dv_trace_blob_lookup};
static const loops blob_counted = {dv_trace_blob_counted_first, dv_trace_blob_counted_any,
                                   dv_trace_blob_counted_lookup};
static const loops svdag32_fast = {dv_trace_svdag32_first, dv_trace_svdag32_any, dv_trace_svdag32_lookup};
static const loops svdag32_counted = {dv_trace_svdag32_counted_first, dv_trace_svdag32_counted_any,
                                      dv_trace_svdag32_counted_lookup};
static const loops thesis_fast = {dv_trace_thesis_first, dv_trace_thesis_any, dv_trace_thesis_lookup};
static const loops thesis_counted = {dv_trace_thesis_counted_first, dv_trace_thesis_counted_any,
                                     dv_trace_thesis_counted_lookup};

typedef enum query { FIRST, ANY, LOOKUP } query;

/* Runs one query over an array; words NULL (an empty or refused structure) answers misses. */
static dacvox_status run(const uint32_t *words, const uint32_t *level, const loops *fast, const loops *counted,
                         query q, const void *in, size_t count, void *out, dacvox_trace_stats *stats,
                         dacvox_error *err)
{
    dvt_buf b;
    uint64_t found = 0;
    const loops *l = stats ? counted : fast;
    if (count && (!in || !out))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "trace", DACVOX_NO_OFFSET, "NULL array");
    b.words = words;
    b.level = level;
    b.reads = b.header_reads = b.steps = 0;
    if (!words) {
        if (count) memset(out, 0, count * (q == FIRST ? sizeof(dacvox_hit) : 1));
    } else if (q == FIRST) {
        l->first(&b, (const dacvox_ray *)in, count, (dacvox_hit *)out, &found);
    } else if (q == ANY) {
        l->any(&b, (const dacvox_ray *)in, count, (uint8_t *)out, &found);
    } else {
        l->lookup(&b, (const int32_t *)in, count, (uint8_t *)out, &found);
    }
    if (stats) {
        stats->queries += count;
        stats->hits += found;
        stats->reads += b.reads;
        stats->header_reads += b.header_reads;
        stats->steps += b.steps;
    }
    return DACVOX_OK;
}

static dacvox_status run_blob(const dacvox_traversal *tr, query q, const void *in, size_t count, void *out,
                              dacvox_trace_stats *stats, dacvox_error *err)
{
    if (!tr) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "trace", DACVOX_NO_OFFSET, "NULL traversal");
    return run(tr->words, tr->level, &blob_fast, &blob_counted, q, in, count, out, stats, err);
}

dacvox_status dacvox_trace_first_hits(const dacvox_traversal *tr, const dacvox_ray *rays, size_t count,
                                      dacvox_hit *hits, dacvox_trace_stats *stats, dacvox_error *err)
{
    return run_blob(tr, FIRST, rays, count, hits, stats, err);
}

dacvox_status dacvox_trace_any_hits(const dacvox_traversal *tr, const dacvox_ray *rays, size_t count,
                                    uint8_t *occluded, dacvox_trace_stats *stats, dacvox_error *err)
{
    return run_blob(tr, ANY, rays, count, occluded, stats, err);
}

dacvox_status dacvox_trace_lookups(const dacvox_traversal *tr, const int32_t *cells, size_t count, uint8_t *values,
                                   dacvox_trace_stats *stats, dacvox_error *err)
{
    return run_blob(tr, LOOKUP, cells, count, values, stats, err);
}

static void make_ray(dacvox_ray *ray, const float origin[3], const float dir[3], float t_max)
{
    memcpy(ray->origin, origin, sizeof ray->origin);
    memcpy(ray->dir, dir, sizeof ray->dir);
    ray->t_max = t_max;
}

int dacvox_trace_first_hit(const dacvox_traversal *tr, const float origin[3], const float dir[3], float t_max,
                           dacvox_hit *hit)
{
    dacvox_ray ray;
    dacvox_hit h;
    memset(&h, 0, sizeof h);
    if (tr && origin && dir) {
        make_ray(&ray, origin, dir, t_max);
        run_blob(tr, FIRST, &ray, 1, &h, NULL, NULL);
    }
    if (hit) *hit = h;
    return (int)h.hit;
}

int dacvox_trace_any_hit(const dacvox_traversal *tr, const float origin[3], const float dir[3], float t_max)
{
    dacvox_ray ray;
    uint8_t occluded = 0;
    if (!tr || !origin || !dir) return 0;
    make_ray(&ray, origin, dir, t_max);
    run_blob(tr, ANY, &ray, 1, &occluded, NULL, NULL);
    return occluded;
}

/* ---- SVDAG32 ---- */

static dacvox_status run_svdag32(const dv_svdag32 *s, query q, const void *in, size_t count, void *out,
                                 dacvox_trace_stats *stats)
{
    if (!s) return DACVOX_ERROR_INVALID_ARGUMENT;
    return run(s->word_count ? s->words : NULL, NULL, &svdag32_fast, &svdag32_counted, q, in, count, out, stats,
               NULL);
}

dacvox_status dv_svdag32_trace_first_hits(const dv_svdag32 *s, const dacvox_ray *rays, size_t count,
                                          dacvox_hit *hits, dacvox_trace_stats *stats)
{
    return run_svdag32(s, FIRST, rays, count, hits, stats);
}

dacvox_status dv_svdag32_trace_any_hits(const dv_svdag32 *s, const dacvox_ray *rays, size_t count,
                                        uint8_t *occluded, dacvox_trace_stats *stats)
{
    return run_svdag32(s, ANY, rays, count, occluded, stats);
}

dacvox_status dv_svdag32_trace_lookups(const dv_svdag32 *s, const int32_t *cells, size_t count, uint8_t *values,
                                       dacvox_trace_stats *stats)
{
    return run_svdag32(s, LOOKUP, cells, count, values, stats);
}

/* ---- thesis DAC ---- */

static dacvox_status run_thesis(const dv_thesis_trace *t, query q, const void *in, size_t count, void *out,
                                dacvox_trace_stats *stats)
{
    if (!t) return DACVOX_ERROR_INVALID_ARGUMENT;
    return run(t->word_count ? t->words : NULL, NULL, &thesis_fast, &thesis_counted, q, in, count, out, stats, NULL);
}

dacvox_status dv_thesis_trace_first_hits(const dv_thesis_trace *t, const dacvox_ray *rays, size_t count,
                                         dacvox_hit *hits, dacvox_trace_stats *stats)
{
    return run_thesis(t, FIRST, rays, count, hits, stats);
}

dacvox_status dv_thesis_trace_any_hits(const dv_thesis_trace *t, const dacvox_ray *rays, size_t count,
                                       uint8_t *occluded, dacvox_trace_stats *stats)
{
    return run_thesis(t, ANY, rays, count, occluded, stats);
}

dacvox_status dv_thesis_trace_lookups(const dv_thesis_trace *t, const int32_t *cells, size_t count, uint8_t *values,
                                      dacvox_trace_stats *stats)
{
    return run_thesis(t, LOOKUP, cells, count, values, stats);
}
