/* Every chunk kind the reader knows, built by hand and read back: SIZE/XYZI models, RGBA
 * (1024 and 1020 bytes) and the default palette, MATL, MATT, IMAP (kept, never remaps c),
 * NOTE, LAYR, PACK, nTRN names and layers, rOBJ/rCAM/unknown chunks counted and skipped,
 * bytes after MAIN ignored. Expectations come from the bytes the test wrote. */
#include "harness.h"
#include "test_vox_builder.h"

#include <string.h>

static dacvox_scene *read_ok(const vb *b, const dacvox_vox_options *o)
{
    dacvox_scene *s = NULL;
    dacvox_error e;
    dacvox_status st = dacvox_vox_read_memory(b->p, b->len, o, &s, &e);
    CHECK_MSG(st == DACVOX_OK, "%s: %s", dacvox_status_string(st), st ? e.message : "");
    return st == DACVOX_OK ? s : NULL;
}

static const dacvox_material *material(const dacvox_scene *s, uint32_t index)
{
    uint32_t i;
    for (i = 0; i < s->num_materials; i++)
        if (s->materials[i].index == index) return &s->materials[i];
    return NULL;
}

static const char *prop(const dacvox_material *m, const char *key)
{
    uint32_t i;
    for (i = 0; m && i < m->num_properties; i++)
        if (!strcmp(m->properties[i].key, key)) return m->properties[i].value;
    return NULL;
}

