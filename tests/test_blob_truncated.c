/* Hostile blobs in bulk, meant for the ASan+UBSan build: every truncated prefix of several real
 * blobs is rejected, and thousands of seeded random bit flips (with the CRCs left stale, and
 * recomputed so the structural checks are reached) are each rejected or accepted blobs decode
 * and answer lookups - every buffer exactly as large as the words given, so any over-read is
 * caught by the sanitizer. */
#include "harness.h"
#include "test_blob_common.h"
#include "blob_internal.h"

#include <stdlib.h>
#include <string.h>

typedef struct sample {
    uint32_t *w;
    size_t n;
    char name[64];
} sample;

static sample samples[16];
static unsigned num_samples;

static void add_sample(const dacvox_voxel *v, size_t n, int geometry, uint32_t leaf, const dacvox_blob_options *o,
                       const char *name)
{
    sample *s = &samples[num_samples];
    if (tb_encode(v, n, geometry, leaf, o, &s->w, &s->n) != DACVOX_OK) {
        CHECK_MSG(0, "%s: encode failed", name);
        return;
    }
    snprintf(s->name, sizeof s->name, "%s", name);
    num_samples++;
}

static void add_generated(dacvox_generator_kind kind, uint32_t arg, int geometry, uint32_t leaf,
                          const dacvox_blob_options *o, const char *name)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_error e;
    dacvox_generator_defaults(&g, kind);
    if (kind == DACVOX_GEN_MENGER) g.level = arg;
    else g.size = arg;
    CHECK_STATUS(dacvox_generate_voxels(&g, &v, &n, &e), DACVOX_OK);
    add_sample(v, (size_t)n, geometry, leaf, o, name);
    dacvox_free(NULL, v);
}

/* Exact-size copy of the first n words (malloc(0) avoided: one spare byte, never read). */
static uint32_t *exact_copy(const uint32_t *w, size_t n)
{
    uint32_t *c = (uint32_t *)malloc(n ? n * sizeof *c : 1);
    if (n) memcpy(c, w, n * sizeof *c);
    return c;
}

/* Whatever validates must decode (or fail cleanly) and answer lookups without over-reading. */
static unsigned exercise(const uint32_t *w, size_t n)
{
    dacvox_blob_read_options ro;
    dacvox_voxel *v = NULL;
    uint64_t count = 0, i;
    dacvox_blob_stats st;
    dacvox_error e;
    dacvox_status s;
    int32_t a;
    if (dacvox_blob_validate(w, n, &e) != DACVOX_OK) return 0;
    dacvox_blob_read_options_defaults(&ro);
    ro.max_voxels = (uint64_t)1 << 20;
    s = dacvox_blob_decode_voxels(w, n, &ro, &v, &count, &e);
    CHECK(s == DACVOX_OK || s == DACVOX_ERROR_INVALID_BLOB || s == DACVOX_ERROR_LIMIT ||
          s == DACVOX_ERROR_OUT_OF_MEMORY);
    for (i = 0; i < count; i++) (void)dacvox_blob_lookup(w, v[i].x, v[i].y, v[i].z);
    CHECK_STATUS(dacvox_blob_get_stats(w, n, &st, &e), DACVOX_OK);
    for (a = -3; a < 40; a++) (void)dacvox_blob_lookup(w, st.bbox_min[0] + a, st.bbox_min[1] + a / 2, st.bbox_min[2] + a / 3);
    dacvox_free(NULL, v);
    return 1;
}

static void prefixes(const sample *s)
{
    size_t len;
    unsigned bad = 0;
    for (len = 0; len < s->n; len++) {
        uint32_t *c = exact_copy(s->w, len);
        dacvox_error e;
        dacvox_status st = dacvox_blob_validate(c, len, &e);
        dacvox_status want = len == 0 ? DACVOX_ERROR_NOT_BLOB : DACVOX_ERROR_TRUNCATED;
        if (st != want && bad++ < 3)
            fprintf(stderr, "%s: prefix of %lu words gives %s (%s), expected %s\n", s->name, (unsigned long)len,
                    dacvox_status_string(st), e.message, dacvox_status_string(want));
        if (exercise(c, len)) bad++;
        free(c);
    }
    CHECK_MSG(bad == 0, "%s: %u prefixes misjudged", s->name, bad);
}

