/* figures drawn by gnuplot: a script beside the data, run to make a PNG */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "io.h"

const char *br_gnuplot_quote(const char *text, char *out, size_t size)
{
    if (size < 3) {
        if (size) out[0] = '\0';
        return out;
    }
    size_t k = 0;
    out[k++] = '\'';
    for (const unsigned char *c = (const unsigned char *)(text ? text : ""); *c; c++) {
        int quote = *c == '\'';
        if (k + (quote ? 2 : 1) + 1 >= size) break; /* room for the closing quote */
        if (quote) out[k++] = '\'';
        out[k++] = *c < 0x20 || *c == 0x7f ? ' ' : (char)*c;
    }
    out[k++] = '\'';
    out[k] = '\0';
    return out;
}

/* a PNG file ends with its IEND chunk: without it gnuplot's writing was cut short (it exits
 * 0 when the disk fills) */
static int png_complete(const char *path)
{
    static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    unsigned char tail[12];
    FILE *fp = fopen(path, "rb");
    if (!fp) return 0;
    int ok = fseek(fp, -12, SEEK_END) == 0 && fread(tail, 1, 12, fp) == 12 &&
             memcmp(tail, iend, 12) == 0;
    fclose(fp);
    return ok;
}

enum br_status br_run_gnuplot(const char *dir, const char *script, const char *png,
                              const volatile sig_atomic_t *cancel, struct br_error *err)
{
    char log[1100], tmp[1100], final[1100];
    snprintf(log, sizeof log, "%s/.%s.log", dir, script);
    snprintf(tmp, sizeof tmp, "%s/%s.tmp", dir, png);
    snprintf(final, sizeof final, "%s/%s", dir, png);
    char logname[300];
    snprintf(logname, sizeof logname, ".%s.log", script);
    char name[300], quoted[620], setout[640];
    snprintf(name, sizeof name, "%s.tmp", png);
    snprintf(setout, sizeof setout, "outfile=%s", br_gnuplot_quote(name, quoted, sizeof quoted));
    char *argv[] = {"gnuplot", "-e", setout, (char *)script, NULL};
    int status, spawn_error;
    enum br_status s = br_child_run(dir, argv, logname, cancel, &status, &spawn_error);
    if (s == BR_INTERRUPTED) {
        unlink(tmp);
        unlink(log);
        return br_fail(err, BR_INTERRUPTED, NULL, "interrupted while drawing %s", final);
    }
    if (s) {
        unlink(log);
        return br_fail(err, BR_ERR_IO, NULL, "cannot run gnuplot (%s); the data files are written",
                       strerror(spawn_error));
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        char first[200] = "";
        FILE *fp = fopen(log, "r");
        if (fp) {
            if (!fgets(first, sizeof first, fp)) first[0] = '\0';
            fclose(fp);
        }
        first[strcspn(first, "\n")] = '\0';
        unlink(tmp);
        unlink(log);
        if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
            return br_fail(err, BR_ERR_IO, NULL, "gnuplot is not installed; the data files are written");
        return br_fail(err, BR_ERR_IO, NULL, "gnuplot failed on %s/%s: %s", dir, script, first);
    }
    unlink(log);
    if (!png_complete(tmp)) {
        unlink(tmp);
        return br_fail(err, BR_ERR_IO, NULL, "cannot write %s: the figure was cut short (a full "
                                             "disk or a file-size limit?)",
                       final);
    }
    if (rename(tmp, final) != 0)
        return br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", final, strerror(errno));
    return BR_OK;
}

