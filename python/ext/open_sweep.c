/*
 * jamscope.sweep(lattice="open"): the open road's (alpha, beta) grid of
 * `jamscope sweep --lattice open`, run by the library's engine
 * (JAM_SWEEP_OPEN) with the GIL released, into numpy arrays, one entry a
 * point (alpha-major, then beta, then seed).
 */
#include <math.h>

#include "ext.h"

double *ext_rates(PyObject *o, const char *name, size_t most, size_t *count)
{
    if (!o || o == Py_None) {
        PyErr_Format(PyExc_ValueError, "%s: give the open road's rates, e.g. "
                     "numpy.linspace(0.05, 1, 20)", name);
        return NULL;
    }
    PyObject *seq = PySequence_Fast(o, name);
    if (!seq)
        return NULL;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    double *out = n > 0 && (size_t)n <= most ? malloc((size_t)n * sizeof *out) : NULL;
    if (!out) {
        Py_DECREF(seq);
        if (n > 0 && (size_t)n <= most)
            return (double *)PyErr_NoMemory();
        PyErr_Format(PyExc_ValueError, "%s: 1 to %zu rates", name, most);
        return NULL;
    }
    for (Py_ssize_t i = 0; i < n; i++)
        if (!ext_real(PySequence_Fast_GET_ITEM(seq, i), name, 0, 1, &out[i]) ||
            (!(out[i] > 0) && !PyErr_Format(PyExc_ValueError, "%s: rates are in (0, 1]",
                                            name))) {
            Py_DECREF(seq);
            free(out);
            return NULL;
        }
    Py_DECREF(seq);
    *count = (size_t)n;
    return out;
}

static PyObject *columns(const jam_sweep *sw)
{
    size_t c = jam_sweep_points(sw);
    double *cols[6] = { NULL };
    int64_t *seed = NULL;
    static const char *const names[6] = { "alpha", "beta", "current", "current_se",
                                          "bulk_density", "bulk_density_se" };
    PyObject *d = PyDict_New(), *arr[7] = { NULL };
    npy_intp dims[1] = { (npy_intp)c };
    bool ok = d != NULL;
    for (int k = 0; ok && k < 7; k++) {
        arr[k] = PyArray_SimpleNew(1, dims, k < 6 ? NPY_FLOAT64 : NPY_INT64);
        ok = arr[k] != NULL;
        if (ok && k < 6)
            cols[k] = PyArray_DATA((PyArrayObject *)arr[k]);
        else if (ok)
            seed = PyArray_DATA((PyArrayObject *)arr[k]);
    }
    for (size_t i = 0; ok && i < c; i++) {
        const struct jam_sweep_open *r = jam_sweep_open_result(sw, i);
        cols[0][i] = jam_sweep_alpha(sw, i);
        cols[1][i] = jam_sweep_beta(sw, i);
        cols[2][i] = r->current;
        cols[3][i] = r->current_se;
        cols[4][i] = r->bulk_density;
        cols[5][i] = r->bulk_density_se;
        seed[i] = (int64_t)jam_sweep_seed(sw, i);
    }
    for (int k = 0; ok && k < 7; k++)
        ok = PyDict_SetItemString(d, k < 6 ? names[k] : "seed", arr[k]) == 0;
    for (int k = 0; k < 7; k++)
        Py_XDECREF(arr[k]);
    if (!ok)
        Py_CLEAR(d);
    return d;
}

PyObject *ext_open_sweep(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    static char *kwlist[] = { "model", "N", "alpha", "beta", "seeds", "steps", "warmup",
                              "threads", "vmax", "p", "p0", "seed_first", NULL };
    const char *model = jam_model_kind_name(JAM_MODEL_SLOW);
    struct ext_u64 n_arg = { "N", 2, JAM_RING_MAX_SITES, 0, false },
                   seeds_arg = { "seeds", 1, 1u << 20, 1, false },
                   steps_arg = { "steps", 0, EXT_STEPS_MAX, 0, false },
                   threads_arg = { "threads", 0, 1024, 0, false };
    PyObject *alpha = NULL, *beta = NULL, *warmup = NULL, *vmax = NULL, *p = NULL, *p0 = NULL;
    struct ext_u64 first_arg = { "seeds", 0, UINT64_MAX, 0, false };
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sO&OOO&O&OO&OOOO&", kwlist, &model,
                                     ext_to_u64, &n_arg, &alpha, &beta, ext_to_u64, &seeds_arg,
                                     ext_to_u64, &steps_arg, &warmup, ext_to_u64, &threads_arg,
                                     &vmax, &p, &p0, ext_to_u64, &first_arg))
        return NULL;
    if (!n_arg.given)
        return ext_fail(JAM_EINVAL, "N: give the open road's length");
    if (steps_arg.v == 0)
        return ext_fail(JAM_EINVAL, "steps: the open road's sweep needs the steps to run");
    const struct jam_model_entry *entry = ext_model_entry(model);
    if (!entry || entry->road || (entry->has_rule && entry->rule != JAM_RULE_SLOW))
        return ext_fail(JAM_EINVAL, "model: the open road runs 'slow' or 'nasch'");
    struct jam_sweep_config spec;
    jam_sweep_config_defaults(&spec);
    double road_p;
    if (!ext_random_args(model, vmax, p, p0, NULL, &spec.nasch, &road_p))
        return NULL;
    if (!entry->random)
        spec.nasch = (struct jam_nasch_params){ .vmax = 1, .p = 0, .seed = 1 };
    spec.kind = JAM_SWEEP_OPEN;
    spec.n = (size_t)n_arg.v;
    spec.seeds = seeds_arg.v;
    spec.seed_first = first_arg.v;
    spec.steps = steps_arg.v;
    spec.warmup = spec.steps / 2;
    if (warmup && warmup != Py_None) {
        struct ext_u64 w = { "warmup", 0, spec.steps, 0, false };
        if (!ext_to_u64(warmup, &w))
            return NULL;
        spec.warmup = w.v;
    }
    double *alphas = ext_rates(alpha, "alpha", 100000, &spec.alpha_count);
    double *betas = alphas ? ext_rates(beta, "beta", 100000, &spec.beta_count) : NULL;
    if (!betas) {
        free(alphas);
        return NULL;
    }
    spec.alphas = alphas;
    spec.betas = betas;
    jam_sweep *sw;
    enum jam_status st = jam_sweep_create(&spec, &sw);
    free(alphas);
    free(betas);
    if (st != JAM_OK)
        return ext_fail(st, st == JAM_ENOMEM ? "sweep: out of memory" : "sweep: a grid that "
                                                                        "cannot be");
    bool interrupted;
    st = ext_sweep_run(sw, (unsigned)threads_arg.v, &interrupted);
    PyObject *out = NULL;
    if (st == JAM_OK && !interrupted)
        out = columns(sw);
    else if (st != JAM_ECANCELED && !interrupted)
        ext_fail(st, "sweep: out of memory");
    jam_sweep_destroy(sw);
    return out;
}
