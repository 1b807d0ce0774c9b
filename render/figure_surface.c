/* Cairo surfaces for figures (figure_surface.h). */
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <errno.h>
#include <math.h>
#include <string.h>
#include <strings.h>

#include "figure_surface.h"

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len)
{
    FILE *fp = closure;
    return fwrite(data, 1, len, fp) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

cairo_surface_t *jam_figure_surface_create(enum jam_figure_format format, FILE *fp,
                                       double width_pt, double height_pt, const char *title)
{
    cairo_surface_t *surface;
    if (format == JAM_FIGURE_PDF) {
        surface = cairo_pdf_surface_create_for_stream(write_stream, fp, width_pt, height_pt);
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE,
                                       "2000-01-17T00:00:00");
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "jamscope");
        if (title)
            cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title);
    } else if (format == JAM_FIGURE_SVG) {
        surface = cairo_svg_surface_create_for_stream(write_stream, fp, width_pt, height_pt);
    } else {
        surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24,
                                             (int)ceil(width_pt * FIGURE_PNG_SCALE),
                                             (int)ceil(height_pt * FIGURE_PNG_SCALE));
    }
    return surface;
}

cairo_t *jam_figure_context(cairo_surface_t *surface, enum jam_figure_format format)
{
    cairo_t *cr = cairo_create(surface);
    if (format == JAM_FIGURE_PNG)
        cairo_scale(cr, FIGURE_PNG_SCALE, FIGURE_PNG_SCALE);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, FIGURE_FONT, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, FIGURE_FONT_PT);
    cairo_set_source_rgb(cr, 0, 0, 0);
    return cr;
}

enum jam_status jam_figure_surface_finish(cairo_surface_t *surface, enum jam_figure_format format,
                                      FILE *fp, char *why, size_t why_len)
{
    cairo_status_t st;
    errno = 0;
    if (format == JAM_FIGURE_PNG) {
        cairo_surface_flush(surface);
        st = cairo_surface_write_to_png_stream(surface, write_stream, fp);
    } else {
        cairo_surface_finish(surface);
        st = cairo_surface_status(surface);
    }
    cairo_surface_destroy(surface);
    if (st == CAIRO_STATUS_SUCCESS && (fflush(fp) != 0 || ferror(fp)))
        st = CAIRO_STATUS_WRITE_ERROR;
    if (st != CAIRO_STATUS_SUCCESS) {
        if (why)
            snprintf(why, why_len, "write failed: %s",
                     st == CAIRO_STATUS_WRITE_ERROR && errno ? strerror(errno)
                                                             : cairo_status_to_string(st));
        return JAM_EIO;
    }
    return JAM_OK;
}

enum jam_status jam_figure_format_of(const char *path, enum jam_figure_format *format)
{
    const char *dot = strrchr(path, '.');
    if (!dot)
        return JAM_EINVAL;
    if (strcasecmp(dot, ".png") == 0)
        *format = JAM_FIGURE_PNG;
    else if (strcasecmp(dot, ".pdf") == 0)
        *format = JAM_FIGURE_PDF;
    else if (strcasecmp(dot, ".svg") == 0)
        *format = JAM_FIGURE_SVG;
    else
        return JAM_EINVAL;
    return JAM_OK;
}


void jam_figure_title(cairo_t *cr, double x, double y, const char *s)
{
    const double margin = 4, room = FIGURE_WIDTH_PT - 2 * margin;
    double size = FIGURE_FONT_PT + 1;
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
    if (x + e.width / 2 > FIGURE_WIDTH_PT - margin)
        x = FIGURE_WIDTH_PT - margin - e.width / 2;
    jam_figure_text(cr, x, y, s, 0.5, 0);
    cairo_set_font_size(cr, FIGURE_FONT_PT);
}
