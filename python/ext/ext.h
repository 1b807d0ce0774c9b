/*
 * The jamscope Python extension (_jamscope): a thin layer over the public
 * C library.  Every model runs in the library; this layer turns keyword
 * arguments into a jam_sim_config, bit rows into numpy arrays, statuses
 * into exceptions, and runs long work with the GIL released.
 */
#ifndef JAMSCOPE_EXT_H
#define JAMSCOPE_EXT_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#define PY_ARRAY_UNIQUE_SYMBOL jamscope_ARRAY_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#ifndef EXT_IMPORTS_ARRAY
#define NO_IMPORT_ARRAY
#endif
#include <numpy/arrayobject.h>

#include <time.h>

#include "jamscope.h"
#include "jamscope_render.h"

/* A Sim: the simulation, what it was made from, and whether a call is
 * using it with the GIL released (then other threads are refused). */
typedef struct {
    PyObject_HEAD
    jam_sim *sim;
    char *init;            /* the spec, owned: jam_sim copies it, the config does not */
    bool jumps;            /* a ring without tracers: jam_sim_step jumps in O(N) */
    bool busy;
    bool line;
    uint64_t horizon;
    int64_t first;         /* the line: the window's first site */
    unsigned threads;      /* threads=: 1 all on the caller's thread */
    /* What it was made from (save_stats runs it again from t = 0): the
     * names, the spec and the rates a row are the Sim's own copies. */
    struct jam_sim_config cfg;
    char *model, *lattice, *spec;
    double *row_rates;
} SimObject;

extern PyTypeObject ext_sim_type;
/* jamscope._jamscope.Output: a file by the library's output rules (output.c). */
extern PyTypeObject ext_output_type;
/* Runs a sweep on its threads with the GIL released, Ctrl-C stopping it
 * (*interrupted, the exception set) (sweep.c). */
/* A sequence of 1 to `most` rates in (0, 1], malloc'ed; NULL with the
 * error set (None: "give the open road's rates"). */
double *ext_rates(PyObject *o, const char *name, size_t most, size_t *count);
enum jam_status ext_sweep_run(jam_sweep *sw, unsigned threads, bool *interrupted);
/* The open road's sweep (open_sweep.c). */
PyObject *ext_open_sweep(PyObject *mod, PyObject *args, PyObject *kw);
/* format_of(path, given, allowed, what) -> the format's name (output.c). */
PyObject *ext_format_of(PyObject *self, PyObject *args);

/* Long work without the GIL: ext_release, then ext_poll between pieces
 * (it takes the GIL back every 50 ms to run signal handlers, so Ctrl-C
 * stops the work within that), then ext_reacquire. */
struct ext_nogil {
    PyThreadState *state;
    struct timespec next;
    bool interrupted;
    PyObject *progress;   /* this thread's progress hook (a new reference), or NULL */
    bool finished;        /* the hook has seen done == total */
};
void ext_release(struct ext_nogil *g);
/* True when a signal handler raised (KeyboardInterrupt): stop. */
bool ext_poll(struct ext_nogil *g);
/* ext_poll as jam_run_options' progress callback (ctx: the ext_nogil). */
bool ext_poll_progress(void *ctx, uint64_t done, uint64_t total);
void ext_reacquire(struct ext_nogil *g);

/* Numbers checked as the CLI checks them (args.c), for PyArg's "O&":
 * an integer min..max (not a float, not negative, no wrap-around), or a
 * real number lo..hi (not complex, not NaN).  Set name and the bounds,
 * and the default in v; `given` tells whether the keyword came. */
struct ext_u64 {
    const char *name;
    uint64_t min, max, v;
    bool given;
};
int ext_to_u64(PyObject *o, void *arg);
struct ext_real {
    const char *name;
    double lo, hi, v;
    bool given;
};
int ext_to_real(PyObject *o, void *arg);
bool ext_real(PyObject *o, const char *name, double lo, double hi, double *out);
/* A size: None (0 in *out), or an integer 1..max; 0 is ValueError
 * "NAME: why_zero". */
bool ext_size(PyObject *o, const char *name, const char *why_zero, uint64_t max, uint64_t *out);

/* A stream of the caller's descriptor (a dup of it; OSError set on
 * failure), and its close, the write error (if any) in why[] as the CLI
 * says it (no GIL needed). */
FILE *ext_open_fd(int fd);
enum jam_status ext_close_fp(FILE *fp, enum jam_status st, char *why, size_t len);

/* A model's entry in the library's table, by its name (NULL: unknown). */
const struct jam_model_entry *ext_model_entry(const char *name);

/* A figure's format by its name, png, pdf or svg (else ValueError). */
bool ext_figure_format(const char *name, enum jam_figure_format *ff);

/* The CLI's --steps and --width/--height bounds. */
#define EXT_STEPS_MAX (UINT64_C(1) << 60)
#define EXT_SIDE_MAX UINT64_C(0x7fffffff)

/* Sets the Python exception a status stands for (ValueError for bad
 * input, MemoryError, OSError for I/O) with `why`, and returns NULL. */
PyObject *ext_fail(enum jam_status st, const char *why);

/* Claims the Sim for a call that releases the GIL; false (RuntimeError
 * set) when another thread has it. */
bool ext_sim_claim(SimObject *s);
void ext_sim_unclaim(SimObject *s);

/* The current configuration as a new uint8 array: (N,) or (K, N). */
PyObject *ext_state_array(const jam_sim *sim);
/* Unpacks `n` sites of bit row `bits` into bytes 0/1. */
void ext_unpack(const uint64_t *bits, size_t n, uint8_t *out);

/* Sim methods defined beside their helpers. */
PyObject *ext_sim_diagram(SimObject *self, PyObject *args, PyObject *kw);
PyObject *ext_sim_save_diagram(SimObject *self, PyObject *args, PyObject *kw);
PyObject *ext_sim_animate(SimObject *self, PyObject *args, PyObject *kw);
PyObject *ext_sim_stats(SimObject *self, PyObject *args, PyObject *kw);

/* The random models' keywords (random.c): vmax, p, p0, seed (NULL or
 * None: not given) into the params (nasch) or road_p (road2d); false with
 * ValueError set when they do not fit the model. */
bool ext_random_args(const char *model, PyObject *vmax, PyObject *p, PyObject *p0,
                     PyObject *seed, struct jam_nasch_params *params, double *road_p);

/* Module functions. */
PyObject *ext_sweep(PyObject *mod, PyObject *args, PyObject *kw);
PyObject *ext_check(PyObject *mod, PyObject *args, PyObject *kw);
PyObject *ext_report(PyObject *mod, PyObject *args, PyObject *kw);
PyObject *ext_figure(PyObject *mod, PyObject *args, PyObject *kw);

#endif
