/*
 * The averaged diagram of a ring on two cores without handing frames from
 * one to the other: each thread steps its share of the ring (a jam_share:
 * its words and a halo, in a ring of its own) and counts its words of
 * every frame for the sink (jam_sink_frame_part), so a word stays in the
 * cache of the core that made it.  The threads meet once a run: up to
 * JAM_SHARE_STEPS frames, as many as the sink can take in parts (they end
 * where a pixel row does); the last to arrive does what one thread must
 * (the sink's join, which may close a pixel row, and the next run's plan)
 * before it lets the other go, and then each takes its halos from the
 * other's edges.  A frame the sink must take whole is gathered into one
 * ring first.
 *
 * Measured on this project's 2-core machine: a meeting costs ~1.6 us,
 * as much as stepping 10^6 sites, and handing whole frames over cost more
 * than it saved (a frame copy, or a borrowed frame, moved 125 KB between
 * the cores' caches a step).
 */
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"
#include "run_internal.h"

#define PARTS 2
#define SPINS 4096

/* What every thread does until the next meeting. */
struct plan {
    uint64_t t;      /* the first frame of the run */
    uint64_t frames; /* in the run */
    bool whole;      /* one frame, gathered into `full` for the sink */
    bool done;
};

struct split {
    jam_sink *sink;
    uint64_t steps;
    struct jam_run_ticker *tk;
    atomic_bool cancel;   /* set by share 0's thread before a meeting */
    size_t words, halo;
    jam_share *share[PARTS];
    size_t first[PARTS], end[PARTS];
    uint64_t *edges;      /* [parity][part][first halo words, last halo words] */
    jam_ring *full;       /* a frame gathered whole */
    struct jam_frame frame; /* frame 0's description */
    struct plan plan;
    enum jam_run_part failed;
    enum jam_status status;
    _Alignas(64) atomic_uint arrived;
    _Alignas(64) atomic_uint_fast64_t round;
};

static inline void relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

static struct plan plan_from(struct split *sp, uint64_t t)
{
    if (t > sp->steps)
        return (struct plan){ .t = t, .done = true };
    uint64_t n = jam_sink_parts_ahead(sp->sink), left = sp->steps + 1 - t;
    if (n == 0)
        return (struct plan){ .t = t, .frames = 1, .whole = true };
    n = n < JAM_SHARE_STEPS ? n : JAM_SHARE_STEPS;
    return (struct plan){ .t = t, .frames = n < left ? n : left };
}

/* The run's end, in one thread: every share has counted and stepped it. */
static void serial(struct split *sp)
{
    const struct plan p = sp->plan;
    enum jam_status st;
    if (p.whole) {
        struct jam_frame f = sp->frame;
        f.t += p.t;
        f.occupied = jam_ring_words(sp->full);
        st = jam_sink_frame(sp->sink, &f);
    } else {
        st = jam_sink_parts_join(sp->sink, p.frames);
    }
    if (st != JAM_OK) {
        sp->failed = JAM_RUN_SINK;
        sp->status = st;
        sp->plan = (struct plan){ .done = true };
        return;
    }
    if (atomic_load(&sp->cancel)) {
        sp->failed = JAM_RUN_CANCELED;
        sp->status = JAM_ECANCELED;
        sp->plan = (struct plan){ .done = true };
        return;
    }
    sp->plan = plan_from(sp, p.t + p.frames);
}

