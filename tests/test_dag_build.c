/* Voxel-stream builds against the brute-force reference: node counts and reference counts per
 * level, canonical order, every cell, the decoded voxel set, determinism under shuffling, "last
 * wins" for repeated cells, wide extents (L up to 21, the unpacked sort path), limits and bad
 * arguments. */
#include "test_dag_ref.h"

#include <stdlib.h>
#include <string.h>

typedef struct config {
    uint32_t leaf_side;
    int geometry_only;
} config;

static const config configs[] = {{2, 0}, {2, 1}, {4, 0}, {4, 1}, {1, 0}, {1, 1}};
#define NCONFIGS (sizeof configs / sizeof configs[0])

static uint32_t log2_of(uint32_t side) { return side == 4 ? 2u : side == 2 ? 1u : 0u; }

static dacvox_dag *build(const dacvox_voxel *v, size_t n, const config *cf)
{
    dacvox_build_options o;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status s;
    dacvox_build_options_defaults(&o);
    o.leaf_side = cf->leaf_side;
    o.geometry_only = cf->geometry_only;
    s = dacvox_dag_build_voxels(v, n, &o, &dag, &e);
    CHECK_MSG(s == DACVOX_OK, "%s: %s", dacvox_status_string(s), e.message);
    return dag;
}

/* The decoded voxels equal the distinct input cells (colours too, unless geometry only). */
static int decoded_matches(const dv_dag *dag, const dacvox_voxel *v, size_t n)
{
    size_t want_n, got_n, i;
    dacvox_voxel *want = ref_unique_voxels(v, n, dag->geometry_only, &want_n), *got = NULL;
    int ok = dv_dag_decode_voxels(dag, NULL, &got, &got_n, NULL) == DACVOX_OK && got_n == want_n;
    for (i = 0; ok && i < want_n; i++)
        ok = got[i].x == want[i].x && got[i].y == want[i].y && got[i].z == want[i].z && got[i].c == want[i].c;
    if (ok && want_n) {
        int32_t lo[3], hi[3], y0 = want[0].y, y1 = want[0].y, z0 = want[0].z, z1 = want[0].z;
        ok = dacvox_dag_bbox(dag, lo, hi) && dag->voxel_count == want_n;
        for (i = 0; i < want_n; i++) {
            y0 = want[i].y < y0 ? want[i].y : y0;
            y1 = want[i].y > y1 ? want[i].y : y1;
            z0 = want[i].z < z0 ? want[i].z : z0;
            z1 = want[i].z > z1 ? want[i].z : z1;
        }
        /* want is sorted by x first, so its first and last give the x range. */
        ok = ok && lo[0] == want[0].x && hi[0] == want[want_n - 1].x && lo[1] == y0 && hi[1] == y1 && lo[2] == z0 &&
             hi[2] == z1;
    }
    free(want);
    free(got);
    return ok;
}

static void shuffle(dacvox_voxel *v, size_t n, tu_rng *r)
{
    size_t i;
    for (i = n; i > 1; i--) {
        size_t j = tu_rng_below(r, (uint32_t)i);
        dacvox_voxel t = v[i - 1];
        v[i - 1] = v[j];
        v[j] = t;
    }
}

/* Everything about one scene under every configuration. */
static void check_scene(const char *name, dacvox_voxel *v, size_t n, tu_rng *rng)
{
    size_t k;
    for (k = 0; k < NCONFIGS; k++) {
        const config *cf = &configs[k];
        char what[96];
        dacvox_dag *dag = build(v, n, cf), *again;
        ref_grid g;
        ref_dag r;
        if (!dag) continue;
        snprintf(what, sizeof what, "%s leaf %u %s", name, cf->leaf_side, cf->geometry_only ? "geometry" : "colour");
        ref_grid_from_voxels(&g, v, n, log2_of(cf->leaf_side), cf->geometry_only);
        ref_dag_build(&r, &g, log2_of(cf->leaf_side));
        CHECK_MSG(ref_check_dag(dag, &r, what) == 0, "%s: structure", what);
        CHECK_MSG(ref_check_cells(dag, &g) == 0, "%s: cells", what);
        CHECK_MSG(decoded_matches(dag, v, n), "%s: decoded voxels", what);
        CHECK(memcmp(dag->origin, g.origin, sizeof g.origin) == 0);
        ref_dag_free(&r);
        ref_grid_free(&g);
        /* Same cells in another order: the same DAG, bit for bit (only without repeats, where
         * order decides which voxel wins). */
        {
            size_t un;
            dacvox_voxel *u = ref_unique_voxels(v, n, 0, &un);
            shuffle(u, un, rng);
            again = build(u, un, cf);
            CHECK_MSG(again && ref_same_dag(dag, again), "%s: shuffled input gave another DAG", what);
            dacvox_dag_destroy(again);
            free(u);
        }
        dacvox_dag_destroy(dag);
    }
}

