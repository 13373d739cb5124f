/* the beams' intensity (project docs, beams) through the public scalar reference
 * br_model_intensity: every collimated profile carries its power through a plane, the point
 * sources theirs through the forward hemisphere (the memo's cos^n keeps its 1/(4 pi) and
 * carries less), ring and donut beams are dark on their axis, and the intensity at points off
 * an offset, tilted axis follows the documented formulas. */
#include <gsl/gsl_integration.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

#ifndef DATA_DIR
#define DATA_DIR "."
#endif

static const double P = 1e6;

static struct br_params beam(const char *kind)
{
    struct br_params p = br_params_default();
    snprintf(p.beam, sizeof p.beam, "%s", kind);
    p.power_trim = 0;
    p.power_w = P;
    return p;
}

/* the beam's axis and transverse axes as documented: the axis leans toward +X by tilt_x and
 * toward +Y by tilt_y (its direction is (tan tilt_x, tan tilt_y, 1) normalised), its transverse
 * X is X made square to it, Y = axis x X */
struct frame3 {
    double e[3], x[3], y[3];
};

static struct frame3 beam_frame(const struct br_params *p)
{
    const double deg = M_PI / 180;
    double e[3] = {tan(p->beam_tilt_deg[0] * deg), tan(p->beam_tilt_deg[1] * deg), 1};
    double ne = sqrt(e[0] * e[0] + e[1] * e[1] + 1);
    struct frame3 f;
    for (int i = 0; i < 3; i++)
        f.e[i] = e[i] / ne;
    double x[3] = {1 - f.e[0] * f.e[0], -f.e[0] * f.e[1], -f.e[0] * f.e[2]};
    double nx = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (int i = 0; i < 3; i++)
        f.x[i] = x[i] / nx;
    f.y[0] = f.e[1] * f.x[2] - f.e[2] * f.x[1];
    f.y[1] = f.e[2] * f.x[0] - f.e[0] * f.x[2];
    f.y[2] = f.e[0] * f.x[1] - f.e[1] * f.x[0];
    return f;
}

/* Gauss-Legendre nodes on [0, 1] */
struct rule {
    int n;
    double x[16], w[16];
};

static struct rule gauss(int n)
{
    struct rule r = {n, {0}, {0}};
    gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc((size_t)n);
    for (int i = 0; i < n; i++)
        gsl_integration_glfixed_point(0, 1, (size_t)i, &r.x[i], &r.w[i], t);
    gsl_integration_glfixed_table_free(t);
    return r;
}

/* the power through the plane z = z0 inside radius rmax about (cx, cy): I (u.Z) integrated in
 * polar coordinates, `panels` equal panels of Gauss points in radius (a panel edge wherever the
 * profile has a kink: the tophat's rim, the table's samples), the midpoint rule in angle (for
 * a smooth periodic integrand converging faster than any power) */
static double plane_power(const struct br_model *m, double cx, double cy, double z0, double rmax,
                          int panels, int nodes, int nphi)
{
    const struct rule g = gauss(nodes);
    const double h = rmax / panels, dphi = 2 * M_PI / nphi;
    double sum = 0;
    for (int k = 0; k < panels; k++)
        for (int i = 0; i < g.n; i++) {
            double rho = (k + g.x[i]) * h, ring = 0;
            for (int j = 0; j < nphi; j++) {
                double phi = (j + 0.5) * dphi, u[3];
                double r[3] = {cx + rho * cos(phi), cy + rho * sin(phi), z0};
                ring += br_model_intensity(m, 0, r, u) * u[2];
            }
            sum += ring * dphi * rho * g.w[i] * h;
        }
    return sum;
}

/* the power through the sphere of radius D about the source, over the forward hemisphere of
 * the pattern's own axis, theta in `panels` panels of Gauss points; with `graded`, in s where
 * theta = (pi/2)(1 - s^4), which makes cos^n theta with fractional n smooth at the rim */
