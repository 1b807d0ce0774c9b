/*
 * jamscope.check(): the claims of the paper run by the library
 * (jamscope_claims.h), each row a dict with the fields and the verdict of
 * `jamscope check`'s table.  Runs with the GIL released.
 */
#include "ext.h"
#include "jamscope_claims.h"

static PyObject *config_dict(const struct jam_claim_config *c)
{
    static const char *const kinds[] = { "none", "ring", "road", "line" };
    if (c->kind == JAM_CONFIG_NONE)
        Py_RETURN_NONE;
    if (c->kind == JAM_CONFIG_LINE)
        return Py_BuildValue("{s:s,s:s,s:I,s:I}", "kind", kinds[c->kind], "bits", c->bits, "a",
                             c->a, "b", c->b);
    return Py_BuildValue("{s:s,s:s}", "kind", kinds[c->kind], "bits", c->bits);
}

static PyObject *row(const struct jam_claim *c)
{
    static const char *const kinds[] = { "math", "paper", "measured" };
    char sizes[96];
    jam_claim_sizes(c, true, sizes, sizeof sizes);
    PyObject *smallest = c->failed ? config_dict(&c->smallest) : Py_NewRef(Py_None);
    PyObject *clearest = c->failed && c->clear_found ? config_dict(&c->clearest)
                                                     : Py_NewRef(Py_None);
    if (!smallest || !clearest) {
        Py_XDECREF(smallest);
        Py_XDECREF(clearest);
        return NULL;
    }
    return Py_BuildValue(
        "{s:s,s:s,s:s,s:K,s:s,s:s,s:I,s:s,s:z,s:z,s:z,s:z,s:z,s:N,s:N}", "claim", c->text,
        "source", c->source, "sizes", sizes, "tried", (unsigned long long)c->configs, "verdict",
        jam_claim_verdict(c), "kind", kinds[c->kind], "section", c->section, "statement",
        c->statement, "reading", c->reading, "example", c->failed ? c->example : NULL, "clear",
        c->failed && c->clear_found ? c->clear : NULL, "note",
        !c->failed && c->note[0] ? c->note : NULL, "gallery", c->gallery, "smallest", smallest,
        "clearest", clearest);
}

/* check() and report(): the claims run as `check` runs them, and with
 * fd >= 0 the report written there; the rows either way. */
static PyObject *run_claims(PyObject *args, PyObject *kw, bool with_fd)
{
    static char *kwlist[] = { "max_n", "seed", "random", "fd", "html", NULL };
    static char *check_kwlist[] = { "max_n", "seed", "random", NULL };
    struct jam_claims_options opt;
    jam_claims_options_defaults(&opt);
    struct ext_u64 max_n = { "max_n", 1, JAM_CLAIMS_MAX_N, opt.max_n, false },
                   seed = { "seed", 0, UINT64_MAX, opt.seed, false };
    int random = opt.random, fd = -1, html = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, with_fd ? "|$O&O&pip" : "|$O&O&p",
                                     with_fd ? kwlist : check_kwlist,
                                     ext_to_u64, &max_n, ext_to_u64, &seed, &random, &fd,
                                     &html))
        return NULL;
    if (with_fd && fd < 0)
        return ext_fail(JAM_EINVAL, "fd: the report's file descriptor");
    /* As check --max-n N: the tracer claims up to min(N, 14). */
    opt.max_n = (unsigned)max_n.v;
    opt.tracer_max_n = opt.max_n < 14 ? opt.max_n : 14;
    opt.seed = seed.v;
    opt.random = random;
    unsigned count = jam_claim_count();
    struct jam_claim *claims = calloc(count, sizeof *claims);
    if (!claims)
        return ext_fail(JAM_ENOMEM, "check: out of memory");
    FILE *fp = NULL;
    if (with_fd && !(fp = ext_open_fd(fd))) {
        free(claims);
        return NULL;
    }
    enum jam_status st;
    char why[200] = "";
    Py_BEGIN_ALLOW_THREADS
    st = jam_claims_run(&opt, claims);
    if (st != JAM_OK)
        snprintf(why, sizeof why, "%s", jam_strerror(st));
    else if (fp) {
        struct jam_writer to = jam_writer_of_file(fp);
        st = jam_report_paper_to(&to, html ? JAM_FORMAT_HTML : JAM_FORMAT_PDF, &opt, claims,
                                 count, why, sizeof why);
    }
    if (fp)
        st = ext_close_fp(fp, st, why, sizeof why);
    Py_END_ALLOW_THREADS
    PyObject *list = st == JAM_OK ? PyList_New(count) : NULL;
    for (unsigned i = 0; list && i < count; i++) {
        PyObject *r = row(&claims[i]);
        if (!r)
            Py_CLEAR(list);
        else
            PyList_SET_ITEM(list, i, r);
    }
    free(claims);
    if (st != JAM_OK)
        return ext_fail(st, why);
    return list;
}

PyObject *ext_check(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    return run_claims(args, kw, false);
}

PyObject *ext_report(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    return run_claims(args, kw, true);
}
