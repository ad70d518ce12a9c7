/* Rank directory over child masks: every node's mask and base, and every rank(8i + c),
 * against a naive prefix count; sizes, placement, limits; a level with more than 2^24 set
 * bits; validation of corrupted, truncated and random directories (run under ASan: any
 * read outside the exact-size buffers is caught). */
#include "harness.h"
#include "rank.h"
#include "util.h"

#include <stdlib.h>
#include <string.h>

#define CANARY 0xC0FFEE11u

/* Masks with a density chosen by `kind`: empty, sparse, half, dense, full, or one child. */
static void fill_masks(tu_rng *r, uint8_t *m, size_t n, unsigned kind)
{
    size_t i;
    unsigned c;
    for (i = 0; i < n; i++) {
        uint8_t v = 0;
        switch (kind % 6) {
        case 0: v = 0; break;
        case 1: for (c = 0; c < 8; c++) if (tu_rng_below(r, 8) == 0) v |= (uint8_t)(1u << c); break;
        case 2: v = (uint8_t)tu_rng_below(r, 256); break;
        case 3: for (c = 0; c < 8; c++) if (tu_rng_below(r, 8) != 0) v |= (uint8_t)(1u << c); break;
        case 4: v = 0xFF; break;
        default: v = (uint8_t)(1u << tu_rng_below(r, 8)); break;
        }
        m[i] = v;
    }
}

static unsigned naive_popcount8(uint8_t v)
{
    unsigned c, k = 0;
    for (c = 0; c < 8; c++) k += (v >> c) & 1u;
    return k;
}

/* Builds at word `pos` inside a canary-filled buffer and checks every node and bit. */
static void check_directory(const uint8_t *m, size_t n, size_t pos, int every_bit)
{
    size_t size = (size_t)dv_rank_words(n), cap = pos + size + 4, i;
    uint32_t *buf = (uint32_t *)malloc((cap ? cap : 1) * sizeof *buf);
    uint32_t expect = 0;
    dv_rank_desc d;
    dacvox_error e;
    for (i = 0; i < cap; i++) buf[i] = CANARY;
    /* one word short: refused, nothing written */
    if (size) {
        CHECK_STATUS(dv_rank_serialize(m, n, buf, pos + size - 1, pos, &d, &e), DACVOX_ERROR_BUFFER_TOO_SMALL);
        for (i = 0; i < cap; i++) CHECK(buf[i] == CANARY);
    }
    CHECK_STATUS(dv_rank_serialize(m, n, buf, pos + size, pos, &d, &e), DACVOX_OK);
    for (i = 0; i < pos; i++) CHECK(buf[i] == CANARY);
    for (i = pos + size; i < cap; i++) CHECK(buf[i] == CANARY);
    CHECK(d.base == pos && d.count == n);
    /* size bounds derived from the layout: at least the mask bytes and at most 16 words per
     * 45 nodes, then 2 trailer words */
    CHECK((size - 2) * 4 >= n && size - 2 <= (n + 44) / 45 * 16);
    for (i = 0; i < n; i++) {
        uint32_t mask, base;
        dv_rank_mask_and_base(buf, d, (uint32_t)i, &mask, &base);
        if (mask != m[i] || base != expect) {
            CHECK_MSG(0, "n=%zu node %zu: mask %u base %u, expected %u %u", n, i, mask, base, m[i], expect);
            break;
        }
        if (every_bit) {
            unsigned c, before = 0;
            for (c = 0; c < 8; c++) {
                CHECK(dv_rank_at(buf, d, (uint32_t)(8 * i + c)) == expect + before);
                before += (m[i] >> c) & 1u;
            }
        }
        expect += naive_popcount8(m[i]);
    }
    CHECK(d.ones == expect);
    CHECK_STATUS(dv_rank_validate(buf, cap, d, &e), DACVOX_OK);
    CHECK_STATUS(dv_rank_validate(buf, pos + size, d, &e), DACVOX_OK);
    free(buf);
}

static void test_small_levels(void)
{
    tu_rng r;
    uint8_t *m = (uint8_t *)malloc(5001);
    size_t n;
    tu_rng_seed(&r, 11);
    for (n = 0; n <= 5000; n++) {
        fill_masks(&r, m, n, (unsigned)n);
        check_directory(m, n, n % 19, n <= 400);
    }
    free(m);
}

/* > 2^24 set bits: random masks, and all-full masks crossing 2^24 inside a group. */
static void test_large_level(void)
{
    size_t n = 5000000, i;
    uint8_t *m = (uint8_t *)malloc(n);
    uint64_t ones = 0;
    tu_rng r;
    tu_rng_seed(&r, 99);
    fill_masks(&r, m, n, 2);
    for (i = 0; i < n; i++) ones += naive_popcount8(m[i]);
    CHECK(ones > ((uint64_t)1 << 24));
    check_directory(m, n, 5, 0);
    n = ((size_t)1 << 21) + 100; /* 8 bits each: 2^24 is reached at node 2^21, mid-group */
    memset(m, 0xFF, n);
    check_directory(m, n, 0, 0);
    free(m);
}

