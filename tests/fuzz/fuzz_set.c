/* fuzz target: `--set NAME=VALUE` text. The first byte picks the starting inputs (a built-in
 * case or the defaults, with or without the memo's numerics); each following line is one
 * NAME=VALUE, split at its first '=' as the command line does. Accepted inputs must pass the
 * checks or be refused with the parameter named, then build a model or fail with a named field,
 * then run two output intervals (at most 0.2 s) without a non-finite output row. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "fuzz_dir.h"

enum { MAX_SETS = 16 };

static void check_error(enum br_status s, const struct br_error *err)
{
    char detail[700];
    snprintf(detail, sizeof detail, "status %d, %s: %s", (int)s, err->field, err->message);
    if (err->status != s) fuzz_fail("error record's status differs", detail);
    if (!err->field[0]) fuzz_fail("rejection names no field", detail);
    if (!err->message[0]) fuzz_fail("rejection without a message", detail);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 4096) return 0;
    struct br_params p;
    struct br_error err;
    int base = data[0] % 6;
    if (base < 5) {
        if (br_params_case(br_case_names[base], &p, &err))
            fuzz_fail("a built-in case", err.message);
    } else {
        p = br_params_default();
    }
    if (data[0] & 0x80) br_params_use_memo_numerics(&p);

    char *text = malloc(size);
    if (!text) return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    char *save = NULL;
    int sets = 0;
    for (char *line = strtok_r(text, "\n", &save); line && sets < MAX_SETS;
         line = strtok_r(NULL, "\n", &save), sets++) {
        char *eq = strchr(line, '=');
        if (!eq || eq == line) continue; /* the command line refuses it before the library */
        *eq = '\0';
        enum br_status s = br_params_set(&p, line, eq + 1, &err);
        if (s) {
            if (s != BR_ERR_INPUT) fuzz_fail("unexpected status from br_params_set", err.message);
            check_error(s, &err);
            /* (a long unknown name is cut to the record's field) */
            if (strncmp(err.field, line, sizeof err.field - 1) != 0)
                fuzz_fail("--set names another parameter", err.field);
            free(text);
            return 0;
        }
        /* what was set reads back */
        char shown[64];
        br_params_format(&p, line, shown, sizeof shown);
        /* (a file parameter set to nothing, "no file", shows as nothing; "?" is what an
         * unknown name shows, and a file may be called that) */
        if ((!shown[0] && eq[1]) || (!strcmp(shown, "?") && strcmp(eq + 1, "?")))
            fuzz_fail("a parameter set but not shown", line);
    }
    free(text);

    enum br_status s = br_params_check(&p, &err);
    if (s) {
        if (s != BR_ERR_INPUT) fuzz_fail("unexpected status from the check", err.message);
        check_error(s, &err);
        return 0;
    }
    /* a short run: two output intervals, at most 0.2 s and 40 steps (the step budget ends an
     * adaptive run whose steps collapse, as with a ball of a metre) */
    struct br_params q = p;
    q.final_time = fmin(q.final_time, fmin(2.0 * q.output_dt, 0.2));
    if (q.integrator == BR_INTEGRATOR_RK4) q.final_time = fmin(q.final_time, 40.0 * q.step);
    q.max_steps = 40;
    const int run = br_params_check(&q, &err) == BR_OK;
    struct br_model *m = NULL;
    s = br_model_create(run ? &q : &p, &m, &err);
    if (s) {
        if (s != BR_ERR_INPUT && s != BR_ERR_CANNOT_LEVITATE && s != BR_ERR_UNSUPPORTED)
            fuzz_fail("unexpected status from the model", err.message);
        check_error(s, &err);
        return 0;
    }
    if (run) {
        struct br_state st;
        br_state_from_initial(m, &q.initial, &st);
        struct br_sim_observer obs = {NULL, fuzz_finite_row, {0}};
        struct br_sim_report report;
        s = br_simulate(m, &st, &obs, &report, &err);
        if (s && s != BR_ERR_INPUT) fuzz_fail("simulate failed", err.message);
        if (s) check_error(s, &err); /* a start that cannot be computed, refused by name */
        if (report.steps > 40) fuzz_fail("more steps than the budget", NULL);
    }
    br_model_free(m);
    return 0;
}
