/* render --gpu and bench --gpu: the traversal include inside a render compute shader (8 x 4
 * pixels per work group unless set, one pixel per invocation) through tools/gpu's headless GL
 * context. The shader makes the rays and shades exactly as dacvox_render_rect (the same float operations,
 * marked precise so that no multiply-add is fused), so the two images differ only where the
 * traversals do. */
#include "cli_render.h"

#include "blob_internal.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static size_t define_part(const char *s, int name)
{
    size_t n = 0;
    while (s[n] && s[n] != '=' && n <= 64) {
        char c = s[n];
        int letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
        int digit = c >= '0' && c <= '9';
        if (!letter && !digit && (name || c != '.')) return 0;
        if (name && n == 0 && digit) return 0;
        n++;
    }
    return n <= 64 ? n : 0;
}

int cli_gpu_add_define(char defines[CLI_GPU_DEFINES_SIZE], const char *spec)
{
    size_t name = spec ? define_part(spec, 1) : 0, value = 0, used = strlen(defines);
    const char *v = "1";
    if (name == 0) return 0;
    if (spec[name] == '=') {
        v = spec + name + 1;
        value = define_part(v, 0);
        if (value == 0 || v[value] != '\0') return 0;
    } else if (spec[name] != '\0') {
        return 0;
    } else {
        value = 1;
    }
    /* "#define " NAME " " VALUE "\n" and the NUL */
    if (used + 8 + name + 1 + value + 2 > CLI_GPU_DEFINES_SIZE) return 0;
    memcpy(defines + used, "#define ", 8);
    memcpy(defines + used + 8, spec, name);
    defines[used + 8 + name] = ' ';
    memcpy(defines + used + 9 + name, v, value);
    memcpy(defines + used + 9 + name + value, "\n", 2);
    return 1;
}

int cli_group_fits(uint32_t w, uint32_t h)
{
    return w >= 1u && h >= 1u && w <= 1024u && h <= 1024u && w * h <= 1024u;
}

int cli_parse_group(const char *s, uint32_t group[2])
{
    uint32_t w, h;
    if (!cli_parse_size(s, &w, &h) || !cli_group_fits(w, h)) return 0;
    group[0] = w;
    group[1] = h;
    return 1;
}

#if defined(DACVOX_CLI_GPU)

#include "dacvox_gpu.h"

/* the blob's specialisation lines */
#define CLI_GPU_SPEC_SIZE DACVOX_GLSL_DEFINES_SIZE

/* Pixels come back as r | g << 8 | b << 16 | flags << 24. */
#define CLI_GPU_FLAG_HIT 1u
#define CLI_GPU_FLAG_SHADOW_RAY 2u

/* after "#version 430" and the work group's layout line (cli_gpu's head) */
static const char *const SHADER_HEAD =
    "layout(std430, binding = 0) readonly buffer Scene { uint words[]; } scene;\n"
    "layout(std430, binding = 1) writeonly buffer Image { uint pixels[]; };\n"
    "layout(std430, binding = 2) readonly buffer Palette { uint palette[]; };\n"
    "uniform vec3 u_origin;\n"
    "uniform vec3 u_dir00;\n"
    "uniform vec3 u_du;\n"
    "uniform vec3 u_dv;\n"
    "uniform uint u_width;\n"
    "uniform uint u_height;\n"
    "uniform vec3 u_light;      /* unit length, towards the light */\n"
    "uniform float u_ambient;\n"
    "uniform uint u_background; /* r | g << 8 | b << 16 */\n"
    "uniform uint u_shadows;\n"
    "#define DACVOX_BUFFER scene.words\n";

