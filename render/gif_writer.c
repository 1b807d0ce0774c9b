/*
 * Animated GIF through giflib: a global palette chosen for the rendered
 * colours by median cut over the first frame's colours (5 bits a channel;
 * a frame with at most 256 such colours keeps them all), then a look-up
 * table from every 15-bit colour to its nearest entry (a 5-level colour
 * cube fills the rest of the palette, for colours that appear later), so
 * later frames
 * quantise by table and equal runs give equal bytes; the NETSCAPE2.0 block
 * for looping; a graphics
 * control block per frame with the delay in centiseconds; and only the
 * rectangle that differs from the previous frame is written.  giflib
 * writes through our output function, so it never creates files itself.
 */
#include <errno.h>
#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"
#include "writer_internal.h"

struct jam_gif {
    GifFileType *g;
    uint8_t lut[32768];    /* 15-bit colour -> palette entry */
    struct jam_write_target out;
    unsigned w, h, delay;
    uint8_t *prev, *cur;   /* palette indices of the last frame and this one */
    bool first, failed;
};

static int write_out(GifFileType *g, const GifByteType *data, int len)
{
    jam_gif *gif = g->UserData;
    return jam_target_write(&gif->out, data, (size_t)len) ? len : 0;
}

static unsigned key(const uint8_t *p)
{
    return (unsigned)(p[0] >> 3) << 10 | (unsigned)(p[1] >> 3) << 5 | (unsigned)(p[2] >> 3);
}

struct bin {
    unsigned key;
    uint64_t count, r, g, b;
};

static unsigned chan(unsigned k, int c)
{
    return (k >> (10 - 5 * c)) & 31;
}

/* Bins ordered by one channel, then by the whole key: one comparator a
 * channel, so qsort needs no state outside its arguments. */
static int by(const void *a, const void *b, int c)
{
    unsigned ka = ((const struct bin *)a)->key, kb = ((const struct bin *)b)->key;
    unsigned x = chan(ka, c), y = chan(kb, c);
    if (x != y)
        return x < y ? -1 : 1;
    return ka < kb ? -1 : ka > kb;
}

static int by_red(const void *a, const void *b)
{
    return by(a, b, 0);
}

static int by_green(const void *a, const void *b)
{
    return by(a, b, 1);
}

static int by_blue(const void *a, const void *b)
{
    return by(a, b, 2);
}

static int (*const by_channel[3])(const void *, const void *) = { by_red, by_green, by_blue };

/* Median cut: boxes of bins split at the median of their widest channel,
 * the most populous first, until 256 boxes or none splits; an entry per
 * box, the count-weighted mean of its colours. */
static int choose_palette(struct bin *bins, size_t n, GifColorType *out, int limit)
{
    struct { size_t lo, hi; } box[256];
    int boxes = 1;
    box[0].lo = 0;
    box[0].hi = n;
    if (n == 0)
        return 0;
    while (boxes < limit) {
        int best = -1;
        uint64_t most = 0;
        int best_c = 0;
        for (int i = 0; i < boxes; i++) {
            if (box[i].hi - box[i].lo < 2)
                continue;
            unsigned lo[3] = { 31, 31, 31 }, hi[3] = { 0, 0, 0 };
            uint64_t count = 0;
            for (size_t j = box[i].lo; j < box[i].hi; j++) {
                count += bins[j].count;
                for (int c = 0; c < 3; c++) {
                    unsigned v = chan(bins[j].key, c);
                    lo[c] = v < lo[c] ? v : lo[c];
                    hi[c] = v > hi[c] ? v : hi[c];
                }
            }
            int wide = 0;
            for (int c = 1; c < 3; c++)
                if (hi[c] - lo[c] > hi[wide] - lo[wide])
                    wide = c;
            uint64_t score = count * (hi[wide] - lo[wide] + 1);
            if (hi[wide] > lo[wide] && score > most) {
                most = score;
                best = i;
                best_c = wide;
            }
        }
        if (best < 0)
            break;
        qsort(bins + box[best].lo, box[best].hi - box[best].lo, sizeof *bins,
              by_channel[best_c]);
        uint64_t total = 0, half = 0;
        for (size_t j = box[best].lo; j < box[best].hi; j++)
            total += bins[j].count;
        size_t cut = box[best].lo + 1;
        for (size_t j = box[best].lo; j < box[best].hi - 1; j++) {
            half += bins[j].count;
            cut = j + 1;
            if (2 * half >= total)
                break;
        }
        box[boxes].lo = cut;
        box[boxes].hi = box[best].hi;
        box[best].hi = cut;
        boxes++;
    }
    for (int i = 0; i < boxes; i++) {
        uint64_t c = 0, r = 0, g = 0, b = 0;
        for (size_t j = box[i].lo; j < box[i].hi; j++) {
            c += bins[j].count;
            r += bins[j].r;
            g += bins[j].g;
            b += bins[j].b;
        }
        out[i] = (GifColorType){ (GifByteType)((r + c / 2) / c), (GifByteType)((g + c / 2) / c),
                                 (GifByteType)((b + c / 2) / c) };
    }
    return boxes;
}

