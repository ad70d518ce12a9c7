/* CLI bench on a small generated scene, CPU only: the CSV keeps its columns (new ones appended),
 * has a row per structure (ours, SVDAG32, the thesis DAC) with the same hits (same cells, same
 * cameras), and ours' rows carry both ratios, equal to the quotients of the Mrays/s columns; the
 * JSON has the same rows; with two thread counts, paths and ray kinds the structures take turns
 * (same rays and hits per device, path and ray kind; warm-up not counted); --no-baseline leaves
 * ours alone; --warmup-seconds out of range and --variant without --gpu are refused; a blob of
 * more cells than a decode may hold (2^25) gets its baselines from its cubes, the same as the
 * generated scene's, and a blob's one-colour cubes (FULL bricks) keep their colour in them. */
#include "harness.h"

#include "cli_capture.h"
#include "cli_render.h"
#include "traverse.h"

#include <stdlib.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define CSV_HEADER                                                                                                  \
    "scene,structure,device,path,rays,width,height,frames,traced_rays,primary_rays,hits,seconds,ms_per_frame,"      \
    "mrays_per_s,hit_percent,ratio_ours_svdag32,clock,gpu_wall_ms_per_frame,ratio_ours_thesis,ratio_ours_variant\n"

typedef struct row {
    char structure[64], device[64], path[64], rays[64];
    unsigned long long traced, primary, hits;
    double mrays, ratio_sv, ratio_th, ratio_var;
} row;

/* Fields 2-5 (structure, device, path, rays), 9-11 (traced and primary rays, hits), 14
 * (Mrays/s), 16, 19 and 20 (ratios) of one CSV line. */
static int parse_row(const char *line, row *r)
{
    char field[21][64];
    int n = 0, k = 0;
    const char *p;
    memset(field, 0, sizeof field);
    for (p = line; *p && *p != '\n' && n < 21; p++) {
        if (*p == ',') {
            field[n++][k] = '\0';
            k = 0;
        } else if (k < 63) {
            field[n][k++] = *p;
        }
    }
    if (n != 19) return 0;
    snprintf(r->structure, sizeof r->structure, "%s", field[1]);
    snprintf(r->device, sizeof r->device, "%s", field[2]);
    snprintf(r->path, sizeof r->path, "%s", field[3]);
    snprintf(r->rays, sizeof r->rays, "%s", field[4]);
    r->traced = strtoull(field[8], NULL, 10);
    r->primary = strtoull(field[9], NULL, 10);
    r->hits = strtoull(field[10], NULL, 10);
    r->mrays = strtod(field[13], NULL);
    r->ratio_sv = strtod(field[15], NULL);
    r->ratio_th = strtod(field[18], NULL);
    r->ratio_var = strtod(field[19], NULL);
    return 1;
}

/* Rows of a CSV file (its header checked), at most max. */
static int read_rows(const char *csv, row *rows, int max)
{
    size_t size;
    int n = 0;
    char *text = (char *)tu_read_file(csv, &size);
    const char *line;
    CHECK(text != NULL);
    if (!text) return 0;
    text[size] = '\0'; /* tu_read_file leaves room for it */
    line = strchr(text, '\n');
    CHECK_MSG(strncmp(text, CSV_HEADER, strlen(CSV_HEADER)) == 0, "CSV header: %.*s", (int)(line ? line - text : 0),
              text);
    for (; line && line[1] && n < max; line = strchr(line + 1, '\n')) {
        CHECK_MSG(parse_row(line + 1, &rows[n]), "CSV row: %s", line + 1);
        n++;
    }
    free(text);
    return n;
}

