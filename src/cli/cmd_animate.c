/* jamscope animate: the road (or ring) as an animation drawn with OpenGL
 * shaders in an off-screen context, to an animated GIF or a sequence of
 * PNG files. */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"

static const char help[] =
    "usage: jamscope animate --init SPEC [OPTIONS] -o OUT.gif|OUT.mp4|OUT.webm|frames/%05d.png\n\n"
    "Draws every step with OpenGL 3.3 shaders in an OSMesa context (no display\n"
    "needed): the road as a strip of its rows, cars as shaded rounded\n"
    "rectangles (moving blue, blocked red, changing rows amber), tracers as\n"
    "orange markers, and a caption with t, rho and v.  --substeps images per\n"
    "step glide the cars between sites.  OUT.gif loops; OUT.mp4 is H.264\n"
    "(libx264), OUT.webm VP9 (libvpx), at any whole frame rate exactly; a\n"
    "name with %d (or %05d) gets one PNG per image.\n\n"
    CLI_RUN_HELP
    "  --size WxH           frame size in pixels (default 960x540)\n"
    "  --fps F              frames per second (default 25; a GIF's delays are\n"
    "                       whole 1/100 s, so it says which rate it can keep)\n"
    "  --hold S             show the last frame S seconds longer (GIF, MP4,\n"
    "                       WebM): a pause before the loop starts again\n"
    "  --png-level L        PNG frames: zlib's level, 1 (fastest) to 9\n"
    "                       (smallest; default 3, ~1.8x the size of 9)\n"
    "  --substeps S         images per model step (default 4)\n"
    "  --view strip|ring    the road as a straight band (default) or bent into\n"
    "                       an annulus, one ring per row (row 0 outermost)\n"
    "  --lines L            strip: a long ring as L strips one under the other,\n"
    "                       each the next N/L sites\n"
    "  --span S             strip: show S sites (with --follow, round what it\n"
    "                       follows; else sites 0..S-1)\n"
    "  --follow jam|tracer  strip: the shown sites follow the longest jam of\n"
    "                       row 0, or the first tracer\n"
    "  --gl osmesa|egl      the OpenGL backend: OSMesa (default) or EGL's\n"
    "                       surfaceless platform (Mesa 25.1 dropped OSMesa)\n"
    "  --threads 1|2        2 (the default on two or more cores): simulate the\n"
    "                       next steps while the previous frames are drawn\n"
    "  -h, --help           this text\n";

/* The largest frame side: within what llvmpipe renders (8192) and far
 * below GIF's 65535. */
#define FRAME_SIDE_MAX 8192u

enum { OPT_SIZE = 7000, OPT_FPS, OPT_SUBSTEPS, OPT_VIEW, OPT_GL, OPT_THREADS_A, OPT_HOLD,
       OPT_LINES, OPT_SPAN, OPT_FOLLOW, OPT_PNG_LEVEL };

#if JAM_HAS_OSMESA && JAM_HAS_GIF
/* Images done, images a second and time left, on a terminal only. */
struct ticker {
    double start;
};

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static bool tick(void *ctx, uint64_t done, uint64_t total)
{
    struct ticker *tk = ctx;
    double t = seconds() - tk->start, fps = t > 0 ? (double)done / t : 0;
    fprintf(stderr, "\rjamscope: animate: %llu/%llu frames, %.0f fps, %.0f s left   ",
            (unsigned long long)done, (unsigned long long)total, fps,
            fps > 0 ? (double)(total - done) / fps : 0);
    if (done == total)
        fputc('\n', stderr);
    return false;
}

static enum jam_anim_format anim_format(enum jam_format format)
{
    switch (format) {
    case JAM_FORMAT_GIF:
        return JAM_ANIM_GIF;
    case JAM_FORMAT_MP4:
        return JAM_ANIM_MP4;
    case JAM_FORMAT_WEBM:
        return JAM_ANIM_WEBM;
    default:
        return JAM_ANIM_PNG;
    }
}

