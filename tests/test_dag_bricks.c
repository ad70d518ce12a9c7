/* Brick-streamed builds: bricks in random order and of random kinds (dense, sparse, uniform,
 * empty, cut by the extent, larger than the root) give the same DAG, bit for bit, as the
 * voxel-stream build of the same cells, which proves the canonical numbering; the one-call form
 * over a brick function, its progress and cancel; FULL bricks in O(levels); misuse. */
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

/* A scene on the extent [lo, lo + size): grid[x + sx * (y + sy * z)], 0 empty. */
typedef struct scene {
    int32_t lo[3];
    uint32_t size[3];
    uint8_t *grid;
} scene;

static uint8_t scene_at(const scene *s, int64_t x, int64_t y, int64_t z)
{
    x -= s->lo[0];
    y -= s->lo[1];
    z -= s->lo[2];
    if (x < 0 || y < 0 || z < 0 || x >= s->size[0] || y >= s->size[1] || z >= s->size[2]) return 0;
    return s->grid[(size_t)x + s->size[0] * ((size_t)y + (size_t)s->size[1] * (size_t)z)];
}

/* Boxes of one colour (so that whole bricks are uniform), some noise, and both extent corners
 * set so that the voxels' bounding box is the extent. */
static void scene_random(scene *s, tu_rng *r, uint32_t max_side)
{
    uint32_t a, i, boxes = 1 + tu_rng_below(r, 6);
    size_t n;
    for (a = 0; a < 3; a++) {
        s->size[a] = 1 + tu_rng_below(r, max_side);
        s->lo[a] = (int32_t)tu_rng_below(r, 4001) - 2000;
    }
    n = (size_t)s->size[0] * s->size[1] * s->size[2];
    s->grid = (uint8_t *)calloc(n, 1);
    for (i = 0; i < boxes; i++) {
        uint32_t b0[3], b1[3], x, y, z;
        uint8_t c = (uint8_t)(1 + tu_rng_below(r, 3));
        for (a = 0; a < 3; a++) {
            b0[a] = tu_rng_below(r, s->size[a]);
            b1[a] = b0[a] + tu_rng_below(r, s->size[a] - b0[a]);
        }
        for (z = b0[2]; z <= b1[2]; z++)
            for (y = b0[1]; y <= b1[1]; y++)
                for (x = b0[0]; x <= b1[0]; x++) s->grid[x + s->size[0] * (y + (size_t)s->size[1] * z)] = c;
    }
    for (i = 0; i < n / 50; i++) s->grid[tu_rng_below(r, (uint32_t)n)] = (uint8_t)(1 + tu_rng_below(r, 255));
    s->grid[0] = 7;
    s->grid[n - 1] = 8;
}

static dacvox_voxel *scene_voxels(const scene *s, size_t *n)
{
    size_t i, total = (size_t)s->size[0] * s->size[1] * s->size[2], m = 0;
    dacvox_voxel *v = (dacvox_voxel *)malloc((total ? total : 1) * sizeof *v);
    for (i = 0; i < total; i++)
        if (s->grid[i]) {
            uint32_t x = (uint32_t)(i % s->size[0]), y = (uint32_t)(i / s->size[0] % s->size[1]),
                     z = (uint32_t)(i / s->size[0] / s->size[1]);
            v[m++] = vox(s->lo[0] + (int32_t)x, s->lo[1] + (int32_t)y, s->lo[2] + (int32_t)z, s->grid[i]);
        }
    *n = m;
    return v;
}

static void options_for(dacvox_build_options *o, uint32_t leaf_side, int geometry_only)
{
    dacvox_build_options_defaults(o);
    o->leaf_side = leaf_side;
    o->geometry_only = geometry_only;
}

/* The kind of the builder under test (the brick DAGs of case 3 must match it), and a forced
 * choice of how add_brick adds (-1: random). */
static uint32_t current_leaf_side;
static int current_geometry;
static int force_case = -1;

