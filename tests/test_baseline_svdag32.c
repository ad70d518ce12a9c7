/* Kampe SVDAG32 baseline: the array decodes to exactly the input cells and answers every point
 * lookup like a dense grid of the input; its structure is what baseline.h promises (header,
 * level order, every word in exactly one node reachable from the root, pointers to node starts,
 * no subtree stored twice); its size equals independent counts (from the DAG's masks, and from
 * the brute-force distinct-cube count of test_dag_ref.h). Random, generated and corpus scenes;
 * truncated and corrupted arrays; allocation failure at every point. */
#include "baseline.h"
#include "test_dag_ref.h"

#include <stdlib.h>
#include <string.h>

/* ---- scenes ---- */

/* A random scene in a box of random size at a random (possibly negative) corner: independent
 * cells (pattern 0), 4^3-periodic blocks that share subtrees (1), or slabs (2). Cells may repeat. */
static dacvox_voxel *random_scene(tu_rng *r, uint32_t max_side, unsigned pattern, size_t *n)
{
    uint32_t side[3], x, y, z, a;
    int32_t corner[3];
    uint32_t density = 1 + tu_rng_below(r, 100);
    size_t cap = 16, m = 0;
    dacvox_voxel *v = (dacvox_voxel *)malloc(cap * sizeof *v);
    uint8_t block[64];
    for (a = 0; a < 3; a++) {
        side[a] = 1 + tu_rng_below(r, max_side);
        corner[a] = (int32_t)tu_rng_below(r, 2001) - 1000;
    }
    for (a = 0; a < 64; a++) block[a] = tu_rng_below(r, 100) < density;
    for (z = 0; z < side[2]; z++)
        for (y = 0; y < side[1]; y++)
            for (x = 0; x < side[0]; x++) {
                int on = pattern == 0   ? tu_rng_below(r, 100) < density
                         : pattern == 1 ? block[(x & 3) + 4 * (y & 3) + 16 * (z & 3)]
                                        : (z % 5) < 2;
                if (!on) continue;
                if (m == cap) v = (dacvox_voxel *)realloc(v, (cap *= 2) * sizeof *v);
                memset(&v[m], 0, sizeof v[m]);
                v[m].x = corner[0] + (int32_t)x;
                v[m].y = corner[1] + (int32_t)y;
                v[m].z = corner[2] + (int32_t)z;
                v[m].c = (uint8_t)(1 + tu_rng_below(r, 3));
                m++;
            }
    *n = m;
    return v;
}

/* ---- independent size counts ---- */

/* 14 + sum over inner nodes of (1 + popcount(mask)) + 2 * leaves, from the DAG's masks. */
static uint64_t words_from_dag(const dv_dag *dag)
{
    uint64_t w = DV_SVDAG32_HEADER_WORDS;
    uint32_t d, i;
    for (d = 0; d < dag->inner_levels; d++)
        for (i = 0; i < dag->level[d].count; i++) w += 1 + dv_popcount32(dag->level[d].masks[i]);
    return w + 2 * (uint64_t)dag->leaf_count;
}

/* The same from the brute-force reference: one header word per distinct non-empty cube above
 * the leaves, one pointer per (distinct parent, non-empty octant) = the sum of the children's
 * reference counts, two words per distinct 4^3 leaf. */
static uint64_t words_from_reference(const ref_dag *r)
{
    uint64_t w = DV_SVDAG32_HEADER_WORDS;
    uint32_t d, i;
    for (d = 0; d < r->depths; d++) {
        int leaves = d + 1 == r->depths;
        w += (leaves ? 2u : 1u) * (uint64_t)r->level[d].count;
        if (d > 0)
            for (i = 0; i < r->level[d].count; i++) w += r->level[d].refs[i];
    }
    return w;
}

/* ---- structure ---- */

typedef struct node_ref {
    uint32_t offset, size, depth;
} node_ref;

static int cmp_node_offset(const void *a, const void *b)
{
    uint32_t x = ((const node_ref *)a)->offset, y = ((const node_ref *)b)->offset;
    return x < y ? -1 : x > y;
}

