/*
 * Reading a sweep's rows and its line back (shards merged, partial files
 * resumed).
 *
 * These come from other machines and other people, so a row is taken
 * only if it is exactly the row this sweep writes for the result it
 * claims: its density, seed, K and lane-change rule (an open cell's
 * rates) are the point's; its velocity and flow are recomputed from its
 * exact numbers (m and velocity_exact, or the random model's doubles,
 * written to be read back bit for bit); m is the point's round(rho N);
 * the numbers it cannot be checked against (a transient, a tracer's
 * speed) are numbers in the form the sweep prints them.  Then the row is
 * formatted again and compared byte for byte, so nothing else (a
 * spreadsheet formula, a second line, a NaN) can ride along into a merged
 * CSV or a plot.  A sweep's line is read word by word, every number in
 * its range, and nothing is allocated for the points it claims.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_table_internal.h"

static bool fail(char *why, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

static bool fail(char *why, size_t len, const char *fmt, ...)
{
    if (why && len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, len, fmt, ap);
        va_end(ap);
    }
    return false;
}

size_t jam_sweep_split(char *copy, char sep, char *fields[], size_t max)
{
    size_t n = 0;
    for (char *s = copy;; s++) {
        if (n == max)
            return max + 1;
        fields[n++] = s;
        s = strchr(s, sep);
        if (!s)
            return n;
        *s = '\0';
    }
}

bool jam_sweep_canonical_u64(const char *s, uint64_t *out)
{
    if (!s[0] || (s[0] == '0' && s[1]) || strspn(s, "0123456789") != strlen(s) ||
        strlen(s) > 20)
        return false;
    errno = 0;
    unsigned long long v = strtoull(s, NULL, 10);
    if (errno)
        return false;
    *out = v;
    return true;
}

/* A finite double in the form `fmt` prints it. */
static bool canonical_double(const char *s, const char *fmt, double *out)
{
    if (!s[0] || strspn(s, "0123456789.-+e") != strlen(s))
        return false;
    char *end;
    double v = strtod(s, &end);
    char again[64];
    if (*end || !isfinite(v))
        return false;
    snprintf(again, sizeof again, fmt, v);
    if (strcmp(again, s) != 0)
        return false;
    *out = v;
    return true;
}

static double rho_of(const jam_sweep_table *t, size_t i)
{
    struct jam_sweep_index at;
    jam_sweep_config_point(&t->cfg, i, &at);
    return at.rho;
}

/* Names the first field where `row` and `want` differ. */
static bool differs(const jam_sweep_table *t, const char *row, const char *want, char *why,
                    size_t len)
{
    char a[3 * SWEEP_ROW_MAX], b[3 * SWEEP_ROW_MAX], h[SWEEP_ROW_MAX];
    char *fa[SWEEP_FIELDS_MAX + 1], *fb[SWEEP_FIELDS_MAX + 1], *fh[SWEEP_FIELDS_MAX + 1];
    const char *header = jam_sweep_table_header(t);
    snprintf(a, sizeof a, "%s", row);
    snprintf(b, sizeof b, "%s", want);
    snprintf(h, sizeof h, "%.*s", (int)strcspn(header, "\n"), header);
    size_t na = jam_sweep_split(a, ',', fa, SWEEP_FIELDS_MAX),
           nb = jam_sweep_split(b, ',', fb, SWEEP_FIELDS_MAX),
           nh = jam_sweep_split(h, ',', fh, SWEEP_FIELDS_MAX);
    for (size_t k = 0; k < na && k < nb; k++)
        if (strcmp(fa[k], fb[k]) != 0)
            return fail(why, len, "field %zu (%s) is '%s', this point's is '%s'", k + 1,
                        k < nh ? fh[k] : "?", fa[k], fb[k]);
    return fail(why, len, "%zu fields, a row of this sweep has %zu", na, nb);
}

/* Whether `row` is `again` (the row written again from what it claims)
 * with its own density, which must be the point's in the form `fmt`
 * prints: read back from the shard's line (A+STEP*COUNT) the grid can be
 * an ulp off the writer's, and print a digit off. */
static bool same_row(const jam_sweep_table *t, size_t i, const char *row, const char *rho_text,
                     const char *fmt, const char *again, char *why, size_t len)
{
    double rho;
    if (!canonical_double(rho_text, fmt, &rho) || fabs(rho - rho_of(t, i)) > 1e-9) {
        char want[40];
        snprintf(want, sizeof want, fmt, rho_of(t, i));
        return fail(why, len, "field 1 (rho) is '%s', this point's is %s", rho_text, want);
    }
    char mine[3 * SWEEP_ROW_MAX];
    int w = snprintf(mine, sizeof mine, "%s%s", rho_text, again + strcspn(again, ","));
    if (w < 0 || (size_t)w >= sizeof mine)
        return fail(why, len, "longer than any row of a sweep");
    return strcmp(mine, row) == 0 || differs(t, row, mine, why, len);
}

