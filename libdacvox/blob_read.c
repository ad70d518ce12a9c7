/* Reference readers of a validated blob and the point lookup built on them, written in the
 * common subset of C99 and GLSL 4.30 (only 32-bit unsigned arithmetic on word reads, no
 * recursion) so the GLSL traversal can mirror them line by line: words[i] -> read_u32(i). */
#include "blob_internal.h"

uint32_t dv_blob_record(const uint32_t *words, uint32_t level, uint32_t field)
{
    return words[words[DV_BLOB_HDR_HEADER_WORDS] + level * words[DV_BLOB_HDR_DIR_RECORD_WORDS] + field];
}

dv_rank_desc dv_blob_rank_desc(const uint32_t *words, uint32_t level)
{
    dv_rank_desc d;
    d.base = dv_blob_record(words, level, DV_BLOB_DIR_RANK_BASE);
    d.count = dv_blob_record(words, level, DV_BLOB_DIR_NODES);
    d.ones = dv_blob_record(words, level, DV_BLOB_DIR_POINTERS);
    return d;
}

dv_rank_desc dv_blob_unique_rank_desc(const uint32_t *words, uint32_t level)
{
    dv_rank_desc d;
    d.base = dv_blob_record(words, level, DV_BLOB_DIR_UNIQUE_RANK_BASE);
    d.count = dv_blob_record(words, level, DV_BLOB_DIR_NODES);
    d.ones = dv_blob_record(words, level, DV_BLOB_DIR_UNIQUE);
    return d;
}

dv_dac_desc dv_blob_dac_desc(const uint32_t *words, uint32_t level)
{
    dv_dac_desc d;
    d.base = dv_blob_record(words, level, DV_BLOB_DIR_DAC_BASE);
    d.count = dv_blob_record(words, level, DV_BLOB_DIR_POINTERS) - dv_blob_record(words, level, DV_BLOB_DIR_UNIQUE);
    d.widths_lo = dv_blob_record(words, level, DV_BLOB_DIR_DAC_WIDTHS_LO);
    d.widths_hi = dv_blob_record(words, level, DV_BLOB_DIR_DAC_WIDTHS_HI);
    return d;
}

uint32_t dv_blob_child(const uint32_t *words, uint32_t level, uint32_t node, uint32_t mask, uint32_t base,
                       uint32_t c)
{
    uint32_t below = (1u << c) - 1u;
    uint32_t rank = base + dv_popcount32(mask & below);
    uint32_t urank = 0u;
    if (dv_blob_record(words, level, DV_BLOB_DIR_UNIQUE) != 0u) {
        uint32_t umask, ubase;
        dv_rank_mask_and_base(words, dv_blob_unique_rank_desc(words, level), node, &umask, &ubase);
        urank = ubase + dv_popcount32(umask & below);
        if (((umask >> c) & 1u) != 0u) return dv_blob_record(words, level, DV_BLOB_DIR_SHARED) + urank;
    }
    return dv_dac_get(words, dv_blob_dac_desc(words, level), rank - urank);
}

uint32_t dv_blob_leaf_cell(const uint32_t *words, uint32_t leaf, uint32_t cell)
{
    uint32_t flags = words[DV_BLOB_HDR_FLAGS];
    uint32_t base = words[DV_BLOB_HDR_LEAVES_OFFSET];
    uint32_t leaf_log2 = (flags & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT;
    if ((flags & DV_BLOB_FLAG_GEOMETRY_ONLY) != 0u) {
        uint32_t bits;
        if ((flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) != 0u) bits = leaf;
        else if (leaf_log2 == 1u) bits = words[base + (leaf >> 2)] >> (8u * (leaf & 3u)); /* 1 byte per leaf */
        else bits = words[base + 2u * leaf + (cell >> 5)];                                 /* 64-bit mask */
        return (bits >> (cell & 31u)) & 1u;
    }
    /* colour: one byte per cell, 2 words per 2^3 leaf, 16 per 4^3 leaf */
    {
        uint32_t leaf_words = leaf_log2 == 1u ? 2u : 16u;
        return (words[base + leaf * leaf_words + (cell >> 2)] >> (8u * (cell & 3u))) & 0xFFu;
    }
}

/* A header word as the int32 it stores (GLSL: int(v)). */
static int32_t as_int(uint32_t v) { return v <= 0x7FFFFFFFu ? (int32_t)v : -(int32_t)(~v) - 1; }

static int inside_bbox(const uint32_t *words, uint32_t axis, int32_t v)
{
    return v >= as_int(words[DV_BLOB_HDR_BBOX_MIN + axis]) && v <= as_int(words[DV_BLOB_HDR_BBOX_MAX + axis]);
}

uint32_t dacvox_blob_lookup(const uint32_t *words, int32_t x, int32_t y, int32_t z)
{
    uint32_t levels = words[DV_BLOB_HDR_LEVELS];
    uint32_t inner = words[DV_BLOB_HDR_INNER_LEVELS];
    uint32_t leaf_log2 = (words[DV_BLOB_HDR_FLAGS] & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT;
    uint32_t rx, ry, rz, node = 0u, level, leaf_mask, cell;
    /* the box test first: it is cheap, and inside it the offsets from the origin are below 2^L
     * (the root cube may reach past INT32_MAX, where 32-bit offsets would wrap) */
    if (inner == 0u || !inside_bbox(words, 0u, x) || !inside_bbox(words, 1u, y) || !inside_bbox(words, 2u, z))
        return 0u;
    rx = (uint32_t)x - words[DV_BLOB_HDR_ORIGIN];
    ry = (uint32_t)y - words[DV_BLOB_HDR_ORIGIN + 1u];
    rz = (uint32_t)z - words[DV_BLOB_HDR_ORIGIN + 2u];
    for (level = 0u; level < inner; level++) {
        uint32_t bit = levels - 1u - level;
        uint32_t c = ((rx >> bit) & 1u) | (((ry >> bit) & 1u) << 1) | (((rz >> bit) & 1u) << 2);
        uint32_t mask, base;
        dv_rank_mask_and_base(words, dv_blob_rank_desc(words, level), node, &mask, &base);
        if (((mask >> c) & 1u) == 0u) return 0u;
        node = dv_blob_child(words, level, node, mask, base, c);
    }
    leaf_mask = (1u << leaf_log2) - 1u;
    cell = (rx & leaf_mask) | ((ry & leaf_mask) << leaf_log2) | ((rz & leaf_mask) << (2u * leaf_log2));
    return dv_blob_leaf_cell(words, node, cell);
}

/* C only (the GPU reads the palette words directly, entry c at PALETTE_OFFSET + c). */
uint32_t dacvox_blob_get_palette(const uint32_t *words, dacvox_rgba palette[256])
{
    uint32_t at = words[DV_BLOB_HDR_PALETTE_OFFSET], entries = words[DV_BLOB_HDR_PALETTE_WORDS], c;
    for (c = 0u; c < 256u; c++) {
        uint32_t v = c < entries ? words[at + c] : 0u;
        palette[c].r = (uint8_t)(v & 0xFFu);
        palette[c].g = (uint8_t)((v >> 8) & 0xFFu);
        palette[c].b = (uint8_t)((v >> 16) & 0xFFu);
        palette[c].a = (uint8_t)(v >> 24);
    }
    return entries;
}
