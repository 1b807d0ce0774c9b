/*
 * Road animations with OpenGL 3.3 core in an OSMesa context (Mesa's
 * software rasteriser, no display, no GPU).  Per model step the sink knows
 * every car's move (forward, left, right, or a speedy jump), so it renders
 * `substeps` images easing each car from its site to its target; a car
 * crossing the ring's edge is drawn at x and x - N, the viewport clips.
 * The GLSL lives in shaders/ and is embedded at build time (shaders.c);
 * compile and link logs become the sink's error.  glReadPixels returns
 * rows bottom-up: they are flipped so the first row handed on is the top.
 */
#include "gl_api.h" /* first: it asks for the GL prototypes */
#include "gl_loader.h"
#include <stdbool.h>

#include <cairo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frame_moves.h"
#include "palette.h"
#include "shaders.h"
#include "sink_internal.h"
#include "fonts.h"

struct instance {
    float x, y;        /* cell coordinates */
    float r, g, b;
};

struct gl_sink {
    jam_sink base;
    struct jam_anim_options opt;
    jam_image_fn fn;
    void *ctx;
    const struct osmesa_fns *osmesa;
    OSMesaContext gl;
#if JAM_HAS_EGL
    const struct egl_fns *eglf;
    EGLDisplay dpy;
    EGLContext egl;
#endif
    GLuint fbo, rbo;
    uint8_t *buffer, *flipped;
    GLuint car_prog, road_prog, cap_prog, vao, quad_vbo, inst_vbo, cap_tex;
    size_t sites, rows;
    uint64_t frames, seen;
    /* this step's cars: from, to (cells), colour */
    float *from, *to;
    struct instance *inst; /* the cars' colours, then this image's instances */
    size_t cars, cap;
    float road_px[4];  /* x0, y0, x1, y1 in pixels (GL: y up): the first line */
    float cell_px;
    /* The strip's view: `lines` bands of `per_line` sites, band l at
     * road_px moved down by l * band_step pixels; the sites from `start`. */
    unsigned lines;
    size_t span, per_line;
    float band_step;
    double start;
    bool started;
    float ring[3], ring_lane; /* ring view: centre, outer radius, row width */
    cairo_surface_t *caption;
    unsigned caption_h;
    struct gl_api api;  /* the entry points of this sink's context */
    /* Uniform locations, looked up once when the programs are linked. */
    struct {
        GLint cells, area_px, cell_px, ring_view, ring, lane_px;
    } road_u;
    struct {
        GLint cells, area, car_size, ring_view, viewport, ring, lane_px, car_pixels;
    } car_u;
    struct {
        GLint rect, text;
    } cap_u;
    struct jam_sim_mark marks[JAM_SIM_MARKS]; /* opt.marks, copied */
};

static const float quad[] = { -0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f };

static GLuint compile(struct gl_sink *s, GLenum type, const char *src, const char *name)
{
    GLuint sh = s->api.CreateShader(type);
    s->api.ShaderSource(sh, 1, &src, NULL);
    s->api.CompileShader(sh);
    GLint ok = 0;
    s->api.GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        s->api.GetShaderInfoLog(sh, sizeof log, NULL, log);
        log[strcspn(log, "\n")] = '\0';
        jam_sink_fail(&s->base, JAM_EINVAL, "shader %s: %s", name, log);
        return 0;
    }
    return sh;
}

static GLuint program(struct gl_sink *s, const char *vs, const char *fs, const char *name)
{
    GLuint v = compile(s, GL_VERTEX_SHADER, vs, name), f = compile(s, GL_FRAGMENT_SHADER, fs, name);
    if (!v || !f)
        return 0;
    GLuint p = s->api.CreateProgram();
    s->api.AttachShader(p, v);
    s->api.AttachShader(p, f);
    s->api.LinkProgram(p);
    s->api.DeleteShader(v);
    s->api.DeleteShader(f);
    GLint ok = 0;
    s->api.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        s->api.GetProgramInfoLog(p, sizeof log, NULL, log);
        log[strcspn(log, "\n")] = '\0';
        jam_sink_fail(&s->base, JAM_EINVAL, "shader program %s: %s", name, log);
        return 0;
    }
    return p;
}

