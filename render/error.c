/* A struct jam_error filled in: one line's worth, "WHAT: WHY". */
#include <stdarg.h>
#include <stdio.h>

#include "error_internal.h"

enum jam_status jam_error_set(struct jam_error *err, enum jam_status st, const char *what,
                              const char *fmt, ...)
{
    if (err) {
        snprintf(err->what, sizeof err->what, "%s", what);
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->why, sizeof err->why, fmt, ap);
        va_end(ap);
    }
    return st;
}
