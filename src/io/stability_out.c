/* mode-3 outputs: eig_data.m, eigenvalue tables, sweep tables and figures */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/error.h"
#include "io.h"

static void matrix(FILE *fp, const char *name, const double *A, int n)
{
    fprintf(fp, "%s = [\n", name);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) fprintf(fp, " % .17g", A[i * n + j]);
        fprintf(fp, i + 1 < n ? ";\n" : "\n");
    }
    fprintf(fp, "];\n");
}

enum br_status br_write_eig_data(const char *dir, const double *A_raw, int n_raw,
                                 const double *A_tangent, int n_tangent, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "eig_data.m", err);
    if (s) return s;
    fprintf(f.fp,
            "%% beamrider linearisation: the Jacobian d(xdot)/dx at \"Inputs for linearization\".\n"
            "%% A: the memo's raw state x = [r_O(3) q(4, scalar last) v_O(3) w(3) hinge...];\n"
            "%%    the quaternion's four components give one spurious zero eigenvalue, and each\n"
            "%%    locked hinge coordinate or rate another.\n"
            "%% A_tangent: attitude as a rotation vector, x = [r_O(3) theta(3) v_O(3) w(3) ...].\n"
            "%% eig(A) gives the eigenvalues (1/s).\n");
    matrix(f.fp, "A", A_raw, n_raw);
    matrix(f.fp, "A_tangent", A_tangent, n_tangent);
    return br_atomic_commit(&f, err);
}

enum br_status br_write_modes_csv(const char *dir, const struct br_stability *const *results,
                                  const char *const *labels, int count, struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "eigenvalues.csv", err);
    if (s) return s;
    fprintf(f.fp, "test,index,re,im,abs,freq_rad_s,freq_hz,damping_ratio,mode\n");
    for (int r = 0; r < count; r++)
        for (int k = 0; k < results[r]->n; k++) {
            const struct br_mode *md = &results[r]->mode[k];
            fprintf(f.fp, "%s,%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%s\n", labels[r], k + 1,
                    md->re, md->im, hypot(md->re, md->im), md->freq, md->freq / (2 * M_PI),
                    md->damping_ratio, br_mode_kind_name(md->kind));
        }
    return br_atomic_commit(&f, err);
}

enum br_status br_write_sweep(const char *dir, const struct br_sweep_axis *axes, int naxes,
                              const struct br_sweep_point *points, int count, int plot,
                              struct br_error *err)
{
    struct br_atomic_file f;
    enum br_status s = br_atomic_open(&f, dir, "sweep.csv", err);
    if (s) return s;
    int nmodes = 0, floquet = 0;
    for (int i = 0; i < count; i++) {
        if (points[i].status == BR_OK && points[i].eig.n > nmodes) nmodes = points[i].eig.n;
        floquet |= points[i].has_floquet;
    }
    const struct br_param_info *i0 = br_param_find(axes[0].name);
    fprintf(f.fp, "%s_%s", axes[0].name, i0 && i0->unit[0] ? i0->unit : "1");
    if (naxes > 1) {
        const struct br_param_info *i1 = br_param_find(axes[1].name);
        fprintf(f.fp, ",%s_%s", axes[1].name, i1 && i1->unit[0] ? i1->unit : "1");
    }
    fprintf(f.fp, ",status,power_MW,verdict,max_growth_1_s");
    if (floquet) fprintf(f.fp, ",floquet_verdict,floquet_max_growth_1_s");
    for (int k = 1; k <= nmodes; k++) fprintf(f.fp, ",re%d_1_s,im%d_rad_s", k, k);
    fputc('\n', f.fp);
    for (int i = 0; i < count; i++) {
        const struct br_sweep_point *pt = &points[i];
        fprintf(f.fp, "%.10g", pt->value[0]);
        if (naxes > 1) fprintf(f.fp, ",%.10g", pt->value[1]);
        if (pt->status != BR_OK) {
            fprintf(f.fp, ",%s,,,", br_status_string(pt->status));
            if (floquet) fprintf(f.fp, ",,");
            for (int k = 0; k < nmodes; k++) fprintf(f.fp, ",,");
            fputc('\n', f.fp);
            continue;
        }
        fprintf(f.fp, ",ok,%.10g,%s,%.6e", pt->power * 1e-6, br_verdict_name(pt->eig.verdict),
                pt->eig.max_growth);
        if (floquet) {
            if (pt->has_floquet)
                fprintf(f.fp, ",%s,%.6e", br_verdict_name(pt->floquet.verdict),
                        pt->floquet.max_growth);
            else
                fprintf(f.fp, ",,");
        }
        for (int k = 0; k < nmodes; k++)
            if (k < pt->eig.n) fprintf(f.fp, ",%.10e,%.10e", pt->eig.mode[k].re, pt->eig.mode[k].im);
            else fprintf(f.fp, ",,");
        fputc('\n', f.fp);
    }
    s = br_atomic_commit(&f, err);
    if (s || !plot) return s;

