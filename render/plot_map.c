/*
 * Colour maps for papers (the open road's phase diagram), drawn with
 * cairo into jam_plot_write's surfaces: a grid of maps, each a square of
 * cells with its axes, its title and its colour bar, lines over it (phase
 * boundaries, with a white halo so they read on dark and light cells),
 * and one legend under the grid.
 *
 * The cells are rectangles, not an image: PDF and SVG keep them exact and
 * searchable by value in size, and each is drawn a hair wider than its
 * place so that viewers' anti-aliasing shows no seams between them.
 */
#include <math.h>
#include <stdio.h>

#include "figure_surface.h"

/* Viridis (van der Walt and Smith, matplotlib 2015) at eleven stops:
 * perceptually even, readable in greyscale and by most colour-blind
 * readers; between stops, linear in sRGB. */
static const unsigned char viridis[11][3] = {
    { 0x44, 0x01, 0x54 }, { 0x48, 0x24, 0x75 }, { 0x41, 0x44, 0x87 }, { 0x35, 0x5f, 0x8d },
    { 0x2a, 0x78, 0x8e }, { 0x21, 0x91, 0x8c }, { 0x22, 0xa8, 0x84 }, { 0x44, 0xbf, 0x70 },
    { 0x7a, 0xd1, 0x51 }, { 0xbd, 0xdf, 0x26 }, { 0xfd, 0xe7, 0x25 },
};
/* ColorBrewer RdBu, seven classes, blue for below zero. */
static const unsigned char diverging[7][3] = {
    { 0x21, 0x66, 0xac }, { 0x67, 0xa9, 0xcf }, { 0xd1, 0xe5, 0xf0 }, { 0xf7, 0xf7, 0xf7 },
    { 0xfd, 0xdb, 0xc7 }, { 0xef, 0x8a, 0x62 }, { 0xb2, 0x18, 0x2b },
};

/* The colour of u in [0, 1] on the map's scale. */
static void colour_at(enum jam_map_scale scale, enum jam_palette palette, double u,
                      double rgb[3])
{
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    if (palette == JAM_PALETTE_GREY) {
        /* Dark for high values; a diverging map runs black to white. */
        double g = scale == JAM_MAP_DIVERGING ? u : 0.95 - 0.85 * u;
        rgb[0] = rgb[1] = rgb[2] = g;
        return;
    }
    const unsigned char(*stops)[3] = scale == JAM_MAP_DIVERGING ? diverging : viridis;
    size_t last = scale == JAM_MAP_DIVERGING ? 6 : 10;
    double at = u * (double)last;
    size_t i = (size_t)at < last ? (size_t)at : last - 1;
    double f = at - (double)i;
    for (int c = 0; c < 3; c++)
        rgb[c] = ((1 - f) * stops[i][c] + f * stops[i + 1][c]) / 255.0;
}

/* The map's colour range: its own, or the data's (a diverging one
 * symmetric about zero). */
static void z_range(const struct jam_plot_map *m, double *lo, double *hi)
{
    *lo = m->zmin;
    *hi = m->zmax;
    if (m->zmin < m->zmax)
        return;
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t i = 0; i < m->rows * m->columns; i++)
        if (isfinite(m->z[i])) {
            *lo = m->z[i] < *lo ? m->z[i] : *lo;
            *hi = m->z[i] > *hi ? m->z[i] : *hi;
        }
    if (!isfinite(*lo)) {
        *lo = 0;
        *hi = 1;
    }
    if (m->scale == JAM_MAP_DIVERGING) {
        double r = fmax(fabs(*lo), fabs(*hi));
        *lo = -r;
        *hi = r;
    }
    if (*hi - *lo < 1e-12) {
        *lo -= 0.5;
        *hi += 0.5;
    }
}

/* Cell k's edges along one axis of centres c[0..n): halfway to its
 * neighbours, the outer ones as far out as the inner half-gaps (a single
 * cell: 0.05 either side). */
static void edges(const double *c, size_t n, size_t k, double *a, double *b)
{
    double left = k > 0 ? (c[k] - c[k - 1]) / 2 : n > 1 ? (c[1] - c[0]) / 2 : 0.05;
    double right = k + 1 < n ? (c[k + 1] - c[k]) / 2 : left;
    *a = c[k] - left;
    *b = c[k] + right;
}

