/*
 * Site updates per second of the ring kernels against baselines measured in
 * the same run: the per-site oracle (tests/oracle.c) and a memcpy of the
 * ring's bytes (what any kernel that streams its state once per step must
 * pay), and a plain scalar 64-bit word loop of rule 184; temporal blocking
 * against one step a pass; each vector variant; then the jump, the cycle
 * search, the tracer, the speedy moves, the line and the road against
 * theirs.  Prints figures; it passes or fails nothing.
 *
 *   bench_step [SECONDS]   time per measurement, default 0.3
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "jamscope_private.h"
#include "oracle.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double budget = 0.3;
static volatile uint64_t sink;

/* The targets, as measured on the way (printed last). */
static struct {
    double plain20, oracle20; /* one core, 2^20: over the plain word loop, the oracle */
    double two24;             /* two threads over one at 2^24 */
    double step28, pass28;    /* at 2^28 over memcpy: a step a pass, 64 a pass */
} got;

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

/* The baseline the issue measures against: rule 184 as a plain scalar
 * 64-bit word loop (N a multiple of 64), kept scalar on purpose. */
__attribute__((optimize("no-tree-vectorize"))) static void
plain_word_step(const uint64_t *a, uint64_t *b, size_t words)
{
    for (size_t i = 0; i < words; i++) {
        uint64_t w = a[i], prev = a[i ? i - 1 : words - 1], next = a[i + 1 < words ? i + 1 : 0];
        uint64_t left = w << 1 | prev >> 63, right = w >> 1 | next << 63;
        b[i] = (~w & left) | (w & right);
    }
}

static double rate_plain(jam_ring *a, jam_ring *b)
{
    uint64_t *x = jam_ring_words_mut(a), *y = jam_ring_words_mut(b);
    size_t words = jam_ring_word_count(a);
    uint64_t steps = 0;
    double t0 = now(), t;
    do {
        for (int i = 0; i < 8; i++) {
            plain_word_step(x, y, words);
            uint64_t *tmp = x;
            x = y;
            y = tmp;
        }
        steps += 8;
    } while ((t = now() - t0) < budget);
    sink += x[0];
    return (double)steps / t;
}

/* Steps per second with a stepper of `threads` threads, `pass` steps a
 * pass over the ring (1, or JAM_PASS_STEPS for temporal blocking). */
static double rate_stepper(const struct jam_model *model, jam_ring *a, jam_ring *b,
                           unsigned threads, unsigned pass)
{
    jam_stepper *st = jam_stepper_new(model, threads);
    uint64_t steps = 0;
    double t0 = now(), t;
    do {
        for (int i = 0; i < 8; i++) {
            jam_stepper_advance(st, a, b, pass);
            jam_ring *tmp = a;
            a = b;
            b = tmp;
        }
        steps += 8 * pass;
    } while ((t = now() - t0) < budget);
    jam_stepper_destroy(st);
    sink += jam_ring_words(a)[0];
    return (double)steps / t;
}

static double rate_threads(const struct jam_model *model, jam_ring *a, jam_ring *b,
                           unsigned threads)
{
    return rate_stepper(model, a, b, threads, 1);
}

/* Steps per second of the word-parallel kernel (a stepper of one thread
 * steps with jam_model_step itself). */
static double rate_fast(const struct jam_model *model, jam_ring *a, jam_ring *b)
{
    return rate_threads(model, a, b, 1);
}

static double rate_pass(const struct jam_model *model, jam_ring *a, jam_ring *b,
                        unsigned threads)
{
    return rate_stepper(model, a, b, threads, JAM_PASS_STEPS);
}

/* Many steps with nothing drawn between them (sweeps, transients, --start
 * below the jump's threshold): a step a pass over the ring against
 * JAM_PASS_STEPS steps a pass, and both against memcpy, the bound of the
 * first past the caches. */
