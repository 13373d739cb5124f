/* the default numerics against a converged reference: the 100-s Figure-18 trajectory within
 * 1e-6 m and 1e-6 rad (tests/data/fig18_reference/README says how the reference was made);
 * and the adaptive run's events */
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

#ifndef DATA_DIR
#error "DATA_DIR must name tests/data"
#endif

struct compare {
    FILE *ref;
    double worst_r, worst_q;
    int rows;
};

static int against_reference(void *ctx, const struct br_model *m, const struct br_sample *s)
{
    (void)m;
    struct compare *c = ctx;
    double row[10];
    for (int i = 0; i < 10; i++)
        if (fscanf(c->ref, "%lf", &row[i]) != 1) return 1;
    if (fabs(row[0] - s->t) > 1e-9) return 1;
    for (int i = 0; i < 3; i++) c->worst_r = fmax(c->worst_r, fabs(s->vehicle_cm[i] - row[1 + i]));
    /* the angle between two attitudes is 2 |dq| to first order (same hemisphere) */
    double dq = 0;
    for (int i = 0; i < 4; i++) dq += pow(s->state->x[BR_X_QUAT + i] - row[4 + i], 2);
    c->worst_q = fmax(c->worst_q, 2 * sqrt(dq));
    c->rows++;
    return 0;
}

int main(void)
{
    struct br_params p;
    struct br_error err;
    br_params_case("fig18", &p, &err);
    struct br_model *m;
    if (br_model_create(&p, &m, &err)) return printf("model: %s\n", err.message), 1;
    struct compare c = {fopen(DATA_DIR "/fig18_reference/pos_data", "r"), 0, 0, 0};
    if (!c.ref) return printf("no reference file\n"), 1;
    struct br_sim_observer obs = {&c, against_reference, {0}};
    struct br_sim_report r;
    struct br_state s;
    br_state_from_initial(m, &p.initial, &s);
    br_simulate(m, &s, &obs, &r, &err);
    fclose(c.ref);
    printf("default numerics against the reference: %ld steps, |dr| <= %.2e m, angle <= %.2e "
           "rad over %d rows\n", r.steps, c.worst_r, c.worst_q, c.rows);
    CHECK(r.status == BR_OK && c.rows == 1001, "all 1001 rows compared");
    CHECK_NEAR(c.worst_r, 0, 1e-6, "vehicle CM within 1e-6 m of the converged reference");
    CHECK_NEAR(c.worst_q, 0, 1e-6, "attitude within 1e-6 rad of the converged reference");
    br_model_free(m);

    /* dense output: the output times do not force the steps - 10 s at 0.1 s or at 1 ms
     * output take the same steps */
    long steps[2];
    for (int k = 0; k < 2; k++) {
        struct br_params q = p;
        q.final_time = 10;
        q.output_dt = k ? 0.005 : 0.1;
        br_model_create(&q, &m, &err);
        br_state_from_initial(m, &q.initial, &s);
        br_simulate(m, &s, NULL, &r, &err);
        steps[k] = r.steps;
        br_model_free(m);
    }
    CHECK(steps[0] == steps[1], "the same steps for 100 or 2000 output rows");

    /* events: a bound on the off-axis distance stops the run early, at a crossing; P* from a
     * 4 cm offset at n = 2.5 leaves the beam */
    struct br_params q;
    br_params_case("p-star", &q, &err);
    q.initial.position[0] = 0.045;
    q.bound_radius = 0.11;
    br_model_create(&q, &m, &err);
    br_state_from_initial(m, &q.initial, &s);
    br_simulate(m, &s, NULL, &r, &err);
    printf("P* from 4.5 cm: %s at t = %.3f s\n", br_status_string(r.status), r.t_end);
    CHECK(r.status == BR_LEFT_BEAM, "an unbounded run stops when it leaves the bound");
    CHECK(r.t_end < q.final_time, "and stops early");
    CHECK(hypot(s.x[0], s.x[1]) > 0.11 && hypot(s.x[0], s.x[1]) < 0.2,
          "just past the bound where it stopped");
    br_model_free(m);
    return check_summary();
}
