/*
 * jam_sim: one simulation, whatever its lattice, as the core's object.
 * Each lattice is an entry of the table below, in its own file:
 *
 *  - a ring of the slow or speedy model (or its dual), or of the random
 *    model (sim_ring.c);
 *  - a window of the unbounded line: the line's light-cone buffer
 *    (line.c), the window copied out of it at every step (sim_line.c);
 *  - the multi-row road (sim_road.c).
 *
 * This file holds what they do alike: the configuration's checks, the
 * tracers (which jump before the flow steps, section 6), a 1D lattice's
 * frame, and the step loop.  A frame is a borrowed view of the current
 * step, valid until the next step.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim_internal.h"

static const struct sim_lattice *const lattices[] = {
    &jam_sim_ring_lattice,
    &jam_sim_line_lattice,
    &jam_sim_road_lattice,
    &jam_sim_open_lattice,
    &jam_sim_open_road_lattice,
};
#define LATTICES (sizeof lattices / sizeof lattices[0])

void jam_sim_config_defaults(struct jam_sim_config *cfg)
{
    *cfg = (struct jam_sim_config){ .model = jam_model_kind_name(JAM_MODEL_SLOW),
                                    .lattice = jam_sim_ring_lattice.name, .k = 1 };
    jam_nasch_params_defaults(&cfg->nasch);
    cfg->rows = JAM_ROWS_CLOSED;
    cfg->lane_change = JAM_LANE_LEFT_FIRST;
}

enum jam_status jam_sim_fail(struct jam_sim_error *err, const char *field, enum jam_status st,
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

uint64_t jam_sim_step_of(const jam_sim *sim)
{
    return sim->start + sim->t;
}

bool jam_sim_is_random(const struct jam_sim_config *cfg)
{
    enum jam_model_kind kind;
    return jam_model_kind_from_name(cfg->model, &kind) == JAM_OK &&
           jam_model_entry_of(kind)->random;
}

enum jam_status jam_sim_parse_init(jam_sim *sim, struct jam_sim_error *err)
{
    char why[256];
    enum jam_status st = jam_init_parse(sim->init_text, &sim->init, why, sizeof why);
    if (st != JAM_OK)
        return jam_sim_fail(err, "init", st, "%s", why);
    sim->parsed = true;
    return JAM_OK;
}

/* "ring or line": the lattices' names, each once. */
static void lattice_names(char *buf, size_t size, bool rows_only)
{
    const char *seen[LATTICES];
    size_t count = 0;
    for (size_t i = 0; i < LATTICES; i++) {
        bool again = false;
        for (size_t j = 0; j < count; j++)
            again |= strcmp(seen[j], lattices[i]->name) == 0;
        if (!again && (!rows_only || lattices[i]->rows))
            seen[count++] = lattices[i]->name;
    }
    if (size)
        buf[0] = '\0';
    for (size_t j = 0; j < count && size; j++) {
        size_t len = strlen(buf);
        snprintf(buf + len, size - len, "%s%s", j == 0 ? "" : j + 1 == count ? " or " : ", ",
                 seen[j]);
    }
}

bool jam_sim_lattice_known(const char *name)
{
    for (size_t i = 0; i < LATTICES; i++)
        if (strcmp(lattices[i]->name, name) == 0)
            return true;
    return false;
}

const char *jam_sim_lattice_name(const jam_sim *sim)
{
    return sim->lattice->name;
}

void jam_sim_lattice_list(char *buf, size_t size)
{
    lattice_names(buf, size, false);
}

/* The table's entry for the configuration's lattice and model. */
static enum jam_status lattice_of(const char *name, const char *model, bool rows,
                                  const struct sim_lattice **out, struct jam_sim_error *err)
{
    bool named = false;
    for (size_t i = 0; i < LATTICES; i++) {
        if (strcmp(lattices[i]->name, name) != 0)
            continue;
        named = true;
        if (lattices[i]->rows == rows) {
            *out = lattices[i];
            return JAM_OK;
        }
    }
    char list[128];
    lattice_names(list, sizeof list, named && rows);
    if (!named)
        return jam_sim_fail(err, "lattice", JAM_EINVAL, "unknown lattice '%s' (expected %s)", name,
                            list);
    return jam_sim_fail(err, "lattice", JAM_EINVAL, "%s is a %s road", model, list);
}