/* the vehicle at the null state cut along one axis: surface, mast, ball */
static void profile_block(FILE *fp, const char *name, const struct br_model *m, int axis)
{
    const struct br_params *p = br_model_params(m);
    double span = p->half_span[axis];
    fprintf(fp, "$%s << EOD\n", name);
    for (int k = 0; k <= 200; k++) {
        double s = -span + 2.0 * span * k / 200.0;
        double z = axis == 0 ? br_model_surface_height(m, s, 0) : br_model_surface_height(m, 0, s);
        if (isfinite(z)) fprintf(fp, "%.6g %.6g\n", s, z);
    }
    if (p->mast == BR_MAST_NONE) { /* no mast: the vehicle's CM, which ballast moves */
        struct br_mass_props v;
        br_model_mass_props(m, BR_BODY_VEHICLE, &v);
        fprintf(fp, "\n\n%.6g %.6g\nEOD\n", v.cm[axis], v.cm[2]);
        return;
    }
    double h[2] = {p->r1[axis], p->r1[2]};
    double b[2] = {h[0] - p->r2[axis], h[1] - p->r2[2]};
    fprintf(fp, "\n\n0 0\n%.6g %.6g\n%.6g %.6g\n\n\n%.6g %.6g\nEOD\n", h[0], h[1], b[0], b[1],
            b[0], b[1]);
}

/* the default title: the directory and what the run did, as far as t_end tells */
static void default_title(const char *dir, const struct br_model *m, double t_end, char *out,
                          size_t size)
{
    const struct br_params *p = br_model_params(m);
    const char *base = strrchr(dir, '/');
    base = base && base[1] ? base + 1 : dir;
    if (t_end >= p->final_time * (1 - 1e-9))
        snprintf(out, size, "%s: ran to the final time, %g s", base, p->final_time);
    else
        snprintf(out, size, "%s: stopped at t = %.4g s of %g s", base, t_end, p->final_time);
}

/* gnuplot: the data ranges of simulation.csv, and axes at least +-1 mm (0.01 deg) wide, so that
 * a centred run shows round-off as the flat line it is, not as a 1e-15 m wave; the flux in
 * the unit of scale fs */
static void range_helpers(FILE *fp, const char *flux_scale)
{
    fprintf(fp,
            "fs = %s  # the flux's unit per W/m^2\n"
            "set datafile separator ','\n"
            "stats 'simulation.csv' using ($2-$35) nooutput name 'AX'\n"
            "stats 'simulation.csv' using ($3-$36) nooutput name 'AY'\n",
            flux_scale);
    fprintf(fp,
            "stats 'simulation.csv' using 1 nooutput name 'T'\n"
            "stats 'simulation.csv' using 2 nooutput name 'RX'\n"
            "stats 'simulation.csv' using 3 nooutput name 'RY'\n"
            "stats 'simulation.csv' using 4 nooutput name 'RZ'\n"
            "stats 'simulation.csv' using 5 nooutput name 'VX'\n"
            "stats 'simulation.csv' using 6 nooutput name 'VY'\n"
            "stats 'simulation.csv' using ($7-cz0) nooutput name 'VZ'\n"
            "stats 'simulation.csv' using 12 nooutput name 'TL'\n"
            "stats 'simulation.csv' using 18 nooutput name 'SP'\n"
            "stats 'simulation.csv' using ($24*fs) nooutput name 'FL'\n"
            "min(a, b) = a < b ? a : b\n"
            "max(a, b) = a > b ? a : b\n"
            "wide(lo, hi, w) = hi - lo >= w\n"
            "mid(lo, hi) = 0.5 * (lo + hi)\n"
            "# a tick step of 1, 2 or 5 times a power of ten near x: four or five labels that\n"
            "# do not run into each other\n"
            "nice(x) = 10**floor(log10(x)) * (x / 10**floor(log10(x)) < 1.5 ? 1 : "
            "x / 10**floor(log10(x)) < 3.5 ? 2 : x / 10**floor(log10(x)) < 7.5 ? 5 : 10)\n");
}

/* set axis `ax` to [lo:hi], or to w around their middle when narrower; ticks a quarter of
 * that apart, rounded to 1, 2 or 5 times a power of ten */
static void axis_range(FILE *fp, const char *ax, const char *lo, const char *hi, const char *w)
{
    fprintf(fp,
            "if (wide(%s, %s, %s)) { set autoscale %s } else "
            "{ set %srange [mid(%s, %s) - 0.5 * %s : mid(%s, %s) + 0.5 * %s] }\n"
            "set %stics nice(max(%s - %s, %s) / 4)\n",
            lo, hi, w, ax, ax, lo, hi, w, lo, hi, w, ax, hi, lo, w);
}

