/* the reproduce report's numbers as library calls: the decay fit and envelope of a series, the
 * files read back, the verdict searches, the basin's edge and the memo's reference table */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "beamrider.h"
#include "check.h"

/* an exponential through points: the fit recovers its rate to rounding, skips points that
 * are not positive and refuses fewer than three */
static void log_slope(void)
{
    enum { N = 40 };
    double t[N], y[N];
    const double tau = 3.7;
    for (int i = 0; i < N; i++) t[i] = 0.25 * i, y[i] = 2.5 * exp(-t[i] / tau);
    CHECK_REL(br_log_slope(t, y, N), -1 / tau, 1e-12, "an exact exponential: rounding only");
    y[3] = 0, y[7] = -1, y[11] = NAN;
    CHECK_REL(br_log_slope(t, y, N), -1 / tau, 1e-12, "zero, negative and NaN points skipped");
    CHECK(isnan(br_log_slope(t, y, 2)), "two points are too few");
}

/* exp(-t/tau) cos(w t) about z0, sampled so that samples fall on its peaks: the decay time to
 * 1e-10; peaks before t_from left out */
static void decay_time(void)
{
    const double tau = 2.3, w = 2 * M_PI * 1.7, z0 = -0.31;
    enum { PER = 64, N = 64 * 40 };
    /* the peaks of exp(-t/tau) cos(w t): tan(w t) = -1 / (w tau), one a period */
    const double tp = atan(-1 / (w * tau)) / w + 2 * M_PI / w, dt = 2 * M_PI / w / PER;
    static double t[N], z[N];
    for (int i = 0; i < N; i++) {
        t[i] = tp + (i - PER) * dt; /* a period before the first peak */
        z[i] = z0 + exp(-t[i] / tau) * cos(w * t[i]);
    }
    CHECK_REL(br_series_decay_time(t, z, N, z0, 0.0), tau, 1e-10,
              "peaks on the samples: the fit of exact exponential values, rounding only");
    /* a larger first swing: changes nothing once it is before t_from */
    for (int i = 0; i < 3 * PER; i++) z[i] = z0 + 1.8 * (z[i] - z0);
    CHECK(fabs(br_series_decay_time(t, z, N, z0, 0.0) - tau) > 1e-3,
          "the early swing moves the fit when it is in it");
    CHECK_REL(br_series_decay_time(t, z, N, z0, t[3 * PER] + 0.5 * dt), tau, 1e-10,
              "and not when it is before t_from");
    CHECK(isnan(br_series_decay_time(t, z, 2 * PER, z0, 0.0)), "two peaks are too few");
}

static void envelope(void)
{
    const double x[] = {0.01, -0.04, 0.03}, y[] = {-0.02, 0.005, 0.0},
                 z[] = {-0.30, -0.28, -0.33}, tilt[] = {1.5, 0.2, 2.5};
    struct br_envelope e;
    br_series_envelope(x, y, z, tilt, 3, &e);
    CHECK(e.x_max == 0.04 && e.y_max == 0.02 && e.z_min == -0.33 && e.z_max == -0.28 &&
              e.tilt_max == 2.5,
          "the largest |x|, |y|, the range of z and the largest tilt, exactly");
    br_series_envelope(x, y, z, tilt, 0, &e);
    CHECK(isnan(e.x_max) && isnan(e.z_min) && isnan(e.tilt_max), "no samples: no envelope");
}

/* named columns of a CSV file, in the order asked, exactly as strtod reads them */
static void columns(const char *dir)
{
    char path[300];
    snprintf(path, sizeof path, "%s/run.csv", dir);
    FILE *fp = fopen(path, "w");
    fprintf(fp, "time_s,a,b,c\n0,1.5,-2e-3,7\n0.5,2.25,4.0000000001,8\n1,,3,9\n");
    fclose(fp);
    struct br_columns c;
    struct br_error err;
    const char *const two[] = {"c", "time_s"};
    CHECK(br_columns_read_csv(path, two, 2, &c, &err) == BR_OK && c.nrows == 3 && c.ncols == 2,
          "two columns of three rows");
    CHECK(c.value[0] == 7 && c.value[2] == 9 && c.value[3] == 0 && c.value[4] == 0.5,
          "column by column, in the order asked");
    br_columns_free(&c);
    const char *const b[] = {"b"};
    br_columns_read_csv(path, b, 1, &c, &err);
    CHECK(c.nrows == 3 && c.value[0] == -2e-3 && c.value[1] == 4.0000000001,
          "every digit kept");
    br_columns_free(&c);
    const char *const a[] = {"a"}, *const none[] = {"d"};
    CHECK(br_columns_read_csv(path, a, 1, &c, &err) == BR_ERR_INPUT && strstr(err.message, ":4:"),
          "an empty field under an asked column is refused, with its line");
    CHECK(br_columns_read_csv(path, none, 1, &c, &err) == BR_ERR_INPUT && c.value == NULL,
          "a column the header lacks is refused");
    unlink(path);
}

