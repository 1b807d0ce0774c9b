/* Setting a struct jam_error (error.c): the render library's calls that
 * read and write files say what failed and why, as the CLI prints it. */
#ifndef JAMSCOPE_ERROR_INTERNAL_H
#define JAMSCOPE_ERROR_INTERNAL_H

#include "jamscope_render.h"

/* Sets err (if any) to WHAT and the formatted WHY; returns st. */
enum jam_status jam_error_set(struct jam_error *err, enum jam_status st, const char *what,
                              const char *fmt, ...) __attribute__((format(printf, 4, 5)));

#endif
