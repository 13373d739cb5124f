/* light on a moving element (project docs, relativity): the transforms' own laws, then the
 * closed forms of a flat disc in uniform light (a tophat of radius 100 m holds the 11 cm disc
 * in exactly uniform intensity I = P / (pi R^2)), each through the whole force:
 *   moving along the beam at beta (the co-moving frame of free flight):
 *     mirror F = (2 P / c)(1 - beta)/(1 + beta), absorber F = (P / c)(1 - beta)/(1 + beta)
 *   moving within its own plane at w (in that frame): a mirror feels no force along w; a
 *     re-emitting absorber F = -gamma_w w (I A / c) along w (A its rest area; -(P/c)(w/c) to
 *     first order)
 *   turning at omega about a diameter: torque -a^2 (P/c)(omega/c) (mirror), half that (absorber)
 * and relativity at rest is the force without it; for optics that do not depend on the
 * wavelength the co-moving problem at beta is the problem at rest with the power times
 * (1 - beta)/(1 + beta): the same Jacobian. */
#include <string.h>

#include "beamrider.h"
#include "check.h"
#include "model.h"
#include "radiation/beam.h"
#include "radiation/forces.h"
#include "radiation/relativity.h"

static const double c_light = 299792458.0;
static const double P_beam = 1e6, R_beam = 100.0, a_disc = 0.11;

static double intensity(void) { return P_beam / (M_PI * R_beam * R_beam); }

/* a flat disc facing the wide tophat, in free flight with relativity at beta */
static struct br_params disc(double reflectivity, double beta)
{
    struct br_params p = br_params_default();
    p.shape_terms = 1;
    for (int k = 0; k < BR_SHAPE_MAX; k++) p.shape[k] = 0.0;
    p.half_span[0] = p.half_span[1] = a_disc;
    p.quadrature = BR_QUAD_POLAR_GAUSS;
    snprintf(p.beam, sizeof p.beam, "tophat");
    p.beam_radius = R_beam;
    p.frame = BR_FRAME_FREE;
    p.power_trim = 0;
    p.power_w = P_beam;
    p.reflectivity = reflectivity;
    p.relativity = 1;
    p.beta = beta;
    return p;
}

/* the force and torque (frame A) at the reference state with velocity v (m/s, inertial) and
 * rate w (rad/s, frame A) */
static void force(const struct br_params *p, const double v[3], const double w[3], double f[3],
                  double t[3])
{
    struct br_model *m = test_model(p);
    struct br_initial ic = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    struct br_state s;
    br_state_from_initial(m, &ic, &s);
    for (int k = 0; k < 3; k++) {
        s.x[BR_X_VEL + k] = v[k];
        s.x[BR_X_RATE + k] = w[k];
    }
    br_model_radiation(m, &s, f, t);
    br_model_free(m);
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void transforms(void)
{
    /* a wave along the motion: D = sqrt((1 - beta)/(1 + beta)), direction kept; 1064 nm at 0.2c
     * arrives at 1303 nm */
    struct br_light l = br_light_seen(v3(0, 0, 1), 1.0, 1064e-9, v3(0, 0, 0.2));
    CHECK_REL(l.doppler, sqrt(0.8 / 1.2), 1e-15, "D along the motion at 0.2c");
    CHECK_REL(l.intensity, 0.8 / 1.2, 1e-15, "I' = D^2 I");
    CHECK_NEAR(l.wavelength, 1303.1e-9, 0.05e-9, "1064 nm seen from 0.2c: 1303.1 nm");
    CHECK_NEAR(l.k.z, 1.0, 1e-15, "no aberration along the motion");
    /* any direction and velocity: k' is a unit vector, and the lab seen back from the element
     * (moving at -beta there) gives k and D D' = 1 (each to a few roundings: 1e-14) */
    const vec3 ks[3] = {v3_unit(v3(0.3, -0.2, 1)), v3_unit(v3(-1, 0.5, 0.1)), v3(0, 1, 0)};
    const vec3 bs[3] = {v3(0.1, 0.2, 0.3), v3(-0.6, 0, 0.1), v3(1e-9, -2e-9, 3e-9)};
    double worst = 0, worst_d = 0, worst_u = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            struct br_light a = br_light_seen(ks[i], 1.0, 1.0, bs[j]);
            struct br_light b = br_light_seen(a.k, a.intensity, a.wavelength, v3_scale(bs[j], -1));
            worst_u = fmax(worst_u, fabs(v3_dot(a.k, a.k) - 1.0));
            worst = fmax(worst, v3_norm(v3_sub(b.k, ks[i])));
            worst_d = fmax(worst_d, fabs(a.doppler * b.doppler - 1.0));
        }
    CHECK_NEAR(worst_u, 0, 1e-14, "the aberrated direction is a unit vector");
    CHECK_NEAR(worst, 0, 1e-14, "seen back from the element, the light is the lab's");
    CHECK_NEAR(worst_d, 0, 1e-14, "and the Doppler factors multiply to 1");
    /* a force along the motion unchanged, across it divided by gamma */
    vec3 f = br_force_from_rest(v3(1, 2, 3), v3(0, 0, 0.6));
    CHECK_NEAR(f.z, 3.0, 1e-15, "force along the motion unchanged");
    CHECK_NEAR(f.x, 0.8, 1e-15, "across it divided by gamma = 1.25");
}

