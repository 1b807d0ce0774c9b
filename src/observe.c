/*
 * Observables of one configuration (section 2): free particles, clusters of
 * particles and of empty sites, their longest lengths, and the total move
 * of the next step.
 *
 * On a ring every maximal run of particles ends in exactly one particle
 * with an empty site ahead, so counts of runs, of clusters (runs of length
 * >= 2) and of free particles are popcounts of neighbour patterns, one word
 * at a time: a run of ones starts where X & ~L, it is a cluster where also
 * R, and a run of zeros is a hole cluster where ~X & L & ~R.  Only the
 * longest lengths need more (below).
 */
#include <string.h>

#include "isa.h"
#include "rule.h"

/*
 * The longest runs.  Bit b of S_L(x) is set where L ones start at bit b
 * of x (S_2j = S_j & S_j >> j, and S_(k+d) = S_k & S_k >> d for d <= k),
 * so "a run longer than the best so far" is a handful of shifts of a
 * word, and the best rises a few times a scan.  runs_windows tests 64-site
 * windows eight at a time in vector registers: the ring's words and the
 * windows straddling each pair of them, consecutive windows overlapping by
 * 32 sites, so every run shorter than 32 lies whole in one, and every
 * longer run has at least 32 of its sites in one.  So a window maximum
 * below 32 is the ring's; one of 32 or more, and a ring too short for the
 * windows, is made exact by runs_scan, which joins runs across words.
 */
#define WINDOW_EXACT 32

/* S_(len) = S_k & S_k >> d for the target len = best + 1 <= 64. */
struct run_test {
    unsigned k, d;
};

static inline struct run_test run_test_of(uint64_t best)
{
    uint64_t len = best + 1;
    unsigned k = 1;
    while (2 * (uint64_t)k <= len)
        k *= 2;
    return (struct run_test){ k, (unsigned)(len - k) };
}

static inline uint64_t runs_of(uint64_t x, struct run_test t)
{
    for (unsigned j = 1; j < t.k; j *= 2)
        x &= x >> j;
    return x & (x >> t.d);
}

/* Raises *best to the longest run of ones inside x, up to WINDOW_EXACT. */
static inline void window_max(uint64_t x, uint64_t *best)
{
    while (*best < WINDOW_EXACT && runs_of(x, run_test_of(*best)))
        ++*best;
}

typedef uint64_t u64x8 __attribute__((vector_size(64)));

/* S_len of 8 windows at once, in place (by pointer: a vector argument's
 * ABI differs between the variants). */
static inline __attribute__((always_inline)) void runs_of8(u64x8 *x, struct run_test t)
{
    for (unsigned j = 1; j < t.k; j *= 2)
        *x &= *x >> j;
    *x &= *x >> t.d;
}

static inline __attribute__((always_inline)) bool any_set(const u64x8 *x)
{
    uint64_t any = 0;
    for (unsigned j = 0; j < 8; j++)
        any |= (*x)[j];
    return any != 0;
}

/* The windows of words i .. i + n - 1 (and below them) into best[]. */
static inline __attribute__((always_inline)) void
windows_refine(const uint64_t *w, size_t i, size_t n, uint64_t best[2])
{
    for (size_t j = i; j < i + n; j++) {
        uint64_t v = j ? (w[j - 1] >> 32) | (w[j] << 32) : 0;
        window_max(w[j], &best[0]);
        window_max(~w[j], &best[1]);
        if (j) {
            window_max(v, &best[0]);
            window_max(~v, &best[1]);
        }
    }
}

#define CHUNK_BLOCKS 4

/* The windows' longest runs of ones and of zeros, capped at WINDOW_EXACT;
 * N >= 128. */
