/* loading cases, reporting errors, and the parameter table as text */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

int cli_parse_count(const char *cmd, const char *option, const char *arg, long lo, long hi,
                    int *out)
{
    char *end;
    errno = 0;
    long v = strtol(arg, &end, 10);
    if (end == arg || *end || errno || v < lo || v > hi) {
        fprintf(stderr, "beamrider %s: %s %s: expected a whole number from %ld to %ld\n", cmd,
                option, arg, lo, hi);
        return -1;
    }
    *out = (int)v;
    return 0;
}

/* edit distance (insertions, deletions, substitutions; '-' and '_' alike) */
static int distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 63 || lb > 63) return 99;
    int row[64];
    for (int j = 0; j <= lb; j++) row[j] = j;
    for (int i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = i;
        for (int j = 1; j <= lb; j++) {
            int same = a[i - 1] == b[j - 1] ||
                       (strchr("-_", a[i - 1]) && a[i - 1] && strchr("-_", b[j - 1]));
            int best = diag + !same;
            if (row[j] + 1 < best) best = row[j] + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            diag = row[j];
            row[j] = best;
        }
    }
    return row[lb];
}

const char *cli_nearest(const char *word, const char *const *candidates, int n)
{
    const char *best = NULL;
    int bd = 99, limit = (int)strlen(word) / 3 > 2 ? (int)strlen(word) / 3 : 2;
    for (int i = 0; i < n; i++) {
        int d = distance(word, candidates[i]);
        if (d < bd) {
            bd = d;
            best = candidates[i];
        }
    }
    return bd <= limit ? best : NULL;
}

/* the parameter name nearest to a misspelt one */
static const char *nearest_param(const char *name)
{
    const char *names[256];
    int n = 0;
    for (int i = 0; i < br_param_count() && n < 256; i++) names[n++] = br_param_at(i)->name;
    return cli_nearest(name, names, n);
}

static int count_names(const char *const *names)
{
    int n = 0;
    while (names[n]) n++;
    return n;
}

int cli_common_option(struct cli_case *c, int opt, const char *arg)
{
    switch (opt) {
    case 's':
        if (c->nsets == CLI_MAX_SETS) {
            fprintf(stderr, "beamrider: too many --set options (at most %d)\n", CLI_MAX_SETS);
            return -1;
        }
        c->sets[c->nsets++] = arg;
        return 1;
    case 'c':
        c->builtin = arg;
        return 1;
    case 'M':
        c->memo_numerics = 1;
        return 1;
    case CLI_OPT_NAME:
        c->name = arg;
        return 1;
    case CLI_OPT_FORMAT: {
        struct br_error err = {0};
        if (br_formats_check(arg, &err)) {
            fprintf(stderr, "beamrider: %s: %s\n", err.field, err.message);
            return -1;
        }
        c->formats = arg;
        return 1;
    }
    default: return 0;
    }
}

/* s with the bytes a terminal would act on (control bytes, DEL) as \xNN: a path or a name
 * may come from a file (a run record's command line) */
static const char *shown(const char *s, char *out, size_t size)
{
    size_t o = 0;
    for (; *s && o + 5 < size; s++) {
        unsigned char c = (unsigned char)*s;
        if (c < 0x20 || c == 0x7f) o += (size_t)snprintf(out + o, size - o, "\\x%02x", c);
        else out[o++] = (char)c;
    }
    out[o] = '\0';
    return out;
}

void cli_report(const struct br_error *err)
{
    char file[4200], field[300], message[2100];
    shown(err->file, file, sizeof file);
    shown(err->field, field, sizeof field);
    shown(err->message, message, sizeof message);
    if (err->file[0] && err->line > 0)
        fprintf(stderr, "beamrider: %s:%d: %s: %s\n", file, err->line, field, message);
    else if (err->file[0])
        fprintf(stderr, "beamrider: %s: %s: %s\n", file, field, message);
    else if (err->field[0])
        fprintf(stderr, "beamrider: %s: %s\n", field, message);
    else
        fprintf(stderr, "beamrider: %s\n", message);
}

int cli_exit_code(enum br_status s)
{
    switch (s) {
    case BR_OK: return EXIT_OK;
    case BR_ERR_INPUT:
    case BR_ERR_CANNOT_LEVITATE:
    case BR_ERR_UNSUPPORTED: return EXIT_BAD_INPUT;
    case BR_FELL_OVER:
    case BR_LEFT_BEAM:
    case BR_DIVERGED:
    case BR_MULTIPLE_REFLECTION:
    case BR_OUT_OF_RANGE:
    case BR_OVERHEATED:
    case BR_STALLED: return EXIT_PHYSICAL;
    case BR_INTERRUPTED: return EXIT_INTERRUPTED;
    default: return EXIT_FAILURE_IO;
    }
}

