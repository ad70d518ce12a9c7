/* render --gpu against the CPU renderer: the same camera on generated scenes and corpus models,
 * our blob, SVDAG32 and the thesis DAC, with and without shadows; the images must match closely (mean absolute
 * difference per channel below 0.5 of 255) and so must the ray counts. Then --define: the
 * switch lines it builds, our blob's shader with checked mode and shared levels (same images),
 * a step cap of 1 (every ray misses: the switches reach the shader) and a switch that breaks
 * the compile (an error, not a crash). Then the structures' buffers kept side by side
 * (cli_gpu_select), our blob's shader specialised per blob and generic, work groups of other
 * shapes (cli_gpu_set_group, --group), and bench --gpu taking turns between them, with --define
 * and --variant, failing when a variant's hits differ from ours.
 * Skips (77) when no GL 4.3 context can be made (or the CLI was built without tools/gpu), after
 * the define checks. */
#include "harness.h"
#include "test_blob_later_minor.h"

#include "cli.h"
#include "cli_render.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 64

#if defined(DACVOX_CLI_GPU)
static cli_ctx quiet(void)
{
    cli_ctx c;
    c.out = stdout;
    c.err = stderr;
    return c;
}

/* The tests' view of s: W x H, elevation 25, close enough that the model covers much of it. */
static void view(const cli_scene *s, double azimuth, dacvox_camera *cam)
{
    memset(cam, 0, sizeof *cam);
    cam->fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV;
    cam->width = W;
    cam->height = H;
    CHECK_STATUS(dacvox_camera_orbit(cam, s->bbox_min, s->bbox_max, azimuth, 25.0, 0.6, NULL), DACVOX_OK);
}

static void compare(cli_gpu *gpu, const cli_scene *s, cli_structure which, double azimuth, int shadows)
{
    static uint8_t cpu[W * H * 4], gl[W * H * 4];
    dacvox_camera cam;
    dacvox_render_options opt;
    dacvox_render_stats a, b;
    dacvox_tracer tr;
    cli_ctx ctx = quiet();
    double sum = 0.0;
    uint32_t i, differ = 0, background = 0;
    view(s, azimuth, &cam);
    dacvox_render_options_defaults(&opt);
    opt.shadows = shadows;
    CHECK(cli_scene_tracer(&ctx, s, which, &tr) == 0);
    memset(cpu, 0, sizeof cpu);
    memset(gl, 0, sizeof gl);
    CHECK_STATUS(cli_render_cpu(&tr, &cam, &opt, 2, cpu, &a, NULL), DACVOX_OK);
    CHECK_STATUS(cli_gpu_upload(gpu, s, which, NULL), DACVOX_OK);
    CHECK_STATUS(cli_gpu_frame(gpu, &cam, &opt, NULL, gl, &b, NULL), DACVOX_OK);
    for (i = 0; i < W * H * 4; i++) {
        int d = abs((int)cpu[i] - (int)gl[i]);
        sum += d;
        differ += d != 0;
    }
    for (i = 0; i < W * H; i++)
        background += cpu[4 * i] == opt.background.r && cpu[4 * i + 1] == opt.background.g &&
                      cpu[4 * i + 2] == opt.background.b;
    printf("%-22s %-8s az %5.1f %-9s: mean |cpu - gpu| %.4f, %u channels differ, hits %llu / %llu, "
           "shadow rays %llu / %llu\n",
           s->name, cli_structure_name(which), azimuth, shadows ? "shadows" : "primary", sum / (W * H * 4), differ,
           (unsigned long long)a.hits, (unsigned long long)b.hits, (unsigned long long)a.shadow_rays,
           (unsigned long long)b.shadow_rays);
    CHECK_MSG(sum / (W * H * 4) < 0.5, "%s: mean absolute difference %g", s->name, sum / (W * H * 4));
    CHECK(a.primary_rays == (uint64_t)W * H && b.primary_rays == a.primary_rays);
    CHECK_MSG(a.hits + 2 >= b.hits && b.hits + 2 >= a.hits, "hits %llu vs %llu", (unsigned long long)a.hits,
              (unsigned long long)b.hits);
    CHECK(a.shadow_rays + 2 >= b.shadow_rays && b.shadow_rays + 2 >= a.shadow_rays);
    /* The scene is in view, and not everywhere: a blank image would compare equal too. */
    CHECK_MSG(a.hits > W * H / 20 && background > 0, "%s: %llu hits", s->name, (unsigned long long)a.hits);
    if (shadows) CHECK(a.shadow_rays > 0);
}

