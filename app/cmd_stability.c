/* beamrider linearize, floquet and sweep: linear stability (the memo's execution mode 3) */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

static const char linearize_help[] =
    "usage: beamrider linearize [CASE_DIR] [--out DIR] [--form raw|tangent|both]\n"
    "                           [--set NAME=VALUE]... [--case NAME] [--memo-numerics] [--quiet]\n"
    "\n"
    "Trims the vehicle (levitation power at the null state), forms the Jacobian by central\n"
    "differences at the case's \"Inputs for linearization\" state and prints its eigenvalues:\n"
    "real part (1/s), imaginary part (rad/s), frequency (Hz), damping ratio, the mode (free\n"
    "rotation, hopping, pendulum-yo-yo, hinge, slider; in the raw form also quaternion norm and\n"
    "locked hinge) and the verdict (unstable / neutrally stable / damped) with the tolerance\n"
    "used. Two forms: raw, the memo's state vector with the quaternion's four components and\n"
    "both hinge angles and rates even when locked (17 states, 19 with a free slider: one\n"
    "spurious zero from the quaternion and one per locked hinge coordinate), and tangent, with\n"
    "the attitude as a rotation vector and free joints only (12, 16 or 18 states). Writes\n"
    "eig_data.m (MATLAB/Octave: A is the raw form, A_tangent the other) and eigenvalues.csv.\n"
    "\n"
    "With spin the null state is not an equilibrium and the Jacobian's eigenvalues depend on\n"
    "the coordinates; they are shown, labelled as instantaneous, and the verdict comes from\n"
    "the Floquet multipliers over two spin periods (see 'beamrider floquet').\n"
    "\n"
    "options:\n"
    "  --form FORM         raw, tangent or both (default): which eigenvalues to print\n"
    CLI_CASE_OPTIONS
    "\n"
    "Exit status: 0 done (whatever the verdict), 1 a file could not be written, 2 bad input,\n"
    "3 the equations became non-finite.\n";

static const char floquet_help[] =
    "usage: beamrider floquet [CASE_DIR] [--period T] [--out DIR] [--set NAME=VALUE]...\n"
    "                         [--case NAME] [--memo-numerics] [--quiet]\n"
    "\n"
    "Floquet multipliers mu of the linearised flow from \"Inputs for linearization\": the\n"
    "monodromy matrix over two spin periods (the quaternion changes sign after one turn), by\n"
    "central differences of the nonlinear flow in tangent coordinates (12, 16 or 18 states).\n"
    "|mu| > 1 is\n"
    "unstable. Without spin the period is --period (default 2 s), and mu = exp(lambda T)\n"
    "relates the multipliers to the Jacobian's eigenvalues. Writes eigenvalues.csv.\n"
    "\n"
    "options:\n"
    "  --period T          the time the monodromy spans, s (default: two spin periods, or\n"
    "                      2 s without spin)\n"
    CLI_CASE_OPTIONS;

static const char sweep_help[] =
    "usage: beamrider sweep [CASE_DIR] --param NAME --from A --to B --step S\n"
    "                       [--param NAME2 --from A2 --to B2 --step S2] [--out DIR]\n"
    "                       [--threads N] [--form tangent|raw] [--no-plot] [--set ...]\n"
    "                       [--case NAME] [--memo-numerics]\n"
    "\n"
    "Re-trims and linearises at every value of one parameter (any name of 'beamrider help\n"
    "params'), or on a grid of two. Writes sweep.csv (every eigenvalue's real and imaginary\n"
    "part, the power, the verdict; the Floquet verdict too when the case spins) and\n"
    "sweep.png (the memo's two panels: real parts, and |imaginary parts|, against the\n"
    "parameter; a map of the growth rate for two parameters, Floquet's where the point\n"
    "spins: --param spin ... --param height ... maps spin against shape). Prints the neutrally\n"
    "stable ranges. Points run in parallel (OpenMP, --threads or OMP_NUM_THREADS); the results do\n"
    "not depend on the number of threads. Ctrl-C keeps the finished points.\n"
    "\n"
    "options:\n"
    "  --param NAME        a parameter to sweep; a second --param makes a 2-D grid\n"
    "  --from A --to B --step S\n"
    "                      the values of the --param before them: A, A + S, ... up to B\n"
    "  --threads N         threads (default: OMP_NUM_THREADS, or every core)\n"
    "  --form FORM         tangent (default) or raw: the Jacobian's coordinates\n"
    "  --no-plot           no sweep.gp and sweep.png\n"
    CLI_CASE_OPTIONS
    "\n"
    "Exit status: 0 done (a point without a result is a result), 1 a file could not be\n"
    "written, 2 bad input, 130 interrupted (finished points written).\n";

