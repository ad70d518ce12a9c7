/* The CPU traversal against a brute-force Amanatides-Woo walk over a dense grid, on generated
 * and hand-made voxel sets, for every blob layout the encoder can make (colour and geometry,
 * 2^3 and 4^3 leaves, plain and DAC pointers, with and without unique children, inline leaf
 * masks) and for the SVDAG32 baseline: 10000 rays per scene (origins around and inside the
 * box, axis-aligned, lattice rays through edges and corners, grazing and subnormal directions,
 * origins on faces, rays aimed at voxels), compared for hit, cell, colour, normal and t; any-hit
 * queries with t_max; point lookups over the box and its border. */
#include "dacvox/traverse.h"
#include "harness.h"
#include "test_traverse_ref.h"
#include "traverse.h"

#include <stdio.h>

#define RAYS 10000

typedef struct variant {
    const char *name;
    int geometry;
    uint32_t leaf_side;
    int force_plain, force_dac;
    dacvox_blob_choice unique, inline_masks;
} variant;

static const variant VARIANTS[] = {
    {"colour 2^3", 0, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"colour 2^3 plain", 0, 2, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_AUTO},
    {"colour 2^3 dac+unique", 0, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO},
    {"colour 4^3", 0, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"geometry 2^3", 1, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"geometry 2^3 table", 1, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_NEVER},
    {"geometry 2^3 inline", 1, 2, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_ALWAYS},
    {"geometry 4^3", 1, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
};
#define NUM_VARIANTS (sizeof VARIANTS / sizeof VARIANTS[0])

typedef struct scene {
    char name[64];
    dacvox_voxel *v;
    size_t n;
} scene;

static dacvox_dag *build_dag(const scene *s, int geometry, uint32_t leaf_side)
{
    dacvox_build_options bo;
    dacvox_dag *dag = NULL;
    dacvox_error err;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    bo.leaf_side = leaf_side;
    if (dacvox_dag_build_voxels(s->v, s->n, &bo, &dag, &err) != DACVOX_OK) {
        fprintf(stderr, "%s: build: %s\n", s->name, err.message);
        return NULL;
    }
    return dag;
}

/* Compares one traversal answer with the walk's; returns 1 when equal. */
static int same_hit(const tt_hit *e, const dacvox_hit *g, int geometry)
{
    int a;
    if ((uint32_t)e->hit != g->hit) return 0;
    if (!e->hit) return g->t == 0.0f && g->color == 0;
    if (!tt_t_close(e->t, g->t)) return 0;
    if (g->color != (geometry ? 1u : e->color)) return 0;
    for (a = 0; a < 3; a++)
        if (e->cell[a] != g->cell[a] || e->normal[a] != g->normal[a]) return 0;
    return 1;
}

static void report(const char *scene_name, const char *what, size_t i, const tt_ray *r, const tt_hit *e,
                   const dacvox_hit *g)
{
    fprintf(stderr,
            "%s / %s: ray %lu o=(%.9g %.9g %.9g) d=(%.9g %.9g %.9g) t_max=%g\n"
            "  walk:      hit %d t=%.9g cell %lld %lld %lld n %d %d %d c %u\n"
            "  traversal: hit %u t=%.9g cell %d %d %d n %d %d %d c %u\n",
            scene_name, what, (unsigned long)i, r->o[0], r->o[1], r->o[2], r->d[0], r->d[1], r->d[2], r->t_max,
            e->hit, e->t, (long long)e->cell[0], (long long)e->cell[1], (long long)e->cell[2], e->normal[0],
            e->normal[1], e->normal[2], e->color, g->hit, g->t, g->cell[0], g->cell[1], g->cell[2], g->normal[0],
            g->normal[1], g->normal[2], g->color);
}

/* The queries of one structure (blob traversal or SVDAG32) against the references. */
typedef struct checker {
    const scene *s;
    const tt_grid *g;
    const tt_ray *rays;
    const dacvox_ray *dray;
    const tt_hit *expect;
    dacvox_hit *got;
    uint8_t *flags;
    int32_t *cells;
    uint8_t *values;
    size_t num_cells;
} checker;

static void check_answers(checker *c, const char *what, int geometry, const dacvox_trace_stats *st)
{
    size_t i, bad = 0, exact_t = 0, hits = 0;
    for (i = 0; i < RAYS; i++) {
        if (!same_hit(&c->expect[i], &c->got[i], geometry)) {
            if (bad++ < 3) report(c->s->name, what, i, &c->rays[i], &c->expect[i], &c->got[i]);
        }
        if (c->expect[i].hit) hits++;
        if (c->expect[i].hit && c->expect[i].t == c->got[i].t) exact_t++;
    }
    CHECK_MSG(bad == 0, "%s / %s: %lu of %d first hits differ from the walk", c->s->name, what, (unsigned long)bad,
              RAYS);
    CHECK_MSG(exact_t == hits, "%s / %s: t differs from the walk's (within 1e-4) on %lu hits", c->s->name, what,
              (unsigned long)(hits - exact_t));
    if (st) CHECK(st->queries == RAYS && st->hits == hits && st->reads > 0 && st->steps >= RAYS);
}

static void check_flags(checker *c, const char *what)
{
    size_t i, bad = 0;
    for (i = 0; i < RAYS; i++)
        if (c->flags[i] != (uint8_t)c->expect[i].hit && bad++ < 3)
            report(c->s->name, what, i, &c->rays[i], &c->expect[i], &c->got[i]);
    CHECK_MSG(bad == 0, "%s / %s: %lu any-hit answers differ from the walk", c->s->name, what, (unsigned long)bad);
}

static void check_lookups(checker *c, const char *what, int geometry)
{
    size_t i, bad = 0;
    for (i = 0; i < c->num_cells; i++) {
        uint8_t e = tt_grid_at(c->g, c->cells[3 * i], c->cells[3 * i + 1], c->cells[3 * i + 2]);
        if (geometry && e) e = 1;
        if (e != c->values[i] && bad++ < 3)
            fprintf(stderr, "%s / %s: cell %d %d %d holds %u, lookup says %u\n", c->s->name, what, c->cells[3 * i],
                    c->cells[3 * i + 1], c->cells[3 * i + 2], e, c->values[i]);
    }
    CHECK_MSG(bad == 0, "%s / %s: %lu lookups differ from the grid", c->s->name, what, (unsigned long)bad);
}

static void run_blob(checker *c, const variant *vr, double *reads_per_ray)
{
    dacvox_dag *dag = build_dag(c->s, vr->geometry, vr->leaf_side);
    dacvox_blob_options o;
    dacvox_traversal tr;
    dacvox_trace_stats st;
    dacvox_error err;
    uint32_t *words = NULL;
    size_t num = 0, i;
    CHECK(dag != NULL);
    if (!dag) return;
    dacvox_blob_options_defaults(&o);
    o.force_plain = vr->force_plain;
    o.force_dac = vr->force_dac;
    o.unique_children = vr->unique;
    o.leaf_masks_inline = vr->geometry && vr->leaf_side == 2 ? vr->inline_masks : DACVOX_BLOB_AUTO;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &words, &num, &err), DACVOX_OK);
    dacvox_dag_destroy(dag);
    if (!words) return;
    CHECK_STATUS(dacvox_traversal_init(&tr, words, num, &err), DACVOX_OK);

    memset(&st, 0, sizeof st);
    CHECK_STATUS(dacvox_trace_first_hits(&tr, c->dray, RAYS, c->got, NULL, NULL), DACVOX_OK);
    check_answers(c, vr->name, vr->geometry, NULL);
    /* the counting copy answers the same */
    CHECK_STATUS(dacvox_trace_first_hits(&tr, c->dray, RAYS, c->got, &st, NULL), DACVOX_OK);
    check_answers(c, vr->name, vr->geometry, &st);
    *reads_per_ray = (double)st.reads / RAYS;
    /* single-ray calls answer the same as the array */
    for (i = 0; i < RAYS; i += 97) {
        dacvox_hit h;
        int r = dacvox_trace_first_hit(&tr, c->dray[i].origin, c->dray[i].dir, c->dray[i].t_max, &h);
        CHECK(r == (int)c->got[i].hit && memcmp(&h, &c->got[i], sizeof h) == 0);
        CHECK(dacvox_trace_any_hit(&tr, c->dray[i].origin, c->dray[i].dir, c->dray[i].t_max) == r);
    }
    CHECK_STATUS(dacvox_trace_any_hits(&tr, c->dray, RAYS, c->flags, NULL, NULL), DACVOX_OK);
    check_flags(c, vr->name);
    CHECK_STATUS(dacvox_trace_lookups(&tr, c->cells, c->num_cells, c->values, NULL, NULL), DACVOX_OK);
    check_lookups(c, vr->name, vr->geometry);
    dacvox_free(NULL, words);
}

