/* Blobs for the checked-mode tests (test_traverse_checked.c on the CPU, test_gpu_checked.c on the
 * GPU): valid blobs of small generated scenes, seeded corruptions of them, crafted hostile blobs
 * (an all-occupied cube whose rays take the most steps there are; a header deeper than the
 * stack), an independent statement of which headers checked mode must call sane, and the
 * checks every checked answer must pass whatever the words. Header-only (static inline). */
#ifndef DACVOX_TEST_CHECKED_REF_H
#define DACVOX_TEST_CHECKED_REF_H

#include "blob_layout.h"
#include "test_traverse_ref.h"

/* ---- valid blobs ---- */

/* The blob of v[0..n) in layout vr (NULL and a failed check on error); free with dacvox_free. */
static inline uint32_t *tc_encode(const char *name, const dacvox_voxel *v, size_t n, const tt_variant *vr,
                                  size_t *num_words)
{
    dacvox_dag *dag = tt_build_dag(name, v, n, vr->geometry, vr->leaf_side);
    dacvox_blob_options o;
    uint32_t *words = NULL;
    *num_words = 0;
    CHECK(dag != NULL);
    if (!dag) return NULL;
    dacvox_blob_options_defaults(&o);
    o.force_plain = vr->force_plain;
    o.force_dac = vr->force_dac;
    o.unique_children = vr->unique;
    o.leaf_masks_inline = vr->geometry && vr->leaf_side == 2 ? vr->inline_masks : DACVOX_BLOB_AUTO;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &words, num_words, NULL), DACVOX_OK);
    dacvox_dag_destroy(dag);
    return words;
}

/* Voxels of a generated scene (dacvox_free them). */
static inline dacvox_voxel *tc_generate(dacvox_generator_kind kind, uint32_t size, uint32_t level, uint64_t seed,
                                        size_t *n)
{
    dacvox_generator gen;
    dacvox_voxel *v = NULL;
    uint64_t count = 0;
    dacvox_generator_defaults(&gen, kind);
    gen.size = size;
    gen.level = level;
    gen.seed = seed;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &count, NULL), DACVOX_OK);
    *n = (size_t)count;
    return v;
}

/* ---- corruptions ---- */

enum {
    TC_BIT_FLIPS,     /* 1..8 bits anywhere */
    TC_OVERWRITES,    /* 1..4 words set to random or extreme values */
    TC_HEADER,        /* one header word set to an extreme */
    TC_DIRECTORY,     /* one directory field set to an extreme or random */
    TC_DAC_WIDTHS,    /* every record's DAC widths random bytes */
    TC_TRUNCATED,     /* fewer words than the header announces */
    TC_RANDOM,        /* the header kept, every other word random */
    TC_ALL_RANDOM,    /* every word random */
    TC_KINDS
};
static const char *const TC_KIND_NAMES[TC_KINDS] = {"bit flips", "word overwrites", "header extremes",
                                                    "directory extremes", "DAC widths", "truncated",
                                                    "random payload", "all random"};

static inline uint32_t tc_extreme(tu_rng *r)
{
    static const uint32_t v[] = {0u, 1u, 2u, 11u, 19u, 20u, 21u, 22u, 31u, 32u, 33u, 0x7FFFFFFFu, 0x80000000u,
                                 0xFFFFFFFEu, 0xFFFFFFFFu, 0x00FFFFFFu, 0x20202020u, 0xFFFFu};
    return tu_rng_below(r, 4) == 0 ? (uint32_t)tu_rng_next(r) : v[tu_rng_below(r, (uint32_t)(sizeof v / sizeof v[0]))];
}

/* A corruption of kind `kind` of base[0..n) (n >= 32) into out (room for n words); returns the
 * number of words the traversal is given. */