static bool read_exact(const jam_sweep_table *t, size_t i, const char *row,
                       struct jam_sweep_result *out, char *why, size_t len)
{
    const struct jam_sweep_config *c = &t->cfg;
    char copy[SWEEP_ROW_MAX];
    char *f[SWEEP_FIELDS_MAX + 1];
    snprintf(copy, sizeof copy, "%s", row);
    size_t want = c->tracers ? 10 : 8, n = jam_sweep_split(copy, ',', f, SWEEP_FIELDS_MAX);
    if (c->kind == JAM_SWEEP_ROAD)
        want += 2;
    if (n != want)
        return fail(why, len, "%zu fields, a row of this sweep has %zu", n > SWEEP_FIELDS_MAX ?
                    (size_t)SWEEP_FIELDS_MAX + 1 : n, want);
    size_t tr = c->tracers ? 2 : 0;
    const char *m_text = f[6 + tr], *exact = f[7 + tr];
    struct jam_sweep_result r = { 0 };
    struct jam_sweep_index at;
    jam_sweep_config_point(c, i, &at);
    uint64_t m_want = jam_sweep_particles(at.rho, c->n) * at.k;
    char num[SWEEP_ROW_MAX], *nd[3];
    snprintf(num, sizeof num, "%s", exact);
    if (!jam_sweep_canonical_u64(m_text, &r.m) || r.m != m_want)
        return fail(why, len, "field %zu (m) is '%s', this point's is %llu", 7 + tr, m_text,
                    (unsigned long long)m_want);
    if (jam_sweep_split(num, '/', nd, 2) != 2 || !jam_sweep_canonical_u64(nd[0], &r.v_num) ||
        !jam_sweep_canonical_u64(nd[1], &r.v_den) || r.v_den == 0 ||
        r.v_num / r.v_den > c->n || (r.v_num / r.v_den == c->n && r.v_num % r.v_den))
        return fail(why, len, "field %zu (velocity_exact) is '%s', not a velocity NUM/DEN "
                    "within 0..N", 8 + tr, exact);
    if (f[4][0] || f[5][0]) {
        r.periodic = true;
        if (!jam_sweep_canonical_u64(f[4], &r.transient) ||
            !jam_sweep_canonical_u64(f[5], &r.period) || r.period == 0)
            return fail(why, len, "fields 5 and 6 (transient, period) are '%s' and '%s', not "
                        "a step count and a period >= 1 (or both empty)", f[4], f[5]);
    }
    if (tr && (f[6][0] || f[7][0])) {
        double fw, bw;
        if (!canonical_double(f[6], "%.12g", &fw) || !canonical_double(f[7], "%.12g", &bw))
            return fail(why, len, "fields 7 and 8 (tracer_forward, tracer_backward) are '%s' "
                        "and '%s', not two speeds (or both empty)", f[6], f[7]);
    }
    /* The row as this sweep writes it, the tracers' speeds as read. */
    char again[2 * SWEEP_ROW_MAX];
    jam_sweep_row_exact(t, i, &r, again, sizeof again);
    if (tr) {
        char head[2 * SWEEP_ROW_MAX], *g[SWEEP_FIELDS_MAX + 1];
        snprintf(head, sizeof head, "%s", again);
        if (jam_sweep_split(head, ',', g, SWEEP_FIELDS_MAX) != want)
            return fail(why, len, "cannot be written again");
        int w = snprintf(again, sizeof again, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s", g[0], g[1],
                         g[2], g[3], g[4], g[5], f[6], f[7], g[8], g[9]);
        if (w < 0 || (size_t)w >= sizeof again)
            return fail(why, len, "longer than any row of a sweep");
    }
    if (!same_row(t, i, row, f[0], "%.12g", again, why, len))
        return false;
    *out = r;
    return true;
}

