/* MagicaVoxel .vox writer: a voxel stream in world cells becomes
 *     MAIN { (SIZE XYZI)* [nTRN nGRP (nTRN nSHP)* LAYR] [RGBA] MATL* }
 * The extent is cut into a grid of cubes of side max_model_side (origin: the bbox minimum);
 * every non-empty cube is one model whose SIZE is its voxels' tight bounding box, min corner
 * m. The reader maps model voxel p to floor(p + 0.5 - floor(s/2) + t), which is p + m exactly
 * when t = m + floor(s/2), for even and odd s alike. Without a scene graph a single model is
 * centred (t = 0), so the graph is left out only when m == -floor(s/2) already.
 *
 * Memory: one 4-byte XYZI record per input voxel (the models' payloads, bucketed by model in
 * two passes), a hash table of models sized by min(voxels, grid cubes), one occupancy bitmap
 * of at most 256^3 bits for the duplicate check, and a 64 KiB output buffer. The whole file
 * is sized first (a dry run of the same emitter), so MAIN's size is known before any byte. */
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VW_MAX_SIDE 256u
#define VW_OUT_BUFFER 65536u
#define VW_NO_MODEL UINT32_MAX
/* A chunk size is a signed 32-bit field in the format. */
#define VW_MAX_CHUNK_BYTES 0x7FFFFFFFull

typedef struct vw_model {
    uint32_t cube[3];       /* position in the grid of model cubes */
    int32_t lo[3], hi[3];   /* tight bounding box of its voxels, world cells, inclusive */
    size_t count;           /* voxels */
    size_t start;           /* first XYZI record in the bucket array */
    size_t placed;          /* records placed so far */
} vw_model;

/* Byte sink: counts only (dry run) or buffers and forwards to the caller's callback. */
typedef struct vw_out {
    int dry_run;
    dacvox_write_fn write;
    void *user;
    uint8_t *buf;
    size_t used;
    uint64_t total;
    dacvox_status failed; /* the first status the callback returned */
} vw_out;

typedef struct vw_job {
    const dacvox_voxel *voxels;
    size_t count;
    const dacvox_rgba *palette;       /* NULL: no RGBA chunk (the reader's default palette) */
    const dacvox_material *materials; /* MATL chunks */
    uint32_t num_materials;
    uint32_t version;
    uint32_t side;
    const dacvox_allocator *a;
    int64_t bmin[3], bmax[3];
    vw_model *models;
    uint32_t num_models;
    uint8_t *xyzi;                    /* count records of x, y, z, c (model-local) */
    int scene_graph;
} vw_job;

void dacvox_vox_write_options_defaults(dacvox_vox_write_options *options)
{
    if (!options) return;
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
    options->allocator = NULL;
    options->version = 150;
    options->max_model_side = VW_MAX_SIDE;
}

/* ---- output ---- */

static dacvox_status out_flush(vw_out *o)
{
    dacvox_status s;
    if (o->dry_run || o->used == 0) return DACVOX_OK;
    s = o->write(o->user, o->buf, o->used);
    o->used = 0;
    if (s != DACVOX_OK && o->failed == DACVOX_OK) o->failed = s;
    return s;
}

static dacvox_status out_bytes(vw_out *o, const void *data, size_t size)
{
    dacvox_status s;
    o->total += size;
    if (o->dry_run || size == 0) return DACVOX_OK;
    if (size > VW_OUT_BUFFER - o->used) {
        if ((s = out_flush(o)) != DACVOX_OK) return s;
        if (size >= VW_OUT_BUFFER) { /* large payloads (XYZI) go straight through */
            s = o->write(o->user, data, size);
            if (s != DACVOX_OK && o->failed == DACVOX_OK) o->failed = s;
            return s;
        }
    }
    memcpy(o->buf + o->used, data, size);
    o->used += size;
    return DACVOX_OK;
}

static dacvox_status out_u32(vw_out *o, uint32_t v)
{
    uint8_t b[4];
    dv_store_le32(b, v);
    return out_bytes(o, b, 4);
}

static dacvox_status out_i32(vw_out *o, int32_t v) { return out_u32(o, (uint32_t)v); }

static dacvox_status out_chunk(vw_out *o, const char id[4], uint64_t content, uint64_t children)
{
    dacvox_status s;
    if ((s = out_bytes(o, id, 4)) != DACVOX_OK) return s;
    if ((s = out_u32(o, (uint32_t)content)) != DACVOX_OK) return s;
    return out_u32(o, (uint32_t)children);
}

