/* The DAC reference reader, written in the common subset of C99 and GLSL 4.30 so the GLSL
 * include can mirror it line by line: only 32-bit unsigned arithmetic, one `words` base read
 * by index (GLSL: the SSBO accessor), no recursion, no 64-bit. Mapping: uint32_t -> uint,
 * dv_popcount32(x) -> uint(bitCount(x)), words[i] -> read_u32(i). */
#include "dac.h"
#include "util.h"

/* Bits [bit, bit + b) counted from word w, b in 1..32; the second word is read only when
 * the field crosses into it (so it always belongs to the structure). */
static uint32_t read_field(const uint32_t *words, uint32_t w, uint32_t bit, uint32_t b)
{
    uint32_t v = words[w] >> bit;
    if (bit + b > 32u) v = v | (words[w + 1u] << (32u - bit));
    return v & (0xFFFFFFFFu >> (32u - b));
}

uint32_t dv_dac_get(const uint32_t *words, dv_dac_desc desc, uint32_t i)
{
    uint32_t value = 0u;
    uint32_t shift = 0u;
    uint32_t p = i; /* index of the entry within the current level */
    uint32_t level_base = desc.base;
    uint32_t b = dv_dac_desc_width(desc, 0u);
    uint32_t level;
    for (level = 0u; level < 8u && b != 0u; level++) {
        uint32_t next_b = dv_dac_desc_width(desc, level + 1u);
        if (level > 0u) level_base = desc.base + words[desc.base - 3u - level];
        uint32_t k = p & 31u; /* entry within its quarter of 32 */
        if (next_b == 0u) { /* last level: plain packed array */
            value = value | (read_field(words, level_base + (p >> 5) * b + ((k * b) >> 5), (k * b) & 31u, b) << shift);
            break;
        }
        {
            /* block = [Q0: b][C0][Q1: b][C1][R][C2][Q2: b][C3][Q3: b], 4b+5 words */
            uint32_t block = level_base + (p >> 7) * (4u * b + 5u);
            uint32_t q = (p >> 5) & 3u;
            uint32_t upper = q >> 1;
            uint32_t chunks = block + q * b + q + 2u * upper;
            uint32_t cont = words[block + (q + 1u - upper) * b + q + upper];
            uint32_t rank_mid;
            value = value | (read_field(words, chunks + ((k * b) >> 5), (k * b) & 31u, b) << shift);
            if (((cont >> k) & 1u) == 0u) break;
            /* R counts the set bits before entry 64: from Q0/Q1 step back over the quarter's
             * bits k..31 (and, from Q0, all of C1); from Q2/Q3 forward over its bits below k
             * (and, from Q3, all of C2) */
            rank_mid = words[block + 2u * b + 2u];
            if (upper == 0u) {
                p = rank_mid - dv_popcount32(cont >> k);
                if (q == 0u) p = p - dv_popcount32(words[block + 2u * b + 1u]);
            } else {
                p = rank_mid + dv_popcount32(cont & ((1u << k) - 1u));
                if (q == 3u) p = p + dv_popcount32(words[block + 2u * b + 3u]);
            }
        }
        shift = shift + b;
        b = next_b;
    }
    return value;
}
