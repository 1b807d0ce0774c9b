/*
 * A figure's size as people write it: "3.4in", "8.6cm", "3.4x2.6in",
 * "246x180pt", each side with its unit or the height's; the CLI's --size
 * and Python's size= read it here.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"

/* "3.4in", "8.6cm", "246pt", "246": a length in points. */
static bool length_pt(const char *s, const char *end, double *pt)
{
    char *stop;
    double v = strtod(s, &stop);
    if (stop == s || !isfinite(v) || v <= 0 || stop > end)
        return false;
    size_t unit = (size_t)(end - stop);
    double scale = unit == 0 ? 1
                   : unit == 2 && strncmp(stop, "pt", 2) == 0 ? 1
                   : unit == 2 && strncmp(stop, "in", 2) == 0 ? 72
                   : unit == 2 && strncmp(stop, "cm", 2) == 0 ? 72 / 2.54
                   : unit == 2 && strncmp(stop, "mm", 2) == 0 ? 72 / 25.4 : 0;
    *pt = v * scale;
    return scale > 0 && *pt >= 36 && *pt <= 72 * 100;
}

enum jam_status jam_parse_figure_size(const char *text, double *width_pt, double *height_pt)
{
    /* WxH, each with its unit (or H's from W's: 3.4x2.6in); "W" alone
     * keeps the figure's proportions (height 0). */
    const char *x = strchr(text, 'x');
    const char *end = text + strlen(text);
    const char *unit = end;
    while (unit > text && unit[-1] >= 'a' && unit[-1] <= 'z')
        unit--;
    double w, h = 0;
    bool ok;
    if (x) {
        char wtext[64];
        size_t wl = (size_t)(x - text);
        bool w_unit = wl > 0 && text[wl - 1] >= 'a' && text[wl - 1] <= 'z';
        snprintf(wtext, sizeof wtext, "%.*s%s", (int)wl, text, w_unit ? "" : unit);
        ok = wl < 40 && length_pt(wtext, wtext + strlen(wtext), &w) &&
             length_pt(x + 1, end, &h);
    } else {
        ok = length_pt(text, end, &w);
    }
    if (!ok)
        return JAM_EINVAL;
    *width_pt = w;
    *height_pt = h;
    return JAM_OK;
}
