/* The encoder: DAG -> blob words, in three phases: plan every level (which children need a
 * stored pointer, and that DAC's widths), lay the sections out (exact sizes, placement rules),
 * then write header, directory and sections and seal them with the checksums.
 * Layout: blob_layout.h, docs/FORMAT.md. */
#include "blob_internal.h"
#include "dag.h"

#include <string.h>

#define GPU_WORD_LIMIT ((uint64_t)UINT32_MAX)

typedef struct level_plan {
    const uint32_t *values; /* what the DAC stores: every child, the shared ones, or leaf masks */
    size_t count;
    uint32_t targets, shared, unique;
    uint32_t *owned_values; /* values when allocated here (shared children, leaf masks) */
    uint8_t *umasks;        /* [nodes] unique masks when the level is split, else NULL */
    dv_dac_plan plan;
    double cost;            /* the cost model's objective for this level, in bits */
    uint64_t rank_pos, urank_pos, dac_pos;
} level_plan;

typedef struct encoder {
    const dv_dag *dag;
    dacvox_blob_options o;
    level_plan lp[DACVOX_DAG_MAX_LEVELS];
    int inline_masks;
    const dacvox_rgba *palette;
    uint32_t palette_words; /* entries 0..highest colour index the cells read, 0 without palette */
    const dacvox_material *materials;
    uint32_t order[256];    /* materials stored, by palette index: indices into materials */
    uint32_t num_materials;
    uint64_t payload, palette_at, materials_at, leaves_at, leaf_words, total;
} encoder;

static uint64_t round_up(uint64_t v, uint64_t align) { return (v + align - 1) / align * align; }

static uint32_t pack_rgba(dacvox_rgba c)
{
    return (uint32_t)c.r | (uint32_t)c.g << 8 | (uint32_t)c.b << 16 | (uint32_t)c.a << 24;
}

static uint32_t float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static void free_plans(encoder *e)
{
    uint32_t k;
    for (k = 0; k < DACVOX_DAG_MAX_LEVELS; k++) {
        dv_free(e->o.allocator, e->lp[k].owned_values);
        dv_free(e->o.allocator, e->lp[k].umasks);
    }
}

static dacvox_status oom(dacvox_error *err)
{
    return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "encode", DACVOX_NO_OFFSET, "out of memory");
}

/* Marks the colour indices a lookup can return (the leaf bytes of a colour DAG; 1 for every cell
 * of a geometry-only one) and returns the highest, 0 when the DAG is empty. */
static uint32_t colours_used(const dv_dag *dag, uint8_t used[256])
{
    uint32_t c, highest = 0;
    memset(used, 0, 256);
    if (dag->geometry_only) {
        used[1] = dag->voxel_count != 0;
    } else {
        size_t b, nbytes = (size_t)dag->leaf_count * dag->leaf_bytes;
        for (b = 0; b < nbytes; b++) used[dag->leaves[b]] = 1;
    }
    for (c = 1; c < 256; c++)
        if (used[c]) highest = c;
    return highest;
}

/* Which materials to store: all given (keep_all_materials), else the non-diffuse materials of
 * colours the DAG uses (MagicaVoxel writes a MATL for every index, with stale parameters a
 * diffuse surface ignores). Checks them; orders them by palette index. */
static dacvox_status select_materials(encoder *e, const uint8_t used[256], const dacvox_material *materials,
                                      uint32_t num, dacvox_error *err)
{
    int32_t slot[256];
    uint32_t i;
    if (num && !materials)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET, "materials is NULL");
    if (num > 256)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                        "%lu materials: at most one per palette index (256)", (unsigned long)num);
    for (i = 0; i < 256; i++) slot[i] = -1;
    for (i = 0; i < num; i++) {
        const dacvox_material *m = &materials[i];
        if (m->index > 255 || (unsigned)m->type > DV_BLOB_MAT_TYPE_MAX)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                            "material %lu: index %lu or type %d out of range", (unsigned long)i,
                            (unsigned long)m->index, (int)m->type);
        if (slot[m->index] >= 0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                            "materials %ld and %lu both describe palette index %lu", (long)slot[m->index],
                            (unsigned long)i, (unsigned long)m->index);
        slot[m->index] = (int32_t)i;
    }
    e->materials = materials;
    e->num_materials = 0;
    for (i = 0; i < 256; i++) {
        const dacvox_material *m = slot[i] >= 0 ? &materials[slot[i]] : NULL;
        /* geometry-only DAGs mark colour 1, but their blobs never store materials of it */
        if (m && (e->o.keep_all_materials || (used[i] && !e->dag->geometry_only && m->type != DACVOX_MATERIAL_DIFFUSE)))
            e->order[e->num_materials++] = (uint32_t)slot[i];
    }
    return DACVOX_OK;
}

