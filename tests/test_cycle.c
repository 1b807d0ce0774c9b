/*
 * Brent's search against the naive one that remembers every state, on
 * random rings small enough to store whole orbits, for every model; the
 * theorems' shortcut (jam_cycle_fast) against Brent's search on every ring
 * of up to 16 sites and, against a Brent written here over single steps,
 * on random rings up to 10^5 sites; and the step limit.
 */
#include <stdio.h>
#include <stdlib.h>

#include "jamscope.h"
#include "jamscope_private.h"

static int failures;

/* Transient and period by storing the orbit's hashes and states. */
static void naive(const struct jam_model *model, const jam_ring *x0,
                  uint64_t *mu, uint64_t *lambda)
{
    size_t n = jam_ring_sites(x0);
    size_t cap = 4 * n + 8;
    jam_ring **orbit = calloc(cap, sizeof *orbit);
    orbit[0] = jam_ring_new(n);
    jam_ring_copy(orbit[0], x0);
    for (size_t t = 1; t < cap; t++) {
        orbit[t] = jam_ring_new(n);
        jam_model_step(model, orbit[t - 1], orbit[t]);
        for (size_t s = 0; s < t; s++) {
            if (jam_ring_equal(orbit[s], orbit[t])) {
                *mu = s;
                *lambda = t - s;
                for (size_t i = 0; i <= t; i++)
                    jam_ring_destroy(orbit[i]);
                free(orbit);
                return;
            }
        }
    }
    abort(); /* ring orbits close within 1.5 N steps */
}

/* Brent's method over single steps, written out here. */
static void brent(const struct jam_model *model, const jam_ring *x0, uint64_t *mu,
                  uint64_t *lambda)
{
    size_t n = jam_ring_sites(x0);
    jam_ring *tort = jam_ring_new(n), *hare = jam_ring_new(n), *tmp = jam_ring_new(n);
    jam_ring_copy(tort, x0);
    jam_model_step(model, x0, hare);
    uint64_t power = 1, lam = 1;
    while (!jam_ring_equal(tort, hare)) {
        if (power == lam) {
            jam_ring_copy(tort, hare);
            power *= 2;
            lam = 0;
        }
        jam_model_step(model, hare, tmp);
        jam_ring_copy(hare, tmp);
        lam++;
    }
    jam_ring_copy(tort, x0);
    jam_ring_copy(hare, x0);
    for (uint64_t i = 0; i < lam; i++) {
        jam_model_step(model, hare, tmp);
        jam_ring_copy(hare, tmp);
    }
    uint64_t m = 0;
    while (!jam_ring_equal(tort, hare)) {
        jam_model_step(model, tort, tmp);
        jam_ring_copy(tort, tmp);
        jam_model_step(model, hare, tmp);
        jam_ring_copy(hare, tmp);
        m++;
    }
    *mu = m;
    *lambda = lam;
    jam_ring_destroy(tort);
    jam_ring_destroy(hare);
    jam_ring_destroy(tmp);
}

static void fast_against(const struct jam_model *model, const jam_ring *x, uint64_t want_mu,
                         uint64_t want_lambda, const char *what)
{
    uint64_t mu = 0, lambda = 0;
    enum jam_status st = jam_cycle_fast(model, x, &mu, &lambda, NULL);
    if (st != JAM_OK || mu != want_mu || lambda != want_lambda) {
        if (failures++ < 20)
            fprintf(stderr, "%s (rule %d, dual %d, N=%zu): fast %llu/%llu (%s), "
                    "Brent %llu/%llu\n", what, (int)model->rule, (int)model->dual,
                    jam_ring_sites(x), (unsigned long long)mu, (unsigned long long)lambda,
                    jam_strerror(st), (unsigned long long)want_mu,
                    (unsigned long long)want_lambda);
    }
}

