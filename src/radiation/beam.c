/* the beam: the table of kinds, where the axis is, how the beam varies in time, the views the
 * kernels read, and the scalar reference of the intensity (project docs, beams) */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "radiation/beam.h"
#include "radiation/forces.h"
#include "radiation/relativity.h"
#include "core/error.h"
#include "core/table.h"
#include "model.h"

extern const struct br_beam_type br_beam_cosn, br_beam_point_gaussian, br_beam_point_table,
    br_beam_gaussian, br_beam_supergaussian, br_beam_tophat, br_beam_ring, br_beam_donut,
    br_beam_table, br_beam_diffracting_gaussian, br_beam_array, br_beam_capture;

/* every built-in beam kind: one entry each */
static const struct br_beam_type *const built_in[] = {
    &br_beam_cosn,     &br_beam_point_gaussian, &br_beam_point_table,
    &br_beam_gaussian, &br_beam_supergaussian,  &br_beam_tophat,
    &br_beam_ring,     &br_beam_donut,          &br_beam_table,
    &br_beam_diffracting_gaussian, &br_beam_array, &br_beam_capture};
enum { BUILT_IN = sizeof built_in / sizeof built_in[0], REGISTERED_MAX = 16 };

/* the kinds callers added: each a type whose hooks call the caller's functions (no kernel: its
 * force is summed element by element) */
struct registered {
    struct br_beam_type type; /* first: a registered type's address is its entry's */
    const struct br_beam_kind *kind;
};
static struct registered registered[REGISTERED_MAX];
static int registered_count;

static const struct br_beam_kind *kind_of(const struct br_beam *b)
{
    return ((const struct registered *)(const void *)b->type)->kind;
}

static enum br_status registered_prepare(const struct br_params *p, struct br_beam *b,
                                         struct br_error *err)
{
    const struct br_beam_kind *k = kind_of(b);
    if (!br_beam_data(b, k->data_size ? k->data_size : 1, err)) return BR_ERR_NOMEM;
    enum br_status s = k->prepare(p, b->data, &b->norm, err);
    if (!s && !(b->norm > 0 && isfinite(b->norm)))
        s = br_fail(err, BR_ERR_INPUT, "beam", "the %s beam gave its intensity per watt as %g",
                    k->name, b->norm);
    return s;
}

static double registered_pattern(const struct br_beam *b, double cos_theta, double cos2phi)
{
    return kind_of(b)->intensity(b->data, cos_theta, cos2phi);
}

static double registered_profile(const struct br_beam *b, double x, double y)
{
    return kind_of(b)->intensity(b->data, x, y);
}

static const struct br_beam_type *kind_at(int i)
{
    if (i < 0 || i >= BUILT_IN + registered_count) return NULL;
    return i < BUILT_IN ? built_in[i] : &registered[i - BUILT_IN].type;
}

int br_beam_count(void) { return BUILT_IN + registered_count; }
const char *br_beam_name(int i) { return kind_at(i) ? kind_at(i)->name : NULL; }
const char *br_beam_description(int i) { return kind_at(i) ? kind_at(i)->description : NULL; }

const struct br_beam_type *br_beam_type_find(const char *name)
{
    for (int i = 0; i < br_beam_count(); i++)
        if (!strcmp(kind_at(i)->name, name)) return kind_at(i);
    return NULL;
}