/* Adds the brick at corner p in a randomly chosen but equivalent form. */
static dacvox_status add_brick(dacvox_dag_builder *bd, const scene *s, const int32_t p[3], uint32_t side, tu_rng *r)
{
    size_t cells = (size_t)side * side * side, i, n = 0;
    uint8_t *dense = (uint8_t *)malloc(cells), first = 0;
    int uniform = 1, any = 0;
    dacvox_status st;
    for (i = 0; i < cells; i++) {
        int64_t x = p[0] + (int64_t)(i % side), y = p[1] + (int64_t)(i / side % side), z = p[2] + (int64_t)(i / side / side);
        int in = x <= (int64_t)s->lo[0] + s->size[0] - 1 && y <= (int64_t)s->lo[1] + s->size[1] - 1 &&
                 z <= (int64_t)s->lo[2] + s->size[2] - 1;
        uint8_t c = scene_at(s, x, y, z);
        if (in) {
            if (!any && !n) first = c;
            if (c != first) uniform = 0;
            n += c != 0;
            any = 1;
        }
        /* Cells outside the extent are dropped by the builder: put junk there. */
        dense[i] = in ? c : (uint8_t)(tu_rng_below(r, 2) ? 0 : 99);
    }
    switch (force_case >= 0 ? (uint32_t)force_case : tu_rng_below(r, 4)) {
    case 3: {
        /* Built on its own, as a worker would: a builder over the brick's part of the extent. */
        dacvox_build_options o;
        dacvox_dag_builder *sub = NULL;
        dacvox_dag *dag = NULL;
        int32_t hi[3];
        int a;
        for (a = 0; a < 3; a++) {
            int64_t end = (int64_t)p[a] + side - 1, last = (int64_t)s->lo[a] + s->size[a] - 1;
            hi[a] = (int32_t)(end < last ? end : last);
        }
        dacvox_build_options_defaults(&o);
        o.leaf_side = current_leaf_side;
        o.geometry_only = current_geometry;
        st = dacvox_dag_builder_create(p, hi, side, &o, &sub, NULL);
        if (st == DACVOX_OK) st = dacvox_dag_builder_add_dense(sub, p[0], p[1], p[2], dense, NULL);
        if (st == DACVOX_OK) st = dacvox_dag_builder_finish(sub, &dag, NULL);
        if (st == DACVOX_OK) st = dacvox_dag_builder_add_dag(bd, p[0], p[1], p[2], dag, NULL);
        dacvox_dag_destroy(dag);
        dacvox_dag_builder_destroy(sub);
        break;
    }
    case 0:
        if (uniform) {
            st = dacvox_dag_builder_add_uniform(bd, p[0], p[1], p[2], first, NULL);
            break;
        }
        /* fall through */
    case 1:
        st = dacvox_dag_builder_add_dense(bd, p[0], p[1], p[2], dense, NULL);
        break;
    default: {
        /* Occupied cells in random order, some given twice with a wrong colour first. */
        dacvox_voxel *v = (dacvox_voxel *)malloc((2 * cells + 1) * sizeof *v);
        size_t m = 0, j;
        for (i = 0; i < cells; i++) {
            uint32_t x = (uint32_t)(i % side), y = (uint32_t)(i / side % side), z = (uint32_t)(i / side / side);
            if (!dense[i]) continue;
            if (tu_rng_below(r, 8) == 0) v[m++] = vox(p[0] + (int32_t)x, p[1] + (int32_t)y, p[2] + (int32_t)z, 77);
            v[m++] = vox(p[0] + (int32_t)x, p[1] + (int32_t)y, p[2] + (int32_t)z, dense[i]);
        }
        /* Shuffle while keeping each cell's right colour after its wrong one: swap only
         * neighbours of different cells. */
        for (j = 0; j + 1 < m; j++)
            if (tu_rng_below(r, 2) && (v[j].x != v[j + 1].x || v[j].y != v[j + 1].y || v[j].z != v[j + 1].z)) {
                dacvox_voxel t = v[j];
                v[j] = v[j + 1];
                v[j + 1] = t;
            }
        st = dacvox_dag_builder_add_sparse(bd, p[0], p[1], p[2], v, m, NULL);
        free(v);
    }
    }
    free(dense);
    return st;
}

