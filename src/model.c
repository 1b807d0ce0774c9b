/*
 * The rule table (rule.h), indexed once: names, steps, passes, jumps,
 * per-particle moves, moving masks and the paper's predicted velocities,
 * each read from the model's entry.
 */
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "isa.h"
#include "rule.h"

static const struct jam_rule_ops *const table[] = {
    [JAM_RULE_SLOW] = &jam_rule_slow,
    [JAM_RULE_SPEEDY] = &jam_rule_speedy,
};
#define RULES (sizeof table / sizeof table[0])

const struct jam_rule_ops *jam_rule_ops_of(enum jam_rule rule)
{
    return (unsigned)rule < RULES ? table[rule] : table[JAM_RULE_SLOW];
}

const struct jam_rule_desc *jam_rule_describe(enum jam_rule rule)
{
    return (unsigned)rule < RULES ? &table[rule]->desc : NULL;
}

const char *jam_rule_name(enum jam_rule rule)
{
    return (unsigned)rule < RULES ? table[rule]->desc.name : NULL;
}

enum jam_status jam_rule_from_name(const char *name, enum jam_rule *rule)
{
    for (unsigned i = 0; i < RULES; i++) {
        if (strcmp(name, table[i]->desc.name) == 0) {
            *rule = (enum jam_rule)i;
            return JAM_OK;
        }
    }
    return JAM_EINVAL;
}

/* The models by name: the rules' entries, then what is not one rule. */
static const struct {
    const char *name; /* NULL: the rule's own */
    struct jam_model_entry entry;
} models[JAM_MODEL_KINDS] = {
    [JAM_MODEL_SLOW] = { NULL, { .has_rule = true, .rule = JAM_RULE_SLOW } },
    [JAM_MODEL_SPEEDY] = { NULL, { .has_rule = true, .rule = JAM_RULE_SPEEDY } },
    [JAM_MODEL_ROAD2D] = { "road2d", { .road = true } },
    [JAM_MODEL_NASCH] = { "nasch", { .random = true } },
};

const struct jam_model_entry *jam_model_entry_of(enum jam_model_kind kind)
{
    return (unsigned)kind < JAM_MODEL_KINDS ? &models[kind].entry : NULL;
}

const char *jam_model_kind_name(enum jam_model_kind kind)
{
    if ((unsigned)kind >= JAM_MODEL_KINDS)
        return NULL;
    return models[kind].name ? models[kind].name : jam_rule_name(models[kind].entry.rule);
}

enum jam_status jam_model_kind_from_name(const char *name, enum jam_model_kind *kind)
{
    for (unsigned i = 0; name && i < JAM_MODEL_KINDS; i++)
        if (strcmp(name, jam_model_kind_name((enum jam_model_kind)i)) == 0) {
            *kind = (enum jam_model_kind)i;
            return JAM_OK;
        }
    return JAM_EINVAL;
}

static char kind_list[128];

static void make_kind_list(void)
{
    size_t at = 0;
    for (unsigned i = 0; i < JAM_MODEL_KINDS; i++) {
        const char *sep = i == 0 ? "" : i + 1 == JAM_MODEL_KINDS ? " or " : ", ";
        int n = snprintf(kind_list + at, sizeof kind_list - at, "%s%s", sep,
                         jam_model_kind_name((enum jam_model_kind)i));
        at += n > 0 && (size_t)n < sizeof kind_list - at ? (size_t)n : 0;
    }
}

const char *jam_model_kind_list(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, make_kind_list);
    return kind_list;
}

void jam_model_step(const struct jam_model *model, const jam_ring *src,
                    jam_ring *dst)
{
    jam_rule_ops_of(model->rule)->step_words(src, dst, model->dual, 0, src->words);
}

void jam_model_advance_words(const struct jam_model *model, const jam_ring *src,
                             jam_ring *dst, unsigned steps, size_t first, size_t end)
{
    jam_rule_ops_of(model->rule)->advance_words(src, dst, model->dual, steps, first, end);
}

void jam_model_advance_pass(const struct jam_model *model, const jam_ring *src,
                            jam_ring *dst, unsigned steps)
{
    if (steps == 1)
        jam_model_step(model, src, dst);
    else
        jam_model_advance_words(model, src, dst, steps, 0, src->words);
}

