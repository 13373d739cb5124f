/* beamrider boundary, domain and overlay: the domain of stability (the memo's execution mode 2,
 * and complete maps). Under mpirun (Open MPI) the map's points and rays are shared by ranks. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"

#ifdef BR_WITH_MPI
#include <mpi.h>
#endif

static const char boundary_help[] =
    "usage: beamrider boundary [CASE_DIR] [--out DIR] [--resume] [--threads N] [--no-plot]\n"
    "                          [--set NAME=VALUE]... [--case NAME] [--memo-numerics] [--quiet]\n"
    "\n"
    "The memo's boundary search (its execution mode 2). From \"Initial value (x,y)\" of the\n"
    "case's \"Inputs for stability analysis\", x steps by the x increment along the X axis until\n"
    "the motion changes (outwards from a bounded start, inwards from an unbounded one), giving\n"
    "(x*, 0); then for y = dy, 2 dy, ... the search starts from the previous row's x* and\n"
    "steps in or out to the row's boundary,\n"
    "until x* reaches 0. Every point is a full run from \"Reflector Initial State\" with that\n"
    "(x, y) offset; a run is bounded when it reaches the final time within bound_radius,\n"
    "bound_height and bound_tilt (defaults for searches: max(a, b), D/2, 45 deg). Writes\n"
    "bnd_data.m (bndry, and bndry_full reflected into all quadrants when the case is\n"
    "symmetric), boundary.csv, boundary.png and domain.html (every run's start and outcome,\n"
    "with two runs animated). Finished runs go to a checkpoint as they end;\n"
    "--resume continues an interrupted search without repeating them.\n"
    "\n"
    "options:\n"
    "  --resume            continue from the checkpoint of an interrupted search\n"
    "  --threads N         threads (1 to 1024; default OMP_NUM_THREADS or every core): while\n"
    "                      one makes the run the search needs, others run ahead on a guess\n"
    "  --no-plot           no boundary.png\n"
    "  --animate X,Y       animate the run from this start in domain.html (repeatable, up\n"
    "                      to 16; default: the unbounded start nearest the origin and the\n"
    "                      bounded start nearest it)\n"
    "  --no-page           no domain.html\n"
    CLI_CASE_OPTIONS
    "\n"
    "Exit status: 0 done, 1 a file could not be written, 2 bad input, 130 interrupted\n"
    "(SIGINT or SIGTERM; the checkpoint keeps the finished runs).\n";

static const char domain_help[] =
    "usage: beamrider domain [CASE_DIR] [--axis NAME=FROM:TO:STEP]... [--rays K]\n"
    "                        [--ray-tol METRES] [--adaptive [--coarse N] [--check N]\n"
    "                        [--horizon N] [--seed N]] [--out DIR] [--resume] [--threads N] [--fast]\n"
    "                        [--no-plot] [--set NAME=VALUE]... [--case NAME] [--memo-numerics]\n"
    "                        [--quiet]\n"
    "\n"
    "A complete map of the domain of stability: a run from \"Reflector Initial State\" at every\n"
    "point of a grid of one to three initial-state parameters (x0, y0, z0, vx0, vy0, vz0,\n"
    "roll0, pitch0, yaw0, wx0, wy0, wz0, spin; default: x0 and y0 over +-bound_radius, 21\n"
    "values), each classified bounded or by the criterion that ended it (see 'boundary\n"
    "--help'). With --rays K the boundary is also found along K rays from the origin of the\n"
    "(x0, y0) plane, bracketed at the grid step and bisected to --ray-tol (default step / 64),\n"
    "so that its resolution is not the grid's. Writes domain.csv, rays.csv (with --rays)\n"
    "and, for two axes, domain.png and domain.html (the map with each start's outcome on\n"
    "hover and chosen starts' runs animated beside it). --fast uses polar Gauss 6 x 24 and\n"
    "tolerance 1e-8. Points run in parallel on threads (OpenMP) and, under mpirun, on ranks;\n"
    "the results do not depend on how many. Finished points go to a checkpoint as they end;\n"
    "--resume continues an interrupted map.\n"
    "\n"
    "options:\n"
    "  --axis NAME=FROM:TO:STEP\n"
    "                      one axis of the grid, an initial-state parameter (up to three)\n"
    "  --rays K            also bisect the boundary along K rays (1 to 100000)\n"
    "  --ray-tol METRES    the rays' bisection tolerance (default: the grid step / 64)\n"
    "  --fast              polar Gauss 6 x 24 and rk8pd at 1e-8 (maps of many points)\n"
    "  --resume            continue from the checkpoint of an interrupted map\n"
    "  --threads N         threads (1 to 1024; default OMP_NUM_THREADS or every core)\n"
    "  --no-plot           no domain.png\n"
    "  --animate X,Y       animate the run from this start in domain.html (repeatable, up\n"
    "                      to 16; default: the unbounded start nearest the origin and the\n"
    "                      bounded start nearest it)\n"
    "  --no-page           no domain.html\n";
/* (the rest of domain's help: one string may hold 4095 characters) */
static const char domain_help_more[] =
    "  --adaptive          run only where neighbouring points differ (two axes): points every\n"
    "                      --coarse steps first, then cells split in four while the runs on\n"
    "                      their edges disagree; a cell whose edges agree is filled without a\n"
    "                      run. domain.csv gains a column source (run, filled, checked)\n"
    "  --coarse N          the first runs' spacing in grid steps, a power of two (default: the\n"
    "                      largest that leaves 16 cells along the shorter axis)\n"
    "  --check N           filled points drawn at random and run to check the fill (default\n"
    "                      1000); the map states how many were checked and how many differed\n"
    "  --horizon N         points drawn at random and run again to twice the final time\n"
    "                      (default 200): the share of the map whose outcome the horizon decides\n"
    "  --seed N            the samples' random numbers (default 1)\n"
    CLI_CASE_OPTIONS
    "\n"
    "With --adaptive the samples go to adaptive_samples.csv and their counts to the console,\n"
    "run.json and the figure's title.\n"
    "\n"
    "Exit status: 0 done, 1 a file could not be written, 2 bad input, 130 interrupted\n"
    "(SIGINT or SIGTERM; the checkpoints keep the finished points).\n";

