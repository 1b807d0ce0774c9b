/* The sweep over (density, seed) points, run on threads, shared by
 * `jamscope sweep` and `jamscope plot`. */
#ifndef JAM_CLI_SWEEP_H
#define JAM_CLI_SWEEP_H

#include "jamscope.h"

struct sweep {
    struct jam_model model;
    size_t n;
    double *rhos;
    size_t rho_count;
    uint64_t seeds;        /* seeds 1..seeds */
    uint64_t steps;        /* 0: to the periodic regime */
    bool tracers;
    unsigned threads;      /* 0: all cores */
    struct jam_sweep_result *results; /* rho_count * seeds, rho-major */
};

/* Runs every point; CLI_OK or CLI_FAILED (printed).  The results do not
 * depend on the number of threads. */
int sweep_run(struct sweep *sw);
void sweep_free(struct sweep *sw);

/* Parses A:B:STEP into sw->rhos (A, A + STEP, ... up to B). */
int sweep_parse_densities(struct sweep *sw, const char *text);

/* The paper's velocity for density rho (slow: min(1, 1/rho - 1); speedy:
 * 1/rho - 1). */
double sweep_theory(const struct jam_model *model, double rho);

#endif
