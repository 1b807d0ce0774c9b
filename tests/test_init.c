/*
 * Init specs: every generator's configuration, the exact particle count of
 * random:m, the uniformity of its placement and of random:rho, pinned
 * hashes so a seed gives the same ring on every machine, and rejected
 * specs with the reason they give.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope.h"
#include "jamscope_private.h"

#include "expect.h"

/* Builds the ring of a spec; NULL (and a test failure) if it is refused. */
static jam_ring *build(const char *text, uint64_t n_given)
{
    struct jam_init_spec spec;
    char why[200];
    uint64_t n;
    if (jam_init_parse(text, &spec, why, sizeof why) != JAM_OK) {
        EXPECT(0, "%s refused: %s", text, why);
        return NULL;
    }
    jam_ring *r = NULL;
    if (jam_init_sites(&spec, n_given, &n, why, sizeof why) != JAM_OK) {
        EXPECT(0, "%s refused: %s", text, why);
    } else {
        r = jam_ring_new((size_t)n);
        jam_init_fill(&spec, r);
    }
    jam_init_finish(&spec);
    return r;
}

static void expect_bits(const char *text, uint64_t n, const char *bits)
{
    jam_ring *r = build(text, n);
    if (!r)
        return;
    char got[256];
    size_t len = jam_ring_sites(r);
    for (size_t i = 0; i < len && i < sizeof got - 1; i++)
        got[i] = jam_ring_get(r, i) ? '1' : '0';
    got[len < sizeof got - 1 ? len : sizeof got - 1] = '\0';
    EXPECT(strcmp(got, bits) == 0, "%s gave %s, expected %s", text, got, bits);
    jam_ring_destroy(r);
}

static void expect_refused(const char *text, uint64_t n, enum jam_status status,
                           const char *reason)
{
    struct jam_init_spec spec;
    char why[200] = "";
    uint64_t sites;
    enum jam_status st = jam_init_parse(text, &spec, why, sizeof why);
    if (st == JAM_OK) {
        st = jam_init_sites(&spec, n, &sites, why, sizeof why);
        jam_init_finish(&spec);
    }
    EXPECT(st == status && strstr(why, reason),
           "%s: status %d, reason '%s'; expected %d with '%s'", text, st, why,
           status, reason);
}

