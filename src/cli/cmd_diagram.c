/* jamscope diagram: the space-time diagram as a PNG, streamed frame by
 * frame from the simulation into the PNG sink. */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "figure_args.h"
#include "jam_config.h"
#include "jamscope_render.h"

static const char help[] =
    "usage: jamscope diagram --init SPEC [OPTIONS] -o FILE.png\n\n"
    "Draws the configurations t = 0..T as rows of an image, time running\n"
    "downwards, site 0 on the left.  Small diagrams get square cells of\n"
    "--scale pixels; a diagram with more cells than the image has pixels is\n"
    "area-averaged (each pixel the exact fraction of occupied cells it\n"
    "covers).  Without a size, cells of up to 16 pixels and images of up\n"
    "to 2048 pixels a side.\n\n"
    CLI_RUN_HELP
    "  --scale S            pixels per cell\n"
    "  --width W            image width to fit the diagram into\n"
    "  --height H           image height to fit the diagram into\n"
    "  --style STYLE        paper (default): black particles on white;\n"
    "                       flow: moving particles blue, blocked ones red;\n"
    "                       holes: the empty places black;\n"
    "                       density: grey level = local density\n"
    "  --grid               lines between cells (at 4 or more pixels a cell)\n"
    "  --density-window R   density style: sites averaged each side (default 4)\n"
    "  --contrast none|auto|LO:HI  an area-averaged diagram's grey levels: as\n"
    "                       they are (default), stretched over the shares\n"
    "                       between the 1st and 99th percentile (auto: the\n"
    "                       run is simulated twice), or over LO..HI\n"
    "  --zlib-level L       PNG compression 0..9 (default: chosen per image kind)\n"
    "  --axes               a figure for papers (cairo): FILE.pdf, .svg or .png with\n"
    "                       axes in sites and steps, a title, a legend and the\n"
    "                       tracers' world lines as vector paths\n"
    "  --worldlines         with --axes: every particle's world line too (a\n"
    "                       speedy particle's jump is one slanted segment)\n"
    "  --threads 1|2        2 (the default on two or more cores): simulate the\n"
    "                       next steps while the previous frames are drawn\n"
    "  with --axes:\n"
    CLI_FIGURE_HELP
    "  -h, --help           this text\n";

enum { OPT_SCALE = 4000, OPT_WIDTH, OPT_HEIGHT, OPT_STYLE, OPT_GRID,
       OPT_DENSITY_WINDOW, OPT_ZLIB, OPT_AXES, OPT_WORLDLINES, OPT_THREADS_D, OPT_CONTRAST };

#define SIDE_MAX UINT64_C(0x7fffffff)

#if JAM_HAS_PNG
static int draw(const struct cli_run *run, struct jam_diagram_options *opts);
#endif


/* diagram --axes: the figure sink, for PDF, SVG or PNG. */
/* The shares of the diagram's pixels, counted in 1000 bins. */
struct shares {
    uint64_t bins[1001];
    uint64_t total;
};

static enum jam_status count_shares(void *ctx, const double *row, size_t count)
{
    struct shares *s = ctx;
    for (size_t i = 0; i < count; i++) {
        double v = row[i] < 0 ? 0 : row[i] > 1 ? 1 : row[i];
        s->bins[(size_t)(v * 1000 + 0.5)]++;
        s->total++;
    }
    return JAM_OK;
}

/* --contrast auto: a first run into the density sink at the size the
 * diagram is averaged into, then LO..HI = its 1st..99th percentile share.
 * Diagrams that draw every cell have nothing to stretch. */
static int auto_contrast(const struct cli_run *run, struct jam_diagram_options *dopt, bool axes)
{
    uint64_t frames = run->steps + 1, w, pw, h;
    unsigned scale = 0;
    char why[256];
    size_t rows = run->road ? (size_t)run->rows : 1;
    if (axes) {
        /* The figure's own image: at most 2048 a side. */
        uint64_t across = run->sites * rows + (rows - 1) * JAM_PANEL_GAP;
        pw = (across < 2048 ? across : 2048) / rows;
        h = frames < 2048 ? frames : 2048;
        scale = across <= 2048 && frames <= 2048;
    } else if (jam_diagram_geometry(dopt, (size_t)run->sites, rows, frames, &w, &pw, &h, &scale,
                                    why, sizeof why) != JAM_OK) {
        return cli_fail(CLI_USAGE, run->output, "%s", why);
    }
    if (scale)
        return CLI_OK; /* every cell drawn: black or white, nothing to stretch */
    struct shares *sh = calloc(1, sizeof *sh);
    jam_sink *sink = NULL;
    if (!sh || jam_density_sink_create(pw, h, count_shares, sh, &sink) != JAM_OK) {
        free(sh);
        return cli_fail(CLI_FAILED, "diagram", "out of memory");
    }
    int rc = cli_stream(run, sink, NULL);
    jam_sink_destroy(sink);
    if (rc == CLI_OK && sh->total) {
        uint64_t lo_at = sh->total / 100, hi_at = sh->total - 1 - sh->total / 100, seen = 0;
        double lo = -1, hi = 0;
        for (size_t b = 0; b <= 1000; b++) {
            seen += sh->bins[b];
            if (lo < 0 && seen > lo_at)
                lo = (double)b / 1000;
            if (seen > hi_at) {
                hi = (double)b / 1000;
                break;
            }
        }
        if (hi > lo) {
            dopt->contrast_lo = lo;
            dopt->contrast_hi = hi;
        }
    }
    free(sh);
    return rc;
}

