/* The .dacvox blob layout as word offsets and values (docs/FORMAT.md is the specification;
 * tests/test_blob_format_doc.c checks that its tables and this file agree).
 *
 * Only #define lines of unsigned literals, so the same file compiles as C99 and as GLSL 4.30
 * (the traversal include reads the blob through read_u32(word) with these offsets). Every
 * offset is a 32-bit word index from the blob start; every word is little-endian. */
#ifndef DACVOX_BLOB_LAYOUT_H
#define DACVOX_BLOB_LAYOUT_H

/* ---- identity ---- */
/* Bytes 89 'D' 'V' 'X' 0D 0A 1A 0A, as two little-endian words (PNG-style signature). */
#define DV_BLOB_MAGIC0 0x58564489u
#define DV_BLOB_MAGIC1 0x0A1A0A0Du
#define DV_BLOB_MAJOR 1u
#define DV_BLOB_MINOR 0u

/* ---- header: word offsets ---- */
#define DV_BLOB_HDR_MAGIC0 0u
#define DV_BLOB_HDR_MAGIC1 1u
#define DV_BLOB_HDR_MAJOR 2u
#define DV_BLOB_HDR_MINOR 3u
#define DV_BLOB_HDR_HEADER_WORDS 4u      /* words of this header (32 in 1.0); the directory follows */
#define DV_BLOB_HDR_TOTAL_WORDS 5u       /* words of the whole blob */
#define DV_BLOB_HDR_FLAGS 6u
#define DV_BLOB_HDR_LEVELS 7u            /* L: the root cube has side 2^L (0: empty scene) */
#define DV_BLOB_HDR_INNER_LEVELS 8u      /* L - log2(leaf side) (0: empty scene) */
#define DV_BLOB_HDR_LEAF_COUNT 9u        /* records in the leaf table */
#define DV_BLOB_HDR_ORIGIN 10u           /* 3 words, int32 x y z: minimum corner of the root cube */
#define DV_BLOB_HDR_BBOX_MIN 13u         /* 3 words, int32: inclusive bounding box of the voxels */
#define DV_BLOB_HDR_BBOX_MAX 16u         /* 3 words, int32 */
#define DV_BLOB_HDR_VOXELS_LO 19u        /* occupied cells, low 32 bits */
#define DV_BLOB_HDR_VOXELS_HI 20u        /* occupied cells, high 32 bits */
#define DV_BLOB_HDR_DIR_RECORD_WORDS 21u /* words per directory record (11 in 1.0) */
#define DV_BLOB_HDR_PAYLOAD_OFFSET 22u   /* first word after the directory (payload CRC start) */
#define DV_BLOB_HDR_PALETTE_OFFSET 23u   /* 0 when there is no palette */
#define DV_BLOB_HDR_PALETTE_WORDS 24u    /* 0 (none), or 1 + the highest colour index, at most 256 */
#define DV_BLOB_HDR_MATERIALS_OFFSET 25u /* 0 when there is no material */
#define DV_BLOB_HDR_MATERIAL_COUNT 26u
#define DV_BLOB_HDR_MATERIAL_WORDS 27u   /* words per material record (16 in 1.0) */
#define DV_BLOB_HDR_LEAVES_OFFSET 28u    /* 0 when there is no leaf table */
#define DV_BLOB_HDR_LEAVES_WORDS 29u
#define DV_BLOB_HDR_HEADER_CRC 30u       /* CRC32C of words [0, payload offset), this word as 0 */
#define DV_BLOB_HDR_PAYLOAD_CRC 31u      /* CRC32C of words [payload offset, total words) */
#define DV_BLOB_HEADER_WORDS 32u

/* ---- flags (header word 6); other bits are reserved and zero ---- */
#define DV_BLOB_FLAG_GEOMETRY_ONLY 0x1u     /* leaves hold occupancy only (no colour) */
#define DV_BLOB_FLAG_LEAF_LOG2_MASK 0x6u    /* bits 1..2: log2(leaf side), 1 (2^3) or 2 (4^3) */
#define DV_BLOB_FLAG_LEAF_LOG2_SHIFT 1u
#define DV_BLOB_FLAG_CHECKSUMS 0x8u         /* the two CRC words are set (else both zero) */
#define DV_BLOB_FLAG_LEAF_MASKS_INLINE 0x10u /* last inner level's pointers are 2^3 leaf masks */
#define DV_BLOB_FLAGS_KNOWN 0x1Fu

