/* shared by the benchmarks: a monotonic clock and the core clock rate */
#ifndef BENCH_UTIL_H
#define BENCH_UTIL_H

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* argument i of a benchmark's command line as a positive number (the fallback when it is not
 * given); anything else, --help too, prints the usage and ends the program (status 2 for a bad
 * argument, 0 for --help) */
static inline double bench_arg(int argc, char **argv, int i, double fallback, const char *usage)
{
    for (int k = 1; k < argc; k++)
        if (!strcmp(argv[k], "--help") || !strcmp(argv[k], "-h")) {
            printf("usage: %s %s\n", argv[0], usage);
            exit(0);
        }
    if (argc <= i) return fallback;
    char *end;
    errno = 0;
    const double v = strtod(argv[i], &end);
    if (end == argv[i] || *end || errno || !(v > 0) || v > 1e12) {
        fprintf(stderr, "%s: argument %d '%s' is not a positive number\nusage: %s %s\n", argv[0],
                i, argv[i], argv[0], usage);
        exit(2);
    }
    return v;
}

static inline double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* the core clock from a chain of dependent 64-bit multiplies (3 cycles each on x86-64 cores
 * since Nehalem and Zen), the best of nine, GHz. A chain of adds would not do: recent Intel
 * cores fold chains of immediate adds in the renamer, and their register adds measured
 * unsteadily (2.7 to 3.4 GHz on one machine where the multiplies gave 3.1 to 3.4) */
static inline double bench_clock_ghz(void)
{
    double best = 0.0;
    for (int rep = 0; rep < 9; rep++) {
        long n = 20000000, x = 1, one = 1;
        double t0 = bench_now();
#if defined(__x86_64__)
        __asm__ volatile("1: imul %2, %0\n imul %2, %0\n imul %2, %0\n imul %2, %0\n"
                         " sub $4, %1\n jnz 1b"
                         : "+r"(x), "+r"(n)
                         : "r"(one));
        double ghz = 3.0 * 2e7 / (bench_now() - t0) * 1e-9;
#else
        for (long i = 0; i < n; i++) __asm__ volatile("" : "+r"(x) : "r"(i));
        double ghz = 2e7 / (bench_now() - t0) * 1e-9;
#endif
        if (ghz > best) best = ghz;
    }
    return best;
}

#endif
