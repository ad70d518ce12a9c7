/* The .dacvox blob traversal (glsl/dacvox.glsl compiled as C), and the level table it reads. */
#define DVT_PREFIX dv_trace_blob
#include "traverse_shared.h"

void dv_trace_blob_levels(const uint32_t *words, uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS])
{
    dvt_buf b;
    dvt_buf *buf = &b;
    uint32_t inner = words[DV_BLOB_HDR_INNER_LEVELS], k, f;
    b.words = words;
    b.level = NULL;
    for (k = 0; k < DVT_MAX_INNER; k++)
        for (f = 0; f < DVT_LEVEL_WORDS; f++) level[k * DVT_LEVEL_WORDS + f] = k < inner ? dvt_level_source(buf, k, f) : 0u;
}
