/* The options every figure takes (figure_args.c). */
#ifndef JAM_CLI_FIGURE_ARGS_H
#define JAM_CLI_FIGURE_ARGS_H

#include "jamscope_render.h"

enum { OPT_FIG_SIZE = 8000, OPT_FIG_TITLE, OPT_FIG_NO_TITLE, OPT_FIG_XLABEL, OPT_FIG_YLABEL,
       OPT_FIG_FONT, OPT_FIG_PALETTE, OPT_FIG_DPI };

#define CLI_FIGURE_LONG_OPTIONS                                    \
    { "size", required_argument, NULL, OPT_FIG_SIZE },             \
    { "title", required_argument, NULL, OPT_FIG_TITLE },           \
    { "no-title", no_argument, NULL, OPT_FIG_NO_TITLE },           \
    { "xlabel", required_argument, NULL, OPT_FIG_XLABEL },         \
    { "ylabel", required_argument, NULL, OPT_FIG_YLABEL },         \
    { "font-size", required_argument, NULL, OPT_FIG_FONT },        \
    { "palette", required_argument, NULL, OPT_FIG_PALETTE },       \
    { "dpi", required_argument, NULL, OPT_FIG_DPI }

#define CLI_FIGURE_HELP                                                        \
    "  --size WxH           the figure's size in in, cm, mm or pt (default\n"   \
    "                       3.4 in wide, one column; W alone keeps the shape)\n"\
    "  --title TEXT, --no-title  the title (UTF-8), or none\n"                  \
    "  --xlabel TEXT, --ylabel TEXT  the axis labels\n"                         \
    "  --font-size PT       the text's size (default 7.5)\n"                    \
    "  --palette P          okabe-ito (default, colour-blind safe), tab10, grey\n"\
    "  --dpi D              a PNG's resolution, written into it (default 300)\n"

/* Takes getopt's option o into the style: CLI_OK, a usage error (said),
 * or -1 when o is not a figure option.  The style keeps pointers into
 * argv. */
int cli_figure_option(int o, const char *arg, struct jam_figure_style *style);

/* `ascii` with the figures' symbols: rho as ρ, " - " as " − ". */
void cli_figure_symbols(const char *ascii, char *out, size_t len);

#endif