static inline size_t tc_corrupt(tu_rng *r, int kind, const uint32_t *base, size_t n, uint32_t *out)
{
    size_t i, k, m = n;
    uint32_t inner = base[DV_BLOB_HDR_INNER_LEVELS];
    memcpy(out, base, n * sizeof *out);
    switch (kind) {
    case TC_BIT_FLIPS:
        for (k = 1 + tu_rng_below(r, 8); k > 0; k--) {
            i = tu_rng_below(r, (uint32_t)n);
            out[i] ^= 1u << tu_rng_below(r, 32);
        }
        break;
    case TC_OVERWRITES:
        for (k = 1 + tu_rng_below(r, 4); k > 0; k--) out[tu_rng_below(r, (uint32_t)n)] = tc_extreme(r);
        break;
    case TC_HEADER:
        out[4 + tu_rng_below(r, DV_BLOB_HEADER_WORDS - 4)] = tc_extreme(r);
        break;
    case TC_DIRECTORY:
        if (inner) out[DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_RECORD_WORDS * tu_rng_below(r, inner) +
                       tu_rng_below(r, DV_BLOB_DIR_RECORD_WORDS)] = tc_extreme(r);
        break;
    case TC_DAC_WIDTHS:
        for (k = 0; k < inner; k++) {
            size_t rec = DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_RECORD_WORDS * k;
            out[rec + DV_BLOB_DIR_DAC_WIDTHS_LO] = (uint32_t)tu_rng_next(r) & (tu_rng_below(r, 2) ? 0x3F3F3F3Fu : ~0u);
            out[rec + DV_BLOB_DIR_DAC_WIDTHS_HI] = (uint32_t)tu_rng_next(r) & (tu_rng_below(r, 2) ? 0x3F3F3F3Fu : ~0u);
        }
        break;
    case TC_TRUNCATED:
        m = 1 + tu_rng_below(r, (uint32_t)(n - 1));
        break;
    case TC_RANDOM:
        for (i = DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_RECORD_WORDS * inner; i < n; i++) out[i] = (uint32_t)tu_rng_next(r);
        break;
    default:
        for (i = 0; i < n; i++) out[i] = (uint32_t)tu_rng_next(r);
        /* sometimes a plausible scene, so that rays get into the random words */
        if (tu_rng_below(r, 2)) memcpy(out + DV_BLOB_HDR_FLAGS, base + DV_BLOB_HDR_FLAGS, 13 * sizeof *out);
        break;
    }
    return m;
}

/* ---- crafted blobs ---- */

/* A geometry 2^3 blob of 2^levels cells whose every inner node has all 8 children (the same
 * node 0 on every level, reached through a DAC of width 0) and whose one leaf is empty: every
 * ray walks every cell of the cube it passes, the most steps a ray can take. levels > 21 makes
 * a header deeper than the traversal's stack (inner levels above 20). Free with free(). */
