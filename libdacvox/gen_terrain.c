/* TERRAIN: a size x size height field of seeded value-noise fBm, in integer arithmetic only so
 * that every platform gives the same heights.
 *   - Octave o (o = 0..K-1) has period P = 2^(L-o) (P from the largest power of two <= size/2
 *     down to 2) and weight 2^(K-1-o); its lattice values are 16-bit hashes of (seed, o, i, j);
 *     between lattice points it is interpolated bilinearly with the weight 3t^2 - 2t^3 in 16.16
 *     fixed point.
 *   - The normalised sum n (0..65535) is stretched around its middle and squared (flat lowlands,
 *     steep peaks) into a height h in 1..H, H = max(1, size/4).
 *   - Exposed crust only: a column keeps the ground cells from z = h - 1 down to the lowest of
 *     its four neighbours' heights (cells z < that are hidden on every side), at least one
 *     cell; outside the map counts as height 0, so the map's border is a full wall.
 *   - Water over ground below the sea level: the surface cell z = sea - 1, and the whole
 *     column down to the ground on the map's border.
 * Colours: deep / shallow water by depth, wet sand under water, sand on the shore, grass on
 * the top cell and dirt under it, rock in two-tone strata higher up, snow on the highest tops. */
#include "gen.h"

enum {
    T_DEEP_WATER = 1,
    T_SHALLOW_WATER,
    T_SAND,
    T_WET_SAND,
    T_GRASS_LOW,
    T_GRASS_HIGH,
    T_DIRT,
    T_ROCK_LIGHT,
    T_ROCK_DARK,
    T_SNOW,
    T_COLOURS = T_SNOW
};

typedef struct terrain {
    int64_t size;
    uint32_t top;          /* H */
    uint32_t sea;          /* cells z < sea above the ground are water; 0 = no water */
    uint32_t shore;        /* ground tops below shore are sand */
    uint32_t high_grass;   /* grass tops at or above: darker grass */
    uint32_t rock;         /* tops at or above: rock */
    uint32_t snow;         /* tops at or above: snow on the top cell */
    uint32_t strata;       /* rock band thickness */
    uint32_t shallow;      /* water at most this deep is shallow */
    uint32_t octaves;      /* K */
    uint32_t log_period;   /* L */
    uint64_t seed;
} terrain;

static void terrain_init(const dacvox_generator *g, terrain *t)
{
    uint32_t p = 1, lp = 0, h;
    t->size = g->size;
    h = t->top = g->size >= 8 ? g->size / 4 : 1;
    t->seed = g->seed;
    while ((p << 1) <= g->size / 2) {
        p <<= 1;
        lp++;
    }
    t->log_period = lp < 1 ? 1 : lp;
    t->octaves = t->log_period;
    t->sea = h >= 8 ? h * 30 / 100 : 0;
    t->shore = t->sea + (h >= 40 ? h / 40 : 1);
    t->high_grass = h * 46 / 100;
    t->rock = h * 60 / 100;
    t->snow = h * 85 / 100;
    t->strata = h >= 32 ? h / 32 : 1;
    t->shallow = h >= 64 ? h / 64 : 1;
    if (h < 8) t->rock = t->snow = h + 1; /* tiny maps: grass only */
}

void dv_gen_terrain_palette(dacvox_rgba palette[256])
{
    static const uint8_t colours[T_COLOURS][3] = {
        {38, 84, 140},   /* deep water */
        {64, 140, 190},  /* shallow water */
        {222, 200, 140}, /* sand */
        {176, 158, 110}, /* wet sand */
        {112, 170, 70},  /* grass, low */
        {72, 130, 56},   /* grass, high */
        {122, 88, 58},   /* dirt */
        {146, 140, 132}, /* rock, light band */
        {104, 100, 98},  /* rock, dark band */
        {240, 244, 248}  /* snow */
    };
    int k;
    dv_gen_grey_palette(palette);
    for (k = 0; k < T_COLOURS; k++) {
        palette[1 + k].r = colours[k][0];
        palette[1 + k].g = colours[k][1];
        palette[1 + k].b = colours[k][2];
        palette[1 + k].a = 255;
    }
}

