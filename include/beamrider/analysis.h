/* beamrider: trim, linearisation, Floquet, sweeps, maps, searches, the optimiser, spin-up, the studies' numbers and the 1-D mission (include <beamrider.h> for all of it) */
#ifndef BEAMRIDER_ANALYSIS_H
#define BEAMRIDER_ANALYSIS_H

#include "beamrider/integrate.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Monte Carlo over jitter seeds ----------------------------------------------------------- */

/* One run of a Monte Carlo over the jitter's seed: its outcome and its motion (br_sim_report) */
struct br_seed_run {
    int seed;
    enum br_status status;
    const char *criterion; /* NULL: it reached the final time */
    double t_end;
    double offset_rms, offset_max;
    double tilt_rms_deg, tilt_max_deg;
};

/* Run `p` with jitter_seed = first, first + 1, ... (n runs, 1 to BR_MAX_SEEDS) from its initial
 * state to its final time, in parallel (OpenMP, br_set_threads), each with its own model; no
 * rows are kept. The jitter must be seeded (jitter=ou with a positive RMS): BR_ERR_INPUT naming
 * "jitter" otherwise. Progress in "runs"; a raised cancel ends it as BR_INTERRUPTED with the
 * runs not started marked so. Results do not depend on the number of threads. */
#define BR_MAX_SEEDS 100000
enum br_status br_seeds_run(const struct br_params *p, int first, int n, struct br_seed_run *out,
                            const struct br_hooks *hooks, struct br_error *err);




/* ---- linear stability ----------------------------------------------------------------------- */

/* The Jacobian's coordinates: the memo's raw state vector (17 components: position, the
 * quaternion's four, velocity, rate, and both hinge angles and rates even when locked, whose
 * rows are zero; 19 with a free slider) - the quaternion adds one spurious zero eigenvalue and
 * each locked hinge coordinate another; or the tangent form (the attitude as a rotation vector
 * about the reference attitude, free joints only: 12 rigid, 16 with the hinge, 18 with the
 * slider too), which has no spurious zeros. */
enum br_jacobian_form { BR_JACOBIAN_RAW, BR_JACOBIAN_TANGENT };

/* Number of coordinates of a form for this model. */
int br_model_jacobian_size(const struct br_model *m, enum br_jacobian_form form);

/* A = d(xdot)/dx at `at` by central differences, row-major n x n (n from the size above). */
enum br_status br_model_jacobian(const struct br_model *m, const struct br_state *at,
                                 enum br_jacobian_form form, double *A, struct br_error *err);

enum br_mode_kind {
    BR_MODE_FREE_ROTATION,  /* rotation about z_A: a structural double zero */
    BR_MODE_QUATERNION_NORM,/* the raw form's spurious zero */
    BR_MODE_LOCKED_JOINT,   /* the raw form's zero for a locked hinge coordinate or rate */
    BR_MODE_HOPPING,        /* vertical */
    BR_MODE_PENDULUM,       /* pendulum-yo-yo: lateral translation with tilt */
    BR_MODE_HINGE,
    BR_MODE_SLIDER,
    BR_MODE_OTHER,
    BR_MODE_DRIFT,          /* along a collimated beam's axis, where nothing restores the
                             * vehicle: a structural double zero */
    /* a vehicle without a mast (mast=none) has no pendulum: its modes across the beam are */
    BR_MODE_LATERAL,        /* mostly translation across the beam */
    BR_MODE_TILT            /* mostly tilt of the reflector axis */
};
#define BR_MODE_KIND_COUNT (BR_MODE_TILT + 1)
const char *br_mode_kind_name(enum br_mode_kind k);

enum br_verdict {
    BR_UNSTABLE,          /* some mode grows */
    BR_NEUTRALLY_STABLE,  /* every mode bounded, none decays */
    BR_DAMPED,            /* none grows and some decay */
    BR_NO_VERDICT         /* the state is not an equilibrium: its eigenvalues decide nothing */
};
const char *br_verdict_name(enum br_verdict v);
/* 1 for the verdicts of a motion that stays bounded (neutrally stable, damped), 0 otherwise */
int br_verdict_stable(enum br_verdict v);

/* The largest imbalance br_stability_eigen takes for an equilibrium: every acceleration at the
 * state within this fraction of the acceleration scale (gravity, or a0 in free flight), every
 * velocity within it of the speed sqrt(g L) (L the reflector's radius) */
#define BR_EQUILIBRIUM_TOLERANCE 1e-6

struct br_mode {
    double re, im;        /* eigenvalue (1/s), or for Floquet the multiplier */
    double freq;          /* |Im| rad/s (eigenvalues) */
    double damping_ratio; /* -Re / |lambda| */
    enum br_mode_kind kind;
};

struct br_stability {
    int n;
    enum br_jacobian_form form;
    struct br_mode mode[BR_STATE_MAX]; /* sorted by kind, then frequency */
    enum br_verdict verdict;
    double tolerance;      /* |Re| (or ||mu| - 1|) below this counts as zero */
    double zero_tolerance; /* the same for structural zeros (free rotation, quaternion norm) */
    double max_growth;     /* largest Re of a non-structural mode (Floquet: log|mu| / period) */
    double period;         /* Floquet: the time the monodromy spans, s; 0 for eigenvalues */
    /* eigenvalues: how far the state is from an equilibrium (a steady spin about z_A counts
     * as one) - its largest acceleration or velocity in the scales of BR_EQUILIBRIUM_TOLERANCE,
     * and what that is ("angular acceleration 5.2 rad/s^2 about x_A"); above the tolerance the
     * verdict is BR_NO_VERDICT */
    double imbalance;
    char imbalance_what[96];
    /* the share of the reflected power that strikes the reflector again at the state (0 to 1;
     * br_model_bounce_measure): a single-bounce model (bounces = 1) lets it escape */
    double strikes_again;
};

/* Eigenvalues of the Jacobian at `at`, labelled, with the verdict. `A` may be NULL; if not it
 * receives the Jacobian (n x n). At a state that is not an equilibrium (forces that do not
 * balance, a velocity) the verdict is BR_NO_VERDICT and `imbalance` says how far off it is.
 * Note: with spin the state is a steady spin, not an equilibrium, and these eigenvalues
 * depend on the coordinates (the memo used them); br_stability_floquet is the valid test
 * then. */
enum br_status br_stability_eigen(const struct br_model *m, const struct br_state *at,
                                  enum br_jacobian_form form, double *A,
                                  struct br_stability *out, struct br_error *err);

/* The tangent form's eigenvalues (as br_stability_eigen) with their mode shapes: eigenvector k
 * (of out->mode[k], in the same order) in re[k * n + i] + i im[k * n + i] over the n = out->n
 * tangent coordinates (br_model_coordinate_name), scaled to unit length with its largest
 * displacement component (a position in reflector radii, an angle in rad) real and positive:
 * the phases are those of the coordinates relative to it. re and im hold n * n doubles. */
enum br_status br_stability_shapes(const struct br_model *m, const struct br_state *at,
                                   struct br_stability *out, double *re, double *im,
                                   struct br_error *err);
/* The tangent form's coordinate i (0 .. size - 1): its name ("x", "theta_y", "vx", "wz",
 * "hinge1", "slider_rate") and unit ("m", "rad", "m/s", "rad/s"); NULL past the end. */
const char *br_model_coordinate_name(const struct br_model *m, int i);
const char *br_model_coordinate_unit(const struct br_model *m, int i);
/* A mode shape's participation, shares of its displacement (positions in reflector radii,
 * angles in rad; its rates for a mode that has none) adding up to 1: share[0] translation
 * across the beam, [1] along it, [2] tilt (rotation about x_A, y_A), [3] spin (about z_A),
 * [4] the joints. */
#define BR_PARTICIPATION_COUNT 5
void br_mode_participation(const struct br_model *m, const double *re, const double *im,
                           double share[BR_PARTICIPATION_COUNT]);
