/* the spin-up study: does spinning the vehicle up excite its pendulum-yo-yo modes? (project
 * docs, the spin-up study)
 *
 * Each spin-up time T is one run with the torque tau = J_z Omega / T (constant or ramp, both
 * of impulse tau T) from the case's initial state at rest, and two reference runs from the
 * same start without it, at rest and already spinning at Omega: what the spin-up does beyond
 * what the spin itself does to the modes lies between them. The Floquet test of the frozen spin at a few rates on the way says where
 * the spinning vehicle is linearly stable. Runs and tests are independent jobs, in parallel. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/error.h"
#include "physics/model.h"

/* what one run keeps from its samples */
struct watch {
    double duration;       /* the spin-up ends here */
    double source[2];      /* where the beam axis is, X and Y */
    double lateral, tilt;  /* peaks over the whole run, m and rad */
    double lateral_after, tilt_after;
    long n, cap;
    double (*rows)[4];     /* t, spin deg/s, lateral m, tilt deg */
};

static int watch_sample(void *ctx, const struct br_model *m, const struct br_sample *s)
{
    (void)m;
    struct watch *w = ctx;
    double lat = hypot(s->vehicle_cm[0] - w->source[0], s->vehicle_cm[1] - w->source[1]);
    w->lateral = fmax(w->lateral, lat);
    w->tilt = fmax(w->tilt, s->tilt);
    if (s->t > w->duration) {
        w->lateral_after = fmax(w->lateral_after, lat);
        w->tilt_after = fmax(w->tilt_after, s->tilt);
    }
    if (w->n < w->cap) {
        double *r = w->rows[w->n++];
        r[0] = s->t;
        r[1] = s->state->x[BR_X_RATE + 2] * 180.0 / M_PI;
        r[2] = lat;
        r[3] = s->tilt * 180.0 / M_PI;
    }
    return 0;
}

static void from_rest(struct br_params *p)
{
    p->initial.rate_deg_s[2] = p->linearization.rate_deg_s[2] = 0.0;
    p->spinup = BR_SPINUP_NONE;
}

/* one simulation job: run k of the durations with the torque (reference 0), or without it at
 * rest (1) or spinning at the target from the start (2) */
static enum br_status run_job(const struct br_params *base, const struct br_spinup_options *o,
                              double inertia_z, int k, int reference, struct br_spinup_run *out,
                              struct watch *w, struct br_error *err)
{
    struct br_params p = *base;
    from_rest(&p);
    const double T = o->durations[k];
    double tau = inertia_z * o->target_spin_deg_s * M_PI / 180.0 / T;
    if (reference == 2) p.initial.rate_deg_s[2] = o->target_spin_deg_s;
    if (!reference) {
        p.spinup = o->profile;
        p.spinup_torque = tau;
        p.spinup_start = 0.0;
        p.spinup_time = T;
    }
    p.final_time = T + o->settle;
    p.output_dt = o->sample_dt;
    memset(w, 0, sizeof *w);
    w->duration = T;
    w->source[0] = p.source[0] + p.beam_offset[0];
    w->source[1] = p.source[1] + p.beam_offset[1];
    w->cap = (long)ceil(p.final_time / p.output_dt) + 2;
    w->rows = malloc((size_t)w->cap * sizeof *w->rows);
    if (!w->rows) return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the spin-up samples");
    struct br_model *m = NULL;
    enum br_status s = br_model_create(&p, &m, err);
    if (s) return s;
    struct br_state st;
    br_state_from_initial(m, &p.initial, &st);
    struct br_sim_observer obs = {w, watch_sample, NULL, o->cancel};
    struct br_sim_report rep;
    s = br_simulate(m, &st, &obs, &rep, err);
    br_model_free(m);
    if (s) return s;
    if (rep.status == BR_INTERRUPTED) return br_fail(err, BR_INTERRUPTED, NULL, "interrupted");
    if (reference == 1) {
        out->lateral_ref = w->lateral;
        out->tilt_ref_deg = w->tilt * 180.0 / M_PI;
        return BR_OK;
    }
    if (reference == 2) {
        out->lateral_spun = w->lateral;
        out->tilt_spun_deg = w->tilt * 180.0 / M_PI;
        return BR_OK;
    }
    out->duration = T;
    out->torque = tau;
    out->status = rep.status;
    out->criterion = rep.criterion;
    out->t_end = rep.t_end;
    out->final_spin_deg_s = st.x[BR_X_RATE + 2] * 180.0 / M_PI;
    out->lateral_peak = w->lateral;
    out->tilt_peak_deg = w->tilt * 180.0 / M_PI;
    out->lateral_after = w->lateral_after;
    out->tilt_after_deg = w->tilt_after * 180.0 / M_PI;
    return BR_OK;
}

