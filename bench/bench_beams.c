/* ns per element of every radiation kernel variant (beam kind x optics x element set) beside
 * its operation-count bound (bench/README.md, the kernels' bound), and the memo's cos^n kernel
 * against the one before beams became types, timed in the same run.
 * usage: bench_beams [element_evaluations_per_timing=3e5] [beam kind label: only that one] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench_peak.h"
#include "bench_prerefactor.h"
#include "bench_util.h"
#include "core/curve.h"
#include "model.h"
#include "radiation/beam.h"

/* operations per element, counted from the loops of src/radiation/beams (bench/README.md): every
 * add, subtract, multiply, FMA, compare, select, min/max and vector integer operation is one;
 * divisions and square roots are counted apart, for the divider */
enum {
    OPS_EXP = 27,        /* fm_exp: clamp 2, reduction 4, powers 3, polynomial 11, 2^k 3, ends 4 */
    OPS_LOG = 22,        /* fm_log: 5 integer, exponent 1, f 2, powers 3, polynomial 6, sum 5 */
    OPS_CURVE = 17,      /* br_curve_at: u 2, inside 3, clamp 2, index 5, fraction 1, lerp 3 */
#ifdef BR_VECTOR_ACOS
    /* fm_acos, the C library's vector acos: its instructions but loads and returns, counted
     * from glibc 2.36's AVX-512 variant (42; the AVX2 one has 45): a polynomial in x^2 below
     * 1/2, above in (1 - x)/2 with its square root by a reciprocal estimate and Newton */
    OPS_ACOS = 42,
#else
    OPS_ACOS = 0, /* the scalar acos, a call per element: not counted */
#endif
    POINT_GEOMETRY = 21, /* s 3, |s|^2 3, s.e 3, s.n 3, lit 3, cos^2 2, amplitude 4 */
    POINT_CLOCK = 6,     /* s.x_ref 3, its square 1, |s_perp|^2 2 (and a division) */
    COLLIMATED_GEOMETRY = 17, /* q 3, q.e 3, e.n 3, rho^2 4 and its clamp 1, amplitude 3 */
    COLLIMATED_CLOCK = 6,     /* transverse x, y 3 each */
    SUMS_SPECULAR = 9,        /* g 1, specular share 2, six sums */
    SUMS_ABSORBED = 5,        /* share along the light 1, four sums */
    OPTICS_TABLE = OPS_CURVE - 3 + 3 * 3 + 7, /* one grid for rho_s, rho_d, tau; the shares */
};

struct count {
    double ops, div, sqrt;
};

struct kind {
    const char *label;
    const char *set[6]; /* name=value pairs, NULL-ended */
    int point;
    int clock; /* the pattern or profile depends on the clock angle */
    struct count profile;
    const char *note; /* what the bound leaves out */
};

struct optics {
    const char *label;
    const char *set[6];
};

#ifdef BR_VECTOR_ACOS
#define ACOS_NOTE "acos: the C library's vector one, counted"
#else
#define ACOS_NOTE "libm acos, scalar, not counted"
#endif

static char point_table[96], beam_table[96], optics_table[96];

static const struct kind kinds[] = {
    {"cosn", {"beam=cosn", NULL}, 1, 0, {OPS_LOG + 1 + OPS_EXP, 1, 0}, ""},
    {"cosn-elliptical",
     {"beam=cosn", "power_index_x=2.5", "power_index_y=2.2", NULL},
     1,
     1,
     {OPS_LOG + 2 + 2 * OPS_EXP + 2, 1, 0},
     ""},
    {"point-gaussian",
     {"beam=point-gaussian", "beam_divergence=30", NULL},
     1,
     0,
     {1 + 2 + OPS_ACOS + OPS_EXP, 0, 1},
     ACOS_NOTE},
    {"point-table",
     {"beam=point-table", point_table, NULL},
     1,
     0,
     {1 + OPS_ACOS + OPS_CURVE, 0, 1},
     ACOS_NOTE "; the pattern's gathers"},
    {"gaussian", {"beam=gaussian", "beam_waist=0.11", NULL}, 0, 0, {1 + OPS_EXP, 0, 0}, ""},
    {"supergaussian",
     {"beam=supergaussian", "beam_waist=0.11", "beam_order=4", NULL},
     0,
     0,
     {3 + OPS_LOG + 2 * OPS_EXP, 1, 0},
     ""},
    {"tophat", {"beam=tophat", "beam_radius=0.15", NULL}, 0, 0, {2, 0, 0}, ""},
    {"ring-4",
     {"beam=ring", "beam_waist=0.05", "ring_radius=0.06", "ring_lobes=4", NULL},
     0,
     1,
     {4 * (6 + OPS_EXP), 0, 0},
     ""},
    {"donut", {"beam=donut", "beam_waist=0.11", NULL}, 0, 0, {3 + OPS_EXP, 0, 0}, ""},
    {"table", {"beam=table", beam_table, NULL}, 0, 0, {OPS_CURVE, 0, 1}, "the profile's gathers"},
};
enum { KINDS = sizeof kinds / sizeof kinds[0] };

