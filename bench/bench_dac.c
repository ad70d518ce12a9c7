/* DAC and rank directory: encode speed, random-access reads per second (CPU, one thread),
 * sizes and expected 32-bit reads per access; for the rank directory layouts considered,
 * bytes per node, reads and 64-byte lines per query, counted over every node; and the sizes
 * of the real pointer sequences of the shared corpus's DAGs (2^3 colour leaves).
 * Usage: bench_dac [log2 n = 24] */
#include "dac.h"
#include "dag.h"
#include "rank.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static uint32_t rnd(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (uint32_t)((rng_state * 0x2545F4914F6CDD1Dull) >> 32);
}

static double seconds(clock_t a, clock_t b) { return (double)(b - a) / CLOCKS_PER_SEC; }

/* Best of a few runs: the machine is shared, the minimum is the least disturbed. */
#define REPEATS 3

static uint32_t draw(int dist)
{
    uint32_t x = rnd(), u;
    switch (dist) {
    case 0: u = rnd() | 1u; return (UINT32_MAX / u - 1u) % 50000u; /* Zipf-like level pointers */
    case 1: return x >> (rnd() % 32);                            /* geometric bit length */
    default: return rnd() % 1000 ? (x & 15u) : x;                /* 4-bit, 0.1% outliers */
    }
}

static const char *const dist_names[] = {"zipf<50k", "geometric", "4bit+0.1%"};

static void bench_plan(const char *name, const uint32_t *v, size_t n, const dv_dac_plan *plan, const uint32_t *idx,
                       size_t queries)
{
    uint32_t *words = (uint32_t *)malloc((size_t)plan->words * sizeof *words);
    dv_dac_desc d;
    dacvox_error e;
    clock_t t0, t1;
    double encode = 1e30, random_reads = 1e30, sequential = 1e30;
    size_t i;
    uint32_t sum = 0;
    unsigned l, rep;
    for (rep = 0; rep < REPEATS; rep++) {
        t0 = clock();
        if (!words || dv_dac_serialize(v, n, plan, words, (size_t)plan->words, 0, &d, &e) != DACVOX_OK) {
            fprintf(stderr, "serialise failed\n");
            exit(1);
        }
        t1 = clock();
        if (seconds(t0, t1) < encode) encode = seconds(t0, t1);
        for (i = 0; i < queries; i++) sum += dv_dac_get(words, d, idx[i]);
        t0 = clock();
        if (seconds(t1, t0) < random_reads) random_reads = seconds(t1, t0);
        for (i = 0; i < n; i++) sum += dv_dac_get(words, d, (uint32_t)i);
        t1 = clock();
        if (seconds(t0, t1) < sequential) sequential = seconds(t0, t1);
    }
    printf("  %-13s %6.3f bits/value %5.2f reads/access  encode %6.1f Mvalues/s  random %5.1f M/s  "
           "sequential %6.1f M/s  widths",
           name, 32.0 * (double)plan->words / (double)n, plan->reads, (double)n / encode / 1e6,
           (double)queries / random_reads / 1e6, (double)n / sequential / 1e6);
    for (l = 0; l < plan->levels; l++) printf(" %u", plan->widths[l]);
    printf("  (checksum %08x)\n", sum);
    free(words);
}

/* Word offsets read by one query in each rank-directory layout, from its first group. */
static unsigned reads_count_then_4(uint32_t node, uint32_t *w) /* [count][4 masks] per 4 nodes */
{
    w[0] = node / 4 * 2;
    w[1] = node / 4 * 2 + 1;
    return 2;
}
static unsigned reads_mid_8(uint32_t node, uint32_t *w) /* [4 masks][count][4 masks] per 8 nodes */
{
    w[0] = node / 8 * 3 + 1;
    w[1] = node / 8 * 3 + (node % 8 < 4 ? 0 : 2);
    return 2;
}
static unsigned reads_group_45(uint32_t node, uint32_t *w) /* ours: [A][15 x (3 masks + rel)] */
{
    w[0] = node / 45 * 16;
    w[1] = node / 45 * 16 + 1 + node % 45 / 3;
    return 2;
}

