/* CPU renderer of pixel rectangles: primary ray per pixel, palette colour, Lambert + ambient
 * under one directional light, optional shadow rays. The GPU render shader mirrors shade(). */
#include "dacvox/render.h"
#include "util.h"

#include <math.h>
#include <string.h>

/* Shadow rays start this far outside the entered face: far above float rounding of cell
 * coordinates up to 2^19, far below a cell. */
#define DV_SHADOW_OFFSET (1.0f / 64.0f)

void dacvox_render_options_defaults(dacvox_render_options *options)
{
    if (!options) return;
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
    options->shadows = 0;
    options->light_dir[0] = 0.45f;
    options->light_dir[1] = -0.6f;
    options->light_dir[2] = 0.66f;
    options->ambient = 0.35f;
    options->background.r = 40;
    options->background.g = 46;
    options->background.b = 58;
    options->background.a = 255;
}

typedef struct shade_ctx {
    const dacvox_tracer *tracer;
    float light[3]; /* unit length */
    float ambient;
    int shadows;
    dacvox_rgba background;
    dacvox_render_stats *stats;
} shade_ctx;

/* The point 1/64 outside the face of hit->cell that the ray entered, on the ray where possible. */
static void face_point(const float o[3], const float d[3], const dacvox_tracer_hit *hit, float p[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        float lo = (float)hit->cell[i], hi = lo + 1.0f, v = o[i] + hit->t * d[i];
        if (hit->normal[i] > 0) v = hi + DV_SHADOW_OFFSET;
        else if (hit->normal[i] < 0) v = lo - DV_SHADOW_OFFSET;
        else if (v < lo) v = lo;
        else if (v > hi) v = hi;
        p[i] = v;
    }
}

static uint8_t scale_channel(uint8_t c, float k)
{
    float v = (float)c * k + 0.5f;
    if (v >= 255.0f) return 255;
    if (v <= 0.0f) return 0;
    return (uint8_t)v;
}

static void shade(const shade_ctx *s, const float o[3], const float d[3], uint8_t *px)
{
    dacvox_tracer_hit hit;
    float k;
    s->stats->primary_rays++;
    if (!s->tracer->first_hit(s->tracer->scene, o, d, &hit)) {
        px[0] = s->background.r;
        px[1] = s->background.g;
        px[2] = s->background.b;
        px[3] = 255;
        return;
    }
    s->stats->hits++;
    if (hit.normal[0] == 0 && hit.normal[1] == 0 && hit.normal[2] == 0) {
        k = 1.0f; /* the ray starts inside a cell: no face to light */
    } else {
        float lambert = (float)hit.normal[0] * s->light[0] + (float)hit.normal[1] * s->light[1] +
                        (float)hit.normal[2] * s->light[2];
        if (lambert <= 0.0f) lambert = 0.0f;
        else if (s->shadows) {
            float p[3];
            face_point(o, d, &hit, p);
            s->stats->shadow_rays++;
            if (s->tracer->any_hit(s->tracer->scene, p, s->light, INFINITY)) lambert = 0.0f;
        }
        k = s->ambient + (1.0f - s->ambient) * lambert;
    }
    {
        dacvox_rgba c = s->tracer->palette[hit.c & 255u];
        px[0] = scale_channel(c.r, k);
        px[1] = scale_channel(c.g, k);
        px[2] = scale_channel(c.b, k);
        px[3] = 255;
    }
}

dacvox_status dacvox_render_rect(const dacvox_tracer *tracer, const dacvox_camera *cam,
                                 const dacvox_render_options *options, uint32_t x0, uint32_t y0, uint32_t w,
                                 uint32_t h, uint8_t *rgba, size_t row_stride, dacvox_render_stats *stats,
                                 dacvox_error *err)
{
    dacvox_render_options defaults;
    dacvox_ray_frame frame;
    dacvox_render_stats local;
    shade_ctx s;
    dacvox_status st;
    float len;
    uint32_t i, j;
    if (!tracer || !tracer->first_hit || !tracer->any_hit || !cam || (!rgba && w && h))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "render", DACVOX_NO_OFFSET, "NULL argument");
    if (!options) {
        dacvox_render_options_defaults(&defaults);
        options = &defaults;
    }
    if (options->struct_size < sizeof *options)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "render", DACVOX_NO_OFFSET,
                        "render options struct_size too small");
    st = dacvox_camera_frame(cam, &frame, err);
    if (st != DACVOX_OK) return st;
    if (x0 > frame.width || w > frame.width - x0 || y0 > frame.height || h > frame.height - y0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "render", DACVOX_NO_OFFSET,
                        "rectangle %ux%u at (%u, %u) outside the %ux%u image", w, h, x0, y0, frame.width,
                        frame.height);
    if (w && row_stride < (size_t)w * 4 && h > 1)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "render", DACVOX_NO_OFFSET,
                        "row stride %zu below 4 * width", row_stride);
    if (!(options->ambient >= 0.0f && options->ambient <= 1.0f))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "render", DACVOX_NO_OFFSET, "ambient must be in [0, 1]");
    len = sqrtf(options->light_dir[0] * options->light_dir[0] + options->light_dir[1] * options->light_dir[1] +
                options->light_dir[2] * options->light_dir[2]);
    if (!(len > 1e-6f) || !isfinite(len))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "render", DACVOX_NO_OFFSET,
                        "light direction must be finite and nonzero");
    s.tracer = tracer;
    for (i = 0; i < 3; i++) s.light[i] = options->light_dir[i] / len;
    s.ambient = options->ambient;
    s.shadows = options->shadows;
    s.background = options->background;
    memset(&local, 0, sizeof local);
    s.stats = &local;
    for (j = 0; j < h; j++) {
        uint8_t *row = rgba + (size_t)j * row_stride;
        for (i = 0; i < w; i++) {
            float o[3], d[3];
            dacvox_camera_ray(&frame, x0 + i, y0 + j, o, d);
            shade(&s, o, d, row + 4 * (size_t)i);
        }
    }
    if (stats) {
        stats->primary_rays += local.primary_rays;
        stats->hits += local.hits;
        stats->shadow_rays += local.shadow_rays;
    }
    return DACVOX_OK;
}
