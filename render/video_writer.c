/*
 * Videos through FFmpeg's libraries: H.264 in MP4 (libx264) or VP9 in WebM
 * (libvpx), the frames converted from RGBA to YUV 4:2:0 by libswscale.
 * The container writes through an AVIOContext onto the caller's FILE, so
 * the CLI's temporary file and rename hold for videos too; an unseekable
 * output (a pipe) gets a fragmented MP4.  Each frame's timestamp is its
 * index in a time base of 1/fps, so any whole frame rate is exact.  The
 * encoders run on a fixed number of threads and write no date, so equal
 * runs are equal bytes.  4:2:0 needs even sizes: an odd last column or
 * row is left out.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"
#include "video_loader.h"

/* The libraries' entry points, loaded by the first jam_video_create. */
static const struct av_fns *av;

#define IO_BUFFER 65536

struct jam_video {
    FILE *fp;
    AVFormatContext *fmt;
    AVCodecContext *enc;
    AVStream *stream;
    AVFrame *frame;
    AVPacket *pkt;
    struct SwsContext *sws;
    unsigned width, height; /* the caller's frames */
    int64_t next_pts;
    bool header, failed;
    int write_errno;
    char error[160];
};

static int write_packet(void *opaque, uint8_t *buf, int size)
{
    struct jam_video *v = opaque;
    if (fwrite(buf, 1, (size_t)size, v->fp) != (size_t)size) {
        v->write_errno = errno ? errno : EIO;
        return AVERROR(EIO);
    }
    return size;
}

static int64_t seek_packet(void *opaque, int64_t offset, int whence)
{
    struct jam_video *v = opaque;
    if (whence == AVSEEK_SIZE)
        return -1;
    if (fflush(v->fp) != 0 || fseeko(v->fp, (off_t)offset, whence & ~AVSEEK_FORCE) != 0)
        return AVERROR(errno ? errno : EIO);
    return (int64_t)ftello(v->fp);
}

static enum jam_status fail(struct jam_video *v, const char *what, int err)
{
    char msg[96] = "";
    if (err)
        av->av_strerror(err, msg, sizeof msg);
    snprintf(v->error, sizeof v->error, "%s%s%s", what, msg[0] ? ": " : "", msg);
    v->failed = true;
    return JAM_EIO;
}

const char *jam_video_error(const jam_video *v)
{
    return v->write_errno ? strerror(v->write_errno) : v->error[0] ? v->error : "failed";
}

static void video_free(struct jam_video *v)
{
    if (v->fmt && v->fmt->pb) {
        av->av_freep(&v->fmt->pb->buffer);
        av->avio_context_free(&v->fmt->pb);
    }
    av->avformat_free_context(v->fmt);
    av->avcodec_free_context(&v->enc);
    av->av_frame_free(&v->frame);
    av->av_packet_free(&v->pkt);
    av->sws_freeContext(v->sws);
    free(v);
}

/* Every packet the encoder has ready, into the container. */
static enum jam_status drain(struct jam_video *v)
{
    for (;;) {
        int r = av->avcodec_receive_packet(v->enc, v->pkt);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
            return JAM_OK;
        if (r < 0)
            return fail(v, "encoding failed", r);
        av->av_packet_rescale_ts(v->pkt, v->enc->time_base, v->stream->time_base);
        v->pkt->stream_index = v->stream->index;
        r = av->av_interleaved_write_frame(v->fmt, v->pkt);
        if (r < 0)
            return fail(v, "writing the video failed", r);
    }
}

