/* the parameter table against an independent expectation written here: every name with its
 * unit and the fields of struct br_params it sets (and nothing else), and the round trip of
 * br_params_format and br_params_set for every name */
#include <stddef.h>
#include <string.h>

#include "beamrider.h"
#include "check.h"

/* one field of struct br_params and the value a --set must leave in it */
struct field {
    size_t offset;
    char type; /* 'd' double, 'i' int (flags, counts and the choices, enums of int size),
                  's' characters */
    double value; /* 's': the text set is what is stored */
};
#define FD(member) offsetof(struct br_params, member), 'd'
#define FI(member) offsetof(struct br_params, member), 'i'
#define FS(member) offsetof(struct br_params, member), 's'

struct expected {
    const char *name, *unit, *text;
    struct field field[3];
};

/* the names and units as the documentation gives them; text is set, and exactly the listed
 * fields change */
static const struct expected expected[] = {
    {"span", "m", "0.375", {{FD(half_span[0]), 0.1875}, {FD(half_span[1]), 0.1875}}},
    {"height", "m", "0.375", {{FD(shape[1]), -0.375}}},
    {"elements", "", "7", {{FI(elements[0]), 7}, {FI(elements[1]), 7}}},
    {"quadrature", "", "memo", {{FI(quadrature), BR_QUAD_MEMO_GRID}}},
    {"integrator", "", "rk4", {{FI(integrator), BR_INTEGRATOR_RK4}}},
    {"distance", "m", "0.375", {{FD(source[2]), -0.375}}},
    {"mast_length", "m", "0.375", {{FD(r1[0]), 0}, {FD(r1[1]), 0}, {FD(r1[2]), -0.375}}},
    /* the ball stays at (0, 0, -0.33): r2 = r1 - ball */
    {"hinge_position", "m", "0.375", {{FD(r1[2]), -0.375}, {FD(r2[2]), -0.375 - -0.33}}},
    {"hinge_freq", "Hz", "0.375", {{FD(hinge_freq_hz[0]), 0.375}, {FD(hinge_freq_hz[1]), 0.375}}},
    {"hinge_damping",
     "",
     "0.375",
     {{FD(hinge_damping_ratio[0]), 0.375}, {FD(hinge_damping_ratio[1]), 0.375}}},
    {"power_index", "", "0.375", {{FD(power_index[0]), 0.375}, {FD(power_index[1]), 0.375}}},
    {"spin",
     "deg/s",
     "0.375",
     {{FD(initial.rate_deg_s[2]), 0.375}, {FD(linearization.rate_deg_s[2]), 0.375}}},
    {"gravity",
     "m/s^2",
     "0.375",
     {{FD(gravity[0]), 0}, {FD(gravity[1]), 0}, {FD(gravity[2]), -0.375}}},
    {"power", "MW", "500", {{FI(power_trim), 0}, {FD(power_w), 5e8}}},
    {"areal_density", "g/m^2", "0.375", {{FD(areal_density_g_m2), 0.375}}},
    {"half_span_x", "m", "0.375", {{FD(half_span[0]), 0.375}}},
    {"half_span_y", "m", "0.375", {{FD(half_span[1]), 0.375}}},
    {"elements_x", "", "7", {{FI(elements[0]), 7}}},
    {"elements_y", "", "7", {{FI(elements[1]), 7}}},
    {"shape_c0", "m", "0.375", {{FD(shape[0]), 0.375}}},
    {"shape_c1", "m", "0.375", {{FD(shape[1]), 0.375}}},
    {"shape_c2", "m", "0.375", {{FD(shape[2]), 0.375}}},
    {"shape_c3", "m", "0.375", {{FD(shape[3]), 0.375}}},
    {"shape_c4", "m", "0.375", {{FD(shape[4]), 0.375}}},
    {"tube_density", "kg/m^3", "0.375", {{FD(tube_density), 0.375}}},
    {"tube_radius", "m", "0.375", {{FD(tube_radius), 0.375}}},
    {"tube_thickness", "m", "0.375", {{FD(tube_thickness), 0.375}}},
    {"ball_density", "kg/m^3", "0.375", {{FD(ball_density), 0.375}}},
    {"ball_radius", "m", "0.375", {{FD(ball_radius), 0.375}}},
    {"hinge_locked_1", "", "0", {{FI(hinge_locked[0]), 0}}},
    {"hinge_locked_2", "", "0", {{FI(hinge_locked[1]), 0}}},
    {"hinge_freq_1", "Hz", "0.375", {{FD(hinge_freq_hz[0]), 0.375}}},
    {"hinge_freq_2", "Hz", "0.375", {{FD(hinge_freq_hz[1]), 0.375}}},
    {"hinge_damping_1", "", "0.375", {{FD(hinge_damping_ratio[0]), 0.375}}},
    {"hinge_damping_2", "", "0.375", {{FD(hinge_damping_ratio[1]), 0.375}}},
    {"slider_locked", "", "0", {{FI(slider_locked), 0}}},
    {"slider_freq", "Hz", "0.375", {{FD(slider_freq_hz), 0.375}}},
    {"slider_damping", "", "0.375", {{FD(slider_damping_ratio), 0.375}}},
    {"slider0", "m", "0.375", {{FD(slider_offset), 0.375}}},
    {"slider_rate0", "m/s", "0.375", {{FD(slider_rate), 0.375}}},
    {"hinge1_0", "deg", "0.375", {{FD(hinge_angle_deg[0]), 0.375}}},
    {"hinge2_0", "deg", "0.375", {{FD(hinge_angle_deg[1]), 0.375}}},
    {"hinge1_rate0", "deg/s", "0.375", {{FD(hinge_rate_deg_s[0]), 0.375}}},
    {"hinge2_rate0", "deg/s", "0.375", {{FD(hinge_rate_deg_s[1]), 0.375}}},
    {"source_x", "m", "0.375", {{FD(source[0]), 0.375}}},
    {"source_y", "m", "0.375", {{FD(source[1]), 0.375}}},
    {"power_index_x", "", "0.375", {{FD(power_index[0]), 0.375}}},
    {"power_index_y", "", "0.375", {{FD(power_index[1]), 0.375}}},
    {"reflectivity", "", "0.375", {{FD(reflectivity), 0.375}}},
    {"gauss_radial", "", "7", {{FI(gauss_radial), 7}}},
    {"gauss_angular", "", "7", {{FI(gauss_angular), 7}}},
    {"step", "s", "0.375", {{FD(step), 0.375}}},
    {"max_step", "s", "0.375", {{FD(max_step), 0.375}}},
    {"tolerance", "", "0.375", {{FD(tolerance), 0.375}}},
    {"max_steps", "", "7", {{FI(max_steps), 7}}},
    {"bound_radius", "m", "0.375", {{FD(bound_radius), 0.375}}},
    {"bound_height", "m", "0.375", {{FD(bound_height), 0.375}}},
    {"bound_tilt", "deg", "0.375", {{FD(bound_tilt_deg), 0.375}}},
    {"final_time", "s", "0.375", {{FD(final_time), 0.375}}},
    {"output_dt", "s", "0.375", {{FD(output_dt), 0.375}}},
    {"bounce_check_dt", "s", "0.375", {{FD(bounce_check_dt), 0.375}}},
    {"stop_on_bounce", "", "1", {{FI(stop_on_multiple_reflection), 1}}},
    {"x0", "m", "0.375", {{FD(initial.position[0]), 0.375}}},
    {"y0", "m", "0.375", {{FD(initial.position[1]), 0.375}}},
    {"z0", "m", "0.375", {{FD(initial.position[2]), 0.375}}},
    {"vx0", "m/s", "0.375", {{FD(initial.velocity[0]), 0.375}}},
    {"vy0", "m/s", "0.375", {{FD(initial.velocity[1]), 0.375}}},
    {"vz0", "m/s", "0.375", {{FD(initial.velocity[2]), 0.375}}},
    {"roll0", "deg", "0.375", {{FD(initial.attitude_deg[0]), 0.375}}},
    {"pitch0", "deg", "0.375", {{FD(initial.attitude_deg[1]), 0.375}}},
    {"yaw0", "deg", "0.375", {{FD(initial.attitude_deg[2]), 0.375}}},
    {"wx0", "deg/s", "0.375", {{FD(initial.rate_deg_s[0]), 0.375}}},
    {"wy0", "deg/s", "0.375", {{FD(initial.rate_deg_s[1]), 0.375}}},
    {"boundary_x0", "m", "0.375", {{FD(boundary_start[0]), 0.375}}},
    {"boundary_dx", "m", "0.375", {{FD(boundary_increment[0]), 0.375}}},
    {"boundary_dy", "m", "0.375", {{FD(boundary_increment[1]), 0.375}}},
    /* each value of the case files' lines by a name of its own (a coefficient past c4
     * lengthens the polynomial to include it) */
    {"shape_c5", "m", "0.375", {{FD(shape[5]), 0.375}, {FI(shape_terms), 6}}},
    {"shape_c6", "m", "0.375", {{FD(shape[6]), 0.375}, {FI(shape_terms), 7}}},
    {"shape_c7", "m", "0.375", {{FD(shape[7]), 0.375}, {FI(shape_terms), 8}}},
    {"shape_c8", "m", "0.375", {{FD(shape[8]), 0.375}, {FI(shape_terms), 9}}},
    {"r1_x", "m", "0.375", {{FD(r1[0]), 0.375}}},
    {"r1_y", "m", "0.375", {{FD(r1[1]), 0.375}}},
    {"r1_z", "m", "0.375", {{FD(r1[2]), 0.375}}},
    {"r2_x", "m", "0.375", {{FD(r2[0]), 0.375}}},
    {"r2_y", "m", "0.375", {{FD(r2[1]), 0.375}}},
    {"r2_z", "m", "0.375", {{FD(r2[2]), 0.375}}},
    {"joint1_x", "", "0.375", {{FD(joint_axis[0][0]), 0.375}}},
    {"joint1_y", "", "0.375", {{FD(joint_axis[0][1]), 0.375}}},
    {"joint1_z", "", "0.375", {{FD(joint_axis[0][2]), 0.375}}},
    {"joint2_x", "", "0.375", {{FD(joint_axis[1][0]), 0.375}}},
    {"joint2_y", "", "0.375", {{FD(joint_axis[1][1]), 0.375}}},
    {"joint2_z", "", "0.375", {{FD(joint_axis[1][2]), 0.375}}},
    {"gravity_x", "m/s^2", "0.375", {{FD(gravity[0]), 0.375}}},
    {"gravity_y", "m/s^2", "0.375", {{FD(gravity[1]), 0.375}}},
    {"gravity_z", "m/s^2", "0.375", {{FD(gravity[2]), 0.375}}},
    {"source_z", "m", "0.375", {{FD(source[2]), 0.375}}},
    {"lin_x", "m", "0.375", {{FD(linearization.position[0]), 0.375}}},
    {"lin_y", "m", "0.375", {{FD(linearization.position[1]), 0.375}}},
    {"lin_z", "m", "0.375", {{FD(linearization.position[2]), 0.375}}},
    {"lin_vx", "m/s", "0.375", {{FD(linearization.velocity[0]), 0.375}}},
    {"lin_vy", "m/s", "0.375", {{FD(linearization.velocity[1]), 0.375}}},
    {"lin_vz", "m/s", "0.375", {{FD(linearization.velocity[2]), 0.375}}},
    {"lin_roll", "deg", "0.375", {{FD(linearization.attitude_deg[0]), 0.375}}},
    {"lin_pitch", "deg", "0.375", {{FD(linearization.attitude_deg[1]), 0.375}}},
    {"lin_yaw", "deg", "0.375", {{FD(linearization.attitude_deg[2]), 0.375}}},
    {"lin_wx", "deg/s", "0.375", {{FD(linearization.rate_deg_s[0]), 0.375}}},
    {"lin_wy", "deg/s", "0.375", {{FD(linearization.rate_deg_s[1]), 0.375}}},
    {"lin_wz", "deg/s", "0.375", {{FD(linearization.rate_deg_s[2]), 0.375}}},
    {"wz0", "deg/s", "0.375", {{FD(initial.rate_deg_s[2]), 0.375}}},
    {"boundary_y0", "m", "0.375", {{FD(boundary_start[1]), 0.375}}},
    {"beam", "", "gaussian", {{FS(beam), 0}}},
    {"beam_table", "", "profile.txt", {{FS(beam_table), 0}}},
    {"power_waveform", "", "pulse", {{FI(power_waveform), BR_WAVE_PULSE}}},
    {"jitter", "", "ou", {{FI(jitter), BR_JITTER_OU}}},
    {"optics_table", "", "thin-film.txt", {{FS(optics_table), 0}}},
    {"optics", "", "grey", {{FS(optics), 0}}},
    {"frame", "", "free", {{FI(frame), BR_FRAME_FREE}}},
    {"beam_waist", "m", "0.375", {{FD(beam_waist), 0.375}}},
    {"beam_order", "", "0.375", {{FD(beam_order), 0.375}}},
    {"beam_radius", "m", "0.375", {{FD(beam_radius), 0.375}}},
    {"ring_radius", "m", "0.375", {{FD(ring_radius), 0.375}}},
    {"ring_lobes", "", "7", {{FI(ring_lobes), 7}}},
    {"beam_divergence", "deg", "0.375", {{FD(beam_divergence_deg), 0.375}}},
    {"beam_quality", "", "0.375", {{FD(beam_quality), 0.375}}},
    {"array_diameter", "m", "0.375", {{FD(array_diameter), 0.375}}},
    {"array_shape", "", "square", {{FI(array_shape), BR_ARRAY_SQUARE}}},
    {"beam_x", "m", "0.375", {{FD(beam_offset[0]), 0.375}}},
    {"beam_y", "m", "0.375", {{FD(beam_offset[1]), 0.375}}},
    {"beam_tilt_x", "deg", "0.375", {{FD(beam_tilt_deg[0]), 0.375}}},
    {"beam_tilt_y", "deg", "0.375", {{FD(beam_tilt_deg[1]), 0.375}}},
    {"power_mod", "", "0.375", {{FD(power_mod), 0.375}}},
    {"power_mod_hz", "Hz", "0.375", {{FD(power_mod_hz), 0.375}}},
    {"pulse_duty", "", "0.375", {{FD(pulse_duty), 0.375}}},
    {"jitter_rms", "m", "0.375", {{FD(jitter_rms), 0.375}}},
    {"jitter_hz", "Hz", "0.375", {{FD(jitter_hz), 0.375}}},
    {"jitter_time", "s", "0.375", {{FD(jitter_time), 0.375}}},
    {"jitter_seed", "", "7", {{FI(jitter_seed), 7}}},
    {"diffuse", "", "0.375", {{FD(diffuse), 0.375}}},
    {"transmittance", "", "0.375", {{FD(transmittance), 0.375}}},
    {"emissivity_front", "", "0.375", {{FD(emissivity[0]), 0.375}}},
    {"emissivity_back", "", "0.375", {{FD(emissivity[1]), 0.375}}},
    {"wavelength", "m", "1.064e-06", {{FD(wavelength), 1.064e-06}}},
    {"film_stack", "", "690nm:3.5+0.001i,1um:1.45", {{FS(film_stack), 0}}},
    {"film_substrate", "", "0.375", {{FD(film_substrate), 0.375}}},
    {"film_polarisation", "", "p", {{FI(film_polarisation), BR_POLARISATION_P}}},
    {"grating_orders", "", "R1:0.8,R0:0.1", {{FS(grating_orders), 0}}},
    {"grating_period", "m", "0.375", {{FD(grating_period), 0.375}}},
    {"grating_grooves", "", "azimuthal", {{FI(grating_grooves), BR_GROOVES_AZIMUTHAL}}},
    {"grating_taper", "", "0.375", {{FD(grating_taper), 0.375}}},
    {"grating_table", "", "orders.txt", {{FS(grating_table), 0}}},
    {"force_table", "", "forces.txt", {{FS(force_table), 0}}},
    {"optics_regions", "", "halves", {{FS(optics_regions), 0}}},
    {"relativity", "", "1", {{FI(relativity), 1}}},
    {"beta", "", "0.375", {{FD(beta), 0.375}}},
    {"max_temperature", "K", "0.375", {{FD(max_temperature), 0.375}}},
    {"laser_off_time", "s", "0.375", {{FD(laser_off_time), 0.375}}},
    {"laser_off_distance", "m", "0.375", {{FD(laser_off_distance), 0.375}}},
    {"laser_off_beta", "", "0.375", {{FD(laser_off_beta), 0.375}}},
    {"power_ramp_time", "s", "0.375", {{FD(power_ramp_time), 0.375}}},
    {"power_ramp", "", "smooth", {{FI(power_ramp), BR_RAMP_SMOOTH}}},
    {"bounces", "", "7", {{FI(bounces), 7}}},
    {"spinup_torque", "N m", "0.375", {{FD(spinup_torque), 0.375}}},
    {"spinup_start", "s", "0.375", {{FD(spinup_start), 0.375}}},
    {"spinup_time", "s", "0.375", {{FD(spinup_time), 0.375}}},
    {"spinup", "", "ramp", {{FI(spinup), BR_SPINUP_RAMP}}},
    {"spinup_table", "", "torque.txt", {{FS(spinup_table), 0}}},
    {"name", "", "my sail", {{FS(name), 0}}},
    {"shape", "", "sphere", {{FS(shape_kind), 0}}},
    {"curvature_radius", "m", "0.375", {{FD(curvature_radius), 0.375}}},
    {"focal_length", "m", "0.375", {{FD(focal_length), 0.375}}},
    {"convex", "", "1", {{FI(convex), 1}}},
    {"profile_table", "", "cap.txt", {{FS(profile_table), 0}}},
    {"mesh_file", "", "cone.stl", {{FS(mesh_file), 0}}},
    {"mesh_scale", "", "0.375", {{FD(mesh_scale), 0.375}}},
    {"mesh_subdivision", "", "3", {{FI(mesh_subdivision), 3}}},
    {"mesh_normals", "", "smooth", {{FI(mesh_normals), BR_MESH_SMOOTH}}},
    {"mast", "", "none", {{FI(mast), BR_MAST_NONE}}},
    {"rim_mass", "kg", "0.375", {{FD(rim_mass), 0.375}}},
    {"apex_mass", "kg", "0.375", {{FD(apex_mass), 0.375}}},
};

