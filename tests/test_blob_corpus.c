/* Every shared-corpus file through the blob, both modes and both leaf sides: the decoded blob
 * holds exactly the scene's cells (geometry-only: the same cells, colour 1), lookups of the
 * scene's cells and of random cells agree with the scene, and the blob is re-read from a file. */
#include "harness.h"
#include "test_blob_common.h"
#include "blob_layout.h"

#include <string.h>

static unsigned files_done;

static void check_file(const char *path, tu_rng *r)
{
    dacvox_scene *sc = NULL;
    dacvox_error e;
    int geometry;
    uint32_t leaf;
    if (dacvox_vox_read_file(path, NULL, &sc, &e) != DACVOX_OK) return; /* the .vox tests cover bad files */
    files_done++;
    for (geometry = 0; geometry < 2; geometry++)
        for (leaf = 2; leaf <= 4; leaf += 2) {
            dacvox_build_options bo;
            uint32_t *w = NULL;
            size_t nw = 0, i, nref;
            dacvox_voxel *out = NULL, *ref;
            uint64_t nout = 0;
            tb_map m;
            unsigned bad = 0;
            dacvox_build_options_defaults(&bo);
            bo.geometry_only = geometry;
            bo.leaf_side = leaf;
            CHECK_STATUS(dacvox_blob_from_scene(sc, &bo, NULL, &w, &nw, &e), DACVOX_OK);
            CHECK_STATUS(dacvox_blob_decode_voxels(w, nw, NULL, &out, &nout, &e), DACVOX_OK);
            ref = tb_reference(sc->voxels, (size_t)sc->num_voxels, geometry, &nref);
            {   /* colour: entries 0..the highest colour of the cells; geometry-only: none */
                uint32_t top = 0;
                for (i = 0; i < nref; i++)
                    if (ref[i].c > top) top = ref[i].c;
                if (w) CHECK_MSG(w[DV_BLOB_HDR_PALETTE_WORDS] == (geometry || !nref ? 0u : top + 1u),
                                 "%s: palette of %lu words, highest colour %lu", path,
                                 (unsigned long)w[DV_BLOB_HDR_PALETTE_WORDS], (unsigned long)top);
            }
            CHECK_MSG(tb_same_voxels(out, (size_t)nout, ref, nref, path), "%s (%s, leaf %u): decode differs", path,
                      geometry ? "geometry" : "colour", leaf);
            tb_map_build(&m, ref, nref);
            for (i = 0; i < nref && bad < 3; i += 1 + nref / 500)
                if (dacvox_blob_lookup(w, ref[i].x, ref[i].y, ref[i].z) != ref[i].c) bad++;
            for (i = 0; i < 500 && nref && bad < 3; i++) {
                int32_t x = sc->bbox_min[0] - 1 + (int32_t)tu_rng_below(r, (uint32_t)(sc->bbox_max[0] - sc->bbox_min[0] + 3));
                int32_t y = sc->bbox_min[1] - 1 + (int32_t)tu_rng_below(r, (uint32_t)(sc->bbox_max[1] - sc->bbox_min[1] + 3));
                int32_t z = sc->bbox_min[2] - 1 + (int32_t)tu_rng_below(r, (uint32_t)(sc->bbox_max[2] - sc->bbox_min[2] + 3));
                if (dacvox_blob_lookup(w, x, y, z) != tb_map_get(&m, ref, x, y, z)) bad++;
            }
            CHECK_MSG(bad == 0, "%s (%s, leaf %u): lookups disagree with the scene", path,
                      geometry ? "geometry" : "colour", leaf);
            tb_map_free(&m);
            if (!geometry && leaf == 2) { /* through a file once per scene */
                uint32_t *back = NULL;
                size_t nback = 0;
                CHECK_STATUS(dacvox_blob_write_file(tu_tmp_path("corpus.dacvox"), w, nw, &e), DACVOX_OK);
                CHECK_STATUS(dacvox_blob_read_file(tu_tmp_path("corpus.dacvox"), NULL, &back, &nback, &e), DACVOX_OK);
                CHECK(nback == nw && back && memcmp(back, w, nw * 4) == 0);
                dacvox_free(NULL, back);
            }
            free(ref);
            dacvox_free(NULL, out);
            dacvox_free(NULL, w);
        }
    dacvox_scene_destroy(sc);
}

int main(void)
{
    const char *dir = tu_corpus_dir();
    char manifest[4096], line[4096], path[8192 + 16];
    FILE *f;
    tu_rng r;
    if (!dir) return tu_skip("test_blob_corpus", "shared corpus not found");
    snprintf(manifest, sizeof manifest, "%s/MANIFEST.tsv", dir);
    f = fopen(manifest, "r");
    if (!f) return tu_skip("test_blob_corpus", "MANIFEST.tsv unreadable");
    tu_rng_seed(&r, 83);
    if (!fgets(line, sizeof line, f)) line[0] = 0; /* column names */
    while (fgets(line, sizeof line, f)) {
        char *tab = strchr(line, '\t');
        if (!tab) continue;
        *tab = 0;
        snprintf(path, sizeof path, "%s/%s", dir, line);
        check_file(path, &r);
    }
    fclose(f);
    CHECK_MSG(files_done >= 80, "only %u corpus files read", files_done);
    return tu_finish("test_blob_corpus");
}
