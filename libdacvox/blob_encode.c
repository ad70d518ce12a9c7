/* The encoder: DAG -> blob words, in three phases: plan every level's pointer encoding, lay the
 * sections out (exact sizes, alignment), then write header, directory and sections and seal
 * them with the checksums. Layout: blob_layout.h, docs/FORMAT.md. */
#include "blob_internal.h"
#include "dag.h"

#include <string.h>

#define GPU_WORD_LIMIT ((uint64_t)UINT32_MAX)

typedef struct level_plan {
    const uint32_t *values; /* the pointer sequence (the DAG's children, or leaf masks) */
    size_t count;
    uint32_t targets;       /* the bound of its values */
    dv_dac_plan plan;
    double cost;            /* the plan's cost-model objective, in bits */
    uint64_t rank_pos, dac_pos;
} level_plan;

typedef struct layout {
    uint64_t payload, palette, materials, leaves, leaf_words, total;
} layout;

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

/* Checks the materials and gives their order by palette index (order[k] = index into
 * materials, k < num). */
static dacvox_status sort_materials(const dacvox_material *materials, uint32_t num, uint32_t order[256],
                                    dacvox_error *err)
{
    int32_t slot[256];
    uint32_t i, k = 0;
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
    for (i = 0; i < 256; i++)
        if (slot[i] >= 0) order[k++] = (uint32_t)slot[i];
    return DACVOX_OK;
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

static dacvox_status plan_of(const uint32_t *values, size_t n, const dacvox_blob_options *o, dv_dac_plan *plan,
                             double *cost, dacvox_error *err)
{
    dv_dac_histogram hist;
    if (n > UINT32_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, "encode", DACVOX_NO_OFFSET,
                        "%llu pointers in one level: at most 2^32 - 1", (unsigned long long)n);
    dv_dac_histogram_build(values, n, &hist);
    return dv_blob_choose_plan(&hist, o, plan, cost, err);
}

/* Plans every level; for the last level of a geometry-only 2^3 DAG, also decides between
 * leaf indices and inline leaf masks (*masks is then the allocated mask sequence). */
static dacvox_status plan_levels(const dv_dag *dag, const dacvox_blob_options *o, level_plan *lp,
                                 uint32_t **masks, int *inline_masks, dacvox_error *err)
{
    uint32_t k, last = dag->inner_levels - 1;
    dacvox_status st;
    *masks = NULL;
    *inline_masks = 0;
    for (k = 0; k < dag->inner_levels; k++) {
        const dv_dag_level *lv = &dag->level[k];
        lp[k].values = lv->children;
        lp[k].count = lv->first[lv->count];
        lp[k].targets = k == last ? dag->leaf_count : dag->level[k + 1].count;
        if ((st = plan_of(lp[k].values, lp[k].count, o, &lp[k].plan, &lp[k].cost, err)) != DACVOX_OK) return st;
    }
    if (dag->inner_levels && dag->geometry_only && dag->leaf_log2 == 1 &&
        o->leaf_masks != DACVOX_BLOB_LEAF_MASKS_TABLE) {
        level_plan *l = &lp[last];
        dv_dac_plan plan;
        double inline_cost, table_cost;
        size_t j;
        uint32_t *m = (uint32_t *)dv_alloc_array(o->allocator, l->count, sizeof *m);
        if (!m) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "encode", DACVOX_NO_OFFSET, "out of memory");
        for (j = 0; j < l->count; j++) m[j] = dag->leaves[l->values[j]];
        st = plan_of(m, l->count, o, &plan, &inline_cost, err);
        if (st != DACVOX_OK) {
            dv_free(o->allocator, m);
            return st;
        }
        /* the table costs its bytes and one more read per leaf fetch */
        table_cost = l->cost + 32.0 * (double)((dag->leaf_count + 3u) / 4u) + o->read_cost * (double)l->count;
        if (o->leaf_masks == DACVOX_BLOB_LEAF_MASKS_INLINE || inline_cost < table_cost) {
            l->values = m;
            l->targets = 256;
            l->plan = plan;
            *masks = m;
            *inline_masks = 1;
        } else {
            dv_free(o->allocator, m);
        }
    }
    return DACVOX_OK;
}

/* Places the sections: palette, materials, then per level its rank directory (on a 16-word
 * boundary) and its pointers, then the leaf table (on a 16-word boundary). */
