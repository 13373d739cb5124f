/* mode-2 outputs (bnd_data.m, boundary and basin tables and figures) and checkpoints */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "core/error.h"
#include "io.h"

/* ---- checkpoints --------------------------------------------------------------------------- */

struct br_checkpoint {
    FILE *fp;
    char path[1100];
    double last_sync;
};

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void br_domain_key(const struct br_params *p, const char *what, char *key, size_t size)
{
    /* FNV-1a over the inputs' bytes: the struct is zero-filled where it has padding */
    uint64_t h = 1469598103934665603ULL;
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < sizeof *p; i++) h = (h ^ b[i]) * 1099511628211ULL;
    for (const char *c = what; *c; c++) h = (h ^ (unsigned char)*c) * 1099511628211ULL;
    snprintf(key, size, "%016llx", (unsigned long long)h);
}

/* read one checkpoint file's complete lines into the cache */
static enum br_status load(const char *path, const char *key, struct br_domain_cache *cache,
                           int *loaded, struct br_error *err)
{
    FILE *fp = fopen(path, "r");
    if (!fp) return br_fail(err, BR_ERR_IO, NULL, "cannot read %s: %s", path, strerror(errno));
    char line[512];
    int lineno = 0;
    enum br_status s = BR_OK;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        size_t n = strlen(line);
        if (n == 0 || line[n - 1] != '\n') break; /* a line cut short by a kill: not a result */
        if (lineno == 1) {
            char k[64] = "";
            if (sscanf(line, "# beamrider checkpoint %63s", k) != 1 || strcmp(k, key) != 0) {
                s = br_fail(err, BR_ERR_INPUT, "checkpoint",
                            "%s belongs to other inputs (key %s, these are %s): remove it or "
                            "run with the inputs that made it",
                            path, k, key);
                break;
            }
            continue;
        }
        struct br_domain_point pt;
        int status;
        if (sscanf(line, "%lf %lf %lf %d %lf", &pt.value[0], &pt.value[1], &pt.value[2], &status,
                   &pt.t_end) != 5) {
            s = br_fail(err, BR_ERR_INPUT, "checkpoint", "%s:%d: not a checkpoint line", path,
                        lineno);
            break;
        }
        pt.status = (enum br_status)status;
        if (br_domain_cache_put(cache, &pt)) {
            s = br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the checkpoint");
            break;
        }
        (*loaded)++;
    }
    fclose(fp);
    return s;
}

enum br_status br_checkpoint_open(const char *dir, const char *name, int rank, const char *key,
                                  int resume, struct br_domain_cache *cache, int *loaded,
                                  struct br_checkpoint **out, struct br_error *err)
{
    *loaded = 0;
    *out = NULL;
    char prefix[300], own[320];
    snprintf(prefix, sizeof prefix, "%s.", name);
    snprintf(own, sizeof own, "%s.%d", name, rank);
    DIR *d = opendir(dir);
    if (!d) return br_fail(err, BR_ERR_IO, NULL, "cannot read %s: %s", dir, strerror(errno));
    struct dirent *e;
    enum br_status s = BR_OK;
    while (!s && (e = readdir(d))) {
        if (strncmp(e->d_name, prefix, strlen(prefix)) != 0) continue;
        char path[1100];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        /* other ranks may be creating theirs right now: only this rank's own file refuses a
         * fresh start; a resume reads every rank's (results are keyed to the inputs) */
        if (!resume && !strcmp(e->d_name, own))
            s = br_fail(err, BR_ERR_INPUT, "checkpoint",
                        "%s exists: continue it with --resume, or remove it to start again",
                        path);
        else if (resume)
            s = load(path, key, cache, loaded, err);
    }
    closedir(d);
    if (s) return s;
    struct br_checkpoint *c = calloc(1, sizeof *c);
    if (!c) return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the checkpoint");
    snprintf(c->path, sizeof c->path, "%s/%s.%d", dir, name, rank);
    int exists = access(c->path, F_OK) == 0;
    c->fp = fopen(c->path, "a");
    if (!c->fp) {
        free(c);
        return br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", c->path, strerror(errno));
    }
    if (!exists) fprintf(c->fp, "# beamrider checkpoint %s\n", key);
    fflush(c->fp);
    c->last_sync = wall();
    *out = c;
    return BR_OK;
}

