/* Hand-made corruptions, each with the status, section and reason it must be rejected with
 * (re-sealed with fresh CRCs where the structure is what is being tested), the version policy,
 * what only decoding can find, and the argument checks of encode and the file functions. */
#include "harness.h"
#include "test_blob_common.h"
#include "blob_internal.h"

#include <stdlib.h>
#include <string.h>

static uint32_t *copy_of(const uint32_t *w, size_t n, size_t extra)
{
    uint32_t *c = (uint32_t *)calloc(n + extra, sizeof *c);
    memcpy(c, w, n * sizeof *c);
    return c;
}

/* Validates; checks the status and that `where` and the message contain the given words. */
static void expect(const uint32_t *w, size_t n, dacvox_status want, const char *where, const char *msg,
                   const char *what)
{
    dacvox_error e;
    dacvox_status s;
    memset(&e, 0, sizeof e);
    s = dacvox_blob_validate(w, n, &e);
    CHECK_MSG(s == want, "%s: %s (%s), expected %s", what, dacvox_status_string(s), e.message,
              dacvox_status_string(want));
    if (s != want || want == DACVOX_OK) return;
    CHECK_MSG(e.status == want, "%s: err.status not filled", what);
    CHECK_MSG(!where || strstr(e.where, where), "%s: where is '%s', expected '%s'", what, e.where, where);
    CHECK_MSG(!msg || strstr(e.message, msg), "%s: message '%s' lacks '%s'", what, e.message, msg);
    CHECK_MSG(strchr(e.message, '\n') == NULL && e.message[0], "%s: message must be one non-empty line", what);
}

/* A modified copy, re-sealed, expected to fail as given. */
static void sealed_case(const uint32_t *w, size_t n, uint32_t at, uint32_t value, dacvox_status want, const char *where,
                        const char *msg, const char *what)
{
    uint32_t *c = copy_of(w, n, 0);
    c[at] = value;
    dv_blob_seal(c, n);
    expect(c, n, want, where, msg, what);
    free(c);
}

static uint32_t bswap(uint32_t v) { return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24); }

static void identity_and_version(const uint32_t *w, size_t n)
{
    uint32_t *c = copy_of(w, n, 1);
    c[0] = 0x20584F56u; /* "VOX " */
    expect(c, n, DACVOX_ERROR_NOT_BLOB, "header", "bad signature", "a .vox");
    c[0] = bswap(DV_BLOB_MAGIC0);
    expect(c, n, DACVOX_ERROR_NOT_BLOB, "header", "byte-swapped", "byte-swapped");
    c[0] = DV_BLOB_MAGIC0 & ~0x80u;
    expect(c, n, DACVOX_ERROR_NOT_BLOB, "header", "7-bit", "high bit cleared");
    c[0] = DV_BLOB_MAGIC0;
    c[1] = 0x0A1A0A0Au; /* CR LF became LF: the rest moved up a byte */
    expect(c, n, DACVOX_ERROR_NOT_BLOB, "header", "line endings", "text mode");
    free(c);
    expect(w, 0, DACVOX_ERROR_NOT_BLOB, "header", "empty", "no words");
    expect(w, 1, DACVOX_ERROR_TRUNCATED, "header", "signature", "one word");
    expect(w, 20, DACVOX_ERROR_TRUNCATED, "header", "inside its", "cut header");
    expect(w, n - 1, DACVOX_ERROR_TRUNCATED, "header", "announces", "last word missing");
    c = copy_of(w, n, 1);
    expect(c, n + 1, DACVOX_ERROR_INVALID_BLOB, "header", "follow the blob", "trailing word");
    free(c);
    CHECK_STATUS(dacvox_blob_validate(NULL, 5, NULL), DACVOX_ERROR_INVALID_ARGUMENT);

    sealed_case(w, n, DV_BLOB_HDR_MAJOR, 2, DACVOX_ERROR_BLOB_VERSION, "header", "2.0", "major 2");
    sealed_case(w, n, DV_BLOB_HDR_MAJOR, 0, DACVOX_ERROR_BLOB_VERSION, "header", "reads 1.x", "major 0");
    /* minor versions only add: a newer minor with an unknown flag and a non-zero reserved word
     * is read as far as 1.0 goes; the same under minor 0 is invalid */
    c = copy_of(w, n, 0);
    c[DV_BLOB_HDR_MINOR] = 7;
    c[DV_BLOB_HDR_FLAGS] |= 0x100u;
    dv_blob_seal(c, n);
    expect(c, n, DACVOX_OK, NULL, NULL, "minor 7 with an unknown flag");
    {
        dacvox_voxel *v = NULL;
        uint64_t count = 0;
        CHECK_STATUS(dacvox_blob_decode_voxels(c, n, NULL, &v, &count, NULL), DACVOX_OK);
        CHECK(count == ((uint64_t)w[DV_BLOB_HDR_VOXELS_HI] << 32 | w[DV_BLOB_HDR_VOXELS_LO]));
        dacvox_free(NULL, v);
    }
    c[DV_BLOB_HDR_MINOR] = 0;
    dv_blob_seal(c, n);
    expect(c, n, DACVOX_ERROR_INVALID_BLOB, "header", "unknown flag bits", "minor 0 with an unknown flag");
    free(c);
}

