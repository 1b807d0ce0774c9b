/*
 * Line plots for papers, drawn with cairo: axes with ticks at 1-2-5 steps,
 * tick labels, axis labels, a title, a legend, bands, and an optional
 * residual panel under the main one.  One code path for every format: a
 * cairo PDF, SVG or image surface, writing through a stream function to
 * the caller's FILE; the surface's status is checked once, after it is
 * finished.  The PDF's creation date is pinned, so equal plots give equal
 * bytes.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "writer_internal.h"
#include "figure_surface.h"

#define HEIGHT_PT FIGURE_HEIGHT_PT  /* 2.6 in */

/* A tick step of 1, 2 or 5 times a power of ten giving about 5 ticks. */
double jam_figure_tick_step(double span)
{
    double raw = span / 5, p = pow(10, floor(log10(raw))), f = raw / p;
    return p * (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10);
}

void jam_figure_format_tick(char *buf, size_t len, double v, double step)
{
    if (fabs(v) < step * 1e-9)
        v = 0;
    /* From ten thousand on, in SI multiples (20k, 1.5M, 2G): six-digit
     * labels would run into each other. */
    static const struct { double unit; const char *suffix; } si[] = {
        { 1e9, "G" }, { 1e6, "M" }, { 1e3, "k" },
    };
    if (fabs(v) >= 1e4 && step >= 100)
        for (size_t i = 0; i < sizeof si / sizeof si[0]; i++)
            if (fabs(v) >= si[i].unit) {
                double u = step / si[i].unit;
                int d = u >= 1 ? 0 : (int)ceil(-log10(u) - 1e-9);
                /* 1.50M reads as 1.5M, 2.0M as 2M. */
                char num[40];
                snprintf(num, sizeof num, "%.*f", d, v / si[i].unit);
                size_t n = strlen(num);
                if (strchr(num, '.')) {
                    while (n > 0 && num[n - 1] == '0')
                        num[--n] = '\0';
                    if (n > 0 && num[n - 1] == '.')
                        num[--n] = '\0';
                }
                snprintf(buf, len, "%s%s", num, si[i].suffix);
                return;
            }
    int decimals = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    snprintf(buf, len, "%.*f", decimals, v);
}

struct frame {
    double x0, y0, w, h;       /* the panel's plotting area, points */
    double xmin, xmax, ymin, ymax;
    double page_w;             /* the page's width: no text beyond it */
    enum jam_palette palette;
    double font;
};

static void series_colour(const struct frame *f, const struct jam_plot_series *s, double rgb[3])
{
    jam_figure_series_rgb(f->palette, s->colour, rgb);
}

static double px(const struct frame *f, double x)
{
    return f->x0 + (x - f->xmin) / (f->xmax - f->xmin) * f->w;
}

static double py(const struct frame *f, double y)
{
    return f->y0 + f->h - (y - f->ymin) / (f->ymax - f->ymin) * f->h;
}

void jam_figure_text(cairo_t *cr, double x, double y, const char *s, double ax, double ay)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    cairo_move_to(cr, x - e.width * ax - e.x_bearing, y - e.height * ay - e.y_bearing);
    cairo_show_text(cr, s);
}

static void data_range(const struct jam_plot_panel *p, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t i = 0; i < p->count; i++)
        for (size_t k = 0; k < p->series[i].count; k++) {
            const struct jam_plot_series *s = &p->series[i];
            double a = s->lo ? s->lo[k] : s->y[k], b = s->hi ? s->hi[k] : s->y[k];
            double v[3] = { s->y[k], a, b };
            for (int j = 0; j < 3; j++)
                if (isfinite(v[j])) {
                    *lo = v[j] < *lo ? v[j] : *lo;
                    *hi = v[j] > *hi ? v[j] : *hi;
                }
        }
    if (!isfinite(*lo)) {
        *lo = 0;
        *hi = 1;
    }
    if (*hi - *lo < 1e-12) {
        *lo -= 0.5;
        *hi += 0.5;
    }
    double pad = (*hi - *lo) * 0.05;
    *lo -= pad;
    *hi += pad;
}

