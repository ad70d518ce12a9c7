/* The baselines every size and speed ratio is measured against, rebuilt in this code base from
 * our own canonical DAGs so that they hold exactly the same voxels (docs/BASELINES.md):
 *
 *   SVDAG32  Kampe, Sintorn, Assarsson 2013, "High Resolution Sparse Voxel DAGs": 32-bit words,
 *            an inner node is a header word (child mask) plus one absolute word pointer per
 *            child, leaves are 4^3 bricks stored as 64-bit masks. Geometry only.
 *   thesis   The 2024 Universidad de Concepcion thesis layout: unit-voxel leaves, one header word
 *            `mask | colour << 8` per node followed by absolute word pointers, nodes in pre-order,
 *            fully deduplicated, colour baked in.
 *   thesis DAC  One DAC (dac.h) over the whole thesis word array, headers and pointers alike.
 *
 * The arrays are built here from trusted DAGs; their readers still check every pointer against
 * the array length and every depth against the header, so a bug (or a hand-made array) gives an
 * error, never an out-of-bounds read. Nothing here prints; every allocation goes through the
 * caller's allocator (NULL = malloc/free), which must outlive the structure.
 *
 * ---- SVDAG32 word layout (all little-endian uint32; word offsets from word 0) ----
 *   header (DV_SVDAG32_HEADER_WORDS words, counted in the size):
 *     [0] L, root side 2^L (0: empty scene, nothing follows the header)
 *     [1] D = L - 2, the leaf depth: nodes of depths 0 .. D-1 are inner nodes, depth D are leaves
 *     [2] word offset of the root (= DV_SVDAG32_HEADER_WORDS)
 *     [3..5] origin x, y, z: world cell of the root cube's minimum corner (int32 bits)
 *     [6..8] bbox min, [9..11] bbox max: inclusive bounding box of the voxels (int32 bits)
 *     [12] voxel count, low 32 bits; [13] high 32 bits
 *   inner node: word 0 = child mask in bits 0..7 (bit c = octant c = x | y << 1 | z << 2 is
 *     non-empty), bits 8..31 zero; then one word per set bit, in increasing c: the absolute word
 *     offset of that child (an inner node, or a leaf when the node is at depth D - 1).
 *   leaf: two words, the 64-bit occupancy of its 4^3 cells, bit x + 4y + 16z, low word first;
 *     never zero.
 *   order: the root, then every inner level in turn (depth 1, 2, ...), then the leaves; within
 *     a level the DAG's canonical order. Each distinct subtree is stored once.
 *   words = 14 + sum over inner nodes of (1 + popcount(mask)) + 2 * leaves.
 *
 * ---- thesis word layout ----
 *   header (DV_THESIS_HEADER_WORDS words, kept beside the array as the thesis passed the root
 *   size as a uniform; counted in the sizes): L (root side 2^L), origin x, y, z.
 *   node: word 0 = mask | colour << 8, then one absolute word pointer per set mask bit in
 *     increasing c. Inner nodes (depth < L) have colour 0 and a nonzero mask; unit-voxel leaves
 *     (depth L) have mask 0 and colour = the voxel's palette index (1..255).
 *   order: pre-order depth-first from the root at word 0, children in increasing c; a subtree
 *     met again is not stored again, its pointer goes to its first occurrence.
 *   Built from a colour DAG with leaf side 1 (its unit leaves are the leaf nodes) or 2 (each
 *   2^3 leaf becomes one node at depth L - 1 whose mask is its non-empty cells and whose
 *   children are the unit leaves of their colours); both give the same words whenever they
 *   have the same L (they differ only for scenes of side <= 2, where a side-2 DAG has L = 2).
 *
 * ---- thesis trace buffer (what glsl/dacvox.glsl's DACVOX_THESIS mode traces) ----
 *   One uint32 buffer: a DV_THESIS_TRACE_HEADER_WORDS-word header, then the thesis DAC's words
 *   (dv_thesis_dac.words, dac.h layout: its level table and self-description first):
 *     [0] L (0: empty scene, nothing else is read); L >= 2
 *     [1] the DAC's base in this buffer (= DV_THESIS_TRACE_HEADER_WORDS + dv_dac_desc.base)
 *     [2] widths_lo, [3] widths_hi: the DAC's chunk widths (dv_dac_desc)
 *     [4] the DAC's count: words of the thesis array
 *     [5..7] origin, [8..10] bbox min, [11..13] bbox max (int32 bits, as SVDAG32's header)
 *   The traversal reads node header v as DAC value v and child pointer k as DAC value v + 1 + k:
 *   exactly the thesis's access, every word through the DAC. Depth L-1 nodes serve as 2^3 leaves
 *   (mask = their unit cells); a hit cell's colour is its unit leaf's header >> 8.
 */
