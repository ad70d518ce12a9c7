/* Validation of a serialised DAC found in an untrusted buffer: after it accepts, the reader
 * dv_dac_get cannot leave the structure for any index below the descriptor's count. */
#include "dac.h"
#include "util.h"

#define GPU_WORD_LIMIT ((uint64_t)1 << 32)

/* Error at word w of the buffer (reported as a byte offset), or with no location. */
#define INVALID_AT(w, ...) dv_error(err, DACVOX_ERROR_INVALID_BLOB, "dac", (uint64_t)(w) * 4u, __VA_ARGS__)
#define INVALID(...) dv_error(err, DACVOX_ERROR_INVALID_BLOB, "dac", DACVOX_NO_OFFSET, __VA_ARGS__)

/* Index of the first word with a set bit in bits [from, to) counted from word w0, or
 * SIZE_MAX when they are all zero. */
static size_t first_set_bit_word(const uint32_t *words, size_t w0, uint64_t from, uint64_t to)
{
    while (from < to) {
        size_t w = w0 + (size_t)(from >> 5);
        unsigned bit = (unsigned)(from & 31u);
        unsigned n = to - from < 32u - bit ? (unsigned)(to - from) : 32u - bit;
        uint32_t mask = (n == 32u ? 0xFFFFFFFFu : (1u << n) - 1u) << bit;
        if (words[w] & mask) return w;
        from += n;
    }
    return SIZE_MAX;
}

static uint32_t low_bits(uint64_t n) { return n >= 32 ? 0xFFFFFFFFu : (uint32_t)((1u << n) - 1u); }

/* Words of quarter q's chunks stored in a block holding e (1..128) entries: a short block
 * keeps Q0 and Q1 whole, then only the words its entries use. */
static uint64_t stored_chunk_words(uint64_t e, unsigned b, unsigned q)
{
    uint64_t after = e > 32u * q ? e - 32u * q : 0;
    if (q < 2) return b;
    if (after > 32) after = 32;
    return (after * b + 31) / 32;
}

/* Checks the continuation and rank words of a non-last level, and the unused chunk bits of
 * its short last block, and counts its set continuation bits. */
static dacvox_status check_blocks(const uint32_t *words, size_t level_base, uint64_t m, unsigned b, unsigned level,
                                  uint64_t *ones_out, dacvox_error *err)
{
    uint64_t blocks = (m + DV_DAC_BLOCK_ENTRIES - 1) / DV_DAC_BLOCK_ENTRIES, blk, ones = 0;
    for (blk = 0; blk < blocks; blk++) {
        size_t block = level_base + (size_t)blk * (4u * b + 5u);
        uint64_t e = m - blk * DV_DAC_BLOCK_ENTRIES;
        unsigned q;
        if (e > DV_DAC_BLOCK_ENTRIES) e = DV_DAC_BLOCK_ENTRIES;
        for (q = 0; q < 4; q++) {
            uint64_t present = e > 32u * q ? e - 32u * q : 0; /* entries of quarter q */
            size_t cont_at = block + dv_dac_quarter_cont(b, q), w;
            if (present > 32) present = 32;
            if (q == 2 && words[block + dv_dac_rank_word(b)] != ones)
                return INVALID_AT(block + dv_dac_rank_word(b), "level %u: rank word holds %lu, its bits count %llu",
                                  level, (unsigned long)words[block + dv_dac_rank_word(b)], (unsigned long long)ones);
            if (q < 3 || e > 96) { /* C3 exists only when Q3 holds entries */
                uint32_t cont = words[cont_at];
                if (cont & ~low_bits(present))
                    return INVALID_AT(cont_at, "level %u: continuation bit set past the level's last entry "
                                               "(block %llu)", level, (unsigned long long)blk);
                ones += dv_popcount32(cont);
            }
            w = first_set_bit_word(words, block + dv_dac_quarter_chunks(b, q), present * b,
                                   stored_chunk_words(e, b, q) * 32);
            if (w != SIZE_MAX)
                return INVALID_AT(w, "level %u: unused chunk bits are not zero (block %llu)", level,
                                  (unsigned long long)blk);
        }
    }
    *ones_out = ones;
    return DACVOX_OK;
}