/* A mode shape in words: the coordinates that move (displacements of at least a tenth of the
 * largest) with their amplitude relative to it and their phase in degrees, and the shares of
 * translation and tilt: "x 1 at 0 deg, theta_y 0.52 at 180 deg; translation 79%, tilt 21%". */
void br_mode_describe(const struct br_model *m, const double *re, const double *im, char *buf,
                      size_t size);

/* Floquet multipliers of the monodromy matrix over `period` s (two spin periods when spinning),
 * from central differences of the nonlinear flow in tangent coordinates along the reference
 * motion from `at`; |mu| > 1 + tolerance is unstable. The flows are integrated by RK4, or by
 * the parameters' integrator_type when they name one (so every Floquet test of a sweep, a
 * search or a spin-up study takes it). */
enum br_status br_stability_floquet(const struct br_model *m, const struct br_state *at,
                                    double period, struct br_stability *out,
                                    struct br_error *err);

/* How much the verdict at p's linearisation state (Floquet's with spin) rests on a faceted
 * reflector's facets: the linearisation as run, with every facet split in four once more than
 * the run split it, and on the smooth surface through the facets' vertices (mesh_normals=
 * smooth: Phong's, the surface the facets approximate where they approximate one). The centroid rule on
 * the pieces is second order, so the run's growth rate is within about 4/3 of its change on the
 * finer split (quadrature_error); what decides the verdict: "the quadrature" when the growth
 * rate lies within that error of the verdict's tolerance (or the state balances at one and not
 * the other), "the faceting" when the smooth normals give another verdict, "the design"
 * otherwise. Nothing for another shape (applies 0). */
struct br_resolution {
    int applies;
    int level;                  /* the most times the run split a facet in four */
    enum br_verdict verdict[3]; /* as run, one split finer, smooth normals */
    double growth[3];           /* their largest growth rates, 1/s (Floquet: log|mu| / T) */
    double imbalance[3];        /* how far each state is from an equilibrium (br_stability) */
    double tolerance;           /* the run's verdict tolerance on a growth rate, 1/s */
    double quadrature_error;    /* 4/3 |growth[1] - growth[0]|, 1/s */
    const char *decided;
};
enum br_status br_stability_resolution(const struct br_params *p, struct br_resolution *out,
                                       struct br_error *err);

/* The time a Floquet test spans for a spin rate (rad/s): two turns, or `fallback` at no spin. */
double br_floquet_period(double spin, double fallback);

/* ---- parameter sweeps -------------------------------------------------------------------------- */

/* One swept parameter of the table: values from, from + step, ... up to `to`. */
struct br_sweep_axis {
    const char *name;
    double from, to, step;
};

/* Number of values along an axis (at least 1; at most 1e9, more is refused by br_grid_count). */
int br_sweep_axis_count(const struct br_sweep_axis *axis);

/* The most memory a grid's array of points may take (sweeps and maps), bytes. */
#define BR_MAX_GRID_BYTES ((int64_t)1 << 30)

/* The number of points of a grid over `axes` (the product of their counts, 64-bit). Refused
 * (BR_ERR_INPUT, naming the axes) when an axis is not finite or an array of `point_bytes` per
 * point would take more than BR_MAX_GRID_BYTES. */
enum br_status br_grid_count(const struct br_sweep_axis *axes, int naxes, size_t point_bytes,
                             int64_t *count, struct br_error *err);

struct br_sweep_point {
    double value[2];          /* the parameter values (second unused for a 1-D sweep) */
    enum br_status status;    /* BR_OK, or why this point has no result (cannot levitate, ...) */
    char reason[200];         /* without a result: the error's message (empty with BR_OK) */
    double power;             /* levitation power at this point, W */
    struct br_stability eig;  /* eigenvalues of the chosen form */
    int has_floquet;
    struct br_stability floquet; /* when the spin is not zero */
};

/* Re-trims and linearises at every point (in parallel with OpenMP; each point on its own, so
 * results do not depend on the thread count). `out` holds count(axis 0) x count(axis 1) points,
 * the first axis varying fastest; progress in "points". Refused before any point runs
 * (BR_ERR_INPUT naming the axis): an axis whose parameter does nothing in the base's runs
 * (br_param_no_effect), and an axis with values the parameter cannot take (the first such
 * value and why). */
enum br_status br_sweep_run(const struct br_params *base, const struct br_sweep_axis *axes,
                            int naxes, enum br_jacobian_form form, struct br_sweep_point *out,
                            const struct br_hooks *hooks, struct br_error *err);

/* The most threads sweeps and searches use. */
#define BR_MAX_THREADS 1024

/* Threads for sweeps and maps (OpenMP); 0 or less keeps the default (OMP_NUM_THREADS), more than
 * BR_MAX_THREADS is BR_MAX_THREADS (callers refuse such counts: br_threads_check). */
void br_set_threads(int n);
/* BR_ERR_INPUT (field `field`) unless 1 <= n <= BR_MAX_THREADS */
enum br_status br_threads_check(int n, const char *field, struct br_error *err);

/* ---- domain of stability ----------------------------------------------------------------------- */

/* One run from "Reflector Initial State" with the parameters of `names` set to `values`
 * (initial-state parameters such as x0, y0, roll0, vx0): bounded or why not, and when. */
struct br_domain_point {
    double value[3];
    enum br_status status; /* BR_OK: bounded for the whole run; else the criterion that ended it */
    double t_end;
};

/* The bounds every run of the model keeps, as it resolved them from the parameters (where
 * those are 0): the largest distance of the reflector CM from the beam's axis (the
 * reflector's radius; in free flight that beyond the beam's reach), its largest move along
 * the reference axis from its start (half the source distance; none, 1e6 m, in a collimated
 * beam's levitation; in free flight a quarter of a0 T^2) and the largest tilt from that axis
 * (deg). Any pointer may be NULL. */
void br_model_bounds(const struct br_model *m, double *radius, double *height, double *tilt_deg);

/* Results already known (from a checkpoint) and where new ones go as they finish. */
struct br_domain_cache;
/* a cache for points of 1 to 3 axes into *out (NULL when it fails: BR_ERR_INPUT, BR_ERR_NOMEM) */
enum br_status br_domain_cache_create(int naxes, struct br_domain_cache **out,
                                      struct br_error *err);
void br_domain_cache_free(struct br_domain_cache *c);
/* add a known result; returns 0, or -1 without memory */
int br_domain_cache_put(struct br_domain_cache *c, const struct br_domain_point *pt);

struct br_domain_hooks {
    /* progress: maps and rays in "points" or "rays" of this rank's share; the boundary search,
     * whose total is not known in advance, in "runs, N rows finished" */
    struct br_hooks hooks;
    void *ctx;
    /* a new result (not from the cache); called from one thread at a time. A status other than
     * BR_OK (with `err` filled) stops the search with that status. */
    enum br_status (*finished)(void *ctx, const struct br_domain_point *pt, struct br_error *err);
    int rank, ranks; /* this process's share of the points: index % ranks == rank */
};

/* Run one point (cached results are reused). */
enum br_status br_domain_run(const struct br_model *m, const char *const *names, int naxes,
                             struct br_domain_point *pt, struct br_domain_cache *cache,
                             struct br_error *err);

/* The most steps a boundary search's row may take (bound_radius / the x increment) and the
 * most rays a map may have. */
#define BR_MAX_ROW_STEPS 1000000
#define BR_MAX_RAYS 100000

/* Checks the boundary search's inputs: positive increments, at most BR_MAX_ROW_STEPS steps
 * across bound_radius and at most `max` rows up to it. */
enum br_status br_boundary_check(const struct br_model *m, int max, struct br_error *err);

/* The memo's boundary search (its execution mode 2) over x0, y0 from "Inputs for stability
 * analysis". Writes up to `max` boundary points (x*, y*) into `bx`, `by`; *n gets the count.
 * With several threads, runs the serial search would need next are made ahead of time on
 * guesses of their outcome; the points are those of the serial search. */
enum br_status br_boundary_search(const struct br_model *m, struct br_domain_cache *cache,
                                  const struct br_domain_hooks *hooks, double *bx, double *by,
                                  int max, int *n, struct br_error *err);

