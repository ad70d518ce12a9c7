/* See baseline_bridge.h. */
#include "baseline_bridge.h"

#include "baseline.h"

#include <stdlib.h>
#include <string.h>

dacvox_status viewer_svdag32_from_voxels(const dacvox_voxel *voxels, size_t count, uint32_t **words,
                                         size_t *num_words, dacvox_error *err)
{
    dacvox_build_options opt;
    dacvox_dag *dag = NULL;
    dv_svdag32 s;
    dacvox_status st;
    *words = NULL;
    *num_words = 0;
    dacvox_build_options_defaults(&opt);
    opt.geometry_only = 1;
    opt.leaf_side = 4;
    st = dacvox_dag_build_voxels(voxels, count, &opt, &dag, err);
    if (st == DACVOX_OK) st = dv_svdag32_build(dag, NULL, &s, err);
    dacvox_dag_destroy(dag);
    if (st != DACVOX_OK) return st;
    /* Copied out so that the caller frees with free() and never sees dv_svdag32. */
    *words = (uint32_t *)malloc(s.word_count * sizeof(uint32_t));
    if (*words) {
        memcpy(*words, s.words, s.word_count * sizeof(uint32_t));
        *num_words = s.word_count;
    } else {
        st = DACVOX_ERROR_OUT_OF_MEMORY;
        if (err) {
            memset(err, 0, sizeof *err);
            err->status = st;
            err->offset = DACVOX_NO_OFFSET;
            strcpy(err->message, "out of memory copying the SVDAG32 array");
        }
    }
    dv_svdag32_free(&s);
    return st;
}

uint32_t viewer_svdag32_inner_levels(const uint32_t *words) { return words[DV_SVDAG32_LEAF_DEPTH]; }
