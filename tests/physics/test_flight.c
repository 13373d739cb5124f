/* the acceleration run (project docs, acceleration) against the closed forms of a motion along
 * the beam from rest. In a collimated beam the thrust of optics that do not depend on the
 * wavelength falls as F0 (1 - beta)/(1 + beta) (the co-moving problem is the one at rest with
 * the power times D^2), so with a0 = F0 / m and u = sqrt((1 + beta)/(1 - beta)):
 *   x(beta) = c^2 (u - 1)^2 (u + 2) / (6 a0),  t(beta) = (c / a0)(u^3 + 3u - 4) / 6,
 *   tau(beta) = (c / a0)(u^2 - 1) / 2,         at 0.2c a0 t / c = 2 x 0.12595;
 * classically (relativity off) beta = a0 t / c, x = a0 t^2 / 2. The sail is a Popova-stable
 * spherical cap (its CM beyond the centre of curvature) on a narrow Gaussian beam, so that it
 * stays on the axis while it accelerates (a flat mirror is not stable: the rounding of its
 * torque sends it off); the temperature law takes a flat absorbing disc in uniform light (a
 * tophat of radius 100 m around the 11 cm disc). */
#include <string.h>

#include "beamrider.h"
#include "check.h"

static const double c_light = 299792458.0;

static struct br_params cap(int relativity)
{
    struct br_params p = br_params_default();
    br_params_set(&p, "shape", "sphere", NULL);
    p.curvature_radius = 0.3;
    br_params_set(&p, "beam", "gaussian", NULL);
    p.beam_waist = 0.05;
    br_params_set(&p, "frame", "free", NULL);
    br_params_set(&p, "power", "1e8", NULL); /* MW: a0 near 1e7 g, 0.2c within a second */
    br_params_set_value(&p, "mast_length", 0.6, NULL);
    p.relativity = relativity;
    p.max_step = 1e4; /* (the steps the motion allows) */
    p.tolerance = 1e-10;
    return p;
}

static struct br_params disc(double reflectivity)
{
    struct br_params p = br_params_default();
    p.shape_terms = 1;
    for (int k = 0; k < BR_SHAPE_MAX; k++) p.shape[k] = 0.0;
    p.half_span[0] = p.half_span[1] = 0.11;
    p.quadrature = BR_QUAD_POLAR_GAUSS;
    snprintf(p.beam, sizeof p.beam, "tophat");
    p.beam_radius = 100;
    p.frame = BR_FRAME_FREE;
    p.power_trim = 0;
    p.power_w = 1e10 * M_PI * 100 * 100; /* 10 GW/m^2 */
    p.reflectivity = reflectivity;
    return p;
}

struct rows {
    long n;
    double last_tau;
    int monotone;
};

static int take(void *ctx, const struct br_model *m, const struct br_flight_sample *s)
{
    (void)m;
    struct rows *r = ctx;
    if (r->n && !(s->proper_time > r->last_tau)) r->monotone = 0;
    r->last_tau = s->proper_time;
    r->n++;
    return 0;
}

/* a run from rest on the axis to the end; its report, and the model's a0 = F0 / m */
static struct br_flight_report run(const struct br_params *p, const struct br_flight_end *end,
                                   double output_dt, struct rows *rows, double *a0)
{
    struct br_flight_observer obs = {rows, take, {0}};
    struct br_flight_report r;
    CHECK(test_fly_from_rest(p, end, output_dt, &obs, &r, a0) == BR_OK, "the run starts");
    return r;
}

static void to_a_fifth_of_c(void)
{
    const struct br_params p = cap(1);
    const struct br_flight_end end = {0.2, 0, 0};
    struct rows rows = {0, 0, 1};
    double a0;
    struct br_flight_report r = run(&p, &end, 0.05, &rows, &a0);
    const double b = 0.2, u = sqrt((1 + b) / (1 - b)), T = c_light / a0;
    CHECK(r.status == BR_OK && r.criterion && !strcmp(r.criterion, "beta"),
          "the sail reaches 0.2c");
    CHECK_REL(r.last.beta, 0.2, 1e-12, "the run ends at the speed asked (bisection of the step)");
    /* 1e-9: the integrator's tolerance 1e-10 per step (in units of c / a0 for the time and
     * distance, of rapidity for the speed) over some thousands of steps, which mostly cancel */
    CHECK_REL(r.last.time, T * (u * u * u + 3 * u - 4) / 6, 1e-9,
              "lab time to 0.2c: (c / a0)(u^3 + 3u - 4) / 6");
    CHECK_NEAR(r.last.time / T, 2 * 0.12595, 2 * 0.5e-5,
               "a0 t / c at 0.2c: 2 x 0.12595 (to half a unit of its last printed digit)");
    CHECK_REL(r.last.distance, c_light * T * (u - 1) * (u - 1) * (u + 2) / 6, 1e-9,
              "distance to 0.2c: c^2 (u - 1)^2 (u + 2) / (6 a0)");
    CHECK_REL(r.last.proper_time, T * (u * u - 1) / 2, 1e-9,
              "proper time to 0.2c: (c / a0)(u^2 - 1) / 2");
    CHECK_REL(r.last.gamma, 1 / sqrt(1 - 0.04), 1e-12, "gamma at 0.2c");
    CHECK(rows.n >= 2 && rows.monotone, "rows in proper time order");
    /* it rides the axis: the rounding's offsets stay at the rounding's scale */
    CHECK(r.offset_max < 1e-9 && r.tilt_max < 1e-9, "on the axis, untilted, all the way");
}