static void find_uniforms(struct gl_sink *s)
{
#define ROAD(name) s->road_u.name = s->api.GetUniformLocation(s->road_prog, #name)
#define CAR(name) s->car_u.name = s->api.GetUniformLocation(s->car_prog, #name)
#define CAP(name) s->cap_u.name = s->api.GetUniformLocation(s->cap_prog, #name)
    ROAD(cells), ROAD(area_px), ROAD(cell_px), ROAD(ring_view), ROAD(ring), ROAD(lane_px);
    CAR(cells), CAR(area), CAR(car_size), CAR(ring_view), CAR(viewport), CAR(ring),
        CAR(lane_px), CAR(car_pixels);
    CAP(rect), CAP(text);
#undef ROAD
#undef CAR
#undef CAP
}

static enum jam_status gl_begin(jam_sink *base, const struct jam_sink_info *info)
{
    struct gl_sink *s = (struct gl_sink *)base;
    const unsigned w = s->opt.width, h = s->opt.height;
    s->sites = info->sites;
    s->rows = info->rows ? info->rows : 1;
    s->frames = info->frames;
    s->buffer = malloc((size_t)w * h * 4);
    s->flipped = malloc((size_t)w * h * 4);
    if (!s->buffer || !s->flipped)
        return jam_sink_fail(base, JAM_ENOMEM, "out of memory for the frames");
    bool loaded;
    if (s->opt.backend == JAM_GL_EGL) {
#if JAM_HAS_EGL
        char why[300];
        const struct egl_fns *egl = s->eglf = jam_egl_load(why, sizeof why);
        if (!egl)
            return jam_sink_fail(base, JAM_EINVAL, "EGL: %s", why);
        /* Mesa's surfaceless platform: no display, no window, an FBO. */
        PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
            (PFNEGLGETPLATFORMDISPLAYEXTPROC)egl->GetProcAddress("eglGetPlatformDisplayEXT");
        s->dpy = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                           NULL)
                             : EGL_NO_DISPLAY;
        if (s->dpy == EGL_NO_DISPLAY || !egl->Initialize(s->dpy, NULL, NULL))
            return jam_sink_fail(base, JAM_EINVAL, "EGL: no surfaceless display");
        static const EGLint cattrs[] = { EGL_CONTEXT_MAJOR_VERSION, 3,
                                         EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
        egl->BindAPI(EGL_OPENGL_API);
        s->egl = egl->CreateContext(s->dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, cattrs);
        if (s->egl == EGL_NO_CONTEXT ||
            !egl->MakeCurrent(s->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, s->egl))
            return jam_sink_fail(base, JAM_EINVAL, "EGL gave no OpenGL 3.3 core context "
                                 "(error 0x%x)", egl->GetError());
        loaded = jam_gl_api_load(&s->api, (gl_lookup)egl->GetProcAddress);
#else
        return jam_sink_fail(base, JAM_EINVAL, "this jamscope was built without EGL");
#endif
    } else {
        static const int attrs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                                     OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                     OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                     OSMESA_CONTEXT_MINOR_VERSION, 3, 0 };
        char why[300];
        const struct osmesa_fns *osm = s->osmesa = jam_osmesa_load(why, sizeof why);
        if (!osm)
            return jam_sink_fail(base, JAM_EINVAL, "OSMesa: %s", why);
        s->gl = osm->CreateContextAttribs(attrs, NULL);
        if (!s->gl)
            return jam_sink_fail(base, JAM_EINVAL, "OSMesa gave no OpenGL 3.3 core context");
        if (!osm->MakeCurrent(s->gl, s->buffer, GL_UNSIGNED_BYTE, (GLsizei)w, (GLsizei)h))
            return jam_sink_fail(base, JAM_ENOMEM, "cannot make the OSMesa context current");
        loaded = jam_gl_api_load(&s->api, (gl_lookup)osm->GetProcAddress);
    }
    if (!loaded)
        return jam_sink_fail(base, JAM_EINVAL, "the OpenGL context lacks 3.3 entry points");
    /* Both backends draw into the same kind of framebuffer object. */
    s->api.GenFramebuffers(1, &s->fbo);
    s->api.BindFramebuffer(GL_FRAMEBUFFER, s->fbo);
    s->api.GenRenderbuffers(1, &s->rbo);
    s->api.BindRenderbuffer(GL_RENDERBUFFER, s->rbo);
    s->api.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, (GLsizei)w, (GLsizei)h);
    s->api.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->rbo);
    if (s->api.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return jam_sink_fail(base, JAM_EINVAL, "OpenGL: the framebuffer is incomplete");
    s->car_prog = program(s, jam_shader_car_vert, jam_shader_car_frag, "car");
    s->road_prog = program(s, jam_shader_road_vert, jam_shader_road_frag, "road");
    s->cap_prog = program(s, jam_shader_caption_vert, jam_shader_caption_frag, "caption");
    if (s->car_prog && s->road_prog && s->cap_prog)
        find_uniforms(s);
    if (!s->car_prog || !s->road_prog || !s->cap_prog)
        return base->status;

    /* Layout: the caption band on top, the road centred below it: `lines`
     * bands of the span's sites, a third of a band apart.  Rows about a
     * car and a half wide, so cars keep a car's proportions. */
    s->caption_h = h / 10 < 18 ? 18 : h / 10;
    s->span = s->opt.span && s->opt.span < s->sites ? (size_t)s->opt.span : s->sites;
    s->lines = s->opt.ring_view || !s->opt.lines ? 1 : s->opt.lines;
    if (s->lines > s->span)
        s->lines = (unsigned)s->span;
    s->per_line = (s->span + s->lines - 1) / s->lines;
    float margin = 8, avail_h = (float)(h - s->caption_h) - 2 * margin;
    s->cell_px = ((float)w - 2 * margin) / (float)s->per_line;
    float lane = s->cell_px * 0.9f < 8 ? 8 : s->cell_px * 0.9f;
    float bands = (float)s->lines * (float)s->rows + (float)(s->lines - 1) * 0.6f;
    if (lane * bands > avail_h)
        lane = avail_h / bands;
    float road_h = lane * (float)s->rows;
    s->band_step = road_h + 0.6f * lane;
    float total = road_h + s->band_step * (float)(s->lines - 1);
    /* GL's y grows upwards: the first line is the top one. */
    float y0 = ((float)(h - s->caption_h) + total) / 2 - road_h;
    s->road_px[0] = margin;
    s->road_px[1] = y0;
    s->road_px[2] = (float)w - margin;
    s->road_px[3] = y0 + road_h;
    /* The ring view: the annulus fills the frame below the caption. */
    float below = (float)(h - s->caption_h);
    s->ring[0] = (float)w / 2;
    s->ring[1] = below / 2;
    s->ring[2] = (below < (float)w ? below : (float)w) / 2 - margin;
    /* Rows about as wide as a car is long, within a third of the radius. */
    float arc = 6.2831853f * s->ring[2] / (float)s->sites;
    s->ring_lane = s->ring[2] * 0.3f / (float)s->rows;
    if (s->ring_lane > (arc > 6 ? arc : 6))
        s->ring_lane = arc > 6 ? arc : 6;

    s->api.GenVertexArrays(1, &s->vao);
    s->api.BindVertexArray(s->vao);
    s->api.GenBuffers(1, &s->quad_vbo);
    s->api.BindBuffer(GL_ARRAY_BUFFER, s->quad_vbo);
    s->api.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    s->api.GenBuffers(1, &s->inst_vbo);
    s->api.GenTextures(1, &s->cap_tex);
    s->caption = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, (int)w, (int)s->caption_h);
    if (s->api.GetError() != GL_NO_ERROR)
        return jam_sink_fail(base, JAM_EINVAL, "OpenGL failed while setting up");
    return JAM_OK;
}

