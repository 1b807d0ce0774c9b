/* The sink calls, with the sticky status: after a failure every call
 * returns it without doing anything. */
#include <stdarg.h>
#include <stdio.h>

#include "sink_internal.h"

enum jam_status jam_sink_fail(jam_sink *sink, enum jam_status status,
                              const char *fmt, ...)
{
    if (sink->status == JAM_OK) {
        sink->status = status;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(sink->error, sizeof sink->error, fmt, ap);
        va_end(ap);
    }
    return sink->status;
}

enum jam_status jam_sink_begin(jam_sink *sink, const struct jam_sink_info *info)
{
    if (sink->status != JAM_OK)
        return sink->status;
    enum jam_status st = sink->impl->begin(sink, info);
    return st == JAM_OK ? JAM_OK : jam_sink_fail(sink, st, "%s", jam_strerror(st));
}

enum jam_status jam_sink_frame(jam_sink *sink, const struct jam_frame *frame)
{
    if (sink->status != JAM_OK)
        return sink->status;
    enum jam_status st = sink->impl->frame(sink, frame);
    return st == JAM_OK ? JAM_OK : jam_sink_fail(sink, st, "%s", jam_strerror(st));
}

uint64_t jam_sink_parts_ahead(const jam_sink *sink)
{
    return sink->status == JAM_OK && sink->impl->parts_ahead ? sink->impl->parts_ahead(sink)
                                                             : 0;
}

void jam_sink_frame_part(jam_sink *sink, const uint64_t *words, size_t first, size_t end)
{
    /* The status is read, never written, here: threads share this call. */
    if (sink->status == JAM_OK && sink->impl->frame_part)
        sink->impl->frame_part(sink, words, first, end);
}

enum jam_status jam_sink_parts_join(jam_sink *sink, uint64_t frames)
{
    if (sink->status != JAM_OK)
        return sink->status;
    enum jam_status st = sink->impl->parts_join ? sink->impl->parts_join(sink, frames)
                                                : JAM_EINVAL;
    return st == JAM_OK ? JAM_OK : jam_sink_fail(sink, st, "%s", jam_strerror(st));
}

enum jam_status jam_sink_end(jam_sink *sink)
{
    if (sink->status != JAM_OK)
        return sink->status;
    enum jam_status st = sink->impl->end(sink);
    return st == JAM_OK ? JAM_OK : jam_sink_fail(sink, st, "%s", jam_strerror(st));
}

bool jam_sink_uses_moving(const jam_sink *sink)
{
    return !sink->skips_moving;
}

bool jam_sink_uses_moves(const jam_sink *sink)
{
    return sink->uses_moves;
}

const char *jam_sink_error(const jam_sink *sink)
{
    return sink->error;
}

void jam_sink_destroy(jam_sink *sink)
{
    if (sink)
        sink->impl->destroy(sink);
}
