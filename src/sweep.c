/*
 * One point of a density sweep (jam_sweep_point): the configuration, its
 * periodic regime (Brent) or T steps, the exact velocity there, and
 * optionally the tracers' exact asymptotic speeds.  Pure and reentrant,
 * so a sweep can run its points on any number of threads and get the same
 * numbers.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ring_internal.h"

uint64_t jam_sweep_particles(double rho, size_t n)
{
    double want = floor(rho * (double)n + 0.5);
    return !(want >= 0) ? 0 : want > (double)n ? n : (uint64_t)want;
}

enum jam_status jam_sweep_point(const struct jam_model *model, size_t n, double rho,
                                uint64_t seed, uint64_t steps, bool tracers,
                                struct jam_sweep_result *out)
{
    *out = (struct jam_sweep_result){ .v_den = 1, .fw_den = 1, .bw_den = 1 };
    uint64_t m = jam_sweep_particles(rho, n);
    struct jam_init_spec spec = { .kind = JAM_INIT_RANDOM_M, .m = m, .seed = seed };
    jam_ring *x = jam_ring_new(n), *y = jam_ring_new(n);
    enum jam_status st = JAM_ENOMEM;
    if (!x || !y)
        goto out;
    jam_init_fill(&spec, x);
    out->m = m;
    uint64_t run = steps;
    if (!steps) {
        st = jam_cycle_find(model, x, 16 * (uint64_t)n + 1024, &out->transient, &out->period);
        if (st != JAM_OK)
            goto out;
        out->periodic = true;
        run = out->transient;
    }
    jam_ring_copy(y, x);
    if ((st = jam_model_advance(model, y, run)) != JAM_OK)
        goto out;
    struct jam_observables o;
    jam_observe(model, y, &o);
    jam_observables_velocity_exact(&o, &out->v_num, &out->v_den);
    st = JAM_OK;
    if (tracers && m >= 2) {
        uint64_t mu, lambda, limit = (uint64_t)n * n * 4 + 4096;
        jam_init_fill(&spec, x);
        st = jam_tracer_speed(model, x, 0, JAM_FORWARD, limit, &out->fw_num, &out->fw_den,
                              &mu, &lambda);
        if (st == JAM_OK)
            st = jam_tracer_speed(model, x, 0, JAM_BACKWARD, limit, &out->bw_num,
                                  &out->bw_den, &mu, &lambda);
        out->tracers = st == JAM_OK;
    }
out:
    jam_ring_destroy(x);
    jam_ring_destroy(y);
    return st;
}

enum jam_status jam_sweep_road_point(const struct jam_road_rules *rules, size_t n, size_t k,
                                     double rho, uint64_t seed, uint64_t steps,
                                     struct jam_sweep_result *out)
{
    *out = (struct jam_sweep_result){ .v_den = 1, .fw_den = 1, .bw_den = 1 };
    uint64_t per_row = jam_sweep_particles(rho, n);
    char init[64];
    snprintf(init, sizeof init, "random:m=%llu,seed=%llu", (unsigned long long)per_row,
             (unsigned long long)seed);
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = jam_model_kind_name(JAM_MODEL_ROAD2D);
    cfg.n = n;
    cfg.k = k;
    cfg.init = init;
    cfg.dual = rules->dual;
    cfg.rows = rules->rows;
    cfg.lane_change = rules->lanes;
    cfg.threads = 1;
    jam_sim *sim;
    enum jam_status st = jam_sim_create(&cfg, &sim);
    if (st != JAM_OK)
        return st;
    out->m = jam_sim_particles(sim);
    if (steps) {
        if ((st = jam_sim_step(sim, steps)) == JAM_OK) {
            struct jam_road_observables o;
            if ((st = jam_sim_observe_road(sim, &o, NULL, NULL)) == JAM_OK)
                jam_observables_velocity_exact(
                    &(struct jam_observables){ .particles = o.particles, .moves = o.forward },
                    &out->v_num, &out->v_den);
        }
    } else {
        struct jam_sim_summary sum;
        if ((st = jam_sim_summary(sim, 0, &sum)) == JAM_OK) {
            out->periodic = true;
            out->transient = sum.transient;
            out->period = sum.period;
            out->v_num = sum.velocity_num;
            out->v_den = sum.velocity_den;
        }
    }
    jam_sim_destroy(sim);
    return st == JAM_ELIMIT ? JAM_OK : st;
}

enum jam_status jam_sweep_random_point(const struct jam_nasch_params *params, size_t n,
                                       double rho, enum jam_start start, uint64_t seed,
                                       uint64_t warmup, uint64_t steps, bool tracers,
                                       struct jam_sweep_random *out)
{
    *out = (struct jam_sweep_random){ 0 };
    if (warmup > steps || n == 0)
        return JAM_EINVAL;
    uint64_t m = jam_sweep_particles(rho, n);
    char init[96];
    if (start == JAM_START_REGULAR)
        snprintf(init, sizeof init, "sturmian:rho=%llu/%llu", (unsigned long long)m,
                 (unsigned long long)n);
    else if (start == JAM_START_JAM)
        snprintf(init, sizeof init, "jam:m=%llu", (unsigned long long)m);
    else
        snprintf(init, sizeof init, "random:m=%llu,seed=%llu", (unsigned long long)m,
                 (unsigned long long)seed);
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = jam_model_kind_name(JAM_MODEL_NASCH);
    cfg.n = n;
    cfg.init = init;
    cfg.nasch = *params;
    cfg.nasch.seed = seed;
    cfg.threads = 1;
    tracers = tracers && m >= 2;
    if (tracers) {
        cfg.tracers = 2;
        cfg.tracer_dir[0] = JAM_FORWARD;
        cfg.tracer_dir[1] = JAM_BACKWARD;
    }
    jam_sim *sim;
    enum jam_status st = jam_sim_create(&cfg, &sim);
    if (st != JAM_OK)
        return st;
    out->m = m;
    struct jam_batches v, f;
    jam_batches_init(&v, steps - warmup + 1, JAM_BATCHES);
    jam_batches_init(&f, steps - warmup + 1, JAM_BATCHES);
    int64_t s0[2] = { 0, 0 };
    /* The warmup without looking; then each step's moves (the next step
     * is computed once, for the look and the step). */
    if (!tracers)
        st = jam_sim_step(sim, warmup);
    else
        for (uint64_t t = 0; t < warmup && st == JAM_OK; t++)
            st = jam_sim_step(sim, 1);
    for (uint64_t t = warmup; st == JAM_OK; t++) {
        if (t == warmup && tracers)
            for (int i = 0; i < 2; i++)
                s0[i] = jam_sim_tracer(sim, (size_t)i)->s;
        uint64_t moves = 0;
        if (m && (st = jam_sim_next_moves(sim, &moves)) != JAM_OK)
            break;
        jam_batches_add(&v, m ? (double)moves / (double)m : 0);
        jam_batches_add(&f, (double)moves / (double)n);
        if (t == steps)
            break;
        st = jam_sim_step(sim, 1);
    }
    if (st == JAM_OK) {
        struct jam_mean mv, mf;
        jam_batches_result(&v, &mv);
        jam_batches_result(&f, &mf);
        out->velocity = mv.mean;
        out->velocity_se = mv.se;
        out->flow = mf.mean;
        out->flow_se = mf.se;
        if (tracers && steps > warmup) {
            out->tracers = true;
            double span = (double)(steps - warmup);
            out->tracer_forward = (double)(jam_sim_tracer(sim, 0)->s - s0[0]) / span;
            out->tracer_backward = (double)(jam_sim_tracer(sim, 1)->s - s0[1]) / span;
        }
    }
    jam_sim_destroy(sim);
    return st;
}

