/* Choosing DAC level widths: the bit-length histogram, the Brisaboa-Ladra-Navarro dynamic
 * program over it (minimising this layout's exact size plus an optional access-cost term),
 * the plain fixed-width plan, and the exact cost of any width vector. */
#include "dac.h"
#include "util.h"

#include <math.h>
#include <string.h>

static unsigned bit_length32(uint32_t v)
{
#if defined(__GNUC__)
    return v ? 32u - (unsigned)__builtin_clz(v) : 0u;
#else
    unsigned n = 0;
    while (v) {
        n++;
        v >>= 1;
    }
    return n;
#endif
}

void dv_dac_options_defaults(dv_dac_options *opt)
{
    opt->max_levels = DV_DAC_MAX_LEVELS;
    opt->access_cost = 0.0;
}

void dv_dac_histogram_build(const uint32_t *values, size_t n, dv_dac_histogram *hist)
{
    size_t i;
    memset(hist, 0, sizeof *hist);
    hist->count = n;
    for (i = 0; i < n; i++) hist->by_length[bit_length32(values[i])]++;
}

static unsigned max_bit_length(const dv_dac_histogram *hist)
{
    unsigned len = 32;
    while (len > 0 && hist->by_length[len] == 0) len--;
    return len;
}

/* entries_beyond[s] = number of values longer than s bits (they reach a level starting at s);
 * a level starting at bit 0 holds every value, zeros included. */
static void entries_beyond(const dv_dac_histogram *hist, uint64_t out[33])
{
    int s;
    out[32] = 0;
    for (s = 31; s >= 0; s--) out[s] = out[s + 1] + hist->by_length[s + 1];
    out[0] = hist->count;
}

/* Fraction of the 32 slot phases at which a b-bit field crosses a word boundary: the same for
 * the halves of a block (32 entries from a word boundary) and for a plain level. */
static double straddle_fraction(unsigned b)
{
    unsigned j, crossing = 0;
    for (j = 0; j < 32; j++)
        if (((j * b) & 31u) + b > 32u) crossing++;
    return crossing / 32.0;
}

/* Cost of one level starting at bit `shift` with width b: its words, its offset-table word
 * (levels after the first) and the access-cost term for the entries that reach it. */
static double level_cost(const uint64_t beyond[33], unsigned shift, unsigned b, int last, double lambda)
{
    uint64_t m = beyond[shift];
    double words = (double)dv_dac_level_words(m, b, last);
    if (shift == 0) return 32.0 * words;
    return 32.0 * (words + 1.0) + lambda * (double)m;
}

static dacvox_status check_histogram(const dv_dac_histogram *hist, dacvox_error *err)
{
    if (hist->count > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "dac", DACVOX_NO_OFFSET,
                        "%llu values: a DAC holds at most 2^32 - 1", (unsigned long long)hist->count);
    return DACVOX_OK;
}

static dacvox_status check_access_cost(double access_cost, dacvox_error *err)
{
    if (!(access_cost >= 0.0) || access_cost > 1e30)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                        "access cost must be a finite number >= 0");
    return DACVOX_OK;
}

/* Fills the counts, size, cost and expected reads of already checked widths. */
static void plan_fill(const dv_dac_histogram *hist, const uint8_t *widths, unsigned levels, double lambda,
                      dv_dac_plan *plan)
{
    uint64_t beyond[33];
    unsigned l, shift = 0;
    double reads = 0.0;
    entries_beyond(hist, beyond);
    memset(plan, 0, sizeof *plan);
    plan->levels = levels;
    plan->words = DV_DAC_HEADER_WORDS;
    plan->cost = 32.0 * DV_DAC_HEADER_WORDS;
    for (l = 0; l < levels; l++) {
        unsigned b = widths[l];
        int last = l + 1 == levels;
        uint64_t m = beyond[shift];
        plan->widths[l] = (uint8_t)b;
        plan->counts[l] = m;
        plan->words += dv_dac_level_words(m, b, last) + (l > 0 ? 1u : 0u);
        plan->cost += level_cost(beyond, shift, b, last, lambda);
        /* chunk word(s), continuation word, offset-table word past level 0 */
        reads += (double)m * (1.0 + straddle_fraction(b) + (last ? 0.0 : 1.0) + (l > 0 ? 1.0 : 0.0));
        /* an entry that continues (= one stored in the next level) also reads R and, from
         * the outer quarters Q0/Q3 (half of them), the inner continuation word */
        if (l > 0) reads += 1.5 * (double)m;
        shift += b;
    }
    plan->reads = hist->count ? reads / (double)hist->count : 0.0;
}