static const char overlay_help[] =
    "usage: beamrider overlay --out DIR [--format LIST] LABEL=RESULT_DIR...\n"
    "\n"
    "Draws the boundary.csv of several boundary searches on one figure (overlay.png), like the\n"
    "memo's Figures 15 and 16.\n"
    "Exit status: 0 done, 1 a file could not be written, 2 bad usage, 130 interrupted (SIGINT\n"
    "or SIGTERM: gnuplot ended, nothing written).\n";

static volatile sig_atomic_t interrupted;
static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

struct run {
    struct cli_case c;
    const char *out; /* --out */
    struct cli_run rec; /* the output directory, its stage and run.json */
    int quiet, plot, resume, threads, fast;
    int page;                 /* domain.html */
    double chosen[16][2];     /* --animate starts */
    int nchosen;
    const char *cmd; /* "boundary" or "domain", for messages */
    int rank, ranks;
    struct cli_progress progress;
};

/* where new results go: the checkpoint takes the points */
struct hooks_ctx {
    struct br_checkpoint *ck;
    long runs; /* runs made now (not from the checkpoint) */
};

static enum br_status finished(void *ctx, const struct br_domain_point *pt, struct br_error *err)
{
    struct hooks_ctx *h = ctx;
    h->runs++;
    return br_checkpoint_append(h->ck, pt, err);
}

/* a whole number in [lo, hi] for an option, or an error naming it */
static int parse_axis(const char *text, struct br_sweep_axis *a)
{
    static char names[3][64];
    static int used;
    const char *eq = strchr(text, '=');
    if (!eq || eq == text || (size_t)(eq - text) >= sizeof names[0]) return -1;
    char *name = names[used++ % 3];
    memcpy(name, text, (size_t)(eq - text));
    name[eq - text] = '\0';
    char extra;
    if (sscanf(eq + 1, "%lf:%lf:%lf%c", &a->from, &a->to, &a->step, &extra) != 3) return -1;
    a->name = name;
    return 0;
}

/* options of both searches; returns 1 if handled, -1 on error */
static int search_option(struct run *r, int opt, const char *arg)
{
    int used = cli_common_option(&r->c, opt, arg);
    if (used) return used;
    switch (opt) {
    case 'o': r->out = arg; return 1;
    case 'q': r->quiet = 1; return 1;
    case 'N': r->plot = 0; return 1;
    case 'R': r->resume = 1; return 1;
    case 'j': return cli_parse_count(r->cmd, "--threads", arg, 1, BR_MAX_THREADS, &r->threads) ? -1 : 1;
    case 'F': r->fast = 1; return 1;
    case 'G': r->page = 0; return 1;
    case 'W': {
        char extra;
        if (r->nchosen == 16 ||
            sscanf(arg, "%lf,%lf%c", &r->chosen[r->nchosen][0], &r->chosen[r->nchosen][1], &extra) != 2 ||
            !isfinite(r->chosen[r->nchosen][0]) || !isfinite(r->chosen[r->nchosen][1])) {
            fprintf(stderr, "beamrider %s: --animate X,Y: two numbers, at most 16 starts\n", r->cmd);
            return -1;
        }
        r->nchosen++;
        return 1;
    }
    default: return 0;
    }
}

/* case, numerics, bounds and model; MPI rank */
static int prepare(struct run *r, int argc, char **argv, const char *cmd, struct br_model **m)
{
    if (optind < argc) r->c.dir = argv[optind++];
    if (optind < argc || (r->c.dir && r->c.builtin)) {
        fprintf(stderr, "beamrider %s: give at most one CASE_DIR, or --case (see --help)\n", cmd);
        return EXIT_BAD_INPUT;
    }
    int rc = cli_load(&r->c);
    if (rc) return rc;
    cli_run_init(&r->rec, cmd, argc, argv, &r->c, r->out); /* (after the load: its title) */
    if (r->fast) br_params_use_fast_numerics(&r->c.p);
    if ((rc = cli_model(&r->c, m))) return rc;
    /* the bounds as the model resolved them (they depend on the beam) */
    br_model_bounds(*m, &r->c.p.bound_radius, &r->c.p.bound_height, NULL);
    br_set_threads(r->threads);
    return EXIT_OK;
}

static int finish_checkpoint(struct br_checkpoint *ck, enum br_status st, int rc)
{
    br_checkpoint_close(ck, st == BR_OK && rc == EXIT_OK);
    return rc;
}

/* domain.html; a page that cannot be made (no three.js) is a warning, the results stand */
static void page_out(struct run *r, const struct br_model *m, struct br_domain_page *pg)
{
    struct br_error err = {0};
    char title[1200];
    snprintf(title, sizeof title, "%s: %s", cli_title(&r->c), r->cmd);
    pg->title = title;
    pg->chosen = (const double(*)[2])r->chosen;
    pg->nchosen = r->nchosen;
    pg->final_time = br_model_params(m)->final_time;
    if (br_write_domain_page(r->rec.out, m, pg, &err))
        fprintf(stderr, "beamrider: warning: no domain.html: %s\n", err.message);
}

/* the boundary search's page: every run it made (resumed ones too) and the boundary */
static void write_page(struct run *r, const struct br_model *m,
                       const struct br_domain_cache *cache, const double *bx, const double *by,
                       int n)
{
    size_t count = br_domain_cache_points(cache, NULL, 0);
    struct br_domain_point *pts = calloc(count ? count : 1, sizeof *pts);
    if (!pts) return;
    br_domain_cache_points(cache, pts, count);
    const struct br_params *p = br_model_params(m);
    struct br_domain_page pg = {0};
    pg.names[0] = "x0";
    pg.names[1] = "y0";
    pg.cell[0] = p->boundary_increment[0];
    pg.cell[1] = p->boundary_increment[1];
    pg.points = pts;
    pg.count = (long)count;
    pg.boundary_x = bx;
    pg.boundary_y = by;
    pg.nboundary = n;
    page_out(r, m, &pg);
    free(pts);
}

