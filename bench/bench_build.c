/* Build throughput and memory: the voxel-stream build of a terrain, and brick builds of the
 * Menger sponge and the sphere straight from the generators, in bounded memory.
 *
 *   bench_build [--leaf 1|2|4] [--geometry] [--brick N] SCENE...
 *     SCENE: terrain[:SIZE] (voxel stream, default 2048), menger[:LEVEL] (bricks, default 7),
 *            sphere[:SIZE] (bricks, default 2048); e.g. bench_build terrain menger:7 sphere:2048
 *
 * Prints per scene: voxels; wall seconds (for bricks the generator's share apart) and CPU seconds,
 * with voxels/s for both (on a shared machine CPU time is what one core did); the builder's own
 * peak (counted by its allocator) and the process's peak RSS (getrusage: a process maximum, so
 * run one scene per process for a clean figure); the nodes per level. */
#define _XOPEN_SOURCE 600
#include "dacvox/dacvox.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench_clock.h"

static void print_levels(const dacvox_dag *dag)
{
    uint32_t k, n = dacvox_dag_inner_levels(dag);
    uint64_t total = dacvox_dag_leaf_count(dag);
    printf("  nodes per level:");
    for (k = 0; k < n; k++) {
        printf(" %lu", (unsigned long)dacvox_dag_level_nodes(dag, k));
        total += dacvox_dag_level_nodes(dag, k);
    }
    printf(" | leaves %lu | total %llu\n", (unsigned long)dacvox_dag_leaf_count(dag), (unsigned long long)total);
}

/* Wall seconds of the whole build (generator included for bricks), of the generator alone, and
 * CPU seconds of the whole build: the machine may be shared, CPU time is what one core did. */
static void report(const char *name, const dacvox_dag *dag, double wall_s, double gen_s, double cpu_s)
{
    uint64_t v = dacvox_dag_voxel_count(dag);
    printf("%-14s L=%u leaf %u %s: %llu voxels, %.3f s wall (generator %.3f), %.3f s CPU; %.1f M voxels/s wall,"
           " %.1f M voxels/s CPU; builder peak %.1f MiB, DAG %.1f MiB, peak RSS %.1f MiB\n",
           name, dacvox_dag_levels(dag), dacvox_dag_leaf_side(dag), dacvox_dag_geometry_only(dag) ? "geometry" : "colour",
           (unsigned long long)v, wall_s, gen_s, cpu_s, wall_s > 0 ? (double)v / wall_s / 1e6 : 0.0,
           cpu_s > 0 ? (double)v / cpu_s / 1e6 : 0.0, (double)dacvox_dag_build_peak_bytes(dag) / 1048576.0,
           (double)dacvox_dag_memory_bytes(dag) / 1048576.0, peak_rss_mib());
    print_levels(dag);
}

static int bench_stream(dacvox_generator_kind kind, uint32_t size, const dacvox_build_options *o)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    double t0, t1, t2, c1, c2;
    char name[32];
    dacvox_generator_defaults(&g, kind);
    g.size = size;
    g.max_voxels = (uint64_t)1 << 31;
    t0 = now();
    if (dacvox_generate_voxels(&g, &v, &n, &e) != DACVOX_OK) {
        fprintf(stderr, "generate: %s\n", e.message);
        return 1;
    }
    t1 = now();
    c1 = cpu_now();
    if (dacvox_dag_build_voxels(v, (size_t)n, o, &dag, &e) != DACVOX_OK) {
        fprintf(stderr, "build: %s\n", e.message);
        dacvox_free(NULL, v);
        return 1;
    }
    t2 = now();
    c2 = cpu_now();
    snprintf(name, sizeof name, "%s %u", dacvox_generator_kind_name(kind), size);
    printf("(voxel stream: the generator's %.3f s are not part of the build)\n", t1 - t0);
    report(name, dag, t2 - t1, 0.0, c2 - c1);
    dacvox_dag_destroy(dag);
    dacvox_free(NULL, v);
    return 0;
}

