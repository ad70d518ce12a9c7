/* Replays every file of a fuzz corpus directory through LLVMFuzzerTestOneInput, so the
 * seeds and every regression input found by a fuzzer run in CTest (under the sanitizers
 * when DACVOX_SANITIZE is on) without libFuzzer. Linked once per target as replay_<target>.
 * Usage: replay_<target> DIR */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    uint8_t *buf;
    if (!f) return 0;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return 0;
    }
    /* exactly sized, so the address sanitizer sees any over-read */
    buf = (uint8_t *)malloc(n ? (size_t)n : 1);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        fclose(f);
        return 0;
    }
    fclose(f);
    LLVMFuzzerTestOneInput(buf, (size_t)n);
    free(buf);
    return 1;
}

int main(int argc, char **argv)
{
    DIR *d;
    struct dirent *e;
    int count = 0;
    if (argc != 2) {
        fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
        return 1;
    }
    d = opendir(argv[1]);
    if (!d) {
        fprintf(stderr, "%s: cannot open %s\n", argv[0], argv[1]);
        return 1;
    }
    while ((e = readdir(d)) != NULL) {
        char path[4096];
        if (e->d_name[0] == '.') continue;
        snprintf(path, sizeof path, "%s/%s", argv[1], e->d_name);
        if (!replay(path)) {
            fprintf(stderr, "%s: cannot read %s\n", argv[0], path);
            closedir(d);
            return 1;
        }
        count++;
    }
    closedir(d);
    printf("%s: %d inputs\n", argv[0], count);
    return count > 0 ? 0 : 1;
}
