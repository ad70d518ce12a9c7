/* dacvox_blob_glsl_defines: the leaf kind of each layout, the deepest DAC, unique children and the
 * inner levels as the encoder chose them, the buffer-size contract, errors on bad blobs, and
 * UNSUPPORTED for a later minor's layout (a grown header: the specialised shader's record
 * offsets are 1.0's), which the library still reads.
 * (test_gpu_traverse traces every layout with these defines, and with less, through Mesa.) */
#include "harness.h"
#include "test_blob_common.h"
#include "test_blob_later_minor.h"

typedef struct layout {
    tb_layout lo;
    unsigned kind; /* glsl/dacvox.glsl's DACVOX_LEAF_KIND for it */
} layout;

static const layout LAYOUTS[] = {
    {{"geometry 2^3 inline masks", 1, 2, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_ALWAYS}, 0},
    {{"geometry 2^3 table", 1, 2, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_NEVER}, 1},
    {{"geometry 4^3", 1, 4, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO}, 2},
    {{"colour 2^3", 0, 2, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO}, 3},
    {{"colour 2^3 dac, no unique", 0, 2, 1, DACVOX_BLOB_NEVER, DACVOX_BLOB_AUTO}, 3},
    {{"colour 2^3 dac+unique", 0, 2, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO}, 3},
    {{"colour 4^3", 0, 4, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO}, 4},
};

/* The four numbers of the defines text; 0 when it is not exactly the four lines. */
#define DEFINES_FORMAT                                                                                                 \
    "#define DACVOX_LEAF_KIND %u\n#define DACVOX_DAC_LEVELS %u\n#define DACVOX_UNIQUE_CHILDREN %u\n"                   \
    "#define DACVOX_INNER_LEVELS %u\n"
static int parse(const char *text, unsigned *kind, unsigned *dac, unsigned *unique, unsigned *inner)
{
    char again[DACVOX_GLSL_DEFINES_SIZE];
    if (sscanf(text, DEFINES_FORMAT, kind, dac, unique, inner) != 4) return 0;
    snprintf(again, sizeof again, DEFINES_FORMAT, *kind, *dac, *unique, *inner);
    return strcmp(again, text) == 0;
}

