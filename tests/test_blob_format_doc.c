/* docs/FORMAT.md against the code: every #define of libdacvox/blob_layout.h is mirrored here
 * (so a new constant must be added on purpose), every mirrored constant appears in a table row
 * of FORMAT.md with its value in the first column, every DV_BLOB_ name the document's tables
 * use exists with that value, and the worked example's hex words are what the encoder writes
 * for the scene the document describes. */
#include "harness.h"
#include "blob_layout.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

typedef struct constant {
    const char *name;
    unsigned long value;
    int in_doc;
} constant;

#define C(x) {#x, (unsigned long)(x), 0}
static constant mirror[] = {
    C(DV_BLOB_MAGIC0), C(DV_BLOB_MAGIC1), C(DV_BLOB_MAJOR), C(DV_BLOB_MINOR),
    C(DV_BLOB_HDR_MAGIC0), C(DV_BLOB_HDR_MAGIC1), C(DV_BLOB_HDR_MAJOR), C(DV_BLOB_HDR_MINOR),
    C(DV_BLOB_HDR_HEADER_WORDS), C(DV_BLOB_HDR_TOTAL_WORDS), C(DV_BLOB_HDR_FLAGS), C(DV_BLOB_HDR_LEVELS),
    C(DV_BLOB_HDR_INNER_LEVELS), C(DV_BLOB_HDR_LEAF_COUNT), C(DV_BLOB_HDR_ORIGIN), C(DV_BLOB_HDR_BBOX_MIN),
    C(DV_BLOB_HDR_BBOX_MAX), C(DV_BLOB_HDR_VOXELS_LO), C(DV_BLOB_HDR_VOXELS_HI), C(DV_BLOB_HDR_DIR_RECORD_WORDS),
    C(DV_BLOB_HDR_PAYLOAD_OFFSET), C(DV_BLOB_HDR_PALETTE_OFFSET), C(DV_BLOB_HDR_PALETTE_WORDS),
    C(DV_BLOB_HDR_MATERIALS_OFFSET), C(DV_BLOB_HDR_MATERIAL_COUNT), C(DV_BLOB_HDR_MATERIAL_WORDS),
    C(DV_BLOB_HDR_LEAVES_OFFSET), C(DV_BLOB_HDR_LEAVES_WORDS), C(DV_BLOB_HDR_HEADER_CRC), C(DV_BLOB_HDR_PAYLOAD_CRC),
    C(DV_BLOB_HEADER_WORDS),
    C(DV_BLOB_FLAG_GEOMETRY_ONLY), C(DV_BLOB_FLAG_LEAF_LOG2_MASK), C(DV_BLOB_FLAG_LEAF_LOG2_SHIFT),
    C(DV_BLOB_FLAG_CHECKSUMS), C(DV_BLOB_FLAG_LEAF_MASKS_INLINE), C(DV_BLOB_FLAGS_KNOWN),
    C(DV_BLOB_DIR_NODES), C(DV_BLOB_DIR_POINTERS), C(DV_BLOB_DIR_TARGETS), C(DV_BLOB_DIR_SHARED),
    C(DV_BLOB_DIR_UNIQUE), C(DV_BLOB_DIR_RANK_BASE), C(DV_BLOB_DIR_UNIQUE_RANK_BASE), C(DV_BLOB_DIR_ENCODING),
    C(DV_BLOB_DIR_DAC_BASE), C(DV_BLOB_DIR_DAC_WIDTHS_LO), C(DV_BLOB_DIR_DAC_WIDTHS_HI), C(DV_BLOB_DIR_RECORD_WORDS),
    C(DV_BLOB_ENCODING_PLAIN), C(DV_BLOB_ENCODING_DAC),
    C(DV_BLOB_LINE_WORDS), C(DV_BLOB_PALETTE_WORDS),
    C(DV_BLOB_MAT_INDEX), C(DV_BLOB_MAT_TYPE), C(DV_BLOB_MAT_WEIGHT), C(DV_BLOB_MAT_ROUGH), C(DV_BLOB_MAT_SPEC),
    C(DV_BLOB_MAT_IOR), C(DV_BLOB_MAT_ATT), C(DV_BLOB_MAT_FLUX), C(DV_BLOB_MAT_EMIT), C(DV_BLOB_MAT_LDR),
    C(DV_BLOB_MAT_METAL), C(DV_BLOB_MAT_ALPHA), C(DV_BLOB_MAT_TRANS), C(DV_BLOB_MAT_RESERVED),
    C(DV_BLOB_MATERIAL_WORDS), C(DV_BLOB_MAT_TYPE_MAX),
};
#define MIRRORED (sizeof mirror / sizeof mirror[0])

static constant *find(const char *name, size_t len)
{
    size_t i;
    for (i = 0; i < MIRRORED; i++)
        if (strlen(mirror[i].name) == len && !strncmp(mirror[i].name, name, len)) return &mirror[i];
    return NULL;
}

static char *read_text(const char *rel)
{
    char path[1024];
    size_t n;
    char *t;
    snprintf(path, sizeof path, "%s/../../%s", DACVOX_TEST_DATA_DIR, rel);
    t = (char *)tu_read_file(path, &n);
    if (t) t[n] = '\0';
    return t;
}