/* a map's page: its grid, and the boundary along the rays */
static void write_map_page(struct run *r, const struct br_model *m,
                           const struct br_sweep_axis *axes, const struct br_domain_point *pts,
                           int64_t total, const double *rays, int nrays)
{
    struct br_domain_page pg = {0};
    pg.names[0] = axes[0].name;
    pg.names[1] = axes[1].name;
    pg.cell[0] = axes[0].step;
    pg.cell[1] = axes[1].step;
    pg.points = pts;
    pg.count = (long)total;
    double *x = NULL, *y = NULL;
    int on_plane = !strcmp(axes[0].name, "x0") && !strcmp(axes[1].name, "y0");
    if (rays && nrays > 0 && on_plane) {
        x = malloc(sizeof *x * (size_t)(nrays + 1));
        y = malloc(sizeof *y * (size_t)(nrays + 1));
        int k = 0;
        for (int i = 0; x && y && i <= nrays; i++) { /* closed: the first ray again */
            double a = 2 * M_PI * (i % nrays) / nrays, rr = rays[i % nrays];
            if (isnan(rr)) continue;
            x[k] = rr * cos(a);
            y[k++] = rr * sin(a);
        }
        pg.boundary_x = x;
        pg.boundary_y = y;
        pg.nboundary = x && y ? k : 0;
    }
    page_out(r, m, &pg);
    free(x);
    free(y);
}

int cmd_boundary(int argc, char **argv)
{
    static const struct option opts[] = {
        {"out", required_argument, 0, 'o'},  {"set", required_argument, 0, 's'},
        {"case", required_argument, 0, 'c'}, {"memo-numerics", no_argument, 0, 'M'}, {"format", required_argument, 0, CLI_OPT_FORMAT}, {"name", required_argument, 0, CLI_OPT_NAME},
        {"resume", no_argument, 0, 'R'},     {"threads", required_argument, 0, 'j'},
        {"no-plot", no_argument, 0, 'N'},    {"quiet", no_argument, 0, 'q'},
        {"animate", required_argument, 0, 'W'}, {"no-page", no_argument, 0, 'G'},
        {"help", no_argument, 0, 'h'},       {0, 0, 0, 0}};
    struct run r = {0};
    r.plot = 1;
    r.page = 1;
    r.cmd = "boundary";
    int opt;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:s:c:j:qh", opts, NULL)) != -1) {
        int used = search_option(&r, opt, optarg);
        if (used < 0) return EXIT_BAD_INPUT;
        if (used) continue;
        if (opt == 'h') {
            fputs(boundary_help, stdout);
            return EXIT_OK;
        }
        fputs(boundary_help, stderr);
        return EXIT_BAD_INPUT;
    }
    struct br_model *m = NULL;
    int rc = prepare(&r, argc, argv, "boundary", &m);
    if (rc) goto done;
    struct br_error err = {0};
    enum { MAX = 4096 };
    if (br_boundary_check(m, MAX, &err)) {
        br_provenance_locate(r.c.pv, &err);
        cli_report(&err);
        rc = EXIT_BAD_INPUT;
        goto done;
    }
    struct br_domain_cache *cache;
    if (br_domain_cache_create(2, &cache, &err)) {
        cli_report(&err);
        rc = cli_exit_code(err.status);
        goto done;
    }
    char key[BR_DOMAIN_KEY_SIZE];
    if (br_domain_key(&r.c.p, "boundary", key, sizeof key, &err)) {
        cli_report_input(&r.c, &err);
        rc = cli_exit_code(err.status);
        br_domain_cache_free(cache);
        goto done;
    }
    if (cli_run_start(&r.rec)) {
        rc = EXIT_FAILURE_IO;
        br_domain_cache_free(cache);
        goto done;
    }
    int loaded;
    struct br_checkpoint *ck;
    if (br_checkpoint_open(r.rec.dir, "boundary.ckpt", 0, key, r.resume, cache, &loaded, &ck,
                           &err)) {
        cli_report(&err);
        rc = cli_exit_code(err.status);
        br_domain_cache_free(cache);
        goto done;
    }
    if (loaded && !r.quiet) printf("resuming: %d finished runs from the checkpoint\n", loaded);
    struct hooks_ctx hc = {ck, 0};
    struct br_domain_hooks hooks = {cli_hooks(&r.progress, &interrupted), &hc, finished, 0, 1};
    struct cli_signals old;
    cli_signals_catch(&old, on_signal);
    double *bx = malloc(MAX * sizeof *bx), *by = malloc(MAX * sizeof *by);
    int n = 0;
    cli_progress_start(&r.progress, "boundary", r.quiet);
    enum br_status st = BR_ERR_NOMEM;
    if (bx && by) st = br_boundary_search(m, cache, &hooks, bx, by, MAX, &n, &err);
    else snprintf(err.message, sizeof err.message, "no memory for the search");
    cli_progress_end(&r.progress);
    double wall = cli_now() - r.progress.start;
    if (st == BR_INTERRUPTED) {
        fprintf(stderr, "beamrider boundary: interrupted; finished runs are in the checkpoint, "
                        "--resume continues\n");
        rc = EXIT_INTERRUPTED;
    } else if (st) {
        cli_report(&err);
        rc = cli_exit_code(st);
    } else {
        if (br_write_boundary(r.rec.out, bx, by, n, br_boundary_symmetric(&r.c.p), r.plot,
                              &err)) {
            cli_report(&err);
            if (!strstr(err.message, "gnuplot")) rc = EXIT_FAILURE_IO;
        }
        if (r.page && rc != EXIT_FAILURE_IO) write_page(&r, m, cache, bx, by, n);
        char status[64];
        snprintf(status, sizeof status, "%d boundary points from %ld runs", n, hc.runs + loaded);
        struct br_params used;
        rc = cli_run_finish(&r.rec, &r.c, cli_used(m, &used),
                            rc == EXIT_FAILURE_IO ? NULL : status, rc);
        printf("beamrider boundary: %d boundary points from %ld runs (%d from the checkpoint) "
               "in %.2f s (%s elements, %s)\n",
               n, hc.runs, loaded, wall,
               r.c.p.quadrature == BR_QUAD_MEMO_GRID ? "memo grid" : "polar Gauss",
               r.c.p.integrator == BR_INTEGRATOR_RK4 ? "RK4" : "rk8pd");
        for (int i = 0; i < n && !r.quiet; i++) printf("  x* = %.4f m, y* = %.4f m\n", bx[i], by[i]);
        if (!r.quiet && rc != EXIT_FAILURE_IO)
            printf("wrote %s/bnd_data.m and boundary.csv\n", r.rec.dir);
    }
    cli_signals_restore(&old); /* (a signal while the results were written waited for them) */
    free(bx);
    free(by);
    rc = finish_checkpoint(ck, st, rc);
    br_domain_cache_free(cache);
