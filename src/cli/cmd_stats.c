/* jamscope stats: the observables of every step t = 0..T as CSV or JSON,
 * then the run's summary: transient, period, final and predicted
 * velocity. */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "stats_open.h"

static const char help[] =
    "usage: jamscope stats --init SPEC [OPTIONS]\n\n"
    "One record per step t = 0..T with the columns\n"
    "  t,density,velocity,free,clusters,hole_clusters,m,moves,\n"
    "  longest_cluster,longest_hole_cluster\n"
    "(velocity = moves/m for the next step, the paper's average velocity;\n"
    "longest_* = 0 when there is no cluster), then the summary: transient\n"
    "(first t with T^(t+p) X = T^t X), smallest period p, the velocity in\n"
    "the periodic regime and the paper's prediction.  CSV puts the summary\n"
    "in '# key=value' lines after the records.\n\n"
    "On the line (--lattice line) the records describe the window A..B with\n"
    "its true neighbours (runs clipped to the window); --tag X1,X2 follows the\n"
    "particles starting at sites X1 < X2 and adds the columns\n"
    "tag_left,tag_right,tag_velocity (their positions and the velocity of the\n"
    "subconfiguration between them, Proposition var-pr-unb); the summary has\n"
    "no period (the line never repeats) and the final velocity is the window's\n"
    "at t = T.\n\n"
    "With --tracer: the columns tracer_x,tracer_s,tracer_v (tracer2_x, ... for\n"
    "more), and in the summary each tracer's asymptotic speed (exact on a\n"
    "ring) and the paper's prediction for the slow model (Theorem tr-th).\n\n"
    "The random model (--model nasch) has no period: its summary has the\n"
    "velocity at t = T, the time averages, and as predicted_velocity the\n"
    "literature's exact stationary value where there is one (V = 1, or\n"
    "p = 0); its tracers' speeds are S(T)/T.\n\n"
    CLI_RUN_HELP
    "  --format csv|json    output format (default csv, or FILE's extension)\n"
    "  --cycle-limit S      give up the period search after S steps\n"
    "                       (default 16 N + 1024)\n"
    "  --no-cycle           skip the transient and period search\n"
    "  --tag X1,X2          follow two particles (line, slow model and dual)\n"
    "  --profile FILE       the open road: the density of each site, averaged\n"
    "                       over t = T0..T, as CSV (x,density)\n"
    "  --warmup T0          time averages over t = T0..T in the summary:\n"
    "                       mean_velocity, mean_flow (moves/N) and each\n"
    "                       tracer's mean speed, with standard errors by\n"
    "                       batch means (20 batches of floor(n/20) steps of\n"
    "                       the n = T - T0 + 1, the first n mod 20 dropped);\n"
    "                       always there for the random model (T0 = 0)\n"
    "  -h, --help           this text\n";

enum { OPT_CYCLE_LIMIT = 2000, OPT_NO_CYCLE, OPT_TAG, OPT_WARMUP, OPT_PROFILE };

/* --warmup's time averages: velocity, flow, each tracer's jumps. */
struct averages {
    bool on;
    uint64_t warmup;
    struct jam_batches velocity, flow, tracer[CLI_TRACERS];
    struct open_stats open;
};

struct summary {
    bool line;           /* no cycle search; prediction from the density */
    bool random;         /* no cycle search; the literature's prediction, if any */
    bool open;           /* the open road: no cycle search */
    double line_prediction; /* < 0: none */
    bool searched;
    enum jam_status status;
    uint64_t transient, period;
    uint64_t final_num, final_den;
    uint64_t pred_num, pred_den;
};

static double ratio(uint64_t num, uint64_t den)
{
    return den ? (double)num / (double)den : 0.0;
}

/* Writes a JSON string literal. */
static void json_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(fp, "\\%c", c);
        else if (c < 0x20)
            fprintf(fp, "\\u%04x", c);
        else
            fputc(c, fp);
    }
    fputc('"', fp);
}

/* The tagged particles' columns, if any. */
struct tags {
    bool on;
    int64_t left, right;
    double velocity;
};

/* Column names of tracer k (0-based): tracer_x, then tracer2_x, ... */
static void tracer_key(char *buf, size_t len, size_t k, const char *what)
{
    if (k == 0)
        snprintf(buf, len, "tracer_%s", what);
    else
        snprintf(buf, len, "tracer%zu_%s", k + 1, what);
}

