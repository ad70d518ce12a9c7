/* dacvox_blob_decode_cube: random cubes (sides 1..64, corners around and across the scene's box,
 * far outside it and at the ends of int32) against dacvox_blob_lookup cell by cell, for several
 * scenes (one with a negative, unaligned origin) and blob layouts; a tiling of the box counts
 * every voxel once; bad arguments; and the use it exists for: a DAG rebuilt from the blob's
 * cubes through dacvox_dag_build_bricks (another leaf kind and mode) encodes to the same words
 * as the DAG built from the voxels. */
#include "harness.h"
#include "test_blob_common.h"

#include "dacvox/generate.h"

static const tb_layout LAYOUTS[] = {
    {"colour 2^3", 0, 2, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"colour 2^3 dac+unique", 0, 2, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO},
    {"colour 4^3", 0, 4, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"geometry 2^3 inline", 1, 2, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_ALWAYS},
    {"geometry 2^3 table", 1, 2, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_NEVER},
    {"geometry 4^3", 1, 4, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
};

#define MAX_SIDE 64u

/* The cube at (x0, y0, z0) against lookups of its cells; returns its occupied count. */
static uint64_t check_cube(const uint32_t *w, const char *what, int64_t x0, int64_t y0, int64_t z0, uint32_t side,
                           uint8_t *cells)
{
    uint64_t occupied = 99, n = 0;
    size_t bad = 0;
    uint32_t x, y, z;
    CHECK_STATUS(dacvox_blob_decode_cube(w, (int32_t)x0, (int32_t)y0, (int32_t)z0, side, cells, &occupied, NULL),
                 DACVOX_OK);
    for (z = 0; z < side; z++)
        for (y = 0; y < side; y++)
            for (x = 0; x < side; x++) {
                int64_t wx = x0 + x, wy = y0 + y, wz = z0 + z;
                uint32_t want = 0;
                uint8_t got = cells[x + side * (y + side * z)];
                if (wx <= INT32_MAX && wy <= INT32_MAX && wz <= INT32_MAX)
                    want = dacvox_blob_lookup(w, (int32_t)wx, (int32_t)wy, (int32_t)wz);
                if (got != want && bad++ < 3)
                    fprintf(stderr, "%s: cube (%lld %lld %lld) side %u: cell (%u %u %u) is %u, lookup says %u\n", what,
                            (long long)x0, (long long)y0, (long long)z0, side, x, y, z, got, want);
                n += got != 0;
            }
    CHECK_MSG(bad == 0, "%s: %lu cells of a cube differ from lookups", what, (unsigned long)bad);
    CHECK_MSG(occupied == n, "%s: occupied %llu, the cube holds %llu", what, (unsigned long long)occupied,
              (unsigned long long)n);
    return n;
}

static void check_blob(const uint32_t *w, size_t nw, const char *what, tu_rng *r, uint8_t *cells)
{
    dacvox_blob_stats st;
    int64_t lo[3], hi[3], x, y, z;
    uint64_t total = 0;
    int i, a;
    CHECK_STATUS(dacvox_blob_get_stats(w, nw, &st, NULL), DACVOX_OK);
    for (a = 0; a < 3; a++) {
        lo[a] = st.bbox_min[a];
        hi[a] = st.bbox_max[a];
    }
    /* random cubes around and across the box */
    for (i = 0; i < 60; i++) {
        static const uint32_t SIDES[] = {1, 2, 3, 5, 8, 16, 33, 64};
        uint32_t side = SIDES[tu_rng_below(r, 8)];
        int64_t c[3];
        for (a = 0; a < 3; a++) c[a] = lo[a] - 40 + (int64_t)tu_rng_below(r, (uint32_t)(hi[a] - lo[a] + 81));
        check_cube(w, what, c[0], c[1], c[2], side, cells);
    }
    /* far away, and at the ends of int32 */
    CHECK(check_cube(w, what, lo[0] + 100000, lo[1], lo[2], 8, cells) == 0);
    CHECK(check_cube(w, what, INT32_MAX - 3, INT32_MAX - 3, INT32_MAX - 3, 8, cells) == 0);
    CHECK(check_cube(w, what, INT32_MIN, INT32_MIN, INT32_MIN, 8, cells) == 0);
    /* a tiling of the box counts each voxel once */
    for (z = lo[2]; z <= hi[2]; z += MAX_SIDE)
        for (y = lo[1]; y <= hi[1]; y += MAX_SIDE)
            for (x = lo[0]; x <= hi[0]; x += MAX_SIDE) {
                uint64_t n = 0;
                CHECK_STATUS(dacvox_blob_decode_cube(w, (int32_t)x, (int32_t)y, (int32_t)z, MAX_SIDE, cells, &n, NULL),
                             DACVOX_OK);
                total += n;
            }
    CHECK_MSG(total == st.voxels, "%s: tiling counts %llu voxels, the blob holds %llu", what,
              (unsigned long long)total, (unsigned long long)st.voxels);
}

/* dacvox_brick_fn over a validated blob */
static dacvox_status blob_brick(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side, uint8_t *cells,
                                dacvox_brick_kind *kind, uint8_t *fill)
{
    uint64_t n = 0;
    dacvox_status st = dacvox_blob_decode_cube((const uint32_t *)user, x0, y0, z0, side, cells, &n, NULL);
    *fill = 0;
    *kind = n ? DACVOX_BRICK_DENSE : DACVOX_BRICK_EMPTY;
    return st;
}

/* The blob's cells rebuilt as a geometry 4^3 DAG (and a colour 2^3 one) through bricks encode
 * to the words of the DAG built from the voxels. */
static void check_rebuild(const uint32_t *w, size_t nw, const dacvox_voxel *v, size_t n, const char *what,
                          int geometry_source)
{
    static const struct {
        int geometry;
        uint32_t leaf_side;
    } KINDS[] = {{1, 4}, {0, 2}};
    dacvox_blob_stats st;
    size_t k;
    CHECK_STATUS(dacvox_blob_get_stats(w, nw, &st, NULL), DACVOX_OK);
    for (k = 0; k < 2; k++) {
        dacvox_build_options o;
        dacvox_dag *from_bricks = NULL, *from_voxels = NULL;
        uint32_t *wb = NULL, *wv = NULL;
        size_t nb = 0, nv = 0;
        if (geometry_source && !KINDS[k].geometry) continue; /* no colours to rebuild */
        dacvox_build_options_defaults(&o);
        o.geometry_only = KINDS[k].geometry;
        o.leaf_side = KINDS[k].leaf_side;
        CHECK_STATUS(dacvox_dag_build_bricks(st.bbox_min, st.bbox_max, 16, blob_brick, (void *)w, &o, &from_bricks, NULL),
                     DACVOX_OK);
        CHECK_STATUS(dacvox_dag_build_voxels(v, n, &o, &from_voxels, NULL), DACVOX_OK);
        if (from_bricks && from_voxels) {
            CHECK_STATUS(dacvox_blob_encode(from_bricks, NULL, NULL, 0, NULL, &wb, &nb, NULL), DACVOX_OK);
            CHECK_STATUS(dacvox_blob_encode(from_voxels, NULL, NULL, 0, NULL, &wv, &nv, NULL), DACVOX_OK);
            CHECK_MSG(nb == nv && wb && wv && memcmp(wb, wv, nb * 4) == 0,
                      "%s: rebuilt as %s %u^3 from cubes: %lu words, from voxels %lu, or they differ", what,
                      KINDS[k].geometry ? "geometry" : "colour", KINDS[k].leaf_side, (unsigned long)nb,
                      (unsigned long)nv);
        }
        dacvox_free(NULL, wb);
        dacvox_free(NULL, wv);
        dacvox_dag_destroy(from_bricks);
        dacvox_dag_destroy(from_voxels);
    }
}

static void check_scene(const char *name, const dacvox_voxel *v, size_t n, tu_rng *r, uint8_t *cells)
{
    size_t i;
    for (i = 0; i < sizeof LAYOUTS / sizeof LAYOUTS[0]; i++) {
        const tb_layout *lo = &LAYOUTS[i];
        uint32_t *w = NULL;
        size_t nw = 0;
        char what[128];
        snprintf(what, sizeof what, "%s / %s", name, lo->name);
        CHECK_STATUS(tb_encode_layout(v, n, lo, &w, &nw), DACVOX_OK);
        if (!w) continue;
        check_blob(w, nw, what, r, cells);
        if (i == 0 || i == 3) check_rebuild(w, nw, v, n, what, lo->geometry);
        dacvox_free(NULL, w);
    }
}

static void generated(dacvox_generator_kind kind, uint32_t size, uint32_t level, const int32_t shift[3], tu_rng *r,
                      uint8_t *cells)
{
    dacvox_generator gen;
    dacvox_voxel *v = NULL;
    uint64_t n = 0, i;
    char name[64];
    dacvox_generator_defaults(&gen, kind);
    gen.size = size;
    gen.level = level;
    gen.seed = 11;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
    for (i = 0; i < n; i++) {
        v[i].x += shift[0];
        v[i].y += shift[1];
        v[i].z += shift[2];
    }
    snprintf(name, sizeof name, "%s %u at (%d %d %d)", dacvox_generator_kind_name(kind),
             (unsigned)(kind == DACVOX_GEN_MENGER ? level : size), (int)shift[0], (int)shift[1], (int)shift[2]);
    if (v) check_scene(name, v, (size_t)n, r, cells);
    dacvox_free(NULL, v);
}

static void bad_arguments(void)
{
    dacvox_voxel one = {3, -4, 5, 7, {0, 0, 0}};
    uint32_t *w = NULL;
    size_t nw = 0;
    uint8_t cells[8];
    uint64_t n = 99;
    dacvox_error e;
    CHECK_STATUS(tb_encode(&one, 1, 0, 2, NULL, &w, &nw), DACVOX_OK);
    if (!w) return;
    CHECK_STATUS(dacvox_blob_decode_cube(w, 3, -4, 5, 0, cells, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(n == 0 && strstr(e.message, "side"));
    CHECK_STATUS(dacvox_blob_decode_cube(w, 3, -4, 5, DACVOX_BUILD_MAX_BRICK_SIDE + 1, cells, &n, &e),
                 DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_decode_cube(NULL, 3, -4, 5, 2, cells, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_decode_cube(w, 3, -4, 5, 2, NULL, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_decode_cube(w, 3, -4, 5, 2, cells, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    /* the one voxel, at each corner of a 2^3 cube */
    CHECK_STATUS(dacvox_blob_decode_cube(w, 3, -4, 5, 2, cells, &n, NULL), DACVOX_OK);
    CHECK(n == 1 && cells[0] == 7);
    CHECK_STATUS(dacvox_blob_decode_cube(w, 2, -5, 4, 2, cells, &n, NULL), DACVOX_OK);
    CHECK(n == 1 && cells[7] == 7 && cells[0] == 0);
    dacvox_free(NULL, w);
}

int main(void)
{
    static const int32_t ZERO[3] = {0, 0, 0}, SHIFT[3] = {-1000, 5, -70001};
    uint8_t *cells = (uint8_t *)malloc(MAX_SIDE * MAX_SIDE * MAX_SIDE);
    tu_rng r;
    CHECK(cells != NULL);
    if (!cells) return tu_finish("test_blob_cube");
    tu_rng_seed(&r, 42);
    bad_arguments();
    generated(DACVOX_GEN_MENGER, 0, 3, ZERO, &r, cells);
    generated(DACVOX_GEN_COLOR_TEST, 0, 0, SHIFT, &r, cells);
    generated(DACVOX_GEN_TERRAIN, 40, 0, SHIFT, &r, cells);
    generated(DACVOX_GEN_SPHERE, 21, 0, ZERO, &r, cells);
    free(cells);
    return tu_finish("test_blob_cube");
}