static dacvox_voxel vox(int32_t x, int32_t y, int32_t z, uint8_t c)
{
    dacvox_voxel v;
    memset(&v, 0, sizeof v);
    v.x = x;
    v.y = y;
    v.z = z;
    v.c = c;
    return v;
}

static void random_scenes(tu_rng *rng)
{
    static const uint32_t densities[] = {2, 30, 128, 230, 256}; /* out of 256 */
    static const uint32_t palettes[] = {1, 2, 4, 255};
    int t;
    for (t = 0; t < 40; t++) {
        /* Mostly small boxes, now and then up to 64 on a side; any origin, negative too. */
        uint32_t big = t % 8 == 0 ? 64 : 20;
        uint32_t sx = 1 + tu_rng_below(rng, big), sy = 1 + tu_rng_below(rng, big), sz = 1 + tu_rng_below(rng, big);
        int32_t ox = (int32_t)tu_rng_below(rng, 2001) - 1000, oy = (int32_t)tu_rng_below(rng, 2001) - 1000,
                oz = (int32_t)tu_rng_below(rng, 2001) - 1000;
        uint32_t density = densities[tu_rng_below(rng, 5)], ncol = palettes[tu_rng_below(rng, 4)];
        size_t cap = (size_t)sx * sy * sz + 64, n = 0;
        dacvox_voxel *v = (dacvox_voxel *)malloc(cap * sizeof *v);
        uint32_t x, y, z;
        char name[64];
        if (t == 5) ox = INT32_MAX - (int32_t)sx + 1; /* the root cube runs past INT32_MAX */
        if (t == 6) oy = INT32_MIN;
        for (z = 0; z < sz; z++)
            for (y = 0; y < sy; y++)
                for (x = 0; x < sx; x++)
                    if (tu_rng_below(rng, 256) < density)
                        v[n++] = vox(ox + (int32_t)x, oy + (int32_t)y, oz + (int32_t)z, (uint8_t)(1 + tu_rng_below(rng, ncol)));
        if (n == 0) v[n++] = vox(ox, oy, oz, 1);
        shuffle(v, n, rng);
        /* Repeated cells with other colours: the last one wins. */
        if (t % 3 == 0) {
            size_t i, extra = n < 64 ? n : 64;
            for (i = 0; i < extra; i++) {
                v[n] = v[tu_rng_below(rng, (uint32_t)n)];
                v[n].c = (uint8_t)(1 + tu_rng_below(rng, 255));
                n++;
            }
        }
        snprintf(name, sizeof name, "random %d (%ux%ux%u)", t, sx, sy, sz);
        check_scene(name, v, n, rng);
        free(v);
    }
}

static int menger_cell(uint32_t x, uint32_t y, uint32_t z)
{
    for (; x || y || z; x /= 3, y /= 3, z /= 3)
        if ((x % 3 == 1) + (y % 3 == 1) + (z % 3 == 1) >= 2) return 0;
    return 1;
}

