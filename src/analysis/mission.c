/* the 1-D mission: a sail held on the beam axis, accelerated from rest (docs/mission.md)
 *
 * In units of the acceleration a0 = (2 R + A) P / (m c) - time c / a0, length c^2 / a0 - with
 * f the share of P on the sail and phi the rapidity (beta = tanh phi, gamma = cosh phi, and
 * (1 - beta) / (1 + beta) = exp(-2 phi)), the relativistic equations are
 *     dphi/ds = f exp(-2 phi) / cosh phi,   dX/ds = tanh phi,   dT/ds = 1 / cosh phi
 * and the classical ones, b = v / c,
 *     db/ds = f,   dX/ds = b,   dT/ds = 1.
 * Events (L0, the laser going off, the end) at a distance or a speed are found inside the step
 * that crossed them by single rk8pd steps from its start, so that no step straddles the change
 * of the force law. */
#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/error.h"
#include "core/gsl_quiet.h"
#include "analysis/ramp.h"

#define LIGHT_SPEED 299792458.0 /* m/s */
#define ABSOLUTE_FLOOR 1e-30    /* the integrator's absolute tolerance, scaled units: no more
                                 * than a floor under the relative one at the start from 0 */

enum { X, RAPIDITY, PROPER, NSTATE }; /* the state; RAPIDITY is v / c in a classical run */

void br_mission_defaults(struct br_mission_params *p)
{
    memset(p, 0, sizeof *p);
    p->reflectance = 1.0;
    p->alpha = 1.0;
    p->beam = BR_MISSION_CAPTURE;
    p->m2 = 1.0;
    p->laser_off = BR_MISSION_NONE;
    p->end = BR_MISSION_NONE;
    p->settled = 1e-12;
    p->tolerance = 1e-13;
}

double br_mission_sail_area(const struct br_mission_params *p)
{
    return p->sail_disc ? M_PI * p->sail_size * p->sail_size / 4 : p->sail_size * p->sail_size;
}

/* ---- inputs --------------------------------------------------------------------------------- */

static int positive(double v) { return isfinite(v) && v > 0; }

static enum br_status check_limit(enum br_mission_limit kind, double at, int classical,
                                  const char *field, struct br_error *err)
{
    switch (kind) {
    case BR_MISSION_NONE:
        return BR_OK;
    case BR_MISSION_TIME:
    case BR_MISSION_DISTANCE:
        if (!positive(at))
            return br_fail(err, BR_ERR_INPUT, field, "a time or distance above 0, got %g", at);
        return BR_OK;
    case BR_MISSION_BETA:
        if (!(at > 0 && at < 1))
            return br_fail(err, BR_ERR_INPUT, field,
                           "a speed between 0 and 1 (a fraction of c, below c%s), got %g",
                           classical ? " even classically" : "", at);
        return BR_OK;
    }
    return br_fail(err, BR_ERR_INPUT, field, "not a kind of limit (%d)", (int)kind);
}

