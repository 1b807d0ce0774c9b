/*
 * One ring stepped by several threads: each takes a contiguous share of
 * the output words (every word depends only on its own and its two
 * neighbours', so the shares are independent).  The threads are made once
 * and wait for the next step spinning briefly, then asleep.
 */
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

#include "rule.h"

#define STEPPER_MAX 64

struct jam_stepper {
    struct jam_model model;
    unsigned threads;
    pthread_t id[STEPPER_MAX];
    /* A step starts when gen moves on; workers spin a little for it (the
     * next step usually comes within microseconds), then sleep on wake. */
    atomic_uint_fast64_t gen;
    atomic_uint finished;  /* workers done with the current step */
    pthread_mutex_t lock;
    pthread_cond_t wake;
    const struct jam_ring *src;
    struct jam_ring *dst;
    unsigned steps;  /* of the current pass: 1, or up to JAM_PASS_STEPS */
    atomic_bool stop;
};

#define SPINS 4096

static inline void relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

struct share {
    jam_stepper *s;
    unsigned k;
};

static void step_share(jam_stepper *s, unsigned k)
{
    size_t words = s->src->words, per = words / s->threads, rem = words % s->threads;
    size_t first = k * per + (k < rem ? k : rem), end = first + per + (k < rem ? 1 : 0);
    if (first == end)
        return;
    if (s->steps > 1)
        jam_model_advance_words(&s->model, s->src, s->dst, s->steps, first, end);
    else
        jam_rule_ops_of(s->model.rule)->step_words(s->src, s->dst, s->model.dual, first, end);
}

static void *worker(void *arg)
{
    struct share *sh = arg;
    jam_stepper *s = sh->s;
    uint_fast64_t seen = 0;
    for (;;) {
        uint_fast64_t g = atomic_load_explicit(&s->gen, memory_order_acquire);
        for (int spin = 0; g == seen && spin < SPINS; spin++) {
            relax();
            g = atomic_load_explicit(&s->gen, memory_order_acquire);
        }
        if (g == seen) {
            pthread_mutex_lock(&s->lock);
            while ((g = atomic_load_explicit(&s->gen, memory_order_acquire)) == seen)
                pthread_cond_wait(&s->wake, &s->lock);
            pthread_mutex_unlock(&s->lock);
        }
        seen = g;
        if (atomic_load(&s->stop)) {
            free(sh);
            return NULL;
        }
        step_share(s, sh->k);
        atomic_fetch_add_explicit(&s->finished, 1, memory_order_release);
    }
}

/* Starts the next step (or the stop) on every worker. */
static void release_workers(jam_stepper *s)
{
    pthread_mutex_lock(&s->lock);
    atomic_fetch_add_explicit(&s->gen, 1, memory_order_release);
    pthread_cond_broadcast(&s->wake);
    pthread_mutex_unlock(&s->lock);
}

jam_stepper *jam_stepper_new(const struct jam_model *model, unsigned threads)
{
    if (threads < 1)
        threads = 1;
    if (threads > STEPPER_MAX)
        threads = STEPPER_MAX;
    jam_stepper *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->model = *model;
    s->threads = threads;
    atomic_init(&s->gen, 0);
    atomic_init(&s->finished, 0);
    atomic_init(&s->stop, false);
    pthread_mutex_init(&s->lock, NULL);
    pthread_cond_init(&s->wake, NULL);
    unsigned started = 1;
    for (; started < threads; started++) {
        struct share *sh = malloc(sizeof *sh);
        if (!sh)
            break;
        *sh = (struct share){ s, started };
        if (pthread_create(&s->id[started], NULL, worker, sh) != 0) {
            free(sh);
            break;
        }
    }
    if (started < threads) {
        /* Fewer threads than asked: stop those started, run alone. */
        s->threads = started;
        jam_stepper_destroy(s);
        s = calloc(1, sizeof *s);
        if (!s)
            return NULL;
        s->model = *model;
        s->threads = 1;
        pthread_mutex_init(&s->lock, NULL);
        pthread_cond_init(&s->wake, NULL);
    }
    return s;
}

void jam_stepper_step(jam_stepper *s, const jam_ring *src, jam_ring *dst)
{
    jam_stepper_advance(s, src, dst, 1);
}

void jam_stepper_advance(jam_stepper *s, const jam_ring *src, jam_ring *dst, unsigned steps)
{
    if (s->threads == 1) {
        jam_model_advance_pass(&s->model, src, dst, steps);
        return;
    }
    s->src = src;
    s->dst = dst;
    s->steps = steps;
    atomic_store_explicit(&s->finished, 0, memory_order_relaxed);
    release_workers(s);
    step_share(s, 0);
    /* The shares are equal: the others finish about when this one does. */
    while (atomic_load_explicit(&s->finished, memory_order_acquire) < s->threads - 1)
        relax();
}

unsigned jam_stepper_threads(const jam_stepper *s)
{
    return s->threads;
}

void jam_stepper_destroy(jam_stepper *s)
{
    if (!s)
        return;
    if (s->threads > 1) {
        atomic_store(&s->stop, true);
        release_workers(s);
        for (unsigned k = 1; k < s->threads; k++)
            pthread_join(s->id[k], NULL);
    }
    pthread_mutex_destroy(&s->lock);
    pthread_cond_destroy(&s->wake);
    free(s);
}

enum jam_status jam_stepper_create(const struct jam_model *model, unsigned threads,
                                   jam_stepper **stepper)
{
    *stepper = jam_stepper_new(model, threads);
    return *stepper ? JAM_OK : JAM_ENOMEM;
}
