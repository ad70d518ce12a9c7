/* Bounded reading of one chunk's content: every read is checked against the chunk's end,
 * and a failure names the chunk, the byte offset and what was being read. */
#include "vox_internal.h"

#include <stdio.h>
#include <string.h>

void dv_vox_cursor_init(dv_vox_cursor *c, const uint8_t *data, size_t pos, size_t end, const uint8_t id[4],
                        dacvox_error *err)
{
    int i;
    c->data = data;
    c->pos = pos;
    c->end = end;
    for (i = 0; i < 4; i++) c->id[i] = (id[i] >= 0x20 && id[i] < 0x7f) ? (char)id[i] : '?';
    c->id[4] = '\0';
    c->err = err;
}

dacvox_status dv_vox_fail(const dv_vox_cursor *c, dacvox_status status, uint64_t offset, const char *fmt, ...)
{
    char msg[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return dv_error(c->err, status, c->id, offset, "%s chunk at byte %llu: %s", c->id, (unsigned long long)offset,
                    msg);
}

static dacvox_status dv_vox_short(const dv_vox_cursor *c, const char *what, size_t need)
{
    return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, c->pos, "%s needs %zu bytes, the chunk has %zu left", what, need,
                       c->end - c->pos);
}

dacvox_status dv_vox_bytes(dv_vox_cursor *c, const char *what, size_t n, const uint8_t **p)
{
    *p = NULL; /* outputs are always set, so no caller reads an indeterminate value */
    if (c->end - c->pos < n) return dv_vox_short(c, what, n);
    *p = c->data + c->pos;
    c->pos += n;
    return DACVOX_OK;
}

dacvox_status dv_vox_u32(dv_vox_cursor *c, const char *what, uint32_t *v)
{
    const uint8_t *p;
    dacvox_status s = dv_vox_bytes(c, what, 4, &p);
    *v = s == DACVOX_OK ? dv_load_le32(p) : 0;
    return s;
}

dacvox_status dv_vox_i32(dv_vox_cursor *c, const char *what, int32_t *v)
{
    uint32_t u = 0;
    dacvox_status s = dv_vox_u32(c, what, &u);
    *v = 0;
    /* two's complement without relying on the implementation-defined conversion */
    if (s == DACVOX_OK) *v = u <= 0x7fffffffu ? (int32_t)u : -(int32_t)(0xffffffffu - u) - 1;
    return s;
}

dacvox_status dv_vox_count(dv_vox_cursor *c, const char *what, size_t min_item_bytes, uint32_t *n)
{
    size_t at = c->pos;
    int32_t v;
    dacvox_status s;
    *n = 0;
    s = dv_vox_i32(c, what, &v);
    if (s != DACVOX_OK) return s;
    if (v < 0) return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "%s is negative (%ld)", what, (long)v);
    if (min_item_bytes && (size_t)v > (c->end - c->pos) / min_item_bytes)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "%s is %ld, more than the %zu bytes left can hold", what,
                           (long)v, c->end - c->pos);
    *n = (uint32_t)v;
    return DACVOX_OK;
}

dacvox_status dv_vox_string(dv_vox_cursor *c, const char *what, dv_vox_str *s)
{
    size_t at = c->pos;
    int32_t len;
    dacvox_status st = dv_vox_i32(c, what, &len);
    if (st != DACVOX_OK) return st;
    if (len < 0) return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "%s has a negative length (%ld)", what, (long)len);
    if ((size_t)len > c->end - c->pos)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "%s of %ld bytes overruns the chunk (%zu bytes left)", what,
                           (long)len, c->end - c->pos);
    s->p = c->data + c->pos;
    s->len = (size_t)len;
    c->pos += (size_t)len;
    return DACVOX_OK;
}

dacvox_status dv_vox_dict_read(dv_vox_cursor *c, const char *what, dv_vox_dict *d)
{
    size_t start;
    uint32_t n, i;
    dacvox_status s = dv_vox_count(c, what, 8, &n);
    if (s != DACVOX_OK) return s;
    start = c->pos;
    for (i = 0; i < n; i++) {
        dv_vox_str k, v;
        if ((s = dv_vox_string(c, "dictionary key", &k)) != DACVOX_OK) return s;
        if ((s = dv_vox_string(c, "dictionary value", &v)) != DACVOX_OK) return s;
    }
    d->p = c->data + start;
    d->size = c->pos - start;
    d->count = n;
    return DACVOX_OK;
}

