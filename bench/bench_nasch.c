/*
 * The random model's kernels against baselines measured in the same run:
 *  - V = 1, any p: site updates a second of the word kernel (each vector
 *    variant) against the per-site loop of tests/oracle.c (the same rules
 *    and the same generator, a site at a time);
 *  - V = 5: car updates a second of the car kernel against a plain
 *    per-car loop (cars as structs, the gap by a modulo, the generator
 *    called afresh for every car), at a light and a dense density.
 * One core.  Prints figures; it passes or fails nothing.
 *
 *   bench_nasch [SECONDS]   time per measurement, default 0.5
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "jamscope_private.h"
#include "oracle.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double budget = 0.5;
static volatile uint64_t sink;
static uint64_t rng = 0x853c49e6748fea9bu;

static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static jam_ring *random_ring(size_t n, double rho)
{
    jam_ring *r = jam_ring_new(n);
    for (size_t x = 0; x < n; x++)
        if ((double)(next() >> 11) / 9007199254740992.0 < rho)
            jam_ring_set(r, x, true);
    return r;
}

/* Steps a second of the library's kernel, from a warmed-up ring. */
static double rate_kernel(const struct jam_nasch_params *p, const jam_ring *init)
{
    jam_nasch *s;
    if (jam_nasch_create(p, init, 0, &s) != JAM_OK)
        return 0;
    uint64_t t = 0;
    for (; t < 50; t++)
        jam_nasch_step(s, t);
    uint64_t steps = 0;
    double t0 = now(), el;
    do {
        for (int i = 0; i < 8; i++)
            jam_nasch_step(s, t++);
        steps += 8;
    } while ((el = now() - t0) < budget);
    sink += jam_nasch_cars(s);
    jam_nasch_destroy(s);
    return (double)steps / el;
}

static double rate_oracle(const struct jam_nasch_params *p, const jam_ring *init)
{
    size_t n = jam_ring_sites(init);
    int8_t *v = malloc(n), *w = malloc(n);
    for (size_t x = 0; x < n; x++)
        v[x] = jam_ring_get(init, x) ? 0 : -1;
    uint64_t steps = 0, t = 0;
    double t0 = now(), el;
    do {
        oracle_nasch_step(p, t++, 0, v, w, n, NULL);
        int8_t *tmp = v;
        v = w;
        w = tmp;
        steps++;
    } while ((el = now() - t0) < budget);
    sink += (uint64_t)v[0];
    free(v);
    free(w);
    return (double)steps / el;
}

/* The plain per-car loop: what one writes first. */
struct car {
    int64_t x;
    int v;
};

static double rate_plain_cars(const struct jam_nasch_params *p, const jam_ring *init)
{
    int64_t n = (int64_t)jam_ring_sites(init);
    size_t m = jam_ring_count(init), k = 0;
    struct car *car = malloc(m * sizeof *car);
    int64_t *old = malloc(m * sizeof *old);
    for (size_t x = 0; x < (size_t)n; x++)
        if (jam_ring_get(init, x))
            car[k++] = (struct car){ (int64_t)x, 0 };
    uint32_t q = jam_probability_q16(p->p);
    uint64_t steps = 0, t = 0;
    double t0 = now(), el;
    do {
        for (size_t i = 0; i < m; i++)
            old[i] = car[i].x;
        for (size_t i = 0; i < m; i++) {
            int64_t gap = ((old[(i + 1) % m] - old[i] - 1) % n + n) % n;
            int v = car[i].v + 1 < (int)p->vmax ? car[i].v + 1 : (int)p->vmax;
            if (v > gap)
                v = (int)gap;
            if (v > 0 && jam_random_u16(p->seed, t, old[i]) < q)
                v--;
            car[i].v = v;
            car[i].x = (old[i] + v) % n;
        }
        t++;
        steps++;
    } while ((el = now() - t0) < budget);
    sink += (uint64_t)car[0].x;
    free(car);
    free(old);
    return (double)steps / el;
}

int main(int argc, char **argv)
{
    if (argc > 1)
        budget = atof(argv[1]);
    struct jam_nasch_params p;
    jam_nasch_params_defaults(&p);

    const size_t n1 = (size_t)1 << 20;
    printf("V = 1, p = 0.25, rho = 0.3, N = 2^20, one core (site updates/s):\n");
    p.vmax = 1;
    p.p = 0.25;
    jam_ring *ring = random_ring(n1, 0.3);
    double oracle = rate_oracle(&p, ring) * (double)n1;
    printf("  per-site loop (tests/oracle.c)   %10.3g\n", oracle);
    enum jam_isa best = jam_isa_best();
    double words = 0;
    for (int isa = JAM_ISA_BASELINE; isa <= (int)best; isa++) {
        jam_isa_limit((enum jam_isa)isa);
        double r = rate_kernel(&p, ring) * (double)n1;
        printf("  words, %-24s  %10.3g   %6.1fx the per-site loop\n",
               jam_isa_name((enum jam_isa)isa), r, r / oracle);
        words = r;
    }
    jam_isa_limit(best);
    for (double pp = 0; pp <= 0.76; pp += 0.25) {
        p.p = pp;
        double r = rate_kernel(&p, ring) * (double)n1;
        printf("  words, %-7s p = %.2f          %10.3g\n", jam_isa_name(best), pp, r);
    }
    p.p = 0.25;
    p.slow_to_start = true;
    p.p0 = 0.5;
    printf("  words, %-7s p0 = 0.5, slow-to-start %.3g\n", jam_isa_name(best),
           rate_kernel(&p, ring) * (double)n1);
    p.slow_to_start = false;
    jam_ring_destroy(ring);

    printf("\nV = 5, p = 0.25, N = 10^6, one core (car updates/s):\n");
    p.vmax = 5;
    double cars_best = 1e300;
    for (int d = 0; d < 2; d++) {
        double rho = d ? 0.5 : 0.15;
        ring = random_ring(1000000, rho);
        double m = (double)jam_ring_count(ring);
        double plain = rate_plain_cars(&p, ring) * m, ours = rate_kernel(&p, ring) * m;
        printf("  rho = %.2f  plain per-car loop %10.3g   car kernel %10.3g   %5.1fx\n", rho,
               plain, ours, ours / plain);
        cars_best = ours < cars_best ? ours : cars_best;
        jam_ring_destroy(ring);
    }
    printf("\ntargets: V = 1 %.3g site updates/s (>= 2e9), %.1fx the per-site loop; "
           "V = 5 at least %.3g car updates/s (>= 2e8)\n", words, words / oracle, cars_best);
    return 0;
}
