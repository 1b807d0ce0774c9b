/* The report's HTML page (report_html.c), behind jam_report's calls. */
#ifndef JAMSCOPE_REPORT_HTML_H
#define JAMSCOPE_REPORT_HTML_H

#include "writer_internal.h"

struct report_html;

struct report_html *jam_report_html_create(const char *title);
void jam_report_html_anchor(struct report_html *h, const char *id);
void jam_report_html_heading(struct report_html *h, int level, const char *text);
void jam_report_html_text(struct report_html *h, const char *text, bool mono);
void jam_report_html_verdict(struct report_html *h, const char *text, int kind);
void jam_report_html_table(struct report_html *h, size_t rows, size_t cols, const double *widths,
                       const char *const *cells, const int *row_kind);
void jam_report_html_grids(struct report_html *h, const struct jam_report_grid *grids,
                       size_t count, const char *caption);
void jam_report_html_plot(struct report_html *h, const struct jam_plot *plot, const char *caption);
/* Writes the page to out and frees h: JAM_OK, JAM_ENOMEM or JAM_EIO. */
enum jam_status jam_report_html_finish(struct report_html *h, struct jam_write_target *out,
                                   char *why, size_t why_len);
void jam_report_html_destroy(struct report_html *h);

#endif