int main(void)
{
    static const struct jam_model models[] = {
        { JAM_RULE_SLOW, false }, { JAM_RULE_SLOW, true },
        { JAM_RULE_SPEEDY, false },
    };
    char text[64];
    for (uint64_t seed = 1; seed <= 300; seed++) {
        size_t n = 1 + (size_t)(seed % 70);
        jam_ring *x = jam_ring_new(n);
        struct jam_init_spec spec;
        snprintf(text, sizeof text, "random:rho=%.2f,seed=%llu",
                 (double)(seed % 21) / 20.0, (unsigned long long)seed);
        jam_init_parse(text, &spec, NULL, 0);
        jam_init_fill(&spec, x);
        for (size_t mi = 0; mi < sizeof models / sizeof models[0]; mi++) {
            uint64_t mu, lambda, want_mu, want_lambda;
            enum jam_status st = jam_cycle_find(&models[mi], x, 1000000, &mu, &lambda);
            naive(&models[mi], x, &want_mu, &want_lambda);
            if (st != JAM_OK || mu != want_mu || lambda != want_lambda) {
                failures++;
                fprintf(stderr, "seed %llu model %zu N=%zu: brent %llu/%llu, "
                        "naive %llu/%llu (%s)\n", (unsigned long long)seed, mi, n,
                        (unsigned long long)mu, (unsigned long long)lambda,
                        (unsigned long long)want_mu,
                        (unsigned long long)want_lambda, jam_strerror(st));
            }
        }
        jam_ring_destroy(x);
    }

    /* The shortcut on every ring of up to 16 sites. */
    for (size_t n = 1; n <= 16; n++) {
        jam_ring *x = jam_ring_new(n);
        for (uint64_t bits = 0; bits < (UINT64_C(1) << n); bits++) {
            for (size_t i = 0; i < n; i++)
                jam_ring_set(x, i, (bits >> i) & 1);
            for (size_t mi = 0; mi < sizeof models / sizeof models[0]; mi++) {
                uint64_t mu, lambda;
                brent(&models[mi], x, &mu, &lambda);
                snprintf(text, sizeof text, "ring %llx", (unsigned long long)bits);
                fast_against(&models[mi], x, mu, lambda, text);
            }
        }
        jam_ring_destroy(x);
    }
    /* ... and on random rings, round the densities where the regime
     * changes, up to 10^5 sites. */
    static const size_t sizes[] = { 4096, 4099, 10007, 65536, 100000 };
    static const char *const rhos[] = { "0.2", "0.45", "1/2", "0.55", "0.8" };
    for (size_t z = 0; z < sizeof sizes / sizeof sizes[0]; z++)
        for (size_t r = 0; r < sizeof rhos / sizeof rhos[0]; r++) {
            snprintf(text, sizeof text, "random:rho=%s,seed=%zu", rhos[r], 3 + z);
            struct jam_init_spec spec;
            jam_init_parse(text, &spec, NULL, 0);
            jam_ring *x = jam_ring_new(sizes[z]);
            jam_init_fill(&spec, x);
            for (size_t mi = 0; mi < sizeof models / sizeof models[0]; mi++) {
                if (sizes[z] > 10007 && mi == 1)
                    continue; /* the dual is the complement's: the small ones do */
                uint64_t mu, lambda;
                brent(&models[mi], x, &mu, &lambda);
                fast_against(&models[mi], x, mu, lambda, text);
            }
            jam_ring_destroy(x);
        }

    /* A jam of 3 on 8 sites: transient 2, period 8; 5 steps are too few. */
    jam_ring *jam = jam_ring_new(8);
    for (int i = 0; i < 3; i++)
        jam_ring_set(jam, (size_t)i, true);
    uint64_t mu = 0, lambda = 0;
    struct jam_model slow = { JAM_RULE_SLOW, false };
    if (jam_cycle_find(&slow, jam, 5, &mu, &lambda) != JAM_ELIMIT) {
        failures++;
        fprintf(stderr, "step limit not reported\n");
    }
    if (jam_cycle_find(&slow, jam, 100, &mu, &lambda) != JAM_OK || mu != 2 ||
        lambda != 8) {
        failures++;
        fprintf(stderr, "jam:m=3 on 8: transient %llu period %llu\n",
                (unsigned long long)mu, (unsigned long long)lambda);
    }
    jam_ring_destroy(jam);
    return failures ? 1 : 0;
}
