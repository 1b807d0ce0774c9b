/*
 * The render library's functions for the backends it was built without:
 * each is there, and says JAM_ENOTSUP, so a program linked against any
 * build of libjamscope-render finds every symbol and learns at run time
 * what is missing.  Which backends are absent comes from meson (c_args).
 */
#include "jamscope_render.h"

#if !JAM_RENDER_PNG
enum jam_status jam_png_sink_create(FILE *fp, const struct jam_diagram_options *options,
                                    jam_sink **sink)
{
    (void)fp;
    (void)options;
    *sink = NULL;
    return JAM_ENOTSUP;
}
#endif

#if !JAM_RENDER_CAIRO
enum jam_status jam_figure_format_of(const char *path, enum jam_figure_format *format)
{
    (void)path;
    (void)format;
    return JAM_ENOTSUP;
}

enum jam_status jam_plot_write(const struct jam_plot *plot, enum jam_figure_format format,
                               FILE *fp, char *why, size_t why_len)
{
    (void)plot;
    (void)format;
    (void)fp;
    if (why && why_len)
        why[0] = '\0';
    return JAM_ENOTSUP;
}

enum jam_status jam_figure_sink_create(FILE *fp, enum jam_figure_format format,
                                       const struct jam_diagram_options *options,
                                       const char *title, jam_sink **sink)
{
    (void)fp;
    (void)format;
    (void)options;
    (void)title;
    *sink = NULL;
    return JAM_ENOTSUP;
}
#endif

#if !JAM_RENDER_GL
enum jam_status jam_gl_sink_create(const struct jam_anim_options *options, jam_image_fn fn,
                                   void *ctx, jam_sink **sink)
{
    (void)options;
    (void)fn;
    (void)ctx;
    *sink = NULL;
    return JAM_ENOTSUP;
}
#endif

#if !JAM_RENDER_GIF
enum jam_status jam_gif_create(FILE *fp, unsigned width, unsigned height, unsigned fps,
                               jam_gif **gif)
{
    (void)fp;
    (void)width;
    (void)height;
    (void)fps;
    *gif = NULL;
    return JAM_ENOTSUP;
}

enum jam_status jam_gif_add(jam_gif *gif, const uint8_t *rgba)
{
    (void)gif;
    (void)rgba;
    return JAM_ENOTSUP;
}

enum jam_status jam_gif_finish(jam_gif *gif, char *why, size_t why_len)
{
    (void)gif;
    if (why && why_len)
        why[0] = '\0';
    return JAM_ENOTSUP;
}

const char *jam_gif_error(const jam_gif *gif)
{
    (void)gif;
    return "not built into this jamscope";
}
#endif
