/*
 * The line lattice of a simulation: a window of the unbounded line.  The
 * deterministic rules step the line's light-cone buffer (line.c), the
 * random model a ring buffer round the window; the window is copied out
 * of it at every step.  Tagged particles (Proposition var-pr-unb) are
 * followed by the rule itself: a slow particle moves iff the site ahead
 * is empty (the dual's iff the site behind is).  Tracers jump in the exact
 * part of the buffer.
 */
#include <stdlib.h>
#include <string.h>

#include "sim_internal.h"

struct line_own {
    uint64_t horizon;             /* steps its buffer allows */
    int64_t first;                /* the window's first site */
    jam_line *line;               /* the deterministic rules' buffer */
    int64_t nasch_origin;         /* the random model's buffer's first site */
    jam_ring *view;               /* the window, copied out of the buffer */
    uint64_t *moving_line;        /* buffer-sized */
    bool tagged;
    int64_t tag[2];
};

static struct line_own *own(const jam_sim *sim)
{
    return sim->own;
}

/* The line's buffer, its first site, and the sites of it still exact. */
static const jam_ring *line_buffer(const jam_sim *sim)
{
    return sim->nasch ? jam_nasch_ring(sim->nasch) : jam_line_buffer(own(sim)->line);
}

static int64_t line_origin(const jam_sim *sim)
{
    return sim->nasch ? own(sim)->nasch_origin : jam_line_origin(own(sim)->line);
}

static void line_exact(const jam_sim *sim, size_t *lo, size_t *hi)
{
    if (!sim->nasch) {
        jam_line_exact(own(sim)->line, lo, hi);
        return;
    }
    /* A car's step reads V sites ahead and is reached from V behind. */
    size_t cone = (size_t)jam_nasch_params(sim->nasch)->vmax * (size_t)sim->t;
    *lo = cone;
    *hi = jam_ring_sites(jam_nasch_ring(sim->nasch)) - 1 - cone;
}

static size_t window_offset(const jam_sim *sim)
{
    return (size_t)(own(sim)->first - line_origin(sim));
}

/* The exact sites a line needs beyond its window: one each side for the
 * observables and the moving mask, the tagged particles' wanderings, and
 * room for the tracers (which stop with an error if they still leave). */
static uint64_t line_reach(const struct jam_sim_config *cfg)
{
    uint64_t reach = 1;
    if (cfg->tagged) {
        uint64_t r = cfg->horizon + 2 +
                     (uint64_t)(cfg->tags[0] < cfg->window_first
                                    ? cfg->window_first - cfg->tags[0] : 0) +
                     (uint64_t)(cfg->tags[1] > cfg->window_last
                                    ? cfg->tags[1] - cfg->window_last : 0);
        if (r > reach)
            reach = r;
    }
    if (cfg->tracers) {
        uint64_t room = 4 * cfg->horizon + 1024;
        for (size_t i = 0; i < cfg->tracers; i++) {
            int64_t y = cfg->tracer_start[i];
            uint64_t out = y < cfg->window_first ? (uint64_t)(cfg->window_first - y)
                           : y > cfg->window_last ? (uint64_t)(y - cfg->window_last) : 0;
            if (out + room > reach)
                reach = out + room;
        }
    }
    return reach;
}

/* The random model's line: a ring buffer round the window reaching V
 * sites a step further each side, its first site `lo` a multiple of 64
 * (the generator's words line up with the buffer's). */
static enum jam_status random_line_span(const struct jam_sim_config *cfg, int64_t *lo,
                                        uint64_t *sites)
{
    uint64_t cone;
    int64_t a, b;
    if (__builtin_mul_overflow((uint64_t)cfg->nasch.vmax, cfg->horizon, &cone) ||
        __builtin_add_overflow(cone, line_reach(cfg), &cone) || cone > JAM_RING_MAX_SITES ||
        __builtin_sub_overflow(cfg->window_first, (int64_t)cone + 63, &a) ||
        __builtin_add_overflow(cfg->window_last, (int64_t)cone, &b))
        return JAM_ERANGE;
    a += 63;
    a -= ((a % 64) + 64) % 64;
    *lo = a;
    *sites = (uint64_t)(b - a) + 1;
    return *sites > JAM_RING_MAX_SITES ? JAM_ERANGE : JAM_OK;
}

