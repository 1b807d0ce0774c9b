/*
 * jamscope.sweep: the density sweep of `jamscope sweep`, run by the
 * library's engine (jam_sweep_*) with the GIL released, into numpy arrays
 * keyed as the CLI's CSV columns.
 */
#include <math.h>
#include <string.h>

#include "ext.h"

#define VARIANTS JAM_SWEEP_VARIANTS

static bool list_arg(PyObject *o, const char *name, PyObject **seq)
{
    *seq = PySequence_Fast(o, name);
    return *seq != NULL;
}

static PyObject *array(int type, size_t count, void **data)
{
    npy_intp dims[1] = { (npy_intp)count };
    PyObject *a = PyArray_SimpleNew(1, dims, type);
    *data = a ? PyArray_DATA((PyArrayObject *)a) : NULL;
    return a;
}

/* The random model's points: density, rho, seed, velocity, flow (time
 * averages), velocity_se, flow_se (within the run), m, and the tracers'
 * mean jumps. */
static PyObject *random_results(const jam_sweep *sw, bool tracers)
{
    size_t c = jam_sweep_points(sw);
    double *rho, *v, *flow, *vse, *fse, *fw = NULL, *bw = NULL;
    int64_t *seed, *m;
    PyObject *d = PyDict_New();
    PyObject *a_rho = array(NPY_FLOAT64, c, (void **)&rho),
             *a_seed = array(NPY_INT64, c, (void **)&seed),
             *a_v = array(NPY_FLOAT64, c, (void **)&v),
             *a_flow = array(NPY_FLOAT64, c, (void **)&flow),
             *a_vse = array(NPY_FLOAT64, c, (void **)&vse),
             *a_fse = array(NPY_FLOAT64, c, (void **)&fse),
             *a_m = array(NPY_INT64, c, (void **)&m);
    PyObject *a_fw = tracers ? array(NPY_FLOAT64, c, (void **)&fw) : NULL;
    PyObject *a_bw = tracers ? array(NPY_FLOAT64, c, (void **)&bw) : NULL;
    bool ok = d && a_rho && a_seed && a_v && a_flow && a_vse && a_fse && a_m &&
              (!tracers || (a_fw && a_bw));
    for (size_t i = 0; ok && i < c; i++) {
        const struct jam_sweep_random *r = jam_sweep_random_result(sw, i);
        rho[i] = jam_sweep_rho(sw, i);
        seed[i] = (int64_t)jam_sweep_seed(sw, i);
        v[i] = r->velocity;
        flow[i] = r->flow;
        vse[i] = r->velocity_se;
        fse[i] = r->flow_se;
        m[i] = (int64_t)r->m;
        if (tracers) {
            fw[i] = r->tracers ? r->tracer_forward : NAN;
            bw[i] = r->tracers ? r->tracer_backward : NAN;
        }
    }
    struct {
        const char *key;
        PyObject *value;
    } cols[] = { { "density", a_rho }, { "rho", a_rho }, { "seed", a_seed },
                 { "velocity", a_v }, { "flow", a_flow }, { "velocity_se", a_vse },
                 { "flow_se", a_fse }, { "m", a_m }, { "tracer_forward", a_fw },
                 { "tracer_backward", a_bw } };
    for (size_t i = 0; ok && i < sizeof cols / sizeof cols[0]; i++)
        if (cols[i].value)
            ok = PyDict_SetItemString(d, cols[i].key, cols[i].value) == 0;
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
        if (i != 1)
            Py_XDECREF(cols[i].value);
    if (!ok)
        Py_CLEAR(d);
    return d;
}

