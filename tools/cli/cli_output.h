/* Output files of the CLI: written atomically (dv_atomic_*: PATH.tmp-XXXXXX next to PATH, fsync,
 * rename) and removed when the tool is stopped by SIGINT, SIGTERM or SIGHUP while writing, so a
 * stopped `dacvox` leaves neither a partial PATH nor, short of SIGKILL, a temporary file. */
#ifndef DACVOX_CLI_OUTPUT_H
#define DACVOX_CLI_OUTPUT_H

#include "dacvox/dacvox.h"
#include "util.h"

/* Installs the handlers (main() calls it; a program embedding dacvox_cli_run may). On one of
 * those signals the handler unlinks the temporary file being written, if any, then dies of the
 * signal with its default action. Returns 0 on success. */
int cli_signals_install(void);

/* One output at a time (the CLI writes one file per command). */
typedef struct cli_output {
    dv_atomic_file file;
} cli_output;

/* Creates the temporary file and registers it for removal on a signal. */
dacvox_status cli_output_open(cli_output *out, const char *path, dacvox_error *err);
/* A dacvox_write_fn: user is the cli_output. */
dacvox_status cli_output_write(void *user, const void *data, size_t size);
/* Renames the temporary file onto path, or (abort) removes it; both unregister it. */
dacvox_status cli_output_commit(cli_output *out, dacvox_error *err);
void cli_output_abort(cli_output *out);

/* The whole file at once, or num_words words as little-endian bytes. */
dacvox_status cli_write_file(const char *path, const void *data, size_t size, dacvox_error *err);
dacvox_status cli_write_words(const char *path, const uint32_t *words, size_t num_words, dacvox_error *err);

#endif
