/* A tiny .vox byte builder for the reader's tests: inputs are written as readable code
 * (chunks, dictionaries, nodes) instead of binary fixtures. Header-only, static inline so
 * each test uses what it needs. Test code: aborts on out of memory. */
#ifndef DACVOX_TEST_VOX_BUILDER_H
#define DACVOX_TEST_VOX_BUILDER_H

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct vb {
    uint8_t *p;
    size_t len, cap;
} vb;

static inline void vb_init(vb *b)
{
    b->p = NULL;
    b->len = b->cap = 0;
}

static inline void vb_free(vb *b)
{
    free(b->p);
    vb_init(b);
}

static inline void vb_raw(vb *b, const void *data, size_t n)
{
    if (b->len + n > b->cap) {
        size_t cap = b->cap ? b->cap : 256;
        uint8_t *q;
        while (cap < b->len + n) cap *= 2;
        q = (uint8_t *)realloc(b->p, cap);
        if (!q) {
            fprintf(stderr, "vb: out of memory\n");
            exit(2);
        }
        b->p = q;
        b->cap = cap;
    }
    if (n) memcpy(b->p + b->len, data, n);
    b->len += n;
}

static inline void vb_u8(vb *b, uint8_t v) { vb_raw(b, &v, 1); }

static inline void vb_u32(vb *b, uint32_t v)
{
    uint8_t q[4];
    q[0] = (uint8_t)v;
    q[1] = (uint8_t)(v >> 8);
    q[2] = (uint8_t)(v >> 16);
    q[3] = (uint8_t)(v >> 24);
    vb_raw(b, q, 4);
}

static inline void vb_i32(vb *b, int32_t v) { vb_u32(b, (uint32_t)v); }

static inline void vb_patch32(vb *b, size_t at, uint32_t v)
{
    b->p[at] = (uint8_t)v;
    b->p[at + 1] = (uint8_t)(v >> 8);
    b->p[at + 2] = (uint8_t)(v >> 16);
    b->p[at + 3] = (uint8_t)(v >> 24);
}

static inline void vb_str(vb *b, const char *s)
{
    vb_u32(b, (uint32_t)strlen(s));
    vb_raw(b, s, strlen(s));
}

/* n key/value pairs as const char * arguments; a pair whose value is NULL is left out. */
static inline void vb_dict(vb *b, int n, ...)
{
    va_list ap;
    int i, count = 0;
    va_start(ap, n);
    for (i = 0; i < n; i++) {
        (void)va_arg(ap, const char *);
        if (va_arg(ap, const char *)) count++;
    }
    va_end(ap);
    vb_u32(b, (uint32_t)count);
    va_start(ap, n);
    for (i = 0; i < n; i++) {
        const char *k = va_arg(ap, const char *);
        const char *v = va_arg(ap, const char *);
        if (!v) continue;
        vb_str(b, k);
        vb_str(b, v);
    }
    va_end(ap);
}

/* A chunk: vb_begin writes the id and placeholder sizes, vb_end fills in the content size. */
static inline size_t vb_begin(vb *b, const char *id)
{
    size_t at = b->len;
    vb_raw(b, id, 4);
    vb_u32(b, 0);
    vb_u32(b, 0);
    return at;
}

static inline void vb_end(vb *b, size_t at) { vb_patch32(b, at + 4, (uint32_t)(b->len - at - 12)); }

/* "VOX ", version and the MAIN header; vb_finish sets MAIN's children size. */
static inline void vb_header(vb *b, uint32_t version)
{
    vb_raw(b, "VOX ", 4);
    vb_u32(b, version);
    vb_begin(b, "MAIN");
}

static inline void vb_finish(vb *b) { vb_patch32(b, 16, (uint32_t)(b->len - 20)); }

/* SIZE + XYZI; xyzi holds n entries of x, y, z, c. */
static inline void vb_model(vb *b, uint32_t sx, uint32_t sy, uint32_t sz, uint32_t n, const uint8_t *xyzi)
{
    size_t at = vb_begin(b, "SIZE");
    vb_u32(b, sx);
    vb_u32(b, sy);
    vb_u32(b, sz);
    vb_end(b, at);
    at = vb_begin(b, "XYZI");
    vb_u32(b, n);
    vb_raw(b, xyzi, (size_t)n * 4);
    vb_end(b, at);
}

/* nTRN with one frame; NULL attributes are left out. */
static inline void vb_trn(vb *b, int32_t id, int32_t child, int32_t layer, const char *name, const char *hidden,
                          const char *r, const char *t)
{
    size_t at = vb_begin(b, "nTRN");
    vb_i32(b, id);
    vb_dict(b, 2, "_name", name, "_hidden", hidden);
    vb_i32(b, child);
    vb_i32(b, -1);
    vb_i32(b, layer);
    vb_u32(b, 1);
    vb_dict(b, 2, "_r", r, "_t", t);
    vb_end(b, at);
}