enum br_status br_beam_kind_register(const struct br_beam_kind *kind, struct br_error *err)
{
    if (!kind || !kind->name || !kind->name[0] || !kind->prepare || !kind->intensity)
        return br_fail(err, BR_ERR_INPUT, "beam",
                       "a beam kind needs a name, a prepare and an intensity function");
    if (strlen(kind->name) >= sizeof ((struct br_params *)0)->beam)
        return br_fail(err, BR_ERR_INPUT, "beam", "the beam kind name '%.40s' is longer than %zu "
                       "characters", kind->name, sizeof ((struct br_params *)0)->beam - 1);
    if (br_beam_type_find(kind->name))
        return br_fail(err, BR_ERR_INPUT, "beam", "a beam kind named '%s' exists already",
                       kind->name);
    if (registered_count == REGISTERED_MAX)
        return br_fail(err, BR_ERR_INPUT, "beam", "at most %d beam kinds can be added",
                       REGISTERED_MAX);
    struct registered *r = &registered[registered_count];
    r->kind = kind;
    r->type = (struct br_beam_type){
        .name = kind->name,
        .family = kind->collimated ? BR_BEAM_COLLIMATED : BR_BEAM_POINT,
        .description = kind->description ? kind->description : "",
        .prepare = registered_prepare,
        .pattern = kind->collimated ? NULL : registered_pattern,
        .profile = kind->collimated ? registered_profile : NULL,
        .kernel = NULL,
        .reads = kind->reads ? kind->reads : "",
    };
    registered_count++;
    return BR_OK;
}

int br_beam_collimated(const char *name)
{
    const struct br_beam_type *t = br_beam_type_find(name);
    return t ? t->family == BR_BEAM_COLLIMATED : -1;
}

const char *br_beam_family(const char *name)
{
    static const char *const names[] = {"point", "collimated", "propagating"};
    const struct br_beam_type *t = br_beam_type_find(name);
    return t ? names[t->family] : NULL;
}

/* ---- time variation ------------------------------------------------------------------------ */

/* the power is the mean transmitted power: a sine's mean factor is 1; a pulse train's levels
 * 1 + m and 1 - m are scaled so that theirs is too (1 + m (2 duty - 1) before) */
static double pulse_level(const struct br_beam *b, int on)
{
    return (1.0 + (on ? b->mod : -b->mod)) * b->mean_scale;
}

double br_beam_power_factor(const struct br_beam *b, double t)
{
    if (b->mod == 0.0) return 1.0;
    if (b->waveform == BR_WAVE_SINE) return 1.0 + b->mod * sin(2.0 * M_PI * b->mod_hz * t);
    double phase = b->mod_hz * t - floor(b->mod_hz * t);
    return pulse_level(b, phase < b->duty);
}

/* the first double at which the power factor is `after`, near the edge time e */
static double edge_at(const struct br_beam *b, double e, double after)
{
    for (int i = 0; i < 64 && br_beam_power_factor(b, e) != after; i++) e = nextafter(e, INFINITY);
    for (int i = 0; i < 64 && br_beam_power_factor(b, nextafter(e, -INFINITY)) == after; i++)
        e = nextafter(e, -INFINITY);
    return br_beam_power_factor(b, e) == after ? e : INFINITY;
}

double br_beam_next_edge(const struct br_beam *b, double t)
{
    if (b->mod == 0.0 || b->waveform != BR_WAVE_PULSE || !(b->duty > 0.0 && b->duty < 1.0))
        return INFINITY;
    /* the edges of the cycles about t: on at whole cycles, off at a duty fraction into one */
    const double f = b->mod_hz, k = floor(f * t);
    for (int j = 0; j < 6; j++) {
        double u = k - 1 + floor(j / 2.0) + (j % 2 ? b->duty : 0.0);
        double e = edge_at(b, u / f, pulse_level(b, !(j % 2)));
        if (e > t && isfinite(e)) return e;
    }
    return INFINITY;
}

void br_beam_jitter(const struct br_beam *b, double t, double out[2])
{
    out[0] = out[1] = 0.0;
    if (b->jitter == BR_JITTER_SINE) {
        out[0] = b->jitter_amp * sin(2.0 * M_PI * b->jitter_hz * t);
    } else if (b->jitter == BR_JITTER_OU) {
        /* linear between the path's nodes; held at its ends */
        double u = t / b->ou_dt;
        if (!(u > 0.0)) u = 0.0;
        int k = (int)fmin(u, b->ou_n - 1);
        if (k >= b->ou_n - 1) {
            out[0] = b->ou_x[b->ou_n - 1];
            out[1] = b->ou_y[b->ou_n - 1];
            return;
        }
        double f = u - k;
        out[0] = b->ou_x[k] + f * (b->ou_x[k + 1] - b->ou_x[k]);
        out[1] = b->ou_y[k] + f * (b->ou_y[k + 1] - b->ou_y[k]);
    }
}

