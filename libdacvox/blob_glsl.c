/* The GLSL specialisation of a blob: the #define lines with which glsl/dacvox.glsl compiles a
 * shader for what this blob uses - its leaf kind, its deepest DAC, whether any level has unique
 * children - and leaves the code for the rest out. */
#include "blob_internal.h"

#include <stdio.h>
#include <string.h>

/* glsl/dacvox.glsl's DACVOX_LEAF_KIND numbers (its DVT_LEAF_*). */
enum { KIND_INLINE = 0, KIND_GEOMETRY_2 = 1, KIND_GEOMETRY_4 = 2, KIND_COLOR_2 = 3, KIND_COLOR_4 = 4 };

dacvox_status dacvox_blob_glsl_defines(const uint32_t *words, size_t num_words, char *text, size_t capacity,
                                       dacvox_error *err)
{
    dacvox_blob_stats s;
    char lines[DACVOX_GLSL_DEFINES_SIZE];
    unsigned kind, dac_levels = 1, unique = 0, k;
    dacvox_status st;
    int n;
    if (!text || capacity == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "text", DACVOX_NO_OFFSET, "NULL or empty output buffer");
    text[0] = '\0';
    if ((st = dacvox_blob_get_stats(words, num_words, &s, err)) != DACVOX_OK) return st;
    if (s.geometry_only) kind = s.leaf_masks_inline ? KIND_INLINE : s.leaf_side == 2 ? KIND_GEOMETRY_2 : KIND_GEOMETRY_4;
    else kind = s.leaf_side == 2 ? KIND_COLOR_2 : KIND_COLOR_4;
    for (k = 0; k < s.inner_levels; k++) {
        if (s.level[k].dac_levels > dac_levels) dac_levels = s.level[k].dac_levels;
        if (s.level[k].unique) unique = 1;
    }
    n = snprintf(lines, sizeof lines,
                 "#define DACVOX_LEAF_KIND %u\n#define DACVOX_DAC_LEVELS %u\n#define DACVOX_UNIQUE_CHILDREN %u\n", kind,
                 dac_levels, unique);
    if (n < 0 || (size_t)n >= capacity)
        return dv_error(err, DACVOX_ERROR_BUFFER_TOO_SMALL, "text", DACVOX_NO_OFFSET,
                        "the defines need DACVOX_GLSL_DEFINES_SIZE bytes");
    memcpy(text, lines, (size_t)n + 1);
    return DACVOX_OK;
}
