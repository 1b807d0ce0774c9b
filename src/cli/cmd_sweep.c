/* jamscope sweep: the asymptotic velocity (and tracer speeds) over a grid
 * of densities and seeds (or the open road's rates), as CSV or as a plot
 * with the theory curve and a residual panel.  The grid runs on the
 * library's engine (jam_sweep_*) and its rows, shards and partial file are
 * the library's sweep table (jam_sweep_table_*); this file holds the
 * options, the plots and the MPI ranks. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"
#include "figure_args.h"
#include "figures.h"
#include "sweep_mpi.h"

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
static int parse_ks(struct jam_sweep_config *cfg, const char *text)
{
    cfg->k_count = 0;
    for (const char *p = text;;) {
        size_t len = strcspn(p, ",");
        uint64_t k;
        char why[256];
        if (cfg->k_count == JAM_SWEEP_VARIANTS)
            return cli_fail(CLI_USAGE, "-K", "at most %d row counts", JAM_SWEEP_VARIANTS);
        if (jam_parse_u64(p, len, (size_t)(p - text), 1u << 20, &k, why, sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, "-K", "%s", why);
        if (k == 0)
            return cli_fail(CLI_USAGE, "-K", "a road has at least one row");
        cfg->ks[cfg->k_count++] = (size_t)k;
        if (!p[len])
            return CLI_OK;
        p += len + 1;
    }
}

/* "left-first,none": the lane-change rules to sweep over. */
static int parse_lanes(struct jam_sweep_config *cfg, const char *text)
{
    cfg->lane_count = 0;
    for (const char *p = text;;) {
        size_t len = strcspn(p, ",");
        enum jam_lane_change lanes;
        char word[16];
        snprintf(word, sizeof word, "%.*s", (int)(len < 15 ? len : 15), p);
        if (len > 15 || jam_lane_change_from_name(word, &lanes) != JAM_OK)
            return cli_fail(CLI_USAGE, "--lane-change", "unknown rule '%.*s' (expected "
                            "left-first, right-first or none)", (int)len, p);
        if (cfg->lane_count == JAM_SWEEP_VARIANTS)
            return cli_fail(CLI_USAGE, "--lane-change", "at most %d rules", JAM_SWEEP_VARIANTS);
        cfg->lanes[cfg->lane_count++] = lanes;
        if (!p[len])
            return CLI_OK;
        p += len + 1;
    }
}

/* A table call's failure, said: bad input exits 2, the rest 1. */
static int table_fail(enum jam_status st, const struct jam_error *err)
{
    return cli_fail(st == JAM_EINVAL || st == JAM_ERANGE ? CLI_USAGE : CLI_FAILED, err->what,
                    "%s", err->why);
}

#if JAM_HAS_CAIRO
/* The paper's velocity for density rho (slow: min(1, 1/rho - 1); speedy:
 * 1/rho - 1). */
static double theory(const struct jam_model *model, double rho)
{
    if (rho <= 0)
        return jam_rule_describe(model->rule)->capped ? 1 : NAN;
    return jam_model_predicted_velocity_at(model, rho);
}

/* Mean, min and max of the velocity over the seeds, per density; the
 * residual against the theory at each point's own density m/N. */
