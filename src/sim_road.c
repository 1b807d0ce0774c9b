/*
 * The multi-row road of a simulation: K rows of N sites on a torus,
 * stepped between two roads, its next step (and the moves it makes)
 * computed once, for the observables and the frame.
 *
 * On an open segment (lattice "open") each row is fed at site 0 and
 * drained past site N - 1, by the paper's own rule: the road is stepped
 * as K rows of N + 2 sites on the torus, column N the exit and N + 1
 * (just before site 0) the entrance, both set before each step and
 * cleared after.  The entrance holds a car when row y's entry draw
 * succeeds (probability alpha_y); it moves into site 0 if that is empty,
 * and since a lane change into (0, y) needs (-1, y) empty, no car changes
 * into a site a car enters.  The exit holds a car (it is shut) unless row
 * y's exit draw succeeds (beta_y); a car at N - 1 moving into it leaves,
 * and one it blocks may change rows as any blocked car does.  The draws
 * are jam_random_u16(seed, t, x): x = -1 - y the entry, N + y the exit (K
 * = 1: the 1D open road's).  The visible road is the first N columns.
 */
#include <stdlib.h>
#include <string.h>

#include "sim_internal.h"

struct road_own {
    jam_road *road, *next;
    struct jam_road_moves moves;  /* of the road's next step */
    jam_road_context *ctx;
    uint64_t seed;
    bool stepped;                 /* next and moves hold the next step */
    /* The open segment: its N + 2 columns, per-row rates (2^-16), and the
     * next step's flow. */
    bool open;
    jam_road *wide, *wide_next;
    struct jam_road_moves wide_moves;
    jam_road_context *wide_ctx;
    uint32_t *alpha, *beta;
    struct jam_open_flow flow;
};

static struct road_own *own(const jam_sim *sim)
{
    return sim->lattice == &jam_sim_road_lattice || sim->lattice == &jam_sim_open_road_lattice
               ? sim->own
               : NULL;
}

/* The first n columns of every row of src (wider) into dst's rows. */
static void copy_columns(uint64_t *dst, size_t dst_stride, const uint64_t *src,
                         size_t src_stride, size_t n, size_t k)
{
    const uint64_t last = n % 64 ? (UINT64_C(1) << (n % 64)) - 1 : ~UINT64_C(0);
    for (size_t y = 0; y < k; y++) {
        memcpy(dst + y * dst_stride, src + y * src_stride, dst_stride * sizeof *dst);
        dst[y * dst_stride + dst_stride - 1] &= last;
    }
}

static bool bit(const uint64_t *w, size_t stride, size_t x, size_t y)
{
    return (w[y * stride + x / 64] >> (x % 64)) & 1;
}

/* The rates of the open segment, each row's or one for all. */
static enum jam_status open_rates(struct road_own *r, const struct jam_sim_config *cfg,
                                  size_t k, struct jam_sim_error *err)
{
    if ((cfg->row_alpha && cfg->row_alpha_count != k) ||
        (cfg->row_beta && cfg->row_beta_count != k))
        return jam_sim_fail(err, cfg->row_alpha && cfg->row_alpha_count != k ? "alpha" : "beta",
                            JAM_EINVAL, "one rate for every row, or %zu of them (one a row), "
                            "not %zu", k, cfg->row_alpha && cfg->row_alpha_count != k
                                              ? cfg->row_alpha_count : cfg->row_beta_count);
    r->alpha = malloc(k * sizeof *r->alpha);
    r->beta = malloc(k * sizeof *r->beta);
    if (!r->alpha || !r->beta)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
    for (size_t y = 0; y < k; y++) {
        double a = cfg->row_alpha ? cfg->row_alpha[y] : cfg->alpha,
               b = cfg->row_beta ? cfg->row_beta[y] : cfg->beta;
        if (!(a > 0 && a <= 1) || !(b > 0 && b <= 1))
            return jam_sim_fail(err, a > 0 && a <= 1 ? "beta" : "alpha", JAM_EINVAL,
                                "row %zu: the open road needs entry and exit probabilities in "
                                "(0, 1]", y);
        r->alpha[y] = jam_probability_q16(a);
        r->beta[y] = jam_probability_q16(b);
    }
    return JAM_OK;
}

