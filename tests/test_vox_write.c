/* .vox writer: round trips through the reader (every generator, random sets with negative
 * coordinates, multi-model extents, even and odd sizes, extreme coordinates), the file's
 * chunk structure walked independently of the reader, input validation, bounded memory,
 * allocation failure at every point, write errors, and atomic files. */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "harness.h"
#include "util.h"

#include <stdlib.h>
#include <string.h>

#if !defined(_WIN32)
#  include <dirent.h>
#  include <sys/stat.h>
#  include <unistd.h>
#endif

/* ---- a growable memory sink for dacvox_write_fn ---- */

typedef struct membuf {
    uint8_t *data;
    size_t size, cap;
    size_t fail_after; /* return IO once this many bytes were accepted (0: never) */
    int calls;
} membuf;

static dacvox_status mem_write(void *user, const void *data, size_t size)
{
    membuf *m = (membuf *)user;
    m->calls++;
    if (m->fail_after && m->size + size > m->fail_after) return DACVOX_ERROR_IO;
    if (m->size + size > m->cap) {
        size_t cap = m->cap ? m->cap : 4096;
        uint8_t *p;
        while (cap < m->size + size) cap *= 2;
        p = (uint8_t *)realloc(m->data, cap);
        if (!p) return DACVOX_ERROR_OUT_OF_MEMORY;
        m->data = p;
        m->cap = cap;
    }
    memcpy(m->data + m->size, data, size);
    m->size += size;
    return DACVOX_OK;
}

static int voxel_cmp(const void *pa, const void *pb)
{
    const dacvox_voxel *a = (const dacvox_voxel *)pa, *b = (const dacvox_voxel *)pb;
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    if (a->y != b->y) return a->y < b->y ? -1 : 1;
    if (a->z != b->z) return a->z < b->z ? -1 : 1;
    return 0;
}

/* ---- the chunk structure, walked without the reader ---- */

typedef struct walk {
    int ok;
    uint32_t version;
    int models, transforms, groups, shapes, layers, palettes, materials;
    uint32_t max_side;
    uint8_t rgba[1024];
} walk;

static void walk_file(const uint8_t *d, size_t n, walk *w)
{
    size_t pos = 20, end;
    memset(w, 0, sizeof *w);
    if (n < 20 || memcmp(d, "VOX ", 4) || memcmp(d + 8, "MAIN", 4) || dv_load_le32(d + 12) != 0) return;
    w->version = dv_load_le32(d + 4);
    end = 20 + (size_t)dv_load_le32(d + 16);
    if (end != n) return; /* MAIN's children are the rest of the file, exactly */
    while (pos < end) {
        size_t content, children;
        const uint8_t *id = d + pos;
        if (end - pos < 12) return;
        content = dv_load_le32(d + pos + 4);
        children = dv_load_le32(d + pos + 8);
        if (children != 0 || content > end - pos - 12) return;
        if (!memcmp(id, "SIZE", 4)) {
            int k;
            /* XYZI right after, its count matching its size */
            if (content != 12 || end - pos < 24 + 16 || memcmp(d + pos + 24, "XYZI", 4)) return;
            for (k = 0; k < 3; k++)
                if (dv_load_le32(d + pos + 12 + 4 * k) > w->max_side) w->max_side = dv_load_le32(d + pos + 12 + 4 * k);
            w->models++;
        } else if (!memcmp(id, "XYZI", 4)) {
            if (content < 4 || content != 4 + 4 * (size_t)dv_load_le32(d + pos + 12)) return;
        } else if (!memcmp(id, "nTRN", 4)) w->transforms++;
        else if (!memcmp(id, "nGRP", 4)) w->groups++;
        else if (!memcmp(id, "nSHP", 4)) w->shapes++;
        else if (!memcmp(id, "LAYR", 4)) w->layers++;
        else if (!memcmp(id, "RGBA", 4)) {
            if (content != 1024) return;
            memcpy(w->rgba, d + pos + 12, 1024);
            w->palettes++;
        } else if (!memcmp(id, "MATL", 4)) w->materials++;
        else return;
        pos += 12 + content;
    }
    w->ok = 1;
}

/* ---- round trip ---- */

/* Writes voxels (count distinct cells), reads them back, compares cells, colours and palette.
 * Returns the walked structure in *w. */