static double hemisphere_power(const struct br_model *m, const struct br_params *p, double D,
                               int panels, int nodes, int nphi, int graded)
{
    const struct frame3 f = beam_frame(p);
    const double src[3] = {p->source[0] + p->beam_offset[0], p->source[1] + p->beam_offset[1],
                           p->source[2]};
    const struct rule g = gauss(nodes);
    const double h = (graded ? 1.0 : M_PI / 2) / panels, dphi = 2 * M_PI / nphi;
    double sum = 0;
    for (int k = 0; k < panels; k++)
        for (int i = 0; i < g.n; i++) {
            double v = (k + g.x[i]) * h, th = v, jac = 1, ring = 0;
            if (graded) {
                th = (M_PI / 2) * (1 - pow(v, 4));
                jac = (M_PI / 2) * 4 * pow(v, 3);
            }
            for (int j = 0; j < nphi; j++) {
                double phi = (j + 0.5) * dphi, r[3];
                for (int c = 0; c < 3; c++)
                    r[c] = src[c] + D * (cos(th) * f.e[c] +
                                         sin(th) * (cos(phi) * f.x[c] + sin(phi) * f.y[c]));
                ring += br_model_intensity(m, 0, r, NULL);
            }
            sum += ring * dphi * D * D * sin(th) * jac * g.w[i] * h;
        }
    return sum;
}

/* The normalisations are analytic (Gaussian, super-Gaussian through Gamma(1 + 1/m) 2^(-1/m),
 * tophat, ring, donut), exact for the table's resampled curve, or a quadrature to 1e-13
 * (point-gaussian), so the power is P to rounding and to the test's quadrature, whose panels
 * are aligned with every kink and whose tails beyond rmax weigh under e^-30: measured 2e-16 to
 * 6e-15. Nothing here is approximate, so the tolerance is 1e-12 rather than the 1e-6;
 * a wrong constant is off by far more (Gamma(1 + 1/m) 2^(-1/m) is 0.627 at m = 2, a lobe
 * count or a factor 2 is 0.25 to 1). */
static const double power_tol = 1e-12;

static void collimated_power(void)
{
    const struct {
        const char *what, *kind;
        double w, order, Rb, rho0;
        int lobes;
        double rmax;
        int panels, nodes, nphi;
    } beams[] = {
        {"gaussian w = 0.1 m", "gaussian", 0.1, 0, 0, 0, 0, 0.7, 70, 8, 16},
        {"supergaussian m = 1 (a Gaussian)", "supergaussian", 0.1, 1, 0, 0, 0, 0.7, 70, 8, 16},
        {"supergaussian m = 2", "supergaussian", 0.1, 2, 0, 0, 0, 0.4, 80, 8, 16},
        {"supergaussian m = 4", "supergaussian", 0.1, 4, 0, 0, 0, 0.3, 120, 8, 16},
        {"tophat R_b = 0.1 m", "tophat", 0, 0, 0.1, 0, 0, 0.2, 20, 4, 16},
        {"ring K = 1, rho0 = 1.5 w", "ring", 0.05, 0, 0, 0.075, 1, 0.45, 90, 8, 96},
        {"ring K = 4, rho0 = 1.5 w", "ring", 0.05, 0, 0, 0.075, 4, 0.45, 90, 8, 96},
        {"donut w = 0.1 m", "donut", 0.1, 0, 0, 0, 0, 0.8, 80, 8, 16},
    };
    for (size_t b = 0; b < sizeof beams / sizeof beams[0]; b++) {
        struct br_params p = beam(beams[b].kind);
        p.beam_waist = beams[b].w;
        if (beams[b].order > 0) p.beam_order = beams[b].order;
        p.beam_radius = beams[b].Rb;
        p.ring_radius = beams[b].rho0;
        if (beams[b].lobes) p.ring_lobes = beams[b].lobes;
        p.beam_offset[0] = 0.03; /* the axis through (0.03, -0.02, 0) */
        p.beam_offset[1] = -0.02;
        struct br_model *m = test_model(&p);
        double got = plane_power(m, 0.03, -0.02, 0.0, beams[b].rmax, beams[b].panels,
                                 beams[b].nodes, beams[b].nphi);
        printf("%-34s power / P - 1 = %+.2e\n", beams[b].what, got / P - 1);
        CHECK_REL(got, P, power_tol, beams[b].what);
        br_model_free(m);
    }

    /* the table profile: zero beyond its last row (0.27 m), linear between its 4096 samples,
     * so panels of one sample each with 2 Gauss points are exact */
    struct br_params p = beam("table");
    snprintf(p.beam_table, sizeof p.beam_table, "%s", DATA_DIR "/beam_profile.tab");
    p.beam_offset[0] = -0.05;
    struct br_model *m = test_model(&p);
    double got = plane_power(m, -0.05, 0, 0, 0.27, 4096, 2, 8);
    printf("%-34s power / P - 1 = %+.2e\n", "table", got / P - 1);
    CHECK_REL(got, P, power_tol, "table profile from a file");
    /* and the file's shape survives: I(0.09) / I(0) = 1.00 / 0.35 (rows of the file; the
     * spline passes through them, the linear reading between samples is exact there to
     * (0.27 / 4096)^2 times its curvature) */
    double r0[3] = {-0.05, 0, 0}, r9[3] = {-0.05 + 0.09, 0, 0};
    CHECK_REL(br_model_intensity(m, 0, r9, NULL) / br_model_intensity(m, 0, r0, NULL), 1.0 / 0.35,
              1e-5, "table profile: the rows' ratio (linear reading of the spline)");
    br_model_free(m);

    /* a tilted Gaussian: the flux through a horizontal plane is I (u.Z), and the beam does
     * not spread: the same power through z = 0 and through z = 3 m about the axis's crossing */
    p = beam("gaussian");
    p.beam_waist = 0.1;
    p.beam_tilt_deg[0] = 12;
    p.beam_tilt_deg[1] = -7;
    p.beam_offset[0] = 0.02;
    m = test_model(&p);
    const double z = 3.0, cx = 0.02 + z * tan(12 * M_PI / 180), cy = z * tan(-7 * M_PI / 180);
    double at0 = plane_power(m, 0.02, 0, 0, 0.8, 80, 8, 64);
    double at3 = plane_power(m, cx, cy, z, 0.8, 80, 8, 64);
    CHECK_REL(at0, P, power_tol, "tilted gaussian: P through z = 0");
    CHECK_REL(at3, P, power_tol, "tilted gaussian: P through z = 3 m (collimated: no spreading)");
    double u[3], r[3] = {0.02, 0, 0};
    br_model_intensity(m, 0, r, u);
    struct frame3 f = beam_frame(&p);
    for (int i = 0; i < 3; i++)
        CHECK_NEAR(u[i], f.e[i], 1e-15, "tilted gaussian: the light travels along the axis");
    br_model_free(m);
}

