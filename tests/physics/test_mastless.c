/* the vehicle without its mast, and ballast on the reflector: mass properties against closed
 * forms and against the memo's vehicle with a mast of no mass; the defaults untouched; and
 * the spin verdicts that the mast-less study rests on (docs/shapes.md, spin without a mast) */
#include <string.h>

#include "beamrider.h"
#include "check.h"

static struct br_model *model_of(const struct br_params *p)
{
    struct br_model *m = NULL;
    struct br_error err;
    if (br_model_create(p, &m, &err)) {
        printf("FAIL: model: %s: %s\n", err.field, err.message);
        check_failed++;
    }
    return m;
}

static struct br_mass_props props(const struct br_model *m, enum br_body b)
{
    struct br_mass_props mp;
    br_model_mass_props(m, b, &mp);
    return mp;
}

/* largest |difference| of two bodies' numbers relative to the largest inertia */
static double props_difference(const struct br_mass_props *a, const struct br_mass_props *b)
{
    double scale = fmax(a->inertia[0][0], a->inertia[2][2]), d = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) d = fmax(d, fabs(a->inertia[i][j] - b->inertia[i][j]) / scale);
    return d;
}

static double floquet_growth(struct br_params p, double spin_deg, enum br_verdict *verdict)
{
    struct br_error err;
    p.linearization.rate_deg_s[2] = spin_deg;
    struct br_model *m = model_of(&p);
    if (!m) return NAN;
    struct br_state s;
    br_state_from_initial(m, &p.linearization, &s);
    struct br_stability fl;
    double growth = NAN;
    if (br_stability_floquet(m, &s, br_floquet_period(spin_deg * M_PI / 180, 1.0), &fl, &err))
        printf("FAIL: floquet: %s\n", err.message), check_failed++;
    else
        growth = fl.max_growth, *verdict = fl.verdict;
    br_model_free(m);
    return growth;
}