static void set_caption(struct gl_sink *s, uint64_t t, double rho, double v)
{
    cairo_t *cr = cairo_create(s->caption);
    cairo_set_source_rgb(cr, 0.12, 0.12, 0.14);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    jam_fonts_settle();
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, s->caption_h * 0.55);
    char text[200], view[64] = "";
    if (s->span < s->sites) {
        long long a = (long long)floor(s->start);
        snprintf(view, sizeof view, "    sites %lld..%lld of %zu", a,
                 (long long)((a + (long long)s->span - 1) % (long long)s->sites), s->sites);
    }
    snprintf(text, sizeof text, "%s    t = %llu    \xcf\x81 = %.3f    v = %.3f%s",
             s->opt.title ? s->opt.title : "", (unsigned long long)t, rho, v, view);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text, &e);
    if (e.x_advance > s->opt.width - 20.0) /* narrow frames: smaller text */
        cairo_set_font_size(cr, s->caption_h * 0.55 * (s->opt.width - 20.0) / e.x_advance);
    cairo_move_to(cr, 10, s->caption_h * 0.72);
    cairo_show_text(cr, text);
    cairo_destroy(cr);
    cairo_surface_flush(s->caption);
    s->api.BindTexture(GL_TEXTURE_2D, s->cap_tex);
    s->api.PixelStorei(GL_UNPACK_ROW_LENGTH, cairo_image_surface_get_stride(s->caption) / 4);
    s->api.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, (GLsizei)s->opt.width, (GLsizei)s->caption_h, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, cairo_image_surface_get_data(s->caption));
    s->api.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    s->api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    s->api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static bool add_car(struct gl_sink *s, float x, float y, float tx, float ty, struct rgb c)
{
    if (s->cars == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 1024;
        float *f = realloc(s->from, cap * 2 * sizeof *f), *t = NULL;
        if (f)
            s->from = f;
        t = f ? realloc(s->to, cap * 2 * sizeof *t) : NULL;
        if (t)
            s->to = t;
        struct instance *in = t ? realloc(s->inst, cap * 3 * sizeof *in) : NULL;
        if (!in)
            return false;
        s->inst = in;
        s->cap = cap;
    }
    s->from[2 * s->cars] = x;
    s->from[2 * s->cars + 1] = y;
    s->to[2 * s->cars] = tx;
    s->to[2 * s->cars + 1] = ty;
    s->inst[s->cars] = (struct instance){ 0, 0, c.r / 255.0f, c.g / 255.0f, c.b / 255.0f };
    s->cars++;
    return true;
}