static void rank_layouts(void)
{
    static const struct {
        const char *name;
        double words_per_node;
        unsigned (*reads)(uint32_t, uint32_t *);
    } layouts[] = {
        {"[count][4 masks]", 2.0 / 4.0, reads_count_then_4},
        {"[4 masks][count][4 masks]", 3.0 / 8.0, reads_mid_8},
        {"[A][15 x (3 masks|rel8)] (ours)", 16.0 / 45.0, reads_group_45},
    };
    const uint32_t nodes = 45u * 64u * 20u;
    unsigned k;
    printf("rank directory layouts (%u nodes; 64-byte lines per query with the first group on a line\n"
           "boundary, and averaged over the 16 word offsets of the first group):\n", nodes);
    for (k = 0; k < sizeof layouts / sizeof layouts[0]; k++) {
        uint64_t reads = 0, lines_aligned = 0, lines_any = 0;
        uint32_t node, off;
        for (node = 0; node < nodes; node++) {
            uint32_t w[4];
            unsigned n = layouts[k].reads(node, w);
            reads += n;
            for (off = 0; off < 16; off++) {
                unsigned lines = 1 + ((off + w[1]) / 16 != (off + w[0]) / 16);
                lines_any += lines;
                if (off == 0) lines_aligned += lines;
            }
        }
        printf("  %-34s %6.3f bytes/node  %4.2f reads/query  %5.3f lines aligned  %5.3f lines any\n",
               layouts[k].name, 4.0 * layouts[k].words_per_node, (double)reads / nodes,
               (double)lines_aligned / nodes, (double)lines_any / nodes / 16.0);
    }
}

static void bench_rank(size_t n, const uint32_t *idx, size_t queries)
{
    uint8_t *m = (uint8_t *)malloc(n);
    size_t words_n = (size_t)dv_rank_words(n), i;
    uint32_t *words = (uint32_t *)malloc(words_n * sizeof *words), sum = 0;
    dv_rank_desc d;
    dacvox_error e;
    clock_t t0, t1;
    double build = 1e30, query = 1e30;
    unsigned rep;
    if (!m || !words) exit(1);
    for (i = 0; i < n; i++) m[i] = (uint8_t)(rnd() | 1u);
    for (rep = 0; rep < REPEATS; rep++) {
        t0 = clock();
        if (dv_rank_serialize(m, n, words, words_n, 0, &d, &e) != DACVOX_OK) {
            fprintf(stderr, "rank serialise failed\n");
            exit(1);
        }
        t1 = clock();
        if (seconds(t0, t1) < build) build = seconds(t0, t1);
        for (i = 0; i < queries; i++) {
            uint32_t mask, base;
            dv_rank_mask_and_base(words, d, idx[i] % (uint32_t)n, &mask, &base);
            sum += mask + base;
        }
        t0 = clock();
        if (seconds(t1, t0) < query) query = seconds(t1, t0);
    }
    printf("rank directory: %zu nodes, %.3f bytes/node, build %.1f Mnodes/s, random mask+base %.1f M/s "
           "(checksum %08x)\n",
           n, 4.0 * (double)words_n / (double)n, (double)n / build / 1e6, (double)queries / query / 1e6, sum);
    free(words);
    free(m);
}

#define N_LAMBDAS 6
static const double lambdas[N_LAMBDAS] = {0.0, 1.0, 2.0, 4.0, 8.0, 32.0};

typedef struct corpus_totals {
    uint64_t files, nodes, pointers, rank_words, plain;
    double plain_reads;
    uint64_t words[N_LAMBDAS];  /* DAC words per access cost */
    double reads[N_LAMBDAS];    /* expected reads, summed over pointers */
    uint64_t plain_levels[N_LAMBDAS], levels;
} corpus_totals;

static void add_level(corpus_totals *t, const dv_dag_level *lv)
{
    uint32_t n = lv->first[lv->count];
    dv_dac_histogram h;
    dv_dac_options opt;
    dv_dac_plan plan;
    dacvox_error e;
    unsigned k;
    dv_dac_histogram_build(lv->children, n, &h);
    dv_dac_options_defaults(&opt);
    if (dv_dac_plan_plain(&h, &plan, &e) != DACVOX_OK) exit(1);
    t->plain += plan.words;
    t->plain_reads += plan.reads * n;
    for (k = 0; k < N_LAMBDAS; k++) {
        opt.access_cost = lambdas[k];
        if (dv_dac_plan_optimal(&h, &opt, &plan, &e) != DACVOX_OK) exit(1);
        t->words[k] += plan.words;
        t->reads[k] += plan.reads * n;
        t->plain_levels[k] += plan.levels <= 1;
    }
    t->levels++;
    t->nodes += lv->count;
    t->pointers += n;
    t->rank_words += dv_rank_words(lv->count);
}

static void print_totals(const corpus_totals *tp);

static void corpus(void)
{
    char path[1024], line[4096];
    FILE *manifest;
    corpus_totals t;
    memset(&t, 0, sizeof t);
    snprintf(path, sizeof path, "%s/MANIFEST.tsv", DACVOX_CORPUS_DIR);
    manifest = fopen(path, "r");
    if (!manifest) {
        printf("corpus: %s absent, skipped\n", path);
        return;
    }
    while (fgets(line, sizeof line, manifest)) {
        dacvox_scene *scene = NULL;
        dacvox_dag *dag = NULL;
        char *tab = strchr(line, '\t');
        uint32_t level;
        if (!tab || !strncmp(line, "file\t", 5)) continue;
        *tab = '\0';
        snprintf(path, sizeof path, "%s/%s", DACVOX_CORPUS_DIR, line);
        if (dacvox_vox_read_file(path, NULL, &scene, NULL) == DACVOX_OK &&
            dacvox_dag_build_voxels(scene->voxels, (size_t)scene->num_voxels, NULL, &dag, NULL) == DACVOX_OK) {
            t.files++;
            for (level = 0; level < dag->inner_levels; level++) add_level(&t, &dag->level[level]);
        }
        dacvox_dag_destroy(dag);
        dacvox_scene_destroy(scene);
    }
    fclose(manifest);
    printf("corpus: %llu files (2^3 colour leaves), one structure per level:\n", (unsigned long long)t.files);
    print_totals(&t);
}

