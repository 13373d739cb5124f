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
    struct br_sim_observer obs = {r, keep, {0}};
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

    /* a0 = F_z(null) / m for the given power (the beam along Z) */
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

/* The co-accelerating frame against the inertial one: the same vehicle with no gravity and the
 * power given, simulated where it really flies (it accelerates to 20 m/s and 200 m in 20 s),
 * must be the free-flight run carried along by the frame: r = r_frame + e a0 t^2 / 2 with e
 * the direction the frame accelerates, the beam's axis (a collimated beam is the same all
 * along its axis, and nowhere else: with a tilted beam a frame accelerating along Z would see
 * the axis drift across it). The two integrate different numbers (the inertial run's height
 * and speed grow), so they agree to the integrators' tolerance grown by the swinging, not to
 * rounding: measured 1.4e-8 m and 3e-8 in the quaternion; 1e-7 m and 1e-6 */
static void against_inertial(double tilt_x, double tilt_y)
{
    struct br_params pf = base();
    pf.frame = BR_FRAME_FREE;
    pf.power_trim = 0;
    pf.power_w = 2e6;
    pf.beam_tilt_deg[0] = tilt_x;
    pf.beam_tilt_deg[1] = tilt_y;
    pf.bound_radius = 1e3;
    pf.bound_height = 1e4;
    struct br_params pi = pf;
    pi.frame = BR_FRAME_LEVITATION;
    pi.gravity[0] = pi.gravity[1] = pi.gravity[2] = 0;
    struct br_model *mf = test_model(&pf), *mi = test_model(&pi);
    const double a0 = br_model_acceleration(mf), deg = M_PI / 180;
    double e[3] = {tan(tilt_x * deg), tan(tilt_y * deg), 1},
           ne = sqrt(1 + e[0] * e[0] + e[1] * e[1]);
    for (int i = 0; i < 3; i++)
        e[i] /= ne;
    struct rows *rf = malloc(sizeof *rf), *ri = malloc(sizeof *ri);
    run(mf, rf);
    run(mi, ri);
    double worst_pos = 0, worst_att = 0;
    for (int k = 0; k < rf->n && k < ri->n; k++) {
        double t = rf->v[k][0], carried = 0.5 * a0 * t * t;
        for (int i = 0; i < 3; i++)
            worst_pos = fmax(worst_pos, fabs(ri->v[k][1 + BR_X_POS + i] - carried * e[i] -
                                             rf->v[k][1 + BR_X_POS + i]));
        for (int i = 0; i < 4; i++)
            worst_att =
                fmax(worst_att, fabs(ri->v[k][1 + BR_X_QUAT + i] - rf->v[k][1 + BR_X_QUAT + i]));
    }
    printf("free flight against the inertial run, beam tilted %g, %g deg: position %.2e m, "
           "attitude %.2e\n",
           tilt_x, tilt_y, worst_pos, worst_att);
    CHECK(rf->n == 201 && ri->n == 201, "both runs give their 201 rows");
    CHECK_NEAR(worst_pos, 0, 1e-7, "free flight: the inertial run carried by the frame (position)");
    CHECK_NEAR(worst_att, 0, 1e-6, "free flight: the inertial run carried by the frame (attitude)");
    free(rf);
    free(ri);
    br_model_free(mf);
    br_model_free(mi);
}

int main(void)
{
    against_inertial(0, 0);
    against_inertial(3, -2);
    const double powers[] = {2e6, 1.37e6, 3.1e6, 5.55e6, 7.77e6};
    for (int k = 0; k < 5; k++) {
        compare(BR_INTEGRATOR_RK8PD, "adaptive 8(7)", powers[k], 0);
        compare(BR_INTEGRATOR_RK4, "RK4", powers[k], 0);
    }
    compare(BR_INTEGRATOR_RK8PD, "adaptive 8(7), hinge and slider free", 2e6, 1);
    compare(BR_INTEGRATOR_RK4, "RK4, hinge and slider free", 2e6, 1);
    return check_summary();
}
