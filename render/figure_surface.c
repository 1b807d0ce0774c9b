/* Cairo surfaces for figures (figure_surface.h). */
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <math.h>
#include <string.h>

#include "figure_surface.h"
#include "fonts.h"
#include "writer_internal.h"

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len)
{
    return jam_target_write(closure, data, len) ? CAIRO_STATUS_SUCCESS
                                                : CAIRO_STATUS_WRITE_ERROR;
}

void jam_figure_series_rgb(enum jam_palette palette, unsigned index, double rgb[3])
{
    /* Okabe and Ito (2008), in the order that keeps neighbours apart:
     * blue, vermilion, bluish green, orange, reddish purple, sky blue,
     * yellow.  tab10 is matplotlib's.  Greys darken, then lighten. */
    static const double okabe[][3] = {
        { 0.000, 0.447, 0.698 }, { 0.835, 0.369, 0.000 }, { 0.000, 0.620, 0.451 },
        { 0.902, 0.624, 0.000 }, { 0.800, 0.475, 0.655 }, { 0.337, 0.706, 0.914 },
        { 0.941, 0.894, 0.259 },
    };
    static const double tab10[][3] = {
        { 0.122, 0.467, 0.706 }, { 1.0, 0.498, 0.055 }, { 0.173, 0.627, 0.173 },
        { 0.839, 0.153, 0.157 }, { 0.580, 0.404, 0.741 },
    };
    static const double grey[][3] = {
        { 0.35, 0.35, 0.35 }, { 0.6, 0.6, 0.6 }, { 0.2, 0.2, 0.2 }, { 0.75, 0.75, 0.75 },
    };
    const double(*table)[3] = palette == JAM_PALETTE_TAB10 ? tab10
                              : palette == JAM_PALETTE_GREY ? grey : okabe;
    size_t count = palette == JAM_PALETTE_TAB10 ? 5 : palette == JAM_PALETTE_GREY ? 4 : 7;
    if (index == 0) {
        rgb[0] = rgb[1] = rgb[2] = 0;
        return;
    }
    memcpy(rgb, table[(index - 1) % count], 3 * sizeof(double));
}

void jam_figure_page(const struct jam_figure_style *style, double height,
                     struct figure_page *page)
{
    double w = style && style->width_pt > 0 ? style->width_pt : FIGURE_WIDTH_PT;
    double h = style && style->height_pt > 0 ? style->height_pt : height * w / FIGURE_WIDTH_PT;
    *page = (struct figure_page){ w, h, style && style->font_pt > 0 ? style->font_pt
                                                                   : FIGURE_FONT_PT,
                                  style && style->dpi > 0 ? style->dpi : FIGURE_DPI };
}

const char *jam_figure_style_title(const struct jam_figure_style *style, const char *own)
{
    if (style && style->no_title)
        return NULL;
    return style && style->title ? style->title : own;
}

cairo_surface_t *jam_figure_surface_create(enum jam_figure_format format,
                                           struct jam_write_target *to,
                                           const struct figure_page *page, const char *title)
{
    cairo_surface_t *surface;
    if (format == JAM_FIGURE_PDF) {
        surface = cairo_pdf_surface_create_for_stream(write_stream, to, page->width,
                                                      page->height);
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE,
                                       "2000-01-17T00:00:00");
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "jamscope");
        if (title)
            cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title);
    } else if (format == JAM_FIGURE_SVG) {
        surface = cairo_svg_surface_create_for_stream(write_stream, to, page->width,
                                                      page->height);
    } else {
        surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24,
                                             (int)ceil(page->width * page->dpi / 72),
                                             (int)ceil(page->height * page->dpi / 72));
    }
    return surface;
}

cairo_t *jam_figure_context(cairo_surface_t *surface, enum jam_figure_format format,
                            const struct figure_page *page)
{
    cairo_t *cr = cairo_create(surface);
    if (format == JAM_FIGURE_PNG)
        cairo_scale(cr, page->dpi / 72, page->dpi / 72);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    jam_fonts_settle();
    cairo_select_font_face(cr, FIGURE_FONT, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, page->font);
    cairo_set_source_rgb(cr, 0, 0, 0);
    return cr;
}

enum jam_status jam_figure_surface_finish(cairo_surface_t *surface, enum jam_figure_format format,
                                          struct jam_write_target *to,
                                          const struct figure_page *page, char *why,
                                          size_t why_len)
{
    cairo_status_t st;
    if (format == JAM_FIGURE_PNG) {
        cairo_surface_flush(surface);
#if JAM_RENDER_PNG
        st = cairo_surface_status(surface);
        if (st == CAIRO_STATUS_SUCCESS &&
            jam_figure_png_write(surface, to, page->dpi) != JAM_OK)
            st = CAIRO_STATUS_WRITE_ERROR;
#else
        (void)page; /* no libpng: cairo's writer, without pHYs */
        st = cairo_surface_write_to_png_stream(surface, write_stream, to);
#endif
    } else {
        cairo_surface_finish(surface);
        st = cairo_surface_status(surface);
    }
    cairo_surface_destroy(surface);
    if (st == CAIRO_STATUS_SUCCESS && !jam_target_flush(to))
        st = CAIRO_STATUS_WRITE_ERROR;
    if (st != CAIRO_STATUS_SUCCESS) {
        if (why)
            snprintf(why, why_len, "write failed: %s",
                     to->failed ? jam_target_why(to) : cairo_status_to_string(st));
        return JAM_EIO;
    }
    return JAM_OK;
}


void jam_figure_title(cairo_t *cr, const struct figure_page *page, double x, double y,
                      const char *s)
{
    const double margin = 4, room = page->width - 2 * margin;
    double size = page->font + 1;
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    if (e.width > room) {
        size *= room / e.width;
        cairo_set_font_size(cr, size);
        cairo_text_extents(cr, s, &e);
    }
    if (x - e.width / 2 < margin)
        x = margin + e.width / 2;
    if (x + e.width / 2 > page->width - margin)
        x = page->width - margin - e.width / 2;
    jam_figure_text(cr, x, y, s, 0.5, 0);
    cairo_set_font_size(cr, page->font);
}