static void along_the_beam(void)
{
    const double A = M_PI * a_disc * a_disc, P = intensity() * A, zero[3] = {0, 0, 0};
    const double betas[3] = {0.0, 0.2, 0.5};
    for (int i = 0; i < 3; i++) {
        const double b = betas[i], shift = (1 - b) / (1 + b);
        double f[3], t[3];
        char what[160];
        /* uniform light, Gauss-Legendre exact on the flat disc: rounding of 256 elements */
        struct br_params p = disc(1.0, b);
        force(&p, zero, zero, f, t);
        snprintf(what, sizeof what, "mirror at beta = %g: F = (2P/c)(1 - beta)/(1 + beta)", b);
        CHECK_REL(f[2], 2 * P / c_light * shift, 1e-13, what);
        CHECK_NEAR(hypot(f[0], f[1]), 0.0, 1e-13 * f[2], "and nothing across the beam");
        p = disc(0.0, b);
        force(&p, zero, zero, f, t);
        snprintf(what, sizeof what, "absorber at beta = %g: F = (P/c)(1 - beta)/(1 + beta)", b);
        CHECK_REL(f[2], P / c_light * shift, 1e-13, what);
    }
    /* relativity at rest is the force without it (the kernel against the per-element path) */
    double f0[3], t0[3], f1[3], t1[3];
    struct br_params p = disc(0.6, 0.0);
    force(&p, zero, zero, f1, t1);
    p.relativity = 0;
    force(&p, zero, zero, f0, t0);
    for (int k = 0; k < 3; k++)
        CHECK_NEAR(f1[k], f0[k], 1e-12 * norm3(f0), "relativity at rest: the same force");
}

static void across_the_beam(void)
{
    const double A = M_PI * a_disc * a_disc;
    const double beta = 0.2, IS = intensity() * (1 - beta) / (1 + beta); /* the frame's light */
    double f[3], t[3];
    /* a mirror moving within its own plane, in the frame moving at 0.2c */
    for (int i = 0; i < 2; i++) {
        const double w = i ? 0.3 : 1e-3; /* fraction of c */
        const double v[3] = {w * c_light, 0, 0}, zero[3] = {0, 0, 0};
        struct br_params p = disc(1.0, beta);
        force(&p, v, zero, f, t);
        char what[160];
        snprintf(what, sizeof what, "mirror moving in its plane at %gc: no force along it", w);
        CHECK_NEAR(f[0], 0.0, 1e-13 * fabs(f[2]), what);
        snprintf(what, sizeof what, "and along its normal 2 I A / (c gamma) at %gc", w);
        CHECK_REL(f[2], 2 * IS * A / c_light * sqrt(1 - w * w), 1e-13, what);
    }
    /* a re-emitting absorber across the beam: exactly -gamma w I A / c; -(I A / c) w to first
     * order, its error falling as w^2 */
    double err[2];
    for (int i = 0; i < 2; i++) {
        const double w = i ? 1e-3 : 1e-2;
        const double v[3] = {w * c_light, 0, 0}, zero[3] = {0, 0, 0};
        struct br_params p = disc(0.0, beta);
        force(&p, v, zero, f, t);
        const double exact = -w / sqrt(1 - w * w) * IS * A / c_light;
        CHECK_REL(f[0], exact, 1e-12, i ? "absorber across the beam at 1e-3 c: -gamma w I A / c"
                                        : "absorber across the beam at 1e-2 c: -gamma w I A / c");
        err[i] = fabs(f[0] / (-w * IS * A / c_light) - 1.0);
    }
    CHECK_REL(err[0] / err[1], 100.0, 1e-3,
              "the first-order drag -(P/c)(w/c): its error falls as w^2 (ratio 100 for w / 10)");
}

