/* Shared by the subcommand files of the CLI. */
#ifndef DACVOX_CLI_INTERNAL_H
#define DACVOX_CLI_INTERNAL_H

#include "dacvox/dacvox.h"

#include <stdio.h>

typedef struct cli_ctx {
    FILE *out;
    FILE *err;
} cli_ctx;

/* Prints "dacvox: <message>" (one line) on ctx->err and returns 1. */
int cli_fail(cli_ctx *ctx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Prints the library's error as one line and returns 1. */
int cli_fail_status(cli_ctx *ctx, const char *what, dacvox_status s, const dacvox_error *e);

/* Strict number parsing: the whole string must be a number in range. 1 on success. */
int cli_parse_i64(const char *s, long long lo, long long hi, long long *out);
int cli_parse_u64(const char *s, unsigned long long *out);
int cli_parse_double(const char *s, double *out);

/* 1 if path ends with suffix (case-insensitive). */
int cli_has_suffix(const char *path, const char *suffix);

/* Writes one "x y z c" line per voxel. 0 on success, 1 (after a message) on a write error. */
int cli_print_voxels(cli_ctx *ctx, const dacvox_voxel *v, uint64_t n);

/* The "#define NAME VALUE" lines of dacvox_blob_glsl_defines as NAME, colon, VALUE items joined
 * by sep, each NAME between quote characters (JSON: "\"", ": ") or not. */
void cli_print_defines(FILE *o, const char *defines, const char *sep, const char *quote, const char *colon);

/* Handlers by input format. */
int cli_vox_info(cli_ctx *ctx, int argc, char **argv);
int cli_vox_dump(cli_ctx *ctx, int argc, char **argv);
int cli_blob_info(cli_ctx *ctx, int argc, char **argv);
int cli_blob_dump(cli_ctx *ctx, int argc, char **argv);

/* Parses a generator spec "gen:KIND[:N[:SEED]]" (N: the menger level, else the side) into gen
 * (defaults for what is left out). 1 on success, 0 if spec is not a valid one. */
int cli_gen_spec_parse(const char *spec, dacvox_generator *gen);

/* Subcommands: argv[0] is the subcommand name. */
int cli_cmd_info(cli_ctx *ctx, int argc, char **argv);
int cli_cmd_dump(cli_ctx *ctx, int argc, char **argv);
int cli_cmd_generate(cli_ctx *ctx, int argc, char **argv);
int cli_cmd_convert(cli_ctx *ctx, int argc, char **argv);
int cli_cmd_validate(cli_ctx *ctx, int argc, char **argv);

#endif
