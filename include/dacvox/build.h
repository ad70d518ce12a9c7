/*
 * Building the Sparse Voxel DAG: voxels (or bricks of voxels) -> a canonical, fully reduced DAG.
 *
 * How to use:
 *   1. dacvox_build_options_defaults(&o), then set o.geometry_only, o.leaf_side, ...
 *   2. Either hand over a whole voxel stream:   dacvox_dag_build_voxels()
 *      or stream bricks into a builder:          dacvox_dag_builder_create(), _add_dense/_add_sparse/
 *                                                _add_uniform/_add_dag (any order), _finish(), _destroy()
 *      or let the library drive a brick function: dacvox_dag_build_bricks() (e.g. with
 *                                                dacvox_generate_brick from dacvox/generate.h)
 *   3. Query the DAG (levels, origin, node counts), encode it, then dacvox_dag_destroy().
 *
 * The DAG. The scene lies in a root cube of side 2^L cells whose minimum corner is the origin.
 * Inner level 0 is the root (one node); inner level k holds the distinct non-empty cubes of side
 * 2^(L-k); below the last inner level are the leaves, cubes of side leaf_side (1, 2 or 4). A node
 * has an 8-bit child mask, bit c = (x bit) | (y bit) << 1 | (z bit) << 2 of the child's octant.
 * Two identical subtrees are always one node (exact comparison), and the nodes of every level are
 * numbered canonically: by descending reference count, ties by first use in the level above. So
 * the same cells, extent and leaf kind give the same DAG, bit for bit, whatever the input order
 * or brick order. L = max(ceil(log2(largest side)), log2(leaf_side) + 1) <= DACVOX_DAG_MAX_LEVELS,
 * where the side is the bounding box's (voxel streams) or the declared extent's (bricks); a scene
 * with no voxel is the empty DAG: L = 0, no node, no leaf.
 *
 * Leaves (cell (x, y, z) inside the leaf, 0 = empty):
 *   colour,   side 1: 1 byte, the palette index.          geometry, side 1: 1 byte, = 1.
 *   colour,   side 2: 8 bytes, byte x + 2y + 4z.          geometry, side 2: 1 byte, bit x + 2y + 4z.
 *   colour,   side 4: 64 bytes, byte x + 4y + 16z.        geometry, side 4: 64-bit mask, bit x + 4y + 16z,
 *                                                          as two little-endian uint32 words, low first.
 *
 * Memory: every allocation of a build goes through options->allocator and is counted; past
 * options->max_memory the build stops with DACVOX_ERROR_LIMIT. A voxel-stream build needs about
 * 16 bytes per voxel plus the DAG; a brick build needs the unique nodes plus 12 bytes per non-empty
 * brick, whatever the number of voxels.
 *
 * Thread safety: a builder or a DAG under construction must be used by one thread at a time;
 * distinct builders and finished DAGs (read-only) may be used from any threads.
 */
/* The umbrella header first, outside the guard: it includes this file back, so the declarations
 * below are complete before the headers that use them (dacvox/blob.h), whichever comes first. */
#include "dacvox/base.h"

#ifndef DACVOX_BUILD_H
#define DACVOX_BUILD_H

