/* beamrider: files: the memo's case and output files, CSV, figures, run records, drawings, pages and movies (include <beamrider.h> for all of it) */
#ifndef BEAMRIDER_IO_H
#define BEAMRIDER_IO_H

#include "beamrider/analysis.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Run `gnuplot script` in dir; the script's output ('outfile') becomes `png` atomically.
 *
 * The programs the library runs (gnuplot here and in every figure, ffmpeg for a movie) run in
 * a process group of their own, so that a terminal's Ctrl-C reaches the caller alone. A
 * function given hooks watches hooks->cancel while they run: once it is set, the program's
 * group is sent SIGTERM (SIGKILL after 2 s) and reaped, the partial file removed, and the
 * function returns BR_INTERRUPTED. hooks may be NULL (the program runs to its end). */
enum br_status br_run_figure(const char *dir, const char *script, const char *png,
                             const struct br_hooks *hooks, struct br_error *err);
/* The terminal lines a figure's gnuplot script starts with: the PNG of `width` x `height`
 * pixels (`font` its base font size), or, when the script runs with format = 'pdf' or 'svg'
 * (br_draw_formats), a vector figure of the same proportions sized for a journal page (width
 * / 200 inches: 7.5 in for the 1500-pixel Figure-18 layout, 4 in for an 800-pixel one) with
 * 8-point text. Into `out`; returns `out`. */
const char *br_gnuplot_terminal(int width, int height, int font, char *out, size_t size);
/* The figure formats a command writes besides its PNGs: a comma-separated list of png, pdf and
 * svg ("pdf,svg"); BR_ERR_INPUT naming "--format" for another word. */
enum br_status br_formats_check(const char *formats, struct br_error *err);
/* Draw every gnuplot script (*.gp) in `dir` again in each vector format of `formats` (pdf, svg;
 * png is what the scripts drew already): NAME.gp gives NAME.pdf, NAME.svg, each checked whole
 * (a PDF that ends in %%EOF, an SVG that ends in </svg>) and moved into place atomically.
 * hooks->cancel ends it as BR_INTERRUPTED. */
enum br_status br_draw_formats(const char *dir, const char *formats, const struct br_hooks *hooks,
                               struct br_error *err);
/* `text` as a single-quoted gnuplot string, quotes included, into `out`: a ' doubled, newlines
 * and other control characters as spaces, so that no label, title or path can end the string
 * and run gnuplot commands. Cut short (never mid-escape) to fit `size`; returns `out`. */
const char *br_gnuplot_quote(const char *text, char *out, size_t size);
/* ---- stability outputs -------------------------------------------------------------------------- */

/* eig_data.m: the Jacobian as MATLAB/Octave `A` (raw form, the memo's) and `A_tangent`; with a
 * model and the tangent form's shapes (br_stability_shapes; NULL: none) also its eigenvalues
 * `lambda_tangent`, eigenvectors `V_tangent` (a column per mode), the modes' `kinds_tangent`
 * and the coordinates' `coords_tangent`. */
enum br_status br_write_eig_data(const char *dir, const double *A_raw, int n_raw,
                                 const double *A_tangent, int n_tangent,
                                 const struct br_model *m, const struct br_stability *tangent,
                                 const double *re, const double *im, struct br_error *err);
/* seeds.csv: one row per run of a Monte Carlo over jitter seeds (br_seeds_run) */
enum br_status br_write_seeds_csv(const char *dir, const struct br_seed_run *runs, int n,
                                  struct br_error *err);
/* eigenvectors.csv: one row per mode and tangent coordinate (mode, kind, eigenvalue, coordinate,
 * unit, amplitude, phase, re, im), and modes.txt: a line per mode (br_mode_describe) */
enum br_status br_write_mode_shapes(const char *dir, const struct br_model *m,
                                    const struct br_stability *tangent, const double *re,
                                    const double *im, struct br_error *err);
