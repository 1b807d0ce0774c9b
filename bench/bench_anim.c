/*
 * Road animations: images per second for a 1280 x 720 strip of a 400 x 6
 * road, rendered and read back (a consumer that keeps nothing), then with
 * PNG encoding and with GIF encoding of every image, against the same
 * rendering; and the size of a 10 s, 25 fps GIF at 960 x 540.  Prints
 * figures; passes or fails nothing.
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "jamscope_render.h"
#include "jamscope_private.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

struct consumer {
    int mode; /* 0 nothing, 1 PNG, 2 GIF */
    FILE *fp;
    jam_gif *gif;
    unsigned long images;
};

static enum jam_status take(void *ctx, const uint8_t *rgba, unsigned w, unsigned h)
{
    struct consumer *c = ctx;
    c->images++;
    if (c->mode == 1) {
        png_image img = { .version = PNG_IMAGE_VERSION, .width = w, .height = h,
                          .format = PNG_FORMAT_RGBA };
        rewind(c->fp);
        png_image_write_to_stdio(&img, c->fp, 0, rgba, 0, NULL);
        png_image_free(&img);
    } else if (c->mode == 2) {
        return jam_gif_add(c->gif, rgba);
    }
    return JAM_OK;
}

/* Runs `steps` steps of the road through the GL sink; images per second. */
static double run(struct consumer *c, unsigned w, unsigned h, size_t n, size_t k, unsigned steps,
                  unsigned substeps, enum jam_gl_backend backend)
{
    enum jam_status st;
    struct jam_road_rules rules;
    jam_road_rules_defaults(&rules);
    jam_road *a = jam_road_parse("random:rho=0.3,seed=1", n, k, &st, NULL, 0);
    jam_road *b = jam_road_new(n, k);
    jam_road_context *ctx;
    jam_road_context_create(n, k, &ctx);
    size_t words = k * jam_road_stride(a);
    uint64_t *f = calloc(words, 8), *l = calloc(words, 8), *r = calloc(words, 8);
    struct jam_road_moves mv = { f, l, r };
    struct jam_anim_options o = { .width = w, .height = h, .substeps = substeps,
                                  .title = "road2d", .backend = backend };
    jam_sink *sink;
    jam_gl_sink_create(&o, take, c, &sink);
    struct jam_sink_info info = { n, (uint64_t)steps + 1, 0, k };
    double t0 = now();
    st = jam_sink_begin(sink, &info);
    for (unsigned t = 0; st == JAM_OK && t <= steps; t++) {
        jam_road_context_step(ctx, &rules, a, b, &mv);
        struct jam_frame fr = { .t = t, .sites = n, .rows = k, .stride = jam_road_stride(a),
                                .occupied = jam_road_words(a), .moving = f, .left = l,
                                .right = r, .periodic = true };
        st = jam_sink_frame(sink, &fr);
        jam_road *tmp = a;
        a = b;
        b = tmp;
    }
    if (st == JAM_OK)
        st = jam_sink_end(sink);
    double t = now() - t0;
    if (st != JAM_OK)
        fprintf(stderr, "bench_anim: %s\n", jam_sink_error(sink));
    jam_sink_destroy(sink);
    jam_road_context_destroy(ctx);
    jam_road_destroy(a);
    jam_road_destroy(b);
    free(f);
    free(l);
    free(r);
    return (double)c->images / t;
}

int main(void)
{
    printf("road animation, 400 x 6 road, 1280 x 720 strip, 121 images\n");
    for (int backend = 0; backend < 2; backend++) {
        struct consumer none = { 0 };
        double base = run(&none, 1280, 720, 400, 6, 60, 2, (enum jam_gl_backend)backend);
        struct consumer png = { .mode = 1, .fp = tmpfile() };
        double p = run(&png, 1280, 720, 400, 6, 60, 2, (enum jam_gl_backend)backend);
        fclose(png.fp);
        FILE *fp = tmpfile();
        struct consumer gif = { .mode = 2, .fp = fp };
        jam_gif_create(fp, 1280, 720, 25, &gif.gif);
        double g = run(&gif, 1280, 720, 400, 6, 60, 2, (enum jam_gl_backend)backend);
        jam_gif_finish(gif.gif, NULL, 0);
        fclose(fp);
        printf("  %-7s render + read back %6.1f images/s;  + PNG %6.1f (%.2fx);  + GIF %6.1f "
               "(%.2fx)\n", backend ? "EGL" : "OSMesa", base, p, p / base, g, g / base);
    }
    FILE *fp = tmpfile();
    struct consumer talk = { .mode = 2, .fp = fp };
    jam_gif_create(fp, 960, 540, 25, &talk.gif);
    double t0 = now();
    run(&talk, 960, 540, 100, 4, 62, 4, JAM_GL_OSMESA); /* 249 + 1 images: 10 s at 25 fps */
    jam_gif_finish(talk.gif, NULL, 0);
    printf("10 s, 25 fps GIF at 960 x 540 (100 x 4 road): %.2f s, %ld bytes\n", now() - t0,
           ftell(fp));
    fclose(fp);
    return 0;
}
