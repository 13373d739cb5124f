/* the Figure-18 run, 100 s in beamrider's default numerics, with its 1001 rows kept in memory
 * (br_sim_record): the same work as beamrider.simulate from Python, for bench_python.py.
 * Prints the best and median wall time of `repeats` runs, model built each time.
 * usage: bench_record [repeats=20] */
#include <stdio.h>
#include <stdlib.h>

#include "beamrider.h"
#include "bench_util.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    int reps = (int)bench_arg(argc, argv, 1, 20, "[repeats=20]");
    if (reps < 1 || reps > 1000) reps = 20;
    double *times = malloc(sizeof *times * (size_t)reps);
    struct br_params p;
    struct br_error err;
    br_params_case("fig18", &p, NULL);
    long rows = 0;
    for (int r = 0; r < reps; r++) {
        double t0 = bench_now();
        struct br_model *m;
        if (br_model_create(&p, &m, &err)) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        struct br_state s;
        br_state_from_initial(m, &p.initial, &s);
        struct br_sim_record *rec;
        br_sim_record_create((long)(p.final_time / p.output_dt) + 2, &rec, NULL);
        struct br_sim_observer obs = {rec, br_sim_record_sample, {0}};
        struct br_sim_report rep;
        br_simulate(m, &s, &obs, &rep, &err);
        rows = br_sim_record_rows(rec, NULL, NULL);
        br_sim_record_free(rec);
        br_model_free(m);
        times[r] = bench_now() - t0;
    }
    qsort(times, (size_t)reps, sizeof *times, cmp);
    printf("%.6f %.6f %ld\n", times[0], times[reps / 2], rows);
    free(times);
    return 0;
}
