/*
 * The random model (nasch.c, and jam_sim over it) against the per-site
 * oracle written from its four rules (oracle.c), which draws its random
 * numbers from the generator's documentation, not the library's code:
 *  - the generator itself, at sites either side of 0 and across words;
 *  - rings of 1 to 300 sites, V = 1..20, p from 0 to 1, with and without
 *    slow-to-start, standing or moving at the start, every step's cars,
 *    speeds, moves and movers, through both kernels at V = 1 (the words
 *    and the cars), and each vector width of each;
 *  - windows of the line against the oracle on a ring wide enough that its
 *    wrap never reaches them, at origins that are not multiples of 64;
 *  - jam_sim's frames and observables against the same oracle;
 *  - the open road's car kernel (jam_nasch_cars_open, the ring's) at each
 *    vector width against NaSch's rules written here, with the oracle's
 *    draws.
 * The statistics against the literature are tests/test_nasch_stats.c.
 */
#include <stdlib.h>
#include <string.h>

#include "expect.h"
#include "jamscope.h"
#include "jamscope_private.h"
#include "oracle.h"
#include "ring_internal.h"

/* Steps whose observables came from the cars' gaps (jam_nasch_observe). */
static uint64_t observed;

static uint64_t rng = 0x9E3779B97F4A7C15u;
static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static void test_generator(void)
{
    const int64_t xs[] = { 0, 1, 2, 3, 4, 63, 64, 65, -1, -2, -3, -4, -5, -64, -65,
                           1000003, -1000003, INT64_C(1) << 40 };
    for (uint64_t seed = 0; seed < 4; seed++)
        for (uint64_t t = 0; t < 5; t++)
            for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
                EXPECT(jam_random_u16(seed, t, xs[i]) == oracle_random_u16(seed, t, xs[i]),
                       "u16(seed=%llu, t=%llu, x=%lld)", (unsigned long long)seed,
                       (unsigned long long)t, (long long)xs[i]);
    /* Uniform enough to brake at the rate asked: 2^20 draws at p = 0.3. */
    uint64_t below = 0, draws = 1 << 20;
    uint32_t q = jam_probability_q16(0.3);
    for (uint64_t x = 0; x < draws; x++)
        below += jam_random_u16(7, x >> 10, (int64_t)(x & 1023)) < q;
    double rate = (double)below / (double)draws;
    EXPECT(rate > 0.3 - 0.003 && rate < 0.3 + 0.003, "braking rate %.4f at p = 0.3", rate);
    EXPECT(jam_probability_q16(0) == 0 && jam_probability_q16(1) == 65536 &&
               jam_probability_q16(0.5) == 32768 && jam_probability_q16(-1) == 0,
           "q16");
}

static void to_ring(const int8_t *v, size_t n, jam_ring *ring)
{
    jam_ring_clear(ring);
    for (size_t x = 0; x < n; x++)
        if (v[x] >= 0)
            jam_ring_set(ring, x, true);
}

