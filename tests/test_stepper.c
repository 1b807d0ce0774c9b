/*
 * The threaded stepper against the one-thread step: every model, ring
 * sizes 1..700 (word counts that do and do not divide among the threads,
 * and shares of no words at all), 1 to 5 threads, several steps each, and
 * passes of several steps (jam_stepper_advance) on rings of many blocks.
 */
#include "expect.h"
#include "jamscope.h"
#include "jamscope_private.h"

int main(void)
{
    unsigned long tried = 0;
    for (int isa = (int)jam_isa_best(); isa >= 0; isa--) {
        jam_isa_limit((enum jam_isa)isa);
        printf("%s\n", jam_isa_name(jam_isa_active()));
        for (int rule = 0; rule < 2; rule++)
            for (int dual = 0; dual < 2; dual++)
                for (size_t n = 1; n < 700; n += 7)
                    for (unsigned th = 1; th <= 5; th++) {
                        struct jam_model m = { rule ? JAM_RULE_SPEEDY : JAM_RULE_SLOW, dual };
                        jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n),
                                 *c = jam_ring_new(n);
                        struct jam_init_spec sp;
                        jam_init_parse("random:rho=0.5,seed=4", &sp, NULL, 0);
                        jam_init_fill(&sp, a);
                        jam_stepper *s = jam_stepper_new(&m, th);
                        EXPECT(s != NULL, "no stepper");
                        for (int t = 0; t < 5; t++) {
                            jam_stepper_step(s, a, b);
                            jam_model_step(&m, a, c);
                            EXPECT(jam_ring_equal(b, c), "rule %d dual %d N=%zu threads %u t=%d",
                                   rule, dual, n, th, t);
                            jam_ring_copy(a, b);
                            tried++;
                        }
                        /* Passes of several steps, against the one-thread pass. */
                        for (unsigned k = 2; k <= JAM_PASS_STEPS; k += 31) {
                            jam_stepper_advance(s, a, b, k);
                            jam_model_advance_pass(&m, a, c, k);
                            EXPECT(jam_ring_equal(b, c), "rule %d dual %d N=%zu threads %u pass %u",
                                   rule, dual, n, th, k);
                            jam_ring_copy(a, b);
                            tried++;
                        }
                        jam_stepper_destroy(s);
                        jam_ring_destroy(a);
                        jam_ring_destroy(b);
                        jam_ring_destroy(c);
                    }
        /* Shares of several cache blocks each, and a block cut by a share. */
        for (size_t n = 3 * 65536 + 77; n < 5 * 65536; n += 65536 + 1000)
            for (unsigned th = 2; th <= 3; th++) {
                struct jam_model m = { JAM_RULE_SLOW, th == 3 };
                jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n), *c = jam_ring_new(n);
                struct jam_init_spec sp;
                jam_init_parse("random:rho=0.45,seed=8", &sp, NULL, 0);
                jam_init_fill(&sp, a);
                jam_stepper *s = jam_stepper_new(&m, th);
                jam_stepper_advance(s, a, b, JAM_PASS_STEPS);
                jam_model_advance_pass(&m, a, c, JAM_PASS_STEPS);
                EXPECT(jam_ring_equal(b, c), "N=%zu threads %u pass %d", n, th, JAM_PASS_STEPS);
                tried++;
                jam_stepper_destroy(s);
                jam_ring_destroy(a);
                jam_ring_destroy(b);
                jam_ring_destroy(c);
            }
    }
    printf("%lu threaded steps and passes equal to the one-thread ones\n", tried);
    return failures != 0;
}
