/* What a blob holds and where its bytes go, per section and per level. */
#include "blob_internal.h"

#include <string.h>

static int32_t as_int(uint32_t v) { return v <= 0x7FFFFFFFu ? (int32_t)v : -(int32_t)(~v) - 1; }

dacvox_status dacvox_blob_get_stats(const uint32_t *words, size_t num_words, dacvox_blob_stats *stats, dacvox_error *err)
{
    const uint32_t *w = words;
    uint32_t flags, k, i;
    uint64_t accounted;
    dacvox_status st;
    if (!stats) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "stats", DACVOX_NO_OFFSET, "NULL argument");
    memset(stats, 0, sizeof *stats);
    if ((st = dacvox_blob_validate(words, num_words, err)) != DACVOX_OK) return st;
    flags = w[DV_BLOB_HDR_FLAGS];
    stats->format_major = w[DV_BLOB_HDR_MAJOR];
    stats->format_minor = w[DV_BLOB_HDR_MINOR];
    stats->voxels = (uint64_t)w[DV_BLOB_HDR_VOXELS_HI] << 32 | w[DV_BLOB_HDR_VOXELS_LO];
    for (i = 0; i < 3; i++) {
        stats->origin[i] = as_int(w[DV_BLOB_HDR_ORIGIN + i]);
        stats->bbox_min[i] = as_int(w[DV_BLOB_HDR_BBOX_MIN + i]);
        stats->bbox_max[i] = as_int(w[DV_BLOB_HDR_BBOX_MAX + i]);
    }
    stats->levels = w[DV_BLOB_HDR_LEVELS];
    stats->inner_levels = w[DV_BLOB_HDR_INNER_LEVELS];
    stats->leaf_side = 1u << ((flags & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT);
    stats->geometry_only = (flags & DV_BLOB_FLAG_GEOMETRY_ONLY) != 0;
    stats->leaf_masks_inline = (flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) != 0;
    stats->checksums = (flags & DV_BLOB_FLAG_CHECKSUMS) != 0;
    stats->leaves = w[DV_BLOB_HDR_LEAF_COUNT];
    stats->materials = w[DV_BLOB_HDR_MATERIAL_COUNT];
    stats->has_palette = w[DV_BLOB_HDR_PALETTE_WORDS] != 0;
    stats->palette_entries = w[DV_BLOB_HDR_PALETTE_WORDS];

    stats->bytes_total = 4u * (uint64_t)num_words;
    stats->bytes_header = 4u * (uint64_t)w[DV_BLOB_HDR_HEADER_WORDS];
    stats->bytes_directory = 4u * ((uint64_t)w[DV_BLOB_HDR_PAYLOAD_OFFSET] - w[DV_BLOB_HDR_HEADER_WORDS]);
    stats->bytes_palette = 4u * (uint64_t)w[DV_BLOB_HDR_PALETTE_WORDS];
    stats->bytes_materials = 4u * (uint64_t)w[DV_BLOB_HDR_MATERIAL_COUNT] * w[DV_BLOB_HDR_MATERIAL_WORDS];
    stats->bytes_leaves = 4u * (uint64_t)w[DV_BLOB_HDR_LEAVES_WORDS];
    for (k = 0; k < stats->inner_levels; k++) {
        dacvox_blob_level_stats *l = &stats->level[k];
        dv_rank_desc rd = dv_blob_rank_desc(w, k);
        dv_dac_desc dd = dv_blob_dac_desc(w, k);
        size_t first = 0, extent = 0;
        /* validated above, so this succeeds; it runs again only for the extent it reports
         * (without a value bound it decodes nothing: cheap) */
        (void)dv_dac_validate(w, num_words, dd, DV_DAC_NO_BOUND, &first, &extent, NULL);
        l->nodes = rd.count;
        l->pointers = rd.ones;
        l->targets = dv_blob_record(w, k, DV_BLOB_DIR_TARGETS);
        l->unique = dv_blob_record(w, k, DV_BLOB_DIR_UNIQUE);
        l->dac_levels = dv_dac_desc_levels(dd);
        l->encoding = l->dac_levels > 1 ? DACVOX_BLOB_DAC : DACVOX_BLOB_PLAIN;
        for (i = 0; i < 8; i++) l->dac_widths[i] = (uint8_t)dv_dac_desc_width(dd, i);
        l->masks_rank_bytes = 4u * dv_rank_words(rd.count) * (l->unique ? 2u : 1u);
        l->pointer_bytes = 4u * (uint64_t)extent;
        stats->nodes_total += l->nodes;
        stats->pointers_total += l->pointers;
        stats->bytes_masks_rank += l->masks_rank_bytes;
        stats->bytes_pointers += l->pointer_bytes;
    }
    accounted = stats->bytes_header + stats->bytes_directory + stats->bytes_palette + stats->bytes_materials +
                stats->bytes_leaves + stats->bytes_masks_rank + stats->bytes_pointers;
    stats->bytes_padding = stats->bytes_total - accounted;
    stats->bits_per_voxel = stats->voxels ? 8.0 * (double)stats->bytes_total / (double)stats->voxels : 0.0;
    return DACVOX_OK;
}