/* The meeting: the last to come runs serial(). */
static void arrive(struct split *sp)
{
    uint_fast64_t round = atomic_load_explicit(&sp->round, memory_order_acquire);
    if (atomic_fetch_add_explicit(&sp->arrived, 1, memory_order_acq_rel) + 1 == PARTS) {
        serial(sp);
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

static uint64_t *edge(struct split *sp, unsigned parity, unsigned k, bool last)
{
    return sp->edges + ((parity * PARTS + k) * 2 + last) * sp->halo;
}

static void run_share(struct split *sp, unsigned k)
{
    jam_share *me = sp->share[k];
    const size_t first = sp->first[k], end = sp->end[k], h = sp->halo;
    const unsigned left = (k + PARTS - 1) % PARTS, right = (k + 1) % PARTS;
    for (unsigned parity = 0;; parity ^= 1) {
        const struct plan p = sp->plan;
        if (p.done)
            break;
        for (uint64_t i = 0; i < p.frames; i++) {
            if (p.whole)
                jam_share_store(me, sp->full);
            else
                jam_sink_frame_part(sp->sink, jam_share_words(me), first, end);
            if (p.t + i < sp->steps)
                jam_share_step(me);
        }
        const uint64_t *w = jam_share_words(me);
        memcpy(edge(sp, parity, k, false), w, h * sizeof *w);
        memcpy(edge(sp, parity, k, true), w + (end - first) - h, h * sizeof *w);
        /* The caller's callback runs on the caller's thread (share 0). */
        if (k == 0 && jam_run_ticker_now(sp->tk, p.t + p.frames, p.t + p.frames > sp->steps))
            atomic_store(&sp->cancel, true);
        arrive(sp);
        jam_share_set_halo(me, edge(sp, parity, left, true), edge(sp, parity, right, false));
    }
}

static void *worker(void *arg)
{
    struct split *sp = arg;
    run_share(sp, 1);
    return NULL;
}

bool jam_run_split_possible(jam_sim *sim, jam_sink *sink)
{
    return jam_sim_splits(sim) && jam_sink_parts_ahead(sink) > 0 &&
           !jam_sink_uses_moving(sink) && !jam_sink_uses_moves(sink);
}

enum jam_status jam_run_split(jam_sim *sim, uint64_t steps, jam_sink *sink,
                              struct jam_run_ticker *tk, enum jam_run_part *failed)
{
    const jam_ring *ring = jam_sim_ring(sim);
    struct split sp = { .sink = sink, .steps = steps, .tk = tk,
                        .words = jam_ring_word_count(ring), .status = JAM_OK };
    atomic_init(&sp.arrived, 0);
    atomic_init(&sp.round, 0);
    atomic_init(&sp.cancel, false);
    enum jam_status st = jam_sim_frame(sim, steps == 0 ? JAM_FRAME_LAST : 0, &sp.frame);
    if (st != JAM_OK) {
        *failed = JAM_RUN_SIM;
        return st;
    }
    st = jam_ring_create(jam_ring_sites(ring), &sp.full);
    for (unsigned k = 0; k < PARTS && st == JAM_OK; k++) {
        /* Shares on 16-word lines, as the sink's counters are: no two
         * threads write one cache line. */
        sp.first[k] = (sp.words * k / PARTS) & ~(size_t)15;
        sp.end[k] = k + 1 == PARTS ? sp.words : (sp.words * (k + 1) / PARTS) & ~(size_t)15;
        st = jam_share_create(jam_sim_model(sim), ring, sp.first[k], sp.end[k], &sp.share[k]);
    }
    if (st == JAM_OK) {
        sp.halo = jam_share_halo(sp.share[0]);
        sp.edges = calloc(2 * PARTS * 2 * sp.halo, sizeof *sp.edges);
        st = sp.edges ? JAM_OK : JAM_ENOMEM;
    }
    pthread_t id;
    sp.plan = plan_from(&sp, 0);
    bool ran = false;
    if (st == JAM_OK && pthread_create(&id, NULL, worker, &sp) == 0) {
        run_share(&sp, 0);
        pthread_join(id, NULL);
        ran = true;
    }
    /* The shares end at t + steps: gathered, that is where the simulation
     * goes (no second run of its own). */
    if (ran && sp.status == JAM_OK) {
        for (unsigned k = 0; k < PARTS; k++)
            jam_share_store(sp.share[k], sp.full);
        if ((st = jam_sim_jump_to(sim, steps, sp.full)) != JAM_OK) {
            sp.status = st;
            sp.failed = JAM_RUN_SIM;
        }
    }
    for (unsigned k = 0; k < PARTS; k++)
        jam_share_destroy(sp.share[k]);
    jam_ring_destroy(sp.full);
    free(sp.edges);
    if (!ran)
        return JAM_ENOTSUP; /* the caller runs frame by frame */
    if (sp.status != JAM_OK)
        *failed = sp.failed;
    return sp.status;
}
