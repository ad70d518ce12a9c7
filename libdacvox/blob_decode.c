/* Blob -> sorted voxel stream. Walks the DAG depth-first through the reference readers only
 * (rank directory, DAC, leaf cells: what the GPU traversal uses), then sorts by (x, y, z).
 * The walk also proves what validation leaves to it: the header's voxel count and bounding
 * box are exactly those of the cells. */
#include "blob_internal.h"
#include "morton.h"

typedef struct frame {
    uint32_t node, mask, base;     /* the node, its child mask and the rank of its first child */
    uint32_t next_bit;             /* next octant to visit */
    uint32_t x, y, z;              /* its minimum corner, relative to the origin */
} frame;

typedef struct walk {
    const uint32_t *w;
    uint64_t expected, n;
    uint64_t *keys;
    uint32_t *colours;
} walk;

/* Appends the occupied cells of a leaf; 0 when the blob holds more cells than announced. */
static int emit_leaf(walk *k, uint32_t leaf, uint32_t side_log2, uint32_t x, uint32_t y, uint32_t z)
{
    uint32_t side = 1u << side_log2, cell, cells = side * side * side;
    for (cell = 0; cell < cells; cell++) {
        uint32_t v = dv_blob_leaf_cell(k->w, leaf, cell);
        uint32_t cx = cell & (side - 1u), cy = (cell >> side_log2) & (side - 1u), cz = cell >> (2u * side_log2);
        if (!v) continue;
        if (k->n == k->expected) return 0;
        /* (x, y, z) order with x most significant: 21 bits each (L <= 21) */
        k->keys[k->n] = (uint64_t)(x + cx) << 42 | (uint64_t)(y + cy) << 21 | (uint64_t)(z + cz);
        k->colours[k->n] = v;
        k->n++;
    }
    return 1;
}

static void load_node(const uint32_t *w, uint32_t level, uint32_t node, frame *f, uint32_t x, uint32_t y, uint32_t z)
{
    dv_rank_mask_and_base(w, dv_blob_rank_desc(w, level), node, &f->mask, &f->base);
    f->node = node;
    f->next_bit = 0;
    f->x = x;
    f->y = y;
    f->z = z;
}

/* Depth-first over every root-to-leaf path; 0 when there are more cells than announced. */
static int walk_dag(walk *k)
{
    const uint32_t *w = k->w;
    uint32_t levels = w[DV_BLOB_HDR_LEVELS], inner = w[DV_BLOB_HDR_INNER_LEVELS];
    uint32_t leaf_log2 = levels - inner;
    frame stack[DACVOX_DAG_MAX_LEVELS];
    int depth = 0;
    load_node(w, 0, 0, &stack[0], 0, 0, 0);
    while (depth >= 0) {
        frame *f = &stack[depth];
        uint32_t c = f->next_bit, half, child, cx, cy, cz;
        while (c < 8u && ((f->mask >> c) & 1u) == 0u) c++;
        if (c == 8u) {
            depth--;
            continue;
        }
        f->next_bit = c + 1u;
        child = dv_blob_child(w, (uint32_t)depth, f->node, f->mask, f->base, c);
        half = 1u << (levels - (uint32_t)depth - 1u);
        cx = f->x + (c & 1u) * half;
        cy = f->y + ((c >> 1) & 1u) * half;
        cz = f->z + ((c >> 2) & 1u) * half;
        if ((uint32_t)depth + 1u == inner) {
            if (!emit_leaf(k, child, leaf_log2, cx, cy, cz)) return 0;
        } else {
            depth++;
            load_node(w, (uint32_t)depth, child, &stack[depth], cx, cy, cz);
        }
    }
    return 1;
}

static int64_t as_int(uint32_t v) { return v <= 0x7FFFFFFFu ? (int64_t)v : (int64_t)v - ((int64_t)1 << 32); }