/* A complete map: every point of a grid of one to three initial-state parameters, in parallel
 * (OpenMP threads; MPI ranks through hooks->rank/ranks, each rank fills its share). `out` holds
 * the product of the counts, the first axis varying fastest. */
enum br_status br_domain_map(const struct br_model *m, const struct br_sweep_axis *axes,
                             int naxes, struct br_domain_point *out, struct br_domain_cache *cache,
                             const struct br_domain_hooks *hooks, struct br_error *err);

/* Checks a map's axes: initial-state parameters only, ranges and steps that make sense. */
enum br_status br_domain_check_axes(const struct br_sweep_axis *axes, int naxes,
                                    struct br_error *err);

/* The boundary along `nrays` rays from the origin of the (x0, y0) plane, each bracketed at steps
 * of `dr` out to `rmax` and bisected to `tol`: radii into r[] (NAN where no crossing). At most
 * BR_MAX_RAYS rays and BR_MAX_ROW_STEPS steps; `tol` at least BR_RAY_TOL_MIN * rmax. */
#define BR_RAY_TOL_MIN 1e-12
enum br_status br_domain_rays_check(int nrays, double rmax, double dr, double tol,
                                    struct br_error *err);
enum br_status br_domain_rays(const struct br_model *m, int nrays, double rmax, double dr,
                              double tol, double *r, struct br_domain_cache *cache,
                              const struct br_domain_hooks *hooks, struct br_error *err);

/* ---- design optimisation ------------------------------------------------------------------ */

/* What a design is judged by: the slowest decay rate of the modes that should decay (-max Re
 * lambda over every mode but the structural zeros, and the hopping mode unless the slider is
 * free; or over the kinds of mode_kinds; 1/s, larger is better), the domain's radius along +X (the boundary along one ray, m,
 * larger), the levitation power (W, smaller), the vehicle's mass (kg, smaller). */
enum br_objective { BR_OBJECTIVE_DECAY, BR_OBJECTIVE_DOMAIN, BR_OBJECTIVE_POWER, BR_OBJECTIVE_MASS };
const char *br_objective_name(enum br_objective o); /* "decay", "domain", "power", "mass" */
const char *br_objective_unit(enum br_objective o);
/* GSL's Nelder-Mead simplex, or BFGS on finite-difference gradients (smooth objectives) */
enum br_optimizer { BR_OPTIMIZER_SIMPLEX, BR_OPTIMIZER_GRADIENT };

#define BR_DESIGN_MAX 8
#define BR_STARTS_MAX 64

/* A design parameter of the table (numeric), its bounds, and whether it is searched in its
 * logarithm (positive bounds; for a value that spans decades, such as a spring's frequency). */
struct br_design_var {
    char name[32];
    double lo, hi;
    int log;
};

struct br_design_problem {
    int nvar;
    struct br_design_var var[BR_DESIGN_MAX];
    enum br_objective objective;
    /* constraints (0 or less: none): stable (the verdict not unstable), the levitation power
     * within a budget, the single-bounce share of the reflected power below a limit */
    int require_stable;
    double power_budget_w;
    double bounce_fraction_max;
    /* the domain objective: the ray along +X bracketed at steps of dr out to rmax, bisected to
     * tol (m) */
    double domain_rmax, domain_dr, domain_tol;
    /* the search: method, starts (the first from the base's own values, clamped into the
     * bounds; the others drawn uniformly with `seed`), iterations per start and the size of the
     * simplex (or the gradient's norm) at which a start has converged */
    enum br_optimizer method;
    int starts, max_iter;
    double tol;
    unsigned long seed;
    /* the decay objective's modes: a set of (1 << enum br_mode_kind); 0 the modes that should
     * decay (above) */
    unsigned mode_kinds;
};

/* One design judged. status: BR_OK, or the physical outcome that keeps it from being judged
 * (cannot levitate, ...); feasible: it meets the constraints. */
struct br_design_eval {
    double x[BR_DESIGN_MAX];
    enum br_status status;
    int feasible;
    double objective;       /* in the objective's unit; NAN when not judged */
    double power_w, mass_kg, bounce_fraction, domain_radius;
    double decay;           /* the slowest decay rate, 1/s */
    double growth;          /* the largest growth rate of a mode (Floquet's when spinning), 1/s */
    enum br_verdict verdict;
};

/* The case of a design: the base with the design parameters set to x. */
enum br_status br_design_params(const struct br_params *base, const struct br_design_problem *pb,
                                const double *x, struct br_params *p, struct br_error *err);

/* Judge one design: the base with the design parameters set to x. An error only for inputs no
 * design could have (an unknown or text parameter, ...). */
enum br_status br_design_evaluate(const struct br_params *base, const struct br_design_problem *pb,
                                  const double *x, struct br_design_eval *out,
                                  struct br_error *err);

struct br_optimize_hooks {
    struct br_hooks hooks; /* progress in "starts" */
    void *ctx;
    /* every design judged, with its start and iteration */
    void (*evaluated)(void *ctx, int start, int iter, const struct br_design_eval *e);
};

struct br_optimize_result {
    struct br_design_eval start;  /* the base's own design (clamped into the bounds) */
    struct br_design_eval best;   /* the best feasible design found */
    int found;                    /* 0: no start reached a feasible design */
    int starts;
    struct br_design_eval start_best[BR_STARTS_MAX]; /* each start's optimum */
    int start_iterations[BR_STARTS_MAX];
    long evaluations;
};

/* Maximise (decay, domain) or minimise (power, mass) the objective over the design parameters
 * within their bounds (mapped onto an unbounded search by x = lo + (hi - lo)(1 + sin y)/2, or
 * its logarithm the same way),
 * from several starts; an infeasible design scores below every feasible one. BR_INTERRUPTED
 * when cancelled, with the best so far in `out`. */
enum br_status br_optimize(const struct br_params *base, const struct br_design_problem *pb,
                           const struct br_optimize_hooks *hooks, struct br_optimize_result *out,
                           struct br_error *err);

/* A design checked by a time run from the case's "Reflector Initial State": the vehicle CM's
 * lateral distance from the start of the beam's axis, its largest value in each of 20 windows
 * of the run, and the decay rate of those peaks fitted (least squares on their logarithm) over
 * the run's second half, where the slowest mode is left. */
struct br_decay_run {
    enum br_status status;   /* the run's: BR_OK, or the physical outcome that ended it */
    double t_end;
    double first_peak, last_peak; /* m */
    double rate;             /* fitted decay rate of the peaks, 1/s (NAN if the run ended early) */
};
/* How long a time run must be to show a decay rate (1/s): three e-folding times, within 100 to
 * 20000 s; 1000 s when the rate is not a positive number. */
double br_design_decay_run_time(double decay);
enum br_status br_design_decay_run(const struct br_params *base, const struct br_design_problem *pb,
                                   const double *x, double final_time, struct br_decay_run *out,
                                   const struct br_hooks *hooks, struct br_error *err);

/* The objective over a grid of two design parameters (ix, iy; nx x ny points from lo to hi,
 * evenly or evenly in the logarithm, ix fastest), the others at x: a landscape (in parallel with
 * OpenMP). */
enum br_status br_design_landscape(const struct br_params *base, const struct br_design_problem *pb,
                                   const double *x, int ix, int iy, int nx, int ny,
                                   struct br_design_eval *out, struct br_error *err);

/* One design the search judged, with its start and iteration. */
struct br_optimize_step {
    int start, iter;
    struct br_design_eval e;
};

/* What an optimisation writes: its history, the optimum against the base's design (their
 * eigenvalues and time runs, each may be NULL) and a landscape over design parameters ix, iy
 * (NULL: none). */
struct br_optimize_report {
    const struct br_design_problem *problem;
    const struct br_optimize_result *result;
    const struct br_optimize_step *history;
    long nhistory;
    const struct br_stability *before, *after;
    const struct br_decay_run *run_before, *run_after;
    double run_time;
    const struct br_design_eval *landscape;
    int ix, iy, nx, ny;
};

