/* a minimal test harness: each check names what it asserts and why its tolerance is what it is */
#ifndef BR_CHECK_H
#define BR_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_passed, check_failed;

/* |actual - expected| <= tol, with the reason for tol */
#define CHECK_NEAR(actual, expected, tol, what)                                                \
    check_near_at(__FILE__, __LINE__, (actual), (expected), (tol), (what))
/* |actual - expected| <= rel * |expected| */
#define CHECK_REL(actual, expected, rel, what)                                                 \
    check_near_at(__FILE__, __LINE__, (actual), (expected), (rel) * fabs(expected), (what))
#define CHECK(cond, what) check_true_at(__FILE__, __LINE__, (cond), #cond, (what))

static inline void check_near_at(const char *file, int line, double actual, double expected, double tol,
                          const char *what)
{
    if (fabs(actual - expected) <= tol) {
        check_passed++;
        return;
    }
    check_failed++;
    printf("FAIL %s:%d: %s: got %.15g, expected %.15g (tolerance %.3g, off by %.3g)\n", file,
           line, what, actual, expected, tol, fabs(actual - expected));
}

static inline void check_true_at(const char *file, int line, int ok, const char *expr, const char *what)
{
    if (ok) {
        check_passed++;
        return;
    }
    check_failed++;
    printf("FAIL %s:%d: %s (%s)\n", file, line, what, expr);
}

#ifdef BEAMRIDER_H
#include <stdlib.h>
/* a model the test cannot do without: a failure to build it ends the test */
static inline struct br_model *test_model(const struct br_params *p)
{
    struct br_model *m = NULL;
    struct br_error err;
    if (br_model_create(p, &m, &err)) {
        printf("FAIL: model: %s\n", err.message);
        exit(1);
    }
    return m;
}

/* the acceleration run of p's model from rest at the origin to `end` (br_accelerate), rows to
 * obs; the model's a0 into *a0 */
static inline enum br_status test_fly_from_rest(const struct br_params *p,
                                                const struct br_flight_end *end, double every,
                                                const struct br_flight_observer *obs,
                                                struct br_flight_report *r, double *a0)
{
    struct br_model *m = test_model(p);
    struct br_initial ic = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    struct br_state s;
    br_state_from_initial(m, &ic, &s);
    struct br_error err = {0};
    enum br_status st = br_accelerate(m, &s, end, every, obs, r, &err);
    *a0 = br_model_acceleration(m);
    br_model_free(m);
    return st;
}
#endif

static inline int check_summary(void)
{
    printf("%d passed, %d failed\n", check_passed, check_failed);
    return check_failed != 0;
}

#endif
