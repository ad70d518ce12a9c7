/* Inputs of trace, render and bench: a .dacvox blob, a .vox converted in memory, or a generated
 * scene built from bricks; plus the SVDAG32 and thesis DAC baselines of the same cells, and
 * tracers over all three. */
#include "cli_render.h"

#include "blob_layout.h"
#include "traverse.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Brick side for generated scenes: small enough that empty and full bricks are cheap to
 * classify, large enough that their count stays low at 2048^3. */
#define CLI_BRICK_SIDE 32u

static void scene_name(cli_scene *s, const char *spec)
{
    const char *base = strrchr(spec, '/');
    base = (base && strncmp(spec, "gen:", 4) != 0) ? base + 1 : spec;
    snprintf(s->name, sizeof s->name, "%s", base);
}

/* Header fields of a validated blob. */
static void blob_box(cli_scene *s)
{
    int i;
    for (i = 0; i < 3; i++) {
        s->bbox_min[i] = (int32_t)s->words[DV_BLOB_HDR_BBOX_MIN + i];
        s->bbox_max[i] = (int32_t)s->words[DV_BLOB_HDR_BBOX_MAX + i];
    }
    s->voxels = (uint64_t)s->words[DV_BLOB_HDR_VOXELS_LO] | ((uint64_t)s->words[DV_BLOB_HDR_VOXELS_HI] << 32);
}

static void baseline_build_options(dacvox_build_options *o)
{
    dacvox_build_options_defaults(o);
    o->geometry_only = 1;
    o->leaf_side = 4;
}

static int svdag_from_dag(cli_ctx *ctx, const char *spec, dacvox_dag *dag, cli_scene *out)
{
    dacvox_error e;
    dacvox_status st = dv_svdag32_build(dag, NULL, &out->svdag32, &e);
    dacvox_dag_destroy(dag);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    out->have_svdag32 = 1;
    return 0;
}

/* The thesis DAC from a colour DAG with 2^3 leaves (dag is not freed). Skipped with a note when
 * the thesis array would pass DV_THESIS_TRACE_MAX_WORDS: its unit-voxel leaves make it several
 * times the blob, and the bench should not die on a huge generated scene. */
static int thesis_from_dag(cli_ctx *ctx, const char *spec, const dacvox_dag *dag, cli_scene *out)
{
    dacvox_error e;
    dacvox_status st;
    uint64_t words = dv_thesis_word_count(dag);
    if (words > DV_THESIS_TRACE_MAX_WORDS) {
        fprintf(ctx->err, "%s: thesis DAC skipped: its array would take %llu words (limit %llu)\n", spec,
                (unsigned long long)words, (unsigned long long)DV_THESIS_TRACE_MAX_WORDS);
        return 0;
    }
    st = dv_thesis_trace_from_dag(dag, NULL, &out->thesis, &e);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    out->have_thesis = 1;
    return 0;
}

static void thesis_build_options(dacvox_build_options *o)
{
    dacvox_build_options_defaults(o);
    o->geometry_only = 0;
    o->leaf_side = 2;
}

static int thesis_from_voxels(cli_ctx *ctx, const char *spec, const dacvox_voxel *v, size_t n, cli_scene *out)
{
    dacvox_build_options o;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status st;
    int rc;
    thesis_build_options(&o);
    st = dacvox_dag_build_voxels(v, n, &o, &dag, &e);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    rc = thesis_from_dag(ctx, spec, dag, out);
    dacvox_dag_destroy(dag);
    return rc;
}

static int svdag_from_voxels(cli_ctx *ctx, const char *spec, const dacvox_voxel *v, size_t n, cli_scene *out)
{
    dacvox_build_options o;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status st;
    baseline_build_options(&o);
    st = dacvox_dag_build_voxels(v, n, &o, &dag, &e);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    return svdag_from_dag(ctx, spec, dag, out);
}

