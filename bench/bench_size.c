/* Size and build speed against the baselines, on the same voxels in the same run: for every
 * shared-corpus file and the generated scenes, the bytes of Kampe's SVDAG32, of the thesis word
 * array and of the thesis's DAC (optimal widths; sdsl's default fixed 4-bit widths as well), and
 * of ours in colour and geometry mode; the ratios, bits per voxel, build time, voxels per second
 * and peak memory. docs/BASELINES.md has the layouts and the headline table.
 *
 * Usage: bench_size [--quick] [--csv FILE] [--json FILE] [--corpus DIR] [--only TEXT]
 *                   [--brick SIDE] [--max-memory GIB] [--no-fork]
 *   --quick       the corpus and the small generated scenes only (menger 5, terrain, sphere and
 *                 shell 512): a couple of minutes on a shared 2-core machine
 *   --csv/--json  where to write the table (default bench_size.csv / bench_size.json)
 *   --corpus      the corpus folder (default DACVOX_CORPUS_DIR; skipped when it has no MANIFEST.tsv)
 *   --only        only the scenes whose name contains TEXT
 *   --brick       brick side for the generated scenes (default 64)
 *   --max-memory  build memory limit, GiB (default 16)
 *   --no-fork     run every scene in this process (peak RSS is then the process's so far)
 *
 * Each scene runs in a child process so that its peak RSS (getrusage in the child) is its own.
 * Corpus files are read with the default .vox options (hidden instances excluded) and built from
 * their voxel stream; generated scenes are built brick by brick (dacvox_generate_brick), which is
 * how the large ones fit in memory. Times are wall-clock seconds, one thread.
 *
 * Ours is the whole .dacvox blob (include/dacvox/blob.h, default options) of the 2^3-leaf DAG:
 * header, level directory, masks and rank directories, pointers, leaves and, in colour mode, the
 * palette, entries up to the highest colour index used (the baselines store no palette; the CSV gives the palette and header bytes so
 * they can be taken off). No materials are stored. */
#define _POSIX_C_SOURCE 200809L

#include "baseline.h"
#include "bench_clock.h"
#include "dacvox/blob.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define MAX_SCENES 256

typedef struct scene_spec {
    char name[96];
    int corpus;             /* 1: path is a .vox file; 0: gen */
    char path[1024];
    dacvox_generator gen;
} scene_spec;

/* One table row; plain data so that a child can hand it to the parent through a pipe. */
typedef struct row {
    char name[96];
    int corpus;
    int ok;
    int skipped;            /* a corpus file the reader refuses (the corpus holds some on purpose) */
    char error[300];
    uint64_t voxels;
    uint32_t levels;
    uint64_t svdag32, thesis_array, thesis_dac, thesis_dac4, ours_colour, ours_geometry;
    uint64_t ours_colour_palette, ours_colour_overhead, ours_geometry_overhead; /* overhead: header, directory, padding */
    uint64_t ours_colour_smallest, ours_geometry_smallest; /* blob options read_cost = 0 */
    double read_s, build_colour_s, encode_colour_s, build_geometry_s, encode_geometry_s, svdag32_s, thesis_s;
    double peak_rss_mib, dag_peak_mib;
} row;

typedef struct config {
    int quick, fork_each;
    const char *csv, *json, *corpus, *only;
    uint32_t brick;
    uint64_t max_memory;
} config;

/* Copies src into dst, cut to fit. */
static void copy_text(char *dst, size_t size, const char *src)
{
    size_t n = strlen(src);
    if (n >= size) n = size - 1;
    memcpy(dst, src, n);
    dst[n] = 0;
}

static int fail(row *r, const char *what, dacvox_status s, const dacvox_error *e)
{
    snprintf(r->error, sizeof r->error, "%s: %s: %s", what, dacvox_status_string(s), e->message);
    return 0;
}

/* ---- ours ---------------------------------------------------------------------------------- */

