/* the optics kinds' respond per element: the film (the memo's mirror, and with every share)
 * against the thin film's transfer matrices for stacks of 1 to 41 layers, in ns per call over
 * elements lit from 0 to 85 deg; then the force on laser-gaussian's 256 elements through the
 * film's kernel and through the thin film's per-element path, in ns per element.
 * usage: bench_optics [repeats] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "bench_util.h"
#include "radiation/optics.h"

enum { ELEMENTS = 4096 };

static double u[ELEMENTS][3], n[ELEMENTS][3];

static struct br_params params_of(const char *const *sets)
{
    struct br_params p;
    struct br_error err;
    br_params_case("laser-gaussian", &p, &err);
    for (int i = 0; sets[i]; i += 2)
        if (br_params_set(&p, sets[i], sets[i + 1], &err)) {
            fprintf(stderr, "bench_optics: %s\n", err.message);
            exit(1);
        }
    return p;
}

/* ns per respond, the best of `repeats` passes over the elements */
static double respond_ns(const struct br_params *p, int repeats, double *sink)
{
    struct br_optics o;
    struct br_error err;
    if (br_optics_prepare(p, &o, &err)) {
        fprintf(stderr, "bench_optics: %s\n", err.message);
        exit(1);
    }
    double best = 1e300;
    for (int r = 0; r < repeats; r++) {
        const double t0 = bench_now();
        struct br_optics_response out;
        for (int i = 0; i < ELEMENTS; i++) {
            o.kind->respond(o.data, u[i], n[i], o.wavelength, &out);
            *sink += out.force[2];
        }
        const double dt = (bench_now() - t0) / ELEMENTS * 1e9;
        if (dt < best) best = dt;
    }
    br_optics_free(&o);
    return best;
}

/* ns per element of the whole radiation force at laser-gaussian's initial state */
static double model_ns(const struct br_params *p, int repeats, double *sink)
{
    struct br_model *m;
    struct br_error err;
    if (br_model_create(p, &m, &err)) {
        fprintf(stderr, "bench_optics: %s\n", err.message);
        exit(1);
    }
    struct br_state s;
    br_state_from_initial(m, &p->initial, &s);
    double best = 1e300, f[3], t[3];
    const int calls = 200;
    for (int r = 0; r < repeats; r++) {
        const double t0 = bench_now();
        for (int k = 0; k < calls; k++) {
            br_model_radiation(m, &s, f, t);
            *sink += f[2];
        }
        const double dt = (bench_now() - t0) / calls * 1e9;
        if (dt < best) best = dt;
    }
    const double elements = p->gauss_radial * p->gauss_angular;
    br_model_free(m);
    return best / elements;
}

int main(int argc, char **argv)
{
    const int repeats = (int)bench_arg(argc, argv, 1, 20, "[repeats=20]");
    /* elements lit from 0 to 85 deg about a normal along z */
    for (int i = 0; i < ELEMENTS; i++) {
        const double psi = 85.0 * M_PI / 180.0 * i / (ELEMENTS - 1), phi = 0.7 * i;
        n[i][0] = n[i][1] = 0.0, n[i][2] = 1.0;
        u[i][0] = sin(psi) * cos(phi), u[i][1] = sin(psi) * sin(phi), u[i][2] = cos(psi);
    }
    static const char *const mirror[] = {NULL};
    static const char *const shares[] = {"reflectivity",     "0.8", "diffuse", "0.05",
                                         "transmittance",    "0.05",
                                         "emissivity_front", "0.3", NULL};
#define THIN(stack, substrate, pol)                                                            \
    {"optics", "thin-film", "wavelength", "1064nm", "film_stack", stack, "film_substrate",     \
     substrate, "film_polarisation", pol, NULL}
    static const char *const slab[] = THIN("690nm:3.5", "1", "unpolarised");
    static const char *const slab_s[] = THIN("690nm:3.5", "1", "s");
    static const char *const lossy[] = THIN("690nm:3.5+0.001i,1um:1.45", "1", "unpolarised");
    static const char *const bragg8[] = THIN("(106nm:2.5,183nm:1.45)*8", "1.45", "unpolarised");
    static const char *const bragg20[] =
        THIN("(115.65nm:2.3,183.45nm:1.45)*20,115.65nm:2.3", "1", "unpolarised");
#undef THIN
    const struct {
        const char *what;
        const char *const *sets;
    } rows[] = {
        {"film, the memo's mirror", mirror},
        {"film, every share", shares},
        {"thin-film, 1 layer, unpolarised", slab},
        {"thin-film, 1 layer, s", slab_s},
        {"thin-film, 2 lossy layers", lossy},
        {"thin-film, 16 layers on glass", bragg8},
        {"thin-film, 41 layers", bragg20},
    };
    double sink = 0.0, film_ns = 0.0;
    printf("respond per element, best of %d passes over %d elements lit from 0 to 85 deg\n",
           repeats, ELEMENTS);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct br_params p = params_of(rows[i].sets);
        const double ns = respond_ns(&p, repeats, &sink);
        if (i == 0) film_ns = ns;
        printf("  %-34s %8.1f ns  (x %.1f the mirror)\n", rows[i].what, ns, ns / film_ns);
    }
    const struct br_params film = params_of(mirror), thin = params_of(bragg8);
    const double a = model_ns(&film, repeats, &sink), b = model_ns(&thin, repeats, &sink);
    printf("laser-gaussian's force (polar Gauss %d x %d), ns per element:\n", film.gauss_radial,
           film.gauss_angular);
    printf("  %-34s %8.1f ns\n  %-34s %8.1f ns  (x %.1f)\n", "film kernel", a,
           "thin-film, 16 layers, per element", b, b / a);
    return sink == 42.0; /* (the sums kept alive) */
}
