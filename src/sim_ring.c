/*
 * The ring lattice of a simulation: N sites with a periodic boundary, of
 * the slow or speedy model (or its dual), stepped in place between two
 * rings, by a two-thread stepper for big rings when asked; --start and
 * many steps at once jump there exactly (jam_model_advance).  Or of the
 * random model, whose ring jam_nasch keeps.
 */
#include <stdlib.h>

#include "sim_internal.h"

struct ring_own {
    jam_ring *cur, *next;
    jam_stepper *stepper;
};

static struct ring_own *own(const jam_sim *sim)
{
    return sim->own;
}

static const jam_ring *ring_ring(const jam_sim *sim)
{
    return sim->nasch ? jam_nasch_ring(sim->nasch) : own(sim)->cur;
}

static enum jam_status ring_open(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    enum jam_status st = jam_sim_parse_init(sim, err);
    if (st != JAM_OK)
        return st;
    struct ring_own *r = sim->own = calloc(1, sizeof *r);
    if (!r)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
    char why[256];
    uint64_t n;
    if (cfg->tagged)
        return jam_sim_fail(err, "tags", JAM_EINVAL, "tagged particles need the line");
    if (jam_init_sites(&sim->init, cfg->n, &n, why, sizeof why) != JAM_OK)
        return jam_sim_fail(err, "init", JAM_EINVAL, "%s", why);
    size_t bytes;
    if (jam_ring_bytes(n, &bytes) != JAM_OK)
        return jam_sim_fail(err, "n", JAM_ERANGE, "N=%llu is too large", (unsigned long long)n);
    for (size_t i = 0; i < cfg->tracers; i++)
        if (cfg->tracer_start[i] < 0 || (uint64_t)cfg->tracer_start[i] >= n)
            return jam_sim_fail(err, "tracers", JAM_EINVAL,
                                "site %lld is not on the ring of N=%llu",
                                (long long)cfg->tracer_start[i], (unsigned long long)n);
    sim->n = (size_t)n;
    r->cur = jam_ring_new(sim->n);
    r->next = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    if (!r->cur || !r->next || !sim->moving)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "cannot allocate a ring of %zu sites", sim->n);
    jam_init_fill(&sim->init, r->cur);
    if (jam_sim_is_random(cfg)) {
        /* A random run has no shortcut: --start steps there. */
        if (jam_nasch_create(&cfg->nasch, r->cur, 0, &sim->nasch) != JAM_OK)
            return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
        for (uint64_t t = 0; t < cfg->start; t++)
            jam_nasch_step(sim->nasch, t);
    } else if (cfg->start && jam_model_advance(&sim->model, r->cur, cfg->start) != JAM_OK) {
        return jam_sim_fail(err, "start", JAM_ENOMEM, "out of memory");
    }
    size_t m = jam_sim_particles(sim);
    if (cfg->tracers && m < 2)
        return jam_sim_fail(err, "tracers", JAM_EINVAL,
                            "a tracer needs at least two particles on the ring (m=%zu)", m);
    return JAM_OK;
}

static void ring_close(jam_sim *sim)
{
    struct ring_own *r = own(sim);
    if (!r)
        return;
    jam_stepper_destroy(r->stepper);
    jam_ring_destroy(r->cur);
    jam_ring_destroy(r->next);
    free(r);
}

static void ring_set_threads(jam_sim *sim, unsigned threads)
{
    /* Measured (bench): two threads 1.8x one at 2^20 sites, 1.95x at 2^24;
     * below 2^20 the hand-over costs more than it saves. */
    struct ring_own *r = own(sim);
    if (threads == 1) {
        jam_stepper_destroy(r->stepper);
        r->stepper = NULL;
        return;
    }
    if (!sim->nasch && !r->stepper && sim->n >= (size_t)1 << 20)
        r->stepper = jam_stepper_new(&sim->model, threads ? threads : 2);
}

static enum jam_status ring_speeds(jam_sim *sim, uint8_t *speed)
{
    jam_nasch_speeds(sim->nasch, speed);
    return JAM_OK;
}

static enum jam_status ring_set_speeds(jam_sim *sim, const uint8_t *speed)
{
    return jam_nasch_set_speeds(sim->nasch, speed);
}

static const uint64_t *ring_moving(jam_sim *sim)
{
    if (sim->nasch)
        return jam_nasch_movers(sim->nasch, jam_sim_step_of(sim));
    jam_model_moving(&sim->model, own(sim)->cur, sim->moving);
    return sim->moving;
}