static void turning(void)
{
    /* omega about x_A: elements at y move along the beam at omega y; the torque is first order
     * in omega a / c (2e-6 here: its second-order terms cancel between +y and -y, the rounding
     * of the cancelling sums is 1e-16 / 2e-6 of it): 1e-6 */
    const double A = M_PI * a_disc * a_disc, P = intensity() * A, omega = 5e3;
    const double zero[3] = {0, 0, 0}, w[3] = {omega, 0, 0};
    double f[3], t[3];
    struct br_params p = disc(1.0, 0.0);
    force(&p, zero, w, f, t);
    CHECK_REL(t[0], -a_disc * a_disc * (P / c_light) * (omega / c_light), 1e-6,
              "turning mirror: torque -a^2 (P/c)(omega/c)");
    p = disc(0.0, 0.0);
    force(&p, zero, w, f, t);
    CHECK_REL(t[0], -0.5 * a_disc * a_disc * (P / c_light) * (omega / c_light), 1e-6,
              "turning absorber: torque -(a^2/2)(P/c)(omega/c)");
}

/* the 45-degree cone (a = h) in the wide tophat: with one bounce each ray leaves across the
 * axis (I pi a^2 / c), with two it comes back along it (2 I pi a^2 / c). Moving along the beam
 * at beta, in the frame of free flight or by its own velocity, each element's rest frame sees
 * the light D^2 times and the traced ray keeps it (the elements share one velocity): both
 * times (1 - beta)/(1 + beta), to the classical test's 1e-9 */
static void second_bounces(void)
{
    const double a = 0.1, I = intensity(), zero[3] = {0, 0, 0};
    for (int bounces = 1; bounces <= 2; bounces++)
        for (int how = 0; how < 3; how++) {
            const double beta = how ? 0.2 : 0.0, shift = (1 - beta) / (1 + beta);
            struct br_params p = disc(1.0, how == 1 ? beta : 0.0);
            p.half_span[0] = p.half_span[1] = a;
            p.shape_terms = 2;
            p.shape[1] = -a;
            p.bounces = bounces;
            const double v[3] = {0, 0, how == 2 ? beta * c_light : 0.0};
            double f[3], t[3];
            force(&p, v, zero, f, t);
            char what[200];
            snprintf(what, sizeof what,
                     "45-degree cone, %d bounce%s, %s: F = %d I pi a^2 / c (1 - beta)/(1 + beta)",
                     bounces, bounces > 1 ? "s" : "",
                     how == 0 ? "at rest" : how == 1 ? "frame at 0.2c" : "moving at 0.2c",
                     bounces);
            CHECK_REL(f[2], bounces * I * M_PI * a * a / c_light * shift, 1e-9, what);
            CHECK_NEAR(hypot(f[0], f[1]), 0, 1e-9 * f[2], "and nothing across the beam");
            if (how == 0) { /* relativity at rest: the classical trace */
                double f0[3], t0[3];
                p.relativity = 0;
                force(&p, v, zero, f0, t0);
                CHECK_NEAR(f[2], f0[2], 1e-12 * f0[2], "relativity at rest traces as without it");
            }
        }
}

