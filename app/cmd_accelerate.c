/* beamrider accelerate: the sail from rest (or a given speed) to a speed, a distance or a lab
 * time, in free flight, relativistically */
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

static const char help[] =
    "usage: beamrider accelerate [CASE_DIR] [--to-beta B] [--to-distance M] [--to-time S]\n"
    "                            [--every S] [--laser-off-at-time S] [--laser-off-at-distance M]\n"
    "                            [--laser-off-at-beta B] [--ramp S]\n"
    "                            [--axial [--array-size D] [--array-shape S] [--payload KG]\n"
    "                                     [--sweep NAME=FROM:TO:STEP]]\n"
    "                            [--no-plot] [--format LIST] [--out DIR]\n"
    "                            [--set NAME=VALUE]... [--case NAME] [--memo-numerics] [--quiet]\n"
    "\n"
    "The acceleration phase of a light sail: the vehicle in free flight (frame=free; the case's\n"
    "transmitted power, --set power=...) from the case's initial state, at rest in a frame\n"
    "moving along the beam at the case's beta (0: from rest), until the first end it reaches:\n"
    "a speed, a distance along the beam or a lab time; or until it falls over, leaves the beam\n"
    "or passes max_temperature. Relativity is on (Doppler and aberration of the light on every\n"
    "element, the speed by its rapidity, the motion about the sail in its proper time) unless\n"
    "--set relativity=0 asks for the classical run. The lateral motion and the attitude are\n"
    "integrated with the axial acceleration, step by step (rk8pd at the case's tolerance and\n"
    "max_step).\n"
    "\n"
    "Writes flight.csv (a row every --every s of proper time: lab time s, proper time s, beta,\n"
    "gamma, distance m, thrust N, power taken in and absorbed W in the elements' frames,\n"
    "offset from the beam axis m, tilt deg, hottest element K (with emissivities), x, y m,\n"
    "vx, vy m/s across the beam) and flight.png (flight.gp redraws it).\n"
    "\n";
static const char help_options[] =
    "options:\n"
    "  --to-beta B         end at this speed, a fraction of c (default 0.2 when no end is given)\n"
    "  --to-distance M     end at this distance along the beam, m\n"
    "  --to-time S         end at this lab time, s\n"
    "  --every S           proper time between rows, s (default: about 1000 rows to the end)\n"
    "  --laser-off-at-time S, --laser-off-at-distance M, --laser-off-at-beta B\n"
    "                      the laser off at the first of these the sail reaches (lab time,\n"
    "                      distance along the beam, speed; --set laser_off_time=... and so on):\n"
    "                      the sail coasts on to the run's end; an end at a speed it no longer\n"
    "                      reaches ends the run there, 'speed out of reach'\n"
    "  --ramp S            the power rises from 0 over S s of lab time (power_ramp_time;\n"
    "                      linearly, or --set power_ramp=smooth: P (1 - cos(pi t/S)) / 2)\n"
    "  --axial             the 1-D mission calculator instead: the sail held on the beam's\n"
    "                      axis: its mass, its thrust per watt taken in at the start (shape\n"
    "                      and optics), its reflector as a disc of the span's diameter; the\n"
    "                      first end given; rows at every step, offset and tilt 0\n"
    "  --array-size D      with --axial: the capture model of a laser array of size D (m): all\n"
    "                      the power out to L0 = d D_sail / (2 lambda alpha), (L0 / x)^2 beyond\n"
    "                      (needs wavelength); without it the power the sail takes in at the\n"
    "                      start, all the way\n"
    "  --array-shape S     square (alpha 1, default) or circle (alpha 1.22)\n"
    "  --wavelength M      the array's wavelength for the capture model, m (default the case's\n"
    "                      wavelength)\n"
    "  --payload KG        with --axial: a payload added to the sail's mass (default 0)\n"
    "  --sweep NAME=FROM:TO:STEP\n"
    "                      with --axial: the 1-D run at each value of NAME: power (MW, or\n"
    "                      with a unit, 50GW:150GW:25GW), payload (kg), sail_size (m, the\n"
    "                      sail's mass growing with its area) or areal_density (kg/m^2);\n"
    "                      writes mission_sweep.csv (a row per design: time, distance and\n"
    "                      speed at the end, time and speed at L0 and at the laser going off)\n"
    "                      and mission_sweep.png\n"
    "  --no-plot           no flight.gp and flight.png (mission_sweep.gp and .png)\n"
    CLI_CASE_OPTIONS
    "\n"
    "Example: beamrider accelerate --case laser-gaussian --set power=100GW --to-beta 0.2\n"
    "Exit status: 0 an end reached, 3 the sail fell over, left the beam or overheated (the rows\n"
    "up to then written), 1 a file could not be written, 2 bad input, 130 interrupted.\n";