enum { NEXPECTED = sizeof expected / sizeof expected[0] };

static void apply(struct br_params *p, const struct field *f, const char *text)
{
    char *base = (char *)p;
    for (int i = 0; i < 3 && f[i].type; i++) {
        if (f[i].type == 'd')
            memcpy(base + f[i].offset, &f[i].value, sizeof(double));
        else if (f[i].type == 's')
            memcpy(base + f[i].offset, text, strlen(text) + 1);
        else {
            int v = (int)f[i].value;
            memcpy(base + f[i].offset, &v, sizeof v);
        }
    }
}

/* every name's formatted value sets it back to the same bytes: exact for values of up to 10
 * significant digits (the format prints %.10g, a display format) */
static void round_trip(const struct br_params *from, const char *what)
{
    for (int i = 0; i < br_param_count(); i++) {
        const char *name = br_param_at(i)->name;
        struct br_params q, r;
        struct br_error err;
        char text[64];
        memcpy(&q, from, sizeof q);
        memcpy(&r, from, sizeof r);
        br_params_format(&q, name, text, sizeof text);
        int ok = br_params_set(&r, name, text, &err) == BR_OK && !memcmp(&q, &r, sizeof q);
        if (!ok) printf("  round trip of %s (%s) through '%s' failed\n", name, what, text);
        CHECK(ok, "format then set gives back the same parameters");
    }
}