static void run_svdag32(checker *c, double *reads_per_ray)
{
    dacvox_dag *dag = build_dag(c->s, 1, 4);
    dv_svdag32 sv;
    dacvox_trace_stats st;
    dacvox_error err;
    CHECK(dag != NULL);
    if (!dag) return;
    CHECK_STATUS(dv_svdag32_build(dag, NULL, &sv, &err), DACVOX_OK);
    dacvox_dag_destroy(dag);
    memset(&st, 0, sizeof st);
    CHECK_STATUS(dv_svdag32_trace_first_hits(&sv, c->dray, RAYS, c->got, NULL), DACVOX_OK);
    check_answers(c, "svdag32", 1, NULL);
    CHECK_STATUS(dv_svdag32_trace_first_hits(&sv, c->dray, RAYS, c->got, &st), DACVOX_OK);
    check_answers(c, "svdag32", 1, &st);
    *reads_per_ray = (double)st.reads / RAYS;
    CHECK_STATUS(dv_svdag32_trace_any_hits(&sv, c->dray, RAYS, c->flags, NULL), DACVOX_OK);
    check_flags(c, "svdag32");
    CHECK_STATUS(dv_svdag32_trace_lookups(&sv, c->cells, c->num_cells, c->values, NULL), DACVOX_OK);
    check_lookups(c, "svdag32", 1);
    dv_svdag32_free(&sv);
}