/* cli_gpu_add_define: the lines it writes, and what it refuses. */
static void check_add_define(void)
{
    static const char *const bad[] = {"", "1X", "A=", "A=B C", "A;B", "A=\"x\"", "A B", "=1", "A=1=2", "A.B"};
    char d[CLI_GPU_DEFINES_SIZE], name[80];
    size_t i, added = 0;
    d[0] = '\0';
    CHECK(cli_gpu_add_define(d, "DACVOX_BOUNDS_CHECK"));
    CHECK(cli_gpu_add_define(d, "DACVOX_MAX_STEPS=4096u"));
    CHECK(cli_gpu_add_define(d, "_x9=1.5"));
    CHECK_MSG(!strcmp(d, "#define DACVOX_BOUNDS_CHECK 1\n#define DACVOX_MAX_STEPS 4096u\n#define _x9 1.5\n"), "got %s", d);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK_MSG(!cli_gpu_add_define(d, bad[i]), "accepted '%s'", bad[i]);
    }
    CHECK(!cli_gpu_add_define(d, NULL));
    memset(name, 'A', 65);
    name[65] = '\0';
    CHECK(!cli_gpu_add_define(d, name));
    name[64] = '\0';
    CHECK(cli_gpu_add_define(d, name));
    /* the buffer fills up: refused once it would not fit, and left NUL-terminated */
    while (cli_gpu_add_define(d, name)) added++;
    CHECK(added > 0 && strlen(d) < sizeof d);
}

static void compare_scene(cli_gpu *gpu, const char *spec)
{
    cli_scene s;
    cli_scene_request req;
    cli_ctx ctx = quiet();
    memset(&req, 0, sizeof req);
    req.want_svdag32 = 1;
    req.want_thesis = 1;
    if (cli_scene_load(&ctx, spec, &req, &s)) {
        CHECK_MSG(0, "cannot load %s", spec);
        return;
    }
    compare(gpu, &s, CLI_OURS, 30.0, 0);
    compare(gpu, &s, CLI_OURS, 210.0, 1);
    compare(gpu, &s, CLI_SVDAG32, 30.0, 0);
    compare(gpu, &s, CLI_SVDAG32, 120.0, 1);
    compare(gpu, &s, CLI_THESIS, 30.0, 0);
    compare(gpu, &s, CLI_THESIS, 300.0, 1);
    cli_scene_free(&s);
}

/* Our blob's shader is compiled for each blob's specialisation at its upload, again when the
 * next blob needs another (a deeper DAC, another leaf kind, more levels), and never with
 * generic: every blob renders what the CPU renders, and cli_gpu_specialization names what the
 * shader was compiled for (the specialisation's lines only: no stack switch). */
static int cli_status(int argc, const char **args);

