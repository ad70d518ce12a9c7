/* MagicaVoxel's rotation byte: a signed permutation matrix in 7 bits. */
#include "vox_internal.h"

void dv_rot_identity(dv_rot *r)
{
    int i;
    for (i = 0; i < 9; i++) r->m[i] = (int8_t)(i % 4 == 0);
}

int dv_rot_from_byte(uint32_t byte, dv_rot *r)
{
    unsigned c0 = byte & 3u, c1 = (byte >> 2) & 3u, c2, row;
    unsigned col[3];
    if (byte > 0x7fu || c0 == 3u || c1 == 3u || c0 == c1) return 0;
    c2 = 3u - c0 - c1; /* the remaining column */
    col[0] = c0;
    col[1] = c1;
    col[2] = c2;
    for (row = 0; row < 9; row++) r->m[row] = 0;
    for (row = 0; row < 3; row++) r->m[row * 3 + col[row]] = (int8_t)(((byte >> (4 + row)) & 1u) ? -1 : 1);
    return 1;
}

uint8_t dv_rot_to_byte(const dv_rot *r)
{
    unsigned row, c, byte = 0;
    for (row = 0; row < 3; row++) {
        for (c = 0; c < 3; c++) {
            int8_t v = r->m[row * 3 + c];
            if (!v) continue;
            if (row < 2) byte |= c << (2 * row);
            if (v < 0) byte |= 1u << (4 + row);
        }
    }
    return (uint8_t)byte;
}

void dv_rot_mul(const dv_rot *a, const dv_rot *b, dv_rot *out)
{
    dv_rot t;
    int i, j, k;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            int s = 0;
            for (k = 0; k < 3; k++) s += a->m[i * 3 + k] * b->m[k * 3 + j];
            t.m[i * 3 + j] = (int8_t)s;
        }
    }
    *out = t;
}

void dv_rot_apply(const dv_rot *r, const int64_t v[3], int64_t out[3])
{
    int64_t t[3];
    int i;
    for (i = 0; i < 3; i++) t[i] = r->m[i * 3] * v[0] + r->m[i * 3 + 1] * v[1] + r->m[i * 3 + 2] * v[2];
    for (i = 0; i < 3; i++) out[i] = t[i];
}
