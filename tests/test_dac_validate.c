/* DAC validation on damaged structures: every bit flip in a rank word or the offset table is
 * refused; flips in continuation words and the descriptor are refused or leave a structure
 * the reader walks inside its buffer; every truncation is refused; random buffers never
 * crash the validator. Buffers are exact-size heap copies, so under ASan an over-read fails. */
#include "dac.h"
#include "harness.h"

#include <stdlib.h>
#include <string.h>

typedef struct built {
    uint32_t *words;
    size_t size; /* words of the structure, placed at word 0 */
    dv_dac_desc desc;
    dv_dac_plan plan;
    uint32_t *values;
    size_t n;
} built;

static void build(built *b, tu_rng *r, size_t n, unsigned max_levels, unsigned shape)
{
    dv_dac_options opt;
    dv_dac_choice ch;
    dacvox_error e;
    size_t i;
    b->n = n;
    b->values = (uint32_t *)malloc((n ? n : 1) * sizeof *b->values);
    for (i = 0; i < n; i++) {
        uint32_t x = (uint32_t)(tu_rng_next(r) >> 32);
        b->values[i] = shape == 0 ? x >> tu_rng_below(r, 32) : (tu_rng_below(r, 10) ? x & 63u : x >> 8);
    }
    dv_dac_options_defaults(&opt);
    opt.max_levels = max_levels;
    CHECK_STATUS(dv_dac_choose(b->values, n, &opt, &ch, &e), DACVOX_OK);
    b->plan = ch.dac;
    b->size = (size_t)b->plan.words;
    b->words = (uint32_t *)malloc((b->size ? b->size : 1) * sizeof *b->words);
    CHECK_STATUS(dv_dac_serialize(b->values, n, &b->plan, b->words, b->size, 0, &b->desc, &e), DACVOX_OK);
}

static void release(built *b)
{
    free(b->words);
    free(b->values);
}

/* Decodes every value of a structure the validator accepted: ASan checks the reads. */
static uint32_t read_all(const uint32_t *words, dv_dac_desc d)
{
    uint32_t i, sum = 0;
    for (i = 0; i < d.count; i++) sum += dv_dac_get(words, d, i);
    return sum;
}

static int same_values(const built *b, const uint32_t *words, dv_dac_desc d)
{
    size_t i;
    if (d.count != b->n) return 0;
    for (i = 0; i < b->n; i++)
        if (dv_dac_get(words, d, (uint32_t)i) != b->values[i]) return 0;
    return 1;
}

/* Word kinds of the layout: 1 = offset table, 2 = rank word R, 3 = continuation word. */
static void classify(const built *b, unsigned char *kind)
{
    unsigned levels = b->plan.levels, l;
    size_t base = 3 + (levels ? levels - 1 : 0), level_base = base;
    memset(kind, 0, b->size);
    for (l = 0; l < base; l++) kind[l] = 1; /* self-description and offset table */
    for (l = 0; l < levels; l++) {
        unsigned w = b->plan.widths[l];
        uint64_t m = b->plan.counts[l], blk;
        if (l + 1 < levels) {
            /* block: [Q0: w][C0][Q1: w][C1][R][C2][Q2: w][C3][Q3: w] */
            for (blk = 0; blk * 128 < m; blk++) {
                size_t block = level_base + (size_t)blk * (4 * w + 5);
                kind[block + w] = 3;
                kind[block + 2 * w + 1] = 3;
                kind[block + 2 * w + 2] = 2;
                kind[block + 2 * w + 3] = 3;
                if (m - blk * 128 > 96) kind[block + 3 * w + 4] = 3;
            }
        }
        level_base += (size_t)dv_dac_level_words(m, w, l + 1 == levels);
    }
}

static void flip_structure(const built *b, unsigned *cont_refused, unsigned *cont_total)
{
    uint32_t *bad = (uint32_t *)malloc((b->size ? b->size : 1) * sizeof *bad);
    unsigned char *kind = (unsigned char *)malloc(b->size ? b->size : 1);
    size_t i;
    unsigned bit;
    dacvox_error e;
    classify(b, kind);
    for (i = 0; i < b->size; i++) {
        if (kind[i] == 0) continue; /* chunk bits are data: any value decodes */
        for (bit = 0; bit < 32; bit++) {
            dacvox_status st;
            memcpy(bad, b->words, b->size * sizeof *bad);
            bad[i] ^= 1u << bit;
            st = dv_dac_validate(bad, b->size, b->desc, DV_DAC_NO_BOUND, NULL, NULL, &e);
            if (kind[i] != 3) {
                CHECK_MSG(st == DACVOX_ERROR_INVALID_BLOB, "n=%zu: flip of %s word %zu bit %u accepted", b->n,
                          kind[i] == 1 ? "header" : "rank", i, bit);
                if (st != DACVOX_OK) CHECK(e.offset == i * 4 || e.offset == DACVOX_NO_OFFSET || e.offset < b->size * 4);
            } else {
                (*cont_total)++;
                if (st != DACVOX_OK) (*cont_refused)++;
                else read_all(bad, b->desc);
            }
        }
    }
    free(kind);
    free(bad);
}

