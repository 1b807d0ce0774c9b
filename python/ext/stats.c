/*
 * Sim.save_stats: `jamscope stats` of the Sim's configuration from t = 0,
 * written by the library's stats table (jam_stats_write) into a file the
 * Python side opened by the output rules.  The Sim itself is not moved:
 * the table runs two fresh simulations made from what it was made from.
 */
#include "ext.h"

PyObject *ext_sim_stats(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *kwlist[] = { "fd", "steps", "json", "warmup", "search", "cycle_limit", NULL };
    int fd, json = 0, search = 1;
    struct ext_u64 steps = { "steps", 0, EXT_STEPS_MAX, 0, false },
                   limit = { "cycle_limit", 0, EXT_STEPS_MAX, 0, false };
    PyObject *warmup = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "iO&|pOpO&", kwlist, &fd, ext_to_u64, &steps,
                                     &json, &warmup, &search, ext_to_u64, &limit))
        return NULL;
    if (!self->sim)
        return ext_fail(JAM_EINVAL, "this Sim was not made");
    struct jam_stats_options o;
    jam_stats_options_defaults(&o);
    o.json = json;
    o.steps = steps.v;
    o.search = search;
    o.cycle_limit = limit.v;
    if (warmup && warmup != Py_None) {
        struct ext_u64 w = { "warmup", 0, EXT_STEPS_MAX, 0, false };
        if (!ext_to_u64(warmup, &w))
            return NULL;
        if (w.v > o.steps)
            return PyErr_Format(PyExc_ValueError, "warmup: T0=%llu is past the last step "
                                "T=%llu", (unsigned long long)w.v, (unsigned long long)o.steps);
        o.averages = true;
        o.warmup = w.v;
    }
    struct jam_open_flow flow;
    bool road = jam_sim_is_road(self->sim), line = jam_sim_is_line(self->sim),
         open = jam_sim_open_flow(self->sim, &flow) == JAM_OK;
    if (road && o.averages && !open)
        return ext_fail(JAM_EINVAL, "warmup: time averages are for the 1D models and the "
                                    "open road");
    struct jam_sim_config cfg = self->cfg;
    /* The line's window is exact for the steps taken: the CLI's horizon. */
    if (line)
        cfg.horizon = o.steps ? o.steps : 1;
    const struct jam_nasch_params *np = jam_sim_nasch(self->sim);
    bool random = (np && !jam_nasch_is_rule184(np)) || (road && cfg.road_p > 0) || open;
    jam_sim *sim = NULL, *x0 = NULL;
    enum jam_status st = jam_sim_create(&cfg, &sim);
    /* The orbit's summary from t = 0 (a ring, a road; the line has none). */
    if (st == JAM_OK && (road || (!line && !random)))
        st = jam_sim_create(&cfg, &x0);
    if (st != JAM_OK) {
        jam_sim_destroy(sim);
        return ext_fail(st, "save_stats: the Sim cannot be made again");
    }
    FILE *fp = ext_open_fd(fd);
    if (!fp) {
        jam_sim_destroy(x0);
        jam_sim_destroy(sim);
        return NULL;
    }
    struct jam_error err = { "", "" };
    char why[sizeof err.what + sizeof err.why + 2] = "";
    Py_BEGIN_ALLOW_THREADS
    st = jam_stats_write(&cfg, sim, x0, &o, fp, &err);
    if (fflush(fp) != 0 && st == JAM_OK)
        st = JAM_EIO;
    if (st != JAM_OK && err.what[0])
        snprintf(why, sizeof why, "%s: %s", err.what, err.why);
    else if (st != JAM_OK && st != JAM_EIO)
        snprintf(why, sizeof why, "%s", jam_sim_error(sim)->why);
    Py_END_ALLOW_THREADS
    fclose(fp);
    jam_sim_destroy(x0);
    jam_sim_destroy(sim);
    if (st != JAM_OK)
        return ext_fail(st, why[0] ? why : "save_stats: the file could not be written");
    Py_RETURN_NONE;
}
