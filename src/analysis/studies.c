/* what the studies decide beyond running points: when a boundary mirrors into four quadrants,
 * how the shares of a map run on several processes merge, the fast numerics and default axes of
 * a map, a sweep's stable ranges and failures, the distinct frequencies of a linearisation,
 * which parameters a run does not use and the memo's estimates for a case (the report's series,
 * searches and memo numbers: series.c, searches.c, memo_check.c). Every client (the command
 * line, the Python package) takes them from here, so that they agree. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/error.h"
#include "radiation/beam.h"
#include "geometry/shape.h"

/* ---- the boundary's quadrants -------------------------------------------------------------- */

/* the case must be unchanged by the reflections x -> -x and y -> -y each. The reflector (its
 * half-spans a, b and beam exponents n_x, n_y may differ: each is even in its own coordinate),
 * the beam and the source on the z axis, no lateral gravity, mast offsets r1, r2 on the z axis,
 * hinge axes along x or y (a reflection maps them onto themselves, up to sign) at zero angle and
 * rate, and a start at rest apart from the (x, y) offset: no velocity, attitude or rate (a spin
 * turns the other way in a mirror). The beam's axis neither moved nor tilted, no jitter (a path
 * across the beam has no mirror image), and a ring beam's lobes even in number (x -> -x maps a
 * lobe at angle a to pi - a, another lobe only when K is even). */
int br_boundary_symmetric(const struct br_params *p)
{
    const struct br_initial *ic = &p->initial;
    int sym = 1;
    for (int i = 0; i < 2; i++) sym &= p->beam_offset[i] == 0 && p->beam_tilt_deg[i] == 0;
    sym &= p->jitter == BR_JITTER_NONE || p->jitter_rms == 0;
    sym &= strcmp(p->beam, "ring") || p->ring_lobes % 2 == 0 || p->ring_radius == 0;
    for (int i = 0; i < 3; i++)
        sym &= ic->velocity[i] == 0 && ic->attitude_deg[i] == 0 && ic->rate_deg_s[i] == 0;
    sym &= p->source[0] == 0 && p->source[1] == 0 && p->gravity[0] == 0 && p->gravity[1] == 0;
    sym &= p->r1[0] == 0 && p->r1[1] == 0 && p->r2[0] == 0 && p->r2[1] == 0;
    for (int j = 0; j < 2; j++) {
        const double *e = p->joint_axis[j];
        int along_x = e[1] == 0 && e[2] == 0, along_y = e[0] == 0 && e[2] == 0;
        sym &= (p->hinge_locked[j] || along_x || along_y) && p->hinge_angle_deg[j] == 0 &&
               p->hinge_rate_deg_s[j] == 0;
    }
    return sym;
}

void br_boundary_mirror(const double *x, const double *y, int n, double *x4, double *y4,
                        int *quadrant)
{
    /* quadrants 2 and 4 run backwards, so that the curve goes on round the origin */
    for (int q = 0, j = 0; q < 4; q++)
        for (int k = 0; k < n; k++, j++) {
            int i = q % 2 ? n - 1 - k : k;
            x4[j] = (q == 1 || q == 2 ? -1 : 1) * x[i];
            y4[j] = (q >= 2 ? -1 : 1) * y[i];
            if (quadrant) quadrant[j] = q + 1;
        }
}

/* ---- a map's shares ------------------------------------------------------------------------ */

/* each point's status and t_end, then the rays; -inf where the share does not hold it, so that
 * the largest over the shares is the one that does. A ray with no crossing (NaN) goes as -1,
 * below every radius (a NaN would not survive a maximum) */
size_t br_domain_share_size(int64_t count, int nrays)
{
    return 2 * (size_t)(count > 0 ? count : 0) + (size_t)(nrays > 0 ? nrays : 0);
}