JAM_KERNEL_BODY runs_windows_body(const jam_ring *ring, uint64_t *best_ones, uint64_t *best_zeros)
{
    const uint64_t *w = ring->w;
    const size_t nw = ring->words;
    uint64_t best[2] = { 0, 0 };
    /* Words 1 .. nw - 2 and the windows straddling words i - 1 and i,
     * eight at a time, tested CHUNK_BLOCKS blocks at once with the best
     * at the chunk's start (a lane's extraction costs more than its test)
     * and the chunk refined a window at a time when any passes. */
    windows_refine(w, 0, 1, best);
    size_t i = 1;
    struct run_test t1 = run_test_of(best[0]), t0 = run_test_of(best[1]);
    for (; i + 8 * CHUNK_BLOCKS + 1 <= nw; i += 8 * CHUNK_BLOCKS) {
        u64x8 any = { 0 };
        for (size_t b = 0; b < CHUNK_BLOCKS; b++) {
            u64x8 a, lo;
            memcpy(&a, w + i + 8 * b, sizeof a);
            memcpy(&lo, w + i + 8 * b - 1, sizeof lo);
            u64x8 v = (lo >> 32) | (a << 32), na = ~a, nv = ~v;
            runs_of8(&a, t1);
            runs_of8(&v, t1);
            runs_of8(&na, t0);
            runs_of8(&nv, t0);
            any |= a | v | na | nv;
        }
        if (!any_set(&any))
            continue;
        windows_refine(w, i, 8 * CHUNK_BLOCKS, best);
        t1 = run_test_of(best[0]);
        t0 = run_test_of(best[1]);
    }
    /* The rest, and the end of the ring round to its start, through the
     * wrap-aware sites word (N >= 128: no window meets itself). */
    const int64_t n = (int64_t)ring->sites;
    if (i + 1 < nw)
        windows_refine(w, i, nw - 1 - i, best);
    const int64_t tail[3] = { 64 * (int64_t)(nw - 1) - 32, n - 64, n - 32 };
    for (unsigned k = 0; k < 3; k++) {
        uint64_t x = ring_sites_word(ring, tail[k]);
        window_max(x, &best[0]);
        window_max(~x, &best[1]);
    }
    *best_ones = best[0];
    *best_zeros = best[1];
}
JAM_ISA_VARIANTS(runs_windows, (const jam_ring *ring, uint64_t *best_ones, uint64_t *best_zeros),
                 (ring, best_ones, best_zeros))

/* The exact longest run of ones, a word at a time, from a best that is
 * already some run's length (or 0): `cur` the ones reaching the word from below,
 * `head` the run from site 0 (joined to the last by the wrap); inside a
 * word only a run longer than the best can matter, and with the best at
 * 32 or more (the windows' refinement) that test is rarely passed. */
struct run_scan {
    uint64_t best, cur, head;
    bool in_head;
};

static inline void scan_word(struct run_scan *s, uint64_t x, unsigned nb, uint64_t valid)
{
    if (x == valid) {
        s->cur += nb;
        return;
    }
    uint64_t low = (uint64_t)__builtin_ctzll(~x);
    uint64_t high = (uint64_t)__builtin_clzll(~(x << (64 - nb)));
    if (s->in_head) {
        s->head = s->cur + low;
        s->in_head = false;
    } else if (s->cur + low > s->best) {
        s->best = s->cur + low;
    }
    while (s->best < nb && runs_of(x, run_test_of(s->best)))
        s->best++;
    s->cur = high;
}

/* Of ones or of zeros (flip), from *best. */
JAM_KERNEL_BODY runs_scan_body(const jam_ring *ring, bool flip, uint64_t *best)
{
    struct run_scan o = { .best = *best, .in_head = true };
    const size_t nw = ring->words;
    const uint64_t flip_mask = flip ? ~UINT64_C(0) : 0;
    for (size_t i = 0; i < nw; i++) {
        const bool last = i + 1 == nw;
        const uint64_t valid = last ? ring->last_mask : ~UINT64_C(0);
        const unsigned nb = last ? (unsigned)(ring->sites - 64 * i) : 64;
        scan_word(&o, (ring->w[i] ^ flip_mask) & valid, nb, valid);
    }
    *best = o.cur + o.head > o.best ? o.cur + o.head : o.best;
}
JAM_ISA_VARIANTS(runs_scan, (const jam_ring *ring, bool flip, uint64_t *best),
                 (ring, flip, best))