static dacvox_status place(const dv_dag *dag, level_plan *lp, int has_palette, uint32_t num_materials,
                           int inline_masks, layout *out, dacvox_error *err)
{
    uint64_t pos = DV_BLOB_HEADER_WORDS + (uint64_t)dag->inner_levels * DV_BLOB_DIR_RECORD_WORDS;
    uint32_t k;
    memset(out, 0, sizeof *out);
    out->payload = pos;
    if (has_palette) {
        out->palette = pos;
        pos += DV_BLOB_PALETTE_WORDS;
    }
    if (num_materials) {
        out->materials = pos;
        pos += (uint64_t)num_materials * DV_BLOB_MATERIAL_WORDS;
    }
    for (k = 0; k < dag->inner_levels; k++) {
        pos = round_up(pos, DV_BLOB_RANK_ALIGN_WORDS);
        lp[k].rank_pos = pos;
        pos += dv_rank_words(dag->level[k].count);
        lp[k].dac_pos = pos;
        pos += lp[k].plan.words;
    }
    if (dag->inner_levels && !inline_masks) {
        pos = round_up(pos, DV_BLOB_LEAVES_ALIGN_WORDS);
        out->leaves = pos;
        out->leaf_words = ((uint64_t)dag->leaf_count * dag->leaf_bytes + 3) / 4;
        pos += out->leaf_words;
    }
    if (pos > GPU_WORD_LIMIT || pos > SIZE_MAX / sizeof(uint32_t))
        return dv_error(err, DACVOX_ERROR_LIMIT, "encode", DACVOX_NO_OFFSET,
                        "the blob would take %llu words, more than the 2^32 - 1 a GPU index reaches",
                        (unsigned long long)pos);
    out->total = pos;
    return DACVOX_OK;
}

static void write_header(uint32_t *w, const dv_dag *dag, const layout *ly, uint32_t num_materials,
                         int inline_masks)
{
    unsigned i;
    w[DV_BLOB_HDR_MAGIC0] = DV_BLOB_MAGIC0;
    w[DV_BLOB_HDR_MAGIC1] = DV_BLOB_MAGIC1;
    w[DV_BLOB_HDR_MAJOR] = DV_BLOB_MAJOR;
    w[DV_BLOB_HDR_MINOR] = DV_BLOB_MINOR;
    w[DV_BLOB_HDR_HEADER_WORDS] = DV_BLOB_HEADER_WORDS;
    w[DV_BLOB_HDR_TOTAL_WORDS] = (uint32_t)ly->total;
    w[DV_BLOB_HDR_FLAGS] = (dag->geometry_only ? DV_BLOB_FLAG_GEOMETRY_ONLY : 0u) |
                           dag->leaf_log2 << DV_BLOB_FLAG_LEAF_LOG2_SHIFT |
                           (inline_masks ? DV_BLOB_FLAG_LEAF_MASKS_INLINE : 0u);
    w[DV_BLOB_HDR_LEVELS] = dag->levels;
    w[DV_BLOB_HDR_INNER_LEVELS] = dag->inner_levels;
    w[DV_BLOB_HDR_LEAF_COUNT] = inline_masks ? 0u : dag->leaf_count;
    if (dag->voxel_count)
        for (i = 0; i < 3; i++) {
            w[DV_BLOB_HDR_ORIGIN + i] = (uint32_t)dag->origin[i];
            w[DV_BLOB_HDR_BBOX_MIN + i] = (uint32_t)dag->bbox_min[i];
            w[DV_BLOB_HDR_BBOX_MAX + i] = (uint32_t)dag->bbox_max[i];
        }
    w[DV_BLOB_HDR_VOXELS_LO] = (uint32_t)dag->voxel_count;
    w[DV_BLOB_HDR_VOXELS_HI] = (uint32_t)(dag->voxel_count >> 32);
    w[DV_BLOB_HDR_DIR_OFFSET] = DV_BLOB_HEADER_WORDS;
    w[DV_BLOB_HDR_DIR_RECORD_WORDS] = DV_BLOB_DIR_RECORD_WORDS;
    w[DV_BLOB_HDR_PAYLOAD_OFFSET] = (uint32_t)ly->payload;
    w[DV_BLOB_HDR_PALETTE_OFFSET] = (uint32_t)ly->palette;
    w[DV_BLOB_HDR_PALETTE_WORDS] = ly->palette ? DV_BLOB_PALETTE_WORDS : 0u;
    w[DV_BLOB_HDR_MATERIALS_OFFSET] = (uint32_t)ly->materials;
    w[DV_BLOB_HDR_MATERIAL_COUNT] = num_materials;
    w[DV_BLOB_HDR_MATERIAL_WORDS] = DV_BLOB_MATERIAL_WORDS;
    w[DV_BLOB_HDR_LEAVES_OFFSET] = (uint32_t)ly->leaves;
    w[DV_BLOB_HDR_LEAVES_WORDS] = (uint32_t)ly->leaf_words;
}

