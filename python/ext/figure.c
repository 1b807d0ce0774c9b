/*
 * jamscope.plot and jamscope.plot_data: the library's figures
 * (jam_figure_create) written to a file as `jamscope plot` writes them,
 * or handed out as their series, numpy arrays of float64.
 */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ext.h"

static PyObject *array_of(const double *x, size_t n)
{
    npy_intp dims[1] = { (npy_intp)n };
    PyObject *a = PyArray_SimpleNew(1, dims, NPY_FLOAT64);
    if (a && n)
        memcpy(PyArray_DATA((PyArrayObject *)a), x, n * sizeof *x);
    return a;
}

static const char *const series_kinds[] = { "line", "points", "band", "errorbars" };

/* One series as a dict: label, kind, x, y (lo, hi for bands and error
 * bars), colour, dashed. */
static PyObject *series_dict(const struct jam_plot_series *s)
{
    PyObject *x = array_of(s->x, s->count), *y = array_of(s->y, s->count);
    PyObject *lo = s->lo ? array_of(s->lo, s->count) : Py_NewRef(Py_None);
    PyObject *hi = s->hi ? array_of(s->hi, s->count) : Py_NewRef(Py_None);
    PyObject *d = NULL;
    if (x && y && lo && hi)
        d = Py_BuildValue("{s:z,s:s,s:O,s:O,s:O,s:O,s:I,s:O}", "label", s->label, "kind",
                          series_kinds[s->kind], "x", x, "y", y, "lo", lo, "hi", hi, "colour",
                          s->colour, "dashed", s->dashed ? Py_True : Py_False);
    Py_XDECREF(x);
    Py_XDECREF(y);
    Py_XDECREF(lo);
    Py_XDECREF(hi);
    return d;
}

static const char *const map_scales[] = { "sequential", "diverging" };

/* One map as a dict: title, x, y, z (rows x columns: z[i, j] at y[i],
 * x[j]), zlim, scale and the lines over it. */
static PyObject *map_dict(const struct jam_plot_map *m)
{
    PyObject *x = array_of(m->x, m->columns), *y = array_of(m->y, m->rows);
    npy_intp dims[2] = { (npy_intp)m->rows, (npy_intp)m->columns };
    PyObject *z = PyArray_SimpleNew(2, dims, NPY_FLOAT64), *lines = PyList_New(0);
    if (z)
        memcpy(PyArray_DATA((PyArrayObject *)z), m->z, m->rows * m->columns * sizeof *m->z);
    for (size_t i = 0; lines && i < m->line_count; i++) {
        PyObject *d = series_dict(&m->lines[i]);
        if (!d || PyList_Append(lines, d) != 0)
            Py_CLEAR(lines);
        Py_XDECREF(d);
    }
    PyObject *d = NULL;
    if (x && y && z && lines)
        d = Py_BuildValue("{s:z,s:O,s:O,s:O,s:(dd),s:s,s:O}", "title", m->title, "x", x, "y",
                          y, "z", z, "zlim", m->zmin, m->zmax, "scale", map_scales[m->scale],
                          "lines", lines);
    Py_XDECREF(x);
    Py_XDECREF(y);
    Py_XDECREF(z);
    Py_XDECREF(lines);
    return d;
}

/* The plot as a dict: title, xlabel, xlim, and its panels (ylabel,
 * ylim, series); a plot of maps has ylabel and maps instead. */
