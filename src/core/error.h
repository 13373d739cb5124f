/* filling the caller's error record */
#ifndef BR_ERROR_H
#define BR_ERROR_H

#include "beamrider.h"

/* Set status, field and a printf-style message; returns the status. `err` may be NULL. */
enum br_status br_fail(struct br_error *err, enum br_status status, const char *field,
                       const char *fmt, ...) __attribute__((format(printf, 4, 5)));

#endif
