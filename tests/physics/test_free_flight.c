/* free flight in a collimated beam is levitation with gravity -a0 Z (project docs, frames): in
 * the frame that moves with the trimmed null state the thrust's acceleration a0 = F_z(null) / m
 * acts at the CM like gravity, and a collimated beam's intensity does not depend on z. A
 * free-flight model with the power given and a levitation model with gravity (0, 0, -a0) and
 * the power trimmed must have the same power and the same motion. */
#include <string.h>

#include "beamrider.h"
#include "check.h"

static struct br_params base(void)
{
    struct br_params p = br_params_default();
    snprintf(p.beam, sizeof p.beam, "gaussian");
    p.beam_waist = 0.15;
    p.final_time = 20;
    p.output_dt = 0.1;
    /* started 1 cm, 0.5 cm off the axis, tilted and turning */
    p.initial.position[0] = 0.01;
    p.initial.position[1] = -0.005;
    p.initial.attitude_deg[0] = 2;
    p.initial.attitude_deg[1] = -1.5;
    p.initial.rate_deg_s[2] = 10;
    /* off the null state a collimated beam has no vertical restoring force (the hopping mode
     * is a double zero): the vehicle drifts along the beam in the moving frame; height bound
     * opened */
    p.bound_height = 1000;
    return p;
}

struct rows {
    int n;
    double v[201][1 + BR_STATE_MAX];
};

static int keep(void *ctx, const struct br_model *m, const struct br_sample *s)
{
    (void)m;
    struct rows *r = ctx;
    if (r->n == 201) return 1;
    memset(r->v[r->n], 0, sizeof r->v[r->n]);
    r->v[r->n][0] = s->t;
    memcpy(r->v[r->n] + 1, s->state->x, s->state->n * sizeof(double));
    r->n++;
    return 0;
}

static void run(const struct br_model *m, struct rows *r)
{
    r->n = 0;
    struct br_state s;
    br_state_from_initial(m, &br_model_params(m)->initial, &s);
    struct br_sim_observer obs = {r, keep, NULL, NULL};
    struct br_sim_report rep;
    struct br_error err;
    CHECK(br_simulate(m, &s, &obs, &rep, &err) == BR_OK && rep.status == BR_OK,
          "the 20-s run ends bounded");
}

static void compare(enum br_integrator_kind integrator, const char *name, double power, int joints)
{
    struct br_params pf = base();
    /* joints: the hinge's two axes and the slider along the mast free (springs, dashpots, the
     * slider preloaded to carry the mast body's weight, here under -a0 Z) */
    pf.hinge_locked[0] = pf.hinge_locked[1] = pf.slider_locked = !joints;
    pf.integrator = integrator;
    pf.frame = BR_FRAME_FREE;
    pf.power_trim = 0;
    pf.power_w = power;
    struct br_model *free_m = test_model(&pf);
    const double a0 = br_model_acceleration(free_m);

    /* a0 = F_z(null) / m for the given power */
    struct br_state s;
    br_state_from_initial(free_m, NULL, &s);
    double f[3], t[3];
    br_model_radiation(free_m, &s, f, t);
    struct br_mass_props vehicle;
    br_model_mass_props(free_m, BR_BODY_VEHICLE, &vehicle);
    CHECK_REL(a0, f[2] / vehicle.mass, 1e-15, "free flight: a0 = F_z(null) / m (rounding)");

    struct br_params pl = base();
    pl.hinge_locked[0] = pl.hinge_locked[1] = pl.slider_locked = !joints;
    pl.integrator = integrator;
    pl.gravity[0] = pl.gravity[1] = 0;
    pl.gravity[2] = -a0;
    struct br_model *lev = test_model(&pl);
    CHECK(br_model_acceleration(lev) == 0, "levitation has no a0");
    /* P' = m a0 / F_z(1 W) with a0 = P F_z(1 W) / m: two roundings each way */
    printf("%s: a0 = %.6g m/s^2; trimmed power / given - 1 = %.2e\n", name, a0,
           br_model_power(lev) / power - 1);
    CHECK_REL(br_model_power(lev), power, 1e-15, "levitation at -a0 Z trims to the given power");

    struct rows *rf = malloc(sizeof *rf), *rl = malloc(sizeof *rl);
    run(free_m, rf);
    run(lev, rl);
    CHECK(rf->n == 201 && rl->n == 201, "both runs give their 201 rows");
    /* lateral position (m) and attitude (quaternion) against their excursion */
    double worst_pos = 0, worst_att = 0, swing = 0;
    int bitwise = rf->n == rl->n;
    for (int k = 0; k < rf->n && k < rl->n; k++) {
        bitwise &= memcmp(rf->v[k], rl->v[k], sizeof rf->v[k]) == 0;
        for (int i = 0; i < 2; i++) {
            swing = fmax(swing, fabs(rl->v[k][1 + BR_X_POS + i]));
            worst_pos =
                fmax(worst_pos, fabs(rf->v[k][1 + BR_X_POS + i] - rl->v[k][1 + BR_X_POS + i]));
        }
        for (int i = 0; i < 4; i++)
            worst_att =
                fmax(worst_att, fabs(rf->v[k][1 + BR_X_QUAT + i] - rl->v[k][1 + BR_X_QUAT + i]));
    }
    printf("%s: 20 s, %s; lateral %.2e m of a %.3g m swing, attitude %.2e\n", name,
           bitwise ? "every row bit for bit the same" : "rows differ", worst_pos, swing, worst_att);
    /* the two models' equations are the same and so are their gravity (the same double) and,
     * when the trim gives back the given power to the last bit (as it does at these powers),
     * their inputs: the runs must then be the same bit for bit. With RK4 (fixed steps) a power
     * one rounding off grows over 20 s of neutrally stable swinging to 1e-16 m (measured with
     * the power moved by one ulp): 1e-12 of the swing and of the unit quaternion. The
     * adaptive integrator's step control turns that one ulp into other steps and up to 6e-9 m
     * (measured): 1e-6 of the swing if the trim ever rounds differently */
    const int exact = br_model_power(lev) == power;
    const int fixed = integrator == BR_INTEGRATOR_RK4;
    if (exact) CHECK(bitwise, "free flight = levitation at -a0 Z: the same power, the same run");
    const double tol = exact || fixed ? 1e-12 : 1e-6;
    CHECK_NEAR(worst_pos, 0, tol * swing, "free flight = levitation at -a0 Z: lateral position");
    CHECK_NEAR(worst_att, 0, tol, "free flight = levitation at -a0 Z: attitude");
    free(rf);
    free(rl);
    br_model_free(free_m);
    br_model_free(lev);
}

int main(void)
{
    const double powers[] = {2e6, 1.37e6, 3.1e6, 5.55e6, 7.77e6};
    for (int k = 0; k < 5; k++) {
        compare(BR_INTEGRATOR_RK8PD, "adaptive 8(7)", powers[k], 0);
        compare(BR_INTEGRATOR_RK4, "RK4", powers[k], 0);
    }
    compare(BR_INTEGRATOR_RK8PD, "adaptive 8(7), hinge and slider free", 2e6, 1);
    compare(BR_INTEGRATOR_RK4, "RK4, hinge and slider free", 2e6, 1);
    return check_summary();
}