static void flip_descriptor(const built *b)
{
    unsigned t, bit;
    size_t first, extent;
    dacvox_error e;
    for (t = 0; t < DV_DAC_DESC_WORDS; t++) {
        for (bit = 0; bit < 32; bit++) {
            uint32_t w[DV_DAC_DESC_WORDS];
            dv_dac_desc d;
            dv_dac_desc_to_words(b->desc, w);
            w[t] ^= 1u << bit;
            d = dv_dac_desc_from_words(w);
            if (dv_dac_validate(b->words, b->size, d, DV_DAC_NO_BOUND, &first, &extent, &e) == DACVOX_OK) {
                read_all(b->words, d);
                /* a flip that slips through shows in the count or the extent, which the blob
                 * checks against its own tables, or changes nothing that is decoded */
                CHECK_MSG(d.count != b->n || first != 0 || extent != b->size || same_values(b, b->words, d),
                          "n=%zu: descriptor word %u bit %u accepted with the same count and extent", b->n, t, bit);
            } else {
                CHECK(e.status == DACVOX_ERROR_INVALID_BLOB && e.message[0] && !strcmp(e.where, "dac"));
            }
        }
    }
}

static void truncate_all(const built *b, tu_rng *r)
{
    size_t t, step = b->size > 400 ? b->size / 200 : 1;
    dacvox_error e;
    for (t = 0; t < b->size; t += step) {
        size_t cut = t + (step > 1 ? tu_rng_below(r, (uint32_t)step) : 0);
        uint32_t *part = (uint32_t *)malloc((cut ? cut : 1) * sizeof *part);
        if (cut >= b->size) cut = b->size - 1;
        memcpy(part, b->words, cut * sizeof *part);
        CHECK_MSG(dv_dac_validate(part, cut, b->desc, DV_DAC_NO_BOUND, NULL, NULL, &e) == DACVOX_ERROR_INVALID_BLOB,
                  "n=%zu: truncated to %zu of %zu words, accepted", b->n, cut, b->size);
        free(part);
    }
}

static void random_buffers(tu_rng *r)
{
    unsigned t, accepted = 0;
    dacvox_error e;
    for (t = 0; t < 30000; t++) {
        size_t len = tu_rng_below(r, 48), i;
        uint32_t *junk = (uint32_t *)malloc((len ? len : 1) * sizeof *junk);
        dv_dac_desc d;
        /* sparse words look like valid tables, ranks and continuation words more often */
        for (i = 0; i < len; i++) junk[i] = tu_rng_below(r, 3) ? tu_rng_below(r, 4) : (uint32_t)tu_rng_next(r);
        d.base = tu_rng_below(r, 9);
        d.count = tu_rng_below(r, 3) ? tu_rng_below(r, 70) : (uint32_t)tu_rng_next(r);
        d.widths_lo = tu_rng_below(r, 4) ? (1 + tu_rng_below(r, 6)) | (uint32_t)tu_rng_below(r, 3) << 8
                                         : (uint32_t)tu_rng_next(r);
        d.widths_hi = tu_rng_below(r, 8) ? 0 : (uint32_t)tu_rng_next(r);
        /* usually let the self-description agree, so the deeper checks are reached */
        if (d.base >= 3 && d.base <= len && tu_rng_below(r, 4)) {
            junk[d.base - 1] = d.count;
            junk[d.base - 2] = d.widths_lo;
            junk[d.base - 3] = d.widths_hi;
        }
        if (dv_dac_validate(junk, len, d, DV_DAC_NO_BOUND, NULL, NULL, &e) == DACVOX_OK) {
            read_all(junk, d);
            accepted++;
        }
        free(junk);
    }
    CHECK(accepted > 0); /* some random structures are valid, so the read check ran */
}

int main(void)
{
    static const size_t sizes[] = {1, 2, 33, 64, 65, 97, 500, 1000};
    tu_rng r;
    unsigned s, cap, shape, cont_refused = 0, cont_total = 0;
    tu_rng_seed(&r, 4242);
    for (s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        for (shape = 0; shape < 2; shape++) {
            for (cap = 1; cap <= DV_DAC_MAX_LEVELS; cap += 3) {
                built b;
                build(&b, &r, sizes[s], cap, shape);
                flip_structure(&b, &cont_refused, &cont_total);
                flip_descriptor(&b);
                truncate_all(&b, &r);
                release(&b);
            }
        }
    }
    printf("continuation-bit flips refused: %u of %u\n", cont_refused, cont_total);
    CHECK(cont_refused * 10 > cont_total * 9);
    random_buffers(&r);
    return tu_finish("test_dac_validate");
}