/* eigenvalues.csv: one row per eigenvalue (or multiplier) of each result given */
enum br_status br_write_modes_csv(const char *dir, const struct br_stability *const *results,
                                  const char *const *labels, int count, struct br_error *err);
/* sweep.csv, sweep.gp and sweep.png (the memo's two panels: real parts and |imaginary parts|
 * against the parameter; for 2-D sweeps a map of the largest growth rate, Floquet's with spin) */
enum br_status br_write_sweep(const char *dir, const struct br_sweep_axis *axes, int naxes,
                              const struct br_sweep_point *points, int count, int plot,
                              struct br_error *err);

/* ---- domain outputs and checkpoints ------------------------------------------------------------ */

/* A checkpoint: every finished point appended (and flushed) as it finishes, under a key that
 * names the inputs. `resume`: load the points of every checkpoint file of that name in `dir`
 * (any rank's) into `cache` first; without it an existing file is an error. */
struct br_checkpoint;
enum br_status br_checkpoint_open(const char *dir, const char *name, int rank, const char *key,
                                  int resume, struct br_domain_cache *cache, int *loaded,
                                  struct br_checkpoint **out, struct br_error *err);
/* Append a point as one self-checking record (the values exact, a CRC-32 of the record last);
 * a failed write is BR_ERR_IO and every later append fails too. A resume reads records,
 * refuses damaged ones (naming file and line), drops a last record cut short and cuts this
 * rank's file back to its last whole record before appending. */
enum br_status br_checkpoint_append(struct br_checkpoint *c, const struct br_domain_point *pt,
                                    struct br_error *err);
/* close; `done`: the run finished, so the checkpoint may be removed. A checkpoint file this
 * open created and no point went into is removed in any case (a run refused or stopped before
 * its first point leaves nothing that would refuse the next run) */
void br_checkpoint_close(struct br_checkpoint *c, int done);
/* remove every rank's checkpoint file of that name in dir (a finished map, after a resume
 * that may have run on fewer ranks than the run it continued) */
void br_checkpoint_remove_all(const char *dir, const char *name);
/* A key for the inputs of a domain run: a hash of the parameters and of `what` (a
 * description of the grid), then for each input file the parameters name (mesh_file,
 * profile_table, beam_table, optics_table, spinup_table; read whole, at most
 * BR_DOMAIN_KEY_FILE_MAX bytes) "-NAME:" and a hash of its content, so that a checkpoint made
 * before a file was edited is refused by that file's name. A file that cannot be read is
 * BR_ERR_INPUT naming its parameter. `size` at least BR_DOMAIN_KEY_SIZE. */
#define BR_DOMAIN_KEY_SIZE     256
#define BR_DOMAIN_KEY_FILE_MAX ((size_t)1 << 30)
enum br_status br_domain_key(const struct br_params *p, const char *what, char *key, size_t size,
                             struct br_error *err);

/* bnd_data.m (`bndry`, and `bndry_full` reflected into all quadrants when `symmetric`),
 * boundary.csv and boundary.png */
enum br_status br_write_boundary(const char *dir, const double *x, const double *y, int n,
                                 int symmetric, int plot, struct br_error *err);
/* domain.csv and, for two axes, domain.png (with the ray boundary if `rays` is given) */
enum br_status br_write_domain(const char *dir, const struct br_sweep_axis *axes, int naxes,
                               const struct br_domain_point *pts, int count, double final_time,
                               const double *rays, int nrays, int plot, struct br_error *err);
/* overlay.png: the boundary.csv of several directories on one figure (hooks: see
 * br_run_figure) */
enum br_status br_write_overlay(const char *out_dir, const char *const *dirs,
                                const char *const *labels, int n, const struct br_hooks *hooks,
                                struct br_error *err);

/* ---- the memo's case files ------------------------------------------------------------------ */

/* Where each input came from, so that model errors can name a file and line. */
struct br_provenance;

