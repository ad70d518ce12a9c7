/* render: a picture of a scene as a PNG, on CPU threads (default) or on the GPU (--gpu). */
#include "cli_render.h"

#include <stdlib.h>
#include <string.h>

#define CLI_RENDER_DEFAULT_W 800u
#define CLI_RENDER_DEFAULT_H 600u
#define CLI_RENDER_DEFAULT_ORBIT 30.0
#define CLI_RENDER_DEFAULT_ELEVATION 20.0
/* Orbit distance scale (dacvox_camera_orbit): the bounding sphere spans the view height, so the
 * model itself fills about half the picture. */
#define CLI_RENDER_DEFAULT_DISTANCE 0.5

int cli_parse_vec3(const char *s, double out[3])
{
    char buf[256];
    char *p, *q;
    int i;
    if (!s || strlen(s) >= sizeof buf) return 0;
    strcpy(buf, s);
    p = buf;
    for (i = 0; i < 3; i++) {
        q = strchr(p, ',');
        if ((i < 2) != (q != NULL)) return 0;
        if (q) *q = '\0';
        if (!cli_parse_double(p, &out[i])) return 0;
        if (out[i] != out[i] || out[i] > 1e30 || out[i] < -1e30) return 0;
        p = q ? q + 1 : p;
    }
    return 1;
}

int cli_parse_size(const char *s, uint32_t *w, uint32_t *h)
{
    char buf[64];
    char *x;
    long long a, b;
    if (!s || strlen(s) >= sizeof buf) return 0;
    strcpy(buf, s);
    x = strchr(buf, 'x');
    if (!x) return 0;
    *x = '\0';
    if (!cli_parse_i64(buf, 1, 65536, &a) || !cli_parse_i64(x + 1, 1, 65536, &b)) return 0;
    if (a * b > CLI_MAX_PIXELS) return 0;
    *w = (uint32_t)a;
    *h = (uint32_t)b;
    return 1;
}

typedef struct render_args {
    const char *path, *out;
    uint32_t width, height;
    int have_eye, have_target, have_up, have_orbit, have_fov;
    double eye[3], target[3], up[3], fov, orbit, elevation, distance;
    int shadows, gpu;
    long long threads;
    cli_structure which;
    cli_scene_request req;
    char defines[CLI_GPU_DEFINES_SIZE];
    int generic; /* --generic: our blob's shader not specialised for the blob */
    uint32_t group[2]; /* --group: the work group's width and height (0: the renderer's) */
} render_args;

static int parse_args(cli_ctx *ctx, int argc, char **argv, render_args *a)
{
    int i;
    memset(a, 0, sizeof *a);
    a->width = CLI_RENDER_DEFAULT_W;
    a->height = CLI_RENDER_DEFAULT_H;
    a->fov = DACVOX_CAMERA_DEFAULT_FOV;
    a->orbit = CLI_RENDER_DEFAULT_ORBIT;
    a->elevation = CLI_RENDER_DEFAULT_ELEVATION;
    a->distance = CLI_RENDER_DEFAULT_DISTANCE;
    a->up[2] = 1.0;
    a->threads = (long long)cli_cpu_count();
    for (i = 1; i < argc; i++) {
        const char *s = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(s, "-o")) {
            if (!v) return cli_fail(ctx, "render: -o needs a file name");
            a->out = v;
            i++;
        } else if (!strcmp(s, "--size")) {
            if (!cli_parse_size(v, &a->width, &a->height))
                return cli_fail(ctx, "render: --size needs WxH (1..65536 each, at most %lld pixels), e.g. 800x600", (long long)CLI_MAX_PIXELS);
            i++;
        } else if (!strcmp(s, "--eye") || !strcmp(s, "--target") || !strcmp(s, "--up")) {
            double *dst = s[2] == 'e' ? a->eye : s[2] == 't' ? a->target : a->up;
            if (!cli_parse_vec3(v, dst)) return cli_fail(ctx, "render: %s needs x,y,z", s);
            if (s[2] == 'e') a->have_eye = 1;
            else if (s[2] == 't') a->have_target = 1;
            else a->have_up = 1;
            i++;
        } else if (!strcmp(s, "--fov")) {
            if (!cli_parse_double(v, &a->fov) || !(a->fov > 0.0 && a->fov < 180.0))
                return cli_fail(ctx, "render: --fov needs degrees in (0, 180)");
            a->have_fov = 1;
            i++;
        } else if (!strcmp(s, "--orbit")) {
            if (!cli_parse_double(v, &a->orbit) || a->orbit > 1e9 || a->orbit < -1e9)
                return cli_fail(ctx, "render: --orbit needs an angle in degrees");
            a->have_orbit = 1;
            i++;
        } else if (!strcmp(s, "--elevation")) {
            if (!cli_parse_double(v, &a->elevation) || a->elevation < -89.0 || a->elevation > 89.0)
                return cli_fail(ctx, "render: --elevation needs degrees in [-89, 89]");
            i++;
        } else if (!strcmp(s, "--distance")) {
            if (!cli_parse_double(v, &a->distance) || !(a->distance >= 0.01 && a->distance <= 1000.0))
                return cli_fail(ctx, "render: --distance needs a scale in [0.01, 1000]");
            i++;
        } else if (!strcmp(s, "--threads")) {
            if (!cli_parse_i64(v, 1, 1024, &a->threads)) return cli_fail(ctx, "render: --threads needs 1..1024");
            i++;
        } else if (!strcmp(s, "--baseline")) {
            if (!cli_parse_baseline(v, &a->which, &a->req))
                return cli_fail(ctx, "render: --baseline takes 'svdag32' or 'thesis'");
            i++;
        } else if (!strcmp(s, "--define")) {
            if (!cli_gpu_add_define(a->defines, v))
                return cli_fail(ctx, "render: --define takes NAME or NAME=VALUE (letters, digits, '_', '.')");
            i++;
        } else if (!strcmp(s, "--group")) {
            if (!cli_parse_group(v, a->group))
                return cli_fail(ctx, "render: --group takes WxH, 1 to 1024 invocations in all");
            i++;
        } else if (!strcmp(s, "--shadows")) a->shadows = 1;
        else if (!strcmp(s, "--generic")) a->generic = 1;
        else if (!strcmp(s, "--gpu")) a->gpu = 1;
        else if (!strcmp(s, "--geometry-only")) a->req.geometry_only = 1;
        else if (!strcmp(s, "--include-hidden")) a->req.include_hidden = 1;
        else if (s[0] == '-' && s[1]) return cli_fail(ctx, "render: unknown option '%s'", s);
        else if (a->path) return cli_fail(ctx, "render: more than one input file");
        else a->path = s;
    }
    if (!a->path) return cli_fail(ctx, "render: missing input file");
    if (!a->out) return cli_fail(ctx, "render: missing -o OUT.png");
    if (a->defines[0] && !a->gpu) return cli_fail(ctx, "render: --define needs --gpu");
    if (a->generic && !a->gpu) return cli_fail(ctx, "render: --generic needs --gpu");
    if (a->group[0] && !a->gpu) return cli_fail(ctx, "render: --group needs --gpu");
    if (a->have_eye != a->have_target) return cli_fail(ctx, "render: --eye and --target go together");
    if (a->have_eye && a->have_orbit) return cli_fail(ctx, "render: --orbit and --eye/--target exclude each other");
    if (a->have_up && !a->have_eye) return cli_fail(ctx, "render: --up needs --eye and --target");
    return 0;
}

