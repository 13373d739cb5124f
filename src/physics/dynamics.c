/* equations of motion of the rigid vehicle (project docs, equations of motion)
 *
 * The state is the reflector CM r_O, the attitude q of frame A, the velocity of r_O and the
 * body rate w. With c the vehicle CM in frame A, Newton-Euler about the vehicle CM reads
 *   w' = J^-1 (T - c x F - w x J w),   v_O' = R F / m + G - R (w' x c + w x (w x c)),
 * where F and the torque T about r_O come from the radiation kernel. */
#include <math.h>

#include "model.h"

void br_state_from_initial(const struct br_model *m, const struct br_initial *ic,
                           struct br_state *s)
{
    const double deg = M_PI / 180.0;
    for (int i = 0; i < BR_STATE_MAX; i++) s->x[i] = 0.0;
    s->t = 0.0;
    s->n = m->nstate;
    s->x[BR_X_QUAT + 3] = 1.0;
    if (!ic) return;
    quat q = q_from_euler321(ic->attitude_deg[0] * deg, ic->attitude_deg[1] * deg,
                             ic->attitude_deg[2] * deg);
    q_store(q, s->x + BR_X_QUAT);
    for (int i = 0; i < 3; i++) {
        s->x[BR_X_POS + i] = ic->position[i];
        s->x[BR_X_VEL + i] = ic->velocity[i];
        s->x[BR_X_RATE + i] = ic->rate_deg_s[i] * deg;
    }
}

static mat3 attitude(const double *x) { return q_to_m3(q_normalize(q_load(x + BR_X_QUAT))); }

void br_state_vehicle_cm(const struct br_model *m, const struct br_state *s, double out[3])
{
    v3_store(v3_add(v3_load(s->x + BR_X_POS), m3_mul_v(attitude(s->x), m->cm)), out);
}

void br_state_hinge(const struct br_model *m, const struct br_state *s, double angle[2],
                    double rate[2])
{
    (void)s;
    const double deg = M_PI / 180.0;
    for (int i = 0; i < 2; i++) {
        angle[i] = m->p.hinge_angle_deg[i] * deg; /* locked: held at the initial value */
        rate[i] = 0.0;
    }
}

double br_state_tilt(const struct br_state *s)
{
    mat3 R = attitude(s->x);
    return acos(fmax(-1.0, fmin(1.0, R.m[2][2])));
}

void br_model_radiation(const struct br_model *m, const struct br_state *s, double force[3],
                        double torque[3])
{
    struct br_beam_view b = br_beam_view(m, s->x, m->force_scale);
    br_radiation_kernel(&m->el, &b, force, torque);
}

enum br_status br_model_derivative(const struct br_model *m, double t, const double *x,
                                   double *dxdt)
{
    (void)t;
    mat3 R = attitude(x);
    struct br_beam_view b = br_beam_view(m, x, m->force_scale);
    double fa[3], ta[3];
    br_radiation_kernel(&m->el, &b, fa, ta);
    vec3 F = v3_load(fa), w = v3_load(x + BR_X_RATE), c = m->cm;
    vec3 Tc = v3_sub(v3_load(ta), v3_cross(c, F));
    vec3 wdot = m3_mul_v(m->inertia_inv, v3_sub(Tc, v3_cross(w, m3_mul_v(m->inertia, w))));
    vec3 rel = v3_add(v3_cross(wdot, c), v3_cross(w, v3_cross(w, c)));
    vec3 vdot = v3_sub(v3_add(v3_scale(m3_mul_v(R, F), 1.0 / m->mass), m->gravity),
                       m3_mul_v(R, rel));
    quat qdot = q_mul(q_load(x + BR_X_QUAT), (quat){w.x, w.y, w.z, 0.0});
    for (int i = 0; i < 3; i++) dxdt[BR_X_POS + i] = x[BR_X_VEL + i];
    dxdt[BR_X_QUAT + 0] = 0.5 * qdot.x;
    dxdt[BR_X_QUAT + 1] = 0.5 * qdot.y;
    dxdt[BR_X_QUAT + 2] = 0.5 * qdot.z;
    dxdt[BR_X_QUAT + 3] = 0.5 * qdot.w;
    v3_store(vdot, dxdt + BR_X_VEL);
    v3_store(wdot, dxdt + BR_X_RATE);
    for (int i = 0; i < m->nstate; i++)
        if (!isfinite(dxdt[i])) return BR_DIVERGED;
    return BR_OK;
}

void br_state_momentum(const struct br_model *m, const struct br_state *s, double p[3],
                       double h[3], double *kinetic)
{
    mat3 R = attitude(s->x);
    vec3 w = v3_load(s->x + BR_X_RATE);
    vec3 vc = v3_add(v3_load(s->x + BR_X_VEL), m3_mul_v(R, v3_cross(w, m->cm)));
    vec3 Jw = m3_mul_v(m->inertia, w);
    v3_store(v3_scale(vc, m->mass), p);
    v3_store(m3_mul_v(R, Jw), h);
    *kinetic = 0.5 * m->mass * v3_dot(vc, vc) + 0.5 * v3_dot(w, Jw);
}