/* Encodes dag as a blob (default options, or read_cost 0 for the smallest blob when smallest is
 * non-NULL) and notes its bytes, its palette and header bytes and the seconds the encoding took.
 * The blob is validated (dacvox_blob_get_stats) outside the timing. */
static int ours_bytes(const dv_dag *dag, const dacvox_rgba *palette, uint64_t *bytes, uint64_t *palette_bytes,
                      uint64_t *overhead, double *seconds, uint64_t *smallest, row *r)
{
    uint32_t *words = NULL;
    size_t n = 0;
    dacvox_blob_stats st;
    dacvox_blob_options o;
    dacvox_error e;
    dacvox_status s;
    double t0 = now();
    if ((s = dacvox_blob_encode(dag, palette, NULL, 0, NULL, &words, &n, &e)) != DACVOX_OK)
        return fail(r, "blob encode", s, &e);
    *seconds = now() - t0;
    if (smallest) {
        uint32_t *w0 = NULL;
        size_t n0 = 0;
        dacvox_blob_options_defaults(&o);
        o.read_cost = 0.0;
        if ((s = dacvox_blob_encode(dag, palette, NULL, 0, &o, &w0, &n0, &e)) != DACVOX_OK) {
            dacvox_free(NULL, words);
            return fail(r, "blob encode, read_cost 0", s, &e);
        }
        dacvox_free(NULL, w0);
        *smallest = 4 * (uint64_t)n0;
    }
    s = dacvox_blob_get_stats(words, n, &st, &e);
    dacvox_free(NULL, words);
    if (s != DACVOX_OK) return fail(r, "blob stats", s, &e);
    *bytes = st.bytes_total;
    if (palette_bytes) *palette_bytes = st.bytes_palette;
    *overhead = st.bytes_header + st.bytes_directory + st.bytes_padding;
    return 1;
}

/* ---- one scene ------------------------------------------------------------------------------ */

typedef struct source {
    const scene_spec *spec;
    const dacvox_scene *scene; /* corpus */
    int32_t lo[3], hi[3];      /* generated: the extent */
    dacvox_rgba palette[256];
} source;

static dacvox_status build(const source *src, const config *cf, uint32_t leaf_side, int geometry_only, dacvox_dag **dag,
                           dacvox_error *e)
{
    dacvox_build_options o;
    dacvox_build_options_defaults(&o);
    o.leaf_side = leaf_side;
    o.geometry_only = geometry_only;
    o.max_memory = cf->max_memory;
    if (src->scene)
        return dacvox_dag_build_voxels(src->scene->voxels, (size_t)src->scene->num_voxels, &o, dag, e);
    return dacvox_dag_build_bricks(src->lo, src->hi, cf->brick, dacvox_generate_brick, (void *)&src->spec->gen, &o,
                                   dag, e);
}

