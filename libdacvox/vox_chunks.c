/* The .vox container: header, MAIN, and the walk over its children, with every size
 * checked against its parent. Models, palette, layers, notes and index maps are read here;
 * scene-graph nodes and materials have their own modules. */
#include "vox_internal.h"

#include <string.h>

void dv_vox_file_init(dv_vox_file *f, const dacvox_allocator *a)
{
    memset(f, 0, sizeof *f);
    f->a = a;
    dv_vec_init(&f->models, sizeof(dacvox_model), a);
    dv_vec_init(&f->cells, sizeof(dv_vox_cells), a);
    dv_vec_init(&f->nodes, sizeof(dv_vox_node), a);
    dv_vec_init(&f->layers, sizeof(dacvox_layer), a);
    dv_vec_init(&f->color_names, sizeof(const char *), a);
}

void dv_vox_file_free(dv_vox_file *f)
{
    size_t i;
    for (i = 0; i < f->cells.len; i++) dv_free(f->a, ((dv_vox_cells *)f->cells.data)[i].xyzc);
    dv_vec_free(&f->models);
    dv_vec_free(&f->cells);
    dv_vec_free(&f->nodes);
    dv_vec_free(&f->layers);
    dv_vec_free(&f->color_names);
    dv_free(f->a, f->materials);
    f->materials = NULL;
}

static int dv_id_is(const uint8_t *id, const char *name) { return memcmp(id, name, 4) == 0; }

static dacvox_status dv_oom(const dv_vox_cursor *c)
{
    return dv_vox_fail(c, DACVOX_ERROR_OUT_OF_MEMORY, c->pos, "out of memory");
}

/* ---- not a MagicaVoxel file ---- */

/* SLAB6 (Ken Silverman's, also Build-engine) .vox files have no magic: three int32
 * dimensions, x*y*z colour bytes, then a 768-byte palette. */
static int dv_looks_like_slab6(const uint8_t *data, size_t size, uint32_t dim[3])
{
    uint64_t cells;
    int i;
    if (size < 12 + 768) return 0;
    for (i = 0; i < 3; i++) {
        dim[i] = dv_load_le32(data + 4 * i);
        if (dim[i] == 0 || dim[i] > 4096) return 0;
    }
    cells = (uint64_t)dim[0] * dim[1] * dim[2];
    return cells + 12 + 768 == size;
}

static dacvox_status dv_not_vox(const uint8_t *data, size_t size, dacvox_error *err)
{
    uint32_t dim[3];
    char magic[20];
    size_t i, n = size < 4 ? size : 4, k = 0;
    if (dv_looks_like_slab6(data, size, dim))
        return dv_error(err, DACVOX_ERROR_NOT_VOX, "", 0,
                        "not a MagicaVoxel file: this looks like a SLAB6 .vox (%lux%lux%lu voxels and a 768-byte "
                        "palette, no 'VOX ' magic), a different format with the same extension",
                        (unsigned long)dim[0], (unsigned long)dim[1], (unsigned long)dim[2]);
    for (i = 0; i < n; i++) {
        uint8_t ch = data[i];
        if (ch >= 0x20 && ch < 0x7f && ch != '\\') {
            magic[k++] = (char)ch;
        } else {
            static const char hex[] = "0123456789abcdef";
            magic[k++] = '\\';
            magic[k++] = 'x';
            magic[k++] = hex[ch >> 4];
            magic[k++] = hex[ch & 15];
        }
    }
    magic[k] = '\0';
    return dv_error(err, DACVOX_ERROR_NOT_VOX, "", 0,
                    "not a MagicaVoxel file: it starts with '%s', a MagicaVoxel .vox starts with 'VOX '", magic);
}

/* ---- simple chunks ---- */

