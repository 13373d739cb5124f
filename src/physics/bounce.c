/* the single-bounce check (project docs, no multiple reflections)
 *
 * For each lit element the reflected ray d' = d - 2 (d.n) n leaves the surface on the lit side.
 * It can only meet the surface again before it leaves the rim cylinder u = 1 or drops below the
 * lowest surface point; g(t) = z_ray(t) - z_surface(x(t), y(t)) is sampled there and a hit is
 * g >= 0. For a cone (f linear in u, u convex along a line) g is convex along the ray, so its
 * end point alone decides exactly; other shapes are sampled. */
#include <math.h>

#include "model.h"

enum { SAMPLES = 12 };

static double surface_z(const struct br_model *m, double x, double y) /* no rim test */
{
    double f, df;
    double u = br_shape_u(&m->p, x + m->surface_offset.x, y + m->surface_offset.y);
    br_shape_eval(&m->p, u, &f, &df);
    return f - m->surface_offset.z;
}

/* t > 0 at which p + t d leaves the elliptical cylinder u = 1 (p inside it) */
static double rim_exit(const struct br_model *m, vec3 p, vec3 d)
{
    double ia = 1.0 / m->p.half_span[0], ib = 1.0 / m->p.half_span[1];
    double px = (p.x + m->surface_offset.x) * ia, py = (p.y + m->surface_offset.y) * ib;
    double dx = d.x * ia, dy = d.y * ib;
    double A = dx * dx + dy * dy, B = px * dx + py * dy, C = px * px + py * py - 1.0;
    if (A <= 0.0) return INFINITY;
    double disc = B * B - A * C;
    return (-B + sqrt(fmax(disc, 0.0))) / A;
}

int br_model_bounce_check(const struct br_model *m, const struct br_state *s, int *first)
{
    struct br_beam_view b = br_beam_view(m, s->x, 1.0);
    const struct br_elements *el = &m->el;
    const double tol = 1e-12 * (m->p.half_span[0] + m->p.half_span[1]);
    int cone = 1; /* f linear in u: g is convex along the ray, its end point decides */
    for (int k = 2; k < m->p.shape_terms; k++) cone &= m->p.shape[k] == 0.0;
    cone &= m->p.shape[1] <= 0.0;
    const int first_sample = cone ? SAMPLES : 1;
    int count = 0;
    *first = -1;
    for (int i = 0; i < el->n; i++) {
        vec3 p = v3(el->px[i], el->py[i], el->pz[i]), n = v3(el->nx[i], el->ny[i], el->nz[i]);
        vec3 sv = v3_add(p, b.d);
        double sn = v3_dot(sv, n);
        if (!(v3_dot(sv, b.axis) > 0.0 && sn > 0.0)) continue; /* not lit */
        vec3 d = v3_scale(sv, 1.0 / v3_norm(sv));
        vec3 r = v3_sub(d, v3_scale(n, 2.0 * v3_dot(d, n)));
        double tend = rim_exit(m, p, r);
        if (r.z < 0.0) tend = fmin(tend, (m->surface_zmin - p.z) / r.z);
        if (!(tend > 0.0) || !isfinite(tend)) continue;
        int hit = 0;
        for (int k = first_sample; k <= SAMPLES && !hit; k++) {
            vec3 q = v3_add(p, v3_scale(r, tend * k / SAMPLES));
            hit = q.z - surface_z(m, q.x, q.y) >= tol;
        }
        if (hit) {
            if (*first < 0) *first = i;
            count++;
        }
    }
    return count;
}
