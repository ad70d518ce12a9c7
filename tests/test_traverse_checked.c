/* Checked mode of the shared traversal (DACVOX_BOUNDS_CHECK, libdacvox/traverse_blob_checked.c),
 * the copy that proves under ASan + UBSan that the mode is safe on any words:
 *   (a) on valid blobs it answers exactly what the unchecked traversal answers (first hits bit
 *       for bit, any hits, lookups), generated scenes in every layout and corpus models;
 *   (b) on thousands of corruptions of them (bit flips, overwrites, extreme header and
 *       directory fields, random DAC widths, truncation, random words) every query returns, a
 *       hit lies in the header's box with 0 <= t <= t_max, any hit agrees with first hit, an
 *       impossible header answers only misses, a blob that still validates answers what the
 *       unchecked copy answers, and no ray takes more steps than the proven bound;
 *   (c) crafted blobs: an all-occupied cube with empty leaves (the longest walks there are,
 *       millions of steps at 2^21) stays within the bound, a header deeper than the stack is
 *       refused, and a lowered DACVOX_MAX_STEPS cuts exactly the rays that need more steps. */
#include "harness.h"
#include "test_checked_ref.h"
#include "traverse.h"

/* A second checked copy, counting steps and with a cap the test can lower (tc_max_steps). */
DV_TRACE_DECLARE(tc_counted);
static uint32_t tc_max_steps = 0xFFFFFFFFu;
#define DVT_PREFIX tc_counted
#define DVT_COUNT 1
#define DACVOX_BOUNDS_CHECK 1
#define DACVOX_MAX_STEPS tc_max_steps
#include "traverse_shared.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VALID_RAYS 10000
#define CORRUPT_RAYS 64

typedef struct totals {
    uint64_t blobs[TC_KINDS], insane[TC_KINDS], validated[TC_KINDS];
    uint64_t rays, hits, lookups, solid;
    double worst_ratio; /* most steps a ray took / the proven bound */
} totals;

static totals T;

/* The counting copy's buffer over w[0..n) (level: the caller's table). */
static void counted_init(dvt_buf *b, uint32_t *level, const uint32_t *w, size_t n)
{
    memset(b, 0, sizeof *b);
    b->words = w;
    b->num_words = n;
    dvt_fill_levels(b, level);
    b->level = level;
}

/* First hit of one ray through the counting copy; *steps its loop iterations. */
static dacvox_hit counted_ray(const uint32_t *w, size_t n, const uint32_t *level, const dacvox_ray *ray,
                              uint64_t *steps)
{
    dvt_buf b;
    dacvox_hit h;
    uint64_t found = 0;
    memset(&b, 0, sizeof b);
    b.words = w;
    b.num_words = n;
    b.level = level;
    tc_counted_first(&b, ray, 1, &h, &found);
    *steps = b.steps;
    return h;
}

/* Answers of the library's checked copy for rays and cells over w[0..n). */
static void checked_answers(const uint32_t *w, size_t n, const dacvox_ray *rays, size_t nr, const int32_t *cells,
                            size_t nc, dacvox_hit *hits, uint8_t *any, uint8_t *values)
{
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    dvt_buf b;
    uint64_t found = 0;
    dv_trace_blob_checked_init(&b, level, w, n);
    dv_trace_blob_checked_first(&b, rays, nr, hits, &found);
    dv_trace_blob_checked_any(&b, rays, nr, any, &found);
    dv_trace_blob_checked_lookup(&b, cells, nc, values, &found);
}