/* World cells from the sorted keys; 0 when the cells' box differs from the header's. */
static int fill_voxels(const uint32_t *w, const uint64_t *keys, const uint32_t *colours, size_t n, dacvox_voxel *out)
{
    const uint64_t axis = ((uint64_t)1 << 21) - 1;
    int64_t lo[3], hi[3], origin[3];
    size_t i;
    unsigned a;
    for (a = 0; a < 3; a++) {
        origin[a] = as_int(w[DV_BLOB_HDR_ORIGIN + a]);
        lo[a] = INT64_MAX;
        hi[a] = INT64_MIN;
    }
    for (i = 0; i < n; i++) {
        int64_t v[3];
        v[0] = origin[0] + (int64_t)(keys[i] >> 42 & axis);
        v[1] = origin[1] + (int64_t)(keys[i] >> 21 & axis);
        v[2] = origin[2] + (int64_t)(keys[i] & axis);
        for (a = 0; a < 3; a++) {
            if (v[a] < lo[a]) lo[a] = v[a];
            if (v[a] > hi[a]) hi[a] = v[a];
        }
        /* inside the header's box (checked below), so inside int32 */
        if (v[0] > INT32_MAX || v[1] > INT32_MAX || v[2] > INT32_MAX) return 0;
        out[i].x = (int32_t)v[0];
        out[i].y = (int32_t)v[1];
        out[i].z = (int32_t)v[2];
        out[i].c = (uint8_t)colours[i];
        out[i].reserved[0] = out[i].reserved[1] = out[i].reserved[2] = 0;
    }
    for (a = 0; a < 3; a++)
        if (lo[a] != as_int(w[DV_BLOB_HDR_BBOX_MIN + a]) || hi[a] != as_int(w[DV_BLOB_HDR_BBOX_MAX + a])) return 0;
    return 1;
}

dacvox_status dacvox_blob_decode_voxels(const uint32_t *words, size_t num_words,
                                        const dacvox_blob_read_options *options, dacvox_voxel **voxels,
                                        uint64_t *count, dacvox_error *err)
{
    dacvox_blob_read_options o;
    const dacvox_allocator *a;
    walk k;
    uint64_t *tmp;
    uint32_t *ctmp;
    dacvox_voxel *out;
    size_t n;
    int ok, in_tmp;
    dacvox_status st;

    if (voxels) *voxels = NULL;
    if (count) *count = 0;
    if (!voxels || !count)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "decode", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = dv_blob_check_read_options(options, &o, err)) != DACVOX_OK) return st;
    if ((st = dacvox_blob_validate(words, num_words, err)) != DACVOX_OK) return st;
    a = o.allocator;
    k.w = words;
    k.expected = (uint64_t)words[DV_BLOB_HDR_VOXELS_HI] << 32 | words[DV_BLOB_HDR_VOXELS_LO];
    k.n = 0;
    if (k.expected == 0) return DACVOX_OK;
    if (k.expected > o.max_voxels)
        return dv_error(err, DACVOX_ERROR_LIMIT, "decode", DACVOX_NO_OFFSET,
                        "the blob holds %llu voxels, more than the limit of %llu", (unsigned long long)k.expected,
                        (unsigned long long)o.max_voxels);
    if (k.expected > SIZE_MAX / sizeof(dacvox_voxel))
        return dv_error(err, DACVOX_ERROR_LIMIT, "decode", DACVOX_NO_OFFSET, "%llu voxels do not fit in memory",
                        (unsigned long long)k.expected);
    n = (size_t)k.expected;
    k.keys = (uint64_t *)dv_alloc_array(a, n, sizeof(uint64_t));
    tmp = (uint64_t *)dv_alloc_array(a, n, sizeof(uint64_t));
    k.colours = (uint32_t *)dv_alloc_array(a, n, sizeof(uint32_t));
    ctmp = (uint32_t *)dv_alloc_array(a, n, sizeof(uint32_t));
    out = (dacvox_voxel *)dv_alloc_array(a, n, sizeof(dacvox_voxel));
    if (!k.keys || !tmp || !k.colours || !ctmp || !out) {
        st = dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "decode", DACVOX_NO_OFFSET, "out of memory for %llu voxels",
                      (unsigned long long)k.expected);
    } else if (!walk_dag(&k) || k.n != k.expected) {
        st = dv_error(err, DACVOX_ERROR_INVALID_BLOB, "header", (uint64_t)DV_BLOB_HDR_VOXELS_LO * 4u,
                      "the header announces %llu voxels, the DAG holds %s%llu", (unsigned long long)k.expected,
                      k.n == k.expected ? "more than " : "", (unsigned long long)k.n);
    } else {
        in_tmp = dv_radix_sort_u64(k.keys, tmp, k.colours, ctmp, n, 0, 63);
        ok = fill_voxels(words, in_tmp ? tmp : k.keys, in_tmp ? ctmp : k.colours, n, out);
        if (!ok)
            st = dv_error(err, DACVOX_ERROR_INVALID_BLOB, "header", (uint64_t)DV_BLOB_HDR_BBOX_MIN * 4u,
                          "the header's bounding box is not the box of the DAG's cells");
    }
    dv_free(a, k.keys);
    dv_free(a, tmp);
    dv_free(a, k.colours);
    dv_free(a, ctmp);
    if (st != DACVOX_OK) {
        dv_free(a, out);
        return st;
    }
    *voxels = out;
    *count = k.expected;
    return DACVOX_OK;
}
