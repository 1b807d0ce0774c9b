/* Transient and period of a road's orbit, with Brent's method (orbit.c). */
#include "orbit.h"
#include "jamscope_private.h"

struct road_orbit {
    const struct jam_road_rules *rules;
    const jam_road *x0;
    jam_road *slot[2], *scratch;
    jam_road_context *step;
};

static void road_reset(void *ctx, int slot)
{
    struct road_orbit *o = ctx;
    jam_road_copy(o->slot[slot], o->x0);
}

static void road_step(void *ctx, int slot)
{
    struct road_orbit *o = ctx;
    jam_road_context_step(o->step, o->rules, o->slot[slot], o->scratch, NULL);
    jam_road *t = o->slot[slot];
    o->slot[slot] = o->scratch;
    o->scratch = t;
}

static void road_save(void *ctx)
{
    struct road_orbit *o = ctx;
    jam_road_copy(o->slot[0], o->slot[1]);
}

static bool road_equal(void *ctx)
{
    struct road_orbit *o = ctx;
    return jam_road_equal(o->slot[0], o->slot[1]);
}

enum jam_status jam_road_cycle_find(const struct jam_road_rules *rules,
                                    const jam_road *x0, uint64_t max_steps,
                                    uint64_t *transient, uint64_t *period)
{
    size_t n = jam_road_sites(x0), k = jam_road_rows(x0);
    struct road_orbit o = { rules, x0, { jam_road_new(n, k), jam_road_new(n, k) },
                            jam_road_new(n, k), NULL };
    enum jam_status status = jam_road_context_create(n, k, &o.step);
    if (status == JAM_OK && !(o.slot[0] && o.slot[1] && o.scratch))
        status = JAM_ENOMEM;
    if (status == JAM_OK) {
        struct orbit_ops ops = { &o, road_reset, road_step, road_save, road_equal };
        status = jam_orbit_find(&ops, max_steps, transient, period);
    }
    jam_road_context_destroy(o.step);
    jam_road_destroy(o.scratch);
    jam_road_destroy(o.slot[1]);
    jam_road_destroy(o.slot[0]);
    return status;
}
