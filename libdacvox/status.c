/* Version and status strings. */
#include "dacvox/dacvox.h"

unsigned dacvox_version(void) { return DACVOX_VERSION; }

const char *dacvox_version_string(void) { return DACVOX_VERSION_STRING; }

const char *dacvox_status_string(dacvox_status status)
{
    switch (status) {
    case DACVOX_OK: return "ok";
    case DACVOX_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case DACVOX_ERROR_OUT_OF_MEMORY: return "out of memory";
    case DACVOX_ERROR_IO: return "I/O error";
    case DACVOX_ERROR_NOT_VOX: return "not a MagicaVoxel .vox file";
    case DACVOX_ERROR_TRUNCATED: return "truncated data";
    case DACVOX_ERROR_MALFORMED: return "malformed data";
    case DACVOX_ERROR_UNSUPPORTED: return "unsupported feature";
    case DACVOX_ERROR_SCENE_GRAPH: return "invalid scene graph";
    case DACVOX_ERROR_LIMIT: return "resource limit exceeded";
    case DACVOX_ERROR_NOT_BLOB: return "not a .dacvox blob";
    case DACVOX_ERROR_BLOB_VERSION: return "unsupported blob format version";
    case DACVOX_ERROR_CHECKSUM: return "checksum mismatch";
    case DACVOX_ERROR_INVALID_BLOB: return "invalid blob";
    case DACVOX_ERROR_BUFFER_TOO_SMALL: return "buffer too small";
    case DACVOX_ERROR_CANCELLED: return "cancelled";
    case DACVOX_ERROR_INTERNAL: return "internal error";
    }
    return "unknown status";
}
