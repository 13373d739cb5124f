/* what the subcommands share: loading a case, reporting errors, exit statuses */
#ifndef BR_CLI_H
#define BR_CLI_H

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

/* a case: from a directory, a built-in name, and --set overrides */
struct cli_case {
    const char *dir;       /* NULL: built-in */
    const char *builtin;   /* built-in case name when dir is NULL */
    const char *sets[CLI_MAX_SETS];
    int nsets;
    int memo_numerics;     /* --memo-numerics */
    struct br_params p;
    struct br_provenance *pv;
};

/* common options; returns 1 if `opt` was one of them (and consumed `arg`), 0 if not,
 * -1 after printing a usage error */
int cli_common_option(struct cli_case *c, int opt, const char *arg);

/* read the case (directory or built-in) and apply --set; prints the error, returns exit code */
int cli_load(struct cli_case *c);
/* build the model; prints the error, returns exit code */
int cli_model(struct cli_case *c, struct br_model **m);
void cli_case_free(struct cli_case *c);

/* "file:line: field: message" on stderr */
void cli_report(const struct br_error *err);
int cli_exit_code(enum br_status s);

/* the echo of inputs: every parameter of the table with its value and unit */
void cli_echo_params(FILE *fp, const struct br_params *p);
/* the joints' physical spring and dashpot constants */
void cli_echo_joints(FILE *fp, const struct br_model *m);
/* the parameter table as help text */
void cli_help_params(FILE *fp);

/* make a directory and its parents; returns 0 or prints an error and returns -1 */
int cli_mkdirs(const char *dir);

double cli_now(void);

/* progress on stderr for long work: from the first second on, at most twice a second on a
 * terminal (one line rewritten) and every ten seconds otherwise (a line each), with an estimate
 * of the time left when `total` is known (> 0); quiet: never */
struct cli_progress {
    double start, last;
    int quiet, shown;
};
void cli_progress_start(struct cli_progress *pg, int quiet);
void cli_progress_show(struct cli_progress *pg, const char *what, double done, double total,
                       const char *unit);
/* end the progress line, if one was shown */
void cli_progress_end(struct cli_progress *pg);

/* the ranges of a 1-D sweep's parameter where no mode grows: \"0.212 to 0.226, ...\" */
void cli_stable_ranges(const struct br_sweep_point *pt, int n, int floquet, char *out,
                       size_t size);

#endif