/* values that need all 17 digits come back to the format's 10 significant digits: relative
 * error at most half a unit of the 10th digit, 5e-10 */
static void round_trip_rounded(const struct br_params *from)
{
    for (int i = 0; i < NEXPECTED; i++) {
        const struct expected *e = &expected[i];
        if (e->field[0].type != 'd' || e->field[1].type) continue;
        struct br_params r;
        struct br_error err;
        char text[64];
        memcpy(&r, from, sizeof r);
        br_params_format(from, e->name, text, sizeof text);
        CHECK(br_params_set(&r, e->name, text, &err) == BR_OK, e->name);
        double a, b;
        memcpy(&a, (const char *)from + e->field[0].offset, sizeof a);
        memcpy(&b, (const char *)&r + e->field[0].offset, sizeof b);
        CHECK_REL(b, a, 5e-10, e->name);
    }
}

int main(void)
{
    struct br_params p = br_params_default();
    struct br_error err;
    CHECK(br_params_check(&p, &err) == BR_OK, "defaults are valid");
    CHECK(!strcmp(br_version(), BR_VERSION) && br_abi_version() == BR_ABI_VERSION,
          "the library says the version and struct layout of the header it was built with");

    /* the table holds exactly the expected names, each with its unit */
    CHECK(br_param_count() == NEXPECTED, "as many names as expected");
    CHECK(sizeof(enum br_quadrature) == sizeof(int) &&
              sizeof(enum br_integrator_kind) == sizeof(int),
          "the choices are stored as int-sized enums");
    /* one base whose padding bytes every copy shares, so that memcmp compares fields only */
    struct br_params base;
    memset(&base, 0, sizeof base);
    struct br_params d = br_params_default();
    memcpy(&base, &d, sizeof base);
    for (int i = 0; i < NEXPECTED; i++) {
        const struct expected *e = &expected[i];
        const struct br_param_info *info = br_param_find(e->name);
        CHECK(info != NULL, e->name);
        if (!info) continue;
        CHECK(strcmp(info->unit, e->unit) == 0, e->name);
        for (int j = 0; j < i; j++)
            CHECK(strcmp(expected[j].name, e->name) != 0, "no duplicate");
        /* --set changes exactly the listed fields to the listed values */
        struct br_params q, want;
        memcpy(&q, &base, sizeof q);
        memcpy(&want, &base, sizeof want);
        apply(&want, e->field, e->text);
        CHECK(memcmp(&want, &base, sizeof want) != 0, "the expected change is a change");
        int ok = br_params_set(&q, e->name, e->text, &err) == BR_OK;
        ok = ok && memcmp(&q, &want, sizeof q) == 0;
        if (!ok)
            printf("  --set %s=%s did not change exactly the expected fields\n", e->name, e->text);
        CHECK(ok, "set changes exactly the intended fields");
    }

    /* round trips at the defaults, at a built-in case with joints and at values that need
     * every digit */
    round_trip(&base, "defaults");
    struct br_params odd;
    memcpy(&odd, &base, sizeof odd);
    CHECK(br_params_case("damped34-slider", &odd, &err) == BR_OK, "slider case");
    round_trip(&odd, "damped34-slider");
    for (int i = 0; i < NEXPECTED; i++)
        if (expected[i].field[0].type == 'd' && strcmp(expected[i].name, "power"))
            br_params_set(&odd, expected[i].name, "0.1234567890123456789", &err);
    round_trip_rounded(&odd);

    /* every numeric parameter reads back what was set */
    for (int i = 0; i < br_param_count(); i++) {
        const struct br_param_info *info = br_param_at(i);
        if (info->text || !strcmp(info->name, "power")) continue;
        struct br_params q = br_params_default();
        char text[64];
        br_params_format(&q, info->name, text, sizeof text);
        const int flag = !strcmp(info->name, "convex") || !strcmp(info->name, "relativity");
        const char *value = strstr(info->name, "locked") || strstr(info->name, "stop") ? "0"
                            : flag                                                     ? "1"
                                                                                       : "3";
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
    /* only the word asks for the trim: a NaN typed or computed is no power (it meant "trim"
     * without a word) */
    p.power_trim = 0;
    CHECK(br_params_set(&p, "power", "nan", &err) == BR_ERR_INPUT && strstr(err.message, "trim") &&
              !p.power_trim,
          "power=nan refused, pointing to the word 'trim'");
    CHECK(br_params_set_value(&p, "power", NAN, &err) == BR_ERR_INPUT && !p.power_trim,
          "a NaN power value refused");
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
    CHECK(strcmp(err.field, "output_dt") == 0, "names the output dt field by its --set name");
    /* the magnitude limits: a spin's message explains the spin cap, no other field's does */
    q = br_params_default();
    q.ball_radius = 1e300;
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT && !strcmp(err.field, "ball_radius") &&
              !strstr(err.message, "spin"),
          "a huge ball radius is refused by its --set name, without the spin cap's advice");
    q = br_params_default();
    q.initial.rate_deg_s[2] = 2e6;
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT && !strcmp(err.field, "wz0") &&
              strstr(err.message, "fastest spin"),
          "a spin past the cap is refused with the advice to scale the vehicle");
    q = br_params_default();
    q.ball_radius = -1e-3;
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT && !strcmp(err.field, "ball_radius"),
          "negative radius names its field");
    q = br_params_default();
    q.output_dt = 0.3;
    CHECK(br_params_check(&q, &err) == BR_OK, "0.3 s is 60 steps of 5 ms");
    /* a largest step so small that the run never ends (it hung the adaptive integrator) */
    q = br_params_default();
    CHECK(br_params_set(&q, "max_step", "4.9e-324", &err) == BR_OK, "any positive number sets");
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT && !strcmp(err.field, "max_step"),
          "a subnormal largest step is refused by name");
    q.max_step = 1e-7; /* 100 s in 1e9 steps: BR_MAX_STEPS, RK4's limit too */
    CHECK(br_params_check(&q, &err) == BR_OK, "1e9 steps of the largest step are allowed");
    q.max_step = 0.99e-7;
    CHECK(br_params_check(&q, &err) == BR_ERR_INPUT, "more than 1e9 steps are refused");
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