static void run_scene(const scene *s, uint64_t seed)
{
    tt_grid g;
    tu_rng rng;
    checker c;
    tt_ray *rays = (tt_ray *)malloc(RAYS * sizeof *rays);
    dacvox_ray *dray = (dacvox_ray *)malloc(RAYS * sizeof *dray);
    tt_hit *expect = (tt_hit *)malloc(RAYS * sizeof *expect);
    dacvox_hit *got = (dacvox_hit *)malloc(RAYS * sizeof *got);
    uint8_t *flags = (uint8_t *)malloc(RAYS);
    size_t i, hits = 0, vi;
    int64_t x, y, z, cells;
    int32_t root[3];
    double reads[NUM_VARIANTS + 1];
    dacvox_dag *dag = build_dag(s, 0, 2);

    CHECK(rays && dray && expect && got && flags && dag && tt_grid_init(&g, s->v, s->n));
    if (!rays || !dray || !expect || !got || !flags || !dag || !g.cells) return;
    /* every layout of the same cells has the same root corner: the crossing times' reference */
    dacvox_dag_origin(dag, root);
    dacvox_dag_destroy(dag);
    tu_rng_seed(&rng, seed);
    tt_make_rays(&rng, &g, s->v, s->n, rays, RAYS);
    for (i = 0; i < RAYS; i++) {
        memcpy(dray[i].origin, rays[i].o, sizeof rays[i].o);
        memcpy(dray[i].dir, rays[i].d, sizeof rays[i].d);
        dray[i].t_max = rays[i].t_max;
        CHECK(tt_dda(&g, root, &rays[i], &expect[i]) >= 0);
        hits += (size_t)expect[i].hit;
    }
    /* lookups: the box and a border of 2 */
    cells = (g.size[0] + 4) * (g.size[1] + 4) * (g.size[2] + 4);
    if (cells > 300000) cells = 300000;
    c.cells = (int32_t *)malloc((size_t)cells * 3 * sizeof(int32_t));
    c.values = (uint8_t *)malloc((size_t)cells);
    CHECK(c.cells && c.values);
    c.num_cells = 0;
    for (z = (int64_t)g.min[2] - 2; z <= (int64_t)g.max[2] + 2; z++)
        for (y = (int64_t)g.min[1] - 2; y <= (int64_t)g.max[1] + 2; y++)
            for (x = (int64_t)g.min[0] - 2; x <= (int64_t)g.max[0] + 2 && c.num_cells < (size_t)cells; x++) {
                if (x < INT32_MIN || x > INT32_MAX || y < INT32_MIN || y > INT32_MAX || z < INT32_MIN || z > INT32_MAX)
                    continue; /* the border of a box at the edge of the int32 range */
                c.cells[3 * c.num_cells] = (int32_t)x;
                c.cells[3 * c.num_cells + 1] = (int32_t)y;
                c.cells[3 * c.num_cells + 2] = (int32_t)z;
                c.num_cells++;
            }
    c.s = s;
    c.g = &g;
    c.rays = rays;
    c.dray = dray;
    c.expect = expect;
    c.got = got;
    c.flags = flags;
    for (vi = 0; vi < NUM_VARIANTS; vi++) run_blob(&c, &VARIANTS[vi], &reads[vi]);
    run_svdag32(&c, &reads[NUM_VARIANTS]);
    printf("%-24s %8lu voxels, %5lu/%d hits; reads/ray: colour 2^3 %.1f, geometry 2^3 %.1f, svdag32 %.1f\n",
           s->name, (unsigned long)s->n, (unsigned long)hits, RAYS, reads[0], reads[4], reads[NUM_VARIANTS]);
    free(c.cells);
    free(c.values);
    tt_grid_free(&g);
    free(rays);
    free(dray);
    free(expect);
    free(got);
    free(flags);
}

