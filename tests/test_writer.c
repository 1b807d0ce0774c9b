/*
 * Sinks and figures written through a caller's jam_writer: the same bytes
 * as through a FILE (PNG diagram, figure as PNG, PDF and SVG, plot, GIF,
 * report), a writer that fails part way reported once as "write failed:"
 * with its errno, and nothing written after the failure.  The PNG from
 * memory is decoded by libpng and its pixels checked against the ring.
 */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope.h"
#include "jamscope_render.h"

#include "expect.h"

#define CHECK(cond) EXPECT(cond, "%s", #cond)

struct buffer {
    unsigned char *data;
    size_t len, cap;
    size_t fail_after;  /* 0: never; else refuse the write that passes it */
    unsigned writes_after_failure;
    bool failed, flushed;
};

static bool buffer_write(void *ctx, const void *data, size_t len)
{
    struct buffer *b = ctx;
    if (b->failed) {
        b->writes_after_failure++;
        return false;
    }
    if (b->fail_after && b->len + len > b->fail_after) {
        b->failed = true;
        errno = ENOSPC;
        return false;
    }
    if (b->len + len > b->cap) {
        b->cap = (b->len + len) * 2;
        b->data = realloc(b->data, b->cap);
        if (!b->data)
            abort();
    }
    memcpy(b->data + b->len, data, len);
    b->len += len;
    return true;
}

static bool buffer_flush(void *ctx)
{
    ((struct buffer *)ctx)->flushed = true;
    return true;
}

static struct jam_writer writer_of(struct buffer *b)
{
    return (struct jam_writer){ buffer_write, buffer_flush, b };
}

/* The bytes a FILE got: a tmpfile read back. */
static unsigned char *file_bytes(FILE *fp, size_t *len)
{
    fflush(fp);
    long n = ftell(fp);
    unsigned char *d = malloc((size_t)n + 1);
    rewind(fp);
    *len = fread(d, 1, (size_t)n, fp);
    fclose(fp);
    return d;
}

static jam_sim *ring(const char *init)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.init = init;
    jam_sim *sim;
    CHECK(jam_sim_create(&cfg, &sim) == JAM_OK);
    return sim;
}

static const char INIT[] = "0011011100010110";
enum { STEPS = 12 };

/* A diagram into `sink`: JAM_OK or the run's status. */
static enum jam_status draw(jam_sink *sink)
{
    jam_sim *sim = ring(INIT);
    enum jam_status st = jam_sim_run(sim, STEPS, sink, NULL, NULL);
    jam_sim_destroy(sim);
    return st;
}

static void same_as_file(const char *what, struct buffer *b, FILE *fp)
{
    size_t len;
    unsigned char *want = file_bytes(fp, &len);
    EXPECT(b->len == len && memcmp(b->data, want, len) == 0, "%s: %zu bytes by writer, "
               "%zu by FILE", what, b->len, len);
    EXPECT(b->flushed, "%s: the writer was not flushed", what);
    free(want);
}

/* The PNG in memory, decoded: row t is the ring at step t. */
static void check_pixels(const struct buffer *b)
{
    png_image img = { .version = PNG_IMAGE_VERSION };
    CHECK(png_image_begin_read_from_memory(&img, b->data, b->len));
    img.format = PNG_FORMAT_GRAY;
    unsigned char *px = malloc(PNG_IMAGE_SIZE(img));
    CHECK(png_image_finish_read(&img, NULL, px, 0, NULL));
    CHECK(img.width == strlen(INIT) && img.height == STEPS + 1);
    jam_sim *sim = ring(INIT);
    for (unsigned t = 0; t <= STEPS; t++) {
        for (unsigned x = 0; x < img.width; x++)
            EXPECT((px[t * img.width + x] == 0) == (jam_sim_site(sim, x, 0) == 1),
                       "pixel (%u, %u)", x, t);
        jam_sim_step(sim, 1);
    }
    jam_sim_destroy(sim);
    free(px);
}

static void png_sink(void)
{
    struct jam_diagram_options opt = { .scale = 1, .zlib_level = -1 };
    struct buffer b = { 0 };
    struct jam_writer w = writer_of(&b);
    jam_sink *sink;
    CHECK(jam_png_sink_create_to(&w, &opt, &sink) == JAM_OK);
    CHECK(draw(sink) == JAM_OK);
    jam_sink_destroy(sink);
    FILE *fp = tmpfile();
    CHECK(jam_png_sink_create(fp, &opt, &sink) == JAM_OK);
    CHECK(draw(sink) == JAM_OK);
    jam_sink_destroy(sink);
    check_pixels(&b);
    same_as_file("png sink", &b, fp);
    free(b.data);

    /* A disk that fills after 100 bytes: one failure, its errno, no more
     * writes. */
    b = (struct buffer){ .fail_after = 40 };
    CHECK(jam_png_sink_create_to(&w, &opt, &sink) == JAM_OK);
    enum jam_status st = draw(sink);
    EXPECT(st == JAM_EIO, "a failed write: %s, %s", jam_strerror(st), jam_sink_error(sink));
    const char *why = jam_sink_error(sink);
    EXPECT(strstr(why, "write failed: ") && strstr(why, strerror(ENOSPC)), "%s", why);
    EXPECT(b.writes_after_failure == 0, "%u writes after the failure",
               b.writes_after_failure);
    jam_sink_destroy(sink);
    free(b.data);
}

