/* the relativistic force per element: laser-gaussian's sail moving across the beam and turning
 * (relativity=1), through the collimated beams' relativistic kernel and through the staged
 * force's per-element path (relativity.c's transforms, element by element), beside the force
 * at rest through the film's kernel, in ns per element in the same run; and the relativistic
 * kernel against its operation-count bound (bench/README.md, the kernels' bound). Then a
 * 20-minute acceleration of laser-gaussian at 100 GW from rest (about 0.25c), its wall time.
 * usage: bench_relativity [repeats] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "beamrider.h"
#include "bench_peak.h"
#include "bench_util.h"
#include "model.h"
#include "radiation/beam.h"
#include "radiation/forces.h"

/* per element of the relativistic kernel (kernel_collimated.h, a Gaussian profile, the film's
 * every share): the geometry 14, the profile 1 + fm_exp 27, the element's velocity 6, beta^2
 * and beta.e 6, s, h, D, kb 6, k' 6, cos psi' 3, D^2 I 2, the lit test and amplitude 6, the
 * film's law 3, f 6, back to the frame 10, the sums 12 */
enum { OPS = 14 + 28 + 6 + 6 + 6 + 6 + 3 + 2 + 6 + 3 + 6 + 10 + 12, DIVS = 3, ROOTS = 1 };

static struct br_model *model(int relativity, const char *reflectivity)
{
    struct br_params p;
    struct br_error err;
    br_params_case("laser-gaussian", &p, &err);
    br_params_set(&p, "power", "100GW", &err);
    br_params_set(&p, "frame", "free", &err);
    br_params_set(&p, "reflectivity", reflectivity, &err);
    br_params_set(&p, "emissivity_front", "0.3", &err);
    p.relativity = relativity;
    struct br_model *m;
    if (br_model_create(&p, &m, &err)) {
        fprintf(stderr, "bench_relativity: %s\n", err.message);
        exit(1);
    }
    return m;
}

/* a state moving across the beam at 3 km/s and turning at 2 rad/s */
static void moving(const struct br_model *m, struct br_state *s)
{
    br_state_from_initial(m, NULL, s);
    s->x[BR_X_VEL + 0] = 3e3;
    s->x[BR_X_RATE + 1] = 2.0;
}

/* ns per element, the best of `repeats` batches; per_element: the staged force's path */
static double force_ns(const struct br_model *m, int per_element, int repeats, double *sink)
{
    struct br_state s;
    moving(m, &s);
    struct br_beam_view v = br_beam_view(m, s.t, s.x, m->power);
    double best = 1e300, f[3], t[3];
    const int calls = 400;
    for (int r = 0; r < repeats; r++) {
        const double t0 = bench_now();
        for (int k = 0; k < calls; k++) {
            if (per_element) br_radiation_elements(&m->el, &v, f, t);
            else br_radiation_force(m, &v, f, t);
            *sink += f[0];
        }
        const double dt = (bench_now() - t0) / calls * 1e9;
        if (dt < best) best = dt;
    }
    return best / m->el.n;
}

int main(int argc, char **argv)
{
    const int repeats = (int)bench_arg(argc, argv, 1, 20, "[repeats=20]");
    double sink = 0.0;
    struct br_model *rest = model(0, "0.8"), *moved = model(1, "0.8");
    const double at_rest = force_ns(rest, 0, repeats, &sink);
    const double kernel = force_ns(moved, 0, repeats, &sink);
    const double elements = force_ns(moved, 1, repeats, &sink);
    const struct bench_peak pk = bench_peak_measure();
    const double bound =
        fmax(OPS / pk.fma_per_ns, DIVS / pk.div_per_ns + ROOTS / pk.sqrt_per_ns);
    printf("laser-gaussian's force (%d elements, reflectivity 0.8, emission), ns per element:\n",
           moved->el.n);
    printf("  %-44s %7.2f ns\n", "at rest, the film's kernel", at_rest);
    printf("  %-44s %7.2f ns  (x %.2f at rest; bound %.2f ns: x %.2f)\n",
           "moving, the relativistic kernel", kernel, kernel / at_rest, bound, kernel / bound);
    printf("  %-44s %7.2f ns  (x %.2f the kernel)\n", "moving, the per-element path", elements,
           elements / kernel);
    printf("  (bound: %d operations at %.1f FMA/ns, %d divisions at %.2f/ns, %d root at %.2f/ns)\n",
           OPS, pk.fma_per_ns, DIVS, pk.div_per_ns, ROOTS, pk.sqrt_per_ns);
    br_model_free(rest);
    br_model_free(moved);

    /* the acceleration run: 20 minutes of lab time from rest with the lateral motion resolved */
    struct br_model *m = model(1, "1");
    struct br_state s;
    br_state_from_initial(m, NULL, &s);
    const struct br_flight_end end = {0, 0, 1200.0};
    struct br_flight_report r;
    struct br_error err;
    const double t0 = bench_now();
    if (br_accelerate(m, &s, &end, 1.0, NULL, &r, &err)) {
        fprintf(stderr, "bench_relativity: %s\n", err.message);
        return 1;
    }
    const double wall = bench_now() - t0;
    printf("acceleration of laser-gaussian at 100 GW from rest for %g s (lab): beta %.4f, "
           "%ld steps, %.1f s wall (%.1f us per step)\n",
           r.last.time, r.last.beta, r.steps, wall, wall / r.steps * 1e6);
    br_model_free(m);
    return sink == 42.0;
}
