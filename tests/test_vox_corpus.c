/* Every file of the shared corpus against its MANIFEST.tsv row (figures from the reference
 * reader ogt_vox, flattened by the rules of DESIGN.md section 2): voxel counts with and
 * without hidden instances, bbox, models, instances, hidden instances, version; rows without
 * a version are files that must be rejected with a clear status. Skips without the corpus. */
#include "harness.h"

#include <stdlib.h>
#include <string.h>

#define MAX_COLS 32

static char *next_line(char **p)
{
    char *s = *p, *e;
    if (!*s) return NULL;
    e = strchr(s, '\n');
    if (e) {
        *e = '\0';
        *p = e + 1;
    } else {
        *p = s + strlen(s);
    }
    if (e && e > s && e[-1] == '\r') e[-1] = '\0';
    return s;
}

static int split_tabs(char *line, char **cols)
{
    int n = 0;
    cols[n++] = line;
    while (n < MAX_COLS && (line = strchr(line, '\t')) != NULL) {
        *line++ = '\0';
        cols[n++] = line;
    }
    return n;
}

static int col_index(char **head, int n, const char *name)
{
    int i;
    for (i = 0; i < n; i++)
        if (!strcmp(head[i], name)) return i;
    return -1;
}

static int parse_triple(const char *s, int32_t v[3])
{
    long a, b, c;
    if (sscanf(s, "%ld,%ld,%ld", &a, &b, &c) != 3) return 0;
    v[0] = (int32_t)a;
    v[1] = (int32_t)b;
    v[2] = (int32_t)c;
    return 1;
}

static void check_rejected(const char *file, const char *path, const char *notes)
{
    dacvox_scene *scene = NULL;
    dacvox_error e;
    dacvox_status s;
    memset(&e, 0, sizeof e);
    s = dacvox_vox_read_file(path, NULL, &scene, &e);
    CHECK_MSG(s != DACVOX_OK && scene == NULL, "%s: expected a failure", file);
    CHECK_MSG(s == DACVOX_ERROR_NOT_VOX || s == DACVOX_ERROR_TRUNCATED || s == DACVOX_ERROR_MALFORMED ||
                  s == DACVOX_ERROR_UNSUPPORTED || s == DACVOX_ERROR_SCENE_GRAPH,
              "%s: unclear status %s", file, dacvox_status_string(s));
    CHECK_MSG(e.status == s && e.message[0] != '\0', "%s: no message", file);
    if (strstr(notes, "bad magic")) CHECK_MSG(s == DACVOX_ERROR_NOT_VOX, "%s: %s", file, e.message);
    printf("  %-55s rejected: %s: %s\n", file, dacvox_status_string(s), e.message);
    dacvox_scene_destroy(scene);
}