static int write_plot(FILE *fp, enum jam_figure_format format, const jam_sweep_table *t,
                      const struct jam_figure_style *style, const char *title)
{
    const struct jam_sweep_config *cfg = jam_sweep_table_config(t);
    size_t nr = cfg->rho_count, curve_n = 400;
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
        for (uint64_t s = 0; s < cfg->seeds; s++) {
            const struct jam_sweep_result *r = jam_sweep_table_result(t, d * cfg->seeds + s);
            double v = r->v_den ? (double)r->v_num / (double)r->v_den : 0;
            mean[d] += v / (double)cfg->seeds;
            lo[d] = v < lo[d] ? v : lo[d];
            hi[d] = v > hi[d] ? v : hi[d];
            res[d] += (v - theory(&cfg->model,
                                  (double)r->m / ((double)cfg->n * (double)cfg->ks[0]))) /
                      (double)cfg->seeds;
        }
    }
    double x0 = cfg->rhos[0], x1 = cfg->rhos[nr - 1];
    if (x1 - x0 < 1e-9) {
        x0 -= 0.05;
        x1 += 0.05;
    }
    for (size_t i = 0; i < curve_n; i++) {
        cx[i] = x0 + (x1 - x0) * (double)i / (double)(curve_n - 1);
        cy[i] = theory(&cfg->model, cx[i]);
    }
    const struct jam_rule_desc *rule = jam_rule_describe(cfg->model.rule);
    char label[64];
    cli_figure_symbols(rule->prediction, label, sizeof label);
    struct jam_plot_series main_series[] = {
        { "measured (min-max band)", JAM_SERIES_BAND, nr, cfg->rhos, mean, lo, hi, 1, false },
        { label, JAM_SERIES_LINE, curve_n, cx, cy, NULL, NULL, 0, true },
    };
    struct jam_plot_series res_series[] = {
        { NULL, nr > 1 ? JAM_SERIES_LINE : JAM_SERIES_POINTS, nr, cfg->rhos, res, NULL, NULL,
          1, false },
    };
    double top = rule->capped ? 1.1 : 4;
    struct jam_plot plot = {
        .title = title, .xlabel = LABEL_DENSITY, .xmin = x0, .xmax = x1,
        .panels = { { "velocity v", 0, top, main_series, 2, false, true },
                    { "residual", 0, 0, res_series, 1, true, false } },
        .panel_count = 2,
        .style = style,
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

/* The random model's plot: means with error bars, the exact curve where
 * the literature has one, and the residual against it. */
static int write_random_plot(FILE *fp, enum jam_figure_format format, const jam_sweep_table *t,
                             const struct jam_figure_style *style, const char *title)
{
    const struct jam_sweep_config *cfg = jam_sweep_table_config(t);
    size_t nr = cfg->rho_count, curve_n = 400;
    double *y = calloc(4 * nr + 2 * curve_n, sizeof *y);
    if (!y)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    double *lo = y + nr, *hi = lo + nr, *res = hi + nr, *cx = res + nr, *cy = cx + curve_n;
    double x0 = cfg->rhos[0], x1 = cfg->rhos[nr - 1], v;
    if (x1 - x0 < 1e-9) {
        x0 -= 0.05;
        x1 += 0.05;
    }
    bool exact = jam_nasch_predicted_velocity(&cfg->nasch, 0.5, &v);
    for (size_t d = 0; d < nr; d++) {
        struct jam_sweep_mean mn;
        jam_sweep_table_mean(t, d, &mn);
        y[d] = mn.velocity;
        lo[d] = mn.velocity - mn.velocity_se;
        hi[d] = mn.velocity + mn.velocity_se;
        double rho = (double)jam_sweep_table_random(t, d * cfg->seeds)->m / (double)cfg->n;
        res[d] = exact && jam_nasch_predicted_velocity(&cfg->nasch, rho, &v) ? y[d] - v : NAN;
    }
    for (size_t i = 0; i < curve_n; i++) {
        cx[i] = x0 + (x1 - x0) * (double)i / (double)(curve_n - 1);
        cy[i] = exact && jam_nasch_predicted_velocity(&cfg->nasch, cx[i], &v) ? v : NAN;
    }
    const char *label = jam_probability_q16(cfg->nasch.p) == 0
                            ? "min(V, 1/" SYM_RHO " " SYM_MINUS " 1) (p = 0)"
                            : "exact, V = 1 (SSNI 1995)";
    struct jam_plot_series main_series[] = {
        { "mean over seeds, " SYM_PM " 1 s.e.", JAM_SERIES_ERRORBARS, nr, cfg->rhos, y, lo, hi,
          1, false },
        { label, JAM_SERIES_LINE, curve_n, cx, cy, NULL, NULL, 0, true },
    };
    struct jam_plot_series res_series[] = {
        { NULL, nr > 1 ? JAM_SERIES_LINE : JAM_SERIES_POINTS, nr, cfg->rhos, res, NULL, NULL, 1,
          false },
    };
    struct jam_plot plot = {
        .title = title, .xlabel = LABEL_DENSITY, .xmin = x0, .xmax = x1,
        .panels = { { "velocity v", 0, (double)cfg->nasch.vmax * 1.1, main_series,
                      exact ? 2 : 1, false, false },
                    { "residual", 0, 0, res_series, 1, true, false } },
        .panel_count = exact ? 2 : 1,
        .style = style,
    };
    char why[200];
    int rc = CLI_OK;
    if (jam_plot_write(&plot, format, fp, why, sizeof why) != JAM_OK)
        rc = cli_fail(CLI_FAILED, "sweep", "%s", why);
    free(y);
    return rc;
}

/* The open road's phase diagram of the grid (plot phase --from's). */
static int write_phase_plot(FILE *fp, enum jam_figure_format format, const jam_sweep_table *t,
                            const struct jam_figure_style *style)
{
    const struct jam_sweep_config *cfg = jam_sweep_table_config(t);
    const size_t nb = cfg->beta_count, cells = cfg->alpha_count * nb;
    double *v = malloc(5 * cells * sizeof *v);
    if (!v)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t c = 0; c < cells; c++) {
        const struct jam_sweep_open *m = jam_sweep_table_cell(t, c);
        v[c] = cfg->alphas[c / nb];
        v[cells + c] = cfg->betas[c % nb];
        v[2 * cells + c] = m->current;
        v[3 * cells + c] = m->current_se;
        v[4 * cells + c] = m->bulk_density;
    }
    char why[200];
    jam_figure *fig = NULL;
    enum jam_status st = jam_figure_from_phase(&cfg->nasch, cfg->n, cells, v, v + cells,
                                               v + 2 * cells, v + 3 * cells, v + 4 * cells,
                                               &fig, why, sizeof why);
    free(v);
    if (st == JAM_OK) {
        struct jam_plot *plot = jam_figure_plot(fig);
        plot->style = style;
        st = jam_plot_write(plot, format, fp, why, sizeof why);
    }
    jam_figure_destroy(fig);
    if (st != JAM_OK)
        return cli_fail(st == JAM_EINVAL ? CLI_USAGE : CLI_FAILED, "sweep", "%s", why);
    return CLI_OK;
}

