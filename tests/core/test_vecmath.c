/* quaternion conventions: scalar last, R(q) maps frame A to I, 3-2-1 Euler angles */
#include "check.h"
#include "core/vecmath.h"

int main(void)
{
    const double deg = M_PI / 180;
    /* a rotation of 90 deg about z takes x_A to +Y_I */
    mat3 R = q_to_m3(q_axis_angle(v3(0, 0, 1), 90 * deg));
    vec3 x = m3_mul_v(R, v3(1, 0, 0));
    CHECK_NEAR(x.x, 0, 1e-15, "Rz(90) x -> Y (cos of a rounded pi/2)");
    CHECK_NEAR(x.y, 1, 1e-16, "Rz(90) x -> Y");
    /* 3-2-1: R = Rz(psi) Ry(theta) Rx(phi), checked against the product of matrices */
    double phi = 10 * deg, theta = -20 * deg, psi = 35 * deg;
    mat3 Rx = q_to_m3(q_axis_angle(v3(1, 0, 0), phi));
    mat3 Ry = q_to_m3(q_axis_angle(v3(0, 1, 0), theta));
    mat3 Rz = q_to_m3(q_axis_angle(v3(0, 0, 1), psi));
    mat3 prod = m3_mul(Rz, m3_mul(Ry, Rx)), Re = q_to_m3(q_from_euler321(phi, theta, psi));
    double worst = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) worst = fmax(worst, fabs(prod.m[i][j] - Re.m[i][j]));
    CHECK_NEAR(worst, 0, 1e-15, "Euler 3-2-1 quaternion matches Rz Ry Rx");
    CHECK_NEAR(Rx.m[2][1], sin(phi), 1e-16, "Rx has +sin(phi) at (3,2): an active rotation");
    /* Hamilton product composes rotations: R(a b) = R(a) R(b) */
    quat a = q_from_euler321(0.3, 0.2, -0.7), b = q_from_euler321(-0.1, 0.5, 0.4);
    mat3 Rab = q_to_m3(q_mul(a, b)), RaRb = m3_mul(q_to_m3(a), q_to_m3(b));
    worst = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) worst = fmax(worst, fabs(Rab.m[i][j] - RaRb.m[i][j]));
    CHECK_NEAR(worst, 0, 1e-15, "R(a (x) b) = R(a) R(b)");
    /* inverse of an inertia-like matrix */
    mat3 J = {{{3, 0.1, -0.2}, {0.1, 2, 0.05}, {-0.2, 0.05, 1}}};
    mat3 I = m3_mul(J, m3_inverse(J));
    CHECK_NEAR(I.m[0][0] + I.m[1][1] + I.m[2][2], 3, 1e-14, "J J^-1 = 1");
    CHECK_NEAR(fabs(I.m[0][1]) + fabs(I.m[1][2]) + fabs(I.m[0][2]), 0, 1e-15, "J J^-1 = 1");
    return check_summary();
}