/* Writes the levels' rank directories and pointers and their directory records. */
static dacvox_status write_levels(uint32_t *w, const dv_dag *dag, const level_plan *lp, size_t total,
                                  dacvox_error *err)
{
    uint32_t k;
    for (k = 0; k < dag->inner_levels; k++) {
        uint32_t *rec = w + DV_BLOB_HEADER_WORDS + (size_t)k * DV_BLOB_DIR_RECORD_WORDS;
        dv_rank_desc rd;
        dv_dac_desc dd;
        dacvox_status st;
        st = dv_rank_serialize(dag->level[k].masks, dag->level[k].count, w, total, (size_t)lp[k].rank_pos, &rd, err);
        if (st == DACVOX_OK)
            st = dv_dac_serialize(lp[k].values, lp[k].count, &lp[k].plan, w, total, (size_t)lp[k].dac_pos, &dd, err);
        if (st != DACVOX_OK) return st;
        rec[DV_BLOB_DIR_NODES] = rd.count;
        rec[DV_BLOB_DIR_POINTERS] = rd.ones;
        rec[DV_BLOB_DIR_TARGETS] = lp[k].targets;
        rec[DV_BLOB_DIR_ENCODING] = lp[k].plan.levels > 1 ? DV_BLOB_ENCODING_DAC : DV_BLOB_ENCODING_PLAIN;
        rec[DV_BLOB_DIR_RANK_BASE] = rd.base;
        rec[DV_BLOB_DIR_DAC_BASE] = dd.base;
        rec[DV_BLOB_DIR_DAC_WIDTHS_LO] = dd.widths_lo;
        rec[DV_BLOB_DIR_DAC_WIDTHS_HI] = dd.widths_hi;
    }
    return DACVOX_OK;
}

dacvox_status dacvox_blob_encode(const dacvox_dag *dag, const dacvox_rgba *palette, const dacvox_material *materials,
                                 uint32_t num_materials, const dacvox_blob_options *options, uint32_t **words,
                                 size_t *num_words, dacvox_error *err)
{
    dacvox_blob_options o;
    level_plan lp[DACVOX_DAG_MAX_LEVELS];
    uint32_t order[256];
    uint32_t *masks = NULL, *w, i;
    int inline_masks;
    layout ly;
    dacvox_status st;

    if (words) *words = NULL;
    if (num_words) *num_words = 0;
    if (!dag || !words || !num_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = dv_blob_check_options(options, &o, err)) != DACVOX_OK) return st;
    if (dag->leaf_log2 == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                        "the blob stores 2^3 or 4^3 leaves; this DAG has unit leaves (leaf_side 1)");
    if (o.leaf_masks == DACVOX_BLOB_LEAF_MASKS_INLINE && !(dag->geometry_only && dag->leaf_log2 == 1))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "encode", DACVOX_NO_OFFSET,
                        "inline leaf masks need a geometry-only DAG with 2^3 leaves");
    if ((st = sort_materials(materials, num_materials, order, err)) != DACVOX_OK) return st;
    if (!palette && !dag->geometry_only) palette = dacvox_default_palette();

    if ((st = plan_levels(dag, &o, lp, &masks, &inline_masks, err)) != DACVOX_OK) return st;
    st = place(dag, lp, palette != NULL, num_materials, inline_masks, &ly, err);
    if (st != DACVOX_OK) {
        dv_free(o.allocator, masks);
        return st;
    }
    w = (uint32_t *)dv_calloc_array(o.allocator, (size_t)ly.total, sizeof *w);
    if (!w) {
        dv_free(o.allocator, masks);
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "encode", DACVOX_NO_OFFSET,
                        "out of memory for a blob of %llu words", (unsigned long long)ly.total);
    }

    write_header(w, dag, &ly, num_materials, inline_masks);
    if (palette)
        for (i = 0; i < 256; i++) w[ly.palette + i] = pack_rgba(palette[i]);
    for (i = 0; i < num_materials; i++)
        write_material(w + ly.materials + (size_t)i * DV_BLOB_MATERIAL_WORDS, &materials[order[i]]);
    st = write_levels(w, dag, lp, (size_t)ly.total, err);
    dv_free(o.allocator, masks);
    if (st != DACVOX_OK) {
        dv_free(o.allocator, w);
        return st;
    }
    if (ly.leaves) {
        size_t b, nbytes = (size_t)dag->leaf_count * dag->leaf_bytes;
        for (b = 0; b < nbytes; b++) w[ly.leaves + b / 4] |= (uint32_t)dag->leaves[b] << (8u * (b % 4));
    }
    if (!o.omit_checksums) dv_blob_seal(w, (size_t)ly.total);
    *words = w;
    *num_words = (size_t)ly.total;
    return DACVOX_OK;
}