static void passes(void)
{
    printf("\nslow model, many steps with nothing drawn: temporal blocking (%d steps a pass)\n"
           "against one step a pass; site updates per second\n\n", JAM_PASS_STEPS);
    printf("%-6s %7s %12s %12s %12s %12s %12s %11s %11s\n", "N", "threads", "step/pass",
           "64/pass", "memcpy", "64/step", "step/copy", "64/copy", "64: 2 vs 1");
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.5,seed=1", &spec, NULL, 0);
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    for (int e = 16; e <= 28; e += e < 24 ? 4 : 2) {
        size_t n = (size_t)1 << e;
        jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
        if (!a || !b)
            exit(1);
        jam_init_fill(&spec, a);
        size_t bytes = jam_ring_word_count(a) * sizeof(uint64_t);
        double copy = rate_memcpy(jam_ring_words_mut(b), jam_ring_words(a), bytes) * (double)n;
        double one_pass1 = 0;
        for (unsigned th = 1; th <= 2; th++) {
            double step = rate_threads(&slow, a, b, th) * (double)n;
            double pass = rate_pass(&slow, a, b, th) * (double)n;
            if (th == 1)
                one_pass1 = pass;
            if (th == 1 && e == 28) {
                got.step28 = step / copy;
                got.pass28 = pass / copy;
            }
            printf("2^%-4d %7u %12.3g %12.3g %12.3g %11.2fx %11.2fx %10.2fx ", e, th, step,
                   pass, copy, pass / step, step / copy, pass / copy);
            if (th == 2)
                printf("%10.2fx", pass / one_pass1);
            printf("\n");
        }
        jam_ring_destroy(a);
        jam_ring_destroy(b);
    }
}

static void table_row(const char *kernel, const char *size, double figure, const char *unit,
                      const char *baseline, double base)
{
    printf("%-30s %-10s %11.3g %-16s %-26s %11.3g %9.2fx\n", kernel, size, figure, unit,
           baseline, base, figure / base);
}

/* The kernels the word step does not cover, each with its baseline. */
static void other_kernels(void)
{
    printf("\nother kernels, baselines in the same run\n\n");
    printf("%-30s %-10s %11s %-16s %-26s %11s %10s\n", "kernel", "size", "figure", "unit",
           "baseline", "baseline", "ratio");
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.47,seed=3", &spec, NULL, 0);
    const struct jam_model slow = { JAM_RULE_SLOW, false };

    /* Two threads on one ring against one. */
    for (int e = 20; e <= 26; e += 2) {
        size_t n = (size_t)1 << e;
        jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
        jam_init_fill(&spec, a);
        double one = rate_threads(&slow, a, b, 1) * (double)n;
        double two = rate_threads(&slow, a, b, 2) * (double)n;
        char sz[32];
        snprintf(sz, sizeof sz, "2^%d", e);
        table_row("slow step, 2 threads", sz, two, "site updates/s", "1 thread", one);
        if (e == 24)
            got.two24 = two / one;
        jam_ring_destroy(a);
        jam_ring_destroy(b);
    }
    /* The exact jump against stepping the same number of steps. */
    {
        size_t n = 1 << 20;
        jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
        jam_init_fill(&spec, a);
        double t0 = now();
        jam_model_jump(&slow, a, 1000000000);
        double jump = now() - t0;
        jam_init_fill(&spec, b);
        double step = 1 / rate_fast(&slow, a, b); /* seconds a step */
        char sz[32];
        snprintf(sz, sizeof sz, "2^20");
        table_row("jump 10^9 steps (exact)", sz, 1e9 * (double)n / jump, "site-steps/s",
                  "stepping, word kernel", (double)n / step);
        jam_ring_destroy(a);
        jam_ring_destroy(b);
    }
    /* Cycle detection: the jump's shortcut (N >= 4096) against Brent's
     * stepping, the first at 2^20 and the other at 4095, per site-step of
     * the orbit found. */
    {
        size_t n = 1 << 20;
        jam_ring *a = jam_ring_new(n);
        jam_init_fill(&spec, a);
        uint64_t mu, p;
        double t0 = now();
        jam_cycle_find(&slow, a, UINT64_MAX, &mu, &p);
        double t = now() - t0;
        double brent_small;
        {
            size_t m = 4095;
            jam_ring *c = jam_ring_new(m);
            jam_init_fill(&spec, c);
            uint64_t mu2, p2;
            double t1 = now();
            int reps = 0;
            do {
                jam_cycle_find(&slow, c, UINT64_MAX, &mu2, &p2);
                reps++;
            } while (now() - t1 < budget);
            brent_small = (double)reps * (double)(mu2 + p2) * (double)m / (now() - t1);
            jam_ring_destroy(c);
        }
        table_row("cycle search, jump shortcut", "2^20", (double)(mu + p) * (double)n / t,
                  "orbit site-steps/s", "Brent's stepping, N=4095", brent_small);
        jam_ring_destroy(a);
    }
    /* Tracer jumps: find-next-set-bit over words against a site walk. */
    {
        size_t n = 1 << 20;
        jam_ring *a = jam_ring_new(n);
        struct jam_init_spec sp;
        jam_init_parse("random:rho=0.05,seed=9", &sp, NULL, 0);
        jam_init_fill(&sp, a);
        uint64_t jumps = 0, walked = 0;
        double t0 = now(), t;
        size_t y = 0;
        do {
            for (int i = 0; i < 1000; i++) {
                int64_t d = jam_tracer_jump_ring(a, y, JAM_FORWARD);
                y = (y + (size_t)d) % n;
                walked += (uint64_t)d;
            }
            jumps += 1000;
        } while ((t = now() - t0) < budget);
        double fast = (double)walked / t;
        uint64_t sites = 0;
        t0 = now();
        y = 0;
        do {
            for (int i = 0; i < 1000; i++) {
                size_t z = (y + 1) % n;
                while (!jam_ring_get(a, z))
                    z = (z + 1) % n, sites++;
                sites++;
                y = z;
            }
        } while ((t = now() - t0) < budget);
        table_row("tracer jumps (rho 0.05)", "2^20", fast, "sites passed/s", "site-by-site walk",
                  (double)sites / t);
        sink += jumps;
        jam_ring_destroy(a);
    }
}