static void checksums(const uint32_t *w, size_t n)
{
    uint32_t *c = copy_of(w, n, 0);
    c[DV_BLOB_HDR_HEADER_CRC] ^= 1u;
    expect(c, n, DACVOX_ERROR_CHECKSUM, "header", "header CRC32C", "header CRC");
    c[DV_BLOB_HDR_HEADER_CRC] ^= 1u;
    c[DV_BLOB_HDR_LEVELS] ^= 1u; /* a header field, CRC left stale */
    expect(c, n, DACVOX_ERROR_CHECKSUM, "header", "header CRC32C", "header field");
    c[DV_BLOB_HDR_LEVELS] ^= 1u;
    c[n - 1] ^= 0x10000u; /* the payload */
    expect(c, n, DACVOX_ERROR_CHECKSUM, "header", "payload CRC32C", "payload word");
    memcpy(c, w, n * sizeof *c);
    c[DV_BLOB_HDR_FLAGS] &= ~DV_BLOB_FLAG_CHECKSUMS;
    expect(c, n, DACVOX_ERROR_INVALID_BLOB, "header", "checksum flag is clear", "CRCs without the flag");
    free(c);
}

/* Header fields that locate or describe sections. */
static void header_fields(const uint32_t *w, size_t n)
{
    sealed_case(w, n, DV_BLOB_HDR_HEADER_WORDS, 40, DACVOX_ERROR_INVALID_BLOB, "header", "header size", "header size");
    sealed_case(w, n, DV_BLOB_HDR_DIR_RECORD_WORDS, 12, DACVOX_ERROR_INVALID_BLOB, "header", "records", "record size");
    sealed_case(w, n, DV_BLOB_HDR_PAYLOAD_OFFSET, w[DV_BLOB_HDR_PAYLOAD_OFFSET] + 1, DACVOX_ERROR_INVALID_BLOB,
                "header", "payload offset", "payload offset");
    sealed_case(w, n, DV_BLOB_HDR_INNER_LEVELS, 30, DACVOX_ERROR_INVALID_BLOB, "header", "inner levels",
                "30 inner levels");
    sealed_case(w, n, DV_BLOB_HDR_FLAGS, w[DV_BLOB_HDR_FLAGS] & ~DV_BLOB_FLAG_LEAF_LOG2_MASK, DACVOX_ERROR_INVALID_BLOB,
                "header", "leaf kind", "leaf kind 0");
    sealed_case(w, n, DV_BLOB_HDR_LEVELS, w[DV_BLOB_HDR_LEVELS] + 1, DACVOX_ERROR_INVALID_BLOB, "header", "levels",
                "levels vs inner levels");
    sealed_case(w, n, DV_BLOB_HDR_BBOX_MAX, w[DV_BLOB_HDR_ORIGIN] + (1u << w[DV_BLOB_HDR_LEVELS]),
                DACVOX_ERROR_INVALID_BLOB, "header", "root cube", "box past the root cube");
    sealed_case(w, n, DV_BLOB_HDR_BBOX_MIN + 1, w[DV_BLOB_HDR_BBOX_MAX + 1] + 1, DACVOX_ERROR_INVALID_BLOB, "header",
                "root cube", "inverted box");
    sealed_case(w, n, DV_BLOB_HDR_VOXELS_HI, 1, DACVOX_ERROR_INVALID_BLOB, "header", "do not fit a box", "too many voxels");
    sealed_case(w, n, DV_BLOB_HDR_LEAF_COUNT, w[DV_BLOB_HDR_LEAF_COUNT] + 1, DACVOX_ERROR_INVALID_BLOB, NULL, NULL,
                "leaf count");
    sealed_case(w, n, DV_BLOB_HDR_LEAVES_OFFSET, (uint32_t)n, DACVOX_ERROR_INVALID_BLOB, "leaves", "outside the payload",
                "leaves past the end");
    sealed_case(w, n, DV_BLOB_HDR_LEAVES_OFFSET, 4, DACVOX_ERROR_INVALID_BLOB, "leaves", "outside the payload",
                "leaves in the header");
    sealed_case(w, n, DV_BLOB_HDR_LEAVES_OFFSET, w[DV_BLOB_HDR_LEAVES_OFFSET] + 1, DACVOX_ERROR_INVALID_BLOB, "leaves",
                "boundary", "misaligned leaves");
    sealed_case(w, n, DV_BLOB_HDR_LEAVES_WORDS, w[DV_BLOB_HDR_LEAVES_WORDS] + 1, DACVOX_ERROR_INVALID_BLOB, "leaves",
                "need", "leaf words");
    sealed_case(w, n, DV_BLOB_HDR_PALETTE_OFFSET, (uint32_t)n - 1, DACVOX_ERROR_INVALID_BLOB, "palette",
                "outside the payload", "palette past the end");
    sealed_case(w, n, DV_BLOB_HDR_PALETTE_WORDS, 0, DACVOX_ERROR_INVALID_BLOB, "palette", "non-zero offset",
                "palette offset without words");
    sealed_case(w, n, DV_BLOB_HDR_FLAGS, w[DV_BLOB_HDR_FLAGS] | DV_BLOB_FLAG_LEAF_MASKS_INLINE,
                DACVOX_ERROR_INVALID_BLOB, "header", "inline leaf masks", "inline masks in colour");
}