enum jam_status jam_sim_create_why(const struct jam_sim_config *cfg, jam_sim **out,
                                   struct jam_sim_error *err)
{
    *out = NULL;
    if (err)
        *err = (struct jam_sim_error){ .field = "" };
    if (!cfg->init || !cfg->init[0])
        return jam_sim_fail(err, "init", JAM_EINVAL, "an initial configuration is required");
    if (cfg->tracers > JAM_SIM_TRACERS)
        return jam_sim_fail(err, "tracers", JAM_ERANGE, "at most %d tracers", JAM_SIM_TRACERS);
    const char *model = cfg->model ? cfg->model : jam_model_kind_name(JAM_MODEL_SLOW);
    enum jam_model_kind kind;
    if (jam_model_kind_from_name(model, &kind) != JAM_OK)
        return jam_sim_fail(err, "model", JAM_EINVAL, "unknown model '%s' (expected %s)", model,
                            jam_model_kind_list());
    const struct jam_model_entry *entry = jam_model_entry_of(kind);
    bool road = entry->road, random = entry->random;
    enum jam_rule rule = entry->has_rule ? entry->rule : JAM_RULE_SLOW;
    if (random) {
        char why[200];
        enum jam_status bad = jam_nasch_check(&cfg->nasch, why, sizeof why);
        if (bad != JAM_OK)
            return jam_sim_fail(err, "nasch", bad, "%s", why);
        if (cfg->dual)
            return jam_sim_fail(err, "dual", JAM_EINVAL, "the random model has no dual");
    }
    const struct sim_lattice *lattice = NULL;
    enum jam_status st = lattice_of(cfg->lattice ? cfg->lattice : jam_sim_ring_lattice.name, model,
                                    road, &lattice, err);
    if (st != JAM_OK)
        return st;
    if ((cfg->zone_count || cfg->ramp_count) && !lattice->zones)
        return jam_sim_fail(err, cfg->zone_count ? "zones" : "ramps", JAM_EINVAL,
                            "bottlenecks and on-ramps are the open road's");
    if (!road && cfg->k > 1)
        return jam_sim_fail(err, "k", JAM_EINVAL, "rows need the road2d model");
    /* The least a lattice of this size holds (its bits, their next step
     * and the moving mask), against the machine, before any of it is
     * allocated: an overcommitted allocation fails only when touched. */
    double least = (double)cfg->n * (double)(road && cfg->k ? cfg->k : 1) / 8 * 3;
    uint64_t have = jam_physical_memory();
    if (have && least > (double)have)
        return jam_sim_fail(err, cfg->k > 1 ? "k" : "n", JAM_ENOMEM, "%zu x %llu sites need "
                            "%.0f MiB at least, more than this machine's %llu MiB", cfg->n,
                            (unsigned long long)(road && cfg->k ? cfg->k : 1), least / 1048576,
                            (unsigned long long)(have >> 20));
    if (cfg->road_p != 0 && (!road || cfg->dual || !(cfg->road_p > 0 && cfg->road_p <= 1)))
        return jam_sim_fail(err, "road_p", JAM_EINVAL, "braking on the road: road2d, not dual, "
                            "p in [0, 1]");

