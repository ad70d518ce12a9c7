/* Atomic CLI outputs, removed on SIGINT/SIGTERM/SIGHUP (see cli_output.h). The handler only
 * reads a pointer to the temporary name held in the open dv_atomic_file and calls unlink and
 * raise, both async-signal-safe. Only SIGKILL (or a crash) can leave a stale PATH.tmp-XXXXXX,
 * never a partial PATH. */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "cli_output.h"

#include <signal.h>
#include <string.h>
#if !defined(_WIN32)
#  include <unistd.h>
#endif

/* the temporary name being written, or NULL */
static const char *volatile pending_tmp;

#if !defined(_WIN32)
static void on_signal(int sig)
{
    const char *tmp = pending_tmp;
    if (tmp && tmp[0]) (void)unlink(tmp);
    /* SA_RESETHAND restored the default action: die of the signal, as without the handler */
    (void)raise(sig);
}
#endif

int cli_signals_install(void)
{
#if !defined(_WIN32)
    static const int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction sa;
    int i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < 3; i++) sigaddset(&sa.sa_mask, sigs[i]);
    for (i = 0; i < 3; i++)
        if (sigaction(sigs[i], &sa, NULL) != 0) return -1;
#endif
    return 0;
}

dacvox_status cli_output_open(cli_output *out, const char *path, dacvox_error *err)
{
    dacvox_status s;
#if !defined(_WIN32)
    /* Held back from mkstemp until registration, so a signal in between still removes the
     * file (test_atomic hits that window when it signals as soon as the file appears). */
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGHUP);
    (void)pthread_sigmask(SIG_BLOCK, &block, &old);
#endif
    s = dv_atomic_open(&out->file, path, err);
    if (s == DACVOX_OK) pending_tmp = out->file.tmp_path;
#if !defined(_WIN32)
    (void)pthread_sigmask(SIG_SETMASK, &old, NULL);
#endif
    return s;
}

dacvox_status cli_output_write(void *user, const void *data, size_t size)
{
    cli_output *out = (cli_output *)user;
    return dv_atomic_write(&out->file, data, size, NULL);
}

dacvox_status cli_output_commit(cli_output *out, dacvox_error *err)
{
    /* unregistered after the rename: until then a signal still removes the temporary file */
    dacvox_status s = dv_atomic_commit(&out->file, err);
    pending_tmp = NULL;
    return s;
}

void cli_output_abort(cli_output *out)
{
    dv_atomic_abort(&out->file);
    pending_tmp = NULL;
}

dacvox_status cli_write_file(const char *path, const void *data, size_t size, dacvox_error *err)
{
    cli_output out;
    dacvox_status s = cli_output_open(&out, path, err);
    if (s != DACVOX_OK) return s;
    s = dv_atomic_write(&out.file, data, size, err);
    if (s != DACVOX_OK) {
        cli_output_abort(&out);
        return s;
    }
    return cli_output_commit(&out, err);
}

dacvox_status cli_write_words(const char *path, const uint32_t *words, size_t num_words, dacvox_error *err)
{
    uint8_t chunk[1 << 16];
    cli_output out;
    size_t i = 0;
    dacvox_status s = cli_output_open(&out, path, err);
    while (s == DACVOX_OK && i < num_words) {
        size_t k, n = num_words - i < sizeof chunk / 4 ? num_words - i : sizeof chunk / 4;
        for (k = 0; k < n; k++) {
            uint32_t w = words[i + k];
            chunk[4 * k] = (uint8_t)w;
            chunk[4 * k + 1] = (uint8_t)(w >> 8);
            chunk[4 * k + 2] = (uint8_t)(w >> 16);
            chunk[4 * k + 3] = (uint8_t)(w >> 24);
        }
        s = dv_atomic_write(&out.file, chunk, 4 * n, err);
        i += n;
    }
    if (s != DACVOX_OK) {
        cli_output_abort(&out); /* safe after a failed open too */
        return s;
    }
    return cli_output_commit(&out, err);
}