static dacvox_status out_string(vw_out *o, const char *str)
{
    size_t n = strlen(str);
    dacvox_status s = out_u32(o, (uint32_t)n);
    return s != DACVOX_OK ? s : out_bytes(o, str, n);
}

static uint64_t string_bytes(const char *str) { return 4 + (uint64_t)strlen(str); }

/* ---- validation and bucketing ---- */

static dacvox_status check_options(const dacvox_vox_write_options *options, dacvox_vox_write_options *o,
                                   dacvox_error *err)
{
    if (!options) {
        dacvox_vox_write_options_defaults(o);
        return DACVOX_OK;
    }
    if (options->struct_size != sizeof *options)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                        "dacvox_vox_write_options.struct_size is %zu, expected %zu (use "
                        "dacvox_vox_write_options_defaults)",
                        options->struct_size, sizeof *options);
    if (options->version != 150 && options->version != 200)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                        ".vox version %u cannot be written (150 or 200)", options->version);
    if (options->max_model_side < 1 || options->max_model_side > VW_MAX_SIDE)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                        "max_model_side %u is outside 1..%u", options->max_model_side, VW_MAX_SIDE);
    *o = *options;
    return DACVOX_OK;
}

static dacvox_status find_bounds(vw_job *j, dacvox_error *err)
{
    size_t i;
    int k;
    for (k = 0; k < 3; k++) {
        j->bmin[k] = INT64_MAX;
        j->bmax[k] = INT64_MIN;
    }
    for (i = 0; i < j->count; i++) {
        const dacvox_voxel *v = &j->voxels[i];
        int64_t p[3];
        p[0] = v->x;
        p[1] = v->y;
        p[2] = v->z;
        if (v->c == 0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                            "voxel %zu at (%d, %d, %d) has colour index 0, which means empty", i, (int)v->x,
                            (int)v->y, (int)v->z);
        for (k = 0; k < 3; k++) {
            if (p[k] < j->bmin[k]) j->bmin[k] = p[k];
            if (p[k] > j->bmax[k]) j->bmax[k] = p[k];
        }
    }
    return DACVOX_OK;
}

static void cube_of(const vw_job *j, const dacvox_voxel *v, uint32_t cube[3])
{
    cube[0] = (uint32_t)(((int64_t)v->x - j->bmin[0]) / j->side);
    cube[1] = (uint32_t)(((int64_t)v->y - j->bmin[1]) / j->side);
    cube[2] = (uint32_t)(((int64_t)v->z - j->bmin[2]) / j->side);
}

/* The previous voxel's cube: streams stay in one cube for many voxels, so the divisions
 * and the lookup are skipped while a voxel lies in it. */
typedef struct vw_cube_cache {
    int64_t origin[3]; /* the cube's minimum corner, world cells */
    uint32_t model;    /* VW_NO_MODEL: nothing cached */
} vw_cube_cache;

static int in_cached_cube(const vw_job *j, const vw_cube_cache *c, const dacvox_voxel *v)
{
    return c->model != VW_NO_MODEL && (uint64_t)((int64_t)v->x - c->origin[0]) < j->side &&
           (uint64_t)((int64_t)v->y - c->origin[1]) < j->side && (uint64_t)((int64_t)v->z - c->origin[2]) < j->side;
}

static void cache_cube(const vw_job *j, vw_cube_cache *c, const uint32_t cube[3], uint32_t model)
{
    int k;
    for (k = 0; k < 3; k++) c->origin[k] = j->bmin[k] + (int64_t)cube[k] * j->side;
    c->model = model;
}

static size_t cube_hash(const uint32_t cube[3], size_t mask)
{
    uint64_t h = cube[0] * 0x9E3779B97F4A7C15ull;
    h ^= (cube[1] + (h >> 29)) * 0xBF58476D1CE4E5B9ull;
    h ^= (cube[2] + (h >> 31)) * 0x94D049BB133111EBull;
    h ^= h >> 32;
    return (size_t)h & mask;
}