/* One model instance against the oracle over `steps` steps. */
static void compare_run(const struct jam_nasch_params *params, size_t n, double rho,
                        uint64_t steps, bool cars, int64_t origin)
{
    int8_t *v = malloc(n), *w = malloc(n);
    uint8_t *speed = malloc(n), *occ = malloc(n);
    uint64_t *disp = malloc(n * sizeof *disp), *got = malloc(n * sizeof *got);
    jam_ring *ring = jam_ring_new(n);
    uint32_t q = (uint32_t)(rho * 4294967295.0);
    for (size_t x = 0; x < n; x++)
        v[x] = (uint32_t)next() < q ? 0 : -1;
    /* In free flow: each car at min(V, the empty sites ahead). */
    for (size_t x = 0; x < n && params->start_moving; x++) {
        if (v[x] < 0)
            continue;
        int gap = 0;
        while (gap < (int)params->vmax && gap + 1 < (int)n && v[(x + (size_t)gap + 1) % n] < 0)
            gap++;
        v[x] = (int8_t)gap;
    }
    to_ring(v, n, ring);
    jam_nasch *s;
    EXPECT(jam_nasch_create_kernel(params, ring, origin, cars, &s) == JAM_OK, "create");
    for (uint64_t t = 0; t < steps && failures == 0; t++) {
        oracle_nasch_step(params, t, origin, v, w, n, disp);
        size_t m = jam_nasch_cars(s), moved = 0;
        uint64_t total = 0;
        for (size_t i = 0; i < m; i++)
            total += disp[i];
        EXPECT(jam_nasch_next_moves(s, t) == total, "N=%zu V=%u t=%llu: moves", n,
               params->vmax, (unsigned long long)t);
        jam_nasch_displacements(s, t, got, m);
        EXPECT(memcmp(got, disp, m * sizeof *got) == 0, "N=%zu V=%u p=%g t=%llu: displacements",
               n, params->vmax, params->p, (unsigned long long)t);
        const uint64_t *mv = jam_nasch_movers(s, t);
        for (size_t x = 0, i = 0; x < n; x++) {
            if (v[x] < 0)
                continue;
            bool moves = (mv[x >> 6] >> (x & 63)) & 1;
            EXPECT(moves == (disp[i] > 0), "N=%zu t=%llu: mover at %zu", n,
                   (unsigned long long)t, x);
            moved += moves;
            i++;
        }
        /* The observables from the cars' gaps, against the oracle's of the
         * sites and the oracle's moves. */
        struct jam_observables o, want;
        if (jam_nasch_observe(s, t, &o)) {
            for (size_t x = 0; x < n; x++)
                occ[x] = v[x] >= 0;
            const struct jam_model slow = { JAM_RULE_SLOW, false };
            oracle_observe(&slow, occ, n, &want);
            want.free = moved;
            want.moves = total;
            EXPECT(memcmp(&o, &want, sizeof o) == 0,
                   "N=%zu V=%u t=%llu: observables (clusters %llu/%llu, longest %llu/%llu, "
                   "holes %llu/%llu, longest hole %llu/%llu, free %llu/%llu)", n, params->vmax,
                   (unsigned long long)t, (unsigned long long)o.clusters,
                   (unsigned long long)want.clusters, (unsigned long long)o.longest_cluster,
                   (unsigned long long)want.longest_cluster, (unsigned long long)o.hole_clusters,
                   (unsigned long long)want.hole_clusters,
                   (unsigned long long)o.longest_hole_cluster,
                   (unsigned long long)want.longest_hole_cluster, (unsigned long long)o.free,
                   (unsigned long long)want.free);
            observed++;
        }
        jam_nasch_step(s, t);
        memcpy(v, w, n);
        const jam_ring *r = jam_nasch_ring(s);
        jam_nasch_speeds(s, speed);
        for (size_t x = 0; x < n; x++) {
            EXPECT(jam_ring_get(r, x) == (v[x] >= 0), "N=%zu V=%u p=%g t=%llu: site %zu", n,
                   params->vmax, params->p, (unsigned long long)t + 1, x);
            EXPECT(v[x] < 0 || speed[x] == v[x], "N=%zu V=%u t=%llu: speed at %zu: %u, not %d",
                   n, params->vmax, (unsigned long long)t + 1, x, speed[x], v[x]);
        }
    }
    jam_nasch_destroy(s);
    jam_ring_destroy(ring);
    free(v);
    free(w);
    free(speed);
    free(occ);
    free(disp);
    free(got);
}

