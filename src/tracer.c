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
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "orbit.h"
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

/* The joint state (configuration, tracer) in two slots, for orbit.c. */
struct joint_orbit {
    const struct jam_model *model;
    const jam_ring *x0;
    struct jam_tracer start;
    jam_ring *x[2], *scratch;
    struct jam_tracer tr[2];
};

static void joint_reset(void *ctx, int slot)
{
    struct joint_orbit *o = ctx;
    jam_ring_copy(o->x[slot], o->x0);
    o->tr[slot] = o->start;
}

static void joint_step(void *ctx, int slot)
{
    struct joint_orbit *o = ctx;
    jam_tracer_step_ring(&o->tr[slot], o->x[slot]);
    jam_model_step(o->model, o->x[slot], o->scratch);
    jam_ring *t = o->x[slot];
    o->x[slot] = o->scratch;
    o->scratch = t;
}

static void joint_save(void *ctx)
{
    struct joint_orbit *o = ctx;
    jam_ring_copy(o->x[0], o->x[1]);
    o->tr[0] = o->tr[1];
}

/* S is not part of the state: only the configuration and the position. */
static bool joint_equal(void *ctx)
{
    struct joint_orbit *o = ctx;
    return o->tr[0].y == o->tr[1].y && jam_ring_equal(o->x[0], o->x[1]);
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
    struct joint_orbit o = { model, x0, { dir, (int64_t)y0, 0, 0 },
                             { jam_ring_new(n), jam_ring_new(n) },
                             jam_ring_new(n), { { 0 }, { 0 } } };
    enum jam_status status = JAM_ENOMEM;
    uint64_t mu, lambda;
    if (o.x[0] && o.x[1] && o.scratch) {
        struct orbit_ops ops = { &o, joint_reset, joint_step, joint_save, joint_equal };
        status = jam_orbit_find(&ops, max_steps, &mu, &lambda);
    }
    if (status == JAM_OK) {
        /* Slot 1 is one period ahead of slot 0 on the cycle. */
        int64_t s = o.tr[1].s - o.tr[0].s;
        uint64_t mag = (uint64_t)(s < 0 ? -s : s), a, b;
        jam_fraction_reduce(mag, lambda, &a, &b);
        *num = s < 0 ? -(int64_t)a : (int64_t)a;
        *den = b;
        *transient = mu;
        *period = lambda;
    }
    jam_ring_destroy(o.scratch);
    jam_ring_destroy(o.x[1]);
    jam_ring_destroy(o.x[0]);
    return status;
}

enum jam_status jam_tracer_parse(const char *text, enum jam_direction *dir, int64_t *start,
                                 char *why, size_t why_len)
{
    const char *at = strchr(text, '@');
    size_t len = at ? (size_t)(at - text) : strlen(text);
    if (len == 7 && strncmp(text, "forward", 7) == 0) {
        *dir = JAM_FORWARD;
    } else if (len == 8 && strncmp(text, "backward", 8) == 0) {
        *dir = JAM_BACKWARD;
    } else {
        if (why && why_len)
            snprintf(why, why_len, "expected forward or backward[@X], got '%s'", text);
        return JAM_EINVAL;
    }
    *start = 0;
    if (!at)
        return JAM_OK;
    return jam_parse_i64(at + 1, strlen(at + 1), (size_t)(at + 1 - text), -(INT64_C(1) << 62),
                         INT64_C(1) << 62, start, why, why_len);
}
