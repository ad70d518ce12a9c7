/*
 * Built-in scene generators, so demos, tests and benchmarks need no external files.
 * Every scene has its minimum corner at (0, 0, 0), MagicaVoxel axes (z up), and is a pure
 * function of (kind, size or level, seed): the same arguments give the same voxels.
 *
 *   MENGER      Menger sponge of level n, side 3^n (level 0 = one voxel).
 *   TERRAIN     size x size height field, heights below size/4, seeded noise; the exposed
 *               crust only (each column from its height down to its lowest 4-neighbour),
 *               coloured water / sand / grass / dirt / rock by height.
 *   SPHERE      solid ball of diameter size (cell centres inside), coloured by height band.
 *   SHELL       hollow sphere of diameter size, 2 cells thick.
 *   COLOR_TEST  small scene (16^3) using every palette index 1..255, plus axis markers.
 *
 * Scenes are produced two ways: as a whole voxel stream (bounded by max_voxels), or brick by
 * brick through dacvox_generate_brick (a dacvox_brick_fn), which is how multi-billion-voxel
 * scenes (menger 7, sphere 2048) are built in bounded memory.
 */
#ifndef DACVOX_GENERATE_H
#define DACVOX_GENERATE_H

#include "dacvox/dacvox.h"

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
    uint64_t seed;                      /* TERRAIN */
    const dacvox_allocator *allocator;
    uint64_t max_voxels;                /* limit for dacvox_generate_voxels, default 1<<28 */
} dacvox_generator;

/* Sets defaults for kind: size 64, level 3, seed 1. */
DACVOX_API void dacvox_generator_defaults(dacvox_generator *gen, dacvox_generator_kind kind);

/* Parses "menger", "terrain", "sphere", "shell", "color" / "colortest". */
DACVOX_API dacvox_status dacvox_generator_kind_from_name(const char *name, dacvox_generator_kind *kind);
DACVOX_API const char *dacvox_generator_kind_name(dacvox_generator_kind kind);

/* Inclusive bounds of the cells the scene may occupy (the scene's extent). */
DACVOX_API dacvox_status dacvox_generator_bounds(const dacvox_generator *gen, int32_t min[3], int32_t max[3],
                                                 dacvox_error *err);

/* The palette the generated scene uses (256 entries). */
DACVOX_API dacvox_status dacvox_generator_palette(const dacvox_generator *gen, dacvox_rgba palette[256],
                                                  dacvox_error *err);

/* A dacvox_brick_fn: user is a const dacvox_generator*. */
DACVOX_API dacvox_status dacvox_generate_brick(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side,
                                               uint8_t *cells, dacvox_brick_kind *kind, uint8_t *fill);

/* The whole scene as a voxel stream sorted by (x, y, z), allocated with gen->allocator
 * (free with dacvox_free). Fails with DACVOX_ERROR_LIMIT past gen->max_voxels. */
DACVOX_API dacvox_status dacvox_generate_voxels(const dacvox_generator *gen, dacvox_voxel **voxels,
                                                uint64_t *count, dacvox_error *err);

/* The scene as a dacvox_scene (voxels and palette; no models). */
DACVOX_API dacvox_status dacvox_generate_scene(const dacvox_generator *gen, dacvox_scene **scene,
                                               dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_GENERATE_H */