static void test_rings(void)
{
    const unsigned vs[] = { 1, 2, 3, 5, 9, 20 };
    const double ps[] = { 0, 0.1, 0.25, 0.5, 0.9, 1 };
    for (int round = 0; round < 300; round++) {
        size_t n = 1 + (size_t)(next() % 300);
        struct jam_nasch_params p;
        jam_nasch_params_defaults(&p);
        p.vmax = vs[next() % 6];
        p.p = ps[next() % 6];
        p.slow_to_start = next() % 2;
        p.p0 = ps[next() % 6];
        p.seed = next();
        p.start_moving = next() % 2;
        double rho = (double)(next() % 1001) / 1000.0;
        uint64_t steps = 2 * n + 10;
        int64_t origin = 64 * ((int64_t)(next() % 2001) - 1000);
        compare_run(&p, n, rho, steps, false, origin);
        if (p.vmax == 1)
            compare_run(&p, n, rho, steps, true, origin);
    }
    /* Many words, each kernel. */
    struct jam_nasch_params p;
    jam_nasch_params_defaults(&p);
    p.vmax = 1;
    p.p = 0.3;
    p.slow_to_start = true;
    p.p0 = 0.6;
    compare_run(&p, 5000, 0.4, 300, false, 0);
    compare_run(&p, 5000, 0.4, 300, true, 0);
    p.vmax = 5;
    p.p = 0.25;
    p.slow_to_start = false;
    compare_run(&p, 5003, 0.15, 300, false, -128);
    /* Dense: clusters of hundreds of cars, their gapless bits in many words. */
    compare_run(&p, 4000, 0.9, 200, false, 0);
    compare_run(&p, 4001, 0.6, 200, false, 0);
    /* Each vector width: the brakes are compared 32 at a time on AVX-512. */
    enum jam_isa best = jam_isa_best();
    for (int isa = JAM_ISA_BASELINE; isa <= (int)best; isa++) {
        jam_isa_limit((enum jam_isa)isa);
        p.vmax = 1;
        p.p = 0.45;
        compare_run(&p, 1000, 0.5, 100, false, 64);
        p.vmax = 5;
        p.slow_to_start = true;
        p.p0 = 0.7;
        compare_run(&p, 1003, 0.3, 100, false, -64);
        p.slow_to_start = false;
    }
    jam_isa_limit(best);
    EXPECT(observed > 1000, "observables from the gaps in %llu steps",
           (unsigned long long)observed);
    /* A model that is not one. */
    p.vmax = 0;
    jam_nasch *s;
    jam_ring *r = jam_ring_new(10);
    EXPECT(jam_nasch_create(&p, r, 0, &s) != JAM_OK && !s, "V = 0 refused");
    p.vmax = 5;
    EXPECT(jam_nasch_create(&p, r, 3, &s) != JAM_OK && !s, "origin 3 refused");
    jam_ring_destroy(r);
}

/* A window of the line through jam_sim, against the oracle on a ring of
 * line sites lo .. lo + L - 1 round it, wide enough to stay exact. */
