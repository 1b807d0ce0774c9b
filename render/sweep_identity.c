/*
 * A sweep's line read back (the first line of its shards and partial
 * files): word by word, key=VALUE separated by one space, every number in
 * its range and in the form the line prints it, and nothing allocated for
 * the points it claims (a merge counts them against the rows it reads).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_table_internal.h"

/* The value of word `key=VALUE` at *s, copied into buf; advances *s past
 * it and the space after.  False if the next word is not that key's. */
static bool word(const char **s, const char *key, char *buf, size_t len)
{
    size_t k = strlen(key), n;
    if (**s == ' ')
        (*s)++;
    if (strncmp(*s, key, k) != 0 || (*s)[k] != '=')
        return false;
    *s += k + 1;
    n = strcspn(*s, " ");
    if (n == 0 || n >= len)
        return false;
    memcpy(buf, *s, n);
    buf[n] = '\0';
    *s += n;
    return true;
}

static bool word_u64(const char **s, const char *key, uint64_t lo, uint64_t hi, uint64_t *v)
{
    char buf[32];
    return word(s, key, buf, sizeof buf) && jam_sweep_canonical_u64(buf, v) && *v >= lo &&
           *v <= hi;
}

static bool word_double(const char **s, const char *key, double *v)
{
    char buf[40], *end;
    if (!word(s, key, buf, sizeof buf))
        return false;
    *v = strtod(buf, &end);
    return !*end && isfinite(*v);
}

/* Splits "a,b,c" in place; the count, or 0 for an empty item or more
 * than max. */
static size_t split_list(char *s, char *items[], size_t max)
{
    size_t n = jam_sweep_split(s, ',', items, max);
    for (size_t k = 0; n <= max && k < n; k++)
        if (!items[k][0])
            return 0;
    return n <= max ? n : 0;
}

#define BAD(what) (snprintf(why, why_len, "%s", what), JAM_EINVAL)

/* The densities "A+STEP*COUNT": every one in [0, 1]. */
static enum jam_status read_densities(const char **s, jam_sweep_table *t, char *why,
                                      size_t why_len)
{
    char buf[96], *plus, *star, *end;
    if (!word(s, "densities", buf, sizeof buf) || !(plus = strchr(buf + 1, '+')) ||
        !(star = strchr(plus, '*')))
        return BAD("densities=A+STEP*COUNT expected");
    *plus = *star = '\0';
    double first = strtod(buf, &end), step;
    bool ok = !*end && isfinite(first);
    step = strtod(plus + 1, &end);
    ok = ok && !*end && isfinite(step) && step >= 0;
    uint64_t count;
    if (!ok || !jam_sweep_canonical_u64(star + 1, &count) || count == 0 || count > 1000000 ||
        (count > 1 && step == 0))
        return BAD("densities: A+STEP*COUNT with finite A, STEP > 0 and COUNT in 1..1000000");
    /* At most 10^6 densities, 8 MB: the line's own grid. */
    t->rhos = malloc(count * sizeof *t->rhos);
    if (!t->rhos)
        return BAD("out of memory");
    t->cfg.rhos = t->rhos;
    t->cfg.rho_count = count;
    for (size_t k = 0; k < count; k++) {
        t->rhos[k] = first + (double)k * step;
        if (!(t->rhos[k] >= 0 && t->rhos[k] <= 1))
            return BAD("densities: a density outside [0, 1]");
    }
    return JAM_OK;
}

/* The random model's " vmax=V p=P p0=P0 sts=0|1 start=0|1 warmup=W". */
static enum jam_status read_nasch(const char **s, struct jam_sweep_config *c, char *why,
                                  size_t why_len)
{
    uint64_t vmax, sts, start, warmup;
    jam_nasch_params_defaults(&c->nasch);
    if (!word_u64(s, "vmax", 1, JAM_NASCH_VMAX, &vmax) || !word_double(s, "p", &c->nasch.p) ||
        !word_double(s, "p0", &c->nasch.p0) || !word_u64(s, "sts", 0, 1, &sts) ||
        !word_u64(s, "start", 0, 1, &start) || !word_u64(s, "warmup", 0, c->steps, &warmup))
        return BAD("the random model's vmax=, p=, p0=, sts=, start=, warmup= expected");
    c->nasch.vmax = (unsigned)vmax;
    c->nasch.slow_to_start = sts;
    c->nasch.start_moving = start;
    c->warmup = warmup;
    if (jam_nasch_check(&c->nasch, why, why_len) != JAM_OK ||
        !(c->nasch.p0 >= 0 && c->nasch.p0 <= 1))
        return BAD("the random model's parameters are out of range");
    return JAM_OK;
}

