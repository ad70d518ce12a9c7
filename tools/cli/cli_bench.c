/* bench: traversal speed along the thesis's three automated camera paths (360 degree orbit,
 * approach from far to near, seeded random jumps), primary rays and primary + shadow rays, for
 * our blob and the SVDAG32 and thesis DAC baselines of the same cells, on CPU threads and on
 * the GPU. The thesis DAC is skipped (with a note) where its array would pass
 * DV_THESIS_TRACE_MAX_WORDS. */
#include "cli_render.h"

#include "util.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static const char *const path_names[CLI_PATH_COUNT] = {"orbit", "approach", "random"};

#define BENCH_ELEVATION 20.0
#define BENCH_APPROACH_FAR 4.0  /* approach path: from 4x to 0.5x that distance */
#define BENCH_APPROACH_NEAR 0.5
/* GPU warm-up per scene, path and variant: long enough for the card's clocks to climb */
#define BENCH_WARM_SECONDS 0.5
#define BENCH_MAX_THREAD_COUNTS 8
#define BENCH_MAX_SCENES 64

typedef struct bench_args {
    uint32_t width, height;
    long long frames, warmup;
    double warm_seconds;    /* GPU: the warm-up rounds last at least this long */
    int paths[CLI_PATH_COUNT];
    int variants[2];        /* [0] primary, [1] shadow */
    unsigned threads[BENCH_MAX_THREAD_COUNTS];
    int thread_counts;
    int gpu, baseline;
    char defines[CLI_GPU_DEFINES_SIZE]; /* --define: switches of our blob's GPU shader */
    char variant[CLI_GPU_DEFINES_SIZE]; /* --variant: those of CLI_VARIANT's */
    int generic;            /* --generic: our blob's shader not specialised for each blob */
    int variant_generic;    /* --variant-generic: nor the variant's */
    int have_variant;       /* a variant is traced: --variant or --variant-generic */
    uint32_t group[2];      /* --group: the GPU work group's width and height (0: the renderer's) */
    unsigned long long seed;
    double distance;        /* scale of every path's camera distance (CLI_BENCH_DISTANCE by default) */
    const char *csv, *json;
    cli_scene_request req;
    const char *scenes[BENCH_MAX_SCENES];
    int scene_count;
} bench_args;

typedef struct bench_row {
    char scene[96];
    cli_structure which;
    char device[16];        /* "cpu1", "cpu2", "gpu" */
    cli_bench_path path;
    int shadows;
    uint32_t width, height;
    long long frames;
    uint64_t rays, primary, hits;
    double seconds;         /* timed seconds: CPU wall clock, GPU timer query (else wall clock) */
    double gpu_wall;        /* GPU rows: wall-clock seconds, launch and synchronisation included */
    int gpu_timer;          /* GPU rows: 1 when seconds come from the timer query */
    double ratio;           /* Mrays/s over SVDAG32's on the same scene, device, path and variant; 0 if none */
    double ratio_thesis;    /* the same over the thesis DAC's */
    double ratio_variant;   /* the same over the --variant shader's */
} bench_row;

/* A small seeded generator of its own, so paths are the same on every platform. */
static uint64_t rng_next(uint64_t *s)
{
    uint64_t x = *s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *s = x;
    return x * 0x2545F4914F6CDD1DULL;
}

static double rng_unit(uint64_t *s) { return (double)(rng_next(s) >> 11) * (1.0 / 9007199254740992.0); }

dacvox_status cli_bench_camera(cli_bench_path path, long long i, long long n, unsigned long long seed, double dist,
                                 const cli_scene *s, uint32_t w, uint32_t h, dacvox_camera *cam, dacvox_error *e)
{
    double u = n > 1 ? (double)i / (double)(n - 1) : 0.0;
    memset(cam, 0, sizeof *cam);
    cam->fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV;
    cam->width = w;
    cam->height = h;
    if (path == CLI_PATH_ORBIT)
        return dacvox_camera_orbit(cam, s->bbox_min, s->bbox_max, 360.0 * (double)i / (double)(n > 0 ? n : 1),
                                   BENCH_ELEVATION, dist, e);
    if (path == CLI_PATH_APPROACH)
        return dacvox_camera_orbit(cam, s->bbox_min, s->bbox_max, 30.0, BENCH_ELEVATION,
                                   dist * BENCH_APPROACH_FAR * pow(BENCH_APPROACH_NEAR / BENCH_APPROACH_FAR, u), e);
    {
        /* Frame i's jump depends on (seed, i) only. */
        uint64_t st = (uint64_t)seed * 0x9E3779B97F4A7C15ULL + (uint64_t)i * 0xD1B54A32D192ED03ULL + 1;
        double az, el, scale;
        dacvox_status r;
        int k;
        (void)rng_next(&st);
        az = 360.0 * rng_unit(&st);
        el = -30.0 + 100.0 * rng_unit(&st);
        scale = 0.5 + 1.5 * rng_unit(&st);
        r = dacvox_camera_orbit(cam, s->bbox_min, s->bbox_max, az, el, dist * scale, e);
        if (r != DACVOX_OK) return r;
        for (k = 0; k < 3; k++)
            cam->target[k] = (double)s->bbox_min[k] +
                             rng_unit(&st) * ((double)s->bbox_max[k] - (double)s->bbox_min[k] + 1.0);
        return DACVOX_OK;
    }
}

