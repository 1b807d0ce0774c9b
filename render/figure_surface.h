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
#define FIGURE_FONT "DejaVu Sans"
#define FIGURE_FONT_PT 7.5
#define FIGURE_DPI 300.0

/* The page a figure is drawn on, in points, its text size and the PNG's
 * resolution. */
struct figure_page {
    double width, height, font, dpi;
};

/* The page `style` asks for (NULL: the defaults), `height` the figure's
 * own when the style gives none; a width without a height keeps the
 * figure's proportions. */
void jam_figure_page(const struct jam_figure_style *style, double height,
                     struct figure_page *page);
/* The style's title: the figure's own, the style's, or none. */
const char *jam_figure_style_title(const struct jam_figure_style *style, const char *own);

/* PDF (creation date pinned, for equal bytes), SVG or an RGB image of the
 * page at its dpi. */
struct jam_write_target;
cairo_surface_t *jam_figure_surface_create(enum jam_figure_format format,
                                           struct jam_write_target *to,
                                           const struct figure_page *page, const char *title);
/* A context on it in points, white, with the figure font set. */
cairo_t *jam_figure_context(cairo_surface_t *surface, enum jam_figure_format format,
                            const struct figure_page *page);
/* Finishes (PDF, SVG) or encodes (PNG, with the page's dpi as pHYs) the
 * surface, destroys it and checks cairo's status and the stream: JAM_EIO
 * with why[] on failure. */
enum jam_status jam_figure_surface_finish(cairo_surface_t *surface, enum jam_figure_format format,
                                          struct jam_write_target *to,
                                          const struct figure_page *page, char *why,
                                          size_t why_len);
/* The image as an RGB PNG with `dpi` in its pHYs chunk (figure_png.c;
 * libpng builds only): JAM_OK or JAM_EIO. */
enum jam_status jam_figure_png_write(cairo_surface_t *image, struct jam_write_target *to,
                                     double dpi);
/* A series colour of the palette (index 0: black, the theory's). */
void jam_figure_series_rgb(enum jam_palette palette, unsigned index, double rgb[3]);

/* Text at (x, y) aligned by (ax, ay): 0 left/top, 0.5 centre, 1 right/bottom. */
void jam_figure_text(cairo_t *cr, double x, double y, const char *s, double ax, double ay);
/* A title centred at x, its top at y, a point larger than the page's
 * text; one wider than the page (less a margin) is set smaller, and kept
 * on the page. */
void jam_figure_title(cairo_t *cr, const struct figure_page *page, double x, double y,
                      const char *s);
/* A tick step of 1, 2 or 5 times a power of ten, about five in the span. */
double jam_figure_tick_step(double span);
void jam_figure_format_tick(char *buf, size_t len, double v, double step);

/* The plot on `page` at the context's origin (jam_plot_write's; the
 * report's figures). */
#define FIGURE_HEIGHT_PT 187.0
void jam_plot_draw(cairo_t *cr, const struct jam_plot *plot, const struct figure_page *page);
/* A plot of maps (plot_map.c): its page, from the style or its own size,
 * and its drawing. */
void jam_plot_map_page(const struct jam_plot *plot, struct figure_page *page);
void jam_plot_map_draw(cairo_t *cr, const struct jam_plot *plot, const struct figure_page *page);

#endif
