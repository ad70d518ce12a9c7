/* Rotations. The reference is built independently of the reader's decoder: all 48 signed
 * permutation matrices are enumerated (3! permutations x 8 sign patterns) and each one's
 * _r byte is written from the bit definition of the format (bits 0-1 / 2-3: column of the
 * non-zero entry of rows 0 / 1, bits 4-6: signs of rows 0-2). Then, through the reader:
 *   - each of the 48 bytes places a model's voxels exactly where floor(M (p + 0.5 -
 *     floor(s/2)) + t), computed in floating point, says; instance->matrix/rotation agree;
 *   - every other byte 0..255 (80 malformed ones below 128, and all >= 128) is rejected;
 *   - two- and three-level nTRN chains compose as world = R1 (R2 q + t2) + t1. */
#include "harness.h"
#include "test_vox_builder.h"
#include "vox_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct ref_rot {
    int m[9];
    unsigned byte;
} ref_rot;

static ref_rot refs[48];

static void build_refs(void)
{
    static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int p, s, n = 0, row;
    for (p = 0; p < 6; p++) {
        for (s = 0; s < 8; s++) {
            ref_rot *r = &refs[n++];
            memset(r, 0, sizeof *r);
            for (row = 0; row < 3; row++) r->m[row * 3 + perms[p][row]] = (s >> row) & 1 ? -1 : 1;
            r->byte = (unsigned)perms[p][0] | (unsigned)perms[p][1] << 2 | (unsigned)s << 4;
        }
    }
}

static const ref_rot *ref_of_byte(unsigned byte)
{
    int i;
    for (i = 0; i < 48; i++)
        if (refs[i].byte == byte) return &refs[i];
    return NULL;
}

static const ref_rot *ref_of_matrix(const int *m)
{
    int i;
    for (i = 0; i < 48; i++)
        if (!memcmp(refs[i].m, m, sizeof refs[i].m)) return &refs[i];
    return NULL;
}

static void mat_mul(const int *a, const int *b, int *out)
{
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            out[i * 3 + j] = 0;
            for (k = 0; k < 3; k++) out[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
        }
}

static void mat_apply(const int *m, const double *v, double *out)
{
    int i;
    for (i = 0; i < 3; i++) out[i] = m[i * 3] * v[0] + m[i * 3 + 1] * v[1] + m[i * 3 + 2] * v[2];
}

static int cmp_voxel(const void *pa, const void *pb)
{
    const dacvox_voxel *a = (const dacvox_voxel *)pa, *b = (const dacvox_voxel *)pb;
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    if (a->y != b->y) return a->y < b->y ? -1 : 1;
    if (a->z != b->z) return a->z < b->z ? -1 : 1;
    return 0;
}

/* An asymmetric model of size 3 x 4 x 5 (odd and even sides). */
static const uint8_t model_xyzi[] = {0, 0, 0, 1, 2, 0, 0, 2, 0, 3, 0, 3, 0, 0, 4, 4, 1, 2, 3, 5, 2, 3, 4, 6};
static const uint32_t model_size[3] = {3, 4, 5};
#define MODEL_N 6

/* Reference world cells for voxels of the test model under chain levels (outermost first). */
static void reference(int levels, const int *const *m, const int (*t)[3], dacvox_voxel *out)
{
    int i, l, k;
    for (i = 0; i < MODEL_N; i++) {
        double q[3], r[3];
        for (k = 0; k < 3; k++) q[k] = model_xyzi[4 * i + k] + 0.5 - floor(model_size[k] / 2.0);
        for (l = levels - 1; l >= 0; l--) {
            mat_apply(m[l], q, r);
            for (k = 0; k < 3; k++) q[k] = r[k] + t[l][k];
        }
        out[i].x = (int32_t)floor(q[0]);
        out[i].y = (int32_t)floor(q[1]);
        out[i].z = (int32_t)floor(q[2]);
        out[i].c = model_xyzi[4 * i + 3];
        memset(out[i].reserved, 0, 3);
    }
    qsort(out, MODEL_N, sizeof *out, cmp_voxel);
}

/* Node 0 -> nGRP 1 -> levels of (nTRN -> nGRP) ... -> nTRN -> nSHP. */
static void build_chain(vb *b, int levels, const unsigned *bytes, const int (*t)[3])
{
    int l;
    int32_t id = 2;
    char r[16], tt[48];
    vb_init(b);
    vb_header(b, 200);
    vb_model(b, model_size[0], model_size[1], model_size[2], MODEL_N, model_xyzi);
    vb_trn(b, 0, 1, -1, NULL, NULL, NULL, NULL);
    vb_grp(b, 1, 1, &id);
    for (l = 0; l < levels; l++) {
        int32_t next = id + 2;
        snprintf(r, sizeof r, "%u", bytes[l]);
        snprintf(tt, sizeof tt, "%d %d %d", t[l][0], t[l][1], t[l][2]);
        vb_trn(b, id, id + 1, 0, NULL, NULL, r, tt);
        if (l + 1 < levels) vb_grp(b, id + 1, 1, &next);
        else vb_shp(b, id + 1, 0);
        id = next;
    }
    vb_finish(b);
}