enum jam_status jam_sim_line_sites(const struct jam_sim_config *cfg, uint64_t *sites)
{
    int64_t first;
    if (jam_sim_is_random(cfg))
        return random_line_span(cfg, &first, sites);
    struct jam_model model = { JAM_RULE_SLOW, cfg->dual };
    if (cfg->model && jam_rule_from_name(cfg->model, &model.rule) != JAM_OK)
        return JAM_EINVAL;
    struct jam_line_options lo = { cfg->window_first, cfg->window_last, cfg->horizon,
                                   line_reach(cfg) };
    return jam_line_sites(&model, &lo, sites);
}

/* The random model's line: its buffer stepped as a ring; the wrap's error
 * comes in V sites a step from each end and never reaches the window. */
static enum jam_status open_nasch_line(jam_sim *sim, const struct jam_sim_config *cfg,
                                       struct jam_sim_error *err)
{
    struct line_own *l = own(sim);
    if (cfg->start)
        return jam_sim_fail(err, "start", JAM_EINVAL, "the random model's line runs from t = 0");
    if (cfg->tagged)
        return jam_sim_fail(err, "tags", JAM_EINVAL, "tagged particles follow the slow model");
    uint64_t sites;
    int64_t lo;
    size_t bytes;
    if (random_line_span(cfg, &lo, &sites) != JAM_OK || jam_ring_bytes(sites, &bytes) != JAM_OK)
        return jam_sim_fail(err, "window", JAM_ERANGE,
                            "the window and its light cone are too large");
    l->first = cfg->window_first;
    l->horizon = cfg->horizon;
    sim->n = (size_t)(cfg->window_last - cfg->window_first) + 1;
    l->nasch_origin = lo;
    jam_ring *buf = jam_ring_new((size_t)sites);
    l->view = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    l->moving_line = buf ? calloc(jam_ring_word_count(buf), sizeof *l->moving_line) : NULL;
    enum jam_status st = JAM_ENOMEM;
    if (buf && l->view && sim->moving && l->moving_line) {
        jam_init_fill_line(&sim->init, lo, buf);
        st = jam_nasch_create(&cfg->nasch, buf, lo, &sim->nasch);
    }
    jam_ring_destroy(buf);
    if (st != JAM_OK)
        return jam_sim_fail(err, "window", st, "out of memory");
    jam_ring_copy_range(l->view, line_buffer(sim), window_offset(sim));
    return JAM_OK;
}

static enum jam_status open_tags(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    struct line_own *l = own(sim);
    l->tagged = true;
    for (int i = 0; i < 2; i++) {
        l->tag[i] = cfg->tags[i];
        if (!jam_init_site(&sim->init, cfg->tags[i]))
            return jam_sim_fail(err, "tags", JAM_EINVAL, "site %lld holds no particle at t=0",
                                (long long)cfg->tags[i]);
    }
    return JAM_OK;
}

static enum jam_status line_open(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    enum jam_status st = jam_sim_parse_init(sim, err);
    if (st != JAM_OK)
        return st;
    struct line_own *l = sim->own = calloc(1, sizeof *l);
    if (!l)
        return jam_sim_fail(err, "window", JAM_ENOMEM, "out of memory");
    if (cfg->start && (cfg->tracers || cfg->tagged))
        return jam_sim_fail(err, "start", JAM_EINVAL, "tracers and tagged particles follow the "
                            "line from t = 0");
    if (cfg->n)
        return jam_sim_fail(err, "n", JAM_EINVAL, "the line has no size; give the window");
    if (cfg->window_first > cfg->window_last)
        return jam_sim_fail(err, "window", JAM_EINVAL, "the window's first site is after its last");
    if (!jam_init_on_line(&sim->init))
        return jam_sim_fail(err, "init", JAM_EINVAL,
                            "random:m=M is not defined on the line; use random:rho=R");
    if (jam_sim_is_random(cfg))
        return open_nasch_line(sim, cfg, err);
    if (cfg->tagged && (jam_rule_describe(sim->model.rule)->radius != 1 ||
                        cfg->tags[0] >= cfg->tags[1]))
        return jam_sim_fail(err, "tags", JAM_EINVAL,
                            "two particles X1 < X2 of a model of radius 1");
    struct jam_line_options lo = { cfg->window_first, cfg->window_last, cfg->horizon,
                                   line_reach(cfg) };
    uint64_t buffer;
    size_t bytes;
    if (jam_line_sites(&sim->model, &lo, &buffer) != JAM_OK ||
        jam_ring_bytes(buffer, &bytes) != JAM_OK)
        return jam_sim_fail(err, "window", JAM_ERANGE,
                            "the window and its light cone are too large");
    l->first = cfg->window_first;
    l->horizon = cfg->horizon;
    sim->n = (size_t)(cfg->window_last - cfg->window_first) + 1;
    l->line = jam_line_new(&sim->model, &sim->init, &lo);
    l->view = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    if (!l->line || !l->view || !sim->moving)
        return jam_sim_fail(err, "window", JAM_ENOMEM, "out of memory");
    l->moving_line = calloc(jam_ring_word_count(jam_line_buffer(l->line)),
                            sizeof *l->moving_line);
    if (!l->moving_line)
        return jam_sim_fail(err, "window", JAM_ENOMEM, "out of memory");
    if (cfg->start) {
        char why[256];
        st = jam_line_start_at(l->line, &sim->init, cfg->start, why, sizeof why);
        if (st != JAM_OK)
            return jam_sim_fail(err, "start", st, "%s", why);
    }
    jam_ring_copy_range(l->view, jam_line_buffer(l->line), window_offset(sim));
    return cfg->tagged ? open_tags(sim, cfg, err) : JAM_OK;
}

