/* reflector shapes as the physics sees them (project docs, shapes)
 *
 * A shape kind is a const struct br_shape_type in a file of its own under shapes/ and one entry
 * in the table of shape.c. Every kind today is a surface of revolution over the base ellipse
 * (x/a)^2 + (y/b)^2 <= 1: it gives its height z(u) and slope dz/du against the normalised
 * radius u, from which the quadratures build the elements; a kind whose thin-shell area, centre
 * and inertia are known exactly says so, and the reflector's mass comes from them instead of
 * from the elements (the memo's polynomial keeps the memo's element sums). */
#ifndef BR_SHAPE_H
#define BR_SHAPE_H

#include "beamrider.h"
#include "core/vecmath.h"

struct br_shape {
    const struct br_shape_type *type;
    double a, b;      /* base semi-axes, m */
    double k[BR_SHAPE_MAX]; /* the kind's coefficients (each file says which) */
    int terms;
    /* profile: z(r) through the table's rows (a spline; GSL's, behind void pointers) */
    void *spline;
    double *xs, *ys;
    int rows;
};

struct br_shape_type {
    const char *name;
    const char *description;
    /* 1: the base must be a circle (a = b) */
    int circular;
    /* 1: the reflector's mass properties from the exact thin-shell integrals of z(r); 0: from
     * the elements */
    int exact_mass;
    /* check the kind's params, fill k (and the spline) */
    enum br_status (*prepare)(const struct br_params *p, struct br_shape *s, struct br_error *err);
    /* height z and slope dz/du at normalised radius u in [0, 1] */
    void (*eval)(const struct br_shape *s, double u, double *z, double *dz);
    void (*release)(struct br_shape *s); /* NULL: nothing to free */
};

const struct br_shape_type *br_shape_type_find(const char *name);
enum br_status br_shape_prepare(const struct br_params *p, struct br_shape *s, struct br_error *err);
void br_shape_free(struct br_shape *s);

static inline void br_shape_eval(const struct br_shape *s, double u, double *z, double *dz)
{
    s->type->eval(s, u, z, dz);
}

/* the normalised radius of (x, y) in the shape's own coordinates */
static inline double br_shape_u(const struct br_shape *s, double x, double y)
{
    double ux = x / s->a, uy = y / s->b;
    return sqrt(ux * ux + uy * uy);
}

/* height z and gradient (dz/dx, dz/dy) of the surface over base point (x, y) of the shape's own
 * coordinates (at the apex the gradient is taken as 0, as the memo does) */
static inline void br_shape_slope(const struct br_shape *s, double x, double y, double *z,
                                  double *zx, double *zy)
{
    double u = br_shape_u(s, x, y), dz;
    br_shape_eval(s, u, z, &dz);
    *zx = *zy = 0.0;
    if (u > 0.0) {
        *zx = dz * x / (s->a * s->a * u);
        *zy = dz * y / (s->b * s->b * u);
    }
}

/* thin-shell integrals over the surface of dA, z dA, z^2 dA and x^2 dA (= y^2 dA) in the shape's
 * own coordinates, by adaptive quadrature of z(r) to 1e-12 relative (circular bases) */
enum br_status br_shape_moments(const struct br_shape *s, double out[4], struct br_error *err);

#endif
