/*
 * The sink interface behind jamscope_render.h: a const table of functions
 * in the manner of wlroots' renderer interface, and the sticky status every
 * sink shares.  Not a public header.
 */
#ifndef JAM_SINK_INTERNAL_H
#define JAM_SINK_INTERNAL_H

#include "jamscope_render.h"

struct jam_sink_impl {
    enum jam_status (*begin)(jam_sink *sink, const struct jam_sink_info *info);
    enum jam_status (*frame)(jam_sink *sink, const struct jam_frame *frame);
    enum jam_status (*end)(jam_sink *sink);
    void (*destroy)(jam_sink *sink);
    /* Optional: frames in parts (jam_sink_parts_ahead); all three or none. */
    uint64_t (*parts_ahead)(const jam_sink *sink);
    void (*frame_part)(jam_sink *sink, const uint64_t *words, size_t first, size_t end);
    enum jam_status (*parts_join)(jam_sink *sink, uint64_t frames);
};

struct jam_sink {
    const struct jam_sink_impl *impl;
    enum jam_status status;  /* the first failure, JAM_OK until then */
    bool skips_moving;       /* draws no difference between moving and blocked */
    bool uses_moves;         /* draws each particle's move */
    /* Known once begun: a frame costs a few word operations a word of it,
     * moving mask and all (counted, not drawn), so a second thread to take
     * it costs more than it saves (jam_sim_run). */
    bool counts_words;
    char error[256];
};

/* Records the first failure (later ones are ignored) and returns the
 * sticky status. */
enum jam_status jam_sink_fail(jam_sink *sink, enum jam_status status,
                              const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