    s = br_atomic_open(&f, dir, "sweep.gp", err);
    if (s) return s;
    const char *unit = i0 && i0->unit[0] ? i0->unit : "";
    fprintf(f.fp, "# beamrider sweep; run again with: gnuplot sweep.gp (in this directory)\n"
                  "set terminal pngcairo noenhanced size 1200,900 font ',10'\n"
                  "if (!exists('outfile')) outfile = 'sweep.png'\n"
                  "set output outfile\n"
                  "set datafile separator ','\n"
                  "set grid\n");
    int c0 = naxes > 1 ? 7 : 6; /* first re column */
    if (floquet) c0 += 2;
    if (naxes == 1) {
        fprintf(f.fp,
                "set multiplot layout %d,1 title 'beamrider: eigenvalues against %s'\n"
                "set xlabel '%s (%s)'\n"
                "set ylabel 'real part (1/s)'\n"
                "plot for [k=0:%d] 'sweep.csv' using 1:(column(%d+2*k)) with points pt 7 ps 0.6 "
                "notitle\n"
                "set ylabel '|imaginary part| (rad/s)'\n"
                "plot for [k=0:%d] 'sweep.csv' using 1:(abs(column(%d+2*k))) with points pt 7 "
                "ps 0.6 notitle\n",
                floquet ? 3 : 2, axes[0].name, axes[0].name, unit, nmodes - 1, c0, nmodes - 1,
                c0 + 1);
        if (floquet) /* with spin the instantaneous eigenvalues are no test: show both */
            fprintf(f.fp,
                    "set ylabel 'largest growth rate (1/s)'\n"
                    "set key top left\n"
                    "plot 'sweep.csv' using 1:5 with linespoints pt 7 ps 0.6 title "
                    "'instantaneous Jacobian (not a valid test with spin)', "
                    "'' using 1:7 with linespoints pt 5 ps 0.6 title 'Floquet: log|mu| / T'\n");
        fprintf(f.fp, "unset multiplot\n");
    } else {
        const struct br_param_info *i1 = br_param_find(axes[1].name);
        fprintf(f.fp,
                "set title 'beamrider: largest growth rate (1/s); 0 = neutrally stable'\n"
                "set xlabel '%s (%s)'; set ylabel '%s (%s)'\n"
                "set view map\n"
                "plot 'sweep.csv' using 1:2:(column(%d) > 0 ? column(%d) : 0) with image notitle\n",
                axes[0].name, unit, axes[1].name, i1 && i1->unit[0] ? i1->unit : "",
                floquet ? 8 : 6, floquet ? 8 : 6); /* with spin: the Floquet growth rate */
    }
    s = br_atomic_commit(&f, err);
    if (s) return s;
    return br_run_gnuplot(dir, "sweep.gp", "sweep.png", err);
}