static dacvox_status plan_of(const uint32_t *values, size_t n, const dacvox_blob_options *o, dv_dac_plan *plan,
                             double *cost, dacvox_error *err)
{
    dv_dac_histogram hist;
    dv_dac_histogram_build(values, n, &hist);
    return dv_blob_choose_plan(&hist, o, plan, cost, err);
}

/* Entries of the level below referenced more than once: the canonical order numbers them
 * first (descending references), so they are the entries before the first single one. */
static uint32_t shared_targets(const uint32_t *refs, uint32_t targets)
{
    uint32_t lo = 0, hi = targets;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (refs[mid] > 1) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

/* Tries storing level k's unique children implicitly; keeps it when the cost model prefers it
 * (or the options demand it). */
static dacvox_status plan_split(encoder *e, uint32_t k, dacvox_error *err)
{
    const dv_dag *dag = e->dag;
    const dv_dag_level *lv = &dag->level[k];
    level_plan *l = &e->lp[k];
    const uint32_t *refs = k + 1 < dag->inner_levels ? dag->level[k + 1].refs : dag->leaf_refs;
    uint32_t shared = shared_targets(refs, l->targets), next_unique = shared, node, *values;
    uint8_t *umasks;
    size_t ns = 0;
    dv_dac_plan plan;
    double cost;
    dacvox_status st;
    if (shared == l->targets || e->o.unique_children == DACVOX_BLOB_NEVER) return DACVOX_OK;
    values = (uint32_t *)dv_alloc_array(e->o.allocator, l->count - (l->targets - shared), sizeof *values);
    umasks = (uint8_t *)dv_calloc_array(e->o.allocator, lv->count, 1);
    if (!values || !umasks) {
        dv_free(e->o.allocator, values);
        dv_free(e->o.allocator, umasks);
        return oom(err);
    }
    for (node = 0; node < lv->count; node++) {
        uint32_t c, at = lv->first[node];
        for (c = 0; c < 8; c++) {
            uint32_t v;
            if (!(lv->masks[node] >> c & 1u)) continue;
            v = lv->children[at++];
            if (v < shared) {
                values[ns++] = v;
                continue;
            }
            /* a single entry's index is implied by its pointer's place among the unique ones */
            if (v != next_unique++) {
                dv_free(e->o.allocator, values);
                dv_free(e->o.allocator, umasks);
                return dv_error(err, DACVOX_ERROR_INTERNAL, "encode", DACVOX_NO_OFFSET,
                                "level %lu: singly referenced entry %lu out of canonical order", (unsigned long)k,
                                (unsigned long)v);
            }
            umasks[node] |= (uint8_t)(1u << c);
        }
    }
    st = plan_of(values, ns, &e->o, &plan, &cost, err);
    /* plus the unique-mask directory's words, and its query on every child fetch */
    if (st == DACVOX_OK)
        cost += 32.0 * (double)dv_rank_words(lv->count) + e->o.read_cost * (double)l->count * DV_BLOB_RANK_READS;
    if (st != DACVOX_OK || (e->o.unique_children != DACVOX_BLOB_ALWAYS && cost >= l->cost)) {
        dv_free(e->o.allocator, values);
        dv_free(e->o.allocator, umasks);
        return st;
    }
    l->values = l->owned_values = values;
    l->count = ns;
    l->shared = shared;
    l->unique = l->targets - shared;
    l->umasks = umasks;
    l->plan = plan;
    l->cost = cost;
    return DACVOX_OK;
}

/* Geometry-only 2^3 leaves: the last level's pointers may be the leaf masks themselves. */
static dacvox_status plan_inline_masks(encoder *e, dacvox_error *err)
{
    const dv_dag *dag = e->dag;
    const dv_dag_level *lv = &dag->level[dag->inner_levels - 1];
    level_plan *l = &e->lp[dag->inner_levels - 1];
    size_t j, n = lv->first[lv->count];
    dv_dac_plan plan;
    double cost, table_cost;
    uint32_t *masks;
    dacvox_status st;
    if (!dag->geometry_only || dag->leaf_log2 != 1 || e->o.leaf_masks_inline == DACVOX_BLOB_NEVER) return DACVOX_OK;
    masks = (uint32_t *)dv_alloc_array(e->o.allocator, n, sizeof *masks);
    if (!masks) return oom(err);
    for (j = 0; j < n; j++) masks[j] = dag->leaves[lv->children[j]];
    st = plan_of(masks, n, &e->o, &plan, &cost, err);
    /* the table costs its bytes and one more read per leaf fetch */
    table_cost = l->cost + 32.0 * (double)((dag->leaf_count + 3u) / 4u) + e->o.read_cost * (double)n;
    if (st != DACVOX_OK || (e->o.leaf_masks_inline != DACVOX_BLOB_ALWAYS && cost >= table_cost)) {
        dv_free(e->o.allocator, masks);
        return st;
    }
    dv_free(e->o.allocator, l->owned_values);
    dv_free(e->o.allocator, l->umasks);
    l->umasks = NULL;
    l->values = l->owned_values = masks;
    l->count = n;
    l->targets = l->shared = 256;
    l->unique = 0;
    l->plan = plan;
    l->cost = cost;
    e->inline_masks = 1;
    return DACVOX_OK;
}

static dacvox_status plan_levels(encoder *e, dacvox_error *err)
{
    const dv_dag *dag = e->dag;
    uint32_t k;
    dacvox_status st;
    for (k = 0; k < dag->inner_levels; k++) {
        const dv_dag_level *lv = &dag->level[k];
        level_plan *l = &e->lp[k];
        l->values = lv->children;
        l->count = lv->first[lv->count];
        l->targets = l->shared = k + 1 < dag->inner_levels ? dag->level[k + 1].count : dag->leaf_count;
        l->unique = 0;
        if ((st = plan_of(l->values, l->count, &e->o, &l->plan, &l->cost, err)) != DACVOX_OK) return st;
        if ((st = plan_split(e, k, err)) != DACVOX_OK) return st;
    }
    return dag->inner_levels ? plan_inline_masks(e, err) : DACVOX_OK;
}

/* Places level k's sections from pos: its rank directories (placement rule) and its DAC (no
 * rule) in the order of `order` (0: ranks then DAC, 1: DAC first, 2: DAC between the ranks);
 * returns the end. The DAC may so fill the gap a rank directory's placement would leave. */
static uint64_t place_level(level_plan *l, uint32_t nodes, uint64_t pos, int order)
{
    uint64_t rank_words = dv_rank_words(nodes);
    if (order == 1) {
        l->dac_pos = pos;
        pos += l->plan.words;
    }
    l->rank_pos = pos = dv_blob_place_rank(pos, nodes);
    pos += rank_words;
    if (order == 2) {
        l->dac_pos = pos;
        pos += l->plan.words;
    }
    if (l->umasks) {
        l->urank_pos = pos = dv_blob_place_rank(pos, nodes);
        pos += rank_words;
    }
    if (order == 0) {
        l->dac_pos = pos;
        pos += l->plan.words;
    }
    return pos;
}

/* Places the sections: palette, materials, then per level its rank directories and its DAC
 * (in the order that wastes the fewest words), then the leaf table. */
static dacvox_status place(encoder *e, dacvox_error *err)
{
    const dv_dag *dag = e->dag;
    uint64_t pos = DV_BLOB_HEADER_WORDS + (uint64_t)dag->inner_levels * DV_BLOB_DIR_RECORD_WORDS;
    uint32_t k;
    e->payload = pos;
    if (e->palette_words) {
        e->palette_at = pos;
        pos += e->palette_words;
    }
    if (e->num_materials) {
        e->materials_at = pos;
        pos += (uint64_t)e->num_materials * DV_BLOB_MATERIAL_WORDS;
    }
    for (k = 0; k < dag->inner_levels; k++) {
        uint32_t nodes = dag->level[k].count;
        int order, best = 0;
        uint64_t end = place_level(&e->lp[k], nodes, pos, 0);
        for (order = 1; order <= (e->lp[k].umasks ? 2 : 1); order++) {
            uint64_t t = place_level(&e->lp[k], nodes, pos, order);
            if (t < end) {
                end = t;
                best = order;
            }
        }
        pos = place_level(&e->lp[k], nodes, pos, best);
    }
    if (dag->inner_levels && !e->inline_masks) {
        pos = round_up(pos, dv_blob_leaf_align(dag->leaf_bytes));
        e->leaves_at = pos;
        e->leaf_words = ((uint64_t)dag->leaf_count * dag->leaf_bytes + 3) / 4;
        pos += e->leaf_words;
    }
    if (pos > GPU_WORD_LIMIT || pos > SIZE_MAX / sizeof(uint32_t))
        return dv_error(err, DACVOX_ERROR_LIMIT, "encode", DACVOX_NO_OFFSET,
                        "the blob would take %llu words, more than the 2^32 - 1 a GPU index reaches",
                        (unsigned long long)pos);
    e->total = pos;
    return DACVOX_OK;
}

static void write_header(const encoder *e, uint32_t *w)
{
    const dv_dag *dag = e->dag;
    unsigned i;
    w[DV_BLOB_HDR_MAGIC0] = DV_BLOB_MAGIC0;
    w[DV_BLOB_HDR_MAGIC1] = DV_BLOB_MAGIC1;
    w[DV_BLOB_HDR_MAJOR] = DV_BLOB_MAJOR;
    w[DV_BLOB_HDR_MINOR] = DV_BLOB_MINOR;
    w[DV_BLOB_HDR_HEADER_WORDS] = DV_BLOB_HEADER_WORDS;
    w[DV_BLOB_HDR_TOTAL_WORDS] = (uint32_t)e->total;
    w[DV_BLOB_HDR_FLAGS] = (dag->geometry_only ? DV_BLOB_FLAG_GEOMETRY_ONLY : 0u) |
                           dag->leaf_log2 << DV_BLOB_FLAG_LEAF_LOG2_SHIFT |
                           (e->inline_masks ? DV_BLOB_FLAG_LEAF_MASKS_INLINE : 0u);
    w[DV_BLOB_HDR_LEVELS] = dag->levels;
    w[DV_BLOB_HDR_INNER_LEVELS] = dag->inner_levels;
    w[DV_BLOB_HDR_LEAF_COUNT] = e->inline_masks ? 0u : dag->leaf_count;
    if (dag->voxel_count)
        for (i = 0; i < 3; i++) {
            w[DV_BLOB_HDR_ORIGIN + i] = (uint32_t)dag->origin[i];
            w[DV_BLOB_HDR_BBOX_MIN + i] = (uint32_t)dag->bbox_min[i];
            w[DV_BLOB_HDR_BBOX_MAX + i] = (uint32_t)dag->bbox_max[i];
        }
    w[DV_BLOB_HDR_VOXELS_LO] = (uint32_t)dag->voxel_count;
    w[DV_BLOB_HDR_VOXELS_HI] = (uint32_t)(dag->voxel_count >> 32);
    w[DV_BLOB_HDR_DIR_RECORD_WORDS] = DV_BLOB_DIR_RECORD_WORDS;
    w[DV_BLOB_HDR_PAYLOAD_OFFSET] = (uint32_t)e->payload;
    w[DV_BLOB_HDR_PALETTE_OFFSET] = (uint32_t)e->palette_at;
    w[DV_BLOB_HDR_PALETTE_WORDS] = e->palette_words;
    w[DV_BLOB_HDR_MATERIALS_OFFSET] = (uint32_t)e->materials_at;
    w[DV_BLOB_HDR_MATERIAL_COUNT] = e->num_materials;
    w[DV_BLOB_HDR_MATERIAL_WORDS] = DV_BLOB_MATERIAL_WORDS;
    w[DV_BLOB_HDR_LEAVES_OFFSET] = (uint32_t)e->leaves_at;
    w[DV_BLOB_HDR_LEAVES_WORDS] = (uint32_t)e->leaf_words;
}

static void write_material(uint32_t *w, const dacvox_material *m)
{
    const float f[11] = {m->weight, m->rough, m->spec, m->ior, m->att, m->flux,
                         m->emit, m->ldr, m->metal, m->alpha, m->trans};
    unsigned i;
    w[DV_BLOB_MAT_INDEX] = m->index;
    w[DV_BLOB_MAT_TYPE] = (uint32_t)m->type;
    for (i = 0; i < 11; i++) w[DV_BLOB_MAT_WEIGHT + i] = float_bits(f[i]);
}

/* Writes the levels' rank directories and DACs and their directory records. */
static dacvox_status write_levels(const encoder *e, uint32_t *w, dacvox_error *err)
{
    const dv_dag *dag = e->dag;
    uint32_t k;
    for (k = 0; k < dag->inner_levels; k++) {
        const level_plan *l = &e->lp[k];
        uint32_t *rec = w + DV_BLOB_HEADER_WORDS + (size_t)k * DV_BLOB_DIR_RECORD_WORDS;
        dv_rank_desc rd, ud;
        dv_dac_desc dd;
        dacvox_status st;
        ud.base = 0;
        st = dv_rank_serialize(dag->level[k].masks, dag->level[k].count, w, (size_t)e->total, (size_t)l->rank_pos,
                               &rd, err);
        if (st == DACVOX_OK && l->umasks)
            st = dv_rank_serialize(l->umasks, dag->level[k].count, w, (size_t)e->total, (size_t)l->urank_pos, &ud,
                                   err);
        if (st == DACVOX_OK)
            st = dv_dac_serialize(l->values, l->count, &l->plan, w, (size_t)e->total, (size_t)l->dac_pos, &dd, err);
        if (st != DACVOX_OK) return st;
        rec[DV_BLOB_DIR_NODES] = rd.count;
        rec[DV_BLOB_DIR_POINTERS] = rd.ones;
        rec[DV_BLOB_DIR_TARGETS] = l->targets;
        rec[DV_BLOB_DIR_SHARED] = l->shared;
        rec[DV_BLOB_DIR_UNIQUE] = l->unique;
        rec[DV_BLOB_DIR_RANK_BASE] = rd.base;
        rec[DV_BLOB_DIR_UNIQUE_RANK_BASE] = ud.base;
        rec[DV_BLOB_DIR_ENCODING] = l->plan.levels > 1 ? DV_BLOB_ENCODING_DAC : DV_BLOB_ENCODING_PLAIN;
        rec[DV_BLOB_DIR_DAC_BASE] = dd.base;
        rec[DV_BLOB_DIR_DAC_WIDTHS_LO] = dd.widths_lo;
        rec[DV_BLOB_DIR_DAC_WIDTHS_HI] = dd.widths_hi;
    }
    return DACVOX_OK;
}

static dacvox_status write_blob(const encoder *e, uint32_t **words, dacvox_error *err)
{
    const dv_dag *dag = e->dag;
    uint32_t *w, i;
    dacvox_status st;
    w = (uint32_t *)dv_calloc_array(e->o.allocator, (size_t)e->total, sizeof *w);
    if (!w)
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "encode", DACVOX_NO_OFFSET,
                        "out of memory for a blob of %llu words", (unsigned long long)e->total);
    write_header(e, w);
    for (i = 0; i < e->palette_words; i++) w[e->palette_at + i] = pack_rgba(e->palette[i]);
    for (i = 0; i < e->num_materials; i++)
        write_material(w + e->materials_at + (size_t)i * DV_BLOB_MATERIAL_WORDS, &e->materials[e->order[i]]);
    if ((st = write_levels(e, w, err)) != DACVOX_OK) {
        dv_free(e->o.allocator, w);
        return st;
    }
    if (e->leaves_at) {
        size_t b, nbytes = (size_t)dag->leaf_count * dag->leaf_bytes;
        for (b = 0; b < nbytes; b++) w[e->leaves_at + b / 4] |= (uint32_t)dag->leaves[b] << (8u * (b % 4));
    }
    if (!e->o.omit_checksums) dv_blob_seal(w, (size_t)e->total);
    *words = w;
    return DACVOX_OK;
}

