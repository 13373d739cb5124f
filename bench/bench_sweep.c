/* a 101-point span sweep of P* on the memo grid (trim, Jacobian, eigenvalues at each point),
 * on 1 thread and on 2; best of five. usage: bench_sweep [points=101] */
#include <stdio.h>
#include <stdlib.h>

#include "beamrider.h"
#include "bench_util.h"

static double best_of(int threads, const struct br_params *p, struct br_sweep_axis *ax,
                      struct br_sweep_point *pts)
{
    br_set_threads(threads);
    double best = 1e30;
    struct br_error err;
    for (int r = 0; r < 5; r++) {
        double t0 = bench_now();
        br_sweep_run(p, ax, 1, BR_JACOBIAN_TANGENT, pts, NULL, &err);
        double dt = bench_now() - t0;
        if (dt < best) best = dt;
    }
    return best;
}

int main(int argc, char **argv)
{
    int n = (int)bench_arg(argc, argv, 1, 101, "[points=101]");
    if (n < 2) n = 101;
    struct br_params p = br_params_default();
    br_params_use_memo_numerics(&p);
    struct br_sweep_axis ax = {"span", 0.20, 0.30, 0.10 / (n - 1)};
    struct br_sweep_point *pts = calloc((size_t)n + 1, sizeof *pts);
    double t1 = best_of(1, &p, &ax, pts), t2 = best_of(2, &p, &ax, pts);
    printf("span sweep, %d points (memo grid, 1961 elements): 1 thread %.4f s (%.3f ms/point), "
           "2 threads %.4f s; speed-up %.2f, parallel efficiency %.0f %%\n",
           br_sweep_axis_count(&ax), t1, 1e3 * t1 / n, t2, t1 / t2, 50.0 * t1 / t2);
    free(pts);
    return 0;
}
