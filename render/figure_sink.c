/*
 * The space-time diagram as a figure (diagram --axes): the raster embedded
 * as an image drawn with nearest-neighbour filtering, so cells stay crisp;
 * axes in sites and steps with ticks and labels, a title, a legend of the
 * style's colours, and tracer world lines as vector staircases, split at
 * the ring's edges rather than drawn across the figure; with `worldlines`,
 * every particle's path too (a speedy particle's jump is one slanted
 * segment).  A road's figure is one panel per row, side by side as in its
 * PNG, each with its own site axis.  A figure needs the whole picture before it can be drawn, so
 * this sink keeps the image (at most 2048 x 2048 pixels, area-averaged
 * above that), the tracers' path and the particles' moves.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "writer_internal.h"
#include "figure_surface.h"
#include "frame_moves.h"
#include "raster.h"
#include "sink_internal.h"
#include "fonts.h"

#define IMAGE_MAX 2048
/* World lines beyond this many segments would be an unreadable smear. */
#define MOVES_MAX (UINT64_C(1) << 20)

struct particle_move {
    uint32_t x;
    int32_t d;
};

struct figure_sink {
    jam_sink base;
    struct jam_write_target out;
    enum jam_figure_format format;
    const struct jam_diagram_options *opt;
    struct jam_diagram_options raster_opt;
    const char *title;
    struct raster *raster;
    cairo_surface_t *image;
    uint32_t *pixels;
    int image_stride;            /* in uint32 */
    uint64_t row;                /* image rows written */
    size_t sites, rows, tracers;
    uint64_t frames, seen;
    struct jam_frame_tracer *path; /* frames x tracers */
    bool periodic;
    struct particle_move *moves;   /* every particle of frames 0..T-1 */
    size_t move_count;
    size_t *frame_moves_end;       /* frames entries: end of frame t's moves */
};

struct legend_item {
    const char *label;
    struct rgb c;
    bool line;     /* a tracer: drawn as its world line is */
};

/* The legend's entries: the style's cell colours, then the tracers by
 * their direction (the sign of their jumps), numbered only when two go
 * the same way.  names[] holds the tracers' labels. */
/* Whether the figure's cells are area-averaged into grey levels (the
 * paper, holes and density styles): the colour bar says what a grey is. */
static bool grey_averages(const struct figure_sink *s)
{
    return jam_raster_layout(s->raster)->scale == 0 && s->opt->style != JAM_STYLE_FLOW;
}

static size_t legend_items(const struct figure_sink *s, struct legend_item items[12],
                           char names[8][24])
{
    const struct style_palette *p = jam_palette_of(s->opt->style);
    size_t count = 0;
    if (grey_averages(s)) {
        /* the colour bar instead */
    } else if (s->opt->style == JAM_STYLE_FLOW) {
        items[count++] = (struct legend_item){ "moving", p->colours[p->entry[CELL_MOVING]], 0 };
        items[count++] = (struct legend_item){ "blocked", p->colours[p->entry[CELL_BLOCKED]],
                                               0 };
        if (s->rows > 1)
            items[count++] = (struct legend_item){ "changing rows", jam_lane_change_colour, 0 };
    } else if (s->opt->style == JAM_STYLE_HOLES) {
        items[count++] = (struct legend_item){ "empty place", p->colours[p->entry[CELL_HOLE]],
                                               0 };
    } else if (s->opt->style == JAM_STYLE_PAPER) {
        items[count++] = (struct legend_item){ "particle", p->colours[p->entry[CELL_MOVING]],
                                               0 };
    }
    int dir[8] = { 0 };
    size_t same[2] = { 0, 0 }, seen[2] = { 0, 0 };
    for (size_t i = 0; i < s->tracers && i < 8; i++) {
        for (uint64_t t = 0; t < s->frames && !dir[i]; t++) {
            int64_t j = s->path[t * s->tracers + i].jump;
            dir[i] = j > 0 ? 1 : j < 0 ? -1 : 0;
        }
        same[dir[i] < 0]++;
    }
    for (size_t i = 0; i < s->tracers && i < 8 && count < 12; i++) {
        size_t d = dir[i] < 0, nth = ++seen[d];
        const char *name = dir[i] ? (d ? "backward tracer" : "forward tracer") : "tracer";
        if (same[d] > 1)
            snprintf(names[i], sizeof names[i], "%s %zu", name, nth);
        else
            snprintf(names[i], sizeof names[i], "%s", name);
        items[count++] = (struct legend_item){ names[i], jam_tracer_colours[i % 8], true };
    }
    return count;
}

