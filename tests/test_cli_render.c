/* CLI trace and render: hand-computed rays of a single voxel and of a 2x2x2 cube (t, cell,
 * colour and normal worked out on paper; our blob and --baseline thesis), bad input lines with their line numbers, PNGs read
 * back with libpng (size, pixels of the model in view), and atomic output (no file on failure). */
#include "harness.h"

#include "cli.h"
#include "cli_render.h"

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_OUT 65536

static char out_text[MAX_OUT], err_text[4096];
static char input_path[512];

/* tu_tmp_path's buffer is overwritten by every call: keep a copy per path. */
typedef struct tmp_name {
    char p[512];
} tmp_name;
static tmp_name tmp(const char *name)
{
    tmp_name b;
    snprintf(b.p, sizeof b.p, "%s", tu_tmp_path(name));
    return b;
}

/* Runs the CLI with stdin read from `input` (NULL: empty); captures stdout and stderr. */
static int run_cli(const char *input, int argc, const char **argv)
{
    FILE *out = tmpfile(), *err = tmpfile();
    size_t n;
    int rc;
    CHECK(tu_write_file(input_path, input ? input : "", input ? strlen(input) : 0));
    CHECK(freopen(input_path, "r", stdin) != NULL);
    rc = dacvox_cli_run(argc, (char **)argv, out, err);
    rewind(out);
    n = fread(out_text, 1, MAX_OUT - 1, out);
    out_text[n] = '\0';
    rewind(err);
    n = fread(err_text, 1, sizeof err_text - 1, err);
    err_text[n] = '\0';
    fclose(out);
    fclose(err);
    return rc;
}

