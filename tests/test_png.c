/*
 * jamscope diagram as users run it: the CLI writes PNGs, libpng decodes
 * them here, and every pixel is compared with the model's state computed
 * through the core: the paper's Figure 2 examples at scales 1 and 5, with
 * and without grid, each style; downsampling of known patterns to exact
 * grey levels; peak memory independent of the step count; byte-identical
 * reruns; text chunks; and failures that leave no file behind.
 *
 *   test_png JAMSCOPE
 */
#include <dirent.h>
#include <fcntl.h>
#include <png.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "jamscope.h"
#include "jamscope_private.h"

extern char **environ;

static const char *jamscope;
static char dir[64];
#include "expect.h"
#include "oracle.h"

struct rgb { int r, g, b; };
static const struct rgb WHITE = { 255, 255, 255 }, BLACK = { 0, 0, 0 },
                        GRID = { 200, 200, 200 }, FREE = { 44, 123, 182 },
                        JAMMED = { 215, 25, 28 };

/* Runs jamscope with a NULL-terminated argument list; returns the exit
 * status (128 + signal when killed) and the child's peak RSS in KiB. */
static int run_argv(char *const *argv, long *maxrss_kib, int kill_after_ms)
{
    pid_t pid;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&pid, jamscope, &fa, NULL, argv, environ) != 0)
        return -1;
    posix_spawn_file_actions_destroy(&fa);
    if (kill_after_ms) {
        struct timespec ts = { kill_after_ms / 1000, (kill_after_ms % 1000) * 1000000L };
        nanosleep(&ts, NULL);
        kill(pid, SIGTERM);
    }
    int status;
    struct rusage ru;
    if (wait4(pid, &status, 0, &ru) < 0)
        return -1;
    if (maxrss_kib)
        *maxrss_kib = ru.ru_maxrss;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/* run("diagram", "--init", ...): the arguments after the program name. */
static int run_list(const char *const *args)
{
    char *argv[40] = { (char *)jamscope };
    int n = 1;
    for (; args[n - 1] && n < 39; n++)
        argv[n] = (char *)args[n - 1];
    argv[n] = NULL;
    return run_argv(argv, NULL, 0);
}
#define run(...) run_list((const char *const[]){ __VA_ARGS__, NULL })
/* A run that must succeed: its exit status is part of every check. */
#define run_ok(...) EXPECT(run(__VA_ARGS__) == 0, "a jamscope run failed (line %d)", __LINE__)

struct image {
    png_uint_32 width, height;
    int bit_depth, colour_type;
    uint8_t *rgb; /* 3 bytes a pixel, decoded by libpng */
    char text[2048]; /* tEXt chunks as key=value lines */
};

static bool decode_png(const char *path, struct image *img);

/* Every image a check decodes must be there and be a PNG: a sink that
 * writes nothing fails the test rather than skipping its checks. */
static bool decode(const char *path, struct image *img)
{
    bool ok = decode_png(path, img);
    EXPECT(ok, "%s: no PNG to decode", path);
    return ok;
}

static bool decode_png(const char *path, struct image *img)
{
    memset(img, 0, sizeof *img);
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return false;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(fp);
        free(img->rgb);
        img->rgb = NULL;
        return false;
    }
    png_init_io(png, fp);
    png_read_info(png, info);
    img->width = png_get_image_width(png, info);
    img->height = png_get_image_height(png, info);
    img->bit_depth = png_get_bit_depth(png, info);
    img->colour_type = png_get_color_type(png, info);
    png_textp text;
    int count = 0;
    png_get_text(png, info, &text, &count);
    for (int i = 0; i < count; i++) {
        size_t used = strlen(img->text);
        snprintf(img->text + used, sizeof img->text - used, "%s=%s\n",
                 text[i].key, text[i].text);
    }
    /* Everything to 8-bit RGB, so the comparison is the same for all. */
    png_set_expand(png);
    png_set_gray_to_rgb(png);
    png_set_strip_16(png);
    png_read_update_info(png, info);
    img->rgb = malloc((size_t)img->width * img->height * 3);
    for (png_uint_32 y = 0; y < img->height; y++)
        png_read_row(png, img->rgb + (size_t)y * img->width * 3, NULL);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(fp);
    return true;
}