/* A modified copy with two words changed, re-sealed. */
static void sealed_case2(const uint32_t *w, size_t n, uint32_t at1, uint32_t v1, uint32_t at2, uint32_t v2,
                         dacvox_status want, const char *where, const char *msg, const char *what)
{
    uint32_t *c = copy_of(w, n, 0);
    c[at1] = v1;
    c[at2] = v2;
    dv_blob_seal(c, n);
    expect(c, n, want, where, msg, what);
    free(c);
}

static dacvox_status encode_voxels(const dacvox_voxel *v, size_t n, const dacvox_rgba *pal, int geometry,
                                   uint32_t **w, size_t *nw)
{
    dacvox_build_options bo;
    dacvox_error e;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    return dacvox_blob_from_voxels(v, n, pal, &bo, NULL, w, nw, &e);
}

/* The palette stores entries 0..highest colour a cell holds; the validator proves that every
 * colour a cell holds has its entry; dacvox_blob_get_palette gives the rest as zeros. */
static void palette_rules(void)
{
    tu_rng r;
    dacvox_voxel *v, *ref;
    dacvox_rgba pal[256], back[256];
    uint32_t *w = NULL, top = 0, i, po;
    size_t n = 0, j, nref, bad = 0;
    tu_rng_seed(&r, 77);
    v = tb_random_voxels(&r, 300, -5, 20, 180);
    ref = tb_reference(v, 300, 0, &nref); /* the last voxel of a cell wins: its colour counts */
    for (j = 0; j < nref; j++)
        if (ref[j].c > top) top = ref[j].c;
    free(ref);
    for (i = 0; i < 256; i++) {
        pal[i].r = (uint8_t)(i + 1);
        pal[i].g = (uint8_t)(i * 3);
        pal[i].b = (uint8_t)(255 - i);
        pal[i].a = (uint8_t)(i | 1);
    }
    CHECK_STATUS(encode_voxels(v, 300, pal, 0, &w, &n), DACVOX_OK);
    if (w) {
        po = w[DV_BLOB_HDR_PALETTE_OFFSET];
        CHECK_MSG(w[DV_BLOB_HDR_PALETTE_WORDS] == top + 1, "palette of %lu words for highest colour %lu",
                  (unsigned long)w[DV_BLOB_HDR_PALETTE_WORDS], (unsigned long)top);
        expect(w, n, DACVOX_OK, NULL, NULL, "short palette");
        CHECK(dacvox_blob_get_palette(w, back) == top + 1);
        for (i = 0; i < 256; i++) {
            int want_zero = i > top;
            if (want_zero ? (back[i].r | back[i].g | back[i].b | back[i].a) != 0
                          : memcmp(&back[i], &pal[i], sizeof pal[i]) != 0)
                bad++;
        }
        CHECK_MSG(bad == 0, "%lu palette entries handed back wrong", (unsigned long)bad);
        sealed_case(w, n, DV_BLOB_HDR_PALETTE_WORDS, top, DACVOX_ERROR_INVALID_BLOB, "palette", "colour index",
                    "palette one entry short");
        sealed_case(w, n, DV_BLOB_HDR_PALETTE_WORDS, 257, DACVOX_ERROR_INVALID_BLOB, "palette", "at most 256",
                    "palette of 257 words");
        sealed_case2(w, n, DV_BLOB_HDR_PALETTE_OFFSET, 0, DV_BLOB_HDR_PALETTE_WORDS, 0, DACVOX_ERROR_INVALID_BLOB,
                     "palette", "colour blobs must have one", "colour blob without palette");
        /* a leaf colour above the palette (a renderer would index past it) */
        {
            uint32_t lo = w[DV_BLOB_HDR_LEAVES_OFFSET], *c = copy_of(w, n, 0);
            c[lo] = (c[lo] & ~0xFFu) | (top + 1u);
            dv_blob_seal(c, n);
            expect(c, n, DACVOX_ERROR_INVALID_BLOB, "palette", "colour index", "leaf colour past the palette");
            free(c);
        }
        CHECK(po != 0);
    }
    dacvox_free(NULL, w);
    /* geometry-only: every cell reads colour 1, so a given palette is entries 0 and 1, else none */
    CHECK_STATUS(encode_voxels(v, 300, pal, 1, &w, &n), DACVOX_OK);
    if (w) {
        CHECK(w[DV_BLOB_HDR_PALETTE_WORDS] == 2);
        CHECK(dacvox_blob_get_palette(w, back) == 2 && !memcmp(&back[1], &pal[1], sizeof pal[1]) && back[2].r == 0);
        sealed_case(w, n, DV_BLOB_HDR_PALETTE_WORDS, 1, DACVOX_ERROR_INVALID_BLOB, "palette", "colour index 1",
                    "geometry palette without entry 1");
    }
    dacvox_free(NULL, w);
    CHECK_STATUS(encode_voxels(v, 300, NULL, 1, &w, &n), DACVOX_OK);
    if (w) {
        CHECK(w[DV_BLOB_HDR_PALETTE_WORDS] == 0 && w[DV_BLOB_HDR_PALETTE_OFFSET] == 0);
        CHECK(dacvox_blob_get_palette(w, back) == 0 && back[1].a == 0);
    }
    dacvox_free(NULL, w);
    /* an empty colour scene holds no colour: no palette */
    CHECK_STATUS(encode_voxels(v, 0, pal, 0, &w, &n), DACVOX_OK);
    if (w) {
        CHECK(w[DV_BLOB_HDR_PALETTE_WORDS] == 0);
        expect(w, n, DACVOX_OK, NULL, NULL, "empty colour blob");
    }
    dacvox_free(NULL, w);
    free(v);
}

