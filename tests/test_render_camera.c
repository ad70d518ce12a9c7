/* Cameras: pixel rays against the closed-form pinhole projection of an axis-aligned camera,
 * orbit placement (distance, azimuth, elevation), rays through the image centre, bad input. */
#include "harness.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846

static double angle_between(const double a[3], const double b[3])
{
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    double la = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), lb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    double c = d / (la * lb);
    if (c > 1.0) c = 1.0;
    if (c < -1.0) c = -1.0;
    return acos(c);
}

/* Camera at (1, 2, 3) looking along +y with z up: right is +x, so pixel (px, py) looks along
 * (tan(fov/2) * aspect * (2 (px + 0.5) / W - 1), 1, tan(fov/2) * (1 - 2 (py + 0.5) / H)). */
static void test_axis_aligned(void)
{
    dacvox_camera cam;
    dacvox_ray_frame f;
    uint32_t W = 37, H = 20, px, py;
    double h;
    memset(&cam, 0, sizeof cam);
    cam.eye[0] = 1; cam.eye[1] = 2; cam.eye[2] = 3;
    cam.target[0] = 1; cam.target[1] = 12; cam.target[2] = 3;
    cam.up[2] = 1;
    cam.fov_y_deg = 60.0;
    cam.width = W;
    cam.height = H;
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, NULL), DACVOX_OK);
    CHECK(f.width == W && f.height == H);
    h = tan(30.0 * PI / 180.0);
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++) {
            float o[3], d[3];
            double ex = h * ((double)W / H) * (2.0 * (px + 0.5) / W - 1.0), ez = h * (1.0 - 2.0 * (py + 0.5) / H);
            dacvox_camera_ray(&f, px, py, o, d);
            CHECK(o[0] == 1.0f && o[1] == 2.0f && o[2] == 3.0f);
            CHECK_MSG(fabs(d[0] - ex) < 1e-5 && fabs(d[1] - 1.0) < 1e-5 && fabs(d[2] - ez) < 1e-5,
                      "pixel (%u, %u): (%g %g %g) vs (%g 1 %g)", px, py, d[0], d[1], d[2], ex, ez);
        }
}

/* Any camera: the ray through the centre of the middle pixel of an odd-sized image points at the
 * target with length 1, and the corner pixels' rays make the field of view's angles. */
static void test_centre_and_corners(void)
{
    tu_rng r;
    int n;
    tu_rng_seed(&r, 42);
    for (n = 0; n < 200; n++) {
        dacvox_camera cam;
        dacvox_ray_frame f;
        float o[3], d[3];
        double dd[3], fwd[3], len, top[3], bottom[3];
        int i;
        memset(&cam, 0, sizeof cam);
        for (i = 0; i < 3; i++) {
            cam.eye[i] = (double)tu_rng_below(&r, 2000) - 1000.0;
            cam.target[i] = (double)tu_rng_below(&r, 2000) - 1000.0;
        }
        cam.up[2] = 1;
        cam.fov_y_deg = 10.0 + tu_rng_below(&r, 150);
        cam.width = 1 + 2 * tu_rng_below(&r, 50);
        cam.height = 1 + 2 * tu_rng_below(&r, 50);
        if (dacvox_camera_frame(&cam, &f, NULL) != DACVOX_OK) continue; /* eye = target or vertical view */
        dacvox_camera_ray(&f, cam.width / 2, cam.height / 2, o, d);
        for (i = 0; i < 3; i++) {
            dd[i] = d[i];
            fwd[i] = cam.target[i] - cam.eye[i];
        }
        len = sqrt(dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]);
        CHECK_MSG(fabs(len - 1.0) < 1e-5, "centre ray length %g", len);
        CHECK(angle_between(dd, fwd) < 1e-4);
        /* Top and bottom edges of the middle column: the vertical field of view, less one pixel. */
        dacvox_camera_ray(&f, cam.width / 2, 0, o, d);
        for (i = 0; i < 3; i++) top[i] = d[i];
        dacvox_camera_ray(&f, cam.width / 2, cam.height - 1, o, d);
        for (i = 0; i < 3; i++) bottom[i] = d[i];
        if (cam.height > 1) {
            double hh = tan(cam.fov_y_deg * PI / 360.0) * (1.0 - 1.0 / cam.height);
            double expect = 2.0 * atan(hh);
            CHECK_MSG(fabs(angle_between(top, bottom) - expect) < 1e-4, "fov %g: %g vs %g", cam.fov_y_deg,
                      angle_between(top, bottom), expect);
            CHECK(top[2] >= bottom[2]); /* up is up: z = up, row 0 on top */
        }
    }
}

