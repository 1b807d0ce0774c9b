/*
 * jamscope.Sim: one jam_sim, made from keyword arguments named as the
 * CLI's options are (model, N, K, init, lattice, window, tracers, ...),
 * with its configuration as numpy arrays and its observables as dicts.
 */
#include <string.h>

#include "ext.h"

#define LINE_HORIZON_DEFAULT 1000

/* The Python name of a config field, for messages ("init: ..."). */
static const char *param_of(const char *field)
{
    static const char *names[][2] = {
        { "n", "N" }, { "k", "K" }, { "horizon", "horizon" },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(field, names[i][0]) == 0)
            return names[i][1];
    return field[0] ? field : "Sim";
}

static PyObject *fail_field(enum jam_status st, const char *field, const char *why)
{
    char text[400];
    snprintf(text, sizeof text, "%s: %s", param_of(field), why);
    return ext_fail(st, text);
}

static PyObject *sim_failed(SimObject *s, enum jam_status st)
{
    const struct jam_sim_error *e = jam_sim_error(s->sim);
    return fail_field(st, e->field ? e->field : "", e->why[0] ? e->why : jam_strerror(st));
}

bool ext_sim_claim(SimObject *s)
{
    if (s->busy) {
        PyErr_SetString(PyExc_RuntimeError,
                        "this Sim is busy in another thread; use one Sim per thread");
        return false;
    }
    s->busy = true;
    return true;
}

void ext_sim_unclaim(SimObject *s)
{
    s->busy = false;
}

/* A pair of sites (a, b), as window=(-50, 50) or tags=(0, 9). */
static bool pair_arg(PyObject *o, const char *name, int64_t out[2])
{
    if (!PySequence_Check(o) || PySequence_Size(o) != 2) {
        PyErr_Format(PyExc_ValueError, "%s: expected two sites (a, b)", name);
        return false;
    }
    for (Py_ssize_t i = 0; i < 2; i++) {
        PyObject *v = PySequence_GetItem(o, i);
        bool integer = v && !PyFloat_Check(v) && !PyComplex_Check(v) && PyIndex_Check(v);
        long long x = integer ? PyLong_AsLongLong(v) : -1;
        Py_XDECREF(v);
        if (!integer || PyErr_Occurred()) {
            PyErr_Clear();
            PyErr_Format(PyExc_ValueError, "%s: expected two integer sites (a, b)", name);
            return false;
        }
        out[i] = x;
    }
    return true;
}

/* tracers=["forward@5", "backward"]: the CLI's --tracer values. */
static bool tracers_arg(PyObject *o, struct jam_sim_config *cfg)
{
    if (!o || o == Py_None)
        return true;
    if (PyUnicode_Check(o) || !PySequence_Check(o)) {
        PyErr_SetString(PyExc_ValueError,
                        "tracers: expected a list such as ['forward@5', 'backward']");
        return false;
    }
    Py_ssize_t count = PySequence_Size(o);
    if (count > JAM_SIM_TRACERS) {
        PyErr_Format(PyExc_ValueError, "tracers: at most %d tracers", JAM_SIM_TRACERS);
        return false;
    }
    for (Py_ssize_t i = 0; i < count; i++) {
        PyObject *item = PySequence_GetItem(o, i);
        const char *arg = item && PyUnicode_Check(item) ? PyUnicode_AsUTF8(item) : NULL;
        if (!arg) {
            Py_XDECREF(item);
            PyErr_Clear();
            PyErr_SetString(PyExc_ValueError, "tracers: expected strings such as 'forward@5'");
            return false;
        }
        enum jam_direction dir;
        int64_t start;
        char why[256];
        if (jam_tracer_parse(arg, &dir, &start, why, sizeof why) != JAM_OK) {
            PyErr_Format(PyExc_ValueError, "tracers: %s", why);
            Py_DECREF(item);
            return false;
        }
        Py_DECREF(item);
        cfg->tracer_dir[i] = dir;
        cfg->tracer_start[i] = start;
    }
    cfg->tracers = (size_t)count;
    return true;
}

/* One of the road's rule names, or ValueError naming the choices. */
static bool road_choice(const char *name, const char *value, enum jam_status st,
                        const char *expected)
{
    if (st == JAM_OK)
        return true;
    PyErr_Format(PyExc_ValueError, "%s: unknown value '%s' (expected %s)", name, value, expected);
    return false;
}

/* road2d's rates a row: at most this many. */
#define ROW_RATES 1024

/* A sequence of rates, one a row, into rows[0..ROW_RATES). */
static bool row_rates(PyObject *o, const char *name, double *rows, size_t *count)
{
    double *given = ext_rates(o, name, ROW_RATES, count);
    if (!given)
        return false;
    memcpy(rows, given, *count * sizeof *rows);
    free(given);
    return true;
}

/* The open road's alpha and beta, numbers or (road2d) a rate a row in
 * rows[2][ROW_RATES] (and, for the slow model, the seed its entries and
 * exits draw with). */
