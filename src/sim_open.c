/*
 * The open road: a segment of N sites fed at site 0 and drained past site
 * N - 1 (jamscope.h, struct jam_open_flow, says the rules), with the slow
 * model (V = 1, p = 0) or NaSch inside.  The cars are kept in order, the
 * way nasch.c's car kernel keeps a ring's: positions and speeds, the gap
 * a subtraction; the next step is computed once (for the frame, the
 * observables and the flow) and then taken.  With V = 1 (the slow model,
 * NaSch V = 1) the road steps on its words instead, 64 sites at a time as
 * the ring's V = 1 kernel does (nasch.c): a car moves iff the site ahead
 * is empty and it does not brake, the exit a virtual site beyond the end,
 * occupied when the exit draw says it is closed; the two kernels give the
 * same road (the tests hold both against one oracle).  The slow model
 * needs no next step computed when no one looks: it takes the ring's own
 * word kernel and then sets the two sites where a ring and an open road
 * differ, 0 and N - 1.  Zones and ramps walk the cars.
 *
 * With V = 1 this is the totally asymmetric exclusion process with
 * parallel update and open boundaries, whose current Evans, Rajewsky and
 * Speer (1999) and de Gier and Nienhuis (1999) found exactly: the tests
 * measure it against theirs.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ring_internal.h"
#include "sim_internal.h"

/* A zone with its thresholds, a ramp with its. */
struct zone {
    uint64_t first, last;
    unsigned vmax;
    uint32_t q, q0;
};
struct ramp {
    uint64_t site;
    uint32_t rate;
};

struct open_own {
    struct zone zone[JAM_OPEN_ZONES];
    size_t zones;
    struct ramp ramp[JAM_OPEN_ZONES];
    size_t ramps;
    uint64_t seed;
    unsigned vmax;
    uint32_t q, q0;              /* braking: a moving car's, a standing one's */
    uint32_t alpha, beta;        /* in units of 2^-16 */
    size_t m;                    /* cars, in order of position */
    uint64_t *pos;
    uint8_t *v;
    /* The next step (valid when peeked, for step peek_t): each car's move
     * and whether it leaves, the cars after it, and its flow. */
    bool peeked;
    uint64_t peek_t;
    uint8_t *move;
    bool leaves, enters;
    size_t m_next;
    uint64_t *pos_next;
    uint8_t *v_next;
    struct jam_open_flow flow;
    uint64_t moves, free;
    jam_ring *view;              /* the cars as sites */
    bool view_valid;
    /* V = 1: the words.  view is the road (always valid), next its next
     * step; moved the cars that moved in the last step (speed 1), movers
     * the next step's. */
    bool words;
    jam_ring *next;
    uint64_t *moved, *moved_next, *movers;
    bool listed;                 /* pos and m list the view's cars */
};

static struct open_own *own(const jam_sim *sim)
{
    return sim->lattice == &jam_sim_open_lattice ? sim->own : NULL;
}

/* jam_random_u16(seed, t, x) < below, from the step's key (computed once
 * a step); certain events draw nothing. */
static inline bool draw(uint64_t key, int64_t x, uint32_t below)
{
    if (below == 0 || below >= 65536)
        return below != 0;
    uint64_t z = jam_splitmix64(key, (uint64_t)(x >> 2) + 1);
    return (uint32_t)((z >> (16 * (unsigned)(x & 3))) & 0xFFFFu) < below;
}

/* The cars of the view in o->pos (V = 1, where the words are the road). */
static void list_cars(struct open_own *o)
{
    if (o->listed)
        return;
    const uint64_t *w = jam_ring_words(o->view);
    o->m = 0;
    for (size_t i = 0; i < jam_ring_word_count(o->view); i++)
        for (uint64_t bits = w[i]; bits; bits &= bits - 1)
            o->pos[o->m++] = 64 * i + (size_t)__builtin_ctzll(bits);
    o->listed = true;
}

