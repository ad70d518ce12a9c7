/* Runs dacvox_cli_run in-process and captures its stdout and stderr: for the CLI tests.
 * Header-only (static), like test_vox_builder.h. */
#ifndef DACVOX_TEST_CLI_CAPTURE_H
#define DACVOX_TEST_CLI_CAPTURE_H

#include "cli.h"

#include <stdio.h>
#include <stdlib.h>

/* Reads all of f (from its start) into a new NUL-terminated string; 0 on a read error. */
static inline int cli_capture_slurp(FILE *f, char **text)
{
    long n = ftell(f);
    *text = (char *)calloc(n > 0 ? (size_t)n + 1 : 1, 1);
    rewind(f);
    return n <= 0 || fread(*text, 1, (size_t)n, f) == (size_t)n;
}

/* Runs the CLI with args (NULL-terminated, without the program name); *out and *err receive
 * what it printed (free them). Returns its exit code, or 99 if the capture failed. */
static inline int run(char **out, char **err, const char *const *args)
{
    char *argv[32];
    int argc = 0, rc;
    FILE *fo = tmpfile(), *fe = tmpfile();
    argv[argc++] = (char *)"dacvox";
    while (args[argc - 1] && argc < 31) {
        argv[argc] = (char *)args[argc - 1];
        argc++;
    }
    argv[argc] = NULL;
    rc = dacvox_cli_run(argc, argv, fo, fe);
    if (!cli_capture_slurp(fo, out)) rc = 99;
    if (!cli_capture_slurp(fe, err)) rc = 99;
    fclose(fo);
    fclose(fe);
    return rc;
}

static inline int count_lines(const char *s)
{
    int n = 0;
    for (; *s; s++) n += *s == '\n';
    return n;
}

#endif