/* The rows the legend takes on a page `width` wide from x = left. */
static unsigned legend_rows(cairo_t *cr, const struct legend_item *items, size_t count,
                            double left, double width)
{
    unsigned rows = count ? 1 : 0;
    double lx = left;
    for (size_t i = 0; i < count; i++) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, items[i].label, &e);
        double need = (items[i].line ? 12 : 7) + e.x_advance;
        if (lx > left && lx + need > width - 2) {
            rows++;
            lx = left;
        }
        lx += need + 8;
    }
    return rows;
}

/* The legend from (left, y), wrapping onto rows `lead` apart. */
static void draw_legend(cairo_t *cr, const struct legend_item *items, size_t count, double left,
                        double y, double width, double lead)
{
    double lx = left, ly = y;
    for (size_t i = 0; i < count; i++) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, items[i].label, &e);
        double sample = items[i].line ? 12 : 7;
        if (lx > left && lx + sample + e.x_advance > width - 2) {
            lx = left;
            ly += lead;
        }
        const struct rgb c = items[i].c;
        if (items[i].line) {
            /* As the world line: the colour on a white halo. */
            cairo_set_line_width(cr, 2.2);
            cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
            cairo_move_to(cr, lx, ly);
            cairo_line_to(cr, lx + 9, ly);
            cairo_stroke(cr);
            cairo_set_line_width(cr, 1.0);
            cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
            cairo_move_to(cr, lx, ly);
            cairo_line_to(cr, lx + 9, ly);
            cairo_stroke(cr);
        } else {
            cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
            cairo_rectangle(cr, lx, ly - 2.5, 5, 5);
            cairo_fill(cr);
            cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
            cairo_set_line_width(cr, 0.3);
            cairo_rectangle(cr, lx, ly - 2.5, 5, 5);
            cairo_stroke(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        jam_figure_text(cr, lx + sample, ly, items[i].label, 0, 0.5);
        lx += sample + e.x_advance + 8;
    }
}

/* The colour bar of an averaged diagram, right of the panel: the grey of
 * each share of occupied (or, for holes, empty) cells, with the contrast's
 * range at its ends. */
static void colour_bar(cairo_t *cr, const struct figure_sink *s, double x, double y, double bw,
                       double bh)
{
    const struct style_palette *p = jam_palette_of(s->opt->style);
    const struct rgb lo_c = p->colours[p->entry[CELL_HOLE]],
                     hi_c = p->colours[p->entry[CELL_MOVING]];
    double lo = 0, hi = 1;
    if (s->opt->contrast_hi > s->opt->contrast_lo) {
        lo = s->opt->contrast_lo;
        hi = s->opt->contrast_hi;
    }
    /* Holes draw the empty places dark: the bar goes the same way. */
    bool holes = s->opt->style == JAM_STYLE_HOLES;
    cairo_pattern_t *g = cairo_pattern_create_linear(0, y + bh, 0, y);
    cairo_pattern_add_color_stop_rgb(g, 0, lo_c.r / 255.0, lo_c.g / 255.0, lo_c.b / 255.0);
    cairo_pattern_add_color_stop_rgb(g, 1, hi_c.r / 255.0, hi_c.g / 255.0, hi_c.b / 255.0);
    cairo_set_source(cr, g);
    cairo_rectangle(cr, x, y, bw, bh);
    cairo_fill(cr);
    cairo_pattern_destroy(g);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.5);
    cairo_rectangle(cr, x, y, bw, bh);
    cairo_stroke(cr);
    char buf[32];
    double step = jam_figure_tick_step(hi - lo), widest = 0;
    for (double v = ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
        double yy = y + bh - (v - lo) / (hi - lo) * bh;
        cairo_move_to(cr, x + bw, yy);
        cairo_line_to(cr, x + bw + 2, yy);
        cairo_stroke(cr);
        jam_figure_format_tick(buf, sizeof buf, holes ? 1 - v : v, step);
        jam_figure_text(cr, x + bw + 3, yy, buf, 0, 0.5);
        cairo_text_extents_t e;
        cairo_text_extents(cr, buf, &e);
        widest = e.x_advance > widest ? e.x_advance : widest;
    }
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    cairo_save(cr);
    cairo_translate(cr, x + bw + 3 + widest + 2 + fe.height / 2, y + bh / 2);
    cairo_rotate(cr, -M_PI / 2);
    jam_figure_text(cr, 0, 0, holes ? "empty share" : "occupied share", 0.5, 0.5);
    cairo_restore(cr);
}

