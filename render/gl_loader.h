/*
 * OSMesa and EGL, opened when an animation first asks for a context rather
 * than linked: libOSMesa brings libLLVM, z3 and ICU with it, and loading
 * them cost every jamscope command ~80 ms before main() (measured:
 * `jamscope --version` 88 ms linked, 6 ms opened on demand), more than a
 * whole 2^20 x 2^15 diagram's stepping.  The headers still give the types.
 */
#ifndef JAM_GL_LOADER_H
#define JAM_GL_LOADER_H

#include <stdbool.h>
#include <stddef.h>

#include <GL/osmesa.h>
#include "jam_config.h"
#if JAM_HAS_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

#define JAM_OSMESA_FUNCS(X) X(CreateContextAttribs) X(MakeCurrent) X(DestroyContext) \
    X(GetProcAddress)

struct osmesa_fns {
    OSMesaContext (*CreateContextAttribs)(const int *, OSMesaContext);
    GLboolean (*MakeCurrent)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
    void (*DestroyContext)(OSMesaContext);
    OSMESAproc (*GetProcAddress)(const char *);
};

/* The process's OSMesa, loaded once; NULL, with why, if it cannot be. */
const struct osmesa_fns *jam_osmesa_load(char *why, size_t why_len);

#if JAM_HAS_EGL
#define JAM_EGL_FUNCS(X) X(GetProcAddress) X(Initialize) X(BindAPI) X(CreateContext) \
    X(MakeCurrent) X(GetError) X(DestroyContext) X(Terminate)

struct egl_fns {
    __eglMustCastToProperFunctionPointerType (*GetProcAddress)(const char *);
    EGLBoolean (*Initialize)(EGLDisplay, EGLint *, EGLint *);
    EGLBoolean (*BindAPI)(EGLenum);
    EGLContext (*CreateContext)(EGLDisplay, EGLConfig, EGLContext, const EGLint *);
    EGLBoolean (*MakeCurrent)(EGLDisplay, EGLSurface, EGLSurface, EGLContext);
    EGLint (*GetError)(void);
    EGLBoolean (*DestroyContext)(EGLDisplay, EGLContext);
    EGLBoolean (*Terminate)(EGLDisplay);
};

const struct egl_fns *jam_egl_load(char *why, size_t why_len);
#endif

#endif
