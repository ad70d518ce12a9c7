/* The scene's arena: many small allocations (names, properties, arrays) carved from a few
 * blocks, so a scene frees in one pass and an allocation failure leaves nothing behind. */
#include "vox_internal.h"

#include <string.h>

#define DV_ARENA_ALIGN 16u
#define DV_ARENA_BLOCK (64u * 1024u)

struct dv_arena_block {
    dv_arena_block *next;
    size_t size, used; /* bytes of data after the (aligned) header */
};

static size_t dv_arena_header(void)
{
    return (sizeof(dv_arena_block) + DV_ARENA_ALIGN - 1) & ~(size_t)(DV_ARENA_ALIGN - 1);
}

void dv_arena_init(dv_arena *ar, const dacvox_allocator *a)
{
    ar->a = a;
    ar->head = NULL;
}

static dv_arena_block *dv_arena_new_block(dv_arena *ar, size_t data_size)
{
    size_t total;
    dv_arena_block *b;
    if (!dv_add_size(dv_arena_header(), data_size, &total)) return NULL;
    b = (dv_arena_block *)dv_alloc(ar->a, total);
    if (!b) return NULL;
    b->next = NULL;
    b->size = data_size;
    b->used = 0;
    return b;
}

void *dv_arena_alloc(dv_arena *ar, size_t size)
{
    dv_arena_block *b = ar->head;
    size_t need;
    char *p;
    if (size > SIZE_MAX - DV_ARENA_ALIGN) return NULL;
    need = (size + DV_ARENA_ALIGN - 1) & ~(size_t)(DV_ARENA_ALIGN - 1);
    if (need == 0) need = DV_ARENA_ALIGN;
    if (!b || b->size - b->used < need) {
        if (need > DV_ARENA_BLOCK / 4) {
            /* A large request gets a block of its own, behind the head, so the head's
             * free space stays in use. */
            dv_arena_block *big = dv_arena_new_block(ar, need);
            if (!big) return NULL;
            big->used = need;
            if (b) {
                big->next = b->next;
                b->next = big;
            } else {
                ar->head = big;
            }
            p = (char *)big + dv_arena_header();
            memset(p, 0, need);
            return p;
        }
        b = dv_arena_new_block(ar, DV_ARENA_BLOCK);
        if (!b) return NULL;
        b->next = ar->head;
        ar->head = b;
    }
    p = (char *)b + dv_arena_header() + b->used;
    b->used += need;
    memset(p, 0, need);
    return p;
}

void *dv_arena_alloc_array(dv_arena *ar, size_t n, size_t elem)
{
    size_t bytes;
    if (!dv_mul_size(n, elem, &bytes)) return NULL;
    return dv_arena_alloc(ar, bytes);
}

char *dv_arena_strdup(dv_arena *ar, const uint8_t *s, size_t len)
{
    char *d;
    if (len == SIZE_MAX) return NULL;
    d = (char *)dv_arena_alloc(ar, len + 1);
    if (!d) return NULL;
    if (len) memcpy(d, s, len);
    d[len] = '\0';
    return d;
}

void dv_arena_free(dv_arena *ar)
{
    dv_arena_block *b = ar->head;
    while (b) {
        dv_arena_block *next = b->next;
        dv_free(ar->a, b);
        b = next;
    }
    ar->head = NULL;
}