#ifndef DACVOX_BASELINE_H
#define DACVOX_BASELINE_H

#include "dac.h"
#include "dag.h"

/* ---- Kampe SVDAG32 ------------------------------------------------------------------------- */

#define DV_SVDAG32_HEADER_WORDS 14u
#define DV_SVDAG32_LEVELS 0
#define DV_SVDAG32_LEAF_DEPTH 1
#define DV_SVDAG32_ROOT 2
#define DV_SVDAG32_ORIGIN 3
#define DV_SVDAG32_BBOX_MIN 6
#define DV_SVDAG32_BBOX_MAX 9
#define DV_SVDAG32_VOXELS_LO 12
#define DV_SVDAG32_VOXELS_HI 13

typedef struct dv_svdag32 {
    const dacvox_allocator *a;
    uint32_t *words;         /* [word_count], header first */
    size_t word_count;
    uint32_t inner_nodes;    /* stored inner nodes, all levels */
    uint32_t leaves;         /* stored 4^3 leaves */
    uint32_t leaf_offset;    /* word offset of the first leaf (= word_count when there is none) */
} dv_svdag32;

/* Converts a geometry-only DAG with leaf side 4 (else INVALID_ARGUMENT). LIMIT when the array
 * would exceed 2^32 - 1 words (its pointers are 32-bit). On failure *out is zeroed. */
dacvox_status dv_svdag32_build(const dv_dag *dag, const dacvox_allocator *a, dv_svdag32 *out, dacvox_error *err);
void dv_svdag32_free(dv_svdag32 *s); /* safe on a zeroed or freed structure */
/* Bytes of the array, header included. */
uint64_t dv_svdag32_bytes(const dv_svdag32 *s);

/* Point lookup over a bare SVDAG32 array: 1 if world cell (x, y, z) is occupied, 0 if it is
 * empty or outside the root cube, -1 if the array is malformed on the way (a pointer or the
 * header outside the array). Reads only the words it walks. */
int dv_svdag32_lookup(const uint32_t *words, size_t word_count, int32_t x, int32_t y, int32_t z);

/* Every occupied cell of a bare SVDAG32 array, c = 1, in depth-first order (children in
 * increasing octant, leaf cells in increasing bit index). *voxels is allocated with a (free
 * with dv_free) for the header's voxel count, NULL when it is 0. INVALID_BLOB with the word
 * offset when the array is malformed (bad header, pointer out of range, depth overrun, zero
 * mask, voxel count not the one the header states). */
dacvox_status dv_svdag32_decode(const uint32_t *words, size_t word_count, const dacvox_allocator *a,
                                dacvox_voxel **voxels, size_t *count, dacvox_error *err);

/* ---- the thesis layout ---------------------------------------------------------------------- */

#define DV_THESIS_HEADER_WORDS 4u

typedef struct dv_thesis {
    const dacvox_allocator *a;
    uint32_t *words;         /* [word_count], root at word 0 (no word when the scene is empty) */
    size_t word_count;
    uint32_t levels;         /* L: root side 2^L, unit leaves at depth L; 0 when empty */
    int32_t origin[3];
    int32_t bbox_min[3];     /* inclusive bounding box of the voxels (the DAG's; not stored in the array) */
    int32_t bbox_max[3];
    uint64_t voxel_count;
    uint32_t inner_nodes;    /* stored nodes with children */
    uint32_t leaf_nodes;     /* stored unit-voxel leaves (= distinct colours) */
} dv_thesis;

/* Converts a colour DAG (not geometry-only) with leaf side 1 or 2 (else INVALID_ARGUMENT);
 * LIMIT past 2^32 - 1 words. On failure *out is zeroed. */
dacvox_status dv_thesis_build(const dv_dag *dag, const dacvox_allocator *a, dv_thesis *out, dacvox_error *err);
void dv_thesis_free(dv_thesis *t);
/* Bytes of the word array plus its header. */
uint64_t dv_thesis_bytes(const dv_thesis *t);
/* Every voxel (cell and colour) in depth-first order, read from the word array; allocated with
 * a for t->voxel_count voxels. INVALID_BLOB with the word offset when the array is malformed. */
