/* Validated blob -> the cells of one cube as a dense byte array: a depth-first walk that enters
 * only the nodes overlapping the cube (the reference readers, as lookup and decode use). Its
 * use: a brick function for dacvox_dag_build_bricks, so that a blob of any size can be rebuilt
 * into another DAG (another leaf kind, the baselines) in the memory of one brick, and an engine
 * can stream a region into a 3D texture. */
#include "blob_internal.h"

#include <string.h>

typedef struct frame {
    uint32_t node, mask, base; /* the node, its child mask and the rank of its first child */
    uint32_t next_bit;         /* next octant to visit */
    int64_t corner[3];         /* its minimum corner, relative to the cube's */
} frame;

static int64_t as_int(uint32_t v) { return v <= 0x7FFFFFFFu ? (int64_t)v : (int64_t)v - ((int64_t)1 << 32); }

/* The cells written: the query cube and the header's box, [lo, hi) relative to the cube's corner
 * (lookup answers 0 outside the box, even where a valid blob's DAG has cells). */
typedef struct window {
    int64_t lo[3], hi[3];
} window;

/* 1 when the cube [c, c + s)^3 (relative to the query cube) overlaps the window. */
static int overlaps(const window *q, const int64_t c[3], int64_t s)
{
    return c[0] < q->hi[0] && c[1] < q->hi[1] && c[2] < q->hi[2] && c[0] + s > q->lo[0] && c[1] + s > q->lo[1] &&
           c[2] + s > q->lo[2];
}

/* Writes the cells of leaf `leaf` (side 2^leaf_log2, corner c) that lie in the window. */
static uint64_t emit_leaf(const uint32_t *w, uint32_t leaf, uint32_t leaf_log2, const int64_t c[3], const window *q,
                          uint32_t side, uint8_t *cells)
{
    uint32_t s = 1u << leaf_log2, x, y, z;
    uint64_t n = 0;
    for (z = 0; z < s; z++) {
        int64_t qz = c[2] + z;
        if (qz < q->lo[2] || qz >= q->hi[2]) continue;
        for (y = 0; y < s; y++) {
            int64_t qy = c[1] + y;
            if (qy < q->lo[1] || qy >= q->hi[1]) continue;
            for (x = 0; x < s; x++) {
                int64_t qx = c[0] + x;
                uint32_t v;
                if (qx < q->lo[0] || qx >= q->hi[0]) continue;
                v = dv_blob_leaf_cell(w, leaf, x + (y << leaf_log2) + (z << (2u * leaf_log2)));
                if (!v) continue;
                cells[(size_t)qx + (size_t)side * ((size_t)qy + (size_t)side * (size_t)qz)] = (uint8_t)v;
                n++;
            }
        }
    }
    return n;
}

static void load_node(const uint32_t *w, uint32_t level, uint32_t node, frame *f, const int64_t corner[3])
{
    dv_rank_mask_and_base(w, dv_blob_rank_desc(w, level), node, &f->mask, &f->base);
    f->node = node;
    f->next_bit = 0;
    memcpy(f->corner, corner, sizeof f->corner);
}

dacvox_status dacvox_blob_decode_cube(const uint32_t *words, int32_t x0, int32_t y0, int32_t z0, uint32_t side,
                                      uint8_t *cells, uint64_t *occupied, dacvox_error *err)
{
    uint32_t levels, inner, leaf_log2;
    frame stack[DACVOX_DAG_MAX_LEVELS];
    int64_t root[3];
    window q;
    uint64_t n = 0;
    int depth = 0, a;
    if (occupied) *occupied = 0;
    if (!words || !cells || !occupied)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "decode", DACVOX_NO_OFFSET, "NULL argument");
    if (side == 0 || side > DACVOX_BUILD_MAX_BRICK_SIDE)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "decode", DACVOX_NO_OFFSET,
                        "cube side %lu is not in 1..%u", (unsigned long)side, DACVOX_BUILD_MAX_BRICK_SIDE);
    memset(cells, 0, (size_t)side * side * side);
    levels = words[DV_BLOB_HDR_LEVELS];
    inner = words[DV_BLOB_HDR_INNER_LEVELS];
    if (inner == 0) return DACVOX_OK; /* the empty scene */
    leaf_log2 = levels - inner;
    /* the root's corner relative to the cube's (64 bits: the root cube may reach past INT32_MAX) */
    root[0] = as_int(words[DV_BLOB_HDR_ORIGIN]) - x0;
    root[1] = as_int(words[DV_BLOB_HDR_ORIGIN + 1]) - y0;
    root[2] = as_int(words[DV_BLOB_HDR_ORIGIN + 2]) - z0;
    for (a = 0; a < 3; a++) {
        int64_t corner = a == 0 ? x0 : a == 1 ? y0 : z0;
        int64_t lo = as_int(words[DV_BLOB_HDR_BBOX_MIN + a]) - corner;
        int64_t hi = as_int(words[DV_BLOB_HDR_BBOX_MAX + a]) - corner + 1;
        q.lo[a] = lo > 0 ? lo : 0;
        q.hi[a] = hi < (int64_t)side ? hi : (int64_t)side;
        if (q.lo[a] >= q.hi[a]) return DACVOX_OK;
    }
    if (!overlaps(&q, root, (int64_t)1 << levels)) return DACVOX_OK;
    load_node(words, 0, 0, &stack[0], root);
    while (depth >= 0) {
        frame *f = &stack[depth];
        uint32_t c = f->next_bit, child;
        int64_t half = (int64_t)1 << (levels - (uint32_t)depth - 1u), cc[3];
        while (c < 8u && ((f->mask >> c) & 1u) == 0u) c++;
        if (c == 8u) {
            depth--;
            continue;
        }
        f->next_bit = c + 1u;
        cc[0] = f->corner[0] + (c & 1u) * half;
        cc[1] = f->corner[1] + ((c >> 1) & 1u) * half;
        cc[2] = f->corner[2] + ((c >> 2) & 1u) * half;
        if (!overlaps(&q, cc, half)) continue;
        child = dv_blob_child(words, (uint32_t)depth, f->node, f->mask, f->base, c);
        if ((uint32_t)depth + 1u == inner) {
            n += emit_leaf(words, child, leaf_log2, cc, &q, side, cells);
        } else {
            depth++;
            load_node(words, (uint32_t)depth, child, &stack[depth], cc);
        }
    }
    *occupied = n;
    return DACVOX_OK;
}
