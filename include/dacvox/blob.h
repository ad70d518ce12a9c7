/*
 * The .dacvox blob: one buffer of little-endian 32-bit words that is both the file and the GPU
 * buffer (read by GLSL as one uint[] SSBO). docs/FORMAT.md specifies it word by word.
 *
 * How to use:
 *   1. Build a DAG (dacvox/build.h) and encode it:  dacvox_blob_encode()
 *      or do both in one call:                     dacvox_blob_from_scene() / dacvox_blob_from_voxels()
 *   2. Save it:                                    dacvox_blob_write_file()  (atomic)
 *   3. Load it:                                    dacvox_blob_read_file()   (reads and validates)
 *      or, for words from elsewhere (a mapped file, a network), dacvox_blob_validate() them first.
 *   4. Use a validated blob: dacvox_blob_lookup(), dacvox_blob_decode_voxels(), dacvox_blob_get_stats(),
 *      or upload the words as they are to the GPU.
 *   5. Free blob words with dacvox_free(allocator, words) (the allocator they were made with).
 *
 * What a blob holds: a header (identity, scene box, section table, CRC32C of header and
 * payload), a directory with one record per inner DAG level, and per inner level the 8-bit
 * child masks interleaved with their rank directory (so child c of node i is entry
 * rank(8i + c) of the level's pointers) and the pointers themselves - level-local child
 * indices, stored either as a DAC with optimal widths or as a plain fixed-width array,
 * whichever the cost model below prefers. Then the leaf table, the palette and the materials.
 *
 * Untrusted input: dacvox_blob_validate proves everything decoding and traversal assume, in
 * time linear in the blob and without allocating. After it succeeds, lookup, decode, stats and
 * the GPU traversal cannot read outside the blob. Functions that take words the caller did
 * not validate say so.
 *
 * Thread safety: no global state; a blob is never modified after encoding, so any number of
 * threads may read one blob at once.
 */
#ifndef DACVOX_BLOB_H
#define DACVOX_BLOB_H

#include "dacvox/base.h"
#include "dacvox/build.h"
#include "dacvox/vox.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The format version this library writes. It reads every 1.x blob: older minors fully, newer
 * minors as far as 1.0 defines them (a minor version only adds; a major one breaks). */
#define DACVOX_BLOB_FORMAT_MAJOR 1
#define DACVOX_BLOB_FORMAT_MINOR 0

/* The cost model's default price of one expected 32-bit read per child fetch, in bits per
 * pointer (see dacvox_blob_options.read_cost). On the shared corpus it keeps the blobs within
 * 1.2% of their smallest size (read_cost 0) while cutting the expected reads per child fetch
 * by a fifth (6.1 -> 5.0 in geometry-only blobs); docs/FORMAT.md has the whole curve. */
#define DACVOX_BLOB_DEFAULT_READ_COST 0.25

/* A layout choice the encoder makes per blob or per level: by the cost model, or forced. */
typedef enum dacvox_blob_choice {
    DACVOX_BLOB_AUTO = 0,   /* whichever the cost model finds cheaper (default) */
    DACVOX_BLOB_NEVER = 1,
    DACVOX_BLOB_ALWAYS = 2  /* wherever possible */
} dacvox_blob_choice;

typedef struct dacvox_blob_options {
    size_t struct_size;                /* sizeof(dacvox_blob_options) */
    const dacvox_allocator *allocator; /* NULL: malloc/free; the blob words are made with it */
    /* Cost model, per inner level: the encoding that minimises
     *     size in bits + read_cost * pointers * expected 32-bit reads per child fetch
     * among the plain fixed-width array and the optimal DACs of 2..dac_max_levels levels, with
     * or without a stored pointer for singly referenced children (unique_children). read_cost 0
     * gives the smallest blob; a large one favours plain arrays (1-2 reads per fetch) over
     * DACs (3-4, more when a value continues). Finite, >= 0. */
    double read_cost;
    uint32_t dac_max_levels;           /* 1..8 DAC levels at most (1 = always plain), default 8 */
    int force_plain;                   /* nonzero: every level's DAC is one plain level */
    int force_dac;                     /* nonzero: every level the smallest DAC, whatever its reads */
    /* Children referenced once need no stored pointer: their index follows from a second rank
     * directory over "unique" bits (docs/FORMAT.md). AUTO: where the cost model prefers it. */
    dacvox_blob_choice unique_children;
    /* Geometry-only blobs with 2^3 leaves: the last level's pointers may be the 8-bit leaf masks
     * themselves instead of indices into a leaf table. ALWAYS on another kind of DAG is
     * INVALID_ARGUMENT; other blobs ignore AUTO and NEVER. */
    dacvox_blob_choice leaf_masks_inline;
    int keep_all_materials;            /* nonzero: store every material given (see encode) */
    int omit_checksums;                /* nonzero: CRC words zero and the flag clear */
} dacvox_blob_options;