/* All bricks of the extent in random order through the builder; must equal the voxel build. */
static void check_bricks(const scene *s, uint32_t side, uint32_t leaf_side, int geometry_only, tu_rng *r)
{
    dacvox_build_options o;
    dacvox_dag_builder *bd = NULL;
    dacvox_dag *from_bricks = NULL, *from_voxels = NULL;
    int32_t hi[3];
    uint32_t per[3], a, i, total;
    uint32_t *order;
    size_t nv;
    dacvox_voxel *v = scene_voxels(s, &nv);
    dacvox_error e;

    options_for(&o, leaf_side, geometry_only);
    current_leaf_side = leaf_side;
    current_geometry = geometry_only;
    for (a = 0; a < 3; a++) {
        hi[a] = s->lo[a] + (int32_t)s->size[a] - 1;
        per[a] = (s->size[a] + side - 1) / side;
    }
    total = per[0] * per[1] * per[2];
    order = (uint32_t *)malloc(total * sizeof *order);
    for (i = 0; i < total; i++) order[i] = i;
    for (i = total; i > 1; i--) {
        uint32_t j = tu_rng_below(r, i), t = order[i - 1];
        order[i - 1] = order[j];
        order[j] = t;
    }
    CHECK_STATUS(dacvox_dag_builder_create(s->lo, hi, side, &o, &bd, &e), DACVOX_OK);
    for (i = 0; bd && i < total; i++) {
        uint32_t b = order[i];
        const int32_t p[3] = {s->lo[0] + (int32_t)(b % per[0] * side), s->lo[1] + (int32_t)(b / per[0] % per[1] * side),
                              s->lo[2] + (int32_t)(b / per[0] / per[1] * side)};
        if (tu_rng_below(r, 4) == 0) {
            /* An empty-looking add of a brick that may hold voxels elsewhere would be wrong, so
             * only skip bricks the scene leaves empty, or add them as EMPTY. */
            int empty = 1;
            uint32_t x, y, z;
            for (z = 0; z < side && empty; z++)
                for (y = 0; y < side && empty; y++)
                    for (x = 0; x < side && empty; x++) empty = !scene_at(s, p[0] + (int64_t)x, p[1] + (int64_t)y, p[2] + (int64_t)z);
            if (empty) {
                if (tu_rng_below(r, 2)) CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, p[0], p[1], p[2], 0, NULL), DACVOX_OK);
                continue;
            }
        }
        CHECK_STATUS(add_brick(bd, s, p, side, r), DACVOX_OK);
    }
    if (bd) {
        CHECK_STATUS(dacvox_dag_builder_finish(bd, &from_bricks, &e), DACVOX_OK);
        dacvox_dag_builder_destroy(bd);
    }
    CHECK_STATUS(dacvox_dag_build_voxels(v, nv, &o, &from_voxels, NULL), DACVOX_OK);
    if (from_bricks && from_voxels) {
        ref_grid g;
        ref_dag rd;
        CHECK_MSG(ref_same_dag(from_bricks, from_voxels), "extent %ux%ux%u brick %u leaf %u %s: brick DAG differs",
                  s->size[0], s->size[1], s->size[2], side, leaf_side, geometry_only ? "geometry" : "colour");
        ref_grid_from_voxels(&g, v, nv, leaf_side == 4 ? 2u : leaf_side == 2 ? 1u : 0u, geometry_only);
        ref_dag_build(&rd, &g, leaf_side == 4 ? 2u : leaf_side == 2 ? 1u : 0u);
        CHECK(ref_check_dag(from_bricks, &rd, "bricks") == 0);
        ref_dag_free(&rd);
        ref_grid_free(&g);
    }
    dacvox_dag_destroy(from_bricks);
    dacvox_dag_destroy(from_voxels);
    free(order);
    free(v);
}

/* Every brick as a DAG of its own: corner bricks cut small on every axis have a root cube below
 * the brick's, so the merge wraps them in single-child nodes. */
static void all_bricks_as_dags(tu_rng *r)
{
    scene s;
    uint32_t leaf;
    s.lo[0] = -40;
    s.lo[1] = 7;
    s.lo[2] = 1000;
    s.size[0] = 20;
    s.size[1] = 21;
    s.size[2] = 19;
    s.grid = (uint8_t *)malloc(20 * 21 * 19);
    force_case = 3;
    for (leaf = 1; leaf <= 4; leaf *= 2) {
        size_t i;
        for (i = 0; i < 20 * 21 * 19; i++) s.grid[i] = (uint8_t)(tu_rng_below(r, 3) ? 0 : 1 + tu_rng_below(r, 2));
        s.grid[0] = 1;
        s.grid[20 * 21 * 19 - 1] = 2;
        check_bricks(&s, 16, leaf, leaf == 2, r);
    }
    force_case = -1;
    free(s.grid);
}