static enum br_status check_params(const struct br_mission_params *p, struct br_error *err)
{
    if (!(isfinite(p->sail_mass) && p->sail_mass >= 0))
        return br_fail(err, BR_ERR_INPUT, "sail_mass", "a mass of 0 kg or more, got %g",
                       p->sail_mass);
    if (!(isfinite(p->payload_mass) && p->payload_mass >= 0))
        return br_fail(err, BR_ERR_INPUT, "payload_mass", "a mass of 0 kg or more, got %g",
                       p->payload_mass);
    if (!(p->sail_mass + p->payload_mass > 0))
        return br_fail(err, BR_ERR_INPUT, "payload_mass",
                       "the sail and payload together weigh nothing: no acceleration is defined");
    if (!positive(p->sail_size))
        return br_fail(err, BR_ERR_INPUT, "sail_size", "a size above 0 m, got %g", p->sail_size);
    if (p->sail_disc != 0 && p->sail_disc != 1)
        return br_fail(err, BR_ERR_INPUT, "sail_disc", "0 (a square) or 1 (a disc), got %d",
                       p->sail_disc);
    if (!(p->reflectance >= 0 && p->reflectance <= 1))
        return br_fail(err, BR_ERR_INPUT, "reflectance", "0 to 1, got %g", p->reflectance);
    if (!(p->absorptance >= 0 && p->absorptance <= 1 - p->reflectance + 1e-15))
        return br_fail(err, BR_ERR_INPUT, "absorptance", "0 to 1 - reflectance (%g), got %g",
                       1 - p->reflectance, p->absorptance);
    if (!(2 * p->reflectance + p->absorptance > 0))
        return br_fail(err, BR_ERR_INPUT, "reflectance",
                       "a sail that neither reflects nor absorbs feels no force");
    if (!positive(p->power))
        return br_fail(err, BR_ERR_INPUT, "power", "a power above 0 W, got %g", p->power);
    if (!positive(p->wavelength))
        return br_fail(err, BR_ERR_INPUT, "wavelength", "a wavelength above 0 m, got %g",
                       p->wavelength);
    /* (the capture beam is made of L0 = d D / (2 lambda alpha); the others report it when the
     * array is given) */
    int capture = p->beam == BR_MISSION_CAPTURE;
    if (capture ? !positive(p->array_size) : !(isfinite(p->array_size) && p->array_size >= 0))
        return br_fail(err, BR_ERR_INPUT, "array_size", "a size above 0 m%s, got %g",
                       capture ? "" : " (or 0: no L0)", p->array_size);
    if (capture ? !positive(p->alpha) : !(isfinite(p->alpha) && p->alpha >= 0))
        return br_fail(err, BR_ERR_INPUT, "alpha",
                       "a diffraction factor above 0 (1 square, 1.22 circular), got %g",
                       p->alpha);
    if (p->beam == BR_MISSION_GAUSSIAN) {
        if (!positive(p->waist))
            return br_fail(err, BR_ERR_INPUT, "waist", "a waist radius above 0 m, got %g",
                           p->waist);
        if (!(isfinite(p->m2) && p->m2 >= 1))
            return br_fail(err, BR_ERR_INPUT, "m2", "a beam quality M^2 of 1 or more, got %g",
                           p->m2);
    } else if (p->beam != BR_MISSION_CAPTURE && p->beam != BR_MISSION_CONSTANT) {
        return br_fail(err, BR_ERR_INPUT, "beam", "not a beam model (%d)", (int)p->beam);
    }
    enum br_status s = check_limit(p->laser_off, p->laser_off_at, p->classical, "laser_off_at",
                                   err);
    if (s) return s;
    if ((s = check_limit(p->end, p->end_at, p->classical, "end_at", err))) return s;
    if (p->end == BR_MISSION_NONE && p->beam == BR_MISSION_CONSTANT &&
        p->laser_off == BR_MISSION_NONE)
        return br_fail(err, BR_ERR_INPUT, "end",
                       "under a constant beam that never goes off the speed never settles: "
                       "end at a time, distance or speed, or turn the laser off");
    if (!positive(p->settled) || p->settled >= 1)
        return br_fail(err, BR_ERR_INPUT, "settled", "a relative bound between 0 and 1, got %g",
                       p->settled);
    if (!(p->max_distance == 0 || positive(p->max_distance)))
        return br_fail(err, BR_ERR_INPUT, "max_distance", "0 (the default) or above 0 m, got %g",
                       p->max_distance);
    if (!(isfinite(p->ramp_time) && p->ramp_time >= 0))
        return br_fail(err, BR_ERR_INPUT, "ramp_time",
                       "a lab time of 0 s (no ramp) or more, got %g", p->ramp_time);
    if (p->ramp_smooth != 0 && p->ramp_smooth != 1)
        return br_fail(err, BR_ERR_INPUT, "ramp_smooth", "0 (linear) or 1 (smooth), got %d",
                       p->ramp_smooth);
    if (!positive(p->tolerance) || p->tolerance >= 1e-3)
        return br_fail(err, BR_ERR_INPUT, "tolerance", "a relative tolerance in (0, 1e-3), got %g",
                       p->tolerance);
    return BR_OK;
}

/* ---- the equations -------------------------------------------------------------------------- */

struct mission {
    const struct br_mission_params *p;
    double mass, a0;
    double length, time;  /* the units: c^2 / a0 (m), c / a0 (s) */
    double l0;            /* scaled */
    double rayleigh;      /* zR, scaled (Gaussian) */
    double waist;         /* w0, scaled */
    double half_size;     /* D / 2, scaled */
    double ramp;          /* the ramp's duration, scaled (0: none) */
    int laser_on;
};