/* Grid cubes an extent needs, saturating at UINT64_MAX. */
static uint64_t grid_cubes(const vw_job *j)
{
    uint64_t total = 1;
    int k;
    for (k = 0; k < 3; k++) {
        uint64_t n = ((uint64_t)(j->bmax[k] - j->bmin[k]) + j->side) / j->side;
        if (!dv_mul_u64(total, n, &total)) return UINT64_MAX;
    }
    return total;
}

/* Pass 1: finds the models and their voxel counts and bounding boxes. */
static dacvox_status collect_models(vw_job *j, dacvox_error *err)
{
    uint64_t bound = grid_cubes(j);
    size_t cap = 16, mask, i;
    uint32_t *table;
    vw_cube_cache cache;
    dv_vec models;
    dacvox_status s = DACVOX_OK;

    if (bound > j->count) bound = j->count;
    while (cap < 2 * bound) cap *= 2; /* bound <= count, so 2 * bound cannot overflow a size_t here */
    mask = cap - 1;
    table = (uint32_t *)dv_alloc_array(j->a, cap, sizeof *table);
    if (!table) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory");
    memset(table, 0xFF, cap * sizeof *table);
    dv_vec_init(&models, sizeof(vw_model), j->a);
    cache.model = VW_NO_MODEL;

    for (i = 0; i < j->count; i++) {
        const dacvox_voxel *v = &j->voxels[i];
        uint32_t cube[3], m;
        vw_model *md;
        if (in_cached_cube(j, &cache, v)) {
            m = cache.model;
        } else {
            size_t h;
            cube_of(j, v, cube);
            h = cube_hash(cube, mask);
            for (;;) {
                m = table[h];
                if (m == VW_NO_MODEL || !memcmp(((vw_model *)models.data)[m].cube, cube, sizeof cube)) break;
                h = (h + 1) & mask;
            }
            if (m == VW_NO_MODEL) {
                int k;
                if (models.len >= 0x3FFFFFFFu) { /* node ids 2 + 2m must stay below 2^31 */
                    s = dv_error(err, DACVOX_ERROR_LIMIT, NULL, DACVOX_NO_OFFSET, "more than 2^30 models");
                    break;
                }
                md = (vw_model *)dv_vec_push(&models);
                if (!md) {
                    s = dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory");
                    break;
                }
                m = (uint32_t)(models.len - 1);
                memcpy(md->cube, cube, sizeof cube);
                for (k = 0; k < 3; k++) {
                    md->lo[k] = INT32_MAX;
                    md->hi[k] = INT32_MIN;
                }
                table[h] = m;
            }
            cache_cube(j, &cache, cube, m);
        }
        md = &((vw_model *)models.data)[m];
        md->count++;
        if (v->x < md->lo[0]) md->lo[0] = v->x;
        if (v->x > md->hi[0]) md->hi[0] = v->x;
        if (v->y < md->lo[1]) md->lo[1] = v->y;
        if (v->y > md->hi[1]) md->hi[1] = v->y;
        if (v->z < md->lo[2]) md->lo[2] = v->z;
        if (v->z > md->hi[2]) md->hi[2] = v->z;
    }
    dv_free(j->a, table);
    if (s != DACVOX_OK) {
        dv_vec_free(&models);
        return s;
    }
    j->num_models = (uint32_t)models.len;
    j->models = (vw_model *)dv_vec_take(&models);
    return DACVOX_OK;
}

static int compare_models(const void *pa, const void *pb)
{
    const vw_model *a = (const vw_model *)pa, *b = (const vw_model *)pb;
    int k;
    for (k = 2; k >= 0; k--) /* z, then y, then x: the file lists models bottom-up */
        if (a->cube[k] != b->cube[k]) return a->cube[k] < b->cube[k] ? -1 : 1;
    return 0;
}

/* Pass 2: the XYZI records of each model, contiguous, in input order. The models are sorted
 * by cube, so a voxel outside the cached cube finds its model by binary search. */