static int parse_list(const char *v, const char *const *names, int count, int *on)
{
    char buf[128], *p, *tok;
    int i;
    if (!v || strlen(v) >= sizeof buf) return 0;
    strcpy(buf, v);
    for (i = 0; i < count; i++) on[i] = 0;
    for (p = buf; (tok = p) != NULL; p = p ? p + 1 : NULL) {
        int found = 0;
        p = strchr(p, ',');
        if (p) *p = '\0';
        for (i = 0; i < count; i++)
            if (!strcmp(tok, names[i])) on[i] = found = 1;
        if (!found) return 0;
    }
    return 1;
}

static int parse_threads(const char *v, bench_args *a)
{
    char buf[128], *p, *tok;
    if (!v || strlen(v) >= sizeof buf) return 0;
    strcpy(buf, v);
    a->thread_counts = 0;
    if (!strcmp(buf, "none")) return 1;
    for (p = buf; (tok = p) != NULL; p = p ? p + 1 : NULL) {
        long long n;
        p = strchr(p, ',');
        if (p) *p = '\0';
        if (a->thread_counts >= BENCH_MAX_THREAD_COUNTS || !cli_parse_i64(tok, 1, 1024, &n)) return 0;
        a->threads[a->thread_counts++] = (unsigned)n;
    }
    return 1;
}

static int parse_args(cli_ctx *ctx, int argc, char **argv, bench_args *a)
{
    static const char *const variant_names[2] = {"primary", "shadow"};
    int i;
    memset(a, 0, sizeof *a);
    a->width = 1920;
    a->height = 1080;
    a->frames = 36;
    a->warmup = 2;
    a->warm_seconds = BENCH_WARM_SECONDS;
    a->paths[0] = a->paths[1] = a->paths[2] = 1;
    a->variants[0] = a->variants[1] = 1;
    a->threads[0] = 1;
    a->threads[1] = 2;
    a->thread_counts = 2;
    a->baseline = 1;
    a->seed = 1;
    a->distance = CLI_BENCH_DISTANCE;
    for (i = 1; i < argc; i++) {
        const char *s = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(s, "--size")) {
            if (!cli_parse_size(v, &a->width, &a->height))
                return cli_fail(ctx, "bench: --size needs WxH (1..65536 each, at most %lld pixels)", (long long)CLI_MAX_PIXELS);
            i++;
        } else if (!strcmp(s, "--frames")) {
            if (!cli_parse_i64(v, 1, 1000000, &a->frames)) return cli_fail(ctx, "bench: --frames needs 1..1000000");
            i++;
        } else if (!strcmp(s, "--warmup")) {
            if (!cli_parse_i64(v, 0, 1000, &a->warmup)) return cli_fail(ctx, "bench: --warmup needs 0..1000");
            i++;
        } else if (!strcmp(s, "--warmup-seconds")) {
            if (!cli_parse_double(v, &a->warm_seconds) || !(a->warm_seconds >= 0.0 && a->warm_seconds <= 60.0))
                return cli_fail(ctx, "bench: --warmup-seconds needs 0..60");
            i++;
        } else if (!strcmp(s, "--paths")) {
            if (!parse_list(v, path_names, CLI_PATH_COUNT, a->paths))
                return cli_fail(ctx, "bench: --paths takes a list of orbit,approach,random");
            i++;
        } else if (!strcmp(s, "--rays")) {
            if (!parse_list(v, variant_names, 2, a->variants))
                return cli_fail(ctx, "bench: --rays takes a list of primary,shadow");
            i++;
        } else if (!strcmp(s, "--cpu")) {
            if (!parse_threads(v, a)) return cli_fail(ctx, "bench: --cpu takes thread counts (e.g. 1,2) or 'none'");
            i++;
        } else if (!strcmp(s, "--distance")) {
            if (!cli_parse_double(v, &a->distance) || !(a->distance >= 0.05 && a->distance <= 1000.0))
                return cli_fail(ctx, "bench: --distance needs a scale in [0.05, 1000]");
            i++;
        } else if (!strcmp(s, "--seed")) {
            if (!cli_parse_u64(v, &a->seed)) return cli_fail(ctx, "bench: --seed needs an integer");
            i++;
        } else if (!strcmp(s, "--csv") || !strcmp(s, "--json")) {
            if (!v) return cli_fail(ctx, "bench: %s needs a file name", s);
            if (s[2] == 'c') a->csv = v;
            else a->json = v;
            i++;
        } else if (!strcmp(s, "--define") || !strcmp(s, "--variant")) {
            if (!cli_gpu_add_define(s[2] == 'd' ? a->defines : a->variant, v))
                return cli_fail(ctx, "bench: %s takes NAME or NAME=VALUE (letters, digits, '_', '.')", s);
            i++;
        } else if (!strcmp(s, "--group")) {
            if (!cli_parse_group(v, a->group))
                return cli_fail(ctx, "bench: --group takes WxH, 1 to 1024 invocations in all");
            i++;
        } else if (!strcmp(s, "--gpu")) a->gpu = 1;
        else if (!strcmp(s, "--generic")) a->generic = 1;
        else if (!strcmp(s, "--variant-generic")) a->variant_generic = 1;
        else if (!strcmp(s, "--no-baseline")) a->baseline = 0;
        else if (!strcmp(s, "--geometry-only")) a->req.geometry_only = 1;
        else if (!strcmp(s, "--include-hidden")) a->req.include_hidden = 1;
        else if (s[0] == '-' && s[1]) return cli_fail(ctx, "bench: unknown option '%s'", s);
        else if (a->scene_count == BENCH_MAX_SCENES)
            return cli_fail(ctx, "bench: more than %d scenes", BENCH_MAX_SCENES);
        else a->scenes[a->scene_count++] = s;
    }
    if (!a->scene_count) return cli_fail(ctx, "bench: no scene given (FILE.vox, FILE.dacvox or gen:KIND:N)");
    if (a->defines[0] && !a->gpu) return cli_fail(ctx, "bench: --define needs --gpu");
    a->have_variant = a->variant[0] || a->variant_generic;
    if (a->have_variant && !a->gpu) return cli_fail(ctx, "bench: --variant needs --gpu");
    if (a->generic && !a->gpu) return cli_fail(ctx, "bench: --generic needs --gpu");
    if (a->group[0] && !a->gpu) return cli_fail(ctx, "bench: --group needs --gpu");
    if (!a->thread_counts && !a->gpu) return cli_fail(ctx, "bench: nothing to run (--cpu none and no --gpu)");
