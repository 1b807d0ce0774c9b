/* See fonts.h: the faces resolved once, as an image surface resolves them. */
#include <pthread.h>

#include <cairo.h>

#include "fonts.h"

static void settle(void)
{
    static const struct {
        const char *family;
        cairo_font_weight_t weight;
    } faces[] = {
        { "DejaVu Sans", CAIRO_FONT_WEIGHT_NORMAL },
        { "DejaVu Sans", CAIRO_FONT_WEIGHT_BOLD },
        { "DejaVu Sans Mono", CAIRO_FONT_WEIGHT_NORMAL },
        { "DejaVu Sans Mono", CAIRO_FONT_WEIGHT_BOLD },
    };
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t *cr = cairo_create(s);
    for (unsigned i = 0; i < sizeof faces / sizeof *faces; i++) {
        cairo_text_extents_t ext;
        cairo_select_font_face(cr, faces[i].family, CAIRO_FONT_SLANT_NORMAL, faces[i].weight);
        cairo_set_font_size(cr, 10);
        cairo_text_extents(cr, "x", &ext);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

void jam_fonts_settle(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, settle);
}
