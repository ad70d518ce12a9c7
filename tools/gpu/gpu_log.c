#include "gpu_log.h"

#include <string.h>

void dv_gpu_error_line(const char *log, char *line, size_t size)
{
    const char *at = log, *p = log;
    size_t n = 0;
    if (!size) return;
    while (*p) {
        size_t len = strcspn(p, "\n");
        const char *e = strstr(p, "error");
        if (e && e < p + len) {
            at = p;
            break;
        }
        p += len + (p[len] == '\n');
    }
    while (at[n] && at[n] != '\n' && n + 1 < size) {
        line[n] = at[n];
        n++;
    }
    line[n] = '\0';
}
