/* The scene graph walk: from node 0 down to every shape, composing transforms
 * (world = R_root * ... * (R_leaf * q + t_leaf) ... + t_root), hidden flags and layers, in
 * scene order (depth first, children in listed order). Nodes may be shared by several
 * parents (MagicaVoxel's instanced groups); a node met again on its own path is a cycle.
 * The walk is iterative, so a deep graph cannot overflow the C stack. Without a graph a
 * file's first (or frame-selected) model is one instance at identity. */
#include "vox_internal.h"

#include <stdio.h>
#include <string.h>

typedef struct dv_walk_frame {
    uint32_t node;    /* index into the node array */
    uint32_t next;    /* next child to visit */
    dv_rot rot;       /* composed down to and including this node */
    int64_t t[3];
    int hidden;
} dv_walk_frame;

typedef struct dv_graph {
    const dv_vox_node *nodes;
    uint32_t num_nodes;
    uint32_t *by_id; /* node indices sorted by id */
    uint8_t *on_path;
    dacvox_error *err;
} dv_graph;

static const char *dv_kind_name(int kind)
{
    return kind == DV_NODE_TRN ? "nTRN" : kind == DV_NODE_GRP ? "nGRP" : "nSHP";
}

static dacvox_status dv_graph_fail(const dv_graph *g, dacvox_status status, const dv_vox_node *at, const char *fmt,
                                   ...) DV_PRINTF(4, 5);
static dacvox_status dv_graph_fail(const dv_graph *g, dacvox_status status, const dv_vox_node *at, const char *fmt,
                                   ...)
{
    char msg[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return dv_error(g->err, status, dv_kind_name(at->kind), at->offset, "%s chunk at byte %llu: %s",
                    dv_kind_name(at->kind), (unsigned long long)at->offset, msg);
}

/* Sort node indices by id (heap sort: in place, no recursion, O(n log n) whatever the input). */
static int dv_id_less(const dv_graph *g, uint32_t a, uint32_t b)
{
    const dv_vox_node *na = &g->nodes[a], *nb = &g->nodes[b];
    return na->id != nb->id ? na->id < nb->id : a < b;
}

static void dv_sift(const dv_graph *g, uint32_t *v, size_t root, size_t n)
{
    for (;;) {
        size_t child = 2 * root + 1;
        uint32_t t;
        if (child >= n) return;
        if (child + 1 < n && dv_id_less(g, v[child], v[child + 1])) child++;
        if (!dv_id_less(g, v[root], v[child])) return;
        t = v[root];
        v[root] = v[child];
        v[child] = t;
        root = child;
    }
}

static void dv_sort_by_id(const dv_graph *g, uint32_t *v, size_t n)
{
    size_t i;
    for (i = n / 2; i-- > 0;) dv_sift(g, v, i, n);
    for (i = n; i-- > 1;) {
        uint32_t t = v[0];
        v[0] = v[i];
        v[i] = t;
        dv_sift(g, v, 0, i);
    }
}

static int dv_find(const dv_graph *g, int32_t id, uint32_t *index)
{
    size_t lo = 0, hi = g->num_nodes;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        int32_t m = g->nodes[g->by_id[mid]].id;
        if (m == id) {
            *index = g->by_id[mid];
            return 1;
        }
        if (m < id) lo = mid + 1;
        else hi = mid;
    }
    return 0;
}

