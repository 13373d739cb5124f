/* the harnesses' private scratch directory and checks */
#ifndef BR_FUZZ_DIR_H
#define BR_FUZZ_DIR_H

#include <stddef.h>

/* a directory of this process's own, made on first use and removed (with its files) at exit */
const char *fuzz_dir(void);
/* write `size` bytes to dir/name; aborts if it cannot (the harness, not the input, failed) */
void fuzz_write(const char *dir, const char *name, const void *data, size_t size);
/* remove everything in dir */
void fuzz_clear(const char *dir);
struct br_model;
struct br_sample;
/* a br_sim_observer sample callback: every number of a row (and the state) finite, or a
 * finding */
int fuzz_finite_row(void *ctx, const struct br_model *m, const struct br_sample *s);
/* abort with a message: a finding */
void fuzz_fail(const char *what, const char *detail) __attribute__((noreturn));

#endif