static dacvox_status dv_chunk_size(dv_vox_cursor *c, const dacvox_vox_options *o, dv_vox_file *f)
{
    size_t at = c->pos;
    int i;
    dacvox_status s;
    if (f->pending_size)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "a second SIZE before the XYZI of the SIZE at byte %llu",
                           (unsigned long long)f->size_offset);
    for (i = 0; i < 3; i++)
        if ((s = dv_vox_u32(c, "SIZE", &f->size[i])) != DACVOX_OK) return s;
    for (i = 0; i < 3; i++)
        if (f->size[i] > o->max_model_side)
            return dv_vox_fail(c, DACVOX_ERROR_LIMIT, at, "model size %lux%lux%lu exceeds max_model_side %lu",
                               (unsigned long)f->size[0], (unsigned long)f->size[1], (unsigned long)f->size[2],
                               (unsigned long)o->max_model_side);
    f->pending_size = 1;
    f->size_offset = at - 12;
    return DACVOX_OK;
}

/* MagicaVoxel keeps a model as a dense grid: a later XYZI entry for a cell replaces an
 * earlier one and colour 0 is empty. The grid's content, one entry per cell, is what the
 * flattening places. */
static dacvox_status dv_model_cells(dv_vox_cursor *c, dv_vox_file *f, const uint8_t *xyzi, size_t n,
                                    dacvox_scene *scene, dv_vox_cells *out)
{
    dacvox_voxel *v = (dacvox_voxel *)dv_alloc_array(f->a, n, sizeof *v);
    dacvox_voxel *tmp = (dacvox_voxel *)dv_alloc_array(f->a, n, sizeof *tmp);
    size_t i, k, m;
    out->xyzc = NULL;
    out->count = 0;
    if (!v || !tmp) {
        dv_free(f->a, v);
        dv_free(f->a, tmp);
        return dv_oom(c);
    }
    for (i = 0; i < n; i++) {
        v[i].x = xyzi[4 * i];
        v[i].y = xyzi[4 * i + 1];
        v[i].z = xyzi[4 * i + 2];
        v[i].c = xyzi[4 * i + 3];
    }
    dv_voxels_sort(v, tmp, n);
    dv_free(f->a, tmp);
    m = dv_voxels_unique(v, n, 1);
    scene->num_overwritten_voxels += n - m;
    out->xyzc = (uint8_t *)dv_alloc_array(f->a, m, 4);
    if (!out->xyzc) {
        dv_free(f->a, v);
        return dv_oom(c);
    }
    for (i = 0, k = 0; i < m; i++) {
        if (v[i].c == 0) continue;
        out->xyzc[4 * k] = (uint8_t)v[i].x;
        out->xyzc[4 * k + 1] = (uint8_t)v[i].y;
        out->xyzc[4 * k + 2] = (uint8_t)v[i].z;
        out->xyzc[4 * k + 3] = v[i].c;
        k++;
    }
    out->count = k;
    dv_free(f->a, v);
    return DACVOX_OK;
}

static dacvox_status dv_chunk_xyzi(dv_vox_cursor *c, const dacvox_vox_options *o, dv_vox_file *f,
                                   dacvox_scene *scene)
{
    size_t at = c->pos, i;
    uint32_t n;
    const uint8_t *p;
    uint8_t *copy;
    dacvox_model *m;
    dv_vox_cells *cells;
    dacvox_status s;
    if (!f->pending_size)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at - 12, "XYZI without a SIZE chunk before it");
    if ((s = dv_vox_u32(c, "voxel count", &n)) != DACVOX_OK) return s;
    if (n > (c->end - c->pos) / 4)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "announces %lu voxels, the chunk holds %zu bytes for them",
                           (unsigned long)n, c->end - c->pos);
    if (n > o->max_voxels - f->total_voxels)
        return dv_vox_fail(c, DACVOX_ERROR_LIMIT, at, "%llu voxels in all models exceed max_voxels %llu",
                           (unsigned long long)(f->total_voxels + n), (unsigned long long)o->max_voxels);
    if ((s = dv_vox_bytes(c, "voxels", (size_t)n * 4, &p)) != DACVOX_OK) return s;
    for (i = 0; i < n; i++) {
        const uint8_t *q = p + 4 * i;
        if (q[0] >= f->size[0] || q[1] >= f->size[1] || q[2] >= f->size[2])
            return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at + 4 + 4 * i,
                               "voxel %zu at (%u, %u, %u) is outside the model's size %lux%lux%lu", i, q[0], q[1],
                               q[2], (unsigned long)f->size[0], (unsigned long)f->size[1],
                               (unsigned long)f->size[2]);
        if (q[3] == 0) scene->num_zero_color_voxels++;
    }
    f->total_voxels += n;
    copy = (uint8_t *)dv_arena_alloc_array(dv_scene_arena(scene), n, 4);
    if (!copy) return dv_oom(c);
    memcpy(copy, p, (size_t)n * 4);
    m = (dacvox_model *)dv_vec_push(&f->models);
    if (!m) return dv_oom(c);
    memcpy(m->size, f->size, sizeof m->size);
    m->num_voxels = n;
    m->xyzi = copy;
    cells = (dv_vox_cells *)dv_vec_push(&f->cells);
    if (!cells) return dv_oom(c);
    f->pending_size = 0;
    return dv_model_cells(c, f, p, n, scene, cells);
}

