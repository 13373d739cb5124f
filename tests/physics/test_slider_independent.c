/* the articulated vehicle's equations against an independent formulation in maximal
 * coordinates: body A (reflector + tube A) and body B (ball + tube B) as two free rigid bodies,
 * each with Newton's and Euler's equations about its own CM, held together by three joint
 * constraints whose forces come from Lagrange multipliers. The radiation force and torque on
 * the reflector come from the public br_model_radiation; nothing else of the library's
 * dynamics is used. Checked at random states for both slider layouts (r2 = 0: slider along
 * A's mast before the hinge, the damped34-slider vehicle; r2 != 0: hinge at H, slider along
 * B's own mast after it).
 *
 * Velocities V = (v_A, w_A, v_B, w_B), inertial, at each body's CM. Constraints:
 *   g1, g2 = n_i . d = 0   d = (hinge point carried by B) - (H on A) stays along the slider
 *                          axis e; n_1, n_2 span the plane normal to e and turn with the body
 *                          N that carries e (A for r2 = 0, B otherwise)
 *   g3 = u1 . u2 = 0       the universal joint: u1 = R_A j1, u2 = R_B j2 (j1 orthogonal to j2)
 * Acceleration level: G dV/dt = -gamma with gamma the terms in V only. With M the block mass
 * matrix and f the applied forces (gravity, radiation, joint springs and dashpots as equal
 * and opposite pairs, gyroscopic terms), dV/dt = M^-1 (f + G^T lambda) and
 *   (G M^-1 G^T) lambda = -gamma - G M^-1 f.
 * The minimal coordinates' rates are then read off the body accelerations. */
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"
#include "core/vecmath.h"

static mat3 transpose(mat3 a)
{
    mat3 t;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t.m[i][j] = a.m[j][i];
    return t;
}

/* Rodrigues' rotation about a unit axis */
static mat3 rot(vec3 k, double a)
{
    double c = cos(a), s = sin(a), v = 1 - c;
    mat3 r = {{{c + k.x * k.x * v, k.x * k.y * v - k.z * s, k.x * k.z * v + k.y * s},
               {k.y * k.x * v + k.z * s, c + k.y * k.y * v, k.y * k.z * v - k.x * s},
               {k.z * k.x * v - k.y * s, k.z * k.y * v + k.x * s, c + k.z * k.z * v}}};
    return r;
}

static vec3 unit(vec3 a) { return v3_scale(a, 1 / v3_norm(a)); }
static vec3 wxwx(vec3 w, vec3 r) { return v3_cross(w, v3_cross(w, r)); }

struct vehicle {
    int slider_on_b;            /* 1: r2 != 0, the slider after the hinge along B's mast */
    double mA, mB;              /* body masses */
    vec3 cA, cB;                /* CM: A from the reflector CM, B from H, frame A at null */
    mat3 JA, JB;                /* inertia about each CM, body axes */
    vec3 h, e, j1, j2;          /* hinge point, slider axis, hinge axes (frame A at null) */
    double k[3], c[3], preload; /* hinge 1, hinge 2, slider */
    vec3 g;
    int islider, ihinge[2]; /* free-coordinate index of each joint */
};

static struct vehicle describe(const struct br_model *m)
{
    const struct br_params *p = br_model_params(m);
    struct vehicle v;
    struct br_mass_props A, B;
    br_model_mass_props(m, BR_BODY_SUBSTRUCTURE_A, &A);
    br_model_mass_props(m, BR_BODY_SUBSTRUCTURE_B, &B);
    v.mA = A.mass, v.mB = B.mass;
    v.h = v3_load(p->r1);
    v.cA = v3_load(A.cm);
    v.cB = v3_sub(v3_load(B.cm), v.h);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            v.JA.m[i][j] = A.inertia[i][j], v.JB.m[i][j] = B.inertia[i][j];
    vec3 r2 = v3_load(p->r2);
    v.slider_on_b = v3_norm(r2) > 0;
    /* documented: e = -r2/|r2| when B has a mast, else r1/|r1| */
    v.e = v.slider_on_b ? unit(v3_scale(r2, -1)) : unit(v.h);
    v.j1 = unit(v3_load(p->joint_axis[0]));
    v.j2 = unit(v3_load(p->joint_axis[1]));
    for (int j = 0; j < 3; j++)
        br_model_joint_constants(m, j, &v.k[j], &v.c[j]);
    v.g = v3_load(p->gravity);
    v.preload = -v.mB * v3_dot(v.g, v.e);
    /* documented order of the free coordinates: slider, hinge 1, hinge 2 when r2 = 0, else
     * hinge 1, hinge 2, slider (all free here) */
    v.islider = v.slider_on_b ? 2 : 0;
    v.ihinge[0] = v.slider_on_b ? 0 : 1;
    v.ihinge[1] = v.ihinge[0] + 1;
    return v;
}

