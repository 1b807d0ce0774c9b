/*
 * jam_model_jump, the exact jump ahead (jump.c), against stepping: every
 * configuration of every ring up to 12 sites and every t <= 2N + 2, for
 * the slow model, its dual and the speedy model; random rings up to 300
 * sites and around 64k at huge t (10^12, 2^64 - 1, ...), checked through
 * the slow model's orbit (transient at most N, period dividing N:
 * Theorem 1D-th), so T^t = T^t' with t' = N + (t - N) mod N.  The
 * stepping is the per-site oracle's (tests/oracle.c) up to 512 sites, the
 * library's kernel (held against the oracle by test_kernels) on the big
 * rings.
 */
#include <stdlib.h>

#include "expect.h"
#include "jamscope_private.h"
#include "jamscope.h"
#include "oracle.h"

static const struct jam_model models[] = {
    { JAM_RULE_SLOW, false }, { JAM_RULE_SLOW, true }, { JAM_RULE_SPEEDY, false },
};

static uint64_t rng = 0x9E3779B97F4A7C15u;
static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

/* dst = T src by the oracle, site by site (the kernel past 512 sites). */
static void ref_step(const struct jam_model *model, const jam_ring *src, jam_ring *dst)
{
    size_t n = jam_ring_sites(src);
    if (n > 512) {
        jam_model_step(model, src, dst);
        return;
    }
    uint8_t x[512], y[512];
    oracle_from_ring(src, x);
    oracle_step(model, x, y, n, NULL);
    oracle_to_ring(y, dst);
}

static void exhaustive(void)
{
    unsigned long tried = 0;
    for (size_t mi = 0; mi < 3; mi++)
        for (size_t n = 1; n <= 12; n++) {
            jam_ring *x = jam_ring_new(n), *y = jam_ring_new(n), *z = jam_ring_new(n),
                     *tmp = jam_ring_new(n);
            for (unsigned long c = 0; c < (1ul << n); c++) {
                for (size_t s = 0; s < n; s++)
                    jam_ring_set(x, s, (c >> s) & 1);
                jam_ring_copy(y, x);
                for (uint64_t t = 1; t <= 2 * n + 2; t++) {
                    ref_step(&models[mi], y, tmp);
                    jam_ring_copy(y, tmp);
                    jam_ring_copy(z, x);
                    EXPECT(jam_model_jump(&models[mi], z, t) == JAM_OK, "jump failed");
                    EXPECT(jam_ring_equal(z, y), "model %zu N=%zu config %lx t=%llu differs",
                           mi, n, c, (unsigned long long)t);
                    tried++;
                }
            }
            jam_ring_destroy(x);
            jam_ring_destroy(y);
            jam_ring_destroy(z);
            jam_ring_destroy(tmp);
        }
    printf("exhaustive: %lu jumps equal to stepping\n", tried);
}

static void huge_steps(size_t n, const struct jam_model *model)
{
    jam_ring *x = jam_ring_new(n), *a = jam_ring_new(n), *b = jam_ring_new(n);
    unsigned percent = 5 + (unsigned)(next() % 90);
    for (size_t s = 0; s < n; s++)
        jam_ring_set(x, s, next() % 100 < percent);
    const uint64_t ts[] = { n - 1, n, n + 1, 2 * n, 3 * n + 7, 1000000007, UINT64_C(1000000000000),
                            UINT64_MAX, UINT64_MAX - 1, next() };
    for (size_t k = 0; k < sizeof ts / sizeof ts[0]; k++) {
        uint64_t t = ts[k];
        if (t == 0)
            continue;
        uint64_t reduced = t < n ? t : n + (t - n) % n;
        jam_ring_copy(a, x);
        EXPECT(jam_model_jump(model, a, t) == JAM_OK, "jump failed");
        jam_ring *s = jam_ring_new(n), *tmp = jam_ring_new(n);
        jam_ring_copy(s, x);
        for (uint64_t i = 0; i < reduced; i++) {
            ref_step(model, s, tmp);
            jam_ring_copy(s, tmp);
        }
        EXPECT(jam_ring_equal(a, s), "N=%zu t=%llu (reduced %llu) differs", n,
               (unsigned long long)t, (unsigned long long)reduced);
        /* jam_model_advance takes the jump beyond a few thousand steps. */
        jam_ring_copy(b, x);
        EXPECT(jam_model_advance(model, b, t < 100000 ? t : reduced) == JAM_OK &&
                   jam_ring_equal(b, s),
               "advance N=%zu t=%llu differs", n, (unsigned long long)t);
        jam_ring_destroy(s);
        jam_ring_destroy(tmp);
    }
    jam_ring_destroy(x);
    jam_ring_destroy(a);
    jam_ring_destroy(b);
}

