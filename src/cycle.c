/*
 * Transient and period of a ring's orbit X, TX, T^2 X, ... with Brent's
 * method (orbit.c): two configurations and a scratch ring held, whatever
 * the orbit's length.
 *
 * Big rings take the shortcut the theorems give (cycle_fast below): the
 * periodic regime is where every particle or every hole moves, where T is
 * a rotation, so the transient is a search over the exact jump (jump.c)
 * for the first such configuration and the period its rotational period:
 * O(N log N) word operations, where Brent steps 2 (transient + period) +
 * period times.  A ring where the theorem's facts failed would go to
 * Brent's method (never seen; the tests compare the two on every ring of
 * up to 16 sites and on random rings).
 */
#include <stdlib.h>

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

/* Rings from this size on take the theorems' shortcut (measured: below it
 * Brent's stepping is as fast). */
#define FAST_CYCLE_SITES 4096
/* Steps taken one at a time before the search goes over to jumps: a
 * word-parallel step costs N/64 word operations, a jump about 3N. */
#define FAST_CYCLE_STEPS 1024
/* Steps tried before the walk (transient_by_walk) is asked. */
#define FIRST_STEPS 128

/* a = T^t x0 by the jump. */
static enum jam_status at(const struct jam_model *model, const jam_ring *x0, uint64_t t,
                          jam_ring *a)
{
    jam_ring_copy(a, x0);
    return jam_model_jump(model, a, t);
}

/* Sites pos..pos+len-1 (len <= 64, pos + len <= N) as the low bits. */
static uint64_t bits_at(const jam_ring *r, size_t pos, size_t len)
{
    size_t i = pos >> 6, s = pos & 63;
    uint64_t v = r->w[i] >> s;
    if (s && s + len > 64)
        v |= r->w[i + 1] << (64 - s);
    return len == 64 ? v : v & ((UINT64_C(1) << len) - 1);
}

/* The same from any site, round the ring's end. */
static uint64_t bits_round(const jam_ring *r, size_t pos, size_t len)
{
    size_t to_end = r->sites - pos;
    if (to_end >= len)
        return bits_at(r, pos, len);
    return bits_at(r, pos, to_end) | bits_at(r, 0, len - to_end) << to_end;
}

/* Whether y(x) = y(x + d mod N) for every x. */
static bool rotation_fixes(const jam_ring *y, size_t d)
{
    const size_t n = y->sites;
    for (size_t x = 0; x < n; x += 64) {
        size_t len = n - x < 64 ? n - x : 64;
        if (bits_at(y, x, len) != bits_round(y, (x + d) % n, len))
            return false;
    }
    return true;
}

/* No two adjacent particles (holes = false) or holes (true), round the ring. */
static bool free_flowing(const jam_ring *y, bool holes)
{
    const size_t n = y->sites;
    for (size_t x = 0; x < n; x += 64) {
        size_t len = n - x < 64 ? n - x : 64;
        uint64_t mask = len == 64 ? ~UINT64_C(0) : (UINT64_C(1) << len) - 1;
        uint64_t a = bits_at(y, x, len), b = bits_round(y, (x + 1) % n, len);
        if ((holes ? ~a & ~b : a & b) & mask)
            return false;
    }
    return true;
}

/* The smallest d > 0 dividing N with y rotated by d equal to y. */
static uint64_t rotational_period(const jam_ring *y)
{
    const uint64_t n = y->sites;
    uint64_t p = n, rest = n;
    for (uint64_t q = 2; rest > 1; q++) {
        if (q * q > rest)
            q = rest; /* what is left is prime */
        if (rest % q)
            continue;
        while (rest % q == 0)
            rest /= q;
        while (p % q == 0 && rotation_fixes(y, (size_t)(p / q)))
            p /= q;
    }
    return p;
}

