/* Flattening rules, with expectations worked out by hand from
 * world = floor(R (p + 0.5 - floor(s/2)) + t):
 *   size 1: p=0 -> 0 (flipped -1); size 2: p=0,1 -> -1,0 (flipped 0,-1);
 *   size 3: p=0,1,2 -> -1,0,1 (flipped 0,-1,-2); size 4: p=0,3 -> -2,1 (flipped 1,-2).
 * Also: overlap precedence (version >= 200 first instance wins, older last), hidden
 * instances (own flag, layer, enclosing group) with and without include_hidden, shared
 * nodes, XYZI duplicates (last wins) and colour 0 (empty, counted), frames (_f in nTRN and
 * nSHP, PACK animations), flatten off, sorted output and bbox. */
#include "harness.h"
#include "test_vox_builder.h"

#include <string.h>

static dacvox_scene *read_with(const vb *b, int include_hidden, int32_t frame)
{
    dacvox_vox_options o;
    dacvox_scene *s = NULL;
    dacvox_error e;
    dacvox_status st;
    dacvox_vox_options_defaults(&o);
    o.include_hidden = include_hidden;
    o.frame = frame;
    st = dacvox_vox_read_memory(b->p, b->len, &o, &s, &e);
    CHECK_MSG(st == DACVOX_OK, "%s", st ? e.message : "");
    return s;
}

