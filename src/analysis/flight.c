/* the acceleration run: a sail in free flight from rest (or from a given speed) until an end
 * (project docs, acceleration)
 *
 * The sail's motion is taken in a frame S that moves along the beam's axis e with the sail:
 * its proper acceleration a is the thrust's along e over the mass, a = (R F).e / m, so that S
 * keeps up with the vehicle's CM along e, and in S the vehicle feels the pseudo-gravity -a e.
 * In S the vehicle moves slowly (across the beam, and about its CM), and its equations of
 * motion are the free flight's, advanced in S's proper time tau, with the light of the beam
 * seen from S (relativity on: each element's light in its rest frame). S itself, rapidity eta
 * (beta = tanh eta), lab time t and travel z along e follow
 *   d eta / d tau = a / c,   dt / d tau = cosh eta,   dz / d tau = c sinh eta,
 * exact for a motion along e. With relativity off the same equations hold with beta = eta,
 * t = tau, the classical limit. Neglected (first order in the slow motion is kept): the
 * Wigner rotation of the lateral motion and terms of second order in v_perp / c; S's
 * pseudo-gravity is uniform (its gradient a x / c^2 across a sail of a few metres is 1e-11 of
 * it); the sail's axial extent is not contracted where the beam is sampled. */
#include <math.h>
#include <string.h>

#include "core/error.h"
#include "analysis/hooks.h"
#include "analysis/ramp.h"
#include "mechanics/equations.h"
#include "model.h"
#include "radiation/beam.h"
#include "radiation/forces.h"

/* the flight's state: the model's (in S), then S's rapidity, the lab time and the travel, these
 * two in units of the start's c / a0 and c^2 / a0 (the time and distance in which the start's
 * thrust brings the sail near c), so that the integrator's absolute tolerance is relative
 * to the run's own scales */
enum { FL_RAPIDITY, FL_TIME, FL_TRAVEL, FL_EXTRA };

struct flight {
    const struct br_model *m;
    int relativity;
    double unit; /* s: c / a0 */
    int laser_on; /* 0 once the laser has gone off: the sail coasts */
};

static double flight_beta(const struct flight *f, double eta)
{
    return f->relativity ? tanh(eta) : eta;
}

/* the view of the beam from S at the flight state y */
static struct br_beam_view flight_view(const struct flight *f, const double *y)
{
    const struct br_model *m = f->m;
    const int n = m->nstate;
    const struct br_frame_motion fm = {flight_beta(f, y[n + FL_RAPIDITY]),
                                       y[n + FL_TRAVEL] * BR_SPEED_OF_LIGHT * f->unit};
    const double t = y[n + FL_TIME] * f->unit;
    /* the power: ramped up from the start, none once the laser is off */
    const double share = f->laser_on ? br_ramp_share(t, m->p.power_ramp_time,
                                                     m->p.power_ramp == BR_RAMP_SMOOTH)
                                     : 0.0;
    return br_beam_view_moving(m, t, y, m->power * share, &fm);
}

/* the thrust's acceleration along the axis for the force fa (frame A) at y */
static double axial_acceleration(const struct br_model *m, const double *y, const double *fa)
{
    return v3_dot(m3_mul_v(br_state_attitude(y), v3_load(fa)), m->beam.axis) / m->mass;
}

static enum br_status flight_f(double tau, const double *y, double *dy, void *ctx)
{
    const struct flight *f = ctx;
    const struct br_model *m = f->m;
    const int n = m->nstate;
    struct br_beam_view b = flight_view(f, y);
    struct br_wrench w;
    br_radiation_force(m, &b, w.fa, w.ta);
    const double a = axial_acceleration(m, y, w.fa);
    v3_store(v3_scale(m->beam.axis, -a), w.gravity);
    enum br_status s = m->multibody ? br_tree_derivative(m, tau, y, &w, dy)
                                    : br_rigid_derivative(m, tau, y, &w, dy);
    if (s) return s;
    const double eta = y[n + FL_RAPIDITY];
    dy[n + FL_RAPIDITY] = a / BR_SPEED_OF_LIGHT;
    dy[n + FL_TIME] = (f->relativity ? cosh(eta) : 1.0) / f->unit;
    dy[n + FL_TRAVEL] = (f->relativity ? sinh(eta) : eta) / f->unit;
    return isfinite(a) ? BR_OK : BR_DIVERGED;
}

