#include "queue.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>

struct cli_queue {
    pthread_mutex_t lock;
    pthread_cond_t changed;
    pthread_t thread;
    size_t slots, size;
    unsigned char *buf;       /* slots x size */
    uint64_t pushed, taken;
    bool closed;              /* nothing more will be pushed */
    enum jam_status status;   /* the consumer's first failure */
    enum jam_status (*take)(void *ctx, void *slot);
    void *ctx;
};

static void *consume(void *arg)
{
    struct cli_queue *q = arg;
    pthread_mutex_lock(&q->lock);
    for (;;) {
        while (q->taken == q->pushed && !q->closed)
            pthread_cond_wait(&q->changed, &q->lock);
        if (q->taken == q->pushed)
            break;
        void *slot = q->buf + (q->taken % q->slots) * q->size;
        pthread_mutex_unlock(&q->lock);
        enum jam_status st = q->take(q->ctx, slot);
        pthread_mutex_lock(&q->lock);
        q->taken++;
        if (st != JAM_OK && q->status == JAM_OK)
            q->status = st;
        pthread_cond_broadcast(&q->changed);
        if (st != JAM_OK)
            break;
    }
    pthread_mutex_unlock(&q->lock);
    return NULL;
}

struct cli_queue *cli_queue_start(size_t slots, size_t size,
                                  enum jam_status (*take)(void *ctx, void *slot), void *ctx)
{
    struct cli_queue *q = calloc(1, sizeof *q);
    if (!q)
        return NULL;
    q->slots = slots;
    q->size = size;
    q->take = take;
    q->ctx = ctx;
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

void *cli_queue_slot(struct cli_queue *q)
{
    pthread_mutex_lock(&q->lock);
    while (q->pushed - q->taken == q->slots && q->status == JAM_OK)
        pthread_cond_wait(&q->changed, &q->lock);
    bool failed = q->status != JAM_OK;
    pthread_mutex_unlock(&q->lock);
    return failed ? NULL : q->buf + (q->pushed % q->slots) * q->size;
}

void cli_queue_push(struct cli_queue *q)
{
    pthread_mutex_lock(&q->lock);
    q->pushed++;
    pthread_cond_broadcast(&q->changed);
    pthread_mutex_unlock(&q->lock);
}

enum jam_status cli_queue_finish(struct cli_queue *q)
{
    pthread_mutex_lock(&q->lock);
    q->closed = true;
    pthread_cond_broadcast(&q->changed);
    pthread_mutex_unlock(&q->lock);
    pthread_join(q->thread, NULL);
    enum jam_status st = q->status;
    pthread_mutex_destroy(&q->lock);
    pthread_cond_destroy(&q->changed);
    free(q->buf);
    free(q);
    return st;
}
