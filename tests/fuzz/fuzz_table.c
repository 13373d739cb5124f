/* fuzz target: the table files of the seven readers. The first byte picks the reader (its value
 * mod 7: beam_table for beam=table and for beam=point-table, optics_table, profile_table,
 * spinup_table, force_table, grating_table), the rest is the file, read as the model reads it. A table is refused with
 * BR_ERR_INPUT naming its field and file, in a message without a control byte, or the model
 * builds (or cannot levitate, naming the beam), and a short run gives finite rows. A beam table
 * is relative: the same file with its values times 2^k gives the very same model, bit for bit. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "core/table.h"
#include "fuzz_dir.h"

enum { KINDS = 7 };

static const char *const fields[KINDS] = {"beam_table", "beam_table", "optics_table",
                                          "profile_table", "spinup_table", "force_table",
                                          "grating_table"};

static void set(struct br_params *p, const char *name, const char *value)
{
    struct br_error err;
    if (br_params_set(p, name, value, &err)) fuzz_fail("a harness parameter refused", err.message);
}

static struct br_params reading(int kind, const char *path)
{
    struct br_params p = br_params_default();
    br_params_use_memo_numerics(&p); /* the memo's 25 x 25 grid and RK4: quick runs */
    switch (kind) {
    case 0:
        snprintf(p.beam, sizeof p.beam, "table");
        snprintf(p.beam_table, sizeof p.beam_table, "%s", path);
        break;
    case 1:
        snprintf(p.beam, sizeof p.beam, "point-table");
        snprintf(p.beam_table, sizeof p.beam_table, "%s", path);
        break;
    case 2: snprintf(p.optics_table, sizeof p.optics_table, "%s", path); break;
    case 3:
        if (br_params_set(&p, "shape", "profile", NULL)) fuzz_fail("shape=profile refused", NULL);
        snprintf(p.profile_table, sizeof p.profile_table, "%s", path);
        break;
    case 4:
        if (br_params_set(&p, "spinup", "table", NULL)) fuzz_fail("spinup=table refused", NULL);
        snprintf(p.spinup_table, sizeof p.spinup_table, "%s", path);
        break;
    case 5: /* the force per unit power of a one-order grating, grooves along y_A */
        set(&p, "optics", "force-table");
        set(&p, "grating_grooves", "y");
        set(&p, "force_table", path);
        break;
    default: /* two orders' efficiencies against the incidence angle */
        set(&p, "optics", "grating");
        set(&p, "grating_orders", "R1,R0");
        set(&p, "grating_grooves", "y");
        set(&p, "wavelength", "1064nm");
        set(&p, "grating_period", "1.8e-6");
        set(&p, "grating_table", path);
        break;
    }
    return p;
}

static void check_message(const struct br_error *err, enum br_status s)
{
    char detail[700];
    snprintf(detail, sizeof detail, "status %d, %s: %s", (int)s, err->field, err->message);
    if (err->status != s) fuzz_fail("error record's status differs", detail);
    if (!err->field[0] || !err->message[0]) fuzz_fail("a refusal without field or message", detail);
    for (const char *c = err->message; *c; c++)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c == 0x7f)
            fuzz_fail("a control byte in a message", detail);
}

/* the fields a refusal may name when only the table changed: the table's; for a profile also
 * what its shape can make impossible (a source above the reflector, a shell whose mass
 * cannot be computed) */
static int fair_field(int kind, const char *field)
{
    if (!strcmp(field, fields[kind])) return 1;
    static const char *const shape[] = {"source_z", "areal_density", "shape", NULL};
    for (int i = 0; kind == 3 && shape[i]; i++)
        if (!strcmp(field, shape[i])) return 1;
    return 0;
}

