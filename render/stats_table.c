/*
 * `jamscope stats` as a library call: the observables of every step
 * t = 0..T as CSV or JSON, then the run's summary: transient, period,
 * final and predicted velocity, the time averages and the tracers'
 * speeds.  The road's records are stats_road.c's.
 */
#include <stdlib.h>
#include <string.h>

#include "error_internal.h"
#include "stats_internal.h"

/* --warmup's time averages: velocity, flow, each tracer's jumps. */
struct averages {
    bool on;
    uint64_t warmup;
    struct jam_batches velocity, flow, tracer[JAM_SIM_TRACERS];
    struct open_stats open;
};

void jam_stats_options_defaults(struct jam_stats_options *o)
{
    *o = (struct jam_stats_options){ .search = true };
}

static double ratio(uint64_t num, uint64_t den)
{
    return den ? (double)num / (double)den : 0.0;
}

/* The tagged particles' columns, if any. */
struct tags {
    bool on;
    int64_t left, right;
    double velocity;
};

void jam_stats_tracer_key(char *buf, size_t len, size_t k, const char *what)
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
        jam_stats_tracer_key(kx, sizeof kx, k, "x");
        jam_stats_tracer_key(ks, sizeof ks, k, "s");
        jam_stats_tracer_key(kv, sizeof kv, k, "v");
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
        jam_open_stats_record(fp, json, sim);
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
    jam_open_stats_record(fp, json, sim);
    fputc('}', fp);
}

void jam_stats_summary_body(FILE *fp, bool json, const struct stats_summary *s)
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
    jam_stats_pair(fp, json, "mean_velocity", &v);
    jam_stats_pair(fp, json, "mean_flow", &f);
    for (size_t k = 0; k < tracers; k++) {
        char key[48];
        struct jam_mean m;
        if (k)
            snprintf(key, sizeof key, "tracer%zu_mean_speed", k + 1);
        else
            snprintf(key, sizeof key, "tracer_mean_speed");
        jam_batches_result(&a->tracer[k], &m);
        jam_stats_pair(fp, json, key, &m);
    }
    jam_open_stats_summary(fp, json, &a->open);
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
static enum jam_status tracer_summary(FILE *fp, bool json, size_t tracers, jam_sim *x0,
                                      jam_sim *sim, uint64_t limit, struct jam_error *err)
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
            return jam_error_set(err, st, "stats", "%s", jam_strerror(st));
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
    return JAM_OK;
}

enum jam_status jam_stats_summarise(const struct stats_run *run, jam_sim *x0, uint64_t limit,
                                    struct stats_summary *s, struct jam_error *err)
{
    s->final_num = 0;
    s->final_den = 1;
    if (!s->searched)
        return JAM_OK;
    struct jam_sim_summary sum;
    if (run->o->searching)
        run->o->searching(run->o->ctx, true);
    s->status = jam_sim_summary(x0, limit, &sum);
    if (run->o->searching)
        run->o->searching(run->o->ctx, false);
    if (s->status == JAM_ENOMEM)
        return jam_error_set(err, JAM_ENOMEM, "stats", "out of memory in the period search");
    if (s->status != JAM_OK)
        return JAM_OK;
    s->transient = sum.transient;
    s->period = sum.period;
    s->final_num = sum.velocity_num;
    s->final_den = sum.velocity_den;
    return JAM_OK;
}

