/* The thesis layout (unit-voxel leaves, `mask | colour << 8` headers, absolute pointers,
 * pre-order, fully deduplicated) built from a colour DAG, its DAC, and the decode of both back
 * to voxels. The layout is in baseline.h.
 *
 * Construction, in two passes so that no pointer needs patching:
 *   1. a depth-first walk in pre-order (children in increasing octant) gives every node its
 *      word offset on first visit: the next free word; a node met again keeps its offset;
 *   2. every node's words are written from the offsets of its children.
 * Identical subtrees are one DAG node (the DAG is canonical), so each is stored once. A 2^3
 * leaf of a side-2 DAG is a node whose children are unit leaves; distinct 2^3 leaves give
 * distinct nodes, and unit leaves are keyed by colour, so no further dedup is needed. */
#include "baseline.h"

#include <string.h>

#define WHERE "thesis"

typedef struct layout {
    const dv_dag *dag;
    uint32_t **offset;          /* [depths]: word offset of each node of a depth, DV_NONE until visited */
    uint32_t depths;            /* inner levels, plus the 2^3 leaves of a side-2 DAG */
    uint32_t colour[256];       /* word offset of the unit leaf of each colour, or DV_NONE */
    uint64_t next;              /* next free word */
    uint32_t inner, leaves;
    int overflow;
} layout;

/* Node header of a 2^3 colour leaf: its non-empty cells (cell x + 2y + 4z is octant c). */
static uint32_t leaf2_mask(const dv_dag *dag, uint32_t leaf)
{
    const uint8_t *rec = dag->leaves + (size_t)leaf * 8;
    uint32_t c, mask = 0;
    for (c = 0; c < 8; c++)
        if (rec[c]) mask |= 1u << c;
    return mask;
}

static uint32_t node_mask(const layout *l, uint32_t d, uint32_t id)
{
    return d < l->dag->inner_levels ? l->dag->level[d].masks[id] : leaf2_mask(l->dag, id);
}

/* Reserves words for a node on first visit; 0 when it was visited already or words ran out. */
static int reserve(layout *l, uint32_t *slot, uint32_t words)
{
    if (*slot != DV_NONE || l->overflow) return 0;
    if (l->next + words > UINT32_MAX) {
        l->overflow = 1;
        return 0;
    }
    *slot = (uint32_t)l->next;
    l->next += words;
    return 1;
}

static void visit_unit(layout *l, uint8_t c)
{
    if (reserve(l, &l->colour[c], 1)) l->leaves++;
}

/* Pass 1 below node id of depth d (depths past the inner levels are the 2^3 leaves). */
static void visit(layout *l, uint32_t d, uint32_t id)
{
    const dv_dag *dag = l->dag;
    uint32_t mask, k;
    if (d == dag->inner_levels && dag->leaf_log2 == 0) {
        visit_unit(l, dag->leaves[id]);
        return;
    }
    mask = node_mask(l, d, id);
    if (!reserve(l, &l->offset[d][id], 1 + dv_popcount32(mask))) return;
    l->inner++;
    if (d == dag->inner_levels) {
        const uint8_t *rec = dag->leaves + (size_t)id * 8;
        for (k = 0; k < 8; k++)
            if (rec[k]) visit_unit(l, rec[k]);
        return;
    }
    for (k = dag->level[d].first[id]; k < dag->level[d].first[id + 1]; k++) visit(l, d + 1, dag->level[d].children[k]);
}

/* Offset of child number k (in mask order) of node id at depth d. */
static uint32_t child_offset(const layout *l, uint32_t d, uint32_t id, uint32_t k)
{
    const dv_dag *dag = l->dag;
    uint32_t child;
    if (d == dag->inner_levels) { /* a 2^3 leaf: its k-th non-empty cell */
        const uint8_t *rec = dag->leaves + (size_t)id * 8;
        uint32_t c;
        for (c = 0; c < 8; c++)
            if (rec[c] && k-- == 0) return l->colour[rec[c]];
        return DV_NONE;
    }
    child = dag->level[d].children[dag->level[d].first[id] + k];
    if (d + 1 == dag->inner_levels && dag->leaf_log2 == 0) return l->colour[dag->leaves[child]];
    return l->offset[d + 1][child];
}

static void layout_free(layout *l, const dacvox_allocator *a)
{
    uint32_t d;
    if (l->offset)
        for (d = 0; d < l->depths; d++) dv_free(a, l->offset[d]);
    dv_free(a, l->offset);
}

