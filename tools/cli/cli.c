/* Dispatcher and shared helpers of the dacvox command-line tool. */
#include "cli.h"
#include "cli_internal.h"
#include "cli_render.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

typedef struct cli_command {
    const char *name;
    int (*run)(cli_ctx *ctx, int argc, char **argv);
    const char *usage;
} cli_command;

static const cli_command commands[] = {
    {"info", cli_cmd_info, "info [--json] [--include-hidden] FILE          scene or blob summary"},
    {"dump", cli_cmd_dump, "dump FILE [--include-hidden] [--frame N]       one 'x y z c' line per voxel"},
    {"generate", cli_cmd_generate,
     "generate KIND [--size N|--level N] [--seed S] -o OUT.vox   menger|terrain|sphere|shell|color"},
    {"convert", cli_cmd_convert,
     "convert IN OUT.dacvox [--geometry-only] [--leaf 2|4] [--include-hidden] [--read-cost X]\n"
     "                  IN: a .vox file or gen:KIND[:N[:SEED]] (e.g. gen:menger:7, gen:sphere:2048)"},
    {"validate", cli_cmd_validate, "validate FILE.dacvox                          'ok', or the reason it is invalid"},
    {"trace", cli_cmd_trace,
     "trace FILE [--baseline svdag32|thesis] < RAYS  stdin 'ox oy oz dx dy dz' -> '1 t x y z c nx ny nz' or '0'"},
    {"render", cli_cmd_render,
     "render FILE -o OUT.png [--size WxH] [--eye x,y,z --target x,y,z [--up x,y,z]] [--fov DEG]\n"
     "                  [--orbit DEG] [--elevation DEG] [--distance X] [--shadows] [--gpu] [--threads N]\n"
     "                  [--baseline svdag32|thesis] [--define NAME[=VALUE]]... [--generic] [--group WxH]"},
    {"bench", cli_cmd_bench,
     "bench SCENE... [--size WxH] [--frames N] [--warmup N] [--warmup-seconds S] [--paths orbit,approach,random]\n"
     "                  [--rays primary,shadow] [--cpu 1,2|none] [--gpu] [--no-baseline] [--seed S]\n"
     "                  [--distance X] [--geometry-only] [--csv FILE] [--json FILE] [--define NAME[=VALUE]]...\n"
     "                  [--variant NAME[=VALUE]]... [--variant-generic] [--generic] [--group WxH]\n"
     "                  Mrays/s, ours vs SVDAG32 vs the thesis DAC; --define: a glsl/dacvox.glsl switch\n"
     "                  for our blob's GPU shader (e.g. DACVOX_BOUNDS_CHECK, DACVOX_MAX_STEPS=4096);\n"
     "                  --variant: also trace our blob in a shader with these switches, in turns (ours/var);\n"
     "                  our blob's shaders are specialised for each blob unless --generic (--variant-generic);\n"
     "                  --group: the GPU work group in pixels, for every structure (default 8x4)"},
};

static void print_usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: dacvox COMMAND [ARGS]   (dacvox %s)\ncommands:\n", dacvox_version_string());
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++) fprintf(f, "  dacvox %s\n", commands[i].usage);
    fprintf(f, "  dacvox --version\n");
}

int dacvox_cli_run(int argc, char **argv, FILE *out, FILE *err)
{
    cli_ctx ctx;
    size_t i;
    ctx.out = out;
    ctx.err = err;
    if (argc < 2 || !argv[1]) {
        print_usage(err);
        return 1;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        print_usage(out);
        return 0;
    }
    if (!strcmp(argv[1], "--version")) {
        fprintf(out, "dacvox %s\n", dacvox_version_string());
        return 0;
    }
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name)) {
            int rc = commands[i].run(&ctx, argc - 1, argv + 1);
            if (fflush(out) != 0 || ferror(out)) return cli_fail(&ctx, "error writing output");
            return rc;
        }
    return cli_fail(&ctx, "unknown command '%s' (try 'dacvox --help')", argv[1]);
}

int cli_fail(cli_ctx *ctx, const char *fmt, ...)
{
    va_list ap;
    fputs("dacvox: ", ctx->err);
    va_start(ap, fmt);
    vfprintf(ctx->err, fmt, ap);
    va_end(ap);
    fputc('\n', ctx->err);
    return 1;
}

int cli_fail_status(cli_ctx *ctx, const char *what, dacvox_status s, const dacvox_error *e)
{
    if (e && e->status == s && e->message[0]) {
        if (e->where[0] && e->offset != DACVOX_NO_OFFSET)
            return cli_fail(ctx, "%s: %s (%s at byte %llu)", what, e->message, e->where,
                            (unsigned long long)e->offset);
        if (e->where[0]) return cli_fail(ctx, "%s: %s (%s)", what, e->message, e->where);
        if (e->offset != DACVOX_NO_OFFSET)
            return cli_fail(ctx, "%s: %s (at byte %llu)", what, e->message, (unsigned long long)e->offset);
        return cli_fail(ctx, "%s: %s", what, e->message);
    }
    return cli_fail(ctx, "%s: %s", what, dacvox_status_string(s));
}

int cli_parse_i64(const char *s, long long lo, long long hi, long long *out)
{
    char *end;
    long long v;
    if (!s || !*s || isspace((unsigned char)*s)) return 0;
    errno = 0;
    v = strtoll(s, &end, 10);
    if (errno || *end || v < lo || v > hi) return 0;
    *out = v;
    return 1;
}

int cli_parse_u64(const char *s, unsigned long long *out)
{
    char *end;
    unsigned long long v;
    if (!s || !*s || *s == '-' || isspace((unsigned char)*s)) return 0;
    errno = 0;
    v = strtoull(s, &end, 10);
    if (errno || *end) return 0;
    *out = v;
    return 1;
}

int cli_parse_double(const char *s, double *out)
{
    char *end;
    double v;
    if (!s || !*s || isspace((unsigned char)*s)) return 0;
    errno = 0;
    v = strtod(s, &end);
    if (errno || *end || v != v) return 0;
    *out = v;
    return 1;
}

int cli_has_suffix(const char *path, const char *suffix)
{
    size_t n = strlen(path), m = strlen(suffix), i;
    if (m > n) return 0;
    for (i = 0; i < m; i++)
        if (tolower((unsigned char)path[n - m + i]) != tolower((unsigned char)suffix[i])) return 0;
    return 1;
}