/* the model's own (its quaternion renormalised) on the vehicle's part of the state */
static void flight_post_step(double *y, void *ctx)
{
    const struct br_system model = br_model_system(((const struct flight *)ctx)->m);
    model.post_step(y, model.ctx);
}

/* the reflector origin's distance from the beam's axis at lab time t (transverse lengths are
 * the lab's) */
static double axis_offset(const struct br_model *m, double t, const double *x)
{
    double on[3], offset;
    br_model_beam_axis(m, t, x + BR_X_POS, on, &offset);
    return offset;
}

static void fill_sample(const struct flight *f, double tau, const double *y,
                        struct br_state *st, struct br_flight_sample *out)
{
    const struct br_model *m = f->m;
    const int n = m->nstate;
    const double eta = y[n + FL_RAPIDITY];
    st->t = tau;
    st->n = n;
    memcpy(st->x, y, (size_t)n * sizeof *y);
    struct br_beam_view b = flight_view(f, y);
    double fa[3], ta[3];
    br_radiation_force(m, &b, fa, ta);
    struct br_power_book book;
    br_radiation_power_book(m, &b, &book);
    const double eps = m->p.emissivity[0] + m->p.emissivity[1];
    *out = (struct br_flight_sample){
        .time = y[n + FL_TIME] * f->unit,
        .proper_time = tau,
        .beta = flight_beta(f, eta),
        .gamma = f->relativity ? cosh(eta) : 1.0,
        .distance = y[n + FL_TRAVEL] * BR_SPEED_OF_LIGHT * f->unit,
        .thrust = axial_acceleration(m, y, fa) * m->mass,
        .incident = book.incident,
        .absorbed = book.absorbed,
        .offset = axis_offset(m, y[n + FL_TIME] * f->unit, y),
        .tilt = br_state_tilt(m, st),
        .temperature = eps > 0 ? br_equilibrium_temperature(br_radiation_hottest(m, &b, NULL), eps)
                               : 0.0,
        .state = st,
    };
}

/* S's speed, lab time and travel (m) at the flight state y */
static void frame_of(const struct flight *f, const double *y, double *beta, double *time,
                     double *distance)
{
    const int n = f->m->nstate;
    *beta = flight_beta(f, y[n + FL_RAPIDITY]);
    *time = y[n + FL_TIME] * f->unit;
    *distance = y[n + FL_TRAVEL] * BR_SPEED_OF_LIGHT * f->unit;
}

/* how far past the end `which` (0 speed, 1 distance, 2 time) the flight state y is (>= 0: at
 * or past it) */
static double past(const struct flight *f, const struct br_flight_end *end, int which,
                   const double *y)
{
    double v[3];
    frame_of(f, y, &v[0], &v[2], &v[1]);
    const double target[3] = {end->beta, end->distance, end->time};
    return v[which] - target[which];
}

/* the first end the flight state y has reached, or -1 */
static int reached(const struct flight *f, const struct br_flight_end *end, const double *y)
{
    const double target[3] = {end->beta, end->distance, end->time};
    for (int k = 0; k < 3; k++)
        if (target[k] > 0 && past(f, end, k, y) >= 0) return k;
    return -1;
}

static const char *const end_names[3] = {"beta", "distance", "time"};

/* the bounds the flight keeps at y, lab time t: tilt and distance from the beam's axis */
static enum br_status bounds(const struct br_model *m, double t, const double *y,
                            const char **criterion)
{
    struct br_state st = {0.0, m->nstate, {0}};
    memcpy(st.x, y, (size_t)m->nstate * sizeof *y);
    if (br_state_tilt(m, &st) > m->bound_tilt) {
        *criterion = "bound_tilt";
        return BR_FELL_OVER;
    }
    if (axis_offset(m, t, y) > m->bound_radius) {
        *criterion = "bound_radius";
        return BR_LEFT_BEAM;
    }
    return BR_OK;
}

/* the outcome of a sample: an end, a bound or the temperature limit */
static enum br_status judge(const struct br_model *m, const struct br_flight_sample *s,
                            const char **criterion)
{
    enum br_status b = bounds(m, s->time, s->state->x, criterion);
    if (b) return b;
    if (m->p.max_temperature > 0 && s->temperature > m->p.max_temperature) {
        *criterion = "max_temperature";
        return BR_OVERHEATED;
    }
    return BR_OK;
}