static void random_brick_scenes(tu_rng *r)
{
    static const uint32_t leaf_sides[] = {1, 2, 4};
    int t;
    for (t = 0; t < 36; t++) {
        scene s;
        uint32_t leaf = leaf_sides[t % 3], side = leaf << tu_rng_below(r, 4);
        scene_random(&s, r, t % 6 == 0 ? 48 : 20);
        check_bricks(&s, side, leaf, t % 2, r);
        free(s.grid);
    }
}

/* ---- the one-call form ---- */

typedef struct grid_fn {
    const scene *s;
    uint64_t calls;
    uint64_t fail_at; /* answer DACVOX_ERROR_IO on this call (1-based), 0 = never */
} grid_fn;

static dacvox_status from_grid(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side, uint8_t *cells,
                               dacvox_brick_kind *kind, uint8_t *fill)
{
    grid_fn *g = (grid_fn *)user;
    uint32_t x, y, z;
    int uniform = 1;
    g->calls++;
    if (g->fail_at && g->calls == g->fail_at) return DACVOX_ERROR_IO;
    for (z = 0; z < side; z++)
        for (y = 0; y < side; y++)
            for (x = 0; x < side; x++) {
                uint8_t c = scene_at(g->s, x0 + (int64_t)x, y0 + (int64_t)y, z0 + (int64_t)z);
                cells[x + side * (y + (size_t)side * z)] = c;
                if (c != cells[0]) uniform = 0;
            }
    if (uniform) {
        *kind = cells[0] ? DACVOX_BRICK_FULL : DACVOX_BRICK_EMPTY;
        *fill = cells[0];
    } else {
        *kind = DACVOX_BRICK_DENSE;
    }
    return DACVOX_OK;
}

typedef struct progress_log {
    uint64_t last_done, total, calls, cancel_at;
    int monotonic;
} progress_log;

static int on_progress(void *user, uint64_t done, uint64_t total)
{
    progress_log *p = (progress_log *)user;
    p->monotonic &= done == p->last_done + 1 && done <= total;
    p->last_done = done;
    p->total = total;
    p->calls++;
    return p->cancel_at && done >= p->cancel_at;
}