/* Each vector variant of the kernels this processor has, against the
 * plain scalar word loop: one step at 2^20 sites (in the caches) and
 * passes of 64 steps at 2^28 (past them). */
static void variants(void)
{
    printf("\nvector variants of the slow step (chosen at run time; tests run each)\n\n");
    printf("%-24s %14s %14s %12s %14s %14s %12s\n", "variant", "2^20 step", "plain word",
           "ratio", "2^28 64/pass", "memcpy 2^28", "ratio");
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.5,seed=1", &spec, NULL, 0);
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    size_t small = (size_t)1 << 20, big = (size_t)1 << 28;
    jam_ring *a = jam_ring_new(small), *b = jam_ring_new(small);
    jam_ring *c = jam_ring_new(big), *d = jam_ring_new(big);
    if (!a || !b || !c || !d)
        exit(1);
    jam_init_fill(&spec, a);
    jam_init_fill(&spec, c);
    double plain = rate_plain(a, b) * (double)small;
    double copy = rate_memcpy(jam_ring_words_mut(d), jam_ring_words(c),
                              jam_ring_word_count(c) * sizeof(uint64_t)) * (double)big;
    for (int isa = (int)jam_isa_best(); isa >= 0; isa--) {
        jam_isa_limit((enum jam_isa)isa);
        double step = rate_fast(&slow, a, b) * (double)small;
        double pass = rate_pass(&slow, c, d, 1) * (double)big;
        printf("%-24s %14.3g %14.3g %11.2fx %14.3g %14.3g %11.2fx\n",
               jam_isa_name(jam_isa_active()), step, plain, step / plain, pass, copy,
               pass / copy);
    }
    jam_isa_limit(jam_isa_best());
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    jam_ring_destroy(c);
    jam_ring_destroy(d);
}

/* The speedy step with every particle's move, as the diagram's world lines
 * and tracers need them, against the oracle doing both site by site. */