static dacvox_status bucket_voxels(vw_job *j, dacvox_error *err)
{
    size_t i, next = 0;
    uint32_t m;
    vw_cube_cache cache;
    qsort(j->models, j->num_models, sizeof *j->models, compare_models);
    for (m = 0; m < j->num_models; m++) {
        j->models[m].start = next;
        j->models[m].placed = 0;
        next += j->models[m].count;
    }
    j->xyzi = (uint8_t *)dv_alloc_array(j->a, j->count, 4);
    if (!j->xyzi) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory");
    cache.model = VW_NO_MODEL;
    for (i = 0; i < j->count; i++) {
        const dacvox_voxel *v = &j->voxels[i];
        vw_model key, *md;
        uint8_t *r;
        if (!in_cached_cube(j, &cache, v)) {
            cube_of(j, v, key.cube);
            md = (vw_model *)bsearch(&key, j->models, j->num_models, sizeof *j->models, compare_models);
            if (!md) return dv_error(err, DACVOX_ERROR_INTERNAL, NULL, DACVOX_NO_OFFSET, "voxel %zu lost its model", i);
            cache_cube(j, &cache, key.cube, (uint32_t)(md - j->models));
        }
        md = &j->models[cache.model];
        r = j->xyzi + 4 * (md->start + md->placed++);
        r[0] = (uint8_t)(v->x - md->lo[0]);
        r[1] = (uint8_t)(v->y - md->lo[1]);
        r[2] = (uint8_t)(v->z - md->lo[2]);
        r[3] = v->c;
    }
    return DACVOX_OK;
}

static uint32_t model_side(const vw_model *md, int k) { return (uint32_t)((int64_t)md->hi[k] - md->lo[k] + 1); }

/* Two input voxels in one cell would make the file ambiguous: rejected. */
static dacvox_status check_duplicates(vw_job *j, dacvox_error *err)
{
    size_t max_cells = 1, bytes, i;
    uint32_t m;
    uint8_t *bits;
    for (m = 0; m < j->num_models; m++) {
        const vw_model *md = &j->models[m];
        size_t cells = (size_t)model_side(md, 0) * model_side(md, 1) * model_side(md, 2);
        if (cells > max_cells) max_cells = cells;
    }
    bytes = (max_cells + 7) / 8;
    bits = (uint8_t *)dv_calloc_array(j->a, bytes, 1);
    if (!bits) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory");
    for (m = 0; m < j->num_models; m++) {
        const vw_model *md = &j->models[m];
        size_t sx = model_side(md, 0), sy = model_side(md, 1);
        const uint8_t *r = j->xyzi + 4 * md->start;
        for (i = 0; i < md->count; i++, r += 4) {
            size_t cell = r[0] + sx * (r[1] + sy * r[2]);
            uint8_t bit = (uint8_t)(1u << (cell & 7));
            if (bits[cell >> 3] & bit) {
                dv_free(j->a, bits);
                return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                                "two voxels in cell (%d, %d, %d)", (int)(md->lo[0] + r[0]),
                                (int)(md->lo[1] + r[1]), (int)(md->lo[2] + r[2]));
            }
            bits[cell >> 3] |= bit;
        }
        for (i = 0, r = j->xyzi + 4 * md->start; i < md->count; i++, r += 4) {
            size_t cell = r[0] + sx * (r[1] + sy * r[2]);
            bits[cell >> 3] = 0;
        }
    }
    dv_free(j->a, bits);
    return DACVOX_OK;
}

/* nTRN translation of a model: m + floor(s/2), which is at most its highest cell, so it
 * always fits an int32 like the input. */
static void model_translation(const vw_model *md, int32_t t[3])
{
    int k;
    for (k = 0; k < 3; k++) t[k] = (int32_t)((int64_t)md->lo[k] + model_side(md, k) / 2);
}

/* ---- chunks ---- */

static void translation_text(const int32_t t[3], char text[40])
{
    snprintf(text, 40, "%ld %ld %ld", (long)t[0], (long)t[1], (long)t[2]);
}

static dacvox_status emit_models(const vw_job *j, vw_out *o)
{
    dacvox_status s = DACVOX_OK;
    uint32_t m;
    if (j->num_models == 0) { /* an empty scene is one empty 1^3 model */
        if ((s = out_chunk(o, "SIZE", 12, 0)) != DACVOX_OK) return s;
        if ((s = out_u32(o, 1)) != DACVOX_OK || (s = out_u32(o, 1)) != DACVOX_OK || (s = out_u32(o, 1)) != DACVOX_OK)
            return s;
        if ((s = out_chunk(o, "XYZI", 4, 0)) != DACVOX_OK) return s;
        return out_u32(o, 0);
    }
    for (m = 0; m < j->num_models && s == DACVOX_OK; m++) {
        const vw_model *md = &j->models[m];
        if ((s = out_chunk(o, "SIZE", 12, 0)) != DACVOX_OK) break;
        if ((s = out_u32(o, model_side(md, 0))) != DACVOX_OK || (s = out_u32(o, model_side(md, 1))) != DACVOX_OK ||
            (s = out_u32(o, model_side(md, 2))) != DACVOX_OK)
            break;
        if ((s = out_chunk(o, "XYZI", 4 + 4 * (uint64_t)md->count, 0)) != DACVOX_OK) break;
        if ((s = out_u32(o, (uint32_t)md->count)) != DACVOX_OK) break;
        s = out_bytes(o, j->xyzi + 4 * md->start, 4 * md->count);
    }
    return s;
}