/* a seed as the generator's: GSL's Mersenne Twister takes 0 for its default seed 4357, so the
 * seeds are moved off 0 (n >= 0 to n + 1, negative ones to their two's complement, 2^31 and
 * up): every seed its own path but INT_MIN, which meets INT_MAX */
static unsigned long generator_seed(int seed)
{
    return seed >= 0 ? (unsigned long)seed + 1 : (unsigned long)(uint32_t)seed;
}

/* the Ornstein-Uhlenbeck path, exactly discretised on nodes h = T/16 apart from x = 0 at
 * t = 0: x_{k+1} = x_k e^{-h/T} + sigma sqrt(1 - e^{-2h/T}) N(0, 1), one seeded generator for
 * both axes (x then y at each node), so that a seed gives the same path on every machine. The
 * nodes always resolve T: a run longer than the nodes allow is refused, not sampled coarser */
static enum br_status ou_path(const struct br_params *p, struct br_beam *b, struct br_error *err)
{
    enum { NODES_PER_TIME = 16, MAX_NODES = 1 << 20 };
    double T = p->jitter_time, span = p->final_time;
    b->ou_dt = T / NODES_PER_TIME;
    double nodes = ceil(span / b->ou_dt) + 2;
    if (!(nodes <= MAX_NODES))
        return br_fail(err, BR_ERR_INPUT, "jitter_time",
                       "an Ornstein-Uhlenbeck path resolving jitter_time = %g s (nodes %g s "
                       "apart) over final_time = %g s needs %.0f nodes, more than %d: "
                       "jitter_time at least %g s, or final_time at most %g s",
                       T, b->ou_dt, span, nodes, MAX_NODES, span * NODES_PER_TIME / (MAX_NODES - 3),
                       T / NODES_PER_TIME * (MAX_NODES - 3));
    b->ou_n = (int)nodes;
    b->ou_x = malloc(2 * (size_t)b->ou_n * sizeof(double));
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!b->ou_x || !rng) {
        free(b->ou_x);
        b->ou_x = NULL;
        gsl_rng_free(rng);
        return br_fail(err, BR_ERR_NOMEM, "jitter", "no memory for the jitter path");
    }
    b->ou_y = b->ou_x + b->ou_n;
    gsl_rng_set(rng, generator_seed(p->jitter_seed));
    double decay = exp(-b->ou_dt / T), kick = p->jitter_rms * sqrt(-expm1(-2.0 * b->ou_dt / T));
    b->ou_x[0] = b->ou_y[0] = 0.0;
    for (int k = 1; k < b->ou_n; k++) {
        b->ou_x[k] = decay * b->ou_x[k - 1] + kick * gsl_ran_gaussian_ziggurat(rng, 1.0);
        b->ou_y[k] = decay * b->ou_y[k - 1] + kick * gsl_ran_gaussian_ziggurat(rng, 1.0);
    }
    gsl_rng_free(rng);
    return BR_OK;
}