static PyObject *plot_dict(const struct jam_plot *plot)
{
    if (plot->map_count) {
        PyObject *maps = PyList_New(0);
        for (size_t i = 0; maps && i < plot->map_count; i++) {
            PyObject *d = map_dict(&plot->maps[i]);
            if (!d || PyList_Append(maps, d) != 0)
                Py_CLEAR(maps);
            Py_XDECREF(d);
        }
        if (!maps)
            return NULL;
        PyObject *d = Py_BuildValue("{s:s,s:s,s:s,s:O}", "title", plot->title, "xlabel",
                                    plot->xlabel, "ylabel", plot->ylabel, "maps", maps);
        Py_DECREF(maps);
        return d;
    }
    PyObject *panels = PyList_New(0);
    for (size_t p = 0; panels && p < plot->panel_count; p++) {
        const struct jam_plot_panel *panel = &plot->panels[p];
        PyObject *series = PyList_New(0);
        for (size_t i = 0; series && i < panel->count; i++) {
            PyObject *d = series_dict(&panel->series[i]);
            if (!d || PyList_Append(series, d) != 0)
                Py_CLEAR(series);
            Py_XDECREF(d);
        }
        PyObject *pd = series ? Py_BuildValue("{s:s,s:(dd),s:O}", "ylabel", panel->ylabel,
                                              "ylim", panel->ymin, panel->ymax, "series",
                                              series)
                              : NULL;
        Py_XDECREF(series);
        if (!pd || PyList_Append(panels, pd) != 0)
            Py_CLEAR(panels);
        Py_XDECREF(pd);
    }
    if (!panels)
        return NULL;
    PyObject *d = Py_BuildValue("{s:s,s:s,s:(dd),s:O}", "title", plot->title, "xlabel",
                                plot->xlabel, "xlim", plot->xmin, plot->xmax, "panels", panels);
    Py_DECREF(panels);
    return d;
}

/* p: a number or a sequence of at most JAM_FIGURE_PS of them. */
static bool ps_arg(PyObject *o, struct jam_figure_config *cfg)
{
    if (!o || o == Py_None)
        return true;
    if (PyNumber_Check(o) && !PySequence_Check(o)) {
        cfg->p_count = 1;
        return ext_real(o, "p", 0, 1, &cfg->ps[0]);
    }
    PyObject *seq = PySequence_Fast(o, "p: a probability or a list of them");
    if (!seq)
        return false;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    bool ok = n >= 1 && n <= JAM_FIGURE_PS;
    if (!ok)
        PyErr_Format(PyExc_ValueError, "p: 1 to %d values", JAM_FIGURE_PS);
    for (Py_ssize_t i = 0; ok && i < n; i++)
        ok = ext_real(PySequence_Fast_GET_ITEM(seq, i), "p", 0, 1, &cfg->ps[i]);
    cfg->p_count = (size_t)n;
    Py_DECREF(seq);
    return ok;
}

/* The figure's style keywords, as the CLI's figure options. */
static bool style_args(const char *size, const char *title, int no_title, const char *xlabel,
                       const char *ylabel, const struct ext_real *font, const char *palette,
                       const struct ext_u64 *dpi, struct jam_figure_style *style)
{
    if (size && jam_parse_figure_size(size, &style->width_pt, &style->height_pt) != JAM_OK) {
        PyErr_Format(PyExc_ValueError, "size: %s, not '%s'", JAM_FIGURE_SIZE_HELP, size);
        return false;
    }
    if (palette && jam_palette_from_name(palette, &style->palette) != JAM_OK) {
        PyErr_Format(PyExc_ValueError, "palette: unknown palette '%s' (expected okabe-ito, "
                     "tab10 or grey)", palette);
        return false;
    }
    style->title = title;
    style->no_title = no_title != 0;
    style->xlabel = xlabel;
    style->ylabel = ylabel;
    style->font_pt = font->given ? font->v : 0;
    style->dpi = dpi->given ? (double)dpi->v : 0;
    return true;
}

/* from_csv's path (PyUnicode_FSConverter's bytes, released here) into
 * csv[PATH_MAX], so that no later return has it to free. */
static bool csv_path(PyObject *from_csv, char *csv)
{
    if (!from_csv)
        return true;
    bool fits = (size_t)PyBytes_GET_SIZE(from_csv) < PATH_MAX;
    if (fits)
        memcpy(csv, PyBytes_AS_STRING(from_csv), (size_t)PyBytes_GET_SIZE(from_csv) + 1);
    Py_DECREF(from_csv);
    if (!fits)
        ext_fail(JAM_EINVAL, "from_csv: a path longer than PATH_MAX");
    return fits;
}