/* The animation of a finished run's options into its output. */
static int animate(struct cli_run *run, const struct jam_anim_options *ao,
                   enum jam_format format, unsigned fps, double hold, int png_level)
{
    struct jam_anim_output to = { .format = anim_format(format), .name = run->output,
                                  .fps = fps, .hold = hold, .png_level = png_level };
    jam_sim *sim;
    int rc = cli_sim_open(run, &sim);
    if (rc != CLI_OK)
        return rc;
    struct cli_output out = { 0 };
    if (to.format != JAM_ANIM_PNG) {
        if ((rc = cli_output_open(&out, run->output)) != CLI_OK) {
            jam_sim_destroy(sim);
            return rc;
        }
        to.fp = out.fp;
        unsigned delay = jam_gif_delay_at(fps);
        if (to.format == JAM_ANIM_GIF && delay * fps != 100)
            cli_warn("animate", "a GIF's frame delays are whole 1/100 s: --fps %u is written "
                     "as %g frames a second (%u/100 s each; MP4 and WebM keep any rate)",
                     fps, 100.0 / delay, delay);
    }
    struct ticker ticker = { .start = seconds() };
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = run->threads;
    if (isatty(STDERR_FILENO)) {
        opt.progress = tick;
        opt.ctx = &ticker;
    }
    struct jam_anim_error err;
    enum jam_status st = jam_sim_animate(sim, run->steps, ao, &to, &opt, &err);
    if (st == JAM_OK)
        rc = CLI_OK;
    else if (err.part == JAM_RUN_SIM)
        rc = cli_sim_failed(sim);
    else
        rc = cli_fail(err.usage ? CLI_USAGE : CLI_FAILED, err.where[0] ? err.where : "animate",
                      "%s", err.why);
    if (to.format != JAM_ANIM_PNG) {
        int closed = cli_output_close(&out, rc == CLI_OK);
        if (rc == CLI_OK)
            rc = closed;
    }
    jam_sim_destroy(sim);
    return rc;
}
#endif

/* An animation option into the options, the rate or the hold: CLI_OK,
 * a usage error (said), or -1 when `opt` is not one of them. */