static inline uint32_t *tc_full_blob(uint32_t levels, size_t *num_words)
{
    uint32_t inner = levels - 1u, rank = DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_RECORD_WORDS * inner, k;
    size_t n = (size_t)rank + 17;
    uint32_t *w = (uint32_t *)calloc(n, sizeof *w);
    *num_words = n;
    CHECK(w != NULL);
    if (!w) return NULL;
    w[DV_BLOB_HDR_MAGIC0] = DV_BLOB_MAGIC0;
    w[DV_BLOB_HDR_MAGIC1] = DV_BLOB_MAGIC1;
    w[DV_BLOB_HDR_MAJOR] = DV_BLOB_MAJOR;
    w[DV_BLOB_HDR_HEADER_WORDS] = DV_BLOB_HEADER_WORDS;
    w[DV_BLOB_HDR_TOTAL_WORDS] = (uint32_t)n;
    w[DV_BLOB_HDR_FLAGS] = DV_BLOB_FLAG_GEOMETRY_ONLY | 1u << DV_BLOB_FLAG_LEAF_LOG2_SHIFT;
    w[DV_BLOB_HDR_LEVELS] = levels;
    w[DV_BLOB_HDR_INNER_LEVELS] = inner;
    w[DV_BLOB_HDR_LEAF_COUNT] = 1;
    for (k = 0; k < 3; k++) w[DV_BLOB_HDR_BBOX_MAX + k] = levels < 32 ? (1u << levels) - 1u : 0x7FFFFFFFu;
    w[DV_BLOB_HDR_VOXELS_LO] = 1;
    w[DV_BLOB_HDR_DIR_RECORD_WORDS] = DV_BLOB_DIR_RECORD_WORDS;
    w[DV_BLOB_HDR_PAYLOAD_OFFSET] = rank;
    w[DV_BLOB_HDR_LEAVES_OFFSET] = rank + 16;
    w[DV_BLOB_HDR_LEAVES_WORDS] = 1;
    for (k = 0; k < inner; k++) {
        uint32_t *rec = w + DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_RECORD_WORDS * k;
        rec[DV_BLOB_DIR_NODES] = 1;
        rec[DV_BLOB_DIR_POINTERS] = 8;
        rec[DV_BLOB_DIR_TARGETS] = 1;
        rec[DV_BLOB_DIR_SHARED] = 1;
        rec[DV_BLOB_DIR_RANK_BASE] = rank;
        rec[DV_BLOB_DIR_ENCODING] = DV_BLOB_ENCODING_PLAIN;
    }
    /* one rank group: anchor 0, then masks 0xFF with relative count 0 */
    for (k = 1; k < 16; k++) w[rank + k] = 0x00FFFFFFu;
    return w;
}

/* ---- what checked mode promises ---- */

/* The most iterations a ray of a sane header of side 2^levels takes (dacvox.glsl, dvt_step_cap). */
static inline uint64_t tc_step_bound(uint32_t levels) { return 6 * ((uint64_t)1 << levels) - 2 * levels - 6; }

static inline uint32_t tc_word(const uint32_t *w, size_t n, size_t i) { return i < n ? w[i] : 0u; }
static inline int64_t tc_int(const uint32_t *w, size_t n, size_t i)
{
    uint32_t v = tc_word(w, n, i);
    return v <= 0x7FFFFFFFu ? (int64_t)v : (int64_t)v - ((int64_t)1 << 32);
}

/* Whether checked mode must trace w[0..n) (words past n read 0): the header rules of
 * dvt_checked_scene, restated in 64-bit arithmetic. */
static inline int tc_header_sane(const uint32_t *w, size_t n)
{
    uint32_t flags = tc_word(w, n, DV_BLOB_HDR_FLAGS), levels = tc_word(w, n, DV_BLOB_HDR_LEVELS);
    uint32_t inner = tc_word(w, n, DV_BLOB_HDR_INNER_LEVELS), leaf = (flags >> 1) & 3u;
    int a;
    if (inner == 0 || inner > 20 || levels > 21 || (leaf != 1 && leaf != 2) || (uint64_t)levels != (uint64_t)inner + leaf)
        return 0;
    if ((flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) && (!(flags & DV_BLOB_FLAG_GEOMETRY_ONLY) || leaf != 1)) return 0;
    if (tc_word(w, n, DV_BLOB_HDR_HEADER_WORDS) < 32 || tc_word(w, n, DV_BLOB_HDR_DIR_RECORD_WORDS) < 11) return 0;
    for (a = 0; a < 3; a++) {
        int64_t o = tc_int(w, n, DV_BLOB_HDR_ORIGIN + a), lo = tc_int(w, n, DV_BLOB_HDR_BBOX_MIN + a);
        int64_t hi = tc_int(w, n, DV_BLOB_HDR_BBOX_MAX + a);
        if (lo < o || hi < lo || hi - o >= (int64_t)1 << levels) return 0;
    }
    return 1;
}

/* 1 when a checked first hit is possible for w: a miss is all zeros; a hit lies in the header's
 * box, with 0 <= t <= t_max and at most one axis in its normal. */
