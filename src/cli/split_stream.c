/*
 * The averaged diagram of a ring on two cores without handing frames from
 * one to the other: each thread steps its share of the ring's words and
 * counts its share of every frame for the sink (jam_sink_frame_part), so a
 * word stays in the cache of the core that made it and only the shares'
 * edges cross between cores.  Handing whole frames over cost more than it
 * saved (measured, 10^6 sites: a frame copy or a borrowed frame moved 125
 * KB between the cores' caches a step and ran 3.5x slower than one thread).
 *
 * Each step ends at a barrier; the last thread to reach it does what one
 * thread must (the sink's join, which may close a pixel row, and the
 * simulation's join and next frame) before it lets the others go.
 */
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <unistd.h>

#include "cli.h"
#include "jamscope_private.h"
#include "jamscope_render.h"

#define SPLIT_PARTS 2
#define SPINS 4096

struct split {
    jam_sim *sim;
    jam_sink *sink;
    uint64_t steps;
    size_t words;
    bool progress;
    struct jam_frame frame; /* frame t, made by the serial part of step t - 1 */
    bool stop;
    enum split_outcome outcome;
    _Alignas(64) atomic_uint arrived;
    _Alignas(64) atomic_uint_fast64_t round;
};

static inline void relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

/* Frame t's end, in one thread: every share is counted and stepped. */
static void serial(struct split *sp, uint64_t t)
{
    if (jam_sink_frame_join(sp->sink, &sp->frame) != JAM_OK) {
        sp->outcome = SPLIT_SINK_FAILED;
        sp->stop = true;
        return;
    }
    if (t == sp->steps) {
        sp->stop = true;
        return;
    }
    jam_sim_step_join(sp->sim);
    if (jam_sim_frame(sp->sim, t + 1 == sp->steps ? JAM_FRAME_LAST : 0, &sp->frame) != JAM_OK) {
        sp->outcome = SPLIT_SIM_FAILED;
        sp->stop = true;
    }
    if (sp->progress && (t + 1) % (sp->steps / 100) == 0)
        fprintf(stderr, "\rjamscope: diagram: %3llu%%",
                (unsigned long long)(100 * (t + 1) / sp->steps));
}

/* The barrier at the end of step t: the last to come runs serial(). */
static void arrive(struct split *sp, uint64_t t)
{
    uint_fast64_t round = atomic_load_explicit(&sp->round, memory_order_acquire);
    if (atomic_fetch_add_explicit(&sp->arrived, 1, memory_order_acq_rel) + 1 == SPLIT_PARTS) {
        serial(sp, t);
        atomic_store_explicit(&sp->arrived, 0, memory_order_relaxed);
        atomic_store_explicit(&sp->round, round + 1, memory_order_release);
        return;
    }
    /* Spin (the other share is microseconds away), then let a busy
     * machine's other work run. */
    for (unsigned spin = 0;
         atomic_load_explicit(&sp->round, memory_order_acquire) == round; spin++) {
        if (spin < SPINS)
            relax();
        else
            sched_yield();
    }
}

/* Words [first, end) of the ring's share k, on 16-word lines as the
 * sink's counters are (no two threads write one cache line). */
static void share(const struct split *sp, unsigned k, size_t *first, size_t *end)
{
    *first = (sp->words * k / SPLIT_PARTS) & ~(size_t)15;
    *end = k + 1 == SPLIT_PARTS ? sp->words : (sp->words * (k + 1) / SPLIT_PARTS) & ~(size_t)15;
}

static void run_share(struct split *sp, unsigned k)
{
    size_t first, end;
    share(sp, k, &first, &end);
    for (uint64_t t = 0; !sp->stop; t++) {
        jam_sink_frame_part(sp->sink, &sp->frame, k, SPLIT_PARTS);
        if (t < sp->steps && end > first)
            jam_sim_step_words(sp->sim, first, end);
        arrive(sp, t);
    }
}

struct worker {
    struct split *sp;
    unsigned k;
};

static void *worker(void *arg)
{
    struct worker *w = arg;
    run_share(w->sp, w->k);
    return NULL;
}

bool cli_split_possible(jam_sim *sim, jam_sink *sink)
{
    return jam_sim_splits(sim) && jam_sink_splits(sink) && !jam_sink_uses_moving(sink) &&
           !jam_sink_uses_moves(sink);
}

enum split_outcome cli_split_stream(jam_sim *sim, jam_sink *sink, uint64_t steps, bool progress)
{
    struct split sp = { .sim = sim, .sink = sink, .steps = steps, .progress = progress,
                        .words = jam_ring_word_count(jam_sim_ring(sim)),
                        .outcome = SPLIT_DONE };
    atomic_init(&sp.arrived, 0);
    atomic_init(&sp.round, 0);
    if (jam_sim_frame(sim, steps == 0 ? JAM_FRAME_LAST : 0, &sp.frame) != JAM_OK)
        return SPLIT_SIM_FAILED;
    /* This thread takes share 0, one more thread share 1. */
    struct worker other = { &sp, 1 };
    pthread_t id;
    if (pthread_create(&id, NULL, worker, &other) != 0)
        return SPLIT_NOT_STARTED; /* nothing counted or stepped yet */
    run_share(&sp, 0);
    pthread_join(id, NULL);
    return sp.outcome;
}
