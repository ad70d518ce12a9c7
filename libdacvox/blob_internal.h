/* Internals of the blob modules (blob_*.c): the reference readers that decode, lookup and the
 * GLSL traversal share, placement rules, checksums, the cost model. Layout: blob_layout.h. */
#ifndef DACVOX_BLOB_INTERNAL_H
#define DACVOX_BLOB_INTERNAL_H

#include "blob_layout.h"
#include "dac.h"
#include "dacvox/blob.h"
#include "rank.h"
#include "util.h"

/* ---- reference readers (C99/GLSL 4.30 common subset; the blob has been validated) ---- */

/* Word `field` of inner level k's directory record. */
uint32_t dv_blob_record(const uint32_t *words, uint32_t level, uint32_t field);
/* Descriptors of inner level k's child-mask and unique-mask rank directories (the latter only
 * when the level's UNIQUE is nonzero) and of the DAC of its shared children. */
dv_rank_desc dv_blob_rank_desc(const uint32_t *words, uint32_t level);
dv_rank_desc dv_blob_unique_rank_desc(const uint32_t *words, uint32_t level);
dv_dac_desc dv_blob_dac_desc(const uint32_t *words, uint32_t level);

/* Entry of the level below that child c of node `node` of inner level k is; the child must
 * exist (bit c of the node's mask set). mask and base are dv_rank_mask_and_base's answers
 * for the node (a caller visiting several children reads them once). */
uint32_t dv_blob_child(const uint32_t *words, uint32_t level, uint32_t node, uint32_t mask, uint32_t base,
                       uint32_t c);

/* dacvox_blob_glsl_defines for a blob that was validated already (no second pass over it),
 * except that a later minor's layout, which only the generic shader reads, gives "" and OK:
 * callers that can fall back to the generic shader need no special case. */
dacvox_status dv_blob_glsl_defines(const uint32_t *words, char *text, size_t capacity, dacvox_error *err);

/* Value of cell `cell` (x + s*y + s*s*z, s = leaf side) of leaf `leaf`: 0 empty, else the
 * colour index (1 in geometry-only blobs). With inline leaf masks, `leaf` is the mask itself. */
uint32_t dv_blob_leaf_cell(const uint32_t *words, uint32_t leaf, uint32_t cell);

/* ---- placement (shared by encoder and validator) ---- */
/* Words a leaf record takes in the table, and bytes of one leaf. */
uint32_t dv_blob_leaf_bytes(uint32_t leaf_log2, int geometry_only);
/* 1 when no 45-node group of a rank directory of `nodes` nodes at `base` crosses a 64-byte
 * line: base on a line, or the whole (single-group) directory inside one line. */
int dv_blob_rank_placed(uint64_t base, uint32_t nodes);
/* The first position >= pos where dv_blob_rank_placed holds. */
uint64_t dv_blob_place_rank(uint64_t pos, uint32_t nodes);
/* Alignment in words of a leaf table whose records are `bytes` bytes: a record never crosses
 * a 64-byte line (1 for 1-byte records). */
uint32_t dv_blob_leaf_align(uint32_t bytes);

/* ---- checksums ---- */
/* CRC32C of words [0, payload offset) with the header CRC word taken as zero, and of
 * [payload offset, total). Both need the offsets to be inside the n words (the caller checks). */
uint32_t dv_blob_header_crc(const uint32_t *words, size_t payload_offset);
uint32_t dv_blob_payload_crc(const uint32_t *words, size_t payload_offset, size_t total);
/* Writes both CRC words (and sets the flag) for a blob whose header offsets are in range; tests
 * use it to re-seal a deliberately corrupted blob. */
void dv_blob_seal(uint32_t *words, size_t num_words);

/* ---- encoder's cost model (blob_plan.c) ---- */
/* Expected 32-bit reads of one rank query (mask word and anchor). */
#define DV_BLOB_RANK_READS 2.0
/* The plan for one pointer sequence under the options' cost model (force flags included), and
 * its cost in bits: 32 * words + read_cost * count * reads. */
dacvox_status dv_blob_choose_plan(const dv_dac_histogram *hist, const dacvox_blob_options *options,
                                  dv_dac_plan *plan, double *cost, dacvox_error *err);

/* The options after defaults and checks (NULL = defaults). Fills err. */
dacvox_status dv_blob_check_options(const dacvox_blob_options *options, dacvox_blob_options *out,
                                    dacvox_error *err);
dacvox_status dv_blob_check_read_options(const dacvox_blob_read_options *options, dacvox_blob_read_options *out,
                                         dacvox_error *err);

#endif
