/* info, dump and generate for MagicaVoxel .vox files and built-in scenes. */
#include "cli_internal.h"
#include "cli_output.h"

#include <stdlib.h>
#include <string.h>

/* Options shared by info and dump. */
typedef struct vox_args {
    const char *path;
    int json;
    int include_hidden;
    long long frame;
} vox_args;

static int parse_vox_args(cli_ctx *ctx, int argc, char **argv, int allow_json, vox_args *a)
{
    int i;
    a->path = NULL;
    a->json = 0;
    a->include_hidden = 0;
    a->frame = DACVOX_FRAME_STATIC;
    for (i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (allow_json && !strcmp(s, "--json")) a->json = 1;
        else if (!strcmp(s, "--include-hidden")) a->include_hidden = 1;
        else if (!strcmp(s, "--frame")) {
            if (i + 1 >= argc || !cli_parse_i64(argv[i + 1], 0, INT32_MAX, &a->frame))
                return cli_fail(ctx, "%s: --frame needs a frame number >= 0", argv[0]);
            i++;
        } else if (s[0] == '-' && s[1]) return cli_fail(ctx, "%s: unknown option '%s'", argv[0], s);
        else if (a->path) return cli_fail(ctx, "%s: more than one input file", argv[0]);
        else a->path = s;
    }
    if (!a->path) return cli_fail(ctx, "%s: missing input file", argv[0]);
    return 0;
}

static dacvox_status read_scene(const vox_args *a, dacvox_scene **scene, dacvox_error *e)
{
    dacvox_vox_options o;
    dacvox_vox_options_defaults(&o);
    o.include_hidden = a->include_hidden;
    o.frame = (int32_t)a->frame;
    return dacvox_vox_read_file(a->path, &o, scene, e);
}

/* JSON string with the characters JSON requires escaped. */
static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\') fprintf(f, "\\%c", ch);
        else if (ch < 0x20) fprintf(f, "\\u%04x", ch);
        else fputc(ch, f);
    }
    fputc('"', f);
}

int cli_vox_info(cli_ctx *ctx, int argc, char **argv)
{
    vox_args a;
    dacvox_scene *sc = NULL;
    dacvox_error e;
    dacvox_status s;
    FILE *o = ctx->out;
    if (parse_vox_args(ctx, argc, argv, 1, &a)) return 1;
    s = read_scene(&a, &sc, &e);
    if (s != DACVOX_OK) return cli_fail_status(ctx, a.path, s, &e);
    if (a.json) {
        fputs("{\"format\": \"vox\", \"file\": ", o);
        json_string(o, a.path);
        fprintf(o, ", \"version\": %u, \"models\": %u, \"instances\": %u, \"hidden_instances\": %u",
                sc->version, sc->num_models, sc->num_instances, sc->num_hidden_instances);
        fprintf(o, ", \"include_hidden\": %s, \"voxels\": %llu", a.include_hidden ? "true" : "false",
                (unsigned long long)sc->num_voxels);
        if (sc->num_voxels)
            fprintf(o, ", \"bbox_min\": [%d, %d, %d], \"bbox_max\": [%d, %d, %d]", sc->bbox_min[0], sc->bbox_min[1],
                    sc->bbox_min[2], sc->bbox_max[0], sc->bbox_max[1], sc->bbox_max[2]);
        else
            fputs(", \"bbox_min\": null, \"bbox_max\": null", o);
        fprintf(o, ", \"palette\": \"%s\", \"palette_entries\": 256, \"materials\": %u, \"layers\": %u",
                sc->has_palette ? "file" : "default", sc->num_materials, sc->num_layers);
        fprintf(o, ", \"cameras\": %u, \"render_objects\": %u, \"unknown_chunks\": %u}\n", sc->num_cameras,
                sc->num_render_objects, sc->num_unknown_chunks);
    } else {
        fprintf(o, "file:             %s\n", a.path);
        fprintf(o, "format:           MagicaVoxel .vox, version %u\n", sc->version);
        fprintf(o, "models:           %u\n", sc->num_models);
        fprintf(o, "instances:        %u (%u hidden%s)\n", sc->num_instances, sc->num_hidden_instances,
                a.include_hidden ? ", included" : ", excluded");
        fprintf(o, "voxels:           %llu\n", (unsigned long long)sc->num_voxels);
        if (sc->num_voxels) {
            fprintf(o, "bbox_min:         %d %d %d\n", sc->bbox_min[0], sc->bbox_min[1], sc->bbox_min[2]);
            fprintf(o, "bbox_max:         %d %d %d\n", sc->bbox_max[0], sc->bbox_max[1], sc->bbox_max[2]);
        } else {
            fputs("bbox:             empty\n", o);
        }
        fprintf(o, "palette:          256 entries (%s)\n", sc->has_palette ? "from file" : "default");
        fprintf(o, "materials:        %u\n", sc->num_materials);
        fprintf(o, "layers:           %u\n", sc->num_layers);
    }
    dacvox_scene_destroy(sc);
    return 0;
}