static bool open_args(bool open, bool random, PyObject *alpha, PyObject *beta, PyObject *seed,
                      double (*rows)[ROW_RATES], struct jam_sim_config *cfg)
{
    bool given = (alpha && alpha != Py_None) || (beta && beta != Py_None);
    if (!open) {
        if (given)
            PyErr_SetString(PyExc_ValueError,
                            "alpha: alpha and beta are the open road's (lattice='open')");
        return !given;
    }
    PyObject *rate[2] = { alpha, beta };
    double *out[2] = { &cfg->alpha, &cfg->beta };
    static const char *const names[2] = { "alpha", "beta" };
    for (int i = 0; i < 2; i++) {
        if (!rate[i] || rate[i] == Py_None) {
            PyErr_Format(PyExc_ValueError, "%s: the open road needs alpha and beta", names[i]);
            return false;
        }
        if (!PyNumber_Check(rate[i]) && PySequence_Check(rate[i])) {
            size_t count;
            if (!row_rates(rate[i], names[i], rows[i], &count))
                return false;
            *out[i] = rows[i][0];
            *(i ? &cfg->row_beta : &cfg->row_alpha) = rows[i];
            *(i ? &cfg->row_beta_count : &cfg->row_alpha_count) = count;
            continue;
        }
        if (!ext_real(rate[i], names[i], 0, 1, out[i]))
            return false;
        if (!(*out[i] > 0)) {
            PyErr_Format(PyExc_ValueError, "%s: a probability in (0, 1]", names[i]);
            return false;
        }
    }
    if (!random && seed && seed != Py_None) {
        struct ext_u64 s = { "seed", 0, UINT64_MAX, 0, false };
        if (!ext_to_u64(seed, &s))
            return false;
        cfg->nasch.seed = s.v;
    }
    return true;
}

/* zones=[(first, last, vmax, p)] (None: the road's) and ramps=[(site,
 * rate)], the CLI's --zone and --ramp; the library checks them. */
static bool zone_args(PyObject *zones, PyObject *ramps, struct jam_sim_config *cfg)
{
    PyObject *lists[2] = { zones, ramps };
    for (int which = 0; which < 2; which++) {
        PyObject *o = lists[which];
        const char *name = which ? "ramps" : "zones";
        if (!o || o == Py_None)
            continue;
        PyObject *seq = PySequence_Fast(o, which ? "ramps: a list of (site, rate)"
                                                 : "zones: a list of (first, last, vmax, p)");
        if (!seq)
            return false;
        Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
        bool ok = n <= JAM_OPEN_ZONES;
        if (!ok)
            PyErr_Format(PyExc_ValueError, "%s: at most %d", name, JAM_OPEN_ZONES);
        for (Py_ssize_t i = 0; ok && i < n; i++) {
            PyObject *item = PySequence_Fast_GET_ITEM(seq, i);
            Py_ssize_t want = which ? 2 : 4;
            PyObject *t = PySequence_Check(item) ? PySequence_Tuple(item) : NULL;
            ok = t && PyTuple_GET_SIZE(t) == want;
            if (!ok) {
                PyErr_Clear();
                PyErr_Format(PyExc_ValueError, which ? "ramps: each a (site, rate)"
                                                     : "zones: each a (first, last, vmax, p)");
                Py_XDECREF(t);
                break;
            }
            struct ext_u64 a = { name, 0, UINT64_MAX, 0, false }, b = a;
            if (which) {
                struct jam_open_ramp *r = &cfg->ramps[cfg->ramp_count];
                ok = ext_to_u64(PyTuple_GET_ITEM(t, 0), &a) &&
                     ext_real(PyTuple_GET_ITEM(t, 1), name, 0, 1, &r->rate);
                r->site = a.v;
                cfg->ramp_count += ok;
            } else {
                struct jam_open_zone *z = &cfg->zones[cfg->zone_count];
                *z = (struct jam_open_zone){ 0 };
                struct ext_u64 v = { "zones", 1, JAM_NASCH_VMAX, 0, false };
                PyObject *vo = PyTuple_GET_ITEM(t, 2), *po = PyTuple_GET_ITEM(t, 3);
                ok = ext_to_u64(PyTuple_GET_ITEM(t, 0), &a) &&
                     ext_to_u64(PyTuple_GET_ITEM(t, 1), &b) &&
                     (vo == Py_None || ext_to_u64(vo, &v)) &&
                     (po == Py_None || ext_real(po, name, 0, 1, &z->p));
                z->first = a.v;
                z->last = b.v;
                z->vmax = vo == Py_None ? 0 : (unsigned)v.v;
                z->has_p = po != Py_None;
                cfg->zone_count += ok;
            }
            Py_DECREF(t);
        }
        Py_DECREF(seq);
        if (!ok)
            return false;
    }
    return true;
}

/* A pattern file (@FILE, rle:FILE) read by the library, as --init's:
 * *resolved its literal (malloc'ed) or NULL for a spec; false with the
 * exception set (OSError for the file, ValueError for its contents). */
static bool resolve_init(const char *init, bool road, bool line, uint64_t n, char **resolved)
{
    struct jam_pattern_target to = { road, line, n };
    struct jam_pattern_file_error ferr;
    enum jam_status st;
    Py_BEGIN_ALLOW_THREADS
    st = jam_pattern_file_resolve(init, &to, resolved, &ferr);
    Py_END_ALLOW_THREADS
    if (st == JAM_OK)
        return true;
    if (st == JAM_ENOMEM) {
        PyErr_NoMemory();
    } else if (ferr.errnum) {
        PyObject *e = Py_BuildValue("(is)", ferr.errnum, ferr.why);
        if (e) {
            PyErr_SetObject(PyExc_OSError, e);
            Py_DECREF(e);
        }
    } else {
        PyErr_Format(PyExc_ValueError, "init: %s", ferr.why);
    }
    return false;
}

