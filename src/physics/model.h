/* the constant model: what br_model_create builds and the physics reads */
#ifndef BR_MODEL_H
#define BR_MODEL_H

#include "beamrider.h"
#include "core/vecmath.h"

/* Reflector elements as structure of arrays, aligned for the force kernel. Positions p and
 * normals n are in frame A (origin at the reflector CM); m = p x n; w = true area dA_e. */
struct br_elements {
    int n;
    double *px, *py, *pz;
    double *nx, *ny, *nz;
    double *mx, *my, *mz;
    double *w;
    void *block; /* the one allocation behind the arrays */
};

/* Where the beam is, seen from the reflector body frame, for one state. */
struct br_beam_view {
    vec3 d;          /* R^T (r_O - r_s): source-to-origin vector in frame A */
    vec3 axis;       /* beam axis +Z_I in frame A */
    vec3 xref;       /* +X_I in frame A (clock-angle reference) */
    double half_n[2];  /* n_x / 2, n_y / 2 */
    double specular;   /* 2 * reflectivity */
    double absorbed;   /* 1 - reflectivity */
    double scale;      /* P / (4 pi c), N m^2 per W/m^2 */
};

struct br_model {
    struct br_params p;
    struct br_elements el;
    double area;                 /* true area, m^2 */
    vec3 surface_offset;         /* reflector CM in the shape's own coordinates */
    double surface_zmin;         /* lowest surface point, frame A */

    struct br_mass_props body[BR_BODY_COUNT];
    double mass;                 /* vehicle */
    vec3 cm;                     /* vehicle CM in frame A */
    mat3 inertia, inertia_inv;   /* vehicle, about its CM */

    vec3 source, gravity;
    double power;                /* W */
    double force_scale;          /* P / (4 pi c) */
    int nstate;
};

/* element sets (shape.c) */
enum br_status br_elements_build(const struct br_params *p, struct br_elements *el,
                                 struct br_error *err);
void br_elements_free(struct br_elements *el);
/* move the origin of the element positions to `origin` and fill m = p x n */
void br_elements_recentre(struct br_elements *el, vec3 origin);
/* surface height and slope df/du of the shape polynomial */
void br_shape_eval(const struct br_params *p, double u, double *f, double *df);
/* normalised radius u of a point in the shape's own coordinates */
double br_shape_u(const struct br_params *p, double x, double y);

/* radiation force and torque on the elements, frame A, torque about the origin of A
 * (radiation.c; also built without vectorisation for the agreement test) */
void br_radiation_kernel(const struct br_elements *el, const struct br_beam_view *b,
                         double f[3], double t[3]);
/* the beam seen from frame A at state x, with power scale P / (4 pi c) */
struct br_beam_view br_beam_view(const struct br_model *m, const double *x, double scale);

/* the bodies and the vehicle's mass, CM and inertia from the elements and params (mass.c) */
void br_model_mass_build(struct br_model *m);

/* beam flux bracket and density (beam.c) */
double br_beam_density(double power, const double n[2], vec3 s);

#endif
