/* shared by the benchmarks: a monotonic clock and the core clock rate */
#ifndef BENCH_UTIL_H
#define BENCH_UTIL_H

#include <time.h>

static inline double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* the core clock from a chain of dependent register-to-register adds (one per cycle), the best
 * of three, GHz. An add of an immediate would not do: recent Intel cores fold chains of those
 * in the renamer and run them faster than one per cycle */
static inline double bench_clock_ghz(void)
{
    double best = 0.0;
    for (int rep = 0; rep < 3; rep++) {
        long n = 200000000, x = 0, one = 1;
        double t0 = bench_now();
#if defined(__x86_64__)
        __asm__ volatile("1: add %2, %0\n add %2, %0\n add %2, %0\n add %2, %0\n sub $4, %1\n"
                         " jnz 1b"
                         : "+r"(x), "+r"(n)
                         : "r"(one));
#else
        for (long i = 0; i < n; i++) __asm__ volatile("" : "+r"(x) : "r"(i));
#endif
        double ghz = 2e8 / (bench_now() - t0) * 1e-9;
        if (ghz > best) best = ghz;
    }
    return best;
}

#endif