/* The configuration kept for save_stats, with copies of what it points
 * to (the spec as resolved from a pattern file, the rates a row). */
static bool keep_config(SimObject *self, const struct jam_sim_config *cfg, const char *model,
                        const char *lattice, const char *resolved)
{
    self->cfg = *cfg;
    self->model = strdup(model);
    self->lattice = strdup(lattice);
    self->spec = strdup(resolved ? resolved : self->init);
    size_t na = cfg->row_alpha_count, nb = cfg->row_beta_count;
    if (na + nb)
        self->row_rates = malloc((na + nb) * sizeof *self->row_rates);
    if (!self->model || !self->lattice || !self->spec || (na + nb && !self->row_rates))
        return false;
    if (na)
        memcpy(self->row_rates, cfg->row_alpha, na * sizeof *self->row_rates);
    if (nb)
        memcpy(self->row_rates + na, cfg->row_beta, nb * sizeof *self->row_rates);
    self->cfg.model = self->model;
    self->cfg.lattice = self->lattice;
    self->cfg.init = self->spec;
    self->cfg.row_alpha = na ? self->row_rates : NULL;
    self->cfg.row_beta = nb ? self->row_rates + na : NULL;
    return true;
}

static int sim_init(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "model", "N", "K", "init", "lattice", "window", "tracers",
                              "dual", "start", "rows", "lane_change", "horizon", "tags",
                              "threads", "vmax", "p", "p0", "seed", "init_speed", "compete",
                              "alpha", "beta", "zones", "ramps", NULL };
    const char *model = jam_model_kind_name(JAM_MODEL_SLOW), *init = NULL, *lattice = "ring",
               *rows = "closed", *lanes = "left-first", *compete = "occupied";
    PyObject *n_obj = NULL, *k_obj = NULL, *window = NULL, *tracers = NULL, *horizon = NULL,
             *tags = NULL;
    int dual = 0;
    struct ext_u64 start = { "start", 0, UINT64_MAX - EXT_STEPS_MAX, 0, false },
                   threads = { "threads", 0, 1024, 1, false };
    PyObject *vmax = NULL, *p = NULL, *p0 = NULL, *seed = NULL;
    const char *init_speed = NULL;
    PyObject *alpha = NULL, *beta = NULL, *zones = NULL, *ramps = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sOOzsOOpO&ssOOO&OOOOzsOOOO", kwlist, &model,
                                     &n_obj, &k_obj, &init, &lattice, &window, &tracers, &dual,
                                     ext_to_u64, &start, &rows, &lanes, &horizon, &tags,
                                     ext_to_u64, &threads, &vmax, &p, &p0, &seed, &init_speed,
                                     &compete, &alpha, &beta, &zones, &ramps))
        return -1;
    if (self->sim) {
        PyErr_SetString(PyExc_RuntimeError, "a Sim is made once");
        return -1;
    }
    if (!init) {
        PyErr_SetString(PyExc_ValueError, "init: an initial configuration is required "
                                          "(e.g. init='0011011100010')");
        return -1;
    }
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = model;
    cfg.lattice = lattice;
    cfg.dual = dual;
    cfg.start = start.v;
    cfg.threads = (unsigned)threads.v;
    self->threads = cfg.threads;
    if (!road_choice("rows", rows, jam_rows_from_name(rows, &cfg.rows),
                     "closed, walls or periodic") ||
        !road_choice("lane_change", lanes, jam_lane_change_from_name(lanes, &cfg.lane_change),
                     "left-first, right-first or none") ||
        !road_choice("compete", compete, jam_compete_from_name(compete, &cfg.compete),
                     "occupied or moving"))
        return -1;
    if (!ext_size(n_obj, "N", "the ring needs at least one site", JAM_RING_MAX_SITES, &cfg.n) ||
        !ext_size(k_obj, "K", "the road needs at least one row", UINT64_C(1) << 32, &cfg.k))
        return -1;
    const struct jam_model_entry *entry = ext_model_entry(model);
    bool road = entry && entry->road, random = entry && entry->random;
    bool open = strcmp(lattice, "open") == 0;
    double rates[2][ROW_RATES];
    if (!ext_random_args(model, vmax, p, p0, open && !random ? NULL : seed, &cfg.nasch,
                         &cfg.road_p) ||
        !open_args(open, random, alpha, beta, seed, rates, &cfg) ||
        !zone_args(zones, ramps, &cfg))
        return -1;
    if (init_speed) {
        /* The CLI's --init-speed 0|max: cars standing, or in free flow. */
        if (!random || (strcmp(init_speed, "0") != 0 && strcmp(init_speed, "max") != 0)) {
            PyErr_SetString(PyExc_ValueError, "init_speed: '0' or 'max', for model='nasch'");
            return -1;
        }
        cfg.nasch.start_moving = strcmp(init_speed, "max") == 0;
    }
    if (cfg.k && !road) {
        PyErr_SetString(PyExc_ValueError, "K: rows need model='road2d'");
        return -1;
    }
    if (!road)
        cfg.k = 1;
    bool line = strcmp(lattice, "line") == 0;
    if (line) {
        if (!window || window == Py_None) {
            PyErr_SetString(PyExc_ValueError, "lattice: the line needs window=(a, b)");
            return -1;
        }
        if (cfg.n) {
            PyErr_SetString(PyExc_ValueError, "N: the line has no size; give window=(a, b)");
            return -1;
        }
    } else if (window && window != Py_None) {
        PyErr_SetString(PyExc_ValueError, "window: a window needs lattice='line'");
        return -1;
    }
    if (window && window != Py_None) {
        int64_t w[2];
        if (!pair_arg(window, "window", w))
            return -1;
        cfg.window_first = w[0];
        cfg.window_last = w[1];
    }
    if (tags && tags != Py_None) {
        if (!pair_arg(tags, "tags", cfg.tags))
            return -1;
        cfg.tagged = true;
    }
    uint64_t h = LINE_HORIZON_DEFAULT;
    if (horizon && horizon != Py_None &&
        !ext_size(horizon, "horizon", "at least 1 step", EXT_STEPS_MAX, &h))
        return -1;
    cfg.horizon = h;
    if (!tracers_arg(tracers, &cfg))
        return -1;
    self->init = strdup(init);
    if (!self->init) {
        PyErr_NoMemory();
        return -1;
    }
    char *resolved = NULL;
    if (!resolve_init(self->init, road, line, cfg.n, &resolved))
        return -1;
    enum jam_status st;
    cfg.init = resolved ? resolved : self->init;
    struct jam_sim_error err = { 0 };
    Py_BEGIN_ALLOW_THREADS
    st = jam_sim_create_why(&cfg, &self->sim, &err);
    Py_END_ALLOW_THREADS
    if (st != JAM_OK) {
        free(resolved);
        fail_field(st, err.field ? err.field : "", err.why[0] ? err.why : jam_strerror(st));
        return -1;
    }
    bool kept = keep_config(self, &cfg, model, lattice, resolved);
    free(resolved);
    if (!kept) {
        PyErr_NoMemory();
        return -1;
    }
    self->jumps = !road && !line && !open && cfg.tracers == 0 && !random;
    self->line = line;
    self->horizon = line ? h : 0;
    self->first = line ? cfg.window_first : 0;
    return 0;
}