static bool read_random(const jam_sweep_table *t, size_t i, const char *row,
                        struct jam_sweep_random *out, char *why, size_t len)
{
    const struct jam_sweep_config *c = &t->cfg;
    char copy[SWEEP_ROW_MAX];
    char *f[SWEEP_FIELDS_MAX + 1];
    snprintf(copy, sizeof copy, "%s", row);
    size_t want = c->tracers ? 9 : 7, n = jam_sweep_split(copy, ',', f, SWEEP_FIELDS_MAX);
    if (n != want)
        return fail(why, len, "%zu fields, a row of this sweep has %zu", n > SWEEP_FIELDS_MAX ?
                    (size_t)SWEEP_FIELDS_MAX + 1 : n, want);
    static const char *const names[] = { "velocity", "flow", NULL, "velocity_se", "flow_se" };
    struct jam_sweep_random r = { .m = jam_sweep_particles(rho_of(t, i), c->n) };
    double *slots[] = { &r.velocity, &r.flow, NULL, &r.velocity_se, &r.flow_se };
    double vmax = c->nasch.vmax;
    for (size_t k = 0; k < 5; k++) {
        if (!slots[k])
            continue;
        char *end;
        *slots[k] = strtod(f[2 + k], &end);
        if (!f[2 + k][0] || *end || !isfinite(*slots[k]) || *slots[k] < 0 ||
            (k < 2 && *slots[k] > vmax))
            return fail(why, len, "field %zu (%s) is '%s', not a number within 0..%s", 3 + k,
                        names[k], f[2 + k], k < 2 ? "vmax" : "inf");
    }
    if (c->tracers) {
        char *e1, *e2;
        r.tracer_forward = strtod(f[7], &e1);
        r.tracer_backward = strtod(f[8], &e2);
        r.tracers = !isnan(r.tracer_forward);
        bool none = isnan(r.tracer_forward) && isnan(r.tracer_backward);
        if (!f[7][0] || !f[8][0] || *e1 || *e2 ||
            !(none || (isfinite(r.tracer_forward) && isfinite(r.tracer_backward))))
            return fail(why, len, "fields 8 and 9 (tracer_forward, tracer_backward) are '%s' "
                        "and '%s', not two speeds (or nan,nan)", f[7], f[8]);
    }
    char again[SWEEP_ROW_MAX];
    jam_sweep_row_random(t, i, &r, again, sizeof again);
    if (!same_row(t, i, row, f[0], "%.17g", again, why, len))
        return false;
    *out = r;
    return true;
}

/* Open cell c's row: its measurements parsed, the row formatted again
 * from them and the grid, and the two compared byte for byte. */
static bool read_cell(const jam_sweep_table *t, size_t c, const char *row,
                      struct jam_sweep_open *out, char *why, size_t len)
{
    char copy[SWEEP_ROW_MAX], *f[14], again[SWEEP_ROW_MAX];
    snprintf(copy, sizeof copy, "%s", row);
    if (jam_sweep_split(copy, ',', f, 13) != 12)
        return fail(why, len, "not 12 fields");
    double v[4];
    for (int k = 0; k < 4; k++) {
        char *end;
        v[k] = strtod(f[3 + k], &end);
        if (!f[3 + k][0] || *end || !isfinite(v[k]) || v[k] < 0 || (k >= 2 && v[k] > 1))
            return fail(why, len, "field %d ('%s') is not a measurement", 4 + k, f[3 + k]);
    }
    struct jam_sweep_open m = { v[0], v[1], v[2], v[3] };
    jam_sweep_row_cell(t, c, &m, again, sizeof again);
    if (strcmp(again, row) != 0)
        return fail(why, len, "not the row this sweep writes for cell %zu (alpha %.12g, beta "
                    "%.12g): expected '%s'", c, jam_sweep_cell_alpha(t, c),
                    jam_sweep_cell_beta(t, c), again);
    *out = m;
    return true;
}

bool jam_sweep_read_row(jam_sweep_table *t, size_t i, const char *row, bool keep, char *why,
                        size_t len)
{
    if (strlen(row) >= SWEEP_ROW_MAX)
        return fail(why, len, t->cfg.kind == JAM_SWEEP_OPEN ? "longer than a row of this sweep"
                                                             : "longer than any row of a sweep");
    if (i >= jam_sweep_table_rows(t))
        return fail(why, len, "not a row of this sweep");
    struct jam_sweep_result exact;
    struct jam_sweep_random random;
    struct jam_sweep_open cell;
    bool ok = t->cfg.kind == JAM_SWEEP_OPEN     ? read_cell(t, i, row, &cell, why, len)
              : t->cfg.kind == JAM_SWEEP_RANDOM ? read_random(t, i, row, &random, why, len)
                                                : read_exact(t, i, row, &exact, why, len);
    if (!ok || !keep)
        return ok;
    char *text = strdup(row);
    if (!text)
        return fail(why, len, "out of memory");
    free(t->texts[i]);
    t->texts[i] = text;
    if (t->cfg.kind == JAM_SWEEP_OPEN) {
        t->cells[i] = cell;
        return true;
    }
    if (t->cfg.kind == JAM_SWEEP_RANDOM)
        t->randoms[i] = random;
    else
        t->results[i] = exact;
    t->held[i] = 1;
    return true;
}