enum { SPECULAR, ABSORBING, FULL, TABLE, OPTICS };
static const struct optics optics[] = {
    {"specular", {NULL}},
    {"absorbing", {"reflectivity=0.9", NULL}},
    {"full",
     {"reflectivity=0.6", "diffuse=0.2", "transmittance=0.1", "emissivity_front=0.8",
      "emissivity_back=0.3", NULL}},
    {"table", {optics_table, NULL}},
};

/* the optics' share of a kernel: the sums, and in point kernels |s| and cos psi = s.n / |s| */
static struct count optics_count(int point, int o)
{
    struct count c = {SUMS_SPECULAR, 0, 0};
    if (o != SPECULAR) c.ops += SUMS_ABSORBED;
    if (o == FULL && point) c.ops += 1; /* the normal share scales with |s| */
    if (o == TABLE) c.ops += OPTICS_TABLE;
    if (point && (o == FULL || o == TABLE)) c.sqrt += 1;
    if (point && o == TABLE) c.div += 1;
    return c;
}

struct elements {
    const char *label;
    const char *set[4];
};
static const struct elements sets[] = {
    {"polar Gauss 8 x 32", {"quadrature=gauss", "gauss_radial=8", "gauss_angular=32", NULL}},
    {"memo grid N = 25", {"quadrature=memo", "elements=25", NULL}},
    {"polar Gauss 32 x 128", {"quadrature=gauss", "gauss_radial=32", "gauss_angular=128", NULL}},
};
enum { SETS = sizeof sets / sizeof sets[0] };

static void write_file(char *path, const char *text)
{
    strcpy(path, "/tmp/bench_beams_XXXXXX");
    int fd = mkstemp(path);
    if (fd < 0 || write(fd, text, strlen(text)) != (ssize_t)strlen(text)) exit(1);
    close(fd);
}

static int apply(struct br_params *p, const char *const *set)
{
    struct br_error err;
    for (int i = 0; set[i]; i++) {
        char name[64];
        const char *eq = strchr(set[i], '=');
        snprintf(name, sizeof name, "%.*s", (int)(eq - set[i]), set[i]);
        if (br_params_set(p, name, eq + 1, &err)) {
            fprintf(stderr, "bench_beams: %s: %s\n", set[i], err.message);
            return 1;
        }
    }
    return 0;
}

static struct br_model *model(int s, int k, int o)
{
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    if (apply(&p, sets[s].set) || apply(&p, kinds[k].set) || apply(&p, optics[o].set)) exit(1);
    struct br_model *m;
    struct br_error err;
    if (br_model_create(&p, &m, &err)) {
        fprintf(stderr, "bench_beams: %s x %s: %s\n", kinds[k].label, optics[o].label, err.message);
        exit(1);
    }
    return m;
}

/* the best of many short timings: on a shared machine the shortest is the one nobody else
 * interrupted */
enum { REPEATS = 15 };

/* the best of REPEATS timings of `calls` calls, ns per element */
static double time_kernel(const struct br_model *m, const struct br_beam_view *v, int calls,
                          double *sink)
{
    struct br_beam_view b = *v;
    double best = 1e30;
    for (int rep = 0; rep < REPEATS; rep++) {
        double t0 = bench_now();
        for (int c = 0; c < calls; c++) {
            double f[3], t[3];
            b.d.x += 1e-12; /* keep the calls from being folded */
            br_radiation_kernel(&m->el, &b, f, t);
            *sink += f[2] + t[0];
        }
        double dt = bench_now() - t0;
        if (dt < best) best = dt;
    }
    return best * 1e9 / ((double)calls * m->el.n);
}

static struct br_beam_view view_of(const struct br_model *m)
{
    struct br_state s;
    br_state_from_initial(m, &m->p.initial, &s);
    return br_beam_view(m, s.t, s.x, m->power);
}

/* the memo's kernel today against the one before the refactor: alternating timings, the best
 * of each, and whether their forces and torques agree bit for bit */
