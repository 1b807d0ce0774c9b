/*
 * jamscope sinks: consumers of frames (jamscope.h's struct jam_frame), one
 * at a time.  A sink is created for an output, receives begin / frame /
 * end, and is destroyed; its errors are sticky: after the first failure
 * every later call does nothing and returns the same status, and
 * jam_sink_error() says what went wrong in one line.
 *
 * Constructors return a status and the object through their last
 * parameter.  Every function is in every build: one whose backend
 * (libpng, cairo, OSMesa, giflib) this library was built without returns
 * JAM_ENOTSUP (render/absent.c).
 */
#ifndef JAMSCOPE_RENDER_H
#define JAMSCOPE_RENDER_H

#include <stdio.h>

#include "jamscope.h"
#include "jamscope_claims.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct jam_sink jam_sink;

/* What a sink learns before the first frame. */
struct jam_sink_info {
    size_t sites;      /* N */
    uint64_t frames;   /* frames that will come: T + 1 */
    size_t tracers;    /* tracers in every frame (at most 8) */
    size_t rows;       /* K: rows drawn side by side; 0 or 1 for a ring */
};

enum jam_status jam_sink_begin(jam_sink *sink, const struct jam_sink_info *info);
enum jam_status jam_sink_frame(jam_sink *sink, const struct jam_frame *frame);
/* Finishes the output; the status of the whole run. */
enum jam_status jam_sink_end(jam_sink *sink);
/* Whether the sink reads frames' moving masks: a caller may skip
 * computing them (and pass NULL) when it does not. */
bool jam_sink_uses_moving(const jam_sink *sink);
/* Whether the sink draws each particle's move (world lines, animated
 * cars): a caller then passes frames with `moves` (JAM_FRAME_MOVES). */
bool jam_sink_uses_moves(const jam_sink *sink);
/* Frames taken in parts by several threads at once, where the sink can
 * (the averaged diagram of one row: it only counts occupied sites): after
 * jam_sink_begin, jam_sink_parts_ahead says how many of the next frames
 * it can take so (0: the next one comes whole, through jam_sink_frame).
 * For each of those frames, every word of the row goes to
 * jam_sink_frame_part exactly once, in shares of words [first, end) from
 * any threads, concurrently as long as no two calls at once share a word
 * (threads may be at different frames of the run); when all are in, one
 * thread calls jam_sink_parts_join(sink, frames), and the frames count as
 * taken in order. */
uint64_t jam_sink_parts_ahead(const jam_sink *sink);
void jam_sink_frame_part(jam_sink *sink, const uint64_t *words, size_t first, size_t end);
enum jam_status jam_sink_parts_join(jam_sink *sink, uint64_t frames);
/* The first failure, in one line; "" while there is none. */
const char *jam_sink_error(const jam_sink *sink);
void jam_sink_destroy(jam_sink *sink);

/* ---- running a simulation into a sink ---------------------------------- */

/* Where a run stopped: the simulation (jam_sim_error says why), the sink
 * (jam_sink_error), or the progress callback. */
enum jam_run_part { JAM_RUN_NONE, JAM_RUN_SIM, JAM_RUN_SINK, JAM_RUN_CANCELED };
/* Frames t..t+steps of `sim` (t its current step) into `sink`, begin to
 * end; the simulation is at t + steps after it.  With opt->threads 0 or 2
 * on two cores, a big run draws on one thread while the other steps, or
 * counts a ring in two halves (the same bytes as one thread); 1: all on
 * the calling thread.  opt->progress (opt may be NULL) is called on the
 * calling thread about every 20 ms and after the last frame with the
 * frames done and T + 1; returning true stops the run (JAM_ECANCELED).
 * JAM_OK, or the failing side's status with *failed (may be NULL) saying
 * which side; the sink is not ended after a failure. */
enum jam_status jam_sim_run(jam_sim *sim, uint64_t steps, jam_sink *sink,
                            const struct jam_run_options *opt, enum jam_run_part *failed);

/* Why a call that reads or writes files failed (the sweep table, the
 * stats table), as the CLI prints it: "jamscope: WHAT: WHY".  Bad input
 * (a file, a grid, an option) is JAM_EINVAL; JAM_EIO and JAM_ENOMEM are
 * failures while working. */
struct jam_error {
    char what[256];
    char why[512];
};

/* ---- where the bytes go (writer.c) ------------------------------------- */

/* Every sink and figure writes through a writer: the caller's callback (to
 * memory, a socket, a Python file object) or a stdio stream.  `write`
 * takes all `len` bytes (len > 0) or returns false, with errno set where it
 * can be (the sink then says "write failed: " and its strerror); `flush`
 * (may be NULL) is called once when the output is complete, false on
 * failure.  After a failure nothing more is written.  The constructors
 * that take a FILE * write through jam_writer_of_file, byte for byte the
 * same. */
struct jam_writer {
    bool (*write)(void *ctx, const void *data, size_t len);
    bool (*flush)(void *ctx);
    void *ctx;
};
/* The writer of `fp`: fwrite, and at the end fflush and ferror. */
struct jam_writer jam_writer_of_file(FILE *fp);

/* ---- output files that never harm what is on disk -------------------- */

/* Every file jamscope writes, from the CLI or Python, goes through these
 * (render/output.c): a regular file (or a new one) is written to a file
 * with no name in its folder (O_TMPFILE; else a named one made with
 * O_EXCL, removed by every terminating signal) and renamed over it only
 * when complete; a symbolic link is written through (its target
 * replaced, the link kept); /dev/stdout, /dev/fd/N and /proc/self/fd/N
 * write to the open descriptor as a shell's redirection would; a device,
 * a FIFO or a socket is written directly; a folder is refused.  NULL or
 * "-" is stdout. */
