/*
 * The OpenGL entry points the animation sink uses, loaded from the context's
 * own provider (OSMesaGetProcAddress or eglGetProcAddress), so one renderer
 * serves both backends in one binary (not a public header).
 */
#ifndef JAM_GL_API_H
#define JAM_GL_API_H

#define GL_GLEXT_PROTOTYPES 1
#include <stdbool.h>
#include <GL/gl.h>
#include <GL/glext.h>

#define JAM_GL_FUNCS(X) \
    X(ActiveTexture) \
    X(AttachShader) \
    X(BindBuffer) \
    X(BindTexture) \
    X(BindVertexArray) \
    X(BlendFuncSeparate) \
    X(BufferData) \
    X(CompileShader) \
    X(CreateProgram) \
    X(CreateShader) \
    X(DeleteShader) \
    X(Disable) \
    X(DisableVertexAttribArray) \
    X(DrawArrays) \
    X(DrawArraysInstanced) \
    X(Enable) \
    X(EnableVertexAttribArray) \
    X(Finish) \
    X(GenBuffers) \
    X(GenTextures) \
    X(GenVertexArrays) \
    X(GetError) \
    X(GetProgramInfoLog) \
    X(GetProgramiv) \
    X(GetShaderInfoLog) \
    X(GetShaderiv) \
    X(GetUniformLocation) \
    X(LinkProgram) \
    X(PixelStorei) \
    X(ReadPixels) \
    X(Scissor) \
    X(ShaderSource) \
    X(TexImage2D) \
    X(TexParameteri) \
    X(Uniform1f) \
    X(Uniform1i) \
    X(Uniform2f) \
    X(Uniform3fv) \
    X(Uniform4f) \
    X(Uniform4fv) \
    X(UseProgram) \
    X(VertexAttribDivisor) \
    X(VertexAttribPointer) \
    X(Viewport) \
    X(GenFramebuffers) \
    X(BindFramebuffer) \
    X(GenRenderbuffers) \
    X(BindRenderbuffer) \
    X(RenderbufferStorage) \
    X(FramebufferRenderbuffer) \
    X(CheckFramebufferStatus) \
    /* end */

struct gl_api {
#define X(name) __typeof__(&gl##name) name;
    JAM_GL_FUNCS(X)
#undef X
};

/* Loads every entry point through `lookup`; false if one is missing. */
typedef void (*(*gl_lookup)(const char *name))(void);
bool jam_gl_api_load(struct gl_api *api, gl_lookup lookup);

#endif
