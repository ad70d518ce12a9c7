/* The DAC layout's arithmetic, its descriptor, and the writer that serialises a sequence
 * into a caller-owned word buffer (layout: dac.h, docs/DAC.md). */
#include "dac.h"
#include "util.h"

#include <string.h>

/* Block of width b: [Q0: b][C0][Q1: b][C1][R][C2][Q2: b][C3][Q3: b], 4b+5 words. */
uint32_t dv_dac_quarter_chunks(unsigned b, unsigned q) { return q * b + q + 2u * (q >> 1); }
uint32_t dv_dac_quarter_cont(unsigned b, unsigned q) { return (q + 1u - (q >> 1)) * b + q + (q >> 1); }
uint32_t dv_dac_rank_word(unsigned b) { return 2u * b + 2u; }

uint64_t dv_dac_level_words(uint64_t m, unsigned b, int last)
{
    uint64_t full, rest, words;
    if (last) return (m * b + 31) / 32;
    full = m / DV_DAC_BLOCK_ENTRIES;
    rest = m % DV_DAC_BLOCK_ENTRIES;
    words = full * (4u * b + 5u);
    /* a short last block keeps every word up to C2, so R and the C words stay in place */
    if (rest > 96) words += 3u * b + 5u + ((rest - 96) * b + 31) / 32;
    else if (rest > 64) words += 2u * b + 4u + ((rest - 64) * b + 31) / 32;
    else if (rest > 0) words += 2u * b + 4u;
    return words;
}

uint64_t dv_dac_prefix_words(unsigned levels) { return DV_DAC_HEADER_WORDS + (levels ? levels - 1u : 0u); }

uint32_t dv_dac_desc_width(dv_dac_desc desc, uint32_t level)
{
    if (level < 4u) return (desc.widths_lo >> (8u * level)) & 0xFFu;
    if (level < 8u) return (desc.widths_hi >> (8u * (level - 4u))) & 0xFFu;
    return 0u;
}

uint32_t dv_dac_desc_levels(dv_dac_desc desc)
{
    uint32_t levels = 0u;
    while (levels < (uint32_t)DV_DAC_MAX_LEVELS && dv_dac_desc_width(desc, levels) != 0u) levels++;
    return levels;
}

void dv_dac_desc_to_words(dv_dac_desc desc, uint32_t out[DV_DAC_DESC_WORDS])
{
    out[0] = desc.base;
    out[1] = desc.count;
    out[2] = desc.widths_lo;
    out[3] = desc.widths_hi;
}

dv_dac_desc dv_dac_desc_from_words(const uint32_t in[DV_DAC_DESC_WORDS])
{
    dv_dac_desc desc;
    desc.base = in[0];
    desc.count = in[1];
    desc.widths_lo = in[2];
    desc.widths_hi = in[3];
    return desc;
}

/* ORs a field of b bits (1..32) at bit `bit` of word w into a zeroed buffer. */
static void put_field(uint32_t *words, size_t w, unsigned bit, uint32_t value, unsigned b)
{
    words[w] |= value << bit;
    if (bit + b > 32u) words[w + 1] |= value >> (32u - bit);
}

static uint32_t low_mask(unsigned b) { return 0xFFFFFFFFu >> (32u - b); }

/* Checks that the plan's widths are valid for these values and that its counts and size are
 * theirs, so the writer below stays inside the words the plan promised. */
static dacvox_status check_plan(const uint32_t *values, size_t n, const dv_dac_plan *plan, dacvox_error *err)
{
    dv_dac_histogram hist;
    dv_dac_plan recount;
    unsigned l;
    dacvox_status st;
    dv_dac_histogram_build(values, n, &hist);
    st = dv_dac_plan_widths(&hist, plan->widths, plan->levels, 0.0, &recount, err);
    if (st != DACVOX_OK) return st;
    for (l = 0; l < plan->levels; l++)
        if (recount.counts[l] != plan->counts[l]) break;
    if (l < plan->levels || recount.words != plan->words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                        "the plan was not made for these values (level %u holds %llu entries, plan says %llu)",
                        l, (unsigned long long)(l < plan->levels ? recount.counts[l] : 0),
                        (unsigned long long)(l < plan->levels ? plan->counts[l] : 0));
    return DACVOX_OK;
}

