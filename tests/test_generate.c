/* Built-in scene generators: each voxel stream against an independent reference (recursive
 * subdivision for the sponge, a floating-point distance test for balls, the crust rule applied
 * to the height field for terrain), counts against closed forms, bricks against the stream,
 * determinism, limits and allocation failures. */
#include "gen.h"
#include "harness.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Dense occupancy grid over [0, n[0]) x [0, n[1]) x [0, n[2]), colour per cell. */
typedef struct grid {
    int32_t n[3];
    uint8_t *c;
} grid;

static void grid_init(grid *g, int32_t nx, int32_t ny, int32_t nz)
{
    g->n[0] = nx;
    g->n[1] = ny;
    g->n[2] = nz;
    g->c = (uint8_t *)calloc((size_t)nx * ny * nz, 1);
}

static uint8_t grid_at(const grid *g, int64_t x, int64_t y, int64_t z)
{
    if (x < 0 || y < 0 || z < 0 || x >= g->n[0] || y >= g->n[1] || z >= g->n[2]) return 0;
    return g->c[(size_t)x + (size_t)g->n[0] * ((size_t)y + (size_t)g->n[1] * (size_t)z)];
}

static void grid_set(grid *g, int64_t x, int64_t y, int64_t z, uint8_t c)
{
    g->c[(size_t)x + (size_t)g->n[0] * ((size_t)y + (size_t)g->n[1] * (size_t)z)] = c;
}

static int voxel_less(const dacvox_voxel *a, const dacvox_voxel *b)
{
    if (a->x != b->x) return a->x < b->x;
    if (a->y != b->y) return a->y < b->y;
    return a->z < b->z;
}

/* Generates gen's stream, checks order, bounds and reserved bytes, rasterises it into g. */
static uint64_t stream_to_grid(const dacvox_generator *gen, grid *g)
{
    dacvox_voxel *v = NULL;
    uint64_t n = 0, i;
    int32_t lo[3], hi[3];
    int32_t seen_lo[3] = {INT32_MAX, INT32_MAX, INT32_MAX};
    CHECK_STATUS(dacvox_generator_bounds(gen, lo, hi, NULL), DACVOX_OK);
    CHECK(lo[0] == 0 && lo[1] == 0 && lo[2] == 0);
    grid_init(g, hi[0] + 1, hi[1] + 1, hi[2] + 1);
    CHECK_STATUS(dacvox_generate_voxels(gen, &v, &n, NULL), DACVOX_OK);
    for (i = 0; i < n; i++) {
        const dacvox_voxel *p = &v[i];
        int k;
        CHECK(p->c != 0 && !p->reserved[0] && !p->reserved[1] && !p->reserved[2]);
        if (i) CHECK_MSG(voxel_less(&v[i - 1], p), "voxel %llu out of order", (unsigned long long)i);
        if (p->x < 0 || p->y < 0 || p->z < 0 || p->x > hi[0] || p->y > hi[1] || p->z > hi[2]) {
            CHECK_MSG(0, "voxel (%d %d %d) outside the bounds", p->x, p->y, p->z);
            continue;
        }
        for (k = 0; k < 3; k++) {
            int32_t c = k == 0 ? p->x : k == 1 ? p->y : p->z;
            if (c < seen_lo[k]) seen_lo[k] = c;
        }
        grid_set(g, p->x, p->y, p->z, p->c);
    }
    if (n) CHECK(seen_lo[0] == 0 && seen_lo[1] == 0 && seen_lo[2] == 0); /* min corner at the origin */
    dacvox_free(gen->allocator, v);
    return n;
}

/* ---- independent references ---- */

static void menger_reference(grid *g, int32_t x0, int32_t y0, int32_t z0, int32_t side)
{
    int32_t i, j, k, t = side / 3;
    if (side == 1) {
        grid_set(g, x0, y0, z0, 1);
        return;
    }
    for (k = 0; k < 3; k++)
        for (j = 0; j < 3; j++)
            for (i = 0; i < 3; i++)
                if ((i == 1) + (j == 1) + (k == 1) < 2) menger_reference(g, x0 + i * t, y0 + j * t, z0 + k * t, t);
}