/* The next step on the words (V = 1). */
static void peek_words(jam_sim *sim, uint64_t t)
{
    struct open_own *o = own(sim);
    const uint64_t n = sim->n, key = jam_splitmix64(o->seed, t + 1);
    const uint64_t *x = jam_ring_words(o->view);
    const size_t words = jam_ring_word_count(o->view), last = (size_t)(n - 1);
    const bool sts = o->q0 != o->q;
    bool exit_closed = !draw(key, (int64_t)n, o->beta);
    uint64_t *mv = o->movers, moves = 0;
    /* Who may move: the site ahead is empty (the last word's last site
     * looks at the exit). */
    for (size_t i = 0; i + 1 < words; i++)
        mv[i] = x[i] & ~((x[i] >> 1) | (x[i + 1] << 63));
    mv[words - 1] = x[words - 1] & ~((x[words - 1] >> 1) |
                                     (uint64_t)exit_closed << (last % 64));
    if (o->q || o->q0)
        for (size_t i = 0; i < words; i++) {
            if (!mv[i])
                continue;
            uint64_t b = jam_random_brake_word(key, (int64_t)(64 * i), o->q);
            if (sts)
                b = (o->moved[i] & b) |
                    (~o->moved[i] & jam_random_brake_word(key, (int64_t)(64 * i), o->q0));
            mv[i] &= ~b;
        }
    uint64_t *nw = jam_ring_words_mut(o->next), *arrived = o->moved_next;
    nw[0] = (x[0] & ~mv[0]) | (mv[0] << 1);
    arrived[0] = mv[0] << 1;
    for (size_t i = 1; i < words; i++) {
        uint64_t arrive = (mv[i] << 1) | (mv[i - 1] >> 63);
        nw[i] = (x[i] & ~mv[i]) | arrive;
        arrived[i] = arrive;
        moves += (uint64_t)__builtin_popcountll(mv[i]);
    }
    moves += (uint64_t)__builtin_popcountll(mv[0]);
    /* The car that passed the end has left. */
    nw[words - 1] &= o->view->last_mask;
    arrived[words - 1] &= o->view->last_mask;
    o->moves = moves;
    o->enters = !(x[0] & 1) && draw(key, -1, o->alpha);
    if (o->enters) {
        nw[0] |= 1;
        o->moved_next[0] |= 1; /* it starts at speed V = 1 */
    }
    size_t half = (size_t)(n / 2) - 1;
    o->leaves = (o->movers[last / 64] >> (last % 64)) & 1;
    o->free = o->moves;
    o->flow = (struct jam_open_flow){ .entered = o->enters, .left = o->leaves,
                                      .middle = (o->movers[half / 64] >> (half % 64)) & 1 };
    o->peeked = true;
    o->peek_t = t;
}

/* The zone of site x, or NULL. */
static const struct zone *zone_of(const struct open_own *o, uint64_t x)
{
    for (size_t z = 0; z < o->zones; z++)
        if (x >= o->zone[z].first && x <= o->zone[z].last)
            return &o->zone[z];
    return NULL;
}

/* The ramps' cars into the next step's (ordered) cars. */
static void ramps_enter(struct open_own *o, uint64_t key)
{
    for (size_t k = 0; k < o->ramps; k++) {
        uint64_t x = o->ramp[k].site;
        size_t at = 0;
        while (at < o->m_next && o->pos_next[at] < x)
            at++;
        if ((at < o->m_next && o->pos_next[at] == x) ||
            !draw(key, -2 - (int64_t)k, o->ramp[k].rate))
            continue;
        memmove(o->pos_next + at + 1, o->pos_next + at, (o->m_next - at) * sizeof *o->pos_next);
        memmove(o->v_next + at + 1, o->v_next + at, o->m_next - at);
        o->pos_next[at] = x;
        o->v_next[at] = 0;
        o->m_next++;
        o->flow.entered++;
        o->flow.ramped++;
    }
}