void br_checkpoint_append(void *ctx, const struct br_domain_point *pt)
{
    struct br_checkpoint *c = ctx;
    if (!c || !c->fp) return;
    fprintf(c->fp, "%.17g %.17g %.17g %d %.17g\n", pt->value[0], pt->value[1], pt->value[2],
            (int)pt->status, pt->t_end);
    fflush(c->fp); /* a killed process loses nothing it finished */
    double now = wall();
    if (now - c->last_sync > 1.0) { /* and a crashed machine at most a second */
        fsync(fileno(c->fp));
        c->last_sync = now;
    }
}

void br_checkpoint_close(struct br_checkpoint *c, int done)
{
    if (!c) return;
    if (c->fp) fclose(c->fp);
    if (done) unlink(c->path);
    free(c);
}

void br_checkpoint_remove_all(const char *dir, const char *name)
{
    char prefix[300];
    snprintf(prefix, sizeof prefix, "%s.", name);
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d)))
        if (!strncmp(e->d_name, prefix, strlen(prefix))) {
            char path[1100];
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
    closedir(d);
}

/* ---- boundary -------------------------------------------------------------------------------- */

enum br_status br_write_boundary(const char *dir, const double *x, const double *y, int n,
                                 int symmetric, int plot, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "bnd_data.m", err);
    if (s) return s;
    fprintf(f.fp, "%% beamrider boundary search (the memo's mode 2): boundary points (x*, y*), m\n");
    fprintf(f.fp, "bndry = [\n");
    for (int i = 0; i < n; i++) fprintf(f.fp, " %.10g %.10g\n", x[i], y[i]);
    fprintf(f.fp, "];\n");
    if (symmetric) {
        /* the four quadrants in order round the origin */
        fprintf(f.fp, "%% reflected into all quadrants (the case is symmetric in x and y)\n"
                      "bndry_full = [\n");
        for (int q = 0; q < 4; q++)
            for (int k = 0; k < n; k++) {
                int i = q % 2 ? n - 1 - k : k;
                fprintf(f.fp, " %.10g %.10g\n", (q == 1 || q == 2 ? -1 : 1) * x[i],
                        (q >= 2 ? -1 : 1) * y[i]);
            }
        fprintf(f.fp, "];\n");
    }
    if ((s = br_atomic_commit(&f, err))) return s;
    if ((s = br_atomic_open(&f, dir, "boundary.csv", err))) return s;
    fprintf(f.fp, "x_m,y_m,quadrant\n");
    for (int q = 0; q < (symmetric ? 4 : 1); q++)
        for (int k = 0; k < n; k++) {
            int i = q % 2 ? n - 1 - k : k;
            fprintf(f.fp, "%.10g,%.10g,%d\n", (q == 1 || q == 2 ? -1 : 1) * x[i],
                    (q >= 2 ? -1 : 1) * y[i], q + 1);
        }
    if ((s = br_atomic_commit(&f, err)) || !plot) return s;
    if ((s = br_atomic_open(&f, dir, "boundary.gp", err))) return s;
    fprintf(f.fp, "# beamrider boundary; run again with: gnuplot boundary.gp (in this directory)\n"
                  "set terminal pngcairo noenhanced size 800,800 font ',10'\n"
                  "if (!exists('outfile')) outfile = 'boundary.png'\n"
                  "set output outfile\n"
                  "set datafile separator ','\n"
                  "set grid\nset size ratio -1\n"
                  "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
                  "set title 'domain of stability: initial reflector CM offsets that stay bounded'\n"
                  "set xlabel 'x (m)'; set ylabel 'y (m)'\n"
                  "plot 'boundary.csv' using 1:2 with linespoints pt 7 ps 0.5 title 'boundary'\n");
    if ((s = br_atomic_commit(&f, err))) return s;
    return br_run_gnuplot(dir, "boundary.gp", "boundary.png", err);
}

/* ---- maps ------------------------------------------------------------------------------------ */