static void draw_series(cairo_t *cr, const struct frame *f, const struct jam_plot_series *s)
{
    double c[3];
    series_colour(f, s, c);
    cairo_save(cr);
    cairo_rectangle(cr, f->x0, f->y0, f->w, f->h);
    cairo_clip(cr);
    if (s->kind == JAM_SERIES_BAND && s->lo && s->hi) {
        /* Each run of points with both bounds, a polygon of its own. */
        cairo_set_source_rgba(cr, c[0], c[1], c[2], 0.25);
        for (size_t a = 0; a < s->count;) {
            if (!isfinite(s->lo[a]) || !isfinite(s->hi[a])) {
                a++;
                continue;
            }
            size_t b = a;
            while (b < s->count && isfinite(s->lo[b]) && isfinite(s->hi[b]))
                b++;
            for (size_t k = a; k < b; k++)
                (k > a ? cairo_line_to : cairo_move_to)(cr, px(f, s->x[k]), py(f, s->hi[k]));
            for (size_t k = b; k-- > a;)
                cairo_line_to(cr, px(f, s->x[k]), py(f, s->lo[k]));
            cairo_close_path(cr);
            cairo_fill(cr);
            a = b;
        }
    }
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    if (s->kind == JAM_SERIES_ERRORBARS && s->lo && s->hi) {
        /* The bars, then the discs over them; a cap a little wider. */
        cairo_set_line_width(cr, 0.6);
        for (size_t k = 0; k < s->count; k++) {
            if (!isfinite(s->lo[k]) || !isfinite(s->hi[k]))
                continue;
            double x = px(f, s->x[k]), a = py(f, s->lo[k]), b = py(f, s->hi[k]);
            cairo_move_to(cr, x, a);
            cairo_line_to(cr, x, b);
            cairo_move_to(cr, x - 1.2, a);
            cairo_line_to(cr, x + 1.2, a);
            cairo_move_to(cr, x - 1.2, b);
            cairo_line_to(cr, x + 1.2, b);
        }
        cairo_stroke(cr);
    }
    if (s->kind == JAM_SERIES_POINTS || s->kind == JAM_SERIES_ERRORBARS) {
        for (size_t k = 0; k < s->count; k++) {
            cairo_new_sub_path(cr);
            cairo_arc(cr, px(f, s->x[k]), py(f, s->y[k]), 1.1, 0, 2 * M_PI);
        }
        cairo_fill(cr);
    } else {
        bool open = false;
        for (size_t k = 0; k < s->count; k++) {
            if (!isfinite(s->y[k])) {
                open = false;
                continue;
            }
            (open ? cairo_line_to : cairo_move_to)(cr, px(f, s->x[k]), py(f, s->y[k]));
            open = true;
        }
        double dash[] = { 2.5, 1.5 };
        cairo_set_dash(cr, dash, s->dashed ? 2 : 0, 0);
        cairo_set_line_width(cr, 0.9);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

/* The centre x of a label centred at x, moved in so that it ends a point
 * inside a page `page_w` wide. */
static double inside(cairo_t *cr, const char *text, double x, double page_w)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, text, &e);
    double half = e.x_advance / 2;
    if (x + half > page_w - 1)
        x = page_w - 1 - half;
    if (x - half < 1)
        x = 1 + half;
    return x;
}

/* The legend's sample of a series, drawn the way its data are: a line
 * (dashed or not), a disc, a disc on a bar, a band under its line. */
