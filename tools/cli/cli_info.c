/* info and dump: pick the handler by the file's content (its signature), not its name. */
#include "cli_internal.h"

#include <stdio.h>
#include <string.h>

/* The input file among the arguments: the first one that is neither an option nor the value of
 * --frame (the only option with a value). */
static const char *input_of(int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frame")) i++;
        else if (argv[i][0] != '-' || !argv[i][1]) return argv[i];
    }
    return NULL;
}

/* 1 when the file starts with the .dacvox signature; anything else (a .vox, an unreadable
 * file) goes to the .vox handler, which reports what is wrong with it. */
static int is_blob(const char *path)
{
    static const unsigned char signature[8] = {0x89, 'D', 'V', 'X', 0x0D, 0x0A, 0x1A, 0x0A};
    unsigned char head[8];
    FILE *f;
    size_t got;
    if (!path || !(f = fopen(path, "rb"))) return 0;
    got = fread(head, 1, sizeof head, f);
    fclose(f);
    return got == sizeof head && memcmp(head, signature, sizeof head) == 0;
}

int cli_cmd_info(cli_ctx *ctx, int argc, char **argv)
{
    if (is_blob(input_of(argc, argv))) return cli_blob_info(ctx, argc, argv);
    return cli_vox_info(ctx, argc, argv);
}

int cli_cmd_dump(cli_ctx *ctx, int argc, char **argv)
{
    if (is_blob(input_of(argc, argv))) return cli_blob_dump(ctx, argc, argv);
    return cli_vox_dump(ctx, argc, argv);
}
