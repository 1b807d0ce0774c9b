/*
 * A sweep's table: the grid's results as `jamscope sweep` writes them, a
 * row a point (a density's means for a random sweep's CSV, a cell's for
 * an open sweep), with the sweep's line that shards and partial files
 * carry.  The rows' numbers are printed so that they read back exactly:
 * an exact point's velocity as NUM/DEN beside its decimal, a random
 * point's doubles to 17 digits (sweep_rows.c reads them).
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error_internal.h"
#include "sweep_table_internal.h"

static double *copy_of(const double *v, size_t n)
{
    double *c = malloc((n ? n : 1) * sizeof *c);
    if (c && n)
        memcpy(c, v, n * sizeof *c);
    return c;
}

/* The model's name in the line: the ring's rule, or the lattice's. */
static const char *model_name(const struct jam_sweep_config *c)
{
    return c->kind == JAM_SWEEP_ROAD     ? jam_model_kind_name(JAM_MODEL_ROAD2D)
           : c->kind == JAM_SWEEP_RANDOM ? jam_model_kind_name(JAM_MODEL_NASCH)
                                         : jam_rule_name(c->model.rule);
}

static void road_words(const struct jam_sweep_config *c, char *buf, size_t len, size_t at)
{
    /* " K=1,2 lanes=left-first,none rows=closed". */
    at += (size_t)snprintf(buf + at, len - at, " K=");
    for (size_t i = 0; i < c->k_count && at < len; i++)
        at += (size_t)snprintf(buf + at, len - at, "%s%zu", i ? "," : "", c->ks[i]);
    if (at < len)
        at += (size_t)snprintf(buf + at, len - at, " lanes=");
    for (size_t i = 0; i < c->lane_count && at < len; i++)
        at += (size_t)snprintf(buf + at, len - at, "%s%s", i ? "," : "",
                               jam_lane_change_name(c->lanes[i]));
    if (at < len)
        at += (size_t)snprintf(buf + at, len - at, " rows=%s", jam_rows_name(c->rules.rows));
    /* Named only when not the paper's, so older parts still match. */
    if (at < len && c->rules.compete != JAM_COMPETE_OCCUPIED)
        snprintf(buf + at, len - at, " compete=%s", jam_compete_name(c->rules.compete));
}

static void make_identity(jam_sweep_table *t)
{
    const struct jam_sweep_config *c = &t->cfg;
    char *buf = t->identity;
    size_t len = sizeof t->identity;
    if (c->kind == JAM_SWEEP_OPEN) {
        snprintf(buf, len, "lattice=open N=%zu alpha=%.17g+%.17g*%zu beta=%.17g+%.17g*%zu "
                 "seeds=%llu steps=%llu warmup=%llu vmax=%u p=%.17g p0=%.17g sts=%d", c->n,
                 c->alphas[0], t->alpha_step, c->alpha_count, c->betas[0], t->beta_step,
                 c->beta_count, (unsigned long long)c->seeds, (unsigned long long)c->steps,
                 (unsigned long long)c->warmup, c->nasch.vmax, c->nasch.p, c->nasch.p0,
                 c->nasch.slow_to_start ? 1 : 0);
        return;
    }
    int n = snprintf(buf, len,
                     "model=%s dual=%d N=%zu densities=%.17g+%.17g*%zu seeds=%llu steps=%llu "
                     "tracer=%d",
                     model_name(c), c->model.dual ? 1 : 0, c->n, c->rhos[0],
                     c->rho_count > 1 ? c->rhos[1] - c->rhos[0] : 0.0, c->rho_count,
                     (unsigned long long)c->seeds, (unsigned long long)c->steps,
                     c->tracers ? 1 : 0);
    size_t at = n > 0 && (size_t)n < len ? (size_t)n : len - 1;
    if (c->kind == JAM_SWEEP_RANDOM)
        /* The random model's parameters, p to the last bit. */
        snprintf(buf + at, len - at, " vmax=%u p=%.17g p0=%.17g sts=%d start=%d warmup=%llu",
                 c->nasch.vmax, c->nasch.p, c->nasch.p0, c->nasch.slow_to_start ? 1 : 0,
                 c->nasch.start_moving ? 1 : 0, (unsigned long long)c->warmup);
    else if (c->kind == JAM_SWEEP_ROAD)
        road_words(c, buf, len, at);
}

