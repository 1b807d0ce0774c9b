/*
 * jam_sim: one simulation, whatever its lattice, as the core's object.
 *
 *  - a ring of the slow or speedy model (or its dual): stepped in place
 *    between two rings, by a two-thread stepper for big rings when asked;
 *    --start jumps there exactly (jam_model_advance);
 *  - a window of the unbounded line: the line's light-cone buffer
 *    (line.c), the window copied out of it at every step; tagged particles
 *    (Proposition var-pr-unb) followed by the rule itself: a slow particle
 *    moves iff the site ahead is empty (the dual's iff the site behind is);
 *  - the multi-row road: stepped between two roads, its next step (and the
 *    moves it makes) computed once, for the observables and the frame.
 * Tracers jump before the flow steps (section 6), on the ring or in the
 * exact part of the line's buffer.  A frame is a borrowed view of the
 * current step, valid until the next step.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope.h"
#include "jamscope_private.h"

enum lattice { LATTICE_RING, LATTICE_LINE, LATTICE_ROAD };

struct jam_sim {
    enum lattice lattice;
    struct jam_model model;
    struct jam_road_rules rules;
    char *init_text;              /* ours: the spec points into it */
    struct jam_init_spec init;
    bool parsed;
    size_t n, k;                  /* sites shown, rows */
    uint64_t start, t;            /* the first step, steps taken since */
    uint64_t horizon;             /* line: steps its buffer allows */
    int64_t first;                /* line: the window's first site */
    jam_ring *cur, *next;         /* ring */
    jam_stepper *stepper;
    jam_road *road, *road_next;   /* road */
    struct jam_road_moves moves;  /* of the road's next step */
    jam_road_context *road_ctx;
    double road_p;                /* road: braking probability; 0: deterministic */
    uint64_t road_seed;
    bool road_stepped;
    jam_line *line;               /* line */
    jam_nasch *nasch;             /* the random model: its ring, or the line's buffer */
    int64_t nasch_origin;         /* line: the buffer's first site */
    jam_ring *view;               /* the window, copied out of the buffer */
    uint64_t *moving;             /* view-sized; the road's changing mask */
    uint64_t *moving_line;        /* buffer-sized */
    bool tagged;
    int64_t tag[2];
    size_t tracers;
    struct jam_tracer tracer[JAM_SIM_TRACERS];
    struct jam_frame_tracer frame_tracer[JAM_SIM_TRACERS];
    struct jam_frame_tracer last_tracer[JAM_SIM_TRACERS];
    bool jumps_known;
    uint64_t *disp;               /* the particles' displacements, of the ring or buffer */
    int64_t *signed_moves;        /* the shown particles' signed moves */
    size_t disp_cap;
    struct jam_sim_error error;
};

void jam_sim_config_defaults(struct jam_sim_config *cfg)
{
    *cfg = (struct jam_sim_config){ .model = jam_model_kind_name(JAM_MODEL_SLOW),
                                    .lattice = "ring", .k = 1 };
    jam_nasch_params_defaults(&cfg->nasch);
    cfg->rows = JAM_ROWS_CLOSED;
    cfg->lane_change = JAM_LANE_LEFT_FIRST;
}

static enum jam_status fail(struct jam_sim_error *err, const char *field, enum jam_status st,
                            const char *fmt, ...) __attribute__((format(printf, 4, 5)));

static enum jam_status fail(struct jam_sim_error *err, const char *field, enum jam_status st,
                            const char *fmt, ...)
{
    if (err) {
        err->field = field;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->why, sizeof err->why, fmt, ap);
        va_end(ap);
    }
    return st;
}

/* The line's buffer, its first site, and the sites of it still exact. */
static const jam_ring *line_buffer(const jam_sim *sim)
{
    return sim->nasch ? jam_nasch_ring(sim->nasch) : jam_line_buffer(sim->line);
}

static int64_t line_origin(const jam_sim *sim)
{
    return sim->nasch ? sim->nasch_origin : jam_line_origin(sim->line);
}

static void line_exact(const jam_sim *sim, size_t *lo, size_t *hi)
{
    if (!sim->nasch) {
        jam_line_exact(sim->line, lo, hi);
        return;
    }
    /* A car's step reads V sites ahead and is reached from V behind. */
    size_t cone = (size_t)jam_nasch_params(sim->nasch)->vmax * (size_t)sim->t;
    *lo = cone;
    *hi = jam_ring_sites(jam_nasch_ring(sim->nasch)) - 1 - cone;
}

static size_t window_offset(const jam_sim *sim)
{
    return (size_t)(sim->first - line_origin(sim));
}

