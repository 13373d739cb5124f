/* beamrider: the library's version and limits, statuses, the error record, the hooks a caller hands a long computation (include <beamrider.h> for all of it) */
#ifndef BEAMRIDER_BASE_H
#define BEAMRIDER_BASE_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BR_VERSION "0.1.0"
/* The layout of the public structs: raised whenever one of them changes, so that a binding or a
 * program built against another header can tell (br_abi_version). */
#define BR_ABI_VERSION 16

/* Largest number of shape polynomial coefficients c0..c(N-1). */
#define BR_SHAPE_MAX 9
/* Largest state vector: 13 rigid components plus room for joint coordinates and rates. */
#define BR_STATE_MAX 21

/* ---- status and errors ---------------------------------------------------------------------- */

enum br_status {
    BR_OK = 0,
    BR_ERR_INPUT,           /* an input value or file is malformed or physically impossible */
    BR_ERR_CANNOT_LEVITATE, /* the beam cannot hold the vehicle up at the null state */
    BR_ERR_UNSUPPORTED,     /* a valid input this version does not handle yet */
    BR_ERR_IO,              /* a file could not be read or written */
    BR_ERR_NOMEM,           /* an allocation failed */
    BR_FELL_OVER,           /* physical outcome: the reflector axis tilted past its bound */
    BR_LEFT_BEAM,           /* physical outcome: the reflector CM left the bounded region */
    BR_DIVERGED,            /* physical outcome: the state became non-finite */
    BR_MULTIPLE_REFLECTION, /* physical outcome: a reflected ray hit the reflector again */
    BR_INTERRUPTED,         /* the caller's cancel flag was raised */
    BR_STALLED,             /* the adaptive integrator's step fell below its minimum */
    BR_OUT_OF_RANGE,        /* the motion reached a value past the model's range (a spin
                             * rate beyond BR_SPIN_MAX_DEG_S) */
    BR_OVERHEATED           /* physical outcome: the sail's hottest element passed
                             * max_temperature */
};
/* the number of statuses: they run from BR_OK to BR_STATUS_COUNT - 1 */
#define BR_STATUS_COUNT (BR_OVERHEATED + 1)

/* the fastest spin an input may give and a run may reach, deg/s */
#define BR_SPIN_MAX_DEG_S 1e6

/* A caller-owned error record. `field` names the input (a memo label or a parameter name);
 * `file` and `line` are filled by whoever knows where the input came from (0 = unknown). */
struct br_error {
    enum br_status status;
    char file[1024];
    int line;
    char field[64];
    char message[512];
};
/* Sets status, field and a printf-style message into err (may be NULL); returns the status. The
 * library's way of failing, and the kinds' a caller adds (br_optics_kind_register). */
enum br_status br_fail(struct br_error *err, enum br_status status, const char *field,
                       const char *fmt, ...) __attribute__((format(printf, 4, 5)));

/* The library's version ("0.1.0") and the struct layout it was built with (BR_ABI_VERSION of
 * its header), at run time: a program compares them with the header it was compiled against. */
const char *br_version(void);
int br_abi_version(void);

/* A short English name for a status ("ok", "fell over", ...). */
const char *br_status_string(enum br_status s);

/* ---- what a caller hands a long computation ------------------------------------------------ */

/* Progress, cancellation and warnings, the same for every long computation (a run, a sweep, a
 * map or search, an optimisation, a spin-up study): an argument `hooks`, or the member `hooks` of
 * the study's observer or options. Every member may be NULL; so may the pointer. */
struct br_hooks {
    void *ctx;
    /* `done` of `total` (0: not known ahead) `unit`s - "s" of a run, "points" of a sweep or map,
     * "rays", "runs, N rows finished" of a boundary search, "starts", "jobs"; from one thread at
     * a time, now and then */
    void (*progress)(void *ctx, const char *unit, double done, double total);
    /* something the caller should know that does not stop the computation, as a sentence */
    void (*warning)(void *ctx, const char *message);
    /* checked often; once non-zero the computation stops with BR_INTERRUPTED */
    const volatile sig_atomic_t *cancel;
};

/* For a caller whose own SIGINT handler cannot run while the library computes (an interpreter
 * that handles signals between its own steps, a binding's call holding its main thread): until
 * br_cancel_on_sigint_end, SIGINT sets *flag to SIGINT and does nothing else; then the handler
 * it replaced is back. One catch at a time (the process has one SIGINT): -1 when one is active
 * or the handler cannot be set, else 0. */
int br_cancel_on_sigint(volatile sig_atomic_t *flag);
void br_cancel_on_sigint_end(void);

#ifdef __cplusplus
}
#endif

#endif