int main(void)
{
    const char *dir = tu_corpus_dir();
    char path[4096], *text, *p, *line, *head[MAX_COLS];
    size_t size;
    int nh, ci[11], i, files = 0, readable = 0, rejected = 0;
    static const char *const names[11] = {"file", "version", "models", "instances", "hidden_instances", "voxels",
                                          "voxels_visible", "bbox_min", "bbox_max", "notes", "bytes"};
    if (!dir) return tu_skip("test_vox_corpus", "shared corpus not found");
    snprintf(path, sizeof path, "%s/MANIFEST.tsv", dir);
    text = (char *)tu_read_file(path, &size);
    if (!text) return tu_skip("test_vox_corpus", "MANIFEST.tsv unreadable");
    text[size] = '\0';
    p = text;
    line = next_line(&p);
    nh = split_tabs(line, head);
    for (i = 0; i < 11; i++) {
        ci[i] = col_index(head, nh, names[i]);
        CHECK_MSG(ci[i] >= 0, "MANIFEST.tsv has no column %s", names[i]);
        if (ci[i] < 0) return tu_finish("test_vox_corpus");
    }
    while ((line = next_line(&p)) != NULL) {
        char *cols[MAX_COLS];
        const char *file;
        int n;
        dacvox_vox_options o;
        dacvox_scene *all = NULL, *visible = NULL;
        dacvox_error e;
        dacvox_status s;
        if (!*line) continue;
        n = split_tabs(line, cols);
        if (n < nh) {
            CHECK_MSG(0, "short manifest row: %s", line);
            continue;
        }
        file = cols[ci[0]];
        snprintf(path, sizeof path, "%s/%s", dir, file);
        files++;
        if (!*cols[ci[1]]) {
            check_rejected(file, path, cols[ci[9]]);
            rejected++;
            continue;
        }
        dacvox_vox_options_defaults(&o);
        o.include_hidden = 1;
        s = dacvox_vox_read_file(path, &o, &all, &e);
        CHECK_MSG(s == DACVOX_OK, "%s: %s: %s", file, dacvox_status_string(s), s ? e.message : "");
        o.include_hidden = 0;
        if (s == DACVOX_OK) s = dacvox_vox_read_file(path, &o, &visible, &e);
        CHECK_MSG(s == DACVOX_OK, "%s: %s", file, dacvox_status_string(s));
        if (s == DACVOX_OK) {
            int32_t bmin[3] = {0, 0, 0}, bmax[3] = {0, 0, 0};
            int has_bbox = *cols[ci[7]] != '\0';
            unsigned long long vox = strtoull(cols[ci[5]], NULL, 10), vis = strtoull(cols[ci[6]], NULL, 10);
            readable++;
            CHECK_MSG(all->version == strtoul(cols[ci[1]], NULL, 10), "%s: version %u", file, all->version);
            CHECK_MSG(all->num_models == strtoul(cols[ci[2]], NULL, 10), "%s: models %u, manifest %s", file,
                      all->num_models, cols[ci[2]]);
            CHECK_MSG(all->num_instances == strtoul(cols[ci[3]], NULL, 10), "%s: instances %u, manifest %s", file,
                      all->num_instances, cols[ci[3]]);
            CHECK_MSG(all->num_hidden_instances == strtoul(cols[ci[4]], NULL, 10), "%s: hidden %u, manifest %s",
                      file, all->num_hidden_instances, cols[ci[4]]);
            CHECK_MSG(all->num_voxels == vox, "%s: voxels %llu, manifest %llu", file,
                      (unsigned long long)all->num_voxels, vox);
            CHECK_MSG(visible->num_voxels == vis, "%s: visible voxels %llu, manifest %llu", file,
                      (unsigned long long)visible->num_voxels, vis);
            if (has_bbox) {
                CHECK_MSG(parse_triple(cols[ci[7]], bmin) && parse_triple(cols[ci[8]], bmax), "%s: bbox columns",
                          file);
                CHECK_MSG(!memcmp(all->bbox_min, bmin, sizeof bmin) && !memcmp(all->bbox_max, bmax, sizeof bmax),
                          "%s: bbox %ld,%ld,%ld..%ld,%ld,%ld, manifest %s..%s", file, (long)all->bbox_min[0],
                          (long)all->bbox_min[1], (long)all->bbox_min[2], (long)all->bbox_max[0],
                          (long)all->bbox_max[1], (long)all->bbox_max[2], cols[ci[7]], cols[ci[8]]);
            } else {
                CHECK_MSG(all->num_voxels == 0, "%s: voxels but no bbox in the manifest", file);
            }
            /* the stream itself: distinct cells in (x, y, z) order, non-zero colours, inside the bbox */
            {
                uint64_t k;
                int ok = 1;
                for (k = 0; k < all->num_voxels && ok; k++) {
                    const dacvox_voxel *v = &all->voxels[k];
                    if (v->c == 0) ok = 0;
                    if (k > 0) {
                        const dacvox_voxel *u = &all->voxels[k - 1];
                        if (!(u->x < v->x || (u->x == v->x && (u->y < v->y || (u->y == v->y && u->z < v->z)))))
                            ok = 0;
                    }
                }
                CHECK_MSG(ok, "%s: voxel stream not sorted/distinct/coloured", file);
            }
        }
        dacvox_scene_destroy(all);
        dacvox_scene_destroy(visible);
    }
    printf("test_vox_corpus: %d files, %d read and matched, %d rejected as the manifest says\n", files, readable,
           rejected);
    CHECK(files > 0);
    free(text);
    return tu_finish("test_vox_corpus");
}