/* errors about inputs that --set may have changed say so */
void cli_report_input(const struct cli_case *c, struct br_error *err)
{
    br_provenance_locate(c->pv, err);
    cli_report(err);
    if (c->nsets > 0) {
        fprintf(stderr, "beamrider: (inputs changed by");
        char set[2200];
        for (int i = 0; i < c->nsets; i++)
            fprintf(stderr, " --set %s", shown(c->sets[i], set, sizeof set));
        fprintf(stderr, ")\n");
    }
}

/* the characters a directory name keeps; the others become '_' */
static void slug_of(const char *text, char *out, size_t size)
{
    size_t k = 0;
    for (const char *t = text; *t && k + 1 < size; t++) {
        int keep = (*t >= 'a' && *t <= 'z') || (*t >= 'A' && *t <= 'Z') ||
                   (*t >= '0' && *t <= '9') || strchr("._=-+", *t);
        char ch = keep ? *t : '_';
        if (ch == '_' && k > 0 && out[k - 1] == '_') continue;
        out[k++] = ch;
    }
    while (k > 0 && out[k - 1] == '_') k--;
    out[k] = '\0';
}

/* a --set that changes the design or its start, not how long or how finely it runs */
static int design_change(const char *set)
{
    static const char *const run_only[] = {"final_time", "output_dt", "step", NULL};
    char name[128];
    snprintf(name, sizeof name, "%.*s", (int)strcspn(set, "="), set);
    for (int i = 0; run_only[i]; i++)
        if (!strcmp(name, run_only[i])) return 0;
    return br_case_holds(name) && strcmp(name, "name");
}

static void make_label(struct cli_case *c);

static void make_title(struct cli_case *c)
{
    c->slug[0] = '\0';
    if (c->p.name[0]) {
        snprintf(c->title, sizeof c->title, "%s", c->p.name);
        slug_of(c->p.name, c->slug, sizeof c->slug);
        return;
    }
    /* the case, and what was changed from it */
    const char *base = cli_case_name(c);
    size_t used = (size_t)snprintf(c->title, sizeof c->title, "%s", base);
    char changes[200] = "";
    size_t n = 0;
    for (int i = 0; i < c->nsets; i++) {
        if (!strncmp(c->sets[i], "name=", 5)) continue;
        if (used < sizeof c->title)
            used += (size_t)snprintf(c->title + used, sizeof c->title - used, "%s%s",
                                     used == strlen(base) ? " with " : ", ", c->sets[i]);
        if (design_change(c->sets[i]) && n < sizeof changes)
            n += (size_t)snprintf(changes + n, sizeof changes - n, "-%s", c->sets[i]);
    }
    if (used >= sizeof c->title) /* (cut short: say so) */
        memcpy(c->title + sizeof c->title - 4, "...", 4);
    if (n) {
        char whole[400];
        snprintf(whole, sizeof whole, "%s%s", c->dir ? "" : base, changes);
        slug_of(whole, c->slug, sizeof c->slug);
    }
}

const char *cli_title(const struct cli_case *c)
{
    return c->title[0] ? c->title : cli_case_name(c);
}

const char *cli_heading(const struct cli_case *c, char *buf, size_t size)
{
    const char *kind = c->dir ? "case" : "built-in case";
    if (c->p.name[0]) snprintf(buf, size, "%s (%s %s)", c->p.name, kind, cli_case_name(c));
    else snprintf(buf, size, "%s %s", kind, cli_title(c));
    return buf;
}