static void sim_dealloc(SimObject *self)
{
    jam_sim_destroy(self->sim);
    free(self->init);
    free(self->model);
    free(self->lattice);
    free(self->spec);
    free(self->row_rates);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static bool ready(SimObject *self)
{
    if (!self->sim) {
        PyErr_SetString(PyExc_RuntimeError, "this Sim was not made (its __init__ failed or was not called)");
        return false;
    }
    return ext_sim_claim(self);
}

/* Steps in pieces of about this many cells between polls for Ctrl-C. */
#define CELLS_PER_POLL (UINT64_C(1) << 22)

static PyObject *sim_step(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "steps", NULL };
    struct ext_u64 arg = { "steps", 0, EXT_STEPS_MAX, 1, false };
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|O&", kwlist, ext_to_u64, &arg) || !ready(self))
        return NULL;
    uint64_t steps = arg.v;
    uint64_t cells = (uint64_t)jam_sim_sites(self->sim) * jam_sim_rows(self->sim);
    uint64_t piece = self->jumps ? steps : CELLS_PER_POLL / (cells ? cells : 1) + 1;
    enum jam_status st = JAM_OK;
    struct ext_nogil g;
    ext_release(&g);
    for (uint64_t done = 0; done < steps && st == JAM_OK && !ext_poll_progress(&g, done, steps);) {
        uint64_t now = steps - done < piece ? steps - done : piece;
        st = jam_sim_step(self->sim, now);
        done += now;
    }
    if (st == JAM_OK && !g.interrupted)
        ext_poll_progress(&g, steps, steps);
    ext_reacquire(&g);
    ext_sim_unclaim(self);
    if (g.interrupted)
        return NULL;
    if (st != JAM_OK)
        return sim_failed(self, st);
    Py_RETURN_NONE;
}

static PyObject *fraction(uint64_t num, uint64_t den, bool negative)
{
    static PyObject *cls;
    if (!cls) {
        PyObject *m = PyImport_ImportModule("fractions");
        cls = m ? PyObject_GetAttrString(m, "Fraction") : NULL;
        Py_XDECREF(m);
        if (!cls)
            return NULL;
    }
    return PyObject_CallFunction(cls, "LK", negative ? -(long long)num : (long long)num,
                                 (unsigned long long)den);
}

/* d[key] = value, stealing the value; false on failure. */
static bool put(PyObject *d, const char *key, PyObject *value)
{
    if (!value)
        return false;
    int rc = PyDict_SetItemString(d, key, value);
    Py_DECREF(value);
    return rc == 0;
}

static bool put_u(PyObject *d, const char *key, uint64_t v)
{
    return put(d, key, PyLong_FromUnsignedLongLong(v));
}

