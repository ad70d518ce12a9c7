/* References and ray sets for the traversal tests (test_traverse_*.c, test_gpu_*.c):
 *   - a dense grid of a voxel set and a brute-force Amanatides-Woo walk over it, written
 *     independently of the traversal: it steps cell by cell from the ray's origin cell, with
 *     the crossing times of the documented rule (glsl/README.md) and x-before-y-before-z ties;
 *   - ray sets that stress it: origins around and inside the box, axis-aligned, lattice
 *     (through edges and corners), grazing, subnormal, on faces, aimed at voxels;
 *   - tt_check_scene: one voxel set in every blob layout, as SVDAG32 and as the thesis DAC,
 *     against the walk (and the thesis DAC's hits bit for bit against the colour blob's).
 * Header-only (static inline) so every test executable can take what it needs. */
#ifndef DACVOX_TEST_TRAVERSE_REF_H
#define DACVOX_TEST_TRAVERSE_REF_H

#include "dacvox/dacvox.h"
#include "dacvox/traverse.h"
#include "harness.h"
#include "traverse.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- dense grid ---- */

typedef struct tt_grid {
    int32_t min[3], max[3]; /* inclusive box of the voxels */
    int64_t size[3];
    uint8_t *cells;         /* x fastest */
} tt_grid;

static inline int tt_grid_init(tt_grid *g, const dacvox_voxel *v, size_t n)
{
    size_t i;
    int a;
    memset(g, 0, sizeof *g);
    if (n == 0) return 1;
    for (a = 0; a < 3; a++) g->min[a] = INT32_MAX, g->max[a] = INT32_MIN;
    for (i = 0; i < n; i++) {
        const int32_t c[3] = {v[i].x, v[i].y, v[i].z};
        for (a = 0; a < 3; a++) {
            if (c[a] < g->min[a]) g->min[a] = c[a];
            if (c[a] > g->max[a]) g->max[a] = c[a];
        }
    }
    for (a = 0; a < 3; a++) g->size[a] = (int64_t)g->max[a] - g->min[a] + 1;
    if (g->size[0] * g->size[1] * g->size[2] > ((int64_t)1 << 28)) return 0;
    g->cells = (uint8_t *)calloc((size_t)(g->size[0] * g->size[1] * g->size[2]), 1);
    if (!g->cells) return 0;
    for (i = 0; i < n; i++)
        g->cells[((int64_t)(v[i].z - g->min[2]) * g->size[1] + (v[i].y - g->min[1])) * g->size[0] +
                 (v[i].x - g->min[0])] = v[i].c;
    return 1;
}

static inline void tt_grid_free(tt_grid *g) { free(g->cells); memset(g, 0, sizeof *g); }

static inline uint8_t tt_grid_at(const tt_grid *g, int64_t x, int64_t y, int64_t z)
{
    if (!g->cells || x < g->min[0] || x > g->max[0] || y < g->min[1] || y > g->max[1] || z < g->min[2] ||
        z > g->max[2])
        return 0;
    return g->cells[((z - g->min[2]) * g->size[1] + (y - g->min[1])) * g->size[0] + (x - g->min[0])];
}

/* ---- brute-force walk ---- */

typedef struct tt_ray {
    float o[3], d[3], t_max;
} tt_ray;

typedef struct tt_hit {
    int hit;
    float t;
    int64_t cell[3];
    int normal[3];
    unsigned color;
    long steps;
} tt_hit;

/* First solid cell of g met by r.o + t * r.d (t <= r.t_max), walking cell by cell from the
 * origin's cell. root: the corner the crossing times are taken from (the blob's origin).
 * Returns 0 (and h->hit = 0) on a miss, -1 if the walk did not end (a bug in the test). */