typedef struct jam_output jam_output;
/* Why an output failed: the text ("cannot create a file here: No such
 * file or directory") and the system's errno (0 if none). */
struct jam_output_error {
    int errnum;
    char why[320];
};
/* JAM_OK; JAM_EINVAL for bad input (a folder, an empty name, a file a
 * confined command may not write); JAM_EIO; JAM_ENOMEM. */
enum jam_status jam_output_open(const char *path, jam_output **out,
                                struct jam_output_error *err);
/* The stream to write. */
FILE *jam_output_stream(jam_output *out);
/* Flushes and, if `ok`, puts the file in place (else removes what was
 * written); frees `out`.  JAM_OK, or JAM_EIO ("write failed: ..."). */
enum jam_status jam_output_close(jam_output *out, bool ok, struct jam_output_error *err);
/* Whether `path` names a regular file (or a new one) once its links are
 * followed: a file written by rename, beside which others can be kept. */
bool jam_output_is_file(const char *path);
/* `path` with `suffix` added to its file name, shortened (with a hash of
 * the whole name, the same every time) where that would pass the file
 * system's 255 bytes; malloc'ed (NULL: out of memory). */
char *jam_output_sibling_name(const char *path, const char *suffix);
/* From now on this process writes only `name` in the working folder (or,
 * for a frame pattern with '%', plain names there), never through a link:
 * jam_output_open refuses anything else (JAM_EINVAL).  For gallery lines. */
void jam_output_confine(const char *name);

/* ---- pattern files (pattern_file.c) ------------------------------------ */

/* What a pattern file becomes the init spec of: a road's rows (else one
 * row), on the line (an RLE row stands at its #CXRLE Pos) or a ring of
 * `sites` (0: the pattern's width; more: the rest stays empty). */
struct jam_pattern_target {
    bool road, line;
    uint64_t sites;
};
/* Why a pattern file was refused: the text, starting with the file's
 * name where there is one, and the system's errno (0 if none). */
struct jam_pattern_file_error {
    int errnum;
    char why[400];
};
/* `init` "@FILE" (one 0/1 row a line) or "rle:FILE" (Golly's RLE), FILE
 * "-" for standard input: the file read, checked byte by byte as it comes
 * (a device, a folder, a binary or an endless stream is refused at once),
 * and *resolved the literal it stands for (malloc'ed; the caller frees
 * it).  Any other init is not a file: JAM_OK with *resolved NULL.
 * JAM_EINVAL for a file that is not a pattern (or cannot be opened, with
 * errnum), JAM_EIO (a read failed), JAM_ENOMEM. */
enum jam_status jam_pattern_file_resolve(const char *init, const struct jam_pattern_target *to,
                                         char **resolved, struct jam_pattern_file_error *err);

/* ---- formats by name (format.c) ---------------------------------------- */

/* What a file's name says it holds.  The extension picks the format; the
 * one asked for (the CLI's --format, Python's format=) picks it for a name
 * that says none (`-`, /dev/stdout, out, run.dat), which otherwise gets
 * the command's default.  A name that claims a format the command cannot
 * write (.gif for a figure, .jpg for anything), or another format than the
 * one asked for, is refused: one format is never written under another's
 * name. */
enum jam_format { JAM_FORMAT_TXT, JAM_FORMAT_CSV, JAM_FORMAT_JSON, JAM_FORMAT_PNG,
                  JAM_FORMAT_PDF, JAM_FORMAT_SVG, JAM_FORMAT_GIF, JAM_FORMAT_RLE,
                  JAM_FORMAT_MP4, JAM_FORMAT_WEBM, JAM_FORMAT_HTML, JAM_FORMATS };
#define JAM_FORMAT_BIT(f) (1u << JAM_FORMAT_##f)
/* "png"; "?" for a value out of range. */
const char *jam_format_name(enum jam_format f);
/* Looks a format up by its name, any case: JAM_OK or JAM_EINVAL. */
enum jam_status jam_format_from_name(const char *name, enum jam_format *f);
/* The extension of `path`'s last component without its dot, or NULL
 * (none, or `path` NULL or "-"). */
const char *jam_format_extension(const char *path);
/* The formats of `allowed` (JAM_FORMAT_BIT's) for a message: ".png, .pdf
 * or .svg". */
void jam_format_list(unsigned allowed, char *buf, size_t size);
/* A command's formats: its name for messages, the option that asks for
 * one ("--format"), what it can write, and its default. */
struct jam_format_rule {
    const char *command;
    const char *option;
    unsigned allowed;
    enum jam_format fallback;
};
/* Why a name or a format was refused; about_given: the format asked for
 * is at fault (else the file's name). */
struct jam_format_error {
    bool about_given;
    char why[200];
};
/* The format `rule`'s command writes to `path` when `given` (may be NULL)
 * is asked for: JAM_OK, or JAM_EINVAL with *err saying why. */
enum jam_status jam_format_pick(const struct jam_format_rule *rule, const char *path,
                                const char *given, enum jam_format *out,
                                struct jam_format_error *err);

/* ---- how a figure is set ----------------------------------------------- */

/* Series colours.  Okabe and Ito's eight colours for colour-blind readers
 * (the default); matplotlib's tab10 (jamscope's colours before); greys. */