dacvox_status dv_dac_serialize(const uint32_t *values, size_t n, const dv_dac_plan *plan, uint32_t *words,
                               size_t capacity, size_t pos, dv_dac_desc *desc, dacvox_error *err)
{
    size_t level_base[DV_DAC_MAX_LEVELS];
    uint32_t at[DV_DAC_MAX_LEVELS], ones[DV_DAC_MAX_LEVELS];
    unsigned levels, l;
    size_t i, base;
    uint64_t end;
    dacvox_status st;
    if (!plan || !desc || (n && !values) || !words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "NULL argument");
    if (n > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "dac", DACVOX_NO_OFFSET,
                        "%llu values: a DAC holds at most 2^32 - 1", (unsigned long long)n);
    if ((st = check_plan(values, n, plan, err)) != DACVOX_OK) return st;
    levels = plan->levels;
    end = (uint64_t)pos + plan->words;
    if (end > ((uint64_t)1 << 32) || (uint64_t)pos + dv_dac_prefix_words(levels) > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "dac", DACVOX_NO_OFFSET,
                        "structure would end at word %llu, beyond the 2^32 words a GPU index reaches",
                        (unsigned long long)end);
    if (pos > capacity || plan->words > capacity - pos)
        return dv_error(err, DACVOX_ERROR_BUFFER_TOO_SMALL, "dac", DACVOX_NO_OFFSET,
                        "%llu words needed at word %llu, buffer holds %llu", (unsigned long long)plan->words,
                        (unsigned long long)pos, (unsigned long long)capacity);

    base = pos + (size_t)dv_dac_prefix_words(levels);
    desc->base = (uint32_t)base;
    desc->count = (uint32_t)n;
    desc->widths_lo = desc->widths_hi = 0;
    for (l = 0; l < levels; l++) {
        if (l < 4) desc->widths_lo |= (uint32_t)plan->widths[l] << (8u * l);
        else desc->widths_hi |= (uint32_t)plan->widths[l] << (8u * (l - 4u));
    }
    memset(words + pos, 0, (size_t)plan->words * sizeof *words);
    words[base - 1] = desc->count;
    words[base - 2] = desc->widths_lo;
    words[base - 3] = desc->widths_hi;
    for (l = 0; l < levels; l++) {
        level_base[l] = l == 0 ? base
                               : level_base[l - 1] + (size_t)dv_dac_level_words(plan->counts[l - 1], plan->widths[l - 1], 0);
        if (l > 0) words[base - DV_DAC_HEADER_WORDS - l] = (uint32_t)(level_base[l] - base);
        at[l] = 0;
        ones[l] = 0;
    }

    for (i = 0; i < n; i++) {
        uint32_t v = values[i];
        unsigned shift = 0;
        for (l = 0; l < levels; l++) {
            unsigned b = plan->widths[l];
            uint32_t p = at[l]++;
            uint32_t chunk = (v >> shift) & low_mask(b);
            unsigned k = p & 31u, q = (p >> 5) & 3u;
            size_t block;
            if (l + 1 == levels) {
                put_field(words, level_base[l] + (size_t)(p >> 5) * b + ((k * b) >> 5), (k * b) & 31u, chunk, b);
                break;
            }
            block = level_base[l] + (size_t)(p >> 7) * (4u * b + 5u);
            if ((p & 127u) == 64u) words[block + dv_dac_rank_word(b)] = ones[l];
            put_field(words, block + dv_dac_quarter_chunks(b, q) + ((k * b) >> 5), (k * b) & 31u, chunk, b);
            /* shift + b < 32 here: only the last level may reach bit 32 */
            if ((v >> (shift + b)) == 0) break;
            words[block + dv_dac_quarter_cont(b, q)] |= 1u << k;
            ones[l]++;
            shift += b;
        }
    }
    /* a last block that ends before its entry 64 still needs R: the level's whole count */
    for (l = 0; l + 1 < levels; l++) {
        uint64_t rest = plan->counts[l] % DV_DAC_BLOCK_ENTRIES;
        unsigned b = plan->widths[l];
        if (rest >= 1 && rest <= 64)
            words[level_base[l] + (size_t)(plan->counts[l] / DV_DAC_BLOCK_ENTRIES) * (4u * b + 5u) + dv_dac_rank_word(b)] =
                ones[l];
    }
    return DACVOX_OK;
}