/* ---- the studies' decisions, made once for every client ------------------------------------ */

/* 1 when the boundary search's quadrant (x >= 0, y >= 0) mirrors into the other three: the
 * case is unchanged by the reflections x -> -x and y -> -y each (the reflector, the beam and
 * its source on the z axis, no lateral gravity, the mast and hinge axes on the axes, a start
 * at rest apart from the (x, y) offset, a steady beam whose axis is neither moved nor tilted). */
int br_boundary_symmetric(const struct br_params *p);

/* The first quadrant's boundary (x[i], y[i]), i < n, reflected into all four quadrants in order
 * round the origin: 4 n points into x4, y4 - quadrant 1 as given, 2 reversed with x negated,
 * 3 with both negated, 4 reversed with y negated - and into quadrant[] (may be NULL) 1 to 4. */
void br_boundary_mirror(const double *x, const double *y, int n, double *x4, double *y4,
                        int *quadrant);

/* A map (and its rays) run in shares, hooks->rank of hooks->ranks (point or ray k is rank
 * k % ranks's), merges into the whole through one buffer of br_domain_share_size doubles per
 * share: br_domain_share_pack puts a share's results in and -inf for the others',
 * br_domain_share_merge takes the element-wise largest of two buffers (what MPI_MAX does in a
 * reduction over the ranks), and br_domain_share_unpack writes the merged results into the
 * points' status and t_end and the rays' radii (entries no share held are left as they are). */
size_t br_domain_share_size(int64_t count, int nrays);
void br_domain_share_pack(const struct br_domain_point *pts, int64_t count, const double *rays,
                          int nrays, int rank, int ranks, double *buf);
void br_domain_share_merge(double *into, const double *buf, size_t size);
void br_domain_share_unpack(const double *buf, struct br_domain_point *pts, int64_t count,
                            double *rays, int nrays);

/* The numerics for maps of many points (the domain command's --fast): polar Gauss 6 x 24 and
 * the adaptive rk8pd at tolerance 1e-8. */
void br_params_use_fast_numerics(struct br_params *p);

/* A map's default grid: x0 and y0 each over -R to R in steps of R / 10, R the bound_radius the
 * model resolved; fills axes[0], axes[1] and returns 2. */
int br_domain_default_axes(const struct br_model *m, struct br_sweep_axis axes[2]);

/* The stable ranges of a one-axis sweep: runs of consecutive points that have a result whose
 * verdict is not unstable - the Floquet test's where `floquet` is set and the point has one,
 * the eigenvalues' otherwise - as the first and last value of the swept parameter in each.
 * Writes up to `max` of them into `ranges` (may be NULL) and returns how many there are. */
int br_sweep_stable_ranges(const struct br_sweep_point *pts, int n, int floquet,
                           double (*ranges)[2], int max);

/* br_stability_floquet with the flow integrated by `type` (NULL: br_rk4, br_stability_floquet's
 * unless the parameters name a type): a fixed-step type at steps of at most the case's step (and 1/400
 * of the period), an adaptive one with steps of at most max_step to the case's tolerance
 * relative to the perturbations (tolerance x 5e-6, not below 1e-14: the multipliers are
 * differences of flows started that far apart). br_params_integrator(params) gives the case's
 * integrator. */
enum br_status br_stability_floquet_with(const struct br_model *m, const struct br_state *at,
                                         double period, const struct br_integrator_type *type,
                                         struct br_stability *out, struct br_error *err);

/* The distinct oscillation frequencies of a linearisation's eigenvalues (rad/s, the positive
 * imaginary parts; 0 where the kind has none): the lowest and the highest pendulum-yo-yo mode's
 * and the hopping mode's, the columns of the memo's convergence table. */
void br_stability_frequencies(const struct br_stability *st, double *pendulum_low,
                              double *pendulum_high, double *hopping);

/* 1 when the case files hold the parameter `name`: a number under one of the memo's labels of
 * param_inputs, param_sim or param_ic, or a line of a group beyond the memo (the case_group of
 * its table entry). 0 for the others - beamrider's numerics and bounds, which a case directory
 * takes from the defaults and the command line's --set - and for an unknown name. */
int br_case_holds(const char *name);

/* 1 when setting the parameter `name` changes nothing in a run of p, with why in `why` - what
 * it sets and what p uses instead ("the memo grid's elements; this run uses polar Gauss
 * elements (...)"); 0 when it takes effect. Kinds of beam and shape say which parameters they
 * read (the others' do nothing); the quadratures, integrators, jitter, modulation, spin-up,
 * re-emission, mast, locked hinge axes and locked slider likewise. */
int br_param_no_effect(const struct br_params *p, const char *name, char *why, size_t size);

/* The memo's hopping-frequency estimate (br_hop_estimate) for the case p, rad/s into *w; NaN
 * and BR_ERR_UNSUPPORTED with the reason unless the beam is the memo's cos^n point source on
 * the reflector's axis and reflector and beam are circular. */
enum br_status br_params_hop_estimate(const struct br_params *p, double *w, struct br_error *err);

/* The memo's single-bounce condition for a cone z = c0 + c1 r (c1 < 0): its height h = -c1
 * below tan 30 deg b = 0.577 b (b the smaller half-span), when no ray reflected off a flat
 * facet meets the cone again. 1 when it holds, 0 when it is violated, -1 (NaNs) when the shape
 * is not a cone; *height and *limit in m. */
int br_params_cone_single_bounce(const struct br_params *p, double *height, double *limit);

/* The rays of a map over the grid `axes` (the first its x0): out to the farther end of the
 * first axis, bracketed at its step, bisected to a 64th of the step (br_domain_rays' rmax, dr
 * and tol). */
void br_domain_rays_default(const struct br_sweep_axis *axes, double *rmax, double *dr,
                            double *tol);

/* ---- the atlas: stability and the basin over a design space ------------------------------ */

/* 1 for the initial-state parameters a map or a basin's rays may vary (x0, y0, z0, vx0, vy0,
 * vz0, roll0, pitch0, yaw0, wx0, wy0, wz0, spin), 0 for every other name */
int br_param_is_initial_state(const char *name);

/* The slowest decay rate (1/s) of a linearisation's modes that should decay - every mode but
 * the structural zeros (free rotation, the raw form's quaternion norm and locked joints), and
 * hopping only when the model's slider is free (a hinge cannot damp vertical motion) - or of
 * the kinds of `kinds` (a set of 1 << enum br_mode_kind; 0: those that should decay): -max Re
 * lambda over them, negative when one grows; NaN when there is none. The optimiser's decay. */
double br_stability_slowest_decay(const struct br_model *m, const struct br_stability *st,
                                  unsigned kinds);

/* The basin's size along rays in the plane of two initial-state parameters (the case's other
 * initial values kept): ray k at angle 2 pi k / K, its point at radius r the start
 * (r cos a, r sin a reach[1] / reach[0]) - the second parameter counted in units of
 * reach[1] / reach[0] of the first, so that r is in the first's unit. The origin is run first
 * (an unbounded origin has no basin: every radius 0); then each ray is stepped by `step` out to
 * reach[0] to its first start that is not bounded and bisected until the bracket of that
 * crossing is at most 2 tol wide: its radius is the bracket's middle, within tol of the
 * crossing; reach[0] when the whole ray is bounded ("open"). */
#define BR_BASIN_MAX_RAYS 360
struct br_basin_rays {
    const char *plane[2]; /* initial-state parameters, e.g. "x0", "y0" */
    double reach[2];      /* in each one's unit */
    int rays;             /* 1 to BR_BASIN_MAX_RAYS */
    double step, tol;     /* in the first one's unit */
};
/* BR_ERR_INPUT naming the option ("plane", "reach", "rays", "ray-step", "ray-tol") when the
 * rays cannot run: two different initial-state parameters, finite positive reaches, a step of
 * at most BR_MAX_ROW_STEPS out to reach[0], a tolerance of at least BR_RAY_TOL_MIN reach[0] */
