/*
 * Brent's method (orbit.h).  Phase 1: slot 0 is a saved state, slot 1 runs
 * ahead; the saved state is replaced whenever the search length reaches a
 * power of two, and the first match gives the smallest period p exactly.
 * Phase 2: both slots restart, slot 1 p steps ahead; they first agree at
 * the transient.  At most about 2 (mu + p) + p steps, two states held.
 */
#include "orbit.h"

enum jam_status jam_orbit_find(const struct orbit_ops *ops, uint64_t max_steps,
                               uint64_t *mu_out, uint64_t *period)
{
    uint64_t steps = 1, power = 1, lambda = 1;
    ops->reset(ops->ctx, 0);
    ops->reset(ops->ctx, 1);
    ops->step(ops->ctx, 1);
    while (!ops->equal(ops->ctx)) {
        if (power == lambda) {
            ops->save(ops->ctx);
            power *= 2;
            lambda = 0;
        }
        if (steps++ >= max_steps)
            return JAM_ELIMIT;
        ops->step(ops->ctx, 1);
        lambda++;
    }
    ops->reset(ops->ctx, 0);
    ops->reset(ops->ctx, 1);
    for (uint64_t i = 0; i < lambda; i++)
        ops->step(ops->ctx, 1);
    uint64_t mu = 0;
    while (!ops->equal(ops->ctx)) {
        if ((steps += 2) >= max_steps)
            return JAM_ELIMIT;
        ops->step(ops->ctx, 0);
        ops->step(ops->ctx, 1);
        mu++;
    }
    *mu_out = mu;
    *period = lambda;
    return JAM_OK;
}
