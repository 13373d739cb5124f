/* the studies' decisions the library makes for every client: exact properties, and numbers
 * with their tolerances */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

/* the boundary's quadrants: each mirrored point is a reflection of a first-quadrant point, and
 * the whole curve runs once round the origin */
static void mirror(void)
{
    enum { N = 7 };
    double x[N], y[N], x4[4 * N], y4[4 * N];
    int q[4 * N];
    for (int i = 0; i < N; i++) { /* an ellipse's quarter, from (a, 0) to (0, b) */
        double t = 0.5 * M_PI * i / (N - 1);
        x[i] = i == N - 1 ? 0.0 : 0.08 * cos(t);
        y[i] = 0.05 * sin(t);
    }
    br_boundary_mirror(x, y, N, x4, y4, q);
    int exact = 1, order = 1;
    for (int j = 0; j < 4 * N; j++) {
        int quad = j / N + 1, k = j % N, i = quad % 2 ? k : N - 1 - k;
        double sx = quad == 2 || quad == 3 ? -1 : 1, sy = quad >= 3 ? -1 : 1;
        exact &= q[j] == quad && x4[j] == sx * x[i] && y4[j] == sy * y[i];
        /* the angle round the origin never goes back (-0 keeps the quadrant's side) */
        double a = atan2(y4[j], x4[j]);
        if (a < 0 || (a == 0 && signbit(y4[j]))) a += 2 * M_PI;
        if (j > 0) {
            double b = atan2(y4[j - 1], x4[j - 1]);
            if (b < 0 || (b == 0 && signbit(y4[j - 1]))) b += 2 * M_PI;
            order &= a >= b;
        }
    }
    CHECK(exact, "quadrant q holds the first quadrant's points reflected (x by q = 2, 3; y by "
                 "q = 3, 4), quadrants 2 and 4 reversed");
    CHECK(order, "the mirrored boundary runs round the origin in order");

    struct br_params p;
    br_params_case("p-star", &p, NULL);
    CHECK(br_boundary_symmetric(&p), "P* is symmetric in x and y");
    struct br_params t = p;
    t.beam_tilt_deg[0] = 1;
    CHECK(!br_boundary_symmetric(&t), "a tilted beam has no mirror image");
    t = p;
    t.initial.rate_deg_s[2] = 100;
    CHECK(!br_boundary_symmetric(&t), "a spin turns the other way in a mirror");
    t = p;
    snprintf(t.beam, sizeof t.beam, "ring");
    t.ring_radius = 0.05;
    t.ring_lobes = 3;
    CHECK(!br_boundary_symmetric(&t), "three ring lobes do not map onto themselves under x -> -x");
    t.ring_lobes = 4;
    CHECK(br_boundary_symmetric(&t), "four ring lobes do");
}

/* a map run in two shares and merged is the map run whole, point for point and ray for ray
 * (each point's run depends on its own values only, so the results are exactly equal) */
static void shares(void)
{
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    p.final_time = 3;
    p.gauss_radial = 4;
    p.gauss_angular = 12;
    p.tolerance = 1e-8;
    struct br_model *m = test_model(&p);
    const struct br_sweep_axis axes[2] = {{"x0", -0.09, 0.09, 0.045}, {"y0", 0.0, 0.09, 0.045}};
    enum { COUNT = 15, RAYS = 3 };
    struct br_domain_point whole[COUNT], part[2][COUNT];
    double rays_whole[RAYS], rays_part[2][RAYS];
    struct br_error err;
    struct br_domain_hooks hooks = {0};
    hooks.ranks = 1;
    int failed = br_domain_map(m, axes, 2, whole, NULL, &hooks, &err) != BR_OK ||
                 br_domain_rays(m, RAYS, 0.1, 0.025, 0.005, rays_whole, NULL, &hooks, &err);
    size_t size = br_domain_share_size(COUNT, RAYS);
    CHECK(size == 2 * COUNT + RAYS, "a share's buffer: status and t_end per point, one per ray");
    double buf[2][2 * COUNT + RAYS];
    for (int r = 0; r < 2; r++) {
        hooks.rank = r;
        hooks.ranks = 2;
        failed |= br_domain_map(m, axes, 2, part[r], NULL, &hooks, &err) != BR_OK ||
                  br_domain_rays(m, RAYS, 0.1, 0.025, 0.005, rays_part[r], NULL, &hooks, &err);
        br_domain_share_pack(part[r], COUNT, rays_part[r], RAYS, r, 2, buf[r]);
    }
    CHECK(!failed, "the whole map and both shares ran");
    br_domain_share_merge(buf[0], buf[1], size);
    br_domain_share_unpack(buf[0], part[0], COUNT, rays_part[0], RAYS);
    int same = 1, bounded = 0;
    for (int i = 0; i < COUNT; i++) {
        same &= part[0][i].status == whole[i].status && part[0][i].t_end == whole[i].t_end &&
                part[0][i].value[0] == whole[i].value[0] &&
                part[0][i].value[1] == whole[i].value[1];
        bounded += whole[i].status == BR_OK;
    }
    for (int k = 0; k < RAYS; k++)
        same &=
            rays_part[0][k] == rays_whole[k] || (isnan(rays_part[0][k]) && isnan(rays_whole[k]));
    CHECK(same, "two shares merged: every point's status and t_end and every ray's radius as the "
                "whole run's");
    CHECK(bounded > 0 && bounded < COUNT, "the map holds bounded and unbounded points (so the "
                                          "merge had both kinds to carry)");
    br_model_free(m);
}