static dacvox_status dv_chunk_rgba(dv_vox_cursor *c, dacvox_scene *scene)
{
    const uint8_t *p;
    size_t n = c->end - c->pos, k;
    /* Entry k is the colour of index k + 1; a 256th entry (index 0) is not a voxel colour.
     * Some writers leave it out: 1020 bytes are 255 entries, all that is needed. */
    if (n < 1020)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, c->pos, "palette of %zu bytes, expected 1024 (or 1020)", n);
    (void)dv_vox_bytes(c, "palette", 1020, &p);
    memset(&scene->palette[0], 0, sizeof scene->palette[0]);
    for (k = 0; k < 255; k++) {
        scene->palette[k + 1].r = p[4 * k];
        scene->palette[k + 1].g = p[4 * k + 1];
        scene->palette[k + 1].b = p[4 * k + 2];
        scene->palette[k + 1].a = p[4 * k + 3];
    }
    scene->has_palette = 1;
    return DACVOX_OK;
}

static dacvox_status dv_chunk_imap(dv_vox_cursor *c, dacvox_scene *scene)
{
    const uint8_t *p;
    dacvox_status s = dv_vox_bytes(c, "index map", 256, &p);
    if (s != DACVOX_OK) return s;
    memcpy(scene->imap, p, 256);
    scene->has_imap = 1;
    return DACVOX_OK;
}

static dacvox_status dv_chunk_note(dv_vox_cursor *c, dv_vox_file *f, dacvox_scene *scene)
{
    uint32_t n, i;
    dacvox_status s = dv_vox_count(c, "colour name count", 4, &n);
    if (s != DACVOX_OK) return s;
    for (i = 0; i < n; i++) {
        dv_vox_str str;
        const char **slot;
        if ((s = dv_vox_string(c, "colour name", &str)) != DACVOX_OK) return s;
        slot = (const char **)dv_vec_push(&f->color_names);
        if (!slot || !(*slot = dv_arena_strdup(dv_scene_arena(scene), str.p, str.len))) return dv_oom(c);
    }
    return DACVOX_OK;
}

static dacvox_status dv_chunk_layr(dv_vox_cursor *c, dv_vox_file *f, dacvox_scene *scene)
{
    dv_vox_dict d;
    dv_vox_str v;
    dacvox_layer *l;
    int32_t id;
    dacvox_status s;
    if ((s = dv_vox_i32(c, "layer id", &id)) != DACVOX_OK) return s;
    if ((s = dv_vox_dict_read(c, "layer attributes", &d)) != DACVOX_OK) return s;
    /* the reserved int32 that follows is not needed */
    l = (dacvox_layer *)dv_vec_push(&f->layers);
    if (!l) return dv_oom(c);
    l->id = id;
    l->color.r = l->color.g = l->color.b = l->color.a = 255;
    l->name = "";
    if (dv_vox_dict_get(&d, "_name", &v) && !(l->name = dv_arena_strdup(dv_scene_arena(scene), v.p, v.len)))
        return dv_oom(c);
    l->hidden = dv_vox_dict_get(&d, "_hidden", &v) && dv_vox_str_eq(v, "1");
    if (dv_vox_dict_get(&d, "_color", &v)) {
        int64_t rgb[3];
        /* display only: a colour that does not parse keeps the default */
        if (dv_vox_parse_ints(v, rgb, 3, 0, 255)) {
            l->color.r = (uint8_t)rgb[0];
            l->color.g = (uint8_t)rgb[1];
            l->color.b = (uint8_t)rgb[2];
        }
    }
    return DACVOX_OK;
}

