/* DAC round trip against the plain input array: many value distributions, adversarial
 * sequences and lengths, every level cap 1..8, optimal, plain and arbitrary width vectors,
 * placement inside a larger buffer, and argument/limit errors. Reads go to exact-size heap
 * buffers so ASan catches any read outside the structure. */
#include "dac.h"
#include "harness.h"

#include <stdlib.h>
#include <string.h>

#define CANARY 0xA5A5F00Du
#define N_DISTRIBUTIONS 12

static const size_t lengths[] = {0, 1, 2, 31, 32, 33, 63, 64, 65, 1000, 100000};

/* Zipf-like with exponent 1: P(v >= k) ~ 1/(k+1), from one uniform draw, integers only. */
static uint32_t zipf(tu_rng *r, uint32_t range)
{
    uint32_t u = (uint32_t)(tu_rng_next(r) >> 32) | 1u;
    uint32_t v = (UINT32_MAX / u) - 1u;
    return range ? v % range : v;
}

static void fill(tu_rng *r, uint32_t *v, size_t n, unsigned dist)
{
    size_t i;
    uint32_t acc = 0;
    unsigned k = 1 + tu_rng_below(r, 31);
    for (i = 0; i < n; i++) {
        uint32_t x = (uint32_t)(tu_rng_next(r) >> 32);
        switch (dist) {
        case 0: v[i] = x; break;                                        /* uniform 32-bit */
        case 1: v[i] = x >> (32 - k); break;                            /* uniform k-bit */
        case 2: v[i] = x >> tu_rng_below(r, 32); break;                 /* geometric-ish bit length */
        case 3: v[i] = zipf(r, 0); break;                               /* Zipf, unbounded */
        case 4: v[i] = zipf(r, 50000); break;                           /* Zipf over a level of 50000 */
        case 5: acc += tu_rng_below(r, 1000); v[i] = acc; break;        /* sorted ascending */
        case 6: v[i] = 0; break;                                        /* all zeros */
        case 7: v[i] = 0xFFFFFFFFu; break;                              /* all max */
        case 8: v[i] = 1u << tu_rng_below(r, 32); break;                /* powers of two */
        case 9: v[i] = (i & 1) ? 0xFFFFFFFFu : 0; break;                /* alternating extremes */
        case 10: v[i] = tu_rng_below(r, 1000) ? (x & 15u) : x; break;   /* small with rare outliers */
        default: v[i] = (uint32_t)(n - i); break;                       /* sorted descending */
        }
    }
}

/* Serialises with `plan` at `pos` in a canary buffer, then into an exact-size buffer, and
 * decodes every value of both. */
static void round_trip(const uint32_t *v, size_t n, const dv_dac_plan *plan, size_t pos, const char *what)
{
    size_t cap = pos + (size_t)plan->words + 3, i, first = 0, extent = 0;
    uint32_t *buf = (uint32_t *)malloc(cap * sizeof *buf);
    uint32_t *exact = (uint32_t *)malloc((size_t)plan->words * sizeof *exact);
    uint32_t maxv = 0, words4[DV_DAC_DESC_WORDS];
    dv_dac_desc d, d0;
    dacvox_error e;
    int failures = tu_failures;
    for (i = 0; i < cap; i++) buf[i] = CANARY;
    CHECK_STATUS(dv_dac_serialize(v, n, plan, buf, cap, pos, &d, &e), DACVOX_OK);
    for (i = 0; i < pos; i++) CHECK(buf[i] == CANARY);
    for (i = pos + (size_t)plan->words; i < cap; i++) CHECK(buf[i] == CANARY);
    CHECK(d.count == n && dv_dac_desc_levels(d) == plan->levels);
    for (i = 0; i < plan->levels; i++) CHECK(dv_dac_desc_width(d, (uint32_t)i) == plan->widths[i]);
    dv_dac_desc_to_words(d, words4);
    d0 = dv_dac_desc_from_words(words4);
    CHECK(!memcmp(&d0, &d, sizeof d));
    /* validate first: a writer bug then fails here instead of sending the reader astray */
    CHECK_STATUS(dv_dac_validate(buf, cap, d, DV_DAC_NO_BOUND, &first, &extent, &e), DACVOX_OK);
    if (tu_failures != failures) {
        fprintf(stderr, "%s n=%zu: %s\n", what, n, e.message);
        free(exact);
        free(buf);
        return;
    }
    CHECK(first == pos && extent == plan->words);
    for (i = 0; i < n; i++) {
        uint32_t got = dv_dac_get(buf, d, (uint32_t)i);
        if (got != v[i]) {
            CHECK_MSG(0, "%s n=%zu levels=%u: value %zu is %u, expected %u", what, n, plan->levels, i, got, v[i]);
            break;
        }
        if (v[i] > maxv) maxv = v[i];
    }
    if (n) {
        CHECK_STATUS(dv_dac_validate(buf, cap, d, (uint64_t)maxv + 1, NULL, NULL, &e), DACVOX_OK);
        CHECK_STATUS(dv_dac_validate(buf, cap, d, maxv, NULL, NULL, &e), DACVOX_ERROR_INVALID_BLOB);
    }

    CHECK_STATUS(dv_dac_serialize(v, n, plan, exact, (size_t)plan->words, 0, &d, &e), DACVOX_OK);
    CHECK_STATUS(dv_dac_validate(exact, (size_t)plan->words, d, DV_DAC_NO_BOUND, NULL, NULL, &e), DACVOX_OK);
    for (i = 0; i < n && tu_failures == failures; i++)
        if (dv_dac_get(exact, d, (uint32_t)i) != v[i]) {
            CHECK_MSG(0, "%s exact buffer n=%zu: value %zu differs", what, n, i);
            break;
        }
    free(exact);
    free(buf);
}

