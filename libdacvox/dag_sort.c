/* LSD radix sort of 64-bit keys by a bit range, with an optional 32-bit satellite: orders voxel
 * Morton codes, brick codes and the canonical (reference count, first use) keys. */
#include "morton.h"

#include <string.h>

#define DV_RADIX_MAX_DIGIT_BITS DV_RADIX_PARTITION_BITS

static void histogram(const uint64_t *src, size_t n, unsigned shift, uint64_t mask, size_t *count, size_t buckets)
{
    size_t i;
    memset(count, 0, buckets * sizeof count[0]);
    for (i = 0; i < n; i++) count[(src[i] >> shift) & mask]++;
}

int dv_radix_sort_u64(uint64_t *keys, uint64_t *tmp, uint32_t *sat, uint32_t *sat_tmp, size_t n,
                      unsigned lo_bit, unsigned hi_bit)
{
    /* count holds this pass's histogram; next is filled during the scatter for the next pass
     * (a digit's histogram does not depend on the order), so each pass reads the keys once. */
    size_t count[1u << DV_RADIX_MAX_DIGIT_BITS], next[1u << DV_RADIX_MAX_DIGIT_BITS];
    unsigned bits, passes, digit_bits, shift;
    int in_tmp = 0, have_count = 0;

    if (n < 2 || hi_bit <= lo_bit) return 0;
    bits = hi_bit - lo_bit;
    passes = (bits + DV_RADIX_MAX_DIGIT_BITS - 1) / DV_RADIX_MAX_DIGIT_BITS;
    digit_bits = (bits + passes - 1) / passes; /* balanced digits: 30 bits -> 3 x 10 */

    for (shift = lo_bit; shift < hi_bit; shift += digit_bits) {
        unsigned width = hi_bit - shift < digit_bits ? hi_bit - shift : digit_bits;
        unsigned next_shift = shift + digit_bits;
        unsigned next_width = next_shift >= hi_bit ? 0 : (hi_bit - next_shift < digit_bits ? hi_bit - next_shift : digit_bits);
        if (!next_width) next_shift = 0; /* last pass: next[0] counts harmlessly, no shift past 63 */
        uint64_t mask = ((uint64_t)1 << width) - 1, next_mask = ((uint64_t)1 << next_width) - 1;
        size_t buckets = (size_t)1 << width, i, sum = 0;
        uint64_t *src = in_tmp ? tmp : keys, *dst = in_tmp ? keys : tmp;
        uint32_t *ssrc = in_tmp ? sat_tmp : sat, *sdst = in_tmp ? sat : sat_tmp;

        if (!have_count) histogram(src, n, shift, mask, count, buckets);
        have_count = 0;
        if (count[(src[0] >> shift) & mask] == n) continue; /* one digit value: nothing moves */
        for (i = 0; i < buckets; i++) {
            size_t c = count[i];
            count[i] = sum;
            sum += c;
        }
        if (next_width) memset(next, 0, ((size_t)1 << next_width) * sizeof next[0]);
        if (ssrc) {
            for (i = 0; i < n; i++) {
                uint64_t k = src[i];
                size_t at = count[(k >> shift) & mask]++;
                dst[at] = k;
                sdst[at] = ssrc[i];
                next[(k >> next_shift) & next_mask]++;
            }
        } else {
            for (i = 0; i < n; i++) {
                uint64_t k = src[i];
                dst[count[(k >> shift) & mask]++] = k;
                next[(k >> next_shift) & next_mask]++;
            }
        }
        if (next_width) {
            memcpy(count, next, ((size_t)1 << next_width) * sizeof next[0]);
            have_count = 1;
        }
        in_tmp = !in_tmp;
    }
    return in_tmp;
}