static uint32_t depth_count(const dv_dag *dag, uint32_t d)
{
    return d < dag->inner_levels ? dag->level[d].count : dag->leaf_count;
}

dacvox_status dv_thesis_build(const dv_dag *dag, const dacvox_allocator *a, dv_thesis *out, dacvox_error *err)
{
    layout l;
    uint32_t *w = NULL, d, i, k, c;

    memset(out, 0, sizeof *out);
    if (!dag) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET, "NULL DAG");
    if (dag->geometry_only || dag->leaf_log2 > 1)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET,
                        "the thesis layout needs a colour DAG with leaf side 1 or 2 (got leaf side %u, %s)",
                        (unsigned)dag->leaf_side, dag->geometry_only ? "geometry" : "colour");
    if (dag->voxel_count == 0) {
        out->a = a;
        return DACVOX_OK;
    }

    memset(&l, 0, sizeof l);
    l.dag = dag;
    l.depths = dag->inner_levels + dag->leaf_log2;
    memset(l.colour, 0xFF, sizeof l.colour);
    l.offset = (uint32_t **)dv_calloc_array(a, l.depths, sizeof *l.offset);
    if (!l.offset) goto oom;
    for (d = 0; d < l.depths; d++) {
        uint32_t n = depth_count(dag, d);
        if (!(l.offset[d] = (uint32_t *)dv_alloc_array(a, n, sizeof(uint32_t)))) goto oom;
        memset(l.offset[d], 0xFF, (size_t)n * sizeof(uint32_t));
    }
    visit(&l, 0, 0);
    if (l.overflow) {
        layout_free(&l, a);
        return dv_error(err, DACVOX_ERROR_LIMIT, WHERE, DACVOX_NO_OFFSET,
                        "the thesis layout would need more than 2^32 - 1 words (its pointers are 32-bit)");
    }
    if (!(w = (uint32_t *)dv_alloc_array(a, (size_t)l.next, sizeof(uint32_t)))) goto oom;

    for (d = 0; d < l.depths; d++)
        for (i = 0; i < depth_count(dag, d); i++) {
            uint32_t p = l.offset[d][i], mask = node_mask(&l, d, i), n = dv_popcount32(mask);
            if (p == DV_NONE) { /* the DAG is canonical: every node is reachable */
                dv_free(a, w);
                layout_free(&l, a);
                return dv_error(err, DACVOX_ERROR_INTERNAL, WHERE, DACVOX_NO_OFFSET,
                                "depth %u node %u is unreachable", d, i);
            }
            w[p] = mask; /* colour 0: an inner node */
            for (k = 0; k < n; k++) w[p + 1 + k] = child_offset(&l, d, i, k);
        }
    for (c = 1; c < 256; c++)
        if (l.colour[c] != DV_NONE) w[l.colour[c]] = c << 8;

    out->a = a;
    out->words = w;
    out->word_count = (size_t)l.next;
    out->levels = dag->levels;
    memcpy(out->origin, dag->origin, sizeof out->origin);
    memcpy(out->bbox_min, dag->bbox_min, sizeof out->bbox_min);
    memcpy(out->bbox_max, dag->bbox_max, sizeof out->bbox_max);
    out->voxel_count = dag->voxel_count;
    out->inner_nodes = l.inner;
    out->leaf_nodes = l.leaves;
    layout_free(&l, a);
    return DACVOX_OK;

oom:
    layout_free(&l, a);
    return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, WHERE, DACVOX_NO_OFFSET, "out of memory building the thesis layout");
}

void dv_thesis_free(dv_thesis *t)
{
    if (!t) return;
    dv_free(t->a, t->words);
    memset(t, 0, sizeof *t);
}

uint64_t dv_thesis_bytes(const dv_thesis *t) { return 4 * ((uint64_t)t->word_count + DV_THESIS_HEADER_WORDS); }

/* ---- decode, from the array or through the DAC ---- */

typedef uint32_t (*word_fn)(const void *src, uint32_t i);

typedef struct walker {
    word_fn get;
    const void *src;
    size_t word_count;
    uint32_t levels;
    int64_t origin[3];
    dacvox_voxel *out;
    size_t n, cap;
    dacvox_error *err;
} walker;

