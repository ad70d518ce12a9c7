/* Scene-graph node chunks: nTRN (transform), nGRP (group), nSHP (shape). The frame the
 * caller asked for is chosen here; every frame's _r, _t and _f must parse, whichever is
 * chosen, so that a file is valid or not independently of the option. */
#include "vox_internal.h"

#include <string.h>

/* The rule of dacvox_vox_options.frame: the entry with the largest _f <= frame (no _f is
 * frame 0), else the first listed; DACVOX_FRAME_STATIC is the first listed. */
typedef struct dv_frame_pick {
    int32_t frame;
    uint32_t best;
    int64_t best_f;
} dv_frame_pick;

static void dv_pick_init(dv_frame_pick *p, int32_t frame)
{
    p->frame = frame;
    p->best = 0;
    p->best_f = -1;
}

static void dv_pick_offer(dv_frame_pick *p, uint32_t i, int64_t f)
{
    if (p->frame == DACVOX_FRAME_STATIC) return;
    if (f <= p->frame && f > p->best_f) {
        p->best = i;
        p->best_f = f;
    }
}

static dacvox_status dv_frame_index(dv_vox_cursor *c, size_t at, const dv_vox_dict *d, int64_t *f)
{
    dv_vox_str v;
    *f = 0;
    if (dv_vox_dict_get(d, "_f", &v) && !dv_vox_parse_ints(v, f, 1, 0, INT32_MAX))
        return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "frame index _f '%.*s' is not an integer >= 0",
                           (int)(v.len > 32 ? 32 : v.len), (const char *)v.p);
    return DACVOX_OK;
}

static dacvox_status dv_node_trn(dv_vox_cursor *c, const dacvox_vox_options *o, dv_arena *ar, dv_vox_node *n,
                                 const dv_vox_dict *attr)
{
    int32_t reserved;
    uint32_t nframes, i;
    dv_vox_str v;
    dv_frame_pick pick;
    dacvox_status s;
    if ((s = dv_vox_i32(c, "child node id", &n->child)) != DACVOX_OK) return s;
    if ((s = dv_vox_i32(c, "reserved id", &reserved)) != DACVOX_OK) return s;
    if ((s = dv_vox_i32(c, "layer id", &n->layer)) != DACVOX_OK) return s;
    if ((s = dv_vox_count(c, "frame count", 4, &nframes)) != DACVOX_OK) return s;
    n->name = "";
    if (dv_vox_dict_get(attr, "_name", &v) && !(n->name = dv_arena_strdup(ar, v.p, v.len)))
        return dv_vox_fail(c, DACVOX_ERROR_OUT_OF_MEMORY, c->pos, "out of memory");
    n->hidden = dv_vox_dict_get(attr, "_hidden", &v) && dv_vox_str_eq(v, "1");
    dv_rot_identity(&n->rot);
    dv_pick_init(&pick, o->frame);
    for (i = 0; i < nframes; i++) {
        size_t at = c->pos;
        dv_vox_dict d;
        int64_t f, r = 0, t[3] = {0, 0, 0};
        dv_rot rot;
        if ((s = dv_vox_dict_read(c, "frame attributes", &d)) != DACVOX_OK) return s;
        if ((s = dv_frame_index(c, at, &d, &f)) != DACVOX_OK) return s;
        if (dv_vox_dict_get(&d, "_r", &v) && !dv_vox_parse_ints(v, &r, 1, 0, 255))
            return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "rotation _r '%.*s' is not an integer 0..255",
                               (int)(v.len > 32 ? 32 : v.len), (const char *)v.p);
        dv_rot_identity(&rot);
        if (dv_vox_dict_get(&d, "_r", &v) && !dv_rot_from_byte((uint32_t)r, &rot))
            return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at,
                               "rotation _r %ld is not a signed permutation (rows 0 and 1 use columns %ld and %ld)",
                               (long)r, (long)(r & 3), (long)((r >> 2) & 3));
        if (dv_vox_dict_get(&d, "_t", &v) && !dv_vox_parse_ints(v, t, 3, INT32_MIN, INT32_MAX))
            return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "translation _t '%.*s' is not three integers",
                               (int)(v.len > 48 ? 48 : v.len), (const char *)v.p);
        dv_pick_offer(&pick, i, f);
        if (i == pick.best) {
            n->rot = rot;
            n->t[0] = (int32_t)t[0];
            n->t[1] = (int32_t)t[1];
            n->t[2] = (int32_t)t[2];
        }
    }
    return DACVOX_OK;
}

static dacvox_status dv_node_grp(dv_vox_cursor *c, dv_vox_node *n)
{
    dacvox_status s = dv_vox_count(c, "child count", 4, &n->num_children);
    if (s != DACVOX_OK) return s;
    return dv_vox_bytes(c, "child ids", (size_t)n->num_children * 4, &n->children);
}

static dacvox_status dv_node_shp(dv_vox_cursor *c, const dacvox_vox_options *o, dv_vox_node *n)
{
    uint32_t count, i;
    dv_frame_pick pick;
    size_t at = c->pos;
    dacvox_status s = dv_vox_count(c, "model count", 8, &count);
    if (s != DACVOX_OK) return s;
    if (count == 0) return dv_vox_fail(c, DACVOX_ERROR_MALFORMED, at, "shape node %ld lists no model", (long)n->id);
    dv_pick_init(&pick, o->frame);
    for (i = 0; i < count; i++) {
        int32_t model;
        dv_vox_dict d;
        int64_t f;
        at = c->pos;
        if ((s = dv_vox_i32(c, "model id", &model)) != DACVOX_OK) return s;
        if ((s = dv_vox_dict_read(c, "model attributes", &d)) != DACVOX_OK) return s;
        if ((s = dv_frame_index(c, at, &d, &f)) != DACVOX_OK) return s;
        if (i == 0 || model < n->min_model) n->min_model = model;
        if (i == 0 || model > n->max_model) n->max_model = model;
        dv_pick_offer(&pick, i, f);
        if (i == pick.best) n->model = model;
    }
    return DACVOX_OK;
}

dacvox_status dv_vox_parse_node(dv_vox_cursor *c, int kind, const dacvox_vox_options *o, dv_arena *ar,
                                dv_vox_node *n)
{
    dv_vox_dict attr;
    dacvox_status s;
    n->kind = kind;
    if ((s = dv_vox_i32(c, "node id", &n->id)) != DACVOX_OK) return s;
    if ((s = dv_vox_dict_read(c, "node attributes", &attr)) != DACVOX_OK) return s;
    if (kind == DV_NODE_TRN) return dv_node_trn(c, o, ar, n, &attr);
    if (kind == DV_NODE_GRP) return dv_node_grp(c, n);
    return dv_node_shp(c, o, n);
}