static PyObject *observe_road(SimObject *self)
{
    size_t k = jam_sim_rows(self->sim), n = jam_sim_sites(self->sim);
    npy_intp dims[1] = { (npy_intp)k };
    PyObject *rd = PyArray_SimpleNew(1, dims, NPY_FLOAT64), *rv = PyArray_SimpleNew(1, dims,
                                                                                  NPY_FLOAT64);
    uint64_t *rp = calloc(k, sizeof *rp), *rf = calloc(k, sizeof *rf);
    PyObject *d = NULL;
    struct jam_road_observables o;
    enum jam_status st = rd && rv && rp && rf ? jam_sim_observe_road(self->sim, &o, rp, rf)
                                              : JAM_ENOMEM;
    if (st != JAM_OK) {
        if (!PyErr_Occurred())
            sim_failed(self, st);
        goto done;
    }
    double *pd = PyArray_DATA((PyArrayObject *)rd), *pv = PyArray_DATA((PyArrayObject *)rv);
    for (size_t y = 0; y < k; y++) {
        pd[y] = (double)rp[y] / (double)n;
        pv[y] = rp[y] ? (double)rf[y] / (double)rp[y] : 0.0;
    }
    d = PyDict_New();
    bool ok = d && put_u(d, "t", jam_sim_time(self->sim)) &&
              put(d, "density", PyFloat_FromDouble((double)o.particles / (double)o.sites)) &&
              put(d, "velocity", PyFloat_FromDouble(o.particles ? (double)o.forward /
                                                                       (double)o.particles
                                                                 : 0.0)) &&
              put_u(d, "free", o.forward) && put_u(d, "clusters", o.clusters) &&
              put_u(d, "hole_clusters", o.hole_clusters) && put_u(d, "m", o.particles) &&
              put_u(d, "moves", o.forward) && put_u(d, "longest_cluster", o.longest_cluster) &&
              put_u(d, "longest_hole_cluster", o.longest_hole_cluster) &&
              put_u(d, "lane_left", o.left) && put_u(d, "lane_right", o.right) &&
              PyDict_SetItemString(d, "row_density", rd) == 0 &&
              PyDict_SetItemString(d, "row_velocity", rv) == 0;
    struct jam_open_flow flow;
    if (ok && jam_sim_open_flow(self->sim, &flow) == JAM_OK)
        ok = put_u(d, "entered", flow.entered) && put_u(d, "left", flow.left) &&
             put_u(d, "middle", flow.middle);
    if (!ok)
        Py_CLEAR(d);
done:
    Py_XDECREF(rd);
    Py_XDECREF(rv);
    free(rp);
    free(rf);
    return d;
}


static PyObject *sim_observe(SimObject *self, PyObject *unused)
{
    (void)unused;
    if (!ready(self))
        return NULL;
    PyObject *d = NULL;
    if (jam_sim_is_road(self->sim)) {
        d = observe_road(self);
        ext_sim_unclaim(self);
        return d;
    }
    struct jam_observables o;
    enum jam_status st = jam_sim_observe(self->sim, &o);
    if (st != JAM_OK)
        goto failed;
    uint64_t num, den, t = jam_sim_time(self->sim);
    jam_observables_velocity_exact(&o, &num, &den);
    d = PyDict_New();
    bool ok = d && put_u(d, "t", t) &&
              put(d, "density", PyFloat_FromDouble((double)o.particles / (double)o.sites)) &&
              put(d, "velocity", PyFloat_FromDouble(jam_observables_velocity(&o))) &&
              put_u(d, "free", o.free) && put_u(d, "clusters", o.clusters) &&
              put_u(d, "hole_clusters", o.hole_clusters) && put_u(d, "m", o.particles) &&
              put_u(d, "moves", o.moves) && put_u(d, "longest_cluster", o.longest_cluster) &&
              put_u(d, "longest_hole_cluster", o.longest_hole_cluster) &&
              put(d, "velocity_exact", fraction(num, den, false));
    int64_t at[2];
    struct jam_observables between;
    if (ok && (st = jam_sim_tags(self->sim, at, &between)) == JAM_OK)
        ok = put(d, "tag_left", PyLong_FromLongLong(at[0])) &&
             put(d, "tag_right", PyLong_FromLongLong(at[1])) &&
             put(d, "tag_velocity", PyFloat_FromDouble(jam_observables_velocity(&between)));
    struct jam_open_flow flow;
    if (ok && jam_sim_open_flow(self->sim, &flow) == JAM_OK)
        ok = put_u(d, "entered", flow.entered) && put_u(d, "left", flow.left) &&
             put_u(d, "middle", flow.middle);
    for (size_t k = 0; ok && k < jam_sim_tracer_count(self->sim); k++) {
        const struct jam_tracer *tr = jam_sim_tracer(self->sim, k);
        char kx[40], ks[40], kv[40];
        jam_stats_tracer_key(kx, sizeof kx, k, "x");
        jam_stats_tracer_key(ks, sizeof ks, k, "s");
        jam_stats_tracer_key(kv, sizeof kv, k, "v");
        ok = put(d, kx, PyLong_FromLongLong(tr->y)) && put(d, ks, PyLong_FromLongLong(tr->s));
        if (ok && t > 0)
            ok = put(d, kv, PyFloat_FromDouble((double)tr->s / (double)t));
        else if (ok)
            ok = PyDict_SetItemString(d, kv, Py_None) == 0;
    }
    ext_sim_unclaim(self);
    if (!ok)
        Py_CLEAR(d);
    return d;
failed:
    ext_sim_unclaim(self);
    return sim_failed(self, st);
}

/* A signed fraction, or None. */
static PyObject *signed_fraction(bool have, int64_t num, uint64_t den)
{
    if (!have)
        Py_RETURN_NONE;
    return fraction((uint64_t)(num < 0 ? -num : num), den, num < 0);
}

static PyObject *maybe_u64(bool have, uint64_t v)
{
    if (!have)
        Py_RETURN_NONE;
    return PyLong_FromUnsignedLongLong(v);
}