int main(void)
{
    struct br_error err;
    const struct br_params d = br_params_default();
    CHECK(d.mast == BR_MAST_TUBE && d.rim_mass == 0 && d.apex_mass == 0,
          "the default vehicle is the memo's: tube mast and ball, no ballast on the reflector");

    /* the defaults bit for bit: naming the default choices changes no byte of the vehicle */
    struct br_params named = d;
    CHECK(br_params_set(&named, "mast", "tube", &err) == BR_OK &&
              br_params_set(&named, "rim_mass", "0", &err) == BR_OK &&
              br_params_set(&named, "apex_mass", "0", &err) == BR_OK,
          "the default values set by name");
    struct br_model *m0 = model_of(&d), *m1 = model_of(&named);
    struct br_mass_props v0 = props(m0, BR_BODY_VEHICLE), v1 = props(m1, BR_BODY_VEHICLE);
    CHECK(!memcmp(&v0, &v1, sizeof v0) && br_model_power(m0) == br_model_power(m1),
          "mast=tube, rim_mass=0, apex_mass=0: the memo's vehicle and power bit for bit");
    /* and the memo's 7.07 g of P*'s vehicle: its tube, ball and reflector (project docs) */
    CHECK_NEAR(v0.mass * 1e3, 7.07, 0.005, "P*'s vehicle weighs the memo's 7.07 g (its 3 digits)");

    /* without a mast the vehicle is the reflector: the exact thin-shell cone about its own CM */
    struct br_params none = d;
    none.mast = BR_MAST_NONE;
    struct br_model *mn = model_of(&none);
    struct br_mass_props vn = props(mn, BR_BODY_VEHICLE), rn = props(mn, BR_BODY_REFLECTOR);
    CHECK(vn.mass == rn.mass && vn.cm[0] == 0 && vn.cm[1] == 0 && vn.cm[2] == 0,
          "mast=none: the vehicle's mass is the reflector's, its CM the reflector's (exactly: "
          "nothing else is added)");
    CHECK(props_difference(&vn, &rn) == 0, "mast=none: the vehicle's inertia is the reflector's");
    /* the cone's shell: area pi a s (s the slant), Jzz = sigma A a^2 / 2 */
    const double a = d.half_span[0], h = -d.shape[1], slant = hypot(a, h);
    const double shell_mass = d.areal_density_g_m2 * 1e-3 * M_PI * a * slant;
    CHECK_REL(vn.mass, shell_mass, 1e-12, "the cone's shell mass sigma pi a s (exact integrals)");
    CHECK_REL(vn.inertia[2][2], shell_mass * a * a / 2, 1e-12,
              "the cone's shell about its axis: m a^2 / 2 (exact integrals)");
    CHECK_REL(vn.inertia[0][0], shell_mass * (a * a / 4 + h * h / 18), 1e-12,
              "the cone's shell about a transverse axis through its CM: m (a^2/4 + h^2/18)");

    /* the same vehicle as the memo's with a tube and ball of no mass: the same bodies and the
     * same eigenvalues, to rounding (the sums add zeros in another order) */
    struct br_params weightless = d;
    weightless.tube_density = 0;
    weightless.ball_density = 0;
    struct br_model *mw = model_of(&weightless);
    struct br_mass_props vw = props(mw, BR_BODY_VEHICLE);
    CHECK_REL(vw.mass, vn.mass, 1e-15, "massless mast: the same mass");
    CHECK(props_difference(&vw, &vn) <= 1e-14, "massless mast: the same inertia to rounding");
    CHECK_REL(br_model_power(mw), br_model_power(mn), 1e-14,
              "massless mast: the same levitation power");
    struct br_state sn, sw;
    br_state_from_initial(mn, &none.linearization, &sn);
    br_state_from_initial(mw, &weightless.linearization, &sw);
    struct br_stability en, ew;
    CHECK(!br_stability_eigen(mn, &sn, BR_JACOBIAN_TANGENT, NULL, &en, &err) &&
              !br_stability_eigen(mw, &sw, BR_JACOBIAN_TANGENT, NULL, &ew, &err) && en.n == ew.n,
          "both linearise");
    double worst = 0;
    for (int i = 0; i < en.n; i++)
        worst = fmax(worst, hypot(en.mode[i].re - ew.mode[i].re, en.mode[i].im - ew.mode[i].im));
    /* the central differences see the same forces; 1e-9 of the 6.5 1/s divergence bounds
     * their rounding */
    CHECK(worst <= 1e-8, "massless mast and mast=none: the same eigenvalues (to 1e-8 1/s)");
    CHECK_REL(en.max_growth, 6.456854, 1e-5,
              "the bare cone tips over: a tilt divergence of 6.4569 1/s (its linearisation)");

    /* a rim ring of 1 g on the circular rim: m a^2 about the axis, m a^2 / 2 across, centred
     * on the rim plane h / 3 below the shell's CM (the cone's CM is 2h/3 below its apex) */
    struct br_params ring = none;
    ring.rim_mass = 1e-3;
    struct br_model *mr = model_of(&ring);
    struct br_mass_props rr = props(mr, BR_BODY_RIM);
    CHECK_REL(rr.inertia[2][2], 1e-3 * a * a, 1e-13,
              "rim ring about its axis: m a^2 (equal weights on a circle: exact to rounding)");
    CHECK_REL(rr.inertia[0][0], 1e-3 * a * a / 2, 1e-13, "rim ring across, about its centre: m a^2 / 2");
    CHECK_REL(rr.inertia[1][1], 1e-3 * a * a / 2, 1e-13, "and about y: m a^2 / 2");
    CHECK_NEAR(rr.cm[2], -h / 3, 1e-15, "rim ring's centre on the rim plane, h/3 below the CM");
    struct br_mass_props vr = props(mr, BR_BODY_VEHICLE);
    CHECK_REL(vr.mass, shell_mass + 1e-3, 1e-14, "ring + shell: the masses add");
    CHECK_REL(vr.cm[2], 1e-3 * (-h / 3) / (shell_mass + 1e-3), 1e-12,
              "ring + shell: the CM moves toward the rim plane by m_ring/m_total of h/3");
    /* parallel axes: the shell's and the ring's own inertias plus m d^2 of each about the CM */
    const double zc = vr.cm[2];
    CHECK_REL(vr.inertia[0][0],
              vn.inertia[0][0] + shell_mass * zc * zc + rr.inertia[0][0] +
                  1e-3 * (-h / 3 - zc) * (-h / 3 - zc),
              1e-12, "ring + shell: transverse inertia by the parallel-axis theorem");

    /* an elliptical rim: a planar ring, so J_zz = J_xx + J_yy (perpendicular axes) */
    struct br_params ell = ring;
    ell.half_span[1] = 0.07;
    struct br_model *me = model_of(&ell);
    struct br_mass_props re = props(me, BR_BODY_RIM);
    CHECK_REL(re.inertia[2][2], re.inertia[0][0] + re.inertia[1][1], 1e-14,
              "elliptical rim ring: perpendicular-axis theorem (a planar ring)");
    CHECK(re.inertia[1][1] > re.inertia[0][0],
          "elliptical ring longer along x: larger inertia about y");

    /* an apex point: its mass at the apex, 2h/3 above the shell's CM, no inertia of its own */
    struct br_params apex = none;
    apex.apex_mass = 5e-4;
    struct br_model *ma = model_of(&apex);
    struct br_mass_props pa = props(ma, BR_BODY_APEX);
    CHECK_NEAR(pa.cm[2], 2 * h / 3, 1e-15, "apex mass at the apex, 2h/3 above the shell's CM");
    CHECK(pa.inertia[0][0] == 0 && pa.inertia[2][2] == 0, "a point has no inertia of its own");

    /* refusals, each naming its field */
    struct br_params bad = none;
    bad.hinge_locked[0] = 0;
    CHECK(br_params_check(&bad, &err) == BR_ERR_INPUT && !strcmp(err.field, "mast"),
          "mast=none with a released hinge is refused, naming mast");
    bad = none;
    bad.slider_locked = 0;
    CHECK(br_params_check(&bad, &err) == BR_ERR_INPUT && !strcmp(err.field, "mast"),
          "mast=none with a released slider is refused, naming mast");
    bad = d;
    bad.rim_mass = -1e-3;
    CHECK(br_params_check(&bad, &err) == BR_ERR_INPUT && !strcmp(err.field, "rim_mass"),
          "a negative rim mass is refused");
    bad = d;
    bad.apex_mass = NAN;
    CHECK(br_params_check(&bad, &err) == BR_ERR_INPUT && !strcmp(err.field, "apex_mass"),
          "an apex mass that is not a number is refused");

    /* the study's verdicts (Floquet over two turns), P*'s cone without its mast: on the
     * memo's point source only a very fast spin saves it (from ~51 700 deg/s); on a
     * collimated Gaussian beam of waist a a moderate one does (from ~3700 deg/s) */
    enum br_verdict v = BR_NEUTRALLY_STABLE;
    double g = floquet_growth(none, 6000, &v);
    CHECK(v == BR_UNSTABLE && g > 0.5,
          "point source, mast-less cone at 6000 deg/s: Floquet-unstable (growth ~1.3 1/s)");
    g = floquet_growth(none, 120000, &v);
    CHECK(v == BR_NEUTRALLY_STABLE && fabs(g) < 1e-6,
          "point source, mast-less cone at 120 000 deg/s: every |mu| = 1");
    struct br_params laser = none;
    snprintf(laser.beam, sizeof laser.beam, "gaussian");
    laser.beam_waist = a;
    g = floquet_growth(laser, 2000, &v);
    CHECK(v == BR_UNSTABLE && g > 1.0,
          "Gaussian beam, mast-less cone at 2000 deg/s: still unstable (growth ~3.1 1/s)");
    g = floquet_growth(laser, 6000, &v);
    CHECK(v == BR_NEUTRALLY_STABLE && fabs(g) < 1e-6,
          "Gaussian beam, mast-less cone at 6000 deg/s: every |mu| = 1 (spin replaces the mast)");
    /* a flat sail is never stable, spun or not (the published result) */
    struct br_params flat = laser;
    flat.shape[1] = 0;
    g = floquet_growth(flat, 12000, &v);
    CHECK(v == BR_UNSTABLE, "Gaussian beam, flat mast-less sail at 12000 deg/s: unstable");

    br_model_free(m0);
    br_model_free(m1);
    br_model_free(mn);
    br_model_free(mw);
    br_model_free(mr);
    br_model_free(me);
    br_model_free(ma);
    printf("%d passed, %d failed\n", check_passed, check_failed);
    return check_failed != 0;
}