/* The pixel rectangle of line l (GL's y up: line 0 on top). */
static void line_rect(const struct gl_sink *s, unsigned l, float band[4])
{
    band[0] = s->road_px[0];
    band[1] = s->road_px[1] - s->band_step * (float)l;
    band[2] = s->road_px[2];
    band[3] = s->road_px[3] - s->band_step * (float)l;
}

/* The instance buffer as the car program reads it: the cell and the
 * colour of each instance, one an instance. */
static void bind_instances(struct gl_sink *s)
{
    s->api.BindBuffer(GL_ARRAY_BUFFER, s->inst_vbo);
    s->api.EnableVertexAttribArray(1);
    s->api.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(struct instance), NULL);
    s->api.VertexAttribDivisor(1, 1);
    s->api.EnableVertexAttribArray(2);
    s->api.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(struct instance),
                               (void *)(2 * sizeof(float)));
    s->api.VertexAttribDivisor(2, 1);
}

/* The marks under the strip, each line's share of them: a bar a cell
 * long per site, a little below the road (row 0 is its bottom), drawn
 * with the car program as one long rounded rectangle. */
static void draw_marks(struct gl_sink *s, unsigned w, unsigned h)
{
    if (s->opt.ring_view || !s->opt.mark_count)
        return;
    const float n = (float)s->sites, lane_px = (s->road_px[3] - s->road_px[1]) / (float)s->rows;
    const float thick = lane_px * 0.3f < 3 ? 3 : lane_px * 0.3f;
    const float y = -0.5f - (2.0f + thick / 2) / lane_px;
    s->api.Uniform2f(s->car_u.cells, (float)s->per_line, (float)s->rows);
    s->api.Uniform1i(s->car_u.ring_view, 0);
    for (size_t i = 0; i < s->opt.mark_count; i++) {
        const struct jam_sim_mark *m = &s->marks[i];
        const bool ramp = m->kind == JAM_MARK_RAMP;
        float ra = fmodf(fmodf((float)m->first - (float)s->start, n) + n, n);
        float rb = ra + (float)(m->last - m->first) + 1;
        for (unsigned l = 0; l < s->lines; l++) {
            float first = (float)l * (float)s->per_line;
            float lo = ra > first ? ra : first, hi = rb;
            hi = hi < first + (float)s->per_line ? hi : first + (float)s->per_line;
            hi = hi < (float)s->span ? hi : (float)s->span;
            if (!(lo < hi))
                continue;
            float len = hi - lo, band[4];
            line_rect(s, l, band);
            float ndc[4] = { band[0] / (float)w * 2 - 1, band[1] / (float)h * 2 - 1,
                             band[2] / (float)w * 2 - 1, band[3] / (float)h * 2 - 1 };
            s->api.Uniform4fv(s->car_u.area, 1, ndc);
            s->api.Uniform2f(s->car_u.car_size, len - 0.1f, thick / lane_px);
            s->api.Uniform2f(s->car_u.car_pixels, (len - 0.1f) * s->cell_px, thick);
            /* Amber for a ramp (the row-changing cars' colour), Okabe and
             * Ito's reddish purple for a bottleneck: apart from the cars'
             * blue and red and from the asphalt. */
            struct instance bar = { (lo + hi) / 2 - first - 0.5f, y, ramp ? 1.0f : 0.8f,
                                    ramp ? 0.75f : 0.475f, ramp ? 0.0f : 0.655f };
            s->api.BindBuffer(GL_ARRAY_BUFFER, s->inst_vbo);
            s->api.BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)sizeof bar, &bar, GL_STREAM_DRAW);
            bind_instances(s);
            s->api.BindBuffer(GL_ARRAY_BUFFER, s->quad_vbo);
            s->api.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, NULL);
            s->api.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, 1);
        }
    }
    s->api.DisableVertexAttribArray(1);
    s->api.DisableVertexAttribArray(2);
}