/* The next step from the configuration at step t. */
static void peek(jam_sim *sim)
{
    struct open_own *o = own(sim);
    uint64_t t = jam_sim_step_of(sim);
    if (o->peeked && o->peek_t == t)
        return;
    if (o->words) {
        peek_words(sim, t);
        return;
    }
    const uint64_t n = sim->n, half = n / 2, key = jam_splitmix64(o->seed, t + 1);
    size_t out = 0;
    o->enters = (o->m == 0 || o->pos[0] > 0) && draw(key, -1, o->alpha);
    if (o->enters) {
        o->pos_next[out] = 0;
        o->v_next[out++] = (uint8_t)o->vmax;
    }
    o->leaves = false;
    o->moves = o->free = 0;
    o->flow = (struct jam_open_flow){ .entered = o->enters };
    size_t first = 0;
    if (!o->zones && o->m > 1) {
        /* Every car but the first (the last in the array) has its leader
         * on the road: the ring's car kernel, then the middle bond's
         * crossings, found round the middle (cars keep their order and
         * move at most V). */
        const size_t k = o->m - 1;
        uint64_t movers;
        o->moves = jam_nasch_cars_open(key, o->vmax, o->q, o->q0, o->pos, o->v, k,
                                       o->pos_next + out, o->v_next + out, &movers);
        o->free = movers;
        memcpy(o->move, o->v_next + out, k);
        size_t lo = 0, hi = k;
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (o->pos[mid] < half)
                lo = mid + 1;
            else
                hi = mid;
        }
        for (size_t i = lo; i-- > 0 && o->pos_next[out + i] >= half;)
            o->flow.middle++;
        out += k;
        first = k;
    }
    for (size_t i = first; i < o->m; i++) {
        uint64_t x = o->pos[i];
        bool last = i + 1 == o->m;
        uint64_t gap = last ? UINT64_MAX : o->pos[i + 1] - x - 1;
        const struct zone *z = o->zones ? zone_of(o, x) : NULL;
        unsigned vmax = z ? z->vmax : o->vmax;
        uint64_t w = o->v[i] + 1u < vmax ? o->v[i] + 1u : vmax;
        w = w < gap ? w : gap;
        if (w > 0 && draw(key, (int64_t)x, o->v[i] ? (z ? z->q : o->q) : (z ? z->q0 : o->q0)))
            w--;
        if (last && x + w >= n) {
            if (draw(key, (int64_t)n, o->beta))
                o->leaves = true;
            else
                w = n - 1 - x;
        }
        o->move[i] = (uint8_t)w;
        o->moves += w;
        o->free += w > 0;
        o->flow.middle += x < half && x + w >= half;
        if (!(last && o->leaves)) {
            o->pos_next[out] = x + w;
            o->v_next[out++] = (uint8_t)w;
        }
    }
    o->flow.left = o->leaves;
    o->m_next = out;
    ramps_enter(o, key);
    o->peeked = true;
    o->peek_t = t;
}

static enum jam_status open_step(jam_sim *sim);

/* The configuration's zones and ramps, checked: on the road, zones apart,
 * ramps on distinct sites inside it. */