done:
    rc = cli_run_finish(&r.rec, &r.c, NULL, NULL, rc); /* (a failed run: its stage goes) */
    br_model_free(m);
    cli_case_free(&r.c);
    return rc;
}

/* the largest of every rank's value (every rank must call it, in the same order) */
static int agree(int mpi, int value)
{
#ifdef BR_WITH_MPI
    if (mpi) {
        int worst;
        MPI_Allreduce(&value, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        return worst;
    }
#else
    (void)mpi;
#endif
    return value;
}

/* the ranks (other than this one's view) whose value is not 0, as "1, 3" */
static int failed_ranks(int mpi, int ranks, int value, char *out, size_t size)
{
    out[0] = '\0';
    int count = 0;
#ifdef BR_WITH_MPI
    int *all = mpi ? malloc(sizeof *all * (size_t)ranks) : NULL;
    if (all) {
        MPI_Allgather(&value, 1, MPI_INT, all, 1, MPI_INT, MPI_COMM_WORLD);
        for (int k = 0; k < ranks; k++)
            if (all[k]) {
                size_t n = strlen(out);
                snprintf(out + n, size - n, "%s%d", count++ ? ", " : "", k);
            }
        free(all);
        return count;
    }
    if (mpi) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILURE_IO); /* (no memory for ranks integers) */
#else
    (void)mpi, (void)ranks;
#endif
    if (value) snprintf(out, size, "0");
    return value != 0;
}

/* a growing text */
struct text {
    char *s;
    size_t n, cap;
    int failed;
};

static void text_add(struct text *t, const char *label, const char *value)
{
    size_t need = strlen(label) + strlen(value) + 3;
    if (t->failed) return;
    if (t->n + need + 1 > t->cap) {
        size_t cap = 2 * (t->n + need + 1);
        char *grown = realloc(t->s, cap);
        if (!grown) {
            t->failed = 1;
            return;
        }
        t->s = grown;
        t->cap = cap;
    }
    /* one line each: a value's own line breaks and control bytes shown as '?' */
    t->n += (size_t)snprintf(t->s + t->n, t->cap - t->n, "%s: ", label);
    for (const unsigned char *c = (const unsigned char *)value; *c; c++)
        t->s[t->n++] = *c < 0x20 || *c == 0x7f ? '?' : (char)*c;
    t->s[t->n++] = '\n';
    t->s[t->n] = '\0';
}

/* x in the fewest digits that read back as x */
static void shortest(double x, char *buf, size_t size)
{
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, x);
        if (strtod(buf, NULL) == x) return;
    }
}

/* what every rank of a map must share, a line each, so that a rank that differs can say in
 * what: the output directory, --resume, the grid, every parameter as the model uses it, each
 * input file's content, and last the checkpoint key, which holds them all to the bit */
static char *shared_inputs(const struct run *r, const struct br_params *p,
                           const struct br_sweep_axis *axes, int naxes, int nrays, double ray_tol,
                           const char *adaptive, const char *key)
{
    struct text t = {0};
    text_add(&t, "--out", r->rec.dir);
    text_add(&t, "--resume", r->resume ? "yes" : "no");
    char grid[400] = "", v[3][32];
    for (int a = 0; a < naxes; a++) {
        shortest(axes[a].from, v[0], sizeof v[0]);
        shortest(axes[a].to, v[1], sizeof v[1]);
        shortest(axes[a].step, v[2], sizeof v[2]);
        size_t n = strlen(grid);
        snprintf(grid + n, sizeof grid - n, "%s%s=%s:%s:%s", a ? " " : "", axes[a].name, v[0], v[1],
                 v[2]);
    }
    text_add(&t, "--axis", grid);
    snprintf(grid, sizeof grid, "%d", nrays);
    text_add(&t, "--rays", grid);
    shortest(ray_tol, grid, sizeof grid);
    text_add(&t, "--ray-tol", ray_tol > 0 ? grid : "the default");
    text_add(&t, "--adaptive", adaptive);
    for (int i = 0; i < br_param_count(); i++) {
        char value[BR_PATH_MAX + 8];
        const char *name = br_param_at(i)->name;
        br_params_format(p, name, value, sizeof value);
        text_add(&t, name, value);
    }
    /* the key's "-NAME:HASH" parts */
    for (const char *k = strchr(key, '-'); k; k = strchr(k + 1, '-')) {
        char label[96], hash[32];
        size_t colon = strcspn(k, ":"), end = strcspn(k + 1, "-") + 1;
        snprintf(label, sizeof label, "the content of %.*s", (int)(colon - 1), k + 1);
        snprintf(hash, sizeof hash, "%.*s", (int)(end > colon ? end - colon - 1 : 0),
                 k + colon + 1);
        text_add(&t, label, hash);
    }
    text_add(&t, "the inputs' key (a value beyond the digits shown)", key);
    if (t.failed) {
        free(t.s);
        return NULL;
    }
    return t.s;
}