static volatile sig_atomic_t interrupted;
static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static void print_modes(const struct br_stability *st, int floquet)
{
    if (floquet)
        printf("   #      Re(mu)        Im(mu)        |mu|        f (Hz)   mode\n");
    else
        printf("   #        Re (1/s)       Im (rad/s)      f (Hz)      zeta   mode\n");
    for (int k = 0; k < st->n; k++) {
        const struct br_mode *md = &st->mode[k];
        if (floquet)
            printf("  %2d  %+12.8f  %+12.8f  %11.8f  %8.5f   %s\n", k + 1, md->re, md->im,
                   hypot(md->re, md->im), md->freq / (2 * M_PI), br_mode_kind_name(md->kind));
        else
            printf("  %2d  %+14.6e  %+14.8f  %10.6f  %8.5f   %s\n", k + 1, md->re, md->im,
                   md->freq / (2 * M_PI), md->damping_ratio, br_mode_kind_name(md->kind));
    }
}

/* a faceted reflector's verdict at a second resolution and with smooth normals */
static int print_resolution(const struct br_params *p)
{
    struct br_resolution r;
    struct br_error err = {0};
    if (br_stability_resolution(p, &r, &err)) {
        cli_report(&err);
        return cli_exit_code(err.status);
    }
    if (!r.applies) return EXIT_OK;
    printf("mesh resolution: %s (largest growth %.3e 1/s, imbalance %.2g) with the facets split "
           "in four %d times; %s (%.3e, %.2g) split once more; %s (%.3e, %.2g) on the smooth "
           "surface through the vertices (Phong's, mesh_normals=smooth)\n",
           br_verdict_name(r.verdict[0]), r.growth[0], r.imbalance[0], r.level,
           br_verdict_name(r.verdict[1]), r.growth[1], r.imbalance[1],
           br_verdict_name(r.verdict[2]), r.growth[2], r.imbalance[2]);
    if (!strcmp(r.decided, "the quadrature"))
        printf("  the verdict is decided by the quadrature, not the design: the growth rate is "
               "within its error, about %.2g 1/s, of the tolerance %.2g 1/s (or the state "
               "balances at one split and not the other); set mesh_subdivision=%d or more "
               "(each split takes four times the work), or, where the facets approximate a "
               "curved sail, mesh_normals=smooth (%s there)\n",
               r.quadrature_error, r.tolerance, r.level + 2, br_verdict_name(r.verdict[2]));
    else if (!strcmp(r.decided, "the faceting"))
        printf("  the verdict is decided by the faceting: the facets' flat normals give it, the "
               "smooth surface through their vertices does not (if the facets are the design, "
               "this is its verdict; if they approximate a curved sail, mesh it finer or take "
               "mesh_normals=smooth)\n");
    else
        printf("  the verdict holds split once more (the growth rate's quadrature error about "
               "%.2g 1/s) and with smooth normals: the design decides it\n",
               r.quadrature_error);
    return EXIT_OK;
}

static void print_verdict(const char *what, const struct br_stability *st, int floquet)
{
    if (floquet)
        printf("%s: %s (||mu| - 1| <= %.1e counts as 1; structural modes %.1e; largest growth "
               "%.3e 1/s)\n",
               what, br_verdict_name(st->verdict), st->tolerance, st->zero_tolerance,
               st->max_growth);
    else
        printf("%s: %s (|Re| <= %.2e 1/s counts as zero; structural zeros %.2e; largest Re of "
               "a mode %.3e 1/s)\n",
               what, br_verdict_name(st->verdict), st->tolerance, st->zero_tolerance,
               st->max_growth);
    if (st->verdict == BR_NO_VERDICT)
        printf("  the state is not an equilibrium: %s, %.3g of the scale (%.0e taken for "
               "balance), so its %s decide nothing; linearize at an equilibrium (attitudes are "
               "taken from the beam's axis) or simulate from the state\n",
               st->imbalance_what, st->imbalance, BR_EQUILIBRIUM_TOLERANCE,
               floquet ? "multipliers" : "eigenvalues");
}

