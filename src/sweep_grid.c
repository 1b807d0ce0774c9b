/*
 * A sweep's grid on threads (jam_sweep_*): every point is independent and
 * pure (sweep.c), so workers take the next index from an atomic counter
 * and write their own slot; the results are ordered by index, hence the
 * same for any thread count.
 *
 * The workers are detached and, like the caller, hold a reference to the
 * sweep: a run the caller stops (its progress callback says so) returns at
 * once, the points under way finish on their own, and the last reference
 * frees the memory, whoever holds it.  `jamscope sweep` and Python's
 * jamscope.sweep are two users of this one engine.
 */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "jamscope.h"

struct jam_sweep {
    struct jam_sweep_config cfg;
    double *rhos, *alphas, *betas;
    size_t total;
    struct jam_sweep_result *results;
    struct jam_sweep_random *randoms;
    struct jam_sweep_open *opens;
    uint8_t *state;                  /* per point: 0 to do, 1 done, 2 skipped */
    void (*done)(void *ctx, size_t point);
    void *done_ctx;
    atomic_size_t next, finished;
    atomic_bool stop, failed;
    atomic_uint refs;
    pthread_mutex_t lock;            /* one done() at a time; the wake-up */
    pthread_cond_t wake;
};

void jam_sweep_config_defaults(struct jam_sweep_config *cfg)
{
    *cfg = (struct jam_sweep_config){ .kind = JAM_SWEEP_RING, .model = { JAM_RULE_SLOW, false },
                                      .ks = { 1 }, .k_count = 1,
                                      .lanes = { JAM_LANE_LEFT_FIRST }, .lane_count = 1,
                                      .seeds = 1, .start = JAM_START_RANDOM };
    jam_road_rules_defaults(&cfg->rules);
    jam_nasch_params_defaults(&cfg->nasch);
}

void jam_run_options_defaults(struct jam_run_options *opt)
{
    *opt = (struct jam_run_options){ 0 };
}

static void release(jam_sweep *sw)
{
    if (atomic_fetch_sub(&sw->refs, 1) != 1)
        return;
    pthread_mutex_destroy(&sw->lock);
    pthread_cond_destroy(&sw->wake);
    free(sw->rhos);
    free(sw->alphas);
    free(sw->betas);
    free(sw->results);
    free(sw->randoms);
    free(sw->opens);
    free(sw->state);
    free(sw);
}

/* An open sweep's (alpha, beta) grid: rates in (0, 1]. */
static enum jam_status check_open(const struct jam_sweep_config *c)
{
    if (!c->alphas || !c->betas || !c->alpha_count || !c->beta_count || c->n < 2 ||
        !c->seeds || !c->steps || c->warmup > c->steps ||
        jam_nasch_check(&c->nasch, NULL, 0) != JAM_OK)
        return JAM_EINVAL;
    for (size_t i = 0; i < c->alpha_count + c->beta_count; i++) {
        double r = i < c->alpha_count ? c->alphas[i] : c->betas[i - c->alpha_count];
        if (!(r > 0 && r <= 1))
            return JAM_ERANGE;
    }
    return JAM_OK;
}

static enum jam_status check_config(const struct jam_sweep_config *c)
{
    if (c->kind == JAM_SWEEP_OPEN)
        return check_open(c);
    if (c->kind > JAM_SWEEP_RANDOM || !c->rhos || !c->rho_count || !c->n || !c->seeds)
        return JAM_EINVAL;
    for (size_t i = 0; i < c->rho_count; i++)
        if (!(c->rhos[i] >= 0 && c->rhos[i] <= 1))
            return JAM_ERANGE;
    bool road = c->kind == JAM_SWEEP_ROAD;
    if ((road ? c->k_count : 1) > JAM_SWEEP_VARIANTS ||
        (road ? c->lane_count : 1) > JAM_SWEEP_VARIANTS || (road && (!c->k_count ||
                                                                     !c->lane_count)))
        return JAM_ERANGE;
    for (size_t i = 0; road && i < c->k_count; i++)
        if (!c->ks[i])
            return JAM_ERANGE;
    if (c->kind == JAM_SWEEP_RANDOM &&
        (!c->steps || c->warmup > c->steps || jam_nasch_check(&c->nasch, NULL, 0) != JAM_OK))
        return JAM_EINVAL;
    return JAM_OK;
}

