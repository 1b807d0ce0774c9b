/*
 * Site updates per second of the ring kernels against baselines measured in
 * the same run: the per-site oracle (tests/oracle.c) and a memcpy of the
 * ring's bytes (what any kernel that streams its state once per step must
 * pay).  Prints figures; it passes or fails nothing.
 *
 *   bench_step [SECONDS]   time per measurement, default 0.3
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "oracle.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double budget = 0.3;
static volatile uint64_t sink;

/* Steps per second of the word-parallel kernel. */
static double rate_fast(const struct jam_model *model, jam_ring *a, jam_ring *b)
{
    uint64_t steps = 0;
    double t0 = now(), t;
    do {
        for (int i = 0; i < 8; i++) {
            jam_model_step(model, a, b);
            jam_ring *tmp = a;
            a = b;
            b = tmp;
        }
        steps += 8;
    } while ((t = now() - t0) < budget);
    sink += jam_ring_words(a)[0];
    return (double)steps / t;
}

static double rate_oracle(const struct jam_model *model, uint8_t *x, uint8_t *y,
                          size_t n)
{
    uint64_t steps = 0;
    double t0 = now(), t;
    do {
        oracle_step(model, x, y, n, NULL);
        uint8_t *tmp = x;
        x = y;
        y = tmp;
        steps++;
    } while ((t = now() - t0) < budget);
    sink += x[0];
    return (double)steps / t;
}

static double rate_memcpy(void *dst, const void *src, size_t bytes)
{
    uint64_t copies = 0;
    double t0 = now(), t;
    do {
        for (int i = 0; i < 8; i++)
            memcpy(dst, src, bytes);
        copies += 8;
        sink += ((const uint8_t *)dst)[bytes - 1];
    } while ((t = now() - t0) < budget);
    return (double)copies / t;
}

int main(int argc, char **argv)
{
    if (argc > 1)
        budget = atof(argv[1]);
    static const struct { const char *name; struct jam_model model; } kernels[] = {
        { "slow", { JAM_RULE_SLOW, false } },
        { "slow --dual", { JAM_RULE_SLOW, true } },
        { "speedy", { JAM_RULE_SPEEDY, false } },
    };
    printf("ring step, site updates per second (one core); baselines in the same run\n\n");
    printf("%-12s %10s %12s %12s %12s %10s %10s\n", "kernel", "N", "fast",
           "per-site", "memcpy", "fast/site", "fast/copy");
    for (int e = 10; e <= 24; e += e < 16 ? 6 : 4) {
        size_t n = (size_t)1 << e;
        jam_ring *a = jam_ring_create(n), *b = jam_ring_create(n);
        uint8_t *x = malloc(n), *y = malloc(n);
        if (!a || !b || !x || !y)
            return 1;
        struct jam_init_spec spec;
        jam_init_parse("random:rho=0.5,seed=1", &spec, NULL, 0);
        size_t bytes = jam_ring_word_count(a) * sizeof(uint64_t);
        double copy = rate_memcpy(jam_ring_words_mut(b), jam_ring_words(a), bytes) *
                      (double)n;
        for (size_t k = 0; k < sizeof kernels / sizeof kernels[0]; k++) {
            jam_init_fill(&spec, a);
            oracle_from_ring(a, x);
            double fast = rate_fast(&kernels[k].model, a, b) * (double)n;
            double site = rate_oracle(&kernels[k].model, x, y, n) * (double)n;
            printf("%-12s %10zu %12.3g %12.3g %12.3g %9.0fx %9.2fx\n",
                   kernels[k].name, n, fast, site, copy, fast / site, fast / copy);
        }
        jam_ring_destroy(a);
        jam_ring_destroy(b);
        free(x);
        free(y);
    }

    /* The unbounded line: a window of 10^4 sites over 10^5 steps, computed
     * through its light cone (2 x 10^5 + 10^4 sites at the start). */
    printf("\nunbounded line, window of 10^4 sites, 10^5 steps (slow model)\n");
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.45,seed=3", &spec, NULL, 0);
    struct jam_model slow = { JAM_RULE_SLOW, false };
    struct jam_line_options lo = { -5000, 4999, 100000, 0 };
    double t0 = now();
    jam_line *line = jam_line_create(&slow, &spec, &lo);
    double t1 = now();
    for (int t = 0; t < 100000; t++)
        jam_line_step(line);
    double t2 = now();
    uint64_t buffer = jam_ring_sites(jam_line_buffer(line));
    jam_line_destroy(line);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("  buffer %llu sites; fill %.3f s, steps %.3f s\n",
           (unsigned long long)buffer, t1 - t0, t2 - t1);
    printf("  window site updates/s %.3g, buffer site updates/s %.3g, "
           "peak RSS of this benchmark %ld KiB\n",
           1e4 * 1e5 / (t2 - t1), (double)buffer * 1e5 / (t2 - t1), ru.ru_maxrss);

    /* The multi-row road against its per-site oracle: N = 2^16, K = 8. */
    {
        enum { RN = 1 << 16, RK = 8 };
        enum jam_status st;
        jam_road *a = jam_road_from_spec("random:rho=0.4,seed=5", RN, RK, &st, NULL, 0);
        jam_road *b = jam_road_create(RN, RK);
        struct jam_road_rules rules;
        jam_road_rules_defaults(&rules);
        uint8_t *x = malloc((size_t)RN * RK), *y = malloc((size_t)RN * RK);
        uint8_t *arr = malloc((size_t)RN * RK);
        for (size_t r = 0; r < RK; r++)
            for (size_t i = 0; i < RN; i++)
                x[r * RN + i] = jam_road_get(a, i, r);
        uint64_t steps = 0;
        double r0 = now(), t;
        do {
            jam_road_step(&rules, a, b, NULL);
            jam_road *tmp = a;
            a = b;
            b = tmp;
            steps++;
        } while ((t = now() - r0) < budget);
        double fast = (double)steps * RN * RK / t;
        steps = 0;
        r0 = now();
        do {
            oracle_road_step(&rules, x, y, RN, RK, arr, NULL, NULL, NULL);
            uint8_t *tmp = x;
            x = y;
            y = tmp;
            steps++;
        } while ((t = now() - r0) < budget);
        double site = (double)steps * RN * RK / t;
        printf("\nroad2d, N = 2^16, K = 8: %.3g site updates/s, per-site oracle %.3g: %.0fx\n",
               fast, site, fast / site);
        jam_road_destroy(a);
        jam_road_destroy(b);
        free(x);
        free(y);
        free(arr);
    }
    return 0;
}