static enum jam_status render(struct gl_sink *s, float a)
{
    const unsigned w = s->opt.width, h = s->opt.height;
    s->api.Viewport(0, 0, (GLsizei)w, (GLsizei)h);
    s->api.Disable(GL_BLEND);
    s->api.UseProgram(s->road_prog);
    s->api.Uniform2f(s->road_u.cells, (float)(s->opt.ring_view ? s->sites : s->per_line),
                     (float)s->rows);
    s->api.Uniform1f(s->road_u.cell_px, s->cell_px);
    s->api.Uniform1i(s->road_u.ring_view, s->opt.ring_view);
    s->api.Uniform3fv(s->road_u.ring, 1, s->ring);
    s->api.Uniform1f(s->road_u.lane_px, s->ring_lane);
    s->api.BindVertexArray(s->vao);
    s->api.BindBuffer(GL_ARRAY_BUFFER, s->quad_vbo);
    s->api.EnableVertexAttribArray(0);
    s->api.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, NULL);
    s->api.VertexAttribDivisor(0, 0);
    s->api.DisableVertexAttribArray(1);
    s->api.DisableVertexAttribArray(2);
    /* One road a line: the paper's colour fills the rest. */
    for (unsigned l = 0; l < s->lines; l++) {
        float band[4];
        line_rect(s, l, band);
        s->api.Uniform4fv(s->road_u.area_px, 1, band);
        if (l > 0) {
            s->api.Enable(GL_SCISSOR_TEST);
            s->api.Scissor(0, (GLint)(band[1] - 3), (GLsizei)w,
                           (GLsizei)(band[3] - band[1] + 6));
        }
        s->api.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        s->api.Disable(GL_SCISSOR_TEST);
    }

    s->api.Enable(GL_BLEND);
    /* Colour blends over the road; the frame stays opaque. */
    s->api.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    s->api.UseProgram(s->car_prog);
    const float n = (float)s->sites;
    float lane_px = (s->road_px[3] - s->road_px[1]) / (float)s->rows;
    /* A car 0.82 of a cell long and at most 0.45 of that wide (a car's
     * proportions), in a row a little narrower than a cell is long. */
    float wide = 0.82f * 0.45f * s->cell_px / lane_px;
    wide = wide < 0.62f ? wide : 0.62f;
    s->api.Uniform2f(s->car_u.cells, s->opt.ring_view ? n : (float)s->per_line, (float)s->rows);
    s->api.Uniform2f(s->car_u.car_size, 0.82f, s->opt.ring_view ? 0.62f : wide);
    s->api.Uniform1i(s->car_u.ring_view, s->opt.ring_view);
    s->api.Uniform2f(s->car_u.viewport, (float)w, (float)h);
    s->api.Uniform3fv(s->car_u.ring, 1, s->ring);
    s->api.Uniform1f(s->car_u.lane_px, s->ring_lane);
    draw_marks(s, w, h);
    s->api.Uniform2f(s->car_u.cells, s->opt.ring_view ? n : (float)s->per_line, (float)s->rows);
    s->api.Uniform2f(s->car_u.car_size, 0.82f, s->opt.ring_view ? 0.62f : wide);
    if (s->opt.ring_view) {
        /* Cars as long as their arc at the annulus' middle, as wide as a
         * row allows. */
        float mid = s->ring[2] - s->ring_lane * (float)s->rows / 2;
        s->api.Uniform2f(s->car_u.car_pixels,
                    6.2831853f * mid / n * 0.82f, s->ring_lane * 0.62f);
    } else {
        s->api.Uniform2f(s->car_u.car_pixels, s->cell_px * 0.82f, lane_px * wide);
    }
    /* Cars eased from site to target (smoothstep), each line the cars of
     * its stretch of the view: a car across a line's end is drawn at both
     * ends, clipped to each. */
    float e = a * a * (3 - 2 * a);
    for (unsigned l = 0; l < s->lines; l++) {
        size_t count = 0;
        const float first = (float)l * (float)s->per_line;
        for (size_t i = 0; i < s->cars; i++) {
            float x = s->from[2 * i] + (s->to[2 * i] - s->from[2 * i]) * e;
            float y = s->from[2 * i + 1] + (s->to[2 * i + 1] - s->from[2 * i + 1]) * e;
            float rel = fmodf(fmodf(x - (float)s->start, n) + n, n);
            struct instance c = s->inst[i];
            c.y = y;
            if (s->opt.ring_view) {
                c.x = rel;
                s->inst[s->cars + count++] = c;
                continue;
            }
            /* The car, and its copy a ring's length back (the wrap). */
            for (int copy = 0; copy < 2; copy++) {
                float xl = rel - (copy ? n : 0) - first;
                if (xl > -1 && xl < (float)s->per_line &&
                    (l + 1 < s->lines || rel - (copy ? n : 0) < (float)s->span))
                    c.x = xl, s->inst[s->cars + count++] = c;
            }
        }
        float band[4];
        line_rect(s, l, band);
        float ndc[4] = { band[0] / (float)w * 2 - 1, band[1] / (float)h * 2 - 1,
                         band[2] / (float)w * 2 - 1, band[3] / (float)h * 2 - 1 };
        s->api.Uniform4fv(s->car_u.area, 1, ndc);
        if (s->lines > 1 || s->span < s->sites) {
            s->api.Enable(GL_SCISSOR_TEST);
            s->api.Scissor((GLint)band[0], (GLint)band[1] - 2, (GLsizei)(band[2] - band[0]),
                           (GLsizei)(band[3] - band[1]) + 4);
        }
        s->api.BindBuffer(GL_ARRAY_BUFFER, s->inst_vbo);
        s->api.BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(count * sizeof(struct instance)),
                          s->inst + s->cars, GL_STREAM_DRAW);
        bind_instances(s);
        s->api.BindBuffer(GL_ARRAY_BUFFER, s->quad_vbo);
        s->api.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, NULL);
        s->api.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, (GLsizei)count);
        s->api.DisableVertexAttribArray(1);
        s->api.DisableVertexAttribArray(2);
        s->api.Disable(GL_SCISSOR_TEST);
    }

    /* The caption band on top. */
    s->api.UseProgram(s->cap_prog);
    float top = 1 - (float)s->caption_h / (float)h * 2;
    s->api.Uniform4f(s->cap_u.rect, -1, top, 1, 1);
    s->api.Uniform1i(s->cap_u.text, 0);
    s->api.ActiveTexture(GL_TEXTURE0);
    s->api.BindTexture(GL_TEXTURE_2D, s->cap_tex);
    s->api.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    s->api.Finish();
    s->api.ReadPixels(0, 0, (GLsizei)w, (GLsizei)h, GL_RGBA, GL_UNSIGNED_BYTE, s->buffer);
    if (s->api.GetError() != GL_NO_ERROR)
        return jam_sink_fail(&s->base, JAM_EINVAL, "OpenGL failed while drawing");
    if (s->opt.bottom_up)
        return s->fn(s->ctx, s->buffer, w, h);
    for (unsigned y = 0; y < h; y++) /* bottom-up to top-down */
        memcpy(s->flipped + (size_t)y * w * 4, s->buffer + (size_t)(h - 1 - y) * w * 4,
               (size_t)w * 4);
    return s->fn(s->ctx, s->flipped, w, h);
}

