/* default inputs, the built-in cases, the parameter table and the input checks */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "params.h"

struct br_params br_params_default(void)
{
    struct br_params p;
    memset(&p, 0, sizeof p);
    p.areal_density_g_m2 = 5.0;
    p.half_span[0] = p.half_span[1] = 0.11;
    p.elements[0] = p.elements[1] = 25;
    p.shape_terms = 5;
    p.shape[1] = -0.06;
    p.r1[2] = -0.33;
    p.tube_density = 4510.0;
    p.tube_radius = 0.5e-3;
    p.tube_thickness = 0.2e-3;
    p.ball_density = 11300.0;
    p.ball_radius = 5.0e-3;
    p.hinge_locked[0] = p.hinge_locked[1] = 1;
    p.joint_axis[0][0] = 1.0;
    p.joint_axis[1][1] = 1.0;
    p.hinge_freq_hz[0] = p.hinge_freq_hz[1] = 0.008;
    p.hinge_damping_ratio[0] = p.hinge_damping_ratio[1] = 0.006;
    p.slider_locked = 1;
    p.slider_freq_hz = 1.0;
    p.slider_damping_ratio = 0.2;
    p.gravity[2] = -9.807;
    p.source[2] = -0.4;
    p.power_index[0] = p.power_index[1] = 2.5;
    p.reflectivity = 1.0;
    p.power_trim = 1;
    snprintf(p.beam, sizeof p.beam, "cosn");
    snprintf(p.optics, sizeof p.optics, "film");
    p.film_substrate = 1.0;
    snprintf(p.shape_kind, sizeof p.shape_kind, "polynomial");
    p.mesh_scale = 1.0;
    p.mesh_subdivision = -1;
    p.mesh_normals = BR_MESH_FLAT;
    p.beam_order = 2.0;
    p.beam_quality = 1.0;
    p.ring_lobes = 4;
    p.pulse_duty = 0.5;
    p.jitter_seed = 1;
    p.bounces = 1;
    p.quadrature = BR_QUAD_POLAR_GAUSS;
    p.gauss_radial = 8;
    p.gauss_angular = 32;
    p.integrator = BR_INTEGRATOR_RK8PD;
    p.tolerance = 1e-10;
    p.max_step = 0.5;
    p.bound_tilt_deg = 45.0;
    p.step = 0.005;
    p.final_time = 100.0;
    p.output_dt = 0.1;
    p.initial.position[0] = 0.02; /* well inside P*'s domain of stability */
    p.initial.position[1] = 0.01;
    p.boundary_start[0] = 0.055;
    p.boundary_increment[0] = p.boundary_increment[1] = 0.002;
    return p;
}

void br_params_use_memo_numerics(struct br_params *p)
{
    p->quadrature = BR_QUAD_MEMO_GRID;
    p->integrator = BR_INTEGRATOR_RK4;
}

void br_params_use_fast_numerics(struct br_params *p)
{
    p->quadrature = BR_QUAD_POLAR_GAUSS;
    p->integrator = BR_INTEGRATOR_RK8PD;
    p->gauss_radial = 6;
    p->gauss_angular = 24;
    p->tolerance = 1e-8;
}

const char *br_default_case(void) { return "fig18"; }

const char *const br_case_names[] = {"fig18",           "p-star",         "damped34",
                                     "damped34-released", "damped34-slider", "laser-gaussian",
                                     "starshot",          NULL};

const char *br_case_description(const char *name)
{
    if (!strcmp(name, "p-star"))
        return "the nominal 22 cm cone, 6 cm high, 33 cm mast, n = 2.5 (neutrally stable), "
               "started 2 cm, 1 cm off the axis";
    if (!strcmp(name, "fig18"))
        return "P* at n = 2.3 started 4 cm, 2 cm off the beam axis, 100 s (memo Figure 18)";
    if (!strcmp(name, "damped34"))
        return "34 cm cone, 9 cm high, hinge locked, 0.008 Hz / 0.006 springs, 4560 s";
    if (!strcmp(name, "damped34-released"))
        return "the 34 cm case with both hinge axes released: the springs and dashpots act";
    if (!strcmp(name, "damped34-slider"))
        return "the 34 cm case released, plus a 1 Hz / 0.2 sliding joint along the mast that "
               "damps the hopping mode, started 3 mm high (completely damped)";
    if (!strcmp(name, "laser-gaussian"))
        return "P*'s cone and mast in free flight on a 2 MW collimated Gaussian beam of waist "
               "w = a = 11 cm (a0 = 1.26 m/s^2), started 2 cm, 1 cm off the axis";
    if (!strcmp(name, "starshot"))
        return "a 4 m spherical cap (R = 4 m) of 1 g/m^2 with a 1 g payload at its apex, no mast, "
               "spun at 10 000 deg/s, on 100 GW at 1064 nm from a 10 km array (the capture "
               "beam), started on the axis (docs/starshot.md)";
    return NULL;
}

enum br_status br_params_case(const char *name, struct br_params *p, struct br_error *err)
{
    *p = br_params_default();
    if (!strcmp(name, "p-star")) return BR_OK;
    if (!strcmp(name, "laser-gaussian")) {
        /* a light sail: the memo's P* vehicle, no gravity, pushed along a collimated Gaussian
         * beam whose 1/e^2 radius is the reflector's radius (86 % of the power on the sail).
         * The power is given, not trimmed; the run follows the co-accelerating frame, with
         * the model's free-flight bounds (docs/laser.md) */
        snprintf(p->beam, sizeof p->beam, "gaussian");
        p->beam_waist = p->half_span[0];
        p->frame = BR_FRAME_FREE;
        p->power_trim = 0;
        p->power_w = 2.0e6;
        p->gravity[2] = 0.0;
        return BR_OK;
    }
    if (!strcmp(name, "starshot")) {
        /* a Starshot-class light sail on the laser of the mission studies (docs/starshot.md).
         * The sail: 4 m across, Parkin 2018's cost-optimal 4.1 m rounded; a spherical cap of
         * radius of curvature 4 m (0.54 m deep: no reflected ray strikes it again); 1 g/m^2,
         * the areal density of Lubin 2016's default case (13.5 g on the cap's 13.47 m^2); the
         * 1 g payload of Starshot and Lubin 2016 as a point at the apex; no mast. */
        snprintf(p->shape_kind, sizeof p->shape_kind, "sphere");
        p->half_span[0] = p->half_span[1] = 2.0;
        p->curvature_radius = 4.0;
        p->areal_density_g_m2 = 1.0;
        p->mast = BR_MAST_NONE;
        p->apex_mass = 1e-3;
        /* spin about the axis: a mast-less cap is never stable unspun (Popova et al. 2017: its
         * centre of mass, 2 cm behind the apex, is not beyond the centre of curvature, 4 m
         * upstream); the Floquet test finds it neutrally stable from 8000-9000 deg/s at launch
         * (spin thresholds go as the root of the thrust, docs/shapes.md). 10 000 deg/s: 27.8 turns/s, a rim speed of
         * 349 m/s */
        p->initial.rate_deg_s[2] = 10000.0;
        p->linearization.rate_deg_s[2] = 10000.0;
        /* the laser: 100 GW at 1064 nm from a 10 km circular array (Kulkarni, Lubin & Zhang
         * 2018; Lubin 2016), as the capture beam: all the power on the sail out to
         * L0 = d D / (2 lambda 1.22) = 1.54e10 m, spreading beyond. Its source 10 km upstream */
        snprintf(p->beam, sizeof p->beam, "capture");
        p->array_diameter = 1e4;
        p->array_shape = BR_ARRAY_CIRCLE;
        p->wavelength = 1064e-9;
        p->source[2] = -1e4;
        p->frame = BR_FRAME_FREE;
        p->power_trim = 0;
        p->power_w = 100e9;
        p->gravity[2] = 0.0;
        /* optics: a near-perfect mirror absorbing 1e-5 of the light (the order of the
         * absorptance the Starshot sail studies ask for, Atwater et al. 2018, Nature Materials
         * 17:861), radiating from
         * both faces with emissivity 0.1 (an assumed value for a sub-micron dielectric film) */
        p->reflectivity = 1.0 - 1e-5;
        p->emissivity[0] = p->emissivity[1] = 0.1;
        /* numerics: the built-in defaults (case files cannot hold them); a long run takes
         * --set gauss_radial=4 --set gauss_angular=16 --set tolerance=1e-8 (docs/starshot.md) */
        /* started on the axis, untilted: the reference flight. The capture beam restores no
         * offset, and a rim off the beam's sharp edge tips the sail (docs/starshot.md) */
        p->initial.position[0] = 0.0;
        p->initial.position[1] = 0.0;
        p->final_time = 10.0;
        p->output_dt = 0.005; /* 7 rows a turn */
        return BR_OK;
    }
    /* the memo's Figure-18 offset, used by its damped runs too */
    p->initial.position[0] = 0.04;
    p->initial.position[1] = 0.02;
    if (!strcmp(name, "fig18")) {
        p->power_index[0] = p->power_index[1] = 2.3;
        return BR_OK;
    }
    if (!strncmp(name, "damped34", 8)) {
        p->half_span[0] = p->half_span[1] = 0.17;
        p->shape[1] = -0.09;
        p->output_dt = 0.1; /* the memo's 1 s would alias the 1 Hz hop */
        p->final_time = 4560.0;
        if (!strcmp(name, "damped34")) return BR_OK;
        p->hinge_locked[0] = p->hinge_locked[1] = 0;
        if (!strcmp(name, "damped34-released")) return BR_OK;
        /* started 3 mm high on the axis: the hop the slider is there to damp. (From the
         * Figure-18 offset this 1 Hz slider falls over: its vertical motion locks onto twice
         * the 0.51 Hz pendulum frequency; docs/model.md, the sliding joint) */
        p->slider_locked = 0;
        p->initial.position[0] = p->initial.position[1] = 0.0;
        p->initial.position[2] = 0.003;
        p->final_time = 60.0;
        p->output_dt = 0.05;
        if (!strcmp(name, "damped34-slider")) return BR_OK;
    }
    return br_fail(err, BR_ERR_INPUT, "case",
                   "unknown case '%s' (known: fig18, p-star, damped34, damped34-released, "
                   "damped34-slider, laser-gaussian, starshot)",
                   name);
}

