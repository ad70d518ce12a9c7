/* Same input, same bytes: encoding twice, shuffled input, materials in another order, and a
 * brick-streamed build against a voxel-stream build of the same cells. */
#include "harness.h"
#include "test_blob_common.h"

#include <string.h>

static int same_words(const uint32_t *a, size_t na, const uint32_t *b, size_t nb)
{
    return na == nb && a && b && memcmp(a, b, na * sizeof *a) == 0;
}

/* A brick function over a dense copy of a small scene (the cells of the extent). */
typedef struct dense {
    int32_t lo[3];
    uint32_t side[3];
    uint8_t *cells;
} dense;

static dacvox_status dense_brick(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side, uint8_t *cells,
                                 dacvox_brick_kind *kind, uint8_t *fill)
{
    const dense *d = (const dense *)user;
    uint32_t x, y, z, any = 0;
    (void)fill;
    for (z = 0; z < side; z++)
        for (y = 0; y < side; y++)
            for (x = 0; x < side; x++) {
                int64_t gx = (int64_t)x0 + x - d->lo[0], gy = (int64_t)y0 + y - d->lo[1], gz = (int64_t)z0 + z - d->lo[2];
                uint8_t c = 0;
                if (gx < d->side[0] && gy < d->side[1] && gz < d->side[2])
                    c = d->cells[(size_t)gx + d->side[0] * ((size_t)gy + d->side[1] * (size_t)gz)];
                cells[x + side * (y + side * z)] = c;
                any |= c;
            }
    *kind = any ? DACVOX_BRICK_DENSE : DACVOX_BRICK_EMPTY;
    return DACVOX_OK;
}

static void bricks_vs_voxels(const dacvox_voxel *v, size_t n, const char *name)
{
    dense d;
    int32_t hi[3];
    size_t i, nref;
    dacvox_voxel *ref = tb_reference(v, n, 0, &nref);
    int geometry;
    uint32_t leaf, brick;
    unsigned a;
    for (a = 0; a < 3; a++) {
        int32_t lo = 0, h = 0;
        for (i = 0; i < nref; i++) {
            int32_t c = a == 0 ? ref[i].x : a == 1 ? ref[i].y : ref[i].z;
            if (i == 0 || c < lo) lo = c;
            if (i == 0 || c > h) h = c;
        }
        d.lo[a] = lo;
        hi[a] = h;
        d.side[a] = (uint32_t)(h - lo + 1);
    }
    d.cells = (uint8_t *)calloc((size_t)d.side[0] * d.side[1] * d.side[2], 1);
    for (i = 0; i < nref; i++)
        d.cells[(size_t)(ref[i].x - d.lo[0]) +
                d.side[0] * ((size_t)(ref[i].y - d.lo[1]) + d.side[1] * (size_t)(ref[i].z - d.lo[2]))] = ref[i].c;
    for (geometry = 0; geometry < 2; geometry++)
        for (leaf = 2; leaf <= 4; leaf += 2)
            for (brick = leaf; brick <= 16; brick *= 2) {
                dacvox_build_options bo;
                dacvox_dag *dag = NULL;
                uint32_t *a_words = NULL, *b_words = NULL;
                size_t na = 0, nb = 0;
                dacvox_error e;
                dacvox_build_options_defaults(&bo);
                bo.geometry_only = geometry;
                bo.leaf_side = leaf;
                CHECK_STATUS(dacvox_blob_from_voxels(v, n, NULL, &bo, NULL, &a_words, &na, &e), DACVOX_OK);
                CHECK_STATUS(dacvox_dag_build_bricks(d.lo, hi, brick, dense_brick, &d, &bo, &dag, &e), DACVOX_OK);
                if (dag) CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, NULL, &b_words, &nb, &e), DACVOX_OK);
                CHECK_MSG(same_words(a_words, na, b_words, nb), "%s (%s, leaf %u, bricks of %u): brick build gives "
                          "other bytes (%lu vs %lu words)", name, geometry ? "geometry" : "colour", leaf, brick,
                          (unsigned long)nb, (unsigned long)na);
                dacvox_dag_destroy(dag);
                dacvox_free(NULL, a_words);
                dacvox_free(NULL, b_words);
            }
    free(d.cells);
    free(ref);
}

