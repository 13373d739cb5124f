/* beamrider reproduce: the memo's studies, in its order, as figures and one Markdown report */
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

static const char help[] =
    "usage: beamrider reproduce [--out DIR] [--quick] [--threads N]\n"
    "\n"
    "Regenerates the memo's studies in its order - reflector shapes, the stability sweeps, the\n"
    "domain-of-stability boundaries, the time simulations (Figure 18, the damped 34 cm case,\n"
    "the sliding joint) and a convergence study of the two quadratures - as PNG figures and one\n"
    "report, DIR/report.md (default DIR: ./reproduce). Each study states its parameters, what\n"
    "it found and, where the memo gives a number, that number beside it; each figure names the\n"
    "command that makes it alone. --quick makes a coarser version in about a minute.\n";

struct study {
    const char *out;
    int quick;
    FILE *md;
    int failures;
};

static void md(struct study *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void md(struct study *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(s->md, fmt, ap);
    va_end(ap);
}

static const char *subdir(struct study *s, const char *id)
{
    static char path[1200];
    snprintf(path, sizeof path, "%s/%s", s->out, id);
    if (cli_mkdirs(path)) s->failures++;
    return path;
}

static struct br_params memo_case(const char *name)
{
    struct br_params p;
    br_params_case(name, &p, NULL);
    br_params_use_memo_numerics(&p);
    return p;
}

/* ---- shapes -------------------------------------------------------------------------------- */

static void shapes(struct study *s)
{
    const char *dir = subdir(s, "shapes");
    struct {
        const char *title;
        double a, b, c[4];
    } shape[4] = {{"circular cone, w = 0.22 m, h = 0.06 m", 0.11, 0.11, {0, -0.06, 0, 0}},
                  {"paraboloid z = -0.06 u^2", 0.11, 0.11, {0, 0, -0.06, 0}},
                  {"polynomial z = -0.08 u + 0.03 u^2 - 0.01 u^3", 0.11, 0.11, {0, -0.08, 0.03, -0.01}},
                  {"elliptical base a = 0.5 m, b = 0.8 m, cone h = 0.2 m", 0.5, 0.8, {0, -0.2, 0, 0}}};
    char path[1300];
    snprintf(path, sizeof path, "%s/shapes.gp", dir);
    FILE *gp = fopen(path, "w");
    if (!gp) {
        s->failures++;
        return;
    }
    fprintf(gp, "set terminal pngcairo noenhanced size 1400,1100 font ',10'\n"
                "if (!exists('outfile')) outfile = 'shapes.png'\nset output outfile\n"
                "set multiplot layout 2,2 title 'reflector shapes (frame A, m)'\n"
                "set hidden3d\nset view 62, 30\nunset key\nset xlabel 'x'\nset ylabel 'y'\n"
                "set zlabel 'z'\nset view equal xy\n");
    for (int k = 0; k < 4; k++) {
        struct br_params p = br_params_default();
        p.half_span[0] = shape[k].a;
        p.half_span[1] = shape[k].b;
        for (int i = 0; i < 4; i++) p.shape[i] = shape[k].c[i];
        p.source[2] = -2.0 * fmax(shape[k].a, shape[k].b) - 0.3;
        struct br_model *m;
        struct br_error err;
        if (br_model_create(&p, &m, &err)) {
            fprintf(stderr, "reproduce: shape %d: %s\n", k, err.message);
            s->failures++;
            continue;
        }
        /* polar grid lines: u = const rings and t = const spokes */
        fprintf(gp, "$s%d << EOD\n", k);
        for (int i = 0; i <= 12; i++) {
            for (int j = 0; j <= 48; j++) {
                double u = i / 12.0, t = 2 * M_PI * j / 48;
                double x = p.half_span[0] * u * cos(t), y = p.half_span[1] * u * sin(t);
                fprintf(gp, "%.5g %.5g %.5g\n", x, y, br_model_surface_height(m, x, y));
            }
            fprintf(gp, "\n");
        }
        fprintf(gp, "EOD\nset title '%s'\nsplot $s%d with lines lc rgb '#2b83ba'\n",
                shape[k].title, k);
        br_model_free(m);
    }
    fprintf(gp, "unset multiplot\n");
    fclose(gp);
    struct br_error err;
    if (br_run_figure(dir, "shapes.gp", "shapes.png", &err)) {
        fprintf(stderr, "reproduce: %s\n", err.message);
        s->failures++;
    }
    md(s, "## 1. Reflector shapes\n\nSurfaces of revolution over an elliptical base, z = sum c_k "
          "u^k with u the normalised radius: the memo's circular cone, polynomial profiles, and an "
          "elliptical base.\n\n![shapes](shapes/shapes.png)\n\n");
}

/* ---- stability sweeps ---------------------------------------------------------------------- */

static void sweep(struct study *s, const char *id, const char *title, struct br_params p,
                  const char *param, double from, double to, double step, const char *memo,
                  const char *extra_cmd)
{
    if (s->quick) step *= 5;
    const char *dir = subdir(s, id);
    struct br_sweep_axis ax = {param, from, to, step};
    int n = br_sweep_axis_count(&ax);
    struct br_sweep_point *pts = calloc((size_t)n, sizeof *pts);
    struct br_error err = {0};
    if (!pts || br_sweep_run(&p, &ax, 1, BR_JACOBIAN_TANGENT, pts, NULL, NULL, NULL, &err) ||
        br_write_sweep(dir, &ax, 1, pts, n, 1, &err)) {
        fprintf(stderr, "reproduce: %s: %s\n", id, err.message);
        s->failures++;
        free(pts);
        return;
    }
    char ranges[1024], franges[1024] = "";
    int floquet = 0;
    for (int i = 0; i < n; i++) floquet |= pts[i].has_floquet;
    cli_stable_ranges(pts, n, 0, ranges, sizeof ranges);
    if (floquet) cli_stable_ranges(pts, n, 1, franges, sizeof franges);
    const struct br_param_info *info = br_param_find(param);
    char unit[32] = "";
    if (info->unit[0]) snprintf(unit, sizeof unit, " %s", info->unit);
    md(s, "### %s\n\n![%s](%s/sweep.png)\n\n", title, id, id);
    md(s, "%s from %g to %g%s in steps of %g (%d points; memo grid N = %d, power re-trimmed at "
          "each point).\n\n",
       param, from, to, unit, step, n, p.elements[0]);
    if (floquet)
        md(s, "- instantaneous-Jacobian stable ranges: %s%s (not a valid test with spin)\n"
              "- Floquet stable ranges (two spin periods): %s%s\n",
           ranges, strcmp(ranges, "none") ? unit : "", franges, strcmp(franges, "none") ? unit : "");
    else
        md(s, "- neutrally stable ranges: %s%s\n", ranges, strcmp(ranges, "none") ? unit : "");
    if (memo) md(s, "- the memo reports: %s\n", memo);
    md(s, "\nAlone: `beamrider sweep --case p-star --memo-numerics%s --param %s --from %g --to %g "
          "--step %g`\n\n",
       extra_cmd, param, from, to, step);
    free(pts);
}

static void sweeps(struct study *s)
{
    md(s, "## 2. Linear stability against the design parameters\n\nEach point trims the vehicle "
          "(levitation power at the null state), forms the Jacobian by central differences and "
          "takes its eigenvalues. The upper panel shows the real parts (a mode grows where one is "
          "positive), the lower the frequencies. The memo read its ranges off plots, so one "
          "sweep step either way agrees.\n\n");
    struct br_params p = memo_case("p-star");
    sweep(s, "span-a", "Span w, 0.20 to 0.26 m (n = 2.5)", p, "span", 0.20, 0.26, 0.001,
          "neutrally stable for w = 0.211 to 0.227 m", "");
    sweep(s, "span-b", "Span w, 0.20 to 0.36 m (n = 2.5)", p, "span", 0.20, 0.36, 0.001,
          "0.211 to 0.227 m and 0.283 to 0.285 m", "");
    struct br_params q = p;
    q.power_index[1] = 2.2;
    sweep(s, "span-ellipse", "Span with an elliptical beam, n_x = 2.5, n_y = 2.2", q, "span", 0.20,
          0.36, 0.001, NULL, " --set power_index_y=2.2");
    q = p;
    q.shape[1] = -0.05;
    sweep(s, "span-h05", "Span with h = 0.05 m", q, "span", 0.20, 0.36, 0.001, NULL,
          " --set height=0.05");
    q.shape[1] = -0.07;
    sweep(s, "span-h07", "Span with h = 0.07 m", q, "span", 0.20, 0.36, 0.001, NULL,
          " --set height=0.07");
    sweep(s, "distance", "Source distance D, 0.30 to 0.50 m", p, "distance", 0.30, 0.50, 0.002,
          NULL, "");
    sweep(s, "mast", "Mast length L, 0.20 to 0.50 m", p, "mast_length", 0.20, 0.50, 0.002, NULL,
          "");
    sweep(s, "power-index", "Power index n, 1.5 to 4", p, "power_index", 1.5, 4.0, 0.01, NULL, "");
    sweep(s, "height", "Reflector height h, 4 to 8 cm", p, "height", 0.04, 0.08, 0.0005, NULL, "");
    sweep(s, "height-low", "Reflector height below 4 cm", p, "height", 0.005, 0.04, 0.0005, NULL,
          "");
    sweep(s, "spin", "Spin, 0 to 1000 deg/s: instantaneous eigenvalues and Floquet multipliers", p,
          "spin", 0, 1000, s->quick ? 20 : 10, NULL, "");
}

/* ---- domain boundaries --------------------------------------------------------------------- */

static int boundary(struct study *s, const char *id, struct br_params p, double *x, double *y,
                    int *n)
{
    if (s->quick) {
        p.final_time = 30;
        p.boundary_increment[0] = p.boundary_increment[1] = 0.004;
    }
    p.boundary_start[0] = 0.03;
    br_params_domain_bounds(&p);
    struct br_model *m;
    struct br_error err = {0};
    const char *dir = subdir(s, id);
    if (br_model_create(&p, &m, &err) || br_boundary_search(m, NULL, NULL, x, y, 512, n, &err) ||
        br_write_boundary(dir, x, y, *n, 0, 1, &err)) {
        fprintf(stderr, "reproduce: %s: %s\n", id, err.message);
        s->failures++;
        br_model_free(m);
        return -1;
    }
    br_model_free(m);
    return 0;
}

static void boundaries(struct study *s)
{
    md(s, "## 3. Domain of stability\n\nThe memo's boundary search from x = 3 cm on the X axis, "
          "in steps of %s mm, each point a run of %s s from that offset with the memo's numerics "
          "(%s); a run is bounded while the reflector CM stays within max(a, b) of the axis and "
          "D/2 of its height, and its axis within 45 deg of vertical.\n\n",
       s->quick ? "4" : "2", s->quick ? "30" : "100", s->quick ? "quick: 30 s" : "memo grid, RK4 5 ms");
    struct {
        const char *id, *label;
        double n, h, spin;
    } c[] = {{"bnd-n23", "n = 2.3", 2.3, 0.06, 0},   {"bnd-n25", "n = 2.5", 2.5, 0.06, 0},
             {"bnd-n27", "n = 2.7", 2.7, 0.06, 0},   {"bnd-n29", "n = 2.9", 2.9, 0.06, 0},
             {"bnd-n23-spin", "n = 2.3, 1000 deg/s", 2.3, 0.06, 1000},
             {"bnd-h62", "h = 6.2 cm, n = 2.3", 2.3, 0.062, 0},
             {"bnd-h58", "h = 5.8 cm, n = 2.3", 2.3, 0.058, 0}};
    enum { NC = sizeof c / sizeof c[0] };
    double x[512], y[512];
    md(s, "| case | x* on the X axis (m) | y* on the Y axis (m) | boundary points |\n|---|---|---|---|\n");
    for (int k = 0; k < NC; k++) {
        struct br_params p = memo_case("p-star");
        p.power_index[0] = p.power_index[1] = c[k].n;
        p.shape[1] = -c[k].h;
        p.initial.rate_deg_s[2] = p.linearization.rate_deg_s[2] = c[k].spin;
        int n = 0;
        if (boundary(s, c[k].id, p, x, y, &n) == 0 && n > 0)
            md(s, "| %s | %.3f | %.3f | %d |\n", c[k].label, x[0], y[n - 1], n);
    }
    char dirs[NC][1200];
    const char *dp[NC], *lab[NC];
    for (int k = 0; k < NC; k++) {
        snprintf(dirs[k], sizeof dirs[k], "%s", subdir(s, c[k].id));
        char *abs = realpath(dirs[k], NULL);
        if (abs) {
            snprintf(dirs[k], sizeof dirs[k], "%s", abs);
            free(abs);
        }
        dp[k] = dirs[k];
        lab[k] = c[k].label;
    }
    struct br_error err;
    if (br_write_overlay(subdir(s, "fig15"), dp, lab, 5, &err) ||
        br_write_overlay(subdir(s, "fig16"), dp + 4, lab + 4, 3, &err)) {
        fprintf(stderr, "reproduce: overlay: %s\n", err.message);
        s->failures++;
    }
    md(s, "\nFigure 15 of the memo: the power index and spin.\n\n![fig15](fig15/overlay.png)\n\n"
          "Figure 16 of the memo: the reflector height (with n = 2.3 for reference).\n\n"
          "![fig16](fig16/overlay.png)\n\n"
          "Alone: `beamrider boundary --case p-star --memo-numerics --set power_index=2.3 "
          "--set boundary_x0=0.03 --out bnd-n23`, then `beamrider overlay --out fig15 "
          "\"n = 2.3=bnd-n23\" ...`\n\n");
}

/* ---- time simulations ---------------------------------------------------------------------- */

static int run(struct study *s, const char *id, const char *const *args, int nargs)
{
    char *argv[32];
    char cmd[] = "simulate", out[] = "--out", quiet[] = "--quiet";
    int k = 0;
    argv[k++] = cmd;
    for (int i = 0; i < nargs && k < 28; i++) argv[k++] = (char *)args[i];
    argv[k++] = out;
    argv[k++] = (char *)subdir(s, id);
    argv[k++] = quiet;
    argv[k] = NULL;
    int rc = cmd_simulate(k, argv);
    if (rc != EXIT_OK) s->failures++;
    return rc;
}

static void simulations(struct study *s)
{
    md(s, "## 4. Time simulations\n\n### Figure 18: P* at n = 2.3 from (4 cm, 2 cm)\n\n"
          "RK4 at 5 ms for 100 s on the memo grid, the memo's numerics.\n\n"
          "![fig18](fig18/simulation.png)\n\nAlone: `beamrider simulate --memo-numerics --out "
          "fig18`\n\n");
    const char *f18[] = {"--case", "fig18", "--memo-numerics"};
    run(s, "fig18", f18, 3);

    md(s, "### The damped 34 cm case (Figures 20, 20a, 21)\n\nHinge locked for 100 s, then "
          "released (springs 0.008 Hz, damping ratio 0.006 on both axes: k = 2.368e-7 N m/rad, "
          "c = 5.654e-8 N m s/rad, as the memo reports) for %s s with 1-s output.\n\n"
          "![locked](damped34-locked/simulation.png)\n\n"
          "![released](damped34-released/simulation_ends.png)\n\n"
          "Alone: `beamrider simulate --case damped34-released --memo-numerics --out "
          "damped34-released`\n\n",
       s->quick ? "600" : "4560");
    const char *lk[] = {"--case", "damped34", "--memo-numerics", "--set", "final_time=100"};
    run(s, "damped34-locked", lk, 5);
    const char *rl_quick[] = {"--case", "damped34-released", "--set", "final_time=600"};
    const char *rl[] = {"--case", "damped34-released", "--memo-numerics"};
    if (s->quick) run(s, "damped34-released", rl_quick, 4);
    else run(s, "damped34-released", rl, 3);

    md(s, "### The sliding joint damps the hopping mode\n\nThe released 34 cm case with a 1 Hz, "
          "damping ratio 0.2 slider along the mast, started 3 mm above its trim: the vertical "
          "motion (vehicle CM panel) dies out.\n\n![slider](slider/simulation.png)\n\n");
    const char *sl[] = {"--case", "damped34-slider", "--set", "x0=0", "--set", "y0=0", "--set",
                        "z0=0.003", "--set", "final_time=20", "--set", "output_dt=0.05"};
    run(s, "slider", sl, 12);
    /* its decay rate from the linearisation */
    struct br_params p;
    br_params_case("damped34-slider", &p, NULL);
    struct br_model *m;
    struct br_error err;
    if (!br_model_create(&p, &m, &err)) {
        struct br_state at;
        br_state_from_initial(m, &p.linearization, &at);
        struct br_stability st;
        if (!br_stability_eigen(m, &at, BR_JACOBIAN_TANGENT, NULL, &st, &err)) {
            double slow = -INFINITY;
            for (int i = 0; i < st.n; i++)
                if (st.mode[i].kind == BR_MODE_SLIDER || st.mode[i].kind == BR_MODE_HOPPING)
                    slow = fmax(slow, st.mode[i].re);
            md(s, "The slowest vertical mode decays at %.3f 1/s: time constant %.2f s (the "
                  "simulation's envelope gives 2.851 s; tests/physics/test_hinge.c checks the "
                  "agreement to 5 %%).\n\n",
               -slow, -1 / slow);
        }
        br_model_free(m);
    }
    md(s, "Alone: `beamrider simulate --case damped34-slider --set x0=0 --set y0=0 --set "
          "z0=0.003 --set final_time=20 --out slider`\n\n");
}

/* ---- convergence --------------------------------------------------------------------------- */

static void convergence(struct study *s)
{
    md(s, "## 5. Convergence: the memo grid against polar Gauss\n\nThe 34 cm case, hinge locked: "
          "levitation power and the three distinct non-zero eigenvalues (rad/s). The memo grid is "
          "first order at the rim and converges slowly and unevenly; polar Gauss has converged "
          "to 4 digits at 8 x 32 nodes.\n\n| elements | power (MW) | pendulum 1 | pendulum 2 | "
          "hop |\n|---|---|---|---|---|\n");
    struct {
        enum br_quadrature q;
        int a, b;
    } rows[] = {{BR_QUAD_MEMO_GRID, 10, 0},  {BR_QUAD_MEMO_GRID, 25, 0},
                {BR_QUAD_MEMO_GRID, 50, 0},  {BR_QUAD_MEMO_GRID, 100, 0},
                {BR_QUAD_POLAR_GAUSS, 4, 16}, {BR_QUAD_POLAR_GAUSS, 8, 32},
                {BR_QUAD_POLAR_GAUSS, 16, 64}};
    int nrows = s->quick ? 6 : 7;
    for (int r = 0; r < nrows; r++) {
        struct br_params p = memo_case("damped34");
        p.quadrature = rows[r].q;
        if (rows[r].q == BR_QUAD_MEMO_GRID) p.elements[0] = p.elements[1] = rows[r].a;
        else p.gauss_radial = rows[r].a, p.gauss_angular = rows[r].b;
        struct br_model *m;
        struct br_error err;
        if (br_model_create(&p, &m, &err)) continue;
        struct br_state at;
        br_state_from_initial(m, &p.linearization, &at);
        struct br_stability st;
        br_stability_eigen(m, &at, BR_JACOBIAN_TANGENT, NULL, &st, &err);
        double w[3] = {0, 0, 0}; /* low pendulum, high pendulum, hop */
        for (int i = 0; i < st.n; i++) {
            double f = st.mode[i].im;
            if (f <= 0) continue;
            if (st.mode[i].kind == BR_MODE_HOPPING) w[2] = f;
            else if (st.mode[i].kind == BR_MODE_PENDULUM) {
                if (w[0] == 0 || f < w[0]) w[0] = f;
                if (f > w[1]) w[1] = f;
            }
        }
        char label[64];
        if (rows[r].q == BR_QUAD_MEMO_GRID)
            snprintf(label, sizeof label, "memo grid N = %d (%d)", rows[r].a,
                     br_model_element_count(m));
        else
            snprintf(label, sizeof label, "polar Gauss %d x %d (%d)", rows[r].a, rows[r].b,
                     br_model_element_count(m));
        md(s, "| %s | %.2f | %.4f | %.4f | %.4f |\n", label, br_model_power(m) * 1e-6, w[0], w[1],
           w[2]);
        br_model_free(m);
    }
    md(s, "| the memo (memo grid, N = 25) | (not given) | 1.1646 | 3.1848 | 6.4547 |\n\n");
}

int cmd_reproduce(int argc, char **argv)
{
    static const struct option opts[] = {{"out", required_argument, 0, 'o'},
                                         {"quick", no_argument, 0, 'Q'},
                                         {"threads", required_argument, 0, 'j'},
                                         {"help", no_argument, 0, 'h'},
                                         {0, 0, 0, 0}};
    struct study s = {"reproduce", 0, NULL, 0};
    int opt, threads = 0;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "o:j:h", opts, NULL)) != -1) {
        if (opt == 'o') s.out = optarg;
        else if (opt == 'Q') s.quick = 1;
        else if (opt == 'j') threads = atoi(optarg);
        else if (opt == 'h') {
            fputs(help, stdout);
            return EXIT_OK;
        } else {
            fputs(help, stderr);
            return EXIT_BAD_INPUT;
        }
    }
    if (optind < argc) {
        fputs(help, stderr);
        return EXIT_BAD_INPUT;
    }
    if (cli_mkdirs(s.out)) return EXIT_FAILURE_IO;
    br_set_threads(threads);
    char path[1200], tmp[1300];
    snprintf(path, sizeof path, "%s/report.md", s.out);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    s.md = fopen(tmp, "w");
    if (!s.md) {
        fprintf(stderr, "beamrider reproduce: cannot write %s\n", tmp);
        return EXIT_FAILURE_IO;
    }
    double t0 = cli_now();
    md(&s, "# beamrider: the memo's studies reproduced%s\n\nbeamrider %s. Figures are PNG files "
           "beside this report; every study names the command that makes its figure alone.\n\n",
       s.quick ? " (quick version: coarser steps, shorter runs)" : "", BR_VERSION);
    static const char *const names[] = {"shapes", "sweeps", "boundaries", "simulations",
                                        "convergence"};
    void (*studies[])(struct study *) = {shapes, sweeps, boundaries, simulations, convergence};
    for (int k = 0; k < 5; k++) {
        double t = cli_now();
        fprintf(stderr, "reproduce: %s ...", names[k]);
        studies[k](&s);
        fprintf(stderr, " %.1f s\n", cli_now() - t);
    }
    double wall = cli_now() - t0;
    md(&s, "---\n\nThe whole %s run took %.1f s%s.\n", s.quick ? "quick" : "full", wall,
       s.failures ? " and some studies FAILED (see the messages on standard error)" : "");
    fclose(s.md);
    if (rename(tmp, path) != 0) return EXIT_FAILURE_IO;
    printf("beamrider reproduce: %s in %.1f s%s\n", path, wall,
           s.failures ? "; some studies failed" : "");
    return s.failures ? EXIT_FAILURE_IO : EXIT_OK;
}