/* ---- the parameter table ----------------------------------------------------------------- */

/* TEXT: a word (a kind's name, never empty); PATH: a file, empty for none */
enum kind { REAL, INTEGER, FLAG, CHOICE, TEXT, PATH };

struct entry {
    struct br_param_info info;
    enum kind kind;
    double (*get)(const struct br_params *);
    void (*set)(struct br_params *, double);
    const char *const *choices; /* CHOICE: the words of values 0, 1, ... (NULL-terminated) */
    size_t text_offset, text_size; /* TEXT, PATH: where the characters live */
};

/* name, unit, help, lvalue in terms of p: one row per directly stored parameter */
#define DIRECT_PARAMS(X)                                                                        \
    X(REAL, areal_density, "g/m^2", "areal density of the reflector", p->areal_density_g_m2)   \
    X(REAL, half_span_x, "m", "semi-axis a of the reflector base along x", p->half_span[0])     \
    X(REAL, half_span_y, "m", "semi-axis b of the reflector base along y", p->half_span[1])     \
    X(INTEGER, elements_x, "", "memo grid elements per half-span along x", p->elements[0])      \
    X(INTEGER, elements_y, "", "memo grid elements per half-span along y", p->elements[1])      \
    X(REAL, shape_c0, "m", "shape coefficient c0 of z = sum c_k u^k", p->shape[0])              \
    X(REAL, shape_c1, "m", "shape coefficient c1 (cone: -height)", p->shape[1])                 \
    X(REAL, shape_c2, "m", "shape coefficient c2", p->shape[2])                                 \
    X(REAL, shape_c3, "m", "shape coefficient c3", p->shape[3])                                 \
    X(REAL, shape_c4, "m", "shape coefficient c4", p->shape[4])                                 \
    X(REAL, tube_density, "kg/m^3", "density of the mast tube", p->tube_density)                \
    X(REAL, tube_radius, "m", "mean radius of the mast tube", p->tube_radius)                   \
    X(REAL, tube_thickness, "m", "wall thickness of the mast tube", p->tube_thickness)          \
    X(REAL, ball_density, "kg/m^3", "density of the ballast ball", p->ball_density)             \
    X(REAL, ball_radius, "m", "radius of the ballast ball", p->ball_radius)                     \
    X(FLAG, hinge_locked_1, "", "1: hinge axis 1 locked", p->hinge_locked[0])                   \
    X(FLAG, hinge_locked_2, "", "1: hinge axis 2 locked", p->hinge_locked[1])                   \
    X(REAL, hinge_freq_1, "Hz", "hinge axis 1 spring as a natural frequency", p->hinge_freq_hz[0]) \
    X(REAL, hinge_freq_2, "Hz", "hinge axis 2 spring as a natural frequency", p->hinge_freq_hz[1]) \
    X(REAL, hinge_damping_1, "", "hinge axis 1 damping ratio", p->hinge_damping_ratio[0])       \
    X(REAL, hinge_damping_2, "", "hinge axis 2 damping ratio", p->hinge_damping_ratio[1])       \
    X(FLAG, slider_locked, "", "1: the sliding joint along the mast is locked", p->slider_locked) \
    X(REAL, slider_freq, "Hz", "slider spring as a natural frequency of the mast body",           \
      p->slider_freq_hz)                                                                        \
    X(REAL, slider_damping, "", "slider damping ratio", p->slider_damping_ratio)               \
    X(REAL, slider0, "m", "initial slider offset (positive: away from the reflector)",         \
      p->slider_offset)                                                                         \
    X(REAL, slider_rate0, "m/s", "initial slider rate", p->slider_rate)                         \
    X(REAL, hinge1_0, "deg", "initial hinge angle about axis 1", p->hinge_angle_deg[0])         \
    X(REAL, hinge2_0, "deg", "initial hinge angle about axis 2", p->hinge_angle_deg[1])         \
    X(REAL, hinge1_rate0, "deg/s", "initial hinge rate about axis 1", p->hinge_rate_deg_s[0])   \
    X(REAL, hinge2_rate0, "deg/s", "initial hinge rate about axis 2", p->hinge_rate_deg_s[1])   \
    X(REAL, source_x, "m", "X of the vector from the nominal reflector CM to the source",     \
      p->source[0])                                                                             \
    X(REAL, source_y, "m", "Y of the vector from the nominal reflector CM to the source",     \
      p->source[1])                                                                             \
    X(REAL, power_index_x, "", "beam power index n_x", p->power_index[0])                       \
    X(REAL, power_index_y, "", "beam power index n_y", p->power_index[1])                       \
    X(INTEGER, gauss_radial, "", "polar Gauss nodes in radius N_r", p->gauss_radial)            \
    X(INTEGER, gauss_angular, "", "polar Gauss nodes in angle N_t", p->gauss_angular)           \
    X(REAL, step, "s", "RK4's integration step", p->step)                                      \
    X(REAL, max_step, "s", "the adaptive integrator's largest step", p->max_step)                \
    X(REAL, tolerance, "", "adaptive integrator: absolute error per step (m, rad, m/s, rad/s)",  \
      p->tolerance)                                                                             \
    X(INTEGER, max_steps, "", "the most steps a run may take (0: no budget below 1e9)",         \
      p->max_steps)                                                                             \
    X(REAL, bound_radius, "m", "stop when the reflector CM is this far off the axis (0: max(a, b); " \
      "free flight: max(a, b) + the beam's reach)",                                            \
      p->bound_radius)                                                                          \
    X(REAL, bound_height, "m", "stop when the reflector CM moves this far vertically (0: D / 2; " \
      "free flight: a0 T^2 / 4)",                                                              \
      p->bound_height)                                                                          \
    X(REAL, bound_tilt, "deg", "stop when the reflector axis tilts this far (fell over)",       \
      p->bound_tilt_deg)                                                                        \
    X(REAL, final_time, "s", "simulation final time", p->final_time)                            \
    X(REAL, output_dt, "s", "output interval (with RK4 a multiple of the step)", p->output_dt)  \
    X(REAL, bounce_check_dt, "s", "interval of the single-bounce check (0: every output)",      \
      p->bounce_check_dt)                                                                       \
    X(FLAG, stop_on_bounce, "", "1: a multiple reflection stops the run",                      \
      p->stop_on_multiple_reflection)                                                           \
    X(REAL, x0, "m", "initial reflector CM x", p->initial.position[0])                          \
    X(REAL, y0, "m", "initial reflector CM y", p->initial.position[1])                          \
    X(REAL, z0, "m", "initial reflector CM z", p->initial.position[2])                          \
    X(REAL, vx0, "m/s", "initial reflector CM velocity x", p->initial.velocity[0])              \
    X(REAL, vy0, "m/s", "initial reflector CM velocity y", p->initial.velocity[1])              \
    X(REAL, vz0, "m/s", "initial reflector CM velocity z", p->initial.velocity[2])              \
    X(REAL, roll0, "deg", "initial attitude phi_x (3-2-1 Euler)", p->initial.attitude_deg[0])   \
    X(REAL, pitch0, "deg", "initial attitude theta_y", p->initial.attitude_deg[1])              \
    X(REAL, yaw0, "deg", "initial attitude psi_z", p->initial.attitude_deg[2])                  \
    X(REAL, wx0, "deg/s", "initial body rate about x_A", p->initial.rate_deg_s[0])              \
    X(REAL, wy0, "deg/s", "initial body rate about y_A", p->initial.rate_deg_s[1])              \
    X(REAL, boundary_x0, "m", "boundary search: initial x", p->boundary_start[0])               \
    X(REAL, boundary_dx, "m", "boundary search: x increment", p->boundary_increment[0])         \
    X(REAL, boundary_dy, "m", "boundary search: y increment", p->boundary_increment[1])

