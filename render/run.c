/*
 * jam_sim_run: a simulation's frames into a sink.  On two or more cores
 * the simulation runs ahead in the calling thread while a second thread
 * hands frames to the sink (encoding PNG rows, drawing with GL), through a
 * short queue of frame copies: memory stays O(N) (PIPE_DEPTH slots), and
 * the sink sees the same frames in the same order, so the output is the
 * same bytes either way.  A slot holds as many frames as fit in
 * BATCH_BYTES: a small ring's frame is a microsecond of work, and handing
 * each over alone cost more than the work, and far more on a loaded
 * machine, where a waiting side sleeps (measured, N = 1000, 10^6 steps,
 * --style flow, with another job on both cores: 22 s a frame a slot).
 *
 * A sink that counts occupied cells only (the averaged diagram) costs about
 * a step a frame, no more than a frame's copy: a ring's run into one is
 * split across the two threads instead (run_split.c).
 */
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "frame_queue.h"
#include "jamscope_render.h"
#include "run_internal.h"
#include "sink_internal.h"

#define PIPE_DEPTH 4
#define BATCH_BYTES (256u << 10)
#define BATCH_MAX 256
/* Below this many cells a second thread costs more than it saves. */
#define PIPE_MIN_CELLS (UINT64_C(1) << 20)

enum { ARR_OCCUPIED, ARR_MOVING, ARR_CHANGING, ARR_LEFT, ARR_RIGHT, ARRAYS };

/* A queued frame: the frame, its tracers, then ARRAYS arrays of `words`,
 * then (for sinks that draw them) up to `sites` particles' moves. */
struct slot {
    struct jam_frame frame;
    struct jam_frame_tracer tracers[JAM_SIM_TRACERS];
    uint64_t words[];
};

struct pipe {
    struct jam_frame_queue *queue;
    size_t words;
    jam_sink *sink;
    size_t record;    /* bytes of one frame's struct slot and arrays */
    size_t batch;     /* frames a slot holds */
    unsigned char *open; /* the slot being filled, or NULL */
    size_t filled;    /* frames in it */
};

/* A queue slot: how many frames, then that many records. */
struct batch {
    size_t count;
    _Alignas(64) unsigned char records[];
};

/* The frame, copied: the simulation's buffers change with the next step. */
static void copy_frame(struct slot *s, const struct jam_frame *f, size_t words)
{
    const uint64_t *src[ARRAYS] = { f->occupied, f->moving, f->changing, f->left, f->right };
    s->frame = *f;
    if (f->moves) {
        int64_t *moves = (int64_t *)(s->words + (size_t)ARRAYS * words);
        memcpy(moves, f->moves, f->move_count * sizeof *moves);
        s->frame.moves = moves;
    }
    const uint64_t **dst[ARRAYS] = { &s->frame.occupied, &s->frame.moving, &s->frame.changing,
                                     &s->frame.left, &s->frame.right };
    for (int a = 0; a < ARRAYS; a++) {
        uint64_t *arr = s->words + (size_t)a * words;
        if (src[a])
            memcpy(arr, src[a], words * sizeof(uint64_t));
        *dst[a] = src[a] ? arr : NULL;
    }
    if (f->tracer_count)
        memcpy(s->tracers, f->tracers, f->tracer_count * sizeof *f->tracers);
    s->frame.tracers = f->tracer_count ? s->tracers : NULL;
}

static enum jam_status take_frames(void *ctx, void *slot)
{
    struct pipe *p = ctx;
    const struct batch *b = slot;
    enum jam_status st = JAM_OK;
    for (size_t i = 0; i < b->count && st == JAM_OK; i++)
        st = jam_sink_frame(p->sink,
                            &((const struct slot *)(b->records + i * p->record))->frame);
    return st;
}

/* Hands a frame over (or to the sink directly, without a pipe); the slot
 * goes when it is full or the frame is the last. */
static enum jam_status emit(struct pipe *p, jam_sink *sink, const struct jam_frame *f,
                            bool last)
{
    if (!p->queue)
        return jam_sink_frame(sink, f);
    if (!p->open && !(p->open = jam_frame_queue_slot(p->queue)))
        return JAM_EIO; /* the sink failed; it says why */
    struct batch *b = (struct batch *)p->open;
    copy_frame((struct slot *)(b->records + p->filled * p->record), f, p->words);
    b->count = ++p->filled;
    if (p->filled == p->batch || last) {
        jam_frame_queue_push(p->queue);
        p->open = NULL;
        p->filled = 0;
    }
    return JAM_OK;
}

static uint64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

bool jam_run_ticker_now(struct jam_run_ticker *tk, uint64_t done, bool last)
{
    if (!tk->opt || !tk->opt->progress)
        return false;
    uint64_t now = now_ns();
    if (!last && now < tk->next)
        return tk->stopped;
    tk->next = now + JAM_RUN_TICK_NS;
    tk->stopped = tk->stopped || tk->opt->progress(tk->opt->ctx, done, tk->total);
    return tk->stopped;
}

bool jam_run_ticker_due(struct jam_run_ticker *tk, uint64_t done, bool last)
{
    /* The clock is read every 64 frames: a small ring's frame takes less
     * than reading it. */
    if (!last && (done & 63) != 0)
        return tk->stopped;
    return jam_run_ticker_now(tk, done, last);
}

unsigned jam_run_threads(const struct jam_run_options *opt)
{
    if (opt && opt->threads)
        return opt->threads;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    return cores >= 2 ? 2 : 1;
}

