/* The CPU traversal against the brute-force walk on every model of the shared corpus
 * (MANIFEST.tsv; skipped when the corpus is absent): 10000 rays per model in the default colour
 * and geometry layouts and as SVDAG32, as test_traverse_dda does for generated scenes. */
#include "harness.h"
#include "test_traverse_ref.h"

#include <stdio.h>

int main(void)
{
    const char *dir = tu_corpus_dir();
    char path[600], *manifest, *line, *next;
    size_t size, models = 0;
    uint64_t seed = 1000;
    if (!dir) return tu_skip("test_traverse_corpus", "shared corpus absent");
    snprintf(path, sizeof path, "%s/MANIFEST.tsv", dir);
    manifest = (char *)tu_read_file(path, &size);
    CHECK(manifest != NULL);
    if (!manifest) return tu_finish("test_traverse_corpus");
    manifest[size] = '\0';
    for (line = strchr(manifest, '\n'); line && line[1]; line = next) {
        dacvox_scene *sc = NULL;
        dacvox_error err;
        char *tab;
        line++;
        next = strchr(line, '\n');
        if (next) *next = '\0';
        tab = strchr(line, '\t');
        if (!tab) break;
        *tab = '\0';
        snprintf(path, sizeof path, "%s/%s", dir, line);
        if (dacvox_vox_read_file(path, NULL, &sc, &err) != DACVOX_OK) {
            printf("%s: not traced: %s\n", line, err.message); /* the corpus holds a non-.vox on purpose */
            if (!next) break;
            continue;
        }
        if (sc->num_voxels) tt_check_scene(line, sc->voxels, (size_t)sc->num_voxels, seed++, 0);
        dacvox_scene_destroy(sc);
        models++;
        if (!next) break;
    }
    printf("%lu corpus models\n", (unsigned long)models);
    CHECK(models > 0);
    free(manifest);
    return tu_finish("test_traverse_corpus");
}

