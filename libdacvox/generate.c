/* The generators' public API: defaults and names, validation, bounds and palettes, bricks
 * (bounds check, the kind's fill, then an exact EMPTY / FULL classification of what it
 * filled), and whole voxel streams (a counting pass, one exact allocation, a filling pass). */
#include "gen.h"

#include <stdio.h>

#define GEN_MAX_SIZE 65536u
#define GEN_MAX_LEVEL 12u
#define GEN_COLOR_TEST_SIDE 18

void dacvox_generator_defaults(dacvox_generator *gen, dacvox_generator_kind kind)
{
    if (!gen) return;
    memset(gen, 0, sizeof *gen);
    gen->struct_size = sizeof *gen;
    gen->kind = kind;
    gen->size = 64;
    gen->level = 3;
    gen->seed = 1;
    gen->allocator = NULL;
    gen->max_voxels = (uint64_t)1 << 28;
}

static const struct {
    const char *name;
    dacvox_generator_kind kind;
} gen_names[] = {{"menger", DACVOX_GEN_MENGER}, {"terrain", DACVOX_GEN_TERRAIN},  {"sphere", DACVOX_GEN_SPHERE},
                 {"shell", DACVOX_GEN_SHELL},   {"color", DACVOX_GEN_COLOR_TEST}, {"colortest", DACVOX_GEN_COLOR_TEST},
                 {"color_test", DACVOX_GEN_COLOR_TEST}};

dacvox_status dacvox_generator_kind_from_name(const char *name, dacvox_generator_kind *kind)
{
    size_t i;
    if (!name || !kind) return DACVOX_ERROR_INVALID_ARGUMENT;
    for (i = 0; i < sizeof gen_names / sizeof gen_names[0]; i++)
        if (!strcmp(name, gen_names[i].name)) {
            *kind = gen_names[i].kind;
            return DACVOX_OK;
        }
    return DACVOX_ERROR_INVALID_ARGUMENT;
}

const char *dacvox_generator_kind_name(dacvox_generator_kind kind)
{
    switch (kind) {
    case DACVOX_GEN_MENGER: return "menger";
    case DACVOX_GEN_TERRAIN: return "terrain";
    case DACVOX_GEN_SPHERE: return "sphere";
    case DACVOX_GEN_SHELL: return "shell";
    case DACVOX_GEN_COLOR_TEST: return "color";
    }
    return "unknown";
}

/* 1 when gen can be used; otherwise fills err (when non-NULL) and returns 0. */
static int valid_generator(const dacvox_generator *gen, dacvox_error *err)
{
    if (!gen) {
        dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL generator");
        return 0;
    }
    if (gen->struct_size != sizeof *gen) {
        dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET,
                 "dacvox_generator.struct_size is %zu, expected %zu (use dacvox_generator_defaults)", gen->struct_size,
                 sizeof *gen);
        return 0;
    }
    switch (gen->kind) {
    case DACVOX_GEN_MENGER:
        if (gen->level > GEN_MAX_LEVEL) {
            dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "menger level %u is outside 0..%u",
                     gen->level, GEN_MAX_LEVEL);
            return 0;
        }
        break;
    case DACVOX_GEN_TERRAIN:
    case DACVOX_GEN_SPHERE:
    case DACVOX_GEN_SHELL:
        if (gen->size < 1 || gen->size > GEN_MAX_SIZE) {
            dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "%s size %u is outside 1..%u",
                     dacvox_generator_kind_name(gen->kind), gen->size, GEN_MAX_SIZE);
            return 0;
        }
        break;
    case DACVOX_GEN_COLOR_TEST: break;
    default:
        dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "unknown generator kind %d",
                 (int)gen->kind);
        return 0;
    }
    return 1;
}

void dv_gen_upper_corner(const dacvox_generator *g, int64_t max[3])
{
    int64_t n = 1;
    uint32_t k;
    switch (g->kind) {
    case DACVOX_GEN_MENGER:
        for (k = 0; k < g->level; k++) n *= 3;
        max[0] = max[1] = max[2] = n - 1;
        return;
    case DACVOX_GEN_TERRAIN:
        max[0] = max[1] = (int64_t)g->size - 1;
        max[2] = (g->size >= 8 ? g->size / 4 : 1) - 1;
        return;
    case DACVOX_GEN_SPHERE:
    case DACVOX_GEN_SHELL: max[0] = max[1] = max[2] = (int64_t)g->size - 1; return;
    case DACVOX_GEN_COLOR_TEST: max[0] = max[1] = max[2] = GEN_COLOR_TEST_SIDE - 1; return;
    }
    max[0] = max[1] = max[2] = -1;
}