/* nTRN without attributes, one frame: identity (t == NULL) or a translation. */
static dacvox_status emit_transform(vw_out *o, int32_t id, int32_t child, int32_t layer, const int32_t *t)
{
    char text[40] = "";
    uint64_t frame = 4;
    dacvox_status s;
    if (t) {
        translation_text(t, text);
        frame += string_bytes("_t") + string_bytes(text);
    }
    if ((s = out_chunk(o, "nTRN", 4 + 4 + 4 + 4 + 4 + 4 + frame, 0)) != DACVOX_OK) return s;
    if ((s = out_i32(o, id)) != DACVOX_OK || (s = out_u32(o, 0)) != DACVOX_OK) return s; /* id, no attributes */
    if ((s = out_i32(o, child)) != DACVOX_OK || (s = out_i32(o, -1)) != DACVOX_OK) return s; /* reserved id */
    if ((s = out_i32(o, layer)) != DACVOX_OK || (s = out_u32(o, 1)) != DACVOX_OK) return s; /* one frame */
    if ((s = out_u32(o, t ? 1 : 0)) != DACVOX_OK || !t) return s;
    if ((s = out_string(o, "_t")) != DACVOX_OK) return s;
    return out_string(o, text);
}

/* Node ids: 0 the root nTRN, 1 its nGRP, 2 + 2m the nTRN of model m, 3 + 2m its nSHP. */
static dacvox_status emit_scene_graph(const vw_job *j, vw_out *o)
{
    dacvox_status s;
    uint32_t m;
    if ((s = emit_transform(o, 0, 1, -1, NULL)) != DACVOX_OK) return s;
    if ((s = out_chunk(o, "nGRP", 4 + 4 + 4 + 4 * (uint64_t)j->num_models, 0)) != DACVOX_OK) return s;
    if ((s = out_i32(o, 1)) != DACVOX_OK || (s = out_u32(o, 0)) != DACVOX_OK) return s;
    if ((s = out_u32(o, j->num_models)) != DACVOX_OK) return s;
    for (m = 0; m < j->num_models; m++)
        if ((s = out_i32(o, (int32_t)(2 + 2 * m))) != DACVOX_OK) return s;
    for (m = 0; m < j->num_models; m++) {
        int32_t t[3];
        model_translation(&j->models[m], t);
        if ((s = emit_transform(o, (int32_t)(2 + 2 * m), (int32_t)(3 + 2 * m), 0, t)) != DACVOX_OK) return s;
        if ((s = out_chunk(o, "nSHP", 4 + 4 + 4 + 4 + 4, 0)) != DACVOX_OK) return s;
        if ((s = out_i32(o, (int32_t)(3 + 2 * m))) != DACVOX_OK || (s = out_u32(o, 0)) != DACVOX_OK) return s;
        if ((s = out_u32(o, 1)) != DACVOX_OK || (s = out_u32(o, m)) != DACVOX_OK) return s;
        if ((s = out_u32(o, 0)) != DACVOX_OK) return s; /* model attributes */
    }
    /* The layer the model transforms name. */
    if ((s = out_chunk(o, "LAYR", 12, 0)) != DACVOX_OK) return s;
    if ((s = out_i32(o, 0)) != DACVOX_OK || (s = out_u32(o, 0)) != DACVOX_OK) return s;
    return out_i32(o, -1);
}