/* summary()'s "tracers": a dict a tracer, its exact speed (a Fraction, or
 * None where no period was found), its joint orbit, and Theorem tr-th's
 * prediction (None where the theorem says nothing). */
static PyObject *tracer_summaries(const struct jam_tracer_summary *ts, size_t count)
{
    PyObject *list = PyList_New((Py_ssize_t)count);
    for (size_t k = 0; list && k < count; k++) {
        const struct jam_tracer_summary *t = &ts[k];
        PyObject *d = PyDict_New();
        bool exact = t->exact && t->have;
        if (!d || !put(d, "speed", signed_fraction(t->have, t->speed_num, t->speed_den)) ||
            !put(d, "transient", maybe_u64(exact, t->transient)) ||
            !put(d, "period", maybe_u64(exact, t->period)) ||
            !put(d, "predicted", signed_fraction(t->predicted, t->predicted_num,
                                                 t->predicted_den))) {
            Py_XDECREF(d);
            Py_CLEAR(list);
            break;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)k, d);
    }
    return list;
}

static PyObject *sim_summary(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "max_steps", NULL };
    struct ext_u64 arg = { "max_steps", 0, EXT_STEPS_MAX, 0, false };
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|O&", kwlist, ext_to_u64, &arg) || !ready(self))
        return NULL;
    unsigned long long max_steps = arg.v;
    if (self->line) {
        ext_sim_unclaim(self);
        PyErr_SetString(PyExc_ValueError,
                        "summary: the line has no period; summaries are for rings and roads");
        return NULL;
    }
    struct jam_sim_summary s;
    struct jam_tracer_summary ts[JAM_SIM_TRACERS];
    size_t tracers = jam_sim_tracer_count(self->sim);
    enum jam_status st;
    Py_BEGIN_ALLOW_THREADS
    st = jam_sim_summary(self->sim, max_steps, &s);
    for (size_t k = 0; st == JAM_OK && k < tracers; k++)
        st = jam_sim_tracer_summary(self->sim, k, max_steps, &ts[k]);
    Py_END_ALLOW_THREADS
    ext_sim_unclaim(self);
    if (st == JAM_ELIMIT) {
        PyErr_Format(PyExc_ValueError, "summary: no period within %llu steps; raise max_steps",
                     max_steps ? max_steps
                               : 16ULL * jam_sim_sites(self->sim) * jam_sim_rows(self->sim) +
                                     1024);
        return NULL;
    }
    if (st != JAM_OK)
        return sim_failed(self, st);
    PyObject *d = PyDict_New();
    if (d && put_u(d, "transient", s.transient) && put_u(d, "period", s.period) &&
        put(d, "velocity", fraction(s.velocity_num, s.velocity_den, false)) &&
        put(d, "predicted_velocity", fraction(s.predicted_num, s.predicted_den, false)) &&
        put(d, "prediction", PyUnicode_FromString(
                                 jam_sim_is_road(self->sim) ? "upper bound (Theorem 2D-th)"
                                 : jam_sim_nasch(self->sim) && jam_sim_nasch(self->sim)->vmax > 1
                                     ? "min(V, N/m - 1), the deterministic NaSch (p = 0)"
                                     : "Theorems 1D-th and 1D-speedy-th")) &&
        (!tracers || put(d, "tracers", tracer_summaries(ts, tracers))))
        return d;
    Py_XDECREF(d);
    return NULL;
}

static PyObject *get_state(SimObject *self, void *closure)
{
    (void)closure;
    if (!ready(self))
        return NULL;
    PyObject *a = ext_state_array(self->sim);
    ext_sim_unclaim(self);
    return a;
}

static PyObject *get_speeds(SimObject *self, void *closure)
{
    (void)closure;
    if (!ready(self))
        return NULL;
    if (!jam_sim_nasch(self->sim)) {
        ext_sim_unclaim(self);
        Py_RETURN_NONE;
    }
    npy_intp dims[1] = { (npy_intp)jam_sim_sites(self->sim) };
    PyObject *a = PyArray_SimpleNew(1, dims, NPY_UINT8);
    enum jam_status st = a ? jam_sim_speeds(self->sim, PyArray_DATA((PyArrayObject *)a))
                           : JAM_ENOMEM;
    ext_sim_unclaim(self);
    if (st != JAM_OK) {
        Py_XDECREF(a);
        return a ? sim_failed(self, st) : NULL;
    }
    return a;
}

/* _set_speeds(speeds): N speeds, uint8 (checked by the caller's wrapper
 * for shape and range; the library checks the cars). */
static PyObject *sim_set_speeds(SimObject *self, PyObject *arg)
{
    PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(arg, NPY_UINT8, 1, 1,
                                                        NPY_ARRAY_C_CONTIGUOUS |
                                                            NPY_ARRAY_ALIGNED);
    if (!a)
        return NULL;
    if (!ready(self)) {
        Py_DECREF(a);
        return NULL;
    }
    enum jam_status st = JAM_EINVAL;
    if ((size_t)PyArray_DIM(a, 0) == jam_sim_sites(self->sim))
        st = jam_sim_set_speeds(self->sim, PyArray_DATA(a));
    ext_sim_unclaim(self);
    Py_DECREF(a);
    if (st == JAM_ERANGE)
        return PyErr_Format(PyExc_ValueError, "init_speed: a speed above vmax (V = 1: 0 or 1, "
                            "whether the car moved)");
    if (st != JAM_OK)
        return PyErr_Format(PyExc_ValueError, "init_speed: one speed a site (%zu of them), 0 "
                            "where there is no car, for model='nasch' on a ring or an open "
                            "road", jam_sim_sites(self->sim));
    Py_RETURN_NONE;
}