/* The frames one after the other, into the pipe or the sink. */
static enum jam_status frame_by_frame(jam_sim *sim, uint64_t steps, jam_sink *sink,
                                      struct pipe *pipe, unsigned flags,
                                      struct jam_run_ticker *tk, enum jam_run_part *failed)
{
    for (uint64_t t = 0;; t++) {
        struct jam_frame frame;
        enum jam_status st = jam_sim_frame(sim, flags | (t == steps ? JAM_FRAME_LAST : 0), &frame);
        if (st != JAM_OK) {
            *failed = JAM_RUN_SIM;
            return st;
        }
        if ((st = emit(pipe, sink, &frame, t == steps)) != JAM_OK) {
            *failed = JAM_RUN_SINK;
            return st;
        }
        if (jam_run_ticker_due(tk, t + 1, t == steps)) {
            *failed = JAM_RUN_CANCELED;
            return JAM_ECANCELED;
        }
        if (t == steps)
            return JAM_OK;
        if ((st = jam_sim_step(sim, 1)) != JAM_OK) {
            *failed = JAM_RUN_SIM;
            return st;
        }
    }
}

enum jam_status jam_sim_run(jam_sim *sim, uint64_t steps, jam_sink *sink,
                            const struct jam_run_options *opt, enum jam_run_part *failed_)
{
    enum jam_run_part failed_here = JAM_RUN_NONE, *failed = failed_ ? failed_ : &failed_here;
    *failed = JAM_RUN_NONE;
    if (steps == UINT64_MAX)
        return JAM_ERANGE;
    const uint64_t frames = steps + 1;
    const bool road = jam_sim_is_road(sim);
    const size_t rows = jam_sim_rows(sim);
    struct jam_sink_info info = { .sites = jam_sim_sites(sim), .frames = frames,
                                  .tracers = jam_sim_tracer_count(sim), .rows = rows };
    enum jam_status st = jam_sink_begin(sink, &info);
    if (st != JAM_OK) {
        *failed = JAM_RUN_SINK;
        return st;
    }
    const unsigned flags = (jam_sink_uses_moving(sink) ? JAM_FRAME_MOVING : 0) |
                           (jam_sink_uses_moves(sink) && !road ? JAM_FRAME_MOVES : 0);
    struct jam_run_ticker tk = { .opt = opt, .total = frames, .next = now_ns() + JAM_RUN_TICK_NS };
    const unsigned threads = jam_run_threads(opt);

    /* The second thread, for runs big enough to gain from it. */
    struct pipe pipe = { .sink = sink };
    uint64_t cells = frames * info.sites * rows;
    /* Only a sink that draws moves or the moving mask (GL cars, world
     * lines, flow colours summed a pixel column at a time) costs more a
     * frame than copying the frame over: measured, 2^20 sites x 2^15 steps
     * into 1024^2, the paper style 0.29 s in one thread against 0.40 s
     * with the copies.  One that counts the mask's words does not (flow,
     * N = 1000, 10^6 steps into 1000 x 2000: 0.15 s in one thread, 0.28 s
     * with the copies; N = 10^6, 10^4 steps into 2000^2: 0.27 s, 1.0 s with
     * another job on both cores). */
    const bool heavy = (jam_sink_uses_moving(sink) && !sink->counts_words) ||
                       jam_sink_uses_moves(sink);
    const bool big = threads >= 2 && cells >= PIPE_MIN_CELLS && frames > 1;
    if (big && heavy) {
        pipe.words = road ? jam_road_stride(jam_sim_road(sim)) * rows
                          : jam_ring_word_count(jam_sim_ring(sim));
        size_t moves = flags & JAM_FRAME_MOVES ? info.sites * sizeof(int64_t) : 0;
        /* Records stay 64-byte aligned, as their arrays of words like. */
        pipe.record = (sizeof(struct slot) + ARRAYS * pipe.words * sizeof(uint64_t) + moves +
                       63) & ~(size_t)63;
        pipe.batch = BATCH_BYTES / pipe.record;
        pipe.batch = pipe.batch < 1 ? 1 : pipe.batch > BATCH_MAX ? BATCH_MAX : pipe.batch;
        if (pipe.batch > frames)
            pipe.batch = (size_t)frames;
        pipe.queue = jam_frame_queue_start(PIPE_DEPTH, sizeof(struct batch) +
                                           pipe.batch * pipe.record, take_frames, &pipe);
    }
    /* The sink's thread, if there is one, takes the second core: two
     * threads stepping besides it were slower (measured, 2^22 sites: 3.2 s
     * against 1.3 s); so were two threads stepping for a light sink
     * (2^20 to 2^24 sites into 1024^2: 0.73 s against 0.40, 0.57 against
     * 0.42), which steps in this thread alone. */
    if (!pipe.queue && heavy && threads >= 2)
        jam_sim_set_threads(sim, 2);

    st = JAM_ENOTSUP;
    if (big && !heavy && jam_run_split_possible(sim, sink))
        st = jam_run_split(sim, steps, sink, &tk, failed);
    if (st == JAM_ENOTSUP && *failed == JAM_RUN_NONE)
        st = frame_by_frame(sim, steps, sink, &pipe, flags, &tk, failed);
    if (pipe.queue) {
        enum jam_status sunk = jam_frame_queue_finish(pipe.queue);
        if (sunk != JAM_OK && (st == JAM_OK || *failed == JAM_RUN_SINK)) {
            st = sunk;
            *failed = JAM_RUN_SINK;
        }
    }
    if (st == JAM_OK && (st = jam_sink_end(sink)) != JAM_OK)
        *failed = JAM_RUN_SINK;
    return st;
}
