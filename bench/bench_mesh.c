/* a mesh reflector: the memo's Figure-18 vehicle with its cone as a mesh of 2000 triangles
 * (64 sectors x 16 rings, 1984 triangles), the 100-s run in process (default numerics: the
 * adaptive 8(7) pair), with bounces = 1 and 2, against the same run with the smooth cone; and
 * the ray queries alone: rays per second through the Embree scene (each element's reflected
 * ray and its shadow ray toward the source, past the clear cones), single rays on one thread.
 * usage: bench_mesh [repeats=3] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "model.h"
#include "radiation/beam.h"
#include "bench_util.h"

/* the cone apex up, rim radius a at z = -h, as OBJ */
static void write_cone(const char *path, double a, double h, int sectors, int rings)
{
    FILE *fp = fopen(path, "w");
    fprintf(fp, "v 0 0 0\n");
    for (int i = 1; i <= rings; i++)
        for (int j = 0; j < sectors; j++) {
            double u = (double)i / rings, t = 2 * M_PI * j / sectors;
            fprintf(fp, "v %.17g %.17g %.17g\n", a * u * cos(t), a * u * sin(t), -h * u);
        }
#define IDX(i, j) (2 + ((i) - 1) * sectors + ((j) % sectors))
    for (int j = 0; j < sectors; j++) fprintf(fp, "f 1 %d %d\n", IDX(1, j), IDX(1, j + 1));
    for (int i = 1; i < rings; i++)
        for (int j = 0; j < sectors; j++) {
            fprintf(fp, "f %d %d %d\n", IDX(i, j), IDX(i + 1, j), IDX(i + 1, j + 1));
            fprintf(fp, "f %d %d %d\n", IDX(i, j), IDX(i + 1, j + 1), IDX(i, j + 1));
        }
#undef IDX
    fclose(fp);
}

/* best wall time of `reps` 100-s runs (model built inside) and the steps taken */
static double run(const struct br_params *p, int reps, long *steps)
{
    double best = INFINITY;
    struct br_error err;
    for (int r = 0; r < reps; r++) {
        double t0 = bench_now();
        struct br_model *m;
        if (br_model_create(p, &m, &err)) {
            fprintf(stderr, "%s\n", err.message);
            exit(1);
        }
        struct br_state s;
        br_state_from_initial(m, &p->initial, &s);
        struct br_sim_report rep;
        br_simulate(m, &s, NULL, &rep, &err);
        *steps = rep.steps;
        br_model_free(m);
        best = fmin(best, bench_now() - t0);
    }
    return best;
}

int main(int argc, char **argv)
{
    int reps = (int)bench_arg(argc, argv, 1, 3, "[repeats=3]");
    if (reps < 1 || reps > 100) reps = 3;
    char dir[] = "/tmp/bench_mesh_XXXXXX";
    if (!mkdtemp(dir)) return 1;
    char path[64];
    snprintf(path, sizeof path, "%s/cone.obj", dir);
    struct br_params smooth;
    br_params_case("fig18", &smooth, NULL);
    write_cone(path, smooth.half_span[0], -smooth.shape[1], 64, 16);
    struct br_params mesh = smooth;
    br_params_set(&mesh, "shape", "mesh", NULL);
    br_params_set(&mesh, "mesh_file", path, NULL);

    printf("%-34s %10s %8s\n", "100-s Figure-18 run", "best (s)", "steps");
    for (int bounces = 1; bounces <= 2; bounces++) {
        long st;
        smooth.bounces = mesh.bounces = bounces;
        double ts = run(&smooth, reps, &st);
        printf("smooth cone (256 elements), bounces %d %-3s %10.3f %8ld\n", bounces, "", ts, st);
        double tm = run(&mesh, reps, &st);
        printf("mesh, 1984 triangles, bounces %d %-8s %10.3f %8ld\n", bounces, "", tm, st);
    }

    /* rays alone: every element's reflected ray and its shadow ray, at the null state */
    struct br_model *m;
    struct br_error err;
    if (br_model_create(&mesh, &m, &err)) return 1;
    struct br_state s;
    br_state_from_initial(m, NULL, &s);
    struct br_beam_view v = br_beam_view(m, s.t, s.x, m->power);
    const int n = m->el.n, rounds = 200;
    long rays = 0, hits = 0;
    double t0 = bench_now();
    /* the shape's own query, past the clear cones: every ray goes through Embree */
    const vec3 off = m->surface_offset;
    for (int k = 0; k < rounds; k++)
        for (int i = 0; i < n; i++) {
            vec3 p = v3_add(v3(m->el.px[i], m->el.py[i], m->el.pz[i]), off), u, q, nq;
            vec3 nv = v3(m->el.nx[i], m->el.ny[i], m->el.nz[i]);
            br_beam_incident(&v, v3_sub(p, off), &u);
            hits += m->shape.type->hit(&m->shape, p, v3_scale(u, -1.0), INFINITY, i, &q, &nq) >= 0;
            hits += m->shape.type->hit(&m->shape, p, v3_sub(u, v3_scale(nv, 2 * v3_dot(u, nv))),
                                       INFINITY, i, &q, &nq) >= 0;
            rays += 2;
        }
    double dt = bench_now() - t0;
    printf("\nray queries (single rays, one thread, %d triangles): %.3g rays/s (%ld rays, %ld "
           "hits, %.3g s)\n",
           n, rays / dt, rays, hits, dt);
    /* the reference: Embree's authors report 60 to 100 million rays a second for production
     * scenes (1e5 to 1e7 triangles) on a 60-core Xeon Phi; none for a scene this small */
    printf("Embree's reported rate: 1 to 2 million rays a second a core (60 to 100 million on "
           "60 cores, scenes of 1e5 to 1e7 triangles): %.1f to %.1f times that here\n",
           rays / dt / 2e6, rays / dt / 1e6);
    br_model_free(m);
    remove(path);
    rmdir(dir);
    return 0;
}
