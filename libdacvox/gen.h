/* Internal interface between generate.c (the public API: validation, dispatch, classification
 * of bricks, two-pass voxel streams) and the scene kinds, one file each: gen_menger.c,
 * gen_ball.c (SPHERE and SHELL), gen_terrain.c, gen_color_test.c.
 *
 * Every kind provides, for an already validated generator:
 *   - palette: all 256 entries;
 *   - brick:   fills a brick (any power-of-two side, any position, cells outside the scene are
 *              empty) or classifies it EMPTY / FULL when that is cheap to prove;
 *   - voxels:  emits the scene's voxels into a sink in (x, y, z) order, x slowest. */
#ifndef DACVOX_GEN_H
#define DACVOX_GEN_H

#include "util.h"

#include <string.h>

/* Voxel stream destination. With voxels == NULL it only counts. It stops (returns 0) at the
 * first voxel past limit, setting over. */
typedef struct dv_gen_sink {
    dacvox_voxel *voxels;
    uint64_t count;
    uint64_t limit;
    int over;
} dv_gen_sink;

static inline int dv_gen_emit(dv_gen_sink *s, int32_t x, int32_t y, int32_t z, uint8_t c)
{
    if (DV_UNLIKELY(s->count >= s->limit)) {
        s->over = 1;
        return 0;
    }
    if (s->voxels) {
        dacvox_voxel *v = &s->voxels[s->count];
        v->x = x;
        v->y = y;
        v->z = z;
        v->c = c;
        v->reserved[0] = v->reserved[1] = v->reserved[2] = 0;
    }
    s->count++;
    return 1;
}

/* Bricks of any side the builder accepts (dacvox/build.h). */
#define DV_GEN_MAX_BRICK DACVOX_BUILD_MAX_BRICK_SIDE

/* A brick request: side^3 cells from (x0, y0, z0), x fastest. 64-bit so that x0 + side
 * never overflows. */
typedef struct dv_gen_brick {
    int64_t x0, y0, z0;
    uint32_t side;
    uint8_t *cells;
} dv_gen_brick;

/* Outcome of a kind's brick function: DENSE (cells written) or a whole-brick class. */
typedef struct dv_gen_brick_result {
    dacvox_brick_kind kind;
    uint8_t fill; /* the colour of a FULL brick */
} dv_gen_brick_result;

/* Inclusive upper corner of the scene (the lower corner is (0, 0, 0)). */
void dv_gen_upper_corner(const dacvox_generator *g, int64_t max[3]);

/* Sets every palette entry to a grey ramp (entry 0 transparent), for kinds to overwrite
 * the entries they use. */
void dv_gen_grey_palette(dacvox_rgba palette[256]);

/* Per kind. Bricks of the MENGER, SPHERE and SHELL kinds need no memory; TERRAIN's allocate
 * with g->allocator (DACVOX_ERROR_OUT_OF_MEMORY on failure). */
void dv_gen_menger_palette(dacvox_rgba palette[256]);
void dv_gen_menger_brick(const dacvox_generator *g, const dv_gen_brick *b, dv_gen_brick_result *r);
dacvox_status dv_gen_menger_voxels(const dacvox_generator *g, dv_gen_sink *sink);

void dv_gen_ball_palette(const dacvox_generator *g, dacvox_rgba palette[256]);
void dv_gen_ball_brick(const dacvox_generator *g, const dv_gen_brick *b, dv_gen_brick_result *r);
void dv_gen_ball_voxels(const dacvox_generator *g, dv_gen_sink *sink);

void dv_gen_terrain_palette(dacvox_rgba palette[256]);
dacvox_status dv_gen_terrain_brick(const dacvox_generator *g, const dv_gen_brick *b, dv_gen_brick_result *r);
dacvox_status dv_gen_terrain_voxels(const dacvox_generator *g, dv_gen_sink *sink);

void dv_gen_color_test_palette(dacvox_rgba palette[256]);
void dv_gen_color_test_brick(const dv_gen_brick *b, dv_gen_brick_result *r);
void dv_gen_color_test_voxels(dv_gen_sink *sink);

/* Terrain height field, for tests and for the terrain kind: the heights (1..size/4) of the
 * columns [x0, x0 + w) x [y0, y0 + h), row-major (x fastest); columns outside the map are 0. */
dacvox_status dv_gen_terrain_heights(const dacvox_generator *g, int64_t x0, int64_t y0, uint32_t w, uint32_t h,
                                     uint32_t *heights);

#endif