/* a sweep written and read back: the same points to the file's digits, the same stable
 * ranges; failures counted */
static void sweep_round_trip(const char *dir)
{
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    br_params_use_memo_numerics(&p);
    for (int spin = 0; spin < 2; spin++) {
        const struct br_sweep_axis ax = spin ? (struct br_sweep_axis){"spin", 0, 1000, 250}
                                             : (struct br_sweep_axis){"span", 0.20, 0.30, 0.005};
        int n = br_sweep_axis_count(&ax);
        struct br_sweep_point *run = calloc((size_t)n, sizeof *run), *back;
        struct br_error err;
        int ok =
            br_sweep_run(&p, &ax, 1, BR_JACOBIAN_TANGENT, run, NULL, &err) == BR_OK;
        ok = ok && br_write_sweep(dir, &ax, 1, run, n, 0, &err) == BR_OK;
        int count = 0;
        ok = ok && br_sweep_read_csv(dir, &back, &count, &err) == BR_OK;
        CHECK(ok && count == n, spin ? "the spin sweep read back, every point"
                                     : "the span sweep read back, every point");
        if (!ok) {
            printf("  %s\n", err.message);
            free(run);
            continue;
        }
        int same = 1;
        double worst_growth = 0, worst_mode = 0;
        for (int i = 0; i < n; i++) {
            /* the file holds 10 significant digits of a value */
            same &= fabs(back[i].value[0] - run[i].value[0]) <= 1e-10 * fabs(run[i].value[0]) &&
                    back[i].status == run[i].status;
            if (run[i].status) continue;
            same &= back[i].eig.verdict == run[i].eig.verdict && back[i].eig.n == run[i].eig.n &&
                    back[i].has_floquet == run[i].has_floquet;
            if (run[i].has_floquet) same &= back[i].floquet.verdict == run[i].floquet.verdict;
            worst_growth = fmax(worst_growth, fabs(back[i].eig.max_growth - run[i].eig.max_growth) /
                                                  fmax(fabs(run[i].eig.max_growth), 1e-300));
            for (int k = 0; k < run[i].eig.n; k++) {
                const struct br_mode *a = &back[i].eig.mode[k], *b = &run[i].eig.mode[k];
                worst_mode = fmax(worst_mode, fabs(a->re - b->re) + fabs(a->im - b->im));
            }
        }
        CHECK(same, "values to 10 digits, statuses, verdicts and mode counts as run");
        CHECK_NEAR(worst_growth, 0, 1e-6, "growth rates to the file's 7 digits");
        CHECK_NEAR(worst_mode, 0, 1e-8, "eigenvalues to the file's 11 digits (|lambda| < 100)");
        for (int floquet = 0; floquet < 2; floquet++) {
            double r1[8][2], r2[8][2];
            int n1 = br_sweep_stable_ranges(run, n, floquet, r1, 8);
            int n2 = br_sweep_stable_ranges(back, n, floquet, r2, 8);
            int eq = n1 == n2;
            for (int k = 0; k < n1 && k < 8 && eq; k++)
                eq = fabs(r1[k][0] - r2[k][0]) <= 1e-10 * fabs(r1[k][0]) + 1e-300 &&
                     fabs(r1[k][1] - r2[k][1]) <= 1e-10 * fabs(r1[k][1]) + 1e-300;
            CHECK(eq && n1 > 0, "the stable ranges of the file are those of the run (to its 10 "
                                "digits)");
        }
        if (!spin) {
            double r[4][2];
            CHECK(br_sweep_stable_ranges(back, n, 0, r, 4) >= 1 && fabs(r[0][0] - 0.21) < 0.0051,
                  "P*'s first window starts within a step of the memo's 0.211 m");
        }
        br_sweep_points_free(back);
        free(run);
    }
    struct br_sweep_point pts[5];
    memset(pts, 0, sizeof pts);
    pts[2].status = BR_ERR_CANNOT_LEVITATE;
    pts[4].status = BR_DIVERGED;
    int first;
    CHECK(br_sweep_failures(pts, 5, &first) == 2 && first == 2, "two failures, the first at 2");
    pts[2].status = pts[4].status = BR_OK;
    CHECK(br_sweep_failures(pts, 5, &first) == 0 && first == -1, "none");
    struct br_sweep_point *none;
    int count;
    struct br_error err;
    CHECK(br_sweep_read_csv("/nonexistent-dir", &none, &count, &err) == BR_ERR_IO,
          "no sweep.csv: an i/o error");
}