static void check_chain(int levels, const unsigned *bytes, const int (*t)[3])
{
    vb b;
    dacvox_scene *s = NULL;
    dacvox_error e;
    dacvox_status st;
    const int *ms[3];
    int composed[9], tmp[9], l;
    dacvox_voxel expect[MODEL_N];
    for (l = 0; l < levels; l++) ms[l] = ref_of_byte(bytes[l])->m;
    reference(levels, ms, t, expect);
    memcpy(composed, ms[0], sizeof composed);
    for (l = 1; l < levels; l++) {
        mat_mul(composed, ms[l], tmp);
        memcpy(composed, tmp, sizeof tmp);
    }
    build_chain(&b, levels, bytes, t);
    st = dacvox_vox_read_memory(b.p, b.len, NULL, &s, &e);
    CHECK_MSG(st == DACVOX_OK, "chain %u: %s", bytes[0], st ? e.message : "");
    if (st == DACVOX_OK) {
        int k, same = 1;
        CHECK(s->num_instances == 1 && s->num_voxels == MODEL_N);
        for (k = 0; k < 9; k++) same &= s->instances[0].matrix[k] == composed[k];
        CHECK_MSG(same, "levels %d, first byte %u: composed matrix differs", levels, bytes[0]);
        CHECK_MSG(ref_of_matrix(composed) && s->instances[0].rotation == ref_of_matrix(composed)->byte,
                  "levels %d: composed rotation byte %u", levels, s->instances[0].rotation);
        if (s->num_voxels == MODEL_N)
            CHECK_MSG(!memcmp(s->voxels, expect, sizeof expect), "levels %d, bytes %u %u: voxels differ", levels,
                      bytes[0], levels > 1 ? bytes[1] : 0);
    }
    dacvox_scene_destroy(s);
    vb_free(&b);
}

static void test_every_byte(void)
{
    unsigned byte;
    int valid = 0, invalid = 0;
    static const int t[1][3] = {{5, -7, 2}};
    for (byte = 0; byte < 256; byte++) {
        const ref_rot *r = ref_of_byte(byte);
        dv_rot d;
        if (r) {
            int k, same = 1;
            valid++;
            CHECK(dv_rot_from_byte(byte, &d));
            for (k = 0; k < 9; k++) same &= d.m[k] == r->m[k];
            CHECK_MSG(same, "byte %u decodes to a different matrix", byte);
            CHECK(dv_rot_to_byte(&d) == byte);
            check_chain(1, &byte, t);
        } else {
            vb b;
            dacvox_scene *s = NULL;
            dacvox_error e;
            invalid++;
            CHECK(!dv_rot_from_byte(byte, &d));
            build_chain(&b, 1, &byte, t);
            CHECK_STATUS(dacvox_vox_read_memory(b.p, b.len, NULL, &s, &e), DACVOX_ERROR_MALFORMED);
            CHECK(s == NULL && strstr(e.message, "rotation") && !strcmp(e.where, "nTRN"));
            vb_free(&b);
        }
    }
    CHECK(valid == 48 && invalid == 208);
}

static void test_composition(void)
{
    tu_rng rng;
    int i;
    tu_rng_seed(&rng, 42);
    /* every pair of rotations, two levels */
    for (i = 0; i < 48 * 48; i++) {
        unsigned bytes[2];
        int t[2][3];
        int k;
        bytes[0] = refs[i / 48].byte;
        bytes[1] = refs[i % 48].byte;
        for (k = 0; k < 3; k++) {
            t[0][k] = (int)tu_rng_below(&rng, 41) - 20;
            t[1][k] = (int)tu_rng_below(&rng, 41) - 20;
        }
        check_chain(2, bytes, (const int(*)[3])t);
    }
    /* random three-level chains */
    for (i = 0; i < 300; i++) {
        unsigned bytes[3];
        int t[3][3];
        int l, k;
        for (l = 0; l < 3; l++) {
            bytes[l] = refs[tu_rng_below(&rng, 48)].byte;
            for (k = 0; k < 3; k++) t[l][k] = (int)tu_rng_below(&rng, 201) - 100;
        }
        check_chain(3, bytes, (const int(*)[3])t);
    }
}

int main(void)
{
    build_refs();
    test_every_byte();
    test_composition();
    return tu_finish("test_vox_rotation");
}
