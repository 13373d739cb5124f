/* beamrider: the inputs: struct br_params, its defaults, the parameter table, the case files' groups (include <beamrider.h> for all of it) */
#ifndef BEAMRIDER_PARAMS_H
#define BEAMRIDER_PARAMS_H

#include "beamrider/base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- inputs --------------------------------------------------------------------------------- */

enum br_quadrature {
    BR_QUAD_MEMO_GRID,  /* the memo's rectangular node grid, first order at the rim */
    BR_QUAD_POLAR_GAUSS /* Gauss-Legendre in radius times midpoint rule in angle */
};

/* The frame the vehicle is simulated in (docs/beams.md, frames): levitation in gravity (the
 * memo's; the power trimmed to hold the weight) or free flight (no gravity, the power given; the
 * co-accelerating frame, in which the thrust's acceleration a0 acts like gravity -a0 Z, or -a0
 * along the beam's axis when it is tilted). */
enum br_frame { BR_FRAME_LEVITATION, BR_FRAME_FREE };

/* Power modulation P(t) = P0 (1 + m w(t)): w a sine of the modulation frequency, or a pulse
 * train (+1 for the duty fraction of each period, -1 for the rest). */
enum br_waveform { BR_WAVE_SINE, BR_WAVE_PULSE };

/* Pointing jitter of the beam axis (or the point source) across the beam: none, a sinusoid
 * along X, or a seeded Ornstein-Uhlenbeck process on X and Y. */
enum br_jitter { BR_JITTER_NONE, BR_JITTER_SINE, BR_JITTER_OU };

/* How the acceleration run's power rises from 0 over power_ramp_time from the start (lab time
 * t): linearly, P t / T, or smoothly, P (1 - cos(pi t / T)) / 2; both give the same energy. */
enum br_power_ramp { BR_RAMP_LINEAR, BR_RAMP_SMOOTH };

/* Longest path a table-file parameter may hold. */
#define BR_PATH_MAX 1024

enum br_integrator_kind {
    BR_INTEGRATOR_RK4,  /* fixed-step classical Runge-Kutta, the memo's */
    BR_INTEGRATOR_RK8PD /* adaptive Prince-Dormand 8(7) with dense output */
};

/* One rigid state as the memo's param_ic gives it. */
struct br_initial {
    double position[3];     /* reflector CM, inertial, m */
    double velocity[3];     /* reflector CM, inertial, m/s */
    double attitude_deg[3]; /* 3-2-1 Euler angles (phi_x, theta_y, psi_z), deg */
    double rate_deg_s[3];   /* reflector angular rate in frame A, deg/s */
};

/* A mesh's elements: on its facets with their normals, or on the smooth surface through its
 * vertices (Phong's: each facet's points drawn toward the tangent planes of its vertices,
 * whose normals are the area-weighted means of their facets'), with that surface's normals. */
enum br_mesh_normals { BR_MESH_FLAT, BR_MESH_SMOOTH };
/* the light's polarisation as the thin-film optics take it, relative to each element's plane of
 * incidence (film_polarisation) */
enum br_polarisation { BR_POLARISATION_UNPOLARISED, BR_POLARISATION_S, BR_POLARISATION_P };
/* which way a grating's grooves run on each element (grating_grooves): along x_A or y_A projected
 * into the element's plane, radially from the z_A axis (spokes) or around it (rings) */
enum br_grating_grooves { BR_GROOVES_X, BR_GROOVES_Y, BR_GROOVES_RADIAL, BR_GROOVES_AZIMUTHAL };

/* The mast: the memo's tube and ballast ball, or none (the reflector with its ballast alone). */
enum br_mast { BR_MAST_TUBE, BR_MAST_NONE };
/* a laser array's aperture (the array and capture beams): a disc or a square */
enum br_array_shape { BR_ARRAY_CIRCLE, BR_ARRAY_SQUARE };

struct br_integrator_type;

