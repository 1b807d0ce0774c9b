/*
 * jam_sim_animate: a simulation drawn by the GL sink, image by image, into
 * a GIF, an MP4, a WebM or a sequence of PNG files, with the hold on the
 * last image.  The CLI's animate and Python's Sim.animate are two callers;
 * what they share (the encoder's thread, the hold, the files of a PNG
 * sequence written by the output rules) is here once.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame_queue.h"
#include "jamscope_render.h"
#include "run_internal.h"
#if JAM_RENDER_PNG
#include "png_frame.h"
#endif

/* GIF images in flight with the encoder's thread. */
#define ENCODER_SLOTS 3

struct writer {
    const struct jam_anim_output *out;
    struct jam_anim_error *err;
    struct jam_frame_queue *encoder; /* the encoder's thread, if there is one */
    jam_gif *gif;
    jam_video *video;
    uint8_t *last;   /* the last image, for the hold (NULL: not kept) */
    uint8_t *image;  /* without the encoder's thread: the image as it takes it */
    size_t bytes;
    unsigned width, height;
    unsigned long index; /* the next PNG file's number */
    /* The caller's progress, counted in images. */
    const struct jam_run_options *opt;
    unsigned substeps;
    uint64_t images;
};

static void fail(struct jam_anim_error *err, const char *where, const char *fmt,
                 const char *what)
{
    if (err->why[0])
        return; /* the first failure says why */
    snprintf(err->where, sizeof err->where, "%s", where ? where : "");
    snprintf(err->why, sizeof err->why, fmt, what);
}

static enum jam_status write_png(struct writer *w, const uint8_t *pixels, unsigned channels);

static enum jam_status encode(struct writer *w, const uint8_t *rgba)
{
    if (w->last)
        memcpy(w->last, rgba, w->bytes);
    enum jam_status st = w->video ? jam_video_add(w->video, rgba) : jam_gif_add(w->gif, rgba);
    if (st != JAM_OK)
        fail(w->err, w->out->name, "write failed: %s",
             w->video ? jam_video_error(w->video) : jam_gif_error(w->gif));
    return st;
}

/* The encoder thread's side of the queue. */
static enum jam_status encode_slot(void *ctx, void *slot)
{
    struct writer *w = ctx;
    if (w->out->format == JAM_ANIM_PNG) /* packed, its channels after it */
        return write_png(w, slot, ((const uint8_t *)slot)[w->bytes]);
    return encode(w, slot);
}

/* One image as the next file of the pattern (on the encoder's thread when
 * there are two: the next images are drawn while it is compressed). */
static enum jam_status write_png(struct writer *w, const uint8_t *pixels, unsigned channels)
{
#if JAM_RENDER_PNG
    char path[4096];
    snprintf(path, sizeof path, w->out->name, w->index++);
    jam_output *file;
    struct jam_output_error oe;
    enum jam_status st = jam_output_open(path, &file, &oe);
    if (st != JAM_OK) {
        w->err->usage = st == JAM_EINVAL;
        fail(w->err, path, "%s", oe.why);
        return st;
    }
    char why[200];
    bool ok = jam_png_frame_write(jam_output_stream(file), pixels, channels, w->width,
                                  w->height, w->out->png_level ? w->out->png_level : -1, why,
                                  sizeof why) == JAM_OK;
    if ((st = jam_output_close(file, ok, &oe)) != JAM_OK || !ok) {
        fail(w->err, path, "%s", ok ? oe.why : why);
        return JAM_EIO;
    }
    return JAM_OK;
#else
    (void)pixels;
    (void)channels;
    fail(w->err, w->out->name, "%s", "this jamscope was built without libpng");
    return JAM_ENOTSUP;
#endif
}

/* The image top row first (OpenGL hands it last row first). */
static void copy_image(const struct writer *w, uint8_t *dst, const uint8_t *rgba)
{
    const size_t row = (size_t)w->width * 4;
    for (unsigned y = 0; y < w->height; y++)
        memcpy(dst + (size_t)y * row, rgba + (size_t)(w->height - 1 - y) * row, row);
}

/* The image as the encoder takes it, into dst (w->bytes + 1): PNG frames
 * packed to RGB where opaque, their channels in the last byte. */