static struct rgb pixel(const struct image *img, size_t x, size_t y)
{
    const uint8_t *p = img->rgb + (y * img->width + x) * 3;
    return (struct rgb){ p[0], p[1], p[2] };
}

static bool same(struct rgb a, struct rgb b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

/* The orbit t = 0..steps of a spec, as byte grids of occupancy and of
 * "moves in the next step": the per-site oracle's, independent of the
 * library's kernels. */
struct orbit {
    size_t n, rows;
    uint8_t *occ, *mov;
};

static struct orbit simulate(struct jam_model model, const char *spec_text,
                             uint64_t n_given, uint64_t steps)
{
    struct jam_init_spec spec;
    uint64_t n;
    jam_init_parse(spec_text, &spec, NULL, 0);
    jam_init_sites(&spec, n_given, &n, NULL, 0);
    struct orbit o = { (size_t)n, (size_t)steps + 1, NULL, NULL };
    o.occ = malloc(o.n * o.rows);
    o.mov = malloc(o.n * o.rows);
    /* The steps from the per-site oracle (tests/oracle.c), not from the
     * library under test: only the initial configuration is the library's. */
    jam_ring *a = jam_ring_new(o.n);
    jam_init_fill(&spec, a);
    jam_init_finish(&spec);
    uint8_t *x = malloc(o.n), *y = malloc(o.n);
    uint64_t *disp = malloc(o.n * sizeof *disp);
    oracle_from_ring(a, x);
    for (size_t t = 0; t < o.rows; t++) {
        oracle_step(&model, x, y, o.n, disp);
        size_t k = 0;
        for (size_t s = 0; s < o.n; s++) {
            o.occ[t * o.n + s] = x[s];
            o.mov[t * o.n + s] = x[s] && disp[k++] > 0;
        }
        memcpy(x, y, o.n);
    }
    free(disp);
    free(x);
    free(y);
    jam_ring_destroy(a);
    return o;
}

static void orbit_free(struct orbit *o)
{
    free(o->occ);
    free(o->mov);
}

enum style { PAPER, FLOW, HOLES, DENSITY };

/* The colour a cell should have, from the description of each
 * style (density over `win` sites each side). */
static struct rgb cell_colour(const struct orbit *o, enum style style, size_t x,
                              size_t t, size_t win)
{
    bool occ = o->occ[t * o->n + x];
    switch (style) {
    case PAPER: return occ ? BLACK : WHITE;
    case HOLES: return occ ? WHITE : BLACK;
    case FLOW: return !occ ? WHITE : o->mov[t * o->n + x] ? FREE : JAMMED;
    case DENSITY: {
        size_t span = 2 * win + 1, c = 0;
        for (size_t d = 0; d < span; d++)
            c += o->occ[t * o->n + (x + o->n * span + d - win) % o->n];
        int g = (int)((255 * (span - c) * 2 + span) / (2 * span));
        return (struct rgb){ g, g, g };
    }
    }
    return WHITE;
}

/* Checks a cell-mode image pixel by pixel. */
static void check_cells(const char *what, const struct image *img,
                        const struct orbit *o, enum style style, unsigned s,
                        bool grid, size_t win)
{
    EXPECT(img->width == o->n * s && img->height == o->rows * s,
           "%s: %ux%u, expected %zux%zu", what, img->width, img->height,
           o->n * s, o->rows * s);
    if (img->width != o->n * s || img->height != o->rows * s)
        return;
    size_t wrong = 0;
    for (size_t y = 0; y < img->height; y++)
        for (size_t x = 0; x < img->width; x++) {
            bool line = grid && ((x % s == 0 && x > 0) || (y % s == 0 && y > 0));
            struct rgb want = line ? GRID : cell_colour(o, style, x / s, y / s, win);
            if (!same(pixel(img, x, y), want) && wrong++ < 3)
                fprintf(stderr, "%s: pixel (%zu,%zu) is %d,%d,%d, expected %d,%d,%d\n",
                        what, x, y, pixel(img, x, y).r, pixel(img, x, y).g,
                        pixel(img, x, y).b, want.r, want.g, want.b);
        }
    EXPECT(wrong == 0, "%s: %zu pixels wrong", what, wrong);
}

static char *path(const char *name)
{
    static char buf[8][512];
    static int next;
    char *p = buf[next++ % 8];
    snprintf(p, sizeof buf[0], "%s/%s", dir, name);
    return p;
}

static void figure_cells(void)
{
    static const struct { const char *init; const char *model; } figs[] = {
        { "0011011100010", "slow" }, { "1011011100110", "slow" },
        { "0011011100010", "speedy" }, { "1011011100110", "speedy" },
    };
    struct image img;
    for (size_t i = 0; i < 4; i++) {
        struct jam_model model = { i < 2 ? JAM_RULE_SLOW : JAM_RULE_SPEEDY, false };
        struct orbit o = simulate(model, figs[i].init, 0, 7);
        char what[96];
        snprintf(what, sizeof what, "%s %s scale 1", figs[i].model, figs[i].init);
        EXPECT(run("diagram", "--model", figs[i].model, "--init", figs[i].init,
                   "--steps", "7", "--scale", "1", "-o", path("a.png")) == 0,
               "%s: failed", what);
        if (decode(path("a.png"), &img)) {
            check_cells(what, &img, &o, PAPER, 1, false, 0);
            EXPECT(img.bit_depth == 1 && img.colour_type == PNG_COLOR_TYPE_GRAY,
                   "%s: depth %d type %d, expected 1-bit grey", what, img.bit_depth,
                   img.colour_type);
            free(img.rgb);
        }
        snprintf(what, sizeof what, "%s %s scale 5", figs[i].model, figs[i].init);
        run_ok("diagram", "--model", figs[i].model, "--init", figs[i].init, "--steps",
            "7", "--scale", "5", "-o", path("b.png"));
        if (decode(path("b.png"), &img)) {
            check_cells(what, &img, &o, PAPER, 5, false, 0);
            free(img.rgb);
        }
        snprintf(what, sizeof what, "%s %s scale 5 grid", figs[i].model, figs[i].init);
        run_ok("diagram", "--model", figs[i].model, "--init", figs[i].init, "--steps",
            "7", "--scale", "5", "--grid", "-o", path("c.png"));
        if (decode(path("c.png"), &img)) {
            check_cells(what, &img, &o, PAPER, 5, true, 0);
            EXPECT(img.colour_type == PNG_COLOR_TYPE_PALETTE && img.bit_depth == 2,
                   "%s: depth %d type %d, expected 2-bit indexed", what,
                   img.bit_depth, img.colour_type);
            free(img.rgb);
        }
        orbit_free(&o);
    }
}

static void styles(void)
{
    struct image img;
    const char *init = "random:rho=0.6,seed=4";
    struct jam_model slow = { JAM_RULE_SLOW, false }, dual = { JAM_RULE_SLOW, true };
    struct orbit o = simulate(slow, init, 150, 99);
    struct orbit od = simulate(dual, init, 150, 99);

    run_ok("diagram", "--init", init, "-N", "150", "--steps", "99", "--style", "flow",
        "--scale", "3", "-o", path("flow.png"));
    if (decode(path("flow.png"), &img)) {
        check_cells("flow", &img, &o, FLOW, 3, false, 0);
        EXPECT(img.colour_type == PNG_COLOR_TYPE_PALETTE, "flow is not indexed");
        free(img.rgb);
    }
    run_ok("diagram", "--dual", "--init", init, "-N", "150", "--steps", "99", "--style",
        "flow", "--scale", "4", "--grid", "-o", path("flowd.png"));
    if (decode(path("flowd.png"), &img)) {
        check_cells("flow --dual --grid", &img, &od, FLOW, 4, true, 0);
        free(img.rgb);
    }
    run_ok("diagram", "--init", init, "-N", "150", "--steps", "99", "--style", "holes",
        "--scale", "1", "-o", path("holes.png"));
    if (decode(path("holes.png"), &img)) {
        check_cells("holes", &img, &o, HOLES, 1, false, 0);
        EXPECT(img.bit_depth == 1, "holes is not 1-bit");
        free(img.rgb);
    }
    run_ok("diagram", "--init", init, "-N", "150", "--steps", "99", "--style",
        "density", "--density-window", "3", "--scale", "2", "-o", path("density.png"));
    if (decode(path("density.png"), &img)) {
        check_cells("density", &img, &o, DENSITY, 2, false, 3);
        EXPECT(img.bit_depth == 8 && img.colour_type == PNG_COLOR_TYPE_GRAY,
               "density is not 8-bit grey");
        free(img.rgb);
    }
    orbit_free(&o);
    orbit_free(&od);
}

/* The exact area average of the paper style (or of flow's three colours)
 * for a W x H image, computed independently: overlaps of [x, x+1) with
 * [i N/W, (i+1) N/W), scaled by W (and by H in time) to stay in integers. */
static struct rgb expected_area(const struct orbit *o, size_t w, size_t h, size_t i,
                                size_t j, bool flow)
{
    uint64_t n = o->n, r = o->rows, am = 0, ab = 0;
    for (uint64_t t = 0; t < r; t++) {
        int64_t oy = (int64_t)((t + 1) * h < (j + 1) * r ? (t + 1) * h : (j + 1) * r) -
                     (int64_t)(t * h > j * r ? t * h : j * r);
        if (oy <= 0)
            continue;
        for (uint64_t x = 0; x < n; x++) {
            int64_t ox = (int64_t)((x + 1) * w < (i + 1) * n ? (x + 1) * w : (i + 1) * n) -
                         (int64_t)(x * w > i * n ? x * w : i * n);
            if (ox <= 0 || !o->occ[t * n + x])
                continue;
            if (!flow || o->mov[t * n + x])
                am += (uint64_t)(ox * oy);
            else
                ab += (uint64_t)(ox * oy);
        }
    }
    uint64_t total = n * r; /* the pixel's area: (N/W * W) * (R/H * H) */
    const struct rgb hole = WHITE, mov = flow ? FREE : BLACK, blk = JAMMED;
    const int hc[3] = { hole.r, hole.g, hole.b }, mc[3] = { mov.r, mov.g, mov.b },
              bc[3] = { blk.r, blk.g, blk.b };
    int out[3];
    for (int c = 0; c < 3; c++) {
        uint64_t v = (uint64_t)hc[c] * (total - am - ab) + (uint64_t)mc[c] * am +
                     (uint64_t)bc[c] * ab;
        out[c] = (int)((2 * v + total) / (2 * total));
    }
    return (struct rgb){ out[0], out[1], out[2] };
}

static int expected_grey(const struct orbit *o, size_t w, size_t h, size_t i, size_t j)
{
    return expected_area(o, w, h, i, j, false).r;
}

static void downsampling(void)
{
    struct image img;
    struct jam_model slow = { JAM_RULE_SLOW, false };
    static const struct {
        const char *init, *n, *steps, *w, *h;
        int grey; /* -1: compute */
    } cases[] = {
        { "pattern:1", "1000", "999", "100", "100", 0 },
        { "pattern:01", "1000", "999", "100", "100", 128 },
        { "pattern:0", "640", "99", "64", "10", 255 },
        { "jam:m=500", "1000", "999", "100", "100", -1 },
        { "jam:m=5,at=3", "13", "12", "5", "5", -1 },
        { "random:rho=0.7,seed=9", "301", "200", "37", "23", -1 },
        /* Many frames a pixel row (counted in bit planes: raster.c), with
         * and without frames across two pixel rows. */
        { "random:rho=0.45,seed=5", "64", "4999", "64", "5", -1 },
        { "random:rho=0.55,seed=6", "50", "2998", "25", "7", -1 },
        /* Columns of 256 sites and more, counted a word at a time (raster.c):
         * edges inside words (300 sites a column) and on word boundaries
         * (320), frames across two pixel rows (701 into 9). */
        { "random:rho=0.4,seed=3", "6000", "599", "20", "12", -1 },
        { "random:rho=0.6,seed=4", "7680", "700", "24", "9", -1 },
        /* Fine noise: the PNG sink writes it with the Up filter and
         * Huffman coding alone (png_sink.c), the others without a filter. */
        { "random:rho=0.5,seed=13", "16384", "1023", "64", "32", -1 },
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char what[96];
        snprintf(what, sizeof what, "%s N=%s into %sx%s", cases[c].init, cases[c].n,
                 cases[c].w, cases[c].h);
        EXPECT(run("diagram", "--init", cases[c].init, "-N", cases[c].n, "--steps",
                   cases[c].steps, "--width", cases[c].w, "--height", cases[c].h,
                   "-o", path("down.png")) == 0, "%s: failed", what);
        if (!decode(path("down.png"), &img)) {
            EXPECT(0, "%s: not decoded", what);
            continue;
        }
        size_t w = (size_t)atoi(cases[c].w), h = (size_t)atoi(cases[c].h);
        EXPECT(img.width == w && img.height == h, "%s: %ux%u", what, img.width,
               img.height);
        EXPECT(img.bit_depth == 8 && img.colour_type == PNG_COLOR_TYPE_GRAY,
               "%s: not 8-bit grey", what);
        struct orbit o = simulate(slow, cases[c].init, (uint64_t)atoi(cases[c].n),
                                  (uint64_t)atoi(cases[c].steps));
        size_t wrong = 0;
        for (size_t j = 0; j < h && img.width == w && img.height == h; j++)
            for (size_t i = 0; i < w; i++) {
                int want = cases[c].grey >= 0 ? cases[c].grey
                                              : expected_grey(&o, w, h, i, j);
                struct rgb p = pixel(&img, i, j);
                if (!same(p, (struct rgb){ want, want, want }) && wrong++ < 3)
                    fprintf(stderr, "%s: pixel (%zu,%zu) %d, expected %d\n", what,
                            i, j, p.r, want);
            }
        EXPECT(wrong == 0, "%s: %zu pixels wrong", what, wrong);
        orbit_free(&o);
        free(img.rgb);
    }

    /* Two threads, each stepping and counting its share of the ring in runs
     * of up to 64 frames (split_stream.c): runs that end with a pixel row,
     * frames across two pixel rows taken whole (3000 frames into 7 rows),
     * a halo of one word between shares of 48 and 52 words. */
    static const struct {
        const char *init, *n, *steps, *w, *h;
    } splits[] = { { "random:rho=0.35,seed=11", "6400", "2999", "25", "7" },
                   { "random:rho=0.6,seed=12", "16384", "127", "64", "8" } };
    for (size_t c = 0; c < sizeof splits / sizeof splits[0]; c++) {
        char what[96];
        snprintf(what, sizeof what, "two threads: %s N=%s T=%s into %sx%s", splits[c].init,
                 splits[c].n, splits[c].steps, splits[c].w, splits[c].h);
        EXPECT(run("diagram", "--threads", "2", "--init", splits[c].init, "-N", splits[c].n,
                   "--steps", splits[c].steps, "--width", splits[c].w, "--height",
                   splits[c].h, "-o", path("split.png")) == 0, "%s: failed", what);
        if (!decode(path("split.png"), &img)) {
            EXPECT(0, "%s: not decoded", what);
            continue;
        }
        size_t w = (size_t)atoi(splits[c].w), h = (size_t)atoi(splits[c].h), wrong = 0;
        EXPECT(img.width == w && img.height == h, "%s: %ux%u", what, img.width, img.height);
        struct orbit o = simulate(slow, splits[c].init, (uint64_t)atoi(splits[c].n),
                                  (uint64_t)atoi(splits[c].steps));
        for (size_t j = 0; j < h && img.width == w && img.height == h; j++)
            for (size_t i = 0; i < w; i++) {
                int want = expected_grey(&o, w, h, i, j);
                struct rgb p = pixel(&img, i, j);
                if (!same(p, (struct rgb){ want, want, want }) && wrong++ < 3)
                    fprintf(stderr, "%s: pixel (%zu,%zu) %d, expected %d\n", what, i, j, p.r,
                            want);
            }
        EXPECT(wrong == 0, "%s: %zu pixels wrong", what, wrong);
        orbit_free(&o);
        free(img.rgb);
    }

    /* Flow's three colours, averaged exactly, over many frames a pixel row
     * and over few; over columns of a word and more, counted a word at a
     * time in two sets, with column edges inside words (300 sites a
     * column) and on word boundaries (256), and frames across a pixel
     * row's end (101 frames into 20 rows). */
    static const struct {
        const char *n, *steps, *w, *h;
    } flows[] = { { "120", "2999", "120", "6" }, { "90", "700", "45", "13" },
                  { "70", "60", "35", "20" }, { "70", "30", "35", "62" },
                  { "3000", "99", "10", "20" }, { "16384", "1023", "64", "32" },
                  { "3000", "100", "10", "20" } };
    for (size_t c = 0; c < sizeof flows / sizeof flows[0]; c++) {
        char what[96];
        snprintf(what, sizeof what, "flow N=%s T=%s into %sx%s", flows[c].n, flows[c].steps,
                 flows[c].w, flows[c].h);
        EXPECT(run("diagram", "--init", "random:rho=0.5,seed=7", "-N", flows[c].n, "--steps",
                   flows[c].steps, "--style", "flow", "--width", flows[c].w, "--height",
                   flows[c].h, "-o", path("flowdown.png")) == 0, "%s: failed", what);
        if (!decode(path("flowdown.png"), &img)) {
            EXPECT(0, "%s: not decoded", what);
            continue;
        }
        size_t w = (size_t)atoi(flows[c].w), h = (size_t)atoi(flows[c].h), wrong = 0;
        struct orbit o = simulate(slow, "random:rho=0.5,seed=7", (uint64_t)atoi(flows[c].n),
                                  (uint64_t)atoi(flows[c].steps));
        EXPECT(img.width == w && img.height == h, "%s: %ux%u", what, img.width, img.height);
        for (size_t j = 0; j < h && img.width == w && img.height == h; j++)
            for (size_t i = 0; i < w; i++) {
                struct rgb want = expected_area(&o, w, h, i, j, true), p = pixel(&img, i, j);
                if (!same(p, want) && wrong++ < 3)
                    fprintf(stderr, "%s: pixel (%zu,%zu) %d,%d,%d, expected %d,%d,%d\n", what,
                            i, j, p.r, p.g, p.b, want.r, want.g, want.b);
            }
        EXPECT(wrong == 0, "%s: %zu pixels wrong", what, wrong);
        orbit_free(&o);
        free(img.rgb);
    }

    /* Flow colours blend: pattern 0100 on the slow model is all free, so
     * every pixel is 1/4 of the moving colour and 3/4 white. */
    run_ok("diagram", "--init", "pattern:0100", "-N", "400", "--steps", "399",
        "--style", "flow", "--width", "100", "--height", "100", "-o",
        path("blend.png"));
    if (decode(path("blend.png"), &img)) {
        struct rgb want = { (3 * 255 + 44 + 2) / 4, (3 * 255 + 123 + 2) / 4,
                            (3 * 255 + 182 + 2) / 4 };
        EXPECT(img.colour_type == PNG_COLOR_TYPE_RGB && same(pixel(&img, 17, 33), want),
               "flow blend: %d,%d,%d, expected %d,%d,%d", pixel(&img, 17, 33).r,
               pixel(&img, 17, 33).g, pixel(&img, 17, 33).b, want.r, want.g, want.b);
        free(img.rgb);
    }
}

/* Tracers' world lines: every pixel of a diagram with two tracers, the
 * staircase computed here from the orbit by scanning for the nearest
 * particle, as section 6 defines the jump. */
static void tracers(void)
{
    static const struct rgb colours[] = { { 255, 127, 0 }, { 77, 175, 74 } };
    const unsigned s = 6, c = s / 2;
    struct jam_model slow = { JAM_RULE_SLOW, false };
    struct orbit o = simulate(slow, "random:rho=0.3,seed=8", 40, 30);
    int sense[2] = { 1, -1 };
    long y[2] = { 5, 33 }, ys[2][32], jumps[2][32];
    for (size_t t = 0; t < o.rows; t++)
        for (int k = 0; k < 2; k++) {
            long d = 0;
            do
                d++;
            while (!o.occ[t * o.n + (size_t)(((y[k] + sense[k] * d) % 40 + 40) % 40)]);
            ys[k][t] = y[k];
            jumps[k][t] = t + 1 < o.rows ? sense[k] * d : 0;
            y[k] = ((y[k] + sense[k] * d) % 40 + 40) % 40;
        }
    EXPECT(run("diagram", "--init", "random:rho=0.3,seed=8", "-N", "40", "--steps", "30",
               "--scale", "6", "--tracer", "forward@5", "--tracer", "backward@33", "-o",
               path("tracer.png")) == 0, "tracer diagram failed");
    struct image img;
    if (!decode(path("tracer.png"), &img))
        return;
    size_t w = 40 * s, wrong = 0, on_line = 0;
    for (size_t py = 0; py < img.height && img.width == w; py++)
        for (size_t px = 0; px < w; px++) {
            size_t t = py / s, k = py % s;
            struct rgb want = cell_colour(&o, PAPER, px / s, t, 0);
            for (int i = 0; i < 2; i++) {
                long from = ys[i][t] * (long)s + (long)c;
                long to = (ys[i][t] + jumps[i][t]) * (long)s + (long)c;
                bool hit = false;
                if (k < c && t > 0)
                    hit = (long)px == from;
                else if (k == c) {
                    long lo = from < to ? from : to, hi = from < to ? to : from;
                    for (long p = lo; p <= hi && !hit; p++)
                        hit = (size_t)(((p % (long)w) + (long)w) % (long)w) == px;
                } else if (k > c && t + 1 < o.rows)
                    hit = (size_t)(((to % (long)w) + (long)w) % (long)w) == px;
                if (hit)
                    want = colours[i];
            }
            on_line += !same(want, cell_colour(&o, PAPER, px / s, t, 0));
            if (!same(pixel(&img, px, py), want) && wrong++ < 3)
                fprintf(stderr, "tracer: pixel (%zu,%zu) %d,%d,%d, expected %d,%d,%d\n",
                        px, py, pixel(&img, px, py).r, pixel(&img, px, py).g,
                        pixel(&img, px, py).b, want.r, want.g, want.b);
        }
    EXPECT(img.width == w && img.height == 31 * s, "tracer image %ux%u", img.width,
           img.height);
    EXPECT(wrong == 0 && on_line > 200, "tracer: %zu pixels wrong, %zu on world lines",
           wrong, on_line);
    free(img.rgb);
    orbit_free(&o);
}

static bool same_file(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    bool eq = fa && fb;
    while (eq) {
        int ca = fgetc(fa), cb = fgetc(fb);
        eq = ca == cb;
        if (ca == EOF)
            break;
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return eq;
}

/* Names in the test folder other than `keep`. */
static int stray_files(const char *keep)
{
    DIR *d = opendir(dir);
    int count = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") &&
            (!keep || strcmp(e->d_name, keep))) {
            fprintf(stderr, "left in the folder: %s\n", e->d_name);
            count++;
        }
    }
    if (d)
        closedir(d);
    return count;
}

