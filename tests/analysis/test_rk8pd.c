/* the adaptive integrator: its order (error ratio on halving the largest step, with a
 * tolerance so loose that every step is the largest one allowed) and its dense output (the
 * interpolant against a run that lands on the same time, and its order) */
#include <stdlib.h>

#include "beamrider.h"
#include "check.h"

static double distance(const struct br_state *a, const struct br_state *b)
{
    double d = 0;
    for (int i = 0; i < a->n; i++)
        d = fmax(d, fabs(a->x[i] - b->x[i]));
    return d;
}

/* rk8pd from the initial state to tf with steps of at most hmax at tolerance tol; the last
 * step lands on tf. *steps gets the number of steps */
static struct br_state run_to(const struct br_model *m, double hmax, double tol, double tf,
                              long *steps)
{
    struct br_state s;
    br_state_from_initial(m, &br_model_params(m)->initial, &s);
    struct br_integrator *it;
    br_integrator_create(&br_rk8pd, s.n, &it, NULL);
    br_integrator_set_tolerance(it, tol);
    long n = 0;
    while (s.t < tf - 1e-12) {
        if (br_integrator_step(it, m, &s, fmin(hmax, tf - s.t)) != BR_OK) break;
        n++;
    }
    br_integrator_free(it);
    if (steps) *steps = n;
    return s;
}

/* dense output at the middle of the first step that ends past t_from: interpolated from
 * that step, against a run from the step's start that lands there. *h gets the step */
static double dense_error(const struct br_model *m, double hmax, double tol, double t_from,
                          double *h)
{
    struct br_state s, landed;
    br_state_from_initial(m, &br_model_params(m)->initial, &s);
    struct br_integrator *it;
    br_integrator_create(&br_rk8pd, s.n, &it, NULL);
    br_integrator_set_tolerance(it, tol);
    do {
        landed = s; /* the step's start */
        br_integrator_step(it, m, &s, hmax);
    } while (s.t < t_from);
    *h = s.t - landed.t;
    double t_mid = landed.t + 0.5 * *h;
    struct br_state interp;
    br_integrator_interpolate(it, t_mid, &interp);
    /* a fresh integrator from the step's start, its steps (from 1 ms up) ending on t_mid */
    struct br_integrator *it2;
    br_integrator_create(&br_rk8pd, landed.n, &it2, NULL);
    br_integrator_set_tolerance(it2, tol);
    while (landed.t < t_mid - 1e-12)
        br_integrator_step(it2, m, &landed, t_mid - landed.t);
    br_integrator_free(it);
    br_integrator_free(it2);
    return distance(&interp, &landed);
}

int main(void)
{
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    struct br_model *m = test_model(&p);
    const double loose = 1e3; /* no step is ever rejected: each is the largest allowed */

    /* eighth order: halving the largest step divides the global error by 2^8 = 256 once the
     * leading term dominates. Prince and Dormand made the pair's eighth-order error constants
     * small, so at these steps (h w = 0.3 to 1.3 on the 6.5 rad/s hop) the next terms still
     * count and the observed order log2(ratio) is above 8 (measured 9.1 and 8.7); an order
     * below 7.5 would be a defect, one above 10 a sign that the errors are not the method's.
     * The first steps ramp up from 1 ms (five-fold at most per step) and differ between the
     * runs, but they are short and add little. Errors of 1e-12 and more stay clear of
     * round-off (1e-15 a step) */
    struct br_state ref = run_to(m, 0.0125, loose, 5.0, NULL);
    long n1, n2, n3;
    struct br_state s1 = run_to(m, 0.2, loose, 5.0, &n1), s2 = run_to(m, 0.1, loose, 5.0, &n2),
                    s3 = run_to(m, 0.05, loose, 5.0, &n3);
    double e1 = distance(&s1, &ref), e2 = distance(&s2, &ref), e3 = distance(&s3, &ref);
    double p12 = log2(e1 / e2), p23 = log2(e2 / e3);
    printf("rk8pd errors at 200, 100, 50 ms (%ld, %ld, %ld steps): %.3e %.3e %.3e "
           "(observed orders %.2f %.2f)\n",
           n1, n2, n3, e1, e2, e3, p12, p23);
    CHECK(n2 >= 50 + 3 && n2 <= 50 + 5, "the loose tolerance gives the largest steps: 5 s / 0.1 s");
    CHECK(e3 > 1e-12, "the smallest error is above round-off");
    CHECK(p12 > 7.5 && p12 < 10, "rk8pd: observed order 200 / 100 ms at least eight");
    CHECK(p23 > 7.5 && p23 < 10, "rk8pd: observed order 100 / 50 ms at least eight");

    /* dense output: a quintic Hermite through the last three steps' states and derivatives
     * errs by y^(6) / 6! (t - t0)^2 (t - t1)^2 (t - t2)^2, order h^6; here at the middle of
     * the step after t = 2 s, so halving the step divides it by 2^6 = 64. That step starts at
     * a phase of the hop that differs by up to h w = 0.33 rad between the runs, which moves
     * y^(6) by up to ~30 %: 40 to 100 (measured 66 and 56) */
    double h1, h2, h3;
    double d1 = dense_error(m, 0.05, loose, 2.0, &h1), d2 = dense_error(m, 0.025, loose, 2.0, &h2),
           d3 = dense_error(m, 0.0125, loose, 2.0, &h3);
    printf("dense output errors at mid-step, steps %.4f, %.4f, %.4f s: %.3e %.3e %.3e "
           "(ratios %.1f %.1f)\n",
           h1, h2, h3, d1, d2, d3, d1 / d2, d2 / d3);
    CHECK(d1 / d2 > 40 && d1 / d2 < 100, "interpolation error ratio 50 / 25 ms near 64");
    CHECK(d2 / d3 > 40 && d2 / d3 < 100, "interpolation error ratio 25 / 12.5 ms near 64");

    /* in use (the default tolerance 1e-10, largest step 0.5 s): the steps are those of an
     * eighth-order method, so the sixth-order interpolant errs by C h^6 with the constant
     * of the runs above - far more than the tolerance (measured 1.2e-7 in v_z at h = 82 ms).
     * Within a factor 2 of C h^6 (the phase again) */
    double hd, dd = dense_error(m, 0.5, 1e-10, 2.0, &hd);
    double C = d1 / pow(h1, 6);
    printf("dense output at the default tolerance: step %.3f s, mid-step error %.3e "
           "(C h^6 = %.3e)\n",
           hd, dd, C * pow(hd, 6));
    CHECK(dd < 2 * C * pow(hd, 6) && dd > 0.5 * C * pow(hd, 6),
          "dense output at the default tolerance: the interpolant's order, C h^6");
    br_model_free(m);
    return check_summary();
}
