/*
 * The configuration after t steps, computed directly.
 *
 * Rule 184 (the slow model) has an exact solution (Nishinari and
 * Takahashi, J. Phys. A 31 (1998) 5439): with S_t(j) the number of
 * particles at sites <= j at time t, lifted periodically on a ring
 * (S(j + N) = S(j) + m),
 *
 *     S_t(j) = max over 0 <= k <= t of [S_0(j - t + 2k) - k].
 *
 * With g(i) = 2 S_0(i) - i and i = j - t + 2k this is
 * 2 S_t(j) = M(j) + j - t, M(j) = max{ g(i) : i in [j-t, j+t], i = j-t mod 2 },
 * so X_t(j) = S_t(j) - S_t(j-1) = (M(j) - M(j-1) + 1) / 2: a sliding-window
 * maximum over each parity class of i, one pass over i in increasing order
 * (g itself is built on the way: g(i) = g(i-1) + 2 X_0(i) - 1).
 *
 * For t >= N the window is longer than 2N, and g(i + 2N) = g(i) + 2d with
 * d = 2m - N: for d <= 0 an element 2N further on never beats the one it
 * repeats, so the maximum lies in the window's first 2N sites; for d > 0,
 * in its last 2N.  The pass then covers 3N sites whatever t is: O(N) for
 * any t, a billion steps as cheap as a thousand.  All positions are taken
 * relative to the first site of the pass, so t may be as large as 2^64 - 1.
 *
 * The dual map is the same on complements (T*Y = (T Y*)*); the speedy map
 * is a rotation by one site, so T^t is a rotation by t mod N.
 */
#include <stdlib.h>
#include <string.h>

#include "rule.h"

struct entry {
    uint64_t u;  /* position, counted from the first site of the pass */
    int64_t g;
};

/* A monotonic deque of one parity class: g decreasing from the front. */
struct deque {
    struct entry *e;
    size_t head, tail; /* e[head..tail) */
};

static void push(struct deque *q, uint64_t u, int64_t g)
{
    while (q->tail > q->head && q->e[q->tail - 1].g <= g)
        q->tail--;
    q->e[q->tail++] = (struct entry){ u, g };
}

static void slow_jump(jam_ring *ring, uint64_t t, uint64_t *out, struct deque q[2])
{
    const uint64_t n = ring->sites;
    uint64_t m = jam_ring_count(ring);
    bool truncated = t >= n;
    bool right = truncated && 2 * m > n; /* d > 0: the window's last 2N */
    /* The window of j, as positions u of the pass: [ulo(j), ulo(j) + len). */
    uint64_t len = truncated ? 2 * n : 2 * t + 1;
    /* Site i of the pass at u = 0, for j = -1: i = -1 - t, or for the right
     * truncation i = -1 + t - 2N + 1.  Only i mod N and i mod 2 matter. */
    uint64_t tn = t % n;
    uint64_t start = right ? tn : (2 * n - 1 - tn) % n;
    /* The parity of i at u = 0: positions u of i's parity p go to q[p]. */
    unsigned p0 = right ? (unsigned)(t & 1) : (unsigned)((t + 1) & 1);

    uint64_t next = 0;   /* the next position to push */
    uint64_t site = start;
    int64_t g = 0, prev_max = 0;
    q[0].head = q[0].tail = q[1].head = q[1].tail = 0;
    memset(out, 0, ring->words * sizeof *out);
    for (uint64_t jj = 0; jj <= n; jj++) { /* j = jj - 1 */
        uint64_t lo = jj, hi = jj + len - 1;
        while (next <= hi) {
            if (next > 0) {
                /* g(i) = g(i-1) + 2 X_0(i) - 1 */
                site = site + 1 == n ? 0 : site + 1;
                g += ring_bit(ring, (size_t)site) ? 1 : -1;
            } else {
                g = 0;
            }
            push(&q[(p0 + next) & 1], next, g);
            next++;
        }
        /* j's class: i = j - t mod 2, with j = jj - 1. */
        struct deque *c = &q[(jj + t + 1) & 1];
        while (c->e[c->head].u < lo)
            c->head++;
        int64_t max = c->e[c->head].g;
        if (jj > 0 && max - prev_max + 1 == 2) {
            size_t x = (size_t)(jj - 1);
            out[x >> 6] |= UINT64_C(1) << (x & 63);
        }
        prev_max = max;
    }
}

enum jam_status jam_model_jump(const struct jam_model *model, jam_ring *ring, uint64_t t)
{
    if (t == 0 || ring->sites == 0)
        return JAM_OK;
    return jam_rule_ops_of(model->rule)->jump(ring, model->dual, t);
}

enum jam_status jam_slow_jump(jam_ring *ring, bool dual, uint64_t t)
{
    const size_t n = ring->sites;
    /* Every position of the pass, of one parity, fits: the deque's front
     * only moves forward. */
    uint64_t window = t >= n ? 2 * (uint64_t)n : 2 * t + 1;
    size_t cap = (size_t)((window + n) / 2 + 4);
    uint64_t *out = malloc(ring->words * sizeof *out);
    struct deque q[2] = { { malloc(cap * sizeof(struct entry)), 0, 0 },
                          { malloc(cap * sizeof(struct entry)), 0, 0 } };
    if (!out || !q[0].e || !q[1].e) {
        free(out);
        free(q[0].e);
        free(q[1].e);
        return JAM_ENOMEM;
    }
    if (dual)
        for (size_t i = 0; i < ring->words; i++)
            ring->w[i] = ~ring->w[i] & (i + 1 == ring->words ? ring->last_mask : ~UINT64_C(0));
    slow_jump(ring, t, out, q);
    for (size_t i = 0; i < ring->words; i++)
        ring->w[i] = dual ? ~out[i] & (i + 1 == ring->words ? ring->last_mask
                                                                   : ~UINT64_C(0))
                                 : out[i];
    free(out);
    free(q[0].e);
    free(q[1].e);
    return JAM_OK;
}
