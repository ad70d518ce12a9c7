/* The encoder's cost model: for each pointer sequence, plain or DAC and which widths.
 *
 * Objective, in bits: 32 * words + read_cost * count * reads, where reads is the plan's exact
 * expected number of 32-bit reads per uniformly random access (dv_dac_plan.reads). The
 * candidates are the plain array and the DAC dynamic program's optimum for every level cap
 * 2..dac_max_levels, each under two access-cost weights (0: smallest; 3 * read_cost: the DP's
 * own per-entry term, as an entry stored past level 0 costs about three more reads), so the
 * choice is made on the true objective among plans that are each optimal for some trade-off. */
#include "blob_internal.h"

#include <string.h>

void dacvox_blob_options_defaults(dacvox_blob_options *options)
{
    if (!options) return;
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
    options->read_cost = DACVOX_BLOB_DEFAULT_READ_COST;
    options->dac_max_levels = DV_DAC_MAX_LEVELS;
}

dacvox_status dv_blob_check_options(const dacvox_blob_options *options, dacvox_blob_options *out,
                                    dacvox_error *err)
{
    if (!options) {
        dacvox_blob_options_defaults(out);
        return DACVOX_OK;
    }
    if (options->struct_size < sizeof *options)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.struct_size is %lu, expected %lu (use dacvox_blob_options_defaults)",
                        (unsigned long)options->struct_size, (unsigned long)sizeof *options);
    if (!(options->read_cost >= 0.0) || options->read_cost > 1e9)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.read_cost must be a finite number >= 0 (and at most 1e9)");
    if (options->dac_max_levels < 1 || options->dac_max_levels > DV_DAC_MAX_LEVELS)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.dac_max_levels is %lu; it must be 1..%d", (unsigned long)options->dac_max_levels,
                        DV_DAC_MAX_LEVELS);
    if (options->force_plain && options->force_dac)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.force_plain and options.force_dac exclude each other");
    if ((unsigned)options->unique_children > (unsigned)DACVOX_BLOB_ALWAYS ||
        (unsigned)options->leaf_masks_inline > (unsigned)DACVOX_BLOB_ALWAYS)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.unique_children and options.leaf_masks_inline must be AUTO, NEVER or ALWAYS");
    if (options->allocator && (!options->allocator->alloc || !options->allocator->free))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.allocator must set both alloc and free");
    *out = *options;
    out->struct_size = sizeof *out;
    return DACVOX_OK;
}

static double objective(const dv_dac_plan *plan, double read_cost, uint64_t count)
{
    return 32.0 * (double)plan->words + read_cost * (double)count * plan->reads;
}

dacvox_status dv_blob_choose_plan(const dv_dac_histogram *hist, const dacvox_blob_options *options,
                                  dv_dac_plan *plan, double *cost, dacvox_error *err)
{
    static const double weights[2] = {0.0, 3.0};
    dv_dac_options dp;
    dv_dac_plan cand;
    double best, c;
    unsigned cap, w;
    dacvox_status st;
    if ((st = dv_dac_plan_plain(hist, plan, err)) != DACVOX_OK) return st;
    best = objective(plan, options->read_cost, hist->count);
    if (options->force_plain) {
        *cost = best;
        return DACVOX_OK;
    }
    if (options->force_dac) {
        dp.max_levels = DV_DAC_MAX_LEVELS;
        dp.access_cost = 0.0;
        if ((st = dv_dac_plan_optimal(hist, &dp, plan, err)) != DACVOX_OK) return st;
        *cost = objective(plan, options->read_cost, hist->count);
        return DACVOX_OK;
    }
    for (cap = 2; cap <= options->dac_max_levels; cap++)
        for (w = 0; w < 2; w++) {
            dp.max_levels = cap;
            dp.access_cost = weights[w] * options->read_cost;
            if ((st = dv_dac_plan_optimal(hist, &dp, &cand, err)) != DACVOX_OK) return st;
            c = objective(&cand, options->read_cost, hist->count);
            /* strictly better only: ties keep the earlier, simpler plan */
            if (c < best) {
                best = c;
                *plan = cand;
            }
        }
    *cost = best;
    return DACVOX_OK;
}
