/*
 * The paper's plots as figures other commands draw too (plot, report):
 * fundamental, tracer, variational, transient, for the slow model.
 */
#ifndef JAM_CLI_FIGURES_H
#define JAM_CLI_FIGURES_H

#include "jamscope_render.h"
#include "sweep.h"

#define FIGURE_SERIES 24

/* A plot and what its series point into. */
struct cli_figure {
    struct jam_plot plot;
    struct jam_plot_series series[FIGURE_SERIES];
    double *arrays[8];
    struct sweep sw;
    double *store;
};

/* Builds plot NAME (sizes 0: the command's defaults), running what it
 * needs; a CLI status (the error said). */
int cli_figure_build(const char *name, size_t n, uint64_t seeds, double rho, unsigned threads,
                     struct cli_figure *fig);
void cli_figure_release(struct cli_figure *fig);

#endif
