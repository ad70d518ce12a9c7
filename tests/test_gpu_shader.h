/* The test compute shader around glsl/dacvox.glsl and how to run it (test_gpu_*.c): binding 0
 * the scene's words, 1 the queries (QUERY_WORDS each: origin, direction, t_max as float bits, or
 * a cell), 2 the answers (ANSWER_WORDS each: hit, t bits, cell, normal, colour; any-hit and
 * lookup answers in the first word). Header-only (static inline). */
#ifndef DACVOX_TEST_GPU_SHADER_H
#define DACVOX_TEST_GPU_SHADER_H

#include "dacvox_gpu.h"
#include "harness.h"

#include <stdio.h>
#include <string.h>

#define GROUP 64
#define ANSWER_WORDS 9
#define QUERY_WORDS 8

/* Before the program's defines and the include. */
static const char *const SHADER_HEAD =
    "#version 430\n"
    "layout(local_size_x = 64) in;\n"
    "layout(std430, binding = 0) readonly buffer Scene { uint words[]; } scene;\n"
    "layout(std430, binding = 1) readonly buffer Queries { uint q[]; };\n"
    "layout(std430, binding = 2) writeonly buffer Answers { uint answer[]; };\n"
    "uniform uint query_count;\n"
    "uniform uint query_kind; /* 0 first hit, 1 any hit, 2 lookup */\n"
    "#define DACVOX_BUFFER scene.words\n";

/* After the include. */
static const char *const SHADER_MAIN =
    "\nvoid main()\n"
    "{\n"
    "#ifdef DACVOX_SHARED_LEVELS\n"
    "    dacvox_load_levels();\n"
    "#endif\n"
    "    uint i = gl_GlobalInvocationID.x;\n"
    "    uint at = 8u * i, out_at = 9u * i;\n"
    "    if (i >= query_count) return;\n"
    "    if (query_kind == 2u) {\n"
    "        answer[out_at] = dacvox_lookup(ivec3(int(q[at]), int(q[at + 1u]), int(q[at + 2u])));\n"
    "        return;\n"
    "    }\n"
    "    vec3 o = vec3(uintBitsToFloat(q[at]), uintBitsToFloat(q[at + 1u]), uintBitsToFloat(q[at + 2u]));\n"
    "    vec3 d = vec3(uintBitsToFloat(q[at + 3u]), uintBitsToFloat(q[at + 4u]), uintBitsToFloat(q[at + 5u]));\n"
    "    float t_max = uintBitsToFloat(q[at + 6u]);\n"
    "    if (query_kind == 1u) {\n"
    "        answer[out_at] = dacvox_any_hit(o, d, t_max) ? 1u : 0u;\n"
    "        return;\n"
    "    }\n"
    "    dacvox_hit h = dacvox_first_hit(o, d, t_max);\n"
    "    answer[out_at] = h.hit;\n"
    "    answer[out_at + 1u] = floatBitsToUint(h.t);\n"
    "    answer[out_at + 2u] = uint(h.cell.x);\n"
    "    answer[out_at + 3u] = uint(h.cell.y);\n"
    "    answer[out_at + 4u] = uint(h.cell.z);\n"
    "    answer[out_at + 5u] = uint(h.normal.x);\n"
    "    answer[out_at + 6u] = uint(h.normal.y);\n"
    "    answer[out_at + 7u] = uint(h.normal.z);\n"
    "    answer[out_at + 8u] = h.color;\n"
    "}\n";

/* The test shader with `defines` (lines before the include) compiled on gpu; NULL and a failed
 * check with the driver's log when it does not compile. */
static inline dacvox_gpu_program *tg_program(dacvox_gpu *gpu, const char *name, const char *defines)
{
    const char *src[4];
    dacvox_gpu_program *p = NULL;
    dacvox_error err;
    char log[4096];
    dacvox_status st;
    src[0] = SHADER_HEAD;
    src[1] = defines;
    src[2] = dacvox_gpu_glsl_source();
    src[3] = SHADER_MAIN;
    st = dacvox_gpu_program_create(gpu, src, 4, &p, log, sizeof log, &err);
    CHECK_MSG(st == DACVOX_OK, "%s: %s\n%s", name, err.message, log);
    return p;
}

/* Runs query_kind over n queries against words[0..num_words) on program p; the answers
 * (ANSWER_WORDS words each) into out. 1 on success. */
static inline int tg_run(dacvox_gpu *gpu, dacvox_gpu_program *p, const uint32_t *words, size_t num_words,
                         const uint32_t *queries, size_t n, uint32_t kind, uint32_t *out)
{
    dacvox_gpu_buffer *b[3] = {NULL, NULL, NULL};
    dacvox_error err;
    dacvox_status st;
    st = dacvox_gpu_buffer_create(gpu, words, num_words * 4, &b[0], &err);
    if (st == DACVOX_OK) st = dacvox_gpu_buffer_create(gpu, queries, n * QUERY_WORDS * 4, &b[1], &err);
    if (st == DACVOX_OK) st = dacvox_gpu_buffer_create(gpu, NULL, n * ANSWER_WORDS * 4, &b[2], &err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_uint(p, "query_count", (uint32_t)n, &err);
    if (st == DACVOX_OK) st = dacvox_gpu_set_uint(p, "query_kind", kind, &err);
    if (st == DACVOX_OK) st = dacvox_gpu_dispatch(p, b, 3, (uint32_t)((n + GROUP - 1) / GROUP), 1, 1, NULL, &err);
    if (st == DACVOX_OK) st = dacvox_gpu_buffer_read(b[2], 0, out, n * ANSWER_WORDS * 4, &err);
    if (st != DACVOX_OK) fprintf(stderr, "gpu: %s\n", err.message);
    dacvox_gpu_buffer_destroy(b[0]);
    dacvox_gpu_buffer_destroy(b[1]);
    dacvox_gpu_buffer_destroy(b[2]);
    return st == DACVOX_OK;
}

static inline uint32_t tg_float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static inline float tg_bits_float(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* Rays as queries (q: n * QUERY_WORDS words). */
static inline void tg_ray_queries(const dacvox_ray *rays, size_t n, uint32_t *q)
{
    size_t i;
    int a;
    for (i = 0; i < n; i++) {
        for (a = 0; a < 3; a++) {
            q[QUERY_WORDS * i + a] = tg_float_bits(rays[i].origin[a]);
            q[QUERY_WORDS * i + 3 + a] = tg_float_bits(rays[i].dir[a]);
        }
        q[QUERY_WORDS * i + 6] = tg_float_bits(rays[i].t_max);
    }
}

/* Cells (x y z each) as queries. */
static inline void tg_cell_queries(const int32_t *cells, size_t n, uint32_t *q)
{
    size_t i;
    int a;
    for (i = 0; i < n; i++)
        for (a = 0; a < 3; a++) q[QUERY_WORDS * i + a] = (uint32_t)cells[3 * i + a];
}

/* 1 when GPU first-hit answer r (ANSWER_WORDS words) is h, bit for bit. */
static inline int tg_same_hit(const uint32_t *r, const dacvox_hit *h)
{
    int a, same = r[0] == h->hit && r[1] == tg_float_bits(h->t) && r[8] == h->color;
    for (a = 0; a < 3; a++) same = same && (int32_t)r[2 + a] == h->cell[a] && (int32_t)r[5 + a] == h->normal[a];
    return same;
}

#endif