static void round_trip(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette, uint32_t version,
                       uint32_t side, walk *w, const char *what)
{
    dacvox_vox_write_options o;
    membuf m;
    dacvox_scene *sc = NULL;
    dacvox_error e;
    dacvox_voxel *sorted = (dacvox_voxel *)malloc(sizeof *sorted * (count ? count : 1));
    size_t i;
    dacvox_status s;

    memset(&m, 0, sizeof m);
    dacvox_vox_write_options_defaults(&o);
    o.version = version;
    o.max_model_side = side;
    s = dacvox_vox_write(voxels, count, palette, &o, mem_write, &m, &e);
    CHECK_MSG(s == DACVOX_OK, "%s: write: %s", what, s ? e.message : "");
    walk_file(m.data, m.size, w);
    CHECK_MSG(w->ok && w->version == version, "%s: chunk structure", what);
    CHECK_MSG(w->max_side <= side, "%s: a model of side %u > %u", what, w->max_side, side);
    s = dacvox_vox_read_memory(m.data, m.size, NULL, &sc, &e);
    CHECK_MSG(s == DACVOX_OK, "%s: read: %s", what, s ? e.message : "");
    if (s == DACVOX_OK) {
        if (count) memcpy(sorted, voxels, sizeof *sorted * count);
        qsort(sorted, count, sizeof *sorted, voxel_cmp);
        CHECK_MSG(sc->num_voxels == count, "%s: %llu voxels read, %zu written", what,
                  (unsigned long long)sc->num_voxels, count);
        for (i = 0; i < count && i < sc->num_voxels; i++) {
            const dacvox_voxel *a = &sorted[i], *b = &sc->voxels[i];
            if (a->x != b->x || a->y != b->y || a->z != b->z || a->c != b->c) {
                CHECK_MSG(0, "%s: voxel %zu: wrote (%d %d %d) c %u, read (%d %d %d) c %u", what, i, a->x, a->y, a->z,
                          a->c, b->x, b->y, b->z, b->c);
                break;
            }
        }
        CHECK(sc->num_hidden_instances == 0 && sc->version == version);
        if (palette) {
            CHECK(sc->has_palette);
            for (i = 1; i < 256; i++)
                CHECK_MSG(!memcmp(&sc->palette[i], &palette[i], sizeof palette[i]), "%s: palette %zu", what, i);
            /* RGBA chunk entry c - 1 is colour c */
            for (i = 1; i < 256; i++) CHECK(!memcmp(w->rgba + 4 * (i - 1), &palette[i], 4));
        } else {
            CHECK(!sc->has_palette && w->palettes == 0);
        }
    }
    dacvox_scene_destroy(sc);
    free(sorted);
    free(m.data);
}

static void test_generators(void)
{
    static const struct {
        dacvox_generator_kind kind;
        uint32_t size_or_level;
    } cases[] = {{DACVOX_GEN_MENGER, 0},   {DACVOX_GEN_MENGER, 1},  {DACVOX_GEN_MENGER, 3},  {DACVOX_GEN_TERRAIN, 1},
                 {DACVOX_GEN_TERRAIN, 8},  {DACVOX_GEN_TERRAIN, 45}, {DACVOX_GEN_SPHERE, 1}, {DACVOX_GEN_SPHERE, 2},
                 {DACVOX_GEN_SPHERE, 17},  {DACVOX_GEN_SPHERE, 30}, {DACVOX_GEN_SHELL, 5},  {DACVOX_GEN_SHELL, 32},
                 {DACVOX_GEN_COLOR_TEST, 0}};
    size_t k;
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        dacvox_generator gen;
        dacvox_voxel *v = NULL;
        uint64_t n = 0;
        dacvox_rgba pal[256];
        walk w;
        char what[64];
        dacvox_generator_defaults(&gen, cases[k].kind);
        gen.size = gen.level = cases[k].size_or_level;
        CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
        CHECK_STATUS(dacvox_generator_palette(&gen, pal, NULL), DACVOX_OK);
        snprintf(what, sizeof what, "%s %u", dacvox_generator_kind_name(gen.kind), cases[k].size_or_level);
        round_trip(v, (size_t)n, pal, k % 2 ? 200 : 150, 256, &w, what);
        /* min corner (0,0,0) is never the centred position, except for a single cell */
        CHECK(w.models == 1 && (w.transforms > 0) == (n > 1));
        dacvox_free(NULL, v);
    }
}