void br_domain_share_pack(const struct br_domain_point *pts, int64_t count, const double *rays,
                          int nrays, int rank, int ranks, double *buf)
{
    if (ranks < 1) ranks = 1;
    for (int64_t i = 0; i < count; i++) {
        int mine = i % ranks == rank;
        buf[2 * i] = mine ? (double)pts[i].status : -INFINITY;
        buf[2 * i + 1] = mine ? pts[i].t_end : -INFINITY;
    }
    double *r = buf + 2 * count;
    for (int k = 0; k < nrays; k++)
        r[k] = k % ranks == rank ? (isnan(rays[k]) ? -1.0 : rays[k]) : -INFINITY;
}

void br_domain_share_merge(double *into, const double *buf, size_t size)
{
    for (size_t i = 0; i < size; i++)
        if (buf[i] > into[i]) into[i] = buf[i];
}

void br_domain_share_unpack(const double *buf, struct br_domain_point *pts, int64_t count,
                            double *rays, int nrays)
{
    for (int64_t i = 0; i < count; i++) {
        if (buf[2 * i] == -INFINITY) continue;
        pts[i].status = (enum br_status)(int)buf[2 * i];
        pts[i].t_end = buf[2 * i + 1];
    }
    const double *r = buf + 2 * count;
    for (int k = 0; k < nrays; k++)
        if (r[k] != -INFINITY) rays[k] = r[k] < 0 ? NAN : r[k];
}

/* ---- a map's default grid ------------------------------------------------------------------ */

int br_domain_default_axes(const struct br_model *m, struct br_sweep_axis axes[2])
{
    double R;
    br_model_bounds(m, &R, NULL, NULL);
    axes[0] = (struct br_sweep_axis){"x0", -R, R, R / 10};
    axes[1] = (struct br_sweep_axis){"y0", -R, R, R / 10};
    return 2;
}

void br_domain_rays_default(const struct br_sweep_axis *axes, double *rmax, double *dr,
                            double *tol)
{
    *dr = axes[0].step;
    *rmax = fmax(fabs(axes[0].from), fabs(axes[0].to));
    *tol = *dr / 64;
}

/* ---- a sweep's stable ranges --------------------------------------------------------------- */

int br_sweep_stable_ranges(const struct br_sweep_point *pts, int n, int floquet,
                           double (*ranges)[2], int max)
{
    int count = 0;
    for (int i = 0; i < n; i++) {
        int j = i;
        /* without spin the two tests agree: points with no Floquet result use the eigenvalues */
        while (j < n && pts[j].status == BR_OK &&
               br_verdict_stable(floquet && pts[j].has_floquet ? pts[j].floquet.verdict
                                                               : pts[j].eig.verdict))
            j++;
        if (j == i) continue;
        if (ranges && count < max) {
            ranges[count][0] = pts[i].value[0];
            ranges[count][1] = pts[j - 1].value[0];
        }
        count++;
        i = j - 1;
    }
    return count;
}

/* ---- a linearisation's distinct frequencies ------------------------------------------------ */

void br_stability_frequencies(const struct br_stability *st, double *pendulum_low,
                              double *pendulum_high, double *hopping)
{
    double low = 0, high = 0, hop = 0;
    for (int i = 0; i < st->n; i++) {
        double f = st->mode[i].im;
        if (f <= 0) continue;
        if (st->mode[i].kind == BR_MODE_HOPPING) hop = f;
        else if (st->mode[i].kind == BR_MODE_PENDULUM) {
            if (low == 0 || f < low) low = f;
            if (f > high) high = f;
        }
    }
    *pendulum_low = low;
    *pendulum_high = high;
    *hopping = hop;
}

/* ---- parameters that do nothing ---------------------------------------------------------- */

/* 1 when the space-separated list holds name */
static int listed(const char *list, const char *name)
{
    const size_t n = strlen(name);
    for (const char *s = list; s && *s;) {
        const size_t k = strcspn(s, " ");
        if (k == n && !strncmp(s, name, n)) return 1;
        s += k;
        s += strspn(s, " ");
    }
    return 0;
}

/* the kinds (beams or shapes) whose `reads` hold name, as "the a, b and c", into out: 0 when
 * none does */