enum br_status br_write_domain(const char *dir, const struct br_sweep_axis *axes, int naxes,
                               const struct br_domain_point *pts, int count, double final_time,
                               const double *rays, int nrays, int plot, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "domain.csv", err);
    if (s) return s;
    for (int a = 0; a < naxes; a++) {
        const struct br_param_info *info = br_param_find(axes[a].name);
        fprintf(f.fp, "%s_%s,", axes[a].name, info && info->unit[0] ? info->unit : "1");
    }
    fprintf(f.fp, "bounded,ended_by,t_end_s\n");
    for (int i = 0; i < count; i++) {
        for (int a = 0; a < naxes; a++) fprintf(f.fp, "%.10g,", pts[i].value[a]);
        fprintf(f.fp, "%d,%s,%.6g\n", pts[i].status == BR_OK,
                pts[i].status == BR_OK ? "final time" : br_status_string(pts[i].status),
                pts[i].t_end);
    }
    if ((s = br_atomic_commit(&f, err))) return s;
    if (rays && nrays > 0) {
        if ((s = br_atomic_open(&f, dir, "rays.csv", err))) return s;
        fprintf(f.fp, "angle_deg,r_m,x_m,y_m\n");
        for (int k = 0; k <= nrays; k++) { /* closed curve: the first ray again */
            int i = k % nrays;
            double a = 2 * M_PI * i / nrays;
            if (isnan(rays[i])) fprintf(f.fp, "%.6g,,,\n", a * 180 / M_PI);
            else fprintf(f.fp, "%.6g,%.10g,%.10g,%.10g\n", a * 180 / M_PI, rays[i],
                         rays[i] * cos(a), rays[i] * sin(a));
        }
        if ((s = br_atomic_commit(&f, err))) return s;
    }
    if (!plot || naxes != 2) return BR_OK;
    if ((s = br_atomic_open(&f, dir, "domain.gp", err))) return s;
    const struct br_param_info *i0 = br_param_find(axes[0].name), *i1 = br_param_find(axes[1].name);
    char xl[200], yl[200], qx[410], qy[410];
    snprintf(xl, sizeof xl, "%s%s%s%s", axes[0].name, i0 && i0->unit[0] ? " (" : "",
             i0 && i0->unit[0] ? i0->unit : "", i0 && i0->unit[0] ? ")" : "");
    snprintf(yl, sizeof yl, "%s%s%s%s", axes[1].name, i1 && i1->unit[0] ? " (" : "",
             i1 && i1->unit[0] ? i1->unit : "", i1 && i1->unit[0] ? ")" : "");
    fprintf(f.fp,
            "# beamrider basin map; run again with: gnuplot domain.gp (in this directory)\n"
            "set terminal pngcairo noenhanced size 900,800 font ',10'\n"
            "if (!exists('outfile')) outfile = 'domain.png'\n"
            "set output outfile\n"
            "set datafile separator ','\n"
            "set title 'basin: time each run stayed bounded (s); %g s = bounded throughout'\n"
            "set xlabel %s; set ylabel %s\n"
            "set size ratio -1\n"
            "set cbrange [0:%g]\n"
            "set cblabel 'time the run stayed bounded (s)'\n"
            "set palette defined (0 '#7f0000', 0.5 '#ff7f00', 0.95 '#ffff99', 1 '#2b83ba')\n"
            "plot 'domain.csv' using 1:2:5 with image notitle%s\n",
            final_time, br_gnuplot_quote(xl, qx, sizeof qx), br_gnuplot_quote(yl, qy, sizeof qy),
            final_time,
            rays && nrays > 0 ? ", 'rays.csv' using 3:4 with lines lw 2 lc 'black' title "
                                "'boundary (bisected along rays)'"
                              : "");
    if ((s = br_atomic_commit(&f, err))) return s;
    return br_run_gnuplot(dir, "domain.gp", "domain.png", err);
}

enum br_status br_write_overlay(const char *out_dir, const char *const *dirs,
                                const char *const *labels, int n, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, out_dir, "overlay.gp", err);
    if (s) return s;
    fprintf(f.fp, "# beamrider: boundaries overlaid; run again with: gnuplot overlay.gp\n"
                  "set terminal pngcairo noenhanced size 900,900 font ',10'\n"
                  "if (!exists('outfile')) outfile = 'overlay.png'\n"
                  "set output outfile\n"
                  "set datafile separator ','\n"
                  "set grid\nset size ratio -1\nset key below vertical maxrows 4\n"
                  "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
                  "set title 'domains of stability'\n"
                  "set xlabel 'x (m)'; set ylabel 'y (m)'\n"
                  "plot ");
    for (int i = 0; i < n; i++) {
        char csv[1100], qcsv[2210], qlabel[1030];
        snprintf(csv, sizeof csv, "%s/boundary.csv", dirs[i]);
        fprintf(f.fp, "%s%s using 1:2 with linespoints pt 7 ps 0.4 title %s", i ? ", " : "",
                br_gnuplot_quote(csv, qcsv, sizeof qcsv),
                br_gnuplot_quote(labels[i], qlabel, sizeof qlabel));
    }
    fprintf(f.fp, "\n");
    if ((s = br_atomic_commit(&f, err))) return s;
    return br_run_gnuplot(out_dir, "overlay.gp", "overlay.png", err);
}
