/* One hand-made hostile file per case: each must give its status, a one-line message that
 * names the chunk and the byte offset, and no scene - never a crash, hang or huge
 * allocation (the ASan build proves the last part). Also the accepted oddities (1020-byte
 * RGBA, unusual versions, colour 0) and every resource limit. */
#include "harness.h"
#include "test_vox_builder.h"

#include <string.h>

static const uint8_t one_voxel[] = {0, 0, 0, 1};

static dacvox_status read_opts(const vb *b, const dacvox_vox_options *o, dacvox_error *e)
{
    dacvox_scene *s = NULL;
    dacvox_status st;
    memset(e, 0, sizeof *e);
    st = dacvox_vox_read_memory(b->p, b->len, o, &s, e);
    if (st == DACVOX_OK) {
        dacvox_scene_destroy(s);
    } else {
        CHECK(s == NULL);
        CHECK(e->status == st && e->message[0] && !strchr(e->message, '\n'));
    }
    return st;
}

/* Expects status; where and a "byte N" offset in the message when given. */
static void expect(const char *name, const vb *b, const dacvox_vox_options *o, dacvox_status status,
                   const char *where, uint64_t offset, const char *needle)
{
    dacvox_error e;
    dacvox_status st = read_opts(b, o, &e);
    CHECK_MSG(st == status, "%s: got %s (%s), expected %s", name, dacvox_status_string(st), e.message,
              dacvox_status_string(status));
    if (st == DACVOX_OK || st != status) return;
    if (where) {
        char byte[40];
        CHECK_MSG(!strcmp(e.where, where), "%s: where '%s', expected '%s'", name, e.where, where);
        CHECK_MSG(strstr(e.message, where) != NULL, "%s: message lacks the chunk id: %s", name, e.message);
        if (offset != DACVOX_NO_OFFSET) {
            CHECK_MSG(e.offset == offset, "%s: offset %llu, expected %llu", name, (unsigned long long)e.offset,
                      (unsigned long long)offset);
            snprintf(byte, sizeof byte, "byte %llu", (unsigned long long)offset);
            CHECK_MSG(strstr(e.message, byte) != NULL, "%s: message lacks '%s': %s", name, byte, e.message);
        }
    }
    if (needle) CHECK_MSG(strstr(e.message, needle) != NULL, "%s: message lacks '%s': %s", name, needle, e.message);
    printf("  %-22s %s: %s\n", name, dacvox_status_string(st), e.message);
}

static void one_model(vb *b, uint32_t version)
{
    vb_init(b);
    vb_header(b, version);
    vb_model(b, 1, 1, 1, 1, one_voxel);
}

static void test_container(void)
{
    vb b;
    size_t at;
    /* MAIN claims more children than the file has */
    one_model(&b, 150);
    vb_finish(&b);
    vb_patch32(&b, 16, (uint32_t)(b.len - 20 + 100));
    expect("main overrun", &b, NULL, DACVOX_ERROR_TRUNCATED, "MAIN", 8, NULL);
    vb_free(&b);
    /* a chunk's content runs past MAIN (which itself fits the file) */
    one_model(&b, 150);
    at = vb_begin(&b, "RGBA");
    vb_end(&b, at);
    vb_patch32(&b, at + 4, 5000);
    vb_finish(&b);
    vb_raw(&b, "padding-padding-padding", 23);
    expect("content overrun", &b, NULL, DACVOX_ERROR_MALFORMED, "RGBA", at, "overrun");
    vb_free(&b);
    /* a chunk's children run past MAIN */
    one_model(&b, 150);
    at = vb_begin(&b, "ABCD");
    vb_end(&b, at);
    vb_patch32(&b, at + 8, 0xfffffff0u);
    vb_finish(&b);
    expect("children overrun", &b, NULL, DACVOX_ERROR_MALFORMED, "ABCD", at, "overrun");
    vb_free(&b);
    /* MAIN ends in the middle of a chunk header */
    one_model(&b, 150);
    vb_raw(&b, "SIZE", 4);
    vb_finish(&b);
    expect("partial header", &b, NULL, DACVOX_ERROR_MALFORMED, "MAIN", b.len - 4, NULL);
    vb_free(&b);
    /* not MAIN after the header */
    vb_init(&b);
    vb_raw(&b, "VOX ", 4);
    vb_u32(&b, 150);
    at = vb_begin(&b, "SIZE");
    vb_end(&b, at);
    expect("no MAIN", &b, NULL, DACVOX_ERROR_MALFORMED, "SIZE", 8, "MAIN");
    vb_free(&b);
}