/* the first line of `mine` that `first` has otherwise: its label and both values */
static void first_difference(const char *mine, const char *first, char *out, size_t size)
{
    snprintf(out, size, "its inputs");
    while (*mine && *first) {
        size_t a = strcspn(mine, "\n"), b = strcspn(first, "\n");
        if (a != b || memcmp(mine, first, a)) {
            size_t label = strcspn(mine, ":");
            if (label < a && !memcmp(mine, first, label + 1) && label + 2 <= a && label + 2 <= b)
                snprintf(out, size, "%.*s (%.*s here, %.*s on rank 0)", (int)label, mine,
                         (int)(a - label - 2), mine + label + 2, (int)(b - label - 2),
                         first + label + 2);
            return;
        }
        mine += a + (mine[a] == '\n');
        first += b + (first[b] == '\n');
    }
}

/* every rank compares its inputs with rank 0's: 0 when all agree; else each rank that differs
 * says in what, rank 0 says which ranks differ, and every rank refuses (1) */
static int inputs_differ(int mpi, const struct run *r, const char *mine)
{
#ifdef BR_WITH_MPI
    if (!mpi || r->ranks < 2) return 0;
    int len = r->rank == 0 ? (int)strlen(mine) + 1 : 0;
    MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
    char *first = r->rank == 0 ? (char *)mine : malloc((size_t)len);
    if (!first) MPI_Abort(MPI_COMM_WORLD, EXIT_FAILURE_IO); /* (no memory for a few kB) */
    MPI_Bcast(first, len, MPI_CHAR, 0, MPI_COMM_WORLD);
    int differs = r->rank != 0 && strcmp(first, mine) != 0;
    if (differs) {
        char what[1200];
        first_difference(mine, first, what, sizeof what);
        fprintf(stderr,
                "beamrider domain: rank %d was given other inputs than rank 0: %s; every rank "
                "must run the same command on the same inputs (nothing run)\n",
                r->rank, what);
    }
    if (first != mine) free(first);
    char which[256];
    int count = failed_ranks(mpi, r->ranks, differs, which, sizeof which);
    if (count && r->rank == 0)
        fprintf(stderr,
                "beamrider domain: rank%s %s %s given other inputs than rank 0 (see %s "
                "message%s); nothing run\n",
                count > 1 ? "s" : "", which, count > 1 ? "were" : "was",
                count > 1 ? "their" : "its", count > 1 ? "s" : "");
    return count > 0;
#else
    (void)mpi, (void)r, (void)mine;
    return 0;
#endif
}

