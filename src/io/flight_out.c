/* the acceleration run's files: flight.csv and the figure flight.png (flight.gp redraws it) */
#include <math.h>
#include <stdio.h>

#include "core/error.h"
#include "io.h"

static enum br_status write_rows(const char *dir, const struct br_flight_row *rows, long n,
                                 struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "flight.csv", err);
    if (s) return s;
    fprintf(f.fp, "time_s,proper_time_s,beta,gamma,distance_m,thrust_N,incident_W,absorbed_W,"
                  "offset_m,tilt_deg,temperature_K,x_m,y_m,vx_m_s,vy_m_s\n");
    for (long k = 0; k < n; k++) {
        const struct br_flight_row *r = &rows[k];
        const struct br_flight_sample *q = &r->sample;
        fprintf(f.fp,
                "%.12g,%.12g,%.12g,%.12g,%.12g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                "%.10g,%.10g\n",
                q->time, q->proper_time, q->beta, q->gamma, q->distance, q->thrust, q->incident,
                q->absorbed, q->offset, q->tilt * 180.0 / M_PI, q->temperature, r->position[0],
                r->position[1], r->velocity[0], r->velocity[1]);
    }
    return br_atomic_commit(&f, err);
}

static enum br_status write_figure(const char *dir, const char *title, int temperature,
                                   const struct br_hooks *hooks, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "flight.gp", err);
    if (s) return s;
    char term[600], quoted[400];
    FILE *fp = f.fp;
    fprintf(fp,
            "# beamrider accelerate; run again with: gnuplot flight.gp (in this directory)\n"
            "%s"
            "if (!exists('outfile')) outfile = 'flight.png'\n"
            "set output outfile\n"
            "set datafile separator ','\n"
            "set grid\n"
            "set key top left font ',9'\n"
            "set multiplot layout 2,2 title %s\n"
            "set xlabel 'lab time (s)'\nset ylabel 'speed (fraction of c)'\n"
            "set y2label 'distance (m)'\nset y2tics\nset format y2 '%%.1s%%c'\n"
            "plot 'flight.csv' using 1:3 with lines lw 1.5 lc rgb '#1b9e77' title 'beta', "
            "'' using 1:5 axes x1y2 with lines lw 1.5 lc rgb '#d95f02' title 'distance'\n"
            "unset y2label\nunset y2tics\n"
            "set format x '%%.1s%%c'\nset xlabel 'distance along the beam (m)'\n",
            br_gnuplot_terminal(1300, 950, 10, term, sizeof term),
            br_gnuplot_quote(title, quoted, sizeof quoted));
    if (temperature)
        fprintf(fp, "set ylabel 'hottest element (K)'\n"
                    "plot 'flight.csv' using 5:11 with lines lw 1.5 lc rgb '#e7298a' "
                    "title 'temperature'\n");
    else
        fprintf(fp, "set ylabel 'thrust (N)'\n"
                    "plot 'flight.csv' using 5:6 with lines lw 1.5 lc rgb '#e7298a' "
                    "title 'thrust (no emissivities: no temperature)'\n");
    fprintf(fp, "set ylabel 'off the beam axis (m)'\n"
                "plot 'flight.csv' using 5:9 with lines lw 1.5 lc rgb '#7570b3' title "
                "'reflector origin from the axis'\n"
                "set ylabel 'tilt from the beam axis (deg)'\n"
                "plot 'flight.csv' using 5:10 with lines lw 1.5 lc rgb '#66a61e' title 'tilt'\n"
                "unset multiplot\n");
    s = br_atomic_commit(&f, err);
    if (s) return s;
    return br_run_figure(dir, "flight.gp", "flight.png", hooks, err);
}