struct box {
    double x0, y0, side;       /* the map's square, points */
    double xmin, xmax, ymin, ymax;
};

static double bx(const struct box *b, double x)
{
    return b->x0 + (x - b->xmin) / (b->xmax - b->xmin) * b->side;
}

static double by(const struct box *b, double y)
{
    return b->y0 + b->side - (y - b->ymin) / (b->ymax - b->ymin) * b->side;
}

static void draw_cells(cairo_t *cr, const struct jam_plot_map *m, const struct box *b,
                       enum jam_palette palette, double lo, double hi)
{
    const double hair = 0.3;
    cairo_save(cr);
    cairo_rectangle(cr, b->x0, b->y0, b->side, b->side);
    cairo_clip(cr);
    for (size_t r = 0; r < m->rows; r++)
        for (size_t c = 0; c < m->columns; c++) {
            double xa, xb, ya, yb, rgb[3] = { 0.87, 0.87, 0.87 };
            edges(m->x, m->columns, c, &xa, &xb);
            edges(m->y, m->rows, r, &ya, &yb);
            double z = m->z[r * m->columns + c];
            if (isfinite(z))
                colour_at(m->scale, palette, (z - lo) / (hi - lo), rgb);
            cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
            /* Wider to the right and up, under the next cells drawn. */
            cairo_rectangle(cr, bx(b, xa), by(b, yb) - hair, bx(b, xb) - bx(b, xa) + hair,
                            by(b, ya) - by(b, yb) + hair);
            cairo_fill(cr);
        }
    cairo_restore(cr);
}

static void line_path(cairo_t *cr, const struct jam_plot_series *s, const struct box *b)
{
    bool open = false;
    for (size_t k = 0; k < s->count; k++) {
        if (!isfinite(s->x[k]) || !isfinite(s->y[k])) {
            open = false;
            continue;
        }
        (open ? cairo_line_to : cairo_move_to)(cr, bx(b, s->x[k]), by(b, s->y[k]));
        open = true;
    }
}

/* A line on a halo of white, dashed or not, in its series colour. */
static void stroke_line(cairo_t *cr, const struct jam_plot_series *s, enum jam_palette palette,
                        double halo)
{
    double c[3], dash[] = { 3, 1.8 };
    jam_figure_series_rgb(palette, s->colour, c);
    cairo_set_dash(cr, dash, 0, 0);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 1.1 + halo);
    cairo_stroke_preserve(cr);
    cairo_set_dash(cr, dash, s->dashed ? 2 : 0, 0);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, 1.1);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
}

static void draw_lines(cairo_t *cr, const struct jam_plot_map *m, const struct box *b,
                       enum jam_palette palette)
{
    cairo_save(cr);
    cairo_rectangle(cr, b->x0, b->y0, b->side, b->side);
    cairo_clip(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (size_t i = 0; i < m->line_count; i++) {
        line_path(cr, &m->lines[i], b);
        stroke_line(cr, &m->lines[i], palette, 1.2);
    }
    cairo_restore(cr);
}

static void ticks(cairo_t *cr, const struct box *b, const char *xlabel, const char *ylabel,
                  double font)
{
    char buf[32];
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.6);
    cairo_rectangle(cr, b->x0, b->y0, b->side, b->side);
    cairo_stroke(cr);
    double xs = jam_figure_tick_step(b->xmax - b->xmin),
           ys = jam_figure_tick_step(b->ymax - b->ymin);
    for (double v = ceil(b->xmin / xs - 1e-9) * xs; v <= b->xmax + xs * 1e-9; v += xs) {
        cairo_move_to(cr, bx(b, v), b->y0 + b->side);
        cairo_line_to(cr, bx(b, v), b->y0 + b->side + 2);
        cairo_stroke(cr);
        jam_figure_format_tick(buf, sizeof buf, v, xs);
        jam_figure_text(cr, bx(b, v), b->y0 + b->side + 3, buf, 0.5, 0);
    }
    for (double v = ceil(b->ymin / ys - 1e-9) * ys; v <= b->ymax + ys * 1e-9; v += ys) {
        cairo_move_to(cr, b->x0, by(b, v));
        cairo_line_to(cr, b->x0 - 2, by(b, v));
        cairo_stroke(cr);
        jam_figure_format_tick(buf, sizeof buf, v, ys);
        jam_figure_text(cr, b->x0 - 3, by(b, v), buf, 1, 0.5);
    }
    if (xlabel)
        jam_figure_text(cr, b->x0 + b->side / 2, b->y0 + b->side + 4 + font * 1.2, xlabel,
                        0.5, 0);
    if (ylabel) {
        cairo_save(cr);
        cairo_translate(cr, b->x0 - font * 2.9, b->y0 + b->side / 2);
        cairo_rotate(cr, -M_PI / 2);
        jam_figure_text(cr, 0, 0, ylabel, 0.5, 0.5);
        cairo_restore(cr);
    }
}