/* the share of P on the sail at scaled distance x while the laser is on, full power */
static double beam_share(const struct mission *m, double x)
{
    if (!m->laser_on) return 0;
    switch (m->p->beam) {
    case BR_MISSION_CONSTANT:
        return 1;
    case BR_MISSION_GAUSSIAN: {
        double z = x / m->rayleigh;
        double w2 = m->waist * m->waist * (1 + z * z);
        double a = m->half_size;
        if (m->p->sail_disc) return -expm1(-2 * a * a / w2);
        double e = erf(sqrt(2.0) * a / sqrt(w2));
        return e * e;
    }
    case BR_MISSION_CAPTURE:
    default:
        return x <= m->l0 ? 1 : (m->l0 / x) * (m->l0 / x);
    }
}

/* the share of P on the sail at scaled time s and distance x: the beam's, times the ramp's */
static double power_share(const struct mission *m, double s, double x)
{
    return beam_share(m, x) * br_ramp_share(s, m->ramp, m->p->ramp_smooth);
}

static int equations(double s, const double y[], double dy[], void *params)
{
    const struct mission *m = params;
    double f = power_share(m, s, y[X]);
    if (m->p->classical) {
        dy[RAPIDITY] = f;
        dy[X] = y[RAPIDITY];
        dy[PROPER] = 1;
    } else {
        double ch = cosh(y[RAPIDITY]);
        dy[RAPIDITY] = f * exp(-2 * y[RAPIDITY]) / ch;
        dy[X] = tanh(y[RAPIDITY]);
        dy[PROPER] = 1 / ch;
    }
    return GSL_SUCCESS;
}

static double beta_of(const struct mission *m, const double *y)
{
    return m->p->classical ? y[RAPIDITY] : tanh(y[RAPIDITY]);
}

static struct br_mission_point point_of(const struct mission *m, double s, const double *y)
{
    double beta = beta_of(m, y);
    return (struct br_mission_point){
        .t = s * m->time,
        .x = y[X] * m->length,
        .tau = y[PROPER] * m->time,
        .beta = beta,
        .gamma = m->p->classical ? 1 : cosh(y[RAPIDITY]),
    };
}

static struct br_mission_row row_of(const struct mission *m, double s, const double *y)
{
    struct br_mission_row r = {.at = point_of(m, s, y)};
    r.power_on_sail = m->p->power * power_share(m, s, y[X]);
    double doppler = m->p->classical ? 1 : exp(-2 * y[RAPIDITY]);
    r.thrust = r.power_on_sail / LIGHT_SPEED * (2 * m->p->reflectance + m->p->absorptance)
               * doppler;
    return r;
}

/* ---- events --------------------------------------------------------------------------------- */

/* an event: L0, the laser going off, the end, the farthest distance */
struct event {
    enum br_mission_limit kind;
    double at;  /* scaled time or distance, or the speed's rapidity (classical: v / c) */
    int done;
};

/* an event's value, rising through 0 when it happens; NaN for a time event (the step stops at
 * it) or none */
static double event_value(const struct mission *m, const struct event *e, const double *y)
{
    (void)m;
    switch (e->kind) {
    case BR_MISSION_DISTANCE:
        return y[X] - e->at;
    case BR_MISSION_BETA:
        return y[RAPIDITY] - e->at;
    default:
        return NAN;
    }
}

static struct event event_from(const struct mission *m, enum br_mission_limit kind, double at)
{
    struct event e = {.kind = kind, .at = NAN};
    if (kind == BR_MISSION_TIME) e.at = at / m->time;
    else if (kind == BR_MISSION_DISTANCE) e.at = at / m->length;
    else if (kind == BR_MISSION_BETA) e.at = m->p->classical ? at : atanh(at);
    else e.done = 1;
    return e;
}

/* The time in (s0, s1] at which event e happens (g rising through 0), the state there in y:
 * from y0 at s0 by one rk8pd step of the length wanted each time (no longer than the step that
 * was accepted, so no less accurate), the length by the secant method kept in its bracket
 * (Illinois). The state returned is the bracket's later end, where the event has happened. */
