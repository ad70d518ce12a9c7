/* Checked mode on the GPU: glsl/dacvox.glsl with DACVOX_BOUNDS_CHECK compiled by Mesa (llvmpipe
 * here; whatever tools/gpu finds elsewhere), given corrupted blobs as they are - bit flips,
 * extreme header and directory fields, random DAC widths, one shorter than its header says,
 * random words, an all-occupied 2^21 cube whose rays take millions of steps, a header deeper
 * than the stack - and 10000 rays and lookups each. Every dispatch must complete and every
 * answer equal the checked C copy's bit for bit (so what test_traverse_checked proves under
 * ASan + UBSan for that copy holds for the shader); valid blobs must answer in checked mode
 * what the unchecked CPU traversal answers. Programs: checked, checked with shared-memory
 * levels, and checked with DACVOX_MAX_STEPS a uniform (24 on valid scenes, cutting some rays;
 * 2048 on the 2^21 cube), whose C twin is compiled here. Skips (77)
 * only when no OpenGL 4.3 context can be created at all. */
#include "harness.h"
#include "test_checked_ref.h"
#include "traverse.h"

#ifdef DACVOX_NO_GPU
int main(void) { return tu_skip("test_gpu_checked", "built without tools/gpu (no EGL or OSMesa found)"); }
#else
#include "test_gpu_shader.h"

/* The C twin of the capped program, its cap in tg_max_steps (the shader's uniform max_steps). */
DV_TRACE_DECLARE(tg_capped);
static uint32_t tg_max_steps;
#define DVT_PREFIX tg_capped
#define DACVOX_BOUNDS_CHECK 1
#define DACVOX_MAX_STEPS tg_max_steps
#include "traverse_shared.h"

#include <stdio.h>
#include <stdlib.h>

#define RAYS 10000

enum { CHECKED, CHECKED_SHARED, CAPPED, PROGRAMS };
static const char *const PROGRAM_NAMES[PROGRAMS] = {"checked", "checked, shared-memory levels",
                                                    "checked, DACVOX_MAX_STEPS"};
static const char *const PROGRAM_DEFINES[PROGRAMS] = {
    "#define DACVOX_BOUNDS_CHECK 1\n", "#define DACVOX_BOUNDS_CHECK 1\n#define DACVOX_SHARED_LEVELS 1\n",
    "#define DACVOX_BOUNDS_CHECK 1\nuniform uint max_steps;\n#define DACVOX_MAX_STEPS max_steps\n"};

typedef struct gpu_state {
    dacvox_gpu *gpu;
    dacvox_gpu_program *program[PROGRAMS];
    uint64_t blobs, rays, hits, lookups, solid;
} gpu_state;

/* The CPU's answers: the unchecked traversal (valid blobs) or a checked copy. */
typedef enum reference { UNCHECKED, CHECKED_C, CAPPED_C } reference;

