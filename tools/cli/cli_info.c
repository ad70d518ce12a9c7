/* info and dump: pick the handler by the file's content (magic), not its name. */
#include "cli_internal.h"

#include <stdio.h>
#include <string.h>

int cli_cmd_info(cli_ctx *ctx, int argc, char **argv) { return cli_vox_info(ctx, argc, argv); }

int cli_cmd_dump(cli_ctx *ctx, int argc, char **argv) { return cli_vox_dump(ctx, argc, argv); }
