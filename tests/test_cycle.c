/*
 * Brent's search against the naive one that remembers every state, on
 * random rings small enough to store whole orbits, for every model; and
 * the step limit.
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
