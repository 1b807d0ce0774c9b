/*
 * The word-parallel step, particle moves and observables against the
 * per-site oracle, bit for bit, for every model variant on random rings of
 * every size 1..300 and of sizes around multiples of 64 up to 4160, for
 * many steps; plus a seeded sweep whose summed hashes are pinned.  All of
 * it once for each vector variant of the kernels the processor runs.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "oracle.h"
#include "jamscope_private.h"

static const struct jam_model models[] = {
    { JAM_RULE_SLOW, false },
    { JAM_RULE_SLOW, true },
    { JAM_RULE_SPEEDY, false },
    { JAM_RULE_SPEEDY, true },
};

#include "expect.h"

static void fill_random(jam_ring *r, double rho, uint64_t seed)
{
    char text[64];
    struct jam_init_spec spec;
    snprintf(text, sizeof text, "random:rho=%.3f,seed=%llu", rho,
             (unsigned long long)seed);
    if (jam_init_parse(text, &spec, NULL, 0) != JAM_OK)
        abort();
    jam_init_fill(&spec, r);
}

static bool same_obs(const struct jam_observables *a, const struct jam_observables *b)
{
    return memcmp(a, b, sizeof *a) == 0;
}

/* Runs `steps` steps of every model from one random ring of n sites. */
static void compare(size_t n, double rho, uint64_t seed, unsigned steps)
{
    jam_ring *cur = jam_ring_new(n), *next = jam_ring_new(n);
    uint8_t *x = malloc(n), *y = malloc(n), *got = malloc(n);
    uint64_t *disp = malloc(n * sizeof *disp), *want = malloc(n * sizeof *want);
    if (!cur || !next || !x || !y || !got || !disp || !want)
        abort();
    for (size_t mi = 0; mi < sizeof models / sizeof models[0]; mi++) {
        const struct jam_model *model = &models[mi];
        fill_random(cur, rho, seed);
        oracle_from_ring(cur, x);
        for (unsigned t = 0; t < steps; t++) {
            struct jam_observables fast, slow;
            jam_observe(model, cur, &fast);
            oracle_observe(model, x, n, &slow);
            EXPECT(same_obs(&fast, &slow),
                   "observables differ: model %zu N=%zu t=%u (free %llu/%llu, "
                   "clusters %llu/%llu, longest %llu/%llu)",
                   mi, n, t, (unsigned long long)fast.free,
                   (unsigned long long)slow.free,
                   (unsigned long long)fast.clusters,
                   (unsigned long long)slow.clusters,
                   (unsigned long long)fast.longest_cluster,
                   (unsigned long long)slow.longest_cluster);

            size_t m = jam_ring_count(cur);
            jam_model_displacements(model, cur, disp, m);
            jam_model_step(model, cur, next);
            oracle_step(model, x, y, n, want);
            oracle_from_ring(next, got);
            EXPECT(memcmp(got, y, n) == 0, "step differs: model %zu N=%zu t=%u",
                   mi, n, t);
            EXPECT(m == 0 || memcmp(disp, want, m * sizeof *disp) == 0,
                   "moves differ: model %zu N=%zu t=%u", mi, n, t);
            /* The padding past N stays zero. */
            const uint64_t *w = jam_ring_words(next);
            size_t words = jam_ring_word_count(next);
            EXPECT(n % 64 == 0 || (w[words - 1] >> (n % 64)) == 0,
                   "padding bits set: model %zu N=%zu", mi, n);
            jam_ring *tmp = cur;
            cur = next;
            next = tmp;
            memcpy(x, y, n);
        }
    }
    jam_ring_destroy(cur);
    jam_ring_destroy(next);
    free(x);
    free(y);
    free(got);
    free(disp);
    free(want);
}

/* One run of L equal sites at every offset s (across word edges and round
 * the wrap) in a background with no run longer than 2, and beside it a
 * second run of L - 1 or L + 1: the word-window search for the longest runs
 * (exact below 32 sites, refined above) against the oracle, for ones and
 * for zeros, at lengths around 31, 32 and 64. */