int cli_load(struct cli_case *c)
{
    struct br_error err = {0};
    enum br_status s;
    struct stat st;
    if (c->dir && stat(c->dir, &st) != 0 && br_case_description(c->dir)) {
        fprintf(stderr,
                "beamrider: %s: no such case directory; did you mean the built-in case "
                "'--case %s'?\n",
                c->dir, c->dir);
        return EXIT_BAD_INPUT;
    }
    if (c->builtin && !br_case_description(c->builtin)) {
        const char *near = cli_nearest(c->builtin, br_case_names, count_names(br_case_names));
        fprintf(stderr, "beamrider: --case %s: no such built-in case", c->builtin);
        if (near) fprintf(stderr, "; did you mean '%s'?", near);
        fprintf(stderr, " (known: ");
        for (int i = 0; br_case_names[i]; i++)
            fprintf(stderr, "%s%s", i ? ", " : "", br_case_names[i]);
        fprintf(stderr, ")\n");
        return EXIT_BAD_INPUT;
    }
    if (c->dir) {
        s = br_provenance_create(&c->pv, &err);
        if (!s) s = br_case_read(c->dir, &c->p, c->pv, &err);
        if (s) {
            cli_report(&err);
            return cli_exit_code(s);
        }
    } else {
        s = br_params_case(c->builtin ? c->builtin : br_default_case(), &c->p, &err);
        if (s) {
            cli_report(&err);
            return EXIT_BAD_INPUT;
        }
    }
    if (c->memo_numerics) br_params_use_memo_numerics(&c->p);
    for (int i = 0; i < c->nsets; i++) {
        char name[128];
        const char *eq = strchr(c->sets[i], '=');
        size_t n = eq ? (size_t)(eq - c->sets[i]) : 0;
        if (!eq || n == 0 || n >= sizeof name) {
            char set[2200];
            fprintf(stderr, "beamrider: --set %s: expected NAME=VALUE\n",
                    shown(c->sets[i], set, sizeof set));
            return EXIT_BAD_INPUT;
        }
        memcpy(name, c->sets[i], n);
        name[n] = '\0';
        s = br_params_set(&c->p, name, eq + 1, &err);
        if (s) {
            /* a --set may come from a run record: no byte of it reaches the terminal raw */
            char set[2200], why[1100];
            fprintf(stderr, "beamrider: --set %s: %s\n", shown(c->sets[i], set, sizeof set),
                    shown(err.message, why, sizeof why));
            const char *near = br_param_find(name) ? NULL : nearest_param(name);
            if (near) fprintf(stderr, "beamrider: did you mean '%s'?\n", near);
            if (!br_param_find(name)) fprintf(stderr, "beamrider: see 'beamrider help params'\n");
            return EXIT_BAD_INPUT;
        }
    }
    if (c->name) {
        s = br_params_set(&c->p, "name", c->name, &err);
        if (s) {
            fprintf(stderr, "beamrider: --name: %s\n", err.message);
            return EXIT_BAD_INPUT;
        }
    }
    make_label(c);
    make_title(c);
    /* a value the parameter cannot take says so first; then one that does nothing in this run
     * is refused, not silently ignored */
    s = br_params_check(&c->p, &err);
    if (s) {
        cli_report_input(c, &err);
        return cli_exit_code(s);
    }
    for (int i = 0; i < c->nsets; i++) {
        char name[128], why[400];
        size_t n = strcspn(c->sets[i], "=");
        snprintf(name, sizeof name, "%.*s", (int)n, c->sets[i]);
        /* (the laser's limits and ramp act in the acceleration run alone) */
        const int laser = !strncmp(name, "laser_off_", 10) || !strncmp(name, "power_ramp", 10);
        if (laser && !c->accelerates && c->p.frame == BR_FRAME_FREE)
            snprintf(why, sizeof why, "the acceleration run's laser (beamrider accelerate); "
                                      "this command's beam stays on at its power");
        if ((laser && !c->accelerates && c->p.frame == BR_FRAME_FREE) ||
            br_param_no_effect(&c->p, name, why, sizeof why)) {
            char set[300];
            fprintf(stderr, "beamrider: --set %s has no effect: it sets %s\n",
                    shown(name, set, sizeof set), why);
            return EXIT_BAD_INPUT;
        }
    }
    /* jitter asked for without its RMS: a zero RMS is the steady beam, said so */
    int jitter_set = 0;
    for (int i = 0; i < c->nsets; i++)
        jitter_set |= !strncmp(c->sets[i], "jitter", 6);
    if (jitter_set && c->p.jitter != BR_JITTER_NONE && c->p.jitter_rms == 0)
        fprintf(stderr,
                "beamrider: warning: jitter=%s with jitter_rms = 0 does not move the "
                "beam (a zero RMS is no jitter); set jitter_rms for a jittered beam\n",
                c->p.jitter == BR_JITTER_OU ? "ou" : "sine");
    return EXIT_OK;
}

int cli_model(struct cli_case *c, struct br_model **m)
{
    struct br_error err = {0};
    enum br_status s = br_model_create(&c->p, m, &err);
    if (s) {
        cli_report_input(c, &err);
        return cli_exit_code(s);
    }
    return EXIT_OK;
}

const char *cli_case_name(const struct cli_case *c)
{
    if (c->label[0]) return c->label;
    return c->dir ? c->dir : (c->builtin ? c->builtin : br_default_case());
}

/* the last name of a directory's path, trailing slashes aside (1); "." and ".." as the folder
 * they stand for (2; 0 when that cannot be resolved) */