struct br_params {
    /* reflector (param_inputs "Reflector Data") */
    double areal_density_g_m2;
    double half_span[2]; /* a along x_A, b along y_A, m */
    int elements[2];     /* memo grid elements per half-span */
    int shape_terms;     /* number of polynomial coefficients in use */
    double shape[BR_SHAPE_MAX]; /* z = sum c_k u^k, m */

    /* mast ("Mast Data") */
    double r1[3]; /* reflector CM -> hinge, frame A, m */
    double r2[3]; /* ball centre -> hinge, frame A, m */
    double tube_density, tube_radius, tube_thickness; /* kg/m^3, m, m */
    double ball_density, ball_radius;                 /* kg/m^3, m */

    /* hinge ("Hinge Joint Properties") */
    int hinge_locked[2];
    double joint_axis[2][3];
    double hinge_freq_hz[2];
    double hinge_damping_ratio[2];

    /* sliding joint along the mast ("Slider Joint Properties", optional group): body B slides
     * from the hinge along the mast axis; spring and dashpot as (Hz, ratio) of B's mass */
    int slider_locked;
    double slider_freq_hz, slider_damping_ratio;
    double slider_offset, slider_rate; /* initial state, m and m/s (positive: away from A) */

    /* environment ("Gravity Field", "Beam Data") */
    double gravity[3];      /* m/s^2, inertial */
    double source[3];       /* reflector CM (nominal) -> source, inertial, m */
    double power_index[2];  /* n_x, n_y */
    double reflectivity;    /* specular reflectance rho_s; 1 = perfect specular reflector */
    int power_trim;         /* 1: power = levitation power at the null state */
    double power_w;         /* transmitted power when power_trim == 0, W */

    /* the beam beyond the memo (docs/beams.md): a kind by name (br_beam_name lists them;
     * "cosn" is the memo's), the parameters its kind reads, where its axis is, how it varies */
    char beam[32];
    double beam_waist;          /* w, the 1/e^2 intensity radius, m */
    double beam_order;          /* supergaussian order m */
    double beam_radius;         /* tophat radius R_b, m */
    double ring_radius;         /* ring: radius of the lobes' circle, m */
    int ring_lobes;             /* ring: number of Gaussian lobes K */
    double beam_divergence_deg; /* point-source gaussian: theta_0 (1/e^2 half-angle), deg */
    double beam_quality;        /* diffracting-gaussian: M^2 >= 1 */
    double array_diameter;      /* array, capture: the laser array's diameter (square: side), m */
    int array_shape;            /* array, capture: enum br_array_shape */
    char beam_table[BR_PATH_MAX]; /* table beams: the file of I(rho) or G(theta) */
    double beam_offset[2];      /* the axis (or the source) moved along X, Y, m */
    double beam_tilt_deg[2];    /* the axis leans toward +X, +Y by these angles, deg */
    enum br_waveform power_waveform;
    double power_mod, power_mod_hz, pulse_duty; /* depth m, frequency, pulse duty fraction */
    enum br_jitter jitter;
    double jitter_rms;          /* RMS offset per jittered axis, m */
    double jitter_hz;           /* sine jitter frequency */
    double jitter_time;         /* Ornstein-Uhlenbeck correlation time, s */
    int jitter_seed;

