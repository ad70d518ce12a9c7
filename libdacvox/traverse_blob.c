/* The .dacvox blob traversal (glsl/dacvox.glsl compiled as C), and the level table it reads. */
#define DVT_PREFIX dv_trace_blob
#include "traverse_shared.h"

void dv_trace_blob_levels(const uint32_t *words, uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS])
{
    dvt_buf b;
    b.words = words;
    b.level = NULL;
    dvt_fill_levels(&b, level);
}
