/* The options every figure takes (plot, sweep's plots, diagram --axes):
 * its size, its text, its colours and its PNG resolution. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "figure_args.h"

/* "3.4in", "8.6cm", "246pt", "246": a length in points. */
static bool length_pt(const char *s, const char *end, double *pt)
{
    char *stop;
    double v = strtod(s, &stop);
    if (stop == s || !isfinite(v) || v <= 0)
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

int cli_figure_option(int o, const char *arg, struct jam_figure_style *st)
{
    switch (o) {
    case OPT_FIG_SIZE: {
        /* WxH, each with its unit (or H's from W's: 3.4x2.6in); "W" alone
         * keeps the figure's proportions. */
        const char *x = strchr(arg, 'x');
        const char *end = arg + strlen(arg);
        const char *unit = end;
        while (unit > arg && ((unit[-1] >= 'a' && unit[-1] <= 'z')))
            unit--;
        double w, h = 0;
        bool ok;
        if (x) {
            char wtext[64];
            size_t wl = (size_t)(x - arg);
            bool w_unit = wl > 0 && arg[wl - 1] >= 'a' && arg[wl - 1] <= 'z';
            snprintf(wtext, sizeof wtext, "%.*s%s", (int)wl, arg, w_unit ? "" : unit);
            ok = wl < 40 && length_pt(wtext, wtext + strlen(wtext), &w) &&
                 length_pt(x + 1, end, &h);
        } else {
            ok = length_pt(arg, end, &w);
        }
        if (!ok)
            return cli_fail(CLI_USAGE, "--size", "expected WxH in in, cm, mm or pt, each 0.5 to "
                            "100 in (e.g. 3.4x2.6in, 8.6cm, 246x180pt), not '%s'", arg);
        st->width_pt = w;
        st->height_pt = h;
        return CLI_OK;
    }
    case OPT_FIG_TITLE:
        st->title = arg;
        st->no_title = false;
        return CLI_OK;
    case OPT_FIG_NO_TITLE:
        st->no_title = true;
        return CLI_OK;
    case OPT_FIG_XLABEL:
        st->xlabel = arg;
        return CLI_OK;
    case OPT_FIG_YLABEL:
        st->ylabel = arg;
        return CLI_OK;
    case OPT_FIG_FONT: {
        char *stop;
        double v = strtod(arg, &stop);
        if (stop == arg || *stop || !(v >= 4 && v <= 30))
            return cli_fail(CLI_USAGE, "--font-size", "expected points from 4 to 30, not '%s'",
                            arg);
        st->font_pt = v;
        return CLI_OK;
    }
    case OPT_FIG_PALETTE:
        if (jam_palette_from_name(arg, &st->palette) != JAM_OK)
            return cli_fail(CLI_USAGE, "--palette", "unknown palette '%s' (expected okabe-ito, "
                            "tab10 or grey)", arg);
        return CLI_OK;
    case OPT_FIG_DPI: {
        uint64_t v;
        int rc = cli_parse_u64("--dpi", arg, 2400, &v);
        if (rc != CLI_OK)
            return rc;
        if (v < 36)
            return cli_fail(CLI_USAGE, "--dpi", "at least 36");
        st->dpi = (double)v;
        return CLI_OK;
    }
    }
    return -1;
}

void cli_figure_symbols(const char *ascii, char *out, size_t len)
{
    size_t at = 0;
    for (const char *p = ascii; *p && at + 4 < len;) {
        if (strncmp(p, "rho", 3) == 0) {
            memcpy(out + at, "\xcf\x81", 2);
            at += 2;
            p += 3;
        } else if (strncmp(p, " - ", 3) == 0) {
            memcpy(out + at, " \xe2\x88\x92 ", 5);
            at += 5;
            p += 3;
        } else {
            out[at++] = *p++;
        }
    }
    out[at < len ? at : len - 1] = '\0';
}