dacvox_status dacvox_generator_bounds(const dacvox_generator *gen, int32_t min[3], int32_t max[3], dacvox_error *err)
{
    int64_t hi[3];
    int k;
    if (!valid_generator(gen, err)) return DACVOX_ERROR_INVALID_ARGUMENT;
    if (!min || !max)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL bounds output");
    dv_gen_upper_corner(gen, hi);
    for (k = 0; k < 3; k++) {
        min[k] = 0;
        max[k] = (int32_t)hi[k];
    }
    return DACVOX_OK;
}

void dv_gen_grey_palette(dacvox_rgba palette[256])
{
    int k;
    for (k = 0; k < 256; k++) {
        palette[k].r = palette[k].g = palette[k].b = (uint8_t)k;
        palette[k].a = k ? 255 : 0;
    }
}

dacvox_status dacvox_generator_palette(const dacvox_generator *gen, dacvox_rgba palette[256], dacvox_error *err)
{
    if (!valid_generator(gen, err)) return DACVOX_ERROR_INVALID_ARGUMENT;
    if (!palette) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL palette");
    switch (gen->kind) {
    case DACVOX_GEN_MENGER: dv_gen_menger_palette(palette); break;
    case DACVOX_GEN_TERRAIN: dv_gen_terrain_palette(palette); break;
    case DACVOX_GEN_SPHERE:
    case DACVOX_GEN_SHELL: dv_gen_ball_palette(gen, palette); break;
    case DACVOX_GEN_COLOR_TEST: dv_gen_color_test_palette(palette); break;
    }
    return DACVOX_OK;
}

/* ---- bricks ---- */

/* DENSE cells that are all empty or all one colour are reported as such. */
static void classify_dense(const uint8_t *cells, size_t n, dv_gen_brick_result *r)
{
    uint8_t first = cells[0];
    uint64_t pattern = first * 0x0101010101010101ull;
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        uint64_t w;
        memcpy(&w, cells + i, 8);
        if (w != pattern) return;
    }
    for (; i < n; i++)
        if (cells[i] != first) return;
    r->kind = first ? DACVOX_BRICK_FULL : DACVOX_BRICK_EMPTY;
    r->fill = first;
}

dacvox_status dacvox_generate_brick(void *user, int32_t x0, int32_t y0, int32_t z0, uint32_t side, uint8_t *cells,
                                    dacvox_brick_kind *kind, uint8_t *fill)
{
    const dacvox_generator *g = (const dacvox_generator *)user;
    dv_gen_brick b;
    dv_gen_brick_result r;
    int64_t hi[3];
    dacvox_status s = DACVOX_OK;

    if (!valid_generator(g, NULL) || !cells || !kind || !fill) return DACVOX_ERROR_INVALID_ARGUMENT;
    if (side < 1 || side > DV_GEN_MAX_BRICK || (side & (side - 1))) return DACVOX_ERROR_INVALID_ARGUMENT;
    *fill = 0;
    dv_gen_upper_corner(g, hi);
    if ((int64_t)x0 > hi[0] || (int64_t)y0 > hi[1] || (int64_t)z0 > hi[2] || (int64_t)x0 + side <= 0 ||
        (int64_t)y0 + side <= 0 || (int64_t)z0 + side <= 0) {
        *kind = DACVOX_BRICK_EMPTY;
        return DACVOX_OK;
    }
    b.x0 = x0;
    b.y0 = y0;
    b.z0 = z0;
    b.side = side;
    b.cells = cells;
    r.kind = DACVOX_BRICK_DENSE;
    r.fill = 0;
    switch (g->kind) {
    case DACVOX_GEN_MENGER: dv_gen_menger_brick(g, &b, &r); break;
    case DACVOX_GEN_TERRAIN: s = dv_gen_terrain_brick(g, &b, &r); break;
    case DACVOX_GEN_SPHERE:
    case DACVOX_GEN_SHELL: dv_gen_ball_brick(g, &b, &r); break;
    case DACVOX_GEN_COLOR_TEST: dv_gen_color_test_brick(&b, &r); break;
    }
    if (s != DACVOX_OK) return s;
    if (r.kind == DACVOX_BRICK_DENSE) classify_dense(cells, (size_t)side * side * side, &r);
    *kind = r.kind;
    *fill = r.kind == DACVOX_BRICK_FULL ? r.fill : 0;
    return DACVOX_OK;
}

