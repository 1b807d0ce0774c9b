/*
 * Python's numbers checked before they reach C: PyArg's "K" and "I" take
 * -1 as 2^64 - 1 and 2^64 as 0 without a word, and float() takes the real
 * part of a complex number.  Each converter here refuses what the CLI
 * refuses for the same option, with the CLI's message, naming the
 * keyword.
 */
#include <stdio.h>

#include "ext.h"

int ext_to_u64(PyObject *o, void *p)
{
    struct ext_u64 *a = p;
    if (PyFloat_Check(o) || PyComplex_Check(o) || PyUnicode_Check(o) || !PyIndex_Check(o)) {
        PyErr_Format(PyExc_TypeError, "%s: expected an integer, got %.80s", a->name,
                     Py_TYPE(o)->tp_name);
        return 0;
    }
    PyObject *i = PyNumber_Index(o);
    if (!i)
        return 0;
    int overflow = 0;
    long long small = PyLong_AsLongLongAndOverflow(i, &overflow);
    if (small == -1 && PyErr_Occurred()) {
        Py_DECREF(i);
        return 0;
    }
    if (overflow < 0 || (!overflow && small < 0)) {
        PyErr_Format(PyExc_ValueError, "%s: %S is not a non-negative integer", a->name, i);
        Py_DECREF(i);
        return 0;
    }
    unsigned long long v = overflow ? PyLong_AsUnsignedLongLong(i) : (unsigned long long)small;
    if (PyErr_Occurred() || v > a->max) {
        PyErr_Clear();
        PyErr_Format(PyExc_ValueError, "%s: %S is too large (at most %llu)", a->name, i,
                     (unsigned long long)a->max);
        Py_DECREF(i);
        return 0;
    }
    if (v < a->min) {
        PyErr_Format(PyExc_ValueError, "%s: %S is too small (at least %llu)", a->name, i,
                     (unsigned long long)a->min);
        Py_DECREF(i);
        return 0;
    }
    Py_DECREF(i);
    a->v = v;
    a->given = true;
    return 1;
}

bool ext_real(PyObject *o, const char *name, double lo, double hi, double *out)
{
    if (PyComplex_Check(o) || PyArray_IsScalar(o, ComplexFloating) || PyUnicode_Check(o) ||
        PyBool_Check(o)) {
        PyErr_Format(PyExc_TypeError, "%s: expected a real number, got %.80s", name,
                     Py_TYPE(o)->tp_name);
        return false;
    }
    double v = PyFloat_AsDouble(o);
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        PyErr_Format(PyExc_TypeError, "%s: expected a real number, got %.80s", name,
                     Py_TYPE(o)->tp_name);
        return false;
    }
    if (!(v >= lo && v <= hi)) {
        char range[80]; /* PyErr_Format has no %g */
        snprintf(range, sizeof range, "[%g, %g]", lo, hi);
        PyErr_Format(PyExc_ValueError, "%s: %R is not a number in %s", name, o, range);
        return false;
    }
    *out = v;
    return true;
}

int ext_to_real(PyObject *o, void *p)
{
    struct ext_real *a = p;
    if (!ext_real(o, a->name, a->lo, a->hi, &a->v))
        return 0;
    a->given = true;
    return 1;
}

bool ext_size(PyObject *o, const char *name, const char *why_zero, uint64_t max, uint64_t *out)
{
    *out = 0;
    if (!o || o == Py_None)
        return true;
    struct ext_u64 a = { name, 0, max, 0, false };
    if (!ext_to_u64(o, &a))
        return false;
    if (a.v == 0) {
        PyErr_Format(PyExc_ValueError, "%s: %s", name, why_zero);
        return false;
    }
    *out = a.v;
    return true;
}

bool ext_figure_format(const char *name, enum jam_figure_format *ff)
{
    static const char *const names[] = { "png", "pdf", "svg" };
    for (int i = 0; i < 3; i++)
        if (strcmp(name, names[i]) == 0) {
            *ff = (enum jam_figure_format)i;
            return true;
        }
    ext_fail(JAM_EINVAL, "format: expected png, pdf or svg");
    return false;
}

const struct jam_model_entry *ext_model_entry(const char *name)
{
    enum jam_model_kind kind;
    return jam_model_kind_from_name(name, &kind) == JAM_OK ? jam_model_entry_of(kind) : NULL;
}