/* the time axis: its ticks a quarter of the run apart, rounded as axis_range's (gnuplot's own
 * choice runs a 1-ms run's labels into each other) */
static void time_axis(FILE *fp)
{
    fprintf(fp, "set autoscale x; set format x '%%g'\n"
                "if (T_max > T_min) { set xtics nice((T_max - T_min) / 4) } else { set xtics autofreq }\n");
}

/* the flux's unit for its size, W/m^2 to GW/m^2, and the scale that multiplies W/m^2 into it
 * (as gnuplot text) */
static const char *flux_unit(double flux, const char **scale)
{
    static const struct {
        const char *name, *scale;
        double per;
    } units[] = {{"GW/m^2", "1e-9", 1e9}, {"MW/m^2", "1e-6", 1e6}, {"kW/m^2", "1e-3", 1e3}};
    for (size_t i = 0; i < sizeof units / sizeof *units; i++)
        if (fabs(flux) >= 3 * units[i].per) {
            *scale = units[i].scale;
            return units[i].name;
        }
    *scale = "1";
    return "W/m^2";
}

/* a long run's first and last 100 s side by side, like the memo's Figures 20a and 21:
 * position, attitude, and the hinge deflections */
static enum br_status plot_ends(const char *dir, double tf, const char *qtitle,
                                const volatile sig_atomic_t *cancel, struct br_error *err)
{
    struct br_atomic_file f;
    char term[600];
    enum br_status s = br_atomic_open(&f, dir, "simulation_ends.gp", err);
    if (s) return s;
    fprintf(f.fp,
            "# beamrider: the first and the last 100 s of a long run (memo Figures 20a, 21).\n"
            "# Run again with: gnuplot simulation_ends.gp (in this directory)\n"
            "%s"
            "if (!exists('outfile')) outfile = 'simulation_ends.png'\n"
            "set output outfile\n"
            "set datafile separator ','\n"
            "set grid\n"
            "set key outside right top vertical font ',9'\n"
            "deg = 180 / pi\n"
            "tf = %.9g\n"
            "set multiplot layout 3,2 title %s font ',13'\n",
            br_gnuplot_terminal(1400, 1250, 10, term, sizeof term), tf, qtitle);
    const char *ranges[2] = {"[0:100]", "[tf-100:tf]"};
    const char *names[2] = {"first 100 s", "last 100 s"};
    const char *rows[3][2] = {
        {"reflector CM position",
         "using 1:2 with lines lc rgb '#0072b2' title 'x (m)', '' using 1:3 with lines "
         "lc rgb '#d55e00' title 'y (m)', '' using 1:4 with lines lc rgb '#009e73' title 'z (m)'"},
        {"attitude", "using 1:12 with lines lc rgb '#0072b2' title 'tilt (deg)', '' using "
                     "1:(2*asin($10)*deg) with lines lc rgb '#d55e00' title 'yaw ~ 2 asin q3 (deg)'"},
        {"hinge deflections", "using 1:($13*deg) with lines lc rgb '#0072b2' title 'hinge 1 "
                              "(deg)', '' using 1:($14*deg) with lines lc rgb '#d55e00' title "
                              "'hinge 2 (deg)'"}};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 2; c++)
            fprintf(f.fp, "set title '%s, %s'; set xlabel 't (s)'\nplot %s 'simulation.csv' %s\n",
                    rows[r][0], names[c], ranges[c], rows[r][1]);
    fprintf(f.fp, "unset multiplot\n");
    s = br_atomic_commit(&f, err);
    if (s) return s;
    return br_run_gnuplot(dir, "simulation_ends.gp", "simulation_ends.png", cancel, err);
}