static void point_power(void)
{
    /* cos^n: the memo's [cos^2 phi cos^nx theta + sin^2 phi cos^ny theta] / (4 pi), not
     * normalised: the forward hemisphere carries P (1/4) [1/(nx + 1) + 1/(ny + 1)] */
    struct br_params p = beam("cosn");
    p.power_index[0] = 2.5;
    p.power_index[1] = 1.8;
    p.beam_offset[0] = 0.01;
    p.beam_tilt_deg[1] = 8;
    struct br_model *m = test_model(&p);
    double got = hemisphere_power(m, &p, 1.0, 40, 8, 64, 1);
    double want = P * 0.25 * (1 / 3.5 + 1 / 2.8);
    printf("%-34s power / P = %.6f (memo convention), off by %.1e\n", "cosn 2.5 x 1.8", got / P,
           got / want - 1);
    CHECK_REL(got, want, power_tol, "cosn keeps the memo's 1/(4 pi): P (1/(nx+1) + 1/(ny+1)) / 4");
    br_model_free(m);

    /* point-gaussian and point-table: P through the forward hemisphere, at any distance */
    p = beam("point-gaussian");
    p.beam_divergence_deg = 25;
    p.beam_tilt_deg[0] = -10;
    p.beam_offset[1] = 0.02;
    m = test_model(&p);
    for (int k = 0; k < 2; k++) {
        double D = k ? 5.0 : 0.7;
        got = hemisphere_power(m, &p, D, 60, 8, 16, 0);
        printf("point-gaussian 25 deg at %.1f m      power / P - 1 = %+.2e\n", D, got / P - 1);
        CHECK_REL(got, P, power_tol, "point-gaussian: P through the forward hemisphere");
    }
    br_model_free(m);

    p = beam("point-table");
    snprintf(p.beam_table, sizeof p.beam_table, "%s", DATA_DIR "/beam_pattern.tab");
    p.beam_tilt_deg[0] = 5;
    m = test_model(&p);
    /* linear in theta between 4096 samples of [0, 90 deg]: a panel per sample */
    got = hemisphere_power(m, &p, 2.0, 4096, 2, 8, 0);
    printf("%-34s power / P - 1 = %+.2e\n", "point-table", got / P - 1);
    CHECK_REL(got, P, power_tol, "point-table: P through the forward hemisphere");
    br_model_free(m);
}

