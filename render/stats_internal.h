/*
 * The stats table inside (stats_table.c the records and the summary of the
 * 1D lattices, stats_road.c the road's, stats_open.c the open road's
 * columns, averages and profile).
 */
#ifndef JAMSCOPE_STATS_INTERNAL_H
#define JAMSCOPE_STATS_INTERNAL_H

#include <stdio.h>

#include "jamscope.h"
#include "jamscope_render.h"

/* What the writer knows of the run: its configuration and options, and
 * what kind of lattice and model they make. */
struct stats_run {
    const struct jam_sim_config *cfg;
    const struct jam_stats_options *o;
    size_t sites;         /* N (the window's width on the line) */
    bool json, line, open, road, nasch;
    bool random;          /* no exact orbit: nasch (not rule 184), a braking road, open */
};

/* The open road's columns, averages and profile (the others: off). */
struct open_stats {
    bool on;
    struct jam_batches current, bulk;
    double *profile;          /* cars a site, summed over the steps */
    uint64_t samples;
    const struct stats_run *run;
};

/* For `samples` steps past the warmup, with a profile when asked. */
enum jam_status jam_open_stats_init(struct open_stats *os, const struct stats_run *run,
                                    uint64_t samples, struct jam_error *err);
void jam_open_stats_finish(struct open_stats *os);
/* ",entered,left" of the CSV's header, or the JSON's alpha and beta. */
void jam_open_stats_header(FILE *fp, const struct stats_run *run);
/* The record's entered and left (the next step's, as moves is). */
void jam_open_stats_record(FILE *fp, bool json, jam_sim *sim);
/* One step past the warmup into the averages. */
void jam_open_stats_add(struct open_stats *os, jam_sim *sim);
/* current, bulk_density (with standard errors) and predicted_current. */
void jam_open_stats_summary(FILE *fp, bool json, const struct open_stats *os);
/* The profile's densities into o->profile. */
void jam_open_stats_profile(const struct open_stats *os);
/* A time average and its standard error, "# KEY=mean" and "# KEY_se=se"
 * (empty when there are too few batches), or their JSON pairs. */
void jam_stats_pair(FILE *fp, bool json, const char *key, const struct jam_mean *m);
/* Writes a JSON string literal. */
void jam_stats_json_string(FILE *fp, const char *s);

/* The summary of the orbit or of the run's end, and its writer. */
struct stats_summary {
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
void jam_stats_summary_body(FILE *fp, bool json, const struct stats_summary *s);
/* The orbit's transient and period from `x0` (not stepped) and the
 * velocity of its periodic regime: JAM_OK (a search that gave up is not
 * a failure: s->status says), or JAM_ENOMEM. */
enum jam_status jam_stats_summarise(const struct stats_run *run, jam_sim *x0, uint64_t limit,
                                    struct stats_summary *s, struct jam_error *err);
/* The road's table (stats_road.c). */
enum jam_status jam_stats_road(const struct stats_run *run, jam_sim *sim, jam_sim *x0,
                               FILE *fp, struct jam_error *err);

#endif
