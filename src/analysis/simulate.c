/* the time simulation (the memo's execution mode 1): fixed-step RK4 with outputs on steps, or
 * the adaptive integrator with outputs from its dense output; boundedness as events */
#include <math.h>
#include <string.h>

#include "core/error.h"
#include "physics/model.h"

static void fill_sample(const struct br_model *m, const struct br_state *s, struct br_sample *out)
{
    out->t = s->t;
    out->state = s;
    br_state_vehicle_cm(m, s, out->vehicle_cm);
    br_state_hinge(m, s, out->hinge, out->hinge_rate);
    br_state_slider(m, s, &out->slider, &out->slider_rate);
    out->flux = br_model_flux(m, s->x + BR_X_POS);
    out->tilt = br_state_tilt(s);
}

static int emit(const struct br_model *m, const struct br_state *s,
                const struct br_sim_observer *obs, struct br_sim_report *r)
{
    struct br_sample smp;
    fill_sample(m, s, &smp);
    r->samples++;
    return obs && obs->sample ? obs->sample(obs->ctx, m, &smp) : 0;
}

/* count single-bounce violations; true when the run must stop for them */
static int bounce(const struct br_model *m, const struct br_state *s, struct br_sim_report *r)
{
    int first, count = br_model_bounce_check(m, s, &first);
    r->bounce_checks++;
    if (count > 0) {
        if (r->bounce_violations == 0) {
            r->first_violation_t = s->t;
            r->first_violation_element = first;
        }
        r->bounce_violations += count;
    }
    return count > 0 && m->p.stop_on_multiple_reflection;
}

/* the boundedness criteria (docs/model.md): BR_OK while the motion stays in bounds */
static enum br_status bounds(const struct br_model *m, const struct br_state *s, const double *x0)
{
    const struct br_params *p = &m->p;
    const double *r = s->x + BR_X_POS;
    if (br_state_tilt(s) > p->bound_tilt_deg * M_PI / 180.0) return BR_FELL_OVER;
    double dx = r[0] - m->source.x, dy = r[1] - m->source.y;
    if (p->bound_radius > 0 && dx * dx + dy * dy > p->bound_radius * p->bound_radius)
        return BR_LEFT_BEAM;
    if (p->bound_height > 0 && fabs(r[2] - x0[2]) > p->bound_height) return BR_LEFT_BEAM;
    return BR_OK;
}

/* the row at the start time, after its single-bounce check */
static enum br_status first_sample(const struct br_model *m, const struct br_state *s,
                                   const struct br_sim_observer *obs, struct br_sim_report *r,
                                   int *stop)
{
    *stop = bounce(m, s, r);
    if (emit(m, s, obs, r)) *stop = 1;
    return *stop && r->bounce_violations ? BR_MULTIPLE_REFLECTION : BR_OK;
}

/* whole multiple of dt nearest t (for checks at output times) */
static int on_grid(double t, double t0, double dt)
{
    double k = (t - t0) / dt;
    return fabs(k - nearbyint(k)) < 1e-6;
}

static enum br_status fixed_steps(const struct br_model *m, struct br_integrator *it,
                                  struct br_state *s, const struct br_sim_observer *obs,
                                  struct br_sim_report *r)
{
    const struct br_params *p = &m->p;
    const double h = p->step, t0 = s->t;
    const long nsteps = (long)floor(p->final_time / h + 1e-9);
    const long out_every = lround(p->output_dt / h);
    const long check_every = p->bounce_check_dt > 0 ? lround(p->bounce_check_dt / h) : out_every;
    const long progress_every = nsteps / 100 > 0 && nsteps / 100 < 2000 ? nsteps / 100 : 2000;
    double x0[BR_STATE_MAX];
    memcpy(x0, s->x, sizeof x0);
    int stop = 0;
    enum br_status status = first_sample(m, s, obs, r, &stop);
    for (long i = 1; i <= nsteps && !stop; i++) {
        if (obs && obs->cancel && *obs->cancel) {
            status = BR_INTERRUPTED;
            break;
        }
        status = br_integrator_step(it, m, s, h);
        s->t = t0 + (double)i * h; /* no drift from summing steps */
        r->steps = i;
        if (status) break; /* diverged: the last finite sample stands */
        if ((status = bounds(m, s, x0))) stop = 1;
        if (i % check_every == 0 && bounce(m, s, r)) {
            status = status ? status : BR_MULTIPLE_REFLECTION;
            stop = 1;
        }
        if ((i % out_every == 0 || stop) && emit(m, s, obs, r)) stop = 1;
        if (obs && obs->progress && i % progress_every == 0)
            obs->progress(obs->ctx, s->t, t0 + nsteps * h);
    }
    return status;
}

static enum br_status adaptive_steps(const struct br_model *m, struct br_integrator *it,
                                     struct br_state *s, const struct br_sim_observer *obs,
                                     struct br_sim_report *r)
{
    const struct br_params *p = &m->p;
    const double t0 = s->t, tf = t0 + p->final_time, dt = p->output_dt;
    const double check_dt = p->bounce_check_dt > 0 ? p->bounce_check_dt : dt;
    const long nout = (long)floor(p->final_time / dt + 1e-9);
    double x0[BR_STATE_MAX];
    memcpy(x0, s->x, sizeof x0);
    int stop = 0;
    enum br_status status = first_sample(m, s, obs, r, &stop);
    long k = 1;          /* next output */
    double last_progress = t0;
    struct br_state at;
    while (!stop && s->t < tf) {
        if (obs && obs->cancel && *obs->cancel) {
            status = BR_INTERRUPTED;
            break;
        }
        /* steps are limited by max_step and end exactly at the final time */
        status = br_integrator_step(it, m, s, fmin(p->max_step, tf - s->t));
        r->steps++;
        if (status) break;
        if (tf - s->t < 1e-12 * fmax(1.0, tf)) s->t = tf;
        /* outputs inside the step, from the dense output */
        while (!stop && k <= nout && t0 + k * dt <= s->t + 1e-12) {
            br_integrator_interpolate(it, t0 + k * dt, &at);
            if ((status = bounds(m, &at, x0))) stop = 1;
            if (on_grid(at.t, t0, check_dt) && bounce(m, &at, r)) {
                status = status ? status : BR_MULTIPLE_REFLECTION;
                stop = 1;
            }
            if (emit(m, &at, obs, r)) stop = 1;
            k++;
        }
        if (!stop && (status = bounds(m, s, x0))) {
            stop = 1; /* the event between outputs: the state where it was seen */
            if (emit(m, s, obs, r)) stop = 1;
        }
        if (obs && obs->progress && s->t - last_progress >= 0.01 * p->final_time) {
            obs->progress(obs->ctx, s->t, tf);
            last_progress = s->t;
        }
    }
    return status;
}

enum br_status br_simulate(const struct br_model *m, struct br_state *s,
                           const struct br_sim_observer *obs, struct br_sim_report *r,
                           struct br_error *err)
{
    memset(r, 0, sizeof *r);
    r->first_violation_element = -1;
    r->first_violation_t = NAN;
    struct br_integrator *it = br_integrator_create(br_integrator_of(m->p.integrator), s->n);
    if (!it) return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the integrator");
    br_integrator_set_tolerance(it, m->p.tolerance);
    r->status = br_integrator_type_of(it)->adaptive ? adaptive_steps(m, it, s, obs, r)
                                                    : fixed_steps(m, it, s, obs, r);
    r->t_end = s->t;
    br_integrator_free(it);
    return BR_OK;
}
