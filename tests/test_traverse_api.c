/* The traversal's public contract on hand-made cases, each expectation taken from the rules
 * in dacvox/traverse.h: arguments, refused and empty blobs, rays that start inside, on faces
 * and far away, still, tiny and huge directions, NaN and infinity, t_max, the largest scenes
 * (empty space skipped, not walked), stats that add up, single-ray calls. */
#include "dacvox/traverse.h"
#include "harness.h"
#include "traverse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A blob of the given voxels (colour, 2^3 leaves, defaults). */
static uint32_t *make_blob(const dacvox_voxel *v, size_t n, int geometry, size_t *num)
{
    dacvox_build_options bo;
    uint32_t *words = NULL;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    CHECK_STATUS(dacvox_blob_from_voxels(v, n, NULL, &bo, NULL, &words, num, NULL), DACVOX_OK);
    return words;
}

static dacvox_voxel vox(int32_t x, int32_t y, int32_t z, uint8_t c)
{
    dacvox_voxel v;
    memset(&v, 0, sizeof v);
    v.x = x;
    v.y = y;
    v.z = z;
    v.c = c;
    return v;
}

static int first(const dacvox_traversal *tr, float ox, float oy, float oz, float dx, float dy, float dz, float t_max,
                 dacvox_hit *h)
{
    const float o[3] = {ox, oy, oz}, d[3] = {dx, dy, dz};
    return dacvox_trace_first_hit(tr, o, d, t_max, h);
}

static int hit_is(const dacvox_hit *h, float t, int32_t x, int32_t y, int32_t z, int nx, int ny, int nz, uint32_t c)
{
    return h->hit == 1 && h->t == t && h->cell[0] == x && h->cell[1] == y && h->cell[2] == z && h->normal[0] == nx &&
           h->normal[1] == ny && h->normal[2] == nz && h->color == c;
}