static void classical(void)
{
    /* relativity off, to a distance: beta = a0 t / c and x = a0 t^2 / 2, tau = t */
    const struct br_params p = cap(0);
    const struct br_flight_end far = {0, 1e7, 0};
    struct rows rows = {0, 0, 1};
    double a0;
    struct br_flight_report r = run(&p, &far, 0.05, &rows, &a0);
    const double t = sqrt(2 * 1e7 / a0);
    CHECK(r.criterion && !strcmp(r.criterion, "distance"), "classical: the run ends at 1e7 m");
    CHECK_REL(r.last.distance, 1e7, 1e-12, "classical: at the distance asked");
    CHECK_REL(r.last.time, t, 1e-9, "classical: t = sqrt(2 x / a0)");
    CHECK_REL(r.last.beta, a0 * t / c_light, 1e-9, "classical: beta = a0 t / c");
    CHECK_REL(r.last.proper_time, r.last.time, 1e-12, "classical: tau = t");
    CHECK(r.last.gamma == 1, "classical: gamma 1");
}

static void temperature(void)
{
    /* a uniform absorber with alpha = 1e-5, eps_f = eps_b = 0.1 under 10 GW/m^2 sits at
     * 1723 K: T = (alpha I / (sigma (eps_f + eps_b)))^(1/4) */
    struct br_params p = disc(1.0 - 1e-5);
    p.emissivity[0] = p.emissivity[1] = 0.1;
    const struct br_flight_end end = {0, 0, 1.0};
    struct rows rows = {0, 0, 1};
    double a0;
    struct br_flight_report r = run(&p, &end, 0.5, &rows, &a0);
    const double T = pow(1e-5 * 1e10 / (5.670374419e-8 * 0.2), 0.25);
    CHECK_NEAR(T, 1723.0, 0.5, "the closed form: 1723 K");
    /* 1e-10: alpha = 1 - (1 - 1e-5) is 1e-5 to 7e-12 */
    CHECK_REL(r.peak_temperature, T, 1e-10, "the hottest element of the run at 1723 K");
    /* a limit below it ends the run at its start, overheated */
    p.max_temperature = 1700;
    rows = (struct rows){0, 0, 1};
    r = run(&p, &end, 0.5, &rows, &a0);
    CHECK(r.status == BR_OVERHEATED && !strcmp(r.criterion, "max_temperature"),
          "max_temperature 1700 K: overheated");
    CHECK(r.samples == 1, "overheated at the first row");
}

/* the light's bookkeeping in the lab against the sail's: a flat perfect mirror square on to a
 * uniform beam of intensity I, receding at beta, meets the light at the rate I A (1 - beta) and
 * sends it back with the energy and momentum of each photon times (1 - beta)/(1 + beta), so the
 * light gives up momentum (I A / c)(1 - beta)(1 + D^2) and energy I A (1 - beta)(1 - D^2) per lab
 * second. Integrated over the run (Simpson's rule on the rows, at equal proper times, dt =
 * gamma dtau) they must equal the sail's gamma m beta c and (gamma - 1) m c^2: what the run
 * computes from each element's rest frame and Lorentz transforms, checked in the lab's photon
 * picture. The flat mirror is not stable (the rounding of its torque tilts it): the beam is made
 * so wide that it does not matter, and the tilt it reaches costs 1 - cos(tilt), under 1e-10 */
static double simpson(const double *f, long n, double h)
{
    if (n % 2 == 0) n--; /* an odd number of rows */
    double s = f[0] + f[n - 1];
    for (long i = 1; i < n - 1; i++) s += (i % 2 ? 4 : 2) * f[i];
    return s * h / 3;
}

