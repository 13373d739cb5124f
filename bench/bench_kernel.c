/* ns per element evaluation of the radiation force kernel, vectorised and plain scalar.
 * usage: bench_kernel [elements_per_half_span=25] [calls=20000] */
#include <stdio.h>
#include <stdlib.h>

#include "bench_peak.h"
#include "bench_util.h"
#include "geometry/elements.h"
#include "model.h"
#include "radiation/beam.h"

void br_radiation_kernel_scalar(const struct br_elements *el, const struct br_beam_view *b,
                                double f[3], double t[3]);

typedef void kernel_fn(const struct br_elements *, const struct br_beam_view *, double *,
                       double *);

/* best of five timings of `calls` calls, ns per element */
static double time_kernel(kernel_fn *fn, const struct br_model *m, int calls, double *sink)
{
    struct br_state s;
    br_state_from_initial(m, &m->p.initial, &s);
    struct br_beam_view b = br_beam_view(m, s.t, s.x, m->power);
    double best = 1e30;
    for (int rep = 0; rep < 5; rep++) {
        double t0 = bench_now();
        for (int c = 0; c < calls; c++) {
            double f[3], t[3];
            b.d.x += 1e-12; /* keep the calls from being folded */
            fn(&m->el, &b, f, t);
            *sink += f[2] + t[0];
        }
        double dt = bench_now() - t0;
        if (dt < best) best = dt;
    }
    return best * 1e9 / ((double)calls * m->el.n);
}

int main(int argc, char **argv)
{
    const char *usage = "[elements_per_half_span=25] [calls=20000]";
    int n = (int)bench_arg(argc, argv, 1, 25, usage), calls = (int)bench_arg(argc, argv, 2, 20000, usage);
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
    double ghz = bench_clock_ghz();
    /* the bound (bench/README.md): 80 operations per element at the measured FMA rate */
    double bound = 80.0 / bench_peak_measure().fma_per_ns;
    printf("kernel, %5d elements: vectorised %.3f ns/element (%.1f cycles at %.2f GHz; bound "
           "%.2f ns, %.2fx it), scalar %.3f ns (%.1fx slower), n_x != n_y %.3f ns%s\n",
           m->el.n, vec, vec * ghz, ghz, bound, vec / bound, sca, sca / vec, split,
           sink > 0 ? "" : " ");
    br_model_free(m);
    br_model_free(m2);
    return 0;
}
