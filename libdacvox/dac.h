/* Directly Addressable Codes (Brisaboa, Ladra, Navarro 2013) laid out for 32-bit GPU reads.
 *
 * A sequence of n unsigned 32-bit values is cut into levels of chunk widths b_0..b_{L-1}
 * (level 0 holds the low b_0 bits of every value, level 1 the next b_1 bits of the values
 * that need more, ...). A non-last level stores, per entry, a continuation bit; the rank of
 * that bit among the level's set bits is the entry's index in the next level.
 *
 * Layout (docs/DAC.md has the diagram). All offsets are 32-bit word offsets.
 *   [ table: L-1 words ][ widths_hi ][ widths_lo ][ count ][ level 0 ][ level 1 ] ... [ level L-1 ]
 *                                                          ^ desc.base
 *   - words[base - 1], [base - 2], [base - 3] repeat the descriptor's count and widths, so
 *     the structure describes itself and the validator can check a descriptor against it;
 *   - the table is stored backwards: words[base - 3 - l] = offset of level l from base (l >= 1);
 *   - a non-last level is a run of 128-entry blocks of 4b+5 words, four quarters of 32
 *     entries around one rank word:
 *       [ Q0: b ][ C0 ][ Q1: b ][ C1 ][ R ][ C2 ][ Q2: b ][ C3 ][ Q3: b ]
 *     Qq holds the b-bit chunks of entries 32q..32q+31 (entry k of the quarter at bit k*b),
 *     Cq their continuation bits (entry k at bit k), R the number of set continuation bits
 *     of this level before entry 64 of the block (clipped to the level's end). A chunk sits
 *     next to its continuation word, and R next to both inner continuation words, so one
 *     access reads within 2b+4 consecutive words. The last block is cut short: the words up
 *     to C2 always exist, then only what its entries use (Q2, then C3 and Q3).
 *   - the last level is a plain packed array (entry p at bit p*b), no continuation bits.
 * A one-level DAC is therefore exactly a plain fixed-width array: "plain" is a plan, not a
 * second format, and the same reader reads both.
 *
 * Reads per access and level: the continuation word and one or two chunk words; only if the
 * entry continues, R and (outer quarters Q0, Q3) the inner continuation word; on a level
 * after the first, one table word more. Worst case: 5 words on level 0, 6 on a middle level,
 * 3 on the last (2 for a one-level plain array); dv_dac_plan.reads gives the expected count.
 *
 * Nothing here allocates. The reader is written in the common subset of C99 and GLSL 4.30.
 */
#ifndef DACVOX_DAC_H
#define DACVOX_DAC_H

#include "dacvox/dacvox.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define DV_DAC_MAX_LEVELS 8
#define DV_DAC_BLOCK_ENTRIES 128u
/* Words before level 0 besides the offset table: count, widths_lo, widths_hi. */
#define DV_DAC_HEADER_WORDS 3u
/* Descriptor size when stored as words (dv_dac_desc_to_words). */
#define DV_DAC_DESC_WORDS 4
/* dv_dac_validate bound meaning "any 32-bit value". */
#define DV_DAC_NO_BOUND ((uint64_t)1 << 32)

/* What a reader needs to find a serialised DAC in a word buffer: 4 words, kept in registers. */
typedef struct dv_dac_desc {
    uint32_t base;      /* word index of level 0's first word (the table lies just before it) */
    uint32_t count;     /* number of values */
    uint32_t widths_lo; /* chunk widths of levels 0..3, one byte each, level 0 lowest; 0 = none */
    uint32_t widths_hi; /* chunk widths of levels 4..7 */
} dv_dac_desc;

/* Counts of the values by bit length (0 for the value 0, 32 for values >= 2^31). */
typedef struct dv_dac_histogram {
    uint64_t count;
    uint64_t by_length[33];
} dv_dac_histogram;

typedef struct dv_dac_options {
    unsigned max_levels; /* 1..DV_DAC_MAX_LEVELS; 1 gives the plain fixed-width array */
    /* lambda >= 0: the plan minimises 32*words + lambda * (entries stored beyond level 0),
     * i.e. bits per value paid to save one extra level per uniformly random access. */
    double access_cost;
} dv_dac_options;

/* A choice of level widths for one histogram, with its exact cost. */
typedef struct dv_dac_plan {
    unsigned levels;                    /* 0 when there are no values or every value is 0 */
    uint8_t widths[DV_DAC_MAX_LEVELS];  /* chunk bits of each level, 1..32; unused ones 0 */
    uint64_t counts[DV_DAC_MAX_LEVELS]; /* entries stored in each level */
    uint64_t words;                     /* exact serialised size in 32-bit words */
    double cost;                        /* 32*words + access_cost * (counts[1] + counts[2] + ...) */
    double reads;                       /* expected 32-bit reads per uniformly random access */
} dv_dac_plan;

