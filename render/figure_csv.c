/*
 * A sweep's CSV read back into a figure (plot --from, Python's
 * plot(from_csv=)).  The files are the user's, so every line is checked:
 * its length, its fields as finite numbers in range, the grid they fill.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"

static enum jam_status bad(char *why, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, len, fmt, ap);
    va_end(ap);
    return JAM_EINVAL;
}

static enum jam_status bad_nomem(char *why, size_t len)
{
    snprintf(why, len, "out of memory");
    return JAM_ENOMEM;
}

/* Column `name` of a CSV header split at commas, or -1. */
static int column(char *const *cols, int count, const char *name)
{
    for (int i = 0; i < count; i++)
        if (strcmp(cols[i], name) == 0)
            return i;
    return -1;
}

static int split(char *line, char **cols, int max)
{
    int n = 0;
    line[strcspn(line, "\r\n")] = '\0';
    for (char *p = line; n < max;) {
        cols[n++] = p;
        p = strchr(p, ',');
        if (!p)
            break;
        *p++ = '\0';
    }
    return n;
}

/* A CSV field as a number: all of it, finite; an empty one is a value the
 * sweep did not measure (0 in the means, as the sweep's own plot has it). */
static bool csv_number(const char *text, double *out)
{
    char *end;
    if (!text[0]) {
        *out = 0;
        return true;
    }
    *out = strtod(text, &end);
    return !*end && isfinite(*out);
}

/* Longer than any row a sweep writes: not a sweep's CSV. */
#define CSV_LINE_MAX 4096

/* A line of at most CSV_LINE_MAX bytes into buf (CSV_LINE_MAX + 2): its
 * length, -1 at the end, or -2 for one too long or holding a NUL byte
 * (read no further: a stream without newlines never fills memory). */
static long csv_line(FILE *fp, char *buf)
{
    if (!fgets(buf, CSV_LINE_MAX + 2, fp))
        return -1;
    size_t n = strlen(buf);
    bool whole = n > 0 && buf[n - 1] == '\n';
    /* Without its newline it is the file's last line, unless the buffer
     * filled or a NUL byte cut it short. */
    if (n > CSV_LINE_MAX || (!whole && !feof(fp)))
        return -2;
    return (long)n;
}

/* The next row of a CSV after its header: 1 with it in line, 0 at the
 * end, or -1 with why[] (a line too long or not text).  Blank lines and
 * comments are passed over. */
static int next_row(FILE *fp, char *line, unsigned long *lineno, char *why, size_t len)
{
    for (;;) {
        long got = csv_line(fp, line);
        ++*lineno;
        if (got == -1)
            return 0;
        if (got < 0) {
            bad(why, len, "line %lu: not a row of a sweep's CSV (too long, or not text)",
                *lineno);
            return -1;
        }
        if (line[0] && line[0] != '\n' && line[0] != '#')
            return 1;
    }
}

/* A density sweep's CSV as the figure's data: per density, the mean
 * velocity and flow, or the mean |speed| of the two tracers. */