static void structured_scenes(tu_rng *rng)
{
    static const uint32_t full_sides[] = {1, 2, 3, 5, 8, 16, 33};
    size_t i, n;
    uint32_t x, y, z, k;
    dacvox_voxel *v = (dacvox_voxel *)malloc(64 * 64 * 64 * sizeof *v);
    char name[64];

    for (i = 0; i < sizeof full_sides / sizeof full_sides[0]; i++) {
        uint32_t s = full_sides[i];
        n = 0;
        for (z = 0; z < s; z++)
            for (y = 0; y < s; y++)
                for (x = 0; x < s; x++) v[n++] = vox((int32_t)x - 7, (int32_t)y, (int32_t)z + 100, 9);
        snprintf(name, sizeof name, "full %u", s);
        check_scene(name, v, n, rng);
        if ((s & (s - 1)) == 0) {
            /* A full power-of-two cube: one node per level, whatever the leaf kind. */
            for (k = 0; k < NCONFIGS; k++) {
                dacvox_dag *dag = build(v, n, &configs[k]);
                uint32_t d;
                if (!dag) continue;
                for (d = 0; d < dag->inner_levels; d++) CHECK(dag->level[d].count == 1);
                CHECK(dag->leaf_count == 1 && dag->voxel_count == (uint64_t)s * s * s);
                dacvox_dag_destroy(dag);
            }
        }
    }
    {
        const int32_t corners[][3] = {{0, 0, 0}, {-5, 7, -9}, {INT32_MIN, INT32_MIN, INT32_MIN},
                                      {INT32_MAX, INT32_MAX, INT32_MAX}};
        for (i = 0; i < 4; i++) {
            v[0] = vox(corners[i][0], corners[i][1], corners[i][2], 200);
            snprintf(name, sizeof name, "single voxel %lu", (unsigned long)i);
            check_scene(name, v, 1, rng);
            for (k = 0; k < NCONFIGS; k++) {
                dacvox_dag *dag = build(v, 1, &configs[k]);
                uint32_t d;
                if (!dag) continue;
                CHECK(dag->levels == dag->leaf_log2 + 1 && dag->inner_levels == 1);
                for (d = 0; d < dag->inner_levels; d++) CHECK(dag->level[d].count == 1);
                CHECK(dag->leaf_count == 1 && dag->voxel_count == 1);
                CHECK(dv_dag_lookup(dag, corners[i][0], corners[i][1], corners[i][2]) ==
                      (configs[k].geometry_only ? 1 : 200));
                dacvox_dag_destroy(dag);
            }
        }
    }
    n = 0;
    for (z = 0; z < 16; z++)
        for (y = 0; y < 16; y++)
            for (x = 0; x < 16; x++)
                if ((x + y + z) % 2 == 0) v[n++] = vox((int32_t)x, (int32_t)y, (int32_t)z, (uint8_t)(1 + x % 2));
    check_scene("checkerboard 16", v, n, rng);
    n = 0;
    for (z = 0; z < 5; z++)
        for (y = 0; y < 9; y++)
            for (x = 0; x < 17; x++)
                if ((x + y + z) % 2 == 0) v[n++] = vox((int32_t)x - 3, (int32_t)y - 30, (int32_t)z, 3);
    check_scene("checkerboard 17x9x5", v, n, rng);
    n = 0;
    for (z = 0; z < 27; z++)
        for (y = 0; y < 27; y++)
            for (x = 0; x < 27; x++)
                if (menger_cell(x, y, z)) v[n++] = vox((int32_t)x, (int32_t)y, (int32_t)z, (uint8_t)(1 + (z / 9)));
    CHECK(n == 8000); /* 20^3 */
    check_scene("menger 3", v, n, rng);
    free(v);
}

/* ---- wide scenes: a sparse reference (no grid) ---- */

typedef struct wide_key {
    uint32_t cube[3];
    uint32_t rel[3];
    uint8_t c;
} wide_key;

static int cmp_wide(const void *pa, const void *pb)
{
    const wide_key *a = (const wide_key *)pa, *b = (const wide_key *)pb;
    int i;
    for (i = 2; i >= 0; i--)
        if (a->cube[i] != b->cube[i]) return a->cube[i] < b->cube[i] ? -1 : 1;
    for (i = 2; i >= 0; i--)
        if (a->rel[i] != b->rel[i]) return a->rel[i] < b->rel[i] ? -1 : 1;
    return 0;
}

/* Cubes as runs of the sorted keys, compared by length then content. */
static const wide_key *wide_runs_keys;
typedef struct wide_run {
    size_t start, len;
} wide_run;

