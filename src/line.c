/*
 * The unbounded line (sections 3 and 4): a window of Z computed exactly
 * from the light cone of its initial sites, in a ring buffer.
 *
 * Slow rule and dual: after s steps, buffer sites s .. L-1-s are exact
 * (the wrap's error moves in one site a step from each end).  The buffer
 * holds first - steps - reach .. last + steps + reach, so the window and
 * `reach` sites round it stay exact through every step.
 *
 * Speedy: T shifts the whole configuration one site left, which on the
 * buffer is the ring step itself; what wraps in at the right end is wrong,
 * one more site a step.  The buffer holds first - reach .. last + steps +
 * reach + lookahead, so the window, its reach and the lookahead (where the
 * next particle ahead is found) stay exact.
 */
#include <stdlib.h>

#include "jamscope_private.h"
#include "rule.h"

struct jam_line {
    struct jam_model model;
    jam_ring *cur, *next;
    int64_t origin;     /* line site of buffer site 0 */
    uint64_t t, steps;
};

enum jam_status jam_line_sites(const struct jam_model *model,
                               const struct jam_line_options *o, uint64_t *sites)
{
    if (o->last < o->first)
        return JAM_EINVAL;
    uint64_t width = (uint64_t)(o->last - o->first) + 1, total, extra;
    /* A rule of radius r: its cone grows r sites a step each side; a
     * whole-gap rule (speedy) shifts left and needs the lookahead. */
    const struct jam_rule_desc *d = &jam_rule_ops_of(model->rule)->desc;
    bool shift = d->whole_gap;
    uint64_t cone;
    if (__builtin_mul_overflow(o->steps, shift ? 1 : d->radius, &cone) ||
        __builtin_add_overflow(cone, o->reach, &extra) ||
        __builtin_mul_overflow(extra, shift ? 1 : 2, &extra) ||
        __builtin_add_overflow(extra, shift ? o->reach + JAM_LINE_LOOKAHEAD : 0,
                               &extra) ||
        __builtin_add_overflow(width, extra, &total) || total > JAM_RING_MAX_SITES)
        return JAM_ERANGE;
    *sites = total;
    return JAM_OK;
}

jam_line *jam_line_new(const struct jam_model *model,
                          const struct jam_init_spec *spec,
                          const struct jam_line_options *o)
{
    uint64_t sites;
    if (jam_line_sites(model, o, &sites) != JAM_OK || !jam_init_on_line(spec))
        return NULL;
    jam_line *line = calloc(1, sizeof *line);
    if (!line)
        return NULL;
    line->model = *model;
    line->steps = o->steps;
    line->cur = jam_ring_new((size_t)sites);
    line->next = jam_ring_new((size_t)sites);
    if (!line->cur || !line->next) {
        jam_line_destroy(line);
        return NULL;
    }
    const struct jam_rule_desc *d = &jam_rule_ops_of(model->rule)->desc;
    uint64_t left = o->reach + (d->whole_gap ? 0 : o->steps * d->radius);
    line->origin = o->first - (int64_t)left;
    jam_init_fill_line(spec, line->origin, line->cur);
    return line;
}

void jam_line_destroy(jam_line *line)
{
    if (!line)
        return;
    jam_ring_destroy(line->cur);
    jam_ring_destroy(line->next);
    free(line);
}

void jam_line_step(jam_line *line)
{
    if (line->t >= line->steps)
        return;
    /* A rule of radius r: only the sites still exact after this step,
     * [r (t + 1), n - 1 - r (t + 1)], are worth computing (the rest is
     * outside the cone the remaining steps read), which halves the work
     * over a run. */
    size_t n = line->cur->sites, t = (size_t)line->t;
    const struct jam_rule_ops *ops = jam_rule_ops_of(line->model.rule);
    size_t edge = (size_t)ops->desc.radius * (t + 1);
    if (!ops->desc.whole_gap && n >= 2 * edge + 1) {
        size_t first = edge / 64, end = (n - 1 - edge) / 64 + 1;
        ops->step_words(line->cur, line->next, line->model.dual, first, end);
    } else {
        jam_model_step(&line->model, line->cur, line->next);
    }
    jam_ring *tmp = line->cur;
    line->cur = line->next;
    line->next = tmp;
    line->t++;
}

uint64_t jam_line_time(const jam_line *line) { return line->t; }
bool jam_line_put(jam_line *line, int64_t x, bool occupied)
{
    int64_t i = x - line->origin;
    if (line->t || i < 0 || (uint64_t)i >= jam_ring_sites(line->cur))
        return false;
    jam_ring_set(line->cur, (size_t)i, occupied);
    return true;
}

const jam_ring *jam_line_buffer(const jam_line *line) { return line->cur; }
int64_t jam_line_origin(const jam_line *line) { return line->origin; }

void jam_line_exact(const jam_line *line, size_t *lo, size_t *hi)
{
    /* The wrap's error enters one site a step: from both ends for the slow
     * rule, from the right end only for the speedy shift. */
    size_t n = jam_ring_sites(line->cur), t = (size_t)line->t;
    *lo = jam_rule_ops_of(line->model.rule)->desc.whole_gap ? 0 : t;
    *hi = n - 1 - t;
}

enum jam_status jam_line_create(const struct jam_model *model, const struct jam_init_spec *spec,
                                const struct jam_line_options *options, jam_line **line)
{
    uint64_t sites;
    *line = NULL;
    if (!jam_init_on_line(spec) || options->last < options->first)
        return JAM_EINVAL;
    if (jam_line_sites(model, options, &sites) != JAM_OK)
        return JAM_ERANGE;
    *line = jam_line_new(model, spec, options);
    return *line ? JAM_OK : JAM_ENOMEM;
}

enum jam_status jam_line_start_at(jam_line *line, const struct jam_init_spec *spec, uint64_t t0,
                                  char *why, size_t why_len)
{
    if (line->t)
        return JAM_EINVAL;
    return jam_line_fill_at(&line->model, spec, line->origin, t0, line->cur, why, why_len);
}
