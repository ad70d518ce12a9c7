/* Materials: MATL (0.99+: a dictionary per palette index) and the older MATT (type, weight
 * and a bit set of normalised values), both into one table indexed by palette index.
 * Material values only affect rendering, so a value that does not parse stays 0 in the typed
 * field and is still kept as text; a material id out of range is an error. */
#include "vox_internal.h"

#include <stdio.h>
#include <string.h>

static dacvox_status dv_mat_oom(const dv_vox_cursor *c)
{
    return dv_vox_fail(c, DACVOX_ERROR_OUT_OF_MEMORY, c->pos, "out of memory");
}

/* A fresh slot for palette index `index` (a later chunk for the same index replaces it). */
static dacvox_material *dv_mat_slot(dv_vox_file *f, uint32_t index)
{
    dacvox_material *m;
    if (!f->materials) {
        f->materials = (dacvox_material *)dv_calloc_array(f->a, 256, sizeof *f->materials);
        if (!f->materials) return NULL;
    }
    m = &f->materials[index];
    memset(m, 0, sizeof *m);
    m->index = index;
    f->material_defined[index] = 1;
    return m;
}

static const char *const dv_type_names[] = {"_diffuse", "_metal", "_glass", "_emit", "_blend", "_media", "_cloud"};

static void dv_mat_typed(dacvox_material *m, dv_vox_str key, dv_vox_str value)
{
    static const char *const keys[] = {"_weight", "_rough", "_spec",  "_ior",   "_att",  "_flux",
                                       "_emit",   "_ldr",   "_metal", "_alpha", "_trans"};
    float *const fields[] = {&m->weight, &m->rough, &m->spec,  &m->ior,   &m->att,  &m->flux,
                             &m->emit,   &m->ldr,   &m->metal, &m->alpha, &m->trans};
    size_t i;
    if (dv_vox_str_eq(key, "_type")) {
        for (i = 0; i < sizeof dv_type_names / sizeof dv_type_names[0]; i++)
            if (dv_vox_str_eq(value, dv_type_names[i])) m->type = (dacvox_material_type)i;
        return;
    }
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        if (dv_vox_str_eq(key, keys[i])) {
            float v;
            if (dv_vox_parse_float(value, &v)) *fields[i] = v;
            return;
        }
    }
}

dacvox_status dv_vox_parse_matl(dv_vox_cursor *c, dv_arena *ar, dv_vox_file *f)
{
    size_t at = c->pos, pos = 0;
    int32_t id;
    dv_vox_dict d;
    dv_vox_str k, v;
    dacvox_material *m;
    dacvox_property *props;
    uint32_t n = 0;
    dacvox_status s;
    if ((s = dv_vox_i32(c, "material id", &id)) != DACVOX_OK) return s;
    if ((s = dv_vox_dict_read(c, "material properties", &d)) != DACVOX_OK) return s;
    /* MagicaVoxel writes ids 1..256; 256 is palette slot 0, as the RGBA chunk's last entry is. */
    if (id < 0 || id > 256)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "material id %ld is not a palette index 0..256", (long)id);
    props = (dacvox_property *)dv_arena_alloc_array(ar, d.count, sizeof *props);
    if (!props || !(m = dv_mat_slot(f, (uint32_t)id & 255u))) return dv_mat_oom(c);
    while (dv_vox_dict_next(&d, &pos, &k, &v)) {
        props[n].key = dv_arena_strdup(ar, k.p, k.len);
        props[n].value = dv_arena_strdup(ar, v.p, v.len);
        if (!props[n].key || !props[n].value) return dv_mat_oom(c);
        dv_mat_typed(m, k, v);
        n++;
    }
    m->properties = props;
    m->num_properties = n;
    return DACVOX_OK;
}

