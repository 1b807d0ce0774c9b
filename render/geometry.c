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
#define ROW_BYTES_MAX (UINT64_C(1) << 32)  /* one image row in memory */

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
                                     size_t sites, uint64_t frames,
                                     uint64_t *width, uint64_t *height,
                                     unsigned *scale, char *why, size_t why_len)
{
    const uint64_t n = sites, r = frames;
    uint64_t w = 0, h = 0;
    unsigned s = 0;
    if (n == 0 || r == 0)
        return JAM_EINVAL;
    if (o->scale) {
        s = o->scale;
        if (__builtin_mul_overflow(n, (uint64_t)s, &w) ||
            __builtin_mul_overflow(r, (uint64_t)s, &h))
            return too_large(why, why_len, UINT64_MAX, UINT64_MAX, "PNG's 2^31-1 pixels a side");
    } else if (o->width || o->height) {
        uint64_t fit_w = o->width ? o->width / n : UINT64_MAX;
        uint64_t fit_h = o->height ? o->height / r : UINT64_MAX;
        uint64_t fit = fit_w < fit_h ? fit_w : fit_h;
        if (fit >= 1) {
            s = fit > 4096 ? 4096 : (unsigned)fit;
            w = n * s;
            h = r * s;
        } else {
            w = o->width ? o->width : rounded_ratio(n, o->height, r);
            h = o->height ? o->height : rounded_ratio(r, o->width, n);
        }
    } else if (n <= AUTO_BOX && r <= AUTO_BOX) {
        uint64_t big = n > r ? n : r;
        s = (unsigned)(640 / big);
        s = s < 1 ? 1 : s > 16 ? 16 : s;
        w = n * s;
        h = r * s;
    } else {
        /* Keep the aspect: the longer side gets AUTO_BOX pixels. */
        if (n >= r) {
            w = AUTO_BOX;
            h = rounded_ratio(r, AUTO_BOX, n);
        } else {
            h = AUTO_BOX;
            w = rounded_ratio(n, AUTO_BOX, r);
        }
        if (w > n)
            w = n;
        if (h > r)
            h = r;
    }
    if (w > PNG_SIDE_MAX || h > PNG_SIDE_MAX)
        return too_large(why, why_len, w, h, "PNG's 2^31-1 pixels a side");
    if (w * 3 > ROW_BYTES_MAX)
        return too_large(why, why_len, w, h, "the 4 GiB a row may take");
    *width = w;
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