/* The plot's title: the model and the grid. */
static void plot_title(const struct jam_sweep_config *cfg, char *title, size_t len)
{
    const char *s = cfg->seeds == 1 ? "" : "s";
    if (cfg->kind == JAM_SWEEP_RANDOM) {
        char p0[32] = "";
        if (cfg->nasch.slow_to_start)
            snprintf(p0, sizeof p0, " p0=%g", cfg->nasch.p0);
        snprintf(title, len, "nasch V=%u p=%g%s, N = %zu, %llu seed%s", cfg->nasch.vmax,
                 cfg->nasch.p, p0, cfg->n, (unsigned long long)cfg->seeds, s);
    } else if (cfg->kind == JAM_SWEEP_ROAD) {
        snprintf(title, len, "road2d%s, N = %zu, K = %zu, %s, %llu seed%s",
                 cfg->model.dual ? " (dual)" : "", cfg->n, cfg->ks[0],
                 jam_lane_change_name(cfg->lanes[0]), (unsigned long long)cfg->seeds, s);
    } else {
        snprintf(title, len, "%s%s, N = %zu, %llu seed%s", jam_rule_name(cfg->model.rule),
                 cfg->model.dual ? " (dual)" : "", cfg->n, (unsigned long long)cfg->seeds, s);
    }
}
#endif