/* Measured: the jump costs 30 to 60 ns a site, a step 0.0025 to 0.01 ns
 * (Zen 5 with AVX-512, Zen 1): the jump wins from a few thousand steps. */
#define JUMP_FROM_STEPS 8192
#define PASS_FROM_SITES ((size_t)1 << 22)

enum jam_status jam_model_advance(const struct jam_model *model, jam_ring *ring,
                                  uint64_t steps)
{
    if (steps == 0)
        return JAM_OK;
    /* Past a few thousand steps the exact jump (O(N) for any count) beats
     * stepping (O(N) each); without its scratch memory, step. */
    if (steps >= JUMP_FROM_STEPS && jam_model_jump(model, ring, steps) == JAM_OK)
        return JAM_OK;
    jam_ring *scratch = jam_ring_new(ring->sites);
    if (!scratch)
        return JAM_ENOMEM;
    /* Swap the word arrays, not the rings, so `ring` keeps its identity.
     * Rings in the caches step faster one step a pass (measured: 0.93x at
     * 2^20 sites for 64 steps a pass, 1.2x at 2^24, 2.4x at 2^28). */
    unsigned most = !jam_rule_ops_of(model->rule)->passes_in_cache &&
                            ring->sites < PASS_FROM_SITES
                        ? 1 : JAM_PASS_STEPS;
    for (uint64_t t = 0; t < steps;) {
        unsigned k = steps - t < most ? (unsigned)(steps - t) : most;
        jam_model_advance_pass(model, ring, scratch, k);
        t += k;
        uint64_t *w = ring->w;
        ring->w = scratch->w;
        scratch->w = w;
    }
    jam_ring_destroy(scratch);
    return JAM_OK;
}

void jam_model_displacements(const struct jam_model *model,
                             const jam_ring *ring, uint64_t *disp,
                             size_t count)
{
    jam_rule_ops_of(model->rule)->displacements(ring, model->dual, disp, count);
}

void jam_model_predicted_velocity(const struct jam_model *model, uint64_t n,
                                  uint64_t m, uint64_t *num, uint64_t *den)
{
    uint64_t p = 0, q = 1;
    if (m > 0 && m < n) {
        /* N/m - 1 = (N - m)/m, capped at 1 for the slow model (its dual
         * obeys the same law with m counting the dual's particles). */
        p = n - m;
        q = m;
        if (jam_rule_ops_of(model->rule)->desc.capped && p > q)
            p = q = 1;
    }
    jam_fraction_reduce(p, q, num, den);
}

double jam_model_predicted_velocity_at(const struct jam_model *model, double rho)
{
    if (!(rho > 0) || rho >= 1)
        return 0;
    double v = 1 / rho - 1;
    return jam_rule_ops_of(model->rule)->desc.capped && v > 1 ? 1 : v;
}

/* The particles whose target site (ahead; behind for the slow dual) is
 * empty, a word at a time from the word and its neighbour: the interior
 * without the ring's wrap, vectorised, the two end words through it. */
JAM_KERNEL_BODY moving_interior_body(const uint64_t *restrict w, uint64_t *restrict out,
                                     size_t words, bool back)
{
    if (back)
        for (size_t i = 1; i + 1 < words; i++)
            out[i] = w[i] & ~((w[i] << 1) | (w[i - 1] >> 63));
    else
        for (size_t i = 1; i + 1 < words; i++)
            out[i] = w[i] & ~((w[i] >> 1) | (w[i + 1] << 63));
}
JAM_ISA_VARIANTS(moving_interior, (const uint64_t *restrict w, uint64_t *restrict out,
                                   size_t words, bool back), (w, out, words, back))

void jam_model_moving(const struct jam_model *model, const jam_ring *ring,
                      uint64_t *out)
{
    /* Slow particles and speedy ones move iff the site ahead is empty; the
     * slow dual's iff the site behind is. */
    bool back = jam_rule_moves_back(model);
    moving_interior(ring->w, out, ring->words, back);
    const size_t ends[2] = { 0, ring->words - 1 };
    for (size_t e = 0; e < (ring->words > 1 ? 2u : 1u); e++) {
        size_t i = ends[e];
        out[i] = ring->w[i] & ~(back ? ring_left_word(ring, i) : ring_right_word(ring, i));
    }
}
