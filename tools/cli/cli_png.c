/* PNG output through libpng: the image is encoded in memory, then written atomically
 * (temporary file + rename), so a failed render never leaves a partial picture. */
#include "cli_output.h"
#include "cli_render.h"

#include "util.h"

#include <png.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

typedef struct png_sink {
    unsigned char *data;
    size_t len, cap;
    int oom;
} png_sink;

static void sink_write(png_structp png, png_bytep bytes, png_size_t n)
{
    png_sink *s = (png_sink *)png_get_io_ptr(png);
    if (s->oom) return;
    if (s->len + n > s->cap) {
        size_t cap = s->cap ? s->cap : 65536;
        unsigned char *p;
        while (cap < s->len + n) cap *= 2;
        p = (unsigned char *)realloc(s->data, cap);
        if (!p) {
            s->oom = 1;
            png_error(png, "out of memory");
        }
        s->data = p;
        s->cap = cap;
    }
    memcpy(s->data + s->len, bytes, n);
    s->len += n;
}

static void sink_flush(png_structp png) { (void)png; }

/* libpng reports through these; the message is kept for our one-line error and never printed. */
static void png_fail(png_structp png, png_const_charp msg)
{
    char *buf = (char *)png_get_error_ptr(png);
    if (buf) {
        strncpy(buf, msg ? msg : "libpng error", 127);
        buf[127] = '\0';
    }
    png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* Encodes the image; 1 on success (s holds the bytes), 0 with why[] filled. */
static int encode(const uint8_t *rgba, uint32_t width, uint32_t height, png_sink *s, char why[128])
{
    png_structp png;
    png_infop info;
    uint32_t y;
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, why, png_fail, png_warn);
    if (!png) return 0;
    info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return 0;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return 0;
    }
    png_set_write_fn(png, s, sink_write, sink_flush);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER); /* rows are RGBA in memory; the file is RGB */
    for (y = 0; y < height; y++) png_write_row(png, (png_const_bytep)(rgba + (size_t)y * width * 4));
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 1;
}

dacvox_status cli_png_write(const char *path, const uint8_t *rgba, uint32_t width, uint32_t height,
                            dacvox_error *err)
{
    png_sink s;
    char why[128];
    dacvox_status st;
    if (!path || !rgba || width < 1 || height < 1 || width > PNG_USER_WIDTH_MAX || height > PNG_USER_HEIGHT_MAX)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "png", DACVOX_NO_OFFSET, "bad image arguments");
    memset(&s, 0, sizeof s);
    strcpy(why, "cannot create the PNG encoder");
    if (!encode(rgba, width, height, &s, why)) {
        free(s.data);
        return dv_error(err, s.oom ? DACVOX_ERROR_OUT_OF_MEMORY : DACVOX_ERROR_INTERNAL, "png", DACVOX_NO_OFFSET,
                        "PNG encoding failed: %s", why);
    }
    st = cli_write_file(path, s.data, s.len, err); /* atomic, removed on SIGINT/SIGTERM */
    free(s.data);
    return st;
}