static const char *const SHADER_MAIN =
    "\n"
    "uint scale_channel(uint c, float k)\n"
    "{\n"
    "    precise float v = float(c) * k + 0.5;\n"
    "    return uint(clamp(v, 0.0, 255.0));\n"
    "}\n"
    "\n"
    "void main()\n"
    "{\n"
    "#ifdef DACVOX_SHARED_LEVELS\n"
    "    dacvox_load_levels(); /* a barrier: before any invocation returns */\n"
    "#endif\n"
    "    uvec2 p = gl_GlobalInvocationID.xy;\n"
    "    if (p.x >= u_width || p.y >= u_height) return;\n"
    "    precise vec3 d0 = u_dir00 + float(p.x) * u_du;\n"
    "    precise vec3 dir = d0 + float(p.y) * u_dv;\n"
    "    float inf = uintBitsToFloat(0x7F800000u);\n"
    "    dacvox_hit h = dacvox_first_hit(u_origin, dir, inf);\n"
    "    uint rgb = u_background, flags = 0u;\n"
    "    if (h.hit != 0u) {\n"
    "        precise float k = 1.0;\n"
    "        flags = 1u;\n"
    "        if (h.normal != ivec3(0)) {\n"
    "            float lambert = float(h.normal.x) * u_light.x + float(h.normal.y) * u_light.y +\n"
    "                            float(h.normal.z) * u_light.z;\n"
    "            if (lambert <= 0.0) lambert = 0.0;\n"
    "            else if (u_shadows != 0u) {\n"
    "                /* 1/64 outside the entered face, as dacvox_render_rect */\n"
    "                precise vec3 q = u_origin + h.t * dir;\n"
    "                vec3 lo = vec3(h.cell), hi = lo + 1.0;\n"
    "                for (int i = 0; i < 3; i++) {\n"
    "                    if (h.normal[i] > 0) q[i] = hi[i] + 0.015625;\n"
    "                    else if (h.normal[i] < 0) q[i] = lo[i] - 0.015625;\n"
    "                    else if (q[i] < lo[i]) q[i] = lo[i];\n"
    "                    else if (q[i] > hi[i]) q[i] = hi[i];\n"
    "                }\n"
    "                flags |= 2u;\n"
    "                if (dacvox_any_hit(q, u_light, inf)) lambert = 0.0;\n"
    "            }\n"
    "            k = u_ambient + (1.0 - u_ambient) * lambert;\n"
    "        }\n"
    "        uint c = palette[h.color & 255u];\n"
    "        rgb = scale_channel(c & 255u, k) | (scale_channel((c >> 8) & 255u, k) << 8) |\n"
    "              (scale_channel((c >> 16) & 255u, k) << 16);\n"
    "    }\n"
    "    pixels[p.y * u_width + p.x] = rgb | (flags << 24);\n"
    "}\n";

struct cli_gpu {
    dacvox_gpu *gpu;
    dacvox_gpu_program *program[CLI_STRUCTURES]; /* per cli_structure, compiled on first use */
    /* our blob's and the variant's: the specialisation their program has (dacvox_blob_glsl_defines),
     * compiled again when a blob needs another; generic[]: never specialised */
    char spec[CLI_STRUCTURES][CLI_GPU_SPEC_SIZE];
    int generic[CLI_STRUCTURES];
    /* per cli_structure: its words and palette, kept while others are uploaded (bench alternates) */
    dacvox_gpu_buffer *scene[CLI_STRUCTURES], *palette[CLI_STRUCTURES];
    dacvox_gpu_buffer *image;
    cli_structure which; /* the structure frames trace */
    char defines[CLI_GPU_DEFINES_SIZE]; /* our blob's switches (cli_gpu_add_define) */
    char variant[CLI_GPU_DEFINES_SIZE];  /* CLI_VARIANT's switches */
    uint32_t group[2];                  /* the work group's width and height in pixels */
    char head[96];                      /* the shaders' first lines: version and work group */
    uint32_t *pixels;               /* readback, width * height words */
    size_t pixel_words;
    char describe[320];
};

static dacvox_status gpu_fail(dacvox_error *err, dacvox_status st, const char *msg)
{
    if (err) {
        err->status = st;
        strcpy(err->where, "gpu");
        err->offset = DACVOX_NO_OFFSET;
        strncpy(err->message, msg, sizeof err->message - 1);
        err->message[sizeof err->message - 1] = '\0';
    }
    return st;
}

static void set_head(cli_gpu *g, uint32_t w, uint32_t h)
{
    g->group[0] = w;
    g->group[1] = h;
    snprintf(g->head, sizeof g->head, "#version 430\nlayout(local_size_x = %u, local_size_y = %u) in;\n",
             (unsigned)w, (unsigned)h);
}

