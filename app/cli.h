/* what the subcommands share: loading a case, reporting errors, exit statuses */
#ifndef BR_CLI_H
#define BR_CLI_H

#include <signal.h>
#include <stdio.h>

#include "beamrider.h"

/* exit statuses */
enum {
    EXIT_OK = 0,
    EXIT_FAILURE_IO = 1,  /* a file could not be written, an internal failure */
    EXIT_BAD_INPUT = 2,   /* usage or input error: nothing was written */
    EXIT_PHYSICAL = 3,    /* the run ended on a physical outcome (fell over, ...) */
    EXIT_INTERRUPTED = 130
};

enum { CLI_MAX_SETS = 128 };
/* the long options without a letter that cli_common_option takes */
enum { CLI_OPT_FORMAT = 1001, CLI_OPT_NAME };

/* the options every command that runs a case takes, for the help texts */
#define CLI_CASE_OPTIONS                                                                        \
    "  CASE_DIR            a case directory (the memo's param_inputs, param_sim, param_ic);\n" \
    "                      without it, the built-in case of --case\n"                            \
    "  --case NAME         built-in case: fig18 (default), p-star, damped34,\n"                 \
    "                      damped34-released, damped34-slider, laser-gaussian,\n"               \
    "                      starshot\n"                                                          \
    "  --set NAME=VALUE    change one parameter; repeatable ('beamrider help params')\n"        \
    "  --memo-numerics     the memo's element grid and fixed-step RK4 (what case\n"             \
    "                      directories use anyway) instead of polar Gauss and rk8pd\n"          \
    "  --out DIR           output directory (default: CASE_DIR, or beamrider-out/COMMAND-CASE\n" \
    "                      for a built-in case); results whole or not at all, with run.json\n"  \
    "  --format LIST       figures also as pdf, svg: --format pdf,svg,png\n"             \
    "  --name TEXT         the design's name, for titles and the output directory\n"     \
    "  --quiet, -q         less output: no progress line\n"                                   \
    "  --help, -h          this text\n"

/* a case: from a directory, a built-in name, and --set overrides */
struct cli_case {
    const char *dir;       /* NULL: built-in */
    const char *builtin;   /* built-in case name when dir is NULL */
    const char *sets[CLI_MAX_SETS];
    int nsets;
    int memo_numerics;     /* --memo-numerics */
    const char *formats;   /* --format: the figure formats besides png (NULL: png alone) */
    const char *name;      /* --name: the design's name (NULL: the case files', or none) */
    char title[300];       /* what every output is titled (cli_title) */
    char slug[120];        /* the default output directory's part for a design ("" none) */
    char label[256];       /* the case as titles name it: dir as typed, "." as its folder's name */
    struct br_params p;
    struct br_provenance *pv;
    int accelerates;       /* 1: the acceleration run (the laser's limits and ramp are its) */
};

/* common options; returns 1 if `opt` was one of them (and consumed `arg`), 0 if not,
 * -1 after printing a usage error */
int cli_common_option(struct cli_case *c, int opt, const char *arg);

/* read the case (directory or built-in) and apply --set; prints the error, returns exit code */
int cli_load(struct cli_case *c);
/* build the model; prints the error, returns exit code */
int cli_model(struct cli_case *c, struct br_model **m);
void cli_case_free(struct cli_case *c);
/* the case directory, or the built-in case's name */
const char *cli_case_name(const struct cli_case *c);
/* what the outputs are titled: the design's name (--name, or the case files' name), or the case
 * and what --set changed from it ("fig18 with span=0.3, height=0.08") */
const char *cli_title(const struct cli_case *c);
/* the title as a console heading: "built-in case fig18 with span=0.3", "case mydir", or a name
 * with the case it was made from, "Light sail A (built-in case fig18)" */
const char *cli_heading(const struct cli_case *c, char *buf, size_t size);

/* a whole number from lo to hi for an option ("--threads 4"); prints the error, returns -1 */
int cli_parse_count(const char *cmd, const char *option, const char *arg, long lo, long hi,
                    int *out);

/* the candidate nearest to a misspelt word, or NULL when none is near */
const char *cli_nearest(const char *word, const char *const *candidates, int n);

/* "file:line: field: message" on stderr */
void cli_report(const struct br_error *err);
int cli_exit_code(enum br_status s);
/* an input error, located in the case files, naming the --set options that changed inputs */
void cli_report_input(const struct cli_case *c, struct br_error *err);

/* the echo of inputs: every parameter of the table with its value and unit (all = 0: the
 * beam, optics and frame beyond the memo only where they differ from the defaults) */
void cli_echo_params(FILE *fp, const struct br_params *p, int all, const struct cli_case *c);
/* the text the last --set NAME=... gave (NULL: none) */
const char *cli_set_text(const struct cli_case *c, const char *name);
/* `value` (in the table's unit) in the unit its --set gave it in, "20 GW"; 0 when it was given
 * without one (or not at all) */