/* Both candidate encodings of one sequence, so a caller can choose per sequence. */
typedef struct dv_dac_choice {
    dv_dac_plan plain; /* one level of the maximum bit width */
    dv_dac_plan dac;   /* optimal widths under the options (may equal plain) */
} dv_dac_choice;

/* 8 levels, no access cost: the smallest encoding. */
void dv_dac_options_defaults(dv_dac_options *opt);

void dv_dac_histogram_build(const uint32_t *values, size_t n, dv_dac_histogram *hist);

/* The Brisaboa-Ladra-Navarro dynamic program over the histogram: the widths of at most
 * opt->max_levels levels that minimise plan->cost for this layout (ties: fewer levels).
 * INVALID_ARGUMENT for bad options; LIMIT when the count exceeds 2^32 - 1. */
dacvox_status dv_dac_plan_optimal(const dv_dac_histogram *hist, const dv_dac_options *opt, dv_dac_plan *plan,
                                  dacvox_error *err);

/* The plain fixed-width array: one level of the maximum bit width (no level if it is 0). */
dacvox_status dv_dac_plan_plain(const dv_dac_histogram *hist, dv_dac_plan *plan, dacvox_error *err);

/* A plan for given widths (1..32 each, sum <= 32, sum >= the maximum bit width, and every
 * level non-empty, i.e. only the last level reaches the maximum bit width). access_cost as
 * in the options. INVALID_ARGUMENT otherwise. */
dacvox_status dv_dac_plan_widths(const dv_dac_histogram *hist, const uint8_t *widths, unsigned levels,
                                 double access_cost, dv_dac_plan *plan, dacvox_error *err);

/* Histogram plus both plans. */
dacvox_status dv_dac_choose(const uint32_t *values, size_t n, const dv_dac_options *opt, dv_dac_choice *out,
                            dacvox_error *err);

/* Writes the values, encoded as plan says, into words[pos .. pos + plan->words) of a
 * caller-owned buffer of `capacity` words (other words untouched) and fills *desc.
 * The plan must have been made from these values' histogram (checked: INVALID_ARGUMENT).
 * BUFFER_TOO_SMALL if it does not fit; LIMIT if the structure would end beyond word 2^32
 * (the GPU's index range). On failure nothing is written. */
dacvox_status dv_dac_serialize(const uint32_t *values, size_t n, const dv_dac_plan *plan, uint32_t *words,
                               size_t capacity, size_t pos, dv_dac_desc *desc, dacvox_error *err);

/* Number of levels and width of one level (0 past the last). */
uint32_t dv_dac_desc_levels(dv_dac_desc desc);
uint32_t dv_dac_desc_width(dv_dac_desc desc, uint32_t level);

/* The descriptor as DV_DAC_DESC_WORDS words, in field order (for a level directory). */
void dv_dac_desc_to_words(dv_dac_desc desc, uint32_t out[DV_DAC_DESC_WORDS]);
dv_dac_desc dv_dac_desc_from_words(const uint32_t in[DV_DAC_DESC_WORDS]);

/* Value i (i < desc.count) of a structure that dv_dac_validate accepted, or that
 * dv_dac_serialize wrote. Reference reader in the C99/GLSL 4.30 common subset. */
uint32_t dv_dac_get(const uint32_t *words, dv_dac_desc desc, uint32_t i);

/* Checks a serialised DAC inside a buffer of total_words words: descriptor fields, offset
 * table, every level inside the buffer and below word 2^32, every stored rank equal to the
 * bits it counts, unused bits zero; and, when bound < DV_DAC_NO_BOUND, every value < bound.
 * On success every dv_dac_get(words, desc, i < count) reads only words inside the extent
 * [*first_word, *first_word + *extent_words) (both outputs may be NULL). Returns
 * INVALID_BLOB with a one-line reason and the offending word index otherwise. */
dacvox_status dv_dac_validate(const uint32_t *words, size_t total_words, dv_dac_desc desc, uint64_t bound,
                              size_t *first_word, size_t *extent_words, dacvox_error *err);

/* ---- layout arithmetic shared by the planner, the writer and the validator ---- */
/* Exact words of one level holding m entries of width b (last = no continuation bits). */
uint64_t dv_dac_level_words(uint64_t m, unsigned b, int last);
/* Words before level 0 (self-description and offset table) of a structure of `levels` levels. */
uint64_t dv_dac_prefix_words(unsigned levels);
/* Word offsets, inside a block of width b, of quarter q's chunks, of its continuation word,
 * and of the rank word R. */
uint32_t dv_dac_quarter_chunks(unsigned b, unsigned q);
uint32_t dv_dac_quarter_cont(unsigned b, unsigned q);
uint32_t dv_dac_rank_word(unsigned b);

#ifdef __cplusplus
}
#endif

#endif