static void test_arguments(void)
{
    dacvox_traversal tr;
    dacvox_error err;
    dacvox_ray ray;
    dacvox_hit h;
    uint8_t flag = 7;
    int32_t cell[3] = {0, 0, 0};
    uint32_t junk[64];
    memset(&ray, 0, sizeof ray);
    memset(junk, 0xAB, sizeof junk);
    CHECK_STATUS(dacvox_traversal_init(NULL, junk, 64, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    /* a refused blob leaves a zeroed traversal that answers "nothing" */
    memset(&tr, 0x55, sizeof tr);
    CHECK_STATUS(dacvox_traversal_init(&tr, junk, 64, &err), DACVOX_ERROR_NOT_BLOB);
    CHECK(tr.words == NULL && tr.num_words == 0 && tr.level[0] == 0);
    CHECK(first(&tr, 0, 0, 0, 1, 0, 0, INFINITY, &h) == 0 && h.hit == 0);
    CHECK_STATUS(dacvox_trace_first_hits(&tr, &ray, 1, &h, NULL, NULL), DACVOX_OK);
    CHECK(h.hit == 0);
    CHECK_STATUS(dacvox_trace_any_hits(&tr, &ray, 1, &flag, NULL, NULL), DACVOX_OK);
    CHECK(flag == 0);
    CHECK_STATUS(dacvox_trace_lookups(&tr, cell, 1, &flag, NULL, NULL), DACVOX_OK);
    /* NULL arrays: only with count 0 */
    CHECK_STATUS(dacvox_trace_first_hits(&tr, NULL, 0, NULL, NULL, NULL), DACVOX_OK);
    CHECK_STATUS(dacvox_trace_first_hits(&tr, NULL, 1, &h, NULL, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_trace_any_hits(&tr, &ray, 1, NULL, NULL, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_trace_lookups(&tr, NULL, 2, &flag, NULL, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(dacvox_trace_lookups(NULL, cell, 1, &flag, NULL, &err), DACVOX_ERROR_INVALID_ARGUMENT);
    CHECK(dacvox_trace_any_hit(NULL, ray.origin, ray.dir, 1.0f) == 0);
    CHECK(dacvox_trace_first_hit(NULL, ray.origin, ray.dir, 1.0f, &h) == 0 && h.hit == 0);
}

static void test_refused_and_empty(void)
{
    dacvox_voxel v[2];
    dacvox_traversal tr;
    dacvox_hit h;
    dacvox_error err;
    size_t n = 0;
    uint32_t *w;
    v[0] = vox(1, 2, 3, 9);
    w = make_blob(v, 1, 0, &n);
    if (!w) return;
    /* a flipped payload bit fails the checksum: refused */
    w[n - 1] ^= 1u;
    CHECK_STATUS(dacvox_traversal_init(&tr, w, n, &err), DACVOX_ERROR_CHECKSUM);
    CHECK(tr.words == NULL);
    w[n - 1] ^= 1u;
    CHECK_STATUS(dacvox_traversal_init(&tr, w, n, &err), DACVOX_OK);
    CHECK(tr.words == w && tr.num_words == n);
    CHECK(first(&tr, 1.5f, 2.5f, -4.0f, 0, 0, 1, INFINITY, &h) == 1 && hit_is(&h, 7.0f, 1, 2, 3, 0, 0, -1, 9));
    CHECK_STATUS(dacvox_traversal_init(&tr, w, n - 1, &err), DACVOX_ERROR_TRUNCATED);
    dacvox_free(NULL, w);

    /* the empty scene: valid, nothing to hit */
    w = make_blob(NULL, 0, 0, &n);
    if (!w) return;
    CHECK_STATUS(dacvox_traversal_init(&tr, w, n, &err), DACVOX_OK);
    CHECK(first(&tr, 0.5f, 0.5f, 0.5f, 1, 1, 1, INFINITY, &h) == 0 && h.hit == 0);
    dacvox_free(NULL, w);
}

/* A 3^3 solid cube of colour 7 at [10, 13)^3 and one voxel of colour 5 at (20, 11, 11). */
static void test_rays(void)
{
    dacvox_voxel v[28];
    dacvox_traversal tr;
    dacvox_trace_stats st;
    dacvox_hit h;
    dacvox_ray ray;
    size_t n = 0, num = 0;
    int32_t x, y, z;
    uint32_t *w;
    const float nan = (float)NAN;
    for (z = 10; z < 13; z++)
        for (y = 10; y < 13; y++)
            for (x = 10; x < 13; x++) v[n++] = vox(x, y, z, 7);
    v[n++] = vox(20, 11, 11, 5);
    w = make_blob(v, n, 0, &num);
    if (!w) return;
    CHECK_STATUS(dacvox_traversal_init(&tr, w, num, NULL), DACVOX_OK);

    /* starting inside a solid cell: t = 0, no normal, whatever the direction (even none) */
    CHECK(first(&tr, 11.5f, 11.5f, 11.5f, 0.3f, -1, 2, INFINITY, &h) && hit_is(&h, 0, 11, 11, 11, 0, 0, 0, 7));
    CHECK(first(&tr, 11.5f, 11.5f, 11.5f, 0, 0, 0, INFINITY, &h) && hit_is(&h, 0, 11, 11, 11, 0, 0, 0, 7));
    CHECK(first(&tr, 15.5f, 11.5f, 11.5f, 0, 0, 0, INFINITY, &h) == 0);
    /* a point on a face belongs to the cell above it on that axis */
    CHECK(first(&tr, 10.0f, 11.5f, 11.5f, -1, 0, 0, INFINITY, &h) && hit_is(&h, 0, 10, 11, 11, 0, 0, 0, 7));
    CHECK(first(&tr, 13.0f, 11.5f, 11.5f, -1, 0, 0, INFINITY, &h) && hit_is(&h, 0, 12, 11, 11, 1, 0, 0, 7));
    CHECK(first(&tr, 13.0f, 11.5f, 11.5f, 1, 0, 0, INFINITY, &h) && hit_is(&h, 7, 20, 11, 11, -1, 0, 0, 5));
    /* entering faces from outside, each axis and sign; t in units of d */
    CHECK(first(&tr, 5.5f, 11.5f, 11.5f, 2, 0, 0, INFINITY, &h) && hit_is(&h, 2.25f, 10, 11, 11, -1, 0, 0, 7));
    CHECK(first(&tr, 11.5f, 30.0f, 11.5f, 0, -4, 0, INFINITY, &h) && hit_is(&h, 4.25f, 11, 12, 11, 0, 1, 0, 7));
    CHECK(first(&tr, 11.5f, 11.5f, 9.0f, 0, 0, 0.5f, INFINITY, &h) && hit_is(&h, 2.0f, 11, 11, 10, 0, 0, -1, 7));
    /* a corner: crossings at equal t go x, then y, then z; the cube's corner cell is entered
     * through its z face (the last crossing) */
    CHECK(first(&tr, 9.5f, 9.5f, 9.5f, 1, 1, 1, INFINITY, &h) && hit_is(&h, 0.5f, 10, 10, 10, 0, 0, -1, 7));
    /* along y in the plane x = 13 between columns x = 12 (solid) and x = 13 (empty): x = 13 */
    CHECK(first(&tr, 13.0f, 0.5f, 11.5f, 0, 1, 0, INFINITY, &h) == 0);
    CHECK(first(&tr, 12.999999f, 0.5f, 11.5f, 0, 1, 0, INFINITY, &h) && hit_is(&h, 9.5f, 12, 10, 11, 0, -1, 0, 7));
    /* t_max: inclusive; negative misses even from inside; NaN is no limit */
    CHECK(first(&tr, 5.5f, 11.5f, 11.5f, 1, 0, 0, 4.5f, &h) && h.t == 4.5f);
    CHECK(first(&tr, 5.5f, 11.5f, 11.5f, 1, 0, 0, 4.4999f, &h) == 0);
    CHECK(first(&tr, 11.5f, 11.5f, 11.5f, 1, 0, 0, -1.0f, &h) == 0);
    CHECK(first(&tr, 5.5f, 11.5f, 11.5f, 1, 0, 0, nan, &h) == 1);
    /* NaN or infinite components miss */
    CHECK(first(&tr, nan, 11.5f, 11.5f, 1, 0, 0, INFINITY, &h) == 0);
    CHECK(first(&tr, 5.5f, 11.5f, 11.5f, (float)INFINITY, 0, 0, INFINITY, &h) == 0);
    CHECK(first(&tr, 5.5f, 11.5f, 11.5f, 1, nan, 0, INFINITY, &h) == 0);
    /* far away, tiny and huge directions: t = (plane - o) / d in float */
    CHECK(first(&tr, -1e30f, 11.5f, 11.5f, 1, 0, 0, INFINITY, &h) && hit_is(&h, 1e30f, 10, 11, 11, -1, 0, 0, 7));
    CHECK(first(&tr, 0.5f, 11.5f, 11.5f, 1e-30f, 0, 0, INFINITY, &h) &&
          hit_is(&h, (10.0f - 0.5f) * (1.0f / 1e-30f), 10, 11, 11, -1, 0, 0, 7));
    CHECK(first(&tr, 0.5f, 11.5f, 11.5f, 1e30f, 0, 0, INFINITY, &h) &&
          hit_is(&h, (10.0f - 0.5f) * (1.0f / 1e30f), 10, 11, 11, -1, 0, 0, 7));
    /* a subnormal component is still: this ray only moves in z and so meets (11, 11, 10) */
    CHECK(first(&tr, 11.5f, 11.5f, 8.5f, 1e-39f, 0, 1, INFINITY, &h) && hit_is(&h, 1.5f, 11, 11, 10, 0, 0, -1, 7));
    CHECK(first(&tr, 13.0f, 11.5f, 8.5f, -1e-39f, 0, 1, INFINITY, &h) == 0);
    CHECK(first(&tr, 13.0f, 11.5f, 8.5f, -1e-37f, 0, 1, INFINITY, &h) && hit_is(&h, 1.5f, 12, 11, 10, 0, 0, -1, 7));
    /* any hit agrees, with the same inclusive t_max */
    {
        const float o[3] = {5.5f, 11.5f, 11.5f}, d[3] = {1, 0, 0};
        CHECK(dacvox_trace_any_hit(&tr, o, d, 4.5f) == 1);
        CHECK(dacvox_trace_any_hit(&tr, o, d, 4.4999f) == 0);
    }
    /* single-ray calls accept a NULL hit */
    {
        const float o[3] = {5.5f, 11.5f, 11.5f}, d[3] = {1, 0, 0};
        CHECK(dacvox_trace_first_hit(&tr, o, d, INFINITY, NULL) == 1);
    }
    /* stats add up over calls; a ray leaving from afar costs a few steps */
    memset(&st, 0, sizeof st);
    memset(&ray, 0, sizeof ray);
    ray.origin[0] = 1e30f;
    ray.dir[0] = 1;
    ray.t_max = INFINITY;
    CHECK_STATUS(dacvox_trace_first_hits(&tr, &ray, 1, &h, &st, NULL), DACVOX_OK);
    CHECK(h.hit == 0 && st.queries == 1 && st.hits == 0 && st.steps == 0 && st.reads == 0);
    ray.origin[0] = 5.5f;
    ray.origin[1] = ray.origin[2] = 11.5f;
    CHECK_STATUS(dacvox_trace_first_hits(&tr, &ray, 1, &h, &st, NULL), DACVOX_OK);
    CHECK(h.hit == 1 && st.queries == 2 && st.hits == 1 && st.steps > 0 && st.reads > 0 && st.header_reads > 0);
    dacvox_free(NULL, w);
}

/* The largest root cube (2^21): rays across it skip the empty space in few steps. */
static void test_largest_scene(void)
{
    const int32_t far = (1 << 21) - 1;
    dacvox_voxel v[3];
    dacvox_traversal tr;
    dacvox_trace_stats st;
    dacvox_ray ray[3];
    dacvox_hit h[3];
    size_t num = 0;
    uint32_t *w;
    v[0] = vox(-7, 3, 3, 1);
    v[1] = vox(far - 7, 3, 3, 2);
    v[2] = vox(-7, far + 3, far + 3, 3);
    w = make_blob(v, 3, 0, &num);
    if (!w) return;
    CHECK_STATUS(dacvox_traversal_init(&tr, w, num, NULL), DACVOX_OK);
    CHECK(w[7] == 21); /* L */
    memset(ray, 0, sizeof ray);
    ray[0].origin[0] = -5.5f; /* along +x from just right of voxel 0 */
    ray[0].origin[1] = ray[0].origin[2] = 3.5f;
    ray[0].dir[0] = 1;
    ray[1].origin[0] = -6.5f; /* the diagonal of the yz square */
    ray[1].origin[1] = ray[1].origin[2] = 4.5f;
    ray[1].dir[1] = ray[1].dir[2] = 1;
    ray[2] = ray[1];
    ray[2].dir[0] = 1e-3f; /* the same, drifting off in x: misses everything */
    ray[0].t_max = ray[1].t_max = ray[2].t_max = INFINITY;
    memset(&st, 0, sizeof st);
    CHECK_STATUS(dacvox_trace_first_hits(&tr, ray, 3, h, &st, NULL), DACVOX_OK);
    CHECK(hit_is(&h[0], (float)far - 1.5f, far - 7, 3, 3, -1, 0, 0, 2));
    CHECK(h[1].hit == 1 && h[1].cell[0] == -7 && h[1].cell[1] == far + 3 && h[1].cell[2] == far + 3 && h[1].color == 3);
    CHECK(h[2].hit == 0);
    /* a cell by cell walk would take millions of steps */
    CHECK_MSG(st.steps < 3000, "%llu steps for 3 rays", (unsigned long long)st.steps);
    dacvox_free(NULL, w);
}

int main(void)
{
    test_arguments();
    test_refused_and_empty();
    test_rays();
    test_largest_scene();
    return tu_finish("test_traverse_api");
}
