/* The rank directory over 8-bit child masks: size, writer, reference reader and validator
 * (layout: rank.h, docs/DAC.md). */
#include "rank.h"
#include "util.h"

#include <string.h>

#define GPU_WORD_LIMIT ((uint64_t)1 << 32)
/* Mask words before the group's anchor point (node 21 = the first node of word 1 + 7). */
#define WORDS_BEFORE_ANCHOR 7u
#define MASK_WORDS (DV_RANK_GROUP_WORDS - 1u)

/* Words of the groups alone; the two trailer words follow them. */
static uint64_t group_words(uint64_t n)
{
    uint64_t rest = n % DV_RANK_GROUP_NODES;
    return n / DV_RANK_GROUP_NODES * DV_RANK_GROUP_WORDS + (rest ? 1 + (rest + 2) / 3 : 0);
}

uint64_t dv_rank_words(uint64_t n) { return group_words(n) + DV_RANK_TRAILER_WORDS; }

void dv_rank_desc_to_words(dv_rank_desc desc, uint32_t out[DV_RANK_DESC_WORDS])
{
    out[0] = desc.base;
    out[1] = desc.count;
    out[2] = desc.ones;
}

dv_rank_desc dv_rank_desc_from_words(const uint32_t in[DV_RANK_DESC_WORDS])
{
    dv_rank_desc desc;
    desc.base = in[0];
    desc.count = in[1];
    desc.ones = in[2];
    return desc;
}

/* The three masks of mask word q of the group whose first node is `first`, in bytes 0..2
 * (missing nodes past the level's end are zero). */
static uint32_t pack_masks(const uint8_t *masks, size_t n, size_t first, unsigned q)
{
    uint32_t w = 0;
    unsigned k;
    for (k = 0; k < 3; k++) {
        size_t node = first + 3u * q + k;
        if (node < n) w |= (uint32_t)masks[node] << (8u * k);
    }
    return w;
}

/* Anchor and relative counts of one group from the set bits of its mask words. */
static uint32_t group_anchor(uint32_t ones_before, const unsigned *cnt, unsigned used)
{
    unsigned q;
    uint32_t a = ones_before;
    for (q = 0; q < used && q < WORDS_BEFORE_ANCHOR; q++) a += cnt[q];
    return a;
}

static unsigned group_relative(const unsigned *cnt, unsigned used, unsigned q)
{
    unsigned t, r = 0;
    if (q < WORDS_BEFORE_ANCHOR)
        for (t = q; t < WORDS_BEFORE_ANCHOR && t < used; t++) r += cnt[t];
    else
        for (t = WORDS_BEFORE_ANCHOR; t < q; t++) r += cnt[t];
    return r;
}

dacvox_status dv_rank_serialize(const uint8_t *masks, size_t n, uint32_t *words, size_t capacity, size_t pos,
                                dv_rank_desc *desc, dacvox_error *err)
{
    uint64_t total = 0, size, end;
    size_t i, first;
    uint32_t ones = 0;
    if (!desc || !words || (n && !masks))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "rank", DACVOX_NO_OFFSET, "NULL argument");
    if (n > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "rank", DACVOX_NO_OFFSET,
                        "%llu nodes: a rank directory holds at most 2^32 - 1", (unsigned long long)n);
    for (i = 0; i < n; i++) total += dv_popcount32(masks[i]);
    if (total > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "rank", DACVOX_NO_OFFSET,
                        "%llu set bits: a rank directory counts at most 2^32 - 1", (unsigned long long)total);
    size = dv_rank_words(n);
    end = (uint64_t)pos + size;
    if (end > GPU_WORD_LIMIT || pos > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "rank", DACVOX_NO_OFFSET,
                        "directory would end at word %llu, beyond the 2^32 words a GPU index reaches",
                        (unsigned long long)end);
    if (pos > capacity || size > capacity - pos)
        return dv_error(err, DACVOX_ERROR_BUFFER_TOO_SMALL, "rank", DACVOX_NO_OFFSET,
                        "%llu words needed at word %llu, buffer holds %llu", (unsigned long long)size,
                        (unsigned long long)pos, (unsigned long long)capacity);

    for (first = 0; first < n; first += DV_RANK_GROUP_NODES) {
        size_t rest = n - first;
        unsigned used = (unsigned)((rest >= DV_RANK_GROUP_NODES ? DV_RANK_GROUP_NODES : rest) + 2) / 3, q;
        unsigned cnt[MASK_WORDS];
        uint32_t packed[MASK_WORDS];
        size_t gw = pos + first / DV_RANK_GROUP_NODES * DV_RANK_GROUP_WORDS;
        for (q = 0; q < used; q++) {
            packed[q] = pack_masks(masks, n, first, q);
            cnt[q] = dv_popcount32(packed[q]);
        }
        words[gw] = group_anchor(ones, cnt, used);
        for (q = 0; q < used; q++) {
            words[gw + 1 + q] = packed[q] | (uint32_t)group_relative(cnt, used, q) << 24;
            ones += cnt[q];
        }
    }
    desc->base = (uint32_t)pos;
    desc->count = (uint32_t)n;
    desc->ones = ones;
    words[pos + (size_t)group_words(n)] = desc->count;
    words[pos + (size_t)group_words(n) + 1] = desc->ones;
    return DACVOX_OK;
}