/* the beam, optics and frame beyond the memo: numbers of the "Beam, Optics and Frame" group */
#define BEYOND_PARAMS(X)                                                                        \
    X(REAL, beam_waist, "m", "beam waist w, the 1/e^2 intensity radius (gaussian, "            \
      "supergaussian, ring lobes, donut; diffracting-gaussian: w0 at the source)", p->beam_waist) \
    X(REAL, beam_order, "", "supergaussian order m (1: Gaussian)", p->beam_order)               \
    X(REAL, beam_radius, "m", "tophat beam radius", p->beam_radius)                            \
    X(REAL, ring_radius, "m", "ring beam: radius of the circle of lobes", p->ring_radius)      \
    X(INTEGER, ring_lobes, "", "ring beam: number of Gaussian lobes", p->ring_lobes)           \
    X(REAL, beam_divergence, "deg", "point-gaussian pattern: 1/e^2 half-angle theta0",         \
      p->beam_divergence_deg)                                                                   \
    X(REAL, beam_quality, "", "diffracting-gaussian: beam quality M^2 (1: a perfect Gaussian; " \
      "z_R = pi w0^2 / (M^2 wavelength))",                                                     \
      p->beam_quality)                                                                          \
    X(REAL, array_diameter, "m", "array, capture: the laser array's diameter d (a square's "     \
      "side); far field beyond d^2 / wavelength",                                              \
      p->array_diameter)                                                                        \
    X(REAL, beam_x, "m", "beam axis (or source) moved along X", p->beam_offset[0])             \
    X(REAL, beam_y, "m", "beam axis (or source) moved along Y", p->beam_offset[1])             \
    X(REAL, beam_tilt_x, "deg", "beam axis leans toward +X", p->beam_tilt_deg[0])              \
    X(REAL, beam_tilt_y, "deg", "beam axis leans toward +Y", p->beam_tilt_deg[1])              \
    X(REAL, power_mod, "", "power modulation depth m: P (1 + m w(t))", p->power_mod)           \
    X(REAL, power_mod_hz, "Hz", "power modulation frequency", p->power_mod_hz)                 \
    X(REAL, pulse_duty, "", "pulse waveform: fraction of each period at the high level (the "   \
      "mean power is the power given)",                                                        \
      p->pulse_duty)                                                                            \
    X(REAL, jitter_rms, "m", "pointing jitter: RMS offset per jittered axis", p->jitter_rms)    \
    X(REAL, jitter_hz, "Hz", "sine jitter frequency", p->jitter_hz)                            \
    X(REAL, jitter_time, "s", "Ornstein-Uhlenbeck jitter correlation time", p->jitter_time)    \
    X(INTEGER, jitter_seed, "", "Ornstein-Uhlenbeck jitter seed (same seed, same run)",        \
      p->jitter_seed)                                                                           \
    X(REAL, reflectivity, "", "specular reflectance rho_s (1: the memo's perfect reflector)",  \
      p->reflectivity)                                                                          \
    X(REAL, diffuse, "", "diffuse (Lambertian) reflectance rho_d", p->diffuse)                 \
    X(REAL, transmittance, "", "transmittance tau", p->transmittance)                          \
    X(REAL, emissivity_front, "", "front (lit side) emissivity: thermal re-emission",          \
      p->emissivity[0])                                                                         \
    X(REAL, emissivity_back, "", "back emissivity", p->emissivity[1])                         \
    X(REAL, wavelength, "m", "the light's wavelength in the lab (optics kinds and propagating "   \
      "beams that read it; 0: not given)",                                                      \
      p->wavelength)                                                                            \
    X(REAL, film_substrate, "", "thin-film optics: the substrate's (real) index behind the "    \
      "layers (1: free-standing)",                                                              \
      p->film_substrate)                                                                        \
    X(REAL, grating_period, "m", "grating optics: the period of the grooves", p->grating_period) \
    X(REAL, grating_taper, "", "grating optics: an order's efficiency falls smoothly to 0 as "  \
      "its direction cosine to the normal falls below this (0: dropped at its cutoff)",          \
      p->grating_taper)                                                                         \
    X(FLAG, relativity, "", "1: light on each moving element in its rest frame (Doppler, "        \
      "aberration), the force back in the lab",                                                 \
      p->relativity)                                                                            \
    X(REAL, beta, "", "free flight with relativity: the co-moving frame's speed along the beam, "  \
      "fraction of c",                                                                          \
      p->beta)                                                                                  \
    X(REAL, max_temperature, "K", "the sail's hottest element may not pass it: the run ends "     \
      "overheated (0: no limit)",                                                               \
      p->max_temperature)                                                                       \
    X(REAL, laser_off_time, "s", "the acceleration run: the laser off at this lab time (the last "  \
      "light reaching the sail; 0: not by time)",                                               \
      p->laser_off_time)                                                                        \
    X(REAL, laser_off_distance, "m", "the acceleration run: the laser off once the sail is this "   \
      "far along the beam (0: not by distance)",                                                \
      p->laser_off_distance)                                                                    \
    X(REAL, laser_off_beta, "", "the acceleration run: the laser off once the sail reaches this "  \
      "speed, fraction of c (0: not by speed)",                                                 \
      p->laser_off_beta)                                                                        \
    X(REAL, power_ramp_time, "s", "the acceleration run: the power rises from 0 over this lab "     \
      "time from the start (power_ramp; 0: full power at once)",                                \
      p->power_ramp_time)                                                                       \
    X(INTEGER, bounces, "", "hits traced per specular ray (1: the memo's single bounce)",      \
      p->bounces)                                                                               \
    X(REAL, spinup_torque, "N m", "spin-up torque about z_A on the reflector (ramp: its mean)",  \
      p->spinup_torque)                                                                         \
    X(REAL, spinup_start, "s", "spin-up: when the torque starts (constant, ramp)",             \
      p->spinup_start)                                                                          \
    X(REAL, spinup_time, "s", "spin-up: how long the torque acts (constant, ramp)", p->spinup_time)

/* a name for each value of the case files' lines that the rows above leave without one of its
 * own (the case files read and write every value through the table: src/io/case.c) */
#define CASE_PARAMS(X)                                                                          \
    X(REAL, shape_c5, "m", "shape coefficient c5 (Shape Coeff 5 to 8 are optional)", p->shape[5]) \
    X(REAL, shape_c6, "m", "shape coefficient c6", p->shape[6])                                 \
    X(REAL, shape_c7, "m", "shape coefficient c7", p->shape[7])                                 \
    X(REAL, shape_c8, "m", "shape coefficient c8", p->shape[8])                                 \
    X(REAL, r1_x, "m", "vector r1, reflector CM to hinge in frame A: x", p->r1[0])              \
    X(REAL, r1_y, "m", "vector r1: y", p->r1[1])                                                \
    X(REAL, r1_z, "m", "vector r1: z (mast_length = -r1_z)", p->r1[2])                          \
    X(REAL, r2_x, "m", "vector r2, ball centre to hinge in frame A: x", p->r2[0])               \
    X(REAL, r2_y, "m", "vector r2: y", p->r2[1])                                                \
    X(REAL, r2_z, "m", "vector r2: z", p->r2[2])                                                \
    X(REAL, joint1_x, "", "hinge axis 1 (Joint1Orientation) in frame A: x", p->joint_axis[0][0]) \
    X(REAL, joint1_y, "", "hinge axis 1: y", p->joint_axis[0][1])                              \
    X(REAL, joint1_z, "", "hinge axis 1: z", p->joint_axis[0][2])                              \
    X(REAL, joint2_x, "", "hinge axis 2 (Joint2Orientation), after the first rotation: x",     \
      p->joint_axis[1][0])                                                                      \
    X(REAL, joint2_y, "", "hinge axis 2: y", p->joint_axis[1][1])                              \
    X(REAL, joint2_z, "", "hinge axis 2: z", p->joint_axis[1][2])                              \
    X(REAL, gravity_x, "m/s^2", "gravity vector G, inertial: x", p->gravity[0])                 \
    X(REAL, gravity_y, "m/s^2", "gravity vector G: y", p->gravity[1])                           \
    X(REAL, gravity_z, "m/s^2", "gravity vector G: z (gravity = -gravity_z)", p->gravity[2])    \
    X(REAL, source_z, "m", "Z of the vector from the nominal reflector CM to the source "       \
      "(distance = -source_z)",                                                                \
      p->source[2])                                                                             \
    X(REAL, lin_x, "m", "linearization state: reflector CM x", p->linearization.position[0])   \
    X(REAL, lin_y, "m", "linearization state: reflector CM y", p->linearization.position[1])   \
    X(REAL, lin_z, "m", "linearization state: reflector CM z", p->linearization.position[2])   \
    X(REAL, lin_vx, "m/s", "linearization state: CM velocity x", p->linearization.velocity[0]) \
    X(REAL, lin_vy, "m/s", "linearization state: CM velocity y", p->linearization.velocity[1]) \
    X(REAL, lin_vz, "m/s", "linearization state: CM velocity z", p->linearization.velocity[2]) \
    X(REAL, lin_roll, "deg", "linearization state: attitude phi_x (3-2-1 Euler)",              \
      p->linearization.attitude_deg[0])                                                         \
    X(REAL, lin_pitch, "deg", "linearization state: attitude theta_y",                         \
      p->linearization.attitude_deg[1])                                                         \
    X(REAL, lin_yaw, "deg", "linearization state: attitude psi_z",                             \
      p->linearization.attitude_deg[2])                                                         \
    X(REAL, lin_wx, "deg/s", "linearization state: body rate about x_A",                       \
      p->linearization.rate_deg_s[0])                                                           \
    X(REAL, lin_wy, "deg/s", "linearization state: body rate about y_A",                       \
      p->linearization.rate_deg_s[1])                                                           \
    X(REAL, lin_wz, "deg/s", "linearization state: body rate about z_A",                       \
      p->linearization.rate_deg_s[2])                                                           \
    X(REAL, wz0, "deg/s", "initial body rate about z_A", p->initial.rate_deg_s[2])              \
    X(REAL, boundary_y0, "m", "boundary search: initial y", p->boundary_start[1])

#define ACCESSORS(kind, name, unit, help, lv)                                                  \
    static double get_##name(const struct br_params *p) { return (double)(lv); }              \
    static void set_##name(struct br_params *p, double v) { (lv) = v; }
DIRECT_PARAMS(ACCESSORS)
BEYOND_PARAMS(ACCESSORS)
CASE_PARAMS(ACCESSORS)
#undef ACCESSORS