static inline int tt_dda(const tt_grid *g, const int32_t root[3], const tt_ray *r, tt_hit *h)
{
    float ol[3], inv[3];
    int64_t cell[3];
    int step[3], a, entered = -1;
    float t = 0.0f;
    long n;
    memset(h, 0, sizeof *h);
    for (a = 0; a < 3; a++)
        if (!(fabsf(r->o[a]) <= FLT_MAX) || !(fabsf(r->d[a]) <= FLT_MAX)) return 0;
    if (!g->cells) return 0;
    for (a = 0; a < 3; a++) {
        float f;
        ol[a] = r->o[a] - (float)root[a];
        f = floorf(ol[a]);
        if (f < -1e12f) f = -1e12f;
        if (f > 1e12f) f = 1e12f;
        cell[a] = (int64_t)f;
        if (fabsf(r->d[a]) < FLT_MIN) {
            step[a] = 0;
            inv[a] = 0.0f;
        } else {
            step[a] = r->d[a] > 0.0f ? 1 : -1;
            inv[a] = 1.0f / r->d[a];
        }
    }
    for (n = 0; n < 10000000; n++) {
        float best = 0.0f;
        int axis = -1;
        uint8_t c = tt_grid_at(g, root[0] + cell[0], root[1] + cell[1], root[2] + cell[2]);
        if (c) {
            h->hit = 1;
            h->t = t;
            h->color = c;
            h->steps = n;
            for (a = 0; a < 3; a++) {
                h->cell[a] = root[a] + cell[a];
                h->normal[a] = a == entered ? -step[a] : 0;
            }
            return 1;
        }
        for (a = 0; a < 3; a++) {
            int64_t w = root[a] + cell[a];
            /* outside the box and not coming back */
            if ((w < g->min[a] && step[a] <= 0) || (w > g->max[a] && step[a] >= 0)) return 0;
        }
        for (a = 0; a < 3; a++) {
            float plane, tc;
            if (!step[a]) continue;
            plane = (float)(step[a] > 0 ? cell[a] + 1 : cell[a]);
            tc = (plane - ol[a]) * inv[a];
            if (axis < 0 || tc < best) {
                best = tc;
                axis = a;
            }
        }
        if (axis < 0 || best > r->t_max || !(best <= FLT_MAX)) return 0; /* t = +inf is never reached */
        cell[axis] += step[axis];
        t = best;
        entered = axis;
    }
    return -1;
}

/* ---- ray sets ---- */

static inline float tt_unit(tu_rng *r) { return (float)(tu_rng_next(r) >> 40) * (1.0f / 16777216.0f); }
static inline float tt_range(tu_rng *r, float lo, float hi) { return lo + (hi - lo) * tt_unit(r); }

/* A direction of one of the stress kinds. */
static inline void tt_direction(tu_rng *r, float d[3])
{
    static const float small[] = {1e-3f, 1e-7f, 1e-20f, 1e-39f /* subnormal */, 0.0f, -0.0f};
    int a, k = (int)tu_rng_below(r, 10);
    for (a = 0; a < 3; a++) d[a] = tt_range(r, -1.0f, 1.0f);
    if (k == 0) { /* axis-aligned */
        int axis = (int)tu_rng_below(r, 3);
        for (a = 0; a < 3; a++) d[a] = a == axis ? (tu_rng_below(r, 2) ? 1.0f : -1.0f) : 0.0f;
    } else if (k == 1) { /* in a coordinate plane */
        d[tu_rng_below(r, 3)] = 0.0f;
    } else if (k == 2 || k == 3) { /* small integer lattice direction: passes through edges and corners */
        for (a = 0; a < 3; a++) d[a] = (float)((int)tu_rng_below(r, 5) - 2);
        if (d[0] == 0.0f && d[1] == 0.0f && d[2] == 0.0f) d[0] = 1.0f;
    } else if (k == 4) { /* grazing: one tiny component */
        d[tu_rng_below(r, 3)] = small[tu_rng_below(r, 6)] * (tu_rng_below(r, 2) ? 1.0f : -1.0f);
    }
    if (tu_rng_below(r, 4) == 0) { /* any length: t scales with it */
        float s = powf(10.0f, tt_range(r, -3.0f, 3.0f));
        for (a = 0; a < 3; a++) d[a] *= s;
    }
}

/* A coordinate near box [lo, hi] (cells): uniform with a margin, or an exact plane, or a
 * half-integer (a cell centre). */
static inline float tt_coordinate(tu_rng *r, int32_t lo, int32_t hi, int inside)
{
    float span = (float)hi - (float)lo + 1.0f;
    float margin = inside ? 0.0f : 0.5f * span + 2.0f;
    float v = tt_range(r, (float)lo - margin, (float)hi + 1.0f + margin);
    int k = (int)tu_rng_below(r, 6);
    if (k == 0) v = floorf(v);
    else if (k == 1) v = floorf(v) + 0.5f;
    return v;
}

