/*
 * The cairo side every figure shares (not a public header): a surface of
 * the chosen format writing through a stream function to the caller's
 * FILE, finished and its status checked once; and the text and tick
 * helpers, so plots and diagram figures read alike.
 */
#ifndef JAM_FIGURE_SURFACE_H
#define JAM_FIGURE_SURFACE_H

#include <cairo.h>
#include <stdio.h>

#include "jamscope_render.h"

#define FIGURE_WIDTH_PT 246.0       /* 3.4 in: one column of a paper */
#define FIGURE_PNG_SCALE (300.0 / 72.0)
#define FIGURE_FONT "DejaVu Sans"
#define FIGURE_FONT_PT 7.5

/* PDF (creation date pinned, for equal bytes), SVG or an RGB image. */
cairo_surface_t *jam_figure_surface_create(enum jam_figure_format format, FILE *fp,
                                       double width_pt, double height_pt, const char *title);
/* A context on it in points, white, with the figure font set. */
cairo_t *jam_figure_context(cairo_surface_t *surface, enum jam_figure_format format);
/* Finishes (PDF, SVG) or encodes (PNG) the surface, destroys it and
 * checks cairo's status and the stream: JAM_EIO with why[] on failure. */
enum jam_status jam_figure_surface_finish(cairo_surface_t *surface, enum jam_figure_format format,
                                      FILE *fp, char *why, size_t why_len);

/* Text at (x, y) aligned by (ax, ay): 0 left/top, 0.5 centre, 1 right/bottom. */
void jam_figure_text(cairo_t *cr, double x, double y, const char *s, double ax, double ay);
/* A title centred at x, its top at y, in FIGURE_FONT_PT + 1; one wider
 * than the page (less a margin) is set smaller, and kept on the page. */
void jam_figure_title(cairo_t *cr, double x, double y, const char *s);
/* A tick step of 1, 2 or 5 times a power of ten, about five in the span. */
double jam_figure_tick_step(double span);
void jam_figure_format_tick(char *buf, size_t len, double v, double step);

/* The plot in a FIGURE_WIDTH_PT x FIGURE_HEIGHT_PT box at the context's
 * origin (jam_plot_write's page; the report's figures). */
#define FIGURE_HEIGHT_PT 187.0
void jam_plot_draw(cairo_t *cr, const struct jam_plot *plot);

#endif