static uint32_t max_bits(const uint32_t *v, size_t n)
{
    uint32_t m = 0, i, bits = 0;
    for (i = 0; i < n; i++) m |= v[i];
    while (m) {
        bits++;
        m >>= 1;
    }
    return bits;
}

/* A random valid width vector: random cuts of [0, W), the last level possibly wider. */
static unsigned random_widths(tu_rng *r, unsigned w, uint8_t *widths)
{
    unsigned levels = 0, s = 0;
    if (w == 0) {
        if (tu_rng_below(r, 2)) return 0;
        widths[0] = (uint8_t)(1 + tu_rng_below(r, 32));
        return 1;
    }
    while (s < w) {
        unsigned left = w - s, b;
        if (levels == DV_DAC_MAX_LEVELS - 1) b = left;
        else b = 1 + tu_rng_below(r, left < 12 ? left : 12);
        if (s + b >= w) b = left + tu_rng_below(r, 33 - w); /* the last level may be wider */
        widths[levels++] = (uint8_t)b;
        s += b;
    }
    return levels;
}

static void test_round_trips(void)
{
    tu_rng r;
    unsigned dist, cap, li, t;
    tu_rng_seed(&r, 2024);
    for (dist = 0; dist < N_DISTRIBUTIONS; dist++) {
        for (li = 0; li < sizeof lengths / sizeof lengths[0]; li++) {
            size_t n = lengths[li];
            uint32_t *v = (uint32_t *)malloc((n ? n : 1) * sizeof *v);
            uint32_t w;
            dv_dac_choice ch;
            dacvox_error e;
            fill(&r, v, n, dist);
            w = max_bits(v, n);
            for (cap = 1; cap <= DV_DAC_MAX_LEVELS; cap++) {
                dv_dac_options opt;
                dv_dac_options_defaults(&opt);
                opt.max_levels = cap;
                CHECK_STATUS(dv_dac_choose(v, n, &opt, &ch, &e), DACVOX_OK);
                CHECK(ch.dac.levels <= cap && ch.dac.words <= ch.plain.words);
                round_trip(v, n, &ch.dac, tu_rng_below(&r, 9), "optimal");
            }
            /* plain: one level of the maximum width, n*W bits rounded up to words */
            CHECK(ch.plain.levels == (w ? 1u : 0u) && ch.plain.words == 3 + ((uint64_t)n * w + 31) / 32);
            round_trip(v, n, &ch.plain, tu_rng_below(&r, 9), "plain");
            for (t = 0; t < (n > 1000 ? 3u : 12u); t++) {
                dv_dac_histogram h;
                dv_dac_plan p;
                uint8_t widths[DV_DAC_MAX_LEVELS];
                unsigned levels = random_widths(&r, w, widths);
                dv_dac_histogram_build(v, n, &h);
                if (n == 0) levels = 0;
                CHECK_STATUS(dv_dac_plan_widths(&h, widths, levels, 0.0, &p, &e), DACVOX_OK);
                round_trip(v, n, &p, tu_rng_below(&r, 9), "widths");
            }
            free(v);
        }
    }
}

/* Every width 1..32 as a first level over full 32-bit values, so every straddle phase of a
 * chunk and every block half is exercised at every level position. */