/* Appends the decimal form of v to p; returns the new end. */
static char *put_int(char *p, long long v)
{
    char tmp[24];
    int n = 0;
    unsigned long long u = v < 0 ? 0ull - (unsigned long long)v : (unsigned long long)v;
    if (v < 0) *p++ = '-';
    do {
        tmp[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    while (n) *p++ = tmp[--n];
    return p;
}

int cli_print_voxels(cli_ctx *ctx, const dacvox_voxel *v, uint64_t n)
{
    char buf[1 << 16];
    char *p = buf;
    uint64_t i;
    for (i = 0; i < n; i++) {
        if ((size_t)(p - buf) > sizeof buf - 64) {
            if (fwrite(buf, 1, (size_t)(p - buf), ctx->out) != (size_t)(p - buf)) return cli_fail(ctx, "write error");
            p = buf;
        }
        p = put_int(p, v[i].x);
        *p++ = ' ';
        p = put_int(p, v[i].y);
        *p++ = ' ';
        p = put_int(p, v[i].z);
        *p++ = ' ';
        p = put_int(p, v[i].c);
        *p++ = '\n';
    }
    if (p != buf && fwrite(buf, 1, (size_t)(p - buf), ctx->out) != (size_t)(p - buf)) return cli_fail(ctx, "write error");
    return 0;
}

int cli_vox_dump(cli_ctx *ctx, int argc, char **argv)
{
    vox_args a;
    dacvox_scene *sc = NULL;
    dacvox_error e;
    dacvox_status s;
    int rc;
    if (parse_vox_args(ctx, argc, argv, 0, &a)) return 1;
    s = read_scene(&a, &sc, &e);
    if (s != DACVOX_OK) return cli_fail_status(ctx, a.path, s, &e);
    rc = cli_print_voxels(ctx, sc->voxels, sc->num_voxels);
    dacvox_scene_destroy(sc);
    return rc;
}

int cli_cmd_generate(cli_ctx *ctx, int argc, char **argv)
{
    dacvox_generator g;
    dacvox_generator_kind kind;
    dacvox_voxel *vox = NULL;
    uint64_t n = 0;
    dacvox_rgba pal[256];
    dacvox_error e;
    dacvox_status s;
    const char *out = NULL, *kind_name = NULL;
    long long size = -1, level = -1;
    unsigned long long seed = 1;
    int i, have_seed = 0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--size")) {
            if (!cli_parse_i64(val, 1, 65536, &size)) return cli_fail(ctx, "generate: --size needs 1..65536");
            i++;
        } else if (!strcmp(a, "--level")) {
            if (!cli_parse_i64(val, 0, 12, &level)) return cli_fail(ctx, "generate: --level needs 0..12");
            i++;
        } else if (!strcmp(a, "--seed")) {
            if (!cli_parse_u64(val, &seed)) return cli_fail(ctx, "generate: --seed needs an unsigned number");
            have_seed = 1;
            i++;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (!val) return cli_fail(ctx, "generate: -o needs a file name");
            out = val;
            i++;
        } else if (a[0] == '-' && a[1]) return cli_fail(ctx, "generate: unknown option '%s'", a);
        else if (kind_name) return cli_fail(ctx, "generate: more than one KIND");
        else kind_name = a;
    }
    if (!kind_name) return cli_fail(ctx, "generate: missing KIND (menger, terrain, sphere, shell, color)");
    if (!out) return cli_fail(ctx, "generate: missing -o OUT.vox");
    if (dacvox_generator_kind_from_name(kind_name, &kind) != DACVOX_OK)
        return cli_fail(ctx, "generate: unknown KIND '%s' (menger, terrain, sphere, shell, color)", kind_name);
    dacvox_generator_defaults(&g, kind);
    if (kind == DACVOX_GEN_MENGER) {
        if (size >= 0) return cli_fail(ctx, "generate: menger takes --level, not --size");
        if (level >= 0) g.level = (uint32_t)level;
    } else {
        if (level >= 0) return cli_fail(ctx, "generate: %s takes --size, not --level", kind_name);
        if (size >= 0) g.size = (uint32_t)size;
    }
    if (have_seed) g.seed = seed;
    s = dacvox_generator_palette(&g, pal, &e);
    if (s == DACVOX_OK) s = dacvox_generate_voxels(&g, &vox, &n, &e);
    if (s == DACVOX_OK) {
        /* atomic, removed on SIGINT/SIGTERM (dacvox_vox_write checks its input before writing) */
        cli_output o;
        s = cli_output_open(&o, out, &e);
        if (s == DACVOX_OK) s = dacvox_vox_write(vox, (size_t)n, pal, NULL, cli_output_write, &o, &e);
        if (s == DACVOX_OK) s = cli_output_commit(&o, &e);
        else cli_output_abort(&o);
    }
    dacvox_free(g.allocator, vox);
    if (s != DACVOX_OK) return cli_fail_status(ctx, "generate", s, &e);
    fprintf(ctx->out, "wrote %s: %s, %llu voxels\n", out, dacvox_generator_kind_name(kind), (unsigned long long)n);
    return 0;
}
