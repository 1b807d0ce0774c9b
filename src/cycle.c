/*
 * Transient and period of a ring's orbit X, TX, T^2 X, ... with Brent's
 * method (orbit.c): two configurations and a scratch ring held, whatever
 * the orbit's length.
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

enum jam_status jam_cycle_find(const struct jam_model *model,
                               const jam_ring *x0, uint64_t max_steps,
                               uint64_t *transient, uint64_t *period)
{
    size_t n = x0->sites;
    struct ring_orbit o = { model, x0,
                            { jam_ring_create(n), jam_ring_create(n) },
                            jam_ring_create(n) };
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
