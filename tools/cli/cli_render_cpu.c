/* CPU rendering on POSIX threads: 32 x 32 tiles handed out by a shared counter, so fast and slow
 * parts of the image balance across threads. Also the wall clock and processor count. */
#if !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "cli_render.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define CLI_TILE 32u

typedef struct tile_job {
    const dacvox_tracer *tracer;
    const dacvox_camera *cam;
    const dacvox_render_options *opt;
    uint8_t *rgba;
    uint32_t tiles_x, tiles;
    pthread_mutex_t lock;
    uint32_t next;          /* next tile to hand out (under lock) */
    dacvox_status status;   /* first failure (under lock) */
    dacvox_error err;
} tile_job;

typedef struct tile_worker {
    tile_job *job;
    dacvox_render_stats stats;
    pthread_t thread;
} tile_worker;

static int take_tile(tile_job *j, uint32_t *tile)
{
    int ok;
    pthread_mutex_lock(&j->lock);
    ok = j->status == DACVOX_OK && j->next < j->tiles;
    if (ok) *tile = j->next++;
    pthread_mutex_unlock(&j->lock);
    return ok;
}

static void *render_tiles(void *arg)
{
    tile_worker *w = (tile_worker *)arg;
    tile_job *j = w->job;
    uint32_t tile;
    while (take_tile(j, &tile)) {
        uint32_t x0 = (tile % j->tiles_x) * CLI_TILE, y0 = (tile / j->tiles_x) * CLI_TILE;
        uint32_t tw = j->cam->width - x0 < CLI_TILE ? j->cam->width - x0 : CLI_TILE;
        uint32_t th = j->cam->height - y0 < CLI_TILE ? j->cam->height - y0 : CLI_TILE;
        size_t stride = (size_t)j->cam->width * 4;
        dacvox_error e;
        dacvox_status st = dacvox_render_rect(j->tracer, j->cam, j->opt, x0, y0, tw, th,
                                              j->rgba + (size_t)y0 * stride + (size_t)x0 * 4, stride, &w->stats, &e);
        if (st != DACVOX_OK) {
            pthread_mutex_lock(&j->lock);
            if (j->status == DACVOX_OK) {
                j->status = st;
                j->err = e;
            }
            pthread_mutex_unlock(&j->lock);
        }
    }
    return NULL;
}

dacvox_status cli_render_cpu(const dacvox_tracer *tracer, const dacvox_camera *cam,
                             const dacvox_render_options *opt, unsigned threads, uint8_t *rgba,
                             dacvox_render_stats *stats, dacvox_error *err)
{
    tile_job job;
    tile_worker *workers;
    unsigned i, started = 0;
    dacvox_ray_frame frame;
    dacvox_status st = dacvox_camera_frame(cam, &frame, err);
    if (st != DACVOX_OK) return st;
    if (threads < 1) threads = 1;
    memset(&job, 0, sizeof job);
    job.tracer = tracer;
    job.cam = cam;
    job.opt = opt;
    job.rgba = rgba;
    job.tiles_x = (cam->width + CLI_TILE - 1) / CLI_TILE;
    job.tiles = job.tiles_x * ((cam->height + CLI_TILE - 1) / CLI_TILE);
    job.status = DACVOX_OK;
    if (threads > job.tiles) threads = job.tiles;
    workers = (tile_worker *)calloc(threads, sizeof *workers);
    if (!workers) {
        if (err) {
            err->status = DACVOX_ERROR_OUT_OF_MEMORY;
            err->where[0] = '\0';
            err->offset = DACVOX_NO_OFFSET;
            strcpy(err->message, "out of memory");
        }
        return DACVOX_ERROR_OUT_OF_MEMORY;
    }
    pthread_mutex_init(&job.lock, NULL);
    for (i = 0; i < threads; i++) workers[i].job = &job;
    /* The calling thread is worker 0; the others run beside it. */
    for (i = 1; i < threads; i++)
        if (pthread_create(&workers[i].thread, NULL, render_tiles, &workers[i]) == 0) started = i;
        else break;
    render_tiles(&workers[0]);
    for (i = 1; i <= started; i++) pthread_join(workers[i].thread, NULL);
    pthread_mutex_destroy(&job.lock);
    if (stats) {
        memset(stats, 0, sizeof *stats);
        for (i = 0; i < threads; i++) {
            stats->primary_rays += workers[i].stats.primary_rays;
            stats->hits += workers[i].stats.hits;
            stats->shadow_rays += workers[i].stats.shadow_rays;
        }
    }
    free(workers);
    if (job.status != DACVOX_OK && err) *err = job.err;
    return job.status;
}

unsigned cli_cpu_count(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1u : (unsigned)n;
}

double cli_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}