/* parameters that set several stored values at once */
static double get_span(const struct br_params *p) { return 2.0 * p->half_span[0]; }
static void set_span(struct br_params *p, double v) { p->half_span[0] = p->half_span[1] = v / 2; }
static double get_height(const struct br_params *p) { return -p->shape[1]; }
static void set_height(struct br_params *p, double v) { p->shape[1] = -v; }
static double get_elements(const struct br_params *p) { return p->elements[0]; }
static void set_elements(struct br_params *p, double v)
{
    p->elements[0] = p->elements[1] = (int)v;
}
static double get_distance(const struct br_params *p) { return -p->source[2]; }
static void set_distance(struct br_params *p, double v) { p->source[2] = -v; }
static double get_mast_length(const struct br_params *p) { return -p->r1[2]; }
static void set_mast_length(struct br_params *p, double v)
{
    p->r1[0] = p->r1[1] = 0.0;
    p->r1[2] = -v;
}
/* the hinge moved along the mast with the ball where it is: r1 = (0, 0, -s), r2 = r1 - ball */
static double get_hinge_position(const struct br_params *p) { return -p->r1[2]; }
static void set_hinge_position(struct br_params *p, double v)
{
    for (int i = 0; i < 3; i++) {
        double ball = p->r1[i] - p->r2[i];
        p->r1[i] = i == 2 ? -v : 0.0;
        p->r2[i] = p->r1[i] - ball;
    }
}
static double get_hinge_freq(const struct br_params *p) { return p->hinge_freq_hz[0]; }
static void set_hinge_freq(struct br_params *p, double v)
{
    p->hinge_freq_hz[0] = p->hinge_freq_hz[1] = v;
}
static double get_hinge_damping(const struct br_params *p) { return p->hinge_damping_ratio[0]; }
static void set_hinge_damping(struct br_params *p, double v)
{
    p->hinge_damping_ratio[0] = p->hinge_damping_ratio[1] = v;
}
static double get_power_index(const struct br_params *p) { return p->power_index[0]; }
static void set_power_index(struct br_params *p, double v)
{
    p->power_index[0] = p->power_index[1] = v;
}
static double get_spin(const struct br_params *p) { return p->initial.rate_deg_s[2]; }
static void set_spin(struct br_params *p, double v)
{
    p->initial.rate_deg_s[2] = p->linearization.rate_deg_s[2] = v;
}
static double get_gravity(const struct br_params *p) { return -p->gravity[2]; }
static void set_gravity(struct br_params *p, double v)
{
    p->gravity[0] = p->gravity[1] = 0.0;
    p->gravity[2] = -v;
}
static double get_power(const struct br_params *p) { return p->power_trim ? NAN : p->power_w / 1e6; }
static void set_power(struct br_params *p, double v)
{
    p->power_trim = isnan(v);
    p->power_w = isnan(v) ? 0.0 : v * 1e6;
}
static double get_waveform(const struct br_params *p) { return p->power_waveform; }
static void set_waveform(struct br_params *p, double v) { p->power_waveform = (enum br_waveform)v; }
static double get_power_ramp(const struct br_params *p) { return p->power_ramp; }
static void set_power_ramp(struct br_params *p, double v) { p->power_ramp = (int)v; }
static double get_jitter(const struct br_params *p) { return p->jitter; }
static void set_jitter(struct br_params *p, double v) { p->jitter = (enum br_jitter)v; }
static double get_spinup(const struct br_params *p) { return p->spinup; }
static void set_spinup(struct br_params *p, double v) { p->spinup = (int)v; }
static double get_frame(const struct br_params *p) { return p->frame; }
static void set_frame(struct br_params *p, double v) { p->frame = (enum br_frame)v; }
static double get_curvature_radius(const struct br_params *p) { return p->curvature_radius; }
static void set_curvature_radius(struct br_params *p, double v) { p->curvature_radius = v; }
static double get_focal_length(const struct br_params *p) { return p->focal_length; }
static void set_focal_length(struct br_params *p, double v) { p->focal_length = v; }
static double get_convex(const struct br_params *p) { return p->convex; }
static void set_convex(struct br_params *p, double v) { p->convex = (int)v; }
static double get_mesh_scale(const struct br_params *p) { return p->mesh_scale; }
static void set_mesh_scale(struct br_params *p, double v) { p->mesh_scale = v; }
static double get_mesh_subdivision(const struct br_params *p) { return p->mesh_subdivision; }
static void set_mesh_subdivision(struct br_params *p, double v) { p->mesh_subdivision = (int)v; }
static double get_mesh_normals(const struct br_params *p) { return p->mesh_normals; }
static void set_mesh_normals(struct br_params *p, double v) { p->mesh_normals = (int)v; }
static double get_quadrature(const struct br_params *p) { return p->quadrature; }
static void set_quadrature(struct br_params *p, double v) { p->quadrature = (enum br_quadrature)v; }
static double get_integrator(const struct br_params *p) { return p->integrator; }
static void set_integrator(struct br_params *p, double v)
{
    p->integrator = (enum br_integrator_kind)v;
}

static const char *const quadrature_words[] = {"memo", "gauss", NULL};
static const char *const integrator_words[] = {"rk4", "rk8pd", NULL};
static const char *const waveform_words[] = {"sine", "pulse", NULL};
static const char *const jitter_words[] = {"none", "sine", "ou", NULL};
static const char *const power_ramp_words[] = {"linear", "smooth", NULL};
static const char *const frame_words[] = {"levitation", "free", NULL};
static const char *const spinup_words[] = {"none", "constant", "ramp", "table", NULL};
static const char *const mast_words[] = {"tube", "none", NULL};
static const char *const mesh_normal_words[] = {"flat", "smooth", NULL};
static const char *const polarisation_words[] = {"unpolarised", "s", "p", NULL};
static const char *const grooves_words[] = {"x", "y", "radial", "azimuthal", NULL};
static double get_grating_grooves(const struct br_params *p) { return p->grating_grooves; }
static void set_grating_grooves(struct br_params *p, double v) { p->grating_grooves = (int)v; }
static double get_film_polarisation(const struct br_params *p) { return p->film_polarisation; }
static void set_film_polarisation(struct br_params *p, double v) { p->film_polarisation = (int)v; }
static const char *const array_shape_words[] = {"circle", "square", NULL};
static double get_array_shape(const struct br_params *p) { return p->array_shape; }
static void set_array_shape(struct br_params *p, double v) { p->array_shape = (int)v; }
static double get_mast(const struct br_params *p) { return p->mast; }
static void set_mast(struct br_params *p, double v) { p->mast = (enum br_mast)v; }
static double get_rim_mass(const struct br_params *p) { return p->rim_mass; }
static void set_rim_mass(struct br_params *p, double v) { p->rim_mass = v; }
static double get_apex_mass(const struct br_params *p) { return p->apex_mass; }
static void set_apex_mass(struct br_params *p, double v) { p->apex_mass = v; }