struct ledger {
    long n;
    double *tau, *beta, *gamma;
};

static int book(void *ctx, const struct br_model *m, const struct br_flight_sample *s)
{
    (void)m;
    struct ledger *l = ctx;
    if (l->n < 4001) {
        l->tau[l->n] = s->proper_time;
        l->beta[l->n] = s->beta;
        l->gamma[l->n] = s->gamma;
        l->n++;
    }
    return 0;
}

static void light_ledger(void)
{
    struct br_params p = disc(1.0);
    const double I = 1e12, R = 1e6;
    p.beam_radius = R;
    p.bound_radius = R;
    p.power_w = I * M_PI * R * R;
    p.relativity = 1;
    p.gauss_radial = 4;
    p.gauss_angular = 8;
    p.tolerance = 1e-10;
    p.max_step = 1e4;
    struct br_model *m = test_model(&p);
    struct br_initial ic = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    struct br_state s;
    br_state_from_initial(m, &ic, &s);
    struct br_mass_props mp;
    br_model_mass_props(m, BR_BODY_VEHICLE, &mp);
    const double A = M_PI * 0.11 * 0.11, mass = mp.mass;
    /* rows every dtau: about 4000 to 0.05c */
    const double a0 = br_model_acceleration(m), dtau = 0.05 * c_light / a0 / 4000;
    static double tau[4001], beta[4001], gamma_[4001];
    struct ledger l = {0, tau, beta, gamma_};
    struct br_flight_observer obs = {&l, book, {0}};
    const struct br_flight_end end = {0.05, 0, 0};
    struct br_flight_report r;
    struct br_error err = {0};
    CHECK(br_accelerate(m, &s, &end, dtau, &obs, &r, &err) == BR_OK, "the mirror's run starts");
    static double dp[4001], dE[4001];
    for (long i = 0; i < l.n; i++) {
        const double b = beta[i], D2 = (1 - b) / (1 + b);
        dp[i] = I * A / c_light * (1 - b) * (1 + D2) * gamma_[i]; /* per proper second */
        dE[i] = I * A * (1 - b) * (1 - D2) * gamma_[i];
    }
    /* the rows up to the last whole interval; the sail's momentum and energy there */
    const long n = l.n - 1; /* (the last row is the end's, off the grid) */
    const long k = n % 2 ? n - 1 : n - 2;
    const double b = beta[k], g = gamma_[k];
    printf("light's ledger to 0.05c: momentum %.2g, energy %.2g (relative)\n",
           simpson(dp, k + 1, dtau) / (g * mass * b * c_light) - 1,
           simpson(dE, k + 1, dtau) / ((g - 1) * mass * c_light * c_light) - 1);
    /* 1e-9: Simpson's error (h^4 of a smooth integrand: 1e-14) beside the run's own tolerance */
    CHECK_REL(simpson(dp, k + 1, dtau), g * mass * b * c_light, 1e-9,
              "the light's momentum given up = the sail's gamma m v");
    CHECK_REL(simpson(dE, k + 1, dtau), (g - 1) * mass * c_light * c_light, 1e-8,
              "the light's energy given up = the sail's (gamma - 1) m c^2");
    CHECK(r.tilt_max < 1e-5, "the mirror's tilt stays under 1e-5 rad");
    br_model_free(m);
}

static void bad_ends(void)
{
    const struct br_params p = cap(1);
    struct br_model *m = test_model(&p);
    struct br_state s;
    br_state_from_initial(m, NULL, &s);
    struct br_flight_report r;
    struct br_error err = {0};
    const struct br_flight_end none = {0, 0, 0}, light = {1.0, 0, 0};
    CHECK(br_accelerate(m, &s, &none, 1, NULL, &r, &err) == BR_ERR_INPUT &&
              !strcmp(err.field, "end"),
          "no end: refused, naming the end");
    CHECK(br_accelerate(m, &s, &light, 1, NULL, &r, &err) == BR_ERR_INPUT,
          "an end at the speed of light: refused");
    const struct br_flight_end ok = {0.1, 0, 0};
    CHECK(br_accelerate(m, &s, &ok, 0, NULL, &r, &err) == BR_ERR_INPUT &&
              !strcmp(err.field, "output_dt"),
          "no output interval: refused");
    br_model_free(m);
}

int main(void)
{
    to_a_fifth_of_c();
    classical();
    temperature();
    light_ledger();
    bad_ends();
    return check_summary();
}