dacvox_status dacvox_blob_encode(const dacvox_dag *dag, const dacvox_rgba *palette, const dacvox_material *materials,
                                 uint32_t num_materials, const dacvox_blob_options *options, uint32_t **words,
                                 size_t *num_words, dacvox_error *err)
{
    encoder e;
    uint8_t used[256];
    uint32_t highest;
    dacvox_status st;
    if (words) *words = NULL;
    if (num_words) *num_words = 0;
    if (!dag || !words || !num_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET, "NULL argument");
    memset(&e, 0, sizeof e);
    e.dag = dag;
    if ((st = dv_blob_check_options(options, &e.o, err)) != DACVOX_OK) return st;
    if (dag->leaf_log2 == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                        "the blob stores 2^3 or 4^3 leaves; this DAG has unit leaves (leaf_side 1)");
    if (e.o.leaf_masks_inline == DACVOX_BLOB_ALWAYS && !(dag->geometry_only && dag->leaf_log2 == 1))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                        "inline leaf masks need a geometry-only DAG with 2^3 leaves");
    highest = colours_used(dag, used);
    if ((st = select_materials(&e, used, materials, num_materials, err)) != DACVOX_OK) return st;
    e.palette = palette || dag->geometry_only ? palette : dacvox_default_palette();
    /* entries above the highest colour a cell holds are never read: a colour blob of 12 colours
     * stores 13 words instead of 256 (entry 0, empty, keeps indexing direct) */
    e.palette_words = e.palette && highest ? highest + 1u : 0u;
    st = plan_levels(&e, err);
    if (st == DACVOX_OK) st = place(&e, err);
    if (st == DACVOX_OK) st = write_blob(&e, words, err);
    free_plans(&e);
    if (st == DACVOX_OK) *num_words = (size_t)e.total;
    return st;
}
