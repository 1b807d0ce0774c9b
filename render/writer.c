/*
 * Where the bytes go: the caller's callback or a stdio stream, and the
 * sticky failure every sink reports the same way (writer_internal.h).
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "writer_internal.h"

static bool file_write(void *ctx, const void *data, size_t len)
{
    return fwrite(data, 1, len, ctx) == len;
}

static bool file_flush(void *ctx)
{
    FILE *fp = ctx;
    return fflush(fp) == 0 && !ferror(fp);
}

struct jam_writer jam_writer_of_file(FILE *fp)
{
    return (struct jam_writer){ file_write, file_flush, fp };
}

void jam_target_init(struct jam_write_target *t, const struct jam_writer *w)
{
    *t = (struct jam_write_target){ .w = *w };
}

static bool failed(struct jam_write_target *t)
{
    t->failed = true;
    t->errnum = errno ? errno : EIO;
    return false;
}

bool jam_target_write(struct jam_write_target *t, const void *data, size_t len)
{
    if (t->failed)
        return false;
    if (len == 0)
        return true;
    errno = 0;
    return t->w.write(t->w.ctx, data, len) || failed(t);
}

bool jam_target_flush(struct jam_write_target *t)
{
    if (t->failed)
        return false;
    errno = 0;
    return !t->w.flush || t->w.flush(t->w.ctx) || failed(t);
}

const char *jam_target_why(const struct jam_write_target *t)
{
    return strerror(t->errnum ? t->errnum : EIO);
}
