/*
 * The ring's layout, shared by the core's kernels (not a public header).
 * Site x is bit x % 64 of words[x / 64]; the `words` words hold N sites and
 * every bit at or past N is zero, so popcounts and comparisons can work on
 * whole words.
 */
#ifndef JAM_RING_INTERNAL_H
#define JAM_RING_INTERNAL_H

#include "jamscope.h"

struct jam_ring {
    size_t sites;      /* N */
    size_t words;      /* ceil(N / 64) */
    uint64_t last_mask; /* valid bits of words[words - 1] */
    uint64_t *w;
};

/* Bit `x` of the ring. */
static inline bool ring_bit(const struct jam_ring *r, size_t x)
{
    return (r->w[x >> 6] >> (x & 63)) & 1u;
}

/*
 * The configuration seen one site back and one site ahead, as words:
 * bit b of left_word(i) is X(64i + b - 1) and of right_word(i) is
 * X(64i + b + 1), with the periodic wrap at N.  Bits past N are zero in
 * left_word and right_word alike.
 */
static inline uint64_t ring_left_word(const struct jam_ring *r, size_t i)
{
    uint64_t carry = i ? r->w[i - 1] >> 63 : (uint64_t)ring_bit(r, r->sites - 1);
    uint64_t word = (r->w[i] << 1) | carry;
    return i == r->words - 1 ? word & r->last_mask : word;
}

static inline uint64_t ring_right_word(const struct jam_ring *r, size_t i)
{
    uint64_t next = i + 1 < r->words
                        ? r->w[i + 1] << 63
                        : (r->w[0] & 1) << ((r->sites - 1) & 63);
    return (r->w[i] >> 1) | next;
}

/* The kernels behind jam_model_step and jam_model_displacements. */
void jam_slow_step(const struct jam_ring *src, struct jam_ring *dst, bool dual);
void jam_slow_displacements(const struct jam_ring *r, bool dual, uint64_t *disp,
                        size_t count);
void jam_speedy_step(const struct jam_ring *src, struct jam_ring *dst);
/* The same, for the output words [first, end) only (threads split a step). */
void jam_slow_step_words(const struct jam_ring *src, struct jam_ring *dst, bool dual,
                         size_t first, size_t end);
void jam_speedy_step_words(const struct jam_ring *src, struct jam_ring *dst, size_t first,
                           size_t end);
void jam_speedy_displacements(const struct jam_ring *r, uint64_t *disp,
                          size_t count);

/* p/q in lowest terms (0/1 for p = 0). */
void jam_fraction_reduce(uint64_t p, uint64_t q, uint64_t *num, uint64_t *den);

#endif