DACVOX_API void dacvox_blob_options_defaults(dacvox_blob_options *options);

/* Encodes a DAG (2^3 or 4^3 leaves; leaf side 1 is INVALID_ARGUMENT) into a new blob.
 * palette: 256 entries (entry c = colour of index c) or NULL. A colour blob always carries a
 * palette (NULL: MagicaVoxel's default palette); a geometry-only blob carries one only when
 * given. Only the entries up to the highest colour index the cells hold are stored (entry 1 for
 * a geometry-only blob; dacvox_blob_get_palette returns the rest as zeros).
 * materials: num_materials records (NULL when 0), palette indices distinct, types known.
 * Stored are those of colours the blob uses whose type is not diffuse (an index without a
 * record is plain diffuse: MagicaVoxel writes a MATL for every index, with parameters a diffuse
 * surface ignores), or all of them with keep_all_materials; their properties (strings) are
 * not stored. options may be NULL (defaults).
 * On success *words (allocated with options->allocator; free with dacvox_free) holds *num_words
 * words; the same DAG and arguments always give the same bytes. The blob's exact size is only
 * known once each level's widths are planned, so the encoder allocates it rather than taking a
 * caller buffer (a worst-case bound would be several times too large). On failure *words is
 * NULL and nothing is leaked. LIMIT when the blob would exceed 2^32 - 1 words. */
DACVOX_API dacvox_status dacvox_blob_encode(const dacvox_dag *dag, const dacvox_rgba *palette,
                                            const dacvox_material *materials, uint32_t num_materials,
                                            const dacvox_blob_options *options, uint32_t **words,
                                            size_t *num_words, dacvox_error *err);

/* Builds the DAG of a voxel stream with build_options (mode, leaf side; NULL = defaults) and
 * encodes it with blob_options (NULL = defaults), freeing the DAG. The blob words come from
 * blob_options->allocator. */
DACVOX_API dacvox_status dacvox_blob_from_voxels(const dacvox_voxel *voxels, size_t count,
                                                 const dacvox_rgba *palette,
                                                 const dacvox_build_options *build_options,
                                                 const dacvox_blob_options *blob_options, uint32_t **words,
                                                 size_t *num_words, dacvox_error *err);

/* The same for a scene: its flattened voxels (hidden instances as the scene was read), and in
 * colour mode its palette and materials (a geometry-only blob gets neither). */
DACVOX_API dacvox_status dacvox_blob_from_scene(const dacvox_scene *scene, const dacvox_build_options *build_options,
                                                const dacvox_blob_options *blob_options, uint32_t **words,
                                                size_t *num_words, dacvox_error *err);

/* Checks num_words words (the whole blob, nothing after it) against every rule of
 * docs/FORMAT.md: magic, version, header fields, flags, reserved words, both CRC32Cs, every
 * offset and size inside the blob, sections in order without overlap and zero between them,
 * every rank directory and DAC table consistent, every child index below its target level's
 * node count, every mask and leaf non-empty, materials sorted and known. Linear time, no
 * allocation. Two facts need a full walk and are checked by dacvox_blob_decode_voxels instead:
 * that the voxel count and bounding box in the header are those of the cells.
 * Returns NOT_BLOB (bad magic), BLOB_VERSION (unknown major), TRUNCATED (fewer words than
 * announced), CHECKSUM, or INVALID_BLOB, with the rule, section and byte offset in *err. */
