/* tools/gpu's one-line build error (dv_gpu_error_line): the driver log's first line that names
 * an error - past NVIDIA's "Compute info" title - else its first line, cut to the buffer. No GL
 * context needed. */
#include "harness.h"

#ifdef DACVOX_NO_GPU
int main(void) { return tu_skip("test_gpu_log", "built without tools/gpu (no EGL or OSMesa found)"); }
#else
#include "gpu_log.h"

#include <string.h>

static void check_line(const char *log, size_t size, const char *want)
{
    char line[256];
    memset(line, 'x', sizeof line);
    dv_gpu_error_line(log, line, size);
    CHECK_MSG(!strcmp(line, want), "log '%s' (size %zu): '%s', want '%s'", log, size, line, want);
}

int main(void)
{
    /* NVIDIA: a title, a rule, then the errors */
    check_line("Compute info\n------------\n0(960) : error C1068: array index out of bounds\n"
               "0(595) : error C1068: array index out of bounds\n",
               256, "0(960) : error C1068: array index out of bounds");
    /* Mesa: the error on the first line */
    check_line("0:12(3): error: `x' undeclared\n0:13(1): error: more\n", 256, "0:12(3): error: `x' undeclared");
    /* no line names an error: the first; a lone line without a newline */
    check_line("warning: something\nnote: else\n", 256, "warning: something");
    check_line("link failed", 256, "link failed");
    check_line("", 256, "");
    check_line("\n\nthe error is here", 256, "the error is here");
    /* cut to the buffer, still terminated */
    check_line("Compute info\n0(1) : error C0000: long", 8, "0(1) : ");
    check_line("abc", 1, "");
    return tu_finish("test_gpu_log");
}
#endif
