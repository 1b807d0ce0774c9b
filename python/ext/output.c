/*
 * jamscope._Output: a file written by the library's rules for outputs
 * (jam_output_*, the CLI's): whole or not at all, links written through,
 * /dev/stdout as the redirection.  Python's context manager around it is
 * jamscope._output_file.
 */
#include <errno.h>

#include "ext.h"

typedef struct {
    PyObject_HEAD
    jam_output *out;
    PyObject *path;
} OutputObject;

/* The exception for a failed output: OSError (of errno's subclass, as
 * open() raises) naming the path, ValueError for a name that cannot be. */
static void output_error(PyObject *path, enum jam_status st, const struct jam_output_error *e)
{
    if (st == JAM_EINVAL && e->errnum == 0) {
        PyErr_Format(PyExc_ValueError, "%S: %s", path, e->why);
        return;
    }
    PyObject *msg = PyUnicode_FromFormat("%S: %s", path, e->why);
    PyObject *args = msg ? Py_BuildValue("(iOO)", e->errnum ? e->errnum : EIO, msg, path)
                         : NULL;
    if (args)
        PyErr_SetObject(PyExc_OSError, args);
    Py_XDECREF(args);
    Py_XDECREF(msg);
}

static int output_init(OutputObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "path", NULL };
    PyObject *path;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "U", kwlist, &path))
        return -1;
    if (self->out) {
        PyErr_SetString(PyExc_RuntimeError, "an output is opened once");
        return -1;
    }
    const char *name = PyUnicode_AsUTF8(path);
    if (!name)
        return -1;
    struct jam_output_error err;
    enum jam_status st;
    Py_BEGIN_ALLOW_THREADS
    st = jam_output_open(name, &self->out, &err);
    Py_END_ALLOW_THREADS
    if (st != JAM_OK) {
        output_error(path, st, &err);
        return -1;
    }
    Py_XSETREF(self->path, Py_NewRef(path));
    return 0;
}

static PyObject *output_fileno(OutputObject *self, PyObject *unused)
{
    (void)unused;
    if (!self->out) {
        PyErr_SetString(PyExc_ValueError, "the output is closed");
        return NULL;
    }
    return PyLong_FromLong(fileno(jam_output_stream(self->out)));
}

static PyObject *output_close(OutputObject *self, PyObject *args)
{
    int ok = 1;
    if (!PyArg_ParseTuple(args, "|p", &ok))
        return NULL;
    if (!self->out)
        Py_RETURN_NONE;
    struct jam_output_error err;
    enum jam_status st;
    jam_output *out = self->out;
    self->out = NULL;
    Py_BEGIN_ALLOW_THREADS
    st = jam_output_close(out, ok, &err);
    Py_END_ALLOW_THREADS
    if (ok && st != JAM_OK) {
        output_error(self->path, st, &err);
        return NULL;
    }
    Py_RETURN_NONE;
}

static void output_dealloc(OutputObject *self)
{
    /* Never put in place unless close(True) said so. */
    jam_output_close(self->out, false, NULL);
    Py_XDECREF(self->path);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static PyMethodDef output_methods[] = {
    { "fileno", (PyCFunction)output_fileno, METH_NOARGS, "The descriptor to write." },
    { "close", (PyCFunction)output_close, METH_VARARGS,
      "close(ok=True): puts the file in place (ok) or removes what was written." },
    { NULL, NULL, 0, NULL },
};

PyTypeObject ext_output_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "jamscope._jamscope.Output",
    .tp_basicsize = sizeof(OutputObject),
    .tp_dealloc = (destructor)output_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Output(path): a file written by jamscope's output rules.",
    .tp_methods = output_methods,
    .tp_init = (initproc)output_init,
    .tp_new = PyType_GenericNew,
};

FILE *ext_open_fd(int fd)
{
    int own = dup(fd);
    FILE *fp = own >= 0 ? fdopen(own, "wb") : NULL;
    if (!fp && own >= 0)
        close(own);
    if (!fp)
        PyErr_SetFromErrno(PyExc_OSError);
    return fp;
}

/* Closes the stream, the write error (if any) in why[] as the CLI says it. */
enum jam_status ext_close_fp(FILE *fp, enum jam_status st, char *why, size_t len)
{
    int bad = ferror(fp);
    int e = errno;
    if (fclose(fp) != 0 || bad) {
        if (st == JAM_OK) {
            snprintf(why, len, "write failed: %s", strerror(bad ? e : errno));
            st = JAM_EIO;
        }
    }
    return st;
}

/* format_of(path, given, allowed, what): the library's formats by name
 * (jam_format_pick), allowed a sequence of names, the first the default. */
PyObject *ext_format_of(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *path, *given_obj, *allowed_seq;
    const char *what;
    if (!PyArg_ParseTuple(args, "UOOs", &path, &given_obj, &allowed_seq, &what))
        return NULL;
    const char *given = NULL;
    if (given_obj != Py_None && !(given = PyUnicode_AsUTF8(given_obj)))
        return NULL;
    PyObject *allowed = PySequence_Fast(allowed_seq, "allowed: a sequence of format names");
    if (!allowed)
        return NULL;
    struct jam_format_rule rule = { what, "format", 0, JAM_FORMAT_PNG };
    for (Py_ssize_t i = 0; i < PySequence_Fast_GET_SIZE(allowed); i++) {
        const char *name = PyUnicode_AsUTF8(PySequence_Fast_GET_ITEM(allowed, i));
        enum jam_format f;
        if (!name || jam_format_from_name(name, &f) != JAM_OK) {
            Py_DECREF(allowed);
            if (name)
                PyErr_Format(PyExc_ValueError, "allowed: no format '%s'", name);
            return NULL;
        }
        if (i == 0)
            rule.fallback = f;
        rule.allowed |= 1u << f;
    }
    Py_DECREF(allowed);
    const char *text = PyUnicode_AsUTF8(path);
    if (!text)
        return NULL;
    enum jam_format out;
    struct jam_format_error err;
    if (jam_format_pick(&rule, text, given, &out, &err) != JAM_OK) {
        if (err.about_given)
            PyErr_Format(PyExc_ValueError, "format: %s", err.why);
        else
            PyErr_Format(PyExc_ValueError, "%S: %s", path, err.why);
        return NULL;
    }
    return PyUnicode_FromString(jam_format_name(out));
}
