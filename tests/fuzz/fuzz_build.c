/* libFuzzer target for the builder and encoder: the input becomes a small voxel set (at most
 * MAX_VOXELS voxels inside a box of side at most 2^7, placed anywhere in int32 space), which is
 * built in both modes with 2^3 and 4^3 leaves, encoded with layout choices taken from the input,
 * validated and decoded. The decoded cells must be exactly the input's (last voxel of a cell
 * wins; colour 1 in geometry-only mode), found by an independent sort, and the same cells built
 * brick by brick (bricks of 1, 2 or 4 leaves, scrambled order) over their bounding box must
 * encode to the same bytes; else abort (a finding).
 *
 * Input: byte 0 box side exponent (low 3 bits) and layout flags, bytes 1..12 the corner
 * (three int32), then 4 bytes per voxel: x, y, z (modulo the side) and the colour (0 -> 1). */
#include "dacvox/dacvox.h"

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define MAX_VOXELS 1024

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int cmp_cell(const void *a, const void *b)
{
    const dacvox_voxel *p = (const dacvox_voxel *)a, *q = (const dacvox_voxel *)b;
    if (p->x != q->x) return p->x < q->x ? -1 : 1;
    if (p->y != q->y) return p->y < q->y ? -1 : 1;
    if (p->z != q->z) return p->z < q->z ? -1 : 1;
    return 0;
}

/* Bricks of the brick build: side and grid origin, and a scrambled order of the bricks. */
static uint32_t brick_side;
static int32_t brick_lo[3];

static void brick_corner(const dacvox_voxel *v, int32_t corner[3])
{
    const int32_t c[3] = {v->x, v->y, v->z};
    int k;
    for (k = 0; k < 3; k++)
        corner[k] = (int32_t)((int64_t)brick_lo[k] + ((int64_t)c[k] - brick_lo[k]) / brick_side * brick_side);
}

static uint32_t brick_key(const dacvox_voxel *v)
{
    int32_t c[3];
    uint32_t h;
    brick_corner(v, c);
    h = (uint32_t)c[0] * 0x9E3779B1u ^ (uint32_t)c[1] * 0x85EBCA77u ^ (uint32_t)c[2] * 0xC2B2AE3Du;
    return h ^ (h >> 15);
}

static int cmp_brick(const void *a, const void *b)
{
    const dacvox_voxel *p = (const dacvox_voxel *)a, *q = (const dacvox_voxel *)b;
    int32_t cp[3], cq[3];
    uint32_t kp = brick_key(p), kq = brick_key(q);
    int k;
    if (kp != kq) return kp < kq ? -1 : 1;
    brick_corner(p, cp);
    brick_corner(q, cq);
    for (k = 0; k < 3; k++)
        if (cp[k] != cq[k]) return cp[k] < cq[k] ? -1 : 1;
    return 0;
}

/* The expected decode: one voxel per cell, the last given wins, sorted by (x, y, z). The
 * voxels' reserved bytes carry the input position so that a stable order is not needed. */
static size_t reference(const dacvox_voxel *in, size_t n, int geometry, dacvox_voxel *out)
{
    size_t i, m = 0;
    for (i = 0; i < n; i++) {
        out[i] = in[i];
        out[i].reserved[0] = (uint8_t)(i & 0xff);
        out[i].reserved[1] = (uint8_t)(i >> 8);
    }
    qsort(out, n, sizeof *out, cmp_cell);
    for (i = 0; i < n; i++) {
        unsigned pos = out[i].reserved[0] | (unsigned)out[i].reserved[1] << 8;
        if (m && !cmp_cell(&out[m - 1], &out[i])) {
            unsigned prev = out[m - 1].reserved[0] | (unsigned)out[m - 1].reserved[1] << 8;
            if (pos > prev) out[m - 1] = out[i];
        } else
            out[m++] = out[i];
    }
    for (i = 0; i < m; i++) {
        memset(out[i].reserved, 0, sizeof out[i].reserved);
        if (geometry) out[i].c = 1;
    }
    return m;
}

/* Builds sorted distinct cells brick by brick (add_sparse per brick of side `side`, bricks in
 * a scrambled order) over an extent that is exactly their bounding box. */
static dacvox_dag *build_bricks(const dacvox_voxel *cells, size_t m, const dacvox_build_options *bo, uint32_t side)
{
    static dacvox_voxel sorted[MAX_VOXELS];
    int32_t lo[3], hi[3];
    dacvox_dag_builder *b = NULL;
    dacvox_dag *dag = NULL;
    size_t i, start;
    int k;
    for (k = 0; k < 3; k++) {
        lo[k] = INT32_MAX;
        hi[k] = INT32_MIN;
    }
    for (i = 0; i < m; i++) {
        const int32_t c[3] = {cells[i].x, cells[i].y, cells[i].z};
        for (k = 0; k < 3; k++) {
            if (c[k] < lo[k]) lo[k] = c[k];
            if (c[k] > hi[k]) hi[k] = c[k];
        }
    }
    brick_side = side;
    memcpy(brick_lo, lo, sizeof lo);
    memcpy(sorted, cells, m * sizeof *cells);
    qsort(sorted, m, sizeof *sorted, cmp_brick);
    if (dacvox_dag_builder_create(lo, hi, side, bo, &b, NULL) != DACVOX_OK) abort();
    for (start = 0; start < m; start = i) {
        int32_t corner[3];
        brick_corner(&sorted[start], corner);
        for (i = start + 1; i < m && !cmp_brick(&sorted[start], &sorted[i]); i++) {
        }
        if (dacvox_dag_builder_add_sparse(b, corner[0], corner[1], corner[2], sorted + start, i - start, NULL) !=
            DACVOX_OK)
            abort();
    }
    if (dacvox_dag_builder_finish(b, &dag, NULL) != DACVOX_OK) abort();
    dacvox_dag_builder_destroy(b);
    return dag;
}