#if !defined(DACVOX_CLI_GPU)
    if (a->gpu) return cli_fail(ctx, "bench: --gpu: this dacvox was built without GPU support");
#endif
    a->req.want_svdag32 = a->baseline;
    a->req.want_thesis = a->baseline;
    return 0;
}

/* A growable text buffer for the CSV and JSON outputs. */
typedef struct text {
    char *p;
    size_t len, cap;
    int oom;
} text;

static void text_printf(text *t, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (t->oom) return;
    for (;;) {
        size_t room = t->cap - t->len;
        va_start(ap, fmt);
        n = vsnprintf(t->p ? t->p + t->len : NULL, t->p ? room : 0, fmt, ap);
        va_end(ap);
        if (n < 0) {
            t->oom = 1;
            return;
        }
        if (t->p && (size_t)n < room) {
            t->len += (size_t)n;
            return;
        }
        {
            size_t cap = t->cap ? t->cap * 2 : 4096;
            char *q;
            while (cap < t->len + (size_t)n + 1) cap *= 2;
            q = (char *)realloc(t->p, cap);
            if (!q) {
                t->oom = 1;
                return;
            }
            t->p = q;
            t->cap = cap;
        }
    }
}

static double row_mrays(const bench_row *r) { return r->seconds > 0 ? (double)r->rays / r->seconds * 1e-6 : 0.0; }
static double row_ms(const bench_row *r) { return r->frames ? r->seconds * 1e3 / (double)r->frames : 0.0; }
static double row_hit(const bench_row *r) { return r->primary ? 100.0 * (double)r->hits / (double)r->primary : 0.0; }
static const char *row_clock(const bench_row *r)
{
    return strcmp(r->device, "gpu") ? "wall" : r->gpu_timer ? "gltimer" : "glwall";
}

/* A ratio column's text: "-" where there is none. */
static void format_ratio(char out[16], double r)
{
    if (r > 0) snprintf(out, 16, "%.2f", r);
    else strcpy(out, "-");
}

