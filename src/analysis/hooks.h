/* the caller's struct br_hooks as the studies use it: each member may be missing */
#ifndef BR_HOOKS_H
#define BR_HOOKS_H

#include "beamrider.h"

static inline int br_hooks_cancelled(const struct br_hooks *h)
{
    return h && h->cancel && *h->cancel;
}

static inline void br_hooks_progress(const struct br_hooks *h, const char *unit, double done,
                                     double total)
{
    if (h && h->progress) h->progress(h->ctx, unit, done, total);
}

static inline int br_hooks_warns(const struct br_hooks *h)
{
    return h && h->warning;
}

/* a warning, formatted (a sentence; cut at 512 characters) */
void br_hooks_warn(const struct br_hooks *h, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

#endif
