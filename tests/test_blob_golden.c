/* Golden blobs: tests/data/blob/NAME.dacvox were written by this library for the tiny scenes
 * defined below. Each must still validate and decode to its scene, with its palette and
 * materials; and encoding the scene again must give the same bytes, so any change of the
 * format is noticed here (then bump the version as docs/FORMAT.md says, and keep the old files
 * readable). To rewrite the files after a deliberate change: DACVOX_WRITE_GOLDEN=1 test_blob_golden. */
#include "harness.h"
#include "test_blob_common.h"
#include "blob_layout.h"

#include <stdlib.h>
#include <string.h>

typedef struct golden {
    const char *name;
    int geometry;
    uint32_t leaf;
    int custom_palette, with_materials;
    int force_plain, force_dac, omit_checksums;
    dacvox_blob_choice unique_children, leaf_masks_inline;
    size_t random_voxels; /* 0: the fixed cells below */
    uint32_t random_side;
} golden;

static const golden goldens[] = {
    {"geometry_tiny", 1, 2, 0, 0, 0, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO, 0, 0},
    {"colour_tiny", 0, 2, 1, 1, 0, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO, 0, 0},
    {"geometry_leaf4", 1, 4, 0, 0, 0, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO, 60, 24},
    {"colour_leaf4", 0, 4, 0, 0, 0, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO, 60, 24},
    {"empty", 0, 2, 0, 0, 0, 0, 0, DACVOX_BLOB_AUTO, DACVOX_BLOB_AUTO, 0, 0},
    /* big enough for a two-level DAC */
    {"dac_unique", 1, 2, 0, 0, 0, 1, 0, DACVOX_BLOB_ALWAYS, DACVOX_BLOB_NEVER, 1000, 32},
    {"plain_inline", 1, 2, 0, 0, 1, 0, 1, DACVOX_BLOB_NEVER, DACVOX_BLOB_ALWAYS, 200, 24},
};

/* The worked example of docs/FORMAT.md, and the colour scene's cells. */
static const dacvox_voxel tiny[4] = {
    {0, 0, 0, 1, {0, 0, 0}}, {1, 0, 0, 2, {0, 0, 0}}, {4, 4, 4, 3, {0, 0, 0}}, {7, 7, 7, 4, {0, 0, 0}}};

static void palette_of(dacvox_rgba pal[256])
{
    unsigned i;
    for (i = 0; i < 256; i++) {
        pal[i].r = (uint8_t)i;
        pal[i].g = (uint8_t)(255 - i);
        pal[i].b = (uint8_t)(i * 7);
        pal[i].a = 255;
    }
}

/* One used metal (stored), one used diffuse and one unused glass (both dropped). */
static void materials_of(dacvox_material m[3])
{
    memset(m, 0, 3 * sizeof *m);
    m[0].index = 2;
    m[0].type = DACVOX_MATERIAL_METAL;
    m[0].metal = 0.75f;
    m[0].rough = 0.25f;
    m[1].index = 1;
    m[1].type = DACVOX_MATERIAL_DIFFUSE;
    m[2].index = 100;
    m[2].type = DACVOX_MATERIAL_GLASS;
}

static dacvox_voxel *scene_of(const golden *g, size_t *n)
{
    tu_rng r;
    dacvox_voxel *v;
    if (!strcmp(g->name, "empty")) {
        *n = 0;
        return (dacvox_voxel *)calloc(1, sizeof(dacvox_voxel));
    }
    if (!g->random_voxels) {
        v = (dacvox_voxel *)malloc(sizeof tiny);
        memcpy(v, tiny, sizeof tiny);
        *n = 4;
        return v;
    }
    tu_rng_seed(&r, 1000 + g->random_voxels);
    *n = g->random_voxels;
    return tb_random_voxels(&r, g->random_voxels, -8, g->random_side, 12);
}

static dacvox_status encode(const golden *g, const dacvox_voxel *v, size_t n, uint32_t **w, size_t *nw)
{
    dacvox_build_options bo;
    dacvox_blob_options o;
    dacvox_rgba pal[256];
    dacvox_material m[3];
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status s;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = g->geometry;
    bo.leaf_side = g->leaf;
    dacvox_blob_options_defaults(&o);
    o.force_plain = g->force_plain;
    o.force_dac = g->force_dac;
    o.omit_checksums = g->omit_checksums;
    o.unique_children = g->unique_children;
    o.leaf_masks_inline = g->leaf_masks_inline;
    palette_of(pal);
    materials_of(m);
    s = dacvox_dag_build_voxels(v, n, &bo, &dag, &e);
    if (s == DACVOX_OK)
        s = dacvox_blob_encode(dag, g->custom_palette ? pal : NULL, g->with_materials ? m : NULL,
                               g->with_materials ? 3u : 0u, &o, w, nw, &e);
    if (s != DACVOX_OK) fprintf(stderr, "%s: %s\n", g->name, e.message);
    dacvox_dag_destroy(dag);
    return s;
}

