/*
 * MagicaVoxel .vox reading and writing (versions 150 and 200).
 *
 * Reading gives a dacvox_scene: the models as stored, the scene graph flattened into
 * instances (composed rotation + translation, hidden flag), layers, palette, materials, and
 * the flattened voxel stream in world cells:
 *     world = floor(R * (p + 0.5 - floor(size / 2)) + t)        (exact integer arithmetic)
 * Hidden instances are excluded from the voxel stream unless include_hidden is set.
 * Where instances overlap, MagicaVoxel's precedence applies (version >= 200: the first
 * instance in scene order wins; older files: the last).
 *
 * Every input is untrusted: truncation, lying sizes, overflowing SIZE products, voxels outside
 * their model, cycles or dangling ids in the scene graph give an error status and a message
 * (dacvox_error: chunk id in `where`, byte offset in `offset`) - never a crash, an over-read
 * or an unbounded allocation. Memory use is a small multiple of the input size plus the
 * voxel output. docs/VOX.md lists what is accepted and why. In short:
 *   - Any version number is accepted (150 and 200 are what MagicaVoxel writes); the overlap
 *     rule switches at 200.
 *   - Within one model, XYZI behaves like MagicaVoxel's dense grid: a later entry for the same
 *     cell replaces an earlier one, and colour index 0 means empty. Such entries are skipped
 *     and counted (num_zero_color_voxels, num_overwritten_voxels), never an error.
 *   - A voxel outside its model's SIZE is an error (DACVOX_ERROR_MALFORMED): no reader can
 *     place it.
 *   - RGBA chunks of 1020 bytes (255 entries) are accepted as well as the usual 1024.
 *   - Teardown's compressed TDCZ chunk gives DACVOX_ERROR_UNSUPPORTED; a SLAB6/Build-engine
 *     .vox (three int32 dimensions, no magic) gives DACVOX_ERROR_NOT_VOX saying so.
 *   - Nodes may be shared (several nTRN above one nGRP or nSHP, as MagicaVoxel writes for
 *     instanced groups); a cycle, a dangling or duplicate id, or a child of the wrong kind
 *     (nTRN -> nGRP|nSHP, nGRP -> nTRN, node 0 an nTRN) is DACVOX_ERROR_SCENE_GRAPH.
 *
 * Thread safety: reading shares nothing; a scene is immutable after it is returned.
 */
#ifndef DACVOX_VOX_H
#define DACVOX_VOX_H

#include "dacvox/base.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DACVOX_FRAME_STATIC (-1)

typedef struct dacvox_vox_options {
    size_t struct_size;                 /* sizeof(dacvox_vox_options) */
    const dacvox_allocator *allocator;  /* NULL: malloc/free; kept by the scene for destroy */
    int include_hidden;                 /* nonzero: hidden instances go into the voxel stream */
    /* DACVOX_FRAME_STATIC (default): the first keyframe listed in each nTRN and the first
     * model listed in each nSHP. Frame N >= 0: in each nTRN/nSHP the entry with the largest
     * _f <= N (an entry without _f is frame 0; if none qualifies, the first listed); in a
     * file with several models and no scene graph, model N modulo the model count. */
    int32_t frame;
    int flatten;                        /* nonzero (default): compute voxels[] and the bbox */
    /* Resource limits: exceeding one gives DACVOX_ERROR_LIMIT. 0 is invalid (there is no
     * "unlimited"); defaults in dacvox_vox_options_defaults. */
    uint64_t max_file_bytes;            /* input size, default 1 GiB */
    /* default 1<<25; applies both to the XYZI voxels of all models together and to the
     * voxels placed by all flattened instances together (before overlaps are merged). Placing
     * costs 32 bytes per voxel, so a small file of many instances can make the reader hold at
     * most about 32 * max_voxels bytes (1 GiB by default) besides what its size accounts for */
    uint64_t max_voxels;
    uint32_t max_model_side;            /* each SIZE dimension, default 2048 (MagicaVoxel: 256) */
    /* scene-graph nodes, default 1<<20; applies to the node chunks and to the node visits
     * of the flattening walk (a shared subtree counts once per parent) */
    uint32_t max_nodes;
    uint32_t max_depth;                 /* nTRN/nGRP nodes above a shape on one path, default 4096 */
} dacvox_vox_options;

/* Fills every field with its default (struct_size included). */
DACVOX_API void dacvox_vox_options_defaults(dacvox_vox_options *options);

