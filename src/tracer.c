/*
 * The passive tracer of section 6: the skew product (X, y) -> (TX, tau(X, y))
 * with tau+ y = min{x > y : X(x) = 1} and tau- y = max{x < y : X(x) = 1},
 * the order taken round the ring from y.  The jump comes first, from the
 * configuration of step t, then the flow steps.  A tracer never changes
 * the flow.
 *
 * The asymptotic speed on a ring is exact: the joint state (X, y) lives in
 * a finite space, so its orbit is eventually periodic; Brent's method finds
 * the joint transient mu and period lambda (a multiple of the flow's
 * period), and the speed is S(mu + lambda) - S(mu) over lambda.
 */
#include <stdlib.h>

#include "ring_internal.h"

int64_t jam_tracer_jump_ring(const jam_ring *x, size_t y, enum jam_direction dir)
{
    const size_t n = x->sites;
    if (dir == JAM_FORWARD) {
        size_t p = y + 1 < n ? jam_ring_next_set(x, y + 1) : n;
        if (p < n)
            return (int64_t)(p - y);
        p = jam_ring_next_set(x, 0); /* round the wrap; y itself at worst */
        return p < n ? (int64_t)(p + n - y) : 0;
    }
    size_t p = y > 0 ? jam_ring_prev_set(x, y - 1) : SIZE_MAX;
    if (p != SIZE_MAX)
        return -(int64_t)(y - p);
    p = jam_ring_prev_set(x, n - 1);
    return p != SIZE_MAX ? -(int64_t)(y + n - p) : 0;
}

void jam_tracer_step_ring(struct jam_tracer *tr, const jam_ring *x)
{
    const int64_t n = (int64_t)x->sites;
    int64_t jump = jam_tracer_jump_ring(x, (size_t)tr->y, tr->dir);
    tr->y = ((tr->y + jump) % n + n) % n;
    tr->s += jump;
    tr->t++;
}

/* The joint state: a configuration and a tracer, stepped together. */
struct joint {
    jam_ring *x;
    struct jam_tracer tr;
};

static void joint_step(const struct jam_model *model, struct joint *j, jam_ring *scratch)
{
    jam_tracer_step_ring(&j->tr, j->x);
    jam_model_step(model, j->x, scratch);
    jam_ring_copy(j->x, scratch);
}

static bool joint_equal(const struct joint *a, const struct joint *b)
{
    return a->tr.y == b->tr.y && jam_ring_equal(a->x, b->x);
}

static void joint_copy(struct joint *dst, const struct joint *src)
{
    jam_ring_copy(dst->x, src->x);
    dst->tr = src->tr;
}

enum jam_status jam_tracer_speed(const struct jam_model *model,
                                 const jam_ring *x0, size_t y0,
                                 enum jam_direction dir, uint64_t max_steps,
                                 int64_t *num, uint64_t *den,
                                 uint64_t *transient, uint64_t *period)
{
    const size_t n = x0->sites;
    if (jam_ring_count(x0) < 2 || y0 >= n)
        return JAM_EINVAL;
    enum jam_status status = JAM_ENOMEM;
    struct joint saved = { jam_ring_create(n), { 0 } };
    struct joint hare = { jam_ring_create(n), { 0 } };
    jam_ring *scratch = jam_ring_create(n);
    if (!saved.x || !hare.x || !scratch)
        goto out;

    status = JAM_ELIMIT;
    struct joint start = { (jam_ring *)x0, { dir, (int64_t)y0, 0, 0 } };
    uint64_t steps = 1, power = 1, lambda = 1;
    joint_copy(&saved, &start);
    joint_copy(&hare, &start);
    joint_step(model, &hare, scratch);
    while (!joint_equal(&saved, &hare)) {
        if (power == lambda) {
            joint_copy(&saved, &hare);
            power *= 2;
            lambda = 0;
        }
        if (steps++ >= max_steps)
            goto out;
        joint_step(model, &hare, scratch);
        lambda++;
    }
    /* The transient: two copies lambda apart, from the start. */
    joint_copy(&saved, &start);
    joint_copy(&hare, &start);
    for (uint64_t i = 0; i < lambda; i++)
        joint_step(model, &hare, scratch);
    uint64_t mu = 0;
    while (!joint_equal(&saved, &hare)) {
        if ((steps += 2) >= max_steps)
            goto out;
        joint_step(model, &saved, scratch);
        joint_step(model, &hare, scratch);
        mu++;
    }
    /* hare is lambda steps ahead of saved on the cycle: S between them. */
    int64_t s = hare.tr.s - saved.tr.s;
    uint64_t mag = (uint64_t)(s < 0 ? -s : s), a, b;
    jam_fraction_reduce(mag, lambda, &a, &b);
    *num = s < 0 ? -(int64_t)a : (int64_t)a;
    *den = b;
    *transient = mu;
    *period = lambda;
    status = JAM_OK;
out:
    jam_ring_destroy(scratch);
    jam_ring_destroy(hare.x);
    jam_ring_destroy(saved.x);
    return status;
}
