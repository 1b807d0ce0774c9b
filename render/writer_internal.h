/*
 * A writer and its first failure, for the sinks and figures: a write that
 * fails is remembered with its errno, later writes are dropped, and the
 * end reports it once ("write failed: No space left on device").
 */
#ifndef JAMSCOPE_WRITER_INTERNAL_H
#define JAMSCOPE_WRITER_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>

#include "jamscope_render.h"

struct jam_write_target {
    struct jam_writer w;
    int errnum;   /* the first failure's errno (EIO if it set none) */
    bool failed;
};

void jam_target_init(struct jam_write_target *t, const struct jam_writer *w);
/* Writes all of data; false once anything has failed. */
bool jam_target_write(struct jam_write_target *t, const void *data, size_t len);
/* Flushes at the end; false if anything failed. */
bool jam_target_flush(struct jam_write_target *t);
/* strerror of the failure. */
const char *jam_target_why(const struct jam_write_target *t);

#endif
