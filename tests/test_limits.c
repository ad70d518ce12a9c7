/* Every resource limit of the reading and building side: exceeding it by one is a clear
 * DACVOX_ERROR_LIMIT naming the limit (with nothing leaked), meeting it succeeds; and with the
 * default limits a small hostile input cannot make the library allocate more than the bound
 * docs/SECURITY.md promises (peak bytes measured by a counting allocator). */
#include "harness.h"

#include <stdlib.h>
#include <string.h>

/* ---- a minimal .vox writer: one model, many instances of it under one group ---- */
typedef struct buf {
    uint8_t *d;
    size_t n, cap;
} buf;

static void put(buf *b, const void *p, size_t n)
{
    if (b->n + n > b->cap) {
        b->cap = (b->n + n) * 2;
        b->d = (uint8_t *)realloc(b->d, b->cap);
        if (!b->d) abort();
    }
    memcpy(b->d + b->n, p, n);
    b->n += n;
}

static void put32(buf *b, uint32_t v)
{
    uint8_t w[4];
    w[0] = (uint8_t)v;
    w[1] = (uint8_t)(v >> 8);
    w[2] = (uint8_t)(v >> 16);
    w[3] = (uint8_t)(v >> 24);
    put(b, w, 4);
}

static void set32(buf *b, size_t at, uint32_t v)
{
    b->d[at] = (uint8_t)v;
    b->d[at + 1] = (uint8_t)(v >> 8);
    b->d[at + 2] = (uint8_t)(v >> 16);
    b->d[at + 3] = (uint8_t)(v >> 24);
}

/* Opens a chunk; returns where its content size goes (closed by end_chunk). */
static size_t chunk(buf *b, const char *id)
{
    size_t at;
    put(b, id, 4);
    at = b->n;
    put32(b, 0);
    put32(b, 0);
    return at;
}

static void end_chunk(buf *b, size_t at) { set32(b, at, (uint32_t)(b->n - at - 8)); }

static void put_str(buf *b, const char *s)
{
    put32(b, (uint32_t)strlen(s));
    put(b, s, strlen(s));
}

/* A model of side `side` with `voxels` cells (x fastest), placed by `instances` nSHP nodes:
 * nTRN 0 -> nGRP 1 -> (nTRN 2+2i -> nSHP 3+2i); with `chain` > 0 instead a single path of
 * `chain` nTRN nodes, with nGRP nodes between them, above one shape (2 * chain nodes). */