/* (a) checked == unchecked on a valid blob; every ray within the bound. */
static void check_valid(const char *what, const uint32_t *w, size_t n, const dacvox_ray *rays, const int32_t *cells)
{
    static dacvox_hit fast[VALID_RAYS], got[VALID_RAYS];
    static uint8_t fast_any[VALID_RAYS], got_any[VALID_RAYS], fast_v[VALID_RAYS], got_v[VALID_RAYS];
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    dacvox_traversal tr;
    dvt_buf b;
    size_t i, bad = 0, over = 0;
    uint64_t bound = tc_step_bound(w[DV_BLOB_HDR_LEVELS]);
    CHECK_STATUS(dacvox_traversal_init(&tr, w, n, NULL), DACVOX_OK);
    CHECK(tc_header_sane(w, n));
    CHECK_STATUS(dacvox_trace_first_hits(&tr, rays, VALID_RAYS, fast, NULL, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_trace_any_hits(&tr, rays, VALID_RAYS, fast_any, NULL, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_trace_lookups(&tr, cells, VALID_RAYS, fast_v, NULL, NULL), DACVOX_OK);
    checked_answers(w, n, rays, VALID_RAYS, cells, VALID_RAYS, got, got_any, got_v);
    counted_init(&b, level, w, n);
    for (i = 0; i < VALID_RAYS; i++) {
        uint64_t steps;
        dacvox_hit h = counted_ray(w, n, level, &rays[i], &steps);
        int same = memcmp(&fast[i], &got[i], sizeof got[i]) == 0 && memcmp(&h, &got[i], sizeof h) == 0 &&
                   fast_any[i] == got_any[i] && fast_v[i] == got_v[i];
        if (!same && bad++ < 3)
            fprintf(stderr, "%s: ray %lu: unchecked hit %u t=%.9g cell %d %d %d c %u, checked hit %u t=%.9g cell %d %d %d c %u\n",
                    what, (unsigned long)i, fast[i].hit, fast[i].t, fast[i].cell[0], fast[i].cell[1], fast[i].cell[2],
                    fast[i].color, got[i].hit, got[i].t, got[i].cell[0], got[i].cell[1], got[i].cell[2], got[i].color);
        over += steps > bound;
        if ((double)steps / (double)bound > T.worst_ratio) T.worst_ratio = (double)steps / (double)bound;
    }
    CHECK_MSG(bad == 0, "%s: %lu of %d answers differ between checked and unchecked", what, (unsigned long)bad,
              VALID_RAYS);
    CHECK_MSG(over == 0, "%s: %lu rays took more than %llu steps", what, (unsigned long)over, (unsigned long long)bound);
}

/* (b) one corrupted blob: every answer plausible, misses when insane, unchecked's when valid. */
static void check_corrupted(const char *what, int kind, const uint32_t *w, size_t n, const dacvox_ray *rays,
                            const int32_t *cells)
{
    dacvox_hit hits[CORRUPT_RAYS], fast[CORRUPT_RAYS];
    uint8_t any[CORRUPT_RAYS], values[CORRUPT_RAYS], fast_any[CORRUPT_RAYS], fast_v[CORRUPT_RAYS];
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    dvt_buf b;
    int sane = tc_header_sane(w, n), valid = dacvox_blob_validate(w, n, NULL) == DACVOX_OK;
    uint64_t bound = sane ? tc_step_bound(w[DV_BLOB_HDR_LEVELS]) : 0;
    size_t i, bad = 0;
    checked_answers(w, n, rays, CORRUPT_RAYS, cells, CORRUPT_RAYS, hits, any, values);
    counted_init(&b, level, w, n);
    for (i = 0; i < CORRUPT_RAYS; i++) {
        uint64_t steps;
        dacvox_hit h = counted_ray(w, n, level, &rays[i], &steps);
        int ok = tc_hit_plausible(w, n, &rays[i], &hits[i]) && any[i] == hits[i].hit &&
                 tc_lookup_plausible(w, n, &cells[3 * i], values[i]) && memcmp(&h, &hits[i], sizeof h) == 0 &&
                 steps <= bound && (sane || (!hits[i].hit && !values[i]));
        if (!ok && bad++ < 3)
            fprintf(stderr, "%s / %s: ray %lu: hit %u t=%.9g cell %d %d %d n %d %d %d, any %u, lookup %u, %llu steps "
                            "(bound %llu, header %s)\n",
                    what, TC_KIND_NAMES[kind], (unsigned long)i, hits[i].hit, hits[i].t, hits[i].cell[0],
                    hits[i].cell[1], hits[i].cell[2], hits[i].normal[0], hits[i].normal[1], hits[i].normal[2], any[i],
                    values[i], (unsigned long long)steps, (unsigned long long)bound, sane ? "sane" : "insane");
        if (sane && (double)steps / (double)bound > T.worst_ratio) T.worst_ratio = (double)steps / (double)bound;
        T.hits += hits[i].hit;
        T.solid += values[i] != 0;
    }
    if (valid) {
        dacvox_traversal tr;
        CHECK_STATUS(dacvox_traversal_init(&tr, w, n, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_trace_first_hits(&tr, rays, CORRUPT_RAYS, fast, NULL, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_trace_any_hits(&tr, rays, CORRUPT_RAYS, fast_any, NULL, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_trace_lookups(&tr, cells, CORRUPT_RAYS, fast_v, NULL, NULL), DACVOX_OK);
        for (i = 0; i < CORRUPT_RAYS; i++)
            bad += memcmp(&fast[i], &hits[i], sizeof fast[i]) != 0 || fast_any[i] != any[i] || fast_v[i] != values[i];
    }
    CHECK_MSG(bad == 0, "%s / %s (%lu words, header %s%s): %lu of %d answers break checked mode's promise", what,
              TC_KIND_NAMES[kind], (unsigned long)n, sane ? "sane" : "insane", valid ? ", validates" : "",
              (unsigned long)bad, CORRUPT_RAYS);
    T.blobs[kind]++;
    T.insane[kind] += !sane;
    T.validated[kind] += valid;
    T.rays += CORRUPT_RAYS;
    T.lookups += CORRUPT_RAYS;
}

/* (a) and (b) on one voxel set: every layout, `corruptions` corrupted blobs per layout. */
static void check_scene(const char *name, const dacvox_voxel *v, size_t n, uint64_t seed, size_t layouts,
                        size_t corruptions)
{
    dacvox_ray *rays = tc_rays(v, n, seed, VALID_RAYS);
    int32_t *cells = tc_cells(v, n, seed + 1, VALID_RAYS);
    size_t li, c;
    tu_rng rng;
    tu_rng_seed(&rng, seed + 2);
    if (!rays || !cells) goto done;
    for (li = 0; li < layouts && li < TT_NUM_VARIANTS; li++) {
        char what[128];
        size_t num = 0;
        uint32_t *words = tc_encode(name, v, n, &TT_VARIANTS[li], &num), *bad;
        if (!words) continue;
        snprintf(what, sizeof what, "%s / %s", name, TT_VARIANTS[li].name);
        check_valid(what, words, num, rays, cells);
        bad = (uint32_t *)malloc(num * sizeof *bad);
        CHECK(bad != NULL);
        for (c = 0; bad && c < corruptions; c++) {
            int kind = (int)(c % TC_KINDS);
            size_t m = tc_corrupt(&rng, kind, words, num, bad);
            size_t at = tu_rng_below(&rng, VALID_RAYS - CORRUPT_RAYS);
            check_corrupted(what, kind, bad, m, rays + at, cells + 3 * at);
        }
        free(bad);
        dacvox_free(NULL, words);
    }
    printf("%-28s %8lu voxels: checked == unchecked, %lu corruptions per layout\n", name, (unsigned long)n,
           (unsigned long)corruptions);
done:
    free(rays);
    free(cells);
}

static void generated(dacvox_generator_kind kind, uint32_t size, uint32_t level, uint64_t seed)
{
    size_t n = 0;
    dacvox_voxel *v = tc_generate(kind, size, level, seed, &n);
    char name[64];
    snprintf(name, sizeof name, "%s %u", dacvox_generator_kind_name(kind),
             (unsigned)(kind == DACVOX_GEN_MENGER ? level : size));
    if (v) check_scene(name, v, n, seed, TT_NUM_VARIANTS, 120);
    dacvox_free(NULL, v);
}

static void corpus_model(const char *dir, const char *file, uint64_t seed)
{
    char path[512];
    dacvox_scene *scene = NULL;
    dacvox_error err;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    if (dacvox_vox_read_file(path, NULL, &scene, &err) != DACVOX_OK) {
        CHECK_MSG(0, "%s: %s", path, err.message);
        return;
    }
    check_scene(file, scene->voxels, (size_t)scene->num_voxels, seed, 2, 40);
    dacvox_scene_destroy(scene);
}

/* A ray from just outside the cube's minimum corner along (1 + e) (1 + 2e) (1 + 3e). */
static dacvox_ray diagonal(uint32_t levels, float e)
{
    dacvox_ray r;
    float side = (float)(1u << levels);
    r.origin[0] = -0.25f;
    r.origin[1] = -0.375f;
    r.origin[2] = -0.5f;
    r.dir[0] = side * (1.0f + e);
    r.dir[1] = side * (1.0f + 2.0f * e);
    r.dir[2] = side * (1.0f + 3.0f * e);
    r.t_max = INFINITY;
    return r;
}

/* (c) the all-occupied cube: the worst walks stay within the proven bound (and come near it). */
static void check_full_cubes(void)
{
    uint32_t levels;
    for (levels = 2; levels <= 9; levels++) {
        uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
        size_t n, i, hits = 0;
        uint32_t *w = tc_full_blob(levels, &n);
        uint64_t worst = 0, bound = tc_step_bound(levels);
        tu_rng rng;
        dvt_buf b;
        if (!w) return;
        CHECK(tc_header_sane(w, n));
        counted_init(&b, level, w, n);
        tu_rng_seed(&rng, levels);
        for (i = 0; i < 4000; i++) {
            dacvox_ray r;
            uint64_t steps;
            dacvox_hit h;
            int a;
            if (i < 100) {
                r = diagonal(levels, (float)i * 1e-3f);
            } else {
                float side = (float)(1u << levels);
                for (a = 0; a < 3; a++) r.origin[a] = tt_range(&rng, -2.0f, side + 2.0f);
                tt_direction(&rng, r.dir);
                r.t_max = INFINITY;
            }
            h = counted_ray(w, n, level, &r, &steps);
            hits += h.hit;
            if (steps > worst) worst = steps;
        }
        CHECK_MSG(hits == 0, "full cube 2^%u: %lu hits in a cube of empty leaves", levels, (unsigned long)hits);
        CHECK_MSG(worst <= bound, "full cube 2^%u: a ray took %llu steps, more than the bound %llu", levels,
                  (unsigned long long)worst, (unsigned long long)bound);
        /* the blob really is adversarial: its worst ray comes near the bound */
        CHECK_MSG(worst * 10 >= bound * 9, "full cube 2^%u: worst ray %llu steps, bound %llu", levels,
                  (unsigned long long)worst, (unsigned long long)bound);
        printf("full cube 2^%u: worst of 4000 rays %llu steps, bound 6*2^L-2L-6 = %llu, cap %lu\n", levels,
               (unsigned long long)worst, (unsigned long long)bound, (unsigned long)(8ul << levels));
        free(w);
    }
}

/* (c) hostile headers: a 2^21 full cube (millions of steps a ray, bounded), a header deeper
 * than the stack (refused), and a lowered cap. */
static void check_crafted(void)
{
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    size_t n, i;
    uint32_t *w = tc_full_blob(21, &n);
    dvt_buf b;
    if (!w) return;
    counted_init(&b, level, w, n);
    for (i = 0; i < 2; i++) {
        dacvox_ray r = diagonal(21, i ? 0.01f : 0.0f);
        uint64_t steps;
        dacvox_hit h = counted_ray(w, n, level, &r, &steps);
        CHECK(!h.hit && steps <= tc_step_bound(21) && steps > ((uint64_t)1 << 21));
        printf("full cube 2^21, ray %lu: miss after %llu steps (bound %llu)\n", (unsigned long)i,
               (unsigned long long)steps, (unsigned long long)tc_step_bound(21));
    }
    /* a lowered cap ends the walk after exactly that many steps, with a miss */
    tc_max_steps = 1000;
    {
        dacvox_ray r = diagonal(21, 0.0f);
        uint64_t steps;
        dacvox_hit h = counted_ray(w, n, level, &r, &steps);
        CHECK_MSG(!h.hit && steps == 1000, "cap 1000: %llu steps", (unsigned long long)steps);
    }
    tc_max_steps = 0xFFFFFFFFu;
    free(w);

    /* inner levels beyond the stack: the unchecked loop would index past its 20 entries */
    for (i = 22; i <= 31; i += 3) {
        dacvox_hit hits[4];
        uint8_t any[4], values[4];
        int32_t cells[12] = {0, 0, 0, 1, 1, 1, 5, 9, 3, 100, 200, 300};
        dacvox_ray rays[4];
        uint32_t *d = tc_full_blob((uint32_t)i, &n);
        size_t k;
        if (!d) return;
        for (k = 0; k < 4; k++) rays[k] = diagonal((uint32_t)i < 31 ? (uint32_t)i : 30, (float)k * 0.1f);
        CHECK(!tc_header_sane(d, n));
        checked_answers(d, n, rays, 4, cells, 4, hits, any, values);
        for (k = 0; k < 4; k++) CHECK(!hits[k].hit && !any[k] && !values[k]);
        free(d);
    }
}

/* (c) a lowered cap on a valid scene: a ray is cut (a miss) exactly when it needs more steps. */
static void check_cap(void)
{
    size_t n = 0, num = 0, i, cut = 0, kept = 0, bad = 0;
    dacvox_voxel *v = tc_generate(DACVOX_GEN_SHELL, 24, 0, 7, &n);
    uint32_t *w = v ? tc_encode("shell 24", v, n, &TT_VARIANTS[0], &num) : NULL;
    dacvox_ray *rays = v ? tc_rays(v, n, 7, VALID_RAYS) : NULL;
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    dvt_buf b;
    if (w && rays) {
        counted_init(&b, level, w, num);
        for (i = 0; i < VALID_RAYS; i++) {
            uint64_t steps, capped_steps;
            dacvox_hit full = counted_ray(w, num, level, &rays[i], &steps), capped;
            tc_max_steps = 24;
            capped = counted_ray(w, num, level, &rays[i], &capped_steps);
            tc_max_steps = 0xFFFFFFFFu;
            if (steps <= 24) {
                bad += memcmp(&full, &capped, sizeof full) != 0 || capped_steps != steps;
                kept++;
            } else {
                bad += capped.hit != 0 || capped_steps != 24;
                cut += full.hit;
            }
        }
        CHECK_MSG(bad == 0, "cap 24: %lu rays answer otherwise than cut exactly at the cap", (unsigned long)bad);
        CHECK(cut > 0 && kept > 0);
        printf("cap 24 on shell 24: %lu rays within it unchanged, %lu hits beyond it cut to misses\n",
               (unsigned long)kept, (unsigned long)cut);
    }
    free(rays);
    dacvox_free(NULL, w);
    dacvox_free(NULL, v);
}

int main(void)
{
    const char *dir = tu_corpus_dir();
    int k;
    uint64_t blobs = 0, insane = 0, validated = 0;
    generated(DACVOX_GEN_MENGER, 0, 2, 1);
    generated(DACVOX_GEN_SPHERE, 12, 0, 2);
    generated(DACVOX_GEN_TERRAIN, 20, 0, 3);
    generated(DACVOX_GEN_COLOR_TEST, 0, 0, 4);
    if (dir) {
        corpus_model(dir, "voxel-model/chr_knight.vox", 5);
        corpus_model(dir, "thesis/castle.vox", 6);
    } else {
        printf("shared corpus absent: corpus models skipped\n");
    }
    for (k = 0; k < TC_KINDS; k++) {
        printf("  %-20s %6llu blobs, %6llu with an impossible header, %5llu still valid\n", TC_KIND_NAMES[k],
               (unsigned long long)T.blobs[k], (unsigned long long)T.insane[k], (unsigned long long)T.validated[k]);
        blobs += T.blobs[k];
        insane += T.insane[k];
        validated += T.validated[k];
    }
    printf("%llu corrupted blobs (%llu insane, %llu valid): %llu rays, %llu hits, %llu misses; %llu lookups, %llu "
           "solid; worst ray %.3f of the step bound\n",
           (unsigned long long)blobs, (unsigned long long)insane, (unsigned long long)validated,
           (unsigned long long)T.rays, (unsigned long long)T.hits, (unsigned long long)(T.rays - T.hits),
           (unsigned long long)T.lookups, (unsigned long long)T.solid, T.worst_ratio);
    check_full_cubes();
    check_crafted();
    check_cap();
    return tu_finish("test_traverse_checked");
}
