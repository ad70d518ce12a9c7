/* The incremental brick builder: each brick is reduced at once into the shared hash-consed
 * tables, leaving one (brick code, node id) entry; finish reduces the entries above the brick
 * level and numbers the DAG canonically. Also the one-call form driving a dacvox_brick_fn. */
#include "dag.h"
#include "morton.h"

#include <string.h>

struct dacvox_dag_builder {
    dacvox_allocator parent; /* the caller's allocator (copied), which holds this struct */
    dv_dag *dag;             /* the DAG in progress, its meter holding all below; NULL once handed out */
    dv_build build;
    int open;                /* accepts bricks; 0 after finish */
    int64_t ext_min[3], ext_max[3];
    uint32_t brick_side;     /* as declared by the caller */
    uint32_t cube_log2;      /* log2 of the part of a brick inside the root: min(brick, root) */
    uint32_t brick_depth;    /* depth of a brick's cube: levels - cube_log2 */
    dv_vec codes;            /* uint64_t Morton code of each non-empty brick, in brick units */
    dv_vec ids;              /* uint32_t its node id at brick_depth */
    uint8_t *scratch;        /* cube_side^3 cells for bricks cut by the extent, allocated on need */
};

static dacvox_status closed(dacvox_error *err)
{
    return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                    "the builder is finished; only dacvox_dag_builder_destroy may follow");
}

dacvox_status dacvox_dag_builder_create(const int32_t extent_min[3], const int32_t extent_max[3],
                                        uint32_t brick_side, const dacvox_build_options *options,
                                        dacvox_dag_builder **out, dacvox_error *err)
{
    dacvox_dag_builder *bd;
    dv_dag *dag;
    uint64_t largest = 0;
    uint32_t brick_log2 = 0;
    int axis;
    dacvox_status s;

    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "builder is NULL");
    *out = NULL;
    if (!extent_min || !extent_max)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "the extent is NULL");
    for (axis = 0; axis < 3; axis++) {
        uint64_t side;
        if (extent_max[axis] < extent_min[axis])
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                            "extent axis %d is empty: max %ld < min %ld", axis, (long)extent_max[axis],
                            (long)extent_min[axis]);
        side = (uint64_t)((int64_t)extent_max[axis] - extent_min[axis]) + 1;
        if (side > largest) largest = side;
    }
    if (largest > ((uint64_t)1 << DACVOX_DAG_MAX_LEVELS))
        return dv_error(err, DACVOX_ERROR_LIMIT, "brick", DACVOX_NO_OFFSET,
                        "the extent spans %llu cells on one axis; a DAG holds at most 2^%d",
                        (unsigned long long)largest, DACVOX_DAG_MAX_LEVELS);
    while (brick_log2 < 31 && (1u << brick_log2) < brick_side) brick_log2++;
    if (brick_side == 0 || (1u << brick_log2) != brick_side || brick_side > DACVOX_BUILD_MAX_BRICK_SIDE)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                        "brick side %lu is not a power of two in 1..%u", (unsigned long)brick_side,
                        DACVOX_BUILD_MAX_BRICK_SIDE);

    s = dv_dag_create(options, &dag, err);
    if (s != DACVOX_OK) return s;
    if (brick_side < dag->leaf_side) {
        s = dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                     "brick side %lu is smaller than the leaf side %lu", (unsigned long)brick_side,
                     (unsigned long)dag->leaf_side);
        dacvox_dag_destroy(dag);
        return s;
    }
    bd = (dacvox_dag_builder *)dv_alloc(dag->meter.parent.alloc ? &dag->meter.parent : NULL, sizeof *bd);
    if (!bd) {
        dacvox_dag_destroy(dag);
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "brick", DACVOX_NO_OFFSET,
                        "out of memory while building the DAG");
    }
    memset(bd, 0, sizeof *bd);
    bd->parent = dag->meter.parent;
    bd->dag = dag;
    bd->brick_side = brick_side;
    for (axis = 0; axis < 3; axis++) {
        bd->ext_min[axis] = extent_min[axis];
        bd->ext_max[axis] = extent_max[axis];
        dag->origin[axis] = extent_min[axis];
    }
    dv_dag_set_levels(dag, largest);
    bd->cube_log2 = brick_log2 < dag->levels ? brick_log2 : dag->levels;
    bd->brick_depth = dag->levels - bd->cube_log2;
    dv_vec_init(&bd->codes, sizeof(uint64_t), &dag->meter.a);
    dv_vec_init(&bd->ids, sizeof(uint32_t), &dag->meter.a);
    s = dv_build_init(&bd->build, dag);
    if (s != DACVOX_OK) {
        s = dv_meter_status(&dag->meter, s, err, "brick");
        dacvox_dag_builder_destroy(bd);
        return s;
    }
    bd->open = 1;
    *out = bd;
    return DACVOX_OK;
}