static void runs_placed(size_t n)
{
    static const size_t lengths[] = { 2, 3, 5, 15, 16, 17, 30, 31, 32, 33, 34, 63, 64, 65, 100 };
    jam_ring *r = jam_ring_new(n);
    uint8_t *x = malloc(n);
    if (!r || !x)
        abort();
    const struct jam_model *model = &models[0];
    for (size_t li = 0; li < sizeof lengths / sizeof lengths[0]; li++) {
        size_t len = lengths[li];
        if (2 * len + 8 > n)
            continue;
        for (int value = 0; value <= 1; value++)
            for (size_t s = 0; s < n; s += (s % 64 < 3 || s % 64 > 60 || s + 70 > n) ? 1 : 7) {
                for (size_t i = 0; i < n; i++) /* 110110...: runs of 2 and 1 */
                    x[i] = (uint8_t)((i % 3 != 2) == (value == 1) ? 0 : 1);
                for (size_t i = 0; i < len; i++)
                    x[(s + i) % n] = (uint8_t)value;
                x[(s + len) % n] = (uint8_t)!value;
                x[(s + n - 1) % n] = (uint8_t)!value;
                size_t other = s + len + 1 + n / 3, olen = len + (s % 2 ? 1 : -1);
                for (size_t i = 0; i < olen && other + i + 2 < s + n; i++)
                    x[(other + i) % n] = (uint8_t)value;
                jam_ring_clear(r);
                for (size_t i = 0; i < n; i++)
                    if (x[i])
                        jam_ring_set(r, i, true);
                struct jam_observables fast, slow;
                jam_observe(model, r, &fast);
                oracle_observe(model, x, n, &slow);
                EXPECT(same_obs(&fast, &slow),
                       "runs placed: N=%zu run of %zu %ds at %zu: longest %llu/%llu, "
                       "holes %llu/%llu", n, len, value, s,
                       (unsigned long long)fast.longest_cluster,
                       (unsigned long long)slow.longest_cluster,
                       (unsigned long long)fast.longest_hole_cluster,
                       (unsigned long long)slow.longest_hole_cluster);
            }
    }
    jam_ring_destroy(r);
    free(x);
}

/* The seeded sweep: for seeds 1..32 run 200 steps of each model on a ring
 * of 1000 sites and add the final states' hashes.  A changed constant means
 * changed dynamics; JAM_SWEEP_SEED=s prints one seed's hashes to bisect. */
static uint64_t sweep(int only_seed)
{
    uint64_t total = 0;
    jam_ring *a = jam_ring_new(1000), *b = jam_ring_new(1000);
    for (uint64_t seed = 1; seed <= 32; seed++) {
        for (size_t mi = 0; mi < sizeof models / sizeof models[0]; mi++) {
            fill_random(a, 0.1 + 0.025 * (double)seed, seed);
            for (int t = 0; t < 200; t++) {
                jam_model_step(&models[mi], a, b);
                jam_ring *tmp = a;
                a = b;
                b = tmp;
            }
            uint64_t h = jam_ring_hash(a);
            if (only_seed == (int)seed)
                printf("seed %llu model %zu hash %016llx\n",
                       (unsigned long long)seed, mi, (unsigned long long)h);
            total += h;
        }
    }
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    return total;
}

int main(void)
{
    const char *only = getenv("JAM_SWEEP_SEED");
    if (only) {
        sweep(atoi(only));
        return 0;
    }
    /* Every vector variant this processor has, the baseline last. */
    for (int isa = (int)jam_isa_best(); isa >= 0; isa--) {
        EXPECT(jam_isa_limit((enum jam_isa)isa) == (enum jam_isa)isa, "isa %d", isa);
        printf("kernels: %s\n", jam_isa_name(jam_isa_active()));
        uint64_t seed = 1;
        for (size_t n = 1; n <= 300; n++)
            compare(n, (double)(n % 11) / 10.0, seed++, 40);
        for (size_t k = 2; k <= 65; k++)
            for (long d = -1; d <= 1; d++)
                compare((size_t)((long)(64 * k) + d), 0.2 + 0.6 * (double)(k % 4) / 3.0,
                        seed++, 25);
        for (size_t n = 120; n <= 200; n += 8)
            runs_placed(n + n % 3);
        runs_placed(1000);
        runs_placed(1024);
        /* Densities near 1/2 over long runs, through the whole transient. */
        compare(257, 0.5, 99, 400);
        compare(1000, 0.55, 100, 600);

        uint64_t total = sweep(0);
        const uint64_t expected = UINT64_C(0xc1e437b3a0178898);
        EXPECT(total == expected, "sweep hash %016llx, expected %016llx",
               (unsigned long long)total, (unsigned long long)expected);
    }
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
