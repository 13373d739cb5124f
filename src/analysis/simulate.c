/* the time simulation (the memo's execution mode 1) */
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

enum br_status br_simulate(const struct br_model *m, const struct br_integrator_type *type,
                           struct br_state *s, const struct br_sim_observer *obs,
                           struct br_sim_report *r, struct br_error *err)
{
    const struct br_params *p = &m->p;
    memset(r, 0, sizeof *r);
    r->first_violation_element = -1;
    r->first_violation_t = NAN;
    struct br_integrator *it = br_integrator_create(type, s->n);
    if (!it) return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the integrator");

    const double h = p->step, t0 = s->t;
    const long nsteps = (long)floor(p->final_time / h + 1e-9);
    const long out_every = lround(p->output_dt / h);
    const long check_every = p->bounce_check_dt > 0 ? lround(p->bounce_check_dt / h) : out_every;
    const long progress_every = nsteps / 100 > 0 && nsteps / 100 < 2000 ? nsteps / 100 : 2000;
    enum br_status status = BR_OK;
    int stop = bounce(m, s, r);
    if (emit(m, s, obs, r)) stop = 1;
    if (stop && r->bounce_violations) status = BR_MULTIPLE_REFLECTION;

    for (long i = 1; i <= nsteps && !stop; i++) {
        if (obs && obs->cancel && *obs->cancel) {
            status = BR_INTERRUPTED;
            break;
        }
        status = br_integrator_step(it, m, s, h);
        s->t = t0 + (double)i * h; /* no drift from summing steps */
        r->steps = i;
        if (status) break; /* diverged: the last finite sample stands */
        if (br_state_tilt(s) > 0.5 * M_PI) {
            status = BR_FELL_OVER;
            stop = 1;
        }
        if (i % check_every == 0 && bounce(m, s, r)) {
            status = status ? status : BR_MULTIPLE_REFLECTION;
            stop = 1;
        }
        if ((i % out_every == 0 || stop) && emit(m, s, obs, r)) stop = 1;
        if (obs && obs->progress && i % progress_every == 0) obs->progress(obs->ctx, s->t, t0 + nsteps * h);
    }
    r->t_end = s->t;
    r->status = status;
    br_integrator_free(it);
    return BR_OK;
}