static void check_specialization(void)
{
    /* the last: gen:shell:300's 8 inner levels again, without unique children (2-word stack) */
    static const char *const specs[5] = {"gen:menger:3", "gen:sphere:64", "gen:menger:3", "gen:shell:300",
                                         "shell300_plain.dacvox"};
    const char *convert[7] = {"dacvox", "convert", "gen:shell:300", NULL, "--read-cost", "64", NULL};
    char plain[512];
    cli_scene s[5];
    cli_scene_request req;
    cli_ctx ctx = quiet();
    char want[5][DACVOX_GLSL_DEFINES_SIZE];
    int k, generic, round;
    snprintf(plain, sizeof plain, "%s", tu_tmp_path(specs[4]));
    convert[3] = plain;
    CHECK(cli_status(6, convert) == 0);
    for (k = 0; k < 5; k++) {
        memset(&req, 0, sizeof req);
        req.geometry_only = k == 2;
        if (cli_scene_load(&ctx, k == 4 ? plain : specs[k], &req, &s[k])) {
            CHECK_MSG(0, "cannot load %s", specs[k]);
            while (k-- > 0) cli_scene_free(&s[k]);
            return;
        }
        CHECK_STATUS(dacvox_blob_glsl_defines(s[k].words, s[k].num_words, want[k], sizeof want[k], NULL), DACVOX_OK);
        CHECK((strstr(want[k], "#define DACVOX_UNIQUE_CHILDREN 0\n") != NULL) == (k == 4));
    }
    /* five different specialisations, else the recompiles are not exercised */
    for (k = 0; k < 5; k++)
        for (round = k + 1; round < 5; round++) CHECK(strcmp(want[k], want[round]) != 0);
    for (generic = 0; generic < 2; generic++) {
        cli_gpu *gpu = NULL;
        dacvox_error e;
        if (cli_gpu_open(&gpu, NULL, generic, &e) != DACVOX_OK) {
            CHECK_MSG(0, "cli_gpu_open: %s", e.message);
            break;
        }
        for (round = 0; round < 6; round++) {
            k = round % 5;
            compare(gpu, &s[k], CLI_OURS, 30.0 + 90.0 * round, round & 1);
            CHECK_MSG(!strcmp(cli_gpu_specialization(gpu, CLI_OURS), generic ? "" : want[k]),
                      "%s%s: shader for '%s'", specs[k], k == 2 ? " (geometry)" : "",
                      cli_gpu_specialization(gpu, CLI_OURS));
        }
        cli_gpu_close(gpu);
    }
    printf("our blob's shader specialised per blob (five in turn) and generic: the CPU's images\n");
    {
        /* the stack in shared memory when the caller asks for it: in the switches, not the
         * specialisation */
        cli_gpu *gpu = NULL;
        dacvox_error e;
        if (cli_gpu_open(&gpu, "#define DACVOX_SHARED_STACK 1\n", 0, &e) == DACVOX_OK) {
            for (k = 0; k < 5; k += 3) {
                compare(gpu, &s[k], CLI_OURS, 50.0, 1);
                CHECK_MSG(!strcmp(cli_gpu_specialization(gpu, CLI_OURS), want[k]), "SHARED_STACK 1: shader for '%s'",
                          cli_gpu_specialization(gpu, CLI_OURS));
            }
            cli_gpu_close(gpu);
        } else {
            CHECK_MSG(0, "cli_gpu_open: %s", e.message);
        }
    }
    {
        /* a later format minor's layout of the first: no specialisation, so the generic shader,
         * and the CPU's image of the original (its traversal keeps the original words) */
        cli_gpu *gpu = NULL;
        dacvox_error e;
        size_t ln = 0;
        uint32_t *later = tb_later_minor(s[0].words, s[0].num_words, &ln), *words = s[0].words;
        size_t num_words = s[0].num_words;
        CHECK(later != NULL);
        if (later && cli_gpu_open(&gpu, NULL, 0, &e) == DACVOX_OK) {
            s[0].words = later;
            s[0].num_words = ln;
            compare(gpu, &s[0], CLI_OURS, 40.0, 1);
            CHECK_MSG(!strcmp(cli_gpu_specialization(gpu, CLI_OURS), ""), "later minor: shader for '%s'",
                      cli_gpu_specialization(gpu, CLI_OURS));
            s[0].words = words;
            s[0].num_words = num_words;
            cli_gpu_close(gpu);
        }
        free(later);
    }
    for (k = 0; k < 5; k++) cli_scene_free(&s[k]);
}

/* Each structure keeps its own buffers: two different scenes uploaded as two structures of one
 * context render, when selected in turn, what each renders alone; selecting a structure never
 * uploaded is an error. (bench alternates structures this way.) */