/* The road's " K=1,2 lanes=left-first,none rows=closed[ compete=moving]". */
static enum jam_status read_road(const char **s, struct jam_sweep_config *c, char *why,
                                 size_t why_len)
{
    char buf[400], *list[JAM_SWEEP_VARIANTS + 1];
    if (!word(s, "K", buf, sizeof buf) ||
        (c->k_count = split_list(buf, list, JAM_SWEEP_VARIANTS)) == 0)
        return BAD("K=K1,K2,... expected (at most 16)");
    for (size_t k = 0; k < c->k_count; k++) {
        uint64_t v;
        if (!jam_sweep_canonical_u64(list[k], &v) || v == 0 || v > (1u << 20))
            return BAD("K: row counts are 1..1048576");
        c->ks[k] = (size_t)v;
    }
    if (!word(s, "lanes", buf, sizeof buf) ||
        (c->lane_count = split_list(buf, list, JAM_SWEEP_VARIANTS)) == 0)
        return BAD("lanes=RULE,... expected (at most 16)");
    for (size_t k = 0; k < c->lane_count; k++)
        if (jam_lane_change_from_name(list[k], &c->lanes[k]) != JAM_OK)
            return BAD("lanes: unknown lane-change rule");
    if (!word(s, "rows", buf, sizeof buf) || jam_rows_from_name(buf, &c->rules.rows) != JAM_OK)
        return BAD("rows=closed|walls|periodic expected");
    c->rules.compete = JAM_COMPETE_OCCUPIED;
    if (**s && (!word(s, "compete", buf, sizeof buf) ||
                jam_compete_from_name(buf, &c->rules.compete) != JAM_OK ||
                c->rules.compete == JAM_COMPETE_OCCUPIED))
        return BAD("compete=moving expected");
    return JAM_OK;
}

/* The density sweep's line: "model=M dual=D N=N densities=A+STEP*COUNT
 * seeds=S steps=T tracer=0|1", then the random model's or the road's. */
static enum jam_status density_line(const char *identity, jam_sweep_table *t, char *why,
                                    size_t why_len)
{
    struct jam_sweep_config *c = &t->cfg;
    const char *s = identity;
    char model[16];
    uint64_t dual, n, seeds, steps, tracer;
    if (!word(&s, "model", model, sizeof model) || !word_u64(&s, "dual", 0, 1, &dual) ||
        !word_u64(&s, "N", 1, JAM_RING_MAX_SITES, &n))
        return BAD("model=, dual=0|1, N=1.. expected");
    enum jam_status st = read_densities(&s, t, why, why_len);
    if (st != JAM_OK)
        return st;
    if (!word_u64(&s, "seeds", 1, 1u << 20, &seeds) ||
        !word_u64(&s, "steps", 0, UINT64_MAX, &steps) || !word_u64(&s, "tracer", 0, 1, &tracer))
        return BAD("seeds=1..1048576, steps=, tracer=0|1 expected");
    enum jam_model_kind kind;
    if (jam_model_kind_from_name(model, &kind) != JAM_OK)
        return BAD("unknown model");
    const struct jam_model_entry *entry = jam_model_entry_of(kind);
    c->kind = entry->road ? JAM_SWEEP_ROAD : entry->random ? JAM_SWEEP_RANDOM : JAM_SWEEP_RING;
    c->model.rule = entry->has_rule ? entry->rule : JAM_RULE_SLOW;
    c->model.dual = dual;
    c->rules.dual = dual;
    c->n = (size_t)n;
    c->seeds = seeds;
    c->steps = steps;
    c->tracers = tracer;
    if (c->kind == JAM_SWEEP_RANDOM)
        st = read_nasch(&s, c, why, why_len);
    else if (c->kind == JAM_SWEEP_ROAD)
        st = c->tracers ? BAD("tracers follow the 1D models") : read_road(&s, c, why, why_len);
    if (st == JAM_OK && *s)
        st = BAD("more words than a sweep's line has");
    return st;
}

/* A number as the line prints it (%.17g), or an integer (%llu): what it
 * prints back as, and nothing else. */
static bool exact_real(const char *text, double *out)
{
    char *end, back[40];
    *out = strtod(text, &end);
    if (*end || !isfinite(*out))
        return false;
    snprintf(back, sizeof back, "%.17g", *out);
    return strcmp(back, text) == 0;
}

static bool exact_u64(const char *text, uint64_t max, uint64_t *out)
{
    return jam_sweep_canonical_u64(text, out) && *out <= max;
}