static void check_layouts(const dacvox_voxel *v, size_t n)
{
    size_t i;
    int saw_dac = 0, saw_unique = 0, saw_no_unique = 0, depths = 0;
    int saw_inner[21] = {0};
    for (i = 0; i < sizeof LAYOUTS / sizeof LAYOUTS[0]; i++) {
        const tb_layout *lo = &LAYOUTS[i].lo;
        dacvox_blob_stats st;
        uint32_t *w = NULL;
        size_t nw = 0, k;
        char text[DACVOX_GLSL_DEFINES_SIZE];
        unsigned kind = 99, dac = 99, unique = 99, inner = 99, want_dac = 1, want_unique = 0;
        CHECK_STATUS(tb_encode_layout(v, n, lo, &w, &nw), DACVOX_OK);
        if (!w) continue;
        CHECK_STATUS(dacvox_blob_get_stats(w, nw, &st, NULL), DACVOX_OK);
        for (k = 0; k < st.inner_levels; k++) {
            if (st.level[k].dac_levels > want_dac) want_dac = st.level[k].dac_levels;
            if (st.level[k].unique) want_unique = 1;
        }
        CHECK_STATUS(dacvox_blob_glsl_defines(w, nw, text, sizeof text, NULL), DACVOX_OK);
        CHECK_MSG(parse(text, &kind, &dac, &unique, &inner), "%s: defines text '%s'", lo->name, text);
        CHECK_MSG(inner == st.inner_levels, "%s: inner levels %u, the blob has %u", lo->name, inner, st.inner_levels);
        saw_inner[inner < 21 ? inner : 0] = 1;
        CHECK_MSG(kind == LAYOUTS[i].kind, "%s: leaf kind %u, expected %u", lo->name, kind, LAYOUTS[i].kind);
        CHECK_MSG(dac == want_dac, "%s: DAC levels %u, the levels use %u", lo->name, dac, want_dac);
        CHECK_MSG(unique == want_unique, "%s: unique children %u, expected %u", lo->name, unique, want_unique);
        if (lo->unique_children == DACVOX_BLOB_NEVER) CHECK_MSG(unique == 0, "%s: unique children despite NEVER", lo->name);
        saw_dac |= dac > 1;
        saw_unique |= unique == 1;
        saw_no_unique |= unique == 0;
        /* the buffer: the text and its NUL exactly fit; one byte less does not, and leaves "" */
        {
            size_t len = strlen(text);
            char small[DACVOX_GLSL_DEFINES_SIZE];
            dacvox_error e;
            CHECK(len + 1 <= DACVOX_GLSL_DEFINES_SIZE);
            CHECK_STATUS(dacvox_blob_glsl_defines(w, nw, small, len + 1, NULL), DACVOX_OK);
            CHECK(strcmp(small, text) == 0);
            memset(small, 'x', sizeof small);
            CHECK_STATUS(dacvox_blob_glsl_defines(w, nw, small, len, &e), DACVOX_ERROR_BUFFER_TOO_SMALL);
            CHECK(small[0] == '\0');
        }
        /* a later minor's layout: read as 1.0 goes (the same voxels), but no specialisation */
        {
            dacvox_error e;
            size_t ln = 0;
            uint64_t count = 0, later_count = 0;
            dacvox_voxel *dv = NULL;
            uint32_t *later = tb_later_minor(w, nw, &ln);
            CHECK(later != NULL);
            if (later) {
                CHECK_STATUS(dacvox_blob_validate(later, ln, NULL), DACVOX_OK);
                CHECK_STATUS(dacvox_blob_decode_voxels(w, nw, NULL, &dv, &count, NULL), DACVOX_OK);
                dacvox_free(NULL, dv);
                dv = NULL;
                CHECK_STATUS(dacvox_blob_decode_voxels(later, ln, NULL, &dv, &later_count, NULL), DACVOX_OK);
                dacvox_free(NULL, dv);
                CHECK_MSG(later_count == count && count > 0, "%s: later minor decodes %llu voxels, 1.0 %llu", lo->name,
                          (unsigned long long)later_count, (unsigned long long)count);
                memset(text, 'x', sizeof text);
                CHECK_STATUS(dacvox_blob_glsl_defines(later, ln, text, sizeof text, &e), DACVOX_ERROR_UNSUPPORTED);
                CHECK(text[0] == '\0');
                CHECK_MSG(strstr(e.message, "generic shader") != NULL, "%s: message '%s'", lo->name, e.message);
                free(later);
            }
        }
        /* a damaged blob: the validator's status, and "" */
        {
            dacvox_error e;
            w[nw - 1] ^= 0x10u;
            memset(text, 'x', sizeof text);
            CHECK(dacvox_blob_glsl_defines(w, nw, text, sizeof text, &e) != DACVOX_OK);
            CHECK(text[0] == '\0');
            CHECK_STATUS(dacvox_blob_glsl_defines(w, 3, text, sizeof text, &e), DACVOX_ERROR_TRUNCATED);
        }
        dacvox_free(NULL, w);
    }
    /* the layouts above must reach every value, else this test proves less than it says */
    for (i = 1; i < 21; i++) depths += saw_inner[i];
    CHECK(saw_dac && saw_unique && saw_no_unique && depths >= 2 && !saw_inner[0]);
}

int main(void)
{
    dacvox_generator gen;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    char text[DACVOX_GLSL_DEFINES_SIZE];
    uint32_t dummy[4] = {0, 0, 0, 0};
    dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
    gen.size = 64;
    gen.seed = 3;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
    if (v) check_layouts(v, (size_t)n);
    dacvox_free(NULL, v);
    CHECK_STATUS(dacvox_blob_glsl_defines(dummy, 4, NULL, 16, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_glsl_defines(dummy, 4, text, 0, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_glsl_defines(dummy, 4, text, sizeof text, NULL), DACVOX_ERROR_NOT_BLOB);
    CHECK(text[0] == '\0');
    return tu_finish("test_blob_glsl");
}
