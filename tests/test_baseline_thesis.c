/* The thesis layout and its DAC: decoding the word array, and decoding through the DAC, give
 * back exactly the input cells and colours; building from the side-1 and the side-2 colour DAG
 * gives the same words; the structure is what baseline.h promises (a linear scan of the nodes
 * tiles the array, every pointer is a node start, the nodes lie in pre-order of first visit,
 * inner nodes carry colour 0 and unit leaves mask 0, no node record is stored twice); the word
 * count equals the brute-force count of distinct cubes of test_dag_ref.h; every DAC'd word equals
 * the array's. Random, generated and corpus scenes; truncated and corrupted arrays; allocation
 * failure at every point. */
#include "baseline.h"
#include "test_dag_ref.h"

#include <stdlib.h>
#include <string.h>

/* A random scene in a box of random size at a random corner, with 1, 3 or 255 colours:
 * independent cells (pattern 0), 4^3-periodic blocks (1) or slabs of one colour per layer (2). */
static dacvox_voxel *random_scene(tu_rng *r, uint32_t max_side, unsigned pattern, size_t *n)
{
    uint32_t side[3], x, y, z, a, colours = tu_rng_below(r, 3) == 0 ? 255u : 1u + 2u * tu_rng_below(r, 2);
    int32_t corner[3];
    uint32_t density = 1 + tu_rng_below(r, 100);
    size_t cap = 16, m = 0;
    dacvox_voxel *v = (dacvox_voxel *)malloc(cap * sizeof *v);
    uint8_t block[64];
    for (a = 0; a < 3; a++) {
        side[a] = 1 + tu_rng_below(r, max_side);
        corner[a] = (int32_t)tu_rng_below(r, 2001) - 1000;
    }
    for (a = 0; a < 64; a++) block[a] = tu_rng_below(r, 100) < density ? (uint8_t)(1 + tu_rng_below(r, colours)) : 0;
    for (z = 0; z < side[2]; z++)
        for (y = 0; y < side[1]; y++)
            for (x = 0; x < side[0]; x++) {
                uint32_t c = pattern == 0 ? (tu_rng_below(r, 100) < density ? 1 + tu_rng_below(r, colours) : 0u)
                             : pattern == 1 ? block[(x & 3) + 4 * (y & 3) + 16 * (z & 3)]
                                            : (z % 4 < 2 ? 1 + z % colours : 0u);
                if (!c) continue;
                if (m == cap) v = (dacvox_voxel *)realloc(v, (cap *= 2) * sizeof *v);
                memset(&v[m], 0, sizeof v[m]);
                v[m].x = corner[0] + (int32_t)x;
                v[m].y = corner[1] + (int32_t)y;
                v[m].z = corner[2] + (int32_t)z;
                v[m].c = (uint8_t)c;
                m++;
            }
    *n = m;
    return v;
}

/* Brute force: a node per distinct non-empty cube of every depth down to unit voxels (one
 * header word each), a pointer per (distinct parent, non-empty octant). */
static uint64_t words_from_reference(const ref_dag *r, uint64_t *nodes)
{
    uint64_t w = 0;
    uint32_t d, i;
    *nodes = 0;
    for (d = 0; d < r->depths; d++) {
        w += r->level[d].count;
        *nodes += r->level[d].count;
        if (d > 0)
            for (i = 0; i < r->level[d].count; i++) w += r->level[d].refs[i];
    }
    return w;
}

static int same_voxels(dacvox_voxel *got, size_t got_n, const dacvox_voxel *v, size_t n, const char *what)
{
    size_t want_n, i;
    dacvox_voxel *want = ref_unique_voxels(v, n, 0, &want_n);
    int ok = got_n == want_n;
    if (got_n) qsort(got, got_n, sizeof *got, ref_cmp_voxel);
    for (i = 0; ok && i < want_n; i++)
        ok = got[i].x == want[i].x && got[i].y == want[i].y && got[i].z == want[i].z && got[i].c == want[i].c &&
             !got[i].reserved[0] && !got[i].reserved[1] && !got[i].reserved[2];
    if (!ok) fprintf(stderr, "%s: decoded %lu voxels, want %lu (first difference at %lu)\n", what,
                     (unsigned long)got_n, (unsigned long)want_n, (unsigned long)i);
    free(want);
    return ok;
}

