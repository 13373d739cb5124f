/* the beam from a point source (project docs, beam) */
#include <math.h>

#include "model.h"

/* rho(r) = P [cos^2 phi cos^n_x theta + sin^2 phi cos^n_y theta] / (4 pi |s|^2), s = r - r_s */
double br_beam_density(double power, const double n[2], vec3 s)
{
    double s2 = v3_dot(s, s);
    if (!(s.z > 0.0) || s2 == 0.0) return 0.0;
    double c = s.z / sqrt(s2);
    double perp = s.x * s.x + s.y * s.y;
    double cos2phi = perp > 0.0 ? s.x * s.x / perp : 1.0;
    double bracket = cos2phi * pow(c, n[0]) + (1.0 - cos2phi) * pow(c, n[1]);
    return power * bracket / (4.0 * M_PI * s2);
}

double br_model_flux(const struct br_model *m, const double r[3])
{
    return br_beam_density(m->power, m->p.power_index, v3_sub(v3_load(r), m->source));
}

struct br_beam_view br_beam_view(const struct br_model *m, const double *x, double scale)
{
    mat3 R = q_to_m3(q_normalize(q_load(x + BR_X_QUAT)));
    struct br_beam_view b;
    b.d = m3_tmul_v(R, v3_sub(v3_load(x + BR_X_POS), m->source));
    b.axis = v3(R.m[2][0], R.m[2][1], R.m[2][2]);
    b.xref = v3(R.m[0][0], R.m[0][1], R.m[0][2]);
    b.half_n[0] = 0.5 * m->p.power_index[0];
    b.half_n[1] = 0.5 * m->p.power_index[1];
    b.specular = 2.0 * m->p.reflectivity;
    b.absorbed = 1.0 - m->p.reflectivity;
    b.scale = scale;
    return b;
}

double br_hop_estimate(double w, double D, double n, double g)
{
    double wh2 = (w / (2.0 * D)) * (w / (2.0 * D));
    double num = (g / D) * (n + 2.0) * wh2 * pow(1.0 + wh2, -0.5 * n - 1.0);
    double den = wh2 + 1.0 - pow(1.0 + wh2, -0.5 * n);
    return sqrt(num / den);
}
