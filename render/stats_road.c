/*
 * stats for the road: the 1D columns (along x, runs along each row), then
 * lane_left,lane_right and row<y>_density,row<y>_velocity; the summary's
 * prediction is Theorem 2D-th's upper bound min(1, 1/rho - 1).
 */
#include <stdlib.h>

#include "error_internal.h"
#include "stats_internal.h"

static void header(FILE *fp, const struct stats_run *run, jam_sim *sim)
{
    const struct jam_sim_config *cfg = run->cfg;
    const size_t k = jam_sim_rows(sim);
    if (run->json) {
        fprintf(fp, "{\n  \"model\": \"road2d\", \"dual\": %s, \"rows\": \"%s\", "
                    "\"lane_change\": \"%s\", \"compete\": \"%s\", \"init\": ",
                cfg->dual ? "true" : "false", jam_rows_name(cfg->rows),
                jam_lane_change_name(cfg->lane_change), jam_compete_name(cfg->compete));
        jam_stats_json_string(fp, cfg->init ? cfg->init : "");
        if (run->open) {
            fputs(", ", fp);
            jam_open_stats_header(fp, run);
            fprintf(fp, "\"lattice\": \"open\"");
        }
        fprintf(fp, ", \"N\": %llu, \"K\": %zu, \"m\": %zu, \"steps\": %llu,\n  \"records\": [\n",
                (unsigned long long)run->sites, k, jam_sim_particles(sim),
                (unsigned long long)run->o->steps);
        return;
    }
    fputs("t,density,velocity,free,clusters,hole_clusters,m,moves,longest_cluster,"
          "longest_hole_cluster,lane_left,lane_right", fp);
    for (size_t y = 0; y < k; y++)
        fprintf(fp, ",row%zu_density,row%zu_velocity", y, y);
    if (run->open)
        jam_open_stats_header(fp, run);
    fputc('\n', fp);
}

static void record(FILE *fp, const struct stats_run *run, jam_sim *sim, uint64_t t,
                   const struct jam_road_observables *o, const uint64_t *rp, const uint64_t *rf)
{
    const size_t k = jam_sim_rows(sim);
    const uint64_t n = run->sites;
    double density = (double)o->particles / (double)o->sites;
    double v = o->particles ? (double)o->forward / (double)o->particles : 0;
    if (!run->json) {
        fprintf(fp, "%llu,%.12g,%.12g,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu",
                (unsigned long long)t, density, v, (unsigned long long)o->forward,
                (unsigned long long)o->clusters, (unsigned long long)o->hole_clusters,
                (unsigned long long)o->particles, (unsigned long long)o->forward,
                (unsigned long long)o->longest_cluster,
                (unsigned long long)o->longest_hole_cluster,
                (unsigned long long)o->left, (unsigned long long)o->right);
        for (size_t y = 0; y < k; y++)
            fprintf(fp, ",%.12g,%.12g", (double)rp[y] / (double)n,
                    rp[y] ? (double)rf[y] / (double)rp[y] : 0.0);
        if (run->open)
            jam_open_stats_record(fp, false, sim);
        fputc('\n', fp);
        return;
    }
    fprintf(fp, "%s    {\"t\": %llu, \"density\": %.12g, \"velocity\": %.12g, "
                "\"free\": %llu, \"clusters\": %llu, \"hole_clusters\": %llu, "
                "\"m\": %llu, \"moves\": %llu, \"longest_cluster\": %llu, "
                "\"longest_hole_cluster\": %llu, \"lane_left\": %llu, "
                "\"lane_right\": %llu, \"row_density\": [",
            t ? ",\n" : "", (unsigned long long)t, density, v,
            (unsigned long long)o->forward, (unsigned long long)o->clusters,
            (unsigned long long)o->hole_clusters, (unsigned long long)o->particles,
            (unsigned long long)o->forward, (unsigned long long)o->longest_cluster,
            (unsigned long long)o->longest_hole_cluster, (unsigned long long)o->left,
            (unsigned long long)o->right);
    for (size_t y = 0; y < k; y++)
        fprintf(fp, "%s%.12g", y ? ", " : "", (double)rp[y] / (double)n);
    fputs("], \"row_velocity\": [", fp);
    for (size_t y = 0; y < k; y++)
        fprintf(fp, "%s%.12g", y ? ", " : "", rp[y] ? (double)rf[y] / (double)rp[y] : 0.0);
    fputc(']', fp);
    if (run->open)
        jam_open_stats_record(fp, true, sim);
    fputc('}', fp);
}

