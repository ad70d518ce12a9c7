/* Allocation failure at every point: for a few files (built, and small corpus files when
 * present), the reader is run once to count its allocations, then once per allocation N
 * with the Nth failing. Each run must return DACVOX_ERROR_OUT_OF_MEMORY, no scene, and
 * leave no block allocated. Also dacvox_vox_read_file and dacvox_scene_from_voxels. */
#include "harness.h"
#include "test_vox_builder.h"

#include <stdlib.h>
#include <string.h>

static const char *const corpus_files[] = {"vengi/crabby.vox", "vengi/robo.vox", "bevy_vox_scene/test.vox"};

static void every_failure(const char *name, const uint8_t *data, size_t size, const char *path)
{
    tu_alloc t;
    dacvox_vox_options o;
    dacvox_scene *s = NULL;
    dacvox_error e;
    uint64_t total, n;
    int bad = 0;
    dacvox_vox_options_defaults(&o);
    o.allocator = &t.a;
    tu_alloc_init(&t, 0);
    if (path) CHECK_STATUS(dacvox_vox_read_file(path, &o, &s, &e), DACVOX_OK);
    else CHECK_STATUS(dacvox_vox_read_memory(data, size, &o, &s, &e), DACVOX_OK);
    total = t.calls;
    dacvox_scene_destroy(s);
    CHECK_MSG(t.live == 0, "%s: %lld blocks live after destroy", name, (long long)t.live);
    for (n = 1; n <= total; n++) {
        dacvox_status st;
        s = NULL;
        tu_alloc_init(&t, n);
        st = path ? dacvox_vox_read_file(path, &o, &s, &e) : dacvox_vox_read_memory(data, size, &o, &s, &e);
        if (st != DACVOX_ERROR_OUT_OF_MEMORY || s != NULL || t.live != 0) {
            if (!bad++)
                fprintf(stderr, "%s: failing allocation %llu of %llu: %s, live %lld\n", name, (unsigned long long)n,
                        (unsigned long long)total, dacvox_status_string(st), (long long)t.live);
            dacvox_scene_destroy(s);
        }
    }
    CHECK_MSG(bad == 0, "%s: %d of %llu failure points misbehaved", name, bad, (unsigned long long)total);
    printf("  %s: %llu allocations, each failed once\n", name, (unsigned long long)total);
}

static void test_from_voxels(void)
{
    static const dacvox_voxel v[3] = {{1, 2, 3, 4, {0, 0, 0}}, {0, 0, 0, 1, {0, 0, 0}}, {1, 2, 3, 5, {0, 0, 0}}};
    tu_alloc t;
    dacvox_scene *s = NULL;
    dacvox_error e;
    uint64_t total, n;
    tu_alloc_init(&t, 0);
    CHECK_STATUS(dacvox_scene_from_voxels(v, 3, NULL, &t.a, &s, &e), DACVOX_OK);
    total = t.calls;
    dacvox_scene_destroy(s);
    CHECK(t.live == 0);
    for (n = 1; n <= total; n++) {
        s = NULL;
        tu_alloc_init(&t, n);
        CHECK_STATUS(dacvox_scene_from_voxels(v, 3, NULL, &t.a, &s, &e), DACVOX_ERROR_OUT_OF_MEMORY);
        CHECK(s == NULL && t.live == 0);
    }
}

int main(void)
{
    const char *dir = tu_corpus_dir();
    vb b;
    size_t i;
    vb_rich(&b, 200);
    every_failure("built (every chunk kind)", b.p, b.len, NULL);
    if (tu_write_file(tu_tmp_path("alloc_fail.vox"), b.p, b.len))
        every_failure("built, through read_file", NULL, 0, tu_tmp_path("alloc_fail.vox"));
    vb_free(&b);
    test_from_voxels();
    for (i = 0; dir && i < sizeof corpus_files / sizeof corpus_files[0]; i++) {
        char path[4096];
        size_t size;
        uint8_t *data;
        snprintf(path, sizeof path, "%s/%s", dir, corpus_files[i]);
        data = (uint8_t *)tu_read_file(path, &size);
        CHECK_MSG(data != NULL, "cannot read %s", path);
        if (!data) continue;
        every_failure(corpus_files[i], data, size, NULL);
        free(data);
    }
    return tu_finish("test_vox_alloc_fail");
}
