/* References and ray sets for the traversal tests (test_traverse_*.c, test_gpu_*.c):
 *   - a dense grid of a voxel set and a brute-force Amanatides-Woo walk over it, written
 *     independently of the traversal: it steps cell by cell from the ray's origin cell, with
 *     the crossing times of the documented rule (glsl/README.md) and x-before-y-before-z ties;
 *   - ray sets that stress it: origins around and inside the box, axis-aligned, lattice
 *     (through edges and corners), grazing, subnormal, on faces, aimed at voxels;
 *   - building the blob variants of one voxel set.
 * Header-only (static inline) so every test executable can take what it needs. */
#ifndef DACVOX_TEST_TRAVERSE_REF_H
#define DACVOX_TEST_TRAVERSE_REF_H

#include "dacvox/dacvox.h"
#include "harness.h"

#include <float.h>
#include <math.h>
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

#endif