static volatile sig_atomic_t interrupted;
static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static int parse_positive(const char *option, const char *text, double *v)
{
    char *end;
    *v = strtod(text, &end);
    if (end == text || *end || !isfinite(*v) || !(*v > 0)) {
        fprintf(stderr, "beamrider accelerate: %s: expected a positive number, got '%s'\n",
                option, text);
        return -1;
    }
    return 0;
}

/* a round interval near x: 1, 2 or 5 times a power of ten */
static double round_interval(double x)
{
    double p = pow(10.0, floor(log10(x))), f = x / p;
    return (f < 2 ? 1 : f < 5 ? 2 : 5) * p;
}

/* about a thousand rows to the nearest end, from the start's acceleration a0 */
static double default_every(const struct br_flight_end *end, double a0)
{
    const double c = 299792458.0;
    double t = INFINITY;
    if (end->beta > 0) t = fmin(t, 1.3 * end->beta * c / a0);
    if (end->distance > 0) t = fmin(t, sqrt(2 * end->distance / a0));
    if (end->time > 0) t = fmin(t, end->time);
    return round_interval(t / 1000.0);
}

/* --axial: the 1-D run's rows as the flight's */
static int take_axial(void *ctx, const struct br_mission_row *m)
{
    struct br_flight_row *w = cli_flight_row_add(ctx);
    if (!w) return 1;
    w->sample = (struct br_flight_sample){
        .time = m->at.t, .proper_time = m->at.tau, .beta = m->at.beta, .gamma = m->at.gamma,
        .distance = m->at.x, .thrust = m->thrust, .incident = m->power_on_sail};
    return 0;
}

struct axial_options {
    int on;
    double array_size, alpha, wavelength, payload;
    const char *sweep; /* NAME=FROM:TO:STEP */
};

/* the quantities --sweep takes: the name, its unit (the values' and the column's) */
static const struct { const char *name, *unit; } sweepable[] = {
    {"power", "MW"}, {"payload", "kg"}, {"sail_size", "m"}, {"areal_density", "kg/m^2"}};

