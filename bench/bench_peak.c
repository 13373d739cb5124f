/* the machine's measured throughput for the code the kernels compile to: loops built with the
 * kernels' flags (vectorised by OpenMP SIMD at the width the compiler chooses), each element
 * carrying eight independent chains so that latency never binds. Operations per ns, counted
 * per element (one FMA of one element is one operation). */
#include <math.h>

#include "bench_peak.h"
#include "bench_util.h"

enum { LEN = 256, ROUNDS = 16 };

extern double peak_in[], peak_out[];
double peak_in[LEN] __attribute__((aligned(64)));
double peak_out[LEN] __attribute__((aligned(64)));

/* each element: 8 chains x ROUNDS operations of one kind */
#define CHAINS(op)                                                                              \
    _Pragma("omp simd aligned(peak_in, peak_out : 64)") for (int i = 0; i < LEN; i++)           \
    {                                                                                           \
        double y0 = peak_in[i], y1 = y0 + 0.1, y2 = y0 + 0.2, y3 = y0 + 0.3, y4 = y0 + 0.4,     \
               y5 = y0 + 0.5, y6 = y0 + 0.6, y7 = y0 + 0.7;                                     \
        for (int k = 0; k < ROUNDS; k++) {                                                      \
            y0 = op(y0); y1 = op(y1); y2 = op(y2); y3 = op(y3);                                 \
            y4 = op(y4); y5 = op(y5); y6 = op(y6); y7 = op(y7);                                 \
        }                                                                                       \
        peak_out[i] = ((y0 + y1) + (y2 + y3)) + ((y4 + y5) + (y6 + y7));                       \
    }

#define FMA_OP(y) ((y) * 0.999999 + 1e-7)
#define DIV_OP(y) (1.0 / (y))
#define SQRT_OP(y) sqrt(y)

__attribute__((noinline)) static void fma_loop(void) { CHAINS(FMA_OP) }
__attribute__((noinline)) static void div_loop(void) { CHAINS(DIV_OP) }
__attribute__((noinline)) static void sqrt_loop(void) { CHAINS(SQRT_OP) }

static double rate(void (*loop)(void), int calls)
{
    double best = 1e30;
    for (int rep = 0; rep < 5; rep++) {
        for (int i = 0; i < LEN; i++) peak_in[i] = 1.0 + 1e-3 * i;
        double t0 = bench_now();
        for (int c = 0; c < calls; c++) {
            loop();
            __asm__ volatile("" ::: "memory");
        }
        double dt = bench_now() - t0;
        if (dt < best) best = dt;
    }
    return (double)calls * LEN * 8 * ROUNDS / (best * 1e9);
}

struct bench_peak bench_peak_measure(void)
{
    struct bench_peak p;
    p.fma_per_ns = rate(fma_loop, 4000);
    p.div_per_ns = rate(div_loop, 400);
    p.sqrt_per_ns = rate(sqrt_loop, 400);
    return p;
}