/* ---- the walk ---- */

static dacvox_status dv_chunk(dv_vox_cursor *c, const uint8_t *id, const dacvox_vox_options *o, dv_vox_file *f,
                              dacvox_scene *scene)
{
    int kind = 0;
    if (f->pending_size && !dv_id_is(id, "XYZI"))
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, c->pos - 12, "expected the XYZI of the SIZE at byte %llu",
                           (unsigned long long)f->size_offset);
    if (dv_id_is(id, "SIZE")) return dv_chunk_size(c, o, f);
    if (dv_id_is(id, "XYZI")) return dv_chunk_xyzi(c, o, f, scene);
    if (dv_id_is(id, "RGBA")) return dv_chunk_rgba(c, scene);
    if (dv_id_is(id, "IMAP")) return dv_chunk_imap(c, scene);
    if (dv_id_is(id, "NOTE")) return dv_chunk_note(c, f, scene);
    if (dv_id_is(id, "LAYR")) return dv_chunk_layr(c, f, scene);
    if (dv_id_is(id, "MATL")) return dv_vox_parse_matl(c, dv_scene_arena(scene), f);
    if (dv_id_is(id, "MATT")) return dv_vox_parse_matt(c, dv_scene_arena(scene), f);
    if (dv_id_is(id, "TDCZ"))
        return dv_vox_fail(c, DACVOX_ERROR_UNSUPPORTED, c->pos - 12,
                           "Teardown's zlib-compressed voxel chunk (TDCZ) is not supported");
    if (dv_id_is(id, "PACK")) {
        uint32_t n; /* the model count; the SIZE/XYZI pairs themselves are what counts */
        return dv_vox_u32(c, "model count", &n);
    }
    if (dv_id_is(id, "rOBJ")) {
        scene->num_render_objects++;
        return DACVOX_OK;
    }
    if (dv_id_is(id, "rCAM")) {
        scene->num_cameras++;
        return DACVOX_OK;
    }
    if (dv_id_is(id, "nTRN")) kind = DV_NODE_TRN;
    else if (dv_id_is(id, "nGRP")) kind = DV_NODE_GRP;
    else if (dv_id_is(id, "nSHP")) kind = DV_NODE_SHP;
    if (kind) {
        dv_vox_node *n;
        if (f->nodes.len >= o->max_nodes)
            return dv_vox_fail(c, DACVOX_ERROR_LIMIT, c->pos - 12, "more than max_nodes (%lu) scene-graph nodes",
                               (unsigned long)o->max_nodes);
        n = (dv_vox_node *)dv_vec_push(&f->nodes);
        if (!n) return dv_oom(c);
        n->offset = c->pos - 12;
        return dv_vox_parse_node(c, kind, o, dv_scene_arena(scene), n);
    }
    scene->num_unknown_chunks++;
    return DACVOX_OK;
}

/* The scene's arrays move from the parse vectors into the arena, exactly sized. */
static dacvox_status dv_vox_finish(dv_vox_file *f, dacvox_scene *scene, dacvox_error *err)
{
    dv_arena *ar = dv_scene_arena(scene);
    dacvox_model *models = (dacvox_model *)dv_arena_alloc_array(ar, f->models.len, sizeof *models);
    dacvox_layer *layers = (dacvox_layer *)dv_arena_alloc_array(ar, f->layers.len, sizeof *layers);
    const char **names = (const char **)dv_arena_alloc_array(ar, f->color_names.len, sizeof *names);
    size_t i, nm = 0;
    dacvox_material *mats;
    for (i = 0; i < 256; i++) nm += f->material_defined[i];
    mats = (dacvox_material *)dv_arena_alloc_array(ar, nm, sizeof *mats);
    if (!models || !layers || !names || !mats)
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
    if (f->models.len) memcpy(models, f->models.data, f->models.len * sizeof *models);
    if (f->layers.len) memcpy(layers, f->layers.data, f->layers.len * sizeof *layers);
    if (f->color_names.len) memcpy(names, f->color_names.data, f->color_names.len * sizeof *names);
    for (i = 0, nm = 0; i < 256; i++)
        if (f->material_defined[i]) mats[nm++] = f->materials[i];
    scene->models = models;
    scene->num_models = (uint32_t)f->models.len;
    scene->layers = layers;
    scene->num_layers = (uint32_t)f->layers.len;
    scene->color_names = names;
    scene->num_color_names = (uint32_t)f->color_names.len;
    scene->materials = mats;
    scene->num_materials = (uint32_t)nm;
    return DACVOX_OK;
}

