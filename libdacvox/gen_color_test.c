/* COLOR_TEST: every palette index once, plus axis markers, in an 18^3 box.
 *   - a 16 x 16 plate at z = 0: index c at (2 + (c-1) % 16, 2 + (c-1) / 16, 0), so a
 *     rendering from above reads the palette row by row (the cell for 256 stays empty);
 *   - the origin (0, 0, 0) in white (index 252), the x axis (1..17, 0, 0) in red (253), the y
 *     axis (0, 1..17, 0) in green (254), the z axis (0, 0, 1..17) in blue (255).
 * The palette: indices 1..240 are 16 hues (by x on the plate) in 15 rows going from dark
 * through saturated to pastel; 241..251 a grey ramp; 252..255 white, red, green, blue. */
#include "gen.h"

#define CT_SIDE 18
#define CT_PLATE 2 /* plate offset from the axes */
#define CT_WHITE 252
#define CT_RED 253
#define CT_GREEN 254
#define CT_BLUE 255

static uint8_t colour_at(int64_t x, int64_t y, int64_t z)
{
    if (x < 0 || y < 0 || z < 0 || x >= CT_SIDE || y >= CT_SIDE || z >= CT_SIDE) return 0;
    if (x == 0 && y == 0) return z == 0 ? CT_WHITE : CT_BLUE;
    if (z != 0) return 0;
    if (y == 0) return CT_RED;
    if (x == 0) return CT_GREEN;
    if (x >= CT_PLATE && y >= CT_PLATE) {
        int64_t c = 1 + (x - CT_PLATE) + 16 * (y - CT_PLATE);
        if (c <= 255) return (uint8_t)c;
    }
    return 0;
}

/* HSV with hue in 0..1535 (six sextants of 256), saturation and value in 0..255. */
static dacvox_rgba hsv(unsigned hue, unsigned sat, unsigned val)
{
    unsigned f = hue & 255, p = val * (255 - sat) / 255, q = val * (255 - sat * f / 255) / 255,
             t = val * (255 - sat * (255 - f) / 255) / 255;
    unsigned r, g, b;
    dacvox_rgba c;
    switch (hue >> 8) {
    case 0: r = val; g = t; b = p; break;
    case 1: r = q; g = val; b = p; break;
    case 2: r = p; g = val; b = t; break;
    case 3: r = p; g = q; b = val; break;
    case 4: r = t; g = p; b = val; break;
    default: r = val; g = p; b = q; break;
    }
    c.r = (uint8_t)r;
    c.g = (uint8_t)g;
    c.b = (uint8_t)b;
    c.a = 255;
    return c;
}

void dv_gen_color_test_palette(dacvox_rgba palette[256])
{
    unsigned row, col, k;
    dv_gen_grey_palette(palette);
    for (row = 0; row < 15; row++)
        for (col = 0; col < 16; col++) {
            /* rows 0..7: value 80..255 at full saturation; rows 8..14: saturation 224..56 */
            unsigned val = row < 8 ? 80 + row * 25 : 255, sat = row < 8 ? 255 : 224 - (row - 8) * 28;
            palette[1 + col + 16 * row] = hsv(col * 96, sat, val);
        }
    for (k = 0; k < 11; k++) {
        uint8_t v = (uint8_t)(20 + k * 21);
        palette[241 + k].r = palette[241 + k].g = palette[241 + k].b = v;
        palette[241 + k].a = 255;
    }
    palette[CT_WHITE].r = palette[CT_WHITE].g = palette[CT_WHITE].b = 255;
    palette[CT_RED].r = 230, palette[CT_RED].g = 30, palette[CT_RED].b = 30;
    palette[CT_GREEN].r = 30, palette[CT_GREEN].g = 200, palette[CT_GREEN].b = 40;
    palette[CT_BLUE].r = 40, palette[CT_BLUE].g = 70, palette[CT_BLUE].b = 235;
    for (k = CT_WHITE; k <= CT_BLUE; k++) palette[k].a = 255;
}

void dv_gen_color_test_brick(const dv_gen_brick *b, dv_gen_brick_result *r)
{
    uint32_t i, j, k, side = b->side;
    uint8_t *cell = b->cells;
    for (k = 0; k < side; k++)
        for (j = 0; j < side; j++)
            for (i = 0; i < side; i++) *cell++ = colour_at(b->x0 + i, b->y0 + j, b->z0 + k);
    r->kind = DACVOX_BRICK_DENSE;
}

void dv_gen_color_test_voxels(dv_gen_sink *sink)
{
    int32_t x, y, z;
    for (x = 0; x < CT_SIDE; x++)
        for (y = 0; y < CT_SIDE; y++)
            for (z = 0; z < CT_SIDE; z++) {
                uint8_t c = colour_at(x, y, z);
                if (c && !dv_gen_emit(sink, x, y, z, c)) return;
            }
}