enum br_status br_plot_simulation(const char *dir, const struct br_model *m, double t_end,
                                  const char *title, const struct br_hooks *hooks,
                                  struct br_error *err)
{
    const volatile sig_atomic_t *cancel = hooks ? hooks->cancel : NULL;
    const struct br_params *p = br_model_params(m);
    char fallback[400], qtitle[900];
    if (!title || !title[0]) {
        default_title(dir, m, t_end, fallback, sizeof fallback);
        title = fallback;
    }
    br_gnuplot_quote(title, qtitle, sizeof qtitle);
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "simulation.gp", err);
    if (s) return s;
    struct br_mass_props v;
    br_model_mass_props(m, BR_BODY_VEHICLE, &v);
    FILE *fp = f.fp;
    char term[600];
    /* the flux in a unit that suits it: at the start */
    double r0[3] = {p->initial.position[0], p->initial.position[1], p->initial.position[2]};
    const char *fscale;
    const char *funit = flux_unit(br_model_flux(m, r0), &fscale);
    /* in free flight, or with the beam's axis moving, the motion relative to the axis and
     * along it (the co-accelerating frame's z) against time: a drift along the beam would
     * swamp the planes' lateral scale */
    const int relative = p->frame == BR_FRAME_FREE || p->jitter != BR_JITTER_NONE;
    fprintf(fp, "# beamrider time simulation, laid out like the memo's Figure 18.\n"
                "# Run again with: gnuplot simulation.gp (in this directory)\n");
    profile_block(fp, "along_y", m, 0); /* x-z cut: the reflector seen along y */
    profile_block(fp, "along_x", m, 1); /* y-z cut: seen along x */
    fprintf(fp,
            "%s"
            "if (!exists('outfile')) outfile = 'simulation.png'\n"
            "set output outfile\n"
            "set grid lc rgb '#c8c8c8' lw 0.5 dt 3\n"
            "set key tmargin center horizontal font ',9'\n"
            "cz0 = %.9g  # vehicle CM z at the null state (m)\n",
            br_gnuplot_terminal(1500, 1400, 10, term, sizeof term), v.cm[2]);
    range_helpers(fp, fscale);
    fprintf(fp, "set multiplot layout 3,3 title %s font ',13'\n", qtitle);
    if (relative) {
        time_axis(fp);
        fprintf(fp, "set title 'reflector CM across the beam axis'; set xlabel 't (s)'; "
                    "set ylabel 'offset from the axis (m)'\n");
        axis_range(fp, "y", "min(AX_min, AY_min)", "max(AX_max, AY_max)", "2e-3");
        fprintf(fp, "plot 'simulation.csv' using 1:($2-$35) with lines lc rgb '#0072b2' "
                    "title 'x - axis', '' using 1:($3-$36) with lines lc rgb '#d55e00' "
                    "title 'y - axis'\n"
                    "set autoscale y\nset ytics autofreq\n"
                    "set title '%s'; set xlabel 't (s)'; set ylabel 'z (m)'\n",
                p->frame == BR_FRAME_FREE ? "reflector CM along the beam, co-accelerating frame"
                                          : "reflector CM along the beam");
        axis_range(fp, "y", "RZ_min", "RZ_max", "2e-3");
        fprintf(fp, "plot 'simulation.csv' using 1:4 with lines lc rgb '#009e73' notitle\n"
                    "set title 'reflector CM across the beam axis, XY'; "
                    "set xlabel 'x - axis (m)'; set ylabel 'y - axis (m)'\n"
                    "set size ratio -1\n");
        axis_range(fp, "x", "AX_min", "AX_max", "2e-3");
        axis_range(fp, "y", "AY_min", "AY_max", "2e-3");
        fprintf(fp, "plot 'simulation.csv' using ($2-$35):($3-$36) with lines lw 1 "
                    "lc rgb '#0072b2' notitle\n");
    } else {
        fprintf(fp, "set title 'reflector CM, YZ plane'; set xlabel 'y (m)'; set ylabel 'z (m)'\n");
        axis_range(fp, "x", "RY_min", "RY_max", "2e-3");
        axis_range(fp, "y", "RZ_min", "RZ_max", "2e-3");
        fprintf(fp, "plot 'simulation.csv' using 3:4 with lines lw 1 lc rgb '#0072b2' notitle\n"
                    "set title 'reflector CM, XZ plane'; set xlabel 'x (m)'; set ylabel 'z (m)'\n");
        axis_range(fp, "x", "RX_min", "RX_max", "2e-3");
        fprintf(fp, "plot 'simulation.csv' using 2:4 with lines lw 1 lc rgb '#0072b2' notitle\n"
                    "set title 'reflector CM, XY plane'; set xlabel 'x (m)'; set ylabel 'y (m)'\n"
                    "set size ratio -1\n");
        axis_range(fp, "y", "RY_min", "RY_max", "2e-3");
        fprintf(fp, "plot 'simulation.csv' using 2:3 with lines lw 1 lc rgb '#0072b2' notitle\n");
    }
    fprintf(fp, "set size noratio\n");
    time_axis(fp);
    fprintf(fp, "set title 'tilt of the reflector axis'; set xlabel 't (s)'; "
                "set ylabel 'tilt (deg)'\n");
    axis_range(fp, "y", "TL_min", "TL_max", "0.02");
    fprintf(fp, "plot 'simulation.csv' using 1:12 with lines lc rgb '#0072b2' notitle\n"
                "set title 'vehicle CM displacement'; set xlabel 't (s)'; set ylabel 'm'\n");
    if (relative) {
        /* along the beam on an axis of its own: a free sail's drift in the co-accelerating
         * frame would flatten the lateral lines */
        fprintf(fp, "set ylabel 'x, y (m)'; set y2label 'z - z_0 (m)'; set ytics nomirror; "
                    "set y2tics\n");
        axis_range(fp, "y", "min(VX_min, VY_min)", "max(VX_max, VY_max)", "2e-3");
        axis_range(fp, "y2", "VZ_min", "VZ_max", "2e-3");
        fprintf(fp,
                "plot 'simulation.csv' using 1:5 with lines lw 1.5 lc rgb '#0072b2' title 'x', "
                "'' using 1:6 with lines lw 1.5 lc rgb '#d55e00' title 'y', "
                "'' using 1:($7-cz0) axes x1y2 with lines lw 1.5 lc rgb '#009e73' "
                "title 'z - z_0 (right)'\n"
                "unset y2tics; unset y2label; set autoscale y2; set ytics mirror\n");
    } else {
        axis_range(fp, "y", "min(VX_min, min(VY_min, VZ_min))",
                   "max(VX_max, max(VY_max, VZ_max))", "2e-3");
        fprintf(fp,
                "plot 'simulation.csv' using 1:5 with lines lw 1.5 lc rgb '#0072b2' title 'x', "
                "'' using 1:6 with lines lw 1.5 lc rgb '#d55e00' title 'y', "
                "'' using 1:($7-cz0) with lines lw 1.5 lc rgb '#009e73' title 'z - z_0'\n");
    }
    fprintf(fp, "set title 'reflector CM speed'; set xlabel 't (s)'; set ylabel 'speed (m/s)'\n");
    axis_range(fp, "y", "SP_min", "SP_max", "2e-4");
    /* the parts after the reflector: the mast and the ball, or without a mast the CM */
    const char *parts = p->mast == BR_MAST_NONE
                            ? "index 1 with points pt 2 ps 1.5 lc rgb '#555555' title 'vehicle CM'"
                            : "index 1 with lines lc rgb '#555555' title 'mast', '' index 2 "
                              "with points pt 7 ps 1.5 lc rgb '#d55e00' title 'ball'";
    /* the profiles at their true aspect, but never flatter than 2 : 5 (a mast-less sail is a
     * thin strip otherwise) */
    double zlo = INFINITY, zhi = -INFINITY;
    for (int axis = 0; axis < 2; axis++)
        for (int k = 0; k <= 200; k++) {
            double sx = -p->half_span[axis] + 2.0 * p->half_span[axis] * k / 200.0;
            double z = axis == 0 ? br_model_surface_height(m, sx, 0) : br_model_surface_height(m, 0, sx);
            if (isfinite(z)) zlo = fmin(zlo, z), zhi = fmax(zhi, z);
        }
    if (p->mast == BR_MAST_NONE) zlo = fmin(zlo, v.cm[2]), zhi = fmax(zhi, v.cm[2]);
    else zlo = fmin(zlo, p->r1[2] - p->r2[2]), zhi = fmax(zhi, 0.0);
    const double width = 2.2 * fmax(p->half_span[0], p->half_span[1]);
    double pad = 0.1 * (zhi - zlo), lo = zlo - pad, hi = zhi + pad;
    if (hi - lo < 0.4 * width) {
        const double mid = 0.5 * (lo + hi);
        lo = mid - 0.2 * width, hi = mid + 0.2 * width;
    }
    fprintf(fp,
            "plot 'simulation.csv' using 1:18 with lines lc rgb '#0072b2' notitle\n"
            "set autoscale y\n"
            "set datafile separator whitespace\n"
            "set size ratio -1\n"
            "set xrange [%.6g:%.6g]; set yrange [%.6g:%.6g]\n"
            "set xtics nice(%.6g / 2); set ytics nice(%.6g / 4)\n"
            "set title 'vehicle seen along x'; set xlabel 'y_A (m)'; set ylabel 'z_A (m)'\n"
            "plot $along_x index 0 with lines lw 2 lc rgb '#0072b2' title 'reflector', '' %s\n"
            "set title 'vehicle seen along y'; set xlabel 'x_A (m)'; set ylabel 'z_A (m)'\n"
            "plot $along_y index 0 with lines lw 2 lc rgb '#0072b2' title 'reflector', '' %s\n"
            "set size noratio\n"
            "set autoscale y; set ytics autofreq\n"
            "set datafile separator ','\n"
            "set title 'beam flux at the reflector CM'; set xlabel 't (s)'; "
            "set ylabel 'flux (%s)'\n",
            -0.5 * width, 0.5 * width, lo, hi, width, hi - lo, parts, parts, funit);
    time_axis(fp);
    axis_range(fp, "y", "FL_min", "FL_max", "0.02");
    fprintf(fp,
            "plot 'simulation.csv' using 1:($24*%s) with lines lc rgb '#0072b2' notitle\n"
            "unset multiplot\n",
            fscale);
    s = br_atomic_commit(&f, err);
    if (!s) s = br_run_gnuplot(dir, "simulation.gp", "simulation.png", cancel, err);
    if (s || t_end < 300.0) return s;
    return plot_ends(dir, t_end, qtitle, cancel, err);
}