static uint32_t pack_rgb(struct rgb c)
{
    return (uint32_t)c.r << 16 | (uint32_t)c.g << 8 | c.b;
}

/* One raster row into the image, whatever its sample layout. */
static enum jam_status keep_row(void *ctx, const uint8_t *row)
{
    struct figure_sink *s = ctx;
    const struct jam_raster_layout *l = jam_raster_layout(s->raster);
    uint32_t *out = s->pixels + s->row++ * (size_t)s->image_stride;
    for (uint64_t x = 0; x < l->width; x++) {
        unsigned v;
        switch (l->format) {
        case RASTER_GREY1:
            v = (row[x / 8] >> (7 - x % 8)) & 1;
            out[x] = v ? 0xffffff : 0;
            break;
        case RASTER_INDEXED: {
            unsigned per = 8 / l->bit_depth;
            v = (row[x / per] >> (8 - l->bit_depth * (x % per + 1))) & ((1u << l->bit_depth) - 1);
            out[x] = pack_rgb(jam_raster_entry_colour(l, v));
            break;
        }
        case RASTER_GREY8:
            out[x] = (uint32_t)row[x] * 0x010101u;
            break;
        case RASTER_RGB8:
            out[x] = (uint32_t)row[3 * x] << 16 | (uint32_t)row[3 * x + 1] << 8 | row[3 * x + 2];
            break;
        case RASTER_DENSITY: /* never made for a figure */
            out[x] = 0;
            break;
        }
    }
    return JAM_OK;
}

static enum jam_status fig_begin(jam_sink *base, const struct jam_sink_info *info)
{
    struct figure_sink *s = (struct figure_sink *)base;
    s->rows = info->rows ? info->rows : 1;
    if (s->rows > 1 && (s->opt->worldlines || info->tracers))
        return jam_sink_fail(base, JAM_EINVAL, "world lines and tracers follow the 1D models");
    s->sites = info->sites;
    s->frames = info->frames;
    s->tracers = info->tracers;
    /* One pixel a cell, or the cells averaged into IMAGE_MAX a side. */
    s->raster_opt = *s->opt;
    s->raster_opt.scale = 0;
    s->raster_opt.grid = false;
    uint64_t across = (uint64_t)info->sites * s->rows + (s->rows - 1) * JAM_PANEL_GAP;
    s->raster_opt.width = across < IMAGE_MAX ? across : IMAGE_MAX;
    s->raster_opt.height = info->frames < IMAGE_MAX ? info->frames : IMAGE_MAX;
    char why[200];
    enum jam_status st;
    s->raster = jam_raster_create(&s->raster_opt, info->sites, s->rows, info->frames, 0, &st,
                                  why, sizeof why);
    if (!s->raster)
        return jam_sink_fail(base, st, "%s", why);
    base->counts_words = jam_raster_counts_words(s->raster);
    const struct jam_raster_layout *l = jam_raster_layout(s->raster);
    s->image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)l->width, (int)l->height);
    if (cairo_surface_status(s->image) != CAIRO_STATUS_SUCCESS)
        return jam_sink_fail(base, JAM_ENOMEM, "out of memory for the figure's image");
    s->pixels = (uint32_t *)(void *)cairo_image_surface_get_data(s->image);
    s->image_stride = cairo_image_surface_get_stride(s->image) / 4;
    if (s->tracers) {
        size_t count;
        if (__builtin_mul_overflow((size_t)info->frames, s->tracers, &count) ||
            !(s->path = calloc(count, sizeof *s->path)))
            return jam_sink_fail(base, JAM_ENOMEM, "out of memory for the world lines");
    }
    if (s->opt->worldlines) {
        if (info->sites > UINT32_MAX)
            return jam_sink_fail(base, JAM_EINVAL, "world lines are drawn for rings of up to "
                                 "2^32 - 1 sites");
        if (!(s->frame_moves_end = calloc((size_t)info->frames, sizeof *s->frame_moves_end)))
            return jam_sink_fail(base, JAM_ENOMEM, "out of memory for the world lines");
    }
    return JAM_OK;
}