dacvox_status cli_gpu_open(cli_gpu **out, const char *defines, int generic, dacvox_error *err)
{
    cli_gpu *g = (cli_gpu *)calloc(1, sizeof *g);
    dacvox_status st;
    *out = NULL;
    if (!g) return gpu_fail(err, DACVOX_ERROR_OUT_OF_MEMORY, "out of memory");
    if (defines) {
        if (strlen(defines) >= sizeof g->defines) {
            free(g);
            return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "shader defines too long");
        }
        strcpy(g->defines, defines);
    }
    g->generic[CLI_OURS] = generic;
    set_head(g, CLI_GPU_GROUP_DEFAULT_W, CLI_GPU_GROUP_DEFAULT_H);
    st = dacvox_gpu_create(NULL, &g->gpu, err);
    if (st != DACVOX_OK) {
        free(g);
        return st;
    }
    snprintf(g->describe, sizeof g->describe, "%s", dacvox_gpu_describe(g->gpu));
    *out = g;
    return DACVOX_OK;
}

const char *cli_gpu_renderer(const cli_gpu *gpu) { return gpu->describe; }

dacvox_status cli_gpu_set_variant(cli_gpu *g, const char *defines, int generic, dacvox_error *err)
{
    if (strlen(defines) >= sizeof g->variant)
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "shader defines too long");
    strcpy(g->variant, defines);
    g->generic[CLI_VARIANT] = generic;
    dacvox_gpu_program_destroy(g->program[CLI_VARIANT]); /* compiled again on its next upload */
    g->program[CLI_VARIANT] = NULL;
    return DACVOX_OK;
}

dacvox_status cli_gpu_set_group(cli_gpu *g, uint32_t w, uint32_t h, dacvox_error *err)
{
    int k;
    if (!cli_group_fits(w, h))
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "work group: 1 to 1024 invocations in all");
    if (w == g->group[0] && h == g->group[1]) return DACVOX_OK;
    set_head(g, w, h);
    for (k = 0; k < CLI_STRUCTURES; k++) { /* compiled again on their next upload */
        dacvox_gpu_program_destroy(g->program[k]);
        g->program[k] = NULL;
        g->spec[k][0] = '\0';
    }
    return DACVOX_OK;
}

const char *cli_gpu_specialization(const cli_gpu *g, cli_structure which) { return g->spec[which]; }

/* Our blob's program gets the caller's switches (e.g. --define DACVOX_SHARED_LEVELS copies the
 * per-level descriptors into shared memory per work group, which ran 1.3x to 2.4x slower on an
 * H200 than reading them from the blob: docs/PERFORMANCE.md) and spec, the blob's specialisation
 * (for the baselines their stack depth; "" for generic shaders); compiled again when spec changes. */
static dacvox_status program_for(cli_gpu *g, cli_structure which, const char *spec, dacvox_error *err)
{
    const char *defines = which == CLI_SVDAG32 ? "#define DACVOX_SVDAG32 1\n"
                          : which == CLI_THESIS  ? "#define DACVOX_THESIS 1\n"
                          : which == CLI_VARIANT ? g->variant
                                                 : g->defines;
    const char *sources[6];
    dacvox_status st;
    if (g->program[which] && !strcmp(g->spec[which], spec)) return DACVOX_OK;
    dacvox_gpu_program_destroy(g->program[which]);
    g->program[which] = NULL;
    g->spec[which][0] = '\0';
    sources[0] = g->head;
    sources[1] = SHADER_HEAD;
    sources[2] = defines;
    sources[3] = spec;
    sources[4] = dacvox_gpu_glsl_source();
    sources[5] = SHADER_MAIN;
    st = dacvox_gpu_program_create(g->gpu, sources, 6, &g->program[which], NULL, 0, err);
    if (st == DACVOX_OK) strcpy(g->spec[which], spec);
    return st;
}