#define G BR_BEYOND_GROUP
#define ROW(kind, name, unit, help, lv) {{#name, unit, help, NULL, 0}, kind, get_##name, set_##name, NULL, 0, 0},
#define BEYOND_ROW(kind, name, unit, help, lv) {{#name, unit, help, G, 0}, kind, get_##name, set_##name, NULL, 0, 0},
#define TEXT_ROW(name, help, member) \
    {{#name, "", help, G, 1}, TEXT, NULL, NULL, NULL, offsetof(struct br_params, member), \
     sizeof(((struct br_params *)0)->member)},
#define PATH_ROW(name, help, member) \
    {{#name, "", help, G, 1}, PATH, NULL, NULL, NULL, offsetof(struct br_params, member), \
     sizeof(((struct br_params *)0)->member)},
static const struct entry table[] = {
    {{"span", "m", "reflector span w = 2a = 2b (circular base)", NULL, 0}, REAL, get_span,
     set_span, NULL, 0, 0},
    {{"height", "m", "cone height h (sets shape_c1 = -h)", NULL, 0}, REAL, get_height,
     set_height, NULL, 0, 0},
    {{"elements", "", "memo grid elements per half-span, both axes", NULL, 0}, INTEGER,
     get_elements, set_elements, NULL, 0, 0},
    {{"quadrature", "", "element set: memo (memo grid) or gauss (polar Gauss)", NULL, 1}, CHOICE,
     get_quadrature, set_quadrature, quadrature_words, 0, 0},
    {{"integrator", "", "rk8pd (adaptive, dense output) or rk4 (fixed step, the memo's)", NULL,
      1},
     CHOICE, get_integrator, set_integrator, integrator_words, 0, 0},
    {{"distance", "m", "source distance D below the reflector CM", NULL, 0}, REAL, get_distance,
     set_distance, NULL, 0, 0},
    {{"mast_length", "m", "mast length L: hinge at (0, 0, -L) in frame A", NULL, 0}, REAL,
     get_mast_length, set_mast_length, NULL, 0, 0},
    {{"hinge_position", "m",
      "hinge at (0, 0, -s) in frame A, moved along the mast with the ball where it is", NULL, 0},
     REAL, get_hinge_position, set_hinge_position, NULL, 0, 0},
    {{"hinge_freq", "Hz", "both hinge axes' springs as a natural frequency", NULL, 0}, REAL,
     get_hinge_freq, set_hinge_freq, NULL, 0, 0},
    {{"hinge_damping", "", "both hinge axes' damping ratio", NULL, 0}, REAL, get_hinge_damping,
     set_hinge_damping, NULL, 0, 0},
    {{"power_index", "", "beam power index n = n_x = n_y", NULL, 0}, REAL, get_power_index,
     set_power_index, NULL, 0, 0},
    {{"spin", "deg/s", "spin about z_A, initial and linearization states", NULL, 0}, REAL,
     get_spin, set_spin, NULL, 0, 0},
    {{"gravity", "m/s^2", "gravity g along -Z", NULL, 0}, REAL, get_gravity, set_gravity, NULL,
     0, 0},
    {{"power", "MW", "transmitted power, or 'trim' for the levitation power", G, 0}, CHOICE,
     get_power, set_power, NULL, 0, 0},
    DIRECT_PARAMS(ROW)
    CASE_PARAMS(ROW)
    TEXT_ROW(beam, "beam kind (beamrider help beams lists them; cosn: the memo's)", beam)
    PATH_ROW(beam_table, "table beams: file of I(rho) (m) or G(theta) (deg)", beam_table)
    {{"power_waveform", "", "power modulation: sine or pulse", G, 1}, CHOICE, get_waveform,
     set_waveform, waveform_words, 0, 0},
    {{"jitter", "", "pointing jitter: none, sine (along X) or ou (Ornstein-Uhlenbeck, X and Y)",
      G, 1},
     CHOICE, get_jitter, set_jitter, jitter_words, 0, 0},
    PATH_ROW(optics_table, "file of rho_s, rho_d, tau against the incidence angle (deg)",
             optics_table)
    TEXT_ROW(optics, "optics kind (beamrider help optics; film: the memo's mirror, and any "
             "reflectance, transmittance and emission)", optics)
    TEXT_ROW(film_stack, "thin-film optics: the layers from the light's side, thickness:n+ki "
             "items separated by commas (690nm:3.5+0.001i,1um:1.45), (items)*N repeats them",
             film_stack)
    {{"film_polarisation", "", "thin-film optics: unpolarised (the mean of s and p), s or p",
      G, 1},
     CHOICE, get_film_polarisation, set_film_polarisation, polarisation_words, 0, 0},
    TEXT_ROW(grating_orders, "grating optics: its orders with their efficiencies, R (reflected) "
             "or T (transmitted) m:eta separated by commas (R1:0.8,R0:0.1); with grating_table "
             "the orders alone (R1,R0)", grating_orders)
    {{"grating_grooves", "", "grating optics: the grooves run along x (x_A in each element's "
      "plane), y, radial (spokes from the z_A axis) or azimuthal (rings around it)", G, 1},
     CHOICE, get_grating_grooves, set_grating_grooves, grooves_words, 0, 0},
    PATH_ROW(grating_table, "grating optics: file of the orders' efficiencies against the "
             "in-plane incidence angle (deg)", grating_table)
    PATH_ROW(force_table, "force-table optics: file of the force per unit incident power / c "
             "along the normal and along the grating vector against the in-plane incidence "
             "angle (deg)", force_table)
    TEXT_ROW(optics_regions, "the sail's regions: halves (x_A < 0 the mirror image of x_A > 0: "
             "a bigrating), sectors:N (sector 0 centred on +x_A, sector k its image turned by "
             "2 pi k/N) or rings:R:kind (the disc rho_A < R m answered by that optics kind); "
             "empty: one region",
             optics_regions)
    {{"frame", "", "levitation (in gravity, power trimmed) or free (free flight, power given)",
      G, 1},
     CHOICE, get_frame, set_frame, frame_words, 0, 0},
    BEYOND_PARAMS(BEYOND_ROW)
    {{"power_ramp", "", "the acceleration run's power ramp over power_ramp_time: linear (P t/T) "
      "or smooth (P (1 - cos(pi t/T))/2)", G, 1},
     CHOICE, get_power_ramp, set_power_ramp, power_ramp_words, 0, 0},
    {{"array_shape", "", "array, capture: the laser array's aperture, circle or square", G, 1},
     CHOICE, get_array_shape, set_array_shape, array_shape_words, 0, 0},
    {{"spinup", "", "spin-up torque about z_A: none, constant (tau over T), ramp (a smooth "
      "pulse of mean tau over T) or table (spinup_table)", G, 1},
     CHOICE, get_spinup, set_spinup, spinup_words, 0, 0},
    PATH_ROW(spinup_table, "spin-up: file of the torque tau(t) (s, N m), 0 outside it",
             spinup_table)
    TEXT_ROW(name, "a name for the design: titles the console, figures, pages and the default "
             "output directory (--name)", name)
    {{"shape", "", "reflector shape kind (beamrider help shapes; polynomial: the memo's)",
      BR_SHAPE_GROUP, 1},
     TEXT, NULL, NULL, NULL, offsetof(struct br_params, shape_kind),
     sizeof(((struct br_params *)0)->shape_kind)},
    {{"curvature_radius", "m", "sphere: radius of curvature R (> the rim radius)", BR_SHAPE_GROUP,
      0},
     REAL, get_curvature_radius, set_curvature_radius, NULL, 0, 0},
    {{"focal_length", "m", "paraboloid: focal length f", BR_SHAPE_GROUP, 0}, REAL,
     get_focal_length, set_focal_length, NULL, 0, 0},
    {{"convex", "", "sphere, paraboloid: 1 bulges toward the beam (0: concave, like the cone)",
      BR_SHAPE_GROUP, 0},
     FLAG, get_convex, set_convex, NULL, 0, 0},
    {{"profile_table", "", "profile: file of z(r) (r, z in m)", BR_SHAPE_GROUP, 1}, PATH, NULL,
     NULL, NULL, offsetof(struct br_params, profile_table),
     sizeof(((struct br_params *)0)->profile_table)},
    {{"mesh_file", "", "mesh: triangle mesh file (STL, OBJ, PLY; frame A, lit side toward -z)",
      BR_SHAPE_GROUP, 1},
     PATH, NULL, NULL, NULL, offsetof(struct br_params, mesh_file),
     sizeof(((struct br_params *)0)->mesh_file)},
    {{"mesh_scale", "", "mesh: factor from the file's units to metres (0.001: millimetres)",
      BR_SHAPE_GROUP, 0},
     REAL, get_mesh_scale, set_mesh_scale, NULL, 0, 0},
    {{"mesh_subdivision", "", "mesh: each facet into 4^k elements (-1: k from the beam's and the "
      "reflector's scales; 0: one element a facet)", BR_SHAPE_GROUP, 0},
     INTEGER, get_mesh_subdivision, set_mesh_subdivision, NULL, 0, 0},
    {{"mesh_normals", "", "mesh: flat (the facets) or smooth (the smooth surface through their "
      "vertices, Phong's: the surface the facets approximate)", BR_SHAPE_GROUP, 1},
     CHOICE, get_mesh_normals, set_mesh_normals, mesh_normal_words, 0, 0},
    {{"mast", "", "tube (the memo's mast and ballast ball) or none (the reflector and its "
      "ballast alone; hinge and slider locked)", BR_MAST_GROUP, 1},
     CHOICE, get_mast, set_mast, mast_words, 0, 0},
    {{"rim_mass", "kg", "ballast ring along the reflector's rim (u = 1), uniform in length",
      BR_MAST_GROUP, 0},
     REAL, get_rim_mass, set_rim_mass, NULL, 0, 0},
    {{"apex_mass", "kg", "ballast point at the reflector's apex (u = 0)", BR_MAST_GROUP, 0},
     REAL, get_apex_mass, set_apex_mass, NULL, 0, 0},
};
#undef G
#undef BEYOND_ROW
#undef TEXT_ROW
#undef PATH_ROW
#undef ROW

enum { TABLE_SIZE = sizeof table / sizeof table[0] };

int br_param_count(void) { return TABLE_SIZE; }

const struct br_param_info *br_param_at(int index)
{
    return index >= 0 && index < TABLE_SIZE ? &table[index].info : NULL;
}

static const struct entry *find(const char *name)
{
    for (int i = 0; i < TABLE_SIZE; i++)
        if (!strcmp(table[i].info.name, name)) return &table[i];
    return NULL;
}

const struct br_param_info *br_param_find(const char *name)
{
    const struct entry *e = find(name);
    return e ? &e->info : NULL;
}

static void track_shape_terms(struct br_params *p)
{
    for (int k = BR_SHAPE_MAX - 1; k >= 0; k--)
        if (p->shape[k] != 0.0 && k + 1 > p->shape_terms) {
            p->shape_terms = k + 1;
            break;
        }
}

static int choice_count(const struct entry *e)
{
    int n = 0;
    while (e->choices[n]) n++;
    return n;
}

enum br_status br_params_set_value(struct br_params *p, const char *name, double value,
                                   struct br_error *err)
{
    const struct entry *e = find(name);
    if (!e) return br_fail(err, BR_ERR_INPUT, name, "unknown parameter '%s'", name);
    if (e->kind == TEXT || e->kind == PATH)
        return br_fail(err, BR_ERR_INPUT, name, "%s takes a word or a path, not a number", name);
    if (!isfinite(value))
        return br_fail(err, BR_ERR_INPUT, name, "%s: value must be finite%s", name,
                       e->set == set_power ? " (the word 'trim' asks for the levitation power)"
                                           : "");
    if ((e->kind == INTEGER || e->kind == FLAG) && value != floor(value))
        return br_fail(err, BR_ERR_INPUT, name, "%s: expected a whole number, got %g", name,
                       value);
    if (e->kind == INTEGER && fabs(value) > 1e6)
        return br_fail(err, BR_ERR_INPUT, name, "%s: %g is out of range", name, value);
    if (e->kind == FLAG && value != 0 && value != 1)
        return br_fail(err, BR_ERR_INPUT, name, "%s: expected 0 or 1, got %g", name, value);
    if (e->choices && !(value >= 0 && value < choice_count(e) && value == floor(value)))
        return br_fail(err, BR_ERR_INPUT, name, "%s: no choice %g", name, value);
    e->set(p, value);
    track_shape_terms(p);
    return BR_OK;
}

enum br_status br_params_get_value(const struct br_params *p, const char *name, double *value,
                                   struct br_error *err)
{
    const struct entry *e = find(name);
    if (!e) return br_fail(err, BR_ERR_INPUT, name, "unknown parameter '%s'", name);
    if (e->kind == TEXT || e->kind == PATH)
        return br_fail(err, BR_ERR_INPUT, name, "%s is a word or a path, not a number", name);
    *value = e->get(p);
    return BR_OK;
}

enum br_status br_params_set(struct br_params *p, const char *name, const char *text,
                             struct br_error *err)
{
    const struct entry *e = find(name);
    if (!e) return br_fail(err, BR_ERR_INPUT, name, "unknown parameter '%s'", name);
    if (e->kind == TEXT || e->kind == PATH) {
        /* a kind's word is never empty; the design's name may be (no name), and the film's
         * stack (no layers: the bare substrate) */
        if (e->kind == TEXT && !text[0] && e->text_offset != offsetof(struct br_params, name) &&
            e->text_offset != offsetof(struct br_params, film_stack) &&
            e->text_offset != offsetof(struct br_params, grating_orders) &&
            e->text_offset != offsetof(struct br_params, optics_regions))
            return br_fail(err, BR_ERR_INPUT, name, "%s: expected a name, got nothing", name);
        if (strlen(text) >= e->text_size)
            return br_fail(err, BR_ERR_INPUT, name, "%s: longer than %zu characters", name,
                           e->text_size - 1);
        for (const char *c = text; *c; c++)
            if ((unsigned char)*c < 0x20 || *c == 0x7f)
                return br_fail(err, BR_ERR_INPUT, name, "%s: a control character in the text",
                               name);
        memcpy((char *)p + e->text_offset, text, strlen(text) + 1);
        return BR_OK;
    }
    if (e->choices) {
        char known[160] = "";
        for (int i = 0; e->choices[i]; i++) {
            if (!strcmp(text, e->choices[i])) return br_params_set_value(p, name, i, err);
            snprintf(known + strlen(known), sizeof known - strlen(known), "%s'%s'",
                     i ? (e->choices[i + 1] ? ", " : " or ") : "", e->choices[i]);
        }
        return br_fail(err, BR_ERR_INPUT, name, "%s: expected %s, got '%s'", name, known, text);
    }
    if (e->set == set_power && !strcmp(text, "trim")) {
        e->set(p, NAN); /* the one way to ask for the trim: a NaN typed or computed is refused */
        return BR_OK;
    }
    char *end;
    double v = strtod(text, &end);
    /* a unit suffix the table's unit takes ("20GW" for a power in MW), converted */
    const char *suffix = end;
    while (*suffix == ' ') suffix++;
    double factor = 1.0;
    if (end != text && *suffix && br_unit_factor(e->info.unit, suffix, &factor))
        return br_params_set_value(p, name, br_unit_scale(text, end, factor), err);
    if (end == text || *end != '\0') {
        char units[120];
        br_unit_list(e->info.unit, units, sizeof units);
        if (units[0])
            return br_fail(err, BR_ERR_INPUT, name,
                           "%s: '%s' is not a number of %s (or one with a unit: %s)", name,
                           text, e->info.unit, units);
        if (e->info.unit && e->info.unit[0])
            return br_fail(err, BR_ERR_INPUT, name, "%s: '%s' is not a number of %s", name, text,
                           e->info.unit);
        return br_fail(err, BR_ERR_INPUT, name, "%s: '%s' is not a number", name, text);
    }
    return br_params_set_value(p, name, v, err);
}

void br_params_format(const struct br_params *p, const char *name, char *buf, size_t size)
{
    const struct entry *e = find(name);
    if (!e) {
        snprintf(buf, size, "?");
        return;
    }
    if (e->kind == TEXT || e->kind == PATH) {
        snprintf(buf, size, "%s", (const char *)p + e->text_offset);
        return;
    }
    double v = e->get(p);
    if (e->choices)
        snprintf(buf, size, "%s",
                 v >= 0 && v < choice_count(e) ? e->choices[(int)v] : "?");
    else if (e->set == set_power && isnan(v))
        snprintf(buf, size, "trim");
    else if (e->kind != REAL)
        snprintf(buf, size, "%.0f", v);
    else /* the shortest text that reads back as exactly v */
        for (int prec = 1; prec <= 17; prec++) {
            snprintf(buf, size, "%.*g", prec, v);
            if (strtod(buf, NULL) == v) break;
        }
}

int br_params_is_default(const struct br_params *p, const char *name)
{
    const struct br_params d = br_params_default();
    char a[BR_PATH_MAX + 8], b[BR_PATH_MAX + 8];
    br_params_format(p, name, a, sizeof a);
    br_params_format(&d, name, b, sizeof b);
    return !strcmp(a, b);
}

/* ---- the table as the case files' schema (src/io/case.c) ---------------------------------- */

/* the names that set several stored values at once, with those values' names */
static const struct shortcut {
    const char *name;
    const char *sets[BR_PARAM_SETS_MAX + 1];
} shortcuts[] = {
    {"span", {"half_span_x", "half_span_y", NULL}},
    {"height", {"shape_c1", NULL}},
    {"elements", {"elements_x", "elements_y", NULL}},
    {"distance", {"source_z", NULL}},
    {"mast_length", {"r1_x", "r1_y", "r1_z", NULL}},
    {"hinge_position", {"r1_x", "r1_y", "r1_z", "r2_x", "r2_y", "r2_z", NULL}},
    {"hinge_freq", {"hinge_freq_1", "hinge_freq_2", NULL}},
    {"hinge_damping", {"hinge_damping_1", "hinge_damping_2", NULL}},
    {"power_index", {"power_index_x", "power_index_y", NULL}},
    {"spin", {"wz0", "lin_wz", NULL}},
    {"gravity", {"gravity_x", "gravity_y", "gravity_z", NULL}},
};

const char *const *br_param_sets(const char *name)
{
    for (size_t i = 0; i < sizeof shortcuts / sizeof shortcuts[0]; i++)
        if (!strcmp(shortcuts[i].name, name)) return shortcuts[i].sets;
    return NULL;
}

#define NAME_OF(kind, name, unit, help, lv) #name,
static const char *const component_names[] = {CASE_PARAMS(NAME_OF) NULL};
#undef NAME_OF

int br_param_is_component(const char *name)
{
    for (int i = 0; component_names[i]; i++)
        if (!strcmp(component_names[i], name)) return 1;
    return 0;
}

int br_param_whole(const char *name)
{
    const struct entry *e = find(name);
    return e && (e->kind == INTEGER || e->kind == FLAG);
}

int br_param_is_file(const char *name)
{
    const struct entry *e = find(name);
    return e && e->kind == PATH;
}

double br_param_raw(const struct br_params *p, const char *name)
{
    const struct entry *e = find(name);
    return e && e->get ? e->get(p) : NAN;
}

void br_param_put(struct br_params *p, const char *name, double value)
{
    const struct entry *e = find(name);
    if (e && e->set) e->set(p, value);
}

/* ---- input checks ------------------------------------------------------------------------ */

static int finite_all(const double *a, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(a[i])) return 0;
    return 1;
}

/* is a a whole multiple of b (to round-off)? */
static int is_multiple(double a, double b)
{
    double k = a / b;
    return k >= 1.0 - 1e-9 && fabs(k - nearbyint(k)) <= 1e-9 * fmax(1.0, k);
}

/* every value of an initial state finite; `prefix` "" for the initial state, "lin_" for the
 * linearisation's (their --set names) */
static enum br_status check_initial(const struct br_initial *ic, int linearization,
                                    struct br_error *err)
{
    static const char *const names[2][4][3] = {
        {{"x0", "y0", "z0"}, {"vx0", "vy0", "vz0"}, {"roll0", "pitch0", "yaw0"},
         {"wx0", "wy0", "wz0"}},
        {{"lin_x", "lin_y", "lin_z"}, {"lin_vx", "lin_vy", "lin_vz"},
         {"lin_roll", "lin_pitch", "lin_yaw"}, {"lin_wx", "lin_wy", "lin_wz"}}};
    const double *parts[4] = {ic->position, ic->velocity, ic->attitude_deg, ic->rate_deg_s};
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            if (!isfinite(parts[i][k]))
                return br_fail(err, BR_ERR_INPUT, names[linearization][i][k],
                               "values must be finite");
    return BR_OK;
}

/* magnitudes past which derived quantities (masses, inertias, the trimmed power, the flux)
 * overflow or underflow: no input of a tabletop sail comes near them */
static enum br_status check_magnitudes(const struct br_params *p, struct br_error *err)
{
    const double big = 1e6; /* in the field's unit: 1000 km, 1e6 Hz, 1e6 deg/s, ... */
    const struct magnitude {
        const char *field[3], *unit; /* each value's --set name */
        const double *v;
        int n;
        double max, min_nonzero; /* |v| <= max; v == 0 or |v| >= min_nonzero */
    } rows[] = {
        {{"areal_density"}, "g/m^2", &p->areal_density_g_m2, 1, 1e9, 1e-6},
        {{"half_span_x", "half_span_y"}, "m", p->half_span, 2, big, 1e-9},
        {{"r1_x", "r1_y", "r1_z"}, "m", p->r1, 3, big, 0},
        {{"r2_x", "r2_y", "r2_z"}, "m", p->r2, 3, big, 0},
        {{"tube_density"}, "kg/m^3", &p->tube_density, 1, big, 1e-6},
        {{"tube_radius"}, "m", &p->tube_radius, 1, big, 1e-9},
        {{"tube_thickness"}, "m", &p->tube_thickness, 1, big, 1e-9},
        {{"ball_density"}, "kg/m^3", &p->ball_density, 1, big, 1e-6},
        {{"ball_radius"}, "m", &p->ball_radius, 1, big, 1e-9},
        {{"joint1_x", "joint1_y", "joint1_z"}, "", p->joint_axis[0], 3, big, 0},
        {{"joint2_x", "joint2_y", "joint2_z"}, "", p->joint_axis[1], 3, big, 0},
        {{"hinge_freq_1", "hinge_freq_2"}, "Hz", p->hinge_freq_hz, 2, big, 0},
        {{"hinge_damping_1", "hinge_damping_2"}, "", p->hinge_damping_ratio, 2, big, 0},
        {{"slider_freq"}, "Hz", &p->slider_freq_hz, 1, big, 0},
        {{"slider_damping"}, "", &p->slider_damping_ratio, 1, big, 0},
        {{"slider0"}, "m", &p->slider_offset, 1, big, 0},
        {{"slider_rate0"}, "m/s", &p->slider_rate, 1, big, 0},
        {{"gravity_x", "gravity_y", "gravity_z"}, "m/s^2", p->gravity, 3, big, 0},
        {{"source_x", "source_y", "source_z"}, "m", p->source, 3, big, 0},
        {{"bound_radius"}, "m", &p->bound_radius, 1, big, 0},
        {{"bound_height"}, "m", &p->bound_height, 1, big, 0},
        {{"lin_x", "lin_y", "lin_z"}, "m", p->linearization.position, 3, big, 0},
        {{"lin_vx", "lin_vy", "lin_vz"}, "m/s", p->linearization.velocity, 3, big, 0},
        {{"lin_roll", "lin_pitch", "lin_yaw"}, "deg", p->linearization.attitude_deg, 3, big, 0},
        {{"lin_wx", "lin_wy", "lin_wz"}, "deg/s", p->linearization.rate_deg_s, 3,
         BR_SPIN_MAX_DEG_S, 0},
        {{"x0", "y0", "z0"}, "m", p->initial.position, 3, big, 0},
        {{"vx0", "vy0", "vz0"}, "m/s", p->initial.velocity, 3, big, 0},
        {{"roll0", "pitch0", "yaw0"}, "deg", p->initial.attitude_deg, 3, big, 0},
        {{"wx0", "wy0", "wz0"}, "deg/s", p->initial.rate_deg_s, 3, BR_SPIN_MAX_DEG_S, 0},
        {{"hinge1_0", "hinge2_0"}, "deg", p->hinge_angle_deg, 2, big, 0},
        {{"hinge1_rate0", "hinge2_rate0"}, "deg/s", p->hinge_rate_deg_s, 2, big, 0},
        {{"boundary_x0", "boundary_y0"}, "m", p->boundary_start, 2, big, 0},
        {{"boundary_dx", "boundary_dy"}, "m", p->boundary_increment, 2, big, 0},
    };
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++)
        for (int i = 0; i < rows[r].n; i++) {
            const double a = fabs(rows[r].v[i]);
            const char *field = rows[r].field[i];
            /* a spin past the cap: the thresholds scale, so a slower twin can be studied */
            const int spin = rows[r].v == p->initial.rate_deg_s ||
                             rows[r].v == p->linearization.rate_deg_s;
            if (a > rows[r].max && spin)
                return br_fail(err, BR_ERR_INPUT, field,
                               "%g %s is out of range (magnitudes up to %g %s, the fastest spin "
                               "beamrider models); with locked joints every force scales with "
                               "the acceleration a0 (g, or the beam's in free flight), so time "
                               "runs as 1/sqrt(a0) and spin rates and thresholds scale exactly "
                               "as sqrt(a0): study the vehicle at a0/k^2 with the spin / k",
                               rows[r].v[i], rows[r].unit, rows[r].max, rows[r].unit);
            if (a > rows[r].max)
                return br_fail(err, BR_ERR_INPUT, field,
                               "%g %s is out of range (magnitudes up to %g %s)", rows[r].v[i],
                               rows[r].unit, rows[r].max, rows[r].unit);
            if (a > 0 && a < rows[r].min_nonzero)
                return br_fail(err, BR_ERR_INPUT, field,
                               "%g %s is too small (zero, or at least %g %s)", rows[r].v[i],
                               rows[r].unit, rows[r].min_nonzero, rows[r].unit);
        }
    for (int k = 0; k < BR_SHAPE_MAX; k++)
        if (fabs(p->shape[k]) > big) {
            char field[32];
            snprintf(field, sizeof field, "shape_c%d", k);
            return br_fail(err, BR_ERR_INPUT, field,
                           "%g m is out of range (magnitudes up to %g m)", p->shape[k], big);
        }
    return BR_OK;
}

