/*
 * Brent's cycle-finding method over any deterministic state (not a public
 * header): the caller keeps two state slots and says how to reset, step,
 * copy and compare them.  R. P. Brent, "An improved Monte Carlo
 * factorization algorithm", BIT 20 (1980).
 */
#ifndef JAM_ORBIT_H
#define JAM_ORBIT_H

#include "jamscope.h"

struct orbit_ops {
    void *ctx;
    void (*reset)(void *ctx, int slot);  /* slot := the initial state */
    void (*step)(void *ctx, int slot);   /* slot := f(slot) */
    void (*save)(void *ctx);             /* slot 0 := slot 1 */
    bool (*equal)(void *ctx);            /* slot 0 == slot 1 */
};

/* The transient mu (first t with f^(t+p)(x) = f^t(x)) and the smallest
 * period p.  On return slot 0 holds f^mu(x) and slot 1 f^(mu+p)(x).
 * JAM_ELIMIT once more than max_steps steps would be needed. */
enum jam_status jam_orbit_find(const struct orbit_ops *ops, uint64_t max_steps,
                               uint64_t *mu, uint64_t *period);

#endif
