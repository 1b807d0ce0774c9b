/*
 * The random models' keywords, shared by Sim and sweep: vmax, p, p0 and
 * seed as the CLI's --vmax, --p, --p0 and --seed (None: not given).
 */
#include <string.h>

#include "ext.h"

static bool probability(PyObject *o, const char *name, double *out)
{
    return ext_real(o, name, 0, 1, out);
}

bool ext_random_args(const char *model, PyObject *vmax, PyObject *p, PyObject *p0,
                     PyObject *seed, struct jam_nasch_params *params, double *road_p)
{
    const struct jam_model_entry *entry = ext_model_entry(model);
    bool nasch = entry && entry->random, road = entry && entry->road;
    bool given[4] = { vmax && vmax != Py_None, p && p != Py_None, p0 && p0 != Py_None,
                      seed && seed != Py_None };
    jam_nasch_params_defaults(params);
    *road_p = 0;
    if (!nasch && !road && (given[0] || given[1] || given[2] || given[3])) {
        PyErr_SetString(PyExc_ValueError, "model: vmax, p, p0 and seed are the random models' "
                                          "(model='nasch', or 'road2d' with p)");
        return false;
    }
    if (road && (given[0] || given[2])) {
        PyErr_SetString(PyExc_ValueError, given[0] ? "vmax: the road brakes with p alone"
                                                   : "p0: the road brakes with p alone");
        return false;
    }
    if (given[0]) {
        struct ext_u64 v = { "vmax", 1, JAM_NASCH_VMAX, 0, false };
        if (!ext_to_u64(vmax, &v))
            return false;
        params->vmax = (unsigned)v.v;
    }
    if (given[1] && !probability(p, "p", road ? road_p : &params->p))
        return false;
    if (given[2]) {
        if (!probability(p0, "p0", &params->p0))
            return false;
        params->slow_to_start = true;
    }
    if (given[3]) {
        struct ext_u64 s = { "seed", 0, UINT64_MAX, 0, false };
        if (!ext_to_u64(seed, &s))
            return false;
        params->seed = s.v;
    }
    return true;
}