/* the mast-less vehicle and the ballast on the reflector */
static enum br_status check_ballast(const struct br_params *p, struct br_error *err)
{
    if (p->mast != BR_MAST_TUBE && p->mast != BR_MAST_NONE)
        return br_fail(err, BR_ERR_INPUT, "mast", "tube or none, got %d", (int)p->mast);
    const struct { const char *field; double v; } masses[] = {{"rim_mass", p->rim_mass},
                                                               {"apex_mass", p->apex_mass}};
    for (int i = 0; i < 2; i++) {
        if (!(masses[i].v >= 0) || !isfinite(masses[i].v))
            return br_fail(err, BR_ERR_INPUT, masses[i].field,
                           "a mass must be zero or positive, got %g kg", masses[i].v);
        if (masses[i].v > 1e6)
            return br_fail(err, BR_ERR_INPUT, masses[i].field,
                           "%g kg is out of range (up to 1e6 kg)", masses[i].v);
    }
    if (p->mast == BR_MAST_NONE && (!p->hinge_locked[0] || !p->hinge_locked[1]))
        return br_fail(err, BR_ERR_INPUT, "mast",
                       "without a mast there is no hinge: both hinge axes must stay locked "
                       "(hinge_locked_1 = hinge_locked_2 = 1)");
    if (p->mast == BR_MAST_NONE && !p->slider_locked)
        return br_fail(err, BR_ERR_INPUT, "mast",
                       "without a mast there is no sliding joint: it must stay locked "
                       "(slider_locked = 1)");
    return BR_OK;
}