/* ---- structure ---- */

static const uint32_t *g_words;
static int cmp_record(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    uint32_t nx = 1 + dv_popcount32(g_words[x] & 0xFFu), ny = 1 + dv_popcount32(g_words[y] & 0xFFu);
    if (nx != ny) return nx < ny ? -1 : 1;
    return memcmp(g_words + x, g_words + y, nx * sizeof(uint32_t));
}

/* Depth-first from the root, children in increasing octant, each node on first visit only: the
 * k-th first visit must be the k-th node of the linear scan. */
static void preorder(const uint32_t *w, uint32_t p, uint8_t *seen, const uint32_t *scan, size_t nscan, size_t *k,
                     int *fails)
{
    uint32_t mask = w[p] & 0xFFu, i;
    seen[p] = 1;
    if (*k >= nscan || scan[*k] != p) (*fails)++;
    (*k)++;
    for (i = 0; i < dv_popcount32(mask) && !*fails; i++)
        if (!seen[w[p + 1 + i]]) preorder(w, w[p + 1 + i], seen, scan, nscan, k, fails);
}

static void check_structure(const dv_thesis *t, const char *what)
{
    const uint32_t *w = t->words;
    size_t n = t->word_count, p = 0, nscan = 0, k = 0, i;
    uint32_t *scan = (uint32_t *)malloc((n ? n : 1) * sizeof(uint32_t));
    uint8_t *start = (uint8_t *)calloc(n ? n : 1, 1), *seen = (uint8_t *)calloc(n ? n : 1, 1);
    int fails = 0;
    uint32_t inner = 0, leaves = 0;
    /* the nodes tile the array, each header followed by its pointers */
    while (p < n) {
        uint32_t mask = w[p] & 0xFFu, colour = w[p] >> 8;
        if (mask ? colour != 0 : colour == 0 || colour > 255) fails++;
        mask ? inner++ : leaves++;
        start[p] = 1;
        scan[nscan++] = (uint32_t)p;
        p += 1 + dv_popcount32(mask);
    }
    CHECK_MSG(p == n && fails == 0, "%s: the node scan does not tile the array", what);
    CHECK(inner == t->inner_nodes && leaves == t->leaf_nodes);
    if (p == n && fails == 0) {
        for (i = 0; i < nscan; i++) {
            uint32_t q = scan[i], c;
            for (c = 0; c < dv_popcount32(w[q] & 0xFFu); c++)
                if (w[q + 1 + c] >= n || !start[w[q + 1 + c]]) fails++;
        }
        CHECK_MSG(fails == 0, "%s: a pointer does not land on a node start", what);
    }
    if (p == n && fails == 0 && n > 0) {
        preorder(w, 0, seen, scan, nscan, &k, &fails);
        CHECK_MSG(fails == 0 && k == nscan, "%s: nodes are not in pre-order of first visit", what);
        /* children are canonical by induction from the leaves, so distinct records mean no
         * subtree is stored twice */
        g_words = w;
        qsort(scan, nscan, sizeof *scan, cmp_record);
        for (i = 1; i < nscan; i++)
            if (cmp_record(&scan[i - 1], &scan[i]) == 0) {
                fprintf(stderr, "%s: words %u and %u hold the same node\n", what, scan[i - 1], scan[i]);
                fails++;
                break;
            }
        CHECK(fails == 0);
    }
    free(scan);
    free(start);
    free(seen);
}