static int cmp_run(const void *pa, const void *pb)
{
    const wide_run *a = (const wide_run *)pa, *b = (const wide_run *)pb;
    size_t j;
    if (a->len != b->len) return a->len < b->len ? -1 : 1;
    for (j = 0; j < a->len; j++) {
        const wide_key *x = &wide_runs_keys[a->start + j], *y = &wide_runs_keys[b->start + j];
        int c = memcmp(x->rel, y->rel, sizeof x->rel);
        if (c) return c;
        if (x->c != y->c) return x->c < y->c ? -1 : 1;
    }
    return 0;
}

/* Distinct non-empty cubes of side 2^k among distinct voxels u[0, n) (relative to origin): each
 * cube's content is its sorted list of (relative cell, colour). */
static uint32_t wide_distinct(const dacvox_voxel *u, size_t n, const int32_t origin[3], uint32_t k)
{
    wide_key *w = (wide_key *)malloc(n * sizeof *w);
    wide_run *runs = (wide_run *)malloc(n * sizeof *runs);
    size_t i, cubes = 0;
    uint32_t distinct = 0;
    for (i = 0; i < n; i++) {
        const int64_t p[3] = {(int64_t)u[i].x - origin[0], (int64_t)u[i].y - origin[1], (int64_t)u[i].z - origin[2]};
        int ax;
        memset(&w[i], 0, sizeof w[i]);
        for (ax = 0; ax < 3; ax++) {
            w[i].cube[ax] = (uint32_t)(p[ax] >> k);
            w[i].rel[ax] = (uint32_t)(p[ax] & (((int64_t)1 << k) - 1));
        }
        w[i].c = u[i].c;
    }
    qsort(w, n, sizeof *w, cmp_wide);
    for (i = 0; i < n; i++) {
        if (i == 0 || memcmp(w[i].cube, w[i - 1].cube, sizeof w[i].cube)) {
            runs[cubes].start = i;
            runs[cubes].len = 0;
            cubes++;
        }
        runs[cubes - 1].len++;
    }
    wide_runs_keys = w;
    qsort(runs, cubes, sizeof *runs, cmp_run);
    for (i = 0; i < cubes; i++) distinct += i == 0 || cmp_run(&runs[i - 1], &runs[i]) != 0;
    free(w);
    free(runs);
    return distinct;
}

/* Order by the 1024-brick (aligned on brick_lo) of (y, z), so a brick's voxels are contiguous. */
static int32_t brick_lo[3];
static int cmp_brick_yz(const void *pa, const void *pb)
{
    const dacvox_voxel *a = (const dacvox_voxel *)pa, *b = (const dacvox_voxel *)pb;
    int64_t ka = ((int64_t)a->y - brick_lo[1]) / 1024 * 4096 + ((int64_t)a->z - brick_lo[2]) / 1024;
    int64_t kb = ((int64_t)b->y - brick_lo[1]) / 1024 * 4096 + ((int64_t)b->z - brick_lo[2]) / 1024;
    return ka < kb ? -1 : ka > kb ? 1 : 0;
}

