/* the vehicle's geometry for drawing: the surface as a mesh from the model's own shape, the
 * mast's parts on the frames of the joint table, and the frames' poses at a state */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "model.h"

/* unit quaternion (scalar last) of a rotation matrix (Shepperd's method: the largest of the four
 * squared components first, so that no division is by a small number) */
static quat m3_to_q(mat3 r)
{
    double tr = r.m[0][0] + r.m[1][1] + r.m[2][2];
    quat q;
    if (tr >= r.m[0][0] && tr >= r.m[1][1] && tr >= r.m[2][2]) {
        double s = 2.0 * sqrt(1.0 + tr);
        q = (quat){(r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s,
                   (r.m[1][0] - r.m[0][1]) / s, 0.25 * s};
    } else if (r.m[0][0] >= r.m[1][1] && r.m[0][0] >= r.m[2][2]) {
        double s = 2.0 * sqrt(1.0 + r.m[0][0] - r.m[1][1] - r.m[2][2]);
        q = (quat){0.25 * s, (r.m[0][1] + r.m[1][0]) / s, (r.m[0][2] + r.m[2][0]) / s,
                   (r.m[2][1] - r.m[1][2]) / s};
    } else if (r.m[1][1] >= r.m[2][2]) {
        double s = 2.0 * sqrt(1.0 - r.m[0][0] + r.m[1][1] - r.m[2][2]);
        q = (quat){(r.m[0][1] + r.m[1][0]) / s, 0.25 * s, (r.m[1][2] + r.m[2][1]) / s,
                   (r.m[0][2] - r.m[2][0]) / s};
    } else {
        double s = 2.0 * sqrt(1.0 - r.m[0][0] - r.m[1][1] + r.m[2][2]);
        q = (quat){(r.m[0][2] + r.m[2][0]) / s, (r.m[1][2] + r.m[2][1]) / s, 0.25 * s,
                   (r.m[1][0] - r.m[0][1]) / s};
    }
    /* one sign for all frames of a run, so that a viewer interpolating them turns the short way */
    if (q.w < 0) q = (quat){-q.x, -q.y, -q.z, -q.w};
    return q_normalize(q);
}

static void put_part(struct br_drawing *d, enum br_part_kind kind, const char *name, int frame,
                     vec3 a, vec3 b, double radius, int locked)
{
    struct br_drawing_part *p = &d->parts[d->nparts++];
    p->kind = kind;
    p->name = name;
    p->frame = frame;
    v3_store(a, p->a);
    v3_store(b, p->b);
    p->radius = radius;
    p->locked = locked;
}

enum br_status br_model_drawing(const struct br_model *m, int rings, int segments,
                                struct br_drawing **out, struct br_error *err)
{
    *out = NULL;
    if (rings < 1 || segments < 3 || rings > 1000 || segments > 10000)
        return br_fail(err, BR_ERR_INPUT, "rings",
                       "a surface mesh needs 1 to 1000 rings and 3 to 10000 segments (%d, %d)",
                       rings, segments);
    const struct br_params *p = &m->p;
    const struct br_shape *sh = &m->shape;
    struct br_drawing *d = calloc(1, sizeof *d);
    if (!d) return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the drawing");
    d->nvertices = 1 + rings * segments;
    d->ntriangles = segments * (2 * rings - 1);
    d->nrim = segments;
    d->vertices = malloc(sizeof(double) * 3 * (size_t)d->nvertices);
    d->normals = malloc(sizeof(double) * 3 * (size_t)d->nvertices);
    d->triangles = malloc(sizeof(int) * 3 * (size_t)d->ntriangles);
    d->rim = malloc(sizeof(int) * (size_t)d->nrim);
    d->parts = calloc(3 + BR_JOINT_MAX, sizeof *d->parts);
    if (!d->vertices || !d->normals || !d->triangles || !d->rim || !d->parts) {
        br_drawing_free(d);
        return br_fail(err, BR_ERR_NOMEM, NULL, "no memory for the drawing");
    }

    /* vertices on the shape z = f(u) over the elliptical base, apex first, then ring by ring;
     * frame A is the shape's coordinates moved to the reflector CM. A kind with ray queries
     * (a mesh, the groove) has the rectangle |x| <= a, |y| <= b for its base: each ring is
     * stretched onto it (segments a multiple of 8 put vertices on its corners, a multiple of 4
     * on the groove's fold), and the surface is found by a ray from below (a point a mesh
     * leaves open goes on its lowest plane, facing +z_A) */
    const double a = sh->a, b = sh->b;
    vec3 o = m->surface_offset;
    double reach = 0.0;
    for (int k = 0; k <= rings; k++) {
        double u = (double)k / rings, f = 0.0, df = 0.0;
        if (sh->type->eval) br_shape_eval(sh, u, &f, &df);
        for (int l = 0; l < (k ? segments : 1); l++) {
            double t = 2.0 * M_PI * l / segments;
            int v = k ? 1 + (k - 1) * segments + l : 0;
            if (!sh->type->eval) {
                double stretch = u / fmax(fabs(cos(t)), fabs(sin(t)));
                double hx = fmax(-a, fmin(a, a * stretch * cos(t))) - o.x;
                double hy = fmax(-b, fmin(b, b * stretch * sin(t))) - o.y;
                vec3 q, n;
                if (!br_ray_hit(m, v3(hx, hy, m->surface_zmin - 1.0), v3(0, 0, 1), &q, &n)) {
                    q = v3(hx, hy, m->surface_zmin);
                    n = v3(0, 0, 1);
                }
                if (n.z < 0.0) n = v3_scale(n, -1.0);
                v3_store(q, d->vertices + 3 * v);
                v3_store(n, d->normals + 3 * v);
                reach = fmax(reach, v3_norm(q));
                continue;
            }
            vec3 x = v3_sub(v3(a * u * cos(t), b * u * sin(t), f), o);
            v3_store(x, d->vertices + 3 * v);
            /* the normal from the gradient of f(u), as the elements have it (the apex's +z_A) */
            double zx = k ? df * cos(t) / a : 0.0, zy = k ? df * sin(t) / b : 0.0;
            double len = sqrt(1.0 + zx * zx + zy * zy);
            v3_store(v3(-zx / len, -zy / len, 1.0 / len), d->normals + 3 * v);
            reach = fmax(reach, v3_norm(x));
        }
    }
    int *tri = d->triangles;
    for (int l = 0; l < segments; l++) {
        int l1 = (l + 1) % segments;
        *tri++ = 0, *tri++ = 1 + l, *tri++ = 1 + l1;
        for (int k = 1; k < rings; k++) {
            int i0 = 1 + (k - 1) * segments, i1 = 1 + k * segments;
            *tri++ = i0 + l, *tri++ = i1 + l, *tri++ = i1 + l1;
            *tri++ = i0 + l, *tri++ = i1 + l1, *tri++ = i0 + l1;
        }
    }
    for (int l = 0; l < segments; l++) d->rim[l] = 1 + (rings - 1) * segments + l;

    /* the parts: surface and tube A on body A's frame; each joint on the frame it hangs from, at
     * its offset; tube B and the ball on the last frame, relative to its origin (the hinge, moved
     * by the slider), in the axes body A has when the joints are at zero */
    vec3 zero = v3(0, 0, 0), h = v3_load(p->r1), r2 = v3_load(p->r2);
    const int last = m->njoint;
    d->frames = m->njoint + 1;
    d->surface_frame = 0;
    put_part(d, BR_PART_SURFACE, "reflector", 0, zero, zero, 0.0, 1);
    const int mast = p->mast != BR_MAST_NONE; /* without one: the surface alone */
    if (mast && v3_norm(h) > 0)
        put_part(d, BR_PART_TUBE, "tube A", 0, zero, h, p->tube_radius, 1);
    for (int j = 0; mast && j < m->njoint; j++) {
        const struct br_joint *jt = &m->joint[j];
        put_part(d, jt->type == BR_JOINT_REVOLUTE ? BR_PART_HINGE : BR_PART_SLIDER, jt->name,
                 jt->parent, jt->offset, jt->axis, p->tube_radius, jt->locked);
    }
    vec3 ball = v3_scale(r2, -1.0);
    if (mast && v3_norm(r2) > 0)
        put_part(d, BR_PART_TUBE, "tube B", last, zero, ball, p->tube_radius, 1);
    if (mast) put_part(d, BR_PART_BALL, "ball", last, ball, zero, p->ball_radius, 1);

    if (mast) reach = fmax(reach, v3_norm(h) + v3_norm(r2) + p->ball_radius);
    d->span = 2.0 * reach;
    /* the beam: its axis, and where its rays start on the axis at t = 0 */
    const struct br_beam *bm = &m->beam;
    v3_store(bm->axis, d->beam_axis);
    vec3 anchor = v3_add(m->source, v3(bm->offset[0], bm->offset[1], 0));
    if (bm->type->family == BR_BEAM_COLLIMATED) {
        vec3 c = v3(bm->offset[0], bm->offset[1], 0); /* the axis's point at Z = 0 */
        anchor = v3_add(c, v3_scale(bm->axis, v3_dot(v3_sub(m->source, c), bm->axis)));
    }
    v3_store(anchor, d->beam_origin);
    *out = d;
    return BR_OK;
}

void br_drawing_free(struct br_drawing *d)
{
    if (!d) return;
    free(d->vertices);
    free(d->normals);
    free(d->triangles);
    free(d->rim);
    free(d->parts);
    free(d);
}

int br_state_frame_poses(const struct br_model *m, const struct br_state *s, double (*pos)[3],
                         double (*quat)[4], int max)
{
    vec3 x[BR_JOINT_MAX + 1];
    mat3 R[BR_JOINT_MAX + 1];
    br_tree_frames(m, s->x, x, R);
    int n = m->njoint + 1 < max ? m->njoint + 1 : max;
    for (int j = 0; j < n; j++) {
        v3_store(x[j], pos[j]);
        q_store(m3_to_q(R[j]), quat[j]);
    }
    return n;
}

void br_state_from_pose(const struct br_model *m, double t, const double pos[3],
                        const double quat[4], const double hinge[2], double slider,
                        struct br_state *s)
{
    br_state_from_initial(m, NULL, s);
    s->t = t;
    for (int i = 0; i < 3; i++) s->x[BR_X_POS + i] = pos[i];
    for (int i = 0; i < 4; i++) s->x[BR_X_QUAT + i] = quat[i];
    for (int j = 0; j < m->njoint; j++) {
        const struct br_joint *jt = &m->joint[j];
        if (jt->locked) continue;
        double q = j == m->slider_joint ? slider : j == m->hinge_joint[0] ? hinge[0] : hinge[1];
        s->x[BR_X_RIGID + jt->free_index] = q;
    }
}

void br_model_beam_ray(const struct br_model *m, double t, const double target[3],
                       double origin[3], double dir[3])
{
    const struct br_beam *bm = &m->beam;
    vec3 p = v3_load(target);
    if (bm->type->family == BR_BEAM_COLLIMATED) {
        /* parallel to the axis, from the plane of the source across it, or from a reflector's
         * span upstream when the point is not beyond that plane */
        double along = v3_dot(v3_sub(p, m->source), bm->axis);
        double least = 2.0 * fmax(m->shape.a, m->shape.b);
        v3_store(bm->axis, dir);
        v3_store(v3_sub(p, v3_scale(bm->axis, fmax(along, least))), origin);
        return;
    }
    double j[2];
    br_beam_jitter(bm, t, j);
    vec3 s = v3_add(m->source, v3(bm->offset[0] + j[0], bm->offset[1] + j[1], 0));
    vec3 d = v3_sub(p, s);
    double len = v3_norm(d);
    v3_store(s, origin);
    v3_store(len > 0 ? v3_scale(d, 1.0 / len) : bm->axis, dir);
}