/* Layer flags once per nTRN, sorted lookups: the walk stays O(visits log nodes). */
static dacvox_status dv_graph_prepare(dv_graph *g, dv_vox_file *f)
{
    dv_vox_node *nodes = (dv_vox_node *)f->nodes.data;
    dacvox_layer *sorted;
    uint32_t i;
    size_t nl = f->layers.len;
    for (i = 0; i < g->num_nodes; i++) g->by_id[i] = i;
    dv_sort_by_id(g, g->by_id, g->num_nodes);
    for (i = 1; i < g->num_nodes; i++) {
        const dv_vox_node *a = &nodes[g->by_id[i - 1]], *b = &nodes[g->by_id[i]];
        if (a->id == b->id)
            return dv_graph_fail(g, DACVOX_ERROR_SCENE_GRAPH, b, "node id %ld is already used by the %s chunk at byte %llu",
                                 (long)b->id, dv_kind_name(a->kind), (unsigned long long)a->offset);
    }
    /* layers sorted by id (stable: the first LAYR of an id wins, as the first node would) */
    sorted = (dacvox_layer *)dv_alloc_array(f->a, nl, sizeof *sorted);
    if (!sorted) return dv_error(g->err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
    {
        dacvox_voxel *keys = (dacvox_voxel *)dv_alloc_array(f->a, 2 * nl, sizeof *keys);
        size_t k;
        if (!keys) {
            dv_free(f->a, sorted);
            return dv_error(g->err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
        }
        /* reuse the stable voxel sort: x = layer id, y = position */
        for (k = 0; k < nl; k++) {
            keys[k].x = ((const dacvox_layer *)f->layers.data)[k].id;
            keys[k].y = (int32_t)k;
            keys[k].z = 0;
        }
        dv_voxels_sort(keys, keys + nl, nl);
        for (k = 0; k < nl; k++) sorted[k] = ((const dacvox_layer *)f->layers.data)[keys[k].y];
        dv_free(f->a, keys);
    }
    for (i = 0; i < g->num_nodes; i++) {
        size_t lo = 0, hi = nl;
        if (nodes[i].kind != DV_NODE_TRN) continue;
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (sorted[mid].id < nodes[i].layer) lo = mid + 1;
            else hi = mid;
        }
        nodes[i].layer_hidden = lo < nl && sorted[lo].id == nodes[i].layer && sorted[lo].hidden;
    }
    dv_free(f->a, sorted);
    return DACVOX_OK;
}

typedef struct dv_walk {
    dv_graph *g;
    const dacvox_vox_options *o;
    uint32_t num_models;
    dv_walk_frame *stack;
    uint32_t depth, max_depth;
    uint64_t visits;
    dv_vec *instances;
} dv_walk;

static dacvox_status dv_emit(dv_walk *w, const dv_walk_frame *parent, const dv_vox_node *shp)
{
    const dv_vox_node *trn = &w->g->nodes[parent->node];
    dacvox_instance *in;
    int i;
    if (shp->min_model < 0 || (uint32_t)shp->max_model >= w->num_models)
        return dv_graph_fail(w->g, DACVOX_ERROR_SCENE_GRAPH, shp, "shape node %ld refers to model %ld, the file has %lu",
                             (long)shp->id, (long)(shp->min_model < 0 ? shp->min_model : shp->max_model),
                             (unsigned long)w->num_models);
    for (i = 0; i < 3; i++)
        if (parent->t[i] < INT32_MIN || parent->t[i] > INT32_MAX)
            return dv_graph_fail(w->g, DACVOX_ERROR_MALFORMED, shp,
                                 "the composed translation of shape node %ld is out of range (%lld)", (long)shp->id,
                                 (long long)parent->t[i]);
    in = (dacvox_instance *)dv_vec_push(w->instances);
    if (!in) return dv_error(w->g->err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
    in->model = (uint32_t)shp->model;
    in->node_id = (uint32_t)shp->id;
    in->layer = trn->layer;
    in->rotation = dv_rot_to_byte(&parent->rot);
    memcpy(in->matrix, parent->rot.m, sizeof in->matrix);
    for (i = 0; i < 3; i++) in->translation[i] = (int32_t)parent->t[i];
    in->hidden = parent->hidden || trn->layer_hidden;
    in->name = trn->name;
    return DACVOX_OK;
}

/* Pushes the frame of a transform or group below `parent` (NULL for the root). */
static void dv_push(dv_walk *w, const dv_walk_frame *parent, uint32_t index)
{
    const dv_vox_node *n = &w->g->nodes[index];
    dv_walk_frame *fr = &w->stack[w->depth++];
    fr->node = index;
    fr->next = 0;
    w->g->on_path[index] = 1;
    if (parent) {
        fr->rot = parent->rot;
        memcpy(fr->t, parent->t, sizeof fr->t);
        fr->hidden = parent->hidden;
    } else {
        dv_rot_identity(&fr->rot);
        fr->t[0] = fr->t[1] = fr->t[2] = 0;
        fr->hidden = 0;
    }
    if (n->kind == DV_NODE_TRN) {
        /* world = R_acc * (R_n * q + t_n) + t_acc */
        int64_t t[3], rt[3];
        t[0] = n->t[0];
        t[1] = n->t[1];
        t[2] = n->t[2];
        dv_rot_apply(&fr->rot, t, rt);
        fr->t[0] += rt[0];
        fr->t[1] += rt[1];
        fr->t[2] += rt[2];
        dv_rot_mul(&fr->rot, &n->rot, &fr->rot);
        fr->hidden |= n->hidden;
    }
}

/* Enters child `id` of the node of frame `parent`: checks, then pushes its frame or, for a
 * shape, emits its instance. */
static dacvox_status dv_enter(dv_walk *w, const dv_walk_frame *parent, int32_t id, unsigned allowed_kinds)
{
    dv_graph *g = w->g;
    const dv_vox_node *from = &g->nodes[parent->node];
    uint32_t index;
    const dv_vox_node *n;
    if (!dv_find(g, id, &index))
        return dv_graph_fail(g, DACVOX_ERROR_SCENE_GRAPH, from, "node %ld refers to node %ld, which does not exist",
                             (long)from->id, (long)id);
    n = &g->nodes[index];
    if (!(allowed_kinds & (1u << n->kind)))
        return dv_graph_fail(g, DACVOX_ERROR_SCENE_GRAPH, from, "%s node %ld has a child of the wrong kind: %s node %ld",
                             dv_kind_name(from->kind), (long)from->id, dv_kind_name(n->kind), (long)id);
    if (g->on_path[index])
        return dv_graph_fail(g, DACVOX_ERROR_SCENE_GRAPH, from, "cycle: node %ld leads back to node %ld",
                             (long)from->id, (long)id);
    if (++w->visits > w->o->max_nodes)
        return dv_graph_fail(g, DACVOX_ERROR_LIMIT, from,
                             "the walk from node 0 visits more than max_nodes (%lu) nodes (shared subtrees count "
                             "once per parent)",
                             (unsigned long)w->o->max_nodes);
    if (n->kind == DV_NODE_SHP) return dv_emit(w, parent, n);
    if (w->depth >= w->max_depth)
        return dv_graph_fail(g, DACVOX_ERROR_LIMIT, from, "the scene graph is deeper than max_depth (%lu)",
                             (unsigned long)w->o->max_depth);
    dv_push(w, parent, index);
    return DACVOX_OK;
}

static dacvox_status dv_walk_graph(dv_walk *w)
{
    const dv_vox_node *nodes = w->g->nodes;
    uint32_t root;
    dacvox_status s;
    if (!dv_find(w->g, 0, &root))
        return dv_graph_fail(w->g, DACVOX_ERROR_SCENE_GRAPH, &nodes[0], "the scene graph has no node 0 (its root)");
    if (nodes[root].kind != DV_NODE_TRN)
        return dv_graph_fail(w->g, DACVOX_ERROR_SCENE_GRAPH, &nodes[root], "the root node 0 is not a transform (nTRN)");
    w->visits = 1;
    dv_push(w, NULL, root);
    while (w->depth > 0) {
        dv_walk_frame *fr = &w->stack[w->depth - 1];
        const dv_vox_node *n = &nodes[fr->node];
        if (n->kind == DV_NODE_TRN && fr->next == 0) {
            fr->next = 1;
            s = dv_enter(w, fr, n->child, (1u << DV_NODE_GRP) | (1u << DV_NODE_SHP));
        } else if (n->kind == DV_NODE_GRP && fr->next < n->num_children) {
            int32_t id = (int32_t)dv_load_le32(n->children + 4 * (size_t)fr->next);
            fr->next++;
            s = dv_enter(w, fr, id, 1u << DV_NODE_TRN);
        } else {
            w->g->on_path[fr->node] = 0;
            w->depth--;
            continue;
        }
        if (s != DACVOX_OK) return s;
    }
    return DACVOX_OK;
}

dacvox_status dv_vox_build_instances(dv_vox_file *f, const dacvox_vox_options *o, dacvox_scene *scene,
                                     dacvox_error *err)
{
    dv_vec instances;
    dacvox_instance *out;
    dacvox_status s = DACVOX_OK;
    size_t i;
    dv_vec_init(&instances, sizeof(dacvox_instance), f->a);
    if (f->nodes.len == 0) {
        /* No graph: one model is the scene; several (0.98 PACK animations) are frames. */
        if (f->models.len > 0) {
            dacvox_instance *in = (dacvox_instance *)dv_vec_push(&instances);
            dv_rot id;
            if (!in) return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
            in->model = o->frame == DACVOX_FRAME_STATIC ? 0u : (uint32_t)o->frame % (uint32_t)f->models.len;
            in->node_id = UINT32_MAX;
            in->layer = -1;
            dv_rot_identity(&id);
            in->rotation = dv_rot_to_byte(&id);
            memcpy(in->matrix, id.m, sizeof in->matrix);
        }
    } else {
        dv_graph g;
        dv_walk w;
        g.nodes = (const dv_vox_node *)f->nodes.data;
        g.num_nodes = (uint32_t)f->nodes.len;
        g.err = err;
        g.by_id = (uint32_t *)dv_alloc_array(f->a, g.num_nodes, sizeof *g.by_id);
        g.on_path = (uint8_t *)dv_calloc_array(f->a, g.num_nodes, 1);
        memset(&w, 0, sizeof w);
        w.g = &g;
        w.o = o;
        w.num_models = (uint32_t)f->models.len;
        /* a path never holds a node twice, so it is at most num_nodes long */
        w.max_depth = o->max_depth < g.num_nodes ? o->max_depth : g.num_nodes;
        w.stack = (dv_walk_frame *)dv_alloc_array(f->a, w.max_depth, sizeof *w.stack);
        w.instances = &instances;
        if (!g.by_id || !g.on_path || !w.stack)
            s = dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
        if (s == DACVOX_OK) s = dv_graph_prepare(&g, f);
        if (s == DACVOX_OK) s = dv_walk_graph(&w);
        dv_free(f->a, g.by_id);
        dv_free(f->a, g.on_path);
        dv_free(f->a, w.stack);
    }
    if (s == DACVOX_OK) {
        out = (dacvox_instance *)dv_arena_alloc_array(dv_scene_arena(scene), instances.len, sizeof *out);
        if (!out) s = dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, "", DACVOX_NO_OFFSET, "out of memory");
    }
    if (s == DACVOX_OK) {
        if (instances.len) memcpy(out, instances.data, instances.len * sizeof *out);
        scene->instances = out;
        scene->num_instances = (uint32_t)instances.len;
        for (i = 0; i < instances.len; i++) {
            if (!out[i].name) out[i].name = "";
            scene->num_hidden_instances += out[i].hidden != 0;
        }
    }
    dv_vec_free(&instances);
    return s;
}
