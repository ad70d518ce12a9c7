/* Kampe SVDAG32: conversion from a leaf-side-4 geometry DAG, size, point lookup and the decode
 * back to cells. The layout is in baseline.h. A node's word offset follows from the DAG alone:
 * node i of a level starts after the i headers and first[i] pointers before it, so the
 * conversion needs no table besides the output. */
#include "baseline.h"

#include <string.h>

#define WHERE "svdag32"

dacvox_status dv_svdag32_build(const dv_dag *dag, const dacvox_allocator *a, dv_svdag32 *out, dacvox_error *err)
{
    uint64_t total = DV_SVDAG32_HEADER_WORDS, inner = 0;
    uint64_t base[DACVOX_DAG_MAX_LEVELS + 1];
    uint32_t *w, d, i, k, c;

    memset(out, 0, sizeof *out);
    if (!dag)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET, "NULL DAG");
    if (!dag->geometry_only || (dag->levels > 0 && dag->leaf_log2 != 2))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET,
                        "SVDAG32 needs a geometry-only DAG with 4^3 leaves (got leaf side %u, %s)",
                        (unsigned)dag->leaf_side, dag->geometry_only ? "geometry" : "colour");
    for (d = 0; d < dag->inner_levels; d++) {
        const dv_dag_level *lv = &dag->level[d];
        base[d] = total;
        total += (uint64_t)lv->count + lv->first[lv->count];
        inner += lv->count;
    }
    base[dag->inner_levels] = total;
    total += 2 * (uint64_t)dag->leaf_count;
    if (total > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, WHERE, DACVOX_NO_OFFSET,
                        "SVDAG32 would need %llu words; its 32-bit pointers reach 2^32 - 1",
                        (unsigned long long)total);

    w = (uint32_t *)dv_alloc_array(a, (size_t)total, sizeof(uint32_t));
    if (!w)
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, WHERE, DACVOX_NO_OFFSET,
                        "out of memory for %llu SVDAG32 words", (unsigned long long)total);
    memset(w, 0, DV_SVDAG32_HEADER_WORDS * sizeof(uint32_t));
    w[DV_SVDAG32_LEVELS] = dag->levels;
    w[DV_SVDAG32_LEAF_DEPTH] = dag->inner_levels;
    w[DV_SVDAG32_ROOT] = DV_SVDAG32_HEADER_WORDS;
    if (dag->voxel_count > 0)
        for (k = 0; k < 3; k++) {
            w[DV_SVDAG32_ORIGIN + k] = (uint32_t)dag->origin[k];
            w[DV_SVDAG32_BBOX_MIN + k] = (uint32_t)dag->bbox_min[k];
            w[DV_SVDAG32_BBOX_MAX + k] = (uint32_t)dag->bbox_max[k];
        }
    w[DV_SVDAG32_VOXELS_LO] = (uint32_t)dag->voxel_count;
    w[DV_SVDAG32_VOXELS_HI] = (uint32_t)(dag->voxel_count >> 32);

    for (d = 0; d < dag->inner_levels; d++) {
        const dv_dag_level *lv = &dag->level[d];
        const int to_leaves = d + 1 == dag->inner_levels;
        const dv_dag_level *next = to_leaves ? NULL : &dag->level[d + 1];
        uint32_t *p = w + base[d];
        for (i = 0; i < lv->count; i++) {
            *p++ = lv->masks[i];
            for (c = lv->first[i]; c < lv->first[i + 1]; c++) {
                uint32_t child = lv->children[c];
                *p++ = (uint32_t)(to_leaves ? base[d + 1] + 2 * (uint64_t)child
                                            : base[d + 1] + child + next->first[child]);
            }
        }
    }
    for (i = 0; i < dag->leaf_count; i++) {
        const uint8_t *rec = dag->leaves + (size_t)i * dag->leaf_bytes;
        w[base[dag->inner_levels] + 2 * (uint64_t)i] = dv_load_le32(rec);
        w[base[dag->inner_levels] + 2 * (uint64_t)i + 1] = dv_load_le32(rec + 4);
    }

    out->a = a;
    out->words = w;
    out->word_count = (size_t)total;
    out->inner_nodes = (uint32_t)inner;
    out->leaves = dag->leaf_count;
    out->leaf_offset = (uint32_t)base[dag->inner_levels];
    return DACVOX_OK;
}

