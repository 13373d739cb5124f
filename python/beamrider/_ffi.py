"""The C library through cffi in ABI mode: declarations mirrored by hand from beamrider.h,
and the shared library found and opened (no compiler is needed)."""
import os

try:
    import cffi
except ImportError as e:  # (the interpreter is not the one the dependencies were installed for)
    raise ImportError("beamrider needs cffi and numpy in this interpreter: pip install cffi "
                      "numpy, or Debian's python3-cffi python3-numpy with /usr/bin/python3 "
                      "(docs/python.md)") from e

# the declarations this package uses, as beamrider.h gives them (tests/python checks the
# sizes and offsets of every struct here against the C compiler's)
CDEF = r"""
const char *br_version(void);
int br_abi_version(void);
typedef int sig_atomic_t;
struct br_integrator_type;

enum br_status {
    BR_OK = 0, BR_ERR_INPUT, BR_ERR_CANNOT_LEVITATE, BR_ERR_UNSUPPORTED, BR_ERR_IO,
    BR_ERR_NOMEM, BR_FELL_OVER, BR_LEFT_BEAM, BR_DIVERGED, BR_MULTIPLE_REFLECTION,
    BR_INTERRUPTED, BR_STALLED, BR_OUT_OF_RANGE, BR_OVERHEATED
};

struct br_error {
    enum br_status status;
    char file[1024];
    int line;
    char field[64];
    char message[512];
};
const char *br_status_string(enum br_status s);

struct br_hooks {
    void *ctx;
    void (*progress)(void *ctx, const char *unit, double done, double total);
    void (*warning)(void *ctx, const char *message);
    const volatile sig_atomic_t *cancel;
};
int br_cancel_on_sigint(volatile sig_atomic_t *flag);
void br_cancel_on_sigint_end(void);

enum br_quadrature { BR_QUAD_MEMO_GRID, BR_QUAD_POLAR_GAUSS };
enum br_frame { BR_FRAME_LEVITATION, BR_FRAME_FREE };
enum br_mast { BR_MAST_TUBE, BR_MAST_NONE };
enum br_waveform { BR_WAVE_SINE, BR_WAVE_PULSE };
enum br_jitter { BR_JITTER_NONE, BR_JITTER_SINE, BR_JITTER_OU };
enum br_power_ramp { BR_RAMP_LINEAR, BR_RAMP_SMOOTH };
enum br_integrator_kind { BR_INTEGRATOR_RK4, BR_INTEGRATOR_RK8PD };

struct br_initial {
    double position[3];
    double velocity[3];
    double attitude_deg[3];
    double rate_deg_s[3];
};

struct br_params {
    double areal_density_g_m2;
    double half_span[2];
    int elements[2];
    int shape_terms;
    double shape[9];
    double r1[3];
    double r2[3];
    double tube_density, tube_radius, tube_thickness;
    double ball_density, ball_radius;
    int hinge_locked[2];
    double joint_axis[2][3];
    double hinge_freq_hz[2];
    double hinge_damping_ratio[2];
    int slider_locked;
    double slider_freq_hz, slider_damping_ratio;
    double slider_offset, slider_rate;
    double gravity[3];
    double source[3];
    double power_index[2];
    double reflectivity;
    int power_trim;
    double power_w;
    char beam[32];
    double beam_waist;
    double beam_order;
    double beam_radius;
    double ring_radius;
    int ring_lobes;
    double beam_divergence_deg;
    double beam_quality;
    double array_diameter;
    int array_shape;
    char beam_table[1024];
    double beam_offset[2];
    double beam_tilt_deg[2];
    enum br_waveform power_waveform;
    double power_mod, power_mod_hz, pulse_duty;
    enum br_jitter jitter;
    double jitter_rms;
    double jitter_hz;
    double jitter_time;
    int jitter_seed;
    double diffuse, transmittance;
    double emissivity[2];
    int bounces;
    char optics_table[1024];
    char optics[32];
    double wavelength;
    char film_stack[1024];
    double film_substrate;
    int film_polarisation;
    char grating_orders[256];
    double grating_period;
    int grating_grooves;
    double grating_taper;
    char grating_table[1024];
    char force_table[1024];
    char optics_regions[64];
    enum br_frame frame;
    int relativity;
    double beta;
    double max_temperature;
    double laser_off_time;
    double laser_off_distance;
    double laser_off_beta;
    int power_ramp;
    double power_ramp_time;
    char shape_kind[24];
    double curvature_radius;
    double focal_length;
    int convex;
    char profile_table[1024];
    char mesh_file[1024];
    double mesh_scale;
    int mesh_subdivision;
    int mesh_normals;
    enum br_quadrature quadrature;
    int gauss_radial, gauss_angular;
    enum br_integrator_kind integrator;
    const struct br_integrator_type *integrator_type;
    double tolerance;
    double max_step;
    int max_steps;
    double step, final_time, output_dt;
    double bounce_check_dt;
    double bound_radius, bound_height, bound_tilt_deg;
    int stop_on_multiple_reflection;
    struct br_initial linearization;
    struct br_initial initial;
    double hinge_angle_deg[2], hinge_rate_deg_s[2];
    double boundary_start[2], boundary_increment[2];
    int spinup;
    double spinup_torque;
    double spinup_start, spinup_time;
    char spinup_table[1024];
    enum br_mast mast;
    double rim_mass, apex_mass;
    char name[128];
};

struct br_params br_params_default(void);
void br_params_use_memo_numerics(struct br_params *p);
enum br_status br_params_case(const char *name, struct br_params *p, struct br_error *err);
extern const char *const br_case_names[];
const char *br_default_case(void);
const char *br_case_description(const char *name);
enum br_status br_params_check(const struct br_params *p, struct br_error *err);

struct br_param_info {
    const char *name;
    const char *unit;
    const char *help;
    const char *case_group;
    int text;
};
int br_param_count(void);
const struct br_param_info *br_param_at(int index);
const struct br_param_info *br_param_find(const char *name);
int br_param_is_component(const char *name);
int br_case_holds(const char *name);
int br_param_no_effect(const struct br_params *p, const char *name, char *why, size_t size);
enum br_status br_params_hop_estimate(const struct br_params *p, double *w, struct br_error *err);
int br_params_cone_single_bounce(const struct br_params *p, double *height, double *limit);
enum br_status br_params_set(struct br_params *p, const char *name, const char *value,
                             struct br_error *err);
enum br_status br_params_set_value(struct br_params *p, const char *name, double value,
                                   struct br_error *err);
int br_params_is_default(const struct br_params *p, const char *name);
void br_params_format(const struct br_params *p, const char *name, char *buf, size_t size);

struct br_model;
enum br_status br_model_create(const struct br_params *p, struct br_model **out,
                               struct br_error *err);
void br_model_free(struct br_model *m);
const struct br_params *br_model_params(const struct br_model *m);

struct br_mass_props {
    double mass;
    double cm[3];
    double inertia[3][3];
};
void br_model_mass_props(const struct br_model *m, int b, struct br_mass_props *out);
struct br_forces {
    double force[3];
    double force_body[3];
    double torque[3];
    double incident, absorbed, transmitted, diffuse, escaped, remainder;
};
int br_model_element_count(const struct br_model *m);
double br_model_area(const struct br_model *m);
double br_model_power(const struct br_model *m);
int br_model_time_varying(const struct br_model *m);

struct br_state {
    double t;
    int n;
    double x[21];
};
void br_state_from_initial(const struct br_model *m, const struct br_initial *ic,
                           struct br_state *s);
void br_state_forces(const struct br_model *m, const struct br_state *s, struct br_forces *out);
void br_model_beam_axis(const struct br_model *m, double t, const double r[3], double nearest[3],
                        double *offset);

struct br_sample {
    double t;
    const struct br_state *state;
    double vehicle_cm[3];
    double hinge[2], hinge_rate[2];
    double slider, slider_rate;
    double flux;
    double tilt;
    double force[3], torque[3];
    double incident, absorbed;
    double beam_axis[2];
    double offset;
    double temperature;
};

struct br_sim_observer {
    void *ctx;
    int (*sample)(void *ctx, const struct br_model *m, const struct br_sample *s);
    struct br_hooks hooks;
};

struct br_sim_report {
    enum br_status status;
    const char *criterion;
    double t_end;
    double last_step;
    long steps;
    long samples;
    long bounce_checks;
    long bounce_violations;
    long bounce_checks_hit;
    int bounce_elements_max;
    double bounce_fraction_max;
    double bounce_fraction_mean;
    double first_violation_t;
    int first_violation_element;
    double offset_rms, offset_max;
    double tilt_rms_deg, tilt_max_deg;
};
struct br_seed_run {
    int seed;
    enum br_status status;
    const char *criterion;
    double t_end;
    double offset_rms, offset_max;
    double tilt_rms_deg, tilt_max_deg;
};
enum br_status br_seeds_run(const struct br_params *p, int first, int n, struct br_seed_run *out,
                            const struct br_hooks *hooks, struct br_error *err);
const char *br_sim_bounce_verdict(const struct br_sim_report *r, int bounces);
const char *br_bounce_share_verdict(double share, int bounces);
enum br_status br_state_check(const struct br_model *m, const struct br_state *s,
                              struct br_error *err);
enum br_status br_simulate(const struct br_model *m, struct br_state *s,
                           const struct br_sim_observer *obs, struct br_sim_report *report,
                           struct br_error *err);

enum br_jacobian_form { BR_JACOBIAN_RAW, BR_JACOBIAN_TANGENT };
int br_model_jacobian_size(const struct br_model *m, enum br_jacobian_form form);

enum br_mode_kind {
    BR_MODE_FREE_ROTATION, BR_MODE_QUATERNION_NORM, BR_MODE_LOCKED_JOINT, BR_MODE_HOPPING,
    BR_MODE_PENDULUM, BR_MODE_HINGE, BR_MODE_SLIDER, BR_MODE_OTHER, BR_MODE_DRIFT,
    BR_MODE_LATERAL, BR_MODE_TILT
};
const char *br_mode_kind_name(enum br_mode_kind k);
enum br_verdict { BR_UNSTABLE, BR_NEUTRALLY_STABLE, BR_DAMPED, BR_NO_VERDICT };
int br_verdict_stable(enum br_verdict v);
const char *br_verdict_name(enum br_verdict v);

struct br_mode {
    double re, im;
    double freq;
    double damping_ratio;
    enum br_mode_kind kind;
};
struct br_stability {
    int n;
    enum br_jacobian_form form;
    struct br_mode mode[21];
    enum br_verdict verdict;
    double tolerance;
    double zero_tolerance;
    double max_growth;
    double period;
    double imbalance;
    char imbalance_what[96];
    double strikes_again;
};
enum br_status br_stability_eigen(const struct br_model *m, const struct br_state *at,
                                  enum br_jacobian_form form, double *A,
                                  struct br_stability *out, struct br_error *err);
enum br_status br_stability_floquet(const struct br_model *m, const struct br_state *at,
                                    double period, struct br_stability *out,
                                    struct br_error *err);
double br_floquet_period(double spin, double fallback);
enum br_status br_stability_shapes(const struct br_model *m, const struct br_state *at,
                                   struct br_stability *out, double *re, double *im,
                                   struct br_error *err);
const char *br_model_coordinate_name(const struct br_model *m, int i);
const char *br_model_coordinate_unit(const struct br_model *m, int i);
void br_mode_participation(const struct br_model *m, const double *re, const double *im,
                           double share[5]);
void br_mode_describe(const struct br_model *m, const double *re, const double *im, char *buf,
                      size_t size);

struct br_sweep_axis {
    const char *name;
    double from, to, step;
};
int br_sweep_axis_count(const struct br_sweep_axis *axis);
enum br_status br_grid_count(const struct br_sweep_axis *axes, int naxes, size_t point_bytes,
                             int64_t *count, struct br_error *err);
struct br_sweep_point {
    double value[2];
    enum br_status status;
    char reason[200];
    double power;
    struct br_stability eig;
    int has_floquet;
    struct br_stability floquet;
};
enum br_status br_sweep_run(const struct br_params *base, const struct br_sweep_axis *axes,
                            int naxes, enum br_jacobian_form form, struct br_sweep_point *out,
                            const struct br_hooks *hooks, struct br_error *err);
void br_set_threads(int n);
enum br_status br_threads_check(int n, const char *field, struct br_error *err);

struct br_domain_point {
    double value[3];
    enum br_status status;
    double t_end;
};
struct br_domain_cache;
enum br_status br_domain_cache_create(int naxes, struct br_domain_cache **out,
                                      struct br_error *err);
void br_domain_cache_free(struct br_domain_cache *c);
struct br_domain_hooks {
    struct br_hooks hooks;
    void *ctx;
    enum br_status (*finished)(void *ctx, const struct br_domain_point *pt,
                               struct br_error *err);
    int rank, ranks;
};
enum br_status br_boundary_check(const struct br_model *m, int max, struct br_error *err);
void br_model_bounds(const struct br_model *m, double *radius, double *height, double *tilt_deg);
enum br_status br_boundary_search(const struct br_model *m, struct br_domain_cache *cache,
                                  const struct br_domain_hooks *hooks, double *bx, double *by,
                                  int max, int *n, struct br_error *err);
enum br_status br_domain_map(const struct br_model *m, const struct br_sweep_axis *axes,
                             int naxes, struct br_domain_point *out,
                             struct br_domain_cache *cache, const struct br_domain_hooks *hooks,
                             struct br_error *err);
enum br_status br_domain_check_axes(const struct br_sweep_axis *axes, int naxes,
                                    struct br_error *err);

struct br_provenance;
enum br_status br_provenance_create(struct br_provenance **out, struct br_error *err);
void br_provenance_free(struct br_provenance *pv);
void br_provenance_locate(const struct br_provenance *pv, struct br_error *err);
enum br_status br_case_read(const char *dir, struct br_params *p, struct br_provenance *pv,
                            struct br_error *err);
enum br_status br_case_write(const char *dir, const struct br_params *p, struct br_error *err);

enum br_objective { BR_OBJECTIVE_DECAY, BR_OBJECTIVE_DOMAIN, BR_OBJECTIVE_POWER,
                    BR_OBJECTIVE_MASS };
enum br_optimizer { BR_OPTIMIZER_SIMPLEX, BR_OPTIMIZER_GRADIENT };
struct br_design_var {
    char name[32];
    double lo, hi;
    int log;
};
struct br_design_problem {
    int nvar;
    struct br_design_var var[8];
    enum br_objective objective;
    int require_stable;
    double power_budget_w;
    double bounce_fraction_max;
    double domain_rmax, domain_dr, domain_tol;
    enum br_optimizer method;
    int starts, max_iter;
    double tol;
    unsigned long seed;
    unsigned mode_kinds;
};
struct br_design_eval {
    double x[8];
    enum br_status status;
    int feasible;
    double objective;
    double power_w, mass_kg, bounce_fraction, domain_radius;
    double decay;
    double growth;
    enum br_verdict verdict;
};
enum br_status br_design_evaluate(const struct br_params *base,
                                  const struct br_design_problem *pb, const double *x,
                                  struct br_design_eval *out, struct br_error *err);
enum br_status br_design_params(const struct br_params *base, const struct br_design_problem *pb,
                                const double *x, struct br_params *p, struct br_error *err);
struct br_decay_run {
    enum br_status status;
    double t_end;
    double first_peak, last_peak;
    double rate;
};
double br_design_decay_run_time(double decay);
enum br_status br_design_decay_run(const struct br_params *base,
                                   const struct br_design_problem *pb, const double *x,
                                   double final_time, struct br_decay_run *out,
                                   const struct br_hooks *hooks, struct br_error *err);
enum br_status br_design_landscape(const struct br_params *base,
                                   const struct br_design_problem *pb, const double *x, int ix,
                                   int iy, int nx, int ny, struct br_design_eval *out,
                                   struct br_error *err);
struct br_optimize_hooks {
    struct br_hooks hooks;
    void *ctx;
    void (*evaluated)(void *ctx, int start, int iter, const struct br_design_eval *e);
};
struct br_optimize_result {
    struct br_design_eval start;
    struct br_design_eval best;
    int found;
    int starts;
    struct br_design_eval start_best[64];
    int start_iterations[64];
    long evaluations;
};
enum br_status br_optimize(const struct br_params *base, const struct br_design_problem *pb,
                           const struct br_optimize_hooks *hooks,
                           struct br_optimize_result *out, struct br_error *err);

enum br_spinup { BR_SPINUP_NONE, BR_SPINUP_CONSTANT, BR_SPINUP_RAMP, BR_SPINUP_TABLE };
struct br_spinup_options {
    double target_spin_deg_s;
    int profile;
    const double *durations;
    int ndurations;
    double settle;
    double sample_dt;
    const double *floquet_spins;
    int nfloquet;
    struct br_hooks hooks;
};
struct br_spinup_run {
    double duration;
    double torque;
    enum br_status status;
    const char *criterion;
    double t_end;
    double final_spin_deg_s;
    double lateral_peak, tilt_peak_deg;
    double lateral_after, tilt_after_deg;
    double lateral_ref, tilt_ref_deg;
    double lateral_spun, tilt_spun_deg;
    double mode_after[8];
    double mode_spun[8];
    double mode_spun_min[8];
};
struct br_spinup_floquet {
    double spin_deg_s;
    enum br_status status;
    enum br_verdict verdict;
    double max_growth;
};
struct br_spinup_result {
    double inertia_z;
    int nmodes;
    double mode_whirl[8], mode_freq[8];
    int nruns, nfloquet;
    struct br_spinup_run *runs;
    struct br_spinup_floquet *floquet;
    long nseries;
    double (*series)[5];
};
enum br_status br_spinup_study(const struct br_params *base, const struct br_spinup_options *opt,
                               struct br_spinup_result *out, struct br_error *err);
void br_spinup_result_free(struct br_spinup_result *r);

const char *br_sample_column_name(int index);
struct br_sim_record;
enum br_status br_sim_record_create(long rows, struct br_sim_record **out,
                                    struct br_error *err);
void br_sim_record_free(struct br_sim_record *r);
int br_sim_record_sample(void *ctx, const struct br_model *m, const struct br_sample *s);
long br_sim_record_rows(const struct br_sim_record *r, const double **columns,
                        const double **states);

void br_params_use_fast_numerics(struct br_params *p);
int br_domain_default_axes(const struct br_model *m, struct br_sweep_axis axes[2]);
void br_domain_rays_default(const struct br_sweep_axis *axes, double *rmax, double *dr,
                            double *tol);
enum br_status br_domain_rays_check(int nrays, double rmax, double dr, double tol,
                                    struct br_error *err);
enum br_status br_domain_rays(const struct br_model *m, int nrays, double rmax, double dr,
                              double tol, double *r, struct br_domain_cache *cache,
                              const struct br_domain_hooks *hooks, struct br_error *err);
int br_sweep_stable_ranges(const struct br_sweep_point *pts, int n, int floquet,
                           double (*ranges)[2], int max);
const struct br_integrator_type *br_integrator_of(enum br_integrator_kind kind);
enum br_status br_stability_floquet_with(const struct br_model *m, const struct br_state *at,
                                         double period, const struct br_integrator_type *type,
                                         struct br_stability *out, struct br_error *err);
void br_stability_frequencies(const struct br_stability *st, double *pendulum_low,
                              double *pendulum_high, double *hopping);
int br_boundary_symmetric(const struct br_params *p);
void br_boundary_mirror(const double *x, const double *y, int n, double *x4, double *y4,
                        int *quadrant);
double br_log_slope(const double *t, const double *y, long n);
double br_series_decay_time(const double *t, const double *z, long n, double z0, double t_from);
struct br_envelope {
    double x_max, y_max, z_min, z_max, tilt_max;
};
void br_series_envelope(const double *x, const double *y, const double *z, const double *tilt,
                        long n, struct br_envelope *out);
enum br_status br_spin_threshold(const struct br_params *p, double lo, double hi, int halvings,
                                 const struct br_hooks *hooks, double *spin,
                                 struct br_error *err);
enum br_status br_verdict_edge(const struct br_params *p, const char *name, double lo,
                               double hi, int halvings, const struct br_hooks *hooks,
                               double *edge, struct br_error *err);
enum br_status br_basin_edge_x(const struct br_model *m, const struct br_initial *start,
                               double step, int halvings, const struct br_hooks *hooks,
                               double *edge, struct br_error *err);
enum br_memo_quantity {
    BR_MEMO_POWER, BR_MEMO_VEHICLE_MASS, BR_MEMO_REFLECTOR_MASS, BR_MEMO_AREA, BR_MEMO_CM_Z,
    BR_MEMO_HINGE_K, BR_MEMO_HINGE_C, BR_MEMO_ZEROS, BR_MEMO_PENDULUM_1, BR_MEMO_PENDULUM_2,
    BR_MEMO_HOP, BR_MEMO_HOP_ESTIMATE, BR_MEMO_SPAN1_LO, BR_MEMO_SPAN1_HI, BR_MEMO_SPAN2_LO,
    BR_MEMO_SPAN2_HI, BR_MEMO_COUNT
};
struct br_memo_number {
    const char *quantity;
    double value;
    const char *text;
    double half_digit;
};
const struct br_memo_number *br_memo_number(enum br_memo_quantity q);
struct br_memo_values {
    double value[16];
    double exact_area;
    double hop_linearized;
};
enum br_status br_memo_values(struct br_memo_values *out, struct br_error *err);
int br_memo_agrees(enum br_memo_quantity q, double ours, double tol);

double br_model_acceleration(const struct br_model *m);
int br_param_is_initial_state(const char *name);
enum br_status br_params_get_value(const struct br_params *p, const char *name, double *value,
                                   struct br_error *err);

struct br_basin_rays {
    const char *plane[2];
    double reach[2];
    int rays;
    double step, tol;
};
enum br_status br_basin_rays_check(const struct br_basin_rays *rays, struct br_error *err);
struct br_atlas_axis {
    const char *name;
    int count;
    const double *values;
};
struct br_atlas_design {
    double value[3];
    int done;
    enum br_status status;
    char reason[200];
    double power;
    enum br_verdict verdict;
    int floquet;
    double growth;
    double decay;
    double freq[3];
    double basin_min;
    double basin_mean;
    int rays_open;
    long runs;
};
struct br_atlas_hooks {
    struct br_hooks hooks;
    void *ctx;
    enum br_status (*finished)(void *ctx, int64_t index, const struct br_atlas_design *d,
                               const double *radius, struct br_error *err);
    int rank, ranks;
};
enum br_status br_atlas_check(const struct br_params *base, const struct br_atlas_axis *axes,
                              int naxes, const struct br_basin_rays *rays, int64_t *count,
                              struct br_error *err);
enum br_status br_atlas_run(const struct br_params *base, const struct br_atlas_axis *axes,
                            int naxes, const struct br_basin_rays *rays,
                            struct br_atlas_design *out, double *radius,
                            const struct br_atlas_hooks *hooks, struct br_error *err);
struct br_atlas_horizon_sample {
    int64_t index;
    double basin_min[2];
    int changed;
};
enum br_status br_atlas_horizon(const struct br_params *base, const struct br_atlas_axis *axes,
                                int naxes, const struct br_basin_rays *rays,
                                const struct br_atlas_design *d, const double *radius,
                                int64_t count, int n, uint64_t seed,
                                struct br_atlas_horizon_sample *out, int *drawn,
                                double *radius_2t, const struct br_hooks *hooks,
                                struct br_error *err);
enum br_status br_atlas_reason(const struct br_params *base, const struct br_atlas_axis *axes,
                               int naxes, struct br_atlas_design *d);

struct br_adaptive_options {
    int coarse;
    long check;
    long horizon;
    uint64_t seed;
    enum br_status (*merge)(void *ctx, double *buf, size_t n, struct br_error *err);
    void *merge_ctx;
};
enum br_point_source { BR_POINT_FILLED, BR_POINT_RUN, BR_POINT_CHECKED };
struct br_adaptive_sample {
    int kind;
    int64_t index;
    int before, after;
    enum br_status status;
    double t_end;
};
struct br_adaptive_result {
    int64_t points, runs;
    int rounds;
    long checked, differed;
    long horizon, horizon_bounded, horizon_changed;
    long nsamples;
    struct br_adaptive_sample *samples;
};
enum br_status br_domain_adaptive(const struct br_model *m, const struct br_sweep_axis *axes,
                                  const struct br_adaptive_options *opt,
                                  struct br_domain_point *out, unsigned char *source,
                                  struct br_domain_cache *cache,
                                  const struct br_domain_hooks *hooks,
                                  struct br_adaptive_result *res, struct br_error *err);
void br_adaptive_result_free(struct br_adaptive_result *res);

struct br_flight_end {
    double beta;
    double distance;
    double time;
};
struct br_flight_sample {
    double time, proper_time;
    double beta, gamma;
    double distance;
    double thrust;
    double incident, absorbed;
    double offset;
    double tilt;
    double temperature;
    const struct br_state *state;
};
struct br_flight_observer {
    void *ctx;
    int (*sample)(void *ctx, const struct br_model *m, const struct br_flight_sample *s);
    struct br_hooks hooks;
};
struct br_flight_report {
    enum br_status status;
    const char *criterion;
    struct br_flight_sample last;
    double peak_temperature;
    double peak_time, peak_distance;
    double offset_max, tilt_max;
    long steps, samples;
    int laser_went_off;
    struct br_flight_sample at_off;
};
enum br_status br_accelerate(const struct br_model *m, const struct br_state *start,
                             const struct br_flight_end *end, double output_dt,
                             const struct br_flight_observer *obs,
                             struct br_flight_report *report, struct br_error *err);

enum br_mission_beam { BR_MISSION_CAPTURE, BR_MISSION_CONSTANT, BR_MISSION_GAUSSIAN };
enum br_mission_limit { BR_MISSION_NONE, BR_MISSION_TIME, BR_MISSION_DISTANCE,
                        BR_MISSION_BETA };
struct br_mission_params {
    double sail_mass;
    double payload_mass;
    double sail_size;
    int sail_disc;
    double reflectance;
    double absorptance;
    double power;
    double wavelength;
    double array_size;
    double alpha;
    enum br_mission_beam beam;
    double waist;
    double m2;
    enum br_mission_limit laser_off;
    double laser_off_at;
    enum br_mission_limit end;
    double end_at;
    double settled;
    double max_distance;
    int classical;
    double tolerance;
    double ramp_time;
    int ramp_smooth;
};
void br_mission_defaults(struct br_mission_params *p);
double br_mission_sail_area(const struct br_mission_params *p);
struct br_mission_point {
    double t;
    double x;
    double tau;
    double beta;
    double gamma;
};
enum br_mission_ending {
    BR_MISSION_ENDED_AT_LIMIT, BR_MISSION_ENDED_SETTLED, BR_MISSION_ENDED_SHORT,
    BR_MISSION_ENDED_FAR
};
struct br_mission_result {
    double mass;
    double a0;
    double l0;
    int reached_l0;
    struct br_mission_point at_l0;
    int laser_went_off;
    struct br_mission_point at_off;
    struct br_mission_point end;
    double beta_final;
    enum br_mission_ending ending;
    long steps;
};
struct br_mission_row {
    struct br_mission_point at;
    double thrust;
    double power_on_sail;
};
typedef int (*br_mission_row_fn)(void *ctx, const struct br_mission_row *row);
enum br_status br_mission_run(const struct br_mission_params *p, br_mission_row_fn row, void *ctx,
                              struct br_mission_result *out, struct br_error *err);
struct br_mission_sweep_point {
    double sail_size;
    double areal_density;
    double power;
    double payload_mass;
    int optimal_size;
};
enum br_status br_mission_sweep_params(const struct br_mission_params *base,
                                       const struct br_mission_sweep_point *point,
                                       struct br_mission_params *out, struct br_error *err);
enum br_status br_mission_sweep(const struct br_mission_params *base,
                                const struct br_mission_sweep_point *points, size_t n,
                                struct br_mission_result *out, struct br_error *err);
"""

