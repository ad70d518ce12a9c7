/* The reader's entry points: options, reading from memory or a file. */
#include "vox_internal.h"

#include <string.h>

void dacvox_vox_options_defaults(dacvox_vox_options *options)
{
    if (!options) return;
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
    options->allocator = NULL;
    options->include_hidden = 0;
    options->frame = DACVOX_FRAME_STATIC;
    options->flatten = 1;
    options->max_file_bytes = (uint64_t)1 << 30;
    options->max_voxels = (uint64_t)1 << 25; /* placed voxels: at most 1 GiB while sorting */
    options->max_model_side = 2048;
    options->max_nodes = (uint32_t)1 << 20;
    options->max_depth = 4096;
}

static dacvox_status dv_check_options(const dacvox_vox_options *o, dacvox_error *err)
{
    if (o->struct_size < sizeof *o)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "", DACVOX_NO_OFFSET,
                        "options->struct_size is %zu, expected %zu (use dacvox_vox_options_defaults)", o->struct_size,
                        sizeof *o);
    if (!o->max_file_bytes || !o->max_voxels || !o->max_model_side || !o->max_nodes || !o->max_depth)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "", DACVOX_NO_OFFSET,
                        "a limit in the options is 0 (limits must be positive)");
    if (o->frame < DACVOX_FRAME_STATIC)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "", DACVOX_NO_OFFSET,
                        "options->frame is %ld (DACVOX_FRAME_STATIC or a frame >= 0)", (long)o->frame);
    return DACVOX_OK;
}

dacvox_status dacvox_vox_read_memory(const void *data, size_t size, const dacvox_vox_options *options,
                                     dacvox_scene **out, dacvox_error *err)
{
    dacvox_vox_options defaults;
    const dacvox_vox_options *o = options;
    dacvox_scene *scene;
    dv_vox_file f;
    dacvox_status s;
    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "", DACVOX_NO_OFFSET, "out is NULL");
    *out = NULL;
    if (!data && size) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "", DACVOX_NO_OFFSET, "data is NULL");
    if (!o) {
        dacvox_vox_options_defaults(&defaults);
        o = &defaults;
    }
    if ((s = dv_check_options(o, err)) != DACVOX_OK) return s;
    if ((uint64_t)size > o->max_file_bytes)
        return dv_error(err, DACVOX_ERROR_LIMIT, "", DACVOX_NO_OFFSET, "input of %zu bytes exceeds max_file_bytes %llu",
                        size, (unsigned long long)o->max_file_bytes);
    scene = dv_scene_new(o->allocator);
    if (!scene) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
    dv_vox_file_init(&f, o->allocator);
    s = dv_vox_parse(data ? (const uint8_t *)data : (const uint8_t *)"", size, o, scene, &f, err);
    if (s == DACVOX_OK) s = dv_vox_build_instances(&f, o, scene, err);
    if (s == DACVOX_OK && o->flatten) s = dv_vox_flatten(&f, o, scene, err);
    dv_vox_file_free(&f);
    if (s != DACVOX_OK) {
        dacvox_scene_destroy(scene);
        return s;
    }
    *out = scene;
    return DACVOX_OK;
}

dacvox_status dacvox_vox_read_file(const char *path, const dacvox_vox_options *options, dacvox_scene **out,
                                   dacvox_error *err)
{
    dacvox_vox_options defaults;
    const dacvox_vox_options *o = options;
    void *data;
    size_t size;
    dacvox_status s;
    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "", DACVOX_NO_OFFSET, "out is NULL");
    *out = NULL;
    if (!o) {
        dacvox_vox_options_defaults(&defaults);
        o = &defaults;
    }
    if ((s = dv_check_options(o, err)) != DACVOX_OK) return s;
    if ((s = dv_read_file(path, o->allocator, o->max_file_bytes, &data, &size, err)) != DACVOX_OK) return s;
    s = dacvox_vox_read_memory(data, size, o, out, err);
    dv_free(o->allocator, data);
    return s;
}
