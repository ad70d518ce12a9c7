/* The GLSL include against the CPU traversal, through a real driver: glsl/dacvox.glsl compiled
 * by Mesa (llvmpipe here; whatever tools/gpu finds elsewhere) inside a test compute shader,
 * blobs uploaded as they are, 10000 rays per scene traced on both sides and compared hit for
 * hit: flag, cell, colour and normal identical, t within 1e-4 relative (and counted when not
 * bit-equal). Generated scenes and shared-corpus models (skipped when the corpus is absent), in
 * several blob layouts, with the level descriptors read from the blob and from shared memory
 * (DACVOX_SHARED_LEVELS), the SVDAG32 baseline (DACVOX_SVDAG32), the thesis DAC baseline
 * (DACVOX_THESIS: every ray's hit equal to the CPU thesis mode's), any-hit queries and point
 * lookups; the per-ray stack local and in shared memory (DACVOX_SHARED_STACK: the generic shader
 * with shared levels, the baselines' generic shaders). Every blob is also traced by a shader
 * specialised for it (dacvox_blob_glsl_defines), alone, with the benchmark switch
 * DVT_NODE_IN_REGISTERS and with DACVOX_SHARED_STACK (an engine's option, faster in 8x8 work
 * groups on NVIDIA), the baselines by shaders whose stack has exactly their inner levels
 * (DACVOX_INNER_LEVELS), and each must be an empty scene to shaders specialised for less than
 * it uses (another leaf kind, fewer DAC levels, no unique children, one inner level fewer). A
 * later format minor's layout of a blob (a grown header) gives the original's answers to the
 * generic shader and none to the specialised one. Skips (77) only when no OpenGL 4.3 context
 * can be created at all. */
#include "dacvox/traverse.h"
#include "harness.h"
#include "test_blob_later_minor.h"
#include "test_traverse_ref.h"
#include "traverse.h"

#ifdef DACVOX_NO_GPU
int main(void) { return tu_skip("test_gpu_traverse", "built without tools/gpu (no EGL or OSMesa found)"); }
#else
#include "test_gpu_shader.h"

#include <stdio.h>

#define RAYS 10000

enum {
    BLOB, BLOB_SHARED, BLOB_SPEC, BLOB_SPEC_REGS, BLOB_SPEC_STACK, SVDAG32, THESIS, SVDAG32_DEPTH, THESIS_DEPTH, PROGRAMS
};
/* the programs from BLOB_SPEC on but SVDAG32 and THESIS are set per blob (spec_program) */
#define PER_BLOB(p) ((p) >= BLOB_SPEC && (p) != SVDAG32 && (p) != THESIS)
static const char *const PROGRAM_NAMES[PROGRAMS] = {"blob",
                                                    "blob, shared-memory levels and stack",
                                                    "blob, specialised",
                                                    "blob, specialised, node in registers",
                                                    "blob, specialised, shared-memory stack",
                                                    "svdag32, shared-memory stack",
                                                    "thesis DAC, shared-memory stack",
                                                    "svdag32, stack of its depth",
                                                    "thesis DAC, stack of its depth"};
static const char *const PROGRAM_DEFINES[PROGRAMS] = {
    "", "#define DACVOX_SHARED_LEVELS 1\n#define DACVOX_SHARED_STACK 1\n", NULL /* BLOB_SPEC: per blob, spec_program */,
    NULL /* BLOB_SPEC_REGS: the same + DVT_NODE_IN_REGISTERS */, NULL /* BLOB_SPEC_STACK: + DACVOX_SHARED_STACK */,
    "#define DACVOX_SVDAG32 1\n#define DACVOX_SHARED_STACK 1\n", "#define DACVOX_THESIS 1\n#define DACVOX_SHARED_STACK 1\n",
    NULL /* SVDAG32_DEPTH: + DACVOX_INNER_LEVELS */, NULL /* THESIS_DEPTH: likewise */};

/* Specialised programs, compiled once per set of defines. */
#define SPEC_CACHE 160

