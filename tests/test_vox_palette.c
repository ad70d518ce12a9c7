/* The default palette, checked against an independent description of it: entry 0 is
 * transparent black; entries 1..215 are the 6x6x6 cube of levels ff,cc,99,66,33,00 with blue
 * varying fastest, then green, then red (black, the 216th, left out); then ten-step ramps
 * ee,dd,bb,aa,88,77,55,44,22,11 of red, green, blue and grey; every entry opaque. With the
 * corpus: thesis/3x3x3.vox is py-vox-io/3x3x3.vox (no RGBA chunk) re-saved by MagicaVoxel,
 * which wrote the palette out: its RGBA chunk must equal the default for indices 1..255, and
 * both files must give the same colours to the same voxels. */
#include "harness.h"

#include <stdlib.h>
#include <string.h>

static void derive(dacvox_rgba pal[256])
{
    static const uint8_t cube[6] = {0xff, 0xcc, 0x99, 0x66, 0x33, 0x00};
    static const uint8_t ramp[10] = {0xee, 0xdd, 0xbb, 0xaa, 0x88, 0x77, 0x55, 0x44, 0x22, 0x11};
    int r, g, b, k, n = 1;
    memset(pal, 0, 256 * sizeof *pal);
    for (r = 0; r < 6; r++)
        for (g = 0; g < 6; g++)
            for (b = 0; b < 6; b++) {
                if (r == 5 && g == 5 && b == 5) continue;
                pal[n].r = cube[r];
                pal[n].g = cube[g];
                pal[n].b = cube[b];
                pal[n++].a = 255;
            }
    for (k = 0; k < 4; k++) {
        int i;
        for (i = 0; i < 10; i++) {
            pal[n].r = (uint8_t)(k == 0 || k == 3 ? ramp[i] : 0);
            pal[n].g = (uint8_t)(k == 1 || k == 3 ? ramp[i] : 0);
            pal[n].b = (uint8_t)(k == 2 || k == 3 ? ramp[i] : 0);
            pal[n++].a = 255;
        }
    }
    CHECK(n == 256);
}

static void test_against_resaved(const char *dir)
{
    char a[4096], b[4096];
    dacvox_scene *plain = NULL, *saved = NULL;
    dacvox_error e;
    snprintf(a, sizeof a, "%s/py-vox-io/3x3x3.vox", dir);
    snprintf(b, sizeof b, "%s/thesis/3x3x3.vox", dir);
    CHECK_STATUS(dacvox_vox_read_file(a, NULL, &plain, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_vox_read_file(b, NULL, &saved, &e), DACVOX_OK);
    if (plain && saved) {
        uint64_t i;
        int same = 1;
        CHECK(!plain->has_palette && saved->has_palette);
        CHECK(!memcmp(plain->palette + 1, saved->palette + 1, 255 * sizeof(dacvox_rgba)));
        CHECK(plain->num_voxels == saved->num_voxels);
        /* the re-saved scene sits on z >= 0 instead of being centred: compare colours per cell order */
        for (i = 0; i < plain->num_voxels && i < saved->num_voxels; i++) {
            const dacvox_rgba *p = &plain->palette[plain->voxels[i].c], *q = &saved->palette[saved->voxels[i].c];
            if (memcmp(p, q, sizeof *p)) same = 0;
        }
        CHECK(same);
    }
    dacvox_scene_destroy(plain);
    dacvox_scene_destroy(saved);
}

int main(void)
{
    dacvox_rgba expect[256];
    const dacvox_rgba *pal = dacvox_default_palette();
    const char *dir = tu_corpus_dir();
    int i;
    derive(expect);
    for (i = 0; i < 256; i++)
        CHECK_MSG(!memcmp(&pal[i], &expect[i], sizeof expect[i]), "entry %d: %02x%02x%02x%02x, expected %02x%02x%02x%02x",
                  i, pal[i].r, pal[i].g, pal[i].b, pal[i].a, expect[i].r, expect[i].g, expect[i].b, expect[i].a);
    CHECK(dacvox_default_palette() == pal);
    if (dir) test_against_resaved(dir);
    else printf("test_vox_palette: corpus absent, structural check only\n");
    return tu_finish("test_vox_palette");
}
