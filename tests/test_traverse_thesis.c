/* The thesis-DAC mode of the shared traversal (glsl/dacvox.glsl, DACVOX_THESIS) against the thesis
 * layout it reads:
 *   - the trace buffer: header fields, the DAC words copied unchanged, the word count that
 *     dv_thesis_word_count predicts; the empty scene (header only, every query misses) and L = 1
 *     (refused);
 *   - its readers, called directly: every DAC value equals the thesis array's word, every node
 *     (found by a linear scan of the array) has the mask and child pointers of its words, every
 *     cell of every depth-(L-1) node has the colour of its unit leaf;
 *   - its lookups equal the voxels dv_thesis_decode gives, on every cell of the box and a border.
 * Ray queries against the brute-force walk and the blob are in test_traverse_dda / _corpus. */
#include "harness.h"
#include "test_traverse_ref.h"
#include "traverse.h"

/* The shared source in thesis mode, instantiated here so that its readers can be called. */
DV_TRACE_DECLARE(tt_thesis);
#define DVT_PREFIX tt_thesis
#define DACVOX_THESIS 1
#include "traverse_shared.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void check_buffer(const char *what, const dv_thesis *t, const dv_thesis_dac *d, const dv_thesis_trace *tr)
{
    const uint32_t *w = tr->words;
    int k, bad = 0;
    CHECK_MSG(tr->word_count == DV_THESIS_TRACE_HEADER_WORDS + d->word_count && tr->thesis_words == t->word_count,
              "%s: trace buffer of %lu words", what, (unsigned long)tr->word_count);
    if (tr->word_count != DV_THESIS_TRACE_HEADER_WORDS + d->word_count) return;
    CHECK(w[DV_THESIS_TRACE_LEVELS] == t->levels);
    CHECK(w[DV_THESIS_TRACE_DAC_BASE] == DV_THESIS_TRACE_HEADER_WORDS + d->desc.base);
    CHECK(w[DV_THESIS_TRACE_DAC_WIDTHS_LO] == d->desc.widths_lo && w[DV_THESIS_TRACE_DAC_WIDTHS_HI] == d->desc.widths_hi);
    CHECK(w[DV_THESIS_TRACE_DAC_COUNT] == t->word_count);
    for (k = 0; k < 3; k++)
        bad += (int32_t)w[DV_THESIS_TRACE_ORIGIN + k] != t->origin[k] ||
               (int32_t)w[DV_THESIS_TRACE_BBOX_MIN + k] != t->bbox_min[k] ||
               (int32_t)w[DV_THESIS_TRACE_BBOX_MAX + k] != t->bbox_max[k];
    CHECK_MSG(bad == 0, "%s: origin or box differ", what);
    CHECK(memcmp(w + DV_THESIS_TRACE_HEADER_WORDS, d->words, d->word_count * 4) == 0);
}

/* Every reader against the array, on one scene. */
static void check_readers(const char *what, const dv_thesis *t, const dv_thesis_trace *tr)
{
    dvt_buf b;
    dvt_scene s;
    dvt_level lv;
    uint32_t v, c, k, p, bad = 0, nodes = 0, leaf_nodes = 0;
    /* depth of each node start (a pre-order walk), for the leaf check */
    uint8_t *depth = (uint8_t *)calloc(t->word_count, 1), *seen = (uint8_t *)calloc(t->word_count, 1);
    uint32_t *stack = (uint32_t *)malloc(t->word_count * sizeof *stack);
    size_t top = 0;
    CHECK(depth && seen && stack);
    if (!depth || !seen || !stack) goto done;
    memset(&b, 0, sizeof b);
    b.words = tr->words;
    s = dvt_read_scene(&b);
    CHECK(s.levels == t->levels && s.inner == t->levels - 1 && s.leaf_log2 == 1);
    CHECK(s.org.x == t->origin[0] && s.org.y == t->origin[1] && s.org.z == t->origin[2]);
    lv = dvt_level_get(&b, 0);
    for (v = 0; v < t->word_count; v++) bad += dvt_dac_get(&b, lv, v) != t->words[v];
    CHECK_MSG(bad == 0, "%s: %lu DAC values differ from the array's words", what, (unsigned long)bad);
    /* nodes: from the root, each stored node once */
    stack[top++] = 0;
    seen[0] = 1;
    while (top) {
        uint32_t at = stack[--top];
        dvt_node n = dvt_fetch_node(&b, lv, at);
        uint32_t mask = t->words[at] & 0xFFu;
        nodes++;
        bad += (n.mask & 0xFFu) != mask || n.a != at;
        if (depth[at] + 1u == t->levels) { /* a 2^3 leaf of the skeleton */
            dvt_leaf f = dvt_fetch_leaf(&b, s, at);
            leaf_nodes++;
            bad += f.lo != mask;
            for (c = 0, k = 0; c < 8; c++) {
                dvt_uvec3 u;
                u.x = c & 1u;
                u.y = c >> 1 & 1u;
                u.z = c >> 2 & 1u;
                bad += dvt_leaf_cell_bit(1u, DVT_LEAF_COLOR2, f, u) != (mask >> c & 1u);
                if (mask >> c & 1u) bad += dvt_leaf_color(&b, s, f, u) != t->words[t->words[at + 1 + k++]] >> 8;
            }
            continue;
        }
        for (c = 0, k = 0; c < 8; c++) {
            if (!(mask >> c & 1u)) continue;
            p = t->words[at + 1 + k++];
            bad += dvt_child(&b, lv, n, c) != p;
            if (!seen[p]) {
                seen[p] = 1;
                depth[p] = (uint8_t)(depth[at] + 1u);
                stack[top++] = p;
            }
        }
    }
    CHECK_MSG(bad == 0, "%s: %lu reader answers differ from the array", what, (unsigned long)bad);
    CHECK(nodes > 0 && leaf_nodes > 0);
done:
    free(depth);
    free(seen);
    free(stack);
}