static void legend_sample(cairo_t *cr, const struct jam_plot_series *s, const double c[3],
                          double x, double y)
{
    double dash[] = { 2.5, 1.5 };
    if (s->kind == JAM_SERIES_BAND) {
        cairo_set_source_rgba(cr, c[0], c[1], c[2], 0.25);
        cairo_rectangle(cr, x, y - 2.5, 10, 5);
        cairo_fill(cr);
        bool line = false;
        for (size_t k = 0; k < s->count && !line; k++)
            line = isfinite(s->y[k]);
        if (!line)
            return;
    }
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    if (s->kind == JAM_SERIES_POINTS || s->kind == JAM_SERIES_ERRORBARS) {
        if (s->kind == JAM_SERIES_ERRORBARS) {
            cairo_set_line_width(cr, 0.6);
            cairo_move_to(cr, x + 5, y - 2.5);
            cairo_line_to(cr, x + 5, y + 2.5);
            cairo_stroke(cr);
        }
        cairo_new_sub_path(cr);
        cairo_arc(cr, x + 5, y, 1.4, 0, 2 * M_PI);
        cairo_fill(cr);
        return;
    }
    cairo_set_dash(cr, dash, s->dashed ? 2 : 0, 0);
    cairo_set_line_width(cr, 0.9);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + 10, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
}

static void draw_panel(cairo_t *cr, const struct jam_plot *plot, const struct jam_plot_panel *p,
                       const struct frame *f, bool x_labels, bool legend)
{
    cairo_set_line_width(cr, 0.6);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, f->x0, f->y0, f->w, f->h);
    cairo_stroke(cr);
    char buf[32];
    /* About five ticks; on a short panel (a residual) half as many, so the
     * labels keep apart. */
    double xs = jam_figure_tick_step(f->xmax - f->xmin),
           ys = jam_figure_tick_step((f->ymax - f->ymin) * (f->h < 6 * f->font ? 2 : 1));
    for (double v = ceil(f->xmin / xs - 1e-9) * xs; v <= f->xmax + xs * 1e-9; v += xs) {
        cairo_move_to(cr, px(f, v), f->y0 + f->h);
        cairo_line_to(cr, px(f, v), f->y0 + f->h - 2.5);
        cairo_stroke(cr);
        if (x_labels) {
            jam_figure_format_tick(buf, sizeof buf, v, xs);
            jam_figure_text(cr, inside(cr, buf, px(f, v), f->page_w), f->y0 + f->h + 2.5, buf,
                            0.5, 0);
        }
    }
    for (double v = ceil(f->ymin / ys - 1e-9) * ys; v <= f->ymax + ys * 1e-9; v += ys) {
        cairo_move_to(cr, f->x0, py(f, v));
        cairo_line_to(cr, f->x0 + 2.5, py(f, v));
        cairo_stroke(cr);
        jam_figure_format_tick(buf, sizeof buf, v, ys);
        jam_figure_text(cr, f->x0 - 2.5, py(f, v), buf, 1, 0.5);
    }
    if (p->zero_line && f->ymin < 0 && f->ymax > 0) {
        cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
        cairo_move_to(cr, f->x0, py(f, 0));
        cairo_line_to(cr, f->x0 + f->w, py(f, 0));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
    }
    for (size_t i = 0; i < p->count; i++)
        draw_series(cr, f, &p->series[i]);
    const char *ylabel = legend && plot->style && plot->style->ylabel ? plot->style->ylabel
                                                                      : p->ylabel;
    if (ylabel) {
        cairo_save(cr);
        cairo_translate(cr, f->font * 1.07, f->y0 + f->h / 2);
        cairo_rotate(cr, -M_PI / 2);
        cairo_set_source_rgb(cr, 0, 0, 0);
        jam_figure_text(cr, 0, 0, ylabel, 0.5, 0.5);
        cairo_restore(cr);
    }
    if (!legend)
        return;
    /* The legend, top right inside the panel, on white. */
    double lh = f->font + 2, wmax = 0;
    size_t entries = 0;
    for (size_t i = 0; i < p->count; i++) {
        if (!p->series[i].label)
            continue;
        cairo_text_extents_t e;
        cairo_text_extents(cr, p->series[i].label, &e);
        wmax = e.x_advance > wmax ? e.x_advance : wmax;
        entries++;
    }
    if (!entries)
        return;
    double bw = wmax + 18, bh = (double)entries * lh + 3;
    double lx = p->legend_low ? f->x0 + 4 + bw : f->x0 + f->w - 4;
    double ly = p->legend_low ? f->y0 + f->h - 4 - bh : f->y0 + 4;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, lx - bw, ly, bw, bh);
    cairo_fill(cr);
    size_t row = 0;
    for (size_t i = 0; i < p->count; i++) {
        const struct jam_plot_series *s = &p->series[i];
        if (!s->label)
            continue;
        double c[3];
        series_colour(f, s, c);
        double yy = ly + 2 + lh * ((double)row + 0.5);
        legend_sample(cr, s, c, lx - bw + 3, yy);
        cairo_set_source_rgb(cr, 0, 0, 0);
        jam_figure_text(cr, lx - bw + 16, yy, s->label, 0, 0.5);
        row++;
    }
    (void)plot;
}

