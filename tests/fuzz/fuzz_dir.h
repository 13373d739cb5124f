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
/* abort with a message: a finding */
void fuzz_fail(const char *what, const char *detail) __attribute__((noreturn));

#endif