static PyObject *results(const jam_sweep *sw, size_t n, bool tracers, bool road)
{
    static PyObject *fraction;
    if (!fraction) {
        PyObject *m = PyImport_ImportModule("fractions");
        fraction = m ? PyObject_GetAttrString(m, "Fraction") : NULL;
        Py_XDECREF(m);
        if (!fraction)
            return NULL;
    }
    size_t c = jam_sweep_points(sw);
    void *unused;
    double *rho, *v, *flow, *fw = NULL, *bw = NULL;
    int64_t *seed, *tr, *per, *m, *k = NULL;
    PyObject *d = PyDict_New();
    PyObject *a_rho = array(NPY_FLOAT64, c, (void **)&rho),
             *a_seed = array(NPY_INT64, c, (void **)&seed),
             *a_v = array(NPY_FLOAT64, c, (void **)&v),
             *a_flow = array(NPY_FLOAT64, c, (void **)&flow),
             *a_tr = array(NPY_INT64, c, (void **)&tr),
             *a_per = array(NPY_INT64, c, (void **)&per),
             *a_m = array(NPY_INT64, c, (void **)&m),
             *a_exact = array(NPY_OBJECT, c, &unused);
    PyObject *a_fw = tracers ? array(NPY_FLOAT64, c, (void **)&fw) : NULL;
    PyObject *a_bw = tracers ? array(NPY_FLOAT64, c, (void **)&bw) : NULL;
    PyObject *a_k = road ? array(NPY_INT64, c, (void **)&k) : NULL;
    PyObject *a_lane = road ? PyList_New((Py_ssize_t)c) : NULL;
    bool ok = d && a_rho && a_seed && a_v && a_flow && a_tr && a_per && a_m && a_exact &&
              (!tracers || (a_fw && a_bw)) && (!road || (a_k && a_lane));
    for (size_t i = 0; ok && i < c; i++) {
        const struct jam_sweep_result *r = jam_sweep_result(sw, i);
        rho[i] = jam_sweep_rho(sw, i);
        seed[i] = (int64_t)jam_sweep_seed(sw, i);
        v[i] = r->v_den ? (double)r->v_num / (double)r->v_den : 0;
        flow[i] = (double)r->m / ((double)n * (double)jam_sweep_k(sw, i)) * v[i];
        tr[i] = r->periodic ? (int64_t)r->transient : -1;
        per[i] = r->periodic ? (int64_t)r->period : -1;
        m[i] = (int64_t)r->m;
        PyObject *f = PyObject_CallFunction(fraction, "KK", (unsigned long long)r->v_num,
                                            (unsigned long long)(r->v_den ? r->v_den : 1));
        if (!f) {
            ok = false;
            break;
        }
        PyArray_SETITEM((PyArrayObject *)a_exact, PyArray_GETPTR1((PyArrayObject *)a_exact,
                                                                  (npy_intp)i), f);
        Py_DECREF(f);
        if (tracers) {
            fw[i] = r->tracers ? (double)r->fw_num / (double)r->fw_den : NAN;
            bw[i] = r->tracers ? (double)r->bw_num / (double)r->bw_den : NAN;
        }
        if (road) {
            k[i] = (int64_t)jam_sweep_k(sw, i);
            PyList_SET_ITEM(a_lane, (Py_ssize_t)i,
                            PyUnicode_FromString(jam_lane_change_name(jam_sweep_lanes(sw, i))));
        }
    }
    if (ok) {
        struct {
            const char *key;
            PyObject *value;
        } cols[] = { { "density", a_rho }, { "rho", a_rho }, { "seed", a_seed },
                     { "velocity", a_v }, { "flow", a_flow }, { "transient", a_tr },
                     { "period", a_per }, { "m", a_m }, { "velocity_exact", a_exact },
                     { "tracer_forward", a_fw }, { "tracer_backward", a_bw }, { "K", a_k },
                     { "lane_change", a_lane } };
        for (size_t i = 0; ok && i < sizeof cols / sizeof cols[0]; i++)
            if (cols[i].value)
                ok = PyDict_SetItemString(d, cols[i].key, cols[i].value) == 0;
    }
    PyObject *all[] = { a_rho, a_seed, a_v, a_flow, a_tr, a_per, a_m, a_exact, a_fw, a_bw,
                        a_k, a_lane };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        Py_XDECREF(all[i]);
    if (!ok)
        Py_CLEAR(d);
    return d;
}