static void test_models(void)
{
    vb b;
    size_t at;
    dacvox_vox_options o;
    /* SIZE far beyond max_model_side (and a product that overflows 64 bits with no limit) */
    vb_init(&b);
    vb_header(&b, 150);
    at = b.len;
    vb_model(&b, 0xffffffffu, 0xffffffffu, 0xffffffffu, 1, one_voxel);
    vb_finish(&b);
    expect("huge SIZE", &b, NULL, DACVOX_ERROR_LIMIT, "SIZE", at + 12, "max_model_side");
    dacvox_vox_options_defaults(&o);
    o.max_model_side = 0xffffffffu; /* nothing is allocated per cell, so this is fine */
    expect("huge SIZE, no limit", &b, &o, DACVOX_OK, NULL, 0, NULL);
    vb_free(&b);
    /* XYZI announces more voxels than it holds */
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 4, 4, 4, 1, one_voxel);
    vb_patch32(&b, b.len - 8, 0xffffffffu);
    at = b.len - 8;
    vb_finish(&b);
    expect("XYZI count", &b, NULL, DACVOX_ERROR_MALFORMED, "XYZI", at, "4294967295");
    vb_free(&b);
    /* a voxel outside its model */
    {
        static const uint8_t v[] = {0, 0, 0, 1, 1, 2, 3, 9};
        vb_init(&b);
        vb_header(&b, 150);
        at = b.len + 24;
        vb_model(&b, 2, 2, 2, 2, v);
        vb_finish(&b);
        expect("voxel outside", &b, NULL, DACVOX_ERROR_MALFORMED, "XYZI", at + 12 + 4 + 4, "outside");
        vb_free(&b);
    }
    /* colour 0: empty, skipped and counted, not an error */
    {
        static const uint8_t v[] = {0, 0, 0, 0, 1, 0, 0, 2};
        dacvox_scene *s = NULL;
        dacvox_error e;
        vb_init(&b);
        vb_header(&b, 150);
        vb_model(&b, 2, 1, 1, 2, v);
        vb_finish(&b);
        CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, NULL, &s, &e), DACVOX_OK);
        if (s) CHECK(s->num_voxels == 1 && s->num_zero_color_voxels == 1);
        dacvox_scene_destroy(s);
        vb_free(&b);
    }
    /* XYZI without SIZE, SIZE without XYZI, SIZE twice */
    vb_init(&b);
    vb_header(&b, 150);
    at = vb_begin(&b, "XYZI");
    vb_u32(&b, 0);
    vb_end(&b, at);
    vb_finish(&b);
    expect("XYZI alone", &b, NULL, DACVOX_ERROR_MALFORMED, "XYZI", at, "SIZE");
    vb_free(&b);
    vb_init(&b);
    vb_header(&b, 150);
    at = vb_begin(&b, "SIZE");
    vb_u32(&b, 1);
    vb_u32(&b, 1);
    vb_u32(&b, 1);
    vb_end(&b, at);
    vb_finish(&b);
    expect("SIZE alone", &b, NULL, DACVOX_ERROR_MALFORMED, "SIZE", at, "XYZI");
    vb_free(&b);
    /* short SIZE */
    vb_init(&b);
    vb_header(&b, 150);
    at = vb_begin(&b, "SIZE");
    vb_u32(&b, 1);
    vb_end(&b, at);
    vb_finish(&b);
    expect("short SIZE", &b, NULL, DACVOX_ERROR_MALFORMED, "SIZE", at + 16, NULL);
    vb_free(&b);
}

