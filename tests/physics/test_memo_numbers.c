/* the memo's numbers for the rigid vehicle (memo grid, N = 25 per half-span) */
#include <string.h>

#include "beamrider.h"
#include "check.h"

static struct br_model *build(const char *name)
{
    struct br_params p;
    struct br_error err;
    br_params_case(name, &p, &err);
    br_params_use_memo_numerics(&p); /* the memo's numbers come from the memo's grid */
    struct br_model *m = NULL;
    if (br_model_create(&p, &m, &err)) printf("model %s: %s\n", name, err.message);
    return m;
}

int main(void)
{
    struct br_model *m = build("fig18");
    struct br_mass_props v, r;
    br_model_mass_props(m, BR_BODY_VEHICLE, &v);
    br_model_mass_props(m, BR_BODY_REFLECTOR, &r);

    /* the memo prints 663 MW (3 digits); an exact implementation of the model gives 662.6 */
    CHECK_NEAR(br_model_power(m) * 1e-6, 663.0, 0.5, "levitation power vs the memo's 663 MW");
    CHECK_NEAR(br_model_power(m) * 1e-6, 662.6, 0.05, "levitation power to its 4 printed digits");
    /* masses: the memo prints 7.07 g and 0.22 g; the model's thin-wall tube gives 7.068, 0.216 */
    CHECK_NEAR(v.mass * 1e3, 7.068, 0.0005, "total mass (g), 4 printed digits");
    CHECK_NEAR(r.mass * 1e3, 0.216, 0.0005, "reflector mass (g), 3 printed digits");
    CHECK_NEAR(v.mass * 1e3, 7.07, 0.005, "total mass vs the memo's 7.07 g");
    /* memo grid area 432.4 cm^2 (the exact cone has 433.00; the grid is first order at the rim) */
    CHECK_NEAR(br_model_area(m) * 1e4, 432.4, 0.05, "memo-grid reflector area (cm^2)");
    CHECK_NEAR(br_model_element_count(m), 1961, 0, "memo grid node count for N = 25");
    /* vehicle CM at the null state: z = -0.298 m, on the axis */
    CHECK_NEAR(v.cm[2], -0.298, 0.0005, "vehicle CM z (m), 3 printed digits");
    CHECK_NEAR(hypot(v.cm[0], v.cm[1]), 0.0, 1e-15, "vehicle CM on the axis");
    br_model_free(m);

    /* hopping estimate of the memo for P*: w = 0.22, D = 0.4, n = 2.5 gives 6.597 rad/s */
    CHECK_NEAR(br_hop_estimate(0.22, 0.4, 2.5, 9.807), 6.597, 0.0005,
               "hopping estimate (rad/s), 4 printed digits");
    CHECK_NEAR(br_hop_estimate(0.22, 0.4, 2.5, 9.807), 6.6, 0.05, "vs the memo's 6.6 rad/s");
    return check_summary();
}