static int figure(const struct cli_run *run, struct jam_diagram_options *dopt,
                  enum jam_format file_format)
{
#if !JAM_HAS_CAIRO
    (void)dopt;
    (void)file_format;
    return cli_fail(CLI_FAILED, run->output, "--axes needs cairo, and this jamscope was "
                    "built without it");
#else
    enum jam_figure_format format = (enum jam_figure_format)cli_figure_format(file_format);
    if (run->road && dopt->worldlines)
        return cli_fail(CLI_USAGE, "--worldlines", "world lines follow the 1D models");
    jam_sim *sim;
    int rc = cli_sim_open(run, &sim);
    if (rc != CLI_OK)
        return rc;
    char title[160];
    struct jam_sim_config cfg;
    cli_run_config(run, &cfg);
    jam_sim_title(&cfg, sim, title, sizeof title);
    jam_sim_destroy(sim);
    struct cli_output out;
    if ((rc = cli_output_open(&out, run->output)) != CLI_OK)
        return rc;
    jam_sink *sink;
    if (jam_figure_sink_create(out.fp, format, dopt, title, &sink) != JAM_OK) {
        cli_output_close(&out, false);
        return cli_fail(CLI_FAILED, "diagram", "out of memory");
    }
    rc = cli_stream(run, sink, &out);
    jam_sink_destroy(sink);
    return rc;
#endif
}

/* --contrast none|auto|LO:HI. */
static int parse_contrast(const char *arg, struct jam_diagram_options *dopt, bool *automatic)
{
    *automatic = strcmp(arg, "auto") == 0;
    if (*automatic)
        return CLI_OK;
    if (strcmp(arg, "none") == 0) {
        dopt->contrast_lo = dopt->contrast_hi = 0;
        return CLI_OK;
    }
    char *mid, *end;
    double lo = strtod(arg, &mid), hi = *mid == ':' ? strtod(mid + 1, &end) : -1;
    if (*mid != ':' || *end || !(lo >= 0 && lo < hi && hi <= 1))
        return cli_fail(CLI_USAGE, "--contrast", "expected none, auto or LO:HI with "
                        "0 <= LO < HI <= 1, not '%s'", arg);
    dopt->contrast_lo = lo;
    dopt->contrast_hi = hi;
    return CLI_OK;
}