    jam_sim *sim = calloc(1, sizeof *sim);
    if (!sim)
        return jam_sim_fail(err, "", JAM_ENOMEM, "out of memory");
    sim->error.field = "";
    sim->lattice = lattice;
    sim->model = (struct jam_model){ rule, cfg->dual };
    sim->rules = (struct jam_road_rules){ cfg->rows, cfg->lane_change, cfg->dual, cfg->compete };
    sim->road_p = road ? cfg->road_p : 0;
    sim->random = random;
    sim->params = cfg->nasch;
    sim->start = cfg->start;
    sim->k = 1;
    sim->init_text = strdup(cfg->init);
    if (!sim->init_text) {
        st = jam_sim_fail(err, "", JAM_ENOMEM, "out of memory");
        goto fail;
    }
    sim->tracers = cfg->tracers;
    for (size_t i = 0; i < cfg->tracers; i++)
        sim->tracer[i] = (struct jam_tracer){ cfg->tracer_dir[i], cfg->tracer_start[i], 0, 0 };
    if ((st = lattice->open(sim, cfg, err)) != JAM_OK)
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
    if (sim->lattice->close)
        sim->lattice->close(sim);
    jam_nasch_destroy(sim->nasch);
    free(sim->moving);
    free(sim->disp);
    free(sim->signed_moves);
    if (sim->parsed)
        jam_init_finish(&sim->init);
    free(sim->init_text);
    free(sim);
}

void jam_sim_set_threads(jam_sim *sim, unsigned threads)
{
    if (sim->lattice->set_threads)
        sim->lattice->set_threads(sim, threads);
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
    return sim->lattice->rows ? jam_model_kind_name(JAM_MODEL_ROAD2D)
           : sim->random      ? jam_model_kind_name(JAM_MODEL_NASCH)
                              : jam_rule_name(sim->model.rule);
}

bool jam_sim_is_road(const jam_sim *sim)
{
    return sim->lattice->rows;
}

bool jam_sim_is_line(const jam_sim *sim)
{
    return sim->lattice == &jam_sim_line_lattice;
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
    return sim->lattice->ring(sim);
}

const struct jam_nasch_params *jam_sim_nasch(const jam_sim *sim)
{
    return sim->nasch ? jam_nasch_params(sim->nasch) : sim->random ? &sim->params : NULL;
}

enum jam_status jam_sim_speeds(jam_sim *sim, uint8_t *speed)
{
    if (!sim->random || !sim->lattice->speeds)
        return JAM_EINVAL;
    return sim->lattice->speeds(sim, speed);
}

enum jam_status jam_sim_set_speeds(jam_sim *sim, const uint8_t *speed)
{
    if (!sim->random || !sim->lattice->set_speeds)
        return JAM_EINVAL;
    for (size_t x = 0; x < sim->n; x++)
        if (speed[x] && !jam_sim_site(sim, x, 0))
            return JAM_EINVAL;
    sim->jumps_known = false;
    return sim->lattice->set_speeds(sim, speed);
}

int jam_sim_site(const jam_sim *sim, size_t x, size_t y)
{
    if (x >= sim->n || y >= sim->k)
        return -1;
    return sim->lattice->site(sim, x, y);
}

int jam_sim_site_1d(const jam_sim *sim, size_t x, size_t y)
{
    (void)y;
    return jam_ring_get(jam_sim_ring(sim), x);
}

enum jam_status jam_sim_open_flow(jam_sim *sim, struct jam_open_flow *out)
{
    return sim->lattice->flow ? sim->lattice->flow(sim, out) : JAM_EINVAL;
}

size_t jam_sim_marks(const jam_sim *sim, struct jam_sim_mark *out, size_t cap)
{
    return sim->lattice->marks ? sim->lattice->marks(sim, out, cap) : 0;
}

size_t jam_sim_particles(const jam_sim *sim)
{
    return sim->lattice->particles(sim);
}

size_t jam_sim_particles_1d(const jam_sim *sim)
{
    return jam_ring_count(jam_sim_ring(sim));
}

const struct jam_sim_error *jam_sim_error(const jam_sim *sim)
{
    return &sim->error;
}

const uint64_t *jam_sim_moving(jam_sim *sim)
{
    return sim->lattice->moving(sim);
}

