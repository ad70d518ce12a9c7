/* One call from voxels or a scene to a blob: build the DAG, encode it, free it. */
#include "blob_internal.h"

static dacvox_status build_and_encode(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette,
                                      const dacvox_material *materials, uint32_t num_materials,
                                      const dacvox_build_options *build_options,
                                      const dacvox_blob_options *blob_options, uint32_t **words, size_t *num_words,
                                      dacvox_error *err)
{
    dacvox_dag *dag = NULL;
    dacvox_status st;
    if (words) *words = NULL;
    if (num_words) *num_words = 0;
    if (!words || !num_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET, "NULL argument");
    st = dacvox_dag_build_voxels(voxels, count, build_options, &dag, err);
    if (st == DACVOX_OK)
        st = dacvox_blob_encode(dag, palette, materials, num_materials, blob_options, words, num_words, err);
    dacvox_dag_destroy(dag);
    return st;
}

dacvox_status dacvox_blob_from_voxels(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette,
                                      const dacvox_build_options *build_options,
                                      const dacvox_blob_options *blob_options, uint32_t **words, size_t *num_words,
                                      dacvox_error *err)
{
    return build_and_encode(voxels, count, palette, NULL, 0, build_options, blob_options, words, num_words, err);
}

dacvox_status dacvox_blob_from_scene(const dacvox_scene *scene, const dacvox_build_options *build_options,
                                     const dacvox_blob_options *blob_options, uint32_t **words, size_t *num_words,
                                     dacvox_error *err)
{
    if (!scene) {
        if (words) *words = NULL;
        if (num_words) *num_words = 0;
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET, "NULL scene");
    }
    if ((uint64_t)(size_t)scene->num_voxels != scene->num_voxels)
        return dv_error(err, DACVOX_ERROR_LIMIT, "encode", DACVOX_NO_OFFSET, "%llu voxels do not fit in memory",
                        (unsigned long long)scene->num_voxels);
    /* a geometry-only blob reads every cell as colour 1: palette and materials would be dead weight */
    if (build_options && build_options->geometry_only)
        return build_and_encode(scene->voxels, (size_t)scene->num_voxels, NULL, NULL, 0, build_options, blob_options,
                                words, num_words, err);
    return build_and_encode(scene->voxels, (size_t)scene->num_voxels, scene->palette, scene->materials,
                            scene->num_materials, build_options, blob_options, words, num_words, err);
}
