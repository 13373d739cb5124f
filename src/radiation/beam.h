/* beams as the radiation force sees them (project docs, beams)
 *
 * A beam kind is a const struct br_beam_type in a file of its own under beams/ and one entry in
 * the table of beam.c. It checks and prepares its coefficients from the params, evaluates its
 * intensity at one point (the scalar reference every test and the flux use), and brings its
 * own vectorised force kernel, instantiated from the template of its family. */
#ifndef BR_BEAM_H
#define BR_BEAM_H

#include <math.h>

#include "beamrider.h"
#include "core/curve.h"
#include "core/vecmath.h"
#include "radiation/optics.h"

struct br_elements;
struct br_model;

/* a beam kind's prepared constants */
struct br_beam {
    const struct br_beam_type *type;
    void *data;          /* the kind's own coefficients, a struct of its file (br_beam_data) */
    double norm;         /* intensity (collimated) or pattern (point) per watt; propagating:
                          * 1 (its field is the intensity per watt) */
    struct br_curve curve; /* table kinds: the resampled table */
    /* where the beam is: axis direction, its transverse axes (inertial), axis offset */
    vec3 axis, xref, yref;
    double offset[2];
    /* time variation */
    int time_varying;
    enum br_waveform waveform;
    double mod, mod_hz, duty;
    double mean_scale;   /* 1 / the mean of 1 + m w(t): the power given is the mean */
    int relativity;
    enum br_jitter jitter;
    double jitter_amp, jitter_hz;
    double ou_dt;        /* Ornstein-Uhlenbeck path: node spacing, s */
    int ou_n;
    double *ou_x, *ou_y; /* the seeded path at nodes 0 .. ou_n - 1 */
};

/* Where the beam is, seen from the reflector body frame, for one state and time. */
struct br_beam_view {
    vec3 d;      /* point source, propagating beam: R^T (r_O - r_s); collimated:
                  * R^T (r_O - a point of the axis) */
    vec3 axis;   /* beam axis in frame A */
    vec3 xref;   /* the beam's transverse X (clock-angle reference) in frame A */
    vec3 yref;   /* its transverse Y */
    double scale;  /* P(t) norm / c: force per (pattern or profile) x area */
    const struct br_beam *beam;
    const struct br_optics *optics;
    /* relativity: the reflector's origin's velocity and its angular rate over c (frame A), so
     * that an element at p moves at beta = vel + omega x p in the frame the force is taken in;
     * moving 0: the light is taken at rest (relativity off) */
    int moving;
    vec3 vel, omega;
    /* that frame's velocity over c relative to the lab (frame A), when the light must be
     * carried into it element by element (a beam not collimated along the motion; a collimated
     * one is the same beam there, scale times D^2); 0: the frame is the lab's */
    vec3 frame;
    double wavelength; /* m, the light's in that frame on the axis (0: not given) */
};

/* the view's light must be carried into its frame element by element (v->frame not 0) */
static inline int br_view_framed(const struct br_beam_view *v)
{
    return v->frame.x != 0 || v->frame.y != 0 || v->frame.z != 0;
}

/* a frame in free flight moving along the beam's axis: its speed (a fraction of c; used with
 * relativity) and how far its origin has gone along the axis since the start (m) */
struct br_frame_motion {
    double beta, travel;
};

/* point: a pattern G(cos theta, cos^2 phi) / r^2 from the source; collimated: a profile across
 * the axis, the same at every z; propagating: a field that changes along the axis downstream
 * of the source (a diffracting beam), known at (x, y, z) */
enum br_beam_family { BR_BEAM_POINT, BR_BEAM_COLLIMATED, BR_BEAM_PROPAGATING };