const char *br_gnuplot_terminal(int width, int height, int font, char *out, size_t size)
{
    /* a vector figure: width / 200 inches unless width_in says (gnuplot -e "width_in = 3.4"
     * for a journal's column), the aspect kept, 8-point text (a journal's figure lettering) */
    const double win = width / 200.0;
    snprintf(out, size,
             "if (!exists('format')) format = 'png'\n"
             "if (!exists('width_in')) width_in = %.4g\n"
             "if (format eq 'pdf') {\n"
             "  set terminal pdfcairo noenhanced size width_in, width_in * %d / %d.0 font ',8' "
             "linewidth 0.6 pointscale 0.6\n"
             "} else { if (format eq 'svg') {\n"
             "  set terminal svg noenhanced size int(width_in * 72 + 0.5), "
             "int(width_in * %d / %d.0 * 72 + 0.5) dynamic font ',8' linewidth 0.6\n"
             "} else {\n"
             "  set terminal pngcairo noenhanced size %d,%d font ',%d'\n"
             "} }\n",
             win, height, width, height, width, width, height, font);
    return out;
}

static const char *const vector_formats[] = {"pdf", "svg", NULL};

/* 1 when the comma-separated list holds the word */
static int listed(const char *list, const char *word)
{
    const size_t n = strlen(word);
    for (const char *s = list; s && *s;) {
        const size_t k = strcspn(s, ",");
        if (k == n && !strncmp(s, word, n)) return 1;
        s += k;
        if (*s == ',') s++;
    }
    return 0;
}