static int readers(int count, const char *(*reads_of)(int), const char *(*name_of)(int),
                   const char *name, char *out, size_t size)
{
    int found = 0, total = 0;
    for (int i = 0; i < count; i++) total += listed(reads_of(i), name);
    out[0] = '\0';
    for (int i = 0; i < count; i++) {
        if (!listed(reads_of(i), name)) continue;
        size_t n = strlen(out);
        snprintf(out + n, size - n, "%s%s", found == 0 ? "the " : found + 1 == total ? " and " : ", ",
                 name_of(i));
        found++;
    }
    return found;
}

static const char *beam_reads(int i) { return br_beam_type_find(br_beam_name(i))->reads; }
static const char *shape_reads(int i) { return br_shape_type_find(br_shape_name(i))->reads; }
static const char *optics_reads(int i) { return br_optics_kind_find(br_optics_name(i))->reads; }

static int names_one_of(const char *name, const char *list) { return listed(list, name); }

int br_param_no_effect(const struct br_params *p, const char *name, char *why, size_t size)
{
    char kinds[256];
    const struct br_beam_type *beam = br_beam_type_find(p->beam);
    const struct br_shape_type *shape = br_shape_type_find(p->shape_kind);
    const struct br_optics_kind *optics = br_optics_kind_find(p->optics);
    const int mesh = shape && shape->hit && !strcmp(shape->name, "mesh");
    /* (the film's shares; another kind's absorption is its own) */
    const int absorbs = strcmp(p->optics, "film") || p->optics_table[0] ||
                        1.0 - p->reflectivity - p->diffuse - p->transmittance > 0.0;
#define NO_EFFECT(...) (snprintf(why, size, __VA_ARGS__), 1)
    if (mesh && names_one_of(name, "elements elements_x elements_y gauss_radial gauss_angular "
                                   "quadrature"))
        return NO_EFFECT("the analytic shapes' quadrature; a mesh's elements are its facets' "
                         "pieces (mesh_subdivision)");
    if (mesh && names_one_of(name, "span half_span_x half_span_y"))
        return NO_EFFECT("the analytic shapes' base; a mesh's extent is its own (its radius "
                         "sets the default bound)");
    if (p->quadrature == BR_QUAD_POLAR_GAUSS &&
        names_one_of(name, "elements elements_x elements_y"))
        return NO_EFFECT("the memo grid's elements; this run uses polar Gauss elements "
                         "(gauss_radial, gauss_angular; quadrature=memo, as in the memo's "
                         "numerics, selects the memo grid)");
    if (p->quadrature == BR_QUAD_MEMO_GRID && names_one_of(name, "gauss_radial gauss_angular"))
        return NO_EFFECT("polar Gauss nodes; this run uses the memo grid (elements; "
                         "quadrature=gauss selects polar Gauss)");
    if (br_beam_collimated(p->beam) == 1 &&
        (!strcmp(name, "distance") || !strncmp(name, "source_", 7)))
        return NO_EFFECT("the point source's; this run's beam is collimated (beam_x, beam_y, "
                         "beam_tilt_x, beam_tilt_y place its axis)");
    /* (the wavelength is read by beams and optics alike: its own rule below) */
    if (beam && !listed(beam->reads, name) && strcmp(name, "wavelength") &&
        readers(br_beam_count(), beam_reads, br_beam_name, name, kinds, sizeof kinds))
        return NO_EFFECT("a parameter of %s beams; this run's beam is '%s' (beam=NAME selects "
                         "another; 'beamrider help beams' lists them)",
                         kinds, p->beam);
    if (shape && !listed(shape->reads, name) &&
        readers(br_shape_count(), shape_reads, br_shape_name, name, kinds, sizeof kinds))
        return NO_EFFECT("a parameter of the %s shape%s; this run's shape is '%s' (shape=NAME "
                         "selects another; 'beamrider help shapes' lists them)",
                         kinds + 4, strchr(kinds + 4, ' ') ? "s" : "", p->shape_kind);
    if (optics && !listed(optics->reads, name) && strcmp(name, "wavelength") &&
        readers(br_optics_count(), optics_reads, br_optics_name, name, kinds, sizeof kinds))
        return NO_EFFECT("a parameter of %s optics; this run's optics kind is '%s' (optics=NAME "
                         "selects another; 'beamrider help optics' lists them)",
                         kinds, p->optics);
    if (!strcmp(name, "wavelength") && optics && !listed(optics->reads, name) &&
        !(beam && listed(beam->reads, name)))
        return NO_EFFECT("the light's wavelength; neither this run's optics ('%s') nor its beam "
                         "('%s') depends on it",
                         p->optics, p->beam);
    if (!p->relativity && !strcmp(name, "beta"))
        return NO_EFFECT("the co-moving frame's speed; this run takes light at rest "
                         "(relativity=1 transforms it)");
    if (p->frame != BR_FRAME_FREE &&
        names_one_of(name, "laser_off_time laser_off_distance laser_off_beta power_ramp "
                           "power_ramp_time"))
        return NO_EFFECT("the acceleration run's laser (beamrider accelerate, in free flight); "
                         "this run levitates under a steady beam (frame=free selects free "
                         "flight)");
    if (p->power_ramp_time == 0.0 && !strcmp(name, "power_ramp"))
        return NO_EFFECT("the power ramp's shape; this run's power is full from the start "
                         "(power_ramp_time, the ramp's duration, turns it on)");
    if (p->frame == BR_FRAME_FREE && !strncmp(name, "gravity", 7))
        return NO_EFFECT("gravity; in free flight the beam's acceleration takes its place "
                         "(frame=levitation selects gravity)");
    if (br_params_integrator(p)->adaptive && !strcmp(name, "step"))
        return NO_EFFECT("RK4's fixed step; this run uses the adaptive integrator (max_step, "
                         "tolerance; integrator=rk4, as in the memo's numerics, selects RK4)");
    if (!br_params_integrator(p)->adaptive && names_one_of(name, "max_step tolerance"))
        return NO_EFFECT("the adaptive integrator's; this run uses fixed-step RK4 (step; "
                         "integrator=rk8pd selects the adaptive one)");
    if (p->jitter == BR_JITTER_NONE && names_one_of(name, "jitter_rms jitter_hz jitter_time "
                                                          "jitter_seed"))
        return NO_EFFECT("the pointing jitter's; this run's beam does not jitter (jitter=sine "
                         "or jitter=ou selects it)");
    if (p->jitter != BR_JITTER_SINE && !strcmp(name, "jitter_hz"))
        return NO_EFFECT("the sine jitter's frequency; this run's jitter is an "
                         "Ornstein-Uhlenbeck process (jitter_time, jitter_seed)");
    if (p->jitter != BR_JITTER_OU && names_one_of(name, "jitter_time jitter_seed"))
        return NO_EFFECT("the Ornstein-Uhlenbeck jitter's; this run's jitter is a sine "
                         "(jitter_hz; jitter=ou selects the random one)");
    if (p->power_mod == 0.0 && names_one_of(name, "power_mod_hz power_waveform pulse_duty"))
        return NO_EFFECT("the power modulation's; this run's power is steady (power_mod, the "
                         "depth, turns it on)");
    if (p->power_waveform != BR_WAVE_PULSE && !strcmp(name, "pulse_duty"))
        return NO_EFFECT("the pulse train's duty; this run's modulation is a sine "
                         "(power_waveform=pulse selects pulses)");
    if (p->spinup == BR_SPINUP_NONE &&
        names_one_of(name, "spinup_torque spinup_start spinup_time spinup_table"))
        return NO_EFFECT("the spin-up torque's; this run has none (spinup=constant, ramp or "
                         "table selects one)");
    if (p->spinup == BR_SPINUP_TABLE && names_one_of(name, "spinup_torque spinup_start "
                                                           "spinup_time"))
        return NO_EFFECT("the constant and ramp spin-up's; this run's torque comes from "
                         "spinup_table");
    if (p->spinup != BR_SPINUP_TABLE && !strcmp(name, "spinup_table"))
        return NO_EFFECT("the table spin-up's file; this run's torque is a %s profile "
                         "(spinup=table reads the file)",
                         p->spinup == BR_SPINUP_CONSTANT ? "constant" : "ramp");
    if (!absorbs && names_one_of(name, "emissivity_front emissivity_back"))
        return NO_EFFECT("the re-emission of absorbed light; this reflector absorbs nothing "
                         "(reflectivity + diffuse + transmittance = 1)");
    if (p->mast == BR_MAST_NONE &&
        (!strncmp(name, "tube_", 5) || !strncmp(name, "ball_", 5) || !strncmp(name, "r1_", 3) ||
         !strncmp(name, "r2_", 3) || !strncmp(name, "hinge", 5) || !strncmp(name, "slider", 6) ||
         names_one_of(name, "mast_length")))
        return NO_EFFECT("the mast's; this vehicle has none (mast=tube gives it the memo's "
                         "mast and ballast ball)");
    for (int k = 0; k < 2; k++) {
        char axis[3][24];
        snprintf(axis[0], sizeof axis[0], "hinge_freq_%d", k + 1);
        snprintf(axis[1], sizeof axis[1], "hinge_damping_%d", k + 1);
        snprintf(axis[2], sizeof axis[2], "hinge%d_rate0", k + 1);
        const int both = p->hinge_locked[0] && p->hinge_locked[1] &&
                         names_one_of(name, "hinge_freq hinge_damping");
        if (p->hinge_locked[k] && (both || !strcmp(name, axis[0]) || !strcmp(name, axis[1]) ||
                                   !strcmp(name, axis[2])))
            return NO_EFFECT("a hinge axis's spring, dashpot or rate; this run's hinge axis %d is "
                             "locked (hinge_locked_%d=0 releases it)",
                             k + 1, k + 1);
    }
    if (p->slider_locked && names_one_of(name, "slider_freq slider_damping slider_rate0"))
        return NO_EFFECT("the sliding joint's spring, dashpot or rate; this run's slider is "
                         "locked (slider_locked=0 releases it)");
#undef NO_EFFECT
    return 0;
}