/* the model that reads the table, for a short run: two output intervals, at most 40 steps */
static struct br_model *build(int kind, const char *path, struct br_error *err,
                              enum br_status *status)
{
    struct br_params p = reading(kind, path);
    p.final_time = fmin(p.final_time, fmin(2.0 * p.output_dt, 0.2));
    p.max_steps = 40;
    struct br_model *m = NULL;
    *status = br_model_create(&p, &m, err);
    return m;
}

/* the table again with its value columns times 2^k (written exactly, in hexadecimal), or 0
 * when a value would leave the normal range */
static int write_scaled(const char *dir, const struct br_table *t, int k)
{
    size_t cap = (size_t)t->rows * (size_t)t->columns * 32 + 1, n = 0;
    char *text = malloc(cap);
    if (!text) return 0;
    for (int r = 0; r < t->rows; r++)
        for (int c = 0; c < t->columns; c++) {
            const double given = t->v[(size_t)r * t->columns + c];
            const double v = c ? ldexp(given, k) : given;
            if (given != 0 && !(fabs(v) >= 2.2250738585072014e-308 && isfinite(v))) {
                free(text);
                return 0;
            }
            n += (size_t)snprintf(text + n, cap - n, "%a%c", v, c + 1 < t->columns ? ' ' : '\n');
        }
    fuzz_write(dir, "scaled.tab", text, n);
    free(text);
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 65536) return 0;
    const int kind = data[0] % KINDS;
    const char *dir = fuzz_dir();
    fuzz_clear(dir);
    fuzz_write(dir, "t.tab", data + 1, size - 1);
    char path[600];
    snprintf(path, sizeof path, "%s/t.tab", dir);

    struct br_error err;
    enum br_status s;
    struct br_model *m = build(kind, path, &err, &s);
    if (s) {
        check_message(&err, s);
        if (s == BR_ERR_CANNOT_LEVITATE) {
            if (kind == 4) fuzz_fail("a spin-up torque table stops the levitation", err.message);
        } else if (s != BR_ERR_INPUT) {
            fuzz_fail("unexpected status from the model", err.message);
        } else if (!fair_field(kind, err.field)) {
            fuzz_fail("a table refused under another field", err.field);
        }
        br_model_free(m);
        return 0;
    }
    const double power = br_model_power(m);
    if (!isfinite(power) || power < 0) fuzz_fail("a trimmed power that is not a power", NULL);

    /* a relative table: values times 2^k, the same model */
    if (kind <= 1) {
        struct br_table t;
        char *text = malloc(size);
        if (text && size > 1) memcpy(text, data + 1, size - 1);
        if (text && !br_table_parse(text, size - 1, path, fields[kind], 2, 0, &t, NULL)) {
            const int k = data[size - 1] & 1 ? 600 : -600;
            if (write_scaled(dir, &t, k)) {
                char scaled[600];
                snprintf(scaled, sizeof scaled, "%s/scaled.tab", dir);
                struct br_model *m2 = build(kind, scaled, &err, &s);
                if (s) fuzz_fail("a table scaled by a power of 2 refused", err.message);
                if (br_model_power(m2) != power) {
                    char d[120];
                    snprintf(d, sizeof d, "power %.17g, scaled by 2^%d: %.17g", power, k,
                             br_model_power(m2));
                    fuzz_fail("a table scaled by a power of 2 gives another beam", d);
                }
                br_model_free(m2);
            }
            br_table_free(&t);
        }
        free(text);
    }

    /* the short run: every row finite */
    struct br_state st;
    br_state_from_initial(m, &br_model_params(m)->initial, &st);
    struct br_sim_observer obs = {NULL, fuzz_finite_row, {0}};
    struct br_sim_report report;
    s = br_simulate(m, &st, &obs, &report, &err);
    if (s && s != BR_ERR_INPUT) fuzz_fail("simulate failed", err.message);
    if (s) check_message(&err, s); /* a start that cannot be computed, refused by name */
    if (report.steps > 40) fuzz_fail("more steps than the budget", NULL);
    br_model_free(m);
    return 0;
}