static int folder_name(const char *dir, char *out, size_t size)
{
    char copy[1024];
    snprintf(copy, sizeof copy, "%s", dir);
    size_t n = strlen(copy);
    while (n > 1 && copy[n - 1] == '/') copy[--n] = '\0';
    const char *base = strrchr(copy, '/');
    base = base ? base + 1 : copy;
    if (strcmp(base, ".") && strcmp(base, "..")) {
        snprintf(out, size, "%s", base);
        return 1;
    }
    char *real = realpath(dir, NULL);
    if (!real) return 0;
    const char *b = strrchr(real, '/');
    snprintf(out, size, "%s", b && b[1] ? b + 1 : real);
    free(real);
    return 2;
}

/* a directory typed as ".", "..", or ending in one of them, is titled by its folder's own name */
static void make_label(struct cli_case *c)
{
    c->label[0] = '\0';
    char name[256];
    if (c->dir && folder_name(c->dir, name, sizeof name) == 2)
        snprintf(c->label, sizeof c->label, "%s", name);
}

void cli_case_free(struct cli_case *c)
{
    br_provenance_free(c->pv);
    c->pv = NULL;
}

const char *cli_set_text(const struct cli_case *c, const char *name)
{
    const char *text = NULL;
    size_t n = strlen(name);
    for (int i = 0; c && i < c->nsets; i++)
        if (!strncmp(c->sets[i], name, n) && c->sets[i][n] == '=') text = c->sets[i] + n + 1;
    return text;
}

int cli_format_given(const struct cli_case *c, const char *name, double value, char *buf,
                     size_t size)
{
    const char *text = cli_set_text(c, name);
    const struct br_param_info *info = br_param_find(name);
    if (!text || !info) return 0;
    char *end;
    strtod(text, &end);
    while (*end == ' ') end++;
    double factor;
    if (end == text || !*end || !strcmp(end, info->unit) ||
        !br_unit_factor(info->unit, end, &factor))
        return 0;
    snprintf(buf, size, "%.6g %s", value / factor, end);
    return 1;
}

void cli_echo_params(FILE *fp, const struct br_params *p, int all, const struct cli_case *c)
{
    for (int i = 0; i < br_param_count(); i++) {
        const struct br_param_info *info = br_param_at(i);
        /* the beam, optics and frame beyond the memo only when they say something */
        if (!all && info->case_group && strcmp(info->name, "power") &&
            br_params_is_default(p, info->name))
            continue;
        if (!all && br_param_is_component(info->name)) continue; /* help params lists them */
        char value[BR_PATH_MAX + 8], given[64];
        br_params_format(p, info->name, value, sizeof value);
        double v;
        /* a value given with a unit echoes in it too */
        if (!br_params_get_value(p, info->name, &v, NULL) &&
            cli_format_given(c, info->name, v, given, sizeof given))
            fprintf(fp, "  %-16s = %-14s %-7s %s (given as %s)\n", info->name, value, info->unit,
                    info->help, given);
        else
            fprintf(fp, "  %-16s = %-14s %-7s %s\n", info->name, value, info->unit, info->help);
    }
}

void cli_echo_joints(FILE *fp, const struct br_model *m)
{
    const struct br_params *p = br_model_params(m);
    if (p->mast == BR_MAST_NONE) { /* nothing to hinge or slide */
        fprintf(fp, "  no mast: no hinge, no slider\n");
        return;
    }
    for (int j = 0; j < 3; j++) {
        double k, c;
        br_model_joint_constants(m, j, &k, &c);
        int locked = j < 2 ? p->hinge_locked[j] : p->slider_locked;
        if (j < 2)
            fprintf(fp, "  hinge axis %d: %s, k = %.4e N m/rad, c = %.4e N m s/rad "
                        "(%g Hz, damping ratio %g)\n",
                    j + 1, locked ? "locked" : "free", k, c, p->hinge_freq_hz[j],
                    p->hinge_damping_ratio[j]);
        else
            fprintf(fp, "  slider: %s, k = %.4e N/m, c = %.4e N s/m (%g Hz, damping ratio %g)\n",
                    locked ? "locked" : "free", k, c, p->slider_freq_hz, p->slider_damping_ratio);
    }
}

void cli_help_params(FILE *fp)
{
    struct br_params p = br_params_default();
    fprintf(fp, "Parameters for --set NAME=VALUE. Defaults: the memo's P* configuration; the\n"
                "built-in fig18 case (what simulate runs without a case) differs in power_index\n"
                "= 2.3, x0 = 0.04 and y0 = 0.02.\n\n");
    fprintf(fp, "  %-16s   %-14s %-7s %s\n", "name", "default", "unit", "meaning");
    cli_echo_params(fp, &p, 1, NULL);
}