static void bench(int baseline)
{
    char csv[512], json[512], *out = NULL, *err = NULL, *text;
    const char *args[20] = {"bench", "gen:menger:2", "--size", "48x32", "--frames", "2", "--warmup", "0",
                            "--paths", "orbit", "--rays", "primary", "--cpu", "1", "--csv", NULL, "--json", NULL,
                            NULL, NULL};
    size_t size;
    row rows[8];
    int n = 0, rc, i, ours = -1, sv = -1, th = -1;
    snprintf(csv, sizeof csv, "%s", tu_tmp_path(baseline ? "bench.csv" : "bench_ours.csv"));
    snprintf(json, sizeof json, "%s", tu_tmp_path(baseline ? "bench.json" : "bench_ours.json"));
    args[15] = csv;
    args[17] = json;
    if (!baseline) args[18] = "--no-baseline";
    rc = run(&out, &err, args);
    CHECK_MSG(rc == 0, "bench failed: %s", err);
    n = read_rows(csv, rows, 8);
    for (i = 0; i < n; i++) {
        if (!strcmp(rows[i].structure, "ours")) ours = i;
        if (!strcmp(rows[i].structure, "svdag32")) sv = i;
        if (!strcmp(rows[i].structure, "thesis")) th = i;
    }
    CHECK_MSG(n == (baseline ? 3 : 1) && ours >= 0, "%d CSV rows", n);
    if (baseline && ours >= 0 && sv >= 0 && th >= 0) {
        CHECK(rows[ours].hits > 0 && rows[sv].hits == rows[ours].hits && rows[th].hits == rows[ours].hits);
        CHECK(fabs(rows[ours].ratio_sv - rows[ours].mrays / rows[sv].mrays) <= 0.01 * rows[ours].ratio_sv + 1e-3);
        CHECK(fabs(rows[ours].ratio_th - rows[ours].mrays / rows[th].mrays) <= 0.01 * rows[ours].ratio_th + 1e-3);
        CHECK(rows[sv].ratio_sv == 0.0 && rows[sv].ratio_th == 0.0 && rows[th].ratio_th == 0.0);
        CHECK(rows[ours].ratio_var == 0.0); /* no --variant */
        CHECK(strstr(out, "ours/th") != NULL);
    } else if (ours >= 0) {
        CHECK(rows[ours].ratio_sv == 0.0 && rows[ours].ratio_th == 0.0);
    }
    text = (char *)tu_read_file(json, &size);
    CHECK(text != NULL);
    if (text) {
        text[size] = '\0';
        CHECK(strstr(text, "\"ratio_ours_thesis\"") != NULL);
        CHECK(strstr(text, "\"gpu_defines\": []") != NULL); /* no --define */
        CHECK((strstr(text, "\"structure\": \"thesis\"") != NULL) == baseline);
        free(text);
    }
    printf("bench %s: %d rows", baseline ? "with baselines" : "--no-baseline", n);
    for (i = 0; i < n; i++) printf(", %s %.1f Mrays/s", rows[i].structure, rows[i].mrays);
    printf("\n");
    free(out);
    free(err);
}

/* Two thread counts, two paths, both ray kinds: the structures take turns frame by frame, so
 * each (device, path, rays) has one row per structure, every row counts its timed frames' rays
 * only (not the warm-up round's), and the structures of one (device, path, rays) traced the same
 * rays with the same hits, as do the two thread counts; the two paths see different hits. */
static void turns(void)
{
    enum { W = 48, H = 32, FRAMES = 2, ROWS = 24 };
    char csv[512], *out = NULL, *err = NULL;
    const char *args[] = {"bench", "gen:menger:2", "--size", "48x32", "--frames", "2", "--warmup", "1", "--paths",
                          "orbit,random", "--rays", "primary,shadow", "--cpu", "1,2", "--csv", NULL, NULL};
    row rows[ROWS + 1];
    int n, i, j, same = 0, differ = 0;
    snprintf(csv, sizeof csv, "%s", tu_tmp_path("bench_turns.csv"));
    args[15] = csv;
    CHECK_MSG(run(&out, &err, args) == 0, "bench failed: %s", err);
    n = read_rows(csv, rows, ROWS + 1);
    CHECK_MSG(n == ROWS, "%d CSV rows, not %d", n, ROWS);
    for (i = 0; i < n; i++) {
        row *r = &rows[i];
        CHECK_MSG(r->primary == (unsigned long long)FRAMES * W * H, "%s %s %s %s: %llu primary rays", r->structure,
                  r->device, r->path, r->rays, r->primary);
        CHECK(!strcmp(r->rays, "shadow") ? r->traced > r->primary : r->traced == r->primary);
        CHECK(r->hits > 0);
        for (j = 0; j < n; j++) {
            const row *q = &rows[j];
            if (j == i || strcmp(q->rays, r->rays)) continue;
            if (!strcmp(q->path, r->path)) {
                CHECK_MSG(q->hits == r->hits && q->traced == r->traced, "%s %s %s %s: %llu hits, %llu rays; %s %s: %llu, %llu",
                          r->structure, r->device, r->path, r->rays, r->hits, r->traced, q->structure, q->device,
                          q->hits, q->traced);
                same += !strcmp(q->device, r->device) && strcmp(q->structure, r->structure);
            } else if (!strcmp(q->device, r->device) && !strcmp(q->structure, r->structure)) {
                differ += q->hits != r->hits;
            }
        }
    }
    CHECK_MSG(same == ROWS * 2, "%d pairs of structures side by side", same); /* each row meets 2 others */
    CHECK_MSG(differ == ROWS, "%d rows whose other path has other hits", differ);
    printf("bench turns: %d rows, 2 thread counts x 2 paths x 2 ray kinds x 3 structures\n", n);
    free(out);
    free(err);
}

