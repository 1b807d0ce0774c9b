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

/* Reads the shards' CSVs, checks that they are one sweep's, each shard
 * once and complete, and fills sw (its options, rhos and results) and
 * *rows (every point's row, in point order; the caller frees them). */
int sweep_merge(char **paths, size_t count, struct sweep *sw, char ***rows);

#endif
