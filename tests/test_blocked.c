/*
 * Passes of several steps (jam_model_advance_pass) against stepping one
 * step at a time: the slow model's temporal blocking (blocked.c: up to 64
 * steps a pass over cache-sized blocks) and its dual, the speedy model's
 * rotation, on every configuration of every ring up to 10 sites, random
 * rings of 1..300 sites and rings of one to four blocks and a bit (word
 * counts on either side of the block size, N a multiple of 64 and not),
 * step counts that end inside a pass and on its boundary; jam_model_advance
 * on a ring big enough for it to take passes (and, with the best variant,
 * for the step's streaming stores).  Once for each vector variant the
 * processor runs.
 */
#include <stdlib.h>

#include "expect.h"
#include "jamscope.h"
#include "jamscope_private.h"

static unsigned long tried;

/* y = T^t x by jam_model_advance, against z stepped t times. */
static void check(const struct jam_model *m, const jam_ring *x, uint64_t t)
{
    size_t n = jam_ring_sites(x);
    jam_ring *y = jam_ring_new(n), *z = jam_ring_new(n), *tmp = jam_ring_new(n);
    EXPECT(y && z && tmp, "out of memory");
    /* Passes of at most JAM_PASS_STEPS, the last one shorter. */
    for (uint64_t s = 0; s < t; s += JAM_PASS_STEPS) {
        unsigned k = t - s < JAM_PASS_STEPS ? (unsigned)(t - s) : JAM_PASS_STEPS;
        jam_model_advance_pass(m, s ? y : x, tmp, k);
        jam_ring_copy(y, tmp);
    }
    jam_ring_copy(z, x);
    for (uint64_t s = 0; s < t; s++) {
        jam_model_step(m, z, tmp);
        jam_ring_copy(z, tmp);
    }
    EXPECT(jam_ring_equal(y, z), "rule %d dual %d N=%zu t=%llu", (int)m->rule, m->dual, n,
           (unsigned long long)t);
    tried++;
    jam_ring_destroy(y);
    jam_ring_destroy(z);
    jam_ring_destroy(tmp);
}

int main(void)
{
    for (int isa = (int)jam_isa_best(); isa >= 0; isa--) {
        jam_isa_limit((enum jam_isa)isa);
        printf("%s\n", jam_isa_name(jam_isa_active()));
        static const uint64_t steps[] = { 1, 2, 63, 64, 65, 127, 128, 200 };
        static const struct jam_model models[] = {
            { JAM_RULE_SLOW, false }, { JAM_RULE_SLOW, true }, { JAM_RULE_SPEEDY, false },
        };
        for (size_t mi = 0; mi < 3; mi++) {
            const struct jam_model m = models[mi];
            for (size_t n = 1; n <= 10; n++) {
                jam_ring *x = jam_ring_new(n);
                for (unsigned long c = 0; c < (1ul << n); c++) {
                    for (size_t s = 0; s < n; s++)
                        jam_ring_set(x, s, (c >> s) & 1);
                    for (size_t k = 0; k < 6; k++)
                        check(&m, x, steps[k]);
                }
                jam_ring_destroy(x);
            }
            for (size_t n = 1; n <= 300; n += 1 + n / 16) {
                jam_ring *x = jam_ring_new(n);
                struct jam_init_spec sp;
                jam_init_parse("random:rho=0.5,seed=11", &sp, NULL, 0);
                jam_init_fill(&sp, x);
                for (size_t k = 0; k < sizeof steps / sizeof steps[0]; k++)
                    check(&m, x, steps[k]);
                jam_ring_destroy(x);
            }
            /* Around the block of 1024 words: the blocks' seams and the wrap. */
            static const size_t big[] = { 65535, 65536, 65537, 65600, 2 * 65536 + 1,
                                          3 * 65536 + 100, 4 * 65536 + 63 };
            static const char *const fills[] = { "random:rho=0.5,seed=2", "random:rho=0.3,seed=3",
                                                 "random:rho=0.7,seed=4" };
            for (size_t i = 0; i < sizeof big / sizeof big[0]; i++) {
                jam_ring *x = jam_ring_new(big[i]);
                struct jam_init_spec sp;
                jam_init_parse(fills[i % 3], &sp, NULL, 0);
                jam_init_fill(&sp, x);
                check(&m, x, 64);
                check(&m, x, 129);
                jam_ring_destroy(x);
            }
            /* jam_model_advance takes passes from 2^22 sites on; the step
             * streams its stores from 2^26 (slow.c). */
            size_t n = mi == 2 || isa < (int)jam_isa_best() ? ((size_t)1 << 22) + 13
                                                            : ((size_t)1 << 26) + 77;
            jam_ring *x = jam_ring_new(n), *y = jam_ring_new(n), *z = jam_ring_new(n);
            struct jam_init_spec sp;
            jam_init_parse("random:rho=0.48,seed=6", &sp, NULL, 0);
            jam_init_fill(&sp, x);
            jam_ring_copy(y, x);
            EXPECT(jam_model_advance(&m, y, 200) == JAM_OK, "advance");
            for (int t = 0; t < 200; t++) {
                jam_model_step(&m, x, z);
                jam_ring_copy(x, z);
            }
            EXPECT(jam_ring_equal(x, y), "rule %d dual %d: advance N=%zu", (int)m.rule, m.dual,
                   n);
            tried++;
            jam_ring_destroy(x);
            jam_ring_destroy(y);
            jam_ring_destroy(z);
        }
    }
    printf("%lu advances checked against stepping\n", tried);
    return failures != 0;
}
