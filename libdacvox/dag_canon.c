/* Canonical numbering, top-down: each level's nodes sorted by descending reference count, ties by
 * first use in the (already final) pointer sequence of the level above. The numbering depends
 * only on the DAG's structure, never on the order in which bricks or voxels were interned. And
 * the voxel count and bounding box, computed bottom-up from the structure itself. */
#include "dag.h"
#include "morton.h"

#include <string.h>

/* Copies the records of order[0, n) (old ids, final order) of inner depth d into lv; lv takes refs. */
static dacvox_status emit_level(dv_build *b, uint32_t d, const uint32_t *order, uint32_t *refs, uint32_t n,
                                dv_dag_level *lv)
{
    const dv_node_table *t = &b->tables[d];
    uint64_t pointers = 0;
    uint32_t j, at = 0;
    for (j = 0; j < n; j++) {
        uint32_t len;
        (void)dv_node_table_record(t, order[j], &len);
        pointers += len - 1;
    }
    if (pointers > UINT32_MAX) {
        b->overflow = 1;
        return DACVOX_ERROR_LIMIT;
    }
    lv->masks = (uint8_t *)dv_alloc(b->a, n);
    lv->first = (uint32_t *)dv_alloc_array(b->a, (size_t)n + 1, sizeof(uint32_t));
    lv->children = (uint32_t *)dv_alloc_array(b->a, (size_t)pointers, sizeof(uint32_t));
    lv->refs = refs;
    lv->count = n;
    if (!lv->masks || !lv->first || !lv->children) return DACVOX_ERROR_OUT_OF_MEMORY;
    for (j = 0; j < n; j++) {
        uint32_t len;
        const uint32_t *rec = dv_node_table_record(t, order[j], &len);
        lv->masks[j] = (uint8_t)rec[0];
        lv->first[j] = at;
        memcpy(lv->children + at, rec + 1, (len - 1) * sizeof(uint32_t));
        at += len - 1;
    }
    lv->first[n] = at;
    return DACVOX_OK;
}

/* From the final pointer sequence of a level, the canonical order of the level below (old ids)
 * and its reference counts; rewrites the pointers to the new ids. table_count is the number of
 * old ids below; ids never pointed to (left by a failed add) get no new id and are dropped. */
static dacvox_status order_below(dv_build *b, uint32_t *children, uint32_t pointers, uint32_t table_count,
                                 uint32_t **order_out, uint32_t **refs_out, uint32_t *n_out)
{
    const dacvox_allocator *a = b->a;
    uint32_t *count = (uint32_t *)dv_calloc_array(a, table_count, sizeof(uint32_t));
    uint32_t *by_first = (uint32_t *)dv_alloc_array(a, table_count, sizeof(uint32_t));
    uint64_t *keys = NULL, *tmp = NULL, *sorted;
    uint32_t *order = NULL, *refs = NULL, found = 0, p, j;
    dacvox_status s = DACVOX_ERROR_OUT_OF_MEMORY;

    if (!count || !by_first) goto done;
    for (p = 0; p < pointers; p++)
        if (count[children[p]]++ == 0) by_first[found++] = children[p];
    keys = (uint64_t *)dv_alloc_array(a, found, sizeof(uint64_t));
    tmp = (uint64_t *)dv_alloc_array(a, found, sizeof(uint64_t));
    order = (uint32_t *)dv_alloc_array(a, found, sizeof(uint32_t));
    refs = (uint32_t *)dv_alloc_array(a, found, sizeof(uint32_t));
    if (!keys || !tmp || !order || !refs) goto done;
    /* Stable sort of the first-use order by descending count: (UINT32_MAX - count) in the high half. */
    for (j = 0; j < found; j++) keys[j] = (uint64_t)(UINT32_MAX - count[by_first[j]]) << 32 | j;
    sorted = dv_radix_sort_u64(keys, tmp, NULL, NULL, found, 32, 64) ? tmp : keys;
    for (j = 0; j < found; j++) {
        order[j] = by_first[(uint32_t)sorted[j]];
        refs[j] = count[order[j]];
    }
    for (j = 0; j < found; j++) count[order[j]] = j; /* count becomes old id -> new id */
    for (p = 0; p < pointers; p++) children[p] = count[children[p]];
    *order_out = order;
    *refs_out = refs;
    *n_out = found;
    order = refs = NULL;
    s = DACVOX_OK;
done:
    dv_free(a, count);
    dv_free(a, by_first);
    dv_free(a, keys);
    dv_free(a, tmp);
    dv_free(a, order);
    dv_free(a, refs);
    return s;
}

static dacvox_status emit_leaves(dv_build *b, const uint32_t *order, uint32_t *refs, uint32_t n)
{
    dv_dag *dag = b->dag;
    const dv_node_table *t = &b->tables[b->leaf_depth];
    uint32_t j, i, bytes = dag->leaf_bytes;
    dag->leaf_refs = refs;
    dag->leaf_count = n;
    dag->leaves = (uint8_t *)dv_alloc_array(b->a, n, bytes);
    if (!dag->leaves) return DACVOX_ERROR_OUT_OF_MEMORY;
    for (j = 0; j < n; j++) {
        uint32_t len;
        const uint32_t *rec = dv_node_table_record(t, order[j], &len);
        uint8_t *out = dag->leaves + (size_t)j * bytes;
        for (i = 0; i < bytes; i++) out[i] = (uint8_t)(rec[i >> 2] >> (8 * (i & 3u)));
    }
    return DACVOX_OK;
}