enum br_status br_formats_check(const char *formats, struct br_error *err)
{
    for (const char *s = formats; s && *s;) {
        const size_t k = strcspn(s, ",");
        if (!((k == 3 && (!strncmp(s, "png", 3) || !strncmp(s, "pdf", 3) ||
                          !strncmp(s, "svg", 3)))))
            return br_fail(err, BR_ERR_INPUT, "--format",
                           "'%.*s' is no figure format (png, pdf, svg, separated by commas)",
                           (int)k, s);
        s += k;
        if (*s == ',') s++;
    }
    return BR_OK;
}

/* a vector file is whole: a PDF ends with %%EOF, an SVG with </svg> */
static int vector_complete(const char *path, const char *format)
{
    const char *end = !strcmp(format, "pdf") ? "%%EOF" : "</svg>";
    char tail[64] = "";
    FILE *fp = fopen(path, "rb");
    if (!fp) return 0;
    long back = 32;
    if (fseek(fp, -back, SEEK_END) != 0) rewind(fp);
    size_t got = fread(tail, 1, sizeof tail - 1, fp);
    fclose(fp);
    tail[got] = '\0';
    return strstr(tail, end) != NULL;
}

static int by_name(const struct dirent **a, const struct dirent **b)
{
    return strcmp((*a)->d_name, (*b)->d_name);
}