static inline int tc_hit_plausible(const uint32_t *w, size_t n, const dacvox_ray *ray, const dacvox_hit *h)
{
    int a, axes = 0;
    if (!h->hit) {
        static const dacvox_hit zero;
        return memcmp(h, &zero, sizeof zero) == 0;
    }
    if (h->hit != 1 || !(h->t >= 0.0f) || h->t > ray->t_max) return 0;
    for (a = 0; a < 3; a++) {
        if (h->cell[a] < tc_int(w, n, DV_BLOB_HDR_BBOX_MIN + a) || h->cell[a] > tc_int(w, n, DV_BLOB_HDR_BBOX_MAX + a))
            return 0;
        if (h->normal[a] < -1 || h->normal[a] > 1) return 0;
        axes += h->normal[a] != 0;
    }
    return axes <= 1;
}

/* The same for a lookup answer: solid only inside the header's box. */
static inline int tc_lookup_plausible(const uint32_t *w, size_t n, const int32_t *cell, uint8_t value)
{
    int a;
    if (!value) return 1;
    for (a = 0; a < 3; a++)
        if (cell[a] < tc_int(w, n, DV_BLOB_HDR_BBOX_MIN + a) || cell[a] > tc_int(w, n, DV_BLOB_HDR_BBOX_MAX + a))
            return 0;
    return 1;
}

/* count rays for voxels v[0..n) (tt_make_rays), as dacvox_rays. */
static inline dacvox_ray *tc_rays(const dacvox_voxel *v, size_t n, uint64_t seed, size_t count)
{
    tt_grid g;
    tu_rng rng;
    tt_ray *tr = (tt_ray *)malloc(count * sizeof *tr);
    dacvox_ray *rays = (dacvox_ray *)malloc(count * sizeof *rays);
    size_t i;
    CHECK(tr && rays && tt_grid_init(&g, v, n));
    if (!tr || !rays) {
        free(tr);
        free(rays);
        return NULL;
    }
    tu_rng_seed(&rng, seed);
    tt_make_rays(&rng, &g, v, n, tr, count);
    for (i = 0; i < count; i++) {
        memcpy(rays[i].origin, tr[i].o, sizeof tr[i].o);
        memcpy(rays[i].dir, tr[i].d, sizeof tr[i].d);
        rays[i].t_max = tr[i].t_max;
    }
    tt_grid_free(&g);
    free(tr);
    return rays;
}

/* count lookup cells (x y z each) around voxels v[0..n): half on voxels, half in and around the box. */
static inline int32_t *tc_cells(const dacvox_voxel *v, size_t n, uint64_t seed, size_t count)
{
    int32_t *c = (int32_t *)malloc(count * 3 * sizeof *c), lo[3], hi[3];
    tu_rng rng;
    size_t i;
    int a;
    CHECK(c != NULL && n > 0);
    if (!c || !n) return c;
    for (a = 0; a < 3; a++) lo[a] = INT32_MAX, hi[a] = INT32_MIN;
    for (i = 0; i < n; i++) {
        const int32_t p[3] = {v[i].x, v[i].y, v[i].z};
        for (a = 0; a < 3; a++) {
            if (p[a] < lo[a]) lo[a] = p[a];
            if (p[a] > hi[a]) hi[a] = p[a];
        }
    }
    tu_rng_seed(&rng, seed);
    for (i = 0; i < count; i++) {
        const dacvox_voxel *p = &v[tu_rng_below(&rng, (uint32_t)n)];
        for (a = 0; a < 3; a++)
            c[3 * i + a] = lo[a] - 2 + (int32_t)tu_rng_below(&rng, (uint32_t)(hi[a] - lo[a] + 5));
        if (i % 2) c[3 * i] = p->x, c[3 * i + 1] = p->y, c[3 * i + 2] = p->z;
    }
    return c;
}

#endif
