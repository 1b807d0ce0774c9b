/*
 * Transient and period of an orbit X, TX, T^2 X, ... by Brent's method
 * (R. P. Brent, "An improved Monte Carlo factorization algorithm", 1980).
 *
 * Phase 1: a saved state is compared with the running one; the saved state
 * is replaced each time the search length reaches a power of two.  The
 * first match gives the smallest period p exactly.  Phase 2: two copies p
 * steps apart advance together; they first agree at the transient t.  Only
 * four rings are ever held, whatever the orbit's length.
 */
#include "ring_internal.h"

/* Advances *cur by one step through the scratch ring. */
static void advance(const struct jam_model *model, jam_ring **cur,
                    jam_ring **scratch)
{
    jam_model_step(model, *cur, *scratch);
    jam_ring *t = *cur;
    *cur = *scratch;
    *scratch = t;
}

enum jam_status jam_cycle_find(const struct jam_model *model,
                               const jam_ring *x0, uint64_t max_steps,
                               uint64_t *transient, uint64_t *period)
{
    enum jam_status status = JAM_ENOMEM;
    size_t n = x0->sites;
    jam_ring *saved = jam_ring_create(n);
    jam_ring *hare = jam_ring_create(n);
    jam_ring *tortoise = jam_ring_create(n);
    jam_ring *scratch = jam_ring_create(n);
    if (!saved || !hare || !tortoise || !scratch)
        goto out;

    status = JAM_ELIMIT;
    uint64_t steps = 0, power = 1, lambda = 1;
    jam_ring_copy(saved, x0);
    jam_model_step(model, x0, hare);
    steps++;
    while (!jam_ring_equal(saved, hare)) {
        if (power == lambda) {
            jam_ring_copy(saved, hare);
            power *= 2;
            lambda = 0;
        }
        if (steps++ >= max_steps)
            goto out;
        advance(model, &hare, &scratch);
        lambda++;
    }

    jam_ring_copy(tortoise, x0);
    jam_ring_copy(hare, x0);
    for (uint64_t i = 0; i < lambda; i++)
        advance(model, &hare, &scratch);
    uint64_t mu = 0;
    while (!jam_ring_equal(tortoise, hare)) {
        if (steps >= max_steps)
            goto out;
        steps += 2;
        advance(model, &tortoise, &scratch);
        advance(model, &hare, &scratch);
        mu++;
    }
    *transient = mu;
    *period = lambda;
    status = JAM_OK;
out:
    jam_ring_destroy(scratch);
    jam_ring_destroy(tortoise);
    jam_ring_destroy(hare);
    jam_ring_destroy(saved);
    return status;
}