/* Keeps the moves of every particle of the frame (none in the last). */
static enum jam_status keep_moves(struct figure_sink *s, const struct jam_frame *f)
{
    if (s->seen + 1 < s->frames) {
        size_t rank = 0;
        for (size_t k = 0; k < (f->sites + 63) / 64; k++) {
            for (uint64_t w = f->occupied[k]; w; w &= w - 1, rank++) {
                size_t x = k * 64 + (size_t)__builtin_ctzll(w);
                if (s->move_count == MOVES_MAX)
                    return jam_sink_fail(&s->base, JAM_EINVAL, "--worldlines draws at most "
                                         "%llu particle steps (particles x steps); draw fewer "
                                         "steps or a smaller ring",
                                         (unsigned long long)MOVES_MAX);
                if (!(s->move_count & (s->move_count + 1))) {
                    size_t cap = 2 * s->move_count + 2;
                    struct particle_move *grown = realloc(s->moves, cap * sizeof *grown);
                    if (!grown)
                        return jam_sink_fail(&s->base, JAM_ENOMEM,
                                             "out of memory for the world lines");
                    s->moves = grown;
                }
                s->moves[s->move_count++] =
                    (struct particle_move){ (uint32_t)x, (int32_t)jam_frame_particle_move(f, x,
                                                                                          rank) };
            }
        }
    }
    s->frame_moves_end[s->seen] = s->move_count;
    return JAM_OK;
}

static enum jam_status fig_frame(jam_sink *base, const struct jam_frame *f)
{
    struct figure_sink *s = (struct figure_sink *)base;
    struct jam_frame plain = *f;
    plain.tracers = NULL;
    plain.tracer_count = 0;
    enum jam_status st = jam_raster_frame(s->raster, &plain, keep_row, s);
    if (st != JAM_OK)
        return jam_sink_fail(base, st, "more frames than announced, or of another size");
    for (size_t i = 0; i < s->tracers && i < f->tracer_count; i++)
        s->path[s->seen * s->tracers + i] = f->tracers[i];
    s->periodic = f->periodic;
    if (s->frame_moves_end && (st = keep_moves(s, f)) != JAM_OK)
        return st;
    s->seen++;
    return JAM_OK;
}

/* One tracer's staircase: the jump along row t, then down to row t+1;
 * a jump across the ring's edge leaves on one side and enters on the
 * other. */
static void draw_path(cairo_t *cr, const struct figure_sink *s, size_t i, double x0,
                      double y0, double w, double h)
{
    const double n = (double)s->sites, rows = (double)s->frames;
    for (uint64_t t = 0; t < s->frames; t++) {
        const struct jam_frame_tracer *tr = &s->path[t * s->tracers + i];
        double yy = y0 + ((double)t + 0.5) / rows * h;
        double from = (double)tr->y + 0.5, to = from + (double)tr->jump;
        if (s->periodic && (to < 0 || to > n)) {
            double edge = to > n ? n : 0;
            cairo_move_to(cr, x0 + from / n * w, yy);
            cairo_line_to(cr, x0 + edge / n * w, yy);
            to -= to > n ? n : -n;
            cairo_move_to(cr, x0 + (n - edge) / n * w, yy);
            cairo_line_to(cr, x0 + to / n * w, yy);
        } else {
            cairo_move_to(cr, x0 + from / n * w, yy);
            cairo_line_to(cr, x0 + to / n * w, yy);
        }
        if (t + 1 < s->frames) {
            cairo_line_to(cr, x0 + to / n * w, yy + h / rows);
        }
    }
    cairo_stroke(cr);
}