static enum br_status prepare_time(const struct br_params *p, struct br_beam *b,
                                   struct br_error *err)
{
    const enum br_status bad = BR_ERR_INPUT;
    if (!(p->power_mod >= 0 && p->power_mod <= 1))
        return br_fail(err, bad, "power_mod", "the modulation depth must be 0 to 1, got %g",
                       p->power_mod);
    if (p->power_waveform != BR_WAVE_SINE && p->power_waveform != BR_WAVE_PULSE)
        return br_fail(err, bad, "power_waveform", "unknown waveform %d", (int)p->power_waveform);
    if (p->power_mod > 0 && !(p->power_mod_hz > 0 && p->power_mod_hz <= 1e6))
        return br_fail(err, bad, "power_mod_hz",
                       "a modulated beam needs a frequency above 0 (up to 1e6 Hz), got %g",
                       p->power_mod_hz);
    if (!(p->pulse_duty >= 0 && p->pulse_duty <= 1))
        return br_fail(err, bad, "pulse_duty", "the duty fraction must be 0 to 1, got %g",
                       p->pulse_duty);
    b->waveform = p->power_waveform;
    b->mod = p->power_mod;
    b->mod_hz = p->power_mod_hz;
    b->duty = p->pulse_duty;
    b->mean_scale = 1.0;
    if (p->power_waveform == BR_WAVE_PULSE && p->power_mod > 0) {
        const double mean = 1.0 + p->power_mod * (2.0 * p->pulse_duty - 1.0);
        if (!(mean > 0))
            return br_fail(err, bad, "pulse_duty",
                           "a pulse train of depth 1 with duty 0 is never on: give a duty above 0");
        b->mean_scale = 1.0 / mean;
    }
    b->jitter = p->jitter;
    switch (p->jitter) {
    case BR_JITTER_NONE: break;
    case BR_JITTER_SINE:
    case BR_JITTER_OU:
        if (!(p->jitter_rms >= 0 && p->jitter_rms <= 1e6))
            return br_fail(err, bad, "jitter_rms", "the RMS jitter must be 0 to 1e6 m, got %g",
                           p->jitter_rms);
        if (p->jitter == BR_JITTER_SINE && !(p->jitter_hz > 0 && p->jitter_hz <= 1e6))
            return br_fail(err, bad, "jitter_hz",
                           "sine jitter needs a frequency above 0 (up to 1e6 Hz), got %g",
                           p->jitter_hz);
        if (p->jitter == BR_JITTER_OU && !(p->jitter_time > 0 && p->jitter_time <= 1e9))
            return br_fail(err, bad, "jitter_time",
                           "Ornstein-Uhlenbeck jitter needs a correlation time above 0 (up to "
                           "1e9 s), got %g",
                           p->jitter_time);
        b->jitter_amp = M_SQRT2 * p->jitter_rms; /* a sine's RMS is its amplitude / sqrt 2 */
        b->jitter_hz = p->jitter_hz;
        /* a zero RMS is no jitter: the steady beam, as the limit of a shrinking RMS is */
        if (p->jitter_rms == 0) b->jitter = BR_JITTER_NONE;
        if (b->jitter == BR_JITTER_OU) {
            enum br_status s = ou_path(p, b, err);
            if (s) return s;
        }
        break;
    default: return br_fail(err, bad, "jitter", "unknown jitter %d", (int)p->jitter);
    }
    b->time_varying = b->mod > 0 || b->jitter != BR_JITTER_NONE;
    return BR_OK;
}

