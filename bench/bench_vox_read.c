/* .vox reader throughput: dacvox_vox_read_memory on every file of the shared corpus and on
 * generated scenes written to memory by the .vox writer. Files are loaded once; a read is
 * parse + flatten + destroy. For each input, 7 runs of enough reads to last >= 20 ms of CPU
 * time (clock(), one thread); the table gives the median run's time per read, MB/s (10^6
 * bytes of .vox per second) and Mvox/s (flattened voxels per second).
 *
 *   bench_vox_read [CORPUS_DIR]      (default: DACVOX_CORPUS_DIR, skipped when absent) */
#include "dacvox/dacvox.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define RUNS 7
#define MIN_RUN_SECONDS 0.02

typedef struct membuf {
    unsigned char *data;
    size_t size, cap;
} membuf;

static dacvox_status mem_write(void *user, const void *data, size_t size)
{
    membuf *m = (membuf *)user;
    if (m->size + size > m->cap) {
        size_t cap = m->cap ? m->cap : 1 << 16;
        unsigned char *p;
        while (cap < m->size + size) cap *= 2;
        p = (unsigned char *)realloc(m->data, cap);
        if (!p) return DACVOX_ERROR_OUT_OF_MEMORY;
        m->data = p;
        m->cap = cap;
    }
    memcpy(m->data + m->size, data, size);
    m->size += size;
    return DACVOX_OK;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

typedef struct totals {
    double bytes, voxels, seconds;
    int inputs;
} totals;

/* Times reading data; prints one table row. */
static void bench_one(const char *name, const void *data, size_t size, totals *t)
{
    double per_read[RUNS];
    dacvox_scene *sc = NULL;
    dacvox_error e;
    uint64_t voxels;
    long reps = 1;
    int run;
    if (dacvox_vox_read_memory(data, size, NULL, &sc, &e) != DACVOX_OK) {
        printf("%-64s %10zu  not read: %s\n", name, size, e.message);
        return;
    }
    voxels = sc->num_voxels;
    dacvox_scene_destroy(sc);
    for (;;) { /* calibrate the reads per run */
        clock_t c0 = clock();
        long i;
        for (i = 0; i < reps; i++) {
            dacvox_vox_read_memory(data, size, NULL, &sc, NULL);
            dacvox_scene_destroy(sc);
        }
        if ((double)(clock() - c0) / CLOCKS_PER_SEC >= MIN_RUN_SECONDS || reps > (1L << 24)) break;
        reps *= 2;
    }
    for (run = 0; run < RUNS; run++) {
        clock_t c0 = clock();
        long i;
        for (i = 0; i < reps; i++) {
            dacvox_vox_read_memory(data, size, NULL, &sc, NULL);
            dacvox_scene_destroy(sc);
        }
        per_read[run] = (double)(clock() - c0) / CLOCKS_PER_SEC / (double)reps;
    }
    qsort(per_read, RUNS, sizeof per_read[0], cmp_double);
    {
        double s = per_read[RUNS / 2];
        printf("%-64s %10zu %11llu %10.3f %9.1f %9.1f\n", name, size, (unsigned long long)voxels, s * 1e3,
               (double)size / s / 1e6, (double)voxels / s / 1e6);
        t->bytes += (double)size;
        t->voxels += (double)voxels;
        t->seconds += s;
        t->inputs++;
    }
}

static void *load(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    long n;
    void *buf;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return NULL;
    }
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *size = (size_t)n;
    return buf;
}

static void print_totals(const char *what, const totals *t)
{
    if (!t->inputs || t->seconds <= 0) return;
    printf("%-64s %10.0f %11.0f %10.3f %9.1f %9.1f\n", what, t->bytes, t->voxels, t->seconds * 1e3,
           t->bytes / t->seconds / 1e6, t->voxels / t->seconds / 1e6);
}

static void bench_corpus(const char *dir, totals *t)
{
    char line[4096], path[8192];
    FILE *manifest;
    snprintf(path, sizeof path, "%s/MANIFEST.tsv", dir);
    manifest = fopen(path, "rb");
    if (!manifest) {
        printf("corpus not found at %s: corpus skipped\n", dir);
        return;
    }
    if (!fgets(line, sizeof line, manifest)) line[0] = 0; /* the header row */
    while (fgets(line, sizeof line, manifest)) {
        char *tab = strchr(line, '\t');
        size_t size = 0;
        void *data;
        if (!tab) continue;
        *tab = 0;
        snprintf(path, sizeof path, "%s/%s", dir, line);
        data = load(path, &size);
        if (!data) {
            printf("%-64s cannot be loaded\n", line);
            continue;
        }
        bench_one(line, data, size, t);
        free(data);
    }
    fclose(manifest);
}

static void bench_generated(dacvox_generator_kind kind, uint32_t size_or_level, totals *t)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_rgba palette[256];
    membuf m = {NULL, 0, 0};
    dacvox_error e;
    char name[64];
    dacvox_generator_defaults(&g, kind);
    g.size = g.level = size_or_level;
    snprintf(name, sizeof name, "generated %s %u (writer, in memory)", dacvox_generator_kind_name(kind),
             size_or_level);
    if (dacvox_generator_palette(&g, palette, &e) != DACVOX_OK || dacvox_generate_voxels(&g, &v, &n, &e) != DACVOX_OK ||
        dacvox_vox_write(v, (size_t)n, palette, NULL, mem_write, &m, &e) != DACVOX_OK) {
        printf("%-64s failed: %s\n", name, e.message);
    } else {
        bench_one(name, m.data, m.size, t);
    }
    dacvox_free(NULL, v);
    free(m.data);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : DACVOX_CORPUS_DIR;
    totals corpus = {0, 0, 0, 0}, generated = {0, 0, 0, 0};
    printf("dacvox %s: .vox reader, median of %d runs, CPU time of one thread\n", dacvox_version_string(), RUNS);
    printf("%-64s %10s %11s %10s %9s %9s\n", "input", "bytes", "voxels", "ms/read", "MB/s", "Mvox/s");
    bench_corpus(dir, &corpus);
    bench_generated(DACVOX_GEN_TERRAIN, 256, &generated);
    bench_generated(DACVOX_GEN_SPHERE, 256, &generated);
    bench_generated(DACVOX_GEN_SHELL, 256, &generated);
    bench_generated(DACVOX_GEN_MENGER, 5, &generated);
    print_totals("total: corpus (sum of bytes and voxels / sum of times)", &corpus);
    print_totals("total: generated", &generated);
    return 0;
}