static enum jam_status ring_moves(jam_sim *sim, size_t *count)
{
    const jam_ring *src = ring_ring(sim);
    *count = jam_ring_count(src);
    return jam_sim_signed_moves(sim, src, 0, *count);
}

static enum jam_status ring_observe(jam_sim *sim, struct jam_observables *obs)
{
    if (sim->nasch && jam_nasch_observe(sim->nasch, jam_sim_step_of(sim), obs))
        return JAM_OK;
    jam_observe(&sim->model, ring_ring(sim), obs);
    if (sim->nasch) {
        /* The next step's moves, from the kernel's own step (computed
         * once, and taken by the step that follows). */
        const uint64_t t = jam_sim_step_of(sim);
        obs->free = jam_nasch_next_movers(sim->nasch, t);
        obs->moves = jam_nasch_next_moves(sim->nasch, t);
    }
    return JAM_OK;
}

static enum jam_status ring_next_moves(jam_sim *sim, uint64_t *moves)
{
    if (sim->nasch) {
        *moves = jam_nasch_next_moves(sim->nasch, jam_sim_step_of(sim));
        return JAM_OK;
    }
    return jam_sim_next_moves_1d(sim, moves);
}

/* The random model with p = 0 is deterministic: the orbit of its cars
 * and speeds, and the law min(V, N/m - 1) it reaches. */
static enum jam_status nasch_summary(jam_sim *sim, uint64_t limit, struct jam_sim_summary *out)
{
    const struct jam_nasch_params *p = jam_nasch_params(sim->nasch);
    if (!jam_nasch_deterministic(p))
        return jam_sim_fail(&sim->error, "model", JAM_EINVAL,
                            "a random model has no period; its averages come from a run");
    uint64_t moves, m = jam_nasch_cars(sim->nasch), n = sim->n;
    enum jam_status st = jam_nasch_cycle_find(sim->nasch, limit, &out->transient, &out->period,
                                              &moves);
    if (st != JAM_OK)
        return st;
    jam_observables_velocity_exact(&(struct jam_observables){ .particles = m, .moves = moves },
                                   &out->velocity_num, &out->velocity_den);
    uint64_t pn = 0, pd = 0;
    if (m > 0 && m < n) {
        pn = n - m;
        pd = m;
        if (pn > (uint64_t)p->vmax * pd) {
            pn = p->vmax;
            pd = 1;
        }
    }
    jam_observables_velocity_exact(&(struct jam_observables){ .particles = pd, .moves = pn },
                                   &out->predicted_num, &out->predicted_den);
    return JAM_OK;
}

static enum jam_status ring_summary(jam_sim *sim, uint64_t limit, struct jam_sim_summary *out)
{
    if (sim->nasch && !jam_nasch_is_rule184(jam_nasch_params(sim->nasch)))
        return nasch_summary(sim, limit, out);
    /* V = 1 and p = 0: the random model is rule 184, the slow model's. */
    const jam_ring *x0 = ring_ring(sim);
    jam_model_predicted_velocity(&sim->model, sim->n, jam_ring_count(x0),
                                 &out->predicted_num, &out->predicted_den);
    jam_ring *a = jam_ring_new(sim->n);
    if (!a)
        return JAM_ENOMEM;
    /* Big rings: the shortcut hands back T^transient X as well. */
    enum jam_status st = sim->n >= 4096 ? jam_cycle_fast(&sim->model, x0, &out->transient,
                                                         &out->period, a)
                                        : JAM_EINVAL;
    bool have_state = st == JAM_OK;
    if (st == JAM_OK && out->transient + 2 * out->period > limit)
        st = JAM_ELIMIT;
    else if (st != JAM_OK && st != JAM_ENOMEM)
        st = jam_cycle_find(&sim->model, x0, limit, &out->transient, &out->period);
    if (st != JAM_OK) {
        jam_ring_destroy(a);
        return st;
    }
    if (!have_state)
        jam_ring_copy(a, x0);
    if (have_state || (st = jam_model_advance(&sim->model, a, out->transient)) == JAM_OK) {
        struct jam_observables o;
        jam_observe(&sim->model, a, &o);
        jam_observables_velocity_exact(&o, &out->velocity_num, &out->velocity_den);
    }
    jam_ring_destroy(a);
    return st;
}

