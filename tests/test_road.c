/*
 * The multi-row road: the word-parallel step against the per-site oracle
 * (road, moves, all rule variants, N round multiples of 64, K = 1..9);
 * conservation and unique targets; K = 1 is the slow model; the X_k of
 * Theorem 2D-th; and a hand-worked table of each case of the rule.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "oracle.h"
#include "jamscope_private.h"

#include "expect.h"

static void to_bytes(const jam_road *r, uint8_t *b)
{
    size_t n = jam_road_sites(r), k = jam_road_rows(r);
    for (size_t y = 0; y < k; y++)
        for (size_t x = 0; x < n; x++)
            b[y * n + x] = jam_road_get(r, x, y);
}

static void mask_bytes(const uint64_t *m, size_t n, size_t k, size_t stride, uint8_t *b)
{
    for (size_t y = 0; y < k; y++)
        for (size_t x = 0; x < n; x++)
            b[y * n + x] = (m[y * stride + (x >> 6)] >> (x & 63)) & 1;
}

static void against_oracle(void)
{
    static const size_t ns[] = { 1, 2, 3, 5, 17, 63, 64, 65, 127, 128, 129, 200 };
    uint64_t seed = 1;
    for (size_t ni = 0; ni < sizeof ns / sizeof ns[0]; ni++)
        for (size_t k = 1; k <= 9; k++)
            for (int v = 0; v < 36; v++) {
                /* closed, periodic, walls x three lane rules x dual x the
                 * two far tests */
                struct jam_road_rules rules = { (enum jam_rows)(v % 3),
                                                (enum jam_lane_change)((v / 3) % 3),
                                                (v / 9) % 2 == 1,
                                                (enum jam_compete)(v / 18) };
                size_t n = ns[ni], cells = n * k;
                char spec[64];
                snprintf(spec, sizeof spec, "random:rho=%.2f,seed=%llu",
                         0.15 + 0.1 * (double)(seed % 8), (unsigned long long)seed);
                seed++;
                enum jam_status st;
                jam_road *a = jam_road_parse(spec, n, k, &st, NULL, 0);
                jam_road *b = jam_road_new(n, k);
                size_t words = k * jam_road_stride(a);
                uint64_t *f = calloc(words, 8), *l = calloc(words, 8), *r = calloc(words, 8);
                uint8_t *x = malloc(cells), *y = malloc(cells), *got = malloc(cells);
                uint8_t *arr = malloc(cells), *of = malloc(cells), *ol = malloc(cells),
                        *orr = malloc(cells), *mf = malloc(cells), *ml = malloc(cells),
                        *mr = malloc(cells);
                to_bytes(a, x);
                /* Every other step through one context kept for the run:
                 * whatever it holds from the last step must not matter. */
                jam_road_context *ctx;
                EXPECT(jam_road_context_create(n, k, &ctx) == JAM_OK, "context");
                for (int t = 0; t < 30; t++) {
                    struct jam_road_moves moves = { f, l, r };
                    if (t % 2)
                        jam_road_context_step(ctx, &rules, a, b, &moves);
                    else
                        jam_road_step(&rules, a, b, &moves);
                    oracle_road_step(&rules, x, y, n, k, arr, of, ol, orr);
                    to_bytes(b, got);
                    mask_bytes(f, n, k, jam_road_stride(a), mf);
                    mask_bytes(l, n, k, jam_road_stride(a), ml);
                    mask_bytes(r, n, k, jam_road_stride(a), mr);
                    EXPECT(memcmp(got, y, cells) == 0, "N=%zu K=%zu rules %d t=%d: step differs",
                           n, k, v, t);
                    EXPECT(!memcmp(mf, of, cells) && !memcmp(ml, ol, cells) &&
                               !memcmp(mr, orr, cells),
                           "N=%zu K=%zu rules %d t=%d: moves differ", n, k, v, t);
                    size_t before = 0, after = 0, clash = 0;
                    for (size_t i = 0; i < cells; i++) {
                        before += x[i];
                        after += y[i];
                        clash += arr[i] > 1;
                    }
                    EXPECT(before == after && clash == 0,
                           "N=%zu K=%zu rules %d: %zu -> %zu particles, %zu collisions", n,
                           k, v, before, after, clash);
                    jam_road *tmp = a;
                    a = b;
                    b = tmp;
                    memcpy(x, y, cells);
                }
                jam_road_context_destroy(ctx);
                jam_road_destroy(a);
                jam_road_destroy(b);
                free(f); free(l); free(r); free(x); free(y); free(got); free(arr);
                free(of); free(ol); free(orr); free(mf); free(ml); free(mr);
            }
}