static int run_scene(const scene_spec *spec, const config *cf, row *r)
{
    dacvox_scene *scene = NULL;
    dacvox_dag *dag = NULL;
    dacvox_error e;
    dacvox_status s;
    source src;
    double t0;
    int ok = 0;

    memset(&src, 0, sizeof src);
    src.spec = spec;
    t0 = now();
    if (spec->corpus) {
        if ((s = dacvox_vox_read_file(spec->path, NULL, &scene, &e)) != DACVOX_OK) {
            r->skipped = 1;
            return fail(r, "read", s, &e);
        }
        src.scene = scene;
        memcpy(src.palette, scene->palette, sizeof src.palette);
    } else if ((s = dacvox_generator_bounds(&spec->gen, src.lo, src.hi, &e)) != DACVOX_OK ||
               (s = dacvox_generator_palette(&spec->gen, src.palette, &e)) != DACVOX_OK) {
        return fail(r, "generator", s, &e);
    }
    r->read_s = now() - t0;

    /* ours, colour; then the thesis layout and its DACs from the same DAG */
    t0 = now();
    if ((s = build(&src, cf, 2, 0, &dag, &e)) != DACVOX_OK) {
        fail(r, "build colour", s, &e);
        goto done;
    }
    r->build_colour_s = now() - t0;
    r->voxels = dag->voxel_count;
    r->levels = dag->levels;
    r->dag_peak_mib = (double)dacvox_dag_build_peak_bytes(dag) / (1024.0 * 1024.0);
    if (!ours_bytes(dag, src.palette, &r->ours_colour, &r->ours_colour_palette, &r->ours_colour_overhead,
                    &r->encode_colour_s, &r->ours_colour_smallest, r))
        goto done;
    {
        dv_thesis t;
        dv_thesis_dac opt, four;
        t0 = now();
        if ((s = dv_thesis_build(dag, NULL, &t, &e)) != DACVOX_OK) {
            fail(r, "thesis", s, &e);
            goto done;
        }
        dacvox_dag_destroy(dag);
        dag = NULL;
        if ((s = dv_thesis_dac_build(&t, 0, NULL, &opt, &e)) != DACVOX_OK) {
            dv_thesis_free(&t);
            fail(r, "thesis DAC", s, &e);
            goto done;
        }
        r->thesis_s = now() - t0;
        if ((s = dv_thesis_dac_build(&t, 4, NULL, &four, &e)) != DACVOX_OK) {
            dv_thesis_free(&t);
            dv_thesis_dac_free(&opt);
            fail(r, "thesis DAC, 4-bit widths", s, &e);
            goto done;
        }
        r->thesis_array = dv_thesis_bytes(&t);
        r->thesis_dac = dv_thesis_dac_bytes(&opt);
        r->thesis_dac4 = dv_thesis_dac_bytes(&four);
        dv_thesis_free(&t);
        dv_thesis_dac_free(&opt);
        dv_thesis_dac_free(&four);
    }

    /* ours, geometry */
    t0 = now();
    if ((s = build(&src, cf, 2, 1, &dag, &e)) != DACVOX_OK) {
        fail(r, "build geometry", s, &e);
        goto done;
    }
    r->build_geometry_s = now() - t0;
    if (!ours_bytes(dag, NULL, &r->ours_geometry, NULL, &r->ours_geometry_overhead, &r->encode_geometry_s,
                    &r->ours_geometry_smallest, r))
        goto done;
    dacvox_dag_destroy(dag);
    dag = NULL;

    /* Kampe SVDAG32: its own 4^3 geometry DAG, then the word array */
    t0 = now();
    if ((s = build(&src, cf, 4, 1, &dag, &e)) != DACVOX_OK) {
        fail(r, "build 4^3", s, &e);
        goto done;
    }
    {
        dv_svdag32 k;
        if ((s = dv_svdag32_build(dag, NULL, &k, &e)) != DACVOX_OK) {
            fail(r, "svdag32", s, &e);
            goto done;
        }
        r->svdag32_s = now() - t0;
        r->svdag32 = dv_svdag32_bytes(&k);
        dv_svdag32_free(&k);
    }
    ok = 1;
done:
    dacvox_dag_destroy(dag);
    dacvox_scene_destroy(scene);
    r->peak_rss_mib = peak_rss_mib();
    return ok;
}

/* Runs one scene in a child process (its row comes back through a pipe) or in this one. */
static void measure(const scene_spec *spec, const config *cf, row *r)
{
    int fd[2];
    pid_t pid;
    memset(r, 0, sizeof *r);
    copy_text(r->name, sizeof r->name, spec->name);
    r->corpus = spec->corpus;
    if (!cf->fork_each) {
        r->ok = run_scene(spec, cf, r);
        return;
    }
    fflush(stdout);
    if (pipe(fd) != 0 || (pid = fork()) < 0) {
        snprintf(r->error, sizeof r->error, "fork failed");
        return;
    }
    if (pid == 0) {
        size_t off = 0;
        close(fd[0]);
        r->ok = run_scene(spec, cf, r);
        while (off < sizeof *r) {
            ssize_t k = write(fd[1], (const char *)r + off, sizeof *r - off);
            if (k <= 0) _exit(1);
            off += (size_t)k;
        }
        _exit(0);
    } else {
        size_t off = 0;
        int status = 0;
        close(fd[1]);
        while (off < sizeof *r) {
            ssize_t k = read(fd[0], (char *)r + off, sizeof *r - off);
            if (k <= 0) break;
            off += (size_t)k;
        }
        close(fd[0]);
        waitpid(pid, &status, 0);
        if (off < sizeof *r) {
            memset(r, 0, sizeof *r);
            copy_text(r->name, sizeof r->name, spec->name);
            r->corpus = spec->corpus;
            snprintf(r->error, sizeof r->error, "the child process died (status %d)", status);
        }
    }
}