int cli_format_given(const struct cli_case *c, const char *name, double value, char *buf,
                     size_t size);
/* the joints' physical spring and dashpot constants */
void cli_echo_joints(FILE *fp, const struct br_model *m);
/* the parameter table as help text */
void cli_help_params(FILE *fp);
/* the shape kinds, one line each */
void cli_help_shapes(FILE *fp);
/* the beam and frame beyond the memo, one line (nothing for the memo's) */
void cli_echo_beam(FILE *fp, const struct br_model *m);
/* the beam kinds, one line each */
void cli_help_beams(FILE *fp);
/* the optics' parameters, the built-in cases, the units values may carry */
void cli_help_optics(FILE *fp);
void cli_help_cases(FILE *fp);
void cli_help_units(FILE *fp);

/* make a directory and its parents; returns 0 or prints an error and returns -1 */
int cli_mkdirs(const char *dir);

/* one command's run into an output directory: its files are written into a stage inside the
 * directory and moved in together at the end (whole or not at all), with run.json */
struct cli_run {
    const char *command;
    int argc;
    char **argv;
    double start;      /* seconds since the epoch */
    char dir[1024];    /* the output directory */
    const char *out;   /* where the files are written while the run goes: the stage */
    struct br_output_stage *stage;
    char results[2048]; /* run.json's "results": JSON members, "" for none */
    const char *formats; /* the figure formats besides png (--format; NULL: png alone) */
};
/* the output directory: `out` if given, else the case directory (where the memo's program
 * wrote), else beamrider-out/COMMAND-CASE for a built-in case */
void cli_run_init(struct cli_run *r, const char *command, int argc, char **argv,
                  const struct cli_case *c, const char *out);
/* make the directory, remove what killed runs left there, open the stage; prints the error,
 * returns -1 */
int cli_run_start(struct cli_run *r);
/* the run is done: without a status (a failed run) its files are dropped (the directory keeps
 * what it had), otherwise they are moved in and run.json records the run, `used` the
 * parameters as used (NULL: the case's). Returns the exit code, EXIT_FAILURE_IO when the move
 * or the record failed. Safe to call when the run never started. */
/* the parameters a model's runs used, for the run record: its inputs with the bounds as the
 * model resolved them, in buf */
const struct br_params *cli_used(const struct br_model *m, struct br_params *buf);
int cli_run_finish(struct cli_run *r, const struct cli_case *c, const struct br_params *used,
                   const char *status, int exit_code);

double cli_now(void);
/* a length in the unit that suits it: "27.3 cm", "1.2 m", "350 um" */
const char *cli_length(double metres, char *buf, size_t size);

/* SIGINT and SIGTERM call `handler` (which raises the command's interrupted flag) until
 * cli_signals_restore puts back what was there */
struct cli_signals {
    struct sigaction sigint, sigterm;
};
void cli_signals_catch(struct cli_signals *old, void (*handler)(int));
void cli_signals_restore(const struct cli_signals *old);

/* progress on stderr for long work: from the first second on, at most twice a second on a
 * terminal (one line rewritten) and every ten seconds otherwise (a line each), with an estimate
 * of the time left when `total` is known (> 0); quiet: never */
struct cli_progress {
    const char *what; /* the line's label: the command */
    double start, last;
    int quiet, shown, tty;
};
void cli_progress_start(struct cli_progress *pg, const char *what, int quiet);
/* end the progress line, if one was shown */
void cli_progress_end(struct cli_progress *pg);

/* the library's hooks as the command line answers them: progress on pg's line, warnings as
 * "beamrider: warning: ..." on standard error, `cancel` (the signal handler's flag) */
struct br_hooks cli_hooks(struct cli_progress *pg, const volatile sig_atomic_t *cancel);

/* the single-bounce measurement of a run in words: the share of the reflected power that
 * strikes the reflector again and whether it matters (or that the run traced it: bounces > 1) */
void cli_bounce_report(FILE *fp, const struct br_sim_report *r, int bounces);
/* the share of the reflected power that strikes the reflector again at one state (`where`,
 * "the linearisation state"), and what it means for the force of a model with `bounces` hits */
void cli_bounce_share(FILE *fp, const char *where, double share, int bounces);

/* an acceleration run's rows kept for br_write_flight */
struct cli_flight_rows {
    struct br_flight_row *row;
    long n, cap;
    int failed; /* no memory for a row: the run was stopped */
};
/* room for one more row, zeroed (NULL, failed set, when there is no memory) */
struct br_flight_row *cli_flight_row_add(struct cli_flight_rows *r);
/* a br_flight_observer's sample: the sample kept as a row (ctx a struct cli_flight_rows) */
int cli_flight_take(void *ctx, const struct br_model *m, const struct br_flight_sample *s);

/* the ranges of a 1-D sweep's parameter where no mode grows: \"0.212 to 0.226, ...\" */
void cli_stable_ranges(const struct br_sweep_point *pt, int n, int floquet, char *out,
                       size_t size);

#endif
