/* The CLI's blob commands: convert (.vox and gen: inputs, options), validate, info and dump of
 * .dacvox files chosen by content; outputs against the .vox commands and independent counts,
 * exit codes, one-line errors, no file after a failed convert and an existing target intact. */
#include "cli_capture.h"
#include "harness.h"
#include "test_blob_later_minor.h"
#include "test_vox_builder.h"

#include <stdlib.h>
#include <string.h>

static int exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

/* Runs and expects success; returns stdout (caller frees). */
static char *ok(const char *const *args)
{
    char *o, *e;
    int rc = run(&o, &e, args);
    CHECK_MSG(rc == 0, "%s %s: rc %d, stderr '%s'", args[0], args[1] ? args[1] : "", rc, e);
    CHECK_MSG(e[0] == '\0', "%s: stderr '%s'", args[0], e);
    free(e);
    return o;
}

/* Exit 1 with exactly one "dacvox: ..." line on stderr and nothing on stdout. */
static void fails(const char *const *args, const char *needle)
{
    char *o, *e;
    int rc = run(&o, &e, args);
    CHECK_MSG(rc == 1, "%s: rc %d", args[0], rc);
    CHECK_MSG(count_lines(e) == 1 && !strncmp(e, "dacvox: ", 8), "%s: stderr '%s'", args[0], e);
    CHECK_MSG(!needle || strstr(e, needle), "%s: stderr '%s' lacks '%s'", args[0], e, needle);
    CHECK_MSG(o[0] == '\0', "%s: stdout '%s'", args[0], o);
    free(o);
    free(e);
}

/* Two models: a visible 2-voxel one, and a hidden one translated to x = 10. */
static void write_scene_file(const char *path)
{
    static const uint8_t m0[] = {0, 0, 0, 5, 1, 0, 0, 6};
    static const uint8_t m1[] = {0, 0, 0, 7};
    int32_t kids[2] = {2, 4};
    vb b;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 2, 1, 1, 2, m0);
    vb_model(&b, 1, 1, 1, 1, m1);
    vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
    vb_grp(&b, 1, 2, kids);
    vb_trn(&b, 2, 3, 0, NULL, NULL, NULL, "0 0 0");
    vb_shp(&b, 3, 0);
    vb_trn(&b, 4, 5, 0, NULL, "1", NULL, "10 0 0");
    vb_shp(&b, 5, 1);
    vb_finish(&b);
    CHECK(tu_write_file(path, b.p, b.len));
    vb_free(&b);
}

/* The largest c of the "x y z c" lines (the blob's palette stores entries 0..c). */
static unsigned max_colour(const char *dump)
{
    unsigned top = 0;
    const char *p = dump;
    while (*p) {
        const char *eol = strchr(p, '\n'), *last = eol;
        unsigned c;
        while (last > p && last[-1] != ' ') last--;
        c = (unsigned)strtoul(last, NULL, 10);
        if (c > top) top = c;
        p = eol + 1;
    }
    return top;
}

/* Every "x y z c" line with c replaced by 1. */
static char *as_geometry(const char *dump)
{
    char *g = (char *)malloc(strlen(dump) + 1), *q = g;
    const char *p = dump;
    while (*p) {
        const char *eol = strchr(p, '\n'), *last = eol;
        while (last > p && last[-1] != ' ') last--;
        memcpy(q, p, (size_t)(last - p));
        q += last - p;
        *q++ = '1';
        *q++ = '\n';
        p = eol + 1;
    }
    *q = '\0';
    return g;
}

static char *file_bytes(const char *path, size_t *n)
{
    char *b = (char *)tu_read_file(path, n);
    return b;
}