enum jam_palette { JAM_PALETTE_OKABE_ITO, JAM_PALETTE_TAB10, JAM_PALETTE_GREY };
const char *jam_palette_name(enum jam_palette palette);
enum jam_status jam_palette_from_name(const char *name, enum jam_palette *palette);

/* A figure's page, text and colours; zeroed (or NULL where one is asked
 * for): the defaults, one column of a paper (3.4 in wide, the figure's own
 * height), its own title and labels, 7.5 pt text, Okabe-Ito, PNG at 300
 * dpi.  Text is UTF-8, set by cairo in DejaVu Sans. */
struct jam_figure_style {
    double width_pt, height_pt;   /* 0: the defaults */
    const char *title;            /* NULL: the figure's own */
    bool no_title;
    const char *xlabel, *ylabel;  /* NULL: the figure's own */
    double font_pt;               /* 0: 7.5 */
    enum jam_palette palette;
    double dpi;                   /* PNG pixels an inch, written as pHYs; 0: 300 */
};

/* A figure's size: "WxH" in in, cm, mm or pt, each side with its unit or
 * the height's ("3.4x2.6in", "8.6cm", "246x180pt"), 0.5 to 100 in; "W"
 * alone (height 0) keeps the figure's proportions.  JAM_EINVAL. */
enum jam_status jam_parse_figure_size(const char *text, double *width_pt, double *height_pt);
#define JAM_FIGURE_SIZE_HELP                                                  \
    "expected WxH in in, cm, mm or pt, each 0.5 to 100 in (e.g. 3.4x2.6in, "   \
    "8.6cm, 246x180pt)"

/* ---- space-time diagrams --------------------------------------------- */

enum jam_style {
    JAM_STYLE_PAPER,   /* black particles on white */
    JAM_STYLE_FLOW,    /* moving and blocked particles in two colours */
    JAM_STYLE_HOLES,   /* the empty places drawn, particles white */
    JAM_STYLE_DENSITY  /* grey level = local density */
};

const char *jam_style_name(enum jam_style style);
enum jam_status jam_style_from_name(const char *name, enum jam_style *style);

/* A key/value pair written into the PNG as a tEXt chunk. */
struct jam_png_text {
    const char *key;
    const char *value;
};

struct jam_diagram_options {
    enum jam_style style;
    unsigned scale;     /* pixels per cell; 0: chosen from the size */
    uint64_t width;     /* the image's size to fit into; 0: not given */
    uint64_t height;
    bool grid;          /* lines between cells when the scale is >= 4 */
    unsigned window;    /* density style: sites each side averaged (>= 1) */
    int zlib_level;     /* -1: jamscope's default */
    const struct jam_png_text *text;
    size_t text_count;
    /* Figures only: */
    bool worldlines;    /* every particle's world line (one-row lattices) */
    int64_t first_site; /* the site of column 0 (a window of the line) */
    uint64_t first_step; /* the step of row 0 (diagram --start) */
    const struct jam_figure_style *figure; /* NULL: the defaults */
    /* Area-averaged pixels only: the occupied shares contrast_lo..hi drawn
     * over the whole range from empty to full (shares outside clamped);
     * lo = hi = 0: as they are. */
    double contrast_lo, contrast_hi;
};

void jam_diagram_options_defaults(struct jam_diagram_options *options);

/* The image a diagram of `sites` x `frames` cells (and `rows` rows side by
 * side, each a panel of panel_width pixels) gets under `options`: either
 * every cell drawn as scale x scale pixels (*scale > 0), or the cells
 * area-averaged into the panels (*scale = 0).  JAM_ERANGE
 * with a reason in why[] if the image would be too large for PNG or for
 * memory. */
enum jam_status jam_diagram_geometry(const struct jam_diagram_options *options,
                                     size_t sites, size_t rows, uint64_t frames,
                                     uint64_t *width, uint64_t *panel_width,
                                     uint64_t *height, unsigned *scale, char *why,
                                     size_t why_len);

/* Pixels between the panels of a multi-row road's diagram. */
#define JAM_PANEL_GAP 2

/* Tracers' world lines are drawn over the diagram as staircases through the
 * cells' centres: the jump along row t, then down to row t+1, one pixel
 * wide, in a colour of their own (wrapping round the ring's edges). */

/* A sink that writes a space-time diagram as PNG to `fp` (which the caller
 * opened and closes), streaming: one image row is held, not the image.
 * The options (and the text they point to) must outlive the sink.
 * Returns NULL when out of memory. */
enum jam_status jam_png_sink_create(FILE *fp, const struct jam_diagram_options *options,
                                    jam_sink **sink);
/* The same, writing through `to` (copied). */
enum jam_status jam_png_sink_create_to(const struct jam_writer *to,
                                       const struct jam_diagram_options *options,
                                       jam_sink **sink);

/* Receives one finished row of a density array: `count` doubles, the
 * panels (a road's rows) side by side. */
typedef enum jam_status (*jam_density_fn)(void *ctx, const double *row, size_t count);

/* A sink that area-averages the diagram into `height` rows of `width`
 * doubles a panel (the occupied share of each pixel's area of cells, exact
 * but for the final division), handing each row to `fn` when it is
 * complete: the diagram's PNG in area mode has the same numbers as grey
 * levels.  Any size works: smaller than the diagram averages, larger
 * repeats cells in proportion.  JAM_EINVAL for a zero size. */
