/* loading cases, reporting errors, and the parameter table as text */
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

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
    default: return 0;
    }
}

void cli_report(const struct br_error *err)
{
    if (err->file[0] && err->line > 0)
        fprintf(stderr, "beamrider: %s:%d: %s: %s\n", err->file, err->line, err->field,
                err->message);
    else if (err->file[0])
        fprintf(stderr, "beamrider: %s: %s: %s\n", err->file, err->field, err->message);
    else if (err->field[0])
        fprintf(stderr, "beamrider: %s: %s\n", err->field, err->message);
    else
        fprintf(stderr, "beamrider: %s\n", err->message);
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
    case BR_MULTIPLE_REFLECTION: return EXIT_PHYSICAL;
    case BR_INTERRUPTED: return EXIT_INTERRUPTED;
    default: return EXIT_FAILURE_IO;
    }
}

/* errors about inputs that --set may have changed say so */
static void report_input(const struct cli_case *c, struct br_error *err)
{
    br_provenance_locate(c->pv, err);
    cli_report(err);
    if (c->nsets > 0) {
        fprintf(stderr, "beamrider: (inputs changed by");
        for (int i = 0; i < c->nsets; i++) fprintf(stderr, " --set %s", c->sets[i]);
        fprintf(stderr, ")\n");
    }
}

int cli_load(struct cli_case *c)
{
    struct br_error err = {0};
    enum br_status s;
    if (c->dir) {
        c->pv = br_provenance_create();
        s = br_case_read(c->dir, &c->p, c->pv, &err);
        if (s) {
            cli_report(&err);
            return cli_exit_code(s);
        }
    } else {
        s = br_params_case(c->builtin ? c->builtin : "fig18", &c->p, &err);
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
            fprintf(stderr, "beamrider: --set %s: expected NAME=VALUE\n", c->sets[i]);
            return EXIT_BAD_INPUT;
        }
        memcpy(name, c->sets[i], n);
        name[n] = '\0';
        s = br_params_set(&c->p, name, eq + 1, &err);
        if (s) {
            fprintf(stderr, "beamrider: --set %s: %s\n", c->sets[i], err.message);
            if (!br_param_find(name)) fprintf(stderr, "beamrider: see 'beamrider help params'\n");
            return EXIT_BAD_INPUT;
        }
    }
    s = br_params_check(&c->p, &err);
    if (s) {
        report_input(c, &err);
        return cli_exit_code(s);
    }
    return EXIT_OK;
}

int cli_model(struct cli_case *c, struct br_model **m)
{
    struct br_error err = {0};
    enum br_status s = br_model_create(&c->p, m, &err);
    if (s) {
        report_input(c, &err);
        return cli_exit_code(s);
    }
    return EXIT_OK;
}

void cli_case_free(struct cli_case *c)
{
    br_provenance_free(c->pv);
    c->pv = NULL;
}

void cli_echo_params(FILE *fp, const struct br_params *p)
{
    for (int i = 0; i < br_param_count(); i++) {
        const struct br_param_info *info = br_param_at(i);
        char value[64];
        br_params_format(p, info->name, value, sizeof value);
        fprintf(fp, "  %-16s = %-14s %-7s %s\n", info->name, value, info->unit, info->help);
    }
}

void cli_echo_joints(FILE *fp, const struct br_model *m)
{
    const struct br_params *p = br_model_params(m);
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
    cli_echo_params(fp, &p);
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

double cli_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void cli_stable_ranges(const struct br_sweep_point *pt, int n, int floquet, char *out, size_t size)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < n; i++) {
        int j = i;
        /* without spin the two tests agree: points with no Floquet result use the eigenvalues */
        while (j < n && pt[j].status == BR_OK &&
               (floquet && pt[j].has_floquet ? pt[j].floquet.verdict : pt[j].eig.verdict) !=
                   BR_UNSTABLE)
            j++;
        if (j == i) continue;
        used += (size_t)snprintf(out + used, used < size ? size - used : 0, "%s%.6g to %.6g",
                                 used ? ", " : "", pt[i].value[0], pt[j - 1].value[0]);
        i = j - 1;
    }
    if (!used) snprintf(out, size, "none");
}

void cli_progress_start(struct cli_progress *pg, int quiet)
{
    pg->start = pg->last = cli_now();
    pg->quiet = quiet;
    pg->shown = 0;
}

void cli_progress_show(struct cli_progress *pg, const char *what, double done, double total,
                       const char *unit)
{
    /* on a terminal one line rewritten twice a second; in a log a line every ten seconds */
    const int tty = isatty(fileno(stderr));
    double now = cli_now(), elapsed = now - pg->start;
    int last = total > 0 && done >= total;
    if (pg->quiet || elapsed < 1.0 || (now - pg->last < (tty ? 0.5 : 10.0) && !last)) return;
    pg->last = now;
    char line[256];
    if (total > 0) /* a known total */
        snprintf(line, sizeof line, "%s: %.6g of %.6g %s (%3.0f%%), %.0f s, about %.0f s left",
                 what, done, total, unit, 100.0 * done / total, elapsed,
                 done > 0 ? elapsed * (total - done) / done : 0.0);
    else
        snprintf(line, sizeof line, "%s: %.6g %s, %.0f s", what, done, unit, elapsed);
    if (tty) {
        fprintf(stderr, "\r%s   ", line);
        pg->shown = 1;
    } else {
        fprintf(stderr, "%s\n", line);
    }
}

void cli_progress_end(struct cli_progress *pg)
{
    if (pg->shown) fputc('\n', stderr);
    pg->shown = 0;
}