/* The table's CSV (a shard's, or the whole sweep's) or its plot, to fp. */
static bool write_table(const jam_sweep_table *t, FILE *fp, enum jam_format format,
                        const struct jam_figure_style *style)
{
    if (format == JAM_FORMAT_CSV)
        return jam_sweep_table_write_csv(t, fp) == JAM_OK;
#if JAM_HAS_CAIRO
    const struct jam_sweep_config *cfg = jam_sweep_table_config(t);
    enum jam_figure_format figure = (enum jam_figure_format)cli_figure_format(format);
    if (cfg->kind == JAM_SWEEP_OPEN)
        return write_phase_plot(fp, figure, t, style) == CLI_OK;
    char title[128];
    plot_title(cfg, title, sizeof title);
    return (cfg->kind == JAM_SWEEP_RANDOM ? write_random_plot(fp, figure, t, style, title)
                                          : write_plot(fp, figure, t, style, title)) == CLI_OK;
#else
    (void)t;
    (void)fp;
    (void)style;
    cli_fail(CLI_FAILED, "sweep", "this jamscope was built without cairo: no plots");
    return false;
#endif
}

/* Writes the table into `output`, atomically. */
static int write_output(const jam_sweep_table *t, const char *output, enum jam_format format,
                        const struct jam_figure_style *style)
{
    struct cli_output out;
    int rc = cli_output_open(&out, output);
    if (rc != CLI_OK)
        return rc;
    bool ok = write_table(t, out.fp, format, style);
    rc = cli_output_close(&out, ok);
    return ok ? rc : CLI_FAILED;
}

/* The engine's results of this process's points, gathered to rank 0 and
 * put in its table (every rank ran its share). */
static int gather(const struct sweep_mpi *mpi, jam_sweep_table *t, const jam_sweep *sw,
                  const uint8_t *skip)
{
    const size_t total = jam_sweep_table_points(t);
    enum jam_sweep_kind kind = jam_sweep_table_config(t)->kind;
    size_t rsize = kind == JAM_SWEEP_OPEN     ? sizeof(struct jam_sweep_open)
                   : kind == JAM_SWEEP_RANDOM ? sizeof(struct jam_sweep_random)
                                              : sizeof(struct jam_sweep_result);
    unsigned char *base = calloc(total ? total : 1, rsize);
    if (!base)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; i < total; i++) {
        const void *r = kind == JAM_SWEEP_OPEN     ? (const void *)jam_sweep_open_result(sw, i)
                        : kind == JAM_SWEEP_RANDOM ? (const void *)jam_sweep_random_result(sw, i)
                                                   : (const void *)jam_sweep_result(sw, i);
        if (!skip[i] && r)
            memcpy(base + i * rsize, r, rsize);
    }
    int rc = sweep_mpi_gather_points(mpi, base, rsize, total);
    for (size_t i = 0; rc == CLI_OK && mpi->rank == 0 && i < total; i++) {
        if (!jam_sweep_table_mine(t, i) || jam_sweep_table_has(t, i))
            continue;
        const void *r = base + i * rsize;
        bool exact = kind == JAM_SWEEP_RING || kind == JAM_SWEEP_ROAD;
        jam_sweep_table_put(t, i, exact ? r : NULL,
                            kind == JAM_SWEEP_RANDOM ? r : NULL, kind == JAM_SWEEP_OPEN ? r : NULL);
    }
    free(base);
    return rc;
}

struct taker {
    jam_sweep_table *table;
    const jam_sweep *engine;
};

static void point_done(void *ctx, size_t i)
{
    struct taker *k = ctx;
    jam_sweep_table_take(k->table, k->engine, i);
}

/* Runs the table's points it does not hold yet (this shard's, this MPI
 * rank's) on the library's engine; under MPI rank 0 gathers them.
 * *writer: this process writes the output. */
