/* CPU renderer of pixel rectangles: primary ray per pixel, palette colour, Lambert + ambient
 * under one directional light, optional shadow rays. The GPU render shader mirrors shade_batch(). */
#include "dacvox/render.h"
#include "blob_layout.h"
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

/* Rays are traced in batches of this many pixels: the tracer's loops run over arrays. */
#define DV_RENDER_BATCH 64

static void blob_first_hits(const void *scene, const dacvox_ray *rays, size_t count, dacvox_hit *hits)
{
    dacvox_trace_first_hits((const dacvox_traversal *)scene, rays, count, hits, NULL, NULL);
}

static void blob_any_hits(const void *scene, const dacvox_ray *rays, size_t count, uint8_t *occluded)
{
    dacvox_trace_any_hits((const dacvox_traversal *)scene, rays, count, occluded, NULL, NULL);
}

void dacvox_tracer_blob(dacvox_tracer *tracer, const dacvox_traversal *traversal)
{
    uint32_t i, n = 0, at = 0;
    if (!tracer) return;
    memset(tracer, 0, sizeof *tracer);
    tracer->first_hits = blob_first_hits;
    tracer->any_hits = blob_any_hits;
    tracer->scene = traversal;
    if (traversal && traversal->words && traversal->num_words > DV_BLOB_HDR_PALETTE_WORDS) {
        at = traversal->words[DV_BLOB_HDR_PALETTE_OFFSET];
        n = traversal->words[DV_BLOB_HDR_PALETTE_WORDS];
        if (n > 256 || at == 0 || at > traversal->num_words || n > traversal->num_words - at) n = 0;
    }
    for (i = 0; i < 256; i++) {
        dacvox_rgba *c = &tracer->palette[i];
        if (i < n) {
            uint32_t w = traversal->words[at + i];
            c->r = (uint8_t)w;
            c->g = (uint8_t)(w >> 8);
            c->b = (uint8_t)(w >> 16);
            c->a = (uint8_t)(w >> 24);
        } else {
            c->r = DACVOX_RENDER_GREY_R;
            c->g = DACVOX_RENDER_GREY_G;
            c->b = DACVOX_RENDER_GREY_B;
            c->a = 255;
        }
    }
}

typedef struct shade_ctx {
    const dacvox_tracer *tracer;
    float light[3]; /* unit length */
    float ambient;
    int shadows;
    dacvox_rgba background;
} shade_ctx;

/* The point 1/64 outside the face of hit->cell that the ray entered, on the ray where possible. */
static void face_point(const dacvox_ray *ray, const dacvox_hit *hit, float p[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        float lo = (float)hit->cell[i], hi = lo + 1.0f, v = ray->origin[i] + hit->t * ray->dir[i];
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

/* Traces and shades n rays; pixel i goes to out[i]. */
static void shade_batch(const shade_ctx *s, const dacvox_ray *rays, size_t n, uint8_t *const *out,
                        dacvox_render_stats *st)
{
    dacvox_hit hits[DV_RENDER_BATCH];
    dacvox_ray shadow[DV_RENDER_BATCH];
    uint8_t occluded[DV_RENDER_BATCH];
    float k[DV_RENDER_BATCH];
    size_t which[DV_RENDER_BATCH], i, m = 0;
    s->tracer->first_hits(s->tracer->scene, rays, n, hits);
    for (i = 0; i < n; i++) {
        const dacvox_hit *h = &hits[i];
        float lambert;
        k[i] = 0.0f;
        if (!h->hit) continue;
        st->hits++;
        if (h->normal[0] == 0 && h->normal[1] == 0 && h->normal[2] == 0) {
            k[i] = 1.0f; /* the ray starts inside a cell: no face to light */
            continue;
        }
        lambert = (float)h->normal[0] * s->light[0] + (float)h->normal[1] * s->light[1] +
                  (float)h->normal[2] * s->light[2];
        if (lambert <= 0.0f) lambert = 0.0f;
        else if (s->shadows) {
            face_point(&rays[i], h, shadow[m].origin);
            memcpy(shadow[m].dir, s->light, sizeof s->light);
            shadow[m].t_max = INFINITY;
            which[m++] = i;
        }
        k[i] = lambert;
    }
    if (m) {
        s->tracer->any_hits(s->tracer->scene, shadow, m, occluded);
        for (i = 0; i < m; i++)
            if (occluded[i]) k[which[i]] = 0.0f;
    }
    st->primary_rays += n;
    st->shadow_rays += m;
    for (i = 0; i < n; i++) {
        uint8_t *px = out[i];
        if (!hits[i].hit) {
            px[0] = s->background.r;
            px[1] = s->background.g;
            px[2] = s->background.b;
        } else {
            const dacvox_hit *h = &hits[i];
            dacvox_rgba c = s->tracer->palette[h->color & 255u];
            int inside = h->normal[0] == 0 && h->normal[1] == 0 && h->normal[2] == 0;
            float f = inside ? 1.0f : s->ambient + (1.0f - s->ambient) * k[i];
            px[0] = scale_channel(c.r, f);
            px[1] = scale_channel(c.g, f);
            px[2] = scale_channel(c.b, f);
        }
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
    if (!tracer || !tracer->first_hits || !tracer->any_hits || !cam || (!rgba && w && h))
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
    {
        dacvox_ray rays[DV_RENDER_BATCH];
        uint8_t *out[DV_RENDER_BATCH];
        size_t n = 0;
        for (j = 0; j < h; j++) {
            uint8_t *row = rgba + (size_t)j * row_stride;
            for (i = 0; i < w; i++) {
                dacvox_camera_ray(&frame, x0 + i, y0 + j, rays[n].origin, rays[n].dir);
                rays[n].t_max = INFINITY;
                out[n++] = row + 4 * (size_t)i;
                if (n == DV_RENDER_BATCH) {
                    shade_batch(&s, rays, n, out, &local);
                    n = 0;
                }
            }
        }
        if (n) shade_batch(&s, rays, n, out, &local);
    }
    if (stats) {
        stats->primary_rays += local.primary_rays;
        stats->hits += local.hits;
        stats->shadow_rays += local.shadow_rays;
    }
    return DACVOX_OK;
}