static void check_dac(const dv_thesis *t, unsigned fixed_width, const dacvox_voxel *v, size_t n, const char *what)
{
    dv_thesis_dac d;
    dacvox_voxel *got = NULL;
    size_t got_n = 0, i, bad = 0;
    dacvox_error e;
    CHECK_STATUS(dv_thesis_dac_build(t, fixed_width, NULL, &d, &e), DACVOX_OK);
    CHECK(d.desc.count == t->word_count);
    for (i = 0; i < t->word_count; i++)
        if (dv_thesis_dac_word(&d, (uint32_t)i) != t->words[i]) bad++;
    CHECK_MSG(bad == 0, "%s: %lu DAC words differ (width %u)", what, (unsigned long)bad, fixed_width);
    CHECK(dv_thesis_dac_bytes(&d) == 4 * ((uint64_t)d.word_count + DV_DAC_DESC_WORDS + DV_THESIS_HEADER_WORDS));
    if (fixed_width)
        for (i = 0; i + 1 < d.plan.levels; i++) CHECK(d.plan.widths[i] == fixed_width);
    CHECK_STATUS(dv_dac_validate(d.words, d.word_count, d.desc, DV_DAC_NO_BOUND, NULL, NULL, &e), DACVOX_OK);
    CHECK_STATUS(dv_thesis_dac_decode(&d, NULL, &got, &got_n, &e), DACVOX_OK);
    CHECK(same_voxels(got, got_n, v, n, what));
    free(got);
    dv_thesis_dac_free(&d);
}

static void check_scene(const dacvox_voxel *v, size_t n, int with_leaf1, const char *what)
{
    dacvox_dag *dag = tu_build_dag(v, n, 2, 0);
    dv_thesis t, t1;
    dv_thesis_dac opt, four;
    dacvox_voxel *got = NULL;
    size_t got_n = 0;
    dacvox_error e;
    if (!dag) return;
    CHECK_STATUS(dv_thesis_build(dag, NULL, &t, &e), DACVOX_OK);
    CHECK(t.voxel_count == dag->voxel_count && t.levels == dag->levels);
    CHECK(dv_thesis_bytes(&t) == 4 * ((uint64_t)t.word_count + DV_THESIS_HEADER_WORDS));
    if (with_leaf1) {
        /* an independent build path: the builder's own unit-voxel leaves */
        dacvox_dag *dag1 = tu_build_dag(v, n, 1, 0);
        CHECK_STATUS(dv_thesis_build(dag1, NULL, &t1, &e), DACVOX_OK);
        /* a side-2 DAG has L >= 2, so a scene of side <= 2 gains one root level there */
        if (dag1->levels == dag->levels)
            CHECK_MSG(t1.word_count == t.word_count &&
                          (t.word_count == 0 || memcmp(t1.words, t.words, t.word_count * sizeof(uint32_t)) == 0),
                      "%s: side-1 and side-2 builds differ", what);
        else
            CHECK(dag1->levels + 1 == dag->levels && t1.word_count + 2 == t.word_count);
        dv_thesis_free(&t1);
        dacvox_dag_destroy(dag1);
    }
    if (n > 0 && dag->levels <= 5) {
        ref_grid g;
        ref_dag rd;
        uint64_t nodes, words;
        ref_grid_make(&g, v, n, dag->origin, dag->levels, 0);
        ref_dag_build(&rd, &g, 0);
        words = words_from_reference(&rd, &nodes);
        CHECK_MSG(t.word_count == words, "%s: %lu words, brute force %llu", what, (unsigned long)t.word_count,
                  (unsigned long long)words);
        CHECK(t.inner_nodes + (uint64_t)t.leaf_nodes == nodes);
        ref_dag_free(&rd);
        ref_grid_free(&g);
    }
    check_structure(&t, what);
    CHECK_STATUS(dv_thesis_decode(&t, NULL, &got, &got_n, &e), DACVOX_OK);
    CHECK(same_voxels(got, got_n, v, n, what));
    free(got);
    check_dac(&t, 0, v, n, what);
    check_dac(&t, 4, v, n, what);
    if (n % 3 == 0) check_dac(&t, 4 + (uint32_t)(n % 10), v, n, what); /* 4+ bits: at most 8 levels */
    /* the optimal widths never lose to sdsl's default fixed width, nor to the plain array */
    CHECK_STATUS(dv_thesis_dac_build(&t, 0, NULL, &opt, &e), DACVOX_OK);
    CHECK_STATUS(dv_thesis_dac_build(&t, 4, NULL, &four, &e), DACVOX_OK);
    CHECK(opt.plan.words <= four.plan.words);
    CHECK(dv_thesis_dac_bytes(&opt) <= dv_thesis_bytes(&t) + 4 * (8 + DV_DAC_DESC_WORDS));
    dv_thesis_dac_free(&opt);
    dv_thesis_dac_free(&four);
    dv_thesis_free(&t);
    dacvox_dag_destroy(dag);
}

