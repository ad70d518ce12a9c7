/* The width-choosing dynamic program against brute force over every width vector, on small
 * inputs: the least cost (size in bits plus the access-cost term), its number of levels,
 * and that the chosen widths achieve it. Sizes come from the layout rules re-derived here,
 * and are checked against what the writer really produces. */
#include "dac.h"
#include "harness.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Words of one level from the layout rules in docs/DAC.md: the last level is m*b packed bits;
 * the others are 128-entry blocks [Q0][C0][Q1][C1][R][C2][Q2][C3][Q3] (quarters of b words)
 * whose last one keeps every word up to C2, then the words of Q2, C3 and Q3 it uses. */
static uint64_t ref_level_words(uint64_t m, unsigned b, int last)
{
    uint64_t words = 0;
    if (last) return (m * b + 31) / 32;
    while (m >= 128) {
        words += 4 * b + 5; /* 4 quarters, 4 continuation words, R */
        m -= 128;
    }
    if (m > 0) {
        words += b + 1 + b + 1 + 1 + 1; /* Q0 C0 Q1 C1 R C2 */
        if (m > 64) words += ((m > 96 ? 32 : m - 64) * b + 31) / 32;
        if (m > 96) words += 1 + ((m - 96) * b + 31) / 32; /* C3 and Q3 */
    }
    return words;
}

typedef struct ref_cost {
    double cost;
    uint64_t words;
    unsigned levels;
} ref_cost;

/* reach[s] = values that still have bits at or above bit s (all values for s = 0). */
static ref_cost ref_evaluate(const uint64_t reach[33], const unsigned *widths, unsigned levels, double lambda)
{
    ref_cost c;
    unsigned l, shift = 0;
    c.cost = 0;
    c.words = 3 + (levels ? levels - 1 : 0); /* count, two width words, offset table */
    c.levels = levels;
    for (l = 0; l < levels; l++) {
        c.words += ref_level_words(reach[shift], widths[l], l + 1 == levels);
        if (l > 0) c.cost += lambda * (double)reach[shift];
        shift += widths[l];
    }
    c.cost += 32.0 * (double)c.words;
    return c;
}

typedef struct search {
    const uint64_t *reach;
    unsigned max_len;
    double lambda;
    ref_cost best[DV_DAC_MAX_LEVELS + 1]; /* best over vectors of at most k levels */
    unsigned widths[DV_DAC_MAX_LEVELS];
    unsigned long vectors;
} search;

static int better(ref_cost a, ref_cost b)
{
    return a.cost < b.cost || (a.cost == b.cost && a.levels < b.levels);
}

/* Every vector of widths >= 1 whose prefix before the last level stays below the maximum
 * bit length (else a level would be empty) and whose sum is max_len .. max_len + 2 (<= 32). */
static void enumerate(search *s, unsigned depth, unsigned sum)
{
    unsigned b, k;
    if (depth == DV_DAC_MAX_LEVELS || sum >= s->max_len) return;
    for (b = 1; sum + b <= 32 && sum + b <= s->max_len + 2; b++) {
        s->widths[depth] = b;
        if (sum + b >= s->max_len) {
            ref_cost c = ref_evaluate(s->reach, s->widths, depth + 1, s->lambda);
            s->vectors++;
            for (k = depth + 1; k <= DV_DAC_MAX_LEVELS; k++)
                if (better(c, s->best[k])) s->best[k] = c;
        } else {
            enumerate(s, depth + 1, sum + b);
        }
    }
}

static void check_sequence(const uint32_t *v, size_t n, double lambda)
{
    uint64_t reach[33];
    unsigned s, k, max_len = 0, l;
    size_t i;
    search se;
    dv_dac_histogram h;
    dacvox_error e;
    for (s = 0; s <= 32; s++) {
        reach[s] = 0;
        for (i = 0; i < n; i++)
            if (s == 0 || (s < 32 && (v[i] >> s) != 0)) reach[s]++;
    }
    for (i = 0; i < n; i++)
        while (max_len < 32 && (v[i] >> max_len) != 0) max_len++;
    memset(&se, 0, sizeof se);
    se.reach = reach;
    se.max_len = max_len;
    se.lambda = lambda;
    for (k = 0; k <= DV_DAC_MAX_LEVELS; k++) se.best[k].cost = HUGE_VAL;
    if (max_len > 0) enumerate(&se, 0, 0);
    else for (k = 0; k <= DV_DAC_MAX_LEVELS; k++) se.best[k] = ref_evaluate(reach, se.widths, 0, lambda);

    dv_dac_histogram_build(v, n, &h);
    for (k = 1; k <= DV_DAC_MAX_LEVELS; k++) {
        dv_dac_options opt;
        dv_dac_plan p;
        unsigned widths[DV_DAC_MAX_LEVELS];
        ref_cost mine;
        dv_dac_options_defaults(&opt);
        opt.max_levels = k;
        opt.access_cost = lambda;
        CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &p, &e), DACVOX_OK);
        for (l = 0; l < p.levels; l++) widths[l] = p.widths[l];
        mine = ref_evaluate(reach, widths, p.levels, lambda);
        CHECK_MSG(fabs(mine.cost - se.best[k].cost) <= 1e-9 * (1.0 + se.best[k].cost),
                  "n=%zu W=%u cap=%u lambda=%g: DP widths cost %.3f, brute force %.3f", n, max_len, k, lambda,
                  mine.cost, se.best[k].cost);
        CHECK_MSG(p.levels == se.best[k].levels, "n=%zu cap=%u lambda=%g: DP %u levels, brute force %u", n, k,
                  lambda, p.levels, se.best[k].levels);
        CHECK(p.levels <= k && mine.words == p.words);
        CHECK(fabs(p.cost - mine.cost) <= 1e-9 * (1.0 + mine.cost));
        for (l = 0, s = 0; l < p.levels; s += p.widths[l], l++) CHECK(p.counts[l] == reach[s]);
        /* the writer's real extent equals the size the DP optimised */
        if (k == DV_DAC_MAX_LEVELS || k == 1) {
            uint32_t *buf = (uint32_t *)malloc(((size_t)p.words + 1) * sizeof *buf);
            dv_dac_desc d;
            size_t first, extent;
            CHECK_STATUS(dv_dac_serialize(v, n, &p, buf, (size_t)p.words, 0, &d, &e), DACVOX_OK);
            CHECK_STATUS(dv_dac_validate(buf, (size_t)p.words, d, DV_DAC_NO_BOUND, &first, &extent, &e), DACVOX_OK);
            CHECK(first == 0 && extent == p.words);
            free(buf);
        }
        if (k == 1 && max_len > 0) { /* one level = the plain array */
            dv_dac_plan plain;
            CHECK_STATUS(dv_dac_plan_plain(&h, &plain, &e), DACVOX_OK);
            CHECK(plain.levels == 1 && plain.widths[0] == max_len && plain.words == p.words);
        }
    }
}

