/*
 * The tracer API (jam_tracer_jump_ring, jam_tracer_step_ring,
 * jam_tracer_speed) against the paper's definition (section 6) computed
 * here site by site: before each flow step the tracer goes to the nearest
 * particle strictly beyond it in its direction (round the ring), and the
 * flow steps by the per-site oracle.  Every site of random rings from 1 to
 * 300 sites (many words, every wrap); the exact speed against the joint
 * orbit of (configuration, position) searched by brute force on every
 * ring of up to 10 sites.
 */
#include <stdlib.h>
#include <string.h>

#include "expect.h"
#include "jamscope.h"
#include "oracle.h"

static uint64_t rng = 0x2545F4914F6CDD1Du;
static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

/* The signed distance to the nearest particle strictly beyond y. */
static int64_t reference_jump(const uint8_t *x, size_t n, size_t y, int dir)
{
    for (size_t d = 1; d <= n; d++) {
        size_t site = dir > 0 ? (y + d) % n : (y + n - d % n) % n;
        if (x[site])
            return dir * (int64_t)d;
    }
    return 0;
}

static jam_ring *ring_of(const uint8_t *x, size_t n)
{
    jam_ring *r;
    if (jam_ring_create(n, &r) != JAM_OK)
        abort();
    oracle_to_ring(x, r);
    return r;
}

static void jumps_and_steps(void)
{
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    for (int trial = 0; trial < 400; trial++) {
        size_t n = 1 + (size_t)(next() % 300);
        unsigned density = (unsigned)(next() % 101);
        uint8_t *x = malloc(n), *y = malloc(n);
        for (size_t i = 0; i < n; i++)
            x[i] = next() % 100 < density;
        jam_ring *r = ring_of(x, n);
        for (size_t s = 0; s < n; s++)
            for (int dir = -1; dir <= 1; dir += 2) {
                int64_t got = jam_tracer_jump_ring(r, s, (enum jam_direction)dir);
                int64_t want = reference_jump(x, n, s, dir);
                EXPECT(got == want, "N=%zu site %zu dir %d: jump %lld, expected %lld", n, s,
                       dir, (long long)got, (long long)want);
            }
        /* A walk: the tracer's steps against the definition, 3N steps. */
        size_t m = 0;
        for (size_t i = 0; i < n; i++)
            m += x[i];
        if (m >= 1) {
            int dir = next() & 1 ? 1 : -1;
            struct jam_tracer tr = { (enum jam_direction)dir, (int64_t)(next() % n), 0, 0 };
            int64_t pos = tr.y, sum = 0;
            for (size_t t = 0; t < 3 * n; t++) {
                jam_tracer_step_ring(&tr, r);
                int64_t j = reference_jump(x, n, (size_t)pos, dir);
                pos = ((pos + j) % (int64_t)n + (int64_t)n) % (int64_t)n;
                sum += j;
                EXPECT(tr.y == pos && tr.s == sum && tr.t == t + 1,
                       "N=%zu step %zu: tracer at %lld s=%lld, expected %lld s=%lld", n, t,
                       (long long)tr.y, (long long)tr.s, (long long)pos, (long long)sum);
                oracle_step(&slow, x, y, n, NULL);
                memcpy(x, y, n);
                oracle_to_ring(x, r);
            }
        }
        jam_ring_destroy(r);
        free(x);
        free(y);
    }
}

/* The speed over the joint orbit's cycle, found by keeping every state. */
static void reference_speed(const struct jam_model *model, const uint8_t *x0, size_t n,
                            size_t y0, int dir, int64_t *num, uint64_t *den)
{
    size_t cap = 4096;
    uint8_t *hist = malloc(cap * n), *y = malloc(n);
    size_t *pos = malloc(cap * sizeof *pos);
    int64_t *sums = malloc(cap * sizeof *sums);
    memcpy(hist, x0, n);
    pos[0] = y0;
    sums[0] = 0;
    for (size_t t = 0;; t++) {
        for (size_t u = 0; u < t; u++)
            if (pos[u] == pos[t] && !memcmp(hist + u * n, hist + t * n, n)) {
                int64_t s = sums[t] - sums[u];
                uint64_t d = t - u, a = (uint64_t)llabs(s), b = d;
                while (b) {
                    uint64_t tmp = a % b;
                    a = b;
                    b = tmp;
                }
                *num = s / (int64_t)a;
                *den = d / a;
                free(hist), free(y), free(pos), free(sums);
                return;
            }
        if (t + 1 == cap)
            abort(); /* rings of 10 sites cycle long before */
        int64_t j = reference_jump(hist + t * n, n, pos[t], dir);
        pos[t + 1] = (size_t)(((int64_t)pos[t] + j) % (int64_t)n + (int64_t)n) % n;
        sums[t + 1] = sums[t] + j;
        oracle_step(model, hist + t * n, hist + (t + 1) * n, n, NULL);
    }
}

static void speeds(void)
{
    const struct jam_model models[] = { { JAM_RULE_SLOW, false }, { JAM_RULE_SPEEDY, false } };
    unsigned long tried = 0;
    for (size_t mi = 0; mi < 2; mi++)
        for (size_t n = 2; n <= 10; n++)
            for (uint32_t bits = 0; bits < (1u << n); bits++) {
                uint8_t x[10];
                size_t m = 0;
                for (size_t i = 0; i < n; i++)
                    m += x[i] = (bits >> i) & 1;
                if (m < 2 || !x[0])
                    continue; /* the tracer starts on a particle, at site 0 */
                jam_ring *r = ring_of(x, n);
                for (int dir = -1; dir <= 1; dir += 2) {
                    int64_t num, wnum;
                    uint64_t den, wden, mu, lambda;
                    enum jam_status st = jam_tracer_speed(&models[mi], r, 0,
                                                          (enum jam_direction)dir, 100000,
                                                          &num, &den, &mu, &lambda);
                    reference_speed(&models[mi], x, n, 0, dir, &wnum, &wden);
                    EXPECT(st == JAM_OK && num == wnum && den == wden,
                           "model %zu N=%zu bits %x dir %d: speed %lld/%llu, expected %lld/%llu",
                           mi, n, bits, dir, (long long)num, (unsigned long long)den,
                           (long long)wnum, (unsigned long long)wden);
                    tried++;
                }
                jam_ring_destroy(r);
            }
    EXPECT(tried > 4000, "only %lu speeds tried", tried);
}

int main(void)
{
    jumps_and_steps();
    speeds();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures != 0;
}