/* the fast numerics and a map's default grid */
static void map_defaults(void)
{
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    br_params_use_memo_numerics(&p);
    br_params_use_fast_numerics(&p);
    CHECK(p.quadrature == BR_QUAD_POLAR_GAUSS && p.integrator == BR_INTEGRATOR_RK8PD &&
              p.tolerance == 1e-8,
          "fast numerics: polar Gauss and rk8pd at 1e-8, whatever the case had");
    struct br_model *m = test_model(&p);
    CHECK(br_model_element_count(m) == 6 * 24, "fast numerics: 6 x 24 polar Gauss elements");
    struct br_sweep_axis axes[2];
    int n = br_domain_default_axes(m, axes);
    const double R = 0.11; /* fig18's bound_radius resolves to max(a, b) = 11 cm */
    CHECK(n == 2 && !strcmp(axes[0].name, "x0") && !strcmp(axes[1].name, "y0"),
          "the default map is over x0 and y0");
    for (int a = 0; a < 2; a++) {
        CHECK_NEAR(axes[a].from, -R, 1e-15, "default axis from -bound_radius");
        CHECK_NEAR(axes[a].to, R, 1e-15, "default axis to +bound_radius");
        CHECK(br_sweep_axis_count(&axes[a]) == 21, "default axis in tenths of bound_radius: 21");
    }
    double rmax, dr, tol;
    const struct br_sweep_axis lopsided[1] = {{"x0", -0.03, 0.08, 0.01}};
    br_domain_rays_default(lopsided, &rmax, &dr, &tol);
    CHECK(rmax == 0.08 && dr == 0.01 && tol == 0.01 / 64,
          "rays: out to the first axis's farther end, at its step, bisected to step / 64");
    br_model_free(m);
}

/* a sweep's stable ranges: the maximal runs of points with a result that is not unstable */
static void stable_ranges(void)
{
    /* s: stable, u: unstable, f: no result; F: the eigenvalues stable but Floquet unstable */
    const char pattern[] = "ssusfssFsu";
    enum { N = sizeof pattern - 1 };
    struct br_sweep_point pts[N];
    memset(pts, 0, sizeof pts);
    for (int i = 0; i < N; i++) {
        pts[i].value[0] = 0.2 + 0.01 * i;
        pts[i].status = pattern[i] == 'f' ? BR_ERR_CANNOT_LEVITATE : BR_OK;
        pts[i].eig.verdict = pattern[i] == 'u' ? BR_UNSTABLE : BR_NEUTRALLY_STABLE;
        pts[i].has_floquet = pattern[i] == 'F';
        pts[i].floquet.verdict = BR_UNSTABLE;
    }
    double r[8][2];
    int n = br_sweep_stable_ranges(pts, N, 0, r, 8);
    CHECK(n == 3 && br_sweep_stable_ranges(pts, N, 0, NULL, 0) == 3,
          "eigenvalue ranges: 0-1, 3, 5-8 (a point without a result or unstable ends a range)");
    CHECK(r[0][0] == pts[0].value[0] && r[0][1] == pts[1].value[0] && r[1][0] == pts[3].value[0] &&
              r[1][1] == pts[3].value[0] && r[2][0] == pts[5].value[0] &&
              r[2][1] == pts[8].value[0],
          "eigenvalue ranges: first and last values of each run");
    n = br_sweep_stable_ranges(pts, N, 1, r, 8);
    CHECK(n == 4 && r[2][1] == pts[6].value[0] && r[3][0] == pts[8].value[0] &&
              r[3][1] == pts[8].value[0],
          "Floquet ranges: the point whose multipliers grow splits 5-8 into 5-6 and 8");
    n = br_sweep_stable_ranges(pts, N, 1, r, 2);
    CHECK(n == 4, "the count is the whole count when fewer are taken");
}

/* Floquet multipliers from the adaptive integrator agree with RK4's to RK4's own error.
 * RK4 is fourth order, so halving its step changes the multipliers by 15/16 of its error at the
 * step: twice that difference bounds the disagreement, plus 1e-8 for the adaptive flows (their
 * multipliers move by 2.5e-9 between the tolerances 1e-10 and 1e-8). Measured with 1000 deg/s
 * of spin: RK4 and rk8pd 1.45e-7 apart at most, RK4 and RK4 at half the step 1.36e-7 */