enum jam_status jam_density_sink_create(uint64_t width, uint64_t height, jam_density_fn fn,
                                        void *ctx, jam_sink **sink);

/* ---- figures for papers (cairo) --------------------------------------- */

enum jam_figure_format { JAM_FIGURE_PNG, JAM_FIGURE_PDF, JAM_FIGURE_SVG };

/* The format a file name asks for by its extension (.png, .pdf, .svg). */
enum jam_status jam_figure_format_of(const char *path, enum jam_figure_format *format);

enum jam_series_kind {
    JAM_SERIES_LINE,    /* a polyline through the points */
    JAM_SERIES_POINTS,  /* a small disc at each point */
    JAM_SERIES_BAND,    /* the area between lo and hi, with y as a line */
    JAM_SERIES_ERRORBARS /* a disc at each point, a capped bar from lo to hi */
};

struct jam_plot_series {
    const char *label;        /* legend entry; NULL for none */
    enum jam_series_kind kind;
    size_t count;
    const double *x, *y;
    const double *lo, *hi;    /* JAM_SERIES_BAND and _ERRORBARS */
    unsigned colour;          /* 0: black (theory), 1.. the series colours */
    bool dashed;
};

struct jam_plot_panel {
    const char *ylabel;
    double ymin, ymax;        /* the y range; ymin == ymax: from the data */
    const struct jam_plot_series *series;
    size_t count;
    bool zero_line;           /* a thin line at y = 0 (residuals) */
    bool legend_low;          /* the legend bottom left, not top right */
};

/* A colour map over a grid of cells (the open road's phase diagram), with
 * its colour bar: viridis for a sequential scale, blue-white-red about 0
 * for a diverging one (greys in the grey palette).  Cells without a value
 * are light grey. */
enum jam_map_scale { JAM_MAP_SEQUENTIAL, JAM_MAP_DIVERGING };
struct jam_plot_map {
    const char *title;                 /* above the map: what its colour is */
    size_t columns, rows;
    const double *x, *y;               /* the cells' centres, increasing */
    const double *z;                   /* rows x columns from y[0], row-major; NaN: none */
    double zmin, zmax;                 /* the colour bar's range; equal: the data's */
    enum jam_map_scale scale;          /* diverging: symmetric about 0 */
    const struct jam_plot_series *lines; /* lines over the map (phase boundaries) */
    size_t line_count;
};

/* A figure of one or two panels sharing the x axis (the second, a third
 * of the height, for residuals), sized for a column of a paper: 3.4 x 2.6
 * inches (PDF and SVG in points; PNG at 300 dpi).  Text is set by cairo
 * in DejaVu Sans.  With maps, the figure is instead a grid of them,
 * map_columns wide, sharing xlabel and ylabel, two columns of a paper
 * wide (7 in), the first map's labelled lines in a legend under them. */
struct jam_plot {
    const char *title, *xlabel;
    double xmin, xmax;
    struct jam_plot_panel panels[2];
    size_t panel_count;
    const struct jam_figure_style *style; /* NULL: the defaults */
    const struct jam_plot_map *maps;
    size_t map_count, map_columns;     /* map_columns 0: two */
    const char *ylabel;                /* the maps' y axis */
};

/* ---- the paper's plots as data ---------------------------------------- */

/* `jamscope plot`'s figures, computed (render/figure_data.c): the slow
 * model's fundamental diagram, tracer speeds, the variational principle's
 * v(t) at one density, the transients against m; the random model's
 * (NaSch, `random`) fundamental diagram for up to JAM_FIGURE_PS values of
 * p, its tracers, and slow-to-start's hysteresis. */
enum jam_figure_kind {
    JAM_FIGURE_FUNDAMENTAL, JAM_FIGURE_TRACER, JAM_FIGURE_VARIATIONAL, JAM_FIGURE_TRANSIENT,
    JAM_FIGURE_HYSTERESIS,
    JAM_FIGURE_PROFILE, /* the open road's density profiles, in its three phases' cases */
    JAM_FIGURE_PHASE    /* the open road's phase diagram over its entry and exit rates */
};
const char *jam_figure_kind_name(enum jam_figure_kind kind);
enum jam_status jam_figure_kind_from_name(const char *name, enum jam_figure_kind *kind);
#define JAM_FIGURE_PS 6
struct jam_figure_config {
    enum jam_figure_kind kind;
    bool random;                    /* NaSch (hysteresis: always) */
    size_t n;                       /* ring sites; 0: the plot's (1000; 400, 60) */
    uint64_t seeds;                 /* 5 (variational: 7 more below 12; transient: 4x) */
    double rho;                     /* variational: 0.4 */
    struct jam_nasch_params nasch;  /* V, p0; p from ps */
    double ps[JAM_FIGURE_PS];
    size_t p_count;                 /* 0: 0.25 (hysteresis: 1/64, with p0 0.75) */
    uint64_t steps;                 /* random: 0 is 4 N, averaged over the second half
                                     * (profile: 0 is 200 N, phase: 100 N, the slow
                                     * model too) */
    /* phase: the grid of entry and exit rates, copied (none: 0.05 to 1 in
     * steps of 0.05 each), N 0: 400 */
    const double *alphas, *betas;
    size_t alpha_count, beta_count;
};
void jam_figure_config_defaults(struct jam_figure_config *cfg);
typedef struct jam_figure jam_figure;
/* Runs what the figure needs (opt: threads, progress; may be NULL):
 * JAM_OK; JAM_EINVAL with why[] for a figure that cannot be;
 * JAM_ENOMEM; JAM_ECANCELED. */
