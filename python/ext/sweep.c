/*
 * jamscope.sweep: the density sweep of `jamscope sweep`, point for point
 * (jam_sweep_point and jam_sweep_road_point), on threads with the GIL
 * released, into numpy arrays keyed as the CLI's CSV columns.
 */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

#include "ext.h"

#define VARIANTS 16

struct sweep {
    struct jam_model model;
    bool road;
    struct jam_road_rules rules;
    size_t ks[VARIANTS], k_count;
    enum jam_lane_change lanes[VARIANTS];
    size_t lane_count;
    size_t n;
    double *rhos;
    size_t rho_count;
    uint64_t seeds, steps;
    bool tracers;
    /* The random model: time averages from `warmup` on, in random. */
    bool is_random;
    struct jam_nasch_params nasch;
    uint64_t warmup;
    struct jam_sweep_random *random;
    struct jam_sweep_result *results;
    enum jam_status *status;
    size_t total;
    atomic_size_t next, done;
    atomic_bool cancel;
    /* The caller and every worker hold a reference; the last frees it,
     * so an interrupted caller returns at once while the points under
     * way finish on their own. */
    atomic_uint refs;
};

static void sweep_release(struct sweep *sw)
{
    if (atomic_fetch_sub(&sw->refs, 1) != 1)
        return;
    free(sw->rhos);
    free(sw->results);
    free(sw->random);
    free(sw->status);
    free(sw);
}

/* Point i: variant-major (K, then lane rule), then density, then seed. */
static size_t point_k(const struct sweep *sw, size_t i)
{
    return sw->road ? sw->ks[i / (sw->rho_count * sw->seeds) / sw->lane_count] : 1;
}

static enum jam_lane_change point_lanes(const struct sweep *sw, size_t i)
{
    return sw->road ? sw->lanes[i / (sw->rho_count * sw->seeds) % sw->lane_count]
                    : JAM_LANE_LEFT_FIRST;
}

static double point_rho(const struct sweep *sw, size_t i)
{
    return sw->rhos[(i / sw->seeds) % sw->rho_count];
}

static void work(struct sweep *sw)
{
    for (;;) {
        size_t i = atomic_fetch_add(&sw->next, 1);
        if (i >= sw->total || atomic_load(&sw->cancel))
            break;
        uint64_t seed = 1 + i % sw->seeds;
        if (sw->is_random) {
            sw->status[i] = jam_sweep_random_point(&sw->nasch, sw->n, point_rho(sw, i), JAM_START_RANDOM, seed,
                                                   sw->warmup, sw->steps, sw->tracers,
                                                   &sw->random[i]);
        } else if (sw->road) {
            struct jam_road_rules rules = sw->rules;
            rules.lanes = point_lanes(sw, i);
            sw->status[i] = jam_sweep_road_point(&rules, sw->n, point_k(sw, i), point_rho(sw, i),
                                                 seed, sw->steps, &sw->results[i]);
        } else {
            sw->status[i] = jam_sweep_point(&sw->model, sw->n, point_rho(sw, i), seed, sw->steps,
                                            sw->tracers, &sw->results[i]);
        }
        atomic_fetch_add(&sw->done, 1);
    }
}

static void *worker(void *arg)
{
    work(arg);
    sweep_release(arg);
    return NULL;
}

/* Runs every point on `threads` detached threads while this one polls for
 * Ctrl-C; false when interrupted (the workers stop after their point). */
