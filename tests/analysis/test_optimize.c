/* design optimisation: closed-form optima (the critical damping of the hinge mode: the ball
 * turning about its centre on the hinge's spring; the lightest ball at the bound), the optimum
 * of a one-parameter problem against a dense scan of it, a constraint no design meets, and the
 * time run that checks a decay rate */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

static struct br_design_problem problem(enum br_objective objective)
{
    struct br_design_problem pb;
    memset(&pb, 0, sizeof pb);
    pb.objective = objective;
    pb.require_stable = 1;
    pb.starts = 2;
    pb.max_iter = 300;
    pb.tol = 1e-7;
    pb.seed = 1;
    return pb;
}

static void add(struct br_design_problem *pb, const char *name, double lo, double hi, int log)
{
    struct br_design_var *v = &pb->var[pb->nvar++];
    snprintf(v->name, sizeof v->name, "%s", name);
    v->lo = lo;
    v->hi = hi;
    v->log = log;
}

/* the 34-cm vehicle with its hinge free at the ball: the damping ratio that damps the slowest
 * mode fastest. A scan of 121 ratios evenly in the logarithm brackets the optimum; the search
 * must land in that bracket and beat every scanned design (but for rounding, 1e-9) */
static void damping_against_scan(const struct br_params *base)
{
    struct br_design_problem pb = problem(BR_OBJECTIVE_DECAY);
    add(&pb, "hinge_damping", 1e-3, 10, 1);
    struct br_error err;
    double best = -INFINITY, at = NAN;
    const int n = 121;
    for (int k = 0; k < n; k++) {
        double x = 1e-3 * pow(1e4, (double)k / (n - 1));
        struct br_design_eval e;
        CHECK(br_design_evaluate(base, &pb, &x, &e, &err) == BR_OK && e.status == BR_OK,
              "every scanned damping ratio is judged");
        if (e.feasible && e.objective > best) {
            best = e.objective;
            at = x;
        }
    }
    struct br_optimize_result r;
    CHECK(br_optimize(base, &pb, NULL, &r, &err) == BR_OK && r.found, "the search finds an optimum");
    const double cell = pow(1e4, 1.0 / (n - 1));
    printf("  hinge damping: scan best %.6g at zeta %.4g; search %.6g at zeta %.6g (%ld designs)\n",
           best, at, r.best.objective, r.best.x[0], r.evaluations);
    CHECK(r.best.objective >= best * (1 - 1e-9), "the search beats every scanned design");
    CHECK(r.best.x[0] > at / cell && r.best.x[0] < at * cell,
          "the search's optimum lies within a scan cell of the scan's best");
    CHECK(r.best.objective > r.start.objective, "better than the case's own design");
}

/* the lightest vehicle over the ball's radius is the smallest ball: the bound, exactly, and
 * lighter by the balls' difference (1e-12: masses of a few grams summed) */
static void lightest_ball(const struct br_params *base)
{
    struct br_design_problem pb = problem(BR_OBJECTIVE_MASS);
    pb.require_stable = 0;
    add(&pb, "ball_radius", 0.003, 0.006, 0);
    struct br_optimize_result r;
    struct br_error err;
    CHECK(br_optimize(base, &pb, NULL, &r, &err) == BR_OK && r.found, "the search finds an optimum");
    CHECK_REL(r.best.x[0], 0.003, 1e-6, "the lightest ball is the smallest");
    const double rho = base->ball_density, r0 = base->ball_radius, x = r.best.x[0];
    CHECK_REL(r.start.mass_kg - r.best.mass_kg, rho * 4.0 / 3.0 * M_PI * (r0 * r0 * r0 - x * x * x),
              1e-9, "lighter by the difference of the balls");
}