static void tracer_fields(FILE *fp, bool json, uint64_t t, const jam_sim *sim)
{
    for (size_t k = 0; k < jam_sim_tracer_count(sim); k++) {
        const struct jam_tracer *tr = jam_sim_tracer(sim, k);
        if (!json) {
            fprintf(fp, ",%lld,%lld,", (long long)tr->y, (long long)tr->s);
            if (t > 0)
                fprintf(fp, "%.12g", (double)tr->s / (double)t);
            continue;
        }
        char kx[40], ks[40], kv[40];
        tracer_key(kx, sizeof kx, k, "x");
        tracer_key(ks, sizeof ks, k, "s");
        tracer_key(kv, sizeof kv, k, "v");
        fprintf(fp, ", \"%s\": %lld, \"%s\": %lld, \"%s\": ", kx, (long long)tr->y, ks,
                (long long)tr->s, kv);
        if (t > 0)
            fprintf(fp, "%.12g", (double)tr->s / (double)t);
        else
            fputs("null", fp);
    }
}

static void record(FILE *fp, bool json, bool first, uint64_t t,
                   const struct jam_observables *o, const struct tags *tg, jam_sim *sim)
{
    double density = (double)o->particles / (double)o->sites;
    double v = jam_observables_velocity(o);
    if (!json) {
        fprintf(fp, "%llu,%.12g,%.12g,%llu,%llu,%llu,%llu,%llu,%llu,%llu",
                (unsigned long long)t, density, v,
                (unsigned long long)o->free, (unsigned long long)o->clusters,
                (unsigned long long)o->hole_clusters,
                (unsigned long long)o->particles, (unsigned long long)o->moves,
                (unsigned long long)o->longest_cluster,
                (unsigned long long)o->longest_hole_cluster);
        if (tg->on)
            fprintf(fp, ",%lld,%lld,%.12g", (long long)tg->left,
                    (long long)tg->right, tg->velocity);
        tracer_fields(fp, json, t, sim);
        open_stats_record(fp, json, sim);
        fputc('\n', fp);
        return;
    }
    fprintf(fp,
            "%s    {\"t\": %llu, \"density\": %.12g, \"velocity\": %.12g, "
            "\"free\": %llu, \"clusters\": %llu, \"hole_clusters\": %llu, "
            "\"m\": %llu, \"moves\": %llu, \"longest_cluster\": %llu, "
            "\"longest_hole_cluster\": %llu",
            first ? "" : ",\n", (unsigned long long)t, density, v,
            (unsigned long long)o->free, (unsigned long long)o->clusters,
            (unsigned long long)o->hole_clusters,
            (unsigned long long)o->particles, (unsigned long long)o->moves,
            (unsigned long long)o->longest_cluster,
            (unsigned long long)o->longest_hole_cluster);
    if (tg->on)
        fprintf(fp, ", \"tag_left\": %lld, \"tag_right\": %lld, \"tag_velocity\": %.12g",
                (long long)tg->left, (long long)tg->right, tg->velocity);
    tracer_fields(fp, json, t, sim);
    open_stats_record(fp, json, sim);
    fputc('}', fp);
}

static void write_averages(FILE *fp, bool json, const struct averages *a, size_t tracers);

/* The summary (JSON: its object, closed after the averages, if any). */
static void write_summary_body(FILE *fp, bool json, const struct summary *s);

static void write_summary(FILE *fp, bool json, const struct summary *s,
                          const struct averages *avg, size_t tracers)
{
    write_summary_body(fp, json, s);
    if (avg && avg->on)
        write_averages(fp, json, avg, tracers);
    if (json)
        fputc('}', fp);
}