/* Every particle's world line: from its cell's centre at row t to its
 * cell at row t + 1; a move across the ring's edge leaves on one side and
 * enters on the other. */
static void draw_worldlines(cairo_t *cr, const struct figure_sink *s, double x0, double y0,
                            double w, double h)
{
    const double n = (double)s->sites, rows = (double)s->frames;
    size_t at = 0;
    for (uint64_t t = 0; t + 1 < s->frames; t++) {
        double ya = y0 + ((double)t + 0.5) / rows * h, yb = ya + h / rows;
        for (; at < s->frame_moves_end[t]; at++) {
            double from = s->moves[at].x + 0.5, to = from + s->moves[at].d;
            cairo_move_to(cr, x0 + from / n * w, ya);
            if (s->periodic && (to < 0 || to > n)) {
                /* Where the segment crosses the edge, and its rest. */
                double edge = to > n ? n : 0, cut = (edge - from) / (to - from);
                cairo_line_to(cr, x0 + edge / n * w, ya + cut * (yb - ya));
                cairo_move_to(cr, x0 + (n - edge) / n * w, ya + cut * (yb - ya));
                to -= to > n ? n : -n;
            }
            cairo_line_to(cr, x0 + to / n * w, yb);
        }
    }
    cairo_stroke(cr);
}

/* The frame and the ticks in sites (x) and steps (t, downwards): one
 * panel for a ring or the line, a road's K rows side by side. */
static void draw_ticks(cairo_t *cr, const struct figure_sink *s, const struct figure_page *page,
                       double left, double top, double w, double h)
{
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.6);
    char buf[32];
    double n = (double)s->sites, rows = (double)s->frames;
    double xs = jam_figure_tick_step(n), ts = jam_figure_tick_step(rows - 1 > 0 ? rows - 1 : 1);
    xs = xs < 1 ? 1 : xs;
    ts = ts < 1 ? 1 : ts;
    /* Sites as they are; far from 0, counted from the first one, which the
     * label names (ten-digit ticks would run into each other). */
    const int64_t first = s->opt->first_site;
    const bool offset = first > 99999 || first < -99999;
    const double origin = offset ? 0 : (double)first;
    const struct jam_raster_layout *lay = jam_raster_layout(s->raster);
    const double pt_per_px = w / (double)lay->width;
    for (size_t p = 0; p < s->rows; p++) {
        double px = s->rows == 1 ? left
                                 : left + (double)(p * (lay->panel_width + JAM_PANEL_GAP)) *
                                              pt_per_px;
        double pw = s->rows == 1 ? w : (double)lay->panel_width * pt_per_px;
        cairo_rectangle(cr, px, top, pw, h);
        cairo_stroke(cr);
        /* A narrow panel gets its first site's tick only. */
        double step = s->rows > 1 && pw < 120 ? n : xs;
        /* Side by side, a panel's right edge is the next one's left: its
         * ticks end at site N - 1. */
        double last = s->rows > 1 ? n - 1 : n;
        double prev_right = -1e9;
        for (double v = ceil(origin / step) * step - origin; v < last + 1e-9; v += step) {
            double x = px + (v + 0.5 < n ? v + 0.5 : v) / n * pw;
            cairo_move_to(cr, x, top + h);
            cairo_line_to(cr, x, top + h + 2.5);
            cairo_stroke(cr);
            jam_figure_format_tick(buf, sizeof buf, v + origin, step);
            /* Kept on the page: the last label moves in rather than out. */
            cairo_text_extents_t e;
            cairo_text_extents(cr, buf, &e);
            double lx = x + e.x_advance / 2 > page->width - 1 ? page->width - 1 - e.x_advance / 2 : x;
            if (lx - e.x_advance / 2 < prev_right + 2)
                continue; /* it would touch the one before */
            jam_figure_text(cr, lx, top + h + 3.5, buf, 0.5, 0);
            prev_right = lx + e.x_advance / 2;
        }
        if (s->rows > 1) {
            char name[32];
            snprintf(name, sizeof name, pw < 24 ? "%zu" : "row %zu", p);
            jam_figure_text(cr, px + pw / 2, top - 1.5, name, 0.5, 1);
        }
    }
    /* Steps likewise: a late start is counted from its first step. */
    const uint64_t t0 = s->opt->first_step;
    const bool t_offset = t0 > 99999;
    const double t_origin = t_offset ? 0 : (double)t0;
    for (double v = ceil(t_origin / ts) * ts - t_origin; v < rows - 1 + 1e-9; v += ts) {
        double y = top + (v + 0.5) / rows * h;
        cairo_move_to(cr, left, y);
        cairo_line_to(cr, left - 2.5, y);
        cairo_stroke(cr);
        jam_figure_format_tick(buf, sizeof buf, v + t_origin, ts);
        jam_figure_text(cr, left - 3.5, y, buf, 1, 0.5);
    }
}