/* "F+S*C": the first rate, the step and the count, every rate in (0, 1]. */
static bool rate_words(const char *text, double *first, double *step, size_t *count)
{
    char a[40], b[40], c[24];
    const char *plus = strchr(text, '+'), *star = plus ? strchr(plus, '*') : NULL;
    uint64_t k;
    if (!plus || !star || (size_t)(plus - text) >= sizeof a ||
        (size_t)(star - plus - 1) >= sizeof b || strlen(star + 1) >= sizeof c)
        return false;
    snprintf(a, sizeof a, "%.*s", (int)(plus - text), text);
    snprintf(b, sizeof b, "%.*s", (int)(star - plus - 1), plus + 1);
    snprintf(c, sizeof c, "%s", star + 1);
    if (!exact_real(a, first) || !exact_real(b, step) || !exact_u64(c, 100000, &k) || !k)
        return false;
    *count = (size_t)k;
    return *first > 0 && *step >= 0 && (k == 1 || *step > 0) &&
           *first + (double)(k - 1) * *step <= 1 + 1e-9;
}

static double *rates_of(double first, double step, size_t count)
{
    double *r = malloc(count * sizeof *r);
    for (size_t i = 0; r && i < count; i++)
        r[i] = first + (double)i * step;
    return r;
}

/* The open road's line: "lattice=open N= alpha=F+S*C beta=F+S*C seeds=
 * steps= warmup= vmax= p= p0= sts=". */
static enum jam_status open_line(const char *id, jam_sweep_table *t, char *why, size_t why_len)
{
    struct jam_sweep_config *c = &t->cfg;
    char v[11][64];
    static const char *const keys[11] = { "lattice", "N", "alpha", "beta", "seeds", "steps",
                                          "warmup", "vmax", "p", "p0", "sts" };
    const char *s = id;
    /* One space between words (and one may end the line). */
    for (int k = 0; k < 11; k++) {
        if (k && *s == ' ')
            s++;
        if (*s == ' ' || !word(&s, keys[k], v[k], sizeof v[k])) {
            snprintf(why, why_len, "%s= expected", keys[k]);
            return JAM_EINVAL;
        }
    }
    if (*s == ' ')
        s++;
    uint64_t n, seeds, steps, warmup, vmax, sts;
    double p, p0, a_first, b_first;
    bool ok = strcmp(v[0], "open") == 0 && !*s && exact_u64(v[1], JAM_RING_MAX_SITES, &n) &&
              n >= 2 && rate_words(v[2], &a_first, &t->alpha_step, &c->alpha_count) &&
              rate_words(v[3], &b_first, &t->beta_step, &c->beta_count) &&
              exact_u64(v[4], 1u << 20, &seeds) && seeds >= 1 &&
              exact_u64(v[5], UINT64_C(1) << 62, &steps) && steps >= 1 &&
              exact_u64(v[6], steps, &warmup) && exact_u64(v[7], JAM_NASCH_VMAX, &vmax) &&
              vmax >= 1 && exact_real(v[8], &p) && p >= 0 && p <= 1 &&
              exact_real(v[9], &p0) && p0 >= 0 && p0 <= 1 && exact_u64(v[10], 1, &sts) &&
              c->alpha_count * c->beta_count <= 1000000;
    if (!ok)
        return BAD("not an open road's sweep line (a field out of range, or more than 10^6 "
                   "cells)");
    c->kind = JAM_SWEEP_OPEN;
    jam_nasch_params_defaults(&c->nasch);
    c->nasch.vmax = (unsigned)vmax;
    c->nasch.p = p;
    c->nasch.p0 = p0;
    c->nasch.slow_to_start = sts;
    c->n = (size_t)n;
    c->seeds = seeds;
    c->steps = steps;
    c->warmup = warmup;
    /* At most 10^5 rates each: the line's own grid. */
    t->alphas = rates_of(a_first, t->alpha_step, c->alpha_count);
    t->betas = rates_of(b_first, t->beta_step, c->beta_count);
    c->alphas = t->alphas;
    c->betas = t->betas;
    return t->alphas && t->betas ? JAM_OK : BAD("out of memory");
}

enum jam_status jam_sweep_table_from_identity(const char *identity, jam_sweep_table **out,
                                              char *why, size_t why_len)
{
    *out = NULL;
    jam_sweep_table *t = calloc(1, sizeof *t);
    if (!t)
        return BAD("out of memory");
    jam_sweep_config_defaults(&t->cfg);
    enum jam_status st = strncmp(identity, "lattice=open ", 13) == 0
                             ? open_line(identity, t, why, why_len)
                             : density_line(identity, t, why, why_len);
    if (st != JAM_OK) {
        jam_sweep_table_destroy(t);
        return st;
    }
    t->points = jam_sweep_config_points(&t->cfg);
    snprintf(t->identity, sizeof t->identity, "%s", identity);
    *out = t;
    return JAM_OK;
}
