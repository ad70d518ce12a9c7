/* The dacvox command-line tool as a function, so tests and fuzzers can call it.
 * Returns the process exit code: 0 success, 1 bad input or usage (one line on err). */
#ifndef DACVOX_CLI_H
#define DACVOX_CLI_H

#include <stdio.h>

int dacvox_cli_run(int argc, char **argv, FILE *out, FILE *err);

#endif
