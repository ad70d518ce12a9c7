/* The GLSL specialisation of a blob: the #define lines with which glsl/dacvox.glsl compiles a
 * shader for what this blob uses - its leaf kind, its deepest DAC, whether any level has unique
 * children, how many inner levels its per-ray stack needs - and leaves the code (and the stack
 * entries) for the rest out. */
#include "blob_internal.h"

#include <stdio.h>
#include <string.h>

/* glsl/dacvox.glsl's DACVOX_LEAF_KIND numbers (its DVT_LEAF_*). */
enum { KIND_INLINE = 0, KIND_GEOMETRY_2 = 1, KIND_GEOMETRY_4 = 2, KIND_COLOR_2 = 3, KIND_COLOR_4 = 4 };

static unsigned leaf_kind(uint32_t flags)
{
    int side2 = ((flags & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT) == 1;
    if (!(flags & DV_BLOB_FLAG_GEOMETRY_ONLY)) return side2 ? KIND_COLOR_2 : KIND_COLOR_4;
    if (flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) return KIND_INLINE;
    return side2 ? KIND_GEOMETRY_2 : KIND_GEOMETRY_4;
}

dacvox_status dv_blob_glsl_defines(const uint32_t *words, char *text, size_t capacity, dacvox_error *err)
{
    char lines[DACVOX_GLSL_DEFINES_SIZE];
    uint32_t inner = words[DV_BLOB_HDR_INNER_LEVELS], k;
    unsigned dac_levels = 1, unique = 0;
    int n;
    /* a specialised shader places the directory records at this format's sizes; a later minor
     * may grow the header or the records, which only the generic shader (reading both sizes
     * from the blob) finds */
    if (words[DV_BLOB_HDR_HEADER_WORDS] != DV_BLOB_HEADER_WORDS ||
        words[DV_BLOB_HDR_DIR_RECORD_WORDS] != DV_BLOB_DIR_RECORD_WORDS) {
        if (capacity) text[0] = '\0';
        return DACVOX_OK;
    }
    for (k = 0; k < inner; k++) {
        uint32_t levels = dv_dac_desc_levels(dv_blob_dac_desc(words, k));
        if (levels > dac_levels) dac_levels = levels;
        if (dv_blob_record(words, k, DV_BLOB_DIR_UNIQUE)) unique = 1;
    }
    n = snprintf(lines, sizeof lines,
                 "#define DACVOX_LEAF_KIND %u\n#define DACVOX_DAC_LEVELS %u\n#define DACVOX_UNIQUE_CHILDREN %u\n"
                 "#define DACVOX_INNER_LEVELS %u\n",
                 leaf_kind(words[DV_BLOB_HDR_FLAGS]), dac_levels, unique, (unsigned)inner);
    if (n < 0 || (size_t)n >= capacity) {
        if (capacity) text[0] = '\0';
        return dv_error(err, DACVOX_ERROR_BUFFER_TOO_SMALL, "text", DACVOX_NO_OFFSET,
                        "the defines need DACVOX_GLSL_DEFINES_SIZE bytes");
    }
    memcpy(text, lines, (size_t)n + 1);
    return DACVOX_OK;
}

dacvox_status dacvox_blob_glsl_defines(const uint32_t *words, size_t num_words, char *text, size_t capacity,
                                       dacvox_error *err)
{
    dacvox_status st;
    if (!text || capacity == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "text", DACVOX_NO_OFFSET, "NULL or empty output buffer");
    text[0] = '\0';
    if ((st = dacvox_blob_validate(words, num_words, err)) != DACVOX_OK) return st;
    if ((st = dv_blob_glsl_defines(words, text, capacity, err)) != DACVOX_OK || text[0]) return st;
    return dv_error(err, DACVOX_ERROR_UNSUPPORTED, "header", DV_BLOB_HDR_HEADER_WORDS,
                    "format %u.%u with a %u-word header and %u-word directory records: this library "
                    "specialises shaders for %u and %u (use the generic shader)",
                    (unsigned)words[DV_BLOB_HDR_MAJOR], (unsigned)words[DV_BLOB_HDR_MINOR],
                    (unsigned)words[DV_BLOB_HDR_HEADER_WORDS], (unsigned)words[DV_BLOB_HDR_DIR_RECORD_WORDS],
                    DV_BLOB_HEADER_WORDS, DV_BLOB_DIR_RECORD_WORDS);
}
