/* convert (.vox or a generated scene -> .dacvox), validate, and info/dump for .dacvox blobs. */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "blob_internal.h"
#include "cli_internal.h"
#include "cli_output.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if !defined(_WIN32)
#  include <unistd.h>
#endif

/* Generated scenes are built from bricks of this side (the builder's memory follows the
 * unique nodes, not the voxels), with progress past this many bricks on a terminal. */
#define CONVERT_BRICK_SIDE 64u
#define PROGRESS_MIN_BRICKS 1000u

int cli_gen_spec_parse(const char *spec, dacvox_generator *gen)
{
    char kind_name[32];
    const char *p, *colon;
    size_t len;
    long long n = -1;
    unsigned long long seed = 0;
    int have_seed = 0;
    dacvox_generator_kind kind;
    if (strncmp(spec, "gen:", 4) != 0) return 0;
    p = spec + 4;
    colon = strchr(p, ':');
    len = colon ? (size_t)(colon - p) : strlen(p);
    if (len == 0 || len >= sizeof kind_name) return 0;
    memcpy(kind_name, p, len);
    kind_name[len] = '\0';
    if (dacvox_generator_kind_from_name(kind_name, &kind) != DACVOX_OK) return 0;
    if (colon) {
        char num[32];
        const char *second = strchr(colon + 1, ':');
        size_t nl = second ? (size_t)(second - colon - 1) : strlen(colon + 1);
        if (nl == 0 || nl >= sizeof num) return 0;
        memcpy(num, colon + 1, nl);
        num[nl] = '\0';
        if (!cli_parse_i64(num, 0, 65536, &n)) return 0;
        if (second) {
            if (!cli_parse_u64(second + 1, &seed)) return 0;
            have_seed = 1;
        }
    }
    dacvox_generator_defaults(gen, kind);
    if (n >= 0) {
        if (kind == DACVOX_GEN_MENGER) {
            if (n > 12) return 0;
            gen->level = (uint32_t)n;
        } else {
            if (n < 1) return 0;
            gen->size = (uint32_t)n;
        }
    }
    if (have_seed) gen->seed = seed;
    return 1;
}

/* ---- convert ---- */

typedef struct progress {
    FILE *f;
    int shown;
    unsigned last_percent;
} progress;

static int show_progress(void *user, uint64_t done, uint64_t total)
{
    progress *p = (progress *)user;
    unsigned percent = total ? (unsigned)(done * 100 / total) : 100;
    if (total < PROGRESS_MIN_BRICKS || (p->shown && percent == p->last_percent && done != total)) return 0;
    fprintf(p->f, "\rconvert: %llu/%llu bricks (%u%%)", (unsigned long long)done, (unsigned long long)total, percent);
    if (done == total) fputc('\n', p->f);
    fflush(p->f);
    p->shown = 1;
    p->last_percent = percent;
    return 0;
}

static int is_terminal(FILE *f)
{
#if !defined(_WIN32)
    return isatty(fileno(f));
#else
    (void)f;
    return 0;
#endif
}

/* The DAG and palette of a generated scene, built brick by brick. */
static dacvox_status build_generated(cli_ctx *ctx, const dacvox_generator *g, dacvox_build_options *bo,
                                     dacvox_rgba palette[256], dacvox_dag **dag, dacvox_error *e)
{
    int32_t lo[3], hi[3];
    progress p;
    dacvox_status s = dacvox_generator_palette(g, palette, e);
    if (s == DACVOX_OK) s = dacvox_generator_bounds(g, lo, hi, e);
    if (s != DACVOX_OK) return s;
    p.f = ctx->err;
    p.shown = 0;
    p.last_percent = 0;
    if (is_terminal(ctx->err)) {
        bo->progress = show_progress;
        bo->progress_user = &p;
    }
    s = dacvox_dag_build_bricks(lo, hi, CONVERT_BRICK_SIDE, dacvox_generate_brick, (void *)g, bo, dag, e);
    if (s != DACVOX_OK && p.shown) fputc('\n', ctx->err);
    return s;
}

