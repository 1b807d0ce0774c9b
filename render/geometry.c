/*
 * The size of a diagram's image.  Small diagrams are drawn cell by cell at
 * an integer scale, so cells stay crisp; a diagram larger than the image is
 * area-averaged into exactly the pixels asked for.
 *
 * Without a size: scale 640 / max(N, T+1) clamped to 1..16 when both fit
 * 2048 pixels, otherwise area-averaged into at most 2048 x 2048 with the
 * aspect kept.  With --width/--height: the largest integer scale that fits,
 * or, if even scale 1 does not fit, area-averaged into exactly W x H (a
 * missing one follows the aspect).
 */
#include <stdio.h>

#include "jamscope_render.h"

#define PNG_SIDE_MAX UINT64_C(0x7fffffff) /* PNG's limit on each side */
#define AUTO_BOX 2048

static uint64_t rounded_ratio(uint64_t a, uint64_t b, uint64_t c)
{
    /* round(a * b / c) in floating point: only ever used for sizes. */
    double v = (double)a * (double)b / (double)c + 0.5;
    return v < 1.0 ? 1 : (uint64_t)v;
}

static enum jam_status too_large(char *why, size_t len, uint64_t w, uint64_t h,
                                 const char *limit)
{
    if (why)
        snprintf(why, len,
                 "a %llu x %llu-pixel image exceeds %s; use --width/--height "
                 "or a smaller --scale",
                 (unsigned long long)w, (unsigned long long)h, limit);
    return JAM_ERANGE;
}

enum jam_status jam_diagram_geometry(const struct jam_diagram_options *o,
                                     size_t sites, size_t rows, uint64_t frames,
                                     uint64_t *width, uint64_t *panel_width,
                                     uint64_t *height, unsigned *scale, char *why,
                                     size_t why_len)
{
    /* With K rows the diagram is K panels of N cells side by side, with a
     * rule of JAM_PANEL_GAP pixels between them; each panel is fitted as
     * a one-row diagram would be, into its share of the width. */
    const uint64_t n = sites, r = frames, k = rows ? rows : 1;
    const uint64_t gaps = (k - 1) * JAM_PANEL_GAP;
    uint64_t w = 0, h = 0, cells;
    unsigned s = 0;
    if (n == 0 || r == 0 || __builtin_mul_overflow(n, k, &cells))
        return JAM_EINVAL;
    if (o->width && o->width < gaps + k)
        return too_large(why, why_len, o->width, o->height,
                         "nothing: the width cannot hold the rows' panels");
    uint64_t box = o->width ? (o->width - gaps) / k : 0; /* one panel's share */
    if (o->scale) {
        s = o->scale;
        if (__builtin_mul_overflow(n, (uint64_t)s, &w) ||
            __builtin_mul_overflow(r, (uint64_t)s, &h))
            return too_large(why, why_len, UINT64_MAX, UINT64_MAX, "PNG's 2^31-1 pixels a side");
    } else if (o->width || o->height) {
        uint64_t fit_w = box ? box / n : UINT64_MAX;
        uint64_t fit_h = o->height ? o->height / r : UINT64_MAX;
        uint64_t fit = fit_w < fit_h ? fit_w : fit_h;
        if (fit >= 1) {
            s = fit > 4096 ? 4096 : (unsigned)fit;
            w = n * s;
            h = r * s;
        } else {
            w = box ? box : rounded_ratio(n, o->height, r);
            h = o->height ? o->height : rounded_ratio(r, box, n);
        }
    } else if (cells <= AUTO_BOX && r <= AUTO_BOX) {
        uint64_t big = cells > r ? cells : r;
        s = (unsigned)(640 / big);
        s = s < 1 ? 1 : s > 16 ? 16 : s;
        w = n * s;
        h = r * s;
    } else {
        /* Keep the aspect: the longer side gets AUTO_BOX pixels. */
        if (cells >= r) {
            w = (AUTO_BOX - gaps) / k;
            h = rounded_ratio(r, AUTO_BOX, cells);
        } else {
            h = AUTO_BOX;
            w = rounded_ratio(n, AUTO_BOX, r);
        }
        if (w > n)
            w = n;
        if (h > r)
            h = r;
        if (w == 0)
            w = 1;
    }
    uint64_t total;
    if (__builtin_mul_overflow(w, k, &total) || __builtin_add_overflow(total, gaps, &total) ||
        total > PNG_SIDE_MAX || h > PNG_SIDE_MAX)
        return too_large(why, why_len, total, h, "PNG's 2^31-1 pixels a side");
    *width = total;
    *panel_width = w;
    *height = h;
    *scale = s;
    return JAM_OK;
}

void jam_diagram_options_defaults(struct jam_diagram_options *options)
{
    *options = (struct jam_diagram_options){
        .style = JAM_STYLE_PAPER,
        .window = 4,
        .zlib_level = -1,
    };
}