/* an empty record into *out (NULL and BR_ERR_NOMEM without memory) */
enum br_status br_provenance_create(struct br_provenance **out, struct br_error *err);
void br_provenance_free(struct br_provenance *pv);
/* Fill err->file and err->line from where err->field was read (if known), unless the error
 * already names a file and line of its own (a row of a table file). */
void br_provenance_locate(const struct br_provenance *pv, struct br_error *err);

/* Read param_inputs, param_sim and param_ic from `dir` (rules in docs/files.md). Quadrature is
 * set to the memo grid. `pv` may be NULL. */
enum br_status br_case_read(const char *dir, struct br_params *p, struct br_provenance *pv,
                            struct br_error *err);
/* Write the three files into `dir` (which must exist), each atomically. */
enum br_status br_case_write(const char *dir, const struct br_params *p, struct br_error *err);

/* ---- simulation outputs -------------------------------------------------------------------- */

/* Writes pos_data, vel_data and simulation.csv into a directory. Rows go to temporary files;
 * commit renames them into place, so a file is complete or absent. */
struct br_sim_writer;

enum br_status br_sim_writer_open(const char *dir, struct br_sim_writer **out,
                                  struct br_error *err);
/* An observer's `sample` callback; ctx is the writer. Returns non-zero on a write error. */
int br_sim_writer_sample(void *ctx, const struct br_model *m, const struct br_sample *s);
enum br_status br_sim_writer_commit(struct br_sim_writer *w, struct br_error *err);
/* Remove the temporary files and free the writer (after a commit: just free). */
void br_sim_writer_free(struct br_sim_writer *w);

/* Draw the time simulation in `dir` (simulation.csv must be there) as a figure laid out like
 * the memo's Figure 18: writes simulation.gp and runs gnuplot to make simulation.png; a run
 * that reached t_end >= 300 s also gets simulation_ends.png, its first and last 100 s. `title`
 * names the case and the outcome ("fig18: bounded for the whole 100 s"); NULL: the directory's
 * name and whether the run reached its final time. hooks: see br_run_figure. */
enum br_status br_plot_simulation(const char *dir, const struct br_model *m, double t_end,
                                  const char *title, const struct br_hooks *hooks,
                                  struct br_error *err);

/* ---- the run record --------------------------------------------------------------------- */

/* One command's run into an output directory, for run.json. */
struct br_run_info {
    const char *command;           /* "simulate", "sweep", ... */
    int argc;
    char *const *argv;             /* the command line after "beamrider" */
    const char *case_name;         /* a built-in case's name or the case directory */
    const struct br_params *params; /* every parameter as used (NULL: none) */
    const char *status;            /* the outcome in words */
    int exit_code;
    double start, end;             /* seconds since the epoch */
    /* the results in numbers, as the members of a JSON object ("\"offset_rms_m\": 0.01, ...";
     * NULL or "": none): run.json's "results" */
    const char *results;
};

/* A run's outputs are written into a stage (a directory inside the output directory) and
 * moved into the output directory together when the run is done, so that a set of outputs is
 * whole or absent. */
struct br_output_stage;
enum br_status br_stage_open(const char *dir, struct br_output_stage **out, struct br_error *err);
/* where to write the outputs */
const char *br_stage_path(const struct br_output_stage *st);
/* Move every finished file of the stage into the output directory and write run.json there:
 * the run's entry (command line, version, case, parameters, times, status, the files moved in)
 * beside the entries of other commands run there. The previous entry of the same command is
 * replaced, and the files it listed that this run did not write are removed. */
enum br_status br_stage_publish(struct br_output_stage *st, const struct br_run_info *run,
                                struct br_error *err);
/* Remove the stage and whatever is still in it (after a publish: the empty directory). */
void br_stage_free(struct br_output_stage *st);