void cli_echo_beam(FILE *fp, const struct br_model *m)
{
    const struct br_params *p = br_model_params(m);
    int memo = !strcmp(p->beam, "cosn") && p->frame == BR_FRAME_LEVITATION;
    if (memo && !br_model_time_varying(m)) return;
    const char *family = br_beam_family(p->beam);
    fprintf(fp, "  beam %s (%s)%s", p->beam,
            family && !strcmp(family, "point") ? "point source" : family ? family : "?",
            br_model_time_varying(m) ? ", varying in time" : "");
    if (p->frame == BR_FRAME_FREE) {
        double a0 = br_model_acceleration(m);
        fprintf(fp, "; free flight: a0 = %.6g m/s^2 (%.4g g), the co-accelerating frame's "
                    "pseudo-gravity",
                a0, a0 / 9.80665);
    }
    fputc('\n', fp);
}

void cli_help_beams(FILE *fp)
{
    fprintf(fp, "Beams for --set beam=NAME (docs/beams.md). Point sources fall off as 1/s^2 from\n"
                "the source (distance, source_x, source_y); collimated beams travel along +Z\n"
                "with no fall-off, their axis through (beam_x, beam_y, 0); propagating beams\n"
                "spread from their source as they diffract (the source as a point source's).\n"
                "Every beam takes beam_x, beam_y, beam_tilt_x, beam_tilt_y, power modulation\n"
                "and jitter.\n\n");
    for (int i = 0; i < br_beam_count(); i++)
        fprintf(fp, "  %-20s %-11s %s\n", br_beam_name(i), br_beam_family(br_beam_name(i)),
                br_beam_description(i));
    fprintf(fp, "\nframe=free (free flight) needs a collimated or a propagating beam and the\n"
                "power (power=MW). A propagating beam is for the acceleration run (beamrider\n"
                "accelerate moves the sail along it); simulate and linearize take it where the\n"
                "sail starts.\n"
                "The array beam is a far field: it holds beyond d^2 / wavelength from the array\n"
                "(array_diameter d); a sail takes all of an array's power out to about\n"
                "d D / (2.44 wavelength) (D its span: the capture beam's L0).\n");
}

void cli_help_shapes(FILE *fp)
{
    fprintf(fp, "Reflector shapes for --set shape=NAME (docs/shapes.md), over the base of semi-axes\n"
                "a, b (span sets both; every kind but polynomial needs a = b; a mesh's base is\n"
                "its extent). Concave kinds open toward the beam like the memo's cone.\n\n");
    for (int i = 0; i < br_shape_count(); i++)
        fprintf(fp, "  %-12s %s\n", br_shape_name(i), br_shape_description(i));
}

/* rows of the parameter table by name, as help params prints them */
static void echo_rows(FILE *fp, const char *const *names)
{
    struct br_params p = br_params_default();
    for (int i = 0; names[i]; i++) {
        const struct br_param_info *info = br_param_find(names[i]);
        if (!info) continue;
        char value[BR_PATH_MAX + 8];
        br_params_format(&p, info->name, value, sizeof value);
        fprintf(fp, "  %-16s = %-14s %-7s %s\n", info->name, value, info->unit, info->help);
    }
}

void cli_help_optics(FILE *fp)
{
    static const char *const names[] = {"optics", "reflectivity", "diffuse", "transmittance",
                                        "emissivity_front", "emissivity_back", "bounces",
                                        "optics_table", "wavelength", "film_stack",
                                        "film_substrate", "film_polarisation",
                                        "grating_orders", "grating_period", "grating_grooves",
                                        "grating_taper", "grating_table", "force_table",
                                        NULL};
    fprintf(fp, "The reflector's optics for --set (docs/beams.md, optics). An optics kind\n"
                "(optics=NAME) gives each element's answer to the light it intercepts. The film:\n"
                "light striking an element is reflected specularly (rho_s), diffusely (rho_d,\n"
                "Lambertian), transmitted (tau) or absorbed (1 - rho_s - rho_d - tau); an emissivity\n"
                "re-emits the absorbed power thermally; bounces > 1 traces the specular rays that\n"
                "strike the reflector again. The memo's reflector is a perfect mirror with a single\n"
                "bounce. The thin film answers each element from a stack of layers (film_stack)\n"
                "on a substrate by the transfer-matrix method at the wavelength. The grating\n"
                "sends the light into diffraction orders (grating_orders) by the grating\n"
                "equation, and so pushes along the surface too; the force table reads such a\n"
                "surface's force against the incidence angle from a file (force_table). A program\n"
                "using the library can add kinds (br_optics_kind_register).\n\n");
    for (int i = 0; i < br_optics_count(); i++)
        fprintf(fp, "  %-12s %s\n", br_optics_name(i), br_optics_description(i));
    fprintf(fp, "\n");
    echo_rows(fp, names);
}