void dacvox_dag_builder_destroy(dacvox_dag_builder *bd)
{
    dacvox_allocator parent;
    if (!bd) return;
    if (bd->dag) {
        dv_build_free(&bd->build);
        dv_vec_free(&bd->codes);
        dv_vec_free(&bd->ids);
        dv_free(&bd->dag->meter.a, bd->scratch);
        dacvox_dag_destroy(bd->dag);
    }
    parent = bd->parent;
    dv_free(parent.alloc ? &parent : NULL, bd);
}

/* Checks that (x0, y0, z0) is a brick corner of the extent; gives the brick's index and whether
 * the brick sticks out of the extent (or out of the root cube). */
static dacvox_status brick_at(const dacvox_dag_builder *bd, int32_t x0, int32_t y0, int32_t z0, uint64_t *code,
                              int *cut, dacvox_error *err)
{
    const int32_t p[3] = {x0, y0, z0};
    uint32_t index[3];
    int axis;
    *cut = 0;
    for (axis = 0; axis < 3; axis++) {
        int64_t off = (int64_t)p[axis] - bd->ext_min[axis];
        if (off < 0 || p[axis] > bd->ext_max[axis] || off % bd->brick_side != 0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                            "(%ld, %ld, %ld) is not the corner of a brick of side %lu in the extent",
                            (long)x0, (long)y0, (long)z0, (unsigned long)bd->brick_side);
        index[axis] = (uint32_t)(off / bd->brick_side);
        if (p[axis] + (int64_t)bd->brick_side - 1 > bd->ext_max[axis]) *cut = 1;
    }
    *code = dv_morton_encode3(index[0], index[1], index[2]);
    return DACVOX_OK;
}

static dacvox_status push_brick(dacvox_dag_builder *bd, uint64_t code, uint32_t id)
{
    if (!dv_vec_append(&bd->codes, &code, 1)) return DACVOX_ERROR_OUT_OF_MEMORY;
    if (!dv_vec_append(&bd->ids, &id, 1)) {
        bd->codes.len--;
        return DACVOX_ERROR_OUT_OF_MEMORY;
    }
    return DACVOX_OK;
}

/* The part of the brick at p inside the extent, relative to the brick's corner: [lo, hi]. */
static void brick_box(const dacvox_dag_builder *bd, const int32_t p[3], uint32_t lo[3], uint32_t hi[3])
{
    uint32_t last = (1u << bd->cube_log2) - 1u;
    int axis;
    for (axis = 0; axis < 3; axis++) {
        int64_t room = bd->ext_max[axis] - p[axis];
        lo[axis] = 0;
        hi[axis] = room < (int64_t)last ? (uint32_t)room : last;
    }
}

