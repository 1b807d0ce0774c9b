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
 * longest lengths need the runs themselves, walked word by word.
 */
#include "rule.h"

/* The longest runs of ones and of zeros on the ring (the caller has
 * excluded m = 0 and m = N): one pass over the words, a run at a time
 * inside a word (count-trailing-zeros), runs that cross words added up,
 * and the last run joined to the first when the wrap makes them one. */
static void longest_runs(const jam_ring *r, uint64_t *ones, uint64_t *zeros)
{
    uint64_t best[2] = { 0, 0 }, cur = 0, head = 0;
    const unsigned first = ring_bit(r, 0);
    unsigned val = first;
    bool in_head = true;
    for (size_t i = 0; i < r->words; i++) {
        const unsigned nb = i + 1 < r->words ? 64 : (unsigned)(r->sites - 64 * i);
        const uint64_t w = r->w[i];
        for (unsigned pos = 0; pos < nb;) {
            uint64_t rest = w >> pos;
            unsigned b = (unsigned)(rest & 1);
            uint64_t other = b ? ~rest : rest; /* its lowest one: the next other value */
            unsigned len = other ? (unsigned)__builtin_ctzll(other) : 64 - pos;
            if (len > nb - pos)
                len = nb - pos;
            if (b == val) {
                cur += len;
            } else {
                if (in_head)
                    head = cur;
                else if (cur > best[val])
                    best[val] = cur;
                in_head = false;
                val = b;
                cur = len;
            }
            pos += len;
        }
    }
    if (val == first)
        cur += head;
    else if (head > best[first])
        best[first] = head;
    if (cur > best[val])
        best[val] = cur;
    *ones = best[1];
    *zeros = best[0];
}

void jam_observe(const struct jam_model *model, const jam_ring *ring,
                 struct jam_observables *out)
{
    const uint64_t n = ring->sites;
    uint64_t m = 0, runs = 0, clusters = 0, hole_clusters = 0;
    for (size_t i = 0; i < ring->words; i++) {
        uint64_t x = ring->w[i];
        uint64_t l = ring_left_word(ring, i);
        uint64_t r = ring_right_word(ring, i);
        uint64_t valid = i == ring->words - 1 ? ring->last_mask : ~(uint64_t)0;
        m += (uint64_t)__builtin_popcountll(x);
        runs += (uint64_t)__builtin_popcountll(x & ~l);
        clusters += (uint64_t)__builtin_popcountll(x & ~l & r);
        hole_clusters += (uint64_t)__builtin_popcountll(~x & l & ~r & valid);
    }

    *out = (struct jam_observables){ .sites = n, .particles = m };
    if (m == 0 || m == n) {
        /* One run round the whole ring, with no end and nobody free. */
        uint64_t *longest = m ? &out->longest_cluster : &out->longest_hole_cluster;
        uint64_t *count = m ? &out->clusters : &out->hole_clusters;
        *count = n >= 2;
        *longest = n >= 2 ? n : 0;
        return;
    }

    out->clusters = clusters;
    out->hole_clusters = hole_clusters;
    /* Slow particles and their dual move one site when their target is
     * empty; a speedy particle moves iff the site ahead is empty, and all
     * of them together cross every empty site once. */
    out->free = runs;
    out->moves = jam_rule_ops_of(model->rule)->desc.whole_gap ? n - m : runs;
    longest_runs(ring, &out->longest_cluster, &out->longest_hole_cluster);
    if (out->longest_cluster < 2)
        out->longest_cluster = 0;
    if (out->longest_hole_cluster < 2)
        out->longest_hole_cluster = 0;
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