/* A command's entry in a run record, as br_run_record_read gives it back. */
struct br_run_entry {
    int argc;
    char **argv;            /* the command line, argv[0] "beamrider" */
    int nparams;            /* 0: the entry records no parameters */
    char **names, **values; /* the parameters as recorded: a string's text, a number's digits */
    int *numeric;           /* 1 where the value is a JSON number */
    char *status;           /* the outcome in words */
    int exit_code;
};
/* Read dir/run.json and its entry for `command`. The record is a regular file of at most 4 MiB,
 * checked as a whole: JSON throughout (a record cut short or damaged anywhere is refused), every
 * entry with its command, version, command line, case, times, status, exit code and outputs
 * of the types run.json gives them. Errors (BR_ERR_INPUT) name the file, the line and the
 * member; an entry missing for `command` is refused too, naming `command`. */
enum br_status br_run_record_read(const char *dir, const char *command, struct br_run_entry *out,
                                  struct br_error *err);
/* The first parameter of the table (without br_param_is_component's names) whose value in p
 * differs from the entry's (a number compared as the number it reads as), or that the entry
 * does not record: its name, and in `why` "NAME was 'X', is 'Y'" with both values quoted as
 * messages show file bytes; NULL when each is the same. */
const char *br_run_entry_changed(const struct br_run_entry *e, const struct br_params *p,
                                 char *why, size_t size);
void br_run_entry_free(struct br_run_entry *e);

/* Remove what interrupted or killed runs left in `dir`: stages, and temporaries
 * (name.tmpXXXXXX, name.png.tmp). */
void br_output_dir_clean(const char *dir);

/* ---- drawing the vehicle ------------------------------------------------------------------ */

/* What a picture of the vehicle needs, taken from the model's own geometry so that a viewer
 * only moves it: the reflector surface as a triangle mesh, the mast's tubes, the ball and the
 * joints, each carried by one of the vehicle's frames, and the beam. A frame is a rigid frame
 * of the articulated vehicle (frame 0 is body A's, the reflector's, with its origin at the
 * reflector CM; each joint makes one more); br_state_frame_poses gives every frame's pose at a
 * state. Coordinates of a part are in the axes of its frame, relative to its origin, m. */
enum br_part_kind {
    BR_PART_SURFACE, /* the reflector: the drawing's mesh */
    BR_PART_TUBE,    /* a tube from a to b */
    BR_PART_BALL,    /* a ball centred at a */
    BR_PART_HINGE,   /* a revolute joint at a about the axis b */
    BR_PART_SLIDER   /* a sliding joint at a along the axis b */
};

struct br_drawing_part {
    enum br_part_kind kind;
    const char *name;  /* "reflector", "tube A", "ball", "hinge 1", "slider", ... */
    int frame;         /* the frame that carries the part */
    double a[3], b[3]; /* see the kinds */
    double radius;     /* tube and ball radius; for joints the tube radius, a size to draw at */
    int locked;        /* joints: 1 when the joint holds its initial value */
};

struct br_drawing {
    int frames;                    /* frames of the vehicle, each posed by br_state_frame_poses */
    int nparts;
    struct br_drawing_part *parts;
    int surface_frame;             /* the frame that carries the mesh (0) */
    int nvertices;
    double *vertices;              /* x y z of each vertex, frame A, m */
    double *normals;               /* the surface's unit normal at each vertex (towards +z_A) */
    int ntriangles;
    int *triangles;                /* three vertex indices each, counter-clockwise seen from -z_A */
    int nrim;
    int *rim;                      /* the vertices of the rim in order around it */
    double beam_axis[3];           /* the beam's axis, inertial (unit) */
    double beam_origin[3];         /* where the beam comes from: a point source's position, or
                                    * where a collimated beam's axis crosses the source's plane */
    double span;                   /* largest extent of the vehicle, m (to size a view) */
};

/* Tessellate the model's surface with `rings` rings of `segments` vertices about the apex (each
 * vertex on the model's own shape), and list the vehicle's parts. At least 1 ring and 3
 * segments; br_drawing_free releases it. */
enum br_status br_model_drawing(const struct br_model *m, int rings, int segments,
                                struct br_drawing **out, struct br_error *err);
void br_drawing_free(struct br_drawing *d);

