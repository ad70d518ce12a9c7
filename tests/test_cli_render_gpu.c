/* render --gpu against the CPU renderer: the same camera on generated scenes and corpus models,
 * our blob, SVDAG32 and the thesis DAC, with and without shadows; the images must match closely (mean absolute
 * difference per channel below 0.5 of 255) and so must the ray counts. Skips (77) when no GL
 * 4.3 context can be made (or the CLI was built without tools/gpu). */
#include "harness.h"

#include "cli_render.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 64

#if defined(DACVOX_CLI_GPU)
static cli_ctx quiet(void)
{
    cli_ctx c;
    c.out = stdout;
    c.err = stderr;
    return c;
}

static void compare(cli_gpu *gpu, const cli_scene *s, cli_structure which, double azimuth, int shadows)
{
    static uint8_t cpu[W * H * 4], gl[W * H * 4];
    dacvox_camera cam;
    dacvox_render_options opt;
    dacvox_render_stats a, b;
    dacvox_tracer tr;
    cli_ctx ctx = quiet();
    double sum = 0.0;
    uint32_t i, differ = 0, background = 0;
    memset(&cam, 0, sizeof cam);
    cam.fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV;
    cam.width = W;
    cam.height = H;
    /* Close enough that the model covers much of the view. */
    CHECK_STATUS(dacvox_camera_orbit(&cam, s->bbox_min, s->bbox_max, azimuth, 25.0, 0.6, NULL), DACVOX_OK);
    dacvox_render_options_defaults(&opt);
    opt.shadows = shadows;
    CHECK(cli_scene_tracer(&ctx, s, which, &tr) == 0);
    memset(cpu, 0, sizeof cpu);
    memset(gl, 0, sizeof gl);
    CHECK_STATUS(cli_render_cpu(&tr, &cam, &opt, 2, cpu, &a, NULL), DACVOX_OK);
    CHECK_STATUS(cli_gpu_upload(gpu, s, which, NULL), DACVOX_OK);
    CHECK_STATUS(cli_gpu_frame(gpu, &cam, &opt, NULL, gl, &b, NULL), DACVOX_OK);
    for (i = 0; i < W * H * 4; i++) {
        int d = abs((int)cpu[i] - (int)gl[i]);
        sum += d;
        differ += d != 0;
    }
    for (i = 0; i < W * H; i++)
        background += cpu[4 * i] == opt.background.r && cpu[4 * i + 1] == opt.background.g &&
                      cpu[4 * i + 2] == opt.background.b;
    printf("%-22s %-8s az %5.1f %-9s: mean |cpu - gpu| %.4f, %u channels differ, hits %llu / %llu, "
           "shadow rays %llu / %llu\n",
           s->name, cli_structure_name(which), azimuth, shadows ? "shadows" : "primary", sum / (W * H * 4), differ,
           (unsigned long long)a.hits, (unsigned long long)b.hits, (unsigned long long)a.shadow_rays,
           (unsigned long long)b.shadow_rays);
    CHECK_MSG(sum / (W * H * 4) < 0.5, "%s: mean absolute difference %g", s->name, sum / (W * H * 4));
    CHECK(a.primary_rays == (uint64_t)W * H && b.primary_rays == a.primary_rays);
    CHECK_MSG(a.hits + 2 >= b.hits && b.hits + 2 >= a.hits, "hits %llu vs %llu", (unsigned long long)a.hits,
              (unsigned long long)b.hits);
    CHECK(a.shadow_rays + 2 >= b.shadow_rays && b.shadow_rays + 2 >= a.shadow_rays);
    /* The scene is in view, and not everywhere: a blank image would compare equal too. */
    CHECK_MSG(a.hits > W * H / 20 && background > 0, "%s: %llu hits", s->name, (unsigned long long)a.hits);
    if (shadows) CHECK(a.shadow_rays > 0);
}

static void compare_scene(cli_gpu *gpu, const char *spec)
{
    cli_scene s;
    cli_scene_request req;
    cli_ctx ctx = quiet();
    memset(&req, 0, sizeof req);
    req.want_svdag32 = 1;
    req.want_thesis = 1;
    if (cli_scene_load(&ctx, spec, &req, &s)) {
        CHECK_MSG(0, "cannot load %s", spec);
        return;
    }
    compare(gpu, &s, CLI_OURS, 30.0, 0);
    compare(gpu, &s, CLI_OURS, 210.0, 1);
    compare(gpu, &s, CLI_SVDAG32, 30.0, 0);
    compare(gpu, &s, CLI_SVDAG32, 120.0, 1);
    compare(gpu, &s, CLI_THESIS, 30.0, 0);
    compare(gpu, &s, CLI_THESIS, 300.0, 1);
    cli_scene_free(&s);
}
#endif

int main(void)
{
#if defined(DACVOX_CLI_GPU)
    cli_gpu *gpu = NULL;
    dacvox_error e;
    const char *corpus = tu_corpus_dir();
    if (cli_gpu_open(&gpu, &e) != DACVOX_OK) return tu_skip("test_cli_render_gpu", e.message);
    printf("GPU: %s\n", cli_gpu_renderer(gpu));
    compare_scene(gpu, "gen:menger:3");
    compare_scene(gpu, "gen:terrain:64:5");
    compare_scene(gpu, "gen:shell:40");
    if (corpus) {
        static const char *const models[] = {"thesis/castle.vox", "thesis/chr_knight.vox", "thesis/monu3.vox"};
        size_t i;
        for (i = 0; i < sizeof models / sizeof models[0]; i++) {
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", corpus, models[i]);
            compare_scene(gpu, path);
        }
    }
    cli_gpu_close(gpu);
    return tu_finish("test_cli_render_gpu");
#else
    return tu_skip("test_cli_render_gpu", "the CLI was built without tools/gpu");
#endif
}
