/*
 * The open road against the ring of the same size and model (issue 37:
 * within 1.3x): 10^6 sites, the slow model (alpha = beta = 1 from a road
 * at density 1/2; the ring at 1/2), NaSch V = 1 and V = 5, p = 0.25 (the
 * ring at the density the open road holds), stepped through jam_sim_step, the best
 * of three runs of each, alternating.  Prints figures; never fails.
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

static double run(const char *model, unsigned vmax, const char *lattice, const char *init,
                  uint64_t steps, size_t *cars)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = model;
    cfg.lattice = lattice;
    cfg.n = 1000000;
    cfg.init = init;
    cfg.alpha = cfg.beta = 1;
    cfg.nasch.vmax = vmax;
    cfg.nasch.p = 0.25;
    cfg.threads = 1;
    jam_sim *sim;
    if (jam_sim_create(&cfg, &sim) != JAM_OK)
        return -1;
    double t0 = now();
    for (uint64_t t = 0; t < steps; t++)
        jam_sim_step(sim, 1);
    double dt = now() - t0;
    *cars = jam_sim_particles(sim);
    jam_sim_destroy(sim);
    return dt;
}

static void row(const char *label, const char *model, unsigned vmax, const char *init,
                uint64_t steps)
{
    double best_ring = 1e9, best_open = 1e9;
    size_t m_ring = 0, m_open = 0;
    for (int r = 0; r < 3; r++) {
        double a = run(model, vmax, "ring", init, steps, &m_ring);
        double b = run(model, vmax, "open", init, steps, &m_open);
        best_ring = a >= 0 && a < best_ring ? a : best_ring;
        best_open = b >= 0 && b < best_open ? b : best_open;
    }
    printf("%-34s ring %7.3f s (%zu cars)  open %7.3f s (%zu cars)  %5.2fx\n", label,
           best_ring, m_ring, best_open, m_open, best_open / best_ring);
}

int main(void)
{
    printf("10^6 sites, stepped one step at a time, best of 3\n");
    row("slow, 1000 steps, rho 0.5", "slow", 5, "random:rho=0.5,seed=1", 1000);
    row("nasch V=1 p=0.25, 1000 steps, 0.5", "nasch", 1, "random:rho=0.5,seed=1", 1000);
    row("nasch V=5 p=0.25, 300 steps, 0.2", "nasch", 5, "random:rho=0.2,seed=1", 300);
    row("nasch V=5 p=0.25, 300 steps, 0.6", "nasch", 5, "random:rho=0.6,seed=1", 300);
    return 0;
}
