/* Writes the seed inputs of fuzz_blob, fuzz_build and fuzz_cli (a few KB per target) from
 * small generated scenes and hand-made voxel sets, through the library itself, so the seeds
 * follow the current format. Usage: make_seeds CORPUS_DIR (writes CORPUS_DIR/{blob,build,cli}/
 * seed-*; the directories must exist). The .vox reader's seeds come from tools/fuzz_seeds.py. */
#include "dacvox/dacvox.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct bytes {
    uint8_t data[1 << 16];
    size_t len;
} bytes;

static bytes buf;
static const char *root;

static dacvox_status append(void *user, const void *data, size_t size)
{
    bytes *b = (bytes *)user;
    if (size > sizeof b->data - b->len) return DACVOX_ERROR_LIMIT;
    memcpy(b->data + b->len, data, size);
    b->len += size;
    return DACVOX_OK;
}

static int save(const char *target, const char *name, const uint8_t *head, size_t head_len, const bytes *b)
{
    char path[1024];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s/seed-%s", root, target, name);
    f = fopen(path, "wb");
    if (!f) return 0;
    if ((head_len && fwrite(head, 1, head_len, f) != head_len) || (b->len && fwrite(b->data, 1, b->len, f) != b->len)) {
        fclose(f);
        return 0;
    }
    return fclose(f) == 0;
}

/* A small generated scene's voxels (at most 4096). */
static size_t scene(dacvox_generator_kind kind, uint32_t size_or_level, dacvox_voxel *out, size_t cap)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_generator_defaults(&g, kind);
    if (kind == DACVOX_GEN_MENGER) g.level = size_or_level;
    else g.size = size_or_level;
    if (dacvox_generate_voxels(&g, &v, &n, NULL) != DACVOX_OK) return 0;
    if (n > cap) n = cap;
    memcpy(out, v, (size_t)n * sizeof *v);
    dacvox_free(NULL, v);
    return (size_t)n;
}

/* The blob of voxels as little-endian bytes in buf. */
static int blob(const dacvox_voxel *v, size_t n, int geometry, uint32_t leaf, int checksums, int plain)
{
    dacvox_build_options bo;
    dacvox_blob_options o;
    uint32_t *w = NULL;
    size_t nw = 0, i;
    dacvox_build_options_defaults(&bo);
    bo.geometry_only = geometry;
    bo.leaf_side = leaf;
    dacvox_blob_options_defaults(&o);
    o.omit_checksums = !checksums; /* most seeds: mutations then get past the CRCs */
    o.force_plain = plain;
    if (dacvox_blob_from_voxels(v, n, NULL, &bo, &o, &w, &nw, NULL) != DACVOX_OK || nw * 4 > sizeof buf.data) return 0;
    for (i = 0; i < nw; i++) {
        buf.data[4 * i] = (uint8_t)w[i];
        buf.data[4 * i + 1] = (uint8_t)(w[i] >> 8);
        buf.data[4 * i + 2] = (uint8_t)(w[i] >> 16);
        buf.data[4 * i + 3] = (uint8_t)(w[i] >> 24);
    }
    buf.len = nw * 4;
    dacvox_free(NULL, w);
    return 1;
}

static int vox(const dacvox_voxel *v, size_t n)
{
    buf.len = 0;
    return dacvox_vox_write(v, n, NULL, NULL, append, &buf, NULL) == DACVOX_OK;
}

/* fuzz_build's input: side exponent and flags, corner, then x, y, z, c per voxel. */
static int build_input(const dacvox_voxel *v, size_t n, uint8_t head, int32_t corner)
{
    size_t i;
    int k;
    buf.data[0] = head;
    for (k = 0; k < 3; k++) {
        uint32_t c = (uint32_t)corner;
        buf.data[1 + 4 * k] = (uint8_t)c;
        buf.data[2 + 4 * k] = (uint8_t)(c >> 8);
        buf.data[3 + 4 * k] = (uint8_t)(c >> 16);
        buf.data[4 + 4 * k] = (uint8_t)(c >> 24);
    }
    buf.len = 13;
    for (i = 0; i < n && buf.len + 4 <= sizeof buf.data; i++) {
        buf.data[buf.len++] = (uint8_t)v[i].x;
        buf.data[buf.len++] = (uint8_t)v[i].y;
        buf.data[buf.len++] = (uint8_t)v[i].z;
        buf.data[buf.len++] = v[i].c;
    }
    return 1;
}