static void print_summary(cli_ctx *ctx, const char *out, const uint32_t *w, size_t n)
{
    dacvox_blob_stats st;
    dacvox_error e;
    if (dacvox_blob_get_stats(w, n, &st, &e) != DACVOX_OK) return;
    fprintf(ctx->out, "wrote %s: %llu voxels, %u levels, %llu bytes (%.3f bits/voxel), %s, %u^3 leaves\n", out,
            (unsigned long long)st.voxels, st.levels, (unsigned long long)st.bytes_total, st.bits_per_voxel,
            st.geometry_only ? "geometry-only" : "colour", st.leaf_side);
}

int cli_cmd_convert(cli_ctx *ctx, int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    dacvox_build_options bo;
    dacvox_blob_options o;
    dacvox_generator g;
    dacvox_rgba palette[256];
    dacvox_scene *sc = NULL;
    dacvox_dag *dag = NULL;
    uint32_t *w = NULL;
    size_t n = 0;
    dacvox_error e;
    dacvox_status s;
    int include_hidden = 0, i, rc = 0;
    dacvox_build_options_defaults(&bo);
    dacvox_blob_options_defaults(&o);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--geometry-only")) bo.geometry_only = 1;
        else if (!strcmp(a, "--include-hidden")) include_hidden = 1;
        else if (!strcmp(a, "--leaf")) {
            long long side;
            if (!cli_parse_i64(val, 2, 4, &side) || side == 3) return cli_fail(ctx, "convert: --leaf needs 2 or 4");
            bo.leaf_side = (uint32_t)side;
            i++;
        } else if (!strcmp(a, "--read-cost")) {
            if (!cli_parse_double(val, &o.read_cost) || o.read_cost < 0)
                return cli_fail(ctx, "convert: --read-cost needs a number >= 0");
            i++;
        } else if (a[0] == '-' && a[1]) return cli_fail(ctx, "convert: unknown option '%s'", a);
        else if (!in) in = a;
        else if (!out) out = a;
        else return cli_fail(ctx, "convert: more than one input and one output");
    }
    if (!in || !out) return cli_fail(ctx, "convert: usage: convert IN OUT.dacvox (IN: a .vox or gen:KIND[:N[:SEED]])");
    if (!strncmp(in, "gen:", 4)) {
        if (!cli_gen_spec_parse(in, &g))
            return cli_fail(ctx, "convert: bad generator '%s' (gen:KIND[:N[:SEED]], KIND menger, terrain, sphere, "
                                 "shell or color; N the menger level or the side)", in);
        s = build_generated(ctx, &g, &bo, palette, &dag, &e);
        if (s == DACVOX_OK) s = dacvox_blob_encode(dag, bo.geometry_only ? NULL : palette, NULL, 0, &o, &w, &n, &e);
    } else {
        dacvox_vox_options vo;
        dacvox_vox_options_defaults(&vo);
        vo.include_hidden = include_hidden;
        s = dacvox_vox_read_file(in, &vo, &sc, &e);
        if (s != DACVOX_OK) return cli_fail_status(ctx, in, s, &e);
        s = dacvox_blob_from_scene(sc, &bo, &o, &w, &n, &e);
    }
    if (s == DACVOX_OK) s = cli_write_words(out, w, n, &e); /* atomic, removed on SIGINT/SIGTERM */
    if (s != DACVOX_OK) rc = cli_fail_status(ctx, "convert", s, &e);
    else print_summary(ctx, out, w, n);
    dacvox_free(NULL, w);
    dacvox_dag_destroy(dag);
    dacvox_scene_destroy(sc);
    return rc;
}

/* ---- validate, info, dump ---- */