enum jam_status jam_figure_create(const struct jam_figure_config *cfg,
                                  const struct jam_run_options *opt, jam_figure **fig,
                                  char *why, size_t why_len);
/* The fundamental or tracer figure of measured points (a sweep's CSV):
 * per density the velocity and the flow, or the forward and backward
 * tracers' |speed|; `random`: without the paper's curves. */
enum jam_status jam_figure_from_points(enum jam_figure_kind kind, bool random, size_t count,
                                       const double *rho, const double *a, const double *b,
                                       jam_figure **fig, char *why, size_t why_len);
/* A sweep's CSV read back into a figure (plot --from): the density
 * sweep's (a row a point, or a density for the random model; merged
 * shards too) as JAM_FIGURE_FUNDAMENTAL or JAM_FIGURE_TRACER, per density
 * the mean velocity and flow or the mean |speed| of the two tracers; the
 * open sweep's (sweep --lattice open) as JAM_FIGURE_PHASE.  Every line is
 * checked: its length, its fields finite and in range, the grid they
 * fill.  JAM_EINVAL with why[] for what is not such a CSV (or another
 * kind), JAM_ENOMEM. */
enum jam_status jam_figure_from_csv(FILE *fp, enum jam_figure_kind kind, jam_figure **fig,
                                    char *why, size_t why_len);
/* The phase diagram of an open road of n sites whose dynamics are `model`
 * (NULL: not known) from measured points (a sweep's CSV): point i at
 * alpha[i], beta[i] with its current, current_se and bulk density.  The
 * points must fill the grid of their alphas and betas, each once (at most
 * 1000 values each).  Exact panels where the model has them (V = 1). */
enum jam_status jam_figure_from_phase(const struct jam_nasch_params *model, size_t n,
                                      size_t count, const double *alpha, const double *beta,
                                      const double *current, const double *current_se,
                                      const double *bulk_density, jam_figure **fig, char *why,
                                      size_t why_len);
/* The figure's plot, its series and arrays owned by the figure (set
 * plot->style before jam_plot_write). */
struct jam_plot *jam_figure_plot(jam_figure *fig);
void jam_figure_destroy(jam_figure *fig);

/* Draws the plot to fp (opened and closed by the caller) in the format;
 * cairo's stream status is checked after the surface is finished.
 * JAM_EIO with why[] on failure. */
enum jam_status jam_plot_write(const struct jam_plot *plot, enum jam_figure_format format,
                               FILE *fp, char *why, size_t why_len);
/* The same, writing through `to`. */
enum jam_status jam_plot_write_to(const struct jam_plot *plot, enum jam_figure_format format,
                                  const struct jam_writer *to, char *why, size_t why_len);

/* A sink that draws the space-time diagram as a figure with axes (sites,
 * steps), a title, a legend and the tracers' world lines as vector paths,
 * in PDF, SVG or PNG.  It keeps the picture (at most 2048 x 2048 pixels,
 * area-averaged above) until the end, where it is drawn.  The options and
 * title must outlive the sink. */
enum jam_status jam_figure_sink_create(FILE *fp, enum jam_figure_format format,
                                       const struct jam_diagram_options *options,
                                       const char *title, jam_sink **sink);
/* The same, writing through `to` (copied). */
enum jam_status jam_figure_sink_create_to(const struct jam_writer *to,
                                          enum jam_figure_format format,
                                          const struct jam_diagram_options *options,
                                          const char *title, jam_sink **sink);

/* ---- a run's observables, step by step: `jamscope stats` ------------ */

/* One record a step t = 0..steps of `sim` (its observables, tracers,
 * tagged particles, a road's rows, an open road's flow), then the summary
 * (stats_table.c, stats_road.c, stats_open.c): the transient and period
 * of x0's orbit (x0 the same configuration, not stepped; NULL on the line
 * and for the random models), the velocities and the paper's prediction,
 * the time averages and the tracers' speeds, as CSV ('# key=value' lines
 * after the records) or JSON.  cfg is what both were made from. */
struct jam_stats_options {
    bool json;
    uint64_t steps;
    bool averages;        /* time averages over t = warmup..steps (always
                           * for the random models) */
    uint64_t warmup;
    bool search;          /* the exact transient and period (default) */
    uint64_t cycle_limit; /* 0: 16 N + 1024 (a road: 64 N K + 4096) */
    double *profile;      /* the open road: N sites' densities past the
                           * warmup, filled in; or NULL */
    void (*searching)(void *ctx, bool started); /* around the exact search */
    void *ctx;
};
void jam_stats_options_defaults(struct jam_stats_options *o);
/* The column of tracer k (from 0) for `what` (x, s, v): tracer_x, then
 * tracer2_x, ... (the table's, and Python's observe() keys). */
void jam_stats_tracer_key(char *buf, size_t len, size_t k, const char *what);
/* JAM_OK; a failure of sim (its status, with err->what empty:
 * jam_sim_error says why); JAM_EIO if fp failed (ferror; err not set:
 * the stream's close says why); JAM_ENOMEM. */
enum jam_status jam_stats_write(const struct jam_sim_config *cfg, jam_sim *sim, jam_sim *x0,
                                const struct jam_stats_options *o, FILE *fp,
                                struct jam_error *err);

/* ---- a sweep's table: its CSV, its shards, its partial file ----------- */