static void bit_flips(const sample *s, tu_rng *r, unsigned rounds, unsigned *accepted_stale, unsigned *accepted_sealed)
{
    unsigned i;
    for (i = 0; i < rounds; i++) {
        uint32_t *c = exact_copy(s->w, s->n);
        unsigned flips = 1 + tu_rng_below(r, 3), f;
        for (f = 0; f < flips; f++) {
            /* half the flips in the header and directory, where the offsets live */
            size_t lim = tu_rng_below(r, 2) && s->n > 32 + 11 * c[DV_BLOB_HDR_INNER_LEVELS] ? 32 : s->n;
            size_t at = tu_rng_below(r, (uint32_t)lim);
            c[at] ^= 1u << tu_rng_below(r, 32);
        }
        /* without checksums a flip is judged on structure alone */
        if (s->w[DV_BLOB_HDR_FLAGS] & DV_BLOB_FLAG_CHECKSUMS) *accepted_stale += exercise(c, s->n);
        else *accepted_sealed += exercise(c, s->n);
        /* re-seal where the header still locates the payload, so that the structure is judged */
        if (c[DV_BLOB_HDR_PAYLOAD_OFFSET] <= s->n) {
            dv_blob_seal(c, s->n);
            *accepted_sealed += exercise(c, s->n);
        }
        free(c);
    }
}

int main(void)
{
    dacvox_blob_options dflt, dac, plain;
    tu_rng r;
    dacvox_voxel *v;
    unsigned i, stale = 0, sealed = 0;
    const char *dir = tu_corpus_dir();
    tu_rng_seed(&r, 99);
    dacvox_blob_options_defaults(&dflt);
    dacvox_blob_options_defaults(&dac);
    dac.force_dac = 1;
    dac.unique_children = DACVOX_BLOB_ALWAYS;
    dac.leaf_masks_inline = DACVOX_BLOB_NEVER;
    dacvox_blob_options_defaults(&plain);
    plain.force_plain = 1;
    plain.unique_children = DACVOX_BLOB_NEVER;
    plain.omit_checksums = 1;

    add_generated(DACVOX_GEN_MENGER, 2, 0, 2, &dflt, "menger 2 colour");
    add_generated(DACVOX_GEN_SPHERE, 20, 1, 2, &dac, "sphere 20 geometry dac");
    add_generated(DACVOX_GEN_TERRAIN, 24, 0, 4, &dflt, "terrain 24 colour leaf 4");
    add_generated(DACVOX_GEN_SHELL, 24, 1, 4, &plain, "shell 24 geometry leaf 4 plain");
    v = tb_random_voxels(&r, 1000, -16, 32, 30);
    add_sample(v, 1000, 1, 2, &dac, "random geometry dac");
    add_sample(v, 1000, 0, 2, &dac, "random colour dac");
    free(v);
    add_sample(NULL, 0, 0, 2, &dflt, "empty");
    if (dir) {
        char path[4096];
        dacvox_scene *sc = NULL;
        dacvox_error e;
        snprintf(path, sizeof path, "%s/voxel-model/chr_knight.vox", dir);
        if (dacvox_vox_read_file(path, NULL, &sc, &e) == DACVOX_OK) {
            add_sample(sc->voxels, (size_t)sc->num_voxels, 0, 2, &dflt, "chr_knight colour");
            add_sample(sc->voxels, (size_t)sc->num_voxels, 1, 2, &dflt, "chr_knight geometry");
            dacvox_scene_destroy(sc);
        }
    }
    for (i = 0; i < num_samples; i++) {
        CHECK_MSG(exercise(samples[i].w, samples[i].n) == 1, "%s: the intact blob is rejected", samples[i].name);
        prefixes(&samples[i]);
        bit_flips(&samples[i], &r, 400, &stale, &sealed);
    }
    /* a stale CRC must catch every flip; re-sealed, some flips (palette, unused bits) are legal */
    CHECK_MSG(stale == 0, "%u blobs with stale CRCs accepted", stale);
    printf("test_blob_truncated: %u blobs, %u flip rounds each; %u re-sealed flips accepted\n", num_samples, 400u, sealed);
    for (i = 0; i < num_samples; i++) free(samples[i].w);
    return tu_finish("test_blob_truncated");
}
