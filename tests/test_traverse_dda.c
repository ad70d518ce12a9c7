/* The CPU traversal against a brute-force Amanatides-Woo walk over a dense grid, on generated
 * and hand-made voxel sets, for every blob layout the encoder can make (colour and geometry,
 * 2^3 and 4^3 leaves, plain and DAC pointers, with and without unique children, inline leaf
 * masks) and for the SVDAG32 baseline: 10000 rays per scene (origins around and inside the
 * box, axis-aligned, lattice rays through edges and corners, grazing and subnormal directions,
 * origins on faces, rays aimed at voxels), compared for hit, cell, colour, normal and t; any-hit
 * queries with t_max; point lookups over the box and its border. The shared corpus has its own
 * executable (test_traverse_corpus); the comparison itself is tt_check_scene. */
#include "harness.h"
#include "test_traverse_ref.h"

#include <stdio.h>

typedef struct scene {
    char name[64];
    dacvox_voxel *v;
    size_t n;
} scene;

static int generated(scene *s, dacvox_generator_kind kind, uint32_t size, uint32_t level, uint64_t seed)
{
    dacvox_generator gen;
    dacvox_error err;
    uint64_t n = 0;
    dacvox_generator_defaults(&gen, kind);
    gen.size = size;
    gen.level = level;
    gen.seed = seed;
    snprintf(s->name, sizeof s->name, "%s %u", dacvox_generator_kind_name(kind),
             (unsigned)(kind == DACVOX_GEN_MENGER ? level : size));
    if (dacvox_generate_voxels(&gen, &s->v, &n, &err) != DACVOX_OK) {
        fprintf(stderr, "%s: %s\n", s->name, err.message);
        return 0;
    }
    s->n = (size_t)n;
    return 1;
}

/* count voxels at random cells of the box [lo, lo + side) with random colours (duplicates are
 * fine: the last one of a cell wins in the build, and in the grid). */
static int random_cloud(scene *s, const char *name, int32_t lo_x, int32_t lo_y, int32_t lo_z, uint32_t side,
                        size_t count, uint64_t seed)
{
    tu_rng r;
    size_t i;
    tu_rng_seed(&r, seed);
    snprintf(s->name, sizeof s->name, "%s", name);
    s->v = (dacvox_voxel *)calloc(count, sizeof *s->v);
    if (!s->v) return 0;
    for (i = 0; i < count; i++) {
        s->v[i].x = lo_x + (int32_t)tu_rng_below(&r, side);
        s->v[i].y = lo_y + (int32_t)tu_rng_below(&r, side);
        s->v[i].z = lo_z + (int32_t)tu_rng_below(&r, side);
        s->v[i].c = (uint8_t)(1 + tu_rng_below(&r, 255));
    }
    s->n = count;
    return 1;
}

/* A few voxels at given cells: far apart, so many levels of empty nodes lie between them. */
static int points(scene *s, const char *name, const int32_t (*cells)[3], size_t count)
{
    size_t i;
    snprintf(s->name, sizeof s->name, "%s", name);
    s->v = (dacvox_voxel *)calloc(count, sizeof *s->v);
    if (!s->v) return 0;
    for (i = 0; i < count; i++) {
        s->v[i].x = cells[i][0];
        s->v[i].y = cells[i][1];
        s->v[i].z = cells[i][2];
        s->v[i].c = (uint8_t)(10 + i);
    }
    s->n = count;
    return 1;
}

int main(void)
{
    static const int32_t far[][3] = {{1000, -3, 7}, {2999, -3, 7}, {1500, -3, 7}, {1001, -2, 8}};
    static const int32_t diagonal[][3] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {100, 100, 100}, {2, 3, 2}};
    scene s;
    uint64_t seed = 1;

#define RUN(made)                    \
    do {                             \
        memset(&s, 0, sizeof s);     \
        if (made) tt_check_scene(s.name, s.v, s.n, seed++, 1); \
        else CHECK(0);               \
        dacvox_free(NULL, s.v);      \
    } while (0)

    RUN(generated(&s, DACVOX_GEN_MENGER, 0, 2, 0));
    RUN(generated(&s, DACVOX_GEN_MENGER, 0, 3, 0));
    RUN(generated(&s, DACVOX_GEN_SPHERE, 21, 0, 0));
    RUN(generated(&s, DACVOX_GEN_SHELL, 30, 0, 0));
    RUN(generated(&s, DACVOX_GEN_TERRAIN, 40, 0, 7));
    RUN(generated(&s, DACVOX_GEN_COLOR_TEST, 0, 0, 0));
    RUN(random_cloud(&s, "sparse cloud 40^3", -20, 3, -7, 40, 60, 11));
    RUN(random_cloud(&s, "dense cloud 12^3", 5, 5, 5, 12, 900, 12));
    RUN(random_cloud(&s, "one voxel", -3, 8, 1, 1, 1, 13));
    RUN(points(&s, "far voxels on a line", far, sizeof far / sizeof far[0]));
    RUN(points(&s, "diagonal voxels", diagonal, sizeof diagonal / sizeof diagonal[0]));
    RUN(random_cloud(&s, "cloud near int32 max", INT32_MAX - 63, INT32_MAX - 63, INT32_MIN, 64, 200, 15));
#undef RUN
    return tu_finish("test_traverse_dda");
}
