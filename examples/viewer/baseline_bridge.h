/* The viewer's one use of libdacvox internals: the Kampe SVDAG32 baseline of a scene (for the B
 * key), built in C (libdacvox/baseline.h is a C header) and handed to C++ as plain words, with
 * the header field its shader is sized by. */
#ifndef DACVOX_VIEWER_BASELINE_BRIDGE_H
#define DACVOX_VIEWER_BASELINE_BRIDGE_H

#include "dacvox/dacvox.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The SVDAG32 array of the voxels' geometry (a geometry-only DAG with 4^3 leaves is built
 * first). *words is malloc'ed (free()); *num_words its length. */
dacvox_status viewer_svdag32_from_voxels(const dacvox_voxel *voxels, size_t count, uint32_t **words,
                                         size_t *num_words, dacvox_error *err);

/* The inner levels of an SVDAG32 array from viewer_svdag32_from_voxels (its shader's
 * DACVOX_INNER_LEVELS). */
uint32_t viewer_svdag32_inner_levels(const uint32_t *words);

#ifdef __cplusplus
}
#endif

#endif