/* The CSV's header, or the JSON's opening up to its records. */
static void header(FILE *fp, const struct stats_run *run, jam_sim *sim)
{
    const struct jam_sim_config *cfg = run->cfg;
    if (run->json) {
        fprintf(fp, "{\n  \"model\": \"%s\", \"dual\": %s, \"lattice\": \"%s\", ",
                jam_sim_model_name(sim), cfg->dual ? "true" : "false",
                cfg->lattice ? cfg->lattice : "ring");
        if (run->open)
            jam_open_stats_header(fp, run);
        if (run->nasch) {
            const struct jam_nasch_params *np = &cfg->nasch;
            fprintf(fp, "\"vmax\": %u, \"p\": %.12g, \"p0\": ", np->vmax, np->p);
            if (np->slow_to_start)
                fprintf(fp, "%.12g", np->p0);
            else
                fputs("null", fp);
            fprintf(fp, ", \"seed\": %llu, ", (unsigned long long)np->seed);
        }
        fputs("\"init\": ", fp);
        jam_stats_json_string(fp, cfg->init ? cfg->init : "");
        if (run->line)
            fprintf(fp, ", \"window\": [%lld, %lld]", (long long)cfg->window_first,
                    (long long)cfg->window_last);
        fprintf(fp, ", \"N\": %llu, \"m\": %llu, \"steps\": %llu,\n  \"records\": [\n",
                (unsigned long long)run->sites, (unsigned long long)jam_sim_particles(sim),
                (unsigned long long)run->o->steps);
        return;
    }
    fputs("t,density,velocity,free,clusters,hole_clusters,m,moves,"
          "longest_cluster,longest_hole_cluster", fp);
    if (cfg->tagged)
        fputs(",tag_left,tag_right,tag_velocity", fp);
    for (size_t k = 0; k < jam_sim_tracer_count(sim); k++) {
        char kx[40], ks[40], kv[40];
        jam_stats_tracer_key(kx, sizeof kx, k, "x");
        jam_stats_tracer_key(ks, sizeof ks, k, "s");
        jam_stats_tracer_key(kv, sizeof kv, k, "v");
        fprintf(fp, ",%s,%s,%s", kx, ks, kv);
    }
    if (run->open)
        jam_open_stats_header(fp, run);
    fputc('\n', fp);
}

/* A record a step, t = 0..T, with the time averages past the warmup;
 * *o is the last step's observables. */
static enum jam_status records(FILE *fp, const struct stats_run *run, jam_sim *sim,
                               struct averages *avg, struct jam_observables *o)
{
    int64_t tracer_s0[JAM_SIM_TRACERS] = { 0 };
    const size_t tracers = jam_sim_tracer_count(sim);
    const bool tagged = run->cfg->tagged;
    enum jam_status st;
    for (uint64_t t = 0;; t++) {
        struct tags tg = { .on = tagged };
        if ((st = jam_sim_observe(sim, o)) != JAM_OK)
            return st;
        if (tagged) {
            struct jam_observables between;
            int64_t at[2];
            if ((st = jam_sim_tags(sim, at, &between)) != JAM_OK)
                return st;
            tg.left = at[0];
            tg.right = at[1];
            tg.velocity = jam_observables_velocity(&between);
        }
        record(fp, run->json, t == 0, t, o, &tg, sim);
        if (avg->on && t >= avg->warmup) {
            jam_batches_add(&avg->velocity, jam_observables_velocity(o));
            jam_batches_add(&avg->flow, (double)o->moves / (double)o->sites);
            jam_open_stats_add(&avg->open, sim);
        }
        if (t == run->o->steps || ferror(fp))
            return JAM_OK;
        if (avg->on && t >= avg->warmup)
            for (size_t k = 0; k < tracers; k++)
                tracer_s0[k] = jam_sim_tracer(sim, k)->s;
        if ((st = jam_sim_step(sim, 1)) != JAM_OK)
            return st;
        if (avg->on && t >= avg->warmup)
            for (size_t k = 0; k < tracers; k++)
                jam_batches_add(&avg->tracer[k],
                                (double)(jam_sim_tracer(sim, k)->s - tracer_s0[k]));
    }
}

/* The summary: the random model's v(T), the line's, or the ring's orbit
 * from t = 0 (x0). */
static enum jam_status summary_of(const struct stats_run *run, const struct jam_observables *o,
                                  jam_sim *sim, jam_sim *x0, uint64_t limit, struct stats_summary *sum,
                                  struct jam_error *err)
{
    const struct jam_sim_config *cfg = run->cfg;
    if (run->open) {
        /* The open road: v(T); its current is in the averages. */
        sum->random = sum->open = true;
        sum->line_prediction = -1;
        jam_observables_velocity_exact(o, &sum->final_num, &sum->final_den);
        return JAM_OK;
    }
    /* The line's density is its init spec's. */
    struct jam_init_spec spec;
    char why[200];
    double rho = -1;
    bool line_rho = false;
    if (run->line && cfg->init && jam_init_parse(cfg->init, &spec, why, sizeof why) == JAM_OK) {
        line_rho = jam_init_line_density(&spec, &rho);
        jam_init_finish(&spec);
    }
    if (run->random) {
        /* The random model: v(T), and the literature's value at rho. */
        double v;
        if (!run->line)
            rho = (double)o->particles / (double)o->sites;
        else if (!line_rho)
            rho = -1;
        sum->random = true;
        sum->line_prediction = -1;
        if (jam_nasch_predicted_velocity(&cfg->nasch, rho, &v))
            sum->line_prediction = v;
        jam_observables_velocity_exact(o, &sum->final_num, &sum->final_den);
        return JAM_OK;
    }
    if (run->line) {
        sum->line = true;
        sum->line_prediction = -1;
        if (line_rho && rho > 0)
            sum->line_prediction = jam_model_predicted_velocity_at(jam_sim_model(sim), rho);
        jam_observables_velocity_exact(o, &sum->final_num, &sum->final_den);
        return JAM_OK;
    }
    jam_model_predicted_velocity(jam_sim_model(x0), run->sites, jam_sim_particles(x0),
                                 &sum->pred_num, &sum->pred_den);
    return jam_stats_summarise(run, x0, limit, sum, err);
}