    /* optics (docs/beams.md, optics): with reflectivity rho_s, diffuse reflectance rho_d,
     * transmittance tau and absorptance 1 - rho_s - rho_d - tau; thermal re-emission when an
     * emissivity is positive; or rho_s, rho_d, tau against the incidence angle from a file */
    double diffuse, transmittance;
    double emissivity[2];       /* front (lit side), back */
    int bounces;                /* hits traced per specular ray: 1, the memo's single bounce */
    char optics_table[BR_PATH_MAX];
    char optics[32];            /* the optics kind (br_optics_name lists them; "film") */
    double wavelength;          /* the light's wavelength in the lab, m (0: not given) */
    /* the thin-film kind (docs/beams.md, optics): its layers from the light's side as
     * "thickness:n+ki" items separated by commas, the index of the substrate behind them (1: a
     * free-standing stack) and the light's polarisation, enum br_polarisation */
    char film_stack[BR_PATH_MAX];
    double film_substrate;
    int film_polarisation;
    /* the grating kind (docs/beams.md, gratings): its orders with their efficiencies ("R0:0.1,
     * R1:0.8,T0:0.05") or, with a table, the orders its columns give ("R0,R1,T0"); the period
     * (m), the grooves' direction (enum br_grating_grooves), the normal direction cosine below
     * which an order's efficiency falls smoothly to 0 at its cutoff (0: a sharp cutoff) and the
     * file of the efficiencies against the in-plane incidence angle (empty: constant) */
    char grating_orders[256];
    double grating_period;
    int grating_grooves;
    double grating_taper;
    char grating_table[BR_PATH_MAX];
    /* the force-table kind: the file of the force per unit incident power along n and along
     * the grating vector against the in-plane incidence angle (its K as grating_grooves') */
    char force_table[BR_PATH_MAX];
    /* the sail's regions (docs/beams.md, regions): "" (one optics over the whole sail),
     * "halves" (the half x_A < 0 the mirror image of the half x_A > 0 in the plane x_A = 0: a
     * bigrating), "sectors:N" (N sectors about z_A, sector 0 centred on +x_A, sector k its image
     * turned by 2 pi k / N)
     * or "rings:R:kind" (the disc rho_A < R, m, answered by the optics kind named, the rest by
     * optics) */
    char optics_regions[64];
    enum br_frame frame;
    /* light on moving elements (docs/beams.md, relativity): 1 transforms each element's light
     * into its rest frame and its force back; beta, the free-flight frame's speed along the
     * beam (fraction of c): the co-moving frame at that speed */
    int relativity;
    double beta;
    double max_temperature; /* K: a run whose hottest element passes it ends overheated (0: none) */
    /* the acceleration run's laser (docs/beams.md, the acceleration run): it goes off at the
     * first of a lab time (s), a distance along the beam (m) or a speed (fraction of c) given
     * (0: not that one; the time is when the last light reaches the sail), and its power rises
     * from 0 over power_ramp_time s (0: at full power from the start) as power_ramp says
     * (enum br_power_ramp) */
    double laser_off_time, laser_off_distance, laser_off_beta;
    int power_ramp;
    double power_ramp_time;

    /* the reflector's shape kind (br_shape_name lists them; "polynomial" is the memo's, which
     * reads shape[]) and the other kinds' parameters */
    char shape_kind[24];
    double curvature_radius;    /* sphere: radius of curvature R, m */
    double focal_length;        /* paraboloid: f, m */
    int convex;                 /* sphere, paraboloid: 1 bulges toward the beam */
    char profile_table[BR_PATH_MAX]; /* profile: the file of z(r) */
    char mesh_file[BR_PATH_MAX]; /* mesh: the triangle mesh (STL, OBJ, PLY), frame A, m */
    double mesh_scale;          /* mesh: the file's coordinates times this are metres */
    /* mesh: each facet split into 4^k elements, k = mesh_subdivision, or with -1 the least k
     * that makes every element's edges an eighth of the beam's and the reflector's scales or
     * less (at most 4); and the elements on the facets with their normals, or on the smooth
     * surface through the vertices (Phong's, with its own normals), enum br_mesh_normals */
    int mesh_subdivision;
    int mesh_normals;