static enum jam_status zones_and_ramps(struct open_own *o, const struct jam_sim_config *cfg,
                                       uint64_t n, bool random, struct jam_sim_error *err)
{
    if (cfg->zone_count > JAM_OPEN_ZONES || cfg->ramp_count > JAM_OPEN_ZONES)
        return jam_sim_fail(err, cfg->zone_count > JAM_OPEN_ZONES ? "zones" : "ramps",
                            JAM_ERANGE, "at most %d bottlenecks and %d on-ramps",
                            JAM_OPEN_ZONES, JAM_OPEN_ZONES);
    for (size_t k = 0; k < cfg->zone_count; k++) {
        const struct jam_open_zone *z = &cfg->zones[k];
        if (z->first > z->last || z->last >= n)
            return jam_sim_fail(err, "zones", JAM_EINVAL,
                                "the zone %llu:%llu is not on the road's sites 0..%llu",
                                (unsigned long long)z->first, (unsigned long long)z->last,
                                (unsigned long long)(n - 1));
        for (size_t j = 0; j < k; j++)
            if (z->first <= cfg->zones[j].last && cfg->zones[j].first <= z->last)
                return jam_sim_fail(err, "zones", JAM_EINVAL,
                                    "the zones %llu:%llu and %llu:%llu overlap",
                                    (unsigned long long)cfg->zones[j].first,
                                    (unsigned long long)cfg->zones[j].last,
                                    (unsigned long long)z->first, (unsigned long long)z->last);
        if (z->vmax > JAM_NASCH_VMAX || (z->has_p && !(z->p >= 0 && z->p <= 1)) ||
            (!random && (z->vmax > 1 || (z->has_p && z->p > 0))))
            return jam_sim_fail(err, "zones", JAM_EINVAL,
                                random ? "a zone's vmax is 1..%d and its p in [0, 1]"
                                       : "the slow model's zones are nasch's: use --model "
                                         "nasch (V = %d at most)", JAM_NASCH_VMAX);
        uint32_t q = z->has_p ? jam_probability_q16(z->p) : o->q;
        o->zone[o->zones++] = (struct zone){ z->first, z->last, z->vmax ? z->vmax : o->vmax, q,
                                             z->has_p ? q : o->q0 };
    }
    for (size_t k = 0; k < cfg->ramp_count; k++) {
        const struct jam_open_ramp *r = &cfg->ramps[k];
        if (r->site == 0 || r->site >= n || !(r->rate > 0 && r->rate <= 1))
            return jam_sim_fail(err, "ramps", JAM_EINVAL,
                                "a ramp is at a site 1..%llu with a rate in (0, 1]",
                                (unsigned long long)(n - 1));
        for (size_t j = 0; j < k; j++)
            if (cfg->ramps[j].site == r->site)
                return jam_sim_fail(err, "ramps", JAM_EINVAL, "two ramps at site %llu",
                                    (unsigned long long)r->site);
        o->ramp[o->ramps++] = (struct ramp){ r->site, jam_probability_q16(r->rate) };
    }
    return JAM_OK;
}

