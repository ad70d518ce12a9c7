/* Internal interfaces of the .vox reader: the scene's arena, bounded reading of chunk
 * content, signed-permutation rotations, the parsed file, the scene-graph walk and the
 * flattening into world cells. Not part of the public API. */
#ifndef DACVOX_VOX_INTERNAL_H
#define DACVOX_VOX_INTERNAL_H

#include "util.h"

/* ---- arena (vox_arena.c): everything a scene owns, freed at once ---- */
typedef struct dv_arena_block dv_arena_block;
typedef struct dv_arena {
    const dacvox_allocator *a;
    dv_arena_block *head;
} dv_arena;
void dv_arena_init(dv_arena *ar, const dacvox_allocator *a);
void *dv_arena_alloc(dv_arena *ar, size_t size); /* zeroed, 16-byte aligned; NULL on OOM */
void *dv_arena_alloc_array(dv_arena *ar, size_t n, size_t elem); /* NULL on OOM or overflow */
char *dv_arena_strdup(dv_arena *ar, const uint8_t *s, size_t len); /* NUL-terminated copy */
void dv_arena_free(dv_arena *ar);

/* ---- scene lifetime (vox_scene.c) ---- */
/* A zeroed scene whose internal_ holds a copy of *a (NULL: malloc/free) and an arena. */
dacvox_scene *dv_scene_new(const dacvox_allocator *a);
dv_arena *dv_scene_arena(dacvox_scene *scene);

/* ---- stable sort of voxels by (x, y, z), runs of one cell (vox_sort.c) ---- */
void dv_voxels_sort(dacvox_voxel *v, dacvox_voxel *tmp, size_t n); /* tmp: n entries */
/* Keeps one voxel per cell of a sorted array (the first or the last of each run);
 * returns the new count. */
size_t dv_voxels_unique(dacvox_voxel *v, size_t n, int keep_last);

/* ---- bounded reading of one chunk's content (vox_cursor.c) ---- */
typedef struct dv_vox_cursor {
    const uint8_t *data; /* the whole input; offsets below are from its start */
    size_t pos, end;     /* next byte to read, end of this chunk's content */
    char id[5];          /* chunk id for messages, non-printable bytes as '?' */
    dacvox_error *err;
} dv_vox_cursor;

typedef struct dv_vox_str {
    const uint8_t *p;
    size_t len;
} dv_vox_str;

/* A DICT (int32 count, then count key/value STRINGs), checked once, kept as its bytes. */
typedef struct dv_vox_dict {
    const uint8_t *p;
    size_t size;
    uint32_t count;
} dv_vox_dict;

void dv_vox_cursor_init(dv_vox_cursor *c, const uint8_t *data, size_t pos, size_t end, const uint8_t id[4],
                        dacvox_error *err);
/* Fills err with "<id> chunk at byte <offset>: <message>" and returns status. */
dacvox_status dv_vox_fail(const dv_vox_cursor *c, dacvox_status status, uint64_t offset, const char *fmt, ...)
    DV_PRINTF(4, 5);
/* Each read fails with DACVOX_ERROR_MALFORMED naming `what` when the chunk ends first. */
dacvox_status dv_vox_u32(dv_vox_cursor *c, const char *what, uint32_t *v);
dacvox_status dv_vox_i32(dv_vox_cursor *c, const char *what, int32_t *v);
/* A count of items of at least min_item_bytes each: also checked against the bytes left. */
dacvox_status dv_vox_count(dv_vox_cursor *c, const char *what, size_t min_item_bytes, uint32_t *n);
dacvox_status dv_vox_bytes(dv_vox_cursor *c, const char *what, size_t n, const uint8_t **p);
dacvox_status dv_vox_string(dv_vox_cursor *c, const char *what, dv_vox_str *s);
dacvox_status dv_vox_dict_read(dv_vox_cursor *c, const char *what, dv_vox_dict *d);
/* Walks a checked dict: *pos starts at 0; returns 0 after the last pair. */
int dv_vox_dict_next(const dv_vox_dict *d, size_t *pos, dv_vox_str *key, dv_vox_str *value);
int dv_vox_dict_get(const dv_vox_dict *d, const char *key, dv_vox_str *value); /* first match */
int dv_vox_str_eq(dv_vox_str s, const char *z);