# the header's macros used here
BR_STATE_MAX = 21
BR_MAX_ROWS = 1000000
BR_SAMPLE_COLUMNS = 38
BR_BODY_VEHICLE = 6
BR_PARTICIPATION_COUNT = 5
BR_MAX_SEEDS = 100000
BR_ATLAS_MAX_AXES = 3
BR_BASIN_MAX_RAYS = 360

# the structs and the sizes, offsets compared against C by the tests
STRUCTS = ["br_error", "br_hooks", "br_initial", "br_params", "br_param_info", "br_mass_props",
           "br_state", "br_sample", "br_sim_observer", "br_sim_report", "br_mode",
           "br_stability", "br_sweep_axis", "br_sweep_point", "br_domain_point",
           "br_domain_hooks", "br_design_var", "br_design_problem", "br_design_eval",
           "br_decay_run", "br_optimize_hooks", "br_optimize_result", "br_spinup_options",
           "br_spinup_run", "br_spinup_floquet", "br_spinup_result", "br_envelope",
           "br_memo_number", "br_memo_values", "br_forces", "br_seed_run", "br_basin_rays",
           "br_atlas_axis", "br_atlas_design", "br_atlas_hooks", "br_atlas_horizon_sample",
           "br_adaptive_options", "br_adaptive_sample", "br_adaptive_result", "br_flight_end",
           "br_flight_sample", "br_flight_observer", "br_flight_report", "br_mission_params",
           "br_mission_point", "br_mission_result", "br_mission_row", "br_mission_sweep_point"]