/* one Floquet job: the frozen spin, no torque */
static void floquet_job(const struct br_params *base, double spin_deg_s,
                        struct br_spinup_floquet *out)
{
    struct br_params p = *base;
    from_rest(&p);
    p.initial.rate_deg_s[2] = p.linearization.rate_deg_s[2] = spin_deg_s;
    struct br_error e = {0};
    struct br_model *m = NULL;
    out->spin_deg_s = spin_deg_s;
    out->status = br_model_create(&p, &m, &e);
    if (out->status) return;
    struct br_state at;
    br_state_from_initial(m, &p.linearization, &at);
    struct br_stability st;
    double w = spin_deg_s * M_PI / 180.0;
    out->status = br_stability_floquet(m, &at, br_floquet_period(w, 2.0), &st, &e);
    out->verdict = st.verdict;
    out->max_growth = st.max_growth;
    br_model_free(m);
}

static enum br_status check_options(const struct br_spinup_options *o, struct br_error *err)
{
    const enum br_status bad = BR_ERR_INPUT;
    if (!(o->target_spin_deg_s > 0 && o->target_spin_deg_s <= 1e6))
        return br_fail(err, bad, "spin", "the final spin must be positive (up to 1e6 deg/s), "
                                         "got %g deg/s",
                       o->target_spin_deg_s);
    if (o->profile != BR_SPINUP_CONSTANT && o->profile != BR_SPINUP_RAMP)
        return br_fail(err, bad, "profile", "the study's profile is constant or ramp");
    if (o->ndurations < 1 || o->ndurations > 100 || !o->durations)
        return br_fail(err, bad, "times", "1 to 100 spin-up times, got %d", o->ndurations);
    for (int k = 0; k < o->ndurations; k++)
        if (!(o->durations[k] > 0 && o->durations[k] <= 1e6))
            return br_fail(err, bad, "times", "spin-up times must be positive (up to 1e6 s), "
                                              "got %g s",
                           o->durations[k]);
    if (!(o->settle >= 0 && o->settle <= 1e6))
        return br_fail(err, bad, "settle", "zero or positive (up to 1e6 s), got %g s", o->settle);
    if (!(o->sample_dt > 0 && isfinite(o->sample_dt)))
        return br_fail(err, bad, "sample_dt", "the sample interval must be positive, got %g s",
                       o->sample_dt);
    if (o->nfloquet < 0 || o->nfloquet > 100 || (o->nfloquet && !o->floquet_spins))
        return br_fail(err, bad, "floquet", "0 to 100 Floquet spins, got %d", o->nfloquet);
    for (int k = 0; k < o->nfloquet; k++)
        if (!(o->floquet_spins[k] > 0 && o->floquet_spins[k] <= 1e6))
            return br_fail(err, bad, "floquet", "Floquet spins must be positive (up to 1e6 "
                                                "deg/s), got %g deg/s",
                           o->floquet_spins[k]);
    return BR_OK;
}

