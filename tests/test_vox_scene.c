/* The API around the reader: dacvox_scene_from_voxels against a brute-force last-wins
 * dedupe and sort, argument and options checks (struct_size, zero limits, frame), file
 * errors, destroy(NULL). */
#include "harness.h"
#include "test_vox_builder.h"

#include <stdlib.h>
#include <string.h>

static int same_cell(const dacvox_voxel *a, const dacvox_voxel *b) { return a->x == b->x && a->y == b->y && a->z == b->z; }

static int before(const dacvox_voxel *a, const dacvox_voxel *b)
{
    if (a->x != b->x) return a->x < b->x;
    if (a->y != b->y) return a->y < b->y;
    return a->z < b->z;
}

static void test_from_voxels(void)
{
    enum { N = 2000 };
    dacvox_voxel *in = (dacvox_voxel *)calloc(N, sizeof *in);
    tu_rng rng;
    dacvox_scene *s = NULL;
    dacvox_error e;
    dacvox_rgba pal[256];
    int i, j;
    tu_rng_seed(&rng, 7);
    for (i = 0; i < N; i++) {
        in[i].x = (int32_t)tu_rng_below(&rng, 10) - 5;
        in[i].y = (int32_t)tu_rng_below(&rng, 10) - 5;
        in[i].z = (int32_t)tu_rng_below(&rng, 10) - 5;
        in[i].c = (uint8_t)(1 + tu_rng_below(&rng, 255));
        in[i].reserved[0] = 9; /* must come out zeroed */
    }
    for (i = 0; i < 256; i++) pal[i].r = pal[i].g = pal[i].b = pal[i].a = (uint8_t)i;
    CHECK_STATUS(dacvox_scene_from_voxels(in, N, pal, NULL, &s, &e), DACVOX_OK);
    if (s) {
        uint64_t k, distinct = 0;
        int ok = 1;
        /* brute force: a cell's colour is that of its last occurrence; count distinct cells */
        for (i = 0; i < N; i++) {
            int last = 1;
            for (j = i + 1; j < N; j++)
                if (same_cell(&in[i], &in[j])) last = 0;
            if (!last) continue;
            distinct++;
            for (k = 0; k < s->num_voxels; k++)
                if (same_cell(&s->voxels[k], &in[i])) break;
            if (k == s->num_voxels || s->voxels[k].c != in[i].c) ok = 0;
        }
        CHECK(ok && s->num_voxels == distinct);
        for (k = 1; k < s->num_voxels; k++) CHECK(before(&s->voxels[k - 1], &s->voxels[k]));
        for (k = 0; k < s->num_voxels; k++) CHECK(s->voxels[k].reserved[0] == 0);
        CHECK(s->has_palette && !memcmp(s->palette, pal, sizeof pal));
        CHECK(s->bbox_min[0] == -5 && s->bbox_max[0] == 4 && s->bbox_min[2] == -5 && s->bbox_max[2] == 4);
        CHECK(s->num_models == 0 && s->num_instances == 0);
    }
    dacvox_scene_destroy(s);
    s = NULL;
    CHECK_STATUS(dacvox_scene_from_voxels(NULL, 0, NULL, NULL, &s, &e), DACVOX_OK);
    if (s) CHECK(s->num_voxels == 0 && !s->has_palette && !memcmp(s->palette, dacvox_default_palette(), sizeof pal));
    dacvox_scene_destroy(s);
    in[17].c = 0;
    s = (dacvox_scene *)&e; /* must be reset to NULL on failure */
    CHECK_STATUS(dacvox_scene_from_voxels(in, N, NULL, NULL, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(s == NULL && strstr(e.message, "colour index 0"));
    CHECK_STATUS(dacvox_scene_from_voxels(NULL, 3, NULL, NULL, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_scene_from_voxels(in, 1, NULL, NULL, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    free(in);
}

static void test_arguments(void)
{
    static const uint8_t v[] = {0, 0, 0, 1};
    vb b;
    dacvox_vox_options o;
    dacvox_scene *s = NULL;
    dacvox_error e;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 1, 1, 1, 1, v);
    vb_finish(&b);
    dacvox_vox_options_defaults(&o);
    CHECK(o.struct_size == sizeof o && o.frame == DACVOX_FRAME_STATIC && o.flatten && !o.include_hidden);
    CHECK(o.max_file_bytes == (uint64_t)1 << 30 && o.max_voxels == (uint64_t)1 << 25 && o.max_model_side == 2048);
    CHECK(o.max_nodes == (uint32_t)1 << 20 && o.max_depth == 4096 && o.allocator == NULL);
    o.struct_size = sizeof o - 1;
    CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, &o, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "struct_size") != NULL);
    dacvox_vox_options_defaults(&o);
    o.max_depth = 0;
    CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, &o, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_vox_options_defaults(&o);
    o.frame = -2;
    CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, &o, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, NULL, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_vox_read_memory(NULL, 5, NULL, &s, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_vox_read_memory(NULL, 0, NULL, &s, &e), DACVOX_ERROR_TRUNCATED);
    CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, NULL, &s, NULL), DACVOX_OK); /* err may be NULL */
    dacvox_scene_destroy(s);
    s = NULL;
    /* files */
    CHECK_STATUS(dacvox_vox_read_file(tu_tmp_path("no-such-file.vox"), NULL, &s, &e), DACVOX_ERROR_IO);
    CHECK(s == NULL && e.message[0]);
    if (tu_write_file(tu_tmp_path("scene.vox"), b.p, b.len)) {
        CHECK_STATUS(dacvox_vox_read_file(tu_tmp_path("scene.vox"), NULL, &s, &e), DACVOX_OK);
        if (s) CHECK(s->num_voxels == 1);
        dacvox_scene_destroy(s);
        s = NULL;
        dacvox_vox_options_defaults(&o);
        o.max_file_bytes = 10;
        CHECK_STATUS(dacvox_vox_read_file(tu_tmp_path("scene.vox"), &o, &s, &e), DACVOX_ERROR_LIMIT);
    }
    dacvox_scene_destroy(NULL);
    vb_free(&b);
}

int main(void)
{
    test_from_voxels();
    test_arguments();
    return tu_finish("test_vox_scene");
}
