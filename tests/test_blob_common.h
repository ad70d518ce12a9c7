/* Helpers shared by the blob tests: scenes, a sort/compare reference for voxel streams, a hash
 * map of cells (the lookup oracle), and a one-call encoder. Header-only (static inline). */
#ifndef DACVOX_TEST_BLOB_COMMON_H
#define DACVOX_TEST_BLOB_COMMON_H

#include "harness.h"

#include <stdlib.h>
#include <string.h>

/* A voxel set under test: cells, a palette. */
typedef struct tb_scene {
    dacvox_voxel *v;
    size_t n;
    const char *name;
} tb_scene;

static inline int tb_cmp_voxel(const void *pa, const void *pb)
{
    const dacvox_voxel *a = (const dacvox_voxel *)pa, *b = (const dacvox_voxel *)pb;
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    if (a->y != b->y) return a->y < b->y ? -1 : 1;
    if (a->z != b->z) return a->z < b->z ? -1 : 1;
    return 0;
}

typedef struct tb_tagged {
    dacvox_voxel v;
    size_t pos; /* input position: the last voxel of a cell wins */
} tb_tagged;

static inline int tb_cmp_tagged(const void *pa, const void *pb)
{
    const tb_tagged *a = (const tb_tagged *)pa, *b = (const tb_tagged *)pb;
    int c = tb_cmp_voxel(&a->v, &b->v);
    if (c) return c;
    return a->pos < b->pos ? -1 : a->pos > b->pos;
}

/* Sorted copy with duplicate cells removed (the last of a cell wins, as the builder does);
 * in geometry mode every colour becomes 1. Caller frees. */
static inline dacvox_voxel *tb_reference(const dacvox_voxel *v, size_t n, int geometry, size_t *out_n)
{
    tb_tagged *t = (tb_tagged *)malloc(n ? n * sizeof *t : 1);
    dacvox_voxel *r = (dacvox_voxel *)malloc(n ? n * sizeof *r : 1);
    size_t i, k = 0;
    for (i = 0; i < n; i++) {
        t[i].v = v[i];
        t[i].v.reserved[0] = t[i].v.reserved[1] = t[i].v.reserved[2] = 0;
        t[i].pos = i;
    }
    qsort(t, n, sizeof *t, tb_cmp_tagged);
    for (i = 0; i < n; i++) {
        if (i + 1 < n && tb_cmp_voxel(&t[i].v, &t[i + 1].v) == 0) continue; /* a later one follows */
        r[k] = t[i].v;
        if (geometry) r[k].c = 1;
        k++;
    }
    free(t);
    *out_n = k;
    return r;
}

/* 1 when a and b hold the same voxels (both sorted by (x, y, z)). Reports the first mismatch. */
static inline int tb_same_voxels(const dacvox_voxel *a, size_t na, const dacvox_voxel *b, size_t nb, const char *what)
{
    size_t i;
    if (na != nb) {
        fprintf(stderr, "%s: %lu voxels, expected %lu\n", what, (unsigned long)na, (unsigned long)nb);
        return 0;
    }
    for (i = 0; i < na; i++)
        if (tb_cmp_voxel(&a[i], &b[i]) || a[i].c != b[i].c) {
            fprintf(stderr, "%s: voxel %lu is (%d %d %d %u), expected (%d %d %d %u)\n", what, (unsigned long)i, a[i].x,
                    a[i].y, a[i].z, a[i].c, b[i].x, b[i].y, b[i].z, b[i].c);
            return 0;
        }
    return 1;
}

/* Open-addressing map cell -> colour: the lookup oracle. */
typedef struct tb_map {
    uint64_t *keys; /* 0 = free; else key + 1 */
    uint8_t *vals;
    size_t mask;
} tb_map;

static inline uint64_t tb_key(int32_t x, int32_t y, int32_t z)
{
    return ((uint64_t)(uint32_t)x * 0x9E3779B97F4A7C15ull) ^ ((uint64_t)(uint32_t)y * 0xC2B2AE3D27D4EB4Full) ^
           ((uint64_t)(uint32_t)z * 0x165667B19E3779F9ull);
}