static int locate(struct mission *m, gsl_odeiv2_step *step, gsl_odeiv2_system *sys,
                  const struct event *e, double s0, const double *y0, double s1,
                  const double *y1, double *s_at, double *y)
{
    double a = 0, b = s1 - s0;
    double ga = event_value(m, e, y0), gb = event_value(m, e, y1);
    double yerr[NSTATE], yh[NSTATE];
    memcpy(y, y1, sizeof *y * NSTATE);
    int side = 0;
    for (int it = 0; it < 100 && gb > 0 && b - a > 4 * DBL_EPSILON * (s0 + b); it++) {
        double h = (a * gb - b * ga) / (gb - ga);
        if (!(h > a && h < b)) h = 0.5 * (a + b);
        memcpy(yh, y0, sizeof yh);
        gsl_odeiv2_step_reset(step);
        if (gsl_odeiv2_step_apply(step, s0, h, yh, yerr, NULL, NULL, sys) != GSL_SUCCESS)
            return -1;
        double g = event_value(m, e, yh);
        if (g < 0) {
            a = h;
            ga = g;
            if (side == -1) gb /= 2;
            side = -1;
        } else {
            b = h;
            gb = g;
            memcpy(y, yh, sizeof yh);
            if (side == 1) ga /= 2;
            side = 1;
        }
    }
    *s_at = s0 + b;
    return 0;
}

/* A bound on the relative speed still to gain past scaled distance x, the laser on for ever
 * and the beam falling as 1 / x^2 (the capture beam past L0, the Gaussian beam once wider than
 * the sail): the work still to come is below f x (times the Doppler factor, which only falls),
 * d gamma = that work, and d beta / beta = d gamma / (gamma^3 beta^2) (classical: d(b^2/2)). */
static double still_to_gain(const struct mission *m, const double *y)
{
    double f = beam_share(m, y[X]);
    if (f == 0) return 0;
    double work = f * y[X];
    if (m->p->classical) return work / (y[RAPIDITY] * y[RAPIDITY]);
    double g = cosh(y[RAPIDITY]), gb = sinh(y[RAPIDITY]);
    return work * exp(-2 * y[RAPIDITY]) / (g * gb * gb);
}

/* the beam falls as 1 / x^2 from here on (for the settling test) */
static int far_field(const struct mission *m, double x)
{
    if (m->p->beam == BR_MISSION_CAPTURE) return x > m->l0;
    if (m->p->beam == BR_MISSION_GAUSSIAN) {
        double z = x / m->rayleigh;
        return z > 10 && m->waist * z > 10 * m->half_size;
    }
    return 0;
}

/* ---- the run -------------------------------------------------------------------------------- */

static int emit(br_mission_row_fn row, void *ctx, const struct mission *m, double s,
                const double *y)
{
    if (!row) return 0;
    struct br_mission_row r = row_of(m, s, y);
    return row(ctx, &r);
}

enum br_status br_mission_run(const struct br_mission_params *p, br_mission_row_fn row, void *ctx,
                              struct br_mission_result *out, struct br_error *err)
{
    if (!p || !out) return br_fail(err, BR_ERR_INPUT, "mission", "no parameters or no result");
    memset(out, 0, sizeof *out);
    enum br_status st = check_params(p, err);
    if (st) return st;

    struct mission m = {.p = p, .laser_on = 1};
    m.mass = p->sail_mass + p->payload_mass;
    m.a0 = (2 * p->reflectance + p->absorptance) * p->power / (m.mass * LIGHT_SPEED);
    m.length = LIGHT_SPEED * LIGHT_SPEED / m.a0;
    m.time = LIGHT_SPEED / m.a0;
    double l0 = p->array_size > 0 && p->alpha > 0
                    ? p->array_size * p->sail_size / (2 * p->wavelength * p->alpha) : 0;
    m.l0 = l0 / m.length;
    m.half_size = 0.5 * p->sail_size / m.length;
    m.ramp = p->ramp_time / m.time;
    if (p->beam == BR_MISSION_GAUSSIAN) {
        m.waist = p->waist / m.length;
        m.rayleigh = M_PI * p->waist * p->waist / (p->m2 * p->wavelength) / m.length;
    }
    out->mass = m.mass;
    out->a0 = m.a0;
    out->l0 = l0;