static int is_script(const struct dirent *d)
{
    const size_t n = strlen(d->d_name);
    return n > 3 && d->d_name[0] != '.' && !strcmp(d->d_name + n - 3, ".gp");
}

enum br_status br_draw_formats(const char *dir, const char *formats, const struct br_hooks *hooks,
                               struct br_error *err)
{
    enum br_status s = br_formats_check(formats, err);
    if (s || !formats) return s;
    struct dirent **names = NULL;
    const int n = scandir(dir, &names, is_script, by_name);
    if (n < 0) return br_fail(err, BR_ERR_IO, NULL, "cannot list %s: %s", dir, strerror(errno));
    for (int i = 0; i < n && !s; i++) {
        char base[256];
        snprintf(base, sizeof base, "%.*s", (int)(strlen(names[i]->d_name) - 3), names[i]->d_name);
        for (int f = 0; vector_formats[f] && !s; f++) {
            if (!listed(formats, vector_formats[f])) continue;
            char out[300], tmp[320], quoted[700], set[760], logname[300], path[1400], final[1400];
            snprintf(out, sizeof out, "%s.%s", base, vector_formats[f]);
            snprintf(tmp, sizeof tmp, "%s.tmp", out);
            snprintf(set, sizeof set, "format='%s'; outfile=%s", vector_formats[f],
                     br_gnuplot_quote(tmp, quoted, sizeof quoted));
            snprintf(logname, sizeof logname, ".%s.log", names[i]->d_name);
            char *argv[] = {"gnuplot", "-e", set, names[i]->d_name, NULL};
            int status, spawn_error;
            snprintf(path, sizeof path, "%s/%s", dir, tmp);
            snprintf(final, sizeof final, "%s/%s", dir, out);
            char log[1400];
            snprintf(log, sizeof log, "%s/%s", dir, logname);
            s = br_child_run(dir, argv, logname, hooks ? hooks->cancel : NULL, &status,
                             &spawn_error);
            unlink(log);
            if (s == BR_INTERRUPTED) {
                unlink(path);
                s = br_fail(err, BR_INTERRUPTED, NULL, "interrupted while drawing %s", final);
            } else if (s) {
                s = br_fail(err, BR_ERR_IO, NULL, "cannot run gnuplot (%s)", strerror(spawn_error));
            } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
                       !vector_complete(path, vector_formats[f])) {
                unlink(path);
                s = br_fail(err, BR_ERR_IO, NULL, "gnuplot could not draw %s", final);
            } else if (rename(path, final) != 0) {
                s = br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", final, strerror(errno));
            }
        }
    }
    for (int i = 0; i < n; i++) free(names[i]);
    free(names);
    return s;
}

enum br_status br_run_figure(const char *dir, const char *script, const char *png,
                             const struct br_hooks *hooks, struct br_error *err)
{
    return br_run_gnuplot(dir, script, png, hooks ? hooks->cancel : NULL, err);
}