/* ---- scenes --------------------------------------------------------------------------------- */

static int add_generated(scene_spec *specs, int n, const config *cf, dacvox_generator_kind kind, uint32_t arg,
                         int quick_ok)
{
    scene_spec *s;
    if (cf->quick && !quick_ok) return n;
    if (n == MAX_SCENES) return n;
    s = &specs[n];
    memset(s, 0, sizeof *s);
    dacvox_generator_defaults(&s->gen, kind);
    if (kind == DACVOX_GEN_MENGER) s->gen.level = arg;
    else s->gen.size = arg;
    snprintf(s->name, sizeof s->name, "%s-%u", dacvox_generator_kind_name(kind), arg);
    if (cf->only && !strstr(s->name, cf->only)) return n;
    return n + 1;
}

/* The corpus files, in MANIFEST.tsv order (its first column). */
static int add_corpus(scene_spec *specs, int n, const config *cf)
{
    char path[1200], line[4096];
    FILE *f;
    int header = 1;
    snprintf(path, sizeof path, "%s/MANIFEST.tsv", cf->corpus);
    if (!(f = fopen(path, "r"))) {
        printf("corpus: %s not found, corpus skipped\n", path);
        return n;
    }
    while (fgets(line, sizeof line, f) && n < MAX_SCENES) {
        char *tab = strchr(line, '\t');
        scene_spec *s = &specs[n];
        if (header) {
            header = 0;
            continue;
        }
        if (!tab) continue;
        *tab = 0;
        if (cf->only && !strstr(line, cf->only)) continue;
        if (strlen(cf->corpus) + strlen(line) + 2 > sizeof s->path) continue;
        memset(s, 0, sizeof *s);
        s->corpus = 1;
        copy_text(s->name, sizeof s->name, line);
        copy_text(s->path, sizeof s->path, cf->corpus);
        strcat(s->path, "/");
        strcat(s->path, line);
        n++;
    }
    fclose(f);
    return n;
}

/* ---- output --------------------------------------------------------------------------------- */

static double ratio(uint64_t a, uint64_t b) { return b ? (double)a / (double)b : 0.0; }
static double bpv(uint64_t bytes, uint64_t voxels) { return voxels ? 8.0 * (double)bytes / (double)voxels : 0.0; }

static void print_header(void)
{
    printf("%-44s %11s %10s %10s %10s %10s %10s %7s %7s %7s %6s %8s %7s %7s\n", "scene", "voxels", "SVDAG32",
           "thesis", "thesisDAC", "ours geo", "ours col", "geo/S32", "col/arr", "col/DAC", "bpv", "build s",
           "Mvox/s", "RSS MiB");
}

static void print_row(const row *r)
{
    double t = r->build_colour_s + r->encode_colour_s;
    if (!r->ok) {
        printf("%-44s %s: %s\n", r->name, r->skipped ? "skipped" : "FAILED", r->error);
        return;
    }
    printf("%-44s %11llu %10llu %10llu %10llu %10llu %10llu %7.3f %7.3f %7.3f %6.2f %8.4f %7.2f %7.1f\n", r->name,
           (unsigned long long)r->voxels, (unsigned long long)r->svdag32, (unsigned long long)r->thesis_array,
           (unsigned long long)r->thesis_dac, (unsigned long long)r->ours_geometry,
           (unsigned long long)r->ours_colour, ratio(r->ours_geometry, r->svdag32),
           ratio(r->ours_colour, r->thesis_array), ratio(r->ours_colour, r->thesis_dac),
           bpv(r->ours_colour, r->voxels), t, t > 0 ? (double)r->voxels / t / 1e6 : 0.0, r->peak_rss_mib);
    fflush(stdout);
}

