/* Allocation failure at every point of encode, build+encode, decode and file reading: each one
 * gives OUT_OF_MEMORY, no output, and nothing leaked; once no allocation fails, the result
 * equals the one made with malloc. */
#include "harness.h"
#include "test_blob_common.h"

#include <string.h>

static void encode_failures(const dacvox_dag *dag, const dacvox_blob_options *base, const dacvox_material *m,
                            uint32_t nm, const char *what)
{
    uint32_t *ref = NULL, *w;
    size_t nref = 0, n;
    uint64_t at;
    dacvox_error e;
    CHECK_STATUS(dacvox_blob_encode(dag, NULL, m, nm, base, &ref, &nref, &e), DACVOX_OK);
    for (at = 1;; at++) {
        tu_alloc ta;
        dacvox_blob_options o = *base;
        dacvox_status s;
        tu_alloc_init(&ta, at);
        o.allocator = &ta.a;
        w = (uint32_t *)1;
        n = 5;
        s = dacvox_blob_encode(dag, NULL, m, nm, &o, &w, &n, &e);
        CHECK_MSG(ta.live == (s == DACVOX_OK ? 1 : 0), "%s: failing allocation %llu leaks %lld blocks", what,
                  (unsigned long long)at, (long long)ta.live);
        if (s == DACVOX_OK) {
            CHECK_MSG(n == nref && memcmp(w, ref, n * 4) == 0, "%s: blob differs under a counting allocator", what);
            dacvox_free(&ta.a, w);
            CHECK(ta.live == 0);
            CHECK_MSG(at > 1, "%s: encode allocated nothing", what);
            break;
        }
        CHECK_MSG(s == DACVOX_ERROR_OUT_OF_MEMORY && w == NULL && n == 0 && e.status == s,
                  "%s: failing allocation %llu gives %s", what, (unsigned long long)at, dacvox_status_string(s));
        if (at > 64) {
            CHECK_MSG(0, "%s: still failing after 64 allocations", what);
            break;
        }
    }
    dacvox_free(NULL, ref);
}

static void decode_failures(const uint32_t *w, size_t n, const char *what)
{
    uint64_t at;
    for (at = 1;; at++) {
        tu_alloc ta;
        dacvox_blob_read_options ro;
        dacvox_voxel *v = (dacvox_voxel *)1;
        uint64_t count = 3;
        dacvox_error e;
        dacvox_status s;
        tu_alloc_init(&ta, at);
        dacvox_blob_read_options_defaults(&ro);
        ro.allocator = &ta.a;
        s = dacvox_blob_decode_voxels(w, n, &ro, &v, &count, &e);
        CHECK(ta.live == (s == DACVOX_OK ? 1 : 0));
        if (s == DACVOX_OK) {
            dacvox_free(&ta.a, v);
            break;
        }
        CHECK_MSG(s == DACVOX_ERROR_OUT_OF_MEMORY && v == NULL && count == 0, "%s: decode failing at %llu gives %s",
                  what, (unsigned long long)at, dacvox_status_string(s));
        if (at > 16) {
            CHECK_MSG(0, "%s: decode still failing after 16 allocations", what);
            break;
        }
    }
}

static void build_and_encode_failures(const dacvox_voxel *v, size_t nv)
{
    uint64_t at;
    for (at = 1;; at++) {
        tu_alloc ta;
        dacvox_build_options bo;
        dacvox_blob_options o;
        uint32_t *w = NULL;
        size_t n = 0;
        dacvox_status s;
        tu_alloc_init(&ta, at);
        dacvox_build_options_defaults(&bo);
        bo.allocator = &ta.a;
        dacvox_blob_options_defaults(&o);
        o.allocator = &ta.a;
        s = dacvox_blob_from_voxels(v, nv, NULL, &bo, &o, &w, &n, NULL);
        CHECK(ta.live == (s == DACVOX_OK ? 1 : 0));
        if (s == DACVOX_OK) {
            dacvox_free(&ta.a, w);
            break;
        }
        CHECK_MSG(s == DACVOX_ERROR_OUT_OF_MEMORY && w == NULL, "from_voxels failing at %llu gives %s",
                  (unsigned long long)at, dacvox_status_string(s));
        if (at > 2000) {
            CHECK_MSG(0, "from_voxels still failing after 2000 allocations");
            break;
        }
    }
}

static void read_file_failure(const uint32_t *w, size_t n)
{
    tu_alloc ta;
    dacvox_blob_read_options ro;
    uint32_t *back = (uint32_t *)1;
    size_t nb = 2;
    const char *path = tu_tmp_path("alloc.dacvox");
    CHECK_STATUS(dacvox_blob_write_file(path, w, n, NULL), DACVOX_OK);
    tu_alloc_init(&ta, 1);
    dacvox_blob_read_options_defaults(&ro);
    ro.allocator = &ta.a;
    CHECK_STATUS(dacvox_blob_read_file(path, &ro, &back, &nb, NULL), DACVOX_ERROR_OUT_OF_MEMORY);
    CHECK(back == NULL && nb == 0 && ta.live == 0);
    tu_alloc_init(&ta, 0);
    CHECK_STATUS(dacvox_blob_read_file(path, &ro, &back, &nb, NULL), DACVOX_OK);
    CHECK(ta.live == 1 && nb == n);
    dacvox_free(&ta.a, back);
    CHECK(ta.live == 0);
}

int main(void)
{
    tu_rng r;
    dacvox_voxel *v;
    dacvox_build_options bo;
    dacvox_blob_options o;
    dacvox_dag *colour = NULL, *geometry = NULL;
    dacvox_material m[2];
    dacvox_error e;
    uint32_t *w = NULL;
    size_t n = 0;
    tu_rng_seed(&r, 5);
    v = tb_random_voxels(&r, 600, -10, 30, 20);
    memset(m, 0, sizeof m);
    m[0].index = 3;
    m[0].type = DACVOX_MATERIAL_GLASS;
    m[1].index = 7;
    m[1].type = DACVOX_MATERIAL_METAL;
    dacvox_build_options_defaults(&bo);
    CHECK_STATUS(dacvox_dag_build_voxels(v, 600, &bo, &colour, &e), DACVOX_OK);
    bo.geometry_only = 1;
    CHECK_STATUS(dacvox_dag_build_voxels(v, 600, &bo, &geometry, &e), DACVOX_OK);
    if (colour && geometry) {
        dacvox_blob_options_defaults(&o);
        encode_failures(colour, &o, m, 2, "colour, defaults");
        o.unique_children = DACVOX_BLOB_ALWAYS;
        encode_failures(geometry, &o, NULL, 0, "geometry, unique children");
        o.unique_children = DACVOX_BLOB_AUTO;
        o.leaf_masks_inline = DACVOX_BLOB_ALWAYS;
        encode_failures(geometry, &o, NULL, 0, "geometry, inline masks");
        CHECK_STATUS(dacvox_blob_encode(colour, NULL, NULL, 0, NULL, &w, &n, &e), DACVOX_OK);
        decode_failures(w, n, "colour");
        read_file_failure(w, n);
        dacvox_free(NULL, w);
    }
    build_and_encode_failures(v, 200);
    dacvox_dag_destroy(colour);
    dacvox_dag_destroy(geometry);
    free(v);
    return tu_finish("test_blob_alloc");
}
