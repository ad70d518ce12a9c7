/* Atomic outputs under signals. A child process writes over a target that already holds a
 * valid file and is stopped mid-way: the target must stay byte-identical (or, when the child
 * finished first, be the complete new file), never partial. SIGKILL may leave a stale
 * TARGET.tmp-XXXXXX (recognisable by name); SIGTERM, SIGINT and SIGHUP, with the CLI's
 * handlers installed, leave no temporary file and the child dies of the signal.
 * Checked: the mechanism itself (dv_atomic_* and cli_output_*, stopped while deliberately
 * parked after writing half a file), and the real `dacvox convert` of a generated terrain,
 * stopped as soon as its temporary file appears. */
#if !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "harness.h"
#include "cli.h"
#include "cli_output.h"
#include "util.h"

#include <dirent.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static char dir[512], target[600];

/* Temporary files next to target: TARGET.tmp-XXXXXX with six characters of mkstemp. */
static int count_tmp(int remove_them)
{
    const char *base = strrchr(target, '/') + 1;
    size_t bl = strlen(base);
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!d) return -1;
    while ((e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, base, bl) || strncmp(e->d_name + bl, ".tmp-", 5)) continue;
        if (strlen(e->d_name + bl + 5) != 6) continue;
        n++;
        if (remove_them) {
            char p[1200];
            snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
            remove(p);
        }
    }
    closedir(d);
    return n;
}

static void sleep_us(long us)
{
    struct timespec ts;
    ts.tv_sec = us / 1000000;
    ts.tv_nsec = (us % 1000000) * 1000;
    nanosleep(&ts, NULL);
}