static void write_blob(const char *path, const dacvox_voxel *v, size_t n)
{
    uint32_t *words = NULL;
    size_t nw = 0;
    CHECK_STATUS(dacvox_blob_from_voxels(v, n, NULL, NULL, NULL, &words, &nw, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_write_file(path, words, nw, NULL), DACVOX_OK);
    dacvox_free(NULL, words);
}

static dacvox_voxel vox(int32_t x, int32_t y, int32_t z, uint8_t c)
{
    dacvox_voxel v;
    memset(&v, 0, sizeof v);
    v.x = x;
    v.y = y;
    v.z = z;
    v.c = c;
    return v;
}

/* Parses one output line into its fields; returns the count read. */
static int parse_hit(const char *line, double *t, int cell[3], unsigned *c, int n[3])
{
    int hit = -1;
    int k = sscanf(line, "%d %lf %d %d %d %u %d %d %d", &hit, t, &cell[0], &cell[1], &cell[2], c, &n[0], &n[1], &n[2]);
    return hit == 0 ? 1 : k;
}

typedef struct ray_case {
    const char *ray;
    int hit;
    double t;
    int cell[3];
    unsigned c;
    int n[3];
} ray_case;

/* baseline: NULL for our blob, else the --baseline name (a colour baseline: same answers). */
static void check_rays(const char *file, const char *baseline, const ray_case *cases, int count)
{
    char input[4096] = "";
    const char *argv[5];
    const char *line;
    int i, rc;
    for (i = 0; i < count; i++) {
        strcat(input, cases[i].ray);
        strcat(input, "\n");
    }
    argv[0] = "dacvox";
    argv[1] = "trace";
    argv[2] = file;
    argv[3] = "--baseline";
    argv[4] = baseline;
    rc = run_cli(input, baseline ? 5 : 3, argv);
    CHECK_MSG(rc == 0, "trace %s failed: %s", baseline ? baseline : "", err_text);
    line = out_text;
    for (i = 0; i < count; i++) {
        double t = -1;
        int cell[3] = {0, 0, 0}, n[3] = {9, 9, 9}, k;
        unsigned c = 0;
        const char *nl = strchr(line, '\n');
        CHECK_MSG(nl != NULL, "missing output line %d", i + 1);
        if (!nl) return;
        k = parse_hit(line, &t, cell, &c, n);
        if (!cases[i].hit) {
            CHECK_MSG(k == 1 && line[0] == '0' && line[1] == '\n', "ray '%s': expected a miss, got '%.*s'",
                      cases[i].ray, (int)(nl - line), line);
        } else {
            CHECK_MSG(k == 9 && fabs(t - cases[i].t) <= 1e-5 * (1 + cases[i].t) && cell[0] == cases[i].cell[0] &&
                          cell[1] == cases[i].cell[1] && cell[2] == cases[i].cell[2] && c == cases[i].c &&
                          n[0] == cases[i].n[0] && n[1] == cases[i].n[1] && n[2] == cases[i].n[2],
                      "ray '%s': got '%.*s'", cases[i].ray, (int)(nl - line), line);
        }
        line = nl + 1;
    }
    CHECK_MSG(*line == '\0', "extra output: %s", line);
}

static void test_trace_single_voxel(void)
{
    /* The unit cube [2,3) x [3,4) x [4,5), colour 7. */
    const ray_case cases[] = {
        {"0.5 3.5 4.5 1 0 0", 1, 1.5, {2, 3, 4}, 7, {-1, 0, 0}},      /* reaches x = 2 after 1.5 */
        {"2.5 3.5 10 0 0 -1", 1, 5.0, {2, 3, 4}, 7, {0, 0, 1}},       /* down onto the top face z = 5 */
        {"2.5 3.5 10 0 0 -2", 1, 2.5, {2, 3, 4}, 7, {0, 0, 1}},       /* t in units of d */
        {"2.25 -1 4.75 0 1 0", 1, 4.0, {2, 3, 4}, 7, {0, -1, 0}},     /* y = 3 from y = -1 */
        {"6 3.5 4.5 -2 0 0", 1, 1.5, {2, 3, 4}, 7, {1, 0, 0}},        /* x = 3 from x = 6 at speed 2 */
        {"0.5 3.5 4.5 -1 0 0", 0, 0, {0, 0, 0}, 0, {0, 0, 0}},        /* away from it */
        {"0.5 0.5 0.5 1 0 0", 0, 0, {0, 0, 0}, 0, {0, 0, 0}},         /* beside it */
        {"-1.5 1.5 4.5 1 0.5 0", 1, 3.5, {2, 3, 4}, 7, {-1, 0, 0}},   /* at t = 3.5: (2, 3.25, 4.5) */
        {"2.5 3.5 4.5 1 1 1", 1, 0.0, {2, 3, 4}, 7, {0, 0, 0}},       /* starts inside: t = 0 */
    };
    tmp_name path_buf = tmp("one.dacvox");
    const char *path = path_buf.p;
    dacvox_voxel v = vox(2, 3, 4, 7);
    write_blob(path, &v, 1);
    check_rays(path, NULL, cases, (int)(sizeof cases / sizeof cases[0]));
    check_rays(path, "thesis", cases, (int)(sizeof cases / sizeof cases[0]));
}

static void test_trace_cube(void)
{
    /* [0,2)^3, cell (x, y, z) has colour 1 + x + 2y + 4z. */
    const ray_case cases[] = {
        {"-1 0.5 1.5 1 0 0", 1, 1.0, {0, 0, 1}, 5, {-1, 0, 0}},
        {"1.5 5 0.5 0 -1 0", 1, 3.0, {1, 1, 0}, 4, {0, 1, 0}},
        {"3 0.5 0.5 -1 0 0", 1, 1.0, {1, 0, 0}, 2, {1, 0, 0}},
        {"1.5 1.5 -4 0 0 0.5", 1, 8.0, {1, 1, 0}, 4, {0, 0, -1}},
        {"-1 -0.5 -0.75 1 1 1", 1, 1.0, {0, 0, 0}, 1, {-1, 0, 0}},    /* x is the last slab entered */
        {"0.5 3 1.5 0 -1 0", 1, 1.0, {0, 1, 1}, 7, {0, 1, 0}},
        {"0.5 0.5 0.5 0 0 1", 1, 0.0, {0, 0, 0}, 1, {0, 0, 0}},
        {"1.5 1.5 1.5 -1 0 0", 1, 0.0, {1, 1, 1}, 8, {0, 0, 0}},
        {"-1 2.5 0.5 1 0 0", 0, 0, {0, 0, 0}, 0, {0, 0, 0}},          /* passes beside, y = 2.5 */
        {"5 5 5 1 1 1", 0, 0, {0, 0, 0}, 0, {0, 0, 0}},
    };
    tmp_name path_buf = tmp("cube.dacvox");
    const char *path = path_buf.p;
    dacvox_voxel v[8];
    int i;
    for (i = 0; i < 8; i++) v[i] = vox(i & 1, (i >> 1) & 1, i >> 2, (uint8_t)(1 + i));
    write_blob(path, v, 8);
    check_rays(path, NULL, cases, (int)(sizeof cases / sizeof cases[0]));
    check_rays(path, "thesis", cases, (int)(sizeof cases / sizeof cases[0]));
}

static void test_trace_bad_lines(void)
{
    static const struct {
        const char *input;
        const char *line;
        int good_lines;
    } bad[] = {
        {"0.5 3.5 4.5 1 0 0\n1 2 3 4 5\n", "line 2", 1},
        {"a b c d e f\n", "line 1", 0},
        {"0 0 0 1 0 0\n0 0 0 1 0 0\n1 2 3 0 0 0\n", "line 3", 2},
        {"1 2 3 4 5 6 7\n", "line 1", 0},
        {"1 2 3 4 5 6x\n", "line 1", 0},
        {"\n", "line 1", 0},
        {"1 2 3 nan 0 1\n", "line 1", 0},
        {"1 2 3 1e39 0 1\n", "line 1", 0},
    };
    tmp_name path_buf = tmp("one.dacvox");
    const char *path = path_buf.p;
    const char *argv[3] = {"dacvox", "trace", NULL};
    size_t i;
    argv[2] = path;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = run_cli(bad[i].input, 3, argv), lines = 0;
        const char *p;
        CHECK_MSG(rc == 1, "input %zu: rc %d", i, rc);
        CHECK_MSG(strstr(err_text, bad[i].line) != NULL, "input %zu: '%s' lacks '%s'", i, err_text, bad[i].line);
        CHECK(strchr(err_text, '\n') == err_text + strlen(err_text) - 1); /* one line */
        for (p = out_text; *p; p++) lines += *p == '\n';
        CHECK_MSG(lines == bad[i].good_lines, "input %zu: %d lines before the bad one", i, lines);
    }
    /* Usage errors. */
    {
        uint32_t w = 0, h = 0;
        CHECK(cli_parse_size("16384x16384", &w, &h) && w == 16384 && h == 16384);
        CHECK(cli_parse_size("65536x4096", &w, &h) && w == 65536 && h == 4096);
        CHECK(!cli_parse_size("65536x4097", &w, &h) && !cli_parse_size("16385x16384", &w, &h));
        CHECK(!cli_parse_size("0x5", &w, &h) && !cli_parse_size("5x65537", &w, &h) && !cli_parse_size("5x", &w, &h));
    }
    {
        const char *a1[2] = {"dacvox", "trace"};
        const char *a2[4] = {"dacvox", "trace", NULL, "--bogus"};
        const char *a3[3] = {"dacvox", "trace", NULL};
        a2[2] = path;
        tmp_name missing = tmp("does-not-exist.dacvox");
        a3[2] = missing.p;
        CHECK(run_cli("", 2, a1) == 1);
        CHECK(run_cli("", 4, a2) == 1 && strstr(err_text, "--bogus"));
        CHECK(run_cli("", 3, a3) == 1 && strstr(err_text, "does-not-exist"));
    }
}

