/* Blob round trips on generated and random scenes, both modes, both leaf sides, every layout
 * option: decode gives back the cells (as a sorted, deduplicated reference says), lookup agrees
 * with a hash map of the cells in and around the box, stats agree with the DAG. */
#include "harness.h"
#include "test_blob_common.h"

#include <limits.h>

typedef struct config {
    const char *name;
    int force_plain, force_dac, omit_checksums;
    double read_cost;
    dacvox_blob_choice unique_children, leaf_masks_inline;
} config;

static const config configs[] = {
    {"defaults", 0, 0, 0, DACVOX_BLOB_DEFAULT_READ_COST, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    {"plain", 1, 0, 0, DACVOX_BLOB_DEFAULT_READ_COST, DACVOX_BLOB_NEVER, DACVOX_BLOB_NEVER},
    {"dac+unique", 0, 1, 0, 0.0, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_NEVER},
    {"inline masks", 0, 0, 1, 0.0, DACVOX_BLOB_NEVER, DACVOX_BLOB_ALWAYS},
    {"plain+unique, reads dear", 0, 0, 0, 1e6, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO},
};

/* Lookup of every voxel and of random cells in and around the box against the map. */
static void check_lookup(const uint32_t *w, const dacvox_voxel *ref, size_t n, tu_rng *r, const char *what)
{
    tb_map m;
    size_t i;
    int32_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    unsigned a, bad = 0;
    tb_map_build(&m, ref, n);
    for (i = 0; i < n && bad < 3; i++)
        if (dacvox_blob_lookup(w, ref[i].x, ref[i].y, ref[i].z) != ref[i].c) {
            fprintf(stderr, "%s: lookup(%d %d %d) = %u, expected %u\n", what, ref[i].x, ref[i].y, ref[i].z,
                    dacvox_blob_lookup(w, ref[i].x, ref[i].y, ref[i].z), ref[i].c);
            bad++;
        }
    for (i = 0; i < n; i++)
        for (a = 0; a < 3; a++) {
            int32_t c = a == 0 ? ref[i].x : a == 1 ? ref[i].y : ref[i].z;
            if (i == 0 || c < lo[a]) lo[a] = c;
            if (i == 0 || c > hi[a]) hi[a] = c;
        }
    for (i = 0; i < 3000 && bad < 3; i++) {
        int32_t p[3];
        for (a = 0; a < 3; a++) {
            /* 2 cells of margin, clamped to int32 */
            int64_t l = (int64_t)lo[a] - 2, h = (int64_t)hi[a] + 2;
            if (l < INT32_MIN) l = INT32_MIN;
            if (h > INT32_MAX) h = INT32_MAX;
            p[a] = (int32_t)(l + (int64_t)tu_rng_below(r, (uint32_t)(h - l + 1)));
        }
        if (dacvox_blob_lookup(w, p[0], p[1], p[2]) != tb_map_get(&m, ref, p[0], p[1], p[2])) {
            fprintf(stderr, "%s: lookup(%d %d %d) = %u, map says %u\n", what, p[0], p[1], p[2],
                    dacvox_blob_lookup(w, p[0], p[1], p[2]), tb_map_get(&m, ref, p[0], p[1], p[2]));
            bad++;
        }
    }
    /* far outside, both signs, and the corners of int32 */
    CHECK(dacvox_blob_lookup(w, INT32_MIN, INT32_MIN, INT32_MIN) == tb_map_get(&m, ref, INT32_MIN, INT32_MIN, INT32_MIN));
    CHECK(dacvox_blob_lookup(w, INT32_MAX, INT32_MAX, INT32_MAX) == tb_map_get(&m, ref, INT32_MAX, INT32_MAX, INT32_MAX));
    CHECK_MSG(bad == 0, "%s: %u lookup mismatches", what, bad);
    tb_map_free(&m);
}

/* Stats against the DAG built with the same options. */
static void check_stats(const uint32_t *w, size_t nw, const dacvox_voxel *v, size_t n, int geometry, uint32_t leaf,
                        const dacvox_voxel *ref, size_t nref, const char *what)
{
    dacvox_build_options bo;
    dacvox_dag *dag = NULL;
    dacvox_blob_stats st;
    dacvox_error e;
    uint64_t sum, level_bytes = 0;
    uint32_t k;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    bo.leaf_side = leaf;
    CHECK_STATUS(dacvox_dag_build_voxels(v, n, &bo, &dag, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_get_stats(w, nw, &st, &e), DACVOX_OK);
    if (!dag) return;
    CHECK_MSG(st.voxels == nref, "%s: stats say %llu voxels, expected %lu", what, (unsigned long long)st.voxels,
              (unsigned long)nref);
    CHECK(st.levels == dacvox_dag_levels(dag) && st.inner_levels == dacvox_dag_inner_levels(dag));
    CHECK(st.leaf_side == leaf && st.geometry_only == geometry);
    CHECK(st.bytes_total == 4u * (uint64_t)nw);
    for (k = 0; k < st.inner_levels; k++) {
        CHECK_MSG(st.level[k].nodes == dacvox_dag_level_nodes(dag, k), "%s: level %u has %u nodes, DAG %u", what, k,
                  st.level[k].nodes, dacvox_dag_level_nodes(dag, k));
        level_bytes += st.level[k].masks_rank_bytes + st.level[k].pointer_bytes;
        CHECK(st.level[k].encoding == (st.level[k].dac_levels > 1 ? DACVOX_BLOB_DAC : DACVOX_BLOB_PLAIN));
    }
    CHECK(level_bytes == st.bytes_masks_rank + st.bytes_pointers);
    if (!st.leaf_masks_inline) CHECK(st.leaves == dacvox_dag_leaf_count(dag));
    sum = st.bytes_header + st.bytes_directory + st.bytes_masks_rank + st.bytes_pointers + st.bytes_leaves +
          st.bytes_palette + st.bytes_materials + st.bytes_padding;
    CHECK_MSG(sum == st.bytes_total, "%s: sections add up to %llu of %llu bytes", what, (unsigned long long)sum,
              (unsigned long long)st.bytes_total);
    if (nref) {
        CHECK(st.bbox_min[0] == ref[0].x && st.bbox_max[0] == ref[nref - 1].x); /* sorted by x first */
        CHECK(st.bits_per_voxel > 0.0);
    }
    dacvox_dag_destroy(dag);
}

static void round_trip(const tb_scene *sc, tu_rng *r)
{
    int geometry;
    uint32_t leaf;
    size_t c;
    for (geometry = 0; geometry < 2; geometry++)
        for (leaf = 2; leaf <= 4; leaf += 2)
            for (c = 0; c < sizeof configs / sizeof configs[0]; c++) {
                const config *cf = &configs[c];
                dacvox_blob_options o;
                uint32_t *w = NULL;
                size_t nw = 0, nref;
                dacvox_voxel *ref, *out = NULL;
                uint64_t nout = 0;
                dacvox_error e;
                char what[160];
                if (cf->leaf_masks_inline == DACVOX_BLOB_ALWAYS && !(geometry && leaf == 2)) continue;
                snprintf(what, sizeof what, "%s, %s, leaf %u, %s", sc->name, geometry ? "geometry" : "colour", leaf,
                         cf->name);
                dacvox_blob_options_defaults(&o);
                o.force_plain = cf->force_plain;
                o.force_dac = cf->force_dac;
                o.omit_checksums = cf->omit_checksums;
                o.read_cost = cf->read_cost;
                o.unique_children = cf->unique_children;
                o.leaf_masks_inline = cf->leaf_masks_inline;
                if (tb_encode(sc->v, sc->n, geometry, leaf, &o, &w, &nw) != DACVOX_OK) {
                    CHECK_MSG(0, "%s: encode failed", what);
                    continue;
                }
                ref = tb_reference(sc->v, sc->n, geometry, &nref);
                CHECK_STATUS(dacvox_blob_validate(w, nw, &e), DACVOX_OK);
                CHECK_STATUS(dacvox_blob_decode_voxels(w, nw, NULL, &out, &nout, &e), DACVOX_OK);
                CHECK_MSG(tb_same_voxels(out, (size_t)nout, ref, nref, what), "%s: decode differs", what);
                check_lookup(w, ref, nref, r, what);
                check_stats(w, nw, sc->v, sc->n, geometry, leaf, ref, nref, what);
                if (cf->force_plain) {
                    dacvox_blob_stats st;
                    uint32_t k;
                    dacvox_blob_get_stats(w, nw, &st, &e);
                    for (k = 0; k < st.inner_levels; k++) CHECK(st.level[k].encoding == DACVOX_BLOB_PLAIN);
                }
                if (cf->leaf_masks_inline == DACVOX_BLOB_ALWAYS) {
                    dacvox_blob_stats st;
                    dacvox_blob_get_stats(w, nw, &st, &e);
                    CHECK(nref == 0 || (st.leaf_masks_inline && st.leaves == 0));
                }
                free(ref);
                dacvox_free(NULL, out);
                dacvox_free(NULL, w);
            }
}

static void generated(dacvox_generator_kind kind, uint32_t size_or_level, const char *name, tu_rng *r)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_error e;
    tb_scene sc;
    dacvox_generator_defaults(&g, kind);
    if (kind == DACVOX_GEN_MENGER) g.level = size_or_level;
    else g.size = size_or_level;
    CHECK_STATUS(dacvox_generate_voxels(&g, &v, &n, &e), DACVOX_OK);
    sc.v = v;
    sc.n = (size_t)n;
    sc.name = name;
    round_trip(&sc, r);
    dacvox_free(NULL, v);
}

int main(void)
{
    tu_rng r;
    tb_scene sc;
    dacvox_voxel one[1] = {{0, 0, 0, 7, {0, 0, 0}}};
    dacvox_voxel edge[4] = {{INT32_MAX, INT32_MAX, INT32_MAX, 1, {0, 0, 0}},
                            {INT32_MAX - 100, INT32_MAX - 3, INT32_MAX, 2, {0, 0, 0}},
                            {INT32_MAX - 1, INT32_MAX - 50, INT32_MAX - 7, 3, {0, 0, 0}},
                            {INT32_MAX, INT32_MAX - 1, INT32_MAX - 2, 4, {0, 0, 0}}};
    dacvox_voxel low[3] = {{INT32_MIN, INT32_MIN, INT32_MIN, 9, {0, 0, 0}},
                           {INT32_MIN + 5, INT32_MIN + 1, INT32_MIN, 10, {0, 0, 0}},
                           {INT32_MIN + 1, INT32_MIN + 2, INT32_MIN + 3, 11, {0, 0, 0}}};
    tu_rng_seed(&r, 20240611);

    sc.v = NULL;
    sc.n = 0;
    sc.name = "empty";
    round_trip(&sc, &r);
    sc.v = one;
    sc.n = 1;
    sc.name = "one voxel";
    round_trip(&sc, &r);
    sc.v = edge;
    sc.n = 4;
    sc.name = "near INT32_MAX";
    round_trip(&sc, &r);
    sc.v = low;
    sc.n = 3;
    sc.name = "near INT32_MIN";
    round_trip(&sc, &r);

    sc.v = tb_random_voxels(&r, 400, -40, 80, 200);
    sc.n = 400;
    sc.name = "sparse random";
    round_trip(&sc, &r);
    free(sc.v);
    sc.v = tb_random_voxels(&r, 6000, 3, 20, 6);
    sc.n = 6000;
    sc.name = "dense random with repeats";
    round_trip(&sc, &r);
    free(sc.v);

    generated(DACVOX_GEN_MENGER, 3, "menger 3", &r);
    generated(DACVOX_GEN_SPHERE, 40, "sphere 40", &r);
    generated(DACVOX_GEN_SHELL, 48, "shell 48", &r);
    generated(DACVOX_GEN_TERRAIN, 64, "terrain 64", &r);
    generated(DACVOX_GEN_COLOR_TEST, 16, "color test", &r);
    return tu_finish("test_blob_roundtrip");
}