/* ring and donut: dark on the axis (the ring a local minimum, the donut exactly 0) */
static void dark_axis(void)
{
    const double w = 0.08, cx = 0.3, cy = -0.2; /* the axis through (0.3, -0.2) */
    struct br_params p = beam("ring");
    p.beam_waist = w;
    p.ring_radius = 1.5 * w;
    p.ring_lobes = 4;
    p.beam_offset[0] = cx;
    p.beam_offset[1] = cy;
    struct br_model *m = test_model(&p);
    double axis[3] = {cx, cy, 0.5};
    double I0 = br_model_intensity(m, 0, axis, NULL);
    /* four lobes at rho0: I(r) / I(0) - 1 = (r/w)^2 (4 (rho0/w)^2 - 2) + O(r^4) for every
     * direction (sum over lobes of (r.c)^2 = 2 r^2 rho0^2; the odd terms cancel) */
    int higher = 1;
    const double d = 0.01 * w, second = (d / w) * (d / w) * (4 * 2.25 - 2);
    for (int k = 0; k < 16; k++) {
        double phi = 2 * M_PI * k / 16 + 0.1;
        double r[3] = {cx + d * cos(phi), cy + d * sin(phi), 0.5};
        double r2[3] = {cx + 5 * d * cos(phi), cy + 5 * d * sin(phi), 0.5};
        double I = br_model_intensity(m, 0, r, NULL);
        higher &= I > I0 && br_model_intensity(m, 0, r2, NULL) > I;
        /* the fourth-order term: about 30 (r/w)^4 = 3e-7 */
        CHECK_NEAR(I / I0 - 1, second, 1e-6, "ring K = 4: curvature at the axis 7 (r/w)^2");
    }
    CHECK(higher, "ring K = 4, rho0 = 1.5 w: the axis is a local minimum (brighter at 0.01 w "
                  "and 0.05 w off it in 16 directions)");
    br_model_free(m);

    p = beam("donut");
    p.beam_waist = w;
    p.beam_offset[0] = cx;
    p.beam_offset[1] = cy;
    m = test_model(&p);
    CHECK(br_model_intensity(m, 0, axis, NULL) == 0.0, "donut: exactly dark on its axis");
    higher = 1;
    for (int k = 0; k < 16; k++) {
        double phi = 2 * M_PI * k / 16;
        double r[3] = {cx + 0.01 * w * cos(phi), cy + 0.01 * w * sin(phi), 0.5};
        higher &= br_model_intensity(m, 0, r, NULL) > 0;
    }
    CHECK(higher, "donut: light 0.01 w off the axis in 16 directions");
    /* brightest on rho = w / sqrt 2: I = 4P / (pi w^2) (1/2) e^-1 = 2P / (e pi w^2) */
    double ridge[3] = {cx + w / sqrt(2), cy, 0};
    CHECK_REL(br_model_intensity(m, 0, ridge, NULL), 2 * P / (M_E * M_PI * w * w), 1e-14,
              "donut: the ridge's intensity 2P / (e pi w^2) (rounding)");
    br_model_free(m);
}