void cli_help_cases(FILE *fp)
{
    fprintf(fp, "Built-in cases for --case NAME ('beamrider init DIR --case NAME' writes one as\n"
                "case files); without --case and CASE_DIR the commands run fig18.\n\n");
    for (int i = 0; br_case_names[i]; i++)
        fprintf(fp, "  %-18s %s\n", br_case_names[i], br_case_description(br_case_names[i]));
}

void cli_help_units(FILE *fp)
{
    fprintf(fp,
            "Values are in the unit 'beamrider help params' names. A number may carry a unit\n"
            "suffix instead, converted to it (--set, Python's Params, the case files' groups\n"
            "beyond the memo's):\n"
            "  power       W, kW, MW (the table's), GW, TW             power=20GW\n"
            "  spin        deg/s (the table's), rad/s, rev/s, Hz, rpm  spin=120Hz, spin=1300rev/s\n"
            "  lengths (m) m, cm, mm, um, nm, km                   span=22cm, wavelength=1064nm\n"
            "  times (s)   s, ms, min, h                                final_time=2min\n"
            "  angles (deg) deg, rad                                    roll0=0.01rad\n"
            "  frequencies (Hz) Hz, kHz, mHz                            hinge_freq=8mHz\n"
            "simulate echoes a value given with a unit in that unit too.\n");
}

int cli_mkdirs(const char *dir)
{
    char path[1024];
    if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path) {
        fprintf(stderr, "beamrider: %s: path too long\n", dir);
        return -1;
    }
    for (char *s = path + 1;; s++) {
        if (*s == '/' || *s == '\0') {
            char keep = *s;
            *s = '\0';
            if (mkdir(path, 0777) != 0 && errno != EEXIST) {
                fprintf(stderr, "beamrider: cannot create %s: %s\n", path, strerror(errno));
                return -1;
            }
            *s = keep;
            if (!keep) break;
        }
    }
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "beamrider: %s is not a directory\n", dir);
        return -1;
    }
    return 0;
}

static double epoch_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* 1 when dir is one of the repository's examples: its file .example names it (a copy under
 * another name is the user's own case) */
static int is_example(const char *dir, char *name, size_t size)
{
    char path[1100], word[256] = "";
    snprintf(path, sizeof path, "%s/.example", dir);
    FILE *fp = fopen(path, "r");
    if (!fp) return 0;
    int got = fscanf(fp, "%255s", word) == 1;
    fclose(fp);
    char base[256]; /* (run from inside the example: its folder's own name) */
    if (!got || !folder_name(dir, base, sizeof base) || strcmp(base, word)) return 0;
    snprintf(name, size, "%s", word);
    return 1;
}

void cli_run_init(struct cli_run *r, const char *command, int argc, char **argv,
                  const struct cli_case *c, const char *out)
{
    memset(r, 0, sizeof *r);
    r->command = command;
    r->argc = argc;
    r->argv = argv;
    r->start = epoch_now();
    r->formats = c->formats;
    char example[256];
    if (out) snprintf(r->dir, sizeof r->dir, "%s", out);
    else if (c->dir && is_example(c->dir, example, sizeof example))
        /* the repository's examples stay as they are: their results go to a fresh folder */
        snprintf(r->dir, sizeof r->dir, "beamrider-out/%s-%s", command,
                 c->slug[0] ? c->slug : example);
    else if (c->dir) snprintf(r->dir, sizeof r->dir, "%s", c->dir);
    else /* a design's own directory: its name, or the case and what changed */
        snprintf(r->dir, sizeof r->dir, "beamrider-out/%s-%s", command,
                 c->slug[0] ? c->slug : c->builtin ? c->builtin : br_default_case());
    r->out = r->dir;
}

int cli_run_start(struct cli_run *r)
{
    if (cli_mkdirs(r->dir)) return -1;
    br_output_dir_clean(r->dir);
    struct br_error err = {0};
    if (br_stage_open(r->dir, &r->stage, &err)) {
        cli_report(&err);
        return -1;
    }
    r->out = br_stage_path(r->stage);
    return 0;
}