static void test_random(void)
{
    tu_rng r;
    unsigned i;
    char what[64];
    tu_rng_seed(&r, 23);
    for (i = 0; i < 60; i++) {
        size_t n;
        dacvox_voxel *v = random_scene(&r, i < 40 ? 20 : 50, i % 3, &n);
        snprintf(what, sizeof what, "random %u", i);
        check_scene(v, n, 1, what);
        free(v);
    }
}

static void test_small_cases(void)
{
    dacvox_voxel v[2];
    dacvox_dag *dag;
    dv_thesis t;
    dv_thesis_dac d;
    dacvox_voxel *got = (dacvox_voxel *)1;
    size_t got_n = 1;
    memset(v, 0, sizeof v);
    v[0].x = INT32_MAX;
    v[0].y = INT32_MIN;
    v[0].z = 0;
    v[0].c = 200;
    check_scene(v, 1, 1, "one voxel");
    v[1] = v[0];
    v[1].x = INT32_MAX - 300000;
    v[1].c = 7;
    check_scene(v, 2, 1, "two far voxels");
    /* the empty scene: no word */
    dag = tu_build_dag(NULL, 0, 2, 0);
    CHECK_STATUS(dv_thesis_build(dag, NULL, &t, NULL), DACVOX_OK);
    CHECK(t.word_count == 0 && t.words == NULL && dv_thesis_bytes(&t) == 4 * DV_THESIS_HEADER_WORDS);
    CHECK_STATUS(dv_thesis_decode(&t, NULL, &got, &got_n, NULL), DACVOX_OK);
    CHECK(got == NULL && got_n == 0);
    CHECK_STATUS(dv_thesis_dac_build(&t, 0, NULL, &d, NULL), DACVOX_OK);
    CHECK(d.desc.count == 0);
    CHECK_STATUS(dv_thesis_dac_decode(&d, NULL, &got, &got_n, NULL), DACVOX_OK);
    dv_thesis_dac_free(&d);
    dv_thesis_dac_free(&d);
    dv_thesis_free(&t);
    dv_thesis_free(&t);
    dacvox_dag_destroy(dag);
}

static void test_generated(void)
{
    static const struct { dacvox_generator_kind kind; uint32_t size, level; } scenes[] = {
        {DACVOX_GEN_COLOR_TEST, 0, 0}, {DACVOX_GEN_MENGER, 0, 3}, {DACVOX_GEN_MENGER, 0, 4},
        {DACVOX_GEN_SPHERE, 40, 0},    {DACVOX_GEN_SHELL, 70, 0}, {DACVOX_GEN_TERRAIN, 96, 0}};
    unsigned i;
    for (i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        dacvox_generator g;
        dacvox_voxel *v = NULL;
        uint64_t n = 0;
        char what[64];
        dacvox_generator_defaults(&g, scenes[i].kind);
        if (scenes[i].size) g.size = scenes[i].size;
        if (scenes[i].kind == DACVOX_GEN_MENGER) g.level = scenes[i].level;
        CHECK_STATUS(dacvox_generate_voxels(&g, &v, &n, NULL), DACVOX_OK);
        snprintf(what, sizeof what, "%s %u/%u", dacvox_generator_kind_name(scenes[i].kind), scenes[i].size,
                 scenes[i].level);
        check_scene(v, (size_t)n, 1, what);
        dacvox_free(NULL, v);
    }
}