/* The colour bar right of the map, its range's ticks on its right. */
static void colour_bar(cairo_t *cr, const struct jam_plot_map *m, double x, double y0,
                       double w, double h, enum jam_palette palette, double lo, double hi)
{
    const int strips = 64;
    for (int i = 0; i < strips; i++) {
        double rgb[3];
        colour_at(m->scale, palette, (i + 0.5) / strips, rgb);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        /* Each strip a hair taller, under the next one drawn. */
        double ya = y0 + h - h * (i + 1) / strips, yb = y0 + h - h * i / strips;
        double hair = i + 1 < strips ? 0.3 : 0;
        cairo_rectangle(cr, x, ya - hair, w, yb - ya + hair);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.5);
    cairo_rectangle(cr, x, y0, w, h);
    cairo_stroke(cr);
    char buf[32];
    double step = jam_figure_tick_step(hi - lo);
    for (double v = ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
        double yy = y0 + h - (v - lo) / (hi - lo) * h;
        cairo_move_to(cr, x + w, yy);
        cairo_line_to(cr, x + w + 2, yy);
        cairo_stroke(cr);
        jam_figure_format_tick(buf, sizeof buf, v, step);
        jam_figure_text(cr, x + w + 3, yy, buf, 0, 0.5);
    }
}

/* The layout in the page's font size k (1 at 7.5 pt): each map a square
 * of `side`, with room for its title above, its ticks and label below,
 * its y label left and its colour bar right. */
#define MAP_LEFT(k) (34 * (k))
#define MAP_RIGHT(k) (46 * (k))
#define MAP_ABOVE(k) (13 * (k))
#define MAP_BELOW(k) (24 * (k))
#define MAP_TITLE(k) (17 * (k))
#define MAP_LEGEND(k) (14 * (k))

static size_t map_columns(const struct jam_plot *plot)
{
    size_t c = plot->map_columns ? plot->map_columns : 2;
    return c < plot->map_count ? c : plot->map_count;
}

static size_t map_rows(const struct jam_plot *plot)
{
    size_t c = map_columns(plot);
    return (plot->map_count + c - 1) / c;
}

static bool has_legend(const struct jam_plot *plot)
{
    for (size_t i = 0; plot->map_count && i < plot->maps[0].line_count; i++)
        if (plot->maps[0].lines[i].label)
            return true;
    return false;
}

/* The side of the squares that fit the page's width, and in its height
 * if one is given (height > 0). */
static double square_side(const struct jam_plot *plot, double width, double height, double k,
                          bool titled)
{
    double cols = (double)map_columns(plot), rows = (double)map_rows(plot);
    double side = width / cols - MAP_LEFT(k) - MAP_RIGHT(k);
    if (height > 0) {
        double room = (height - (titled ? MAP_TITLE(k) : 4 * k) -
                       (has_legend(plot) ? MAP_LEGEND(k) : 0)) / rows -
                      MAP_ABOVE(k) - MAP_BELOW(k);
        side = room < side ? room : side;
    }
    return side > 10 ? side : 10;
}

