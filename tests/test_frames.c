/*
 * jam_sim's frames against the core's own measures, computed separately:
 * for random rings of every model (slow, speedy, slow dual), windows of the
 * line and roads, every frame's occupancy is the configuration jam_sim
 * shows, its moving mask is jam_model_moving's, and the velocity the
 * animation's caption prints (jam_frame_velocity: distance moved / m) is
 * the paper's velocity of jam_observe (moves / m; the road: forward / m),
 * step after step.  The speedy case is the one where "share of moving
 * particles" and the paper's velocity differ.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "expect.h"
#include "frame_moves.h"
#include "jamscope.h"

static void check_1d(const char *model, bool dual, const char *lattice, const char *init,
                     uint64_t n)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = model;
    cfg.dual = dual;
    cfg.lattice = lattice;
    cfg.init = init;
    cfg.n = strcmp(lattice, "ring") == 0 ? n : 0;
    cfg.window_first = -40;
    cfg.window_last = 200;
    cfg.horizon = 60;
    jam_sim *sim;
    struct jam_sim_error err;
    EXPECT(jam_sim_create_why(&cfg, &sim, &err) == JAM_OK, "%s %s: %s", model, init, err.why);
    if (!sim)
        return;
    uint64_t *moving = calloc(jam_ring_word_count(jam_sim_ring(sim)), sizeof *moving);
    for (int t = 0; t < 60; t++) {
        struct jam_frame f;
        EXPECT(jam_sim_frame(sim, JAM_FRAME_MOVING | JAM_FRAME_MOVES, &f) == JAM_OK, "frame");
        const jam_ring *x = jam_sim_ring(sim);
        EXPECT(f.sites == jam_ring_sites(x) && f.rows == 1 && f.occupied == jam_ring_words(x),
               "frame shape");
        struct jam_observables o;
        EXPECT(jam_sim_observe(sim, &o) == JAM_OK, "observe");
        double v = jam_observables_velocity(&o), fv = jam_frame_velocity(&f);
        EXPECT(fabs(v - fv) < 1e-12, "%s%s %s t=%d: caption velocity %.6f, paper's %.6f", model,
               dual ? " dual" : "", lattice, t, fv, v);
        EXPECT(f.move_count == o.particles, "one move a particle");
        uint64_t distance = 0;
        for (size_t i = 0; i < f.move_count; i++)
            distance += (uint64_t)(f.moves[i] < 0 ? -f.moves[i] : f.moves[i]);
        EXPECT(distance == o.moves, "%s %s t=%d: the moves add up to %llu, not %llu", model,
               lattice, t, (unsigned long long)distance, (unsigned long long)o.moves);
        if (strcmp(lattice, "ring") == 0) {
            jam_model_moving(jam_sim_model(sim), x, moving);
            EXPECT(memcmp(moving, f.moving, jam_ring_word_count(x) * 8) == 0, "moving mask");
            /* Where the frame alone knows, its per-site move agrees. */
            size_t rank = 0;
            for (size_t s = 0; s < f.sites; s++)
                if (jam_ring_get(x, s))
                    EXPECT(jam_frame_move(&f, s) == f.moves[rank++], "%s t=%d: site %zu",
                           model, t, s);
        }
        EXPECT(jam_sim_step(sim, 1) == JAM_OK, "step");
    }
    EXPECT(jam_sim_time(sim) == 60, "time");
    free(moving);
    jam_sim_destroy(sim);
}

static void check_road(const char *init, uint64_t n, uint64_t k)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = "road2d";
    cfg.init = init;
    cfg.n = n;
    cfg.k = k;
    jam_sim *sim;
    EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "road %s", init);
    if (!sim)
        return;
    EXPECT(strcmp(jam_sim_model_name(sim), "road2d") == 0 && jam_sim_rows(sim) == k, "road");
    for (int t = 0; t < 30; t++) {
        struct jam_frame f;
        EXPECT(jam_sim_frame(sim, JAM_FRAME_MOVING, &f) == JAM_OK, "road frame");
        struct jam_road_observables o;
        EXPECT(jam_sim_observe_road(sim, &o, NULL, NULL) == JAM_OK, "road observe");
        double v = o.particles ? (double)o.forward / (double)o.particles : 0;
        EXPECT(fabs(v - jam_frame_velocity(&f)) < 1e-12, "road t=%d: %.6f against %.6f", t,
               jam_frame_velocity(&f), v);
        EXPECT(jam_sim_particles(sim) == o.particles, "road particles");
        jam_sim_step(sim, 1);
    }
    jam_sim_destroy(sim);
}