/* Mean and standard error of k independent values: batch means with one
 * value a batch. */
static void mean_se(const double *x, size_t k, double *mean, double *se)
{
    struct jam_mean m;
    jam_batch_means(x, k, (unsigned)k, &m);
    *mean = m.mean;
    *se = m.se;
}

void jam_sweep_random_mean(const struct jam_sweep_random *r, size_t k,
                           struct jam_sweep_mean *out)
{
    double *x = calloc(4 * k + 4, sizeof *x);
    *out = (struct jam_sweep_mean){ .velocity = NAN, .velocity_se = NAN, .flow = NAN,
                                    .flow_se = NAN, .forward = NAN, .forward_se = NAN,
                                    .backward = NAN, .backward_se = NAN };
    if (!x)
        return;
    out->tracers = true;
    for (size_t i = 0; i < k; i++) {
        x[i] = r[i].velocity;
        x[k + i] = r[i].flow;
        x[2 * k + i] = r[i].tracer_forward;
        x[3 * k + i] = r[i].tracer_backward;
        out->tracers = out->tracers && r[i].tracers;
    }
    mean_se(x, k, &out->velocity, &out->velocity_se);
    mean_se(x + k, k, &out->flow, &out->flow_se);
    if (k == 1) {
        out->velocity_se = r[0].velocity_se;
        out->flow_se = r[0].flow_se;
    }
    if (out->tracers) {
        mean_se(x + 2 * k, k, &out->forward, &out->forward_se);
        mean_se(x + 3 * k, k, &out->backward, &out->backward_se);
    }
    free(x);
}

