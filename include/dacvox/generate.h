/*
 * Built-in scene generators, so demos, tests and benchmarks need no external files.
 * Every scene has its minimum corner at (0, 0, 0), MagicaVoxel axes (z up), and is a pure
 * function of (kind, size or level, seed), computed in integer arithmetic: the same arguments
 * give the same voxels on every platform.
 *
 *   MENGER      Menger sponge of level n (0..12), side 3^n: a cell is empty iff at some base-3
 *               digit position at least two of its coordinates have digit 1. 20^n voxels.
 *               Nine height bands of sandstone (indices 1..9, band = 9z / 3^n).
 *   TERRAIN     size x size height field (size 1..65536) of seeded value-noise fBm, heights in
 *               1..H with H = size/4 (1 below size 8). Exposed crust only: each column from its
 *               top cell down to the lowest of its 4 neighbours' heights (at least one cell;
 *               outside the map counts as 0, so the border is a full wall); water over ground
 *               below sea level 0.3 H (its surface cell, and the whole column on the border).
 *               Indices: 1 deep / 2 shallow water, 3 sand, 4 wet sand, 5 / 6 low / high grass,
 *               7 dirt, 8 / 9 rock strata, 10 snow. Terrain 2048 has about 9 M voxels.
 *   SPHERE      solid ball of diameter size (1..65536): the cells whose centre c satisfies
 *               |c - (size/2, size/2, size/2)| <= size/2. Eight height bands (1..8, 8z / size).
 *   SHELL       the SPHERE's cells outside the concentric ball of diameter size - 4 (two cells
 *               thick; solid for size <= 4). Same bands, its own colours.
 *   COLOR_TEST  an 18^3 box: a 16 x 16 plate at z = 0 holding every index 1..255 once (index c
 *               at (2 + (c-1) % 16, 2 + (c-1) / 16, 0)), the origin in white (252) and axis
 *               markers of length 17 along x in red (253), y in green (254), z in blue (255).
 *               size, level and seed are ignored.
 * Palette entries a kind does not use are a grey ramp (entry k = (k, k, k)).
 *
 * Scenes are produced two ways: as a whole voxel stream (bounded by max_voxels), or brick by
 * brick through dacvox_generate_brick (a dacvox_brick_fn), which is how multi-billion-voxel
 * scenes (menger 7: 1.28 G voxels, sphere 2048: 4.5 G) are built in bounded memory.
 */
#ifndef DACVOX_GENERATE_H
#define DACVOX_GENERATE_H

#include "dacvox/base.h"
#include "dacvox/vox.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dacvox_generator_kind {
    DACVOX_GEN_MENGER = 0,
    DACVOX_GEN_TERRAIN = 1,
    DACVOX_GEN_SPHERE = 2,
    DACVOX_GEN_SHELL = 3,
    DACVOX_GEN_COLOR_TEST = 4
} dacvox_generator_kind;

typedef struct dacvox_generator {
    size_t struct_size;                 /* sizeof(dacvox_generator) */
    dacvox_generator_kind kind;
    uint32_t size;                      /* side for TERRAIN/SPHERE/SHELL (1..65536) */
    uint32_t level;                     /* MENGER level (0..12) */
    uint64_t seed;                      /* TERRAIN: any value; a different seed, a different map */
    const dacvox_allocator *allocator;  /* NULL: malloc/free; must be thread-safe if bricks are
                                           generated from several threads */
    uint64_t max_voxels;                /* limit for dacvox_generate_voxels (> 0), default 1<<28 */
} dacvox_generator;

/* Sets defaults for kind: size 64, level 3, seed 1, max_voxels 1<<28. */
DACVOX_API void dacvox_generator_defaults(dacvox_generator *gen, dacvox_generator_kind kind);

/* Parses "menger", "terrain", "sphere", "shell", "color" / "colortest" / "color_test";
 * DACVOX_ERROR_INVALID_ARGUMENT for anything else. */
DACVOX_API dacvox_status dacvox_generator_kind_from_name(const char *name, dacvox_generator_kind *kind);
/* "menger", "terrain", "sphere", "shell", "color"; "unknown" for other values. */
DACVOX_API const char *dacvox_generator_kind_name(dacvox_generator_kind kind);

/* Inclusive bounds of the cells the scene may occupy (the scene's extent): min is (0, 0, 0);
 * max is (3^n - 1)^3, (size - 1, size - 1, H - 1), (size - 1)^3 or 17^3. Every kind but
 * TERRAIN reaches max on every axis; a terrain's highest cell may lie below H - 1. */
DACVOX_API dacvox_status dacvox_generator_bounds(const dacvox_generator *gen, int32_t min[3], int32_t max[3],
                                                 dacvox_error *err);

/* The palette the generated scene uses (256 entries, entry c = colour of index c). */
DACVOX_API dacvox_status dacvox_generator_palette(const dacvox_generator *gen, dacvox_rgba palette[256],
                                                  dacvox_error *err);

/* A dacvox_brick_fn: user is a const dacvox_generator*. side is a power of two from 1 to
 * DACVOX_BUILD_MAX_BRICK_SIDE (1024, what the builder accepts), the
 * brick may lie anywhere (cells outside the scene are empty) and cells must hold side^3
 * bytes. The classification is exact: EMPTY iff the brick holds no voxel, FULL iff every cell
 * holds *fill (proved without filling where cheap: balls' bricks wholly inside or outside,
 * terrain bricks above the surface or below the crust, sponge bricks inside one hole; else
 * from the filled cells); after EMPTY or FULL, cells holds nothing meaningful.
 * DACVOX_ERROR_INVALID_ARGUMENT for a bad generator, side or NULL pointer;
 * DACVOX_ERROR_OUT_OF_MEMORY when a TERRAIN brick's scratch (about 5 (side + 2)^2 bytes)
 * cannot be allocated. Reads gen only: bricks may be generated from several threads at once. */
DACVOX_API dacvox_status dacvox_generate_brick(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side,
                                               uint8_t *cells, dacvox_brick_kind *kind, uint8_t *fill);

/* The whole scene as a voxel stream of distinct cells sorted by (x, y, z) (x slowest, as the
 * reader's), allocated with gen->allocator (free with dacvox_free). Generates twice, counting
 * then filling, so the array is allocated once at its exact size. Fails with
 * DACVOX_ERROR_LIMIT as soon as more than gen->max_voxels voxels are counted. */
DACVOX_API dacvox_status dacvox_generate_voxels(const dacvox_generator *gen, dacvox_voxel **voxels,
                                                uint64_t *count, dacvox_error *err);

/* The scene as a dacvox_scene (voxels and palette; no models): dacvox_generate_voxels then
 * dacvox_scene_from_voxels, so it briefly needs twice the stream's memory. */
DACVOX_API dacvox_status dacvox_generate_scene(const dacvox_generator *gen, dacvox_scene **scene,
                                               dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_GENERATE_H */