static int run_points(jam_sweep_table *t, unsigned threads, const char *resume_from,
                      bool *writer)
{
    struct sweep_mpi mpi;
    int rc = sweep_mpi_begin(&mpi);
    if (rc != CLI_OK)
        return rc;
    /* Under mpirun the ranks share the points: nothing is resumed. */
    size_t resumed = 0;
    struct jam_error err;
    enum jam_status st = JAM_OK;
    if (mpi.size == 1 && resume_from && jam_sweep_table_config(t)->kind != JAM_SWEEP_OPEN &&
        (st = jam_sweep_table_resume(t, resume_from, &resumed, &err)) != JAM_OK)
        rc = table_fail(st, &err);
    if (resumed)
        printf("sweep: resumed %zu of %zu points from %s\n", resumed,
               jam_sweep_table_points(t), jam_sweep_table_partial_path(t));
    jam_sweep *sw = NULL;
    if (rc == CLI_OK && (st = jam_sweep_create(jam_sweep_table_config(t), &sw)) != JAM_OK)
        rc = cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "sweep", "%s",
                      jam_strerror(st));
    const size_t total = jam_sweep_table_points(t);
    uint8_t *skip = rc == CLI_OK ? calloc(total ? total : 1, 1) : NULL;
    if (rc == CLI_OK && !skip)
        rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; rc == CLI_OK && i < total; i++)
        skip[i] = !jam_sweep_table_mine(t, i) || jam_sweep_table_has(t, i);
    if (rc == CLI_OK)
        sweep_mpi_share(&mpi, total, skip);
    for (size_t i = 0; rc == CLI_OK && i < total; i++)
        if (skip[i])
            jam_sweep_skip(sw, i);
    /* One process: each point into the table (and its partial file) as
     * it comes. */
    struct taker k = { t, sw };
    if (rc == CLI_OK && mpi.size == 1)
        jam_sweep_on_point(sw, point_done, &k);
    if (rc == CLI_OK) {
        struct jam_run_options opt;
        jam_run_options_defaults(&opt);
        opt.threads = threads;
        if ((st = jam_sweep_run(sw, &opt)) != JAM_OK)
            rc = cli_fail(CLI_FAILED, "sweep", "%s", jam_strerror(st));
    }
    if (rc == CLI_OK && mpi.size > 1)
        rc = gather(&mpi, t, sw, skip);
    if (rc == CLI_OK && (st = jam_sweep_table_partial_error(t, &err)) != JAM_OK)
        rc = table_fail(st, &err);
    *writer = mpi.rank == 0;
    sweep_mpi_end(&mpi);
    jam_sweep_destroy(sw);
    free(skip);
    return rc;
}

/* What a random sweep needs besides the others' options. */
static int random_checks(struct jam_sweep_config *cfg, bool warmup_given)
{
    if (cfg->model.dual)
        return cli_fail(CLI_USAGE, "--dual", "the random model has no dual");
    if (!cfg->steps)
        return cli_fail(CLI_USAGE, "--steps", "the random model has no periodic regime: give "
                        "the steps to run (-T T)");
    if (!warmup_given)
        cfg->warmup = cfg->steps / 2;
    if (cfg->warmup > cfg->steps)
        return cli_fail(CLI_USAGE, "--warmup", "T0=%llu is past T=%llu",
                        (unsigned long long)cfg->warmup, (unsigned long long)cfg->steps);
    return CLI_OK;
}

/* A sweep command: its options, then its table. */
struct sweep_cmd {
    struct jam_sweep_config cfg;
    bool road, nasch;
    unsigned threads;
    struct jam_figure_style figure_style; /* the plot's, if one is written */
    const char *output, *densities, *format_name;
    bool open;                     /* --lattice open: the (alpha, beta) grid */
    const char *alphas, *betas;
    uint64_t shard, shards;
    bool merge, k_given, lanes_given, random_given, warmup_given;
    enum jam_format file_format;
    int first_file; /* --merge: the shards from argv[first_file] on */
    jam_sweep_table *table;
};

