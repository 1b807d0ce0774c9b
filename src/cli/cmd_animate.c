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
#include "queue.h"
#if JAM_HAS_PNG
#include <png.h>
#endif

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
       OPT_LINES, OPT_SPAN, OPT_FOLLOW };

#if JAM_HAS_OSMESA && JAM_HAS_GIF
/* Where the images go. */
struct images {
    const char *pattern;  /* a PNG sequence, or NULL */
    const char *path;     /* the GIF or video, for messages */
    struct cli_queue *encoder; /* the encoder's thread, if there is one */
    jam_gif *gif;
    jam_video *video;
    uint8_t *last;        /* the last image, for --hold (NULL: not kept) */
    size_t bytes;
    unsigned long index;
    int rc;
    unsigned long done, total; /* for the progress line */
    bool progress;
    double start;
};

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Frames done, frames per second and time left, on a terminal only. */
static void progress(struct images *im)
{
    im->done++;
    if (!im->progress || (im->done % 10 && im->done != im->total))
        return;
    double t = seconds() - im->start, fps = t > 0 ? (double)im->done / t : 0;
    fprintf(stderr, "\rjamscope: animate: %lu/%lu frames, %.0f fps, %.0f s left   ", im->done,
            im->total, fps, fps > 0 ? (double)(im->total - im->done) / fps : 0);
    if (im->done == im->total)
        fputc('\n', stderr);
}

static enum jam_status encode(struct images *im, const uint8_t *rgba)
{
    if (im->last)
        memcpy(im->last, rgba, im->bytes);
    enum jam_status st = im->video ? jam_video_add(im->video, rgba) : jam_gif_add(im->gif, rgba);
    if (st != JAM_OK)
        im->rc = cli_fail(CLI_FAILED, im->path, "write failed: %s",
                          im->video ? jam_video_error(im->video) : jam_gif_error(im->gif));
    return st;
}

/* The encoder thread's side of the queue. */
static enum jam_status encode_slot(void *ctx, void *slot)
{
    return encode(ctx, slot);
}

static enum jam_status take_image(void *ctx, const uint8_t *rgba, unsigned w, unsigned h)
{
    struct images *im = ctx;
    progress(im);
    if (im->encoder) {
        /* The image to the encoder's thread; the next one is drawn
         * meanwhile. */
        uint8_t *slot = cli_queue_slot(im->encoder);
        if (!slot)
            return JAM_EIO; /* the encoder failed and said why */
        memcpy(slot, rgba, (size_t)w * h * 4);
        cli_queue_push(im->encoder);
        return JAM_OK;
    }
    if (im->gif || im->video)
        return encode(im, rgba);
#if JAM_HAS_PNG
    char path[4096];
    snprintf(path, sizeof path, im->pattern, im->index++);
    struct cli_output out;
    if ((im->rc = cli_output_open(&out, path)) != CLI_OK)
        return JAM_EIO;
    png_image img = { .version = PNG_IMAGE_VERSION, .width = w, .height = h,
                      .format = PNG_FORMAT_RGBA };
    bool ok = png_image_write_to_stdio(&img, out.fp, 0, rgba, 0, NULL) != 0;
    png_image_free(&img);
    if ((im->rc = cli_output_close(&out, ok)) != CLI_OK || !ok)
        return JAM_EIO;
    return JAM_OK;
#else
    (void)rgba;
    (void)w;
    (void)h;
    return JAM_EIO;
#endif
}
#endif

