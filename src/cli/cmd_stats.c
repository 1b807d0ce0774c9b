/* jamscope stats: the observables of every step t = 0..T as CSV or JSON,
 * then the run's summary: transient, period, final and predicted
 * velocity.  The table is the library's (jam_stats_write); this file
 * holds the options, the simulations and the files. */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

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

/* The terminal's ticker while the exact search runs. */
static void searching(void *ctx, bool started)
{
    struct cli_ticker **ticker = ctx;
    if (started)
        *ticker = cli_ticker_start("stats", "the exact transient and period");
    else
        cli_ticker_stop(*ticker);
}

/* --profile FILE: x,density, one row a site. */
static int write_profile(const char *path, const double *profile, size_t sites)
{
    struct cli_output out;
    int rc = cli_output_open(&out, path);
    if (rc != CLI_OK)
        return rc;
    fputs("x,density\n", out.fp);
    for (size_t x = 0; x < sites; x++)
        fprintf(out.fp, "%zu,%.12g\n", x, profile[x]);
    return cli_output_close(&out, true);
}

/* The table of `run` into its output (and --profile's file). */
static int stats(const struct cli_run *run, struct jam_stats_options *o, const char *profile)
{
    struct jam_sim_config cfg;
    cli_run_config(run, &cfg);
    jam_sim *sim = NULL, *x0 = NULL;
    struct cli_ticker *ticker = NULL;
    struct cli_output out = { 0 };
    double *densities = NULL;
    int rc = cli_sim_open(run, &sim);
    if (rc != CLI_OK)
        return rc;
    cli_sim_share_steps(sim, run);
    /* The summary is the orbit's from t = 0: a second simulation that
     * stays there (a ring, a road; the line has no orbit). */
    if ((run->road || (!run->line && !run->random)) && (rc = cli_sim_open(run, &x0)) != CLI_OK)
        goto done;
    if (profile && !(densities = calloc(run->sites ? run->sites : 1, sizeof *densities))) {
        rc = cli_fail(CLI_FAILED, "stats", "out of memory for the profile");
        goto done;
    }
    o->profile = densities;
    o->searching = searching;
    o->ctx = &ticker;
    if ((rc = cli_output_open(&out, run->output)) != CLI_OK)
        goto done;
    struct jam_error err;
    enum jam_status st = jam_stats_write(&cfg, sim, x0, o, out.fp, &err);
    /* A stream that failed is said by the output's close, with its reason. */
    if (st != JAM_OK && st != JAM_EIO)
        rc = err.what[0] ? cli_fail(st == JAM_EINVAL ? CLI_USAGE : CLI_FAILED, err.what, "%s",
                                    err.why)
                         : cli_sim_failed(sim);
    rc = cli_output_close(&out, rc == CLI_OK) == CLI_OK ? rc : CLI_FAILED;
    if (rc == CLI_OK && profile)
        rc = write_profile(profile, densities, run->sites);
done:
    free(densities);
    jam_sim_destroy(x0);
    jam_sim_destroy(sim);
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
    struct jam_stats_options o;
    jam_stats_options_defaults(&o);
    int64_t tags[2];
    bool tagged = false;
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
            if ((rc = cli_parse_u64("--cycle-limit", optarg, UINT64_MAX, &o.cycle_limit)))
                return rc;
            break;
        case OPT_NO_CYCLE:
            o.search = false;
            break;
        case OPT_PROFILE:
            profile = optarg;
            break;
        case OPT_WARMUP:
            if ((rc = cli_parse_u64("--warmup", optarg, UINT64_MAX, &o.warmup)))
                return rc;
            o.averages = true;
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
    o.json = format == JAM_FORMAT_JSON;
    if (run.start)
        return cli_fail(CLI_USAGE, "--start", "stats runs from t = 0 (its summary is the "
                        "orbit's); --start is for print, diagram and animate");
    if (o.averages && o.warmup > run.steps)
        return cli_fail(CLI_USAGE, "--warmup", "T0=%llu is past the last step T=%llu",
                        (unsigned long long)o.warmup, (unsigned long long)run.steps);
    if (run.road) {
        if (o.averages && !run.open)
            return cli_fail(CLI_USAGE, "--warmup", "time averages are for the 1D models and "
                            "the open road");
        if (tagged)
            return cli_fail(CLI_USAGE, "--tag", "tagged particles follow the 1D models");
        if (profile && (rc = check_profile(profile, &run)) != CLI_OK)
            return rc;
        if ((rc = cli_run_finish(&run, 9)) != CLI_OK)
            return rc;
        o.steps = run.steps;
        return stats(&run, &o, profile);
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
    if ((rc = cli_run_finish(&run, 10)) == CLI_OK) {
        o.steps = run.steps;
        rc = stats(&run, &o, profile);
    }
    cli_run_release(&run);
    return rc;
}
