/* The encoder's cost model and layout choices, against brute force and against the forced
 * alternatives: read_cost 0 gives each level the smallest DAC of any width vector; a dear read
 * gives plain arrays; size never shrinks and expected reads never grow as read_cost rises; the
 * level cap holds; AUTO picks the smaller of inline leaf masks / leaf table and of implicit /
 * stored unique children when reads are free. */
#include "harness.h"
#include "test_blob_common.h"
#include "blob_internal.h"

#include <stdlib.h>
#include <string.h>

/* The values stored in level k's DAC, read back through the reference reader. */
static uint32_t *stored_values(const uint32_t *w, uint32_t k, size_t *n)
{
    dv_dac_desc d = dv_blob_dac_desc(w, k);
    uint32_t *v = (uint32_t *)malloc((d.count ? d.count : 1) * sizeof *v), i;
    for (i = 0; i < d.count; i++) v[i] = dv_dac_get(w, d, i);
    *n = d.count;
    return v;
}

static uint64_t best_words;

/* Every width vector (levels 1..8, widths 1.., sum covering max_len) of this histogram. */
static void enumerate(const dv_dac_histogram *h, uint8_t *widths, unsigned depth, unsigned sum, unsigned max_len)
{
    unsigned b;
    if (sum >= max_len) {
        dv_dac_plan p;
        if (dv_dac_plan_widths(h, widths, depth, 0.0, &p, NULL) == DACVOX_OK && p.words < best_words)
            best_words = p.words;
        return;
    }
    if (depth == DV_DAC_MAX_LEVELS) return;
    for (b = 1; sum + b <= 32 && b <= max_len - sum; b++) {
        widths[depth] = (uint8_t)b;
        enumerate(h, widths, depth + 1, sum + b, max_len);
    }
}

static unsigned max_length(const dv_dac_histogram *h)
{
    unsigned len = 32;
    while (len > 0 && h->by_length[len] == 0) len--;
    return len;
}

/* Stored plan of level k: its exact words and expected reads. */
static dv_dac_plan stored_plan(const uint32_t *w, uint32_t k)
{
    dv_dac_desc d = dv_blob_dac_desc(w, k);
    size_t n;
    uint32_t *v = stored_values(w, k, &n);
    dv_dac_histogram h;
    uint8_t widths[DV_DAC_MAX_LEVELS];
    unsigned levels = dv_dac_desc_levels(d), i;
    dv_dac_plan p;
    dv_dac_histogram_build(v, n, &h);
    for (i = 0; i < levels; i++) widths[i] = (uint8_t)dv_dac_desc_width(d, i);
    memset(&p, 0, sizeof p);
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, levels, 0.0, &p, NULL), DACVOX_OK);
    free(v);
    return p;
}

static void smallest_when_reads_are_free(const dacvox_voxel *v, size_t n, int geometry)
{
    dacvox_blob_options o;
    uint32_t *w = NULL, k;
    size_t nw = 0;
    dacvox_blob_options_defaults(&o);
    o.read_cost = 0.0;
    o.unique_children = DACVOX_BLOB_NEVER;
    o.leaf_masks_inline = DACVOX_BLOB_NEVER;
    CHECK_STATUS(tb_encode(v, n, geometry, 2, &o, &w, &nw), DACVOX_OK);
    for (k = 0; w && k < w[DV_BLOB_HDR_INNER_LEVELS]; k++) {
        size_t nv;
        uint32_t *vals = stored_values(w, k, &nv);
        dv_dac_histogram h;
        uint8_t widths[DV_DAC_MAX_LEVELS];
        unsigned len;
        dv_dac_histogram_build(vals, nv, &h);
        len = max_length(&h);
        best_words = UINT64_MAX;
        if (len == 0) best_words = DV_DAC_HEADER_WORDS;
        else if (len <= 14) enumerate(&h, widths, 0, 0, len);
        if (best_words != UINT64_MAX)
            CHECK_MSG(stored_plan(w, k).words == best_words, "level %u: %llu words stored, brute force finds %llu", k,
                      (unsigned long long)stored_plan(w, k).words, (unsigned long long)best_words);
        free(vals);
    }
    dacvox_free(NULL, w);
}

/* Blob words and the pointer-weighted expected reads of its stored pointers. */
static void measure(const dacvox_voxel *v, size_t n, int geometry, double read_cost, size_t *words, double *reads)
{
    dacvox_blob_options o;
    uint32_t *w = NULL, k;
    size_t nw = 0;
    double r = 0.0, count = 0.0;
    dacvox_blob_options_defaults(&o);
    o.read_cost = read_cost;
    o.unique_children = DACVOX_BLOB_NEVER;
    o.leaf_masks_inline = DACVOX_BLOB_NEVER;
    CHECK_STATUS(tb_encode(v, n, geometry, 2, &o, &w, &nw), DACVOX_OK);
    for (k = 0; w && k < w[DV_BLOB_HDR_INNER_LEVELS]; k++) {
        dv_dac_plan p = stored_plan(w, k);
        uint32_t stored = dv_blob_dac_desc(w, k).count;
        r += p.reads * stored;
        count += stored;
        if (read_cost >= 1e6) CHECK_MSG(dv_dac_desc_levels(dv_blob_dac_desc(w, k)) <= 1, "level %u not plain", k);
    }
    *words = nw;
    *reads = count > 0.0 ? r / count : 0.0;
    dacvox_free(NULL, w);
}