/* the verdicts are the stability calls' own */
static void verdicts(void)
{
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    br_params_use_memo_numerics(&p);
    struct br_model *m = test_model(&p);
    struct br_state at;
    br_state_from_initial(m, &p.linearization, &at);
    struct br_stability st;
    struct br_error err;
    br_stability_eigen(m, &at, BR_JACOBIAN_TANGENT, NULL, &st, &err);
    enum br_verdict v;
    double g;
    CHECK(br_params_verdict(&p, &v, &g, &err) == BR_OK && v == st.verdict && g == st.max_growth,
          "br_params_verdict: the eigenvalues' verdict and growth, exactly");
    enum br_verdict v0;
    double g0;
    CHECK(br_params_spin_verdict(&p, 0, &v0, &g0, &err) == BR_OK && v0 == v && g0 == g,
          "no spin: the eigenvalues'");
    double slow = br_stability_slowest_vertical(&st);
    int found = 0;
    for (int i = 0; i < st.n; i++)
        if (st.mode[i].kind == BR_MODE_HOPPING) found |= st.mode[i].re == slow;
    CHECK(found && slow > -1e-3, "P*: the slowest vertical mode is its undamped hop");
    st.n = 0;
    CHECK(br_stability_slowest_vertical(&st) == -INFINITY, "no modes: -infinity");
    br_model_free(m);

    struct br_params q = p;
    q.linearization.rate_deg_s[2] = q.initial.rate_deg_s[2] = 1000;
    m = test_model(&q);
    br_state_from_initial(m, &q.linearization, &at);
    br_stability_floquet(m, &at, br_floquet_period(1000 * M_PI / 180, 1.0), &st, &err);
    CHECK(br_params_spin_verdict(&p, 1000, &v, &g, &err) == BR_OK && v == st.verdict &&
              g == st.max_growth,
          "at 1000 deg/s: Floquet's over the spin's period, exactly");
    br_model_free(m);
    struct br_params bad = p;
    bad.half_span[0] = -1;
    CHECK(br_params_verdict(&bad, &v, &g, &err) != BR_OK && isnan(g), "a bad case: an error");
}

/* a spherical cap on a narrow Gaussian beam in free flight: the mast length where Popova's
 * criterion turns it stable, bisected to its resolution */
static struct br_params cap(double mast)
{
    struct br_params p = br_params_default();
    br_params_set(&p, "shape", "sphere", NULL);
    p.curvature_radius = 0.3;
    br_params_set(&p, "beam", "gaussian", NULL);
    p.beam_waist = 0.05;
    br_params_set(&p, "frame", "free", NULL);
    br_params_set(&p, "power", "1", NULL);
    br_params_set_value(&p, "mast_length", mast, NULL);
    return p;
}