/* The blob of a small scene: the target's original content. */
static uint8_t *original(size_t *size)
{
    static const dacvox_voxel v[3] = {{0, 0, 0, 1, {0, 0, 0}}, {3, 1, 2, 9, {0, 0, 0}}, {7, 7, 7, 200, {0, 0, 0}}};
    uint32_t *w = NULL;
    size_t nw = 0;
    uint8_t *bytes;
    CHECK_STATUS(dacvox_blob_from_voxels(v, 3, NULL, NULL, NULL, &w, &nw, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_write_file(target, w, nw, NULL), DACVOX_OK);
    dacvox_free(NULL, w);
    bytes = (uint8_t *)tu_read_file(target, size);
    CHECK(bytes != NULL && *size == nw * 4);
    return bytes;
}

static int target_is(const uint8_t *want, size_t size)
{
    size_t n = 0;
    uint8_t *now = (uint8_t *)tu_read_file(target, &n);
    int same = now && n == size && !memcmp(now, want, size);
    free(now);
    return same;
}

/* Child: open the target atomically (through the CLI's registered output when `handlers`),
 * write half of some bytes, tell the parent, wait to be killed. */
static void parked_writer(int handlers, int ready_fd)
{
    static uint8_t junk[1 << 16];
    cli_output out;
    dv_atomic_file f;
    memset(junk, 0xA5, sizeof junk);
    if (handlers) {
        if (cli_signals_install() != 0 || cli_output_open(&out, target, NULL) != DACVOX_OK ||
            dv_atomic_write(&out.file, junk, sizeof junk / 2, NULL) != DACVOX_OK || fflush((FILE *)out.file.file))
            _exit(3);
    } else if (dv_atomic_open(&f, target, NULL) != DACVOX_OK || dv_atomic_write(&f, junk, sizeof junk / 2, NULL) != DACVOX_OK ||
               fflush((FILE *)f.file))
        _exit(3);
    if (write(ready_fd, "r", 1) != 1) _exit(4);
    for (;;) pause();
}

static void test_parked(int sig, int handlers, const uint8_t *orig, size_t size)
{
    int fds[2], status = 0;
    char c;
    pid_t pid;
    CHECK(pipe(fds) == 0);
    pid = fork();
    CHECK(pid >= 0);
    if (pid == 0) {
        close(fds[0]);
        parked_writer(handlers, fds[1]);
    }
    close(fds[1]);
    CHECK(read(fds[0], &c, 1) == 1);
    close(fds[0]);
    CHECK_MSG(count_tmp(0) == 1, "signal %d: no temporary file while writing", sig);
    CHECK(target_is(orig, size)); /* half written: the target is still the old file */
    kill(pid, sig);
    CHECK(waitpid(pid, &status, 0) == pid);
    CHECK_MSG(WIFSIGNALED(status) && WTERMSIG(status) == sig, "signal %d: status 0x%x", sig, (unsigned)status);
    CHECK_MSG(target_is(orig, size), "signal %d: target changed", sig);
    if (sig == SIGKILL) CHECK_MSG(count_tmp(1) == 1, "SIGKILL leaves the stale temporary file, by its name");
    else CHECK_MSG(count_tmp(1) == 0, "signal %d: the handler must remove the temporary file", sig);
}

/* The real command: convert a generated terrain over the target, stopped by sig as soon as the
 * temporary file shows up. Returns 1 if it was stopped mid-write, 0 if it had finished. */
static int test_convert(int sig, const uint8_t *orig, size_t size)
{
    pid_t pid;
    int status = 0, seen = 0, i;
    pid = fork();
    CHECK(pid >= 0);
    if (pid == 0) {
        char *argv[5];
        FILE *devnull = fopen("/dev/null", "w");
        argv[0] = (char *)"dacvox";
        argv[1] = (char *)"convert";
        argv[2] = (char *)"gen:terrain:512";
        argv[3] = target;
        argv[4] = NULL;
        if (!devnull || cli_signals_install() != 0) _exit(3);
        _exit(dacvox_cli_run(4, argv, devnull, devnull));
    }
    /* poll for the temporary file (at most ~60 s: a loaded machine builds slowly) */
    for (i = 0; i < 600000 && !seen; i++) {
        if (count_tmp(0) > 0) seen = 1;
        else if (waitpid(pid, &status, WNOHANG) == pid) break;
        else sleep_us(100);
    }
    if (seen) {
        kill(pid, sig);
        CHECK(waitpid(pid, &status, 0) == pid);
    } else if (i == 600000) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        CHECK_MSG(0, "convert never created its temporary file");
        return 0;
    }
    if (WIFSIGNALED(status)) {
        CHECK(WTERMSIG(status) == sig);
        CHECK_MSG(target_is(orig, size), "signal %d mid-write: the target must be intact", sig);
        if (sig == SIGKILL) count_tmp(1);
        else CHECK_MSG(count_tmp(1) == 0, "signal %d: the handler must remove the temporary file", sig);
        return 1;
    }
    /* it finished before the signal arrived: the target is the complete new blob */
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    {
        uint32_t *w = NULL;
        size_t nw = 0;
        CHECK_STATUS(dacvox_blob_read_file(target, NULL, &w, &nw, NULL), DACVOX_OK);
        dacvox_free(NULL, w);
    }
    CHECK(count_tmp(1) == 0);
    return 0;
}

int main(void)
{
    static const int sigs[4] = {SIGKILL, SIGTERM, SIGINT, SIGHUP};
    uint8_t *orig;
    size_t size = 0;
    int i, mid = 0;
    snprintf(dir, sizeof dir, "%s", tu_tmp_path("atomic"));
    mkdir(dir, 0755);
    snprintf(target, sizeof target, "%s/scene.dacvox", dir);
    count_tmp(1);
    orig = original(&size);
    if (!orig) return tu_finish("test_atomic");

    test_parked(SIGKILL, 0, orig, size);
    for (i = 0; i < 4; i++) test_parked(sigs[i], 1, orig, size);
    for (i = 0; i < 2; i++) {
        /* a finished convert replaced the target: put the original back between runs */
        CHECK(tu_write_file(target, orig, size));
        mid += test_convert(sigs[i], orig, size);
    }
    printf("convert stopped mid-write in %d of 2 runs (else it had finished: the new file was complete)\n", mid);
    free(orig);
    remove(target);
    rmdir(dir);
    return tu_finish("test_atomic");
}