/* Text values, locale-independent. n integers separated by spaces, each in [lo, hi]. */
int dv_vox_parse_ints(dv_vox_str s, int64_t *out, unsigned n, int64_t lo, int64_t hi);
int dv_vox_parse_float(dv_vox_str s, float *out); /* [-]digits[.digits][e[+-]digits] */

/* ---- rotations: MagicaVoxel's _r byte (vox_rotation.c) ---- */
/* Row-major 3x3 signed permutation matrix. */
typedef struct dv_rot {
    int8_t m[9];
} dv_rot;
void dv_rot_identity(dv_rot *r);
/* Bits 0-1: column of row 0's non-zero entry, bits 2-3: row 1's, bits 4-6: signs of rows
 * 0-2 (1 = negative). Returns 0 (r untouched) for any other value. */
int dv_rot_from_byte(uint32_t byte, dv_rot *r);
uint8_t dv_rot_to_byte(const dv_rot *r);
void dv_rot_mul(const dv_rot *a, const dv_rot *b, dv_rot *out); /* out = a * b; out may alias */
void dv_rot_apply(const dv_rot *r, const int64_t v[3], int64_t out[3]);

/* ---- the parsed file (vox_chunks.c, vox_nodes.c, vox_material.c) ---- */
enum { DV_NODE_TRN = 1, DV_NODE_GRP = 2, DV_NODE_SHP = 3 };

typedef struct dv_vox_node {
    int32_t id;
    int kind;
    uint64_t offset;          /* byte offset of the node's chunk */
    /* nTRN, its frame chosen by options->frame */
    int32_t child, layer;
    int hidden;               /* its own _hidden */
    int layer_hidden;         /* its layer's _hidden (filled by the graph walk) */
    const char *name;         /* _name (scene arena) or "" */
    dv_rot rot;
    int32_t t[3];
    /* nGRP: child ids, little-endian int32, pointing into the input */
    uint32_t num_children;
    const uint8_t *children;
    /* nSHP: the model chosen by options->frame, and the range of all listed models */
    int32_t model, min_model, max_model;
} dv_vox_node;

/* A model's voxels as MagicaVoxel's grid holds them: one per cell (the last XYZI entry),
 * colour 0 dropped; 4 bytes x, y, z, c each. Temporary (freed with the dv_vox_file). */
typedef struct dv_vox_cells {
    uint8_t *xyzc;
    size_t count;
} dv_vox_cells;

typedef struct dv_vox_file {
    const dacvox_allocator *a; /* temporaries */
    dv_vec models;             /* dacvox_model; xyzi in the scene arena */
    dv_vec cells;              /* dv_vox_cells, one per model */
    dv_vec nodes;              /* dv_vox_node */
    dv_vec layers;             /* dacvox_layer */
    dv_vec color_names;        /* const char * */
    dacvox_material *materials; /* 256 slots by palette index, or NULL before the first */
    uint8_t material_defined[256];
    uint64_t total_voxels;
    int pending_size;          /* a SIZE waits for its XYZI */
    uint32_t size[3];
    uint64_t size_offset;
} dv_vox_file;

void dv_vox_file_init(dv_vox_file *f, const dacvox_allocator *a);
void dv_vox_file_free(dv_vox_file *f);

/* Parses every chunk into f and the scene's palette, counters and arena. */
dacvox_status dv_vox_parse(const uint8_t *data, size_t size, const dacvox_vox_options *o, dacvox_scene *scene,
                           dv_vox_file *f, dacvox_error *err);
dacvox_status dv_vox_parse_node(dv_vox_cursor *c, int kind, const dacvox_vox_options *o, dv_arena *ar,
                                dv_vox_node *n);
dacvox_status dv_vox_parse_matl(dv_vox_cursor *c, dv_arena *ar, dv_vox_file *f);
dacvox_status dv_vox_parse_matt(dv_vox_cursor *c, dv_arena *ar, dv_vox_file *f);

/* ---- from the parsed file to the scene (vox_graph.c, vox_flatten.c) ---- */
/* Walks the scene graph from node 0 (or applies the no-graph rules): scene->instances. */
dacvox_status dv_vox_build_instances(dv_vox_file *f, const dacvox_vox_options *o, dacvox_scene *scene,
                                     dacvox_error *err);
/* Places every included instance's cells in world cells: scene->voxels and the bbox. */
dacvox_status dv_vox_flatten(const dv_vox_file *f, const dacvox_vox_options *o, dacvox_scene *scene,
                             dacvox_error *err);

#endif
