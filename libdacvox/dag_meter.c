/* Counting allocator with a limit: what makes a build's max_memory hold and its peak known. */
#include "dag.h"

#include <stdlib.h>

/* The size header keeps the caller's block aligned for any type (C99 has no max_align_t). */
typedef union dv_meter_header {
    uint64_t size;
    long double ld;
    void *p;
    double d;
} dv_meter_header;

static void *meter_alloc(void *user, size_t size)
{
    dv_meter *m = (dv_meter *)user;
    size_t total;
    dv_meter_header *h;
    if (!dv_add_size(size, sizeof(dv_meter_header), &total)) return NULL;
    if ((uint64_t)total > m->limit || m->live > m->limit - (uint64_t)total) {
        m->refused = 1;
        return NULL;
    }
    h = (dv_meter_header *)(m->parent.alloc ? m->parent.alloc(m->parent.user, total) : malloc(total));
    if (!h) return NULL;
    h->size = (uint64_t)total;
    m->live += (uint64_t)total;
    if (m->live > m->peak) m->peak = m->live;
    return h + 1;
}

static void meter_free(void *user, void *ptr)
{
    dv_meter *m = (dv_meter *)user;
    dv_meter_header *h;
    if (!ptr) return;
    h = (dv_meter_header *)ptr - 1;
    m->live -= h->size;
    if (m->parent.alloc) m->parent.free(m->parent.user, h);
    else free(h);
}

void dv_meter_init(dv_meter *m, const dacvox_allocator *parent, uint64_t limit)
{
    m->a.alloc = meter_alloc;
    m->a.free = meter_free;
    m->a.user = m;
    m->parent.alloc = parent ? parent->alloc : NULL;
    m->parent.free = parent ? parent->free : NULL;
    m->parent.user = parent ? parent->user : NULL;
    if (!m->parent.alloc || !m->parent.free) m->parent.alloc = NULL, m->parent.free = NULL;
    m->live = m->peak = 0;
    m->limit = limit;
    m->refused = 0;
}

dacvox_status dv_meter_status(const dv_meter *m, dacvox_status status, dacvox_error *err, const char *where)
{
    if (status == DACVOX_ERROR_OUT_OF_MEMORY && m->refused)
        return dv_error(err, DACVOX_ERROR_LIMIT, where, DACVOX_NO_OFFSET,
                        "the build would need more than max_memory = %llu bytes",
                        (unsigned long long)m->limit);
    if (status == DACVOX_ERROR_OUT_OF_MEMORY)
        return dv_error(err, status, where, DACVOX_NO_OFFSET, "out of memory while building the DAG");
    return status;
}