/* Lookups of the box and a border of 2 against the decoded voxels. */
static void check_lookups(const char *what, const dv_thesis *t, const dv_thesis_trace *tr)
{
    dacvox_voxel *v = NULL;
    size_t n = 0, i, cells = 0, bad = 0;
    tt_grid g;
    int32_t *q;
    uint8_t *values;
    int64_t x, y, z, total;
    CHECK_STATUS(dv_thesis_decode(t, NULL, &v, &n, NULL), DACVOX_OK);
    CHECK(tt_grid_init(&g, v, n));
    total = (g.size[0] + 4) * (g.size[1] + 4) * (g.size[2] + 4);
    q = (int32_t *)malloc((size_t)total * 3 * sizeof *q);
    values = (uint8_t *)malloc((size_t)total);
    CHECK(q && values);
    if (q && values) {
        for (z = (int64_t)g.min[2] - 2; z <= g.max[2] + 2; z++)
            for (y = (int64_t)g.min[1] - 2; y <= g.max[1] + 2; y++)
                for (x = (int64_t)g.min[0] - 2; x <= g.max[0] + 2; x++) {
                    q[3 * cells] = (int32_t)x;
                    q[3 * cells + 1] = (int32_t)y;
                    q[3 * cells + 2] = (int32_t)z;
                    cells++;
                }
        CHECK_STATUS(dv_thesis_trace_lookups(tr, q, cells, values, NULL), DACVOX_OK);
        for (i = 0; i < cells; i++) bad += values[i] != tt_grid_at(&g, q[3 * i], q[3 * i + 1], q[3 * i + 2]);
        CHECK_MSG(bad == 0, "%s: %lu of %lu lookups differ from the decoded voxels", what, (unsigned long)bad,
                  (unsigned long)cells);
    }
    printf("%-28s %7lu voxels, L %u: %7lu thesis words, %6lu trace words, %lu cells looked up\n", what,
           (unsigned long)n, (unsigned)t->levels, (unsigned long)t->word_count, (unsigned long)tr->word_count,
           (unsigned long)cells);
    free(q);
    free(values);
    tt_grid_free(&g);
    dacvox_free(NULL, v);
}

static void check_scene(const char *what, const dacvox_voxel *v, size_t n)
{
    dacvox_dag *dag = tt_build_dag(what, v, n, 0, 2);
    dv_thesis t;
    dv_thesis_dac d;
    dv_thesis_trace tr;
    CHECK(dag != NULL);
    if (!dag) return;
    CHECK_STATUS(dv_thesis_build(dag, NULL, &t, NULL), DACVOX_OK);
    CHECK(dv_thesis_word_count(dag) == t.word_count);
    dacvox_dag_destroy(dag);
    CHECK_STATUS(dv_thesis_dac_build(&t, 0, NULL, &d, NULL), DACVOX_OK);
    CHECK_STATUS(dv_thesis_trace_build(&d, NULL, &tr, NULL), DACVOX_OK);
    if (tr.words) {
        check_buffer(what, &t, &d, &tr);
        check_readers(what, &t, &tr);
        check_lookups(what, &t, &tr);
    }
    dv_thesis_trace_free(&tr);
    dv_thesis_dac_free(&d);
    dv_thesis_free(&t);
}