    /* numerics */
    enum br_quadrature quadrature;
    int gauss_radial, gauss_angular; /* polar Gauss nodes N_r, N_t */
    enum br_integrator_kind integrator;
    /* NULL: the integrator `integrator` names; else this type (a caller's own, or br_rk4,
     * br_rk8pd) integrates every run made from these parameters - time runs, maps and searches,
     * the optimiser's and spin-up's runs, and the Floquet tests' flows. The case files and the
     * parameter table hold the enum only. */
    const struct br_integrator_type *integrator_type;
    double tolerance;                   /* adaptive integrator: absolute error per step */
    double max_step;                    /* adaptive integrator: largest step, s */
    int max_steps;                      /* the most steps a run may take; 0: BR_MAX_STEPS */
    double step, final_time, output_dt; /* s (param_sim); step: RK4's */
    double bounce_check_dt;             /* s between single-bounce checks; 0 = every output */
    /* boundedness: a run stops when the reflector CM leaves the cylinder of this radius about
     * the beam axis or moves this far vertically from its start, or its axis tilts this far.
     * 0 (the default) for radius and height means max(a, b) and half the source distance */
    double bound_radius, bound_height, bound_tilt_deg;
    int stop_on_multiple_reflection;

    /* initial conditions (param_ic) */
    struct br_initial linearization; /* "Inputs for linearization" */
    struct br_initial initial;       /* "Reflector Initial State" */
    double hinge_angle_deg[2], hinge_rate_deg_s[2];
    double boundary_start[2], boundary_increment[2]; /* "Inputs for stability analysis", m */

    /* spin-up (docs/model.md, the spin-up torque): a prescribed torque about z_A applied to
     * body A, the reflector. `spinup` holds an enum br_spinup (declared below): none (the
     * memo's), constant, ramp or table */
    int spinup;
    double spinup_torque;             /* tau: constant's torque, ramp's mean torque, N m */
    double spinup_start, spinup_time; /* t0 and the duration T, s */
    char spinup_table[BR_PATH_MAX];   /* table: the file of tau(t) (s, N m) */
    /* the vehicle without its mast, and ballast on the reflector ("Mast and Ballast", optional
     * group): BR_MAST_NONE leaves out the tubes and the ball (the hinge and slider must stay
     * locked); a thin ring of rim_mass kg along the rim (u = 1), uniform along its length, and
     * a point of apex_mass kg at the apex (u = 0), both part of body A */
    enum br_mast mast;
    double rim_mass, apex_mass; /* kg */
    /* a name for the design ("" none): titles every output of the command line */
    char name[128];
};

/* The memo's nominal configuration P*: 22 cm cone, 6 cm high, 33 cm mast, n = 2.5, source
 * 40 cm below, hinge locked; 100 s with 0.1 s output. Numerics: beamrider's defaults, polar
 * Gauss elements and the adaptive integrator. */
struct br_params br_params_default(void);

/* The memo's numerics exactly: its element grid (N = 25 unless the case says otherwise) and
 * fixed-step RK4 at the case's step. Reading the memo's files selects them. */
void br_params_use_memo_numerics(struct br_params *p);

/* Fill `p` with a named built-in case: "fig18", "p-star", "damped34", "damped34-released",
 * "damped34-slider" or "laser-gaussian" (br_case_names lists them). */
enum br_status br_params_case(const char *name, struct br_params *p, struct br_error *err);

/* The names of the built-in cases, NULL-terminated, and a one-line description of each. */
extern const char *const br_case_names[];
/* The case a caller starts from when none is named: the command line without a case directory
 * or --case, and Python's Params() ("fig18": P* at n = 2.3 started 4 cm, 2 cm off the axis). */
const char *br_default_case(void);
const char *br_case_description(const char *name);

/* Limits that keep every run bounded in time and output: output rows of one run (final time
 * over output interval) and steps (final time over the RK4 step or the adaptive integrator's
 * largest step). The adaptive integrator stops with BR_STALLED when a step falls below
 * BR_MIN_STEP_FRACTION of the final time, and every run when it has taken max_steps steps
 * (a budget a caller may set lower). */
#define BR_MAX_ROWS 1000000L
#define BR_MAX_STEPS 1000000000L
#define BR_MIN_STEP_FRACTION 1e-9

/* Checks that every input is possible on its own (positive radii, whole element counts, an
 * output interval that is a multiple of the step, ...). The model checks the rest. */
