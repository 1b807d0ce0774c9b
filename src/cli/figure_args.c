/* The options every figure takes (plot, sweep's plots, diagram --axes):
 * its size, its text, its colours and its PNG resolution. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "figure_args.h"

int cli_figure_option(int o, const char *arg, struct jam_figure_style *st)
{
    switch (o) {
    case OPT_FIG_SIZE:
        if (jam_parse_figure_size(arg, &st->width_pt, &st->height_pt) != JAM_OK)
            return cli_fail(CLI_USAGE, "--size", "%s, not '%s'", JAM_FIGURE_SIZE_HELP, arg);
        return CLI_OK;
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
