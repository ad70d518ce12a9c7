/* The examples' test oracle: writes a small generated test scene, and compares a PNG made by
 * an example (GPU) with libdacvox's CPU renderer of the same orbit view.
 *
 *   render_reference scene OUT_DIR [KIND SIZE]
 *       OUT_DIR/scene.vox and OUT_DIR/scene.dacvox: a generated scene, by default a coloured
 *       terrain 48 cells wide (KIND: menger, terrain, sphere, shell, color; SIZE: side, or
 *       the sponge's level)
 *   render_reference compare SCENE(.vox|.dacvox) IMAGE.png AZIMUTH_DEG MAX_MEAN_DIFF [CPU.png]
 *       mean absolute difference per channel (r, g, b over all pixels, 0..255) of the image
 *       against dacvox_render_rect at the image's size from azimuth, elevation 20, distance
 *       scale 1 (the view of `dacvox render --orbit AZIMUTH`);
 *       exit 0 when it is at most MAX_MEAN_DIFF, else 1. Writes the CPU image to CPU.png.
 *   render_reference compare-grey SCENE.vox ...
 *       the same against the scene's geometry only (every cell grey, as an SVDAG32 image).
 *   render_reference diff A.png B.png MAX_MEAN_DIFF
 *       the same measure between two PNGs of one size (e.g. against `dacvox render`). */
#include "dacvox/dacvox.h"

#include <png.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int report(const char *what, const dacvox_error *e)
{
    fprintf(stderr, "render_reference: %s: %s\n", what, e->message);
    return 2;
}

static int write_scene(const char *dir, const char *kind, const char *size)
{
    dacvox_generator gen;
    dacvox_scene *scene = NULL;
    dacvox_error e;
    uint32_t *words = NULL;
    size_t n = 0;
    char path[4096];
    int rc = 0;
    dacvox_generator_kind k = DACVOX_GEN_TERRAIN;
    if (kind && dacvox_generator_kind_from_name(kind, &k) != DACVOX_OK) {
        fprintf(stderr, "render_reference: unknown scene kind %s\n", kind);
        return 2;
    }
    dacvox_generator_defaults(&gen, k);
    gen.size = size ? (uint32_t)strtoul(size, NULL, 10) : 48u;
    gen.level = size ? (uint32_t)strtoul(size, NULL, 10) : 3u;
    gen.seed = 7;
    if (dacvox_generate_scene(&gen, &scene, &e) != DACVOX_OK) return report("generate", &e);
    snprintf(path, sizeof path, "%s/scene.vox", dir);
    if (dacvox_vox_write_scene_file(path, scene, NULL, &e) != DACVOX_OK) rc = report(path, &e);
    snprintf(path, sizeof path, "%s/scene.dacvox", dir);
    if (!rc && (dacvox_blob_from_scene(scene, NULL, NULL, &words, &n, &e) != DACVOX_OK ||
                dacvox_blob_write_file(path, words, n, &e) != DACVOX_OK))
        rc = report(path, &e);
    dacvox_free(NULL, words);
    dacvox_scene_destroy(scene);
    return rc;
}

/* The blob of a .dacvox, or of a .vox converted with default options (as the examples do) or
 * geometry only (grey: what the viewer's SVDAG32 baseline shows). */
static int load_blob(const char *path, int geometry_only, uint32_t **words, size_t *n)
{
    dacvox_error e;
    size_t len = strlen(path);
    if (len > 4 && strcmp(path + len - 4, ".vox") == 0) {
        dacvox_scene *scene = NULL;
        dacvox_build_options build;
        dacvox_status st = dacvox_vox_read_file(path, NULL, &scene, &e);
        dacvox_build_options_defaults(&build);
        build.geometry_only = geometry_only;
        if (st == DACVOX_OK) st = dacvox_blob_from_scene(scene, &build, NULL, words, n, &e);
        dacvox_scene_destroy(scene);
        return st == DACVOX_OK ? 0 : report(path, &e);
    }
    return dacvox_blob_read_file(path, NULL, words, n, &e) == DACVOX_OK ? 0 : report(path, &e);
}

/* The image as RGBA8 (malloc'ed), or NULL with a message. */
static uint8_t *read_png(const char *path, uint32_t *w, uint32_t *h)
{
    png_image img;
    uint8_t *px;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path)) {
        fprintf(stderr, "render_reference: %s: %s\n", path, img.message);
        return NULL;
    }
    img.format = PNG_FORMAT_RGBA;
    px = (uint8_t *)malloc(PNG_IMAGE_SIZE(img));
    if (!px || !png_image_finish_read(&img, NULL, px, 0, NULL)) {
        fprintf(stderr, "render_reference: %s: cannot decode\n", path);
        png_image_free(&img);
        free(px);
        return NULL;
    }
    *w = img.width;
    *h = img.height;
    return px;
}