/* the 1-D mission of the model's sail to the first end given, into mp; an exit status */
static int axial_params(struct cli_case *c, const struct br_model *m,
                        const struct br_flight_end *end, const struct axial_options *ax,
                        struct br_mission_params *out)
{
    struct br_mission_params mp;
    br_mission_defaults(&mp);
    struct br_mass_props vehicle;
    br_model_mass_props(m, BR_BODY_VEHICLE, &vehicle);
    mp.sail_mass = vehicle.mass;
    mp.sail_size = 2 * c->p.half_span[0];
    mp.sail_disc = 1;
    /* the thrust per watt the sail takes in, k = F0 c / P_in (2 for a flat mirror square on):
     * as the 1-D sail's 2 R + A, with R = k / 2 */
    struct br_state s;
    br_state_from_initial(m, NULL, &s);
    struct br_forces f;
    br_state_forces(m, &s, &f);
    const double k = br_model_acceleration(m) * vehicle.mass * 299792458.0 / f.incident;
    if (!(k > 0 && k <= 2 + 1e-12)) {
        fprintf(stderr, "beamrider accelerate: --axial: the sail's thrust per watt (%g / c) "
                        "is not that of a sail the 1-D run can hold\n", k);
        return EXIT_BAD_INPUT;
    }
    mp.reflectance = fmin(1.0, k / 2);
    mp.absorptance = 0;
    mp.wavelength = ax->wavelength > 0 ? ax->wavelength : c->p.wavelength;
    mp.classical = !c->p.relativity;
    if (ax->array_size > 0) {
        if (!(mp.wavelength > 0)) {
            fprintf(stderr, "beamrider accelerate: --array-size: the capture model needs the "
                            "wavelength (--wavelength M)\n");
            return EXIT_BAD_INPUT;
        }
        mp.beam = BR_MISSION_CAPTURE;
        mp.power = c->p.power_w;
        mp.array_size = ax->array_size;
        mp.alpha = ax->alpha;
    } else {
        mp.beam = BR_MISSION_CONSTANT; /* the power the sail takes in at the start, always */
        mp.power = f.incident;
        if (!(mp.wavelength > 0)) mp.wavelength = 1.064e-6; /* (unused by this beam) */
    }
    if (end->beta > 0) mp.end = BR_MISSION_BETA, mp.end_at = end->beta;
    else if (end->distance > 0) mp.end = BR_MISSION_DISTANCE, mp.end_at = end->distance;
    else mp.end = BR_MISSION_TIME, mp.end_at = end->time;
    /* the laser off (the 1-D run's one limit) and the power ramp, as in the 3-D run */
    const struct { double at; enum br_mission_limit kind; } off[] = {
        {c->p.laser_off_time, BR_MISSION_TIME}, {c->p.laser_off_distance, BR_MISSION_DISTANCE},
        {c->p.laser_off_beta, BR_MISSION_BETA}};
    for (int k = 0; k < 3; k++) {
        if (!(off[k].at > 0)) continue;
        if (mp.laser_off != BR_MISSION_NONE) {
            fprintf(stderr, "beamrider accelerate: --axial: the 1-D run's laser goes off at one "
                            "of a time, a distance or a speed, not two (laser_off_time, "
                            "laser_off_distance, laser_off_beta)\n");
            return EXIT_BAD_INPUT;
        }
        mp.laser_off = off[k].kind;
        mp.laser_off_at = off[k].at;
    }
    mp.ramp_time = c->p.power_ramp_time;
    mp.ramp_smooth = c->p.power_ramp == BR_RAMP_SMOOTH;
    mp.payload_mass = ax->payload;
    *out = mp;
    return EXIT_OK;
}

/* the values of --sweep NAME=FROM:TO:STEP into *values (allocated), the name's index into
 * *which; an exit status (2 with the option named) */
static int sweep_values(const char *arg, int *which, double **values, long *count)
{
    const char *eq = strchr(arg, '=');
    size_t len = eq ? (size_t)(eq - arg) : 0;
    *which = -1;
    for (int k = 0; k < (int)(sizeof sweepable / sizeof sweepable[0]); k++)
        if (eq && strlen(sweepable[k].name) == len && !strncmp(arg, sweepable[k].name, len))
            *which = k;
    if (*which < 0) {
        fprintf(stderr, "beamrider accelerate: --sweep %s: expected NAME=FROM:TO:STEP with NAME "
                        "power (MW, or with a unit: 100GW), payload (kg), sail_size (m) or "
                        "areal_density (kg/m^2)\n", arg);
        return EXIT_BAD_INPUT;
    }
    double v[3];
    const char *c = eq + 1;
    for (int k = 0; k < 3; k++) {
        char *end;
        v[k] = strtod(c, &end);
        double factor = 1;
        if (*which == 0 && end != c && *end && *end != ':') {
            /* a power with its unit, as --set power takes it */
            char suffix[16];
            size_t n = strcspn(end, ":");
            if (n < sizeof suffix) {
                memcpy(suffix, end, n);
                suffix[n] = 0;
                if (br_unit_factor("MW", suffix, &factor)) v[k] *= factor, end += n;
            }
        }
        if (end == c || !isfinite(v[k]) || (k < 2 ? *end != ':' : *end != 0)) {
            fprintf(stderr, "beamrider accelerate: --sweep %s: a range is FROM:TO:STEP, numbers "
                            "(%s in %s)\n", arg, sweepable[*which].name, sweepable[*which].unit);
            return EXIT_BAD_INPUT;
        }
        c = end + (k < 2);
    }
    const int positive = *which != 1; /* (a payload may be 0) */
    if (!(v[2] > 0) || !(v[1] >= v[0]) || (positive ? !(v[0] > 0) : !(v[0] >= 0))) {
        fprintf(stderr, "beamrider accelerate: --sweep %s: FROM <= TO, FROM %s 0 and a step "
                        "above 0\n", arg, positive ? "above" : "at least");
        return EXIT_BAD_INPUT;
    }
    const double span = (v[1] - v[0]) / v[2];
    if (span > 10000) {
        fprintf(stderr, "beamrider accelerate: --sweep %s: more than 10000 designs\n", arg);
        return EXIT_BAD_INPUT;
    }
    *count = (long)floor(span * (1 + 1e-12) + 1e-9) + 1;
    *values = malloc(sizeof **values * (size_t)*count);
    if (!*values) return EXIT_FAILURE_IO;
    for (long k = 0; k < *count; k++) (*values)[k] = v[0] + (double)k * v[2];
    return EXIT_OK;
}