    double far = p->max_distance > 0 ? p->max_distance / m.length
                 : p->beam == BR_MISSION_GAUSSIAN ? 1e15 * m.rayleigh
                 : m.l0 > 0 ? 1e15 * m.l0 : INFINITY;
    struct event at_l0 = {.kind = BR_MISSION_DISTANCE, .at = m.l0, .done = !(m.l0 > 0)};
    struct event off = event_from(&m, p->laser_off, p->laser_off_at);
    struct event end = event_from(&m, p->end, p->end_at);
    struct event farthest = {.kind = BR_MISSION_DISTANCE, .at = far};

    gsl_odeiv2_system sys = {equations, NULL, NSTATE, &m};
    br_gsl_quiet_begin();
    gsl_odeiv2_step *step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, NSTATE);
    gsl_odeiv2_step *finder = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, NSTATE);
    gsl_odeiv2_control *control = gsl_odeiv2_control_standard_new(ABSOLUTE_FLOOR, p->tolerance,
                                                                  1.0, 0.0);
    gsl_odeiv2_evolve *evolve = gsl_odeiv2_evolve_alloc(NSTATE);
    if (!step || !finder || !control || !evolve) {
        st = br_fail(err, BR_ERR_NOMEM, "mission", "no memory for the integrator");
        goto done;
    }

    double s = 0, y[NSTATE] = {0, 0, 0};
    /* the first step: a small share of the time to L0 (or to the Rayleigh range, or 1) */
    double h = 1e-3 * fmin(sqrt(2 * (m.l0 > 0 ? m.l0 : 1)), 1.0);
    if (p->beam == BR_MISSION_GAUSSIAN) h = 1e-3 * fmin(sqrt(2 * m.rayleigh), 1.0);
    if (end.kind == BR_MISSION_TIME) h = fmin(h, 1e-3 * end.at);
    if (off.kind == BR_MISSION_TIME) h = fmin(h, 1e-3 * off.at);
    if (m.ramp > 0) h = fmin(h, 1e-3 * m.ramp);
    if (emit(row, ctx, &m, s, y)) goto interrupted;

    struct event *events[4] = {&at_l0, &off, &end, &farthest}; /* in the order they count */
    for (;;) {
        /* the events reached at this instant, in their order */
        int finished = 0;
        for (int k = 0; k < 4 && !finished; k++) {
            struct event *e = events[k];
            if (e->done || e->kind == BR_MISSION_NONE) continue;
            if (e->kind == BR_MISSION_TIME ? !(s >= e->at) : !(event_value(&m, e, y) >= 0))
                continue;
            e->done = 1;
            gsl_odeiv2_evolve_reset(evolve); /* (the force law may change here) */
            if (e == &at_l0) {
                out->reached_l0 = 1;
                out->at_l0 = point_of(&m, s, y);
            } else if (e == &off) {
                m.laser_on = 0;
                out->laser_went_off = 1;
                out->at_off = point_of(&m, s, y);
                if (p->end == BR_MISSION_NONE) {
                    out->ending = BR_MISSION_ENDED_SETTLED; /* it coasts from here */
                    finished = 1;
                } else if (p->end == BR_MISSION_BETA && y[RAPIDITY] < end.at) {
                    out->ending = BR_MISSION_ENDED_SHORT;
                    finished = 1;
                }
            } else {
                out->ending = e == &end ? BR_MISSION_ENDED_AT_LIMIT : BR_MISSION_ENDED_FAR;
                finished = 1;
            }
        }
        if (finished) break;
        /* settled: the speed still to gain is below the bound (or, with an end at a speed,
         * too little to reach it) */
        if (s >= m.ramp && far_field(&m, y[X]) && (p->end == BR_MISSION_NONE || p->end == BR_MISSION_BETA)) {
            double gain = still_to_gain(&m, y);
            if (p->end == BR_MISSION_NONE && gain < p->settled) {
                out->ending = BR_MISSION_ENDED_SETTLED;
                break;
            }
            double beta = beta_of(&m, y);
            if (p->end == BR_MISSION_BETA && beta * (1 + 2 * gain) < p->end_at) {
                out->ending = BR_MISSION_ENDED_SHORT;
                break;
            }
        }

        /* one step, stopping at the next time event */
        double s_stop = INFINITY;
        if (!off.done && off.kind == BR_MISSION_TIME) s_stop = fmin(s_stop, off.at);
        if (end.kind == BR_MISSION_TIME) s_stop = fmin(s_stop, end.at);
        if (s < m.ramp) s_stop = fmin(s_stop, m.ramp); /* (the linear ramp's kink) */
        double s0 = s, y0[NSTATE];
        memcpy(y0, y, sizeof y);
        double s1 = isfinite(s_stop) ? s_stop : s + 1e6 * (s + h);
        int rc = gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &s, s1, &h, y);
        if (rc != GSL_SUCCESS || !isfinite(y[X]) || !isfinite(y[RAPIDITY])) {
            st = br_fail(err, BR_STALLED, "mission", "the integrator failed at t = %g s (%s)",
                         s0 * m.time, gsl_strerror(rc));
            goto done;
        }
        out->steps++;
        if (s1 == s_stop && s >= s_stop) {
            s = s_stop;
            if (s == m.ramp) gsl_odeiv2_evolve_reset(evolve);
        }

        /* the earliest event at a distance or a speed crossed in the step: the state there */
        double s_first = INFINITY, y_first[NSTATE];
        for (int k = 0; k < 4; k++) {
            struct event *e = events[k];
            if (e->done || e->kind == BR_MISSION_TIME || e->kind == BR_MISSION_NONE) continue;
            if (!(event_value(&m, e, y) >= 0)) continue;
            double s_at, y_at[NSTATE];
            if (locate(&m, finder, &sys, e, s0, y0, s, y, &s_at, y_at)) {
                st = br_fail(err, BR_STALLED, "mission",
                             "the integrator failed locating an event near t = %g s", s * m.time);
                goto done;
            }
            if (s_at < s_first) {
                s_first = s_at;
                memcpy(y_first, y_at, sizeof y_at);
            }
        }
        if (isfinite(s_first)) {
            s = s_first;
            memcpy(y, y_first, sizeof y);
        }
        if (emit(row, ctx, &m, s, y)) goto interrupted;
    }
    out->end = point_of(&m, s, y);
    out->beta_final = out->end.beta;
    st = BR_OK;
    goto done;

