/*
 * The line at any step, computed at once (diagram/print --start on
 * --lattice line): the exact solution of rule 184 (jump.c, Nishinari and
 * Takahashi) on the light cone.  With g(i) = 2 S_0(i) - i,
 *
 *     X_t(j) = (M(j) - M(j-1) + 1) / 2,
 *     M(j) = max{ g(i) : j - t <= i <= j + t, i = j - t mod 2 },
 *
 * so the window [a, b] at step t needs g on [a - 1 - t, b + t].  Where the
 * spec is a finite pattern (a literal, a jam) on an empty line, g is linear
 * outside the pattern and the maximum over each tail is at one of its
 * ends: the work is O(window + pattern) whatever t, up to 2^61.  Other
 * specs (random, pattern, sturmian, halves) are read site by site over the
 * whole cone, at most JAM_LINE_CONE_MAX sites.  The dual is the same on
 * complements; the speedy map shifts the line one site left a step.
 */
#include <stdio.h>
#include <stdlib.h>

#include "jamscope_private.h"
#include "ring_internal.h"

/* A monotonic deque of one parity class, as a ring buffer: g decreasing
 * from the front. */
struct deque {
    int64_t *pos, *g;
    size_t cap, head, count;
};

static void push(struct deque *q, int64_t pos, int64_t g)
{
    while (q->count && q->g[(q->head + q->count - 1) % q->cap] <= g)
        q->count--;
    size_t at = (q->head + q->count) % q->cap;
    q->pos[at] = pos;
    q->g[at] = g;
    q->count++;
}

static void pop_before(struct deque *q, int64_t lo)
{
    while (q->count && q->pos[q->head] < lo) {
        q->head = (q->head + 1) % q->cap;
        q->count--;
    }
}

/* The spec's finite part [*s0, *s1], or false for a spec without one. */
static bool finite_support(const struct jam_init_spec *spec, int64_t *s0, int64_t *s1)
{
    if (spec->kind == JAM_INIT_LITERAL) {
        *s0 = spec->at;
        *s1 = spec->at + (int64_t)spec->bits_len - 1;
        return true;
    }
    if (spec->kind == JAM_INIT_JAM && spec->m > 0) {
        *s0 = spec->at;
        *s1 = spec->at + (int64_t)spec->m - 1;
        return true;
    }
    return false;
}

static enum jam_status fail(char *why, size_t len, enum jam_status st, const char *msg)
{
    if (why && len)
        snprintf(why, len, "%s", msg);
    return st;
}

