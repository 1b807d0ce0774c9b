/*
 * The multi-row road of a simulation: K rows of N sites on a torus,
 * stepped between two roads, its next step (and the moves it makes)
 * computed once, for the observables and the frame.
 */
#include <stdlib.h>

#include "sim_internal.h"

struct road_own {
    jam_road *road, *next;
    struct jam_road_moves moves;  /* of the road's next step */
    jam_road_context *ctx;
    uint64_t seed;
    bool stepped;                 /* next and moves hold the next step */
};

static struct road_own *own(const jam_sim *sim)
{
    return sim->lattice == &jam_sim_road_lattice ? sim->own : NULL;
}

static enum jam_status road_open(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    if (cfg->tracers)
        return jam_sim_fail(err, "tracers", JAM_EINVAL, "tracers follow the 1D models");
    if (cfg->start)
        return jam_sim_fail(err, "start", JAM_EINVAL, "the road runs from t = 0");
    struct road_own *r = sim->own = calloc(1, sizeof *r);
    if (!r)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
    r->seed = cfg->nasch.seed;
    char why[256];
    enum jam_status st;
    r->road = jam_road_parse(cfg->init, cfg->n, cfg->k, &st, why, sizeof why);
    if (!r->road)
        return jam_sim_fail(err, "init", st, "%s", why);
    sim->n = jam_road_sites(r->road);
    sim->k = jam_road_rows(r->road);
    size_t words = sim->k * jam_road_stride(r->road);
    r->next = jam_road_new(sim->n, sim->k);
    sim->moving = calloc(words, sizeof(uint64_t));
    if (!r->next || !sim->moving ||
        jam_road_moves_init(&r->moves, sim->n, sim->k) != JAM_OK ||
        jam_road_context_create(sim->n, sim->k, &r->ctx) != JAM_OK)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
    return JAM_OK;
}

static void road_close(jam_sim *sim)
{
    struct road_own *r = own(sim);
    if (!r)
        return;
    jam_road_destroy(r->road);
    jam_road_destroy(r->next);
    jam_road_moves_finish(&r->moves);
    jam_road_context_destroy(r->ctx);
    free(r);
}

const jam_road *jam_sim_road(const jam_sim *sim)
{
    struct road_own *r = own(sim);
    return r ? r->road : NULL;
}

static const jam_ring *road_ring(const jam_sim *sim)
{
    (void)sim;
    return NULL;
}

static int road_site(const jam_sim *sim, size_t x, size_t y)
{
    return jam_road_get(own(sim)->road, x, y);
}

static size_t road_particles(const jam_sim *sim)
{
    return jam_road_count(own(sim)->road);
}

/* The road's next step into r->next (braking, if the road is random). */
static void road_next(jam_sim *sim, const struct jam_road_moves *moves)
{
    struct road_own *r = own(sim);
    if (sim->road_p > 0)
        jam_road_context_step_random(r->ctx, &sim->rules, sim->road_p, r->seed,
                                     jam_sim_step_of(sim), r->road, r->next, moves);
    else
        jam_road_context_step(r->ctx, &sim->rules, r->road, r->next, moves);
}

const struct jam_road_moves *jam_sim_road_moves(jam_sim *sim)
{
    struct road_own *r = own(sim);
    if (!r)
        return NULL;
    if (!r->stepped) {
        road_next(sim, &r->moves);
        r->stepped = true;
    }
    return &r->moves;
}

static const uint64_t *road_moving(jam_sim *sim)
{
    return jam_sim_road_moves(sim)->forward;
}

enum jam_status jam_sim_observe_road(jam_sim *sim, struct jam_road_observables *obs,
                                     uint64_t *row_particles, uint64_t *row_forward)
{
    struct road_own *r = own(sim);
    if (!r)
        return JAM_EINVAL;
    return jam_road_observe(&sim->rules, r->road, jam_sim_road_moves(sim), obs,
                            row_particles, row_forward);
}