/* The longest runs of ones and of zeros; the caller has excluded m = 0
 * and m = N, so both values occur. */
static void longest_runs(const jam_ring *r, uint64_t *ones, uint64_t *zeros)
{
    const bool windows = r->sites >= 128;
    *ones = *zeros = 0;
    if (windows)
        runs_windows(r, ones, zeros);
    if (!windows || *ones >= WINDOW_EXACT)
        runs_scan(r, false, ones);
    if (!windows || *zeros >= WINDOW_EXACT)
        runs_scan(r, true, zeros);
}

/* The counts, a word at a time from each word and its neighbours. */
struct counts {
    uint64_t m, runs, clusters, hole_clusters;
};

static inline void count_word(struct counts *c, uint64_t x, uint64_t l, uint64_t r,
                              uint64_t valid)
{
    c->m += (uint64_t)__builtin_popcountll(x);
    c->runs += (uint64_t)__builtin_popcountll(x & ~l);
    c->clusters += (uint64_t)__builtin_popcountll(x & ~l & r);
    c->hole_clusters += (uint64_t)__builtin_popcountll(~x & l & ~r & valid);
}

JAM_KERNEL_BODY count_words_isa_body(const jam_ring *ring, struct counts *out)
{
    const uint64_t *w = ring->w;
    const size_t nw = ring->words;
    struct counts c = { 0 };
    for (size_t i = 1; i + 1 < nw; i++)
        count_word(&c, w[i], (w[i] << 1) | (w[i - 1] >> 63), (w[i] >> 1) | (w[i + 1] << 63),
                   ~UINT64_C(0));
    count_word(&c, w[0], ring_left_word(ring, 0), ring_right_word(ring, 0),
               nw == 1 ? ring->last_mask : ~UINT64_C(0));
    if (nw > 1)
        count_word(&c, w[nw - 1], ring_left_word(ring, nw - 1), ring_right_word(ring, nw - 1),
                   ring->last_mask);
    *out = c;
}
JAM_ISA_VARIANTS(count_words_isa, (const jam_ring *ring, struct counts *out), (ring, out))

#if JAM_ISA_DISPATCH
/* With AVX-512's vector popcount (Zen 4 and later, Ice Lake and later) the
 * four popcounts a word vectorise: measured, 10^7 sites, 280 us a count
 * with the scalar instruction. */
JAM_TARGET_AVX512 __attribute__((target("avx512vpopcntdq"))) static void
count_words_vp(const jam_ring *ring, struct counts *out)
{
    count_words_isa_body(ring, out);
}
#endif

static void count_words(const jam_ring *ring, struct counts *out)
{
#if JAM_ISA_DISPATCH
    if (jam_isa_active() == JAM_ISA_AVX512 && __builtin_cpu_supports("avx512vpopcntdq")) {
        count_words_vp(ring, out);
        return;
    }
#endif
    count_words_isa(ring, out);
}

void jam_observe(const struct jam_model *model, const jam_ring *ring,
                 struct jam_observables *out)
{
    const uint64_t n = ring->sites;
    struct counts c;
    count_words(ring, &c);
    const uint64_t m = c.m;

    *out = (struct jam_observables){ .sites = n, .particles = m };
    if (m == 0 || m == n) {
        /* One run round the whole ring, with no end and nobody free. */
        uint64_t *longest = m ? &out->longest_cluster : &out->longest_hole_cluster;
        uint64_t *count = m ? &out->clusters : &out->hole_clusters;
        *count = n >= 2;
        *longest = n >= 2 ? n : 0;
        return;
    }

    out->clusters = c.clusters;
    out->hole_clusters = c.hole_clusters;
    /* Slow particles and their dual move one site when their target is
     * empty; a speedy particle moves iff the site ahead is empty, and all
     * of them together cross every empty site once. */
    out->free = c.runs;
    out->moves = jam_rule_ops_of(model->rule)->desc.whole_gap ? n - m : c.runs;
    longest_runs(ring, &out->longest_cluster, &out->longest_hole_cluster);
    if (out->longest_cluster < 2)
        out->longest_cluster = 0;
    if (out->longest_hole_cluster < 2)
        out->longest_hole_cluster = 0;
}