enum jam_status jam_sim_observe(jam_sim *sim, struct jam_observables *obs)
{
    return sim->lattice->observe ? sim->lattice->observe(sim, obs) : JAM_EINVAL;
}

/* The runs are the occupancy's (as for any 1D model); the moves the next
 * random step's. */
enum jam_status jam_sim_observe_random(jam_sim *sim, struct jam_observables *obs)
{
    size_t count;
    enum jam_status st = sim->lattice->moves(sim, &count);
    if (st != JAM_OK)
        return st;
    obs->free = obs->moves = 0;
    for (size_t i = 0; i < count; i++) {
        obs->free += sim->signed_moves[i] != 0;
        obs->moves += (uint64_t)sim->signed_moves[i];
    }
    return JAM_OK;
}

enum jam_status jam_sim_next_moves(jam_sim *sim, uint64_t *moves)
{
    return sim->lattice->next_moves(sim, moves);
}

enum jam_status jam_sim_next_moves_1d(jam_sim *sim, uint64_t *moves)
{
    struct jam_observables o;
    enum jam_status st = jam_sim_observe(sim, &o);
    *moves = o.moves;
    return st;
}

enum jam_status jam_sim_summary(jam_sim *sim, uint64_t max_steps, struct jam_sim_summary *out)
{
    *out = (struct jam_sim_summary){ .velocity_den = 1, .predicted_den = 1 };
    if (!sim->lattice->summary)
        return jam_sim_fail(&sim->error, "lattice", JAM_EINVAL,
                            "the %s lattice has no period; summaries are for rings and roads",
                            sim->lattice->name);
    uint64_t limit = max_steps ? max_steps : 16 * (uint64_t)sim->n * sim->k + 1024;
    return sim->lattice->summary(sim, limit, out);
}

size_t jam_sim_tracer_count(const jam_sim *sim)
{
    return sim->tracers;
}

const struct jam_tracer *jam_sim_tracer(const jam_sim *sim, size_t i)
{
    return i < sim->tracers ? &sim->tracer[i] : NULL;
}

enum jam_status jam_sim_tracer_summary(jam_sim *sim, size_t i, uint64_t max_steps,
                                       struct jam_tracer_summary *out)
{
    *out = (struct jam_tracer_summary){ .speed_den = 1, .predicted_den = 1 };
    if (i >= sim->tracers)
        return JAM_EINVAL;
    uint64_t limit = max_steps ? max_steps : 16 * (uint64_t)sim->n * sim->k + 1024;
    if (sim->lattice->tracer_exact) {
        enum jam_status st = sim->lattice->tracer_exact(sim, i, limit, out);
        if (st != JAM_OK || out->exact)
            return st;
    }
    const struct jam_tracer *tr = &sim->tracer[i];
    if (tr->t == 0)
        return JAM_OK;
    uint64_t a, b, mag = (uint64_t)(tr->s < 0 ? -tr->s : tr->s);
    jam_observables_velocity_exact(&(struct jam_observables){ .particles = tr->t, .moves = mag },
                                   &a, &b);
    out->speed_num = tr->s < 0 ? -(int64_t)a : (int64_t)a;
    out->speed_den = b;
    out->have = true;
    return JAM_OK;
}

/* The tracers' jumps of the current step, computed once. */
static enum jam_status tracer_jumps(jam_sim *sim)
{
    if (sim->jumps_known)
        return JAM_OK;
    for (size_t i = 0; i < sim->tracers; i++) {
        int64_t jump = 0, shown = 0;
        enum jam_status st = sim->lattice->tracer_jump(sim, &sim->tracer[i], &jump, &shown);
        if (st != JAM_OK)
            return st;
        sim->frame_tracer[i] = (struct jam_frame_tracer){ .y = shown, .jump = jump };
    }
    sim->jumps_known = true;
    return JAM_OK;
}

