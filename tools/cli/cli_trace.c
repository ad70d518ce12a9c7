/* trace: one ray per stdin line "ox oy oz dx dy dz" (world cells) -> "1 t x y z c nx ny nz" or "0". */
#include "cli_render.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CLI_TRACE_LINE_MAX 1024

/* Six finite numbers in float range and nothing else; 1 on success. */
static int parse_ray(const char *line, float o[3], float d[3])
{
    const char *p = line;
    int i;
    for (i = 0; i < 6; i++) {
        char *end;
        double v;
        errno = 0;
        v = strtod(p, &end);
        if (end == p || errno || !isfinite(v) || fabs(v) > 3.0e38) return 0;
        if (*end && !strchr(" \t\r\n", *end)) return 0;
        if (i < 3) o[i] = (float)v;
        else d[i - 3] = (float)v;
        p = end;
    }
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') p++;
    return *p == '\0';
}

int cli_cmd_trace(cli_ctx *ctx, int argc, char **argv)
{
    cli_scene_request req;
    cli_structure which = CLI_OURS;
    const char *path = NULL;
    cli_scene scene;
    dacvox_tracer tracer;
    char line[CLI_TRACE_LINE_MAX];
    unsigned long long lineno = 0;
    int i, rc = 0;
    memset(&req, 0, sizeof req);
    for (i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (!strcmp(s, "--baseline")) {
            if (i + 1 >= argc || !cli_parse_baseline(argv[i + 1], &which, &req))
                return cli_fail(ctx, "trace: --baseline takes 'svdag32' or 'thesis'");
            i++;
        } else if (!strcmp(s, "--geometry-only")) req.geometry_only = 1;
        else if (!strcmp(s, "--include-hidden")) req.include_hidden = 1;
        else if (s[0] == '-' && s[1]) return cli_fail(ctx, "trace: unknown option '%s'", s);
        else if (path) return cli_fail(ctx, "trace: more than one input file");
        else path = s;
    }
    if (!path) return cli_fail(ctx, "trace: missing input file (usage: dacvox trace FILE < rays)");
    if (cli_scene_load(ctx, path, &req, &scene)) return 1;
    if (cli_scene_tracer(ctx, &scene, which, &tracer)) {
        cli_scene_free(&scene);
        return 1;
    }
    while (fgets(line, sizeof line, stdin)) {
        dacvox_ray ray;
        dacvox_hit hit;
        lineno++;
        if (!strchr(line, '\n') && !feof(stdin)) {
            rc = cli_fail(ctx, "trace: line %llu: longer than %d characters", lineno, CLI_TRACE_LINE_MAX - 2);
            break;
        }
        if (!parse_ray(line, ray.origin, ray.dir)) {
            rc = cli_fail(ctx, "trace: line %llu: expected six numbers 'ox oy oz dx dy dz'", lineno);
            break;
        }
        if (ray.dir[0] == 0.0f && ray.dir[1] == 0.0f && ray.dir[2] == 0.0f) {
            rc = cli_fail(ctx, "trace: line %llu: the direction is zero", lineno);
            break;
        }
        ray.t_max = INFINITY;
        tracer.first_hits(tracer.scene, &ray, 1, &hit);
        if (hit.hit)
            fprintf(ctx->out, "1 %.9g %d %d %d %u %d %d %d\n", (double)hit.t, hit.cell[0], hit.cell[1], hit.cell[2],
                    hit.color, hit.normal[0], hit.normal[1], hit.normal[2]);
        else
            fputs("0\n", ctx->out);
    }
    if (!rc && ferror(stdin)) rc = cli_fail(ctx, "trace: error reading standard input");
    cli_scene_free(&scene);
    return rc;
}
