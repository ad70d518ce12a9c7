/* Shared by the CLI's trace, render and bench commands: scene loading, CPU tiled rendering on
 * threads, the GPU renderer, PNG output and camera paths. */
#ifndef DACVOX_CLI_RENDER_H
#define DACVOX_CLI_RENDER_H

#include "cli_internal.h"

#include "baseline.h"

/* ---- PNG (cli_png.c) ---- */

/* Writes a width x height RGBA image (4 bytes per pixel, rows packed; alpha dropped) as an
 * 8-bit RGB PNG, atomically: on failure no file is left and an existing path is intact. */
dacvox_status cli_png_write(const char *path, const uint8_t *rgba, uint32_t width, uint32_t height,
                            dacvox_error *err);

/* ---- scenes (cli_render_scene.c) ---- */

/* The traversable structures of one input, with the same voxels. */
typedef struct cli_scene {
    char name[96];          /* the input's file name or generator spec */
    uint32_t *words;        /* our blob, free with dacvox_free(NULL, .) */
    size_t num_words;
    dacvox_traversal traversal; /* over words (validated) */
    int have_svdag32;
    dv_svdag32 svdag32;     /* Kampe SVDAG32 of the same cells (geometry only) */
    int have_thesis;        /* 0 also when it was skipped as too large (a note was printed) */
    dv_thesis_trace thesis; /* the thesis DAC of the same cells, as a trace buffer (colour) */
    int32_t bbox_min[3];    /* inclusive bounding box of the voxels ((0,0,0) when empty) */
    int32_t bbox_max[3];
    uint64_t voxels;
} cli_scene;

typedef struct cli_scene_request {
    int geometry_only;      /* our blob without colours */
    int want_svdag32;       /* also build the SVDAG32 baseline */
    int want_thesis;        /* also build the thesis DAC baseline (skipped past DV_THESIS_TRACE_MAX_WORDS) */
    int include_hidden;     /* .vox inputs */
} cli_scene_request;

/* Loads spec: a .dacvox file, a .vox file (converted in memory), or a generated scene
 * "gen:KIND[:N[:SEED]]" (KIND menger, terrain, sphere, shell or color; N the menger level or
 * the side; built from bricks). 0 on success; 1 after printing why. */
int cli_scene_load(cli_ctx *ctx, const char *spec, const cli_scene_request *req, cli_scene *out);
void cli_scene_free(cli_scene *s);

/* bench's camera paths, the thesis's three: a 360 degree orbit, an approach from far to near,
 * seeded random jumps between points. */
typedef enum cli_bench_path { CLI_PATH_ORBIT = 0, CLI_PATH_APPROACH = 1, CLI_PATH_RANDOM = 2, CLI_PATH_COUNT = 3 } cli_bench_path;
/* bench's camera distance, as dacvox_camera_orbit's scale (1: the bounding sphere spans half the
 * view height). 0.25 frames a model as the reference SVDAG32 measurement did: about half of a
 * sphere scene's rays hit it, nearly all of a Menger sponge's (the box covers the view). */
#define CLI_BENCH_DISTANCE 0.25
/* The camera of frame i of n along path around s's box at distance dist, w x h pixels (bench's;
 * bench/cuda_trace_prep's frames). */
dacvox_status cli_bench_camera(cli_bench_path path, long long i, long long n, unsigned long long seed, double dist,
                               const cli_scene *s, uint32_t w, uint32_t h, dacvox_camera *cam, dacvox_error *e);

/* Which structure a tracer walks. */
/* CLI_VARIANT: our blob again, in a GPU shader with other switches (bench --variant; the CPU
 * traces it as CLI_OURS). */
typedef enum cli_structure { CLI_OURS = 0, CLI_SVDAG32 = 1, CLI_THESIS = 2, CLI_VARIANT = 3, CLI_STRUCTURES = 4 } cli_structure;
const char *cli_structure_name(cli_structure which);
/* "--baseline NAME" of trace and render: svdag32 or thesis; sets *which and asks req for it.
 * 1 on success. */