static void test_every_width(void)
{
    tu_rng r;
    uint32_t v[300];
    unsigned b, b2;
    dacvox_error e;
    tu_rng_seed(&r, 7);
    fill(&r, v, 300, 0);
    v[17] = 0xFFFFFFFFu;
    for (b = 1; b <= 32; b++) {
        for (b2 = 0; b + b2 < 32; b2 += 5) {
            dv_dac_histogram h;
            dv_dac_plan p;
            uint8_t widths[3];
            unsigned levels = 0;
            widths[levels++] = (uint8_t)b;
            if (b2) widths[levels++] = (uint8_t)b2;
            if (b + b2 < 32) widths[levels++] = (uint8_t)(32 - b - b2);
            dv_dac_histogram_build(v, 300, &h);
            CHECK_STATUS(dv_dac_plan_widths(&h, widths, levels, 0.0, &p, &e), DACVOX_OK);
            round_trip(v, 300, &p, b, "every width");
        }
        if (b == 32) {
            dv_dac_histogram h;
            dv_dac_plan p;
            uint8_t w32 = 32;
            dv_dac_histogram_build(v, 300, &h);
            CHECK_STATUS(dv_dac_plan_widths(&h, &w32, 1, 0.0, &p, &e), DACVOX_OK);
            round_trip(v, 300, &p, 1, "width 32");
        }
    }
}

static void test_errors(void)
{
    uint32_t v[100], buf[400];
    dv_dac_histogram h;
    dv_dac_plan p, q;
    dv_dac_options opt;
    dv_dac_desc d;
    dacvox_error e;
    uint8_t widths[DV_DAC_MAX_LEVELS];
    size_t i;
    for (i = 0; i < 100; i++) v[i] = (uint32_t)(i * 37u);
    dv_dac_histogram_build(v, 100, &h);
    dv_dac_options_defaults(&opt);
    CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &p, &e), DACVOX_OK);
    for (i = 0; i < 400; i++) buf[i] = CANARY;

    /* too small, beyond 2^32, a plan for other values: refused, nothing written */
    CHECK_STATUS(dv_dac_serialize(v, 100, &p, buf, (size_t)p.words - 1, 0, &d, &e), DACVOX_ERROR_BUFFER_TOO_SMALL);
    CHECK_STATUS(dv_dac_serialize(v, 100, &p, buf, SIZE_MAX, (size_t)UINT32_MAX - 2, &d, &e), DACVOX_ERROR_LIMIT);
    {   /* a structure of just its 3 self-description words must still leave base below 2^32 */
        dv_dac_histogram hz;
        dv_dac_plan pz;
        dv_dac_histogram_build(v, 0, &hz);
        CHECK_STATUS(dv_dac_plan_plain(&hz, &pz, &e), DACVOX_OK);
        CHECK_STATUS(dv_dac_serialize(v, 0, &pz, buf, SIZE_MAX, (size_t)UINT32_MAX - 2, &d, &e), DACVOX_ERROR_LIMIT);
    }
    v[3] = 0xFFFFFFu;
    CHECK_STATUS(dv_dac_serialize(v, 100, &p, buf, 400, 0, &d, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    v[3] = 3 * 37;
    CHECK_STATUS(dv_dac_serialize(v, 99, &p, buf, 400, 0, &d, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(e.message[0] != '\0');
    for (i = 0; i < 400; i++) CHECK(buf[i] == CANARY);
    if (sizeof(size_t) > 4) {
        dv_dac_choice ch;
        CHECK_STATUS(dv_dac_choose(v, (size_t)UINT32_MAX + 1, &opt, &ch, &e), DACVOX_ERROR_LIMIT);
        CHECK_STATUS(dv_dac_serialize(v, (size_t)UINT32_MAX + 1, &p, buf, 400, 0, &d, &e), DACVOX_ERROR_LIMIT);
    }

    /* options and width vectors */
    opt.max_levels = 0;
    CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    opt.max_levels = DV_DAC_MAX_LEVELS + 1;
    CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    opt.max_levels = 2;
    opt.access_cost = -1.0;
    CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    /* values of this histogram need 12 bits (99 * 37 = 3663) */
    dv_dac_histogram_build(v, 100, &h);
    widths[0] = 4; widths[1] = 4;
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 2, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT); /* too few bits */
    widths[0] = 12; widths[1] = 4;
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 2, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT); /* empty level */
    widths[0] = 0;
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 1, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    widths[0] = 33;
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 1, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    widths[0] = 6; widths[1] = 27;
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 2, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT); /* > 32 bits */
    memset(widths, 1, sizeof widths);
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, DV_DAC_MAX_LEVELS + 1, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    widths[0] = 12;
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 1, 0.0, &q, &e), DACVOX_OK);
    /* empty sequence: only the plan with no level */
    dv_dac_histogram_build(v, 0, &h);
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 1, 0.0, &q, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dv_dac_plan_widths(&h, widths, 0, 0.0, &q, &e), DACVOX_OK);
    CHECK(q.words == 3 && q.levels == 0);
}

int main(void)
{
    test_round_trips();
    test_every_width();
    test_errors();
    return tu_finish("test_dac");
}