static const uint32_t *g_words;
static int cmp_record(const void *a, const void *b)
{
    const node_ref *x = (const node_ref *)a, *y = (const node_ref *)b;
    if (x->size != y->size) return x->size < y->size ? -1 : 1;
    return memcmp(g_words + x->offset, g_words + y->offset, x->size * sizeof(uint32_t));
}

/* Collects every node reachable from the root (breadth first, one depth at a time, each offset
 * once), then checks the header, the level order, that the nodes tile the words after the
 * header exactly (so every pointer is a node start and no word is dead), that no two records of
 * a depth are equal (with canonical children, no subtree is stored twice) and the per-depth
 * counts against the DAG. */
static void check_structure(const dv_svdag32 *s, const dv_dag *dag, const char *what)
{
    const uint32_t *w = s->words;
    node_ref *nodes;
    size_t n = 0, cap = 64, depth_begin = 0, i, j;
    uint32_t d, k;
    uint64_t end;
    int fails = 0;

    CHECK(w[DV_SVDAG32_LEVELS] == dag->levels);
    CHECK(w[DV_SVDAG32_LEAF_DEPTH] == dag->inner_levels);
    CHECK(w[DV_SVDAG32_ROOT] == DV_SVDAG32_HEADER_WORDS);
    CHECK(((uint64_t)w[DV_SVDAG32_VOXELS_HI] << 32 | w[DV_SVDAG32_VOXELS_LO]) == dag->voxel_count);
    if (dag->voxel_count == 0) {
        CHECK(s->word_count == DV_SVDAG32_HEADER_WORDS);
        return;
    }
    for (k = 0; k < 3; k++) {
        CHECK((int32_t)w[DV_SVDAG32_ORIGIN + k] == dag->origin[k]);
        CHECK((int32_t)w[DV_SVDAG32_BBOX_MIN + k] == dag->bbox_min[k]);
        CHECK((int32_t)w[DV_SVDAG32_BBOX_MAX + k] == dag->bbox_max[k]);
    }
    nodes = (node_ref *)malloc(cap * sizeof *nodes);
    nodes[n].offset = DV_SVDAG32_HEADER_WORDS;
    nodes[n].depth = 0;
    n++;
    for (d = 0; d <= dag->inner_levels && fails == 0; d++) {
        size_t depth_end = n;
        uint32_t expected = d < dag->inner_levels ? dag->level[d].count : dag->leaf_count;
        /* distinct offsets of this depth, sorted */
        qsort(nodes + depth_begin, depth_end - depth_begin, sizeof *nodes, cmp_node_offset);
        for (i = j = depth_begin; i < depth_end; i++)
            if (j == depth_begin || nodes[j - 1].offset != nodes[i].offset) nodes[j++] = nodes[i];
        n = depth_end = j;
        CHECK_MSG(depth_end - depth_begin == expected, "%s: depth %u holds %lu nodes, the DAG %u", what, d,
                  (unsigned long)(depth_end - depth_begin), expected);
        for (i = depth_begin; i < depth_end && fails == 0; i++) {
            uint32_t off = nodes[i].offset, mask;
            if (d == dag->inner_levels) {
                nodes[i].size = 2;
                if (off + 2u > s->word_count || (w[off] | w[off + 1]) == 0) fails++;
                continue;
            }
            mask = w[off];
            if (mask == 0 || mask > 0xFF || off + 1u + dv_popcount32(mask) > s->word_count) {
                fprintf(stderr, "%s: bad inner node at word %u\n", what, off);
                fails++;
                break;
            }
            nodes[i].size = 1 + dv_popcount32(mask);
            for (k = 0; k < dv_popcount32(mask); k++) {
                if (n == cap) nodes = (node_ref *)realloc(nodes, (cap *= 2) * sizeof *nodes);
                nodes[n].offset = w[off + 1 + k];
                nodes[n].depth = d + 1;
                if (nodes[n].offset >= s->word_count) fails++;
                n++;
            }
        }
        /* no duplicate record within the depth */
        g_words = w;
        if (fails == 0) {
            node_ref *copy = (node_ref *)malloc((depth_end - depth_begin + 1) * sizeof *copy);
            memcpy(copy, nodes + depth_begin, (depth_end - depth_begin) * sizeof *copy);
            qsort(copy, depth_end - depth_begin, sizeof *copy, cmp_record);
            for (i = 1; i < depth_end - depth_begin; i++)
                if (cmp_record(&copy[i - 1], &copy[i]) == 0) {
                    fprintf(stderr, "%s: depth %u stores words %u and %u twice\n", what, d, copy[i - 1].offset,
                            copy[i].offset);
                    fails++;
                    break;
                }
            free(copy);
        }
        depth_begin = depth_end;
    }
    CHECK_MSG(fails == 0, "%s: structure", what);
    if (fails == 0) {
        /* Level order: depths are laid out one after the other. Tiling: no gap, no overlap. */
        qsort(nodes, n, sizeof *nodes, cmp_node_offset);
        end = DV_SVDAG32_HEADER_WORDS;
        for (i = 0; i < n && fails == 0; i++) {
            if (nodes[i].offset != end) fails++;
            if (i > 0 && nodes[i].depth < nodes[i - 1].depth) fails++;
            end = (uint64_t)nodes[i].offset + nodes[i].size;
        }
        CHECK_MSG(fails == 0 && end == s->word_count, "%s: nodes do not tile the array (%d, end %llu of %lu)", what,
                  fails, (unsigned long long)end, (unsigned long)s->word_count);
        CHECK(s->leaf_offset == nodes[n - dag->leaf_count].offset);
    }
    free(nodes);
}