/* The palette from the first frame, the look-up table, and the header. */
static bool start(jam_gif *gif, const uint8_t *rgba)
{
    size_t pixels = (size_t)gif->w * gif->h;
    struct bin *all = calloc(32768, sizeof *all);
    if (!all)
        return false;
    for (size_t i = 0; i < pixels; i++) {
        struct bin *b = &all[key(rgba + 4 * i)];
        b->count++;
        b->r += rgba[4 * i];
        b->g += rgba[4 * i + 1];
        b->b += rgba[4 * i + 2];
    }
    size_t n = 0;
    for (unsigned k = 0; k < 32768; k++)
        if (all[k].count) {
            all[k].key = k;
            all[n++] = all[k];
        }
    /* 131 entries for this frame's colours, and a 5-level cube so colours
     * that appear later (a car changing rows, new digits) stay close. */
    GifColorType colours[256] = { { 0, 0, 0 } };
    int used = choose_palette(all, n, colours, 131);
    free(all);
    for (int i = 0; i < 125; i++)
        colours[used++] = (GifColorType){ (GifByteType)(i / 25 * 255 / 4),
                                          (GifByteType)(i / 5 % 5 * 255 / 4),
                                          (GifByteType)(i % 5 * 255 / 4) };
    for (unsigned k = 0; k < 32768; k++) {
        int r = (int)chan(k, 0) * 8 + 4, g = (int)chan(k, 1) * 8 + 4, b = (int)chan(k, 2) * 8 + 4;
        int best = 0, dist = 1 << 30;
        for (int i = 0; i < used; i++) {
            int dr = r - colours[i].Red, dg = g - colours[i].Green, db = b - colours[i].Blue;
            int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
            if (d < dist) {
                dist = d;
                best = i;
            }
        }
        gif->lut[k] = (uint8_t)best;
    }
    ColorMapObject *map = GifMakeMapObject(256, colours);
    EGifSetGifVersion(gif->g, true);
    if (!map || EGifPutScreenDesc(gif->g, (int)gif->w, (int)gif->h, 8, 0, map) == GIF_ERROR) {
        GifFreeMapObject(map);
        return false;
    }
    GifFreeMapObject(map);
    /* Loop for ever: NETSCAPE2.0, sub-block 1, count 0. */
    static const GifByteType loop[3] = { 1, 0, 0 };
    return EGifPutExtensionLeader(gif->g, APPLICATION_EXT_FUNC_CODE) != GIF_ERROR &&
           EGifPutExtensionBlock(gif->g, 11, "NETSCAPE2.0") != GIF_ERROR &&
           EGifPutExtensionBlock(gif->g, 3, loop) != GIF_ERROR &&
           EGifPutExtensionTrailer(gif->g) != GIF_ERROR;
}

enum jam_status jam_gif_create(FILE *fp, unsigned width, unsigned height, unsigned fps,
                               jam_gif **out)
{
    struct jam_writer w = jam_writer_of_file(fp);
    return jam_gif_create_to(&w, width, height, fps, out);
}

enum jam_status jam_gif_create_to(const struct jam_writer *to, unsigned width, unsigned height,
                                  unsigned fps, jam_gif **out)
{
    *out = NULL;
    if (width == 0 || height == 0 || width > 65535 || height > 65535)
        return JAM_ERANGE;
    jam_gif *gif = calloc(1, sizeof *gif);
    if (!gif)
        return JAM_ENOMEM;
    jam_target_init(&gif->out, to);
    gif->w = width;
    gif->h = height;
    gif->delay = jam_gif_delay_at(fps);
    gif->prev = malloc((size_t)width * height);
    gif->cur = malloc((size_t)width * height);
    gif->first = true;
    int err = 0;
    gif->g = gif->prev && gif->cur ? EGifOpen(gif, write_out, &err) : NULL;
    if (!gif->g) {
        free(gif->prev);
        free(gif->cur);
        free(gif);
        return JAM_ENOMEM;
    }
    *out = gif;
    return JAM_OK;
}

