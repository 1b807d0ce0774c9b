/*
 * The unbounded line against a ring: a window of the line evolved T steps
 * must equal the same sites of a ring of window + 2T + 2 sites evolved, by
 * the per-site oracle, from the same initial sites, for random windows,
 * seeds, T and models.  Also: line generators are pure functions of the
 * site, Sturmian windows hold floor or ceil of R N particles, segment
 * observables against a site-by-site count.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "oracle.h"
#include "jamscope_private.h"

#include "expect.h"

static struct jam_init_spec spec_of(const char *text)
{
    struct jam_init_spec spec;
    char why[200];
    if (jam_init_parse(text, &spec, why, sizeof why) != JAM_OK) {
        fprintf(stderr, "%s: %s\n", text, why);
        abort();
    }
    return spec;
}

/* The window [a, a + w) after t steps, by the oracle on a ring whose wrap
 * cannot reach it. */
static void reference(const struct jam_model *model, const struct jam_init_spec *spec,
                      int64_t a, size_t w, unsigned t, uint8_t *out)
{
    size_t n = w + 2 * (size_t)t + 2;
    int64_t origin = a - (int64_t)t - 1;
    if (model->rule == JAM_RULE_SPEEDY) {
        /* Speedy shifts left: X_t(x) = X_0(x + t); moves are not local, so
         * check that identity itself, site by site from the generator. */
        for (size_t i = 0; i < w; i++)
            out[i] = jam_init_site(spec, a + (int64_t)i + (int64_t)t);
        return;
    }
    uint8_t *x = malloc(n), *y = malloc(n);
    for (size_t i = 0; i < n; i++)
        x[i] = jam_init_site(spec, origin + (int64_t)i);
    for (unsigned s = 0; s < t; s++) {
        oracle_step(model, x, y, n, NULL);
        memcpy(x, y, n);
    }
    memcpy(out, x + t + 1, w);
    free(x);
    free(y);
}

static void differential(void)
{
    static const char *specs[] = {
        "random:rho=0.3,seed=5", "random:rho=0.5,seed=6", "random:rho=0.72,seed=7",
        "sturmian:rho=0.61803398875,phase=0.2", "pattern:1101001",
        "halves:left=random:rho=0.8,seed=1,right=random:rho=0.2,seed=2",
        "jam:m=40,at=-17",
    };
    static const struct jam_model models[] = {
        { JAM_RULE_SLOW, false }, { JAM_RULE_SLOW, true }, { JAM_RULE_SPEEDY, false },
    };
    uint64_t k = 0;
    for (size_t si = 0; si < sizeof specs / sizeof specs[0]; si++) {
        struct jam_init_spec spec = spec_of(specs[si]);
        for (size_t mi = 0; mi < 3; mi++) {
            for (int trial = 0; trial < 6; trial++) {
                k++;
                uint64_t r = jam_splitmix64(99, k);
                int64_t a = (int64_t)(r % 2000) - 1000;
                if (trial == 5)
                    a = (int64_t)(r % 2000000000) - 1000000000; /* far out */
                size_t w = 1 + (size_t)((r >> 20) % 150);
                unsigned t = (unsigned)((r >> 40) % 200);
                if (models[mi].rule == JAM_RULE_SPEEDY && si == 6)
                    continue; /* a lone jam has nobody ahead: undefined */
                struct jam_line_options lo = { a, a + (int64_t)w - 1, t, 0 };
                jam_line *line = jam_line_new(&models[mi], &spec, &lo);
                if (!line) {
                    EXPECT(0, "no line for %s", specs[si]);
                    continue;
                }
                for (unsigned s = 0; s < t; s++)
                    jam_line_step(line);
                jam_ring *view = jam_ring_new(w);
                jam_ring_copy_range(view, jam_line_buffer(line),
                                    (size_t)(a - jam_line_origin(line)));
                uint8_t *want = malloc(w), *got = malloc(w);
                reference(&models[mi], &spec, a, w, t, want);
                oracle_from_ring(view, got);
                EXPECT(memcmp(want, got, w) == 0,
                       "%s model %zu window %lld+%zu after %u steps differs",
                       specs[si], mi, (long long)a, w, t);
                free(want);
                free(got);
                jam_ring_destroy(view);
                jam_line_destroy(line);
            }
        }
        jam_init_finish(&spec);
    }
}