void jam_ring_ones_runs(const jam_ring *ring, uint64_t *runs, uint64_t *longest)
{
    struct counts c;
    count_words(ring, &c);
    if (c.m == 0 || c.m == ring->sites) {
        *runs = c.m != 0;
        *longest = c.m;
        return;
    }
    uint64_t zeros;
    *runs = c.runs;
    longest_runs(ring, longest, &zeros);
}

enum jam_status jam_observe_segment(const struct jam_model *model,
                                    const jam_ring *ring, size_t first,
                                    size_t count, struct jam_observables *out)
{
    const size_t end = first + count;
    if (count == 0 || first == 0 || end >= ring->sites)
        return JAM_EINVAL;
    *out = (struct jam_observables){ .sites = count };
    const bool back = jam_rule_moves_back(model);
    const size_t w0 = first >> 6, w1 = (end - 1) >> 6;
    for (size_t i = w0; i <= w1; i++) {
        uint64_t mask = ~(uint64_t)0;
        if (i == w0)
            mask &= ~(uint64_t)0 << (first & 63);
        if (i == w1)
            mask &= ~(uint64_t)0 >> (63 - ((end - 1) & 63));
        uint64_t fbit = i == w0 ? (uint64_t)1 << (first & 63) : 0;
        uint64_t ebit = i == w1 ? (uint64_t)1 << ((end - 1) & 63) : 0;
        uint64_t x = ring->w[i], l = ring_left_word(ring, i), r = ring_right_word(ring, i);
        uint64_t starts = x & (~l | fbit) & mask;
        uint64_t hole_starts = ~x & (l | fbit) & mask;
        out->particles += (uint64_t)__builtin_popcountll(x & mask);
        out->free += (uint64_t)__builtin_popcountll(x & ~(back ? l : r) & mask);
        out->clusters += (uint64_t)__builtin_popcountll(starts & r & ~ebit);
        out->hole_clusters += (uint64_t)__builtin_popcountll(hole_starts & ~r & ~ebit);
    }
    out->moves = out->free;

    /* The longest runs, clipped, and the last particle for speedy moves. */
    size_t last = end;
    for (size_t pos = first; pos < end;) {
        size_t one = jam_ring_next_set(ring, pos);
        if (one > end)
            one = end;
        if (one - pos > out->longest_hole_cluster)
            out->longest_hole_cluster = one - pos;
        if (one == end)
            break;
        size_t zero = jam_ring_next_clear(ring, one);
        if (zero > end)
            zero = end;
        if (zero - one > out->longest_cluster)
            out->longest_cluster = zero - one;
        last = zero - 1;
        pos = zero;
    }
    if (out->longest_cluster < 2)
        out->longest_cluster = 0;
    if (out->longest_hole_cluster < 2)
        out->longest_hole_cluster = 0;
    if (jam_rule_ops_of(model->rule)->desc.whole_gap && out->particles) {
        /* Each particle crosses the empty sites up to the next one: in all,
         * from the first to the next particle after the last, less m. */
        size_t next = jam_ring_next_set(ring, last + 1);
        if (next >= ring->sites)
            return JAM_ELIMIT;
        out->moves = next - jam_ring_next_set(ring, first) - out->particles;
    }
    return JAM_OK;
}

double jam_observables_velocity(const struct jam_observables *obs)
{
    if (obs->particles == 0)
        return 0.0;
    return (double)obs->moves / (double)obs->particles;
}

void jam_fraction_reduce(uint64_t p, uint64_t q, uint64_t *num, uint64_t *den)
{
    uint64_t a = p, b = q;
    while (b) {
        uint64_t t = a % b;
        a = b;
        b = t;
    }
    *num = a ? p / a : 0;
    *den = a ? q / a : 1;
}

void jam_observables_velocity_exact(const struct jam_observables *obs,
                                    uint64_t *num, uint64_t *den)
{
    jam_fraction_reduce(obs->particles ? obs->moves : 0,
                        obs->particles ? obs->particles : 1, num, den);
}