dacvox_status cli_gpu_upload(cli_gpu *g, const cli_scene *s, cli_structure which, dacvox_error *err)
{
    dacvox_tracer tr;
    uint32_t pal[256];
    const uint32_t *words;
    size_t n, i;
    char spec[CLI_GPU_SPEC_SIZE] = "";
    dacvox_status st = DACVOX_OK;
    if (which == CLI_SVDAG32 && !s->have_svdag32)
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "no SVDAG32 baseline was built");
    if (which == CLI_THESIS && !s->have_thesis)
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "no thesis DAC baseline was built");
    if ((which == CLI_OURS || which == CLI_VARIANT) && !g->generic[which])
        /* validated at the scene's load; "" (the generic shader) for a later minor's layout */
        st = dv_blob_glsl_defines(s->words, spec, sizeof spec, err);
    else if (which != CLI_OURS && which != CLI_VARIANT && !g->generic[CLI_OURS])
        /* a baseline's stack gets its scene's depth whenever our blob's does: like for like */
        snprintf(spec, sizeof spec, "#define DACVOX_INNER_LEVELS %u\n",
                 (unsigned)(which == CLI_SVDAG32 ? s->svdag32.words[DV_SVDAG32_LEAF_DEPTH]
                                                 : s->thesis.words[DV_THESIS_TRACE_LEVELS] - 1u));
    if (st == DACVOX_OK) st = program_for(g, which, spec, err);
    if (st != DACVOX_OK) return st;
    if (which == CLI_SVDAG32) {
        words = s->svdag32.words;
        n = s->svdag32.word_count;
        dacvox_tracer_blob(&tr, NULL);
    } else if (which == CLI_THESIS) {
        words = s->thesis.words;
        n = s->thesis.word_count;
        dacvox_tracer_blob(&tr, &s->traversal); /* the blob's palette, as on the CPU */
    } else {
        words = s->words;
        n = s->num_words;
        dacvox_tracer_blob(&tr, &s->traversal);
    }
    for (i = 0; i < 256; i++)
        pal[i] = (uint32_t)tr.palette[i].r | (uint32_t)tr.palette[i].g << 8 | (uint32_t)tr.palette[i].b << 16;
    dacvox_gpu_buffer_destroy(g->scene[which]);
    dacvox_gpu_buffer_destroy(g->palette[which]);
    g->scene[which] = g->palette[which] = NULL;
    g->which = which;
    st = dacvox_gpu_buffer_create(g->gpu, words, n * 4, &g->scene[which], err);
    if (st == DACVOX_OK) st = dacvox_gpu_buffer_create(g->gpu, pal, sizeof pal, &g->palette[which], err);
    return st;
}

dacvox_status cli_gpu_select(cli_gpu *g, cli_structure which, dacvox_error *err)
{
    if ((unsigned)which >= CLI_STRUCTURES || !g->scene[which] || !g->palette[which])
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "that structure was not uploaded");
    g->which = which;
    return DACVOX_OK;
}

