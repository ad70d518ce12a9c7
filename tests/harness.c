#include "harness.h"

#include <stdlib.h>
#include <string.h>

int tu_failures = 0;

int tu_finish(const char *name)
{
    if (tu_failures) {
        fprintf(stderr, "%s: %d check(s) failed\n", name, tu_failures);
        return 1;
    }
    printf("%s: ok\n", name);
    return 0;
}

int tu_skip(const char *name, const char *why)
{
    printf("%s: skipped: %s\n", name, why);
    return 77;
}

static void *tu_alloc_fn(void *user, size_t size)
{
    tu_alloc *t = (tu_alloc *)user;
    void *p;
    t->calls++;
    if (t->fail_at && t->calls == t->fail_at) return NULL;
    p = malloc(size);
    if (p) t->live++;
    return p;
}

static void tu_free_fn(void *user, void *ptr)
{
    tu_alloc *t = (tu_alloc *)user;
    if (!ptr) return;
    t->live--;
    free(ptr);
}

void tu_alloc_init(tu_alloc *t, uint64_t fail_at)
{
    t->a.alloc = tu_alloc_fn;
    t->a.free = tu_free_fn;
    t->a.user = t;
    t->calls = 0;
    t->fail_at = fail_at;
    t->live = 0;
}

static void *tu_peak_alloc_fn(void *user, size_t size)
{
    tu_peak_alloc *p = (tu_peak_alloc *)user;
    size_t *b = (size_t *)malloc(size + sizeof(size_t) * 2);
    if (!b) return NULL;
    b[0] = size;
    p->live += size;
    p->blocks++;
    if (p->live > p->peak) p->peak = p->live;
    return b + 2;
}

static void tu_peak_free_fn(void *user, void *ptr)
{
    tu_peak_alloc *p = (tu_peak_alloc *)user;
    size_t *b;
    if (!ptr) return;
    b = (size_t *)ptr - 2;
    p->live -= b[0];
    p->blocks--;
    free(b);
}

void tu_peak_alloc_init(tu_peak_alloc *p)
{
    memset(p, 0, sizeof *p);
    p->a.alloc = tu_peak_alloc_fn;
    p->a.free = tu_peak_free_fn;
    p->a.user = p;
}

dacvox_dag *tu_build_dag(const dacvox_voxel *v, size_t n, uint32_t leaf_side, int geometry_only)
{
    dacvox_build_options o;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status s;
    dacvox_build_options_defaults(&o);
    o.leaf_side = leaf_side;
    o.geometry_only = geometry_only;
    s = dacvox_dag_build_voxels(v, n, &o, &dag, &e);
    CHECK_MSG(s == DACVOX_OK, "%s: %s", dacvox_status_string(s), e.message);
    return dag;
}

void tu_rng_seed(tu_rng *r, uint64_t seed) { r->s = seed ? seed : 0x9E3779B97F4A7C15ull; }

uint64_t tu_rng_next(tu_rng *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * 0x2545F4914F6CDD1Dull;
}

uint32_t tu_rng_below(tu_rng *r, uint32_t n) { return (uint32_t)((tu_rng_next(r) >> 32) % n); }

void *tu_read_file(const char *path, size_t *size)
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
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    *size = (size_t)n;
    return buf;
}

int tu_write_file(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    int ok;
    if (!f) return 0;
    ok = fwrite(data, 1, size, f) == size;
    ok &= fclose(f) == 0;
    return ok;
}

const char *tu_corpus_dir(void)
{
    static char path[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/MANIFEST.tsv", DACVOX_CORPUS_DIR);
    f = fopen(path, "rb");
    if (!f) return NULL;
    fclose(f);
    return DACVOX_CORPUS_DIR;
}

const char *tu_tmp_path(const char *name)
{
    static char path[4096];
    snprintf(path, sizeof path, "%s/%s", DACVOX_TEST_TMP_DIR, name);
    return path;
}
