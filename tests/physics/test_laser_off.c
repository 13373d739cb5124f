/* the acceleration run's laser going off and its power ramp (docs/beams.md, the acceleration
 * run) against the 1-D mission calculator and the exact laws.
 *
 * The sail is test_flight's Popova-stable cap on a narrow Gaussian beam, so that it rides the
 * axis; its optics do not depend on the wavelength, so its thrust falls as F0 (1 - beta) /
 * (1 + beta) and the 1-D run of a perfect mirror under a constant beam of the same a0 = F0 / m
 * is the same flight. The 1-D calculator's laser_off means what the 3-D run's does: the lab time,
 * distance or speed at which the light stops reaching the sail.
 *
 * Tolerances: the 3-D run's integrator keeps an absolute error of `tolerance` (1e-10) a step in
 * the rapidity and in the lab time and travel in units of c / a0 and c^2 / a0; the 1-D run's is
 * 1e-13 relative. Over N steps the 3-D run's error is at most N x 1e-10 in those units, so a
 * quantity of size q (in them) is good to N x 1e-10 / q relative: the bound each check derives
 * from the run's own step count.
 *
 * After the laser is off nothing pushes: the rapidity's derivative is exactly 0, so beta is the
 * same number in every row, the distance grows as beta c dt and the proper time as dt / gamma,
 * to the rounding of the sums (1e-12).
 *
 * The ramp: with the power's share r(t), d phi / dt = (a0 / c) r e^(-2 phi) / cosh phi, so
 * (u^3 + 3u - 4) / 6 = (a0 / c) R(t), u = e^phi, R = int_0^t r: t^2 / (2T) for the linear ramp,
 * t / 2 - (T / 2 pi) sin(pi t / T) for the smooth one, and T / 2 for both at the ramp's end. The
 * distance is the quadrature of c tanh(phi(t)) (Simpson's rule on 4000 intervals). */
#include <string.h>

#include "beamrider.h"
#include "check.h"

static const double c_light = 299792458.0;

static struct br_params cap(void)
{
    struct br_params p = br_params_default();
    br_params_set(&p, "shape", "sphere", NULL);
    p.curvature_radius = 0.3;
    br_params_set(&p, "beam", "gaussian", NULL);
    p.beam_waist = 0.05;
    br_params_set(&p, "frame", "free", NULL);
    br_params_set(&p, "power", "1e8", NULL); /* MW: a0 near 1e7 g */
    br_params_set_value(&p, "mast_length", 0.6, NULL);
    p.relativity = 1;
    p.max_step = 1e4;
    p.tolerance = 1e-10;
    return p;
}

struct coast {
    long n;              /* rows after the laser went off (the row there included) */
    double t0, x0, tau0; /* the row at the laser going off */
    double beta0;
    double worst_beta, worst_x, worst_tau; /* the coasting laws' worst relative misses */
    int on_rows;
};

static int take(void *ctx, const struct br_model *m, const struct br_flight_sample *s)
{
    (void)m;
    struct coast *c = ctx;
    if (s->thrust != 0 || s->incident != 0) return 0; /* (the laser on) */
    if (!c->n) {
        c->t0 = s->time, c->x0 = s->distance, c->tau0 = s->proper_time, c->beta0 = s->beta;
    } else if (s->time > c->t0) {
        const double dt = s->time - c->t0;
        c->worst_beta = fmax(c->worst_beta, fabs(s->beta - c->beta0));
        c->worst_x = fmax(c->worst_x,
                          fabs(s->distance - c->x0 - c->beta0 * c_light * dt) / s->distance);
        c->worst_tau = fmax(c->worst_tau, fabs((s->proper_time - c->tau0) * s->gamma / dt - 1));
    }
    c->n++;
    return 0;
}

/* the 3-D run of p from rest on the axis to `end`; the report, a0 and the coasting rows */
static struct br_flight_report fly(const struct br_params *p, const struct br_flight_end *end,
                                   double every, struct coast *coast, double *a0)
{
    memset(coast, 0, sizeof *coast);
    struct br_flight_observer obs = {coast, take, {0}};
    struct br_flight_report r;
    CHECK(test_fly_from_rest(p, end, every, &obs, &r, a0) == BR_OK, "the 3-D run starts");
    return r;
}