bool jam_sweep_table_alloc(jam_sweep_table *t, bool read_back)
{
    size_t n = t->points ? t->points : 1, rows = jam_sweep_table_rows(t);
    t->texts = calloc(rows ? rows : 1, sizeof *t->texts);
    if (t->cfg.kind == JAM_SWEEP_OPEN) {
        /* Read back, an open sweep's rows are its cells' means: nothing is
         * allocated for each seed's point. */
        t->cells = calloc(rows ? rows : 1, sizeof *t->cells);
        if (!read_back) {
            t->opens = calloc(n, sizeof *t->opens);
            t->held = calloc(n, 1);
        }
        return t->texts && t->cells && (read_back || (t->opens && t->held));
    }
    t->results = calloc(n, sizeof *t->results);
    t->held = calloc(n, 1);
    if (t->cfg.kind == JAM_SWEEP_RANDOM)
        t->randoms = calloc(n, sizeof *t->randoms);
    return t->results && t->held && t->texts && (t->cfg.kind != JAM_SWEEP_RANDOM || t->randoms);
}

enum jam_status jam_sweep_table_create(const struct jam_sweep_config *cfg, uint64_t shard,
                                       uint64_t shards, jam_sweep_table **out,
                                       struct jam_error *err)
{
    *out = NULL;
    /* The engine checks the grid when it runs it; a table needs its
     * arrays and a count of points. */
    bool open = cfg->kind == JAM_SWEEP_OPEN;
    if (open ? !cfg->alphas || !cfg->betas || !cfg->alpha_count || !cfg->beta_count
             : !cfg->rhos || !cfg->rho_count || cfg->kind > JAM_SWEEP_OPEN)
        return jam_error_set(err, JAM_EINVAL, "sweep", "%s", jam_strerror(JAM_EINVAL));
    if (!cfg->seeds || !cfg->n || jam_sweep_config_points(cfg) == 0)
        return jam_error_set(err, JAM_EINVAL, "sweep", "%s", jam_strerror(JAM_EINVAL));
    if (shards && (!shard || shard > shards))
        return jam_error_set(err, JAM_EINVAL, "--shard", "shards are 1/N .. N/N");
    jam_sweep_table *t = calloc(1, sizeof *t);
    if (!t)
        return jam_error_set(err, JAM_ENOMEM, "sweep", "out of memory");
    t->cfg = *cfg;
    t->shard = shards ? shard : 0;
    t->shards = shards;
    t->rhos = open ? NULL : copy_of(cfg->rhos, cfg->rho_count);
    t->alphas = open ? copy_of(cfg->alphas, cfg->alpha_count) : NULL;
    t->betas = open ? copy_of(cfg->betas, cfg->beta_count) : NULL;
    t->cfg.rhos = t->rhos;
    t->cfg.alphas = t->alphas;
    t->cfg.betas = t->betas;
    t->points = jam_sweep_config_points(&t->cfg);
    if ((open ? !t->alphas || !t->betas : !t->rhos) || !jam_sweep_table_alloc(t, false)) {
        jam_sweep_table_destroy(t);
        return jam_error_set(err, JAM_ENOMEM, "sweep", "out of memory");
    }
    if (open)
        jam_sweep_table_set_rate_steps(t, 0, 0);
    else
        make_identity(t);
    *out = t;
    return JAM_OK;
}

void jam_sweep_table_set_rate_steps(jam_sweep_table *t, double alpha_step, double beta_step)
{
    const struct jam_sweep_config *c = &t->cfg;
    if (c->kind != JAM_SWEEP_OPEN)
        return;
    t->alpha_step = alpha_step || c->alpha_count < 2 ? alpha_step : c->alphas[1] - c->alphas[0];
    t->beta_step = beta_step || c->beta_count < 2 ? beta_step : c->betas[1] - c->betas[0];
    make_identity(t);
}

