/*
 * The exact summary and random rings at scale, each next to its baseline
 * in the same run: jam_sim_summary (the theorems' shortcut, cycle.c)
 * against Brent's method stepping the orbit (orbit.c, as jam_cycle_find
 * runs it below 4096 sites, here called at every size through the test's
 * single-step loop), and random:rho's word-parallel fill against the
 * per-site definition.  Prints figures; never passes or fails on time.
 *
 *   bench_summary [MAX_N]     (default 10^8)
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "jamscope.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* Brent's method, one word-parallel step at a time (the baseline). */
static double brent_seconds(const jam_ring *x0, uint64_t *mu, uint64_t *lambda)
{
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    size_t n = jam_ring_sites(x0);
    jam_ring *tort, *hare, *tmp;
    if (jam_ring_create(n, &tort) || jam_ring_create(n, &hare) || jam_ring_create(n, &tmp))
        return -1;
    double t0 = now();
    jam_ring_copy(tort, x0);
    jam_model_step(&slow, x0, hare);
    uint64_t power = 1, lam = 1;
    while (!jam_ring_equal(tort, hare)) {
        if (power == lam) {
            jam_ring_copy(tort, hare);
            power *= 2;
            lam = 0;
        }
        jam_model_step(&slow, hare, tmp);
        jam_ring_copy(hare, tmp);
        lam++;
    }
    jam_ring_copy(tort, x0);
    jam_ring_copy(hare, x0);
    jam_model_advance(&slow, hare, lam);
    uint64_t m = 0;
    while (!jam_ring_equal(tort, hare)) {
        jam_model_step(&slow, tort, tmp);
        jam_ring_copy(tort, tmp);
        jam_model_step(&slow, hare, tmp);
        jam_ring_copy(hare, tmp);
        m++;
    }
    double s = now() - t0;
    *mu = m;
    *lambda = lam;
    jam_ring_destroy(tort);
    jam_ring_destroy(hare);
    jam_ring_destroy(tmp);
    return s;
}

int main(int argc, char **argv)
{
    uint64_t max_n = argc > 1 ? strtoull(argv[1], NULL, 10) : 100000000;
    printf("exact summary (transient, period, velocity) of random rings, slow model\n");
    printf("%12s %6s %12s %10s %10s %12s %8s\n", "N", "rho", "transient", "summary",
           "Brent", "Brent's t/p", "ratio");
    static const double rhos[] = { 0.3, 0.5 };
    for (uint64_t n = 100000; n <= max_n; n *= 10)
        for (int r = 0; r < 2; r++) {
            char init[64];
            snprintf(init, sizeof init, "random:rho=%g,seed=1", rhos[r]);
            struct jam_sim_config cfg;
            jam_sim_config_defaults(&cfg);
            cfg.n = n;
            cfg.init = init;
            jam_sim *sim;
            if (jam_sim_create(&cfg, &sim) != JAM_OK)
                return 1;
            struct jam_sim_summary s;
            double t0 = now();
            enum jam_status st = jam_sim_summary(sim, 0, &s);
            double fast = now() - t0;
            char brent[40] = "-", ratio[16] = "-", tp[32] = "-";
            /* Brent steps transient + 2 periods: affordable up to 10^6. */
            if (n <= 1000000) {
                uint64_t mu = 0, lambda = 0;
                double b = brent_seconds(jam_sim_ring(sim), &mu, &lambda);
                snprintf(brent, sizeof brent, "%.3f s", b);
                snprintf(tp, sizeof tp, "%s", mu == s.transient && lambda == s.period
                                                  ? "same" : "DIFFERENT");
                snprintf(ratio, sizeof ratio, "%.0fx", b / fast);
            }
            printf("%12llu %6.2f %12llu %8.3f s %10s %12s %8s%s\n", (unsigned long long)n,
                   rhos[r], (unsigned long long)s.transient, fast, brent, tp, ratio,
                   st == JAM_OK ? "" : "  (failed)");
            jam_sim_destroy(sim);
        }

    printf("\nrandom:rho fill, sites per second (one thread)\n");
    size_t n = (size_t)(max_n < 1000000000 ? max_n : 1000000000);
    jam_ring *ring;
    if (jam_ring_create(n, &ring))
        return 1;
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.3,seed=1", &spec, NULL, 0);
    double best = 1e9;
    for (int k = 0; k < 3; k++) {
        double t0 = now();
        jam_init_fill(&spec, ring);
        double e = now() - t0;
        best = e < best ? e : best;
    }
    size_t m = jam_ring_count(ring);
    double t0 = now();
    for (size_t x = 0; x < n; x++) {
        uint64_t v = jam_splitmix64(1, (uint64_t)x + 1);
        jam_ring_set(ring, x, (double)(v >> 11) * 0x1p-53 < 0.3);
    }
    double site = now() - t0;
    printf("  word-parallel fill   %.3e sites/s   (N = %zu, m = %zu)\n", (double)n / best, n, m);
    printf("  per-site definition  %.3e sites/s   (%s)\n", (double)n / site,
           jam_ring_count(ring) == m ? "the same ring" : "A DIFFERENT RING");
    printf("  ratio                %.1fx\n", site / best);
    jam_ring_destroy(ring);
    return 0;
}