dacvox_status dacvox_dag_builder_add_dense(dacvox_dag_builder *bd, int32_t x0, int32_t y0, int32_t z0,
                                           const uint8_t *cells, dacvox_error *err)
{
    uint64_t code;
    uint32_t id;
    int cut, has = 0;
    dacvox_status s;
    size_t side = bd ? bd->brick_side : 0;

    if (!bd || !cells)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "builder or cells is NULL");
    if (!bd->open) return closed(err);
    s = brick_at(bd, x0, y0, z0, &code, &cut, err);
    if (s != DACVOX_OK) return s;
    bd->dag->meter.refused = 0;
    if (!cut) {
        s = dv_build_dense(&bd->build, bd->brick_depth, cells, side, side * side, &has, &id);
    } else {
        /* Copy the part inside the extent into a cube of the brick's depth, zero elsewhere. */
        const int32_t p[3] = {x0, y0, z0};
        size_t cube = (size_t)1 << bd->cube_log2, x, y, z;
        uint32_t lo[3], hi[3];
        if (!bd->scratch) bd->scratch = (uint8_t *)dv_alloc(bd->build.a, cube * cube * cube);
        if (!bd->scratch) return dv_build_report(&bd->build, DACVOX_ERROR_OUT_OF_MEMORY, err, "brick");
        brick_box(bd, p, lo, hi);
        memset(bd->scratch, 0, cube * cube * cube);
        for (z = 0; z <= hi[2]; z++)
            for (y = 0; y <= hi[1]; y++)
                for (x = 0; x <= hi[0]; x++)
                    bd->scratch[x + cube * (y + cube * z)] = cells[x + side * (y + side * z)];
        s = dv_build_dense(&bd->build, bd->brick_depth, bd->scratch, cube, cube * cube, &has, &id);
    }
    if (s == DACVOX_OK && has) s = push_brick(bd, code, id);
    return s == DACVOX_OK ? s : dv_build_report(&bd->build, s, err, "brick");
}

dacvox_status dacvox_dag_builder_add_sparse(dacvox_dag_builder *bd, int32_t x0, int32_t y0, int32_t z0,
                                            const dacvox_voxel *voxels, size_t count, dacvox_error *err)
{
    const int32_t p[3] = {x0, y0, z0};
    int64_t corner[3], allow_hi[3], keep_hi[3];
    uint64_t code;
    uint32_t id, lo[3], hi[3];
    int cut, has = 0, axis;
    dacvox_status s;

    if (!bd || (!voxels && count))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "builder or voxels is NULL");
    if (!bd->open) return closed(err);
    s = brick_at(bd, x0, y0, z0, &code, &cut, err);
    if (s != DACVOX_OK) return s;
    bd->dag->meter.refused = 0;
    brick_box(bd, p, lo, hi);
    for (axis = 0; axis < 3; axis++) {
        corner[axis] = p[axis];
        allow_hi[axis] = (int64_t)p[axis] + bd->brick_side - 1;
        keep_hi[axis] = (int64_t)p[axis] + hi[axis];
    }
    s = dv_build_sparse(&bd->build, bd->brick_depth, corner, corner, allow_hi, corner, keep_hi, voxels, count, &has,
                        &id, err);
    if (s == DACVOX_OK && has) s = push_brick(bd, code, id);
    return s == DACVOX_OK ? s : dv_build_report(&bd->build, s, err, "brick");
}

dacvox_status dacvox_dag_builder_add_uniform(dacvox_dag_builder *bd, int32_t x0, int32_t y0, int32_t z0,
                                             uint8_t fill, dacvox_error *err)
{
    uint64_t code;
    uint32_t id;
    int cut, has = 1;
    dacvox_status s;

    if (!bd) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "builder is NULL");
    if (!bd->open) return closed(err);
    s = brick_at(bd, x0, y0, z0, &code, &cut, err);
    if (s != DACVOX_OK || fill == 0) return s;
    bd->dag->meter.refused = 0;
    if (!cut) {
        s = dv_build_full(&bd->build, bd->brick_depth, fill, &id);
    } else {
        const int32_t p[3] = {x0, y0, z0};
        uint32_t lo[3], hi[3];
        brick_box(bd, p, lo, hi);
        s = dv_build_box(&bd->build, bd->brick_depth, lo, hi, fill, &has, &id);
    }
    if (s == DACVOX_OK && has) s = push_brick(bd, code, id);
    return s == DACVOX_OK ? s : dv_build_report(&bd->build, s, err, "brick");
}

/* Interns the DAG sub (origin at the brick's corner, voxels inside the brick) into the tables:
 * its depth k is depth levels - sub->levels + k here. Its levels above the brick's cube, if it is
 * larger than the brick, are a chain through octant 0; below a smaller one, single-child nodes
 * lead up to the brick's depth. */