static void prerefactor(int s, int k, int o, double evaluations, double *sink)
{
    struct br_model *m = model(s, k, o);
    struct br_beam_view v = view_of(m);
    struct prerefactor_view old = {v.d,
                                   v.axis,
                                   v.xref,
                                   {0.5 * m->p.power_index[0], 0.5 * m->p.power_index[1]},
                                   m->optics.film->law.specular,
                                   m->optics.film->law.absorbed,
                                   v.scale};
    double fn[3], tn[3], fo[3], to[3];
    br_radiation_kernel(&m->el, &v, fn, tn);
    br_prerefactor_kernel(&m->el, &old, fo, to);
    int same = !memcmp(fn, fo, sizeof fn) && !memcmp(tn, to, sizeof tn);
    int calls = (int)(evaluations / m->el.n) + 1;
    double best_new = 1e30, best_old = 1e30;
    for (int rep = 0; rep < REPEATS; rep++) {
        double tn0 = bench_now();
        for (int c = 0; c < calls; c++) {
            v.d.x += 1e-12;
            br_radiation_kernel(&m->el, &v, fn, tn);
            *sink += fn[2];
        }
        double t1 = bench_now();
        for (int c = 0; c < calls; c++) {
            old.d.x += 1e-12;
            br_prerefactor_kernel(&m->el, &old, fo, to);
            *sink += fo[2];
        }
        double t2 = bench_now();
        if (t1 - tn0 < best_new) best_new = t1 - tn0;
        if (t2 - t1 < best_old) best_old = t2 - t1;
    }
    double per = 1e9 / ((double)calls * m->el.n);
    printf("  %-16s %-10s %-21s %5d  today %6.3f ns  before %6.3f ns  today/before %.3f  %s\n",
           kinds[k].label, optics[o].label, sets[s].label, m->el.n, best_new * per, best_old * per,
           best_new / best_old, same ? "bit-identical" : "DIFFERENT RESULTS");
    br_model_free(m);
}

