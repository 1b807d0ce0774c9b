/*
 * Animated GIF through giflib: a fixed global palette (the 216-colour cube
 * and a 40-step grey ramp), so quantisation is a table look-up and equal
 * frames give equal bytes; the NETSCAPE2.0 block for looping; a graphics
 * control block per frame with the delay in centiseconds; and only the
 * rectangle that differs from the previous frame is written.  giflib
 * writes through our output function, so it never creates files itself.
 */
#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"

struct jam_gif {
    GifFileType *g;
    FILE *fp;
    unsigned w, h, delay;
    uint8_t *prev, *cur;   /* palette indices of the last frame and this one */
    bool first, failed;
};

static int write_out(GifFileType *g, const GifByteType *data, int len)
{
    FILE *fp = g->UserData;
    return (int)fwrite(data, 1, (size_t)len, fp);
}

static uint8_t quantise(const uint8_t *p)
{
    int r = p[0], g = p[1], b = p[2];
    int hi = r > g ? (r > b ? r : b) : (g > b ? g : b);
    int lo = r < g ? (r < b ? r : b) : (g < b ? g : b);
    if (hi - lo < 10)
        return (uint8_t)(216 + ((r + g + b) / 3 * 39 + 127) / 255);
    return (uint8_t)(36 * ((r * 5 + 127) / 255) + 6 * ((g * 5 + 127) / 255) +
                     (b * 5 + 127) / 255);
}

jam_gif *jam_gif_create(FILE *fp, unsigned width, unsigned height, unsigned fps)
{
    if (width == 0 || height == 0 || width > 65535 || height > 65535)
        return NULL;
    jam_gif *gif = calloc(1, sizeof *gif);
    if (!gif)
        return NULL;
    gif->fp = fp;
    gif->w = width;
    gif->h = height;
    unsigned cs = fps ? (100 + fps / 2) / fps : 4;
    gif->delay = cs < 2 ? 2 : cs; /* browsers turn 0 and 1 into 10 */
    gif->prev = malloc((size_t)width * height);
    gif->cur = malloc((size_t)width * height);
    gif->first = true;
    int err = 0;
    gif->g = gif->prev && gif->cur ? EGifOpen(fp, write_out, &err) : NULL;
    if (!gif->g) {
        free(gif->prev);
        free(gif->cur);
        free(gif);
        return NULL;
    }
    GifColorType colours[256];
    for (int i = 0; i < 216; i++)
        colours[i] = (GifColorType){ (GifByteType)(i / 36 * 51), (GifByteType)(i / 6 % 6 * 51),
                                     (GifByteType)(i % 6 * 51) };
    for (int i = 0; i < 40; i++) {
        GifByteType v = (GifByteType)((i * 255 + 19) / 39);
        colours[216 + i] = (GifColorType){ v, v, v };
    }
    ColorMapObject *map = GifMakeMapObject(256, colours);
    EGifSetGifVersion(gif->g, true);
    if (!map || EGifPutScreenDesc(gif->g, (int)width, (int)height, 8, 0, map) == GIF_ERROR)
        gif->failed = true;
    GifFreeMapObject(map);
    /* Loop for ever: NETSCAPE2.0, sub-block 1, count 0. */
    static const GifByteType loop[3] = { 1, 0, 0 };
    if (!gif->failed &&
        (EGifPutExtensionLeader(gif->g, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
         EGifPutExtensionBlock(gif->g, 11, "NETSCAPE2.0") == GIF_ERROR ||
         EGifPutExtensionBlock(gif->g, 3, loop) == GIF_ERROR ||
         EGifPutExtensionTrailer(gif->g) == GIF_ERROR))
        gif->failed = true;
    return gif;
}

enum jam_status jam_gif_add(jam_gif *gif, const uint8_t *rgba)
{
    if (gif->failed)
        return JAM_EIO;
    const unsigned w = gif->w, h = gif->h;
    for (size_t i = 0; i < (size_t)w * h; i++)
        gif->cur[i] = quantise(rgba + 4 * i);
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

enum jam_status jam_gif_finish(jam_gif *gif, char *why, size_t why_len)
{
    int err = 0;
    bool ok = !gif->failed;
    if (EGifCloseFile(gif->g, &err) == GIF_ERROR)
        ok = false;
    if (ok && (fflush(gif->fp) != 0 || ferror(gif->fp)))
        ok = false;
    if (!ok && why)
        snprintf(why, why_len, "GIF write failed%s%s", err ? ": " : "",
                 err ? GifErrorString(err) : "");
    free(gif->prev);
    free(gif->cur);
    free(gif);
    return ok ? JAM_OK : JAM_EIO;
}
