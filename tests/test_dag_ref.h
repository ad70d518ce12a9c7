/* Brute-force references for the DAG tests, written without the builder's ideas (no Morton
 * codes, no hashing, no streaming): a dense grid of the root cube, every aligned cube of every
 * level serialised as its raw cell bytes, and the exact set of distinct non-empty strings per
 * level. Two subtrees are one DAG node exactly when their cubes hold the same bytes, so the set
 * sizes are the node counts the builder must produce. Also reference counts (distinct parents x
 * octants), and a comparison of two internal DAGs field by field. */
#ifndef DACVOX_TEST_DAG_REF_H
#define DACVOX_TEST_DAG_REF_H

#include "dag.h"
#include "harness.h"

#include <stdlib.h>
#include <string.h>

typedef struct ref_grid {
    int32_t origin[3];
    uint32_t levels; /* L */
    uint32_t side;   /* 2^L */
    uint8_t *cells;  /* side^3, x fastest; 0 empty; geometry mode stores 1 */
} ref_grid;

static inline uint32_t ref_levels_for(uint64_t largest, uint32_t leaf_log2)
{
    uint32_t l = 0;
    while (((uint64_t)1 << l) < largest) l++;
    return l < leaf_log2 + 1 ? leaf_log2 + 1 : l;
}

/* The grid of voxels (applied in order: the last of a cell wins) in the root cube at origin. */
static inline void ref_grid_make(ref_grid *g, const dacvox_voxel *v, size_t n, const int32_t origin[3], uint32_t levels,
                          int geometry_only)
{
    size_t i, side;
    g->levels = levels;
    g->side = 1u << levels;
    side = g->side;
    memcpy(g->origin, origin, sizeof g->origin);
    g->cells = (uint8_t *)calloc(side * side * side, 1);
    for (i = 0; i < n; i++) {
        size_t x = (size_t)(v[i].x - origin[0]), y = (size_t)(v[i].y - origin[1]), z = (size_t)(v[i].z - origin[2]);
        g->cells[x + side * (y + side * z)] = geometry_only ? 1 : v[i].c;
    }
}

/* The grid of a voxel-stream build: origin = bbox min, L from the bbox's largest side. */
static inline void ref_grid_from_voxels(ref_grid *g, const dacvox_voxel *v, size_t n, uint32_t leaf_log2, int geometry_only)
{
    int32_t lo[3] = {v[0].x, v[0].y, v[0].z}, hi[3] = {v[0].x, v[0].y, v[0].z};
    uint64_t largest = 1;
    size_t i;
    int a;
    for (i = 0; i < n; i++) {
        const int32_t p[3] = {v[i].x, v[i].y, v[i].z};
        for (a = 0; a < 3; a++) {
            if (p[a] < lo[a]) lo[a] = p[a];
            if (p[a] > hi[a]) hi[a] = p[a];
        }
    }
    for (a = 0; a < 3; a++)
        if ((uint64_t)(hi[a] - lo[a]) + 1 > largest) largest = (uint64_t)(hi[a] - lo[a]) + 1;
    ref_grid_make(g, v, n, lo, ref_levels_for(largest, leaf_log2), geometry_only);
}

static inline void ref_grid_free(ref_grid *g) { free(g->cells); }

static size_t ref_string_len;
static inline int ref_cmp_strings(const void *a, const void *b)
{
    return memcmp(*(const uint8_t *const *)a, *(const uint8_t *const *)b, ref_string_len);
}

/* The cube of side s at (x, y, z) of a cube string of side big, copied into out (x fastest). */
static inline int ref_extract(const uint8_t *src, uint32_t big, uint32_t x, uint32_t y, uint32_t z, uint32_t s, uint8_t *out)
{
    uint32_t i, j, k;
    int any = 0;
    for (k = 0; k < s; k++)
        for (j = 0; j < s; j++)
            for (i = 0; i < s; i++) {
                uint8_t c = src[(size_t)(x + i) + (size_t)big * ((y + j) + (size_t)big * (z + k))];
                out[i + (size_t)s * (j + (size_t)s * k)] = c;
                any |= c != 0;
            }
    return any;
}

/* Per level, the distinct non-empty cube strings: count and reference counts. */
typedef struct ref_level {
    uint32_t count;
    uint32_t *refs; /* [count], sorted descending */
} ref_level;

typedef struct ref_dag {
    uint32_t levels, depths; /* depths = inner levels + 1 (the leaves) */
    ref_level *level;        /* [depths]; the last is the leaves */
} ref_dag;

static inline int ref_cmp_desc(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? 1 : x > y ? -1 : 0;
}

/* Sorts the strings and drops repeats; returns the distinct count (strings compacted in place). */
static inline size_t ref_unique(uint8_t **s, size_t n, size_t len)
{
    size_t i, out = 0;
    ref_string_len = len;
    qsort(s, n, sizeof *s, ref_cmp_strings);
    for (i = 0; i < n; i++)
        if (out == 0 || memcmp(s[out - 1], s[i], len) != 0) s[out++] = s[i];
        else free(s[i]);
    return out;
}