/* the minimal-coordinate rates from the independent formulation */
static void independent_derivative(const struct br_model *m, const struct vehicle *v,
                                   const double *x, double *out)
{
    const int nf = 3;
    double s = x[BR_X_RIGID + v->islider], sd = x[BR_X_RIGID + nf + v->islider];
    double nu[2], nud[2];
    for (int i = 0; i < 2; i++)
        nu[i] = x[BR_X_RIGID + v->ihinge[i]], nud[i] = x[BR_X_RIGID + nf + v->ihinge[i]];

    /* kinematics of both bodies from the minimal state */
    quat q = q_normalize(q_load(x + BR_X_QUAT));
    mat3 RA = q_to_m3(q);
    mat3 RB = m3_mul(RA, m3_mul(rot(v->j1, nu[0]), rot(v->j2, nu[1])));
    vec3 rO = v3_load(x + BR_X_POS);
    vec3 wA = m3_mul_v(RA, v3_load(x + BR_X_RATE));
    vec3 u1 = m3_mul_v(RA, v->j1), u2 = m3_mul_v(RB, v->j2);
    vec3 wB = v3_add(wA, v3_add(v3_scale(u1, nud[0]), v3_scale(u2, nud[1])));
    mat3 RN = v->slider_on_b ? RB : RA;
    vec3 wN = v->slider_on_b ? wB : wA;
    vec3 E = m3_mul_v(RN, v->e);
    vec3 pH = v3_add(rO, m3_mul_v(RA, v->h)); /* H on A */
    vec3 d = v3_scale(E, s);                  /* H on A -> hinge point on B */
    vec3 bB = m3_mul_v(RB, v->cB);            /* hinge point on B -> B's CM */
    vec3 rA = v3_add(rO, m3_mul_v(RA, v->cA)), rB = v3_add(pH, v3_add(d, bB));
    vec3 dd = v3_add(v3_scale(E, sd), v3_cross(wN, d)); /* d' */

    /* applied forces and torques about each CM (gyroscopic terms included) */
    mat3 JA = m3_mul(RA, m3_mul(v->JA, transpose(RA)));
    mat3 JB = m3_mul(RB, m3_mul(v->JB, transpose(RB)));
    struct br_state st = {0};
    st.n = BR_X_RIGID + 2 * nf;
    memcpy(st.x, x, sizeof(double) * (size_t)st.n);
    double fa[3], ta[3];
    br_model_radiation(m, &st, fa, ta);
    vec3 Frad = m3_mul_v(RA, v3_load(fa)), Trad = m3_mul_v(RA, v3_load(ta));
    double Qs = v->preload - v->k[2] * s - v->c[2] * sd;
    vec3 Fs = v3_scale(E, Qs); /* on B at the hinge point, -Fs on A at H */
    vec3 tau = v3_add(v3_scale(u1, -v->k[0] * nu[0] - v->c[0] * nud[0]),
                      v3_scale(u2, -v->k[1] * nu[1] - v->c[1] * nud[1])); /* on B, -tau on A */
    vec3 pHB = v3_add(pH, d);
    vec3 fA = v3_sub(v3_add(v3_scale(v->g, v->mA), Frad), Fs);
    vec3 tA = v3_add(Trad, v3_cross(v3_sub(rO, rA), Frad));
    tA = v3_sub(tA, v3_add(v3_cross(v3_sub(pH, rA), Fs), tau));
    tA = v3_sub(tA, v3_cross(wA, m3_mul_v(JA, wA)));
    vec3 fB = v3_add(v3_scale(v->g, v->mB), Fs);
    vec3 tB = v3_add(v3_cross(v3_sub(pHB, rB), Fs), tau);
    tB = v3_sub(tB, v3_cross(wB, m3_mul_v(JB, wB)));

    /* constraint Jacobian rows over (v_A, w_A, v_B, w_B) and their velocity terms gamma:
     * d = r_B - R_B cB - r_A + R_A (cA - h); with rho = R_A (cA - h),
     *   dg_i/dt = n.(v_B - v_A) + w_A.(rho x n) + w_B.(n x bB) + w_N.(n x d) */
    vec3 rho = m3_mul_v(RA, v3_sub(v->cA, v->h));
    vec3 perp1 = unit(v3_cross(v->e, fabs(v->e.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0)));
    vec3 perp2 = v3_cross(v->e, perp1);
    vec3 G[3][4];
    double gam[3];
    for (int i = 0; i < 2; i++) {
        vec3 n = m3_mul_v(RN, i == 0 ? perp1 : perp2);
        G[i][0] = v3_scale(n, -1);
        G[i][1] = v3_cross(rho, n);
        G[i][2] = n;
        G[i][3] = v3_cross(n, bB);
        vec3 nxd = v3_cross(n, d);
        if (v->slider_on_b)
            G[i][3] = v3_add(G[i][3], nxd);
        else
            G[i][1] = v3_add(G[i][1], nxd);
        /* g'' at dV/dt = 0: n'' = wN x (wN x n), d'' = wA x (wA x rho) - wB x (wB x bB) */
        vec3 ndot = v3_cross(wN, n);
        vec3 d0 = v3_sub(wxwx(wA, rho), wxwx(wB, bB));
        gam[i] = v3_dot(wxwx(wN, n), d) + 2 * v3_dot(ndot, dd) + v3_dot(n, d0);
    }
    vec3 u12 = v3_cross(u1, u2);
    G[2][0] = v3(0, 0, 0);
    G[2][1] = u12;
    G[2][2] = v3(0, 0, 0);
    G[2][3] = v3_scale(u12, -1);
    gam[2] = v3_dot(wxwx(wA, u1), u2) + 2 * v3_dot(v3_cross(wA, u1), v3_cross(wB, u2)) +
             v3_dot(u1, wxwx(wB, u2));

    /* M^-1 applied blockwise */
    mat3 JAi = m3_inverse(JA), JBi = m3_inverse(JB);
    vec3 Mif[4] = {v3_scale(fA, 1 / v->mA), m3_mul_v(JAi, tA), v3_scale(fB, 1 / v->mB),
                   m3_mul_v(JBi, tB)};
    vec3 MiG[3][4];
    for (int i = 0; i < 3; i++) {
        MiG[i][0] = v3_scale(G[i][0], 1 / v->mA);
        MiG[i][1] = m3_mul_v(JAi, G[i][1]);
        MiG[i][2] = v3_scale(G[i][2], 1 / v->mB);
        MiG[i][3] = m3_mul_v(JBi, G[i][3]);
    }
    mat3 S;
    vec3 r;
    double rr[3];
    for (int i = 0; i < 3; i++) {
        rr[i] = -gam[i];
        for (int b = 0; b < 4; b++)
            rr[i] -= v3_dot(G[i][b], Mif[b]);
        for (int j = 0; j < 3; j++) {
            S.m[i][j] = 0;
            for (int b = 0; b < 4; b++)
                S.m[i][j] += v3_dot(G[i][b], MiG[j][b]);
        }
    }
    r = v3(rr[0], rr[1], rr[2]);
    vec3 lam = m3_mul_v(m3_inverse(S), r);
    double l[3] = {lam.x, lam.y, lam.z};
    vec3 acc[4];
    for (int b = 0; b < 4; b++) {
        acc[b] = Mif[b];
        for (int i = 0; i < 3; i++)
            acc[b] = v3_add(acc[b], v3_scale(MiG[i][b], l[i]));
    }
    vec3 aA = acc[0], alA = acc[1], aB = acc[2], alB = acc[3];

    /* back to the minimal coordinates' rates */
    vec3 rc = m3_mul_v(RA, v->cA);
    vec3 aO = v3_sub(aA, v3_add(v3_cross(alA, rc), wxwx(wA, rc)));
    vec3 wdot = m3_tmul_v(RA, alA);
    /* d'' = a_B - alB x bB - wB x (wB x bB) - a_H, a_H = a_O + alA x hI + wA x (wA x hI) */
    vec3 hI = m3_mul_v(RA, v->h);
    vec3 aH = v3_add(aO, v3_add(v3_cross(alA, hI), wxwx(wA, hI)));
    vec3 d2 = v3_sub(v3_sub(v3_sub(aB, v3_cross(alB, bB)), wxwx(wB, bB)), aH);
    vec3 alN = v->slider_on_b ? alB : alA;
    double sdd = v3_dot(E, v3_sub(v3_sub(d2, v3_scale(v3_cross(wN, E), 2 * sd)),
                                  v3_scale(v3_add(v3_cross(alN, E), wxwx(wN, E)), s)));
    /* w_B - w_A = nu1' u1 + nu2' u2; u1' = wA x u1, u2' = (wA + nu1' u1) x u2 */
    vec3 u1d = v3_cross(wA, u1), u2d = v3_cross(v3_add(wA, v3_scale(u1, nud[0])), u2);
    vec3 rel = v3_sub(v3_sub(v3_sub(alB, alA), v3_scale(u1d, nud[0])), v3_scale(u2d, nud[1]));
    v3_store(aO, out + BR_X_VEL);
    v3_store(wdot, out + BR_X_RATE);
    out[BR_X_RIGID + nf + v->islider] = sdd;
    out[BR_X_RIGID + nf + v->ihinge[0]] = v3_dot(u1, rel);
    out[BR_X_RIGID + nf + v->ihinge[1]] = v3_dot(u2, rel);
}