static enum jam_status road_next_moves(jam_sim *sim, uint64_t *moves)
{
    struct jam_road_observables o;
    enum jam_status st = jam_sim_observe_road(sim, &o, NULL, NULL);
    *moves = o.forward;
    return st;
}

static enum jam_status road_summary(jam_sim *sim, uint64_t limit, struct jam_sim_summary *out)
{
    struct road_own *r = own(sim);
    if (sim->road_p > 0)
        return jam_sim_fail(&sim->error, "model", JAM_EINVAL,
                            "a random road has no period; its averages come from a run");
    enum jam_status st = jam_road_cycle_find(&sim->rules, r->road, limit, &out->transient,
                                             &out->period);
    if (st != JAM_OK)
        return st;
    jam_road *a = jam_road_new(sim->n, sim->k), *b = jam_road_new(sim->n, sim->k);
    struct jam_road_moves mv;
    st = jam_road_moves_init(&mv, sim->n, sim->k);
    if (st == JAM_OK && !(a && b))
        st = JAM_ENOMEM;
    if (st == JAM_OK) {
        jam_road_copy(a, r->road);
        for (uint64_t t = 0; t < out->transient; t++) {
            jam_road_context_step(r->ctx, &sim->rules, a, b, NULL);
            jam_road *tmp = a;
            a = b;
            b = tmp;
        }
        jam_road_context_step(r->ctx, &sim->rules, a, b, &mv);
        struct jam_road_observables o;
        if ((st = jam_road_observe(&sim->rules, a, &mv, &o, NULL, NULL)) == JAM_OK)
            jam_observables_velocity_exact(&(struct jam_observables){ .particles = o.particles,
                                                                       .moves = o.forward },
                                           &out->velocity_num, &out->velocity_den);
        /* Theorem 2D-th's bound, min(1, 1/rho - 1) = min(1, (NK - m)/m). */
        struct jam_model slow = { JAM_RULE_SLOW, false };
        jam_model_predicted_velocity(&slow, (uint64_t)sim->n * sim->k, o.particles,
                                     &out->predicted_num, &out->predicted_den);
    }
    jam_road_destroy(a);
    jam_road_destroy(b);
    jam_road_moves_finish(&mv);
    return st;
}

/* A road's frame: its K rows, the forward movers, and the particles
 * changing rows (left or right) in this step. */
static enum jam_status road_frame(jam_sim *sim, unsigned flags, struct jam_frame *frame)
{
    (void)flags;
    struct road_own *r = own(sim);
    const struct jam_road_moves *mv = jam_sim_road_moves(sim);
    size_t stride = jam_road_stride(r->road), words = stride * sim->k;
    for (size_t i = 0; i < words; i++)
        sim->moving[i] = mv->left[i] | mv->right[i];
    *frame = (struct jam_frame){
        .t = sim->t, .sites = sim->n, .rows = sim->k, .stride = stride,
        .occupied = jam_road_words(r->road), .moving = mv->forward,
        .changing = sim->moving, .periodic = true, .left = mv->left, .right = mv->right,
    };
    return JAM_OK;
}

static enum jam_status road_step(jam_sim *sim)
{
    /* The next step, unless a frame or an observation made it already;
     * no one asked for its moves then, so they are not reported. */
    struct road_own *r = own(sim);
    if (!r->stepped)
        road_next(sim, NULL);
    jam_road *tmp = r->road;
    r->road = r->next;
    r->next = tmp;
    r->stepped = false;
    sim->t++;
    return JAM_OK;
}

const struct sim_lattice jam_sim_road_lattice = {
    .name = "ring", .rows = true, .periodic = true,
    .open = road_open, .close = road_close, .step = road_step, .ring = road_ring,
    .site = road_site, .particles = road_particles, .moving = road_moving,
    .next_moves = road_next_moves, .frame = road_frame, .summary = road_summary,
};