static void floquet_integrators(double spin_deg)
{
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    p.initial.rate_deg_s[2] = p.linearization.rate_deg_s[2] = spin_deg;
    struct br_stability a, half, b;
    struct br_error err;
    const double period = br_floquet_period(spin_deg * M_PI / 180, 2.0);
    /* RK4 at its step (period / 400 with spin, the case's 5 ms without) and at half that */
    struct br_params q = p;
    q.step = spin_deg != 0 ? 0.5 * period / 400 : 0.5 * p.step;
    struct br_model *m = test_model(&p), *mh = test_model(&q);
    struct br_state at, at_h;
    br_state_from_initial(m, &p.linearization, &at);
    br_state_from_initial(mh, &q.linearization, &at_h);
    int failed = br_stability_floquet(m, &at, period, &a, &err) != BR_OK ||
                 br_stability_floquet(mh, &at_h, period, &half, &err) != BR_OK ||
                 br_stability_floquet_with(m, &at, period, br_integrator_of(BR_INTEGRATOR_RK8PD),
                                           &b, &err) != BR_OK;
    CHECK(!failed, "Floquet multipliers with RK4, RK4 at half the step and rk8pd");
    if (failed) return;
    struct br_stability with_rk4;
    br_stability_floquet_with(m, &at, period, NULL, &with_rk4, &err);
    CHECK(!memcmp(&with_rk4, &a, sizeof a), "no integrator given: RK4, the same numbers");
    CHECK(a.n == b.n && a.verdict == b.verdict, "RK4 and rk8pd: the same multipliers' verdict");
    /* each mode's disagreement over its bound: at most 1 */
    double ratio = 0, largest = 0;
    for (int k = 0; k < a.n && k < b.n; k++) {
        CHECK(a.mode[k].kind == b.mode[k].kind, "RK4 and rk8pd: the same mode kinds in order");
        double off = hypot(a.mode[k].re - b.mode[k].re, a.mode[k].im - b.mode[k].im);
        double rk4 = hypot(a.mode[k].re - half.mode[k].re, a.mode[k].im - half.mode[k].im);
        ratio = fmax(ratio, off / (2 * 16.0 / 15.0 * rk4 + 1e-8));
        largest = fmax(largest, off);
    }
    printf("Floquet at %g deg/s: RK4 and rk8pd at most %.3g apart (%.2f of the bound)\n", spin_deg,
           largest, ratio);
    CHECK_NEAR(ratio, 0, 1,
               spin_deg != 0 ? "Floquet multipliers with 1000 deg/s of spin: rk8pd "
                               "as RK4, within twice RK4's own error"
                             : "Floquet multipliers without spin: rk8pd as RK4, "
                               "within twice RK4's own error");
    br_model_free(m);
    br_model_free(mh);
}

/* the convergence table's frequencies: the 34 cm case on the memo grid N = 25 against the memo's
 * 1.1646, 3.1848 and 6.4547 rad/s, printed to 5 digits: half a unit in the last is at most
 * 4.3e-5 of them, and 1e-4 relative allows as much again for the finite differences */
static void frequencies(void)
{
    struct br_params p;
    br_params_case("damped34", &p, NULL);
    br_params_use_memo_numerics(&p);
    struct br_model *m = test_model(&p);
    struct br_state at;
    br_state_from_initial(m, &p.linearization, &at);
    struct br_stability st;
    struct br_error err;
    CHECK(br_stability_eigen(m, &at, BR_JACOBIAN_TANGENT, NULL, &st, &err) == BR_OK,
          "damped34 linearises");
    double low, high, hop;
    br_stability_frequencies(&st, &low, &high, &hop);
    printf("damped34, memo grid: pendulum %.5f, %.5f, hop %.5f rad/s\n", low, high, hop);
    CHECK_REL(low, 1.1646, 1e-4, "lower pendulum-yo-yo frequency, as the memo's");
    CHECK_REL(high, 3.1848, 1e-4, "higher pendulum-yo-yo frequency, as the memo's");
    CHECK_REL(hop, 6.4547, 1e-4, "hopping frequency, as the memo's");
    /* each is the imaginary part of a mode of its kind, and none of the kind lies outside */
    int found[3] = {0, 0, 0}, inside = 1;
    for (int i = 0; i < st.n; i++) {
        const struct br_mode *md = &st.mode[i];
        found[0] |= md->kind == BR_MODE_PENDULUM && md->im == low;
        found[1] |= md->kind == BR_MODE_PENDULUM && md->im == high;
        found[2] |= md->kind == BR_MODE_HOPPING && md->im == hop;
        if (md->kind == BR_MODE_PENDULUM && md->im > 0) inside &= md->im >= low && md->im <= high;
    }
    CHECK(found[0] && found[1] && found[2] && inside,
          "the frequencies are modes' own, the pendulum ones the extremes of their kind");
    br_model_free(m);
}

int main(void)
{
    frequencies();
    floquet_integrators(1000);
    floquet_integrators(0);
    stable_ranges();
    map_defaults();
    mirror();
    shares();
    return check_summary();
}