/* Materials: a colour blob with one stored material. */
static void materials(void)
{
    dacvox_voxel v[2] = {{0, 0, 0, 5, {0, 0, 0}}, {1, 1, 1, 6, {0, 0, 0}}};
    dacvox_material m[2];
    dacvox_dag *dag = NULL;
    uint32_t *w = NULL, mo;
    size_t n = 0;
    dacvox_error e;
    memset(m, 0, sizeof m);
    m[0].index = 5;
    m[0].type = DACVOX_MATERIAL_EMIT;
    m[1].index = 6;
    m[1].type = DACVOX_MATERIAL_GLASS;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, NULL, &dag, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, m, 2, NULL, &w, &n, &e), DACVOX_OK);
    if (w) {
        mo = w[DV_BLOB_HDR_MATERIALS_OFFSET];
        CHECK(w[DV_BLOB_HDR_MATERIAL_COUNT] == 2);
        expect(w, n, DACVOX_OK, NULL, NULL, "two materials");
        sealed_case(w, n, mo + DV_BLOB_MAT_TYPE, 7, DACVOX_ERROR_INVALID_BLOB, "materials", "unknown type", "type 7");
        sealed_case(w, n, mo + DV_BLOB_MATERIAL_WORDS, 5, DACVOX_ERROR_INVALID_BLOB, "materials", "strictly increasing",
                    "duplicate index");
        sealed_case(w, n, mo + DV_BLOB_MAT_RESERVED, 1, DACVOX_ERROR_INVALID_BLOB, "materials", "reserved word",
                    "reserved word");
        sealed_case(w, n, DV_BLOB_HDR_MATERIAL_COUNT, 300, DACVOX_ERROR_INVALID_BLOB, "materials", "at most 256",
                    "300 materials");
    }
    dacvox_free(NULL, w);
    /* encode-side checks */
    m[1].index = 5;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, m, 2, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(w == NULL && n == 0);
    m[1].index = 256;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, m, 2, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    m[1].index = 6;
    m[1].type = (dacvox_material_type)9;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, m, 2, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 2, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_dag_destroy(dag);
}