enum br_status br_beam_prepare(const struct br_params *p, struct br_beam *b, struct br_error *err)
{
    memset(b, 0, sizeof *b);
    b->type = br_beam_type_find(p->beam);
    if (!b->type) {
        char known[400] = "";
        for (int i = 0; i < br_beam_count() && strlen(known) + 40 < sizeof known; i++) {
            strcat(known, i ? ", " : "");
            strncat(known, kind_at(i)->name, 31);
        }
        return br_fail(err, BR_ERR_INPUT, "beam", "unknown beam '%s' (known: %s)", p->beam, known);
    }
    for (int i = 0; i < 2; i++) {
        if (!(fabs(p->beam_tilt_deg[i]) < 89.0))
            return br_fail(err, BR_ERR_INPUT, i ? "beam_tilt_y" : "beam_tilt_x",
                           "the axis tilt must be under 89 deg, got %g", p->beam_tilt_deg[i]);
        if (!(fabs(p->beam_offset[i]) <= 1e6))
            return br_fail(err, BR_ERR_INPUT, i ? "beam_y" : "beam_x",
                           "the axis offset must be finite, up to 1e6 m, got %g",
                           p->beam_offset[i]);
        b->offset[i] = p->beam_offset[i];
    }
    /* the axis leans toward +X and +Y; its transverse X is X_I made square to it */
    const double deg = M_PI / 180.0;
    b->axis = v3_unit(v3(tan(p->beam_tilt_deg[0] * deg), tan(p->beam_tilt_deg[1] * deg), 1));
    b->xref = v3_unit(v3_sub(v3(1, 0, 0), v3_scale(b->axis, b->axis.x)));
    b->yref = v3_cross(b->axis, b->xref);
    b->relativity = p->relativity;
    if (p->beta > 0 && b->type->family == BR_BEAM_POINT)
        return br_fail(err, BR_ERR_INPUT, "beta",
                       "a frame moving at beta needs a collimated or a propagating beam along "
                       "its motion");
    enum br_status s = b->type->prepare(p, b, err);
    if (!s) s = prepare_time(p, b, err);
    if (s) br_beam_free(b);
    return s;
}

void *br_beam_data(struct br_beam *b, size_t size, struct br_error *err)
{
    b->data = calloc(1, size);
    if (!b->data) br_fail(err, BR_ERR_NOMEM, "beam", "no memory for the %s beam", b->type->name);
    return b->data;
}

void br_beam_free(struct br_beam *b)
{
    if (b->data && b->type && b->type->prepare == registered_prepare && kind_of(b)->free)
        kind_of(b)->free(b->data);
    free(b->data);
    b->data = NULL;
    br_curve_free(&b->curve);
    free(b->ou_x);
    b->ou_x = b->ou_y = NULL;
}

/* ---- views --------------------------------------------------------------------------------- */

static struct br_beam_view view_at(const struct br_model *m, const double *x, double power,
                                   const double jitter[2], const struct br_frame_motion *f)
{
    const struct br_beam *bm = &m->beam;
    mat3 R = q_to_m3(q_normalize(q_load(x + BR_X_QUAT)));
    /* a point of the axis: the source, or where the axis crosses Z = 0 */
    vec3 anchor = br_beam_has_source(bm->type) ? m->source : v3(0, 0, 0);
    anchor.x += bm->offset[0] + jitter[0];
    anchor.y += bm->offset[1] + jitter[1];
    struct br_beam_view v;
    vec3 d = v3_sub(v3_add(v3_load(x + BR_X_POS), v3_scale(bm->axis, f->travel)), anchor);
    /* a collimated beam is the same all along its axis: the anchor slides to the point of the
     * axis nearest the reflector, so that the distances from the axis lose no digits */
    if (bm->type->family == BR_BEAM_COLLIMATED) d = v3_sub(d, v3_scale(bm->axis, v3_dot(d, bm->axis)));
    v.d = m3_tmul_v(R, d);
    v.axis = m3_tmul_v(R, bm->axis);
    v.xref = m3_tmul_v(R, bm->xref);
    v.yref = m3_tmul_v(R, bm->yref);
    v.scale = power * bm->norm / BR_SPEED_OF_LIGHT;
    v.beam = bm;
    v.optics = &m->optics;
    v.moving = bm->relativity;
    v.vel = v.omega = v.frame = v3(0, 0, 0);
    v.wavelength = m->optics.wavelength;
    if (bm->relativity) {
        v.vel = v3_scale(m3_tmul_v(R, v3_load(x + BR_X_VEL)), 1.0 / BR_SPEED_OF_LIGHT);
        v.omega = v3_scale(v3_load(x + BR_X_RATE), 1.0 / BR_SPEED_OF_LIGHT);
        /* the frame moving along the axis at beta: a collimated beam is the same beam there,
         * its intensity times D^2 and its wavelength over D (transverse lengths do not
         * change); other beams' light is carried into it element by element */
        if (f->beta > 0 && bm->type->family == BR_BEAM_COLLIMATED) {
            const double D = br_doppler_along(f->beta);
            v.scale *= D * D;
            v.wavelength /= D;
        } else if (f->beta > 0) {
            v.frame = v3_scale(v.axis, f->beta);
        }
    }
    return v;
}