static int load_gen(cli_ctx *ctx, const char *spec, const cli_scene_request *req, cli_scene *out)
{
    dacvox_generator g;
    dacvox_build_options o;
    dacvox_rgba palette[256];
    int32_t lo[3], hi[3];
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status st;
    if (!cli_gen_spec_parse(spec, &g))
        return cli_fail(ctx, "%s: bad generator spec (gen:KIND[:N[:SEED]]: menger, terrain, sphere, shell, color)",
                        spec);
    st = dacvox_generator_bounds(&g, lo, hi, &e);
    if (st == DACVOX_OK) st = dacvox_generator_palette(&g, palette, &e);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    dacvox_build_options_defaults(&o);
    o.geometry_only = req->geometry_only;
    st = dacvox_dag_build_bricks(lo, hi, CLI_BRICK_SIDE, dacvox_generate_brick, &g, &o, &dag, &e);
    if (st == DACVOX_OK) {
        st = dacvox_blob_encode(dag, req->geometry_only ? NULL : palette, NULL, 0, NULL, &out->words,
                                &out->num_words, &e);
        /* the colour DAG with 2^3 leaves is also the thesis layout's source */
        if (st == DACVOX_OK && req->want_thesis && !req->geometry_only && thesis_from_dag(ctx, spec, dag, out)) {
            dacvox_dag_destroy(dag);
            return 1;
        }
        dacvox_dag_destroy(dag);
        dag = NULL;
    }
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    blob_box(out);
    if (req->want_thesis && req->geometry_only) {
        int rc;
        thesis_build_options(&o);
        st = dacvox_dag_build_bricks(lo, hi, CLI_BRICK_SIDE, dacvox_generate_brick, &g, &o, &dag, &e);
        if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
        rc = thesis_from_dag(ctx, spec, dag, out);
        dacvox_dag_destroy(dag);
        if (rc) return rc;
    }
    if (!req->want_svdag32) return 0;
    baseline_build_options(&o);
    st = dacvox_dag_build_bricks(lo, hi, CLI_BRICK_SIDE, dacvox_generate_brick, &g, &o, &dag, &e);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    return svdag_from_dag(ctx, spec, dag, out);
}

/* One brick of a validated blob: its cells, and whether it is empty, one colour (FULL) or
 * neither (DENSE). */
static dacvox_status blob_brick(const uint32_t *words, int32_t x0, int32_t y0, int32_t z0, uint32_t side,
                                uint8_t *cells, dacvox_brick_kind *kind, uint8_t *fill, dacvox_error *err)
{
    uint64_t n = 0, all = (uint64_t)side * side * side, i;
    dacvox_status st = dacvox_blob_decode_cube(words, x0, y0, z0, side, cells, &n, err);
    *fill = 0;
    *kind = n ? DACVOX_BRICK_DENSE : DACVOX_BRICK_EMPTY;
    if (n == all) { /* one colour throughout: FULL costs the builder O(1), a dense brick its cells */
        for (i = 1; i < all && cells[i] == cells[0]; i++) {
        }
        if (i == all) {
            *kind = DACVOX_BRICK_FULL;
            *fill = cells[0];
        }
    }
    return st;
}

/* Most bricks a baseline is rebuilt from (2^35 cells of the box): a few words of a blob can
 * announce a box of 2^63 cells, and each brick costs its decode and reduction; a full 2048^3
 * scene is 2^18 bricks. */
#define CLI_BASELINE_MAX_BRICKS ((uint64_t)1 << 20)

/* Every brick of the blob's box, in z, y, x order of their corners (as dacvox_dag_build_bricks
 * visits them), decoded once into cells and added to each builder b[k] there is. */
static dacvox_status feed_bricks(const cli_scene *s, dacvox_dag_builder *const b[2], uint8_t *cells,
                                 dacvox_error *e)
{
    dacvox_status st = DACVOX_OK;
    int64_t x, y, z;
    int k;
    for (z = s->bbox_min[2]; z <= s->bbox_max[2]; z += CLI_BRICK_SIDE)
        for (y = s->bbox_min[1]; y <= s->bbox_max[1]; y += CLI_BRICK_SIDE)
            for (x = s->bbox_min[0]; x <= s->bbox_max[0]; x += CLI_BRICK_SIDE) {
                const int32_t x0 = (int32_t)x, y0 = (int32_t)y, z0 = (int32_t)z;
                dacvox_brick_kind kind;
                uint8_t fill;
                if ((st = blob_brick(s->words, x0, y0, z0, CLI_BRICK_SIDE, cells, &kind, &fill, e)) != DACVOX_OK)
                    return st;
                for (k = 0; k < 2 && kind != DACVOX_BRICK_EMPTY; k++) {
                    if (!b[k]) continue;
                    st = kind == DACVOX_BRICK_FULL ? dacvox_dag_builder_add_uniform(b[k], x0, y0, z0, fill, e)
                                                   : dacvox_dag_builder_add_dense(b[k], x0, y0, z0, cells, e);
                    if (st != DACVOX_OK) return st;
                }
            }
    return st;
}

/* The blob's cells rebuilt as the baselines' DAGs, dag[0] SVDAG32's (geometry, 4^3 leaves) when
 * want[0], dag[1] the thesis DAC's (colour, 2^3 leaves) when want[1]: brick by brick over its
 * box, each brick decoded once for both, so in the memory of one brick whatever the blob's size.
 * The same DAGs as from its voxels. */