static void test_menger(void)
{
    uint32_t level;
    uint64_t expect = 1;
    for (level = 0; level <= 4; level++, expect *= 20) {
        dacvox_generator gen;
        grid got, ref;
        int32_t n, x, y, z;
        dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
        gen.level = level;
        CHECK(stream_to_grid(&gen, &got) == expect);
        n = got.n[0];
        grid_init(&ref, n, n, n);
        menger_reference(&ref, 0, 0, 0, n);
        for (z = 0; z < n; z++)
            for (y = 0; y < n; y++)
                for (x = 0; x < n; x++) {
                    uint8_t c = grid_at(&got, x, y, z);
                    CHECK_MSG(!c == !grid_at(&ref, x, y, z), "menger %u cell (%d %d %d)", level, x, y, z);
                    if (c) CHECK(c == 1 + (int64_t)z * 9 / n); /* nine height bands */
                }
        free(got.c);
        free(ref.c);
    }
    /* levels 5 and 6 by count only (6 would be a 1 GB stream): 20^n */
    for (level = 5; level <= 6; level++, expect *= 20) {
        dacvox_generator gen;
        dv_gen_sink sink;
        memset(&sink, 0, sizeof sink);
        sink.limit = UINT64_MAX;
        dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
        gen.level = level;
        CHECK_STATUS(dv_gen_menger_voxels(&gen, &sink), DACVOX_OK);
        CHECK_MSG(sink.count == expect, "menger %u: %llu voxels", level, (unsigned long long)sink.count);
    }
}

/* Cell centre within the ball of diameter d centred like the scene of side s. */
static int in_ball(int32_t x, int32_t y, int32_t z, double s, double d)
{
    double dx = x + 0.5 - s / 2, dy = y + 0.5 - s / 2, dz = z + 0.5 - s / 2;
    return dx * dx + dy * dy + dz * dz <= d * d / 4;
}

static void test_balls(void)
{
    uint32_t size;
    uint64_t sphere_counts[48];
    for (size = 1; size < 48; size++) {
        int kind;
        for (kind = 0; kind < 2; kind++) {
            dacvox_generator gen;
            grid got;
            int32_t x, y, z;
            uint64_t n;
            dacvox_generator_defaults(&gen, kind ? DACVOX_GEN_SHELL : DACVOX_GEN_SPHERE);
            gen.size = size;
            n = stream_to_grid(&gen, &got);
            for (z = 0; z < (int32_t)size; z++)
                for (y = 0; y < (int32_t)size; y++)
                    for (x = 0; x < (int32_t)size; x++) {
                        int want = in_ball(x, y, z, size, size);
                        uint8_t c = grid_at(&got, x, y, z);
                        if (kind && size > 4) want = want && !in_ball(x, y, z, size, size - 4.0);
                        CHECK_MSG(!c == !want, "%s %u cell (%d %d %d)", kind ? "shell" : "sphere", size, x, y, z);
                        if (c) CHECK(c == 1 + (int64_t)z * 8 / size); /* eight height bands */
                    }
            if (!kind) sphere_counts[size] = n;
            /* the shell is the sphere minus the concentric ball of diameter s - 4, whose cells
             * are those of the sphere of side s - 4 shifted by two cells */
            else if (size > 4)
                CHECK_MSG(n == sphere_counts[size] - sphere_counts[size - 4], "shell %u count", size);
            free(got.c);
        }
    }
    /* volume within a few percent at a larger size */
    {
        dacvox_generator gen;
        dv_gen_sink sink;
        double vol = 3.14159265358979 / 6 * 200.0 * 200.0 * 200.0;
        memset(&sink, 0, sizeof sink);
        sink.limit = UINT64_MAX;
        dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
        gen.size = 200;
        dv_gen_ball_voxels(&gen, &sink);
        CHECK(fabs((double)sink.count - vol) < 0.01 * vol);
    }
}