typedef struct totals {
    int files, failed, skipped;
    uint64_t voxels, svdag32, thesis_array, thesis_dac, thesis_dac4, ours_colour, ours_geometry, ours_colour_palette;
    uint64_t ours_colour_smallest, ours_geometry_smallest, ours_colour_overhead, ours_geometry_overhead;
    double seconds;
} totals;

static void add_total(totals *t, const row *r)
{
    if (!r->ok) {
        if (r->skipped) t->skipped++;
        else t->failed++;
        return;
    }
    t->files++;
    t->voxels += r->voxels;
    t->svdag32 += r->svdag32;
    t->thesis_array += r->thesis_array;
    t->thesis_dac += r->thesis_dac;
    t->thesis_dac4 += r->thesis_dac4;
    t->ours_colour += r->ours_colour;
    t->ours_geometry += r->ours_geometry;
    t->ours_colour_palette += r->ours_colour_palette;
    t->ours_colour_smallest += r->ours_colour_smallest;
    t->ours_geometry_smallest += r->ours_geometry_smallest;
    t->ours_colour_overhead += r->ours_colour_overhead;
    t->ours_geometry_overhead += r->ours_geometry_overhead;
    t->seconds += r->build_colour_s + r->encode_colour_s;
}

static void print_totals(const totals *t)
{
    printf("\ncorpus totals (%d files; %d unreadable skipped, %d failed): %llu voxels\n", t->files, t->skipped, t->failed,
           (unsigned long long)t->voxels);
    printf("  bytes: SVDAG32 %llu, thesis array %llu, thesis DAC %llu (4-bit widths %llu), ours geometry %llu, "
           "ours colour %llu\n",
           (unsigned long long)t->svdag32, (unsigned long long)t->thesis_array, (unsigned long long)t->thesis_dac,
           (unsigned long long)t->thesis_dac4, (unsigned long long)t->ours_geometry,
           (unsigned long long)t->ours_colour);
    printf("  ratios of the sums: ours geometry / SVDAG32 %.3f, ours colour / thesis array %.3f, "
           "ours colour / thesis DAC %.3f (/ 4-bit DAC %.3f), thesis DAC / thesis array %.3f\n",
           ratio(t->ours_geometry, t->svdag32), ratio(t->ours_colour, t->thesis_array),
           ratio(t->ours_colour, t->thesis_dac), ratio(t->ours_colour, t->thesis_dac4),
           ratio(t->thesis_dac, t->thesis_array));
    printf("  without our palettes (%llu bytes): ours colour / thesis array %.3f, / thesis DAC %.3f; headers and "
           "directories: colour %llu, geometry %llu bytes\n",
           (unsigned long long)t->ours_colour_palette, ratio(t->ours_colour - t->ours_colour_palette, t->thesis_array),
           ratio(t->ours_colour - t->ours_colour_palette, t->thesis_dac), (unsigned long long)t->ours_colour_overhead,
           (unsigned long long)t->ours_geometry_overhead);
    printf("  smallest blobs (read_cost 0): geometry %llu (/ SVDAG32 %.3f), colour %llu (/ thesis DAC %.3f)\n",
           (unsigned long long)t->ours_geometry_smallest, ratio(t->ours_geometry_smallest, t->svdag32),
           (unsigned long long)t->ours_colour_smallest, ratio(t->ours_colour_smallest, t->thesis_dac));
    printf("  bits per voxel: SVDAG32 %.2f, thesis array %.2f, thesis DAC %.2f, ours geometry %.2f, ours colour %.2f;"
           " build %.2f Mvoxels/s\n",
           bpv(t->svdag32, t->voxels), bpv(t->thesis_array, t->voxels), bpv(t->thesis_dac, t->voxels),
           bpv(t->ours_geometry, t->voxels), bpv(t->ours_colour, t->voxels),
           t->seconds > 0 ? (double)t->voxels / t->seconds / 1e6 : 0.0);
}

