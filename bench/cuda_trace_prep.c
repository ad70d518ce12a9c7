/* Writes what bench/cuda_trace.cu traces on a machine with nvcc but without libdacvox: a scene's
 * blob, the level table the C copy of the traversal reads, its SVDAG32, the camera frames of
 * bench's orbit path and the specialisation of both shaders, each a flat file in OUTDIR:
 *
 *   cuda_trace_prep SCENE OUTDIR [WIDTH HEIGHT FRAMES]       (1920 1080 5)
 *
 *   ours.bin, levels.bin, svdag32.bin   little-endian words
 *   frames.bin                          per frame 12 floats: origin, dir00, du, dv (bench's orbit)
 *   ours.defines, svdag32.defines       nvcc -D flags: dacvox_blob_glsl_defines, the SVDAG32 depth
 *   info.txt                            width height frames
 * SCENE: what dacvox bench takes (.vox, .dacvox, gen:KIND:N). */
#include "cli_internal.h"
#include "cli_render.h"
#include "dacvox/blob.h"
#include "traverse.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int write_file(const char *dir, const char *name, const void *data, size_t bytes)
{
    char path[1024];
    FILE *f;
    size_t n;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "cuda_trace_prep: cannot write %s\n", path);
        return 1;
    }
    n = bytes ? fwrite(data, 1, bytes, f) : 0;
    if (fclose(f) != 0 || n != bytes) {
        remove(path); /* no half file */
        fprintf(stderr, "cuda_trace_prep: cannot write %s\n", path);
        return 1;
    }
    return 0;
}

/* "#define NAME VALUE\n" lines as "-DNAME=VALUE " flags. */
static void flags_of(const char *defines, char *out, size_t size)
{
    char name[64], value[64];
    size_t used = 0;
    out[0] = '\0';
    while (sscanf(defines, "#define %63s %63s", name, value) == 2 && used < size) {
        used += (size_t)snprintf(out + used, size - used, "-D%s=%s ", name, value);
        defines = strchr(defines, '\n');
        if (!defines) break;
        defines++;
    }
}

int main(int argc, char **argv)
{
    cli_ctx ctx;
    cli_scene s;
    cli_scene_request req;
    uint32_t level[DACVOX_TRAVERSAL_MAX_INNER * DACVOX_TRAVERSAL_LEVEL_WORDS];
    char defines[DACVOX_GLSL_DEFINES_SIZE], flags[512], info[64];
    unsigned width = 1920, height = 1080, frames = 5, i;
    float *frame_words;
    dacvox_error e;
    int bad = 0;
    if (argc != 3 && argc != 6) {
        fprintf(stderr, "usage: cuda_trace_prep SCENE OUTDIR [WIDTH HEIGHT FRAMES]\n");
        return 2;
    }
    if (argc == 6 && (sscanf(argv[3], "%u", &width) != 1 || sscanf(argv[4], "%u", &height) != 1 ||
                      sscanf(argv[5], "%u", &frames) != 1 || !width || !height || !frames || frames > 1000)) {
        fprintf(stderr, "cuda_trace_prep: bad size or frame count\n");
        return 2;
    }
    ctx.out = stdout;
    ctx.err = stderr;
    memset(&req, 0, sizeof req);
    req.want_svdag32 = 1;
    if (cli_scene_load(&ctx, argv[1], &req, &s)) return 1;
    if (s.voxels == 0 || !s.have_svdag32) {
        fprintf(stderr, "cuda_trace_prep: %s: an empty scene\n", argv[1]);
        cli_scene_free(&s);
        return 1;
    }
    dv_trace_blob_levels(s.words, level);
    frame_words = (float *)calloc((size_t)frames * 12, sizeof *frame_words);
    if (!frame_words) {
        cli_scene_free(&s);
        return 1;
    }
    for (i = 0; i < frames && !bad; i++) {
        /* bench's orbit at its default distance */
        dacvox_camera cam;
        dacvox_ray_frame f;
        if (cli_bench_camera(CLI_PATH_ORBIT, i, frames, 0, CLI_BENCH_DISTANCE, &s, width, height, &cam, &e) != DACVOX_OK ||
            dacvox_camera_frame(&cam, &f, &e) != DACVOX_OK) {
            fprintf(stderr, "cuda_trace_prep: camera: %s\n", e.message);
            bad = 1;
            break;
        }
        memcpy(frame_words + 12 * i, f.origin, 12);
        memcpy(frame_words + 12 * i + 3, f.dir00, 12);
        memcpy(frame_words + 12 * i + 6, f.du, 12);
        memcpy(frame_words + 12 * i + 9, f.dv, 12);
    }
    if (!bad && dacvox_blob_glsl_defines(s.words, s.num_words, defines, sizeof defines, &e) != DACVOX_OK) {
        fprintf(stderr, "cuda_trace_prep: %s\n", e.message);
        bad = 1;
    }
    if (!bad) {
        flags_of(defines, flags, sizeof flags);
        bad |= write_file(argv[2], "ours.defines", flags, strlen(flags));
        snprintf(flags, sizeof flags, "-DDACVOX_INNER_LEVELS=%u", (unsigned)s.svdag32.words[DV_SVDAG32_LEAF_DEPTH]);
        bad |= write_file(argv[2], "svdag32.defines", flags, strlen(flags));
        bad |= write_file(argv[2], "ours.bin", s.words, s.num_words * 4);
        bad |= write_file(argv[2], "levels.bin", level, sizeof level);
        bad |= write_file(argv[2], "svdag32.bin", s.svdag32.words, s.svdag32.word_count * 4);
        bad |= write_file(argv[2], "frames.bin", frame_words, (size_t)frames * 48);
        snprintf(info, sizeof info, "%u %u %u\n", width, height, frames);
        bad |= write_file(argv[2], "info.txt", info, strlen(info));
    }
    free(frame_words);
    cli_scene_free(&s);
    return bad;
}