/* Every "#define DV_BLOB_X value" of the header is mirrored, with the same value. */
static void header_mirrored(const char *h)
{
    const char *p = h;
    unsigned defines = 0;
    while ((p = strstr(p, "#define DV_BLOB_")) != NULL) {
        const char *name = p + 8, *end = name;
        constant *c;
        while (isalnum((unsigned char)*end) || *end == '_') end++;
        c = find(name, (size_t)(end - name));
        CHECK_MSG(c != NULL, "blob_layout.h defines %.*s, which this test does not mirror", (int)(end - name), name);
        if (c) CHECK_MSG(strtoul(end, NULL, 0) == c->value, "%s: header text and compiled value differ", c->name);
        defines++;
        p = end;
    }
    CHECK_MSG(defines == MIRRORED, "blob_layout.h has %u DV_BLOB_ defines, the mirror %u", defines, (unsigned)MIRRORED);
}

/* Table rows "| value | ... `DV_BLOB_X` ... |": the value is the first cell. */
static void doc_tables(const char *doc)
{
    const char *line = doc;
    while (*line) {
        const char *eol = strchr(line, '\n');
        size_t len = eol ? (size_t)(eol - line) : strlen(line);
        if (len > 2 && line[0] == '|' && (isdigit((unsigned char)line[2]))) {
            char *after;
            unsigned long value = strtoul(line + 2, &after, 0);
            const char *tick = line;
            while ((tick = memchr(tick, '`', len - (size_t)(tick - line))) != NULL && tick < line + len) {
                const char *name = tick + 1, *end = name;
                while (end < line + len && *end != '`') end++;
                if (end - name > 8 && !strncmp(name, "DV_BLOB_", 8)) {
                    constant *c = find(name, (size_t)(end - name));
                    CHECK_MSG(c != NULL, "FORMAT.md names %.*s, which blob_layout.h does not define", (int)(end - name),
                              name);
                    if (c) {
                        CHECK_MSG(c->value == value, "FORMAT.md gives %s = %lu, blob_layout.h %lu", c->name, value,
                                  c->value);
                        c->in_doc = 1;
                    }
                }
                tick = end + 1;
                if (tick >= line + len) break;
            }
        }
        line += len + (eol ? 1 : 0);
    }
}

/* The example block's words, "NNNN: hex hex ...", against the encoder's blob of its scene. */
static void worked_example(const char *doc)
{
    const dacvox_voxel cells[4] = {
        {0, 0, 0, 1, {0, 0, 0}}, {1, 0, 0, 1, {0, 0, 0}}, {4, 4, 4, 1, {0, 0, 0}}, {7, 7, 7, 1, {0, 0, 0}}};
    const char *p = strstr(doc, "```dacvox-example\n"), *end;
    dacvox_build_options bo;
    uint32_t *w = NULL, doc_words[256];
    size_t nw = 0, n = 0;
    dacvox_error e;
    CHECK_MSG(p != NULL, "FORMAT.md has no worked example block");
    if (!p) return;
    p += strlen("```dacvox-example\n");
    end = strstr(p, "```");
    while (p && end && p < end && n < 256) {
        char *next;
        unsigned long at = strtoul(p, &next, 10);
        CHECK_MSG(*next == ':' && at == n, "example line at word %lu, expected %lu", at, (unsigned long)n);
        p = next + 1;
        while (*p == ' ') {
            doc_words[n++] = (uint32_t)strtoul(p, &next, 16);
            p = next;
        }
        p = strchr(p, '\n');
        if (p) p++;
    }
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = 1;
    CHECK_STATUS(dacvox_blob_from_voxels(cells, 4, NULL, &bo, NULL, &w, &nw, &e), DACVOX_OK);
    CHECK_MSG(nw == n && w && memcmp(w, doc_words, n * 4) == 0,
              "the worked example (%lu words) is not what the encoder writes (%lu words)", (unsigned long)n,
              (unsigned long)nw);
    if (w && (nw != n || memcmp(w, doc_words, n * 4) != 0)) {
        size_t i;
        for (i = 0; i < nw; i++) printf("%08lx%s", (unsigned long)w[i], i % 8 == 7 ? "\n" : " ");
        printf("\n");
    }
    dacvox_free(NULL, w);
}

int main(void)
{
    char *h = read_text("libdacvox/blob_layout.h"), *doc = read_text("docs/FORMAT.md");
    size_t i;
    CHECK_MSG(h && doc, "cannot read libdacvox/blob_layout.h and docs/FORMAT.md next to tests/data");
    if (h && doc) {
        header_mirrored(h);
        doc_tables(doc);
        for (i = 0; i < MIRRORED; i++) CHECK_MSG(mirror[i].in_doc, "FORMAT.md's tables do not give %s", mirror[i].name);
        worked_example(doc);
    }
    CHECK(DV_BLOB_MAJOR == DACVOX_BLOB_FORMAT_MAJOR && DV_BLOB_MINOR == DACVOX_BLOB_FORMAT_MINOR);
    free(h);
    free(doc);
    return tu_finish("test_blob_format_doc");
}