enum jam_status jam_sweep_create(const struct jam_sweep_config *cfg, jam_sweep **out)
{
    *out = NULL;
    enum jam_status st = check_config(cfg);
    if (st != JAM_OK)
        return st;
    size_t variants = cfg->kind == JAM_SWEEP_ROAD ? cfg->k_count * cfg->lane_count
                      : cfg->kind == JAM_SWEEP_OPEN ? cfg->alpha_count : 1;
    size_t across = cfg->kind == JAM_SWEEP_OPEN ? cfg->beta_count : cfg->rho_count;
    if (cfg->seeds > SIZE_MAX / across / variants ||
        (cfg->seed_first && cfg->seeds - 1 > UINT64_MAX - cfg->seed_first))
        return JAM_ERANGE;
    size_t total = jam_sweep_config_points(cfg);
    jam_sweep *sw = calloc(1, sizeof *sw);
    if (!sw)
        return JAM_ENOMEM;
    sw->cfg = *cfg;
    sw->total = total;
    bool open = cfg->kind == JAM_SWEEP_OPEN;
    sw->rhos = open ? NULL : malloc(cfg->rho_count * sizeof *sw->rhos);
    sw->alphas = open ? malloc(cfg->alpha_count * sizeof *sw->alphas) : NULL;
    sw->betas = open ? malloc(cfg->beta_count * sizeof *sw->betas) : NULL;
    sw->state = calloc(total, 1);
    if (cfg->kind == JAM_SWEEP_RANDOM)
        sw->randoms = calloc(total, sizeof *sw->randoms);
    else if (open)
        sw->opens = calloc(total, sizeof *sw->opens);
    else
        sw->results = calloc(total, sizeof *sw->results);
    if ((open ? !sw->alphas || !sw->betas : !sw->rhos) || !sw->state ||
        (!sw->randoms && !sw->results && !sw->opens)) {
        free(sw->rhos);
        free(sw->alphas);
        free(sw->betas);
        free(sw->state);
        free(sw->randoms);
        free(sw->results);
        free(sw->opens);
        free(sw);
        return JAM_ENOMEM;
    }
    if (open) {
        memcpy(sw->alphas, cfg->alphas, cfg->alpha_count * sizeof *sw->alphas);
        memcpy(sw->betas, cfg->betas, cfg->beta_count * sizeof *sw->betas);
    } else {
        memcpy(sw->rhos, cfg->rhos, cfg->rho_count * sizeof *sw->rhos);
    }
    sw->cfg.rhos = sw->rhos;
    sw->cfg.alphas = sw->alphas;
    sw->cfg.betas = sw->betas;
    atomic_init(&sw->next, 0);
    atomic_init(&sw->finished, 0);
    atomic_init(&sw->stop, false);
    atomic_init(&sw->failed, false);
    atomic_init(&sw->refs, 1);
    pthread_mutex_init(&sw->lock, NULL);
    pthread_cond_init(&sw->wake, NULL);
    *out = sw;
    return JAM_OK;
}

void jam_sweep_destroy(jam_sweep *sw)
{
    if (!sw)
        return;
    atomic_store(&sw->stop, true);
    release(sw);
}

size_t jam_sweep_points(const jam_sweep *sw)
{
    return sw->total;
}

size_t jam_sweep_config_points(const struct jam_sweep_config *cfg)
{
    if (cfg->kind == JAM_SWEEP_OPEN)
        return cfg->alpha_count * cfg->beta_count * (size_t)cfg->seeds;
    size_t variants = cfg->kind == JAM_SWEEP_ROAD ? cfg->k_count * cfg->lane_count : 1;
    return variants * cfg->rho_count * (size_t)cfg->seeds;
}