/* Mean |a - b| over the r, g, b channels of all pixels (alpha is 255 in both); prints it. */
static int measure(const char *name, const uint8_t *a, const uint8_t *b, uint32_t w, uint32_t h, double limit)
{
    double sum = 0.0, mean;
    unsigned worst = 0;
    size_t i;
    for (i = 0; i < (size_t)w * h * 4u; i++) {
        unsigned d;
        if (i % 4u == 3u) continue;
        d = (unsigned)abs((int)a[i] - (int)b[i]);
        sum += d;
        if (d > worst) worst = d;
    }
    mean = sum / (3.0 * w * h);
    printf("%s: %ux%u, mean abs difference %.4f (limit %.4f), largest %u\n", name, w, h, mean, limit, worst);
    return mean <= limit ? 0 : 1;
}

static int diff(char **argv)
{
    uint32_t w = 0, h = 0, w2 = 0, h2 = 0;
    uint8_t *a = read_png(argv[2], &w, &h), *b = a ? read_png(argv[3], &w2, &h2) : NULL;
    int rc = 2;
    if (b && (w != w2 || h != h2))
        fprintf(stderr, "render_reference: %ux%u vs %ux%u\n", w, h, w2, h2);
    else if (b)
        rc = measure(argv[3], a, b, w, h, atof(argv[4]));
    free(a);
    free(b);
    return rc;
}

static int compare(int argc, char **argv)
{
    uint32_t *words = NULL;
    size_t n = 0;
    dacvox_error e;
    dacvox_traversal tr;
    dacvox_tracer tracer;
    dacvox_blob_stats stats;
    dacvox_camera cam;
    uint8_t *gpu = NULL, *cpu = NULL;
    uint32_t w = 0, h = 0;
    double limit = atof(argv[5]);
    int rc = 2;
    if (load_blob(argv[2], strcmp(argv[1], "compare-grey") == 0, &words, &n)) return 2;
    if (!(gpu = read_png(argv[3], &w, &h)) || !(cpu = (uint8_t *)malloc((size_t)w * h * 4u))) goto done;
    memset(&cam, 0, sizeof cam);
    cam.width = w;
    cam.height = h;
    cam.fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV;
    if (dacvox_traversal_init(&tr, words, n, &e) != DACVOX_OK || dacvox_blob_get_stats(words, n, &stats, &e) != DACVOX_OK ||
        dacvox_camera_orbit(&cam, stats.bbox_min, stats.bbox_max, atof(argv[4]), 20.0, 1.0, &e) != DACVOX_OK) {
        report("camera", &e);
        goto done;
    }
    dacvox_tracer_blob(&tracer, &tr);
    if (dacvox_render_rect(&tracer, &cam, NULL, 0, 0, cam.width, cam.height, cpu, 4u * cam.width, NULL, &e)) {
        report("render", &e);
        goto done;
    }
    {
        char name[4200];
        snprintf(name, sizeof name, "%s vs CPU render", argv[3]);
        rc = measure(name, gpu, cpu, w, h, limit);
    }
    if (argc > 6) {
        png_image out;
        memset(&out, 0, sizeof out);
        out.version = PNG_IMAGE_VERSION;
        out.width = cam.width;
        out.height = cam.height;
        out.format = PNG_FORMAT_RGBA;
        png_image_write_to_file(&out, argv[6], 0, cpu, 0, NULL);
    }
done:
    free(gpu);
    free(cpu);
    dacvox_free(NULL, words);
    return rc;
}

int main(int argc, char **argv)
{
    if ((argc == 3 || argc == 5) && strcmp(argv[1], "scene") == 0)
        return write_scene(argv[2], argc == 5 ? argv[3] : NULL, argc == 5 ? argv[4] : NULL);
    if (argc == 5 && strcmp(argv[1], "diff") == 0) return diff(argv);
    if ((argc == 6 || argc == 7) && (strcmp(argv[1], "compare") == 0 || strcmp(argv[1], "compare-grey") == 0))
        return compare(argc, argv);
    fprintf(stderr, "usage: render_reference scene OUT_DIR [KIND SIZE] | compare[-grey] SCENE IMAGE.png AZIMUTH MAX_MEAN [CPU.png]\n"
                    "       | diff A.png B.png MAX_MEAN\n");
    return 2;
}