static inline void ref_dag_build(ref_dag *r, const ref_grid *g, uint32_t leaf_log2)
{
    uint32_t d, depths = g->levels - leaf_log2 + 1;
    uint8_t **distinct = NULL;
    size_t ndistinct = 0;
    r->levels = g->levels;
    r->depths = depths;
    r->level = (ref_level *)calloc(depths, sizeof *r->level);
    for (d = 0; d < depths; d++) {
        uint32_t s = g->side >> d, per = 1u << d, x, y, z;
        size_t len = (size_t)s * s * s, n = 0, i, j;
        uint8_t **strs = (uint8_t **)malloc(sizeof(uint8_t *) * (size_t)per * per * per);
        for (z = 0; z < per; z++)
            for (y = 0; y < per; y++)
                for (x = 0; x < per; x++) {
                    uint8_t *buf = (uint8_t *)malloc(len);
                    if (ref_extract(g->cells, g->side, x * s, y * s, z * s, s, buf)) strs[n++] = buf;
                    else free(buf);
                }
        n = ref_unique(strs, n, len);
        r->level[d].count = (uint32_t)n;
        r->level[d].refs = (uint32_t *)calloc(n ? n : 1, sizeof(uint32_t));
        if (d == 0) {
            if (n) r->level[0].refs[0] = 1;
        } else {
            /* A child's reference count: the octants of distinct parents that hold it. */
            uint32_t ps = s * 2, c;
            uint8_t *child = (uint8_t *)malloc(len);
            for (i = 0; i < ndistinct; i++)
                for (c = 0; c < 8; c++) {
                    uint8_t **hit;
                    if (!ref_extract(distinct[i], ps, (c & 1) * s, (c >> 1 & 1) * s, (c >> 2 & 1) * s, s, child))
                        continue;
                    ref_string_len = len;
                    hit = (uint8_t **)bsearch(&child, strs, n, sizeof *strs, ref_cmp_strings);
                    if (hit) r->level[d].refs[hit - strs]++;
                }
            free(child);
            qsort(r->level[d].refs, n, sizeof(uint32_t), ref_cmp_desc);
        }
        for (j = 0; j < ndistinct; j++) free(distinct[j]);
        free(distinct);
        distinct = strs;
        ndistinct = n;
    }
    for (d = 0; d < ndistinct; d++) free(distinct[d]);
    free(distinct);
}

static inline void ref_dag_free(ref_dag *r)
{
    uint32_t d;
    for (d = 0; d < r->depths; d++) free(r->level[d].refs);
    free(r->level);
}

/* Everything the reference fixes: per-level counts and reference counts, plus the canonical
 * order rule (descending refs, ties by first use in the level above). Returns failures. */
static inline int ref_check_dag(const dv_dag *dag, const ref_dag *r, const char *what)
{
    int fails = 0;
    uint32_t d, i;
    if (dag->levels != r->levels || dag->inner_levels + 1 != r->depths) {
        fprintf(stderr, "%s: levels %u/%u, reference %u/%u\n", what, dag->levels, dag->inner_levels, r->levels,
                r->depths - 1);
        return 1;
    }
    for (d = 0; d < r->depths; d++) {
        int leaves = d == dag->inner_levels;
        uint32_t n = leaves ? dag->leaf_count : dag->level[d].count;
        const uint32_t *refs = leaves ? dag->leaf_refs : dag->level[d].refs;
        if (n != r->level[d].count) {
            fprintf(stderr, "%s: depth %u has %u nodes, reference %u\n", what, d, n, r->level[d].count);
            fails++;
            continue;
        }
        for (i = 0; i < n; i++)
            if (refs[i] != r->level[d].refs[i]) {
                fprintf(stderr, "%s: depth %u node %u refs %u, reference %u\n", what, d, i, refs[i],
                        r->level[d].refs[i]);
                fails++;
                break;
            }
        if (d > 0) {
            /* Recount from the pointers above and check the tie rule. */
            const dv_dag_level *up = &dag->level[d - 1];
            uint32_t *seen = (uint32_t *)calloc(n, sizeof(uint32_t)), *first = (uint32_t *)malloc(n * sizeof(uint32_t));
            uint32_t p;
            for (p = 0; p < up->first[up->count]; p++) {
                uint32_t c = up->children[p];
                if (c >= n) {
                    fails++;
                    break;
                }
                if (seen[c]++ == 0) first[c] = p;
            }
            for (i = 0; i < n; i++) {
                if (seen[i] != refs[i]) fails++;
                if (i > 0 && refs[i] == refs[i - 1] && first[i] < first[i - 1]) {
                    fprintf(stderr, "%s: depth %u nodes %u, %u tie but are out of first-use order\n", what, d, i - 1, i);
                    fails++;
                }
                if (i > 0 && refs[i] > refs[i - 1]) fails++;
            }
            free(seen);
            free(first);
        }
    }
    for (d = 0; d < dag->inner_levels; d++) {
        const dv_dag_level *lv = &dag->level[d];
        for (i = 0; i < lv->count; i++)
            if (!lv->masks[i] || lv->first[i + 1] - lv->first[i] != (uint32_t)dv_popcount32(lv->masks[i])) {
                fails++;
                break;
            }
    }
    return fails;
}