static void test_limits(void)
{
    uint8_t m[64];
    uint32_t buf[64];
    dv_rank_desc d;
    dacvox_error e;
    size_t i;
    memset(m, 0x5A, sizeof m);
    for (i = 0; i < 64; i++) buf[i] = CANARY;
    if (sizeof(size_t) > 4)
        CHECK_STATUS(dv_rank_serialize(m, (size_t)UINT32_MAX + 1, buf, 64, 0, &d, &e), DACVOX_ERROR_LIMIT);
    /* would end beyond word 2^32: refused before anything is written */
    CHECK_STATUS(dv_rank_serialize(m, 64, buf, SIZE_MAX, (size_t)UINT32_MAX - 3, &d, &e), DACVOX_ERROR_LIMIT);
    CHECK(e.status == DACVOX_ERROR_LIMIT && e.message[0]);
    CHECK_STATUS(dv_rank_serialize(NULL, 3, buf, 64, 0, &d, &e), DACVOX_ERROR_INVALID_ARGUMENT);
    for (i = 0; i < 64; i++) CHECK(buf[i] == CANARY);
    CHECK_STATUS(dv_rank_serialize(NULL, 0, buf, 2, 0, &d, &e), DACVOX_OK);
    CHECK(d.count == 0 && d.ones == 0 && dv_rank_words(0) == 2);
    CHECK_STATUS(dv_rank_validate(buf, 2, d, &e), DACVOX_OK);
    CHECK_STATUS(dv_rank_validate(buf, 1, d, &e), DACVOX_ERROR_INVALID_BLOB);
}

/* Reads every node of a directory that validated from an exact-size heap copy: under ASan
 * any read outside it aborts the test. */
static void read_all(const uint32_t *words, dv_rank_desc d)
{
    uint32_t i, mask, base, sum = 0;
    for (i = 0; i < d.count; i++) {
        dv_rank_mask_and_base(words, d, i, &mask, &base);
        sum += mask + base;
    }
    (void)sum;
}

static void test_corruption(void)
{
    size_t n = 1000, size = (size_t)dv_rank_words(n), i, t;
    uint8_t m[1000];
    uint32_t *good = (uint32_t *)malloc(size * sizeof *good), *bad;
    unsigned bit, accepted = 0;
    dv_rank_desc d, fd;
    dacvox_error e;
    tu_rng r;
    tu_rng_seed(&r, 5);
    fill_masks(&r, m, n, 2);
    CHECK_STATUS(dv_rank_serialize(m, n, good, size, 0, &d, &e), DACVOX_OK);

    /* every single bit flip inside the directory is caught: each mask bit feeds an anchor,
     * a relative count or the total, and every count and unused byte is checked */
    bad = (uint32_t *)malloc(size * sizeof *bad);
    for (i = 0; i < size; i++) {
        for (bit = 0; bit < 32; bit++) {
            memcpy(bad, good, size * sizeof *bad);
            bad[i] ^= 1u << bit;
            if (dv_rank_validate(bad, size, d, &e) != DACVOX_ERROR_INVALID_BLOB) {
                CHECK_MSG(0, "flip of word %zu bit %u accepted", i, bit);
            } else {
                CHECK(e.status == DACVOX_ERROR_INVALID_BLOB && e.message[0] && !strcmp(e.where, "rank"));
            }
        }
    }
    /* descriptor flips: the header repeats count and ones, so every flip is caught; were one
     * accepted, its reads must still stay inside the buffer */
    for (t = 0; t < DV_RANK_DESC_WORDS; t++) {
        for (bit = 0; bit < 32; bit++) {
            uint32_t w[DV_RANK_DESC_WORDS];
            dv_rank_desc_to_words(d, w);
            w[t] ^= 1u << bit;
            fd = dv_rank_desc_from_words(w);
            if (dv_rank_validate(good, size, fd, &e) == DACVOX_OK) {
                CHECK(t != 2);
                read_all(good, fd);
                accepted++;
            }
        }
    }
    CHECK(accepted == 0);
    /* every truncation is refused, reading only the words it is given */
    for (t = 0; t < size; t++) {
        uint32_t *cut = (uint32_t *)malloc((t ? t : 1) * sizeof *cut);
        memcpy(cut, good, t * sizeof *cut);
        CHECK_STATUS(dv_rank_validate(cut, t, d, &e), DACVOX_ERROR_INVALID_BLOB);
        free(cut);
    }
    /* random words and descriptors: never a crash, and what passes reads in bounds */
    for (t = 0; t < 20000; t++) {
        size_t len = tu_rng_below(&r, 40);
        uint32_t *junk = (uint32_t *)malloc((len ? len : 1) * sizeof *junk);
        /* mostly zero words: an all-empty directory is consistent, so some pass */
        for (i = 0; i < len; i++) junk[i] = tu_rng_below(&r, 3) ? 0 : (uint32_t)tu_rng_next(&r);
        fd.base = tu_rng_below(&r, 8);
        fd.count = tu_rng_below(&r, 100);
        fd.ones = tu_rng_below(&r, 2) ? 0 : tu_rng_below(&r, 300);
        if (fd.base + dv_rank_words(fd.count) <= len && tu_rng_below(&r, 4)) { /* reach the deeper checks */
            junk[fd.base + dv_rank_words(fd.count) - 2] = fd.count;
            junk[fd.base + dv_rank_words(fd.count) - 1] = fd.ones;
        }
        if (dv_rank_validate(junk, len, fd, &e) == DACVOX_OK) {
            read_all(junk, fd);
            accepted++;
        }
        free(junk);
    }
    CHECK(accepted > 0);
    free(bad);
    free(good);
}

int main(void)
{
    test_small_levels();
    test_large_level();
    test_limits();
    test_corruption();
    return tu_finish("test_rank");
}
