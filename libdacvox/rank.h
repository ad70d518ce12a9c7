/* Rank directory over a level's child masks (one 8-bit mask per node), interleaved with the
 * masks so that a node's mask and the rank base of its children cost two 32-bit reads from
 * one 64-byte line. rank(8i + c) = set bits before bit c of node i = base(i) + popcount of
 * mask(i)'s bits below c; child c of node i is entry rank(8i + c) of the level's pointers.
 *
 * Layout (docs/DAC.md compares it with the other variants measured): groups of 45 nodes in
 * 16 words (64 bytes) from desc.base, then two words that repeat the descriptor's count and
 * ones (the structure describes itself and the validator checks a descriptor against it):
 *   word 0      A: set bits of all nodes before the group's node 21 (clipped to the level)
 *   word 1 + q  (q = 0..14) masks of the group's nodes 3q, 3q+1, 3q+2 in bytes 0, 1, 2 and,
 *               in byte 3, a relative count r_q: for q < 7 the set bits of words q..6 (their
 *               first node's base is A - r_q), for q >= 7 those of words 7..q-1 (base A + r_q).
 * The last group holds only the words its nodes use. 512/45 = 11.38 bits per node; a level
 * may hold up to 2^32 - 1 set bits (counts are full 32-bit words). Placed at a multiple of
 * 16 words, every query reads one 64-byte line (unaligned, 1.5 lines on average).
 *
 * Nothing here allocates. The reader is written in the common subset of C99 and GLSL 4.30.
 */
#ifndef DACVOX_RANK_H
#define DACVOX_RANK_H

#include "dacvox/dacvox.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define DV_RANK_GROUP_NODES 45u
#define DV_RANK_GROUP_WORDS 16u
#define DV_RANK_DESC_WORDS 3
/* Words after the last group: count, ones. */
#define DV_RANK_TRAILER_WORDS 2u

typedef struct dv_rank_desc {
    uint32_t base;  /* word index of the first group (= the directory's first word) */
    uint32_t count; /* number of nodes */
    uint32_t ones;  /* set bits over all masks (= entries of the level's pointer sequence) */
} dv_rank_desc;

/* Exact size in words of the directory of n nodes, header included. */
uint64_t dv_rank_words(uint64_t n);

/* Writes the directory of masks[0..n) into words[pos .. pos + dv_rank_words(n)) of a
 * caller-owned buffer of `capacity` words and fills *desc. BUFFER_TOO_SMALL if it does not
 * fit; LIMIT if n or the set bits exceed 2^32 - 1 or the directory would end beyond word
 * 2^32. On failure nothing is written. */
dacvox_status dv_rank_serialize(const uint8_t *masks, size_t n, uint32_t *words, size_t capacity, size_t pos,
                                dv_rank_desc *desc, dacvox_error *err);

/* Mask of node (node < desc.count) and the number of set bits of all nodes before it.
 * Reference reader in the C99/GLSL 4.30 common subset (GLSL: out uint mask, out uint base). */
void dv_rank_mask_and_base(const uint32_t *words, dv_rank_desc desc, uint32_t node, uint32_t *mask,
                           uint32_t *base);

/* rank(pos) for pos < 8 * desc.count: set bits before bit position pos. */
uint32_t dv_rank_at(const uint32_t *words, dv_rank_desc desc, uint32_t pos);

/* The descriptor as DV_RANK_DESC_WORDS words, in field order. */
void dv_rank_desc_to_words(dv_rank_desc desc, uint32_t out[DV_RANK_DESC_WORDS]);
dv_rank_desc dv_rank_desc_from_words(const uint32_t in[DV_RANK_DESC_WORDS]);

/* Checks a directory inside a buffer of total_words words: it lies inside the buffer and
 * below word 2^32, every A and relative count equals the bits it counts, unused bytes are
 * zero, and the set bits total desc.ones. On success every dv_rank_mask_and_base(words,
 * desc, node < count) reads inside [desc.base, desc.base + dv_rank_words(count)).
 * INVALID_BLOB with a one-line reason and the offending word otherwise. */
dacvox_status dv_rank_validate(const uint32_t *words, size_t total_words, dv_rank_desc desc, dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif
