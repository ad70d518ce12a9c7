/* Allocation failure and memory limits: failing the Nth allocation of a small build, for every N,
 * gives DACVOX_ERROR_OUT_OF_MEMORY and leaks nothing; a brick add of any kind (brick DAGs too)
 * that fails leaves the builder able to go on and still reach the right DAG; max_memory gives
 * DACVOX_ERROR_LIMIT and bounds the peak. */
#include "test_dag_ref.h"

#include <stdlib.h>
#include <string.h>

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

static size_t small_scene(dacvox_voxel *v, tu_rng *r)
{
    size_t n = 0;
    int32_t x, y, z;
    for (z = -3; z < 9; z++)
        for (y = 0; y < 10; y++)
            for (x = 5; x < 16; x++)
                if (tu_rng_below(r, 4) == 0 || z < -1) v[n++] = vox(x, y, z, (uint8_t)(1 + tu_rng_below(r, 3)));
    return n;
}

static void voxel_build_failures(const dacvox_voxel *v, size_t n)
{
    static const uint32_t leaf_sides[] = {1, 2, 4};
    size_t k;
    for (k = 0; k < 6; k++) {
        dacvox_build_options o;
        dacvox_dag *good = NULL;
        uint64_t fail_at;
        int finished = 0;
        dacvox_build_options_defaults(&o);
        o.leaf_side = leaf_sides[k % 3];
        o.geometry_only = (int)(k / 3);
        CHECK_STATUS(dacvox_dag_build_voxels(v, n, &o, &good, NULL), DACVOX_OK);
        for (fail_at = 1; !finished && fail_at < 100000; fail_at++) {
            tu_alloc ta;
            dacvox_dag *dag = NULL;
            dacvox_error e;
            dacvox_status s;
            tu_alloc_init(&ta, fail_at);
            o.allocator = &ta.a;
            s = dacvox_dag_build_voxels(v, n, &o, &dag, &e);
            if (s == DACVOX_OK) {
                finished = 1;
                CHECK(ta.calls < fail_at && good && ref_same_dag(dag, good));
                dacvox_dag_destroy(dag);
            } else {
                CHECK_MSG(s == DACVOX_ERROR_OUT_OF_MEMORY && dag == NULL && strlen(e.message) > 0,
                          "fail at %llu: %s", (unsigned long long)fail_at, dacvox_status_string(s));
            }
            CHECK_MSG(ta.live == 0, "fail at %llu: %lld blocks leaked", (unsigned long long)fail_at, (long long)ta.live);
        }
        CHECK(finished);
        o.allocator = NULL;
        dacvox_dag_destroy(good);
    }
}

/* A brick DAG for the corner (0, 0, 8), cut by the extent to z = 8: built beforehand, merged
 * by run_bricks. */
static dacvox_dag *corner_dag;

/* The brick sequence of the builder test below: dense, sparse, uniform, uniform cut by the
 * extent, dense cut by the extent, a brick DAG; extent 20 x 17 x 9 with bricks of 8. */
static dacvox_status run_bricks(dacvox_dag_builder *bd, const uint8_t *dense, const dacvox_voxel *sparse, size_t ns,
                                int step)
{
    switch (step) {
    case 0: return dacvox_dag_builder_add_dense(bd, 0, 0, 0, dense, NULL);
    case 1: return dacvox_dag_builder_add_sparse(bd, 8, 0, 0, sparse, ns, NULL);
    case 2: return dacvox_dag_builder_add_uniform(bd, 0, 8, 0, 4, NULL);
    case 3: return dacvox_dag_builder_add_uniform(bd, 16, 16, 8, 5, NULL);
    case 4: return dacvox_dag_builder_add_dense(bd, 16, 0, 8, dense, NULL);
    default: return dacvox_dag_builder_add_dag(bd, 0, 0, 8, corner_dag, NULL);
    }
}
#define BRICK_STEPS 6

static void builder_failures(void)
{
    const int32_t lo[3] = {0, 0, 0}, hi[3] = {19, 16, 8};
    uint8_t dense[512];
    dacvox_voxel sparse[40];
    size_t i, ns = 0;
    dacvox_build_options o;
    dacvox_dag *good = NULL;
    dacvox_dag_builder *bd = NULL;
    uint64_t fail_at;
    int step, finished = 0;

    for (i = 0; i < sizeof dense; i++) dense[i] = (uint8_t)(i % 7 == 0 ? 0 : 1 + i % 3);
    for (i = 0; i < 40; i++) sparse[ns++] = vox(8 + (int32_t)(i % 8), (int32_t)(i / 8), (int32_t)(i % 5), (uint8_t)(1 + i % 2));
    dacvox_build_options_defaults(&o);
    {
        const int32_t clo[3] = {0, 0, 8}, chi[3] = {7, 7, 8};
        dacvox_dag_builder *sub = NULL;
        CHECK_STATUS(dacvox_dag_builder_create(clo, chi, 8, &o, &sub, NULL), DACVOX_OK);
        if (sub) {
            CHECK_STATUS(dacvox_dag_builder_add_dense(sub, 0, 0, 8, dense, NULL), DACVOX_OK);
            CHECK_STATUS(dacvox_dag_builder_finish(sub, &corner_dag, NULL), DACVOX_OK);
            dacvox_dag_builder_destroy(sub);
        }
    }
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 8, &o, &bd, NULL), DACVOX_OK);
    for (step = 0; bd && step < BRICK_STEPS; step++) CHECK_STATUS(run_bricks(bd, dense, sparse, ns, step), DACVOX_OK);
    if (bd) CHECK_STATUS(dacvox_dag_builder_finish(bd, &good, NULL), DACVOX_OK);
    dacvox_dag_builder_destroy(bd);

    for (fail_at = 1; !finished && fail_at < 100000; fail_at++) {
        tu_alloc ta;
        dacvox_dag *dag = NULL;
        dacvox_status s;
        int failed_once = 0;
        tu_alloc_init(&ta, fail_at);
        o.allocator = &ta.a;
        bd = NULL;
        s = dacvox_dag_builder_create(lo, hi, 8, &o, &bd, NULL);
        if (s != DACVOX_OK) {
            CHECK(s == DACVOX_ERROR_OUT_OF_MEMORY && bd == NULL && ta.live == 0);
            continue;
        }
        for (step = 0; step < BRICK_STEPS; step++) {
            s = run_bricks(bd, dense, sparse, ns, step);
            if (s != DACVOX_OK) {
                /* The builder holds the same bricks as before: retry without failures. */
                CHECK(s == DACVOX_ERROR_OUT_OF_MEMORY);
                failed_once = 1;
                ta.fail_at = 0;
                CHECK_STATUS(run_bricks(bd, dense, sparse, ns, step), DACVOX_OK);
            }
        }
        s = dacvox_dag_builder_finish(bd, &dag, NULL);
        if (s == DACVOX_OK) {
            CHECK(good && ref_same_dag(dag, good));
            if (!failed_once && ta.fail_at) finished = 1;
        } else {
            CHECK(s == DACVOX_ERROR_OUT_OF_MEMORY && dag == NULL);
        }
        dacvox_dag_builder_destroy(bd);
        dacvox_dag_destroy(dag);
        CHECK_MSG(ta.live == 0, "fail at %llu: %lld blocks leaked", (unsigned long long)fail_at, (long long)ta.live);
    }
    CHECK(finished);
    dacvox_dag_destroy(good);
    dacvox_dag_destroy(corner_dag);
}

/* dacvox_dag_build_bricks and the reference decoder under failing allocations. */
static dacvox_status checker(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side, uint8_t *cells,
                             dacvox_brick_kind *kind, uint8_t *fill)
{
    uint32_t x, y, z;
    (void)user;
    (void)z0;
    if (x0 == 0 && y0 == 0) {
        *kind = DACVOX_BRICK_FULL;
        *fill = 3;
        return DACVOX_OK;
    }
    for (z = 0; z < side; z++)
        for (y = 0; y < side; y++)
            for (x = 0; x < side; x++)
                cells[x + side * (y + side * z)] = (uint8_t)(((uint32_t)x0 + x + y + z) % 3 == 0 ? 1 + z % 2 : 0);
    *kind = DACVOX_BRICK_DENSE;
    return DACVOX_OK;
}

static void one_call_and_decode_failures(void)
{
    const int32_t lo[3] = {0, 0, 0}, hi[3] = {23, 15, 9};
    dacvox_build_options o;
    uint64_t fail_at;
    int finished = 0;
    dacvox_dag *good = NULL;
    dacvox_build_options_defaults(&o);
    CHECK_STATUS(dacvox_dag_build_bricks(lo, hi, 8, checker, NULL, &o, &good, NULL), DACVOX_OK);
    for (fail_at = 1; !finished && fail_at < 100000; fail_at++) {
        tu_alloc ta;
        dacvox_dag *dag = NULL;
        dacvox_status s;
        tu_alloc_init(&ta, fail_at);
        o.allocator = &ta.a;
        s = dacvox_dag_build_bricks(lo, hi, 8, checker, NULL, &o, &dag, NULL);
        if (s == DACVOX_OK) {
            finished = ta.calls < fail_at;
            CHECK(good && ref_same_dag(dag, good));
        } else {
            CHECK(s == DACVOX_ERROR_OUT_OF_MEMORY && dag == NULL);
        }
        dacvox_dag_destroy(dag);
        CHECK(ta.live == 0);
    }
    CHECK(finished);
    for (fail_at = 1; good && fail_at <= 5; fail_at++) { /* its five arrays */
        tu_alloc ta;
        dacvox_voxel *v = NULL;
        size_t n = 0;
        tu_alloc_init(&ta, fail_at);
        CHECK_STATUS(dv_dag_decode_voxels(good, &ta.a, &v, &n, NULL), DACVOX_ERROR_OUT_OF_MEMORY);
        CHECK(v == NULL && ta.live == 0);
    }
    dacvox_dag_destroy(good);
}

static void memory_limits(const dacvox_voxel *v, size_t n)
{
    dacvox_build_options o;
    dacvox_dag *dag = NULL, *big = NULL;
    dacvox_dag_builder *bd = NULL;
    dacvox_error e;
    uint64_t peak, limit;
    tu_alloc ta;
    const int32_t lo[3] = {0, 0, 0}, hi[3] = {1023, 1023, 1023};
    uint8_t cells[4096];

    dacvox_build_options_defaults(&o);
    CHECK_STATUS(dacvox_dag_build_voxels(v, n, &o, &big, NULL), DACVOX_OK);
    if (!big) return;
    peak = dacvox_dag_build_peak_bytes(big);
    CHECK(peak > 0 && peak >= dacvox_dag_memory_bytes(big));
    dacvox_dag_destroy(big);

    /* Any limit below the peak fails with LIMIT; the peak itself is enough. */
    for (limit = 64; limit < peak; limit = limit * 3 / 2) {
        o.max_memory = limit;
        CHECK_STATUS(dacvox_dag_build_voxels(v, n, &o, &dag, &e), DACVOX_ERROR_LIMIT);
        CHECK(dag == NULL && strstr(e.message, "max_memory") != NULL);
    }
    o.max_memory = peak;
    CHECK_STATUS(dacvox_dag_build_voxels(v, n, &o, &dag, &e), DACVOX_OK);
    CHECK(dag && dacvox_dag_build_peak_bytes(dag) <= peak);
    dacvox_dag_destroy(dag);

    /* A builder whose bricks outgrow the limit: the add fails with LIMIT, the builder goes on. */
    memset(cells, 0, sizeof cells);
    tu_alloc_init(&ta, 0);
    o.allocator = &ta.a;
    o.max_memory = 64 * 1024;
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 16, &o, &bd, &e), DACVOX_OK);
    if (bd) {
        dacvox_status s = DACVOX_OK;
        uint32_t i;
        for (i = 0; i < 4096 && s == DACVOX_OK; i++) {
            /* Distinct bricks: cell i set, so every brick adds new nodes. */
            memset(cells, 0, sizeof cells);
            cells[i] = 1;
            cells[(i * 7) % 4096] = 2;
            s = dacvox_dag_builder_add_dense(bd, (int32_t)(i % 64) * 16, (int32_t)(i / 64) * 16, 0, cells, &e);
        }
        CHECK(s == DACVOX_ERROR_LIMIT && strstr(e.message, "max_memory") != NULL);
        CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, 0, 0, 512, 0, &e), DACVOX_OK);
        dacvox_dag_builder_destroy(bd);
    }
    CHECK(ta.live == 0);
}

int main(void)
{
    tu_rng r;
    dacvox_voxel *v = (dacvox_voxel *)malloc(2000 * sizeof *v);
    size_t n;
    tu_rng_seed(&r, 77);
    n = small_scene(v, &r);
    voxel_build_failures(v, n);
    builder_failures();
    one_call_and_decode_failures();
    memory_limits(v, n);
    free(v);
    return tu_finish("test_dag_alloc");
}
