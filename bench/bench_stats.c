/*
 * What a step's observables cost (what `jamscope stats` computes each
 * step: free particles, clusters, hole clusters, their longest lengths,
 * the moves), against stepping the same simulation with none, in the same
 * run: the best of three runs of each.  Prints figures; passes or fails
 * nothing.
 */
#include <stdio.h>
#include <time.h>

#include "jamscope.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static jam_sim *make(const char *model, size_t n, const char *init, unsigned vmax)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = model;
    cfg.n = n;
    cfg.init = init;
    cfg.nasch.vmax = vmax;
    cfg.nasch.p = 0.25;
    cfg.threads = 1;
    jam_sim *sim = NULL;
    if (jam_sim_create(&cfg, &sim) != JAM_OK) {
        fprintf(stderr, "bench_stats: cannot make the %s simulation\n", model);
        return NULL;
    }
    return sim;
}

/* Best of three: stepping alone, and observing each step then stepping. */
static void row(const char *what, const char *model, size_t n, const char *init, unsigned vmax,
                uint64_t steps)
{
    double bare = 1e9, observed = 1e9;
    for (int r = 0; r < 3; r++) {
        jam_sim *sim = make(model, n, init, vmax);
        if (!sim)
            return;
        double t = now();
        for (uint64_t s = 0; s < steps; s++) /* a step at a time, as stats steps */
            jam_sim_step(sim, 1);
        double b = now() - t;
        jam_sim_destroy(sim);
        sim = make(model, n, init, vmax);
        if (!sim)
            return;
        struct jam_observables o;
        t = now();
        for (uint64_t s = 0; s < steps; s++) {
            jam_sim_observe(sim, &o);
            jam_sim_step(sim, 1);
        }
        double w = now() - t;
        jam_sim_destroy(sim);
        bare = b < bare ? b : bare;
        observed = w < observed ? w : observed;
    }
    printf("%-40s %10.3f s %10.3f s %8.2fx\n", what, observed, bare, observed / bare);
}

int main(void)
{
    printf("one core, best of 3       observed each step   stepping alone    ratio\n");
    row("nasch V = 5, N = 10^6, rho 0.2, 1000", "nasch", 1000000, "random:rho=0.2,seed=1", 5,
        1000);
    row("nasch V = 1, N = 10^6, rho 0.2, 1000", "nasch", 1000000, "random:rho=0.2,seed=1", 1,
        1000);
    row("slow, N = 10^7, rho 0.4, 400", "slow", 10000000, "random:rho=0.4,seed=1", 5, 400);
    row("slow, N = 10^5, rho 0.45, 20000", "slow", 100000, "random:rho=0.45,seed=1", 5, 20000);
    printf("\ntargets: nasch within 1.3x, slow within 1.5x of stepping alone\n");
    return 0;
}