/* n rays for the voxel set (box g, voxels v[0..count)): a mixture of all the kinds above, a
 * quarter aimed at a random voxel (its centre, a corner or an edge) from around the box. Every
 * eighth ray has a finite t_max. */
static inline void tt_make_rays(tu_rng *r, const tt_grid *g, const dacvox_voxel *v, size_t count, tt_ray *rays,
                                size_t n)
{
    size_t i;
    int a;
    for (i = 0; i < n; i++) {
        tt_ray *ray = &rays[i];
        int kind = (int)tu_rng_below(r, 8);
        for (a = 0; a < 3; a++) ray->o[a] = tt_coordinate(r, g->min[a], g->max[a], kind == 0 || kind == 1);
        tt_direction(r, ray->d);
        if (kind == 2) { /* origin on a face of the box */
            int axis = (int)tu_rng_below(r, 3);
            ray->o[axis] = tu_rng_below(r, 2) ? (float)g->min[axis] : (float)g->max[axis] + 1.0f;
        }
        if ((kind == 3 || kind == 4) && count) { /* aimed at a voxel: centre, corner, edge */
            const dacvox_voxel *t = &v[tu_rng_below(r, (uint32_t)count)];
            const float c[3] = {(float)t->x, (float)t->y, (float)t->z};
            int sub = (int)tu_rng_below(r, 3);
            for (a = 0; a < 3; a++) {
                float target = c[a] + (sub == 0 ? 0.5f : sub == 1 ? (float)tu_rng_below(r, 2)
                                                                 : (a == 0 ? 0.5f : (float)tu_rng_below(r, 2)));
                if (kind == 4) target = c[a] + tt_unit(r);
                ray->d[a] = target - ray->o[a];
            }
        }
        ray->t_max = INFINITY;
        if (i % 8 == 7) ray->t_max = tt_range(r, 0.0f, 2.0f);
    }
}

/* t equal within 1e-4 relative (or 1e-6 absolute near 0). */
static inline int tt_t_close(float a, float b)
{
    float m = fabsf(a) > fabsf(b) ? fabsf(a) : fabsf(b);
    return fabsf(a - b) <= (m > 0.01f ? 1e-4f * m : 1e-6f);
}

/* ---- the whole comparison on one voxel set: every layout against the walk ----
 * tt_check_scene builds the blob in each layout of TT_VARIANTS (all, or the two defaults), and
 * the SVDAG32 baseline, and compares TT_RAYS first hits, any hits and the lookups of the box and
 * its border with the walk and the grid; prints one line with the reads per ray. */

#define TT_RAYS 10000
#define TT_LOOKUPS 100000

typedef struct tt_variant {
    const char *name;
    int geometry;
    uint32_t leaf_side;
    int force_plain, force_dac;
    dacvox_blob_choice unique, inline_masks;
} tt_variant;

