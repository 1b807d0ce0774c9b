/*
 * Diagrams out of a Sim: the exact cells or area-averaged densities as
 * numpy arrays, and files through the library's sinks (PNG, figures,
 * GIF animations).  The frames stream: one step at a time, with the GIL
 * released and Ctrl-C polled between steps.
 */
#include <errno.h>
#include <string.h>
#include <unistd.h>

#include "ext.h"

static void sim_why(const jam_sim *sim, char *why, size_t len)
{
    const struct jam_sim_error *e = jam_sim_error(sim);
    snprintf(why, len, "%s: %s", e->field && e->field[0] ? e->field : "simulation", e->why);
}

/* False (ValueError set) when `steps` more would take the line past the
 * horizon it was made for. */
static bool room_for(SimObject *self, uint64_t steps)
{
    if (!self->line || jam_sim_time(self->sim) + steps <= self->horizon)
        return true;
    PyErr_Format(PyExc_ValueError, "steps: the line was made for %llu steps (horizon=); it is "
                 "at t = %llu", (unsigned long long)self->horizon,
                 (unsigned long long)jam_sim_time(self->sim));
    return false;
}

/* Frames t..t+steps of the Sim into a sink (begin to end).  On failure
 * why[] says what went wrong; an interrupt leaves g->interrupted. */
static enum jam_status stream(SimObject *self, uint64_t steps, jam_sink *sink,
                              struct ext_nogil *g, char *why, size_t why_len)
{
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = self->threads;
    opt.progress = ext_poll_progress;
    opt.ctx = g;
    enum jam_run_part failed;
    enum jam_status st = jam_sim_run(self->sim, steps, sink, &opt, &failed);
    if (failed == JAM_RUN_SIM)
        sim_why(self->sim, why, why_len);
    else if (failed == JAM_RUN_SINK)
        snprintf(why, why_len, "%s", jam_sink_error(sink));
    return st;
}

/* The exact cells: each frame's bit rows unpacked into its array row. */
static enum jam_status cells(SimObject *self, uint64_t steps, uint8_t *out,
                             struct ext_nogil *g, char *why, size_t why_len)
{
    jam_sim *sim = self->sim;
    size_t n = jam_sim_sites(sim), k = jam_sim_rows(sim);
    for (uint64_t t = 0;; t++) {
        if (ext_poll(g))
            return JAM_EINVAL;
        struct jam_frame f;
        enum jam_status st = jam_sim_frame(sim, 0, &f);
        if (st == JAM_OK)
            for (size_t y = 0; y < k; y++)
                ext_unpack(f.occupied + y * f.stride, n, out + (t * k + y) * n);
        if (st == JAM_OK && t < steps)
            st = jam_sim_step(sim, 1);
        if (st != JAM_OK) {
            sim_why(sim, why, why_len);
            return st;
        }
        if (t == steps)
            return JAM_OK;
    }
}

struct density_rows {
    double *out;
    size_t row;
};

static enum jam_status take_row(void *ctx, const double *row, size_t count)
{
    struct density_rows *d = ctx;
    memcpy(d->out + d->row++ * count, row, count * sizeof *row);
    return JAM_OK;
}

/* Ends a call that released the GIL: the exception for its outcome. */
static PyObject *finish(SimObject *self, struct ext_nogil *g, enum jam_status st,
                        const char *why, PyObject *result)
{
    ext_reacquire(g);
    ext_sim_unclaim(self);
    if (g->interrupted || st != JAM_OK) {
        Py_XDECREF(result);
        return g->interrupted ? NULL : ext_fail(st, why);
    }
    return result;
}

