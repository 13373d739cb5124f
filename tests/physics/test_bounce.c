/* the single-bounce check against the planar cone condition h < tan 30 deg * b */
#include <stdlib.h>

#include "beamrider.h"
#include "check.h"

static int violations(double h, double distance, enum br_quadrature q)
{
    struct br_params p = br_params_default();
    p.shape[1] = -h;
    p.source[2] = -distance;
    p.quadrature = q;
    struct br_model *m;
    struct br_error err;
    if (br_model_create(&p, &m, &err)) {
        printf("model: %s\n", err.message);
        exit(1);
    }
    struct br_state s;
    br_state_from_initial(m, NULL, &s);
    int first, n = br_model_bounce_check(m, &s, &first);
    br_model_free(m);
    return n;
}

int main(void)
{
    /* with a distant source (rays nearly parallel to the axis) the planar condition is exact:
     * rays reflected by a cone of height h and radius b stay clear iff h < 0.577 b.
     * b = 0.11 m gives 0.0635 m; test 10 % either side */
    CHECK(violations(0.057, 40.0, BR_QUAD_MEMO_GRID) == 0, "h = 0.9 x 0.577 b: single bounce");
    CHECK(violations(0.070, 40.0, BR_QUAD_MEMO_GRID) > 0, "h = 1.1 x 0.577 b: rays hit again");
    CHECK(violations(0.057, 40.0, BR_QUAD_POLAR_GAUSS) == 0, "same with polar Gauss elements");
    CHECK(violations(0.070, 40.0, BR_QUAD_POLAR_GAUSS) > 0, "same with polar Gauss elements");
    /* the P* cone in its own beam: rays diverge from the source, which helps */
    CHECK(violations(0.06, 0.4, BR_QUAD_MEMO_GRID) == 0, "P* keeps single bounces");
    /* a steep cone fails whatever the source */
    CHECK(violations(0.11, 0.4, BR_QUAD_MEMO_GRID) > 100, "a 45-degree cone reflects into itself");
    return check_summary();
}