typedef struct gpu_state {
    dacvox_gpu *gpu;
    dacvox_gpu_program *program[PROGRAMS]; /* PER_BLOB ones: the blob's, set per blob */
    char spec_defines[SPEC_CACHE][2 * DACVOX_GLSL_DEFINES_SIZE];
    dacvox_gpu_program *spec[SPEC_CACHE];
    int specs;
    int saw_deep_dac, saw_dac2, saw_unique, saw_no_unique; /* among the specialised shaders that traced */
    uint64_t rays, bit_equal_t, hits, mismatch_rays;
} gpu_state;

static dacvox_gpu_program *spec_program(gpu_state *g, const char *defines)
{
    int i;
    for (i = 0; i < g->specs; i++)
        if (!strcmp(g->spec_defines[i], defines)) return g->spec[i];
    CHECK(g->specs < SPEC_CACHE);
    if (g->specs == SPEC_CACHE) return NULL;
    strcpy(g->spec_defines[g->specs], defines);
    g->spec[g->specs] = tg_program(g->gpu, defines, defines);
    return g->spec[g->specs++];
}

static int gpu_run(gpu_state *g, int p, const uint32_t *words, size_t num_words, const uint32_t *queries, size_t n,
                   uint32_t kind, uint32_t *out)
{
    return tg_run(g->gpu, g->program[p], words, num_words, queries, n, kind, out);
}

/* The structure one program traces, with the CPU's answers for it. */
typedef struct target {
    const char *scene, *layout;
    int program;
    const uint32_t *words;
    size_t num_words;
    const dacvox_traversal *tr; /* blob programs */
    const dv_svdag32 *sv;       /* SVDAG32 */
    const dv_thesis_trace *th;  /* thesis DAC */
} target;

static void cpu_first(const target *t, const dacvox_ray *rays, size_t n, dacvox_hit *hits)
{
    if (t->sv) CHECK_STATUS(dv_svdag32_trace_first_hits(t->sv, rays, n, hits, NULL), DACVOX_OK);
    else if (t->th) CHECK_STATUS(dv_thesis_trace_first_hits(t->th, rays, n, hits, NULL), DACVOX_OK);
    else CHECK_STATUS(dacvox_trace_first_hits(t->tr, rays, n, hits, NULL, NULL), DACVOX_OK);
}

static void cpu_any(const target *t, const dacvox_ray *rays, size_t n, uint8_t *flags)
{
    if (t->sv) CHECK_STATUS(dv_svdag32_trace_any_hits(t->sv, rays, n, flags, NULL), DACVOX_OK);
    else if (t->th) CHECK_STATUS(dv_thesis_trace_any_hits(t->th, rays, n, flags, NULL), DACVOX_OK);
    else CHECK_STATUS(dacvox_trace_any_hits(t->tr, rays, n, flags, NULL, NULL), DACVOX_OK);
}

static void cpu_lookup(const target *t, const int32_t *cells, size_t n, uint8_t *values)
{
    if (t->sv) CHECK_STATUS(dv_svdag32_trace_lookups(t->sv, cells, n, values, NULL), DACVOX_OK);
    else if (t->th) CHECK_STATUS(dv_thesis_trace_lookups(t->th, cells, n, values, NULL), DACVOX_OK);
    else CHECK_STATUS(dacvox_trace_lookups(t->tr, cells, n, values, NULL, NULL), DACVOX_OK);
}