static enum jam_status from_points(FILE *fp, bool tracer, jam_figure **fig, char *why,
                                   size_t len)
{
    char line[CSV_LINE_MAX + 2], *cols[64], first_variant[64] = "";
    size_t rows = 0, room = 0;
    enum jam_status rc = JAM_OK;
    int ci[6] = { -1, -1, -1, -1, -1, -1 }; /* rho, v, fw, bw, K, lanes */
    double *rho = NULL, *v = NULL, *fw = NULL, *bw = NULL;
    size_t *count = NULL;
    long got = csv_line(fp, line);
    if (got == -1) {
        rc = bad(why, len, "empty: not a sweep's CSV");
        goto done;
    }
    if (got < 0) {
        rc = bad(why, len, "line 1: not a sweep's CSV header");
        goto done;
    }
    int nc = split(line, cols, 64);
    static const char *const names[6] = { "rho", "velocity", "tracer_forward",
                                          "tracer_backward", "K", "lane_change" };
    for (int i = 0; i < 6; i++)
        ci[i] = column(cols, nc, names[i]);
    if (ci[0] < 0 && (ci[0] = column(cols, nc, "density")) < 0)
        ci[0] = -1;
    if (ci[0] < 0 || ci[1] < 0) {
        rc = bad(why, len, "not a sweep's CSV: no rho and velocity columns");
        goto done;
    }
    const bool random = column(cols, nc, "seeds") >= 0;
    if (tracer && (ci[2] < 0 || ci[3] < 0)) {
        rc = bad(why, len, "no tracer columns: sweep with --tracer for this plot");
        goto done;
    }
    unsigned long lineno = 1;
    for (int more; (more = next_row(fp, line, &lineno, why, len)) != 0;) {
        if (more < 0) {
            rc = JAM_EINVAL;
            goto done;
        }
        int n = split(line, cols, 64);
        int need = ci[0] > ci[1] ? ci[0] : ci[1];
        for (int i = 2; i < 6; i++)
            need = ci[i] > need ? ci[i] : need;
        double r = NAN;
        if (n <= need || !cols[ci[0]][0] || !csv_number(cols[ci[0]], &r) || !(r >= 0 && r <= 1)) {
            rc = bad(why, len, "line %lu: not a row of this sweep", lineno);
            goto done;
        }
        /* One road variant a plot: the first K and lane-change rule. */
        if (ci[4] >= 0) {
            char variant[64];
            snprintf(variant, sizeof variant, "%s,%s", cols[ci[4]],
                     ci[5] >= 0 ? cols[ci[5]] : "");
            if (!first_variant[0])
                snprintf(first_variant, sizeof first_variant, "%s", variant);
            else if (strcmp(variant, first_variant) != 0) {
                rc = bad(why, len, "a plot shows one K and lane-change rule; this "
                         "CSV holds several (sweep one variant)");
                goto done;
            }
        }
        if (!rows || rho[rows - 1] != r) {
            if (rows == room) {
                room = room ? 2 * room : 64;
                double *g[4] = { realloc(rho, room * sizeof *rho), NULL, NULL, NULL };
                if (g[0])
                    rho = g[0];
                g[1] = realloc(v, room * sizeof *v);
                if (g[1])
                    v = g[1];
                g[2] = realloc(fw, room * sizeof *fw);
                if (g[2])
                    fw = g[2];
                g[3] = realloc(bw, room * sizeof *bw);
                if (g[3])
                    bw = g[3];
                size_t *c = realloc(count, room * sizeof *count);
                if (c)
                    count = c;
                if (!g[0] || !g[1] || !g[2] || !g[3] || !c) {
                    rc = bad_nomem(why, len);
                    goto done;
                }
            }
            rho[rows] = r;
            v[rows] = fw[rows] = bw[rows] = 0;
            count[rows++] = 0;
        }
        size_t k = rows - 1;
        double vel, f = 0, b = 0;
        if (!csv_number(cols[ci[1]], &vel) || vel < 0 ||
            (tracer && (!csv_number(cols[ci[2]], &f) || !csv_number(cols[ci[3]], &b)))) {
            rc = bad(why, len, "line %lu: a velocity or tracer speed that is not a "
                     "finite number", lineno);
            goto done;
        }
        v[k] += vel;
        if (tracer) {
            fw[k] += fabs(f);
            bw[k] += fabs(b);
        }
        count[k]++;
    }
    if (!rows) {
        rc = bad(why, len, "no rows");
        goto done;
    }
    for (size_t k = 0; k < rows; k++) {
        double mean = (tracer ? fw[k] : v[k]) / (double)count[k];
        fw[k] = tracer ? bw[k] / (double)count[k] : v[k] / (double)count[k] * rho[k];
        v[k] = mean;
    }
    rc = jam_figure_from_points(tracer ? JAM_FIGURE_TRACER : JAM_FIGURE_FUNDAMENTAL, random,
                                rows, rho, v, fw, fig, why, len);
done:
    free(rho);
    free(v);
    free(fw);
    free(bw);
    free(count);
    return rc;
}


/* The open sweep's columns the phase diagram reads; the model's are
 * optional (a CSV from before they were written has no exact panels). */
enum { PH_ALPHA, PH_BETA, PH_J, PH_JSE, PH_RHO, PH_N, PH_VMAX, PH_P, PH_P0, PH_COLUMNS };
static const char *const phase_names[PH_COLUMNS] = {
    "alpha", "beta", "current", "current_se", "bulk_density", "N", "vmax", "p", "p0",
};
/* The grid's most points: 1000 rates an axis. */
#define PHASE_ROWS_MAX 1000000

struct phase_rows {
    size_t count, room;
    double *v[PH_COLUMNS];
};

static bool phase_grow(struct phase_rows *r)
{
    if (r->count < r->room)
        return true;
    size_t room = r->room ? 2 * r->room : 256;
    for (int c = 0; c < PH_COLUMNS; c++) {
        double *g = realloc(r->v[c], room * sizeof *g);
        if (!g)
            return false;
        r->v[c] = g;
    }
    r->room = room;
    return true;
}