ffi = cffi.FFI()
ffi.cdef(CDEF)


def _candidates():
    """Where the shared library may be, in the order tried."""
    env = os.environ.get("BEAMRIDER_LIB")
    if env:
        yield env
        return
    try:
        from . import _paths  # written by the build (build/python) or the install
        yield _paths.LIBRARY
    except ImportError:
        pass
    here = os.path.dirname(os.path.abspath(__file__))
    # the library a wheel (pip install) put beside the package
    bundled = os.path.join(here, "libbeamrider.so")
    if os.path.isfile(bundled):
        yield bundled
    # the source tree's package beside a build directory
    yield os.path.join(here, "..", "..", "build", "libbeamrider.so")
    yield "libbeamrider.so.0"  # the system's search path (ldconfig, LD_LIBRARY_PATH)


def _open():
    tried = []
    for path in _candidates():
        try:
            return ffi.dlopen(path), path
        except OSError as e:
            tried.append(f"{path}: {e}")
    raise ImportError("beamrider: cannot open the shared library libbeamrider.so; set "
                      "BEAMRIDER_LIB to its path (tried " + "; ".join(tried) + ")")


lib, LIBRARY_PATH = _open()

# the struct layout these declarations mirror (beamrider.h's BR_ABI_VERSION)
ABI_VERSION = 16
if lib.br_abi_version() != ABI_VERSION:
    raise ImportError(f"beamrider: {LIBRARY_PATH} has struct layout {lib.br_abi_version()}, this "
                      f"package mirrors layout {ABI_VERSION}: use the package built with it")
