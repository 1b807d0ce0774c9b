/*
 * The model with slow particles (section 2, eq. 1D-map), elementary
 * cellular automaton 184:
 *
 *     TX(x) = 1  if X(x) = 0 and X(x-1) = 1   (a particle arrives)
 *             1  if X(x) = 1 and X(x+1) = 1   (a blocked particle stays)
 *             0  otherwise,
 *
 * i.e. TX = (L & ~X) | (X & R) with L, R the configuration seen one site
 * back and ahead.  All sites update at once from the old configuration;
 * particles are conserved and never overtake.
 *
 * The step works on 64 sites per word: each output word needs its own word
 * and one carry bit from each neighbour word; the ring's wrap at N enters
 * only through the first and the last word.  The dual T*Y = (T Y*)* is the
 * same kernel on complemented words (complementing commutes with the
 * shifts), so it costs nothing extra.
 */
#include <stdint.h>

#include "isa.h"
#include "rule.h"

#define STREAM_FROM_WORDS ((size_t)1 << 20)

/* Output word i through the wrap-aware neighbour helpers. */
static inline uint64_t edge_word(const struct jam_ring *src, size_t i,
                                 uint64_t inv)
{
    uint64_t x = src->w[i] ^ inv;
    uint64_t l = ring_left_word(src, i) ^ inv;
    uint64_t r = ring_right_word(src, i) ^ inv;
    return rule184(l, x, r) ^ inv;
}

/* The words with both neighbours inside the array, free of wrap logic so
 * that it vectorises (a variant for each vector width: isa.h). */
JAM_KERNEL_BODY interior_body(const uint64_t *restrict s, uint64_t *restrict d, uint64_t inv,
                              size_t a, size_t b)
{
    for (size_t i = a; i < b; i++) {
        uint64_t x = s[i] ^ inv;
        uint64_t l = (x << 1) | ((s[i - 1] ^ inv) >> 63);
        uint64_t r = (x >> 1) | ((s[i + 1] ^ inv) << 63);
        d[i] = rule184(l, x, r) ^ inv;
    }
}
JAM_ISA_VARIANTS(interior, (const uint64_t *restrict s, uint64_t *restrict d, uint64_t inv,
                            size_t a, size_t b),
                 (s, d, inv, a, b))

#if JAM_ISA_DISPATCH
#include <immintrin.h>

/* The interior for rings past the caches: the same rule with streaming
 * stores, which write the output without first reading it in (memory
 * then moves two bytes a byte stepped, not three). */
JAM_TARGET_AVX512 static void interior_stream(const uint64_t *s, uint64_t *d, uint64_t inv,
                                              size_t a, size_t b)
{
    size_t i = a;
    for (; i < b && (i & 7); i++)
        interior_body(s, d, inv, i, i + 1);
    const __m512i vinv = _mm512_set1_epi64((long long)inv);
    for (; i + 8 <= b; i += 8) {
        __m512i x = _mm512_xor_si512(_mm512_loadu_si512(s + i), vinv);
        __m512i xl = _mm512_xor_si512(_mm512_loadu_si512(s + i - 1), vinv);
        __m512i xr = _mm512_xor_si512(_mm512_loadu_si512(s + i + 1), vinv);
        __m512i l = _mm512_or_si512(_mm512_slli_epi64(x, 1), _mm512_srli_epi64(xl, 63));
        __m512i r = _mm512_or_si512(_mm512_srli_epi64(x, 1), _mm512_slli_epi64(xr, 63));
        __m512i y = _mm512_or_si512(_mm512_andnot_si512(x, l), _mm512_and_si512(x, r));
        _mm512_stream_si512((void *)(d + i), _mm512_xor_si512(y, vinv));
    }
    interior_body(s, d, inv, i, b);
    _mm_sfence();
}
#endif

void jam_slow_step_words(const struct jam_ring *src, struct jam_ring *dst, bool dual,
                         size_t first, size_t end)
{
    const uint64_t inv = dual ? ~(uint64_t)0 : 0;
    const uint64_t *s = src->w;
    uint64_t *d = dst->w;
    const size_t words = src->words;

    size_t a = first, b = end;
    if (a == 0 && b > 0)
        d[a++] = edge_word(src, 0, inv);
    if (b == words && b > a)
        b--;
    if (b > a) {
#if JAM_ISA_DISPATCH
        /* Stream from 2^26 sites (8 MiB a ring), past what caches hold. */
        if (words >= STREAM_FROM_WORDS && jam_isa_active() == JAM_ISA_AVX512 &&
            ((uintptr_t)d & 63) == 0)
            interior_stream(s, d, inv, a, b);
        else
#endif
            interior(s, d, inv, a, b);
    }
    if (end == words) {
        if (words > 1 && b >= a && first < words)
            d[words - 1] = edge_word(src, words - 1, inv);
        d[words - 1] &= src->last_mask;
    }
}

void jam_slow_displacements(const struct jam_ring *r, bool dual, uint64_t *disp,
                        size_t count)
{
    /* A particle moves iff the site it moves to (x+1, or x-1 for the dual)
     * is empty: that is one bit of the neighbour word. */
    size_t k = 0;
    for (size_t i = 0; i < r->words && k < count; i++) {
        uint64_t word = r->w[i];
        uint64_t target = dual ? ring_left_word(r, i) : ring_right_word(r, i);
        while (word && k < count) {
            unsigned b = (unsigned)__builtin_ctzll(word);
            disp[k++] = ((target >> b) & 1) ? 0 : 1;
            word &= word - 1;
        }
    }
}

const struct jam_rule_ops jam_rule_slow = {
    .desc = { .name = "slow", .radius = 1, .whole_gap = false, .self_dual = false,
              .capped = true, .prediction = "min(1, 1/rho - 1)", .tracer_theorem = true,
              .regime = JAM_REGIME_FREE_FLOW, .wolfram = 184, .wolfram_dual = 226 },
    .step_words = jam_slow_step_words,
    .advance_words = jam_slow_advance_words,
    .jump = jam_slow_jump,
    .displacements = jam_slow_displacements,
    .passes_in_cache = false,
};