const struct br_params *cli_used(const struct br_model *m, struct br_params *buf)
{
    *buf = *br_model_params(m);
    br_model_bounds(m, &buf->bound_radius, &buf->bound_height, NULL);
    return buf;
}

int cli_run_finish(struct cli_run *r, const struct cli_case *c, const struct br_params *used,
                   const char *status, int exit_code)
{
    if (!r->stage) return exit_code;
    struct br_run_info info = {r->command, r->argc, r->argv, NULL,        used, status,
                               exit_code,  r->start, epoch_now(), r->results};
    if (c) { /* a command without a case (overlay) records none */
        info.case_name = cli_case_name(c);
        if (!used) info.params = &c->p;
    }
    struct br_error err = {0};
    /* the figures again as vector files, when --format asks for them */
    if (status && r->formats && br_draw_formats(r->out, r->formats, NULL, &err))
        fprintf(stderr, "beamrider: warning: %s\n", err.message);
    if (status && br_stage_publish(r->stage, &info, &err)) {
        cli_report(&err);
        exit_code = EXIT_FAILURE_IO;
    }
    br_stage_free(r->stage);
    r->stage = NULL;
    r->out = r->dir;
    return exit_code;
}

const char *cli_length(double metres, char *buf, size_t size)
{
    const double a = fabs(metres);
    if (a >= 1.0 || a == 0) snprintf(buf, size, "%.3g m", metres);
    else if (a >= 0.01) snprintf(buf, size, "%.3g cm", metres * 100);
    else if (a >= 1e-5) snprintf(buf, size, "%.3g mm", metres * 1e3);
    else snprintf(buf, size, "%.3g um", metres * 1e6);
    return buf;
}

double cli_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void cli_stable_ranges(const struct br_sweep_point *pt, int n, int floquet, char *out, size_t size)
{
    int count = br_sweep_stable_ranges(pt, n, floquet, NULL, 0);
    double(*ranges)[2] = malloc(sizeof *ranges * (size_t)(count ? count : 1));
    if (ranges) br_sweep_stable_ranges(pt, n, floquet, ranges, count);
    size_t used = 0;
    out[0] = '\0';
    for (int k = 0; ranges && k < count; k++)
        /* (past the end of `out` no pointer is formed: the text is only counted) */
        used += (size_t)snprintf(used < size ? out + used : NULL, used < size ? size - used : 0,
                                 "%s%.6g to %.6g", used ? ", " : "", ranges[k][0], ranges[k][1]);
    if (!used) snprintf(out, size, "none");
    free(ranges);
}

void cli_progress_start(struct cli_progress *pg, const char *what, int quiet)
{
    pg->what = what;
    pg->start = pg->last = cli_now();
    pg->quiet = quiet;
    pg->shown = 0;
    pg->tty = isatty(STDERR_FILENO);
}

static void progress_show(void *ctx, const char *unit, double done, double total)
{
    struct cli_progress *pg = ctx;
    const char *what = pg->what;
    /* on a terminal one line rewritten twice a second; in a log a line every ten seconds */
    double now = cli_now(), elapsed = now - pg->start;
    int last = total > 0 && done >= total;
    if (pg->quiet || elapsed < 1.0 || (now - pg->last < (pg->tty ? 0.5 : 10.0) && !last)) return;
    if (last && !pg->tty && !pg->shown) return; /* (finished before the first line was due) */
    pg->last = now;
    pg->shown = 1;
    char line[256];
    if (total > 0) /* a known total */
        snprintf(line, sizeof line, "%s: %.6g of %.6g %s (%3.0f%%), %.0f s", what, done, total,
                 unit, 100.0 * done / total, elapsed);
    else
        snprintf(line, sizeof line, "%s: %.6g %s, %.0f s", what, done, unit, elapsed);
    if (total > 0 && done > 0 && done < total) {
        size_t n = strlen(line);
        snprintf(line + n, sizeof line - n, ", about %.0f s left", elapsed * (total - done) / done);
    }
    if (pg->tty) fprintf(stderr, "\r%s   ", line);
    else fprintf(stderr, "%s\n", line);
}

void cli_progress_end(struct cli_progress *pg)
{
    if (pg->shown && pg->tty) fputc('\n', stderr);
    pg->shown = 0;
}

static void warn(void *ctx, const char *message)
{
    struct cli_progress *pg = ctx;
    if (pg->shown && pg->tty) fputc('\n', stderr); /* off the progress line */
    pg->shown = 0;
    fprintf(stderr, "beamrider: warning: %s\n", message);
}

