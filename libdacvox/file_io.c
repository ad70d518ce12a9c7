/* Whole-file reads and atomic writes (temporary file in the same directory, fsync, rename). */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "util.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if !defined(_WIN32)
#  include <fcntl.h>
#  include <sys/stat.h>
#  include <unistd.h>
#endif

dacvox_status dv_read_file(const char *path, const dacvox_allocator *a, uint64_t max_size, void **out,
                           size_t *out_size, dacvox_error *err)
{
    FILE *f;
    long end;
    size_t size, got;
    void *buf;
    if (!path || !out || !out_size)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL argument");
    *out = NULL;
    *out_size = 0;
    f = fopen(path, "rb");
    if (!f)
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "cannot open '%s': %s", path,
                        strerror(errno));
    if (fseek(f, 0, SEEK_END) != 0 || (end = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "cannot read '%s' (not a regular file?)",
                        path);
    }
    if ((uint64_t)end > max_size || (uint64_t)end > (uint64_t)SIZE_MAX) {
        fclose(f);
        return dv_error(err, DACVOX_ERROR_LIMIT, NULL, DACVOX_NO_OFFSET,
                        "'%s' is %ld bytes, more than the limit of %llu", path, end,
                        (unsigned long long)max_size);
    }
    size = (size_t)end;
    buf = dv_alloc(a, size);
    if (!buf) {
        fclose(f);
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "out of memory reading '%s'",
                        path);
    }
    got = size ? fread(buf, 1, size, f) : 0;
    if (got != size || ferror(f)) {
        fclose(f);
        dv_free(a, buf);
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "error reading '%s'", path);
    }
    fclose(f);
    *out = buf;
    *out_size = size;
    return DACVOX_OK;
}

dacvox_status dv_atomic_open(dv_atomic_file *f, const char *path, dacvox_error *err)
{
    size_t n;
    f->file = NULL;
    f->path = NULL;
    f->tmp_path[0] = '\0';
    if (!path || !*path)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "empty output path");
    n = strlen(path);
    if (n > DV_ATOMIC_PATH_MAX)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                        "output path of %lu bytes is longer than %d", (unsigned long)n, DV_ATOMIC_PATH_MAX);
    f->path = path;
#if !defined(_WIN32)
    {
        char name[sizeof f->tmp_path];
        int fd;
        memcpy(name, path, n);
        memcpy(name + n, ".tmp-XXXXXX", 12);
        fd = mkstemp(name);
        if (fd < 0) {
            int e = errno;
            return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "cannot create a file next to '%s': %s",
                            path, strerror(e));
        }
        memcpy(f->tmp_path, name, n + 12); /* only a file that exists is ever removed */
        (void)fchmod(fd, 0644); /* mkstemp makes 0600; outputs are ordinary files */
        f->file = fdopen(fd, "wb");
        if (!f->file) {
            close(fd);
            dv_atomic_abort(f);
            return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "cannot open a file next to '%s'", path);
        }
    }
#else
    snprintf(f->tmp_path, sizeof f->tmp_path, "%s.tmp", path);
    f->file = fopen(f->tmp_path, "wb");
    if (!f->file) {
        f->tmp_path[0] = '\0';
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "cannot create '%s.tmp'", path);
    }
#endif
    return DACVOX_OK;
}

#if !defined(_WIN32)
/* Makes a rename durable: fsync the directory that holds path (best effort). */
static void dv_sync_parent(const char *path)
{
    char dir[DV_ATOMIC_PATH_MAX + 1];
    const char *slash = strrchr(path, '/');
    size_t n = slash ? (size_t)(slash - path) : 0;
    int fd;
    if (!slash) memcpy(dir, ".", 2);
    else if (n == 0) memcpy(dir, "/", 2);
    else {
        memcpy(dir, path, n);
        dir[n] = '\0';
    }
    fd = open(dir, O_RDONLY);
    if (fd < 0) return;
    (void)fsync(fd);
    close(fd);
}
#endif

dacvox_status dv_atomic_write(dv_atomic_file *f, const void *data, size_t size, dacvox_error *err)
{
    if (!f->file) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "file not open");
    if (size && fwrite(data, 1, size, (FILE *)f->file) != size)
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "error writing '%s': %s", f->path,
                        strerror(errno));
    return DACVOX_OK;
}

dacvox_status dv_atomic_commit(dv_atomic_file *f, dacvox_error *err)
{
    FILE *file = (FILE *)f->file;
    int bad;
    if (!file) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "file not open");
    bad = fflush(file) != 0 || ferror(file);
#if !defined(_WIN32)
    if (!bad) bad = fsync(fileno(file)) != 0;
#endif
    bad |= fclose(file) != 0;
    f->file = NULL;
    if (bad) {
        dv_atomic_abort(f);
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "error writing output file");
    }
    if (rename(f->tmp_path, f->path) != 0) {
        int e = errno;
        char msg[200];
        snprintf(msg, sizeof msg, "cannot rename onto '%s': %s", f->path, strerror(e));
        dv_atomic_abort(f);
        return dv_error(err, DACVOX_ERROR_IO, NULL, DACVOX_NO_OFFSET, "%s", msg);
    }
    f->tmp_path[0] = '\0';
#if !defined(_WIN32)
    dv_sync_parent(f->path);
#endif
    f->path = NULL;
    return DACVOX_OK;
}

void dv_atomic_abort(dv_atomic_file *f)
{
    if (f->file) {
        fclose((FILE *)f->file);
        f->file = NULL;
    }
    if (f->tmp_path[0]) {
        remove(f->tmp_path);
        f->tmp_path[0] = '\0';
    }
    f->path = NULL;
}

dacvox_status dv_write_file_atomic(const char *path, const void *data, size_t size, dacvox_error *err)
{
    dv_atomic_file f;
    dacvox_status s = dv_atomic_open(&f, path, err);
    if (s != DACVOX_OK) return s;
    s = dv_atomic_write(&f, data, size, err);
    if (s != DACVOX_OK) {
        dv_atomic_abort(&f);
        return s;
    }
    return dv_atomic_commit(&f, err);
}