int cmd_diagram(int argc, char **argv)
{
    static const struct option longopts[] = {
        CLI_RUN_LONG_OPTIONS,
        { "scale", required_argument, NULL, OPT_SCALE },
        { "width", required_argument, NULL, OPT_WIDTH },
        { "height", required_argument, NULL, OPT_HEIGHT },
        { "style", required_argument, NULL, OPT_STYLE },
        { "grid", no_argument, NULL, OPT_GRID },
        { "density-window", required_argument, NULL, OPT_DENSITY_WINDOW },
        { "zlib-level", required_argument, NULL, OPT_ZLIB },
        { "axes", no_argument, NULL, OPT_AXES },
        { "worldlines", no_argument, NULL, OPT_WORLDLINES },
        { "threads", required_argument, NULL, OPT_THREADS_D },
        { "contrast", required_argument, NULL, OPT_CONTRAST },
        CLI_FIGURE_LONG_OPTIONS,
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct cli_run run;
    struct jam_diagram_options dopt;
    struct jam_figure_style style = { 0 };
    bool axes = false, styled = false, contrast_auto = false;
    cli_run_defaults(&run);
    jam_diagram_options_defaults(&dopt);
    uint64_t v;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h" CLI_RUN_SHORT_OPTIONS, longopts,
                              NULL)) != -1) {
        switch (opt) {
        case 'h':
            cli_help(help);
            return CLI_OK;
        case '?':
        case ':':
            return cli_bad_option("diagram", opt, argv);
        case OPT_SCALE:
            if ((rc = cli_parse_u64("--scale", optarg, 4096, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, "--scale", "at least 1 pixel per cell");
            dopt.scale = (unsigned)v;
            break;
        case OPT_WIDTH:
        case OPT_HEIGHT: {
            const char *what = opt == OPT_WIDTH ? "--width" : "--height";
            if ((rc = cli_parse_u64(what, optarg, SIDE_MAX, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, what, "at least 1 pixel");
            *(opt == OPT_WIDTH ? &dopt.width : &dopt.height) = v;
            break;
        }
        case OPT_STYLE:
            if (jam_style_from_name(optarg, &dopt.style) != JAM_OK)
                return cli_fail(CLI_USAGE, "--style",
                                "unknown style '%s' (expected paper, flow, holes "
                                "or density)", optarg);
            break;
        case OPT_GRID:
            dopt.grid = true;
            break;
        case OPT_DENSITY_WINDOW:
            if ((rc = cli_parse_u64("--density-window", optarg, 1u << 20, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, "--density-window", "at least 1 site");
            dopt.window = (unsigned)v;
            break;
        case OPT_AXES:
            axes = true;
            break;
        case OPT_WORLDLINES:
            dopt.worldlines = true;
            break;
        case OPT_ZLIB:
            if ((rc = cli_parse_u64("--zlib-level", optarg, 9, &v)))
                return rc;
            dopt.zlib_level = (int)v;
            break;
        case OPT_THREADS_D:
            if ((rc = cli_parse_stream_threads(optarg, &run.threads)))
                return rc;
            break;
        case OPT_CONTRAST:
            if ((rc = parse_contrast(optarg, &dopt, &contrast_auto)) != CLI_OK)
                return rc;
            break;
        default:
            if ((rc = cli_figure_option(opt, optarg, &style)) >= 0) {
                if (rc != CLI_OK)
                    return rc;
                styled = true;
                break;
            }
            rc = cli_run_option(&run, opt, optarg);
            if (rc != CLI_OK)
                return rc == 1 ? cli_bad_option("diagram", '?', argv) : rc;
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "diagram", "unexpected argument '%s'", argv[optind]);
    if (!run.output)
        return cli_fail(CLI_USAGE, "diagram", "give the image file with -o FILE.png (- for "
                        "stdout)");
    enum jam_format format;
    if ((rc = cli_format_pick("diagram", run.output, run.format,
                              JAM_FORMAT_BIT(PNG) | JAM_FORMAT_BIT(PDF) | JAM_FORMAT_BIT(SVG),
                              JAM_FORMAT_PNG, &format)) != CLI_OK)
        return rc;
    if (format != JAM_FORMAT_PNG && !axes)
        return cli_fail(CLI_USAGE, run.format ? "--format" : run.output,
                        "a %s diagram is a figure: add --axes (without it, diagram writes .png)",
                        jam_format_name(format));
    if (styled && !axes)
        return cli_fail(CLI_USAGE, "diagram", "--size, --title, --xlabel, --ylabel, --font-size, "
                        "--palette and --dpi set a figure: add --axes");
    dopt.figure = &style;
    if (dopt.scale && (dopt.width || dopt.height))
        return cli_fail(CLI_USAGE, "--scale", "give --scale or --width/--height, not both");
    if (dopt.worldlines && !axes)
        return cli_fail(CLI_USAGE, "--worldlines", "world lines are drawn in figures: add --axes");
    rc = cli_run_finish(&run, 3);
    if (run.line)
        dopt.first_site = run.first;
    dopt.first_step = run.start;
    if (rc == CLI_OK && contrast_auto)
        rc = auto_contrast(&run, &dopt, axes);
    if (axes) {
        if (rc == CLI_OK)
            rc = figure(&run, &dopt, format);
        cli_run_release(&run);
        return rc;
    }
#if !JAM_HAS_PNG
    cli_run_release(&run);
    return rc != CLI_OK ? rc
                        : cli_fail(CLI_FAILED, "diagram", "this jamscope was built without libpng");
#else
    if (rc == CLI_OK)
        rc = draw(&run, &dopt);
    cli_run_release(&run);
    return rc;
#endif
}

#if JAM_HAS_PNG
/* Streams the run's frames into the PNG sink. */
static int draw(const struct cli_run *run_, struct jam_diagram_options *opts)
{
    const struct cli_run run = *run_;
    struct jam_diagram_options dopt = *opts;
    int rc;
    char why[256];
    uint64_t frames = run.steps + 1, w, pw, h;
    unsigned scale;
    if (jam_diagram_geometry(&dopt, (size_t)run.sites, run.road ? (size_t)run.rows : 1,
                             frames, &w, &pw, &h, &scale, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, run.output, "%s", why);

    /* What made the figure, so it can be traced back and redrawn. */
    char n_text[24], t_text[24], model_text[96];
    snprintf(n_text, sizeof n_text, "%llu", (unsigned long long)run.sites);
    snprintf(t_text, sizeof t_text, "%llu", (unsigned long long)run.steps);
    cli_model_label(&run, false, model_text, sizeof model_text);
    char software[48];
    snprintf(software, sizeof software, "jamscope %s", jam_version());
    const struct jam_png_text text[] = {
        { "Software", software },
        { "Title", "space-time diagram" },
        { "Command", cli_command_line() },
        { "Model", model_text },
        { "Init", run.init_text },
        { "N", n_text },
        { "T", t_text },
        { "Style", jam_style_name(dopt.style) },
    };
    dopt.text = text;
    dopt.text_count = sizeof text / sizeof text[0];

    struct cli_output out = { 0 };
    if ((rc = cli_output_open(&out, run.output)) != CLI_OK)
        return rc;
    jam_sink *sink;
    if (jam_png_sink_create(out.fp, &dopt, &sink) != JAM_OK) {
        cli_output_close(&out, false);
        return cli_fail(CLI_FAILED, "diagram", "out of memory");
    }
    rc = cli_stream(run_, sink, &out);
    jam_sink_destroy(sink);
    return rc;
}
#endif

