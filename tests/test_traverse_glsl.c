/* The shared traversal source (glsl/dacvox.glsl) against what it mirrors:
 *   - every layout constant the file copies (for GLSL, where blob_layout.h and baseline.h are
 *     not available: the blob's, SVDAG32's and the thesis trace buffer's) equals the original,
 *     and no copy is left unchecked (the thesis mode's readers: test_traverse_thesis);
 *   - its readers (rank directory, DAC, child, leaf) give what libdacvox's reference readers
 *     give, for every node, child, pointer and leaf cell of blobs in every layout;
 *   - its point lookup equals dacvox_blob_lookup (and the SVDAG32 one dv_svdag32_lookup) on
 *     every cell of the box and its border. */
#include "blob_internal.h"
#include "dag.h"
#include "harness.h"
#include "traverse.h"

/* The shared source, instantiated here too so that its readers can be called directly. */
DV_TRACE_DECLARE(tt_shared);
#define DVT_PREFIX tt_shared
#include "traverse_shared.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct constant {
    const char *name;
    unsigned long value;
} constant;

#define C(name) {#name, (unsigned long)(name)}
static const constant ORIGINALS[] = {
    C(DV_BLOB_HDR_HEADER_WORDS), C(DV_BLOB_HDR_FLAGS), C(DV_BLOB_HDR_LEVELS), C(DV_BLOB_HDR_INNER_LEVELS),
    C(DV_BLOB_HDR_ORIGIN), C(DV_BLOB_HDR_BBOX_MIN), C(DV_BLOB_HDR_BBOX_MAX), C(DV_BLOB_HDR_DIR_RECORD_WORDS),
    C(DV_BLOB_HDR_LEAVES_OFFSET), C(DV_BLOB_FLAG_GEOMETRY_ONLY), C(DV_BLOB_FLAG_LEAF_LOG2_MASK),
    C(DV_BLOB_FLAG_LEAF_LOG2_SHIFT), C(DV_BLOB_FLAG_LEAF_MASKS_INLINE), C(DV_BLOB_DIR_SHARED), C(DV_BLOB_DIR_UNIQUE),
    C(DV_BLOB_DIR_RANK_BASE), C(DV_BLOB_DIR_UNIQUE_RANK_BASE), C(DV_BLOB_DIR_DAC_BASE), C(DV_BLOB_DIR_DAC_WIDTHS_LO),
    C(DV_BLOB_DIR_DAC_WIDTHS_HI), C(DV_BLOB_HEADER_WORDS), C(DV_BLOB_DIR_RECORD_WORDS),
    /* the SVDAG32 header, under the shared file's own names */
    {"DVT_SVDAG32_LEVELS", DV_SVDAG32_LEVELS}, {"DVT_SVDAG32_LEAF_DEPTH", DV_SVDAG32_LEAF_DEPTH},
    {"DVT_SVDAG32_ROOT", DV_SVDAG32_ROOT}, {"DVT_SVDAG32_ORIGIN", DV_SVDAG32_ORIGIN},
    {"DVT_SVDAG32_BBOX_MIN", DV_SVDAG32_BBOX_MIN}, {"DVT_SVDAG32_BBOX_MAX", DV_SVDAG32_BBOX_MAX},
    /* the thesis trace buffer's header, likewise */
    {"DVT_THESIS_LEVELS", DV_THESIS_TRACE_LEVELS}, {"DVT_THESIS_DAC_BASE", DV_THESIS_TRACE_DAC_BASE},
    {"DVT_THESIS_DAC_WIDTHS_LO", DV_THESIS_TRACE_DAC_WIDTHS_LO},
    {"DVT_THESIS_DAC_WIDTHS_HI", DV_THESIS_TRACE_DAC_WIDTHS_HI}, {"DVT_THESIS_ORIGIN", DV_THESIS_TRACE_ORIGIN},
    {"DVT_THESIS_BBOX_MIN", DV_THESIS_TRACE_BBOX_MIN}, {"DVT_THESIS_BBOX_MAX", DV_THESIS_TRACE_BBOX_MAX},
    /* sizes the public header repeats */
    {"DVT_MAX_INNER", DACVOX_TRAVERSAL_MAX_INNER}, {"DVT_LEVEL_WORDS", DACVOX_TRAVERSAL_LEVEL_WORDS},
};
#undef C
#define NUM_ORIGINALS (sizeof ORIGINALS / sizeof ORIGINALS[0])

/* Every "#define DV_BLOB_* / DVT_SVDAG32_* / DVT_THESIS_* / DVT_MAX_INNER / DVT_LEVEL_WORDS value" line of the
 * file must match an original; every original must be copied. */