static void test_line(void)
{
    const char *inits[] = { "random:rho=0.2,seed=5", "random:rho=0.6,seed=9",
                            "halves:left=random:rho=0.7,right=random:rho=0.1" };
    for (int c = 0; c < 6; c++) {
        struct jam_sim_config cfg;
        jam_sim_config_defaults(&cfg);
        cfg.model = "nasch";
        cfg.lattice = "line";
        cfg.init = inits[c % 3];
        cfg.window_first = -37 - 50 * c;
        cfg.window_last = 150 + 13 * c;
        cfg.horizon = 60;
        cfg.nasch.vmax = c < 3 ? 5 : 1;
        cfg.nasch.p = 0.2 + 0.1 * c;
        cfg.nasch.seed = 11 + (uint64_t)c;
        cfg.tracers = 1;
        cfg.tracer_dir[0] = JAM_BACKWARD;
        cfg.tracer_start[0] = 10;
        jam_sim *sim;
        EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "line %d", c);
        if (!sim)
            continue;
        int64_t lo = cfg.window_first - (int64_t)(cfg.nasch.vmax * cfg.horizon) - 1001;
        size_t n = (size_t)(cfg.window_last - lo) + (size_t)cfg.nasch.vmax * cfg.horizon + 1001;
        struct jam_init_spec spec;
        EXPECT(jam_init_parse(cfg.init, &spec, NULL, 0) == JAM_OK, "spec");
        int8_t *v = malloc(n), *w = malloc(n);
        uint64_t *disp = malloc(n * sizeof *disp);
        for (size_t x = 0; x < n; x++)
            v[x] = jam_init_site(&spec, lo + (int64_t)x) ? 0 : -1;
        size_t width = jam_sim_sites(sim), off = (size_t)(cfg.window_first - lo);
        uint8_t *speed = malloc(width);
        int64_t y = cfg.tracer_start[0];
        for (uint64_t t = 0; t <= cfg.horizon && failures == 0; t++) {
            const jam_ring *view = jam_sim_ring(sim);
            EXPECT(jam_sim_speeds(sim, speed) == JAM_OK, "speeds");
            struct jam_observables o;
            EXPECT(jam_sim_observe(sim, &o) == JAM_OK, "observe");
            oracle_nasch_step(&cfg.nasch, t, lo, v, w, n, disp);
            uint64_t m = 0, moves = 0, free_cars = 0;
            for (size_t x = 0, i = 0; x < n; x++) {
                if (v[x] < 0)
                    continue;
                if (x >= off && x < off + width) {
                    m++;
                    moves += disp[i];
                    free_cars += disp[i] > 0;
                }
                i++;
            }
            EXPECT(o.particles == m && o.moves == moves && o.free == free_cars,
                   "line %d t=%llu: observables m %llu/%llu moves %llu/%llu", c,
                   (unsigned long long)t, (unsigned long long)o.particles,
                   (unsigned long long)m, (unsigned long long)o.moves,
                   (unsigned long long)moves);
            for (size_t x = 0; x < width; x++) {
                EXPECT(jam_ring_get(view, x) == (v[off + x] >= 0), "line %d t=%llu: site %lld",
                       c, (unsigned long long)t, (long long)(cfg.window_first + (int64_t)x));
                EXPECT(v[off + x] < 0 || speed[x] == v[off + x], "line %d: speed", c);
            }
            const struct jam_tracer *tr = jam_sim_tracer(sim, 0);
            EXPECT(tr->y == y, "line %d t=%llu: tracer at %lld, not %lld", c,
                   (unsigned long long)t, (long long)tr->y, (long long)y);
            if (t == cfg.horizon)
                break;
            /* The tracer jumps to the nearest car strictly behind it. */
            do
                y--;
            while (v[(size_t)(y - lo)] < 0);
            EXPECT(jam_sim_step(sim, 1) == JAM_OK, "step");
            memcpy(v, w, n);
        }
        EXPECT(jam_sim_step(sim, 1) == JAM_ERANGE, "past the horizon");
        jam_init_finish(&spec);
        jam_sim_destroy(sim);
        free(v);
        free(w);
        free(disp);
        free(speed);
    }
}

/* jam_sim's ring: V = 1, p = 0 is rule 184 step for step, and --start
 * steps as the oracle does. */