static void prepare(const struct writer *w, uint8_t *dst, const uint8_t *rgba)
{
#if JAM_RENDER_PNG
    if (w->out->format == JAM_ANIM_PNG) {
        bool rgb = jam_png_frame_pack(dst, rgba, w->width, w->height, true);
        if (!rgb)
            copy_image(w, dst, rgba);
        dst[w->bytes] = rgb ? 3 : 4;
        return;
    }
#endif
    copy_image(w, dst, rgba);
}

static enum jam_status take_image(void *ctx, const uint8_t *rgba, unsigned width,
                                  unsigned height)
{
    struct writer *w = ctx;
    (void)width; /* the animation's, as w has them */
    (void)height;
    if (w->encoder) {
        /* The image to the encoder's thread; the next one is drawn
         * meanwhile. */
        uint8_t *slot = jam_frame_queue_slot(w->encoder);
        if (!slot)
            return JAM_EIO; /* the encoder failed and said why */
        prepare(w, slot, rgba);
        jam_frame_queue_push(w->encoder);
        return JAM_OK;
    }
    prepare(w, w->image, rgba);
    return encode_slot(w, w->image);
}

/* The run's progress in frames, handed on in images (the last frame is
 * one image, every other `substeps`). */
static bool progress(void *ctx, uint64_t done, uint64_t total)
{
    struct writer *w = ctx;
    uint64_t images = done >= total ? w->images : done * w->substeps;
    return w->opt->progress(w->opt->ctx, images, w->images);
}

unsigned jam_gif_delay_at(unsigned fps)
{
    unsigned cs = fps ? (100 + fps / 2) / fps : 4;
    return cs < 2 ? 2 : cs; /* browsers turn 0 and 1 into 10 */
}

bool jam_anim_pattern_ok(const char *name)
{
    const char *p = name ? strchr(name, '%') : NULL;
    if (!p || strchr(p + 1, '%'))
        return false;
    p++;
    while (*p >= '0' && *p <= '9')
        p++;
    return *p == 'd';
}

/* With two threads the images are encoded while the next ones are drawn;
 * with one, each in turn from w->image.  Either way an image is as
 * prepare() leaves it: w->bytes and a byte more. */
static enum jam_status encoder(struct writer *w)
{
    if (jam_run_threads(w->opt) >= 2)
        w->encoder = jam_frame_queue_start(ENCODER_SLOTS, w->bytes + 1, encode_slot, w);
    if (!w->encoder && !(w->image = malloc(w->bytes + 1))) {
        snprintf(w->err->why, sizeof w->err->why, "out of memory");
        return JAM_ENOMEM;
    }
    return JAM_OK;
}

static enum jam_status start(struct writer *w, const struct jam_anim_options *ao)
{
    const struct jam_anim_output *out = w->out;
    struct jam_anim_error *err = w->err;
    char why[200] = "";
    enum jam_status st = JAM_OK;
    if (out->format == JAM_ANIM_PNG) {
        if (!jam_anim_pattern_ok(out->name)) {
            err->usage = true;
            fail(err, out->name, "%s", "PNG frames are files named by a pattern with one %d, "
                 "such as frames/%05d.png");
            return JAM_EINVAL;
        }
        if (out->hold > 0) {
            err->usage = true;
            fail(err, "--hold", "%s", "a pause is a GIF's, an MP4's or a WebM's; PNG frames "
                 "are one file an image");
            return JAM_EINVAL;
        }
        if (out->png_level < 0 || out->png_level > 9) {
            err->usage = true;
            fail(err, "--png-level", "%s", "zlib's levels, 1 (fastest) to 9 (smallest)");
            return JAM_EINVAL;
        }
        return encoder(w);
    }
    if (!(out->hold >= 0 && out->hold <= 600)) {
        err->usage = true;
        fail(err, "--hold", "%s", "0 to 600 seconds");
        return JAM_EINVAL;
    }
    if (out->format == JAM_ANIM_GIF)
        st = jam_gif_create(out->fp, ao->width, ao->height, out->fps, &w->gif);
    else
        st = jam_video_create(out->fp, out->format == JAM_ANIM_MP4 ? JAM_VIDEO_MP4
                                                                   : JAM_VIDEO_WEBM,
                              ao->width, ao->height, out->fps, &w->video, why, sizeof why);
    if (st != JAM_OK) {
        snprintf(err->why, sizeof err->why, "cannot start the %s%s%s",
                 out->format == JAM_ANIM_GIF ? "GIF" : "video", why[0] ? ": " : "", why);
        return st;
    }
    if (out->hold > 0 && !(w->last = malloc(w->bytes))) {
        snprintf(err->why, sizeof err->why, "out of memory");
        return JAM_ENOMEM;
    }
    return encoder(w);
}