/* ---- round trip and lookups ---- */

static int same_cells(dacvox_voxel *got, size_t got_n, const dacvox_voxel *v, size_t n, const char *what)
{
    size_t want_n, i;
    dacvox_voxel *want = ref_unique_voxels(v, n, 1, &want_n);
    int ok = got_n == want_n;
    if (got_n) qsort(got, got_n, sizeof *got, ref_cmp_voxel);
    for (i = 0; ok && i < want_n; i++)
        ok = got[i].x == want[i].x && got[i].y == want[i].y && got[i].z == want[i].z && got[i].c == 1 &&
             !got[i].reserved[0] && !got[i].reserved[1] && !got[i].reserved[2];
    if (!ok) fprintf(stderr, "%s: decoded %lu cells, want %lu (first difference at %lu)\n", what, (unsigned long)got_n,
                     (unsigned long)want_n, (unsigned long)i);
    free(want);
    return ok;
}

/* Occupancy from the sorted distinct cells, by binary search. */
static int occupied(const dacvox_voxel *sorted, size_t n, int64_t x, int64_t y, int64_t z)
{
    dacvox_voxel key;
    if (x < INT32_MIN || y < INT32_MIN || z < INT32_MIN || x > INT32_MAX || y > INT32_MAX || z > INT32_MAX) return 0;
    memset(&key, 0, sizeof key);
    key.x = (int32_t)x;
    key.y = (int32_t)y;
    key.z = (int32_t)z;
    return bsearch(&key, sorted, n, sizeof key, ref_cmp_voxel) != NULL;
}

/* Every cell of the root cube and a margin of 2 when it is small (side <= 32), else every voxel, its
 * neighbours and random cells of the box around the bbox. */