/* Terrain from the height field and the crust rule, written independently of the generator. */
static void test_terrain(void)
{
    static const uint32_t sizes[] = {1, 5, 8, 33, 64, 128};
    size_t si;
    for (si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
        uint32_t size = sizes[si], top = size >= 8 ? size / 4 : 1, sea = top >= 8 ? top * 30 / 100 : 0;
        dacvox_generator gen;
        grid got;
        uint32_t *h = (uint32_t *)malloc(sizeof *h * (size + 2) * (size + 2));
        int32_t x, y, z;
        uint64_t n, expect = 0;
        dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
        gen.size = size;
        gen.seed = 12345 + si;
        n = stream_to_grid(&gen, &got);
        CHECK(got.n[2] == (int32_t)top);
        /* with a one-column border outside the map, which must read 0 */
        CHECK_STATUS(dv_gen_terrain_heights(&gen, -1, -1, size + 2, size + 2, h), DACVOX_OK);
        for (y = -1; y <= (int32_t)size; y++)
            for (x = -1; x <= (int32_t)size; x++) {
                uint32_t v = h[(size_t)(y + 1) * (size + 2) + (size_t)(x + 1)];
                int inside = x >= 0 && y >= 0 && x < (int32_t)size && y < (int32_t)size;
                CHECK_MSG(inside ? (v >= 1 && v <= top) : v == 0, "terrain %u height %u at (%d %d)", size, v, x, y);
            }
        for (y = 0; y < (int32_t)size; y++)
            for (x = 0; x < (int32_t)size; x++) {
#define H(i, j) h[(size_t)((j) + 1) * (size + 2) + (size_t)((i) + 1)]
                uint32_t hc = H(x, y), low = H(x - 1, y);
                int border = x == 0 || y == 0 || x == (int32_t)size - 1 || y == (int32_t)size - 1;
                if (H(x + 1, y) < low) low = H(x + 1, y);
                if (H(x, y - 1) < low) low = H(x, y - 1);
                if (H(x, y + 1) < low) low = H(x, y + 1);
#undef H
                for (z = 0; z < got.n[2]; z++) {
                    int ground = (uint32_t)z < hc && ((uint32_t)z >= low || (uint32_t)z == hc - 1);
                    int water = !ground && (uint32_t)z >= hc && (uint32_t)z < sea &&
                                (border || (uint32_t)z == sea - 1);
                    uint8_t c = grid_at(&got, x, y, z);
                    expect += ground || water;
                    CHECK_MSG(!c == !(ground || water), "terrain %u cell (%d %d %d) height %u", size, x, y, z, hc);
                    if (water) CHECK(c == 1 || c == 2);       /* deep or shallow water */
                    if (ground) CHECK(c >= 3 && c <= 10);     /* sand .. snow */
                }
            }
        CHECK(n == expect);
        free(h);
        free(got.c);
    }
}

static void test_terrain_heights(void)
{
    /* A sub-rectangle's heights equal the same columns of the whole map (bricks rely on it). */
    dacvox_generator gen;
    uint32_t size = 300, *all = (uint32_t *)malloc(sizeof *all * size * size), *part;
    tu_rng rng;
    int trial;
    dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
    gen.size = size;
    gen.seed = 99;
    CHECK_STATUS(dv_gen_terrain_heights(&gen, 0, 0, size, size, all), DACVOX_OK);
    tu_rng_seed(&rng, 7);
    part = (uint32_t *)malloc(sizeof *part * 70 * 70);
    for (trial = 0; trial < 60; trial++) {
        uint32_t w = 1 + tu_rng_below(&rng, 70), hh = 1 + tu_rng_below(&rng, 70), i, j;
        int64_t x0 = (int64_t)tu_rng_below(&rng, size + 40) - 20, y0 = (int64_t)tu_rng_below(&rng, size + 40) - 20;
        CHECK_STATUS(dv_gen_terrain_heights(&gen, x0, y0, w, hh, part), DACVOX_OK);
        for (j = 0; j < hh; j++)
            for (i = 0; i < w; i++) {
                int64_t x = x0 + i, y = y0 + j;
                uint32_t want = (x < 0 || y < 0 || x >= size || y >= size) ? 0 : all[(size_t)y * size + (size_t)x];
                CHECK_MSG(part[(size_t)j * w + i] == want, "height at (%lld %lld)", (long long)x, (long long)y);
            }
    }
    free(part);
    free(all);
}