static dacvox_status emit_palette(const vw_job *j, vw_out *o)
{
    uint8_t rgba[1024];
    unsigned k;
    dacvox_status s;
    if (!j->palette) return DACVOX_OK;
    for (k = 0; k < 256; k++) { /* chunk entry k is colour k + 1; the last one carries entry 0 */
        const dacvox_rgba *c = &j->palette[(k + 1) & 255];
        rgba[4 * k + 0] = c->r;
        rgba[4 * k + 1] = c->g;
        rgba[4 * k + 2] = c->b;
        rgba[4 * k + 3] = c->a;
    }
    if ((s = out_chunk(o, "RGBA", sizeof rgba, 0)) != DACVOX_OK) return s;
    return out_bytes(o, rgba, sizeof rgba);
}

/* ---- MATL ---- */

typedef struct vw_pair {
    const char *key;
    const char *value;
} vw_pair;

static const char *material_type_name(dacvox_material_type type)
{
    switch (type) {
    case DACVOX_MATERIAL_METAL: return "_metal";
    case DACVOX_MATERIAL_GLASS: return "_glass";
    case DACVOX_MATERIAL_EMIT: return "_emit";
    case DACVOX_MATERIAL_BLEND: return "_blend";
    case DACVOX_MATERIAL_MEDIA: return "_media";
    case DACVOX_MATERIAL_CLOUD: return "_cloud";
    case DACVOX_MATERIAL_DIFFUSE: break;
    }
    return "_diffuse";
}

/* The shortest %g text that reads back as v, with '.' as the decimal point whatever the
 * C locale (strtod and snprintf agree on the locale, so the check is made before the swap). */
static void float_text(float v, char text[32])
{
    int precision;
    char *p;
    for (precision = 6; precision < 9; precision++) {
        snprintf(text, 32, "%.*g", precision, (double)v);
        if ((float)strtod(text, NULL) == v) break;
    }
    if (precision == 9) snprintf(text, 32, "%.9g", (double)v);
    for (p = text; *p; p++)
        if (!((*p >= '0' && *p <= '9') || *p == '-' || *p == '+' || *p == 'e' || *p == 'E')) *p = '.';
}

#define VW_MATERIAL_FIELDS 11

/* The typed fields MATL keys map to, in the order written. */
static void material_fields(const dacvox_material *mt, const char *keys[VW_MATERIAL_FIELDS],
                            float values[VW_MATERIAL_FIELDS])
{
    static const char *const names[VW_MATERIAL_FIELDS] = {"_weight", "_rough", "_spec", "_ior",   "_att",  "_flux",
                                                          "_emit",   "_ldr",   "_metal", "_alpha", "_trans"};
    int k;
    values[0] = mt->weight;
    values[1] = mt->rough;
    values[2] = mt->spec;
    values[3] = mt->ior;
    values[4] = mt->att;
    values[5] = mt->flux;
    values[6] = mt->emit;
    values[7] = mt->ldr;
    values[8] = mt->metal;
    values[9] = mt->alpha;
    values[10] = mt->trans;
    for (k = 0; k < VW_MATERIAL_FIELDS; k++) keys[k] = names[k];
}

static int material_has_property(const dacvox_material *mt, const char *key)
{
    uint32_t i;
    for (i = 0; i < mt->num_properties; i++)
        if (mt->properties[i].key && !strcmp(mt->properties[i].key, key)) return 1;
    return 0;
}

/* One MATL: every stored property verbatim, then what the typed fields hold that no stored
 * property says: _type, and the nonzero numeric fields (a MATT's, or a caller's). */