/* a power budget below every design's levitation power: nothing is feasible */
static void impossible_budget(const struct br_params *base)
{
    struct br_design_problem pb = problem(BR_OBJECTIVE_DECAY);
    pb.starts = 1;
    pb.max_iter = 20;
    pb.power_budget_w = 1e6; /* 1 MW: the vehicle needs some 300 MW */
    add(&pb, "hinge_damping", 1e-3, 10, 1);
    struct br_optimize_result r;
    struct br_error err;
    CHECK(br_optimize(base, &pb, NULL, &r, &err) == BR_OK && !r.found,
          "no design within a 1 MW budget: none found");
    CHECK(!r.start.feasible && r.start.power_w > 1e8, "the case's design breaks the budget");
}

/* the optimum's time run decays at its slowest mode's rate (5 %: the peaks' fit over windows
 * of the run's second half, where the other modes have died out) */
static void time_run_confirms(const struct br_params *base)
{
    struct br_design_problem pb = problem(BR_OBJECTIVE_DECAY);
    add(&pb, "hinge_freq", 1e-5, 1, 1);
    add(&pb, "hinge_damping", 1e-3, 100, 1);
    pb.starts = 1;
    struct br_optimize_result r;
    struct br_error err;
    CHECK(br_optimize(base, &pb, NULL, &r, &err) == BR_OK && r.found, "the search finds an optimum");
    struct br_decay_run run;
    CHECK(br_design_decay_run(base, &pb, r.best.x, 3.0 / r.best.decay, &run, NULL, &err) == BR_OK &&
              run.status == BR_OK,
          "the optimum's time run");
    printf("  optimum f %.4g Hz, zeta %.4g: slowest mode %.4g 1/s (%.3g x the case's), time "
           "run %.4g 1/s\n",
           r.best.x[0], r.best.x[1], r.best.decay, r.best.decay / r.start.decay, run.rate);
    CHECK_REL(run.rate, r.best.decay, 0.05, "the time run decays as the slowest mode");
    CHECK(run.last_peak < 0.2 * run.first_peak, "and its lateral motion has died down");
}

/* With the hinge at the ball's centre the hinge mode is the ball turning about its centre
 * against the rest: two bodies on a spring k and dashpot c, with the reduced inertia
 * mu = I_A I_B / (I_A + I_B) ~ I_B = (2/5) m r^2. Its slower root decays fastest at critical
 * damping, c = 2 sqrt(k mu), at the rate sqrt(k / mu). I_B / I_A ~ 6e-4 and the beam's hold on
 * the reflector move both by about that: 2e-3 */
static void critical_hinge_damping(const struct br_params *base)
{
    struct br_design_problem pb = problem(BR_OBJECTIVE_DECAY);
    pb.require_stable = 0;
    pb.mode_kinds = 1u << BR_MODE_HINGE;
    pb.tol = 1e-9;
    add(&pb, "hinge_damping", 1e-4, 1, 1);
    struct br_optimize_result r;
    struct br_error err;
    CHECK(br_optimize(base, &pb, NULL, &r, &err) == BR_OK && r.found, "the search finds an optimum");
    struct br_params q = *base;
    br_params_set_value(&q, "hinge_damping", r.best.x[0], &err);
    struct br_model *m = test_model(&q);
    double k, c;
    br_model_joint_constants(m, 0, &k, &c);
    struct br_mass_props ball;
    br_model_mass_props(m, BR_BODY_BALL, &ball);
    const double IB = 0.4 * ball.mass * q.ball_radius * q.ball_radius;
    printf("  hinge mode: optimum zeta %.6g, c %.6g N m s (critical 2 sqrt(k I_B) %.6g), rate "
           "%.6g 1/s (sqrt(k / I_B) %.6g)\n",
           r.best.x[0], c, 2 * sqrt(k * IB), r.best.decay, sqrt(k / IB));
    CHECK_REL(c, 2 * sqrt(k * IB), 2e-3, "the optimum is the hinge mode's critical damping");
    CHECK_REL(r.best.decay, sqrt(k / IB), 2e-3, "decaying at sqrt(k / I_B)");
    br_model_free(m);
}

int main(void)
{
    struct br_params base;
    br_params_case("damped34-released", &base, NULL);
    critical_hinge_damping(&base);
    damping_against_scan(&base);
    lightest_ball(&base);
    impossible_budget(&base);
    time_run_confirms(&base);
    return check_summary();
}
