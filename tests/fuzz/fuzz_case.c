/* fuzz target: the memo's three case files. The input is param_inputs, param_sim and param_ic
 * separated by the byte 0x1e (which no case file may hold); a part that is not there is a
 * missing file. An accepted case must write and read back unchanged, build a model or fail
 * with a named field, and run a few steps without a non-finite output row. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "beamrider.h"
#include "fuzz_dir.h"

enum { SEPARATOR = 0x1e, MAX_STEPS = 40, MAX_ELEMENTS = 6 };
static const char *const names[3] = {"param_inputs", "param_sim", "param_ic"};

/* a rejection must say what and where: status, field, file and (for a file that exists) line */
static void check_error(enum br_status s, const struct br_error *err, int need_place)
{
    char detail[1400];
    snprintf(detail, sizeof detail, "status %d, %s:%d: %s: %s", (int)s, err->file, err->line,
             err->field, err->message);
    if (err->status != s) fuzz_fail("error record's status differs", detail);
    if (!err->field[0]) fuzz_fail("rejection names no field", detail);
    if (!err->message[0]) fuzz_fail("rejection without a message", detail);
    if (!need_place) return;
    if (!err->file[0]) fuzz_fail("rejection names no file", detail);
    struct stat st;
    if (err->line < 1 && stat(err->file, &st) == 0) fuzz_fail("rejection names no line", detail);
}

static void round_trip(const struct br_params *p)
{
    char dir[600];
    snprintf(dir, sizeof dir, "%s/rewritten", fuzz_dir());
    mkdir(dir, 0700);
    struct br_error err;
    if (br_case_write(dir, p, &err)) fuzz_fail("cannot write an accepted case", err.message);
    struct br_params q;
    enum br_status s = br_case_read(dir, &q, NULL, &err);
    if (s) fuzz_fail("an accepted case, written, is refused", err.message);
    for (int i = 0; i < br_param_count(); i++) {
        const char *name = br_param_at(i)->name;
        char a[64], b[64];
        br_params_format(p, name, a, sizeof a);
        br_params_format(&q, name, b, sizeof b);
        if (strcmp(a, b) != 0) fuzz_fail("an accepted case does not read back as written", name);
    }
    if (memcmp(p->shape, q.shape, sizeof p->shape) != 0 || p->shape_terms != q.shape_terms ||
        memcmp(&p->initial, &q.initial, sizeof p->initial) != 0 ||
        memcmp(&p->linearization, &q.linearization, sizeof p->linearization) != 0)
        fuzz_fail("an accepted case does not read back as written", "shape or initial state");
    fuzz_clear(dir);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *dir = fuzz_dir();
    fuzz_clear(dir);
    /* split into the three files */
    size_t start = 0;
    int part = 0;
    for (size_t i = 0; i <= size && part < 3; i++)
        if (i == size || data[i] == SEPARATOR) {
            fuzz_write(dir, names[part++], data + start, i - start);
            start = i + 1;
        }

    struct br_params p;
    struct br_error err;
    struct br_provenance *pv;
    if (br_provenance_create(&pv, NULL)) return 0;
    enum br_status s = br_case_read(dir, &p, pv, &err);
    if (s) {
        if (s != BR_ERR_INPUT && s != BR_ERR_IO)
            fuzz_fail("unexpected status from the reader", err.message);
        check_error(s, &err, 1);
        br_provenance_free(pv);
        return 0;
    }
    if (br_params_check(&p, &err))
        fuzz_fail("the reader accepted what the check refuses", err.message);
    round_trip(&p);

    /* a short run: a few steps on a coarse grid */
    for (int i = 0; i < 2; i++)
        if (p.elements[i] > MAX_ELEMENTS) p.elements[i] = MAX_ELEMENTS;
    if (p.final_time > MAX_STEPS * p.step) p.final_time = MAX_STEPS * p.step;
    p.max_steps = MAX_STEPS;
    if (br_params_check(&p, &err)) fuzz_fail("the shortened case is refused", err.message);

    struct br_model *m = NULL;
    s = br_model_create(&p, &m, &err);
    if (s) {
        if (s != BR_ERR_INPUT && s != BR_ERR_CANNOT_LEVITATE && s != BR_ERR_UNSUPPORTED)
            fuzz_fail("unexpected status from the model", err.message);
        br_provenance_locate(pv, &err);
        check_error(s, &err, 0);
        br_provenance_free(pv);
        return 0;
    }
    struct br_state st;
    br_state_from_initial(m, &p.initial, &st);
    struct br_sim_observer obs = {NULL, fuzz_finite_row, {0}};
    struct br_sim_report report;
    s = br_simulate(m, &st, &obs, &report, &err);
    if (s && s != BR_ERR_INPUT) fuzz_fail("simulate failed", err.message);
    if (s) check_error(s, &err, 0); /* a start that cannot be computed, refused by name */
    if (report.steps > MAX_STEPS) fuzz_fail("more steps than the final time allows", NULL);
    br_model_free(m);
    br_provenance_free(pv);
    return 0;
}