dacvox_status dv_dac_plan_widths(const dv_dac_histogram *hist, const uint8_t *widths, unsigned levels,
                                 double access_cost, dv_dac_plan *plan, dacvox_error *err)
{
    unsigned l, sum = 0, max_len;
    dacvox_status st;
    if (!hist || !plan || (levels && !widths))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = check_histogram(hist, err)) != DACVOX_OK) return st;
    if ((st = check_access_cost(access_cost, err)) != DACVOX_OK) return st;
    if (levels > DV_DAC_MAX_LEVELS)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "%u levels: at most %d",
                        levels, DV_DAC_MAX_LEVELS);
    max_len = max_bit_length(hist);
    for (l = 0; l < levels; l++) {
        if (widths[l] < 1 || widths[l] > 32)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                            "level %u width %u: widths are 1..32", l, widths[l]);
        /* a level after the one that reaches the maximum length would be empty */
        if (l > 0 && sum >= max_len)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                            "level %u would be empty: levels before it already hold %u bits", l, sum);
        sum += widths[l];
    }
    if (sum > 32)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                        "widths sum to %u bits, more than 32", sum);
    if (sum < max_len)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                        "widths sum to %u bits but values need %u", sum, max_len);
    if (levels > 0 && hist->count == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                        "no values: a plan for an empty sequence has no levels");
    plan_fill(hist, widths, levels, access_cost, plan);
    return DACVOX_OK;
}

dacvox_status dv_dac_plan_plain(const dv_dac_histogram *hist, dv_dac_plan *plan, dacvox_error *err)
{
    uint8_t width;
    dacvox_status st;
    if (!hist || !plan) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = check_histogram(hist, err)) != DACVOX_OK) return st;
    width = (uint8_t)max_bit_length(hist);
    plan_fill(hist, &width, width ? 1u : 0u, 0.0, plan);
    return DACVOX_OK;
}

dacvox_status dv_dac_plan_optimal(const dv_dac_histogram *hist, const dv_dac_options *opt, dv_dac_plan *plan,
                                  dacvox_error *err)
{
    /* best[s][k]: least cost of storing the bits from s upwards in at most k levels;
     * depth[s][k] its number of levels (tie-break), width[s][k] the first level's width. */
    double best[33][DV_DAC_MAX_LEVELS + 1];
    unsigned depth[33][DV_DAC_MAX_LEVELS + 1];
    uint8_t width[33][DV_DAC_MAX_LEVELS + 1];
    uint8_t widths[DV_DAC_MAX_LEVELS];
    uint64_t beyond[33];
    unsigned max_len, s, k, b, levels, max_levels;
    double lambda;
    dacvox_status st;
    memset(widths, 0, sizeof widths);
    if (!hist || !opt || !plan)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = check_histogram(hist, err)) != DACVOX_OK) return st;
    if ((st = check_access_cost(opt->access_cost, err)) != DACVOX_OK) return st;
    if (opt->max_levels < 1 || opt->max_levels > DV_DAC_MAX_LEVELS)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET,
                        "max_levels %u: must be 1..%d", opt->max_levels, DV_DAC_MAX_LEVELS);
    max_len = max_bit_length(hist);
    if (max_len == 0) { /* no values, or only zeros: nothing to store */
        plan_fill(hist, widths, 0, opt->access_cost, plan);
        return DACVOX_OK;
    }
    max_levels = opt->max_levels;
    lambda = opt->access_cost;
    entries_beyond(hist, beyond);
    for (k = 0; k <= max_levels; k++) {
        best[max_len][k] = 0.0;
        depth[max_len][k] = 0;
    }
    for (s = max_len; s-- > 0;) {
        best[s][0] = HUGE_VAL;
        depth[s][0] = 0;
        for (k = 1; k <= max_levels; k++) {
            best[s][k] = HUGE_VAL;
            depth[s][k] = 0;
            width[s][k] = 0;
            for (b = max_len - s; b >= 1; b--) {
                double c;
                unsigned d;
                if (best[s + b][k - 1] == HUGE_VAL) continue;
                c = level_cost(beyond, s, b, s + b == max_len, lambda) + best[s + b][k - 1];
                d = 1 + depth[s + b][k - 1];
                if (c < best[s][k] || (c == best[s][k] && d < depth[s][k])) {
                    best[s][k] = c;
                    depth[s][k] = d;
                    width[s][k] = (uint8_t)b;
                }
            }
        }
    }
    for (s = 0, k = max_levels, levels = 0; s < max_len; k--) {
        widths[levels++] = width[s][k];
        s += width[s][k];
    }
    plan_fill(hist, widths, levels, lambda, plan);
    return DACVOX_OK;
}

dacvox_status dv_dac_choose(const uint32_t *values, size_t n, const dv_dac_options *opt, dv_dac_choice *out,
                            dacvox_error *err)
{
    dv_dac_histogram hist;
    dacvox_status st;
    if ((!values && n) || !opt || !out)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "dac", DACVOX_NO_OFFSET, "NULL argument");
    if (n > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "dac", DACVOX_NO_OFFSET,
                        "%llu values: a DAC holds at most 2^32 - 1", (unsigned long long)n);
    dv_dac_histogram_build(values, n, &hist);
    if ((st = dv_dac_plan_plain(&hist, &out->plain, err)) != DACVOX_OK) return st;
    return dv_dac_plan_optimal(&hist, opt, &out->dac, err);
}
