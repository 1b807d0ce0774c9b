/*
 * The CLI's sweep: its grid run by the library's engine (jam_sweep_*,
 * src/sweep_grid.c), and its rows, means and CSV.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sweep.h"

/* The grid as the library's sweep engine takes it. */
static void engine_config(const struct sweep *sw, struct jam_sweep_config *c)
{
    jam_sweep_config_defaults(c);
    c->kind = sw->random ? JAM_SWEEP_RANDOM : sw->road ? JAM_SWEEP_ROAD : JAM_SWEEP_RING;
    c->model = sw->model;
    c->rules = (struct jam_road_rules){ .rows = sw->rows, .lanes = JAM_LANE_LEFT_FIRST,
                                        .dual = sw->model.dual, .compete = sw->compete };
    memcpy(c->ks, sw->ks, sizeof c->ks);
    c->k_count = sw->k_count;
    memcpy(c->lanes, sw->lanes, sizeof c->lanes);
    c->lane_count = sw->lane_count;
    c->nasch = sw->nasch;
    c->warmup = sw->warmup;
    c->start = sw->start;
    c->n = sw->n;
    c->rhos = sw->rhos;
    c->rho_count = sw->rho_count;
    c->seeds = sw->seeds;
    c->steps = sw->steps;
    c->tracers = sw->tracers;
}

size_t sweep_points(const struct sweep *sw)
{
    struct jam_sweep_config cfg;
    engine_config(sw, &cfg);
    return jam_sweep_config_points(&cfg);
}

/* Point i as the engine numbers it. */
static struct jam_sweep_index point_of(const struct sweep *sw, size_t i)
{
    struct jam_sweep_config cfg;
    struct jam_sweep_index at;
    engine_config(sw, &cfg);
    jam_sweep_config_point(&cfg, i, &at);
    return at;
}

double sweep_rho(const struct sweep *sw, size_t i)
{
    return point_of(sw, i).rho;
}

size_t sweep_k(const struct sweep *sw, size_t i)
{
    return point_of(sw, i).k;
}

enum jam_lane_change sweep_lanes(const struct sweep *sw, size_t i)
{
    return point_of(sw, i).lanes;
}

struct engine_ctx {
    struct sweep *sw;
    jam_sweep *engine;
};

/* A point done: its result into the CLI's table, then the caller's hook
 * (the partial file), on the worker, one at a time. */
static void point_done(void *ctx, size_t i)
{
    struct engine_ctx *e = ctx;
    if (e->sw->random)
        e->sw->random_results[i] = *jam_sweep_random_result(e->engine, i);
    else
        e->sw->results[i] = *jam_sweep_result(e->engine, i);
    if (e->sw->done)
        e->sw->done(e->sw->done_ctx, i);
}

int sweep_run(struct sweep *sw)
{
    size_t total = sweep_points(sw);
    if (!sw->results)
        sw->results = calloc(total ? total : 1, sizeof *sw->results);
    if (sw->random && !sw->random_results)
        sw->random_results = calloc(total ? total : 1, sizeof *sw->random_results);
    if (!sw->results || (sw->random && !sw->random_results))
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    struct jam_sweep_config cfg;
    engine_config(sw, &cfg);
    struct engine_ctx e = { sw, NULL };
    enum jam_status st = jam_sweep_create(&cfg, &e.engine);
    if (st != JAM_OK)
        return cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "sweep", "%s",
                        jam_strerror(st));
    for (size_t i = 0; sw->skip && i < total; i++)
        if (sw->skip[i])
            jam_sweep_skip(e.engine, i);
    jam_sweep_on_point(e.engine, point_done, &e);
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = sw->threads;
    st = jam_sweep_run(e.engine, &opt);
    jam_sweep_destroy(e.engine);
    return st == JAM_OK ? CLI_OK : cli_fail(CLI_FAILED, "sweep", "%s", jam_strerror(st));
}

void sweep_free(struct sweep *sw)
{
    free(sw->rhos);
    free(sw->results);
    free(sw->random_results);
    sw->rhos = NULL;
    sw->results = NULL;
    sw->random_results = NULL;
}

void sweep_random_mean(const struct sweep *sw, size_t d, struct jam_sweep_mean *out)
{
    jam_sweep_random_mean(&sw->random_results[d * sw->seeds], (size_t)sw->seeds, out);
}

const char *sweep_random_csv_header(const struct sweep *sw)
{
    return sw->tracers ? "rho,seeds,velocity,flow,m,velocity_se,flow_se,tracer_forward,"
                         "tracer_forward_se,tracer_backward,tracer_backward_se\n"
                       : "rho,seeds,velocity,flow,m,velocity_se,flow_se\n";
}

/* A number, or nothing for NaN (a standard error of one value). */
static int field(char *buf, size_t len, double x)
{
    return isfinite(x) ? snprintf(buf, len, ",%.12g", x) : snprintf(buf, len, ",");
}