static void test_sim_ring(void)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = "nasch";
    cfg.init = "random:rho=0.45,seed=3";
    cfg.n = 777;
    cfg.nasch.vmax = 1;
    cfg.nasch.p = 0;
    jam_sim *sim;
    EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "create");
    jam_ring *x = jam_ring_new(777), *y = jam_ring_new(777);
    jam_ring_copy(x, jam_sim_ring(sim));
    struct jam_model slow = { JAM_RULE_SLOW, false };
    for (int t = 0; t < 500; t++) {
        jam_model_step(&slow, x, y);
        jam_ring_copy(x, y);
        EXPECT(jam_sim_step(sim, 1) == JAM_OK, "step");
        EXPECT(jam_ring_equal(x, jam_sim_ring(sim)), "V=1 p=0 is rule 184 at t=%d", t + 1);
    }
    struct jam_sim_summary sum;
    EXPECT(jam_sim_summary(sim, 0, &sum) == JAM_OK, "rule 184's summary");
    jam_sim_destroy(sim);

    cfg.nasch.vmax = 4;
    cfg.nasch.p = 0.3;
    cfg.start = 40;
    EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "create");
    EXPECT(jam_sim_time(sim) == 40, "start");
    EXPECT(jam_sim_summary(sim, 0, &sum) == JAM_EINVAL, "no period for a random model");
    jam_sim_config_defaults(&cfg);
    cfg.model = "nasch";
    cfg.init = "random:rho=0.45,seed=3";
    cfg.n = 777;
    cfg.nasch.vmax = 4;
    cfg.nasch.p = 0.3;
    jam_sim *from0;
    EXPECT(jam_sim_create(&cfg, &from0) == JAM_OK, "create");
    EXPECT(jam_sim_step(from0, 40) == JAM_OK, "step");
    EXPECT(jam_ring_equal(jam_sim_ring(sim), jam_sim_ring(from0)), "--start 40 = 40 steps");
    cfg.dual = true;
    jam_sim *bad;
    EXPECT(jam_sim_create(&cfg, &bad) == JAM_EINVAL, "no dual");
    cfg.dual = false;
    cfg.nasch.p = 1.5;
    EXPECT(jam_sim_create(&cfg, &bad) == JAM_EINVAL, "p > 1");
    jam_sim_destroy(sim);
    jam_sim_destroy(from0);
    jam_ring_destroy(x);
    jam_ring_destroy(y);
}

/* The road with braking through jam_sim, against the per-site road
 * oracle with each particle's brake drawn from the generator's formula. */
static void test_road(void)
{
    const struct {
        size_t n, k;
        double p;
        enum jam_rows rows;
        enum jam_lane_change lanes;
        enum jam_compete compete;
    } cases[] = { { 37, 3, 0.3, JAM_ROWS_CLOSED, JAM_LANE_LEFT_FIRST, JAM_COMPETE_OCCUPIED },
                  { 130, 4, 0.5, JAM_ROWS_PERIODIC, JAM_LANE_RIGHT_FIRST, JAM_COMPETE_OCCUPIED },
                  { 64, 2, 1.0, JAM_ROWS_CLOSED, JAM_LANE_LEFT_FIRST, JAM_COMPETE_OCCUPIED },
                  { 200, 5, 0.1, JAM_ROWS_CLOSED, JAM_LANE_NONE, JAM_COMPETE_OCCUPIED },
                  { 90, 4, 0.4, JAM_ROWS_WALLS, JAM_LANE_LEFT_FIRST, JAM_COMPETE_MOVING } };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        size_t n = cases[c].n, k = cases[c].k, cells = n * k;
        struct jam_sim_config cfg;
        jam_sim_config_defaults(&cfg);
        cfg.model = "road2d";
        cfg.init = "random:rho=0.45,seed=4";
        cfg.n = n;
        cfg.k = k;
        cfg.rows = cases[c].rows;
        cfg.lane_change = cases[c].lanes;
        cfg.compete = cases[c].compete;
        cfg.road_p = cases[c].p;
        cfg.nasch.seed = 99 + c;
        jam_sim *sim;
        EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "road %zu", c);
        if (!sim)
            continue;
        uint8_t *x = malloc(cells), *y = malloc(cells), *b = malloc(cells), *fw = malloc(cells);
        struct jam_road_rules rules = { cfg.rows, cfg.lane_change, false, cfg.compete };
        for (size_t i = 0; i < cells; i++)
            x[i] = (uint8_t)jam_sim_site(sim, i % n, i / n);
        uint32_t q = jam_probability_q16(cfg.road_p);
        for (uint64_t t = 0; t < 120 && failures == 0; t++) {
            for (size_t i = 0; i < cells; i++) {
                uint64_t seed_y = jam_splitmix64(cfg.nasch.seed, i / n + 1);
                b[i] = oracle_random_u16(seed_y, t, (int64_t)(i % n)) < q;
            }
            oracle_road_step_braking(&rules, b, x, y, n, k, NULL, fw, NULL, NULL);
            const struct jam_road_moves *mv = jam_sim_road_moves(sim);
            size_t stride = jam_road_stride(jam_sim_road(sim));
            for (size_t i = 0; i < cells; i++) {
                size_t px = i % n, py = i / n;
                bool f = (mv->forward[py * stride + px / 64] >> (px % 64)) & 1;
                EXPECT(f == fw[i], "road %zu t=%llu: forward at (%zu, %zu)", c,
                       (unsigned long long)t, px, py);
            }
            EXPECT(jam_sim_step(sim, 1) == JAM_OK, "step");
            memcpy(x, y, cells);
            for (size_t i = 0; i < cells; i++)
                EXPECT(jam_sim_site(sim, i % n, i / n) == x[i], "road %zu t=%llu: (%zu, %zu)",
                       c, (unsigned long long)t + 1, i % n, i / n);
        }
        struct jam_sim_summary sum;
        EXPECT(jam_sim_summary(sim, 0, &sum) == JAM_EINVAL, "a random road has no period");
        jam_sim_destroy(sim);
        free(x);
        free(y);
        free(b);
        free(fw);
    }
}