static void record(struct br_flight_report *r, const struct br_flight_sample *s)
{
    r->last = *s;
    r->last.state = NULL;
    if (s->temperature > r->peak_temperature) {
        r->peak_temperature = s->temperature;
        r->peak_time = s->time;
        r->peak_distance = s->distance;
    }
    if (s->offset > r->offset_max) r->offset_max = s->offset;
    if (s->tilt > r->tilt_max) r->tilt_max = s->tilt;
}

static int emit(const struct br_model *m, const struct br_flight_sample *s,
                const struct br_flight_observer *obs, struct br_flight_report *r)
{
    record(r, s);
    r->samples++;
    return obs && obs->sample && obs->sample(obs->ctx, m, s);
}

/* the flight state where the end `which` is reached within the last step (tau0, tau1], by
 * bisection of the dense output */
static enum br_status locate_end(struct br_integrator *it, const struct flight *f,
                                 const struct br_flight_end *end, int which, double tau0,
                                 double tau1, double *tau, double *y)
{
    double lo = tau0, hi = tau1;
    for (int k = 0; k < 60 && hi - lo > 1e-15 * fmax(1.0, hi); k++) {
        const double mid = 0.5 * (lo + hi);
        enum br_status s = br_integrator_evaluate(it, mid, y);
        if (s) return s;
        if (past(f, end, which, y) >= 0) hi = mid;
        else lo = mid;
    }
    *tau = hi;
    return br_integrator_evaluate(it, hi, y);
}

/* the run's events between its start and its end: the laser going off, the ramp's end */
struct events {
    struct br_flight_end off;  /* the laser's: a speed, a distance, a lab time (0: not that) */
    struct br_flight_end ramp; /* the ramp's end: a lab time */
};

/* the proper time to the nearest pending event (the laser off, the ramp's end) at the present
 * rates, a little over it so that the step reaches it: no step then straddles the change of
 * the force law by more than a millionth of its length; INFINITY when none is pending */
static double to_events(const struct flight *f, const struct events *ev, int ramping,
                        const double *y, const struct br_system *sys, double tau)
{
    const int n = f->m->nstate;
    if (!f->laser_on && !ramping) return INFINITY;
    double dy[BR_STATE_MAX + FL_EXTRA];
    if (sys->f(tau, y, dy, sys->ctx)) return INFINITY;
    double v[3], rate[3];
    frame_of(f, y, &v[0], &v[2], &v[1]);
    /* d beta, d distance, d time per proper time (the speed's in rapidity) */
    rate[0] = dy[n + FL_RAPIDITY];
    rate[1] = dy[n + FL_TRAVEL] * BR_SPEED_OF_LIGHT * f->unit;
    rate[2] = dy[n + FL_TIME] * f->unit;
    const double eta = y[n + FL_RAPIDITY];
    double h = INFINITY;
    for (int k = 0; k < 3; k++) {
        const double off[3] = {ev->off.beta, ev->off.distance, ev->off.time};
        double gap = NAN;
        if (f->laser_on && off[k] > 0)
            gap = k == 0 ? (f->relativity ? atanh(off[0]) : off[0]) - eta : off[k] - v[k];
        if (k == 2 && ramping && (isnan(gap) || ev->ramp.time - v[2] < gap))
            gap = ev->ramp.time - v[2];
        if (gap > 0 && rate[k] > 0) h = fmin(h, gap / rate[k]);
    }
    return (1 + 1e-6) * h;
}

/* a fresh integrator for the flight from an event on (its dense output must not reach back
 * across the change of the force law) */
static enum br_status restart(struct br_integrator **it, int n, double tolerance,
                              struct br_error *err)
{
    br_integrator_free(*it);
    *it = NULL;
    enum br_status st = br_integrator_create(&br_rk8pd, n, it, err);
    if (!st) br_integrator_set_tolerance(*it, tolerance);
    return st;
}