static void verdict_edge(void)
{
    const int halvings = 14;
    const double lo = 0.15, hi = 0.6, res = (hi - lo) / (1 << halvings);
    struct br_params p = cap(lo);
    double edge;
    struct br_error err;
    CHECK(br_verdict_edge(&p, "mast_length", lo, hi, halvings, NULL, &edge, &err) == BR_OK,
          "the mast length bisected");
    enum br_verdict below, above;
    double g;
    struct br_params a = cap(edge - res), b = cap(edge + res);
    br_params_verdict(&a, &below, &g, &err);
    br_params_verdict(&b, &above, &g, &err);
    CHECK(below == BR_UNSTABLE && above != BR_UNSTABLE,
          "unstable a resolution below the edge, not a resolution above");
    /* the criterion: the vehicle CM at the cap's centre of curvature there */
    struct br_model *m = test_model(&a);
    struct br_mass_props v;
    br_model_mass_props(m, BR_BODY_VEHICLE, &v);
    /* the cap's apex lies half its depth above the frame's origin, the centre R below it */
    double h = 0.3 - sqrt(0.3 * 0.3 - 0.11 * 0.11), centre = -0.3 + 0.5 * h;
    CHECK_NEAR(br_model_curvature_margin(m), centre - v.cm[2], 1e-15,
               "the margin is the centre of curvature's height above the CM (rounding only)");
    CHECK_NEAR(br_model_curvature_margin(m), 0, 1e-3,
               "the edge is where the CM passes the centre of curvature (within a millimetre: "
               "the criterion is for a rigid sail, here the mast and ball swing)");
    br_model_free(m);
    struct br_params cone;
    br_params_case("p-star", &cone, NULL);
    m = test_model(&cone);
    CHECK(isnan(br_model_curvature_margin(m)), "a cone has no centre of curvature");
    br_model_free(m);
    volatile sig_atomic_t stop = 1;
    struct br_hooks stopped = {NULL, NULL, NULL, &stop};
    CHECK(br_verdict_edge(&p, "mast_length", lo, hi, halvings, &stopped, &edge, &err) ==
              BR_INTERRUPTED && isnan(edge),
          "a raised cancel flag stops it");
    CHECK(br_verdict_edge(&p, "no_such_name", lo, hi, 3, NULL, &edge, &err) == BR_ERR_INPUT,
          "an unknown parameter is refused");
}

/* the mast-less 6-cm cone on a Gaussian beam of waist a: the spin from which Floquet finds
 * it stable, bisected to its resolution */
static void spin_threshold(void)
{
    struct br_params p = br_params_default();
    p.mast = BR_MAST_NONE;
    br_params_set(&p, "beam", "gaussian", NULL);
    p.beam_waist = p.half_span[0];
    const double top = 200000;
    const int halvings = 8;
    double spin;
    struct br_error err;
    CHECK(br_spin_threshold(&p, 0, top, halvings, NULL, &spin, &err) == BR_OK && spin > 0 &&
              spin < top,
          "the bare cone has a threshold spin below 200000 deg/s");
    enum br_verdict at, below;
    double g;
    br_params_spin_verdict(&p, spin, &at, &g, &err);
    br_params_spin_verdict(&p, spin - top / (1 << halvings), &below, &g, &err);
    CHECK(at != BR_UNSTABLE && below == BR_UNSTABLE,
          "stable at the threshold, unstable a resolution below it");
    p.shape[1] = 0; /* a flat sail: never stable (Popova et al.) */
    CHECK(br_spin_threshold(&p, 0, top, halvings, NULL, &spin, &err) == BR_OK && isnan(spin),
          "a flat sail: no threshold (NaN)");
}

/* the light sail's basin along x, stepped out and bisected: bounded inside the last bracket's
 * lower end, not at its upper end */
static void basin_edge(void)
{
    struct br_params p;
    br_params_case("laser-gaussian", &p, NULL);
    p.gauss_radial = 6;
    p.gauss_angular = 24;
    p.tolerance = 1e-8;
    struct br_model *m = test_model(&p);
    const int halvings = 5;
    const double step = 0.25 * p.beam_waist, res = step / (1 << halvings);
    double edge;
    struct br_error err;
    CHECK(br_basin_edge_x(m, &p.initial, step, halvings, NULL, &edge, &err) == BR_OK &&
              edge > 0,
          "the light sail has a basin");
    int in, out;
    br_bounded_from_x(m, &p.initial, edge - 0.5 * res, NULL, &in, &err);
    br_bounded_from_x(m, &p.initial, edge + 0.5 * res, NULL, &out, &err);
    CHECK(in && !out, "bounded half a resolution inside the edge, not half a resolution out");
    CHECK(br_basin_edge_x(m, &p.initial, 0, halvings, NULL, &edge, &err) == BR_ERR_INPUT,
          "a zero step is refused");
    br_model_free(m);
}

