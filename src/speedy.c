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
#include "ring_internal.h"

void jam_speedy_step_words(const struct jam_ring *src, struct jam_ring *dst, size_t first,
                           size_t end)
{
    for (size_t i = first; i < end; i++)
        dst->w[i] = ring_right_word(src, i);
}

void jam_speedy_step(const struct jam_ring *src, struct jam_ring *dst)
{
    jam_speedy_step_words(src, dst, 0, src->words);
}

void jam_speedy_displacements(const struct jam_ring *r, uint64_t *disp,
                          size_t count)
{
    if (count == 0)
        return;
    size_t first = jam_ring_next_set(r, 0);
    size_t prev = first;
    size_t k = 0;
    for (size_t p = jam_ring_next_set(r, first + 1); p < r->sites && k + 1 < count;
         p = jam_ring_next_set(r, p + 1)) {
        disp[k++] = p - prev - 1;
        prev = p;
    }
    /* The last particle's gap wraps round to the first one. */
    disp[k] = first + r->sites - prev - 1;
}
