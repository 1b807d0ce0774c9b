/* jamscope sweep: the asymptotic velocity (and tracer speeds) over a grid
 * of densities and seeds, as CSV or as a plot with the theory curve and a
 * residual panel. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sweep_open.h"
#include "jam_config.h"
#include "jamscope_render.h"
#include "figure_args.h"
#include "figures.h"
#include "sweep.h"
#include "sweep_mpi.h"
#include "sweep_parts.h"

static const char help[] =
    "usage: jamscope sweep --densities A:B:STEP -N N --seeds S [OPTIONS] -o FILE\n\n"
    "For every density rho in A, A+STEP, ..., B and seed 1..S: a ring of N\n"
    "sites with exactly round(rho N) particles (random:m=M,seed=S), run to\n"
    "its periodic regime (or --steps T steps); its velocity and flow there.\n"
    "FILE.csv gets the columns rho,seed,velocity,flow,transient,period (with\n"
    "--tracer also tracer_forward,tracer_backward), then m,velocity_exact;\n"
    "FILE.png|.pdf|.svg gets the plot: mean velocity with its min-max band\n"
    "against density, the paper's curve, and the residual (measured minus\n"
    "theory).  Points run on all cores; the output does not depend on it.\n"
    "Finished rows go to FILE.partial as they come: run the same command\n"
    "again after an interruption and it resumes from them.\n\n"
    "The random model (--model nasch, --steps T required): seed S places the\n"
    "cars (random:m=M,seed=S) and drives the dynamics; each point's velocity\n"
    "and flow are averaged over t = T0..T, and FILE.csv gets one row a\n"
    "density, rho,seeds,velocity,flow,m,velocity_se,flow_se (the mean over\n"
    "the seeds and its standard error; with one seed the run's batch-means\n"
    "error), with --tracer also tracer_forward,tracer_forward_se,\n"
    "tracer_backward,tracer_backward_se (mean jump a step after T0, from\n"
    "site 0); the plot draws the means with error bars, and the literature's\n"
    "exact curve where there is one (V = 1, or p = 0).  Shards (and their\n"
    "merge), resumed runs and MPI ranks hold a random sweep's points, one\n"
    "a row (rho,seed,velocity,...), and give the same numbers as one run.\n\n"
    "The open road (--lattice open -N L --alpha A:B:STEP --beta A:B:STEP,\n"
    "--steps T required): for every (alpha, beta) and seed a road from empty,\n"
    "averaged over t = T0..T; FILE.csv gets one row a cell, alpha,beta,seeds,\n"
    "current,current_se,bulk_density,bulk_density_se,predicted_current,N,vmax,\n"
    "p,p0; FILE.png|.pdf|.svg its phase diagram (plot phase's).  Its shards\n"
    "hold cells (all their seeds), merged as the others are.\n\n"
    "  --model @MODELS@  the model (default slow)\n"
    "  --vmax V, --p P, --p0 P0  nasch's speed limit and braking (default\n"
    "                       5 and 0.25; see jamscope print --help)\n"
    "  --warmup T0          nasch: average over t = T0..T (default T/2)\n"
    "  -K, --lanes K[,K...] road2d: the rows (each row gets round(rho N)\n"
    "                       particles); a list sweeps over them\n"
    "  --lane-change R[,R...]  road2d: left-first (default), right-first,\n"
    "                       none; a list sweeps over them\n"
    "  --rows closed|walls|periodic  road2d: beyond rows 0..K-1 (default\n"
    "                       closed; see jamscope print --help)\n"
    "  --compete occupied|moving  road2d: the lane change's (x,y-2) test\n"
    "  --dual               the dual map\n"
    "  -N, --sites N        ring size (required)\n"
    "  --densities A:B:STEP the densities (required)\n"
    "  --seeds S            seeds 1..S per density (default 1)\n"
    "  -T, --steps T        measure after T steps instead of the periodic regime\n"
    "  --tracer             also the tracers' exact speeds from site 0\n"
    "  --threads J          worker threads (default: all cores)\n"
    "  --lattice open       the open road's grid, over:\n"
    "  --alpha A:B:STEP, --beta A:B:STEP  its entry and exit rates (or one)\n"
    "  a plot (-o .png|.pdf|.svg) also takes:\n"
    CLI_FIGURE_HELP
    "  --shard I/N          only the I-th of N shards (points i with i mod N =\n"
    "                       I - 1): a CSV for --merge, for job arrays\n"
    "  --merge              the arguments are shard CSVs: check that they are one\n"
    "                       sweep's, every shard once and complete, and merge\n"
    "                       them into FILE (the unsharded sweep's CSV, or its plot)\n"
    "  -o, --output FILE    .csv, .png, .pdf or .svg (required; - for stdout)\n"
    "  --format FMT         csv, png, pdf or svg, for a FILE whose name says none\n"
    "  -h, --help           this text\n";

enum { OPT_MODEL_S = 5000, OPT_DUAL_S, OPT_DENS, OPT_SEEDS, OPT_TRACER_S, OPT_THREADS,
       OPT_SHARD, OPT_MERGE, OPT_FORMAT_S, OPT_LANES_S, OPT_ROWS_S, OPT_COMPETE_S, OPT_VMAX_S, OPT_P_S,
       OPT_P0_S, OPT_WARMUP_S, OPT_LATTICE_S, OPT_ALPHA_S, OPT_BETA_S };

/* "1,2,3": the road's row counts to sweep over. */
static int parse_ks(struct sweep *sw, const char *text)
{
    sw->k_count = 0;
    for (const char *p = text;;) {
        size_t len = strcspn(p, ",");
        uint64_t k;
        char why[256];
        if (sw->k_count == SWEEP_VARIANTS)
            return cli_fail(CLI_USAGE, "-K", "at most %d row counts", SWEEP_VARIANTS);
        if (jam_parse_u64(p, len, (size_t)(p - text), 1u << 20, &k, why, sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, "-K", "%s", why);
        if (k == 0)
            return cli_fail(CLI_USAGE, "-K", "a road has at least one row");
        sw->ks[sw->k_count++] = (size_t)k;
        if (!p[len])
            return CLI_OK;
        p += len + 1;
    }
}

/* "left-first,none": the lane-change rules to sweep over. */
static int parse_lanes(struct sweep *sw, const char *text)
{
    sw->lane_count = 0;
    for (const char *p = text;;) {
        size_t len = strcspn(p, ",");
        enum jam_lane_change lanes;
        char word[16];
        snprintf(word, sizeof word, "%.*s", (int)(len < 15 ? len : 15), p);
        if (len > 15 || jam_lane_change_from_name(word, &lanes) != JAM_OK)
            return cli_fail(CLI_USAGE, "--lane-change", "unknown rule '%.*s' (expected "
                            "left-first, right-first or none)", (int)len, p);
        if (sw->lane_count == SWEEP_VARIANTS)
            return cli_fail(CLI_USAGE, "--lane-change", "at most %d rules", SWEEP_VARIANTS);
        sw->lanes[sw->lane_count++] = lanes;
        if (!p[len])
            return CLI_OK;
        p += len + 1;
    }
}

#if JAM_HAS_CAIRO
/* Mean, min and max of the velocity over the seeds, per density; the
 * residual against the theory at each point's own density m/N. */
static int write_plot(FILE *fp, enum jam_figure_format format, const struct sweep *sw,
                      const char *title)
{
    size_t nr = sw->rho_count, curve_n = 400;
    double *mean = calloc(nr, sizeof *mean), *lo = calloc(nr, sizeof *lo),
           *hi = calloc(nr, sizeof *hi), *res = calloc(nr, sizeof *res),
           *cx = calloc(curve_n, sizeof *cx), *cy = calloc(curve_n, sizeof *cy);
    int rc = CLI_FAILED;
    if (!mean || !lo || !hi || !res || !cx || !cy) {
        cli_fail(CLI_FAILED, "sweep", "out of memory");
        goto out;
    }
    for (size_t d = 0; d < nr; d++) {
        lo[d] = INFINITY;
        hi[d] = -INFINITY;
        for (uint64_t s = 0; s < sw->seeds; s++) {
            const struct jam_sweep_result *r = &sw->results[d * sw->seeds + s];
            double v = sweep_velocity(r);
            mean[d] += v / (double)sw->seeds;
            lo[d] = v < lo[d] ? v : lo[d];
            hi[d] = v > hi[d] ? v : hi[d];
            res[d] += (v - sweep_theory(&sw->model,
                                        (double)r->m / ((double)sw->n * (double)sw->ks[0]))) /
                      (double)sw->seeds;
        }
    }
    double x0 = sw->rhos[0], x1 = sw->rhos[nr - 1];
    if (x1 - x0 < 1e-9) {
        x0 -= 0.05;
        x1 += 0.05;
    }
    for (size_t i = 0; i < curve_n; i++) {
        cx[i] = x0 + (x1 - x0) * (double)i / (double)(curve_n - 1);
        cy[i] = sweep_theory(&sw->model, cx[i]);
    }
    const struct jam_rule_desc *rule = jam_rule_describe(sw->model.rule);
    char theory[64];
    cli_figure_symbols(rule->prediction, theory, sizeof theory);
    struct jam_plot_series main_series[] = {
        { "measured (min-max band)", JAM_SERIES_BAND, nr, sw->rhos, mean, lo, hi, 1, false },
        { theory, JAM_SERIES_LINE, curve_n, cx, cy, NULL, NULL, 0, true },
    };
    struct jam_plot_series res_series[] = {
        { NULL, nr > 1 ? JAM_SERIES_LINE : JAM_SERIES_POINTS, nr, sw->rhos, res, NULL, NULL,
          1, false },
    };
    double top = rule->capped ? 1.1 : 4;
    struct jam_plot plot = {
        .title = title, .xlabel = LABEL_DENSITY, .xmin = x0, .xmax = x1,
        .panels = { { "velocity v", 0, top, main_series, 2, false, true },
                    { "residual", 0, 0, res_series, 1, true, false } },
        .panel_count = 2,
        .style = sw->figure,
    };
    char why[200];
    if (jam_plot_write(&plot, format, fp, why, sizeof why) != JAM_OK)
        cli_fail(CLI_FAILED, "sweep", "%s", why);
    else
        rc = CLI_OK;
out:
    free(mean);
    free(lo);
    free(hi);
    free(res);
    free(cx);
    free(cy);
    return rc;
}
#endif

#if JAM_HAS_CAIRO
/* The random model's plot: means with error bars, the exact curve where
 * the literature has one, and the residual against it. */
static int write_random_plot(FILE *fp, enum jam_figure_format format, const struct sweep *sw,
                             const char *title)
{
    size_t nr = sw->rho_count, curve_n = 400;
    double *y = calloc(4 * nr + 2 * curve_n, sizeof *y);
    if (!y)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    double *lo = y + nr, *hi = lo + nr, *res = hi + nr, *cx = res + nr, *cy = cx + curve_n;
    double x0 = sw->rhos[0], x1 = sw->rhos[nr - 1], v;
    if (x1 - x0 < 1e-9) {
        x0 -= 0.05;
        x1 += 0.05;
    }
    bool exact = jam_nasch_predicted_velocity(&sw->nasch, 0.5, &v);
    for (size_t d = 0; d < nr; d++) {
        struct jam_sweep_mean mn;
        sweep_random_mean(sw, d, &mn);
        y[d] = mn.velocity;
        lo[d] = mn.velocity - mn.velocity_se;
        hi[d] = mn.velocity + mn.velocity_se;
        double rho = (double)sw->random_results[d * sw->seeds].m / (double)sw->n;
        res[d] = exact && jam_nasch_predicted_velocity(&sw->nasch, rho, &v) ? y[d] - v : NAN;
    }
    for (size_t i = 0; i < curve_n; i++) {
        cx[i] = x0 + (x1 - x0) * (double)i / (double)(curve_n - 1);
        cy[i] = exact && jam_nasch_predicted_velocity(&sw->nasch, cx[i], &v) ? v : NAN;
    }
    const char *theory = jam_probability_q16(sw->nasch.p) == 0 ? "min(V, 1/" SYM_RHO " " SYM_MINUS " 1) (p = 0)"
                                                               : "exact, V = 1 (SSNI 1995)";
    struct jam_plot_series main_series[] = {
        { "mean over seeds, " SYM_PM " 1 s.e.", JAM_SERIES_ERRORBARS, nr, sw->rhos, y, lo, hi, 1,
          false },
        { theory, JAM_SERIES_LINE, curve_n, cx, cy, NULL, NULL, 0, true },
    };
    struct jam_plot_series res_series[] = {
        { NULL, nr > 1 ? JAM_SERIES_LINE : JAM_SERIES_POINTS, nr, sw->rhos, res, NULL, NULL, 1,
          false },
    };
    struct jam_plot plot = {
        .title = title, .xlabel = LABEL_DENSITY, .xmin = x0, .xmax = x1,
        .panels = { { "velocity v", 0, (double)sw->nasch.vmax * 1.1, main_series,
                      exact ? 2 : 1, false, false },
                    { "residual", 0, 0, res_series, 1, true, false } },
        .panel_count = exact ? 2 : 1,
        .style = sw->figure,
    };
    char why[200];
    int rc = CLI_OK;
    if (jam_plot_write(&plot, format, fp, why, sizeof why) != JAM_OK)
        rc = cli_fail(CLI_FAILED, "sweep", "%s", why);
    free(y);
    return rc;
}
#endif

/* What a random sweep needs besides the others' options. */
static int random_checks(struct sweep *sw, bool warmup_given)
{
    if (sw->road)
        return cli_fail(CLI_USAGE, "--model", "one model at a time");
    if (sw->model.dual)
        return cli_fail(CLI_USAGE, "--dual", "the random model has no dual");
    if (!sw->steps)
        return cli_fail(CLI_USAGE, "--steps", "the random model has no periodic regime: give "
                        "the steps to run (-T T)");
    if (!warmup_given)
        sw->warmup = sw->steps / 2;
    if (sw->warmup > sw->steps)
        return cli_fail(CLI_USAGE, "--warmup", "T0=%llu is past T=%llu",
                        (unsigned long long)sw->warmup, (unsigned long long)sw->steps);
    return CLI_OK;
}

/* A random sweep's CSV: a row a density, the means over the seeds. */
static void write_random_csv(FILE *fp, const struct sweep *sw)
{
    fputs(sweep_random_csv_header(sw), fp);
    for (size_t d = 0; d < sw->rho_count; d++) {
        char row[512];
        sweep_random_row(sw, d, row, sizeof row);
        fprintf(fp, "%s\n", row);
    }
}

/* Whether point i is this run's: all of them, or shard I/N's. */
static bool in_shard(size_t i, uint64_t shard, uint64_t shards)
{
    return !shard || i % shards == shard - 1;
}

/* What a sweep holds while it runs, released on every way out. */
/* A sweep command: its options, then the points' rows as it goes. */
struct sweep_cmd {
    struct sweep sw;
    struct jam_figure_style figure_style; /* the plot's, if one is written */
    const char *output, *densities, *format_name;
    bool open;                     /* --lattice open: the (alpha, beta) grid */
    const char *alphas, *betas;
    uint64_t shard, shards;
    bool merge, k_given, lanes_given, nasch, random_given, warmup_given;
    enum jam_format file_format;
    int first_file; /* --merge: the shards from argv[first_file] on */
    char **rows;
    struct sweep_progress progress;
    uint8_t *skip;
    size_t total;
    char identity[512];
    bool idle; /* an MPI rank that only computed: rank 0 writes */
};

/* --help printed: the command is done. */
#define CMD_HELP (-1)

static int done(struct sweep_cmd *c, int rc, bool complete)
{
    sweep_progress_close(&c->progress, complete);
    for (size_t i = 0; c->rows && i < c->total; i++)
        free(c->rows[i]);
    free(c->rows);
    free(c->skip);
    sweep_free(&c->sw);
    return rc;
}

static int parse_option(struct sweep_cmd *c, int opt, char **argv)
{
    uint64_t v;
    int rc;
    switch (opt) {
    case 'h':
        cli_help(help);
        return CMD_HELP;
    case OPT_MODEL_S: {
        const struct jam_model_entry *e;
        if ((rc = cli_parse_model(optarg, &e)) != CLI_OK)
            return rc;
        c->sw.road = e->road;
        c->nasch = e->random;
        c->sw.model.rule = e->has_rule ? e->rule : JAM_RULE_SLOW;
        break;
    }
    case OPT_VMAX_S:
        if ((rc = cli_parse_vmax(optarg, &c->sw.nasch.vmax)))
            return rc;
        c->random_given = true;
        break;
    case OPT_P_S:
    case OPT_P0_S: {
        double p;
        if ((rc = cli_parse_probability(opt == OPT_P_S ? "--p" : "--p0", optarg, &p)))
            return rc;
        if (opt == OPT_P_S) {
            c->sw.nasch.p = p;
        } else {
            c->sw.nasch.p0 = p;
            c->sw.nasch.slow_to_start = true;
        }
        c->random_given = true;
        break;
    }
    case OPT_WARMUP_S:
        if ((rc = cli_parse_u64("--warmup", optarg, UINT64_C(1) << 40, &c->sw.warmup)))
            return rc;
        c->warmup_given = true;
        break;
    case 'K':
        if ((rc = parse_ks(&c->sw, optarg)) != CLI_OK)
            return rc;
        c->k_given = true;
        break;
    case OPT_LANES_S:
        if ((rc = parse_lanes(&c->sw, optarg)) != CLI_OK)
            return rc;
        c->lanes_given = true;
        break;
    case OPT_ROWS_S:
        if (jam_rows_from_name(optarg, &c->sw.rows) != JAM_OK)
            return cli_fail(CLI_USAGE, "--rows", "unknown rows '%s' (expected closed, walls "
                            "or periodic)", optarg);
        break;
    case OPT_COMPETE_S:
        if (jam_compete_from_name(optarg, &c->sw.compete) != JAM_OK)
            return cli_fail(CLI_USAGE, "--compete", "unknown reading '%s' (expected "
                            "occupied or moving)", optarg);
        break;
    case OPT_DUAL_S:
        c->sw.model.dual = true;
        break;
    case 'N':
        if ((rc = cli_parse_u64("-N", optarg, JAM_RING_MAX_SITES, &v)))
            return rc;
        if (v == 0)
            return cli_fail(CLI_USAGE, "-N", "the ring needs at least one site");
        c->sw.n = (size_t)v;
        break;
    case OPT_DENS:
        c->densities = optarg;
        break;
    case OPT_LATTICE_S:
        if (strcmp(optarg, "open") != 0 && strcmp(optarg, "ring") != 0)
            return cli_fail(CLI_USAGE, "--lattice", "a sweep is of rings (the default) or of "
                            "the open road (open), not '%s'", optarg);
        c->open = strcmp(optarg, "open") == 0;
        break;
    case OPT_ALPHA_S:
        c->alphas = optarg;
        break;
    case OPT_BETA_S:
        c->betas = optarg;
        break;
    case OPT_SEEDS:
        if ((rc = cli_parse_u64("--seeds", optarg, 1u << 20, &c->sw.seeds)))
            return rc;
        if (c->sw.seeds == 0)
            return cli_fail(CLI_USAGE, "--seeds", "at least one seed");
        break;
    case 'T':
        if ((rc = cli_parse_u64("--steps", optarg, UINT64_C(1) << 40, &c->sw.steps)))
            return rc;
        break;
    case OPT_TRACER_S:
        c->sw.tracers = true;
        break;
    case OPT_THREADS:
        if ((rc = cli_parse_u64("--threads", optarg, 1024, &v)))
            return rc;
        c->sw.threads = (unsigned)v;
        break;
    case OPT_SHARD:
        if ((rc = sweep_parse_shard(optarg, &c->shard, &c->shards)))
            return rc;
        break;
    case OPT_MERGE:
        c->merge = true;
        break;
    case 'o':
        c->output = optarg;
        break;
    case OPT_FORMAT_S:
        c->format_name = optarg;
        break;
    default:
        if ((rc = cli_figure_option(opt, optarg, &c->figure_style)) >= 0) {
            if (rc != CLI_OK)
                return rc;
            break;
        }
        return cli_bad_option("sweep", opt, argv);
    }
    return CLI_OK;
}

/* The options taken together: CLI_OK or the usage error (said). */
static int check_options(struct sweep_cmd *c, int argc, char **argv)
{
    int rc;
    if (c->first_file < argc && !c->merge)
        return cli_fail(CLI_USAGE, "sweep", "unexpected argument '%s'", argv[c->first_file]);
    if (!c->output)
        return cli_fail(CLI_USAGE, "sweep", "give the output with -o FILE.csv|.png|.pdf|.svg "
                        "(- for stdout)");
    if ((rc = cli_format_pick("sweep", c->output, c->format_name,
                              JAM_FORMAT_BIT(CSV) | JAM_FORMAT_BIT(PNG) | JAM_FORMAT_BIT(PDF) |
                                  JAM_FORMAT_BIT(SVG),
                              JAM_FORMAT_CSV, &c->file_format)) != CLI_OK)
        return rc;
    bool csv = c->file_format == JAM_FORMAT_CSV;
#if !JAM_HAS_CAIRO
    if (!csv)
        return cli_fail(CLI_USAGE, c->output, "this jamscope was built without cairo: .csv only");
#endif
    if (c->random_given && !c->nasch)
        return cli_fail(CLI_USAGE, "--model", "--vmax, --p and --p0 are the random model's "
                        "(--model nasch)");
    /* V = 1, p = 0 is rule 184: the slow model's exact sweep. */
    c->sw.random = c->nasch && !jam_nasch_is_rule184(&c->sw.nasch);
    if (c->warmup_given && !c->sw.random)
        return cli_fail(CLI_USAGE, "--warmup", "time averages are the random model's; the "
                        "others are measured in their periodic regime");
    if (c->sw.random && !c->merge && (rc = random_checks(&c->sw, c->warmup_given)) != CLI_OK)
        return rc;
    if (!c->sw.road && (c->k_given || c->lanes_given))
        return cli_fail(CLI_USAGE, c->k_given ? "-K" : "--lane-change", "rows and lane changes "
                        "need --model road2d");
    if (c->sw.road && c->sw.tracers)
        return cli_fail(CLI_USAGE, "--tracer", "tracers follow the 1D models");
    if (c->sw.road && !csv && c->sw.k_count * c->sw.lane_count > 1)
        return cli_fail(CLI_USAGE, c->output, "a plot shows one K and one lane-change rule; "
                        "the CSV holds several");
    if (c->shard && !csv)
        return cli_fail(CLI_USAGE, "--shard", "a shard is a .csv file, merged with --merge");
    return CLI_OK;
}

/* The grid's points, computed (or resumed, or this shard's), into rows. */
static int compute(struct sweep_cmd *c)
{
    int rc;
    if (!c->sw.n)
        return cli_fail(CLI_USAGE, "-N", "give the ring size");
    if (!c->densities)
        return cli_fail(CLI_USAGE, "--densities", "give the densities as A:B:STEP");
    if ((rc = sweep_parse_densities(&c->sw, c->densities)) != CLI_OK)
        return rc;
    c->total = sweep_points(&c->sw);
    c->sw.results = calloc(c->total ? c->total : 1, sizeof *c->sw.results);
    if (c->sw.random)
        c->sw.random_results = calloc(c->total ? c->total : 1, sizeof *c->sw.random_results);
    c->skip = calloc(c->total ? c->total : 1, 1);
    if (!c->sw.results || !c->skip || (c->sw.random && !c->sw.random_results))
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    /* A shard leaves out the other shards' points. */
    for (size_t i = 0; i < c->total; i++)
        c->skip[i] = !in_shard(i, c->shard, c->shards);
    sweep_identity(&c->sw, c->identity, sizeof c->identity);
    char id[600];
    if (c->shard)
        snprintf(id, sizeof id, "shard %llu/%llu %s", (unsigned long long)c->shard,
                 (unsigned long long)c->shards, c->identity);
    else
        snprintf(id, sizeof id, "%s", c->identity);
    /* Under mpirun: this rank's points; rank 0 gathers and writes. */
    struct sweep_mpi mpi;
    if ((rc = sweep_mpi_begin(&mpi, &c->sw, c->skip)) != CLI_OK)
        return rc;
    bool resumable = cli_output_is_file(c->output) && mpi.size == 1;
    if (resumable &&
        (rc = sweep_progress_open(&c->progress, &c->sw, c->output, id, c->skip)) != CLI_OK)
        return rc;
    if (c->progress.resumed)
        printf("sweep: resumed %zu of %zu points from %s\n", c->progress.resumed, c->total,
               c->progress.path);
    c->sw.skip = c->skip;
    if ((rc = sweep_run(&c->sw)) == CLI_OK && mpi.size > 1) {
        rc = sweep_mpi_gather(&mpi, &c->sw);
        bool writer = mpi.rank == 0;
        sweep_mpi_end(&mpi);
        c->idle = !writer;
        if (!writer || rc != CLI_OK)
            return rc;
    } else {
        sweep_mpi_end(&mpi);
    }
    if (rc == CLI_OK && c->progress.write_errno)
        rc = cli_fail(CLI_FAILED, c->progress.path, "write failed: %s",
                      strerror(c->progress.write_errno));
    if (rc != CLI_OK)
        return rc;
    c->rows = c->progress.rows;
    if (!c->rows) {
        /* Not resumable (stdout, MPI): the rows from the results (rank 0
         * holds every point now). */
        c->rows = calloc(c->total ? c->total : 1, sizeof *c->rows);
        for (size_t i = 0; c->rows && i < c->total; i++) {
            char row[512];
            if (!in_shard(i, c->shard, c->shards))
                continue;
            sweep_format_row(&c->sw, i, row, sizeof row);
            c->rows[i] = strdup(row);
        }
    } else {
        c->progress.rows = NULL; /* ours now */
    }
    c->sw.skip = NULL;
    return CLI_OK;
}

#if JAM_HAS_CAIRO
/* The plot's title: the model and the grid. */
static void plot_title(const struct sweep *sw, char *title, size_t len)
{
    if (sw->random) {
        char p0[32] = "";
        if (sw->nasch.slow_to_start)
            snprintf(p0, sizeof p0, " p0=%g", sw->nasch.p0);
        snprintf(title, len, "nasch V=%u p=%g%s, N = %zu, %llu seed%s", sw->nasch.vmax,
                 sw->nasch.p, p0, sw->n, (unsigned long long)sw->seeds,
                 sw->seeds == 1 ? "" : "s");
    } else if (sw->road) {
        snprintf(title, len, "road2d%s, N = %zu, K = %zu, %s, %llu seed%s",
                 sw->model.dual ? " (dual)" : "", sw->n, sw->ks[0],
                 jam_lane_change_name(sw->lanes[0]), (unsigned long long)sw->seeds,
                 sw->seeds == 1 ? "" : "s");
    } else {
        snprintf(title, len, "%s%s, N = %zu, %llu seed%s", jam_rule_name(sw->model.rule),
                 sw->model.dual ? " (dual)" : "", sw->n, (unsigned long long)sw->seeds,
                 sw->seeds == 1 ? "" : "s");
    }
}
#endif

/* The CSV, the shard's CSV or the plot, to fp. */
static bool write_result(struct sweep_cmd *c, FILE *fp)
{
    struct sweep *sw = &c->sw;
    bool csv = c->file_format == JAM_FORMAT_CSV;
    if (!c->rows)
        return false;
    if (csv && sw->random && !c->shard) {
        write_random_csv(fp, sw);
        return true;
    }
    if (csv) {
        /* A shard's CSV starts with the line --merge checks it by. */
        if (c->shard)
            fprintf(fp, "# jamscope sweep shard %llu/%llu: %s\n", (unsigned long long)c->shard,
                    (unsigned long long)c->shards, c->identity);
        fputs(sweep_csv_header(sw), fp);
        for (size_t i = 0; i < c->total; i++)
            if (in_shard(i, c->shard, c->shards))
                fprintf(fp, "%s\n", c->rows[i] ? c->rows[i] : "");
        return true;
    }
#if JAM_HAS_CAIRO
    char title[128];
    plot_title(sw, title, sizeof title);
    enum jam_figure_format format = (enum jam_figure_format)cli_figure_format(c->file_format);
    return (sw->random ? write_random_plot(fp, format, sw, title)
                       : write_plot(fp, format, sw, title)) == CLI_OK;
#else
    return false;
#endif
}

#define OPEN_FORMATS                                                                    \
    (JAM_FORMAT_BIT(CSV) | JAM_FORMAT_BIT(PNG) | JAM_FORMAT_BIT(PDF) | JAM_FORMAT_BIT(SVG))

/* --merge of an open road's shards, told by their first line. */
static int open_merge(struct sweep_cmd *c, int argc, char **argv, bool *open)
{
    char id[1024];
    *open = false;
    if (!c->merge || c->first_file >= argc ||
        !sweep_shard_identity(argv[c->first_file], id, sizeof id) ||
        !sweep_open_is_shard(id))
        return CLI_OK;
    *open = true;
    if (c->shard || c->densities || c->sw.n)
        return cli_fail(CLI_USAGE, "--merge", "takes only the shard files and -o (their "
                        "sweep's options are in them)");
    if (!c->output)
        return cli_fail(CLI_USAGE, "sweep", "give the output with -o FILE.csv (- for stdout)");
    enum jam_format format;
    int rc = cli_format_pick("sweep --merge", c->output, c->format_name, OPEN_FORMATS,
                             JAM_FORMAT_CSV, &format);
    if (rc != CLI_OK)
        return rc;
    return sweep_open_merge(argv + c->first_file, (size_t)(argc - c->first_file), c->output,
                            format, &c->figure_style);
}

/* --lattice open: its own grid and CSV (sweep_open.c). */
static int open_sweep(struct sweep_cmd *c, int argc)
{
    if (!c->open)
        return cli_fail(CLI_USAGE, c->alphas ? "--alpha" : "--beta",
                        "--alpha and --beta are the open road's grid (--lattice open)");
    const char *refused = c->merge             ? "--merge (the shards say what they are)"
                          : c->densities       ? "--densities"
                          : c->sw.road         ? jam_model_kind_name(JAM_MODEL_ROAD2D)
                          : c->sw.tracers      ? "--tracer"
                          : c->sw.model.dual   ? "--dual"
                          : c->sw.model.rule != JAM_RULE_SLOW ? "the speedy model" : NULL;
    if (refused)
        return cli_fail(CLI_USAGE, "--lattice", "the open road's sweep takes no %s", refused);
    if (c->first_file < argc)
        return cli_fail(CLI_USAGE, "sweep", "unexpected argument");
    enum jam_format format;
    int rc;
    if (!c->output)
        return cli_fail(CLI_USAGE, "sweep", "give the output with -o FILE.csv (- for stdout)");
    if ((rc = cli_format_pick("sweep --lattice open", c->output, c->format_name,
                              OPEN_FORMATS, JAM_FORMAT_CSV, &format)) != CLI_OK)
        return rc;
    struct sweep_open_options o = {
        .alpha = c->alphas, .beta = c->betas, .model = c->sw.nasch, .n = c->sw.n,
        .seeds = c->sw.seeds, .steps = c->sw.steps,
        .warmup = c->warmup_given ? c->sw.warmup : c->sw.steps / 2, .threads = c->sw.threads,
        .shard = c->shard, .shards = c->shards, .output = c->output, .format = format,
        .style = &c->figure_style,
    };
    if (!c->nasch)
        o.model = (struct jam_nasch_params){ .vmax = 1, .p = 0, .seed = 1 };
    return sweep_open(&o);
}

int cmd_sweep(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "model", required_argument, NULL, OPT_MODEL_S },
        { "dual", no_argument, NULL, OPT_DUAL_S },
        { "sites", required_argument, NULL, 'N' },
        { "densities", required_argument, NULL, OPT_DENS },
        { "seeds", required_argument, NULL, OPT_SEEDS },
        { "steps", required_argument, NULL, 'T' },
        { "tracer", no_argument, NULL, OPT_TRACER_S },
        { "threads", required_argument, NULL, OPT_THREADS },
        { "shard", required_argument, NULL, OPT_SHARD },
        { "merge", no_argument, NULL, OPT_MERGE },
        { "output", required_argument, NULL, 'o' },
        { "format", required_argument, NULL, OPT_FORMAT_S },
        { "lanes", required_argument, NULL, 'K' },
        { "lane-change", required_argument, NULL, OPT_LANES_S },
        { "rows", required_argument, NULL, OPT_ROWS_S },
        { "compete", required_argument, NULL, OPT_COMPETE_S },
        CLI_FIGURE_LONG_OPTIONS,
        { "vmax", required_argument, NULL, OPT_VMAX_S },
        { "p", required_argument, NULL, OPT_P_S },
        { "p0", required_argument, NULL, OPT_P0_S },
        { "warmup", required_argument, NULL, OPT_WARMUP_S },
        { "lattice", required_argument, NULL, OPT_LATTICE_S },
        { "alpha", required_argument, NULL, OPT_ALPHA_S },
        { "beta", required_argument, NULL, OPT_BETA_S },
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct sweep_cmd c = { .sw = { .model = { JAM_RULE_SLOW, false }, .seeds = 1, .ks = { 1 },
                                   .k_count = 1, .lanes = { JAM_LANE_LEFT_FIRST },
                                   .lane_count = 1 } };
    jam_nasch_params_defaults(&c.sw.nasch);
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:K:T:o:", longopts, NULL)) != -1)
        if ((rc = parse_option(&c, opt, argv)) != CLI_OK)
            return rc == CMD_HELP ? CLI_OK : rc;
    c.first_file = optind;
    if (c.open || c.alphas || c.betas)
        return open_sweep(&c, argc);
    bool open;
    if ((rc = open_merge(&c, argc, argv, &open)) != CLI_OK || open)
        return rc;
    if ((rc = check_options(&c, argc, argv)) != CLI_OK)
        return rc;
    if (c.merge) {
        if (c.shard || c.densities || c.sw.n)
            return cli_fail(CLI_USAGE, "--merge", "takes only the shard files and -o (their "
                            "sweep's options are in them)");
        if (optind == argc)
            return cli_fail(CLI_USAGE, "--merge", "give the shard CSVs to merge");
        rc = sweep_merge(argv + optind, (size_t)(argc - optind), &c.sw, &c.rows);
        if (rc == CLI_OK)
            c.total = sweep_points(&c.sw);
    } else {
        rc = compute(&c);
    }
    if (rc != CLI_OK || c.idle)
        return done(&c, rc, false);
    c.sw.figure = &c.figure_style;
    struct cli_output out;
    if ((rc = cli_output_open(&out, c.output)) != CLI_OK)
        return done(&c, rc, false);
    bool ok = write_result(&c, out.fp);
    rc = cli_output_close(&out, ok);
    return done(&c, ok ? rc : CLI_FAILED, ok && rc == CLI_OK);
}
