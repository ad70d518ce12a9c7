/*
 * Cameras, primary rays and a CPU renderer of pixel rectangles.
 *
 * How to use:
 *   1. Fill a dacvox_camera: by hand (eye, target, up, vertical field of view, image size) or
 *      with dacvox_camera_orbit() around a bounding box.
 *   2. dacvox_camera_frame() turns it into a dacvox_ray_frame: one origin and three vectors from
 *      which the ray through any pixel centre is one multiply-add per axis. A GPU shader given
 *      the same floats computes the same rays (see dacvox_camera_ray).
 *   3. dacvox_render_rect() shades a rectangle of pixels through a dacvox_tracer (the blob's
 *      traversal, dacvox_tracer_blob(), or any other intersector); split an image into
 *      rectangles to render it from several threads.
 *
 * Conventions: world cells, MagicaVoxel axes (z up); voxel (x, y, z) is the unit cube
 * [x, x+1) x [y, y+1) x [z, z+1). Pixel (0, 0) is the top-left corner of the image; pixel
 * (px, py) covers [px, px+1) x [py, py+1) and its ray goes through its centre.
 *
 * Thread safety: no global state. Cameras, frames, options and tracers are read only, so any
 * number of threads may render disjoint rectangles of one image at once.
 */
#ifndef DACVOX_RENDER_H
#define DACVOX_RENDER_H

#include "dacvox/base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A pinhole camera. */
typedef struct dacvox_camera {
    double eye[3];      /* position, world cells */
    double target[3];   /* a point the view is centred on (not equal to eye) */
    double up[3];       /* roughly up in the image (not parallel to target - eye) */
    double fov_y_deg;   /* vertical field of view in degrees, in (0, 180) */
    uint32_t width;     /* image size in pixels, 1..65536 each */
    uint32_t height;
} dacvox_camera;

/* Default vertical field of view of dacvox_camera_orbit's callers (degrees). */
#define DACVOX_CAMERA_DEFAULT_FOV 50.0

/* Points cam (whose fov_y_deg, width and height the caller has set) at the centre of the box
 * of cells [bbox_min, bbox_max] (inclusive) from azimuth_deg around the z axis (0: looking
 * along +y, from the -y side; 90: looking along -x) and elevation_deg above the horizontal
 * plane (-89..89), z up. At distance_scale 1 the box's bounding sphere spans half the view's
 * height (so the model fills about half the view); larger is farther. distance_scale > 0.
 * INVALID_ARGUMENT (and cam untouched) for a bad box, angle, scale or field of view. */
DACVOX_API dacvox_status dacvox_camera_orbit(dacvox_camera *cam, const int32_t bbox_min[3], const int32_t bbox_max[3],
                                             double azimuth_deg, double elevation_deg, double distance_scale,
                                             dacvox_error *err);

/* The rays of a camera, in float so that a shader and the CPU compute the same ones:
 * the ray of pixel (px, py) starts at origin with direction dir00 + px * du + py * dv
 * (evaluated in that order, per axis). The direction through the image centre has length 1;
 * others are longer (they are not normalised, so t is in units of that length). */
typedef struct dacvox_ray_frame {
    float origin[3];
    float dir00[3];     /* direction through the centre of pixel (0, 0) */
    float du[3];        /* step to the next pixel to the right */
    float dv[3];        /* step to the next pixel down */
    uint32_t width, height;
} dacvox_ray_frame;

/* Checks the camera (finite values, sizes and field of view in range, a proper basis) and
 * computes its frame. INVALID_ARGUMENT with the reason otherwise. */
DACVOX_API dacvox_status dacvox_camera_frame(const dacvox_camera *cam, dacvox_ray_frame *frame, dacvox_error *err);

/* Origin and direction of the ray through the centre of pixel (px, py). */
DACVOX_API void dacvox_camera_ray(const dacvox_ray_frame *frame, uint32_t px, uint32_t py, float origin[3],
                                  float dir[3]);

/* ---- rendering ---- */

/* dacvox/traverse.h's types, declared here so that the two headers may come in either order. */
struct dacvox_ray;
struct dacvox_hit;
struct dacvox_traversal;

/* An intersector the renderer calls with batches of rays (dacvox/traverse.h's types); scene is
 * passed back unchanged. Both functions must be safe to call from several threads at once and
 * must answer every ray as dacvox_trace_first_hits / dacvox_trace_any_hits do. */
typedef struct dacvox_tracer {
    void (*first_hits)(const void *scene, const struct dacvox_ray *rays, size_t count, struct dacvox_hit *hits);
    void (*any_hits)(const void *scene, const struct dacvox_ray *rays, size_t count, uint8_t *occluded);
    const void *scene;
    dacvox_rgba palette[256]; /* colour of each palette index (alpha ignored) */
} dacvox_tracer;

/* Colour of cells without a palette (geometry-only blobs, the SVDAG32 baseline). */
#define DACVOX_RENDER_GREY_R 200
#define DACVOX_RENDER_GREY_G 196
#define DACVOX_RENDER_GREY_B 186

/* A tracer over an initialised traversal (which must outlive it), with the blob's palette
 * (entries it lacks, or all of them in a geometry-only blob, are the grey above). */
DACVOX_API void dacvox_tracer_blob(dacvox_tracer *tracer, const struct dacvox_traversal *traversal);

typedef struct dacvox_render_options {
    size_t struct_size;      /* sizeof(dacvox_render_options) */
    int shadows;             /* nonzero: one shadow ray per lit hit, towards the light */
    float light_dir[3];      /* direction towards the (directional) light; need not be unit length */
    float ambient;           /* share of a colour that is lit regardless of the light, 0..1 */
    dacvox_rgba background;  /* colour of pixels whose ray meets nothing */
} dacvox_render_options;

/* Defaults: no shadows, light from (0.45, -0.6, 0.66) (above, from the front right of the
 * default orbit), ambient 0.35, background (40, 46, 58). */
DACVOX_API void dacvox_render_options_defaults(dacvox_render_options *options);

/* Work counted by dacvox_render_rect (added to what the caller passes in). */
typedef struct dacvox_render_stats {
    uint64_t primary_rays;
    uint64_t hits;
    uint64_t shadow_rays;
} dacvox_render_stats;

/* Shading, per pixel (the GPU renderer does the same in float):
 *   no hit:          background;
 *   hit, colour C:   C * (ambient + (1 - ambient) * lambert), rounded to nearest, where
 *                    lambert = max(0, normal . light) (light normalised), set to 0 when shadows
 *                    are on and a shadow ray from the entered face towards the light meets a
 *                    cell, and 1 for a ray that starts inside a cell (normal 0).
 * The shadow ray starts on the entered face, 1/64 of a cell outside it.
 *
 * Renders pixels [x0, x0 + w) x [y0, y0 + h) of the camera's image into rgba (4 bytes per
 * pixel, alpha 255): pixel (x0 + i, y0 + j) goes to rgba + j * row_stride + 4 * i. The
 * rectangle must lie inside the image. stats may be NULL. options NULL means defaults.
 * INVALID_ARGUMENT for a bad camera, rectangle, options or NULL pointer. */
DACVOX_API dacvox_status dacvox_render_rect(const dacvox_tracer *tracer, const dacvox_camera *cam,
                                            const dacvox_render_options *options, uint32_t x0, uint32_t y0,
                                            uint32_t w, uint32_t h, uint8_t *rgba, size_t row_stride,
                                            dacvox_render_stats *stats, dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_RENDER_H */
