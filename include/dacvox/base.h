/*
 * libdacvox's base declarations, included by every other public header: version, export
 * macro, status codes, error detail, allocator, voxel, palette entry and brick callback.
 * Applications include "dacvox/dacvox.h" (everything) or the headers they use; each public
 * header includes what it needs, in any order.
 */
#ifndef DACVOX_BASE_H
#define DACVOX_BASE_H

#include <stddef.h>
#include <stdint.h>

#define DACVOX_VERSION_MAJOR 0
#define DACVOX_VERSION_MINOR 1
#define DACVOX_VERSION_PATCH 0
/* One number, comparable: major * 10000 + minor * 100 + patch. */
#define DACVOX_VERSION (DACVOX_VERSION_MAJOR * 10000 + DACVOX_VERSION_MINOR * 100 + DACVOX_VERSION_PATCH)
#define DACVOX_VERSION_STRING "0.1.0"

#if defined(_WIN32) && !defined(DACVOX_STATIC)
#  if defined(DACVOX_BUILDING)
#    define DACVOX_API __declspec(dllexport)
#  else
#    define DACVOX_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define DACVOX_API __attribute__((visibility("default")))
#else
#  define DACVOX_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* DACVOX_VERSION of the library actually linked (may differ from the header's). */
DACVOX_API unsigned dacvox_version(void);
DACVOX_API const char *dacvox_version_string(void);

/* Result of every fallible call. Values are fixed forever; retired values stay reserved. */
typedef enum dacvox_status {
    DACVOX_OK = 0,
    DACVOX_ERROR_INVALID_ARGUMENT = 1, /* NULL where not allowed, bad option, wrong struct_size */
    DACVOX_ERROR_OUT_OF_MEMORY = 2,    /* the allocator returned NULL */
    DACVOX_ERROR_IO = 3,               /* a file could not be opened, read, written or renamed */
    DACVOX_ERROR_NOT_VOX = 4,          /* not a MagicaVoxel .vox file (bad magic) */
    DACVOX_ERROR_TRUNCATED = 5,        /* the data ends inside a structure it announces */
    DACVOX_ERROR_MALFORMED = 6,        /* inconsistent structure: sizes that lie, values out of range */
    DACVOX_ERROR_UNSUPPORTED = 7,      /* well-formed but not supported (a version, a compression) */
    DACVOX_ERROR_SCENE_GRAPH = 8,      /* scene graph cycle, dangling or duplicate id, too deep */
    DACVOX_ERROR_LIMIT = 9,            /* a configured resource limit would be exceeded */
    DACVOX_ERROR_NOT_BLOB = 10,        /* not a .dacvox blob (bad magic) */
    DACVOX_ERROR_BLOB_VERSION = 11,    /* blob format version this library cannot read */
    DACVOX_ERROR_CHECKSUM = 12,        /* a CRC32C does not match */
    DACVOX_ERROR_INVALID_BLOB = 13,    /* the blob fails validation (the message says which rule) */
    DACVOX_ERROR_BUFFER_TOO_SMALL = 14,/* a caller-owned output buffer is too small */
    DACVOX_ERROR_CANCELLED = 15,       /* a user callback asked to stop */
    DACVOX_ERROR_INTERNAL = 16         /* a bug in libdacvox: please report it */
} dacvox_status;

/* A short static lower-case description ("ok", "out of memory", ...); never NULL. */
DACVOX_API const char *dacvox_status_string(dacvox_status status);

/* Optional allocator, per object (never global). NULL everywhere means malloc/free.
 * alloc(user, size) returns NULL on failure (size is never 0); free(user, NULL) must be
 * accepted. The library never reallocates in place: it allocates, copies and frees. */
typedef struct dacvox_allocator {
    void *(*alloc)(void *user, size_t size);
    void (*free)(void *user, void *ptr);
    void *user;
} dacvox_allocator;

/* Frees memory the library handed to the caller, with the allocator it was made with
 * (NULL = free()). ptr may be NULL. */
DACVOX_API void dacvox_free(const dacvox_allocator *allocator, void *ptr);

#define DACVOX_NO_OFFSET UINT64_MAX

/* Error detail, filled by any call that fails when the caller passes one (may be NULL).
 * On success it is left untouched. */
typedef struct dacvox_error {
    dacvox_status status;
    char where[16];    /* .vox chunk id ("XYZI"), blob section ("level 3"), or "" */
    uint64_t offset;   /* byte offset in the input where the problem was found, or DACVOX_NO_OFFSET */
    char message[256]; /* one line, no trailing newline, NUL-terminated */
} dacvox_error;

/* One occupied world cell: the unit cube [x,x+1)x[y,y+1)x[z,z+1), MagicaVoxel axes (z up).
 * c is the palette index as stored in the file (1..255; 0 is never used for a voxel). */
typedef struct dacvox_voxel {
    int32_t x, y, z;
    uint8_t c;
    uint8_t reserved[3]; /* zero */
} dacvox_voxel;

/* A palette entry. */
typedef struct dacvox_rgba {
    uint8_t r, g, b, a;
} dacvox_rgba;

/* Bricks: the unit in which scenes too large to list voxel by voxel are produced and built.
 * A brick is the cube of side `side` (a power of two) with minimum corner (x0, y0, z0).
 * A brick function either classifies the whole brick (EMPTY, or FULL of one colour *fill)
 * or writes side^3 colour bytes into cells (x fastest, then y, then z; 0 = empty) and
 * answers DENSE. Returning anything but DACVOX_OK stops the caller with that status. */
typedef enum dacvox_brick_kind {
    DACVOX_BRICK_EMPTY = 0,
    DACVOX_BRICK_FULL = 1,
    DACVOX_BRICK_DENSE = 2
} dacvox_brick_kind;

typedef dacvox_status (*dacvox_brick_fn)(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side,
                                         uint8_t *cells, dacvox_brick_kind *kind, uint8_t *fill);

#ifdef __cplusplus
}
#endif

#endif /* DACVOX_BASE_H */