static dacvox_status malformed(walker *wk, uint64_t word, const char *what)
{
    return dv_error(wk->err, DACVOX_ERROR_INVALID_BLOB, WHERE, 4 * word, "word %llu: %s", (unsigned long long)word,
                    what);
}

static dacvox_status walk(walker *wk, uint32_t p, uint32_t d, const int64_t r[3])
{
    uint32_t h = wk->get(wk->src, p), mask = h & 0xFFu, colour = h >> 8, c, k = 0;
    int64_t half;
    if (d == wk->levels) {
        dacvox_voxel *v;
        int64_t cell[3];
        if (mask != 0 || colour == 0 || colour > 255) return malformed(wk, p, "a unit leaf needs mask 0 and a colour 1..255");
        for (c = 0; c < 3; c++)
            if ((cell[c] = wk->origin[c] + r[c]) > INT32_MAX) return malformed(wk, p, "voxel outside the int32 range");
        if (wk->n == wk->cap) return malformed(wk, p, "more voxels than the scene holds");
        v = &wk->out[wk->n++];
        memset(v, 0, sizeof *v);
        v->x = (int32_t)cell[0];
        v->y = (int32_t)cell[1];
        v->z = (int32_t)cell[2];
        v->c = (uint8_t)colour;
        return DACVOX_OK;
    }
    if (mask == 0 || colour != 0) return malformed(wk, p, "an inner node needs a nonzero mask and colour 0");
    if ((uint64_t)p + 1 + dv_popcount32(mask) > wk->word_count) return malformed(wk, p, "pointers run past the array");
    half = (int64_t)1 << (wk->levels - 1u - d);
    for (c = 0; c < 8; c++) {
        uint32_t child;
        int64_t q[3];
        dacvox_status s;
        if (!(mask >> c & 1u)) continue;
        child = wk->get(wk->src, p + 1 + k++);
        if (child >= wk->word_count) return malformed(wk, p, "pointer past the array");
        q[0] = r[0] + (int64_t)(c & 1u) * half;
        q[1] = r[1] + (int64_t)(c >> 1 & 1u) * half;
        q[2] = r[2] + (int64_t)(c >> 2 & 1u) * half;
        if ((s = walk(wk, child, d + 1, q)) != DACVOX_OK) return s;
    }
    return DACVOX_OK;
}

static dacvox_status decode(word_fn get, const void *src, size_t word_count, uint32_t levels, const int32_t origin[3],
                            uint64_t voxel_count, const dacvox_allocator *a, dacvox_voxel **voxels, size_t *count,
                            dacvox_error *err)
{
    walker wk;
    const int64_t zero[3] = {0, 0, 0};
    dacvox_status s;
    int k;

    *voxels = NULL;
    *count = 0;
    memset(&wk, 0, sizeof wk);
    wk.get = get;
    wk.src = src;
    wk.word_count = word_count;
    wk.levels = levels;
    wk.err = err;
    for (k = 0; k < 3; k++) wk.origin[k] = origin[k];
    if (voxel_count == 0 && word_count == 0) return DACVOX_OK;
    if (word_count == 0 || word_count > UINT32_MAX || levels > DACVOX_DAG_MAX_LEVELS || voxel_count == 0 ||
        voxel_count > SIZE_MAX / sizeof(dacvox_voxel))
        return malformed(&wk, 0, "inconsistent header (levels, words, voxel count)");
    wk.cap = (size_t)voxel_count;
    if (!(wk.out = (dacvox_voxel *)dv_alloc_array(a, wk.cap, sizeof(dacvox_voxel))))
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, WHERE, DACVOX_NO_OFFSET, "out of memory for %llu voxels",
                        (unsigned long long)voxel_count);
    s = walk(&wk, 0, 0, zero);
    if (s == DACVOX_OK && wk.n != wk.cap) s = malformed(&wk, 0, "fewer voxels than the scene holds");
    if (s != DACVOX_OK) {
        dv_free(a, wk.out);
        return s;
    }
    *voxels = wk.out;
    *count = wk.n;
    return DACVOX_OK;
}

static uint32_t array_word(const void *src, uint32_t i) { return ((const dv_thesis *)src)->words[i]; }

dacvox_status dv_thesis_decode(const dv_thesis *t, const dacvox_allocator *a, dacvox_voxel **voxels, size_t *count,
                               dacvox_error *err)
{
    return decode(array_word, t, t->word_count, t->levels, t->origin, t->voxel_count, a, voxels, count, err);
}