void dv_svdag32_free(dv_svdag32 *s)
{
    if (!s) return;
    dv_free(s->a, s->words);
    memset(s, 0, sizeof *s);
}

uint64_t dv_svdag32_bytes(const dv_svdag32 *s) { return 4 * (uint64_t)s->word_count; }

/* Header fields both readers need, checked once. */
typedef struct header {
    uint32_t levels, leaf_depth, root;
    int64_t origin[3];
    uint64_t voxels;
} header;

static int read_header(const uint32_t *words, size_t word_count, header *h)
{
    int k;
    if (word_count < DV_SVDAG32_HEADER_WORDS) return 0;
    h->levels = words[DV_SVDAG32_LEVELS];
    h->leaf_depth = words[DV_SVDAG32_LEAF_DEPTH];
    h->root = words[DV_SVDAG32_ROOT];
    for (k = 0; k < 3; k++) h->origin[k] = (int32_t)words[DV_SVDAG32_ORIGIN + k];
    h->voxels = (uint64_t)words[DV_SVDAG32_VOXELS_HI] << 32 | words[DV_SVDAG32_VOXELS_LO];
    if (h->levels == 0) return h->leaf_depth == 0 && h->voxels == 0;
    return h->levels <= DACVOX_DAG_MAX_LEVELS && h->levels >= 3 && h->leaf_depth == h->levels - 2 &&
           h->root < word_count;
}

int dv_svdag32_lookup(const uint32_t *words, size_t word_count, int32_t x, int32_t y, int32_t z)
{
    header h;
    int64_t r[3];
    uint32_t node, d, bit;
    if (!words || !read_header(words, word_count, &h)) return -1;
    if (h.levels == 0) return 0;
    r[0] = (int64_t)x - h.origin[0];
    r[1] = (int64_t)y - h.origin[1];
    r[2] = (int64_t)z - h.origin[2];
    for (d = 0; d < 3; d++)
        if (r[d] < 0 || r[d] >= (int64_t)1 << h.levels) return 0;
    node = h.root;
    for (d = 0; d < h.leaf_depth; d++) {
        uint32_t mask, c;
        bit = h.levels - 1u - d;
        c = (uint32_t)(r[0] >> bit & 1) | (uint32_t)(r[1] >> bit & 1) << 1 | (uint32_t)(r[2] >> bit & 1) << 2;
        mask = words[node];
        if (mask == 0 || mask > 0xFFu) return -1;
        if (!(mask >> c & 1u)) return 0;
        if ((uint64_t)node + 1 + dv_popcount32(mask) > word_count) return -1;
        node = words[node + 1 + dv_popcount32(mask & ((1u << c) - 1u))];
        if (node >= word_count) return -1;
    }
    if ((uint64_t)node + 2 > word_count) return -1;
    bit = (uint32_t)(r[0] & 3) + 4u * (uint32_t)(r[1] & 3) + 16u * (uint32_t)(r[2] & 3);
    return (int)(words[node + (bit >> 5)] >> (bit & 31u) & 1u);
}

typedef struct walker {
    const uint32_t *words;
    size_t word_count;
    header h;
    dacvox_voxel *out;
    size_t n, cap;
    dacvox_error *err;
} walker;

static dacvox_status malformed(walker *wk, uint64_t word, const char *what)
{
    return dv_error(wk->err, DACVOX_ERROR_INVALID_BLOB, WHERE, 4 * word, "word %llu: %s",
                    (unsigned long long)word, what);
}