int cli_parse_baseline(const char *name, cli_structure *which, cli_scene_request *req);

/* A tracer over the scene's blob, its SVDAG32 or its thesis DAC (palette: the blob's, grey for
 * SVDAG32). 0 on success; 1 after printing why (e.g. that baseline was not built). */
int cli_scene_tracer(cli_ctx *ctx, const cli_scene *s, cli_structure which, dacvox_tracer *out);

/* ---- CPU rendering on threads (cli_render_cpu.c) ---- */

/* Renders the whole image into rgba (width * height * 4 bytes) on `threads` threads (>= 1),
 * which take 32 x 32 tiles from a shared counter. stats (may be NULL) receives the totals. */
dacvox_status cli_render_cpu(const dacvox_tracer *tracer, const dacvox_camera *cam,
                             const dacvox_render_options *opt, unsigned threads, uint8_t *rgba,
                             dacvox_render_stats *stats, dacvox_error *err);

/* Number of processors online (at least 1). */
unsigned cli_cpu_count(void);

/* Monotonic wall clock in seconds. */
double cli_now(void);

/* ---- GPU rendering (cli_render_gpu.c; only when built with tools/gpu: DACVOX_CLI_GPU) ---- */

/* Switches of glsl/dacvox.glsl for our blob's shader (--define of render and bench): lines
 * "#define NAME VALUE", NUL-terminated, at most CLI_GPU_DEFINES_SIZE bytes. */
#define CLI_GPU_DEFINES_SIZE 1024
/* Appends the line for spec "NAME" or "NAME=VALUE" (NAME a C identifier, VALUE letters, digits,
 * '_' and '.'; 64 characters each at most). 1 on success; 0 for a bad spec or when it would not
 * fit. */
int cli_gpu_add_define(char defines[CLI_GPU_DEFINES_SIZE], const char *spec);
/* The GPU renderer's work group unless set: 8 x 4 pixels, one warp of an NVIDIA card. On an H200
 * our blob traced the thesis models 1.07x-1.18x faster in it (local per-ray stack) than in the
 * 8 x 8 groups with the stack in shared memory used before, the 1024^3-2048^3 scenes 1.27x and
 * 1.36x, and SVDAG32 0.94x-0.98x as fast: ours / SVDAG32 0.65-0.73 against 0.54-0.66 (an H100:
 * 0.70 against 0.60). In 8 x 4 groups the shared stack (DACVOX_SHARED_STACK), 1.02x-1.32x faster
 * in 8 x 8 ones, is 0.83x-0.98x as fast as the local one, so the renderer uses it only when the
 * caller's switches ask (docs/PERFORMANCE.md, twelfth session). */
#define CLI_GPU_GROUP_DEFAULT_W 8u
#define CLI_GPU_GROUP_DEFAULT_H 4u
/* 1 when a work group of w x h invocations is one every GL 4.3 compute implementation takes:
 * each side and the product 1..1024. */
int cli_group_fits(uint32_t w, uint32_t h);
/* --group "WxH" (cli_parse_size, then cli_group_fits) into group[0], group[1]. 1 on success. */
int cli_parse_group(const char *s, uint32_t group[2]);

#if defined(DACVOX_CLI_GPU)
/* A headless GL context with the render shaders compiled, and the scene buffers on the card. */
typedef struct cli_gpu cli_gpu;

/* defines (may be NULL): cli_gpu_add_define's lines, put before the include in our blob's
 * shader only (the baselines' shaders are compiled as always). Our blob's shader is compiled
 * for each blob's specialisation (dacvox_blob_glsl_defines) at its upload, unless generic.
 * Work groups of CLI_GPU_GROUP_DEFAULT_W x _H pixels unless set. */
