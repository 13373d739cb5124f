/* the memo's printed numbers, the reference the reproduce report compares against, and
 * beamrider's values of the same quantities. The model never uses these numbers: they are a
 * validation table. */
#include <math.h>
#include <string.h>

#include "core/error.h"

static const struct br_memo_number memo_numbers[BR_MEMO_COUNT] = {
    [BR_MEMO_POWER] = {"Figure-18 case: levitation power (MW)", 663, "663", 0.5},
    [BR_MEMO_VEHICLE_MASS] = {"Figure-18 case: vehicle mass (g)", 7.07, "7.07", 0.005},
    [BR_MEMO_REFLECTOR_MASS] = {"Figure-18 case: reflector mass (g)", 0.22, "0.22", 0.005},
    [BR_MEMO_AREA] = {"Figure-18 case: reflector area (cm^2)", 434, "~434", 0.5},
    [BR_MEMO_CM_Z] = {"Figure-18 case: vehicle CM z at the null state (m)", -0.3, "~-0.3", 0.05},
    [BR_MEMO_HINGE_K] = {"34 cm released: hinge stiffness k (N m/rad)", 2.368e-7, "2.368e-7",
                         0.0005e-7},
    [BR_MEMO_HINGE_C] = {"34 cm released: hinge damping c (N m s/rad)", 5.654e-8, "5.654e-8",
                         0.0005e-8},
    [BR_MEMO_ZEROS] = {"34 cm locked: zero eigenvalues (raw 17-state form)", 7, "7", 0.5},
    [BR_MEMO_PENDULUM_1] = {"34 cm locked: eigenvalue pair 1, +-i (rad/s), x2", 1.1646, "1.1646",
                            0.00005},
    [BR_MEMO_PENDULUM_2] = {"34 cm locked: eigenvalue pair 2, +-i (rad/s), x2", 3.1848, "3.1848",
                            0.00005},
    [BR_MEMO_HOP] = {"34 cm locked: hop eigenvalue, +-i (rad/s)", 6.4547, "6.4547", 0.00005},
    [BR_MEMO_HOP_ESTIMATE] = {"P* hopping estimate (rad/s)", 6.6, "6.6", 0.05},
    [BR_MEMO_SPAN1_LO] = {"P* NS span range 1, lower end (m)", 0.211, "0.211", 0.0005},
    [BR_MEMO_SPAN1_HI] = {"P* NS span range 1, upper end (m)", 0.227, "0.227", 0.0005},
    [BR_MEMO_SPAN2_LO] = {"P* NS span range 2, lower end (m)", 0.283, "0.283", 0.0005},
    [BR_MEMO_SPAN2_HI] = {"P* NS span range 2, upper end (m)", 0.285, "0.285", 0.0005},
};

const struct br_memo_number *br_memo_number(enum br_memo_quantity q)
{
    return (int)q >= 0 && q < BR_MEMO_COUNT ? &memo_numbers[q] : NULL;
}

int br_memo_agrees(enum br_memo_quantity q, double ours, double tol)
{
    const struct br_memo_number *n = br_memo_number(q);
    if (!n || isnan(ours)) return 0;
    double allow = fmax(n->half_digit, tol) * (1 + 1e-9);
    return fabs(ours - n->value) <= allow;
}

/* a built-in case with the memo's numerics, its model into *m */
static enum br_status memo_case(const char *name, struct br_params *p, struct br_model **m,
                                struct br_error *err)
{
    *m = NULL;
    enum br_status s = br_params_case(name, p, err);
    if (s) return s;
    br_params_use_memo_numerics(p);
    if ((s = br_params_check(p, err))) return s;
    return br_model_create(p, m, err);
}

/* the raw form's eigenvalues of the 34 cm locked case as the memo counts them: the zeros
 * (modulus below 1e-4 rad/s), the pendulum pairs' extremes and the hop */