static void print_table(cli_ctx *ctx, const bench_row *rows, size_t n)
{
    size_t i;
    int variant = 0;
    for (i = 0; i < n; i++) variant |= rows[i].which == CLI_VARIANT;
    fprintf(ctx->out, "%-24s %-8s %-6s %-9s %-8s %10s %7s %9s %10s %6s %8s %8s %s%s\n", "scene", "struct", "device",
            "path", "rays", "size", "frames", "ms/frame", "Mrays/s", "hit%", "ours/sv", "ours/th",
            variant ? "ours/var " : "", "clock");
    /* the ours/var column only when a variant was traced */
    for (i = 0; i < n; i++) {
        const bench_row *r = &rows[i];
        char size[32], ratio[16], ratio_th[16], ratio_var[16];
        snprintf(size, sizeof size, "%ux%u", r->width, r->height);
        format_ratio(ratio, r->ratio);
        format_ratio(ratio_th, r->ratio_thesis);
        format_ratio(ratio_var, r->ratio_variant);
        fprintf(ctx->out, "%-24s %-8s %-6s %-9s %-8s %10s %7lld %9.3f %10.1f %6.1f %8s %8s %*s%s%s\n", r->scene,
                cli_structure_name(r->which), r->device, path_names[r->path], r->shadows ? "shadow" : "primary", size,
                r->frames, row_ms(r), row_mrays(r), row_hit(r), ratio, ratio_th, variant ? 8 : 0, variant ? ratio_var : "",
                variant ? " " : "", row_clock(r));
    }
}

/* switch lines "#define NAME VALUE" as a JSON array of "NAME VALUE" strings (their characters
 * need no escape) */
static void json_defines(text *t, const char *key, const char *d)
{
    int first = 1;
    text_printf(t, "\n \"%s\": [", key);
    while (*d) {
        const char *end = strchr(d, '\n');
        text_printf(t, "%s\"%.*s\"", first ? "" : ", ", (int)(end - d - 8), d + 8);
        first = 0;
        d = end + 1;
    }
    text_printf(t, "],");
}

#if defined(DACVOX_CLI_GPU)
/* "bench: SCENE: our blob's shader for DACVOX_LEAF_KIND 3 DACVOX_DAC_LEVELS 1 ..." */
static void print_specialization(cli_ctx *ctx, const char *scene, const char *spec)
{
    fprintf(ctx->err, "bench: %s: our blob's shader for ", scene);
    cli_print_defines(ctx->err, spec, " ", "", " ");
    fputc('\n', ctx->err);
}
#endif

static int write_outputs(cli_ctx *ctx, const bench_args *a, const bench_row *rows, size_t n)
{
    size_t i;
    dacvox_error e;
    if (a->csv) {
        text t = {NULL, 0, 0, 0};
        text_printf(&t, "scene,structure,device,path,rays,width,height,frames,traced_rays,primary_rays,hits,"
                        "seconds,ms_per_frame,mrays_per_s,hit_percent,ratio_ours_svdag32,clock,"
                        "gpu_wall_ms_per_frame,ratio_ours_thesis,ratio_ours_variant\n");
        for (i = 0; i < n; i++) {
            const bench_row *r = &rows[i];
            text_printf(&t, "%s,%s,%s,%s,%s,%u,%u,%lld,%llu,%llu,%llu,%.6f,%.4f,%.3f,%.2f,%.4f,%s,%.4f,%.4f,%.4f\n", r->scene,
                        cli_structure_name(r->which), r->device, path_names[r->path],
                        r->shadows ? "shadow" : "primary", r->width, r->height, r->frames,
                        (unsigned long long)r->rays, (unsigned long long)r->primary, (unsigned long long)r->hits,
                        r->seconds, row_ms(r), row_mrays(r), row_hit(r), r->ratio, row_clock(r),
                        r->frames ? r->gpu_wall * 1e3 / (double)r->frames : 0.0, r->ratio_thesis, r->ratio_variant);
        }
        if (t.oom || dv_write_file_atomic(a->csv, t.p, t.len, &e) != DACVOX_OK) {
            free(t.p);
            return t.oom ? cli_fail(ctx, "bench: out of memory") : cli_fail_status(ctx, a->csv, e.status, &e);
        }
        free(t.p);
    }
    if (a->json) {
        text t = {NULL, 0, 0, 0};
        text_printf(&t, "{\"dacvox\": \"%s\", \"width\": %u, \"height\": %u, \"frames\": %lld, \"warmup\": %lld, "
                        "\"warmup_seconds\": %g, \"seed\": %llu, \"distance\": %g,",
                    dacvox_version_string(), a->width, a->height, a->frames, a->warmup, a->warm_seconds, a->seed,
                    a->distance);
        json_defines(&t, "gpu_defines", a->defines);
        json_defines(&t, "gpu_variant", a->variant);
        text_printf(&t, "\n \"gpu_generic\": %s, \"gpu_variant_generic\": %s, \"gpu_group\": [%u, %u],",
                    a->generic ? "true" : "false", a->variant_generic ? "true" : "false",
                    (unsigned)(a->group[0] ? a->group[0] : CLI_GPU_GROUP_DEFAULT_W),
                    (unsigned)(a->group[0] ? a->group[1] : CLI_GPU_GROUP_DEFAULT_H));
        text_printf(&t, "\n \"rows\": [");
        for (i = 0; i < n; i++) {
            const bench_row *r = &rows[i];
            text_printf(&t, "%s\n  {\"scene\": \"%s\", \"structure\": \"%s\", \"device\": \"%s\", \"path\": \"%s\", "
                            "\"rays\": \"%s\", \"traced_rays\": %llu, \"primary_rays\": %llu, \"hits\": %llu, "
                            "\"seconds\": %.6f, \"ms_per_frame\": %.4f, \"mrays_per_s\": %.3f, \"hit_percent\": %.2f, "
                            "\"ratio_ours_svdag32\": %.4f, \"clock\": \"%s\", \"gpu_wall_ms_per_frame\": %.4f, "
                            "\"ratio_ours_thesis\": %.4f, \"ratio_ours_variant\": %.4f}",
                        i ? "," : "", r->scene, cli_structure_name(r->which), r->device, path_names[r->path],
                        r->shadows ? "shadow" : "primary", (unsigned long long)r->rays,
                        (unsigned long long)r->primary, (unsigned long long)r->hits, r->seconds, row_ms(r),
                        row_mrays(r), row_hit(r), r->ratio, row_clock(r),
                        r->frames ? r->gpu_wall * 1e3 / (double)r->frames : 0.0, r->ratio_thesis, r->ratio_variant);
        }
        text_printf(&t, "\n]}\n");
        if (t.oom || dv_write_file_atomic(a->json, t.p, t.len, &e) != DACVOX_OK) {
            free(t.p);
            return t.oom ? cli_fail(ctx, "bench: out of memory") : cli_fail_status(ctx, a->json, e.status, &e);
        }
        free(t.p);
    }
    return 0;
}