/* Traces the rays (and looks up the cells) on the GPU and on the CPU and compares. */
static void compare(gpu_state *g, const target *t, const dacvox_ray *rays, size_t n, const int32_t *cells,
                    size_t num_cells)
{
    uint32_t *q = (uint32_t *)calloc((n > num_cells ? n : num_cells) * QUERY_WORDS, 4);
    uint32_t *ans = (uint32_t *)calloc((n > num_cells ? n : num_cells) * ANSWER_WORDS, 4);
    dacvox_hit *hits = (dacvox_hit *)calloc(n, sizeof *hits);
    uint8_t *flags = (uint8_t *)calloc(n > num_cells ? n : num_cells, 1);
    size_t i, bad = 0, t_off = 0;
    int a;
    CHECK(q && ans && hits && flags);
    if (!q || !ans || !hits || !flags) goto done;
    tg_ray_queries(rays, n, q);
    cpu_first(t, rays, n, hits);
    CHECK(gpu_run(g, t->program, t->words, t->num_words, q, n, 0, ans));
    for (i = 0; i < n; i++) {
        const uint32_t *r = ans + ANSWER_WORDS * i;
        const dacvox_hit *h = &hits[i];
        float gt = tg_bits_float(r[1]);
        int same = r[0] == h->hit && r[8] == h->color && tt_t_close(gt, h->t);
        for (a = 0; a < 3; a++)
            same = same && (int32_t)r[2 + a] == h->cell[a] && (int32_t)r[5 + a] == h->normal[a];
        if (!same && bad++ < 3)
            fprintf(stderr,
                    "%s / %s / %s: ray %lu o=(%.9g %.9g %.9g) d=(%.9g %.9g %.9g)\n"
                    "  cpu: hit %u t=%.9g cell %d %d %d n %d %d %d c %u\n"
                    "  gpu: hit %u t=%.9g cell %d %d %d n %d %d %d c %u\n",
                    t->scene, t->layout, PROGRAM_NAMES[t->program], (unsigned long)i, rays[i].origin[0],
                    rays[i].origin[1], rays[i].origin[2], rays[i].dir[0], rays[i].dir[1], rays[i].dir[2], h->hit,
                    h->t, h->cell[0], h->cell[1], h->cell[2], h->normal[0], h->normal[1], h->normal[2], h->color,
                    r[0], gt, (int)r[2], (int)r[3], (int)r[4], (int)r[5], (int)r[6], (int)r[7], r[8]);
        if (same && h->hit && tg_float_bits(gt) != tg_float_bits(h->t)) t_off++;
        g->hits += h->hit;
    }
    g->rays += n;
    g->bit_equal_t += n - t_off;
    CHECK_MSG(bad == 0, "%s / %s / %s: %lu of %lu first hits differ between GPU and CPU", t->scene, t->layout,
              PROGRAM_NAMES[t->program], (unsigned long)bad, (unsigned long)n);
    if (t_off) printf("  %s / %s / %s: %lu hits with t equal within 1e-4 but not bit-equal\n", t->scene, t->layout,
                      PROGRAM_NAMES[t->program], (unsigned long)t_off);

    /* any hit */
    cpu_any(t, rays, n, flags);
    CHECK(gpu_run(g, t->program, t->words, t->num_words, q, n, 1, ans));
    for (i = 0, bad = 0; i < n; i++) bad += ans[ANSWER_WORDS * i] != flags[i];
    CHECK_MSG(bad == 0, "%s / %s / %s: %lu any-hit answers differ", t->scene, t->layout, PROGRAM_NAMES[t->program],
              (unsigned long)bad);

    /* lookups */
    tg_cell_queries(cells, num_cells, q);
    cpu_lookup(t, cells, num_cells, flags);
    CHECK(gpu_run(g, t->program, t->words, t->num_words, q, num_cells, 2, ans));
    for (i = 0, bad = 0; i < num_cells; i++) bad += ans[ANSWER_WORDS * i] != flags[i];
    CHECK_MSG(bad == 0, "%s / %s / %s: %lu of %lu lookups differ", t->scene, t->layout, PROGRAM_NAMES[t->program],
              (unsigned long)bad, (unsigned long)num_cells);
done:
    free(q);
    free(ans);
    free(hits);
    free(flags);
}

#define SPEC_FORMAT                                                                                                    \
    "#define DACVOX_LEAF_KIND %u\n#define DACVOX_DAC_LEVELS %u\n#define DACVOX_UNIQUE_CHILDREN %u\n"                   \
    "#define DACVOX_INNER_LEVELS %u\n"

/* A shader that does not fit the words (specialised for less than they use): every first hit,
 * any hit and lookup must miss. */
