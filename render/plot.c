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

#include "figure_surface.h"

#define WIDTH_PT FIGURE_WIDTH_PT
#define HEIGHT_PT FIGURE_HEIGHT_PT  /* 2.6 in */

static const double series_rgb[][3] = {
    { 0, 0, 0 },                            /* theory */
    { 0.122, 0.467, 0.706 }, { 1.0, 0.498, 0.055 }, { 0.173, 0.627, 0.173 },
    { 0.839, 0.153, 0.157 }, { 0.580, 0.404, 0.741 },
};

/* A tick step of 1, 2 or 5 times a power of ten giving about 5 ticks. */
double jam_figure_tick_step(double span)
{
    double raw = span / 5, p = pow(10, floor(log10(raw))), f = raw / p;
    return p * (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10);
}

void jam_figure_format_tick(char *buf, size_t len, double v, double step)
{
    int decimals = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (fabs(v) < step * 1e-9)
        v = 0;
    snprintf(buf, len, "%.*f", decimals, v);
}

struct frame {
    double x0, y0, w, h;       /* the panel's plotting area, points */
    double xmin, xmax, ymin, ymax;
};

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
    const double *c = series_rgb[s->colour % (sizeof series_rgb / sizeof series_rgb[0])];
    cairo_save(cr);
    cairo_rectangle(cr, f->x0, f->y0, f->w, f->h);
    cairo_clip(cr);
    if (s->kind == JAM_SERIES_BAND && s->lo && s->hi && s->count) {
        cairo_set_source_rgba(cr, c[0], c[1], c[2], 0.25);
        for (size_t k = 0; k < s->count; k++)
            (k ? cairo_line_to : cairo_move_to)(cr, px(f, s->x[k]), py(f, s->hi[k]));
        for (size_t k = s->count; k-- > 0;)
            cairo_line_to(cr, px(f, s->x[k]), py(f, s->lo[k]));
        cairo_close_path(cr);
        cairo_fill(cr);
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

static void draw_panel(cairo_t *cr, const struct jam_plot *plot, const struct jam_plot_panel *p,
                       const struct frame *f, bool x_labels, bool legend)
{
    cairo_set_line_width(cr, 0.6);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, f->x0, f->y0, f->w, f->h);
    cairo_stroke(cr);
    char buf[32];
    double xs = jam_figure_tick_step(f->xmax - f->xmin), ys = jam_figure_tick_step(f->ymax - f->ymin);
    for (double v = ceil(f->xmin / xs - 1e-9) * xs; v <= f->xmax + xs * 1e-9; v += xs) {
        cairo_move_to(cr, px(f, v), f->y0 + f->h);
        cairo_line_to(cr, px(f, v), f->y0 + f->h - 2.5);
        cairo_stroke(cr);
        if (x_labels) {
            jam_figure_format_tick(buf, sizeof buf, v, xs);
            jam_figure_text(cr, px(f, v), f->y0 + f->h + 2.5, buf, 0.5, 0);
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
    if (p->ylabel) {
        cairo_save(cr);
        cairo_translate(cr, 8, f->y0 + f->h / 2);
        cairo_rotate(cr, -M_PI / 2);
        cairo_set_source_rgb(cr, 0, 0, 0);
        jam_figure_text(cr, 0, 0, p->ylabel, 0.5, 0.5);
        cairo_restore(cr);
    }
    if (!legend)
        return;
    /* The legend, top right inside the panel, on white. */
    double lh = FIGURE_FONT_PT + 2, wmax = 0;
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
        const double *c = series_rgb[s->colour % (sizeof series_rgb / sizeof series_rgb[0])];
        double yy = ly + 2 + lh * ((double)row + 0.5);
        cairo_set_source_rgb(cr, c[0], c[1], c[2]);
        double dash[] = { 2.5, 1.5 };
        cairo_set_dash(cr, dash, s->dashed ? 2 : 0, 0);
        cairo_move_to(cr, lx - bw + 3, yy);
        cairo_line_to(cr, lx - bw + 13, yy);
        cairo_stroke(cr);
        cairo_set_dash(cr, dash, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        jam_figure_text(cr, lx - bw + 16, yy, s->label, 0, 0.5);
        row++;
    }
    (void)plot;
}

void jam_plot_draw(cairo_t *cr, const struct jam_plot *plot)
{
    const double left = 38, right = 8, top = plot->title ? 16 : 6, bottom = 26;
    double total = HEIGHT_PT - top - bottom, gap = plot->panel_count > 1 ? 6 : 0;
    double main_h = plot->panel_count > 1 ? (total - gap) * 2 / 3 : total;
    for (size_t i = 0; i < plot->panel_count; i++) {
        const struct jam_plot_panel *p = &plot->panels[i];
        struct frame f = { left, top + (i ? main_h + gap : 0), WIDTH_PT - left - right,
                           i ? total - gap - main_h : main_h, plot->xmin, plot->xmax,
                           p->ymin, p->ymax };
        if (p->ymin == p->ymax)
            data_range(p, &f.ymin, &f.ymax);
        draw_panel(cr, plot, p, &f, i + 1 == plot->panel_count, i == 0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (plot->xlabel)
        jam_figure_text(cr, left + (WIDTH_PT - left - right) / 2, HEIGHT_PT - 3, plot->xlabel, 0.5, 1);
    if (plot->title)
        jam_figure_title(cr, left + (WIDTH_PT - left - right) / 2, 4, plot->title);
}

enum jam_status jam_plot_write(const struct jam_plot *plot, enum jam_figure_format format,
                               FILE *fp, char *why, size_t why_len)
{
    cairo_surface_t *surface = jam_figure_surface_create(format, fp, WIDTH_PT, HEIGHT_PT,
                                                     plot->title);
    cairo_t *cr = jam_figure_context(surface, format);
    jam_plot_draw(cr, plot);
    cairo_destroy(cr);
    return jam_figure_surface_finish(surface, format, fp, why, why_len);
}