static int dags_from_blob(cli_ctx *ctx, const char *spec, const cli_scene *s, const int want[2], dacvox_dag *dag[2])
{
    dacvox_dag_builder *b[2] = {NULL, NULL};
    dacvox_build_options o[2];
    dacvox_error e;
    dacvox_status st = DACVOX_OK;
    uint8_t *cells = NULL;
    uint64_t bricks = 1;
    int a, k;
    dag[0] = dag[1] = NULL;
    baseline_build_options(&o[0]);
    thesis_build_options(&o[1]);
    for (a = 0; a < 3 && s->voxels; a++)
        bricks *= ((uint64_t)((int64_t)s->bbox_max[a] - s->bbox_min[a]) + CLI_BRICK_SIDE) / CLI_BRICK_SIDE;
    if (bricks > CLI_BASELINE_MAX_BRICKS)
        return cli_fail(ctx,
                        "%s: no baseline: its box holds %llu bricks of %u^3 cells, more than the %llu a baseline is "
                        "rebuilt from (bench --no-baseline, or render and trace without --baseline)",
                        spec, (unsigned long long)bricks, CLI_BRICK_SIDE, (unsigned long long)CLI_BASELINE_MAX_BRICKS);
    if (s->voxels == 0) {
        for (k = 0; k < 2 && st == DACVOX_OK; k++)
            if (want[k]) st = dacvox_dag_build_voxels(NULL, 0, &o[k], &dag[k], &e);
    } else {
        cells = (uint8_t *)malloc((size_t)CLI_BRICK_SIDE * CLI_BRICK_SIDE * CLI_BRICK_SIDE);
        if (!cells) st = dv_error(&e, DACVOX_ERROR_OUT_OF_MEMORY, "baseline", DACVOX_NO_OFFSET, "out of memory");
        for (k = 0; k < 2 && st == DACVOX_OK; k++)
            if (want[k]) st = dacvox_dag_builder_create(s->bbox_min, s->bbox_max, CLI_BRICK_SIDE, &o[k], &b[k], &e);
        if (st == DACVOX_OK) st = feed_bricks(s, b, cells, &e);
        for (k = 0; k < 2 && st == DACVOX_OK; k++)
            if (b[k]) st = dacvox_dag_builder_finish(b[k], &dag[k], &e);
        for (k = 0; k < 2; k++) dacvox_dag_builder_destroy(b[k]);
        free(cells);
    }
    if (st == DACVOX_OK) return 0;
    for (k = 0; k < 2; k++) {
        dacvox_dag_destroy(dag[k]);
        dag[k] = NULL;
    }
    return cli_fail_status(ctx, spec, st, &e);
}

static int load_blob(cli_ctx *ctx, const char *spec, const cli_scene_request *req, cli_scene *out)
{
    dacvox_dag *dag[2] = {NULL, NULL};
    dacvox_error e;
    const int want[2] = {req->want_svdag32, req->want_thesis};
    dacvox_status st = dacvox_blob_read_file(spec, NULL, &out->words, &out->num_words, &e);
    int rc = 0;
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    blob_box(out);
    if (!want[0] && !want[1]) return 0;
    if (dags_from_blob(ctx, spec, out, want, dag)) return 1;
    if (dag[0]) rc = svdag_from_dag(ctx, spec, dag[0], out); /* frees dag[0] */
    if (!rc && dag[1]) rc = thesis_from_dag(ctx, spec, dag[1], out);
    dacvox_dag_destroy(dag[1]);
    return rc;
}

static int load_vox(cli_ctx *ctx, const char *spec, const cli_scene_request *req, cli_scene *out)
{
    dacvox_vox_options vo;
    dacvox_build_options o;
    dacvox_scene *sc = NULL;
    dacvox_error e;
    dacvox_status st;
    int rc = 0;
    dacvox_vox_options_defaults(&vo);
    vo.include_hidden = req->include_hidden;
    st = dacvox_vox_read_file(spec, &vo, &sc, &e);
    if (st != DACVOX_OK) return cli_fail_status(ctx, spec, st, &e);
    dacvox_build_options_defaults(&o);
    o.geometry_only = req->geometry_only;
    st = dacvox_blob_from_scene(sc, &o, NULL, &out->words, &out->num_words, &e);
    if (st != DACVOX_OK) rc = cli_fail_status(ctx, spec, st, &e);
    else {
        blob_box(out);
        if (req->want_svdag32) rc = svdag_from_voxels(ctx, spec, sc->voxels, (size_t)sc->num_voxels, out);
        if (!rc && req->want_thesis) rc = thesis_from_voxels(ctx, spec, sc->voxels, (size_t)sc->num_voxels, out);
    }
    dacvox_scene_destroy(sc);
    return rc;
}