static void one_call(tu_rng *r)
{
    scene s;
    int32_t hi[3];
    dacvox_build_options o;
    dacvox_dag *a = NULL, *b = NULL;
    grid_fn g;
    progress_log pl;
    size_t nv;
    dacvox_voxel *v;
    tu_alloc ta;
    dacvox_error e;
    int ax;

    scene_random(&s, r, 40);
    for (ax = 0; ax < 3; ax++) hi[ax] = s.lo[ax] + (int32_t)s.size[ax] - 1;
    v = scene_voxels(&s, &nv);
    options_for(&o, 2, 0);
    memset(&pl, 0, sizeof pl);
    pl.monotonic = 1;
    o.progress = on_progress;
    o.progress_user = &pl;
    g.s = &s;
    g.calls = 0;
    g.fail_at = 0;
    CHECK_STATUS(dacvox_dag_build_bricks(s.lo, hi, 8, from_grid, &g, &o, &a, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_build_voxels(v, nv, &o, &b, NULL), DACVOX_OK);
    CHECK(a && b && ref_same_dag(a, b));
    CHECK(pl.monotonic && pl.calls == g.calls && pl.last_done == pl.total);
    CHECK(pl.total == (uint64_t)((s.size[0] + 7) / 8) * ((s.size[1] + 7) / 8) * ((s.size[2] + 7) / 8));
    dacvox_dag_destroy(a);
    dacvox_dag_destroy(b);

    /* Cancel after 3 bricks; a failing brick function; nothing leaks either way. */
    tu_alloc_init(&ta, 0);
    o.allocator = &ta.a;
    memset(&pl, 0, sizeof pl);
    pl.monotonic = 1;
    pl.cancel_at = 3;
    a = (dacvox_dag *)&o;
    CHECK_STATUS(dacvox_dag_build_bricks(s.lo, hi, 4, from_grid, &g, &o, &a, &e), DACVOX_ERROR_CANCELLED);
    CHECK(a == NULL && pl.calls == 3 && ta.live == 0);
    o.progress = NULL;
    g.calls = 0;
    g.fail_at = 2;
    CHECK_STATUS(dacvox_dag_build_bricks(s.lo, hi, 4, from_grid, &g, &o, &a, &e), DACVOX_ERROR_IO);
    CHECK(a == NULL && ta.live == 0 && strstr(e.message, "brick function") != NULL);
    CHECK_STATUS(dacvox_dag_build_bricks(s.lo, hi, 4, NULL, &g, &o, &a, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    {
        /* 2^21 cells a side in bricks of 2: 2^60 brick calls would never end. */
        const int32_t big_lo[3] = {0, 0, 0}, big_hi[3] = {(1 << 21) - 1, (1 << 21) - 1, (1 << 21) - 1};
        g.fail_at = 0;
        CHECK_STATUS(dacvox_dag_build_bricks(big_lo, big_hi, 2, from_grid, &g, &o, &a, &e), DACVOX_ERROR_LIMIT);
        CHECK(a == NULL && ta.live == 0 && strstr(e.message, "larger bricks") != NULL);
    }
    free(v);
    free(s.grid);
}

/* ---- big uniform bricks: O(levels), and the box path for bricks cut by the extent ---- */

static void uniform_bricks(void)
{
    const int32_t lo[3] = {-1048576, -1048576, -1048576}, hi[3] = {1048575, 1048575, 1048575};
    dacvox_build_options o;
    dacvox_dag_builder *bd = NULL;
    dacvox_dag *dag = NULL;
    uint32_t d;

    /* Extent 2^21 per axis, bricks of 1024: L = 21, bricks at depth 11. */
    options_for(&o, 2, 0);
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 1024, &o, &bd, NULL), DACVOX_OK);
    if (!bd) return;
    CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, lo[0], lo[1], lo[2], 5, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, lo[0] + 1024, lo[1], lo[2], 5, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, 0, 0, 0, 6, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, 1024, 2048, -1024, 0, NULL), DACVOX_OK); /* empty */
    CHECK_STATUS(dacvox_dag_builder_finish(bd, &dag, NULL), DACVOX_OK);
    dacvox_dag_builder_destroy(bd);
    if (!dag) return;
    CHECK(dag->levels == 21 && dag->inner_levels == 20);
    CHECK(dag->voxel_count == 3ull << 30);
    /* Root: one node. Below, each level holds at most: the path nodes to the two corners and the
     * full node of each colour - 2 or 3 per level, never anything like the voxel count. */
    CHECK(dag->level[0].count == 1);
    for (d = 1; d < dag->inner_levels; d++) CHECK(dag->level[d].count <= 3);
    CHECK(dag->leaf_count == 2); /* full of 5, full of 6 */
    CHECK(dv_dag_lookup(dag, lo[0], lo[1], lo[2]) == 5 && dv_dag_lookup(dag, lo[0] + 2047, lo[1] + 1023, lo[2]) == 5);
    CHECK(dv_dag_lookup(dag, 1023, 1023, 1023) == 6 && dv_dag_lookup(dag, 1024, 0, 0) == 0);
    CHECK(dv_dag_lookup(dag, -1, 0, 0) == 0 && dv_dag_lookup(dag, lo[0] + 2048, lo[1], lo[2]) == 0);
    dacvox_dag_destroy(dag);

    /* One FULL brick of 1024 cut by an extent of 1000 x 7 x 999: the box path. */
    {
        const int32_t lo2[3] = {10, 20, 30}, hi2[3] = {1009, 26, 1028};
        uint32_t leaf;
        for (leaf = 1; leaf <= 4; leaf *= 2) {
            options_for(&o, leaf, leaf == 2);
            bd = NULL;
            dag = NULL;
            CHECK_STATUS(dacvox_dag_builder_create(lo2, hi2, 1024, &o, &bd, NULL), DACVOX_OK);
            if (!bd) continue;
            CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, 10, 20, 30, 9, NULL), DACVOX_OK);
            CHECK_STATUS(dacvox_dag_builder_finish(bd, &dag, NULL), DACVOX_OK);
            dacvox_dag_builder_destroy(bd);
            if (!dag) continue;
            CHECK(dag->levels == 10 && dag->voxel_count == 1000ull * 7 * 999);
            CHECK(dag->bbox_min[0] == 10 && dag->bbox_max[0] == 1009 && dag->bbox_max[1] == 26 && dag->bbox_max[2] == 1028);
            CHECK(dv_dag_lookup(dag, 1009, 26, 1028) == (leaf == 2 ? 1 : 9));
            CHECK(dv_dag_lookup(dag, 1010, 26, 1028) == 0 && dv_dag_lookup(dag, 1009, 27, 1028) == 0);
            CHECK(dv_dag_lookup(dag, 500, 21, 31) != 0);
            dacvox_dag_destroy(dag);
        }
    }
}