static void csv_escape(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static int write_csv(const char *path, const row *rows, int n)
{
    FILE *f = fopen(path, "w");
    int i;
    if (!f) return 0;
    fprintf(f, "scene,source,status,voxels,levels,svdag32_bytes,thesis_array_bytes,thesis_dac_bytes,"
               "thesis_dac_fixed4_bytes,ours_geometry_bytes,ours_colour_bytes,ours_colour_palette_bytes,"
               "ours_colour_header_bytes,ours_geometry_header_bytes,ours_colour_smallest_bytes,"
               "ours_geometry_smallest_bytes,"
               "ours_geometry_over_svdag32,ours_colour_over_thesis_array,ours_colour_over_thesis_dac,"
               "bpv_svdag32,bpv_thesis_array,bpv_thesis_dac,bpv_ours_geometry,bpv_ours_colour,read_s,"
               "build_colour_s,encode_colour_s,build_geometry_s,encode_geometry_s,svdag32_s,thesis_s,"
               "ours_colour_voxels_per_s,peak_rss_mib,dag_build_peak_mib,error\n");
    for (i = 0; i < n; i++) {
        const row *r = &rows[i];
        double t = r->build_colour_s + r->encode_colour_s;
        csv_escape(f, r->name);
        fprintf(f, ",%s,%s,%llu,%u,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,"
                   "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.0f,%.1f,%.1f,",
                r->corpus ? "corpus" : "generated", r->ok ? "ok" : r->skipped ? "skipped" : "failed",
                (unsigned long long)r->voxels, r->levels,
                (unsigned long long)r->svdag32, (unsigned long long)r->thesis_array,
                (unsigned long long)r->thesis_dac, (unsigned long long)r->thesis_dac4,
                (unsigned long long)r->ours_geometry, (unsigned long long)r->ours_colour,
                (unsigned long long)r->ours_colour_palette, (unsigned long long)r->ours_colour_overhead,
                (unsigned long long)r->ours_geometry_overhead, (unsigned long long)r->ours_colour_smallest,
                (unsigned long long)r->ours_geometry_smallest, ratio(r->ours_geometry, r->svdag32), ratio(r->ours_colour, r->thesis_array),
                ratio(r->ours_colour, r->thesis_dac), bpv(r->svdag32, r->voxels), bpv(r->thesis_array, r->voxels),
                bpv(r->thesis_dac, r->voxels), bpv(r->ours_geometry, r->voxels), bpv(r->ours_colour, r->voxels),
                r->read_s, r->build_colour_s, r->encode_colour_s, r->build_geometry_s, r->encode_geometry_s,
                r->svdag32_s, r->thesis_s, t > 0 ? (double)r->voxels / t : 0.0, r->peak_rss_mib, r->dag_peak_mib);
        csv_escape(f, r->error);
        fputc('\n', f);
    }
    return fclose(f) == 0;
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fputc('\\', f);
        if ((unsigned char)*s < 0x20) fprintf(f, "\\u%04x", (unsigned)(unsigned char)*s);
        else fputc(*s, f);
    }
    fputc('"', f);
}

