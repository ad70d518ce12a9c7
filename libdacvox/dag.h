/* The internal DAG: what the builder produces and what the blob encoder, the baselines (Kampe
 * SVDAG32, the thesis layout), the reference decoder and the tests consume.
 *
 * Geometry. The root cube has side 2^levels and minimum corner origin (world cells; origin +
 * 2^levels may exceed int32, so do that sum in 64 bits). Inner level k (0 <= k < inner_levels)
 * holds cubes of side 2^(levels - k); level 0 is the root, one node. Below the last inner level
 * lie the leaves, cubes of side leaf_side = 2^leaf_log2, so inner_levels = levels - leaf_log2 >= 1.
 * The child of a node in octant c = (x bit) | (y bit) << 1 | (z bit) << 2 (the bits of the cell
 * coordinate, relative to origin, at that level) covers that octant of the node's cube.
 *
 * Pointers. Node i of level k has child mask masks[i] (bit c set = octant c non-empty) and its
 * children are children[first[i] .. first[i + 1]) in increasing c (mask-bit order): child c is
 * children[first[i] + popcount(masks[i] & ((1 << c) - 1))], equivalently entry rank(8i + c) of
 * the level's pointer sequence. Children of the last inner level index the leaf table, others
 * index level k + 1.
 *
 * Canonical form. No two nodes of a level (and no two leaves) have the same subtree; every node
 * is reachable; no node is empty. Within a level, nodes are numbered by descending refs, ties by
 * the position of their first occurrence in the pointer sequence of the level above (whose
 * numbering is already final; the root comes first). Leaves likewise. So equal cell sets (with
 * equal origin, levels, leaf kind and mode) give byte-identical DAGs.
 *
 * The empty DAG: levels = inner_levels = 0, level = NULL, leaf_count = 0, voxel_count = 0.
 * Every array is allocated through meter.a; nothing here is ever shared between DAGs. */
#ifndef DACVOX_DAG_H
#define DACVOX_DAG_H

#include "dacvox/build.h"
#include "util.h"

#define DV_NONE UINT32_MAX
#define DV_LEAF_MAX_WORDS 16u /* words of the largest leaf record: a 4^3 colour leaf */

/* Counting allocator: wraps the caller's allocator, tracks the bytes live and their peak, and
 * refuses (returns NULL) any allocation that would take live above limit, noting that it did so
 * (a build then reports DACVOX_ERROR_LIMIT rather than OUT_OF_MEMORY). Each block carries a small
 * size header, counted too. */
typedef struct dv_meter {
    dacvox_allocator a;      /* hand this to dv_alloc*; its user points at this meter */
    dacvox_allocator parent; /* the caller's allocator, copied (alloc NULL = malloc/free) */
    uint64_t live, peak, limit;
    int refused;             /* an allocation was refused because of the limit */
} dv_meter;
void dv_meter_init(dv_meter *m, const dacvox_allocator *parent, uint64_t limit);
/* OUT_OF_MEMORY becomes LIMIT (with its message) when the meter refused something. */
dacvox_status dv_meter_status(const dv_meter *m, dacvox_status status, dacvox_error *err, const char *where);

typedef struct dv_dag_level {
    uint32_t count;      /* n_k unique nodes */
    uint8_t *masks;      /* [count] child masks, never 0 */
    uint32_t *first;     /* [count + 1] offsets into children; first[count] = pointers of the level */
    uint32_t *children;  /* [first[count]] child indices into level k + 1 (or the leaves) */
    uint32_t *refs;      /* [count] pointers to the node from the level above; the root's is 1 */
} dv_dag_level;

struct dacvox_dag {
    dv_meter meter;           /* owns every array below */
    uint32_t levels;          /* L: root side 2^L (0 when empty) */
    uint32_t leaf_log2;       /* 0, 1 or 2 */
    uint32_t leaf_side;       /* 1 << leaf_log2 */
    uint32_t inner_levels;    /* L - leaf_log2 (0 when empty) */
    int geometry_only;        /* nonzero: leaves hold occupancy, not palette indices */
    int32_t origin[3];        /* minimum corner of the root cube */
    int32_t bbox_min[3];      /* inclusive bounding box of the voxels (meaningless when empty) */
    int32_t bbox_max[3];
    uint64_t voxel_count;     /* occupied cells */
    dv_dag_level *level;      /* [inner_levels] */
    uint32_t leaf_count;
    uint32_t leaf_bytes;      /* bytes per leaf record: see dacvox/build.h for the layouts */
    uint8_t *leaves;          /* [leaf_count * leaf_bytes] */
    uint32_t *leaf_refs;      /* [leaf_count] pointers to the leaf from the last inner level */
    uint64_t build_peak;      /* meter.peak when the build finished */
};
typedef struct dacvox_dag dv_dag;

