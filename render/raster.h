/*
 * The rasteriser of space-time diagrams: frames in, finished image rows out
 * (already in the PNG's sample layout), with no file format in sight, so the
 * pixel logic is one place that any image writer can use.  Not a public
 * header.
 */
#ifndef JAM_RASTER_H
#define JAM_RASTER_H

#include "palette.h"

enum raster_format {
    RASTER_GREY1,   /* 1-bit grey: the two-colour styles */
    RASTER_INDEXED, /* palette entries, bit_depth bits each */
    RASTER_GREY8,   /* 8-bit grey levels */
    RASTER_RGB8,    /* 8-bit red, green, blue */
    RASTER_DENSITY  /* a double per pixel: the occupied share of its area,
                     * the panels' pixels side by side without their gaps */
};

struct jam_raster_layout {
    uint64_t width, height;  /* pixels */
    unsigned scale;          /* pixels per cell; 0 when area-averaged */
    bool grid;               /* grid lines drawn */
    enum raster_format format;
    unsigned bit_depth;
    size_t row_bytes;
    const struct style_palette *palette;
    size_t tracers;          /* tracer colours follow the style's entries */
    unsigned tracer_base;    /* the first tracer's entry */
    unsigned entries;        /* palette entries in all */
    size_t panels;           /* rows of a road, side by side */
    uint64_t panel_width;    /* pixels of one panel */
};

/* The colour of palette entry i: the style's, the lane-change colour of a
 * road's flow style, then the tracers'. */
struct rgb jam_raster_entry_colour(const struct jam_raster_layout *l, unsigned i);

struct raster;

/* Receives one finished image row, top to bottom. */
typedef enum jam_status (*raster_emit)(void *ctx, const uint8_t *row);

/* A rasteriser for `frames` frames of `sites` cells; NULL with *status and
 * why[] set when the image is impossible or memory is short. */
struct raster *jam_raster_create(const struct jam_diagram_options *options,
                             size_t sites, size_t rows, uint64_t frames, size_t tracers,
                             enum jam_status *status, char *why, size_t why_len);
/* The same in area mode at exactly `panel_width` x `height` pixels a
 * panel, whatever the diagram's size (larger images repeat cells), rows
 * of RASTER_DENSITY. */
struct raster *jam_raster_create_densities(size_t sites, size_t rows, uint64_t frames,
                                           uint64_t panel_width, uint64_t height,
                                           enum jam_status *status, char *why,
                                           size_t why_len);
const struct jam_raster_layout *jam_raster_layout(const struct raster *r);
enum jam_status jam_raster_frame(struct raster *r, const struct jam_frame *frame,
                             raster_emit emit, void *ctx);
/* Frames taken in parts (jam_sink_parts_ahead and the rest): how many of
 * the next frames can be; a share of their words counted (any thread, at
 * once with others on other words); that many frames done. */
uint64_t jam_raster_parts_ahead(const struct raster *r);
/* Whether a frame is counted a word at a time, or in bit planes: a few
 * word operations a word, in every style. */
bool jam_raster_counts_words(const struct raster *r);
void jam_raster_frame_part(struct raster *r, const uint64_t *words, size_t first, size_t end);
enum jam_status jam_raster_parts_join(struct raster *r, uint64_t frames, raster_emit emit,
                                      void *ctx);
/* Checks that every announced frame came and every row went out. */
enum jam_status jam_raster_finish(const struct raster *r);
void jam_raster_destroy(struct raster *r);

#endif
