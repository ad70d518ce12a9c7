/* SPHERE and SHELL of diameter s. Work in doubled units so everything is an integer: the
 * centre is at s, cell v's centre at 2v + 1, and a cell is in the ball when
 *     (2x+1-s)^2 + (2y+1-s)^2 + (2z+1-s)^2 <= s^2.
 * SHELL keeps the ball's cells outside the concentric ball of diameter s - 4 (two cells of
 * thickness; no hole when s <= 4). A row along one axis is therefore one span (SPHERE) or a
 * span minus an inner span (SHELL), found with an exact integer square root.
 * Colour: eight bands by height. */
#include "gen.h"

#include <math.h>

#define BALL_BANDS 8

typedef struct ball {
    int64_t s;       /* diameter */
    int64_t outer2;  /* s^2 */
    int64_t inner2;  /* (s - 4)^2, or -1 for no hole */
} ball;

static void ball_init(const dacvox_generator *g, ball *b)
{
    b->s = g->size;
    b->outer2 = b->s * b->s;
    b->inner2 = (g->kind == DACVOX_GEN_SHELL && b->s > 4) ? (b->s - 4) * (b->s - 4) : -1;
}

/* floor(sqrt(v)) for 0 <= v < 2^53, exact. */
static int64_t isqrt(int64_t v)
{
    int64_t r = (int64_t)sqrt((double)v);
    while (r > 0 && r * r > v) r--;
    while ((r + 1) * (r + 1) <= v) r++;
    return r;
}

static int64_t doubled_offset(const ball *b, int64_t v) { return 2 * v + 1 - b->s; }

/* Cells v with |2v+1-s| <= r: [*lo, *hi], empty when r < 0. */
static void span_within(const ball *b, int64_t r, int64_t *lo, int64_t *hi)
{
    if (r < 0) {
        *lo = 1;
        *hi = 0;
        return;
    }
    *lo = (b->s - 1 - r + 1) / 2; /* ceil((s-1-r)/2); s-1-r >= -1 */
    *hi = (b->s - 1 + r) / 2;
}

/* The ball's cells of the row through (., u, w) along the remaining axis: [*lo, *hi] minus
 * the inner span [*in_lo, *in_hi] (empty when in_lo > in_hi). */
static void row_spans(const ball *b, int64_t du, int64_t dw, int64_t *lo, int64_t *hi, int64_t *in_lo, int64_t *in_hi)
{
    int64_t d2 = du * du + dw * dw, rest;
    rest = b->outer2 - d2;
    span_within(b, rest < 0 ? -1 : isqrt(rest), lo, hi);
    rest = b->inner2 - d2;
    span_within(b, rest < 0 ? -1 : isqrt(rest), in_lo, in_hi);
}

static uint8_t band_colour(const ball *b, int64_t z) { return (uint8_t)(1 + z * BALL_BANDS / b->s); }

void dv_gen_ball_palette(const dacvox_generator *g, dacvox_rgba palette[256])
{
    /* SPHERE: teal to plum through sand and coral; SHELL: night blue to ice */
    static const uint8_t sphere[BALL_BANDS][3] = {{38, 70, 83},   {42, 157, 143}, {138, 177, 125}, {233, 196, 106},
                                                  {244, 162, 97}, {231, 111, 81}, {190, 75, 90},   {120, 60, 100}};
    static const uint8_t shell[BALL_BANDS][3] = {{21, 30, 63},    {37, 53, 109},   {58, 80, 155},   {86, 113, 196},
                                                 {124, 150, 222}, {166, 188, 238}, {205, 219, 247}, {235, 241, 252}};
    const uint8_t(*bands)[3] = g->kind == DACVOX_GEN_SHELL ? shell : sphere;
    int k;
    dv_gen_grey_palette(palette);
    for (k = 0; k < BALL_BANDS; k++) {
        palette[1 + k].r = bands[k][0];
        palette[1 + k].g = bands[k][1];
        palette[1 + k].b = bands[k][2];
        palette[1 + k].a = 255;
    }
}

static int64_t abs64(int64_t v) { return v < 0 ? -v : v; }

