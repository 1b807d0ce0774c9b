/*
 * Decodes a video with libavformat and libavcodec (not with the code that
 * wrote it) and checks it: its codec, its frame count and rate, and its
 * first and last frames against PNG images (decoded with libpng) within
 * what a lossy codec may change.
 *
 *   video_check VIDEO CODEC FPS FRAMES FIRST.png LAST.png
 *
 * CODEC is h264 or vp9.  Prints what it found; exits 1 on a mismatch.
 */
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;

static void expect(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static uint8_t *png_rgba(const char *path, unsigned *w, unsigned *h)
{
    png_image img = { .version = PNG_IMAGE_VERSION };
    if (!png_image_begin_read_from_file(&img, path))
        return NULL;
    img.format = PNG_FORMAT_RGBA;
    uint8_t *buf = malloc(PNG_IMAGE_SIZE(img));
    if (!buf || !png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        free(buf);
        return NULL;
    }
    *w = img.width;
    *h = img.height;
    return buf;
}

/* Mean absolute difference over the RGB channels of the w x h pixels the
 * video holds (its even part of the image). */
static double difference(const uint8_t *a, unsigned aw, const uint8_t *b, unsigned w, unsigned h)
{
    double sum = 0;
    for (unsigned y = 0; y < h; y++)
        for (unsigned x = 0; x < w; x++)
            for (int c = 0; c < 3; c++)
                sum += abs((int)a[((size_t)y * aw + x) * 4 + c] - (int)b[((size_t)y * w + x) * 4 + c]);
    return sum / ((double)w * h * 3);
}

int main(int argc, char **argv)
{
    if (argc != 7) {
        fprintf(stderr, "usage: video_check VIDEO CODEC FPS FRAMES FIRST.png LAST.png\n");
        return 2;
    }
    const char *path = argv[1], *codec_name = argv[2];
    int fps = atoi(argv[3]);
    long frames_want = atol(argv[4]);
    AVFormatContext *fmt = NULL;
    if (avformat_open_input(&fmt, path, NULL, NULL) < 0 || avformat_find_stream_info(fmt, NULL) < 0) {
        printf("FAIL: %s does not open as a video\n", path);
        return 1;
    }
    int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, NULL, 0);
    if (si < 0) {
        printf("FAIL: no video stream\n");
        return 1;
    }
    AVStream *st = fmt->streams[si];
    const AVCodec *dec = avcodec_find_decoder(st->codecpar->codec_id);
    expect(dec && strcmp(avcodec_get_name(st->codecpar->codec_id), codec_name) == 0,
           "the codec is the one asked for");
    AVRational rate = st->avg_frame_rate;
    printf("%s: %s %dx%d, %d/%d fps, container %s\n", path,
           avcodec_get_name(st->codecpar->codec_id), st->codecpar->width, st->codecpar->height,
           rate.num, rate.den, fmt->iformat->name);
    expect(rate.den > 0 && rate.num == fps * rate.den, "the frame rate is exact");
    AVCodecContext *ctx = avcodec_alloc_context3(dec);
    avcodec_parameters_to_context(ctx, st->codecpar);
    if (avcodec_open2(ctx, dec, NULL) < 0) {
        printf("FAIL: the decoder does not open\n");
        return 1;
    }
    unsigned pw, ph, lw, lh;
    uint8_t *first_png = png_rgba(argv[5], &pw, &ph), *last_png = png_rgba(argv[6], &lw, &lh);
    expect(first_png && last_png, "the PNG frames decode");
    const unsigned w = (unsigned)ctx->width, h = (unsigned)ctx->height;
    expect(first_png && w == (pw & ~1u) && h == (ph & ~1u), "the video is the frames' size");
    uint8_t *rgba = malloc((size_t)w * h * 4), *first = malloc((size_t)w * h * 4);
    struct SwsContext *sws = NULL;
    AVPacket *pkt = av_packet_alloc();
    AVFrame *frame = av_frame_alloc();
    long count = 0;
    int64_t last_pts = -1, prev_pts = -1, first_pts = -1;
    int monotone = 1, draining = 0;
    for (;;) {
        if (!draining) {
            int r = av_read_frame(fmt, pkt);
            if (r < 0) {
                draining = 1;
                avcodec_send_packet(ctx, NULL);
            } else {
                if (pkt->stream_index == si)
                    avcodec_send_packet(ctx, pkt);
                av_packet_unref(pkt);
            }
        }
        int got;
        while ((got = avcodec_receive_frame(ctx, frame)) == 0) {
            if (!sws)
                sws = sws_getContext((int)w, (int)h, (enum AVPixelFormat)frame->format, (int)w,
                                     (int)h, AV_PIX_FMT_RGBA, SWS_BICUBIC, NULL, NULL, NULL);
            uint8_t *dst[1] = { rgba };
            int stride[1] = { (int)w * 4 };
            sws_scale(sws, (const uint8_t *const *)frame->data, frame->linesize, 0, (int)h, dst,
                      stride);
            if (count == 0)
                memcpy(first, rgba, (size_t)w * h * 4);
            int64_t pts = frame->best_effort_timestamp;
            if (count == 0)
                first_pts = pts;
            monotone &= pts > prev_pts;
            prev_pts = last_pts = pts;
            count++;
        }
        if (draining && got == AVERROR_EOF)
            break;
    }
    /* From the first frame's time (a fragmented MP4 from a pipe starts a
     * little after 0, by the encoder's B-frame delay). */
    double seconds = last_pts >= 0 ? (double)(last_pts - first_pts) * av_q2d(st->time_base) : -1;
    printf("frames %ld (expected %ld), last at %.4f s (expected %.4f)\n", count, frames_want,
           seconds, (double)(frames_want - 1) / fps);
    expect(count == frames_want, "the frame count");
    expect(monotone, "timestamps increase");
    expect(seconds >= 0 && seconds - (double)(frames_want - 1) / fps < 1e-3 &&
               seconds - (double)(frames_want - 1) / fps > -1e-3,
           "the last frame's time is (frames - 1) / fps");
    if (first_png && last_png && count) {
        double d0 = difference(first_png, pw, first, w, h), d1 = difference(last_png, lw, rgba, w, h);
        /* Where the two PNGs differ (the cars that moved), the last frame
         * must be the last PNG and not the first: a lossy codec blurs
         * edges, it does not move cars. */
        double right = 0, wrong = 0;
        size_t moved = 0;
        for (unsigned y = 0; y < h; y++)
            for (unsigned x = 0; x < w; x++) {
                const uint8_t *a = first_png + ((size_t)y * pw + x) * 4,
                              *b = last_png + ((size_t)y * lw + x) * 4,
                              *v = rgba + ((size_t)y * w + x) * 4;
                int gap = 0;
                for (int c = 0; c < 3; c++)
                    gap = abs(a[c] - b[c]) > gap ? abs(a[c] - b[c]) : gap;
                if (gap < 60)
                    continue;
                moved++;
                for (int c = 0; c < 3; c++) {
                    right += abs(v[c] - b[c]);
                    wrong += abs(v[c] - a[c]);
                }
            }
        if (moved) {
            right /= 3.0 * (double)moved;
            wrong /= 3.0 * (double)moved;
        }
        printf("mean |difference|: first %.2f, last %.2f; on the %zu pixels that changed, the "
               "last frame is %.1f from the last PNG, %.1f from the first\n", d0, d1, moved,
               right, wrong);
        expect(d0 < 4 && d1 < 4, "the first and last frames are the GL frames");
        expect(moved > 50 && right < wrong / 2, "the last frame is the last image, not the first");
    }
    free(rgba);
    free(first);
    free(first_png);
    free(last_png);
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&pkt);
    avcodec_free_context(&ctx);
    avformat_close_input(&fmt);
    return failures ? 1 : 0;
}
