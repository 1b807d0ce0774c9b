/*
 * One animation frame as a PNG (render/png_frame.c): an opaque image is
 * packed to RGB top row first from OpenGL's last-row-first order, one with
 * any alpha below 255 is refused the packing; both written at every level
 * decode (libpng's reader, here) to the very pixels given, RGB or RGBA,
 * and higher levels make smaller files of these flat colours.
 *
 *   test_png_frame
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "expect.h"
#include "png_frame.h"

enum { W = 97, H = 61 };

/* A frame like the animations': flat bands and a few blocks. */
static void draw(uint8_t *rgba)
{
    for (unsigned y = 0; y < H; y++)
        for (unsigned x = 0; x < W; x++) {
            uint8_t *p = rgba + 4 * ((size_t)y * W + x);
            bool car = (x / 7 + y / 9) % 5 == 0;
            p[0] = car ? 200 : (uint8_t)(60 + y);
            p[1] = car ? 40 : 80;
            p[2] = (uint8_t)(x * 2);
            p[3] = 255;
        }
}

/* Writes, reads back with libpng; the file's size, or 0 on failure. */
static long round_trip(const uint8_t *pixels, unsigned channels, int level, uint8_t *back,
                       png_uint_32 *format)
{
    FILE *fp = tmpfile();
    char why[200];
    if (!fp || jam_png_frame_write(fp, pixels, channels, W, H, level, why, sizeof why) != JAM_OK)
        return 0;
    long size = ftell(fp);
    rewind(fp);
    png_image img = { .version = PNG_IMAGE_VERSION };
    if (!png_image_begin_read_from_stdio(&img, fp))
        return 0;
    *format = img.format;
    img.format = channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA;
    int ok = png_image_finish_read(&img, NULL, back, 0, NULL);
    fclose(fp);
    return ok ? size : 0;
}

int main(void)
{
    uint8_t *rgba = malloc(W * H * 4), *flipped = malloc(W * H * 4),
            *packed = malloc(W * H * 4 + 1), *back = malloc(W * H * 4);
    draw(rgba);
    for (unsigned y = 0; y < H; y++) /* as OpenGL reads it */
        memcpy(flipped + (size_t)y * W * 4, rgba + (size_t)(H - 1 - y) * W * 4, W * 4);

    EXPECT(jam_png_frame_pack(packed, flipped, W, H, true), "an opaque frame packs");
    bool same = true;
    for (size_t i = 0; i < (size_t)W * H; i++)
        same &= memcmp(packed + 3 * i, rgba + 4 * i, 3) == 0;
    EXPECT(same, "packed RGB is the frame, top row first");
    EXPECT(jam_png_frame_pack(packed, rgba, W, H, false), "unflipped too");
    long sizes[10] = { 0 };
    for (int level = 1; level <= 9; level++) {
        png_uint_32 format = 0;
        EXPECT(jam_png_frame_pack(packed, flipped, W, H, true), "packs again");
        sizes[level] = round_trip(packed, 3, level, back, &format);
        EXPECT(sizes[level] > 0, "level %d writes and reads back", level);
        EXPECT(format == PNG_FORMAT_RGB, "level %d: an RGB file (no alpha)", level);
        bool equal = true;
        for (size_t i = 0; i < (size_t)W * H; i++)
            equal &= memcmp(back + 3 * i, rgba + 4 * i, 3) == 0;
        EXPECT(equal, "level %d: the pixels given", level);
    }
    EXPECT(sizes[9] < sizes[1], "level 9 (%ld bytes) is smaller than level 1 (%ld)", sizes[9],
           sizes[1]);

    /* One translucent pixel: the frame keeps its alpha. */
    flipped[4 * (3 * W + 5) + 3] = 128;
    rgba[4 * ((H - 1 - 3) * W + 5) + 3] = 128;
    EXPECT(!jam_png_frame_pack(packed, flipped, W, H, true), "a translucent frame does not pack");
    png_uint_32 format = 0;
    EXPECT(round_trip(rgba, 4, -1, back, &format) > 0, "RGBA at the default level");
    EXPECT(format == PNG_FORMAT_RGBA && memcmp(back, rgba, W * H * 4) == 0,
           "an RGBA file of the pixels given");

    /* A stream that cannot be written: a failure, not a crash. */
    FILE *ro = fopen("/dev/full", "w");
    if (ro) {
        setvbuf(ro, NULL, _IONBF, 0);
        char why[200] = "";
        enum jam_status st = jam_png_frame_write(ro, rgba, 4, W, H, 3, why, sizeof why);
        EXPECT(st == JAM_EIO && why[0], "a full disk: JAM_EIO with a reason (%s)", why);
        fclose(ro);
    }
    free(rgba);
    free(flipped);
    free(packed);
    free(back);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
