/*
 * A sweep's table inside (sweep_table.c holds it and writes its rows,
 * sweep_rows.c reads rows and lines back, sweep_shards.c its files).
 */
#ifndef JAMSCOPE_SWEEP_TABLE_INTERNAL_H
#define JAMSCOPE_SWEEP_TABLE_INTERNAL_H

#include <stdio.h>

#include "jamscope.h"
#include "jamscope_render.h"

#define SWEEP_ROW_MAX 512
#define SWEEP_FIELDS_MAX 12

struct jam_sweep_table {
    struct jam_sweep_config cfg;   /* its rhos, alphas, betas are these: */
    double *rhos, *alphas, *betas;
    double alpha_step, beta_step;  /* what an open sweep's line names */
    uint64_t shard, shards;        /* 0, 0: the whole grid */
    size_t points;
    struct jam_sweep_result *results;
    struct jam_sweep_random *randoms;
    struct jam_sweep_open *opens;  /* a point's; cells: a cell's means */
    struct jam_sweep_open *cells;
    uint8_t *held;                 /* per point (NULL: an open sweep read back) */
    char **texts;                  /* a row as read back, kept as read */
    char identity[1024];
    /* The partial file, once resumed. */
    char *partial_path;
    FILE *partial;
    int partial_errno;             /* the first failed write's */
};

/* The table's rows: points, or an open sweep's cells. */
size_t jam_sweep_table_rows(const jam_sweep_table *t);
/* The CSV header of the table's point (cell) rows, with its newline. */
const char *jam_sweep_table_header(const jam_sweep_table *t);
/* Row i (point, or cell) of what is held, without its newline. */
void jam_sweep_table_row(const jam_sweep_table *t, size_t i, char *buf, size_t len);
/* The rows for a result held elsewhere. */
void jam_sweep_row_exact(const jam_sweep_table *t, size_t i, const struct jam_sweep_result *r,
                         char *buf, size_t len);
void jam_sweep_row_random(const jam_sweep_table *t, size_t i, const struct jam_sweep_random *r,
                          char *buf, size_t len);
void jam_sweep_row_cell(const jam_sweep_table *t, size_t c, const struct jam_sweep_open *m,
                        char *buf, size_t len);
/* Open cell c's rates, as the sweep made them. */
double jam_sweep_cell_alpha(const jam_sweep_table *t, size_t c);
double jam_sweep_cell_beta(const jam_sweep_table *t, size_t c);
/* Allocates the table's arrays for its grid (false: out of memory);
 * read_back: for rows read from files (an open sweep's cells only). */
bool jam_sweep_table_alloc(jam_sweep_table *t, bool read_back);
/* Splits `text` in place at `sep`: the count, or max + 1 for more. */
size_t jam_sweep_split(char *text, char sep, char *fields[], size_t max);
/* Whether text is a number as %llu prints it (no sign, no leading 0). */
bool jam_sweep_canonical_u64(const char *text, uint64_t *out);
/* Reads back row i (a point's, or an open cell's): checked as the header
 * says, held (kept as read) if `keep`; false with why[]. */
bool jam_sweep_read_row(jam_sweep_table *t, size_t i, const char *row, bool keep, char *why,
                        size_t len);
/* A table of the grid a sweep's line names (jam_sweep_table_identity's
 * line read back), every field checked, nothing allocated for its
 * points yet: JAM_OK, or JAM_EINVAL with why[]. */
enum jam_status jam_sweep_table_from_identity(const char *identity, jam_sweep_table **out,
                                              char *why, size_t len);
#endif