/* distance from r to the line through `o` along unit e: the transverse vector */
static void transverse(const double r[3], const double o[3], const double e[3], double out[3])
{
    double s[3] = {r[0] - o[0], r[1] - o[1], r[2] - o[2]};
    double along = s[0] * e[0] + s[1] * e[1] + s[2] * e[2];
    for (int i = 0; i < 3; i++)
        out[i] = s[i] - along * e[i];
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* the intensity off an offset and tilted axis against the formulas, at scattered points; the
 * library's exp, pow and acos against the test's, a few ulp apart: 1e-13 */
static void formulas(void)
{
    const double w = 0.07, rho0 = 0.09;
    const char *kinds[] = {"gaussian", "ring", "ring", "supergaussian", "cosn", "point-gaussian"};
    for (int kk = 0; kk < 6; kk++) {
        struct br_params p = beam(kinds[kk]);
        p.beam_waist = w;
        p.ring_radius = rho0;
        p.ring_lobes = kk == 2 ? 3 : 1;
        p.beam_order = 3;
        p.power_index[0] = 3.1;
        p.power_index[1] = 1.7;
        p.beam_divergence_deg = 20;
        p.beam_offset[0] = 0.04;
        p.beam_offset[1] = -0.03;
        p.beam_tilt_deg[0] = 9;
        p.beam_tilt_deg[1] = 14;
        struct br_model *m = test_model(&p);
        const struct frame3 f = beam_frame(&p);
        const int point = !br_beam_collimated(kinds[kk]);
        const double o[3] = {p.beam_offset[0] + (point ? p.source[0] : 0),
                             p.beam_offset[1] + (point ? p.source[1] : 0), point ? p.source[2] : 0};
        double worst = 0;
        for (int k = 0; k < 50; k++) {
            double r[3] = {0.04 + 0.1 * sin(1.3 * k), -0.03 + 0.1 * cos(2.1 * k),
                           0.2 * sin(0.7 * k)};
            double want, t[3];
            transverse(r, o, f.e, t);
            if (!strcmp(kinds[kk], "gaussian")) {
                want = 2 * P / (M_PI * w * w) * exp(-2 * dot(t, t) / (w * w));
            } else if (!strcmp(kinds[kk], "ring")) {
                int K = p.ring_lobes;
                want = 0;
                for (int j = 0; j < K; j++) {
                    double a = 2 * M_PI * j / K, dv[3];
                    for (int i = 0; i < 3; i++)
                        dv[i] = t[i] - rho0 * (cos(a) * f.x[i] + sin(a) * f.y[i]);
                    want += 2 * P / (K * M_PI * w * w) * exp(-2 * dot(dv, dv) / (w * w));
                }
            } else if (!strcmp(kinds[kk], "supergaussian")) {
                double I0 = P / (M_PI * w * w * tgamma(1 + 1 / 3.0) * pow(2, -1 / 3.0));
                want = I0 * exp(-2 * pow(dot(t, t) / (w * w), 3));
            } else {
                double s[3] = {r[0] - o[0], r[1] - o[1], r[2] - o[2]}, len = sqrt(dot(s, s));
                double ct = dot(s, f.e) / len, theta = acos(ct);
                double phi = atan2(dot(s, f.y), dot(s, f.x));
                if (!strcmp(kinds[kk], "cosn")) {
                    want = P / (4 * M_PI * len * len) *
                           (pow(cos(phi), 2) * pow(ct, 3.1) + pow(sin(phi), 2) * pow(ct, 1.7));
                } else {
                    /* G0 from the hemisphere's power: int exp(-2 th^2/th0^2) sin th d th */
                    double th0 = 20 * M_PI / 180, sum = 0, h = (M_PI / 2) / 20000;
                    for (int i = 0; i <= 20000; i++) { /* Simpson */
                        double a = i * h, wgt = i == 0 || i == 20000 ? 1 : i % 2 ? 4 : 2;
                        sum += wgt * exp(-2 * a * a / (th0 * th0)) * sin(a) * h / 3;
                    }
                    want =
                        P / (2 * M_PI * sum) * exp(-2 * theta * theta / (th0 * th0)) / (len * len);
                }
            }
            double got = br_model_intensity(m, 0, r, NULL);
            double scale = point ? want : 2 * P / (M_PI * w * w);
            worst = fmax(worst, fabs(got - want) / scale);
        }
        printf("%-16s (K = %d) offset, tilted: worst |I - formula| %.2e\n", kinds[kk], p.ring_lobes,
               worst);
        /* the point-gaussian's G0 from Simpson's rule in the test (h^4 / 180 of the fourth
         * derivative: 1e-16) */
        CHECK_NEAR(worst, 0, 1e-13, "intensity off an offset, tilted axis");
        br_model_free(m);
    }
}

int main(void)
{
    collimated_power();
    point_power();
    dark_axis();
    formulas();
    return check_summary();
}