/* Smallest and largest |2v+1-s| over v in [lo, hi]. */
static void offset_range(const ball *b, int64_t lo, int64_t hi, int64_t *near, int64_t *far)
{
    int64_t c = (b->s - 1) / 2, c0, c1, a, d;
    c0 = c < lo ? lo : (c > hi ? hi : c);
    c1 = c + 1 < lo ? lo : (c + 1 > hi ? hi : c + 1);
    a = abs64(doubled_offset(b, c0));
    d = abs64(doubled_offset(b, c1));
    *near = a < d ? a : d;
    a = abs64(doubled_offset(b, lo));
    d = abs64(doubled_offset(b, hi));
    *far = a > d ? a : d;
}

void dv_gen_ball_brick(const dacvox_generator *g, const dv_gen_brick *br, dv_gen_brick_result *r)
{
    ball b;
    int64_t org[3], lo[3], hi[3], near2 = 0, far2 = 0;
    uint32_t side = br->side, j, k;
    size_t slice = (size_t)side * side;
    int k3, clipped = 0;

    ball_init(g, &b);
    org[0] = br->x0;
    org[1] = br->y0;
    org[2] = br->z0;
    for (k3 = 0; k3 < 3; k3++) { /* generate.c only passes bricks that meet [0, s)^3 */
        int64_t nr, fr;
        lo[k3] = org[k3] < 0 ? 0 : org[k3];
        hi[k3] = org[k3] + side > b.s ? b.s - 1 : org[k3] + side - 1;
        clipped |= lo[k3] != org[k3] || hi[k3] != org[k3] + side - 1;
        offset_range(&b, lo[k3], hi[k3], &nr, &fr);
        near2 += nr * nr;
        far2 += fr * fr;
    }
    if (near2 > b.outer2 || far2 <= b.inner2) {
        r->kind = DACVOX_BRICK_EMPTY;
        return;
    }
    if (!clipped && far2 <= b.outer2 && near2 > b.inner2 && band_colour(&b, lo[2]) == band_colour(&b, hi[2])) {
        r->kind = DACVOX_BRICK_FULL;
        r->fill = band_colour(&b, lo[2]);
        return;
    }
    memset(br->cells, 0, slice * side);
    for (k = (uint32_t)(lo[2] - org[2]); k <= (uint32_t)(hi[2] - org[2]); k++) {
        int64_t z = org[2] + k, dz = doubled_offset(&b, z);
        uint8_t c = band_colour(&b, z);
        for (j = (uint32_t)(lo[1] - org[1]); j <= (uint32_t)(hi[1] - org[1]); j++) {
            uint8_t *row = br->cells + slice * k + (size_t)side * j;
            int64_t xlo, xhi, ilo, ihi, a, e;
            row_spans(&b, doubled_offset(&b, org[1] + j), dz, &xlo, &xhi, &ilo, &ihi);
            /* brick-local, clipped: [a, e] */
            a = (xlo > lo[0] ? xlo : lo[0]) - org[0];
            e = (xhi < hi[0] ? xhi : hi[0]) - org[0];
            if (a > e) continue;
            memset(row + a, c, (size_t)(e - a + 1));
            if (ilo <= ihi) {
                int64_t ia = (ilo > lo[0] ? ilo : lo[0]) - org[0], ie = (ihi < hi[0] ? ihi : hi[0]) - org[0];
                if (ia <= ie) memset(row + ia, 0, (size_t)(ie - ia + 1));
            }
        }
    }
    r->kind = DACVOX_BRICK_DENSE;
}

void dv_gen_ball_voxels(const dacvox_generator *g, dv_gen_sink *sink)
{
    ball b;
    int64_t x, y, z;
    ball_init(g, &b);
    for (x = 0; x < b.s; x++)
        for (y = 0; y < b.s; y++) {
            int64_t zlo, zhi, ilo, ihi;
            row_spans(&b, doubled_offset(&b, x), doubled_offset(&b, y), &zlo, &zhi, &ilo, &ihi);
            for (z = zlo; z <= zhi; z++) {
                if (z == ilo && ilo <= ihi) {
                    z = ihi;
                    continue;
                }
                if (!dv_gen_emit(sink, (int32_t)x, (int32_t)y, (int32_t)z, band_colour(&b, z))) return;
            }
        }
}
