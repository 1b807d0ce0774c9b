/*
 * A figure's image as a PNG through libpng rather than cairo's writer, for
 * the pHYs chunk: the resolution that LaTeX and office programs size the
 * picture by.  RGB, 8 bits, no tIME chunk, so equal figures are equal
 * bytes.  libpng reports errors by longjmp, caught here.
 */
#include <png.h>
#include <setjmp.h>
#include <stdlib.h>

#include "figure_surface.h"
#include "writer_internal.h"

static void on_error(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static void write_png(png_structp png, png_bytep data, size_t len)
{
    if (!jam_target_write(png_get_io_ptr(png), data, len))
        png_longjmp(png, 1);
}

static void flush_png(png_structp png)
{
    (void)png; /* the figure's end flushes, once */
}

enum jam_status jam_figure_png_write(cairo_surface_t *image, struct jam_write_target *to,
                                     double dpi)
{
    const int w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
    const int stride = cairo_image_surface_get_stride(image);
    const unsigned char *data = cairo_image_surface_get_data(image);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    /* volatile: set before the jump target, read after a longjmp to it */
    png_bytep volatile row = malloc((size_t)w * 3);
    enum jam_status st = JAM_EIO;
    if (!png || !info || !row || !data)
        goto done;
    if (setjmp(png_jmpbuf(png)))
        goto done;
    png_set_write_fn(png, to, write_png, flush_png);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_uint_32 per_metre = (png_uint_32)(dpi / 0.0254 + 0.5);
    png_set_pHYs(png, info, per_metre, per_metre, PNG_RESOLUTION_METER);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        /* cairo's RGB24: one native-endian 32-bit xRGB word a pixel. */
        const uint32_t *src = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
        for (int x = 0; x < w; x++) {
            row[3 * x] = (png_byte)(src[x] >> 16);
            row[3 * x + 1] = (png_byte)(src[x] >> 8);
            row[3 * x + 2] = (png_byte)src[x];
        }
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    st = JAM_OK;
done:
    png_destroy_write_struct(&png, &info);
    free(row);
    return st;
}
