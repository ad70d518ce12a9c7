/*
 * A minimal host-engine integration in C: what an engine does with libdacvox, minus the
 * engine. Load (or convert) a scene into a blob, hand the blob's bytes to the engine's GPU
 * buffer upload unchanged, find the traversal include for the engine's shaders, and use the
 * same blob on the CPU for gameplay queries (picking, line of sight).
 *
 *     embed_c [scene.vox | scene.dacvox]      (none: a generated 32^3 sphere)
 *
 * Prints one summary line (the C++ twin embed.cpp prints the same one). Built by
 * examples/embed/CMakeLists.txt (find_package), or with pkg-config alone:
 *     cc -std=c99 embed.c $(pkg-config --cflags --libs dacvox) \
 *        -DDACVOX_GLSL_DIR="\"$(pkg-config --variable=glsldir dacvox)\""
 */
#include <dacvox/dacvox.h>

#include <stdio.h>
#include <string.h>

/* Stand-in for the engine's renderer: glBufferData(GL_SHADER_STORAGE_BUFFER, bytes, data, ...). */
static unsigned long engine_upload_checksum(const void *data, size_t bytes)
{
    const unsigned char *p = (const unsigned char *)data;
    unsigned long h = 5381;
    size_t i;
    for (i = 0; i < bytes; i++) h = (h * 33u + p[i]) & 0xFFFFFFFFul;
    return h;
}

static int fail(const dacvox_error *e)
{
    fprintf(stderr, "embed_c: %s (%s)\n", e->message, e->where);
    return 1;
}

int main(int argc, char **argv)
{
    dacvox_error err;
    dacvox_scene *scene = NULL;
    uint32_t *words = NULL;
    size_t num_words = 0;
    dacvox_traversal tr;
    dacvox_blob_stats stats;
    dacvox_hit hit;
    float origin[3], dir[3] = {0.0f, 0.0f, -1.0f};
    char line[128] = "", defines[DACVOX_GLSL_DEFINES_SIZE];
    unsigned spec[4];
    uint8_t cube[8 * 8 * 8];
    uint64_t occupied = 0;
    FILE *f;
    size_t len = argc > 1 ? strlen(argv[1]) : 0;

    /* 1. A blob: read a .dacvox as it is, or convert a .vox / generated scene once at load. */
    if (argc > 1 && len > 7 && strcmp(argv[1] + len - 7, ".dacvox") == 0) {
        if (dacvox_blob_read_file(argv[1], NULL, &words, &num_words, &err) != DACVOX_OK) return fail(&err);
    } else {
        dacvox_status st;
        if (argc > 1) {
            st = dacvox_vox_read_file(argv[1], NULL, &scene, &err);
        } else {
            dacvox_generator gen;
            dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
            gen.size = 32;
            st = dacvox_generate_scene(&gen, &scene, &err);
        }
        if (st == DACVOX_OK) st = dacvox_blob_from_scene(scene, NULL, NULL, &words, &num_words, &err);
        dacvox_scene_destroy(scene);
        if (st != DACVOX_OK) return fail(&err);
    }

    /* 2. The GPU side: the blob is the buffer, byte for byte; the shaders #include this file,
     *    after the four #define lines that compile it for what this blob uses. */
    f = fopen(DACVOX_GLSL_DIR "/dacvox.glsl", "r");
    if (!f || !fgets(line, sizeof line, f)) {
        fprintf(stderr, "embed_c: no traversal include in %s\n", DACVOX_GLSL_DIR);
        return 1;
    }
    fclose(f);
    if (dacvox_blob_glsl_defines(words, num_words, defines, sizeof defines, &err) != DACVOX_OK) return fail(&err);
    if (sscanf(defines,
               "#define DACVOX_LEAF_KIND %u\n#define DACVOX_DAC_LEVELS %u\n#define DACVOX_UNIQUE_CHILDREN %u\n"
               "#define DACVOX_INNER_LEVELS %u",
               &spec[0], &spec[1], &spec[2], &spec[3]) != 4)
        return 1;

    /* 3. The CPU side: the same blob answers a picking ray straight down through the box centre. */
    if (dacvox_traversal_init(&tr, words, num_words, &err) != DACVOX_OK ||
        dacvox_blob_get_stats(words, num_words, &stats, &err) != DACVOX_OK)
        return fail(&err);
    origin[0] = (float)(stats.bbox_min[0] + stats.bbox_max[0] + 1) * 0.5f;
    origin[1] = (float)(stats.bbox_min[1] + stats.bbox_max[1] + 1) * 0.5f;
    origin[2] = (float)stats.bbox_max[2] + 10.0f;
    if (!dacvox_trace_first_hit(&tr, origin, dir, 1e30f, &hit)) memset(&hit, 0, sizeof hit);
    /* ... and streams the 8^3 cells at the box's corner into a 3D texture (here: counts them) */
    if (dacvox_blob_decode_cube(words, stats.bbox_min[0], stats.bbox_min[1], stats.bbox_min[2], 8, cube, &occupied,
                                &err) != DACVOX_OK)
        return fail(&err);

    printf("blob %lu bytes (upload %08lx), %llu voxels, pick (%d, %d, %d) colour %u, corner cube %llu cells, include ok, "
           "shader for %u %u %u %u\n",
           (unsigned long)(num_words * 4), engine_upload_checksum(words, num_words * 4),
           (unsigned long long)stats.voxels, (int)hit.cell[0], (int)hit.cell[1], (int)hit.cell[2],
           (unsigned)hit.color, (unsigned long long)occupied, spec[0], spec[1], spec[2], spec[3]);
    dacvox_free(NULL, words);
    return 0;
}