/* A regular file only: a FIFO would block the open with the GIL held, a
 * device never end. */
static FILE *open_csv(const char *csv)
{
    struct stat sb;
    if (stat(csv, &sb) != 0)
        return (FILE *)PyErr_SetFromErrnoWithFilename(PyExc_OSError, csv);
    if (!S_ISREG(sb.st_mode))
        return (FILE *)PyErr_Format(PyExc_ValueError, "from_csv: %s is not a regular file", csv);
    FILE *in = fopen(csv, "r");
    if (!in)
        PyErr_SetFromErrnoWithFilename(PyExc_OSError, csv);
    return in;
}

PyObject *ext_figure(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    static char *kwlist[] = { "kind", "fd", "format", "model", "N", "seeds", "density", "vmax",
                              "p", "p0", "steps", "threads", "size", "title", "no_title",
                              "xlabel", "ylabel", "font_size", "palette", "dpi", "alpha",
                              "beta", "from_csv", NULL };
    const char *kind = NULL, *format = "png", *model = NULL, *size = NULL, *title = NULL,
               *xlabel = NULL, *ylabel = NULL, *palette = NULL;
    int fd = -1, no_title = 0;
    struct ext_u64 n_arg = { "N", 4, 1u << 24, 0, false },
                   seeds_arg = { "seeds", 1, 1000, 5, false },
                   vmax_arg = { "vmax", 1, JAM_NASCH_VMAX, 5, false },
                   steps_arg = { "steps", 1, UINT64_C(1) << 40, 0, false },
                   threads_arg = { "threads", 0, 1024, 0, false },
                   dpi_arg = { "dpi", 36, 2400, 300, false };
    struct ext_real rho_arg = { "density", 0, 1, 0.4, false },
                    p0_arg = { "p0", 0, 1, 0, false },
                    font_arg = { "font_size", 4, 30, 7.5, false };
    PyObject *p = NULL, *alpha = NULL, *beta = NULL, *from_csv = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "s|$issO&O&O&O&OO&O&O&zzpzzO&zO&OOO&", kwlist,
                                     &kind, &fd, &format, &model, ext_to_u64, &n_arg,
                                     ext_to_u64, &seeds_arg, ext_to_real, &rho_arg, ext_to_u64,
                                     &vmax_arg, &p, ext_to_real, &p0_arg, ext_to_u64,
                                     &steps_arg, ext_to_u64, &threads_arg, &size, &title,
                                     &no_title, &xlabel, &ylabel, ext_to_real, &font_arg,
                                     &palette, ext_to_u64, &dpi_arg, &alpha, &beta,
                                     PyUnicode_FSConverter, &from_csv))
        return NULL;
    char csv[PATH_MAX] = "";
    if (!csv_path(from_csv, csv))
        return NULL;
    struct jam_figure_config cfg;
    jam_figure_config_defaults(&cfg);
    if (jam_figure_kind_from_name(kind, &cfg.kind) != JAM_OK)
        return PyErr_Format(PyExc_ValueError, "kind: unknown plot '%s' (expected fundamental, "
                            "tracer, variational, transient, hysteresis, profile or phase)",
                            kind);
    enum jam_model_kind mk = JAM_MODEL_SLOW;
    if ((model && jam_model_kind_from_name(model, &mk) != JAM_OK) ||
        (mk != JAM_MODEL_SLOW && mk != JAM_MODEL_NASCH))
        return PyErr_Format(PyExc_ValueError, "model: the plots are of the %s model (default) "
                            "or %s, not '%s'", jam_model_kind_name(JAM_MODEL_SLOW),
                            jam_model_kind_name(JAM_MODEL_NASCH), model);
    cfg.random = mk == JAM_MODEL_NASCH || cfg.kind == JAM_FIGURE_HYSTERESIS;
    const bool open = cfg.kind == JAM_FIGURE_PROFILE || cfg.kind == JAM_FIGURE_PHASE;
    if (!cfg.random && (vmax_arg.given || p || p0_arg.given || (steps_arg.given && !open)))
        return ext_fail(JAM_EINVAL, "model: vmax, p, p0 and steps are the random model's "
                        "(model='nasch')");
    if (rho_arg.given && !(rho_arg.v > 0 && rho_arg.v < 1))
        return ext_fail(JAM_EINVAL, "density: strictly between 0 and 1");
    cfg.n = (size_t)n_arg.v;
    cfg.seeds = seeds_arg.v;
    cfg.rho = rho_arg.v;
    cfg.nasch.vmax = (unsigned)vmax_arg.v;
    cfg.steps = steps_arg.v;
    if (p0_arg.given) {
        cfg.nasch.slow_to_start = true;
        cfg.nasch.p0 = p0_arg.v;
    }
    if (!ps_arg(p, &cfg))
        return NULL;
    struct jam_figure_style style = { 0 };
    if (!style_args(size, title, no_title, xlabel, ylabel, &font_arg, palette, &dpi_arg,
                    &style))
        return NULL;
    enum jam_figure_format ff;
    if (!ext_figure_format(format, &ff))
        return NULL;
    if ((alpha && alpha != Py_None) || (beta && beta != Py_None)) {
        if (cfg.kind != JAM_FIGURE_PHASE || csv[0])
            return ext_fail(JAM_EINVAL, "alpha, beta: the rates are the phase plot's, when it "
                            "sweeps (not with from_csv)");
    }
    FILE *in = NULL;
    if (csv[0] && !(in = open_csv(csv)))
        return NULL;
    double *alphas = alpha && alpha != Py_None ? ext_rates(alpha, "alpha", 1000,
                                                           &cfg.alpha_count)
                                               : NULL;
    if (alpha && alpha != Py_None && !alphas)
        return NULL;
    double *betas = beta && beta != Py_None ? ext_rates(beta, "beta", 1000, &cfg.beta_count)
                                            : NULL;
    if (beta && beta != Py_None && !betas) {
        free(alphas);
        return NULL;
    }
    cfg.alphas = alphas;
    cfg.betas = betas;
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = (unsigned)threads_arg.v;
    opt.progress = ext_poll_progress;
    struct ext_nogil g;
    opt.ctx = &g;
    FILE *fp = NULL;
    if (fd >= 0 && !(fp = ext_open_fd(fd))) {
        free(alphas);
        free(betas);
        if (in)
            fclose(in);
        return NULL;
    }
    char why[400] = "";
    jam_figure *fig = NULL;
    ext_release(&g);
    enum jam_status st = in ? jam_figure_from_csv(in, cfg.kind, &fig, why, sizeof why)
                            : jam_figure_create(&cfg, &opt, &fig, why, sizeof why);
    /* What is wrong with a CSV is named by its path, as the CLI names it. */
    char named[sizeof why + PATH_MAX + 4];
    const char *message = why;
    if (in) {
        fclose(in);
        if (st == JAM_EINVAL) {
            snprintf(named, sizeof named, "%s: %s", csv, why);
            message = named;
        }
    }
    free(alphas);
    free(betas);
    if (st == JAM_OK && fp) {
        struct jam_plot *plot = jam_figure_plot(fig);
        plot->style = &style;
        st = jam_plot_write(plot, ff, fp, why, sizeof why);
    }
    if (fp)
        st = ext_close_fp(fp, st, why, sizeof why);
    ext_reacquire(&g);
    PyObject *result = NULL;
    if (g.interrupted)
        result = NULL;
    else if (st != JAM_OK)
        ext_fail(st, message);
    else
        result = fd >= 0 ? Py_NewRef(Py_None) : plot_dict(jam_figure_plot(fig));
    jam_figure_destroy(fig);
    return result;
}