static enum jam_status fig_end(jam_sink *base)
{
    struct figure_sink *s = (struct figure_sink *)base;
    if (jam_raster_finish(s->raster) != JAM_OK)
        return jam_sink_fail(base, JAM_EINVAL, "fewer frames than announced");
    cairo_surface_mark_dirty(s->image);

    const struct jam_figure_style *style = s->opt->figure;
    const char *title = jam_figure_style_title(style, s->title);
    /* The margins in the text's size; the panel as tall as its cells'
     * proportions ask (within 60..320 pt at one column), or what is left
     * of a page whose height is given. */
    const double k = (style && style->font_pt > 0 ? style->font_pt : FIGURE_FONT_PT) /
                     FIGURE_FONT_PT;
    const double page_w = style && style->width_pt > 0 ? style->width_pt : FIGURE_WIDTH_PT;
    const bool bar = grey_averages(s);
    const double left = 38 * k, right = (bar ? 52 : 8) * k;
    double bottom = 38 * k;
    const double top = (title ? 16 : 6) * k + (s->rows > 1 ? 9 * k : 0); /* row names */
    const double w = page_w - left - right;
    double h = w * (double)s->frames / ((double)s->sites * (double)s->rows);
    double hmax = 320 * page_w / FIGURE_WIDTH_PT;
    h = h < 60 ? 60 : h > hmax ? hmax : h;
    /* The legend wraps: each row after the first adds to the bottom. */
    struct legend_item items[12];
    char tracer_names[8][24];
    size_t count = legend_items(s, items, tracer_names);
    cairo_surface_t *probe = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t *pc = cairo_create(probe);
    jam_fonts_settle();
    cairo_select_font_face(pc, FIGURE_FONT, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(pc, FIGURE_FONT_PT * k);
    unsigned lrows = legend_rows(pc, items, count, left, page_w);
    cairo_destroy(pc);
    cairo_surface_destroy(probe);
    bottom += (lrows > 1 ? lrows - 1 : 0) * 11 * k;
    if (!count)
        bottom -= 11 * k; /* no legend: no legend's row */
    if (style && style->height_pt > 0)
        h = style->height_pt - top - bottom > 20 ? style->height_pt - top - bottom : 20;
    struct figure_page page;
    struct jam_figure_style fixed = style ? *style : (struct jam_figure_style){ 0 };
    fixed.width_pt = page_w;
    fixed.height_pt = top + h + bottom;
    jam_figure_page(&fixed, fixed.height_pt, &page);
    cairo_surface_t *surface = jam_figure_surface_create(s->format, &s->out, &page, title);
    cairo_t *cr = jam_figure_context(surface, s->format, &page);

    cairo_save(cr);
    cairo_translate(cr, left, top);
    cairo_scale(cr, w / cairo_image_surface_get_width(s->image),
                h / cairo_image_surface_get_height(s->image));
    cairo_set_source_surface(cr, s->image, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);

    if (s->frame_moves_end) {
        cairo_save(cr);
        cairo_rectangle(cr, left, top, w, h);
        cairo_clip(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_set_line_width(cr, 0.5);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        draw_worldlines(cr, s, left, top, w, h);
        cairo_restore(cr);
    }

    for (size_t i = 0; i < s->tracers; i++) {
        /* On a white halo, so it stands out on every cell colour. */
        struct rgb c = jam_tracer_colours[i % TRACER_COLOURS];
        cairo_save(cr);
        cairo_rectangle(cr, left, top, w, h);
        cairo_clip(cr);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_line_width(cr, 2.2);
        draw_path(cr, s, i, left, top, w, h);
        cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
        cairo_set_line_width(cr, 1.0);
        draw_path(cr, s, i, left, top, w, h);
        cairo_restore(cr);
    }

    draw_ticks(cr, s, &page, left, top, w, h);
    const int64_t first = s->opt->first_site;
    const bool offset = first > 99999 || first < -99999;
    const uint64_t t0 = s->opt->first_step;
    const bool t_offset = t0 > 99999;
    char xlabel[64] = "site x";
    if (s->rows > 1)
        snprintf(xlabel, sizeof xlabel, "site x, in each row y = 0..%zu", s->rows - 1);
    if (offset)
        snprintf(xlabel, sizeof xlabel, "site x \xe2\x88\x92 %lld", (long long)first);
    jam_figure_text(cr, left + w / 2, top + h + 13 * k,
                    style && style->xlabel ? style->xlabel : xlabel, 0.5, 0);
    cairo_save(cr);
    cairo_translate(cr, 8 * k, top + h / 2);
    cairo_rotate(cr, -M_PI / 2);
    char tlabel[64] = "time t";
    if (t_offset)
        snprintf(tlabel, sizeof tlabel, "time t \xe2\x88\x92 %llu", (unsigned long long)t0);
    jam_figure_text(cr, 0, 0, style && style->ylabel ? style->ylabel : tlabel, 0.5, 0.5);
    cairo_restore(cr);
    if (title)
        jam_figure_title(cr, &page, left + w / 2, 4, title);

    draw_legend(cr, items, count, left, top + h + 27 * k, page.width, 11 * k);
    if (bar)
        colour_bar(cr, s, left + w + 8 * k, top, 7 * k, h);
    cairo_destroy(cr);
    char why[200];
    if (jam_figure_surface_finish(surface, s->format, &s->out, &page, why, sizeof why) != JAM_OK)
        return jam_sink_fail(base, JAM_EIO, "%s", why);
    return JAM_OK;
}

static void fig_destroy(jam_sink *base)
{
    struct figure_sink *s = (struct figure_sink *)base;
    jam_raster_destroy(s->raster);
    if (s->image)
        cairo_surface_destroy(s->image);
    free(s->path);
    free(s->moves);
    free(s->frame_moves_end);
    free(s);
}

static const struct jam_sink_impl figure_impl = {
    .begin = fig_begin,
    .frame = fig_frame,
    .end = fig_end,
    .destroy = fig_destroy,
};

enum jam_status jam_figure_sink_create(FILE *fp, enum jam_figure_format format,
                                       const struct jam_diagram_options *options,
                                       const char *title, jam_sink **sink)
{
    struct jam_writer w = jam_writer_of_file(fp);
    return jam_figure_sink_create_to(&w, format, options, title, sink);
}

enum jam_status jam_figure_sink_create_to(const struct jam_writer *to,
                                          enum jam_figure_format format,
                                          const struct jam_diagram_options *options,
                                          const char *title, jam_sink **sink)
{
    struct figure_sink *s = calloc(1, sizeof *s);
    *sink = s ? &s->base : NULL;
    if (!s)
        return JAM_ENOMEM;
    s->base.impl = &figure_impl;
    const struct style_palette *p = jam_palette_of(options->style);
    s->base.skips_moving = p->entry[CELL_MOVING] == p->entry[CELL_BLOCKED] &&
                           !options->worldlines;
    s->base.uses_moves = options->worldlines;
    jam_target_init(&s->out, to);
    s->format = format;
    s->opt = options;
    s->title = title;
    return JAM_OK;
}