static void trade_off(const dacvox_voxel *v, size_t n, int geometry)
{
    static const double costs[] = {0.0, 0.1, DACVOX_BLOB_DEFAULT_READ_COST, 1.0, 4.0, 1e6};
    size_t prev_words = 0, i;
    double prev_reads = 1e9;
    for (i = 0; i < sizeof costs / sizeof costs[0]; i++) {
        size_t words;
        double reads;
        measure(v, n, geometry, costs[i], &words, &reads);
        CHECK_MSG(words >= prev_words, "read_cost %g: %lu words, fewer than at a lower read cost (%lu)", costs[i],
                  (unsigned long)words, (unsigned long)prev_words);
        CHECK_MSG(reads <= prev_reads + 1e-9, "read_cost %g: %.3f reads, more than at a lower read cost (%.3f)",
                  costs[i], reads, prev_reads);
        prev_words = words;
        prev_reads = reads;
    }
}

static void level_cap(const dacvox_voxel *v, size_t n)
{
    dacvox_blob_options o;
    uint32_t *w = NULL, k;
    size_t nw = 0;
    dacvox_blob_options_defaults(&o);
    o.read_cost = 0.0;
    o.dac_max_levels = 2;
    CHECK_STATUS(tb_encode(v, n, 1, 2, &o, &w, &nw), DACVOX_OK);
    for (k = 0; w && k < w[DV_BLOB_HDR_INNER_LEVELS]; k++) CHECK(dv_dac_desc_levels(dv_blob_dac_desc(w, k)) <= 2);
    dacvox_free(NULL, w);
    o.dac_max_levels = 1;
    CHECK_STATUS(tb_encode(v, n, 1, 2, &o, &w, &nw), DACVOX_OK);
    for (k = 0; w && k < w[DV_BLOB_HDR_INNER_LEVELS]; k++) CHECK(dv_dac_desc_levels(dv_blob_dac_desc(w, k)) <= 1);
    dacvox_free(NULL, w);
}

static size_t size_with(const dacvox_voxel *v, size_t n, int geometry, dacvox_blob_choice unique,
                        dacvox_blob_choice inline_masks, int *flag_inline)
{
    dacvox_blob_options o;
    uint32_t *w = NULL;
    size_t nw = 0;
    dacvox_blob_options_defaults(&o);
    o.read_cost = 0.0;
    o.unique_children = unique;
    o.leaf_masks_inline = inline_masks;
    CHECK_STATUS(tb_encode(v, n, geometry, 2, &o, &w, &nw), DACVOX_OK);
    if (flag_inline) *flag_inline = w && (w[DV_BLOB_HDR_FLAGS] & DV_BLOB_FLAG_LEAF_MASKS_INLINE) != 0;
    dacvox_free(NULL, w);
    return nw;
}

/* With free reads AUTO is never bigger than both forced choices (placement may shift a few
 * words of padding, hence the slack of one line per level). */
static void auto_choices(const dacvox_voxel *v, size_t n, const char *what)
{
    int inl = 0;
    size_t always = size_with(v, n, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_NEVER, NULL);
    size_t never = size_with(v, n, 1, DACVOX_BLOB_NEVER, DACVOX_BLOB_NEVER, NULL);
    size_t autos = size_with(v, n, 1, DACVOX_BLOB_AUTO, DACVOX_BLOB_NEVER, NULL);
    size_t masks = size_with(v, n, 1, DACVOX_BLOB_NEVER, DACVOX_BLOB_ALWAYS, NULL);
    size_t table = never, chosen = size_with(v, n, 1, DACVOX_BLOB_NEVER, DACVOX_BLOB_AUTO, &inl);
    CHECK_MSG(autos <= (always < never ? always : never) + 16 * 8, "%s: unique AUTO %lu words, ALWAYS %lu, NEVER %lu",
              what, (unsigned long)autos, (unsigned long)always, (unsigned long)never);
    CHECK_MSG(chosen <= (masks < table ? masks : table) + 16, "%s: leaf masks AUTO %lu words, inline %lu, table %lu",
              what, (unsigned long)chosen, (unsigned long)masks, (unsigned long)table);
    CHECK_MSG(masks + 16 >= table || inl, "%s: inline masks are clearly smaller but not chosen", what);
    CHECK_MSG(table + 16 >= masks || !inl, "%s: the leaf table is clearly smaller but not chosen", what);
}

int main(void)
{
    tu_rng r;
    dacvox_generator g;
    dacvox_voxel *v, *gen = NULL;
    uint64_t ng = 0;
    dacvox_error e;
    tu_rng_seed(&r, 42);
    v = tb_random_voxels(&r, 5000, 0, 48, 30);
    smallest_when_reads_are_free(v, 5000, 0);
    smallest_when_reads_are_free(v, 5000, 1);
    trade_off(v, 5000, 0);
    trade_off(v, 5000, 1);
    level_cap(v, 5000);
    auto_choices(v, 5000, "random");
    dacvox_generator_defaults(&g, DACVOX_GEN_TERRAIN);
    g.size = 96;
    CHECK_STATUS(dacvox_generate_voxels(&g, &gen, &ng, &e), DACVOX_OK);
    smallest_when_reads_are_free(gen, (size_t)ng, 1);
    trade_off(gen, (size_t)ng, 1);
    auto_choices(gen, (size_t)ng, "terrain");
    dacvox_free(NULL, gen);
    free(v);
    return tu_finish("test_blob_cost");
}