static enum jam_status open_open(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    enum jam_status st = jam_sim_parse_init(sim, err);
    if (st != JAM_OK)
        return st;
    struct open_own *o = sim->own = calloc(1, sizeof *o);
    if (!o)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "out of memory");
    bool random = jam_sim_is_random(cfg);
    if (!random && (sim->model.rule != JAM_RULE_SLOW || sim->model.dual))
        return jam_sim_fail(err, "model", JAM_EINVAL,
                            "the open road runs the slow model (not its dual) or nasch");
    if (!(cfg->alpha > 0 && cfg->alpha <= 1) || !(cfg->beta > 0 && cfg->beta <= 1))
        return jam_sim_fail(err, "alpha", JAM_EINVAL,
                            "the open road needs entry and exit probabilities alpha and beta "
                            "in (0, 1]");
    if (cfg->tracers || cfg->tagged)
        return jam_sim_fail(err, "tracers", JAM_EINVAL,
                            "tracers and tagged particles follow the ring and the line");
    char why[256];
    uint64_t n;
    size_t bytes;
    if (jam_init_sites(&sim->init, cfg->n, &n, why, sizeof why) != JAM_OK)
        return jam_sim_fail(err, "init", JAM_EINVAL, "%s", why);
    if (n < 2)
        return jam_sim_fail(err, "n", JAM_EINVAL, "an open road has at least 2 sites");
    if (jam_ring_bytes(n, &bytes) != JAM_OK)
        return jam_sim_fail(err, "n", JAM_ERANGE, "N=%llu is too large", (unsigned long long)n);
    sim->n = (size_t)n;
    o->seed = cfg->nasch.seed;
    o->vmax = random ? cfg->nasch.vmax : 1;
    o->q = random ? jam_probability_q16(cfg->nasch.p) : 0;
    o->q0 = random && cfg->nasch.slow_to_start ? jam_probability_q16(cfg->nasch.p0) : o->q;
    o->alpha = jam_probability_q16(cfg->alpha);
    o->beta = jam_probability_q16(cfg->beta);
    o->view = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    /* At most N cars, and one entering. */
    o->pos = malloc((sim->n + 1) * sizeof *o->pos);
    o->pos_next = malloc((sim->n + 1) * sizeof *o->pos_next);
    o->v = calloc(sim->n + 1, 1);
    o->v_next = calloc(sim->n + 1, 1);
    o->move = calloc(sim->n + 1, 1);
    if (!o->view || !sim->moving || !o->pos || !o->pos_next || !o->v || !o->v_next || !o->move)
        return jam_sim_fail(err, "n", JAM_ENOMEM, "cannot allocate a road of %zu sites",
                            sim->n);
    jam_init_fill(&sim->init, o->view);
    for (size_t x = jam_ring_next_set(o->view, 0); x < sim->n;
         x = x + 1 < sim->n ? jam_ring_next_set(o->view, x + 1) : sim->n) {
        o->pos[o->m] = x;
        o->v[o->m++] = random && cfg->nasch.start_moving ? (uint8_t)o->vmax : 0;
    }
    o->view_valid = true;
    o->listed = true;
    if ((st = zones_and_ramps(o, cfg, sim->n, random, err)) != JAM_OK)
        return st;
    if (o->vmax == 1 && !o->zones && !o->ramps) {
        size_t words = jam_ring_word_count(o->view);
        o->words = true;
        o->next = jam_ring_new(sim->n);
        o->moved = calloc(words, sizeof *o->moved);
        o->moved_next = calloc(words, sizeof *o->moved_next);
        o->movers = calloc(words, sizeof *o->movers);
        if (!o->next || !o->moved || !o->moved_next || !o->movers)
            return jam_sim_fail(err, "n", JAM_ENOMEM, "cannot allocate a road of %zu sites",
                                sim->n);
        if (random && cfg->nasch.start_moving)
            memcpy(o->moved, jam_ring_words(o->view), words * sizeof *o->moved);
    }
    /* --start: stepped there, the steps numbered from 0. */
    sim->start = 0;
    for (uint64_t t = 0; t < cfg->start; t++)
        open_step(sim);
    sim->start = cfg->start;
    sim->t = 0;
    return JAM_OK;
}

static void open_close(jam_sim *sim)
{
    struct open_own *o = own(sim);
    if (!o)
        return;
    jam_ring_destroy(o->view);
    jam_ring_destroy(o->next);
    free(o->moved);
    free(o->moved_next);
    free(o->movers);
    free(o->pos);
    free(o->pos_next);
    free(o->v);
    free(o->v_next);
    free(o->move);
    free(o);
}

static const jam_ring *open_ring(const jam_sim *sim)
{
    /* The view is a cache of the cars: filling it changes no state. */
    struct open_own *o = own(sim);
    if (!o->view_valid) {
        jam_ring_clear(o->view);
        uint64_t *w = jam_ring_words_mut(o->view);
        for (size_t i = 0; i < o->m; i++)
            w[o->pos[i] / 64] |= (uint64_t)1 << (o->pos[i] % 64);
        o->view_valid = true;
    }
    return o->view;
}

static size_t open_particles(const jam_sim *sim)
{
    struct open_own *o = own(sim);
    return o->words ? jam_ring_count(o->view) : o->m;
}

static const uint64_t *open_moving(jam_sim *sim)
{
    struct open_own *o = own(sim);
    peek(sim);
    if (o->words)
        return o->movers;
    memset(sim->moving, 0, (sim->n + 63) / 64 * sizeof *sim->moving);
    for (size_t i = 0; i < o->m; i++)
        if (o->move[i])
            sim->moving[o->pos[i] / 64] |= (uint64_t)1 << (o->pos[i] % 64);
    return sim->moving;
}