static const tt_variant TT_VARIANTS[] = {
    {"colour 2^3", 0, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"colour 2^3 plain", 0, 2, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_AUTO},
    {"colour 2^3 dac+unique", 0, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO},
    {"colour 4^3", 0, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"geometry 2^3", 1, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"geometry 2^3 table", 1, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_NEVER},
    {"geometry 2^3 inline", 1, 2, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_ALWAYS},
    {"geometry 4^3", 1, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
};
#define TT_NUM_VARIANTS (sizeof TT_VARIANTS / sizeof TT_VARIANTS[0])

static inline dacvox_dag *tt_build_dag(const char *name, const dacvox_voxel *v, size_t n, int geometry,
                                         uint32_t leaf_side)
{
    dacvox_build_options bo;
    dacvox_dag *dag = NULL;
    dacvox_error err;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    bo.leaf_side = leaf_side;
    if (dacvox_dag_build_voxels(v, n, &bo, &dag, &err) != DACVOX_OK) {
        fprintf(stderr, "%s: build: %s\n", name, err.message);
        return NULL;
    }
    return dag;
}

/* Compares one traversal answer with the walk's; returns 1 when equal. */
static inline int tt_same_hit(const tt_hit *e, const dacvox_hit *g, int geometry)
{
    int a;
    if ((uint32_t)e->hit != g->hit) return 0;
    if (!e->hit) return g->t == 0.0f && g->color == 0;
    if (!tt_t_close(e->t, g->t)) return 0;
    if (g->color != (geometry ? 1u : e->color)) return 0;
    for (a = 0; a < 3; a++)
        if (e->cell[a] != g->cell[a] || e->normal[a] != g->normal[a]) return 0;
    return 1;
}

static inline void tt_report(const char *scene_name, const char *what, size_t i, const tt_ray *r, const tt_hit *e,
                   const dacvox_hit *g)
{
    fprintf(stderr,
            "%s / %s: ray %lu o=(%.9g %.9g %.9g) d=(%.9g %.9g %.9g) t_max=%g\n"
            "  walk:      hit %d t=%.9g cell %lld %lld %lld n %d %d %d c %u\n"
            "  traversal: hit %u t=%.9g cell %d %d %d n %d %d %d c %u\n",
            scene_name, what, (unsigned long)i, r->o[0], r->o[1], r->o[2], r->d[0], r->d[1], r->d[2], r->t_max,
            e->hit, e->t, (long long)e->cell[0], (long long)e->cell[1], (long long)e->cell[2], e->normal[0],
            e->normal[1], e->normal[2], e->color, g->hit, g->t, g->cell[0], g->cell[1], g->cell[2], g->normal[0],
            g->normal[1], g->normal[2], g->color);
}

/* The queries of one structure (blob traversal or SVDAG32) against the references. */
typedef struct tt_checker {
    const char *name;
    const dacvox_voxel *v;
    size_t n;
    const tt_grid *g;
    const tt_ray *rays;
    const dacvox_ray *dray;
    const tt_hit *expect;
    dacvox_hit *got;
    uint8_t *flags;
    int32_t *cells;
    uint8_t *values;
    size_t num_cells;
    dacvox_hit *blob_got;   /* the default colour blob's first hits (NULL: not traced) */
} tt_checker;

static inline void tt_check_answers(tt_checker *c, const char *what, int geometry, const dacvox_trace_stats *st)
{
    size_t i, bad = 0, exact_t = 0, hits = 0;
    for (i = 0; i < TT_RAYS; i++) {
        if (!tt_same_hit(&c->expect[i], &c->got[i], geometry)) {
            if (bad++ < 3) tt_report(c->name, what, i, &c->rays[i], &c->expect[i], &c->got[i]);
        }
        if (c->expect[i].hit) hits++;
        if (c->expect[i].hit && c->expect[i].t == c->got[i].t) exact_t++;
    }
    CHECK_MSG(bad == 0, "%s / %s: %lu of %d first hits differ from the walk", c->name, what, (unsigned long)bad,
              TT_RAYS);
    CHECK_MSG(exact_t == hits, "%s / %s: t differs from the walk's (within 1e-4) on %lu hits", c->name, what,
              (unsigned long)(hits - exact_t));
    /* a hit takes at least one step (a miss of the box none) */
    if (st) CHECK(st->queries == TT_RAYS && st->hits == hits && st->reads > 0 && st->steps >= hits);
}

static inline void tt_check_flags(tt_checker *c, const char *what)
{
    size_t i, bad = 0;
    for (i = 0; i < TT_RAYS; i++)
        if (c->flags[i] != (uint8_t)c->expect[i].hit && bad++ < 3)
            tt_report(c->name, what, i, &c->rays[i], &c->expect[i], &c->got[i]);
    CHECK_MSG(bad == 0, "%s / %s: %lu any-hit answers differ from the walk", c->name, what, (unsigned long)bad);
}

static inline void tt_check_lookups(tt_checker *c, const char *what, int geometry)
{
    size_t i, bad = 0;
    for (i = 0; i < c->num_cells; i++) {
        uint8_t e = tt_grid_at(c->g, c->cells[3 * i], c->cells[3 * i + 1], c->cells[3 * i + 2]);
        if (geometry && e) e = 1;
        if (e != c->values[i] && bad++ < 3)
            fprintf(stderr, "%s / %s: cell %d %d %d holds %u, lookup says %u\n", c->name, what, c->cells[3 * i],
                    c->cells[3 * i + 1], c->cells[3 * i + 2], e, c->values[i]);
    }
    CHECK_MSG(bad == 0, "%s / %s: %lu lookups differ from the grid", c->name, what, (unsigned long)bad);
}

static inline void tt_run_blob(tt_checker *c, const tt_variant *vr, double *reads_per_ray)
{
    dacvox_dag *dag = tt_build_dag(c->name, c->v, c->n, vr->geometry, vr->leaf_side);
    dacvox_blob_options o;
    dacvox_traversal tr;
    dacvox_trace_stats st;
    dacvox_error err;
    uint32_t *words = NULL;
    size_t num = 0, i;
    CHECK(dag != NULL);
    if (!dag) return;
    dacvox_blob_options_defaults(&o);
    o.force_plain = vr->force_plain;
    o.force_dac = vr->force_dac;
    o.unique_children = vr->unique;
    o.leaf_masks_inline = vr->geometry && vr->leaf_side == 2 ? vr->inline_masks : DACVOX_BLOB_AUTO;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &words, &num, &err), DACVOX_OK);
    dacvox_dag_destroy(dag);
    if (!words) return;
    CHECK_STATUS(dacvox_traversal_init(&tr, words, num, &err), DACVOX_OK);

    memset(&st, 0, sizeof st);
    CHECK_STATUS(dacvox_trace_first_hits(&tr, c->dray, TT_RAYS, c->got, NULL, NULL), DACVOX_OK);
    tt_check_answers(c, vr->name, vr->geometry, NULL);
    /* the counting copy answers the same */
    CHECK_STATUS(dacvox_trace_first_hits(&tr, c->dray, TT_RAYS, c->got, &st, NULL), DACVOX_OK);
    tt_check_answers(c, vr->name, vr->geometry, &st);
    *reads_per_ray = (double)st.reads / TT_RAYS;
    /* single-ray calls answer the same as the array */
    for (i = 0; i < TT_RAYS; i += 97) {
        dacvox_hit h;
        int r = dacvox_trace_first_hit(&tr, c->dray[i].origin, c->dray[i].dir, c->dray[i].t_max, &h);
        CHECK(r == (int)c->got[i].hit && memcmp(&h, &c->got[i], sizeof h) == 0);
        CHECK(dacvox_trace_any_hit(&tr, c->dray[i].origin, c->dray[i].dir, c->dray[i].t_max) == r);
    }
    CHECK_STATUS(dacvox_trace_any_hits(&tr, c->dray, TT_RAYS, c->flags, NULL, NULL), DACVOX_OK);
    tt_check_flags(c, vr->name);
    CHECK_STATUS(dacvox_trace_lookups(&tr, c->cells, c->num_cells, c->values, NULL, NULL), DACVOX_OK);
    tt_check_lookups(c, vr->name, vr->geometry);
    dacvox_free(NULL, words);
}