/* What `jamscope sweep` writes of a jam_sweep grid, and reads back
 * (sweep_table.c, sweep_rows.c, sweep_shards.c).  Its rows are the
 * points' (variants, densities, seeds; a random sweep's shards and
 * partial files too), a random sweep's CSV has one a density (the means
 * over its seeds), and an open sweep's one a cell (alpha, beta: the means
 * over its seeds).  A table of shard I/N holds the points (an open
 * sweep's cells) i with i mod N = I - 1; its CSV starts with the line
 * "# jamscope sweep shard I/N: IDENTITY" that a merge checks it by.
 *
 * Shards and partial files come from other jobs and other people: every
 * number in them is checked before it is used or anything is allocated
 * for it, and a row is taken only if it is the row this sweep writes for
 * the result it claims, byte for byte. */
typedef struct jam_sweep_table jam_sweep_table;
/* A table for cfg's grid (copied; shards 0: the whole grid).  An open
 * sweep's line names its rates as first+STEP*COUNT: alpha_step and
 * beta_step are the steps its rates were made with (their first two's
 * difference when 0). */
enum jam_status jam_sweep_table_create(const struct jam_sweep_config *cfg, uint64_t shard,
                                       uint64_t shards, jam_sweep_table **out,
                                       struct jam_error *err);
void jam_sweep_table_set_rate_steps(jam_sweep_table *t, double alpha_step, double beta_step);
void jam_sweep_table_destroy(jam_sweep_table *t);
/* The grid (a merge's, read from its shards' line), and its points. */
const struct jam_sweep_config *jam_sweep_table_config(const jam_sweep_table *t);
size_t jam_sweep_table_points(const jam_sweep_table *t);
/* Whether point i is this table's shard's, and whether it is held
 * (computed, resumed or read back). */
bool jam_sweep_table_mine(const jam_sweep_table *t, size_t i);
bool jam_sweep_table_has(const jam_sweep_table *t, size_t i);
/* The sweep's line: its options, every number to the last bit. */
const char *jam_sweep_table_identity(const jam_sweep_table *t);
/* Point i's result, computed elsewhere (a worker, another MPI rank), or
 * taken from the sweep engine once it is done there; it also goes to the
 * partial file if one is open.  One call at a time. */
void jam_sweep_table_put(jam_sweep_table *t, size_t i, const struct jam_sweep_result *exact,
                         const struct jam_sweep_random *random,
                         const struct jam_sweep_open *open);
void jam_sweep_table_take(jam_sweep_table *t, const jam_sweep *sw, size_t i);
/* Point i's result once held (NULL before, or of the other kind); a
 * density's means over its seeds (random); an open cell's. */
const struct jam_sweep_result *jam_sweep_table_result(const jam_sweep_table *t, size_t i);
const struct jam_sweep_random *jam_sweep_table_random(const jam_sweep_table *t, size_t i);
void jam_sweep_table_mean(const jam_sweep_table *t, size_t density, struct jam_sweep_mean *out);
const struct jam_sweep_open *jam_sweep_table_cell(const jam_sweep_table *t, size_t cell);
/* OUT.partial beside `output` (a regular file's name): opened, never
 * through a link, and locked (one process at a time runs a sweep into an
 * output); the rows an interrupted run of this sweep left there are held
 * again (*resumed of them; a row torn by the interruption is redone), and
 * from now on every point put is written there at once.  JAM_EINVAL for
 * a partial file of another sweep, a link or a file in use. */
enum jam_status jam_sweep_table_resume(jam_sweep_table *t, const char *output,
                                       size_t *resumed, struct jam_error *err);
const char *jam_sweep_table_partial_path(const jam_sweep_table *t);
/* JAM_EIO if a row could not be written to the partial file (the sweep
 * is not complete then: its rows are not all safe there). */
enum jam_status jam_sweep_table_partial_error(const jam_sweep_table *t,
                                              struct jam_error *err);
/* Closes the partial file, removed (while still locked) once the output
 * is `complete`. */
void jam_sweep_table_close_partial(jam_sweep_table *t, bool complete);
/* The CSV of what the table holds: a shard's (its line, the point rows)
 * or the whole sweep's. */
enum jam_status jam_sweep_table_write_csv(const jam_sweep_table *t, FILE *fp);
/* Whether `path` is a shard (its first line), and of an open sweep. */
bool jam_sweep_shard_is_open(const char *path);
/* The shards' CSVs read back: one sweep's (its line the same in each),
 * each shard once, each complete, every row checked against its point.
 * The table holds every point (cell) and writes the unsharded CSV. */
enum jam_status jam_sweep_table_merge(const char *const *paths, size_t count,
                                      jam_sweep_table **out, struct jam_error *err);
/* "I/N" with 1 <= I <= N <= 2^32 - 1. */
enum jam_status jam_sweep_parse_shard(const char *text, uint64_t *index, uint64_t *count,
                                      char *why, size_t why_len);

/* ---- a report: a multi-page A4 PDF (cairo) ----------------------------- */

/* Text flows down the page and onto new pages as it fills them; a figure
 * or a grid that does not fit on what is left of a page starts the next
 * one.  Text is UTF-8, set in DejaVu Sans (DejaVu Sans Mono for `code`). */
typedef struct jam_report jam_report;

/* A report writing to fp (opened and closed by the caller); JAM_ENOMEM. */
enum jam_status jam_report_create(FILE *fp, const char *title, jam_report **report);
/* The same, writing through `to` (copied). */
enum jam_status jam_report_create_to(const struct jam_writer *to, const char *title,
                                     jam_report **report);