static dacvox_status emit_material(vw_out *o, const dacvox_material *mt, dacvox_error *err)
{
    const char *keys[VW_MATERIAL_FIELDS];
    float values[VW_MATERIAL_FIELDS];
    char texts[VW_MATERIAL_FIELDS][32];
    int extra[VW_MATERIAL_FIELDS];
    uint64_t content = 4 + 4, pairs = 0;
    uint32_t i;
    int k, add_type;
    dacvox_status s;
    const char *type = material_type_name(mt->type);

    if (mt->index > 255)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "MATL", DACVOX_NO_OFFSET,
                        "material index %u is outside 0..255", mt->index);
    if (mt->num_properties && !mt->properties)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "MATL", DACVOX_NO_OFFSET,
                        "material %u has %u properties and a NULL list", mt->index, mt->num_properties);
    for (i = 0; i < mt->num_properties; i++) {
        const dacvox_property *p = &mt->properties[i];
        if (!p->key || !p->value)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "MATL", DACVOX_NO_OFFSET,
                            "material %u property %u has a NULL key or value", mt->index, i);
        content += string_bytes(p->key) + string_bytes(p->value);
        pairs++;
    }
    add_type = !material_has_property(mt, "_type");
    if (add_type) {
        content += string_bytes("_type") + string_bytes(type);
        pairs++;
    }
    material_fields(mt, keys, values);
    for (k = 0; k < VW_MATERIAL_FIELDS; k++) {
        extra[k] = values[k] != 0.0f && !material_has_property(mt, keys[k]);
        if (!extra[k]) continue;
        float_text(values[k], texts[k]);
        content += string_bytes(keys[k]) + string_bytes(texts[k]);
        pairs++;
    }
    if (content > VW_MAX_CHUNK_BYTES)
        return dv_error(err, DACVOX_ERROR_LIMIT, "MATL", DACVOX_NO_OFFSET, "material %u is too large", mt->index);

    if ((s = out_chunk(o, "MATL", content, 0)) != DACVOX_OK) return s;
    /* MagicaVoxel numbers materials 1..256; 256 is palette slot 0 (as in RGBA) */
    if ((s = out_u32(o, mt->index ? mt->index : 256)) != DACVOX_OK || (s = out_u32(o, (uint32_t)pairs)) != DACVOX_OK)
        return s;
    for (i = 0; i < mt->num_properties; i++) {
        const dacvox_property *p = &mt->properties[i];
        if ((s = out_string(o, p->key)) != DACVOX_OK || (s = out_string(o, p->value)) != DACVOX_OK) return s;
    }
    if (add_type && ((s = out_string(o, "_type")) != DACVOX_OK || (s = out_string(o, type)) != DACVOX_OK)) return s;
    for (k = 0; k < VW_MATERIAL_FIELDS; k++)
        if (extra[k] && ((s = out_string(o, keys[k])) != DACVOX_OK || (s = out_string(o, texts[k])) != DACVOX_OK))
            return s;
    return DACVOX_OK;
}

/* MAIN's children, in file order. */
static dacvox_status emit_children(const vw_job *j, vw_out *o, dacvox_error *err)
{
    dacvox_status s;
    uint32_t i;
    if ((s = emit_models(j, o)) != DACVOX_OK) return s;
    if (j->scene_graph && (s = emit_scene_graph(j, o)) != DACVOX_OK) return s;
    if ((s = emit_palette(j, o)) != DACVOX_OK) return s;
    for (i = 0; i < j->num_materials; i++)
        if ((s = emit_material(o, &j->materials[i], err)) != DACVOX_OK) return s;
    return DACVOX_OK;
}

/* A single model needs no graph when the reader's centring already puts it in place. */
static int needs_scene_graph(const vw_job *j)
{
    const vw_model *md = j->models;
    int k;
    if (j->num_models != 1) return j->num_models > 1;
    for (k = 0; k < 3; k++)
        if ((int64_t)md->lo[k] != -(int64_t)(model_side(md, k) / 2)) return 1;
    return 0;
}

static dacvox_status write_file_bytes(vw_job *j, dacvox_write_fn write, void *user, dacvox_error *err)
{
    vw_out o;
    uint64_t children;
    uint8_t header[8];
    dacvox_status s;

    memset(&o, 0, sizeof o);
    o.dry_run = 1;
    if ((s = emit_children(j, &o, err)) != DACVOX_OK) return s;
    children = o.total;
    if (children > VW_MAX_CHUNK_BYTES)
        return dv_error(err, DACVOX_ERROR_LIMIT, "MAIN", DACVOX_NO_OFFSET,
                        "the scene needs %llu bytes, more than a .vox can hold (2 GiB)", (unsigned long long)children);

    o.dry_run = 0;
    o.total = 0;
    o.write = write;
    o.user = user;
    o.buf = (uint8_t *)dv_alloc(j->a, VW_OUT_BUFFER);
    if (!o.buf) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory");
    memcpy(header, "VOX ", 4);
    dv_store_le32(header + 4, j->version);
    s = out_bytes(&o, header, sizeof header);
    if (s == DACVOX_OK) s = out_chunk(&o, "MAIN", 0, children);
    if (s == DACVOX_OK) s = emit_children(j, &o, err);
    if (s == DACVOX_OK) s = out_flush(&o);
    dv_free(j->a, o.buf);
    if (o.failed != DACVOX_OK)
        return dv_error(err, o.failed, NULL, DACVOX_NO_OFFSET, "the write callback failed: %s",
                        dacvox_status_string(o.failed));
    if (s == DACVOX_OK && o.total != 8 + 12 + children)
        return dv_error(err, DACVOX_ERROR_INTERNAL, NULL, DACVOX_NO_OFFSET, "wrote %llu bytes, sized %llu",
                        (unsigned long long)o.total, (unsigned long long)(8 + 12 + children));
    return s;
}