static dacvox_status merge_dag(dacvox_dag_builder *bd, const dv_dag *sub, uint32_t *id, dacvox_error *err)
{
    dv_build *b = &bd->build;
    const dacvox_allocator *a = b->a;
    uint32_t skip = sub->levels > bd->cube_log2 ? sub->levels - bd->cube_log2 : 0;
    /* Depth here of the sub-DAG's root cube; it wraps when that cube is larger than the root,
     * and shift + k is right again (unsigned arithmetic) for every k >= skip used below. */
    uint32_t shift = b->levels - sub->levels;
    uint32_t *below, *here, i, k, node;
    dacvox_status s = DACVOX_OK;

    below = (uint32_t *)dv_alloc_array(a, sub->leaf_count, sizeof(uint32_t));
    if (!below) return DACVOX_ERROR_OUT_OF_MEMORY;
    for (i = 0; i < sub->leaf_count && s == DACVOX_OK; i++) {
        const uint8_t *bytes = sub->leaves + (size_t)i * sub->leaf_bytes;
        uint32_t rec[DV_LEAF_MAX_WORDS], j;
        memset(rec, 0, sizeof rec);
        for (j = 0; j < sub->leaf_bytes; j++) rec[j >> 2] |= (uint32_t)bytes[j] << (8 * (j & 3u));
        s = dv_node_table_intern(&b->tables[b->leaf_depth], rec, b->leaf_words, &below[i]);
    }
    for (k = sub->inner_levels; k-- > skip && s == DACVOX_OK;) {
        const dv_dag_level *lv = &sub->level[k];
        here = (uint32_t *)dv_alloc_array(a, lv->count, sizeof(uint32_t));
        if (!here) {
            s = DACVOX_ERROR_OUT_OF_MEMORY;
            break;
        }
        for (i = 0; i < lv->count && s == DACVOX_OK; i++) {
            uint32_t key[9], n = 1, p;
            key[0] = lv->masks[i];
            for (p = lv->first[i]; p < lv->first[i + 1]; p++) key[n++] = below[lv->children[p]];
            s = dv_node_table_intern(&b->tables[shift + k], key, n, &here[i]);
        }
        dv_free(a, below);
        below = here;
    }
    if (s != DACVOX_OK) {
        dv_free(a, below);
        if (s == DACVOX_ERROR_LIMIT) b->overflow = 1;
        return s;
    }
    /* The node at sub depth skip (the brick's cube or a smaller one) sits at the end of the
     * octant-0 chain from the sub-DAG's root. */
    node = 0;
    for (k = 0; k < skip; k++) {
        const dv_dag_level *lv = &sub->level[k];
        if (lv->masks[node] != 1u) {
            dv_free(a, below);
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                            "the brick DAG has cells outside the brick");
        }
        node = lv->children[lv->first[node]];
    }
    *id = below[node];
    dv_free(a, below);
    for (k = shift + skip; k-- > bd->brick_depth;) {
        uint32_t key[2] = {1u, *id};
        s = dv_node_table_intern(&b->tables[k], key, 2, id);
        if (s != DACVOX_OK) {
            if (s == DACVOX_ERROR_LIMIT) b->overflow = 1;
            return s;
        }
    }
    return DACVOX_OK;
}

dacvox_status dacvox_dag_builder_add_dag(dacvox_dag_builder *bd, int32_t x0, int32_t y0, int32_t z0,
                                         const dacvox_dag *brick, dacvox_error *err)
{
    const int32_t p[3] = {x0, y0, z0};
    uint64_t code;
    uint32_t id, lo[3], hi[3];
    int cut, axis;
    dacvox_status s;

    if (!bd || !brick)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "builder or brick DAG is NULL");
    if (!bd->open) return closed(err);
    s = brick_at(bd, x0, y0, z0, &code, &cut, err);
    if (s != DACVOX_OK) return s;
    if (brick->leaf_log2 != bd->dag->leaf_log2 || brick->geometry_only != bd->dag->geometry_only)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                        "the brick DAG has leaf side %lu %s, the builder leaf side %lu %s",
                        (unsigned long)brick->leaf_side, brick->geometry_only ? "geometry" : "colour",
                        (unsigned long)bd->dag->leaf_side, bd->dag->geometry_only ? "geometry" : "colour");
    if (brick->voxel_count == 0) return DACVOX_OK;
    brick_box(bd, p, lo, hi);
    for (axis = 0; axis < 3; axis++) {
        if (brick->origin[axis] != p[axis])
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                            "the brick DAG's origin (%ld, %ld, %ld) is not the brick corner (%ld, %ld, %ld)",
                            (long)brick->origin[0], (long)brick->origin[1], (long)brick->origin[2], (long)x0,
                            (long)y0, (long)z0);
        if ((int64_t)brick->bbox_max[axis] > (int64_t)p[axis] + hi[axis])
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                            "the brick DAG has cells outside the brick or the extent");
    }
    bd->dag->meter.refused = 0;
    s = merge_dag(bd, brick, &id, err);
    if (s == DACVOX_OK) s = push_brick(bd, code, id);
    return s == DACVOX_OK ? s : dv_build_report(&bd->build, s, err, "brick");
}

