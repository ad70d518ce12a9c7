/* The CPU renderer over a test intersector of its own (a few unit cells, slab tests in double):
 * every pixel against the shading rule computed here, shadows, the work counts, rectangles that
 * tile an image giving the same bytes as one call, and bad arguments. */
#include "harness.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct cells {
    int n;
    int32_t c[16][4]; /* x, y, z, palette index */
} cells;

/* Entry t and entered face of the ray into the unit cube at p; 0 if it misses (t < 0 excluded
 * unless the origin is inside, where t = 0 and the normal is 0). */
static int slab(const double o[3], const double d[3], const int32_t p[3], double *t_out, int normal[3])
{
    double t0 = -INFINITY, t1 = INFINITY;
    int axis = -1, i, inside = 1;
    for (i = 0; i < 3; i++) {
        double lo = p[i], hi = p[i] + 1.0;
        if (o[i] < lo || o[i] >= hi) inside = 0;
        if (d[i] == 0.0) {
            if (o[i] < lo || o[i] >= hi) return 0;
        } else {
            double a = (lo - o[i]) / d[i], b = (hi - o[i]) / d[i];
            if (a > b) { double s = a; a = b; b = s; }
            if (a > t0) { t0 = a; axis = i; }
            if (b < t1) t1 = b;
        }
    }
    normal[0] = normal[1] = normal[2] = 0;
    if (inside) { *t_out = 0.0; return 1; }
    if (t0 > t1 || t0 < 0.0 || axis < 0) return 0;
    normal[axis] = d[axis] > 0 ? -1 : 1;
    *t_out = t0;
    return 1;
}

static int first_hit_d(const cells *s, const double o[3], const double d[3], double *t, int normal[3], int *which)
{
    int i, found = 0;
    for (i = 0; i < s->n; i++) {
        double ti;
        int ni[3];
        if (slab(o, d, s->c[i], &ti, ni) && (!found || ti < *t)) {
            found = 1;
            *t = ti;
            memcpy(normal, ni, sizeof ni);
            *which = i;
        }
    }
    return found;
}

static void test_first_hits(const void *scene, const dacvox_ray *rays, size_t count, dacvox_hit *hits)
{
    const cells *s = (const cells *)scene;
    size_t r;
    for (r = 0; r < count; r++) {
        double o[3], d[3], t;
        int n[3], w, i;
        dacvox_hit *hit = &hits[r];
        for (i = 0; i < 3; i++) {
            o[i] = rays[r].origin[i];
            d[i] = rays[r].dir[i];
        }
        memset(hit, 0, sizeof *hit);
        if (!first_hit_d(s, o, d, &t, n, &w) || t > rays[r].t_max) continue;
        hit->hit = 1;
        hit->t = (float)t;
        for (i = 0; i < 3; i++) {
            hit->cell[i] = s->c[w][i];
            hit->normal[i] = n[i];
        }
        hit->color = (uint32_t)s->c[w][3];
    }
}

static void test_any_hits(const void *scene, const dacvox_ray *rays, size_t count, uint8_t *occluded)
{
    size_t r;
    for (r = 0; r < count; r++) {
        dacvox_hit h;
        test_first_hits(scene, &rays[r], 1, &h);
        occluded[r] = (uint8_t)h.hit;
    }
}

static void make_tracer(dacvox_tracer *tr, const cells *s)
{
    int i;
    memset(tr, 0, sizeof *tr);
    tr->first_hits = test_first_hits;
    tr->any_hits = test_any_hits;
    tr->scene = s;
    for (i = 0; i < 256; i++) {
        tr->palette[i].r = (uint8_t)i;
        tr->palette[i].g = (uint8_t)(255 - i);
        tr->palette[i].b = (uint8_t)(i * 7);
        tr->palette[i].a = 255;
    }
}

static uint8_t expect_channel(int v, double k)
{
    double x = floor(v * k + 0.5);
    return (uint8_t)(x > 255 ? 255 : x);
}

/* Distance in cells from the point where the ray enters a cell to the nearest edge of that
 * face: pixels within a hair of an edge may legitimately go either way in float. */
static double edge_margin(const double o[3], const double d[3], double t, const int32_t p[3], const int n[3])
{
    double m = 1.0;
    int i;
    for (i = 0; i < 3; i++) {
        double v = o[i] + t * d[i] - p[i];
        if (n[i] != 0) continue;
        if (v < m) m = v;
        if (1.0 - v < m) m = 1.0 - v;
    }
    return m;
}

