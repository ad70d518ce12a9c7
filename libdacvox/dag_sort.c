/* LSD radix sort of 64-bit keys by a bit range, with an optional 32-bit satellite: orders voxel
 * Morton codes, brick codes and the canonical (reference count, first use) keys. */
#include "morton.h"

#include <string.h>

/* At most 2^11 buckets per pass: the scatter targets stay cache- and TLB-friendly. */
#define DV_RADIX_MAX_DIGIT_BITS 11u

int dv_radix_sort_u64(uint64_t *keys, uint64_t *tmp, uint32_t *sat, uint32_t *sat_tmp, size_t n,
                      unsigned lo_bit, unsigned hi_bit)
{
    size_t count[1u << DV_RADIX_MAX_DIGIT_BITS];
    unsigned bits, passes, digit_bits, shift;
    int in_tmp = 0;

    if (n < 2 || hi_bit <= lo_bit) return 0;
    bits = hi_bit - lo_bit;
    passes = (bits + DV_RADIX_MAX_DIGIT_BITS - 1) / DV_RADIX_MAX_DIGIT_BITS;
    digit_bits = (bits + passes - 1) / passes; /* balanced digits: 33 bits -> 3 x 11 */

    for (shift = lo_bit; shift < hi_bit; shift += digit_bits) {
        unsigned width = hi_bit - shift < digit_bits ? hi_bit - shift : digit_bits;
        uint64_t digit_mask = ((uint64_t)1 << width) - 1;
        size_t buckets = (size_t)1 << width;
        uint64_t *src = in_tmp ? tmp : keys, *dst = in_tmp ? keys : tmp;
        uint32_t *ssrc = in_tmp ? sat_tmp : sat, *sdst = in_tmp ? sat : sat_tmp;
        size_t i, sum = 0;

        memset(count, 0, buckets * sizeof count[0]);
        for (i = 0; i < n; i++) count[(src[i] >> shift) & digit_mask]++;
        if (count[(src[0] >> shift) & digit_mask] == n) continue; /* one digit value: nothing moves */
        for (i = 0; i < buckets; i++) {
            size_t c = count[i];
            count[i] = sum;
            sum += c;
        }
        if (ssrc) {
            for (i = 0; i < n; i++) {
                size_t at = count[(src[i] >> shift) & digit_mask]++;
                dst[at] = src[i];
                sdst[at] = ssrc[i];
            }
        } else {
            for (i = 0; i < n; i++) dst[count[(src[i] >> shift) & digit_mask]++] = src[i];
        }
        in_tmp = !in_tmp;
    }
    return in_tmp;
}