/* Per node of one level: voxels below it and their box relative to the node's corner. */
typedef struct node_summary {
    uint64_t voxels;
    uint32_t lo[3], hi[3];
} node_summary;

dacvox_status dv_dag_summarise(dv_dag *dag)
{
    const dacvox_allocator *a = &dag->meter.a;
    uint32_t side = dag->leaf_side, n = dag->leaf_count, i, d, axis;
    node_summary *below = (node_summary *)dv_alloc_array(a, n, sizeof(node_summary)), *here;

    if (!below) return DACVOX_ERROR_OUT_OF_MEMORY;
    for (i = 0; i < n; i++) {
        node_summary *s = &below[i];
        uint32_t x, y, z;
        s->voxels = 0;
        s->lo[0] = s->lo[1] = s->lo[2] = UINT32_MAX;
        s->hi[0] = s->hi[1] = s->hi[2] = 0;
        for (z = 0; z < side; z++)
            for (y = 0; y < side; y++)
                for (x = 0; x < side; x++) {
                    const uint32_t p[3] = {x, y, z};
                    if (!dv_dag_leaf_cell(dag, i, x, y, z)) continue;
                    s->voxels++;
                    for (axis = 0; axis < 3; axis++) {
                        if (p[axis] < s->lo[axis]) s->lo[axis] = p[axis];
                        if (p[axis] > s->hi[axis]) s->hi[axis] = p[axis];
                    }
                }
    }
    for (d = dag->inner_levels; d-- > 0;) {
        const dv_dag_level *lv = &dag->level[d];
        uint32_t half = side;
        side *= 2;
        here = (node_summary *)dv_alloc_array(a, lv->count, sizeof(node_summary));
        if (!here) {
            dv_free(a, below);
            return DACVOX_ERROR_OUT_OF_MEMORY;
        }
        for (i = 0; i < lv->count; i++) {
            node_summary *s = &here[i];
            uint32_t c, k = lv->first[i];
            s->voxels = 0;
            s->lo[0] = s->lo[1] = s->lo[2] = UINT32_MAX;
            s->hi[0] = s->hi[1] = s->hi[2] = 0;
            for (c = 0; c < 8; c++) {
                const node_summary *ch;
                if (!(lv->masks[i] >> c & 1u)) continue;
                ch = &below[lv->children[k++]];
                s->voxels += ch->voxels;
                for (axis = 0; axis < 3; axis++) {
                    uint32_t off = (c >> axis & 1u) * half;
                    if (ch->lo[axis] + off < s->lo[axis]) s->lo[axis] = ch->lo[axis] + off;
                    if (ch->hi[axis] + off > s->hi[axis]) s->hi[axis] = ch->hi[axis] + off;
                }
            }
        }
        dv_free(a, below);
        below = here;
    }
    dag->voxel_count = below[0].voxels;
    for (axis = 0; axis < 3; axis++) {
        dag->bbox_min[axis] = (int32_t)((int64_t)dag->origin[axis] + below[0].lo[axis]);
        dag->bbox_max[axis] = (int32_t)((int64_t)dag->origin[axis] + below[0].hi[axis]);
    }
    dv_free(a, below);
    return DACVOX_OK;
}

dacvox_status dv_build_canonicalize(dv_build *b, uint32_t root)
{
    dv_dag *dag = b->dag;
    uint32_t *order, *refs, n = 1, d;
    dacvox_status s;

    dag->level = (dv_dag_level *)dv_calloc_array(b->a, b->leaf_depth, sizeof(dv_dag_level));
    order = (uint32_t *)dv_alloc(b->a, sizeof(uint32_t));
    refs = (uint32_t *)dv_alloc(b->a, sizeof(uint32_t));
    if (!dag->level || !order || !refs) {
        dv_free(b->a, order);
        dv_free(b->a, refs);
        return DACVOX_ERROR_OUT_OF_MEMORY;
    }
    order[0] = root;
    refs[0] = 1;
    for (d = 0; d < b->leaf_depth; d++) {
        dv_dag_level *lv = &dag->level[d];
        s = emit_level(b, d, order, refs, n, lv); /* lv owns refs from here on */
        dv_free(b->a, order);
        if (s != DACVOX_OK) return s;
        dv_node_table_free(&b->tables[d]);
        s = order_below(b, lv->children, lv->first[n], b->tables[d + 1].count, &order, &refs, &n);
        if (s != DACVOX_OK) return s;
    }
    s = emit_leaves(b, order, refs, n); /* the DAG owns refs from here on */
    dv_free(b->a, order);
    if (s != DACVOX_OK) return s;
    dv_node_table_free(&b->tables[b->leaf_depth]);
    return DACVOX_OK;
}