dacvox_status cli_gpu_open(cli_gpu **gpu, const char *defines, int generic, dacvox_error *err);
/* The work group's width and height in pixels for every structure's shader (cli_group_fits);
 * before the uploads, whose shaders it compiles again. */
dacvox_status cli_gpu_set_group(cli_gpu *gpu, uint32_t w, uint32_t h, dacvox_error *err);
/* The switches (cli_gpu_add_define's lines) of the CLI_VARIANT shader, and whether it is left
 * unspecialised (generic); before its upload. */
dacvox_status cli_gpu_set_variant(cli_gpu *gpu, const char *defines, int generic, dacvox_error *err);
/* The specialisation lines our blob's (or the variant's) shader was last compiled with; "" when
 * generic or not yet uploaded. */
const char *cli_gpu_specialization(const cli_gpu *gpu, cli_structure which);
/* The GL renderer and version strings, for reports. */
const char *cli_gpu_renderer(const cli_gpu *gpu);
/* Uploads the scene's blob (CLI_OURS, CLI_VARIANT), its SVDAG32 or its thesis DAC and selects
 * it (with its shader). Each structure has its own buffers: uploading one keeps the others on the card. */
dacvox_status cli_gpu_upload(cli_gpu *gpu, const cli_scene *s, cli_structure which, dacvox_error *err);
/* Frees every uploaded structure's buffers (bench: before the next scene; shaders are kept). */
void cli_gpu_unload(cli_gpu *gpu);
/* Makes an uploaded structure the one frames trace (INVALID_ARGUMENT if it was not uploaded). */
dacvox_status cli_gpu_select(cli_gpu *gpu, cli_structure which, dacvox_error *err);
/* Seconds a frame took: the GL_TIME_ELAPSED query around the dispatch (0 where the driver's
 * timer does not see the work, as llvmpipe's), and the wall clock from the dispatch call until
 * its output can be read (launch and synchronisation included). */
typedef struct cli_gpu_times {
    double timer;
    double wall;
} cli_gpu_times;

/* Renders one frame with the shading of dacvox_render_rect, one invocation per pixel.
 * times (may be NULL) receives its timings (the image readback not included); rgba (may be
 * NULL) the image; stats (may be NULL) the rays (read back from the pixels' flags). */
dacvox_status cli_gpu_frame(cli_gpu *gpu, const dacvox_camera *cam, const dacvox_render_options *opt,
                            cli_gpu_times *times, uint8_t *rgba, dacvox_render_stats *stats, dacvox_error *err);
void cli_gpu_close(cli_gpu *gpu); /* NULL is a no-op */
#endif

/* One image on the GPU (open, upload, frame, close); group (may be NULL: 8 x 4) the work
 * group's width and height. Without GPU support: UNSUPPORTED. */
dacvox_status cli_render_gpu(const cli_scene *s, cli_structure which, const char *defines, int generic,
                             const uint32_t *group, const dacvox_camera *cam, const dacvox_render_options *opt,
                             uint8_t *rgba, dacvox_error *err);

/* ---- parsing helpers (cli_render.c) ---- */

/* "x,y,z" -> three finite doubles. 1 on success. */
int cli_parse_vec3(const char *s, double out[3]);
/* At most this many pixels (16384 x 16384: a 1 GiB RGBA image), so that a typo in --size is an
 * error, not minutes of rendering or a failed multi-GiB allocation. */
#define CLI_MAX_PIXELS (1LL << 28)
/* "WxH" with 1 <= W, H <= 65536 and W * H <= CLI_MAX_PIXELS. 1 on success. */
int cli_parse_size(const char *s, uint32_t *w, uint32_t *h);

/* Subcommands. */
int cli_cmd_trace(cli_ctx *ctx, int argc, char **argv);
int cli_cmd_render(cli_ctx *ctx, int argc, char **argv);
int cli_cmd_bench(cli_ctx *ctx, int argc, char **argv);

#endif