PyObject *ext_sim_diagram(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "steps", "width", "height", NULL };
    struct ext_u64 steps_arg = { "steps", 0, EXT_STEPS_MAX, 0, false };
    PyObject *w_obj = NULL, *h_obj = NULL;
    uint64_t width, height;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O&|OO", kwlist, ext_to_u64, &steps_arg, &w_obj,
                                     &h_obj) ||
        !ext_size(w_obj, "width", "expected a positive number of pixels", EXT_SIDE_MAX,
                  &width) ||
        !ext_size(h_obj, "height", "expected a positive number of pixels", EXT_SIDE_MAX,
                  &height))
        return NULL;
    uint64_t steps = steps_arg.v;
    if (!self->sim)
        return ext_fail(JAM_EINVAL, "this Sim was not made");
    /* Claimed before anything of it is read, so no other thread steps it
     * between the sizes and the frames. */
    if (!ext_sim_claim(self))
        return NULL;
    if (!room_for(self, steps)) {
        ext_sim_unclaim(self);
        return NULL;
    }
    size_t n = jam_sim_sites(self->sim), k = jam_sim_rows(self->sim);
    bool road = jam_sim_is_road(self->sim), exact = !width && !height;
    uint64_t nrows = steps + 1, ncols = n;
    if (!exact) {
        /* The pixels save_diagram (and the CLI's --width/--height) would
         * draw, so the array and the image are one rule: the cells at the
         * largest integer scale that fits, or area-averaged into exactly
         * the size (a missing side following the aspect).  A road's width
         * is its image's, the panels and the rules between them. */
        struct jam_diagram_options fit;
        jam_diagram_options_defaults(&fit);
        fit.width = width;
        fit.height = height;
        uint64_t total, panel;
        unsigned scale;
        char why[300];
        if (jam_diagram_geometry(&fit, n, road ? k : 1, steps + 1, &total, &panel, &nrows,
                                 &scale, why, sizeof why) != JAM_OK) {
            ext_sim_unclaim(self);
            PyErr_Format(PyExc_ValueError, "steps, width, height: %s", why);
            return NULL;
        }
        ncols = panel;
    }
    /* At most half the machine: numpy's allocation is overcommitted, and
     * filling it past the memory would end in the OOM killer. */
    double bytes = (double)nrows * (double)k * (double)ncols * (exact ? 1 : 8);
    uint64_t have = jam_physical_memory();
    if (bytes > (have ? (double)have / 2 : 1e15)) {
        ext_sim_unclaim(self);
        char why[200];
        snprintf(why, sizeof why, "steps, width, height: the array would take %.0f MiB, more "
                 "than half this machine's %llu MiB; give a smaller width and height (or "
                 "fewer steps)", bytes / 1048576, (unsigned long long)(have >> 20));
        PyErr_SetString(PyExc_ValueError, why);
        return NULL;
    }
    npy_intp dims[3] = { (npy_intp)nrows, (npy_intp)(road ? k : ncols), (npy_intp)ncols };
    PyObject *a = PyArray_SimpleNew(road ? 3 : 2, dims, exact ? NPY_UINT8 : NPY_FLOAT64);
    if (!a) {
        ext_sim_unclaim(self);
        return NULL;
    }
    char why[400] = "";
    enum jam_status st;
    struct ext_nogil g;
    jam_sink *sink = NULL;
    struct density_rows rows = { .out = PyArray_DATA((PyArrayObject *)a) };
    ext_release(&g);
    if (exact) {
        st = cells(self, steps, PyArray_DATA((PyArrayObject *)a), &g, why, sizeof why);
    } else {
        st = jam_density_sink_create(ncols, nrows, take_row, &rows, &sink);
        if (st == JAM_OK)
            st = stream(self, steps, sink, &g, why, sizeof why);
        jam_sink_destroy(sink);
    }
    return finish(self, &g, st, why, a);
}

/* ---- files through the sinks ---- */