void dv_rank_mask_and_base(const uint32_t *words, dv_rank_desc desc, uint32_t node, uint32_t *mask,
                           uint32_t *base)
{
    uint32_t group = node / 45u;
    uint32_t slot = node - group * 45u;
    uint32_t q = slot / 3u;
    uint32_t shift = 8u * (slot - q * 3u);
    uint32_t group_word = desc.base + group * 16u;
    uint32_t anchor = words[group_word];
    uint32_t w = words[group_word + 1u + q];
    uint32_t relative = w >> 24;
    uint32_t before = dv_popcount32(w & ((1u << shift) - 1u));
    *mask = (w >> shift) & 0xFFu;
    if (q < 7u) *base = anchor - relative + before;
    else *base = anchor + relative + before;
}

uint32_t dv_rank_at(const uint32_t *words, dv_rank_desc desc, uint32_t pos)
{
    uint32_t mask, base;
    dv_rank_mask_and_base(words, desc, pos >> 3, &mask, &base);
    return base + dv_popcount32(mask & ((1u << (pos & 7u)) - 1u));
}

#define INVALID_AT(w, ...) dv_error(err, DACVOX_ERROR_INVALID_BLOB, "rank", (uint64_t)(w) * 4u, __VA_ARGS__)

dacvox_status dv_rank_validate(const uint32_t *words, size_t total_words, dv_rank_desc desc, dacvox_error *err)
{
    uint64_t limit = total_words < GPU_WORD_LIMIT ? total_words : GPU_WORD_LIMIT;
    uint64_t size = dv_rank_words(desc.count), ones = 0, first;
    size_t trailer;
    if (!words && total_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "rank", DACVOX_NO_OFFSET, "NULL buffer");
    if ((uint64_t)desc.base + size > limit)
        return dv_error(err, DACVOX_ERROR_INVALID_BLOB, "rank", DACVOX_NO_OFFSET,
                        "directory of %lu nodes (%llu words, groups at word %lu) does not fit the buffer's usable "
                        "%llu words", (unsigned long)desc.count, (unsigned long long)size, (unsigned long)desc.base,
                        (unsigned long long)limit);
    trailer = desc.base + (size_t)group_words(desc.count);
    if (words[trailer] != desc.count || words[trailer + 1] != desc.ones)
        return INVALID_AT(trailer, "descriptor (%lu nodes, %lu set bits) differs from the directory's (%lu, %lu)",
                          (unsigned long)desc.count, (unsigned long)desc.ones, (unsigned long)words[trailer],
                          (unsigned long)words[trailer + 1]);
    for (first = 0; first < desc.count; first += DV_RANK_GROUP_NODES) {
        uint64_t rest = desc.count - first;
        unsigned nodes = (unsigned)(rest >= DV_RANK_GROUP_NODES ? DV_RANK_GROUP_NODES : rest);
        unsigned used = (nodes + 2) / 3, q;
        unsigned cnt[MASK_WORDS];
        size_t gw = desc.base + (size_t)(first / DV_RANK_GROUP_NODES) * DV_RANK_GROUP_WORDS;
        for (q = 0; q < used; q++) {
            uint32_t w = words[gw + 1 + q];
            /* bytes of nodes past the level's end (only in the last word) must be zero */
            unsigned present = nodes - 3 * q >= 3 ? 3 : nodes - 3 * q;
            uint32_t unused = 0x00FFFFFFu & ~(0xFFFFFFu >> (8u * (3u - present)));
            if (w & unused)
                return INVALID_AT(gw + 1 + q, "node %llu: mask byte past the level's last node is not zero",
                                  (unsigned long long)(first + 3 * q + present));
            cnt[q] = dv_popcount32(w & 0x00FFFFFFu);
        }
        if (words[gw] != group_anchor((uint32_t)ones, cnt, used))
            return INVALID_AT(gw, "group at node %llu: anchor count %lu, the masks before it hold %llu",
                              (unsigned long long)first, (unsigned long)words[gw],
                              (unsigned long long)group_anchor((uint32_t)ones, cnt, used));
        for (q = 0; q < used; q++) {
            unsigned relative = words[gw + 1 + q] >> 24;
            if (relative != group_relative(cnt, used, q))
                return INVALID_AT(gw + 1 + q, "node %llu: relative count %u, the masks it spans hold %u",
                                  (unsigned long long)(first + 3 * q), relative, group_relative(cnt, used, q));
            ones += cnt[q];
        }
        if (ones > UINT32_MAX)
            return INVALID_AT(gw, "more than 2^32 - 1 set bits before node %llu", (unsigned long long)first);
    }
    if (ones != desc.ones)
        return dv_error(err, DACVOX_ERROR_INVALID_BLOB, "rank", DACVOX_NO_OFFSET,
                        "descriptor says %lu set bits, the masks hold %llu", (unsigned long)desc.ones,
                        (unsigned long long)ones);
    return DACVOX_OK;
}