/* The 1D lattices' table: records, summary, averages, tracers. */
static enum jam_status table(const struct stats_run *run, jam_sim *sim, jam_sim *x0, FILE *fp,
                             struct jam_error *err)
{
    const struct jam_stats_options *o = run->o;
    const size_t tracers = jam_sim_tracer_count(sim);
    uint64_t limit = o->cycle_limit ? o->cycle_limit : run->sites * 16 + 1024;
    struct averages avg = { .on = o->averages || run->random, .warmup = o->warmup };
    uint64_t samples = o->steps - avg.warmup + 1;
    jam_batches_init(&avg.velocity, samples, JAM_BATCHES);
    jam_batches_init(&avg.flow, samples, JAM_BATCHES);
    /* A tracer's jumps are made between records: T - T0 of them. */
    for (size_t k = 0; k < tracers; k++)
        jam_batches_init(&avg.tracer[k], samples - 1, JAM_BATCHES);
    enum jam_status st = jam_open_stats_init(&avg.open, run, samples, err);
    if (st != JAM_OK)
        return st;
    header(fp, run, sim);
    struct jam_observables obs;
    st = records(fp, run, sim, &avg, &obs);
    if (st != JAM_OK && err)
        err->what[0] = '\0'; /* the simulation's: jam_sim_error says */
    if (run->json)
        fputs("\n  ],\n", fp);
    struct stats_summary sum = { .searched = o->search };
    if (st == JAM_OK)
        st = summary_of(run, &obs, sim, x0, limit, &sum, err);
    if (st == JAM_OK) {
        jam_stats_summary_body(fp, run->json, &sum);
        if (avg.on)
            write_averages(fp, run->json, &avg, tracers);
        if (run->json)
            fputc('}', fp);
    }
    if (st == JAM_OK && tracers)
        st = tracer_summary(fp, run->json, tracers, x0 ? x0 : sim, sim, limit, err);
    if (run->json)
        fputs("\n}\n", fp);
    if (st == JAM_OK)
        jam_open_stats_profile(&avg.open);
    jam_open_stats_finish(&avg.open);
    return st;
}

enum jam_status jam_stats_write(const struct jam_sim_config *cfg, jam_sim *sim, jam_sim *x0,
                                const struct jam_stats_options *o, FILE *fp,
                                struct jam_error *err)
{
    if (err)
        err->what[0] = err->why[0] = '\0';
    enum jam_model_kind kind;
    if (jam_model_kind_from_name(cfg->model ? cfg->model : jam_sim_model_name(sim), &kind) !=
        JAM_OK)
        return jam_error_set(err, JAM_EINVAL, "--model", "unknown model");
    const struct jam_model_entry *entry = jam_model_entry_of(kind);
    struct jam_open_flow flow;
    struct stats_run run = { .cfg = cfg, .o = o, .sites = jam_sim_sites(sim), .json = o->json,
                             .line = jam_sim_is_line(sim), .road = jam_sim_is_road(sim),
                             .nasch = entry->random,
                             .open = jam_sim_open_flow(sim, &flow) == JAM_OK };
    run.random = (run.nasch && !jam_nasch_is_rule184(&cfg->nasch)) ||
                 (run.road && cfg->road_p > 0) || run.open;
    if (o->warmup > o->steps)
        return jam_error_set(err, JAM_EINVAL, "--warmup", "T0=%llu is past the last step T=%llu",
                             (unsigned long long)o->warmup, (unsigned long long)o->steps);
    enum jam_status st = run.road ? jam_stats_road(&run, sim, x0, fp, err)
                                  : table(&run, sim, x0, fp, err);
    if (st == JAM_OK && ferror(fp))
        st = JAM_EIO;
    return st;
}
