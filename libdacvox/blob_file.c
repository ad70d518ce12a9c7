/* .dacvox files: read (with a size limit) + validate, and atomic writes. The file holds the
 * words as little-endian bytes, so loading is a read and, on a big-endian host only, a swap. */
#include "blob_internal.h"

#include <string.h>

#define DEFAULT_MAX_FILE_BYTES ((uint64_t)4 << 30)
/* 16 bytes a decoded voxel: at most 512 MiB for a blob of any size, however small */
#define DEFAULT_MAX_VOXELS ((uint64_t)1 << 25)

void dacvox_blob_read_options_defaults(dacvox_blob_read_options *options)
{
    if (!options) return;
    memset(options, 0, sizeof *options);
    options->struct_size = sizeof *options;
    options->max_file_bytes = DEFAULT_MAX_FILE_BYTES;
    options->max_voxels = DEFAULT_MAX_VOXELS;
}

dacvox_status dv_blob_check_read_options(const dacvox_blob_read_options *options, dacvox_blob_read_options *out,
                                         dacvox_error *err)
{
    if (!options) {
        dacvox_blob_read_options_defaults(out);
        return DACVOX_OK;
    }
    if (options->struct_size < sizeof *options)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.struct_size is %lu, expected %lu (use dacvox_blob_read_options_defaults)",
                        (unsigned long)options->struct_size, (unsigned long)sizeof *options);
    if (options->max_file_bytes == 0 || options->max_voxels == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.max_file_bytes and options.max_voxels must be positive");
    if (options->allocator && (!options->allocator->alloc || !options->allocator->free))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "options", DACVOX_NO_OFFSET,
                        "options.allocator must set both alloc and free");
    *out = *options;
    out->struct_size = sizeof *out;
    return DACVOX_OK;
}

dacvox_status dacvox_blob_read_file(const char *path, const dacvox_blob_read_options *options, uint32_t **words,
                                    size_t *num_words, dacvox_error *err)
{
    dacvox_blob_read_options o;
    void *buf;
    size_t size, i, n;
    dacvox_status st;
    if (words) *words = NULL;
    if (num_words) *num_words = 0;
    if (!path || !words || !num_words)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "read", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = dv_blob_check_read_options(options, &o, err)) != DACVOX_OK) return st;
    if ((st = dv_read_file(path, o.allocator, o.max_file_bytes, &buf, &size, err)) != DACVOX_OK) return st;
    n = size / 4;
    /* allocations are aligned like malloc's, so the buffer can hold words in place */
    for (i = 0; i < n; i++) {
        uint32_t v = dv_load_le32((const uint8_t *)buf + 4 * i);
        memcpy((uint8_t *)buf + 4 * i, &v, sizeof v);
    }
    if (size % 4) {
        /* not a blob at all says more than a size that is not whole words */
        st = dacvox_blob_validate((const uint32_t *)buf, n, err);
        dv_free(o.allocator, buf);
        if (st == DACVOX_ERROR_NOT_BLOB || st == DACVOX_ERROR_BLOB_VERSION) return st;
        return dv_error(err, DACVOX_ERROR_TRUNCATED, "file", size,
                        "'%s' is %lu bytes, not a whole number of 32-bit words", path, (unsigned long)size);
    }
    if ((st = dacvox_blob_validate((const uint32_t *)buf, n, err)) != DACVOX_OK) {
        dv_free(o.allocator, buf);
        return st;
    }
    *words = (uint32_t *)buf;
    *num_words = n;
    return DACVOX_OK;
}

dacvox_status dacvox_blob_write_file(const char *path, const uint32_t *words, size_t num_words, dacvox_error *err)
{
    uint8_t chunk[4096];
    dv_atomic_file f;
    size_t i = 0;
    dacvox_status st;
    if (!path || (!words && num_words))
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "write", DACVOX_NO_OFFSET, "NULL argument");
    if ((st = dv_atomic_open(&f, path, err)) != DACVOX_OK) return st;
    while (i < num_words) {
        size_t n = num_words - i < sizeof chunk / 4 ? num_words - i : sizeof chunk / 4, k;
        for (k = 0; k < n; k++) dv_store_le32(chunk + 4 * k, words[i + k]);
        if ((st = dv_atomic_write(&f, chunk, 4 * n, err)) != DACVOX_OK) {
            dv_atomic_abort(&f);
            return st;
        }
        i += n;
    }
    return dv_atomic_commit(&f, err); /* removes the temporary file itself on failure */
}
