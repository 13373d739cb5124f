/* the drawing of the vehicle: the mesh lies on the model's own surface and has its area, the
 * parts stay joined as the joints move, and the frames' poses carry the masses to the vehicle
 * CM the equations of motion use */
#include <math.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

static void rotate(const double q[4], const double v[3], double out[3])
{
    /* v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z), w = q[3] */
    double u[3] = {q[0], q[1], q[2]}, w = q[3];
    double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    double cc[3] = {u[1] * c[2] - u[2] * c[1], u[2] * c[0] - u[0] * c[2], u[0] * c[1] - u[1] * c[0]};
    for (int i = 0; i < 3; i++) out[i] = v[i] + 2 * w * c[i] + 2 * cc[i];
}

static void place(const double pos[3], const double q[4], const double v[3], double out[3])
{
    rotate(q, v, out);
    for (int i = 0; i < 3; i++) out[i] += pos[i];
}

static double dist(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

static const struct br_drawing_part *part(const struct br_drawing *d, const char *name)
{
    for (int i = 0; i < d->nparts; i++)
        if (!strcmp(d->parts[i].name, name)) return &d->parts[i];
    return NULL;
}

/* the mesh on the surface of each kind: the memo's polynomial over an elliptical base (both
 * semi-axes used), a spherical cap and a paraboloid */
static void mesh_on_surface(const char *shape, const char *name, const char *value)
{
    struct br_params p;
    br_params_case("p-star", &p, NULL);
    struct br_error err;
    if (strcmp(shape, "polynomial")) {
        if (br_params_set(&p, "shape", shape, &err) || br_params_set(&p, name, value, &err)) {
            printf("FAIL: shape %s: %s\n", shape, err.message);
            check_failed++;
            return;
        }
    } else
        p.half_span[1] = 0.08;
    struct br_model *m = test_model(&p);
    struct br_drawing *d;
    CHECK(br_model_drawing(m, 64, 256, &d, &err) == BR_OK, "a fine mesh is made");
    double worst = 0;
    for (int i = 0; i < d->nvertices; i++) {
        const double *v = d->vertices + 3 * i;
        double z = br_model_surface_height(m, v[0], v[1]);
        worst = fmax(worst, isnan(z) ? 1.0 : fabs(z - v[2]));
    }
    /* the vertices are the shape evaluated where they are: rounding only */
    CHECK_NEAR(worst, 0.0, 1e-14, "every vertex lies on br_model_surface_height");
    double area = 0;
    for (int k = 0; k < d->ntriangles; k++) {
        const double *a = d->vertices + 3 * d->triangles[3 * k], *b = d->vertices + 3 * d->triangles[3 * k + 1],
                     *c = d->vertices + 3 * d->triangles[3 * k + 2];
        double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, f[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double n[3] = {e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
        area += 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        /* counter-clockwise seen from +z_A: the normal's z is positive */
        if (n[2] <= 0) worst = -1;
    }
    CHECK(worst >= 0, "every triangle faces +z_A");
    /* chords of 256 segments lose 1 - sin(x)/x ~ (2 pi / 256)^2 / 6 = 1e-4 of the area; the
     * model's area (its 8 x 32 Gauss elements for the cone, exact for the other kinds) is as
     * close */
    CHECK_REL(area, br_model_area(m), 5e-4, "the mesh's area is the model's surface area");
    /* the rim: on the edge of the base, u = 1 */
    double rim = 0;
    for (int l = 0; l < d->nrim; l++) {
        const double *v = d->vertices + 3 * d->rim[l];
        rim = fmax(rim, fabs(br_model_surface_height(m, v[0], v[1]) - v[2]));
        /* a little further out is outside the rim (NaN) */
        if (!isnan(br_model_surface_height(m, 1.01 * v[0], 1.01 * v[1]))) rim = 1;
    }
    CHECK_NEAR(rim, 0, 1e-14, "the rim vertices are on the rim");
    /* the normals: the surface's gradient by central differences inside the rim. Step 1e-7 m:
     * truncation h^2 |f3| / 6, f3 the third derivative of the cone c1 u, ~ c1 / (a^3 u^2) at the
     * first ring (u = 1/64): ~ 2e5 1/m^2, so ~ 3e-9; rounding ~ 1e-16 * 0.06 / 1e-7 = 6e-11 */
    double off = 0;
    for (int i = 1; i < d->nvertices - d->nrim; i++) {
        const double *v = d->vertices + 3 * i, *n = d->normals + 3 * i, h = 1e-7;
        double zx = (br_model_surface_height(m, v[0] + h, v[1]) -
                     br_model_surface_height(m, v[0] - h, v[1])) / (2 * h);
        double zy = (br_model_surface_height(m, v[0], v[1] + h) -
                     br_model_surface_height(m, v[0], v[1] - h)) / (2 * h);
        double len = sqrt(1 + zx * zx + zy * zy), want[3] = {-zx / len, -zy / len, 1 / len};
        off = fmax(off, dist(n, want));
    }
    CHECK_NEAR(off, 0, 1e-8, "the vertex normals are the surface's (finite differences)");
    br_drawing_free(d);
    br_model_free(m);
}

/* the joints free and deflected: tube ends meet, the ball is where body B carries it, and the
 * frames with the bodies' mass properties give br_state_vehicle_cm */
static void joined_and_weighed(const char *name, double slider)
{
    struct br_params p;
    br_params_case(name, &p, NULL);
    p.hinge_locked[0] = p.hinge_locked[1] = 0;
    p.slider_locked = 0;
    struct br_model *m = test_model(&p);
    struct br_drawing *d;
    struct br_error err;
    CHECK(br_model_drawing(m, 8, 32, &d, &err) == BR_OK, "the drawing is made");
    double pos[3] = {0.01, -0.02, 0.005}, q[4] = {0.05, -0.03, 0.02, 0}, hinge[2] = {0.3, -0.2};
    q[3] = sqrt(1 - q[0] * q[0] - q[1] * q[1] - q[2] * q[2]);
    struct br_state s;
    br_state_from_pose(m, 1.0, pos, q, hinge, slider, &s);
    double ang[2], rate[2], off, off_rate;
    br_state_hinge(m, &s, ang, rate);
    br_state_slider(m, &s, &off, &off_rate);
    CHECK_NEAR(ang[0], 0.3, 0, "the state has the hinge angle it was given");
    CHECK_NEAR(off, slider, 0, "the state has the slider offset it was given");
    double fp[8][3], fq[8][4];
    int n = br_state_frame_poses(m, &s, fp, fq, 8);
    CHECK(n == d->frames, "a pose for every frame of the drawing");
    CHECK_NEAR(dist(fp[0], pos), 0, 0, "frame 0 is at the reflector CM");

    /* the hinge seen from body A (tube A's end) and from body B (its frame's origin, moved
     * back along the mast by the slider): one point */
    const struct br_drawing_part *ta = part(d, "tube A"), *ball = part(d, "ball");
    CHECK(ta && ball, "the drawing has tube A and the ball");
    double hA[3], origin[3] = {0, 0, 0}, hB[3];
    place(fp[ta->frame], fq[ta->frame], ta->b, hA);
    place(fp[n - 1], fq[n - 1], origin, hB);
    CHECK_NEAR(dist(hA, hB), fabs(slider), 1e-12, "body B hangs from the hinge, offset by the slider");

    /* the vehicle CM from the drawn frames and the bodies' masses; body B's mass properties
     * are given in frame A at zero joints, relative to the reflector CM, so relative to the
     * hinge (the last frame's origin) they are less r1 */
    struct br_mass_props A, B;
    br_model_mass_props(m, BR_BODY_SUBSTRUCTURE_A, &A);
    br_model_mass_props(m, BR_BODY_SUBSTRUCTURE_B, &B);
    double cA[3], cB[3], bB[3] = {B.cm[0] - p.r1[0], B.cm[1] - p.r1[1], B.cm[2] - p.r1[2]};
    place(fp[0], fq[0], A.cm, cA);
    place(fp[n - 1], fq[n - 1], bB, cB);
    double cm[3], want[3];
    for (int i = 0; i < 3; i++) cm[i] = (A.mass * cA[i] + B.mass * cB[i]) / (A.mass + B.mass);
    br_state_vehicle_cm(m, &s, want);
    /* the same sums in another order: rounding at 1e-16 of metres */
    CHECK_NEAR(dist(cm, want), 0, 1e-14, "the drawn frames carry the masses to the vehicle CM");

    /* the ball: where B's frame puts it, its radius the model's */
    double b[3];
    place(fp[ball->frame], fq[ball->frame], ball->a, b);
    CHECK_NEAR(ball->radius, p.ball_radius, 0, "the ball is drawn at its radius");
    CHECK(ball->frame == n - 1, "the ball rides on the last frame");
    br_drawing_free(d);
    br_model_free(m);
}

static void beam_ray(void)
{
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    struct br_model *m = test_model(&p);
    double target[3] = {0.03, -0.02, 0.01}, o[3], dir[3];
    br_model_beam_ray(m, 0.0, target, o, dir);
    CHECK_NEAR(dist(o, p.source), 0, 0, "a point source's rays start at the source");
    double along[3] = {target[0] - o[0], target[1] - o[1], target[2] - o[2]}, len = dist(target, o);
    double cosang = (along[0] * dir[0] + along[1] * dir[1] + along[2] * dir[2]) / len;
    CHECK_NEAR(cosang, 1, 1e-15, "and point at the target");
    double I[3];
    br_model_intensity(m, 0.0, target, I);
    CHECK_NEAR(dist(dir, I), 0, 1e-15, "the way the model's light travels");
    br_model_free(m);
}

/* a collimated beam, tilted: rays parallel to its axis, from the source's plane across it, and
 * the drawing's axis the beam's */
static void collimated_ray(void)
{
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    struct br_error err;
    if (br_params_set(&p, "beam", "gaussian", &err) || br_params_set(&p, "beam_waist", "0.2", &err) ||
        br_params_set(&p, "beam_tilt_x", "10", &err)) {
        printf("FAIL: a collimated beam: %s\n", err.message);
        check_failed++;
        return;
    }
    struct br_model *m = test_model(&p);
    struct br_drawing *d;
    CHECK(br_model_drawing(m, 4, 16, &d, &err) == BR_OK, "the drawing is made");
    double target[3] = {0.03, -0.02, 0.01}, o[3], dir[3], I[3];
    br_model_beam_ray(m, 0.0, target, o, dir);
    br_model_intensity(m, 0.0, target, I);
    CHECK_NEAR(dist(dir, I), 0, 1e-15, "the ray goes the way the model's light travels");
    CHECK_NEAR(dist(dir, d->beam_axis), 0, 1e-15, "along the beam's axis");
    CHECK_NEAR(sin(10 * M_PI / 180), d->beam_axis[0], 1e-12, "which leans 10 deg toward +X");
    /* the ray starts in the plane through the source across the axis */
    double rel[3] = {o[0] - p.source[0], o[1] - p.source[1], o[2] - p.source[2]};
    CHECK_NEAR(rel[0] * dir[0] + rel[1] * dir[1] + rel[2] * dir[2], 0, 1e-15, "from the source's plane");
    /* a point below that plane: the ray still comes from upstream, 2 max(a, b) = 0.22 m */
    double low[3] = {0.0, 0.0, -0.6}, back;
    br_model_beam_ray(m, 0.0, low, o, dir);
    back = (low[0] - o[0]) * dir[0] + (low[1] - o[1]) * dir[1] + (low[2] - o[2]) * dir[2];
    CHECK_NEAR(back, 0.22, 1e-12, "a point below the source's plane: from 0.22 m upstream");
    br_drawing_free(d);
    br_model_free(m);
}

int main(void)
{
    mesh_on_surface("polynomial", NULL, NULL);
    mesh_on_surface("sphere", "curvature_radius", "0.3");
    mesh_on_surface("paraboloid", "focal_length", "0.1");
    joined_and_weighed("damped34-released", 0.0);  /* hinge away from the ball */
    joined_and_weighed("damped34-released", 0.02); /* and with the slider out */
    joined_and_weighed("fig18", 0.015);            /* hinge at the ball: slider on A's mast */
    beam_ray();
    collimated_ray();
    return check_summary();
}