/* Renders a scene and checks every pixel against shading computed here in double. */
static void check_scene(const cells *s, const dacvox_camera *cam, int shadows, int min_hits, int min_shadowed)
{
    dacvox_tracer tr;
    dacvox_render_options o;
    dacvox_render_stats st;
    static uint8_t img[64 * 48 * 4];
    dacvox_ray_frame f;
    double L[3], len;
    uint32_t x, y;
    uint64_t hits = 0, shadow_rays = 0, shadowed = 0;
    make_tracer(&tr, s);
    dacvox_render_options_defaults(&o);
    o.shadows = shadows;
    memset(&st, 0, sizeof st);
    memset(img, 0xAB, sizeof img);
    CHECK(cam->width * cam->height * 4 <= sizeof img);
    CHECK_STATUS(dacvox_render_rect(&tr, cam, &o, 0, 0, cam->width, cam->height, img, cam->width * 4, &st, NULL),
                 DACVOX_OK);
    CHECK_STATUS(dacvox_camera_frame(cam, &f, NULL), DACVOX_OK);
    len = sqrt((double)o.light_dir[0] * o.light_dir[0] + (double)o.light_dir[1] * o.light_dir[1] +
               (double)o.light_dir[2] * o.light_dir[2]);
    L[0] = o.light_dir[0] / len;
    L[1] = o.light_dir[1] / len;
    L[2] = o.light_dir[2] / len;
    for (y = 0; y < cam->height; y++)
        for (x = 0; x < cam->width; x++) {
            const uint8_t *p = img + 4 * ((size_t)y * cam->width + x);
            float of[3], df[3];
            double od[3], dd[3], t, k = 1.0;
            int n[3], w, i;
            uint8_t e[3];
            dacvox_camera_ray(&f, x, y, of, df);
            for (i = 0; i < 3; i++) {
                od[i] = of[i];
                dd[i] = df[i];
            }
            CHECK(p[3] == 255);
            if (!first_hit_d(s, od, dd, &t, n, &w)) {
                CHECK_MSG(p[0] == o.background.r && p[1] == o.background.g && p[2] == o.background.b,
                          "pixel (%u, %u) should be background", x, y);
                continue;
            }
            hits++;
            if (n[0] || n[1] || n[2]) {
                double lam = n[0] * L[0] + n[1] * L[1] + n[2] * L[2];
                if (lam < 0) lam = 0;
                if (lam > 0 && shadows) {
                    /* From the entered face, just outside, towards the light. */
                    double q[3], tq;
                    int nq[3], wq;
                    for (i = 0; i < 3; i++) q[i] = od[i] + t * dd[i] + n[i] * (1.0 / 64.0);
                    shadow_rays++;
                    if (first_hit_d(s, q, L, &tq, nq, &wq)) {
                        lam = 0;
                        shadowed++;
                    }
                }
                k = o.ambient + (1.0 - o.ambient) * lam;
            }
            e[0] = expect_channel(tr.palette[s->c[w][3]].r, k);
            e[1] = expect_channel(tr.palette[s->c[w][3]].g, k);
            e[2] = expect_channel(tr.palette[s->c[w][3]].b, k);
            if (edge_margin(od, dd, t, s->c[w], n) < 1e-3) continue;
            for (i = 0; i < 3; i++)
                CHECK_MSG(abs((int)p[i] - (int)e[i]) <= 1, "pixel (%u, %u) channel %d: %d vs %d", x, y, i, p[i],
                          e[i]);
        }
    CHECK(st.primary_rays == (uint64_t)cam->width * cam->height);
    CHECK_MSG(st.hits == hits, "hits %llu vs %llu", (unsigned long long)st.hits, (unsigned long long)hits);
    CHECK_MSG((int)hits >= min_hits, "only %llu hits", (unsigned long long)hits);
    if (shadows) {
        CHECK_MSG(st.shadow_rays == shadow_rays, "shadow rays %llu vs %llu", (unsigned long long)st.shadow_rays,
                  (unsigned long long)shadow_rays);
        CHECK_MSG((int)shadowed >= min_shadowed, "%llu shadowed pixels of %llu shadow rays",
                  (unsigned long long)shadowed,
                  (unsigned long long)shadow_rays);
    } else {
        CHECK(st.shadow_rays == 0);
    }
}

static dacvox_camera orbit_cam(const cells *s, double az, double el, uint32_t w, uint32_t h)
{
    dacvox_camera cam;
    int32_t lo[3], hi[3];
    int i, j;
    for (i = 0; i < 3; i++) lo[i] = hi[i] = s->c[0][i];
    for (j = 1; j < s->n; j++)
        for (i = 0; i < 3; i++) {
            if (s->c[j][i] < lo[i]) lo[i] = s->c[j][i];
            if (s->c[j][i] > hi[i]) hi[i] = s->c[j][i];
        }
    memset(&cam, 0, sizeof cam);
    cam.fov_y_deg = 50;
    cam.width = w;
    cam.height = h;
    CHECK_STATUS(dacvox_camera_orbit(&cam, lo, hi, az, el, 1.0, NULL), DACVOX_OK);
    return cam;
}

