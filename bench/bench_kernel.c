/* ns per element evaluation of the radiation force kernel, vectorised and plain scalar.
 * usage: bench_kernel [elements_per_half_span=25] [calls=20000] */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "physics/model.h"

void br_radiation_kernel_scalar(const struct br_elements *el, const struct br_beam_view *b,
                                double f[3], double t[3]);

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef void kernel_fn(const struct br_elements *, const struct br_beam_view *, double *,
                       double *);

/* best of five timings of `calls` calls, ns per element */
static double time_kernel(kernel_fn *fn, const struct br_model *m, int calls, double *sink)
{
    struct br_state s;
    br_state_from_initial(m, &m->p.initial, &s);
    struct br_beam_view b = br_beam_view(m, s.x, m->force_scale);
    double best = 1e30;
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now();
        for (int c = 0; c < calls; c++) {
            double f[3], t[3];
            b.d.x += 1e-12; /* keep the calls from being folded */
            fn(&m->el, &b, f, t);
            *sink += f[2] + t[0];
        }
        double dt = now() - t0;
        if (dt < best) best = dt;
    }
    return best * 1e9 / ((double)calls * m->el.n);
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 25, calls = argc > 2 ? atoi(argv[2]) : 20000;
    struct br_params p;
    br_params_case("fig18", &p, NULL);
    br_params_use_memo_numerics(&p);
    p.elements[0] = p.elements[1] = n;
    struct br_model *m;
    struct br_error err;
    if (br_model_create(&p, &m, &err)) {
        fprintf(stderr, "bench_kernel: %s\n", err.message);
        return 1;
    }
    double sink = 0;
    double vec = time_kernel(br_radiation_kernel, m, calls, &sink);
    double sca = time_kernel(br_radiation_kernel_scalar, m, calls, &sink);
    p.power_index[1] = 2.2;
    struct br_model *m2;
    br_model_create(&p, &m2, &err);
    double split = time_kernel(br_radiation_kernel, m2, calls, &sink);
    printf("kernel, %d elements: vectorised %.3f ns/element, scalar %.3f ns/element (%.2fx), "
           "n_x != n_y vectorised %.3f ns/element  [%g]\n",
           m->el.n, vec, sca, sca / vec, split, sink > 0 ? 0.0 : 1.0);
    br_model_free(m);
    br_model_free(m2);
    return 0;
}