static void check_select(void)
{
    static uint8_t alone[2][W * H * 4], turn[W * H * 4];
    static const char *const specs[2] = {"gen:menger:3", "gen:shell:40"};
    static const cli_structure which[2] = {CLI_OURS, CLI_SVDAG32};
    cli_scene s[2];
    cli_scene_request req;
    cli_ctx ctx = quiet();
    dacvox_camera cam[2];
    cli_gpu *gpu = NULL;
    dacvox_error e;
    int k, round;
    memset(&req, 0, sizeof req);
    req.want_svdag32 = 1;
    for (k = 0; k < 2; k++)
        if (cli_scene_load(&ctx, specs[k], &req, &s[k])) {
            CHECK_MSG(0, "cannot load %s", specs[k]);
            if (k) cli_scene_free(&s[0]);
            return;
        }
    for (k = 0; k < 2; k++) {
        view(&s[k], 30.0, &cam[k]);
        CHECK_STATUS(cli_render_gpu(&s[k], which[k], NULL, 0, NULL, &cam[k], NULL, alone[k], NULL), DACVOX_OK);
    }
    CHECK(memcmp(alone[0], alone[1], sizeof alone[0]) != 0); /* else the test proves nothing */
    CHECK_STATUS(cli_gpu_open(&gpu, NULL, 0, NULL), DACVOX_OK);
    if (!gpu) goto out;
    for (k = 0; k < 2; k++) CHECK_STATUS(cli_gpu_upload(gpu, &s[k], which[k], NULL), DACVOX_OK);
    memset(&e, 0, sizeof e);
    CHECK_STATUS(cli_gpu_select(gpu, CLI_THESIS, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    printf("selecting a structure never uploaded: %s\n", e.message);
    for (round = 0; round < 4; round++) {
        k = round & 1;
        memset(turn, 0, sizeof turn);
        CHECK_STATUS(cli_gpu_select(gpu, which[k], NULL), DACVOX_OK);
        CHECK_STATUS(cli_gpu_frame(gpu, &cam[k], NULL, NULL, turn, NULL, NULL), DACVOX_OK);
        CHECK_MSG(memcmp(turn, alone[k], sizeof turn) == 0, "round %d: %s as %s differs from its own render",
                  round, specs[k], cli_structure_name(which[k]));
    }
    printf("two structures kept on the card: each renders as alone, 4 turns\n");
    cli_gpu_close(gpu);
out:
    for (k = 0; k < 2; k++) cli_scene_free(&s[k]);
}

/* Our blob's shader with switches: checked mode (+ a generous cap) and shared levels render what
 * the CPU renders; a cap of 1 step makes every ray miss (so the switches do reach the shader);
 * a switch that breaks the compile is an error from the upload. */
static void check_defines(void)
{
    static const char *const sets[3][2] = {
        {"DACVOX_BOUNDS_CHECK", "DACVOX_MAX_STEPS=100000u"}, {"DACVOX_SHARED_LEVELS", NULL}, {"DACVOX_BOUNDS_CHECK", "DACVOX_MAX_STEPS=1u"}};
    static uint8_t gl[W * H * 4];
    cli_scene s;
    cli_scene_request req;
    cli_ctx ctx = quiet();
    size_t k;
    memset(&req, 0, sizeof req);
    if (cli_scene_load(&ctx, "gen:menger:3", &req, &s)) {
        CHECK_MSG(0, "cannot load gen:menger:3");
        return;
    }
    for (k = 0; k < 4; k++) {
        char d[CLI_GPU_DEFINES_SIZE];
        cli_gpu *gpu = NULL;
        dacvox_error e;
        d[0] = '\0';
        if (k < 3) {
            CHECK(cli_gpu_add_define(d, sets[k][0]));
            if (sets[k][1]) CHECK(cli_gpu_add_define(d, sets[k][1]));
        } else {
            CHECK(cli_gpu_add_define(d, "DACVOX_BUFFER_WORDS=no_such_uniform"));
            CHECK(cli_gpu_add_define(d, "DACVOX_BOUNDS_CHECK"));
        }
        if (cli_gpu_open(&gpu, d, 0, &e) != DACVOX_OK) {
            CHECK_MSG(0, "cli_gpu_open with switches: %s", e.message);
            break;
        }
        if (k < 2) {
            compare(gpu, &s, CLI_OURS, 30.0, 0);
            compare(gpu, &s, CLI_OURS, 210.0, 1);
        } else if (k == 2) {
            dacvox_camera cam;
            dacvox_render_options opt;
            dacvox_render_stats st;
            view(&s, 30.0, &cam);
            dacvox_render_options_defaults(&opt);
            CHECK_STATUS(cli_gpu_upload(gpu, &s, CLI_OURS, NULL), DACVOX_OK);
            CHECK_STATUS(cli_gpu_frame(gpu, &cam, &opt, NULL, gl, &st, NULL), DACVOX_OK);
            printf("%-22s ours with a 1-step cap: %llu hits\n", s.name, (unsigned long long)st.hits);
            CHECK_MSG(st.hits == 0, "a 1-step cap still gave %llu hits", (unsigned long long)st.hits);
        } else {
            memset(&e, 0, sizeof e);
            CHECK(cli_gpu_upload(gpu, &s, CLI_OURS, &e) != DACVOX_OK);
            printf("a switch that breaks the shader: %s\n", e.message);
            CHECK(e.message[0] != '\0');
        }
        cli_gpu_close(gpu);
    }
    cli_scene_free(&s);
}

/* Exit status of the CLI run with args (output and messages discarded). */
static int cli_status(int argc, const char **args)
{
    FILE *out = tmpfile(), *err = tmpfile();
    int rc = -1;
    CHECK(out && err);
    if (out && err) rc = dacvox_cli_run(argc, (char **)args, out, err);
    if (out) fclose(out);
    if (err) fclose(err);
    return rc;
}

/* Runs bench with args, args[json_at] set to a temporary JSON file called name; the run must
 * end with status rc. Returns the JSON text (free it), NULL when there is none. */
static char *bench_json_rc(int argc, const char **args, int json_at, const char *name, int rc)
{
    static char json[512];
    char *text;
    size_t size = 0;
    int got;
    snprintf(json, sizeof json, "%s", tu_tmp_path(name));
    args[json_at] = json;
    got = cli_status(argc, args);
    CHECK_MSG(got == rc, "bench %s: status %d, not %d", name, got, rc);
    text = (char *)tu_read_file(json, &size);
    CHECK(text != NULL);
    if (text) text[size] = '\0'; /* tu_read_file leaves room for it */
    return text;
}

/* bench_json_rc for a run that must succeed */
static char *bench_json(int argc, const char **args, int json_at, const char *name)
{
    return bench_json_rc(argc, args, json_at, name, 0);
}

/* Occurrences of needle in text. */
static int count(const char *text, const char *needle)
{
    int n = 0;
    for (; (text = strstr(text, needle)) != NULL; text++) n++;
    return n;
}

/* bench --gpu --define: the switches are printed and recorded in the JSON; --define without
 * --gpu is a usage error. */
static void check_bench_defines(void)
{
    const char *args[] = {"dacvox", "bench", "gen:menger:2", "--size", "16x16", "--frames", "1", "--warmup", "0",
                          "--paths", "orbit", "--rays", "primary", "--cpu", "none", "--no-baseline", "--define",
                          "DACVOX_MAX_STEPS=100000u", "--define", "DACVOX_BOUNDS_CHECK", "--json", NULL, "--gpu"};
    char *text = bench_json(23, args, 21, "bench_defines.json");
    if (text) {
        CHECK_MSG(strstr(text, "\"gpu_defines\": [\"DACVOX_MAX_STEPS 100000u\", \"DACVOX_BOUNDS_CHECK 1\"]") != NULL,
                  "%.200s", text);
        free(text);
    }
    CHECK(cli_status(22, args) == 1); /* the same without --gpu */
}

/* The first `max` "hits" values of a bench JSON, in row order; returns how many were found. */
static int json_hits(const char *text, unsigned long long *hits, int max)
{
    const char *p = text;
    int n = 0;
    while (n < max && (p = strstr(p, "\"hits\": ")) != NULL) hits[n++] = strtoull(p += 9, NULL, 10);
    return n;
}

/* bench --gpu with the baselines: the three structures take turns, and each GPU row holds its
 * own frames (frames x pixels primary rays) and the same hits (same cells, same cameras);
 * --warmup-seconds is recorded, and refused out of range. */
static void check_bench_turns(void)
{
    const char *args[] = {"dacvox", "bench", "gen:menger:2", "--size", "16x16", "--frames", "3", "--warmup", "1",
                          "--warmup-seconds", "0.05", "--paths", "orbit,random", "--rays", "primary", "--cpu", "none",
                          "--json", NULL, "--gpu"};
    char *text = bench_json(20, args, 18, "bench_turns.json");
    if (text) {
        unsigned long long hits[6];
        int n, i;
        CHECK(strstr(text, "\"warmup_seconds\": 0.05,") != NULL);
        CHECK_MSG(count(text, "\"device\": \"gpu\"") == 6 && count(text, "\"primary_rays\": 768,") == 6, "%.400s", text);
        n = json_hits(text, hits, 6);
        CHECK(n == 6);
        /* rows: ours orbit, ours random, svdag32 orbit, ... */
        for (i = 2; i < n; i++) CHECK_MSG(hits[i] == hits[i % 2], "row %d: %llu hits, not %llu", i, hits[i], hits[i % 2]);
        CHECK(n == 6 && hits[0] > 0 && hits[1] > 0);
        free(text);
    }
    args[10] = "61";
    CHECK(cli_status(20, args) == 1);
}

/* bench --gpu over two scenes: the second scene's structures are uploaded after the first's
 * were freed (cli_gpu_unload), and each scene's three rows trace the same hits. */
static void check_bench_two_scenes(void)
{
    const char *args[] = {"dacvox", "bench", "gen:menger:2", "gen:sphere:12", "--size", "16x16", "--frames", "1",
                          "--warmup", "0", "--paths", "orbit", "--rays", "primary", "--cpu", "none",
                          "--json", NULL, "--gpu"};
    char *text = bench_json(19, args, 17, "bench_two_scenes.json");
    if (text) {
        unsigned long long hits[6];
        int n, i;
        CHECK_MSG(count(text, "\"device\": \"gpu\"") == 6, "%.400s", text);
        n = json_hits(text, hits, 6);
        CHECK(n == 6);
        /* rows: menger ours, svdag32, thesis, then the sphere's */
        for (i = 0; i < n; i++) CHECK_MSG(hits[i] == hits[i / 3 * 3], "row %d: %llu hits, not %llu", i, hits[i], hits[i / 3 * 3]);
        CHECK(n == 6 && hits[0] > 0 && hits[3] > 0 && hits[0] != hits[3]);
        free(text);
    }
}

/* Value of the number after the first `key` at or after p (0 when absent); *p moves past it. */
static double json_number(const char **p, const char *key)
{
    const char *q = strstr(*p, key);
    if (!q) return 0.0;
    *p = q + strlen(key);
    return strtod(*p, NULL);
}

/* Where the first row of this structure starts (text itself when there is none). */
static const char *json_row(const char *text, const char *structure)
{
    char key[64];
    const char *p;
    snprintf(key, sizeof key, "\"structure\": \"%s\"", structure);
    p = strstr(text, key);
    return p ? p : text;
}

/* bench --gpu --variant: a fourth row per path, our blob in a shader with the variant's switches
 * only (a 1-step cap: every ray misses there, while ours, with --define's generous cap, hits),
 * traced in turns; ours' row carries ours / variant; the JSON records both switch sets. The
 * variant's hits are not ours, so bench writes its outputs and fails (status 1). */
static void check_bench_variant(void)
{
    const char *args[] = {"dacvox", "bench", "gen:menger:2", "--size", "16x16", "--frames", "2", "--warmup", "1",
                          "--warmup-seconds", "0", "--paths", "orbit", "--rays", "primary", "--cpu", "none",
                          "--no-baseline", "--define", "DACVOX_MAX_STEPS=100000u", "--variant", "DACVOX_BOUNDS_CHECK",
                          "--variant", "DACVOX_MAX_STEPS=1u", "--json", NULL, "--gpu"};
    char *text = bench_json_rc(27, args, 25, "bench_variant.json", 1);
    if (text) {
        const char *p;
        double ours_hits, ours_mrays, ours_ratio, var_hits, var_mrays;
        CHECK(strstr(text, "\"gpu_defines\": [\"DACVOX_MAX_STEPS 100000u\"]") != NULL);
        CHECK(strstr(text, "\"gpu_variant\": [\"DACVOX_BOUNDS_CHECK 1\", \"DACVOX_MAX_STEPS 1u\"]") != NULL);
        CHECK_MSG(count(text, "\"structure\": \"ours\"") == 1 && count(text, "\"structure\": \"variant\"") == 1,
                  "%.300s", text);
        p = json_row(text, "ours");
        ours_hits = json_number(&p, "\"hits\": ");
        ours_mrays = json_number(&p, "\"mrays_per_s\": ");
        ours_ratio = json_number(&p, "\"ratio_ours_variant\": ");
        p = json_row(text, "variant");
        var_hits = json_number(&p, "\"hits\": ");
        var_mrays = json_number(&p, "\"mrays_per_s\": ");
        printf("bench --variant: ours %g hits, %g Mrays/s; variant (1-step cap) %g hits, %g Mrays/s; ours/var %g\n",
               ours_hits, ours_mrays, var_hits, var_mrays, ours_ratio);
        CHECK(ours_hits > 0 && var_hits == 0);
        /* the JSON prints M rays/s to 0.001: allow for that rounding in both (tiny, slow frames
         * under the sanitizers print 0.027 and the like) */
        CHECK_MSG(var_mrays > 0 && fabs(ours_ratio - ours_mrays / var_mrays) <=
                                       0.01 * ours_ratio + 0.0005 * (1.0 + ours_ratio) / var_mrays + 1e-3,
                  "ours/var %g against %g / %g", ours_ratio, ours_mrays, var_mrays);
        free(text);
    }
}

/* Work groups of other shapes: cli_parse_group's limits; cli_gpu_set_group with shapes that do
 * not divide the image (the CPU's images), refused shapes, a frame after it before the next upload
 * (an error: the shaders are compiled again at the upload); render --group gives the default's
 * PNG; bench records the shape in its JSON. */
static void check_group(void)
{
    static const char *const good[] = {"8x4", "1x1", "1024x1", "32x32", "5x3"};
    static const char *const bad[] = {"0x4", "33x32", "8", "4x1025", "x4", "8x4x2", ""};
    static const uint32_t shapes[3][2] = {{5, 3}, {16, 16}, {1, 32}};
    uint32_t g[2];
    size_t i;
    cli_gpu *gpu = NULL;
    cli_scene s;
    cli_scene_request req;
    cli_ctx ctx = quiet();
    dacvox_error e;
    for (i = 0; i < sizeof good / sizeof good[0]; i++) CHECK_MSG(cli_parse_group(good[i], g) == 1, "%s", good[i]);
    CHECK(cli_parse_group("5x3", g) && g[0] == 5 && g[1] == 3);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) CHECK_MSG(cli_parse_group(bad[i], g) == 0, "%s", bad[i]);
    memset(&req, 0, sizeof req);
    req.want_svdag32 = 1;
    if (cli_scene_load(&ctx, "gen:menger:3", &req, &s)) {
        CHECK_MSG(0, "cannot load gen:menger:3");
        return;
    }
    if (cli_gpu_open(&gpu, NULL, 0, &e) == DACVOX_OK) {
        dacvox_camera cam;
        static uint8_t rgba[W * H * 4];
        for (i = 0; i < 3; i++) {
            CHECK_STATUS(cli_gpu_set_group(gpu, shapes[i][0], shapes[i][1], NULL), DACVOX_OK);
            compare(gpu, &s, i == 2 ? CLI_SVDAG32 : CLI_OURS, 20.0 + 60.0 * (double)i, (int)(i & 1));
        }
        CHECK_STATUS(cli_gpu_set_group(gpu, 33, 32, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
        CHECK_STATUS(cli_gpu_set_group(gpu, 0, 4, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
        view(&s, 10.0, &cam);
        CHECK_STATUS(cli_gpu_set_group(gpu, 8, 8, NULL), DACVOX_OK);
        CHECK_STATUS(cli_gpu_frame(gpu, &cam, NULL, NULL, rgba, NULL, NULL), DACVOX_ERROR_INVALID_ARGUMENT);
        compare(gpu, &s, CLI_SVDAG32, 10.0, 0); /* uploaded again: compiled for 8 x 8 */
        cli_gpu_close(gpu);
    } else {
        CHECK_MSG(0, "cli_gpu_open: %s", e.message);
    }
    cli_scene_free(&s);
    {
        char a[512], b[512];
        const char *render[] = {"dacvox", "render", "gen:menger:3", "-o", NULL, "--size", "61x47", "--gpu", "--shadows",
                                "--group", "3x7"};
        size_t na = 0, nb = 0;
        uint8_t *pa, *pb;
        snprintf(a, sizeof a, "%s", tu_tmp_path("group_default.png"));
        snprintf(b, sizeof b, "%s", tu_tmp_path("group_3x7.png"));
        render[4] = a;
        CHECK(cli_status(9, render) == 0);
        render[4] = b;
        CHECK(cli_status(11, render) == 0);
        pa = tu_read_file(a, &na);
        pb = tu_read_file(b, &nb);
        CHECK(pa && pb && na == nb && na > 0 && memcmp(pa, pb, na) == 0);
        free(pa);
        free(pb);
        /* refused before anything is written */
        snprintf(b, sizeof b, "%s", tu_tmp_path("group_refused.png"));
        remove(b);
        render[10] = "3x1000";
        CHECK(cli_status(11, render) != 0);
        pb = tu_read_file(b, &nb);
        CHECK(pb == NULL);
        free(pb);
    }
    {
        const char *args[] = {"dacvox", "bench", "gen:menger:2", "--size", "16x16", "--frames", "1", "--warmup", "0",
                              "--paths", "orbit", "--rays", "primary", "--cpu", "none", "--json", NULL, "--gpu",
                              "--group", "4x8"};
        char *text = bench_json(18, args, 16, "bench_group_default.json");
        if (text) {
            CHECK_MSG(strstr(text, "\"gpu_group\": [8, 4]") != NULL, "%.300s", text);
            free(text);
        }
        text = bench_json(20, args, 16, "bench_group.json");
        if (text) {
            CHECK_MSG(strstr(text, "\"gpu_group\": [4, 8]") != NULL, "%.300s", text);
            free(text);
        }
    }
    printf("work groups of 5x3, 16x16 and 1x32 pixels: the CPU's images; render --group 3x7: the default's PNG\n");
}

/* bench --variant-generic: the variant is our blob's generic shader (no --variant needed), beside
 * the specialised one (or the generic one too with --generic): the same hits, flags in the JSON. */
static void check_bench_variant_generic(void)
{
    const char *args[] = {"dacvox", "bench", "gen:sphere:64", "--size", "16x16", "--frames", "2", "--warmup", "1",
                          "--warmup-seconds", "0", "--paths", "orbit", "--rays", "primary", "--cpu", "none",
                          "--no-baseline", "--variant-generic", "--json", NULL, "--gpu", "--generic"};
    int generic;
    for (generic = 0; generic < 2; generic++) {
        char *text = bench_json(22 + generic, args, 20, generic ? "bench_generic.json" : "bench_variant_generic.json");
        const char *p;
        double ours_hits, var_hits;
        if (!text) continue;
        CHECK_MSG(strstr(text, generic ? "\"gpu_generic\": true, \"gpu_variant_generic\": true"
                                       : "\"gpu_generic\": false, \"gpu_variant_generic\": true") != NULL,
                  "%.300s", text);
        CHECK(count(text, "\"structure\": \"ours\"") == 1 && count(text, "\"structure\": \"variant\"") == 1);
        p = json_row(text, "ours");
        ours_hits = json_number(&p, "\"hits\": ");
        p = json_row(text, "variant");
        var_hits = json_number(&p, "\"hits\": ");
        printf("bench --variant-generic%s: ours %g hits, variant %g\n", generic ? " --generic" : "", ours_hits, var_hits);
        CHECK(ours_hits > 0 && var_hits == ours_hits);
        free(text);
    }
}
#endif

int main(void)
{
#if defined(DACVOX_CLI_GPU)
    cli_gpu *gpu = NULL;
    dacvox_error e;
    const char *corpus = tu_corpus_dir();
    check_add_define();
    if (cli_gpu_open(&gpu, NULL, 0, &e) != DACVOX_OK) return tu_skip("test_cli_render_gpu", e.message);
    printf("GPU: %s\n", cli_gpu_renderer(gpu));
    compare_scene(gpu, "gen:menger:3");
    compare_scene(gpu, "gen:terrain:64:5");
    compare_scene(gpu, "gen:shell:40");
    if (corpus) {
        static const char *const models[] = {"thesis/castle.vox", "thesis/chr_knight.vox", "thesis/monu3.vox"};
        size_t i;
        for (i = 0; i < sizeof models / sizeof models[0]; i++) {
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", corpus, models[i]);
            compare_scene(gpu, path);
        }
    }
    cli_gpu_close(gpu);
    check_select();
    check_specialization();
    check_defines();
    check_bench_defines();
    check_bench_turns();
    check_bench_two_scenes();
    check_bench_variant();
    check_bench_variant_generic();
    check_group();
    return tu_finish("test_cli_render_gpu");
#else
    return tu_skip("test_cli_render_gpu", "the CLI was built without tools/gpu");
#endif
}