/* The middle of the longest run of occupied sites of row 0 (round the
 * ring), or -1 on an empty or full row. */
static double longest_jam(const struct jam_frame *f, size_t n)
{
    size_t best = 0, best_end = 0, run = 0, first_run = 0;
    bool all = true;
    for (size_t x = 0; x < n; x++) {
        if (frame_bit(f->occupied, x)) {
            run++;
        } else {
            all = false;
            if (run == x)
                first_run = run; /* the run that starts at site 0 */
            run = 0;
        }
        if (run > best) {
            best = run;
            best_end = x;
        }
    }
    if (all || best == 0)
        return -1;
    if (run && run + first_run > best) /* the last run goes on round the wrap */
        return fmod((double)(n - run) + (double)(run + first_run) / 2, (double)n);
    return (double)best_end - (double)(best - 1) / 2;
}

/* Where the view starts: fixed at site 0, or round what it follows,
 * eased a quarter of the way each step so the picture does not jump. */
static void follow(struct gl_sink *s, const struct jam_frame *f)
{
    const double n = (double)s->sites, half = (double)s->span / 2;
    double centre = -1;
    if (s->opt.follow == JAM_FOLLOW_TRACER && f->tracer_count)
        centre = (double)f->tracers[0].y + 0.5;
    else if (s->opt.follow == JAM_FOLLOW_JAM)
        centre = longest_jam(f, s->sites) + 0.5;
    if (centre < 0)
        return;
    double target = fmod(centre - half + n, n);
    if (!s->started) {
        s->start = target;
        s->started = true;
        return;
    }
    double d = fmod(target - s->start + 1.5 * n, n) - n / 2; /* the short way round */
    s->start = fmod(s->start + (s->opt.follow == JAM_FOLLOW_TRACER ? d : d / 4) + n, n);
}