static int anim_option(int opt, const char *arg, struct jam_anim_options *ao, uint64_t *fps,
                       double *hold, int *png_level)
{
    uint64_t v;
    int rc;
    switch (opt) {
    case OPT_SIZE: {
        uint64_t w, h;
        char why[256];
        if (jam_parse_size(arg, strlen(arg), FRAME_SIDE_MAX, &w, &h, why,
                           sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, "--size", "%s", why);
        if (w < 64 || h < 48)
            return cli_fail(CLI_USAGE, "--size", "at least 64x48 pixels");
        ao->width = (unsigned)w;
        ao->height = (unsigned)h;
        return CLI_OK;
    }
    case OPT_FPS:
        if ((rc = cli_parse_u64("--fps", arg, 100, fps)))
            return rc;
        if (*fps == 0)
            return cli_fail(CLI_USAGE, "--fps", "at least 1 frame per second");
        return CLI_OK;
    case OPT_SUBSTEPS:
        if ((rc = cli_parse_u64("--substeps", arg, 100, &v)))
            return rc;
        if (v == 0)
            return cli_fail(CLI_USAGE, "--substeps", "at least 1");
        ao->substeps = (unsigned)v;
        return CLI_OK;
    case OPT_VIEW:
        if (strcmp(arg, "strip") != 0 && strcmp(arg, "ring") != 0)
            return cli_fail(CLI_USAGE, "--view", "unknown view '%s' (expected strip or "
                            "ring)", arg);
        ao->ring_view = strcmp(arg, "ring") == 0;
        return CLI_OK;
    case OPT_GL:
        if (strcmp(arg, "osmesa") == 0)
            ao->backend = JAM_GL_OSMESA;
        else if (strcmp(arg, "egl") == 0)
            ao->backend = JAM_GL_EGL;
        else
            return cli_fail(CLI_USAGE, "--gl", "unknown backend '%s' (expected osmesa or "
                            "egl)", arg);
#if !JAM_HAS_EGL
        if (ao->backend == JAM_GL_EGL)
            return cli_fail(CLI_USAGE, "--gl", "this jamscope was built without EGL");
#endif
        return CLI_OK;
    case OPT_LINES:
        if ((rc = cli_parse_u64("--lines", arg, 64, &v)))
            return rc;
        if (v == 0)
            return cli_fail(CLI_USAGE, "--lines", "at least 1");
        ao->lines = (unsigned)v;
        return CLI_OK;
    case OPT_SPAN:
        if ((rc = cli_parse_u64("--span", arg, UINT64_MAX, &ao->span)))
            return rc;
        if (ao->span == 0)
            return cli_fail(CLI_USAGE, "--span", "at least 1 site");
        return CLI_OK;
    case OPT_FOLLOW:
        if (strcmp(arg, "jam") == 0)
            ao->follow = JAM_FOLLOW_JAM;
        else if (strcmp(arg, "tracer") == 0)
            ao->follow = JAM_FOLLOW_TRACER;
        else
            return cli_fail(CLI_USAGE, "--follow", "unknown '%s' (expected jam or tracer)",
                            arg);
        return CLI_OK;
    case OPT_PNG_LEVEL:
        if ((rc = cli_parse_u64("--png-level", arg, 9, &v)))
            return rc;
        if (v == 0)
            return cli_fail(CLI_USAGE, "--png-level", "zlib's levels, 1 (fastest) to 9 "
                            "(smallest)");
        *png_level = (int)v;
        return CLI_OK;
    case OPT_HOLD: {
        char *stop;
        *hold = strtod(arg, &stop);
        if (stop == arg || *stop || !(*hold >= 0 && *hold <= 600))
            return cli_fail(CLI_USAGE, "--hold", "expected seconds from 0 to 600, not '%s'",
                            arg);
        return CLI_OK;
    }
    }
    return -1;
}

int cmd_animate(int argc, char **argv)
{
    static const struct option longopts[] = {
        CLI_RUN_LONG_OPTIONS,
        { "size", required_argument, NULL, OPT_SIZE },
        { "fps", required_argument, NULL, OPT_FPS },
        { "substeps", required_argument, NULL, OPT_SUBSTEPS },
        { "view", required_argument, NULL, OPT_VIEW },
        { "gl", required_argument, NULL, OPT_GL },
        { "threads", required_argument, NULL, OPT_THREADS_A },
        { "hold", required_argument, NULL, OPT_HOLD },
        { "lines", required_argument, NULL, OPT_LINES },
        { "span", required_argument, NULL, OPT_SPAN },
        { "follow", required_argument, NULL, OPT_FOLLOW },
        { "png-level", required_argument, NULL, OPT_PNG_LEVEL },
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct cli_run run;
    cli_run_defaults(&run);
    struct jam_anim_options ao = { .width = 960, .height = 540, .substeps = 4 };
    uint64_t fps = 25;
    double hold = 0;
    int png_level = 0, opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h" CLI_RUN_SHORT_OPTIONS, longopts, NULL)) != -1) {
        switch (opt) {
        case 'h':
            cli_help(help);
            return CLI_OK;
        case '?':
        case ':':
            return cli_bad_option("animate", opt, argv);
        case OPT_THREADS_A:
            if ((rc = cli_parse_stream_threads(optarg, &run.threads)))
                return rc;
            break;
        default:
            if ((rc = anim_option(opt, optarg, &ao, &fps, &hold, &png_level)) >= 0) {
                if (rc != CLI_OK)
                    return rc;
                break;
            }
            rc = cli_run_option(&run, opt, optarg);
            if (rc != CLI_OK)
                return rc == 1 ? cli_bad_option("animate", '?', argv) : rc;
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "animate", "unexpected argument '%s'", argv[optind]);
    if (!run.output)
        return cli_fail(CLI_USAGE, "animate", "give the output with -o OUT.gif (- for "
                        "stdout) or -o frames/%%05d.png");
    enum jam_format format;
    if ((rc = cli_format_pick("animate", run.output, run.format,
                              JAM_FORMAT_BIT(GIF) | JAM_FORMAT_BIT(PNG) | JAM_FORMAT_BIT(MP4) |
                                  JAM_FORMAT_BIT(WEBM),
                              JAM_FORMAT_GIF, &format)) != CLI_OK)
        return rc;
#if !JAM_HAS_VIDEO
    if (format == JAM_FORMAT_MP4 || format == JAM_FORMAT_WEBM)
        return cli_fail(CLI_USAGE, run.output, "this jamscope was built without FFmpeg's "
                        "libraries (libavcodec-dev, libavformat-dev, libswscale-dev)");
#endif
    if (ao.ring_view && (ao.lines > 1 || ao.span || ao.follow))
        return cli_fail(CLI_USAGE, "--view", "--lines, --span and --follow are the strip's");
    if (ao.follow && !ao.span)
        return cli_fail(CLI_USAGE, "--follow", "give the sites to show with --span S");
    if ((rc = cli_run_finish(&run, 3)) != CLI_OK) {
        cli_run_release(&run);
        return rc;
    }
    if (ao.follow == JAM_FOLLOW_TRACER && !run.tracers) {
        cli_run_release(&run);
        return cli_fail(CLI_USAGE, "--follow", "there is no tracer to follow: add --tracer");
    }
#if !JAM_HAS_OSMESA || !JAM_HAS_GIF
    cli_run_release(&run);
    return cli_fail(CLI_FAILED, "animate", "this jamscope was built without OSMesa or giflib");
#else
    char title[96];
    cli_model_label(&run, true, title, sizeof title);
    ao.title = title;
    if (png_level && format != JAM_FORMAT_PNG) {
        cli_run_release(&run);
        return cli_fail(CLI_USAGE, "--png-level", "the PNG frames' (-o frames/%%05d.png)");
    }
    rc = animate(&run, &ao, format, (unsigned)fps, hold, png_level);
    cli_run_release(&run);
    return rc;
#endif
}