static void test_corpus(void)
{
    static const char *files[] = {"voxel-model/chr_knight.vox", "voxel-model/T-Rex.vox", "thesis/menger.vox",
                                  "thesis/castle.vox", "mmmm/scene_house6.vox"};
    const char *dir = tu_corpus_dir();
    unsigned i;
    if (!dir) {
        printf("test_baseline_thesis: corpus absent, corpus part skipped\n");
        return;
    }
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[1024];
        dacvox_scene *scene = NULL;
        dacvox_error e;
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        if (dacvox_vox_read_file(path, NULL, &scene, &e) != DACVOX_OK) {
            CHECK_MSG(0, "%s: %s", files[i], e.message);
            continue;
        }
        check_scene(scene->voxels, (size_t)scene->num_voxels, i < 3, files[i]);
        dacvox_scene_destroy(scene);
    }
}

/* Truncated and corrupted arrays and DACs, from exact-size heap copies: decode fails cleanly
 * with INVALID_BLOB (or succeeds), never reads outside. */
static void test_malformed(void)
{
    tu_rng r;
    size_t n, got_n, i;
    dacvox_voxel *v, *got;
    dacvox_dag *dag;
    dv_thesis t, bad;
    dv_thesis_dac d;
    dacvox_error e;
    tu_rng_seed(&r, 29);
    v = random_scene(&r, 10, 0, &n);
    dag = tu_build_dag(v, n, 2, 0);
    CHECK_STATUS(dv_thesis_build(dag, NULL, &t, NULL), DACVOX_OK);
    bad = t;
    for (bad.word_count = 0; bad.word_count < t.word_count; bad.word_count++) {
        bad.words = (uint32_t *)malloc((bad.word_count ? bad.word_count : 1) * sizeof(uint32_t));
        memcpy(bad.words, t.words, bad.word_count * sizeof(uint32_t));
        got = NULL;
        CHECK_STATUS(dv_thesis_decode(&bad, NULL, &got, &got_n, &e), DACVOX_ERROR_INVALID_BLOB);
        CHECK(got == NULL);
        free(bad.words);
    }
    bad.word_count = t.word_count;
    for (i = 0; i < 3000; i++) {
        dacvox_status st;
        bad.words = (uint32_t *)malloc(t.word_count * sizeof(uint32_t));
        memcpy(bad.words, t.words, t.word_count * sizeof(uint32_t));
        bad.words[tu_rng_below(&r, (uint32_t)t.word_count)] ^= i % 3 ? 1u << tu_rng_below(&r, 32) : (uint32_t)tu_rng_next(&r);
        if (i % 100 == 0) bad.levels = t.levels + 1 + tu_rng_below(&r, 30);
        else bad.levels = t.levels;
        got = NULL;
        st = dv_thesis_decode(&bad, NULL, &got, &got_n, &e);
        CHECK(st == DACVOX_OK || st == DACVOX_ERROR_INVALID_BLOB);
        free(got);
        /* the DAC of a corrupted array decodes exactly as the array does */
        if (i % 10 == 0) {
            dacvox_status sd;
            dacvox_voxel *got2 = NULL;
            size_t got2_n;
            CHECK_STATUS(dv_thesis_dac_build(&bad, 0, NULL, &d, &e), DACVOX_OK);
            got = NULL;
            st = dv_thesis_decode(&bad, NULL, &got, &got_n, &e);
            sd = dv_thesis_dac_decode(&d, NULL, &got2, &got2_n, &e);
            CHECK(st == sd);
            if (st == DACVOX_OK && sd == DACVOX_OK)
                CHECK(got_n == got2_n && memcmp(got, got2, got_n * sizeof *got) == 0);
            free(got);
            free(got2);
            dv_thesis_dac_free(&d);
        }
        free(bad.words);
    }
    dv_thesis_free(&t);
    dacvox_dag_destroy(dag);
    free(v);
}

