/* End to end under allocation failure: .vox bytes -> read -> build -> encode -> validate ->
 * decode, every step on one counting allocator. Run once to count the allocations, then once
 * failing each of them in turn: every run must stop with OUT_OF_MEMORY at the step that failed
 * and leave nothing allocated. The run without failure must give back the scene's cells. */
#include "harness.h"

#include <stdlib.h>
#include <string.h>

typedef struct bytes {
    uint8_t *d;
    size_t n, cap;
} bytes;

static dacvox_status append(void *user, const void *data, size_t size)
{
    bytes *b = (bytes *)user;
    if (b->n + size > b->cap) {
        size_t cap = (b->n + size) * 2;
        uint8_t *d = (uint8_t *)realloc(b->d, cap);
        if (!d) return DACVOX_ERROR_OUT_OF_MEMORY;
        b->d = d;
        b->cap = cap;
    }
    memcpy(b->d + b->n, data, size);
    b->n += size;
    return DACVOX_OK;
}

/* A .vox of several models under a scene graph (a colourful terrain cut into 8^3 models), with
 * a palette, and the cells it holds. */
static bytes make_input(dacvox_voxel **cells, uint64_t *count)
{
    dacvox_generator g;
    dacvox_vox_write_options wo;
    dacvox_rgba palette[256];
    bytes b = {NULL, 0, 0};
    int i;
    dacvox_generator_defaults(&g, DACVOX_GEN_TERRAIN);
    g.size = 20;
    CHECK_STATUS(dacvox_generate_voxels(&g, cells, count, NULL), DACVOX_OK);
    for (i = 0; i < 256; i++) {
        palette[i].r = (uint8_t)i;
        palette[i].g = (uint8_t)(255 - i);
        palette[i].b = (uint8_t)(i * 7);
        palette[i].a = 255;
    }
    dacvox_vox_write_options_defaults(&wo);
    wo.max_model_side = 8;
    wo.version = 200;
    CHECK_STATUS(dacvox_vox_write(*cells, (size_t)*count, palette, &wo, append, &b, NULL), DACVOX_OK);
    return b;
}

/* The pipeline; returns the first failing status (and which step in *step). */
static dacvox_status pipeline(const bytes *in, int geometry, uint32_t leaf, tu_alloc *t, dacvox_voxel **out,
                              uint64_t *out_count, int *step)
{
    dacvox_vox_options vo;
    dacvox_build_options bo;
    dacvox_blob_options o;
    dacvox_blob_read_options ro;
    dacvox_scene *sc = NULL;
    dacvox_dag *dag = NULL;
    uint32_t *w = NULL;
    size_t nw = 0;
    dacvox_error e;
    dacvox_status s;
    dacvox_vox_options_defaults(&vo);
    vo.allocator = &t->a;
    dacvox_build_options_defaults(&bo);
    bo.allocator = &t->a;
    bo.geometry_only = geometry;
    bo.leaf_side = leaf;
    dacvox_blob_options_defaults(&o);
    o.allocator = &t->a;
    dacvox_blob_read_options_defaults(&ro);
    ro.allocator = &t->a;
    *out = NULL;
    *step = 1;
    s = dacvox_vox_read_memory(in->d, in->n, &vo, &sc, &e);
    if (s == DACVOX_OK) {
        *step = 2;
        s = dacvox_dag_build_voxels(sc->voxels, (size_t)sc->num_voxels, &bo, &dag, &e);
    }
    if (s == DACVOX_OK) {
        *step = 3;
        s = dacvox_blob_encode(dag, geometry ? NULL : sc->palette, sc->materials, sc->num_materials, &o, &w, &nw, &e);
    }
    if (s == DACVOX_OK) {
        *step = 4;
        s = dacvox_blob_validate(w, nw, &e);
    }
    if (s == DACVOX_OK) {
        *step = 5;
        s = dacvox_blob_decode_voxels(w, nw, &ro, out, out_count, &e);
    }
    if (s != DACVOX_OK) CHECK(e.status == s && e.message[0] != '\0');
    dacvox_free(&t->a, w);
    dacvox_dag_destroy(dag);
    dacvox_scene_destroy(sc);
    return s;
}

static int cmp_cell(const void *a, const void *b)
{
    const dacvox_voxel *p = (const dacvox_voxel *)a, *q = (const dacvox_voxel *)b;
    if (p->x != q->x) return p->x < q->x ? -1 : 1;
    if (p->y != q->y) return p->y < q->y ? -1 : 1;
    return p->z < q->z ? -1 : p->z > q->z;
}

static void run(const bytes *in, dacvox_voxel *cells, uint64_t count, int geometry, uint32_t leaf)
{
    tu_alloc t;
    dacvox_voxel *out = NULL;
    uint64_t n = 0, total, k, i;
    int step, steps_seen = 0;
    tu_alloc_init(&t, 0);
    CHECK_STATUS(pipeline(in, geometry, leaf, &t, &out, &n, &step), DACVOX_OK);
    CHECK(n == count);
    qsort(cells, (size_t)count, sizeof *cells, cmp_cell);
    for (i = 0; out && i < n && i < count; i++) {
        CHECK_MSG(!cmp_cell(&out[i], &cells[i]) && out[i].c == (geometry ? 1 : cells[i].c), "voxel %llu",
                  (unsigned long long)i);
        if (cmp_cell(&out[i], &cells[i])) break;
    }
    dacvox_free(&t.a, out);
    CHECK(t.live == 0);
    total = t.calls;
    CHECK(total > 10);
    for (k = 1; k <= total; k++) {
        tu_alloc_init(&t, k);
        out = NULL;
        CHECK_STATUS(pipeline(in, geometry, leaf, &t, &out, &n, &step), DACVOX_ERROR_OUT_OF_MEMORY);
        CHECK(out == NULL);
        CHECK_MSG(t.live == 0, "allocation %llu of %llu (step %d): %lld blocks leaked", (unsigned long long)k,
                  (unsigned long long)total, step, (long long)t.live);
        steps_seen |= 1 << step;
    }
    /* read, build, encode and decode all allocate, so each was failed at least once */
    CHECK_MSG(steps_seen == (1 << 1 | 1 << 2 | 1 << 3 | 1 << 5), "steps 0x%x", (unsigned)steps_seen);
    printf("geometry %d leaf %u: %llu allocations, each failed once\n", geometry, (unsigned)leaf,
           (unsigned long long)total);
}

int main(void)
{
    dacvox_voxel *cells = NULL;
    uint64_t count = 0;
    bytes in = make_input(&cells, &count);
    CHECK(count > 100 && in.n > 0);
    if (in.n) {
        run(&in, cells, count, 0, 2);
        run(&in, cells, count, 1, 4);
    }
    free(in.d);
    dacvox_free(NULL, cells);
    return tu_finish("test_reliability");
}