/* --help printed: the command is done. */
#define CMD_HELP (-1)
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
        c->road = e->road;
        c->nasch = e->random;
        c->cfg.model.rule = e->has_rule ? e->rule : JAM_RULE_SLOW;
        break;
    }
    case OPT_VMAX_S:
        if ((rc = cli_parse_vmax(optarg, &c->cfg.nasch.vmax)))
            return rc;
        c->random_given = true;
        break;
    case OPT_P_S:
    case OPT_P0_S: {
        double p;
        if ((rc = cli_parse_probability(opt == OPT_P_S ? "--p" : "--p0", optarg, &p)))
            return rc;
        if (opt == OPT_P_S) {
            c->cfg.nasch.p = p;
        } else {
            c->cfg.nasch.p0 = p;
            c->cfg.nasch.slow_to_start = true;
        }
        c->random_given = true;
        break;
    }
    case OPT_WARMUP_S:
        if ((rc = cli_parse_u64("--warmup", optarg, UINT64_C(1) << 40, &c->cfg.warmup)))
            return rc;
        c->warmup_given = true;
        break;
    case 'K':
        if ((rc = parse_ks(&c->cfg, optarg)) != CLI_OK)
            return rc;
        c->k_given = true;
        break;
    case OPT_LANES_S:
        if ((rc = parse_lanes(&c->cfg, optarg)) != CLI_OK)
            return rc;
        c->lanes_given = true;
        break;
    case OPT_ROWS_S:
        if (jam_rows_from_name(optarg, &c->cfg.rules.rows) != JAM_OK)
            return cli_fail(CLI_USAGE, "--rows", "unknown rows '%s' (expected closed, walls "
                            "or periodic)", optarg);
        break;
    case OPT_COMPETE_S:
        if (jam_compete_from_name(optarg, &c->cfg.rules.compete) != JAM_OK)
            return cli_fail(CLI_USAGE, "--compete", "unknown reading '%s' (expected "
                            "occupied or moving)", optarg);
        break;
    case OPT_DUAL_S:
        c->cfg.model.dual = true;
        break;
    case 'N':
        if ((rc = cli_parse_u64("-N", optarg, JAM_RING_MAX_SITES, &v)))
            return rc;
        if (v == 0)
            return cli_fail(CLI_USAGE, "-N", "the ring needs at least one site");
        c->cfg.n = (size_t)v;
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
        if ((rc = cli_parse_u64("--seeds", optarg, 1u << 20, &c->cfg.seeds)))
            return rc;
        if (c->cfg.seeds == 0)
            return cli_fail(CLI_USAGE, "--seeds", "at least one seed");
        break;
    case 'T':
        if ((rc = cli_parse_u64("--steps", optarg, UINT64_C(1) << 40, &c->cfg.steps)))
            return rc;
        break;
    case OPT_TRACER_S:
        c->cfg.tracers = true;
        break;
    case OPT_THREADS:
        if ((rc = cli_parse_u64("--threads", optarg, 1024, &v)))
            return rc;
        c->threads = (unsigned)v;
        break;
    case OPT_SHARD:
    {
        char why[256];
        if (jam_sweep_parse_shard(optarg, &c->shard, &c->shards, why, sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, "--shard", "%s", why);
        break;
    }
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
    bool random = c->nasch && !jam_nasch_is_rule184(&c->cfg.nasch);
    c->cfg.kind = random ? JAM_SWEEP_RANDOM : c->road ? JAM_SWEEP_ROAD : JAM_SWEEP_RING;
    if (c->warmup_given && !random)
        return cli_fail(CLI_USAGE, "--warmup", "time averages are the random model's; the "
                        "others are measured in their periodic regime");
    if (random && !c->merge && (rc = random_checks(&c->cfg, c->warmup_given)) != CLI_OK)
        return rc;
    if (!c->road && (c->k_given || c->lanes_given))
        return cli_fail(CLI_USAGE, c->k_given ? "-K" : "--lane-change", "rows and lane changes "
                        "need --model road2d");
    if (c->road && c->cfg.tracers)
        return cli_fail(CLI_USAGE, "--tracer", "tracers follow the 1D models");
    if (c->road && !csv && c->cfg.k_count * c->cfg.lane_count > 1)
        return cli_fail(CLI_USAGE, c->output, "a plot shows one K and one lane-change rule; "
                        "the CSV holds several");
    if (c->shard && !csv)
        return cli_fail(CLI_USAGE, "--shard", "a shard is a .csv file, merged with --merge");
    return CLI_OK;
}

