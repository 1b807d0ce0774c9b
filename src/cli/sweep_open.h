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
    const char *output;
};

/* Runs the grid and writes its CSV: CLI_OK, CLI_USAGE or CLI_FAILED. */
int sweep_open(const struct sweep_open_options *o);

#endif