/* ---- height field ---- */

static uint64_t mix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static uint32_t lattice_value(const terrain *t, uint32_t octave, int64_t i, int64_t j)
{
    uint64_t h = mix64(t->seed ^ mix64(octave));
    h = mix64(h ^ (uint64_t)i);
    h = mix64(h ^ ((uint64_t)j * 0xD6E8FEB86659FD93ull));
    return (uint32_t)(h >> 48);
}

/* 3t^2 - 2t^3 for t in [0, 1), 16.16 fixed point. */
static uint32_t fade(uint32_t t)
{
    uint64_t t2 = ((uint64_t)t * t) >> 16;
    return (uint32_t)((t2 * (3u * 65536u - 2u * t)) >> 16);
}

static uint32_t lerp16(uint32_t a, uint32_t b, uint32_t f) { return (a * (65536u - f) + b * f) >> 16; }

/* Scratch for heights_into over a w x h rectangle: the finest octave's lattice, then fades. */
static size_t scratch_words(uint32_t w, uint32_t h) { return ((size_t)w / 2 + 2) * ((size_t)h / 2 + 2) + w + h; }

/* Noise sum n (0..65535) to height 1..H. */
static uint32_t shape(const terrain *t, uint32_t n)
{
    int64_t u = 32768 + ((int64_t)n - 32768) * 9 / 4;
    uint64_t sq;
    if (u < 0) u = 0;
    if (u > 65535) u = 65535;
    sq = (uint64_t)u * (uint64_t)u; /* < 2^32 */
    return 1 + (uint32_t)(sq * (t->top - 1) / (65535ull * 65535ull));
}

static void heights_into(const terrain *t, int64_t x0, int64_t y0, uint32_t w, uint32_t h, uint32_t *out,
                         uint32_t *scratch)
{
    int64_t cx0 = x0 < 0 ? 0 : x0, cy0 = y0 < 0 ? 0 : y0;
    int64_t cx1 = x0 + w > t->size ? t->size : x0 + w, cy1 = y0 + h > t->size ? t->size : y0 + h;
    uint32_t cw, ch, o, i, j;
    uint32_t norm = (1u << t->octaves) - 1;

    memset(out, 0, (size_t)w * h * sizeof *out);
    if (cx0 >= cx1 || cy0 >= cy1) return;
    cw = (uint32_t)(cx1 - cx0);
    ch = (uint32_t)(cy1 - cy0);
    for (o = 0; o < t->octaves; o++) {
        uint32_t lp = t->log_period - o, mask = (1u << lp) - 1, shift = t->octaves - 1 - o;
        int64_t i0 = cx0 >> lp, j0 = cy0 >> lp;
        uint32_t ni = (uint32_t)(((cx1 - 1) >> lp) - i0 + 2), nj = (uint32_t)(((cy1 - 1) >> lp) - j0 + 2);
        uint32_t *lattice = scratch, *fx = scratch + (size_t)ni * nj, *fy = fx + cw;
        for (j = 0; j < nj; j++)
            for (i = 0; i < ni; i++) lattice[(size_t)j * ni + i] = lattice_value(t, o, i0 + i, j0 + j);
        for (i = 0; i < cw; i++) fx[i] = fade((uint32_t)((cx0 + i) & mask) << (16 - lp));
        for (j = 0; j < ch; j++) fy[j] = fade((uint32_t)((cy0 + j) & mask) << (16 - lp));
        for (j = 0; j < ch; j++) {
            int64_t y = cy0 + j;
            const uint32_t *l0 = lattice + (size_t)((y >> lp) - j0) * ni, *l1 = l0 + ni;
            uint32_t *row = out + (size_t)(y - y0) * w + (size_t)(cx0 - x0);
            for (i = 0; i < cw; i++) {
                uint32_t ii = (uint32_t)(((cx0 + i) >> lp) - i0);
                uint32_t a = lerp16(l0[ii], l0[ii + 1], fx[i]), b = lerp16(l1[ii], l1[ii + 1], fx[i]);
                row[i] += lerp16(a, b, fy[j]) << shift;
            }
        }
    }
    for (j = 0; j < ch; j++) {
        uint32_t *row = out + (size_t)(cy0 + j - y0) * w + (size_t)(cx0 - x0);
        for (i = 0; i < cw; i++) row[i] = shape(t, row[i] / norm);
    }
}