static buf make_vox(uint32_t side, uint32_t voxels, uint32_t instances, uint32_t chain)
{
    buf b = {NULL, 0, 0};
    size_t main_at, at;
    uint32_t i;
    put(&b, "VOX ", 4);
    put32(&b, 150);
    main_at = chunk(&b, "MAIN");
    at = chunk(&b, "SIZE");
    put32(&b, side);
    put32(&b, side);
    put32(&b, side);
    end_chunk(&b, at);
    at = chunk(&b, "XYZI");
    put32(&b, voxels);
    for (i = 0; i < voxels; i++) {
        uint8_t v[4];
        v[0] = (uint8_t)(i % side);
        v[1] = (uint8_t)(i / side % side);
        v[2] = (uint8_t)(i / side / side % side);
        v[3] = 1;
        put(&b, v, 4);
    }
    end_chunk(&b, at);
    if (chain) {
        /* nTRN 2i -> nGRP 2i+1 -> nTRN 2i+2 ... -> nTRN 2(chain-1) -> nSHP 2 chain - 1 */
        for (i = 0; i < chain; i++) {
            at = chunk(&b, "nTRN");
            put32(&b, 2 * i);
            put32(&b, 0);
            put32(&b, 2 * i + 1);
            put32(&b, UINT32_MAX);
            put32(&b, UINT32_MAX);
            put32(&b, 1);
            put32(&b, 0);
            end_chunk(&b, at);
            if (i + 1 == chain) break;
            at = chunk(&b, "nGRP");
            put32(&b, 2 * i + 1);
            put32(&b, 0);
            put32(&b, 1);
            put32(&b, 2 * i + 2);
            end_chunk(&b, at);
        }
        at = chunk(&b, "nSHP");
        put32(&b, 2 * chain - 1);
        put32(&b, 0);
        put32(&b, 1);
        put32(&b, 0);
        put32(&b, 0);
        end_chunk(&b, at);
    } else if (instances) {
        at = chunk(&b, "nTRN");
        put32(&b, 0);
        put32(&b, 0);
        put32(&b, 1);
        put32(&b, UINT32_MAX);
        put32(&b, UINT32_MAX);
        put32(&b, 1);
        put32(&b, 0);
        end_chunk(&b, at);
        at = chunk(&b, "nGRP");
        put32(&b, 1);
        put32(&b, 0);
        put32(&b, instances);
        for (i = 0; i < instances; i++) put32(&b, 2 + 2 * i);
        end_chunk(&b, at);
        for (i = 0; i < instances; i++) {
            char t[32];
            at = chunk(&b, "nTRN");
            put32(&b, 2 + 2 * i);
            put32(&b, 0);
            put32(&b, 3 + 2 * i);
            put32(&b, UINT32_MAX);
            put32(&b, UINT32_MAX);
            put32(&b, 1);
            put32(&b, 1); /* one frame with _t: instances side by side */
            put_str(&b, "_t");
            snprintf(t, sizeof t, "%u 0 0", (unsigned)(i * side));
            put_str(&b, t);
            end_chunk(&b, at);
            at = chunk(&b, "nSHP");
            put32(&b, 3 + 2 * i);
            put32(&b, 0);
            put32(&b, 1);
            put32(&b, 0);
            put32(&b, 0);
            end_chunk(&b, at);
        }
    }
    set32(&b, main_at + 4, (uint32_t)(b.n - main_at - 8));
    return b;
}

/* Reads b with o through a counting allocator: the status, and (on failure) that nothing is
 * left allocated and the message names `what`. */
static dacvox_status read_with(const buf *b, dacvox_vox_options *o, const char *what, uint64_t *voxels)
{
    tu_alloc t;
    dacvox_scene *sc = NULL;
    dacvox_error e;
    dacvox_status s;
    tu_alloc_init(&t, 0);
    o->allocator = &t.a;
    memset(&e, 0, sizeof e);
    s = dacvox_vox_read_memory(b->d, b->n, o, &sc, &e);
    if (s == DACVOX_OK) {
        if (voxels) *voxels = sc->num_voxels;
        dacvox_scene_destroy(sc);
    } else {
        CHECK(sc == NULL);
        CHECK_MSG(e.status == s && strstr(e.message, what) != NULL, "%s: '%s'", what, e.message);
    }
    CHECK(t.live == 0);
    o->allocator = NULL;
    return s;
}

static void test_reader_limits(void)
{
    buf b = make_vox(8, 100, 3, 0), deep;
    dacvox_vox_options o;
    uint64_t n = 0;
    dacvox_vox_options_defaults(&o);
    CHECK_STATUS(read_with(&b, &o, "", &n), DACVOX_OK);
    CHECK(n == 300); /* three disjoint copies */

    o.max_file_bytes = b.n - 1;
    CHECK_STATUS(read_with(&b, &o, "max_file_bytes", NULL), DACVOX_ERROR_LIMIT);
    o.max_file_bytes = b.n;
    CHECK_STATUS(read_with(&b, &o, "", NULL), DACVOX_OK);

    dacvox_vox_options_defaults(&o);
    o.max_voxels = 99; /* the XYZI voxels themselves */
    CHECK_STATUS(read_with(&b, &o, "max_voxels", NULL), DACVOX_ERROR_LIMIT);
    o.max_voxels = 299; /* the placed voxels */
    CHECK_STATUS(read_with(&b, &o, "max_voxels", NULL), DACVOX_ERROR_LIMIT);
    o.max_voxels = 300;
    CHECK_STATUS(read_with(&b, &o, "", NULL), DACVOX_OK);

    dacvox_vox_options_defaults(&o);
    o.max_model_side = 7;
    CHECK_STATUS(read_with(&b, &o, "max_model_side", NULL), DACVOX_ERROR_LIMIT);
    o.max_model_side = 8;
    CHECK_STATUS(read_with(&b, &o, "", NULL), DACVOX_OK);

    dacvox_vox_options_defaults(&o);
    o.max_nodes = 7; /* 2 + 2 * 3 nodes */
    CHECK_STATUS(read_with(&b, &o, "max_nodes", NULL), DACVOX_ERROR_LIMIT);
    o.max_nodes = 8;
    CHECK_STATUS(read_with(&b, &o, "", NULL), DACVOX_OK);

    deep = make_vox(4, 5, 0, 10); /* 20 nodes on the one path */
    dacvox_vox_options_defaults(&o);
    CHECK_STATUS(read_with(&deep, &o, "", &n), DACVOX_OK);
    CHECK(n == 5);
    /* the walk counts the 19 transform and group nodes above the shape */
    o.max_depth = 18;
    CHECK_STATUS(read_with(&deep, &o, "max_depth", NULL), DACVOX_ERROR_LIMIT);
    o.max_depth = 19;
    CHECK_STATUS(read_with(&deep, &o, "", NULL), DACVOX_OK);
    free(b.d);
    free(deep.d);
}