enum br_status br_basin_rays_check(const struct br_basin_rays *rays, struct br_error *err);
/* One design's basin: the radius of each ray into radius[] (rays->rays of them), the runs made
 * into *runs (may be NULL). hooks: cancel (BR_INTERRUPTED). */
enum br_status br_basin_rays_run(const struct br_model *m, const struct br_basin_rays *rays,
                                 double *radius, long *runs, const struct br_hooks *hooks,
                                 struct br_error *err);

/* One design parameter of an atlas: a numeric parameter of the table and its values (a range
 * expanded or a list), in the table's unit. */
#define BR_ATLAS_MAX_AXES 3
struct br_atlas_axis {
    const char *name;
    int count;
    const double *values;
};

/* One design of an atlas: the base case with the axes' parameters set, trimmed, linearised
 * (Floquet's test when it spins) and its basin found along the rays - unless it is linearly
 * unstable, whose basin is 0 without a run. */
struct br_atlas_design {
    double value[BR_ATLAS_MAX_AXES];
    int done;                /* 1 once judged (br_atlas_run skips designs done on entry) */
    enum br_status status;   /* BR_OK, or why it has no result (cannot levitate, ...) */
    char reason[200];        /* without a result: the error's message */
    double power;            /* trimmed power, W */
    enum br_verdict verdict; /* the eigenvalues', Floquet's when the design spins */
    int floquet;             /* 1 when the verdict and growth are Floquet's */
    double growth;           /* largest growth rate, 1/s */
    double decay;            /* br_stability_slowest_decay of the eigenvalues, 1/s */
    double freq[3];          /* br_stability_frequencies: pendulum low, high, hopping, rad/s */
    double basin_min;        /* the smallest ray radius (first plane axis's unit); 0: none */
    double basin_mean;       /* their mean */
    int rays_open;           /* rays bounded out to their reach (radius = reach) */
    long runs;               /* runs the basin took */
};

struct br_atlas_hooks {
    struct br_hooks hooks; /* progress in "designs" of this rank's share; cancel */
    void *ctx;
    /* a design judged now (not one done on entry), its rays' radii beside it; from one thread at
     * a time. A status other than BR_OK (err filled) stops the atlas with it. */
    enum br_status (*finished)(void *ctx, int64_t index, const struct br_atlas_design *d,
                               const double *radius, struct br_error *err);
    int rank, ranks; /* this process's share: design index % ranks == rank */
};

/* The number of designs of the axes (the product of their counts) into *count; BR_ERR_INPUT
 * naming the axis before anything runs: one to BR_ATLAS_MAX_AXES axes, each a numeric parameter
 * of the table named once and not on the rays' plane, that does something in the base's runs
 * (br_param_no_effect), with finite values the parameter can take; the rays as
 * br_basin_rays_check; designs and their radii within BR_MAX_GRID_BYTES. */
enum br_status br_atlas_check(const struct br_params *base, const struct br_atlas_axis *axes,
                              int naxes, const struct br_basin_rays *rays, int64_t *count,
                              struct br_error *err);

/* Every design of the grid (the first axis fastest) into out[] and its rays' radii into
 * radius[index * rays->rays ...]: linear analyses first, then the rays of the designs not
 * unstable whose origin is bounded, in parallel (OpenMP; MPI ranks through hooks' rank and
 * ranks, each filling its share). Each design depends on its own values only, so the atlas is
 * the same on any number of threads and ranks. */
enum br_status br_atlas_run(const struct br_params *base, const struct br_atlas_axis *axes,
                            int naxes, const struct br_basin_rays *rays,
                            struct br_atlas_design *out, double *radius,
                            const struct br_atlas_hooks *hooks, struct br_error *err);

/* The horizon's share of an atlas: `n` of its designs with a basin drawn at random (`seed`),
 * each one's rays run again with twice the final time (in parallel; radius_2t: n * rays
 * doubles). A sample changed when a ray's radius moved by more than 2 tol (both within tol of
 * their crossings, so its crossing moved): the horizon decides that design's basin. The
 * samples drawn (at most n, as many as there are such designs) into *drawn and out[]. */
struct br_atlas_horizon_sample {
    int64_t index;       /* the design's */
    double basin_min[2]; /* the smallest ray radius at the final time and at twice it */
    int changed;
};
enum br_status br_atlas_horizon(const struct br_params *base, const struct br_atlas_axis *axes,
                                int naxes, const struct br_basin_rays *rays,
                                const struct br_atlas_design *d, const double *radius,
                                int64_t count, int n, uint64_t seed,
                                struct br_atlas_horizon_sample *out, int *drawn,
                                double *radius_2t, const struct br_hooks *hooks,
                                struct br_error *err);

/* An atlas run in shares merges as a map does (br_domain_share_*): each design's numbers and
 * radii into a buffer of br_atlas_share_size doubles, -inf for other shares' designs; the
 * element-wise largest of the shares' buffers (MPI_MAX) unpacked holds every design. */
size_t br_atlas_share_size(int64_t count, int rays);
void br_atlas_share_pack(const struct br_atlas_design *d, const double *radius, int64_t count,
                         int rays, int rank, int ranks, double *buf);
void br_atlas_share_unpack(const double *buf, struct br_atlas_design *d, double *radius,
                           int64_t count, int rays);
/* The reason of a design without a result that has none (merged from another share, read from
 * a checkpoint): its linear analysis made again, its error's message into d->reason */
enum br_status br_atlas_reason(const struct br_params *base, const struct br_atlas_axis *axes,
                               int naxes, struct br_atlas_design *d);

/* ---- adaptive basin maps ------------------------------------------------------------------ */

/* A map of two initial-state parameters over the grid of br_domain_map that runs only where
 * neighbouring points differ: the points every `coarse` grid steps are run first (and the
 * last of each axis), then every cell of the grid is split in four while the runs on its edges
 * are not all bounded or all unbounded, until the cells are one step wide; the points of a cell
 * whose edges agree are filled with its class without a run (a filled point's t_end is
 * interpolated between its cell's corners, its status the nearest corner's). Then `check`
 * filled points drawn at random (`seed`) are run to check the fill, and `horizon` points drawn
 * from the whole grid are run to twice the final time: the share of the map whose outcome the
 * horizon decides. */
struct br_adaptive_options {
    int coarse;    /* the first runs' spacing in grid steps, a power of two; 0: the
                      largest that leaves 16 cells along the shorter axis (at least 1) */
    long check;    /* filled points run to check the fill */
    long horizon;  /* points run again to twice the final time */
    uint64_t seed; /* the samples' random numbers */
    /* the ranks' results merged between rounds: buf (n doubles) replaced on every rank by the
     * element-wise largest of every rank's (MPI_Allreduce with MPI_MAX); NULL on one process */
    enum br_status (*merge)(void *ctx, double *buf, size_t n, struct br_error *err);
    void *merge_ctx;
};

/* where a point's result came from */
enum br_point_source {
    BR_POINT_FILLED, /* its cell's class, without a run */
    BR_POINT_RUN,    /* its own run (the refinement's) */
    BR_POINT_CHECKED /* a filled point run to check the fill: its own result */
};

/* a sampled point: a check of the fill (kind 0: `before` the filled class) or of the horizon
 * (kind 1: `before` bounded at the final time, `after` at twice it) */
struct br_adaptive_sample {
    int kind;
    int64_t index;         /* in the map */
    int before, after;     /* 1 bounded, 0 not */
    enum br_status status; /* the run's (at twice the final time for the horizon) */
    double t_end;
};

struct br_adaptive_result {
    int64_t points, runs;   /* the grid's points, and those with a run of their own */
    int rounds;             /* rounds of refinement (the first runs included) */
    long checked, differed; /* filled points checked, and how many the fill had wrong */
    long horizon, horizon_bounded, horizon_changed; /* points sampled; bounded at T; changed */
    long nsamples;                                  /* the samples kept in samples[] */
    struct br_adaptive_sample *samples; /* check + horizon entries, br_adaptive_result_free */
};