interrupted:
    st = br_fail(err, BR_INTERRUPTED, "mission", "stopped by the caller at t = %g s",
                 s * m.time);
done:
    if (evolve) gsl_odeiv2_evolve_free(evolve);
    if (control) gsl_odeiv2_control_free(control);
    if (finder) gsl_odeiv2_step_free(finder);
    if (step) gsl_odeiv2_step_free(step);
    br_gsl_quiet_end();
    return st;
}

/* ---- sweeps --------------------------------------------------------------------------------- */

enum br_status br_mission_sweep_params(const struct br_mission_params *base,
                                       const struct br_mission_sweep_point *point,
                                       struct br_mission_params *out, struct br_error *err)
{
    *out = *base;
    if (!isnan(point->sail_size)) out->sail_size = point->sail_size;
    if (!isnan(point->power)) out->power = point->power;
    if (!isnan(point->payload_mass)) out->payload_mass = point->payload_mass;
    if (point->optimal_size) {
        if (isnan(point->areal_density) || !(point->areal_density > 0))
            return br_fail(err, BR_ERR_INPUT, "optimal_size",
                           "the optimal sail size needs an areal density above 0, got %g",
                           point->areal_density);
        /* sail mass = payload mass: D^2 xi sigma = m0, xi the area per D^2 */
        double xi = out->sail_disc ? M_PI / 4 : 1.0;
        out->sail_size = sqrt(out->payload_mass / (xi * point->areal_density));
    }
    if (!isnan(point->areal_density)) {
        if (!(point->areal_density >= 0))
            return br_fail(err, BR_ERR_INPUT, "areal_density",
                           "an areal density of 0 kg/m^2 or more, got %g", point->areal_density);
        out->sail_mass = point->areal_density * br_mission_sail_area(out);
    }
    return BR_OK;
}

enum br_status br_mission_sweep(const struct br_mission_params *base,
                                const struct br_mission_sweep_point *points, size_t n,
                                struct br_mission_result *out, struct br_error *err)
{
    for (size_t i = 0; i < n; i++) {
        struct br_mission_params p;
        enum br_status st = br_mission_sweep_params(base, &points[i], &p, err);
        if (!st) st = br_mission_run(&p, NULL, NULL, &out[i], err);
        if (st) {
            if (err) {
                char was[sizeof err->message];
                memcpy(was, err->message, sizeof was);
                snprintf(err->message, sizeof err->message, "point %zu: %.480s", i, was);
            }
            return st;
        }
    }
    return BR_OK;
}