static void test_palette_and_others(void)
{
    vb b;
    size_t at;
    int k;
    /* RGBA of 1000 bytes: too short */
    one_model(&b, 150);
    at = vb_begin(&b, "RGBA");
    for (k = 0; k < 1000; k++) vb_u8(&b, 1);
    vb_end(&b, at);
    vb_finish(&b);
    expect("short RGBA", &b, NULL, DACVOX_ERROR_MALFORMED, "RGBA", at + 12, "1020");
    vb_free(&b);
    /* TDCZ, as a MAIN child and in place of MAIN */
    one_model(&b, 150);
    at = vb_begin(&b, "TDCZ");
    vb_u32(&b, 1234);
    vb_end(&b, at);
    vb_finish(&b);
    expect("TDCZ child", &b, NULL, DACVOX_ERROR_UNSUPPORTED, "TDCZ", at, "TDCZ");
    vb_free(&b);
    vb_init(&b);
    vb_raw(&b, "VOX ", 4);
    vb_u32(&b, 150);
    at = vb_begin(&b, "TDCZ");
    vb_u32(&b, 1);
    vb_end(&b, at);
    expect("TDCZ top", &b, NULL, DACVOX_ERROR_UNSUPPORTED, "TDCZ", 8, "TDCZ");
    vb_free(&b);
    /* a dictionary of 2^31-1 pairs, a string of negative length, huge counts */
    one_model(&b, 150);
    at = vb_begin(&b, "LAYR");
    vb_i32(&b, 0);
    vb_u32(&b, 0x7fffffffu);
    vb_end(&b, at);
    vb_finish(&b);
    expect("huge dict", &b, NULL, DACVOX_ERROR_MALFORMED, "LAYR", at + 16, "2147483647");
    vb_free(&b);
    one_model(&b, 150);
    at = vb_begin(&b, "LAYR");
    vb_i32(&b, 0);
    vb_u32(&b, 1);
    vb_i32(&b, -5);
    vb_u32(&b, 0); /* room for the pair, so the count itself passes */
    vb_u32(&b, 0);
    vb_end(&b, at);
    vb_finish(&b);
    expect("negative string", &b, NULL, DACVOX_ERROR_MALFORMED, "LAYR", at + 20, "negative");
    vb_free(&b);
    one_model(&b, 150);
    at = vb_begin(&b, "NOTE");
    vb_u32(&b, 0x40000000u);
    vb_end(&b, at);
    vb_finish(&b);
    expect("huge NOTE", &b, NULL, DACVOX_ERROR_MALFORMED, "NOTE", at + 12, NULL);
    vb_free(&b);
    one_model(&b, 150);
    at = vb_begin(&b, "MATL");
    vb_i32(&b, 300);
    vb_dict(&b, 0);
    vb_end(&b, at);
    vb_finish(&b);
    expect("MATL id", &b, NULL, DACVOX_ERROR_MALFORMED, "MATL", at + 12, "300");
    vb_free(&b);
    one_model(&b, 150);
    at = vb_begin(&b, "MATT");
    vb_i32(&b, 3);
    vb_i32(&b, 0);
    vb_u32(&b, 0);
    vb_u32(&b, 0x7f); /* seven values announced, none present */
    vb_end(&b, at);
    vb_finish(&b);
    expect("MATT values", &b, NULL, DACVOX_ERROR_MALFORMED, "MATT", at + 28, NULL);
    vb_free(&b);
    one_model(&b, 150);
    at = vb_begin(&b, "IMAP");
    vb_u32(&b, 0);
    vb_end(&b, at);
    vb_finish(&b);
    expect("short IMAP", &b, NULL, DACVOX_ERROR_MALFORMED, "IMAP", at + 12, NULL);
    vb_free(&b);
}

static void test_not_vox(void)
{
    vb b;
    int k;
    /* SLAB6: three int32 dimensions, x*y*z bytes, 768-byte palette */
    vb_init(&b);
    vb_u32(&b, 4);
    vb_u32(&b, 3);
    vb_u32(&b, 2);
    for (k = 0; k < 24 + 768; k++) vb_u8(&b, (uint8_t)k);
    expect("SLAB6", &b, NULL, DACVOX_ERROR_NOT_VOX, NULL, 0, "SLAB6");
    vb_free(&b);
    vb_init(&b);
    vb_raw(&b, "\x89PNG\r\n\x1a\n rest of a png", 22);
    expect("PNG", &b, NULL, DACVOX_ERROR_NOT_VOX, NULL, 0, "VOX ");
    vb_free(&b);
    vb_init(&b);
    vb_raw(&b, "VOX", 3);
    expect("3 bytes", &b, NULL, DACVOX_ERROR_TRUNCATED, NULL, 0, NULL);
    vb_free(&b);
    vb_init(&b);
    vb_raw(&b, "VO?", 3);
    expect("3 other bytes", &b, NULL, DACVOX_ERROR_NOT_VOX, NULL, 0, NULL);
    vb_free(&b);
}

static void test_versions(void)
{
    static const uint32_t versions[] = {0, 1, 141, 150, 199, 200, 201, 0xffffffffu};
    size_t i;
    for (i = 0; i < sizeof versions / sizeof versions[0]; i++) {
        vb b;
        dacvox_scene *s = NULL;
        dacvox_error e;
        one_model(&b, versions[i]);
        vb_finish(&b);
        CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, NULL, &s, &e), DACVOX_OK);
        if (s) CHECK(s->version == versions[i] && s->num_voxels == 1);
        dacvox_scene_destroy(s);
        vb_free(&b);
    }
}

