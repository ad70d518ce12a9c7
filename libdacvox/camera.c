/* Pinhole cameras: orbit placement around a box, and the float ray frame shared with shaders. */
#include "dacvox/render.h"
#include "util.h"

#include <math.h>

#define DV_PI 3.14159265358979323846

static int finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Scales v to length 1; 0 when it is too short to have a direction. */
static int normalize3(double v[3])
{
    double len = sqrt(dot3(v, v));
    if (!(len > 1e-12) || !isfinite(len)) return 0;
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
    return 1;
}

static int fov_ok(double fov) { return isfinite(fov) && fov > 0.0 && fov < 180.0; }

dacvox_status dacvox_camera_orbit(dacvox_camera *cam, const int32_t bbox_min[3], const int32_t bbox_max[3],
                                  double azimuth_deg, double elevation_deg, double distance_scale,
                                  dacvox_error *err)
{
    double centre[3], radius2 = 0.0, dist, az, el;
    int i;
    if (!cam || !bbox_min || !bbox_max)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET, "NULL argument");
    if (!fov_ok(cam->fov_y_deg))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "field of view must be in (0, 180) degrees");
    if (!isfinite(azimuth_deg) || !isfinite(elevation_deg) || elevation_deg < -89.0 || elevation_deg > 89.0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "orbit angles must be finite, elevation in [-89, 89] degrees");
    if (!isfinite(distance_scale) || !(distance_scale > 0.0))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "orbit distance scale must be > 0");
    for (i = 0; i < 3; i++) {
        /* Cells are unit cubes: the box runs from min to max + 1. */
        double side = (double)bbox_max[i] - (double)bbox_min[i] + 1.0;
        if (side < 1.0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                            "bounding box min exceeds max on axis %d", i);
        centre[i] = ((double)bbox_min[i] + (double)bbox_max[i] + 1.0) * 0.5;
        radius2 += side * side * 0.25;
    }
    /* The bounding sphere subtends half the vertical field of view at distance r / sin(fov / 4). */
    dist = distance_scale * sqrt(radius2) / sin(cam->fov_y_deg * DV_PI / 720.0);
    az = azimuth_deg * DV_PI / 180.0;
    el = elevation_deg * DV_PI / 180.0;
    cam->eye[0] = centre[0] + dist * sin(az) * cos(el);
    cam->eye[1] = centre[1] - dist * cos(az) * cos(el);
    cam->eye[2] = centre[2] + dist * sin(el);
    for (i = 0; i < 3; i++) cam->target[i] = centre[i];
    cam->up[0] = 0.0;
    cam->up[1] = 0.0;
    cam->up[2] = 1.0;
    return DACVOX_OK;
}

dacvox_status dacvox_camera_frame(const dacvox_camera *cam, dacvox_ray_frame *frame, dacvox_error *err)
{
    double f[3], r[3], u[3], h, aspect, sx, sy;
    int i;
    if (!cam || !frame)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET, "NULL argument");
    if (cam->width < 1 || cam->height < 1 || cam->width > 65536 || cam->height > 65536)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "image size %ux%u out of range (1..65536 each)", cam->width, cam->height);
    if (!fov_ok(cam->fov_y_deg))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "field of view must be in (0, 180) degrees");
    if (!finite3(cam->eye) || !finite3(cam->target) || !finite3(cam->up))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "eye, target and up must be finite");
    for (i = 0; i < 3; i++) f[i] = cam->target[i] - cam->eye[i];
    if (!normalize3(f))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "target must differ from eye");
    cross3(f, cam->up, r);
    if (!normalize3(r))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "camera", DACVOX_NO_OFFSET,
                        "up must not be zero or parallel to the view direction");
    cross3(r, f, u);
    h = tan(cam->fov_y_deg * DV_PI / 360.0);
    aspect = (double)cam->width / (double)cam->height;
    /* Image-plane offsets of pixel (0, 0)'s centre at distance 1: x to the right, y up. */
    sx = -h * aspect + h * aspect / (double)cam->width;
    sy = h - h / (double)cam->height;
    for (i = 0; i < 3; i++) {
        frame->origin[i] = (float)cam->eye[i];
        frame->dir00[i] = (float)(f[i] + sx * r[i] + sy * u[i]);
        frame->du[i] = (float)(2.0 * h * aspect / (double)cam->width * r[i]);
        frame->dv[i] = (float)(-2.0 * h / (double)cam->height * u[i]);
    }
    frame->width = cam->width;
    frame->height = cam->height;
    return DACVOX_OK;
}

void dacvox_camera_ray(const dacvox_ray_frame *frame, uint32_t px, uint32_t py, float origin[3], float dir[3])
{
    float fx = (float)px, fy = (float)py;
    int i;
    for (i = 0; i < 3; i++) {
        float d = frame->dir00[i] + fx * frame->du[i];
        dir[i] = d + fy * frame->dv[i];
        origin[i] = frame->origin[i];
    }
}