dacvox_status dv_thesis_decode(const dv_thesis *t, const dacvox_allocator *a, dacvox_voxel **voxels, size_t *count,
                               dacvox_error *err);

/* ---- the thesis's DAC: one DAC over the whole thesis word array ---- */
typedef struct dv_thesis_dac {
    const dacvox_allocator *a;
    uint32_t *words;         /* [word_count]: the DAC serialised as dac.h lays it out, at word 0 */
    size_t word_count;
    dv_dac_desc desc;        /* count = the thesis array's word count */
    dv_dac_plan plan;        /* the level widths used and their exact size */
    uint32_t levels;         /* copied from the thesis header */
    int32_t origin[3];
    int32_t bbox_min[3];     /* copied from the thesis layout */
    int32_t bbox_max[3];
    uint64_t voxel_count;
} dv_thesis_dac;

/* fixed_width 0: the optimal level widths of dv_dac_plan_optimal (up to DV_DAC_MAX_LEVELS levels,
 * no access cost: the smallest this DAC layout allows). 1..32: every level fixed_width bits wide
 * (the last one narrower when that reaches 32 bits), as sdsl's dac_vector<b> does. On failure
 * *out is zeroed. */
dacvox_status dv_thesis_dac_build(const dv_thesis *t, unsigned fixed_width, const dacvox_allocator *a,
                                  dv_thesis_dac *out, dacvox_error *err);
void dv_thesis_dac_free(dv_thesis_dac *d);
/* Bytes of the DAC (its self-description and level table included) plus its 4-word descriptor
 * and the thesis header. */
uint64_t dv_thesis_dac_bytes(const dv_thesis_dac *d);
/* Word i (i < d->desc.count) of the thesis array, read through the DAC. */
uint32_t dv_thesis_dac_word(const dv_thesis_dac *d, uint32_t i);
/* As dv_thesis_decode, every word read through the DAC. */
dacvox_status dv_thesis_dac_decode(const dv_thesis_dac *d, const dacvox_allocator *a, dacvox_voxel **voxels,
                                   size_t *count, dacvox_error *err);

/* ---- the thesis DAC as one traversal buffer (baseline_thesis_trace.c) ---- */
#define DV_THESIS_TRACE_HEADER_WORDS 14u
#define DV_THESIS_TRACE_LEVELS 0
#define DV_THESIS_TRACE_DAC_BASE 1
#define DV_THESIS_TRACE_DAC_WIDTHS_LO 2
#define DV_THESIS_TRACE_DAC_WIDTHS_HI 3
#define DV_THESIS_TRACE_DAC_COUNT 4
#define DV_THESIS_TRACE_ORIGIN 5
#define DV_THESIS_TRACE_BBOX_MIN 8
#define DV_THESIS_TRACE_BBOX_MAX 11
/* Thesis arrays above this many words are not built for tracing by the bench (1 GiB of array
 * before its DAC: unit-voxel leaves make the array several times the blob's size). */
#define DV_THESIS_TRACE_MAX_WORDS ((uint64_t)1 << 28)

typedef struct dv_thesis_trace {
    const dacvox_allocator *a;
    uint32_t *words;         /* [word_count]: header, then the DAC */
    size_t word_count;
    uint64_t thesis_words;   /* words of the thesis array (the DAC's count) */
} dv_thesis_trace;

/* Exact word count of dv_thesis_build(dag) without building it (0 for an empty or unsuitable
 * DAG): one pass over the DAG's masks and leaves. */
uint64_t dv_thesis_word_count(const dv_dag *dag);
/* The trace buffer of a thesis DAC (INVALID_ARGUMENT for L = 1, which only a side-1 DAG of a
 * side-2 scene gives: build from a leaf side 2 DAG). An empty scene gives the header alone, L = 0.
 * LIMIT past 2^32 - 1 words. On failure *out is zeroed. */
dacvox_status dv_thesis_trace_build(const dv_thesis_dac *d, const dacvox_allocator *a, dv_thesis_trace *out,
                                    dacvox_error *err);
/* dv_thesis_build, dv_thesis_dac_build (optimal widths) and dv_thesis_trace_build in one: the
 * intermediate arrays are freed. */
dacvox_status dv_thesis_trace_from_dag(const dv_dag *dag, const dacvox_allocator *a, dv_thesis_trace *out,
                                       dacvox_error *err);
void dv_thesis_trace_free(dv_thesis_trace *t); /* safe on a zeroed or freed structure */

#endif