static void write_summary_body(FILE *fp, bool json, const struct summary *s)
{
    char fin[48], pred[48];
    snprintf(fin, sizeof fin, "%llu/%llu", (unsigned long long)s->final_num,
             (unsigned long long)s->final_den);
    snprintf(pred, sizeof pred, "%llu/%llu", (unsigned long long)s->pred_num,
             (unsigned long long)s->pred_den);
    bool found = s->searched && s->status == JAM_OK;
    const char *why_not = s->open     ? "an open road has no period"
                          : s->random ? "a random model has no period"
                          : s->line ? "not on the unbounded line"
                          : s->searched ? "step limit reached" : "skipped";
    if (s->line || s->random) {
        if (!json) {
            fprintf(fp, "# transient=\n# period=\n# final_velocity=%.12g\n"
                        "# final_velocity_exact=%s\n# cycle_search=%s\n",
                    ratio(s->final_num, s->final_den), fin, why_not);
            if (s->line_prediction >= 0)
                fprintf(fp, "# predicted_velocity=%.12g\n", s->line_prediction);
            else
                fputs("# predicted_velocity=\n", fp);
            fputs("# predicted_velocity_exact=\n", fp);
            return;
        }
        fprintf(fp, "  \"summary\": {\"transient\": null, \"period\": null, "
                    "\"final_velocity\": %.12g, \"final_velocity_exact\": \"%s\", "
                    "\"cycle_search\": \"%s\", \"predicted_velocity\": ",
                ratio(s->final_num, s->final_den), fin, why_not);
        if (s->line_prediction >= 0)
            fprintf(fp, "%.12g", s->line_prediction);
        else
            fputs("null", fp);
        fputs(", \"predicted_velocity_exact\": null", fp);
        return;
    }
    if (!json) {
        if (found)
            fprintf(fp, "# transient=%llu\n# period=%llu\n"
                        "# final_velocity=%.12g\n# final_velocity_exact=%s\n",
                    (unsigned long long)s->transient,
                    (unsigned long long)s->period,
                    ratio(s->final_num, s->final_den), fin);
        else
            fprintf(fp, "# transient=\n# period=\n# final_velocity=\n"
                        "# final_velocity_exact=\n# cycle_search=%s\n", why_not);
        fprintf(fp, "# predicted_velocity=%.12g\n# predicted_velocity_exact=%s\n",
                ratio(s->pred_num, s->pred_den), pred);
        return;
    }
    fputs("  \"summary\": {", fp);
    if (found)
        fprintf(fp, "\"transient\": %llu, \"period\": %llu, "
                    "\"final_velocity\": %.12g, \"final_velocity_exact\": \"%s\", ",
                (unsigned long long)s->transient, (unsigned long long)s->period,
                ratio(s->final_num, s->final_den), fin);
    else
        fprintf(fp, "\"transient\": null, \"period\": null, "
                    "\"final_velocity\": null, \"final_velocity_exact\": null, "
                    "\"cycle_search\": \"%s\", ", why_not);
    fprintf(fp, "\"predicted_velocity\": %.12g, \"predicted_velocity_exact\": \"%s\"",
            ratio(s->pred_num, s->pred_den), pred);
}


/* The time averages of --warmup, after the summary (JSON: in it). */
static void write_averages(FILE *fp, bool json, const struct averages *a, size_t tracers)
{
    struct jam_mean v, f;
    jam_batches_result(&a->velocity, &v);
    jam_batches_result(&a->flow, &f);
    if (!json)
        fprintf(fp, "# warmup=%llu\n# batches=%llu\n# batch_size=%llu\n",
                (unsigned long long)a->warmup, (unsigned long long)v.batches,
                (unsigned long long)v.batch_size);
    else
        fprintf(fp, ", \"warmup\": %llu, \"batches\": %llu, \"batch_size\": %llu",
                (unsigned long long)a->warmup, (unsigned long long)v.batches,
                (unsigned long long)v.batch_size);
    stats_pair(fp, json, "mean_velocity", &v);
    stats_pair(fp, json, "mean_flow", &f);
    for (size_t k = 0; k < tracers; k++) {
        char key[48];
        struct jam_mean m;
        if (k)
            snprintf(key, sizeof key, "tracer%zu_mean_speed", k + 1);
        else
            snprintf(key, sizeof key, "tracer_mean_speed");
        jam_batches_result(&a->tracer[k], &m);
        stats_pair(fp, json, key, &m);
    }
    open_stats_summary(fp, json, &a->open);
}

/* Writes one key/value pair of the tracer summary (value NULL: empty). */
static void summary_pair(FILE *fp, bool json, bool *first, const char *key,
                         const char *value, bool quoted)
{
    if (!json) {
        fprintf(fp, "# %s=%s\n", key, value ? value : "");
        return;
    }
    fprintf(fp, "%s\"%s\": ", *first ? "" : ", ", key);
    if (!value)
        fputs("null", fp);
    else if (quoted)
        fprintf(fp, "\"%s\"", value);
    else
        fputs(value, fp);
    *first = false;
}

/* The tracers' asymptotic speeds (jam_sim_tracer_summary): exact on a
 * ring from t = 0 (x0, not stepped), else S(T)/T of the run (sim); and
 * the paper's prediction (Theorem tr-th) where it makes one. */