enum br_status br_write_flight(const char *dir, const char *title,
                               const struct br_flight_row *rows, long n, int plot,
                               const struct br_hooks *hooks, struct br_error *err)
{
    enum br_status s = write_rows(dir, rows, n, err);
    int temperature = 0;
    for (long k = 0; k < n; k++) temperature |= rows[k].sample.temperature > 0;
    if (!s && plot) s = write_figure(dir, title, temperature, hooks, err);
    return s;
}

/* ---- a sweep of the 1-D mission ------------------------------------------------------------ */

static const char *ending_name(enum br_mission_ending e)
{
    switch (e) {
    case BR_MISSION_ENDED_AT_LIMIT: return "end";
    case BR_MISSION_ENDED_SETTLED: return "settled";
    case BR_MISSION_ENDED_SHORT: return "short";
    case BR_MISSION_ENDED_FAR: return "far";
    }
    return "?";
}

enum br_status br_write_mission_sweep(const char *dir, const char *title, const char *name,
                                      const char *unit, const double *values,
                                      const struct br_mission_params *params,
                                      const struct br_mission_result *results, long n, int plot,
                                      const struct br_hooks *hooks, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "mission_sweep.csv", err);
    if (s) return s;
    fprintf(f.fp, "%s%s%s,sail_size_m,sail_mass_kg,payload_kg,power_W,a0_m_s2,l0_m,time_s,"
                  "proper_time_s,distance_m,beta,time_l0_s,beta_l0,time_off_s,beta_off,ending\n",
            name, unit[0] ? "_" : "", unit);
    for (long k = 0; k < n; k++) {
        const struct br_mission_params *p = &params[k];
        const struct br_mission_result *r = &results[k];
        fprintf(f.fp,
                "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,"
                "%.12g,%.12g,%s\n",
                values[k], p->sail_size, p->sail_mass, p->payload_mass, p->power, r->a0, r->l0,
                r->end.t, r->end.tau, r->end.x, r->end.beta, r->at_l0.t, r->at_l0.beta,
                r->at_off.t, r->at_off.beta, ending_name(r->ending));
    }
    s = br_atomic_commit(&f, err);
    if (s || !plot) return s;
    if ((s = br_atomic_open(&f, dir, "mission_sweep.gp", err))) return s;
    char term[600], quoted[400], label[200], qlabel[260];
    snprintf(label, sizeof label, "%s%s%s%s", name, unit[0] ? " (" : "", unit, unit[0] ? ")" : "");
    int l0 = 0;
    for (long k = 0; k < n; k++) l0 |= results[k].reached_l0;
    fprintf(f.fp,
            "# beamrider accelerate --axial --sweep; run again with: gnuplot mission_sweep.gp\n"
            "%s"
            "if (!exists('outfile')) outfile = 'mission_sweep.png'\n"
            "set output outfile\n"
            "set datafile separator ','\n"
            "set grid\n"
            "set key top left font ',9'\n"
            "set title %s\n"
            "set xlabel %s\nset ylabel 'speed (fraction of c)'\n"
            "set y2label 'lab time to the end (s)'\nset y2tics\nset ytics nomirror\n"
            "plot 'mission_sweep.csv' using 1:11 with linespoints lw 1.5 pt 7 ps 0.6 "
            "lc rgb '#1b9e77' title 'final speed'%s, "
            "'' using 1:8 axes x1y2 with linespoints lw 1.5 pt 5 ps 0.6 lc rgb '#d95f02' "
            "title 'time to the end'\n",
            br_gnuplot_terminal(1000, 700, 10, term, sizeof term),
            br_gnuplot_quote(title, quoted, sizeof quoted),
            br_gnuplot_quote(label, qlabel, sizeof qlabel),
            l0 ? ", '' using 1:13 with linespoints lw 1.5 pt 9 ps 0.6 lc rgb '#7570b3' "
                 "title 'speed at L0'"
               : "");
    if ((s = br_atomic_commit(&f, err))) return s;
    return br_run_figure(dir, "mission_sweep.gp", "mission_sweep.png", hooks, err);
}