/* the 1-D run of a perfect mirror of 1 kg under a constant beam giving the same a0 */
static struct br_mission_result axial(double a0, enum br_mission_limit off, double off_at,
                                      enum br_mission_limit end, double end_at, double ramp,
                                      int smooth)
{
    struct br_mission_params q;
    br_mission_defaults(&q);
    q.sail_mass = 1;
    q.sail_size = 1;
    q.power = a0 * c_light / 2;
    q.wavelength = 1.064e-6;
    q.beam = BR_MISSION_CONSTANT;
    q.laser_off = off;
    q.laser_off_at = off_at;
    q.end = end;
    q.end_at = end_at;
    q.ramp_time = ramp;
    q.ramp_smooth = smooth;
    struct br_mission_result r;
    struct br_error err = {0};
    CHECK(br_mission_run(&q, NULL, NULL, &r, &err) == BR_OK, "the 1-D run");
    return r;
}

/* a 3-D point against the 1-D one: time, distance, proper time and speed, each to the bound
 * of N steps of 1e-10 in the run's units (time c / a0, distance c^2 / a0, rapidity) */
static void same_point(const char *what, const struct br_flight_sample *s,
                       const struct br_mission_point *q, long steps, double a0)
{
    const double T = c_light / a0, L = c_light * T, e = (double)steps * 1e-10;
    char label[160];
    printf("%s (%ld steps): t %.2g, x %.2g, tau %.2g, beta %.2g (relative; bound %.2g %.2g "
           "%.2g %.2g)\n",
           what, steps, s->time / q->t - 1, s->distance / q->x - 1, s->proper_time / q->tau - 1,
           s->beta / q->beta - 1, e * T / q->t, e * L / q->x, e * T / q->tau, e / q->beta);
    snprintf(label, sizeof label, "%s: lab time as the 1-D calculator's", what);
    CHECK_REL(s->time, q->t, e * T / q->t, label);
    snprintf(label, sizeof label, "%s: distance as the 1-D calculator's", what);
    CHECK_REL(s->distance, q->x, e * L / q->x, label);
    snprintf(label, sizeof label, "%s: proper time as the 1-D calculator's", what);
    CHECK_REL(s->proper_time, q->tau, e * T / q->tau, label);
    snprintf(label, sizeof label, "%s: speed as the 1-D calculator's", what);
    CHECK_REL(s->beta, q->beta, e / q->beta, label);
}

static void coasting_laws(const char *what, const struct coast *c)
{
    char label[160];
    printf("%s: %ld coasting rows, beta moved %.2g, x - beta c dt %.2g, tau gamma / dt - 1 %.2g\n",
           what, c->n, c->worst_beta, c->worst_x, c->worst_tau);
    snprintf(label, sizeof label, "%s: rows after the laser is off", what);
    CHECK(c->n >= 10, label);
    snprintf(label, sizeof label, "%s: beta constant once the laser is off", what);
    CHECK(c->worst_beta == 0, label);
    snprintf(label, sizeof label, "%s: distance grows as beta c dt (1e-12: rounding)", what);
    CHECK(c->worst_x < 1e-12, label);
    snprintf(label, sizeof label, "%s: proper time grows as dt / gamma (1e-12: rounding)", what);
    CHECK(c->worst_tau < 1e-12, label);
}

