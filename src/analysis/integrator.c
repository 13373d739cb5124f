/* integrators as type objects; the memo's classical fourth-order Runge-Kutta */
#include <math.h>
#include <stdlib.h>

#include "physics/model.h"

struct br_integrator {
    const struct br_integrator_type *type;
    int n;
    double *work;
};

static size_t rk4_work_size(int n) { return 5 * (size_t)n; }

static enum br_status rk4_step(const struct br_model *m, double *work, struct br_state *s,
                               double h)
{
    const int n = s->n;
    double *k1 = work, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n, *y = k4 + n;
    double *x = s->x, t = s->t;
    enum br_status st;
    if ((st = br_model_derivative(m, t, x, k1))) return st;
    for (int i = 0; i < n; i++) y[i] = x[i] + 0.5 * h * k1[i];
    if ((st = br_model_derivative(m, t + 0.5 * h, y, k2))) return st;
    for (int i = 0; i < n; i++) y[i] = x[i] + 0.5 * h * k2[i];
    if ((st = br_model_derivative(m, t + 0.5 * h, y, k3))) return st;
    for (int i = 0; i < n; i++) y[i] = x[i] + h * k3[i];
    if ((st = br_model_derivative(m, t + h, y, k4))) return st;
    for (int i = 0; i < n; i++) x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    s->t = t + h;
    return BR_OK;
}

const struct br_integrator_type br_rk4 = {"rk4", 4, rk4_work_size, rk4_step};

struct br_integrator *br_integrator_create(const struct br_integrator_type *type, int n)
{
    struct br_integrator *it = malloc(sizeof *it);
    if (!it) return NULL;
    it->type = type;
    it->n = n;
    it->work = malloc(type->work_size(n) * sizeof(double));
    if (!it->work) {
        free(it);
        return NULL;
    }
    return it;
}

void br_integrator_free(struct br_integrator *it)
{
    if (!it) return;
    free(it->work);
    free(it);
}

enum br_status br_integrator_step(struct br_integrator *it, const struct br_model *m,
                                  struct br_state *s, double h)
{
    enum br_status st = it->type->step(m, it->work, s, h);
    if (st) return st;
    double *q = s->x + BR_X_QUAT;
    double norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; i++) q[i] /= norm;
    for (int i = 0; i < s->n; i++)
        if (!isfinite(s->x[i])) return BR_DIVERGED;
    return BR_OK;
}