enum br_status br_params_check(const struct br_params *p, struct br_error *err)
{
    const enum br_status bad = BR_ERR_INPUT;
    if (!(p->areal_density_g_m2 > 0) || !isfinite(p->areal_density_g_m2))
        return br_fail(err, bad, "areal_density", "areal density must be positive, got %g g/m^2",
                       p->areal_density_g_m2);
    for (int i = 0; i < 2; i++) {
        if (!(p->half_span[i] > 0) || !isfinite(p->half_span[i]))
            return br_fail(err, bad, i ? "half_span_y" : "half_span_x",
                           "half-spans must be positive, got %g m",
                           p->half_span[i]);
        if (p->elements[i] < 1 || p->elements[i] > 2000)
            return br_fail(err, bad, i ? "elements_y" : "elements_x",
                           "elements per half-span must be 1 to 2000, got %d", p->elements[i]);
    }
    if (p->shape_terms < 1 || p->shape_terms > BR_SHAPE_MAX)
        return br_fail(err, bad, "shape_c0", "shape needs 1 to %d coefficients",
                       BR_SHAPE_MAX);
    for (int k = 0; k < BR_SHAPE_MAX; k++)
        if (!isfinite(p->shape[k])) {
            char field[16];
            snprintf(field, sizeof field, "shape_c%d", k);
            return br_fail(err, bad, field, "shape coefficients must be finite");
        }
    static const char *const r_names[2][3] = {{"r1_x", "r1_y", "r1_z"}, {"r2_x", "r2_y", "r2_z"}};
    for (int k = 0; k < 3; k++) {
        if (!isfinite(p->r1[k])) return br_fail(err, bad, r_names[0][k], "values must be finite");
        if (!isfinite(p->r2[k])) return br_fail(err, bad, r_names[1][k], "values must be finite");
    }
    const struct { const char *label; double v; } nonneg[] = {
        {"tube_density", p->tube_density}, {"tube_radius", p->tube_radius},
        {"tube_thickness", p->tube_thickness}, {"ball_density", p->ball_density},
        {"ball_radius", p->ball_radius}};
    for (int i = 0; i < 5; i++)
        if (!(nonneg[i].v >= 0) || !isfinite(nonneg[i].v))
            return br_fail(err, bad, nonneg[i].label, "must be zero or positive, got %g",
                           nonneg[i].v);
    if (p->tube_thickness > 2.0 * p->tube_radius)
        return br_fail(err, bad, "tube_thickness",
                       "wall thickness %g m exceeds the tube's diameter %g m", p->tube_thickness,
                       2.0 * p->tube_radius);
    for (int i = 0; i < 2; i++) {
        if (p->hinge_locked[i] != 0 && p->hinge_locked[i] != 1)
            return br_fail(err, bad, i ? "hinge_locked_2" : "hinge_locked_1",
                           "flags must be 0 or 1, got %d",
                           p->hinge_locked[i]);
        const double *j = p->joint_axis[i];
        if (!finite_all(j, 3) || j[0] * j[0] + j[1] * j[1] + j[2] * j[2] == 0)
            return br_fail(err, bad, i == 0 ? "joint1_x" : "joint2_x",
                           "the joint axis must be a finite non-zero vector");
        if (!(p->hinge_freq_hz[i] >= 0) || !isfinite(p->hinge_freq_hz[i]))
            return br_fail(err, bad, i ? "hinge_freq_2" : "hinge_freq_1",
                           "frequencies must be zero or positive, got %g", p->hinge_freq_hz[i]);
        if (!(p->hinge_damping_ratio[i] >= 0) || !isfinite(p->hinge_damping_ratio[i]))
            return br_fail(err, bad, i ? "hinge_damping_2" : "hinge_damping_1",
                           "damping ratios must be zero or positive, got %g",
                           p->hinge_damping_ratio[i]);
    }
    static const char *const xyz[2][3] = {{"gravity_x", "gravity_y", "gravity_z"},
                                          {"source_x", "source_y", "source_z"}};
    for (int k = 0; k < 3; k++) {
        if (!isfinite(p->gravity[k])) return br_fail(err, bad, xyz[0][k], "values must be finite");
        if (!isfinite(p->source[k])) return br_fail(err, bad, xyz[1][k], "values must be finite");
    }
    for (int i = 0; i < 2; i++)
        if (!(p->power_index[i] >= 0 && p->power_index[i] <= 1000))
            return br_fail(err, bad, i ? "power_index_y" : "power_index_x", "power indices must be 0 to 1000, got %g",
                           p->power_index[i]);
    /* the optics' fractions (project docs, optics) */
    const struct { const char *field; double v; } fractions[] = {
        {"reflectivity", p->reflectivity},      {"diffuse", p->diffuse},
        {"transmittance", p->transmittance},    {"emissivity_front", p->emissivity[0]},
        {"emissivity_back", p->emissivity[1]}};
    for (int i = 0; i < 5; i++)
        if (!(fractions[i].v >= 0 && fractions[i].v <= 1))
            return br_fail(err, bad, fractions[i].field, "must be between 0 and 1, got %g",
                           fractions[i].v);
    const double shares = p->reflectivity + p->diffuse + p->transmittance;
    if (shares > 1 + 1e-12)
        return br_fail(err, bad, "reflectivity",
                       "reflectivity + diffuse + transmittance = %g exceeds 1 (%g + %g + %g)",
                       shares, p->reflectivity, p->diffuse, p->transmittance);
    if (p->relativity != 0 && p->relativity != 1)
        return br_fail(err, bad, "relativity", "0 or 1, got %d", p->relativity);
    if (!(p->beta >= 0 && p->beta <= 0.99))
        return br_fail(err, bad, "beta", "0 to 0.99 (a fraction of the speed of light), got %g",
                       p->beta);
    if (p->beta > 0 && p->frame != BR_FRAME_FREE)
        return br_fail(err, bad, "beta", "the co-moving frame's speed is free flight's "
                       "(frame=free); levitation holds the vehicle at rest");
    if (!(p->max_temperature >= 0) || !isfinite(p->max_temperature))
        return br_fail(err, bad, "max_temperature",
                       "a temperature in K above 0 (0: no limit), got %g", p->max_temperature);
    if (p->max_temperature > 0 && !(p->emissivity[0] + p->emissivity[1] > 0))
        return br_fail(err, bad, "max_temperature",
                       "a temperature limit needs the sail to radiate: give emissivity_front "
                       "and emissivity_back (their sum above 0)");
    const struct { const char *field; double v; } laser[] = {
        {"laser_off_time", p->laser_off_time}, {"laser_off_distance", p->laser_off_distance},
        {"power_ramp_time", p->power_ramp_time}};
    for (int i = 0; i < 3; i++)
        if (!(laser[i].v >= 0) || !isfinite(laser[i].v))
            return br_fail(err, bad, laser[i].field, "%s above 0 (0: none), got %g",
                           i == 1 ? "a distance in m" : "a lab time in s", laser[i].v);
    if (!(p->laser_off_beta >= 0 && p->laser_off_beta < 1))
        return br_fail(err, bad, "laser_off_beta",
                       "a speed from 0 (none) to below 1 (a fraction of c), got %g",
                       p->laser_off_beta);
    if (p->power_ramp != BR_RAMP_LINEAR && p->power_ramp != BR_RAMP_SMOOTH)
        return br_fail(err, bad, "power_ramp", "linear or smooth, got %d", p->power_ramp);
    if (!(p->wavelength >= 0 && isfinite(p->wavelength)))
        return br_fail(err, bad, "wavelength", "must be zero (not given) or positive, got %g m",
                       p->wavelength);
    if (!(p->film_substrate > 0 && p->film_substrate <= 100))
        return br_fail(err, bad, "film_substrate",
                       "a real index above 0 and up to 100 (1: free-standing), got %g",
                       p->film_substrate);
    if (p->film_polarisation < 0 || p->film_polarisation > 2)
        return br_fail(err, bad, "film_polarisation", "unpolarised, s or p, got %d",
                       p->film_polarisation);
    if (!(p->grating_period >= 0 && p->grating_period <= 1 && isfinite(p->grating_period)))
        return br_fail(err, bad, "grating_period",
                       "zero (not given) or a period up to 1 m, got %g m", p->grating_period);
    if (!(p->grating_taper >= 0 && p->grating_taper < 1))
        return br_fail(err, bad, "grating_taper", "from 0 (a sharp cutoff) to below 1, got %g",
                       p->grating_taper);
    if (p->grating_grooves < 0 || p->grating_grooves > 3)
        return br_fail(err, bad, "grating_grooves", "x, y, radial or azimuthal, got %d",
                       p->grating_grooves);
    if (!p->power_trim && !(p->power_w >= 0 && isfinite(p->power_w)))
        return br_fail(err, bad, "power", "power must be zero or positive, got %g W", p->power_w);
    if (p->quadrature != BR_QUAD_MEMO_GRID && p->quadrature != BR_QUAD_POLAR_GAUSS)
        return br_fail(err, bad, "quadrature", "unknown quadrature %d", (int)p->quadrature);
    if (p->gauss_radial < 1 || p->gauss_radial > 1000 || p->gauss_angular < 1 ||
        p->gauss_angular > 100000)
        return br_fail(err, bad, "gauss_radial", "polar Gauss node counts out of range");
    if (p->integrator != BR_INTEGRATOR_RK4 && p->integrator != BR_INTEGRATOR_RK8PD)
        return br_fail(err, bad, "integrator", "unknown integrator %d", (int)p->integrator);
    if (!(p->max_step > 0) || !isfinite(p->max_step))
        return br_fail(err, bad, "max_step", "the largest step must be positive, got %g s",
                       p->max_step);
    if (p->max_steps < 0)
        return br_fail(err, bad, "max_steps", "zero (no budget) or positive, got %d",
                       p->max_steps);
    if (!(p->tolerance >= 1e-15 && p->tolerance <= 1e-2))
        return br_fail(err, bad, "tolerance", "the tolerance must be 1e-15 to 1e-2, got %g",
                       p->tolerance);
    if (!(p->bound_radius >= 0) || !isfinite(p->bound_radius))
        return br_fail(err, bad, "bound_radius", "zero (the default) or positive, got %g m",
                       p->bound_radius);
    if (!(p->bound_height >= 0) || !isfinite(p->bound_height))
        return br_fail(err, bad, "bound_height", "zero (the default) or positive, got %g m",
                       p->bound_height);
    if (!(p->bound_tilt_deg > 0 && p->bound_tilt_deg <= 180))
        return br_fail(err, bad, "bound_tilt", "between 0 (excluded) and 180 deg, got %g",
                       p->bound_tilt_deg);
    if (!(p->step > 0) || !isfinite(p->step))
        return br_fail(err, bad, "step", "the step must be positive, got %g s",
                       p->step);
    if (!(p->final_time > 0) || !isfinite(p->final_time))
        return br_fail(err, bad, "final_time",
                       "the final time must be positive, got %g s", p->final_time);
    if (p->final_time > 1e9)
        return br_fail(err, bad, "final_time",
                       "%g s is out of range (up to 1e9 s, 32 years)", p->final_time);
    /* fixed steps land on the outputs; the adaptive integrator interpolates to them */
    const int fixed = p->integrator_type ? !p->integrator_type->adaptive
                                         : p->integrator == BR_INTEGRATOR_RK4;
    if (fixed && p->final_time / p->step > (double)BR_MAX_STEPS)
        return br_fail(err, bad, "step",
                       "%g s in steps of %g s are %.3g steps, more than the %.0e a run may take",
                       p->final_time, p->step, p->final_time / p->step, (double)BR_MAX_STEPS);
    if (!fixed && p->final_time / p->max_step > (double)BR_MAX_STEPS)
        return br_fail(err, bad, "max_step",
                       "a largest step of %g s would need more than %.0e steps for %g s (at "
                       "least %g s)",
                       p->max_step, (double)BR_MAX_STEPS, p->final_time,
                       BR_MIN_STEP_FRACTION * p->final_time);
    if (p->output_dt > 0 && p->final_time / p->output_dt > (double)BR_MAX_ROWS)
        return br_fail(err, bad, "output_dt",
                       "%g s at %g s intervals are %.3g output rows, more than the %ld a run may "
                       "write (at least %g s)",
                       p->final_time, p->output_dt, p->final_time / p->output_dt, BR_MAX_ROWS,
                       p->final_time / (double)BR_MAX_ROWS);
    if (!(p->output_dt > 0) || !isfinite(p->output_dt) ||
        (fixed && !is_multiple(p->output_dt, p->step)))
        return br_fail(err, bad, "output_dt",
                       "the output interval %g s must be a whole multiple of the step %g s",
                       p->output_dt, p->step);
    if (!(p->bounce_check_dt >= 0) || !isfinite(p->bounce_check_dt) ||
        (fixed && p->bounce_check_dt > 0 && !is_multiple(p->bounce_check_dt, p->step)))
        return br_fail(err, bad, "bounce_check_dt",
                       "the check interval %g s must be 0 or a whole multiple of the step",
                       p->bounce_check_dt);
    if (p->slider_locked != 0 && p->slider_locked != 1)
        return br_fail(err, bad, "slider_locked",
                       "the flag must be 0 or 1, got %d", p->slider_locked);
    if (!(p->slider_freq_hz >= 0) || !isfinite(p->slider_freq_hz))
        return br_fail(err, bad, "slider_freq",
                       "the frequency must be zero or positive, got %g", p->slider_freq_hz);
    if (!(p->slider_damping_ratio >= 0) || !isfinite(p->slider_damping_ratio))
        return br_fail(err, bad, "slider_damping",
                       "the damping ratio must be zero or positive, got %g", p->slider_damping_ratio);
    if (!isfinite(p->slider_offset) || !isfinite(p->slider_rate))
        return br_fail(err, bad, "slider0", "values must be finite");
    if (p->mesh_subdivision < -1 || p->mesh_subdivision > 6)
        return br_fail(err, bad, "mesh_subdivision",
                       "-1 (chosen from the beam's and the reflector's scales) or 0 to 6 (4^k "
                       "elements a facet), got %d",
                       p->mesh_subdivision);
    if (p->mesh_normals != BR_MESH_FLAT && p->mesh_normals != BR_MESH_SMOOTH)
        return br_fail(err, bad, "mesh_normals", "flat or smooth, got %d", p->mesh_normals);
    if (p->spinup < BR_SPINUP_NONE || p->spinup > BR_SPINUP_TABLE)
        return br_fail(err, bad, "spinup", "unknown spin-up profile %d", p->spinup);
    if (!(fabs(p->spinup_torque) <= 1e6))
        return br_fail(err, bad, "spinup_torque", "a finite torque up to 1e6 N m, got %g N m",
                       p->spinup_torque);
    if (!(p->spinup_start >= 0 && p->spinup_start <= 1e9))
        return br_fail(err, bad, "spinup_start", "zero or positive (up to 1e9 s), got %g s",
                       p->spinup_start);
    if (!(p->spinup_time >= 0 && p->spinup_time <= 1e9) ||
        ((p->spinup == BR_SPINUP_CONSTANT || p->spinup == BR_SPINUP_RAMP) &&
         !(p->spinup_time > 0)))
        return br_fail(err, bad, "spinup_time",
                       "the time the torque acts must be positive (up to 1e9 s), got %g s",
                       p->spinup_time);
    if (p->spinup == BR_SPINUP_TABLE && !p->spinup_table[0])
        return br_fail(err, bad, "spinup_table", "spinup=table needs the table file");
    enum br_status s = check_initial(&p->linearization, 1, err);
    if (s) return s;
    s = check_initial(&p->initial, 0, err);
    if (s) return s;
    for (int i = 0; i < 2; i++) {
        if (!isfinite(p->hinge_angle_deg[i]))
            return br_fail(err, bad, i ? "hinge2_0" : "hinge1_0", "values must be finite");
        if (!isfinite(p->hinge_rate_deg_s[i]))
            return br_fail(err, bad, i ? "hinge2_rate0" : "hinge1_rate0",
                           "values must be finite");
        if (!isfinite(p->boundary_start[i]))
            return br_fail(err, bad, i ? "boundary_y0" : "boundary_x0", "values must be finite");
        if (!(p->boundary_increment[i] >= 0) || !isfinite(p->boundary_increment[i]))
            return br_fail(err, bad, i ? "boundary_dy" : "boundary_dx",
                           "increments must be zero or positive");
    }
    s = check_magnitudes(p, err);
    return s ? s : check_ballast(p, err);
}