/* A plain level's first stored pointer set to all ones: at or past its bound. */
static void child_index_out_of_range(const uint32_t *w, size_t n)
{
    uint32_t k, done = 0;
    for (k = 0; k < w[DV_BLOB_HDR_INNER_LEVELS] && !done; k++) {
        dv_dac_desc d = dv_blob_dac_desc(w, k);
        uint32_t b = dv_dac_desc_width(d, 0), shared = dv_blob_record(w, k, DV_BLOB_DIR_SHARED);
        char where[24], what[64];
        uint32_t *c;
        if (dv_dac_desc_levels(d) != 1 || b >= 32 || ((1u << b) - 1u) < shared) continue;
        c = copy_of(w, n, 0);
        c[d.base] |= (1u << b) - 1u;
        dv_blob_seal(c, n);
        snprintf(where, sizeof where, "level %u", k);
        snprintf(what, sizeof what, "pointer >= target count at level %u", k);
        expect(c, n, DACVOX_ERROR_INVALID_BLOB, where, "not below the bound", what);
        free(c);
        done = 1;
    }
    CHECK_MSG(done, "no level to corrupt a pointer in");
}

static void directory_records(const uint32_t *w, size_t n)
{
    uint32_t rec1 = DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_RECORD_WORDS, big = 0, k;
    sealed_case(w, n, DV_BLOB_HEADER_WORDS + DV_BLOB_DIR_NODES, 2, DACVOX_ERROR_INVALID_BLOB, "level 0", "nodes",
                "two roots");
    sealed_case(w, n, rec1 + DV_BLOB_DIR_TARGETS, w[rec1 + DV_BLOB_DIR_TARGETS] + 1, DACVOX_ERROR_INVALID_BLOB,
                "level 1", "the level below has", "targets");
    sealed_case(w, n, rec1 + DV_BLOB_DIR_ENCODING, 3 - w[rec1 + DV_BLOB_DIR_ENCODING], DACVOX_ERROR_INVALID_BLOB,
                "level 1", "encoding", "encoding kind");
    sealed_case(w, n, rec1 + DV_BLOB_DIR_SHARED, w[rec1 + DV_BLOB_DIR_SHARED] + 1, DACVOX_ERROR_INVALID_BLOB, "level 1",
                "shared", "shared + unique");
    sealed_case(w, n, rec1 + DV_BLOB_DIR_RANK_BASE, (uint32_t)n + 64, DACVOX_ERROR_INVALID_BLOB, "level 1", NULL,
                "rank directory past the end");
    sealed_case(w, n, rec1 + DV_BLOB_DIR_DAC_BASE, 0xFFFFFFF0u, DACVOX_ERROR_INVALID_BLOB, "level 1", "pointers",
                "DAC past the end");
    sealed_case(w, n, rec1 + DV_BLOB_DIR_DAC_BASE, 2, DACVOX_ERROR_INVALID_BLOB, "level 1", NULL, "DAC in the header");
    for (k = 0; k < w[DV_BLOB_HDR_INNER_LEVELS]; k++)
        if (dv_blob_record(w, k, DV_BLOB_DIR_NODES) > DV_RANK_GROUP_NODES) big = k;
    if (big) {
        uint32_t at = DV_BLOB_HEADER_WORDS + big * DV_BLOB_DIR_RECORD_WORDS + DV_BLOB_DIR_RANK_BASE;
        sealed_case(w, n, at, w[at] + 1, DACVOX_ERROR_INVALID_BLOB, NULL, "64-byte line", "misplaced rank directory");
    }
    CHECK_MSG(big, "no level of more than 45 nodes");
}

