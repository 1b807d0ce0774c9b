/*
 * The density sink: a space-time diagram area-averaged into an array of
 * doubles rather than an image, for callers that compute with it (the
 * Python package's Sim.diagram).  The rasteriser's area mode does the
 * counting, so a density here and a grey level in the PNG come from the
 * same integers; the rows go to the caller as they are finished.
 */
#include <stdlib.h>

#include "raster.h"
#include "sink_internal.h"

struct density_sink {
    jam_sink base;
    uint64_t width, height;
    jam_density_fn fn;
    void *ctx;
    struct raster *raster;
};

static enum jam_status density_begin(jam_sink *base, const struct jam_sink_info *info)
{
    struct density_sink *s = (struct density_sink *)base;
    char why[240];
    enum jam_status st;
    s->raster = jam_raster_create_densities(info->sites, info->rows, info->frames, s->width,
                                            s->height, &st, why, sizeof why);
    return s->raster ? JAM_OK : jam_sink_fail(base, st, "%s", why);
}

static enum jam_status emit_row(void *ctx, const uint8_t *row)
{
    struct density_sink *s = ctx;
    const struct jam_raster_layout *l = jam_raster_layout(s->raster);
    return s->fn(s->ctx, (const double *)(const void *)row,
                 (size_t)(l->panel_width * l->panels));
}

static enum jam_status density_frame(jam_sink *base, const struct jam_frame *frame)
{
    struct density_sink *s = (struct density_sink *)base;
    enum jam_status st = jam_raster_frame(s->raster, frame, emit_row, s);
    if (st == JAM_EINVAL)
        return jam_sink_fail(base, st, "more frames than announced, or of another size");
    return st;
}

static uint64_t density_parts_ahead(const jam_sink *base)
{
    return jam_raster_parts_ahead(((const struct density_sink *)base)->raster);
}

static void density_frame_part(jam_sink *base, const uint64_t *words, size_t first, size_t end)
{
    jam_raster_frame_part(((struct density_sink *)base)->raster, words, first, end);
}

static enum jam_status density_parts_join(jam_sink *base, uint64_t frames)
{
    struct density_sink *s = (struct density_sink *)base;
    return jam_raster_parts_join(s->raster, frames, emit_row, s);
}

static enum jam_status density_end(jam_sink *base)
{
    struct density_sink *s = (struct density_sink *)base;
    if (jam_raster_finish(s->raster) != JAM_OK)
        return jam_sink_fail(base, JAM_EINVAL, "fewer frames than announced");
    return JAM_OK;
}

static void density_destroy(jam_sink *base)
{
    struct density_sink *s = (struct density_sink *)base;
    jam_raster_destroy(s->raster);
    free(s);
}

static const struct jam_sink_impl density_impl = {
    .begin = density_begin,
    .frame = density_frame,
    .end = density_end,
    .destroy = density_destroy,
    .parts_ahead = density_parts_ahead,
    .frame_part = density_frame_part,
    .parts_join = density_parts_join,
};

enum jam_status jam_density_sink_create(uint64_t width, uint64_t height, jam_density_fn fn,
                                        void *ctx, jam_sink **sink)
{
    *sink = NULL;
    if (!width || !height || !fn)
        return JAM_EINVAL;
    struct density_sink *s = calloc(1, sizeof *s);
    if (!s)
        return JAM_ENOMEM;
    s->base.impl = &density_impl;
    s->base.skips_moving = true;
    s->width = width;
    s->height = height;
    s->fn = fn;
    s->ctx = ctx;
    *sink = &s->base;
    return JAM_OK;
}