static int read_blob(cli_ctx *ctx, const char *path, uint32_t **w, size_t *n)
{
    dacvox_error e;
    dacvox_status s = dacvox_blob_read_file(path, NULL, w, n, &e);
    if (s != DACVOX_OK) return cli_fail_status(ctx, path, s, &e);
    return 0;
}

int cli_cmd_validate(cli_ctx *ctx, int argc, char **argv)
{
    uint32_t *w = NULL;
    size_t n = 0;
    if (argc != 2 || (argv[1][0] == '-' && argv[1][1])) return cli_fail(ctx, "validate: usage: validate FILE.dacvox");
    if (read_blob(ctx, argv[1], &w, &n)) return 1;
    fputs("ok\n", ctx->out);
    dacvox_free(NULL, w);
    return 0;
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\') fprintf(f, "\\%c", ch);
        else if (ch < 0x20) fprintf(f, "\\u%04x", ch);
        else fputc(ch, f);
    }
    fputc('"', f);
}

/* "dac(5,3)" or "plain(7)"; "plain(0)" when every stored pointer is 0 (or none is stored). */
static void encoding_text(FILE *f, const dacvox_blob_level_stats *l, int json)
{
    uint32_t i;
    fprintf(f, json ? "\"%s\"" : "%s(", l->encoding == DACVOX_BLOB_DAC ? "dac" : "plain");
    if (json) return;
    for (i = 0; i < l->dac_levels; i++) fprintf(f, "%s%u", i ? "," : "", l->dac_widths[i]);
    fputs(l->dac_levels ? ")" : "0)", f);
}

void cli_print_defines(FILE *o, const char *defines, const char *sep, const char *quote, const char *colon)
{
    const char *d = defines;
    int first = 1;
    while (*d) {
        const char *end = strchr(d, '\n'), *space;
        if (!end || strncmp(d, "#define ", 8) != 0) break;
        space = memchr(d + 8, ' ', (size_t)(end - d - 8));
        if (!space) break;
        fprintf(o, "%s%s%.*s%s%s%.*s", first ? "" : sep, quote, (int)(space - d - 8), d + 8, quote, colon,
                (int)(end - space - 1), space + 1);
        first = 0;
        d = end + 1;
    }
}

