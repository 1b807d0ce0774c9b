/*
 * The report: an A4 PDF that text flows through page by page.  One cursor
 * (the y of the next line) on one cairo context; whatever does not fit on
 * what is left of the page starts the next one.  The same calls make a web
 * page instead (report_html.c) when the report is made as one.  The PDF's creation date
 * is pinned, as for every figure, so equal reports are equal bytes.
 */
#include <cairo-pdf.h>
#include <stdlib.h>
#include <string.h>

#include "writer_internal.h"
#include "figure_surface.h"
#include "fonts.h"
#include "report_html.h"

#define PAGE_W 595.0
#define PAGE_H 842.0
#define MARGIN 56.0
#define TEXT_W (PAGE_W - 2 * MARGIN)
#define BODY_PT 9.5
#define MONO_PT 8.0
#define LEAD 1.35
#define MONO_FONT "DejaVu Sans Mono"

struct jam_report {
    struct jam_write_target out;
    cairo_surface_t *surface;
    cairo_t *cr;
    double y;        /* the top of the next line */
    unsigned pages;
    const char *title;
    struct figure_page page;
    struct report_html *html; /* the web page instead of the PDF, or NULL */
};

static void page_footer(jam_report *r)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%u", r->pages);
    cairo_save(r->cr);
    jam_fonts_settle();
    cairo_select_font_face(r->cr, FIGURE_FONT, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(r->cr, 8);
    cairo_set_source_rgb(r->cr, 0.4, 0.4, 0.4);
    jam_figure_text(r->cr, PAGE_W / 2, PAGE_H - MARGIN / 2, buf, 0.5, 0.5);
    if (r->title)
        jam_figure_text(r->cr, PAGE_W - MARGIN, MARGIN / 2, r->title, 1, 0.5);
    cairo_restore(r->cr);
}

void jam_report_new_page(jam_report *r)
{
    if (r->html)
        return;
    if (r->y > MARGIN) {
        cairo_show_page(r->cr);
        r->pages++;
        page_footer(r);
    }
    r->y = MARGIN;
}

/* Room for h points more on this page, or a new page. */
static void need(jam_report *r, double h)
{
    if (r->y + h > PAGE_H - MARGIN)
        jam_report_new_page(r);
}

enum jam_status jam_report_create(FILE *fp, const char *title, jam_report **report)
{
    struct jam_writer w = jam_writer_of_file(fp);
    return jam_report_create_to(&w, title, report);
}

enum jam_status jam_report_create_to(const struct jam_writer *to, const char *title,
                                     jam_report **report)
{
    jam_report *r = calloc(1, sizeof *r);
    *report = NULL;
    if (!r)
        return JAM_ENOMEM;
    jam_target_init(&r->out, to);
    r->title = title;
    r->page = (struct figure_page){ PAGE_W, PAGE_H, BODY_PT, 72 };
    r->surface = jam_figure_surface_create(JAM_FIGURE_PDF, &r->out, &r->page, title);
    r->cr = cairo_create(r->surface);
    if (cairo_status(r->cr) != CAIRO_STATUS_SUCCESS) {
        cairo_destroy(r->cr);
        cairo_surface_destroy(r->surface);
        free(r);
        return JAM_ENOMEM;
    }
    r->pages = 1;
    r->y = MARGIN;
    page_footer(r);
    *report = r;
    return JAM_OK;
}

enum jam_status jam_report_create_html_to(const struct jam_writer *to, const char *title,
                                          jam_report **report)
{
    jam_report *r = calloc(1, sizeof *r);
    *report = NULL;
    if (!r || !(r->html = jam_report_html_create(title))) {
        free(r);
        return JAM_ENOMEM;
    }
    jam_target_init(&r->out, to);
    r->title = title;
    r->pages = 1;
    *report = r;
    return JAM_OK;
}

void jam_report_anchor(jam_report *r, const char *id)
{
    if (r->html)
        jam_report_html_anchor(r->html, id);
}

unsigned jam_report_pages(const jam_report *r) { return r->pages; }

