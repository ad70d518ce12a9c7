/*
 * libdacvox - compact GPU-traversable voxel scenes (SVDAG + Directly Addressable Codes).
 *
 * How to use:
 *   1. Read a MagicaVoxel file:  dacvox_vox_read_file()  -> dacvox_scene (see dacvox/vox.h)
 *      or generate a scene:      dacvox_generate()        (see dacvox/generate.h)
 *   2. Every function that can fail returns a dacvox_status and, when the caller passes a
 *      non-NULL dacvox_error*, fills in what went wrong and where (chunk, byte offset).
 *   3. Options structs start with their own size: initialise them with the matching
 *      *_defaults() function, then change fields.
 *   4. Objects are created with a *_create/_read function and freed with the matching
 *      *_destroy function; destroy(NULL) is a no-op.
 *
 * Thread safety: there is no global state. Distinct objects may be used from distinct
 * threads concurrently; one object must not be mutated from two threads at once.
 * The library never prints, never calls abort() or exit(), and treats every input file as
 * untrusted: bad data gives an error status, never a crash or an out-of-bounds read.
 */
#ifndef DACVOX_DACVOX_H
#define DACVOX_DACVOX_H

#include "dacvox/base.h"

#include "dacvox/vox.h"
#include "dacvox/generate.h"
#include "dacvox/build.h"
#include "dacvox/blob.h"
#include "dacvox/render.h"
#include "dacvox/traverse.h"

#endif /* DACVOX_DACVOX_H */
