/*
 * Many slow-model steps with nothing drawn in between, in one pass over
 * the ring (temporal blocking).
 *
 * Stepping a big ring one step at a time streams it through memory once a
 * step, so past the caches the step runs at the memory's speed, not the
 * processor's.  Instead the ring is cut into blocks of BLOCK_WORDS words;
 * each block is copied, with one word of its neighbours on either side,
 * into two small buffers that stay in the first-level cache, stepped there
 * up to 64 times, and its own words copied out.  A site's value after k
 * steps depends only on the k sites either side of it, so after k <= 64
 * steps the wrong guesses made at the buffer's two ends have spread over at
 * most 64 bits: they stay inside the two borrowed words, which are thrown
 * away.  Memory then sees two passes over the ring per 64 steps instead of
 * two per step.
 *
 * The buffer is a straight run of sites, site base + p at bit p, taken
 * modulo N: at the ring's ends (and whenever N is not a multiple of 64) the
 * words are gathered site by site across the wrap, so the run is the ring's
 * periodic lift and the rule on it is the rule on the ring.
 */
#include "isa.h"
#include "ring_internal.h"

/* 1024 words (8 KiB) a buffer: two of them and the copies in and out fit
 * Zen 1's 32 KiB first-level cache; the borrowed words cost 0.2%. */
#define BLOCK_WORDS 1024

JAM_KERNEL_BODY step_buffer_body(const uint64_t *restrict s, uint64_t *restrict d, size_t len)
{
    /* The two end words read a zero beyond the buffer: they are the
     * borrowed ones, whose values are never used. */
    d[0] = rule184(s[0] << 1, s[0], (s[0] >> 1) | (s[1] << 63));
    for (size_t i = 1; i + 1 < len; i++) {
        uint64_t x = s[i];
        d[i] = rule184((x << 1) | (s[i - 1] >> 63), x, (x >> 1) | (s[i + 1] << 63));
    }
    d[len - 1] = rule184((s[len - 1] << 1) | (s[len - 2] >> 63), s[len - 1], s[len - 1] >> 1);
}

JAM_ISA_VARIANTS(step_buffer, (const uint64_t *restrict s, uint64_t *restrict d, size_t len),
                 (s, d, len))

void jam_slow_advance_words(const struct jam_ring *src, struct jam_ring *dst, bool dual,
                            unsigned steps, size_t first, size_t end)
{
    _Alignas(64) uint64_t buf[2][BLOCK_WORDS + 16];
    const uint64_t inv = dual ? ~(uint64_t)0 : 0;
    const size_t full = src->sites >> 6; /* words with no site past N */
    for (size_t a = first; a < end; a += BLOCK_WORDS) {
        size_t len = end - a < BLOCK_WORDS ? end - a : BLOCK_WORDS;
        /* x[1], the block's first own word, on a cache line: the vector
         * stores then split none (measured: 1.5x). */
        uint64_t *x = buf[0] + 7, *y = buf[1] + 7;
        /* Words a-1 .. a+len: the interior by plain loads, where it can. */
        x[0] = ring_sites_word(src, 64 * ((int64_t)a - 1)) ^ inv;
        for (size_t j = 0; j <= len; j++) {
            size_t i = a + j;
            x[j + 1] = (i < full ? src->w[i] : ring_sites_word(src, 64 * (int64_t)i)) ^ inv;
        }
        for (unsigned t = 0; t < steps; t++) {
            step_buffer(x, y, len + 2);
            uint64_t *tmp = x;
            x = y;
            y = tmp;
        }
        for (size_t j = 0; j < len; j++)
            dst->w[a + j] = x[j + 1] ^ inv;
    }
    if (end == src->words)
        dst->w[src->words - 1] &= src->last_mask;
}
