/* Driver info logs, for tools/gpu's one-line error messages. */
#ifndef DACVOX_GPU_LOG_H
#define DACVOX_GPU_LOG_H

#include <stddef.h>

/* The line of log for a one-line message into line[0..size) (NUL-terminated, cut to fit): the
 * first line that names an error (NVIDIA's logs start with a "Compute info" title line), else
 * the first. */
void dv_gpu_error_line(const char *log, char *line, size_t size);

#endif