/* The grid's points computed (or resumed, or this shard's) into the
 * table.  *writer: this process writes the output (MPI's rank 0). */
static int compute(struct sweep_cmd *c, bool *writer)
{
    if (!c->cfg.n)
        return cli_fail(CLI_USAGE, "-N", "give the ring size");
    if (!c->densities)
        return cli_fail(CLI_USAGE, "--densities", "give the densities as A:B:STEP");
    double first, step;
    size_t count;
    char why[256];
    if (jam_parse_density_steps(c->densities, strlen(c->densities), 1000000, &first, &step,
                                &count, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, "--densities", "%s", why);
    double *rhos = malloc(count * sizeof *rhos);
    if (!rhos)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; i < count; i++)
        rhos[i] = first + (double)i * step;
    c->cfg.rhos = rhos;
    c->cfg.rho_count = count;
    c->cfg.rules.dual = c->cfg.model.dual;
    struct jam_error err;
    enum jam_status st = jam_sweep_table_create(&c->cfg, c->shard, c->shards, &c->table, &err);
    free(rhos);
    c->cfg.rhos = NULL;
    if (st != JAM_OK)
        return table_fail(st, &err);
    return run_points(c->table, c->threads, cli_output_is_file(c->output) ? c->output : NULL,
                      writer);
}

#define SWEEP_FORMATS                                                                   \
    (JAM_FORMAT_BIT(CSV) | JAM_FORMAT_BIT(PNG) | JAM_FORMAT_BIT(PDF) | JAM_FORMAT_BIT(SVG))

/* --merge of an open road's shards, told by their first line. */
static int open_merge(struct sweep_cmd *c, int argc, char **argv, bool *open)
{
    *open = false;
    if (!c->merge || c->first_file >= argc || !jam_sweep_shard_is_open(argv[c->first_file]))
        return CLI_OK;
    *open = true;
    if (c->shard || c->densities || c->cfg.n)
        return cli_fail(CLI_USAGE, "--merge", "takes only the shard files and -o (their "
                        "sweep's options are in them)");
    if (!c->output)
        return cli_fail(CLI_USAGE, "sweep", "give the output with -o FILE.csv (- for stdout)");
    int rc = cli_format_pick("sweep --merge", c->output, c->format_name, SWEEP_FORMATS,
                             JAM_FORMAT_CSV, &c->file_format);
    if (rc != CLI_OK)
        return rc;
    struct jam_error err;
    enum jam_status st = jam_sweep_table_merge((const char *const *)argv + c->first_file,
                                               (size_t)(argc - c->first_file), &c->table, &err);
    if (st != JAM_OK)
        return table_fail(st, &err);
    return write_output(c->table, c->output, c->file_format, &c->figure_style);
}