/* 1 when row b is another structure's row of our blob's row a: the same scene, device, path and
 * ray kind. */
static int beside_ours(const bench_row *a, const bench_row *b)
{
    return a->which == CLI_OURS && b->which != CLI_OURS && !strcmp(b->scene, a->scene) &&
           !strcmp(b->device, a->device) && b->path == a->path && b->shadows == a->shadows;
}

/* Ratios ours / SVDAG32, ours / thesis DAC and ours / --variant between rows of the same scene,
 * device, path and ray kind. */
static void fill_ratios(bench_row *rows, size_t n)
{
    size_t i, j;
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            double r;
            if (!beside_ours(&rows[i], &rows[j]) || !(row_mrays(&rows[j]) > 0)) continue;
            r = row_mrays(&rows[i]) / row_mrays(&rows[j]);
            if (rows[j].which == CLI_SVDAG32) rows[i].ratio = r;
            else if (rows[j].which == CLI_THESIS) rows[i].ratio_thesis = r;
            else rows[i].ratio_variant = r;
        }
    }
}

/* Every structure traces the same hits (the same traversal over the same cells): a row of the
 * same scene, device, path and ray kind whose hits differ from our blob's was traced by a wrong
 * shader or reader (a --variant that breaks the traversal, a miscompile), and its rate means
 * nothing. Each such row is reported; 1 when there is one. */
static int hits_differ(cli_ctx *ctx, const bench_row *rows, size_t n)
{
    size_t i, j;
    int bad = 0;
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            if (!beside_ours(&rows[i], &rows[j]) || rows[j].hits == rows[i].hits) continue;
            fprintf(ctx->err, "bench: %s %s %s %s: %s hit %llu rays, ours %llu: not the same traversal\n",
                    rows[j].scene, rows[j].device, path_names[rows[j].path], rows[j].shadows ? "shadow" : "primary",
                    cli_structure_name(rows[j].which), (unsigned long long)rows[j].hits,
                    (unsigned long long)rows[i].hits);
            bad = 1;
        }
    }
    return bad;
}

/* One thread count and path of one scene on the CPU, every structure in rows (NULL: not traced)
 * taking turns frame by frame, as on the GPU: the warm-up rounds untimed, then the timed ones.
 * A shared machine's load changes within seconds, and taking turns puts it on every structure
 * alike (one structure after the other, a model's one-thread ratio moved by up to 1.78x between
 * runs; in turns by 1.15x at most: docs/PERFORMANCE.md). */