static inline void tt_run_svdag32(tt_checker *c, double *reads_per_ray)
{
    dacvox_dag *dag = tt_build_dag(c->name, c->v, c->n, 1, 4);
    dv_svdag32 sv;
    dacvox_trace_stats st;
    dacvox_error err;
    CHECK(dag != NULL);
    if (!dag) return;
    CHECK_STATUS(dv_svdag32_build(dag, NULL, &sv, &err), DACVOX_OK);
    dacvox_dag_destroy(dag);
    memset(&st, 0, sizeof st);
    CHECK_STATUS(dv_svdag32_trace_first_hits(&sv, c->dray, TT_RAYS, c->got, NULL), DACVOX_OK);
    tt_check_answers(c, "svdag32", 1, NULL);
    CHECK_STATUS(dv_svdag32_trace_first_hits(&sv, c->dray, TT_RAYS, c->got, &st), DACVOX_OK);
    tt_check_answers(c, "svdag32", 1, &st);
    *reads_per_ray = (double)st.reads / TT_RAYS;
    CHECK_STATUS(dv_svdag32_trace_any_hits(&sv, c->dray, TT_RAYS, c->flags, NULL), DACVOX_OK);
    tt_check_flags(c, "svdag32");
    CHECK_STATUS(dv_svdag32_trace_lookups(&sv, c->cells, c->num_cells, c->values, NULL), DACVOX_OK);
    tt_check_lookups(c, "svdag32", 1);
    dv_svdag32_free(&sv);
}