static void test_determinism(void)
{
    dacvox_generator a, b;
    dacvox_voxel *va = NULL, *vb = NULL, *vc = NULL;
    uint64_t na = 0, nb = 0, nc = 0;
    dacvox_generator_defaults(&a, DACVOX_GEN_TERRAIN);
    a.size = 96;
    a.seed = 42;
    b = a;
    CHECK_STATUS(dacvox_generate_voxels(&a, &va, &na, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_generate_voxels(&b, &vb, &nb, NULL), DACVOX_OK);
    CHECK(na == nb && na > 0 && !memcmp(va, vb, na * sizeof *va));
    b.seed = 43;
    CHECK_STATUS(dacvox_generate_voxels(&b, &vc, &nc, NULL), DACVOX_OK);
    CHECK(nc != na || memcmp(va, vc, na * sizeof *va) != 0);
    dacvox_free(NULL, va);
    dacvox_free(NULL, vb);
    dacvox_free(NULL, vc);
}

static void test_color_test(void)
{
    dacvox_generator gen;
    grid got;
    int seen[256] = {0}, i;
    int32_t x, y, z;
    dacvox_rgba pal[256];
    dacvox_generator_defaults(&gen, DACVOX_GEN_COLOR_TEST);
    stream_to_grid(&gen, &got);
    for (z = 0; z < got.n[2]; z++)
        for (y = 0; y < got.n[1]; y++)
            for (x = 0; x < got.n[0]; x++) seen[grid_at(&got, x, y, z)]++;
    for (i = 1; i < 256; i++) CHECK_MSG(seen[i] > 0, "index %d unused", i);
    /* the axis markers: one colour per axis, distinct from each other */
    CHECK(grid_at(&got, got.n[0] - 1, 0, 0) && grid_at(&got, 0, got.n[1] - 1, 0) && grid_at(&got, 0, 0, got.n[2] - 1));
    CHECK(grid_at(&got, got.n[0] - 1, 0, 0) != grid_at(&got, 0, got.n[1] - 1, 0));
    CHECK(grid_at(&got, 0, 0, got.n[2] - 1) != grid_at(&got, 0, got.n[1] - 1, 0));
    CHECK_STATUS(dacvox_generator_palette(&gen, pal, NULL), DACVOX_OK);
    for (i = 1; i < 256; i++) CHECK(pal[i].a == 255);
    free(got.c);
}

/* ---- bricks against the stream ---- */

/* One brick against the rasterised stream; returns its class. */
static dacvox_brick_kind check_brick(const dacvox_generator *gen, const grid *ref, const int64_t org[3], uint32_t side,
                                     uint8_t *cells)
{
    dacvox_brick_kind kind = DACVOX_BRICK_DENSE;
    uint8_t fill = 0;
    uint32_t i, j, k;
    memset(cells, 0xAB, (size_t)side * side * side);
    CHECK_STATUS(dacvox_generate_brick((void *)gen, (int32_t)org[0], (int32_t)org[1], (int32_t)org[2], side, cells,
                                       &kind, &fill),
                 DACVOX_OK);
    if (kind == DACVOX_BRICK_FULL) CHECK(fill != 0);
    for (k = 0; k < side; k++)
        for (j = 0; j < side; j++)
            for (i = 0; i < side; i++) {
                uint8_t want = grid_at(ref, org[0] + i, org[1] + j, org[2] + k);
                uint8_t got = kind == DACVOX_BRICK_DENSE  ? cells[i + (size_t)side * (j + (size_t)side * k)]
                              : kind == DACVOX_BRICK_FULL ? fill
                                                          : 0;
                if (got != want) {
                    CHECK_MSG(0, "%s brick (%lld %lld %lld) side %u kind %d: cell (%u %u %u) is %u, want %u",
                              dacvox_generator_kind_name(gen->kind), (long long)org[0], (long long)org[1],
                              (long long)org[2], side, (int)kind, i, j, k, got, want);
                    return kind;
                }
            }
    return kind;
}

static void check_bricks(const dacvox_generator *gen, tu_rng *rng, int trials, uint32_t max_log_side, int *counts)
{
    grid ref;
    uint8_t *cells = (uint8_t *)malloc((size_t)1 << (3 * max_log_side));
    int trial;
    stream_to_grid(gen, &ref);
    for (trial = 0; trial < trials; trial++) {
        uint32_t side = 1u << tu_rng_below(rng, max_log_side + 1);
        int64_t org[3];
        int a;
        for (a = 0; a < 3; a++) {
            /* a third aligned to the side, the rest anywhere, some straddling the bounds */
            int64_t span = ref.n[a] + 2 * (int64_t)side;
            org[a] = (int64_t)tu_rng_below(rng, (uint32_t)span) - side;
            if (tu_rng_below(rng, 3) == 0) org[a] = org[a] >= 0 ? org[a] / side * side : -(int64_t)side;
        }
        counts[check_brick(gen, &ref, org, side, cells)]++;
    }
    free(cells);
    free(ref.c);
}

static void test_bricks(void)
{
    tu_rng rng;
    int counts[3] = {0, 0, 0};
    dacvox_generator gen;
    uint32_t level, size;
    tu_rng_seed(&rng, 2024);
    for (level = 0; level <= 4; level++) {
        dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
        gen.level = level;
        check_bricks(&gen, &rng, 150, level < 3 ? 5 : 7, counts);
    }
    for (size = 1; size <= 40; size += 3) {
        dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
        gen.size = size;
        check_bricks(&gen, &rng, 40, 6, counts);
        gen.kind = DACVOX_GEN_SHELL;
        check_bricks(&gen, &rng, 40, 6, counts);
    }
    dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
    gen.size = 160;
    check_bricks(&gen, &rng, 120, 5, counts);
    gen.kind = DACVOX_GEN_SHELL;
    check_bricks(&gen, &rng, 120, 5, counts);
    dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
    for (size = 3; size <= 200; size = size * 2 + 1) {
        gen.size = size;
        gen.seed = size;
        check_bricks(&gen, &rng, 60, 6, counts);
    }
    gen.size = 256;
    check_bricks(&gen, &rng, 4, 8, counts);
    dacvox_generator_defaults(&gen, DACVOX_GEN_COLOR_TEST);
    check_bricks(&gen, &rng, 60, 5, counts);
    {
        /* a brick larger than 256 around a whole small sponge */
        static const int64_t org[3] = {-300, -5, -480};
        grid ref;
        uint8_t *cells = (uint8_t *)malloc((size_t)512 * 512 * 512);
        dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
        stream_to_grid(&gen, &ref);
        CHECK(check_brick(&gen, &ref, org, 512, cells) == DACVOX_BRICK_DENSE);
        free(cells);
        free(ref.c);
    }
    /* every class occurred, so each was checked */
    CHECK(counts[DACVOX_BRICK_EMPTY] > 0 && counts[DACVOX_BRICK_FULL] > 0 && counts[DACVOX_BRICK_DENSE] > 0);
}

static void test_brick_classes(void)
{
    /* The cheap classifications on scenes where they must apply. */
    dacvox_generator gen;
    static uint8_t cells[32 * 32 * 32];
    dacvox_brick_kind kind;
    uint8_t fill;
    dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
    gen.size = 256;
    CHECK_STATUS(dacvox_generate_brick(&gen, 96, 96, 96, 32, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_FULL && fill == 1 + 96 * 8 / 256);
    CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 0, 32, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
    gen.kind = DACVOX_GEN_SHELL;
    CHECK_STATUS(dacvox_generate_brick(&gen, 96, 96, 96, 32, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
    dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
    gen.level = 5; /* the central hole of side 81 starts at 81 */
    CHECK_STATUS(dacvox_generate_brick(&gen, 96, 96, 96, 32, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
    CHECK_STATUS(dacvox_generate_brick(&gen, -64, 0, 0, 32, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
    dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
    gen.size = 512;
    CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 128, 32, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
    /* bad sides and NULLs */
    CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 0, 3, cells, &kind, &fill), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 0, 0, cells, &kind, &fill), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 0, 2 * DACVOX_BUILD_MAX_BRICK_SIDE, cells, &kind, &fill),
                 DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 0, 8, NULL, &kind, &fill), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_generate_brick(NULL, 0, 0, 0, 8, cells, &kind, &fill), DACVOX_ERROR_INVALID_ARGUMENT);
    /* extreme coordinates do not overflow */
    CHECK_STATUS(dacvox_generate_brick(&gen, INT32_MAX, INT32_MAX, INT32_MAX, 256, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
    CHECK_STATUS(dacvox_generate_brick(&gen, INT32_MIN, INT32_MIN, INT32_MIN, 256, cells, &kind, &fill), DACVOX_OK);
    CHECK(kind == DACVOX_BRICK_EMPTY);
}

static void test_api(void)
{
    dacvox_generator gen;
    dacvox_generator_kind kind;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_error e;
    int k;
    int32_t lo[3], hi[3];
    for (k = DACVOX_GEN_MENGER; k <= DACVOX_GEN_COLOR_TEST; k++) {
        CHECK_STATUS(dacvox_generator_kind_from_name(dacvox_generator_kind_name((dacvox_generator_kind)k), &kind),
                     DACVOX_OK);
        CHECK(kind == (dacvox_generator_kind)k);
    }
    CHECK_STATUS(dacvox_generator_kind_from_name("colortest", &kind), DACVOX_OK);
    CHECK(kind == DACVOX_GEN_COLOR_TEST);
    CHECK_STATUS(dacvox_generator_kind_from_name("cube", &kind), DACVOX_ERROR_INVALID_ARGUMENT);

    dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
    gen.level = 7;
    CHECK_STATUS(dacvox_generator_bounds(&gen, lo, hi, NULL), DACVOX_OK);
    CHECK(hi[0] == 2186 && hi[1] == 2186 && hi[2] == 2186);
    gen.level = 13;
    CHECK_STATUS(dacvox_generator_bounds(&gen, lo, hi, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(e.status == DACVOX_ERROR_INVALID_ARGUMENT && e.message[0]);
    dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
    gen.size = 0;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
    gen.size = 65537;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
    gen.struct_size = 8;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_generator_defaults(&gen, (dacvox_generator_kind)77);
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_ERROR_INVALID_ARGUMENT);

    /* max_voxels: menger level 2 has 400 voxels */
    dacvox_generator_defaults(&gen, DACVOX_GEN_MENGER);
    gen.level = 2;
    gen.max_voxels = 399;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, &e), DACVOX_ERROR_LIMIT);
    CHECK(v == NULL && n == 0 && strstr(e.message, "max_voxels"));
    gen.max_voxels = 400;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
    CHECK(n == 400);
    dacvox_free(NULL, v);
    /* a level 12 sponge stops at the limit quickly instead of running for days */
    gen.level = 12;
    gen.max_voxels = 1000;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_ERROR_LIMIT);
}

static void test_allocation_failures(void)
{
    static const dacvox_generator_kind kinds[] = {DACVOX_GEN_MENGER, DACVOX_GEN_TERRAIN, DACVOX_GEN_SHELL,
                                                  DACVOX_GEN_COLOR_TEST};
    size_t k;
    for (k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        uint64_t fail_at;
        for (fail_at = 1; fail_at < 20; fail_at++) {
            tu_alloc ta;
            dacvox_generator gen;
            dacvox_voxel *v = NULL;
            uint64_t n = 0;
            dacvox_status s;
            tu_alloc_init(&ta, fail_at);
            dacvox_generator_defaults(&gen, kinds[k]);
            gen.size = 20;
            gen.level = 2;
            gen.allocator = &ta.a;
            s = dacvox_generate_voxels(&gen, &v, &n, NULL);
            CHECK(s == DACVOX_OK || s == DACVOX_ERROR_OUT_OF_MEMORY);
            if (s == DACVOX_OK) {
                CHECK(ta.live == 1);
                dacvox_free(&ta.a, v);
            } else {
                CHECK(v == NULL);
            }
            CHECK(ta.live == 0);
            if (s == DACVOX_OK && ta.calls < fail_at) break; /* no allocation left to fail */
        }
    }
    {
        tu_alloc ta;
        dacvox_generator gen;
        static uint8_t cells[16 * 16 * 16];
        dacvox_brick_kind kind;
        uint8_t fill;
        tu_alloc_init(&ta, 1);
        dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
        gen.allocator = &ta.a;
        CHECK_STATUS(dacvox_generate_brick(&gen, 0, 0, 0, 16, cells, &kind, &fill), DACVOX_ERROR_OUT_OF_MEMORY);
        CHECK(ta.live == 0);
    }
}

int main(void)
{
    test_api();
    test_menger();
    test_balls();
    test_terrain();
    test_terrain_heights();
    test_determinism();
    test_color_test();
    test_bricks();
    test_brick_classes();
    test_allocation_failures();
    return tu_finish("test_generate");
}
