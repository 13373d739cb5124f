/* the memo's Figure-18 run, 100 s, in process with no files: in the memo's numerics (memo grid
 * N = 25, 1961 elements, RK4 at 5 ms) and in beamrider's defaults (polar Gauss 8 x 32, the
 * adaptive 8(7) pair); best and median of repeats, and their ratio. Then the default run with
 * its 1001 output rows written (pos_data, vel_data, simulation.csv into a temporary
 * directory): what a row costs against the computation between two rows. Last, both runs with
 * bounces = 2 against the single bounce.
 * usage: bench_fig18 [repeats=5] */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "beamrider.h"
#include "bench_util.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* best and median wall time of `reps` runs; steps taken; rows written into `dir` if not NULL */
static void run(const struct br_params *p, int reps, const char *dir, double *best,
                double *median, long *steps)
{
    double times[100];
    struct br_error err;
    for (int r = 0; r < reps; r++) {
        double t0 = bench_now();
        struct br_model *m;
        if (br_model_create(p, &m, &err)) {
            fprintf(stderr, "%s\n", err.message);
            exit(1);
        }
        struct br_state s;
        br_state_from_initial(m, &p->initial, &s);
        struct br_sim_report rep;
        struct br_sim_writer *w = NULL;
        if (dir && br_sim_writer_open(dir, &w, &err)) {
            fprintf(stderr, "%s\n", err.message);
            exit(1);
        }
        struct br_sim_observer obs = {w, br_sim_writer_sample, {0}};
        br_simulate(m, &s, dir ? &obs : NULL, &rep, &err);
        if (w && br_sim_writer_commit(w, &err)) fprintf(stderr, "%s\n", err.message);
        br_sim_writer_free(w);
        *steps = rep.steps;
        br_model_free(m);
        times[r] = bench_now() - t0;
    }
    qsort(times, (size_t)reps, sizeof times[0], cmp);
    *best = times[0];
    *median = times[reps / 2];
}

int main(int argc, char **argv)
{
    int reps = (int)bench_arg(argc, argv, 1, 5, "[repeats=5]");
    if (reps < 1 || reps > 100) reps = 5;
    struct br_params memo, dflt;
    br_params_case("fig18", &dflt, NULL);
    memo = dflt;
    br_params_use_memo_numerics(&memo);
    double mb, mm, db, dm;
    long ms, ds;
    run(&memo, reps, NULL, &mb, &mm, &ms);
    run(&dflt, reps * 4, NULL, &db, &dm, &ds);
    char dir[] = "/tmp/bench_fig18_XXXXXX";
    if (!mkdtemp(dir)) return 1;
    double wb, wm;
    long ws;
    run(&dflt, reps * 4, dir, &wb, &wm, &ws);
    const char *files[] = {"pos_data", "vel_data", "simulation.csv"};
    for (int i = 0; i < 3; i++) {
        char path[64];
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        unlink(path);
    }
    rmdir(dir);
    printf("figure-18 run, memo numerics (1961 elements, RK4 5 ms, %ld steps): best %.4f s, "
           "median %.4f s\n", ms, mb, mm);
    printf("figure-18 run, default numerics (256 elements, rk8pd, %ld steps): best %.4f s, "
           "median %.4f s; %.1f x faster than the memo numerics\n", ds, db, dm, mb / db);
    const int rows = (int)(dflt.final_time / dflt.output_dt) + 1;
    printf("figure-18 run, default numerics with its %d rows written: best %.4f s; a row costs "
           "%.1f us, %.2f x the %.1f us of computation between two rows\n",
           rows, wb, 1e6 * (wb - db) / rows, (wb - db) / db, 1e6 * db / rows);

    /* the same runs with bounces = 2 (the striking region traced), against bounces = 1 */
    struct br_params memo2 = memo, dflt2 = dflt;
    memo2.bounces = dflt2.bounces = 2;
    double m2b, m2m, d2b, d2m;
    long m2s, d2s;
    run(&memo2, reps, NULL, &m2b, &m2m, &m2s);
    run(&dflt2, reps * 4, NULL, &d2b, &d2m, &d2s);
    printf("figure-18 run with bounces = 2, memo numerics (%ld steps): best %.4f s, %.2f x the "
           "single-bounce run\n", m2s, m2b, m2b / mb);
    printf("figure-18 run with bounces = 2, default numerics (%ld steps): best %.4f s, %.2f x "
           "the single-bounce run\n", d2s, d2b, d2b / db);
    return 0;
}
