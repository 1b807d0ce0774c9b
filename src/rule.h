/*
 * The rule table: everything jamscope does with a one-lane model, as one
 * const entry per model, defined in the model's own file (slow.c,
 * speedy.c) and indexed once (model.c).  Code outside a model's file
 * reads the entry; it never switches on the rule.  Not installed.
 *
 * Adding a model: a file with its kernels and its `jam_rule_<name>` entry,
 * a value of enum jam_rule and the entry in model.c's table, its oracle in
 * tests/oracle.c and its tests.
 */
#ifndef JAM_RULE_H
#define JAM_RULE_H

#include "ring_internal.h"

struct jam_rule_ops {
    struct jam_rule_desc desc;
    /* dst = T src (T* with `dual`) on words first..end-1 (for threads);
     * the words read around them are src's. */
    void (*step_words)(const jam_ring *src, jam_ring *dst, bool dual, size_t first, size_t end);
    /* dst = T^steps src on words first..end-1, 1 <= steps <= JAM_PASS_STEPS. */
    void (*advance_words)(const jam_ring *src, jam_ring *dst, bool dual, unsigned steps,
                          size_t first, size_t end);
    /* T^t in place, exactly, in O(N) whatever t. */
    enum jam_status (*jump)(jam_ring *ring, bool dual, uint64_t t);
    /* Each particle's displacement in the next step (site order). */
    void (*displacements)(const jam_ring *ring, bool dual, uint64_t *disp, size_t count);
    /* Whether a pass of several steps pays only past the caches (else one
     * step a pass below 2^22 sites: measured, model.c). */
    bool passes_in_cache;
};

extern const struct jam_rule_ops jam_rule_slow;
extern const struct jam_rule_ops jam_rule_speedy;

/* The entry of a model (model.c). */
const struct jam_rule_ops *jam_rule_ops_of(enum jam_rule rule);

/* Whether the model's dual moves its particles backwards (-x): a dual that
 * is not the map itself. */
static inline bool jam_rule_moves_back(const struct jam_model *model)
{
    return model->dual && !jam_rule_ops_of(model->rule)->desc.self_dual;
}

#endif
