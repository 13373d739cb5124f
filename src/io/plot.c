/* figures drawn by gnuplot: a script beside the data, run to make a PNG */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "io.h"

extern char **environ;

enum br_status br_run_gnuplot(const char *dir, const char *script, const char *png,
                                  struct br_error *err)
{
    char log[1100], tmp[1100], final[1100];
    snprintf(log, sizeof log, "%s/.%s.log", dir, script);
    snprintf(tmp, sizeof tmp, "%s/%s.tmp", dir, png);
    snprintf(final, sizeof final, "%s/%s", dir, png);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addchdir_np(&fa, dir);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    char logname[300];
    snprintf(logname, sizeof logname, ".%s.log", script);
    posix_spawn_file_actions_addopen(&fa, 2, logname, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    char setout[1200];
    snprintf(setout, sizeof setout, "outfile='%s.tmp'", png);
    char *argv[] = {"gnuplot", "-e", setout, (char *)script, NULL};
    pid_t pid;
    int rc = posix_spawnp(&pid, "gnuplot", &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        unlink(log);
        return br_fail(err, BR_ERR_IO, NULL, "cannot run gnuplot (%s); the data files are written",
                       strerror(rc));
    }
    int status;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return br_fail(err, BR_ERR_IO, NULL, "lost gnuplot: %s", strerror(errno));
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
    double h[2] = {p->r1[axis], p->r1[2]};
    double b[2] = {h[0] - p->r2[axis], h[1] - p->r2[2]};
    fprintf(fp, "\n\n0 0\n%.6g %.6g\n%.6g %.6g\n\n\n%.6g %.6g\nEOD\n", h[0], h[1], b[0], b[1],
            b[0], b[1]);
}

/* a long run's first and last 100 s side by side, like the memo's Figures 20a and 21:
 * position, attitude, and the hinge deflections */
static enum br_status plot_ends(const char *dir, double tf, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "simulation_ends.gp", err);
    if (s) return s;
    fprintf(f.fp,
            "# beamrider: the first and the last 100 s of a long run (memo Figures 20a, 21).\n"
            "# Run again with: gnuplot simulation_ends.gp (in this directory)\n"
            "set terminal pngcairo noenhanced size 1400,1200 font ',10'\n"
            "if (!exists('outfile')) outfile = 'simulation_ends.png'\n"
            "set output outfile\n"
            "set datafile separator ','\n"
            "set grid\n"
            "set key top right font ',8'\n"
            "deg = 180 / pi\n"
            "tf = %.9g\n"
            "set multiplot layout 3,2 title 'beamrider: first and last 100 s' font ',13'\n",
            tf);
    const char *ranges[2] = {"[0:100]", "[tf-100:tf]"};
    const char *names[2] = {"first 100 s", "last 100 s"};
    const char *rows[3][2] = {
        {"reflector CM position", "using 1:2 with lines title 'x (m)', '' using 1:3 with lines "
                                  "title 'y (m)', '' using 1:4 with lines title 'z (m)'"},
        {"attitude", "using 1:12 with lines title 'tilt (deg)', '' using 1:(2*asin($10)*deg) "
                     "with lines title 'yaw ~ 2 asin q3 (deg)'"},
        {"hinge deflections", "using 1:($13*deg) with lines title 'hinge 1 (deg)', '' using "
                              "1:($14*deg) with lines title 'hinge 2 (deg)'"}};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 2; c++)
            fprintf(f.fp, "set title '%s, %s'; set xlabel 't (s)'\nplot %s 'simulation.csv' %s\n",
                    rows[r][0], names[c], ranges[c], rows[r][1]);
    fprintf(f.fp, "unset multiplot\n");
    s = br_atomic_commit(&f, err);
    if (s) return s;
    return br_run_gnuplot(dir, "simulation_ends.gp", "simulation_ends.png", err);
}

enum br_status br_plot_simulation(const char *dir, const struct br_model *m, double t_end,
                                  struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "simulation.gp", err);
    if (s) return s;
    struct br_mass_props v;
    br_model_mass_props(m, BR_BODY_VEHICLE, &v);
    FILE *fp = f.fp;
    fprintf(fp, "# beamrider time simulation, laid out like the memo's Figure 18.\n"
                "# Run again with: gnuplot simulation.gp (in this directory)\n");
    profile_block(fp, "along_y", m, 0); /* x-z cut: the reflector seen along y */
    profile_block(fp, "along_x", m, 1); /* y-z cut: seen along x */
    fprintf(fp,
            "set terminal pngcairo noenhanced size 1500,1350 font ',10'\n"
            "if (!exists('outfile')) outfile = 'simulation.png'\n"
            "set output outfile\n"
            "set datafile separator ','\n"
            "set key top right font ',8'\n"
            "set grid\n"
            "cz0 = %.9g  # vehicle CM z at the null state (m)\n"
            "set multiplot layout 3,3 title 'beamrider: time simulation' font ',13'\n"
            "set title 'reflector CM, YZ plane'; set xlabel 'y (m)'; set ylabel 'z (m)'\n"
            "plot 'simulation.csv' using 3:4 with lines lw 1 notitle\n"
            "set title 'reflector CM, XZ plane'; set xlabel 'x (m)'; set ylabel 'z (m)'\n"
            "plot 'simulation.csv' using 2:4 with lines lw 1 notitle\n"
            "set title 'reflector CM, XY plane'; set xlabel 'x (m)'; set ylabel 'y (m)'\n"
            "set size ratio -1\n"
            "plot 'simulation.csv' using 2:3 with lines lw 1 notitle\n"
            "set size noratio\n"
            "set title 'tilt of the reflector axis'; set xlabel 't (s)'; set ylabel 'tilt (deg)'\n"
            "plot 'simulation.csv' using 1:12 with lines notitle\n"
            "set title 'vehicle CM displacement'; set xlabel 't (s)'; set ylabel 'm'\n"
            "plot 'simulation.csv' using 1:5 with lines title 'x', '' using 1:6 with lines "
            "title 'y', '' using 1:($7-cz0) with lines title 'z - z_0'\n"
            "set title 'reflector CM speed'; set xlabel 't (s)'; set ylabel 'speed (m/s)'\n"
            "plot 'simulation.csv' using 1:18 with lines notitle\n"
            "set datafile separator whitespace\n"
            "set size ratio -1\n"
            "set title 'vehicle seen along x'; set xlabel 'y_A (m)'; set ylabel 'z_A (m)'\n"
            "plot $along_x index 0 with lines lw 2 title 'reflector', '' index 1 with lines "
            "title 'mast', '' index 2 with points pt 7 ps 2 title 'ball'\n"
            "set title 'vehicle seen along y'; set xlabel 'x_A (m)'; set ylabel 'z_A (m)'\n"
            "plot $along_y index 0 with lines lw 2 title 'reflector', '' index 1 with lines "
            "title 'mast', '' index 2 with points pt 7 ps 2 title 'ball'\n"
            "set size noratio\n"
            "set datafile separator ','\n"
            "set title 'beam flux at the reflector CM'; set xlabel 't (s)'; set ylabel 'W/m^2'\n"
            "plot 'simulation.csv' using 1:24 with lines notitle\n"
            "unset multiplot\n",
            v.cm[2]);
    s = br_atomic_commit(&f, err);
    if (!s) s = br_run_gnuplot(dir, "simulation.gp", "simulation.png", err);
    if (s || t_end < 300.0) return s;
    return plot_ends(dir, t_end, err);
}

enum br_status br_run_figure(const char *dir, const char *script, const char *png,
                             struct br_error *err)
{
    return br_run_gnuplot(dir, script, png, err);
}