dacvox_status dv_vox_parse(const uint8_t *data, size_t size, const dacvox_vox_options *o, dacvox_scene *scene,
                           dv_vox_file *f, dacvox_error *err)
{
    static const uint8_t magic[4] = {'V', 'O', 'X', ' '};
    dv_vox_cursor main_c;
    uint64_t main_end;
    size_t pos;
    uint32_t content, children;
    if (size < 4 ? memcmp(data, magic, size) != 0 : memcmp(data, magic, 4) != 0) return dv_not_vox(data, size, err);
    if (size < 20)
        return dv_error(err, DACVOX_ERROR_TRUNCATED, "", size,
                        "the file ends at byte %zu, inside the 20-byte header and MAIN chunk header", size);
    scene->version = dv_load_le32(data + 4);
    memcpy(scene->palette, dacvox_default_palette(), sizeof scene->palette);
    dv_vox_cursor_init(&main_c, data, 20, 20, data + 8, err);
    if (dv_id_is(data + 8, "TDCZ"))
        return dv_vox_fail(&main_c, DACVOX_ERROR_UNSUPPORTED, 8,
                           "Teardown's zlib-compressed voxel chunk (TDCZ) is not supported");
    if (!dv_id_is(data + 8, "MAIN"))
        return dv_vox_fail(&main_c, DACVOX_ERROR_MALFORMED, 8, "expected the MAIN chunk after the header");
    content = dv_load_le32(data + 12);
    children = dv_load_le32(data + 16);
    main_end = (uint64_t)20 + content + children;
    if (main_end > size)
        return dv_vox_fail(&main_c, DACVOX_ERROR_TRUNCATED, 8,
                           "announces %llu bytes of content and children, the file ends after %llu",
                           (unsigned long long)(main_end - 20), (unsigned long long)(size - 20));
    /* Bytes after MAIN belong to no chunk; MagicaVoxel ignores them and so do we. */
    pos = 20 + (size_t)content;
    while (pos < main_end) {
        const uint8_t *id = data + pos;
        uint64_t end;
        dv_vox_cursor c;
        dacvox_status s;
        if (main_end - pos < 12) {
            dv_vox_cursor_init(&c, data, pos, pos, (const uint8_t *)"MAIN", err);
            return dv_vox_fail(&c, DACVOX_ERROR_MALFORMED, pos,
                               "%llu bytes left in MAIN's children, too few for a chunk header",
                               (unsigned long long)(main_end - pos));
        }
        content = dv_load_le32(data + pos + 4);
        children = dv_load_le32(data + pos + 8);
        end = (uint64_t)pos + 12 + content + children;
        dv_vox_cursor_init(&c, data, pos + 12, pos + 12, id, err);
        if (end > main_end)
            return dv_vox_fail(&c, DACVOX_ERROR_MALFORMED, pos,
                               "%lu bytes of content and %lu of children overrun MAIN, which ends at byte %llu",
                               (unsigned long)content, (unsigned long)children, (unsigned long long)main_end);
        c.end = pos + 12 + (size_t)content;
        if ((s = dv_chunk(&c, id, o, f, scene)) != DACVOX_OK) return s;
        pos = (size_t)end;
    }
    if (f->pending_size) {
        dv_vox_cursor c;
        dv_vox_cursor_init(&c, data, (size_t)f->size_offset, (size_t)f->size_offset, (const uint8_t *)"SIZE", err);
        return dv_vox_fail(&c, DACVOX_ERROR_MALFORMED, f->size_offset, "SIZE without the XYZI that must follow it");
    }
    return dv_vox_finish(f, scene, err);
}
