/*
 * What a simulation is called: the model's label (in a PNG's metadata, an
 * animation's caption) and a figure's title, the same for every front end.
 * Names come from the model table; the numbers are the configuration's.
 */
#include <stdio.h>

#include "sim_internal.h"

/* Advances *at by what snprintf wrote, within len. */
static void add(size_t len, size_t *at, int n)
{
    if (n > 0 && (size_t)n < len - *at)
        *at += (size_t)n;
    else
        *at = len - 1;
}

void jam_sim_label(const struct jam_sim_config *cfg, bool brief, char *buf, size_t len)
{
    if (!len)
        return;
    enum jam_model_kind kind = JAM_MODEL_SLOW;
    jam_model_kind_from_name(cfg->model ? cfg->model : "", &kind);
    const struct jam_model_entry *e = jam_model_entry_of(kind);
    const struct jam_nasch_params *np = &cfg->nasch;
    size_t at = 0;
    buf[0] = '\0';
    if (e->random) {
        add(len, &at, snprintf(buf, len, "%s V=%u p=%g", jam_model_kind_name(kind),
                                    np->vmax, np->p));
        if (np->slow_to_start)
            add(len, &at, snprintf(buf + at, len - at, " p0=%g", np->p0));
        if (!brief)
            snprintf(buf + at, len - at, " seed=%llu", (unsigned long long)np->seed);
        return;
    }
    if (e->road && cfg->road_p > 0) {
        add(len, &at, snprintf(buf, len, "%s p=%g", jam_model_kind_name(kind),
                                    cfg->road_p));
        if (!brief)
            snprintf(buf + at, len - at, " seed=%llu", (unsigned long long)np->seed);
        return;
    }
    snprintf(buf, len, "%s%s", e->road ? jam_model_kind_name(kind) : jam_rule_name(e->rule),
             cfg->dual ? " (dual)" : "");
}

/* The open road's: its sites, rates, zones and ramps. */
static void open_title(const struct jam_sim_config *cfg, const char *label, size_t sites,
                       char *buf, size_t len)
{
    size_t at = 0;
    add(len, &at, snprintf(buf, len, "%s, open road of %zu sites, \xce\xb1 = %g, "
                                "\xce\xb2 = %g", label, sites, cfg->alpha, cfg->beta));
    for (size_t i = 0; i < cfg->zone_count; i++) {
        const struct jam_open_zone *z = &cfg->zones[i];
        add(len, &at, snprintf(buf + at, len - at, "; sites %llu-%llu",
                                    (unsigned long long)z->first, (unsigned long long)z->last));
        if (z->vmax)
            add(len, &at, snprintf(buf + at, len - at, " V = %u", z->vmax));
        if (z->has_p)
            add(len, &at, snprintf(buf + at, len - at, " p = %g", z->p));
    }
    for (size_t i = 0; i < cfg->ramp_count; i++)
        add(len, &at, snprintf(buf + at, len - at, "; ramp at %llu: %g",
                                    (unsigned long long)cfg->ramps[i].site,
                                    cfg->ramps[i].rate));
}

void jam_sim_title(const struct jam_sim_config *cfg, const jam_sim *sim, char *buf, size_t len)
{
    if (!len)
        return;
    char label[96];
    jam_sim_label(cfg, true, label, sizeof label);
    size_t m = jam_sim_particles(sim), n = jam_sim_sites(sim), k = jam_sim_rows(sim);
    const struct sim_lattice *l = sim->lattice;
    if (l == &jam_sim_road_lattice)
        snprintf(buf, len, "%s%s, N = %zu, K = %zu, m = %zu, \xcf\x81 = %.3g",
                 jam_model_kind_name(JAM_MODEL_ROAD2D), cfg->dual ? " (dual)" : "", n, k, m,
                 (double)m / ((double)n * (double)k));
    else if (l == &jam_sim_line_lattice)
        snprintf(buf, len, "%s, sites %lld..%lld of the line", label,
                 (long long)cfg->window_first, (long long)cfg->window_last);
    else if (l == &jam_sim_open_lattice || l == &jam_sim_open_road_lattice)
        open_title(cfg, label, n, buf, len);
    else
        snprintf(buf, len, "%s, N = %zu, m = %zu, \xcf\x81 = %.3g", label, n, m,
                 (double)m / (double)n);
}