void jam_sweep_table_destroy(jam_sweep_table *t)
{
    if (!t)
        return;
    if (t->partial)
        fclose(t->partial);
    for (size_t i = 0; t->texts && i < jam_sweep_table_rows(t); i++)
        free(t->texts[i]);
    free(t->texts);
    free(t->partial_path);
    free(t->rhos);
    free(t->alphas);
    free(t->betas);
    free(t->results);
    free(t->randoms);
    free(t->opens);
    free(t->cells);
    free(t->held);
    free(t);
}

const struct jam_sweep_config *jam_sweep_table_config(const jam_sweep_table *t)
{
    return &t->cfg;
}

size_t jam_sweep_table_points(const jam_sweep_table *t)
{
    return t->points;
}

size_t jam_sweep_table_rows(const jam_sweep_table *t)
{
    return t->cfg.kind == JAM_SWEEP_OPEN ? t->cfg.alpha_count * t->cfg.beta_count : t->points;
}

bool jam_sweep_table_mine(const jam_sweep_table *t, size_t i)
{
    /* An open sweep's shards hold cells, each with all its seeds. */
    size_t row = t->cfg.kind == JAM_SWEEP_OPEN ? i / t->cfg.seeds : i;
    return i < t->points && (!t->shards || row % t->shards == t->shard - 1);
}

bool jam_sweep_table_has(const jam_sweep_table *t, size_t i)
{
    return i < t->points && t->held && t->held[i];
}

const char *jam_sweep_table_identity(const jam_sweep_table *t)
{
    return t->identity;
}

const char *jam_sweep_table_header(const jam_sweep_table *t)
{
    const struct jam_sweep_config *c = &t->cfg;
    if (c->kind == JAM_SWEEP_OPEN)
        return "alpha,beta,seeds,current,current_se,bulk_density,bulk_density_se,"
               "predicted_current,N,vmax,p,p0\n";
    /* A random sweep's points (shards, partial files); its CSV has a row
     * a density. */
    if (c->kind == JAM_SWEEP_RANDOM)
        return c->tracers ? "rho,seed,velocity,flow,m,velocity_se,flow_se,tracer_forward,"
                            "tracer_backward\n"
                          : "rho,seed,velocity,flow,m,velocity_se,flow_se\n";
    if (c->kind == JAM_SWEEP_ROAD)
        return "rho,seed,velocity,flow,transient,period,m,velocity_exact,K,lane_change\n";
    return c->tracers ? "rho,seed,velocity,flow,transient,period,tracer_forward,"
                        "tracer_backward,m,velocity_exact\n"
                      : "rho,seed,velocity,flow,transient,period,m,velocity_exact\n";
}

static const char *means_header(const jam_sweep_table *t)
{
    return t->cfg.tracers ? "rho,seeds,velocity,flow,m,velocity_se,flow_se,tracer_forward,"
                            "tracer_forward_se,tracer_backward,tracer_backward_se\n"
                          : "rho,seeds,velocity,flow,m,velocity_se,flow_se\n";
}

/* Advances `at` by what snprintf wrote, if it fitted in len. */
static size_t advance(size_t at, int n, size_t len)
{
    return n > 0 && (size_t)n < len - at ? at + (size_t)n : at;
}

/* A number, or nothing for NaN (a standard error of one value). */
static int field(char *buf, size_t len, double x)
{
    return isfinite(x) ? snprintf(buf, len, ",%.12g", x) : snprintf(buf, len, ",");
}

void jam_sweep_row_exact(const jam_sweep_table *t, size_t i, const struct jam_sweep_result *r,
                         char *buf, size_t len)
{
    const struct jam_sweep_config *c = &t->cfg;
    struct jam_sweep_index at_i;
    jam_sweep_config_point(c, i, &at_i);
    double v = r->v_den ? (double)r->v_num / (double)r->v_den : 0;
    double cells = (double)c->n * (double)at_i.k;
    size_t at = advance(0, snprintf(buf, len, "%.12g,%llu,%.12g,%.12g,", at_i.rho,
                                    (unsigned long long)(1 + i % c->seeds), v,
                                    (double)r->m / cells * v), len);
    if (r->periodic)
        at = advance(at, snprintf(buf + at, len - at, "%llu,%llu",
                                  (unsigned long long)r->transient,
                                  (unsigned long long)r->period), len);
    else
        at = advance(at, snprintf(buf + at, len - at, ","), len);
    if (c->tracers && r->tracers)
        at = advance(at, snprintf(buf + at, len - at, ",%.12g,%.12g",
                                  (double)r->fw_num / (double)r->fw_den,
                                  (double)r->bw_num / (double)r->bw_den), len);
    else if (c->tracers)
        at = advance(at, snprintf(buf + at, len - at, ",,"), len);
    at = advance(at, snprintf(buf + at, len - at, ",%llu,%llu/%llu", (unsigned long long)r->m,
                              (unsigned long long)r->v_num, (unsigned long long)r->v_den), len);
    if (c->kind == JAM_SWEEP_ROAD)
        snprintf(buf + at, len - at, ",%zu,%s", at_i.k, jam_lane_change_name(at_i.lanes));
}

