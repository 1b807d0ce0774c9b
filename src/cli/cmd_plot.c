/*
 * jamscope plot NAME: the plots the paper implies, one command each, with
 * settings a lecturer need not know.  The figures are the library's
 * (jam_figure_create, render/figure_data.c); here are the options, and
 * --from's reading of a sweep's CSV back into points.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"
#include "figure_args.h"

static const char help[] =
    "usage: jamscope plot fundamental|tracer|variational|transient|hysteresis|profile|\n"
    "                     phase [OPTIONS] -o FILE\n\n"
    "  fundamental  velocity and flow against density, with the paper's curves\n"
    "  tracer       forward and backward tracer speed against density\n"
    "  variational  v(t) of many configurations of one density\n"
    "  transient    the transient against the number of particles m\n"
    "  hysteresis   nasch: the flow from a homogeneous start and from a jam\n"
    "               (slow-to-start; default V = 5, p = 1/64, p0 = 0.75, the\n"
    "               values of Barlovic et al. 1998)\n"
    "  profile      the open road's density along it: low density (alpha 0.3,\n"
    "               beta 0.7), high density (0.7, 0.3) and the coexistence\n"
    "               line (0.3, 0.3), whose wandering domain wall averages to a\n"
    "               ramp (default N = 200, --steps 200 N, the second half)\n"
    "  phase        the open road's phase diagram over entry and exit rates:\n"
    "               current and bulk density as colour maps with the phase\n"
    "               boundaries; for V = 1 also the exact current (Evans et al.;\n"
    "               de Gier and Nienhuis, 1999) and the residual (default N =\n"
    "               400, --steps 100 N averaged over the second half; three\n"
    "               phases need braking: --model nasch --vmax 1 --p 0.25)\n\n"
    "  -N, --sites N      ring size (default 1000; variational 400, transient 60)\n"
    "  --seeds S          configurations per density (default 5)\n"
    "  --density R        variational: the density (default 0.4)\n"
    "  --threads J        worker threads (default: all cores)\n"
    "  --model nasch      fundamental and tracer for Nagel-Schreckenberg:\n"
    "                     means over the seeds with error bars (1 s.e.), and\n"
    "                     the literature's exact curve where there is one\n"
    "  --vmax V           nasch: the speed limit (default 5)\n"
    "  --p P[,P...]       nasch: braking probabilities, a series each\n"
    "                     (default 0.25)\n"
    "  --p0 P0            nasch: slow-to-start\n"
    "  -T, --steps T      nasch: steps a run (default 4 N), averaged over\n"
    "                     the second half\n"
    "  --alpha A:B:STEP   phase: the entry rates (default 0.05:1:0.05)\n"
    "  --beta A:B:STEP    phase: the exit rates (default 0.05:1:0.05)\n"
    CLI_FIGURE_HELP
    "  --from FILE.csv    fundamental, tracer: plot a sweep's CSV again (merged\n"
    "                     shards too; one road variant), instead of sweeping;\n"
    "                     phase: an open road's (sweep --lattice open)\n"
    "  -o, --output FILE  .png, .pdf or .svg (required; - for stdout)\n"
    "  --format FMT       png, pdf or svg, for a FILE whose name says none\n"
    "  -h, --help         this text\n";

enum { OPT_SEEDS_P = 6000, OPT_DENSITY_P, OPT_THREADS_P, OPT_FORMAT_P, OPT_MODEL_P, OPT_VMAX_P,
       OPT_P_P, OPT_P0_P, OPT_FROM_P, OPT_ALPHA_P, OPT_BETA_P };


/* --density R: the variational plot's, strictly between 0 and 1. */
static int parse_density(const char *arg, double *rho)
{
    char why[256];
    if (jam_parse_density(arg, strlen(arg), 0, rho, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, "--density", "%s", why);
    if (!(*rho > 0 && *rho < 1))
        return cli_fail(CLI_USAGE, "--density", "'%s': the plot needs a density strictly "
                        "between 0 and 1", arg);
    return CLI_OK;
}

/* --p P[,P...] (a series each) or --p0 P0 into the figure's config. */
static int parse_ps(bool p, const char *text, struct jam_figure_config *cfg)
{
    char why[256];
    const char *what = p ? "--p" : "--p0";
    const size_t most = p ? JAM_FIGURE_PS : 1;
    size_t count = 0;
    for (const char *q = text;; count++) {
        size_t len = strcspn(q, ",");
        if (count == most)
            return cli_fail(CLI_USAGE, what, "at most %zu values", most);
        double *to = p ? &cfg->ps[count] : &cfg->nasch.p0;
        if (jam_parse_density(q, len, (size_t)(q - text), to, why, sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, what, "%s", why);
        if (!q[len])
            break;
        q += len + 1;
    }
    if (p)
        cfg->p_count = count + 1;
    else
        cfg->nasch.slow_to_start = true;
    return CLI_OK;
}

/* --alpha or --beta: A:B:STEP or one rate, in (0, 1], into r[0..1000). */
static int parse_rates(bool alpha, const char *text, double *r, struct jam_figure_config *cfg)
{
    const char *what = alpha ? "--alpha" : "--beta";
    double first, step = 0;
    size_t count = 1;
    char why[256];
    if (jam_parse_rates(text, strlen(text), 1000, &first, &step, &count, why, sizeof why) !=
        JAM_OK)
        return cli_fail(CLI_USAGE, what, "%s", why);
    for (size_t i = 0; i < count; i++)
        r[i] = first + (double)i * step;
    if (alpha) {
        cfg->alphas = r;
        cfg->alpha_count = count;
    } else {
        cfg->betas = r;
        cfg->beta_count = count;
    }
    return CLI_OK;
}

#if JAM_HAS_CAIRO
/* The figure drawn into its output. */
static int write_figure(jam_figure *fig, const struct jam_figure_style *style,
                        const char *output, enum jam_format file_format)
{
    struct cli_output out;
    int rc = cli_output_open(&out, output);
    if (rc != CLI_OK)
        return rc;
    char why[200];
    struct jam_plot *plot = jam_figure_plot(fig);
    plot->style = style;
    enum jam_figure_format format = (enum jam_figure_format)cli_figure_format(file_format);
    bool ok = jam_plot_write(plot, format, out.fp, why, sizeof why) == JAM_OK;
    if (!ok)
        cli_fail(CLI_FAILED, output, "%s", why);
    rc = cli_output_close(&out, ok);
    return ok ? rc : CLI_FAILED;
}
#endif

#if JAM_HAS_CAIRO
/* plot --from FILE.csv (- for stdin), read by the library: what is wrong
 * with the file is the user's to mend (2), the rest a failure (1). */
static int plot_from(const char *path, enum jam_figure_kind kind, jam_figure **fig)
{
    FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
    if (!fp)
        return cli_fail(CLI_USAGE, path, "cannot read it: %s", strerror(errno));
    char why[300];
    enum jam_status st = jam_figure_from_csv(fp, kind, fig, why, sizeof why);
    if (fp != stdin)
        fclose(fp);
    if (st == JAM_OK)
        return CLI_OK;
    return st == JAM_EINVAL ? cli_fail(CLI_USAGE, path, "%s", why)
                            : cli_fail(CLI_FAILED, "plot", "%s", why);
}
#endif

/* What plot's options gather. */
struct plot_cmd {
    struct jam_figure_config cfg;
    struct jam_figure_style style;
    double rates[2][1000];
    const char *from, *output, *format_name;
    uint64_t n;
    unsigned random_given, threads;
};

/* --help printed: stop with CLI_OK. */
#define PLOT_HELPED (-1)

/* One option into c: CLI_OK, PLOT_HELPED, or a code printed. */
static int parse_option(struct plot_cmd *c, int opt, char **argv)
{
    uint64_t v;
    int rc;
    switch (opt) {
    case OPT_FROM_P:
        c->from = optarg;
        break;
    case OPT_ALPHA_P:
    case OPT_BETA_P:
        if ((rc = parse_rates(opt == OPT_ALPHA_P, optarg,
                              c->rates[opt == OPT_ALPHA_P ? 0 : 1], &c->cfg)) != CLI_OK)
            return rc;
        break;
    case OPT_MODEL_P: {
        enum jam_model_kind kind;
        if (jam_model_kind_from_name(optarg, &kind) != JAM_OK ||
            (kind != JAM_MODEL_SLOW && kind != JAM_MODEL_NASCH))
            return cli_fail(CLI_USAGE, "--model", "the plots are of the %s model "
                            "(default) or %s, not '%s'", jam_model_kind_name(JAM_MODEL_SLOW),
                            jam_model_kind_name(JAM_MODEL_NASCH), optarg);
        c->cfg.random = kind == JAM_MODEL_NASCH;
        break;
    }
    case OPT_VMAX_P:
        if ((rc = cli_parse_vmax(optarg, &c->cfg.nasch.vmax)))
            return rc;
        c->random_given |= 1;
        break;
    case OPT_P_P:
    case OPT_P0_P:
        if ((rc = parse_ps(opt == OPT_P_P, optarg, &c->cfg)) != CLI_OK)
            return rc;
        c->random_given |= opt == OPT_P_P ? 2 : 4;
        break;
    case 'T':
        if ((rc = cli_parse_u64("--steps", optarg, UINT64_C(1) << 40, &c->cfg.steps)))
            return rc;
        if (!c->cfg.steps)
            return cli_fail(CLI_USAGE, "--steps", "at least one step");
        c->random_given |= 8;
        break;
    case 'h':
        cli_help(help);
        return PLOT_HELPED;
    case 'N':
        if ((rc = cli_parse_u64("-N", optarg, 1u << 24, &c->n)))
            return rc;
        if (c->n < 4)
            return cli_fail(CLI_USAGE, "-N", "at least 4 sites");
        break;
    case OPT_SEEDS_P:
        if ((rc = cli_parse_u64("--seeds", optarg, 1000, &c->cfg.seeds)))
            return rc;
        if (!c->cfg.seeds)
            return cli_fail(CLI_USAGE, "--seeds", "at least one seed");
        break;
    case OPT_DENSITY_P:
        if ((rc = parse_density(optarg, &c->cfg.rho)) != CLI_OK)
            return rc;
        break;
    case OPT_THREADS_P:
        if ((rc = cli_parse_u64("--threads", optarg, 1024, &v)))
            return rc;
        c->threads = (unsigned)v;
        break;
    case 'o':
        c->output = optarg;
        break;
    case OPT_FORMAT_P:
        c->format_name = optarg;
        break;
    default:
        if ((rc = cli_figure_option(opt, optarg, &c->style)) >= 0) {
            if (rc != CLI_OK)
                return rc;
            break;
        }
        return cli_bad_option("plot", opt, argv);
    }
    return CLI_OK;
}

int cmd_plot(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "sites", required_argument, NULL, 'N' },
        { "seeds", required_argument, NULL, OPT_SEEDS_P },
        { "density", required_argument, NULL, OPT_DENSITY_P },
        { "threads", required_argument, NULL, OPT_THREADS_P },
        { "output", required_argument, NULL, 'o' },
        { "format", required_argument, NULL, OPT_FORMAT_P },
        { "model", required_argument, NULL, OPT_MODEL_P },
        { "vmax", required_argument, NULL, OPT_VMAX_P },
        { "p", required_argument, NULL, OPT_P_P },
        { "p0", required_argument, NULL, OPT_P0_P },
        { "steps", required_argument, NULL, 'T' },
        { "from", required_argument, NULL, OPT_FROM_P },
        { "alpha", required_argument, NULL, OPT_ALPHA_P },
        { "beta", required_argument, NULL, OPT_BETA_P },
        CLI_FIGURE_LONG_OPTIONS,
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct plot_cmd pc = { .n = 0 };
    jam_figure_config_defaults(&pc.cfg);
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:o:T:", longopts, NULL)) != -1)
        if ((rc = parse_option(&pc, opt, argv)) != CLI_OK)
            return rc == PLOT_HELPED ? CLI_OK : rc;
    struct jam_figure_config cfg = pc.cfg; /* its rates stay in pc */
    struct jam_figure_style style = pc.style;
    const char *from = pc.from, *output = pc.output, *format_name = pc.format_name;
    unsigned random_given = pc.random_given, threads = pc.threads;
    const uint64_t n = pc.n;
    if (optind >= argc)
        return cli_fail(CLI_USAGE, "plot", "name the plot: fundamental, tracer, variational, "
                        "transient, hysteresis, profile or phase");
    const char *name = argv[optind];
    if (jam_figure_kind_from_name(name, &cfg.kind) != JAM_OK)
        return cli_fail(CLI_USAGE, "plot", "unknown plot '%s' (expected fundamental, tracer, "
                        "variational, transient, hysteresis, profile or phase)", name);
    if (optind + 1 < argc)
        return cli_fail(CLI_USAGE, "plot", "unexpected argument '%s'", argv[optind + 1]);
    cfg.n = (size_t)n;
    /* Slow-to-start's, whatever --model says. */
    cfg.random = cfg.random || cfg.kind == JAM_FIGURE_HYSTERESIS;
    const bool open = cfg.kind == JAM_FIGURE_PROFILE || cfg.kind == JAM_FIGURE_PHASE;
    if (open && !cfg.random)
        random_given &= ~8; /* the open road's steps, whatever the model */
    if (random_given && !cfg.random)
        return cli_fail(CLI_USAGE, "--model", "--vmax, --p, --p0 and --steps are the random "
                        "model's (--model nasch)");
    if (cfg.random && cfg.kind != JAM_FIGURE_FUNDAMENTAL && cfg.kind != JAM_FIGURE_TRACER &&
        cfg.kind != JAM_FIGURE_HYSTERESIS && !open)
        return cli_fail(CLI_USAGE, "--model", "the random model has the fundamental, tracer "
                        "and hysteresis plots; %s is the paper's slow model's", name);
    if (!output)
        return cli_fail(CLI_USAGE, "plot", "give the output with -o FILE.png|.pdf|.svg (- for "
                        "stdout)");
    enum jam_format file_format;
    if ((rc = cli_format_pick("plot", output, format_name,
                              JAM_FORMAT_BIT(PNG) | JAM_FORMAT_BIT(PDF) | JAM_FORMAT_BIT(SVG),
                              JAM_FORMAT_PNG, &file_format)) != CLI_OK)
        return rc;
    if (from && cfg.kind != JAM_FIGURE_FUNDAMENTAL && cfg.kind != JAM_FIGURE_TRACER &&
        cfg.kind != JAM_FIGURE_PHASE)
        return cli_fail(CLI_USAGE, "--from", "a sweep's CSV makes the fundamental, the tracer "
                        "or the phase plot, not %s", name);
    if ((cfg.alpha_count || cfg.beta_count) && (cfg.kind != JAM_FIGURE_PHASE || from))
        return cli_fail(CLI_USAGE, cfg.alpha_count ? "--alpha" : "--beta",
                        "the rates are the phase plot's, when it sweeps (not with --from)");
#if !JAM_HAS_CAIRO
    (void)threads;
    return cli_fail(CLI_FAILED, "plot", "this jamscope was built without cairo");
#else
    jam_figure *fig = NULL;
    if (from) {
        rc = plot_from(from, cfg.kind, &fig);
    } else {
        struct jam_run_options ro;
        jam_run_options_defaults(&ro);
        ro.threads = threads;
        char why[200];
        enum jam_status st = jam_figure_create(&cfg, &ro, &fig, why, sizeof why);
        rc = st == JAM_OK ? CLI_OK
                          : cli_fail(st == JAM_EINVAL ? CLI_USAGE : CLI_FAILED, "plot", "%s",
                                     why);
    }
    if (rc == CLI_OK)
        rc = write_figure(fig, &style, output, file_format);
    jam_figure_destroy(fig);
    return rc;
#endif
}
