/* the kernels' elementary functions against the C library's: fm_exp and fm_log (fastmath.h,
 * hand-written) beside the C library's vector exp and log (libmvec), and fm_acos (the C
 * library's vector acos where the build has it) beside the scalar acos; ns per element in
 * loops built with the kernels' flags, and the worst error in ulp against the long double
 * functions. Why fastmath.h keeps its exp and log and takes acos from the library.
 * usage: bench_fastmath [repeats=40] */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "core/fastmath.h"

#ifdef BR_VECTOR_ACOS
/* the C library's vector exp and log (glibc declares them so only under fast-math) */
#pragma omp declare simd notinbranch
__attribute__((const, nothrow)) double lib_exp(double x) __asm__("exp");
#pragma omp declare simd notinbranch
__attribute__((const, nothrow)) double lib_log(double x) __asm__("log");
#define LIB "C library vector"
#else
static inline double lib_exp(double x) { return exp(x); }
static inline double lib_log(double x) { return log(x); }
#define LIB "C library scalar"
#endif

enum { N = 4096 };
static double in_exp[N], in_log[N], in_acos[N], out[N];

/* the arguments the kernels pass: exp of n/2 log cos^2 theta (here to -40), log of cos^2
 * theta in (0, 1], acos of cos theta in [0, 1] */
static void fill(void)
{
    uint64_t r = 88172645463325252ULL;
    for (int i = 0; i < N; i++) {
        r ^= r << 13, r ^= r >> 7, r ^= r << 17;
        double u = (double)(r >> 11) * 0x1p-53;
        in_exp[i] = -40.0 * u;
        in_log[i] = u + 0x1p-60;
        in_acos[i] = u;
    }
}

#define LOOP(name, fn, in)                                                                       \
    __attribute__((noinline)) static void name(void)                                            \
    {                                                                                            \
        _Pragma("omp simd") for (int i = 0; i < N; i++) out[i] = fn(in[i]);                      \
    }
LOOP(loop_fm_exp, fm_exp, in_exp)
LOOP(loop_lib_exp, lib_exp, in_exp)
LOOP(loop_fm_log, fm_log, in_log)
LOOP(loop_lib_log, lib_log, in_log)
__attribute__((noinline)) static void loop_fm_acos(void)
{
    FM_ACOS_LOOP
    for (int i = 0; i < N; i++) out[i] = fm_acos(in_acos[i]);
}

/* the scalar acos, a call per element as the point kernels made before */
__attribute__((noinline)) static void loop_acos(void)
{
    for (int i = 0; i < N; i++) out[i] = acos(in_acos[i]);
}

static double time_loop(void (*loop)(void), int repeats)
{
    double best = 1e30;
    for (int r = 0; r < repeats; r++) {
        double t0 = bench_now();
        for (int k = 0; k < 50; k++) loop();
        double dt = bench_now() - t0;
        if (dt < best) best = dt;
    }
    return best * 1e9 / (50.0 * N);
}

static double worst_ulp(void (*loop)(void), const double *in, long double (*ref)(long double))
{
    loop();
    double worst = 0;
    for (int i = 0; i < N; i++) {
        long double exact = ref((long double)in[i]);
        double rd = (double)exact, ulp = nextafter(fabs(rd), INFINITY) - fabs(rd);
        double e = (double)(fabsl((long double)out[i] - exact) / ulp);
        if (e > worst) worst = e;
    }
    return worst;
}

int main(int argc, char **argv)
{
    int repeats = (int)bench_arg(argc, argv, 1, 40, "[repeats=40]");
    if (repeats < 1) repeats = 40;
    fill();
    struct {
        const char *what;
        void (*loop)(void);
        const double *in;
        long double (*ref)(long double);
    } rows[] = {
        {"fm_exp (fastmath.h)", loop_fm_exp, in_exp, expl},
        {"exp, " LIB, loop_lib_exp, in_exp, expl},
        {"fm_log (fastmath.h)", loop_fm_log, in_log, logl},
        {"log, " LIB, loop_lib_log, in_log, logl},
        {"fm_acos (" LIB ")", loop_fm_acos, in_acos, acosl},
        {"acos, C library scalar", loop_acos, in_acos, acosl},
    };
#ifdef BR_VECTOR_ACOS
    printf("the C library's vector functions: in use (libmvec)\n");
#else
    printf("the C library's vector functions: not in this build; its scalar ones in their place\n");
#endif
    for (unsigned k = 0; k < sizeof rows / sizeof rows[0]; k++)
        printf("  %-28s %7.3f ns/element  worst %.2f ulp\n", rows[k].what,
               time_loop(rows[k].loop, repeats), worst_ulp(rows[k].loop, rows[k].in, rows[k].ref));
    return 0;
}