struct br_beam_type {
    const char *name;
    enum br_beam_family family;
    const char *description;
    /* check the kind's params and fill k, norm and curve (the offset, tilt and time variation
     * are the table's); BR_ERR_INPUT naming the field */
    enum br_status (*prepare)(const struct br_params *p, struct br_beam *b, struct br_error *err);
    /* point sources: the pattern G(cos theta, cos^2 phi) relative to norm; collimated: the
     * profile at transverse offsets (x, y) from the axis, relative to norm */
    double (*pattern)(const struct br_beam *b, double cos_theta, double cos2phi);
    double (*profile)(const struct br_beam *b, double x, double y);
    /* force and torque about A's origin, frame A, on the elements (NULL: a registered kind's,
     * summed element by element) */
    void (*kernel)(const struct br_elements *el, const struct br_beam_view *v, double f[3],
                   double t[3]);
    /* the parameters of the table the kind reads, space-separated (the others of other kinds
     * do nothing with it: br_param_no_effect) */
    const char *reads;
    /* relativity: the kernel with each element's light in its rest frame (NULL: the staged
     * force's per-element path) */
    void (*moving_kernel)(const struct br_elements *el, const struct br_beam_view *v,
                          double f[3], double t[3]);
    /* propagating beams: the intensity per watt (W/m^2 for 1 W) at transverse offsets (x, y)
     * from the axis, z > 0 downstream of the source (0 at z <= 0), and the light's lean there:
     * it travels along axis + lean[0] xref + lean[1] yref, made unit. The intensity is that of
     * the light along its own direction; its flux through a plane across the axis is that
     * times the direction's cosine with the axis */
    double (*field)(const struct br_beam *b, double x, double y, double z, double lean[2]);
};

/* the source is a point of the axis, which the view's d is taken from (point and propagating
 * beams; a collimated beam's axis has no source) */
static inline int br_beam_has_source(const struct br_beam_type *t)
{
    return t->family != BR_BEAM_COLLIMATED;
}

/* beam.c: the table, preparation, views and the scalar reference */
const struct br_beam_type *br_beam_type_find(const char *name);
enum br_status br_beam_prepare(const struct br_params *p, struct br_beam *b, struct br_error *err);
void br_beam_free(struct br_beam *b);
/* the kind's data of `size` bytes, zeroed, into b->data (a kind's prepare calls it; freed with
 * the beam) */
void *br_beam_data(struct br_beam *b, size_t size, struct br_error *err);
/* the beam's power factor and axis offset (X, Y) at time t */
double br_beam_power_factor(const struct br_beam *b, double t);
void br_beam_jitter(const struct br_beam *b, double t, double out[2]);
/* a pulsed beam's next edge after t (the power jumps there; from that time on it has its new
 * value, up to the time before it the old one), INFINITY when the power has no jumps */
double br_beam_next_edge(const struct br_beam *b, double t);
/* intensity (W/m^2 for the view's power) and unit direction of the light at p (frame A) */
double br_beam_incident(const struct br_beam_view *v, vec3 p, vec3 *u);

/* radiation force and torque on the elements, frame A, torque about the origin of A: the
 * beam kind's kernel */
void br_radiation_kernel(const struct br_elements *el, const struct br_beam_view *b,
                         double f[3], double t[3]);
/* the beam seen from frame A at time t and state x for transmitted power `power` (W): its
 * modulation and jitter at t applied; steady: neither */
struct br_beam_view br_beam_view(const struct br_model *m, double t, const double *x,
                                 double power);
struct br_beam_view br_beam_view_steady(const struct br_model *m, const double *x, double power);
/* the same, seen from a frame moving along the axis (an acceleration run's); t the lab time */
struct br_beam_view br_beam_view_moving(const struct br_model *m, double t, const double *x,
                                        double power, const struct br_frame_motion *f);

/* the laser array's params, for the kind named (beams/array.c: the array and capture beams) */
enum br_status br_beam_array_check(const struct br_params *p, const char *kind,
                                   struct br_error *err);

/* the memo's beam density at s from the source (beams/cosn.c) */
double br_beam_density(double power, const double n[2], vec3 s);

#define BR_SPEED_OF_LIGHT 299792458.0

/* the beam's 1/e^2 radius (m) at the inertial point `on` of its axis at time t, along the unit
 * vector `across` square to the axis: the outermost distance where the intensity falls to e^-2
 * of its largest value on that line (0 when the beam does not reach the line); span sizes the
 * search (a thousandth of it to 1e5 times it) */
double br_model_beam_width(const struct br_model *m, double t, const double on[3],
                           const double across[3], double span);

#endif