enum jam_status jam_sim_tracers_step(jam_sim *sim, bool wrap)
{
    enum jam_status st;
    if (sim->tracers && (st = tracer_jumps(sim)) != JAM_OK)
        return st;
    for (size_t i = 0; i < sim->tracers; i++) {
        struct jam_tracer *tr = &sim->tracer[i];
        int64_t jump = sim->frame_tracer[i].jump;
        tr->y += jump;
        if (wrap)
            tr->y = (tr->y % (int64_t)sim->n + (int64_t)sim->n) % (int64_t)sim->n;
        tr->s += jump;
        tr->t++;
    }
    sim->jumps_known = false;
    return JAM_OK;
}

enum jam_status jam_sim_moves_room(jam_sim *sim, size_t all)
{
    if (all > sim->disp_cap) {
        uint64_t *d = realloc(sim->disp, all * sizeof *d);
        if (d)
            sim->disp = d;
        int64_t *m = d ? realloc(sim->signed_moves, all * sizeof *m) : NULL;
        if (!m)
            return jam_sim_fail(&sim->error, "", JAM_ENOMEM, "out of memory");
        sim->signed_moves = m;
        sim->disp_cap = all;
    }
    return JAM_OK;
}

enum jam_status jam_sim_signed_moves(jam_sim *sim, const jam_ring *src, size_t first, size_t count)
{
    size_t all = jam_ring_count(src);
    enum jam_status st = jam_sim_moves_room(sim, all);
    if (st != JAM_OK)
        return st;
    if (sim->nasch)
        jam_nasch_displacements(sim->nasch, jam_sim_step_of(sim), sim->disp, all);
    else
        jam_model_displacements(&sim->model, src, sim->disp, all);
    const struct jam_rule_desc *d = jam_rule_describe(sim->model.rule);
    int64_t sign = sim->model.dual && !d->self_dual ? -1 : 1;
    for (size_t i = 0; i < count; i++)
        sim->signed_moves[i] = sign * (int64_t)sim->disp[first + i];
    return JAM_OK;
}

enum jam_status jam_sim_frame(jam_sim *sim, unsigned flags, struct jam_frame *frame)
{
    return sim->lattice->frame(sim, flags, frame);
}

enum jam_status jam_sim_frame_1d(jam_sim *sim, unsigned flags, struct jam_frame *frame)
{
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
        enum jam_status st = sim->lattice->moves(sim, &moves);
        if (st != JAM_OK)
            return st;
    }
    *frame = (struct jam_frame){
        .t = sim->start + sim->t, .model = &sim->model, .sites = sim->n, .rows = 1,
        .stride = jam_ring_word_count(view), .occupied = jam_ring_words(view),
        .moving = (flags & JAM_FRAME_MOVING) ? jam_sim_moving(sim) : NULL, .tracers = tracers,
        .tracer_count = sim->tracers, .periodic = sim->lattice->periodic,
        .moves = (flags & JAM_FRAME_MOVES) ? sim->signed_moves : NULL, .move_count = moves,
    };
    return JAM_OK;
}

bool jam_sim_splits(const jam_sim *sim)
{
    return sim->lattice->splits && sim->lattice->splits(sim);
}

enum jam_status jam_sim_jump_to(jam_sim *sim, uint64_t steps, const jam_ring *ring)
{
    if (!jam_sim_splits(sim) || jam_ring_sites(ring) != sim->n ||
        steps > UINT64_MAX - sim->t)
        return JAM_EINVAL;
    return sim->lattice->jump_to(sim, steps, ring);
}

enum jam_status jam_sim_step(jam_sim *sim, uint64_t steps)
{
    if (sim->lattice->advance && steps > 1) {
        bool done = false;
        enum jam_status st = sim->lattice->advance(sim, steps, &done);
        if (done || st != JAM_OK)
            return st;
    }
    for (uint64_t i = 0; i < steps; i++) {
        enum jam_status st = sim->lattice->step(sim);
        if (st != JAM_OK)
            return st;
    }
    return JAM_OK;
}