/* --warmup-seconds takes 0..60; out of range or not a number is a usage error naming it;
 * --variant needs --gpu. */
static void warmup_seconds(void)
{
    static const char *const bad[] = {"-1", "61", "nan", "x", NULL};
    const char *args[] = {"bench", "gen:menger:2", "--size", "8x8", "--frames", "1", "--paths", "orbit", "--rays",
                          "primary", "--cpu", "1", "--warmup-seconds", NULL, NULL};
    int i;
    for (i = 0; bad[i]; i++) {
        char *out = NULL, *err = NULL;
        args[13] = bad[i];
        CHECK_MSG(run(&out, &err, args) == 1 && strstr(err, "--warmup-seconds") != NULL, "--warmup-seconds %s: %s",
                  bad[i], err);
        free(out);
        free(err);
    }
    {
        char *out = NULL, *err = NULL;
        args[12] = "--variant"; /* a GPU shader: refused without --gpu */
        args[13] = "DACVOX_BOUNDS_CHECK";
        CHECK_MSG(run(&out, &err, args) == 1 && strstr(err, "--variant needs --gpu") != NULL, "%s", err);
        free(out);
        free(err);
        args[12] = "--warmup-seconds";
    }
    {
        char *out = NULL, *err = NULL;
        args[13] = "0"; /* the CPU ignores it; accepted */
        CHECK_MSG(run(&out, &err, args) == 0, "--warmup-seconds 0: %s", err);
        free(out);
        free(err);
    }
}

/* A .dacvox of more cells than dacvox_blob_decode_voxels' default limit (gen:sphere:404, 34.5 M):
 * its baselines are rebuilt from its cubes (dacvox_blob_decode_cube), so bench gives the rows of
 * the generated scene, with the same hits; --no-baseline times the blob alone. */
static void big_blob(void)
{
    char path[512], csv_blob[512], csv_gen[512];
    const char *conv[] = {"convert", "gen:sphere:404", NULL, NULL};
    const char *args[] = {"bench", NULL, "--size", "16x16", "--frames", "1", "--paths", "orbit", "--rays",
                          "primary", "--cpu", "1", "--csv", NULL, NULL, NULL};
    char *out = NULL, *err = NULL;
    row a[4], b[4];
    int na, nb, i;
    snprintf(path, sizeof path, "%s", tu_tmp_path("big.dacvox"));
    snprintf(csv_blob, sizeof csv_blob, "%s", tu_tmp_path("big_blob.csv"));
    snprintf(csv_gen, sizeof csv_gen, "%s", tu_tmp_path("big_gen.csv"));
    conv[2] = path;
    CHECK_MSG(run(&out, &err, conv) == 0, "convert: %s", err);
    free(out);
    free(err);
    args[1] = path;
    args[13] = csv_blob;
    CHECK_MSG(run(&out, &err, args) == 0, "bench of a big blob: %s", err);
    free(out);
    free(err);
    args[1] = "gen:sphere:404";
    args[13] = csv_gen;
    CHECK_MSG(run(&out, &err, args) == 0, "bench gen:sphere:404: %s", err);
    free(out);
    free(err);
    na = read_rows(csv_blob, a, 4);
    nb = read_rows(csv_gen, b, 4);
    CHECK_MSG(na == 3 && nb == 3, "%d rows for the blob, %d for the generated scene", na, nb);
    for (i = 0; i < na && i < nb; i++)
        CHECK_MSG(!strcmp(a[i].structure, b[i].structure) && a[i].hits == b[i].hits && a[i].hits == a[0].hits &&
                      a[i].hits > 0,
                  "row %d: %s %llu hits from the blob, %s %llu from the generated scene", i, a[i].structure,
                  a[i].hits, b[i].structure, b[i].hits);
    args[1] = path;
    args[12] = "--no-baseline";
    args[13] = NULL;
    CHECK_MSG(run(&out, &err, args) == 0 && strstr(out, "ours") != NULL && strstr(out, "svdag32") == NULL, "%s", err);
    free(out);
    free(err);
    remove(path);
    remove(csv_blob);
    remove(csv_gen);
}

/* Two voxels 40000 cells apart: a blob of a few hundred bytes whose box would take 2^41 bricks to
 * rebuild; bench refuses its baselines at once, naming --no-baseline, and times it without. */