int main(int argc, char **argv)
{
    double evaluations = bench_arg(argc, argv, 1, 3e5, "[element_evaluations_per_timing=3e5] [beam kind label]");
    if (!(evaluations >= 1e4 && evaluations <= 1e10)) evaluations = 3e5;
    const char *only = argc > 2 ? argv[2] : NULL;
    char text[2048] = "# theta (deg), relative G: cos^2.5 theta\n";
    for (int d = 0; d <= 90; d += 5)
        snprintf(text + strlen(text), sizeof text - strlen(text), "%d %.6f\n", d,
                 pow(cos(d * M_PI / 180.0), 2.5));
    char path[64];
    write_file(path, text);
    snprintf(point_table, sizeof point_table, "beam_table=%s", path);
    strcpy(text, "# rho (m), relative I: a Gaussian of w = 0.11 m\n");
    for (int r = 0; r <= 30; r++)
        snprintf(text + strlen(text), sizeof text - strlen(text), "%.3f %.6e\n", 0.01 * r,
                 exp(-2.0 * (0.01 * r / 0.11) * (0.01 * r / 0.11)));
    write_file(path, text);
    snprintf(beam_table, sizeof beam_table, "beam_table=%s", path);
    strcpy(text, "# psi (deg), rho_s, rho_d, tau: a film that reflects more at grazing\n"
                 "0 0.90 0.03 0.04\n30 0.905 0.03 0.035\n60 0.93 0.02 0.02\n90 0.98 0.01 0\n");
    write_file(optics_table, text);
    char optics_path[64];
    strcpy(optics_path, optics_table);
    snprintf(optics_table, sizeof optics_table, "optics_table=%s", optics_path);

    /* the peak and the clock are measured before each element set and at the end, and the best
     * taken; every variant is timed in two passes, and the faster kept: a moment when others use
     * the core would make a bound too loose or a kernel slow */
    double ghz = bench_clock_ghz();
    struct bench_peak peak = bench_peak_measure();
    static double ns[SETS][KINDS][OPTICS], ops[SETS][KINDS][OPTICS], div[SETS][KINDS][OPTICS],
        roots[SETS][KINDS][OPTICS];
    double sink = 0.0;
    for (int pass = 0; pass < 2; pass++)
        for (int s = 0; s < SETS; s++) {
            double g = bench_clock_ghz();
            if (g > ghz) ghz = g;
            struct bench_peak again = bench_peak_measure();
            if (again.fma_per_ns > peak.fma_per_ns) peak.fma_per_ns = again.fma_per_ns;
            if (again.div_per_ns > peak.div_per_ns) peak.div_per_ns = again.div_per_ns;
            if (again.sqrt_per_ns > peak.sqrt_per_ns) peak.sqrt_per_ns = again.sqrt_per_ns;
            for (int k = 0; k < KINDS; k++) {
                if (only && strcmp(only, kinds[k].label)) continue;
                for (int o = 0; o < OPTICS; o++) {
                    struct br_model *m = model(s, k, o);
                    struct br_beam_view v = view_of(m);
                    int calls = (int)(evaluations / m->el.n) + 1;
                    double t = time_kernel(m, &v, calls, &sink);
                    if (pass == 0 || t < ns[s][k][o]) ns[s][k][o] = t;
                    struct count g = {kinds[k].point ? POINT_GEOMETRY : COLLIMATED_GEOMETRY, 0, 0};
                    if (kinds[k].clock) {
                        g.ops += kinds[k].point ? POINT_CLOCK : COLLIMATED_CLOCK;
                        g.div += kinds[k].point;
                    }
                    struct count oc = optics_count(kinds[k].point, o), pc = kinds[k].profile;
                    ops[s][k][o] = g.ops + pc.ops + oc.ops;
                    div[s][k][o] = g.div + pc.div + oc.div;
                    roots[s][k][o] = g.sqrt + pc.sqrt + oc.sqrt;
                    br_model_free(m);
                }
            }
        }
    struct bench_peak again = bench_peak_measure();
    if (again.fma_per_ns > peak.fma_per_ns) peak.fma_per_ns = again.fma_per_ns;
    if (again.div_per_ns > peak.div_per_ns) peak.div_per_ns = again.div_per_ns;
    if (again.sqrt_per_ns > peak.sqrt_per_ns) peak.sqrt_per_ns = again.sqrt_per_ns;
    double ghz_end = bench_clock_ghz();
    if (ghz_end > ghz) ghz = ghz_end;

    printf(
        "machine: %.2f GHz (dependent multiplies); measured with the kernels' flags: %.1f FMA/ns "
        "(%.1f per cycle: vector width x FMA units), %.2f divisions/ns, %.2f square roots/ns"
        "\n",
        ghz, peak.fma_per_ns, peak.fma_per_ns / ghz, peak.div_per_ns, peak.sqrt_per_ns);
    printf("bound = max(ops / FMA rate, divisions / division rate + roots / root rate); "
           "ratio = measured / bound\n\n");
    int within = 0, total = 0;
    for (int s = 0; s < SETS; s++) {
        printf("== %s ==\n", sets[s].label);
        printf("  %-16s %-10s %5s %9s %9s %6s %5s  %s\n", "beam", "optics", "ops", "ns/elem",
               "bound", "ratio", "1.5x", "left out of the bound");
        double fastest[OPTICS];
        int fastest_kind[OPTICS];
        for (int o = 0; o < OPTICS; o++)
            fastest[o] = 1e30, fastest_kind[o] = 0;
        for (int k = 0; k < KINDS; k++) {
            if (only && strcmp(only, kinds[k].label)) continue;
            for (int o = 0; o < OPTICS; o++) {
                double t = ns[s][k][o];
                double bound =
                    fmax(ops[s][k][o] / peak.fma_per_ns,
                         div[s][k][o] / peak.div_per_ns + roots[s][k][o] / peak.sqrt_per_ns);
                int ok = t <= 1.5 * bound;
                within += ok;
                total++;
                if (t < fastest[o]) fastest[o] = t, fastest_kind[o] = k;
                char note[160];
                snprintf(note, sizeof note, "%s%s%s", kinds[k].note,
                         o == TABLE && *kinds[k].note ? "; " : "",
                         o == TABLE ? "the optics' gathers" : "");
                printf("  %-16s %-10s %5.0f %9.3f %9.3f %6.2f %5s  %s\n", kinds[k].label,
                       optics[o].label, ops[s][k][o], t, bound, t / bound, ok ? "yes" : "no", note);
            }
        }
        printf("  fastest:");
        for (int o = 0; o < OPTICS; o++)
            printf(" %s %s %.3f ns%s", optics[o].label, kinds[fastest_kind[o]].label, fastest[o],
                   o + 1 < OPTICS ? ";" : "\n\n");
    }
    printf("%d of %d variants within 1.5x of their bound\n\n", within, total);
    printf("== the memo's cos^n kernel, today and before beams became types ==\n");
    for (int s = 0; s < SETS; s++) {
        prerefactor(s, 0, SPECULAR, evaluations, &sink);
        prerefactor(s, 0, ABSORBING, evaluations, &sink);
        prerefactor(s, 1, SPECULAR, evaluations, &sink);
    }
    unlink(optics_path);
    unlink(point_table + strlen("beam_table="));
    unlink(beam_table + strlen("beam_table="));
    return sink == 12345.0; /* the sums are used */
}
