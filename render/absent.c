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

enum jam_status jam_png_sink_create_to(const struct jam_writer *to,
                                       const struct jam_diagram_options *options,
                                       jam_sink **sink)
{
    (void)to;
    (void)options;
    *sink = NULL;
    return JAM_ENOTSUP;
}
#endif

#if !JAM_RENDER_CAIRO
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

enum jam_status jam_report_create(FILE *fp, const char *title, jam_report **report)
{
    (void)fp;
    (void)title;
    *report = NULL;
    return JAM_ENOTSUP;
}

enum jam_status jam_report_create_to(const struct jam_writer *to, const char *title,
                                     jam_report **report)
{
    (void)to;
    (void)title;
    *report = NULL;
    return JAM_ENOTSUP;
}

enum jam_status jam_plot_write_to(const struct jam_plot *plot, enum jam_figure_format format,
                                  const struct jam_writer *to, char *why, size_t why_len)
{
    (void)plot;
    (void)format;
    (void)to;
    if (why && why_len)
        why[0] = '\0';
    return JAM_ENOTSUP;
}

enum jam_status jam_figure_sink_create_to(const struct jam_writer *to,
                                          enum jam_figure_format format,
                                          const struct jam_diagram_options *options,
                                          const char *title, jam_sink **sink)
{
    (void)to;
    (void)format;
    (void)options;
    (void)title;
    *sink = NULL;
    return JAM_ENOTSUP;
}

/* Never called: there is no report to call them on. */
void jam_report_heading(jam_report *r, int level, const char *text)
{
    (void)r, (void)level, (void)text;
}
void jam_report_text(jam_report *r, const char *text, bool mono) { (void)r, (void)text, (void)mono; }
void jam_report_verdict(jam_report *r, const char *text, int kind)
{
    (void)r, (void)text, (void)kind;
}
void jam_report_table(jam_report *r, size_t rows, size_t cols, const double *widths,
                      const char *const *cells, const int *row_kind)
{
    (void)r, (void)rows, (void)cols, (void)widths, (void)cells, (void)row_kind;
}
void jam_report_grids(jam_report *r, const struct jam_report_grid *grids, size_t count,
                      const char *caption)
{
    (void)r, (void)grids, (void)count, (void)caption;
}
void jam_report_plot(jam_report *r, const struct jam_plot *plot, const char *caption)
{
    (void)r, (void)plot, (void)caption;
}
void jam_report_new_page(jam_report *r) { (void)r; }
unsigned jam_report_pages(const jam_report *r) { return (void)r, 0; }
enum jam_status jam_report_finish(jam_report *r, char *why, size_t why_len)
{
    (void)r;
    if (why && why_len)
        why[0] = '\0';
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

enum jam_status jam_gif_create_to(const struct jam_writer *to, unsigned width, unsigned height,
                                  unsigned fps, jam_gif **gif)
{
    (void)to;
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

unsigned jam_gif_delay(const jam_gif *gif) { return (void)gif, 0; }

enum jam_status jam_gif_hold(jam_gif *gif, unsigned centiseconds)
{
    (void)gif, (void)centiseconds;
    return JAM_ENOTSUP;
}
#endif

#if !JAM_RENDER_VIDEO
enum jam_status jam_video_create(FILE *fp, enum jam_video_kind kind, unsigned width,
                                 unsigned height, unsigned fps, jam_video **video, char *why,
                                 size_t why_len)
{
    (void)fp, (void)kind, (void)width, (void)height, (void)fps;
    *video = NULL;
    if (why && why_len)
        snprintf(why, why_len, "built without FFmpeg's libraries");
    return JAM_ENOTSUP;
}

/* Never called: there is no video to call them on. */
enum jam_status jam_video_add(jam_video *video, const uint8_t *rgba)
{
    (void)video, (void)rgba;
    return JAM_ENOTSUP;
}
uint64_t jam_video_frames(const jam_video *video) { return (void)video, 0; }
const char *jam_video_error(const jam_video *video) { return (void)video, "not built"; }
enum jam_status jam_video_finish(jam_video *video, char *why, size_t why_len)
{
    (void)video;
    if (why && why_len)
        why[0] = '\0';
    return JAM_ENOTSUP;
}
#endif