/* The summary against a brute-force orbit: every state of a small ring
 * or road kept as a number, the first repeat found by comparison. */
static void check_summary(const char *model, const char *init, uint64_t n, uint64_t k)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = model;
    cfg.init = init;
    cfg.n = n;
    cfg.k = k;
    jam_sim *sim;
    EXPECT(jam_sim_create(&cfg, &sim) == JAM_OK, "summary sim %s", init);
    if (!sim)
        return;
    struct jam_sim_summary sum;
    EXPECT(jam_sim_summary(sim, 0, &sum) == JAM_OK, "summary of %s", init);
    enum { MAX = 4096 };
    static uint64_t seen[MAX];
    static uint64_t moved[MAX];
    size_t len = 0, mu = 0, lambda = 0;
    for (; len < MAX; len++) {
        uint64_t state = 0;
        for (size_t y = 0; y < k; y++)
            for (size_t x = 0; x < n; x++)
                state |= (uint64_t)jam_sim_site(sim, x, y) << (y * n + x);
        size_t j = 0;
        while (j < len && seen[j] != state)
            j++;
        if (j < len) {
            mu = j;
            lambda = len - j;
            break;
        }
        seen[len] = state;
        /* the velocity's numerator at this step, over m */
        if (jam_sim_is_road(sim)) {
            struct jam_road_observables o;
            jam_sim_observe_road(sim, &o, NULL, NULL);
            moved[len] = o.forward;
        } else {
            struct jam_observables o;
            jam_sim_observe(sim, &o);
            moved[len] = o.moves;
        }
        jam_sim_step(sim, 1);
    }
    uint64_t m = jam_sim_particles(sim);
    EXPECT(sum.transient == mu && sum.period == lambda, "%s %s: transient %llu period %llu, "
           "brute force %zu %zu", model, init, (unsigned long long)sum.transient,
           (unsigned long long)sum.period, mu, lambda);
    EXPECT(m == 0 || sum.velocity_num * m == moved[mu] * sum.velocity_den,
           "%s %s: velocity %llu/%llu, brute force %llu/%llu", model, init,
           (unsigned long long)sum.velocity_num, (unsigned long long)sum.velocity_den,
           (unsigned long long)moved[mu], (unsigned long long)m);
    jam_sim_destroy(sim);
}

int main(void)
{
    static const char *const small[] = { "0011011100010", "1011011100110", "1110000000000",
                                         "0111111111101", "1010101010101", "0000000000000" };
    for (size_t i = 0; i < sizeof small / sizeof small[0]; i++) {
        check_summary("slow", small[i], 13, 1);
        check_summary("speedy", small[i], 13, 1);
    }
    check_summary("road2d", "0110/1000/0001", 4, 3);
    check_summary("road2d", "110100/011000", 6, 2);
    check_summary("road2d", "blocked:k=1", 6, 3);
    static const char *const inits[] = { "random:rho=0.2,seed=3", "random:rho=0.45,seed=4",
                                         "random:rho=0.7,seed=5", "jam:m=40,at=7" };
    for (size_t i = 0; i < sizeof inits / sizeof inits[0]; i++) {
        check_1d("slow", false, "ring", inits[i], 300);
        check_1d("slow", true, "ring", inits[i], 300);
        check_1d("speedy", false, "ring", inits[i], 300);
    }
    check_1d("slow", false, "line", "sturmian:rho=0.4", 0);
    check_1d("speedy", false, "line", "random:rho=0.5,seed=2", 0);
    check_road("random:rho=0.4,seed=2", 40, 3);
    check_road("blocked:k=1", 24, 4);

    /* Bad configurations say which field is at fault. */
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    jam_sim *sim = (jam_sim *)&cfg;
    struct jam_sim_error err;
    cfg.init = "01a1";
    EXPECT(jam_sim_create_why(&cfg, &sim, &err) == JAM_EINVAL && !sim &&
               strcmp(err.field, "init") == 0, "a bad init: %s %s", err.field, err.why);
    cfg.init = "0101";
    cfg.model = "fast";
    EXPECT(jam_sim_create_why(&cfg, &sim, &err) == JAM_EINVAL && strcmp(err.field, "model") == 0,
           "an unknown model");
    cfg.model = "slow";
    cfg.tracers = 1;
    cfg.init = "0001";
    EXPECT(jam_sim_create_why(&cfg, &sim, &err) == JAM_EINVAL &&
               strcmp(err.field, "tracers") == 0, "a tracer with one particle");
    jam_sim_destroy(NULL);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