/* p = 0 leaves nothing to chance: jam_sim_summary's transient, period and
 * velocity against the orbit of the oracle's states (positions and
 * speeds) searched by brute force, on rings of up to 14 sites. */
static void test_deterministic_orbit(void)
{
    for (int round = 0; round < 400; round++) {
        size_t n = 2 + (size_t)(next() % 13);
        struct jam_nasch_params p;
        jam_nasch_params_defaults(&p);
        p.vmax = 2 + (unsigned)(next() % 5);
        p.p = 0;
        p.slow_to_start = next() % 2;
        p.p0 = 0;
        p.start_moving = next() % 2;
        char init[32];
        size_t m = 0;
        for (size_t x = 0; x < n; x++) {
            init[x] = next() % 2 ? '1' : '0';
            m += init[x] == '1';
        }
        init[n] = '\0';
        struct jam_sim_config cfg;
        jam_sim_config_defaults(&cfg);
        cfg.model = "nasch";
        cfg.init = init;
        cfg.nasch = p;
        jam_sim *sim;
        EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "create");
        struct jam_sim_summary sum;
        EXPECT(jam_sim_summary(sim, 0, &sum) == JAM_OK, "summary of %s", init);
        /* The oracle's orbit: every state kept until one comes back. */
        int8_t states[600][16];
        uint64_t moves[600];
        int8_t v[16], w[16];
        uint64_t disp[16];
        for (size_t x = 0; x < n; x++)
            v[x] = init[x] == '1' ? 0 : -1;
        for (size_t x = 0; x < n && p.start_moving; x++) {
            if (v[x] < 0)
                continue;
            int gap = 0;
            while (gap < (int)p.vmax && gap + 1 < (int)n && v[(x + (size_t)gap + 1) % n] < 0)
                gap++;
            v[x] = (int8_t)gap;
        }
        size_t t = 0, first = 0;
        bool found = false;
        for (; t < 600 && !found; t++) {
            for (size_t k = 0; k < t && !found; k++)
                if (memcmp(states[k], v, n) == 0) {
                    first = k;
                    found = true;
                }
            if (found)
                break;
            memcpy(states[t], v, n);
            oracle_nasch_step(&p, t, 0, v, w, n, disp);
            moves[t] = 0;
            for (size_t i = 0; i < m; i++)
                moves[t] += disp[i];
            memcpy(v, w, n);
        }
        EXPECT(found, "%s: no orbit within 600 steps", init);
        uint64_t num, den;
        jam_observables_velocity_exact(&(struct jam_observables){ .particles = m,
                                                                   .moves = moves[first] },
                                       &num, &den);
        EXPECT(sum.transient == first && sum.period == t - first && sum.velocity_num == num &&
                   sum.velocity_den == den,
               "V=%u %s%s: transient %llu period %llu v %llu/%llu, the oracle's %zu %zu "
               "%llu/%llu", p.vmax, init, p.start_moving ? " moving" : "",
               (unsigned long long)sum.transient, (unsigned long long)sum.period,
               (unsigned long long)sum.velocity_num, (unsigned long long)sum.velocity_den,
               first, t - first, (unsigned long long)num, (unsigned long long)den);
        jam_sim_destroy(sim);
    }
    /* With braking there is no period to find. */
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = "nasch";
    cfg.init = "0110100111";
    cfg.nasch.p = 0.1;
    jam_sim *sim;
    struct jam_sim_summary sum;
    EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK && jam_sim_summary(sim, 0, &sum) == JAM_EINVAL,
           "p > 0 has no summary");
    jam_sim_destroy(sim);
}