DACVOX_API dacvox_status dacvox_blob_validate(const uint32_t *words, size_t num_words, dacvox_error *err);

/* ---- reading a validated blob ---- */

/* Colour index of world cell (x, y, z): 0 when empty or outside the scene, else 1..255
 * (always 1 in a geometry-only blob). words must have passed dacvox_blob_validate. */
DACVOX_API uint32_t dacvox_blob_lookup(const uint32_t *words, int32_t x, int32_t y, int32_t z);

/* The cells of the cube of side `side` (1..DACVOX_BUILD_MAX_BRICK_SIDE, any corner, world cells)
 * with minimum corner (x0, y0, z0), as dacvox_blob_lookup gives them, into cells[x + side * (y +
 * side * z)] (x, y, z relative to the corner; every one of the side^3 bytes is written, 0 where
 * empty or outside the scene); *occupied = the number of nonzero bytes. In time linear in the
 * nodes overlapping the cube. A dacvox_brick_fn can wrap it (kind DENSE, or EMPTY when nothing is
 * occupied) to rebuild a blob of any size into another DAG with dacvox_dag_build_bricks, in the
 * memory of one brick. INVALID_ARGUMENT for a NULL pointer or a side out of range. words must
 * have passed dacvox_blob_validate. */
DACVOX_API dacvox_status dacvox_blob_decode_cube(const uint32_t *words, int32_t x0, int32_t y0, int32_t z0,
                                                 uint32_t side, uint8_t *cells, uint64_t *occupied,
                                                 dacvox_error *err);

typedef enum dacvox_blob_encoding {
    DACVOX_BLOB_PLAIN = 1, /* fixed-width array */
    DACVOX_BLOB_DAC = 2    /* Directly Addressable Codes, 2..8 levels */
} dacvox_blob_encoding;

typedef struct dacvox_blob_level_stats {
    uint32_t nodes;                /* unique nodes of this inner level */
    uint32_t pointers;             /* child pointers (set mask bits) */
    uint32_t targets;              /* what they index: next level's nodes, leaves, or 256 masks */
    uint32_t unique;               /* children found without a stored pointer (referenced once) */
    dacvox_blob_encoding encoding; /* of the stored pointers (pointers - unique of them) */
    uint32_t dac_levels;           /* 0 (every stored pointer is 0) .. 8 */
    uint8_t dac_widths[8];         /* chunk bits of each DAC level */
    uint64_t masks_rank_bytes;     /* child masks + rank directory (+ unique masks + theirs) */
    uint64_t pointer_bytes;        /* the pointer array or DAC, its small tables included */
} dacvox_blob_level_stats;

typedef struct dacvox_blob_stats {
    uint32_t format_major, format_minor;
    uint64_t voxels;
    int32_t origin[3];
    int32_t bbox_min[3], bbox_max[3]; /* inclusive; all 0 when there are no voxels */
    uint32_t levels;                  /* L: root side 2^L */
    uint32_t inner_levels;
    uint32_t leaf_side;               /* 2 or 4 */
    int geometry_only;
    int leaf_masks_inline;
    int checksums;
    uint32_t leaves;                  /* records in the leaf table (0 with inline masks) */
    uint32_t materials;
    int has_palette;
    uint32_t palette_entries;         /* entries stored: 0, or 1 + the highest colour index a cell holds */
    uint64_t nodes_total;             /* inner nodes over all levels */
    uint64_t pointers_total;
    dacvox_blob_level_stats level[DACVOX_DAG_MAX_LEVELS]; /* [0, inner_levels) filled, the rest zero */
    /* Bytes per section; they add up to bytes_total. */
    uint64_t bytes_total, bytes_header, bytes_directory, bytes_masks_rank, bytes_pointers, bytes_leaves,
        bytes_palette, bytes_materials, bytes_padding;
    double bits_per_voxel;            /* 8 * bytes_total / voxels (0 when there are none) */
} dacvox_blob_stats;

