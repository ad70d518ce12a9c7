/* Placement rules the encoder follows and the validator enforces: a rank query and a leaf
 * record each stay inside one 64-byte line, without padding small sections to a full line. */
#include "blob_internal.h"

uint32_t dv_blob_leaf_bytes(uint32_t leaf_log2, int geometry_only)
{
    if (geometry_only) return leaf_log2 == 1 ? 1u : 8u;
    return leaf_log2 == 1 ? 8u : 64u;
}

/* Words a query may read in a directory of one group: the anchor and the mask words. */
static uint64_t single_group_words(uint32_t nodes) { return 1u + (nodes + 2u) / 3u; }

int dv_blob_rank_placed(uint64_t base, uint32_t nodes)
{
    if (base % DV_BLOB_LINE_WORDS == 0) return 1;
    return nodes <= DV_RANK_GROUP_NODES && base % DV_BLOB_LINE_WORDS + single_group_words(nodes) <= DV_BLOB_LINE_WORDS;
}

uint64_t dv_blob_place_rank(uint64_t pos, uint32_t nodes)
{
    if (dv_blob_rank_placed(pos, nodes)) return pos;
    return (pos + DV_BLOB_LINE_WORDS - 1) / DV_BLOB_LINE_WORDS * DV_BLOB_LINE_WORDS;
}

uint32_t dv_blob_leaf_align(uint32_t bytes) { return bytes < 4u ? 1u : bytes / 4u; }