static dv_vox_str dv_vox_dict_str(const dv_vox_dict *d, size_t *pos)
{
    dv_vox_str s;
    s.len = dv_load_le32(d->p + *pos); /* checked by dv_vox_dict_read */
    s.p = d->p + *pos + 4;
    *pos += 4 + s.len;
    return s;
}

int dv_vox_dict_next(const dv_vox_dict *d, size_t *pos, dv_vox_str *key, dv_vox_str *value)
{
    if (*pos >= d->size) return 0;
    *key = dv_vox_dict_str(d, pos);
    *value = dv_vox_dict_str(d, pos);
    return 1;
}

int dv_vox_str_eq(dv_vox_str s, const char *z)
{
    size_t n = strlen(z);
    return s.len == n && memcmp(s.p, z, n) == 0;
}

int dv_vox_dict_get(const dv_vox_dict *d, const char *key, dv_vox_str *value)
{
    size_t pos = 0;
    dv_vox_str k, v;
    while (dv_vox_dict_next(d, &pos, &k, &v)) {
        if (dv_vox_str_eq(k, key)) {
            *value = v;
            return 1;
        }
    }
    return 0;
}

static int dv_is_space(uint8_t ch) { return ch == ' ' || ch == '\t'; }
static int dv_is_digit(uint8_t ch) { return ch >= '0' && ch <= '9'; }

int dv_vox_parse_ints(dv_vox_str s, int64_t *out, unsigned n, int64_t lo, int64_t hi)
{
    size_t i = 0;
    unsigned k;
    for (k = 0; k < n; k++) {
        int neg = 0;
        uint64_t mag = 0;
        size_t digits = 0;
        while (i < s.len && dv_is_space(s.p[i])) i++;
        if (k > 0 && i > 0 && !dv_is_space(s.p[i - 1])) return 0; /* numbers need a separator */
        if (i < s.len && (s.p[i] == '-' || s.p[i] == '+')) neg = s.p[i++] == '-';
        while (i < s.len && dv_is_digit(s.p[i])) {
            if (mag > ((uint64_t)1 << 58)) return 0; /* far beyond any coordinate */
            mag = mag * 10 + (uint64_t)(s.p[i++] - '0');
            digits++;
        }
        if (!digits) return 0;
        out[k] = neg ? -(int64_t)mag : (int64_t)mag;
        if (out[k] < lo || out[k] > hi) return 0;
    }
    while (i < s.len && dv_is_space(s.p[i])) i++;
    return i == s.len;
}

int dv_vox_parse_float(dv_vox_str s, float *out)
{
    size_t i = 0;
    int neg = 0, digits = 0, exp10 = 0, eneg = 0, e = 0;
    double mant = 0.0, scale = 1.0;
    while (i < s.len && dv_is_space(s.p[i])) i++;
    if (i < s.len && (s.p[i] == '-' || s.p[i] == '+')) neg = s.p[i++] == '-';
    while (i < s.len && dv_is_digit(s.p[i])) {
        mant = mant * 10.0 + (s.p[i++] - '0');
        digits++;
    }
    if (i < s.len && s.p[i] == '.') {
        i++;
        while (i < s.len && dv_is_digit(s.p[i])) {
            if (exp10 > -40) {
                mant = mant * 10.0 + (s.p[i] - '0');
                exp10--;
            }
            i++;
            digits++;
        }
    }
    if (!digits) return 0;
    if (i < s.len && (s.p[i] == 'e' || s.p[i] == 'E')) {
        int edigits = 0;
        i++;
        if (i < s.len && (s.p[i] == '-' || s.p[i] == '+')) eneg = s.p[i++] == '-';
        while (i < s.len && dv_is_digit(s.p[i])) {
            if (e < 1000) e = e * 10 + (s.p[i] - '0');
            i++;
            edigits++;
        }
        if (!edigits) return 0;
    }
    while (i < s.len && dv_is_space(s.p[i])) i++;
    if (i != s.len) return 0;
    exp10 += eneg ? -e : e;
    if (exp10 > 60) exp10 = 60; /* beyond float range either way */
    if (exp10 < -90) exp10 = -90;
    for (; exp10 > 0; exp10--) scale *= 10.0;
    for (; exp10 < 0; exp10++) scale /= 10.0;
    mant *= scale;
    if (mant > 3.4e38) mant = 3.4e38;
    *out = (float)(neg ? -mant : mant);
    return 1;
}
