/*
 * The module: its functions and types, the mapping from statuses to
 * exceptions, and the GIL's release around long work.
 */
#define EXT_IMPORTS_ARRAY
#include "ext.h"

PyObject *ext_fail(enum jam_status st, const char *why)
{
    const char *text = why && why[0] ? why : jam_strerror(st);
    switch (st) {
    case JAM_ENOMEM:
        PyErr_SetString(PyExc_MemoryError, text);
        break;
    case JAM_EIO:
        PyErr_SetString(PyExc_OSError, text);
        break;
    case JAM_ENOTSUP:
        PyErr_SetString(PyExc_NotImplementedError, text);
        break;
    default: /* JAM_EINVAL, JAM_ERANGE, JAM_ELIMIT: the input asks too much */
        PyErr_SetString(PyExc_ValueError, text);
        break;
    }
    return NULL;
}

#define POLL_NS 50000000L

static void later(struct timespec *t)
{
    clock_gettime(CLOCK_MONOTONIC, t);
    t->tv_nsec += POLL_NS;
    if (t->tv_nsec >= 1000000000L) {
        t->tv_nsec -= 1000000000L;
        t->tv_sec++;
    }
}

/* The progress hook of the calling thread (jamscope's progress=), set
 * around a call by _progress(hook): called as hook(done, total) with the
 * GIL held, about every 20 ms; raising stops the call. */
static _Thread_local PyObject *thread_hook;

static PyObject *set_progress(PyObject *mod, PyObject *hook)
{
    (void)mod;
    PyObject *old = thread_hook;
    thread_hook = hook == Py_None ? NULL : Py_NewRef(hook);
    Py_XDECREF(old);
    Py_RETURN_NONE;
}

void ext_release(struct ext_nogil *g)
{
    g->interrupted = false;
    g->finished = false;
    g->progress = thread_hook ? Py_NewRef(thread_hook) : NULL;
    later(&g->next);
    g->state = PyEval_SaveThread();
}

bool ext_poll(struct ext_nogil *g)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec < g->next.tv_sec ||
        (now.tv_sec == g->next.tv_sec && now.tv_nsec < g->next.tv_nsec))
        return g->interrupted;
    PyEval_RestoreThread(g->state);
    g->interrupted = g->interrupted || PyErr_CheckSignals() != 0;
    g->state = PyEval_SaveThread();
    later(&g->next);
    return g->interrupted;
}

bool ext_poll_progress(void *ctx, uint64_t done, uint64_t total)
{
    struct ext_nogil *g = ctx;
    if (!g->progress)
        return ext_poll(g);
    /* The hook on the poll's schedule, and at the end. */
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    bool due = (done == total && !g->finished) || now.tv_sec > g->next.tv_sec ||
               (now.tv_sec == g->next.tv_sec && now.tv_nsec >= g->next.tv_nsec);
    if (!due || g->interrupted)
        return g->interrupted;
    g->finished = g->finished || done == total;
    PyEval_RestoreThread(g->state);
    g->interrupted = PyErr_CheckSignals() != 0;
    if (!g->interrupted) {
        PyObject *r = PyObject_CallFunction(g->progress, "KK", (unsigned long long)done,
                                            (unsigned long long)total);
        /* A hook that raises stops the call, its exception the call's. */
        g->interrupted = !r;
        Py_XDECREF(r);
    }
    g->state = PyEval_SaveThread();
    later(&g->next);
    return g->interrupted;
}

void ext_reacquire(struct ext_nogil *g)
{
    PyEval_RestoreThread(g->state);
    Py_CLEAR(g->progress);
}

static PyObject *version(PyObject *mod, PyObject *unused)
{
    (void)mod;
    (void)unused;
    return PyUnicode_FromString(jam_version());
}

static PyMethodDef functions[] = {
    { "_progress", (PyCFunction)set_progress, METH_O,
      "_progress(hook): the calling thread's progress hook, hook(done, total), or None." },
    { "report", (PyCFunction)(void (*)(void))ext_report, METH_VARARGS | METH_KEYWORDS,
      "report(*, fd, max_n=16, seed=1, random=True) -> list of dicts\n\n"
      "check()'s claims, and the report `jamscope report` writes, to fd (a PDF)." },
    { "figure", (PyCFunction)(void (*)(void))ext_figure, METH_VARARGS | METH_KEYWORDS,
      "figure(kind, *, fd=-1, format='png', model='slow', N=None, seeds=5, ...)\n\n"
      "One of `jamscope plot`'s figures, computed by the library: written to fd\n"
      "(png, pdf or svg), or with fd -1 returned as a dict of its panels and\n"
      "series (numpy arrays)." },
    { "check", (PyCFunction)(void (*)(void))ext_check, METH_VARARGS | METH_KEYWORDS,
      "check(*, max_n=16, seed=1, random=True) -> list of dicts\n\n"
      "The paper's claims, run by the library as `jamscope check` runs them: one\n"
      "dict a row (claim, source, sizes, tried, verdict, kind, section, statement,\n"
      "reading, example, clear, note, gallery, smallest, clearest)." },
    { "sweep", (PyCFunction)(void (*)(void))ext_sweep, METH_VARARGS | METH_KEYWORDS,
      "sweep(model='slow', N=..., densities=..., seeds=1, ...) -> dict of arrays\n\n"
      "The C half of jamscope.sweep (see there)." },
    { "format_of", ext_format_of, METH_VARARGS,
      "format_of(path, given, allowed, what) -> name\n\n"
      "The format `what` writes to `path` (str): its extension, or `given`\n"
      "(None: allowed[0]) for a name that says none; ValueError for a name or\n"
      "format it cannot write." },
    { "open_sweep", (PyCFunction)(void (*)(void))ext_open_sweep, METH_VARARGS | METH_KEYWORDS,
      "open_sweep(model='slow', N=..., alpha=..., beta=..., seeds=1, steps=..., ...)\n\n"
      "The C half of jamscope.sweep(lattice='open') (see there)." },
    { "version", version, METH_NOARGS, "version() -> the C library's version" },
    { NULL, NULL, 0, NULL },
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT,
    .m_name = "jamscope._jamscope",
    .m_doc = "The C extension under jamscope: simulations run in libjamscope.",
    .m_size = -1,
    .m_methods = functions,
};

PyMODINIT_FUNC PyInit__jamscope(void);
PyMODINIT_FUNC PyInit__jamscope(void)
{
    import_array();
    if (PyType_Ready(&ext_sim_type) < 0 || PyType_Ready(&ext_output_type) < 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (!m)
        return NULL;
    Py_INCREF(&ext_sim_type);
    if (PyModule_AddObject(m, "Sim", (PyObject *)&ext_sim_type) < 0) {
        Py_DECREF(&ext_sim_type);
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(&ext_output_type);
    if (PyModule_AddObject(m, "Output", (PyObject *)&ext_output_type) < 0) {
        Py_DECREF(&ext_output_type);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
