/*
 * What the figures' data files share (not a public header): the figure
 * object, whose arrays it owns, and the helpers every figure builds with.
 * figure_data.c has the ring's figures, figure_open.c the open road's.
 */
#ifndef JAM_FIGURE_INTERNAL_H
#define JAM_FIGURE_INTERNAL_H

#include "jamscope_render.h"

/* The figures' symbols in UTF-8 (cairo sets them in DejaVu Sans). */
#define SYM_RHO "\xcf\x81"
#define SYM_MINUS "\xe2\x88\x92"
#define SYM_LE "\xe2\x89\xa4"
#define SYM_ALPHA "\xce\xb1"
#define SYM_BETA "\xce\xb2"

#define FIGURE_SERIES 24
/* The most a figure takes: the random model's six p, nine arrays each. */
#define FIGURE_ARRAYS 64
#define FIGURE_MAPS 4

struct jam_figure {
    struct jam_plot plot;
    struct jam_plot_series series[FIGURE_SERIES];
    struct jam_plot_map maps[FIGURE_MAPS];
    double *arrays[FIGURE_ARRAYS];
    char title[96];
    char labels[JAM_FIGURE_PS][48];
};

/* A zeroed array of the figure's, freed with it (NULL: out of memory). */
double *jam_figure_take(jam_figure *fig, size_t count);
/* "out of memory" in why: JAM_ENOMEM. */
enum jam_status jam_figure_nomem(char *why, size_t len);

/* The open road's figures (figure_open.c). */
enum jam_status jam_figure_profile_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                        char *why, size_t len);
enum jam_status jam_figure_phase_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                      const struct jam_run_options *opt, char *why, size_t len);

#endif
