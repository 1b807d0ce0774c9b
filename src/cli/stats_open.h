/* stats on the open road (stats_open.c): the entered and left columns,
 * the current through the middle bond, the bulk density and the profile. */
#ifndef JAMSCOPE_CLI_STATS_OPEN_H
#define JAMSCOPE_CLI_STATS_OPEN_H

#include "cli.h"

struct open_stats {
    bool on;
    struct jam_batches current, bulk;
    double *profile;          /* --profile: cars a site, summed over the steps */
    uint64_t samples;
    const struct cli_run *run;
};

/* For `samples` steps past the warmup, with a profile when asked. */
int open_stats_init(struct open_stats *os, const struct cli_run *run, uint64_t samples,
                    bool profile);
void open_stats_finish(struct open_stats *os);
/* ",entered,left" of the CSV's header. */
void open_stats_header(FILE *fp, bool json, const struct cli_run *run);
/* The record's entered and left (the next step's, as moves is). */
void open_stats_record(FILE *fp, bool json, jam_sim *sim);
/* One step past the warmup into the averages. */
void open_stats_add(struct open_stats *os, jam_sim *sim);
/* current, bulk_density (with standard errors) and predicted_current. */
void open_stats_summary(FILE *fp, bool json, const struct open_stats *os);
/* A time average and its standard error, "# KEY=mean" and "# KEY_se=se"
 * (empty when there are too few batches), or their JSON pairs. */
void stats_pair(FILE *fp, bool json, const char *key, const struct jam_mean *m);
/* --profile FILE: x,density, one row a site. */
int open_stats_profile(const struct open_stats *os, const struct cli_run *run,
                       const char *path);

#endif