static void wide_blob(void)
{
    const dacvox_voxel v[2] = {{0, 0, 0, 1, {0, 0, 0}}, {40000, 40000, 40000, 2, {0, 0, 0}}};
    const char *path = tu_tmp_path("wide.dacvox");
    const char *args[] = {"bench", path, "--size", "8x8", "--frames", "1", "--paths", "orbit", "--rays",
                          "primary", "--cpu", "1", NULL, NULL};
    uint32_t *w = NULL;
    size_t nw = 0;
    char *out = NULL, *err = NULL;
    CHECK_STATUS(dacvox_blob_from_voxels(v, 2, NULL, NULL, NULL, &w, &nw, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_write_file(path, w, nw, NULL), DACVOX_OK);
    dacvox_free(NULL, w);
    CHECK_MSG(run(&out, &err, args) == 1 && strstr(err, "no baseline") && strstr(err, "--no-baseline") &&
                  strstr(err, "bricks"),
              "%s", err);
    free(out);
    free(err);
    args[12] = "--no-baseline";
    CHECK_MSG(run(&out, &err, args) == 0 && strstr(out, "ours") != NULL, "%s", err);
    free(out);
    free(err);
    remove(path);
}

/* A 64^3 cube of colour 5 and a voxel of colour 9 beside it, as a .dacvox file: its baselines
 * are rebuilt brick by brick (32^3), the cube's bricks FULL ones, and every cell of the box must
 * read the same in the thesis DAC (colour) and SVDAG32 (occupancy) as in the blob. */
static void full_bricks(void)
{
    const char *path = tu_tmp_path("full.dacvox");
    const size_t n = 64 * 64 * 64 + 1, cells = 72 * 64 * 64;
    dacvox_voxel *v = (dacvox_voxel *)calloc(n, sizeof *v);
    int32_t *c = (int32_t *)malloc(3 * cells * sizeof *c);
    uint8_t *ours = (uint8_t *)malloc(cells), *thesis = (uint8_t *)malloc(cells), *sv = (uint8_t *)malloc(cells);
    uint32_t *w = NULL;
    size_t nw = 0, i, bad_thesis = 0, bad_sv = 0, fives = 0;
    cli_scene s;
    cli_scene_request req;
    cli_ctx ctx;
    CHECK(v && c && ours && thesis && sv);
    if (!v || !c || !ours || !thesis || !sv) goto done;
    for (i = 0; i + 1 < n; i++) {
        v[i].x = (int32_t)(i & 63);
        v[i].y = (int32_t)((i >> 6) & 63);
        v[i].z = (int32_t)(i >> 12);
        v[i].c = 5;
    }
    v[n - 1].x = 70;
    v[n - 1].y = 3;
    v[n - 1].z = 3;
    v[n - 1].c = 9;
    CHECK_STATUS(dacvox_blob_from_voxels(v, n, NULL, NULL, NULL, &w, &nw, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_write_file(path, w, nw, NULL), DACVOX_OK);
    dacvox_free(NULL, w);
    memset(&req, 0, sizeof req);
    req.want_svdag32 = req.want_thesis = 1;
    ctx.out = stdout;
    ctx.err = stderr;
    if (cli_scene_load(&ctx, path, &req, &s)) {
        CHECK_MSG(0, "cannot load %s", path);
        goto done;
    }
    CHECK(s.have_svdag32 && s.have_thesis);
    for (i = 0; i < cells; i++) { /* x in 0..71, y and z in 0..63 */
        c[3 * i] = (int32_t)(i % 72);
        c[3 * i + 1] = (int32_t)((i / 72) & 63);
        c[3 * i + 2] = (int32_t)(i / (72 * 64));
    }
    CHECK_STATUS(dacvox_trace_lookups(&s.traversal, c, cells, ours, NULL, NULL), DACVOX_OK);
    if (s.have_thesis) CHECK_STATUS(dv_thesis_trace_lookups(&s.thesis, c, cells, thesis, NULL), DACVOX_OK);
    if (s.have_svdag32) CHECK_STATUS(dv_svdag32_trace_lookups(&s.svdag32, c, cells, sv, NULL), DACVOX_OK);
    for (i = 0; i < cells; i++) {
        fives += ours[i] == 5;
        bad_thesis += s.have_thesis && thesis[i] != ours[i];
        bad_sv += s.have_svdag32 && (sv[i] != 0) != (ours[i] != 0);
    }
    CHECK_MSG(fives == n - 1 && ours[3 * 72 * 64 + 3 * 72 + 70] == 9, "the blob holds %lu cells of colour 5",
              (unsigned long)fives);
    CHECK_MSG(bad_thesis == 0 && bad_sv == 0, "%lu cells differ in the thesis DAC, %lu in SVDAG32",
              (unsigned long)bad_thesis, (unsigned long)bad_sv);
    cli_scene_free(&s);
done:
    remove(path);
    free(v);
    free(c);
    free(ours);
    free(thesis);
    free(sv);
}

int main(void)
{
    bench(1);
    bench(0);
    turns();
    warmup_seconds();
    big_blob();
    wide_blob();
    full_bricks();
    return tu_finish("test_cli_bench");
}