static int generated(scene *s, dacvox_generator_kind kind, uint32_t size, uint32_t level, uint64_t seed)
{
    dacvox_generator gen;
    dacvox_error err;
    uint64_t n = 0;
    dacvox_generator_defaults(&gen, kind);
    gen.size = size;
    gen.level = level;
    gen.seed = seed;
    snprintf(s->name, sizeof s->name, "%s %u", dacvox_generator_kind_name(kind),
             (unsigned)(kind == DACVOX_GEN_MENGER ? level : size));
    if (dacvox_generate_voxels(&gen, &s->v, &n, &err) != DACVOX_OK) {
        fprintf(stderr, "%s: %s\n", s->name, err.message);
        return 0;
    }
    s->n = (size_t)n;
    return 1;
}

/* count voxels at random cells of the box [lo, lo + side) with random colours (duplicates are
 * fine: the last one of a cell wins in the build, and in the grid). */
static int random_cloud(scene *s, const char *name, int32_t lo_x, int32_t lo_y, int32_t lo_z, uint32_t side,
                        size_t count, uint64_t seed)
{
    tu_rng r;
    size_t i;
    tu_rng_seed(&r, seed);
    snprintf(s->name, sizeof s->name, "%s", name);
    s->v = (dacvox_voxel *)calloc(count, sizeof *s->v);
    if (!s->v) return 0;
    for (i = 0; i < count; i++) {
        s->v[i].x = lo_x + (int32_t)tu_rng_below(&r, side);
        s->v[i].y = lo_y + (int32_t)tu_rng_below(&r, side);
        s->v[i].z = lo_z + (int32_t)tu_rng_below(&r, side);
        s->v[i].c = (uint8_t)(1 + tu_rng_below(&r, 255));
    }
    s->n = count;
    return 1;
}

/* A few voxels at given cells: far apart, so many levels of empty nodes lie between them. */
static int points(scene *s, const char *name, const int32_t (*cells)[3], size_t count)
{
    size_t i;
    snprintf(s->name, sizeof s->name, "%s", name);
    s->v = (dacvox_voxel *)calloc(count, sizeof *s->v);
    if (!s->v) return 0;
    for (i = 0; i < count; i++) {
        s->v[i].x = cells[i][0];
        s->v[i].y = cells[i][1];
        s->v[i].z = cells[i][2];
        s->v[i].c = (uint8_t)(10 + i);
    }
    s->n = count;
    return 1;
}

int main(void)
{
    static const int32_t far[][3] = {{1000, -3, 7}, {2999, -3, 7}, {1500, -3, 7}, {1001, -2, 8}};
    static const int32_t diagonal[][3] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {100, 100, 100}, {2, 3, 2}};
    scene s;
    uint64_t seed = 1;

#define RUN(made)                    \
    do {                             \
        memset(&s, 0, sizeof s);     \
        if (made) run_scene(&s, seed++); \
        else CHECK(0);               \
        dacvox_free(NULL, s.v);      \
    } while (0)

    RUN(generated(&s, DACVOX_GEN_MENGER, 0, 2, 0));
    RUN(generated(&s, DACVOX_GEN_MENGER, 0, 3, 0));
    RUN(generated(&s, DACVOX_GEN_SPHERE, 21, 0, 0));
    RUN(generated(&s, DACVOX_GEN_SHELL, 30, 0, 0));
    RUN(generated(&s, DACVOX_GEN_TERRAIN, 40, 0, 7));
    RUN(generated(&s, DACVOX_GEN_COLOR_TEST, 0, 0, 0));
    RUN(random_cloud(&s, "sparse cloud 40^3", -20, 3, -7, 40, 60, 11));
    RUN(random_cloud(&s, "dense cloud 12^3", 5, 5, 5, 12, 900, 12));
    RUN(random_cloud(&s, "one voxel", -3, 8, 1, 1, 1, 13));
    RUN(points(&s, "far voxels on a line", far, sizeof far / sizeof far[0]));
    RUN(points(&s, "diagonal voxels", diagonal, sizeof diagonal / sizeof diagonal[0]));
    RUN(random_cloud(&s, "cloud near int32 max", INT32_MAX - 63, INT32_MAX - 63, INT32_MIN, 64, 200, 15));
#undef RUN
    return tu_finish("test_traverse_dda");
}