static void expect_empty(gpu_state *g, const char *defines, const char *scene, const char *layout, const char *why,
                         const uint32_t *words, size_t num_words, const dacvox_ray *rays, const int32_t *cells,
                         size_t num_cells)
{
    uint32_t *q = (uint32_t *)calloc((RAYS > num_cells ? RAYS : num_cells) * QUERY_WORDS, 4);
    uint32_t *ans = (uint32_t *)calloc((RAYS > num_cells ? RAYS : num_cells) * ANSWER_WORDS, 4);
    dacvox_gpu_program *p = spec_program(g, defines);
    size_t i, hits = 0, any = 0, found = 0;
    CHECK(q && ans);
    if (q && ans && p) {
        tg_ray_queries(rays, RAYS, q);
        CHECK(tg_run(g->gpu, p, words, num_words, q, RAYS, 0, ans));
        for (i = 0; i < RAYS; i++) hits += ans[ANSWER_WORDS * i] != 0;
        CHECK(tg_run(g->gpu, p, words, num_words, q, RAYS, 1, ans));
        for (i = 0; i < RAYS; i++) any += ans[ANSWER_WORDS * i] != 0;
        tg_cell_queries(cells, num_cells, q);
        CHECK(tg_run(g->gpu, p, words, num_words, q, num_cells, 2, ans));
        for (i = 0; i < num_cells; i++) found += ans[ANSWER_WORDS * i] != 0;
        CHECK_MSG(hits == 0 && any == 0 && found == 0,
                  "%s / %s: a shader specialised for less (%s) answered %lu first hits, %lu any hits, %lu lookups",
                  scene, layout, why, (unsigned long)hits, (unsigned long)any, (unsigned long)found);
        g->mismatch_rays += RAYS;
    }
    free(q);
    free(ans);
}

/* Shaders specialised for less than the blob uses (each of the four lines of spec changed so
 * that the blob no longer fits). */
static void mismatches(gpu_state *g, const char *scene, const char *layout, const char *spec, const uint32_t *words,
                       size_t num_words, const dacvox_ray *rays, const int32_t *cells, size_t num_cells)
{
    static const char *const WHY[4] = {"another leaf kind", "fewer DAC levels", "no unique children",
                                       "one inner level fewer"};
    unsigned kind, dac, unique, inner, m;
    CHECK(sscanf(spec, SPEC_FORMAT, &kind, &dac, &unique, &inner) == 4);
    for (m = 0; m < 4; m++) {
        char wrong[DACVOX_GLSL_DEFINES_SIZE];
        if ((m == 1 && dac < 2) || (m == 2 && !unique) || (m == 3 && inner < 2)) continue; /* nothing less */
        snprintf(wrong, sizeof wrong, SPEC_FORMAT, m == 0 ? (kind + 1) % 5 : kind, m == 1 ? dac - 1 : dac,
                 m == 2 ? 0u : unique, m == 3 ? inner - 1 : inner);
        expect_empty(g, wrong, scene, layout, WHY[m], words, num_words, rays, cells, num_cells);
    }
}

/* The blob as a later minor lays it out (a header grown by 16 words): the generic shader, which
 * reads the header's and records' sizes, must give the CPU's answers for the original; a shader
 * specialised for the original (`spec`), which places the records at 1.0's sizes, none. */
static void later_minor(gpu_state *g, const char *scene, const char *spec, const uint32_t *words, size_t num_words,
                        const dacvox_traversal *tr, const dacvox_ray *rays, const int32_t *cells, size_t num_cells)
{
    size_t ln = 0;
    uint32_t *later = tb_later_minor(words, num_words, &ln);
    target t;
    CHECK(later != NULL);
    if (!later) return;
    memset(&t, 0, sizeof t);
    t.scene = scene;
    t.layout = "later minor";
    t.program = BLOB;
    t.words = later;
    t.num_words = ln;
    t.tr = tr;
    compare(g, &t, rays, RAYS, cells, num_cells);
    expect_empty(g, spec, scene, t.layout, "a grown header", later, ln, rays, cells, num_cells);
    free(later);
}

/* A baseline (SVDAG32 or thesis DAC: define) traced by a shader whose stack has its `inner`
 * levels, against the CPU; one level fewer is an empty scene. */
static void baseline_depth(gpu_state *g, target *t, int program, const char *define, uint32_t inner,
                           const dacvox_ray *rays, const int32_t *cells, size_t num_cells)
{
    char defines[96];
    snprintf(defines, sizeof defines, "%s#define DACVOX_INNER_LEVELS %u\n", define, (unsigned)inner);
    g->program[program] = spec_program(g, defines);
    t->program = program;
    compare(g, t, rays, RAYS, cells, num_cells);
    if (inner < 2) return;
    snprintf(defines, sizeof defines, "%s#define DACVOX_INNER_LEVELS %u\n", define, (unsigned)inner - 1u);
    expect_empty(g, defines, t->scene, t->layout, "one inner level fewer", t->words, t->num_words, rays, cells,
                 num_cells);
}