/* The DAG's cells equal the grid's, cell by cell over the root cube. */
static inline int ref_check_cells(const dv_dag *dag, const ref_grid *g)
{
    uint32_t x, y, z, s = g->side;
    int fails = 0;
    for (z = 0; z < s; z++)
        for (y = 0; y < s; y++)
            for (x = 0; x < s; x++) {
                uint8_t want = g->cells[x + (size_t)s * (y + (size_t)s * z)], got;
                int64_t wx = (int64_t)g->origin[0] + x, wy = (int64_t)g->origin[1] + y, wz = (int64_t)g->origin[2] + z;
                if (wx > INT32_MAX || wy > INT32_MAX || wz > INT32_MAX) continue; /* no cell there */
                got = dv_dag_lookup(dag, (int32_t)wx, (int32_t)wy, (int32_t)wz);
                if (want != got && fails++ < 3)
                    fprintf(stderr, "cell (%u, %u, %u): got %u, want %u\n", x, y, z, got, want);
            }
    return fails;
}

/* Bit-for-bit equality of two DAGs (everything but the memory figures). */
static inline int ref_same_dag(const dv_dag *a, const dv_dag *b)
{
    uint32_t d;
    if (a->levels != b->levels || a->leaf_log2 != b->leaf_log2 || a->inner_levels != b->inner_levels ||
        a->geometry_only != b->geometry_only || memcmp(a->origin, b->origin, sizeof a->origin) ||
        a->voxel_count != b->voxel_count || a->leaf_count != b->leaf_count || a->leaf_bytes != b->leaf_bytes)
        return 0;
    if (a->voxel_count &&
        (memcmp(a->bbox_min, b->bbox_min, sizeof a->bbox_min) || memcmp(a->bbox_max, b->bbox_max, sizeof a->bbox_max)))
        return 0;
    for (d = 0; d < a->inner_levels; d++) {
        const dv_dag_level *x = &a->level[d], *y = &b->level[d];
        if (x->count != y->count || memcmp(x->masks, y->masks, x->count) ||
            memcmp(x->first, y->first, (x->count + 1) * sizeof(uint32_t)) ||
            memcmp(x->children, y->children, x->first[x->count] * sizeof(uint32_t)) ||
            memcmp(x->refs, y->refs, x->count * sizeof(uint32_t)))
            return 0;
    }
    return memcmp(a->leaves, b->leaves, (size_t)a->leaf_count * a->leaf_bytes) == 0 &&
           memcmp(a->leaf_refs, b->leaf_refs, a->leaf_count * sizeof(uint32_t)) == 0;
}

/* Voxel sets equal: both sorted by (x, y, z) and deduplicated (last wins) by the reference. */
static inline int ref_cmp_voxel(const void *pa, const void *pb)
{
    const dacvox_voxel *a = (const dacvox_voxel *)pa, *b = (const dacvox_voxel *)pb;
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    if (a->y != b->y) return a->y < b->y ? -1 : 1;
    if (a->z != b->z) return a->z < b->z ? -1 : 1;
    return 0;
}

/* The distinct cells of v (the last of a cell wins), sorted by (x, y, z); caller frees. */
static inline dacvox_voxel *ref_unique_voxels(const dacvox_voxel *v, size_t n, int geometry_only, size_t *out_n)
{
    dacvox_voxel *u = (dacvox_voxel *)malloc((n + 1) * sizeof *u); /* + 1: never malloc(0) */
    size_t i, m = 0;
    /* Tag with the input position so the stable "last wins" survives qsort. */
    for (i = 0; i < n; i++) {
        u[i] = v[i];
        u[i].reserved[0] = (uint8_t)(i & 0xFF);
        u[i].reserved[1] = (uint8_t)(i >> 8 & 0xFF);
        u[i].reserved[2] = (uint8_t)(i >> 16 & 0xFF);
    }
    qsort(u, n, sizeof *u, ref_cmp_voxel);
    for (i = 0; i < n; i++) {
        size_t j = i, best = i;
        uint32_t best_pos = 0;
        for (; j < n && ref_cmp_voxel(&u[j], &u[i]) == 0; j++) {
            uint32_t pos = (uint32_t)u[j].reserved[0] | (uint32_t)u[j].reserved[1] << 8 | (uint32_t)u[j].reserved[2] << 16;
            if (j == i || pos > best_pos) best = j, best_pos = pos;
        }
        u[m] = u[best];
        u[m].reserved[0] = u[m].reserved[1] = u[m].reserved[2] = 0;
        if (geometry_only) u[m].c = 1;
        m++;
        i = j - 1;
    }
    *out_n = m;
    return u;
}

#endif