/* count distinct random cells in the box [lo, lo + ext). */
static dacvox_voxel *random_voxels(tu_rng *r, size_t count, const int32_t lo[3], const uint32_t ext[3])
{
    dacvox_voxel *v = (dacvox_voxel *)calloc(count ? count : 1, sizeof *v);
    size_t i, n = 0;
    while (n < count) {
        dacvox_voxel c;
        memset(&c, 0, sizeof c);
        c.x = (int32_t)((int64_t)lo[0] + tu_rng_below(r, ext[0]));
        c.y = (int32_t)((int64_t)lo[1] + tu_rng_below(r, ext[1]));
        c.z = (int32_t)((int64_t)lo[2] + tu_rng_below(r, ext[2]));
        c.c = (uint8_t)(1 + tu_rng_below(r, 255));
        for (i = 0; i < n; i++)
            if (v[i].x == c.x && v[i].y == c.y && v[i].z == c.z) break;
        if (i == n) v[n++] = c;
    }
    return v;
}

static void test_random_sets(void)
{
    tu_rng r;
    int trial;
    dacvox_rgba pal[256];
    int i;
    tu_rng_seed(&r, 77);
    for (i = 0; i < 256; i++) {
        pal[i].r = (uint8_t)i;
        pal[i].g = (uint8_t)(255 - i);
        pal[i].b = (uint8_t)(i * 7);
        pal[i].a = (uint8_t)(i | 1);
    }
    for (trial = 0; trial < 60; trial++) {
        int32_t lo[3];
        uint32_t ext[3], side;
        size_t count, k;
        dacvox_voxel *v;
        walk w;
        char what[96];
        static const uint32_t sides[] = {1, 2, 7, 16, 100, 256};
        for (k = 0; k < 3; k++) {
            /* odd and even extents, small to multi-model */
            ext[k] = 1 + tu_rng_below(&r, trial < 30 ? 9 : 700);
            lo[k] = (int32_t)tu_rng_below(&r, 2000) - 1000;
        }
        side = sides[tu_rng_below(&r, 6)];
        if (side == 1 && ext[0] * ext[1] * ext[2] > 5000) side = 16; /* keep the model count sane */
        count = 1 + tu_rng_below(&r, trial < 30 ? ext[0] * ext[1] * ext[2] : 400);
        if (count > ext[0] * ext[1] * ext[2]) count = ext[0] * ext[1] * ext[2];
        v = random_voxels(&r, count, lo, ext);
        snprintf(what, sizeof what, "random %d: %zu voxels in %ux%ux%u at (%d %d %d), side %u", trial, count, ext[0],
                 ext[1], ext[2], lo[0], lo[1], lo[2], side);
        round_trip(v, count, trial % 3 ? pal : NULL, trial % 2 ? 150 : 200, side, &w, what);
        free(v);
    }
}

static void test_centred_and_offset(void)
{
    /* Single models of every small extent: centred ones need no scene graph, others do. */
    uint32_t sx, sy, sz;
    for (sx = 1; sx <= 4; sx++)
        for (sy = 1; sy <= 4; sy++)
            for (sz = 1; sz <= 5; sz++) {
                int shift;
                for (shift = -1; shift <= 1; shift++) {
                    dacvox_voxel v[2];
                    walk w;
                    char what[64];
                    memset(v, 0, sizeof v);
                    /* two opposite corners of the box whose min is -floor(s/2) + shift */
                    v[0].x = -(int32_t)(sx / 2) + shift;
                    v[0].y = -(int32_t)(sy / 2) + shift;
                    v[0].z = -(int32_t)(sz / 2) + shift;
                    v[1].x = v[0].x + (int32_t)sx - 1;
                    v[1].y = v[0].y + (int32_t)sy - 1;
                    v[1].z = v[0].z + (int32_t)sz - 1;
                    v[0].c = 3;
                    v[1].c = 200;
                    snprintf(what, sizeof what, "box %ux%ux%u shift %d", sx, sy, sz, shift);
                    round_trip(v, sx * sy * sz > 1 ? 2 : 1, NULL, 150, 256, &w, what);
                    CHECK_MSG(w.models == 1 && (w.transforms == 0) == (shift == 0), "%s: %d nTRN", what, w.transforms);
                }
            }
}