PyObject *ext_sim_save_diagram(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "fd", "steps", "format", "axes", "style", "width", "height",
                              "scale", "grid", "window", "worldlines", "title", "text", NULL };
    int fd, axes = 0, grid = 0, worldlines = 0;
    struct ext_u64 steps_arg = { "steps", 0, EXT_STEPS_MAX, 0, false },
                   width_arg = { "width", 0, EXT_SIDE_MAX, 0, false },
                   height_arg = { "height", 0, EXT_SIDE_MAX, 0, false },
                   scale_arg = { "scale", 0, 4096, 0, false },
                   window_arg = { "window", 0, 1u << 20, 4, false };
    const char *format = "png", *style = "paper", *title = NULL;
    PyObject *text = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "iO&|$sps" "O&O&O&pO&pzO", kwlist, &fd,
                                     ext_to_u64, &steps_arg, &format, &axes, &style, ext_to_u64,
                                     &width_arg, ext_to_u64, &height_arg, ext_to_u64, &scale_arg,
                                     &grid, ext_to_u64, &window_arg, &worldlines, &title, &text))
        return NULL;
    uint64_t steps = steps_arg.v, width = width_arg.v, height = height_arg.v;
    unsigned scale = (unsigned)scale_arg.v, window = (unsigned)window_arg.v;
    struct jam_diagram_options opt;
    jam_diagram_options_defaults(&opt);
    if (jam_style_from_name(style, &opt.style) != JAM_OK) {
        PyErr_Format(PyExc_ValueError, "style: unknown style '%s' (expected paper, flow, holes "
                     "or density)", style);
        return NULL;
    }
    if (!self->sim)
        return ext_fail(JAM_EINVAL, "this Sim was not made");
    opt.width = width;
    opt.height = height;
    opt.scale = scale;
    opt.grid = grid;
    opt.window = window ? window : 1;
    opt.worldlines = worldlines;
    opt.first_site = self->first; /* the axes count the line's sites */
    enum jam_figure_format ff;
    if (!ext_figure_format(format, &ff))
        return NULL;
    if (ff != JAM_FIGURE_PNG && !axes)
        axes = 1; /* PDF and SVG are figures */
    /* PNG text: (key, value) pairs, kept alive by the list until the end. */
    struct jam_png_text pairs[16];
    size_t count = 0;
    if (text && text != Py_None) {
        Py_ssize_t len = PySequence_Check(text) ? PySequence_Size(text) : -1;
        for (Py_ssize_t i = 0; i < len && count < 16; i++) {
            PyObject *item = PySequence_GetItem(text, i);
            const char *key = NULL, *value = NULL;
            if (item && PyTuple_Check(item) && PyTuple_Size(item) == 2) {
                key = PyUnicode_AsUTF8(PyTuple_GET_ITEM(item, 0));
                value = PyUnicode_AsUTF8(PyTuple_GET_ITEM(item, 1));
            }
            Py_XDECREF(item); /* the tuple lives in the list */
            if (!key || !value) {
                PyErr_Clear();
                return ext_fail(JAM_EINVAL, "text: expected (key, value) string pairs");
            }
            pairs[count++] = (struct jam_png_text){ key, value };
        }
        opt.text = pairs;
        opt.text_count = count;
    }
    if (!ext_sim_claim(self))
        return NULL;
    FILE *fp = room_for(self, steps) ? ext_open_fd(fd) : NULL;
    if (!fp) {
        ext_sim_unclaim(self);
        return NULL;
    }
    opt.first_step = jam_sim_time(self->sim);
    char why[400] = "";
    jam_sink *sink = NULL;
    enum jam_status st = axes ? jam_figure_sink_create(fp, ff, &opt, title ? title : "", &sink)
                              : jam_png_sink_create(fp, &opt, &sink);
    struct ext_nogil g;
    ext_release(&g);
    if (st == JAM_OK)
        st = stream(self, steps, sink, &g, why, sizeof why);
    else
        snprintf(why, sizeof why, "%s", jam_strerror(st));
    jam_sink_destroy(sink);
    st = ext_close_fp(fp, st, why, sizeof why);
    return finish(self, &g, st, why, Py_NewRef(Py_None));
}

/* ---- animations: jam_sim_animate into a GIF, a video or PNG frames ---- */