dacvox_status dv_dac_validate(const uint32_t *words, size_t total_words, dv_dac_desc desc, uint64_t bound,
                              size_t *first_word, size_t *extent_words, dacvox_error *err)
{
    uint64_t limit = total_words < GPU_WORD_LIMIT ? total_words : GPU_WORD_LIMIT;
    uint64_t m, offset = 0;
    uint32_t levels = dv_dac_desc_levels(desc), l, sum = 0;
    size_t base = desc.base, prefix = (size_t)dv_dac_prefix_words(levels);
    dacvox_status st;
    if (!words && total_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "NULL buffer");
    for (l = 0; l < (uint32_t)DV_DAC_MAX_LEVELS; l++) {
        uint32_t b = dv_dac_desc_width(desc, l);
        if (l >= levels && b != 0)
            return INVALID("descriptor: width of level %lu follows an absent level", (unsigned long)l);
        if (b > 32)
            return INVALID("descriptor: level %lu width %lu exceeds 32 bits", (unsigned long)l, (unsigned long)b);
        sum += b;
    }
    if (sum > 32)
        return INVALID("descriptor: widths sum to %lu bits, more than 32", (unsigned long)sum);
    if (levels > 0 && desc.count == 0)
        return INVALID("descriptor: %lu levels but no values", (unsigned long)levels);
    if (base < prefix || base > limit)
        return INVALID("descriptor: base word %lu does not leave room for the %lu words before it in %llu",
                       (unsigned long)desc.base, (unsigned long)prefix, (unsigned long long)limit);
    if (words[base - 1] != desc.count || words[base - 2] != desc.widths_lo || words[base - 3] != desc.widths_hi)
        return INVALID_AT(base - 3, "descriptor (count %lu, widths %08lx %08lx) differs from the structure's "
                                    "(%lu, %08lx %08lx)",
                          (unsigned long)desc.count, (unsigned long)desc.widths_hi, (unsigned long)desc.widths_lo,
                          (unsigned long)words[base - 1], (unsigned long)words[base - 3],
                          (unsigned long)words[base - 2]);

    m = desc.count;
    for (l = 0; l < levels; l++) {
        unsigned b = dv_dac_desc_width(desc, l);
        int last = l + 1 == levels;
        uint64_t size;
        if (l > 0) {
            size_t at = base - DV_DAC_HEADER_WORDS - l;
            if (words[at] != offset)
                return INVALID_AT(at, "level %lu offset is %lu words, the levels before it take %llu",
                                  (unsigned long)l, (unsigned long)words[at], (unsigned long long)offset);
            if (m == 0)
                return INVALID_AT(at, "level %lu is empty: no entry of the level before continues",
                                  (unsigned long)l);
        }
        size = dv_dac_level_words(m, b, last);
        if (base + offset + size > limit)
            return INVALID_AT(base + offset, "level %lu (%llu words) runs past the buffer's usable %llu words",
                              (unsigned long)l, (unsigned long long)size, (unsigned long long)limit);
        if (!last) {
            st = check_blocks(words, base + (size_t)offset, m, b, l, &m, err);
            if (st != DACVOX_OK) return st;
        } else {
            size_t w = first_set_bit_word(words, base + (size_t)offset, m * b, size * 32);
            if (w != SIZE_MAX)
                return INVALID_AT(w, "level %lu: bits past its last entry are not zero", (unsigned long)l);
        }
        offset += size;
    }

    /* values are below 2^sum by construction, so only a tighter bound needs decoding */
    if (desc.count > 0 && (sum < 32 ? bound < ((uint64_t)1 << sum) : bound < DV_DAC_NO_BOUND)) {
        uint32_t i;
        for (i = 0; i < desc.count; i++) {
            uint32_t v = dv_dac_get(words, desc, i);
            if (v >= bound)
                return INVALID("value %lu at index %lu is not below the bound %llu", (unsigned long)v,
                               (unsigned long)i, (unsigned long long)bound);
        }
    }
    if (first_word) *first_word = base - prefix;
    if (extent_words) *extent_words = (size_t)offset + prefix;
    return DACVOX_OK;
}
