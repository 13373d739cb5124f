/* analytic shapes shadow themselves (project docs, shadowing): a deep spherical cap tilted in a
 * uniform beam takes in exactly the light that enters its rim, its force agrees with the same
 * cap as a mesh (whose facets shadow each other by ray casts), and a surface that no light can
 * reach behind another part of it (the memo's cone in its beam) is not searched at all */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "beamrider.h"
#include "check.h"
#include "model.h"
#include "radiation/beam.h"
#include "radiation/forces.h"
#include "radiation/striking.h"

static const double R = 0.115, a = 0.11, P = 1e6, R_beam = 100.0;

/* the deep cap (0.11 m rim on a 0.115 m sphere: 73 deg at the rim) in a uniform beam, specular */
static struct br_params cap(int nr, int nt)
{
    struct br_params p = br_params_default();
    br_params_set(&p, "shape", "sphere", NULL);
    p.curvature_radius = R;
    p.half_span[0] = p.half_span[1] = a;
    p.gauss_radial = nr;
    p.gauss_angular = nt;
    snprintf(p.beam, sizeof p.beam, "tophat");
    p.beam_radius = R_beam;
    p.power_trim = 0;
    p.power_w = P;
    return p;
}

/* force, torque (frame A) and the power book at a pitch about y */
static void forces(const struct br_params *p, double pitch_deg, double f[3], double t[3],
                   struct br_power_book *book)
{
    struct br_model *m = test_model(p);
    struct br_initial ic = {{0, 0, 0}, {0, 0, 0}, {0, pitch_deg, 0}, {0, 0, 0}};
    struct br_state s;
    br_state_from_initial(m, &ic, &s);
    struct br_beam_view v = br_beam_view(m, 0.0, s.x, m->power);
    br_radiation_force(m, &v, f, t);
    if (book) br_radiation_power_book(m, &v, book);
    br_model_free(m);
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* the cap as a triangle mesh: `rings` rings of `segments` vertices on the sphere, the apex up */
static void write_cap_mesh(const char *path, int rings, int segments)
{
    FILE *fp = fopen(path, "w");
    const double zc = -R; /* the apex at z = 0, concave side down as the sphere kind's */
    fprintf(fp, "v 0 0 0\n");
    for (int i = 1; i <= rings; i++) {
        double r = a * i / rings, z = zc + sqrt(R * R - r * r);
        for (int j = 0; j < segments; j++) {
            double phi = 2 * M_PI * j / segments;
            fprintf(fp, "v %.17g %.17g %.17g\n", r * cos(phi), r * sin(phi), z);
        }
    }
    for (int j = 0; j < segments; j++)
        fprintf(fp, "f 1 %d %d\n", 2 + j, 2 + (j + 1) % segments);
    for (int i = 1; i < rings; i++)
        for (int j = 0; j < segments; j++) {
            int a0 = 2 + (i - 1) * segments + j, a1 = 2 + (i - 1) * segments + (j + 1) % segments;
            int b0 = a0 + segments, b1 = a1 + segments;
            fprintf(fp, "f %d %d %d\nf %d %d %d\n", a0, b0, b1, a0, b1, a1);
        }
    fclose(fp);
}

int main(void)
{
    const double I = P / (M_PI * R_beam * R_beam), deg = M_PI / 180;

    /* 1. the light taken in. Tilted 40 deg, every ray that enters the rim's disc meets the
     * inside of the cap once before anything else (the cap closes above it), and no other ray
     * can: the first hits take in I pi a^2 cos 40 deg exactly. The elements alone count the
     * shadowed inside twice. The region's edges are found to 1e-12 in u and integrated by
     * Gauss-Legendre; what is left is the elements' own sum across the terminator (where the
     * light grazes the far wall, a kink in I cos psi): second order in the node spacing, 3e-4 at
     * 8 x 32 and 1e-5 at 64 x 256 by that estimate */
    const double aperture = I * M_PI * a * a * cos(40 * deg);
    double f[3], t[3], fc[3], tc[3];
    struct br_power_book book;
    struct br_params p = cap(8, 32);
    forces(&p, 40, fc, tc, &book);
    printf("deep cap at 40 deg, 8 x 32: light taken in / I pi a^2 cos 40 = %.8f\n",
           book.incident / aperture);
    CHECK_REL(book.incident, aperture, 3e-4, "8 x 32: the light entering the rim, and no more");
    p = cap(64, 256);
    forces(&p, 40, f, t, &book);
    printf("deep cap at 40 deg, 64 x 256: light taken in / I pi a^2 cos 40 = %.8f\n",
           book.incident / aperture);
    CHECK_REL(book.incident, aperture, 1e-5, "64 x 256: the same, closer");
    /* the book closes: in = absorbed + transmitted + diffuse + escaped + remainder */
    double out = book.absorbed + book.transmitted + book.diffuse + book.escaped + book.remainder;
    CHECK_REL(out, book.incident, 1e-12, "the power book closes with the shadows taken out");

    /* 2. the default rule against the fine one: force and torque agree to the same order */
    for (int i = 0; i < 3; i++) {
        CHECK_NEAR(fc[i], f[i], 1e-3 * norm3(f), "8 x 32 force as 64 x 256's");
        CHECK_NEAR(tc[i], t[i], 1e-3 * norm3(t) + 1e-3 * a * norm3(f), "8 x 32 torque as 64 x 256's");
    }

    /* 3. the same cap as a mesh, whose facets shadow each other by ray casts: its flat facets
     * converge at second order (two meshes, the error falling 4x), toward the analytic cap */
    char path[] = "/tmp/beamrider-test-cap-XXXXXX.obj";
    int fd = mkstemps(path, 4);
    if (fd >= 0) close(fd);
    double err_mesh[2], err_torque[2];
    for (int k = 0; k < 2; k++) {
        int rings = k ? 64 : 32, segments = k ? 256 : 128;
        write_cap_mesh(path, rings, segments);
        struct br_params q = cap(8, 32);
        br_params_set(&q, "shape", "mesh", NULL);
        br_params_set(&q, "mesh_file", path, NULL);
        double fm[3], tm[3];
        forces(&q, 40, fm, tm, NULL);
        double d[3] = {fm[0] - f[0], fm[1] - f[1], fm[2] - f[2]};
        double dt[3] = {tm[0] - t[0], tm[1] - t[1], tm[2] - t[2]};
        err_mesh[k] = norm3(d) / norm3(f);
        err_torque[k] = norm3(dt) / (norm3(t) + a * norm3(f));
        printf("the cap as a mesh of %d triangles: force off the analytic cap's by %.2e, "
               "torque by %.2e\n",
               segments * (2 * rings - 1), err_mesh[k], err_torque[k]);
    }
    remove(path);
    /* (unshadowed the analytic cap was 1.2 % off the mesh) */
    CHECK(err_mesh[1] < 2e-3, "the mesh's force is the analytic cap's, to its faceting");
    CHECK(err_mesh[1] < 0.4 * err_mesh[0], "and closer as the facets shrink (second order)");
    /* the torque about the reflector CM, on the scale |t| + a |f| (a force's lever across the
     * cap): the faceted shell's own CM and the rim's facets move it too, so it converges less
     * cleanly; unshadowed it was off by 1.2 % as the force was */
    CHECK(err_torque[1] < 1e-3, "the mesh's torque is the analytic cap's, to its faceting");
    CHECK(err_torque[1] < err_torque[0], "and closer as the facets shrink");

    /* 4. where nothing can be shadowed, nothing is searched: the memo's cone in its beam, the
     * shallow cap tilted 10 deg */
    br_params_case("fig18", &p, NULL);
    struct br_model *m = test_model(&p);
    struct br_state s;
    br_state_from_initial(m, &p.initial, &s);
    struct br_beam_view v = br_beam_view(m, 0.0, s.x, m->power);
    CHECK(!br_shadows_possible(m, &v), "the Figure-18 cone: no light can be shadowed");
    br_model_free(m);
    p = cap(8, 32);
    p.curvature_radius = 0.5;
    m = test_model(&p);
    struct br_initial ic = {{0, 0, 0}, {0, 0, 0}, {0, 10, 0}, {0, 0, 0}};
    br_state_from_initial(m, &ic, &s);
    v = br_beam_view(m, 0.0, s.x, m->power);
    CHECK(!br_shadows_possible(m, &v), "a shallow cap at 10 deg: none either");
    br_model_free(m);
    return check_summary();
}