static void print_totals(const corpus_totals *tp)
{
    corpus_totals t = *tp;
    double p = (double)t.pointers;
    unsigned k;
    printf("  %llu inner nodes, %llu level-local child pointers\n", (unsigned long long)t.nodes,
           (unsigned long long)t.pointers);
    printf("  plain               %6.3f bits/pointer  %4.2f reads/access\n", 32.0 * (double)t.plain / p,
           t.plain_reads / p);
    for (k = 0; k < N_LAMBDAS; k++)
        printf("  dac lambda=%-4g     %6.3f bits/pointer  %4.2f reads/access  (%llu of %llu levels plain)\n",
               lambdas[k], 32.0 * (double)t.words[k] / p, t.reads[k] / p, (unsigned long long)t.plain_levels[k],
               (unsigned long long)t.levels);
    printf("  rank directories    %6.3f bytes/node (masks included)\n", 4.0 * (double)t.rank_words / (double)t.nodes);
}

/* Large generated scenes, built brick by brick. */
static void generated(dacvox_generator_kind kind, uint32_t size, uint32_t level)
{
    dacvox_generator gen;
    dacvox_dag *dag = NULL;
    int32_t lo[3], hi[3];
    corpus_totals t;
    uint32_t k;
    memset(&t, 0, sizeof t);
    dacvox_generator_defaults(&gen, kind);
    gen.size = size;
    gen.level = level;
    if (dacvox_generator_bounds(&gen, lo, hi, NULL) != DACVOX_OK ||
        dacvox_dag_build_bricks(lo, hi, 64, dacvox_generate_brick, &gen, NULL, &dag, NULL) != DACVOX_OK) {
        printf("%s: build failed, skipped\n", dacvox_generator_kind_name(kind));
        return;
    }
    for (k = 0; k < dag->inner_levels; k++) add_level(&t, &dag->level[k]);
    printf("%s %u (%llu voxels, 2^3 colour leaves):\n", dacvox_generator_kind_name(kind), kind == DACVOX_GEN_MENGER ? level : size,
           (unsigned long long)dag->voxel_count);
    print_totals(&t);
    dacvox_dag_destroy(dag);
}

int main(int argc, char **argv)
{
    unsigned log2n = argc > 1 ? (unsigned)atoi(argv[1]) : 24;
    size_t n = (size_t)1 << (log2n < 10 || log2n > 30 ? 24 : log2n), queries = (size_t)1 << 22, i;
    uint32_t *v = (uint32_t *)malloc(n * sizeof *v), *idx = (uint32_t *)malloc(queries * sizeof *idx);
    int dist;
    if (!v || !idx) return 1;
    for (i = 0; i < queries; i++) idx[i] = rnd() % (uint32_t)n;
    printf("bench_dac: n = %zu values, %zu random queries, one thread\n", n, queries);
    for (dist = 0; dist < 3; dist++) {
        dv_dac_options opt;
        dv_dac_choice ch;
        dv_dac_plan fast;
        dacvox_error e;
        clock_t t0, t1;
        for (i = 0; i < n; i++) v[i] = draw(dist);
        dv_dac_options_defaults(&opt);
        t0 = clock();
        if (dv_dac_choose(v, n, &opt, &ch, &e) != DACVOX_OK) return 1;
        t1 = clock();
        printf("%s (histogram + DP %.1f Mvalues/s):\n", dist_names[dist], (double)n / seconds(t0, t1) / 1e6);
        bench_plan("dac", v, n, &ch.dac, idx, queries);
        {
            dv_dac_histogram h;
            opt.access_cost = 8.0;
            dv_dac_histogram_build(v, n, &h);
            if (dv_dac_plan_optimal(&h, &opt, &fast, &e) != DACVOX_OK) return 1;
            bench_plan("dac lambda=8", v, n, &fast, idx, queries);
        }
        bench_plan("plain", v, n, &ch.plain, idx, queries);
    }
    bench_rank(n, idx, queries);
    rank_layouts();
    corpus();
    generated(DACVOX_GEN_TERRAIN, 2048, 0);
    generated(DACVOX_GEN_SHELL, 1024, 0);
    generated(DACVOX_GEN_MENGER, 0, 6);
    free(idx);
    free(v);
    return 0;
}