static PyObject *params_dict(SimObject *self)
{
    const struct jam_nasch_params *np = jam_sim_nasch(self->sim);
    if (!np)
        Py_RETURN_NONE;
    PyObject *p0 = np->slow_to_start ? PyFloat_FromDouble(np->p0) : Py_NewRef(Py_None);
    return Py_BuildValue("{s:I,s:d,s:N,s:K,s:O}", "vmax", np->vmax, "p", np->p, "p0", p0,
                         "seed", (unsigned long long)np->seed, "init_speed_max",
                         np->start_moving ? Py_True : Py_False);
}

static PyObject *window_pair(SimObject *self)
{
    if (!self->line)
        Py_RETURN_NONE;
    return Py_BuildValue("(LL)", (long long)self->first,
                         (long long)(self->first + (int64_t)jam_sim_sites(self->sim) - 1));
}

/* Every attribute is read with the Sim claimed, as the methods do: never
 * while another thread steps it (RuntimeError then), and a Sim whose
 * __init__ failed or never ran says so. */
#define GETTER(name, value)                                    \
    static PyObject *name(SimObject *self, void *closure)      \
    {                                                          \
        (void)closure;                                         \
        if (!ready(self))                                      \
            return NULL;                                       \
        PyObject *v = (value);                                 \
        ext_sim_unclaim(self);                                 \
        return v;                                              \
    }

GETTER(get_params, params_dict(self))
GETTER(get_t, PyLong_FromUnsignedLongLong(jam_sim_time(self->sim)))
GETTER(get_n, PyLong_FromSize_t(jam_sim_sites(self->sim)))
GETTER(get_k, PyLong_FromSize_t(jam_sim_rows(self->sim)))
GETTER(get_m, PyLong_FromSize_t(jam_sim_particles(self->sim)))
GETTER(get_model, PyUnicode_FromString(jam_sim_model_name(self->sim)))
GETTER(get_lattice, PyUnicode_FromString(jam_sim_lattice_name(self->sim)))
GETTER(get_horizon, self->line ? PyLong_FromUnsignedLongLong(self->horizon)
                               : Py_NewRef(Py_None))
GETTER(get_window, window_pair(self))

static PyObject *sim_repr(SimObject *self)
{
    if (!self->sim)
        return PyUnicode_FromString("<jamscope.Sim (not made)>");
    if (self->busy)
        return PyUnicode_FromString("<jamscope.Sim (busy in another thread)>");
    /* The random model's parameters too: two Sims that print alike are
     * the same run. */
    char random[160] = "";
    const struct jam_nasch_params *np = jam_sim_nasch(self->sim);
    if (np) {
        int at = snprintf(random, sizeof random, " vmax=%u p=%.6g", np->vmax, np->p);
        if (np->slow_to_start && at > 0 && (size_t)at < sizeof random)
            at += snprintf(random + at, sizeof random - (size_t)at, " p0=%.6g", np->p0);
        if (at > 0 && (size_t)at < sizeof random)
            snprintf(random + at, sizeof random - (size_t)at, " seed=%llu",
                     (unsigned long long)np->seed);
    }
    return PyUnicode_FromFormat("<jamscope.Sim model=%s init=%s N=%zu K=%zu%s t=%llu>",
                                jam_sim_model_name(self->sim), self->init,
                                jam_sim_sites(self->sim), jam_sim_rows(self->sim), random,
                                (unsigned long long)jam_sim_time(self->sim));
}

static PyGetSetDef getset[] = {
    { "t", (getter)get_t, NULL, "The current step: the steps taken (plus start).", NULL },
    { "N", (getter)get_n, NULL, "Sites: the ring's, or the line's window's width.", NULL },
    { "K", (getter)get_k, NULL, "Rows: 1 for the one-lane models.", NULL },
    { "m", (getter)get_m, NULL, "Particles.", NULL },
    { "model", (getter)get_model, NULL, "'slow', 'speedy', 'road2d' or 'nasch'.", NULL },
    { "random", (getter)get_params, NULL,
      "The random model's parameters as a dict (vmax, p, p0, seed, init_speed_max),\n"
      "None for the deterministic models.", NULL },
    { "speeds", (getter)get_speeds, NULL,
      "The random model: each site's car's speed now, a new numpy uint8 array of\n"
      "shape (N,), 0 where there is no car (use state to tell); None otherwise.", NULL },
    { "lattice", (getter)get_lattice, NULL, "'ring', 'line' or 'open'.", NULL },
    { "window", (getter)get_window, NULL,
      "The line: its window's first and last sites (None on a ring).", NULL },
    { "horizon", (getter)get_horizon, NULL,
      "The line: the steps it was made for (None on a ring).", NULL },
    { "state", (getter)get_state, NULL,
      "The configuration now, as a new numpy uint8 array of 0/1: shape (N,), or (K, N)\n"
      "for the road (row y is lane y).  A copy: the simulation keeps bits.", NULL },
    { NULL, NULL, NULL, NULL, NULL },
};