enum jam_status jam_video_create(FILE *fp, enum jam_video_kind kind, unsigned width,
                                 unsigned height, unsigned fps, jam_video **out, char *why,
                                 size_t why_len)
{
    *out = NULL;
    if (width < 2 || height < 2 || fps == 0) {
        snprintf(why, why_len, "a video needs at least 2 x 2 pixels and 1 frame a second");
        return JAM_ERANGE;
    }
    char loaded[256];
    if (!av && !(av = jam_av_load(loaded, sizeof loaded))) {
        if (why)
            snprintf(why, why_len, "%s", loaded);
        return JAM_ENOTSUP;
    }
    /* The libraries' own log lines would break the one-line errors: what
     * fails comes back through why[]. */
    av->av_log_set_level(AV_LOG_QUIET);
    struct jam_video *v = calloc(1, sizeof *v);
    if (!v)
        return JAM_ENOMEM;
    v->fp = fp;
    v->width = width;
    v->height = height;
    const bool mp4 = kind == JAM_VIDEO_MP4;
    const char *codec_name = mp4 ? "libx264" : "libvpx-vp9";
    const AVCodec *codec = av->avcodec_find_encoder_by_name(codec_name);
    int r = av->avformat_alloc_output_context2(&v->fmt, NULL, mp4 ? "mp4" : "webm", NULL);
    enum jam_status st = JAM_EIO;
    if (!codec) {
        snprintf(v->error, sizeof v->error, "this libavcodec has no %s encoder", codec_name);
        goto failed;
    }
    if (r < 0 || !v->fmt) {
        fail(v, "no container", r);
        goto failed;
    }
    /* The container writes through the caller's FILE. */
    bool seekable = fseeko(fp, 0, SEEK_CUR) == 0;
    uint8_t *buffer = av->av_malloc(IO_BUFFER);
    v->fmt->pb = buffer ? av->avio_alloc_context(buffer, IO_BUFFER, 1, v, NULL, write_packet,
                                             seekable ? seek_packet : NULL)
                        : NULL;
    if (!v->fmt->pb) {
        av->av_free(buffer);
        st = JAM_ENOMEM;
        goto failed;
    }
    v->fmt->pb->seekable = seekable ? AVIO_SEEKABLE_NORMAL : 0;
    v->fmt->flags |= AVFMT_FLAG_BITEXACT; /* no library versions in the file */

    v->enc = av->avcodec_alloc_context3(codec);
    v->stream = av->avformat_new_stream(v->fmt, NULL);
    v->frame = av->av_frame_alloc();
    v->pkt = av->av_packet_alloc();
    if (!v->enc || !v->stream || !v->frame || !v->pkt) {
        st = JAM_ENOMEM;
        goto failed;
    }
    v->enc->width = (int)(width & ~1u);
    v->enc->height = (int)(height & ~1u);
    v->enc->pix_fmt = AV_PIX_FMT_YUV420P;
    v->enc->time_base = (AVRational){ 1, (int)fps };
    v->enc->framerate = (AVRational){ (int)fps, 1 };
    v->enc->gop_size = (int)fps * 2;
    v->enc->thread_count = 2; /* fixed, so the bytes do not depend on the machine */
    v->enc->color_range = AVCOL_RANGE_MPEG;
    v->enc->colorspace = AVCOL_SPC_BT709;
    v->enc->color_primaries = AVCOL_PRI_BT709;
    v->enc->color_trc = AVCOL_TRC_BT709;
    v->enc->flags |= AV_CODEC_FLAG_BITEXACT;
    if (v->fmt->oformat->flags & AVFMT_GLOBALHEADER)
        v->enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary *opts = NULL;
    if (mp4) {
        /* Flat colours and sharp edges: a quality that keeps them, at a
         * speed that keeps up with the drawing. */
        av->av_dict_set(&opts, "preset", "veryfast", 0);
        av->av_dict_set(&opts, "crf", "20", 0);
        av->av_dict_set(&opts, "tune", "animation", 0);
    } else {
        av->av_dict_set(&opts, "deadline", "realtime", 0);
        av->av_dict_set(&opts, "cpu-used", "8", 0);
        av->av_dict_set(&opts, "crf", "30", 0);
        av->av_dict_set(&opts, "b", "0", 0);
        av->av_dict_set(&opts, "row-mt", "1", 0);
    }
    r = av->avcodec_open2(v->enc, codec, &opts);
    av->av_dict_free(&opts);
    if (r < 0) {
        fail(v, "cannot open the encoder", r);
        goto failed;
    }
    r = av->avcodec_parameters_from_context(v->stream->codecpar, v->enc);
    v->stream->time_base = v->enc->time_base;
    v->stream->avg_frame_rate = v->enc->framerate;
    v->stream->r_frame_rate = v->enc->framerate;
    AVDictionary *mux = NULL;
    if (mp4 && !seekable)
        av->av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov", 0);
    if (r >= 0)
        r = av->avformat_write_header(v->fmt, &mux);
    av->av_dict_free(&mux);
    if (r < 0) {
        fail(v, "cannot start the video", r);
        goto failed;
    }
    v->header = true;
    v->frame->format = v->enc->pix_fmt;
    v->frame->width = v->enc->width;
    v->frame->height = v->enc->height;
    if (av->av_frame_get_buffer(v->frame, 0) < 0) {
        st = JAM_ENOMEM;
        goto failed;
    }
    v->sws = av->sws_getContext(v->enc->width, v->enc->height, AV_PIX_FMT_RGBA, v->enc->width,
                            v->enc->height, AV_PIX_FMT_YUV420P,
                            SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, NULL, NULL, NULL);
    if (!v->sws) {
        st = JAM_ENOMEM;
        goto failed;
    }
    av->sws_setColorspaceDetails(v->sws, av->sws_getCoefficients(SWS_CS_DEFAULT), 1,
                             av->sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
    *out = v;
    return JAM_OK;
failed:
    if (why)
        snprintf(why, why_len, "%s", v->error[0] ? v->error : "out of memory");
    video_free(v);
    return st;
}

enum jam_status jam_video_add(jam_video *v, const uint8_t *rgba)
{
    if (v->failed)
        return JAM_EIO;
    int r = av->av_frame_make_writable(v->frame);
    if (r < 0)
        return fail(v, "no frame to write", r);
    const uint8_t *src[1] = { rgba };
    const int stride[1] = { (int)v->width * 4 };
    av->sws_scale(v->sws, src, stride, 0, v->enc->height, v->frame->data, v->frame->linesize);
    v->frame->pts = v->next_pts++;
    r = av->avcodec_send_frame(v->enc, v->frame);
    if (r < 0)
        return fail(v, "encoding failed", r);
    return drain(v);
}

uint64_t jam_video_frames(const jam_video *v) { return (uint64_t)v->next_pts; }

enum jam_status jam_video_finish(jam_video *v, char *why, size_t why_len)
{
    enum jam_status st = v->failed ? JAM_EIO : JAM_OK;
    if (st == JAM_OK) {
        int r = av->avcodec_send_frame(v->enc, NULL);
        st = r < 0 ? fail(v, "encoding failed", r) : drain(v);
    }
    if (st == JAM_OK && v->header) {
        int r = av->av_write_trailer(v->fmt);
        if (r < 0)
            st = fail(v, "finishing the video failed", r);
    }
    if (st == JAM_OK) {
        av->avio_flush(v->fmt->pb);
        if (v->write_errno || fflush(v->fp) != 0 || ferror(v->fp))
            st = fail(v, "write failed", 0);
    }
    if (st != JAM_OK && why)
        snprintf(why, why_len, "%s", jam_video_error(v));
    video_free(v);
    return st;
}