/* Emits the cells below node (depth d, minimum corner r relative to the origin). */
static dacvox_status walk(walker *wk, uint32_t node, uint32_t d, const int64_t r[3])
{
    if (d == wk->h.leaf_depth) {
        uint32_t bit;
        int64_t cell[3];
        if ((uint64_t)node + 2 > wk->word_count) return malformed(wk, node, "leaf runs past the array");
        if ((wk->words[node] | wk->words[node + 1]) == 0) return malformed(wk, node, "empty leaf");
        for (bit = 0; bit < 64; bit++) {
            dacvox_voxel *v;
            if (!(wk->words[node + (bit >> 5)] >> (bit & 31u) & 1u)) continue;
            if (wk->n == wk->cap) return malformed(wk, node, "more voxels than the header states");
            cell[0] = wk->h.origin[0] + r[0] + (bit & 3u);
            cell[1] = wk->h.origin[1] + r[1] + (bit >> 2 & 3u);
            cell[2] = wk->h.origin[2] + r[2] + (bit >> 4);
            if (cell[0] > INT32_MAX || cell[1] > INT32_MAX || cell[2] > INT32_MAX)
                return malformed(wk, node, "voxel outside the int32 range");
            v = &wk->out[wk->n++];
            memset(v, 0, sizeof *v);
            v->x = (int32_t)cell[0];
            v->y = (int32_t)cell[1];
            v->z = (int32_t)cell[2];
            v->c = 1;
        }
        return DACVOX_OK;
    } else {
        uint32_t mask = wk->words[node], c, k = 0;
        int64_t half = (int64_t)1 << (wk->h.levels - 1u - d);
        if (mask == 0 || mask > 0xFFu) return malformed(wk, node, "inner node header is not a nonzero 8-bit mask");
        if ((uint64_t)node + 1 + dv_popcount32(mask) > wk->word_count)
            return malformed(wk, node, "pointers run past the array");
        for (c = 0; c < 8; c++) {
            uint32_t child;
            int64_t q[3];
            dacvox_status s;
            if (!(mask >> c & 1u)) continue;
            child = wk->words[node + 1 + k++];
            if (child < DV_SVDAG32_HEADER_WORDS || child >= wk->word_count)
                return malformed(wk, node, "pointer outside the node area");
            q[0] = r[0] + (int64_t)(c & 1u) * half;
            q[1] = r[1] + (int64_t)(c >> 1 & 1u) * half;
            q[2] = r[2] + (int64_t)(c >> 2 & 1u) * half;
            if ((s = walk(wk, child, d + 1, q)) != DACVOX_OK) return s;
        }
        return DACVOX_OK;
    }
}

dacvox_status dv_svdag32_decode(const uint32_t *words, size_t word_count, const dacvox_allocator *a,
                                dacvox_voxel **voxels, size_t *count, dacvox_error *err)
{
    walker wk;
    const int64_t zero[3] = {0, 0, 0};
    dacvox_status s;

    *voxels = NULL;
    *count = 0;
    memset(&wk, 0, sizeof wk);
    wk.words = words;
    wk.word_count = word_count;
    wk.err = err;
    if (!words || !read_header(words, word_count, &wk.h)) return malformed(&wk, 0, "bad SVDAG32 header");
    if (wk.h.levels == 0) return DACVOX_OK;
    if (wk.h.voxels == 0 || wk.h.voxels > SIZE_MAX / sizeof(dacvox_voxel))
        return malformed(&wk, DV_SVDAG32_VOXELS_LO, "implausible voxel count");
    wk.cap = (size_t)wk.h.voxels;
    wk.out = (dacvox_voxel *)dv_alloc_array(a, wk.cap, sizeof(dacvox_voxel));
    if (!wk.out)
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, WHERE, DACVOX_NO_OFFSET,
                        "out of memory for %llu voxels", (unsigned long long)wk.h.voxels);
    s = walk(&wk, wk.h.root, 0, zero);
    if (s == DACVOX_OK && wk.n != wk.cap) s = malformed(&wk, DV_SVDAG32_VOXELS_LO, "fewer voxels than the header states");
    if (s != DACVOX_OK) {
        dv_free(a, wk.out);
        return s;
    }
    *voxels = wk.out;
    *count = wk.n;
    return DACVOX_OK;
}
