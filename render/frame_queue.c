/*
 * One producer, one consumer, `slots` slots in a ring.  The counters are
 * atomics, so a hand-over costs no lock; a side with nothing to do spins a
 * little (the other side usually comes within microseconds: a frame of a
 * narrow diagram takes about one), then sleeps on the condition variable,
 * and the other side takes the lock to wake it only when it says it
 * sleeps.  Sleeping and waking follow one rule: the sleeper sets its flag
 * and then looks at the counter again under the lock, the waker moves the
 * counter and then looks at the flag (both sequentially consistent), so
 * one of the two always sees the other and no wake-up is lost.
 */
#include "frame_queue.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>

#define SPINS 2000

struct jam_frame_queue {
    pthread_mutex_t lock;
    pthread_cond_t changed;
    pthread_t thread;
    size_t slots, size;
    unsigned char *buf;       /* slots x size */
    _Alignas(64) atomic_uint_fast64_t pushed;
    _Alignas(64) atomic_uint_fast64_t taken;
    atomic_bool closed;       /* nothing more will be pushed */
    atomic_bool sleeping[2];  /* [0] the producer, [1] the consumer */
    atomic_int status;        /* the consumer's first failure */
    enum jam_status (*take)(void *ctx, void *slot);
    void *ctx;
};

enum { PRODUCER, CONSUMER };

static inline void relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

static bool consumer_may_go(struct jam_frame_queue *q)
{
    return atomic_load(&q->taken) != atomic_load(&q->pushed) || atomic_load(&q->closed);
}

static bool producer_may_go(struct jam_frame_queue *q)
{
    return atomic_load(&q->pushed) - atomic_load(&q->taken) < q->slots ||
           atomic_load(&q->status) != JAM_OK;
}

/* Waits until may_go(q): spinning, then asleep. */
static void wait_for(struct jam_frame_queue *q, int who, bool (*may_go)(struct jam_frame_queue *))
{
    for (int i = 0; i < SPINS; i++) {
        if (may_go(q))
            return;
        relax();
    }
    pthread_mutex_lock(&q->lock);
    atomic_store(&q->sleeping[who], true);
    while (!may_go(q))
        pthread_cond_wait(&q->changed, &q->lock);
    atomic_store(&q->sleeping[who], false);
    pthread_mutex_unlock(&q->lock);
}

/* Wakes `who` if it sleeps (after the caller moved a counter or a flag). */
static void wake(struct jam_frame_queue *q, int who)
{
    if (atomic_load(&q->sleeping[who])) {
        pthread_mutex_lock(&q->lock);
        pthread_cond_broadcast(&q->changed);
        pthread_mutex_unlock(&q->lock);
    }
}

static void *consume(void *arg)
{
    struct jam_frame_queue *q = arg;
    for (;;) {
        wait_for(q, CONSUMER, consumer_may_go);
        uint64_t taken = atomic_load(&q->taken);
        if (taken == atomic_load(&q->pushed))
            break; /* closed, and every slot taken */
        enum jam_status st = q->take(q->ctx, q->buf + (taken % q->slots) * q->size);
        if (st != JAM_OK)
            atomic_store(&q->status, st);
        atomic_store(&q->taken, taken + 1);
        wake(q, PRODUCER);
        if (st != JAM_OK)
            break;
    }
    return NULL;
}

struct jam_frame_queue *jam_frame_queue_start(size_t slots, size_t size,
                                  enum jam_status (*take)(void *ctx, void *slot), void *ctx)
{
    struct jam_frame_queue *q = calloc(1, sizeof *q);
    if (!q)
        return NULL;
    q->slots = slots;
    q->size = size;
    q->take = take;
    q->ctx = ctx;
    atomic_init(&q->pushed, 0);
    atomic_init(&q->taken, 0);
    atomic_init(&q->closed, false);
    atomic_init(&q->sleeping[PRODUCER], false);
    atomic_init(&q->sleeping[CONSUMER], false);
    atomic_init(&q->status, JAM_OK);
    if (size && slots > SIZE_MAX / size)
        goto fail;
    q->buf = malloc(slots * size);
    if (!q->buf)
        goto fail;
    pthread_mutex_init(&q->lock, NULL);
    pthread_cond_init(&q->changed, NULL);
    if (pthread_create(&q->thread, NULL, consume, q) != 0) {
        pthread_mutex_destroy(&q->lock);
        pthread_cond_destroy(&q->changed);
        goto fail;
    }
    return q;
fail:
    free(q->buf);
    free(q);
    return NULL;
}

void *jam_frame_queue_slot(struct jam_frame_queue *q)
{
    wait_for(q, PRODUCER, producer_may_go);
    if (atomic_load(&q->status) != JAM_OK)
        return NULL;
    return q->buf + (atomic_load(&q->pushed) % q->slots) * q->size;
}

void jam_frame_queue_push(struct jam_frame_queue *q)
{
    atomic_fetch_add(&q->pushed, 1);
    wake(q, CONSUMER);
}

enum jam_status jam_frame_queue_finish(struct jam_frame_queue *q)
{
    atomic_store(&q->closed, true);
    wake(q, CONSUMER);
    pthread_join(q->thread, NULL);
    enum jam_status st = (enum jam_status)atomic_load(&q->status);
    pthread_mutex_destroy(&q->lock);
    pthread_cond_destroy(&q->changed);
    free(q->buf);
    free(q);
    return st;
}
