/* DACVOX_GPU_SPIRV_DIR, a developer's switch: compute programs made from SPIR-V (GL 4.6 or
 * GL_ARB_gl_spirv) instead of GLSL, to time what a driver's SPIR-V front end (the one its Vulkan
 * driver uses) makes of the same shader beside its GLSL compiler (docs/PERFORMANCE.md).
 *
 * A program's sources, concatenated, are named by their 64-bit FNV-1a hash KEY. DIR/KEY.spv,
 * when present, is the program's module (entry point "main"); when absent, DIR/KEY.comp gets
 * the sources and the program is compiled from GLSL as without the switch. bench/gl_spirv.sh
 * turns each DIR/KEY.comp into DIR/KEY.spv (glslangValidator -G --aml), so one run on any GL
 * (llvmpipe) writes the sources that a later run, on the card, loads as SPIR-V. */
#include "gpu_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SPIRV_MAGIC 0x07230203u
#define SPIRV_OP_NAME 5u
#define SPIRV_OP_DECORATE 71u
#define SPIRV_DECORATION_LOCATION 30u
#define SPIRV_MAX_BYTES (16u << 20)

static void source_key(const char *const *sources, size_t count, char key[17])
{
    uint64_t h = 0xcbf29ce484222325u;
    size_t i;
    const unsigned char *c;
    for (i = 0; i < count; i++)
        for (c = (const unsigned char *)sources[i]; *c; c++) h = (h ^ *c) * 0x100000001b3u;
    snprintf(key, 17, "%016llx", (unsigned long long)h);
}

/* DIR/KEY.SUFFIX into path; 0 when it does not fit. */
static int key_path(char *path, size_t size, const char *dir, const char *key, const char *suffix)
{
    return (size_t)snprintf(path, size, "%s/%s.%s", dir, key, suffix) < size;
}

/* The sources into DIR/KEY.comp, unless there already. */
static void write_sources(const char *path, const char *const *sources, size_t count)
{
    FILE *f = fopen(path, "rb");
    if (f) {
        fclose(f);
        return;
    }
    dv_gpu_write_file(path, (const void *const *)sources, NULL, count);
}

int dv_gpu_spirv_find(const char *dir, const char *const *sources, size_t count, uint32_t **code, size_t *bytes)
{
    char key[17], path[4096];
    FILE *f;
    long size;
    uint32_t *words = NULL;
    *code = NULL;
    *bytes = 0;
    source_key(sources, count, key);
    if (!key_path(path, sizeof path, dir, key, "spv")) return 0;
    f = fopen(path, "rb");
    if (!f) {
        if (key_path(path, sizeof path, dir, key, "comp")) write_sources(path, sources, count);
        return 0;
    }
    if (fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) >= 20 && size % 4 == 0 && (unsigned long)size <= SPIRV_MAX_BYTES &&
        fseek(f, 0, SEEK_SET) == 0 && (words = (uint32_t *)malloc((size_t)size)) != NULL &&
        fread(words, 1, (size_t)size, f) == (size_t)size && words[0] == SPIRV_MAGIC) {
        *code = words;
        *bytes = (size_t)size;
    } else {
        free(words);
    }
    fclose(f);
    return *code != NULL;
}

void dv_gpu_spirv_uniforms(dv_gpu_uniform_table *t, const uint32_t *code, size_t bytes)
{
    uint32_t ids[DV_GPU_SPIRV_UNIFORMS];
    size_t n = bytes / 4, at, len, chars;
    unsigned i, count = 0;
    /* the ids that have a Location, then their names; a malformed module stops the walk (the
     * driver reports it) */
    for (at = 5; at < n; at += len) {
        len = code[at] >> 16;
        if (len == 0 || len > n - at) break;
        if ((code[at] & 0xFFFFu) == SPIRV_OP_DECORATE && len == 4 && code[at + 2] == SPIRV_DECORATION_LOCATION &&
            count < DV_GPU_SPIRV_UNIFORMS) {
            ids[count] = code[at + 1];
            t->entry[count].location = (GLint)code[at + 3];
            t->entry[count++].name[0] = '\0';
        }
    }
    for (at = 5; at < n; at += len) {
        len = code[at] >> 16;
        if (len == 0 || len > n - at) break;
        if ((code[at] & 0xFFFFu) != SPIRV_OP_NAME || len < 3) continue;
        chars = (len - 2) * 4; /* a NUL-terminated string, padded to whole words */
        for (i = 0; i < count; i++)
            if (ids[i] == code[at + 1] && chars <= sizeof t->entry[i].name) {
                memcpy(t->entry[i].name, &code[at + 2], chars);
                t->entry[i].name[chars - 1] = '\0';
            }
    }
    t->count = count;
}
