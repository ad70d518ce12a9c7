/* Clocks and peak memory for the benchmarks (POSIX; Linux reports ru_maxrss in KiB).
 * Include after defining _XOPEN_SOURCE or _POSIX_C_SOURCE. */
#ifndef DACVOX_BENCH_CLOCK_H
#define DACVOX_BENCH_CLOCK_H

#include <sys/resource.h>
#include <time.h>

/* Wall-clock seconds (monotonic). */
static inline double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* CPU seconds of this process. */
static inline double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Peak resident set size of this process, MiB. */
static inline double peak_rss_mib(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (double)u.ru_maxrss / 1024.0;
}

#endif