/* 1 when the file starts with the blob's magic. */
static int looks_like_blob(const char *path)
{
    unsigned char b[4];
    FILE *f = fopen(path, "rb");
    int yes;
    if (!f) return 0;
    yes = fread(b, 1, 4, f) == 4 && ((uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 |
                                     (uint32_t)b[3] << 24) == DV_BLOB_MAGIC0;
    fclose(f);
    return yes;
}

int cli_scene_load(cli_ctx *ctx, const char *spec, const cli_scene_request *req, cli_scene *out)
{
    int rc;
    memset(out, 0, sizeof *out);
    scene_name(out, spec);
    if (!strncmp(spec, "gen:", 4)) rc = load_gen(ctx, spec, req, out);
    else if (looks_like_blob(spec) || cli_has_suffix(spec, ".dacvox")) rc = load_blob(ctx, spec, req, out);
    else rc = load_vox(ctx, spec, req, out);
    if (!rc) {
        dacvox_error e;
        dacvox_status st = dacvox_traversal_init(&out->traversal, out->words, out->num_words, &e);
        if (st != DACVOX_OK) rc = cli_fail_status(ctx, spec, st, &e);
    }
    if (rc) cli_scene_free(out);
    return rc;
}

void cli_scene_free(cli_scene *s)
{
    if (!s) return;
    dacvox_free(NULL, s->words);
    s->words = NULL;
    if (s->have_svdag32) dv_svdag32_free(&s->svdag32);
    s->have_svdag32 = 0;
    if (s->have_thesis) dv_thesis_trace_free(&s->thesis);
    s->have_thesis = 0;
}

const char *cli_structure_name(cli_structure which)
{
    return which == CLI_SVDAG32 ? "svdag32" : which == CLI_THESIS ? "thesis" : which == CLI_VARIANT ? "variant" : "ours";
}

int cli_parse_baseline(const char *name, cli_structure *which, cli_scene_request *req)
{
    if (name && !strcmp(name, "svdag32")) {
        *which = CLI_SVDAG32;
        req->want_svdag32 = 1;
    } else if (name && !strcmp(name, "thesis")) {
        *which = CLI_THESIS;
        req->want_thesis = 1;
    } else {
        return 0;
    }
    return 1;
}

static void svdag32_first_hits(const void *scene, const dacvox_ray *rays, size_t count, dacvox_hit *hits)
{
    dv_svdag32_trace_first_hits((const dv_svdag32 *)scene, rays, count, hits, NULL);
}

static void svdag32_any_hits(const void *scene, const dacvox_ray *rays, size_t count, uint8_t *occluded)
{
    dv_svdag32_trace_any_hits((const dv_svdag32 *)scene, rays, count, occluded, NULL);
}

static void thesis_first_hits(const void *scene, const dacvox_ray *rays, size_t count, dacvox_hit *hits)
{
    dv_thesis_trace_first_hits((const dv_thesis_trace *)scene, rays, count, hits, NULL);
}

static void thesis_any_hits(const void *scene, const dacvox_ray *rays, size_t count, uint8_t *occluded)
{
    dv_thesis_trace_any_hits((const dv_thesis_trace *)scene, rays, count, occluded, NULL);
}

int cli_scene_tracer(cli_ctx *ctx, const cli_scene *s, cli_structure which, dacvox_tracer *out)
{
    if (which == CLI_OURS || which == CLI_VARIANT) {
        dacvox_tracer_blob(out, &s->traversal);
        return 0;
    }
    if (which == CLI_THESIS) {
        if (!s->have_thesis) return cli_fail(ctx, "%s: no thesis DAC baseline was built", s->name);
        /* the blob's palette: the thesis leaves hold the same palette indices */
        dacvox_tracer_blob(out, &s->traversal);
        out->first_hits = thesis_first_hits;
        out->any_hits = thesis_any_hits;
        out->scene = &s->thesis;
        return 0;
    }
    if (!s->have_svdag32) return cli_fail(ctx, "%s: no SVDAG32 baseline was built", s->name);
    /* Same grey as a geometry-only blob: a tracer over no traversal has no palette. */
    dacvox_tracer_blob(out, NULL);
    out->first_hits = svdag32_first_hits;
    out->any_hits = svdag32_any_hits;
    out->scene = &s->svdag32;
    return 0;
}