enum jam_status jam_sweep_open_point(const struct jam_nasch_params *model, size_t n,
                                     double alpha, double beta, uint64_t seed, uint64_t warmup,
                                     uint64_t steps, struct jam_sweep_open *out)
{
    *out = (struct jam_sweep_open){ 0 };
    if (warmup > steps || n < 2)
        return JAM_EINVAL;
    jam_sim *sim;
    enum jam_status st = jam_sim_open_create(model, n, alpha, beta, seed, &sim);
    if (st != JAM_OK)
        return st;
    struct jam_batches c, b;
    jam_batches_init(&c, steps - warmup + 1, JAM_BATCHES);
    jam_batches_init(&b, steps - warmup + 1, JAM_BATCHES);
    size_t lo = n / 4, hi = 3 * n / 4;
    st = jam_sim_step(sim, warmup);
    for (uint64_t t = warmup; st == JAM_OK; t++) {
        struct jam_open_flow f;
        if ((st = jam_sim_open_flow(sim, &f)) != JAM_OK)
            break;
        jam_batches_add(&c, (double)f.middle);
        jam_batches_add(&b, (double)jam_ring_count_range(jam_sim_ring(sim), lo, hi) /
                                (double)(hi - lo));
        if (t == steps)
            break;
        st = jam_sim_step(sim, 1);
    }
    jam_sim_destroy(sim);
    if (st != JAM_OK)
        return st;
    struct jam_mean mc, mb;
    jam_batches_result(&c, &mc);
    jam_batches_result(&b, &mb);
    *out = (struct jam_sweep_open){ mc.mean, mc.batches >= 2 ? mc.se : NAN, mb.mean,
                                    mb.batches >= 2 ? mb.se : NAN };
    return JAM_OK;
}

void jam_sweep_open_mean(const struct jam_sweep_open *r, size_t k, struct jam_sweep_open *out)
{
    *out = (struct jam_sweep_open){ NAN, NAN, NAN, NAN };
    double *x = calloc(2 * k + 2, sizeof *x);
    if (!x)
        return;
    for (size_t i = 0; i < k; i++) {
        x[i] = r[i].current;
        x[k + i] = r[i].bulk_density;
    }
    mean_se(x, k, &out->current, &out->current_se);
    mean_se(x + k, k, &out->bulk_density, &out->bulk_density_se);
    if (k == 1) {
        out->current_se = r[0].current_se;
        out->bulk_density_se = r[0].bulk_density_se;
    }
    free(x);
}