/* the memo's table: beamrider's values are the model's own; agreement as the rule says */
static void memo_table(void)
{
    struct br_memo_values mv;
    struct br_error err;
    CHECK(br_memo_values(&mv, &err) == BR_OK, "the memo's numbers computed");
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    br_params_use_memo_numerics(&p);
    struct br_model *m = test_model(&p);
    struct br_mass_props v, r;
    br_model_mass_props(m, BR_BODY_VEHICLE, &v);
    br_model_mass_props(m, BR_BODY_REFLECTOR, &r);
    CHECK(mv.value[BR_MEMO_POWER] == br_model_power(m) * 1e-6 &&
              mv.value[BR_MEMO_VEHICLE_MASS] == v.mass * 1e3 &&
              mv.value[BR_MEMO_REFLECTOR_MASS] == r.mass * 1e3 &&
              mv.value[BR_MEMO_AREA] == br_model_area(m) * 1e4 && mv.value[BR_MEMO_CM_Z] == v.cm[2],
          "fig18: power, masses, area and CM are the model's, exactly");
    br_model_free(m);
    CHECK(mv.exact_area > mv.value[BR_MEMO_AREA], "the memo grid's rim elements lose area");
    CHECK_REL(mv.exact_area, 434.0, 0.01, "the exact cone's area near the memo's ~434 cm^2");
    br_params_case("damped34-released", &p, NULL);
    br_params_use_memo_numerics(&p);
    m = test_model(&p);
    double k, c;
    br_model_joint_constants(m, 0, &k, &c);
    CHECK(mv.value[BR_MEMO_HINGE_K] == k && mv.value[BR_MEMO_HINGE_C] == c, "k and c the model's");
    br_model_free(m);
    CHECK(mv.value[BR_MEMO_ZEROS] == 7, "the raw form's seven structural zeros, as the memo");
    CHECK_REL(mv.value[BR_MEMO_PENDULUM_1], 1.1646, 1e-4, "pendulum pair 1 as the memo's");
    CHECK_REL(mv.value[BR_MEMO_PENDULUM_2], 3.1848, 1e-4, "pendulum pair 2 as the memo's");
    CHECK_REL(mv.value[BR_MEMO_HOP], 6.4547, 1e-4, "the hop as the memo's");
    br_params_case("p-star", &p, NULL);
    double est = br_hop_estimate(2 * p.half_span[0], -p.source[2], p.power_index[0], -p.gravity[2]);
    CHECK(mv.value[BR_MEMO_HOP_ESTIMATE] == est, "the hop estimate is br_hop_estimate's");
    CHECK(mv.hop_linearized > 0 && fabs(mv.hop_linearized - est) < 0.2 * est,
          "the linearisation's hop near the flat-reflector estimate (within 20 %)");
    CHECK(isnan(mv.value[BR_MEMO_SPAN1_LO]) && isnan(mv.value[BR_MEMO_SPAN2_HI]),
          "the span windows are the sweeps': left NaN");

    const struct br_memo_number *q = br_memo_number(BR_MEMO_HOP);
    CHECK(q && q->value == 6.4547 && !strcmp(q->text, "6.4547"), "the memo's hop as printed");
    CHECK(br_memo_agrees(BR_MEMO_HOP, q->value + 0.9 * q->half_digit, 0) &&
              !br_memo_agrees(BR_MEMO_HOP, q->value + 1.1 * q->half_digit, 0),
          "within half a unit of the last digit agrees, beyond it not");
    CHECK(br_memo_agrees(BR_MEMO_SPAN1_LO, 0.212, 0.001) &&
              !br_memo_agrees(BR_MEMO_SPAN1_LO, 0.2121, 0.001),
          "a span end exactly one step off agrees despite rounding, a little more not");
    CHECK(!br_memo_agrees(BR_MEMO_POWER, NAN, 1e9), "NaN never agrees");
    CHECK(br_memo_number(BR_MEMO_COUNT) == NULL, "no number past the table");
    int texts = 1;
    for (int i = 0; i < BR_MEMO_COUNT; i++) {
        const struct br_memo_number *n = br_memo_number((enum br_memo_quantity)i);
        texts &= n && n->quantity && n->text && n->half_digit > 0 &&
                 fabs(strtod(n->text + (n->text[0] == '~'), NULL) - n->value) <= n->half_digit;
    }
    CHECK(texts, "every entry's printed text is its value to half its last digit");
}

int main(void)
{
    char dir[] = "/tmp/br_report_numbers_XXXXXX";
    if (!mkdtemp(dir)) return 1;
    log_slope();
    decay_time();
    envelope();
    columns(dir);
    sweep_round_trip(dir);
    verdicts();
    verdict_edge();
    spin_threshold();
    basin_edge();
    memo_table();
    char path[300];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    unlink(path);
    rmdir(dir);
    return check_summary();
}