/* With the defaults, a file of ~1 MB placing 2^25 + 4096 voxels through many instances is
 * refused before the placement is allocated; one placing just under the limit would be
 * allowed and costs 32 bytes a placed voxel - the documented 1 GiB bound. */
static void test_reader_default_bound(void)
{
    const uint32_t side = 64, per = side * side * 16; /* 65536 voxels in the model */
    const uint32_t instances = (uint32_t)((((uint64_t)1 << 25) + 4096) / per + 1);
    buf b = make_vox(side, per, instances, 0);
    dacvox_vox_options o;
    tu_peak_alloc p;
    dacvox_scene *sc = NULL;
    dacvox_error e;
    tu_peak_alloc_init(&p);
    dacvox_vox_options_defaults(&o);
    o.allocator = &p.a;
    CHECK(b.n < ((size_t)1 << 20) / 2 * 3);
    CHECK_STATUS(dacvox_vox_read_memory(b.d, b.n, &o, &sc, &e), DACVOX_ERROR_LIMIT);
    CHECK(sc == NULL && strstr(e.message, "max_voxels") != NULL);
    CHECK_MSG(p.peak < (uint64_t)16 << 20, "peak %llu bytes", (unsigned long long)p.peak);
    CHECK(p.blocks == 0 && p.live == 0);
    free(b.d);
}

static void test_builder_memory(void)
{
    dacvox_voxel v[512];
    dacvox_build_options bo;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    uint64_t peak;
    int i;
    for (i = 0; i < 512; i++) {
        v[i].x = i % 8 * 3;
        v[i].y = i / 8 % 8 * 5;
        v[i].z = i / 64 * 7;
        v[i].c = (uint8_t)(1 + i % 200);
        memset(v[i].reserved, 0, 3);
    }
    dacvox_build_options_defaults(&bo);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 512, &bo, &dag, &e), DACVOX_OK);
    peak = dag ? dacvox_dag_build_peak_bytes(dag) : 0;
    dacvox_dag_destroy(dag);
    dag = NULL;
    CHECK(peak > 0);
    /* the measured peak is exactly what max_memory bounds */
    bo.max_memory = peak - 1;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 512, &bo, &dag, &e), DACVOX_ERROR_LIMIT);
    CHECK(dag == NULL && strstr(e.message, "max_memory") != NULL);
    bo.max_memory = peak;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 512, &bo, &dag, &e), DACVOX_OK);
    dacvox_dag_destroy(dag);
    dag = NULL;

    /* extents beyond 2^21 cells */
    v[0].x = 0;
    v[1].x = (int32_t)1 << 21;
    dacvox_build_options_defaults(&bo);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, &bo, &dag, &e), DACVOX_ERROR_LIMIT);
    v[1].x = ((int32_t)1 << 21) - 1;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 2, &bo, &dag, &e), DACVOX_OK);
    dacvox_dag_destroy(dag);
}