#ifdef BR_WITH_MPI
/* an adaptive map's round merged on every rank: the element-wise largest */
static enum br_status merge_max(void *ctx, double *buf, size_t n, struct br_error *err)
{
    (void)ctx;
    (void)err;
    MPI_Allreduce(MPI_IN_PLACE, buf, (int)n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return BR_OK;
}

/* rank 0 gathers every rank's share: the library's buffers, merged by the largest value */
static void gather(struct br_domain_point *pts, int64_t count, double *rays, int nrays, int rank,
                   int ranks)
{
    size_t size = br_domain_share_size(count, nrays);
    double *mine = malloc(sizeof *mine * size), *all = malloc(sizeof *all * size);
    br_domain_share_pack(pts, count, rays, nrays, rank, ranks, mine);
    MPI_Reduce(mine, all, (int)size, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    if (rank == 0) br_domain_share_unpack(all, pts, count, rays, nrays);
    free(mine);
    free(all);
}
#endif

int cmd_domain(int argc, char **argv)
{
    static const struct option opts[] = {
        {"out", required_argument, 0, 'o'},     {"set", required_argument, 0, 's'},
        {"case", required_argument, 0, 'c'},    {"memo-numerics", no_argument, 0, 'M'}, {"format", required_argument, 0, CLI_OPT_FORMAT}, {"name", required_argument, 0, CLI_OPT_NAME},
        {"axis", required_argument, 0, 'A'},    {"rays", required_argument, 0, 'K'},
        {"ray-tol", required_argument, 0, 'T'}, {"resume", no_argument, 0, 'R'},
        {"threads", required_argument, 0, 'j'}, {"fast", no_argument, 0, 'F'},
        {"no-plot", no_argument, 0, 'N'},       {"quiet", no_argument, 0, 'q'},
        {"animate", required_argument, 0, 'W'}, {"no-page", no_argument, 0, 'G'},
        {"adaptive", no_argument, 0, 'a'},      {"coarse", required_argument, 0, 'C'},
        {"check", required_argument, 0, 'X'},   {"horizon", required_argument, 0, 'H'},
        {"seed", required_argument, 0, 'D'},
        {"help", no_argument, 0, 'h'},          {0, 0, 0, 0}};
    struct run r = {0};
    r.plot = 1;
    r.page = 1;
    r.ranks = 1;
    r.cmd = "domain";
    int adaptive = 0, coarse = 0, check = 1000, horizon = 200, seed = 1;
    struct br_sweep_axis axes[3];
    int naxes = 0, nrays = 0, opt;
    double ray_tol = 0;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:s:c:j:qh", opts, NULL)) != -1) {
        int used = search_option(&r, opt, optarg);
        if (used < 0) return EXIT_BAD_INPUT;
        if (used) continue;
        switch (opt) {
        case 'A':
            if (naxes == 3 || parse_axis(optarg, &axes[naxes])) {
                fprintf(stderr, "beamrider domain: --axis NAME=FROM:TO:STEP, at most three\n");
                return EXIT_BAD_INPUT;
            }
            naxes++;
            break;
        case 'K':
            if (cli_parse_count("domain", "--rays", optarg, 1, BR_MAX_RAYS, &nrays))
                return EXIT_BAD_INPUT;
            break;
        case 'T': {
            char *end;
            ray_tol = strtod(optarg, &end);
            if (end == optarg || *end || !(ray_tol > 0) || !isfinite(ray_tol)) {
                fprintf(stderr, "beamrider domain: --ray-tol %s: expected a length in metres "
                                "above 0\n", optarg);
                return EXIT_BAD_INPUT;
            }
            break;
        }
        case 'a': adaptive = 1; break;
        case 'C':
            if (cli_parse_count("domain", "--coarse", optarg, 1, 1 << 20, &coarse))
                return EXIT_BAD_INPUT;
            if (coarse & (coarse - 1)) {
                fprintf(stderr, "beamrider domain: --coarse %s: the first runs' spacing must be a "
                                "power of two in grid steps (1, 2, 4, ...)\n",
                        optarg);
                return EXIT_BAD_INPUT;
            }
            break;
        case 'X':
            if (cli_parse_count("domain", "--check", optarg, 0, 100000000, &check))
                return EXIT_BAD_INPUT;
            break;
        case 'H':
            if (cli_parse_count("domain", "--horizon", optarg, 0, 100000000, &horizon))
                return EXIT_BAD_INPUT;
            break;
        case 'D':
            if (cli_parse_count("domain", "--seed", optarg, 0, 2147483647, &seed))
                return EXIT_BAD_INPUT;
            break;
        case 'h':
            fputs(domain_help, stdout);
            fputs(domain_help_more, stdout);
            return EXIT_OK;
        default:
            fputs(domain_help, stderr);
            fputs(domain_help_more, stderr);
            return EXIT_BAD_INPUT;
        }
    }
    if (adaptive && nrays > 0) {
        fprintf(stderr, "beamrider domain: --adaptive maps the grid alone: give --rays to a map "
                        "without it\n");
        return EXIT_BAD_INPUT;
    }
    if (!adaptive && (coarse || check != 1000 || horizon != 200 || seed != 1)) {
        fprintf(stderr, "beamrider domain: --coarse, --check, --horizon and --seed are options "
                        "of --adaptive\n");
        return EXIT_BAD_INPUT;
    }
    int mpi = 0;
#ifdef BR_WITH_MPI
    mpi = getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE");
    if (mpi) {
        int provided;
        MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
        MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
        MPI_Comm_size(MPI_COMM_WORLD, &r.ranks);
    }
#endif
    /* from here on every rank reaches each agree() below, whatever happened to it */
    struct br_model *m = NULL;
    struct br_domain_point *pts = NULL;
    double *rays = NULL;
    unsigned char *source = NULL; /* --adaptive: where each point's result came from */
    struct br_adaptive_result ares = {0};
    struct br_domain_cache *cache = NULL;
    struct br_checkpoint *ck = NULL;
    struct br_error err = {0};
    int64_t total = 0;
    int loaded = 0;
    double dr = 0, rmax = 0, tol = 0;
    struct hooks_ctx hc = {NULL, 0};
    const struct br_params *p = NULL;
    char *shared = NULL; /* the inputs every rank must share */
    int rc = prepare(&r, argc, argv, "domain", &m);
    if (rc) goto setup_done;
    p = br_model_params(m);
    if (!naxes) naxes = br_domain_default_axes(m, axes);
    if (adaptive && naxes != 2) {
        fprintf(stderr, "beamrider domain: --adaptive: an adaptive map has two axes, got %d\n",
                naxes);
        rc = EXIT_BAD_INPUT;
        goto setup_done;
    }
    br_domain_rays_default(axes, &rmax, &dr, &tol);
    if (ray_tol > 0) tol = ray_tol;
    if (br_domain_check_axes(axes, naxes, &err) ||
        br_grid_count(axes, naxes, sizeof *pts, &total, &err) ||
        (nrays > 0 && br_domain_rays_check(nrays, rmax, dr, tol, &err))) {
        cli_report(&err);
        rc = EXIT_BAD_INPUT;
        goto setup_done;
    }
    pts = calloc((size_t)total, sizeof *pts);
    rays = nrays > 0 ? calloc((size_t)nrays, sizeof *rays) : NULL;
    source = adaptive ? calloc((size_t)total, 1) : NULL;
    if (adaptive && !source) {
        fprintf(stderr, "beamrider domain: no memory for %lld points\n", (long long)total);
        rc = EXIT_FAILURE_IO;
        goto setup_done;
    }
    if (br_domain_cache_create(naxes, &cache, &err)) {
        cli_report(&err);
        rc = cli_exit_code(err.status);
        goto setup_done;
    }
    if (!pts || (nrays > 0 && !rays)) {
        fprintf(stderr, "beamrider domain: no memory for %lld points\n", (long long)total);
        rc = EXIT_FAILURE_IO;
        goto setup_done;
    }
    char what[400], key[BR_DOMAIN_KEY_SIZE];
    snprintf(what, sizeof what, "domain %d rays %d tol %.17g", naxes, nrays, ray_tol);
    if (adaptive) /* (the refinement's runs are the map's: its samples' differ by seed) */
        snprintf(what + strlen(what), sizeof what - strlen(what),
                 " adaptive coarse %d check %d horizon %d seed %d", coarse, check, horizon, seed);
    for (int a = 0; a < naxes; a++)
        snprintf(what + strlen(what), sizeof what - strlen(what), " %s %.17g %.17g %.17g",
                 axes[a].name, axes[a].from, axes[a].to, axes[a].step);
    if (br_domain_key(p, what, key, sizeof key, &err)) {
        cli_report_input(&r.c, &err);
        rc = cli_exit_code(err.status);
        goto setup_done;
    }
    char how[160] = "no";
    if (adaptive)
        snprintf(how, sizeof how, "yes (--coarse %d --check %d --horizon %d --seed %d)", coarse,
                 check, horizon, seed);
    shared = shared_inputs(&r, p, axes, naxes, nrays, ray_tol, how, key);
    if (!shared) {
        fprintf(stderr, "beamrider domain: no memory for the inputs' description\n");
        rc = EXIT_FAILURE_IO;
    }
setup_done:;
    /* every rank set up, and all with the same inputs, before anything is written: a rank
     * that refuses leaves no directory, stage or checkpoint behind */
    char which[256];
    int bad = failed_ranks(mpi, r.ranks, rc, which, sizeof which);
    int rc_all = agree(mpi, rc);
    if (bad) {
        if (!rc)
            fprintf(stderr,
                    "beamrider domain: rank%s %s could not start (see %s); nothing "
                    "run\n",
                    bad > 1 ? "s" : "", which, bad > 1 ? "their messages" : "its message");
        rc = rc ? rc : rc_all;
        goto done;
    }
    if (inputs_differ(mpi, &r, shared)) {
        rc = EXIT_BAD_INPUT;
        goto done;
    }
    /* rank 0 writes the results (through its stage); every rank its checkpoint */
    if (r.rank == 0 ? cli_run_start(&r.rec) : cli_mkdirs(r.rec.dir))
        rc = EXIT_FAILURE_IO;
    else if (br_checkpoint_open(r.rec.dir, "domain.ckpt", r.rank, key, r.resume, cache, &loaded,
                                &ck, &err)) {
        cli_report(&err);
        rc = cli_exit_code(err.status);
    }
    /* (a checkpoint opened here and left without a point is removed when it is closed) */
    bad = failed_ranks(mpi, r.ranks, rc, which, sizeof which);
    rc_all = agree(mpi, rc);
    if (bad) {
        if (!rc && r.rank == 0)
            fprintf(stderr,
                    "beamrider domain: rank%s %s could not open %s checkpoint (see "
                    "%s); nothing run\n",
                    bad > 1 ? "s" : "", which, bad > 1 ? "their" : "its",
                    bad > 1 ? "their messages" : "its message");
        rc = rc ? rc : rc_all;
        goto done;
    }
    if (loaded && !r.quiet && r.rank == 0)
        printf("resuming: %d finished runs from the checkpoint\n", loaded);
    hc.ck = ck;
    /* progress from the first rank alone */
    cli_progress_start(&r.progress, "domain", r.quiet || r.rank != 0);
    struct br_domain_hooks hooks = {cli_hooks(&r.progress, &interrupted), &hc, finished, r.rank,
                                    r.ranks};
    struct cli_signals old;
    cli_signals_catch(&old, on_signal);
    enum br_status st;
    if (adaptive) {
        struct br_adaptive_options ao = {coarse, check, horizon, (uint64_t)seed, NULL, NULL};
#ifdef BR_WITH_MPI
        if (mpi && r.ranks > 1) ao.merge = merge_max;
#endif
        st = br_domain_adaptive(m, axes, &ao, pts, source, cache, &hooks, &ares, &err);
    } else
        st = br_domain_map(m, axes, naxes, pts, cache, &hooks, &err);
    if (!st && nrays > 0) {
        cli_progress_end(&r.progress);
        st = br_domain_rays(m, nrays, rmax, dr, tol, rays, cache, &hooks, &err);
    }
    cli_progress_end(&r.progress);
    double wall = cli_now() - r.progress.start;
    /* one outcome for all ranks before the gather, which every rank must join or none */
    enum br_status all = (enum br_status)agree(mpi, (int)st);
#ifdef BR_WITH_MPI
    if (mpi && all == BR_OK && !adaptive) gather(pts, total, rays, nrays, r.rank, r.ranks);
    /* (an adaptive map is merged round by round: every rank holds all of it) */
#endif
    if (st == BR_INTERRUPTED || (!st && all == BR_INTERRUPTED)) {
        if (r.rank == 0 || st)
            fprintf(stderr, "beamrider domain: interrupted; finished runs are in the checkpoint, "
                            "--resume continues\n");
        rc = EXIT_INTERRUPTED;
    } else if (st) {
        cli_report(&err);
        rc = cli_exit_code(st);
    } else if (all) {
        if (r.rank == 0)
            fprintf(stderr, "beamrider domain: another rank failed (%s); nothing written, "
                            "finished runs are in the checkpoints\n",
                    br_status_string(all));
        rc = cli_exit_code(all);
    } else if (r.rank == 0) {
        if (adaptive ? br_write_domain_adaptive(r.rec.out, axes, pts, source, total,
                                                p->final_time, &ares, r.plot, &err)
                     : br_write_domain(r.rec.out, axes, naxes, pts, (int)total, p->final_time,
                                       rays, nrays, r.plot, &err)) {
            cli_report(&err);
            if (!strstr(err.message, "gnuplot")) rc = EXIT_FAILURE_IO;
        }
        if (r.page && naxes == 2 && rc != EXIT_FAILURE_IO)
            write_map_page(&r, m, axes, pts, total, rays, nrays);
        int64_t nb = 0;
        for (int64_t i = 0; i < total; i++) nb += pts[i].status == BR_OK;
        char status[96];
        snprintf(status, sizeof status, "%lld points, %lld bounded", (long long)total,
                 (long long)nb);
        if (adaptive)
            snprintf(r.rec.results, sizeof r.rec.results,
                     "\"points\": %lld, \"bounded\": %lld, \"adaptive\": {\"points_run\": %lld, "
                     "\"rounds\": %d, \"checked\": %ld, \"differed\": %ld, \"horizon_runs\": "
                     "%ld, \"horizon_bounded\": %ld, \"horizon_changed\": %ld, "
                     "\"horizon_time_s\": %.9g, \"seed\": %d}",
                     (long long)total, (long long)nb, (long long)ares.runs, ares.rounds,
                     ares.checked, ares.differed, ares.horizon, ares.horizon_bounded,
                     ares.horizon_changed, 2 * p->final_time, seed);
        rc = cli_run_finish(&r.rec, &r.c, p, rc == EXIT_FAILURE_IO ? NULL : status, rc);
        if (!rc) {
            printf("beamrider domain: %lld points (%lld bounded), %ld runs on rank 0 (%d from "
                   "the checkpoint), %.2f s on %d rank%s\n",
                   (long long)total, (long long)nb, hc.runs, loaded, wall, r.ranks,
                   r.ranks > 1 ? "s" : "");
            if (adaptive) {
                int64_t refined = 0, filled = 0;
                for (int64_t i = 0; i < total; i++)
                    refined += source[i] == BR_POINT_RUN, filled += source[i] != BR_POINT_RUN;
                printf("adaptive: %lld of %lld points run by the refinement (%.2f%%) in %d "
                       "rounds, %lld filled from their cells' edges\n",
                       (long long)refined, (long long)total, 100.0 * refined / total,
                       ares.rounds, (long long)filled);
                printf("check of the fill: %ld filled points run, %ld differed (%.3g%%)\n",
                       ares.checked, ares.differed,
                       ares.checked ? 100.0 * ares.differed / ares.checked : 0.0);
                printf("horizon: %ld points run again to %g s, %ld changed outcome (%.3g%%; "
                       "%ld were bounded at %g s)\n",
                       ares.horizon, 2 * p->final_time, ares.horizon_changed,
                       ares.horizon ? 100.0 * ares.horizon_changed / ares.horizon : 0.0,
                       ares.horizon_bounded, p->final_time);
            }
            if (!r.quiet)
                printf("wrote %s/domain.csv%s\n", r.rec.dir,
                       nrays ? " and rays.csv" : adaptive ? " and adaptive_samples.csv" : "");
        }
    }
    /* the checkpoints go only when every rank finished and the results are written */
    rc_all = agree(mpi, rc);
    br_checkpoint_close(ck, rc_all == EXIT_OK);
    ck = NULL;
#ifdef BR_WITH_MPI
    if (mpi) MPI_Barrier(MPI_COMM_WORLD); /* every rank has closed its checkpoint */
#endif
    if (rc_all == EXIT_OK && r.rank == 0) br_checkpoint_remove_all(r.rec.dir, "domain.ckpt");
    cli_signals_restore(&old); /* (a signal while the results were written waited for them) */
done:
    rc = cli_run_finish(&r.rec, &r.c, NULL, NULL, rc); /* (a failed run: its stage goes) */
    br_checkpoint_close(ck, 0);
    br_domain_cache_free(cache);
    free(shared);
    free(pts);
    free(rays);
    free(source);
    br_adaptive_result_free(&ares);
    br_model_free(m);
    cli_case_free(&r.c);
#ifdef BR_WITH_MPI
    if (mpi) MPI_Finalize();
#endif
    return rc;
}

int cmd_overlay(int argc, char **argv)
{
    static const struct option opts[] = {{"out", required_argument, 0, 'o'},
                                         {"format", required_argument, 0, CLI_OPT_FORMAT},
                                         {"help", no_argument, 0, 'h'},
                                         {0, 0, 0, 0}};
    const char *out = NULL;
    struct cli_case none = {0}; /* (an overlay runs no case) */
    int opt;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        if (opt == 'o') out = optarg;
        else if (opt == CLI_OPT_FORMAT) {
            if (cli_common_option(&none, opt, optarg) < 0) return EXIT_BAD_INPUT;
        }
        else if (opt == 'h') {
            fputs(overlay_help, stdout);
            return EXIT_OK;
        } else {
            fputs(overlay_help, stderr);
            return EXIT_BAD_INPUT;
        }
    }
    int n = argc - optind;
    if (!out || n < 1 || n > 32) {
        fputs(overlay_help, stderr);
        return EXIT_BAD_INPUT;
    }
    const char *dirs[32];
    char *paths[32] = {0}, *labels[32] = {0};
    int rc = EXIT_OK;
    struct cli_run rec;
    cli_run_init(&rec, "overlay", argc, argv, &none, out);
    for (int i = 0; i < n; i++) {
        const char *arg = argv[optind + i], *eq = strrchr(arg, '='); /* labels may hold '=' */
        if (!eq) {
            fprintf(stderr, "beamrider overlay: '%s' is not LABEL=RESULT_DIR\n", arg);
            rc = EXIT_BAD_INPUT;
            goto done;
        }
        labels[i] = strndup(arg, (size_t)(eq - arg));
        paths[i] = realpath(eq + 1, NULL);
        char csv[1200];
        snprintf(csv, sizeof csv, "%s/boundary.csv", paths[i] ? paths[i] : eq + 1);
        if (!paths[i] || access(csv, R_OK) != 0) {
            fprintf(stderr, "beamrider overlay: %s has no boundary.csv\n", eq + 1);
            rc = EXIT_BAD_INPUT;
            goto done;
        }
        dirs[i] = paths[i];
    }
    if (cli_run_start(&rec)) {
        rc = EXIT_FAILURE_IO;
        goto done;
    }
    /* a signal while gnuplot draws ends it and the command, with nothing written */
    struct cli_signals old;
    cli_signals_catch(&old, on_signal);
    struct br_hooks hooks = {NULL, NULL, NULL, &interrupted};
    struct br_error err = {0};
    if (br_write_overlay(rec.out, dirs, (const char *const *)labels, n, &hooks, &err) ||
        interrupted) {
        if (interrupted || err.status == BR_INTERRUPTED) {
            fprintf(stderr, "beamrider overlay: interrupted; nothing written\n");
            rc = EXIT_INTERRUPTED;
        } else {
            cli_report(&err);
            rc = EXIT_FAILURE_IO;
        }
    }
    char status[32];
    snprintf(status, sizeof status, "%d boundaries", n);
    rc = cli_run_finish(&rec, NULL, NULL, rc ? NULL : status, rc);
    cli_signals_restore(&old);
    if (!rc) printf("wrote %s/overlay.png\n", rec.dir);
done:
    for (int i = 0; i < n; i++) {
        free(paths[i]);
        free(labels[i]);
    }
    return rc;
}