static void test_multi_model(void)
{
    /* A generated terrain wider than one model, and extents of exactly k * side + {0, 1}. */
    dacvox_generator gen;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    walk w;
    uint32_t e;
    dacvox_generator_defaults(&gen, DACVOX_GEN_TERRAIN);
    gen.size = 520;
    CHECK_STATUS(dacvox_generate_voxels(&gen, &v, &n, NULL), DACVOX_OK);
    round_trip(v, (size_t)n, NULL, 200, 256, &w, "terrain 520");
    CHECK(w.models == 9 && w.shapes == 9 && w.transforms == 10 && w.groups == 1 && w.layers == 1);
    dacvox_free(NULL, v);
    for (e = 255; e <= 513; e += (e == 257 ? 254 : 1)) {
        dacvox_voxel line[3];
        char what[48];
        memset(line, 0, sizeof line);
        line[0].x = -7;
        line[1].x = -7 + (int32_t)e - 1;
        line[2].x = -7 + (int32_t)e / 2;
        line[0].c = line[1].c = line[2].c = 9;
        snprintf(what, sizeof what, "line of %u", e);
        round_trip(line, 3, NULL, 150, 256, &w, what);
        CHECK(w.models == (int)((e + 255) / 256));
    }
}

static void test_extremes(void)
{
    dacvox_voxel v[6];
    walk w;
    int i;
    memset(v, 0, sizeof v);
    v[0].x = INT32_MIN, v[0].y = INT32_MIN, v[0].z = INT32_MIN;
    v[1].x = INT32_MAX, v[1].y = INT32_MAX, v[1].z = INT32_MAX;
    v[2].x = INT32_MAX - 1, v[2].y = INT32_MAX, v[2].z = INT32_MAX - 2;
    v[3].x = INT32_MIN + 1, v[3].y = INT32_MIN, v[3].z = INT32_MIN + 5;
    v[4].x = 0, v[4].y = INT32_MIN, v[4].z = INT32_MAX;
    v[5].x = -1, v[5].y = 1, v[5].z = 0;
    for (i = 0; i < 6; i++) v[i].c = (uint8_t)(10 + i);
    round_trip(v, 6, NULL, 150, 256, &w, "extreme coordinates");
    CHECK(w.models == 4);
    round_trip(v, 6, NULL, 200, 1, &w, "extreme coordinates, side 1");
    CHECK(w.models == 6);
    round_trip(NULL, 0, NULL, 150, 256, &w, "empty");
    CHECK(w.models == 1 && w.transforms == 0);
}

/* ---- validation ---- */