void jam_plot_draw(cairo_t *cr, const struct jam_plot *plot, const struct figure_page *page)
{
    if (plot->map_count) {
        jam_plot_map_draw(cr, plot, page);
        return;
    }
    /* Margins in the text's size, so a larger font keeps its room. */
    const double k = page->font / FIGURE_FONT_PT;
    const char *title = jam_figure_style_title(plot->style, plot->title);
    const char *xlabel = plot->style && plot->style->xlabel ? plot->style->xlabel : plot->xlabel;
    const double left = 38 * k, right = 8 * k, top = title ? 16 * k : 6 * k, bottom = 26 * k;
    double total = page->height - top - bottom, gap = plot->panel_count > 1 ? 6 : 0;
    double main_h = plot->panel_count > 1 ? (total - gap) * 2 / 3 : total;
    cairo_set_font_size(cr, page->font);
    for (size_t i = 0; i < plot->panel_count; i++) {
        const struct jam_plot_panel *p = &plot->panels[i];
        struct frame f = { left, top + (i ? main_h + gap : 0), page->width - left - right,
                           i ? total - gap - main_h : main_h, plot->xmin, plot->xmax,
                           p->ymin, p->ymax, page->width,
                           plot->style ? plot->style->palette : JAM_PALETTE_OKABE_ITO,
                           page->font };
        if (p->ymin == p->ymax)
            data_range(p, &f.ymin, &f.ymax);
        draw_panel(cr, plot, p, &f, i + 1 == plot->panel_count, i == 0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (xlabel)
        jam_figure_text(cr, left + (page->width - left - right) / 2, page->height - 3, xlabel,
                        0.5, 1);
    if (title)
        jam_figure_title(cr, page, left + (page->width - left - right) / 2, 4, title);
}

enum jam_status jam_plot_write(const struct jam_plot *plot, enum jam_figure_format format,
                               FILE *fp, char *why, size_t why_len)
{
    struct jam_writer w = jam_writer_of_file(fp);
    return jam_plot_write_to(plot, format, &w, why, why_len);
}

enum jam_status jam_plot_write_to(const struct jam_plot *plot, enum jam_figure_format format,
                                  const struct jam_writer *to, char *why, size_t why_len)
{
    struct jam_write_target out;
    jam_target_init(&out, to);
    struct figure_page page;
    if (plot->map_count)
        jam_plot_map_page(plot, &page);
    else
        jam_figure_page(plot->style, HEIGHT_PT, &page);
    cairo_surface_t *surface = jam_figure_surface_create(format, &out, &page,
                                                         jam_figure_style_title(plot->style,
                                                                                plot->title));
    cairo_t *cr = jam_figure_context(surface, format, &page);
    jam_plot_draw(cr, plot, &page);
    cairo_destroy(cr);
    return jam_figure_surface_finish(surface, format, &out, &page, why, why_len);
}
