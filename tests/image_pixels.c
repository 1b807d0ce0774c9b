/*
 * Decodes a PNG (libpng) or an animated GIF (giflib, every frame composited
 * as a viewer shows it) and writes its pixels to stdout as "W H FRAMES\n"
 * followed by FRAMES x H x W RGBA bytes: what the tests compare, so that
 * two files are judged by what they show rather than by their bytes.
 */
#include <gif_lib.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int png_pixels(const char *path)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path)) {
        fprintf(stderr, "image_pixels: %s: %s\n", path, img.message);
        return 1;
    }
    img.format = PNG_FORMAT_RGBA;
    size_t size = PNG_IMAGE_SIZE(img);
    unsigned char *buf = malloc(size);
    if (!buf || !png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        fprintf(stderr, "image_pixels: %s: %s\n", path, buf ? img.message : "out of memory");
        free(buf);
        return 1;
    }
    printf("%u %u 1\n", img.width, img.height);
    fwrite(buf, 1, size, stdout);
    free(buf);
    return 0;
}

static int gif_pixels(const char *path)
{
    int err;
    GifFileType *gif = DGifOpenFileName(path, &err);
    if (!gif || DGifSlurp(gif) != GIF_OK) {
        fprintf(stderr, "image_pixels: %s: %s\n", path, GifErrorString(gif ? gif->Error : err));
        if (gif)
            DGifCloseFile(gif, &err);
        return 1;
    }
    size_t w = (size_t)gif->SWidth, h = (size_t)gif->SHeight;
    unsigned char *canvas = calloc(w * h, 4), *saved = malloc(w * h * 4);
    if (!canvas || !saved) {
        free(canvas);
        free(saved);
        DGifCloseFile(gif, &err);
        return 1;
    }
    printf("%zu %zu %d\n", w, h, gif->ImageCount);
    for (int i = 0; i < gif->ImageCount; i++) {
        const SavedImage *im = &gif->SavedImages[i];
        GraphicsControlBlock gcb = { .DisposalMode = DISPOSAL_UNSPECIFIED,
                                     .TransparentColor = NO_TRANSPARENT_COLOR };
        DGifSavedExtensionToGCB(gif, i, &gcb);
        const ColorMapObject *map = im->ImageDesc.ColorMap ? im->ImageDesc.ColorMap
                                                           : gif->SColorMap;
        memcpy(saved, canvas, w * h * 4);
        const GifImageDesc *d = &im->ImageDesc;
        for (int y = 0; y < d->Height; y++)
            for (int x = 0; x < d->Width; x++) {
                int c = im->RasterBits[(size_t)y * (size_t)d->Width + (size_t)x];
                size_t cx = (size_t)(d->Left + x), cy = (size_t)(d->Top + y);
                if (c == gcb.TransparentColor || cx >= w || cy >= h || !map ||
                    c >= map->ColorCount)
                    continue;
                unsigned char *p = canvas + 4 * (cy * w + cx);
                p[0] = map->Colors[c].Red;
                p[1] = map->Colors[c].Green;
                p[2] = map->Colors[c].Blue;
                p[3] = 255;
            }
        fwrite(canvas, 1, w * h * 4, stdout);
        if (gcb.DisposalMode == DISPOSE_BACKGROUND) {
            for (int y = 0; y < d->Height; y++)
                for (int x = 0; x < d->Width; x++) {
                    size_t cx = (size_t)(d->Left + x), cy = (size_t)(d->Top + y);
                    if (cx < w && cy < h)
                        memset(canvas + 4 * (cy * w + cx), 0, 4);
                }
        } else if (gcb.DisposalMode == DISPOSE_PREVIOUS) {
            memcpy(canvas, saved, w * h * 4);
        }
    }
    free(canvas);
    free(saved);
    DGifCloseFile(gif, &err);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fputs("usage: image_pixels FILE.png|FILE.gif\n", stderr);
        return 2;
    }
    size_t n = strlen(argv[1]);
    return n > 4 && strcmp(argv[1] + n - 4, ".gif") == 0 ? gif_pixels(argv[1])
                                                        : png_pixels(argv[1]);
}