enum br_status br_params_check(const struct br_params *p, struct br_error *err);

/* ---- the parameter table -------------------------------------------------------------------- */

/* One named parameter, as `--set`, sweeps, the echo of inputs and the help text see it. */
struct br_param_info {
    const char *name;  /* e.g. "span" */
    const char *unit;  /* e.g. "m", "deg/s", "" */
    const char *help;  /* one line */
    /* the case files' group that holds it by this name, when the memo's labels do not: the
     * optional "Beam, Optics and Frame" or "Reflector Shape" group of param_inputs; NULL
     * otherwise */
    const char *case_group;
    int text;          /* 1: a word or a path, not a number (br_params_set_value refuses it) */
};

/* The groups of param_inputs that the memo's program never sees: beam, optics and frame; the
 * reflector's shape beyond the memo's polynomial. */
#define BR_BEYOND_GROUP "Beam, Optics and Frame"
#define BR_SHAPE_GROUP "Reflector Shape"

int br_param_count(void);
const struct br_param_info *br_param_at(int index);
const struct br_param_info *br_param_find(const char *name);

/* Set a parameter from text ("0.24", "gauss"); an error names the parameter. A number may carry
 * a unit suffix its table unit takes ("20GW" for a power in MW, "120Hz" or "1300rev/s" for a
 * spin in deg/s, "22cm" for a length in m; br_unit_factor), converted to the table's unit; an
 * error names the unit expected. */
enum br_status br_params_set(struct br_params *p, const char *name, const char *value,
                             struct br_error *err);
/* Set a numeric parameter. */
enum br_status br_params_set_value(struct br_params *p, const char *name, double value,
                                   struct br_error *err);
/* Read a numeric parameter (a choice as its index). */
enum br_status br_params_get_value(const struct br_params *p, const char *name, double *value,
                                   struct br_error *err);
/* 1 and *factor (one `suffix` in `table_unit`) when a unit of the parameter table takes that
 * suffix ("GW" for "MW": 1000; "Hz" for "deg/s": 360), else 0; and the suffixes a table unit
 * takes, "W, kW, MW, GW, TW" ("" for none). */
int br_unit_factor(const char *table_unit, const char *suffix, double *factor);
void br_unit_list(const char *table_unit, char *out, size_t size);
/* The number written in text[0 .. end) times factor: a power of ten moves the decimal exponent
 * instead, so that "5.6" with a centimetre's 1e-2 is the double nearest 0.056, as "0.056" is
 * (a product would be 1 ulp off); other factors multiply. */
double br_unit_scale(const char *text, const char *end, double factor);
/* 1 when the parameter holds its br_params_default() value. */
int br_params_is_default(const struct br_params *p, const char *name);
/* Write the parameter's current value as text into `buf`. */
void br_params_format(const struct br_params *p, const char *name, char *buf, size_t size);

/* ---- vehicles without a mast ------------------------------------------------------------ */

/* The case files' optional group of the mast choice and the reflector's ballast (params mast,
 * rim_mass, apex_mass; enum br_mast and the bodies BR_BODY_RIM, BR_BODY_APEX). */
#define BR_MAST_GROUP "Mast and Ballast"

/* ---- the case files' schema ---------------------------------------------------------------- */

/* The parameter table as the case files' schema: every value of a memo line has a name of its
 * own. 1 when `name` is one of the names that exist for that alone, the single components of
 * the memo's vectors and states that no other row names (shape_c5 to shape_c8, r1_x ... r2_z,
 * joint1_x ... joint2_z, gravity_x ... gravity_z, source_z, lin_x ... lin_wz, wz0,
 * boundary_y0): --set, sweeps, help params and the case files take them like any other name;
 * the echo of inputs, the run record's parameters and a map's input key list the table
 * without them. 0 for every other name. */
int br_param_is_component(const char *name);

#ifdef __cplusplus
}
#endif

#endif
