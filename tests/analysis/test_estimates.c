/* the memo's estimates for a case: the hopping frequency and the cone's single-bounce margin */
#include <string.h>

#include "beamrider.h"
#include "check.h"

int main(void)
{
    struct br_params p;
    struct br_error err;
    double w, h, limit;
    br_params_case("fig18", &p, NULL);
    /* P* at n = 2.3: 22 cm span, 40 cm from the source, the memo's g = 9.807 */
    CHECK(br_params_hop_estimate(&p, &w, &err) == BR_OK, "the memo's beam on its axis");
    CHECK_NEAR(w, br_hop_estimate(0.22, 0.4, 2.3, 9.807), 0.0, "the memo's formula, exactly");
    struct br_params q = p;
    q.power_index[1] = 2.2;
    CHECK(br_params_hop_estimate(&q, &w, &err) == BR_ERR_UNSUPPORTED && isnan(w) &&
              strstr(err.message, "circular"),
          "an elliptical beam has no estimate, and says why");
    q = p;
    q.beam_offset[0] = 0.01;
    CHECK(br_params_hop_estimate(&q, &w, &err) == BR_ERR_UNSUPPORTED, "nor a beam off the axis");
    br_params_case("laser-gaussian", &q, NULL);
    CHECK(br_params_hop_estimate(&q, &w, &err) == BR_ERR_UNSUPPORTED &&
              strstr(err.message, "gaussian"),
          "nor a collimated Gaussian beam");

    /* the cone: 6 cm against tan 30 deg x 11 cm = 6.35 cm; 7 cm violates it */
    CHECK(br_params_cone_single_bounce(&p, &h, &limit) == 1, "P*'s cone holds");
    CHECK_NEAR(h, 0.06, 1e-15, "its height");
    CHECK_NEAR(limit, 0.11 / sqrt(3.0), 1e-15, "tan 30 deg b");
    CHECK(br_params_set(&p, "height", "0.07", &err) == BR_OK &&
              br_params_cone_single_bounce(&p, &h, &limit) == 0,
          "a 7 cm cone violates it");
    CHECK(br_params_set(&p, "shape_c2", "-1", &err) == BR_OK &&
              br_params_cone_single_bounce(&p, &h, &limit) == -1 && isnan(h),
          "a curved shape is no cone");
    return check_summary();
}
