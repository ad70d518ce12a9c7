/* libFuzzer target for untrusted blob words: the input bytes (little-endian words; a trailing
 * partial word is dropped) go through dacvox_blob_validate. A blob that validates must then be
 * safe to use: stats, decoding (under a voxel limit), lookups at cells taken from the input and
 * around the box, a cube decode at the box's corner (each of its cells equal to its lookup), and
 * first-hit/any-hit rays and lookups through the traversal. Lookups through
 * the traversal must equal dacvox_blob_lookup, and every ray hit must be a cell of the header's
 * box with the colour dacvox_blob_lookup gives it. A blob that fails
 * validation goes through the checked traversal (DACVOX_BOUNDS_CHECK, what a GPU tracing
 * unvalidated words runs): rays and lookups must return, hits lie in the header's box, and any
 * hit agree with first hit. Any disagreement aborts. */
#include "dacvox/dacvox.h"
#include "traverse.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static uint32_t word_at(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* A few cells: the box corners and centre, and cells named by the input's first words. */
static void probe(const dacvox_traversal *tr, const uint32_t *w, size_t n, const dacvox_blob_stats *st)
{
    int32_t cells[3 * 12];
    uint8_t values[12];
    size_t k, count = 0;
    const int32_t *lo = st->bbox_min, *hi = st->bbox_max;
    for (k = 0; k < 3; k++) {
        cells[3 * count + k] = lo[k];
        cells[3 * (count + 1) + k] = hi[k];
        cells[3 * (count + 2) + k] = (int32_t)(((int64_t)lo[k] + hi[k]) / 2);
        cells[3 * (count + 3) + k] = hi[k] == INT32_MAX ? hi[k] : hi[k] + 1;
    }
    count = 4;
    for (k = 0; k + 3 <= n && count < 12; k += 3, count++) {
        cells[3 * count] = (int32_t)(lo[0] + (int32_t)(w[k] % 64u) - 8);
        cells[3 * count + 1] = (int32_t)(lo[1] + (int32_t)(w[k + 1] % 64u) - 8);
        cells[3 * count + 2] = (int32_t)(lo[2] + (int32_t)(w[k + 2] % 64u) - 8);
    }
    if (dacvox_trace_lookups(tr, cells, count, values, NULL, NULL) != DACVOX_OK) abort();
    for (k = 0; k < count; k++)
        if (values[k] != dacvox_blob_lookup(w, cells[3 * k], cells[3 * k + 1], cells[3 * k + 2])) abort();
    /* rays from outside the box towards cells, along axes and diagonals */
    for (k = 0; k < count; k++) {
        float target[3], origin[3], dir[3];
        dacvox_hit hit;
        size_t a;
        for (a = 0; a < 3; a++) {
            target[a] = (float)cells[3 * k + a] + 0.5f;
            origin[a] = (float)lo[a] - 3.0f - (float)((k + a) % 3);
            dir[a] = target[a] - origin[a];
        }
        if (k & 1) dir[k % 3] = 0.0f;
        if (dacvox_trace_first_hit(tr, origin, dir, INFINITY, &hit)) {
            /* Rays enter the DAG only inside the header's box, and lookups answer from the same
             * DAG there, so a hit is a cell of the box with the colour its lookup gives, even
             * when the box is wider than the cells (which decoding checks). */
            if (!hit.color) abort();
            for (a = 0; a < 3; a++)
                if (hit.cell[a] < lo[a] || hit.cell[a] > hi[a]) abort();
            if (hit.color != dacvox_blob_lookup(w, hit.cell[0], hit.cell[1], hit.cell[2])) abort();
            if (!dacvox_trace_any_hit(tr, origin, dir, INFINITY)) abort();
        }
    }
}

/* Header word i as an int32, 0 past the end (as the checked traversal reads it). */
static int64_t header_int(const uint32_t *w, size_t n, size_t i)
{
    uint32_t v = i < n ? w[i] : 0u;
    return v <= 0x7FFFFFFFu ? (int64_t)v : (int64_t)v - ((int64_t)1 << 32);
}

/* Words that failed validation through the checked traversal: rays from outside the header's
 * box towards cells in it picked by the input's words, and lookups of those cells. */