static dacvox_status write_vox(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette,
                               const dacvox_material *materials, uint32_t num_materials,
                               const dacvox_vox_write_options *options, dacvox_write_fn write, void *user,
                               dacvox_error *err)
{
    dacvox_vox_write_options o;
    vw_job j;
    dacvox_status s;

    if ((s = check_options(options, &o, err)) != DACVOX_OK) return s;
    if ((count && !voxels) || !write)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                        "NULL voxels or write callback");
    memset(&j, 0, sizeof j);
    j.voxels = voxels;
    j.count = count;
    j.palette = palette;
    j.materials = materials;
    j.num_materials = num_materials;
    j.version = o.version;
    j.side = o.max_model_side;
    j.a = o.allocator;

    s = find_bounds(&j, err);
    if (s == DACVOX_OK && count) s = collect_models(&j, err);
    if (s == DACVOX_OK && count) s = bucket_voxels(&j, err);
    if (s == DACVOX_OK) s = check_duplicates(&j, err);
    if (s == DACVOX_OK) {
        j.scene_graph = needs_scene_graph(&j);
        s = write_file_bytes(&j, write, user, err);
    }
    dv_free(j.a, j.xyzi);
    dv_free(j.a, j.models);
    return s;
}

dacvox_status dacvox_vox_write(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette,
                               const dacvox_vox_write_options *options, dacvox_write_fn write, void *user,
                               dacvox_error *err)
{
    return write_vox(voxels, count, palette, NULL, 0, options, write, user, err);
}

/* ---- files ---- */

typedef struct vw_file_sink {
    dv_atomic_file file;
    dacvox_error error; /* why a write failed, reported instead of "the callback failed" */
    int failed;
} vw_file_sink;

static dacvox_status file_write(void *user, const void *data, size_t size)
{
    vw_file_sink *f = (vw_file_sink *)user;
    dacvox_status s = dv_atomic_write(&f->file, data, size, &f->error);
    if (s != DACVOX_OK) f->failed = 1;
    return s;
}

static dacvox_status write_vox_file(const char *path, const dacvox_voxel *voxels, size_t count,
                                    const dacvox_rgba *palette, const dacvox_material *materials,
                                    uint32_t num_materials, const dacvox_vox_write_options *options,
                                    dacvox_error *err)
{
    vw_file_sink f;
    dacvox_status s;
    dacvox_vox_write_options o;
    if (!path) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL path");
    /* Bad arguments are reported before any file is created. */
    if ((s = check_options(options, &o, err)) != DACVOX_OK) return s;
    if ((s = dv_atomic_open(&f.file, path, err)) != DACVOX_OK) return s;
    f.failed = 0;
    s = write_vox(voxels, count, palette, materials, num_materials, &o, file_write, &f, err);
    if (s != DACVOX_OK) {
        dv_atomic_abort(&f.file);
        if (f.failed && err) *err = f.error;
        return s;
    }
    return dv_atomic_commit(&f.file, err);
}

dacvox_status dacvox_vox_write_file(const char *path, const dacvox_voxel *voxels, size_t count,
                                    const dacvox_rgba *palette, const dacvox_vox_write_options *options,
                                    dacvox_error *err)
{
    return write_vox_file(path, voxels, count, palette, NULL, 0, options, err);
}

dacvox_status dacvox_vox_write_scene_file(const char *path, const dacvox_scene *scene,
                                          const dacvox_vox_write_options *options, dacvox_error *err)
{
    if (!scene) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL scene");
    if (scene->num_voxels > SIZE_MAX)
        return dv_error(err, DACVOX_ERROR_LIMIT, NULL, DACVOX_NO_OFFSET, "the scene has too many voxels");
    if (scene->num_materials && !scene->materials)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "scene has a NULL material list");
    return write_vox_file(path, scene->voxels, (size_t)scene->num_voxels, scene->palette, scene->materials,
                          scene->num_materials, options, err);
}