/* A line of `size` voxels along x (colour = 1 + x), placed by one nTRN with _r = r. */
static void parity_case(uint32_t size, const char *r, const char *t, const int32_t *expect_x, int32_t expect_y)
{
    uint8_t xyzi[16];
    uint32_t i;
    vb b;
    dacvox_scene *s;
    int32_t model = 0;
    const char *rs[1], *ts[1];
    rs[0] = r;
    ts[0] = t;
    for (i = 0; i < size; i++) {
        xyzi[4 * i] = (uint8_t)i;
        xyzi[4 * i + 1] = 0;
        xyzi[4 * i + 2] = 0;
        xyzi[4 * i + 3] = (uint8_t)(1 + i);
    }
    vb_init(&b);
    vb_header(&b, 200);
    vb_model(&b, size, 1, 1, size, xyzi);
    vb_scene(&b, 1, &model, rs, ts);
    vb_finish(&b);
    s = read_with(&b, 0, DACVOX_FRAME_STATIC);
    if (s) {
        uint64_t k;
        CHECK(s->num_voxels == size);
        for (k = 0; k < s->num_voxels; k++) {
            const dacvox_voxel *v = &s->voxels[k];
            CHECK_MSG(v->x == expect_x[v->c - 1] && v->y == expect_y && v->z == expect_y,
                      "size %u r=%s: voxel p=%d at (%d,%d,%d), expected x=%d", size, r ? r : "-", v->c - 1, v->x,
                      v->y, v->z, expect_x[v->c - 1]);
        }
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_parity(void)
{
    /* identity is 4 (row 0 -> x, row 1 -> y); 20 = identity with row 0 negated (x flipped) */
    static const int32_t s1[] = {0}, s1f[] = {-1};
    static const int32_t s2[] = {-1, 0}, s2f[] = {0, -1};
    static const int32_t s3[] = {-1, 0, 1}, s3f[] = {0, -1, -2};
    static const int32_t s4[] = {-2, -1, 0, 1}, s4f[] = {1, 0, -1, -2};
    static const int32_t s3t[] = {9, 10, 11}, s4ft[] = {-4, -5, -6, -7};
    parity_case(1, NULL, NULL, s1, 0);
    parity_case(1, "20", NULL, s1f, 0);
    parity_case(2, NULL, NULL, s2, 0);
    parity_case(2, "20", NULL, s2f, 0);
    parity_case(3, "4", NULL, s3, 0);
    parity_case(3, "20", NULL, s3f, 0);
    parity_case(4, NULL, NULL, s4, 0);
    parity_case(4, "20", NULL, s4f, 0);
    parity_case(3, NULL, "10 0 0", s3t, 0);
    parity_case(4, "20", "-5 0 0", s4ft, 0);
    /* y and z of a size-1 axis: 0 + 0.5 - 0 -> 0, with t = 3 -> 3 */
    {
        static const int32_t x[] = {2, 3};
        parity_case(2, NULL, "3 3 3", x, 3);
    }
}

/* Two single-voxel models, both at world cell (0,0,0), in instance order A then B. */
static void test_overlap(uint32_t version, uint8_t expect)
{
    static const uint8_t a[] = {0, 0, 0, 10}, c[] = {0, 0, 0, 20};
    vb b;
    dacvox_scene *s;
    int32_t models[2] = {0, 1};
    vb_init(&b);
    vb_header(&b, version);
    vb_model(&b, 1, 1, 1, 1, a);
    vb_model(&b, 1, 1, 1, 1, c);
    vb_scene(&b, 2, models, NULL, NULL);
    vb_finish(&b);
    s = read_with(&b, 0, DACVOX_FRAME_STATIC);
    if (s) CHECK_MSG(s->num_voxels == 1 && s->voxels[0].c == expect, "version %u: colour %u", version, s->voxels[0].c);
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_hidden(void)
{
    /* node 0 -> grp 1 -> [trn 2 (visible) -> shp 3, trn 4 (_hidden) -> shp 5,
     *                     trn 6 (layer 1, hidden layer) -> shp 7,
     *                     trn 8 (_hidden, a group) -> grp 9 -> trn 10 -> shp 11] */
    static const uint8_t m[4][4] = {{0, 0, 0, 1}, {0, 0, 0, 2}, {0, 0, 0, 3}, {0, 0, 0, 4}};
    static const int32_t kids[4] = {2, 4, 6, 8};
    int32_t k10 = 10;
    vb b;
    dacvox_scene *s;
    int i;
    vb_init(&b);
    vb_header(&b, 200);
    for (i = 0; i < 4; i++) vb_model(&b, 1, 1, 1, 1, m[i]);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    vb_grp(&b, 1, 4, kids);
    vb_trn(&b, 2, 3, 0, "visible", "0", NULL, "0 0 0");
    vb_shp(&b, 3, 0);
    vb_trn(&b, 4, 5, 0, "own", "1", NULL, "1 0 0");
    vb_shp(&b, 5, 1);
    vb_trn(&b, 6, 7, 1, "layer", NULL, NULL, "2 0 0");
    vb_shp(&b, 7, 2);
    vb_trn(&b, 8, 9, 0, "group", "1", NULL, "3 0 0");
    vb_grp(&b, 9, 1, &k10);
    vb_trn(&b, 10, 11, 0, "inner", NULL, NULL, NULL);
    vb_shp(&b, 11, 3);
    vb_layr(&b, 0, "zero", "0", NULL);
    vb_layr(&b, 1, "one", "1", NULL);
    vb_finish(&b);
    s = read_with(&b, 0, DACVOX_FRAME_STATIC);
    if (s) {
        CHECK(s->num_instances == 4 && s->num_hidden_instances == 3);
        CHECK(s->num_instances == 4 && !s->instances[0].hidden && s->instances[1].hidden && s->instances[2].hidden &&
              s->instances[3].hidden);
        CHECK(s->num_voxels == 1 && s->voxels[0].c == 1 && s->voxels[0].x == 0);
        CHECK(s->num_instances == 4 && !strcmp(s->instances[3].name, "inner") && s->instances[2].layer == 1);
        CHECK(s->num_instances == 4 && s->instances[3].translation[0] == 3);
    }
    dacvox_scene_destroy(s);
    s = read_with(&b, 1, DACVOX_FRAME_STATIC);
    if (s) {
        uint64_t k;
        CHECK(s->num_voxels == 4);
        for (k = 0; k < s->num_voxels; k++) CHECK(s->voxels[k].x == (int32_t)k && s->voxels[k].c == k + 1);
        CHECK(s->bbox_min[0] == 0 && s->bbox_max[0] == 3 && s->bbox_min[1] == 0 && s->bbox_max[2] == 0);
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_shared_nodes(void)
{
    /* grp 3 (holding trn 4 -> shp 5) is placed by trn 1 and trn 2: two instances */
    static const uint8_t m[] = {0, 0, 0, 7};
    static const int32_t kids[2] = {1, 2};
    int32_t k4 = 4;
    vb b;
    dacvox_scene *s;
    vb_init(&b);
    vb_header(&b, 200);
    vb_model(&b, 1, 1, 1, 1, m);
    vb_trn(&b, 0, 6, -1, NULL, NULL, NULL, NULL);
    vb_grp(&b, 6, 2, kids);
    vb_trn(&b, 1, 3, 0, NULL, NULL, NULL, "0 0 0");
    vb_trn(&b, 2, 3, 0, NULL, NULL, "20", "10 0 0");
    vb_grp(&b, 3, 1, &k4);
    vb_trn(&b, 4, 5, 0, NULL, NULL, NULL, "1 0 0");
    vb_shp(&b, 5, 0);
    vb_finish(&b);
    s = read_with(&b, 0, DACVOX_FRAME_STATIC);
    if (s) {
        CHECK(s->num_instances == 2 && s->instances[0].node_id == 5 && s->instances[1].node_id == 5);
        /* (0.5 + 1) = 1.5 -> 1; flipped: -(0.5 + 1) + 10 = 8.5 -> 8 */
        CHECK(s->num_voxels == 2 && s->voxels[0].x == 1 && s->voxels[1].x == 8);
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_duplicates_and_zero(void)
{
    /* (0,0,0): 3 then 4 -> 4; (1,0,0): 5 then 0 -> empty; (0,1,0): 0 -> empty */
    static const uint8_t m[] = {0, 0, 0, 3, 1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 0, 4, 1, 0, 0, 0};
    vb b;
    dacvox_scene *s;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 2, 2, 1, 5, m);
    vb_finish(&b);
    s = read_with(&b, 0, DACVOX_FRAME_STATIC);
    if (s) {
        CHECK(s->num_voxels == 1 && s->voxels[0].c == 4 && s->voxels[0].x == -1 && s->voxels[0].y == -1);
        CHECK(s->num_zero_color_voxels == 2 && s->num_overwritten_voxels == 2);
        CHECK(s->models[0].num_voxels == 5 && !memcmp(s->models[0].xyzi, m, sizeof m)); /* kept as stored */
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_frames(void)
{
    /* nTRN 2 frames: _f 0 -> x 0, _f 5 -> x 10 (order listed: _f 5 first). nSHP 3 lists
     * model 1 (_f 4) then model 0 (_f 0). */
    static const uint8_t m0[] = {0, 0, 0, 1}, m1[] = {0, 0, 0, 2};
    int32_t k2 = 2;
    vb b;
    size_t at;
    static const int32_t frames[] = {DACVOX_FRAME_STATIC, 0, 3, 4, 5, 99};
    static const int32_t expect_x[] = {10, 0, 0, 0, 10, 10};
    static const uint8_t expect_c[] = {2, 1, 1, 2, 2, 2};
    int i;
    vb_init(&b);
    vb_header(&b, 200);
    vb_model(&b, 1, 1, 1, 1, m0);
    vb_model(&b, 1, 1, 1, 1, m1);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    vb_grp(&b, 1, 1, &k2);
    at = vb_begin(&b, "nTRN");
    vb_i32(&b, 2);
    vb_dict(&b, 0);
    vb_i32(&b, 3);
    vb_i32(&b, -1);
    vb_i32(&b, 0);
    vb_u32(&b, 2);
    vb_dict(&b, 2, "_f", "5", "_t", "10 0 0");
    vb_dict(&b, 1, "_t", "0 0 0"); /* no _f: frame 0 */
    vb_end(&b, at);
    at = vb_begin(&b, "nSHP");
    vb_i32(&b, 3);
    vb_dict(&b, 0);
    vb_u32(&b, 2);
    vb_i32(&b, 1);
    vb_dict(&b, 1, "_f", "4");
    vb_i32(&b, 0);
    vb_dict(&b, 1, "_f", "0");
    vb_end(&b, at);
    vb_finish(&b);
    for (i = 0; i < 6; i++) {
        dacvox_scene *s = read_with(&b, 0, frames[i]);
        if (s)
            CHECK_MSG(s->num_voxels == 1 && s->voxels[0].x == expect_x[i] && s->voxels[0].c == expect_c[i],
                      "frame %d: x %d c %u", frames[i], s->voxels[0].x, s->voxels[0].c);
        dacvox_scene_destroy(s);
    }
    vb_free(&b);
}

static void test_pack_frames(void)
{
    static const uint8_t m[3][4] = {{0, 0, 0, 1}, {0, 0, 0, 2}, {0, 0, 0, 3}};
    vb b;
    int i;
    static const int32_t frames[] = {DACVOX_FRAME_STATIC, 0, 1, 2, 4};
    static const uint8_t expect[] = {1, 1, 2, 3, 2};
    vb_init(&b);
    vb_header(&b, 150);
    for (i = 0; i < 3; i++) vb_model(&b, 1, 1, 1, 1, m[i]);
    vb_finish(&b);
    for (i = 0; i < 5; i++) {
        dacvox_scene *s = read_with(&b, 0, frames[i]);
        if (s) {
            CHECK(s->num_models == 3 && s->num_instances == 1);
            CHECK_MSG(s->num_voxels == 1 && s->voxels[0].c == expect[i], "PACK frame %d", frames[i]);
        }
        dacvox_scene_destroy(s);
    }
    vb_free(&b);
}

static void test_sorted_no_flatten(void)
{
    static const uint8_t m[] = {2, 0, 0, 1, 0, 2, 0, 2, 0, 0, 2, 3, 1, 1, 1, 4, 0, 0, 0, 5};
    vb b;
    dacvox_scene *s;
    dacvox_vox_options o;
    dacvox_error e;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 3, 3, 3, 5, m);
    vb_finish(&b);
    s = read_with(&b, 0, DACVOX_FRAME_STATIC);
    if (s) {
        /* centred: -1 + p; (x,y,z) order */
        static const int32_t expect[5][4] = {{-1, -1, -1, 5}, {-1, -1, 1, 3}, {-1, 1, -1, 2}, {0, 0, 0, 4},
                                             {1, -1, -1, 1}};
        uint64_t k;
        CHECK(s->num_voxels == 5);
        for (k = 0; k < 5 && k < s->num_voxels; k++)
            CHECK(s->voxels[k].x == expect[k][0] && s->voxels[k].y == expect[k][1] && s->voxels[k].z == expect[k][2] &&
                  s->voxels[k].c == expect[k][3]);
        CHECK(s->bbox_min[0] == -1 && s->bbox_min[1] == -1 && s->bbox_min[2] == -1);
        CHECK(s->bbox_max[0] == 1 && s->bbox_max[1] == 1 && s->bbox_max[2] == 1);
    }
    dacvox_scene_destroy(s);
    dacvox_vox_options_defaults(&o);
    o.flatten = 0;
    s = NULL;
    CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, &o, &s, &e), DACVOX_OK);
    if (s) CHECK(s->num_voxels == 0 && s->voxels == NULL && s->num_instances == 1 && s->bbox_max[0] == 0);
    dacvox_scene_destroy(s);
    vb_free(&b);
}

int main(void)
{
    test_parity();
    test_overlap(200, 10);
    test_overlap(150, 20);
    test_overlap(141, 20);
    test_overlap(201, 10);
    test_hidden();
    test_shared_nodes();
    test_duplicates_and_zero();
    test_frames();
    test_pack_frames();
    test_sorted_no_flatten();
    return tu_finish("test_vox_flatten");
}
