/*
 * The CLI's side of formats by name (render/format.c holds the rule):
 * a refusal names --format or the file.
 */
#include "cli.h"
#include "jamscope_render.h"

int cli_figure_format(enum jam_format f)
{
    return f == JAM_FORMAT_PDF ? JAM_FIGURE_PDF : f == JAM_FORMAT_SVG ? JAM_FIGURE_SVG
                                                                      : JAM_FIGURE_PNG;
}

int cli_format_pick(const char *command, const char *path, const char *given, unsigned allowed,
                    enum jam_format fallback, enum jam_format *out)
{
    struct jam_format_rule rule = { command, "--format", allowed, fallback };
    struct jam_format_error err;
    if (jam_format_pick(&rule, path, given, out, &err) != JAM_OK)
        return cli_fail(CLI_USAGE, err.about_given ? "--format" : path, "%s", err.why);
    return CLI_OK;
}