static void wide_scenes(tu_rng *rng)
{
    static const uint32_t spans[] = {1u << 17, (1u << 18) + 1, 1u << 19, 1000003, 1u << 21};
    size_t i, t;
    for (t = 0; t < sizeof spans / sizeof spans[0]; t++) {
        dacvox_voxel v[300];
        size_t n = 0, un;
        int32_t base = -(int32_t)tu_rng_below(rng, 1u << 30);
        uint32_t span = spans[t];
        dacvox_voxel *u;
        /* Corners span the box; clusters repeat patterns far apart (dedup across the box). */
        v[n++] = vox(base, base, base, 1);
        v[n++] = vox(base + (int32_t)(span - 1), base + 5, base, 2);
        for (i = 0; i < 40; i++) {
            int32_t cx = base + (int32_t)tu_rng_below(rng, span - 4), cy = base + (int32_t)tu_rng_below(rng, span - 4),
                    cz = base + (int32_t)tu_rng_below(rng, span - 4);
            uint32_t pattern = tu_rng_below(rng, 3), c;
            for (c = 0; c < 6; c++)
                v[n++] = vox(cx + (int32_t)(c % 2) + (int32_t)pattern, cy + (int32_t)(c / 2), cz, (uint8_t)(1 + pattern));
        }
        u = ref_unique_voxels(v, n, 0, &un);
        for (i = 0; i < NCONFIGS; i++) {
            const config *cf = &configs[i];
            dacvox_dag *dag = build(v, n, cf);
            uint32_t d, l = log2_of(cf->leaf_side);
            size_t gn;
            dacvox_voxel *g = ref_unique_voxels(v, n, cf->geometry_only, &gn);
            if (!dag) continue;
            CHECK(dag->levels == ref_levels_for(span, l));
            for (d = 0; d <= dag->inner_levels; d++) {
                uint32_t want = wide_distinct(g, gn, dag->origin, dag->levels - d);
                uint32_t got = d == dag->inner_levels ? dag->leaf_count : dag->level[d].count;
                CHECK_MSG(got == want, "span %u leaf %u depth %u: %u nodes, reference %u", span, cf->leaf_side, d,
                          got, want);
            }
            CHECK_MSG(decoded_matches(dag, v, n), "span %u: decoded voxels", span);
            for (d = 0; d < un; d++)
                CHECK(dv_dag_lookup(dag, u[d].x, u[d].y, u[d].z) == (cf->geometry_only ? 1 : u[d].c));
            CHECK(dv_dag_lookup(dag, base + 1, base, base) == 0);
            free(g);
            dacvox_dag_destroy(dag);
        }
        free(u);
    }
}

/* Streams past the bucketing threshold: bucketed sort, packed (dense reference) and unpacked
 * (L = 20: sparse reference, and equality with a brick build that never buckets). */