enum jam_status jam_line_fill_at(const struct jam_model *model, const struct jam_init_spec *spec,
                                 int64_t origin, uint64_t t, jam_ring *out, char *why,
                                 size_t why_len)
{
    const int64_t len = (int64_t)out->sites;
    if (t > JAM_LINE_START_MAX || origin < -(INT64_C(1) << 61) || origin > INT64_C(1) << 61)
        return fail(why, why_len, JAM_ERANGE, "the step is past 2^61");
    jam_ring_clear(out);
    const enum jam_rule_regime regime = jam_rule_describe(model->rule)->regime;
    if (regime == JAM_REGIME_ROTATION) {
        for (int64_t i = 0; i < len; i++)
            if (jam_init_site(spec, origin + i + (int64_t)t))
                out->w[i >> 6] |= UINT64_C(1) << (i & 63);
        return JAM_OK;
    }
    if (regime != JAM_REGIME_FREE_FLOW || jam_rule_describe(model->rule)->radius != 1)
        return fail(why, why_len, JAM_EINVAL, "no exact solution for this model");
    const bool flip = model->dual; /* the dual: complements in and out */
    const int64_t tt = (int64_t)t;
    const int64_t ilo = origin - 1 - tt, ihi = origin + len - 1 + tt;
    /* The part read site by site; outside it, empty (full for the dual). */
    int64_t mlo = ilo, mhi = ihi, s0 = 0, s1 = 0;
    bool tails = finite_support(spec, &s0, &s1);
    if (tails) {
        mlo = s0 > ilo ? s0 : ilo;
        mhi = s1 < ihi ? s1 : ihi;
    } else if ((uint64_t)(ihi - ilo) + 1 > JAM_LINE_CONE_MAX) {
        return fail(why, why_len, JAM_ERANGE, "the window's light cone at this step is more "
                    "than 2^26 sites of a spec that is not a finite pattern; a literal, "
                    "@FILE, rle:FILE or jam takes any step");
    }
    const bool middle = mlo <= mhi;
    /* The tails' slope: g rises one a full site, falls one an empty one. */
    const int64_t slope = flip ? 1 : -1;
    int64_t ref = middle ? mlo - 1 : (tails ? s0 - 1 : ilo - 1); /* g(ref) = 0 */
    int64_t g_mhi = 0;
    size_t span = middle ? (size_t)(mhi - mlo) + 1 : 0;
    size_t cap = span / 2 + 2;
    if (cap > t + 2)
        cap = (size_t)t + 2;
    struct deque q[2] = { { 0 }, { 0 } };
    for (int c = 0; c < 2 && middle; c++) {
        q[c].cap = cap;
        q[c].pos = malloc(cap * sizeof *q[c].pos);
        q[c].g = malloc(cap * sizeof *q[c].g);
        if (!q[c].pos || !q[c].g) {
            for (int d = 0; d <= c; d++) {
                free(q[d].pos);
                free(q[d].g);
            }
            return fail(why, why_len, JAM_ENOMEM, "out of memory for the light cone");
        }
    }
    int64_t next = mlo, g = 0; /* the next middle site to push, g before it */
    int64_t prev_m = 0;
    for (int64_t j = origin - 1; j < origin + len; j++) {
        const int64_t lo = j - tt, hi = j + tt;
        const int c = (int)(lo & 1);
        bool have = false;
        int64_t m = 0;
        /* Left tail [lo, mlo - 1] (beyond the pattern, or nothing). */
        if (tails && lo < mlo) {
            int64_t end = (middle ? mlo : s0) - 1 < hi ? (middle ? mlo : s0) - 1 : hi;
            /* g(i) = g(ref) + slope (i - ref) on the tail. */
            int64_t at = slope < 0 ? lo : end - ((end - lo) & 1);
            if (at >= lo && at <= end) {
                m = slope * (at - ref);
                have = true;
            }
        }
        /* The middle, through the deque of lo's class. */
        if (middle) {
            int64_t upto = hi < mhi ? hi : mhi;
            for (; next <= upto; next++) {
                g += jam_init_site(spec, next) != flip ? 1 : -1;
                push(&q[next & 1], next, g);
            }
            if (next > mhi && mhi == upto)
                g_mhi = g;
            pop_before(&q[c], lo > mlo ? lo : mlo);
            if (q[c].count && q[c].pos[q[c].head] <= hi) {
                int64_t v = q[c].g[q[c].head];
                m = have && m > v ? m : v;
                have = true;
            }
        }
        /* Right tail [mhi + 1, hi]. */
        if (tails && hi > (middle ? mhi : s1)) {
            int64_t start = (middle ? mhi : s1) + 1, base_pos = middle ? mhi : ref;
            int64_t base = middle ? g_mhi : 0;
            if (start < lo)
                start = lo;
            int64_t at = slope > 0 ? hi : start + ((start - lo) & 1);
            if (at >= lo && at <= hi) {
                int64_t v = base + slope * (at - base_pos);
                m = have && m > v ? m : v;
                have = true;
            }
        }
        if (j >= origin) {
            int64_t i = j - origin;
            bool bit = ((m - prev_m + 1) / 2) != 0;
            if (bit != flip)
                out->w[i >> 6] |= UINT64_C(1) << (i & 63);
        }
        prev_m = m;
    }
    for (int c = 0; c < 2; c++) {
        free(q[c].pos);
        free(q[c].g);
    }
    return JAM_OK;
}