static void figures(void)
{
    static const enum jam_figure_format formats[] = { JAM_FIGURE_PNG, JAM_FIGURE_PDF,
                                                      JAM_FIGURE_SVG };
    for (size_t i = 0; i < 3; i++) {
        struct jam_diagram_options opt = { .scale = 1, .zlib_level = -1 };
        struct buffer b = { 0 };
        struct jam_writer w = writer_of(&b);
        jam_sink *sink;
        CHECK(jam_figure_sink_create_to(&w, formats[i], &opt, "a ring", &sink) == JAM_OK);
        CHECK(draw(sink) == JAM_OK);
        jam_sink_destroy(sink);
        FILE *fp = tmpfile();
        CHECK(jam_figure_sink_create(fp, formats[i], &opt, "a ring", &sink) == JAM_OK);
        CHECK(draw(sink) == JAM_OK);
        jam_sink_destroy(sink);
        if (formats[i] == JAM_FIGURE_SVG) {
            /* cairo numbers its SVG surfaces a process: the ids differ. */
            size_t len;
            unsigned char *d = file_bytes(fp, &len);
            CHECK(len + 8 > b.len && b.len + 8 > len && memcmp(d, "<?xml", 5) == 0 &&
                  memcmp(b.data, "<?xml", 5) == 0 && b.flushed);
            free(d);
        } else {
            same_as_file("figure", &b, fp);
        }
        free(b.data);
    }
    /* A plot, and the failure of a PDF's stream at its end. */
    double x[] = { 0, 0.5, 1 }, y[] = { 0, 1, 0 };
    struct jam_plot_series s = { .label = "tent", .x = x, .y = y, .count = 3 };
    struct jam_plot plot = { .title = "t", .xlabel = "x", .xmin = 0, .xmax = 1,
                             .panels = { { .ylabel = "y", .series = &s, .count = 1 } },
                             .panel_count = 1 };
    struct buffer b = { 0 };
    struct jam_writer w = writer_of(&b);
    char why[200];
    CHECK(jam_plot_write_to(&plot, JAM_FIGURE_PDF, &w, why, sizeof why) == JAM_OK);
    FILE *fp = tmpfile();
    CHECK(jam_plot_write(&plot, JAM_FIGURE_PDF, fp, why, sizeof why) == JAM_OK);
    same_as_file("plot", &b, fp);
    size_t whole = b.len;
    free(b.data);
    b = (struct buffer){ .fail_after = whole - 10 };
    CHECK(jam_plot_write_to(&plot, JAM_FIGURE_PDF, &w, why, sizeof why) == JAM_EIO);
    EXPECT(strstr(why, strerror(ENOSPC)) != NULL, "%s", why);
    CHECK(b.writes_after_failure == 0);
    free(b.data);
}

static void gif(void)
{
    uint8_t rgba[4 * 8 * 6];
    for (size_t i = 0; i < sizeof rgba; i++)
        rgba[i] = (uint8_t)(i * 37);
    struct buffer b = { 0 };
    struct jam_writer w = writer_of(&b);
    jam_gif *g;
    FILE *fp = tmpfile();
    jam_gif *h;
    CHECK(jam_gif_create_to(&w, 8, 6, 10, &g) == JAM_OK);
    CHECK(jam_gif_create(fp, 8, 6, 10, &h) == JAM_OK);
    for (int f = 0; f < 3; f++) {
        rgba[4 * f] ^= 0xff;
        CHECK(jam_gif_add(g, rgba) == JAM_OK && jam_gif_add(h, rgba) == JAM_OK);
    }
    char why[200];
    CHECK(jam_gif_finish(g, why, sizeof why) == JAM_OK);
    CHECK(jam_gif_finish(h, why, sizeof why) == JAM_OK);
    same_as_file("gif", &b, fp);
    CHECK(memcmp(b.data, "GIF89a", 6) == 0);
    free(b.data);
}

int main(void)
{
    png_sink();
    figures();
    gif();
    return failures != 0;
}
