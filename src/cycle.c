/*
 * Transient and period of a ring's orbit X, TX, T^2 X, ... with Brent's
 * method (orbit.c): two configurations and a scratch ring held, whatever
 * the orbit's length.
 *
 * Big rings take a shortcut through the exact jump (jump.c), which costs
 * O(N) whatever the number of steps: by Theorem 1D-th (and Corollary
 * cor-dual; the speedy map is a rotation) the transient is at most N and
 * the period divides N.  So Y = T^N X is periodic, the period is the
 * smallest divisor p of N with T^p Y = Y (found by dividing N by its prime
 * factors while that holds), and the transient is the first t with
 * T^(t+p) X = T^t X, which holds for every later t (binary search).  That
 * is O(N log N) in all, where Brent steps 2 (transient + period) + period
 * times.  Both facts are checked on the way; a ring where either failed
 * would go to Brent's method.
 */
#include "orbit.h"
#include "ring_internal.h"

struct ring_orbit {
    const struct jam_model *model;
    const jam_ring *x0;
    jam_ring *slot[2], *scratch;
};

static void ring_reset(void *ctx, int slot)
{
    struct ring_orbit *o = ctx;
    jam_ring_copy(o->slot[slot], o->x0);
}

static void ring_step(void *ctx, int slot)
{
    struct ring_orbit *o = ctx;
    jam_model_step(o->model, o->slot[slot], o->scratch);
    jam_ring *t = o->slot[slot];
    o->slot[slot] = o->scratch;
    o->scratch = t;
}

static void ring_save(void *ctx)
{
    struct ring_orbit *o = ctx;
    jam_ring_copy(o->slot[0], o->slot[1]);
}

static bool ring_equal(void *ctx)
{
    struct ring_orbit *o = ctx;
    return jam_ring_equal(o->slot[0], o->slot[1]);
}

/* Rings from this size on take the jump's shortcut (measured: below it
 * Brent's stepping is as fast). */
#define JUMP_CYCLE_SITES 4096

/* a = T^t x0 by the jump. */
static enum jam_status at(const struct jam_model *model, const jam_ring *x0, uint64_t t,
                          jam_ring *a)
{
    jam_ring_copy(a, x0);
    return jam_model_jump(model, a, t);
}

/* The shortcut; JAM_EINVAL if the theorem's facts did not hold (never seen:
 * then Brent decides). */
static enum jam_status cycle_by_jumps(const struct jam_model *model, const jam_ring *x0,
                                      jam_ring *y, jam_ring *a, jam_ring *b,
                                      uint64_t *transient, uint64_t *period)
{
    const uint64_t n = x0->sites;
    enum jam_status st;
    if ((st = at(model, x0, n, y)) != JAM_OK)
        return st;
    jam_ring_copy(a, y);
    if ((st = jam_model_jump(model, a, n)) != JAM_OK)
        return st;
    if (!jam_ring_equal(a, y))
        return JAM_EINVAL; /* the period does not divide N */
    uint64_t p = n, rest = n;
    for (uint64_t q = 2; rest > 1; q++) {
        if (q * q > rest)
            q = rest; /* what is left is prime */
        if (rest % q)
            continue;
        while (rest % q == 0)
            rest /= q;
        while (p % q == 0) {
            jam_ring_copy(a, y);
            if ((st = jam_model_jump(model, a, p / q)) != JAM_OK)
                return st;
            if (!jam_ring_equal(a, y))
                break;
            p /= q;
        }
    }
    /* T^(t+p) X = T^t X holds from the transient on: the first t in [0, N]. */
    uint64_t lo = 0, hi = n;
    while (lo < hi) {
        uint64_t mid = lo + (hi - lo) / 2;
        if ((st = at(model, x0, mid, a)) != JAM_OK ||
            (st = at(model, x0, mid + p, b)) != JAM_OK)
            return st;
        if (jam_ring_equal(a, b))
            hi = mid;
        else
            lo = mid + 1;
    }
    *transient = lo;
    *period = p;
    return JAM_OK;
}

enum jam_status jam_cycle_find(const struct jam_model *model,
                               const jam_ring *x0, uint64_t max_steps,
                               uint64_t *transient, uint64_t *period)
{
    size_t n = x0->sites;
    if (n >= JUMP_CYCLE_SITES) {
        jam_ring *y = jam_ring_new(n), *a = jam_ring_new(n), *b = jam_ring_new(n);
        enum jam_status st = y && a && b ? cycle_by_jumps(model, x0, y, a, b, transient, period)
                                         : JAM_ENOMEM;
        jam_ring_destroy(y);
        jam_ring_destroy(a);
        jam_ring_destroy(b);
        /* The same limit as Brent's steps would meet. */
        if (st == JAM_OK)
            return *transient + 2 * *period > max_steps ? JAM_ELIMIT : JAM_OK;
    }
    struct ring_orbit o = { model, x0,
                            { jam_ring_new(n), jam_ring_new(n) },
                            jam_ring_new(n) };
    enum jam_status status = JAM_ENOMEM;
    if (o.slot[0] && o.slot[1] && o.scratch) {
        struct orbit_ops ops = { &o, ring_reset, ring_step, ring_save, ring_equal };
        status = jam_orbit_find(&ops, max_steps, transient, period);
    }
    jam_ring_destroy(o.scratch);
    jam_ring_destroy(o.slot[1]);
    jam_ring_destroy(o.slot[0]);
    return status;
}