/* The layouts traced on the GPU (a subset of TT_VARIANTS, llvmpipe being slow). */
static const tt_variant LAYOUTS[] = {
    {"colour 2^3", 0, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"geometry 2^3", 1, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"colour 2^3 dac+unique", 0, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO},
    {"colour 4^3 plain", 0, 4, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_AUTO}, /* specialised: no unique children */
    {"geometry 2^3 table", 1, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_NEVER},
    {"geometry 4^3", 1, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
};

/* All programs and layouts (the first two layouts only when !all) on one voxel set. */
static void run_scene(gpu_state *g, const char *name, const dacvox_voxel *v, size_t n, uint64_t seed, int all)
{
    tt_grid grid;
    tu_rng rng;
    tt_ray *tr = (tt_ray *)malloc(RAYS * sizeof *tr);
    dacvox_ray *rays = (dacvox_ray *)malloc(RAYS * sizeof *rays);
    int32_t *cells;
    size_t i, num_cells = 0, max_cells = 60000, li;
    int64_t x, y, z;
    CHECK(tr && rays && tt_grid_init(&grid, v, n));
    if (!tr || !rays || !grid.cells) return;
    tu_rng_seed(&rng, seed);
    tt_make_rays(&rng, &grid, v, n, tr, RAYS);
    for (i = 0; i < RAYS; i++) {
        memcpy(rays[i].origin, tr[i].o, sizeof tr[i].o);
        memcpy(rays[i].dir, tr[i].d, sizeof tr[i].d);
        rays[i].t_max = tr[i].t_max;
    }
    /* lookups: every cell of the box and its border when small, else random ones */
    cells = (int32_t *)malloc(max_cells * 3 * sizeof *cells);
    CHECK(cells != NULL);
    if (!cells) return;
    if ((grid.size[0] + 2) * (grid.size[1] + 2) * (grid.size[2] + 2) <= (int64_t)max_cells) {
        for (z = (int64_t)grid.min[2] - 1; z <= (int64_t)grid.max[2] + 1; z++)
            for (y = (int64_t)grid.min[1] - 1; y <= (int64_t)grid.max[1] + 1; y++)
                for (x = (int64_t)grid.min[0] - 1; x <= (int64_t)grid.max[0] + 1; x++) {
                    cells[3 * num_cells] = (int32_t)x;
                    cells[3 * num_cells + 1] = (int32_t)y;
                    cells[3 * num_cells + 2] = (int32_t)z;
                    num_cells++;
                }
    } else {
        for (; num_cells < max_cells; num_cells++) {
            int a;
            for (a = 0; a < 3; a++)
                cells[3 * num_cells + a] = (int32_t)(grid.min[a] + (int64_t)tu_rng_below(&rng, (uint32_t)grid.size[a]));
            if (num_cells % 2 && n) { /* half of them on voxels */
                const dacvox_voxel *p = &v[tu_rng_below(&rng, (uint32_t)n)];
                cells[3 * num_cells] = p->x;
                cells[3 * num_cells + 1] = p->y;
                cells[3 * num_cells + 2] = p->z;
            }
        }
    }
    for (li = 0; li < (all ? sizeof LAYOUTS / sizeof LAYOUTS[0] : 2); li++) {
        const tt_variant *lo = &LAYOUTS[li];
        dacvox_dag *dag = tt_build_dag(name, v, n, lo->geometry, lo->leaf_side);
        dacvox_blob_options o;
        dacvox_traversal trav;
        char spec[DACVOX_GLSL_DEFINES_SIZE];
        uint32_t *words = NULL;
        size_t num = 0;
        target t;
        int p;
        CHECK(dag != NULL);
        if (!dag) continue;
        dacvox_blob_options_defaults(&o);
        o.force_plain = lo->force_plain;
        o.force_dac = lo->force_dac;
        o.unique_children = lo->unique;
        o.leaf_masks_inline = lo->geometry && lo->leaf_side == 2 ? lo->inline_masks : DACVOX_BLOB_AUTO;
        CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &words, &num, NULL), DACVOX_OK);
        dacvox_dag_destroy(dag);
        if (!words) continue;
        CHECK_STATUS(dacvox_traversal_init(&trav, words, num, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_blob_glsl_defines(words, num, spec, sizeof spec, NULL), DACVOX_OK);
        g->program[BLOB_SPEC] = spec_program(g, spec);
        {
            /* the benchmark switch that keeps the current node in registers
             * (bench/device_variants.txt) */
            char regs[2 * DACVOX_GLSL_DEFINES_SIZE];
            snprintf(regs, sizeof regs, "#define DVT_NODE_IN_REGISTERS 1\n%s", spec);
            g->program[BLOB_SPEC_REGS] = spec_program(g, regs);
            /* the per-ray stack in shared memory (DACVOX_SHARED_STACK, an engine's option) */
            snprintf(regs, sizeof regs, "#define DACVOX_SHARED_STACK 1\n%s", spec);
            g->program[BLOB_SPEC_STACK] = spec_program(g, regs);
        }
        g->saw_deep_dac |= strstr(spec, "DACVOX_DAC_LEVELS 1\n") == NULL;
        g->saw_dac2 |= strstr(spec, "DACVOX_DAC_LEVELS 2\n") != NULL; /* its own straight reader */
        g->saw_unique |= strstr(spec, "DACVOX_UNIQUE_CHILDREN 1\n") != NULL;
        g->saw_no_unique |= strstr(spec, "DACVOX_UNIQUE_CHILDREN 0\n") != NULL;
        for (p = BLOB; p <= BLOB_SPEC_STACK; p++) {
            if (p == BLOB_SHARED && li > 1) continue; /* the descriptor source is layout-independent */
            memset(&t, 0, sizeof t);
            t.scene = name;
            t.layout = lo->name;
            t.program = p;
            t.words = words;
            t.num_words = num;
            t.tr = &trav;
            compare(g, &t, rays, RAYS, cells, num_cells);
        }
        if (li < 2 || all) mismatches(g, name, lo->name, spec, words, num, rays, cells, num_cells);
        if (li < 2) later_minor(g, name, spec, words, num, &trav, rays, cells, num_cells);
        dacvox_free(NULL, words);
    }
    {
        dacvox_dag *dag = tt_build_dag(name, v, n, 1, 4);
        dv_svdag32 sv;
        target t;
        CHECK(dag && dv_svdag32_build(dag, NULL, &sv, NULL) == DACVOX_OK);
        dacvox_dag_destroy(dag);
        memset(&t, 0, sizeof t);
        t.scene = name;
        t.layout = "svdag32";
        t.program = SVDAG32;
        t.words = sv.words;
        t.num_words = sv.word_count;
        t.sv = &sv;
        compare(g, &t, rays, RAYS, cells, num_cells);
        baseline_depth(g, &t, SVDAG32_DEPTH, "#define DACVOX_SVDAG32 1\n", sv.words[DV_SVDAG32_LEAF_DEPTH], rays, cells,
                       num_cells);
        dv_svdag32_free(&sv);
    }
    {
        dacvox_dag *dag = tt_build_dag(name, v, n, 0, 2);
        dv_thesis_trace th;
        target t;
        CHECK(dag && dv_thesis_trace_from_dag(dag, NULL, &th, NULL) == DACVOX_OK);
        dacvox_dag_destroy(dag);
        memset(&t, 0, sizeof t);
        t.scene = name;
        t.layout = "thesis DAC";
        t.program = THESIS;
        t.words = th.words;
        t.num_words = th.word_count;
        t.th = &th;
        compare(g, &t, rays, RAYS, cells, num_cells);
        baseline_depth(g, &t, THESIS_DEPTH, "#define DACVOX_THESIS 1\n", th.words[DV_THESIS_TRACE_LEVELS] - 1u, rays,
                       cells, num_cells);
        dv_thesis_trace_free(&th);
    }
    printf("%-40s %8lu voxels: compared\n", name, (unsigned long)n);
    free(cells);
    free(tr);
    free(rays);
    tt_grid_free(&grid);
}