void sweep_random_row(const struct sweep *sw, size_t d, char *buf, size_t len)
{
    struct jam_sweep_mean mn;
    sweep_random_mean(sw, d, &mn);
    const struct jam_sweep_random *r = &sw->random_results[d * sw->seeds];
    int n = snprintf(buf, len, "%.12g,%llu,%.12g,%.12g,%llu", sw->rhos[d],
                     (unsigned long long)sw->seeds, mn.velocity, mn.flow,
                     (unsigned long long)r->m);
    size_t at = n > 0 && (size_t)n < len ? (size_t)n : len - 1;
    double more[6] = { mn.velocity_se, mn.flow_se, mn.forward, mn.forward_se, mn.backward,
                       mn.backward_se };
    for (int i = 0; i < (sw->tracers ? 6 : 2); i++) {
        n = field(buf + at, len - at, more[i]);
        at += n > 0 && (size_t)n < len - at ? (size_t)n : 0;
    }
}

double sweep_velocity(const struct jam_sweep_result *r)
{
    return r->v_den ? (double)r->v_num / (double)r->v_den : 0;
}

const char *sweep_csv_header(const struct sweep *sw)
{
    /* A random sweep's points (shards, partial files); its CSV has a row
     * a density (sweep_random_csv_header). */
    if (sw->random)
        return sw->tracers ? "rho,seed,velocity,flow,m,velocity_se,flow_se,tracer_forward,"
                             "tracer_backward\n"
                           : "rho,seed,velocity,flow,m,velocity_se,flow_se\n";
    if (sw->road)
        return "rho,seed,velocity,flow,transient,period,m,velocity_exact,K,lane_change\n";
    return sw->tracers ? "rho,seed,velocity,flow,transient,period,tracer_forward,"
                         "tracer_backward,m,velocity_exact\n"
                       : "rho,seed,velocity,flow,transient,period,m,velocity_exact\n";
}

void sweep_format_row(const struct sweep *sw, size_t i, char *buf, size_t len)
{
    if (sw->random)
        sweep_format_random(sw, i, &sw->random_results[i], buf, len);
    else
        sweep_format_exact(sw, i, &sw->results[i], buf, len);
}

void sweep_format_random(const struct sweep *sw, size_t i, const struct jam_sweep_random *r,
                         char *buf, size_t len)
{
    int n = snprintf(buf, len, "%.17g,%llu,%.17g,%.17g,%llu,%.17g,%.17g", sweep_rho(sw, i),
                     (unsigned long long)(1 + i % sw->seeds), r->velocity, r->flow,
                     (unsigned long long)r->m, r->velocity_se, r->flow_se);
    size_t at = n > 0 && (size_t)n < len ? (size_t)n : len - 1;
    if (sw->tracers)
        snprintf(buf + at, len - at, ",%.17g,%.17g", r->tracers ? r->tracer_forward : NAN,
                 r->tracers ? r->tracer_backward : NAN);
}

void sweep_format_exact(const struct sweep *sw, size_t i, const struct jam_sweep_result *r,
                        char *buf, size_t len)
{
    double v = sweep_velocity(r);
    double cells = (double)sw->n * (double)sweep_k(sw, i);
    int n = snprintf(buf, len, "%.12g,%llu,%.12g,%.12g,", sweep_rho(sw, i),
                     (unsigned long long)(1 + i % sw->seeds), v, (double)r->m / cells * v);
    size_t at = n > 0 && (size_t)n < len ? (size_t)n : len - 1;
    if (r->periodic)
        n = snprintf(buf + at, len - at, "%llu,%llu", (unsigned long long)r->transient,
                     (unsigned long long)r->period);
    else
        n = snprintf(buf + at, len - at, ",");
    at += n > 0 && (size_t)n < len - at ? (size_t)n : 0;
    if (sw->tracers) {
        if (r->tracers)
            n = snprintf(buf + at, len - at, ",%.12g,%.12g", (double)r->fw_num / (double)r->fw_den,
                         (double)r->bw_num / (double)r->bw_den);
        else
            n = snprintf(buf + at, len - at, ",,");
        at += n > 0 && (size_t)n < len - at ? (size_t)n : 0;
    }
    n = snprintf(buf + at, len - at, ",%llu,%llu/%llu", (unsigned long long)r->m,
                 (unsigned long long)r->v_num, (unsigned long long)r->v_den);
    at += n > 0 && (size_t)n < len - at ? (size_t)n : 0;
    if (sw->road)
        snprintf(buf + at, len - at, ",%zu,%s", sweep_k(sw, i), jam_lane_change_name(sweep_lanes(sw, i)));
}

int sweep_parse_densities(struct sweep *sw, const char *text)
{
    double first, step;
    size_t count;
    char why[256];
    if (jam_parse_density_steps(text, strlen(text), 1000000, &first, &step, &count, why,
                                sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, "--densities", "%s", why);
    sw->rho_count = count;
    sw->rhos = malloc(sw->rho_count * sizeof *sw->rhos);
    if (!sw->rhos)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; i < sw->rho_count; i++)
        sw->rhos[i] = first + (double)i * step;
    return CLI_OK;
}

double sweep_theory(const struct jam_model *model, double rho)
{
    if (rho <= 0)
        return jam_rule_describe(model->rule)->capped ? 1 : NAN;
    return jam_model_predicted_velocity_at(model, rho);
}