static void big_streams(tu_rng *rng)
{
    size_t n = 0, i, un;
    uint32_t x, y, z;
    dacvox_voxel *v = (dacvox_voxel *)malloc(64 * 64 * 40 * 2 * sizeof *v), *u;
    for (z = 0; z < 40; z++)
        for (y = 0; y < 64; y++)
            for (x = 0; x < 64; x++)
                if (tu_rng_below(rng, 16) < 13 + (z < 20))
                    v[n++] = vox((int32_t)x - 30, (int32_t)y + 5, (int32_t)z - 1000, (uint8_t)(1 + (x / 8 + y / 16 + z) % 4));
    for (i = 0; i < 5000; i++) { /* repeats: the last one wins */
        v[n] = v[tu_rng_below(rng, (uint32_t)n)];
        v[n].c = (uint8_t)(1 + tu_rng_below(rng, 255));
        n++;
    }
    CHECK(n > 2 * 65536);
    check_scene("big dense stream", v, n, rng);

    /* 100k voxels over 2^20 cells: clusters of a few patterns, far apart. */
    n = 0;
    v[n++] = vox(-(1 << 19), 0, 0, 1);
    v[n++] = vox((1 << 19) - 1, 77, -5, 2);
    while (n < 100000) {
        int32_t cx = (int32_t)tu_rng_below(rng, (1u << 20) - 8) - (1 << 19), cy = (int32_t)tu_rng_below(rng, 1u << 16),
                cz = (int32_t)tu_rng_below(rng, 1u << 12);
        uint32_t pattern = tu_rng_below(rng, 4), c;
        for (c = 0; c < 16; c++)
            if ((pattern * 0x9E37u >> c) & 1u)
                v[n++] = vox(cx + (int32_t)(c % 4), cy + (int32_t)(c / 4), cz, (uint8_t)(1 + pattern));
    }
    u = ref_unique_voxels(v, n, 0, &un);
    for (i = 0; i < NCONFIGS; i++) {
        const config *cf = &configs[i];
        dacvox_dag *dag = build(v, n, cf), *bricks = NULL;
        uint32_t d;
        dacvox_build_options o;
        dacvox_dag_builder *bd = NULL;
        int32_t lo[3], hi[3];
        if (!dag) continue;
        CHECK(dag->levels == 20);
        if (i < 2) { /* the reference is slow: two kinds suffice, bricks cover the rest */
            size_t gn;
            dacvox_voxel *g = ref_unique_voxels(v, n, cf->geometry_only, &gn);
            for (d = 0; d <= dag->inner_levels; d++) {
                uint32_t want = wide_distinct(g, gn, dag->origin, dag->levels - d);
                uint32_t got = d == dag->inner_levels ? dag->leaf_count : dag->level[d].count;
                CHECK_MSG(got == want, "wide stream leaf %u depth %u: %u nodes, reference %u", cf->leaf_side, d, got, want);
            }
            free(g);
        }
        CHECK_MSG(decoded_matches(dag, v, n), "wide stream leaf %u: decoded voxels", cf->leaf_side);
        /* The same cells through 2^10-bricks of sparse voxels (each far below the threshold). */
        CHECK(dacvox_dag_bbox(dag, lo, hi));
        dacvox_build_options_defaults(&o);
        o.leaf_side = cf->leaf_side;
        o.geometry_only = cf->geometry_only;
        CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 1024, &o, &bd, NULL), DACVOX_OK);
        if (bd) {
            size_t a = 0, b;
            /* u is sorted by x first: bricks of one x column of bricks are contiguous runs. */
            while (a < un) {
                int32_t bx = lo[0] + (u[a].x - lo[0]) / 1024 * 1024;
                dacvox_voxel *col;
                size_t m = 0, k;
                for (b = a; b < un && u[b].x < bx + 1024; b++) {}
                col = (dacvox_voxel *)malloc((b - a) * sizeof *col);
                memcpy(col, u + a, (b - a) * sizeof *col);
                memcpy(brick_lo, lo, sizeof brick_lo);
                qsort(col, b - a, sizeof *col, cmp_brick_yz);
                for (k = 0; k < b - a; k = m) {
                    int32_t by = lo[1] + (col[k].y - lo[1]) / 1024 * 1024, bz = lo[2] + (col[k].z - lo[2]) / 1024 * 1024;
                    for (m = k; m < b - a && lo[1] + (col[m].y - lo[1]) / 1024 * 1024 == by &&
                                lo[2] + (col[m].z - lo[2]) / 1024 * 1024 == bz;
                         m++) {}
                    CHECK_STATUS(dacvox_dag_builder_add_sparse(bd, bx, by, bz, col + k, m - k, NULL), DACVOX_OK);
                }
                free(col);
                a = b;
            }
            CHECK_STATUS(dacvox_dag_builder_finish(bd, &bricks, NULL), DACVOX_OK);
            dacvox_dag_builder_destroy(bd);
            CHECK_MSG(bricks && ref_same_dag(dag, bricks), "wide stream leaf %u: bricks differ", cf->leaf_side);
            dacvox_dag_destroy(bricks);
        }
        dacvox_dag_destroy(dag);
    }
    free(u);
    free(v);
}