struct common {
    struct cli_case c;
    const char *out; /* --out */
    int quiet;
    struct cli_run run;
};

/* options every stability command shares; returns 1 if handled */
static int common_option(struct common *o, int opt, const char *arg)
{
    int used = cli_common_option(&o->c, opt, arg);
    if (used) return used;
    if (opt == 'o') o->out = arg;
    else if (opt == 'q') o->quiet = 1;
    else return 0;
    return 1;
}

static int finish_args(struct common *o, int argc, char **argv, const char *cmd)
{
    if (optind < argc) o->c.dir = argv[optind++];
    if (optind < argc || (o->c.dir && o->c.builtin)) {
        fprintf(stderr, "beamrider %s: give at most one CASE_DIR, or --case (see --help)\n", cmd);
        return EXIT_BAD_INPUT;
    }
    return EXIT_OK;
}

/* the case, then the run's directory (which its title names) */
static int load_case(struct common *o, int argc, char **argv, const char *cmd)
{
    int rc = cli_load(&o->c);
    if (!rc) cli_run_init(&o->run, cmd, argc, argv, &o->c, o->out);
    return rc;
}

/* the case, its model, and the state at "Inputs for linearization" */
static int load_linearization(struct common *o, int argc, char **argv, const char *cmd,
                              struct br_model **m, struct br_state *s)
{
    int rc = finish_args(o, argc, argv, cmd);
    if (!rc) rc = load_case(o, argc, argv, cmd);
    if (!rc) rc = cli_model(&o->c, m);
    if (!rc) br_state_from_initial(*m, &o->c.p.linearization, s);
    return rc;
}