struct br_hooks cli_hooks(struct cli_progress *pg, const volatile sig_atomic_t *cancel)
{
    return (struct br_hooks){pg, progress_show, warn, cancel};
}

void cli_bounce_share(FILE *fp, const char *where, double share, int bounces)
{
    const char *verdict = br_bounce_share_verdict(share, bounces);
    if (!strcmp(verdict, "none")) {
        fprintf(fp, "multiple reflections at %s: none - every reflected ray escapes\n", where);
        return;
    }
    fprintf(fp, "multiple reflections at %s: %.3g%% of the reflected power strikes the reflector "
                "again - ",
            where, 100.0 * share);
    if (!strcmp(verdict, "traced"))
        fprintf(fp, "traced (bounces = %d)\n", bounces);
    else if (!strcmp(verdict, "negligible"))
        fprintf(fp, "negligible: the single-bounce model lets it escape, the force off by less "
                    "than 0.1%%\n");
    else if (!strcmp(verdict, "small"))
        fprintf(fp, "small: the single-bounce model lets it escape, the force off by up to about "
                    "that share (--set bounces=2 traces it)\n");
    else
        fprintf(fp, "WARNING, SIGNIFICANT: the single-bounce model lets it escape and the "
                    "verdict rests on a force that misses it; --set bounces=2 (or more) traces "
                    "it\n");
}

void cli_bounce_report(FILE *fp, const struct br_sim_report *r, int bounces)
{
    const char *verdict = br_sim_bounce_verdict(r, bounces);
    if (!verdict) return;
    if (!strcmp(verdict, "none")) {
        fprintf(fp, "multiple reflections: none - every reflected ray escapes (%ld checks)\n",
                r->bounce_checks);
        return;
    }
    double most = 100.0 * r->bounce_fraction_max, mean = 100.0 * r->bounce_fraction_mean;
    fprintf(fp,
            "multiple reflections: up to %.3g%% of the reflected power (at most %d elements) "
            "strikes the reflector again, %.3g%% on average over %ld checks (%ld with hits; first "
            "at t = %.6g s, element %d)\n",
            most, r->bounce_elements_max, mean, r->bounce_checks, r->bounce_checks_hit,
            r->first_violation_t, r->first_violation_element);
    if (!strcmp(verdict, "traced"))
        fprintf(fp, "multiple reflections: traced - the force includes up to %d hits of every "
                    "ray that strikes again (bounces = %d)\n",
                bounces, bounces);
    else if (!strcmp(verdict, "negligible"))
        fprintf(fp, "multiple reflections: negligible - the single-bounce model treats that power "
                    "as escaping, so the radiation force is off by less than 0.1%%\n");
    else if (!strcmp(verdict, "small"))
        fprintf(fp, "multiple reflections: small - the single-bounce model treats that power as "
                    "escaping, so the radiation force is off by up to about that share (--set "
                    "bounces=2 traces it)\n");
    else
        fprintf(fp, "multiple reflections: SIGNIFICANT - the single-bounce model misses %.3g%% "
                    "of the reflected power at times; --set bounces=2 (or more) traces it "
                    "(--stop-on-bounce ends a run at the first hit)\n",
                most);
}

void cli_signals_catch(struct cli_signals *old, void (*handler)(int))
{
    struct sigaction sa = {0};
    sa.sa_handler = handler;
    sigaction(SIGINT, &sa, &old->sigint);
    sigaction(SIGTERM, &sa, &old->sigterm);
}

void cli_signals_restore(const struct cli_signals *old)
{
    sigaction(SIGINT, &old->sigint, NULL);
    sigaction(SIGTERM, &old->sigterm, NULL);
}

struct br_flight_row *cli_flight_row_add(struct cli_flight_rows *r)
{
    if (r->n == r->cap) {
        long cap = r->cap ? 2 * r->cap : 1024;
        struct br_flight_row *grown = realloc(r->row, (size_t)cap * sizeof *grown);
        if (!grown) {
            r->failed = 1;
            return NULL;
        }
        r->row = grown;
        r->cap = cap;
    }
    struct br_flight_row *w = &r->row[r->n++];
    memset(w, 0, sizeof *w);
    return w;
}

int cli_flight_take(void *ctx, const struct br_model *m, const struct br_flight_sample *s)
{
    (void)m;
    struct br_flight_row *w = cli_flight_row_add(ctx);
    if (!w) return 1;
    w->sample = *s;
    w->sample.state = NULL;
    for (int k = 0; k < 2; k++) {
        w->position[k] = s->state->x[BR_X_POS + k];
        w->velocity[k] = s->state->x[BR_X_VEL + k];
    }
    return 0;
}
