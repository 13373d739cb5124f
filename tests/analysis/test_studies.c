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

int main(void)
{
    mirror();
    return check_summary();
}