/* --lattice open: the (alpha, beta) grid of roads from empty. */
static int open_sweep(struct sweep_cmd *c, int argc)
{
    if (!c->open)
        return cli_fail(CLI_USAGE, c->alphas ? "--alpha" : "--beta",
                        "--alpha and --beta are the open road's grid (--lattice open)");
    const char *refused = c->merge                ? "--merge (the shards say what they are)"
                          : c->densities          ? "--densities"
                          : c->road               ? jam_model_kind_name(JAM_MODEL_ROAD2D)
                          : c->cfg.tracers        ? "--tracer"
                          : c->cfg.model.dual     ? "--dual"
                          : c->cfg.model.rule != JAM_RULE_SLOW ? "the speedy model" : NULL;
    if (refused)
        return cli_fail(CLI_USAGE, "--lattice", "the open road's sweep takes no %s", refused);
    if (c->first_file < argc)
        return cli_fail(CLI_USAGE, "sweep", "unexpected argument");
    int rc;
    if (!c->output)
        return cli_fail(CLI_USAGE, "sweep", "give the output with -o FILE.csv (- for stdout)");
    if ((rc = cli_format_pick("sweep --lattice open", c->output, c->format_name,
                              SWEEP_FORMATS, JAM_FORMAT_CSV, &c->file_format)) != CLI_OK)
        return rc;
    struct jam_sweep_config *cfg = &c->cfg;
    if (!c->nasch)
        cfg->nasch = (struct jam_nasch_params){ .vmax = 1, .p = 0, .seed = 1 };
    if (!c->warmup_given)
        cfg->warmup = cfg->steps / 2;
    if (cfg->n < 2)
        return cli_fail(CLI_USAGE, "-N", "give the road's length (at least 2 sites)");
    if (!cfg->steps)
        return cli_fail(CLI_USAGE, "--steps", "the open road's sweep needs --steps T");
    if (cfg->warmup > cfg->steps)
        return cli_fail(CLI_USAGE, "--warmup", "T0 is past the last step T");
    if (!c->alphas || !c->betas)
        return cli_fail(CLI_USAGE, c->alphas ? "--beta" : "--alpha",
                        "give the grid as --alpha A:B:STEP --beta A:B:STEP");
    if (c->shard && c->file_format != JAM_FORMAT_CSV)
        return cli_fail(CLI_USAGE, "--shard", "a shard is a .csv file, merged with --merge");
    double first[2], step[2];
    size_t count[2];
    const char *text[2] = { c->alphas, c->betas };
    for (int k = 0; k < 2; k++) {
        char why[256];
        if (jam_parse_rates(text[k], strlen(text[k]), 100000, &first[k], &step[k], &count[k],
                            why, sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, k ? "--beta" : "--alpha", "%s", why);
    }
    double *rates = malloc((count[0] + count[1]) * sizeof *rates);
    if (!rates)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; i < count[0] + count[1]; i++)
        rates[i] = i < count[0] ? first[0] + (double)i * step[0]
                                : first[1] + (double)(i - count[0]) * step[1];
    cfg->kind = JAM_SWEEP_OPEN;
    cfg->alphas = rates;
    cfg->alpha_count = count[0];
    cfg->betas = rates + count[0];
    cfg->beta_count = count[1];
    struct jam_error err;
    enum jam_status st = jam_sweep_table_create(cfg, c->shard, c->shards, &c->table, &err);
    free(rates);
    if (st != JAM_OK)
        return table_fail(st, &err);
    jam_sweep_table_set_rate_steps(c->table, step[0], step[1]);
    bool writer = true;
    rc = run_points(c->table, c->threads, NULL, &writer);
    if (rc == CLI_OK && writer)
        rc = write_output(c->table, c->output, c->file_format, &c->figure_style);
    return rc;
}

static int sweep(struct sweep_cmd *c, int argc, char **argv)
{
    int rc;
    bool open;
    if (c->open || c->alphas || c->betas)
        return open_sweep(c, argc);
    if ((rc = open_merge(c, argc, argv, &open)) != CLI_OK || open)
        return rc;
    if ((rc = check_options(c, argc, argv)) != CLI_OK)
        return rc;
    bool writer = true;
    if (c->merge) {
        if (c->shard || c->densities || c->cfg.n)
            return cli_fail(CLI_USAGE, "--merge", "takes only the shard files and -o (their "
                            "sweep's options are in them)");
        struct jam_error err;
        enum jam_status st = jam_sweep_table_merge((const char *const *)argv + c->first_file,
                                                   (size_t)(argc - c->first_file), &c->table,
                                                   &err);
        if (st != JAM_OK)
            return table_fail(st, &err);
    } else if ((rc = compute(c, &writer)) != CLI_OK || !writer) {
        return rc;
    }
    rc = write_output(c->table, c->output, c->file_format, &c->figure_style);
    jam_sweep_table_close_partial(c->table, rc == CLI_OK);
    return rc;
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
    struct sweep_cmd c = { 0 };
    jam_sweep_config_defaults(&c.cfg);
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:K:T:o:", longopts, NULL)) != -1)
        if ((rc = parse_option(&c, opt, argv)) != CLI_OK)
            return rc == CMD_HELP ? CLI_OK : rc;
    c.first_file = optind;
    rc = sweep(&c, argc, argv);
    jam_sweep_table_destroy(c.table);
    return rc;
}