static void generated(gpu_state *g, dacvox_generator_kind kind, uint32_t size, uint32_t level, uint64_t seed,
                      int all)
{
    dacvox_generator gen;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    char name[64];
    dacvox_generator_defaults(&gen, kind);
    gen.size = size;
    gen.level = level;
    gen.seed = seed;
    snprintf(name, sizeof name, "%s %u", dacvox_generator_kind_name(kind),
             (unsigned)(kind == DACVOX_GEN_MENGER ? level : size));
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
    if (v) run_scene(g, name, v, (size_t)n, seed + size + level, all);
    dacvox_free(NULL, v);
}

static void corpus_model(gpu_state *g, const char *dir, const char *file, uint64_t seed)
{
    char path[512];
    dacvox_scene *scene = NULL;
    dacvox_error err;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    if (dacvox_vox_read_file(path, NULL, &scene, &err) != DACVOX_OK) {
        CHECK_MSG(0, "%s: %s", path, err.message);
        return;
    }
    run_scene(g, file, scene->voxels, (size_t)scene->num_voxels, seed, 0);
    dacvox_scene_destroy(scene);
}

int main(void)
{
    gpu_state g;
    dacvox_gpu_options go;
    dacvox_error err;
    dacvox_status st;
    const char *dir = tu_corpus_dir();
    int p;

    memset(&g, 0, sizeof g);
    dacvox_gpu_options_defaults(&go);
    go.shader_cache_dir = tu_tmp_path("mesa_shader_cache");
    st = dacvox_gpu_create(&go, &g.gpu, &err);
    if (st == DACVOX_ERROR_UNSUPPORTED) return tu_skip("test_gpu_traverse", err.message);
    CHECK_STATUS(st, DACVOX_OK);
    if (st != DACVOX_OK) return tu_finish("test_gpu_traverse");
    printf("GPU: %s\n", dacvox_gpu_describe(g.gpu));
    for (p = 0; p < PROGRAMS; p++)
        if (PROGRAM_DEFINES[p]) g.program[p] = tg_program(g.gpu, PROGRAM_NAMES[p], PROGRAM_DEFINES[p]);
    if (tu_failures == 0) {
        generated(&g, DACVOX_GEN_MENGER, 0, 3, 1, 1);
        generated(&g, DACVOX_GEN_SPHERE, 21, 0, 2, 1);
        generated(&g, DACVOX_GEN_SHELL, 30, 0, 3, 0);
        generated(&g, DACVOX_GEN_TERRAIN, 40, 0, 4, 0);
        generated(&g, DACVOX_GEN_COLOR_TEST, 0, 0, 5, 0);
        if (dir) {
            corpus_model(&g, dir, "voxel-model/chr_knight.vox", 6);
            corpus_model(&g, dir, "voxel-model/T-Rex.vox", 7);
            corpus_model(&g, dir, "thesis/castle.vox", 8);
            corpus_model(&g, dir, "thesis/teapot.vox", 9);
            corpus_model(&g, dir, "voxel-model/maze.vox", 10);
        } else {
            printf("shared corpus absent: corpus models skipped\n");
        }
        printf("%llu rays, %llu hits; t bit-equal on %llu of them\n", (unsigned long long)g.rays,
               (unsigned long long)g.hits, (unsigned long long)g.bit_equal_t);
        printf("%d specialised shaders; %llu rays through shaders specialised for less: all missed\n", g.specs,
               (unsigned long long)g.mismatch_rays);
        CHECK_MSG(g.saw_deep_dac && g.saw_dac2 && g.saw_unique && g.saw_no_unique,
                  "the specialised shaders must include a DAC deeper than 1, one of two levels and both unique "
                  "settings");
    }
    for (p = 0; p < PROGRAMS; p++)
        if (!PER_BLOB(p)) dacvox_gpu_program_destroy(g.program[p]);
    for (p = 0; p < g.specs; p++) dacvox_gpu_program_destroy(g.spec[p]);
    dacvox_gpu_destroy(g.gpu);
    return tu_finish("test_gpu_traverse");
}
#endif
