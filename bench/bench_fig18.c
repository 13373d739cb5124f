/* the memo's Figure-18 run, 100 s, in process with no files: in the memo's numerics (memo grid
 * N = 25, 1961 elements, RK4 at 5 ms) and in beamrider's defaults (polar Gauss 8 x 32, the
 * adaptive 8(7) pair); best and median of repeats, and their ratio.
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

/* best and median wall time of `reps` runs; steps taken */
static void run(const struct br_params *p, int reps, double *best, double *median, long *steps)
{
    double times[100];
    struct br_error err;
    for (int r = 0; r < reps; r++) {
        double t0 = now();
        struct br_model *m;
        if (br_model_create(p, &m, &err)) {
            fprintf(stderr, "%s\n", err.message);
            exit(1);
        }
        struct br_state s;
        br_state_from_initial(m, &p->initial, &s);
        struct br_sim_report rep;
        br_simulate(m, &s, NULL, &rep, &err);
        *steps = rep.steps;
        br_model_free(m);
        times[r] = now() - t0;
    }
    qsort(times, (size_t)reps, sizeof times[0], cmp);
    *best = times[0];
    *median = times[reps / 2];
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 5;
    if (reps < 1 || reps > 100) reps = 5;
    struct br_params memo, dflt;
    br_params_case("fig18", &dflt, NULL);
    memo = dflt;
    br_params_use_memo_numerics(&memo);
    double mb, mm, db, dm;
    long ms, ds;
    run(&memo, reps, &mb, &mm, &ms);
    run(&dflt, reps * 4, &db, &dm, &ds);
    printf("figure-18 run, memo numerics (1961 elements, RK4 5 ms, %ld steps): best %.4f s, "
           "median %.4f s\n", ms, mb, mm);
    printf("figure-18 run, default numerics (256 elements, rk8pd, %ld steps): best %.4f s, "
           "median %.4f s; %.1f x faster than the memo numerics\n", ds, db, dm, mb / db);
    return 0;
}