dacvox_status dacvox_dag_builder_finish(dacvox_dag_builder *bd, dacvox_dag **out, dacvox_error *err)
{
    dv_dag *dag;
    uint64_t *codes, *tmp = NULL, *sorted;
    uint32_t *ids, *ids_tmp = NULL, *sorted_ids;
    size_t n, i;
    dv_reducer r;
    dacvox_status s = DACVOX_OK;

    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "dag is NULL");
    *out = NULL;
    if (!bd) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "builder is NULL");
    if (!bd->open) return closed(err);
    bd->open = 0;
    dag = bd->dag;
    dag->meter.refused = 0;
    dv_free(bd->build.a, bd->scratch);
    bd->scratch = NULL;
    n = bd->codes.len;
    codes = (uint64_t *)bd->codes.data;
    ids = (uint32_t *)bd->ids.data;

    if (n == 0) { /* the empty DAG */
        dv_build_free(&bd->build);
        dag->levels = dag->inner_levels = 0;
        goto handed_out;
    }
    tmp = (uint64_t *)dv_alloc_array(bd->build.a, n, sizeof(uint64_t));
    ids_tmp = (uint32_t *)dv_alloc_array(bd->build.a, n, sizeof(uint32_t));
    if (!tmp || !ids_tmp) {
        s = DACVOX_ERROR_OUT_OF_MEMORY;
        goto failed;
    }
    if (dv_radix_sort_u64(codes, tmp, ids, ids_tmp, n, 0, 3 * (dag->levels - bd->cube_log2))) {
        sorted = tmp;
        sorted_ids = ids_tmp;
    } else {
        sorted = codes;
        sorted_ids = ids;
    }
    for (i = 1; i < n; i++) {
        if (sorted[i] == sorted[i - 1]) {
            uint32_t bx, by, bz;
            dv_morton_decode3(sorted[i], &bx, &by, &bz);
            s = dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                         "the brick at (%lld, %lld, %lld) was added twice",
                         (long long)(bd->ext_min[0] + (int64_t)bx * bd->brick_side),
                         (long long)(bd->ext_min[1] + (int64_t)by * bd->brick_side),
                         (long long)(bd->ext_min[2] + (int64_t)bz * bd->brick_side));
            goto failed;
        }
    }
    dv_reducer_begin(&r, &bd->build, 0, bd->brick_depth);
    for (i = 0; i < n && s == DACVOX_OK; i++) s = dv_reducer_add(&r, sorted[i], sorted_ids[i]);
    if (s == DACVOX_OK) s = dv_reducer_end(&r);
    dv_free(bd->build.a, tmp);
    dv_free(bd->build.a, ids_tmp);
    tmp = NULL;
    ids_tmp = NULL;
    dv_vec_free(&bd->codes);
    dv_vec_free(&bd->ids);
    if (s == DACVOX_OK && !r.has_root) s = DACVOX_ERROR_INTERNAL;
    if (s == DACVOX_OK) s = dv_build_canonicalize(&bd->build, r.root);
    if (s == DACVOX_OK) s = dv_dag_summarise(dag);
    if (s != DACVOX_OK) goto failed;
    dv_build_free(&bd->build);

handed_out:
    dv_vec_free(&bd->codes);
    dv_vec_free(&bd->ids);
    bd->dag = NULL; /* the caller owns it now; the builder holds nothing else */
    dag->build_peak = dag->meter.peak;
    *out = dag;
    return DACVOX_OK;

