/*
 * The PNG sink: space-time diagram rows from the rasteriser, written with
 * libpng as they come, so memory is one row whatever the number of steps.
 *
 * libpng reports errors by longjmp; every entry point that calls libpng
 * sets the jump target first, and the jump never leaves this file: it
 * becomes the sink's sticky status and error text.  No tIME chunk is
 * written, so equal runs give byte-identical files.
 */
#include <errno.h>
#include <png.h>
#include <zlib.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

#include "raster.h"
#include "palette.h"
#include "sink_internal.h"
#include "writer_internal.h"

struct png_sink {
    jam_sink base;
    struct jam_write_target out;
    const struct jam_diagram_options *opt;
    struct raster *raster;
    png_structp png;
    png_infop info;
    char png_error[160];  /* libpng's own message, kept for the sink's */
    /* 8-bit images: the first rows, kept until the settings are chosen. */
    uint8_t *trial;
    size_t trial_rows, row_bytes;
};

static void on_png_error(png_structp png, png_const_charp msg)
{
    struct png_sink *s = png_get_error_ptr(png);
    snprintf(s->png_error, sizeof s->png_error, "%s", msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* warnings are not errors; the library never prints */
}

/* zlib settings chosen by measurement on space-time diagrams (bench_png,
 * 4096 x 4096, all filters x strategies x levels): no PNG filter and
 * Z_FILTERED everywhere; level 6 for packed rows (1-bit: 1.05x the smallest
 * file at ~2000 Mpixel/s; 2-bit: 1.22x at ~900), level 8 for 8-bit rows
 * (1.001x the smallest at ~130 Mpixel/s, where level 6 is twice the size).
 * The diagrams repeat along the diagonals, which filters do not see and
 * long matches do. */
static void set_compression(png_structp png, const struct jam_raster_layout *l, int level)
{
    png_set_filter(png, 0, PNG_FILTER_NONE);
    png_set_compression_strategy(png, Z_FILTERED);
    png_set_compression_level(png, level >= 0 ? level : l->bit_depth < 8 ? 6 : 8);
}

/*
 * Averaged 8-bit diagrams come in kinds that want different settings: the
 * ones above (level 8, no filter: 40 KB for 10^6 x 10^6 into 2000^2,
 * where the Up filter and Huffman coding alone give 1.8 MB); fine noise,
 * each pixel a mean over a thousand sites of a random ring, which LZ77
 * matches poorly and slowly and the Up filter with Huffman coding alone
 * compresses best and fastest (2^20 x 2^15 into 1024^2: 224 KB in 9 ms
 * against 487 KB in 77 ms).  The first TRIAL_ROWS rows, compressed both
 * ways, chose the better for the whole image on every diagram tried (by
 * margins of 1.6x to 7x).  Left alone: coarser noise in colour, where level
 * 8's lazy matching gains 6% over level 3 in 9 times the time (128000
 * sites into 2000^2 in the flow style: 3.9 MB in 1.9 s against 4.2 MB in
 * 0.21 s), since the first rows cannot tell that from the repeating
 * diagrams where level 3 loses 2x (they repeat over more rows).
 */
#define TRIAL_ROWS 16

/* The size of rows[0..n) as IDAT data with one filter and zlib setting
 * (SIZE_MAX if out of memory: that setting is not chosen). */
static size_t deflated_size(const uint8_t *rows, size_t n, size_t row_bytes, bool up,
                            int level, int strategy)
{
    size_t len = n * (1 + row_bytes);
    uint8_t *in = malloc(len), *out = malloc(compressBound((uLong)len));
    z_stream z = { 0 };
    size_t size = SIZE_MAX;
    if (in && out && deflateInit2(&z, level, Z_DEFLATED, 15, 8, strategy) == Z_OK) {
        uint8_t *p = in;
        for (size_t i = 0; i < n; i++) {
            *p++ = up ? 2 : 0; /* the row's filter byte */
            for (size_t k = 0; k < row_bytes; k++)
                *p++ = (uint8_t)(rows[i * row_bytes + k] -
                                 (up && i ? rows[(i - 1) * row_bytes + k] : 0));
        }
        z.next_in = in;
        z.avail_in = (uInt)len;
        z.next_out = out;
        z.avail_out = (uInt)compressBound((uLong)len);
        if (deflate(&z, Z_FINISH) == Z_STREAM_END)
            size = z.total_out;
        deflateEnd(&z);
    }
    free(in);
    free(out);
    return size;
}

/* The settings for the rest of the image, then the rows kept so far. */
static void settle(struct png_sink *s)
{
    /* Fastest first; the last is set_compression's. */
    static const struct {
        bool up;
        int level, strategy;
    } ways[] = { { true, 6, Z_HUFFMAN_ONLY }, { false, 8, Z_FILTERED } };
    enum { WAYS = sizeof ways / sizeof *ways };
    size_t size[WAYS], smallest = SIZE_MAX;
    for (size_t i = 0; i < WAYS; i++) {
        size[i] = deflated_size(s->trial, s->trial_rows, s->row_bytes, ways[i].up,
                                ways[i].level, ways[i].strategy);
        smallest = size[i] < smallest ? size[i] : smallest;
    }
    size_t pick = WAYS - 1;
    for (size_t i = WAYS; i-- > 0;) /* the fastest of the smallest */
        if (size[i] == smallest && size[i] != SIZE_MAX)
            pick = i;
    png_set_filter(s->png, 0, ways[pick].up ? PNG_FILTER_UP : PNG_FILTER_NONE);
    png_set_compression_strategy(s->png, ways[pick].strategy);
    png_set_compression_level(s->png, ways[pick].level);
    uint8_t *rows = s->trial;
    s->trial = NULL; /* written through from here */
    for (size_t i = 0; i < s->trial_rows; i++)
        png_write_row(s->png, rows + i * s->row_bytes);
    free(rows);
}

static enum jam_status fail_png(struct png_sink *s, const char *when)
{
    if (s->out.failed)
        return jam_sink_fail(&s->base, JAM_EIO, "write failed: %s", jam_target_why(&s->out));
    return jam_sink_fail(&s->base, JAM_EIO, "libpng %s: %s", when,
                         s->png_error[0] ? s->png_error : "failed");
}

static void write_png(png_structp png, png_bytep data, size_t len)
{
    if (!jam_target_write(png_get_io_ptr(png), data, len))
        png_error(png, "write failed");
}

static void flush_png(png_structp png)
{
    (void)png; /* the end flushes, once */
}

static enum jam_status png_begin(jam_sink *base, const struct jam_sink_info *info)
{
    struct png_sink *s = (struct png_sink *)base;
    char why[240];
    enum jam_status st;
    s->raster = jam_raster_create(s->opt, info->sites, info->rows, info->frames, info->tracers,
                              &st, why, sizeof why);
    if (!s->raster)
        return jam_sink_fail(base, st, "%s", why);
    base->counts_words = jam_raster_counts_words(s->raster);
    const struct jam_raster_layout *l = jam_raster_layout(s->raster);

    s->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, s, on_png_error,
                                     on_png_warning);
    s->info = s->png ? png_create_info_struct(s->png) : NULL;
    if (!s->info)
        return jam_sink_fail(base, JAM_ENOMEM, "out of memory for libpng");
    if (setjmp(png_jmpbuf(s->png)))
        return fail_png(s, "header");

    png_set_write_fn(s->png, &s->out, write_png, flush_png);
    /* libpng refuses images over a million pixels a side unless told. */
    png_set_user_limits(s->png, 0x7fffffff, 0x7fffffff);
    int type = l->format == RASTER_RGB8 ? PNG_COLOR_TYPE_RGB
               : l->format == RASTER_INDEXED ? PNG_COLOR_TYPE_PALETTE
                                             : PNG_COLOR_TYPE_GRAY;
    png_set_IHDR(s->png, s->info, (png_uint_32)l->width, (png_uint_32)l->height,
                 (int)l->bit_depth, type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (l->format == RASTER_INDEXED) {
        png_color colours[16];
        for (unsigned i = 0; i < l->entries; i++) {
            struct rgb c = jam_raster_entry_colour(l, i);
            colours[i] = (png_color){ c.r, c.g, c.b };
        }
        png_set_PLTE(s->png, s->info, colours, (int)l->entries);
    }
    png_text text[16];
    size_t count = s->opt->text_count < 16 ? s->opt->text_count : 16;
    for (size_t i = 0; i < count; i++)
        text[i] = (png_text){ .compression = PNG_TEXT_COMPRESSION_NONE,
                              .key = (char *)s->opt->text[i].key,
                              .text = (char *)s->opt->text[i].value };
    if (count)
        png_set_text(s->png, s->info, text, (int)count);
    set_compression(s->png, l, s->opt->zlib_level);
    png_write_info(s->png, s->info);
    if (l->bit_depth == 8 && s->opt->zlib_level < 0 && l->height > 1) {
        s->row_bytes = png_get_rowbytes(s->png, s->info);
        s->trial = malloc(TRIAL_ROWS * s->row_bytes);
        if (!s->trial)
            return jam_sink_fail(base, JAM_ENOMEM, "out of memory for the first rows");
    }
    return JAM_OK;
}

static enum jam_status write_row(void *ctx, const uint8_t *row)
{
    struct png_sink *s = ctx;
    if (s->trial) {
        memcpy(s->trial + s->trial_rows++ * s->row_bytes, row, s->row_bytes);
        if (s->trial_rows == TRIAL_ROWS)
            settle(s);
        return JAM_OK;
    }
    png_write_row(s->png, row); /* errors longjmp to the caller's target */
    return JAM_OK;
}

static enum jam_status png_frame(jam_sink *base, const struct jam_frame *frame)
{
    struct png_sink *s = (struct png_sink *)base;
    if (setjmp(png_jmpbuf(s->png)))
        return fail_png(s, "row");
    enum jam_status st = jam_raster_frame(s->raster, frame, write_row, s);
    if (st == JAM_EINVAL)
        return jam_sink_fail(base, st, "more frames than announced, or of another size");
    return st;
}

static uint64_t png_parts_ahead(const jam_sink *base)
{
    return jam_raster_parts_ahead(((const struct png_sink *)base)->raster);
}

static void png_frame_part(jam_sink *base, const uint64_t *words, size_t first, size_t end)
{
    jam_raster_frame_part(((struct png_sink *)base)->raster, words, first, end);
}

static enum jam_status png_parts_join(jam_sink *base, uint64_t frames)
{
    struct png_sink *s = (struct png_sink *)base;
    if (setjmp(png_jmpbuf(s->png)))
        return fail_png(s, "row");
    return jam_raster_parts_join(s->raster, frames, write_row, s);
}

static enum jam_status png_end(jam_sink *base)
{
    struct png_sink *s = (struct png_sink *)base;
    if (jam_raster_finish(s->raster) != JAM_OK)
        return jam_sink_fail(base, JAM_EINVAL, "fewer frames than announced");
    if (setjmp(png_jmpbuf(s->png)))
        return fail_png(s, "end");
    if (s->trial)
        settle(s);
    png_write_end(s->png, NULL);
    if (!jam_target_flush(&s->out))
        return jam_sink_fail(base, JAM_EIO, "write failed: %s", jam_target_why(&s->out));
    return JAM_OK;
}

static void png_destroy(jam_sink *base)
{
    struct png_sink *s = (struct png_sink *)base;
    if (s->png)
        png_destroy_write_struct(&s->png, s->info ? &s->info : NULL);
    jam_raster_destroy(s->raster);
    free(s->trial);
    free(s);
}

static const struct jam_sink_impl png_impl = {
    .begin = png_begin,
    .frame = png_frame,
    .end = png_end,
    .destroy = png_destroy,
    .parts_ahead = png_parts_ahead,
    .frame_part = png_frame_part,
    .parts_join = png_parts_join,
};

enum jam_status jam_png_sink_create(FILE *fp, const struct jam_diagram_options *options,
                                    jam_sink **sink)
{
    struct jam_writer w = jam_writer_of_file(fp);
    return jam_png_sink_create_to(&w, options, sink);
}

enum jam_status jam_png_sink_create_to(const struct jam_writer *to,
                                       const struct jam_diagram_options *options,
                                       jam_sink **sink)
{
    struct png_sink *s = calloc(1, sizeof *s);
    *sink = s ? &s->base : NULL;
    if (!s)
        return JAM_ENOMEM;
    s->base.impl = &png_impl;
    const struct style_palette *p = jam_palette_of(options->style);
    s->base.skips_moving = p->entry[CELL_MOVING] == p->entry[CELL_BLOCKED];
    jam_target_init(&s->out, to);
    s->opt = options;
    return JAM_OK;
}
