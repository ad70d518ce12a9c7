/* Flattening: every included instance's model cells placed in world cells,
 *     world = floor(R * (p + 0.5 - floor(s / 2)) + t),
 * computed exactly in doubled units (2p + 1 - 2 floor(s/2) is odd, so R times it plus 2t is
 * odd and the floor of its half is (w - 1) / 2). Overlaps keep MagicaVoxel's precedence:
 * from version 200 the first instance in scene order wins a cell, before it the last. */
#include "vox_internal.h"

#include <string.h>

static dacvox_status dv_flat_oom(dacvox_error *err, uint64_t n)
{
    return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory placing %llu voxels",
                    (unsigned long long)n);
}

/* Places one instance's cells at out[]. Returns 0 if a cell falls outside int32. */
static int dv_place(const dacvox_instance *in, const dacvox_model *m, const dv_vox_cells *cells, dacvox_voxel *out)
{
    int64_t base[3], lo = INT32_MIN, hi = INT32_MAX;
    int axis[3] = {0, 1, 2}, sign[3] = {1, 1, 1}, r, k;
    size_t i;
    for (r = 0; r < 3; r++) {
        for (k = 0; k < 3; k++) {
            if (in->matrix[r * 3 + k]) {
                axis[r] = k;
                sign[r] = in->matrix[r * 3 + k];
            }
        }
    }
    /* doubled model-centred coordinate of p is 2p + (1 - 2 floor(s/2)) */
    for (k = 0; k < 3; k++) base[k] = 1 - 2 * (int64_t)(m->size[k] / 2);
    for (i = 0; i < cells->count; i++) {
        const uint8_t *q = cells->xyzc + 4 * i;
        int64_t w[3];
        for (r = 0; r < 3; r++) {
            int64_t d = 2 * (int64_t)q[axis[r]] + base[axis[r]];
            w[r] = ((sign[r] < 0 ? -d : d) + 2 * (int64_t)in->translation[r] - 1) / 2;
            if (w[r] < lo || w[r] > hi) return 0;
        }
        out[i].x = (int32_t)w[0];
        out[i].y = (int32_t)w[1];
        out[i].z = (int32_t)w[2];
        out[i].c = q[3];
        memset(out[i].reserved, 0, sizeof out[i].reserved);
    }
    return 1;
}

dacvox_status dv_vox_flatten(const dv_vox_file *f, const dacvox_vox_options *o, dacvox_scene *scene,
                             dacvox_error *err)
{
    const dv_vox_cells *cells = (const dv_vox_cells *)f->cells.data;
    uint64_t total = 0;
    size_t i, n = 0, unique;
    dacvox_voxel *v, *tmp, *out;
    for (i = 0; i < scene->num_instances; i++) {
        const dacvox_instance *in = &scene->instances[i];
        if (in->hidden && !o->include_hidden) continue;
        total += cells[in->model].count;
        if (total > o->max_voxels)
            return dv_error(err, DACVOX_ERROR_LIMIT, "", DACVOX_NO_OFFSET,
                            "the instances place more than max_voxels (%llu) voxels",
                            (unsigned long long)o->max_voxels);
    }
    if (total > SIZE_MAX / (2 * sizeof(dacvox_voxel))) return dv_flat_oom(err, total);
    v = (dacvox_voxel *)dv_alloc_array(f->a, (size_t)total, sizeof *v);
    tmp = (dacvox_voxel *)dv_alloc_array(f->a, (size_t)total, sizeof *tmp);
    if (!v || !tmp) {
        dv_free(f->a, v);
        dv_free(f->a, tmp);
        return dv_flat_oom(err, total);
    }
    for (i = 0; i < scene->num_instances; i++) {
        const dacvox_instance *in = &scene->instances[i];
        if (in->hidden && !o->include_hidden) continue;
        if (!dv_place(in, &scene->models[in->model], &cells[in->model], v + n)) {
            dv_free(f->a, v);
            dv_free(f->a, tmp);
            return dv_error(err, DACVOX_ERROR_MALFORMED, "", DACVOX_NO_OFFSET,
                            "instance %lu (model %lu) places voxels outside the int32 range of world cells",
                            (unsigned long)i, (unsigned long)in->model);
        }
        n += cells[in->model].count;
    }
    dv_voxels_sort(v, tmp, n);
    dv_free(f->a, tmp);
    unique = dv_voxels_unique(v, n, scene->version < 200);
    out = (dacvox_voxel *)dv_arena_alloc_array(dv_scene_arena(scene), unique, sizeof *out);
    if (!out) {
        dv_free(f->a, v);
        return dv_flat_oom(err, unique);
    }
    if (unique) memcpy(out, v, unique * sizeof *out);
    dv_free(f->a, v);
    scene->voxels = out;
    scene->num_voxels = unique;
    for (i = 0; i < unique; i++) {
        const int32_t c[3] = {out[i].x, out[i].y, out[i].z};
        int k;
        for (k = 0; k < 3; k++) {
            if (i == 0 || c[k] < scene->bbox_min[k]) scene->bbox_min[k] = c[k];
            if (i == 0 || c[k] > scene->bbox_max[k]) scene->bbox_max[k] = c[k];
        }
    }
    return DACVOX_OK;
}
