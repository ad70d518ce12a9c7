/* Exact dedup of DAG records: open-addressing hash table over a per-level record store. The
 * 32-bit hash picks the bucket and screens candidates; a match is always confirmed word by word.
 * A slot points straight at its record, whose id sits in the word before it, so a hit costs one
 * dependent memory access after the slot. */
#include "dag.h"

#include <string.h>

#define DV_TABLE_MIN_SLOTS 256u
#define DV_TABLE_MAX_RECORDS (UINT32_MAX - 1u) /* DV_NONE is never an id */

static uint32_t hash_words(const uint32_t *w, uint32_t n)
{
    uint64_t h = 0x9E3779B97F4A7C15ull ^ n;
    uint32_t i;
    for (i = 0; i < n; i++) {
        h = (h ^ w[i]) * 0xFF51AFD7ED558CCDull;
        h ^= h >> 32;
    }
    h *= 0xC4CEB9FE1A85EC53ull;
    h ^= h >> 29;
    return (uint32_t)h;
}

/* Keys are short (at most 16 words): a plain loop beats a memcmp call. */
static inline int same_words(const uint32_t *a, const uint32_t *b, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (a[i] != b[i]) return 0;
    return 1;
}

void dv_node_table_init(dv_node_table *t, const dacvox_allocator *a)
{
    memset(t, 0, sizeof *t);
    t->a = a;
}

void dv_node_table_free(dv_node_table *t)
{
    dv_free(t->a, t->words);
    dv_free(t->a, t->start);
    dv_free(t->a, t->slots);
    dv_node_table_init(t, t->a);
}

/* Doubles the slot array, placing each entry by the hash it already stores. */
static dacvox_status table_grow_slots(dv_node_table *t)
{
    size_t cap = t->slots ? (t->slot_mask + 1) * 2 : DV_TABLE_MIN_SLOTS, mask, i;
    uint64_t *slots;
    if (cap > SIZE_MAX / sizeof(uint64_t) || cap - 1 > (size_t)UINT32_MAX * 2 + 1) return DACVOX_ERROR_LIMIT;
    slots = (uint64_t *)dv_calloc_array(t->a, cap, sizeof(uint64_t));
    if (!slots) return DACVOX_ERROR_OUT_OF_MEMORY;
    mask = cap - 1;
    if (t->slots) {
        for (i = 0; i <= t->slot_mask; i++) {
            uint64_t s = t->slots[i];
            size_t at;
            if (!s) continue;
            at = (size_t)(s >> 32) & mask;
            while (slots[at]) at = (at + 1) & mask;
            slots[at] = s;
        }
    }
    dv_free(t->a, t->slots);
    t->slots = slots;
    t->slot_mask = mask;
    return DACVOX_OK;
}

static int grow_u32(const dacvox_allocator *a, uint32_t **p, size_t len, size_t *cap, size_t need)
{
    size_t c = *cap ? *cap : 64;
    uint32_t *q;
    if (need <= *cap) return 1;
    while (c < need) c = c > SIZE_MAX / 2 ? need : c * 2;
    q = (uint32_t *)dv_realloc_array(a, *p, len, c, sizeof(uint32_t));
    if (!q) return 0;
    *p = q;
    *cap = c;
    return 1;
}

dacvox_status dv_node_table_intern(dv_node_table *t, const uint32_t *key, uint32_t n, uint32_t *id)
{
    uint32_t h = hash_words(key, n), rid;
    size_t at, rec;

    if (!t->slots || (size_t)t->count + 1 > (t->slot_mask + 1) / 2) {
        /* Keep the load at most 1/2 so probes stay short. */
        dacvox_status s = table_grow_slots(t);
        if (s != DACVOX_OK) return s;
    }
    at = h & t->slot_mask;
    for (;;) {
        uint64_t s = t->slots[at];
        if (!s) break;
        if ((uint32_t)(s >> 32) == h) {
            /* Records with equal first words have equal lengths (an inner node's mask fixes its
             * child count; leaves all have one length), so comparing n words stays inside. */
            const uint32_t *cand = t->words + (uint32_t)s;
            if (same_words(cand, key, n)) {
                *id = cand[-1];
                return DACVOX_OK;
            }
        }
        at = (at + 1) & t->slot_mask;
    }

    if (t->count >= DV_TABLE_MAX_RECORDS || t->words_len + n + 1 >= UINT32_MAX) return DACVOX_ERROR_LIMIT;
    if (!grow_u32(t->a, &t->words, t->words_len, &t->words_cap, t->words_len + n + 1) ||
        !grow_u32(t->a, &t->start, t->count ? (size_t)t->count + 1 : 0, &t->start_cap, (size_t)t->count + 2))
        return DACVOX_ERROR_OUT_OF_MEMORY;
    rid = t->count;
    t->words[t->words_len] = rid;
    rec = t->words_len + 1;
    memcpy(t->words + rec, key, n * sizeof(uint32_t));
    t->words_len = rec + n;
    t->start[rid] = (uint32_t)rec;
    t->start[rid + 1] = (uint32_t)(t->words_len + 1); /* where the next record will begin */
    t->count++;
    t->slots[at] = ((uint64_t)h << 32) | rec;
    *id = rid;
    return DACVOX_OK;
}