/* The poses of the vehicle's frames at state s: origin (inertial, m) and attitude (quaternion,
 * scalar last, frame to inertial) of frames 0 .. max - 1. Returns the number of frames. */
int br_state_frame_poses(const struct br_model *m, const struct br_state *s, double (*pos)[3],
                         double (*quat)[4], int max);

/* The state that the recorded rows describe: reflector CM (inertial, m), attitude (scalar
 * last), hinge angles (rad) and slider offset (m); rates zero. Locked joints keep their held
 * values. */
void br_state_from_pose(const struct br_model *m, double t, const double pos[3],
                        const double quat[4], const double hinge[2], double slider,
                        struct br_state *s);

/* The beam's ray that reaches the inertial point `target` at time t: where it starts and its
 * unit direction. A point source's from the source (moved by the beam's offset and jitter)
 * towards the point; a collimated beam's along its axis from the plane of the source (or,
 * for a point not beyond that plane, from twice the reflector's larger semi-axis upstream). */
void br_model_beam_ray(const struct br_model *m, double t, const double target[3],
                       double origin[3], double dir[3]);

/* ---- the animated view ------------------------------------------------------------------- */

/* Options of the animated view of a run. */
struct br_animation_options {
    const char *title;      /* the case ("fig18"); NULL: the directory's name */
    const char *outcome;    /* "bounded for the whole 100 s", "fell over at t = 12 s", ... */
    int max_frames;         /* the most frames shown (rows beyond are decimated); 0: 2000 */
    const char *three_dir;  /* where three.min.js is; NULL: BR_THREE_DIR */
};

/* animation.html in `out_dir`: one self-contained page (three.js inlined, nothing fetched)
 * that plays the run of run_dir/simulation.csv in 3-D - the vehicle drawn from br_model_drawing and
 * moved by br_state_frame_poses, the beam, the reflector CM's trail, a time slider, play,
 * pause and speed, an orbiting camera, the title, outcome and time. Written atomically. */
enum br_status br_write_animation(const char *run_dir, const char *out_dir,
                                  const struct br_model *m,
                                  const struct br_animation_options *opt, struct br_error *err);

/* animation.mp4 in `out_dir` for slides: `frames` gnuplot pictures of the run of
 * run_dir/simulation.csv joined by ffmpeg. BR_ERR_UNSUPPORTED when ffmpeg is not installed
 * (nothing written). hooks: see br_run_figure (interrupted: no movie, no frames left). */
enum br_status br_write_animation_movie(const char *run_dir, const char *out_dir,
                                        const struct br_model *m,
                                        const struct br_animation_options *opt, int frames,
                                        const struct br_hooks *hooks, struct br_error *err);

/* The results a cache holds (every run of a search, resumed ones too): up to `max` into `out`
 * (may be NULL) in no particular order; returns how many it holds. */
size_t br_domain_cache_points(const struct br_domain_cache *c, struct br_domain_point *out,
                              size_t max);

/* domain.html in `dir`: the basin map of two initial-state parameters as one self-contained
 * page - every run's outcome on hover - with the runs from the points in `chosen` animated
 * beside it (each simulated again here, from the model with the axes set to the point). */
struct br_domain_page {
    const char *title;           /* the case and what the search was */
    const char *names[2];        /* the two axes' parameters ("x0", "y0") */
    double cell[2];              /* the grid's steps along them (0: unknown) */
    const struct br_domain_point *points;
    long count;
    double final_time;           /* s: a bounded run's t_end */
    const double *boundary_x, *boundary_y; /* a boundary curve (may be NULL) */
    int nboundary;
    const double (*chosen)[2];   /* points to animate; none given: one on each side of the
                                  * boundary, the unbounded start nearest the origin and the
                                  * bounded one nearest it */
    int nchosen;
    int max_frames;              /* per animated run; 0: 600 */
    const char *three_dir;       /* NULL: as br_write_animation */
};
enum br_status br_write_domain_page(const char *dir, const struct br_model *m,
                                    const struct br_domain_page *page, struct br_error *err);