/* K=3 or K=[1, 2, 4]; lane_change='none' or a list of rules. */
static bool variants(PyObject *k_obj, PyObject *lane_obj, struct jam_sweep_config *sw)
{
    sw->k_count = 0;
    if (!k_obj || k_obj == Py_None) {
        sw->ks[sw->k_count++] = 1;
    } else {
        PyObject *seq = PyLong_Check(k_obj) ? PyTuple_Pack(1, k_obj) : PySequence_Fast(k_obj, "K");
        if (!seq)
            return false;
        Py_ssize_t c = PySequence_Fast_GET_SIZE(seq);
        for (Py_ssize_t i = 0; i < c; i++) {
            struct ext_u64 v = { "K", 1, 1u << 20, 0, false };
            if (sw->k_count == VARIANTS) {
                Py_DECREF(seq);
                PyErr_Format(PyExc_ValueError, "K: at most %d row counts", VARIANTS);
                return false;
            }
            if (!ext_to_u64(PySequence_Fast_GET_ITEM(seq, i), &v)) {
                Py_DECREF(seq);
                return false;
            }
            sw->ks[sw->k_count++] = (size_t)v.v;
        }
        Py_DECREF(seq);
    }
    sw->lane_count = 0;
    if (!lane_obj || lane_obj == Py_None) {
        sw->lanes[sw->lane_count++] = JAM_LANE_LEFT_FIRST;
        return true;
    }
    PyObject *seq = PyUnicode_Check(lane_obj) ? PyTuple_Pack(1, lane_obj)
                                              : PySequence_Fast(lane_obj, "lane_change");
    if (!seq)
        return false;
    Py_ssize_t c = PySequence_Fast_GET_SIZE(seq);
    for (Py_ssize_t i = 0; i < c; i++) {
        PyObject *item = PySequence_Fast_GET_ITEM(seq, i);
        const char *s = PyUnicode_Check(item) ? PyUnicode_AsUTF8(item) : NULL;
        enum jam_lane_change l;
        if (!s || jam_lane_change_from_name(s, &l) != JAM_OK) {
            Py_DECREF(seq);
            PyErr_Format(PyExc_ValueError, "lane_change: unknown rule '%s' (expected left-first, "
                         "right-first or none)", s ? s : "?");
            return false;
        }
        if (sw->lane_count == VARIANTS) {
            Py_DECREF(seq);
            PyErr_Format(PyExc_ValueError, "lane_change: at most %d rules", VARIANTS);
            return false;
        }
        sw->lanes[sw->lane_count++] = l;
    }
    Py_DECREF(seq);
    return true;
}

enum jam_status ext_sweep_run(jam_sweep *sw, unsigned threads, bool *interrupted)
{
    /* The engine runs on its threads; this one polls for Ctrl-C between
     * the engine's looks at the caller: stop (the points under way finish
     * in the background, and free the sweep when they end). */
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = threads;
    opt.progress = ext_poll_progress;
    struct ext_nogil g;
    opt.ctx = &g;
    ext_release(&g);
    enum jam_status st = jam_sweep_run(sw, &opt);
    ext_reacquire(&g);
    *interrupted = g.interrupted;
    return st;
}

