/* Internals of the blob modules (blob_*.c): the reference readers that decode, lookup and the
 * GLSL traversal share, checksums, the per-level plan choice. Layout constants: blob_layout.h. */
#ifndef DACVOX_BLOB_INTERNAL_H
#define DACVOX_BLOB_INTERNAL_H

#include "blob_layout.h"
#include "dac.h"
#include "dacvox/blob.h"
#include "rank.h"
#include "util.h"

/* ---- reference readers (C99/GLSL 4.30 common subset; the blob has been validated) ---- */

/* Descriptors of inner level k's rank directory and pointer DAC, from its directory record. */
dv_rank_desc dv_blob_rank_desc(const uint32_t *words, uint32_t level);
dv_dac_desc dv_blob_dac_desc(const uint32_t *words, uint32_t level);

/* Value of cell `cell` (x + s*y + s*s*z, s = leaf side) of leaf `leaf`: 0 empty, else the
 * colour index (1 in geometry-only blobs). With inline leaf masks, `leaf` is the mask itself. */
uint32_t dv_blob_leaf_cell(const uint32_t *words, uint32_t leaf, uint32_t cell);

/* ---- checksums ---- */
/* CRC32C of words [0, payload offset) with the header CRC word taken as zero, and of
 * [payload offset, total). Both need the offsets to be inside the n words (the caller checks). */
uint32_t dv_blob_header_crc(const uint32_t *words, size_t payload_offset);
uint32_t dv_blob_payload_crc(const uint32_t *words, size_t payload_offset, size_t total);
/* Writes both CRC words (and sets the flag) for a blob whose header offsets are in range; tests
 * use it to re-seal a deliberately corrupted blob. */
void dv_blob_seal(uint32_t *words, size_t num_words);

/* ---- encoder's cost model (blob_plan.c) ---- */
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