static void check_lookups(const dv_svdag32 *s, const dv_dag *dag, const dacvox_voxel *v, size_t n, tu_rng *r,
                          const char *what)
{
    size_t un, i;
    dacvox_voxel *u = ref_unique_voxels(v, n, 1, &un);
    int64_t side = dag->levels ? (int64_t)1 << dag->levels : 1;
    int fails = 0;
    if (side <= 32) {
        int64_t x, y, z;
        for (z = -2; z < side + 2; z++)
            for (y = -2; y < side + 2; y++)
                for (x = -2; x < side + 2; x++) {
                    int64_t wx = dag->origin[0] + x, wy = dag->origin[1] + y, wz = dag->origin[2] + z;
                    int want = occupied(u, un, wx, wy, wz);
                    if (wx > INT32_MAX || wy > INT32_MAX || wz > INT32_MAX || wx < INT32_MIN || wy < INT32_MIN ||
                        wz < INT32_MIN)
                        continue;
                    if (dv_svdag32_lookup(s->words, s->word_count, (int32_t)wx, (int32_t)wy, (int32_t)wz) != want)
                        fails++;
                }
    } else {
        for (i = 0; i < un; i++) {
            int k = (int)(i % 7);
            int64_t dx = k == 1 ? 1 : k == 2 ? -1 : 0, dy = k == 3 ? 1 : k == 4 ? -1 : 0, dz = k == 5 ? 1 : k == 6 ? -1 : 0;
            int64_t wx = (int64_t)u[i].x + dx, wy = (int64_t)u[i].y + dy, wz = (int64_t)u[i].z + dz;
            if (wx > INT32_MAX || wy > INT32_MAX || wz > INT32_MAX || wx < INT32_MIN || wy < INT32_MIN || wz < INT32_MIN)
                continue;
            if (dv_svdag32_lookup(s->words, s->word_count, u[i].x, u[i].y, u[i].z) != 1) fails++;
            if (dv_svdag32_lookup(s->words, s->word_count, (int32_t)wx, (int32_t)wy, (int32_t)wz) !=
                occupied(u, un, wx, wy, wz))
                fails++;
        }
        for (i = 0; i < 20000; i++) {
            int64_t p[3];
            int k;
            for (k = 0; k < 3; k++)
                p[k] = (int64_t)dag->bbox_min[k] - 3 +
                       (int64_t)tu_rng_below(r, (uint32_t)(dag->bbox_max[k] - dag->bbox_min[k] + 7));
            if (p[0] > INT32_MAX || p[1] > INT32_MAX || p[2] > INT32_MAX || p[0] < INT32_MIN || p[1] < INT32_MIN ||
                p[2] < INT32_MIN)
                continue;
            if (dv_svdag32_lookup(s->words, s->word_count, (int32_t)p[0], (int32_t)p[1], (int32_t)p[2]) !=
                occupied(u, un, p[0], p[1], p[2]))
                fails++;
        }
    }
    CHECK_MSG(fails == 0, "%s: %d lookups differ", what, fails);
    free(u);
}

/* Everything about one scene. With a small root cube, also the brute-force size. */
static void check_scene(const dacvox_voxel *v, size_t n, tu_rng *r, const char *what)
{
    dacvox_dag *dag = tu_build_dag(v, n, 4, 1);
    dv_svdag32 s;
    dacvox_voxel *got = NULL;
    size_t got_n = 0;
    dacvox_error e;
    if (!dag) return;
    CHECK_STATUS(dv_svdag32_build(dag, NULL, &s, &e), DACVOX_OK);
    CHECK(s.word_count == words_from_dag(dag));
    CHECK(dv_svdag32_bytes(&s) == 4 * words_from_dag(dag));
    CHECK(s.leaves == dag->leaf_count);
    if (n > 0 && dag->levels <= 6) {
        ref_grid g;
        ref_dag rd;
        ref_grid_from_voxels(&g, v, n, 2, 1);
        ref_dag_build(&rd, &g, 2);
        CHECK_MSG(s.word_count == words_from_reference(&rd), "%s: %lu words, brute force %llu", what,
                  (unsigned long)s.word_count, (unsigned long long)words_from_reference(&rd));
        ref_dag_free(&rd);
        ref_grid_free(&g);
    }
    check_structure(&s, dag, what);
    CHECK_STATUS(dv_svdag32_decode(s.words, s.word_count, NULL, &got, &got_n, &e), DACVOX_OK);
    CHECK(same_cells(got, got_n, v, n, what));
    if (n > 0) check_lookups(&s, dag, v, n, r, what);
    free(got);
    dv_svdag32_free(&s);
    dacvox_dag_destroy(dag);
}

static void test_random(void)
{
    tu_rng r;
    unsigned i;
    char what[64];
    tu_rng_seed(&r, 7);
    for (i = 0; i < 60; i++) {
        size_t n;
        dacvox_voxel *v = random_scene(&r, i < 40 ? 20 : 60, i % 3, &n);
        snprintf(what, sizeof what, "random %u", i);
        check_scene(v, n, &r, what);
        free(v);
    }
}