/* Bytes per leaf for a leaf kind and mode. */
uint32_t dv_dag_leaf_bytes(uint32_t leaf_log2, int geometry_only);

/* Value of cell (x, y, z) (each below leaf_side) of leaf i: 0 empty, else its palette index, or
 * 1 in geometry-only mode. */
uint8_t dv_dag_leaf_cell(const dv_dag *dag, uint32_t leaf, uint32_t x, uint32_t y, uint32_t z);

/* Reference point lookup by plain descent: 0 if (x, y, z) is empty or outside the root cube,
 * else the palette index (1 in geometry-only mode). */
uint8_t dv_dag_lookup(const dv_dag *dag, int32_t x, int32_t y, int32_t z);

/* Reference walk back to voxels: every occupied cell, sorted by (x, y, z) with x most
 * significant (the order of dacvox_generate_voxels), c = 1 in geometry-only mode. *voxels is
 * allocated with a (free with dv_free(a, ...)); NULL when the DAG is empty. */
dacvox_status dv_dag_decode_voxels(const dv_dag *dag, const dacvox_allocator *a, dacvox_voxel **voxels,
                                   size_t *count, dacvox_error *err);

/* ---- builder internals (used by the dag_*.c modules only) ---------------------------------- */

/* Hash-consed store of the unique records of one level: record id -> its words, words -> id.
 * An inner node's record is { mask, child ids in mask-bit order }; a leaf's is its leaf_bytes
 * packed little-endian into words. Records whose first words are equal must have equal lengths
 * (true of both kinds). The hash only picks the bucket; equality is exact. */
typedef struct dv_node_table {
    const dacvox_allocator *a;
    uint32_t *words;         /* per record: its id, then its words */
    size_t words_len, words_cap;
    uint32_t *start;         /* [count + 1]: record i is words[start[i] .. start[i + 1] - 1) */
    size_t start_cap;
    uint32_t count;
    uint64_t *slots;         /* open addressing: 0 = free, else hash << 32 | offset of the record */
    size_t slot_mask;        /* capacity - 1 (capacity a power of two, or 0 slots) */
} dv_node_table;
void dv_node_table_init(dv_node_table *t, const dacvox_allocator *a);
void dv_node_table_free(dv_node_table *t);
/* Finds the record equal to key[0, n) or appends it; *id receives its id. OUT_OF_MEMORY, or
 * LIMIT past 2^32 - 2 records or 2^32 - 1 words (dv_error is left to the caller). */
dacvox_status dv_node_table_intern(dv_node_table *t, const uint32_t *key, uint32_t n, uint32_t *id);
static inline const uint32_t *dv_node_table_record(const dv_node_table *t, uint32_t id, uint32_t *n)
{
    *n = t->start[id + 1] - 1 - t->start[id];
    return t->words + t->start[id];
}

/* Depths: 0 is the root, inner nodes down to depth leaf_depth - 1, leaves at leaf_depth. A cube
 * at depth d has side 2^(levels - d). */
typedef struct dv_build {
    dv_dag *dag;             /* the DAG being built: leaf kind, mode, levels, origin, meter */
    const dacvox_allocator *a; /* &dag->meter.a */
    uint32_t levels, leaf_log2, leaf_depth;
    uint32_t leaf_words;     /* words per leaf record */
    dv_node_table *tables;   /* [leaf_depth + 1]: depth d's unique nodes; [leaf_depth] the leaves */
    uint32_t *full;          /* [(leaf_depth + 1) * 256]: id of the cube of one colour at depth d, or DV_NONE */
    /* Exact direct-mapped memo of recent leaves (those of at most 64 bits), in front of the leaf
     * table: scenes repeat few leaf patterns many times. key 0 (the empty leaf) marks a free
     * entry; NULL when leaves are larger. */
    uint64_t *memo_key;
    uint32_t *memo_id;
    int overflow;            /* a level ran out of 32-bit ids or pointers (the LIMIT came from there) */
} dv_build;