static enum jam_status ring_tracer_jump(jam_sim *sim, const struct jam_tracer *tr, int64_t *jump,
                                        int64_t *shown)
{
    *jump = jam_tracer_jump_ring(ring_ring(sim), (size_t)tr->y, tr->dir);
    *shown = tr->y;
    return JAM_OK;
}

/* The joint periodic regime of tracer and flow gives its speed exactly;
 * Theorem tr-th predicts it for the slow model. */
static enum jam_status ring_tracer_exact(jam_sim *sim, size_t i, uint64_t limit,
                                         struct jam_tracer_summary *out)
{
    /* V = 1 and p = 0: the random model is rule 184, the slow model's. */
    if (sim->nasch && !jam_nasch_is_rule184(jam_nasch_params(sim->nasch)))
        return JAM_OK;
    const struct jam_tracer *tr = &sim->tracer[i];
    const jam_ring *x = ring_ring(sim);
    out->exact = true;
    enum jam_status st = jam_tracer_speed(&sim->model, x, (size_t)tr->y, tr->dir, limit,
                                          &out->speed_num, &out->speed_den, &out->transient,
                                          &out->period);
    if (st == JAM_ENOMEM)
        return st;
    out->have = st == JAM_OK;
    if (!out->have) {
        out->speed_num = 0;
        out->speed_den = 1;
    }
    if (!jam_rule_describe(sim->model.rule)->tracer_theorem || sim->model.dual)
        return JAM_OK;
    uint64_t n = sim->n, m = jam_ring_count(x);
    if (tr->dir == JAM_FORWARD && 2 * m <= n) {
        out->predicted = true;
        out->predicted_num = 1;
    } else if (tr->dir == JAM_BACKWARD) {
        uint64_t p = n - m > m ? n - m : m, a, b;
        jam_observables_velocity_exact(&(struct jam_observables){ .particles = m, .moves = p },
                                       &a, &b);
        out->predicted = true;
        out->predicted_num = -(int64_t)a;
        out->predicted_den = b;
    }
    return JAM_OK;
}

static enum jam_status ring_step(jam_sim *sim)
{
    enum jam_status st = jam_sim_tracers_step(sim, true);
    if (st != JAM_OK)
        return st;
    if (sim->nasch) {
        jam_nasch_step(sim->nasch, jam_sim_step_of(sim));
        sim->t++;
        return JAM_OK;
    }
    struct ring_own *r = own(sim);
    sim->t++;
    if (r->stepper)
        jam_stepper_step(r->stepper, r->cur, r->next);
    else
        jam_model_step(&sim->model, r->cur, r->next);
    jam_ring *tmp = r->cur;
    r->cur = r->next;
    r->next = tmp;
    return JAM_OK;
}

/* A ring without tracers jumps: exact, and O(N) whatever the steps. */
static enum jam_status ring_advance(jam_sim *sim, uint64_t steps, bool *done)
{
    *done = !sim->nasch && !sim->tracers;
    if (!*done)
        return JAM_OK;
    enum jam_status st = jam_model_advance(&sim->model, own(sim)->cur, steps);
    if (st == JAM_OK)
        sim->t += steps;
    return st;
}

static bool ring_splits(const jam_sim *sim)
{
    return !sim->nasch && !sim->tracers && sim->n % 64 == 0 &&
           jam_rule_describe(sim->model.rule)->radius > 0;
}

static enum jam_status ring_jump_to(jam_sim *sim, uint64_t steps, const jam_ring *ring)
{
    jam_ring_copy(own(sim)->cur, ring);
    sim->t += steps;
    return JAM_OK;
}

const struct sim_lattice jam_sim_ring_lattice = {
    .name = "ring", .periodic = true,
    .open = ring_open, .close = ring_close, .step = ring_step, .ring = ring_ring,
    .site = jam_sim_site_1d, .particles = jam_sim_particles_1d, .moving = ring_moving,
    .observe = ring_observe, .next_moves = ring_next_moves, .frame = jam_sim_frame_1d,
    .summary = ring_summary, .speeds = ring_speeds, .set_speeds = ring_set_speeds,
    .tracer_jump = ring_tracer_jump,
    .moves = ring_moves, .tracer_exact = ring_tracer_exact, .advance = ring_advance,
    .set_threads = ring_set_threads,
    .splits = ring_splits, .jump_to = ring_jump_to,
};
