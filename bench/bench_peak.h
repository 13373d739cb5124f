#ifndef BENCH_PEAK_H
#define BENCH_PEAK_H

/* operations per ns, per element: fused multiply-adds, divisions, square roots */
struct bench_peak {
    double fma_per_ns, div_per_ns, sqrt_per_ns;
};
struct bench_peak bench_peak_measure(void);

#endif