/* Mean 32-bit reads per access over every index, counted from the layout: per level the
 * continuation word (not on the last level) and the one or two words the chunk covers; if the
 * entry continues, R and, from the outer quarters, the inner continuation word; past level 0
 * one offset-table word. An entry's index in level l is the number of earlier values that
 * reach level l. */
static double counted_reads(const uint32_t *v, size_t n, const dv_dac_plan *p)
{
    uint64_t at[DV_DAC_MAX_LEVELS] = {0}, reads = 0;
    size_t i;
    for (i = 0; i < n; i++) {
        unsigned l, shift = 0;
        for (l = 0; l < p->levels; l++) {
            unsigned b = p->widths[l], k = (unsigned)(at[l] % 32), q = (unsigned)(at[l] / 32 % 4);
            int last = l + 1 == p->levels;
            int more = !last && (v[i] >> (shift + b)) != 0;
            at[l]++;
            reads += (l > 0) + (((k * b) % 32) + b > 32 ? 2 : 1) + !last;
            if (more) reads += 1 + (q == 0 || q == 3);
            if (!more) break;
            shift += b;
        }
    }
    return n ? (double)reads / (double)n : 0.0;
}

int main(void)
{
    static const double lambdas[] = {0.0, 0.5, 3.0, 40.0};
    tu_rng r;
    unsigned t, li;
    uint32_t *v = (uint32_t *)malloc(4000 * sizeof *v);
    tu_rng_seed(&r, 31337);
    for (t = 0; t < 160; t++) {
        size_t n = t < 8 ? t : tu_rng_below(&r, 4000), i;
        unsigned w = 1 + tu_rng_below(&r, 14), shape = t % 4;
        for (i = 0; i < n; i++) {
            uint32_t x = (uint32_t)(tu_rng_next(&r) >> 32) >> (32 - w);
            /* uniform, bit-length-uniform, mostly small, and mostly large */
            if (shape == 1) x >>= tu_rng_below(&r, w + 1);
            if (shape == 2) x = tu_rng_below(&r, 16) ? x >> (w / 2 + 1) : x;
            if (shape == 3) x |= 1u << (w - 1);
            v[i] = x;
        }
        for (li = 0; li < sizeof lambdas / sizeof lambdas[0]; li++) check_sequence(v, n, lambdas[li]);
    }
    /* a huge access cost leaves one level, a zero one never loses to it */
    {
        dv_dac_histogram h;
        dv_dac_options opt;
        dv_dac_plan p, plain;
        dacvox_error e;
        size_t i;
        for (i = 0; i < 4000; i++) v[i] = tu_rng_below(&r, 50) ? tu_rng_below(&r, 8) : (uint32_t)tu_rng_next(&r);
        dv_dac_histogram_build(v, 4000, &h);
        dv_dac_options_defaults(&opt);
        opt.access_cost = 1e9;
        CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &p, &e), DACVOX_OK);
        CHECK(p.levels == 1);
        opt.access_cost = 0;
        CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &p, &e), DACVOX_OK);
        CHECK_STATUS(dv_dac_plan_plain(&h, &plain, &e), DACVOX_OK);
        CHECK(p.levels > 1 && p.words < plain.words / 2);
        /* expected reads: one word for an unstraddled plain level; more for the DAC; the
         * plan's estimate (uniform phases) against the reads counted index by index */
        CHECK(plain.reads >= 1.0 && plain.reads < 2.0 && p.reads > plain.reads);
        CHECK(fabs(counted_reads(v, 4000, &plain) - plain.reads) < 0.02 * plain.reads);
        CHECK_MSG(fabs(counted_reads(v, 4000, &p) - p.reads) < 0.03 * p.reads, "reads: plan %.3f, counted %.3f",
                  p.reads, counted_reads(v, 4000, &p));
        for (i = 0; i < 4000; i++) v[i] = (uint32_t)(tu_rng_next(&r) >> 32) >> tu_rng_below(&r, 32);
        dv_dac_histogram_build(v, 4000, &h);
        opt.max_levels = 5;
        CHECK_STATUS(dv_dac_plan_optimal(&h, &opt, &p, &e), DACVOX_OK);
        CHECK_MSG(fabs(counted_reads(v, 4000, &p) - p.reads) < 0.03 * p.reads, "reads: plan %.3f, counted %.3f",
                  p.reads, counted_reads(v, 4000, &p));
    }
    free(v);
    return tu_finish("test_dac_dp");
}