static void cpu_answers(reference ref, const uint32_t *w, size_t n, const dacvox_ray *rays, const int32_t *cells,
                        dacvox_hit *hits, uint8_t *any, uint8_t *values)
{
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    uint64_t found = 0;
    dvt_buf b;
    if (ref == UNCHECKED) {
        dacvox_traversal tr;
        CHECK_STATUS(dacvox_traversal_init(&tr, w, n, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_trace_first_hits(&tr, rays, RAYS, hits, NULL, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_trace_any_hits(&tr, rays, RAYS, any, NULL, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_trace_lookups(&tr, cells, RAYS, values, NULL, NULL), DACVOX_OK);
        return;
    }
    dv_trace_blob_checked_init(&b, level, w, n);
    if (ref == CHECKED_C) {
        dv_trace_blob_checked_first(&b, rays, RAYS, hits, &found);
        dv_trace_blob_checked_any(&b, rays, RAYS, any, &found);
        dv_trace_blob_checked_lookup(&b, cells, RAYS, values, &found);
    } else {
        tg_capped_first(&b, rays, RAYS, hits, &found);
        tg_capped_any(&b, rays, RAYS, any, &found);
        tg_capped_lookup(&b, cells, RAYS, values, &found);
    }
}

/* Traces RAYS rays and looks up RAYS cells of w[0..n) on program p and compares with ref. */
static void compare(gpu_state *g, const char *what, int p, reference ref, const uint32_t *w, size_t n,
                    const dacvox_ray *rays, const int32_t *cells)
{
    static uint32_t q[RAYS * QUERY_WORDS], ans[RAYS * ANSWER_WORDS];
    static dacvox_hit hits[RAYS];
    static uint8_t any[RAYS], values[RAYS];
    size_t i, bad = 0, bad_any = 0, bad_lookup = 0, found = 0, solid = 0;
    cpu_answers(ref, w, n, rays, cells, hits, any, values);
    if (p == CAPPED) CHECK_STATUS(dacvox_gpu_set_uint(g->program[p], "max_steps", tg_max_steps, NULL), DACVOX_OK);
    tg_ray_queries(rays, RAYS, q);
    CHECK_MSG(tg_run(g->gpu, g->program[p], w, n, q, RAYS, 0, ans), "%s / %s: first-hit dispatch", what,
              PROGRAM_NAMES[p]);
    for (i = 0; i < RAYS; i++) {
        const uint32_t *r = ans + ANSWER_WORDS * i;
        if (!tg_same_hit(r, &hits[i]) && bad++ < 3)
            fprintf(stderr, "%s / %s: ray %lu: cpu hit %u t=%.9g cell %d %d %d c %u, gpu hit %u t=%.9g cell %d %d %d c %u\n",
                    what, PROGRAM_NAMES[p], (unsigned long)i, hits[i].hit, hits[i].t, hits[i].cell[0], hits[i].cell[1],
                    hits[i].cell[2], hits[i].color, r[0], tg_bits_float(r[1]), (int)r[2], (int)r[3], (int)r[4], r[8]);
        found += hits[i].hit;
    }
    CHECK(tg_run(g->gpu, g->program[p], w, n, q, RAYS, 1, ans));
    for (i = 0; i < RAYS; i++) bad_any += ans[ANSWER_WORDS * i] != any[i];
    tg_cell_queries(cells, RAYS, q);
    CHECK(tg_run(g->gpu, g->program[p], w, n, q, RAYS, 2, ans));
    for (i = 0; i < RAYS; i++) {
        bad_lookup += ans[ANSWER_WORDS * i] != values[i];
        solid += values[i] != 0;
    }
    CHECK_MSG(bad == 0 && bad_any == 0 && bad_lookup == 0,
              "%s / %s: %lu first hits, %lu any hits, %lu lookups of %d differ from the %s CPU copy", what,
              PROGRAM_NAMES[p], (unsigned long)bad, (unsigned long)bad_any, (unsigned long)bad_lookup, RAYS,
              ref == UNCHECKED ? "unchecked" : "checked");
    printf("  %-48s %-30s %5lu words: %5lu hits, %5lu solid lookups\n", what,
           p == CAPPED ? (tg_max_steps == 24 ? "checked, DACVOX_MAX_STEPS 24" : "checked, DACVOX_MAX_STEPS 2048")
                       : PROGRAM_NAMES[p],
           (unsigned long)n, (unsigned long)found, (unsigned long)solid);
    g->blobs++;
    g->rays += RAYS;
    g->hits += found;
    g->lookups += RAYS;
    g->solid += solid;
}

/* A corruption of kind `kind` of base; with want_sane, retried until its header is sane (so
 * the shader walks the damage instead of refusing the scene), up to 50 tries. */
static size_t corrupt(tu_rng *r, int kind, const uint32_t *base, size_t n, uint32_t *out, int want_sane)
{
    size_t m = 0;
    int tries;
    for (tries = 0; tries < 50; tries++) {
        m = tc_corrupt(r, kind, base, n, out);
        if (!want_sane || tc_header_sane(out, m)) break;
    }
    return m;
}

/* One voxel set: valid blobs in three layouts (unchecked CPU vs checked GPU), then one
 * corruption of every kind of one of them (checked C vs checked GPU). */
static void scene(gpu_state *g, const char *name, const dacvox_voxel *v, size_t n, uint64_t seed)
{
    static const size_t layouts[] = {0, 3, 5}; /* colour 2^3, colour 4^3, geometry 2^3 table */
    dacvox_ray *rays = tc_rays(v, n, seed, RAYS);
    int32_t *cells = tc_cells(v, n, seed + 1, RAYS);
    size_t li;
    tu_rng rng;
    tu_rng_seed(&rng, seed + 2);
    if (!rays || !cells) goto done;
    for (li = 0; li < sizeof layouts / sizeof layouts[0]; li++) {
        const tt_variant *vr = &TT_VARIANTS[layouts[li]];
        char what[128];
        size_t num = 0, m;
        uint32_t *w = tc_encode(name, v, n, vr, &num), *bad;
        int kind;
        if (!w) continue;
        snprintf(what, sizeof what, "%s / %s", name, vr->name);
        compare(g, what, CHECKED, UNCHECKED, w, num, rays, cells);
        if (li == 0) {
            compare(g, what, CHECKED_SHARED, UNCHECKED, w, num, rays, cells);
            /* a cap that cuts some valid rays: the same ones on both sides */
            tg_max_steps = 24;
            compare(g, what, CAPPED, CAPPED_C, w, num, rays, cells);
        }
        bad = (uint32_t *)malloc(num * sizeof *bad);
        CHECK(bad != NULL);
        for (kind = (int)li; bad && kind < TC_KINDS; kind += 3) {
            char cw[192];
            m = corrupt(&rng, kind, w, num, bad, kind != TC_ALL_RANDOM);
            snprintf(cw, sizeof cw, "%s, %s", what, TC_KIND_NAMES[kind]);
            if (kind == TC_TRUNCATED) CHECK(m < bad[DV_BLOB_HDR_TOTAL_WORDS]);
            compare(g, cw, kind == TC_DAC_WIDTHS ? CHECKED_SHARED : CHECKED, CHECKED_C, bad, m, rays, cells);
        }
        free(bad);
        dacvox_free(NULL, w);
    }
done:
    free(rays);
    free(cells);
}

static void generated(gpu_state *g, dacvox_generator_kind kind, uint32_t size, uint32_t level, uint64_t seed)
{
    size_t n = 0;
    dacvox_voxel *v = tc_generate(kind, size, level, seed, &n);
    char name[64];
    snprintf(name, sizeof name, "%s %u", dacvox_generator_kind_name(kind),
             (unsigned)(kind == DACVOX_GEN_MENGER ? level : size));
    if (v) scene(g, name, v, n, seed);
    dacvox_free(NULL, v);
}

/* Rays into a cube of side 2^levels from around it (random directions and near-diagonals). */
static void cube_rays(uint32_t levels, uint64_t seed, dacvox_ray *rays, int32_t *cells)
{
    float side = (float)(1u << (levels < 30 ? levels : 30));
    tu_rng rng;
    size_t i;
    int a;
    tu_rng_seed(&rng, seed);
    for (i = 0; i < RAYS; i++) {
        for (a = 0; a < 3; a++) rays[i].origin[a] = tt_range(&rng, -0.1f * side, 1.1f * side);
        tt_direction(&rng, rays[i].dir);
        if (i % 4 == 0)
            for (a = 0; a < 3; a++) {
                rays[i].origin[a] = -tt_range(&rng, 0.0f, 2.0f);
                rays[i].dir[a] = side * (1.0f + tt_range(&rng, 0.0f, 0.01f));
            }
        rays[i].t_max = i % 8 == 7 ? tt_range(&rng, 0.0f, 4.0f) : INFINITY;
        for (a = 0; a < 3; a++) cells[3 * i + a] = (int32_t)tt_range(&rng, -2.0f, side + 2.0f);
    }
}

/* The crafted blobs: all-occupied cubes (2^9 under the default cap, 2^21 under the 2048 cap),
 * and headers deeper than the stack. */
static void crafted(gpu_state *g)
{
    static dacvox_ray rays[RAYS];
    static int32_t cells[3 * RAYS];
    static const struct {
        uint32_t levels;
        int program;
        reference ref;
    } cubes[] = {{9, CHECKED, CHECKED_C}, {21, CAPPED, CAPPED_C}, {25, CHECKED, CHECKED_C}, {31, CHECKED_SHARED, CHECKED_C}};
    size_t i, n;
    for (i = 0; i < sizeof cubes / sizeof cubes[0]; i++) {
        uint32_t *w = tc_full_blob(cubes[i].levels, &n);
        char what[64];
        if (!w) return;
        snprintf(what, sizeof what, "full cube 2^%u%s", cubes[i].levels,
                 cubes[i].levels > 21 ? " (deeper than the stack)" : "");
        cube_rays(cubes[i].levels, i, rays, cells);
        tg_max_steps = 2048;
        compare(g, what, cubes[i].program, cubes[i].ref, w, n, rays, cells);
        free(w);
    }
}

int main(void)
{
    gpu_state g;
    dacvox_gpu_options go;
    dacvox_error err;
    dacvox_status st;
    int p;

    memset(&g, 0, sizeof g);
    dacvox_gpu_options_defaults(&go);
    go.shader_cache_dir = tu_tmp_path("mesa_shader_cache");
    st = dacvox_gpu_create(&go, &g.gpu, &err);
    if (st == DACVOX_ERROR_UNSUPPORTED) return tu_skip("test_gpu_checked", err.message);
    CHECK_STATUS(st, DACVOX_OK);
    if (st != DACVOX_OK) return tu_finish("test_gpu_checked");
    printf("GPU: %s\n", dacvox_gpu_describe(g.gpu));
    for (p = 0; p < PROGRAMS; p++) g.program[p] = tg_program(g.gpu, PROGRAM_NAMES[p], PROGRAM_DEFINES[p]);
    { /* the other checked combinations compile */
        static const char *const more[] = {"#define DACVOX_BOUNDS_CHECK 1\n#define DACVOX_SVDAG32 1\n",
                                           "#define DACVOX_BOUNDS_CHECK 1\nuniform uint blob_words;\n"
                                           "#define DACVOX_BUFFER_WORDS blob_words\n"};
        size_t i;
        for (i = 0; i < sizeof more / sizeof more[0]; i++) dacvox_gpu_program_destroy(tg_program(g.gpu, more[i], more[i]));
    }
    if (tu_failures == 0) {
        generated(&g, DACVOX_GEN_MENGER, 0, 2, 1);
        generated(&g, DACVOX_GEN_TERRAIN, 20, 0, 2);
        generated(&g, DACVOX_GEN_COLOR_TEST, 0, 0, 3);
        crafted(&g);
        printf("%llu blobs on the GPU: %llu rays, %llu hits, %llu misses; %llu lookups, %llu solid\n",
               (unsigned long long)g.blobs, (unsigned long long)g.rays, (unsigned long long)g.hits,
               (unsigned long long)(g.rays - g.hits), (unsigned long long)g.lookups, (unsigned long long)g.solid);
    }
    for (p = 0; p < PROGRAMS; p++) dacvox_gpu_program_destroy(g.program[p]);
    dacvox_gpu_destroy(g.gpu);
    return tu_finish("test_gpu_checked");
}
#endif
