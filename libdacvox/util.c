/* Allocation, errors and growable arrays shared by every module. */
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *dv_alloc(const dacvox_allocator *a, size_t size)
{
    if (size == 0) size = 1;
    if (a && a->alloc) return a->alloc(a->user, size);
    return malloc(size);
}

void *dv_alloc_array(const dacvox_allocator *a, size_t n, size_t elem)
{
    size_t bytes;
    if (!dv_mul_size(n, elem, &bytes)) return NULL;
    return dv_alloc(a, bytes);
}

void *dv_calloc_array(const dacvox_allocator *a, size_t n, size_t elem)
{
    size_t bytes;
    void *p;
    if (!dv_mul_size(n, elem, &bytes)) return NULL;
    p = dv_alloc(a, bytes);
    if (p) memset(p, 0, bytes ? bytes : 1);
    return p;
}

void dv_free(const dacvox_allocator *a, void *p)
{
    if (!p) return;
    if (a && a->free) a->free(a->user, p);
    else free(p);
}

void *dv_realloc_array(const dacvox_allocator *a, void *p, size_t old_n, size_t new_n, size_t elem)
{
    size_t bytes;
    void *q;
    if (!dv_mul_size(new_n, elem, &bytes)) return NULL;
    q = dv_alloc(a, bytes);
    if (!q) return NULL;
    if (p && old_n) memcpy(q, p, (old_n < new_n ? old_n : new_n) * elem);
    dv_free(a, p);
    return q;
}

char *dv_strdup(const dacvox_allocator *a, const char *s, size_t len)
{
    char *d;
    if (len == SIZE_MAX) return NULL;
    d = (char *)dv_alloc(a, len + 1);
    if (!d) return NULL;
    if (len) memcpy(d, s, len);
    d[len] = '\0';
    return d;
}

dacvox_status dv_error(dacvox_error *err, dacvox_status status, const char *where, uint64_t offset,
                       const char *fmt, ...)
{
    va_list ap;
    if (!err) return status;
    err->status = status;
    err->offset = offset;
    err->where[0] = '\0';
    if (where) {
        size_t n = strlen(where);
        if (n >= sizeof err->where) n = sizeof err->where - 1;
        memcpy(err->where, where, n);
        err->where[n] = '\0';
    }
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return status;
}

void dv_vec_init(dv_vec *v, size_t elem, const dacvox_allocator *a)
{
    v->data = NULL;
    v->len = v->cap = 0;
    v->elem = elem;
    v->a = a;
}

int dv_vec_reserve(dv_vec *v, size_t cap)
{
    void *q;
    if (cap <= v->cap) return 1;
    q = dv_realloc_array(v->a, v->data, v->len, cap, v->elem);
    if (!q) return 0;
    v->data = q;
    v->cap = cap;
    return 1;
}

static int dv_vec_grow(dv_vec *v, size_t extra)
{
    size_t need, cap;
    if (!dv_add_size(v->len, extra, &need)) return 0;
    if (need <= v->cap) return 1;
    cap = v->cap ? v->cap : 16;
    while (cap < need) {
        if (cap > SIZE_MAX / 2) { cap = need; break; }
        cap *= 2;
    }
    return dv_vec_reserve(v, cap);
}

void *dv_vec_push(dv_vec *v)
{
    char *slot;
    if (!dv_vec_grow(v, 1)) return NULL;
    slot = (char *)v->data + v->len * v->elem;
    memset(slot, 0, v->elem);
    v->len++;
    return slot;
}

int dv_vec_append(dv_vec *v, const void *src, size_t n)
{
    if (n == 0) return 1;
    if (!dv_vec_grow(v, n)) return 0;
    memcpy((char *)v->data + v->len * v->elem, src, n * v->elem);
    v->len += n;
    return 1;
}

void dv_vec_free(dv_vec *v)
{
    dv_free(v->a, v->data);
    v->data = NULL;
    v->len = v->cap = 0;
}

void *dv_vec_take(dv_vec *v)
{
    void *p = v->data;
    v->data = NULL;
    v->len = v->cap = 0;
    return p;
}
void dacvox_free(const dacvox_allocator *allocator, void *ptr) { dv_free(allocator, ptr); }