static dacvox_status set_uniforms(cli_gpu *g, const dacvox_ray_frame *f, const dacvox_render_options *opt,
                                  dacvox_error *err)
{
    dacvox_gpu_program *p = g->program[g->which];
    float light[3], len;
    int i;
    dacvox_status st;
    len = sqrtf(opt->light_dir[0] * opt->light_dir[0] + opt->light_dir[1] * opt->light_dir[1] +
                opt->light_dir[2] * opt->light_dir[2]);
    if (!(len > 1e-6f) || !(opt->ambient >= 0.0f && opt->ambient <= 1.0f))
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "bad light direction or ambient");
    for (i = 0; i < 3; i++) light[i] = opt->light_dir[i] / len;
    st = dacvox_gpu_set_floats(p, "u_origin", f->origin, 3, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_floats(p, "u_dir00", f->dir00, 3, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_floats(p, "u_du", f->du, 3, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_floats(p, "u_dv", f->dv, 3, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_uint(p, "u_width", f->width, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_uint(p, "u_height", f->height, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_floats(p, "u_light", light, 3, err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_floats(p, "u_ambient", &opt->ambient, 1, err);
    if (st == DACVOX_OK)
        st = dacvox_gpu_set_uint(p, "u_background",
                                 (uint32_t)opt->background.r | (uint32_t)opt->background.g << 8 |
                                     (uint32_t)opt->background.b << 16,
                                 err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_uint(p, "u_shadows", opt->shadows ? 1u : 0u, err);
    return st;
}

dacvox_status cli_gpu_frame(cli_gpu *g, const dacvox_camera *cam, const dacvox_render_options *opt,
                            cli_gpu_times *times, uint8_t *rgba, dacvox_render_stats *stats, dacvox_error *err)
{
    double t0 = 0.0;
    uint32_t sync;
    dacvox_render_options defaults;
    dacvox_ray_frame f;
    dacvox_gpu_buffer *bind[3];
    size_t words, i;
    dacvox_status st = dacvox_camera_frame(cam, &f, err);
    if (st != DACVOX_OK) return st;
    if (!g->scene[g->which] || !g->palette[g->which] || !g->program[g->which])
        return gpu_fail(err, DACVOX_ERROR_INVALID_ARGUMENT, "no scene uploaded");
    if (!opt) {
        dacvox_render_options_defaults(&defaults);
        opt = &defaults;
    }
    words = (size_t)f.width * f.height;
    if (words != g->pixel_words) {
        uint32_t *p = (uint32_t *)malloc(words * 4);
        if (!p) return gpu_fail(err, DACVOX_ERROR_OUT_OF_MEMORY, "out of memory");
        free(g->pixels);
        g->pixels = p;
        g->pixel_words = words;
        dacvox_gpu_buffer_destroy(g->image);
        g->image = NULL;
        st = dacvox_gpu_buffer_create(g->gpu, NULL, words * 4, &g->image, err);
        if (st != DACVOX_OK) {
            g->pixel_words = 0;
            return st;
        }
    }
    st = set_uniforms(g, &f, opt, err);
    if (st != DACVOX_OK) return st;
    bind[0] = g->scene[g->which];
    bind[1] = g->image;
    bind[2] = g->palette[g->which];
    if (times) t0 = cli_now();
    st = dacvox_gpu_dispatch(g->program[g->which], bind, 3, (f.width + g->group[0] - 1) / g->group[0],
                             (f.height + g->group[1] - 1) / g->group[1], 1, times ? &times->timer : NULL, err);
    if (st != DACVOX_OK) return st;
    if (times) {
        /* Reading one word waits for the dispatch: the wall clock then covers all its work. */
        st = dacvox_gpu_buffer_read(g->image, 0, &sync, sizeof sync, err);
        if (st != DACVOX_OK) return st;
        times->wall = cli_now() - t0;
    }
    if (!rgba && !stats) return DACVOX_OK;
    st = dacvox_gpu_buffer_read(g->image, 0, g->pixels, words * 4, err);
    if (st != DACVOX_OK) return st;
    if (stats) {
        memset(stats, 0, sizeof *stats);
        stats->primary_rays = words;
    }
    for (i = 0; i < words; i++) {
        uint32_t v = g->pixels[i], flags = v >> 24;
        if (stats) {
            stats->hits += flags & CLI_GPU_FLAG_HIT;
            stats->shadow_rays += (flags & CLI_GPU_FLAG_SHADOW_RAY) >> 1;
        }
        if (rgba) {
            rgba[4 * i] = (uint8_t)v;
            rgba[4 * i + 1] = (uint8_t)(v >> 8);
            rgba[4 * i + 2] = (uint8_t)(v >> 16);
            rgba[4 * i + 3] = 255;
        }
    }
    return DACVOX_OK;
}

void cli_gpu_unload(cli_gpu *g)
{
    int k;
    for (k = 0; k < CLI_STRUCTURES; k++) {
        dacvox_gpu_buffer_destroy(g->scene[k]);
        dacvox_gpu_buffer_destroy(g->palette[k]);
        g->scene[k] = g->palette[k] = NULL;
    }
}

void cli_gpu_close(cli_gpu *g)
{
    int k;
    if (!g) return;
    dacvox_gpu_buffer_destroy(g->image);
    cli_gpu_unload(g);
    for (k = 0; k < CLI_STRUCTURES; k++) dacvox_gpu_program_destroy(g->program[k]);
    dacvox_gpu_destroy(g->gpu);
    free(g->pixels);
    free(g);
}

dacvox_status cli_render_gpu(const cli_scene *s, cli_structure which, const char *defines, int generic,
                             const uint32_t *group, const dacvox_camera *cam, const dacvox_render_options *opt,
                             uint8_t *rgba, dacvox_error *err)
{
    cli_gpu *g = NULL;
    dacvox_status st = cli_gpu_open(&g, defines, generic, err);
    if (st == DACVOX_OK && group) st = cli_gpu_set_group(g, group[0], group[1], err);
    if (st == DACVOX_OK) st = cli_gpu_upload(g, s, which, err);
    if (st == DACVOX_OK) st = cli_gpu_frame(g, cam, opt, NULL, rgba, NULL, err);
    cli_gpu_close(g);
    return st;
}

#else

dacvox_status cli_render_gpu(const cli_scene *s, cli_structure which, const char *defines, int generic,
                             const uint32_t *group, const dacvox_camera *cam, const dacvox_render_options *opt,
                             uint8_t *rgba, dacvox_error *err)
{
    (void)s;
    (void)which;
    (void)defines;
    (void)generic;
    (void)group;
    (void)cam;
    (void)opt;
    (void)rgba;
    return dv_error(err, DACVOX_ERROR_UNSUPPORTED, "gpu", DACVOX_NO_OFFSET,
                    "this dacvox was built without GPU support (tools/gpu needs GL and EGL or OSMesa headers)");
}

#endif
