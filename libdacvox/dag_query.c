/* The DAG object: build options, creation of the empty shell, destruction, read-only queries. */
#include "dag.h"

#include <string.h>

void dacvox_build_options_defaults(dacvox_build_options *options)
{
    if (!options) return;
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
    options->leaf_side = 2;
    options->max_memory = DACVOX_BUILD_DEFAULT_MAX_MEMORY;
}

uint32_t dv_dag_leaf_bytes(uint32_t leaf_log2, int geometry_only)
{
    static const uint32_t colour[3] = {1, 8, 64}, geometry[3] = {1, 1, 8};
    return geometry_only ? geometry[leaf_log2] : colour[leaf_log2];
}

dacvox_status dv_dag_create(const dacvox_build_options *options, dv_dag **out, dacvox_error *err)
{
    dacvox_build_options defaults;
    dv_dag *dag;
    uint32_t log2;

    *out = NULL;
    if (!options) {
        dacvox_build_options_defaults(&defaults);
        options = &defaults;
    }
    if (options->struct_size < sizeof *options)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.struct_size is %lu, expected %lu (use dacvox_build_options_defaults)",
                        (unsigned long)options->struct_size, (unsigned long)sizeof *options);
    if (options->leaf_side == 1) log2 = 0;
    else if (options->leaf_side == 2) log2 = 1;
    else if (options->leaf_side == 4) log2 = 2;
    else
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.leaf_side is %lu; it must be 1, 2 or 4", (unsigned long)options->leaf_side);
    if (options->max_memory == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.max_memory is 0; it must be positive");
    if (options->allocator && (!options->allocator->alloc || !options->allocator->free))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.allocator must set both alloc and free");

    dag = (dv_dag *)dv_alloc(options->allocator, sizeof *dag);
    if (!dag)
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "build", DACVOX_NO_OFFSET,
                        "out of memory while building the DAG");
    memset(dag, 0, sizeof *dag);
    dv_meter_init(&dag->meter, options->allocator, options->max_memory);
    dag->leaf_log2 = log2;
    dag->leaf_side = 1u << log2;
    dag->geometry_only = options->geometry_only != 0;
    dag->leaf_bytes = dv_dag_leaf_bytes(log2, dag->geometry_only);
    *out = dag;
    return DACVOX_OK;
}

void dv_dag_set_levels(dv_dag *dag, uint64_t largest_side)
{
    uint32_t levels = 0;
    while (((uint64_t)1 << levels) < largest_side) levels++;
    if (levels < dag->leaf_log2 + 1) levels = dag->leaf_log2 + 1; /* the root is always an inner node */
    dag->levels = levels;
    dag->inner_levels = levels - dag->leaf_log2;
}

void dacvox_dag_destroy(dacvox_dag *dag)
{
    const dacvox_allocator *a;
    dacvox_allocator parent;
    uint32_t d;
    if (!dag) return;
    a = &dag->meter.a;
    if (dag->level) {
        for (d = 0; d < dag->inner_levels; d++) {
            dv_free(a, dag->level[d].masks);
            dv_free(a, dag->level[d].first);
            dv_free(a, dag->level[d].children);
            dv_free(a, dag->level[d].refs);
        }
        dv_free(a, dag->level);
    }
    dv_free(a, dag->leaves);
    dv_free(a, dag->leaf_refs);
    parent = dag->meter.parent;
    dv_free(parent.alloc ? &parent : NULL, dag);
}

uint32_t dacvox_dag_levels(const dacvox_dag *dag) { return dag->levels; }
uint32_t dacvox_dag_inner_levels(const dacvox_dag *dag) { return dag->inner_levels; }
uint64_t dacvox_dag_voxel_count(const dacvox_dag *dag) { return dag->voxel_count; }
uint32_t dacvox_dag_leaf_side(const dacvox_dag *dag) { return dag->leaf_side; }
int dacvox_dag_geometry_only(const dacvox_dag *dag) { return dag->geometry_only; }
uint32_t dacvox_dag_leaf_count(const dacvox_dag *dag) { return dag->leaf_count; }
uint64_t dacvox_dag_memory_bytes(const dacvox_dag *dag) { return dag->meter.live; }
uint64_t dacvox_dag_build_peak_bytes(const dacvox_dag *dag) { return dag->build_peak; }

void dacvox_dag_origin(const dacvox_dag *dag, int32_t origin[3])
{
    memcpy(origin, dag->origin, sizeof dag->origin);
}

int dacvox_dag_bbox(const dacvox_dag *dag, int32_t min[3], int32_t max[3])
{
    if (dag->voxel_count == 0) return 0;
    memcpy(min, dag->bbox_min, sizeof dag->bbox_min);
    memcpy(max, dag->bbox_max, sizeof dag->bbox_max);
    return 1;
}

uint32_t dacvox_dag_level_nodes(const dacvox_dag *dag, uint32_t level)
{
    return level < dag->inner_levels ? dag->level[level].count : 0;
}