/* ---- a run's rows in memory --------------------------------------------------------------- */

/* The columns of a row of simulation.csv, by index 0 .. BR_SAMPLE_COLUMNS - 1: names with their
 * units ("time_s", "cm_z_m", "tilt_deg", ...), and a row's values from a sample. */
#define BR_SAMPLE_COLUMNS 38
const char *br_sample_column_name(int index);
void br_sample_columns(const struct br_sample *s, double *out);

/* Rows of a run kept in memory: an observer's `sample` callback (ctx the record) keeps each
 * row's columns and its whole state vector. `rows`: the rows to make room for at first, 0 to
 * BR_MAX_ROWS (the arrays grow when needed); *out NULL when it cannot be made (BR_ERR_INPUT,
 * BR_ERR_NOMEM). The callback returns non-zero (ending the run) when it cannot grow. */
struct br_sim_record;
enum br_status br_sim_record_create(long rows, struct br_sim_record **out,
                                    struct br_error *err);
void br_sim_record_free(struct br_sim_record *r);
int br_sim_record_sample(void *ctx, const struct br_model *m, const struct br_sample *s);
/* The rows kept: count x BR_SAMPLE_COLUMNS values into *columns, count x BR_STATE_MAX state
 * components (zero beyond the state's n) into *states (either may be NULL); returns count. */
long br_sim_record_rows(const struct br_sim_record *r, const double **columns,
                        const double **states);

/* history.csv (every design judged), optimum.csv (the base's design and the optimum),
 * eigenvalues.csv (before and after), landscape.csv with landscape.gp and landscape.png (plot),
 * and report.md */
enum br_status br_write_optimize(const char *dir, const struct br_optimize_report *r, int plot,
                                 struct br_error *err);
/* spinup.csv (a row per run), spinup_modes.csv (a row per run and mode), spinup_floquet.csv,
 * spinup_series.csv and, with `plot`,
 * spinup.gp and spinup.png: the lateral offset and tilt against time, and their peaks
 * against the spin-up time; each file atomically. opt->hooks.cancel ends the drawing as in
 * br_run_figure. */
enum br_status br_write_spinup(const char *dir, const struct br_spinup_options *opt,
                               const struct br_spinup_result *r, int plot, struct br_error *err);
/* an acceleration run's row as written: the sample and the reflector origin's position and
 * velocity across the beam in the frame moving with the sail (x, y of frame I, m and m/s) */
struct br_flight_row {
    struct br_flight_sample sample; /* (its state not kept: NULL) */
    double position[2], velocity[2];
};
/* flight.csv (a row per sample: lab and proper time, beta, gamma, distance, thrust, power
 * taken in and absorbed, offset, tilt, hottest temperature, x, y, vx, vy) and, with `plot`,
 * flight.gp and flight.png (beta and distance against lab time; temperature, offset and tilt
 * against distance); each file atomically. hooks->cancel ends the drawing as in
 * br_run_figure. */
enum br_status br_write_flight(const char *dir, const char *title,
                               const struct br_flight_row *rows, long n, int plot,
                               const struct br_hooks *hooks, struct br_error *err);
/* A sweep of the 1-D mission (br_mission_sweep) over one quantity: mission_sweep.csv, a row per
 * design (the value swept, in `unit`; the sail's size, mass and payload, the power, a0, L0; the
 * lab time, proper time, distance and speed at the end; the time and speed at L0 and at the
 * laser going off, 0 where not reached; how the run ended) and, with `plot`, mission_sweep.gp
 * and mission_sweep.png (the final speed and the speed at L0 against the value, the time to the
 * end on the right); each file atomically. hooks: see br_run_figure. */
enum br_status br_write_mission_sweep(const char *dir, const char *title, const char *name,
                                      const char *unit, const double *values,
                                      const struct br_mission_params *params,
                                      const struct br_mission_result *results, long n, int plot,
                                      const struct br_hooks *hooks, struct br_error *err);