static int run_cpu(cli_ctx *ctx, const bench_args *a, const cli_scene *s, const dacvox_tracer tr[CLI_STRUCTURES],
                   unsigned threads, cli_bench_path path, int shadows, bench_row *rows[CLI_STRUCTURES], uint8_t *rgba)
{
    dacvox_render_options opt;
    long long f;
    dacvox_error e;
    dacvox_render_options_defaults(&opt);
    opt.shadows = shadows;
    for (f = -a->warmup; f < a->frames; f++) {
        dacvox_camera cam;
        int w;
        dacvox_status r = cli_bench_camera(path, f < 0 ? 0 : f, a->frames, a->seed, a->distance, s, a->width, a->height,
                                      &cam, &e);
        if (r != DACVOX_OK) return cli_fail_status(ctx, "bench: camera", r, &e);
        for (w = 0; w < CLI_STRUCTURES; w++) {
            bench_row *row = rows[w];
            dacvox_render_stats st;
            double t0;
            if (!row) continue;
            t0 = cli_now();
            r = cli_render_cpu(&tr[w], &cam, &opt, threads, rgba, &st, &e);
            if (r != DACVOX_OK) return cli_fail_status(ctx, "bench: render", r, &e);
            if (f < 0) continue;
            row->seconds += cli_now() - t0;
            row->rays += st.primary_rays + st.shadow_rays;
            row->primary += st.primary_rays;
            row->hits += st.hits;
        }
    }
    return 0;
}

#if defined(DACVOX_CLI_GPU)
typedef enum gpu_pass { GPU_WARM, GPU_TIME, GPU_COUNT } gpu_pass;

/* Frame f of the path for every structure in rows (NULL: not traced), in turn. GPU_WARM: untimed
 * (frame 0's camera); GPU_TIME: timed, nothing read back but one word; GPU_COUNT: untimed, the
 * image read back to count the rays and hits. */
static int gpu_round(cli_ctx *ctx, const bench_args *a, const cli_scene *s, cli_gpu *gpu, cli_bench_path path,
                     const dacvox_render_options *opt, gpu_pass pass, long long f, bench_row *rows[CLI_STRUCTURES])
{
    dacvox_camera cam;
    dacvox_error e;
    int w;
    dacvox_status r = cli_bench_camera(path, pass == GPU_WARM ? 0 : f, a->frames, a->seed, a->distance, s, a->width,
                                  a->height, &cam, &e);
    if (r != DACVOX_OK) return cli_fail_status(ctx, "bench: camera", r, &e);
    for (w = 0; w < CLI_STRUCTURES; w++) {
        bench_row *row = rows[w];
        dacvox_render_stats st;
        cli_gpu_times tm;
        if (!row) continue;
        r = cli_gpu_select(gpu, (cli_structure)w, &e);
        if (r == DACVOX_OK)
            r = cli_gpu_frame(gpu, &cam, opt, pass == GPU_COUNT ? NULL : &tm, NULL, pass == GPU_COUNT ? &st : NULL, &e);
        if (r != DACVOX_OK) return cli_fail_status(ctx, "bench: GPU frame", r, &e);
        if (pass == GPU_TIME) {
            /* The timer query when the driver's timer sees the work (llvmpipe's reports
             * nanoseconds for a dispatch it runs later), else the wall clock; decided on the
             * first timed frame. */
            if (f == 0) row->gpu_timer = tm.timer >= 1e-6 && tm.timer >= 0.02 * tm.wall;
            row->seconds += row->gpu_timer ? tm.timer : tm.wall;
            row->gpu_wall += tm.wall;
        } else if (pass == GPU_COUNT) {
            row->rays += st.primary_rays + st.shadow_rays;
            row->primary += st.primary_rays;
            row->hits += st.hits;
        }
    }
    return 0;
}

/* One path and variant of one scene on the GPU, every structure uploaded taking turns frame by
 * frame: untimed rounds (at least a->warmup, lasting at least a->warm_seconds), the timed
 * rounds, then the same frames again untimed to count rays and hits. The card's clocks follow
 * its load: they drop while the CPU loads a scene or reads an image back and climb under work
 * (frame times of one binary moved by up to 2.5x between runs on an H100 while every frame was
 * read back: docs/PERFORMANCE.md). So the timed frames run back to back, and taking turns puts
 * any change left on every structure alike. */
static int run_gpu(cli_ctx *ctx, const bench_args *a, const cli_scene *s, cli_gpu *gpu, cli_bench_path path,
                   int shadows, bench_row *rows[CLI_STRUCTURES])
{
    dacvox_render_options opt;
    long long f, warm;
    double start = cli_now();
    dacvox_render_options_defaults(&opt);
    opt.shadows = shadows;
    for (warm = 0; warm < a->warmup || cli_now() - start < a->warm_seconds; warm++)
        if (gpu_round(ctx, a, s, gpu, path, &opt, GPU_WARM, 0, rows)) return 1;
    for (f = 0; f < a->frames; f++)
        if (gpu_round(ctx, a, s, gpu, path, &opt, GPU_TIME, f, rows)) return 1;
    for (f = 0; f < a->frames; f++)
        if (gpu_round(ctx, a, s, gpu, path, &opt, GPU_COUNT, f, rows)) return 1;
    return 0;
}
#endif