/* Reads a PNG back with libpng as 8-bit RGB. */
static unsigned char *read_png(const char *path, uint32_t *w, uint32_t *h)
{
    png_image img;
    unsigned char *buf;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path)) return NULL;
    img.format = PNG_FORMAT_RGB;
    buf = (unsigned char *)malloc(PNG_IMAGE_SIZE(img));
    if (!buf || !png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        free(buf);
        png_image_free(&img);
        return NULL;
    }
    *w = img.width;
    *h = img.height;
    return buf;
}

static FILE *exists(const char *path) { return fopen(path, "rb"); }

static void test_render_png(void)
{
    tmp_name scene_buf = tmp("render_scene.dacvox");
    const char *scene = scene_buf.p;
    char png_path[512];
    dacvox_voxel v[64];
    uint32_t w = 0, h = 0, i, n = 0, differ = 0;
    unsigned char *px;
    const char *argv[8];
    int rc;
    for (i = 0; i < 64; i++) v[i] = vox((int32_t)(i & 3) - 10, (int32_t)((i >> 2) & 3) + 5, (int32_t)(i >> 4), 40);
    write_blob(scene, v, 64);
    snprintf(png_path, sizeof png_path, "%s", tmp("render.png").p);
    remove(png_path);
    argv[0] = "dacvox"; argv[1] = "render"; argv[2] = scene; argv[3] = "-o"; argv[4] = png_path;
    argv[5] = "--size"; argv[6] = "64x40";
    rc = run_cli(NULL, 7, argv);
    CHECK_MSG(rc == 0, "render: %s", err_text);
    px = read_png(png_path, &w, &h);
    CHECK(px != NULL);
    if (px) {
        CHECK(w == 64 && h == 40);
        /* The default orbit puts the 4^3 block in the middle; the corners see the background. */
        for (i = 0; i < w * h; i++) {
            n += px[3 * i] != px[0] || px[3 * i + 1] != px[1] || px[3 * i + 2] != px[2];
        }
        CHECK_MSG(n > 100 && n < w * h / 2, "%u pixels differ from the corner", n);
        {
            uint32_t c = 3 * (20 * 64 + 32);
            CHECK(px[c] != px[0] || px[c + 1] != px[1] || px[c + 2] != px[2]);
        }
        free(px);
    }
    /* Shadows and an explicit camera looking away from the model: all background. */
    {
        const char *a[14] = {"dacvox", "render", NULL, "-o", NULL, "--size", "16x16", "--eye", "-8,7,100",
                             "--target", "-8,7,200", "--up", "0,1,0", "--shadows"};
        a[2] = scene;
        a[4] = png_path;
        rc = run_cli(NULL, 14, a);
        CHECK_MSG(rc == 0, "render: %s", err_text);
        px = read_png(png_path, &w, &h);
        CHECK(px && w == 16 && h == 16);
        for (i = 1; px && i < w * h; i++) differ += memcmp(px, px + 3 * i, 3) != 0;
        CHECK(differ == 0);
        free(px);
    }
    /* Threads do not change the picture. */
    {
        const char *a[9] = {"dacvox", "render", NULL, "-o", NULL, "--size", "50x30", "--threads", "1"};
        unsigned char *one, *many;
        char p2[512];
        a[2] = scene;
        a[4] = png_path;
        CHECK(run_cli(NULL, 9, a) == 0);
        one = read_png(png_path, &w, &h);
        snprintf(p2, sizeof p2, "%s", tmp("render3.png").p);
        a[4] = p2;
        a[8] = "3";
        CHECK(run_cli(NULL, 9, a) == 0);
        many = read_png(p2, &w, &h);
        CHECK(one && many && memcmp(one, many, 50 * 30 * 3) == 0);
        free(one);
        free(many);
    }
    /* --define: only with --gpu, and only NAME or NAME=VALUE (checked before any work) */
    {
        static const char *const specs[3] = {"DACVOX_BOUNDS_CHECK", "A;B", "1X=2"};
        static const char *const why[3] = {"--define needs --gpu", "--define takes NAME", "--define takes NAME"};
        const char *a[8] = {"dacvox", "render", NULL, "-o", NULL, "--define", NULL, "--gpu"};
        int k;
        a[2] = scene;
        a[4] = png_path;
        for (k = 0; k < 3; k++) {
            a[6] = specs[k];
            CHECK(run_cli(NULL, k == 0 ? 7 : 8, a) == 1);
            CHECK_MSG(strstr(err_text, why[k]) != NULL, "render --define %s: %s", specs[k], err_text);
        }
    }
}