/* ---- voxel streams ---- */

static dacvox_status run_stream(const dacvox_generator *g, dv_gen_sink *sink)
{
    switch (g->kind) {
    case DACVOX_GEN_MENGER: return dv_gen_menger_voxels(g, sink);
    case DACVOX_GEN_TERRAIN: return dv_gen_terrain_voxels(g, sink);
    case DACVOX_GEN_SPHERE:
    case DACVOX_GEN_SHELL: dv_gen_ball_voxels(g, sink); return DACVOX_OK;
    case DACVOX_GEN_COLOR_TEST: dv_gen_color_test_voxels(sink); return DACVOX_OK;
    }
    return DACVOX_ERROR_INTERNAL;
}

static void describe(const dacvox_generator *g, char *text, size_t size)
{
    if (g->kind == DACVOX_GEN_MENGER) snprintf(text, size, "menger level %u", g->level);
    else if (g->kind == DACVOX_GEN_COLOR_TEST) snprintf(text, size, "color");
    else snprintf(text, size, "%s %u", dacvox_generator_kind_name(g->kind), g->size);
}

dacvox_status dacvox_generate_voxels(const dacvox_generator *gen, dacvox_voxel **voxels, uint64_t *count,
                                     dacvox_error *err)
{
    dv_gen_sink sink;
    dacvox_status s;
    char what[48];
    size_t bytes;

    if (!valid_generator(gen, err)) return DACVOX_ERROR_INVALID_ARGUMENT;
    if (!voxels || !count) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL output");
    *voxels = NULL;
    *count = 0;
    if (gen->max_voxels == 0)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "max_voxels is 0");
    describe(gen, what, sizeof what);

    memset(&sink, 0, sizeof sink);
    sink.limit = gen->max_voxels;
    if ((s = run_stream(gen, &sink)) != DACVOX_OK)
        return dv_error(err, s, NULL, DACVOX_NO_OFFSET, "%s: %s", what, dacvox_status_string(s));
    if (sink.over)
        return dv_error(err, DACVOX_ERROR_LIMIT, NULL, DACVOX_NO_OFFSET, "%s has more than max_voxels = %llu voxels",
                        what, (unsigned long long)gen->max_voxels);
    if (sink.count > SIZE_MAX || !dv_mul_size((size_t)sink.count, sizeof **voxels, &bytes))
        return dv_error(err, DACVOX_ERROR_LIMIT, NULL, DACVOX_NO_OFFSET, "%s: %llu voxels do not fit in memory", what,
                        (unsigned long long)sink.count);

    sink.voxels = (dacvox_voxel *)dv_alloc(gen->allocator, bytes);
    if (!sink.voxels)
        return dv_error(err, DACVOX_ERROR_OUT_OF_MEMORY, NULL, DACVOX_NO_OFFSET, "%s: out of memory for %llu voxels",
                        what, (unsigned long long)sink.count);
    sink.limit = sink.count;
    sink.count = 0;
    s = run_stream(gen, &sink);
    if (s == DACVOX_OK && (sink.over || sink.count != sink.limit)) s = DACVOX_ERROR_INTERNAL;
    if (s != DACVOX_OK) {
        dv_free(gen->allocator, sink.voxels);
        return dv_error(err, s, NULL, DACVOX_NO_OFFSET, "%s: %s", what, dacvox_status_string(s));
    }
    *voxels = sink.voxels;
    *count = sink.count;
    return DACVOX_OK;
}

dacvox_status dacvox_generate_scene(const dacvox_generator *gen, dacvox_scene **scene, dacvox_error *err)
{
    dacvox_rgba palette[256];
    dacvox_voxel *voxels = NULL;
    uint64_t count = 0;
    dacvox_status s;
    if (!scene) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, NULL, DACVOX_NO_OFFSET, "NULL scene output");
    *scene = NULL;
    if ((s = dacvox_generator_palette(gen, palette, err)) != DACVOX_OK) return s;
    if ((s = dacvox_generate_voxels(gen, &voxels, &count, err)) != DACVOX_OK) return s;
    s = dacvox_scene_from_voxels(voxels, (size_t)count, palette, gen->allocator, scene, err);
    dv_free(gen->allocator, voxels);
    return s;
}