/* A brick larger than the root cube: one brick, cut to the extent. */
static void brick_larger_than_root(tu_rng *r)
{
    scene s;
    uint32_t leaf;
    s.lo[0] = -4;
    s.lo[1] = 9;
    s.lo[2] = 0;
    s.size[0] = 5;
    s.size[1] = 3;
    s.size[2] = 2;
    s.grid = (uint8_t *)calloc(30, 1);
    s.grid[0] = 1;
    s.grid[29] = 2;
    s.grid[7] = 3;
    for (leaf = 1; leaf <= 4; leaf *= 2) check_bricks(&s, 64, leaf, 0, r);
    free(s.grid);
}

static void misuse(void)
{
    const int32_t lo[3] = {0, 0, 0}, hi[3] = {63, 31, 15}, neg[3] = {-1, 0, 0};
    const int32_t huge_lo[3] = {0, 0, 0}, huge_hi[3] = {1 << 21, 0, 0};
    dacvox_build_options o;
    dacvox_dag_builder *bd = NULL;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    uint8_t cells[8 * 8 * 8];
    dacvox_voxel v[2];

    memset(cells, 3, sizeof cells);
    options_for(&o, 2, 0);
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 6, &o, &bd, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 0, &o, &bd, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 2048, &o, &bd, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 1, &o, &bd, &e), DACVOX_ERROR_INVALID_ARGUMENT); /* < leaf */
    CHECK_STATUS(dacvox_dag_builder_create(hi, lo, 8, &o, &bd, &e), DACVOX_ERROR_INVALID_ARGUMENT); /* min > max */
    CHECK_STATUS(dacvox_dag_builder_create(huge_lo, huge_hi, 8, &o, &bd, &e), DACVOX_ERROR_LIMIT);
    CHECK_STATUS(dacvox_dag_builder_create(NULL, hi, 8, &o, &bd, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 8, &o, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(bd == NULL);

    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 8, &o, &bd, &e), DACVOX_OK);
    if (!bd) return;
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, 4, 0, 0, cells, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "corner") != NULL);
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, -8, 0, 0, cells, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, 0, 32, 0, cells, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, 0, 0, 0, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, 0, 0, 3, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    v[0] = vox(8, 0, 0, 1);
    CHECK_STATUS(dacvox_dag_builder_add_sparse(bd, 0, 0, 0, v, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "outside") != NULL);
    v[0] = vox(1, 2, 3, 0);
    CHECK_STATUS(dacvox_dag_builder_add_sparse(bd, 0, 0, 0, v, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_add_sparse(bd, 0, 0, 0, NULL, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_add_sparse(bd, 0, 0, 0, NULL, 0, &e), DACVOX_OK); /* empty brick */
    /* The same non-empty brick twice: found at finish. */
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, 8, 8, 8, cells, &e), DACVOX_OK);
    v[0] = vox(9, 9, 9, 4);
    CHECK_STATUS(dacvox_dag_builder_add_sparse(bd, 8, 8, 8, v, 1, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_finish(bd, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(dag == NULL && strstr(e.message, "(8, 8, 8)") != NULL && strstr(e.message, "twice") != NULL);
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, 0, 0, 0, cells, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_dag_builder_finish(bd, &dag, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_dag_builder_destroy(bd);
    dacvox_dag_builder_destroy(NULL);

    /* Brick DAGs that do not fit: another origin, another kind, cells outside the extent. */
    bd = NULL;
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 16, &o, &bd, &e), DACVOX_OK);
    if (bd) {
        const int32_t wide_lo[3] = {16, 16, 0}, wide_hi[3] = {31, 31, 31};
        dacvox_dag_builder *sub = NULL;
        dacvox_dag *brick = NULL, *geo = NULL, *empty = NULL;
        dacvox_build_options og;
        v[0] = vox(17, 18, 3, 5);
        v[1] = vox(20, 20, 20, 6); /* z = 20 is outside the extent (z <= 15) */
        CHECK_STATUS(dacvox_dag_builder_create(wide_lo, wide_hi, 16, &o, &sub, &e), DACVOX_OK);
        if (sub) {
            CHECK_STATUS(dacvox_dag_builder_add_sparse(sub, 16, 16, 0, v, 1, &e), DACVOX_OK);
            CHECK_STATUS(dacvox_dag_builder_add_sparse(sub, 16, 16, 16, v + 1, 1, &e), DACVOX_OK);
            CHECK_STATUS(dacvox_dag_builder_finish(sub, &brick, &e), DACVOX_OK);
            dacvox_dag_builder_destroy(sub);
        }
        CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &o, &empty, &e), DACVOX_OK); /* origin (17, 18, 3) */
        options_for(&og, 2, 1);
        CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &og, &geo, &e), DACVOX_OK);
        CHECK_STATUS(dacvox_dag_builder_add_dag(bd, 16, 16, 0, brick, &e), DACVOX_ERROR_INVALID_ARGUMENT);
        CHECK(strstr(e.message, "outside") != NULL);
        CHECK_STATUS(dacvox_dag_builder_add_dag(bd, 16, 16, 0, empty, &e), DACVOX_ERROR_INVALID_ARGUMENT);
        CHECK(strstr(e.message, "origin") != NULL);
        CHECK_STATUS(dacvox_dag_builder_add_dag(bd, 16, 16, 0, geo, &e), DACVOX_ERROR_INVALID_ARGUMENT);
        CHECK_STATUS(dacvox_dag_builder_add_dag(bd, 16, 16, 0, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
        CHECK_STATUS(dacvox_dag_builder_add_dag(bd, 8, 16, 0, brick, &e), DACVOX_ERROR_INVALID_ARGUMENT);
        dacvox_dag_destroy(brick);
        dacvox_dag_destroy(geo);
        dacvox_dag_destroy(empty);
        /* An empty brick DAG adds nothing; a fitting one matches its cells. */
        brick = NULL;
        CHECK_STATUS(dacvox_dag_build_voxels(NULL, 0, &o, &brick, &e), DACVOX_OK);
        CHECK_STATUS(dacvox_dag_builder_add_dag(bd, 16, 16, 0, brick, &e), DACVOX_OK);
        dacvox_dag_destroy(brick);
        dacvox_dag_builder_destroy(bd);
    }

    /* No brick at all: the empty DAG, origin at the extent's minimum. */
    bd = NULL;
    CHECK_STATUS(dacvox_dag_builder_create(neg, hi, 8, &o, &bd, &e), DACVOX_OK);
    if (!bd) return;
    CHECK_STATUS(dacvox_dag_builder_add_uniform(bd, -1, 0, 0, 0, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_add_dense(bd, -1, 0, 0, (memset(cells, 0, sizeof cells), cells), &e), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_finish(bd, &dag, &e), DACVOX_OK);
    dacvox_dag_builder_destroy(bd);
    if (dag) {
        int32_t org[3];
        dacvox_dag_origin(dag, org);
        CHECK(dacvox_dag_levels(dag) == 0 && dacvox_dag_leaf_count(dag) == 0 && dacvox_dag_voxel_count(dag) == 0);
        CHECK(org[0] == -1 && org[1] == 0 && org[2] == 0);
        dacvox_dag_destroy(dag);
    }
}

int main(void)
{
    tu_rng r;
    tu_rng_seed(&r, 0xB41C5);
    random_brick_scenes(&r);
    all_bricks_as_dags(&r);
    brick_larger_than_root(&r);
    one_call(&r);
    uniform_bricks();
    misuse();
    return tu_finish("test_dag_bricks");
}