static int make_camera(cli_ctx *ctx, const render_args *a, const cli_scene *s, dacvox_camera *cam)
{
    dacvox_ray_frame f;
    dacvox_error e;
    dacvox_status st;
    memset(cam, 0, sizeof *cam);
    cam->fov_y_deg = a->fov;
    cam->width = a->width;
    cam->height = a->height;
    if (a->have_eye) {
        memcpy(cam->eye, a->eye, sizeof cam->eye);
        memcpy(cam->target, a->target, sizeof cam->target);
        memcpy(cam->up, a->up, sizeof cam->up);
        st = dacvox_camera_frame(cam, &f, &e);
    } else {
        st = dacvox_camera_orbit(cam, s->bbox_min, s->bbox_max, a->orbit, a->elevation, a->distance, &e);
    }
    if (st != DACVOX_OK) return cli_fail_status(ctx, "render: camera", st, &e);
    return 0;
}

int cli_cmd_render(cli_ctx *ctx, int argc, char **argv)
{
    render_args a;
    cli_scene scene;
    dacvox_camera cam;
    dacvox_render_options opt;
    uint8_t *rgba = NULL;
    dacvox_error e;
    dacvox_status st;
    int rc = 1;
    if (parse_args(ctx, argc, argv, &a)) return 1;
    if (cli_scene_load(ctx, a.path, &a.req, &scene)) return 1;
    if (make_camera(ctx, &a, &scene, &cam)) goto done;
    dacvox_render_options_defaults(&opt);
    opt.shadows = a.shadows;
    rgba = (uint8_t *)malloc((size_t)a.width * a.height * 4);
    if (!rgba) {
        cli_fail(ctx, "render: out of memory for a %ux%u image", a.width, a.height);
        goto done;
    }
    if (a.gpu) {
        st = cli_render_gpu(&scene, a.which, a.defines, a.generic, a.group[0] ? a.group : NULL, &cam, &opt, rgba, &e);
        if (st != DACVOX_OK) {
            cli_fail_status(ctx, "render: GPU", st, &e);
            goto done;
        }
    } else {
        dacvox_tracer tracer;
        if (cli_scene_tracer(ctx, &scene, a.which, &tracer)) goto done;
        st = cli_render_cpu(&tracer, &cam, &opt, (unsigned)a.threads, rgba, NULL, &e);
        if (st != DACVOX_OK) {
            cli_fail_status(ctx, "render", st, &e);
            goto done;
        }
    }
    st = cli_png_write(a.out, rgba, a.width, a.height, &e);
    if (st != DACVOX_OK) {
        cli_fail_status(ctx, a.out, st, &e);
        goto done;
    }
    rc = 0;
done:
    free(rgba);
    cli_scene_free(&scene);
    return rc;
}