static void test_render_atomic(void)
{
    tmp_name scene_buf = tmp("render_scene.dacvox");
    const char *scene = scene_buf.p;
    char png_path[512];
    const char *argv[9];
    FILE *f;
    snprintf(png_path, sizeof png_path, "%s", tmp("no-such-dir/render.png").p);
    argv[0] = "dacvox"; argv[1] = "render"; argv[2] = scene; argv[3] = "-o"; argv[4] = png_path;
    argv[5] = "--size"; argv[6] = "8x8";
    CHECK(run_cli(NULL, 7, argv) == 1);
    CHECK(strchr(err_text, '\n') == err_text + strlen(err_text) - 1);
    f = exists(png_path);
    CHECK(f == NULL);
    if (f) fclose(f);
    /* A bad camera fails before anything is written; an existing file stays as it was. */
    snprintf(png_path, sizeof png_path, "%s", tmp("keep.png").p);
    CHECK(tu_write_file(png_path, "old", 3));
    argv[4] = png_path;
    argv[5] = "--eye"; argv[6] = "1,2,3"; argv[7] = "--target"; argv[8] = "1,2,3";
    CHECK(run_cli(NULL, 9, argv) == 1);
    CHECK(strstr(err_text, "camera") != NULL);
    {
        size_t n = 0;
        char *old = (char *)tu_read_file(png_path, &n);
        CHECK(old && n == 3 && !memcmp(old, "old", 3));
        free(old);
    }
    /* A missing scene: no file. */
    {
        const char *a[5] = {"dacvox", "render", NULL, "-o", NULL};
        char p[512];
        snprintf(p, sizeof p, "%s", tmp("never.png").p);
        remove(p);
        tmp_name missing = tmp("missing.vox");
        a[2] = missing.p;
        a[4] = p;
        CHECK(run_cli(NULL, 5, a) == 1);
        f = exists(p);
        CHECK(f == NULL);
        if (f) fclose(f);
    }
    /* Usage errors. */
    {
        uint32_t w = 0, h = 0;
        CHECK(cli_parse_size("16384x16384", &w, &h) && w == 16384 && h == 16384);
        CHECK(cli_parse_size("65536x4096", &w, &h) && w == 65536 && h == 4096);
        CHECK(!cli_parse_size("65536x4097", &w, &h) && !cli_parse_size("16385x16384", &w, &h));
        CHECK(!cli_parse_size("0x5", &w, &h) && !cli_parse_size("5x65537", &w, &h) && !cli_parse_size("5x", &w, &h));
    }
    {
        const char *a[7] = {"dacvox", "render", NULL, "--size", "0x5", "-o", "x.png"};
        a[2] = scene;
        CHECK(run_cli(NULL, 7, a) == 1 && strstr(err_text, "--size"));
        a[4] = "65536x65536"; /* each side allowed, the total not */
        CHECK(run_cli(NULL, 7, a) == 1 && strstr(err_text, "pixels"));
        a[4] = "16385x16384";
        CHECK(run_cli(NULL, 7, a) == 1 && strstr(err_text, "pixels"));
        a[3] = "--orbit";
        a[4] = "abc";
        CHECK(run_cli(NULL, 7, a) == 1 && strstr(err_text, "--orbit"));
        CHECK(run_cli(NULL, 3, a) == 1 && strstr(err_text, "-o"));
    }
}

int main(void)
{
    snprintf(input_path, sizeof input_path, "%s", tu_tmp_path("trace_input.txt"));
    test_trace_single_voxel();
    test_trace_cube();
    test_trace_bad_lines();
    test_render_png();
    test_render_atomic();
    return tu_finish("test_cli_render");
}