/* top: the highest colour of the scene's cells (0 when empty): the palette stores 0..top. */
static void check_extras(const golden *g, const uint32_t *w, uint32_t top)
{
    dacvox_rgba pal[256];
    const dacvox_rgba *want = dacvox_default_palette();
    uint32_t i, po = w[DV_BLOB_HDR_PALETTE_OFFSET], mo = w[DV_BLOB_HDR_MATERIALS_OFFSET];
    palette_of(pal);
    if (g->custom_palette) want = pal;
    if (g->geometry || top == 0) {
        CHECK(w[DV_BLOB_HDR_PALETTE_WORDS] == 0);
    } else {
        CHECK_MSG(w[DV_BLOB_HDR_PALETTE_WORDS] == top + 1, "%s: palette of %lu words, highest colour %lu", g->name,
                  (unsigned long)w[DV_BLOB_HDR_PALETTE_WORDS], (unsigned long)top);
        for (i = 0; i <= top && po; i++)
            CHECK(w[po + i] == ((uint32_t)want[i].r | (uint32_t)want[i].g << 8 | (uint32_t)want[i].b << 16 |
                                (uint32_t)want[i].a << 24));
    }
    if (g->with_materials) {
        float metal, rough;
        CHECK(w[DV_BLOB_HDR_MATERIAL_COUNT] == 1);
        if (w[DV_BLOB_HDR_MATERIAL_COUNT] == 1) {
            memcpy(&metal, &w[mo + DV_BLOB_MAT_METAL], 4);
            memcpy(&rough, &w[mo + DV_BLOB_MAT_ROUGH], 4);
            CHECK(w[mo + DV_BLOB_MAT_INDEX] == 2 && w[mo + DV_BLOB_MAT_TYPE] == DACVOX_MATERIAL_METAL);
            CHECK(metal == 0.75f && rough == 0.25f);
        }
    } else {
        CHECK(w[DV_BLOB_HDR_MATERIAL_COUNT] == 0);
    }
}

int main(void)
{
    const int write = getenv("DACVOX_WRITE_GOLDEN") != NULL;
    size_t i;
    for (i = 0; i < sizeof goldens / sizeof goldens[0]; i++) {
        const golden *g = &goldens[i];
        char path[1024];
        size_t n, nref, nw = 0, nfile = 0;
        dacvox_voxel *v = scene_of(g, &n), *ref = tb_reference(v, n, g->geometry, &nref), *out = NULL;
        uint32_t *w = NULL, *file = NULL;
        uint64_t nout = 0;
        dacvox_error e;
        snprintf(path, sizeof path, "%s/blob/%s.dacvox", DACVOX_TEST_DATA_DIR, g->name);
        CHECK_STATUS(encode(g, v, n, &w, &nw), DACVOX_OK);
        if (write) CHECK_STATUS(dacvox_blob_write_file(path, w, nw, &e), DACVOX_OK);
        CHECK_STATUS(dacvox_blob_read_file(path, NULL, &file, &nfile, &e), DACVOX_OK);
        if (file) {
            uint32_t top = 0;
            size_t j;
            CHECK_STATUS(dacvox_blob_decode_voxels(file, nfile, NULL, &out, &nout, &e), DACVOX_OK);
            CHECK_MSG(tb_same_voxels(out, (size_t)nout, ref, nref, g->name), "%s: golden blob decodes to other cells",
                      g->name);
            for (j = 0; j < nref; j++)
                if (ref[j].c > top) top = ref[j].c;
            check_extras(g, file, top);
            CHECK_MSG(nfile == nw && w && memcmp(file, w, nw * 4) == 0,
                      "%s: encoding the scene again gives other bytes (%lu vs %lu words): the format changed", g->name,
                      (unsigned long)nw, (unsigned long)nfile);
        }
        dacvox_free(NULL, out);
        dacvox_free(NULL, file);
        dacvox_free(NULL, w);
        free(ref);
        free(v);
    }
    return tu_finish("test_blob_golden");
}