/* The map of axes[0..1] into out[] (as br_domain_map) and each point's source into source[]
 * (enum br_point_source values); the cache and hooks as br_domain_map's (finished: the runs at
 * the final time, not the horizon's). The same on any number of threads and ranks. */
enum br_status br_domain_adaptive(const struct br_model *m, const struct br_sweep_axis *axes,
                                  const struct br_adaptive_options *opt,
                                  struct br_domain_point *out, unsigned char *source,
                                  struct br_domain_cache *cache,
                                  const struct br_domain_hooks *hooks,
                                  struct br_adaptive_result *res, struct br_error *err);
void br_adaptive_result_free(struct br_adaptive_result *res);

/* ---- the acceleration run ----------------------------------------------------------------- */

/* Where an acceleration run ends: the first of these it reaches (0: not that one). */
struct br_flight_end {
    double beta;     /* the sail's speed, a fraction of c (above the start's) */
    double distance; /* m travelled along the beam's axis, in the lab */
    double time;     /* s of lab time */
};

/* One row of an acceleration run: the frame S that moves with the sail along the beam's axis
 * (its speed, lab time and travel), and the sail in it. */
struct br_flight_sample {
    double time, proper_time;  /* s: the lab's, the sail's own (S's) */
    double beta, gamma;        /* S's speed over c and its Lorentz factor */
    double distance;           /* m along the beam's axis since the start, in the lab */
    double thrust;             /* N along the beam's axis */
    double incident, absorbed; /* W the sail takes in and absorbs, in its elements' frames */
    double offset;             /* m, the reflector's origin from the beam's axis */
    double tilt;               /* rad, z_A from the beam's axis */
    double temperature;        /* K, the hottest element's (0 when the emissivities are 0) */
    const struct br_state *state; /* the vehicle in S; its t the proper time */
};

struct br_flight_observer {
    void *ctx;
    /* called at the start, every output interval of proper time and at the end; a non-zero
     * return stops the run (reported as BR_INTERRUPTED) */
    int (*sample)(void *ctx, const struct br_model *m, const struct br_flight_sample *s);
    /* progress in the first end's quantity ("beta", "m" or "s"); cancel checked every step */
    struct br_hooks hooks;
};

struct br_flight_report {
    enum br_status status; /* BR_OK: an end reached; a physical outcome (BR_FELL_OVER,
                            * BR_LEFT_BEAM, BR_OVERHEATED, BR_DIVERGED), BR_STALLED or
                            * BR_INTERRUPTED */
    /* "beta", "distance", "time" (the end reached), "bound_tilt", "bound_radius",
     * "max_temperature", "non-finite state", "minimum step", "step budget", "interrupted", or
     * "speed out of reach" (BR_STALLED: the thrust below a hundredth of the start's and the
     * speed still to gain over ten times what it gives over the run's time so far, or the
     * laser gone off below the speed, the run's only end) */
    const char *criterion;
    struct br_flight_sample last; /* the last row (its state NULL) */
    double peak_temperature;      /* K, over the rows, and where: lab time and distance */
    double peak_time, peak_distance;
    double offset_max, tilt_max;  /* over the rows: m, rad */
    long steps, samples;
    /* 1 when the laser went off (laser_off_time, laser_off_distance or laser_off_beta: the
     * first reached); at_off is the row there (its state NULL), else zeros */
    int laser_went_off;
    struct br_flight_sample at_off;
};

/* A sail in free flight (frame=free) from the start s (in the frame moving with it at the
 * params' beta) until the first end it reaches, a bound it passes or max_temperature; with
 * relativity on, relativistically (Doppler and aberration on every element, the frame's
 * speed by its rapidity), otherwise classically. Rows every output_dt of proper time to the
 * observer. The run's outcome goes into the report; the return is BR_OK or an input error. */
enum br_status br_accelerate(const struct br_model *m, const struct br_state *start,
                             const struct br_flight_end *end, double output_dt,
                             const struct br_flight_observer *obs,
                             struct br_flight_report *report, struct br_error *err);

/* ---- spin-up ------------------------------------------------------------------------------ */

/* The prescribed spin-up torque about z_A on body A (the params' spinup and spinup_* fields):
 * none, the memo's; constant, tau from t0 to t0 + T (a linear ramp of the spin rate); ramp,
 * tau (1 - cos(2 pi (t - t0) / T)) over the same interval (the same impulse tau T, a smooth
 * S of the spin rate with no step in the torque); table, tau(t) linear between the rows of
 * spinup_table, 0 outside them. */
enum br_spinup { BR_SPINUP_NONE, BR_SPINUP_CONSTANT, BR_SPINUP_RAMP, BR_SPINUP_TABLE };

/* The torque at time t, N m, and its integral from 0 to t, N m s (0 without a spin-up). */
double br_model_spinup_torque(const struct br_model *m, double t);
double br_model_spinup_impulse(const struct br_model *m, double t);

/* A spin-up study: the vehicle of `base` spun up from rest to `target_spin_deg_s` by the
 * profile `profile` (constant or ramp) over each of the spin-up times `durations`, then
 * watched for `settle` s more at the final spin; each run beside two reference runs from the
 * same start without the torque: one at rest, one spinning at the final spin from the start. */
struct br_spinup_options {
    double target_spin_deg_s;
    int profile;                 /* BR_SPINUP_CONSTANT or BR_SPINUP_RAMP */
    const double *durations;     /* spin-up times T, s */
    int ndurations;
    double settle;               /* s after the spin-up */
    double sample_dt;            /* s between the samples the peaks are taken from */
    const double *floquet_spins; /* deg/s: the Floquet test of the frozen spin at each */
    int nfloquet;
    struct br_hooks hooks;       /* progress in "jobs" (runs and Floquet tests) */
};

/* The most pendulum-yo-yo modes a study tells apart (two whirls of each of two pendulums). */
#define BR_SPINUP_MODES 8

/* The excitation is measured by the amplitudes of the pendulum-yo-yo motion: the distance of
 * the vehicle CM from the beam axis and the tilt of z_A from the beam axis, whose peaks are
 * taken over the spin-up, and over the settling time after it, from samples every sample_dt;
 * and mode by mode: the state's projection on each pendulum-yo-yo mode of the vehicle spinning
 * at the final spin, as the radius of the vehicle CM's whirl that mode alone makes, after the
 * spin-up (constant while the motion is linear) beside the spinning reference's. */
struct br_spinup_run {
    double duration;          /* T, s */
    double torque;            /* the profile's tau, N m: J_z * target / T */
    enum br_status status;    /* BR_OK: bounded for the whole run, else the outcome */
    const char *criterion;    /* what ended it early, NULL: none */
    double t_end;             /* s */
    double final_spin_deg_s;  /* body rate about z_A at the end */
    double lateral_peak, tilt_peak_deg;   /* during the spin-up and after it, m and deg */
    double lateral_after, tilt_after_deg; /* over the settling time alone */
    double lateral_ref, tilt_ref_deg;     /* the reference at rest: its peaks over the run */
    double lateral_spun, tilt_spun_deg;   /* the reference spinning from the start: the same */
    double mode_after[BR_SPINUP_MODES];   /* each mode's largest amplitude after the spin-up, m
                                           * (NaN: the run ended before the spin-up did) */
    double mode_spun[BR_SPINUP_MODES];    /* the same for the spinning reference, all along, m */
    double mode_spun_min[BR_SPINUP_MODES]; /* and its smallest: near mode_spun while linear */
};

/* Floquet's verdict on the frozen spin (the base vehicle at that spin without a torque). */
struct br_spinup_floquet {
    double spin_deg_s;
    enum br_status status;    /* BR_OK, or why there is no result */
    enum br_verdict verdict;
    double max_growth;        /* 1/s */
};