static void test_graph(void)
{
    vb b;
    int32_t kid, kids[2];
    size_t at;
    dacvox_vox_options o;
    /* as found in a real file: three nTRN nodes, all id 0, all pointing at node 0 */
    one_model(&b, 150);
    vb_trn(&b, 0, 0, -1, NULL, NULL, NULL, NULL);
    at = b.len;
    vb_trn(&b, 0, 0, -1, NULL, NULL, NULL, NULL);
    vb_trn(&b, 0, 0, -1, NULL, NULL, NULL, NULL);
    vb_finish(&b);
    expect("three node 0", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nTRN", at, "already used");
    vb_free(&b);
    /* a cycle: 0 -> grp 1 -> trn 2 -> grp 1 */
    one_model(&b, 200);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    kid = 2;
    vb_grp(&b, 1, 1, &kid);
    at = b.len;
    vb_trn(&b, 2, 1, -1, NULL, NULL, NULL, NULL);
    vb_finish(&b);
    expect("cycle", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nTRN", at, "cycle");
    vb_free(&b);
    /* dangling child, dangling model */
    one_model(&b, 200);
    at = b.len;
    vb_trn(&b, 0, 7, -1, NULL, NULL, NULL, NULL);
    vb_finish(&b);
    expect("dangling child", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nTRN", at, "does not exist");
    vb_free(&b);
    one_model(&b, 200);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    at = b.len;
    vb_shp(&b, 1, 3);
    vb_finish(&b);
    expect("dangling model", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nSHP", at, "model 3");
    vb_free(&b);
    /* wrong kinds: nTRN -> nTRN, nGRP -> nSHP, root not an nTRN, no node 0 */
    one_model(&b, 200);
    at = b.len;
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    vb_trn(&b, 1, 2, -1, NULL, NULL, NULL, NULL);
    vb_shp(&b, 2, 0);
    vb_finish(&b);
    expect("trn->trn", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nTRN", at, "wrong kind");
    vb_free(&b);
    one_model(&b, 200);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    kid = 2;
    at = b.len;
    vb_grp(&b, 1, 1, &kid);
    vb_shp(&b, 2, 0);
    vb_finish(&b);
    expect("grp->shp", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nGRP", at, "wrong kind");
    vb_free(&b);
    one_model(&b, 200);
    at = b.len;
    vb_shp(&b, 0, 0);
    vb_finish(&b);
    expect("root shape", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nSHP", at, "root");
    vb_free(&b);
    one_model(&b, 200);
    at = b.len;
    vb_trn(&b, 5, 6, -1, NULL, NULL, NULL, NULL);
    vb_shp(&b, 6, 0);
    vb_finish(&b);
    expect("no node 0", &b, NULL, DACVOX_ERROR_SCENE_GRAPH, "nTRN", at, "node 0");
    vb_free(&b);
    /* a shape listing no model; bad _r, _t, _f */
    one_model(&b, 200);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    at = vb_begin(&b, "nSHP");
    vb_i32(&b, 1);
    vb_dict(&b, 0);
    vb_u32(&b, 0);
    vb_end(&b, at);
    vb_finish(&b);
    expect("empty shape", &b, NULL, DACVOX_ERROR_MALFORMED, "nSHP", at + 20, "no model");
    vb_free(&b);
    {
        static const char *const bad_r[] = {"3", "128", "x", "", "5 5"};
        static const char *const bad_t[] = {"1 2", "1 2 3 4", "a b c", "1 2 99999999999", "1,2,3"};
        int k;
        for (k = 0; k < 5; k++) {
            one_model(&b, 200);
            at = b.len;
            vb_trn(&b, 0, 1, -1, NULL, NULL, bad_r[k], NULL);
            vb_shp(&b, 1, 0);
            vb_finish(&b);
            expect("bad _r", &b, NULL, DACVOX_ERROR_MALFORMED, "nTRN", DACVOX_NO_OFFSET, "rotation");
            vb_free(&b);
            one_model(&b, 200);
            vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, bad_t[k]);
            vb_shp(&b, 1, 0);
            vb_finish(&b);
            expect("bad _t", &b, NULL, DACVOX_ERROR_MALFORMED, "nTRN", DACVOX_NO_OFFSET, "translation");
            vb_free(&b);
        }
    }
    /* absurd depth: 0 -> grp -> trn -> grp -> ... 5000 levels */
    {
        int32_t id;
        one_model(&b, 200);
        vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
        for (id = 1; id < 10000; id += 2) {
            kid = id + 1;
            vb_grp(&b, id, 1, &kid);
            vb_trn(&b, id + 1, id + 2, -1, NULL, NULL, NULL, "1 0 0");
        }
        vb_shp(&b, id, 0);
        vb_finish(&b);
        expect("depth", &b, NULL, DACVOX_ERROR_LIMIT, NULL, 0, "max_depth");
        dacvox_vox_options_defaults(&o);
        o.max_depth = 20000;
        {
            dacvox_scene *s = NULL;
            dacvox_error e;
            CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, &o, &s, &e), DACVOX_OK);
            if (s) CHECK(s->num_voxels == 1 && s->voxels[0].x == 5000 && s->instances[0].translation[0] == 5000);
            dacvox_scene_destroy(s);
        }
        vb_free(&b);
    }
    /* exponential sharing: 40 levels of two parents per group -> 2^40 paths */
    {
        int32_t level;
        one_model(&b, 200);
        vb_trn(&b, 0, 1000, -1, NULL, NULL, NULL, NULL);
        for (level = 0; level < 40; level++) {
            int32_t g = 1000 + 3 * level;
            kids[0] = g + 1;
            kids[1] = g + 2;
            vb_grp(&b, g, 2, kids);
            vb_trn(&b, g + 1, g + 3, -1, NULL, NULL, NULL, NULL);
            vb_trn(&b, g + 2, g + 3, -1, NULL, NULL, NULL, NULL);
        }
        vb_grp(&b, 1000 + 3 * 40, 0, kids);
        vb_finish(&b);
        expect("2^40 paths", &b, NULL, DACVOX_ERROR_LIMIT, NULL, 0, "max_nodes");
        vb_free(&b);
    }
    /* translations that add up beyond int32 */
    one_model(&b, 200);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, "2147483647 0 0");
    kid = 2;
    vb_grp(&b, 1, 1, &kid);
    vb_trn(&b, 2, 3, -1, NULL, NULL, NULL, "2147483647 0 0");
    vb_shp(&b, 3, 0);
    vb_finish(&b);
    expect("int32 overflow", &b, NULL, DACVOX_ERROR_MALFORMED, "nSHP", DACVOX_NO_OFFSET, "range");
    vb_free(&b);
}

static void test_limits(void)
{
    vb b;
    dacvox_vox_options o;
    static const uint8_t v[] = {0, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0, 1};
    int32_t models[3] = {0, 0, 0};
    vb_init(&b);
    vb_header(&b, 200);
    vb_model(&b, 3, 1, 1, 3, v);
    vb_scene(&b, 3, models, NULL, NULL);
    vb_finish(&b);
    dacvox_vox_options_defaults(&o);
    o.max_file_bytes = b.len - 1;
    expect("max_file_bytes", &b, &o, DACVOX_ERROR_LIMIT, NULL, 0, "max_file_bytes");
    dacvox_vox_options_defaults(&o);
    o.max_voxels = 2;
    expect("max_voxels (XYZI)", &b, &o, DACVOX_ERROR_LIMIT, "XYZI", DACVOX_NO_OFFSET, "max_voxels");
    o.max_voxels = 8; /* 3 instances x 3 voxels = 9 placed */
    expect("max_voxels (placed)", &b, &o, DACVOX_ERROR_LIMIT, NULL, 0, "max_voxels");
    o.max_voxels = 9;
    expect("max_voxels ok", &b, &o, DACVOX_OK, NULL, 0, NULL);
    dacvox_vox_options_defaults(&o);
    o.max_model_side = 2;
    expect("max_model_side", &b, &o, DACVOX_ERROR_LIMIT, "SIZE", DACVOX_NO_OFFSET, "max_model_side");
    dacvox_vox_options_defaults(&o);
    o.max_nodes = 7; /* 8 node chunks */
    expect("max_nodes", &b, &o, DACVOX_ERROR_LIMIT, NULL, 0, "max_nodes");
    dacvox_vox_options_defaults(&o);
    o.max_depth = 2; /* trn 0, grp 1, trn k: 3 */
    expect("max_depth", &b, &o, DACVOX_ERROR_LIMIT, NULL, 0, "max_depth");
    o.max_depth = 3;
    expect("max_depth ok", &b, &o, DACVOX_OK, NULL, 0, NULL);
    vb_free(&b);
}

int main(void)
{
    test_container();
    test_models();
    test_palette_and_others();
    test_not_vox();
    test_versions();
    test_graph();
    test_limits();
    return tu_finish("test_vox_hostile");
}