/* the frame a model's views are taken in: the co-moving frame of free flight at beta, from
 * the start */
static struct br_frame_motion model_frame(const struct br_model *m)
{
    return (struct br_frame_motion){m->p.beta, 0.0};
}

struct br_beam_view br_beam_view(const struct br_model *m, double t, const double *x,
                                 double power)
{
    double j[2];
    br_beam_jitter(&m->beam, t, j);
    const struct br_frame_motion f = model_frame(m);
    return view_at(m, x, power * br_beam_power_factor(&m->beam, t), j, &f);
}

struct br_beam_view br_beam_view_moving(const struct br_model *m, double t, const double *x,
                                        double power, const struct br_frame_motion *f)
{
    double j[2];
    br_beam_jitter(&m->beam, t, j);
    return view_at(m, x, power * br_beam_power_factor(&m->beam, t), j, f);
}

struct br_beam_view br_beam_view_steady(const struct br_model *m, const double *x, double power)
{
    const double none[2] = {0.0, 0.0};
    const struct br_frame_motion f = model_frame(m);
    return view_at(m, x, power, none, &f);
}

void br_radiation_kernel(const struct br_elements *el, const struct br_beam_view *v, double f[3],
                         double t[3])
{
    if (v->beam->type->kernel) v->beam->type->kernel(el, v, f, t);
    else br_radiation_elements(el, v, f, t); /* a registered kind */
}

double br_beam_incident(const struct br_beam_view *v, vec3 p, vec3 *u)
{
    const struct br_beam *b = v->beam;
    vec3 s = v3_add(p, v->d);
    double k = v->scale * BR_SPEED_OF_LIGHT;
    if (b->type->family == BR_BEAM_COLLIMATED) {
        *u = v->axis;
        return k * b->type->profile(b, v3_dot(s, v->xref), v3_dot(s, v->yref));
    }
    if (b->type->family == BR_BEAM_PROPAGATING) {
        /* the field at the point's offsets across the axis and its distance along it; the
         * light along the axis leaned by the kind's lean */
        const double x = v3_dot(s, v->xref), y = v3_dot(s, v->yref);
        double lean[2] = {0.0, 0.0};
        const double I = b->type->field(b, x, y, v3_dot(s, v->axis), lean);
        const vec3 k = v3_add(v->axis, v3_add(v3_scale(v->xref, lean[0]),
                                              v3_scale(v->yref, lean[1])));
        *u = v3_scale(k, 1.0 / v3_norm(k));
        return I > 0.0 ? v->scale * BR_SPEED_OF_LIGHT * I : 0.0;
    }
    double s2 = v3_dot(s, s), sa = v3_dot(s, v->axis);
    *u = s2 > 0 ? v3_scale(s, 1.0 / sqrt(s2)) : v->axis;
    if (!(sa > 0.0) || s2 == 0.0) return 0.0;
    double sx = v3_dot(s, v->xref), perp = s2 - sa * sa;
    double cos2phi = perp > 0.0 ? fmin(1.0, sx * sx / perp) : 1.0;
    return k * b->type->pattern(b, sa / sqrt(s2), cos2phi) / s2;
}

/* the scalar reference in the inertial frame, at the null attitude */
double br_model_intensity(const struct br_model *m, double t, const double r[3],
                          double direction[3])
{
    double x[BR_STATE_MAX] = {0};
    x[BR_X_QUAT + 3] = 1.0;
    struct br_beam_view v = br_beam_view(m, t, x, m->power);
    vec3 u;
    double I = br_beam_incident(&v, v3_load(r), &u);
    if (direction) v3_store(u, direction);
    return I;
}