/*
 * The slow model's transient straight from the configuration, for 2m <= N
 * (others are first mirrored and complemented, which the rule commutes
 * with).  With g(i) = 2 S_0(i) - i the walk of the exact solution (jump.c),
 * T^t X has two adjacent particles iff some up-step of g at u reaches a
 * level not seen within the t + 1 same-parity sites before it, so the
 * transient is max over u of (u - last visit of g(u) before u) / 2, less 1:
 * the longest excursion of the walk below a level it returns to.  One pass
 * over three laps of the ring (the answer is at most N), u taken in the
 * last: each up-step returns to the level of the latest down-step not yet
 * returned from, a stack of positions whose levels are consecutive.  The
 * stack keeps its newest `cap` entries; false if an older one was needed
 * (a long transient: the caller searches with jumps instead).
 */
/* Sites pos..pos+len-1 read backwards: bit b is site pos + len - 1 - b. */
static uint64_t bits_reversed(const jam_ring *r, size_t pos, size_t len)
{
    uint64_t v = bits_at(r, pos, len), out = 0;
    for (size_t b = 0; b < len; b++)
        out |= ((v >> (len - 1 - b)) & 1) << b;
    return out;
}

static bool transient_by_walk(const jam_ring *x, bool mirror, bool complement,
                              uint64_t *transient)
{
    const uint64_t n = x->sites;
    const size_t cap = (size_t)1 << 20;
    uint64_t *stack = malloc(cap * sizeof *stack);
    if (!stack)
        return false;
    size_t top = 0, count = 0; /* a ring buffer: entries top-count..top-1 */
    bool ok = true;
    uint64_t longest = 2; /* in sites: every up-step returns after 2 at least */
    uint64_t u = 0;
    for (int lap = 0; lap < 3 && ok; lap++) {
        for (size_t i = 0; i < x->words && ok; i++) {
            /* 64 sites of the walk's steps, site order (mirrored: from N-1 down). */
            size_t len = i + 1 < x->words ? 64 : (size_t)(n - 64 * i);
            uint64_t word = mirror ? bits_reversed(x, n - 64 * i - len, len) : x->w[i];
            if (complement)
                word = ~word;
            for (size_t b = 0; b < len; b++) {
                u++;
                if (!((word >> b) & 1)) {
                    stack[top] = u - 1;
                    top = (top + 1) & (cap - 1);
                    if (count < cap)
                        count++;
                    continue;
                }
                if (count == 0) {
                    /* A level not left within the stack's reach (or
                     * never): its excursion is unknown, and needed in
                     * the last lap. */
                    if (u > 2 * n)
                        ok = false;
                    continue;
                }
                top = (top - 1) & (cap - 1);
                count--;
                if (u > 2 * n && u - stack[top] > longest)
                    longest = u - stack[top];
            }
        }
    }
    free(stack);
    *transient = longest / 2 - 1;
    return ok;
}

/* Steps *a (through *b) until it is free-flowing or *t reaches `limit`. */
static void step_until_free(const struct jam_model *model, jam_ring **a, jam_ring **b,
                            uint64_t *t, uint64_t limit, bool holes)
{
    for (; *t < limit && !free_flowing(*a, holes); ++*t) {
        jam_model_step(model, *a, *b);
        jam_ring *swap = *a;
        *a = *b;
        *b = swap;
    }
}

/* The periodic regime found: from step t, at y = T^t X. */
static enum jam_status found(uint64_t t, const jam_ring *y, uint64_t *transient,
                             uint64_t *period, jam_ring *state)
{
    *transient = t;
    *period = rotational_period(y);
    if (state)
        jam_ring_copy(state, y);
    return JAM_OK;
}

/*
 * The theorems' shortcut.  Slow model: by Theorem 1D-th the periodic
 * regime has velocity min(1, N/m - 1), so a periodic configuration is one
 * where every particle moves (2m <= N: no two adjacent particles) or every
 * hole does (2m >= N: no two adjacent holes), and conversely such a
 * configuration is only rotated by T, one site a step.  The transient is
 * the first t where T^t X is so, which stays so: found by stepping, then
 * by doubling and bisecting with the exact jump; the period is the
 * rotational period of T^transient X.  The dual is the same on
 * complements.  A rotation (the speedy map): transient 0.  The rule's
 * entry says which it is (its regime); a rule with neither is searched.  O(N log N)
 * word operations in all; `a` and `b` are scratch rings.
 */