static enum jam_status gl_frame(jam_sink *base, const struct jam_frame *f)
{
    struct gl_sink *s = (struct gl_sink *)base;
    const size_t n = s->sites;
    bool last = s->seen + 1 == s->frames;
    bool road = f->rows > 1 || f->left;
    const struct style_palette *flow = jam_palette_of(JAM_STYLE_FLOW);
    s->cars = 0;
    uint64_t m = 0;
    size_t rank = 0; /* of the particle in row 0 */
    for (size_t y = 0; y < s->rows; y++) {
        const uint64_t *occ = f->occupied + y * f->stride;
        const uint64_t *mov = f->moving ? f->moving + y * f->stride : NULL;
        const uint64_t *lf = f->left ? f->left + y * f->stride : NULL;
        const uint64_t *rt = f->right ? f->right + y * f->stride : NULL;
        for (size_t x = 0; x < n; x++) {
            if (!frame_bit(occ, x))
                continue;
            m++;
            size_t k = rank++;
            float tx = (float)x, ty = (float)y;
            struct rgb c = flow->colours[flow->entry[CELL_BLOCKED]];
            if (frame_bit(lf, x) || frame_bit(rt, x)) {
                ty += frame_bit(lf, x) ? 1 : -1;
                c = jam_lane_change_colour;
            } else if (frame_bit(mov, x)) {
                c = flow->colours[flow->entry[CELL_MOVING]];
                tx += road ? 1.0f : (float)jam_frame_particle_move(f, x, k);
            }
            if (last)
                tx = (float)x, ty = (float)y;
            if (!add_car(s, (float)x, (float)y, tx, ty, c))
                return jam_sink_fail(base, JAM_ENOMEM, "out of memory");
        }
    }
    for (size_t i = 0; i < f->tracer_count; i++) {
        const struct jam_frame_tracer *tr = &f->tracers[i];
        float x = (float)tr->y, to = last ? x : x + (float)tr->jump;
        if (!add_car(s, x, -0.0f, to, 0.0f, jam_tracer_colours[i % TRACER_COLOURS]))
            return jam_sink_fail(base, JAM_ENOMEM, "out of memory");
    }
    follow(s, f);
    set_caption(s, f->t, (double)m / ((double)n * (double)s->rows), jam_frame_velocity(f));
    unsigned images = last ? 1 : s->opt.substeps;
    for (unsigned k = 0; k < images; k++) {
        enum jam_status st = render(s, (float)k / (float)images);
        if (st != JAM_OK)
            return st;
    }
    s->seen++;
    return JAM_OK;
}