/* --axial --sweep: the 1-D run at each design, mission_sweep.csv and its figure */
static int run_sweep(struct cli_case *c, const struct br_model *m,
                     const struct br_mission_params *base, const struct axial_options *ax,
                     struct cli_run *run, int plot, int quiet, volatile sig_atomic_t *stop)
{
    int which;
    double *values = NULL;
    long n = 0;
    int rc = sweep_values(ax->sweep, &which, &values, &n);
    if (rc) return rc;
    struct br_mission_params *params = calloc((size_t)n, sizeof *params);
    struct br_mission_result *res = calloc((size_t)n, sizeof *res);
    rc = EXIT_FAILURE_IO;
    if (!params || !res) goto out;
    struct cli_progress pg;
    cli_progress_start(&pg, "accelerate", quiet);
    struct br_hooks hooks = cli_hooks(&pg, stop);
    const double area = br_mission_sail_area(base);
    struct br_error err = {0};
    for (long k = 0; k < n; k++) {
        struct br_mission_sweep_point pt = {NAN, NAN, NAN, NAN, 0};
        const double v = values[k];
        switch (which) {
        case 0: /* the case's power: the array's, or scaled, the power the sail takes in */
            pt.power = base->beam == BR_MISSION_CAPTURE ? v * 1e6
                                                         : base->power * v * 1e6 / c->p.power_w;
            break;
        case 1: pt.payload_mass = v; break;
        case 2: /* the sail's mass scales with its area */
            pt.sail_size = v;
            pt.areal_density = base->sail_mass / area;
            break;
        default: pt.areal_density = v; break;
        }
        enum br_status st = br_mission_sweep_params(base, &pt, &params[k], &err);
        if (!st) st = br_mission_sweep(base, &pt, 1, &res[k], &err);
        if (st) {
            cli_progress_end(&pg);
            fprintf(stderr, "beamrider accelerate: --sweep %s=%g: %s%s%s\n",
                    sweepable[which].name, v, err.field[0] ? err.field : "",
                    err.field[0] ? ": " : "", err.message);
            rc = cli_exit_code(st);
            goto out;
        }
        if (hooks.progress) hooks.progress(hooks.ctx, "designs", (double)(k + 1), (double)n);
        if (*stop) {
            cli_progress_end(&pg);
            fprintf(stderr, "beamrider accelerate: interrupted; nothing written\n");
            rc = EXIT_INTERRUPTED;
            goto out;
        }
    }
    cli_progress_end(&pg);
    if (cli_run_start(run)) goto out;
    if (br_write_mission_sweep(run->out, cli_title(c), sweepable[which].name,
                               sweepable[which].unit, values, params, res, n, plot, &hooks,
                               &err)) {
        cli_report(&err);
        if (!strstr(err.message, "gnuplot")) {
            rc = cli_run_finish(run, c, NULL, NULL, rc);
            goto out;
        }
        plot = 0;
    }
    snprintf(run->results, sizeof run->results,
             "\"axial\": 1, \"sweep\": \"%s\", \"designs\": %ld, \"from\": %.10g, "
             "\"to\": %.10g, \"relativity\": %d",
             sweepable[which].name, n, values[0], values[n - 1], c->p.relativity);
    rc = cli_run_finish(run, c, cli_used(m, &c->p), "1-D sweep done", EXIT_OK);
    if (rc == EXIT_OK) {
        char heading[400];
        printf("beamrider accelerate --axial --sweep: %s, %s, %ld designs over %s %g to %g %s\n",
               cli_heading(c, heading, sizeof heading),
               c->p.relativity ? "relativistic" : "classical", n, sweepable[which].name,
               values[0], values[n - 1], sweepable[which].unit);
        for (long k = 0; k < n; k++)
            printf("  %s %-10g  %.6g s, %.6g m, final %.6g c%s\n", sweepable[which].name,
                   values[k], res[k].end.t, res[k].end.x, res[k].end.beta,
                   res[k].ending == BR_MISSION_ENDED_SHORT ? " (short of the end)" : "");
        if (!quiet)
            printf("wrote %s/mission_sweep.csv%s\n", run->dir, plot ? " and mission_sweep.png" : "");
    }
out:
    free(values);
    free(params);
    free(res);
    return rc;
}

