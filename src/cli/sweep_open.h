/* jamscope sweep --lattice open (sweep_open.c). */
#ifndef JAMSCOPE_CLI_SWEEP_OPEN_H
#define JAMSCOPE_CLI_SWEEP_OPEN_H

#include "cli.h"

struct sweep_open_options {
    const char *alpha, *beta;     /* the grid, A:B:STEP each */
    struct jam_nasch_params model; /* the slow model: V = 1, p = 0 */
    size_t n;
    uint64_t seeds, steps, warmup;
    unsigned threads;
    uint64_t shard, shards;        /* --shard I/N; 0: the whole grid */
    const char *output;
    enum jam_format format;        /* CSV, or a plot's */
    const struct jam_figure_style *style;
};

/* Runs the grid (this shard's cells, this MPI rank's points) and writes
 * its CSV or its phase diagram: CLI_OK, CLI_USAGE or CLI_FAILED. */
int sweep_open(const struct sweep_open_options *o);
/* Whether a shard's sweep line is an open road's. */
bool sweep_open_is_shard(const char *identity);
/* Merges an open sweep's shards into its CSV or its phase diagram. */
int sweep_open_merge(char **paths, size_t count, const char *output, enum jam_format format,
                     const struct jam_figure_style *style);

#endif