#ifdef __cplusplus
extern "C" {
#endif

/* Largest L: 21 bits per axis keep a cell's Morton code in 64 bits (root side 2^21 = 2097152). */
#define DACVOX_DAG_MAX_LEVELS 21
/* Default build memory limit (options.max_memory): 4 GiB. */
#define DACVOX_BUILD_DEFAULT_MAX_MEMORY ((uint64_t)4 << 30)
/* Largest brick side a builder accepts (a dense brick is side^3 bytes: 1 GiB). */
#define DACVOX_BUILD_MAX_BRICK_SIDE 1024u
/* Most bricks dacvox_dag_build_bricks visits (it calls the brick function for each). */
#define DACVOX_BUILD_MAX_BRICKS ((uint64_t)1 << 32)

/* Called by dacvox_dag_build_bricks after each brick with the bricks done so far and the
 * total. Return 0 to go on, nonzero to stop the build with DACVOX_ERROR_CANCELLED. */
typedef int (*dacvox_progress_fn)(void *user, uint64_t done, uint64_t total);

typedef struct dacvox_build_options {
    size_t struct_size;                /* sizeof(dacvox_build_options) */
    const dacvox_allocator *allocator; /* NULL: malloc/free; the DAG keeps a copy for destroy */
    int geometry_only;                 /* nonzero: leaves hold occupancy only, colours are dropped */
    uint32_t leaf_side;                /* 2 (default), 4 (Kampe / HashDAG baseline) or 1 (unit-voxel
                                        * leaves, for the thesis's colour-per-node layout) */
    uint64_t max_memory;               /* bytes a build may hold at once (> 0), default 4 GiB */
    dacvox_progress_fn progress;       /* NULL: none; dacvox_dag_build_bricks only */
    void *progress_user;
} dacvox_build_options;

DACVOX_API void dacvox_build_options_defaults(dacvox_build_options *options);

/* A finished DAG: read-only, opaque here (the encoder reads it through libdacvox's internals). */
typedef struct dacvox_dag dacvox_dag;

/* Builds the DAG of a voxel stream. The origin is the bounding box's minimum corner, so any
 * int32 coordinates work as long as the box's largest side is at most 2^DACVOX_DAG_MAX_LEVELS
 * (else DACVOX_ERROR_LIMIT). Input order does not matter; when a cell appears more than once,
 * the last voxel of that cell wins. A voxel with c == 0 is DACVOX_ERROR_INVALID_ARGUMENT.
 * voxels may be NULL when count is 0 (the empty DAG). options may be NULL (defaults); a
 * struct_size smaller than sizeof(dacvox_build_options), a leaf_side other than 1, 2, 4 or a
 * max_memory of 0 is DACVOX_ERROR_INVALID_ARGUMENT. On success *dag receives a DAG to free with
 * dacvox_dag_destroy; on failure *dag is NULL and nothing is leaked. The voxels are read only
 * during the call. */
DACVOX_API dacvox_status dacvox_dag_build_voxels(const dacvox_voxel *voxels, size_t count,
                                                 const dacvox_build_options *options, dacvox_dag **dag,
                                                 dacvox_error *err);

/* ---- brick-streamed builds: the seam for out-of-core and distributed builds ----
 * The scene is the cells of the extent [extent_min, extent_max] (inclusive; the DAG's origin is
 * extent_min), cut into bricks of side brick_side (a power of two, leaf_side <= brick_side <=
 * DACVOX_BUILD_MAX_BRICK_SIDE) aligned on extent_min: a brick's minimum corner is
 * extent_min + brick_side * (i, j, k). Bricks come in any order, each at most once; each is
 * reduced at once into the builder's hash-consed tables of unique nodes, so memory follows the
 * unique nodes and the number of non-empty bricks, not the voxels. Cells of a brick that lie
 * outside the extent are dropped. A brick never added is empty. */
typedef struct dacvox_dag_builder dacvox_dag_builder;

/* extent_max - extent_min + 1 must be at most 2^DACVOX_DAG_MAX_LEVELS on every axis (else
 * DACVOX_ERROR_LIMIT) and at least 1. options as for dacvox_dag_build_voxels. */
DACVOX_API dacvox_status dacvox_dag_builder_create(const int32_t extent_min[3], const int32_t extent_max[3],
                                                   uint32_t brick_side, const dacvox_build_options *options,
                                                   dacvox_dag_builder **builder, dacvox_error *err);

/* A brick given as brick_side^3 palette indices (x fastest, then y, then z; 0 = empty) with its
 * minimum corner (x0, y0, z0). In geometry-only mode any nonzero byte is occupied. A corner off
 * the brick grid or outside the extent is DACVOX_ERROR_INVALID_ARGUMENT. cells is read only
 * during the call. On any failure the builder is as before the call and can go on. */
DACVOX_API dacvox_status dacvox_dag_builder_add_dense(dacvox_dag_builder *builder, int32_t x0, int32_t y0,
                                                      int32_t z0, const uint8_t *cells, dacvox_error *err);

/* A brick given as a list of its voxels (world cells, any order, the last one of a cell wins).
 * A voxel outside the brick or with c == 0 is DACVOX_ERROR_INVALID_ARGUMENT. */
DACVOX_API dacvox_status dacvox_dag_builder_add_sparse(dacvox_dag_builder *builder, int32_t x0, int32_t y0,
                                                       int32_t z0, const dacvox_voxel *voxels, size_t count,
                                                       dacvox_error *err);

/* A brick whose every cell has palette index fill: FULL (fill != 0) or EMPTY (fill == 0). A
 * FULL brick costs O(levels) the first time a colour is seen, O(1) after; EMPTY costs O(1). */
DACVOX_API dacvox_status dacvox_dag_builder_add_uniform(dacvox_dag_builder *builder, int32_t x0, int32_t y0,
                                                        int32_t z0, uint8_t fill, dacvox_error *err);

/* A brick given as a DAG built on its own: the merge step of a reduction over bricks. Workers
 * (threads, processes, Dask or Ray tasks) build the DAGs of disjoint bricks independently, each
 * with a builder whose extent is its brick (or the part of the brick inside this extent); this
 * call hash-conses one into the shared tables in O(its nodes). brick must have its origin at
 * (x0, y0, z0), this builder's leaf side and mode, and its voxels inside the brick and the
 * extent, else DACVOX_ERROR_INVALID_ARGUMENT. An empty brick DAG adds nothing. brick is only
 * read, during the call; the result is the same as adding the brick's cells. */
DACVOX_API dacvox_status dacvox_dag_builder_add_dag(dacvox_dag_builder *builder, int32_t x0, int32_t y0, int32_t z0,
                                                    const dacvox_dag *brick, dacvox_error *err);

/* Reduces the bricks into the DAG and numbers it canonically. A non-empty brick added twice is
 * DACVOX_ERROR_INVALID_ARGUMENT (found here). After finish, successful or not, the builder only
 * accepts dacvox_dag_builder_destroy. */
DACVOX_API dacvox_status dacvox_dag_builder_finish(dacvox_dag_builder *builder, dacvox_dag **dag,
                                                   dacvox_error *err);

/* Frees the builder and everything it still holds. NULL is a no-op. */
DACVOX_API void dacvox_dag_builder_destroy(dacvox_dag_builder *builder);

/* One call: calls fn once for every brick of the extent (in z, y, x order of their corners)
 * and adds what it answers. fn's DACVOX_BRICK_DENSE must fill all brick_side^3 cells; FULL with
 * fill 0 counts as EMPTY. A status other than DACVOX_OK from fn stops the build with it. After
 * each brick options->progress (if any) may cancel. An extent of more than DACVOX_BUILD_MAX_BRICKS
 * bricks is DACVOX_ERROR_LIMIT (pick a larger brick side). */
DACVOX_API dacvox_status dacvox_dag_build_bricks(const int32_t extent_min[3], const int32_t extent_max[3],
                                                 uint32_t brick_side, dacvox_brick_fn fn, void *user,
                                                 const dacvox_build_options *options, dacvox_dag **dag,
                                                 dacvox_error *err);

/* Frees a DAG. NULL is a no-op. */
DACVOX_API void dacvox_dag_destroy(dacvox_dag *dag);

/* ---- read-only queries (dag must not be NULL) ---- */
DACVOX_API uint32_t dacvox_dag_levels(const dacvox_dag *dag);       /* L: root side 2^L; 0 when empty */
DACVOX_API uint32_t dacvox_dag_inner_levels(const dacvox_dag *dag); /* L - log2(leaf side); 0 when empty */
DACVOX_API void dacvox_dag_origin(const dacvox_dag *dag, int32_t origin[3]);
/* Inclusive bounding box of the voxels; returns 0 (and leaves min/max untouched) when empty. */
DACVOX_API int dacvox_dag_bbox(const dacvox_dag *dag, int32_t min[3], int32_t max[3]);
DACVOX_API uint64_t dacvox_dag_voxel_count(const dacvox_dag *dag);
DACVOX_API uint32_t dacvox_dag_leaf_side(const dacvox_dag *dag);
DACVOX_API int dacvox_dag_geometry_only(const dacvox_dag *dag);
/* Unique nodes of inner level k (0 = root level); 0 when k >= dacvox_dag_inner_levels. */
DACVOX_API uint32_t dacvox_dag_level_nodes(const dacvox_dag *dag, uint32_t level);
DACVOX_API uint32_t dacvox_dag_leaf_count(const dacvox_dag *dag);
/* Bytes the DAG holds now, and the most its build held at once (what max_memory bounds). */
DACVOX_API uint64_t dacvox_dag_memory_bytes(const dacvox_dag *dag);
DACVOX_API uint64_t dacvox_dag_build_peak_bytes(const dacvox_dag *dag);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_BUILD_H */
