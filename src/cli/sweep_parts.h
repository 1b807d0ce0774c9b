/* Sweeps in parts: shards (--shard I/N), merging them (--merge), and
 * resuming an interrupted sweep from OUT.partial (sweep_parts.c). */
#ifndef JAM_CLI_SWEEP_PARTS_H
#define JAM_CLI_SWEEP_PARTS_H

#include <stdio.h>

#include "sweep.h"

/* The options that make a sweep what it is, as one line. */
void sweep_identity(const struct sweep *sw, char *buf, size_t len);

struct sweep_progress {
    struct sweep *sw;
    char *path;           /* OUT.partial */
    FILE *fp;
    char **rows;          /* every point's row once known */
    size_t resumed;       /* rows read back from an earlier run */
    int write_errno;      /* the first failed write's reason, or 0 */
};

/* Reads back OUT.partial (marking its points in `skip`), starts it again
 * with those rows, and hooks sw->done to add each new row.  CLI_OK, or
 * CLI_USAGE for a partial file of another sweep. */
int sweep_progress_open(struct sweep_progress *p, struct sweep *sw, const char *output,
                        const char *identity, uint8_t *skip);
/* Closes it; removes the partial file once the output is complete. */
void sweep_progress_close(struct sweep_progress *p, bool complete);

/* "I/N" with 1 <= I <= N. */
int sweep_parse_shard(const char *text, uint64_t *index, uint64_t *count);

/* What merging needs of a kind of sweep: reading its shard line's
 * identity into ctx (CLI_OK, or CLI_USAGE with why), the CSV header its
 * rows have (with the newline), how many rows, and a check of row i
 * against its point (false with why). */
struct sweep_shape {
    void *ctx;
    int (*from_identity)(void *ctx, const char *identity, char *why, size_t len);
    const char *(*header)(void *ctx);
    size_t (*rows)(void *ctx);
    bool (*read_row)(void *ctx, size_t i, const char *row, char *why, size_t len);
};
/* Reads the shards' CSVs, checks that they are one sweep's (its shape's),
 * each shard once and complete, each row checked, and hands out every
 * row, in order, and their number (the caller frees them). */
int sweep_merge_rows(char **paths, size_t count, const struct sweep_shape *shape,
                     char ***rows, size_t *total);
/* The identity on a shard's first line, or false (nothing printed: the
 * merge that follows says what is wrong). */
bool sweep_shard_identity(const char *path, char *identity, size_t len);

/* Reads the shards' CSVs, checks that they are one sweep's, each shard
 * once and complete, and fills sw (its options, rhos and results) and
 * *rows (every point's row, in point order; the caller frees them). */
int sweep_merge(char **paths, size_t count, struct sweep *sw, char ***rows);

#endif
