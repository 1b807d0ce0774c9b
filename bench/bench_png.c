/*
 * PNG output of space-time diagrams: how fast and how small, per kind of
 * image, under each zlib level, filter and strategy, and end to end through
 * jamscope's PNG sink with its defaults, the time split into simulation
 * and encoding; simulate-and-emit rates for several shapes.  Prints
 * figures; passes or fails nothing.
 *
 *   bench_png [quick]
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <zlib.h>

#include "jamscope_render.h"
#include "jamscope_private.h"
#include "raster.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The frames of a run, kept so encoding can be timed on its own. */
struct run {
    size_t n, frames, stride;
    uint64_t *occ, *mov;
    double seconds; /* simulation */
};

static struct run simulate(const char *spec_text, size_t n, size_t frames)
{
    struct run r = { n, frames, (n + 63) / 64, NULL, NULL, 0 };
    r.occ = malloc(r.stride * frames * 8);
    r.mov = malloc(r.stride * frames * 8);
    struct jam_init_spec spec;
    jam_init_parse(spec_text, &spec, NULL, 0);
    jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
    jam_init_fill(&spec, a);
    struct jam_model model = { JAM_RULE_SLOW, false };
    double t0 = now();
    for (size_t t = 0; t < frames; t++) {
        memcpy(r.occ + t * r.stride, jam_ring_words(a), r.stride * 8);
        jam_model_moving(&model, a, r.mov + t * r.stride);
        jam_model_step(&model, a, b);
        jam_ring *tmp = a;
        a = b;
        b = tmp;
    }
    r.seconds = now() - t0;
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    return r;
}

/* Image rows from the rasteriser, all kept in memory. */
struct rows {
    const struct jam_raster_layout *lay;
    struct raster *raster;
    uint8_t *data;
    size_t count;
};

static enum jam_status keep_row(void *ctx, const uint8_t *row)
{
    struct rows *rs = ctx;
    memcpy(rs->data + rs->count++ * rs->lay->row_bytes, row, rs->lay->row_bytes);
    return JAM_OK;
}

static struct rows rasterise(const struct run *r, const struct jam_diagram_options *o)
{
    struct rows rs = { 0 };
    enum jam_status st;
    rs.raster = jam_raster_create(o, r->n, 1, r->frames, 0, &st, NULL, 0);
    rs.lay = jam_raster_layout(rs.raster);
    rs.data = malloc(rs.lay->row_bytes * rs.lay->height);
    struct jam_model model = { JAM_RULE_SLOW, false };
    for (size_t t = 0; t < r->frames; t++) {
        struct jam_frame f = { t, &model, r->n, 1, r->stride, r->occ + t * r->stride,
                               r->mov + t * r->stride, NULL, 0, true, NULL, NULL, NULL, NULL, 0 };
        jam_raster_frame(rs.raster, &f, keep_row, &rs);
    }
    return rs;
}

static void count_bytes(png_structp png, png_bytep data, size_t len)
{
    (void)data;
    *(size_t *)png_get_io_ptr(png) += len;
}

static void no_flush(png_structp png) { (void)png; }