static bench_row *push_row(bench_row **rows, size_t *n, size_t *cap)
{
    if (*n == *cap) {
        size_t c = *cap ? *cap * 2 : 64;
        bench_row *p = (bench_row *)realloc(*rows, c * sizeof *p);
        if (!p) return NULL;
        *rows = p;
        *cap = c;
    }
    memset(&(*rows)[*n], 0, sizeof **rows);
    return &(*rows)[(*n)++];
}

/* A row's index per device (CPU thread counts, then the GPU), structure, path and ray kind;
 * NO_ROW where none is traced. */
#define NO_ROW ((size_t)-1)
typedef size_t row_index[BENCH_MAX_THREAD_COUNTS + 1][CLI_STRUCTURES][CLI_PATH_COUNT][2];

static void print_progress(cli_ctx *ctx, const bench_row *r)
{
    fprintf(ctx->err, "bench: %s %s %s %s %s: %.1f Mrays/s\n", r->scene, cli_structure_name(r->which), r->device,
            path_names[r->path], r->shadows ? "shadow" : "primary", row_mrays(r));
}

/* The rows of one structure of one scene: every CPU thread count, path and ray kind, and with
 * gpu the GPU's (device slot a->thread_counts). CLI_VARIANT has GPU rows only (on the CPU it is
 * our blob). bench_cpu and bench_gpu then run them, structures in turn. */
static int add_rows(cli_ctx *ctx, const bench_args *a, const cli_scene *s, cli_structure which, int gpu,
                    bench_row **rows, size_t *n, size_t *cap, row_index index)
{
    int t, p, v;
    for (t = which == CLI_VARIANT ? a->thread_counts : 0; t <= a->thread_counts; t++) {
        char device[16];
        if (t == a->thread_counts) {
            if (!gpu) break;
            strcpy(device, "gpu");
        } else {
            snprintf(device, sizeof device, "cpu%u", a->threads[t]);
        }
        for (p = 0; p < CLI_PATH_COUNT; p++)
            for (v = 0; v < 2; v++) {
                bench_row *r;
                if (!a->paths[p] || !a->variants[v]) continue;
                r = push_row(rows, n, cap);
                if (!r) return cli_fail(ctx, "bench: out of memory");
                snprintf(r->scene, sizeof r->scene, "%s", s->name);
                r->which = which;
                strcpy(r->device, device);
                r->path = (cli_bench_path)p;
                r->shadows = v;
                r->width = a->width;
                r->height = a->height;
                r->frames = a->frames;
                index[t][which][p][v] = *n - 1;
            }
    }
    return 0;
}

/* The rows of device slot t that index names, per structure (NULL: none). */
static void turn_rows(bench_row *rows, row_index index, int t, int p, int v, bench_row *turn[CLI_STRUCTURES])
{
    int w;
    for (w = 0; w < CLI_STRUCTURES; w++) turn[w] = index[t][w][p][v] == NO_ROW ? NULL : &rows[index[t][w][p][v]];
}

/* The CPU rows of one scene, thread count by thread count and path by path. */
static int bench_cpu(cli_ctx *ctx, const bench_args *a, const cli_scene *s, const dacvox_tracer tr[CLI_STRUCTURES],
                     bench_row *rows, row_index index, uint8_t *rgba)
{
    int t, p, v, w;
    for (t = 0; t < a->thread_counts; t++)
        for (p = 0; p < CLI_PATH_COUNT; p++)
            for (v = 0; v < 2; v++) {
                bench_row *turn[CLI_STRUCTURES];
                if (!a->paths[p] || !a->variants[v]) continue;
                turn_rows(rows, index, t, p, v, turn);
                if (run_cpu(ctx, a, s, tr, a->threads[t], (cli_bench_path)p, v, turn, rgba)) return 1;
                for (w = 0; w < CLI_STRUCTURES; w++)
                    if (turn[w]) print_progress(ctx, turn[w]);
            }
    return 0;
}

#if defined(DACVOX_CLI_GPU)
/* The GPU rows of one scene (every structure uploaded), path by path. */
static int bench_gpu(cli_ctx *ctx, const bench_args *a, const cli_scene *s, cli_gpu *gpu, bench_row *rows,
                     row_index index)
{
    int p, v, w;
    for (p = 0; p < CLI_PATH_COUNT; p++)
        for (v = 0; v < 2; v++) {
            bench_row *turn[CLI_STRUCTURES];
            int any = 0;
            turn_rows(rows, index, a->thread_counts, p, v, turn);
            for (w = 0; w < CLI_STRUCTURES; w++) any |= turn[w] != NULL;
            if (!any) continue;
            if (run_gpu(ctx, a, s, gpu, (cli_bench_path)p, v, turn)) return 1;
            for (w = 0; w < CLI_STRUCTURES; w++)
                if (turn[w]) print_progress(ctx, turn[w]);
        }
    return 0;
}
#endif