/* the 1-D mission run of the model's sail to the first end given; prints its summary */
static int run_axial(struct cli_case *c, const struct br_model *m, const struct br_flight_end *end,
                     const struct axial_options *ax, struct cli_flight_rows *rows, struct cli_run *run,
                     int plot, int quiet)
{
    struct br_mission_params mp;
    int prc = axial_params(c, m, end, ax, &mp);
    if (prc) return prc;
    if (ax->sweep) return run_sweep(c, m, &mp, ax, run, plot, quiet, &interrupted);
    struct br_mission_result r;
    struct br_error err = {0};
    enum br_status st = br_mission_run(&mp, take_axial, rows, &r, &err);
    if (st) {
        cli_report(&err);
        return cli_exit_code(st);
    }
    if (cli_run_start(run)) return EXIT_FAILURE_IO;
    int rc = EXIT_FAILURE_IO;
    if (br_write_flight(run->out, cli_title(c), rows->row, rows->n, plot, NULL, &err)) {
        cli_report(&err);
        if (!strstr(err.message, "gnuplot")) return cli_run_finish(run, c, NULL, NULL, rc);
        plot = 0;
    }
    snprintf(run->results, sizeof run->results,
             "\"axial\": 1, \"relativity\": %d, \"time_s\": %.10g, \"proper_time_s\": %.10g, "
             "\"distance_m\": %.10g, \"beta\": %.10g, \"l0_m\": %.10g, \"a0_m_s2\": %.10g",
             c->p.relativity, r.end.t, r.end.tau, r.end.x, r.end.beta, r.l0, r.a0);
    rc = cli_run_finish(run, c, cli_used(m, &c->p), "1-D run done", EXIT_OK);
    if (rc == EXIT_OK) {
        char heading[400], dist[64];
        printf("beamrider accelerate --axial: %s, %s, a0 = %.6g m/s^2, %s beam\n",
               cli_heading(c, heading, sizeof heading),
               c->p.relativity ? "relativistic" : "classical", r.a0,
               mp.beam == BR_MISSION_CAPTURE ? "capture" : "constant");
        if (mp.beam == BR_MISSION_CAPTURE && r.reached_l0)
            printf("  at L0 = %s: %.6g s, %.6g c\n", cli_length(r.l0, dist, sizeof dist),
                   r.at_l0.t, r.at_l0.beta);
        if (r.laser_went_off)
            printf("  laser off after %.6g s (lab), %s: %.6g c\n", r.at_off.t,
                   cli_length(r.at_off.x, dist, sizeof dist), r.at_off.beta);
        printf("  end after %.6g s (lab), %.6g s (proper), %s: %.6g c%s\n", r.end.t, r.end.tau,
               cli_length(r.end.x, dist, sizeof dist), r.end.beta,
               r.ending == BR_MISSION_ENDED_SHORT ? " (short of the end: the speed out of reach)"
                                                  : "");
        if (!quiet) printf("wrote %s/flight.csv%s\n", run->dir, plot ? " and flight.png" : "");
    }
    return rc;
}

