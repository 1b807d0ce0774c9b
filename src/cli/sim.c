/*
 * The commands' simulation: a jam_sim made from the parsed options, with
 * the core's complaints turned into `jamscope: --option: why` lines.
 */
#include <string.h>
#include <unistd.h>

#include "cli.h"

/* The option a config field comes from. */
static const char *option_of(const char *field, const jam_sim *sim)
{
    static const struct {
        const char *field, *option;
    } names[] = {
        { "init", "--init" },       { "n", "-N" },          { "k", "-K" },
        { "window", "--window" },   { "tracers", "--tracer" }, { "tags", "--tag" },
        { "start", "--start" },     { "lattice", "--lattice" }, { "horizon", "--steps" },
        { "nasch", "--model" },     { "dual", "--dual" },         { "road_p", "--p" },
        { "alpha", "--alpha" },     { "beta", "--beta" },       { "zones", "--zone" },
        { "ramps", "--ramp" },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(field, names[i].field) == 0)
            return names[i].option;
    if (strcmp(field, "model") == 0)
        return sim ? jam_sim_model_name(sim) : "--model";
    return "simulation";
}

void cli_model_label(const struct cli_run *run, bool brief, char *buf, size_t len)
{
    struct jam_sim_config cfg;
    cli_run_config(run, &cfg);
    jam_sim_label(&cfg, brief, buf, len);
}

void cli_run_config(const struct cli_run *run, struct jam_sim_config *cfg_out)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = cli_model_name(run->road, run->nasch, run->model.rule);
    cfg.nasch = run->nasch_params;
    cfg.road_p = run->road ? run->road_p : 0;
    cfg.lattice = run->lattice;
    cfg.alpha = run->alpha;
    cfg.beta = run->beta;
    cfg.row_alpha = run->row_alpha_count ? run->row_alpha : NULL;
    cfg.row_alpha_count = run->row_alpha_count;
    cfg.row_beta = run->row_beta_count ? run->row_beta : NULL;
    cfg.row_beta_count = run->row_beta_count;
    memcpy(cfg.zones, run->zones, sizeof cfg.zones);
    cfg.zone_count = run->zone_count;
    memcpy(cfg.ramps, run->ramps, sizeof cfg.ramps);
    cfg.ramp_count = run->ramp_count;
    cfg.n = run->line ? 0 : run->sites;
    cfg.k = run->road ? run->rows : 1;
    cfg.init = run->init_text;
    cfg.dual = run->model.dual;
    cfg.window_first = run->first;
    cfg.window_last = run->last;
    cfg.horizon = run->steps;
    cfg.start = run->start;
    cfg.rows = run->road_rules.rows;
    cfg.lane_change = run->road_rules.lanes;
    cfg.compete = run->road_rules.compete;
    cfg.tracers = run->tracers;
    memcpy(cfg.tracer_dir, run->tracer_dir, sizeof cfg.tracer_dir);
    memcpy(cfg.tracer_start, run->tracer_start, sizeof cfg.tracer_start);
    cfg.tagged = run->tagged;
    cfg.tags[0] = run->tags[0];
    cfg.tags[1] = run->tags[1];
    cfg.threads = 1; /* cli_sim_share_steps decides */
    *cfg_out = cfg;
}

int cli_sim_open(const struct cli_run *run, jam_sim **out)
{
    struct jam_sim_config cfg;
    cli_run_config(run, &cfg);
    struct jam_sim_error err;
    enum jam_status st = jam_sim_create_why(&cfg, out, &err);
    if (st == JAM_OK)
        return CLI_OK;
    return cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, option_of(err.field, NULL), "%s",
                    err.why);
}

int cli_sim_failed(const jam_sim *sim)
{
    const struct jam_sim_error *err = jam_sim_error(sim);
    return cli_fail(CLI_FAILED, option_of(err->field, sim), "%s", err->why);
}

void cli_sim_share_steps(jam_sim *sim, const struct cli_run *run)
{
    if (run->threads != 1 && sysconf(_SC_NPROCESSORS_ONLN) >= 2)
        jam_sim_set_threads(sim, 2);
}
