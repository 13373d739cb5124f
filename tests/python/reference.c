/* the C side of the Python tests: a built-in case simulated in process, every row's columns
 * and state printed exactly (hexadecimal floating point), for a bit-for-bit comparison.
 * usage: python_reference CASE FINAL_TIME [memo] */
#include <stdio.h>
#include <stdlib.h>

#include "beamrider.h"

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: python_reference CASE FINAL_TIME [memo]\n");
        return 2;
    }
    struct br_params p;
    struct br_error err = {0};
    if (br_params_case(argv[1], &p, &err) ||
        br_params_set(&p, "final_time", argv[2], &err)) {
        fprintf(stderr, "%s\n", err.message);
        return 2;
    }
    if (argc > 3) br_params_use_memo_numerics(&p);
    struct br_model *m;
    if (br_model_create(&p, &m, &err)) {
        fprintf(stderr, "%s\n", err.message);
        return 2;
    }
    struct br_state s;
    br_state_from_initial(m, &p.initial, &s);
    struct br_sim_record *rec;
    br_sim_record_create(16, &rec, NULL);
    struct br_sim_observer obs = {rec, br_sim_record_sample, {0}};
    struct br_sim_report rep;
    if (!rec || br_simulate(m, &s, &obs, &rep, &err)) {
        fprintf(stderr, "%s\n", rec ? err.message : "no memory");
        return 1;
    }
    const double *cols, *states;
    long n = br_sim_record_rows(rec, &cols, &states);
    printf("%s %ld %ld\n", br_status_string(rep.status), rep.steps, n);
    for (long i = 0; i < n; i++) {
        for (int k = 0; k < BR_SAMPLE_COLUMNS; k++)
            printf("%s%a", k ? " " : "", cols[i * BR_SAMPLE_COLUMNS + k]);
        for (int k = 0; k < s.n; k++) printf(" %a", states[i * BR_STATE_MAX + k]);
        printf("\n");
    }
    br_sim_record_free(rec);
    br_model_free(m);
    return 0;
}