static int tracer_summary(FILE *fp, bool json, size_t tracers, jam_sim *x0, jam_sim *sim,
                          uint64_t limit)
{
    bool first = true;
    if (json)
        fputs(",\n  \"tracers\": {", fp);
    for (size_t k = 0; k < tracers; k++) {
        char key[64], val[64], exact[64], suffix[24] = "";
        if (k)
            snprintf(suffix, sizeof suffix, "%zu", k + 1);
        struct jam_tracer_summary ts;
        enum jam_status st = jam_sim_tracer_summary(x0, k, limit, &ts);
        if (st == JAM_OK && !ts.exact)
            st = jam_sim_tracer_summary(sim, k, limit, &ts);
        if (st != JAM_OK)
            return cli_fail(CLI_FAILED, "stats", "%s", jam_strerror(st));
        if (ts.exact && ts.have) {
            snprintf(key, sizeof key, "tracer%s_transient", suffix);
            snprintf(val, sizeof val, "%llu", (unsigned long long)ts.transient);
            summary_pair(fp, json, &first, key, val, false);
            snprintf(key, sizeof key, "tracer%s_period", suffix);
            snprintf(val, sizeof val, "%llu", (unsigned long long)ts.period);
            summary_pair(fp, json, &first, key, val, false);
        }
        snprintf(key, sizeof key, "tracer%s_speed", suffix);
        snprintf(val, sizeof val, "%.12g", (double)ts.speed_num / (double)ts.speed_den);
        summary_pair(fp, json, &first, key, ts.have ? val : NULL, false);
        snprintf(key, sizeof key, "tracer%s_speed_exact", suffix);
        snprintf(exact, sizeof exact, "%lld/%llu", (long long)ts.speed_num,
                 (unsigned long long)ts.speed_den);
        summary_pair(fp, json, &first, key, ts.have ? exact : NULL, true);
        snprintf(key, sizeof key, "tracer%s_predicted", suffix);
        snprintf(val, sizeof val, "%.12g", (double)ts.predicted_num / (double)ts.predicted_den);
        summary_pair(fp, json, &first, key, ts.predicted ? val : NULL, false);
        snprintf(key, sizeof key, "tracer%s_predicted_exact", suffix);
        snprintf(exact, sizeof exact, "%lld/%llu", (long long)ts.predicted_num,
                 (unsigned long long)ts.predicted_den);
        summary_pair(fp, json, &first, key, ts.predicted ? exact : NULL, true);
    }
    if (json)
        fputs("}", fp);
    return CLI_OK;
}

/* The transient and period of the orbit of the initial configuration
 * (`x0`, a simulation that has not stepped), and the velocity at the start
 * of its periodic regime: jam_sim_summary's. */
static int summarise(jam_sim *x0, uint64_t limit, struct summary *s)
{
    s->final_num = 0;
    s->final_den = 1;
    if (!s->searched)
        return CLI_OK;
    struct jam_sim_summary sum;
    struct cli_ticker *ticker = cli_ticker_start("stats", "the exact transient and period");
    s->status = jam_sim_summary(x0, limit, &sum);
    cli_ticker_stop(ticker);
    if (s->status == JAM_ENOMEM)
        return cli_fail(CLI_FAILED, "stats", "out of memory in the period search");
    if (s->status != JAM_OK)
        return CLI_OK;
    s->transient = sum.transient;
    s->period = sum.period;
    s->final_num = sum.velocity_num;
    s->final_den = sum.velocity_den;
    return CLI_OK;
}

/* stats for the road: the 1D columns (along x, runs along each row), then
 * lane_left,lane_right and row<y>_density,row<y>_velocity. */