/* A report that is one self-contained HTML page (inline SVG figures, a
 * table of contents, light and dark themes) instead of the PDF. */
enum jam_status jam_report_create_html_to(const struct jam_writer *to, const char *title,
                                          jam_report **report);
/* Names the next heading (letters, digits, '-', '_', '.'): its anchor in
 * the HTML page (page.html#id); the PDF has none. */
void jam_report_anchor(jam_report *report, const char *id);
/* A heading of level 1 (a part, on a new page) or 2 (a claim). */
void jam_report_heading(jam_report *report, int level, const char *text);
/* A paragraph, wrapped to the page; mono sets it in the fixed font. */
void jam_report_text(jam_report *report, const char *text, bool mono);
/* A verdict line: text in the colour of its kind (0 holds/confirmed,
 * green; 1 contradicted, red; 2 neither, grey), bold. */
void jam_report_verdict(jam_report *report, const char *text, int kind);
/* A table of rows x cols cells (row 0 the header), columns `widths`
 * fractions of the text width; cells wrap within their column. */
void jam_report_table(jam_report *report, size_t rows, size_t cols, const double *widths,
                      const char *const *cells, const int *row_kind);

/* Small space-time figures: each grid a label above, `rows` rows of
 * equal length ('0' empty, '1' particle, '2' a marked particle, '3' a
 * marked empty site), an optional label left of each row; grids side by
 * side, wrapped, then the caption. */
struct jam_report_grid {
    const char *label;
    size_t rows;
    const char *const *cells;
    const char *const *row_labels; /* NULL: none */
};
void jam_report_grids(jam_report *report, const struct jam_report_grid *grids, size_t count,
                      const char *caption);
/* A plot (jam_plot_write's figure, one column wide) and its caption. */
void jam_report_plot(jam_report *report, const struct jam_plot *plot, const char *caption);
void jam_report_new_page(jam_report *report);
/* The pages so far (the one being filled included). */
unsigned jam_report_pages(const jam_report *report);
/* Finishes the PDF and frees the report: JAM_EIO with why[] on failure. */
enum jam_status jam_report_finish(jam_report *report, char *why, size_t why_len);

/* The paper, verified (render/report_content.c): the claims as
 * jam_claims_run left them (`count` of them, run with `opt`), set as
 * `jamscope report` sets them: a summary table, then section by section
 * the paper's figures recomputed, each claim's statement, reading,
 * verdict, counterexamples and figure.  JAM_OK, or the failure with
 * why[]. */
enum jam_status jam_report_paper(FILE *fp, const struct jam_claims_options *opt,
                                 const struct jam_claim *claims, unsigned count, char *why,
                                 size_t why_len);
/* The same through `to`, as JAM_FORMAT_PDF or JAM_FORMAT_HTML (the page,
 * every claim an anchor named by jam_claim_anchor). */
enum jam_status jam_report_paper_to(const struct jam_writer *to, enum jam_format format,
                                    const struct jam_claims_options *opt,
                                    const struct jam_claim *claims, unsigned count, char *why,
                                    size_t why_len);
/* Claim i's anchor in the HTML report: its source's label (var-pr-unb,
 * 1D-th), then -2, -3, ... for the later claims of the same source.
 * Writes at most len bytes (NUL included) into id. */
void jam_claim_anchor(const struct jam_claim *claims, unsigned i, char *id, size_t len);

/* The gallery's web page (jamscope gallery's DIR/index.html) from its spec,
 * the Markdown of gallery/README.md: headings, paragraphs, the commands'
 * fenced blocks, pipe tables, images and links as HTML, images/NAME read
 * as NAME (the files the gallery renders beside the page); an image
 * NAME.gif with NAME.webm or NAME.mp4 beside it (has(ctx, name), may be
 * NULL) plays as a <video> with the GIF as its fallback.  The spec's text
 * is escaped, and a link survives only when it is http(s) or names a file
 * of the folder.  JAM_OK, JAM_ENOMEM, or JAM_EIO with why[]. */
enum jam_status jam_gallery_page(const char *markdown, size_t len,
                                 bool (*has)(void *ctx, const char *name), void *ctx,
                                 const struct jam_writer *to, char *why, size_t why_len);

/* ---- road animations (OpenGL in an OSMesa context) -------------------- */

struct jam_anim_options {
    unsigned width, height;  /* pixels of a frame */
    unsigned substeps;       /* images per model step (>= 1), eased between */
    const char *title;       /* the caption's first words: the model */
    bool ring_view;          /* an annulus per row instead of the strip */
    enum jam_gl_backend { JAM_GL_OSMESA, JAM_GL_EGL } backend;
    /* The strip's views of a long ring: `lines` strips one under the other,
     * each the next stretch of sites (0 or 1: one); `span` sites shown (0:
     * all of them), from the first or round what `follow` follows (tracer
     * 0, or the longest jam of row 0). */
    unsigned lines;
    uint64_t span;
    enum jam_follow { JAM_FOLLOW_NONE, JAM_FOLLOW_TRACER, JAM_FOLLOW_JAM } follow;
    /* Stretches drawn under the strip (copied; at most JAM_SIM_MARKS):
     * bottlenecks as a purple bar along them, on-ramps as an amber one.
     * jam_sim_animate fills them from the simulation (jam_sim_marks) when
     * none are given. */
    const struct jam_sim_mark *marks;
    size_t mark_count;
    /* The images as OpenGL reads them, last row first (for a consumer
     * that copies them anyway and can turn them on the way). */
    bool bottom_up;
};