typedef struct dacvox_model {
    uint32_t size[3];        /* SIZE x, y, z */
    uint32_t num_voxels;
    const uint8_t *xyzi;     /* num_voxels * 4 bytes: x, y, z, colour index, as in XYZI */
} dacvox_model;

typedef struct dacvox_instance {
    uint32_t model;          /* index into scene->models */
    uint32_t node_id;        /* id of the nSHP node, or UINT32_MAX without a scene graph */
    int32_t layer;           /* layer id of the nearest nTRN, or -1 */
    uint8_t rotation;        /* composed rotation, MagicaVoxel _r byte encoding */
    int8_t matrix[9];        /* the same rotation, row-major 3x3 of -1/0/1 */
    int32_t translation[3];  /* composed translation, world cells */
    int hidden;              /* hidden by its nTRN, its layer or an enclosing group */
    const char *name;        /* _name of the nTRN above the shape, or "" */
} dacvox_instance;

typedef struct dacvox_layer {
    int32_t id;
    const char *name;        /* "" when absent */
    int hidden;
    dacvox_rgba color;       /* _color, or 255,255,255,255 when absent */
} dacvox_layer;

typedef enum dacvox_material_type {
    DACVOX_MATERIAL_DIFFUSE = 0,
    DACVOX_MATERIAL_METAL = 1,
    DACVOX_MATERIAL_GLASS = 2,
    DACVOX_MATERIAL_EMIT = 3,
    DACVOX_MATERIAL_BLEND = 4,
    DACVOX_MATERIAL_MEDIA = 5,
    DACVOX_MATERIAL_CLOUD = 6
} dacvox_material_type;

typedef struct dacvox_property {
    const char *key;
    const char *value;
} dacvox_property;

/* One palette entry's material (MATL, or the older MATT). Numeric fields are 0 unless set. */
typedef struct dacvox_material {
    uint32_t index;              /* palette index 0..255 */
    dacvox_material_type type;
    float weight, rough, spec, ior, att, flux, emit, ldr, metal, alpha, trans;
    uint32_t num_properties;     /* every key/value as stored (MATT properties as named keys) */
    const dacvox_property *properties;
} dacvox_material;

typedef struct dacvox_scene {
    uint32_t version;                   /* 150, 200, ... as in the file header */
    uint32_t num_models;
    const dacvox_model *models;
    uint32_t num_instances;             /* all instances, hidden ones included */
    const dacvox_instance *instances;
    uint32_t num_hidden_instances;
    uint32_t num_layers;
    const dacvox_layer *layers;
    dacvox_rgba palette[256];           /* palette[c] is the colour of index c; [0] unused */
    int has_palette;                    /* an RGBA chunk was present (else the default palette) */
    uint32_t num_materials;             /* materials defined by MATL/MATT */
    const dacvox_material *materials;
    int has_imap;
    uint8_t imap[256];                  /* IMAP as stored (display order only; never remaps c) */
    uint32_t num_color_names;           /* NOTE chunk */
    const char *const *color_names;
    uint64_t num_zero_color_voxels;     /* XYZI entries with colour index 0 (empty, skipped) */
    uint64_t num_overwritten_voxels;    /* XYZI entries replaced by a later one of the same model cell */
    uint32_t num_cameras;               /* rCAM chunks seen (skipped) */
    uint32_t num_render_objects;        /* rOBJ chunks seen (skipped) */
    uint32_t num_unknown_chunks;        /* chunks skipped because unknown */
    /* Flattened voxel stream: distinct world cells, sorted by (x, y, z). */
    uint64_t num_voxels;
    const dacvox_voxel *voxels;
    int32_t bbox_min[3], bbox_max[3];   /* inclusive; all 0 when num_voxels == 0 */
    void *internal_;                    /* owned by the library */
} dacvox_scene;

/* Reads a .vox from memory. *out receives a scene to free with dacvox_scene_destroy (on
 * failure *out is NULL). options may be NULL (defaults); an options struct_size smaller than
 * sizeof(dacvox_vox_options), a zero limit or a frame below DACVOX_FRAME_STATIC is
 * DACVOX_ERROR_INVALID_ARGUMENT. data may be NULL only when size is 0. data is not
 * referenced after the call returns. err may be NULL. */
DACVOX_API dacvox_status dacvox_vox_read_memory(const void *data, size_t size, const dacvox_vox_options *options,
                                                dacvox_scene **out, dacvox_error *err);
/* The same from a file (at most options->max_file_bytes bytes, else DACVOX_ERROR_LIMIT). */
DACVOX_API dacvox_status dacvox_vox_read_file(const char *path, const dacvox_vox_options *options,
                                              dacvox_scene **out, dacvox_error *err);