static int road_stats(struct cli_run *run, bool json, const struct summary *sum_opts,
                      uint64_t limit, uint64_t warmup, const char *profile)
{
    jam_sim *sim;
    int rc = cli_sim_open(run, &sim);
    if (rc != CLI_OK)
        return rc;
    /* An open road's flow through its ends and middle, past the warmup. */
    struct open_stats os;
    if ((rc = open_stats_init(&os, run, run->steps - warmup + 1, profile != NULL)) != CLI_OK) {
        jam_sim_destroy(sim);
        return rc;
    }
    const size_t k = (size_t)run->rows;
    const uint64_t n = run->sites;
    uint64_t *rp = calloc(k, sizeof *rp), *rf = calloc(k, sizeof *rf);
    jam_sim *x0 = NULL;
    struct cli_output out = { 0 };
    rc = CLI_FAILED;
    if (!rp || !rf) {
        cli_fail(CLI_FAILED, "stats", "out of memory");
        goto done;
    }
    if ((rc = cli_sim_open(run, &x0)) != CLI_OK)
        goto done;
    if ((rc = cli_output_open(&out, run->output)) != CLI_OK)
        goto done;
    FILE *fp = out.fp;
    if (json) {
        fprintf(fp, "{\n  \"model\": \"road2d\", \"dual\": %s, \"rows\": \"%s\", "
                    "\"lane_change\": \"%s\", \"compete\": \"%s\", \"init\": ",
                run->road_rules.dual ? "true" : "false", jam_rows_name(run->road_rules.rows),
                jam_lane_change_name(run->road_rules.lanes),
                jam_compete_name(run->road_rules.compete));
        json_string(fp, run->init_text);
        if (run->open) {
            fputs(", ", fp);
            open_stats_header(fp, json, run);
            fprintf(fp, "\"lattice\": \"open\"");
        }
        fprintf(fp, ", \"N\": %llu, \"K\": %zu, \"m\": %zu, \"steps\": %llu,\n  \"records\": [\n",
                (unsigned long long)n, k, jam_sim_particles(sim),
                (unsigned long long)run->steps);
    } else {
        fputs("t,density,velocity,free,clusters,hole_clusters,m,moves,longest_cluster,"
              "longest_hole_cluster,lane_left,lane_right", fp);
        for (size_t y = 0; y < k; y++)
            fprintf(fp, ",row%zu_density,row%zu_velocity", y, y);
        if (run->open)
            open_stats_header(fp, json, run);
        fputc('\n', fp);
    }
    struct jam_road_observables o;
    for (uint64_t t = 0;; t++) {
        jam_sim_observe_road(sim, &o, rp, rf);
        double density = (double)o.particles / (double)o.sites;
        double v = o.particles ? (double)o.forward / (double)o.particles : 0;
        if (!json) {
            fprintf(fp, "%llu,%.12g,%.12g,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu",
                    (unsigned long long)t, density, v, (unsigned long long)o.forward,
                    (unsigned long long)o.clusters, (unsigned long long)o.hole_clusters,
                    (unsigned long long)o.particles, (unsigned long long)o.forward,
                    (unsigned long long)o.longest_cluster,
                    (unsigned long long)o.longest_hole_cluster,
                    (unsigned long long)o.left, (unsigned long long)o.right);
            for (size_t y = 0; y < k; y++)
                fprintf(fp, ",%.12g,%.12g", (double)rp[y] / (double)n,
                        rp[y] ? (double)rf[y] / (double)rp[y] : 0.0);
            if (run->open)
                open_stats_record(fp, json, sim);
            fputc('\n', fp);
        } else {
            fprintf(fp, "%s    {\"t\": %llu, \"density\": %.12g, \"velocity\": %.12g, "
                        "\"free\": %llu, \"clusters\": %llu, \"hole_clusters\": %llu, "
                        "\"m\": %llu, \"moves\": %llu, \"longest_cluster\": %llu, "
                        "\"longest_hole_cluster\": %llu, \"lane_left\": %llu, "
                        "\"lane_right\": %llu, \"row_density\": [",
                    t ? ",\n" : "", (unsigned long long)t, density, v,
                    (unsigned long long)o.forward, (unsigned long long)o.clusters,
                    (unsigned long long)o.hole_clusters, (unsigned long long)o.particles,
                    (unsigned long long)o.forward, (unsigned long long)o.longest_cluster,
                    (unsigned long long)o.longest_hole_cluster, (unsigned long long)o.left,
                    (unsigned long long)o.right);
            for (size_t y = 0; y < k; y++)
                fprintf(fp, "%s%.12g", y ? ", " : "", (double)rp[y] / (double)n);
            fputs("], \"row_velocity\": [", fp);
            for (size_t y = 0; y < k; y++)
                fprintf(fp, "%s%.12g", y ? ", " : "",
                        rp[y] ? (double)rf[y] / (double)rp[y] : 0.0);
            fputc(']', fp);
            if (run->open)
                open_stats_record(fp, json, sim);
            fputc('}', fp);
        }
        if (t >= warmup)
            open_stats_add(&os, sim);
        if (t == run->steps || ferror(fp))
            break;
        jam_sim_step(sim, 1);
    }
    if (json)
        fputs("\n  ],\n", fp);

    /* The summary: period and transient; the velocity at the start of the
     * periodic regime; Theorem 2D-th's upper bound min(1, 1/rho - 1). */
    struct summary sum = *sum_opts;
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    jam_model_predicted_velocity(&slow, n * k, jam_sim_particles(x0), &sum.pred_num,
                                 &sum.pred_den);
    if (run->random) {
        /* A braking road has no period: its velocity at t = T. */
        sum.random = true;
        sum.line_prediction = -1;
        jam_observables_velocity_exact(&(struct jam_observables){ .particles = o.particles,
                                                                   .moves = o.forward },
                                       &sum.final_num, &sum.final_den);
        rc = CLI_OK;
    } else {
        rc = summarise(x0, limit, &sum);
    }
    if (rc == CLI_OK) {
        write_summary(fp, json, &sum, NULL, 0);
        if (run->open && !json)
            fprintf(fp, "# warmup=%llu\n", (unsigned long long)warmup);
        else if (run->open)
            fprintf(fp, ", \"warmup\": %llu", (unsigned long long)warmup);
        open_stats_summary(fp, json, &os);
        if (run->random && json)
            fputs("\n}\n", fp);
        else if (json)
            fputs(",\n  \"prediction\": \"upper bound (Theorem 2D-th)\"\n}\n", fp);
        else if (!run->random)
            fputs("# prediction=upper bound (Theorem 2D-th)\n", fp);
    }
    rc = cli_output_close(&out, rc == CLI_OK) == CLI_OK ? rc : CLI_FAILED;
    if (rc == CLI_OK && profile)
        rc = open_stats_profile(&os, run, profile);
done:
    open_stats_finish(&os);
    free(rp);
    free(rf);
    jam_sim_destroy(x0);
    jam_sim_destroy(sim);
    return rc;
}