/* The thesis DAC (from the colour DAG with 2^3 leaves): against the walk, and its first hits
 * equal to the colour blob's in every field, t bit for bit. */
static inline void tt_run_thesis(tt_checker *c, double *reads_per_ray)
{
    dacvox_dag *dag = tt_build_dag(c->name, c->v, c->n, 0, 2);
    dv_thesis_trace th;
    dacvox_trace_stats st;
    dacvox_error err;
    size_t i, differ = 0;
    CHECK(dag != NULL);
    if (!dag) return;
    CHECK_STATUS(dv_thesis_trace_from_dag(dag, NULL, &th, &err), DACVOX_OK);
    CHECK(th.thesis_words == dv_thesis_word_count(dag)); /* the bench's size check predicts it */
    dacvox_dag_destroy(dag);
    if (!th.words) return;
    memset(&st, 0, sizeof st);
    CHECK_STATUS(dv_thesis_trace_first_hits(&th, c->dray, TT_RAYS, c->got, NULL), DACVOX_OK);
    tt_check_answers(c, "thesis", 0, NULL);
    if (c->blob_got) {
        for (i = 0; i < TT_RAYS; i++)
            if (memcmp(&c->got[i], &c->blob_got[i], sizeof c->got[i]) != 0 && differ++ < 3)
                fprintf(stderr, "%s / thesis: ray %lu: hit %u t=%.9g c %u, blob: hit %u t=%.9g c %u\n", c->name,
                        (unsigned long)i, c->got[i].hit, c->got[i].t, c->got[i].color, c->blob_got[i].hit,
                        c->blob_got[i].t, c->blob_got[i].color);
        CHECK_MSG(differ == 0, "%s / thesis: %lu of %d first hits differ from the colour blob's", c->name,
                  (unsigned long)differ, TT_RAYS);
    }
    CHECK_STATUS(dv_thesis_trace_first_hits(&th, c->dray, TT_RAYS, c->got, &st), DACVOX_OK);
    tt_check_answers(c, "thesis", 0, &st);
    *reads_per_ray = (double)st.reads / TT_RAYS;
    CHECK_STATUS(dv_thesis_trace_any_hits(&th, c->dray, TT_RAYS, c->flags, NULL), DACVOX_OK);
    tt_check_flags(c, "thesis");
    CHECK_STATUS(dv_thesis_trace_lookups(&th, c->cells, c->num_cells, c->values, NULL), DACVOX_OK);
    tt_check_lookups(c, "thesis", 0);
    dv_thesis_trace_free(&th);
}