/* off at a speed, on to a lab time */
static void off_at_speed(void)
{
    struct br_params p = cap();
    p.laser_off_beta = 0.1;
    double a0;
    struct coast c;
    struct br_flight_end end = {0, 0, 0};
    /* the end: twice the 1-D run's time to 0.1c */
    struct br_params q = cap();
    struct br_model *m = test_model(&q);
    a0 = br_model_acceleration(m);
    br_model_free(m);
    const double u = sqrt(1.1 / 0.9), t_off = c_light / a0 * (u * u * u + 3 * u - 4) / 6;
    end.time = 2 * t_off;
    struct br_flight_report r = fly(&p, &end, t_off / 100, &c, &a0);
    CHECK(r.status == BR_OK && !strcmp(r.criterion, "time") && r.laser_went_off,
          "off at 0.1c: the laser went off, the run ended at its time");
    CHECK_REL(r.at_off.beta, 0.1, 1e-12, "off at 0.1c: at the speed asked (bisection)");
    struct br_mission_result q1 = axial(a0, BR_MISSION_BETA, 0.1, BR_MISSION_TIME, end.time, 0, 0);
    CHECK(q1.laser_went_off && q1.ending == BR_MISSION_ENDED_AT_LIMIT, "1-D: off, then the end");
    same_point("off at 0.1c: the laser going off", &r.at_off, &q1.at_off, r.steps, a0);
    same_point("off at 0.1c: the end", &r.last, &q1.end, r.steps, a0);
    coasting_laws("off at 0.1c", &c);
}

/* off at a distance, on to a distance */
static void off_at_distance(void)
{
    struct br_params p = cap();
    struct br_model *m = test_model(&p);
    const double a0_ = br_model_acceleration(m);
    br_model_free(m);
    const double L = c_light * c_light / a0_;
    p.laser_off_distance = 0.01 * L;
    struct br_flight_end end = {0, 0.05 * L, 0};
    double a0;
    struct coast c;
    struct br_flight_report r = fly(&p, &end, 0.01 * c_light / a0_, &c, &a0);
    CHECK(r.status == BR_OK && !strcmp(r.criterion, "distance") && r.laser_went_off,
          "off at 0.01 c^2/a0: the laser went off, the run ended at 0.05 c^2/a0");
    CHECK_REL(r.at_off.distance, 0.01 * L, 1e-12, "off at a distance: there (bisection)");
    struct br_mission_result q = axial(a0, BR_MISSION_DISTANCE, 0.01 * L, BR_MISSION_DISTANCE,
                                       0.05 * L, 0, 0);
    same_point("off at a distance: the laser going off", &r.at_off, &q.at_off, r.steps, a0);
    same_point("off at a distance: the end", &r.last, &q.end, r.steps, a0);
    coasting_laws("off at a distance", &c);
}

/* off at a time below the only end, a speed: out of reach, at once, as the 1-D run's "short" */
static void off_short(void)
{
    struct br_params p = cap();
    struct br_model *m = test_model(&p);
    const double a0_ = br_model_acceleration(m);
    br_model_free(m);
    p.laser_off_time = 0.2 * c_light / a0_;
    struct br_flight_end end = {0.5, 0, 0};
    double a0;
    struct coast c;
    struct br_flight_report r = fly(&p, &end, 0.01 * c_light / a0_, &c, &a0);
    CHECK(r.status == BR_STALLED && !strcmp(r.criterion, "speed out of reach") &&
              r.laser_went_off,
          "off below the only end's speed: stalled, speed out of reach");
    CHECK(r.last.time == r.at_off.time, "... ended where the laser went off");
    struct br_mission_result q = axial(a0, BR_MISSION_TIME, p.laser_off_time, BR_MISSION_BETA,
                                       0.5, 0, 0);
    CHECK(q.ending == BR_MISSION_ENDED_SHORT, "1-D: ended short");
    same_point("off at a time, short of 0.5c", &r.at_off, &q.at_off, r.steps, a0);
}

/* u from (u^3 + 3u - 4) / 6 = g */
static double u_of(double g)
{
    double u = 1 + g;
    for (int k = 0; k < 60; k++) u -= (u * u * u + 3 * u - 4 - 6 * g) / (3 * u * u + 3);
    return u;
}

static double ramp_integral(double t, double T, int smooth)
{
    if (t >= T) return t - T / 2;
    return smooth ? t / 2 - T / (2 * M_PI) * sin(M_PI * t / T) : t * t / (2 * T);
}