/* The CSV's header, or the JSON's opening up to its records. */
static void header(FILE *fp, bool json, const struct cli_run *run, jam_sim *sim, bool tagged)
{
    if (json) {
        fprintf(fp, "{\n  \"model\": \"%s\", \"dual\": %s, \"lattice\": \"%s\", ",
                jam_sim_model_name(sim), run->model.dual ? "true" : "false",
                run->lattice ? run->lattice : "ring");
        if (run->open)
            open_stats_header(fp, json, run);
        if (run->nasch) {
            const struct jam_nasch_params *np = &run->nasch_params;
            fprintf(fp, "\"vmax\": %u, \"p\": %.12g, \"p0\": ", np->vmax, np->p);
            if (np->slow_to_start)
                fprintf(fp, "%.12g", np->p0);
            else
                fputs("null", fp);
            fprintf(fp, ", \"seed\": %llu, ", (unsigned long long)np->seed);
        }
        fputs("\"init\": ", fp);
        json_string(fp, run->init_text);
        if (run->line)
            fprintf(fp, ", \"window\": [%lld, %lld]", (long long)run->first,
                    (long long)run->last);
        fprintf(fp, ", \"N\": %llu, \"m\": %llu, \"steps\": %llu,\n  \"records\": [\n",
                (unsigned long long)run->sites,
                (unsigned long long)jam_sim_particles(sim),
                (unsigned long long)run->steps);
    } else {
        fputs("t,density,velocity,free,clusters,hole_clusters,m,moves,"
              "longest_cluster,longest_hole_cluster", fp);
        if (tagged)
            fputs(",tag_left,tag_right,tag_velocity", fp);
        for (size_t k = 0; k < run->tracers; k++) {
            char kx[40], ks[40], kv[40];
            tracer_key(kx, sizeof kx, k, "x");
            tracer_key(ks, sizeof ks, k, "s");
            tracer_key(kv, sizeof kv, k, "v");
            fprintf(fp, ",%s,%s,%s", kx, ks, kv);
        }
        if (run->open)
            open_stats_header(fp, json, run);
        fputc('\n', fp);
    }
}

/* A record a step, t = 0..T, with the time averages past the warmup;
 * *o is the last step's observables. */
static int records(FILE *fp, bool json, const struct cli_run *run, jam_sim *sim, bool tagged,
                   struct averages *avg, struct jam_observables *o)
{
    int rc = CLI_OK;
    int64_t tracer_s0[CLI_TRACERS] = { 0 };
    for (uint64_t t = 0;; t++) {
        struct tags tg = { .on = tagged };
        if (jam_sim_observe(sim, o) != JAM_OK) {
            rc = cli_sim_failed(sim);
            break;
        }
        if (tagged) {
            struct jam_observables between;
            int64_t at[2];
            if (jam_sim_tags(sim, at, &between) != JAM_OK) {
                rc = cli_sim_failed(sim);
                break;
            }
            tg.left = at[0];
            tg.right = at[1];
            tg.velocity = jam_observables_velocity(&between);
        }
        record(fp, json, t == 0, t, o, &tg, sim);
        if (avg->on && t >= avg->warmup) {
            jam_batches_add(&avg->velocity, jam_observables_velocity(o));
            jam_batches_add(&avg->flow, (double)o->moves / (double)o->sites);
            open_stats_add(&avg->open, sim);
        }
        if (t == run->steps || ferror(fp))
            break;
        if (avg->on && t >= avg->warmup)
            for (size_t k = 0; k < run->tracers; k++)
                tracer_s0[k] = jam_sim_tracer(sim, k)->s;
        if (jam_sim_step(sim, 1) != JAM_OK) {
            rc = cli_sim_failed(sim);
            break;
        }
        if (avg->on && t >= avg->warmup)
            for (size_t k = 0; k < run->tracers; k++)
                jam_batches_add(&avg->tracer[k],
                                (double)(jam_sim_tracer(sim, k)->s - tracer_s0[k]));
    }
    return rc;
}