static void check(const dacvox_voxel *vox, size_t n, const dacvox_voxel *expect, size_t m, int geometry,
                  uint32_t leaf, uint8_t flags)
{
    dacvox_build_options bo;
    dacvox_blob_options o;
    dacvox_dag *dag = NULL;
    uint32_t *w = NULL;
    size_t nw = 0, i;
    dacvox_voxel *out = NULL;
    uint64_t count = 0;
    dacvox_status s;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    bo.leaf_side = leaf;
    dacvox_blob_options_defaults(&o);
    o.force_plain = (flags >> 3) & 1;
    o.force_dac = !o.force_plain && ((flags >> 4) & 1);
    o.unique_children = (dacvox_blob_choice)((flags >> 5) % 3);
    o.leaf_masks_inline = geometry && leaf == 2 ? (dacvox_blob_choice)((flags >> 6) % 3) : DACVOX_BLOB_AUTO;
    o.read_cost = (flags & 0x80) ? 4.0 : 0.0;
    if (dacvox_dag_build_voxels(vox, n, &bo, &dag, NULL) != DACVOX_OK) abort();
    if (dacvox_dag_voxel_count(dag) != m) abort();
    s = dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &nw, NULL);
    dacvox_dag_destroy(dag);
    if (s != DACVOX_OK) abort();
    if (m) {
        /* the same cells through the brick builder over their bounding box: the same blob */
        uint32_t *wb = NULL;
        size_t nwb = 0;
        dag = build_bricks(expect, m, &bo, leaf << ((flags >> 3) % 3));
        if (dacvox_blob_encode(dag, NULL, NULL, 0, &o, &wb, &nwb, NULL) != DACVOX_OK) abort();
        dacvox_dag_destroy(dag);
        if (nwb != nw || memcmp(wb, w, nw * 4)) abort();
        dacvox_free(NULL, wb);
    }
    if (dacvox_blob_validate(w, nw, NULL) != DACVOX_OK) abort();
    if (dacvox_blob_decode_voxels(w, nw, NULL, &out, &count, NULL) != DACVOX_OK) abort();
    if (count != m) abort();
    for (i = 0; i < m; i++) {
        if (cmp_cell(&out[i], &expect[i]) || out[i].c != expect[i].c) abort();
        if (dacvox_blob_lookup(w, expect[i].x, expect[i].y, expect[i].z) != expect[i].c) abort();
    }
    dacvox_free(NULL, out);
    dacvox_free(NULL, w);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    dacvox_voxel vox[MAX_VOXELS], expect[MAX_VOXELS];
    uint32_t side, corner[3];
    size_t n, i, m;
    int k, geometry;
    if (size < 13) return 0;
    side = 1u << (data[0] & 7);
    for (k = 0; k < 3; k++)
        corner[k] = (uint32_t)data[1 + 4 * k] | (uint32_t)data[2 + 4 * k] << 8 | (uint32_t)data[3 + 4 * k] << 16 |
                    (uint32_t)data[4 + 4 * k] << 24;
    n = (size - 13) / 4;
    if (n > MAX_VOXELS) n = MAX_VOXELS;
    for (i = 0; i < n; i++) {
        const uint8_t *p = data + 13 + 4 * i;
        uint32_t c[3];
        for (k = 0; k < 3; k++) {
            /* keep the box inside int32 (wrapping in uint32, then clamped below the top) */
            uint32_t base = corner[k] > UINT32_MAX - side ? UINT32_MAX - side : corner[k];
            c[k] = base + p[k] % side;
        }
        /* uint32 [0, 2^32) onto int32 [-2^31, 2^31) */
        vox[i].x = (int32_t)((int64_t)c[0] - INT64_C(2147483648));
        vox[i].y = (int32_t)((int64_t)c[1] - INT64_C(2147483648));
        vox[i].z = (int32_t)((int64_t)c[2] - INT64_C(2147483648));
        vox[i].c = p[3] ? p[3] : 1;
        memset(vox[i].reserved, 0, sizeof vox[i].reserved);
    }
    for (geometry = 0; geometry < 2; geometry++) {
        m = reference(vox, n, geometry, expect);
        check(vox, n, expect, m, geometry, 2, data[0]);
        check(vox, n, expect, m, geometry, 4, data[0]);
    }
    return 0;
}