static enum jam_status open_moves(jam_sim *sim, size_t *count)
{
    struct open_own *o = own(sim);
    if (o->words)
        list_cars(o);
    enum jam_status st = jam_sim_moves_room(sim, o->m);
    if (st != JAM_OK)
        return st;
    peek(sim);
    for (size_t i = 0; i < o->m; i++)
        sim->signed_moves[i] = o->words ? (o->movers[o->pos[i] / 64] >> (o->pos[i] % 64)) & 1
                                        : o->move[i];
    *count = o->m;
    return JAM_OK;
}

static void hole_run(struct jam_observables *obs, uint64_t holes)
{
    if (holes < 2)
        return;
    obs->hole_clusters++;
    if (holes > obs->longest_hole_cluster)
        obs->longest_hole_cluster = holes;
}

static void car_run(struct jam_observables *obs, uint64_t cars)
{
    if (cars < 2)
        return;
    obs->clusters++;
    if (cars > obs->longest_cluster)
        obs->longest_cluster = cars;
}

/* Runs of the segment, clipped to it (its ends are not neighbours). */
static enum jam_status open_observe(jam_sim *sim, struct jam_observables *obs)
{
    struct open_own *o = own(sim);
    if (o->words)
        list_cars(o);
    peek(sim);
    *obs = (struct jam_observables){ .sites = sim->n, .particles = o->m, .free = o->free,
                                     .moves = o->moves };
    uint64_t run = 0, end = 0; /* end: the site after the last car seen */
    for (size_t i = 0; i < o->m; i++) {
        uint64_t x = o->pos[i];
        if (i > 0 && x == end) {
            run++;
        } else {
            car_run(obs, run);
            run = 1;
        }
        hole_run(obs, x - end);
        end = x + 1;
    }
    car_run(obs, run);
    hole_run(obs, sim->n - end);
    return JAM_OK;
}

static enum jam_status open_next_moves(jam_sim *sim, uint64_t *moves)
{
    peek(sim);
    *moves = own(sim)->moves;
    return JAM_OK;
}

static enum jam_status open_flow(jam_sim *sim, struct jam_open_flow *out)
{
    peek(sim);
    *out = own(sim)->flow;
    return JAM_OK;
}

static enum jam_status open_speeds(jam_sim *sim, uint8_t *speed)
{
    struct open_own *o = own(sim);
    memset(speed, 0, sim->n);
    if (o->words)
        list_cars(o);
    for (size_t i = 0; i < o->m; i++)
        speed[o->pos[i]] = o->words ? (o->moved[o->pos[i] / 64] >> (o->pos[i] % 64)) & 1
                                    : o->v[i];
    return JAM_OK;
}

static enum jam_status open_set_speeds(jam_sim *sim, const uint8_t *speed)
{
    struct open_own *o = own(sim);
    if (o->words)
        list_cars(o);
    /* V = 1: a car's speed is whether it moved (the words' `moved`). */
    const unsigned top = o->words ? 1 : o->vmax;
    for (size_t i = 0; i < o->m; i++)
        if (speed[o->pos[i]] > top)
            return JAM_ERANGE;
    if (o->words)
        memset(o->moved, 0, jam_ring_word_count(o->view) * sizeof *o->moved);
    for (size_t i = 0; i < o->m; i++) {
        if (o->words)
            o->moved[o->pos[i] / 64] |= (uint64_t)(speed[o->pos[i]] > 0) << (o->pos[i] % 64);
        else
            o->v[i] = speed[o->pos[i]];
    }
    o->peeked = false;
    return JAM_OK;
}