static void limits_and_arguments(void)
{
    dacvox_voxel v[2];
    dacvox_build_options o;
    dacvox_dag *dag = (dacvox_dag *)&o; /* must be reset to NULL on failure */
    dacvox_error e;
    dacvox_allocator half;

    v[0] = vox(0, 0, 0, 1);
    v[1] = vox((int32_t)(1u << 21), 0, 0, 1); /* span 2^21 + 1 */
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, NULL, &dag, &e), DACVOX_ERROR_LIMIT);
    CHECK(dag == NULL && e.status == DACVOX_ERROR_LIMIT && strlen(e.message) > 0);
    v[1].x = (int32_t)(1u << 21) - 1; /* span exactly 2^21 */
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, NULL, &dag, &e), DACVOX_OK);
    CHECK(dag && dacvox_dag_levels(dag) == DACVOX_DAG_MAX_LEVELS);
    dacvox_dag_destroy(dag);
    v[0] = vox(INT32_MIN, 0, 0, 1);
    v[1] = vox(INT32_MAX, 0, 0, 1);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, NULL, &dag, &e), DACVOX_ERROR_LIMIT);

    v[1] = vox(3, 4, 5, 0);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, NULL, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "voxel 1") != NULL);
    CHECK_STATUS(dacvox_dag_build_voxels(NULL, 3, NULL, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, NULL, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);

    dacvox_build_options_defaults(&o);
    o.struct_size = sizeof o - 1;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &o, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_build_options_defaults(&o);
    o.leaf_side = 8;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &o, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    o.leaf_side = 0;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &o, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_build_options_defaults(&o);
    o.max_memory = 0;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &o, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_build_options_defaults(&o);
    half.alloc = NULL;
    half.free = NULL;
    half.user = NULL;
    o.allocator = &half;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &o, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(dag == NULL);

    /* The empty scene: L = 0, no node, no leaf; the error struct is left alone on success. */
    e.status = DACVOX_ERROR_IO;
    CHECK_STATUS(dacvox_dag_build_voxels(NULL, 0, NULL, &dag, &e), DACVOX_OK);
    CHECK(e.status == DACVOX_ERROR_IO);
    if (dag) {
        int32_t lo[3], hi[3], org[3];
        size_t n = 7;
        dacvox_voxel *out = v;
        CHECK(dacvox_dag_levels(dag) == 0 && dacvox_dag_inner_levels(dag) == 0 && dacvox_dag_leaf_count(dag) == 0);
        CHECK(dacvox_dag_voxel_count(dag) == 0 && !dacvox_dag_bbox(dag, lo, hi) && dacvox_dag_level_nodes(dag, 0) == 0);
        dacvox_dag_origin(dag, org);
        CHECK(org[0] == 0 && org[1] == 0 && org[2] == 0);
        CHECK(dacvox_dag_leaf_side(dag) == 2 && !dacvox_dag_geometry_only(dag));
        CHECK(dv_dag_lookup(dag, 0, 0, 0) == 0);
        CHECK(dv_dag_decode_voxels(dag, NULL, &out, &n, NULL) == DACVOX_OK && n == 0 && out == NULL);
        dacvox_dag_destroy(dag);
    }
    dacvox_dag_destroy(NULL);
}

static void queries(void)
{
    dacvox_voxel v[3];
    dacvox_build_options o;
    dacvox_dag *dag = NULL;
    int32_t lo[3], hi[3], org[3];
    v[0] = vox(-3, 10, 7, 5);
    v[1] = vox(4, 12, 7, 6);
    v[2] = vox(0, 11, 9, 5);
    dacvox_build_options_defaults(&o);
    o.leaf_side = 4;
    o.geometry_only = 1;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 3, &o, &dag, NULL), DACVOX_OK);
    if (!dag) return;
    dacvox_dag_origin(dag, org);
    CHECK(org[0] == -3 && org[1] == 10 && org[2] == 7);
    CHECK(dacvox_dag_bbox(dag, lo, hi) && lo[0] == -3 && hi[0] == 4 && lo[1] == 10 && hi[1] == 12 && lo[2] == 7 &&
          hi[2] == 9);
    CHECK(dacvox_dag_levels(dag) == 3 && dacvox_dag_inner_levels(dag) == 1); /* side 8 covers 8 cells */
    CHECK(dacvox_dag_voxel_count(dag) == 3 && dacvox_dag_leaf_side(dag) == 4 && dacvox_dag_geometry_only(dag));
    CHECK(dacvox_dag_level_nodes(dag, 0) == 1 && dacvox_dag_level_nodes(dag, 1) == 0);
    /* Relative cells (0,0,0) and (3,1,2) share the first 4^3 leaf, (7,2,0) is alone in the next. */
    CHECK(dacvox_dag_leaf_count(dag) == 2);
    CHECK(dacvox_dag_memory_bytes(dag) > 0 && dacvox_dag_build_peak_bytes(dag) >= dacvox_dag_memory_bytes(dag));
    dacvox_dag_destroy(dag);
}

int main(void)
{
    tu_rng rng;
    tu_rng_seed(&rng, 0xDA6B11D);
    structured_scenes(&rng);
    random_scenes(&rng);
    wide_scenes(&rng);
    big_streams(&rng);
    limits_and_arguments();
    queries();
    return tu_finish("test_dag_build");
}