static void one_row_is_slow(void)
{
    struct jam_road_rules rules;
    jam_road_rules_defaults(&rules);
    enum jam_status st;
    jam_road *a = jam_road_parse("random:rho=0.6,seed=3", 777, 1, &st, NULL, 0);
    jam_road *b = jam_road_new(777, 1);
    jam_ring *ra = jam_ring_new(777), *rb = jam_ring_new(777);
    memcpy(jam_ring_words_mut(ra), jam_road_words(a), jam_ring_word_count(ra) * 8);
    struct jam_model slow = { JAM_RULE_SLOW, false };
    for (int t = 0; t < 500; t++) {
        jam_road_step(&rules, a, b, NULL);
        jam_model_step(&slow, ra, rb);
        EXPECT(memcmp(jam_road_words(b), jam_ring_words(rb), jam_ring_word_count(rb) * 8) == 0,
               "K=1 differs from the slow model at t=%d", t);
        jam_road *t1 = a;
        a = b;
        b = t1;
        jam_ring *t2 = ra;
        ra = rb;
        rb = t2;
    }
    jam_road_destroy(a);
    jam_road_destroy(b);
    jam_ring_destroy(ra);
    jam_ring_destroy(rb);
}

static void blocked_example(void)
{
    struct jam_road_rules rules;
    jam_road_rules_defaults(&rules);
    char spec[32];
    for (size_t k0 = 1; k0 <= 3; k0++)
        for (size_t k = k0 + 1; k <= 6; k++)
            for (size_t n = 2; n <= 40; n += 6) {
                snprintf(spec, sizeof spec, "blocked:k=%zu", k0);
                enum jam_status st;
                jam_road *a = jam_road_parse(spec, n, k, &st, NULL, 0);
                uint64_t mu, p;
                EXPECT(jam_road_cycle_find(&rules, a, 10000, &mu, &p) == JAM_OK && mu == 0 &&
                           p == 2, "X_%zu N=%zu K=%zu: transient %llu period %llu", k0, n, k,
                       (unsigned long long)mu, (unsigned long long)p);
                jam_road *b = jam_road_new(n, k);
                size_t words = k * jam_road_stride(a);
                uint64_t *f = calloc(words, 8), *l = calloc(words, 8), *r = calloc(words, 8);
                struct jam_road_moves moves = { f, l, r };
                for (int t = 0; t < 4; t++) {
                    jam_road_step(&rules, a, b, &moves);
                    struct jam_road_observables o;
                    jam_road_observe(&rules, a, &moves, &o, NULL, NULL);
                    /* v = (N/2) / (k N + N/2) = 1 / (2k + 1) */
                    EXPECT(o.forward * (2 * k0 + 1) == o.particles && o.left == 0 && o.right == 0,
                           "X_%zu N=%zu K=%zu t=%d: %llu forward of %llu", k0, n, k, t,
                           (unsigned long long)o.forward, (unsigned long long)o.particles);
                    jam_road *tmp = a;
                    a = b;
                    b = tmp;
                }
                free(f); free(l); free(r);
                jam_road_destroy(a);
                jam_road_destroy(b);
            }
}