static void comoving_power(void)
{
    /* P*'s cone on the collimated Gaussian, in free flight with relativity: at beta = 0.2, and
     * at rest with the power times D^2 = 2/3. The two differ by where D^2 multiplies (a rounding
     * of the force), which the Jacobian's differences turn into about 1e-16 / 1e-8 of it:
     * the eigenvalues agree to 1e-7 of the largest */
    struct br_params a, b;
    struct br_error err;
    if (br_params_case("laser-gaussian", &a, &err)) {
        printf("FAIL: %s\n", err.message);
        exit(1);
    }
    a.relativity = 1;
    b = a;
    a.beta = 0.2;
    b.power_w = a.power_w * (0.8 / 1.2);
    struct br_stability st[2];
    const struct br_params *ps[2] = {&a, &b};
    for (int k = 0; k < 2; k++) {
        struct br_model *m = test_model(ps[k]);
        struct br_state s;
        br_state_from_initial(m, &ps[k]->linearization, &s);
        CHECK(br_stability_eigen(m, &s, BR_JACOBIAN_TANGENT, NULL, &st[k], &err) == BR_OK,
              "linearised");
        br_model_free(m);
    }
    double big = 0, worst = 0;
    for (int i = 0; i < st[0].n; i++)
        big = fmax(big, hypot(st[0].mode[i].re, st[0].mode[i].im));
    for (int i = 0; i < st[0].n; i++)
        worst = fmax(worst, hypot(st[0].mode[i].re - st[1].mode[i].re,
                                  st[0].mode[i].im - st[1].mode[i].im));
    CHECK(st[0].n == st[1].n && big > 0, "two linearisations of the same size");
    printf("co-moving against scaled power: eigenvalues differ by %.2e of the largest\n", worst / big);
    CHECK_NEAR(worst, 0.0, 1e-7 * big,
               "co-moving at 0.2c = at rest with the power times (1 - beta)/(1 + beta)");
}

static void refusals(void)
{
    struct br_params p = br_params_default();
    struct br_error err;
    p.beta = 0.2;
    CHECK(br_params_check(&p, &err) == BR_ERR_INPUT && !strcmp(err.field, "beta"),
          "beta in levitation is refused");
    p = disc(1.0, 1.0);
    CHECK(br_params_check(&p, &err) == BR_ERR_INPUT, "beta = 1 is refused");
}

/* the collimated beams' relativistic kernel against the per-element path (relativity.c's
 * transforms, element by element): a tilted disc on a narrow Gaussian beam, off its axis, moving
 * and turning fast, under each of the film's variants. 1e-13: the same operations in another
 * order, summed over 256 elements */
static void kernel_as_elements(void)
{
    const char *const optics[][2] = {{"reflectivity", "1"}, {"reflectivity", "0.7"},
                                     {"emissivity_front", "0.4"}};
    double worst = 0.0;
    for (int k = 0; k < 3; k++) {
        struct br_params p = disc(1.0, 0.1);
        br_params_set(&p, "beam", "gaussian", NULL);
        p.beam_waist = 0.08;
        if (k == 2) p.reflectivity = 0.6;
        br_params_set(&p, optics[k][0], optics[k][1], NULL);
        struct br_model *m = test_model(&p);
        struct br_initial ic = {{0.02, -0.01, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        struct br_state s;
        br_state_from_initial(m, &ic, &s);
        const double v[3] = {0.03 * c_light, -0.02 * c_light, 0.01 * c_light};
        const double w[3] = {1e6, -2e6, 3e5}; /* rad/s: |omega r| up to 0.04c */
        const double q[4] = {0.1, -0.05, 0.02, 0.99};
        const double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int i = 0; i < 3; i++) {
            s.x[BR_X_VEL + i] = v[i];
            s.x[BR_X_RATE + i] = w[i];
        }
        for (int i = 0; i < 4; i++) s.x[BR_X_QUAT + i] = q[i] / qn;
        double f[3], t[3], fe[3], te[3];
        br_model_radiation(m, &s, f, t);
        struct br_beam_view b = br_beam_view(m, s.t, s.x, m->power);
        br_radiation_elements(&m->el, &b, fe, te);
        const double fs = norm3(fe), ts = norm3(te);
        for (int i = 0; i < 3; i++) {
            worst = fmax(worst, fabs(f[i] - fe[i]) / fs);
            worst = fmax(worst, fabs(t[i] - te[i]) / ts);
        }
        br_model_free(m);
    }
    printf("relativistic kernel against the per-element path: worst %.2g\n", worst);
    CHECK(worst < 1e-13, "the relativistic kernel = the per-element transforms");
}

int main(void)
{
    transforms();
    along_the_beam();
    across_the_beam();
    turning();
    second_bounces();
    comoving_power();
    refusals();
    kernel_as_elements();
    return check_summary();
}