static inline void vb_grp(vb *b, int32_t id, uint32_t n, const int32_t *children)
{
    size_t at = vb_begin(b, "nGRP");
    uint32_t i;
    vb_i32(b, id);
    vb_dict(b, 0);
    vb_u32(b, n);
    for (i = 0; i < n; i++) vb_i32(b, children[i]);
    vb_end(b, at);
}

static inline void vb_shp(vb *b, int32_t id, int32_t model)
{
    size_t at = vb_begin(b, "nSHP");
    vb_i32(b, id);
    vb_dict(b, 0);
    vb_u32(b, 1);
    vb_i32(b, model);
    vb_dict(b, 0);
    vb_end(b, at);
}

static inline void vb_layr(vb *b, int32_t id, const char *name, const char *hidden, const char *color)
{
    size_t at = vb_begin(b, "LAYR");
    vb_i32(b, id);
    vb_dict(b, 3, "_name", name, "_hidden", hidden, "_color", color);
    vb_i32(b, -1);
    vb_end(b, at);
}

/* The usual scene graph around shapes: node 0 nTRN -> node 1 nGRP -> for each shape k an
 * nTRN (id 2 + 2k, with rotation r[k] / translation t[k], may be NULL) -> nSHP (3 + 2k). */
static inline void vb_scene(vb *b, uint32_t n, const int32_t *models, const char *const *r, const char *const *t)
{
    int32_t kids[64];
    uint32_t k;
    vb_trn(b, 0, 1, -1, NULL, NULL, NULL, NULL);
    for (k = 0; k < n && k < 64; k++) kids[k] = (int32_t)(2 + 2 * k);
    vb_grp(b, 1, n, kids);
    for (k = 0; k < n && k < 64; k++) {
        vb_trn(b, (int32_t)(2 + 2 * k), (int32_t)(3 + 2 * k), 0, NULL, NULL, r ? r[k] : NULL, t ? t[k] : NULL);
        vb_shp(b, (int32_t)(3 + 2 * k), models[k]);
    }
}

/* A small file with every chunk kind and a shared group: for the truncation and
 * allocation-failure tests. */
static inline void vb_rich(vb *b, uint32_t version)
{
    static const uint8_t m0[] = {0, 0, 0, 1, 1, 0, 0, 2, 1, 1, 1, 3, 0, 1, 0, 0};
    static const uint8_t m1[] = {2, 0, 1, 4, 0, 2, 0, 5};
    static const int32_t kids[3] = {2, 4, 6};
    int32_t k8 = 8;
    size_t at;
    int k;
    vb_init(b);
    vb_header(b, version);
    at = vb_begin(b, "PACK");
    vb_u32(b, 2);
    vb_end(b, at);
    vb_model(b, 2, 2, 2, 4, m0);
    vb_model(b, 3, 3, 2, 2, m1);
    vb_trn(b, 0, 1, -1, NULL, NULL, NULL, NULL);
    vb_grp(b, 1, 3, kids);
    vb_trn(b, 2, 3, 0, "a", NULL, "20", "1 2 3");
    vb_shp(b, 3, 0);
    vb_trn(b, 4, 7, 1, "b", "1", "40", "-4 0 0");
    vb_trn(b, 6, 7, 0, "c", NULL, NULL, "0 0 9");
    vb_grp(b, 7, 1, &k8);
    vb_trn(b, 8, 9, 0, "d", NULL, "98", NULL);
    vb_shp(b, 9, 1);
    vb_layr(b, 0, "base", NULL, "1 2 3");
    vb_layr(b, 1, "off", "1", NULL);
    at = vb_begin(b, "RGBA");
    for (k = 0; k < 1024; k++) vb_u8(b, (uint8_t)(k * 5));
    vb_end(b, at);
    for (k = 1; k <= 3; k++) {
        at = vb_begin(b, "MATL");
        vb_i32(b, k);
        vb_dict(b, 3, "_type", "_glass", "_rough", "0.5", "_ior", "1.3");
        vb_end(b, at);
    }
    at = vb_begin(b, "MATT");
    vb_i32(b, 9);
    vb_i32(b, 1);
    vb_u32(b, 0x3f000000u);
    vb_u32(b, 2);
    vb_u32(b, 0x3e800000u);
    vb_end(b, at);
    at = vb_begin(b, "IMAP");
    for (k = 0; k < 256; k++) vb_u8(b, (uint8_t)k);
    vb_end(b, at);
    at = vb_begin(b, "NOTE");
    vb_u32(b, 1);
    vb_str(b, "note");
    vb_end(b, at);
    at = vb_begin(b, "rOBJ");
    vb_dict(b, 1, "_type", "_bg");
    vb_end(b, at);
    vb_finish(b);
}

#endif