/* Times the generator's share of a brick build. */
typedef struct timed_gen {
    const dacvox_generator *g;
    double seconds;
    uint64_t dense, full, empty;
} timed_gen;

static dacvox_status timed_brick(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side, uint8_t *cells,
                                 dacvox_brick_kind *kind, uint8_t *fill)
{
    timed_gen *t = (timed_gen *)user;
    double t0 = now();
    dacvox_status s = dacvox_generate_brick((void *)t->g, x0, y0, z0, side, cells, kind, fill);
    t->seconds += now() - t0;
    if (*kind == DACVOX_BRICK_DENSE) t->dense++;
    else if (*kind == DACVOX_BRICK_FULL) t->full++;
    else t->empty++;
    return s;
}

static int bench_bricks(dacvox_generator_kind kind, uint32_t size_or_level, uint32_t brick,
                        const dacvox_build_options *o)
{
    dacvox_generator g;
    int32_t lo[3], hi[3];
    dacvox_dag *dag = NULL;
    dacvox_error e;
    timed_gen t;
    double t0, t1, c0, c1;
    char name[32];
    dacvox_generator_defaults(&g, kind);
    if (kind == DACVOX_GEN_MENGER) g.level = size_or_level;
    else g.size = size_or_level;
    if (dacvox_generator_bounds(&g, lo, hi, &e) != DACVOX_OK) {
        fprintf(stderr, "bounds: %s\n", e.message);
        return 1;
    }
    memset(&t, 0, sizeof t);
    t.g = &g;
    t0 = now();
    c0 = cpu_now();
    if (dacvox_dag_build_bricks(lo, hi, brick, timed_brick, &t, o, &dag, &e) != DACVOX_OK) {
        fprintf(stderr, "build: %s\n", e.message);
        return 1;
    }
    t1 = now();
    c1 = cpu_now();
    snprintf(name, sizeof name, "%s %u", dacvox_generator_kind_name(kind), size_or_level);
    printf("(bricks of %u: %llu dense, %llu full, %llu empty)\n", brick, (unsigned long long)t.dense,
           (unsigned long long)t.full, (unsigned long long)t.empty);
    report(name, dag, t1 - t0, t.seconds, c1 - c0);
    dacvox_dag_destroy(dag);
    return 0;
}

int main(int argc, char **argv)
{
    dacvox_build_options o;
    uint32_t brick = 32;
    int i, rc = 0, scenes = 0;
    dacvox_build_options_defaults(&o);
    o.max_memory = (uint64_t)16 << 30;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *colon = strchr(a, ':');
        uint32_t arg = colon ? (uint32_t)strtoul(colon + 1, NULL, 10) : 0;
        if (!strcmp(a, "--leaf") && i + 1 < argc) o.leaf_side = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--geometry")) o.geometry_only = 1;
        else if (!strcmp(a, "--brick") && i + 1 < argc) brick = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strncmp(a, "terrain", 7)) scenes++, rc |= bench_stream(DACVOX_GEN_TERRAIN, arg ? arg : 2048, &o);
        else if (!strncmp(a, "menger", 6)) scenes++, rc |= bench_bricks(DACVOX_GEN_MENGER, colon ? arg : 7, brick, &o);
        else if (!strncmp(a, "sphere", 6)) scenes++, rc |= bench_bricks(DACVOX_GEN_SPHERE, arg ? arg : 2048, brick, &o);
        else {
            fprintf(stderr, "usage: %s [--leaf 1|2|4] [--geometry] [--brick N] terrain[:SIZE] menger[:LEVEL] sphere[:SIZE]\n",
                    argv[0]);
            return 1;
        }
    }
    if (!scenes) fprintf(stderr, "no scene given (try: %s terrain menger:7 sphere:2048)\n", argv[0]);
    return rc || !scenes;
}
