/* Morton codes against a bit-by-bit loop, and the radix sort against a stable reference
 * (qsort on the key bits, ties by input position), satellites included. */
#include "harness.h"
#include "morton.h"

#include <stdlib.h>
#include <string.h>

static uint64_t naive_encode(uint32_t x, uint32_t y, uint32_t z)
{
    uint64_t code = 0;
    unsigned i;
    for (i = 0; i < 21; i++)
        code |= (uint64_t)(x >> i & 1u) << (3 * i) | (uint64_t)(y >> i & 1u) << (3 * i + 1) |
                (uint64_t)(z >> i & 1u) << (3 * i + 2);
    return code;
}

typedef struct item {
    uint64_t key;
    uint32_t sat;
    size_t pos;
} item;

static unsigned sort_lo, sort_hi;

static uint64_t field(uint64_t k)
{
    unsigned w = sort_hi - sort_lo;
    return w >= 64 ? k : (k >> sort_lo) & (((uint64_t)1 << w) - 1);
}

static int cmp_item(const void *pa, const void *pb)
{
    const item *a = (const item *)pa, *b = (const item *)pb;
    uint64_t fa = field(a->key), fb = field(b->key);
    if (fa != fb) return fa < fb ? -1 : 1;
    return a->pos < b->pos ? -1 : a->pos > b->pos ? 1 : 0;
}

static void check_sort(tu_rng *r, size_t n, unsigned lo, unsigned hi, int with_sat, uint64_t key_mask)
{
    uint64_t *keys = (uint64_t *)malloc((n + 1) * sizeof *keys), *tmp = (uint64_t *)malloc((n + 1) * sizeof *tmp), *out;
    uint32_t *sat = (uint32_t *)malloc((n + 1) * 4), *sat_tmp = (uint32_t *)malloc((n + 1) * 4), *sout;
    item *ref = (item *)malloc((n + 1) * sizeof *ref);
    size_t i;
    int in_tmp, ok = 1;
    for (i = 0; i < n; i++) {
        keys[i] = tu_rng_next(r) & key_mask;
        sat[i] = (uint32_t)i;
        ref[i].key = keys[i];
        ref[i].sat = (uint32_t)i;
        ref[i].pos = i;
    }
    sort_lo = lo;
    sort_hi = hi;
    qsort(ref, n, sizeof *ref, cmp_item);
    in_tmp = dv_radix_sort_u64(keys, tmp, with_sat ? sat : NULL, with_sat ? sat_tmp : NULL, n, lo, hi);
    out = in_tmp ? tmp : keys;
    sout = in_tmp ? sat_tmp : sat;
    for (i = 0; i < n && ok; i++) {
        ok = out[i] == ref[i].key; /* whole keys: the bits outside the range ride along */
        if (with_sat) ok = ok && sout[i] == ref[i].sat;
    }
    CHECK_MSG(ok, "n %lu bits [%u, %u) sat %d", (unsigned long)n, lo, hi, with_sat);
    free(keys);
    free(tmp);
    free(sat);
    free(sat_tmp);
    free(ref);
}

int main(void)
{
    tu_rng r;
    int i;
    uint32_t x, y, z;
    tu_rng_seed(&r, 3);
    for (i = 0; i < 200000; i++) {
        uint32_t a = (uint32_t)tu_rng_next(&r) & 0x1FFFFFu, b = (uint32_t)tu_rng_next(&r) & 0x1FFFFFu,
                 c = (uint32_t)tu_rng_next(&r) & 0x1FFFFFu;
        uint64_t code = dv_morton_encode3(a, b, c);
        CHECK(code == naive_encode(a, b, c));
        dv_morton_decode3(code, &x, &y, &z);
        CHECK(x == a && y == b && z == c);
        if (tu_failures) break;
    }
    CHECK(dv_morton_encode3(0x1FFFFF, 0x1FFFFF, 0x1FFFFF) == 0x7FFFFFFFFFFFFFFFull);
    CHECK(dv_morton_encode3(1, 0, 0) == 1 && dv_morton_encode3(0, 1, 0) == 2 && dv_morton_encode3(0, 0, 1) == 4);
    CHECK(dv_morton_spread3(0xFFE00000u) == 0); /* bits above 21 are ignored */

    check_sort(&r, 0, 0, 64, 1, UINT64_MAX);
    check_sort(&r, 1, 0, 64, 1, UINT64_MAX);
    check_sort(&r, 1000, 0, 64, 0, UINT64_MAX);
    check_sort(&r, 5000, 0, 64, 1, UINT64_MAX);
    check_sort(&r, 5000, 8, 41, 0, UINT64_MAX);
    check_sort(&r, 5000, 8, 41, 1, 0xFF00000000FFull); /* most digits constant: skipped passes */
    check_sort(&r, 5000, 32, 64, 0, 0x0000000F0000FFFFull);
    check_sort(&r, 5000, 3, 4, 1, UINT64_MAX);        /* one bit */
    check_sort(&r, 5000, 10, 10, 1, UINT64_MAX);      /* empty range: nothing moves */
    check_sort(&r, 100000, 0, 63, 1, 0x7FFFull);      /* many equal keys: stability */
    return tu_finish("test_dag_morton");
}