static double uniform(unsigned *seed, double a)
{
    *seed = *seed * 1103515245u + 12345u;
    return a * (2.0 * ((*seed >> 8) & 0xffffff) / 16777215.0 - 1.0);
}

/* worst relative disagreement over random states: each acceleration class scaled by its
 * largest magnitude over the states */
static double compare(const struct br_model *m, int nstates, unsigned seed, double *scale_out)
{
    struct vehicle v = describe(m);
    double worst[4] = {0}, scale[4] = {0};
    for (int k = 0; k < nstates; k++) {
        double x[BR_STATE_MAX] = {0}, mine[BR_STATE_MAX] = {0}, lib[BR_STATE_MAX] = {0};
        for (int i = 0; i < 3; i++) {
            x[BR_X_POS + i] = uniform(&seed, 0.03);
            x[BR_X_VEL + i] = uniform(&seed, 0.05);
            x[BR_X_RATE + i] = uniform(&seed, 0.5);
        }
        vec3 ax = v3(uniform(&seed, 0.3), uniform(&seed, 0.3), uniform(&seed, 1.0));
        double ang = v3_norm(ax);
        quat q = q_axis_angle(unit(ax), ang);
        q_store(q, x + BR_X_QUAT);
        x[BR_X_RIGID + v.islider] = uniform(&seed, 0.05);
        x[BR_X_RIGID + 3 + v.islider] = uniform(&seed, 0.1);
        for (int i = 0; i < 2; i++) {
            x[BR_X_RIGID + v.ihinge[i]] = uniform(&seed, 0.3);
            x[BR_X_RIGID + 3 + v.ihinge[i]] = uniform(&seed, 0.5);
        }
        if (br_model_derivative(m, 0, x, lib) != BR_OK) {
            CHECK(0, "the library's derivative is finite at the random state");
            continue;
        }
        independent_derivative(m, &v, x, mine);
        const int cls[4][2] = {{BR_X_VEL, 3}, {BR_X_RATE, 3}, {BR_X_RIGID + 3, 3}, {0, 0}};
        for (int c = 0; c < 3; c++)
            for (int i = cls[c][0]; i < cls[c][0] + cls[c][1]; i++) {
                worst[c] = fmax(worst[c], fabs(mine[i] - lib[i]));
                scale[c] = fmax(scale[c], fabs(lib[i]));
            }
    }
    double rel = 0;
    for (int c = 0; c < 3; c++)
        rel = fmax(rel, worst[c] / scale[c]);
    printf("  v_O' %.3e of %.3e, w_A' %.3e of %.3e, joints'' %.3e of %.3e\n", worst[0], scale[0],
           worst[1], scale[1], worst[2], scale[2]);
    *scale_out = scale[0];
    return rel;
}