static void probe_checked(const uint32_t *w, size_t n)
{
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    dacvox_ray rays[8];
    dacvox_hit hits[8];
    uint8_t any[8], values[8];
    int32_t cells[3 * 8];
    uint64_t found = 0;
    dvt_buf b;
    size_t k, a;
    dv_trace_blob_checked_init(&b, level, w, n);
    for (k = 0; k < 8; k++) {
        for (a = 0; a < 3; a++) {
            int64_t lo = header_int(w, n, 13 + a), hi = header_int(w, n, 16 + a);
            uint64_t span = hi >= lo ? (uint64_t)(hi - lo) + 1 : 1;
            int64_t cell = lo + (int64_t)((n ? w[(40 + 3 * k + a) % n] : 0u) % span);
            cells[3 * k + a] = (int32_t)cell;
            rays[k].origin[a] = (float)lo - 3.0f - (float)((k + a) % 3);
            rays[k].dir[a] = (float)cell + 0.5f - rays[k].origin[a];
        }
        if (k & 1) rays[k].dir[k % 3] = 0.0f;
        rays[k].t_max = INFINITY;
    }
    dv_trace_blob_checked_first(&b, rays, 8, hits, &found);
    dv_trace_blob_checked_any(&b, rays, 8, any, &found);
    dv_trace_blob_checked_lookup(&b, cells, 8, values, &found);
    for (k = 0; k < 8; k++) {
        if (any[k] != hits[k].hit) abort();
        if (hits[k].hit)
            for (a = 0; a < 3; a++)
                if (hits[k].cell[a] < header_int(w, n, 13 + a) || hits[k].cell[a] > header_int(w, n, 16 + a)) abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t n = size / 4, i;
    uint32_t *w = (uint32_t *)malloc(n ? n * 4 : 4);
    dacvox_blob_stats st;
    dacvox_blob_read_options ro;
    dacvox_traversal tr;
    dacvox_voxel *vox = NULL;
    uint64_t count = 0;
    if (!w) return 0;
    for (i = 0; i < n; i++) w[i] = word_at(data + 4 * i);
    if (dacvox_blob_validate(w, n, NULL) != DACVOX_OK) {
        probe_checked(w, n);
        free(w);
        return 0;
    }
    if (dacvox_blob_get_stats(w, n, &st, NULL) != DACVOX_OK) abort();
    if (dacvox_traversal_init(&tr, w, n, NULL) != DACVOX_OK) abort();
    dacvox_blob_read_options_defaults(&ro);
    ro.max_voxels = (uint64_t)1 << 20;
    if (dacvox_blob_decode_voxels(w, n, &ro, &vox, &count, NULL) == DACVOX_OK) {
        uint64_t j;
        /* every decoded cell looks up as its colour (a bounded sample) */
        for (j = 0; j < count && j < 256; j++)
            if (dacvox_blob_lookup(w, vox[j].x, vox[j].y, vox[j].z) != vox[j].c) abort();
        if (count != st.voxels) abort();
    }
    dacvox_free(NULL, vox);
    {
        /* a 4^3 cube at the box's minimum corner: its cells are their lookups */
        uint8_t cube[64];
        uint64_t occupied = 0, seen = 0;
        uint32_t c;
        if (dacvox_blob_decode_cube(w, st.bbox_min[0], st.bbox_min[1], st.bbox_min[2], 4, cube, &occupied, NULL) !=
            DACVOX_OK)
            abort();
        for (c = 0; c < 64; c++) {
            int64_t x = (int64_t)st.bbox_min[0] + (c & 3), y = (int64_t)st.bbox_min[1] + ((c >> 2) & 3),
                    z = (int64_t)st.bbox_min[2] + (c >> 4);
            uint32_t want = x <= INT32_MAX && y <= INT32_MAX && z <= INT32_MAX
                                ? dacvox_blob_lookup(w, (int32_t)x, (int32_t)y, (int32_t)z)
                                : 0u;
            if (cube[c] != want) abort();
            seen += cube[c] != 0;
        }
        if (seen != occupied) abort();
    }
    probe(&tr, w, n, &st);
    free(w);
    return 0;
}