static uint64_t first_seed(const struct jam_sweep_config *cfg)
{
    return cfg->seed_first ? cfg->seed_first : 1;
}

void jam_sweep_config_point(const struct jam_sweep_config *cfg, size_t i,
                            struct jam_sweep_index *out)
{
    if (cfg->kind == JAM_SWEEP_OPEN) {
        size_t cell = i / cfg->seeds;
        *out = (struct jam_sweep_index){ .alpha = cfg->alphas[cell / cfg->beta_count],
                                         .beta = cfg->betas[cell % cfg->beta_count],
                                         .seed = first_seed(cfg) + i % cfg->seeds,
                                         .k = 1,
                                         .lanes = JAM_LANE_LEFT_FIRST };
        return;
    }
    const size_t per_variant = cfg->rho_count * (size_t)cfg->seeds;
    const bool road = cfg->kind == JAM_SWEEP_ROAD;
    out->alpha = out->beta = 0;
    out->rho = cfg->rhos[(i / cfg->seeds) % cfg->rho_count];
    out->seed = first_seed(cfg) + i % cfg->seeds;
    out->k = road ? cfg->ks[i / per_variant / cfg->lane_count] : 1;
    out->lanes = road ? cfg->lanes[i / per_variant % cfg->lane_count] : JAM_LANE_LEFT_FIRST;
}

/* Point i by the sweep's own copy of the densities. */
static struct jam_sweep_index point_of(const jam_sweep *sw, size_t i)
{
    struct jam_sweep_index at;
    jam_sweep_config_point(&sw->cfg, i, &at);
    return at;
}

double jam_sweep_rho(const jam_sweep *sw, size_t i)
{
    return point_of(sw, i).rho;
}

uint64_t jam_sweep_seed(const jam_sweep *sw, size_t i)
{
    return point_of(sw, i).seed;
}

size_t jam_sweep_k(const jam_sweep *sw, size_t i)
{
    return point_of(sw, i).k;
}

enum jam_lane_change jam_sweep_lanes(const jam_sweep *sw, size_t i)
{
    return point_of(sw, i).lanes;
}

double jam_sweep_alpha(const jam_sweep *sw, size_t i)
{
    return point_of(sw, i).alpha;
}

double jam_sweep_beta(const jam_sweep *sw, size_t i)
{
    return point_of(sw, i).beta;
}

void jam_sweep_skip(jam_sweep *sw, size_t i)
{
    if (i < sw->total && sw->state[i] == 0)
        sw->state[i] = 2;
}

void jam_sweep_on_point(jam_sweep *sw, void (*done)(void *ctx, size_t point), void *ctx)
{
    sw->done = done;
    sw->done_ctx = ctx;
}

const struct jam_sweep_result *jam_sweep_result(const jam_sweep *sw, size_t i)
{
    return i < sw->total && sw->results && sw->state[i] == 1 ? &sw->results[i] : NULL;
}

const struct jam_sweep_random *jam_sweep_random_result(const jam_sweep *sw, size_t i)
{
    return i < sw->total && sw->randoms && sw->state[i] == 1 ? &sw->randoms[i] : NULL;
}

const struct jam_sweep_open *jam_sweep_open_result(const jam_sweep *sw, size_t i)
{
    return i < sw->total && sw->opens && sw->state[i] == 1 ? &sw->opens[i] : NULL;
}