static int write_json(const char *path, const row *rows, int n, const totals *t, const config *cf)
{
    FILE *f = fopen(path, "w");
    int i;
    if (!f) return 0;
    fprintf(f, "{\n  \"bench\": \"bench_size\",\n  \"version\": ");
    json_string(f, dacvox_version_string());
    fprintf(f, ",\n  \"quick\": %d,\n  \"brick_side\": %u,\n  \"scenes\": [\n", cf->quick, cf->brick);
    for (i = 0; i < n; i++) {
        const row *r = &rows[i];
        double s = r->build_colour_s + r->encode_colour_s;
        fprintf(f, "    {\"scene\": ");
        json_string(f, r->name);
        fprintf(f, ", \"source\": \"%s\", \"ok\": %s, \"skipped\": %s", r->corpus ? "corpus" : "generated",
                r->ok ? "true" : "false", r->skipped ? "true" : "false");
        if (!r->ok) {
            fprintf(f, ", \"error\": ");
            json_string(f, r->error);
        } else {
            fprintf(f, ", \"voxels\": %llu, \"levels\": %u, \"bytes\": {\"svdag32\": %llu, \"thesis_array\": %llu, "
                       "\"thesis_dac\": %llu, \"thesis_dac_fixed4\": %llu, \"ours_geometry\": %llu, "
                       "\"ours_colour\": %llu, \"ours_colour_palette\": %llu, \"ours_colour_header\": %llu, "
                       "\"ours_geometry_header\": %llu, \"ours_colour_smallest\": %llu, "
                       "\"ours_geometry_smallest\": %llu}, "
                       "\"ratios\": {\"ours_geometry_over_svdag32\": %.6f, \"ours_colour_over_thesis_array\": %.6f, "
                       "\"ours_colour_over_thesis_dac\": %.6f}, \"bits_per_voxel_ours_colour\": %.4f, "
                       "\"seconds\": {\"read\": %.6f, \"build_colour\": %.6f, \"encode_colour\": %.6f, "
                       "\"build_geometry\": %.6f, \"encode_geometry\": %.6f, \"svdag32\": %.6f, \"thesis\": %.6f}, "
                       "\"ours_colour_voxels_per_s\": %.0f, \"peak_rss_mib\": %.1f, \"dag_build_peak_mib\": %.1f",
                    (unsigned long long)r->voxels, r->levels, (unsigned long long)r->svdag32,
                    (unsigned long long)r->thesis_array, (unsigned long long)r->thesis_dac,
                    (unsigned long long)r->thesis_dac4, (unsigned long long)r->ours_geometry,
                    (unsigned long long)r->ours_colour, (unsigned long long)r->ours_colour_palette,
                    (unsigned long long)r->ours_colour_overhead, (unsigned long long)r->ours_geometry_overhead,
                    (unsigned long long)r->ours_colour_smallest, (unsigned long long)r->ours_geometry_smallest,
                    ratio(r->ours_geometry, r->svdag32), ratio(r->ours_colour, r->thesis_array),
                    ratio(r->ours_colour, r->thesis_dac), bpv(r->ours_colour, r->voxels), r->read_s,
                    r->build_colour_s, r->encode_colour_s, r->build_geometry_s, r->encode_geometry_s, r->svdag32_s,
                    r->thesis_s, s > 0 ? (double)r->voxels / s : 0.0, r->peak_rss_mib, r->dag_peak_mib);
        }
        fprintf(f, "}%s\n", i + 1 < n ? "," : "");
    }
    fprintf(f, "  ],\n  \"corpus_totals\": {\"files\": %d, \"skipped\": %d, \"failed\": %d, \"voxels\": %llu, \"bytes\": {\"svdag32\": %llu, "
               "\"thesis_array\": %llu, \"thesis_dac\": %llu, \"thesis_dac_fixed4\": %llu, \"ours_geometry\": %llu, "
               "\"ours_colour\": %llu, \"ours_colour_palette\": %llu, \"ours_colour_smallest\": %llu, "
               "\"ours_geometry_smallest\": %llu}, \"ratios\": {\"ours_geometry_over_svdag32\": %.6f, "
               "\"ours_colour_over_thesis_array\": %.6f, \"ours_colour_over_thesis_dac\": %.6f}}\n}\n",
            t->files, t->skipped, t->failed, (unsigned long long)t->voxels, (unsigned long long)t->svdag32,
            (unsigned long long)t->thesis_array, (unsigned long long)t->thesis_dac,
            (unsigned long long)t->thesis_dac4, (unsigned long long)t->ours_geometry,
            (unsigned long long)t->ours_colour, (unsigned long long)t->ours_colour_palette,
            (unsigned long long)t->ours_colour_smallest, (unsigned long long)t->ours_geometry_smallest,
            ratio(t->ours_geometry, t->svdag32),
            ratio(t->ours_colour, t->thesis_array), ratio(t->ours_colour, t->thesis_dac));
    return fclose(f) == 0;
}