int cmd_linearize(int argc, char **argv)
{
    static const struct option opts[] = {
        {"out", required_argument, 0, 'o'}, {"set", required_argument, 0, 's'},
        {"case", required_argument, 0, 'c'}, {"memo-numerics", no_argument, 0, 'M'}, {"name", required_argument, 0, CLI_OPT_NAME}, {"format", required_argument, 0, CLI_OPT_FORMAT}, {"form", required_argument, 0, 'f'},
        {"quiet", no_argument, 0, 'q'},     {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    struct common o = {0};
    int forms = 3, opt; /* bit 0 raw, bit 1 tangent */
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:s:c:f:qh", opts, NULL)) != -1) {
        int used = common_option(&o, opt, optarg);
        if (used < 0) return EXIT_BAD_INPUT;
        if (used) continue;
        if (opt == 'f') {
            forms = !strcmp(optarg, "raw") ? 1 : !strcmp(optarg, "tangent") ? 2
                    : !strcmp(optarg, "both") ? 3 : 0;
            if (!forms) {
                fprintf(stderr, "beamrider linearize: --form raw, tangent or both\n");
                return EXIT_BAD_INPUT;
            }
        } else if (opt == 'h') {
            fputs(linearize_help, stdout);
            return EXIT_OK;
        } else {
            fputs(linearize_help, stderr);
            return EXIT_BAD_INPUT;
        }
    }
    struct br_model *m = NULL;
    struct br_state s;
    int rc = load_linearization(&o, argc, argv, "linearize", &m, &s);
    if (rc) goto free_model;
    struct br_error err = {0};
    struct br_stability raw, tan, flo;
    double A_raw[BR_STATE_MAX * BR_STATE_MAX], A_tan[BR_STATE_MAX * BR_STATE_MAX];
    int n_raw = br_model_jacobian_size(m, BR_JACOBIAN_RAW);
    int n_tan = br_model_jacobian_size(m, BR_JACOBIAN_TANGENT);
    double spin = s.x[BR_X_RATE + 2];
    double shape_re[BR_STATE_MAX * BR_STATE_MAX], shape_im[BR_STATE_MAX * BR_STATE_MAX];
    struct br_stability shaped;
    if (br_stability_eigen(m, &s, BR_JACOBIAN_RAW, A_raw, &raw, &err) ||
        br_stability_eigen(m, &s, BR_JACOBIAN_TANGENT, A_tan, &tan, &err) ||
        br_stability_shapes(m, &s, &shaped, shape_re, shape_im, &err) ||
        (spin != 0 && br_stability_floquet(m, &s, br_floquet_period(spin, 0), &flo, &err))) {
        cli_report(&err);
        rc = cli_exit_code(err.status);
        goto free_model;
    }
    printf("beamrider linearize: %s\n", cli_title(&o.c));
    printf("%s power %.4f MW; Jacobian at \"Inputs for linearization\" (spin %g deg/s)\n",
           o.c.p.power_trim ? "levitation" : "transmitted (fixed)", br_model_power(m) * 1e-6,
           o.c.p.linearization.rate_deg_s[2]);
    cli_echo_beam(stdout, m);
    const char *inst = spin != 0 ? " - instantaneous: NOT a stability test with spin" : "";
    if (forms & 2) {
        printf("\neigenvalues, tangent form (%d states, attitude as a rotation vector)%s:\n", n_tan,
               inst);
        print_modes(&tan, 0);
        if (!spin) print_verdict("verdict", &tan, 0);
        /* what each mode moves (eigenvectors.csv has the shapes) */
        printf("\nmode shapes, tangent form (the coordinates that move: amplitude relative to "
               "the largest, lengths in reflector radii; phase):\n");
        for (int k = 0; k < shaped.n; k++) {
            char words[512];
            br_mode_describe(m, shape_re + k * shaped.n, shape_im + k * shaped.n, words,
                             sizeof words);
            printf("  %2d  %-16s %s\n", k + 1, br_mode_kind_name(shaped.mode[k].kind), words);
        }
    }
    if (forms & 1) {
        printf("\neigenvalues, raw form (%d states, the memo's; the quaternion norm and each "
               "locked hinge coordinate give a spurious zero)%s:\n",
               n_raw, inst);
        print_modes(&raw, 0);
        if (!spin) print_verdict("verdict (raw form)", &raw, 0);
    }
    if (spin != 0) {
        printf("\nFloquet multipliers over two spin periods (%.6g s), tangent form:\n", flo.period);
        print_modes(&flo, 1);
        print_verdict("verdict (Floquet)", &flo, 1);
    }
    printf("\n");
    cli_bounce_share(stdout, "the linearisation state", tan.strikes_again, o.c.p.bounces);
    if ((rc = print_resolution(&o.c.p))) goto free_model;
    if (cli_run_start(&o.run)) {
        rc = EXIT_FAILURE_IO;
        goto free_model;
    }
    const struct br_stability *results[3] = {&tan, &raw, &flo};
    const char *labels[3] = {spin ? "tangent_instantaneous" : "tangent",
                             spin ? "raw_instantaneous" : "raw", "floquet"};
    if (br_write_eig_data(o.run.out, A_raw, n_raw, A_tan, n_tan, m, &shaped, shape_re, shape_im,
                          &err) ||
        br_write_modes_csv(o.run.out, results, labels, spin ? 3 : 2, &err) ||
        br_write_mode_shapes(o.run.out, m, &shaped, shape_re, shape_im, &err)) {
        cli_report(&err);
        rc = EXIT_FAILURE_IO;
        goto free_model;
    }
    struct br_params used;
    rc = cli_run_finish(&o.run, &o.c, cli_used(m, &used),
                        br_verdict_name(spin ? flo.verdict : tan.verdict), rc);
    if (!o.quiet && !rc)
        printf("\nwrote %s/eig_data.m, eigenvalues.csv, eigenvectors.csv and modes.txt\n",
               o.run.dir);
free_model:
    rc = cli_run_finish(&o.run, &o.c, NULL, NULL, rc); /* (a failed run: its stage goes) */
    br_model_free(m);
    cli_case_free(&o.c);
    return rc;
}

int cmd_floquet(int argc, char **argv)
{
    static const struct option opts[] = {
        {"out", required_argument, 0, 'o'}, {"set", required_argument, 0, 's'},
        {"case", required_argument, 0, 'c'}, {"memo-numerics", no_argument, 0, 'M'}, {"name", required_argument, 0, CLI_OPT_NAME}, {"format", required_argument, 0, CLI_OPT_FORMAT}, {"period", required_argument, 0, 'p'},
        {"quiet", no_argument, 0, 'q'},     {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    struct common o = {0};
    double period = 0;
    int opt;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:s:c:p:qh", opts, NULL)) != -1) {
        int used = common_option(&o, opt, optarg);
        if (used < 0) return EXIT_BAD_INPUT;
        if (used) continue;
        if (opt == 'p') {
            char *end;
            period = strtod(optarg, &end);
            if (*end || !(period > 0)) {
                fprintf(stderr, "beamrider floquet: --period: a positive time in s\n");
                return EXIT_BAD_INPUT;
            }
        } else if (opt == 'h') {
            fputs(floquet_help, stdout);
            return EXIT_OK;
        } else {
            fputs(floquet_help, stderr);
            return EXIT_BAD_INPUT;
        }
    }
    struct br_model *m = NULL;
    struct br_state s;
    int rc = load_linearization(&o, argc, argv, "floquet", &m, &s);
    if (rc) goto free_model;
    double spin = s.x[BR_X_RATE + 2];
    int period_given = period > 0;
    if (!period) period = br_floquet_period(spin, 2.0);
    struct br_error err = {0};
    struct br_stability flo;
    if (br_stability_floquet(m, &s, period, &flo, &err)) {
        cli_report(&err);
        rc = cli_exit_code(err.status);
        goto free_model;
    }
    int given = period_given;
    printf("beamrider floquet: %s\nFloquet multipliers over %.6g s (%s), tangent form:\n",
           cli_title(&o.c), period,
           given ? "--period" : spin ? "two spin periods" : "no spin: the default 2 s");
    print_modes(&flo, 1);
    print_verdict("verdict", &flo, 1);
    cli_bounce_share(stdout, "the start of the reference motion", flo.strikes_again,
                     o.c.p.bounces);
    if (!period_given && (rc = print_resolution(&o.c.p))) goto free_model;
    const struct br_stability *results[1] = {&flo};
    const char *labels[1] = {"floquet"};
    if (cli_run_start(&o.run) || br_write_modes_csv(o.run.out, results, labels, 1, &err)) {
        if (err.message[0]) cli_report(&err);
        rc = EXIT_FAILURE_IO;
    } else {
        struct br_params used;
        rc = cli_run_finish(&o.run, &o.c, cli_used(m, &used), br_verdict_name(flo.verdict), rc);
        if (!o.quiet && !rc) printf("wrote %s/eigenvalues.csv\n", o.run.dir);
    }
free_model:
    rc = cli_run_finish(&o.run, &o.c, NULL, NULL, rc); /* (a failed run: its stage goes) */
    br_model_free(m);
    cli_case_free(&o.c);
    return rc;
}

static int parse_number(const char *opt, const char *arg, double *out)
{
    char *end;
    *out = strtod(arg, &end);
    if (end == arg || *end || !isfinite(*out)) {
        fprintf(stderr, "beamrider sweep: %s: '%s' is not a number\n", opt, arg);
        return -1;
    }
    return 0;
}

static void print_ranges(const char *label, const struct br_sweep_point *pt, int n, int floquet,
                         const char *name, const char *unit)
{
    char text[1024];
    cli_stable_ranges(pt, n, floquet, text, sizeof text);
    printf("%s ranges of %s (%s): %s\n", label, name, unit, text);
}

int cmd_sweep(int argc, char **argv)
{
    static const struct option opts[] = {
        {"out", required_argument, 0, 'o'},    {"set", required_argument, 0, 's'},
        {"case", required_argument, 0, 'c'}, {"memo-numerics", no_argument, 0, 'M'}, {"format", required_argument, 0, CLI_OPT_FORMAT}, {"name", required_argument, 0, CLI_OPT_NAME},   {"param", required_argument, 0, 'P'},
        {"from", required_argument, 0, 'F'},   {"to", required_argument, 0, 'T'},
        {"step", required_argument, 0, 'S'},   {"threads", required_argument, 0, 'j'},
        {"form", required_argument, 0, 'f'},   {"no-plot", no_argument, 0, 'N'},
        {"quiet", no_argument, 0, 'q'},        {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    struct common o = {0};
    struct br_sweep_axis axes[2];
    int naxes = 0, set[2] = {0}, threads = 0, plot = 1, opt;
    enum br_jacobian_form form = BR_JACOBIAN_TANGENT;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:s:c:j:qh", opts, NULL)) != -1) {
        int used = common_option(&o, opt, optarg);
        if (used < 0) return EXIT_BAD_INPUT;
        if (used) continue;
        double v;
        switch (opt) {
        case 'P':
            if (naxes == 2) {
                fprintf(stderr, "beamrider sweep: at most two --param\n");
                return EXIT_BAD_INPUT;
            }
            if (!br_param_find(optarg)) {
                fprintf(stderr, "beamrider sweep: unknown parameter '%s' (see 'beamrider help "
                                "params')\n", optarg);
                return EXIT_BAD_INPUT;
            }
            axes[naxes++] = (struct br_sweep_axis){optarg, NAN, NAN, NAN};
            break;
        case 'F': case 'T': case 'S':
            if (!naxes) {
                fprintf(stderr, "beamrider sweep: --from, --to and --step follow a --param\n");
                return EXIT_BAD_INPUT;
            }
            if (parse_number(opt == 'F' ? "--from" : opt == 'T' ? "--to" : "--step", optarg, &v))
                return EXIT_BAD_INPUT;
            if (opt == 'F') axes[naxes - 1].from = v;
            if (opt == 'T') axes[naxes - 1].to = v;
            if (opt == 'S') axes[naxes - 1].step = v;
            set[naxes - 1] |= opt == 'F' ? 1 : opt == 'T' ? 2 : 4;
            break;
        case 'j':
            if (cli_parse_count("sweep", "--threads", optarg, 1, BR_MAX_THREADS, &threads))
                return EXIT_BAD_INPUT;
            break;
        case 'N': plot = 0; break;
        case 'f':
            if (!strcmp(optarg, "raw")) form = BR_JACOBIAN_RAW;
            else if (strcmp(optarg, "tangent")) {
                fprintf(stderr, "beamrider sweep: --form tangent or raw\n");
                return EXIT_BAD_INPUT;
            }
            break;
        case 'h': fputs(sweep_help, stdout); return EXIT_OK;
        default: fputs(sweep_help, stderr); return EXIT_BAD_INPUT;
        }
    }
    if (!naxes) {
        fputs(sweep_help, stderr);
        return EXIT_BAD_INPUT;
    }
    for (int a = 0; a < naxes; a++)
        if (set[a] != 7 || !(axes[a].step > 0) || axes[a].to < axes[a].from) {
            fprintf(stderr, "beamrider sweep: --param %s needs --from A --to B --step S with "
                            "A <= B and S > 0\n", axes[a].name);
            return EXIT_BAD_INPUT;
        }
    int rc = finish_args(&o, argc, argv, "sweep");
    if (rc) return rc;
    if ((rc = load_case(&o, argc, argv, "sweep"))) goto done;
    {
        struct br_model *m = NULL; /* the base case must be valid on its own */
        if ((rc = cli_model(&o.c, &m))) goto done;
        br_model_free(m);
    }
    int64_t count;
    struct br_error cerr = {0};
    if (br_grid_count(axes, naxes, sizeof(struct br_sweep_point), &count, &cerr)) {
        fprintf(stderr, "beamrider sweep: %s\n", cerr.message);
        rc = EXIT_BAD_INPUT;
        goto done;
    }
    int total = (int)count; /* (the limit keeps it well inside an int) */
    struct br_sweep_point *pts = calloc((size_t)total, sizeof *pts);
    if (!pts) {
        fprintf(stderr, "beamrider sweep: no memory for %d points\n", total);
        rc = EXIT_FAILURE_IO;
        goto done;
    }
    br_set_threads(threads);
    struct cli_signals old_signals;
    cli_signals_catch(&old_signals, on_signal);
    struct cli_progress pg;
    cli_progress_start(&pg, "sweep", o.quiet);
    struct br_error err = {0};
    struct br_hooks hooks = cli_hooks(&pg, &interrupted);
    enum br_status st = br_sweep_run(&o.c.p, axes, naxes, form, pts, &hooks, &err);
    cli_progress_end(&pg);
    if (st && st != BR_INTERRUPTED) {
        cli_report(&err);
        rc = cli_exit_code(st);
        goto free_points;
    }
    double wall = cli_now() - pg.start;
    int finished = 0;
    for (int i = 0; i < total; i++) finished += pts[i].status != BR_INTERRUPTED;
    /* interrupted: the finished points are written all the same (the rest say so) */
    if (cli_run_start(&o.run) || br_write_sweep(o.run.out, axes, naxes, pts, total, plot, &err)) {
        if (err.message[0]) cli_report(&err);
        /* a missing figure is no reason to fail once the table is written */
        rc = err.message[0] && strstr(err.message, "gnuplot") ? EXIT_OK : EXIT_FAILURE_IO;
    }
    if (st == BR_INTERRUPTED) {
        fprintf(stderr,
                "beamrider sweep: interrupted after %d of %d points; the finished ones are in "
                "%s/sweep.csv (the others' status says interrupted)\n",
                finished, total, o.run.dir);
        if (!rc) rc = EXIT_INTERRUPTED;
    }
    const struct br_param_info *info = br_param_find(axes[0].name);
    printf("beamrider sweep: %s, %d points in %.3f s\n", cli_title(&o.c), total, wall);
    if (naxes == 1) {
        int floquet = 0;
        for (int i = 0; i < total; i++) floquet |= pts[i].has_floquet;
        print_ranges(floquet ? "instantaneous-Jacobian stable" : "neutrally stable (or damped)",
                     pts, total, 0, axes[0].name, info->unit);
        if (floquet) print_ranges("Floquet stable", pts, total, 1, axes[0].name, info->unit);
    }
    /* the most reflected power that strikes again at a point's linearisation state */
    double share = 0.0;
    int at = -1;
    for (int i = 0; i < total; i++)
        if (pts[i].status == BR_OK && pts[i].eig.strikes_again > share)
            share = pts[i].eig.strikes_again, at = i;
    if (at >= 0) {
        char where[160];
        int n = snprintf(where, sizeof where, "the worst point (%s = %.6g", axes[0].name,
                         pts[at].value[0]);
        if (naxes > 1)
            n += snprintf(where + n, sizeof where - (size_t)n, ", %s = %.6g", axes[1].name,
                          pts[at].value[1]);
        snprintf(where + n, sizeof where - (size_t)n, ")");
        cli_bounce_share(stdout, where, share, o.c.p.bounces);
    }
    /* a faceted reflector: how much the verdicts rest on its facets, at the middle point */
    if (!strcmp(o.c.p.shape_kind, "mesh") && st != BR_INTERRUPTED) {
        const int mid = total / 2;
        struct br_params q = o.c.p;
        struct br_error e = {0};
        int ok = pts[mid].status == BR_OK;
        for (int a = 0; a < naxes && ok; a++)
            ok = !br_params_set_value(&q, axes[a].name, pts[mid].value[a], &e);
        if (ok) {
            printf("at the middle point (%s = %.6g", axes[0].name, pts[mid].value[0]);
            if (naxes > 1) printf(", %s = %.6g", axes[1].name, pts[mid].value[1]);
            printf("):\n");
            if ((rc = print_resolution(&q))) goto free_points;
        }
    }
    int first, failed = br_sweep_failures(pts, total, &first);
    if (failed)
        printf("%d points have no result (the status and reason columns of sweep.csv), the "
               "first: %s\n",
               failed, pts[first].reason[0] ? pts[first].reason : br_status_string(pts[first].status));
    char status[64];
    snprintf(status, sizeof status, "%d of %d points%s", finished, total,
             st == BR_INTERRUPTED ? " (interrupted)" : "");
    rc = cli_run_finish(&o.run, &o.c, &o.c.p, rc == EXIT_FAILURE_IO ? NULL : status, rc);
    if (!o.quiet && rc != EXIT_FAILURE_IO)
        printf("wrote %s/sweep.csv%s\n", o.run.dir, plot ? ", sweep.gp and sweep.png" : "");
free_points:
    rc = cli_run_finish(&o.run, &o.c, NULL, NULL, rc);
    /* (a signal while the results were written waited for them) */
    cli_signals_restore(&old_signals);
    free(pts);
done:
    cli_case_free(&o.c);
    return rc;
}