/* Unique children must be children: move a unique bit of a node off its child mask, keeping
 * the directory's counts right, so only that rule is broken. */
static void unique_not_child(const uint32_t *w, size_t n)
{
    uint32_t k, node;
    for (k = 0; k < w[DV_BLOB_HDR_INNER_LEVELS]; k++) {
        dv_rank_desc rd = dv_blob_rank_desc(w, k), ud = dv_blob_unique_rank_desc(w, k);
        uint8_t *um;
        uint32_t *c;
        if (!ud.ones) continue;
        um = (uint8_t *)malloc(ud.count);
        for (node = 0; node < ud.count; node++) {
            uint32_t m, b;
            dv_rank_mask_and_base(w, ud, node, &m, &b);
            um[node] = (uint8_t)m;
        }
        for (node = 0; node < ud.count; node++) {
            uint32_t mask, base, c_in, c_out;
            dv_rank_mask_and_base(w, rd, node, &mask, &base);
            if (!um[node] || mask == 0xFF) continue;
            for (c_in = 0; !(um[node] >> c_in & 1u); c_in++) {}
            for (c_out = 0; mask >> c_out & 1u; c_out++) {}
            um[node] = (uint8_t)((um[node] & ~(1u << c_in)) | 1u << c_out);
            break;
        }
        if (node == ud.count) { /* every node with unique children is full: try the next level */
            free(um);
            continue;
        }
        c = copy_of(w, n, 0);
        CHECK_STATUS(dv_rank_serialize(um, ud.count, c, n, ud.base, &ud, NULL), DACVOX_OK);
        dv_blob_seal(c, n);
        expect(c, n, DACVOX_ERROR_INVALID_BLOB, NULL, "unique children are children", "unique bit off the mask");
        free(c);
        free(um);
        return;
    }
    CHECK_MSG(0, "no level with unique children");
}

/* A non-zero word between sections. */
static void gap_word(void)
{
    dacvox_voxel *v;
    tu_rng r;
    dacvox_blob_options o;
    uint32_t *w = NULL;
    size_t n = 0, i;
    int found = 0;
    tu_rng_seed(&r, 3);
    v = tb_random_voxels(&r, 200, 0, 24, 8);
    dacvox_blob_options_defaults(&o);
    CHECK_STATUS(tb_encode(v, 200, 0, 4, &o, &w, &n), DACVOX_OK); /* 4^3 colour leaves: 16-word aligned */
    for (i = w[DV_BLOB_HDR_LEAVES_OFFSET]; w && i-- > w[DV_BLOB_HDR_PAYLOAD_OFFSET] && !w[i];) {
        uint32_t *c = copy_of(w, n, 0);
        dacvox_error e;
        c[i] = 1;
        dv_blob_seal(c, n);
        if (dacvox_blob_validate(c, n, &e) == DACVOX_ERROR_INVALID_BLOB && strstr(e.message, "between sections")) {
            CHECK(!strcmp(e.where, "layout") && e.offset == (uint64_t)i * 4);
            found = 1;
        }
        free(c);
        if (found) break;
    }
    CHECK_MSG(found, "no padding word found before the leaf table");
    free(v);
    dacvox_free(NULL, w);
}