static uint64_t step_of(const jam_sim *sim)
{
    return sim->start + sim->t;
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

static bool is_random(const struct jam_sim_config *cfg)
{
    enum jam_model_kind kind;
    return jam_model_kind_from_name(cfg->model, &kind) == JAM_OK &&
           jam_model_entry_of(kind)->random;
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
    if (is_random(cfg))
        return random_line_span(cfg, &first, sites);
    struct jam_model model = { JAM_RULE_SLOW, cfg->dual };
    if (cfg->model && jam_rule_from_name(cfg->model, &model.rule) != JAM_OK)
        return JAM_EINVAL;
    struct jam_line_options lo = { cfg->window_first, cfg->window_last, cfg->horizon,
                                   line_reach(cfg) };
    return jam_line_sites(&model, &lo, sites);
}

static enum jam_status open_road(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    if (cfg->tracers)
        return fail(err, "tracers", JAM_EINVAL, "tracers follow the 1D models");
    if (cfg->start)
        return fail(err, "start", JAM_EINVAL, "the road runs from t = 0");
    char why[256];
    enum jam_status st;
    sim->road = jam_road_parse(cfg->init, cfg->n, cfg->k, &st, why, sizeof why);
    if (!sim->road)
        return fail(err, "init", st, "%s", why);
    sim->n = jam_road_sites(sim->road);
    sim->k = jam_road_rows(sim->road);
    size_t words = sim->k * jam_road_stride(sim->road);
    sim->road_next = jam_road_new(sim->n, sim->k);
    sim->moving = calloc(words, sizeof(uint64_t));
    if (!sim->road_next || !sim->moving ||
        jam_road_moves_init(&sim->moves, sim->n, sim->k) != JAM_OK ||
        jam_road_context_create(sim->n, sim->k, &sim->road_ctx) != JAM_OK)
        return fail(err, "n", JAM_ENOMEM, "out of memory");
    return JAM_OK;
}

static enum jam_status open_ring(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    char why[256];
    uint64_t n;
    if (cfg->tagged)
        return fail(err, "tags", JAM_EINVAL, "tagged particles need the line");
    if (jam_init_sites(&sim->init, cfg->n, &n, why, sizeof why) != JAM_OK)
        return fail(err, "init", JAM_EINVAL, "%s", why);
    size_t bytes;
    if (jam_ring_bytes(n, &bytes) != JAM_OK)
        return fail(err, "n", JAM_ERANGE, "N=%llu is too large", (unsigned long long)n);
    for (size_t i = 0; i < cfg->tracers; i++)
        if (cfg->tracer_start[i] < 0 || (uint64_t)cfg->tracer_start[i] >= n)
            return fail(err, "tracers", JAM_EINVAL, "site %lld is not on the ring of N=%llu",
                        (long long)cfg->tracer_start[i], (unsigned long long)n);
    sim->n = (size_t)n;
    sim->cur = jam_ring_new(sim->n);
    sim->next = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    if (!sim->cur || !sim->next || !sim->moving)
        return fail(err, "n", JAM_ENOMEM, "cannot allocate a ring of %zu sites", sim->n);
    jam_init_fill(&sim->init, sim->cur);
    if (is_random(cfg)) {
        /* A random run has no shortcut: --start steps there. */
        if (jam_nasch_create(&cfg->nasch, sim->cur, 0, &sim->nasch) != JAM_OK)
            return fail(err, "n", JAM_ENOMEM, "out of memory");
        for (uint64_t t = 0; t < cfg->start; t++)
            jam_nasch_step(sim->nasch, t);
    } else if (cfg->start && jam_model_advance(&sim->model, sim->cur, cfg->start) != JAM_OK) {
        return fail(err, "start", JAM_ENOMEM, "out of memory");
    }
    size_t m = jam_sim_particles(sim);
    if (cfg->tracers && m < 2)
        return fail(err, "tracers", JAM_EINVAL,
                    "a tracer needs at least two particles on the ring (m=%zu)", m);
    return JAM_OK;
}

/* The random model's line: its buffer stepped as a ring; the wrap's error
 * comes in V sites a step from each end and never reaches the window. */
static enum jam_status open_nasch_line(jam_sim *sim, const struct jam_sim_config *cfg,
                                       struct jam_sim_error *err)
{
    if (cfg->start)
        return fail(err, "start", JAM_EINVAL, "the random model's line runs from t = 0");
    if (cfg->tagged)
        return fail(err, "tags", JAM_EINVAL, "tagged particles follow the slow model");
    uint64_t sites;
    int64_t lo;
    size_t bytes;
    if (random_line_span(cfg, &lo, &sites) != JAM_OK || jam_ring_bytes(sites, &bytes) != JAM_OK)
        return fail(err, "window", JAM_ERANGE, "the window and its light cone are too large");
    sim->first = cfg->window_first;
    sim->horizon = cfg->horizon;
    sim->n = (size_t)(cfg->window_last - cfg->window_first) + 1;
    sim->nasch_origin = lo;
    jam_ring *buf = jam_ring_new((size_t)sites);
    sim->view = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    sim->moving_line = buf ? calloc(jam_ring_word_count(buf), sizeof *sim->moving_line) : NULL;
    enum jam_status st = JAM_ENOMEM;
    if (buf && sim->view && sim->moving && sim->moving_line) {
        jam_init_fill_line(&sim->init, lo, buf);
        st = jam_nasch_create(&cfg->nasch, buf, lo, &sim->nasch);
    }
    jam_ring_destroy(buf);
    if (st != JAM_OK)
        return fail(err, "window", st, "out of memory");
    jam_ring_copy_range(sim->view, line_buffer(sim), window_offset(sim));
    return JAM_OK;
}

static enum jam_status open_line(jam_sim *sim, const struct jam_sim_config *cfg,
                                 struct jam_sim_error *err)
{
    if (cfg->start && (cfg->tracers || cfg->tagged))
        return fail(err, "start", JAM_EINVAL, "tracers and tagged particles follow the line "
                    "from t = 0");
    if (cfg->n)
        return fail(err, "n", JAM_EINVAL, "the line has no size; give the window");
    if (cfg->window_first > cfg->window_last)
        return fail(err, "window", JAM_EINVAL, "the window's first site is after its last");
    if (!jam_init_on_line(&sim->init))
        return fail(err, "init", JAM_EINVAL,
                    "random:m=M is not defined on the line; use random:rho=R");
    if (is_random(cfg))
        return open_nasch_line(sim, cfg, err);
    if (cfg->tagged && (jam_rule_describe(sim->model.rule)->radius != 1 ||
                        cfg->tags[0] >= cfg->tags[1]))
        return fail(err, "tags", JAM_EINVAL, "two particles X1 < X2 of a model of radius 1");
    struct jam_line_options lo = { cfg->window_first, cfg->window_last, cfg->horizon,
                                   line_reach(cfg) };
    uint64_t buffer;
    size_t bytes;
    if (jam_line_sites(&sim->model, &lo, &buffer) != JAM_OK ||
        jam_ring_bytes(buffer, &bytes) != JAM_OK)
        return fail(err, "window", JAM_ERANGE, "the window and its light cone are too large");
    sim->first = cfg->window_first;
    sim->horizon = cfg->horizon;
    sim->n = (size_t)(cfg->window_last - cfg->window_first) + 1;
    sim->line = jam_line_new(&sim->model, &sim->init, &lo);
    sim->view = jam_ring_new(sim->n);
    sim->moving = calloc((sim->n + 63) / 64, sizeof *sim->moving);
    if (sim->lattice != LATTICE_LINE || !sim->view || !sim->moving)
        return fail(err, "window", JAM_ENOMEM, "out of memory");
    sim->moving_line = calloc(jam_ring_word_count(jam_line_buffer(sim->line)),
                              sizeof *sim->moving_line);
    if (!sim->moving_line)
        return fail(err, "window", JAM_ENOMEM, "out of memory");
    if (cfg->start) {
        char why[256];
        enum jam_status st = jam_line_start_at(sim->line, &sim->init, cfg->start, why,
                                               sizeof why);
        if (st != JAM_OK)
            return fail(err, "start", st, "%s", why);
    }
    jam_ring_copy_range(sim->view, jam_line_buffer(sim->line), window_offset(sim));
    if (cfg->tagged) {
        sim->tagged = true;
        for (int i = 0; i < 2; i++) {
            sim->tag[i] = cfg->tags[i];
            if (!jam_init_site(&sim->init, cfg->tags[i]))
                return fail(err, "tags", JAM_EINVAL, "site %lld holds no particle at t=0",
                            (long long)cfg->tags[i]);
        }
    }
    return JAM_OK;
}

enum jam_status jam_sim_create_why(const struct jam_sim_config *cfg, jam_sim **out,
                                   struct jam_sim_error *err)
{
    *out = NULL;
    if (err)
        *err = (struct jam_sim_error){ .field = "" };
    if (!cfg->init || !cfg->init[0])
        return fail(err, "init", JAM_EINVAL, "an initial configuration is required");
    if (cfg->tracers > JAM_SIM_TRACERS)
        return fail(err, "tracers", JAM_ERANGE, "at most %d tracers", JAM_SIM_TRACERS);
    const char *model = cfg->model ? cfg->model : jam_model_kind_name(JAM_MODEL_SLOW);
    const char *lattice = cfg->lattice ? cfg->lattice : "ring";
    enum jam_model_kind kind;
    if (jam_model_kind_from_name(model, &kind) != JAM_OK)
        return fail(err, "model", JAM_EINVAL, "unknown model '%s' (expected %s)", model,
                    jam_model_kind_list());
    const struct jam_model_entry *entry = jam_model_entry_of(kind);
    bool road = entry->road, random = entry->random;
    enum jam_rule rule = entry->has_rule ? entry->rule : JAM_RULE_SLOW;
    if (random) {
        char why[200];
        enum jam_status bad = jam_nasch_check(&cfg->nasch, why, sizeof why);
        if (bad != JAM_OK)
            return fail(err, "nasch", bad, "%s", why);
        if (cfg->dual)
            return fail(err, "dual", JAM_EINVAL, "the random model has no dual");
    }
    if (strcmp(lattice, "ring") != 0 && strcmp(lattice, "line") != 0)
        return fail(err, "lattice", JAM_EINVAL, "unknown lattice '%s' (expected ring or line)",
                    lattice);
    bool line = strcmp(lattice, "line") == 0;
    if (road && line)
        return fail(err, "lattice", JAM_EINVAL, "road2d is a ring road");
    if (!road && cfg->k > 1)
        return fail(err, "k", JAM_EINVAL, "rows need the road2d model");
    if (cfg->road_p != 0 && (!road || cfg->dual || !(cfg->road_p > 0 && cfg->road_p <= 1)))
        return fail(err, "road_p", JAM_EINVAL, "braking on the road: road2d, not dual, "
                    "p in [0, 1]");

    jam_sim *sim = calloc(1, sizeof *sim);
    if (!sim)
        return fail(err, "", JAM_ENOMEM, "out of memory");
    sim->error.field = "";
    sim->lattice = road ? LATTICE_ROAD : line ? LATTICE_LINE : LATTICE_RING;
    sim->model = (struct jam_model){ rule, cfg->dual };
    sim->rules = (struct jam_road_rules){ cfg->rows, cfg->lane_change, cfg->dual, cfg->compete };
    sim->road_p = road ? cfg->road_p : 0;
    sim->road_seed = cfg->nasch.seed;
    sim->start = cfg->start;
    sim->k = 1;
    sim->init_text = strdup(cfg->init);
    enum jam_status st = JAM_ENOMEM;
    if (!sim->init_text) {
        fail(err, "", st, "out of memory");
        goto fail;
    }
    if (!road) {
        char why[256];
        if ((st = jam_init_parse(sim->init_text, &sim->init, why, sizeof why)) != JAM_OK) {
            fail(err, "init", st, "%s", why);
            goto fail;
        }
        sim->parsed = true;
    }
    sim->tracers = cfg->tracers;
    for (size_t i = 0; i < cfg->tracers; i++)
        sim->tracer[i] = (struct jam_tracer){ cfg->tracer_dir[i], cfg->tracer_start[i], 0, 0 };
    st = road ? open_road(sim, cfg, err) : line ? open_line(sim, cfg, err)
                                                : open_ring(sim, cfg, err);
    if (st != JAM_OK)
        goto fail;
    if (cfg->threads != 1)
        jam_sim_set_threads(sim, cfg->threads);
    *out = sim;
    return JAM_OK;
fail:
    jam_sim_destroy(sim);
    return st;
}

enum jam_status jam_sim_create(const struct jam_sim_config *cfg, jam_sim **out)
{
    return jam_sim_create_why(cfg, out, NULL);
}

void jam_sim_destroy(jam_sim *sim)
{
    if (!sim)
        return;
    jam_stepper_destroy(sim->stepper);
    jam_road_destroy(sim->road);
    jam_road_destroy(sim->road_next);
    jam_road_moves_finish(&sim->moves);
    jam_road_context_destroy(sim->road_ctx);
    jam_ring_destroy(sim->cur);
    jam_ring_destroy(sim->next);
    jam_line_destroy(sim->line);
    jam_nasch_destroy(sim->nasch);
    jam_ring_destroy(sim->view);
    free(sim->moving);
    free(sim->moving_line);
    free(sim->disp);
    free(sim->signed_moves);
    if (sim->parsed)
        jam_init_finish(&sim->init);
    free(sim->init_text);
    free(sim);
}

void jam_sim_set_threads(jam_sim *sim, unsigned threads)
{
    /* Measured (bench): two threads 1.8x one at 2^20 sites, 1.95x at 2^24;
     * below 2^20 the hand-over costs more than it saves. */
    if (threads == 1) {
        jam_stepper_destroy(sim->stepper);
        sim->stepper = NULL;
        return;
    }
    if (sim->lattice == LATTICE_RING && !sim->nasch && !sim->stepper &&
        sim->n >= (size_t)1 << 20)
        sim->stepper = jam_stepper_new(&sim->model, threads ? threads : 2);
}

uint64_t jam_sim_time(const jam_sim *sim)
{
    return sim->start + sim->t;
}

size_t jam_sim_sites(const jam_sim *sim)
{
    return sim->n;
}

size_t jam_sim_rows(const jam_sim *sim)
{
    return sim->k;
}

const char *jam_sim_model_name(const jam_sim *sim)
{
    return sim->lattice == LATTICE_ROAD ? jam_model_kind_name(JAM_MODEL_ROAD2D)
           : sim->nasch                 ? jam_model_kind_name(JAM_MODEL_NASCH)
                                        : jam_rule_name(sim->model.rule);
}

bool jam_sim_is_road(const jam_sim *sim)
{
    return sim->lattice == LATTICE_ROAD;
}

bool jam_sim_is_line(const jam_sim *sim)
{
    return sim->lattice == LATTICE_LINE;
}

const struct jam_model *jam_sim_model(const jam_sim *sim)
{
    return &sim->model;
}

const struct jam_road_rules *jam_sim_road_rules(const jam_sim *sim)
{
    return &sim->rules;
}

const jam_ring *jam_sim_ring(const jam_sim *sim)
{
    if (sim->lattice == LATTICE_LINE)
        return sim->view;
    return sim->nasch ? jam_nasch_ring(sim->nasch) : sim->cur;
}

const struct jam_nasch_params *jam_sim_nasch(const jam_sim *sim)
{
    return sim->nasch ? jam_nasch_params(sim->nasch) : NULL;
}

enum jam_status jam_sim_speeds(jam_sim *sim, uint8_t *speed)
{
    if (!sim->nasch)
        return JAM_EINVAL;
    if (sim->lattice == LATTICE_RING) {
        jam_nasch_speeds(sim->nasch, speed);
        return JAM_OK;
    }
    size_t all = jam_ring_sites(line_buffer(sim));
    uint8_t *buf = malloc(all);
    if (!buf)
        return fail(&sim->error, "", JAM_ENOMEM, "out of memory");
    jam_nasch_speeds(sim->nasch, buf);
    memcpy(speed, buf + window_offset(sim), sim->n);
    free(buf);
    return JAM_OK;
}

const jam_road *jam_sim_road(const jam_sim *sim)
{
    return sim->road;
}

int jam_sim_site(const jam_sim *sim, size_t x, size_t y)
{
    if (x >= sim->n || y >= sim->k)
        return -1;
    return sim->road ? jam_road_get(sim->road, x, y) : jam_ring_get(jam_sim_ring(sim), x);
}

size_t jam_sim_particles(const jam_sim *sim)
{
    return sim->road ? jam_road_count(sim->road) : jam_ring_count(jam_sim_ring(sim));
}

const struct jam_sim_error *jam_sim_error(const jam_sim *sim)
{
    return &sim->error;
}

const uint64_t *jam_sim_moving(jam_sim *sim)
{
    if (sim->road)
        return jam_sim_road_moves(sim)->forward;
    if (sim->lattice == LATTICE_RING) {
        if (sim->nasch)
            return jam_nasch_movers(sim->nasch, step_of(sim));
        jam_model_moving(&sim->model, sim->cur, sim->moving);
        return sim->moving;
    }
    /* The moving mask needs the window's true neighbours: take it on the
     * whole buffer and copy the window's part. */
    const jam_ring *buf = line_buffer(sim);
    if (sim->nasch)
        memcpy(sim->moving_line, jam_nasch_movers(sim->nasch, step_of(sim)),
               jam_ring_word_count(buf) * sizeof *sim->moving_line);
    else
        jam_model_moving(&sim->model, buf, sim->moving_line);
    size_t first = window_offset(sim), shift = first & 63, base = first >> 6;
    size_t words = jam_ring_word_count(sim->view), all = jam_ring_word_count(buf);
    for (size_t i = 0; i < words; i++) {
        uint64_t lo = sim->moving_line[base + i] >> shift;
        uint64_t hi = shift && base + i + 1 < all ? sim->moving_line[base + i + 1] << (64 - shift)
                                                  : 0;
        sim->moving[i] = lo | hi;
    }
    if (sim->n % 64)
        sim->moving[words - 1] &= ((uint64_t)1 << (sim->n % 64)) - 1;
    return sim->moving;
}

/* The road's next step into road_next (braking, if the road is random). */
static void road_next(jam_sim *sim, const struct jam_road_moves *moves)
{
    if (sim->road_p > 0)
        jam_road_context_step_random(sim->road_ctx, &sim->rules, sim->road_p, sim->road_seed,
                                     step_of(sim), sim->road, sim->road_next, moves);
    else
        jam_road_context_step(sim->road_ctx, &sim->rules, sim->road, sim->road_next, moves);
}

const struct jam_road_moves *jam_sim_road_moves(jam_sim *sim)
{
    if (!sim->road)
        return NULL;
    if (!sim->road_stepped) {
        road_next(sim, &sim->moves);
        sim->road_stepped = true;
    }
    return &sim->moves;
}

static enum jam_status observe_line(jam_sim *sim, size_t first, size_t count,
                                    struct jam_observables *obs)
{
    enum jam_status st = jam_observe_segment(&sim->model, line_buffer(sim), first,
                                             count, obs);
    if (st == JAM_ELIMIT)
        fail(&sim->error, "model", st,
                 "no particle within %d sites ahead of the window at t=%llu; the speedy model "
                 "needs one", JAM_LINE_LOOKAHEAD, (unsigned long long)sim->t);
    else if (st != JAM_OK)
        fail(&sim->error, "", st, "%s", jam_strerror(st));
    return st;
}

static enum jam_status particle_moves(jam_sim *sim, size_t *count);

/* The runs are the occupancy's (as for any 1D model); the moves the next
 * random step's. */
static enum jam_status observe_random(jam_sim *sim, struct jam_observables *obs)
{
    enum jam_status st = JAM_OK;
    if (sim->lattice == LATTICE_RING)
        jam_observe(&sim->model, jam_sim_ring(sim), obs);
    else if ((st = observe_line(sim, window_offset(sim), sim->n, obs)) != JAM_OK)
        return st;
    size_t count;
    if ((st = particle_moves(sim, &count)) != JAM_OK)
        return st;
    obs->free = obs->moves = 0;
    for (size_t i = 0; i < count; i++) {
        obs->free += sim->signed_moves[i] != 0;
        obs->moves += (uint64_t)sim->signed_moves[i];
    }
    return JAM_OK;
}

enum jam_status jam_sim_observe(jam_sim *sim, struct jam_observables *obs)
{
    if (sim->road)
        return JAM_EINVAL;
    if (sim->nasch)
        return observe_random(sim, obs);
    if (sim->lattice != LATTICE_LINE) {
        jam_observe(&sim->model, jam_sim_ring(sim), obs);
        return JAM_OK;
    }
    return observe_line(sim, window_offset(sim), sim->n, obs);
}

enum jam_status jam_sim_next_moves(jam_sim *sim, uint64_t *moves)
{
    if (sim->nasch && sim->lattice == LATTICE_RING) {
        *moves = jam_nasch_next_moves(sim->nasch, step_of(sim));
        return JAM_OK;
    }
    enum jam_status st;
    if (sim->road) {
        struct jam_road_observables o;
        st = jam_sim_observe_road(sim, &o, NULL, NULL);
        *moves = o.forward;
        return st;
    }
    struct jam_observables o;
    st = jam_sim_observe(sim, &o);
    *moves = o.moves;
    return st;
}

enum jam_status jam_sim_observe_road(jam_sim *sim, struct jam_road_observables *obs,
                                     uint64_t *row_particles, uint64_t *row_forward)
{
    if (!sim->road)
        return JAM_EINVAL;
    return jam_road_observe(&sim->rules, sim->road, jam_sim_road_moves(sim), obs,
                            row_particles, row_forward);
}

enum jam_status jam_sim_tags(jam_sim *sim, int64_t tags[2], struct jam_observables *between)
{
    if (!sim->tagged)
        return JAM_EINVAL;
    tags[0] = sim->tag[0];
    tags[1] = sim->tag[1];
    if (!between)
        return JAM_OK;
    /* X between x' and x'' - 1: the paper's V(X_{x'}^{x''}). */
    int64_t origin = jam_line_origin(sim->line);
    return observe_line(sim, (size_t)(sim->tag[0] - origin), (size_t)(sim->tag[1] - sim->tag[0]),
                        between);
}

static enum jam_status road_summary(jam_sim *sim, uint64_t limit, struct jam_sim_summary *out)
{
    if (sim->road_p > 0)
        return fail(&sim->error, "model", JAM_EINVAL,
                    "a random road has no period; its averages come from a run");
    enum jam_status st = jam_road_cycle_find(&sim->rules, sim->road, limit, &out->transient,
                                             &out->period);
    if (st != JAM_OK)
        return st;
    jam_road *a = jam_road_new(sim->n, sim->k), *b = jam_road_new(sim->n, sim->k);
    struct jam_road_moves mv;
    st = jam_road_moves_init(&mv, sim->n, sim->k);
    if (st == JAM_OK && !(a && b))
        st = JAM_ENOMEM;
    if (st == JAM_OK) {
        jam_road_copy(a, sim->road);
        for (uint64_t t = 0; t < out->transient; t++) {
            jam_road_context_step(sim->road_ctx, &sim->rules, a, b, NULL);
            jam_road *tmp = a;
            a = b;
            b = tmp;
        }
        jam_road_context_step(sim->road_ctx, &sim->rules, a, b, &mv);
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

/* The random model with p = 0 is deterministic: the orbit of its cars
 * and speeds, and the law min(V, N/m - 1) it reaches. */
static enum jam_status nasch_summary(jam_sim *sim, uint64_t limit, struct jam_sim_summary *out)
{
    const struct jam_nasch_params *p = jam_nasch_params(sim->nasch);
    if (!jam_nasch_deterministic(p))
        return fail(&sim->error, "model", JAM_EINVAL,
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

enum jam_status jam_sim_summary(jam_sim *sim, uint64_t max_steps, struct jam_sim_summary *out)
{
    *out = (struct jam_sim_summary){ .velocity_den = 1, .predicted_den = 1 };
    if (sim->lattice == LATTICE_LINE)
        return JAM_EINVAL;
    uint64_t limit = max_steps ? max_steps : 16 * (uint64_t)sim->n * sim->k + 1024;
    if (sim->road)
        return road_summary(sim, limit, out);
    if (sim->nasch && !jam_nasch_is_rule184(jam_nasch_params(sim->nasch)))
        return nasch_summary(sim, limit, out);
    /* V = 1 and p = 0: the random model is rule 184, the slow model's. */
    const jam_ring *x0 = jam_sim_ring(sim);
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

size_t jam_sim_tracer_count(const jam_sim *sim)
{
    return sim->tracers;
}

const struct jam_tracer *jam_sim_tracer(const jam_sim *sim, size_t i)
{
    return i < sim->tracers ? &sim->tracer[i] : NULL;
}

/* A tracer's jump on the line, found in the exact part of the buffer. */
static enum jam_status line_jump(jam_sim *sim, const struct jam_tracer *tr, int64_t *jump)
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
    if (p == SIZE_MAX || p < lo || p > hi) {
        fail(&sim->error, "tracers", JAM_ELIMIT,
                 "at t=%llu the tracer at site %lld finds no particle in the computed part of "
                 "the line; widen the window", (unsigned long long)sim->t, (long long)tr->y);
        return JAM_ELIMIT;
    }
    *jump = (int64_t)p - (int64_t)y;
    return JAM_OK;
}

/* The tracers' jumps of the current step, computed once. */
static enum jam_status tracer_jumps(jam_sim *sim)
{
    if (sim->jumps_known)
        return JAM_OK;
    for (size_t i = 0; i < sim->tracers; i++) {
        const struct jam_tracer *tr = &sim->tracer[i];
        int64_t jump = 0;
        enum jam_status st;
        if (sim->lattice != LATTICE_LINE)
            jump = jam_tracer_jump_ring(jam_sim_ring(sim), (size_t)tr->y, tr->dir);
        else if ((st = line_jump(sim, tr, &jump)) != JAM_OK)
            return st;
        sim->frame_tracer[i] = (struct jam_frame_tracer){
            .y = tr->y - (sim->lattice == LATTICE_LINE ? sim->first : 0), .jump = jump };
    }
    sim->jumps_known = true;
    return JAM_OK;
}

/* Particles of `ring` on sites 0..end-1. */
static size_t count_below(const jam_ring *ring, size_t end)
{
    const uint64_t *w = jam_ring_words(ring);
    size_t count = 0;
    for (size_t i = 0; i < end / 64; i++)
        count += (size_t)__builtin_popcountll(w[i]);
    if (end % 64)
        count += (size_t)__builtin_popcountll(w[end / 64] & (((uint64_t)1 << (end % 64)) - 1));
    return count;
}

/* Each shown particle's signed move in the next step: on the line, taken
 * from the whole buffer, where a speedy particle finds the one ahead of it
 * beyond the window. */
static enum jam_status particle_moves(jam_sim *sim, size_t *count)
{
    const jam_ring *src = sim->lattice == LATTICE_LINE ? line_buffer(sim) : jam_sim_ring(sim);
    size_t all = jam_ring_count(src);
    if (all > sim->disp_cap) {
        uint64_t *d = realloc(sim->disp, all * sizeof *d);
        if (d)
            sim->disp = d;
        int64_t *m = d ? realloc(sim->signed_moves, all * sizeof *m) : NULL;
        if (!m)
            return fail(&sim->error, "", JAM_ENOMEM, "out of memory");
        sim->signed_moves = m;
        sim->disp_cap = all;
    }
    if (sim->nasch)
        jam_nasch_displacements(sim->nasch, step_of(sim), sim->disp, all);
    else
        jam_model_displacements(&sim->model, src, sim->disp, all);
    size_t first = 0, m = all;
    if (sim->lattice == LATTICE_LINE) {
        size_t off = window_offset(sim);
        first = count_below(src, off);
        m = jam_ring_count(sim->view);
        if (m && jam_rule_describe(sim->model.rule)->whole_gap &&
            jam_ring_next_set(src, off + sim->n) == jam_ring_sites(src))
            return fail(&sim->error, "model", JAM_ELIMIT,
                        "no particle within %d sites ahead of the window at t=%llu; the speedy "
                        "model needs one", JAM_LINE_LOOKAHEAD, (unsigned long long)sim->t);
    }
    const struct jam_rule_desc *d = jam_rule_describe(sim->model.rule);
    int64_t sign = sim->model.dual && !d->self_dual ? -1 : 1;
    for (size_t i = 0; i < m; i++)
        sim->signed_moves[i] = sign * (int64_t)sim->disp[first + i];
    *count = m;
    return JAM_OK;
}

enum jam_status jam_sim_frame(jam_sim *sim, unsigned flags, struct jam_frame *frame)
{
    if (sim->road) {
        /* A road's frame: its K rows, the forward movers, and the particles
         * changing rows (left or right) in this step. */
        const struct jam_road_moves *mv = jam_sim_road_moves(sim);
        size_t stride = jam_road_stride(sim->road), words = stride * sim->k;
        for (size_t i = 0; i < words; i++)
            sim->moving[i] = mv->left[i] | mv->right[i];
        *frame = (struct jam_frame){
            .t = sim->t, .sites = sim->n, .rows = sim->k, .stride = stride,
            .occupied = jam_road_words(sim->road), .moving = mv->forward,
            .changing = sim->moving, .periodic = true, .left = mv->left, .right = mv->right,
        };
        return JAM_OK;
    }
    const jam_ring *view = jam_sim_ring(sim);
    const struct jam_frame_tracer *tracers = NULL;
    if (sim->tracers) {
        enum jam_status st = tracer_jumps(sim);
        if (st != JAM_OK)
            return st;
        tracers = sim->frame_tracer;
        if (flags & JAM_FRAME_LAST) {
            /* The last row: no jump leads anywhere from it. */
            for (size_t i = 0; i < sim->tracers; i++)
                sim->last_tracer[i] = (struct jam_frame_tracer){ tracers[i].y, 0 };
            tracers = sim->last_tracer;
        }
    }
    size_t moves = 0;
    if (flags & JAM_FRAME_MOVES) {
        enum jam_status st = particle_moves(sim, &moves);
        if (st != JAM_OK)
            return st;
    }
    *frame = (struct jam_frame){
        .t = sim->start + sim->t, .model = &sim->model, .sites = sim->n, .rows = 1,
        .stride = jam_ring_word_count(view), .occupied = jam_ring_words(view),
        .moving = (flags & JAM_FRAME_MOVING) ? jam_sim_moving(sim) : NULL, .tracers = tracers,
        .tracer_count = sim->tracers, .periodic = sim->lattice != LATTICE_LINE,
        .moves = (flags & JAM_FRAME_MOVES) ? sim->signed_moves : NULL, .move_count = moves,
    };
    return JAM_OK;
}

/* One step of everything: the tracers jump first, then the flow. */
static enum jam_status step_once(jam_sim *sim)
{
    if (sim->road) {
        /* The next step, unless a frame or an observation made it already;
         * no one asked for its moves then, so they are not reported. */
        if (!sim->road_stepped)
            road_next(sim, NULL);
        jam_road *tmp = sim->road;
        sim->road = sim->road_next;
        sim->road_next = tmp;
        sim->road_stepped = false;
        sim->t++;
        return JAM_OK;
    }
    if (sim->lattice == LATTICE_LINE && sim->t >= sim->horizon) {
        fail(&sim->error, "horizon", JAM_ERANGE, "the line was made for %llu steps",
             (unsigned long long)sim->horizon);
        return JAM_ERANGE;
    }
    enum jam_status st;
    if (sim->tracers && (st = tracer_jumps(sim)) != JAM_OK)
        return st;
    for (size_t i = 0; i < sim->tracers; i++) {
        struct jam_tracer *tr = &sim->tracer[i];
        int64_t jump = sim->frame_tracer[i].jump;
        tr->y += jump;
        if (sim->lattice != LATTICE_LINE)
            tr->y = (tr->y % (int64_t)sim->n + (int64_t)sim->n) % (int64_t)sim->n;
        tr->s += jump;
        tr->t++;
    }
    sim->jumps_known = false;
    if (sim->nasch) {
        jam_nasch_step(sim->nasch, step_of(sim));
        sim->t++;
        if (sim->lattice == LATTICE_LINE)
            jam_ring_copy_range(sim->view, line_buffer(sim), window_offset(sim));
        return JAM_OK;
    }
    sim->t++;
    if (sim->lattice != LATTICE_LINE) {
        if (sim->stepper)
            jam_stepper_step(sim->stepper, sim->cur, sim->next);
        else
            jam_model_step(&sim->model, sim->cur, sim->next);
        jam_ring *tmp = sim->cur;
        sim->cur = sim->next;
        sim->next = tmp;
        return JAM_OK;
    }
    if (sim->tagged) {
        const jam_ring *buf = jam_line_buffer(sim->line);
        int64_t origin = jam_line_origin(sim->line);
        int dir = sim->model.dual && !jam_rule_describe(sim->model.rule)->self_dual ? -1 : 1;
        for (int i = 0; i < 2; i++)
            if (!jam_ring_get(buf, (size_t)(sim->tag[i] + dir - origin)))
                sim->tag[i] += dir;
    }
    jam_line_step(sim->line);
    jam_ring_copy_range(sim->view, jam_line_buffer(sim->line), window_offset(sim));
    return JAM_OK;
}

enum jam_status jam_sim_jump_to(jam_sim *sim, uint64_t steps, const jam_ring *ring)
{
    if (!jam_sim_splits(sim) || jam_ring_sites(ring) != sim->n ||
        steps > UINT64_MAX - sim->t)
        return JAM_EINVAL;
    jam_ring_copy(sim->cur, ring);
    sim->t += steps;
    return JAM_OK;
}

bool jam_sim_splits(const jam_sim *sim)
{
    return sim->lattice == LATTICE_RING && !sim->nasch && !sim->tracers && sim->n % 64 == 0 &&
           jam_rule_describe(sim->model.rule)->radius > 0;
}

enum jam_status jam_sim_step(jam_sim *sim, uint64_t steps)
{
    /* A ring without tracers jumps: exact, and O(N) whatever the steps. */
    if (sim->lattice == LATTICE_RING && !sim->nasch && !sim->tracers && steps > 1) {
        enum jam_status st = jam_model_advance(&sim->model, sim->cur, steps);
        if (st == JAM_OK)
            sim->t += steps;
        return st;
    }
    for (uint64_t i = 0; i < steps; i++) {
        enum jam_status st = step_once(sim);
        if (st != JAM_OK)
            return st;
    }
    return JAM_OK;
}
