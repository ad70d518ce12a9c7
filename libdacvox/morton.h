/* Morton (Z-order) codes of cell coordinates, and the radix sort that orders them.
 *
 * Bit 3i of a code is bit i of x, bit 3i+1 bit i of y, bit 3i+2 bit i of z. So the low three
 * bits of a code are the octant c = x | y << 1 | z << 2 used everywhere in the DAG, the code
 * shifted right by 3k is the code of the enclosing cube 2^k times larger, and sorting by code
 * visits every octree node's children in child-mask bit order. 21 bits per axis fit 63 bits. */
#ifndef DACVOX_MORTON_H
#define DACVOX_MORTON_H

#include <stddef.h>
#include <stdint.h>

#define DV_MORTON_AXIS_BITS 21u

/* dv_morton_spread8[b]: the 8 bits of b moved to bits 0, 3, ..., 21. A table lookup per byte is
 * cheaper than the shift-and-mask ladder, and encoding is the hot part of voxel-stream builds. */
extern const uint32_t dv_morton_spread8[256];

/* Spreads the low 21 bits of v so that bit i lands on bit 3i. */
static inline uint64_t dv_morton_spread3(uint32_t v)
{
    return (uint64_t)dv_morton_spread8[v & 0xFFu] | (uint64_t)dv_morton_spread8[(v >> 8) & 0xFFu] << 24 |
           (uint64_t)dv_morton_spread8[(v >> 16) & 0x1Fu] << 48;
}

/* Inverse of dv_morton_spread3: gathers bits 0, 3, 6, ... of x into the low 21 bits. */
static inline uint32_t dv_morton_compact3(uint64_t x)
{
    x &= 0x1249249249249249ull;
    x = (x | (x >> 2)) & 0x10C30C30C30C30C3ull;
    x = (x | (x >> 4)) & 0x100F00F00F00F00Full;
    x = (x | (x >> 8)) & 0x001F0000FF0000FFull;
    x = (x | (x >> 16)) & 0x001F00000000FFFFull;
    x = (x | (x >> 32)) & 0x1FFFFFu;
    return (uint32_t)x;
}

static inline uint64_t dv_morton_encode3(uint32_t x, uint32_t y, uint32_t z)
{
    return dv_morton_spread3(x) | (dv_morton_spread3(y) << 1) | (dv_morton_spread3(z) << 2);
}

static inline void dv_morton_decode3(uint64_t code, uint32_t *x, uint32_t *y, uint32_t *z)
{
    *x = dv_morton_compact3(code);
    *y = dv_morton_compact3(code >> 1);
    *z = dv_morton_compact3(code >> 2);
}

/* Stable LSD radix sort of keys[0, n) by bits [lo_bit, hi_bit) of each key (other bits ride
 * along and do not affect the order). tmp is scratch for n keys. sat and sat_tmp, both NULL or
 * both n entries, hold a 32-bit satellite value per key that is permuted with it. Returns 1 when
 * the sorted result ended up in tmp (and sat_tmp), 0 when it is in keys (and sat). Passes whose
 * digit is the same for every key are skipped. lo_bit <= hi_bit <= 64. */
int dv_radix_sort_u64(uint64_t *keys, uint64_t *tmp, uint32_t *sat, uint32_t *sat_tmp, size_t n,
                      unsigned lo_bit, unsigned hi_bit);

/* Widest digit of one counting-sort pass: 2^11 buckets keep the scatter targets cache- and
 * TLB-friendly. The voxel-stream build also buckets by one such digit before sorting. */
#define DV_RADIX_PARTITION_BITS 11u

#endif
