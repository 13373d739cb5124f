/* the memo's Figure-18 run: 100 s, RK4 at 5 ms, memo grid N = 25 (1961 elements), in process,
 * with the single-bounce check at every output and no files; best and median of repeats.
 * usage: bench_fig18 [repeats=5] */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "beamrider.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 5;
    if (reps < 1 || reps > 100) reps = 5;
    struct br_params p;
    struct br_error err;
    br_params_case("fig18", &p, &err);
    double times[100];
    long steps = 0;
    for (int r = 0; r < reps; r++) {
        double t0 = now();
        struct br_model *m;
        if (br_model_create(&p, &m, &err)) return fprintf(stderr, "%s\n", err.message), 1;
        struct br_state s;
        br_state_from_initial(m, &p.initial, &s);
        struct br_sim_report rep;
        br_simulate(m, &br_rk4, &s, NULL, &rep, &err);
        steps = rep.steps;
        br_model_free(m);
        times[r] = now() - t0;
    }
    qsort(times, (size_t)reps, sizeof times[0], cmp);
    printf("figure-18 run (memo numerics, %ld RK4 steps, %ld force evaluations of 1961 elements): "
           "best %.3f s, median %.3f s over %d runs\n",
           steps, 4 * steps, times[0], times[reps / 2], reps);
    return 0;
}