static bool run(struct sweep *sw, unsigned threads)
{
    struct ext_nogil g;
    ext_release(&g);
    unsigned started = 0;
    atomic_fetch_add(&sw->refs, threads);
    for (; started < threads; started++) {
        pthread_t id;
        if (pthread_create(&id, NULL, worker, sw) != 0)
            break;
        pthread_detach(id);
    }
    atomic_fetch_sub(&sw->refs, threads - started);
    if (started == 0)
        work(sw);
    while (atomic_load(&sw->done) < sw->total) {
        if (ext_poll(&g)) {
            atomic_store(&sw->cancel, true);
            break;
        }
        usleep(5000);
    }
    ext_reacquire(&g);
    return !g.interrupted;
}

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
static PyObject *random_results(const struct sweep *sw)
{
    size_t c = sw->total;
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
    PyObject *a_fw = sw->tracers ? array(NPY_FLOAT64, c, (void **)&fw) : NULL;
    PyObject *a_bw = sw->tracers ? array(NPY_FLOAT64, c, (void **)&bw) : NULL;
    bool ok = d && a_rho && a_seed && a_v && a_flow && a_vse && a_fse && a_m &&
              (!sw->tracers || (a_fw && a_bw));
    for (size_t i = 0; ok && i < c; i++) {
        const struct jam_sweep_random *r = &sw->random[i];
        rho[i] = point_rho(sw, i);
        seed[i] = (int64_t)(1 + i % sw->seeds);
        v[i] = r->velocity;
        flow[i] = r->flow;
        vse[i] = r->velocity_se;
        fse[i] = r->flow_se;
        m[i] = (int64_t)r->m;
        if (sw->tracers) {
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

static PyObject *results(const struct sweep *sw)
{
    static PyObject *fraction;
    if (!fraction) {
        PyObject *m = PyImport_ImportModule("fractions");
        fraction = m ? PyObject_GetAttrString(m, "Fraction") : NULL;
        Py_XDECREF(m);
        if (!fraction)
            return NULL;
    }
    size_t c = sw->total;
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
    PyObject *a_fw = sw->tracers ? array(NPY_FLOAT64, c, (void **)&fw) : NULL;
    PyObject *a_bw = sw->tracers ? array(NPY_FLOAT64, c, (void **)&bw) : NULL;
    PyObject *a_k = sw->road ? array(NPY_INT64, c, (void **)&k) : NULL;
    PyObject *a_lane = sw->road ? PyList_New((Py_ssize_t)c) : NULL;
    bool ok = d && a_rho && a_seed && a_v && a_flow && a_tr && a_per && a_m && a_exact &&
              (!sw->tracers || (a_fw && a_bw)) && (!sw->road || (a_k && a_lane));
    for (size_t i = 0; ok && i < c; i++) {
        const struct jam_sweep_result *r = &sw->results[i];
        rho[i] = point_rho(sw, i);
        seed[i] = (int64_t)(1 + i % sw->seeds);
        v[i] = r->v_den ? (double)r->v_num / (double)r->v_den : 0;
        flow[i] = (double)r->m / ((double)sw->n * (double)point_k(sw, i)) * v[i];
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
        if (sw->tracers) {
            fw[i] = r->tracers ? (double)r->fw_num / (double)r->fw_den : NAN;
            bw[i] = r->tracers ? (double)r->bw_num / (double)r->bw_den : NAN;
        }
        if (sw->road) {
            k[i] = (int64_t)point_k(sw, i);
            PyList_SET_ITEM(a_lane, (Py_ssize_t)i,
                            PyUnicode_FromString(jam_lane_change_name(point_lanes(sw, i))));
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
static bool variants(PyObject *k_obj, PyObject *lane_obj, struct sweep *sw)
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
        if (!s || jam_lane_change_parse(s, &l) != JAM_OK) {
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

PyObject *ext_sweep(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    static char *kwlist[] = { "model", "N", "densities", "seeds", "steps", "tracers", "dual",
                              "K", "lane_change", "rows", "threads", "vmax", "p", "p0",
                              "warmup", "compete", NULL };
    const char *model = "slow", *rows = "closed", *compete = "occupied";
    struct ext_u64 n_arg = { "N", 0, JAM_RING_MAX_SITES, 0, false },
                   seeds_arg = { "seeds", 1, 1u << 20, 1, false },
                   steps_arg = { "steps", 0, EXT_STEPS_MAX, 0, false },
                   threads_arg = { "threads", 0, 1024, 0, false };
    PyObject *densities = NULL, *k_obj = NULL, *lane_obj = NULL;
    int tracers = 0, dual = 0;
    PyObject *vmax = NULL, *p = NULL, *p0 = NULL, *warmup = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sO&OO&O&ppOOsO&OOOOs", kwlist, &model,
                                     ext_to_u64, &n_arg, &densities, ext_to_u64, &seeds_arg,
                                     ext_to_u64, &steps_arg, &tracers, &dual, &k_obj, &lane_obj,
                                     &rows, ext_to_u64, &threads_arg, &vmax, &p, &p0, &warmup,
                                     &compete))
        return NULL;
    uint64_t n = n_arg.v, seeds = seeds_arg.v, steps = steps_arg.v;
    unsigned threads = (unsigned)threads_arg.v;
    struct sweep spec = { .n = (size_t)n, .seeds = seeds, .steps = steps, .tracers = tracers };
    spec.road = strcmp(model, "road2d") == 0;
    bool nasch = strcmp(model, "nasch") == 0;
    if (!spec.road && !nasch && jam_rule_from_name(model, &spec.model.rule) != JAM_OK) {
        PyErr_Format(PyExc_ValueError, "model: unknown model '%s' (expected slow, speedy, "
                     "road2d or nasch)", model);
        return NULL;
    }
    double road_p;
    if (spec.road && p && p != Py_None)
        return ext_fail(JAM_EINVAL, "p: the braking road's sweep is not there yet; use Sim");
    if (!ext_random_args(model, vmax, p, p0, NULL, &spec.nasch, &road_p))
        return NULL;
    /* V = 1, p = 0 is rule 184: the slow model's exact sweep. */
    spec.is_random = nasch && !jam_nasch_is_rule184(&spec.nasch);
    if (spec.is_random) {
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
    jam_road_rules_defaults(&spec.rules);
    spec.rules.dual = dual;
    if (jam_rows_parse(rows, &spec.rules.rows) != JAM_OK)
        return ext_fail(JAM_EINVAL, "rows: unknown rows (expected closed, walls or periodic)");
    if (jam_compete_parse(compete, &spec.rules.compete) != JAM_OK)
        return ext_fail(JAM_EINVAL, "compete: unknown reading (expected occupied or moving)");
    if (n == 0)
        return ext_fail(JAM_EINVAL, "N: the ring needs at least one site");
    if (seeds == 0)
        return ext_fail(JAM_EINVAL, "seeds: at least 1");
    if (!spec.road && ((k_obj && k_obj != Py_None) || (lane_obj && lane_obj != Py_None)))
        return ext_fail(JAM_EINVAL, "K: rows need model='road2d'");
    if (spec.road && tracers)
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
    size_t variant_count = spec.road ? spec.k_count * spec.lane_count : 1;
    spec.total = variant_count * spec.rho_count * (size_t)spec.seeds;
    struct sweep *sw = calloc(1, sizeof *sw);
    if (sw) {
        *sw = spec;
        atomic_init(&sw->refs, 1);
        atomic_init(&sw->next, 0);
        atomic_init(&sw->done, 0);
        atomic_init(&sw->cancel, false);
        sw->rhos = calloc(spec.rho_count ? spec.rho_count : 1, sizeof *sw->rhos);
        sw->results = calloc(spec.total ? spec.total : 1, sizeof *sw->results);
        sw->status = calloc(spec.total ? spec.total : 1, sizeof *sw->status);
        if (spec.is_random)
            sw->random = calloc(spec.total ? spec.total : 1, sizeof *sw->random);
    }
    PyObject *out = NULL;
    if (!sw || !sw->rhos || !sw->results || !sw->status || (spec.is_random && !sw->random)) {
        Py_DECREF(seq);
        PyErr_Format(PyExc_MemoryError, "sweep: %zu points need more memory than there is",
                     spec.total);
        goto done;
    }
    for (size_t i = 0; i < sw->rho_count; i++) {
        double r;
        if (!ext_real(PySequence_Fast_GET_ITEM(seq, (Py_ssize_t)i), "densities", 0, 1, &r)) {
            Py_DECREF(seq);
            goto done;
        }
        sw->rhos[i] = r;
    }
    Py_DECREF(seq);
    if (!threads) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (unsigned)cores : 1;
    }
    if (threads > sw->total)
        threads = sw->total ? (unsigned)sw->total : 1;
    if (!run(sw, threads))
        goto done;
    /* As in the CLI: a point whose regime was not found has no period;
     * only memory fails the sweep. */
    for (size_t i = 0; i < sw->total; i++)
        if (sw->status[i] == JAM_ENOMEM) {
            PyErr_NoMemory();
            goto done;
        }
    out = sw->is_random ? random_results(sw) : results(sw);
done:
    if (sw)
        sweep_release(sw);
    return out;
}
