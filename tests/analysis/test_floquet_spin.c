/* Floquet multipliers with spin against a closed form: the rigid vehicle spinning torque-free
 * (no beam, no gravity) about its symmetry axis z_A at rate W.
 *
 * Linearised about the steady spin, with the attitude error as a rotation vector theta in the
 * body frame and the rate error dw in the body frame:
 *   theta' = dw - W z x theta                  (eigenvalues +-iW, 0)
 *   J_t dw_x' = (J_t - J_z) W dw_y,  J_t dw_y' = (J_z - J_t) W dw_x,  dw_z' = 0
 *                                              (eigenvalues +-i k W, k = (J_z - J_t) / J_t: the
 *                                               body-frame nutation rate of Euler's equations)
 * and translation r' = v, v' = 0 (zeros). The coefficients are constant, so the monodromy over
 * T is exp(A T); any other attitude coordinates (inertial rotation vector, ...) differ by a
 * transformation of period 2 pi / W, which is the same at 0 and T = two turns, so the
 * multipliers are the same: exp(+-i W T) = 1, exp(+-i k W T) = exp(+-4 pi i k), and 1 for
 * the rest. All have |mu| = 1: the verdict is neutral. */
#include <complex.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

int main(void)
{
    struct br_error err;
    struct br_params p = br_params_default();
    p.power_trim = 0;
    p.power_w = 0;
    p.gravity[2] = 0;
    const double spin_deg = 360.0; /* one turn a second */
    p.linearization.rate_deg_s[2] = spin_deg;
    struct br_model *m = test_model(&p);
    struct br_mass_props v;
    br_model_mass_props(m, BR_BODY_VEHICLE, &v);
    double Jt = v.inertia[0][0], Jz = v.inertia[2][2];
    CHECK_REL(v.inertia[1][1], Jt, 1e-12, "axisymmetric vehicle: J_xx = J_yy");
    double W = spin_deg * M_PI / 180, k = (Jz - Jt) / Jt;
    double T = br_floquet_period(W, 1.0);
    CHECK_REL(T, 4 * M_PI / W, 1e-15, "Floquet period: two turns");

    struct br_state s;
    br_state_from_initial(m, &p.linearization, &s);
    struct br_stability fl;
    CHECK(br_stability_floquet(m, &s, T, &fl, &err) == BR_OK, "Floquet runs");
    double complex nut = cexp(I * k * W * T);
    printf("k = %.6f, expected nutation multipliers %.9f +- %.9fi\n", k, creal(nut), cimag(nut));

    /* every multiplier is 1 or one of the nutation pair; the pair is found once each */
    int found_plus = 0, found_minus = 0, ones = 0;
    double worst_nut = 0, worst_one = 0, worst_abs = 0;
    for (int i = 0; i < fl.n; i++) {
        double complex mu = fl.mode[i].re + I * fl.mode[i].im;
        printf("  mu %+.10f %+.10fi  |mu| - 1 = %+.2e\n", creal(mu), cimag(mu), cabs(mu) - 1);
        worst_abs = fmax(worst_abs, fabs(cabs(mu) - 1));
        double dp = cabs(mu - nut), dm = cabs(mu - conj(nut)), d1 = cabs(mu - 1);
        if (dp < 1e-3)
            found_plus++, worst_nut = fmax(worst_nut, dp);
        else if (dm < 1e-3)
            found_minus++, worst_nut = fmax(worst_nut, dm);
        else if (d1 < 1e-3)
            ones++, worst_one = fmax(worst_one, d1);
    }
    printf("nutation pair off by %.2e, ones off by %.2e, worst ||mu| - 1| %.2e\n", worst_nut,
           worst_one, worst_abs);
    CHECK(fl.n == 12, "tangent form: 12 multipliers");
    CHECK(found_plus == 1 && found_minus == 1, "the nutation pair exp(+-4 pi i k), once each");
    CHECK(ones == fl.n - 2, "all the others are 1");
    /* the flow is RK4 with 200 steps a turn: its phase error is (h w)^5 / 120 a step at the
     * nutation rate w = |k| W, h w = 0.0306: 2.2e-10 a step, 9e-8 over the 400 steps - what
     * is measured (8.9e-8); 5e-7 leaves room for the differencing error (~1e-8) */
    CHECK_NEAR(worst_nut, 0, 5e-7, "nutation multipliers = exp(+-i k W T)");
    /* the ones include the translation's Jordan blocks (r' = v) and double roots, which
     * split by about the square root of the differencing error (~1e-14): measured 6e-9;
     * 1e-6 */
    CHECK_NEAR(worst_one, 0, 1e-6, "the other multipliers are 1");
    CHECK_NEAR(worst_abs, 0, 1e-8,
               "every |mu| = 1: RK4 amplitude error (h w)^6 / 144 a step, 2.3e-9 in all");
    CHECK(fl.verdict == BR_NEUTRALLY_STABLE, "torque-free steady spin: neutrally stable");
    br_model_free(m);
    return check_summary();
}