static void count_modes(const struct br_stability *st, double *v)
{
    int zeros = 0, pend = 0;
    double w[2] = {INFINITY, 0};
    for (int k = 0; k < st->n; k++) {
        const struct br_mode *md = &st->mode[k];
        if (hypot(md->re, md->im) < 1e-4) zeros++;
        else if (md->im > 0 && md->kind == BR_MODE_HOPPING) v[BR_MEMO_HOP] = md->im;
        else if (md->im > 0 && md->kind == BR_MODE_PENDULUM)
            w[0] = fmin(w[0], md->im), w[1] = fmax(w[1], md->im), pend++;
    }
    v[BR_MEMO_ZEROS] = zeros;
    if (pend) v[BR_MEMO_PENDULUM_1] = w[0], v[BR_MEMO_PENDULUM_2] = w[1];
}

enum br_status br_memo_values(struct br_memo_values *out, struct br_error *err)
{
    double *v = out->value;
    for (int i = 0; i < BR_MEMO_COUNT; i++) v[i] = NAN;
    out->exact_area = out->hop_linearized = NAN;
    enum br_status first = BR_OK, s;
    struct br_error e, *use = err;
    struct br_params p;
    struct br_model *m;
/* keep the first error in the caller's record, the later ones in a scratch one */
#define NOTE(st)                                                                               \
    do {                                                                                       \
        if ((st) && !first) first = (st), use = &e;                                            \
    } while (0)

    if (!(s = memo_case("fig18", &p, &m, use))) {
        struct br_mass_props b;
        v[BR_MEMO_POWER] = br_model_power(m) * 1e-6;
        br_model_mass_props(m, BR_BODY_VEHICLE, &b);
        v[BR_MEMO_VEHICLE_MASS] = b.mass * 1e3;
        v[BR_MEMO_CM_Z] = b.cm[2];
        br_model_mass_props(m, BR_BODY_REFLECTOR, &b);
        v[BR_MEMO_REFLECTOR_MASS] = b.mass * 1e3;
        v[BR_MEMO_AREA] = br_model_area(m) * 1e4;
        /* the exact cone: polar Gauss is exact to the digits here */
        struct br_params g = p;
        g.quadrature = BR_QUAD_POLAR_GAUSS;
        struct br_model *mg;
        if (!(s = br_model_create(&g, &mg, use))) {
            out->exact_area = br_model_area(mg) * 1e4;
            br_model_free(mg);
        }
    }
    NOTE(s);
    br_model_free(m);

    if (!(s = memo_case("damped34-released", &p, &m, use)))
        br_model_joint_constants(m, 0, &v[BR_MEMO_HINGE_K], &v[BR_MEMO_HINGE_C]);
    NOTE(s);
    br_model_free(m);

    if (!(s = memo_case("damped34", &p, &m, use))) {
        struct br_state at;
        br_state_from_initial(m, &p.linearization, &at);
        struct br_stability st;
        if (!(s = br_stability_eigen(m, &at, BR_JACOBIAN_RAW, NULL, &st, use))) count_modes(&st, v);
    }
    NOTE(s);
    br_model_free(m);

    if (!(s = memo_case("p-star", &p, &m, use))) {
        const struct br_params *r = br_model_params(m);
        br_params_hop_estimate(r, &v[BR_MEMO_HOP_ESTIMATE], NULL); /* (NaN if it does not apply) */
        struct br_state at;
        br_state_from_initial(m, &r->linearization, &at);
        struct br_stability st;
        if (!(s = br_stability_eigen(m, &at, BR_JACOBIAN_TANGENT, NULL, &st, use)))
            for (int k = 0; k < st.n; k++)
                if (st.mode[k].kind == BR_MODE_HOPPING && st.mode[k].im > 0)
                    out->hop_linearized = st.mode[k].im;
    }
    NOTE(s);
    br_model_free(m);
#undef NOTE
    return first;
}