/* The numeric columns `names` of a CSV file with a header row (simulation.csv, ...), column by
 * column: column k is value + k * nrows. Refused (BR_ERR_INPUT) when a column is missing or a
 * row holds no number under one of them; br_columns_free releases it. */
struct br_columns {
    int ncols;
    long nrows;
    double *value;
};
enum br_status br_columns_read_csv(const char *path, const char *const *names, int ncols,
                                   struct br_columns *out, struct br_error *err);
void br_columns_free(struct br_columns *c);

/* The points of a one- or two-axis sweep.csv that br_write_sweep wrote in `dir`: their values,
 * status, power, verdicts and growth, Floquet's where the point has one, and the eigenvalues'
 * real and imaginary parts (their kinds are not in the file and are left zero).
 * *count points into *pts, released by br_sweep_points_free. */
enum br_status br_sweep_read_csv(const char *dir, struct br_sweep_point **pts, int *count,
                                 struct br_error *err);
void br_sweep_points_free(struct br_sweep_point *pts);

/* ---- atlas and adaptive map outputs ------------------------------------------------------- */

/* atlas.csv (a row per design: its values, status, trimmed power, verdict, growth and decay
 * rates, frequencies, the basin's smallest and mean radius, open rays, runs, reason),
 * atlas_rays.csv (a row per design and ray: the radius and the crossing's point in the plane)
 * and, with `plot`, atlas.dat, atlas.gp and atlas.png: the basin's smallest radius over the
 * first two parameters (linearly unstable designs grey, contours of the basin), a panel per
 * value of a third parameter (at most 12, spread over its values); one parameter: the radii
 * and the growth rate against it. `mark` (NULL: none) is a reference design's values of the
 * first two parameters, drawn as a point with dashed lines through it along each parameter
 * (where a sweep of one parameter from that design runs); hooks: see br_run_figure. */
enum br_status br_write_atlas(const char *dir, const struct br_atlas_axis *axes, int naxes,
                              const struct br_basin_rays *rays, const struct br_atlas_design *d,
                              const double *radius, int64_t count, const double *mark,
                              const char *title, int plot, const struct br_hooks *hooks,
                              struct br_error *err);
/* atlas_horizon.csv: a row per sample of br_atlas_horizon (the design's values, its smallest
 * ray radius at the final time and at twice it, changed) */
enum br_status br_write_atlas_horizon(const char *dir, const struct br_atlas_axis *axes,
                                      int naxes, const struct br_atlas_design *d,
                                      const struct br_atlas_horizon_sample *samples, int n,
                                      struct br_error *err);
/* The checkpoint atlas.ckpt.RANK of finished designs (as br_checkpoint_open: keyed, resumed from
 * every rank's file): a resume marks each design it reads done, its numbers and radii filled */
enum br_status br_atlas_checkpoint_open(const char *dir, int rank, const char *key, int resume,
                                        struct br_atlas_design *d, double *radius,
                                        int64_t count, int rays, int *loaded,
                                        struct br_checkpoint **out, struct br_error *err);
enum br_status br_atlas_checkpoint_append(struct br_checkpoint *c, int64_t index,
                                          const struct br_atlas_design *d, const double *radius,
                                          int rays, struct br_error *err);

/* An adaptive map's files: domain.csv as br_write_domain's with a column `source` (run, filled,
 * checked), adaptive_samples.csv (a row per sampled point: "fill" - the filled class before, the
 * run's after - or "horizon" - bounded at the final time, and at twice it; the run's end) and
 * with `plot` domain.png, titled with the runs, the fill's check and the horizon's changes. */
enum br_status br_write_domain_adaptive(const char *dir, const struct br_sweep_axis *axes,
                                        const struct br_domain_point *pts,
                                        const unsigned char *source, int64_t count,
                                        double final_time, const struct br_adaptive_result *res,
                                        int plot, struct br_error *err);

#ifdef __cplusplus
}
#endif

#endif