/* Receives each rendered image, top row first, 4 bytes (RGBA) a pixel. */
typedef enum jam_status (*jam_image_fn)(void *ctx, const uint8_t *rgba, unsigned width,
                                        unsigned height);

/* A sink that draws each frame with GLSL shaders in an off-screen OpenGL
 * 3.3 core context (OSMesa): the road as a strip of K rows, cars as
 * instanced quads shaded as rounded rectangles with an anti-aliased edge
 * (moving blue, blocked red, changing rows amber), tracers as orange
 * markers, and a caption (t, rho, v) set by cairo into a texture.  Between
 * model steps `substeps` images interpolate the moves.  The context is
 * made at begin; a shader that fails to compile fails it with its log. */
enum jam_status jam_gl_sink_create(const struct jam_anim_options *options, jam_image_fn fn,
                                   void *ctx, jam_sink **sink);

/* ---- animations into files ------------------------------------------- */

/* What jam_sim_animate writes: a GIF, an MP4 or a WebM to `fp` (the
 * caller opens and closes it; `name` names it in messages), or one PNG a
 * image to files named by `name`, a pattern with one %d (%05d), each
 * through jam_output_open's rules.  `hold` (seconds, 0 to 600) shows the
 * last image longer (not for PNG frames). */
enum jam_anim_format { JAM_ANIM_GIF, JAM_ANIM_MP4, JAM_ANIM_WEBM, JAM_ANIM_PNG };
struct jam_anim_output {
    enum jam_anim_format format;
    FILE *fp;
    const char *name;
    unsigned fps; /* 1 to 100 */
    double hold;
    int png_level; /* PNG frames: zlib's level 1..9; 0: the default, 3 */
};
/* Why an animation failed: the side (JAM_RUN_SIM: jam_sim_error says
 * why), whether it was bad input, what (a file's name, an option, or ""
 * for the animation itself) and why. */
struct jam_anim_error {
    enum jam_run_part part;
    bool usage;
    char where[4096];
    char why[512];
};
/* Whether `name` is a PNG frame pattern: one %d, with an optional width. */
bool jam_anim_pattern_ok(const char *name);
/* The delay a GIF's frame gets at `fps`, centiseconds: GIF's unit, so a
 * rate that is not 100 / n frames a second cannot be met exactly. */
unsigned jam_gif_delay_at(unsigned fps);
/* Frames t..t+steps of `sim` drawn by jam_gl_sink_create(options) into
 * `out`; with two threads (opt, as jam_sim_run's) the images are encoded
 * while the next are drawn.  opt->progress counts images (steps *
 * substeps + 1 in all).  JAM_OK, or the failure with *err filled. */
enum jam_status jam_sim_animate(jam_sim *sim, uint64_t steps,
                                const struct jam_anim_options *options,
                                const struct jam_anim_output *out,
                                const struct jam_run_options *opt, struct jam_anim_error *err);

/* GIF89a through giflib to fp: a looping animation with a global 256-colour
 * palette chosen for the first frame's colours (median cut), delays in
 * centiseconds (at least 2), each frame only the rectangle that changed. */
typedef struct jam_gif jam_gif;
enum jam_status jam_gif_create(FILE *fp, unsigned width, unsigned height, unsigned fps,
                               jam_gif **gif);
/* The same, writing through `to` (copied). */
enum jam_status jam_gif_create_to(const struct jam_writer *to, unsigned width, unsigned height,
                                  unsigned fps, jam_gif **out);
enum jam_status jam_gif_add(jam_gif *gif, const uint8_t *rgba);
/* Writes the trailer; errors giflib reports only at close come back here.
 * Frees the writer either way; why[] says what failed. */
enum jam_status jam_gif_finish(jam_gif *gif, char *why, size_t why_len);
/* Why jam_gif_add failed: the failed write's strerror, or the encoder's. */
const char *jam_gif_error(const jam_gif *gif);
/* The delay each frame gets: jam_gif_delay_at(fps). */
unsigned jam_gif_delay(const jam_gif *gif);
/* Shows the last frame `centiseconds` longer (a pause before the loop
 * starts again), as one more, unchanged frame. */
enum jam_status jam_gif_hold(jam_gif *gif, unsigned centiseconds);

/* ---- videos (FFmpeg's libavcodec and libavformat) ---------------------- */

/* H.264 in MP4 (libx264) or VP9 in WebM (libvpx), YUV 4:2:0 (an odd last
 * column or row is left out), each frame 1/fps seconds exactly, written to
 * fp (opened and closed by the caller; a pipe gets a fragmented MP4). */
enum jam_video_kind { JAM_VIDEO_MP4, JAM_VIDEO_WEBM };
typedef struct jam_video jam_video;
enum jam_status jam_video_create(FILE *fp, enum jam_video_kind kind, unsigned width,
                                 unsigned height, unsigned fps, jam_video **video, char *why,
                                 size_t why_len);
/* One frame, width x height RGBA bytes, top row first. */
enum jam_status jam_video_add(jam_video *video, const uint8_t *rgba);
uint64_t jam_video_frames(const jam_video *video);
const char *jam_video_error(const jam_video *video);
/* Flushes the encoder, writes the container's index and frees the writer
 * either way; why[] says what failed. */
enum jam_status jam_video_finish(jam_video *video, char *why, size_t why_len);

#ifdef __cplusplus
}
#endif

#endif