struct br_spinup_result {
    double inertia_z;         /* the vehicle's moment of inertia about z_A, kg m^2 */
    /* the pendulum-yo-yo modes at the final spin: each one's whirl rate (inertial, rad/s,
     * positive in the spin's sense) and its frequency in axes turning with the spin (rad/s) */
    int nmodes;
    double mode_whirl[BR_SPINUP_MODES], mode_freq[BR_SPINUP_MODES];
    int nruns, nfloquet;
    struct br_spinup_run *runs;          /* one per duration */
    struct br_spinup_floquet *floquet;   /* one per spin */
    /* samples of every run for the figure: nseries rows of (run, t, spin deg/s, lateral m,
     * tilt deg); runs -1 and -2 are the references at rest and spinning of the longest */
    long nseries;
    double (*series)[5];
};

/* Run the study (runs in parallel with OpenMP; results do not depend on the thread count).
 * br_spinup_result_free releases it. */
enum br_status br_spinup_study(const struct br_params *base, const struct br_spinup_options *opt,
                               struct br_spinup_result *out, struct br_error *err);
void br_spinup_result_free(struct br_spinup_result *r);

/* ---- the studies' numbers: series, searches and the memo's reference ----------------------- */

/* The least-squares slope of log y against t over the points with y > 0 (1/s for t in s): the
 * rate of an exponential through them. NaN with fewer than three such points. */
double br_log_slope(const double *t, const double *y, long n);

/* The time constant (s) of a decaying oscillation z(t) about z0: -1 / br_log_slope of its
 * upward peaks above z0 (samples above both neighbours) from t_from on. NaN with fewer than
 * three such peaks; negative when they grow. */
double br_series_decay_time(const double *t, const double *z, long n, double z0, double t_from);

/* The envelope of a run: the largest |x| and |y|, the range of z and the largest tilt over n
 * samples (all NaN when n is 0). */
struct br_envelope {
    double x_max, y_max, z_min, z_max, tilt_max;
};
void br_series_envelope(const double *x, const double *y, const double *z, const double *tilt,
                        long n, struct br_envelope *out);


/* The points of a sweep without a result: how many, and the index of the first (-1: none). */
int br_sweep_failures(const struct br_sweep_point *pts, int n, int *first);

/* The largest real part (1/s) of a linearisation's vertical modes (hopping and slider): the
 * slowest one's decay rate with its sign turned; -infinity when it has none. */
double br_stability_slowest_vertical(const struct br_stability *st);

/* The linearisation's verdict and largest growth (1/s) for parameters p, at p's linearisation
 * state in the tangent form. */
enum br_status br_params_verdict(const struct br_params *p, enum br_verdict *verdict,
                                 double *growth, struct br_error *err);

/* The verdict of p spun at spin_deg_s about z (the linearisation state and the start both):
 * Floquet's over br_floquet_period of the spin, the eigenvalues' at no spin. */
enum br_status br_params_spin_verdict(const struct br_params *p, double spin_deg_s,
                                      enum br_verdict *verdict, double *growth,
                                      struct br_error *err);

/* The value of parameter `name` of p where the eigenvalues' verdict stops being unstable,
 * bisected `halvings` times between lo (unstable) and hi (not): the middle of the last
 * bracket into *edge. Progress in "halvings". */
enum br_status br_verdict_edge(const struct br_params *p, const char *name, double lo,
                               double hi, int halvings, const struct br_hooks *hooks,
                               double *edge, struct br_error *err);

/* The lowest spin (deg/s) from which br_params_spin_verdict finds p not unstable: bisected
 * `halvings` times between lo (taken as unstable) and hi, the stable end into *spin; NaN when
 * hi is unstable too. Progress in "halvings". */
enum br_status br_spin_threshold(const struct br_params *p, double lo, double hi, int halvings,
                                 const struct br_hooks *hooks, double *spin,
                                 struct br_error *err);

/* Whether a run of m from `start` (NULL: the model's initial state) moved to (x, 0) in its
 * lateral position stays bounded to the final time: *bounded 1 or 0 (hooks: the run's cancel
 * flag). */
enum br_status br_bounded_from_x(const struct br_model *m, const struct br_initial *start,
                                 double x, const struct br_hooks *hooks, int *bounded,
                                 struct br_error *err);

/* The basin's edge along x: from the axis stepped out by `step` to the first start that is
 * not bounded (at most the model's bound_radius), then bisected `halvings` times; the middle
 * of the last bracket into *edge, NaN when a run from the axis is not bounded. Progress in
 * "runs" (the total not known ahead). */
enum br_status br_basin_edge_x(const struct br_model *m, const struct br_initial *start,
                               double step, int halvings, const struct br_hooks *hooks,
                               double *edge, struct br_error *err);

/* How far the vehicle's centre of mass lies beyond a concave spherical sail's centre of
 * curvature, m along -z_A (positive where Popova's criterion for a rigid sail holds): the
 * centre R below the apex. NaN for another shape or a convex sphere. */
double br_model_curvature_margin(const struct br_model *m);

/* The numbers the memo prints, the reproduce report's reference: each beside the value
 * beamrider computes (a validation table; the model never uses them). */
enum br_memo_quantity {
    BR_MEMO_POWER,          /* Figure-18 case: levitation power, MW */
    BR_MEMO_VEHICLE_MASS,   /* g */
    BR_MEMO_REFLECTOR_MASS, /* g */
    BR_MEMO_AREA,           /* the reflector's area, cm^2 */
    BR_MEMO_CM_Z,           /* the vehicle CM's z at the null state, m */
    BR_MEMO_HINGE_K,        /* 34 cm released: hinge stiffness, N m/rad */
    BR_MEMO_HINGE_C,        /* hinge damping, N m s/rad */
    BR_MEMO_ZEROS,          /* 34 cm locked: zero eigenvalues of the raw form */
    BR_MEMO_PENDULUM_1,     /* its lower pendulum pair, rad/s */
    BR_MEMO_PENDULUM_2,     /* its higher pendulum pair, rad/s */
    BR_MEMO_HOP,            /* its hopping eigenvalue, rad/s */
    BR_MEMO_HOP_ESTIMATE,   /* P*: the flat-reflector hopping estimate, rad/s */
    BR_MEMO_SPAN1_LO,       /* P*: the neutrally stable span windows' ends, m */
    BR_MEMO_SPAN1_HI,
    BR_MEMO_SPAN2_LO,
    BR_MEMO_SPAN2_HI,
    BR_MEMO_COUNT
};

struct br_memo_number {
    const char *quantity; /* what it is, with its unit */
    double value;
    const char *text;     /* as the memo prints it */
    double half_digit;    /* half a unit of its last printed digit */
};

/* The memo's number q (NULL outside 0 .. BR_MEMO_COUNT - 1). */
const struct br_memo_number *br_memo_number(enum br_memo_quantity q);

/* beamrider's values of the memo's numbers, from the built-in cases with the memo's numerics:
 * fig18 (power, masses, area, CM), damped34-released (k, c), damped34 (the raw form's
 * eigenvalues: zeros are those of modulus below 1e-4 rad/s, the finite differences' noise on
 * a structural zero being about 1e-5) and p-star (the estimate). The span windows come from
 * sweeps: left NaN for the caller. Beside them the exact cone's area (polar Gauss) and P*'s
 * hopping frequency of the linearisation. What cannot be computed stays NaN; the first
 * error is returned, the rest still computed. */
struct br_memo_values {
    double value[BR_MEMO_COUNT];
    double exact_area;      /* cm^2 */
    double hop_linearized;  /* rad/s */
};
enum br_status br_memo_values(struct br_memo_values *out, struct br_error *err);

/* 1 when `ours` agrees with the memo's number q: within half a unit of its last printed digit
 * or within `tol` (a sweep step for the ranges the memo read off plots), with a margin of 1e-9
 * of it so that a difference of exactly one step does not fail on its rounding; 0 when not or
 * when ours is NaN. */
int br_memo_agrees(enum br_memo_quantity q, double ours, double tol);

/* ---- a 1-D mission: a sail held on the beam axis, accelerated relativistically ------------- */