enum jam_status jam_gif_add(jam_gif *gif, const uint8_t *rgba)
{
    if (gif->failed || (gif->first && !start(gif, rgba))) {
        gif->failed = true;
        return JAM_EIO;
    }
    const unsigned w = gif->w, h = gif->h;
    for (size_t i = 0; i < (size_t)w * h; i++)
        gif->cur[i] = gif->lut[key(rgba + 4 * i)];
    /* The rectangle that changed (all of it the first time). */
    unsigned x0 = 0, y0 = 0, x1 = w - 1, y1 = h - 1;
    if (!gif->first) {
        x0 = w;
        y0 = h;
        x1 = y1 = 0;
        for (unsigned y = 0; y < h; y++)
            for (unsigned x = 0; x < w; x++)
                if (gif->cur[(size_t)y * w + x] != gif->prev[(size_t)y * w + x]) {
                    x0 = x < x0 ? x : x0;
                    x1 = x > x1 ? x : x1;
                    y0 = y < y0 ? y : y0;
                    y1 = y > y1 ? y : y1;
                }
        if (x0 > x1) /* nothing changed: one pixel, so the delay is kept */
            x0 = x1 = y0 = y1 = 0;
    }
    GraphicsControlBlock gcb = { .DisposalMode = DISPOSE_DO_NOT,
                                 .DelayTime = (int)gif->delay,
                                 .TransparentColor = NO_TRANSPARENT_COLOR };
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif->g, GRAPHICS_EXT_FUNC_CODE, 4, ext) == GIF_ERROR ||
        EGifPutImageDesc(gif->g, (int)x0, (int)y0, (int)(x1 - x0 + 1), (int)(y1 - y0 + 1),
                         false, NULL) == GIF_ERROR) {
        gif->failed = true;
        return JAM_EIO;
    }
    for (unsigned y = y0; y <= y1; y++)
        if (EGifPutLine(gif->g, gif->cur + (size_t)y * w + x0, (int)(x1 - x0 + 1)) ==
            GIF_ERROR) {
            gif->failed = true;
            return JAM_EIO;
        }
    uint8_t *t = gif->prev;
    gif->prev = gif->cur;
    gif->cur = t;
    gif->first = false;
    return JAM_OK;
}

unsigned jam_gif_delay(const jam_gif *gif) { return gif->delay; }

enum jam_status jam_gif_hold(jam_gif *gif, unsigned centiseconds)
{
    if (gif->failed || gif->first)
        return gif->failed ? JAM_EIO : JAM_OK;
    /* One pixel rewritten as it was: a frame that only waits. */
    GraphicsControlBlock gcb = { .DisposalMode = DISPOSE_DO_NOT,
                                 .DelayTime = (int)(centiseconds < 65535 ? centiseconds : 65535),
                                 .TransparentColor = NO_TRANSPARENT_COLOR };
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif->g, GRAPHICS_EXT_FUNC_CODE, 4, ext) == GIF_ERROR ||
        EGifPutImageDesc(gif->g, 0, 0, 1, 1, false, NULL) == GIF_ERROR ||
        EGifPutLine(gif->g, gif->prev, 1) == GIF_ERROR) {
        gif->failed = true;
        return JAM_EIO;
    }
    return JAM_OK;
}

const char *jam_gif_error(const jam_gif *gif)
{
    return gif->out.failed ? jam_target_why(&gif->out) : "the GIF encoder failed";
}

enum jam_status jam_gif_finish(jam_gif *gif, char *why, size_t why_len)
{
    int err = 0;
    bool ok = !gif->failed;
    if (EGifCloseFile(gif->g, &err) == GIF_ERROR)
        ok = false;
    if (ok && !jam_target_flush(&gif->out))
        ok = false;
    if (!ok && why) {
        if (gif->out.failed)
            snprintf(why, why_len, "write failed: %s", jam_target_why(&gif->out));
        else
            snprintf(why, why_len, "GIF write failed%s%s", err ? ": " : "",
                     err ? GifErrorString(err) : "");
    }
    free(gif->prev);
    free(gif->cur);
    free(gif);
    return ok ? JAM_OK : JAM_EIO;
}