int main(int argc, char **argv)
{
    static dacvox_voxel v[4096];
    static const dacvox_voxel corner_pair[2] = {{0, 0, 0, 7, {0, 0, 0}}, {5, 3, 9, 200, {0, 0, 0}}};
    size_t n;
    int ok = 1;
    bytes empty;
    empty.len = 0;
    if (argc != 2) {
        fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
        return 1;
    }
    root = argv[1];

    /* blobs: both modes, both leaf sides, plain and DAC pointers, with and without CRCs */
    n = scene(DACVOX_GEN_MENGER, 2, v, 4096);
    ok &= blob(v, n, 1, 2, 0, 0) && save("blob", "menger2-geom-leaf2", NULL, 0, &buf);
    ok &= blob(v, n, 0, 4, 0, 1) && save("blob", "menger2-colour-leaf4-plain", NULL, 0, &buf);
    n = scene(DACVOX_GEN_TERRAIN, 12, v, 4096);
    ok &= blob(v, n, 0, 2, 0, 0) && save("blob", "terrain12-colour-leaf2", NULL, 0, &buf);
    ok &= blob(v, n, 0, 2, 1, 0) && save("blob", "terrain12-colour-leaf2-crc", NULL, 0, &buf);
    n = scene(DACVOX_GEN_SHELL, 9, v, 4096);
    ok &= blob(v, n, 1, 4, 0, 0) && save("blob", "shell9-geom-leaf4", NULL, 0, &buf);
    ok &= blob(corner_pair, 2, 0, 2, 0, 0) && save("blob", "two-voxels", NULL, 0, &buf);
    ok &= blob(NULL, 0, 0, 2, 0, 0) && save("blob", "empty", NULL, 0, &buf);

    /* voxel sets for the builder: side exponent in the low 3 bits, layout flags above */
    n = scene(DACVOX_GEN_MENGER, 2, v, 4096);
    ok &= build_input(v, 200, 0x05, 0) && save("build", "menger-part", NULL, 0, &buf);
    n = scene(DACVOX_GEN_COLOR_TEST, 8, v, 4096);
    ok &= build_input(v, n < 300 ? n : 300, 0x1b, -5) && save("build", "color-test-dac", NULL, 0, &buf);
    n = scene(DACVOX_GEN_SPHERE, 10, v, 4096);
    ok &= build_input(v, n < 250 ? n : 250, 0x6c, INT32_MAX) && save("build", "sphere-top-plain", NULL, 0, &buf);
    ok &= build_input(corner_pair, 2, 0x47, INT32_MIN) && save("build", "pair-bottom", NULL, 0, &buf);

    /* command lines: command, option bits, generator parameter, value length + value, file */
    n = scene(DACVOX_GEN_MENGER, 1, v, 4096);
    {
        static const uint8_t info[4] = {0, 0, 0, 0}, json[4] = {1, 1, 0, 0}, dump[4] = {2, 0, 0, 0},
                             conv[4] = {4, 2, 0, 0}, conv4[4] = {4, 4, 0, 0};
        static const uint8_t frame[6] = {2, 0x08, 0, 2, '1', '2'}, cost[7] = {4, 0x18, 0, 3, '0', '.', '5'};
        static const uint8_t gen_menger[4] = {5, 0x10, 2, 0}, gen_sphere[4] = {12, 0, 7, 0},
                             generate[4] = {6, 0, 2, 0}, generate_t[4] = {13, 0x38, 5, 2};
        static const uint8_t bad_opt[10] = {0, 0, 0, 6, '-', '-', 'j', 's', 'o', 'n'};
        ok &= vox(v, n) && save("cli", "info-vox", info, 4, &buf);
        ok &= save("cli", "info-json-vox", json, 4, &buf);
        ok &= save("cli", "dump-vox", dump, 4, &buf);
        ok &= save("cli", "dump-frame", frame, 6, &buf);
        ok &= save("cli", "convert-vox", conv, 4, &buf);
        ok &= save("cli", "convert-leaf4-cost", cost, 7, &buf);
        ok &= save("cli", "dump-free-option", bad_opt, 10, &buf);
        ok &= blob(v, n, 0, 2, 1, 0) && save("cli", "validate-blob", (const uint8_t[4]){3, 0, 0, 0}, 4, &buf);
        ok &= save("cli", "info-blob", info, 4, &buf);
        ok &= save("cli", "dump-blob", dump, 4, &buf);
        ok &= save("cli", "convert-gen-menger", gen_menger, 4, &empty);
        ok &= save("cli", "convert-gen-sphere", gen_sphere, 4, &empty);
        ok &= save("cli", "convert-leaf4", conv4, 4, &empty);
        ok &= save("cli", "generate-menger", generate, 4, &empty);
        ok &= save("cli", "generate-terrain-seed", generate_t, 6, &empty);
    }
    if (!ok) {
        fprintf(stderr, "%s: could not write every seed\n", argv[0]);
        return 1;
    }
    return 0;
}