/* The open segment's state besides the visible road. */
static enum jam_status open_segment(jam_sim *sim, struct road_own *r,
                                    const struct jam_sim_config *cfg, struct jam_sim_error *err)
{
    if (sim->road_p > 0)
        return jam_sim_fail(err, "road_p", JAM_EINVAL, "road2d on the open road does not brake "
                            "(its randomness is the entry and the exit)");
    if (sim->rules.dual)
        return jam_sim_fail(err, "dual", JAM_EINVAL, "the open road has no dual");
    if (sim->n < 2)
        return jam_sim_fail(err, "n", JAM_EINVAL, "the open road needs at least 2 sites");
    enum jam_status st = open_rates(r, cfg, sim->k, err);
    if (st != JAM_OK)
        return st;
    r->open = true;
    r->wide = jam_road_new(sim->n + 2, sim->k);
    r->wide_next = jam_road_new(sim->n + 2, sim->k);
    if (!r->wide || !r->wide_next ||
        jam_road_moves_init(&r->wide_moves, sim->n + 2, sim->k) != JAM_OK ||
        jam_road_context_create(sim->n + 2, sim->k, &r->wide_ctx) != JAM_OK)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
    for (size_t y = 0; y < sim->k; y++)
        for (size_t x = 0; x < sim->n; x++)
            if (jam_road_get(r->road, x, y))
                jam_road_set(r->wide, x, y, true);
    return JAM_OK;
}

/* The open segment's next step: the ends set for step t, the step on the
 * torus, its flow counted, the ends cleared, and the visible columns of
 * the result and of its moves copied out. */
static void open_next(jam_sim *sim, struct road_own *r, struct jam_road_moves *moves)
{
    const size_t n = sim->n, k = sim->k;
    const uint64_t t = jam_sim_step_of(sim);
    for (size_t y = 0; y < k; y++) {
        bool enters = jam_random_u16(r->seed, t, -1 - (int64_t)y) < r->alpha[y];
        bool shut = !(jam_random_u16(r->seed, t, (int64_t)(n + y)) < r->beta[y]);
        jam_road_set(r->wide, n, y, shut);
        jam_road_set(r->wide, n + 1, y, enters);
    }
    jam_road_context_step(r->wide_ctx, &sim->rules, r->wide, r->wide_next, &r->wide_moves);
    const size_t ws = jam_road_stride(r->wide), vs = jam_road_stride(r->road);
    struct jam_open_flow f = { 0 };
    for (size_t y = 0; y < k; y++) {
        f.entered += bit(r->wide_moves.forward, ws, n + 1, y);
        f.left += bit(r->wide_moves.forward, ws, n - 1, y);
        f.middle += bit(r->wide_moves.forward, ws, n / 2 - 1, y);
        jam_road_set(r->wide, n, y, false);
        jam_road_set(r->wide, n + 1, y, false);
        jam_road_set(r->wide_next, n, y, false);
        jam_road_set(r->wide_next, n + 1, y, false);
    }
    r->flow = f;
    copy_columns(jam_road_words_mut(r->next), vs, jam_road_words(r->wide_next), ws, n, k);
    if (moves) {
        copy_columns(moves->forward, vs, r->wide_moves.forward, ws, n, k);
        copy_columns(moves->left, vs, r->wide_moves.left, ws, n, k);
        copy_columns(moves->right, vs, r->wide_moves.right, ws, n, k);
    }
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
    return sim->lattice == &jam_sim_open_road_lattice ? open_segment(sim, r, cfg, err) : JAM_OK;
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
    jam_road_destroy(r->wide);
    jam_road_destroy(r->wide_next);
    if (r->wide_moves.forward)
        jam_road_moves_finish(&r->wide_moves);
    jam_road_context_destroy(r->wide_ctx);
    free(r->alpha);
    free(r->beta);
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
static void road_next(jam_sim *sim, struct jam_road_moves *moves)
{
    struct road_own *r = own(sim);
    if (r->open)
        open_next(sim, r, moves);
    else if (sim->road_p > 0)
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
    if (sim->road_p > 0 || r->open)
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
        .changing = sim->moving, .periodic = !r->open, .left = mv->left, .right = mv->right,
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
    if (r->open) {
        tmp = r->wide;
        r->wide = r->wide_next;
        r->wide_next = tmp;
    }
    r->stepped = false;
    sim->t++;
    return JAM_OK;
}

/* The open segment's flow in the next step. */
static enum jam_status road_flow(jam_sim *sim, struct jam_open_flow *out)
{
    jam_sim_road_moves(sim);
    *out = own(sim)->flow;
    return JAM_OK;
}

const struct sim_lattice jam_sim_open_road_lattice = {
    .name = "open", .rows = true, .periodic = false,
    .open = road_open, .close = road_close, .step = road_step, .ring = road_ring,
    .site = road_site, .particles = road_particles, .moving = road_moving,
    .next_moves = road_next_moves, .frame = road_frame, .summary = road_summary,
    .flow = road_flow,
};

const struct sim_lattice jam_sim_road_lattice = {
    .name = "ring", .rows = true, .periodic = true,
    .open = road_open, .close = road_close, .step = road_step, .ring = road_ring,
    .site = road_site, .particles = road_particles, .moving = road_moving,
    .next_moves = road_next_moves, .frame = road_frame, .summary = road_summary,
};
