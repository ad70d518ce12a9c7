/* libFuzzer target for the command-line tool: the input picks a command and its options and
 * supplies the bytes of the one input file, so argument parsing and every command's handling of
 * a hostile file run as `dacvox` runs them. Only commands that touch the target's own files
 * run: info, dump, validate and convert read a fixed input path, convert and generate write a
 * fixed output path, all in a private temporary directory; generated scenes are kept small.
 * Output and messages go to /dev/null.
 *
 * The option value also goes through --define's parser (cli_gpu_add_define) until its buffer
 * is full.
 *
 * Input: byte 0 the command, byte 1 option bits, byte 2 a generator parameter, byte 3 the
 * length (0..15) of an option value taken from the next bytes; the rest is the input file. */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#  define _POSIX_C_SOURCE 200809L
#endif
#include "cli.h"
#include "cli_render.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char dir[256], in_path[300], out_path[300], vox_path[300];
static FILE *sink;

static void cleanup(void)
{
    remove(in_path);
    remove(out_path);
    remove(vox_path);
    remove(dir);
}

static int setup(void)
{
    const char *tmp = getenv("TMPDIR");
    if (sink) return 1;
    snprintf(dir, sizeof dir, "%s/dacvox-fuzz-cli-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) return 0;
    snprintf(in_path, sizeof in_path, "%s/in", dir);
    snprintf(out_path, sizeof out_path, "%s/out.dacvox", dir);
    snprintf(vox_path, sizeof vox_path, "%s/out.vox", dir);
    sink = fopen("/dev/null", "w");
    if (!sink) return 0;
    atexit(cleanup);
    return 1;
}

static const char *const kinds[] = {"menger", "terrain", "sphere", "shell", "color"};
/* options that take a value: the value comes from the input, never a path */
static const char *const valued[] = {"--frame", "--read-cost", "--leaf", "--size", "--level", "--seed"};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[16];
    char value[16], spec[64], num[16];
    int argc = 0;
    size_t vlen, i;
    uint8_t cmd, bits, param;
    FILE *f;
    if (size < 4 || !setup()) return 0;
    cmd = data[0];
    bits = data[1];
    param = data[2];
    vlen = data[3] % 16u;
    data += 4;
    size -= 4;
    if (vlen > size) vlen = size;
    for (i = 0; i < vlen; i++) value[i] = data[i] ? (char)data[i] : '0';
    value[vlen] = '\0';
    data += vlen;
    size -= vlen;
    {
        /* --define's spec parser on the value: accepted or not, the lines stay in their buffer */
        char defines[CLI_GPU_DEFINES_SIZE];
        int n = 0;
        defines[0] = '\0';
        while (n < 200 && cli_gpu_add_define(defines, value)) n++;
        if (strlen(defines) >= sizeof defines) abort();
    }

    f = fopen(in_path, "wb");
    if (!f) return 0;
    if (size && fwrite(data, 1, size, f) != size) {
        fclose(f);
        return 0;
    }
    fclose(f);

    argv[argc++] = (char *)"dacvox";
    switch (cmd % 7) {
    case 0: argv[argc++] = (char *)"info"; argv[argc++] = in_path; break;
    case 1: argv[argc++] = (char *)"info"; argv[argc++] = (char *)"--json"; argv[argc++] = in_path; break;
    case 2: argv[argc++] = (char *)"dump"; argv[argc++] = in_path; break;
    case 3: argv[argc++] = (char *)"validate"; argv[argc++] = in_path; break;
    case 4: argv[argc++] = (char *)"convert"; argv[argc++] = in_path; argv[argc++] = out_path; break;
    case 5: {
        /* menger levels 0..4, other sides 1..48: a generated scene stays small */
        unsigned k = (cmd / 7u) % 5u;
        unsigned n = k == 0 ? param % 5u : 1u + param % 48u;
        snprintf(spec, sizeof spec, "gen:%s:%u:%u", kinds[k], n, (unsigned)(bits >> 4));
        argv[argc++] = (char *)"convert";
        argv[argc++] = spec;
        argv[argc++] = out_path;
        break;
    }
    default: {
        unsigned k = (cmd / 7u) % 5u;
        argv[argc++] = (char *)"generate";
        argv[argc++] = (char *)kinds[k];
        snprintf(num, sizeof num, "%u", k == 0 ? param % 4u : 1u + param % 32u);
        argv[argc++] = k == 0 ? (char *)"--level" : (char *)"--size";
        argv[argc++] = num;
        argv[argc++] = (char *)"-o";
        argv[argc++] = vox_path;
        break;
    }
    }
    if (bits & 1) argv[argc++] = (char *)"--include-hidden";
    if (bits & 2) argv[argc++] = (char *)"--geometry-only";
    if (bits & 4) {
        argv[argc++] = (char *)"--leaf";
        argv[argc++] = (char *)"4";
    }
    if (bits & 8) {
        /* a valued option with a value from the input; scene sizes stay small (--size at most
         * two characters, --level one of at most '4'), as the generator's work is trusted */
        unsigned opt = (bits >> 4) % 6u;
        if (opt == 3 && vlen > 2) value[2] = '\0';
        if (opt == 4 && vlen > 1) value[1] = '\0';
        if (opt == 4 && value[0] > '4' && value[0] <= '9') value[0] = '4';
        argv[argc++] = (char *)valued[opt];
        argv[argc++] = value;
    } else if (vlen >= 2 && value[0] == '-') {
        /* a free option word from the input (always starting with '-', so never a path) */
        argv[argc++] = value;
    }
    argv[argc] = NULL;
    dacvox_cli_run(argc, argv, sink, sink);
    return 0;
}