void jam_plot_map_page(const struct jam_plot *plot, struct figure_page *page)
{
    const struct jam_figure_style *st = plot->style;
    double w = st && st->width_pt > 0 ? st->width_pt : 2 * FIGURE_WIDTH_PT + 12;
    double font = st && st->font_pt > 0 ? st->font_pt : FIGURE_FONT_PT, k = font / FIGURE_FONT_PT;
    bool titled = jam_figure_style_title(st, plot->title) != NULL;
    double h = st && st->height_pt > 0 ? st->height_pt : 0;
    if (h <= 0) {
        double side = square_side(plot, w, 0, k, titled);
        h = (titled ? MAP_TITLE(k) : 4 * k) +
            (double)map_rows(plot) * (side + MAP_ABOVE(k) + MAP_BELOW(k)) +
            (has_legend(plot) ? MAP_LEGEND(k) : 0);
    }
    *page = (struct figure_page){ w, h, font, st && st->dpi > 0 ? st->dpi : FIGURE_DPI };
}

static void legend(cairo_t *cr, const struct jam_plot *plot, const struct figure_page *page,
                   double y, enum jam_palette palette)
{
    const struct jam_plot_map *m = &plot->maps[0];
    double total = 0, gap = 10;
    for (size_t i = 0; i < m->line_count; i++) {
        cairo_text_extents_t e;
        if (!m->lines[i].label)
            continue;
        cairo_text_extents(cr, m->lines[i].label, &e);
        total += 18 + e.x_advance + gap;
    }
    double x = (page->width - total + gap) / 2;
    for (size_t i = 0; i < m->line_count; i++) {
        const struct jam_plot_series *s = &m->lines[i];
        if (!s->label)
            continue;
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + 14, y);
        stroke_line(cr, s, palette, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        jam_figure_text(cr, x + 18, y, s->label, 0, 0.5);
        cairo_text_extents_t e;
        cairo_text_extents(cr, s->label, &e);
        x += 18 + e.x_advance + gap;
    }
}

void jam_plot_map_draw(cairo_t *cr, const struct jam_plot *plot, const struct figure_page *page)
{
    const double k = page->font / FIGURE_FONT_PT;
    const struct jam_figure_style *st = plot->style;
    const char *title = jam_figure_style_title(st, plot->title);
    const char *xlabel = st && st->xlabel ? st->xlabel : plot->xlabel;
    const char *ylabel = st && st->ylabel ? st->ylabel : plot->ylabel;
    enum jam_palette palette = st ? st->palette : JAM_PALETTE_OKABE_ITO;
    const size_t cols = map_columns(plot), rows = map_rows(plot);
    const double side = square_side(plot, page->width, page->height, k, title != NULL);
    const double cell_w = side + MAP_LEFT(k) + MAP_RIGHT(k),
                 cell_h = side + MAP_ABOVE(k) + MAP_BELOW(k);
    const double left = (page->width - (double)cols * cell_w) / 2,
                 top = title ? MAP_TITLE(k) : 4 * k;
    cairo_set_font_size(cr, page->font);
    for (size_t i = 0; i < plot->map_count; i++) {
        const struct jam_plot_map *m = &plot->maps[i];
        if (!m->columns || !m->rows)
            continue;
        double xa, xb, ya, yb, lo, hi;
        edges(m->x, m->columns, 0, &xa, &xb);
        double xmin = xa;
        edges(m->x, m->columns, m->columns - 1, &xa, &xb);
        edges(m->y, m->rows, 0, &ya, &yb);
        double ymin = ya;
        edges(m->y, m->rows, m->rows - 1, &ya, &yb);
        struct box b = { left + (double)(i % cols) * cell_w + MAP_LEFT(k),
                         top + (double)(i / cols) * cell_h + MAP_ABOVE(k), side,
                         plot->xmin < plot->xmax ? plot->xmin : xmin,
                         plot->xmin < plot->xmax ? plot->xmax : xb, ymin, yb };
        z_range(m, &lo, &hi);
        draw_cells(cr, m, &b, palette, lo, hi);
        draw_lines(cr, m, &b, palette);
        ticks(cr, &b, xlabel, ylabel, page->font);
        colour_bar(cr, m, b.x0 + side + 5 * k, b.y0, 6 * k, side, palette, lo, hi);
        if (m->title)
            jam_figure_text(cr, b.x0 + side / 2, b.y0 - 3 * k, m->title, 0.5, 1);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (has_legend(plot))
        legend(cr, plot, page, top + (double)rows * cell_h + MAP_LEGEND(k) / 2, palette);
    if (title)
        jam_figure_title(cr, page, page->width / 2, 4, title);
}