static void check_constants(void)
{
    const char *path = DACVOX_TEST_DATA_DIR "/../../glsl/dacvox.glsl";
    size_t size, i, seen[NUM_ORIGINALS];
    char *text = (char *)tu_read_file(path, &size), *line;
    CHECK_MSG(text != NULL, "cannot read %s", path);
    if (!text) return;
    CHECK(DVT_MAX_INNER == DACVOX_DAG_MAX_LEVELS - 1);
    memset(seen, 0, sizeof seen);
    for (line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        char name[64];
        unsigned long value;
        if (sscanf(line, "#define %63s %li", name, (long *)&value) != 2) continue;
        if (strncmp(name, "DV_BLOB_", 8) != 0 && strncmp(name, "DVT_SVDAG32_", 12) != 0 &&
            strncmp(name, "DVT_THESIS_", 11) != 0 && strcmp(name, "DVT_MAX_INNER") != 0 && strcmp(name, "DVT_LEVEL_WORDS") != 0)
            continue;
        for (i = 0; i < NUM_ORIGINALS && strcmp(ORIGINALS[i].name, name) != 0; i++) {}
        CHECK_MSG(i < NUM_ORIGINALS, "glsl/dacvox.glsl copies %s, which this test does not know", name);
        if (i == NUM_ORIGINALS) continue;
        CHECK_MSG(ORIGINALS[i].value == value, "glsl/dacvox.glsl: %s is %lu, the library says %lu", name, value,
                  ORIGINALS[i].value);
        seen[i]++;
    }
    for (i = 0; i < NUM_ORIGINALS; i++)
        CHECK_MSG(seen[i] == 1, "glsl/dacvox.glsl defines %s %lu times (once expected)", ORIGINALS[i].name,
                  (unsigned long)seen[i]);
    free(text);
}

/* Every reader of the shared source against the library's, on one blob. */
static void check_readers(const char *what, const uint32_t *words, size_t num_words)
{
    dacvox_traversal tr;
    dvt_buf b;
    dvt_scene s;
    uint32_t k, node, c, i, inner, leaf_count, leaf_cells, bad = 0;
    CHECK_STATUS(dacvox_traversal_init(&tr, words, num_words, NULL), DACVOX_OK);
    b.words = words;
    b.level = tr.level;
    s = dvt_read_scene(&b);
    inner = words[DV_BLOB_HDR_INNER_LEVELS];
    for (k = 0; k < inner; k++) {
        dv_rank_desc rd = dv_blob_rank_desc(words, k);
        dv_dac_desc dd = dv_blob_dac_desc(words, k);
        for (node = 0; node < rd.count; node++) {
            uint32_t mask, base;
            dvt_node n = dvt_fetch_node(&b, dvt_level_get(&b, k), node);
            dv_rank_mask_and_base(words, rd, node, &mask, &base);
            bad += (n.mask & 0xFFu) != mask || n.a != base;
            if (dv_blob_record(words, k, DV_BLOB_DIR_UNIQUE)) {
                uint32_t umask, ubase;
                dv_rank_mask_and_base(words, dv_blob_unique_rank_desc(words, k), node, &umask, &ubase);
                bad += (n.mask >> 8 & 0xFFu) != umask || n.b != ubase;
            }
            for (c = 0; c < 8; c++)
                if (mask >> c & 1u)
                    bad += dvt_child(&b, dvt_level_get(&b, k), n, c) != dv_blob_child(words, k, node, mask, base, c);
        }
        for (i = 0; i < dd.count; i++) bad += dvt_dac_get(&b, dvt_level_get(&b, k), i) != dv_dac_get(words, dd, i);
    }
    /* leaves: every record of the table (inline masks: every mask value) */
    leaf_count = s.kind == DVT_LEAF_INLINE ? 256u : words[DV_BLOB_HDR_LEAF_COUNT];
    leaf_cells = 1u << (3u * s.leaf_log2);
    for (i = s.kind == DVT_LEAF_INLINE ? 1u : 0u; i < leaf_count; i++) {
        dvt_leaf f = dvt_fetch_leaf(&b, s, i);
        for (c = 0; c < leaf_cells; c++) {
            uint32_t side = 1u << s.leaf_log2, value;
            dvt_uvec3 u;
            u.x = c % side;
            u.y = c / side % side;
            u.z = c / side / side;
            value = dvt_leaf_cell_bit(s.leaf_log2, s.kind, f, u) ? dvt_leaf_color(&b, s, f, u) : 0u;
            bad += value != dv_blob_leaf_cell(words, i, c);
        }
    }
    CHECK_MSG(bad == 0, "%s: %lu reader answers differ from libdacvox's", what, (unsigned long)bad);
}

/* The shared lookup against dacvox_blob_lookup on the box and a border of 2 (and every
 * SVDAG32 lookup against dv_svdag32_lookup). */