static void print_json(FILE *o, const char *path, const dacvox_blob_stats *st, const char *defines)
{
    uint32_t k, i;
    fputs("{\"format\": \"dacvox\", \"file\": ", o);
    json_string(o, path);
    fprintf(o, ", \"version\": \"%u.%u\", \"mode\": \"%s\", \"leaf_side\": %u, \"leaf_masks_inline\": %s",
            st->format_major, st->format_minor, st->geometry_only ? "geometry" : "colour", st->leaf_side,
            st->leaf_masks_inline ? "true" : "false");
    fprintf(o, ", \"checksums\": %s, \"voxels\": %llu", st->checksums ? "true" : "false",
            (unsigned long long)st->voxels);
    if (st->voxels)
        fprintf(o, ", \"bbox_min\": [%d, %d, %d], \"bbox_max\": [%d, %d, %d]", st->bbox_min[0], st->bbox_min[1],
                st->bbox_min[2], st->bbox_max[0], st->bbox_max[1], st->bbox_max[2]);
    else
        fputs(", \"bbox_min\": null, \"bbox_max\": null", o);
    fprintf(o, ", \"levels\": %u, \"inner_levels\": %u, \"nodes_total\": %llu", st->levels, st->inner_levels,
            (unsigned long long)st->nodes_total);
#define LEVEL_ARRAY(key, expr)                                                                     \
    do {                                                                                           \
        fputs(", \"" key "\": [", o);                                                              \
        for (k = 0; k < st->inner_levels; k++) fprintf(o, "%s%llu", k ? ", " : "", (unsigned long long)(expr)); \
        fputc(']', o);                                                                             \
    } while (0)
    LEVEL_ARRAY("nodes_per_level", st->level[k].nodes);
    LEVEL_ARRAY("pointers_per_level", st->level[k].pointers);
    LEVEL_ARRAY("unique_per_level", st->level[k].unique);
    fputs(", \"pointer_encoding\": [", o);
    for (k = 0; k < st->inner_levels; k++) {
        if (k) fputs(", ", o);
        encoding_text(o, &st->level[k], 1);
    }
    fputs("], \"dac_widths\": [", o);
    for (k = 0; k < st->inner_levels; k++) {
        fputs(k ? ", [" : "[", o);
        for (i = 0; i < st->level[k].dac_levels; i++) fprintf(o, "%s%u", i ? ", " : "", st->level[k].dac_widths[i]);
        fputc(']', o);
    }
    fprintf(o, "], \"leaves\": %u, \"materials\": %u, \"palette\": %s", st->leaves, st->materials,
            st->has_palette ? "true" : "false");
    fprintf(o, ", \"bytes\": {\"total\": %llu, \"header\": %llu, \"directory\": %llu, \"masks_rank\": %llu",
            (unsigned long long)st->bytes_total, (unsigned long long)st->bytes_header,
            (unsigned long long)st->bytes_directory, (unsigned long long)st->bytes_masks_rank);
    fprintf(o, ", \"pointers\": %llu, \"leaves\": %llu, \"palette\": %llu, \"materials\": %llu, \"padding\": %llu",
            (unsigned long long)st->bytes_pointers, (unsigned long long)st->bytes_leaves,
            (unsigned long long)st->bytes_palette, (unsigned long long)st->bytes_materials,
            (unsigned long long)st->bytes_padding);
    LEVEL_ARRAY("masks_rank_by_level", st->level[k].masks_rank_bytes);
    LEVEL_ARRAY("pointers_by_level", st->level[k].pointer_bytes);
#undef LEVEL_ARRAY
    fprintf(o, "}, \"bits_per_voxel\": %.4f, \"glsl_defines\": {", st->bits_per_voxel);
    cli_print_defines(o, defines, ", ", "\"", ": ");
    fputs("}}\n", o);
}

static void print_text(FILE *o, const char *path, const dacvox_blob_stats *st, const char *defines)
{
    uint32_t k;
    fprintf(o, "file:             %s\n", path);
    fprintf(o, "format:           dacvox blob %u.%u, %s, %u^3 leaves%s%s\n", st->format_major, st->format_minor,
            st->geometry_only ? "geometry-only" : "colour", st->leaf_side,
            st->leaf_masks_inline ? ", inline leaf masks" : "", st->checksums ? ", checksums" : "");
    fprintf(o, "voxels:           %llu\n", (unsigned long long)st->voxels);
    if (st->voxels) {
        fprintf(o, "bbox_min:         %d %d %d\n", st->bbox_min[0], st->bbox_min[1], st->bbox_min[2]);
        fprintf(o, "bbox_max:         %d %d %d\n", st->bbox_max[0], st->bbox_max[1], st->bbox_max[2]);
    } else {
        fputs("bbox:             empty\n", o);
    }
    fprintf(o, "levels:           %u (root side 2^%u), %u inner\n", st->levels, st->levels, st->inner_levels);
    fputs("nodes per level: ", o);
    for (k = 0; k < st->inner_levels; k++) fprintf(o, " %u", st->level[k].nodes);
    fprintf(o, "  (%llu)\n", (unsigned long long)st->nodes_total);
    fputs("pointer encoding:", o);
    for (k = 0; k < st->inner_levels; k++) {
        fputc(' ', o);
        encoding_text(o, &st->level[k], 0);
        if (st->level[k].unique) fprintf(o, "+%u unique", st->level[k].unique);
    }
    fputc('\n', o);
    fprintf(o, "leaves:           %u%s\n", st->leaves, st->leaf_masks_inline ? " (masks inline)" : "");
    fprintf(o, "materials:        %u\n", st->materials);
    fprintf(o, "bytes total:      %llu\n", (unsigned long long)st->bytes_total);
    fprintf(o, "  header          %llu\n", (unsigned long long)st->bytes_header);
    fprintf(o, "  directory       %llu\n", (unsigned long long)st->bytes_directory);
    fputs("  masks+rank      ", o);
    fprintf(o, "%llu  (", (unsigned long long)st->bytes_masks_rank);
    for (k = 0; k < st->inner_levels; k++) fprintf(o, "%s%llu", k ? " " : "", (unsigned long long)st->level[k].masks_rank_bytes);
    fputs(")\n  pointers        ", o);
    fprintf(o, "%llu  (", (unsigned long long)st->bytes_pointers);
    for (k = 0; k < st->inner_levels; k++) fprintf(o, "%s%llu", k ? " " : "", (unsigned long long)st->level[k].pointer_bytes);
    fputs(")\n", o);
    fprintf(o, "  leaves          %llu\n", (unsigned long long)st->bytes_leaves);
    fprintf(o, "  palette         %llu\n", (unsigned long long)st->bytes_palette);
    fprintf(o, "  materials       %llu\n", (unsigned long long)st->bytes_materials);
    fprintf(o, "  padding         %llu\n", (unsigned long long)st->bytes_padding);
    fprintf(o, "bits per voxel:   %.4f\n", st->bits_per_voxel);
    fputs("glsl defines:     ", o);
    if (defines[0]) cli_print_defines(o, defines, ", ", "", " ");
    else fputs("none (a later format minor's layout: the generic shader reads it)", o);
    fputc('\n', o);
}

