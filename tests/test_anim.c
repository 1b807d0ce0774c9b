/*
 * jamscope animate as users run it: known cars sampled at their centres
 * and between them in a decoded PNG frame, the top row of the file the top
 * of the scene (the caption band), and a GIF round trip through giflib's
 * decoder: frame count, delays, the loop block, a power-of-two palette,
 * and every decoded frame equal to its PNG frame up to palette error;
 * and every cell of seven frames of a ring against the per-site oracle
 * (tests/oracle.c): empty, a moving car (blue) or a blocked one (red), for
 * OSMesa and (test_anim JAMSCOPE egl) for EGL.
 *
 *   test_anim JAMSCOPE [egl]
 */
#include <gif_lib.h>
#include <png.h>
#include <spawn.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "expect.h"
#include "oracle.h"

extern char **environ;

static int run(char *const *argv)
{
    pid_t pid;
    if (posix_spawn(&pid, argv[0], NULL, NULL, argv, environ) != 0)
        return -1;
    int status;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

static uint8_t *read_png(const char *path, unsigned *w, unsigned *h)
{
    png_image img = { .version = PNG_IMAGE_VERSION };
    if (!png_image_begin_read_from_file(&img, path))
        return NULL;
    img.format = PNG_FORMAT_RGB;
    uint8_t *buf = malloc(PNG_IMAGE_SIZE(img));
    if (!buf || !png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        free(buf);
        return NULL;
    }
    *w = img.width;
    *h = img.height;
    return buf;
}

/* test_anim JAMSCOPE egl: the EGL backend draws what OSMesa draws (77,
 * skipped, where EGL was not built). */
/* Frames t = 0..6 of a ring of ten sites drawn by `gl`, each cell's
 * centre against the oracle's configuration at t: asphalt where it is
 * empty, blue where the car moves next, red where it is blocked.  The
 * layout is gl_sink.c's (see main).  77 when `gl` is not there. */
static int cells_match_oracle(const char *jamscope, const char *dir, const char *gl)
{
    const char *init = "1101001110";
    char pattern[160];
    snprintf(pattern, sizeof pattern, "%s/%s%%03d.png", dir, gl);
    char *argv[] = { (char *)jamscope, "animate", "--gl", (char *)gl, "--init", (char *)init,
                     "--steps", "6", "--substeps", "1", "--size", "400x100", "-o", pattern,
                     NULL };
    int rc = run(argv);
    if (rc == 2 && strcmp(gl, "egl") == 0)
        return 77;
    EXPECT(rc == 0, "%s: animate failed (%d)", gl, rc);
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    uint8_t x[10], y[10];
    for (int i = 0; i < 10; i++)
        x[i] = (uint8_t)(init[i] - '0');
    for (int t = 0; t <= 6; t++) {
        char path[200];
        snprintf(path, sizeof path, "%s/%s%03d.png", dir, gl, t);
        unsigned w, h;
        uint8_t *px = read_png(path, &w, &h);
        EXPECT(px && w == 400 && h == 100, "%s frame %d missing", gl, t);
        for (int c = 0; px && w == 400 && h == 100 && c < 10; c++) {
            const uint8_t *p = px + (59 * w + (unsigned)(8 + 38.4 * (c + 0.5))) * 3;
            bool car = x[c], blocked = car && x[(c + 1) % 10];
            bool red = p[0] > 150 && p[1] < 70 && p[2] < 70, blue = p[2] > 120 && p[0] < 90;
            bool asphalt = p[0] > 60 && p[0] < 110 && abs(p[0] - p[2]) < 20;
            EXPECT(blocked ? red : car ? blue : asphalt,
                   "%s t=%d site %d: %s expected, pixel %d,%d,%d", gl, t, c,
                   blocked ? "a blocked car" : car ? "a moving car" : "asphalt", p[0], p[1],
                   p[2]);
        }
        free(px);
        oracle_step(&slow, x, y, 10, NULL);
        memcpy(x, y, sizeof x);
    }
    return failures ? 1 : 0;
}

static int egl_matches(const char *jamscope, const char *dir)
{
    char a[160], b[160];
    snprintf(a, sizeof a, "%s/o%%03d.png", dir);
    snprintf(b, sizeof b, "%s/e%%03d.png", dir);
    char *osm[] = { (char *)jamscope, "animate", "--gl", "osmesa", "--view", "ring", "--model",
                    "road2d", "--init", "random:rho=0.3,seed=2", "-N", "40", "-K", "3",
                    "--steps", "2", "--substeps", "2", "--size", "320x240", "-o", a, NULL };
    EXPECT(run(osm) == 0, "OSMesa run failed");
    char *egl[] = { (char *)jamscope, "animate", "--gl", "egl", "--view", "ring", "--model",
                    "road2d", "--init", "random:rho=0.3,seed=2", "-N", "40", "-K", "3",
                    "--steps", "2", "--substeps", "2", "--size", "320x240", "-o", b, NULL };
    int rc = run(egl);
    if (rc == 2)
        return 77;
    EXPECT(rc == 0, "EGL run failed");
    int worst = 0;
    for (int i = 0; i < 5; i++) {
        char pa[200], pb[200];
        snprintf(pa, sizeof pa, "%s/o%03d.png", dir, i);
        snprintf(pb, sizeof pb, "%s/e%03d.png", dir, i);
        unsigned wa, ha, wb, hb;
        uint8_t *x = read_png(pa, &wa, &ha), *y = read_png(pb, &wb, &hb);
        EXPECT(x && y && wa == wb && ha == hb, "frame %d missing or of another size", i);
        for (size_t p = 0; x && y && wa == wb && ha == hb && p < (size_t)wa * ha * 3; p++) {
            int d = abs(x[p] - y[p]);
            worst = d > worst ? d : worst;
        }
        free(x);
        free(y);
    }
    EXPECT(worst <= 4, "EGL and OSMesa frames differ by %d", worst);
    return failures ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    char dir[] = "/tmp/jamscope-anim-XXXXXX", pattern[128], gifpath[128], path[160];
    if (!mkdtemp(dir))
        return 1;
    if (argc > 2 && strcmp(argv[2], "egl") == 0) {
        int rc = egl_matches(argv[1], dir);
        if (rc == 0)
            rc = cells_match_oracle(argv[1], dir, "egl");
        snprintf(path, sizeof path, "rm -rf %s", dir);
        if (system(path) != 0)
            return 1;
        return rc;
    }
    snprintf(pattern, sizeof pattern, "%s/f%%03d.png", dir);
    cells_match_oracle(argv[1], dir, "osmesa");

    /* One frame of a ring of 10: a blocked car at 0, a moving one at 1. */
    char *one[] = { argv[1], "animate", "--init", "1100000000", "--size", "400x100",
                    "--substeps", "1", "-o", pattern, NULL };
    EXPECT(run(one) == 0, "animate to PNG failed");
    snprintf(path, sizeof path, "%s/f000.png", dir);
    unsigned w = 0, h = 0;
    uint8_t *px = read_png(path, &w, &h);
    EXPECT(px && w == 400 && h == 100, "frame %ux%u", w, h);
    if (px && w == 400 && h == 100) {
        /* The layout (gl_sink.c): 18 px caption on top, 8 px margins,
         * 38.4 px cells, the road's centre line at 59 px from the top. */
        const uint8_t *blocked = px + (59 * w + 27) * 3, *moving = px + (59 * w + 65) * 3;
        const uint8_t *road = px + (59 * w + 219) * 3, *top = px + (5 * w + 390) * 3;
        const uint8_t *bottom = px + (98 * w + 200) * 3;
        EXPECT(blocked[0] > 150 && blocked[1] < 70 && blocked[2] < 70, "blocked car %d,%d,%d",
               blocked[0], blocked[1], blocked[2]);
        EXPECT(moving[2] > 120 && moving[0] < 90, "moving car %d,%d,%d", moving[0], moving[1],
               moving[2]);
        EXPECT(road[0] > 60 && road[0] < 110 && abs(road[0] - road[2]) < 20,
               "asphalt between cars %d,%d,%d", road[0], road[1], road[2]);
        EXPECT(top[0] < 60 && top[1] < 60, "the top row is not the caption: %d,%d,%d", top[0],
               top[1], top[2]);
        EXPECT(bottom[0] > 220 && bottom[1] > 220, "the bottom row is not the page: %d,%d,%d",
               bottom[0], bottom[1], bottom[2]);
    }
    free(px);

    /* A GIF and the same run as PNGs. */
    snprintf(gifpath, sizeof gifpath, "%s/road.gif", dir);
    char *args[] = { argv[1], "animate", "--model", "road2d", "--init", "random:rho=0.3,seed=2",
                     "-N", "40", "-K", "3", "--steps", "5", "--substeps", "3", "--size",
                     "320x120", "--fps", "25", "-o", gifpath, NULL };
    EXPECT(run(args) == 0, "animate to GIF failed");
    args[19] = pattern;
    EXPECT(run(args) == 0, "animate to PNGs failed");
    int err = 0;
    GifFileType *g = DGifOpenFileName(gifpath, &err);
    EXPECT(g && DGifSlurp(g) == GIF_OK, "GIF not decoded: %s", GifErrorString(err));
    if (g) {
        int frames = 5 * 3 + 1;
        EXPECT(g->ImageCount == frames, "%d GIF frames, expected %d", g->ImageCount, frames);
        EXPECT(g->SColorMap && g->SColorMap->ColorCount == 256, "palette of %d colours",
               g->SColorMap ? g->SColorMap->ColorCount : 0);
        bool loop = false;
        for (int i = 0; i < g->ImageCount && !loop; i++)
            for (int e = 0; e < g->SavedImages[i].ExtensionBlockCount; e++) {
                ExtensionBlock *b = &g->SavedImages[i].ExtensionBlocks[e];
                loop |= b->Function == APPLICATION_EXT_FUNC_CODE && b->ByteCount == 11 &&
                        memcmp(b->Bytes, "NETSCAPE2.0", 11) == 0;
            }
        EXPECT(loop, "no NETSCAPE2.0 loop block");
        /* Compose the frames and compare each with its PNG. */
        uint8_t *canvas = calloc((size_t)g->SWidth * g->SHeight, 1);
        int worst = 0;
        for (int i = 0; i < g->ImageCount && canvas; i++) {
            GraphicsControlBlock gcb;
            DGifSavedExtensionToGCB(g, i, &gcb);
            EXPECT(gcb.DelayTime == 4, "frame %d delay %d cs", i, gcb.DelayTime);
            SavedImage *im = &g->SavedImages[i];
            GifImageDesc *d = &im->ImageDesc;
            for (int y = 0; y < d->Height; y++)
                memcpy(canvas + (size_t)(d->Top + y) * g->SWidth + d->Left,
                       im->RasterBits + (size_t)y * d->Width, (size_t)d->Width);
            snprintf(path, sizeof path, "%s/f%03d.png", dir, i);
            unsigned pw, ph;
            uint8_t *png = read_png(path, &pw, &ph);
            if (!png || pw != (unsigned)g->SWidth || ph != (unsigned)g->SHeight) {
                EXPECT(0, "PNG frame %d missing", i);
                free(png);
                continue;
            }
            for (size_t p = 0; p < (size_t)pw * ph; p++) {
                GifColorType c = g->SColorMap->Colors[canvas[p]];
                int dr = abs(c.Red - png[3 * p]), dg = abs(c.Green - png[3 * p + 1]),
                    db = abs(c.Blue - png[3 * p + 2]);
                int dmax = dr > dg ? (dr > db ? dr : db) : (dg > db ? dg : db);
                if (dmax > worst && getenv("JAM_DEBUG"))
                    fprintf(stderr, "frame %d pixel %zu: gif %d,%d,%d png %d,%d,%d\n", i, p,
                            c.Red, c.Green, c.Blue, png[3 * p], png[3 * p + 1], png[3 * p + 2]);
                worst = dmax > worst ? dmax : worst;
            }
            free(png);
        }
        EXPECT(worst <= 40, "a GIF pixel is %d off its PNG frame", worst);
        free(canvas);
        DGifCloseFile(g, &err);
    }

    /* Many cars: the instance buffers grow (2400 sites, 720 cars). */
    char *many[] = { argv[1], "animate", "--model", "road2d", "--init", "random:rho=0.3,seed=1",
                     "-N", "400", "-K", "6", "--steps", "2", "--substeps", "2", "--size",
                     "640x360", "-o", gifpath, NULL };
    EXPECT(run(many) == 0, "a 400 x 6 road failed");

    /* The ring view: one moving car at site 0, just clockwise of the top
     * (gl_sink.c: centre (200, 180) up from the bottom, outer radius 172,
     * rows 51.6 wide, the car's centre at radius 146.2, angle pi/10). */
    char *ring[] = { argv[1], "animate", "--view", "ring", "--init", "1000000000", "--size",
                     "400x400", "--substeps", "1", "-o", pattern, NULL };
    EXPECT(run(ring) == 0, "the ring view failed");
    snprintf(path, sizeof path, "%s/f000.png", dir);
    px = read_png(path, &w, &h);
    if (px && w == 400 && h == 400) {
        const uint8_t *car = px + (80 * w + 245) * 3, *hole = px + (220 * w + 200) * 3;
        const uint8_t *road = px + (220 * w + 200 + 146) * 3;
        EXPECT(car[2] > 120 && car[0] < 90, "ring: the car is %d,%d,%d", car[0], car[1], car[2]);
        EXPECT(hole[0] > 220 && hole[1] > 220, "ring: the middle is %d,%d,%d", hole[0], hole[1],
               hole[2]);
        EXPECT(road[0] > 60 && road[0] < 110, "ring: the road at 3 o'clock is %d,%d,%d", road[0],
               road[1], road[2]);
    } else {
        EXPECT(0, "ring frame %ux%u", w, h);
    }
    free(px);

    char *bad[] = { argv[1], "animate", "--init", "0110", "--view", "spiral", "-o", gifpath,
                    NULL };
    EXPECT(run(bad) == 2, "an unknown view was accepted");
    snprintf(path, sizeof path, "rm -rf %s", dir);
    if (system(path) != 0)
        return 1;
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