/* Sets up the tables for dag (whose levels, leaf_log2, inner_levels and mode are set). */
dacvox_status dv_build_init(dv_build *b, dv_dag *dag);
void dv_build_free(dv_build *b);
/* Gives a status from the functions below its message where they left none (memory, limits). */
dacvox_status dv_build_report(const dv_build *b, dacvox_status status, dacvox_error *err, const char *where);

/* Each of these reduces one cube at depth top (side 2^(levels - top)) into the tables and gives
 * its node id at that depth (a leaf id when top == leaf_depth), or *has = 0 when it is empty.
 * On failure the tables may hold unreferenced records, which canonicalisation drops. */
/* The cube filled with colour fill (nonzero). */
dacvox_status dv_build_full(dv_build *b, uint32_t top, uint8_t fill, uint32_t *id);
/* Cells of the cube as bytes: cell (x, y, z) at cells[x + y * stride_y + z * stride_z]. */
dacvox_status dv_build_dense(dv_build *b, uint32_t top, const uint8_t *cells, size_t stride_y, size_t stride_z,
                             int *has, uint32_t *id);
/* The cells of the cube inside the box [lo, hi] (inclusive, relative to the cube) with colour fill. */
dacvox_status dv_build_box(dv_build *b, uint32_t top, const uint32_t lo[3], const uint32_t hi[3], uint8_t fill,
                           int *has, uint32_t *id);
/* A voxel list, in world cells. The cube's minimum corner is corner. Voxels outside [allow_lo,
 * allow_hi] are INVALID_ARGUMENT, as is c == 0; voxels outside [keep_lo, keep_hi] (which must lie
 * in the cube) are dropped. The last voxel of a cell wins. Fills err. */
dacvox_status dv_build_sparse(dv_build *b, uint32_t top, const int64_t corner[3], const int64_t allow_lo[3],
                              const int64_t allow_hi[3], const int64_t keep_lo[3], const int64_t keep_hi[3],
                              const dacvox_voxel *voxels, size_t count, int *has, uint32_t *id,
                              dacvox_error *err);

/* Bottom-up reduction of items (cubes at depth item_depth given as code, id) arriving in
 * strictly increasing Morton code, relative to one cube at depth top. */
typedef struct dv_reducer_pending {
    uint64_t prefix;         /* code of the node being collected */
    uint32_t child[8];
    uint32_t mask;           /* 0 = nothing pending */
} dv_reducer_pending;
typedef struct dv_reducer {
    dv_build *b;
    uint32_t top, item_depth;
    int has_root;
    uint32_t root;
    dv_reducer_pending pending[DACVOX_DAG_MAX_LEVELS + 1]; /* [d]: children of a depth-d node */
} dv_reducer;
void dv_reducer_begin(dv_reducer *r, dv_build *b, uint32_t top, uint32_t item_depth);
dacvox_status dv_reducer_add(dv_reducer *r, uint64_t code, uint32_t id);
/* Flushes what is pending; r->has_root and r->root then hold the result. */
dacvox_status dv_reducer_end(dv_reducer *r);

/* Numbers the nodes reachable from root (depth 0) canonically into b->dag's levels and leaves,
 * freeing b's tables as it goes. */
dacvox_status dv_build_canonicalize(dv_build *b, uint32_t root);
/* Fills voxel_count and the bounding box of a numbered DAG from its structure (a bottom-up pass
 * over all nodes; the voxel-stream build, which knows both, skips it). */
dacvox_status dv_dag_summarise(dv_dag *dag);

/* ---- shared by the public entry points ---- */
/* Checks options (NULL = defaults) and creates an empty DAG shell of that kind: levels 0, its
 * meter limited by max_memory. Fills err. */
dacvox_status dv_dag_create(const dacvox_build_options *options, dv_dag **dag, dacvox_error *err);
/* Sets levels and inner_levels from the largest side of the scene's box (1 .. 2^21). */
void dv_dag_set_levels(dv_dag *dag, uint64_t largest_side);

#endif
