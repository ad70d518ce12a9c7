/* Every truncated prefix of real files (a few small corpus files when the corpus is there)
 * and of a built file with every chunk kind. Each prefix is copied into an exactly sized
 * buffer, so the sanitizer build catches any over-read:
 *   - a plain prefix must fail with DACVOX_ERROR_TRUNCATED (MAIN announces more bytes);
 *   - the same prefix with MAIN's size patched to fit makes the cut chunk lie about its
 *     size instead: the reader parses every chunk before it and must fail cleanly unless the
 *     cut falls exactly between chunks. */
#include "harness.h"
#include "test_vox_builder.h"

#include <stdlib.h>
#include <string.h>

static const char *const corpus_files[] = {
    "mmmm/obj_splatter3.vox", "py-vox-io/3x3x3.vox",  "vengi/rgb_small.vox",      "vengi/crabby.vox",
    "vengi/robo.vox",         "voxel-model/chr_knight.vox", "vengi/vox_glasses.vox", "vengi/testao.vox",
};

/* Byte offsets at which a chunk inside MAIN starts (or MAIN's children end). */
static int is_boundary(const uint8_t *d, size_t size, size_t cut)
{
    size_t pos = 20;
    while (pos + 12 <= size) {
        if (pos == cut) return 1;
        pos += 12 + (size_t)(d[pos + 4] | d[pos + 5] << 8 | d[pos + 6] << 16 | (uint32_t)d[pos + 7] << 24) +
               (size_t)(d[pos + 8] | d[pos + 9] << 8 | d[pos + 10] << 16 | (uint32_t)d[pos + 11] << 24);
    }
    return pos == cut;
}

static void every_prefix(const char *name, const uint8_t *data, size_t size)
{
    size_t len;
    int bad_plain = 0, bad_patched = 0;
    for (len = 0; len < size; len++) {
        uint8_t *p = (uint8_t *)malloc(len ? len : 1);
        dacvox_scene *s = NULL;
        dacvox_error e;
        dacvox_status st;
        memcpy(p, data, len);
        st = dacvox_vox_read_memory(p, len, NULL, &s, &e);
        if (st != DACVOX_ERROR_TRUNCATED || s) {
            if (!bad_plain++) fprintf(stderr, "%s: prefix %zu: %s\n", name, len, dacvox_status_string(st));
        }
        dacvox_scene_destroy(s);
        s = NULL;
        if (len >= 20) {
            uint32_t children = (uint32_t)(len - 20);
            p[16] = (uint8_t)children;
            p[17] = (uint8_t)(children >> 8);
            p[18] = (uint8_t)(children >> 16);
            p[19] = (uint8_t)(children >> 24);
            memset(&e, 0, sizeof e);
            st = dacvox_vox_read_memory(p, len, NULL, &s, &e);
            if (st == DACVOX_OK ? !is_boundary(data, size, len) : (s != NULL || !e.message[0])) {
                if (!bad_patched++) fprintf(stderr, "%s: patched prefix %zu: %s\n", name, len, dacvox_status_string(st));
            }
            dacvox_scene_destroy(s);
        }
        free(p);
    }
    CHECK_MSG(bad_plain == 0, "%s: %d plain prefixes did not fail as truncated", name, bad_plain);
    CHECK_MSG(bad_patched == 0, "%s: %d patched prefixes misbehaved", name, bad_patched);
    printf("  %s: %zu prefixes\n", name, size);
}

int main(void)
{
    const char *dir = tu_corpus_dir();
    vb b;
    size_t i;
    vb_rich(&b, 200);
    every_prefix("built (every chunk kind)", b.p, b.len);
    vb_free(&b);
    vb_rich(&b, 150);
    every_prefix("built, version 150", b.p, b.len);
    vb_free(&b);
    if (!dir) {
        printf("  corpus absent: built files only\n");
        return tu_finish("test_vox_truncated");
    }
    for (i = 0; i < sizeof corpus_files / sizeof corpus_files[0]; i++) {
        char path[4096];
        size_t size;
        uint8_t *data;
        snprintf(path, sizeof path, "%s/%s", dir, corpus_files[i]);
        data = (uint8_t *)tu_read_file(path, &size);
        CHECK_MSG(data != NULL, "cannot read %s", path);
        if (!data) continue;
        every_prefix(corpus_files[i], data, size);
        free(data);
    }
    return tu_finish("test_vox_truncated");
}