static void test_arguments_and_allocation(void)
{
    tu_rng r;
    size_t n, got_n;
    dacvox_voxel *v, *got;
    dacvox_dag *geometry, *leaf4, *dag;
    dv_thesis t;
    dv_thesis_dac d;
    dacvox_error e;
    uint64_t k;
    tu_rng_seed(&r, 31);
    v = random_scene(&r, 16, 1, &n);
    geometry = tu_build_dag(v, n, 2, 1);
    leaf4 = tu_build_dag(v, n, 4, 0);
    dag = tu_build_dag(v, n, 2, 0);
    memset(&t, 0x55, sizeof t);
    CHECK_STATUS(dv_thesis_build(geometry, NULL, &t, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(t.words == NULL);
    CHECK_STATUS(dv_thesis_build(leaf4, NULL, &t, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dv_thesis_build(NULL, NULL, &t, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dv_thesis_build(dag, NULL, &t, &e), DACVOX_OK);
    CHECK_STATUS(dv_thesis_dac_build(&t, 33, NULL, &d, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(d.words == NULL);
    {
        /* one bit a level needs a level per bit of the longest word: more than 8 is refused */
        uint32_t longest = 0;
        size_t i;
        for (i = 0; i < t.word_count; i++)
            if (dv_bit_width64(t.words[i]) > longest) longest = dv_bit_width64(t.words[i]);
        CHECK_STATUS(dv_thesis_dac_build(&t, 1, NULL, &d, &e),
                     longest > DV_DAC_MAX_LEVELS ? DACVOX_ERROR_INVALID_ARGUMENT : DACVOX_OK);
        dv_thesis_dac_free(&d);
    }
    CHECK_STATUS(dv_thesis_dac_build(NULL, 0, NULL, &d, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dv_thesis_free(&t);
    /* every allocation of build, DAC build and both decodes may fail: a clean OUT_OF_MEMORY */
    for (k = 1;; k++) {
        tu_alloc ta;
        dacvox_status st;
        tu_alloc_init(&ta, k);
        st = dv_thesis_build(dag, &ta.a, &t, &e);
        if (st == DACVOX_OK) {
            st = dv_thesis_dac_build(&t, 0, &ta.a, &d, &e);
            if (st == DACVOX_OK) {
                got = NULL;
                st = dv_thesis_decode(&t, &ta.a, &got, &got_n, &e);
                dv_free(&ta.a, got);
                if (st == DACVOX_OK) {
                    got = NULL;
                    st = dv_thesis_dac_decode(&d, &ta.a, &got, &got_n, &e);
                    dv_free(&ta.a, got);
                }
                dv_thesis_dac_free(&d);
            } else {
                CHECK(d.words == NULL);
            }
            dv_thesis_free(&t);
        } else {
            CHECK(t.words == NULL);
        }
        CHECK(st == DACVOX_OK || st == DACVOX_ERROR_OUT_OF_MEMORY);
        CHECK(ta.live == 0);
        if (ta.calls < k) {
            CHECK(st == DACVOX_OK);
            break;
        }
        CHECK(st == DACVOX_ERROR_OUT_OF_MEMORY);
    }
    dacvox_dag_destroy(geometry);
    dacvox_dag_destroy(leaf4);
    dacvox_dag_destroy(dag);
    free(v);
}

int main(void)
{
    test_small_cases();
    test_random();
    test_generated();
    test_corpus();
    test_malformed();
    test_arguments_and_allocation();
    return tu_finish("test_baseline_thesis");
}