static enum jam_status gl_end(jam_sink *base)
{
    struct gl_sink *s = (struct gl_sink *)base;
    return s->seen == s->frames ? JAM_OK
                                : jam_sink_fail(base, JAM_EINVAL, "fewer frames than announced");
}

static void gl_destroy(jam_sink *base)
{
    struct gl_sink *s = (struct gl_sink *)base;
    if (s->gl)
        s->osmesa->DestroyContext(s->gl);
#if JAM_HAS_EGL
    if (s->egl) {
        s->eglf->MakeCurrent(s->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        s->eglf->DestroyContext(s->dpy, s->egl);
    }
    if (s->dpy)
        s->eglf->Terminate(s->dpy);
#endif
    if (s->caption)
        cairo_surface_destroy(s->caption);
    free(s->buffer);
    free(s->flipped);
    free(s->from);
    free(s->to);
    free(s->inst);
    free(s);
}

static const struct jam_sink_impl gl_impl = {
    .begin = gl_begin,
    .frame = gl_frame,
    .end = gl_end,
    .destroy = gl_destroy,
};

enum jam_status jam_gl_sink_create(const struct jam_anim_options *options, jam_image_fn fn,
                                   void *ctx, jam_sink **sink)
{
    struct gl_sink *s = calloc(1, sizeof *s);
    *sink = s ? &s->base : NULL;
    if (!s)
        return JAM_ENOMEM;
    s->base.impl = &gl_impl;
    s->base.uses_moves = true;
    s->opt = *options;
    s->opt.mark_count = options->mark_count < JAM_SIM_MARKS ? options->mark_count
                                                            : JAM_SIM_MARKS;
    if (s->opt.mark_count)
        memcpy(s->marks, options->marks, s->opt.mark_count * sizeof *s->marks);
    s->opt.marks = s->marks;
    if (s->opt.substeps == 0)
        s->opt.substeps = 1;
    s->fn = fn;
    s->ctx = ctx;
    return JAM_OK;
}