/* Each case of the rule by hand: rows joined by '/', row 0 first. */
static void hand_table(void)
{
    enum { P, W, M }; /* the paper's reading; walls; the moving far test */
    static const struct { const char *before, *after, *what; int reading; } cases[] = {
        { "10/00", "01/00", "forward into an empty site", P },
        { "110/000", "001/100", "blocked: left when (x,y+1) and (x-1,y+1) are empty", P },
        { "110/001", "101/100", "no left when (x-1,y+1) is occupied", P },
        { "000/000/110", "000/100/001", "top row: no left (virtual row), so right", P },
        { "100/000/110", "010/000/101", "no right when (x,y-2) holds a particle", P },
        { "000/110", "000/101", "row 1 never moves right: row -1 is virtual and full", P },
        { "11/00", "00/11", "N=2: each blocks the other round the ring; both go left", P },
        { "111/000", "000/111", "a full row under an empty one: all go left at once", P },
        { "1101/0000/0000", "0010/1001/0000", "the free one goes forward, the blocked ones left", P },
        { "111/010", "011/101", "under a car: only (0,0) has (x,y+1) and (x-1,y+1) free", P },
        { "000/110", "100/001", "walls: row -1 never competes, so row 1 moves right", W },
        { "000/000/110", "000/100/001", "walls: the top row still cannot go left", W },
        { "100/000/110", "010/100/001", "moving: (x,y-2) moves forward, so no conflict", M },
        { "110/000/110", "001/100/101", "moving: (x,y-2) is blocked and goes left; (x,y) waits", M },
        { "000/110", "100/001", "moving: the virtual row -1 never moves", M },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        struct jam_road_rules rules;
        jam_road_rules_defaults(&rules);
        if (cases[i].reading == W)
            rules.rows = JAM_ROWS_WALLS;
        if (cases[i].reading == M)
            rules.compete = JAM_COMPETE_MOVING;
        enum jam_status st;
        char why[200];
        jam_road *a = jam_road_parse(cases[i].before, 0, 0, &st, why, sizeof why);
        jam_road *want = jam_road_parse(cases[i].after, 0, 0, &st, why, sizeof why);
        jam_road *b = jam_road_new(jam_road_sites(a), jam_road_rows(a));
        jam_road_step(&rules, a, b, NULL);
        char got[64] = "";
        for (size_t y = 0; y < jam_road_rows(b); y++) {
            for (size_t x = 0; x < jam_road_sites(b); x++)
                strcat(got, jam_road_get(b, x, y) ? "1" : "0");
            if (y + 1 < jam_road_rows(b))
                strcat(got, "/");
        }
        EXPECT(jam_road_equal(b, want), "%s: %s -> %s, expected %s", cases[i].what,
               cases[i].before, got, cases[i].after);
        jam_road_destroy(a);
        jam_road_destroy(b);
        jam_road_destroy(want);
    }
    enum jam_status st;
    char why[200];
    EXPECT(!jam_road_parse("101/11", 0, 0, &st, why, sizeof why) && st == JAM_EINVAL &&
               strstr(why, "one length"), "ragged rows accepted: %s", why);
    EXPECT(!jam_road_parse("10x/110", 0, 0, &st, why, sizeof why) &&
               strstr(why, "invalid character 'x' at position 3"), "bad character: %s", why);
    EXPECT(!jam_road_parse("blocked:k=3", 10, 3, &st, why, sizeof why) &&
               strstr(why, "needs at least 4 rows"), "blocked k=K: %s", why);
    EXPECT(!jam_road_parse("random:rho=0.5", 10, 0, &st, why, sizeof why) &&
               strstr(why, "-N and -K"), "no K: %s", why);
}

int main(void)
{
    /* One lattice: each row of a road is a ring over the road's words, and
     * a road of one row steps as the slow ring does. */
    {
        enum jam_status st;
        jam_road *a = jam_road_parse("random:rho=0.45,seed=9", 200, 3, &st, NULL, 0);
        size_t total = 0;
        for (size_t y = 0; y < 3; y++) {
            const jam_ring *row = jam_road_row(a, y);
            EXPECT(row && jam_ring_sites(row) == 200, "row %zu is no ring of 200 sites", y);
            for (size_t x = 0; row && x < 200; x++)
                EXPECT(jam_ring_get(row, x) == jam_road_get(a, x, y), "row %zu site %zu", y, x);
            total += row ? jam_ring_count(row) : 0;
        }
        EXPECT(total == jam_road_count(a) && !jam_road_row(a, 3), "rows and the road's count");
        jam_road_set(a, 5, 1, !jam_road_get(a, 5, 1));
        EXPECT(jam_ring_get(jam_road_row(a, 1), 5) == jam_road_get(a, 5, 1),
               "a row does not see the road's change");
        jam_road_destroy(a);

        jam_road *one = jam_road_parse("random:rho=0.6,seed=4", 300, 1, &st, NULL, 0);
        jam_road *next = jam_road_new(300, 1);
        jam_ring *ring = jam_ring_new(300), *ring_next = jam_ring_new(300);
        jam_ring_copy(ring, jam_road_row(one, 0));
        struct jam_road_rules rules;
        jam_road_rules_defaults(&rules);
        const struct jam_model slow = { JAM_RULE_SLOW, false };
        for (int t = 0; t < 50; t++) {
            jam_road_step(&rules, one, next, NULL);
            jam_model_step(&slow, ring, ring_next);
            jam_road_copy(one, next);
            jam_ring_copy(ring, ring_next);
            EXPECT(jam_ring_equal(ring, jam_road_row(one, 0)), "K = 1 differs from the ring at %d", t);
        }
        jam_road_destroy(one);
        jam_road_destroy(next);
        jam_ring_destroy(ring);
        jam_ring_destroy(ring_next);
    }

    against_oracle();
    one_row_is_slow();
    blocked_example();
    hand_table();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