static void generators(void)
{
    /* A window alone equals the same sites of a larger window. */
    struct jam_init_spec spec = spec_of("random:rho=0.4,seed=77");
    jam_ring *small = jam_ring_new(500), *big = jam_ring_new(2000);
    jam_init_fill_line(&spec, -123456789, small);
    jam_init_fill_line(&spec, -123456789 - 700, big);
    for (size_t i = 0; i < 500; i++)
        EXPECT(jam_ring_get(small, i) == jam_ring_get(big, i + 700),
               "random window site %zu depends on the window", i);
    /* On a ring, site x is the line's site x. */
    jam_ring *ring = jam_ring_new(500);
    jam_init_fill(&spec, ring);
    jam_init_fill_line(&spec, 0, small);
    EXPECT(jam_ring_equal(ring, small), "ring and line disagree on sites 0..499");
    jam_ring_destroy(small);
    jam_ring_destroy(big);
    jam_ring_destroy(ring);

    /* Sturmian: every window of N sites holds floor(RN) or ceil(RN). */
    static const double rhos[] = { 0.1, 0.37, 0.5, 0.61803398875, 0.9 };
    static const double phases[] = { 0, 0.25, 0.999 };
    char text[80];
    for (size_t r = 0; r < 5; r++)
        for (size_t p = 0; p < 3; p++) {
            snprintf(text, sizeof text, "sturmian:rho=%.11g,phase=%g", rhos[r], phases[p]);
            struct jam_init_spec st = spec_of(text);
            int prefix[1201] = { 0 };
            for (int i = 0; i < 1200; i++)
                prefix[i + 1] = prefix[i] + jam_init_site(&st, i - 600);
            for (int len = 1; len <= 200; len++)
                for (int s = 0; s + len <= 1200; s += 7) {
                    int m = prefix[s + len] - prefix[s];
                    double want = rhos[r] * len;
                    EXPECT(m >= (int)floor(want - 1e-9) && m <= (int)ceil(want + 1e-9),
                           "%s: %d particles in %d sites from %d", text, m, len, s - 600);
                }
        }

    /* halves: the two sides come from their own specs. */
    struct jam_init_spec h = spec_of("halves:left=pattern:1,right=jam:m=3,at=5");
    EXPECT(jam_init_site(&h, -1) && jam_init_site(&h, -1000) && !jam_init_site(&h, 0) &&
           jam_init_site(&h, 5) && jam_init_site(&h, 7) && !jam_init_site(&h, 8),
           "halves sites");
    jam_init_finish(&h);
    struct jam_init_spec bad;
    char why[200];
    EXPECT(jam_init_parse("halves:left=random:m=3,right=pattern:0", &bad, why, sizeof why) ==
               JAM_EINVAL, "halves with random:m accepted");
    EXPECT(jam_init_parse("halves:right=pattern:0", &bad, why, sizeof why) == JAM_EINVAL,
           "halves without left= accepted");
    EXPECT(jam_init_parse("sturmian:phase=0.3", &bad, why, sizeof why) == JAM_EINVAL &&
           strstr(why, "rho=R is required"), "sturmian without rho: %s", why);
}

/* Segment observables against a count site by site. */
static void segments(void)
{
    struct jam_init_spec spec = spec_of("random:rho=0.55,seed=3");
    jam_ring *r = jam_ring_new(700);
    jam_init_fill(&spec, r);
    uint8_t x[700];
    oracle_from_ring(r, x);
    static const struct jam_model models[] = {
        { JAM_RULE_SLOW, false }, { JAM_RULE_SLOW, true }, { JAM_RULE_SPEEDY, false },
    };
    for (size_t mi = 0; mi < 3; mi++)
        for (size_t first = 1; first < 300; first += 13)
            for (size_t count = 1; first + count < 690; count += 37) {
                struct jam_observables o;
                EXPECT(jam_observe_segment(&models[mi], r, first, count, &o) == JAM_OK,
                       "segment refused");
                uint64_t m = 0, fr = 0, moves = 0, cl = 0, hcl = 0, lc = 0, lh = 0;
                for (size_t i = first; i < first + count; i++) {
                    m += x[i];
                    if (!x[i])
                        continue;
                    bool back = mi == 1;
                    bool free_ = !x[back ? i - 1 : i + 1];
                    fr += free_;
                    if (mi == 2) {
                        size_t j = i + 1;
                        while (!x[j])
                            j++;
                        moves += j - i - 1;
                    } else {
                        moves += free_;
                    }
                }
                for (size_t i = first; i < first + count;) {
                    size_t j = i;
                    while (j < first + count && x[j] == x[i])
                        j++;
                    if (j - i >= 2) {
                        if (x[i]) {
                            cl++;
                            lc = j - i > lc ? j - i : lc;
                        } else {
                            hcl++;
                            lh = j - i > lh ? j - i : lh;
                        }
                    }
                    i = j;
                }
                EXPECT(o.particles == m && o.free == fr && o.moves == moves &&
                           o.clusters == cl && o.hole_clusters == hcl &&
                           o.longest_cluster == lc && o.longest_hole_cluster == lh,
                       "model %zu segment %zu+%zu: m %llu/%llu free %llu/%llu moves "
                       "%llu/%llu clusters %llu/%llu holes %llu/%llu", mi, first, count,
                       (unsigned long long)o.particles, (unsigned long long)m,
                       (unsigned long long)o.free, (unsigned long long)fr,
                       (unsigned long long)o.moves, (unsigned long long)moves,
                       (unsigned long long)o.clusters, (unsigned long long)cl,
                       (unsigned long long)o.hole_clusters, (unsigned long long)hcl);
            }
    jam_ring_destroy(r);
}

int main(void)
{
    differential();
    generators();
    segments();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