/* The summary: period and transient; the velocity at the start of the
 * periodic regime; Theorem 2D-th's upper bound min(1, 1/rho - 1). */
static enum jam_status summary(const struct stats_run *run, jam_sim *sim, jam_sim *x0,
                               const struct jam_road_observables *o,
                               const struct open_stats *os, FILE *fp, struct jam_error *err)
{
    const struct jam_stats_options *opt = run->o;
    struct stats_summary sum = { .searched = opt->search };
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    size_t cells = run->sites * jam_sim_rows(sim);
    jam_model_predicted_velocity(&slow, cells, jam_sim_particles(x0), &sum.pred_num,
                                 &sum.pred_den);
    enum jam_status st = JAM_OK;
    if (run->random) {
        /* A braking road has no period: its velocity at t = T. */
        sum.random = true;
        sum.line_prediction = -1;
        jam_observables_velocity_exact(&(struct jam_observables){ .particles = o->particles,
                                                                   .moves = o->forward },
                                       &sum.final_num, &sum.final_den);
    } else {
        st = jam_stats_summarise(run, x0, opt->cycle_limit ? opt->cycle_limit
                                                           : 64 * cells + 4096, &sum, err);
    }
    if (st != JAM_OK)
        return st;
    jam_stats_summary_body(fp, run->json, &sum);
    if (run->json)
        fputc('}', fp);
    if (run->open && !run->json)
        fprintf(fp, "# warmup=%llu\n", (unsigned long long)opt->warmup);
    else if (run->open)
        fprintf(fp, ", \"warmup\": %llu", (unsigned long long)opt->warmup);
    jam_open_stats_summary(fp, run->json, os);
    if (run->random && run->json)
        fputs("\n}\n", fp);
    else if (run->json)
        fputs(",\n  \"prediction\": \"upper bound (Theorem 2D-th)\"\n}\n", fp);
    else if (!run->random)
        fputs("# prediction=upper bound (Theorem 2D-th)\n", fp);
    return JAM_OK;
}

enum jam_status jam_stats_road(const struct stats_run *run, jam_sim *sim, jam_sim *x0,
                               FILE *fp, struct jam_error *err)
{
    const struct jam_stats_options *opt = run->o;
    const uint64_t warmup = opt->warmup;
    /* An open road's flow through its ends and middle, past the warmup. */
    struct open_stats os;
    enum jam_status st = jam_open_stats_init(&os, run, opt->steps - warmup + 1, err);
    const size_t k = jam_sim_rows(sim);
    uint64_t *rp = calloc(k, sizeof *rp), *rf = calloc(k, sizeof *rf);
    if (st == JAM_OK && (!rp || !rf))
        st = jam_error_set(err, JAM_ENOMEM, "stats", "out of memory");
    if (st == JAM_OK)
        header(fp, run, sim);
    struct jam_road_observables o;
    for (uint64_t t = 0; st == JAM_OK; t++) {
        jam_sim_observe_road(sim, &o, rp, rf);
        record(fp, run, sim, t, &o, rp, rf);
        if (t >= warmup)
            jam_open_stats_add(&os, sim);
        if (t == opt->steps || ferror(fp))
            break;
        jam_sim_step(sim, 1);
    }
    if (st == JAM_OK && run->json)
        fputs("\n  ],\n", fp);
    if (st == JAM_OK)
        st = summary(run, sim, x0, &o, &os, fp, err);
    if (st == JAM_OK)
        jam_open_stats_profile(&os);
    jam_open_stats_finish(&os);
    free(rp);
    free(rf);
    return st;
}