/* What validation leaves to decoding: the voxel count and box must be those of the cells. */
static void decode_checks(const uint32_t *w, size_t n)
{
    dacvox_blob_read_options ro;
    dacvox_voxel *v = (dacvox_voxel *)1;
    uint64_t count = 7;
    dacvox_error e;
    uint32_t *c = copy_of(w, n, 0);
    c[DV_BLOB_HDR_VOXELS_LO] += 1;
    dv_blob_seal(c, n);
    expect(c, n, DACVOX_OK, NULL, NULL, "voxel count + 1 validates");
    CHECK_STATUS(dacvox_blob_decode_voxels(c, n, NULL, &v, &count, &e), DACVOX_ERROR_INVALID_BLOB);
    CHECK(v == NULL && count == 0 && strstr(e.message, "announces"));
    c[DV_BLOB_HDR_VOXELS_LO] -= 2;
    dv_blob_seal(c, n);
    CHECK_STATUS(dacvox_blob_decode_voxels(c, n, NULL, &v, &count, &e), DACVOX_ERROR_INVALID_BLOB);
    CHECK(strstr(e.message, "more than"));
    memcpy(c, w, n * sizeof *c);
    c[DV_BLOB_HDR_BBOX_MIN] -= 1; /* still inside the root cube? then only decoding can tell */
    dv_blob_seal(c, n);
    if (dacvox_blob_validate(c, n, NULL) == DACVOX_OK) {
        CHECK_STATUS(dacvox_blob_decode_voxels(c, n, NULL, &v, &count, &e), DACVOX_ERROR_INVALID_BLOB);
        CHECK(strstr(e.message, "bounding box"));
    }
    memcpy(c, w, n * sizeof *c);
    dacvox_blob_read_options_defaults(&ro);
    ro.max_voxels = 1;
    CHECK_STATUS(dacvox_blob_decode_voxels(c, n, &ro, &v, &count, &e), DACVOX_ERROR_LIMIT);
    ro.struct_size = 3;
    CHECK_STATUS(dacvox_blob_decode_voxels(c, n, &ro, &v, &count, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_decode_voxels(c, n, NULL, NULL, &count, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    free(c);
}

static void empty_rules(void)
{
    uint32_t *w = NULL;
    size_t n = 0;
    CHECK_STATUS(tb_encode(NULL, 0, 0, 2, NULL, &w, &n), DACVOX_OK);
    if (!w) return;
    expect(w, n, DACVOX_OK, NULL, NULL, "empty");
    sealed_case(w, n, DV_BLOB_HDR_ORIGIN, 5, DACVOX_ERROR_INVALID_BLOB, "header", "empty scene", "empty, origin 5");
    sealed_case(w, n, DV_BLOB_HDR_LEVELS, 3, DACVOX_ERROR_INVALID_BLOB, "header", "empty scene", "empty, 3 levels");
    CHECK(dacvox_blob_lookup(w, 0, 0, 0) == 0);
    dacvox_free(NULL, w);
}

static void encode_arguments(void)
{
    dacvox_voxel v[1] = {{1, 2, 3, 4, {0, 0, 0}}};
    dacvox_build_options bo;
    dacvox_blob_options o;
    dacvox_dag *dag = NULL, *unit = NULL;
    uint32_t *w = (uint32_t *)1;
    size_t n = 9;
    dacvox_error e;
    dacvox_build_options_defaults(&bo);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &bo, &dag, &e), DACVOX_OK);
    bo.leaf_side = 1;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 1, &bo, &unit, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_encode(NULL, NULL, NULL, 0, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(w == NULL && n == 0);
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, NULL, NULL, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    if (unit) CHECK_STATUS(dacvox_blob_encode(unit, NULL, NULL, 0, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_blob_options_defaults(&o);
    o.struct_size = 8;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_blob_options_defaults(&o);
    o.force_plain = o.force_dac = 1;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_blob_options_defaults(&o);
    o.read_cost = -1.0;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_blob_options_defaults(&o);
    o.dac_max_levels = 9;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_blob_options_defaults(&o);
    o.unique_children = (dacvox_blob_choice)3;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_blob_options_defaults(&o);
    o.leaf_masks_inline = DACVOX_BLOB_ALWAYS; /* a colour DAG */
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, &o, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_from_scene(NULL, NULL, NULL, &w, &n, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_dag_destroy(dag);
    dacvox_dag_destroy(unit);
}

static void files(const uint32_t *w, size_t n)
{
    const char *path = tu_tmp_path("corrupt.dacvox");
    dacvox_blob_read_options ro;
    uint32_t *back = (uint32_t *)1;
    size_t nb = 5;
    dacvox_error e;
    CHECK_STATUS(dacvox_blob_write_file(path, w, n, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_read_file(path, NULL, &back, &nb, &e), DACVOX_OK);
    CHECK(nb == n && back && memcmp(back, w, n * 4) == 0);
    dacvox_free(NULL, back);
    dacvox_blob_read_options_defaults(&ro);
    ro.max_file_bytes = 4 * n - 1;
    CHECK_STATUS(dacvox_blob_read_file(path, &ro, &back, &nb, &e), DACVOX_ERROR_LIMIT);
    CHECK(back == NULL && nb == 0);
    CHECK(tu_write_file(path, w, 4 * n - 3));
    CHECK_STATUS(dacvox_blob_read_file(path, NULL, &back, &nb, &e), DACVOX_ERROR_TRUNCATED);
    CHECK(tu_write_file(path, w, 4 * n - 4));
    CHECK_STATUS(dacvox_blob_read_file(path, NULL, &back, &nb, &e), DACVOX_ERROR_TRUNCATED);
    CHECK_STATUS(dacvox_blob_read_file(tu_tmp_path("no such file.dacvox"), NULL, &back, &nb, &e), DACVOX_ERROR_IO);
    CHECK_STATUS(dacvox_blob_read_file(NULL, NULL, &back, &nb, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_blob_write_file(tu_tmp_path("no such dir/x.dacvox"), w, n, &e), DACVOX_ERROR_IO);
    CHECK_STATUS(dacvox_blob_write_file(path, NULL, 3, &e), DACVOX_ERROR_INVALID_ARGUMENT);
}

int main(void)
{
    dacvox_blob_options o;
    tu_rng r;
    dacvox_voxel *v;
    uint32_t *colour = NULL, *plain = NULL, *uniq = NULL;
    size_t nc = 0, np = 0, nu = 0;
    tu_rng_seed(&r, 11);
    v = tb_random_voxels(&r, 800, -20, 40, 50);
    dacvox_blob_options_defaults(&o);
    CHECK_STATUS(tb_encode(v, 800, 0, 2, &o, &colour, &nc), DACVOX_OK);
    o.force_plain = 1;
    o.unique_children = DACVOX_BLOB_NEVER;
    CHECK_STATUS(tb_encode(v, 800, 1, 2, &o, &plain, &np), DACVOX_OK);
    dacvox_blob_options_defaults(&o);
    o.unique_children = DACVOX_BLOB_ALWAYS;
    CHECK_STATUS(tb_encode(v, 800, 1, 2, &o, &uniq, &nu), DACVOX_OK);
    if (colour && plain && uniq) {
        identity_and_version(colour, nc);
        checksums(colour, nc);
        header_fields(colour, nc);
        child_index_out_of_range(plain, np);
        directory_records(plain, np);
        unique_not_child(uniq, nu);
        decode_checks(colour, nc);
        files(colour, nc);
    }
    materials();
    palette_rules();
    gap_word();
    empty_rules();
    encode_arguments();
    free(v);
    dacvox_free(NULL, colour);
    dacvox_free(NULL, plain);
    dacvox_free(NULL, uniq);
    return tu_finish("test_blob_corrupt");
}