static void line_close(jam_sim *sim)
{
    struct line_own *l = own(sim);
    if (!l)
        return;
    jam_line_destroy(l->line);
    jam_ring_destroy(l->view);
    free(l->moving_line);
    free(l);
}

static const jam_ring *line_ring(const jam_sim *sim)
{
    return own(sim)->view;
}

static enum jam_status line_speeds(jam_sim *sim, uint8_t *speed)
{
    size_t all = jam_ring_sites(line_buffer(sim));
    uint8_t *buf = malloc(all);
    if (!buf)
        return jam_sim_fail(&sim->error, "", JAM_ENOMEM, "out of memory");
    jam_nasch_speeds(sim->nasch, buf);
    memcpy(speed, buf + window_offset(sim), sim->n);
    free(buf);
    return JAM_OK;
}

/* The moving mask needs the window's true neighbours: take it on the
 * whole buffer and copy the window's part. */
static const uint64_t *line_moving(jam_sim *sim)
{
    struct line_own *l = own(sim);
    const jam_ring *buf = line_buffer(sim);
    if (sim->nasch)
        memcpy(l->moving_line, jam_nasch_movers(sim->nasch, jam_sim_step_of(sim)),
               jam_ring_word_count(buf) * sizeof *l->moving_line);
    else
        jam_model_moving(&sim->model, buf, l->moving_line);
    size_t first = window_offset(sim), shift = first & 63, base = first >> 6;
    size_t words = jam_ring_word_count(l->view), all = jam_ring_word_count(buf);
    for (size_t i = 0; i < words; i++) {
        uint64_t lo = l->moving_line[base + i] >> shift;
        uint64_t hi = shift && base + i + 1 < all ? l->moving_line[base + i + 1] << (64 - shift)
                                                  : 0;
        sim->moving[i] = lo | hi;
    }
    if (sim->n % 64)
        sim->moving[words - 1] &= ((uint64_t)1 << (sim->n % 64)) - 1;
    return sim->moving;
}

static enum jam_status observe_segment(jam_sim *sim, size_t first, size_t count,
                                       struct jam_observables *obs)
{
    enum jam_status st = jam_observe_segment(&sim->model, line_buffer(sim), first,
                                             count, obs);
    if (st == JAM_ELIMIT)
        jam_sim_fail(&sim->error, "model", st,
                     "no particle within %d sites ahead of the window at t=%llu; the speedy model "
                     "needs one", JAM_LINE_LOOKAHEAD, (unsigned long long)sim->t);
    else if (st != JAM_OK)
        jam_sim_fail(&sim->error, "", st, "%s", jam_strerror(st));
    return st;
}

static enum jam_status line_observe(jam_sim *sim, struct jam_observables *obs)
{
    enum jam_status st = observe_segment(sim, window_offset(sim), sim->n, obs);
    if (st != JAM_OK || !sim->nasch)
        return st;
    return jam_sim_observe_random(sim, obs);
}

