/* The blob validator: proves, once, in linear time and without allocating, everything the
 * readers (lookup, decode, stats, the GPU traversal) assume, so they never read outside the
 * blob. Rules in the order they are checked (docs/FORMAT.md, "Validation"): identity and
 * version, sizes, checksums, header fields, directory and levels (rank directories and DACs
 * through their own validators, child indices below their target counts), leaves, palette,
 * materials, and finally the section map (in the payload, no overlap, zero between). */
#include "blob_internal.h"

#include <stdio.h>
#include <string.h>

#define MAX_INNER (DACVOX_DAG_MAX_LEVELS - 1)
#define MAX_SPANS (3 * MAX_INNER + 3)

/* Error at word `word` (reported as a byte offset) of section `where`. */
#define FAIL_AT(status, where, word, ...) dv_error(err, status, where, (uint64_t)(word) * 4u, __VA_ARGS__)
#define INVALID_AT(where, word, ...) FAIL_AT(DACVOX_ERROR_INVALID_BLOB, where, word, __VA_ARGS__)

typedef struct span {
    uint64_t first, end; /* words [first, end) */
} span;

typedef struct checker {
    const uint32_t *w;
    size_t total;
    int known;           /* the minor version is one this library defines in full */
    uint32_t flags, leaf_log2, inner, leaf_count;
    int geometry, inline_masks;
    uint32_t top_leaf_byte; /* highest byte of a colour leaf: the largest colour index a cell holds */
    uint64_t payload;
    uint32_t dir, rec_words;
    span spans[MAX_SPANS];
    unsigned num_spans;
    char where[16];
} checker;

