/* MENGER: the Menger sponge of level n, side N = 3^n. Cell (x, y, z) of [0, N)^3 is empty iff
 * at some base-3 digit position at least two of its coordinates have digit 1. With m(v) the
 * mask of the digit positions where v has a 1, that is
 *     (m(x) & m(y)) | (m(y) & m(z)) | (m(z) & m(x)) != 0,
 * so a row along x with fixed (y, z) is empty when m(y) & m(z) != 0, and otherwise keeps
 * the cells whose m(x) misses m(y) | m(z): one AND per cell once m() is tabulated.
 * Colour: nine bands by height (the top two digits of z). */
#include "gen.h"

#define MENGER_BANDS 9

static uint32_t menger_side(const dacvox_generator *g)
{
    uint32_t n = 1, k;
    for (k = 0; k < g->level; k++) n *= 3;
    return n;
}

/* Digit-1 mask of v in [0, 3^level). */
static uint16_t digit_ones(uint32_t v, uint32_t level)
{
    uint16_t m = 0;
    uint32_t k;
    for (k = 0; k < level; k++, v /= 3)
        if (v % 3 == 1) m = (uint16_t)(m | (1u << k));
    return m;
}

static uint8_t band_colour(uint32_t z, uint32_t side)
{
    return (uint8_t)(1 + (uint64_t)z * MENGER_BANDS / side);
}

void dv_gen_menger_palette(dacvox_rgba palette[256])
{
    /* sandstone, dark at the base to pale at the top */
    static const uint8_t bands[MENGER_BANDS][3] = {{92, 46, 38},    {140, 70, 48},   {176, 98, 60},
                                                   {200, 130, 78},  {216, 160, 100}, {226, 184, 126},
                                                   {234, 204, 152}, {240, 220, 180}, {246, 236, 210}};
    int k;
    dv_gen_grey_palette(palette);
    for (k = 0; k < MENGER_BANDS; k++) {
        palette[1 + k].r = bands[k][0];
        palette[1 + k].g = bands[k][1];
        palette[1 + k].b = bands[k][2];
        palette[1 + k].a = 255;
    }
}

/* Mask of the digit positions where every v in [lo, hi] has a 1: digit k is constant over
 * the range iff the range lies in one block of 3^k. */
static uint16_t common_ones(uint32_t lo, uint32_t hi, uint32_t level)
{
    uint16_t m = 0;
    uint32_t k, p = 1;
    for (k = 0; k < level; k++, p *= 3)
        if (lo / p == hi / p && (lo / p) % 3 == 1) m = (uint16_t)(m | (1u << k));
    return m;
}

void dv_gen_menger_brick(const dacvox_generator *g, const dv_gen_brick *b, dv_gen_brick_result *r)
{
    uint32_t n = menger_side(g), side = b->side, i, j, k;
    uint16_t mx[DV_GEN_MAX_BRICK], my[DV_GEN_MAX_BRICK];
    uint32_t xa, xb, ya, yb, za, zb; /* the brick's cells inside the sponge, brick-local, half-open */
    int64_t lo[3], hi[3];
    uint16_t cx, cy, cz;
    size_t row_len = side, slice = (size_t)side * side;

    /* generate.c only passes bricks that meet [0, n)^3 */
    lo[0] = b->x0 < 0 ? 0 : b->x0;
    lo[1] = b->y0 < 0 ? 0 : b->y0;
    lo[2] = b->z0 < 0 ? 0 : b->z0;
    hi[0] = b->x0 + side > n ? n : b->x0 + side;
    hi[1] = b->y0 + side > n ? n : b->y0 + side;
    hi[2] = b->z0 + side > n ? n : b->z0 + side;
    cx = common_ones((uint32_t)lo[0], (uint32_t)hi[0] - 1, g->level);
    cy = common_ones((uint32_t)lo[1], (uint32_t)hi[1] - 1, g->level);
    cz = common_ones((uint32_t)lo[2], (uint32_t)hi[2] - 1, g->level);
    if ((cx & cy) | (cy & cz) | (cz & cx)) { /* inside one hole of the sponge */
        r->kind = DACVOX_BRICK_EMPTY;
        return;
    }
    xa = (uint32_t)(lo[0] - b->x0);
    xb = (uint32_t)(hi[0] - b->x0);
    ya = (uint32_t)(lo[1] - b->y0);
    yb = (uint32_t)(hi[1] - b->y0);
    za = (uint32_t)(lo[2] - b->z0);
    zb = (uint32_t)(hi[2] - b->z0);
    for (i = xa; i < xb; i++) mx[i] = digit_ones((uint32_t)(b->x0 + i), g->level);
    for (j = ya; j < yb; j++) my[j] = digit_ones((uint32_t)(b->y0 + j), g->level);

    memset(b->cells, 0, slice * za);
    for (k = za; k < zb; k++) {
        uint32_t z = (uint32_t)(b->z0 + k);
        uint16_t mz = digit_ones(z, g->level);
        uint8_t c = band_colour(z, n);
        uint8_t *s = b->cells + slice * k;
        memset(s, 0, row_len * ya);
        for (j = ya; j < yb; j++) {
            uint8_t *row = s + row_len * j;
            uint16_t yz_or = (uint16_t)(my[j] | mz);
            if (my[j] & mz) {
                memset(row, 0, row_len);
                continue;
            }
            memset(row, 0, xa);
            for (i = xa; i < xb; i++) row[i] = (mx[i] & yz_or) ? 0 : c;
            memset(row + xb, 0, side - xb);
        }
        memset(s + row_len * yb, 0, row_len * (side - yb));
    }
    memset(b->cells + slice * zb, 0, slice * (side - zb));
    r->kind = DACVOX_BRICK_DENSE;
}

dacvox_status dv_gen_menger_voxels(const dacvox_generator *g, dv_gen_sink *sink)
{
    uint32_t n = menger_side(g), x, y, z;
    uint16_t *mz = (uint16_t *)dv_alloc_array(g->allocator, n, sizeof *mz);
    uint8_t *colour = (uint8_t *)dv_alloc(g->allocator, n);
    if (!mz || !colour) {
        dv_free(g->allocator, mz);
        dv_free(g->allocator, colour);
        return DACVOX_ERROR_OUT_OF_MEMORY;
    }
    for (z = 0; z < n; z++) {
        mz[z] = digit_ones(z, g->level);
        colour[z] = band_colour(z, n);
    }
    for (x = 0; x < n; x++) {
        uint16_t mx = mz[x];
        for (y = 0; y < n; y++) {
            uint16_t my = mz[y], xy_or = (uint16_t)(mx | my);
            if (mx & my) continue;
            for (z = 0; z < n; z++)
                if (!(mz[z] & xy_or) && !dv_gen_emit(sink, (int32_t)x, (int32_t)y, (int32_t)z, colour[z])) goto done;
        }
    }
done:
    dv_free(g->allocator, mz);
    dv_free(g->allocator, colour);
    return DACVOX_OK;
}
