/*
 * The simulation behind print, stats and diagram: a ring stepped in place,
 * or the unbounded line's exact window copied out of its light-cone buffer
 * at every step.  Tagged particles (Proposition var-pr-unb) are followed on
 * the line by the rule itself: a slow particle moves iff the site ahead is
 * empty (the dual's iff the site behind is).
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static size_t window_offset(const struct cli_sim *sim)
{
    return (size_t)(sim->run->first - jam_line_origin(sim->line));
}

int cli_sim_open(struct cli_sim *sim, const struct cli_run *run, const int64_t *tags)
{
    *sim = (struct cli_sim){ .run = run };
    size_t n = (size_t)run->sites;
    if (run->road) {
        char why[256];
        enum jam_status st;
        sim->road = jam_road_from_spec(run->init_text, run->sites, run->rows, &st, why,
                                       sizeof why);
        if (!sim->road)
            return cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "--init", "%s", why);
        size_t words = (size_t)run->rows * jam_road_stride(sim->road);
        sim->road_next = jam_road_create(n, (size_t)run->rows);
        sim->moves.forward = calloc(words, sizeof(uint64_t));
        sim->moves.left = calloc(words, sizeof(uint64_t));
        sim->moves.right = calloc(words, sizeof(uint64_t));
        sim->moving = calloc(words, sizeof(uint64_t));
        if (!sim->road_next || !sim->moves.forward || !sim->moves.left || !sim->moves.right ||
            !sim->moving)
            goto oom;
        return CLI_OK;
    }
    sim->moving = calloc((n + 63) / 64, sizeof *sim->moving);
    if (!sim->moving)
        goto oom;
    for (size_t i = 0; i < run->tracers; i++)
        sim->tracer[i] = (struct jam_tracer){ run->tracer_dir[i], run->tracer_start[i], 0, 0 };
    if (!run->line) {
        sim->cur = cli_run_initial(run);
        sim->next = jam_ring_create(n);
        if (!sim->cur || !sim->next)
            goto oom;
        /* --start: the configuration at step T0, computed at once. */
        if (run->start && jam_model_advance(&run->model, sim->cur, run->start) != JAM_OK)
            goto oom;
        size_t m = jam_ring_count(sim->cur);
        if (run->tracers && m < 2) {
            cli_sim_close(sim);
            return cli_fail(CLI_USAGE, "--tracer", "a tracer needs at least two particles "
                            "on the ring (m=%zu)", m);
        }
        return CLI_OK;
    }
    struct jam_line_options lo = { run->first, run->last, run->steps, run->reach };
    sim->line = jam_line_create(&run->model, &run->init, &lo);
    sim->view = jam_ring_create(n);
    if (!sim->line || !sim->view)
        goto oom;
    sim->moving_line = calloc(jam_ring_word_count(jam_line_buffer(sim->line)),
                              sizeof *sim->moving_line);
    if (!sim->moving_line)
        goto oom;
    jam_ring_copy_range(sim->view, jam_line_buffer(sim->line), window_offset(sim));
    if (tags) {
        sim->tagged = true;
        sim->tag[0] = tags[0];
        sim->tag[1] = tags[1];
        for (int i = 0; i < 2; i++)
            if (!jam_init_site(&run->init, tags[i])) {
                cli_sim_close(sim);
                return cli_fail(CLI_USAGE, "--tag", "site %lld holds no particle at t=0",
                                (long long)tags[i]);
            }
    }
    return CLI_OK;
oom:
    cli_sim_close(sim);
    return cli_fail(CLI_FAILED, "simulation", "out of memory");
}

const jam_ring *cli_sim_view(const struct cli_sim *sim)
{
    return sim->line ? sim->view : sim->cur;
}

const uint64_t *cli_sim_moving(struct cli_sim *sim)
{
    if (!sim->line) {
        jam_model_moving(&sim->run->model, sim->cur, sim->moving);
        return sim->moving;
    }
    /* The moving mask needs the window's true neighbours: take it on the
     * whole buffer and copy the window's part. */
    const jam_ring *buf = jam_line_buffer(sim->line);
    jam_model_moving(&sim->run->model, buf, sim->moving_line);
    size_t first = window_offset(sim), shift = first & 63, base = first >> 6;
    size_t words = jam_ring_word_count(sim->view), all = jam_ring_word_count(buf);
    for (size_t i = 0; i < words; i++) {
        uint64_t lo = sim->moving_line[base + i] >> shift;
        uint64_t hi = shift && base + i + 1 < all ? sim->moving_line[base + i + 1] << (64 - shift)
                                                  : 0;
        sim->moving[i] = lo | hi;
    }
    size_t n = jam_ring_sites(sim->view);
    if (n % 64)
        sim->moving[words - 1] &= ((uint64_t)1 << (n % 64)) - 1;
    return sim->moving;
}

static int observe_line(const struct cli_sim *sim, size_t first, size_t count,
                        struct jam_observables *obs)
{
    enum jam_status st = jam_observe_segment(&sim->run->model, jam_line_buffer(sim->line),
                                             first, count, obs);
    if (st == JAM_ELIMIT)
        return cli_fail(CLI_FAILED, "speedy",
                        "no particle within %d sites ahead of the window at t=%llu; "
                        "the speedy model needs one", JAM_LINE_LOOKAHEAD,
                        (unsigned long long)sim->t);
    return st == JAM_OK ? CLI_OK : cli_fail(CLI_FAILED, "observe", "%s", jam_strerror(st));
}

int cli_sim_observe(const struct cli_sim *sim, struct jam_observables *obs)
{
    if (!sim->line) {
        jam_observe(&sim->run->model, sim->cur, obs);
        return CLI_OK;
    }
    return observe_line(sim, window_offset(sim), (size_t)sim->run->sites, obs);
}