/* The empty scene traces as misses; L = 1 (a side-1 DAG of two neighbouring cells) is refused. */
static void check_edges(void)
{
    static const dacvox_voxel two[2] = {{4, 5, 6, 3, {0, 0, 0}}, {5, 5, 6, 9, {0, 0, 0}}};
    dacvox_dag *dag;
    dv_thesis t;
    dv_thesis_dac d;
    dv_thesis_trace tr;
    dacvox_ray ray = {{-1.0f, 5.5f, 6.5f}, {1.0f, 0.0f, 0.0f}, INFINITY};
    dacvox_hit h;
    int32_t cell[3] = {4, 5, 6};
    uint8_t value = 7;
    dacvox_error err;

    dag = tt_build_dag("empty", NULL, 0, 0, 2);
    CHECK(dag != NULL);
    CHECK(dv_thesis_word_count(dag) == 0);
    CHECK_STATUS(dv_thesis_trace_from_dag(dag, NULL, &tr, NULL), DACVOX_OK);
    dacvox_dag_destroy(dag);
    CHECK(tr.word_count == DV_THESIS_TRACE_HEADER_WORDS && tr.words && tr.words[DV_THESIS_TRACE_LEVELS] == 0);
    memset(&h, 0xAB, sizeof h);
    CHECK_STATUS(dv_thesis_trace_first_hits(&tr, &ray, 1, &h, NULL), DACVOX_OK);
    CHECK(h.hit == 0 && h.t == 0.0f && h.color == 0);
    CHECK_STATUS(dv_thesis_trace_lookups(&tr, cell, 1, &value, NULL), DACVOX_OK);
    CHECK(value == 0);
    dv_thesis_trace_free(&tr);

    /* two voxels: a side-2 DAG has L = 2 and traces (first hit: the first cell, colour 3) */
    dag = tt_build_dag("two", two, 2, 0, 2);
    CHECK_STATUS(dv_thesis_trace_from_dag(dag, NULL, &tr, NULL), DACVOX_OK);
    dacvox_dag_destroy(dag);
    CHECK_STATUS(dv_thesis_trace_first_hits(&tr, &ray, 1, &h, NULL), DACVOX_OK);
    CHECK(h.hit == 1 && h.cell[0] == 4 && h.color == 3 && h.normal[0] == -1 && h.t == 5.0f);
    dv_thesis_trace_free(&tr);
    /* a side-1 DAG of them has L = 1: refused */
    dag = tt_build_dag("two, side 1", two, 2, 0, 1);
    CHECK_STATUS(dv_thesis_build(dag, NULL, &t, NULL), DACVOX_OK);
    dacvox_dag_destroy(dag);
    CHECK(t.levels == 1);
    CHECK_STATUS(dv_thesis_dac_build(&t, 0, NULL, &d, NULL), DACVOX_OK);
    CHECK_STATUS(dv_thesis_trace_build(&d, NULL, &tr, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(tr.words == NULL);
    CHECK_STATUS(dv_thesis_trace_build(NULL, NULL, &tr, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
    dv_thesis_dac_free(&d);
    dv_thesis_free(&t);
    dv_thesis_trace_free(NULL);
}

int main(void)
{
    static const dacvox_generator_kind kinds[] = {DACVOX_GEN_MENGER, DACVOX_GEN_TERRAIN, DACVOX_GEN_SHELL,
                                                  DACVOX_GEN_SPHERE, DACVOX_GEN_COLOR_TEST};
    const char *dir = tu_corpus_dir();
    size_t k;
    check_edges();
    for (k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        dacvox_generator gen;
        dacvox_voxel *v = NULL;
        uint64_t n = 0;
        dacvox_generator_defaults(&gen, kinds[k]);
        gen.size = 36;
        gen.level = 3;
        CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
        if (v) check_scene(dacvox_generator_kind_name(kinds[k]), v, (size_t)n);
        dacvox_free(NULL, v);
    }
    if (dir) {
        static const char *const models[] = {"thesis/castle.vox", "thesis/teapot.vox", "voxel-model/chr_knight.vox"};
        for (k = 0; k < sizeof models / sizeof models[0]; k++) {
            char path[600];
            dacvox_scene *sc = NULL;
            snprintf(path, sizeof path, "%s/%s", dir, models[k]);
            CHECK_STATUS(dacvox_vox_read_file(path, NULL, &sc, NULL), DACVOX_OK);
            if (sc) check_scene(models[k], sc->voxels, (size_t)sc->num_voxels);
            dacvox_scene_destroy(sc);
        }
    } else {
        printf("shared corpus absent: corpus models skipped\n");
    }
    return tu_finish("test_traverse_thesis");
}
