/* Scene lifetime: creation with the caller's allocator, destruction, and scenes made from
 * a plain voxel stream (generators, numpy arrays). */
#include "vox_internal.h"

#include <string.h>

typedef struct dv_scene_box {
    dacvox_scene scene;
    dacvox_allocator allocator; /* a copy: the caller's struct need not outlive the scene */
    dv_arena arena;
} dv_scene_box;

dacvox_scene *dv_scene_new(const dacvox_allocator *a)
{
    dv_scene_box *box = (dv_scene_box *)dv_alloc(a, sizeof *box);
    if (!box) return NULL;
    memset(box, 0, sizeof *box);
    if (a) box->allocator = *a;
    dv_arena_init(&box->arena, &box->allocator);
    box->scene.internal_ = box;
    return &box->scene;
}

dv_arena *dv_scene_arena(dacvox_scene *scene)
{
    return &((dv_scene_box *)scene->internal_)->arena;
}

void dacvox_scene_destroy(dacvox_scene *scene)
{
    dv_scene_box *box;
    dacvox_allocator a;
    if (!scene) return;
    box = (dv_scene_box *)scene->internal_;
    a = box->allocator;
    dv_arena_free(&box->arena);
    dv_free(&a, box);
}

dacvox_status dacvox_scene_from_voxels(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette,
                                       const dacvox_allocator *allocator, dacvox_scene **out, dacvox_error *err)
{
    dacvox_scene *scene;
    dacvox_voxel *v, *tmp;
    size_t i, n;
    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "out is NULL");
    *out = NULL;
    if (!voxels && count)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "voxels is NULL");
    for (i = 0; i < count; i++)
        if (voxels[i].c == 0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                            "voxel %zu at (%ld, %ld, %ld) has colour index 0 (empty)", i, (long)voxels[i].x,
                            (long)voxels[i].y, (long)voxels[i].z);
    scene = dv_scene_new(allocator);
    if (!scene) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory");
    v = (dacvox_voxel *)dv_arena_alloc_array(dv_scene_arena(scene), count, sizeof *v);
    tmp = (dacvox_voxel *)dv_alloc_array(allocator, count, sizeof *tmp);
    if (!v || !tmp) {
        dv_free(allocator, tmp);
        dacvox_scene_destroy(scene);
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory (%zu voxels)",
                        count);
    }
    for (i = 0; i < count; i++) {
        v[i] = voxels[i];
        memset(v[i].reserved, 0, sizeof v[i].reserved);
    }
    dv_voxels_sort(v, tmp, count);
    dv_free(allocator, tmp);
    n = dv_voxels_unique(v, count, 1);
    scene->version = 200;
    scene->voxels = v;
    scene->num_voxels = n;
    for (i = 0; i < n; i++) {
        const int32_t c[3] = {v[i].x, v[i].y, v[i].z};
        int k;
        for (k = 0; k < 3; k++) {
            if (i == 0 || c[k] < scene->bbox_min[k]) scene->bbox_min[k] = c[k];
            if (i == 0 || c[k] > scene->bbox_max[k]) scene->bbox_max[k] = c[k];
        }
    }
    memcpy(scene->palette, palette ? palette : dacvox_default_palette(), sizeof scene->palette);
    scene->has_palette = palette != NULL;
    *out = scene;
    return DACVOX_OK;
}