PyObject *ext_sweep(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    static char *kwlist[] = { "model", "N", "densities", "seeds", "steps", "tracers", "dual",
                              "K", "lane_change", "rows", "threads", "vmax", "p", "p0",
                              "warmup", "compete", "seed_first", NULL };
    const char *model = jam_model_kind_name(JAM_MODEL_SLOW), *rows = "closed",
               *compete = "occupied";
    struct ext_u64 n_arg = { "N", 0, JAM_RING_MAX_SITES, 0, false },
                   seeds_arg = { "seeds", 1, 1u << 20, 1, false },
                   steps_arg = { "steps", 0, EXT_STEPS_MAX, 0, false },
                   threads_arg = { "threads", 0, 1024, 0, false };
    PyObject *densities = NULL, *k_obj = NULL, *lane_obj = NULL;
    int tracers = 0, dual = 0;
    PyObject *vmax = NULL, *p = NULL, *p0 = NULL, *warmup = NULL;
    struct ext_u64 first_arg = { "seeds", 0, UINT64_MAX, 0, false };
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sO&OO&O&ppOOsO&OOOOsO&", kwlist, &model,
                                     ext_to_u64, &n_arg, &densities, ext_to_u64, &seeds_arg,
                                     ext_to_u64, &steps_arg, &tracers, &dual, &k_obj, &lane_obj,
                                     &rows, ext_to_u64, &threads_arg, &vmax, &p, &p0, &warmup,
                                     &compete, ext_to_u64, &first_arg))
        return NULL;
    uint64_t n = n_arg.v, seeds = seeds_arg.v, steps = steps_arg.v;
    unsigned threads = (unsigned)threads_arg.v;
    struct jam_sweep_config spec;
    jam_sweep_config_defaults(&spec);
    spec.n = (size_t)n;
    spec.seeds = seeds;
    spec.seed_first = first_arg.v;
    spec.steps = steps;
    spec.tracers = tracers;
    const struct jam_model_entry *entry = ext_model_entry(model);
    if (!entry)
        return PyErr_Format(PyExc_ValueError, "model: unknown model '%s' (expected %s)", model,
                            jam_model_kind_list());
    bool road = entry->road, nasch = entry->random;
    if (entry->has_rule)
        spec.model.rule = entry->rule;
    double road_p;
    if (road && p && p != Py_None)
        return ext_fail(JAM_EINVAL, "p: the braking road's sweep is not there yet; use Sim");
    if (!ext_random_args(model, vmax, p, p0, NULL, &spec.nasch, &road_p))
        return NULL;
    /* V = 1, p = 0 is rule 184: the slow model's exact sweep. */
    bool is_random = nasch && !jam_nasch_is_rule184(&spec.nasch);
    spec.kind = is_random ? JAM_SWEEP_RANDOM : road ? JAM_SWEEP_ROAD : JAM_SWEEP_RING;
    if (is_random) {
        if (steps == 0)
            return ext_fail(JAM_EINVAL, "steps: the random model has no periodic regime; "
                            "give the steps to run");
        spec.warmup = steps / 2;
        if (warmup && warmup != Py_None) {
            struct ext_u64 w = { "warmup", 0, steps, 0, false };
            if (!ext_to_u64(warmup, &w))
                return NULL;
            spec.warmup = w.v;
        }
        if (dual)
            return ext_fail(JAM_EINVAL, "dual: the random model has no dual");
    } else if (warmup && warmup != Py_None) {
        return ext_fail(JAM_EINVAL, "warmup: time averages are the random model's");
    }
    spec.model.dual = dual;
    spec.rules.dual = dual;
    if (jam_rows_from_name(rows, &spec.rules.rows) != JAM_OK)
        return ext_fail(JAM_EINVAL, "rows: unknown rows (expected closed, walls or periodic)");
    if (jam_compete_from_name(compete, &spec.rules.compete) != JAM_OK)
        return ext_fail(JAM_EINVAL, "compete: unknown reading (expected occupied or moving)");
    if (n == 0)
        return ext_fail(JAM_EINVAL, "N: the ring needs at least one site");
    if (!road && ((k_obj && k_obj != Py_None) || (lane_obj && lane_obj != Py_None)))
        return ext_fail(JAM_EINVAL, "K: rows need model='road2d'");
    if (road && tracers)
        return ext_fail(JAM_EINVAL, "tracers: tracers follow the 1D models");
    if (!densities)
        return ext_fail(JAM_EINVAL, "densities: give the densities, e.g. "
                        "numpy.linspace(0.05, 0.95, 19)");
    if (!variants(k_obj, lane_obj, &spec))
        return NULL;
    PyObject *seq;
    if (!list_arg(densities, "densities: expected a sequence of densities", &seq))
        return NULL;
    spec.rho_count = (size_t)PySequence_Fast_GET_SIZE(seq);
    if (spec.rho_count > 1000000) {
        Py_DECREF(seq);
        return ext_fail(JAM_ERANGE, "densities: more than 1000000 densities (the CLI's bound)");
    }
    if (spec.rho_count == 0) {
        Py_DECREF(seq);
        return ext_fail(JAM_EINVAL, "densities: give at least one density");
    }
    double *rhos = malloc(spec.rho_count * sizeof *rhos);
    if (!rhos) {
        Py_DECREF(seq);
        return PyErr_NoMemory();
    }
    for (size_t i = 0; i < spec.rho_count; i++) {
        if (!ext_real(PySequence_Fast_GET_ITEM(seq, (Py_ssize_t)i), "densities", 0, 1,
                      &rhos[i])) {
            Py_DECREF(seq);
            free(rhos);
            return NULL;
        }
    }
    Py_DECREF(seq);
    spec.rhos = rhos;
    jam_sweep *sw;
    enum jam_status st = jam_sweep_create(&spec, &sw);
    free(rhos);
    if (st == JAM_ENOMEM)
        return PyErr_Format(PyExc_MemoryError, "sweep: the points need more memory than there "
                            "is");
    if (st != JAM_OK)
        return ext_fail(st, "sweep: a grid that cannot be");
    bool interrupted;
    st = ext_sweep_run(sw, threads, &interrupted);
    /* As in the CLI: a point whose regime was not found has no period;
     * only memory fails the sweep. */
    PyObject *out = NULL;
    if (st == JAM_OK && !interrupted)
        out = is_random ? random_results(sw, tracers) : results(sw, (size_t)n, tracers, road);
    else if (st != JAM_ECANCELED && !interrupted)
        ext_fail(st, "sweep: out of memory");
    jam_sweep_destroy(sw);
    return out;
}