/* Frees a scene and everything it points to. NULL is a no-op. */
DACVOX_API void dacvox_scene_destroy(dacvox_scene *scene);

/* A scene that holds just a voxel stream and a palette (no models, no graph): what
 * generators and numpy arrays produce. Voxels are copied, deduplicated (the last one of a
 * cell wins) and sorted; c == 0 is DACVOX_ERROR_INVALID_ARGUMENT. voxels may be NULL when
 * count is 0. palette may be NULL (default palette; has_palette is then 0). version is 200. */
DACVOX_API dacvox_status dacvox_scene_from_voxels(const dacvox_voxel *voxels, size_t count,
                                                  const dacvox_rgba *palette /* 256 or NULL */,
                                                  const dacvox_allocator *allocator, dacvox_scene **out,
                                                  dacvox_error *err);

/* MagicaVoxel's default palette (256 entries, entry c = colour of index c). */
DACVOX_API const dacvox_rgba *dacvox_default_palette(void);

/* ---- writing ----
 * The writer produces files that MagicaVoxel and this reader load with every voxel in its
 * world cell. The extent (bounding box) is cut into cubes of max_model_side from its minimum
 * corner; each non-empty cube becomes one model (SIZE = its voxels' bounding box, XYZI in
 * input order), listed bottom-up (z, then y, then x), and placed by an nTRN translation
 * t = min + floor(size / 2), which the reading formula maps back exactly for even and odd
 * sizes. The scene graph (nTRN 0 -> nGRP 1 -> nTRN 2+2m -> nSHP 3+2m, one LAYR 0) is left out
 * only for a single model that is already centred. Every int32 coordinate can be written.
 * Memory: 4 bytes per voxel (the XYZI payloads, bucketed by model), tables proportional to
 * the number of models, at most 2 MiB for the duplicate check and a 64 KiB output buffer;
 * all of it is allocated before the first byte is written. */
typedef struct dacvox_vox_write_options {
    size_t struct_size;                 /* sizeof(dacvox_vox_write_options) */
    const dacvox_allocator *allocator;  /* NULL: malloc/free */
    uint32_t version;                   /* 150 (default) or 200; the file's header number */
    uint32_t max_model_side;            /* 1..256: split into models of at most this side, default 256 */
} dacvox_vox_write_options;

DACVOX_API void dacvox_vox_write_options_defaults(dacvox_vox_write_options *options);

/* Receives the bytes of a .vox as they are produced; return DACVOX_OK to continue. Any other
 * status stops the writer, which returns it. */
typedef dacvox_status (*dacvox_write_fn)(void *user, const void *data, size_t size);

/* Writes voxels (world cells, any order) as a .vox whose reader gives back exactly these
 * cells and colours. palette may be NULL: no RGBA chunk, so readers use MagicaVoxel's default
 * palette; otherwise palette[c] is written as the colour of index c (RGBA entry c - 1).
 * options may be NULL (defaults). DACVOX_ERROR_INVALID_ARGUMENT for a voxel with c == 0, two
 * voxels in one cell (the message names the cell), bad options or NULL pointers; all input is
 * checked before the first call to write. DACVOX_ERROR_LIMIT when the file would exceed the
 * format's 2 GiB (about 500 M voxels). */
DACVOX_API dacvox_status dacvox_vox_write(const dacvox_voxel *voxels, size_t count, const dacvox_rgba *palette,
                                          const dacvox_vox_write_options *options, dacvox_write_fn write,
                                          void *user, dacvox_error *err);
/* The same into a file, atomically (temporary file next to path + rename): on any failure no
 * file is left and an existing file at path is untouched. */
DACVOX_API dacvox_status dacvox_vox_write_file(const char *path, const dacvox_voxel *voxels, size_t count,
                                               const dacvox_rgba *palette, const dacvox_vox_write_options *options,
                                               dacvox_error *err);
/* Writes a scene's flattened voxel stream (hidden instances as the scene was read) with its
 * 256-entry palette and its materials as MATL chunks (index 0 as id 256, as MagicaVoxel
 * numbers them): every stored property verbatim, then _type and the nonzero typed fields
 * that no stored property gives. Models, instances and layers are not kept: the file has the
 * writer's own models. A scene read with flatten = 0 has no voxels and writes an empty model. */
DACVOX_API dacvox_status dacvox_vox_write_scene_file(const char *path, const dacvox_scene *scene,
                                                     const dacvox_vox_write_options *options, dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_VOX_H */