/* jam_nasch_cars_open: ordered cars of a stretch that never wraps, at
 * every vector width, against the four rules with the oracle's draws. */
static void test_cars_open(void)
{
    enum jam_isa best = jam_isa_best();
    const size_t m = 203;
    uint64_t pos[204], want_pos[203], got_pos[203];
    uint8_t v[203], want_v[203], got_v[203];
    for (int round = 0; round < 20; round++) {
        const unsigned vmax = 1 + (unsigned)(next() % 9);
        const uint32_t q = (uint32_t)(next() % 65537);
        const uint32_t q0 = round % 2 ? q : (uint32_t)(next() % 65537);
        const uint64_t seed = next(), t = next() % 1000;
        uint64_t x = next() % 1000;
        for (size_t i = 0; i <= m; i++) {
            pos[i] = x;
            x += 1 + next() % 8;
            if (i < m)
                v[i] = (uint8_t)(next() % (vmax + 1));
        }
        uint64_t want_moves = 0, want_movers = 0;
        for (size_t i = 0; i < m; i++) {
            uint64_t gap = pos[i + 1] - pos[i] - 1, w = v[i] + 1u < vmax ? v[i] + 1u : vmax;
            w = w < gap ? w : gap;
            if (w > 0 && oracle_random_u16(seed, t, (int64_t)pos[i]) < (v[i] ? q : q0))
                w--;
            want_pos[i] = pos[i] + w;
            want_v[i] = (uint8_t)w;
            want_moves += w;
            want_movers += w > 0;
        }
        for (int isa = JAM_ISA_BASELINE; isa <= (int)best; isa++) {
            jam_isa_limit((enum jam_isa)isa);
            uint64_t movers = 0;
            uint64_t moves = jam_nasch_cars_open(jam_random_step_key(seed, t), vmax, q, q0, pos,
                                                 v, m, got_pos, got_v, &movers);
            EXPECT(moves == want_moves && movers == want_movers &&
                       memcmp(got_pos, want_pos, sizeof got_pos) == 0 &&
                       memcmp(got_v, want_v, sizeof got_v) == 0,
                   "open cars kernel, round %d, %s: moves %llu/%llu, movers %llu/%llu", round,
                   jam_isa_name((enum jam_isa)isa), (unsigned long long)moves,
                   (unsigned long long)want_moves, (unsigned long long)movers,
                   (unsigned long long)want_movers);
        }
        jam_isa_limit(best);
    }
}

int main(void)
{
    test_generator();
    test_cars_open();
    test_rings();
    test_line();
    test_sim_ring();
    test_road();
    test_deterministic_orbit();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
