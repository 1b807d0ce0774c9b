/* Opening OSMesa and EGL on first use (gl_loader.h); in sanitizer builds
 * (JAM_GL_LINKED) they are linked instead: GCC 12's LeakSanitizer crashes
 * at exit ("Tracer caught signal 11") on the threads of a libLLVM opened
 * after start. */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "gl_loader.h"

#if !JAM_GL_LINKED
/* The library under its runtime name (the -dev package's unversioned link
 * may be missing).  Never closed: Mesa's drivers do not survive being
 * unloaded. */
static void *open_library(const char *const *names, char *why, size_t why_len)
{
    void *lib = NULL;
    for (size_t i = 0; names[i] && !lib; i++)
        lib = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
    if (!lib)
        snprintf(why, why_len, "cannot open %s: %s", names[0], dlerror());
    return lib;
}

/* One entry point into *fn (POSIX's way of converting dlsym's pointer). */
static bool entry(void *lib, const char *name, void *fn, const char *lib_name, char *why,
                  size_t why_len)
{
    void *sym = dlsym(lib, name);
    if (!sym)
        snprintf(why, why_len, "%s lacks %s", lib_name, name);
    else
        memcpy(fn, &sym, sizeof sym);
    return sym != NULL;
}
#endif

/* Loaded at most once per process, whichever thread asks first. */
struct once {
    pthread_once_t once;
    bool ok;
    char why[256];
};

static struct osmesa_fns osmesa;
static struct once osmesa_once = { PTHREAD_ONCE_INIT, false, "" };

static void load_osmesa(void)
{
#if JAM_GL_LINKED
#define X(name) osmesa.name = OSMesa##name;
    JAM_OSMESA_FUNCS(X)
#undef X
    osmesa_once.ok = true;
#else
    static const char *const names[] = { "libOSMesa.so.8", "libOSMesa.so", NULL };
    struct once *o = &osmesa_once;
    void *lib = open_library(names, o->why, sizeof o->why);
    o->ok = lib != NULL;
#define X(name) o->ok = o->ok && entry(lib, "OSMesa" #name, &osmesa.name, names[0], o->why, \
                                       sizeof o->why);
    JAM_OSMESA_FUNCS(X)
#undef X
#endif
}

const struct osmesa_fns *jam_osmesa_load(char *why, size_t why_len)
{
    pthread_once(&osmesa_once.once, load_osmesa);
    if (!osmesa_once.ok)
        snprintf(why, why_len, "%s", osmesa_once.why);
    return osmesa_once.ok ? &osmesa : NULL;
}

#if JAM_HAS_EGL
static struct egl_fns egl;
static struct once egl_once = { PTHREAD_ONCE_INIT, false, "" };

static void load_egl(void)
{
#if JAM_GL_LINKED
#define X(name) egl.name = egl##name;
    JAM_EGL_FUNCS(X)
#undef X
    egl_once.ok = true;
#else
    static const char *const names[] = { "libEGL.so.1", "libEGL.so", NULL };
    struct once *o = &egl_once;
    void *lib = open_library(names, o->why, sizeof o->why);
    o->ok = lib != NULL;
#define X(name) o->ok = o->ok && entry(lib, "egl" #name, &egl.name, names[0], o->why, \
                                       sizeof o->why);
    JAM_EGL_FUNCS(X)
#undef X
#endif
}

const struct egl_fns *jam_egl_load(char *why, size_t why_len)
{
    pthread_once(&egl_once.once, load_egl);
    if (!egl_once.ok)
        snprintf(why, why_len, "%s", egl_once.why);
    return egl_once.ok ? &egl : NULL;
}
#endif
