/* one struct br_hooks for every long computation: progress in its units, warnings, cancel */
#include <signal.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

struct seen {
    int calls, warnings, backwards;
    char unit[64], warning[512];
    double done, total;
};

static void progress(void *ctx, const char *unit, double done, double total)
{
    struct seen *s = ctx;
    if (s->calls && done < s->done) s->backwards++;
    s->calls++;
    snprintf(s->unit, sizeof s->unit, "%s", unit);
    s->done = done;
    s->total = total;
}

static void warning(void *ctx, const char *message)
{
    struct seen *s = ctx;
    s->warnings++;
    snprintf(s->warning, sizeof s->warning, "%s", message);
}

static volatile sig_atomic_t own_handler_ran;
static void own_handler(int sig)
{
    own_handler_ran = sig;
}

static int no_rows(void *ctx, const struct br_model *m, const struct br_sample *s)
{
    (void)ctx, (void)m, (void)s;
    return 0;
}

/* a Figure-18 run of final_time s with rows every dt, watched (rows taken) or not */
static struct seen simulate(double final_time, double dt, int rows)
{
    struct seen s = {0};
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    p.final_time = final_time;
    p.output_dt = dt;
    struct br_model *m;
    struct br_error err;
    if (br_model_create(&p, &m, &err)) return s;
    struct br_state st;
    br_state_from_initial(m, &p.initial, &st);
    struct br_sim_observer obs = {NULL, rows ? no_rows : NULL, {&s, progress, warning, NULL}};
    struct br_sim_report rep;
    CHECK(br_simulate(m, &st, &obs, &rep, &err) == BR_OK && rep.status == BR_OK,
          "the Figure-18 run is bounded");
    br_model_free(m);
    return s;
}

int main(void)
{
    /* the Figure-18 vehicle's fastest mode is near 1.1 Hz (the memo's hop, 6.45 rad/s): rows
     * a second apart alias it, rows every 0.05 s do not; a run nobody takes rows from (a point
     * of a map) is not warned about */
    struct seen a = simulate(3.0, 1.0, 1);
    CHECK(a.warnings == 1, "one warning for rows slower than half the fastest period");
    CHECK(strstr(a.warning, "alias") && strstr(a.warning, "output_dt=0.05"),
          "the warning says the rows alias the mode and which interval shows it (a tenth of "
          "0.91 s, rounded down to 1, 2 or 5 times a power of ten)");
    CHECK(simulate(3.0, 0.05, 1).warnings == 0, "no warning at 0.05 s");
    CHECK(simulate(3.0, 1.0, 0).warnings == 0, "no warning for a run without rows");

    /* a run's progress: seconds, never backwards, within the final time */
    struct seen r = simulate(20.0, 0.05, 1);
    CHECK(r.calls >= 10 && !strcmp(r.unit, "s"), "progress in seconds, at least every 1 %");
    CHECK(r.backwards == 0, "the time reached never goes back");
    CHECK_NEAR(r.total, 20.0, 1e-12, "the total is the final time");
    CHECK(r.done <= r.total && r.done >= 0.9 * r.total, "the last report near the end");

    /* a sweep's progress: points, up to all of them; a raised cancel flag stops it */
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    struct br_sweep_axis ax = {"span", 0.20, 0.24, 0.01};
    struct br_sweep_point pts[5];
    struct seen sw = {0};
    struct br_hooks h = {&sw, progress, warning, NULL};
    struct br_error err;
    CHECK(br_sweep_run(&p, &ax, 1, BR_JACOBIAN_TANGENT, pts, &h, &err) == BR_OK, "sweep runs");
    CHECK(!strcmp(sw.unit, "points") && sw.calls == 5, "a report per point, in points");
    CHECK(sw.done == 5 && sw.total == 5, "the last report: all 5 of 5");
    volatile sig_atomic_t stop = 1;
    struct br_hooks cancelled = {NULL, NULL, NULL, &stop};
    CHECK(br_sweep_run(&p, &ax, 1, BR_JACOBIAN_TANGENT, pts, &cancelled, &err) == BR_INTERRUPTED,
          "a raised flag interrupts the sweep");
    CHECK(pts[0].status == BR_INTERRUPTED && pts[4].status == BR_INTERRUPTED,
          "no point runs once the flag is up");

    /* a map's progress: points of the grid */
    br_params_case("fig18", &p, NULL);
    br_params_use_fast_numerics(&p);
    p.final_time = 1.0;
    struct br_model *m;
    if (br_model_create(&p, &m, &err) == BR_OK) {
        struct br_sweep_axis grid[2] = {{"x0", 0.0, 0.02, 0.01}, {"y0", 0.0, 0.01, 0.01}};
        struct br_domain_point map[6];
        struct seen mp = {0};
        struct br_domain_hooks dh = {{&mp, progress, warning, NULL}, NULL, NULL, 0, 1};
        CHECK(br_domain_map(m, grid, 2, map, NULL, &dh, &err) == BR_OK, "the map runs");
        CHECK(!strcmp(mp.unit, "points") && mp.done == 6 && mp.total == 6 && !mp.backwards,
              "map progress: 6 of 6 points at the end, never backwards");
        CHECK(mp.warnings == 0, "a map's runs take no rows: no aliasing warning");
        br_model_free(m);
    }

    /* an optimisation whose case lies outside a design parameter's bounds says where its
     * first start went; one inside them says nothing */
    br_params_case("damped34-released", &p, NULL);
    for (int outside = 0; outside < 2; outside++) {
        struct br_design_problem pb = {0};
        pb.nvar = 1;
        snprintf(pb.var[0].name, sizeof pb.var[0].name, "hinge_freq");
        pb.var[0].lo = outside ? 0.01 : 0.001; /* the case's: 0.008 Hz */
        pb.var[0].hi = 0.1;
        pb.objective = BR_OBJECTIVE_DECAY;
        pb.method = BR_OPTIMIZER_SIMPLEX;
        pb.starts = 1;
        pb.max_iter = 2;
        pb.tol = 1e-5;
        pb.seed = 1;
        struct seen op = {0};
        struct br_optimize_hooks oh = {{&op, progress, warning, NULL}, NULL, NULL};
        struct br_optimize_result res;
        CHECK(br_optimize(&p, &pb, &oh, &res, &err) == BR_OK, "the search runs");
        CHECK(op.warnings == outside, outside ? "one warning: clamped" : "no warning: inside");
        if (outside)
            CHECK(strstr(op.warning, "hinge_freq = 0.008") && strstr(op.warning, "take 0.01"),
                  "the warning names the value and where the start went");
        CHECK(!strcmp(op.unit, "starts") && op.done == 1 && op.total == 1,
              "progress in starts: 1 of 1 at the end");
    }

    /* SIGINT as a cancel flag for the length of a call, and the caller's handler back after */
    signal(SIGINT, own_handler);
    volatile sig_atomic_t flag = 0, other = 0;
    CHECK(br_cancel_on_sigint(&flag) == 0, "the catch is set");
    CHECK(br_cancel_on_sigint(&other) == -1, "one catch at a time");
    raise(SIGINT);
    CHECK(flag == SIGINT && !own_handler_ran, "SIGINT raises the flag, and only that");
    br_cancel_on_sigint_end();
    raise(SIGINT);
    CHECK(own_handler_ran == SIGINT && other == 0, "the handler it replaced is back");
    signal(SIGINT, SIG_DFL);
    return check_summary();
}
