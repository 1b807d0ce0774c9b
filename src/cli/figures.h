/*
 * The paper's plots as figures other commands draw too (plot, report):
 * fundamental, tracer, variational, transient, for the slow model.
 */
#ifndef JAM_CLI_FIGURES_H
#define JAM_CLI_FIGURES_H

#include "jamscope_render.h"
#include "sweep.h"

#define FIGURE_SERIES 24

/* The figures' symbols in UTF-8 (cairo sets them in DejaVu Sans). */
#define SYM_RHO "\xcf\x81"
#define SYM_MINUS "\xe2\x88\x92"
#define SYM_LE "\xe2\x89\xa4"
#define SYM_PM "\xc2\xb1"
#define LABEL_DENSITY "density " SYM_RHO
#define LABEL_FLOW "flow q = " SYM_RHO "v"

/* A plot and what its series point into. */
struct cli_figure {
    struct jam_plot plot;
    struct jam_plot_series series[FIGURE_SERIES];
    double *arrays[12];
    struct sweep sw;
    double *store;
};

/* Builds plot NAME (sizes 0: the command's defaults), running what it
 * needs; a CLI status (the error said). */
int cli_figure_build(const char *name, size_t n, uint64_t seeds, double rho, unsigned threads,
                     struct cli_figure *fig);
void cli_figure_release(struct cli_figure *fig);

#endif