static const char *outcome(const struct br_flight_report *r)
{
    return r->status == BR_OK ? "end reached" : br_status_string(r->status);
}

int cmd_accelerate(int argc, char **argv)
{
    static const struct option opts[] = {
        {"to-beta", required_argument, 0, 'b'},  {"to-distance", required_argument, 0, 'x'},
        {"to-time", required_argument, 0, 't'},  {"every", required_argument, 0, 'e'},
        {"no-plot", no_argument, 0, 'N'},        {"out", required_argument, 0, 'o'},
        {"set", required_argument, 0, 's'},      {"case", required_argument, 0, 'c'},
        {"memo-numerics", no_argument, 0, 'M'},  {"format", required_argument, 0, CLI_OPT_FORMAT},
        {"name", required_argument, 0, CLI_OPT_NAME}, {"quiet", no_argument, 0, 'q'},
        {"axial", no_argument, 0, 'A'},          {"array-size", required_argument, 0, 'D'},
        {"array-shape", required_argument, 0, 'S'}, {"wavelength", required_argument, 0, 'L'},
        {"payload", required_argument, 0, 'P'},  {"sweep", required_argument, 0, 'W'},
        {"laser-off-at-time", required_argument, 0, 'T'},
        {"laser-off-at-distance", required_argument, 0, 'X'},
        {"laser-off-at-beta", required_argument, 0, 'B'},
        {"ramp", required_argument, 0, 'R'},
        {"help", no_argument, 0, 'h'},           {0, 0, 0, 0}};
    struct cli_case c = {0};
    struct br_flight_end end = {0, 0, 0};
    double every = 0;
    struct axial_options axial = {0, 0, 1.0, 0, 0, NULL};
    /* the laser's options, as --set of their parameters */
    static const char *const laser_params[] = {"laser_off_time", "laser_off_distance",
                                               "laser_off_beta", "power_ramp_time"};
    char laser_sets[4][96];
    const char *out = NULL;
    int quiet = 0, plot = 1, opt;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "s:c:o:qh", opts, NULL)) != -1) {
        int used = cli_common_option(&c, opt, optarg);
        if (used < 0) return EXIT_BAD_INPUT;
        if (used) continue;
        switch (opt) {
        case 'b':
            if (parse_positive("--to-beta", optarg, &end.beta)) return EXIT_BAD_INPUT;
            if (end.beta >= 1) {
                fprintf(stderr, "beamrider accelerate: --to-beta: a speed below 1 (a fraction "
                                "of c), got %g\n", end.beta);
                return EXIT_BAD_INPUT;
            }
            break;
        case 'x':
            if (parse_positive("--to-distance", optarg, &end.distance)) return EXIT_BAD_INPUT;
            break;
        case 't':
            if (parse_positive("--to-time", optarg, &end.time)) return EXIT_BAD_INPUT;
            break;
        case 'e':
            if (parse_positive("--every", optarg, &every)) return EXIT_BAD_INPUT;
            break;
        case 'A': axial.on = 1; break;
        case 'D':
            if (parse_positive("--array-size", optarg, &axial.array_size)) return EXIT_BAD_INPUT;
            break;
        case 'S':
            if (!strcmp(optarg, "square")) axial.alpha = 1.0;
            else if (!strcmp(optarg, "circle")) axial.alpha = 1.22;
            else {
                fprintf(stderr, "beamrider accelerate: --array-shape square or circle, got "
                                "'%s'\n", optarg);
                return EXIT_BAD_INPUT;
            }
            break;
        case 'L':
            if (parse_positive("--wavelength", optarg, &axial.wavelength)) return EXIT_BAD_INPUT;
            break;
        case 'P':
            {
                char *e;
                axial.payload = strtod(optarg, &e);
                if (e == optarg || *e || !isfinite(axial.payload) || axial.payload < 0) {
                    fprintf(stderr, "beamrider accelerate: --payload: a mass in kg of 0 or "
                                    "more, got '%s'\n", optarg);
                    return EXIT_BAD_INPUT;
                }
            }
            break;
        case 'W': axial.sweep = optarg; break;
        case 'T':
        case 'X':
        case 'B':
        case 'R': {
            const int k = opt == 'T' ? 0 : opt == 'X' ? 1 : opt == 'B' ? 2 : 3;
            static const char *const names[] = {"--laser-off-at-time", "--laser-off-at-distance",
                                                "--laser-off-at-beta", "--ramp"};
            double v;
            if (parse_positive(names[k], optarg, &v)) return EXIT_BAD_INPUT;
            if (k == 2 && v >= 1) {
                fprintf(stderr, "beamrider accelerate: --laser-off-at-beta: a speed below 1 (a "
                                "fraction of c), got %g\n", v);
                return EXIT_BAD_INPUT;
            }
            snprintf(laser_sets[k], sizeof laser_sets[k], "%s=%.60s", laser_params[k], optarg);
            if (cli_common_option(&c, 's', laser_sets[k]) < 0) return EXIT_BAD_INPUT;
            break;
        }
        case 'N': plot = 0; break;
        case 'o': out = optarg; break;
        case 'q': quiet = 1; break;
        case 'h': fputs(help, stdout), fputs(help_options, stdout); return EXIT_OK;
        default: fputs(help, stderr), fputs(help_options, stderr); return EXIT_BAD_INPUT;
        }
    }
    if (optind < argc) c.dir = argv[optind++];
    if (optind < argc || (c.dir && c.builtin)) {
        fprintf(stderr, "beamrider accelerate: give at most one CASE_DIR, or --case (see "
                        "--help)\n");
        return EXIT_BAD_INPUT;
    }
    if (!(end.beta > 0 || end.distance > 0 || end.time > 0)) end.beta = 0.2;
    if ((axial.array_size > 0 || axial.wavelength > 0 || axial.payload > 0 || axial.sweep) &&
        !axial.on) {
        fprintf(stderr, "beamrider accelerate: --array-size, --wavelength, --payload and --sweep "
                        "are the 1-D run's (--axial)\n");
        return EXIT_BAD_INPUT;
    }
    if (axial.sweep) { /* its syntax refused before anything runs */
        int which;
        double *values = NULL;
        long count;
        int src = sweep_values(axial.sweep, &which, &values, &count);
        free(values);
        if (src) return src;
    }
    c.accelerates = 1;
    int rc = cli_load(&c);
    if (rc) goto done;
    /* free flight, and relativity unless the classical run is asked for */
    c.p.frame = BR_FRAME_FREE;
    if (!cli_set_text(&c, "relativity")) c.p.relativity = 1;
    struct br_model *m = NULL;
    if ((rc = cli_model(&c, &m))) goto done;
    if (!(every > 0)) every = default_every(&end, br_model_acceleration(m));
    struct cli_run run;
    cli_run_init(&run, "accelerate", argc, argv, &c, out);
    if (axial.on) {
        struct cli_flight_rows rows = {0};
        struct cli_signals old;
        cli_signals_catch(&old, on_signal);
        rc = run_axial(&c, m, &end, &axial, &rows, &run, plot, quiet);
        cli_signals_restore(&old);
        free(rows.row);
        br_model_free(m);
        goto done;
    }
    struct cli_signals old_signals;
    cli_signals_catch(&old_signals, on_signal);
    struct cli_progress pg;
    cli_progress_start(&pg, "accelerate", quiet);
    struct cli_flight_rows rows = {0};
    struct br_flight_observer obs = {&rows, cli_flight_take, cli_hooks(&pg, &interrupted)};
    struct br_state start;
    br_state_from_initial(m, &c.p.initial, &start);
    struct br_flight_report r;
    struct br_error err = {0};
    enum br_status st = br_accelerate(m, &start, &end, every, &obs, &r, &err);
    cli_progress_end(&pg);
    if (st) {
        cli_report_input(&c, &err);
        rc = cli_exit_code(st);
        goto restore;
    }
    if (rows.failed) {
        fprintf(stderr, "beamrider accelerate: no memory for %ld rows\n", rows.n);
        rc = EXIT_FAILURE_IO;
        goto restore;
    }
    if (r.status == BR_INTERRUPTED) {
        fprintf(stderr, "beamrider accelerate: interrupted; nothing written\n");
        rc = EXIT_INTERRUPTED;
        goto restore;
    }
    const double wall = cli_now() - pg.start;
    rc = EXIT_FAILURE_IO;
    if (cli_run_start(&run)) goto restore;
    if (br_write_flight(run.out, cli_title(&c), rows.row, rows.n, plot, &obs.hooks, &err)) {
        if (err.status == BR_INTERRUPTED) {
            fprintf(stderr, "beamrider accelerate: interrupted while writing; nothing written\n");
            rc = EXIT_INTERRUPTED;
            goto finish;
        }
        cli_report(&err);
        if (!strstr(err.message, "gnuplot")) goto finish;
        plot = 0;
    }
    const struct br_flight_sample *e = &r.last;
    snprintf(run.results, sizeof run.results,
             "\"outcome\": \"%s\", \"criterion\": \"%s\", \"relativity\": %d, "
             "\"time_s\": %.10g, \"proper_time_s\": %.10g, \"distance_m\": %.10g, "
             "\"beta\": %.10g, \"peak_temperature_K\": %.8g, \"offset_max_m\": %.6g, "
             "\"tilt_max_deg\": %.6g, \"steps\": %ld, \"rows\": %ld, "
             "\"laser_off\": %d, \"off_time_s\": %.10g, \"off_distance_m\": %.10g, "
             "\"off_beta\": %.10g",
             outcome(&r), r.criterion ? r.criterion : "", c.p.relativity, e->time,
             e->proper_time, e->distance, e->beta, r.peak_temperature, r.offset_max,
             r.tilt_max * 180 / M_PI, r.steps, rows.n, r.laser_went_off, r.at_off.time,
             r.at_off.distance, r.at_off.beta);
    char status[120];
    snprintf(status, sizeof status, "%s (%s)", outcome(&r), r.criterion ? r.criterion : "");
    rc = cli_run_finish(&run, &c, cli_used(m, &c.p), status,
                        r.status == BR_OK ? EXIT_OK : cli_exit_code(r.status));
    if (rc == EXIT_OK || rc == EXIT_PHYSICAL) {
        char heading[400], dist[64];
        printf("beamrider accelerate: %s, %s, a0 = %.6g m/s^2 at the start\n",
               cli_heading(&c, heading, sizeof heading),
               c.p.relativity ? "relativistic" : "classical", br_model_acceleration(m));
        printf("  %s: %s after %.6g s (lab), %.6g s (proper), %s along the beam\n",
               outcome(&r), r.criterion ? r.criterion : "", e->time, e->proper_time,
               cli_length(e->distance, dist, sizeof dist));
        if (r.laser_went_off)
            printf("  laser off after %.6g s (lab), %s along the beam, at %.6g c; coasting "
                   "since\n", r.at_off.time, cli_length(r.at_off.distance, dist, sizeof dist),
                   r.at_off.beta);
        printf("  final speed %.6g c (gamma %.8g), thrust %.6g N\n", e->beta, e->gamma,
               e->thrust);
        if (r.peak_temperature > 0)
            printf("  hottest element %.1f K, at %.6g s, %.6g m\n", r.peak_temperature,
                   r.peak_time, r.peak_distance);
        else
            printf("  no temperature: the emissivities are 0 (--set emissivity_front=...)\n");
        printf("  %s the beam: largest offset from its axis %.4g m, largest tilt %.4g deg "
               "(%ld steps, %.2f s)\n",
               r.status == BR_FELL_OVER || r.status == BR_LEFT_BEAM ? "did not stay on"
                                                                    : "stayed on",
               r.offset_max,
               r.tilt_max * 180 / M_PI, r.steps, wall);
        if (!quiet)
            printf("wrote %s/flight.csv%s\n", run.dir, plot ? " and flight.png" : "");
    }
    goto restore;
finish:
    rc = cli_run_finish(&run, &c, NULL, NULL, rc);
restore:
    free(rows.row);
    cli_signals_restore(&old_signals);
    br_model_free(m);
done:
    cli_case_free(&c);
    return rc;
}