/* Encodes the rows with the given settings; returns seconds, *bytes. */
static double encode(const struct rows *rs, int level, int filter, int strategy,
                     size_t *bytes)
{
    const struct jam_raster_layout *l = rs->lay;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    *bytes = 0;
    png_set_write_fn(png, bytes, count_bytes, no_flush);
    int type = l->format == RASTER_RGB8 ? PNG_COLOR_TYPE_RGB
               : l->format == RASTER_INDEXED ? PNG_COLOR_TYPE_PALETTE
                                             : PNG_COLOR_TYPE_GRAY;
    png_set_IHDR(png, info, (png_uint_32)l->width, (png_uint_32)l->height,
                 (int)l->bit_depth, type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (type == PNG_COLOR_TYPE_PALETTE) {
        png_color c[4] = { { 255, 255, 255 }, { 0, 0, 0 }, { 9, 9, 9 }, { 1, 1, 1 } };
        png_set_PLTE(png, info, c, (int)l->entries);
    }
    png_set_filter(png, 0, filter);
    png_set_compression_level(png, level);
    png_set_compression_strategy(png, strategy);
    double t0 = now();
    png_write_info(png, info);
    for (size_t y = 0; y < l->height; y++)
        png_write_row(png, rs->data + y * l->row_bytes);
    png_write_end(png, NULL);
    double t = now() - t0;
    png_destroy_write_struct(&png, &info);
    return t;
}

static void sweep_settings(const char *name, const struct rows *rs, bool quick)
{
    static const struct { const char *name; int filter; } filters[] = {
        { "none", PNG_FILTER_NONE }, { "up", PNG_FILTER_UP },
        { "all", PNG_ALL_FILTERS },
    };
    static const struct { const char *name; int strategy; } strategies[] = {
        { "default", Z_DEFAULT_STRATEGY }, { "filtered", Z_FILTERED }, { "rle", Z_RLE },
    };
    double px = (double)rs->lay->width * (double)rs->lay->height;
    printf("\n%s: %llu x %llu, %u-bit %s\n", name, (unsigned long long)rs->lay->width,
           (unsigned long long)rs->lay->height, rs->lay->bit_depth,
           rs->lay->format == RASTER_RGB8 ? "RGB" : rs->lay->format == RASTER_INDEXED
                                                    ? "indexed" : "grey");
    printf("  %-6s %-9s %5s %12s %12s\n", "filter", "strategy", "level", "Mpixel/s",
           "bytes");
    size_t best = SIZE_MAX;
    for (size_t f = 0; f < 3; f++)
        for (size_t s = 0; s < 3; s++)
            for (int level = 1; level <= 9; level += quick ? 4 : 1) {
                size_t bytes;
                double t = encode(rs, level, filters[f].filter, strategies[s].strategy,
                                  &bytes);
                if (bytes < best)
                    best = bytes;
                printf("  %-6s %-9s %5d %12.0f %12zu\n", filters[f].name,
                       strategies[s].name, level, px / t / 1e6, bytes);
            }
    printf("  smallest: %zu bytes\n", best);
}

/* The product path: the PNG sink with its default settings. */
static void end_to_end(const char *name, const struct run *r,
                       const struct jam_diagram_options *o)
{
    FILE *fp = tmpfile();
    jam_sink *sink;
    jam_png_sink_create(fp, o, &sink);
    struct jam_sink_info info = { r->n, r->frames, 0, 1 };
    struct jam_model model = { JAM_RULE_SLOW, false };
    double t0 = now();
    jam_sink_begin(sink, &info);
    for (size_t t = 0; t < r->frames; t++) {
        struct jam_frame f = { t, &model, r->n, 1, r->stride, r->occ + t * r->stride,
                               r->mov + t * r->stride, NULL, 0, true, NULL, NULL, NULL, NULL, 0 };
        jam_sink_frame(sink, &f);
    }
    enum jam_status st = jam_sink_end(sink);
    double enc = now() - t0;
    long bytes = ftell(fp);
    uint64_t w, pw, h;
    unsigned scale;
    jam_diagram_geometry(o, r->n, 1, r->frames, &w, &pw, &h, &scale, NULL, 0);
    printf("  %-34s sim %7.3f s  encode %7.3f s  %8.0f Mpixel/s  %9ld bytes  %s\n",
           name, r->seconds, enc, (double)w * (double)h / enc / 1e6, bytes,
           st == JAM_OK ? "" : jam_sink_error(sink));
    jam_sink_destroy(sink);
    fclose(fp);
}

/* Simulate and emit: every row handed to the PNG sink as a 1-bit row of
 * words (the sink's input) and downsampled into a paper-style image,
 * against the same steps with nothing emitted, in one thread. */
static void simulate_and_emit(size_t n, size_t frames, unsigned side)
{
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.45,seed=4", &spec, NULL, 0);
    const struct jam_model model = { JAM_RULE_SLOW, false };
    jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
    jam_init_fill(&spec, a);
    double t0 = now();
    for (size_t t = 0; t + 1 < frames; t++) {
        jam_model_step(&model, a, b);
        jam_ring *tmp = a;
        a = b;
        b = tmp;
    }
    double alone = now() - t0;

    struct jam_diagram_options o;
    jam_diagram_options_defaults(&o);
    o.width = o.height = side;
    FILE *fp = tmpfile();
    jam_sink *sink;
    jam_png_sink_create(fp, &o, &sink);
    struct jam_sink_info info = { n, frames, 0, 1 };
    jam_init_fill(&spec, a);
    t0 = now();
    jam_sink_begin(sink, &info);
    for (size_t t = 0; t < frames; t++) {
        struct jam_frame f = { t, &model, n, 1, jam_ring_word_count(a), jam_ring_words(a),
                               NULL, NULL, 0, true, NULL, NULL, NULL, NULL, 0 };
        jam_sink_frame(sink, &f);
        if (t + 1 == frames)
            break;
        jam_model_step(&model, a, b);
        jam_ring *tmp = a;
        a = b;
        b = tmp;
    }
    jam_sink_end(sink);
    double both = now() - t0;
    double cells = (double)n * (double)frames;
    printf("  %8zu sites x %7zu rows -> %4u^2   %9.3g sites/s   steps alone %9.3g   %5.2fx   "
           "%.2f us a row\n", n, frames, side, cells / both, cells / alone, alone / both,
           1e6 * both / (double)frames);
    jam_sink_destroy(sink);
    fclose(fp);
    jam_ring_destroy(a);
    jam_ring_destroy(b);
}

int main(int argc, char **argv)
{
    bool quick = argc > 1 && strcmp(argv[1], "quick") == 0;
    struct run r = simulate("random:rho=0.6,seed=1", 4096, 4096);
    struct jam_diagram_options paper, flow, density;
    jam_diagram_options_defaults(&paper);
    paper.scale = 1;
    flow = paper;
    flow.style = JAM_STYLE_FLOW;
    density = paper;
    density.style = JAM_STYLE_DENSITY;

    printf("PNG encoding of a 4096 x 4096 slow-model diagram, rho = 0.6\n");
    struct rows rows_paper = rasterise(&r, &paper);
    struct rows rows_flow = rasterise(&r, &flow);
    struct rows rows_density = rasterise(&r, &density);
    sweep_settings("paper", &rows_paper, quick);
    sweep_settings("flow", &rows_flow, quick);
    sweep_settings("density", &rows_density, quick);

    printf("\nend to end through the PNG sink, default settings:\n");
    end_to_end("4096^2 paper (1-bit)", &r, &paper);
    end_to_end("4096^2 flow (2-bit indexed)", &r, &flow);
    end_to_end("4096^2 density (8-bit grey)", &r, &density);

    printf("\nsimulate and emit (every row to the sink as a 1-bit row; target 3e10 "
           "sites/s), one thread\n");
    simulate_and_emit((size_t)1 << 20, (size_t)1 << 14, 1024);
    simulate_and_emit(1000000, 100000, 2000);
    simulate_and_emit((size_t)1 << 16, (size_t)1 << 16, 2048);
    simulate_and_emit(1000, 1000000, 1000);
    printf("\n");

    /* 10^5 x 10^5 cells into 2000 x 2000, simulated as it streams. */
    size_t n = 100000, frames = 100000;
    struct jam_init_spec spec;
    jam_init_parse("random:rho=0.55,seed=2", &spec, NULL, 0);
    jam_ring *a = jam_ring_new(n), *b = jam_ring_new(n);
    uint64_t *mov = malloc((n + 63) / 64 * 8);
    struct jam_model model = { JAM_RULE_SLOW, false };
    for (int pass = 0; pass < 2; pass++) {
        struct jam_diagram_options down;
        jam_diagram_options_defaults(&down);
        down.width = down.height = 2000;
        down.style = pass ? JAM_STYLE_FLOW : JAM_STYLE_PAPER;
        jam_init_fill(&spec, a);
        double sim = 0, t0 = now();
        FILE *fp = tmpfile();
        jam_sink *sink;
        jam_png_sink_create(fp, &down, &sink);
        struct jam_sink_info info = { n, frames, 0, 1 };
        jam_sink_begin(sink, &info);
        for (size_t t = 0; t < frames; t++) {
            double s0 = now();
            jam_model_moving(&model, a, mov);
            struct jam_frame f = { t, &model, n, 1, (n + 63) / 64, jam_ring_words(a), mov,
                                   NULL, 0, true, NULL, NULL, NULL, NULL, 0 };
            double s1 = now();
            jam_sink_frame(sink, &f);
            double s2 = now();
            jam_model_step(&model, a, b);
            jam_ring *tmp = a;
            a = b;
            b = tmp;
            sim += (s1 - s0) + (now() - s2);
        }
        jam_sink_end(sink);
        double total = now() - t0;
        printf("  10^5 x 10^5 cells -> 2000^2 %-6s total %6.3f s: sim %6.3f s, "
               "downsample+encode %6.3f s, %ld bytes\n", pass ? "flow" : "paper",
               total, sim, total - sim, ftell(fp));
        jam_sink_destroy(sink);
        fclose(fp);
    }
    return 0;
}