/* ---- level directory: one record per inner level, record k at header words + 11k ----
 * Child c of node i (bit c of its mask set) is entry t of the level below, where
 *   t = SHARED + urank(8i + c)              if bit c of the node's unique mask is set,
 *   t = DAC[rank(8i + c) - urank(8i + c)]   otherwise,
 * rank counting the child masks' bits and urank the unique masks' bits (urank = 0 when the
 * level has no unique-mask directory). Unique children are the entries of the level below
 * referenced exactly once; the canonical order numbers them last, in the order of their one
 * pointer, so their index needs no stored pointer. */
#define DV_BLOB_DIR_NODES 0u            /* n_k nodes (both rank directories' count) */
#define DV_BLOB_DIR_POINTERS 1u         /* children: set child-mask bits (rank ones) */
#define DV_BLOB_DIR_TARGETS 2u          /* entries of the level below (nodes, leaves, or 256 masks) */
#define DV_BLOB_DIR_SHARED 3u           /* first unique entry; DAC values are below it */
#define DV_BLOB_DIR_UNIQUE 4u           /* unique children (= TARGETS - SHARED; unique-rank ones) */
#define DV_BLOB_DIR_RANK_BASE 5u        /* child-mask rank directory */
#define DV_BLOB_DIR_UNIQUE_RANK_BASE 6u /* unique-mask rank directory, 0 when UNIQUE is 0 */
#define DV_BLOB_DIR_ENCODING 7u         /* DV_BLOB_ENCODING_* of the DAC of shared children */
#define DV_BLOB_DIR_DAC_BASE 8u         /* its level 0; it holds POINTERS - UNIQUE values */
#define DV_BLOB_DIR_DAC_WIDTHS_LO 9u    /* chunk widths of DAC levels 0..3, one byte each */
#define DV_BLOB_DIR_DAC_WIDTHS_HI 10u   /* chunk widths of DAC levels 4..7 */
#define DV_BLOB_DIR_RECORD_WORDS 11u

#define DV_BLOB_ENCODING_PLAIN 1u     /* one fixed-width level (at most one DAC level) */
#define DV_BLOB_ENCODING_DAC 2u       /* two or more DAC levels */

/* ---- sections ---- */
#define DV_BLOB_LINE_WORDS 16u /* 64 bytes: no rank group and no leaf record crosses one */
#define DV_BLOB_PALETTE_WORDS 256u     /* entry c = colour of index c: r | g << 8 | b << 16 | a << 24 */

/* ---- material record (16 words), sorted by strictly increasing palette index ---- */
#define DV_BLOB_MAT_INDEX 0u    /* palette index 0..255 */
#define DV_BLOB_MAT_TYPE 1u     /* 0 diffuse, 1 metal, 2 glass, 3 emit, 4 blend, 5 media, 6 cloud */
#define DV_BLOB_MAT_WEIGHT 2u   /* words 2..12: IEEE-754 binary32 bit patterns */
#define DV_BLOB_MAT_ROUGH 3u
#define DV_BLOB_MAT_SPEC 4u
#define DV_BLOB_MAT_IOR 5u
#define DV_BLOB_MAT_ATT 6u
#define DV_BLOB_MAT_FLUX 7u
#define DV_BLOB_MAT_EMIT 8u
#define DV_BLOB_MAT_LDR 9u
#define DV_BLOB_MAT_METAL 10u
#define DV_BLOB_MAT_ALPHA 11u
#define DV_BLOB_MAT_TRANS 12u
#define DV_BLOB_MAT_RESERVED 13u /* words 13..15: zero */
#define DV_BLOB_MATERIAL_WORDS 16u
#define DV_BLOB_MAT_TYPE_MAX 6u

#endif