/* ---- the thesis's DAC ---- */

/* Widths of sdsl's dac_vector<b>: b bits a level, as many levels as the longest value needs
 * (the last one clipped so the widths sum to at most 32). */
static unsigned fixed_widths(const dv_dac_histogram *h, unsigned b, uint8_t widths[DV_DAC_MAX_LEVELS])
{
    unsigned max_len = 0, levels = 0, sum = 0, len;
    for (len = 1; len <= 32; len++)
        if (h->by_length[len]) max_len = len;
    while (sum < max_len) {
        unsigned w = b < 32 - sum ? b : 32 - sum;
        if (levels == DV_DAC_MAX_LEVELS) return 0;
        widths[levels++] = (uint8_t)w;
        sum += w;
    }
    return levels;
}

dacvox_status dv_thesis_dac_build(const dv_thesis *t, unsigned fixed_width, const dacvox_allocator *a,
                                  dv_thesis_dac *out, dacvox_error *err)
{
    dv_dac_plan plan;
    dacvox_status s;

    memset(out, 0, sizeof *out);
    if (!t) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET, "NULL thesis layout");
    if (fixed_width > 32)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET,
                        "fixed width %u: widths are 1..32 (0 = optimal)", fixed_width);
    if (fixed_width == 0) {
        dv_dac_options opt;
        dv_dac_choice choice;
        dv_dac_options_defaults(&opt);
        if ((s = dv_dac_choose(t->words, t->word_count, &opt, &choice, err)) != DACVOX_OK) return s;
        plan = choice.dac;
    } else {
        dv_dac_histogram h;
        uint8_t widths[DV_DAC_MAX_LEVELS];
        unsigned levels;
        dv_dac_histogram_build(t->words, t->word_count, &h);
        levels = fixed_widths(&h, fixed_width, widths);
        if (levels == 0 && h.count > 0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, WHERE, DACVOX_NO_OFFSET,
                            "fixed width %u needs more than %d levels", fixed_width, DV_DAC_MAX_LEVELS);
        if ((s = dv_dac_plan_widths(&h, widths, levels, 0.0, &plan, err)) != DACVOX_OK) return s;
    }
    if (plan.words > SIZE_MAX / sizeof(uint32_t))
        return dv_error(err, DACVOX_ERROR_LIMIT, WHERE, DACVOX_NO_OFFSET, "DAC too large");
    if (!(out->words = (uint32_t *)dv_alloc_array(a, (size_t)plan.words, sizeof(uint32_t))))
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, WHERE, DACVOX_NO_OFFSET, "out of memory for the thesis DAC");
    s = dv_dac_serialize(t->words, t->word_count, &plan, out->words, (size_t)plan.words, 0, &out->desc, err);
    if (s != DACVOX_OK) {
        dv_free(a, out->words);
        memset(out, 0, sizeof *out);
        return s;
    }
    out->a = a;
    out->word_count = (size_t)plan.words;
    out->plan = plan;
    out->levels = t->levels;
    memcpy(out->origin, t->origin, sizeof out->origin);
    memcpy(out->bbox_min, t->bbox_min, sizeof out->bbox_min);
    memcpy(out->bbox_max, t->bbox_max, sizeof out->bbox_max);
    out->voxel_count = t->voxel_count;
    return DACVOX_OK;
}

void dv_thesis_dac_free(dv_thesis_dac *d)
{
    if (!d) return;
    dv_free(d->a, d->words);
    memset(d, 0, sizeof *d);
}

uint64_t dv_thesis_dac_bytes(const dv_thesis_dac *d)
{
    return 4 * ((uint64_t)d->word_count + DV_DAC_DESC_WORDS + DV_THESIS_HEADER_WORDS);
}

uint32_t dv_thesis_dac_word(const dv_thesis_dac *d, uint32_t i) { return dv_dac_get(d->words, d->desc, i); }

static uint32_t dac_word(const void *src, uint32_t i) { return dv_thesis_dac_word((const dv_thesis_dac *)src, i); }

dacvox_status dv_thesis_dac_decode(const dv_thesis_dac *d, const dacvox_allocator *a, dacvox_voxel **voxels,
                                   size_t *count, dacvox_error *err)
{
    return decode(dac_word, d, d->desc.count, d->levels, d->origin, d->voxel_count, a, voxels, count, err);
}