static enum jam_status cycle_fast(const struct jam_model *model, const jam_ring *x0,
                                  jam_ring *a, jam_ring *b, uint64_t *transient,
                                  uint64_t *period, jam_ring *state)
{
    const uint64_t n = x0->sites, m = jam_ring_count(x0);
    const enum jam_rule_regime regime = jam_rule_describe(model->rule)->regime;
    if (regime == JAM_REGIME_ROTATION)
        return found(0, x0, transient, period, state);
    if (regime != JAM_REGIME_FREE_FLOW)
        return JAM_EINVAL;
    /* Which pairs the periodic regime has none of (the dual: the
     * complement's, so particles and holes trade places; at 2m = N the
     * two tests agree).  The walk reads the configuration whose pairs
     * those are as particles: complemented then, and mirrored where the
     * particles (of the dual's complement) are the fewer. */
    const bool holes = model->dual ? 2 * m >= n : 2 * m > n;
    const bool mirror = model->dual ? 2 * m < n : 2 * m > n;
    enum jam_status st;
    /* A short transient by stepping; a long one from the walk, checked:
     * T^(t-1) X not yet periodic, T^t X so; else the search by jumps. */
    jam_ring_copy(a, x0);
    uint64_t t = 0, guess;
    step_until_free(model, &a, &b, &t, FIRST_STEPS, holes);
    if (!free_flowing(a, holes) && transient_by_walk(x0, mirror, holes, &guess) &&
        guess > t && guess <= n) {
        if ((st = at(model, x0, guess - 1, a)) != JAM_OK)
            return st;
        bool before = !free_flowing(a, holes);
        jam_model_step(model, a, b);
        if (before && free_flowing(b, holes))
            return found(guess, b, transient, period, state);
        jam_ring_copy(a, x0);
        if ((st = jam_model_jump(model, a, t)) != JAM_OK)
            return st;
    }
    step_until_free(model, &a, &b, &t, FAST_CYCLE_STEPS, holes);
    if (!free_flowing(a, holes)) {
        /* Doubling, then bisecting (lo not free, hi free). */
        uint64_t lo = t, hi = t;
        for (;;) {
            hi = hi * 2 > n ? n : hi * 2;
            if ((st = at(model, x0, hi, a)) != JAM_OK)
                return st;
            if (free_flowing(a, holes))
                break;
            if (hi == n)
                return JAM_EINVAL; /* the theorem's bound failed: never seen */
            lo = hi;
        }
        while (hi - lo > 1) {
            uint64_t mid = lo + (hi - lo) / 2;
            if ((st = at(model, x0, mid, b)) != JAM_OK)
                return st;
            if (free_flowing(b, holes))
                hi = mid;
            else
                lo = mid;
        }
        t = hi;
        if ((st = at(model, x0, t, a)) != JAM_OK)
            return st;
    }
    return found(t, a, transient, period, state);
}

enum jam_status jam_cycle_fast(const struct jam_model *model, const jam_ring *x0,
                               uint64_t *transient, uint64_t *period, jam_ring *state)
{
    size_t n = x0->sites;
    jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
    enum jam_status st = a && b ? cycle_fast(model, x0, a, b, transient, period, state)
                                : JAM_ENOMEM;
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    return st;
}

enum jam_status jam_cycle_find(const struct jam_model *model,
                               const jam_ring *x0, uint64_t max_steps,
                               uint64_t *transient, uint64_t *period)
{
    size_t n = x0->sites;
    if (n >= FAST_CYCLE_SITES) {
        enum jam_status st = jam_cycle_fast(model, x0, transient, period, NULL);
        /* The same limit as Brent's steps would meet. */
        if (st == JAM_OK)
            return *transient + 2 * *period > max_steps ? JAM_ELIMIT : JAM_OK;
        if (st == JAM_ENOMEM)
            return st;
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