static void test_models_and_default_palette(void)
{
    static const uint8_t a[] = {0, 0, 0, 7, 1, 2, 0, 9};
    static const uint8_t b2[] = {2, 0, 1, 200};
    vb b;
    dacvox_scene *s;
    vb_init(&b);
    vb_header(&b, 150);
    {
        size_t at = vb_begin(&b, "PACK");
        vb_u32(&b, 2);
        vb_end(&b, at);
    }
    vb_model(&b, 2, 3, 1, 2, a);
    vb_model(&b, 3, 1, 2, 1, b2);
    vb_finish(&b);
    s = read_ok(&b, NULL);
    if (s) {
        CHECK(s->version == 150);
        CHECK(s->num_models == 2);
        CHECK(s->models[0].size[0] == 2 && s->models[0].size[1] == 3 && s->models[0].size[2] == 1);
        CHECK(s->models[0].num_voxels == 2 && !memcmp(s->models[0].xyzi, a, sizeof a));
        CHECK(s->models[1].num_voxels == 1 && !memcmp(s->models[1].xyzi, b2, sizeof b2));
        CHECK(!s->has_palette);
        CHECK(!memcmp(s->palette, dacvox_default_palette(), sizeof s->palette));
        CHECK(s->num_instances == 1 && s->instances[0].model == 0 && s->instances[0].node_id == UINT32_MAX);
        CHECK(s->num_materials == 0 && s->num_layers == 0 && !s->has_imap && s->num_color_names == 0);
        CHECK(s->num_voxels == 2); /* model 0 is the scene */
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_rgba(size_t bytes)
{
    static const uint8_t v[] = {0, 0, 0, 1};
    vb b;
    dacvox_scene *s;
    size_t at, k;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 1, 1, 1, 1, v);
    at = vb_begin(&b, "RGBA");
    for (k = 0; k < bytes / 4; k++) {
        vb_u8(&b, (uint8_t)k);
        vb_u8(&b, (uint8_t)(255 - k));
        vb_u8(&b, (uint8_t)(k * 7));
        vb_u8(&b, (uint8_t)(k ^ 0x5a));
    }
    vb_end(&b, at);
    vb_finish(&b);
    s = read_ok(&b, NULL);
    if (s) {
        int ok = 1;
        CHECK(s->has_palette);
        for (k = 0; k < 255; k++) {
            const dacvox_rgba *c = &s->palette[k + 1]; /* chunk entry k is colour k + 1 */
            if (c->r != (uint8_t)k || c->g != (uint8_t)(255 - k) || c->b != (uint8_t)(k * 7) ||
                c->a != (uint8_t)(k ^ 0x5a))
                ok = 0;
        }
        CHECK_MSG(ok, "RGBA of %zu bytes: entry k is not colour k+1", bytes);
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_materials(void)
{
    static const uint8_t v[] = {0, 0, 0, 1};
    vb b;
    dacvox_scene *s;
    size_t at;
    float w = 0.25f, rough = 0.5f, ior = 0.75f;
    uint32_t u;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 1, 1, 1, 1, v);
    at = vb_begin(&b, "MATL");
    vb_i32(&b, 5);
    vb_dict(&b, 4, "_type", "_metal", "_rough", "0.125", "_metal", "1e-1", "_custom", "x y");
    vb_end(&b, at);
    at = vb_begin(&b, "MATL");
    vb_i32(&b, 256); /* palette slot 0 */
    vb_dict(&b, 2, "_type", "_emit", "_emit", "2.5");
    vb_end(&b, at);
    at = vb_begin(&b, "MATT"); /* older chunk: id, type, weight, bits, then a float per value bit */
    vb_i32(&b, 9);
    vb_i32(&b, 2);
    memcpy(&u, &w, 4);
    vb_u32(&b, u);
    vb_u32(&b, (1u << 1) | (1u << 3) | (1u << 7));
    memcpy(&u, &rough, 4);
    vb_u32(&b, u);
    memcpy(&u, &ior, 4);
    vb_u32(&b, u);
    vb_end(&b, at);
    vb_finish(&b);
    s = read_ok(&b, NULL);
    if (s) {
        const dacvox_material *m5 = material(s, 5), *m0 = material(s, 0), *m9 = material(s, 9);
        CHECK(s->num_materials == 3);
        CHECK(s->materials[0].index < s->materials[1].index && s->materials[1].index < s->materials[2].index);
        CHECK(m5 && m5->type == DACVOX_MATERIAL_METAL && m5->rough == 0.125f && m5->metal == 0.1f);
        CHECK(m5 && m5->num_properties == 4 && prop(m5, "_custom") && !strcmp(prop(m5, "_custom"), "x y"));
        CHECK(m5 && !strcmp(prop(m5, "_rough"), "0.125"));
        CHECK(m0 && m0->type == DACVOX_MATERIAL_EMIT && m0->emit == 2.5f);
        CHECK(m9 && m9->type == DACVOX_MATERIAL_GLASS && m9->weight == 0.25f && m9->trans == 0.25f);
        CHECK(m9 && m9->rough == 0.5f && m9->ior == 0.75f && m9->spec == 0.0f);
        CHECK(m9 && prop(m9, "_type") && !strcmp(prop(m9, "_type"), "_glass"));
        CHECK(m9 && prop(m9, "_rough") && !strcmp(prop(m9, "_rough"), "0.5"));
        CHECK(m9 && prop(m9, "_ior") && !strcmp(prop(m9, "_ior"), "0.75"));
        CHECK(m9 && prop(m9, "_total_power") && !prop(m9, "_spec"));
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_imap_note_layers_counts(void)
{
    static const uint8_t v[] = {0, 0, 0, 3, 1, 0, 0, 4};
    vb b;
    dacvox_scene *s;
    size_t at;
    int k;
    int32_t model0 = 0;
    vb_init(&b);
    vb_header(&b, 200);
    vb_model(&b, 2, 1, 1, 2, v);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    {
        int32_t kid = 2;
        vb_grp(&b, 1, 1, &kid);
    }
    vb_trn(&b, 2, 3, 7, "thing", NULL, NULL, "0 0 0");
    vb_shp(&b, 3, model0);
    vb_layr(&b, 7, "seven", NULL, "10 20 30");
    vb_layr(&b, 8, NULL, "1", "bad colour");
    at = vb_begin(&b, "IMAP");
    for (k = 0; k < 256; k++) vb_u8(&b, (uint8_t)(255 - k));
    vb_end(&b, at);
    at = vb_begin(&b, "NOTE");
    vb_u32(&b, 2);
    vb_str(&b, "first");
    vb_str(&b, "");
    vb_end(&b, at);
    at = vb_begin(&b, "rOBJ");
    vb_dict(&b, 1, "_type", "_setting");
    vb_end(&b, at);
    at = vb_begin(&b, "rCAM");
    vb_i32(&b, 0);
    vb_dict(&b, 1, "_mode", "pers");
    vb_end(&b, at);
    at = vb_begin(&b, "rCAM");
    vb_end(&b, at);
    at = vb_begin(&b, "WHAT");
    vb_u32(&b, 1);
    vb_end(&b, at);
    /* an unknown chunk with a child: skipped whole */
    at = vb_begin(&b, "ZZZZ");
    {
        size_t child = vb_begin(&b, "SIZE");
        vb_u32(&b, 0);
        vb_end(&b, child);
        vb_patch32(&b, at + 8, (uint32_t)(b.len - at - 12));
    }
    vb_finish(&b);
    vb_raw(&b, "trailing", 8); /* after MAIN: ignored */
    s = read_ok(&b, NULL);
    if (s) {
        CHECK(s->has_imap && s->imap[0] == 255 && s->imap[255] == 0);
        CHECK(s->num_voxels == 2 && s->voxels[0].c == 3 && s->voxels[1].c == 4); /* not remapped */
        CHECK(s->num_color_names == 2 && !strcmp(s->color_names[0], "first") && !strcmp(s->color_names[1], ""));
        CHECK(s->num_render_objects == 1 && s->num_cameras == 2 && s->num_unknown_chunks == 2);
        CHECK(s->num_layers == 2);
        CHECK(s->num_layers == 2 && s->layers[0].id == 7 && !strcmp(s->layers[0].name, "seven") &&
              !s->layers[0].hidden && s->layers[0].color.r == 10 && s->layers[0].color.g == 20 &&
              s->layers[0].color.b == 30 && s->layers[0].color.a == 255);
        CHECK(s->num_layers == 2 && s->layers[1].id == 8 && !strcmp(s->layers[1].name, "") && s->layers[1].hidden &&
              s->layers[1].color.r == 255);
        CHECK(s->num_instances == 1 && s->instances[0].node_id == 3 && s->instances[0].layer == 7 &&
              !strcmp(s->instances[0].name, "thing") && !s->instances[0].hidden);
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_empty_main(void)
{
    vb b;
    dacvox_scene *s;
    vb_init(&b);
    vb_header(&b, 150);
    vb_finish(&b);
    s = read_ok(&b, NULL);
    if (s) CHECK(s->num_models == 0 && s->num_instances == 0 && s->num_voxels == 0);
    dacvox_scene_destroy(s);
    vb_free(&b);
}

int main(void)
{
    test_models_and_default_palette();
    test_rgba(1024);
    test_rgba(1020);
    test_materials();
    test_imap_note_layers_counts();
    test_empty_main();
    return tu_finish("test_vox_chunks");
}