static enum jam_status compute(jam_sweep *sw, size_t i)
{
    const struct jam_sweep_config *c = &sw->cfg;
    double rho = jam_sweep_rho(sw, i);
    uint64_t seed = jam_sweep_seed(sw, i);
    switch (c->kind) {
    case JAM_SWEEP_OPEN: {
        struct jam_sweep_index at = point_of(sw, i);
        return jam_sweep_open_point(&c->nasch, c->n, at.alpha, at.beta, seed, c->warmup,
                                    c->steps, &sw->opens[i]);
    }
    case JAM_SWEEP_RANDOM:
        return jam_sweep_random_point(&c->nasch, c->n, rho, c->start, seed, c->warmup, c->steps,
                                      c->tracers, &sw->randoms[i]);
    case JAM_SWEEP_ROAD: {
        struct jam_road_rules rules = c->rules;
        rules.lanes = jam_sweep_lanes(sw, i);
        return jam_sweep_road_point(&rules, c->n, jam_sweep_k(sw, i), rho, seed, c->steps,
                                    &sw->results[i]);
    }
    case JAM_SWEEP_RING:
        break;
    }
    return jam_sweep_point(&c->model, c->n, rho, seed, c->steps, c->tracers, &sw->results[i]);
}

static void work(jam_sweep *sw)
{
    for (;;) {
        size_t i = atomic_fetch_add(&sw->next, 1);
        if (i >= sw->total)
            break;
        if (sw->state[i] != 2 && !atomic_load(&sw->stop) && !atomic_load(&sw->failed)) {
            if (compute(sw, i) == JAM_ENOMEM) {
                atomic_store(&sw->failed, true);
            } else {
                pthread_mutex_lock(&sw->lock);
                sw->state[i] = 1;
                if (sw->done && !atomic_load(&sw->stop))
                    sw->done(sw->done_ctx, i);
                pthread_mutex_unlock(&sw->lock);
            }
        }
        pthread_mutex_lock(&sw->lock);
        atomic_fetch_add(&sw->finished, 1);
        pthread_cond_signal(&sw->wake);
        pthread_mutex_unlock(&sw->lock);
    }
}

static void *worker(void *arg)
{
    work(arg);
    release(arg);
    return NULL;
}

/* Waits for the workers, about 20 ms at a time, asking the caller. */
static bool wait_all(jam_sweep *sw, const struct jam_run_options *opt)
{
    pthread_mutex_lock(&sw->lock);
    while (atomic_load(&sw->finished) < sw->total) {
        struct timespec t;
        clock_gettime(CLOCK_REALTIME, &t);
        t.tv_nsec += 20000000L;
        if (t.tv_nsec >= 1000000000L) {
            t.tv_sec++;
            t.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&sw->wake, &sw->lock, &t);
        if (opt && opt->progress) {
            size_t done = atomic_load(&sw->finished);
            pthread_mutex_unlock(&sw->lock);
            if (opt->progress(opt->ctx, done, sw->total))
                return false;
            pthread_mutex_lock(&sw->lock);
        }
    }
    pthread_mutex_unlock(&sw->lock);
    return true;
}

enum jam_status jam_sweep_run(jam_sweep *sw, const struct jam_run_options *opt)
{
    atomic_store(&sw->next, 0);
    atomic_store(&sw->finished, 0);
    atomic_store(&sw->stop, false);
    atomic_store(&sw->failed, false);
    unsigned threads = opt ? opt->threads : 0;
    if (!threads) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (unsigned)cores : 1;
    }
    if (threads > sw->total)
        threads = sw->total ? (unsigned)sw->total : 1;
    unsigned started = 0;
    atomic_fetch_add(&sw->refs, threads);
    for (; started < threads; started++) {
        pthread_t id;
        if (pthread_create(&id, NULL, worker, sw) != 0)
            break;
        pthread_detach(id);
    }
    atomic_fetch_sub(&sw->refs, threads - started);
    if (started == 0)
        work(sw); /* no threads to be had: here */
    if (!wait_all(sw, opt)) {
        atomic_store(&sw->stop, true);
        return JAM_ECANCELED;
    }
    if (opt && opt->progress)
        opt->progress(opt->ctx, sw->total, sw->total);
    return atomic_load(&sw->failed) ? JAM_ENOMEM : JAM_OK;
}