/* The exact identity of a cell, for equality (the hash above only picks the slot). */
static inline int tb_slot_is(const tb_map *m, size_t s, const dacvox_voxel *cells, int32_t x, int32_t y, int32_t z)
{
    const dacvox_voxel *c = &cells[m->keys[s] - 1];
    return c->x == x && c->y == y && c->z == z;
}

/* Builds the map over cells[0, n) (distinct cells); keys[] hold index + 1 into cells. */
static inline void tb_map_build(tb_map *m, const dacvox_voxel *cells, size_t n)
{
    size_t cap = 16, i;
    while (cap < 2 * n + 16) cap <<= 1;
    m->keys = (uint64_t *)calloc(cap, sizeof *m->keys);
    m->vals = (uint8_t *)calloc(cap, 1);
    m->mask = cap - 1;
    for (i = 0; i < n; i++) {
        size_t s = (size_t)tb_key(cells[i].x, cells[i].y, cells[i].z) & m->mask;
        while (m->keys[s]) s = (s + 1) & m->mask;
        m->keys[s] = i + 1;
        m->vals[s] = cells[i].c;
    }
}

static inline uint32_t tb_map_get(const tb_map *m, const dacvox_voxel *cells, int32_t x, int32_t y, int32_t z)
{
    size_t s = (size_t)tb_key(x, y, z) & m->mask;
    while (m->keys[s]) {
        if (tb_slot_is(m, s, cells, x, y, z)) return m->vals[s];
        s = (s + 1) & m->mask;
    }
    return 0;
}

static inline void tb_map_free(tb_map *m)
{
    free(m->keys);
    free(m->vals);
}

/* Random voxels: n cells in a box of side `side` from `lo`, colours 1..colours. */
static inline dacvox_voxel *tb_random_voxels(tu_rng *r, size_t n, int32_t lo, uint32_t side, uint32_t colours)
{
    dacvox_voxel *v = (dacvox_voxel *)calloc(n ? n : 1, sizeof *v);
    size_t i;
    for (i = 0; i < n; i++) {
        v[i].x = lo + (int32_t)tu_rng_below(r, side);
        v[i].y = lo + (int32_t)tu_rng_below(r, side);
        v[i].z = lo + (int32_t)tu_rng_below(r, side);
        v[i].c = (uint8_t)(1 + tu_rng_below(r, colours));
    }
    return v;
}

/* Build + encode with the given mode, leaf side and blob options (NULL = defaults). */
static inline dacvox_status tb_encode(const dacvox_voxel *v, size_t n, int geometry, uint32_t leaf_side,
                                      const dacvox_blob_options *o, uint32_t **words, size_t *nwords)
{
    dacvox_build_options bo;
    dacvox_error e;
    dacvox_status s;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    bo.leaf_side = leaf_side;
    s = dacvox_blob_from_voxels(v, n, NULL, &bo, o, words, nwords, &e);
    if (s != DACVOX_OK) fprintf(stderr, "encode: %s\n", e.message);
    return s;
}

/* A blob layout under test: mode, leaf side and the encoder's choices. */
typedef struct tb_layout {
    const char *name;
    int geometry;
    uint32_t leaf_side;
    int force_dac;
    dacvox_blob_choice unique_children, leaf_masks_inline;
} tb_layout;

/* tb_encode with the layout's options. */
static inline dacvox_status tb_encode_layout(const dacvox_voxel *v, size_t n, const tb_layout *lo, uint32_t **words,
                                             size_t *nwords)
{
    dacvox_blob_options o;
    dacvox_blob_options_defaults(&o);
    o.force_dac = lo->force_dac;
    o.unique_children = lo->unique_children;
    o.leaf_masks_inline = lo->leaf_masks_inline;
    return tb_encode(v, n, lo->geometry, lo->leaf_side, &o, words, nwords);
}

#endif