enum jam_status jam_sim_tags(jam_sim *sim, int64_t tags[2], struct jam_observables *between)
{
    if (sim->lattice != &jam_sim_line_lattice || !own(sim)->tagged)
        return JAM_EINVAL;
    struct line_own *l = own(sim);
    tags[0] = l->tag[0];
    tags[1] = l->tag[1];
    if (!between)
        return JAM_OK;
    /* X between x' and x'' - 1: the paper's V(X_{x'}^{x''}). */
    int64_t origin = jam_line_origin(l->line);
    return observe_segment(sim, (size_t)(l->tag[0] - origin), (size_t)(l->tag[1] - l->tag[0]),
                           between);
}

/* A tracer's jump on the line, found in the exact part of the buffer. */
static enum jam_status line_tracer_jump(jam_sim *sim, const struct jam_tracer *tr, int64_t *jump,
                                        int64_t *shown)
{
    const jam_ring *buf = line_buffer(sim);
    int64_t origin = line_origin(sim);
    size_t lo, hi, y = (size_t)(tr->y - origin), p;
    line_exact(sim, &lo, &hi);
    if (tr->y - origin < (int64_t)lo || tr->y - origin > (int64_t)hi)
        p = SIZE_MAX;
    else if (tr->dir == JAM_FORWARD)
        p = y < hi ? jam_ring_next_set(buf, y + 1) : SIZE_MAX;
    else
        p = y > lo ? jam_ring_prev_set(buf, y - 1) : SIZE_MAX;
    if (p == SIZE_MAX || p < lo || p > hi)
        return jam_sim_fail(&sim->error, "tracers", JAM_ELIMIT,
                            "at t=%llu the tracer at site %lld finds no particle in the computed "
                            "part of the line; widen the window", (unsigned long long)sim->t,
                            (long long)tr->y);
    *jump = (int64_t)p - (int64_t)y;
    *shown = tr->y - own(sim)->first;
    return JAM_OK;
}

/* Taken from the whole buffer, where a speedy particle finds the one
 * ahead of it beyond the window. */
static enum jam_status line_moves(jam_sim *sim, size_t *count)
{
    const jam_ring *src = line_buffer(sim);
    size_t off = window_offset(sim);
    size_t first = jam_ring_count_range(src, 0, off), m = jam_ring_count(own(sim)->view);
    if (m && jam_rule_describe(sim->model.rule)->whole_gap &&
        jam_ring_next_set(src, off + sim->n) == jam_ring_sites(src))
        return jam_sim_fail(&sim->error, "model", JAM_ELIMIT,
                            "no particle within %d sites ahead of the window at t=%llu; the speedy "
                            "model needs one", JAM_LINE_LOOKAHEAD, (unsigned long long)sim->t);
    *count = m;
    return jam_sim_signed_moves(sim, src, first, m);
}

static enum jam_status line_step(jam_sim *sim)
{
    struct line_own *l = own(sim);
    if (sim->t >= l->horizon)
        return jam_sim_fail(&sim->error, "horizon", JAM_ERANGE, "the line was made for %llu steps",
                            (unsigned long long)l->horizon);
    enum jam_status st = jam_sim_tracers_step(sim, false);
    if (st != JAM_OK)
        return st;
    if (sim->nasch) {
        jam_nasch_step(sim->nasch, jam_sim_step_of(sim));
        sim->t++;
        jam_ring_copy_range(l->view, line_buffer(sim), window_offset(sim));
        return JAM_OK;
    }
    sim->t++;
    if (l->tagged) {
        const jam_ring *buf = jam_line_buffer(l->line);
        int64_t origin = jam_line_origin(l->line);
        int dir = sim->model.dual && !jam_rule_describe(sim->model.rule)->self_dual ? -1 : 1;
        for (int i = 0; i < 2; i++)
            if (!jam_ring_get(buf, (size_t)(l->tag[i] + dir - origin)))
                l->tag[i] += dir;
    }
    jam_line_step(l->line);
    jam_ring_copy_range(l->view, jam_line_buffer(l->line), window_offset(sim));
    return JAM_OK;
}

const struct sim_lattice jam_sim_line_lattice = {
    .name = "line", .periodic = false,
    .open = line_open, .close = line_close, .step = line_step, .ring = line_ring,
    .site = jam_sim_site_1d, .particles = jam_sim_particles_1d, .moving = line_moving,
    .observe = line_observe, .next_moves = jam_sim_next_moves_1d, .frame = jam_sim_frame_1d,
    .speeds = line_speeds, .tracer_jump = line_tracer_jump, .moves = line_moves,
};