static void ramp(int smooth)
{
    const char *what = smooth ? "smooth ramp" : "linear ramp";
    struct br_params p = cap();
    struct br_model *m = test_model(&p);
    const double a0_ = br_model_acceleration(m);
    br_model_free(m);
    const double T = 0.3 * c_light / a0_;
    p.power_ramp_time = T;
    p.power_ramp = smooth ? BR_RAMP_SMOOTH : BR_RAMP_LINEAR;
    double a0;
    struct coast c;
    /* to the ramp's end: the closed form of the speed, the quadrature of the distance */
    struct br_flight_end end = {0, 0, T};
    struct br_flight_report r = fly(&p, &end, T / 100, &c, &a0);
    const double u = u_of(a0 * T / (2 * c_light)), beta = (u * u - 1) / (u * u + 1);
    double x = 0;
    const int N = 4000;
    for (int k = 0; k <= N; k++) {
        const double uk = u_of(a0 / c_light * ramp_integral(T * k / N, T, smooth));
        x += (k == 0 || k == N ? 1 : k % 2 ? 4 : 2) * c_light * (uk * uk - 1) / (uk * uk + 1);
    }
    x *= T / N / 3;
    const double e = (double)r.steps * 1e-10;
    printf("%s to its end (%ld steps): beta %.2g, x %.2g (relative)\n", what, r.steps,
           r.last.beta / beta - 1, r.last.distance / x - 1);
    char label[160];
    snprintf(label, sizeof label, "%s: beta at its end, (u^3 + 3u - 4)/6 = a0 T / (2c)", what);
    CHECK_REL(r.last.beta, beta, e / beta, label);
    snprintf(label, sizeof label, "%s: distance at its end, the quadrature of c beta", what);
    CHECK_REL(r.last.distance, x, e * c_light * c_light / a0 / x + 1e-12, label);
    /* on past the ramp to 3T: the 1-D calculator's ramp */
    end.time = 3 * T;
    r = fly(&p, &end, T / 100, &c, &a0);
    struct br_mission_result q = axial(a0, BR_MISSION_NONE, 0, BR_MISSION_TIME, 3 * T, T, smooth);
    snprintf(label, sizeof label, "%s, then full power: the end", what);
    same_point(label, &r.last, &q.end, r.steps, a0);
    /* and the 1-D run's own speed at the ramp's end on the closed form (1e-12: its 1e-13 a
     * step) */
    q = axial(a0, BR_MISSION_NONE, 0, BR_MISSION_TIME, T, T, smooth);
    snprintf(label, sizeof label, "%s: the 1-D run's speed at the ramp's end, closed form", what);
    CHECK_REL(q.end.beta, beta, 1e-12, label);
}

static void refused(void)
{
    struct br_params p = cap();
    struct br_error err = {0};
    p.laser_off_beta = 1.0;
    CHECK(br_params_check(&p, &err) == BR_ERR_INPUT && !strcmp(err.field, "laser_off_beta"),
          "laser_off_beta 1: refused, named");
    p = cap();
    p.power_ramp_time = -1;
    CHECK(br_params_check(&p, &err) == BR_ERR_INPUT && !strcmp(err.field, "power_ramp_time"),
          "a negative ramp: refused, named");
    p = cap();
    char why[400];
    CHECK(!br_param_no_effect(&p, "laser_off_time", why, sizeof why),
          "free flight: laser_off_time takes effect");
    CHECK(br_param_no_effect(&p, "power_ramp", why, sizeof why),
          "no ramp time: power_ramp does nothing");
    p.frame = BR_FRAME_LEVITATION;
    CHECK(br_param_no_effect(&p, "laser_off_time", why, sizeof why) &&
              br_param_no_effect(&p, "power_ramp_time", why, sizeof why),
          "levitation: the laser's limits and ramp do nothing");
}

int main(void)
{
    off_at_speed();
    off_at_distance();
    off_short();
    ramp(0);
    ramp(1);
    refused();
    return check_summary();
}