/* A solid cube of 1024^3 cells (2^30 voxels) is a blob of a few hundred bytes. */
static uint32_t *solid_cube_blob(size_t *nw)
{
    const int32_t lo[3] = {0, 0, 0}, hi[3] = {1023, 1023, 1023};
    dacvox_build_options bo;
    dacvox_dag_builder *b = NULL;
    dacvox_dag *dag = NULL;
    uint32_t *w = NULL;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = 1;
    CHECK_STATUS(dacvox_dag_builder_create(lo, hi, 1024, &bo, &b, NULL), DACVOX_OK);
    if (!b) return NULL;
    CHECK_STATUS(dacvox_dag_builder_add_uniform(b, 0, 0, 0, 1, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_dag_builder_finish(b, &dag, NULL), DACVOX_OK);
    dacvox_dag_builder_destroy(b);
    if (dag) CHECK_STATUS(dacvox_blob_encode(dag, NULL, NULL, 0, NULL, &w, nw, NULL), DACVOX_OK);
    dacvox_dag_destroy(dag);
    return w;
}

static void test_blob_limits(void)
{
    static const dacvox_voxel two[2] = {{0, 0, 0, 3, {0, 0, 0}}, {9, 1, 4, 5, {0, 0, 0}}};
    dacvox_blob_read_options ro;
    uint32_t *w = NULL, *r = NULL;
    size_t nw = 0, nr = 0;
    dacvox_voxel *v = NULL;
    uint64_t count = 0;
    dacvox_error e;
    const char *path = tu_tmp_path("limits.dacvox");
    char want[64];
    tu_alloc t;

    CHECK_STATUS(dacvox_blob_from_voxels(two, 2, NULL, NULL, NULL, &w, &nw, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_blob_write_file(path, w, nw, NULL), DACVOX_OK);
    tu_alloc_init(&t, 0);
    dacvox_blob_read_options_defaults(&ro);
    ro.allocator = &t.a;
    ro.max_file_bytes = nw * 4 - 1;
    snprintf(want, sizeof want, "limit of %lu", (unsigned long)(nw * 4 - 1));
    CHECK_STATUS(dacvox_blob_read_file(path, &ro, &r, &nr, &e), DACVOX_ERROR_LIMIT);
    CHECK_MSG(r == NULL && strstr(e.message, want) != NULL, "'%s'", e.message);
    ro.max_file_bytes = nw * 4;
    CHECK_STATUS(dacvox_blob_read_file(path, &ro, &r, &nr, &e), DACVOX_OK);
    CHECK(nr == nw && r && !memcmp(r, w, nw * 4));
    dacvox_free(&t.a, r);

    ro.max_voxels = 1;
    CHECK_STATUS(dacvox_blob_decode_voxels(w, nw, &ro, &v, &count, &e), DACVOX_ERROR_LIMIT);
    CHECK_MSG(v == NULL && strstr(e.message, "limit of 1") != NULL, "'%s'", e.message);
    ro.max_voxels = 2;
    CHECK_STATUS(dacvox_blob_decode_voxels(w, nw, &ro, &v, &count, &e), DACVOX_OK);
    CHECK(count == 2);
    dacvox_free(&t.a, v);
    CHECK(t.live == 0);
    dacvox_free(NULL, w);

    /* the default: a tiny blob of 2^30 cells cannot make decoding allocate 16 GiB */
    w = solid_cube_blob(&nw);
    if (w) {
        tu_peak_alloc p;
        tu_peak_alloc_init(&p);
        CHECK(nw < 256);
        dacvox_blob_read_options_defaults(&ro);
        CHECK(ro.max_voxels == (uint64_t)1 << 25);
        ro.allocator = &p.a;
        v = NULL;
        CHECK_STATUS(dacvox_blob_decode_voxels(w, nw, &ro, &v, &count, &e), DACVOX_ERROR_LIMIT);
        CHECK_MSG(v == NULL && p.peak == 0 && strstr(e.message, "limit of 33554432") != NULL, "'%s'", e.message);
        dacvox_free(NULL, w);
    }
    remove(path);
}

int main(void)
{
    test_reader_limits();
    test_reader_default_bound();
    test_builder_memory();
    test_blob_limits();
    return tu_finish("test_limits");
}
