/* The CLI's .vox commands (info, dump, generate): outputs, exit codes, one-line errors. */
#include "cli_capture.h"
#include "harness.h"
#include "test_vox_builder.h"

#include <stdlib.h>
#include <string.h>

/* Exit 1 with exactly one "dacvox: ..." line on stderr and nothing on stdout. */
static void expect_failure(const char *const *args, const char *needle)
{
    char *o, *e;
    int rc = run(&o, &e, args);
    CHECK_MSG(rc == 1, "%s: rc %d", args[0], rc);
    CHECK_MSG(count_lines(e) == 1 && !strncmp(e, "dacvox: ", 8), "stderr '%s'", e);
    CHECK_MSG(!needle || strstr(e, needle), "stderr '%s' lacks '%s'", e, needle);
    CHECK(o[0] == '\0');
    free(o);
    free(e);
}

/* Two models: a visible 2-voxel one, and a hidden one translated to x = 10. */
static void write_scene_file(const char *path)
{
    static const uint8_t m0[] = {0, 0, 0, 5, 1, 0, 0, 6};
    static const uint8_t m1[] = {0, 0, 0, 7};
    vb b;
    vb_init(&b);
    vb_header(&b, 150);
    vb_model(&b, 2, 1, 1, 2, m0);
    vb_model(&b, 1, 1, 1, 1, m1);
    {
        int32_t kids[2] = {2, 4};
        vb_trn(&b, 0, 1, -1, NULL, NULL, NULL, NULL);
        vb_grp(&b, 1, 2, kids);
        vb_trn(&b, 2, 3, 0, NULL, NULL, NULL, "0 0 0");
        vb_shp(&b, 3, 0);
        vb_trn(&b, 4, 5, 0, NULL, "1", NULL, "10 0 0");
        vb_shp(&b, 5, 1);
    }
    vb_finish(&b);
    CHECK(tu_write_file(path, b.p, b.len));
    vb_free(&b);
}

int main(void)
{
    char *o, *e;
    char path[4096], gen[4096], bad[4096];
    snprintf(path, sizeof path, "%s", tu_tmp_path("cli_vox_scene.vox"));
    snprintf(gen, sizeof gen, "%s", tu_tmp_path("cli_vox_gen.vox"));
    snprintf(bad, sizeof bad, "%s", tu_tmp_path("cli_vox_bad.vox"));
    write_scene_file(path);

    {   /* dump: world cells by the formula: size 2 -> x in {-1, 0}; hidden one excluded */
        const char *a[] = {"dump", path, NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK_MSG(!strcmp(o, "-1 0 0 5\n0 0 0 6\n"), "dump gave '%s'", o);
        CHECK(e[0] == '\0');
        free(o);
        free(e);
    }
    {
        const char *a[] = {"dump", "--include-hidden", path, NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK_MSG(!strcmp(o, "-1 0 0 5\n0 0 0 6\n10 0 0 7\n"), "dump --include-hidden gave '%s'", o);
        free(o);
        free(e);
    }
    {
        const char *a[] = {"info", "--json", path, NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK_MSG(strstr(o, "\"voxels\": 2,") && strstr(o, "\"bbox_min\": [-1, 0, 0]") &&
                      strstr(o, "\"bbox_max\": [0, 0, 0]") && strstr(o, "\"instances\": 2") &&
                      strstr(o, "\"hidden_instances\": 1") && strstr(o, "\"models\": 2"),
                  "info --json gave '%s'", o);
        free(o);
        free(e);
    }
    {
        const char *a[] = {"info", "--json", "--include-hidden", path, NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK_MSG(strstr(o, "\"voxels\": 3,") && strstr(o, "\"bbox_max\": [10, 0, 0]"), "info gave '%s'", o);
        free(o);
        free(e);
    }
    {
        const char *a[] = {"info", path, NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK(strstr(o, "voxels:") && strstr(o, "version 150"));
        free(o);
        free(e);
    }
    {   /* generate -> info -> dump agree, and the count matches 20^2 for menger level 2 */
        const char *a[] = {"generate", "menger", "--level", "2", "-o", gen, NULL};
        const char *b[] = {"dump", gen, NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK_MSG(strstr(o, "400 voxels") != NULL, "generate said '%s' / '%s'", o, e);
        free(o);
        free(e);
        CHECK(run(&o, &e, b) == 0);
        CHECK_MSG(count_lines(o) == 400, "dump of menger 2 has %d lines", count_lines(o));
        free(o);
        free(e);
    }
    {
        const char *a[] = {"generate", "terrain", "--size", "32", "--seed", "3", "-o", gen, NULL};
        CHECK(run(&o, &e, a) == 0);
        free(o);
        free(e);
    }

    /* bad usage and bad input: exit 1, one line, nothing on stdout */
    {
        const char *a[] = {"frobnicate", NULL};
        expect_failure(a, "unknown command");
    }
    {
        const char *a[] = {"info", NULL};
        expect_failure(a, "missing input");
    }
    {
        const char *a[] = {"info", "--bogus", path, NULL};
        expect_failure(a, "unknown option");
    }
    {
        const char *a[] = {"dump", path, "--frame", "-3", NULL};
        expect_failure(a, "--frame");
    }
    {
        const char *a[] = {"info", "/nonexistent/dir/x.vox", NULL};
        expect_failure(a, "cannot open");
    }
    {
        const char *a[] = {"generate", "menger", "--size", "9", "-o", gen, NULL};
        expect_failure(a, "--level");
    }
    {
        const char *a[] = {"generate", "teapot", "-o", gen, NULL};
        expect_failure(a, "unknown KIND");
    }
    {
        const char *a[] = {"generate", "sphere", "--size", "64", NULL};
        expect_failure(a, "-o");
    }
    {   /* a file that is not MagicaVoxel */
        static const uint8_t slab[12] = {16, 0, 0, 0, 16, 0, 0, 0, 16, 0, 0, 0};
        const char *a[] = {"dump", bad, NULL};
        CHECK(tu_write_file(bad, slab, sizeof slab));
        expect_failure(a, NULL);
    }
    {   /* a failed generate leaves no file */
        const char *a[] = {"generate", "sphere", "--size", "8", "-o", "/nonexistent/dir/out.vox", NULL};
        expect_failure(a, NULL);
    }
    {
        const char *a[] = {"--version", NULL};
        CHECK(run(&o, &e, a) == 0);
        CHECK(strstr(o, DACVOX_VERSION_STRING) != NULL);
        free(o);
        free(e);
    }
    return tu_finish("test_cli_vox");
}
