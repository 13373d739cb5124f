/* a run's radial bound is a cylinder about the beam's axis, wherever the axis is: moved by
 * beam_x, beam_y (a collimated beam's axis, or the point source) and tilted by beam_tilt_x,
 * beam_tilt_y. A start just inside the bound (P*: 0.11 m) runs, one just outside ends at once */
#include <string.h>

#include "beamrider.h"
#include "check.h"

static struct br_sim_report run(const struct br_params *p)
{
    struct br_model *m = test_model(p);
    struct br_state s;
    br_state_from_initial(m, &p->initial, &s);
    struct br_sim_report r;
    struct br_error err = {0};
    CHECK(br_simulate(m, &s, NULL, &r, &err) == BR_OK, "the run starts");
    br_model_free(m);
    return r;
}

/* a start `off` m from the axis at height z: the axis point (ax, ay) + z (tan tilt_x, tan
 * tilt_y), then a step square to the axis toward `dir` (deg from X) */
static void start_off_axis(struct br_params *p, double ax, double ay, double z, double off,
                           double dir)
{
    const double deg = M_PI / 180;
    double tx = tan(p->beam_tilt_deg[0] * deg), ty = tan(p->beam_tilt_deg[1] * deg);
    double e[3] = {tx, ty, 1}, u[3] = {cos(dir * deg), sin(dir * deg), 0};
    double ne = sqrt(tx * tx + ty * ty + 1), ue = (u[0] * tx + u[1] * ty) / ne, nu = 0;
    for (int i = 0; i < 3; i++)
        u[i] -= ue * e[i] / ne;
    for (int i = 0; i < 3; i++)
        nu += u[i] * u[i];
    const double a[3] = {ax + z * tx, ay + z * ty, z};
    for (int i = 0; i < 3; i++)
        p->initial.position[i] = a[i] + off * u[i] / sqrt(nu);
}

static void check_case(const char *what, struct br_params p, double ax, double ay, double z0)
{
    p.final_time = 2;
    p.bound_height = 100; /* a collimated beam holds the vehicle up only on the axis */
    p.bound_tilt_deg = 90;
    char label[200];
    for (int k = 0; k < 3; k++) {
        double dir = 40.0 + 120 * k;
        start_off_axis(&p, ax, ay, z0, 0.105, dir);
        struct br_sim_report r = run(&p);
        snprintf(label, sizeof label, "%s: 0.105 m off the axis (toward %g deg) is inside", what,
                 dir);
        CHECK(r.t_end > 0, label);
        start_off_axis(&p, ax, ay, z0, 0.115, dir);
        r = run(&p);
        snprintf(label, sizeof label, "%s: 0.115 m off the axis (toward %g deg) is outside", what,
                 dir);
        CHECK(r.status == BR_LEFT_BEAM && r.criterion && !strcmp(r.criterion, "bound_radius") &&
                  r.t_end == 0,
              label);
    }
}

int main(void)
{
    struct br_params p = br_params_default();
    p.initial.attitude_deg[0] = p.initial.attitude_deg[1] = 0;
    check_case("the memo's source on the axis", p, 0, 0, 0);

    p = br_params_default();
    p.beam_offset[0] = 0.2; /* the source moved: its axis through (0.2, -0.15) */
    p.beam_offset[1] = -0.15;
    check_case("a point source moved by beam_x, beam_y", p, 0.2, -0.15, 0);

    p = br_params_default();
    snprintf(p.beam, sizeof p.beam, "gaussian");
    p.beam_waist = 0.15;
    p.beam_offset[0] = 0.3;
    p.beam_offset[1] = -0.2;
    check_case("a collimated beam through (0.3, -0.2)", p, 0.3, -0.2, 0);

    p.beam_tilt_deg[0] = 12;
    p.beam_tilt_deg[1] = -8;
    check_case("a collimated beam through (0.3, -0.2, 0) tilted 12, -8 deg, at z = 0.4 m", p, 0.3,
               -0.2, 0.4);
    return check_summary();
}
