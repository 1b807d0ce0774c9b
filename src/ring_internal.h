/*
 * The ring's layout, shared by the core's kernels (not a public header).
 * Site x is bit x % 64 of words[x / 64]; the `words` words hold N sites and
 * every bit at or past N is zero, so popcounts and comparisons can work on
 * whole words.
 */
#ifndef JAM_RING_INTERNAL_H
#define JAM_RING_INTERNAL_H

#include "jamscope.h"
#include "jamscope_private.h"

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

/* `count` (1..64) sites from site s on, s + count <= N: no wrap. */
static inline uint64_t ring_sites_straight(const struct jam_ring *r, size_t s, unsigned count)
{
    size_t i = s >> 6;
    unsigned k = (unsigned)(s & 63);
    uint64_t w = r->w[i] >> k;
    if (k && i + 1 < r->words)
        w |= r->w[i + 1] << (64 - k);
    return count == 64 ? w : w & ((UINT64_C(1) << count) - 1);
}

/* 64 sites of the ring from site `start` (any integer, taken mod N). */
static inline uint64_t ring_sites_word(const struct jam_ring *r, int64_t start)
{
    const int64_t n = (int64_t)r->sites;
    int64_t s = start % n;
    if (s < 0)
        s += n;
    if (s + 64 <= n)
        return ring_sites_straight(r, (size_t)s, 64);
    /* Across the wrap: the sites up to N - 1, then those from 0 on. */
    unsigned head = (unsigned)(n - s);
    if (n >= 64)
        return ring_sites_straight(r, (size_t)s, head) |
               ring_sites_straight(r, 0, 64 - head) << head;
    uint64_t w = 0;
    for (unsigned b = 0; b < 64; b++) {
        w |= (uint64_t)ring_bit(r, (size_t)s) << b;
        if (++s == n)
            s = 0;
    }
    return w;
}

/* Rule 184 on 64 sites at once: a particle arrives from the left into an
 * empty site, or stays blocked by the one on its right. */
static inline uint64_t rule184(uint64_t left, uint64_t self, uint64_t right)
{
    return (left & ~self) | (self & right);
}

/* The kernels behind jam_model_displacements and jam_model_step (the
 * output words [first, end) only: threads split a step). */
void jam_slow_displacements(const struct jam_ring *r, bool dual, uint64_t *disp,
                        size_t count);
void jam_slow_step_words(const struct jam_ring *src, struct jam_ring *dst, bool dual,
                         size_t first, size_t end);
void jam_speedy_step_words(const struct jam_ring *src, struct jam_ring *dst, size_t first,
                           size_t end);
/* dst = T^steps src (or T*^steps) for the output words [first, end), in
 * one pass over the ring; steps <= JAM_PASS_STEPS.  The slow model's by
 * cache-sized blocks (blocked.c), the speedy one's a rotation. */
void jam_slow_advance_words(const struct jam_ring *src, struct jam_ring *dst, bool dual,
                            unsigned steps, size_t first, size_t end);
void jam_speedy_advance_words(const struct jam_ring *src, struct jam_ring *dst,
                              unsigned steps, size_t first, size_t end);
void jam_model_advance_words(const struct jam_model *model, const struct jam_ring *src,
                             struct jam_ring *dst, unsigned steps, size_t first, size_t end);
void jam_speedy_displacements(const struct jam_ring *r, uint64_t *disp,
                          size_t count);

/* p/q in lowest terms (0/1 for p = 0). */
enum jam_status jam_slow_jump(struct jam_ring *ring, bool dual, uint64_t t);

/* The dynamics' generator by words (nasch.c): the key of step t, and bit
 * j of the brake word: whether site x0 + j (x0 a multiple of 64) draws a
 * number below q. */
uint64_t jam_random_step_key(uint64_t seed, uint64_t t);
uint64_t jam_random_brake_word(uint64_t key, int64_t x0, uint32_t q);

/* NaSch's step of cars 0..count-1 of an ordered stretch that does not wrap
 * (the open road's), car i's leader at pos[i + 1] (pos[count] is read),
 * braking with q (q0 standing) drawn from step key `key` at each car's
 * site: the ring's kernel (AVX-512 where there is one).  The sites moved
 * in all; *movers the cars that moved. */
uint64_t jam_nasch_cars_open(uint64_t key, unsigned vmax, uint32_t q, uint32_t q0,
                             const uint64_t *pos, const uint8_t *v, size_t count,
                             uint64_t *pos_next, uint8_t *v_next, uint64_t *movers);

void jam_fraction_reduce(uint64_t p, uint64_t q, uint64_t *num, uint64_t *den);

#endif
