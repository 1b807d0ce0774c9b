/*
 * Reading a sweep's rows back (shards merged, partial files resumed).
 *
 * These rows come from other machines and other people, so a row is taken
 * only if it is exactly the row this sweep writes for the result it
 * claims: its density, seed, K and lane-change rule are the point's; its
 * velocity and flow are recomputed from its exact numbers (m and
 * velocity_exact, or the random model's doubles, written to be read back
 * bit for bit); m is the point's round(rho N); the numbers it cannot be
 * checked against (a transient, a tracer's speed) are numbers in the form
 * the sweep prints them.  Then the row is formatted again and compared
 * byte for byte, so nothing else (a spreadsheet formula, a second line, a
 * NaN) can ride along into a merged CSV or a plot.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sweep.h"

#define ROW_MAX 512
#define FIELDS_MAX 12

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

size_t sweep_split(char *copy, char sep, char *fields[], size_t max)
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

/* Names the first field where `row` and `want` differ. */
static bool differs(const struct sweep *sw, const char *row, const char *want, char *why,
                    size_t len)
{
    char a[3 * ROW_MAX], b[3 * ROW_MAX], h[ROW_MAX];
    char *fa[FIELDS_MAX + 1], *fb[FIELDS_MAX + 1], *fh[FIELDS_MAX + 1];
    snprintf(a, sizeof a, "%s", row);
    snprintf(b, sizeof b, "%s", want);
    snprintf(h, sizeof h, "%.*s", (int)strcspn(sweep_csv_header(sw), "\n"), sweep_csv_header(sw));
    size_t na = sweep_split(a, ',', fa, FIELDS_MAX), nb = sweep_split(b, ',', fb, FIELDS_MAX),
           nh = sweep_split(h, ',', fh, FIELDS_MAX);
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
static bool same_row(const struct sweep *sw, size_t i, const char *row, const char *rho_text,
                     const char *fmt, const char *again, char *why, size_t len)
{
    double rho;
    if (!canonical_double(rho_text, fmt, &rho) || fabs(rho - sweep_rho(sw, i)) > 1e-9) {
        char want[40];
        snprintf(want, sizeof want, fmt, sweep_rho(sw, i));
        return fail(why, len, "field 1 (rho) is '%s', this point's is %s", rho_text, want);
    }
    char mine[3 * ROW_MAX];
    int w = snprintf(mine, sizeof mine, "%s%s", rho_text, again + strcspn(again, ","));
    if (w < 0 || (size_t)w >= sizeof mine)
        return fail(why, len, "longer than any row of a sweep");
    return strcmp(mine, row) == 0 || differs(sw, row, mine, why, len);
}

static bool read_exact(struct sweep *sw, size_t i, const char *row, char *why, size_t len)
{
    char copy[ROW_MAX];
    char *f[FIELDS_MAX + 1];
    snprintf(copy, sizeof copy, "%s", row);
    size_t want = sw->tracers ? 10 : 8, n = sweep_split(copy, ',', f, FIELDS_MAX);
    if (sw->road)
        want += 2;
    if (n != want)
        return fail(why, len, "%zu fields, a row of this sweep has %zu", n > FIELDS_MAX ?
                    (size_t)FIELDS_MAX + 1 : n, want);
    size_t t = sw->tracers ? 2 : 0;
    const char *m_text = f[6 + t], *exact = f[7 + t];
    struct jam_sweep_result r = { 0 };
    uint64_t m_want = jam_sweep_particles(sweep_rho(sw, i), sw->n) * sweep_k(sw, i);
    char num[ROW_MAX], *nd[3];
    snprintf(num, sizeof num, "%s", exact);
    if (!cli_canonical_u64(m_text, &r.m) || r.m != m_want)
        return fail(why, len, "field %zu (m) is '%s', this point's is %llu", 7 + t, m_text,
                    (unsigned long long)m_want);
    if (sweep_split(num, '/', nd, 2) != 2 || !cli_canonical_u64(nd[0], &r.v_num) ||
        !cli_canonical_u64(nd[1], &r.v_den) || r.v_den == 0 ||
        r.v_num / r.v_den > sw->n || (r.v_num / r.v_den == sw->n && r.v_num % r.v_den))
        return fail(why, len, "field %zu (velocity_exact) is '%s', not a velocity NUM/DEN "
                    "within 0..N", 8 + t, exact);
    if (f[4][0] || f[5][0]) {
        r.periodic = true;
        if (!cli_canonical_u64(f[4], &r.transient) || !cli_canonical_u64(f[5], &r.period) ||
            r.period == 0)
            return fail(why, len, "fields 5 and 6 (transient, period) are '%s' and '%s', not "
                        "a step count and a period >= 1 (or both empty)", f[4], f[5]);
    }
    if (t && (f[6][0] || f[7][0])) {
        double fw, bw;
        if (!canonical_double(f[6], "%.12g", &fw) || !canonical_double(f[7], "%.12g", &bw))
            return fail(why, len, "fields 7 and 8 (tracer_forward, tracer_backward) are '%s' "
                        "and '%s', not two speeds (or both empty)", f[6], f[7]);
    }
    /* The row as this sweep writes it, the tracers' speeds as read. */
    char again[2 * ROW_MAX];
    sweep_format_exact(sw, i, &r, again, sizeof again);
    if (t) {
        char head[2 * ROW_MAX], *g[FIELDS_MAX + 1];
        snprintf(head, sizeof head, "%s", again);
        if (sweep_split(head, ',', g, FIELDS_MAX) != want)
            return fail(why, len, "cannot be written again");
        int w = snprintf(again, sizeof again, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s", g[0], g[1],
                         g[2], g[3], g[4], g[5], f[6], f[7], g[8], g[9]);
        if (w < 0 || (size_t)w >= sizeof again)
            return fail(why, len, "longer than any row of a sweep");
    }
    if (!same_row(sw, i, row, f[0], "%.12g", again, why, len))
        return false;
    /* The exact numbers are what plots of a merge use. */
    if (sw->results)
        sw->results[i] = r;
    return true;
}

static bool read_random(struct sweep *sw, size_t i, const char *row, char *why, size_t len)
{
    char copy[ROW_MAX];
    char *f[FIELDS_MAX + 1];
    snprintf(copy, sizeof copy, "%s", row);
    size_t want = sw->tracers ? 9 : 7, n = sweep_split(copy, ',', f, FIELDS_MAX);
    if (n != want)
        return fail(why, len, "%zu fields, a row of this sweep has %zu", n > FIELDS_MAX ?
                    (size_t)FIELDS_MAX + 1 : n, want);
    static const char *const names[] = { "velocity", "flow", NULL, "velocity_se", "flow_se" };
    struct jam_sweep_random r = { .m = jam_sweep_particles(sweep_rho(sw, i), sw->n) };
    double *slots[] = { &r.velocity, &r.flow, NULL, &r.velocity_se, &r.flow_se };
    double vmax = sw->nasch.vmax;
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
    if (sw->tracers) {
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
    char again[ROW_MAX];
    sweep_format_random(sw, i, &r, again, sizeof again);
    if (!same_row(sw, i, row, f[0], "%.17g", again, why, len))
        return false;
    if (sw->random_results)
        sw->random_results[i] = r;
    return true;
}

bool sweep_read_row(struct sweep *sw, size_t i, const char *row, char *why, size_t why_len)
{
    if (strlen(row) >= ROW_MAX)
        return fail(why, why_len, "longer than any row of a sweep");
    return sw->random ? read_random(sw, i, row, why, why_len)
                      : read_exact(sw, i, row, why, why_len);
}