/* sampled on a logarithmic ladder, then bisected: it asks only the model's intensity, so it
 * serves any beam kind */
double br_model_beam_width(const struct br_model *m, double t, const double point[3],
                           const double direction[3], double span)
{
    const vec3 on = v3_load(point), across = v3_load(direction);
    enum { LADDER = 160 };
    const double lo = 1e-3 * span, step = pow(1e8, 1.0 / LADDER); /* out to 1e5 spans */
    double r[LADDER + 1], e[LADDER + 1], peak = 0;
    for (int k = 0; k <= LADDER; k++) {
        double at[3];
        r[k] = k ? lo * pow(step, k) : 0.0;
        v3_store(v3_add(on, v3_scale(across, r[k])), at);
        e[k] = br_model_intensity(m, t, at, NULL);
        peak = fmax(peak, e[k]);
    }
    if (!(peak > 0)) return 0.0;
    const double edge = peak * exp(-2.0);
    int last = -1;
    for (int k = 0; k <= LADDER; k++)
        if (e[k] >= edge) last = k;
    if (last == LADDER) return r[LADDER];
    double in = r[last], out = r[last + 1];
    for (int i = 0; i < 50 && out - in > 1e-9 * out; i++) {
        double mid = 0.5 * (in + out), at[3];
        v3_store(v3_add(on, v3_scale(across, mid)), at);
        if (br_model_intensity(m, t, at, NULL) >= edge) in = mid;
        else out = mid;
    }
    return 0.5 * (in + out);
}

double br_model_flux(const struct br_model *m, const double r[3])
{
    return br_model_intensity(m, 0.0, r, NULL);
}

int br_model_time_varying(const struct br_model *m) { return m->beam.time_varying; }
double br_model_acceleration(const struct br_model *m) { return m->acceleration; }

void br_model_beam_ray(const struct br_model *m, double t, const double target[3],
                       double origin[3], double dir[3])
{
    const struct br_beam *bm = &m->beam;
    vec3 p = v3_load(target);
    if (bm->type->family == BR_BEAM_COLLIMATED) {
        /* parallel to the axis, from the plane of the source across it, or from a reflector's
         * span upstream when the point is not beyond that plane */
        double along = v3_dot(v3_sub(p, m->source), bm->axis);
        double least = 2.0 * fmax(m->shape.a, m->shape.b);
        v3_store(bm->axis, dir);
        v3_store(v3_sub(p, v3_scale(bm->axis, fmax(along, least))), origin);
        return;
    }
    double j[2];
    br_beam_jitter(bm, t, j);
    vec3 s = v3_add(m->source, v3(bm->offset[0] + j[0], bm->offset[1] + j[1], 0));
    vec3 d = v3_sub(p, s);
    double len = v3_norm(d);
    v3_store(s, origin);
    v3_store(len > 0 ? v3_scale(d, 1.0 / len) : bm->axis, dir);
}

void br_model_beam_axis(const struct br_model *m, double t, const double r[3], double nearest[3],
                        double *offset)
{
    const struct br_beam *bm = &m->beam;
    double j[2];
    br_beam_jitter(bm, t, j);
    /* a point of the axis, as the beam's view takes it: the source, or its crossing of Z = 0 */
    vec3 anchor = br_beam_has_source(bm->type) ? m->source : v3(0, 0, 0);
    anchor.x += bm->offset[0] + j[0];
    anchor.y += bm->offset[1] + j[1];
    vec3 q = v3_sub(v3_load(r), anchor);
    vec3 on = v3_add(anchor, v3_scale(bm->axis, v3_dot(q, bm->axis)));
    v3_store(on, nearest);
    *offset = v3_norm(v3_sub(v3_load(r), on));
}
