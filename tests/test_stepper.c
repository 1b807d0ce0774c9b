/*
 * The threaded stepper against the one-thread step: every model, ring
 * sizes 1..700 (word counts that do and do not divide among the threads,
 * and shares of no words at all), 1 to 5 threads, several steps each.
 */
#include "expect.h"
#include "jamscope.h"

int main(void)
{
    unsigned long tried = 0;
    for (int rule = 0; rule < 2; rule++)
        for (int dual = 0; dual < 2; dual++)
            for (size_t n = 1; n < 700; n += 7)
                for (unsigned th = 1; th <= 5; th++) {
                    struct jam_model m = { rule ? JAM_RULE_SPEEDY : JAM_RULE_SLOW, dual };
                    jam_ring *a = jam_ring_create(n), *b = jam_ring_create(n),
                             *c = jam_ring_create(n);
                    struct jam_init_spec sp;
                    jam_init_parse("random:rho=0.5,seed=4", &sp, NULL, 0);
                    jam_init_fill(&sp, a);
                    jam_stepper *s = jam_stepper_create(&m, th);
                    EXPECT(s != NULL, "no stepper");
                    for (int t = 0; t < 5; t++) {
                        jam_stepper_step(s, a, b);
                        jam_model_step(&m, a, c);
                        EXPECT(jam_ring_equal(b, c), "rule %d dual %d N=%zu threads %u t=%d",
                               rule, dual, n, th, t);
                        jam_ring_copy(a, b);
                        tried++;
                    }
                    jam_stepper_destroy(s);
                    jam_ring_destroy(a);
                    jam_ring_destroy(b);
                    jam_ring_destroy(c);
                }
    printf("%lu threaded steps equal to the one-thread step\n", tried);
    return failures != 0;
}