/* ---- main ----------------------------------------------------------------------------------- */

static int usage(void)
{
    fprintf(stderr, "usage: bench_size [--quick] [--csv FILE] [--json FILE] [--corpus DIR] [--only TEXT] "
                    "[--brick SIDE] [--max-memory GIB] [--no-fork]\n");
    return 1;
}

int main(int argc, char **argv)
{
    static scene_spec specs[MAX_SCENES];
    static row rows[MAX_SCENES];
    config cf;
    totals tot;
    int i, n = 0, printed_header = 0, failed = 0;
    static const uint32_t sizes[] = {512, 1024, 2048};
    static const dacvox_generator_kind balls[] = {DACVOX_GEN_TERRAIN, DACVOX_GEN_SPHERE, DACVOX_GEN_SHELL};
    unsigned k, j;

    memset(&cf, 0, sizeof cf);
    cf.fork_each = 1;
    cf.csv = "bench_size.csv";
    cf.json = "bench_size.json";
    cf.corpus = DACVOX_CORPUS_DIR;
    cf.brick = 64;
    cf.max_memory = (uint64_t)16 << 30;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--quick")) cf.quick = 1;
        else if (!strcmp(a, "--no-fork")) cf.fork_each = 0;
        else if (!strcmp(a, "--csv") && more) cf.csv = argv[++i];
        else if (!strcmp(a, "--json") && more) cf.json = argv[++i];
        else if (!strcmp(a, "--corpus") && more) cf.corpus = argv[++i];
        else if (!strcmp(a, "--only") && more) cf.only = argv[++i];
        else if (!strcmp(a, "--brick") && more) cf.brick = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(a, "--max-memory") && more) cf.max_memory = (uint64_t)strtoull(argv[++i], NULL, 10) << 30;
        else return usage();
    }
    if (cf.brick < 4 || cf.brick > DACVOX_BUILD_MAX_BRICK_SIDE || (cf.brick & (cf.brick - 1)) || cf.max_memory == 0)
        return usage();

    n = add_corpus(specs, n, &cf);
    for (k = 5; k <= 7; k++) n = add_generated(specs, n, &cf, DACVOX_GEN_MENGER, k, k == 5);
    for (j = 0; j < 3; j++)
        for (k = 0; k < 3; k++) n = add_generated(specs, n, &cf, balls[j], sizes[k], k == 0);

    printf("bench_size: %d scenes%s, brick side %u; ours = the whole blob (colour: palette included)\n", n,
           cf.quick ? " (quick)" : "", cf.brick);
    memset(&tot, 0, sizeof tot);
    for (i = 0; i < n; i++) {
        if (!printed_header) {
            print_header();
            printed_header = 1;
        }
        measure(&specs[i], &cf, &rows[i]);
        print_row(&rows[i]);
        if (rows[i].corpus) add_total(&tot, &rows[i]);
        if (!rows[i].ok && !rows[i].skipped) failed++;
    }
    if (tot.files || tot.failed) print_totals(&tot);
    if (!write_csv(cf.csv, rows, n) || !write_json(cf.json, rows, n, &tot, &cf)) {
        fprintf(stderr, "bench_size: cannot write %s or %s\n", cf.csv, cf.json);
        return 1;
    }
    printf("wrote %s and %s\n", cf.csv, cf.json);
    return failed ? 1 : 0;
}