/* T^t x, by stepping. */
static jam_ring *stepped(const struct jam_model *model, const jam_ring *x, size_t n, uint64_t t)
{
    jam_ring *a = jam_ring_new(n), *tmp = jam_ring_new(n);
    jam_ring_copy(a, x);
    for (uint64_t i = 0; i < t; i++) {
        ref_step(model, a, tmp);
        jam_ring_copy(a, tmp);
    }
    jam_ring_destroy(tmp);
    return a;
}

/* jam_cycle_find on big rings (the jump's shortcut) against stepping: at
 * the transient mu the orbit repeats after p, not one step earlier, and no
 * proper divisor of p repeats. */
static void cycles(size_t n, const struct jam_model *model, unsigned percent)
{
    jam_ring *x = jam_ring_new(n);
    for (size_t s = 0; s < n; s++)
        jam_ring_set(x, s, next() % 100 < percent);
    uint64_t mu = 0, p = 0;
    EXPECT(jam_cycle_find(model, x, UINT64_MAX, &mu, &p) == JAM_OK, "cycle search failed");
    jam_ring *a = stepped(model, x, n, mu), *b = stepped(model, x, n, mu + p);
    EXPECT(jam_ring_equal(a, b), "N=%zu: T^(mu+p) != T^mu (mu %llu p %llu)", n,
           (unsigned long long)mu, (unsigned long long)p);
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    if (mu > 0) {
        a = stepped(model, x, n, mu - 1);
        b = stepped(model, x, n, mu - 1 + p);
        EXPECT(!jam_ring_equal(a, b), "N=%zu: the transient is below %llu", n,
               (unsigned long long)mu);
        jam_ring_destroy(a);
        jam_ring_destroy(b);
    }
    jam_ring *y = stepped(model, x, n, mu);
    for (uint64_t q = 2; q <= p; q++) {
        if (p % q)
            continue;
        bool prime = true;
        for (uint64_t r = 2; r * r <= q && prime; r++)
            prime = q % r != 0;
        if (!prime)
            continue;
        a = stepped(model, y, n, p / q);
        EXPECT(!jam_ring_equal(a, y), "N=%zu: period %llu is not the smallest (%llu)", n,
               (unsigned long long)p, (unsigned long long)(p / q));
        jam_ring_destroy(a);
    }
    jam_ring_destroy(y);
    jam_ring_destroy(x);
}

int main(void)
{
    exhaustive();
    unsigned rings = 0;
    for (size_t n = 1; n <= 300; n += 1 + n / 16, rings++)
        for (size_t mi = 0; mi < 2; mi++)
            huge_steps(n, &models[mi]);
    for (size_t n = 65535; n <= 65537; n++, rings++)
        huge_steps(n, &models[0]);
    printf("huge t: %u rings\n", rings);
    const size_t sizes[] = { 4096, 4097, 4099, 6000, 8192 };
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        for (size_t mi = 0; mi < 3; mi++)
            for (unsigned percent = 10; percent < 100; percent += 25)
                cycles(sizes[i], &models[mi], percent);
    /* A period below N: a pattern of period 12 on 4104 sites. */
    jam_ring *x = jam_ring_new(4104);
    for (size_t s = 0; s < 4104; s++)
        jam_ring_set(x, s, (0xB37u >> (s % 12)) & 1);
    uint64_t mu, p;
    EXPECT(jam_cycle_find(&models[0], x, UINT64_MAX, &mu, &p) == JAM_OK && p == 12,
           "the 12-site pattern has period %llu", (unsigned long long)p);
    jam_ring_destroy(x);
    printf("cycles on big rings: as stepping says\n");
    return failures != 0;
}