/* The sail rides the beam's axis; nothing turns or leaves it. In the lab frame, with P_s(x) the
 * beam power the sail intercepts, beta its speed / c, gamma its Lorentz factor and m its rest
 * mass (constant: the sail re-emits what it absorbs, symmetrically fore and aft):
 *     d(gamma m beta c)/dt = F,   F = (P_s / c) (2 R + A) (1 - beta) / (1 + beta)
 * (the Doppler factor once for the photons' arrival rate, once for their energy) - or, with
 * `classical`, m dv/dt = (P_s / c) (2 R + A). docs/mission.md has the model and its checks. */

/* How much of the laser's power P the sail intercepts at a distance x from the array */
enum br_mission_beam {
    BR_MISSION_CAPTURE,  /* all of P out to L0 = d D / (2 lambda alpha), P (L0 / x)^2 beyond */
    BR_MISSION_CONSTANT, /* all of P at every distance (the closed forms' beam) */
    BR_MISSION_GAUSSIAN  /* a Gaussian beam of waist w0 at the array and quality M^2: the share
                          * of it on the sail (a disc of diameter D, or a square of side D) */
};

/* What ends the illumination or the run: nothing, a lab time, a distance or a speed */
enum br_mission_limit {
    BR_MISSION_NONE,     /* laser: never off; run: the asymptotic speed (below) */
    BR_MISSION_TIME,     /* lab time, s */
    BR_MISSION_DISTANCE, /* distance from the array, m */
    BR_MISSION_BETA      /* speed / c, 0 < beta < 1 */
};

struct br_mission_params {
    /* the sail and its payload */
    double sail_mass;    /* kg, >= 0 (br_mission_sail_area times an areal density) */
    double payload_mass; /* kg, >= 0; sail_mass + payload_mass > 0 */
    double sail_size;    /* D, m, > 0: a square sail's side (area D^2) or a disc's diameter
                          * (area pi D^2 / 4) */
    int sail_disc;       /* 0: a square sail; 1: a disc */
    double reflectance;  /* R, 0 to 1: the share of the power on the sail it reflects */
    double absorptance;  /* A, 0 to 1 - R: the share it absorbs; 1 - R - A passes through */
    /* the laser */
    double power;        /* P, W, > 0: the power the array sends */
    double wavelength;   /* lambda, m, > 0 */
    double array_size;   /* d, m: the array's side or diameter (> 0 for the capture beam) */
    double alpha;        /* > 0: the diffraction factor, 1 a square array, 1.22 a circular one */
    enum br_mission_beam beam;
    double waist;        /* w0, m, > 0: the Gaussian beam's waist radius (1/e^2), at the array */
    double m2;           /* M^2 >= 1: the Gaussian beam's quality */
    /* when the light stops reaching the sail (lab time of its arrival there) */
    enum br_mission_limit laser_off;
    double laser_off_at; /* s, m or beta, by laser_off */
    /* what ends the run: BR_MISSION_NONE integrates past L0 until the speed is settled to
     * `settled` (a relative bound on the speed still to gain) or the distance is max_distance */
    enum br_mission_limit end;
    double end_at;       /* s, m or beta, by end */
    double settled;      /* relative, > 0 (default 1e-12) */
    double max_distance; /* m, > 0 (0: 1e15 L0, 1e15 zR for a Gaussian beam, none without L0) */
    int classical;       /* 1: m dv/dt = F without the Doppler factor (beta may pass 1) */
    double tolerance;    /* the integrator's relative tolerance per step, > 0 (default 1e-13) */
    /* the power rising from 0 over ramp_time s of lab time from the start (0: full at once):
     * linearly, P t / T, or with ramp_smooth 1, P (1 - cos(pi t / T)) / 2 (the acceleration
     * run's power_ramp_time and power_ramp) */
    double ramp_time;
    int ramp_smooth;
};

/* The defaults: a perfect mirror (R = 1, A = 0), a square array (alpha = 1), the capture beam,
 * M^2 = 1, laser never off, the asymptotic end, settled 1e-12, tolerance 1e-13, relativistic;
 * every other member 0, for the caller to set. */
void br_mission_defaults(struct br_mission_params *p);

/* The sail's area, m^2: D^2 for a square, pi D^2 / 4 for a disc */
double br_mission_sail_area(const struct br_mission_params *p);

/* Where the sail is at one instant. beta and gamma are the classical run's v / c and 1. */
struct br_mission_point {
    double t;     /* lab time, s */
    double x;     /* distance from the array, m */
    double tau;   /* the sail's proper time, s (the lab time in a classical run) */
    double beta;  /* speed / c */
    double gamma;
};

/* How the run ended */
enum br_mission_ending {
    BR_MISSION_ENDED_AT_LIMIT, /* it reached the time, distance or speed of `end` */
    BR_MISSION_ENDED_SETTLED,  /* the asymptotic end: the speed settled (or the laser went off) */
    BR_MISSION_ENDED_SHORT,    /* the end is a speed the sail will not reach: the laser went
                                * off below it, or the speed still to gain falls short of it */
    BR_MISSION_ENDED_FAR       /* it reached max_distance first (the speed not settled, or the
                                * `end` not reached) */
};

struct br_mission_result {
    double mass;          /* m = sail + payload, kg */
    double a0;            /* (2 R + A) P / (m c), m/s^2: the acceleration from rest under P */
    double l0;            /* L0 = d D / (2 lambda alpha), m (any beam: a length to compare with) */
    int reached_l0;       /* 1 when the run passed L0; at_l0 is then set, else zeros */
    struct br_mission_point at_l0;
    int laser_went_off;   /* 1 when the laser went off during the run; at_off is then set */
    struct br_mission_point at_off;
    struct br_mission_point end;
    double beta_final;    /* end.beta */
    enum br_mission_ending ending;
    long steps;           /* accepted integrator steps */
};

/* One row of a run's history: each accepted step, the start, L0, the laser going off, the end */
struct br_mission_row {
    struct br_mission_point at;
    double thrust;         /* F, N */
    double power_on_sail;  /* P_s, W (lab frame) */
};

/* Receives the rows; a non-zero return stops the run (BR_INTERRUPTED). May be NULL. */
typedef int (*br_mission_row_fn)(void *ctx, const struct br_mission_row *row);

/* Integrates the sail from rest at x = 0, t = 0 (GSL's rk8pd, adaptive, in lab time; the state
 * x, the rapidity artanh(beta) - v / c in a classical run - and tau), locating L0, the laser
 * going off and the end exactly (to a few units in the last place). Writes nothing but `out`,
 * the rows it hands `row` and `err`. BR_ERR_INPUT naming the member for an input out of its
 * range; BR_INTERRUPTED when `row` stops it; BR_STALLED if the integrator fails. */
enum br_status br_mission_run(const struct br_mission_params *p, br_mission_row_fn row, void *ctx,
                              struct br_mission_result *out, struct br_error *err);

/* One point of a sweep over the sail and the laser: a member that is NaN keeps the base's value.
 * areal_density (kg/m^2), when given, sets the sail mass to it times the sail's area;
 * optimal_size 1 (with an areal density) sets the sail's size so that its mass equals the
 * payload's, the size of the best final speed under the capture beam (K18). */
struct br_mission_sweep_point {
    double sail_size;     /* m */
    double areal_density; /* kg/m^2 */
    double power;         /* W */
    double payload_mass;  /* kg */
    int optimal_size;
};

/* A point's parameters: the base with the point's members applied (BR_ERR_INPUT naming the
 * member when the point's values cannot be applied: an optimal size without an areal density) */
enum br_status br_mission_sweep_params(const struct br_mission_params *base,
                                       const struct br_mission_sweep_point *point,
                                       struct br_mission_params *out, struct br_error *err);

/* br_mission_run at each of n points in turn, out[i] the i-th's result (no history). The first
 * point that fails stops the sweep, its error's message saying which point it is. */
enum br_status br_mission_sweep(const struct br_mission_params *base,
                                const struct br_mission_sweep_point *points, size_t n,
                                struct br_mission_result *out, struct br_error *err);

#ifdef __cplusplus
}
#endif

#endif