static enum jam_status open_step(jam_sim *sim)
{
    struct open_own *o = own(sim);
    if (!o->words)
        peek(sim);
    if (o->words && !o->peeked && !sim->random) {
        /* The slow model: the ring's kernel, then its two ends, where a
         * ring wraps and the open road feeds and drains:
         *   site 0:     stays (x0 and x1) or a car enters (not x0, alpha);
         *   site N - 1: stays (x_{N-1} and the exit closed) or arrives. */
        const uint64_t n = sim->n, key = jam_splitmix64(o->seed, jam_sim_step_of(sim) + 1);
        const uint64_t *x = jam_ring_words(o->view);
        uint64_t *nw = jam_ring_words_mut(o->next);
        bool x0 = x[0] & 1, x1 = (x[1 / 64] >> 1) & 1;
        bool xl = (x[(n - 1) / 64] >> ((n - 1) % 64)) & 1;
        bool xk = (x[(n - 2) / 64] >> ((n - 2) % 64)) & 1;
        bool first = (x0 && x1) || (!x0 && draw(key, -1, o->alpha));
        bool last = (xl && !draw(key, (int64_t)n, o->beta)) || (xk && !xl);
        jam_model_step(&sim->model, o->view, o->next);
        nw[0] = (nw[0] & ~(uint64_t)1) | (uint64_t)first;
        nw[(n - 1) / 64] = (nw[(n - 1) / 64] & ~((uint64_t)1 << ((n - 1) % 64))) |
                           (uint64_t)last << ((n - 1) % 64);
    }
    if (o->words) {
        if (o->peeked || sim->random) {
            peek(sim);
        }
        jam_ring *r = o->view;
        o->view = o->next;
        o->next = r;
        uint64_t *m = o->moved;
        o->moved = o->moved_next;
        o->moved_next = m;
        o->listed = o->peeked = false;
        sim->t++;
        return JAM_OK;
    }
    uint64_t *p = o->pos;
    uint8_t *v = o->v;
    o->pos = o->pos_next;
    o->v = o->v_next;
    o->pos_next = p;
    o->v_next = v;
    o->m = o->m_next;
    o->peeked = false;
    o->view_valid = false;
    sim->t++;
    return JAM_OK;
}

static size_t open_marks(const jam_sim *sim, struct jam_sim_mark *out, size_t cap)
{
    const struct open_own *o = own(sim);
    size_t k = 0;
    for (size_t i = 0; i < o->zones; i++, k++)
        if (k < cap)
            out[k] = (struct jam_sim_mark){ JAM_MARK_ZONE, o->zone[i].first, o->zone[i].last };
    for (size_t i = 0; i < o->ramps; i++, k++)
        if (k < cap)
            out[k] = (struct jam_sim_mark){ JAM_MARK_RAMP, o->ramp[i].site, o->ramp[i].site };
    return k;
}

const struct sim_lattice jam_sim_open_lattice = {
    .name = "open", .periodic = false, .zones = true,
    .open = open_open, .close = open_close, .step = open_step, .ring = open_ring,
    .site = jam_sim_site_1d, .particles = open_particles, .moving = open_moving,
    .observe = open_observe, .next_moves = open_next_moves, .frame = jam_sim_frame_1d,
    .speeds = open_speeds, .set_speeds = open_set_speeds, .moves = open_moves,
    .marks = open_marks, .flow = open_flow,
};

bool jam_open_predicted_current(const struct jam_nasch_params *model, double alpha, double beta,
                                double *j)
{
    if (model->vmax != 1 || model->slow_to_start || !(alpha > 0 && alpha <= 1) ||
        !(beta > 0 && beta <= 1) || !(model->p >= 0 && model->p < 1))
        return false;
    double q = 1 - model->p, pc = 1 - sqrt(1 - q), a = alpha, b = beta * q;
    if (a >= pc && b >= pc)
        *j = pc / 2;
    else {
        double c = a < b ? a : b;
        *j = c * (q - c) / (q - c * c);
    }
    return true;
}

enum jam_status jam_sim_open_create(const struct jam_nasch_params *model, size_t n,
                                    double alpha, double beta, uint64_t seed, jam_sim **sim)
{
    struct jam_sim_config c;
    jam_sim_config_defaults(&c);
    c.model = jam_model_kind_name(JAM_MODEL_NASCH);
    c.lattice = "open";
    c.n = n;
    c.init = "random:m=0";
    c.nasch = *model;
    c.nasch.seed = seed;
    c.alpha = alpha;
    c.beta = beta;
    c.threads = 1;
    return jam_sim_create(&c, sim);
}