void jam_sweep_row_random(const jam_sweep_table *t, size_t i, const struct jam_sweep_random *r,
                          char *buf, size_t len)
{
    const struct jam_sweep_config *c = &t->cfg;
    struct jam_sweep_index at_i;
    jam_sweep_config_point(c, i, &at_i);
    size_t at = advance(0, snprintf(buf, len, "%.17g,%llu,%.17g,%.17g,%llu,%.17g,%.17g",
                                    at_i.rho, (unsigned long long)(1 + i % c->seeds),
                                    r->velocity, r->flow, (unsigned long long)r->m,
                                    r->velocity_se, r->flow_se), len);
    if (c->tracers)
        snprintf(buf + at, len - at, ",%.17g,%.17g", r->tracers ? r->tracer_forward : NAN,
                 r->tracers ? r->tracer_backward : NAN);
}

double jam_sweep_cell_alpha(const jam_sweep_table *t, size_t c)
{
    return t->cfg.alphas[0] + (double)(c / t->cfg.beta_count) * t->alpha_step;
}

double jam_sweep_cell_beta(const jam_sweep_table *t, size_t c)
{
    return t->cfg.betas[0] + (double)(c % t->cfg.beta_count) * t->beta_step;
}

void jam_sweep_row_cell(const jam_sweep_table *t, size_t c, const struct jam_sweep_open *m,
                        char *buf, size_t len)
{
    const struct jam_nasch_params *model = &t->cfg.nasch;
    double alpha = jam_sweep_cell_alpha(t, c), beta = jam_sweep_cell_beta(t, c), j;
    bool exact = jam_open_predicted_current(model, alpha, beta, &j);
    size_t at = advance(0, snprintf(buf, len, "%.12g,%.12g,%llu", alpha, beta,
                                    (unsigned long long)t->cfg.seeds), len);
    const double v[5] = { m->current, m->current_se, m->bulk_density, m->bulk_density_se,
                          exact ? j : NAN };
    for (int k = 0; k < 5; k++)
        at = advance(at, field(buf + at, len - at, v[k]), len);
    at = advance(at, snprintf(buf + at, len - at, ",%zu,%u", t->cfg.n, model->vmax), len);
    at = advance(at, field(buf + at, len - at, model->p), len);
    field(buf + at, len - at, model->slow_to_start ? model->p0 : NAN);
}

const struct jam_sweep_open *jam_sweep_table_cell(const jam_sweep_table *t, size_t c)
{
    if (t->cfg.kind != JAM_SWEEP_OPEN || c >= jam_sweep_table_rows(t))
        return NULL;
    /* Computed here: the mean over the cell's seeds, once it has them. */
    if (!t->texts[c]) {
        size_t s = (size_t)t->cfg.seeds;
        for (size_t k = 0; k < s; k++)
            if (!jam_sweep_table_has(t, c * s + k))
                return NULL;
        jam_sweep_open_mean(t->opens + c * s, s, &t->cells[c]);
    }
    return &t->cells[c];
}

void jam_sweep_table_row(const jam_sweep_table *t, size_t i, char *buf, size_t len)
{
    if (t->texts[i]) {
        snprintf(buf, len, "%s", t->texts[i]);
        return;
    }
    if (t->cfg.kind == JAM_SWEEP_OPEN) {
        const struct jam_sweep_open *m = jam_sweep_table_cell(t, i);
        if (m)
            jam_sweep_row_cell(t, i, m, buf, len);
        else
            snprintf(buf, len, "%s", "");
    } else if (t->cfg.kind == JAM_SWEEP_RANDOM) {
        jam_sweep_row_random(t, i, &t->randoms[i], buf, len);
    } else {
        jam_sweep_row_exact(t, i, &t->results[i], buf, len);
    }
}