static void test_orbit(void)
{
    const int32_t lo[3] = {-10, 4, 0}, hi[3] = {9, 15, 40};
    const double centre[3] = {0.0, 10.0, 20.5};
    double radius = 0.5 * sqrt(20.0 * 20.0 + 12.0 * 12.0 + 41.0 * 41.0);
    dacvox_camera cam;
    double az, el;
    memset(&cam, 0, sizeof cam);
    cam.fov_y_deg = 40.0;
    cam.width = 64;
    cam.height = 48;
    for (az = -360.0; az <= 360.0; az += 45.0)
        for (el = -80.0; el <= 80.0; el += 40.0) {
            double v[3], dist, horiz;
            int i;
            CHECK_STATUS(dacvox_camera_orbit(&cam, lo, hi, az, el, 1.0, NULL), DACVOX_OK);
            for (i = 0; i < 3; i++) {
                v[i] = cam.eye[i] - centre[i];
                CHECK(cam.target[i] == centre[i]);
            }
            dist = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            /* The bounding sphere subtends half the field of view. */
            CHECK_MSG(fabs(asin(radius / dist) * 2.0 - 20.0 * PI / 180.0) < 1e-9, "distance %g", dist);
            CHECK(fabs(v[2] / dist - sin(el * PI / 180.0)) < 1e-9);
            horiz = sqrt(v[0] * v[0] + v[1] * v[1]);
            /* Azimuth 0 looks along +y from the -y side; 90 looks along -x. */
            CHECK(fabs(v[0] - horiz * sin(az * PI / 180.0)) < 1e-6);
            CHECK(fabs(v[1] + horiz * cos(az * PI / 180.0)) < 1e-6);
            CHECK(cam.up[0] == 0 && cam.up[1] == 0 && cam.up[2] == 1);
        }
    CHECK_STATUS(dacvox_camera_orbit(&cam, lo, hi, 30.0, 20.0, 2.5, NULL), DACVOX_OK);
    {
        double v[3] = {cam.eye[0] - centre[0], cam.eye[1] - centre[1], cam.eye[2] - centre[2]};
        double dist = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        CHECK(fabs(dist - 2.5 * radius / sin(10.0 * PI / 180.0)) < 1e-6);
    }
}

static void test_bad_input(void)
{
    const int32_t lo[3] = {0, 0, 0}, hi[3] = {3, 3, 3}, bad_hi[3] = {3, -1, 3};
    dacvox_camera cam, good;
    dacvox_ray_frame f;
    dacvox_error e;
    memset(&good, 0, sizeof good);
    good.fov_y_deg = 45;
    good.width = 8;
    good.height = 8;
    CHECK_STATUS(dacvox_camera_orbit(&good, lo, hi, 30, 20, 1, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_camera_frame(&good, &f, &e), DACVOX_OK);
    cam = good; cam.fov_y_deg = 0;
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "field of view") != NULL);
    cam = good; cam.fov_y_deg = 180;
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    cam = good; cam.width = 0;
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    cam = good; cam.height = 70000;
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    cam = good; memcpy(cam.target, cam.eye, sizeof cam.eye);
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    cam = good; cam.up[0] = cam.target[0] - cam.eye[0]; cam.up[1] = cam.target[1] - cam.eye[1];
    cam.up[2] = cam.target[2] - cam.eye[2];
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "parallel") != NULL);
    cam = good; cam.eye[1] = NAN;
    CHECK_STATUS(dacvox_camera_frame(&cam, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    cam = good;
    CHECK_STATUS(dacvox_camera_orbit(&cam, lo, bad_hi, 0, 0, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_camera_orbit(&cam, lo, hi, 0, 90, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_camera_orbit(&cam, lo, hi, 0, 0, 0, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_camera_orbit(&cam, lo, hi, INFINITY, 0, 1, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(memcmp(&cam, &good, sizeof cam) == 0); /* untouched on failure */
    CHECK_STATUS(dacvox_camera_frame(NULL, &f, &e), DACVOX_ERROR_INVALID_ARGUMENT);
}

int main(void)
{
    test_axis_aligned();
    test_centre_and_corners();
    test_orbit();
    test_bad_input();
    return tu_finish("test_render_camera");
}
