/*
 * The model with speedy particles (section 4): each particle moves forward
 * over all the empty sites in front of it, to the site just behind the next
 * particle; a configuration without particles or without empty sites stays.
 *
 * Particle i (in site order, cyclically) goes to p(i+1) - 1, so the new set
 * of occupied sites is { p - 1 : p occupied }: the configuration as a whole
 * rotates one site backwards while every particle moves forwards by its gap
 * p(i+1) - p(i) - 1.  The step is therefore a one-site rotation of the
 * words, and the particle moves come from a walk over the set bits
 * (count-trailing-zeros), O(N/64 + m), never a scan per particle.
 *
 * Rotation commutes with complementing, so T*Y = (T Y*)* = T Y: the dual is
 * the map itself (Theorem 1D-speedy-th), and empty places move forwards too.
 */
#include <string.h>

#include "isa.h"
#include "rule.h"

void jam_speedy_step_words(const struct jam_ring *src, struct jam_ring *dst, size_t first,
                           size_t end)
{
    jam_speedy_advance_words(src, dst, 1, first, end);
}

/* d[i] = the 64 sites from bit k of s[i] on, 0 < k < 64. */
JAM_KERNEL_BODY shift_body(const uint64_t *restrict s, uint64_t *restrict d, unsigned k,
                           size_t first, size_t end)
{
    for (size_t i = first; i < end; i++)
        d[i] = (s[i] >> k) | (s[i + 1] << (64 - k));
}
JAM_ISA_VARIANTS(shift, (const uint64_t *restrict s, uint64_t *restrict d, unsigned k,
                         size_t first, size_t end),
                 (s, d, k, first, end))

void jam_speedy_advance_words(const struct jam_ring *src, struct jam_ring *dst,
                              unsigned steps, size_t first, size_t end)
{
    /* T^k moves every site k places back: output word i holds the 64
     * sites from 64 i + k on. */
    const size_t full = src->sites >> 6;
    const unsigned k = steps & 63;
    const size_t skip = steps >> 6;
    size_t i = first;
    if (k && first + skip + 1 < full) {
        size_t stop = full - skip - 1 < end ? full - skip - 1 : end;
        shift(src->w + skip, dst->w, k, first, stop);
        i = stop;
    }
    for (; i < end; i++)
        dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps);
    if (end == src->words)
        dst->w[src->words - 1] &= src->last_mask;
}

void jam_speedy_displacements(const struct jam_ring *r, uint64_t *disp,
                          size_t count)
{
    /* Particle k's move is the gap to particle k + 1: one walk over the
     * set bits, word by word. */
    if (count == 0)
        return;
    size_t k = 0, first = r->sites, prev = r->sites;
    for (size_t i = 0; i < r->words; i++)
        for (uint64_t w = r->w[i]; w; w &= w - 1) {
            size_t p = 64 * i + (size_t)__builtin_ctzll(w);
            if (first == r->sites) {
                first = p;
            } else {
                if (k + 1 >= count)
                    goto last;
                disp[k++] = p - prev - 1;
            }
            prev = p;
        }
last:
    /* The last particle's gap wraps round to the first one. */
    disp[k] = first + r->sites - prev - 1;
}

/* T^t: a rotation by t sites backwards (particle i to p(i+1) - 1 each step). */
static enum jam_status speedy_jump(jam_ring *ring, bool dual, uint64_t t)
{
    (void)dual; /* self-dual */
    const size_t n = ring->sites;
    jam_ring *copy = jam_ring_new(n);
    if (!copy)
        return JAM_ENOMEM;
    jam_ring_copy(copy, ring);
    size_t r = (size_t)(t % n);
    memset(ring->w, 0, ring->words * sizeof *ring->w);
    for (size_t x = 0; x < n; x++)
        if (ring_bit(copy, x)) {
            size_t y = x >= r ? x - r : x + n - r;
            ring->w[y >> 6] |= UINT64_C(1) << (y & 63);
        }
    jam_ring_destroy(copy);
    return JAM_OK;
}

static void speedy_step_words(const jam_ring *src, jam_ring *dst, bool dual, size_t first,
                              size_t end)
{
    (void)dual;
    jam_speedy_step_words(src, dst, first, end);
}

static void speedy_advance_words(const jam_ring *src, jam_ring *dst, bool dual, unsigned steps,
                                 size_t first, size_t end)
{
    (void)dual;
    jam_speedy_advance_words(src, dst, steps, first, end);
}

static void speedy_displacements(const jam_ring *r, bool dual, uint64_t *disp, size_t count)
{
    (void)dual;
    jam_speedy_displacements(r, disp, count);
}

const struct jam_rule_ops jam_rule_speedy = {
    .desc = { .name = "speedy", .radius = 0, .whole_gap = true, .self_dual = true,
              .capped = false, .prediction = "1/rho - 1", .tracer_theorem = false,
              .regime = JAM_REGIME_ROTATION },
    .step_words = speedy_step_words,
    .advance_words = speedy_advance_words,
    .jump = speedy_jump,
    .displacements = speedy_displacements,
    .passes_in_cache = true,
};