int cli_sim_observe_tags(const struct cli_sim *sim, struct jam_observables *obs)
{
    /* X between x' and x'' - 1: the paper's V(X_{x'}^{x''}). */
    int64_t origin = jam_line_origin(sim->line);
    return observe_line(sim, (size_t)(sim->tag[0] - origin),
                        (size_t)(sim->tag[1] - sim->tag[0]), obs);
}

/* A tracer's jump on the line, found in the exact part of the buffer. */
static int line_jump(const struct cli_sim *sim, const struct jam_tracer *tr,
                     int64_t *jump)
{
    const jam_ring *buf = jam_line_buffer(sim->line);
    int64_t origin = jam_line_origin(sim->line);
    size_t lo, hi, y = (size_t)(tr->y - origin), p;
    jam_line_exact(sim->line, &lo, &hi);
    if (tr->y - origin < (int64_t)lo || tr->y - origin > (int64_t)hi)
        p = SIZE_MAX;
    else if (tr->dir == JAM_FORWARD)
        p = y < hi ? jam_ring_next_set(buf, y + 1) : SIZE_MAX;
    else
        p = y > lo ? jam_ring_prev_set(buf, y - 1) : SIZE_MAX;
    if (p == SIZE_MAX || p < lo || p > hi)
        return cli_fail(CLI_FAILED, "--tracer",
                        "at t=%llu the tracer at site %lld finds no particle in the "
                        "computed part of the line; widen --window",
                        (unsigned long long)sim->t, (long long)tr->y);
    *jump = (int64_t)p - (int64_t)y;
    return CLI_OK;
}

int cli_sim_tracers(struct cli_sim *sim, const struct jam_frame_tracer **out)
{
    const struct cli_run *run = sim->run;
    *out = sim->frame_tracer;
    if (sim->jumps_known)
        return CLI_OK;
    for (size_t i = 0; i < run->tracers; i++) {
        const struct jam_tracer *tr = &sim->tracer[i];
        int64_t jump = 0;
        if (!sim->line)
            jump = jam_tracer_jump_ring(sim->cur, (size_t)tr->y, tr->dir);
        else if (line_jump(sim, tr, &jump) != CLI_OK)
            return CLI_FAILED;
        sim->frame_tracer[i] = (struct jam_frame_tracer){
            .y = tr->y - (sim->line ? run->first : 0), .jump = jump };
    }
    sim->jumps_known = true;
    return CLI_OK;
}

const struct jam_road_moves *cli_sim_road_moves(struct cli_sim *sim)
{
    if (!sim->road_stepped) {
        jam_road_step(&sim->run->road_rules, sim->road, sim->road_next, &sim->moves);
        sim->road_stepped = true;
    }
    return &sim->moves;
}

void cli_sim_share_steps(struct cli_sim *sim)
{
    /* Measured (bench): two threads 1.8x one at 2^20 sites, 1.95x at 2^24. */
    if (!sim->line && !sim->road && !sim->stepper && sim->run->sites >= UINT64_C(1) << 20 &&
        sim->run->threads != 1 && sysconf(_SC_NPROCESSORS_ONLN) >= 2)
        sim->stepper = jam_stepper_create(&sim->run->model, 2);
}

int cli_sim_step(struct cli_sim *sim)
{
    if (sim->road) {
        cli_sim_road_moves(sim);
        jam_road *tmp = sim->road;
        sim->road = sim->road_next;
        sim->road_next = tmp;
        sim->road_stepped = false;
        sim->t++;
        return CLI_OK;
    }
    const struct jam_frame_tracer *ft;
    if (sim->run->tracers && cli_sim_tracers(sim, &ft) != CLI_OK)
        return CLI_FAILED;
    for (size_t i = 0; i < sim->run->tracers; i++) {
        struct jam_tracer *tr = &sim->tracer[i];
        int64_t jump = sim->frame_tracer[i].jump;
        tr->y += jump;
        if (!sim->line)
            tr->y = (tr->y % (int64_t)sim->run->sites + (int64_t)sim->run->sites) %
                    (int64_t)sim->run->sites;
        tr->s += jump;
        tr->t++;
    }
    sim->jumps_known = false;
    sim->t++;
    if (!sim->line) {
        if (sim->stepper)
            jam_stepper_step(sim->stepper, sim->cur, sim->next);
        else
            jam_model_step(&sim->run->model, sim->cur, sim->next);
        jam_ring *tmp = sim->cur;
        sim->cur = sim->next;
        sim->next = tmp;
        return CLI_OK;
    }
    if (sim->tagged) {
        const jam_ring *buf = jam_line_buffer(sim->line);
        int64_t origin = jam_line_origin(sim->line);
        int dir = sim->run->model.dual ? -1 : 1;
        for (int i = 0; i < 2; i++)
            if (!jam_ring_get(buf, (size_t)(sim->tag[i] + dir - origin)))
                sim->tag[i] += dir;
    }
    jam_line_step(sim->line);
    jam_ring_copy_range(sim->view, jam_line_buffer(sim->line), window_offset(sim));
    return CLI_OK;
}

void cli_sim_close(struct cli_sim *sim)
{
    jam_stepper_destroy(sim->stepper);
    jam_road_destroy(sim->road);
    jam_road_destroy(sim->road_next);
    free(sim->moves.forward);
    free(sim->moves.left);
    free(sim->moves.right);
    jam_ring_destroy(sim->cur);
    jam_ring_destroy(sim->next);
    jam_line_destroy(sim->line);
    jam_ring_destroy(sim->view);
    free(sim->moving);
    free(sim->moving_line);
    memset(sim, 0, sizeof *sim);
}
