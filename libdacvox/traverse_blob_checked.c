/* The .dacvox blob traversal in checked mode (DACVOX_BOUNDS_CHECK): safe on words that were
 * never validated. The GPU's checked shader gives the same answers, bit for bit. */
#define DVT_PREFIX dv_trace_blob_checked
#define DACVOX_BOUNDS_CHECK 1
#include "traverse_shared.h"

void dv_trace_blob_checked_init(dvt_buf *buf, uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS],
                                const uint32_t *words, size_t num_words)
{
    buf->words = words;
    buf->num_words = words ? num_words : 0;
    buf->level = NULL;
    buf->reads = buf->header_reads = buf->steps = 0;
    dvt_fill_levels(buf, level);
    buf->level = level;
}
