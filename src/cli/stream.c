/*
 * cli_stream: the run's frames into a sink.  On two or more cores the
 * simulation runs ahead in this thread while a second thread hands frames
 * to the sink (encoding PNG rows, drawing with GL), through a short queue
 * of frame copies: memory stays O(N) (PIPE_DEPTH frames), and the sink
 * sees the same frames in the same order, so the output is the same bytes
 * either way.
 *
 * A sink that counts occupied cells only (the averaged diagram) costs about
 * a step a frame, no more than a frame's copy: a ring's run into one is
 * split across the two threads instead (split_stream.c).
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "jamscope_render.h"
#include "queue.h"

#define PIPE_DEPTH 4
/* Below this many cells a second thread costs more than it saves. */
#define PIPE_MIN_CELLS (UINT64_C(1) << 20)

enum { ARR_OCCUPIED, ARR_MOVING, ARR_CHANGING, ARR_LEFT, ARR_RIGHT, ARRAYS };

/* A queued frame: the frame, its tracers, then ARRAYS arrays of `words`,
 * then (for sinks that draw them) up to `sites` particles' moves. */
struct slot {
    struct jam_frame frame;
    struct jam_frame_tracer tracers[CLI_TRACERS];
    uint64_t words[];
};

struct pipe {
    struct cli_queue *queue;
    size_t words;
    jam_sink *sink;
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

static enum jam_status take_frame(void *ctx, void *slot)
{
    struct pipe *p = ctx;
    return jam_sink_frame(p->sink, &((struct slot *)slot)->frame);
}

/* Hands a frame over (or to the sink directly, without a pipe). */
static enum jam_status emit(struct pipe *p, jam_sink *sink, const struct jam_frame *f)
{
    if (!p->queue)
        return jam_sink_frame(sink, f);
    struct slot *s = cli_queue_slot(p->queue);
    if (!s)
        return JAM_EIO; /* the sink failed; it says why */
    copy_frame(s, f, p->words);
    cli_queue_push(p->queue);
    return JAM_OK;
}

int cli_parse_stream_threads(const char *text, unsigned *threads)
{
    uint64_t v;
    int rc = cli_parse_u64("--threads", text, 2, &v);
    if (rc == CLI_OK && v == 0)
        rc = cli_fail(CLI_USAGE, "--threads", "1 (everything in one thread) or 2 (simulate "
                      "while the previous frames are drawn)");
    if (rc == CLI_OK)
        *threads = (unsigned)v;
    return rc;
}

unsigned cli_stream_threads(const struct cli_run *run)
{
    if (run->threads)
        return run->threads;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    return cores >= 2 ? 2 : 1;
}

int cli_stream(const struct cli_run *run_, jam_sink *sink, struct cli_output *out)
{
    jam_sim *sim;
    int rc;
    if ((rc = cli_sim_open(run_, &sim)) != CLI_OK) {
        if (out)
            cli_output_close(out, false);
        return rc;
    }
    const struct cli_run run = *run_;
    uint64_t frames = run.steps + 1;

    bool progress = isatty(STDERR_FILENO) && run.steps >= 100000 && !run.road;
    struct jam_sink_info info = { .sites = jam_sim_sites(sim), .frames = frames,
                                  .tracers = run.tracers, .rows = jam_sim_rows(sim) };
    enum jam_status st = jam_sink_begin(sink, &info);
    const unsigned flags = (jam_sink_uses_moving(sink) ? JAM_FRAME_MOVING : 0) |
                           (jam_sink_uses_moves(sink) && !run.road ? JAM_FRAME_MOVES : 0);

    /* The second thread, for runs big enough to gain from it. */
    struct pipe pipe_ = { .sink = sink }, *pipe = &pipe_;
    uint64_t cells = frames * run.sites * (run.road ? run.rows : 1);
    /* Only a sink that draws moves or the moving mask (flow colours, GL
     * cars, world lines) costs more a frame than copying the frame over:
     * measured, 2^20 sites x 2^15 steps into 1024^2, the paper style 0.29 s
     * in one thread against 0.40 s with the copies, the flow style 2.20 s
     * against 1.91 s. */
    bool heavy = jam_sink_uses_moving(sink) || jam_sink_uses_moves(sink);
    if (st == JAM_OK && cli_stream_threads(&run) >= 2 && cells >= PIPE_MIN_CELLS &&
        frames > 1 && heavy) {
        pipe->words = run.road ? jam_road_stride(jam_sim_road(sim)) * (size_t)run.rows
                               : jam_ring_word_count(jam_sim_ring(sim));
        size_t moves = flags & JAM_FRAME_MOVES ? jam_sim_sites(sim) * sizeof(int64_t) : 0;
        pipe->queue = cli_queue_start(PIPE_DEPTH, sizeof(struct slot) +
                                      ARRAYS * pipe->words * sizeof(uint64_t) + moves,
                                      take_frame, pipe);
    }
    /* The sink's thread, if there is one, takes the second core: two
     * threads stepping besides it were slower (measured, 2^22 sites: 3.2 s
     * against 1.3 s); so were two threads stepping for a light sink
     * (2^20 to 2^24 sites into 1024^2: 0.73 s against 0.40, 0.57 against
     * 0.42), which steps in this thread alone. */
    if (!pipe->queue && heavy)
        cli_sim_share_steps(sim, &run);

    bool stopped = false; /* the simulation failed, and said why */
    enum split_outcome split = SPLIT_NOT_STARTED;
    if (st == JAM_OK && !pipe->queue && !heavy && cli_stream_threads(&run) >= 2 &&
        cells >= PIPE_MIN_CELLS && cli_split_possible(sim, sink)) {
        split = cli_split_stream(sim, sink, run.steps, progress);
        stopped = split == SPLIT_SIM_FAILED;
        if (split == SPLIT_SINK_FAILED)
            st = JAM_EIO; /* the sink says why */
    }
    for (uint64_t t = 0; st == JAM_OK && split == SPLIT_NOT_STARTED; t++) {
        struct jam_frame frame;
        if (jam_sim_frame(sim, flags | (t == run.steps ? JAM_FRAME_LAST : 0), &frame) !=
            JAM_OK) {
            stopped = true;
            break;
        }
        st = emit(pipe, sink, &frame);
        if (progress && t % (run.steps / 100) == 0)
            fprintf(stderr, "\rjamscope: diagram: %3llu%%",
                    (unsigned long long)(100 * t / run.steps));
        if (t == run.steps)
            break;
        if (jam_sim_step(sim, 1) != JAM_OK) {
            stopped = true;
            break;
        }
    }
    if (pipe->queue) {
        enum jam_status sunk = cli_queue_finish(pipe->queue);
        if (sunk != JAM_OK)
            st = sunk;
    }
    if (progress)
        fputs("\r                          \r", stderr);
    if (st == JAM_OK && stopped) {
        cli_sim_failed(sim);
        if (out)
            cli_output_close(out, false);
        rc = CLI_FAILED;
        goto done;
    }
    if (st == JAM_OK)
        st = jam_sink_end(sink);
    if (st != JAM_OK) {
        if (!cli_reported())
            cli_fail(CLI_FAILED, run.output, "%s", jam_sink_error(sink));
        if (out)
            cli_output_close(out, false);
        rc = CLI_FAILED;
    } else {
        rc = out ? cli_output_close(out, true) : CLI_OK;
    }
done:
    jam_sim_destroy(sim);
    return rc;
}