enum br_status br_spinup_study(const struct br_params *base, const struct br_spinup_options *opt,
                               struct br_spinup_result *out, struct br_error *err)
{
    memset(out, 0, sizeof *out);
    enum br_status s = check_options(opt, err);
    if (s) return s;
    /* the vehicle at rest: its inputs checked once, and its moment of inertia about z_A */
    struct br_params p0 = *base;
    from_rest(&p0);
    struct br_model *m0 = NULL;
    s = br_model_create(&p0, &m0, err);
    if (s) return s;
    struct br_mass_props v;
    br_model_mass_props(m0, BR_BODY_VEHICLE, &v);
    br_model_free(m0);
    out->inertia_z = v.inertia[2][2];

    const int nd = opt->ndurations, nf = opt->nfloquet, jobs = 3 * nd + nf;
    out->runs = calloc((size_t)nd, sizeof *out->runs);
    out->floquet = calloc((size_t)(nf ? nf : 1), sizeof *out->floquet);
    struct watch *w = calloc((size_t)(3 * nd), sizeof *w);
    struct br_error *errs = calloc((size_t)jobs, sizeof *errs);
    enum br_status *status = calloc((size_t)jobs, sizeof *status);
    if (!out->runs || !out->floquet || !w || !errs || !status) {
        free(w);
        free(errs);
        free(status);
        br_spinup_result_free(out);
        return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the spin-up study");
    }
    out->nruns = nd;
    out->nfloquet = nf;
    int done = 0;
#ifdef _OPENMP
    const int threads = omp_get_max_threads() < BR_MAX_THREADS ? omp_get_max_threads()
                                                                : BR_MAX_THREADS;
#else
    const int threads = 1;
#endif
    (void)threads;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int j = 0; j < jobs; j++) {
        if (opt->cancel && *opt->cancel) {
            status[j] = br_fail(&errs[j], BR_INTERRUPTED, NULL, "interrupted");
            continue;
        }
        if (j < 3 * nd) {
            int k = j / 3, ref = j % 3;
            status[j] = run_job(base, opt, out->inertia_z, k, ref, &out->runs[k], &w[j],
                                &errs[j]);
        } else {
            floquet_job(base, opt->floquet_spins[j - 3 * nd], &out->floquet[j - 3 * nd]);
        }
#pragma omp critical(br_spinup_progress)
        {
            done++;
            if (opt->progress) opt->progress(opt->ctx, done, jobs);
        }
    }
    /* the first failure, in job order (the same whatever the threads) */
    for (int j = 0; j < jobs && !s; j++)
        if (status[j]) {
            s = status[j];
            if (err) *err = errs[j];
        }
    /* the series: the references of the longest, then every spin-up run */
    int longest = 0;
    for (int k = 1; k < nd; k++)
        if (opt->durations[k] > opt->durations[longest]) longest = k;
    long rows = w[3 * longest + 1].n + w[3 * longest + 2].n;
    for (int k = 0; k < nd; k++) rows += w[3 * k].n;
    if (!s) {
        out->series = malloc((size_t)(rows ? rows : 1) * sizeof *out->series);
        if (!out->series) s = br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the series");
    }
    for (int k = -2; k < nd && !s; k++) {
        const struct watch *src = k < 0 ? &w[3 * longest - k] : &w[3 * k];
        for (long i = 0; i < src->n; i++) {
            double *r = out->series[out->nseries++];
            r[0] = k;
            memcpy(r + 1, src->rows[i], 4 * sizeof *r);
        }
    }
    for (int j = 0; j < 3 * nd; j++) free(w[j].rows);
    free(w);
    free(errs);
    free(status);
    if (s) br_spinup_result_free(out);
    return s;
}

void br_spinup_result_free(struct br_spinup_result *r)
{
    free(r->runs);
    free(r->floquet);
    free(r->series);
    r->runs = NULL;
    r->floquet = NULL;
    r->series = NULL;
    r->nruns = r->nfloquet = 0;
    r->nseries = 0;
}
