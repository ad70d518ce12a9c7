/* A blob as a later minor of format 1 may lay it out: the same content behind a header grown by
 * 16 words (a 64-byte line, so every section keeps its alignment), every offset moved with it,
 * minor 1, sealed again. Readers of minor 0 must read it as far as 1.0 goes (docs/FORMAT.md
 * section 3); shaders specialised for 1.0's header size must refuse it. Header-only. */
#ifndef DACVOX_TEST_BLOB_LATER_MINOR_H
#define DACVOX_TEST_BLOB_LATER_MINOR_H

#include "blob_internal.h"
#include "blob_layout.h"

#include <stdlib.h>
#include <string.h>

#define TB_LATER_HEADER_GROWTH 16u

/* A malloc'd copy of the valid blob w (n words) with its header grown, n + 16 words in
 * *out_n; NULL when out of memory. */
static inline uint32_t *tb_later_minor(const uint32_t *w, size_t n, size_t *out_n)
{
    const uint32_t g = TB_LATER_HEADER_GROWTH, hw = w[DV_BLOB_HDR_HEADER_WORDS];
    static const unsigned HEADER_OFFSETS[] = {DV_BLOB_HDR_TOTAL_WORDS, DV_BLOB_HDR_PAYLOAD_OFFSET,
                                              DV_BLOB_HDR_PALETTE_OFFSET, DV_BLOB_HDR_MATERIALS_OFFSET,
                                              DV_BLOB_HDR_LEAVES_OFFSET};
    static const unsigned RECORD_OFFSETS[] = {DV_BLOB_DIR_RANK_BASE, DV_BLOB_DIR_UNIQUE_RANK_BASE,
                                              DV_BLOB_DIR_DAC_BASE};
    uint32_t *c = (uint32_t *)calloc(n + g, sizeof *c);
    uint32_t k, i;
    if (!c) return NULL;
    memcpy(c, w, hw * sizeof *c);
    memcpy(c + hw + g, w + hw, (n - hw) * sizeof *c); /* the new header words stay 0 */
    c[DV_BLOB_HDR_MINOR] = 1;
    c[DV_BLOB_HDR_HEADER_WORDS] = hw + g;
    for (i = 0; i < sizeof HEADER_OFFSETS / sizeof HEADER_OFFSETS[0]; i++)
        if (c[HEADER_OFFSETS[i]]) c[HEADER_OFFSETS[i]] += g; /* 0: the section is absent */
    for (k = 0; k < w[DV_BLOB_HDR_INNER_LEVELS]; k++) {
        uint32_t *rec = c + hw + g + k * w[DV_BLOB_HDR_DIR_RECORD_WORDS];
        for (i = 0; i < sizeof RECORD_OFFSETS / sizeof RECORD_OFFSETS[0]; i++)
            if (rec[RECORD_OFFSETS[i]]) rec[RECORD_OFFSETS[i]] += g;
    }
    dv_blob_seal(c, n + g);
    *out_n = n + g;
    return c;
}

#endif