/* Validates the blob, then fills *stats. */
DACVOX_API dacvox_status dacvox_blob_get_stats(const uint32_t *words, size_t num_words, dacvox_blob_stats *stats,
                                           dacvox_error *err);

/* The GLSL specialisation of a blob (glsl/README.md, "Specialising the shader"): writes into
 * text the NUL-terminated #define lines of DACVOX_LEAF_KIND, DACVOX_DAC_LEVELS,
 * DACVOX_UNIQUE_CHILDREN and DACVOX_INNER_LEVELS for what this blob uses. Put them before
 * glsl/dacvox.glsl: the shader then leaves out the code for leaf kinds, DAC depths and unique
 * children the blob does not have, sizes its per-ray stack for the blob's inner levels, and
 * traces faster; blobs that need more are empty scenes to it. Validates the blob
 * first (its status and *err on failure); BUFFER_TOO_SMALL when the lines do not fit capacity
 * bytes (DACVOX_GLSL_DEFINES_SIZE always suffices); UNSUPPORTED for a blob of a later format
 * minor whose header or directory records are larger than this library's (a specialised shader
 * places the records at this format's sizes: trace it with the generic shader). text is "" on
 * any failure. */
#define DACVOX_GLSL_DEFINES_SIZE 128
DACVOX_API dacvox_status dacvox_blob_glsl_defines(const uint32_t *words, size_t num_words, char *text,
                                                  size_t capacity, dacvox_error *err);

/* The palette of a blob that passed dacvox_blob_validate: palette[c] = colour of index c for
 * every stored entry, {0, 0, 0, 0} for the others. A blob stores entries 0 up to the highest
 * colour index its cells hold (so every lookup or traced colour has its entry; a geometry-only
 * blob stores entries 0 and 1 when given a palette, else none). Returns the entries stored,
 * 0 when the blob has no palette (then all 256 are zero). */
DACVOX_API uint32_t dacvox_blob_get_palette(const uint32_t *words, dacvox_rgba palette[256]);

/* Limits for the reading side. */
typedef struct dacvox_blob_read_options {
    size_t struct_size;                /* sizeof(dacvox_blob_read_options) */
    const dacvox_allocator *allocator; /* NULL: malloc/free; outputs are made with it */
    uint64_t max_file_bytes;           /* dacvox_blob_read_file, default 4 GiB */
    uint64_t max_voxels;               /* dacvox_blob_decode_voxels, default 1 << 25 (512 MiB out) */
} dacvox_blob_read_options;

DACVOX_API void dacvox_blob_read_options_defaults(dacvox_blob_read_options *options);

/* Validates the blob and lists its occupied cells sorted by (x, y, z), x most significant,
 * in world cells, with their colour index (1 for every cell of a geometry-only blob).
 * *voxels (NULL when there are none) is allocated with options->allocator; free it with
 * dacvox_free. LIMIT when the blob holds more than options->max_voxels cells (checked before
 * allocating); INVALID_BLOB when the cells do not match the header's voxel count or bounding
 * box. options may be NULL (defaults). On failure *voxels is NULL and nothing is leaked. */
DACVOX_API dacvox_status dacvox_blob_decode_voxels(const uint32_t *words, size_t num_words,
                                                   const dacvox_blob_read_options *options,
                                                   dacvox_voxel **voxels, uint64_t *count, dacvox_error *err);

/* ---- files ---- */

/* Reads a .dacvox file (at most options->max_file_bytes, else LIMIT) and validates it; a file
 * whose size is not a multiple of 4 bytes is TRUNCATED. *words (free with dacvox_free) holds
 * the words in host order. options may be NULL. */
DACVOX_API dacvox_status dacvox_blob_read_file(const char *path, const dacvox_blob_read_options *options,
                                               uint32_t **words, size_t *num_words, dacvox_error *err);

/* Writes num_words words as little-endian bytes to path atomically (a temporary file in the
 * same directory, then a rename): on failure no file is left and an existing path is intact.
 * The words are not validated. */
DACVOX_API dacvox_status dacvox_blob_write_file(const char *path, const uint32_t *words, size_t num_words,
                                                dacvox_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_BLOB_H */
