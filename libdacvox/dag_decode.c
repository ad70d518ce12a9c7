/* Reference readers of the internal DAG: a leaf's cells, point lookup by plain descent, and the
 * walk back to a sorted voxel stream. Simple on purpose: the tests and the encoder's round trips
 * measure everything else against them. */
#include "dag.h"
#include "morton.h"

uint8_t dv_dag_leaf_cell(const dv_dag *dag, uint32_t leaf, uint32_t x, uint32_t y, uint32_t z)
{
    const uint8_t *rec = dag->leaves + (size_t)leaf * dag->leaf_bytes;
    uint32_t s = dag->leaf_side, idx = x + s * (y + s * z);
    if (!dag->geometry_only) return rec[idx];
    if (dag->leaf_log2 == 0) return rec[0];
    return (uint8_t)(rec[idx >> 3] >> (idx & 7u) & 1u);
}

uint8_t dv_dag_lookup(const dv_dag *dag, int32_t x, int32_t y, int32_t z)
{
    int64_t rx = (int64_t)x - dag->origin[0], ry = (int64_t)y - dag->origin[1], rz = (int64_t)z - dag->origin[2];
    int64_t side = (int64_t)1 << dag->levels;
    uint32_t node = 0, d, leaf_mask = dag->leaf_side - 1u;
    if (dag->levels == 0 || rx < 0 || ry < 0 || rz < 0 || rx >= side || ry >= side || rz >= side) return 0;
    for (d = 0; d < dag->inner_levels; d++) {
        const dv_dag_level *lv = &dag->level[d];
        uint32_t bit = dag->levels - 1u - d;
        uint32_t c = (uint32_t)((rx >> bit) & 1) | (uint32_t)((ry >> bit) & 1) << 1 | (uint32_t)((rz >> bit) & 1) << 2;
        uint32_t mask = lv->masks[node];
        if (!(mask >> c & 1u)) return 0;
        node = lv->children[lv->first[node] + dv_popcount32(mask & ((1u << c) - 1u))];
    }
    return dv_dag_leaf_cell(dag, node, (uint32_t)rx & leaf_mask, (uint32_t)ry & leaf_mask, (uint32_t)rz & leaf_mask);
}

/* Appends every voxel below node (at depth d, minimum corner (x, y, z) relative to the origin),
 * at most cap in all; *n counts them all, so a DAG whose voxel_count lies shows as *n > cap. */
static void walk(const dv_dag *dag, uint32_t d, uint32_t node, uint32_t x, uint32_t y, uint32_t z, uint64_t *keys,
                 uint32_t *colours, size_t *n, size_t cap)
{
    if (d == dag->inner_levels) {
        uint32_t s = dag->leaf_side, cx, cy, cz;
        for (cz = 0; cz < s; cz++)
            for (cy = 0; cy < s; cy++)
                for (cx = 0; cx < s; cx++) {
                    uint8_t c = dv_dag_leaf_cell(dag, node, cx, cy, cz);
                    if (!c) continue;
                    if (*n < cap) {
                        /* (x, y, z) order with x most significant: 21 bits each. */
                        keys[*n] = (uint64_t)(x + cx) << 42 | (uint64_t)(y + cy) << 21 | (uint64_t)(z + cz);
                        colours[*n] = c;
                    }
                    (*n)++;
                }
    } else {
        const dv_dag_level *lv = &dag->level[d];
        uint32_t half = 1u << (dag->levels - d - 1u), k = lv->first[node], c;
        for (c = 0; c < 8; c++)
            if (lv->masks[node] >> c & 1u)
                walk(dag, d + 1, lv->children[k++], x + (c & 1u) * half, y + (c >> 1 & 1u) * half,
                     z + (c >> 2 & 1u) * half, keys, colours, n, cap);
    }
}

dacvox_status dv_dag_decode_voxels(const dv_dag *dag, const dacvox_allocator *a, dacvox_voxel **voxels,
                                   size_t *count, dacvox_error *err)
{
    uint64_t *keys, *tmp, *sorted;
    uint32_t *colours, *ctmp, *csorted;
    dacvox_voxel *out;
    size_t n = 0, i;
    const uint64_t axis_mask = ((uint64_t)1 << 21) - 1;

    *voxels = NULL;
    *count = 0;
    if (dag->voxel_count == 0) return DACVOX_OK;
    if (dag->voxel_count > SIZE_MAX / sizeof(dacvox_voxel))
        return dv_error(err, DACVOX_ERROR_LIMIT, "decode", DACVOX_NO_OFFSET, "%llu voxels do not fit in memory",
                        (unsigned long long)dag->voxel_count);
    n = (size_t)dag->voxel_count;
    keys = (uint64_t *)dv_alloc_array(a, n, sizeof(uint64_t));
    tmp = (uint64_t *)dv_alloc_array(a, n, sizeof(uint64_t));
    colours = (uint32_t *)dv_alloc_array(a, n, sizeof(uint32_t));
    ctmp = (uint32_t *)dv_alloc_array(a, n, sizeof(uint32_t));
    out = (dacvox_voxel *)dv_alloc_array(a, n, sizeof(dacvox_voxel));
    if (!keys || !tmp || !colours || !ctmp || !out) {
        dv_free(a, keys);
        dv_free(a, tmp);
        dv_free(a, colours);
        dv_free(a, ctmp);
        dv_free(a, out);
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "decode", DACVOX_NO_OFFSET, "out of memory");
    }
    n = 0;
    walk(dag, 0, 0, 0, 0, 0, keys, colours, &n, (size_t)dag->voxel_count);
    if (n != dag->voxel_count) {
        dv_free(a, keys);
        dv_free(a, tmp);
        dv_free(a, colours);
        dv_free(a, ctmp);
        dv_free(a, out);
        return dv_error(err, DACVOX_ERROR_INTERNAL, "decode", DACVOX_NO_OFFSET,
                        "the DAG holds %llu voxels but says %llu", (unsigned long long)n,
                        (unsigned long long)dag->voxel_count);
    }
    if (dv_radix_sort_u64(keys, tmp, colours, ctmp, n, 0, 63)) {
        sorted = tmp;
        csorted = ctmp;
    } else {
        sorted = keys;
        csorted = colours;
    }
    for (i = 0; i < n; i++) {
        dacvox_voxel *v = &out[i];
        v->x = (int32_t)((int64_t)dag->origin[0] + (int64_t)(sorted[i] >> 42 & axis_mask));
        v->y = (int32_t)((int64_t)dag->origin[1] + (int64_t)(sorted[i] >> 21 & axis_mask));
        v->z = (int32_t)((int64_t)dag->origin[2] + (int64_t)(sorted[i] & axis_mask));
        v->c = (uint8_t)csorted[i];
        v->reserved[0] = v->reserved[1] = v->reserved[2] = 0;
    }
    dv_free(a, keys);
    dv_free(a, tmp);
    dv_free(a, colours);
    dv_free(a, ctmp);
    *voxels = out;
    *count = n;
    return DACVOX_OK;
}