/* ---- the memo's estimates -------------------------------------------------------------------- */

enum br_status br_params_hop_estimate(const struct br_params *p, double *w, struct br_error *err)
{
    *w = NAN;
    if (strcmp(p->beam, "cosn"))
        return br_fail(err, BR_ERR_UNSUPPORTED, "beam",
                       "the hopping estimate is only for the memo's cos^n beam, not the %s beam",
                       p->beam);
    const int on_axis = p->source[0] == 0 && p->source[1] == 0 && p->beam_offset[0] == 0 &&
                        p->beam_offset[1] == 0 && p->beam_tilt_deg[0] == 0 &&
                        p->beam_tilt_deg[1] == 0;
    if (p->half_span[0] != p->half_span[1] || p->power_index[0] != p->power_index[1] || !on_axis)
        return br_fail(err, BR_ERR_UNSUPPORTED, "span",
                       "the hopping estimate is only for a circular reflector in a circular beam "
                       "on its axis");
    const double g = sqrt(p->gravity[0] * p->gravity[0] + p->gravity[1] * p->gravity[1] +
                          p->gravity[2] * p->gravity[2]);
    *w = br_hop_estimate(2 * p->half_span[0], -p->source[2], p->power_index[0], g);
    return BR_OK;
}

int br_params_cone_single_bounce(const struct br_params *p, double *height, double *limit)
{
    *height = *limit = NAN;
    if (strcmp(p->shape_kind, "polynomial") || !(p->shape[1] < 0.0)) return -1;
    for (int k = 2; k < p->shape_terms; k++)
        if (p->shape[k] != 0.0) return -1;
    *height = -p->shape[1];
    *limit = tan(M_PI / 6) * fmin(p->half_span[0], p->half_span[1]);
    return *height < *limit;
}

/* ---- a sweep's failed points --------------------------------------------------------------- */

int br_sweep_failures(const struct br_sweep_point *pts, int n, int *first)
{
    int count = 0;
    if (first) *first = -1;
    for (int i = 0; i < n; i++)
        if (pts[i].status != BR_OK) {
            if (first && count == 0) *first = i;
            count++;
        }
    return count;
}
