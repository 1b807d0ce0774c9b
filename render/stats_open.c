/*
 * stats on the open road: per step the cars that enter and leave, and
 * past the warmup the current through the middle bond (sites N/2 - 1 to
 * N/2), the density of the middle half (sites N/4 .. 3N/4 - 1, away from
 * the boundary layers) and, when asked, the density of every site.
 */
#include <stdlib.h>

#include "error_internal.h"
#include "stats_internal.h"

enum jam_status jam_open_stats_init(struct open_stats *os, const struct stats_run *run,
                                    uint64_t samples, struct jam_error *err)
{
    *os = (struct open_stats){ .on = run->open, .samples = samples, .run = run };
    if (!os->on)
        return JAM_OK;
    jam_batches_init(&os->current, samples, JAM_BATCHES);
    jam_batches_init(&os->bulk, samples, JAM_BATCHES);
    if (run->o->profile && !(os->profile = calloc(run->sites ? run->sites : 1,
                                                  sizeof *os->profile)))
        return jam_error_set(err, JAM_ENOMEM, "stats", "out of memory for the profile");
    return JAM_OK;
}

void jam_open_stats_finish(struct open_stats *os)
{
    free(os->profile);
    os->profile = NULL;
}

void jam_open_stats_header(FILE *fp, const struct stats_run *run)
{
    if (run->json)
        fprintf(fp, "\"alpha\": %.12g, \"beta\": %.12g, ", run->cfg->alpha, run->cfg->beta);
    else
        fputs(",entered,left", fp);
}

void jam_open_stats_record(FILE *fp, bool json, jam_sim *sim)
{
    struct jam_open_flow f;
    if (jam_sim_open_flow(sim, &f) != JAM_OK)
        return;
    if (json)
        fprintf(fp, ", \"entered\": %llu, \"left\": %llu", (unsigned long long)f.entered,
                (unsigned long long)f.left);
    else
        fprintf(fp, ",%llu,%llu", (unsigned long long)f.entered, (unsigned long long)f.left);
}

void jam_open_stats_add(struct open_stats *os, jam_sim *sim)
{
    if (!os->on)
        return;
    struct jam_open_flow f;
    jam_sim_open_flow(sim, &f);
    jam_batches_add(&os->current, (double)f.middle);
    /* The road's rows, or the one ring: the middle half of each, and for
     * the profile each site's cars over the rows, averaged. */
    const jam_road *road = jam_sim_road(sim);
    size_t rows = road ? jam_road_rows(road) : 1;
    size_t n = jam_sim_sites(sim), a = n / 4, b = 3 * n / 4;
    uint64_t bulk = 0;
    for (size_t y = 0; y < rows; y++) {
        const jam_ring *ring = road ? jam_road_row(road, y) : jam_sim_ring(sim);
        bulk += b > a ? jam_ring_count_range(ring, a, b) : 0;
        if (!os->profile)
            continue;
        const uint64_t *w = jam_ring_words(ring);
        for (size_t i = 0; i < jam_ring_word_count(ring); i++)
            for (uint64_t bits = w[i]; bits; bits &= bits - 1)
                os->profile[i * 64 + (size_t)__builtin_ctzll(bits)] += 1.0 / (double)rows;
    }
    jam_batches_add(&os->bulk, b > a ? (double)bulk / (double)((b - a) * rows) : 0);
}

void jam_stats_pair(FILE *fp, bool json, const char *key, const struct jam_mean *m)
{
    char mean[40] = "", se[40] = "";
    if (m->batches)
        snprintf(mean, sizeof mean, "%.12g", m->mean);
    if (m->batches >= 2)
        snprintf(se, sizeof se, "%.12g", m->se);
    if (!json)
        fprintf(fp, "# %s=%s\n# %s_se=%s\n", key, mean, key, se);
    else
        fprintf(fp, ", \"%s\": %s, \"%s_se\": %s", key, mean[0] ? mean : "null", key,
                se[0] ? se : "null");
}

void jam_open_stats_summary(FILE *fp, bool json, const struct open_stats *os)
{
    if (!os->on)
        return;
    const struct stats_run *run = os->run;
    struct jam_mean c, b;
    jam_batches_result(&os->current, &c);
    jam_batches_result(&os->bulk, &b);
    jam_stats_pair(fp, json, "current", &c);
    jam_stats_pair(fp, json, "bulk_density", &b);
    struct jam_nasch_params model = run->cfg->nasch;
    if (!run->nasch)
        model = (struct jam_nasch_params){ .vmax = 1, .p = 0 };
    double j;
    /* The literature's current is a single lane's. */
    bool exact = !run->road &&
                 jam_open_predicted_current(&model, run->cfg->alpha, run->cfg->beta, &j);
    char v[40] = "";
    if (exact)
        snprintf(v, sizeof v, "%.12g", j);
    if (!json)
        fprintf(fp, "# predicted_current=%s\n", v);
    else
        fprintf(fp, ", \"predicted_current\": %s", exact ? v : "null");
}

void jam_open_stats_profile(const struct open_stats *os)
{
    if (!os->on || !os->profile || !os->run->o->profile)
        return;
    for (size_t x = 0; x < os->run->sites; x++)
        os->run->o->profile[x] = os->samples ? os->profile[x] / (double)os->samples : 0.0;
}

void jam_stats_json_string(FILE *fp, const char *s)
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
