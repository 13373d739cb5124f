/* the caller's hooks: warnings formatted once for every study */
#include "analysis/hooks.h"

#include <stdarg.h>
#include <stdio.h>

void br_hooks_warn(const struct br_hooks *h, const char *fmt, ...)
{
    if (!br_hooks_warns(h)) return;
    char text[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    h->warning(h->ctx, text);
}