static void check_lookups(const char *what, const uint32_t *words, size_t num_words, const dv_svdag32 *sv)
{
    dacvox_traversal tr;
    int32_t lo[3], hi[3], x, y, z;
    size_t n = 0, bad = 0, i;
    int32_t *cells;
    uint8_t *values, *sv_values;
    CHECK_STATUS(dacvox_traversal_init(&tr, words, num_words, NULL), DACVOX_OK);
    for (i = 0; i < 3; i++) {
        lo[i] = (int32_t)words[DV_BLOB_HDR_BBOX_MIN + i] - 2;
        hi[i] = (int32_t)words[DV_BLOB_HDR_BBOX_MAX + i] + 2;
    }
    cells = (int32_t *)malloc((size_t)(hi[0] - lo[0] + 1) * (size_t)(hi[1] - lo[1] + 1) * (size_t)(hi[2] - lo[2] + 1) *
                              3 * sizeof *cells);
    values = (uint8_t *)malloc((size_t)(hi[0] - lo[0] + 1) * (size_t)(hi[1] - lo[1] + 1) * (size_t)(hi[2] - lo[2] + 1));
    sv_values = (uint8_t *)malloc((size_t)(hi[0] - lo[0] + 1) * (size_t)(hi[1] - lo[1] + 1) * (size_t)(hi[2] - lo[2] + 1));
    CHECK(cells && values && sv_values);
    if (!cells || !values || !sv_values) return;
    for (z = lo[2]; z <= hi[2]; z++)
        for (y = lo[1]; y <= hi[1]; y++)
            for (x = lo[0]; x <= hi[0]; x++) {
                cells[3 * n] = x;
                cells[3 * n + 1] = y;
                cells[3 * n + 2] = z;
                n++;
            }
    CHECK_STATUS(dacvox_trace_lookups(&tr, cells, n, values, NULL, NULL), DACVOX_OK);
    if (sv) CHECK_STATUS(dv_svdag32_trace_lookups(sv, cells, n, sv_values, NULL), DACVOX_OK);
    for (i = 0; i < n; i++) {
        uint32_t e = dacvox_blob_lookup(words, cells[3 * i], cells[3 * i + 1], cells[3 * i + 2]);
        bad += e != values[i];
        if (sv) bad += (uint32_t)dv_svdag32_lookup(sv->words, sv->word_count, cells[3 * i], cells[3 * i + 1],
                                                   cells[3 * i + 2]) != sv_values[i];
    }
    CHECK_MSG(bad == 0, "%s: %lu of %lu lookups differ from the library's", what, (unsigned long)bad,
              (unsigned long)n);
    free(cells);
    free(values);
    free(sv_values);
}

static void check_scene(const char *name, const dacvox_voxel *v, size_t n)
{
    static const struct {
        const char *name;
        int geometry;
        uint32_t side;
        int plain, dac;
        dacvox_blob_choice unique, inline_masks;
    } layouts[] = {
        {"colour 2^3", 0, 2, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
        {"colour 2^3 dac, unique", 0, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_AUTO},
        {"colour 2^3 plain", 0, 2, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_AUTO},
        {"colour 4^3", 0, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
        {"geometry 2^3 inline", 1, 2, 0, 1, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_ALWAYS},
        {"geometry 2^3 table", 1, 2, 1, 0, DACVOX_BLOB_NEVER, DACVOX_BLOB_NEVER},
        {"geometry 4^3", 1, 4, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO},
    };
    size_t li;
    for (li = 0; li < sizeof layouts / sizeof layouts[0]; li++) {
        dacvox_build_options bo;
        dacvox_blob_options o;
        dacvox_dag *dag = NULL;
        dv_svdag32 sv;
        uint32_t *words = NULL;
        size_t num = 0;
        char what[128];
        int have_sv = 0;
        snprintf(what, sizeof what, "%s / %s", name, layouts[li].name);
        dacvox_build_options_defaults(&bo);
        bo.geometry_only = layouts[li].geometry;
        bo.leaf_side = layouts[li].side;
        CHECK_STATUS(dacvox_dag_build_voxels(v, n, &bo, &dag, NULL), DACVOX_OK);
        if (!dag) continue;
        dacvox_blob_options_defaults(&o);
        o.force_plain = layouts[li].plain;
        o.force_dac = layouts[li].dac;
        o.unique_children = layouts[li].unique;
        o.leaf_masks_inline = layouts[li].geometry && layouts[li].side == 2 ? layouts[li].inline_masks : DACVOX_BLOB_AUTO;
        CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &words, &num, NULL), DACVOX_OK);
        if (layouts[li].geometry && layouts[li].side == 4)
            have_sv = dv_svdag32_build(dag, NULL, &sv, NULL) == DACVOX_OK;
        dacvox_dag_destroy(dag);
        if (words) {
            check_readers(what, words, num);
            check_lookups(what, words, num, have_sv ? &sv : NULL);
        }
        if (have_sv) dv_svdag32_free(&sv);
        dacvox_free(NULL, words);
    }
}

int main(void)
{
    static const dacvox_generator_kind kinds[] = {DACVOX_GEN_MENGER, DACVOX_GEN_TERRAIN, DACVOX_GEN_SHELL,
                                                  DACVOX_GEN_COLOR_TEST};
    size_t k;
    check_constants();
    for (k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        dacvox_generator gen;
        dacvox_voxel *v = NULL;
        uint64_t n = 0;
        dacvox_generator_defaults(&gen, kinds[k]);
        gen.size = 36;
        gen.level = 3;
        CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
        if (v) check_scene(dacvox_generator_kind_name(kinds[k]), v, (size_t)n);
        dacvox_free(NULL, v);
    }
    return tu_finish("test_traverse_glsl");
}