dacvox_status dv_gen_terrain_heights(const dacvox_generator *g, int64_t x0, int64_t y0, uint32_t w, uint32_t h,
                                     uint32_t *heights)
{
    terrain t;
    uint32_t *scratch = (uint32_t *)dv_alloc_array(g->allocator, scratch_words(w, h), sizeof *scratch);
    if (!scratch) return DACVOX_ERROR_OUT_OF_MEMORY;
    terrain_init(g, &t);
    heights_into(&t, x0, y0, w, h, heights, scratch);
    dv_free(g->allocator, scratch);
    return DACVOX_OK;
}

/* ---- columns ---- */

/* What one column holds: ground [ground_lo, top], water [water_lo, sea - 1] (empty when
 * water_lo >= sea), nothing elsewhere. */
typedef struct column {
    uint32_t height, ground_lo, water_lo;
} column;

/* h: the column's height; n: its four neighbours' heights (0 outside the map). */
static column make_column(const terrain *t, uint32_t h, const uint32_t n[4])
{
    column c;
    uint32_t low = n[0], k;
    int border = 0;
    for (k = 0; k < 4; k++) {
        if (n[k] < low) low = n[k];
        border |= n[k] == 0;
    }
    c.height = h;
    c.ground_lo = low < h ? low : h - 1;
    c.water_lo = h >= t->sea ? t->sea : (border ? h : t->sea - 1);
    return c;
}

static uint8_t ground_colour(const terrain *t, uint32_t top, uint32_t z)
{
    if (top < t->shore) return top + 1 < t->sea ? T_WET_SAND : T_SAND;
    if (top >= t->rock) {
        if (z == top && top >= t->snow) return T_SNOW;
        return (z / t->strata) % 2 ? T_ROCK_DARK : T_ROCK_LIGHT;
    }
    if (z < top) return T_DIRT;
    return top >= t->high_grass ? T_GRASS_HIGH : T_GRASS_LOW;
}

static uint8_t water_colour(const terrain *t, uint32_t h) { return t->sea - h <= t->shallow ? T_SHALLOW_WATER : T_DEEP_WATER; }

/* ---- bricks ---- */

