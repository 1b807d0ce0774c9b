/*
 * The symbols and labels of the figures the CLI sets itself (the sweep's
 * plot, the report's captions); the paper's plots are the library's
 * (jam_figure_create).
 */
#ifndef JAM_CLI_FIGURES_H
#define JAM_CLI_FIGURES_H

/* The figures' symbols in UTF-8 (cairo sets them in DejaVu Sans). */
#define SYM_RHO "\xcf\x81"
#define SYM_MINUS "\xe2\x88\x92"
#define SYM_LE "\xe2\x89\xa4"
#define SYM_PM "\xc2\xb1"
#define LABEL_DENSITY "density " SYM_RHO
#define LABEL_FLOW "flow q = " SYM_RHO "v"

#endif
