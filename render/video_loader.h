/*
 * FFmpeg's libraries (libavcodec, libavformat, libavutil, libswscale),
 * opened when a video is first written rather than linked: they bring some
 * 90 libraries with them (x264, vpx, dav1d, jxl, highway, ...), which cost
 * every jamscope command ~60 ms before main() and run constructors that
 * valgrind cannot follow.  The headers still give the types; the sonames
 * are the headers' major versions.  Sanitizer builds (JAM_VIDEO_LINKED)
 * link them, as they do OSMesa (gl_loader.c says why).
 */
#ifndef JAM_VIDEO_LOADER_H
#define JAM_VIDEO_LOADER_H

#include <stddef.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>

#define JAM_AV_FUNCS(X) \
    X(avcodec, avcodec_find_encoder_by_name) \
    X(avcodec, avcodec_alloc_context3) \
    X(avcodec, avcodec_open2) \
    X(avcodec, avcodec_parameters_from_context) \
    X(avcodec, avcodec_send_frame) \
    X(avcodec, avcodec_receive_packet) \
    X(avcodec, avcodec_free_context) \
    X(avcodec, av_packet_alloc) \
    X(avcodec, av_packet_free) \
    X(avcodec, av_packet_rescale_ts) \
    X(avformat, avformat_alloc_output_context2) \
    X(avformat, avio_alloc_context) \
    X(avformat, avformat_new_stream) \
    X(avformat, avformat_write_header) \
    X(avformat, av_interleaved_write_frame) \
    X(avformat, av_write_trailer) \
    X(avformat, avio_flush) \
    X(avformat, avio_context_free) \
    X(avformat, avformat_free_context) \
    X(avutil, av_malloc) \
    X(avutil, av_free) \
    X(avutil, av_freep) \
    X(avutil, av_dict_set) \
    X(avutil, av_dict_free) \
    X(avutil, av_frame_alloc) \
    X(avutil, av_frame_free) \
    X(avutil, av_frame_get_buffer) \
    X(avutil, av_frame_make_writable) \
    X(avutil, av_strerror) \
    X(avutil, av_log_set_level) \
    X(swscale, sws_getContext) \
    X(swscale, sws_scale) \
    X(swscale, sws_freeContext) \
    X(swscale, sws_setColorspaceDetails) \
    X(swscale, sws_getCoefficients)

struct av_fns {
#define X(lib, name) __typeof__(&name) name;
    JAM_AV_FUNCS(X)
#undef X
};

/* The process's FFmpeg, loaded once; NULL, with why, if it cannot be. */
const struct av_fns *jam_av_load(char *why, size_t why_len);

#endif