dacvox_status dv_gen_terrain_brick(const dacvox_generator *g, const dv_gen_brick *b, dv_gen_brick_result *r)
{
    terrain t;
    uint32_t side = b->side, w = side + 2, i, j;
    size_t slice = (size_t)side * side, words;
    uint32_t *heights, *scratch;
    int64_t zlo = INT64_MAX, zhi = INT64_MIN, bz1 = b->z0 + side;

    terrain_init(g, &t);
    if (b->z0 >= (int64_t)t.top) { /* above every height */
        r->kind = DACVOX_BRICK_EMPTY;
        return DACVOX_OK;
    }
    words = (size_t)w * w + scratch_words(w, w);
    heights = (uint32_t *)dv_alloc_array(g->allocator, words, sizeof *heights);
    if (!heights) return DACVOX_ERROR_OUT_OF_MEMORY;
    scratch = heights + (size_t)w * w;
    heights_into(&t, b->x0 - 1, b->y0 - 1, w, w, heights, scratch);

    /* Columns' extents first: most bricks above the ground or below the crust are empty. */
    for (j = 1; j <= side; j++)
        for (i = 1; i <= side; i++) {
            const uint32_t *hp = heights + (size_t)j * w + i;
            uint32_t n[4];
            column c;
            if (!*hp) continue;
            n[0] = hp[-1], n[1] = hp[1], n[2] = hp[-(ptrdiff_t)w], n[3] = hp[w];
            c = make_column(&t, *hp, n);
            if ((int64_t)c.ground_lo < zlo) zlo = c.ground_lo;
            if ((int64_t)(c.height > t.sea ? c.height : t.sea) - 1 > zhi) zhi = (c.height > t.sea ? c.height : t.sea) - 1;
        }
    if (zlo == INT64_MAX || zhi < b->z0 || zlo >= bz1) {
        dv_free(g->allocator, heights);
        r->kind = DACVOX_BRICK_EMPTY;
        return DACVOX_OK;
    }
    memset(b->cells, 0, slice * side);
    for (j = 1; j <= side; j++)
        for (i = 1; i <= side; i++) {
            const uint32_t *hp = heights + (size_t)j * w + i;
            uint8_t *cell = b->cells + (size_t)(j - 1) * side + (i - 1);
            uint32_t n[4];
            column c;
            int64_t z, lo, hi;
            if (!*hp) continue;
            n[0] = hp[-1], n[1] = hp[1], n[2] = hp[-(ptrdiff_t)w], n[3] = hp[w];
            c = make_column(&t, *hp, n);
            lo = c.ground_lo > b->z0 ? c.ground_lo : b->z0;
            hi = (int64_t)c.height - 1 < bz1 - 1 ? (int64_t)c.height - 1 : bz1 - 1;
            for (z = lo; z <= hi; z++)
                cell[slice * (size_t)(z - b->z0)] = ground_colour(&t, c.height - 1, (uint32_t)z);
            if (c.water_lo < t.sea) {
                uint8_t wc = water_colour(&t, c.height);
                lo = c.water_lo > b->z0 ? c.water_lo : b->z0;
                hi = (int64_t)t.sea - 1 < bz1 - 1 ? (int64_t)t.sea - 1 : bz1 - 1;
                for (z = lo; z <= hi; z++) cell[slice * (size_t)(z - b->z0)] = wc;
            }
        }
    dv_free(g->allocator, heights);
    r->kind = DACVOX_BRICK_DENSE;
    return DACVOX_OK;
}

/* ---- voxel stream: x slices, each with its two neighbour slices' heights ---- */

dacvox_status dv_gen_terrain_voxels(const dacvox_generator *g, dv_gen_sink *sink)
{
    terrain t;
    uint32_t s = g->size, x, y, *prev, *cur, *next, *scratch, *buf;
    size_t stride = (size_t)s + 2; /* slices carry a 0 on each end: outside the map */

    terrain_init(g, &t);
    buf = (uint32_t *)dv_alloc_array(g->allocator, 3 * stride + scratch_words(1, s), sizeof *buf);
    if (!buf) return DACVOX_ERROR_OUT_OF_MEMORY;
    prev = buf;
    cur = prev + stride;
    next = cur + stride;
    scratch = next + stride;
    memset(buf, 0, 3 * stride * sizeof *buf);
    heights_into(&t, 0, -1, 1, s + 2, cur, scratch);
    for (x = 0; x < s; x++) {
        uint32_t *tmp;
        heights_into(&t, (int64_t)x + 1, -1, 1, s + 2, next, scratch);
        for (y = 0; y < s; y++) {
            uint32_t n[4], z;
            column c;
            n[0] = prev[y + 1], n[1] = next[y + 1], n[2] = cur[y], n[3] = cur[y + 2];
            c = make_column(&t, cur[y + 1], n);
            for (z = c.ground_lo; z < c.height; z++)
                if (!dv_gen_emit(sink, (int32_t)x, (int32_t)y, (int32_t)z, ground_colour(&t, c.height - 1, z))) goto done;
            for (z = c.water_lo; z < t.sea; z++)
                if (!dv_gen_emit(sink, (int32_t)x, (int32_t)y, (int32_t)z, water_colour(&t, c.height))) goto done;
        }
        tmp = prev;
        prev = cur;
        cur = next;
        next = tmp;
    }
done:
    dv_free(g->allocator, buf);
    return DACVOX_OK;
}
