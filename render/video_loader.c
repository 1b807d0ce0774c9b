/* Opening FFmpeg's libraries on first use (video_loader.h). */
#include <dlfcn.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "video_loader.h"

#define STR_(x) #x
#define STR(x) STR_(x)

static struct av_fns av;
static pthread_once_t once = PTHREAD_ONCE_INIT;
static bool ok;
static char why_loaded[256];

static void load(void)
{
#if JAM_VIDEO_LINKED
#define X(lib, name) av.name = name;
    JAM_AV_FUNCS(X)
#undef X
    ok = true;
#else
    /* Each under the soname its header was written for; never closed. */
    void *avutil = dlopen("libavutil.so." STR(LIBAVUTIL_VERSION_MAJOR), RTLD_NOW | RTLD_LOCAL);
    void *swscale = dlopen("libswscale.so." STR(LIBSWSCALE_VERSION_MAJOR), RTLD_NOW | RTLD_LOCAL);
    void *avcodec = dlopen("libavcodec.so." STR(LIBAVCODEC_VERSION_MAJOR), RTLD_NOW | RTLD_LOCAL);
    void *avformat = dlopen("libavformat.so." STR(LIBAVFORMAT_VERSION_MAJOR),
                            RTLD_NOW | RTLD_LOCAL);
    const char *missing = !avutil ? "libavutil.so." STR(LIBAVUTIL_VERSION_MAJOR)
                          : !swscale ? "libswscale.so." STR(LIBSWSCALE_VERSION_MAJOR)
                          : !avcodec ? "libavcodec.so." STR(LIBAVCODEC_VERSION_MAJOR)
                          : !avformat ? "libavformat.so." STR(LIBAVFORMAT_VERSION_MAJOR) : NULL;
    if (missing) {
        snprintf(why_loaded, sizeof why_loaded, "cannot open %s: %s", missing, dlerror());
        return;
    }
    ok = true;
#define X(lib, name)                                                                    \
    if (ok) {                                                                           \
        void *sym = dlsym(lib, #name);                                                  \
        if (!sym) {                                                                     \
            snprintf(why_loaded, sizeof why_loaded, "lib%s lacks %s", #lib, #name);     \
            ok = false;                                                                 \
        } else {                                                                        \
            memcpy(&av.name, &sym, sizeof sym);                                         \
        }                                                                               \
    }
    JAM_AV_FUNCS(X)
#undef X
#endif
}

const struct av_fns *jam_av_load(char *why, size_t why_len)
{
    pthread_once(&once, load);
    if (!ok && why)
        snprintf(why, why_len, "%s", why_loaded);
    return ok ? &av : NULL;
}