PyObject *ext_sim_animate(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "fd", "steps", "width", "height", "substeps", "fps", "view",
                              "gl", "title", "format", "hold", "lines", "span", "follow",
                              "pattern", "png_level", NULL };
    int fd;
    struct ext_u64 steps_arg = { "steps", 0, EXT_STEPS_MAX, 0, false },
                   width_arg = { "width", 16, 8192, 960, false },
                   height_arg = { "height", 16, 8192, 540, false },
                   substeps_arg = { "substeps", 1, 100, 4, false },
                   fps_arg = { "fps", 1, 100, 25, false };
    struct ext_real hold_arg = { "hold", 0, 600, 0, false };
    /* The CLI's --lines, --span and --follow: the strip's views of a long ring. */
    struct ext_u64 lines_arg = { "lines", 1, 64, 1, false },
                   span_arg = { "span", 1, UINT64_MAX, 0, false },
                   level_arg = { "png_level", 1, 9, 0, false };
    const char *view = "strip", *gl = "osmesa", *title = NULL, *format = "gif", *follow = NULL,
               *pattern = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "iO&|$O&O&O&O&sszsO&O&O&zzO&", kwlist, &fd,
                                     ext_to_u64, &steps_arg, ext_to_u64, &width_arg, ext_to_u64,
                                     &height_arg, ext_to_u64, &substeps_arg, ext_to_u64, &fps_arg,
                                     &view, &gl, &title, &format, ext_to_real, &hold_arg,
                                     ext_to_u64, &lines_arg, ext_to_u64, &span_arg, &follow,
                                     &pattern, ext_to_u64, &level_arg))
        return NULL;
    uint64_t steps = steps_arg.v;
    unsigned width = (unsigned)width_arg.v, height = (unsigned)height_arg.v,
             substeps = (unsigned)substeps_arg.v, fps = (unsigned)fps_arg.v;
    double hold = hold_arg.v;
    struct jam_anim_output to = { .fps = fps, .hold = hold, .name = pattern,
                                  .png_level = (int)level_arg.v };
    if (strcmp(format, "gif") == 0)
        to.format = JAM_ANIM_GIF;
    else if (strcmp(format, "mp4") == 0)
        to.format = JAM_ANIM_MP4;
    else if (strcmp(format, "webm") == 0)
        to.format = JAM_ANIM_WEBM;
    else if (strcmp(format, "png") == 0 && pattern)
        to.format = JAM_ANIM_PNG;
    else
        return ext_fail(JAM_EINVAL, "format: gif, mp4, webm or png (with pattern=)");
    if (level_arg.given && to.format != JAM_ANIM_PNG)
        return ext_fail(JAM_EINVAL, "png_level: the PNG frames' (a name with %d)");
    if (!(hold >= 0 && hold <= 600))
        return ext_fail(JAM_EINVAL, "hold: 0 to 600 seconds");
    if (!self->sim)
        return ext_fail(JAM_EINVAL, "this Sim was not made");
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
        return ext_fail(JAM_EINVAL, "width, height: 16 to 8192 pixels");
    if (substeps < 1 || substeps > 100)
        return ext_fail(JAM_EINVAL, "substeps: 1 to 100 images a step");
    if (fps < 1 || fps > 100)
        return ext_fail(JAM_EINVAL, "fps: 1 to 100 frames per second");
    if (strcmp(view, "strip") != 0 && strcmp(view, "ring") != 0)
        return ext_fail(JAM_EINVAL, "view: expected strip or ring");
    if (strcmp(gl, "osmesa") != 0 && strcmp(gl, "egl") != 0)
        return ext_fail(JAM_EINVAL, "gl: expected osmesa or egl");
    /* The CLI's caption: the model's brief label. */
    char caption[96];
    if (title)
        snprintf(caption, sizeof caption, "%s", title);
    else
        jam_sim_label(&self->cfg, true, caption, sizeof caption);
    struct jam_anim_options ao = { .width = width, .height = height, .substeps = substeps,
                                   .title = caption, .ring_view = strcmp(view, "ring") == 0,
                                   .backend = strcmp(gl, "egl") == 0 ? JAM_GL_EGL
                                                                      : JAM_GL_OSMESA,
                                   .lines = (unsigned)lines_arg.v, .span = span_arg.v };
    if (follow && strcmp(follow, "jam") == 0)
        ao.follow = JAM_FOLLOW_JAM;
    else if (follow && strcmp(follow, "tracer") == 0)
        ao.follow = JAM_FOLLOW_TRACER;
    else if (follow)
        return PyErr_Format(PyExc_ValueError, "follow: unknown '%s' (expected jam or tracer)",
                            follow);
    /* As the CLI says them. */
    if (ao.ring_view && (ao.lines > 1 || ao.span || ao.follow))
        return ext_fail(JAM_EINVAL, "view: lines, span and follow are the strip's");
    if (ao.follow && !ao.span)
        return ext_fail(JAM_EINVAL, "follow: give the sites to show with span=S");
    if (ao.follow == JAM_FOLLOW_TRACER && jam_sim_tracer_count(self->sim) == 0)
        return ext_fail(JAM_EINVAL, "follow: there is no tracer to follow: add tracers=");
    if (!ext_sim_claim(self))
        return NULL;
    bool png = to.format == JAM_ANIM_PNG;
    FILE *fp = NULL;
    if (!room_for(self, steps) || (!png && !(fp = ext_open_fd(fd)))) {
        ext_sim_unclaim(self);
        return NULL;
    }
    to.fp = fp;
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = self->threads;
    opt.progress = ext_poll_progress;
    struct ext_nogil g;
    opt.ctx = &g;
    char why[sizeof(struct jam_anim_error)] = "";
    ext_release(&g);
    struct jam_anim_error err;
    enum jam_status st = jam_sim_animate(self->sim, steps, &ao, &to, &opt, &err);
    if (st != JAM_OK && err.part == JAM_RUN_SIM)
        sim_why(self->sim, why, sizeof why);
    else if (st != JAM_OK && err.where[0] && strcmp(err.where, pattern ? pattern : "") != 0)
        /* An option as Python spells it: hold, not --hold. */
        snprintf(why, sizeof why, "%s: %s", err.where + strspn(err.where, "-"), err.why);
    else if (st != JAM_OK)
        snprintf(why, sizeof why, "%s", err.why);
    if (fp)
        st = ext_close_fp(fp, st, why, sizeof why);
    return finish(self, &g, st, why, Py_NewRef(Py_None));
}