int main(void)
{
    struct br_params p;
    double scale;

    /* the damped34-slider vehicle (r2 = 0) with its springs and dashpots, gravity and beam.
     * Both sides solve small well-posed linear systems in double precision, so they agree to
     * round-off amplified by the conditioning: measured 2e-15 (r2 = 0) and 3e-14 (r2 != 0) of
     * each acceleration class's largest value. 1e-12 keeps a margin of 30 over that; a term
     * wrong by 1e-3 (tried: A's gyroscopic torque, the slider dashpot) shows as 1e-6 to 6e-5 */
    br_params_case("damped34-slider", &p, NULL);
    struct br_model *m = test_model(&p);
    printf("damped34-slider, 300 random states:\n");
    double rel = compare(m, 300, 12345u, &scale);
    CHECK_NEAR(rel, 0, 1e-12, "Kane tree = constrained Newton-Euler, r2 = 0 (slider before hinge)");
    CHECK(scale > 0.1, "the states exercise the dynamics (accelerations of 0.1 m/s^2 or more)");
    br_model_free(m);

    /* the same vehicle with a 10 cm tube B below the hinge (r2 != 0: the slider after the
     * hinge along B's own mast) and turned hinge axes, stiffer hinge springs */
    p.r2[2] = 0.10;
    p.joint_axis[0][0] = cos(0.3), p.joint_axis[0][1] = sin(0.3), p.joint_axis[0][2] = 0;
    p.joint_axis[1][0] = -sin(0.3), p.joint_axis[1][1] = cos(0.3), p.joint_axis[1][2] = 0;
    p.hinge_freq_hz[0] = 0.5, p.hinge_freq_hz[1] = 0.7;
    p.hinge_damping_ratio[0] = 0.1;
    m = test_model(&p);
    printf("r2 = 10 cm, turned hinge axes, 300 random states:\n");
    rel = compare(m, 300, 777u, &scale);
    CHECK_NEAR(rel, 0, 1e-12, "Kane tree = constrained Newton-Euler, r2 != 0 (slider after hinge)");
    br_model_free(m);
    return check_summary();
}
