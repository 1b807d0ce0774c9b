/*
 * One animation image as a PNG file (a frame of `animate -o f/%05d.png`).
 * The frames are flat colours on an opaque background, so they are
 * written as RGB (the alpha channel is all 255: a quarter of the bytes for
 * nothing) with no PNG filter at zlib level 3 by default.  Measured on the
 * 1280 x 720 frames of the six-row road of bench_video.sh (one frame,
 * libpng 1.6, against what png_image_write wrote before: RGBA, all
 * filters, level 6: 19.5 kB in 25 ms): RGB with no filter is the smallest
 * at every level (level 1 27.7 kB in 4.3 ms, 3 25.8 kB in 4.1 ms, 6 14.3
 * kB in 7.9 ms, 9 12.7 kB in 18 ms), the Sub and Up filters are 10-20%
 * larger at the same speed, Z_RLE is 1.4-2.7x larger, and all filters
 * (libpng's heuristic) 2.5-5x slower.  Level 3 is the fastest within 1.5x
 * the old size; --png-level 6..9 for smaller files.  A frame that is not
 * opaque keeps its alpha.  The image is packed to RGB as it is copied for
 * the encoder's thread (jam_png_frame_pack), one pass over it.
 */
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include "png_frame.h"

struct frame_error {
    char why[160];
};

static void on_error(png_structp png, png_const_charp msg)
{
    struct frame_error *e = png_get_error_ptr(png);
    snprintf(e->why, sizeof e->why, "%s", msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

bool jam_png_frame_pack(uint8_t *dst, const uint8_t *rgba, unsigned width,
                            unsigned height, bool flip)
{
    /* One pass: the copy packs RGB and notes whether every alpha is 255. */
    const size_t row = (size_t)width * 4;
    unsigned all = 255;
    for (unsigned y = 0; y < height; y++) {
        const uint8_t *src = rgba + (flip ? height - 1 - y : y) * row;
        uint8_t *d = dst + (size_t)y * width * 3;
        for (unsigned x = 0; x < width; x++) {
            memcpy(d + 3 * (size_t)x, src + 4 * (size_t)x, 3);
            all &= src[4 * (size_t)x + 3];
        }
    }
    return all == 255;
}

/* What libpng may jump out of. */
struct frame {
    const uint8_t *pixels;
    unsigned width, height, channels;
    struct frame_error e;
};

static void write_rows(png_structp png, png_infop info, FILE *fp, const struct frame *f,
                       int level)
{
    png_init_io(png, fp);
    png_set_IHDR(png, info, f->width, f->height, 8,
                 f->channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, 0, PNG_FILTER_NONE);
    png_set_compression_level(png, level >= 0 && level <= 9 ? level : JAM_PNG_FRAME_LEVEL);
    png_write_info(png, info);
    for (unsigned y = 0; y < f->height; y++)
        png_write_row(png, f->pixels + (size_t)y * f->width * f->channels);
    png_write_end(png, info);
}

enum jam_status jam_png_frame_write(FILE *fp, const uint8_t *pixels, unsigned channels,
                                    unsigned width, unsigned height, int level, char *why,
                                    size_t why_len)
{
    struct frame f = { .pixels = pixels, .width = width, .height = height,
                       .channels = channels };
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &f.e, on_error,
                                              on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    enum jam_status st = JAM_OK;
    if (!info) {
        snprintf(why, why_len, "out of memory");
        st = JAM_ENOMEM;
    } else if (setjmp(png_jmpbuf(png))) {
        snprintf(why, why_len, "%s", f.e.why[0] ? f.e.why : "write failed");
        st = JAM_EIO;
    } else {
        write_rows(png, info, fp, &f, level);
    }
    png_destroy_write_struct(&png, info ? &info : NULL);
    return st;
}