/* The pause on the last image. */
static enum jam_status hold(struct writer *w)
{
    const struct jam_anim_output *out = w->out;
    if (w->gif && jam_gif_hold(w->gif, (unsigned)(out->hold * 100 + 0.5)) != JAM_OK) {
        fail(w->err, out->name, "write failed: %s", jam_gif_error(w->gif));
        return JAM_EIO;
    }
    for (uint64_t k = (uint64_t)(out->hold * (double)out->fps + 0.5); w->video && k; k--)
        if (jam_video_add(w->video, w->last) != JAM_OK) {
            fail(w->err, out->name, "write failed: %s", jam_video_error(w->video));
            return JAM_EIO;
        }
    return JAM_OK;
}

static enum jam_status finish(struct writer *w, enum jam_status st)
{
    char why[200];
    if (w->gif && jam_gif_finish(w->gif, why, sizeof why) != JAM_OK && st == JAM_OK) {
        fail(w->err, w->out->name, "%s", why);
        st = JAM_EIO;
    }
    if (w->video && jam_video_finish(w->video, why, sizeof why) != JAM_OK && st == JAM_OK) {
        fail(w->err, w->out->name, "%s", why);
        st = JAM_EIO;
    }
    free(w->last);
    free(w->image);
    return st;
}

enum jam_status jam_sim_animate(jam_sim *sim, uint64_t steps, const struct jam_anim_options *ao,
                                const struct jam_anim_output *out,
                                const struct jam_run_options *opt, struct jam_anim_error *err)
{
    *err = (struct jam_anim_error){ .part = JAM_RUN_NONE };
    struct jam_run_options defaults;
    if (!opt) {
        jam_run_options_defaults(&defaults);
        opt = &defaults;
    }
    if (steps >= (UINT64_MAX - 1) / (ao->substeps ? ao->substeps : 1)) {
        err->usage = true;
        fail(err, "steps", "%s", "too many images");
        return JAM_ERANGE;
    }
    struct writer w = { .out = out, .err = err, .bytes = (size_t)ao->width * ao->height * 4,
                        .width = ao->width, .height = ao->height,
                        .opt = opt, .substeps = ao->substeps,
                        .images = steps * ao->substeps + 1 };
    enum jam_status st = start(&w, ao);
    if (st != JAM_OK)
        return finish(&w, st);
    jam_sink *sink = NULL;
    struct jam_run_options run = *opt;
    if (opt->progress) {
        run.progress = progress;
        run.ctx = &w;
    }
    /* The road's bottlenecks and ramps, as the simulation has them. */
    struct jam_anim_options with_marks = *ao;
    with_marks.bottom_up = true; /* prepare() turns them as it copies */
    struct jam_sim_mark marks[JAM_SIM_MARKS];
    if (!ao->mark_count) {
        size_t count = jam_sim_marks(sim, marks, JAM_SIM_MARKS);
        with_marks.marks = marks;
        with_marks.mark_count = count < JAM_SIM_MARKS ? count : JAM_SIM_MARKS;
    }
    if ((st = jam_gl_sink_create(&with_marks, take_image, &w, &sink)) != JAM_OK) {
        err->part = JAM_RUN_SINK;
        fail(err, NULL, "%s", jam_strerror(st));
    } else if ((st = jam_sim_run(sim, steps, sink, &run, &err->part)) != JAM_OK &&
               err->part == JAM_RUN_SINK) {
        fail(err, out->name, "%s", jam_sink_error(sink));
    }
    jam_sink_destroy(sink);
    if (w.encoder) {
        enum jam_status enc = jam_frame_queue_finish(w.encoder);
        if (enc != JAM_OK && st == JAM_OK) {
            st = enc;
            err->part = JAM_RUN_SINK;
        }
    }
    if (st == JAM_OK && out->hold > 0 && (st = hold(&w)) != JAM_OK)
        err->part = JAM_RUN_SINK;
    return finish(&w, st);
}