failed:
    dv_free(bd->build.a, tmp);
    dv_free(bd->build.a, ids_tmp);
    return dv_build_report(&bd->build, s, err, "brick");
}

dacvox_status dacvox_dag_build_bricks(const int32_t extent_min[3], const int32_t extent_max[3], uint32_t brick_side,
                                      dacvox_brick_fn fn, void *user, const dacvox_build_options *options,
                                      dacvox_dag **out, dacvox_error *err)
{
    dacvox_dag_builder *bd = NULL;
    uint8_t *cells = NULL;
    uint64_t per_axis[3], total, done = 0;
    uint64_t i, j, k;
    int axis;
    dacvox_status s;

    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "dag is NULL");
    *out = NULL;
    if (!fn) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET, "the brick function is NULL");
    s = dacvox_dag_builder_create(extent_min, extent_max, brick_side, options, &bd, err);
    if (s != DACVOX_OK) return s;
    for (axis = 0; axis < 3; axis++)
        per_axis[axis] = ((uint64_t)(bd->ext_max[axis] - bd->ext_min[axis]) + brick_side) / brick_side;
    total = per_axis[0] * per_axis[1] * per_axis[2]; /* each at most 2^21: no overflow */
    if (total > DACVOX_BUILD_MAX_BRICKS) {
        s = dv_error(err, DACVOX_ERROR_LIMIT, "brick", DACVOX_NO_OFFSET,
                     "the extent holds %llu bricks of side %lu, more than 2^32; choose larger bricks",
                     (unsigned long long)total, (unsigned long)brick_side);
        goto done;
    }
    cells = (uint8_t *)dv_alloc(bd->build.a, (size_t)brick_side * brick_side * brick_side);
    if (!cells) {
        s = dv_build_report(&bd->build, DACVOX_ERROR_OUT_OF_MEMORY, err, "brick");
        goto done;
    }
    for (k = 0; k < per_axis[2]; k++)
        for (j = 0; j < per_axis[1]; j++)
            for (i = 0; i < per_axis[0]; i++) {
                const int32_t x0 = (int32_t)(bd->ext_min[0] + (int64_t)(i * brick_side));
                const int32_t y0 = (int32_t)(bd->ext_min[1] + (int64_t)(j * brick_side));
                const int32_t z0 = (int32_t)(bd->ext_min[2] + (int64_t)(k * brick_side));
                dacvox_brick_kind kind = DACVOX_BRICK_EMPTY;
                uint8_t fill = 0;
                s = fn(user, x0, y0, z0, brick_side, cells, &kind, &fill);
                if (s != DACVOX_OK) {
                    dv_error(err, s, "brick", DACVOX_NO_OFFSET, "the brick function failed at (%ld, %ld, %ld): %s",
                             (long)x0, (long)y0, (long)z0, dacvox_status_string(s));
                    goto done;
                }
                if (kind == DACVOX_BRICK_DENSE) s = dacvox_dag_builder_add_dense(bd, x0, y0, z0, cells, err);
                else if (kind == DACVOX_BRICK_FULL) s = dacvox_dag_builder_add_uniform(bd, x0, y0, z0, fill, err);
                else if (kind != DACVOX_BRICK_EMPTY)
                    s = dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "brick", DACVOX_NO_OFFSET,
                                 "the brick function answered kind %d at (%ld, %ld, %ld)", (int)kind, (long)x0,
                                 (long)y0, (long)z0);
                if (s != DACVOX_OK) goto done;
                done++;
                if (options && options->progress && options->progress(options->progress_user, done, total)) {
                    s = dv_error(err, DACVOX_ERROR_CANCELLED, "brick", DACVOX_NO_OFFSET,
                                 "cancelled by the progress callback after %llu of %llu bricks",
                                 (unsigned long long)done, (unsigned long long)total);
                    goto done;
                }
            }
    dv_free(bd->build.a, cells);
    cells = NULL;
    s = dacvox_dag_builder_finish(bd, out, err);
done:
    if (cells) dv_free(bd->build.a, cells);
    dacvox_dag_builder_destroy(bd);
    return s;
}