static void test_pixels(void)
{
    /* One cell; then a floor of cells with a tower that casts a shadow towards -light. */
    cells one = {1, {{3, -2, 5, 77}}};
    cells shadow = {15,
                    {{0, 0, 0, 10}, {1, 0, 0, 20}, {2, 0, 0, 30}, {3, 0, 0, 40}, {0, 1, 0, 50},
                     {1, 1, 0, 60}, {2, 1, 0, 70}, {3, 1, 0, 80}, {0, 2, 0, 90}, {1, 2, 0, 100},
                     {2, 2, 0, 110}, {3, 2, 0, 120}, {2, 1, 1, 130}, {2, 1, 2, 140}, {2, 1, 3, 150}}};
    dacvox_camera cam = orbit_cam(&one, 30, 20, 64, 48);
    check_scene(&one, &cam, 0, 100, 0);
    check_scene(&shadow, &cam, 0, 0, 0);
    cam = orbit_cam(&shadow, 200, 50, 64, 48);
    check_scene(&shadow, &cam, 0, 100, 0);
    check_scene(&shadow, &cam, 1, 100, 8);
    cam = orbit_cam(&shadow, 150, 35, 60, 40);
    check_scene(&shadow, &cam, 1, 100, 8);
    /* From inside a cell: every ray hits it at t = 0, fully lit. */
    memset(&cam, 0, sizeof cam);
    cam.eye[0] = 3.5; cam.eye[1] = -1.5; cam.eye[2] = 5.5;
    cam.target[0] = 10; cam.up[2] = 1;
    cam.fov_y_deg = 90; cam.width = 16; cam.height = 16;
    check_scene(&one, &cam, 1, 256, 0);
}

/* Rectangles that tile the image give the bytes of one whole-image call. */
static void test_tiles(void)
{
    cells s = {3, {{0, 0, 0, 5}, {1, 0, 0, 6}, {1, 1, 1, 7}}};
    dacvox_camera cam = orbit_cam(&s, 30, 20, 50, 30);
    dacvox_tracer tr;
    dacvox_render_options o;
    dacvox_render_stats a, b;
    static uint8_t whole[50 * 30 * 4], tiled[50 * 30 * 4];
    uint32_t x, y;
    make_tracer(&tr, &s);
    dacvox_render_options_defaults(&o);
    o.shadows = 1;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 0, 0, 50, 30, whole, 200, &a, NULL), DACVOX_OK);
    memset(tiled, 0, sizeof tiled);
    for (y = 0; y < 30; y += 7)
        for (x = 0; x < 50; x += 11) {
            uint32_t w = x + 11 > 50 ? 50 - x : 11, h = y + 7 > 30 ? 30 - y : 7;
            CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, x, y, w, h, tiled + y * 200 + x * 4, 200, &b, NULL),
                         DACVOX_OK);
        }
    CHECK(memcmp(whole, tiled, sizeof whole) == 0);
    CHECK(a.primary_rays == b.primary_rays && a.hits == b.hits && a.shadow_rays == b.shadow_rays);
    CHECK(a.hits > 0);
}

static void test_bad_arguments(void)
{
    cells s = {1, {{0, 0, 0, 1}}};
    dacvox_camera cam = orbit_cam(&s, 30, 20, 8, 8);
    dacvox_tracer tr;
    dacvox_render_options o;
    uint8_t img[8 * 8 * 4];
    dacvox_error e;
    make_tracer(&tr, &s);
    dacvox_render_options_defaults(&o);
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, NULL, 0, 0, 8, 8, img, 32, NULL, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 4, 0, 5, 8, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "outside") != NULL);
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 0, 9, 1, 0, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 0, 0, 8, 8, img, 16, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_render_rect(NULL, &cam, &o, 0, 0, 8, 8, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    o.ambient = 1.5f;
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 0, 0, 8, 8, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_render_options_defaults(&o);
    o.light_dir[0] = o.light_dir[1] = o.light_dir[2] = 0;
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 0, 0, 8, 8, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_render_options_defaults(&o);
    o.struct_size = 4;
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, &o, 0, 0, 8, 8, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    cam.width = 0;
    CHECK_STATUS(dacvox_render_rect(&tr, &cam, NULL, 0, 0, 0, 0, img, 32, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
}

int main(void)
{
    test_pixels();
    test_tiles();
    test_bad_arguments();
    return tu_finish("test_render_rect");
}