static uint32_t bswap32(uint32_t v)
{
    return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

static int64_t as_int(uint32_t v) { return v <= 0x7FFFFFFFu ? (int64_t)v : (int64_t)v - ((int64_t)1 << 32); }

static const char *level_where(checker *c, uint32_t level)
{
    snprintf(c->where, sizeof c->where, "level %u", (unsigned)(level % 100u)); /* levels < 21 */
    return c->where;
}

/* A sub-validator's error, relabelled with the level and the structure it concerns. */
static dacvox_status relabel(checker *c, dacvox_error *err, dacvox_status st, uint32_t level, const char *what)
{
    if (err && st != DACVOX_OK) {
        size_t n = strlen(what), cap = sizeof err->message - 1, keep = strlen(err->message);
        if (n + 2 + keep > cap) keep = cap > n + 2 ? cap - n - 2 : 0;
        memmove(err->message + n + 2, err->message, keep);
        memcpy(err->message, what, n);
        err->message[n] = ':';
        err->message[n + 1] = ' ';
        err->message[n + 2 + keep] = '\0';
        memcpy(err->where, level_where(c, level), sizeof err->where);
    }
    return st;
}

static void add_span(checker *c, uint64_t first, uint64_t words)
{
    c->spans[c->num_spans].first = first;
    c->spans[c->num_spans].end = first + words;
    c->num_spans++;
}

static dacvox_status check_identity(const uint32_t *w, size_t n, dacvox_error *err)
{
    if (n == 0) return dv_error(err, DACVOX_ERROR_NOT_BLOB, "header", 0, "empty: no blob signature");
    if (w[0] != DV_BLOB_MAGIC0) {
        if (w[0] == bswap32(DV_BLOB_MAGIC0))
            return FAIL_AT(DACVOX_ERROR_NOT_BLOB, "header", 0, "signature byte-swapped: the words were read big-endian");
        if (w[0] == (DV_BLOB_MAGIC0 & ~0x80u))
            return FAIL_AT(DACVOX_ERROR_NOT_BLOB, "header", 0,
                           "signature byte 0 lost its high bit: the file went through a 7-bit channel");
        return FAIL_AT(DACVOX_ERROR_NOT_BLOB, "header", 0, "bad signature %08lx (a .dacvox starts 89 44 56 58)",
                       (unsigned long)w[0]);
    }
    if (n < 2) return FAIL_AT(DACVOX_ERROR_TRUNCATED, "header", n, "blob ends inside its signature");
    if (w[1] != DV_BLOB_MAGIC1)
        return FAIL_AT(DACVOX_ERROR_NOT_BLOB, "header", 1,
                       "signature bytes 4..7 are %08lx, expected 0D 0A 1A 0A: line endings were converted "
                       "(a text-mode transfer?)", (unsigned long)bswap32(w[1]));
    if (n < DV_BLOB_HDR_MINOR + 1u) return FAIL_AT(DACVOX_ERROR_TRUNCATED, "header", n, "blob ends inside its version");
    if (w[DV_BLOB_HDR_MAJOR] != DV_BLOB_MAJOR)
        return FAIL_AT(DACVOX_ERROR_BLOB_VERSION, "header", DV_BLOB_HDR_MAJOR,
                       "format version %lu.%lu: this library reads %u.x", (unsigned long)w[DV_BLOB_HDR_MAJOR],
                       (unsigned long)w[DV_BLOB_HDR_MINOR], DV_BLOB_MAJOR);
    return DACVOX_OK;
}

/* Header size, total size, directory position and checksums: what locates everything else. */
static dacvox_status check_frame(checker *c, dacvox_error *err)
{
    const uint32_t *w = c->w;
    uint32_t hw, total;
    if (c->total < DV_BLOB_HEADER_WORDS)
        return FAIL_AT(DACVOX_ERROR_TRUNCATED, "header", c->total, "blob ends at word %lu inside its %u-word header",
                       (unsigned long)c->total, DV_BLOB_HEADER_WORDS);
    hw = w[DV_BLOB_HDR_HEADER_WORDS];
    total = w[DV_BLOB_HDR_TOTAL_WORDS];
    if (c->known ? hw != DV_BLOB_HEADER_WORDS : hw < DV_BLOB_HEADER_WORDS)
        return INVALID_AT("header", DV_BLOB_HDR_HEADER_WORDS, "header size %lu words, format %u.%u has %u",
                          (unsigned long)hw, DV_BLOB_MAJOR, DV_BLOB_MINOR, DV_BLOB_HEADER_WORDS);
    if (total > c->total)
        return FAIL_AT(DACVOX_ERROR_TRUNCATED, "header", c->total, "blob announces %lu words, only %lu are present",
                       (unsigned long)total, (unsigned long)c->total);
    if (total < c->total)
        return INVALID_AT("header", total, "%lu words follow the blob's announced end at word %lu",
                          (unsigned long)(c->total - total), (unsigned long)total);
    if (hw > total) return INVALID_AT("header", DV_BLOB_HDR_HEADER_WORDS, "header runs past the blob's end");

    c->flags = w[DV_BLOB_HDR_FLAGS];
    c->inner = w[DV_BLOB_HDR_INNER_LEVELS];
    c->dir = hw;
    c->rec_words = w[DV_BLOB_HDR_DIR_RECORD_WORDS];
    c->payload = w[DV_BLOB_HDR_PAYLOAD_OFFSET];
    if (c->known && (c->flags & ~DV_BLOB_FLAGS_KNOWN))
        return INVALID_AT("header", DV_BLOB_HDR_FLAGS, "unknown flag bits %08lx are set",
                          (unsigned long)(c->flags & ~DV_BLOB_FLAGS_KNOWN));
    if (c->inner > MAX_INNER)
        return INVALID_AT("header", DV_BLOB_HDR_INNER_LEVELS, "%lu inner levels: at most %d",
                          (unsigned long)c->inner, MAX_INNER);
    if (c->known ? c->rec_words != DV_BLOB_DIR_RECORD_WORDS : c->rec_words < DV_BLOB_DIR_RECORD_WORDS)
        return INVALID_AT("header", DV_BLOB_HDR_DIR_RECORD_WORDS, "directory records of %lu words, expected %u",
                          (unsigned long)c->rec_words, DV_BLOB_DIR_RECORD_WORDS);
    if (c->payload != (uint64_t)c->dir + (uint64_t)c->inner * c->rec_words || c->payload > total)
        return INVALID_AT("header", DV_BLOB_HDR_PAYLOAD_OFFSET,
                          "payload offset %llu, but %lu directory records of %lu words from word %lu end at %llu "
                          "(blob: %lu words)", (unsigned long long)c->payload, (unsigned long)c->inner,
                          (unsigned long)c->rec_words, (unsigned long)c->dir,
                          (unsigned long long)((uint64_t)c->dir + (uint64_t)c->inner * c->rec_words),
                          (unsigned long)total);

    if (c->flags & DV_BLOB_FLAG_CHECKSUMS) {
        uint32_t h = dv_blob_header_crc(w, (size_t)c->payload);
        uint32_t p = dv_blob_payload_crc(w, (size_t)c->payload, c->total);
        if (h != w[DV_BLOB_HDR_HEADER_CRC])
            return FAIL_AT(DACVOX_ERROR_CHECKSUM, "header", DV_BLOB_HDR_HEADER_CRC,
                           "header CRC32C is %08lx, the header and directory give %08lx",
                           (unsigned long)w[DV_BLOB_HDR_HEADER_CRC], (unsigned long)h);
        if (p != w[DV_BLOB_HDR_PAYLOAD_CRC])
            return FAIL_AT(DACVOX_ERROR_CHECKSUM, "header", DV_BLOB_HDR_PAYLOAD_CRC,
                           "payload CRC32C is %08lx, the payload gives %08lx",
                           (unsigned long)w[DV_BLOB_HDR_PAYLOAD_CRC], (unsigned long)p);
    } else if (w[DV_BLOB_HDR_HEADER_CRC] || w[DV_BLOB_HDR_PAYLOAD_CRC]) {
        return INVALID_AT("header", DV_BLOB_HDR_HEADER_CRC, "CRC words are set but the checksum flag is clear");
    }
    return DACVOX_OK;
}

/* Mode, leaf kind, levels, box and counts. */
static dacvox_status check_scene(checker *c, dacvox_error *err)
{
    const uint32_t *w = c->w;
    uint32_t levels = w[DV_BLOB_HDR_LEVELS], i;
    uint64_t voxels = (uint64_t)w[DV_BLOB_HDR_VOXELS_HI] << 32 | w[DV_BLOB_HDR_VOXELS_LO], volume = 1;
    c->leaf_log2 = (c->flags & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT;
    c->geometry = (c->flags & DV_BLOB_FLAG_GEOMETRY_ONLY) != 0;
    c->inline_masks = (c->flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) != 0;
    c->leaf_count = w[DV_BLOB_HDR_LEAF_COUNT];
    if (c->leaf_log2 != 1 && c->leaf_log2 != 2)
        return INVALID_AT("header", DV_BLOB_HDR_FLAGS, "leaf kind %lu: only 2^3 (1) and 4^3 (2) leaves exist",
                          (unsigned long)c->leaf_log2);
    if (c->inline_masks && (!c->geometry || c->leaf_log2 != 1 || c->inner == 0))
        return INVALID_AT("header", DV_BLOB_HDR_FLAGS, "inline leaf masks need a non-empty geometry-only blob with "
                          "2^3 leaves");
    if (voxels == 0) {
        for (i = DV_BLOB_HDR_ORIGIN; i < DV_BLOB_HDR_BBOX_MAX + 3u; i++)
            if (w[i]) return INVALID_AT("header", i, "empty scene with a non-zero origin or box word");
        if (levels || c->inner || c->leaf_count)
            return INVALID_AT("header", DV_BLOB_HDR_LEVELS, "empty scene with %lu levels, %lu inner levels and %lu "
                              "leaves (all must be 0)", (unsigned long)levels, (unsigned long)c->inner,
                              (unsigned long)c->leaf_count);
        return DACVOX_OK;
    }
    if (levels < c->leaf_log2 + 1 || levels > DACVOX_DAG_MAX_LEVELS || c->inner != levels - c->leaf_log2)
        return INVALID_AT("header", DV_BLOB_HDR_LEVELS, "%lu levels and %lu inner levels do not fit leaves of side %u "
                          "(levels %lu..%d, inner = levels - %lu)", (unsigned long)levels, (unsigned long)c->inner,
                          1u << c->leaf_log2, (unsigned long)(c->leaf_log2 + 1), DACVOX_DAG_MAX_LEVELS,
                          (unsigned long)c->leaf_log2);
    for (i = 0; i < 3; i++) {
        int64_t o = as_int(w[DV_BLOB_HDR_ORIGIN + i]);
        int64_t lo = as_int(w[DV_BLOB_HDR_BBOX_MIN + i]), hi = as_int(w[DV_BLOB_HDR_BBOX_MAX + i]);
        if (lo > hi || lo < o || hi - o >= (int64_t)1 << levels)
            return INVALID_AT("header", DV_BLOB_HDR_BBOX_MIN + i, "axis %lu: box [%lld, %lld] is not inside the root "
                              "cube [%lld, %lld]", (unsigned long)i, (long long)lo, (long long)hi, (long long)o,
                              (long long)(o + ((int64_t)1 << levels) - 1));
        volume *= (uint64_t)(hi - lo + 1);
    }
    if (voxels > volume)
        return INVALID_AT("header", DV_BLOB_HDR_VOXELS_LO, "%llu voxels do not fit a box of %llu cells",
                          (unsigned long long)voxels, (unsigned long long)volume);
    if (c->inline_masks ? c->leaf_count != 0 : c->leaf_count == 0)
        return INVALID_AT("header", DV_BLOB_HDR_LEAF_COUNT, "%lu leaves, but the blob %s a leaf table",
                          (unsigned long)c->leaf_count, c->inline_masks ? "has inline masks instead of" : "needs");
    return DACVOX_OK;
}

/* The span [first, first + words) of a section named by a header pair: inside the payload. */
static dacvox_status check_section(checker *c, const char *where, uint32_t at_word, uint64_t first, uint64_t words,
                                   dacvox_error *err)
{
    if (first < c->payload || first + words > c->total)
        return INVALID_AT(where, at_word, "section of %llu words at word %llu is outside the payload [%llu, %lu)",
                          (unsigned long long)words, (unsigned long long)first, (unsigned long long)c->payload,
                          (unsigned long)c->total);
    add_span(c, first, words);
    return DACVOX_OK;
}

/* A rank directory of level k: placed on its line, consistent, inside the payload. */
static dacvox_status check_rank(checker *c, uint32_t k, uint32_t at, dv_rank_desc d, const char *what,
                                dacvox_error *err)
{
    dacvox_status st;
    if (!dv_blob_rank_placed(d.base, d.count))
        return INVALID_AT(level_where(c, k), at, "%s at word %lu: a 45-node group would cross a 64-byte line", what,
                          (unsigned long)d.base);
    if ((st = dv_rank_validate(c->w, c->total, d, err)) != DACVOX_OK) return relabel(c, err, st, k, what);
    return check_section(c, level_where(c, k), at, d.base, dv_rank_words(d.count), err);
}

/* The record's counts against each other and against the levels around it. */
static dacvox_status check_record(checker *c, uint32_t k, uint32_t prev_pointers, dacvox_error *err)
{
    const uint32_t *rec = c->w + c->dir + (size_t)k * c->rec_words;
    uint32_t at = c->dir + k * c->rec_words;
    uint32_t nodes = rec[DV_BLOB_DIR_NODES], pointers = rec[DV_BLOB_DIR_POINTERS], targets = rec[DV_BLOB_DIR_TARGETS];
    uint32_t shared = rec[DV_BLOB_DIR_SHARED], unique = rec[DV_BLOB_DIR_UNIQUE];
    uint32_t want_targets = k + 1 < c->inner ? c->w[at + c->rec_words + DV_BLOB_DIR_NODES]
                                             : c->inline_masks ? 256u : c->leaf_count;
    uint32_t dac_levels = dv_dac_desc_levels(dv_blob_dac_desc(c->w, k));
    const char *where = level_where(c, k);
    if (nodes == 0 || (k == 0 && nodes != 1) || nodes > prev_pointers)
        return INVALID_AT(where, at + DV_BLOB_DIR_NODES, "%lu nodes (level 0 has 1; a level has 1 to as many as the "
                          "%lu pointers above it)", (unsigned long)nodes, (unsigned long)prev_pointers);
    if (pointers < nodes || (uint64_t)pointers > 8u * (uint64_t)nodes)
        return INVALID_AT(where, at + DV_BLOB_DIR_POINTERS, "%lu children for %lu nodes (1 to 8 per node)",
                          (unsigned long)pointers, (unsigned long)nodes);
    if (targets != want_targets)
        return INVALID_AT(where, at + DV_BLOB_DIR_TARGETS, "children index %lu entries, the level below has %lu",
                          (unsigned long)targets, (unsigned long)want_targets);
    if ((uint64_t)shared + unique != targets || unique > pointers || (c->inline_masks && k + 1 == c->inner && unique))
        return INVALID_AT(where, at + DV_BLOB_DIR_SHARED, "%lu shared and %lu unique entries for %lu targets and %lu "
                          "children", (unsigned long)shared, (unsigned long)unique, (unsigned long)targets,
                          (unsigned long)pointers);
    if ((unique == 0) != (rec[DV_BLOB_DIR_UNIQUE_RANK_BASE] == 0))
        return INVALID_AT(where, at + DV_BLOB_DIR_UNIQUE_RANK_BASE, "unique-mask directory at word %lu for %lu unique "
                          "children (it exists exactly when some are)", (unsigned long)rec[DV_BLOB_DIR_UNIQUE_RANK_BASE],
                          (unsigned long)unique);
    if (rec[DV_BLOB_DIR_ENCODING] != (dac_levels > 1 ? DV_BLOB_ENCODING_DAC : DV_BLOB_ENCODING_PLAIN))
        return INVALID_AT(where, at + DV_BLOB_DIR_ENCODING, "encoding %lu does not match %lu DAC levels (1 plain: 0 or "
                          "1 level, 2 DAC: 2 or more)", (unsigned long)rec[DV_BLOB_DIR_ENCODING],
                          (unsigned long)dac_levels);
    return DACVOX_OK;
}

static dacvox_status check_levels(checker *c, dacvox_error *err)
{
    const uint32_t *w = c->w;
    uint32_t k, prev_pointers = 1;
    for (k = 0; k < c->inner; k++) {
        uint32_t at = c->dir + k * c->rec_words, node, i;
        dv_rank_desc rd = dv_blob_rank_desc(w, k), ud = dv_blob_unique_rank_desc(w, k);
        dv_dac_desc dd = dv_blob_dac_desc(w, k);
        uint32_t shared = dv_blob_record(w, k, DV_BLOB_DIR_SHARED);
        size_t first, extent;
        dacvox_status st;
        if ((st = check_record(c, k, prev_pointers, err)) != DACVOX_OK ||
            (st = check_rank(c, k, at + DV_BLOB_DIR_RANK_BASE, rd, "rank directory", err)) != DACVOX_OK ||
            (ud.ones && (st = check_rank(c, k, at + DV_BLOB_DIR_UNIQUE_RANK_BASE, ud, "unique-mask directory", err)) !=
                            DACVOX_OK))
            return st;
        for (node = 0; node < rd.count; node++) {
            uint32_t mask, base, umask = 0, ubase;
            dv_rank_mask_and_base(w, rd, node, &mask, &base);
            if (ud.ones) dv_rank_mask_and_base(w, ud, node, &umask, &ubase);
            if (mask == 0 || (umask & ~mask))
                return INVALID_AT(level_where(c, k), rd.base + node / DV_RANK_GROUP_NODES * DV_RANK_GROUP_WORDS,
                                  "node %lu: child mask %02lx, unique mask %02lx (a node has a child; its unique "
                                  "children are children)", (unsigned long)node, (unsigned long)mask,
                                  (unsigned long)umask);
        }
        /* stored pointers index the shared entries; unique ones are shared + urank < targets */
        if ((st = dv_dac_validate(w, c->total, dd, shared, &first, &extent, err)) != DACVOX_OK)
            return relabel(c, err, st, k, "pointers");
        if (c->inline_masks && k + 1 == c->inner)
            for (i = 0; i < dd.count; i++)
                if (dv_dac_get(w, dd, i) == 0)
                    return INVALID_AT(level_where(c, k), dd.base, "inline leaf mask %lu is empty", (unsigned long)i);
        if ((st = check_section(c, level_where(c, k), at + DV_BLOB_DIR_DAC_BASE, first, extent, err)) != DACVOX_OK)
            return st;
        prev_pointers = rd.ones;
    }
    return DACVOX_OK;
}

static uint8_t byte_at(const uint32_t *w, uint64_t base, uint64_t b) { return (uint8_t)(w[base + b / 4] >> (8u * (b % 4))); }

static dacvox_status check_leaves(checker *c, dacvox_error *err)
{
    const uint32_t *w = c->w;
    uint64_t first = w[DV_BLOB_HDR_LEAVES_OFFSET], words = w[DV_BLOB_HDR_LEAVES_WORDS];
    uint32_t lb = dv_blob_leaf_bytes(c->leaf_log2, c->geometry), leaf;
    uint64_t bytes = (uint64_t)c->leaf_count * lb, b;
    dacvox_status st;
    if (c->leaf_count == 0) {
        if (first || words)
            return INVALID_AT("leaves", DV_BLOB_HDR_LEAVES_OFFSET, "no leaves, but a leaf section is announced");
        return DACVOX_OK;
    }
    if (words != (bytes + 3) / 4)
        return INVALID_AT("leaves", DV_BLOB_HDR_LEAVES_WORDS, "%llu words for %lu leaves of %lu bytes (need %llu)",
                          (unsigned long long)words, (unsigned long)c->leaf_count, (unsigned long)lb,
                          (unsigned long long)((bytes + 3) / 4));
    if (first % dv_blob_leaf_align(lb))
        return INVALID_AT("leaves", DV_BLOB_HDR_LEAVES_OFFSET, "leaf table at word %llu is not on a %lu-word boundary",
                          (unsigned long long)first, (unsigned long)dv_blob_leaf_align(lb));
    if ((st = check_section(c, "leaves", DV_BLOB_HDR_LEAVES_OFFSET, first, words, err)) != DACVOX_OK) return st;
    for (leaf = 0; leaf < c->leaf_count; leaf++) {
        uint64_t at = (uint64_t)leaf * lb;
        uint32_t any = 0;
        for (b = 0; b < lb; b++) {
            uint32_t v = byte_at(w, first, at + b);
            any |= v;
            if (!c->geometry && v > c->top_leaf_byte) c->top_leaf_byte = v;
        }
        if (!any) return INVALID_AT("leaves", first + at / 4, "leaf %lu is empty", (unsigned long)leaf);
    }
    for (b = bytes; b < words * 4; b++)
        if (byte_at(w, first, b)) return INVALID_AT("leaves", first + b / 4, "padding after the last leaf is not zero");
    return DACVOX_OK;
}

static dacvox_status check_palette_materials(checker *c, dacvox_error *err)
{
    const uint32_t *w = c->w;
    uint32_t po = w[DV_BLOB_HDR_PALETTE_OFFSET], pw = w[DV_BLOB_HDR_PALETTE_WORDS];
    uint32_t mo = w[DV_BLOB_HDR_MATERIALS_OFFSET], mn = w[DV_BLOB_HDR_MATERIAL_COUNT];
    uint32_t mw = w[DV_BLOB_HDR_MATERIAL_WORDS], i, j;
    /* the largest colour index a lookup or a traced hit can return: a renderer indexes the
     * palette with it, so the palette must reach it (a geometry-only blob may have none) */
    uint32_t top = c->inner == 0 ? 0u : c->geometry ? 1u : c->top_leaf_byte;
    dacvox_status st;
    if (pw > DV_BLOB_PALETTE_WORDS || (pw == 0) != (po == 0))
        return INVALID_AT("palette", DV_BLOB_HDR_PALETTE_OFFSET, "palette of %lu words at word %lu (at most 256 words, "
                          "at a non-zero offset when present)", (unsigned long)pw, (unsigned long)po);
    if (top && pw <= top && (pw || !c->geometry))
        return INVALID_AT("palette", DV_BLOB_HDR_PALETTE_WORDS, "palette of %lu words, but cells hold colour index %lu "
                          "(a palette has an entry for every index the cells hold; colour blobs must have one)",
                          (unsigned long)pw, (unsigned long)top);
    if (pw && (st = check_section(c, "palette", DV_BLOB_HDR_PALETTE_OFFSET, po, pw, err)) != DACVOX_OK) return st;
    if (c->known ? mw != DV_BLOB_MATERIAL_WORDS : mw < DV_BLOB_MATERIAL_WORDS)
        return INVALID_AT("materials", DV_BLOB_HDR_MATERIAL_WORDS, "material records of %lu words, expected %u",
                          (unsigned long)mw, DV_BLOB_MATERIAL_WORDS);
    if (mn > 256 || (mn == 0) != (mo == 0))
        return INVALID_AT("materials", DV_BLOB_HDR_MATERIAL_COUNT, "%lu materials at word %lu (at most 256, at a "
                          "non-zero offset when present)", (unsigned long)mn, (unsigned long)mo);
    if (mn && (st = check_section(c, "materials", DV_BLOB_HDR_MATERIALS_OFFSET, mo, (uint64_t)mn * mw, err)) != DACVOX_OK)
        return st;
    for (i = 0; i < mn; i++) {
        const uint32_t *m = w + mo + (size_t)i * mw;
        uint32_t at = mo + i * mw;
        if (m[DV_BLOB_MAT_INDEX] > 255 || (i > 0 && m[DV_BLOB_MAT_INDEX] <= w[at - mw + DV_BLOB_MAT_INDEX]))
            return INVALID_AT("materials", at, "material %lu: palette index %lu (indices are 0..255, strictly "
                              "increasing)", (unsigned long)i, (unsigned long)m[DV_BLOB_MAT_INDEX]);
        if (m[DV_BLOB_MAT_TYPE] > DV_BLOB_MAT_TYPE_MAX)
            return INVALID_AT("materials", at + DV_BLOB_MAT_TYPE, "material %lu: unknown type %lu", (unsigned long)i,
                              (unsigned long)m[DV_BLOB_MAT_TYPE]);
        if (c->known)
            for (j = DV_BLOB_MAT_RESERVED; j < DV_BLOB_MATERIAL_WORDS; j++)
                if (m[j]) return INVALID_AT("materials", at + j, "material %lu: reserved word %lu is not zero",
                                            (unsigned long)i, (unsigned long)j);
    }
    return DACVOX_OK;
}

/* Sections in order without overlap; in a fully known version, every word outside them zero. */
static dacvox_status check_map(checker *c, dacvox_error *err)
{
    uint64_t pos = c->payload, wd;
    unsigned i, j;
    for (i = 1; i < c->num_spans; i++) /* insertion sort by first word: at most 43 spans */
        for (j = i; j > 0 && c->spans[j].first < c->spans[j - 1].first; j--) {
            span t = c->spans[j];
            c->spans[j] = c->spans[j - 1];
            c->spans[j - 1] = t;
        }
    for (i = 0; i <= c->num_spans; i++) {
        uint64_t next = i < c->num_spans ? c->spans[i].first : c->total;
        if (next < pos)
            return INVALID_AT("layout", next, "sections overlap at word %llu", (unsigned long long)next);
        if (c->known)
            for (wd = pos; wd < next; wd++)
                if (c->w[wd]) return INVALID_AT("layout", wd, "word %llu between sections is not zero",
                                                (unsigned long long)wd);
        if (i < c->num_spans) pos = c->spans[i].end;
    }
    return DACVOX_OK;
}

dacvox_status dacvox_blob_validate(const uint32_t *words, size_t num_words, dacvox_error *err)
{
    checker c;
    dacvox_status st;
    if (!words && num_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "validate", DACVOX_NO_OFFSET, "NULL words");
    if ((st = check_identity(words, num_words, err)) != DACVOX_OK) return st;
    memset(&c, 0, sizeof c);
    c.w = words;
    c.total = num_words;
    c.known = words[DV_BLOB_HDR_MINOR] <= DV_BLOB_MINOR;
    if ((st = check_frame(&c, err)) != DACVOX_OK || (st = check_scene(&c, err)) != DACVOX_OK ||
        (st = check_levels(&c, err)) != DACVOX_OK || (st = check_leaves(&c, err)) != DACVOX_OK ||
        (st = check_palette_materials(&c, err)) != DACVOX_OK)
        return st;
    return check_map(&c, err);
}