static void test_small_cases(void)
{
    tu_rng r;
    dacvox_voxel v[2];
    dacvox_dag *dag;
    dv_svdag32 s;
    dacvox_voxel *got = (dacvox_voxel *)1;
    size_t got_n = 1;
    tu_rng_seed(&r, 3);
    memset(v, 0, sizeof v);
    /* one voxel; two voxels at the far ends of the int32 range on one axis */
    v[0].x = -5;
    v[0].y = 9;
    v[0].z = INT32_MAX;
    v[0].c = 4;
    check_scene(v, 1, &r, "one voxel");
    v[1] = v[0];
    v[1].z = INT32_MAX - 1000000;
    check_scene(v, 2, &r, "two far voxels");
    /* the empty scene: just the header */
    dag = tu_build_dag(NULL, 0, 4, 1);
    CHECK_STATUS(dv_svdag32_build(dag, NULL, &s, NULL), DACVOX_OK);
    CHECK(s.word_count == DV_SVDAG32_HEADER_WORDS && s.words[DV_SVDAG32_LEVELS] == 0);
    CHECK(dv_svdag32_lookup(s.words, s.word_count, 0, 0, 0) == 0);
    CHECK_STATUS(dv_svdag32_decode(s.words, s.word_count, NULL, &got, &got_n, NULL), DACVOX_OK);
    CHECK(got == NULL && got_n == 0);
    dv_svdag32_free(&s);
    dv_svdag32_free(&s); /* twice is harmless */
    dacvox_dag_destroy(dag);
}

static void test_generated(void)
{
    static const struct { dacvox_generator_kind kind; uint32_t size, level; } scenes[] = {
        {DACVOX_GEN_MENGER, 0, 3}, {DACVOX_GEN_MENGER, 0, 4}, {DACVOX_GEN_SPHERE, 40, 0},
        {DACVOX_GEN_SHELL, 70, 0}, {DACVOX_GEN_TERRAIN, 96, 0}, {DACVOX_GEN_COLOR_TEST, 0, 0}};
    unsigned i;
    tu_rng r;
    tu_rng_seed(&r, 11);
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
        check_scene(v, (size_t)n, &r, what);
        dacvox_free(NULL, v);
    }
}

static void test_corpus(void)
{
    static const char *files[] = {"voxel-model/chr_knight.vox", "voxel-model/T-Rex.vox", "thesis/menger.vox",
                                  "mmmm/scene_house6.vox"};
    const char *dir = tu_corpus_dir();
    unsigned i;
    tu_rng r;
    if (!dir) {
        printf("test_baseline_svdag32: corpus absent, corpus part skipped\n");
        return;
    }
    tu_rng_seed(&r, 13);
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[1024];
        dacvox_scene *scene = NULL;
        dacvox_error e;
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        if (dacvox_vox_read_file(path, NULL, &scene, &e) != DACVOX_OK) {
            CHECK_MSG(0, "%s: %s", files[i], e.message);
            continue;
        }
        check_scene(scene->voxels, (size_t)scene->num_voxels, &r, files[i]);
        dacvox_scene_destroy(scene);
    }
}

/* Truncated and corrupted arrays, read from exact-size heap copies (ASan sees any over-read):
 * decode fails cleanly or succeeds, lookups answer 0, 1 or -1; never a crash. */