/* The summary: the random model's v(T), the line's, or the ring's orbit
 * from t = 0 (x0). */
static int summary_of(const struct cli_run *run, const struct jam_observables *o, jam_sim *x0,
                      uint64_t limit, struct summary *sum)
{
    int rc = CLI_OK;
    if (run->open) {
        /* The open road: v(T); its current is in the averages. */
        sum->random = sum->open = true;
        sum->line_prediction = -1;
        jam_observables_velocity_exact(o, &sum->final_num, &sum->final_den);
    } else if (run->random) {
        /* The random model: v(T), and the literature's value at rho. */
        double rho = (double)o->particles / (double)o->sites, v;
        sum->random = true;
        sum->line_prediction = -1;
        if (run->line && !jam_init_line_density(&run->init, &rho))
            rho = -1;
        if (jam_nasch_predicted_velocity(&run->nasch_params, rho, &v))
            sum->line_prediction = v;
        jam_observables_velocity_exact(o, &sum->final_num, &sum->final_den);
    } else if (run->line) {
        double rho;
        sum->line = true;
        sum->line_prediction = -1;
        if (jam_init_line_density(&run->init, &rho) && rho > 0)
            sum->line_prediction = jam_model_predicted_velocity_at(&run->model, rho);
        jam_observables_velocity_exact(o, &sum->final_num, &sum->final_den);
    } else {
        jam_model_predicted_velocity(&run->model, run->sites, jam_sim_particles(x0),
                                     &sum->pred_num, &sum->pred_den);
        rc = summarise(x0, limit, sum);
    }
    return rc;
}

/* --tag X1,X2: two distinct sites. */
static int parse_tag(char *arg, int64_t tags[2])
{
    char *comma = strchr(arg, ',');
    if (!comma)
        return cli_fail(CLI_USAGE, "--tag", "expected X1,X2, got '%s'", arg);
    *comma = ':';
    int rc = cli_parse_range("--tag", arg, &tags[0], &tags[1]);
    *comma = ',';
    if (rc)
        return rc;
    if (tags[0] == tags[1])
        return cli_fail(CLI_USAGE, "--tag", "the two particles must differ");
    return CLI_OK;
}

/* --profile FILE: the open road's, a .csv (or a name that says none). */
static int check_profile(const char *profile, const struct cli_run *run)
{
    if (!run->open)
        return cli_fail(CLI_USAGE, "--profile", "the profile is the open road's "
                        "(--lattice open)");
    enum jam_format format;
    return cli_format_pick("stats --profile", profile, NULL, JAM_FORMAT_BIT(CSV),
                           JAM_FORMAT_CSV, &format);
}