static float dv_f32_bits(uint32_t u)
{
    float v;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* snprintf's decimal point follows the C locale of the process; the text must not. */
static int dv_format_float(char *buf, size_t size, float v)
{
    int n = snprintf(buf, size, "%g", (double)v);
    int i;
    for (i = 0; i < n && buf[i]; i++)
        if (!((buf[i] >= '0' && buf[i] <= '9') || buf[i] == '-' || buf[i] == '+' || buf[i] == 'e' ||
              (buf[i] >= 'a' && buf[i] <= 'z')))
            buf[i] = '.';
    return n;
}

static dacvox_status dv_mat_prop(const dv_vox_cursor *c, dv_arena *ar, dacvox_property *p, const char *key,
                                 const char *value)
{
    p->key = dv_arena_strdup(ar, (const uint8_t *)key, strlen(key));
    p->value = dv_arena_strdup(ar, (const uint8_t *)value, strlen(value));
    return p->key && p->value ? DACVOX_OK : dv_mat_oom(c);
}

dacvox_status dv_vox_parse_matt(dv_vox_cursor *c, dv_arena *ar, dv_vox_file *f)
{
    /* Property bits 0..6 carry one float each, in bit order; bit 7 (total power) none. */
    static const char *const bit_keys[8] = {"_plastic", "_rough", "_spec", "_ior",
                                            "_att",     "_power", "_glow", "_total_power"};
    size_t at = c->pos;
    int32_t id, type;
    uint32_t weight_bits, bits, b, n = 0;
    float weight;
    dacvox_material *m;
    dacvox_property *props;
    char buf[32];
    dacvox_status s;
    if ((s = dv_vox_i32(c, "material id", &id)) != DACVOX_OK) return s;
    if ((s = dv_vox_i32(c, "material type", &type)) != DACVOX_OK) return s;
    if ((s = dv_vox_u32(c, "material weight", &weight_bits)) != DACVOX_OK) return s;
    if ((s = dv_vox_u32(c, "property bits", &bits)) != DACVOX_OK) return s;
    if (id < 0 || id > 255)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "material id %ld is not a palette index 0..255", (long)id);
    if (type < 0 || type > 3)
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at + 4, "material type %ld is not 0..3", (long)type);
    weight = dv_f32_bits(weight_bits);
    props = (dacvox_property *)dv_arena_alloc_array(ar, 10, sizeof *props);
    if (!props || !(m = dv_mat_slot(f, (uint32_t)id))) return dv_mat_oom(c);
    m->type = (dacvox_material_type)type; /* 0..3: diffuse, metal, glass, emit, as in MATL */
    m->weight = weight;
    if (type == DACVOX_MATERIAL_METAL) m->metal = weight;
    if (type == DACVOX_MATERIAL_GLASS) m->trans = weight;
    if (type == DACVOX_MATERIAL_EMIT) m->emit = weight;
    if ((s = dv_mat_prop(c, ar, &props[n++], "_type", dv_type_names[type])) != DACVOX_OK) return s;
    dv_format_float(buf, sizeof buf, weight);
    if ((s = dv_mat_prop(c, ar, &props[n++], "_weight", buf)) != DACVOX_OK) return s;
    for (b = 0; b < 8; b++) {
        uint32_t u;
        float v = 1.0f;
        if (!(bits & (1u << b))) continue;
        if (b < 7) {
            if ((s = dv_vox_u32(c, bit_keys[b], &u)) != DACVOX_OK) return s;
            v = dv_f32_bits(u);
        }
        if (b == 1) m->rough = v;
        if (b == 2) m->spec = v;
        if (b == 3) m->ior = v;
        if (b == 4) m->att = v;
        if (b == 5) m->flux = v;
        if (b == 6) m->ldr = v;
        dv_format_float(buf, sizeof buf, v);
        if ((s = dv_mat_prop(c, ar, &props[n++], bit_keys[b], buf)) != DACVOX_OK) return s;
    }
    m->properties = props;
    m->num_properties = n;
    return DACVOX_OK;
}