int main(void)
{
    char vox[1024], blob[1024], geo[1024], gen[1024], keep[1024], hidden[1024], named[1024], bad[1024];
    char *o, *v;
    snprintf(vox, sizeof vox, "%s", tu_tmp_path("cli_blob_sphere.vox"));
    snprintf(blob, sizeof blob, "%s", tu_tmp_path("cli_blob_sphere.dacvox"));
    snprintf(geo, sizeof geo, "%s", tu_tmp_path("cli_blob_sphere_geo.dacvox"));
    snprintf(gen, sizeof gen, "%s", tu_tmp_path("cli_blob_menger.dacvox"));
    snprintf(keep, sizeof keep, "%s", tu_tmp_path("cli_blob_keep.dacvox"));
    snprintf(hidden, sizeof hidden, "%s", tu_tmp_path("cli_blob_hidden.vox"));
    snprintf(named, sizeof named, "%s", tu_tmp_path("cli_blob_really_a_blob.vox"));
    snprintf(bad, sizeof bad, "%s", tu_tmp_path("cli_blob_bad.dacvox"));
    remove(blob);
    remove(keep);

    {   /* a .vox to convert, made by the generate command */
        const char *a[] = {"generate", "sphere", "--size", "20", "-o", vox, NULL};
        free(ok(a));
    }
    {   /* convert: one summary line; the dump of the blob is the dump of the .vox */
        const char *a[] = {"convert", vox, blob, NULL}, *d1[] = {"dump", vox, NULL}, *d2[] = {"dump", blob, NULL};
        char *dv, *db;
        o = ok(a);
        CHECK_MSG(count_lines(o) == 1 && !strncmp(o, "wrote ", 6) && strstr(o, "colour"), "convert said '%s'", o);
        free(o);
        dv = ok(d1);
        db = ok(d2);
        CHECK_MSG(count_lines(dv) > 100 && !strcmp(dv, db), "dump of the blob differs from the .vox's");
        {   /* geometry-only, 4^3 leaves: the same cells, colour 1 */
            const char *c[] = {"convert", "--geometry-only", vox, geo, "--leaf", "4", NULL}, *d3[] = {"dump", geo, NULL};
            char *dg, *want = as_geometry(dv);
            const char *i3[] = {"info", geo, NULL};
            free(ok(c));
            dg = ok(d3);
            CHECK_MSG(!strcmp(dg, want), "geometry-only dump is not the .vox's cells with colour 1");
            o = ok(i3);
            CHECK_MSG(strstr(o, "geometry-only, 4^3 leaves") && strstr(o, "palette         0\n"), "info gave '%s'", o);
            free(o);
            free(dg);
            free(want);
        }
        {   /* info: the numbers agree with the dump */
            const char *i1[] = {"info", blob, NULL}, *i2[] = {"info", "--json", blob, NULL};
            char want[64], want_palette[64];
            snprintf(want, sizeof want, "voxels:           %d\n", count_lines(dv));
            snprintf(want_palette, sizeof want_palette, "palette         %u\n", 4u * (max_colour(dv) + 1u));
            o = ok(i1);
            CHECK_MSG(strstr(o, want) && strstr(o, "dacvox blob 1.0, colour, 2^3 leaves") && strstr(o, "bbox_min:") &&
                          strstr(o, "bbox_max:") && strstr(o, "levels:") && strstr(o, "nodes per level:") &&
                          strstr(o, "pointer encoding:") && strstr(o, "bytes total:") && strstr(o, "masks+rank") &&
                          strstr(o, want_palette) && strstr(o, "bits per voxel:"),
                      "info gave '%s'", o);
            free(o);
            snprintf(want, sizeof want, "\"voxels\": %d,", count_lines(dv));
            o = ok(i2);
            CHECK_MSG(count_lines(o) == 1 && o[0] == '{' && strstr(o, want) && strstr(o, "\"format\": \"dacvox\"") &&
                          strstr(o, "\"nodes_per_level\": [1, ") && strstr(o, "\"pointer_encoding\": [") &&
                          strstr(o, "\"bytes\": {\"total\": ") && strstr(o, "\"bits_per_voxel\": "),
                      "info --json gave '%s'", o);
            free(o);
        }
        free(dv);
        free(db);
    }
    {
        const char *a[] = {"validate", blob, NULL};
        o = ok(a);
        CHECK_MSG(!strcmp(o, "ok\n"), "validate said '%s'", o);
        free(o);
    }
    {   /* generated scenes: menger level 2 has 20^2 cubes */
        const char *a[] = {"convert", "gen:menger:2", gen, "--geometry-only", "--leaf", "4", NULL};
        const char *d[] = {"dump", gen, NULL}, *c[] = {"convert", "gen:color", gen, NULL};
        const char *t[] = {"convert", "gen:terrain:40:7", gen, "--read-cost", "0", NULL};
        free(ok(a));
        o = ok(d);
        CHECK_MSG(count_lines(o) == 400, "menger 2 dumps %d cells", count_lines(o));
        free(o);
        free(ok(c));
        free(ok(t));
    }
    {   /* hidden instances: excluded by default, included on request */
        const char *a[] = {"convert", hidden, keep, NULL}, *b[] = {"convert", "--include-hidden", hidden, keep, NULL};
        const char *d[] = {"dump", keep, NULL};
        write_scene_file(hidden);
        free(ok(a));
        o = ok(d);
        CHECK_MSG(!strcmp(o, "-1 0 0 5\n0 0 0 6\n"), "dump gave '%s'", o);
        free(o);
        free(ok(b));
        o = ok(d);
        CHECK_MSG(!strcmp(o, "-1 0 0 5\n0 0 0 6\n10 0 0 7\n"), "dump --include-hidden gave '%s'", o);
        free(o);
    }
    {   /* failed converts: no file left; an existing target intact */
        const char *a[] = {"convert", tu_tmp_path("cli_blob_missing.vox"), blob, NULL};
        const char *b[] = {"convert", "gen:nonsense:5", keep, NULL};
        char *before, *after;
        size_t nb, na;
        remove(bad);
        {
            const char *c[] = {"convert", tu_tmp_path("cli_blob_missing.vox"), bad, NULL};
            fails(c, "cannot open");
            CHECK(!exists(bad));
        }
        before = file_bytes(blob, &nb);
        fails(a, "cannot open");
        after = file_bytes(blob, &na);
        CHECK(before && after && nb == na && memcmp(before, after, nb) == 0);
        free(before);
        free(after);
        before = file_bytes(keep, &nb);
        fails(b, "bad generator");
        after = file_bytes(keep, &na);
        CHECK(before && after && nb == na && memcmp(before, after, nb) == 0);
        free(before);
        free(after);
        {   /* a corrupt .vox */
            char *bytes = file_bytes(vox, &nb);
            const char *c[] = {"convert", bad, keep, NULL};
            CHECK(tu_write_file(bad, bytes, nb / 2));
            before = file_bytes(keep, &na);
            fails(c, NULL);
            after = file_bytes(keep, &nb);
            CHECK(before && after && nb == na && memcmp(before, after, nb) == 0);
            free(before);
            free(after);
            free(bytes);
        }
    }
    {   /* validate a damaged blob and a non-blob */
        size_t n;
        char *bytes = file_bytes(blob, &n);
        const char *a[] = {"validate", bad, NULL}, *b[] = {"validate", vox, NULL};
        bytes[n - 5] ^= 0x40;
        CHECK(tu_write_file(bad, bytes, n));
        fails(a, "CRC32C");
        CHECK(tu_write_file(bad, bytes, n - 6));
        fails(a, "whole number of 32-bit words");
        fails(b, "signature");
        free(bytes);
    }
    {   /* a later format minor's layout: info reads it, with no specialisation to give */
        size_t n, ln = 0;
        char *bytes = file_bytes(blob, &n);
        uint32_t *w = (uint32_t *)malloc(n), *later = NULL;
        const char *a[] = {"info", bad, NULL}, *b[] = {"info", "--json", bad, NULL};
        CHECK(bytes && w && n % 4 == 0);
        if (bytes && w) {
            memcpy(w, bytes, n);
            later = tb_later_minor(w, n / 4, &ln);
        }
        CHECK(later && tu_write_file(bad, later, 4 * ln));
        o = ok(a);
        CHECK_MSG(strstr(o, "dacvox blob 1.1") && strstr(o, "glsl defines:     none (a later format minor"),
                  "info of a later minor gave '%s'", o);
        free(o);
        o = ok(b);
        CHECK_MSG(strstr(o, "\"glsl_defines\": {}"), "info --json of a later minor gave '%s'", o);
        free(o);
        free(later);
        free(w);
        free(bytes);
    }
    {   /* info and dump go by content, not by name */
        size_t n;
        char *bytes = file_bytes(blob, &n);
        const char *a[] = {"info", named, NULL}, *b[] = {"dump", named, NULL}, *c[] = {"dump", blob, NULL};
        CHECK(tu_write_file(named, bytes, n));
        o = ok(a);
        CHECK_MSG(strstr(o, "dacvox blob") != NULL, "info of a blob named .vox gave '%s'", o);
        free(o);
        o = ok(b);
        v = ok(c);
        CHECK(!strcmp(o, v));
        free(o);
        free(v);
        free(bytes);
    }
    {   /* usage errors */
        const char *a[] = {"convert", vox, NULL}, *b[] = {"convert", vox, blob, "--leaf", "3", NULL};
        const char *c[] = {"convert", vox, blob, "--fast", NULL}, *d[] = {"validate", NULL};
        const char *e[] = {"info", "--frame", blob, NULL}, *f[] = {"convert", vox, blob, "x", NULL};
        fails(a, "usage");
        fails(b, "--leaf");
        fails(c, "unknown option");
        fails(d, "usage");
        fails(e, NULL);
        fails(f, "more than one");
    }
    return tu_finish("test_cli_blob");
}