/* all: every layout; else the two defaults (colour and geometry 2^3), SVDAG32 and the thesis DAC. */
static inline void tt_check_scene(const char *name, const dacvox_voxel *v, size_t n, uint64_t seed, int all)
{
    tt_grid g;
    tu_rng rng;
    tt_checker c;
    tt_ray *rays = (tt_ray *)malloc(TT_RAYS * sizeof *rays);
    dacvox_ray *dray = (dacvox_ray *)malloc(TT_RAYS * sizeof *dray);
    tt_hit *expect = (tt_hit *)malloc(TT_RAYS * sizeof *expect);
    dacvox_hit *got = (dacvox_hit *)malloc(TT_RAYS * sizeof *got);
    uint8_t *flags = (uint8_t *)malloc(TT_RAYS);
    size_t i, hits = 0, vi;
    int64_t x, y, z, cells;
    int32_t root[3];
    double reads[TT_NUM_VARIANTS + 2];
    dacvox_hit *blob_got = (dacvox_hit *)malloc(TT_RAYS * sizeof *blob_got);
    dacvox_dag *dag = tt_build_dag(name, v, n, 0, 2);

    CHECK(rays && dray && expect && got && flags && blob_got && dag && tt_grid_init(&g, v, n));
    if (!rays || !dray || !expect || !got || !flags || !blob_got || !dag || !g.cells) return;
    /* every layout of the same cells has the same root corner: the crossing times' reference */
    dacvox_dag_origin(dag, root);
    dacvox_dag_destroy(dag);
    tu_rng_seed(&rng, seed);
    tt_make_rays(&rng, &g, v, n, rays, TT_RAYS);
    for (i = 0; i < TT_RAYS; i++) {
        memcpy(dray[i].origin, rays[i].o, sizeof rays[i].o);
        memcpy(dray[i].dir, rays[i].d, sizeof rays[i].d);
        dray[i].t_max = rays[i].t_max;
        CHECK(tt_dda(&g, root, &rays[i], &expect[i]) >= 0);
        hits += (size_t)expect[i].hit;
    }
    /* lookups: every cell of the box and a border of 2 when that is at most TT_LOOKUPS cells,
     * else TT_LOOKUPS of them at random, half of them on voxels */
    cells = (g.size[0] + 4) * (g.size[1] + 4) * (g.size[2] + 4);
    c.cells = (int32_t *)malloc(TT_LOOKUPS * 3 * sizeof(int32_t));
    c.values = (uint8_t *)malloc(TT_LOOKUPS);
    CHECK(c.cells && c.values);
    if (!c.cells || !c.values) return;
    c.num_cells = 0;
    if (cells <= TT_LOOKUPS) {
        for (z = (int64_t)g.min[2] - 2; z <= (int64_t)g.max[2] + 2; z++)
            for (y = (int64_t)g.min[1] - 2; y <= (int64_t)g.max[1] + 2; y++)
                for (x = (int64_t)g.min[0] - 2; x <= (int64_t)g.max[0] + 2; x++) {
                    if (x < INT32_MIN || x > INT32_MAX || y < INT32_MIN || y > INT32_MAX || z < INT32_MIN ||
                        z > INT32_MAX)
                        continue; /* the border of a box at the edge of the int32 range */
                    c.cells[3 * c.num_cells] = (int32_t)x;
                    c.cells[3 * c.num_cells + 1] = (int32_t)y;
                    c.cells[3 * c.num_cells + 2] = (int32_t)z;
                    c.num_cells++;
                }
    } else {
        for (; c.num_cells < TT_LOOKUPS; c.num_cells++) {
            int a;
            for (a = 0; a < 3; a++)
                c.cells[3 * c.num_cells + a] = (int32_t)(g.min[a] + (int64_t)tu_rng_below(&rng, (uint32_t)g.size[a]));
            if (c.num_cells % 2) {
                const dacvox_voxel *p = &v[tu_rng_below(&rng, (uint32_t)n)];
                c.cells[3 * c.num_cells] = p->x;
                c.cells[3 * c.num_cells + 1] = p->y;
                c.cells[3 * c.num_cells + 2] = p->z;
            }
        }
    }
    c.name = name;
    c.v = v;
    c.n = n;
    c.g = &g;
    c.rays = rays;
    c.dray = dray;
    c.expect = expect;
    c.got = got;
    c.flags = flags;
    c.blob_got = NULL;
    memset(reads, 0, sizeof reads);
    for (vi = 0; vi < TT_NUM_VARIANTS; vi++)
        if (all || vi == 0 || vi == 4) {
            tt_run_blob(&c, &TT_VARIANTS[vi], &reads[vi]);
            if (vi == 0) { /* the default colour blob: the thesis DAC must answer the same */
                memcpy(blob_got, got, TT_RAYS * sizeof *got);
                c.blob_got = blob_got;
            }
        }
    tt_run_svdag32(&c, &reads[TT_NUM_VARIANTS]);
    tt_run_thesis(&c, &reads[TT_NUM_VARIANTS + 1]);
    printf("%-24s %8lu voxels, %5lu/%d hits; reads/ray: colour 2^3 %.1f, geometry 2^3 %.1f, svdag32 %.1f, "
           "thesis DAC %.1f\n",
           name, (unsigned long)n, (unsigned long)hits, TT_RAYS, reads[0], reads[4], reads[TT_NUM_VARIANTS],
           reads[TT_NUM_VARIANTS + 1]);
    free(c.cells);
    free(c.values);
    tt_grid_free(&g);
    free(rays);
    free(dray);
    free(expect);
    free(got);
    free(blob_got);
    free(flags);
}

#endif
