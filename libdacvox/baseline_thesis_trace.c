/* The thesis DAC as one buffer for the shared traversal (glsl/dacvox.glsl, DACVOX_THESIS): a
 * small header with the DAC's descriptor and the scene's box, then the DAC's words unchanged.
 * The layout is in baseline.h; the word count is predicted from the DAG so that a caller can
 * refuse a huge array before it is allocated. */
#include "baseline.h"
#include "util.h"

#include <string.h>

#define WHERE "thesis trace"

uint64_t dv_thesis_word_count(const dv_dag *dag)
{
    uint64_t words = 0;
    uint32_t d, i, c;
    int colour[256];
    if (!dag || dag->geometry_only || dag->leaf_log2 > 1 || dag->voxel_count == 0) return 0;
    memset(colour, 0, sizeof colour);
    /* every DAG node is stored once: a header and a pointer per child */
    for (d = 0; d < dag->inner_levels; d++)
        for (i = 0; i < dag->level[d].count; i++) words += 1 + dv_popcount32(dag->level[d].masks[i]);
    for (i = 0; i < dag->leaf_count; i++) {
        const uint8_t *rec = dag->leaves + (size_t)i * dag->leaf_bytes;
        if (dag->leaf_log2 == 0) {
            colour[rec[0]] = 1;
            continue;
        }
        words++; /* a 2^3 leaf becomes a node over its non-empty cells */
        for (c = 0; c < 8; c++)
            if (rec[c]) {
                words++;
                colour[rec[c]] = 1;
            }
    }
    for (c = 1; c < 256; c++) words += (uint64_t)colour[c]; /* one unit leaf per colour */
    return words;
}

dacvox_status dv_thesis_trace_build(const dv_thesis_dac *d, const dacvox_allocator *a, dv_thesis_trace *out,
                                    dacvox_error *err)
{
    uint32_t *w;
    uint64_t n;
    int k;
    memset(out, 0, sizeof *out);
    if (!d) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET, "NULL thesis DAC");
    /* L = 1 would leave the skeleton no inner level above the 2^3 leaves */
    if (d->levels == 1)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET,
                        "L = 1: build the thesis layout from a DAG with leaf side 2");
    n = DV_THESIS_TRACE_HEADER_WORDS + (d->levels ? (uint64_t)d->word_count : 0);
    if (n > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, WHERE, DACVOX_NO_OFFSET, "more than 2^32 - 1 words");
    if (!(w = (uint32_t *)dv_alloc_array(a, (size_t)n, sizeof *w)))
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, WHERE, DACVOX_NO_OFFSET, "out of memory for the trace buffer");
    memset(w, 0, DV_THESIS_TRACE_HEADER_WORDS * sizeof *w);
    if (d->levels) {
        w[DV_THESIS_TRACE_LEVELS] = d->levels;
        w[DV_THESIS_TRACE_DAC_BASE] = DV_THESIS_TRACE_HEADER_WORDS + d->desc.base;
        w[DV_THESIS_TRACE_DAC_WIDTHS_LO] = d->desc.widths_lo;
        w[DV_THESIS_TRACE_DAC_WIDTHS_HI] = d->desc.widths_hi;
        w[DV_THESIS_TRACE_DAC_COUNT] = d->desc.count;
        for (k = 0; k < 3; k++) {
            w[DV_THESIS_TRACE_ORIGIN + k] = (uint32_t)d->origin[k];
            w[DV_THESIS_TRACE_BBOX_MIN + k] = (uint32_t)d->bbox_min[k];
            w[DV_THESIS_TRACE_BBOX_MAX + k] = (uint32_t)d->bbox_max[k];
        }
        memcpy(w + DV_THESIS_TRACE_HEADER_WORDS, d->words, d->word_count * sizeof *w);
    }
    out->a = a;
    out->words = w;
    out->word_count = (size_t)n;
    out->thesis_words = d->levels ? d->desc.count : 0;
    return DACVOX_OK;
}

dacvox_status dv_thesis_trace_from_dag(const dv_dag *dag, const dacvox_allocator *a, dv_thesis_trace *out,
                                       dacvox_error *err)
{
    dv_thesis t;
    dv_thesis_dac d;
    dacvox_status s;
    memset(out, 0, sizeof *out);
    if ((s = dv_thesis_build(dag, a, &t, err)) != DACVOX_OK) return s;
    if (t.levels == 0) { /* empty: the header alone (a DAC of no values has no words to allocate) */
        memset(&d, 0, sizeof d);
        return dv_thesis_trace_build(&d, a, out, err);
    }
    s = dv_thesis_dac_build(&t, 0, a, &d, err);
    dv_thesis_free(&t);
    if (s != DACVOX_OK) return s;
    s = dv_thesis_trace_build(&d, a, out, err);
    dv_thesis_dac_free(&d);
    return s;
}

void dv_thesis_trace_free(dv_thesis_trace *t)
{
    if (!t) return;
    dv_free(t->a, t->words);
    memset(t, 0, sizeof *t);
}
