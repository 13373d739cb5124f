/* the parameter table: every name sets what it says and reads back */
#include <string.h>

#include "beamrider.h"
#include "check.h"

int main(void)
{
    struct br_params p = br_params_default();
    struct br_error err;
    CHECK(br_params_check(&p, &err) == BR_OK, "defaults are valid");

    /* every numeric parameter reads back what was set */
    for (int i = 0; i < br_param_count(); i++) {
        const struct br_param_info *info = br_param_at(i);
        if (!strcmp(info->name, "quadrature") || !strcmp(info->name, "power") ||
            !strcmp(info->name, "integrator"))
            continue;
        struct br_params q = br_params_default();
        char text[64];
        br_params_format(&q, info->name, text, sizeof text);
        const char *value = strstr(info->name, "locked") || strstr(info->name, "stop") ? "0" : "3";
        CHECK(br_params_set(&q, info->name, value, &err) == BR_OK, info->name);
        br_params_format(&q, info->name, text, sizeof text);
        CHECK(strcmp(text, value) == 0, info->name);
        CHECK(br_param_find(info->name) == info, "find gives the same entry");
    }

    /* names that set several values */
    CHECK(br_params_set(&p, "span", "0.3", &err) == BR_OK, "span");
    CHECK_NEAR(p.half_span[0], 0.15, 0, "span sets a");
    CHECK_NEAR(p.half_span[1], 0.15, 0, "span sets b");
    br_params_set(&p, "height", "0.05", &err);
    CHECK_NEAR(p.shape[1], -0.05, 0, "height sets c1 = -h");
    br_params_set(&p, "distance", "0.45", &err);
    CHECK_NEAR(p.source[2], -0.45, 0, "distance sets the source below");
    br_params_set(&p, "power_index", "2.7", &err);
    CHECK(p.power_index[0] == 2.7 && p.power_index[1] == 2.7, "power_index sets both");
    br_params_set(&p, "spin", "1000", &err);
    CHECK(p.initial.rate_deg_s[2] == 1000 && p.linearization.rate_deg_s[2] == 1000,
          "spin sets the initial and linearization rates");
    br_params_set(&p, "quadrature", "memo", &err);
    CHECK(p.quadrature == BR_QUAD_MEMO_GRID, "quadrature memo");
    br_params_set(&p, "integrator", "rk4", &err);
    CHECK(p.integrator == BR_INTEGRATOR_RK4, "integrator rk4");
    CHECK(br_params_set(&p, "integrator", "euler", &err) == BR_ERR_INPUT, "unknown integrator");
    br_params_set(&p, "power", "500", &err);
    CHECK(!p.power_trim && p.power_w == 5e8, "power in MW");
    br_params_set(&p, "power", "trim", &err);
    CHECK(p.power_trim, "power trim");
    br_params_set(&p, "shape_c3", "0.01", &err);
    CHECK(p.shape_terms >= 4, "a higher coefficient extends the polynomial");

    /* errors name the parameter */
    CHECK(br_params_set(&p, "spam", "1", &err) == BR_ERR_INPUT, "unknown name refused");
    CHECK(strstr(err.message, "spam") != NULL, "error names the unknown parameter");
    CHECK(br_params_set(&p, "span", "wide", &err) == BR_ERR_INPUT, "not a number refused");
    CHECK(br_params_set(&p, "span", "nan", &err) == BR_ERR_INPUT, "NaN refused");
    CHECK(br_params_set(&p, "elements", "2.5", &err) == BR_ERR_INPUT, "fractional count refused");
    CHECK(br_params_set(&p, "quadrature", "simpson", &err) == BR_ERR_INPUT, "unknown choice");

    /* checks of impossible values name the memo field */
    struct br_params q = br_params_default();
    q.output_dt = 0.0125;
    CHECK(br_params_check(&q, &err) == BR_OK, "the adaptive integrator outputs at any interval");
    br_params_use_memo_numerics(&q);
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT, "RK4: output dt not a multiple of the step");
    CHECK(strcmp(err.field, "Simulation Output dt") == 0, "names the output dt field");
    q = br_params_default();
    q.ball_radius = -1e-3;
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT && !strcmp(err.field, "ball radius"),
          "negative radius names its field");
    q = br_params_default();
    q.output_dt = 0.3;
    CHECK(br_params_check(&q, &err) == BR_OK, "0.3 s is 60 steps of 5 ms");
    /* a largest step so small that the run never ends (it hung the adaptive integrator) */
    q = br_params_default();
    CHECK(br_params_set(&q, "max_step", "4.9e-324", &err) == BR_OK, "any positive number sets");
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT && !strcmp(err.field, "max_step"),
          "a subnormal largest step is refused by name");
    q.max_step = 1e-8; /* 100 s in 1e10 steps: RK4's limit on the number of steps */
    CHECK(br_params_check(&q, &err) == BR_OK, "1e10 steps of the largest step are allowed");
    q.max_step = 0.99e-8;
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT, "more than 1e10 steps are refused");
    br_params_use_memo_numerics(&q);
    CHECK(br_params_check(&q, &err) == BR_OK, "RK4 does not use max_step");

    /* the built-in cases */
    for (int i = 0; br_case_names[i]; i++) {
        CHECK(br_params_case(br_case_names[i], &q, &err) == BR_OK, br_case_names[i]);
        CHECK(br_params_check(&q, &err) == BR_OK, "built-in case is valid");
        CHECK(br_case_description(br_case_names[i]) != NULL, "has a description");
    }
    CHECK(br_params_case("nope", &q, &err) == BR_ERR_INPUT, "unknown case refused");
    return check_summary();
}