int cli_cmd_bench(cli_ctx *ctx, int argc, char **argv)
{
    bench_args a;
    bench_row *rows = NULL;
    size_t n = 0, cap = 0;
    uint8_t *rgba = NULL;
    int i, rc = 1;
#if defined(DACVOX_CLI_GPU)
    cli_gpu *gpu = NULL;
#endif
    if (parse_args(ctx, argc, argv, &a)) return 1;
    rgba = (uint8_t *)malloc((size_t)a.width * a.height * 4);
    if (!rgba) return cli_fail(ctx, "bench: out of memory for a %ux%u image", a.width, a.height);
#if defined(DACVOX_CLI_GPU)
    if (a.gpu) {
        dacvox_error e;
        dacvox_status st = cli_gpu_open(&gpu, a.defines, a.generic, &e);
        if (st == DACVOX_OK) st = cli_gpu_set_variant(gpu, a.variant, a.variant_generic, &e);
        if (st == DACVOX_OK && a.group[0]) st = cli_gpu_set_group(gpu, a.group[0], a.group[1], &e);
        if (st != DACVOX_OK) {
            cli_gpu_close(gpu);
            free(rgba);
            return cli_fail_status(ctx, "bench: GPU", st, &e);
        }
        fprintf(ctx->err, "bench: GPU: %s\n", cli_gpu_renderer(gpu));
        if (a.group[0]) fprintf(ctx->err, "bench: work groups of %ux%u\n", (unsigned)a.group[0], (unsigned)a.group[1]);
        if (a.defines[0]) fprintf(ctx->err, "bench: our blob's shader with:\n%s", a.defines);
        if (a.variant[0]) fprintf(ctx->err, "bench: the variant's shader (our blob) with:\n%s", a.variant);
        if (a.generic) fprintf(ctx->err, "bench: our blob's shader generic (not specialised per blob)\n");
        if (a.variant_generic) fprintf(ctx->err, "bench: the variant's shader generic (not specialised per blob)\n");
    }
#endif
    for (i = 0; i < a.scene_count; i++) {
        cli_scene s;
        row_index index;
        dacvox_tracer tr[CLI_STRUCTURES];
        int w, failed = 0;
        if (cli_scene_load(ctx, a.scenes[i], &a.req, &s)) goto done;
        memset(index, 0xFF, sizeof index); /* every entry NO_ROW */
        memset(tr, 0, sizeof tr);
        for (w = 0; w < CLI_STRUCTURES && !failed; w++) {
            int on_gpu = 0;
            if ((w == CLI_SVDAG32 || w == CLI_THESIS) && !a.baseline) continue;
            if (w == CLI_THESIS && !s.have_thesis) continue; /* too large: the load printed a note */
            if (w == CLI_VARIANT && !a.have_variant) continue;
#if defined(DACVOX_CLI_GPU)
            if (gpu) {
                dacvox_error e;
                dacvox_status st = cli_gpu_upload(gpu, &s, (cli_structure)w, &e);
                if (st != DACVOX_OK) {
                    cli_fail_status(ctx, "bench: GPU upload", st, &e);
                    failed = 1;
                    break;
                }
                on_gpu = 1;
            }
#endif
            failed = cli_scene_tracer(ctx, &s, (cli_structure)w, &tr[w]) ||
                     add_rows(ctx, &a, &s, (cli_structure)w, on_gpu, &rows, &n, &cap, index);
        }
        if (!failed) failed = bench_cpu(ctx, &a, &s, tr, rows, index, rgba);
#if defined(DACVOX_CLI_GPU)
        if (!failed && gpu && !a.generic) print_specialization(ctx, a.scenes[i], cli_gpu_specialization(gpu, CLI_OURS));
        if (!failed && gpu) failed = bench_gpu(ctx, &a, &s, gpu, rows, index);
        if (gpu) cli_gpu_unload(gpu); /* no structure of this scene stays on the card */
#endif
        cli_scene_free(&s);
        if (failed) goto done;
    }
    fill_ratios(rows, n);
    print_table(ctx, rows, n);
    rc = write_outputs(ctx, &a, rows, n);
    if (hits_differ(ctx, rows, n)) rc = 1;
done:
#if defined(DACVOX_CLI_GPU)
    cli_gpu_close(gpu);
#endif
    free(rows);
    free(rgba);
    return rc;
}
