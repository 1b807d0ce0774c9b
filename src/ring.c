/*
 * The ring lattice: N sites with a periodic boundary, bit-packed 64 sites
 * per word (see ring_internal.h for the layout and its invariant: bits
 * past N are zero, so whole-word popcount and memcmp are exact).
 */
#include <stdlib.h>
#include <string.h>

#include "ring_internal.h"

enum jam_status jam_ring_bytes(uint64_t n, size_t *bytes)
{
    if (n == 0)
        return JAM_EINVAL;
    if (n > JAM_RING_MAX_SITES)
        return JAM_ERANGE;
    uint64_t words = (n + 63) / 64;
    if (words > SIZE_MAX / sizeof(uint64_t))
        return JAM_ERANGE;
    *bytes = (size_t)words * sizeof(uint64_t);
    return JAM_OK;
}

jam_ring *jam_ring_new(size_t n)
{
    size_t bytes;
    if (jam_ring_bytes(n, &bytes) != JAM_OK)
        return NULL;
    jam_ring *r = malloc(sizeof *r);
    if (!r)
        return NULL;
    /* On a cache line: the step's vector stores then split none. */
    size_t padded = (bytes + 63) & ~(size_t)63;
    r->w = padded >= bytes ? aligned_alloc(64, padded) : NULL;
    if (r->w)
        memset(r->w, 0, padded);
    if (!r->w) {
        free(r);
        return NULL;
    }
    r->sites = n;
    r->words = bytes / sizeof(uint64_t);
    r->last_mask = (n % 64) ? (((uint64_t)1 << (n % 64)) - 1) : ~(uint64_t)0;
    return r;
}

void jam_ring_destroy(jam_ring *ring)
{
    if (!ring)
        return;
    free(ring->w);
    free(ring);
}

size_t jam_ring_sites(const jam_ring *ring) { return ring->sites; }
size_t jam_ring_word_count(const jam_ring *ring) { return ring->words; }
const uint64_t *jam_ring_words(const jam_ring *ring) { return ring->w; }
uint64_t *jam_ring_words_mut(jam_ring *ring) { return ring->w; }

bool jam_ring_get(const jam_ring *ring, size_t x)
{
    return ring_bit(ring, x);
}

void jam_ring_set(jam_ring *ring, size_t x, bool occupied)
{
    uint64_t bit = (uint64_t)1 << (x & 63);
    if (occupied)
        ring->w[x >> 6] |= bit;
    else
        ring->w[x >> 6] &= ~bit;
}

void jam_ring_clear(jam_ring *ring)
{
    memset(ring->w, 0, ring->words * sizeof(uint64_t));
}

size_t jam_ring_count(const jam_ring *ring)
{
    size_t count = 0;
    for (size_t i = 0; i < ring->words; i++)
        count += (size_t)__builtin_popcountll(ring->w[i]);
    return count;
}

size_t jam_ring_count_range(const jam_ring *ring, size_t a, size_t b)
{
    size_t count = 0;
    for (size_t x = a; x < b;) {
        size_t lo = x % 64, hi = b - x < 64 - lo ? lo + (b - x) : 64;
        uint64_t mask = (hi == 64 ? ~(uint64_t)0 : ((uint64_t)1 << hi) - 1) &
                        ~(((uint64_t)1 << lo) - 1);
        count += (size_t)__builtin_popcountll(ring->w[x / 64] & mask);
        x += hi - lo;
    }
    return count;
}

void jam_ring_copy(jam_ring *dst, const jam_ring *src)
{
    memcpy(dst->w, src->w, src->words * sizeof(uint64_t));
}

bool jam_ring_equal(const jam_ring *a, const jam_ring *b)
{
    return a->sites == b->sites &&
           memcmp(a->w, b->w, a->words * sizeof(uint64_t)) == 0;
}

void jam_ring_complement(jam_ring *ring)
{
    for (size_t i = 0; i < ring->words; i++)
        ring->w[i] = ~ring->w[i];
    ring->w[ring->words - 1] &= ring->last_mask;
}

/* Shared by next_set and next_clear: `flip` is 0 to look for ones and ~0 to
 * look for zeros; the padding past N reads as "not found" either way. */
static size_t next_bit(const jam_ring *r, size_t x, uint64_t flip)
{
    if (x >= r->sites)
        return r->sites;
    size_t i = x >> 6;
    uint64_t word = (r->w[i] ^ flip) & (~(uint64_t)0 << (x & 63));
    for (;;) {
        if (i == r->words - 1)
            word &= r->last_mask;
        if (word)
            return i * 64 + (size_t)__builtin_ctzll(word);
        if (++i == r->words)
            return r->sites;
        word = r->w[i] ^ flip;
    }
}

size_t jam_ring_next_set(const jam_ring *ring, size_t x)
{
    return next_bit(ring, x, 0);
}

size_t jam_ring_next_clear(const jam_ring *ring, size_t x)
{
    return next_bit(ring, x, ~(uint64_t)0);
}

uint64_t jam_ring_hash(const jam_ring *ring)
{
    /* FNV-style fold of SplitMix64-mixed words: cheap and well spread. */
    uint64_t h = jam_splitmix64(ring->sites, 1);
    for (size_t i = 0; i < ring->words; i++)
        h = jam_splitmix64(h ^ ring->w[i], i + 2);
    return h;
}

void jam_ring_copy_range(jam_ring *dst, const jam_ring *src, size_t first)
{
    const size_t shift = first & 63, base = first >> 6;
    for (size_t i = 0; i < dst->words; i++) {
        uint64_t lo = src->w[base + i] >> shift;
        uint64_t hi = shift && base + i + 1 < src->words
                          ? src->w[base + i + 1] << (64 - shift)
                          : 0;
        dst->w[i] = lo | hi;
    }
    dst->w[dst->words - 1] &= dst->last_mask;
}

size_t jam_ring_prev_set(const jam_ring *ring, size_t x)
{
    if (x >= ring->sites)
        x = ring->sites - 1;
    size_t i = x >> 6;
    uint64_t word = ring->w[i] & (~(uint64_t)0 >> (63 - (x & 63)));
    for (;;) {
        if (word)
            return i * 64 + 63 - (size_t)__builtin_clzll(word);
        if (i == 0)
            return SIZE_MAX;
        word = ring->w[--i];
    }
}

enum jam_status jam_ring_create(size_t n, jam_ring **ring)
{
    size_t bytes;
    enum jam_status st = jam_ring_bytes(n, &bytes);
    *ring = st == JAM_OK ? jam_ring_new(n) : NULL;
    return st != JAM_OK ? st : *ring ? JAM_OK : JAM_ENOMEM;
}