/* _label(brief), _title(): what the Sim is called, as the CLI calls it. */
static PyObject *sim_label(SimObject *self, PyObject *args)
{
    int brief = 0;
    if (!PyArg_ParseTuple(args, "|p", &brief))
        return NULL;
    if (!self->sim)
        return ext_fail(JAM_EINVAL, "this Sim was not made");
    char buf[160];
    jam_sim_label(&self->cfg, brief, buf, sizeof buf);
    return PyUnicode_FromString(buf);
}

static PyObject *sim_title(SimObject *self, PyObject *unused)
{
    (void)unused;
    if (!ready(self))
        return NULL;
    char buf[160];
    jam_sim_title(&self->cfg, self->sim, buf, sizeof buf);
    ext_sim_unclaim(self);
    return PyUnicode_FromString(buf);
}

static PyMethodDef methods[] = {
    { "step", (PyCFunction)(void (*)(void))sim_step, METH_VARARGS | METH_KEYWORDS,
      "step($self, /, steps=1)\n--\n\nAdvances `steps` steps.  A ring without tracers jumps there exactly\n"
      "in O(N); other lattices step, releasing the GIL; Ctrl-C interrupts." },
    { "observe", (PyCFunction)sim_observe, METH_NOARGS,
      "observe($self, /)\n--\n\nThe current step's record (a dict), keyed as `jamscope stats`' CSV\n"
      "columns: t, density, velocity, free, clusters, hole_clusters, m, moves,\n"
      "longest_cluster, longest_hole_cluster; velocity_exact (a Fraction); tracer_x,\n"
      "tracer_s, tracer_v (tracer2_x, ... for more); tag_left, tag_right,\n"
      "tag_velocity; the road: lane_left, lane_right and row_density, row_velocity\n"
      "(arrays of K).  Each describes the configuration at t and the step t -> t+1\n"
      "(moves: its jumps, the sum of speeds after it), as the CLI's rows do." },
    { "summary", (PyCFunction)(void (*)(void))sim_summary, METH_VARARGS | METH_KEYWORDS,
      "summary($self, /, max_steps=0)\n--\n\nThe exact summary (a dict) of the orbit from the current step:\n"
      "transient (the first t with T^t X periodic), period, velocity in the periodic\n"
      "regime and the paper's predicted_velocity, as Fractions.  Rings and roads;\n"
      "ValueError on the line, or when no period is found within max_steps\n"
      "(0: 16 N K + 1024).  With tracers, \"tracers\": a dict a tracer with its\n"
      "speed (exact on a ring: a Fraction from the joint periodic regime of tracer\n"
      "and flow, None if none is found within max_steps; else S(t)/t so far), the\n"
      "joint orbit's transient and period, and Theorem tr-th's predicted speed\n"
      "(None where the theorem says nothing), as `jamscope stats` gives them.\n"
      "The Sim itself does not move." },
    { "diagram", (PyCFunction)(void (*)(void))ext_sim_diagram, METH_VARARGS | METH_KEYWORDS,
      "diagram($self, /, steps, width=None, height=None)\n--\n\n"
      "A numpy array: "
      "the space-time diagram of rows t, t+1, ..., t+steps, advancing the Sim by\n"
      "`steps`.  Without a size: the exact cells, uint8 of shape (steps+1, N), or\n"
      "(steps+1, K, N) for the road.  With width and/or height (a missing one is N,\n"
      "or steps+1): float64 densities of shape (height, width) (road: (height, K,\n"
      "width)), each the exact area-weighted share of occupied cells under the\n"
      "pixel, computed streaming (memory: the array and one row).  Releases the\n"
      "GIL; Ctrl-C interrupts." },
    { "_label", (PyCFunction)sim_label, METH_VARARGS,
      "_label(brief=False): the model's label, as the CLI's metadata and captions say it." },
    { "_title", (PyCFunction)sim_title, METH_NOARGS,
      "_title(): the title the CLI gives a figure of this Sim." },
    { "_stats", (PyCFunction)(void (*)(void))ext_sim_stats, METH_VARARGS | METH_KEYWORDS,
      "_stats(fd, steps, json, warmup, search, cycle_limit): the C half of "
      "jamscope.Sim.save_stats." },
    { "_save_diagram", (PyCFunction)(void (*)(void))ext_sim_save_diagram,
      METH_VARARGS | METH_KEYWORDS,
      "_save_diagram(fd, steps, format, ...): the C half of jamscope.Sim.save_diagram." },
    { "_set_speeds", (PyCFunction)sim_set_speeds, METH_O,
      "_set_speeds(speeds): the C half of Sim(init_speed=array)." },
    { "_animate", (PyCFunction)(void (*)(void))ext_sim_animate, METH_VARARGS | METH_KEYWORDS,
      "_animate(fd, steps, ...): the C half of jamscope.Sim.animate." },
    { NULL, NULL, 0, NULL },
};

PyTypeObject ext_sim_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "jamscope._jamscope.Sim",
    .tp_basicsize = sizeof(SimObject),
    .tp_dealloc = (destructor)sim_dealloc,
    .tp_repr = (reprfunc)sim_repr,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_doc = "The simulation under jamscope.Sim (see there).",
    .tp_methods = methods,
    .tp_getset = getset,
    .tp_init = (initproc)sim_init,
    .tp_new = PyType_GenericNew,
};