static void test_malformed(void)
{
    tu_rng r;
    size_t n, len, i, got_n;
    dacvox_voxel *v, *got;
    dacvox_dag *dag;
    dv_svdag32 s;
    dacvox_error e;
    tu_rng_seed(&r, 17);
    v = random_scene(&r, 12, 0, &n);
    dag = tu_build_dag(v, n, 4, 1);
    CHECK_STATUS(dv_svdag32_build(dag, NULL, &s, NULL), DACVOX_OK);
    for (len = 0; len < s.word_count; len++) {
        uint32_t *copy = (uint32_t *)malloc((len ? len : 1) * sizeof(uint32_t));
        memcpy(copy, s.words, len * sizeof(uint32_t));
        got = NULL;
        CHECK_STATUS(dv_svdag32_decode(copy, len, NULL, &got, &got_n, &e), DACVOX_ERROR_INVALID_BLOB);
        CHECK(got == NULL);
        for (i = 0; i < n; i += 7) {
            int k = dv_svdag32_lookup(copy, len, v[i].x, v[i].y, v[i].z);
            CHECK(k >= -1 && k <= 1);
        }
        free(copy);
    }
    for (i = 0; i < 3000; i++) {
        uint32_t *copy = (uint32_t *)malloc(s.word_count * sizeof(uint32_t));
        size_t at = DV_SVDAG32_HEADER_WORDS + tu_rng_below(&r, (uint32_t)(s.word_count - DV_SVDAG32_HEADER_WORDS));
        dacvox_status st;
        size_t j;
        memcpy(copy, s.words, s.word_count * sizeof(uint32_t));
        copy[at] = i % 3 == 0 ? (uint32_t)tu_rng_next(&r) : copy[at] ^ (1u << tu_rng_below(&r, 32));
        if (i % 50 == 0) copy[tu_rng_below(&r, 3)] ^= 1u << tu_rng_below(&r, 5); /* levels, leaf depth, root */
        got = NULL;
        st = dv_svdag32_decode(copy, s.word_count, NULL, &got, &got_n, &e);
        CHECK(st == DACVOX_OK || st == DACVOX_ERROR_INVALID_BLOB);
        free(got);
        for (j = 0; j < n; j += 11) {
            int k = dv_svdag32_lookup(copy, s.word_count, v[j].x, v[j].y, v[j].z);
            CHECK(k >= -1 && k <= 1);
        }
        free(copy);
    }
    /* a voxel count beyond any allocation is refused before allocating */
    s.words[DV_SVDAG32_VOXELS_HI] = 0xFFFFFFFFu;
    CHECK_STATUS(dv_svdag32_decode(s.words, s.word_count, NULL, &got, &got_n, &e), DACVOX_ERROR_INVALID_BLOB);
    CHECK(dv_svdag32_lookup(NULL, 0, 0, 0, 0) == -1);
    dv_svdag32_free(&s);
    dacvox_dag_destroy(dag);
    free(v);
}

static void test_arguments_and_allocation(void)
{
    tu_rng r;
    size_t n, got_n;
    dacvox_voxel *v, *got;
    dacvox_dag *colour, *leaf2, *dag;
    dv_svdag32 s;
    dacvox_error e;
    uint64_t k;
    tu_rng_seed(&r, 19);
    v = random_scene(&r, 16, 1, &n);
    colour = tu_build_dag(v, n, 4, 0);
    leaf2 = tu_build_dag(v, n, 2, 1);
    dag = tu_build_dag(v, n, 4, 1);
    memset(&s, 0x55, sizeof s);
    CHECK_STATUS(dv_svdag32_build(colour, NULL, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(s.words == NULL);
    CHECK_STATUS(dv_svdag32_build(leaf2, NULL, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dv_svdag32_build(NULL, NULL, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    for (k = 1; k < 4; k++) {
        tu_alloc ta;
        dacvox_status st;
        tu_alloc_init(&ta, k);
        st = dv_svdag32_build(dag, &ta.a, &s, &e);
        if (st == DACVOX_OK) {
            got = NULL;
            st = dv_svdag32_decode(s.words, s.word_count, &ta.a, &got, &got_n, &e);
            CHECK(st == DACVOX_OK || st == DACVOX_ERROR_OUT_OF_MEMORY);
            dv_free(&ta.a, got);
            dv_svdag32_free(&s);
        } else {
            CHECK(st == DACVOX_ERROR_OUT_OF_MEMORY && s.words == NULL);
        }
        CHECK(ta.live == 0);
        if (ta.calls < k) break;
    }
    dacvox_dag_destroy(colour);
    dacvox_dag_destroy(leaf2);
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
    return tu_finish("test_baseline_svdag32");
}