static void clean_dir(void)
{
    DIR *d = opendir(dir);
    for (struct dirent *e; d && (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlink(path(e->d_name));
    if (d)
        closedir(d);
}

static void files(void)
{
    struct image img;
    clean_dir();
    const char *args[] = { "diagram", "--init", "random:m=300,seed=2", "-N", "777",
                           "--steps", "500", "--style", "flow", NULL };
    char *argv[16] = { (char *)jamscope };
    size_t n = 1;
    for (; args[n - 1]; n++)
        argv[n] = (char *)args[n - 1];
    argv[n++] = "-o";
    argv[n++] = path("one.png");
    argv[n] = NULL;
    /* The command line is recorded, so both runs write the same name. */
    run_argv(argv, NULL, 0);
    rename(path("one.png"), path("two.png"));
    run_argv(argv, NULL, 0);
    EXPECT(same_file(path("one.png"), path("two.png")), "two runs differ");

    if (decode(path("one.png"), &img)) {
        EXPECT(strstr(img.text, "Software=jamscope ") != NULL, "no Software chunk");
        EXPECT(strstr(img.text, "Command=jamscope diagram --init random:m=300,seed=2 -N "
                                "777 --steps 500 --style flow -o ") != NULL,
               "command chunk: %s", img.text);
        EXPECT(strstr(img.text, "Model=slow\n") && strstr(img.text, "Init=random:m=300,seed=2\n") &&
               strstr(img.text, "N=777\n") && strstr(img.text, "T=500\n"),
               "text chunks: %s", img.text);
        free(img.rgb);
    }
    /* The road's diagram says it is the road. */
    EXPECT(run("diagram", "--model", "road2d", "-N", "12", "-K", "3", "--init", "blocked:k=1",
               "--steps", "4", "-o", path("road.png")) == 0, "road diagram failed");
    if (decode(path("road.png"), &img)) {
        EXPECT(strstr(img.text, "Model=road2d\n") != NULL, "road text chunks: %s", img.text);
        free(img.rgb);
    }
    remove(path("road.png"));

    /* Failures: one line, exit 1 (2 for a folder, which is bad input), nothing
     * half-written left behind. */
    clean_dir();
    EXPECT(run("diagram", "--init", "0101", "--steps", "3", "-o", "/dev/full") == 1,
           "/dev/full did not fail");
    EXPECT(run("diagram", "--init", "0101", "-o", path("missing/x.png")) == 1,
           "a missing folder did not fail");
    mkdir(path("folder.png"), 0755);
    EXPECT(run("diagram", "--init", "0101", "-o", path("folder.png")) == 2,
           "writing onto a folder did not fail");
    rmdir(path("folder.png"));
    EXPECT(stray_files(NULL) == 0, "failed runs left files");

    /* Too large for PNG: bad input, refused before anything is written. */
    EXPECT(run("diagram", "--init", "jam:m=1", "-N", "1000000", "--scale", "4096",
               "-o", path("huge.png")) == 2, "a 4e9-pixel-wide image was accepted");
    EXPECT(stray_files(NULL) == 0, "a refused run left files");

    /* Interrupted: the existing target stays as it was, no temporary left. */
    FILE *fp = fopen(path("keep.png"), "w");
    fputs("the previous figure\n", fp);
    fclose(fp);
    char *slow_args[] = { (char *)jamscope, "diagram", "--init", "random:rho=0.5",
                          "-N", "100000", "--steps", "100000000", "--width", "1000",
                          "--height", "1000", "-o", path("keep.png"), NULL };
    int st = run_argv(slow_args, NULL, 400);
    EXPECT(st == 128 + SIGTERM, "interrupted run: status %d", st);
    EXPECT(stray_files("keep.png") == 0, "an interrupted run left a temporary file");
    fp = fopen(path("keep.png"), "r");
    char line[64] = "";
    if (fp) {
        if (!fgets(line, sizeof line, fp))
            line[0] = '\0';
        fclose(fp);
    }
    EXPECT(strcmp(line, "the previous figure\n") == 0, "the existing target changed");
    clean_dir();
}

static void memory(void)
{
    long small = 0, big = 0;
    char *a[] = { (char *)jamscope, "diagram", "--init", "random:rho=0.45,seed=1",
                  "-N", "1000", "--steps", "999", "--width", "1000", "--height",
                  "1000", "-o", path("m.png"), NULL };
    EXPECT(run_argv(a, &small, 0) == 0, "10^3 steps failed");
    a[7] = "999999";
    EXPECT(run_argv(a, &big, 0) == 0, "10^6 steps failed");
    printf("peak RSS: %ld KiB for 10^3 steps, %ld KiB for 10^6 steps\n", small, big);
    EXPECT(big - small < 4096, "peak memory grew by %ld KiB with the steps",
           big - small);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: test_png JAMSCOPE\n");
        return 2;
    }
    jamscope = argv[1];
    snprintf(dir, sizeof dir, "/tmp/jamscope-png-XXXXXX");
    if (!mkdtemp(dir))
        return 1;
    figure_cells();
    styles();
    downsampling();
    tracers();
    files();
    memory();
    clean_dir();
    rmdir(dir);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