static void test_validation(void)
{
    dacvox_voxel v[3];
    dacvox_vox_write_options o;
    membuf m;
    dacvox_error e;
    memset(v, 0, sizeof v);
    memset(&m, 0, sizeof m);
    v[0].c = 1;
    v[1].x = 5, v[1].c = 0;
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, NULL, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "colour index 0") != NULL);
    v[1].c = 2;
    v[2] = v[0];
    v[2].c = 7;
    CHECK_STATUS(dacvox_vox_write(v, 3, NULL, NULL, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(e.message, "(0, 0, 0)") != NULL); /* the duplicate cell */
    CHECK(m.size == 0 && m.calls == 0);             /* nothing written before the input is known good */
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, NULL, NULL, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_vox_write(NULL, 2, NULL, NULL, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_vox_write_options_defaults(&o);
    CHECK(o.struct_size == sizeof o && o.version == 150 && o.max_model_side == 256 && o.allocator == NULL);
    o.version = 151;
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, &o, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_vox_write_options_defaults(&o);
    o.max_model_side = 257;
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, &o, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    o.max_model_side = 0;
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, &o, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    dacvox_vox_write_options_defaults(&o);
    o.struct_size = 4;
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, &o, mem_write, &m, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(m.size == 0);
    /* the callback's failure comes back as its status */
    m.fail_after = 30;
    CHECK_STATUS(dacvox_vox_write(v, 2, NULL, NULL, mem_write, &m, &e), DACVOX_ERROR_IO);
    CHECK(e.status == DACVOX_ERROR_IO && e.message[0]);
    free(m.data);
}

/* ---- memory ---- */

static dacvox_status null_write(void *user, const void *data, size_t size)
{
    (void)data;
    *(uint64_t *)user += size;
    return DACVOX_OK;
}

static void test_bounded_memory(void)
{
    /* A solid 300 x 300 x 40 slab (3.6 M voxels, 4 models): the writer's memory is its 4-byte
     * records plus small tables, not a copy of the stream or of the file. */
    size_t n = 300 * 300 * 40, i = 0;
    dacvox_voxel *v = (dacvox_voxel *)calloc(n, sizeof *v);
    tu_peak_alloc p;
    dacvox_vox_write_options o;
    uint64_t bytes = 0;
    int32_t x, y, z;
    for (z = 0; z < 40; z++)
        for (y = 0; y < 300; y++)
            for (x = 0; x < 300; x++, i++) {
                v[i].x = x - 150;
                v[i].y = y;
                v[i].z = z;
                v[i].c = (uint8_t)(1 + (x + y) % 200);
            }
    tu_peak_alloc_init(&p);
    dacvox_vox_write_options_defaults(&o);
    o.allocator = &p.a;
    CHECK_STATUS(dacvox_vox_write(v, n, NULL, &o, null_write, &bytes, NULL), DACVOX_OK);
    CHECK(p.live == 0);
    CHECK_MSG(p.peak <= 4 * n + (3u << 20), "peak %llu bytes for %zu voxels", (unsigned long long)p.peak, n);
    CHECK(bytes > 4 * n && bytes < 4 * n + 4096);
    free(v);
}

static void test_allocation_failures(void)
{
    tu_rng r;
    int32_t lo[3] = {-300, -10, 0};
    uint32_t ext[3] = {600, 300, 20};
    dacvox_voxel *v;
    uint64_t fail_at;
    int finished = 0;
    tu_rng_seed(&r, 5);
    v = random_voxels(&r, 3000, lo, ext);
    for (fail_at = 1; fail_at < 200 && !finished; fail_at++) {
        tu_alloc ta;
        dacvox_vox_write_options o;
        membuf m;
        dacvox_error e;
        dacvox_status s;
        memset(&m, 0, sizeof m);
        tu_alloc_init(&ta, fail_at);
        dacvox_vox_write_options_defaults(&o);
        o.allocator = &ta.a;
        s = dacvox_vox_write(v, 3000, NULL, &o, mem_write, &m, &e);
        CHECK_MSG(s == DACVOX_OK || (s == DACVOX_ERROR_OUT_OF_MEMORY && e.status == s), "fail at %llu: %s",
                  (unsigned long long)fail_at, dacvox_status_string(s));
        CHECK_MSG(ta.live == 0, "fail at %llu: %lld blocks leaked", (unsigned long long)fail_at, (long long)ta.live);
        if (s == DACVOX_OK) finished = ta.calls < fail_at;
        else CHECK(m.size == 0); /* every allocation comes before the first byte */
        free(m.data);
    }
    CHECK(finished);
    free(v);
}

/* ---- files ---- */

#if !defined(_WIN32)
/* Files in the test directory whose name starts with prefix. */
static int files_named(const char *prefix)
{
    DIR *d = opendir(DACVOX_TEST_TMP_DIR);
    struct dirent *de;
    int n = 0;
    if (!d) return -1;
    while ((de = readdir(d)) != NULL)
        if (!strncmp(de->d_name, prefix, strlen(prefix))) n++;
    closedir(d);
    return n;
}
#endif

static void test_files(void)
{
    dacvox_voxel v[2];
    dacvox_error e;
    size_t size = 0;
    void *data;
    dacvox_scene *sc = NULL;
    tu_alloc ta;
    dacvox_vox_write_options o;
    char path[4096];
    memset(v, 0, sizeof v);
    v[0].c = 1;
    v[1].x = 3, v[1].c = 2;
    snprintf(path, sizeof path, "%s", tu_tmp_path("vox_write_ok.vox"));
    remove(path);
    CHECK_STATUS(dacvox_vox_write_file(path, v, 2, NULL, NULL, &e), DACVOX_OK);
    CHECK_STATUS(dacvox_vox_read_file(path, NULL, &sc, NULL), DACVOX_OK);
    CHECK(sc && sc->num_voxels == 2);
    dacvox_scene_destroy(sc);

    /* a missing directory: IO, nothing created */
    CHECK_STATUS(dacvox_vox_write_file(tu_tmp_path("no/such/dir/x.vox"), v, 2, NULL, NULL, &e), DACVOX_ERROR_IO);
    CHECK(e.status == DACVOX_ERROR_IO && e.message[0]);

    /* bad input onto an existing file: the old file stays whole, no temporary left */
    v[1].c = 0;
    CHECK_STATUS(dacvox_vox_write_file(path, v, 2, NULL, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    data = tu_read_file(path, &size);
    CHECK(data != NULL);
    CHECK_STATUS(dacvox_vox_read_memory(data, size, NULL, &sc, NULL), DACVOX_OK);
    CHECK(sc && sc->num_voxels == 2);
    dacvox_scene_destroy(sc);
    free(data);
    v[1].c = 2;

    /* out of memory while writing a new file: no file */
    snprintf(path, sizeof path, "%s", tu_tmp_path("vox_write_oom.vox"));
    remove(path);
    tu_alloc_init(&ta, 2);
    dacvox_vox_write_options_defaults(&o);
    o.allocator = &ta.a;
    CHECK_STATUS(dacvox_vox_write_file(path, v, 2, NULL, &o, &e), DACVOX_ERROR_OUT_OF_MEMORY);
    CHECK(ta.live == 0);
    CHECK(tu_read_file(path, &size) == NULL);
    o.version = 7; /* bad options: refused before any file exists */
    CHECK_STATUS(dacvox_vox_write_file(path, v, 2, NULL, &o, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(tu_read_file(path, &size) == NULL);
    CHECK_STATUS(dacvox_vox_write_file(NULL, v, 2, NULL, NULL, &e), DACVOX_ERROR_INVALID_ARGUMENT);
#if !defined(_WIN32)
    CHECK(files_named("vox_write_ok.vox.tmp") == 0 && files_named("vox_write_oom.vox") == 0);
    /* a directory in the way: the final rename fails and the temporary file goes */
    snprintf(path, sizeof path, "%s", tu_tmp_path("vox_write_dir.vox"));
    mkdir(path, 0755);
    CHECK_STATUS(dacvox_vox_write_file(path, v, 2, NULL, NULL, &e), DACVOX_ERROR_IO);
    CHECK(e.status == DACVOX_ERROR_IO && strstr(e.message, "rename") != NULL);
    CHECK(files_named("vox_write_dir.vox.tmp") == 0);
    rmdir(path);
#endif
}

/* Scenes: the corpus's materials and palettes survive write_scene_file -> read. */
static void compare_materials(const dacvox_scene *a, const dacvox_scene *b, const char *what)
{
    uint32_t i, j;
    for (i = 0; i < a->num_materials; i++) {
        const dacvox_material *ma = &a->materials[i], *mb = NULL;
        for (j = 0; j < b->num_materials; j++)
            if (b->materials[j].index == ma->index) mb = &b->materials[j];
        if (!mb) {
            CHECK_MSG(0, "%s: material %u lost", what, ma->index);
            continue;
        }
        CHECK_MSG(ma->type == mb->type && ma->weight == mb->weight && ma->rough == mb->rough &&
                      ma->spec == mb->spec && ma->ior == mb->ior && ma->att == mb->att && ma->flux == mb->flux &&
                      ma->emit == mb->emit && ma->ldr == mb->ldr && ma->metal == mb->metal &&
                      ma->alpha == mb->alpha && ma->trans == mb->trans,
                  "%s: material %u differs", what, ma->index);
    }
    CHECK_MSG(a->num_materials <= b->num_materials, "%s: %u materials, %u read back", what, a->num_materials,
              b->num_materials);
}

static void rewrite_scene(const dacvox_scene *a, const char *what)
{
    char path[4096];
    dacvox_scene *b = NULL;
    dacvox_error e;
    dacvox_status s;
    snprintf(path, sizeof path, "%s", tu_tmp_path("vox_write_scene.vox"));
    s = dacvox_vox_write_scene_file(path, a, NULL, &e);
    CHECK_MSG(s == DACVOX_OK, "%s: write: %s", what, s ? e.message : "");
    if (s != DACVOX_OK) return;
    s = dacvox_vox_read_file(path, NULL, &b, &e);
    CHECK_MSG(s == DACVOX_OK, "%s: read back: %s", what, s ? e.message : "");
    if (s != DACVOX_OK) return;
    CHECK_MSG(b->num_voxels == a->num_voxels &&
                  !memcmp(b->voxels, a->voxels, sizeof *a->voxels * (size_t)a->num_voxels),
              "%s: voxels differ", what);
    CHECK_MSG(!memcmp(&b->palette[1], &a->palette[1], 255 * sizeof a->palette[0]), "%s: palette differs", what);
    compare_materials(a, b, what);
    dacvox_scene_destroy(b);
    remove(path);
}

/* Materials given only by typed fields (as a caller or a MATT would), index 0 included. */
static void test_typed_materials(void)
{
    dacvox_scene sc;
    dacvox_voxel v;
    dacvox_material m[3];
    dacvox_property extra = {"_custom", "x y"};
    int i;
    memset(&sc, 0, sizeof sc);
    memset(&v, 0, sizeof v);
    memset(m, 0, sizeof m);
    v.c = 4;
    sc.num_voxels = 1;
    sc.voxels = &v;
    for (i = 0; i < 256; i++) sc.palette[i].r = sc.palette[i].g = sc.palette[i].b = sc.palette[i].a = (uint8_t)i;
    m[0].index = 0;
    m[0].type = DACVOX_MATERIAL_GLASS;
    m[0].rough = 0.1f;
    m[0].ior = 1.5f;
    m[0].alpha = 1.0f / 3.0f;
    m[1].index = 4;
    m[1].type = DACVOX_MATERIAL_EMIT;
    m[1].emit = 2.75f;
    m[1].flux = 3.0f;
    m[1].ldr = 1e-7f;
    m[1].num_properties = 1;
    m[1].properties = &extra;
    m[2].index = 255;
    m[2].type = DACVOX_MATERIAL_METAL;
    m[2].metal = 0.875f;
    m[2].spec = 123456.78f;
    m[2].weight = 0.2f;
    m[2].att = 7.0f;
    m[2].trans = 0.5f;
    sc.num_materials = 3;
    sc.materials = m;
    rewrite_scene(&sc, "typed materials");
    m[2].index = 256;
    CHECK_STATUS(dacvox_vox_write_scene_file(tu_tmp_path("vox_write_bad.vox"), &sc, NULL, NULL),
                 DACVOX_ERROR_INVALID_ARGUMENT);
}

static void test_scenes(void)
{
    const char *dir = tu_corpus_dir();
    dacvox_generator gen;
    dacvox_scene *sc = NULL;
    char line[4096];
    FILE *f;
    int files = 0;
    dacvox_generator_defaults(&gen, DACVOX_GEN_SHELL);
    gen.size = 40;
    CHECK_STATUS(dacvox_generate_scene(&gen, &sc, NULL), DACVOX_OK);
    if (sc) rewrite_scene(sc, "shell 40 scene");
    dacvox_scene_destroy(sc);
    if (!dir) {
        printf("test_vox_write: corpus absent, corpus scenes skipped\n");
        return;
    }
    snprintf(line, sizeof line, "%s/MANIFEST.tsv", dir);
    f = fopen(line, "rb");
    if (!f) return;
    if (!fgets(line, sizeof line, f)) line[0] = 0; /* header */
    /* every file of the corpus the reader accepts, up to 2M voxels so the test stays short */
    while (fgets(line, sizeof line, f)) {
        char path[4600], *tab = strchr(line, '\t');
        dacvox_error e;
        if (!tab) continue;
        *tab = 0;
        snprintf(path, sizeof path, "%s/%s", dir, line);
        if (dacvox_vox_read_file(path, NULL, &sc, &e) != DACVOX_OK) continue;
        if (sc->num_voxels <= 2000000) {
            rewrite_scene(sc, line);
            files++;
        }
        dacvox_scene_destroy(sc);
    }
    fclose(f);
    CHECK(files > 50);
}

int main(void)
{
    test_validation();
    test_generators();
    test_random_sets();
    test_centred_and_offset();
    test_multi_model();
    test_extremes();
    test_bounded_memory();
    test_allocation_failures();
    test_files();
    test_typed_materials();
    test_scenes();
    return tu_finish("test_vox_write");
}