/* A PNG pattern holds one %d conversion (with an optional 0-padded width). */
static bool png_pattern(const char *s)
{
    const char *p = strchr(s, '%');
    if (!p || strchr(p + 1, '%'))
        return false;
    p++;
    while (*p >= '0' && *p <= '9')
        p++;
    return *p == 'd';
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
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct cli_run run;
    cli_run_defaults(&run);
    struct jam_anim_options ao = { .width = 960, .height = 540, .substeps = 4 };
    uint64_t fps = 25, v;
    double hold = 0;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h" CLI_RUN_SHORT_OPTIONS, longopts, NULL)) != -1) {
        switch (opt) {
        case 'h':
            fputs(help, stdout);
            return CLI_OK;
        case '?':
        case ':':
            return cli_bad_option("animate", opt, argv);
        case OPT_SIZE: {
            uint64_t w, h;
            char why[256];
            if (jam_parse_size(optarg, strlen(optarg), FRAME_SIDE_MAX, &w, &h, why,
                               sizeof why) != JAM_OK)
                return cli_fail(CLI_USAGE, "--size", "%s", why);
            if (w < 64 || h < 48)
                return cli_fail(CLI_USAGE, "--size", "at least 64x48 pixels");
            ao.width = (unsigned)w;
            ao.height = (unsigned)h;
            break;
        }
        case OPT_FPS:
            if ((rc = cli_parse_u64("--fps", optarg, 100, &fps)))
                return rc;
            if (fps == 0)
                return cli_fail(CLI_USAGE, "--fps", "at least 1 frame per second");
            break;
        case OPT_SUBSTEPS:
            if ((rc = cli_parse_u64("--substeps", optarg, 100, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, "--substeps", "at least 1");
            ao.substeps = (unsigned)v;
            break;
        case OPT_VIEW:
            if (strcmp(optarg, "strip") != 0 && strcmp(optarg, "ring") != 0)
                return cli_fail(CLI_USAGE, "--view", "unknown view '%s' (expected strip or "
                                "ring)", optarg);
            ao.ring_view = strcmp(optarg, "ring") == 0;
            break;
        case OPT_GL:
            if (strcmp(optarg, "osmesa") == 0)
                ao.backend = JAM_GL_OSMESA;
            else if (strcmp(optarg, "egl") == 0)
                ao.backend = JAM_GL_EGL;
            else
                return cli_fail(CLI_USAGE, "--gl", "unknown backend '%s' (expected osmesa or "
                                "egl)", optarg);
#if !JAM_HAS_EGL
            if (ao.backend == JAM_GL_EGL)
                return cli_fail(CLI_USAGE, "--gl", "this jamscope was built without EGL");
#endif
            break;
        case OPT_THREADS_A:
            if ((rc = cli_parse_stream_threads(optarg, &run.threads)))
                return rc;
            break;
        case OPT_LINES:
            if ((rc = cli_parse_u64("--lines", optarg, 64, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, "--lines", "at least 1");
            ao.lines = (unsigned)v;
            break;
        case OPT_SPAN:
            if ((rc = cli_parse_u64("--span", optarg, UINT64_MAX, &ao.span)))
                return rc;
            if (ao.span == 0)
                return cli_fail(CLI_USAGE, "--span", "at least 1 site");
            break;
        case OPT_FOLLOW:
            if (strcmp(optarg, "jam") == 0)
                ao.follow = JAM_FOLLOW_JAM;
            else if (strcmp(optarg, "tracer") == 0)
                ao.follow = JAM_FOLLOW_TRACER;
            else
                return cli_fail(CLI_USAGE, "--follow", "unknown '%s' (expected jam or tracer)",
                                optarg);
            break;
        case OPT_HOLD: {
            char *stop;
            hold = strtod(optarg, &stop);
            if (stop == optarg || *stop || !(hold >= 0 && hold <= 600))
                return cli_fail(CLI_USAGE, "--hold", "expected seconds from 0 to 600, not '%s'",
                                optarg);
            break;
        }
        default:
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
    enum cli_format format;
    if ((rc = cli_format_pick("animate", run.output, run.format,
                              CLI_FORMAT_BIT(GIF) | CLI_FORMAT_BIT(PNG) | CLI_FORMAT_BIT(MP4) |
                                  CLI_FORMAT_BIT(WEBM),
                              CLI_FORMAT_GIF, &format)) != CLI_OK)
        return rc;
    bool gif = format == CLI_FORMAT_GIF;
    bool video = format == CLI_FORMAT_MP4 || format == CLI_FORMAT_WEBM;
    if (!gif && !video && (strcmp(run.output, "-") == 0 || !png_pattern(run.output)))
        return cli_fail(CLI_USAGE, run.output, "PNG frames are files named by a pattern with "
                        "one %%d, such as frames/%%05d.png");
    if (hold > 0 && !gif && !video)
        return cli_fail(CLI_USAGE, "--hold", "a pause is a GIF's, an MP4's or a WebM's; PNG "
                        "frames are one file an image");
#if !JAM_HAS_VIDEO
    if (video)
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
    (void)gif;
    return cli_fail(CLI_FAILED, "animate", "this jamscope was built without OSMesa or giflib");
#else
    char title[96];
    cli_model_label(&run, true, title, sizeof title);
    ao.title = title;
    struct images im = { .pattern = gif ? NULL : run.output, .path = run.output, .rc = CLI_OK,
                         .total = (unsigned long)(run.steps * ao.substeps + 1),
                         .progress = isatty(STDERR_FILENO), .start = seconds() };
    struct cli_output out = { 0 };
    if (gif || video) {
        if ((rc = cli_output_open(&out, run.output)) != CLI_OK) {
            cli_run_release(&run);
            return rc;
        }
        char why[200] = "";
        enum jam_status st = gif ? jam_gif_create(out.fp, ao.width, ao.height, (unsigned)fps,
                                                  &im.gif)
                                 : jam_video_create(out.fp, format == CLI_FORMAT_MP4
                                                                ? JAM_VIDEO_MP4 : JAM_VIDEO_WEBM,
                                                    ao.width, ao.height, (unsigned)fps,
                                                    &im.video, why, sizeof why);
        if (st != JAM_OK) {
            cli_output_close(&out, false);
            cli_run_release(&run);
            return cli_fail(CLI_FAILED, "animate", "cannot start the %s%s%s",
                            gif ? "GIF" : "video", why[0] ? ": " : "", why);
        }
        unsigned delay = gif ? jam_gif_delay(im.gif) : 0;
        if (gif && delay * fps != 100)
            cli_warn("animate", "a GIF's frame delays are whole 1/100 s: --fps %llu is written "
                     "as %g frames a second (%u/100 s each; MP4 and WebM keep any rate)",
                     (unsigned long long)fps, 100.0 / delay, delay);
    }
    im.bytes = (size_t)ao.width * ao.height * 4;
    if (hold > 0 && !(im.last = malloc(im.bytes))) {
        cli_output_close(&out, false);
        cli_run_release(&run);
        return cli_fail(CLI_FAILED, "animate", "out of memory");
    }
    /* With two threads, the GIF or the video is encoded while the next
     * images are drawn (three images in flight). */
    if ((gif || video) && cli_stream_threads(&run) >= 2)
        im.encoder = cli_queue_start(3, im.bytes, encode_slot, &im);
    jam_sink *sink;
    rc = jam_gl_sink_create(&ao, take_image, &im, &sink) == JAM_OK
             ? cli_stream(&run, sink, NULL)
             : cli_fail(CLI_FAILED, "animate", "out of memory");
    jam_sink_destroy(sink);
    if (im.encoder && cli_queue_finish(im.encoder) != JAM_OK && rc == CLI_OK)
        rc = CLI_FAILED;
    /* The pause on the last image. */
    if (rc == CLI_OK && hold > 0) {
        if (gif && jam_gif_hold(im.gif, (unsigned)(hold * 100 + 0.5)) != JAM_OK)
            rc = cli_fail(CLI_FAILED, run.output, "write failed: %s", jam_gif_error(im.gif));
        for (uint64_t k = (uint64_t)(hold * (double)fps + 0.5); video && rc == CLI_OK && k; k--)
            if (jam_video_add(im.video, im.last) != JAM_OK)
                rc = cli_fail(CLI_FAILED, run.output, "write failed: %s",
                              jam_video_error(im.video));
    }
    if (gif || video) {
        char why[200];
        bool ok = (gif ? jam_gif_finish(im.gif, why, sizeof why)
                       : jam_video_finish(im.video, why, sizeof why)) == JAM_OK;
        if (!ok && rc == CLI_OK && !cli_reported())
            rc = cli_fail(CLI_FAILED, run.output, "%s", why);
        int closed = cli_output_close(&out, ok && rc == CLI_OK);
        if (rc == CLI_OK)
            rc = closed;
    }
    free(im.last);
    cli_run_release(&run);
    return rc;
#endif
}