int cmd_stats(int argc, char **argv)
{
    static const struct option longopts[] = {
        CLI_RUN_LONG_OPTIONS,
        { "cycle-limit", required_argument, NULL, OPT_CYCLE_LIMIT },
        { "no-cycle", no_argument, NULL, OPT_NO_CYCLE },
        { "tag", required_argument, NULL, OPT_TAG },
        { "warmup", required_argument, NULL, OPT_WARMUP },
        { "profile", required_argument, NULL, OPT_PROFILE },
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct cli_run run;
    cli_run_defaults(&run);
    bool json = false;
    struct summary sum = { .searched = true };
    uint64_t limit = 0;
    int64_t tags[2];
    bool tagged = false;
    struct averages avg = { 0 };
    const char *profile = NULL;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h" CLI_RUN_SHORT_OPTIONS, longopts,
                              NULL)) != -1) {
        switch (opt) {
        case 'h':
            cli_help(help);
            return CLI_OK;
        case '?':
        case ':':
            return cli_bad_option("stats", opt, argv);
        case OPT_CYCLE_LIMIT:
            if ((rc = cli_parse_u64("--cycle-limit", optarg, UINT64_MAX, &limit)))
                return rc;
            break;
        case OPT_NO_CYCLE:
            sum.searched = false;
            break;
        case OPT_PROFILE:
            profile = optarg;
            break;
        case OPT_WARMUP:
            if ((rc = cli_parse_u64("--warmup", optarg, UINT64_MAX, &avg.warmup)))
                return rc;
            avg.on = true;
            break;
        case OPT_TAG:
            if ((rc = parse_tag(optarg, tags)) != CLI_OK)
                return rc;
            tagged = true;
            break;
        default:
            rc = cli_run_option(&run, opt, optarg);
            if (rc != CLI_OK)
                return rc == 1 ? cli_bad_option("stats", '?', argv) : rc;
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "stats", "unexpected argument '%s'", argv[optind]);
    enum jam_format format;
    if ((rc = cli_format_pick("stats", run.output, run.format,
                              JAM_FORMAT_BIT(CSV) | JAM_FORMAT_BIT(JSON), JAM_FORMAT_CSV,
                              &format)) != CLI_OK)
        return rc;
    json = format == JAM_FORMAT_JSON;
    if (run.start)
        return cli_fail(CLI_USAGE, "--start", "stats runs from t = 0 (its summary is the "
                        "orbit's); --start is for print, diagram and animate");
    if (avg.on && avg.warmup > run.steps)
        return cli_fail(CLI_USAGE, "--warmup", "T0=%llu is past the last step T=%llu",
                        (unsigned long long)avg.warmup, (unsigned long long)run.steps);
    if (run.road) {
        if (avg.on && !run.open)
            return cli_fail(CLI_USAGE, "--warmup", "time averages are for the 1D models and "
                            "the open road");
        if (tagged)
            return cli_fail(CLI_USAGE, "--tag", "tagged particles follow the 1D models");
        if (profile && (rc = check_profile(profile, &run)) != CLI_OK)
            return rc;
        if ((rc = cli_run_finish(&run, 9)) != CLI_OK)
            return rc;
        return road_stats(&run, json, &sum, limit ? limit : 64 * run.sites * run.rows + 4096,
                          avg.warmup, profile);
    }
    if (profile && (rc = check_profile(profile, &run)) != CLI_OK)
        return rc;
    if (tagged && !run.line)
        return cli_fail(CLI_USAGE, "--tag", "tagged particles need --lattice line");
    if (tagged && jam_rule_describe(run.model.rule)->radius != 1)
        return cli_fail(CLI_USAGE, "--tag", "tagged particles follow the slow model "
                        "(and its dual)");
    run.tagged = tagged;
    if (tagged) {
        run.tags[0] = tags[0];
        run.tags[1] = tags[1];
    }
    /* Two rings to step, the unstepped copy for the summary (two more and
     * its moving mask), and the period search's five. */
    if ((rc = cli_run_finish(&run, 10)) != CLI_OK) {
        cli_run_release(&run);
        return rc;
    }
    if (limit == 0)
        limit = run.sites * 16 + 1024;

    jam_sim *sim;
    if ((rc = cli_sim_open(&run, &sim)) != CLI_OK) {
        cli_run_release(&run);
        return rc;
    }
    cli_sim_share_steps(sim, &run);
    /* The summary is the orbit's from t = 0: a second simulation that
     * stays there (a ring; the line has no orbit). */
    jam_sim *x0 = NULL;
    struct cli_output out = { 0 };
    if (!run.line && !run.random && (rc = cli_sim_open(&run, &x0)) != CLI_OK)
        goto done;
    if (run.random)
        avg.on = true;
    uint64_t samples = run.steps - avg.warmup + 1;
    jam_batches_init(&avg.velocity, samples, JAM_BATCHES);
    jam_batches_init(&avg.flow, samples, JAM_BATCHES);
    /* A tracer's jumps are made between records: T - T0 of them. */
    for (size_t k = 0; k < run.tracers; k++)
        jam_batches_init(&avg.tracer[k], samples - 1, JAM_BATCHES);
    if ((rc = open_stats_init(&avg.open, &run, samples, profile != NULL)) != CLI_OK ||
        (rc = cli_output_open(&out, run.output)) != CLI_OK)
        goto done;

    FILE *fp = out.fp;
    header(fp, json, &run, sim, tagged);
    struct jam_observables o;
    rc = records(fp, json, &run, sim, tagged, &avg, &o);
    if (json)
        fputs("\n  ],\n", fp);
    if (rc == CLI_OK)
        rc = summary_of(&run, &o, x0, limit, &sum);
    if (rc == CLI_OK)
        write_summary(fp, json, &sum, &avg, run.tracers);
    if (rc == CLI_OK && run.tracers)
        rc = tracer_summary(fp, json, run.tracers, x0 ? x0 : sim, sim, limit);
    if (json)
        fputs("\n}\n", fp);
    rc = cli_output_close(&out, rc == CLI_OK) == CLI_OK ? rc : CLI_FAILED;
    if (rc == CLI_OK && profile)
        rc = open_stats_profile(&avg.open, &run, profile);
done:
    open_stats_finish(&avg.open);
    jam_sim_destroy(x0);
    jam_sim_destroy(sim);
    cli_run_release(&run);
    return rc;
}