int main(void)
{
    expect_bits("0011011100010", 0, "0011011100010");
    expect_bits("0011011100010", 13, "0011011100010");
    expect_bits("pattern:011", 8, "01101101");
    expect_bits("jam:m=3", 6, "111000");
    expect_bits("jam:m=3,at=4", 6, "100011");
    expect_bits("jam:m=0", 4, "0000");
    expect_bits("random:rho=0,seed=5", 9, "000000000");
    expect_bits("random:rho=1", 9, "111111111");
    expect_bits("random:m=9,seed=3", 9, "111111111");

    /* random:m gives exactly m particles, each site equally likely. */
    unsigned hits[50] = { 0 };
    char text[64];
    for (unsigned seed = 1; seed <= 4000; seed++) {
        snprintf(text, sizeof text, "random:m=10,seed=%u", seed);
        jam_ring *r = build(text, 50);
        if (!r)
            break;
        EXPECT(jam_ring_count(r) == 10, "%s has %zu particles", text,
               jam_ring_count(r));
        for (size_t x = 0; x < 50; x++)
            hits[x] += jam_ring_get(r, x);
        jam_ring_destroy(r);
    }
    /* Each site is hit 800 times on average (sd ~25); 5 sd either way. */
    for (size_t x = 0; x < 50; x++)
        EXPECT(hits[x] > 675 && hits[x] < 925, "site %zu chosen %u times of 4000",
               x, hits[x]);

    /* random:rho: the density of a large ring is close to rho, and site
     * values depend on x and the seed alone (a prefix of a larger ring). */
    jam_ring *big = build("random:rho=0.3,seed=7", 1000000);
    jam_ring *small = build("random:rho=0.3,seed=7", 1000);
    if (big && small) {
        double rho = (double)jam_ring_count(big) / 1e6;
        EXPECT(fabs(rho - 0.3) < 0.003, "density %.5f for rho=0.3", rho);
        for (size_t x = 0; x < 1000; x++)
            EXPECT(jam_ring_get(big, x) == jam_ring_get(small, x),
                   "site %zu depends on N", x);
    }
    jam_ring_destroy(big);
    jam_ring_destroy(small);
    jam_ring *frac = build("random:rho=1/3,seed=2", 30000);
    if (frac)
        EXPECT(fabs((double)jam_ring_count(frac) / 30000 - 1.0 / 3) < 0.01,
               "rho=1/3 gave %zu of 30000", jam_ring_count(frac));
    jam_ring_destroy(frac);

    /* random:rho, word-parallel in each kernel variant, against the
     * documented per-site definition: site x occupied iff
     * (SplitMix64 output x + 1 >> 11) * 2^-53 < rho; rhos at the edges of
     * the 2^-53 grid too, sizes round the eight-word blocks. */
    static const double rhos[] = { 0.3, 1.0 / 3, 0x1p-53, 1 - 0x1p-53, 0.5, 0.999 };
    static const size_t sizes[] = { 1, 63, 64, 65, 511, 512, 513, 4097, 40000 };
    for (int isa = JAM_ISA_BASELINE; isa <= (int)jam_isa_best(); isa++) {
        jam_isa_limit((enum jam_isa)isa);
        for (size_t r = 0; r < sizeof rhos / sizeof rhos[0]; r++)
            for (size_t z = 0; z < sizeof sizes / sizeof sizes[0]; z++) {
                struct jam_init_spec spec = { .kind = JAM_INIT_RANDOM_RHO, .rho = rhos[r],
                                              .seed = 11 + r };
                jam_ring *ring = jam_ring_new(sizes[z]);
                if (!ring)
                    continue;
                jam_init_fill(&spec, ring);
                size_t wrong = 0;
                for (size_t x = 0; x < sizes[z]; x++) {
                    uint64_t v = jam_splitmix64(spec.seed, (uint64_t)x + 1);
                    wrong += jam_ring_get(ring, x) != ((double)(v >> 11) * 0x1p-53 < rhos[r]);
                }
                EXPECT(wrong == 0, "isa %d, rho %.17g, N %zu: %zu sites differ", isa, rhos[r],
                       sizes[z], wrong);
                EXPECT(jam_ring_count(ring) <= sizes[z], "bits past N set");
                jam_ring_destroy(ring);
            }
    }
    jam_isa_limit(JAM_ISA_AVX512);

    /* Pinned: the same seed gives the same ring on every machine. */
    EXPECT(jam_splitmix64(0, 1) == UINT64_C(0xe220a8397b1dcdaf),
           "SplitMix64(0) first output %016llx",
           (unsigned long long)jam_splitmix64(0, 1));
    uint64_t total = 0;
    for (unsigned seed = 1; seed <= 16; seed++) {
        snprintf(text, sizeof text, "random:rho=0.4,seed=%u", seed);
        jam_ring *a = build(text, 777);
        snprintf(text, sizeof text, "random:m=300,seed=%u", seed);
        jam_ring *b = build(text, 777);
        if (a && b)
            total += jam_ring_hash(a) ^ (jam_ring_hash(b) << 1);
        jam_ring_destroy(a);
        jam_ring_destroy(b);
    }
    const uint64_t expected = UINT64_C(0x341508e4d9eb1360);
    EXPECT(total == expected, "generator hash %016llx", (unsigned long long)total);

    expect_refused("01a1", 0, JAM_EINVAL, "invalid character 'a' at position 3");
    expect_refused("", 0, JAM_EINVAL, "no sites");
    expect_refused("pattern:", 5, JAM_EINVAL, "no sites");
    expect_refused("pattern:0120", 5, JAM_EINVAL, "invalid character '2' at position 11");
    expect_refused("random:rho=1.5,seed=1", 10, JAM_ERANGE, "outside [0, 1]");
    expect_refused("random:rho=-0.1", 10, JAM_ERANGE, "outside [0, 1]");
    expect_refused("random:rho=abc", 10, JAM_EINVAL, "not a number");
    expect_refused("random:rho=nan", 10, JAM_EINVAL, "not a number");
    expect_refused("random:m=11", 10, JAM_ERANGE, "m=11 exceeds N=10");
    expect_refused("random:m=-1", 10, JAM_EINVAL, "not a non-negative integer");
    expect_refused("random:m=3,rho=0.5", 10, JAM_EINVAL, "exactly one of");
    expect_refused("random:seed=3", 10, JAM_EINVAL, "exactly one of");
    expect_refused("random:rho=0.5,bogus=1", 10, JAM_EINVAL, "unknown parameter 'bogus'");
    expect_refused("random:rho=0.5,rho=0.2", 10, JAM_EINVAL, "given twice");
    expect_refused("random:rho=0.5,", 10, JAM_EINVAL, "trailing ','");
    expect_refused("random:rho=0.5", 0, JAM_EINVAL, "needs the ring size");
    expect_refused("random:m=99999999999999999999", 10, JAM_ERANGE, "too large");
    expect_refused("jam:at=2", 10, JAM_EINVAL, "m=M is required");
    expect_refused("jam:m=2,at=10", 10, JAM_ERANGE, "at=10 is not a site");
    expect_refused("wave:m=2", 10, JAM_EINVAL, "unknown generator 'wave'");
    expect_refused("0101", 5, JAM_EINVAL, "the literal has 4 sites but -N is 5");
    return failures ? 1 : 0;
}