/* The model all rows name, or false where they are missing or differ. */
static bool phase_model(const struct phase_rows *r, const int *ci,
                        struct jam_nasch_params *model, size_t *n)
{
    if (ci[PH_N] < 0 || ci[PH_VMAX] < 0 || ci[PH_P] < 0)
        return false;
    for (size_t i = 1; i < r->count; i++)
        for (int c = PH_N; c < PH_COLUMNS; c++)
            if (ci[c] >= 0 && !(r->v[c][i] == r->v[c][0] ||
                                (isnan(r->v[c][i]) && isnan(r->v[c][0]))))
                return false;
    double vmax = r->v[PH_VMAX][0], p = r->v[PH_P][0], p0 = ci[PH_P0] >= 0 ? r->v[PH_P0][0]
                                                                             : NAN;
    if (!(vmax >= 1 && vmax <= 1000 && vmax == floor(vmax)) || !(p >= 0 && p <= 1))
        return false;
    jam_nasch_params_defaults(model);
    model->vmax = (unsigned)vmax;
    model->p = p;
    model->slow_to_start = !isnan(p0);
    model->p0 = isnan(p0) ? 0 : p0;
    *n = r->v[PH_N][0] >= 2 ? (size_t)r->v[PH_N][0] : 0;
    return true;
}

static enum jam_status from_phase(FILE *fp, jam_figure **fig, char *why, size_t len)
{
    char line[CSV_LINE_MAX + 2], *cols[64];
    struct phase_rows rows = { 0 };
    enum jam_status rc = JAM_OK;
    int ci[PH_COLUMNS];
    long got = csv_line(fp, line);
    if (got < 0) {
        rc = bad(why, len, "%s", got == -1 ? "empty: not an open sweep's CSV"
                                            : "line 1: not an open sweep's CSV header");
        goto done;
    }
    int nc = split(line, cols, 64), need = 0;
    for (int c = 0; c < PH_COLUMNS; c++) {
        ci[c] = column(cols, nc, phase_names[c]);
        need = ci[c] > need ? ci[c] : need;
    }
    for (int c = PH_ALPHA; c <= PH_RHO; c++)
        if (ci[c] < 0) {
            rc = bad(why, len, "not an open road's sweep (sweep --lattice open): "
                     "no %s column", phase_names[c]);
            goto done;
        }
    unsigned long lineno = 1;
    for (int more; (more = next_row(fp, line, &lineno, why, len)) != 0;) {
        if (more < 0) {
            rc = JAM_EINVAL;
            goto done;
        }
        if (rows.count == PHASE_ROWS_MAX) {
            rc = bad(why, len, "more than %d points", PHASE_ROWS_MAX);
            goto done;
        }
        if (!phase_grow(&rows)) {
            rc = bad_nomem(why, len);
            goto done;
        }
        if (split(line, cols, 64) <= need) {
            rc = bad(why, len, "line %lu: fewer fields than the header", lineno);
            goto done;
        }
        for (int c = 0; c < PH_COLUMNS; c++) {
            double x = NAN;
            /* The measurements must be there; an empty model field is
             * one not set (p0 without slow-to-start). */
            bool ok = ci[c] < 0 || (c > PH_RHO && !cols[ci[c]][0]) ||
                      (cols[ci[c]][0] && csv_number(cols[ci[c]], &x));
            if (!ok) {
                rc = bad(why, len, "line %lu: %s is not a finite number", lineno,
                              phase_names[c]);
                goto done;
            }
            rows.v[c][rows.count] = x;
        }
        rows.count++;
    }
    struct jam_nasch_params model;
    size_t n = 0;
    bool known = rows.count && phase_model(&rows, ci, &model, &n);
    rc = jam_figure_from_phase(known ? &model : NULL, n, rows.count, rows.v[PH_ALPHA],
                               rows.v[PH_BETA], rows.v[PH_J], rows.v[PH_JSE], rows.v[PH_RHO],
                               fig, why, len);
done:
    for (int c = 0; c < PH_COLUMNS; c++)
        free(rows.v[c]);
    return rc;
}

enum jam_status jam_figure_from_csv(FILE *fp, enum jam_figure_kind kind, jam_figure **fig,
                                    char *why, size_t why_len)
{
    *fig = NULL;
    if (kind == JAM_FIGURE_PHASE)
        return from_phase(fp, fig, why, why_len);
    if (kind == JAM_FIGURE_FUNDAMENTAL || kind == JAM_FIGURE_TRACER)
        return from_points(fp, kind == JAM_FIGURE_TRACER, fig, why, why_len);
    return bad(why, why_len, "a sweep's CSV makes the fundamental, the tracer or the phase "
               "plot, not %s", jam_figure_kind_name(kind));
}