static void speedy_moves(void)
{
    size_t n = (size_t)1 << 20;
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.3,seed=5", &spec, NULL, 0);
    const struct jam_model speedy = { JAM_RULE_SPEEDY, false };
    jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
    uint8_t *x = malloc(n), *y = malloc(n);
    uint64_t *disp = malloc(n * sizeof *disp);
    if (!a || !b || !x || !y || !disp)
        exit(1);
    jam_init_fill(&spec, a);
    oracle_from_ring(a, x);
    size_t m = jam_ring_count(a);
    uint64_t steps = 0;
    double t0 = now(), t;
    do {
        jam_model_displacements(&speedy, a, disp, m);
        jam_model_step(&speedy, a, b);
        jam_ring *tmp = a;
        a = b;
        b = tmp;
        steps++;
    } while ((t = now() - t0) < budget);
    double fast = (double)steps * (double)n / t;
    sink += disp[0];
    steps = 0;
    t0 = now();
    do {
        oracle_step(&speedy, x, y, n, disp);
        uint8_t *tmp = x;
        x = y;
        y = tmp;
        steps++;
    } while ((t = now() - t0) < budget);
    table_row("speedy step + moves (0.3)", "2^20", fast, "site updates/s", "per-site oracle",
              (double)steps * (double)n / t);
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    free(x);
    free(y);
    free(disp);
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
    printf("%-12s %10s %12s %12s %12s %12s %10s %10s %10s\n", "kernel", "N", "fast",
           "plain word", "per-site", "memcpy", "fast/plain", "fast/site", "fast/copy");
    for (int e = 10; e <= 28; e += e < 16 ? 6 : e < 24 ? 4 : 2) {
        size_t n = (size_t)1 << e;
        jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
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
            double plain = rate_plain(a, b) * (double)n;
            if (e == 20 && k == 0) {
                got.plain20 = fast / plain;
                got.oracle20 = fast / site;
            }
            printf("%-12s %10zu %12.3g %12.3g %12.3g %12.3g %11.2fx %9.0fx %9.2fx\n",
                   kernels[k].name, n, fast, plain, site, copy, fast / plain, fast / site,
                   fast / copy);
        }
        jam_ring_destroy(a);
        jam_ring_destroy(b);
        free(x);
        free(y);
    }

    passes();
    variants();
    other_kernels();
    speedy_moves();

    /* The unbounded line: a window of 10^4 sites over 10^5 steps, computed
     * through its light cone (2 x 10^5 + 10^4 sites at the start). */
    printf("\nunbounded line, window of 10^4 sites, 10^5 steps (slow model)\n");
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.45,seed=3", &spec, NULL, 0);
    struct jam_model slow = { JAM_RULE_SLOW, false };
    struct jam_line_options lo = { -5000, 4999, 100000, 0 };
    double t0 = now();
    jam_line *line = jam_line_new(&slow, &spec, &lo);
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
        jam_road *a = jam_road_parse("random:rho=0.4,seed=5", RN, RK, &st, NULL, 0);
        jam_road *b = jam_road_new(RN, RK);
        jam_road_context *ctx;
        jam_road_context_create(RN, RK, &ctx);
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
            jam_road_context_step(ctx, &rules, a, b, NULL);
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
        jam_road_context_destroy(ctx);
        jam_road_destroy(a);
        jam_road_destroy(b);
        free(x);
        free(y);
        free(arr);
    }

    printf("\nissue 10's targets for the step (what they ask; what this run measured)\n");
    printf("  one core, 2^20, over the plain word kernel   >= 0.95x   %.2fx\n", got.plain20);
    printf("  one core, 2^20, over the per-site oracle     >= 150x    %.0fx\n", got.oracle20);
    printf("  two threads over one, 2^24                   >= 1.6x    %.2fx\n", got.two24);
    printf("  2^28 over memcpy, one step a pass            >= 0.60x   %.2fx\n", got.step28);
    printf("  2^28 over memcpy, 64 steps a pass (blocking) beyond 1x  %.2fx\n", got.pass28);
    return 0;
}