static void twice_and_shuffled(const dacvox_voxel *v, size_t n, tu_rng *r, const char *name)
{
    dacvox_voxel *shuffled = (dacvox_voxel *)malloc((n ? n : 1) * sizeof *shuffled);
    size_t i, nref;
    dacvox_voxel *ref = tb_reference(v, n, 0, &nref);
    int geometry;
    /* distinct cells only, so that the order cannot change which voxel of a cell wins */
    memcpy(shuffled, ref, nref * sizeof *ref);
    for (i = nref; i > 1; i--) {
        size_t j = tu_rng_below(r, (uint32_t)i);
        dacvox_voxel t = shuffled[i - 1];
        shuffled[i - 1] = shuffled[j];
        shuffled[j] = t;
    }
    for (geometry = 0; geometry < 2; geometry++) {
        uint32_t *a = NULL, *b = NULL, *c = NULL;
        size_t na = 0, nb = 0, nc = 0;
        CHECK_STATUS(tb_encode(ref, nref, geometry, 2, NULL, &a, &na), DACVOX_OK);
        CHECK_STATUS(tb_encode(ref, nref, geometry, 2, NULL, &b, &nb), DACVOX_OK);
        CHECK_STATUS(tb_encode(shuffled, nref, geometry, 2, NULL, &c, &nc), DACVOX_OK);
        CHECK_MSG(same_words(a, na, b, nb), "%s: two encodings differ", name);
        CHECK_MSG(same_words(a, na, c, nc), "%s: shuffled input gives other bytes", name);
        dacvox_free(NULL, a);
        dacvox_free(NULL, b);
        dacvox_free(NULL, c);
    }
    free(shuffled);
    free(ref);
}

/* Materials given in another order are stored in the same order (by palette index). */
static void materials_order(void)
{
    dacvox_voxel v[3] = {{0, 0, 0, 3, {0, 0, 0}}, {1, 0, 0, 9, {0, 0, 0}}, {0, 1, 0, 200, {0, 0, 0}}};
    dacvox_material m[3], rev[3];
    dacvox_dag *dag = NULL;
    dacvox_error e;
    uint32_t *a = NULL, *b = NULL;
    size_t na = 0, nb = 0, i;
    memset(m, 0, sizeof m);
    m[0].index = 3;
    m[0].type = DACVOX_MATERIAL_METAL;
    m[0].metal = 0.5f;
    m[1].index = 9;
    m[1].type = DACVOX_MATERIAL_GLASS;
    m[1].ior = 1.5f;
    m[2].index = 200;
    m[2].type = DACVOX_MATERIAL_EMIT;
    m[2].emit = 2.0f;
    for (i = 0; i < 3; i++) rev[i] = m[2 - i];
    CHECK_STATUS(dacvox_dag_build_voxels(v, 3, NULL, &dag, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, m, 3, NULL, &a, &na, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, rev, 3, NULL, &b, &nb, &e), DACVOX_OK);
    CHECK(same_words(a, na, b, nb));
    dacvox_dag_destroy(dag);
    dacvox_free(NULL, a);
    dacvox_free(NULL, b);
}

static void generated(dacvox_generator_kind kind, uint32_t size_or_level, tu_rng *r)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_error e;
    const char *name;
    dacvox_generator_defaults(&g, kind);
    if (kind == DACVOX_GEN_MENGER) g.level = size_or_level;
    else g.size = size_or_level;
    name = dacvox_generator_kind_name(kind);
    CHECK_STATUS(dacvox_generate_voxels(&g, &v, &n, &e), DACVOX_OK);
    twice_and_shuffled(v, (size_t)n, r, name);
    bricks_vs_voxels(v, (size_t)n, name);
    dacvox_free(NULL, v);
}

int main(void)
{
    tu_rng r;
    dacvox_voxel *v;
    tu_rng_seed(&r, 7);
    v = tb_random_voxels(&r, 500, -30, 50, 40);
    twice_and_shuffled(v, 500, &r, "random");
    bricks_vs_voxels(v, 500, "random");
    free(v);
    generated(DACVOX_GEN_MENGER, 3, &r);
    generated(DACVOX_GEN_SPHERE, 30, &r);
    generated(DACVOX_GEN_TERRAIN, 32, &r);
    generated(DACVOX_GEN_COLOR_TEST, 16, &r);
    materials_order();
    return tu_finish("test_blob_determinism");
}