int cli_blob_info(cli_ctx *ctx, int argc, char **argv)
{
    const char *path = NULL;
    int json = 0, i;
    uint32_t *w = NULL;
    size_t n = 0;
    dacvox_blob_stats st;
    char defines[DACVOX_GLSL_DEFINES_SIZE];
    dacvox_error e;
    dacvox_status s;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json")) json = 1;
        else if (argv[i][0] == '-' && argv[i][1]) return cli_fail(ctx, "info: unknown option '%s' for a blob", argv[i]);
        else if (path) return cli_fail(ctx, "info: more than one input file");
        else path = argv[i];
    }
    if (!path) return cli_fail(ctx, "info: missing input file");
    if (read_blob(ctx, path, &w, &n)) return 1;
    s = dacvox_blob_get_stats(w, n, &st, &e);
    /* validated just now; "" for a later minor's layout (no specialisation) */
    if (s == DACVOX_OK) s = dv_blob_glsl_defines(w, defines, sizeof defines, &e);
    if (s == DACVOX_OK) {
        if (json) print_json(ctx->out, path, &st, defines);
        else print_text(ctx->out, path, &st, defines);
    }
    dacvox_free(NULL, w);
    return s == DACVOX_OK ? 0 : cli_fail_status(ctx, path, s, &e);
}

int cli_blob_dump(cli_ctx *ctx, int argc, char **argv)
{
    const char *path = NULL;
    uint32_t *w = NULL;
    size_t n = 0;
    dacvox_voxel *v = NULL;
    uint64_t count = 0;
    dacvox_error e;
    dacvox_status s;
    int i, rc;
    for (i = 1; i < argc; i++) {
        if (argv[i][0] == '-' && argv[i][1]) return cli_fail(ctx, "dump: unknown option '%s' for a blob", argv[i]);
        if (path) return cli_fail(ctx, "dump: more than one input file");
        path = argv[i];
    }
    if (!path) return cli_fail(ctx, "dump: missing input file");
    if (read_blob(ctx, path, &w, &n)) return 1;
    s = dacvox_blob_decode_voxels(w, n, NULL, &v, &count, &e);
    dacvox_free(NULL, w);
    if (s != DACVOX_OK) return cli_fail_status(ctx, path, s, &e);
    rc = cli_print_voxels(ctx, v, count);
    dacvox_free(NULL, v);
    return rc;
}