static void font(jam_report *r, bool mono, bool bold, double size)
{
    jam_fonts_settle();
    cairo_select_font_face(r->cr, mono ? MONO_FONT : FIGURE_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(r->cr, size);
}

static double text_width(cairo_t *cr, const char *s, size_t len)
{
    char buf[1024];
    if (len >= sizeof buf)
        len = sizeof buf - 1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    cairo_text_extents_t e;
    cairo_text_extents(cr, buf, &e);
    return e.x_advance;
}

/* Sets text wrapped to `width` from (x, y0), one line every `lead`
 * points; draws only when `draw`.  Returns the height used.  Breaks at
 * spaces (and inside a word longer than the line); '\n' breaks a line. */
static double flow(cairo_t *cr, const char *text, double x, double y0, double width,
                   double lead, bool draw)
{
    double y = y0;
    const char *p = text;
    while (*p) {
        size_t best = 0, i = 0;
        for (;;) {
            size_t word = i;
            while (p[word] == ' ')
                word++;
            while (p[word] && p[word] != ' ' && p[word] != '\n')
                word++;
            if (best && text_width(cr, p, word) > width)
                break;
            best = word;
            if (!p[word] || p[word] == '\n')
                break;
            i = word;
        }
        if (!best) {
            /* One word wider than the line: cut it where it overflows. */
            while (p[best] && p[best] != '\n' && text_width(cr, p, best + 1) <= width)
                best++;
            if (!best)
                best = 1;
        }
        if (draw) {
            char line[1024];
            size_t len = best < sizeof line - 1 ? best : sizeof line - 1;
            memcpy(line, p, len);
            line[len] = '\0';
            cairo_font_extents_t fe;
            cairo_font_extents(cr, &fe);
            cairo_move_to(cr, x, y + fe.ascent);
            cairo_show_text(cr, line);
        }
        y += lead;
        p += best;
        while (*p == ' ')
            p++;
        if (*p == '\n')
            p++;
    }
    return y - y0;
}

void jam_report_heading(jam_report *r, int level, const char *text)
{
    if (r->html) {
        jam_report_html_heading(r->html, level, text);
        return;
    }
    double size = level == 1 ? 16 : 11.5;
    if (level == 1)
        jam_report_new_page(r);
    font(r, false, true, size);
    double h = flow(r->cr, text, MARGIN, 0, TEXT_W, size * 1.25, false);
    need(r, h + (level == 1 ? 12 : 6) + 3 * BODY_PT * LEAD); /* keep it with what follows */
    r->y += level == 1 ? 0 : 6;
    cairo_set_source_rgb(r->cr, 0, 0, 0);
    r->y += flow(r->cr, text, MARGIN, r->y, TEXT_W, size * 1.25, true) + (level == 1 ? 8 : 3);
}

static void paragraph(jam_report *r, const char *text, bool mono, bool bold, double rgb[3])
{
    double size = mono ? MONO_PT : BODY_PT;
    font(r, mono, bold, size);
    cairo_set_source_rgb(r->cr, rgb[0], rgb[1], rgb[2]);
    /* Line by line, so a long paragraph runs on to the next page. */
    const char *p = text;
    while (*p) {
        const char *end = strchr(p, '\n');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        char *line = malloc(len + 1);
        if (!line)
            return;
        memcpy(line, p, len);
        line[len] = '\0';
        double h = flow(r->cr, line, MARGIN, 0, TEXT_W, size * LEAD, false);
        if (h > PAGE_H - 2 * MARGIN - (r->y - MARGIN) && h < PAGE_H - 2 * MARGIN)
            jam_report_new_page(r);
        font(r, mono, bold, size);
        cairo_set_source_rgb(r->cr, rgb[0], rgb[1], rgb[2]);
        r->y += flow(r->cr, line[0] ? line : " ", MARGIN, r->y, TEXT_W, size * LEAD, true);
        free(line);
        p += len + (end != NULL);
    }
    r->y += size * 0.5;
}

void jam_report_text(jam_report *r, const char *text, bool mono)
{
    if (r->html) {
        jam_report_html_text(r->html, text, mono);
        return;
    }
    double black[3] = { 0, 0, 0 };
    paragraph(r, text, mono, false, black);
}

static const double kind_rgb[3][3] = {
    { 0.0, 0.45, 0.2 }, { 0.8, 0.1, 0.1 }, { 0.4, 0.4, 0.4 },
};

void jam_report_verdict(jam_report *r, const char *text, int kind)
{
    if (r->html) {
        jam_report_html_verdict(r->html, text, kind);
        return;
    }
    double rgb[3];
    memcpy(rgb, kind_rgb[kind < 0 || kind > 2 ? 2 : kind], sizeof rgb);
    paragraph(r, text, false, true, rgb);
}

void jam_report_table(jam_report *r, size_t rows, size_t cols, const double *widths,
                      const char *const *cells, const int *row_kind)
{
    if (r->html) {
        jam_report_html_table(r->html, rows, cols, widths, cells, row_kind);
        return;
    }
    const double size = 7.5, lead = size * 1.3, pad = 3;
    for (size_t i = 0; i < rows; i++) {
        font(r, false, i == 0, size);
        double h = 0;
        for (size_t j = 0; j < cols; j++) {
            double hj = flow(r->cr, cells[i * cols + j], 0, 0, widths[j] * TEXT_W - 2 * pad,
                             lead, false);
            h = hj > h ? hj : h;
        }
        need(r, h + 2 * pad);
        double x = MARGIN;
        if (i == 0 || i % 2 == 0) {
            cairo_set_source_rgb(r->cr, i == 0 ? 0.85 : 0.95, i == 0 ? 0.85 : 0.95,
                                 i == 0 ? 0.85 : 0.95);
            cairo_rectangle(r->cr, MARGIN, r->y, TEXT_W, h + 2 * pad);
            cairo_fill(r->cr);
        }
        for (size_t j = 0; j < cols; j++) {
            int kind = row_kind && i > 0 && j + 1 == cols ? row_kind[i] : -1;
            if (kind >= 0 && kind <= 2)
                cairo_set_source_rgb(r->cr, kind_rgb[kind][0], kind_rgb[kind][1],
                                     kind_rgb[kind][2]);
            else
                cairo_set_source_rgb(r->cr, 0, 0, 0);
            flow(r->cr, cells[i * cols + j], x + pad, r->y + pad, widths[j] * TEXT_W - 2 * pad,
                 lead, true);
            x += widths[j] * TEXT_W;
        }
        r->y += h + 2 * pad;
    }
    r->y += BODY_PT * 0.8;
}

/* A grid's cell size and extent: cells of at most 7 points, narrower for
 * wide rows so the grid fits the text width. */
static void grid_size(cairo_t *cr, const struct jam_report_grid *g, double *cell,
                      double *label_w, double *w, double *h)
{
    size_t n = g->rows ? strlen(g->cells[0]) : 0;
    *label_w = 0;
    for (size_t i = 0; g->row_labels && i < g->rows; i++) {
        double lw = text_width(cr, g->row_labels[i], strlen(g->row_labels[i])) + 4;
        *label_w = lw > *label_w ? lw : *label_w;
    }
    double c = n <= 16 ? 10 : 7;
    if (n && c * (double)n + *label_w > TEXT_W)
        c = (TEXT_W - *label_w) / (double)n;
    *cell = c;
    double lw = g->label ? text_width(cr, g->label, strlen(g->label)) : 0;
    *w = *label_w + c * (double)n;
    *w = lw > *w ? lw : *w;
    *h = 11 + c * (double)g->rows;
}

static void draw_grid(cairo_t *cr, const struct jam_report_grid *g, double x, double y)
{
    double cell, label_w, w, h;
    grid_size(cr, g, &cell, &label_w, &w, &h);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (g->label)
        jam_figure_text(cr, x, y, g->label, 0, 0);
    y += 11;
    for (size_t i = 0; i < g->rows; i++) {
        const char *row = g->cells[i];
        if (g->row_labels) {
            cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
            jam_figure_text(cr, x + label_w - 4, y + cell * ((double)i + 0.5), g->row_labels[i],
                            1, 0.5);
        }
        for (size_t j = 0; row[j]; j++) {
            double cx = x + label_w + cell * (double)j, cy = y + cell * (double)i;
            static const double fill[4][3] = {
                { 1, 1, 1 }, { 0.1, 0.1, 0.1 }, { 0.835, 0.369, 0.0 }, { 0.337, 0.706, 0.914 },
            };
            int k = row[j] >= '0' && row[j] <= '3' ? row[j] - '0' : 0;
            cairo_set_source_rgb(cr, fill[k][0], fill[k][1], fill[k][2]);
            cairo_rectangle(cr, cx, cy, cell, cell);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
            cairo_set_line_width(cr, 0.3);
            cairo_stroke(cr);
        }
    }
}

void jam_report_grids(jam_report *r, const struct jam_report_grid *grids, size_t count,
                      const char *caption)
{
    if (r->html) {
        jam_report_html_grids(r->html, grids, count, caption);
        return;
    }
    /* The caption stays with the last row of grids. */
    double caption_h = 0;
    if (caption) {
        font(r, false, false, BODY_PT);
        caption_h = flow(r->cr, caption, 0, 0, TEXT_W, BODY_PT * LEAD, false) + BODY_PT * 0.5;
    }
    font(r, false, false, 7);
    double x = MARGIN, row_h = 0;
    for (size_t i = 0; i < count; i++) {
        double cell, label_w, w, h;
        grid_size(r->cr, &grids[i], &cell, &label_w, &w, &h);
        if (x > MARGIN && x + w > MARGIN + TEXT_W) {
            r->y += row_h + 8;
            x = MARGIN;
            row_h = 0;
        }
        if (x == MARGIN) {
            /* This row's height: the tallest of the grids that fit on it. */
            double rh = h, rx = MARGIN + w + 18;
            for (size_t j = i + 1; j < count; j++) {
                double cj, lj, wj, hj;
                grid_size(r->cr, &grids[j], &cj, &lj, &wj, &hj);
                if (rx + wj > MARGIN + TEXT_W)
                    break;
                rh = hj > rh ? hj : rh;
                rx += wj + 18;
            }
            need(r, rh + 6 + caption_h);
        }
        font(r, false, false, 7);
        draw_grid(r->cr, &grids[i], x, r->y);
        x += w + 18;
        row_h = h > row_h ? h : row_h;
    }
    r->y += row_h + 6;
    if (caption) {
        double grey[3] = { 0.2, 0.2, 0.2 };
        paragraph(r, caption, false, false, grey);
    }
}

void jam_report_plot(jam_report *r, const struct jam_plot *plot, const char *caption)
{
    if (r->html) {
        jam_report_html_plot(r->html, plot, caption);
        return;
    }
    /* One column, 1.4 times the paper's size so its text reads at 10 pt. */
    const double scale = 1.4;
    need(r, FIGURE_HEIGHT_PT * scale + 4);
    cairo_save(r->cr);
    cairo_translate(r->cr, MARGIN + (TEXT_W - FIGURE_WIDTH_PT * scale) / 2, r->y);
    cairo_scale(r->cr, scale, scale);
    font(r, false, false, FIGURE_FONT_PT);
    cairo_set_source_rgb(r->cr, 0, 0, 0);
    struct figure_page page;
    jam_figure_page(NULL, FIGURE_HEIGHT_PT, &page);
    jam_plot_draw(r->cr, plot, &page);
    cairo_restore(r->cr);
    r->y += FIGURE_HEIGHT_PT * scale + 4;
    if (caption) {
        double grey[3] = { 0.2, 0.2, 0.2 };
        paragraph(r, caption, false, false, grey);
    }
}

enum jam_status jam_report_finish(jam_report *r, char *why, size_t why_len)
{
    if (r->html) {
        enum jam_status st = jam_report_html_finish(r->html, &r->out, why, why_len);
        free(r);
        return st;
    }
    cairo_destroy(r->cr);
    enum jam_status st = jam_figure_surface_finish(r->surface, JAM_FIGURE_PDF, &r->out, &r->page,
                                                   why, why_len);
    free(r);
    return st;
}