enum br_status br_accelerate(const struct br_model *m, const struct br_state *start,
                             const struct br_flight_end *end, double output_dt,
                             const struct br_flight_observer *obs,
                             struct br_flight_report *r, struct br_error *err)
{
    memset(r, 0, sizeof *r);
    const struct br_params *p = &m->p;
    if (p->frame != BR_FRAME_FREE)
        return br_fail(err, BR_ERR_INPUT, "frame",
                       "an acceleration run is free flight: --set frame=free");
    if (!(end->beta > 0 || end->distance > 0 || end->time > 0))
        return br_fail(err, BR_ERR_INPUT, "end",
                       "an acceleration run needs an end: a speed, a distance or a lab time");
    if (end->beta >= 1 || end->beta < 0 || !(end->distance >= 0) || !(end->time >= 0) ||
        !isfinite(end->distance) || !isfinite(end->time))
        return br_fail(err, BR_ERR_INPUT, "end",
                       "the end's speed must lie below 1 (of c), its distance and time be "
                       "finite and not negative");
    if (end->beta > 0 && end->beta <= p->beta)
        return br_fail(err, BR_ERR_INPUT, "end",
                       "the end's speed %g is not above the start's (beta = %g)", end->beta,
                       p->beta);
    if (p->laser_off_beta > 0 && p->laser_off_beta <= p->beta)
        return br_fail(err, BR_ERR_INPUT, "laser_off_beta",
                       "the laser's last speed %g is not above the start's (beta = %g)",
                       p->laser_off_beta, p->beta);
    if (!(output_dt > 0) || !isfinite(output_dt))
        return br_fail(err, BR_ERR_INPUT, "output_dt",
                       "the interval between rows must be above 0 s, got %g", output_dt);
    enum br_status st = br_state_check(m, start, err);
    if (st) return st;
    struct flight f = {m, p->relativity, BR_SPEED_OF_LIGHT / m->acceleration, 1};
    const struct events ev = {{p->laser_off_beta, p->laser_off_distance, p->laser_off_time},
                              {0, 0, p->power_ramp_time}};
    int ramping = p->power_ramp_time > 0;
    const int n = m->nstate, N = n + FL_EXTRA;
    double y[BR_STATE_MAX + FL_EXTRA] = {0}, at[BR_STATE_MAX + FL_EXTRA];
    memcpy(y, start->x, (size_t)n * sizeof *y);
    y[n + FL_RAPIDITY] = f.relativity ? atanh(p->beta) : p->beta;
    struct br_integrator *it = NULL;
    if ((st = restart(&it, N, p->tolerance, err))) return st;
    const struct br_system sys = {N, flight_f, flight_post_step, &f};
    struct br_state state;
    struct br_flight_sample s;
    double tau = 0.0;
    fill_sample(&f, tau, y, &state, &s);
    const char *criterion = NULL;
    enum br_status status = judge(m, &s, &criterion);
    int stop = emit(m, &s, obs, r) || status;
    /* progress in the first end's own quantity */
    const int first = end->beta > 0 ? 0 : end->distance > 0 ? 1 : 2;
    const double goal[3] = {end->beta, end->distance, end->time};
    const char *const unit[3] = {"beta", "m", "s"};
    double last_progress = -INFINITY;
    long k = 1;
    while (!stop) {
        if (obs && br_hooks_cancelled(&obs->hooks)) {
            status = BR_INTERRUPTED;
            criterion = "interrupted";
            break;
        }
        if (p->max_steps > 0 && r->steps >= p->max_steps) {
            status = BR_STALLED;
            criterion = "step budget";
            break;
        }
        const double tau0 = tau, eta0 = y[n + FL_RAPIDITY];
        const double h = fmax(fmin(p->max_step, to_events(&f, &ev, ramping, y, &sys, tau)),
                              1e-10 * fmax(1.0, tau));
        status = br_integrator_advance(it, &sys, &tau, y, h);
        r->steps++;
        if (status) {
            criterion = "non-finite state";
            break;
        }
        if (tau - tau0 < 1e-12 * fmax(1.0, tau)) {
            status = BR_STALLED;
            criterion = "minimum step";
            break;
        }
        /* the end, if the step passed it; the rows inside the step before it */
        const int end_reached = reached(&f, end, y);
        double tau_end = tau;
        if (end_reached >= 0 &&
            (status = locate_end(it, &f, end, end_reached, tau0, tau, &tau_end, at)))
            break;
        /* the laser going off or the ramp's end inside the step, before the end: the force
         * law changes there, and the flight goes on from there */
        const int off = f.laser_on ? reached(&f, &ev.off, y) : -1;
        const int ramp_end = ramping ? reached(&f, &ev.ramp, y) : -1;
        double tau_event = INFINITY;
        int event = 0; /* 1 the laser off, 2 the ramp's end */
        if (off >= 0 && (status = locate_end(it, &f, &ev.off, off, tau0, tau, &tau_event, at)))
            break;
        if (off >= 0) event = 1;
        if (ramp_end >= 0) {
            double tau_ramp;
            if ((status = locate_end(it, &f, &ev.ramp, 2, tau0, tau, &tau_ramp, at))) break;
            if (tau_ramp < tau_event) tau_event = tau_ramp, event = 2;
        }
        if (event && end_reached >= 0 && tau_end <= tau_event) event = 0;
        const double tau_rows = event ? tau_event : tau_end;
        while (!stop && k * output_dt < tau_rows) {
            if ((status = br_integrator_evaluate(it, k * output_dt, at))) break;
            fill_sample(&f, k * output_dt, at, &state, &s);
            stop = emit(m, &s, obs, r);
            if ((status = judge(m, &s, &criterion))) stop = 1;
            k++;
        }
        if (stop || status) break;
        if (event) {
            /* the flight from the event's instant on, with the new force law */
            if ((status = br_integrator_evaluate(it, tau_event, y))) break;
            tau = tau_event;
            if ((st = restart(&it, N, p->tolerance, err))) return st;
            if (event == 2) {
                ramping = 0;
                continue;
            }
            f.laser_on = 0;
            ramping = 0;
            fill_sample(&f, tau, y, &state, &s);
            r->laser_went_off = 1;
            r->at_off = s;
            r->at_off.state = NULL;
            stop = emit(m, &s, obs, r);
            if ((status = judge(m, &s, &criterion))) break;
            /* a speed as the only end, not reached: the sail coasts at this speed for ever */
            if (end->beta > 0 && !(end->distance > 0) && !(end->time > 0)) {
                status = BR_STALLED;
                criterion = "speed out of reach";
                break;
            }
            continue;
        }
        if (end_reached >= 0) {
            if ((status = br_integrator_evaluate(it, tau_end, at))) break;
            fill_sample(&f, tau_end, at, &state, &s);
            if ((status = judge(m, &s, &criterion)) == BR_OK) criterion = end_names[end_reached];
            emit(m, &s, obs, r);
            break;
        }
        /* a speed out of reach: the thrust has fallen below a hundredth of the start's, and
         * the speed still to gain is over ten times what the present acceleration gives over
         * the run's time so far (a beam that spreads: the sail coasts toward its last speed);
         * not while the power ramps up, nor once the laser is off (the run goes on to its
         * distance or its time) */
        if (end->beta > 0 && f.laser_on && !ramping) {
            double now[3];
            frame_of(&f, y, &now[0], &now[2], &now[1]);
            const double a = BR_SPEED_OF_LIGHT * (y[n + FL_RAPIDITY] - eta0) / (tau - tau0);
            if (a < 0.01 * m->acceleration &&
                (end->beta - now[0]) * BR_SPEED_OF_LIGHT > 10 * a * now[2]) {
                status = BR_STALLED;
                criterion = "speed out of reach";
                fill_sample(&f, tau, y, &state, &s);
                emit(m, &s, obs, r);
                break;
            }
        }
        /* a bound passed between rows ends the run at the step's end */
        if ((status = bounds(m, y[n + FL_TIME] * f.unit, y, &criterion))) {
            fill_sample(&f, tau, y, &state, &s);
            emit(m, &s, obs, r);
            break;
        }
        double now[3];
        frame_of(&f, y, &now[0], &now[2], &now[1]);
        if (obs && now[first] - last_progress >= 0.01 * goal[first]) {
            br_hooks_progress(&obs->hooks, unit[first], now[first], goal[first]);
            last_progress = now[first];
        }
    }
    br_integrator_free(it);
    if (stop && status == BR_OK && !criterion) { /* the observer asked to stop */
        status = BR_INTERRUPTED;
        criterion = "interrupted";
    }
    r->status = status;
    r->criterion = criterion;
    return BR_OK;
}
