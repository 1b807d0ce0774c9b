/* See fonts.h: the faces resolved once, as an image surface resolves them. */
#include <pthread.h>

#include <cairo.h>

#include "fonts.h"

/* Held for the process: the toy faces keep what they resolved to. */
static cairo_font_face_t *held[4];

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
    /* An image surface's options (its metrics hinted), without making a
     * surface: cairo numbers its surfaces per process, and an SVG names
     * its parts by those numbers. */
    cairo_font_options_t *options = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_ON);
    cairo_matrix_t size, identity;
    cairo_matrix_init_scale(&size, 10, 10);
    cairo_matrix_init_identity(&identity);
    for (unsigned i = 0; i < sizeof faces / sizeof *faces; i++) {
        held[i] = cairo_toy_font_face_create(faces[i].family, CAIRO_FONT_SLANT_NORMAL,
                                             faces[i].weight);
        cairo_scaled_font_t *font = cairo_scaled_font_create(held[i], &size, &identity, options);
        cairo_scaled_font_destroy(font);
    }
    cairo_font_options_destroy(options);
}

void jam_fonts_settle(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, settle);
}