void jam_sweep_table_put(jam_sweep_table *t, size_t i, const struct jam_sweep_result *exact,
                         const struct jam_sweep_random *random, const struct jam_sweep_open *open)
{
    if (i >= t->points || !t->held)
        return;
    if (exact)
        t->results[i] = *exact;
    if (random && t->randoms)
        t->randoms[i] = *random;
    if (open && t->opens)
        t->opens[i] = *open;
    t->held[i] = 1;
    if (!t->partial || t->partial_errno)
        return;
    char row[SWEEP_ROW_MAX];
    jam_sweep_table_row(t, i, row, sizeof row);
    if (fprintf(t->partial, "%zu\t%s\n", i, row) < 0 || fflush(t->partial) != 0)
        t->partial_errno = errno ? errno : EIO;
}

void jam_sweep_table_take(jam_sweep_table *t, const jam_sweep *sw, size_t i)
{
    jam_sweep_table_put(t, i, jam_sweep_result(sw, i), jam_sweep_random_result(sw, i),
                        jam_sweep_open_result(sw, i));
}

const struct jam_sweep_result *jam_sweep_table_result(const jam_sweep_table *t, size_t i)
{
    return jam_sweep_table_has(t, i) && t->results ? &t->results[i] : NULL;
}

const struct jam_sweep_random *jam_sweep_table_random(const jam_sweep_table *t, size_t i)
{
    return jam_sweep_table_has(t, i) && t->randoms ? &t->randoms[i] : NULL;
}

void jam_sweep_table_mean(const jam_sweep_table *t, size_t d, struct jam_sweep_mean *out)
{
    jam_sweep_random_mean(&t->randoms[d * t->cfg.seeds], (size_t)t->cfg.seeds, out);
}

/* A random sweep's density d: the means over its seeds. */
static void means_row(const jam_sweep_table *t, size_t d, char *buf, size_t len)
{
    struct jam_sweep_mean mn;
    jam_sweep_table_mean(t, d, &mn);
    const struct jam_sweep_random *r = &t->randoms[d * t->cfg.seeds];
    size_t at = advance(0, snprintf(buf, len, "%.12g,%llu,%.12g,%.12g,%llu", t->cfg.rhos[d],
                                    (unsigned long long)t->cfg.seeds, mn.velocity, mn.flow,
                                    (unsigned long long)r->m), len);
    double more[6] = { mn.velocity_se, mn.flow_se, mn.forward, mn.forward_se, mn.backward,
                       mn.backward_se };
    for (int k = 0; k < (t->cfg.tracers ? 6 : 2); k++)
        at = advance(at, field(buf + at, len - at, more[k]), len);
}

enum jam_status jam_sweep_table_write_csv(const jam_sweep_table *t, FILE *fp)
{
    char row[SWEEP_ROW_MAX];
    if (t->cfg.kind == JAM_SWEEP_RANDOM && !t->shards) {
        fputs(means_header(t), fp);
        for (size_t d = 0; d < t->cfg.rho_count; d++) {
            means_row(t, d, row, sizeof row);
            fprintf(fp, "%s\n", row);
        }
        return ferror(fp) ? JAM_EIO : JAM_OK;
    }
    /* A shard's CSV starts with the line a merge checks it by. */
    if (t->shards)
        fprintf(fp, "# jamscope sweep shard %llu/%llu: %s\n", (unsigned long long)t->shard,
                (unsigned long long)t->shards, t->identity);
    fputs(jam_sweep_table_header(t), fp);
    for (size_t i = 0; i < jam_sweep_table_rows(t); i++)
        if (!t->shards || i % t->shards == t->shard - 1) {
            jam_sweep_table_row(t, i, row, sizeof row);
            fprintf(fp, "%s\n", row);
        }
    return ferror(fp) ? JAM_EIO : JAM_OK;
}
