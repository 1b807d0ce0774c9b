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
    "usage: jamscope plot fundamental|tracer|variational|transient|hysteresis|profile\n"
    "                     [OPTIONS] -o FILE\n\n"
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
    "               ramp (default N = 200, --steps 200 N, the second half)\n\n"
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
    CLI_FIGURE_HELP
    "  --from FILE.csv    fundamental, tracer: plot a sweep's CSV again (merged\n"
    "                     shards too; one road variant), instead of sweeping\n"
    "  -o, --output FILE  .png, .pdf or .svg (required; - for stdout)\n"
    "  --format FMT       png, pdf or svg, for a FILE whose name says none\n"
    "  -h, --help         this text\n";

enum { OPT_SEEDS_P = 6000, OPT_DENSITY_P, OPT_THREADS_P, OPT_FORMAT_P, OPT_MODEL_P, OPT_VMAX_P,
       OPT_P_P, OPT_P0_P, OPT_FROM_P };


#if JAM_HAS_CAIRO

/* Column `name` of a CSV header split at commas, or -1. */
static int column(char *const *cols, int count, const char *name)
{
    for (int i = 0; i < count; i++)
        if (strcmp(cols[i], name) == 0)
            return i;
    return -1;
}

static int split(char *line, char **cols, int max)
{
    int n = 0;
    line[strcspn(line, "\r\n")] = '\0';
    for (char *p = line; n < max;) {
        cols[n++] = p;
        p = strchr(p, ',');
        if (!p)
            break;
        *p++ = '\0';
    }
    return n;
}

/* A CSV field as a number: all of it, finite; an empty one is a value the
 * sweep did not measure (0 in the means, as the sweep's own plot has it). */
static bool csv_number(const char *text, double *out)
{
    char *end;
    if (!text[0]) {
        *out = 0;
        return true;
    }
    *out = strtod(text, &end);
    return !*end && isfinite(*out);
}

/* Longer than any row a sweep writes: not a sweep's CSV. */
#define CSV_LINE_MAX 4096

/* A line of at most CSV_LINE_MAX bytes into buf (CSV_LINE_MAX + 2): its
 * length, -1 at the end, or -2 for one too long or holding a NUL byte
 * (read no further: a stream without newlines never fills memory). */
static long csv_line(FILE *fp, char *buf)
{
    if (!fgets(buf, CSV_LINE_MAX + 2, fp))
        return -1;
    size_t n = strlen(buf);
    bool whole = n > 0 && buf[n - 1] == '\n';
    /* Without its newline it is the file's last line, unless the buffer
     * filled or a NUL byte cut it short. */
    if (n > CSV_LINE_MAX || (!whole && !feof(fp)))
        return -2;
    return (long)n;
}

/* A sweep's CSV (a row a point, or a density for the random model; merged
 * shards too) as the figure's data: per density, the mean velocity and
 * flow, or the mean |speed| of the two tracers. */
static int figure_from_csv(const char *path, bool tracer, jam_figure **fig)
{
    FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
    if (!fp)
        return cli_fail(CLI_USAGE, path, "cannot read it: %s", strerror(errno));
    char line[CSV_LINE_MAX + 2], *cols[64], first_variant[64] = "";
    size_t rows = 0, room = 0;
    int rc = CLI_OK, ci[6] = { -1, -1, -1, -1, -1, -1 }; /* rho, v, fw, bw, K, lanes */
    double *rho = NULL, *v = NULL, *fw = NULL, *bw = NULL;
    size_t *count = NULL;
    long got = csv_line(fp, line);
    if (got == -1) {
        rc = cli_fail(CLI_USAGE, path, "empty: not a sweep's CSV");
        goto done;
    }
    if (got < 0) {
        rc = cli_fail(CLI_USAGE, path, "line 1: not a sweep's CSV header");
        goto done;
    }
    int nc = split(line, cols, 64);
    static const char *const names[6] = { "rho", "velocity", "tracer_forward",
                                          "tracer_backward", "K", "lane_change" };
    for (int i = 0; i < 6; i++)
        ci[i] = column(cols, nc, names[i]);
    if (ci[0] < 0 && (ci[0] = column(cols, nc, "density")) < 0)
        ci[0] = -1;
    if (ci[0] < 0 || ci[1] < 0) {
        rc = cli_fail(CLI_USAGE, path, "not a sweep's CSV: no rho and velocity columns");
        goto done;
    }
    const bool random = column(cols, nc, "seeds") >= 0;
    if (tracer && (ci[2] < 0 || ci[3] < 0)) {
        rc = cli_fail(CLI_USAGE, path, "no tracer columns: sweep with --tracer for this plot");
        goto done;
    }
    for (unsigned long lineno = 2; (got = csv_line(fp, line)) != -1; lineno++) {
        if (got < 0) {
            rc = cli_fail(CLI_USAGE, path, "line %lu: not a row of a sweep's CSV (too long, "
                          "or not text)", lineno);
            goto done;
        }
        if (!line[0] || line[0] == '\n' || line[0] == '#')
            continue;
        int n = split(line, cols, 64);
        int need = ci[0] > ci[1] ? ci[0] : ci[1];
        for (int i = 2; i < 6; i++)
            need = ci[i] > need ? ci[i] : need;
        double r = NAN;
        if (n <= need || !cols[ci[0]][0] || !csv_number(cols[ci[0]], &r) || !(r >= 0 && r <= 1)) {
            rc = cli_fail(CLI_USAGE, path, "line %lu: not a row of this sweep", lineno);
            goto done;
        }
        /* One road variant a plot: the first K and lane-change rule. */
        if (ci[4] >= 0) {
            char variant[64];
            snprintf(variant, sizeof variant, "%s,%s", cols[ci[4]],
                     ci[5] >= 0 ? cols[ci[5]] : "");
            if (!first_variant[0])
                snprintf(first_variant, sizeof first_variant, "%s", variant);
            else if (strcmp(variant, first_variant) != 0) {
                rc = cli_fail(CLI_USAGE, path, "a plot shows one K and lane-change rule; this "
                              "CSV holds several (sweep one variant)");
                goto done;
            }
        }
        if (!rows || rho[rows - 1] != r) {
            if (rows == room) {
                room = room ? 2 * room : 64;
                double *g[4] = { realloc(rho, room * sizeof *rho), NULL, NULL, NULL };
                if (g[0])
                    rho = g[0];
                g[1] = realloc(v, room * sizeof *v);
                if (g[1])
                    v = g[1];
                g[2] = realloc(fw, room * sizeof *fw);
                if (g[2])
                    fw = g[2];
                g[3] = realloc(bw, room * sizeof *bw);
                if (g[3])
                    bw = g[3];
                size_t *c = realloc(count, room * sizeof *count);
                if (c)
                    count = c;
                if (!g[0] || !g[1] || !g[2] || !g[3] || !c) {
                    rc = cli_fail(CLI_FAILED, "plot", "out of memory");
                    goto done;
                }
            }
            rho[rows] = r;
            v[rows] = fw[rows] = bw[rows] = 0;
            count[rows++] = 0;
        }
        size_t k = rows - 1;
        double vel, f = 0, b = 0;
        if (!csv_number(cols[ci[1]], &vel) || vel < 0 ||
            (tracer && (!csv_number(cols[ci[2]], &f) || !csv_number(cols[ci[3]], &b)))) {
            rc = cli_fail(CLI_USAGE, path, "line %lu: a velocity or tracer speed that is not a "
                          "finite number", lineno);
            goto done;
        }
        v[k] += vel;
        if (tracer) {
            fw[k] += fabs(f);
            bw[k] += fabs(b);
        }
        count[k]++;
    }
    if (!rows) {
        rc = cli_fail(CLI_USAGE, path, "no rows");
        goto done;
    }
    for (size_t k = 0; k < rows; k++) {
        double mean = (tracer ? fw[k] : v[k]) / (double)count[k];
        fw[k] = tracer ? bw[k] / (double)count[k] : v[k] / (double)count[k] * rho[k];
        v[k] = mean;
    }
    char why[200];
    enum jam_status st = jam_figure_from_points(tracer ? JAM_FIGURE_TRACER
                                                       : JAM_FIGURE_FUNDAMENTAL,
                                                random, rows, rho, v, fw, fig, why, sizeof why);
    if (st != JAM_OK)
        rc = cli_fail(CLI_FAILED, "plot", "%s", why);
done:
    if (fp != stdin)
        fclose(fp);
    free(rho);
    free(v);
    free(fw);
    free(bw);
    free(count);
    return rc;
}

#endif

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
        CLI_FIGURE_LONG_OPTIONS,
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct jam_figure_style style = { 0 };
    const char *from = NULL;
    uint64_t n = 0, v;
    struct jam_figure_config cfg;
    jam_figure_config_defaults(&cfg);
    unsigned random_given = 0;
    unsigned threads = 0;
    const char *output = NULL, *format_name = NULL;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:o:T:", longopts, NULL)) != -1) {
        switch (opt) {
        case OPT_FROM_P:
            from = optarg;
            break;
        case OPT_MODEL_P: {
            enum jam_model_kind kind;
            if (jam_model_kind_from_name(optarg, &kind) != JAM_OK ||
                (kind != JAM_MODEL_SLOW && kind != JAM_MODEL_NASCH))
                return cli_fail(CLI_USAGE, "--model", "the plots are of the %s model "
                                "(default) or %s, not '%s'", jam_model_kind_name(JAM_MODEL_SLOW),
                                jam_model_kind_name(JAM_MODEL_NASCH), optarg);
            cfg.random = kind == JAM_MODEL_NASCH;
            break;
        }
        case OPT_VMAX_P:
            if ((rc = cli_parse_vmax(optarg, &cfg.nasch.vmax)))
                return rc;
            random_given |= 1;
            break;
        case OPT_P_P:
        case OPT_P0_P:
            if ((rc = parse_ps(opt == OPT_P_P, optarg, &cfg)) != CLI_OK)
                return rc;
            random_given |= opt == OPT_P_P ? 2 : 4;
            break;
        case 'T':
            if ((rc = cli_parse_u64("--steps", optarg, UINT64_C(1) << 40, &cfg.steps)))
                return rc;
            if (!cfg.steps)
                return cli_fail(CLI_USAGE, "--steps", "at least one step");
            random_given |= 8;
            break;
        case 'h':
            cli_help(help);
            return CLI_OK;
        case 'N':
            if ((rc = cli_parse_u64("-N", optarg, 1u << 24, &n)))
                return rc;
            if (n < 4)
                return cli_fail(CLI_USAGE, "-N", "at least 4 sites");
            break;
        case OPT_SEEDS_P:
            if ((rc = cli_parse_u64("--seeds", optarg, 1000, &cfg.seeds)))
                return rc;
            if (!cfg.seeds)
                return cli_fail(CLI_USAGE, "--seeds", "at least one seed");
            break;
        case OPT_DENSITY_P:
            if ((rc = parse_density(optarg, &cfg.rho)) != CLI_OK)
                return rc;
            break;
        case OPT_THREADS_P:
            if ((rc = cli_parse_u64("--threads", optarg, 1024, &v)))
                return rc;
            threads = (unsigned)v;
            break;
        case 'o':
            output = optarg;
            break;
        case OPT_FORMAT_P:
            format_name = optarg;
            break;
        default:
            if ((rc = cli_figure_option(opt, optarg, &style)) >= 0) {
                if (rc != CLI_OK)
                    return rc;
                break;
            }
            return cli_bad_option("plot", opt, argv);
        }
    }
    if (optind >= argc)
        return cli_fail(CLI_USAGE, "plot", "name the plot: fundamental, tracer, variational, "
                        "transient, hysteresis or profile");
    const char *name = argv[optind];
    if (jam_figure_kind_from_name(name, &cfg.kind) != JAM_OK)
        return cli_fail(CLI_USAGE, "plot", "unknown plot '%s' (expected fundamental, tracer, "
                        "variational, transient, hysteresis or profile)", name);
    if (optind + 1 < argc)
        return cli_fail(CLI_USAGE, "plot", "unexpected argument '%s'", argv[optind + 1]);
    cfg.n = (size_t)n;
    /* Slow-to-start's, whatever --model says. */
    cfg.random = cfg.random || cfg.kind == JAM_FIGURE_HYSTERESIS;
    if (cfg.kind == JAM_FIGURE_PROFILE && !cfg.random)
        random_given &= ~8; /* the open road's steps, whatever the model */
    if (random_given && !cfg.random)
        return cli_fail(CLI_USAGE, "--model", "--vmax, --p, --p0 and --steps are the random "
                        "model's (--model nasch)");
    if (cfg.random && cfg.kind != JAM_FIGURE_FUNDAMENTAL && cfg.kind != JAM_FIGURE_TRACER &&
        cfg.kind != JAM_FIGURE_HYSTERESIS && cfg.kind != JAM_FIGURE_PROFILE)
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
    if (from && cfg.kind != JAM_FIGURE_FUNDAMENTAL && cfg.kind != JAM_FIGURE_TRACER)
        return cli_fail(CLI_USAGE, "--from", "a sweep's CSV makes the fundamental or the tracer "
                        "plot, not %s", name);
#if !JAM_HAS_CAIRO
    (void)threads;
    return cli_fail(CLI_FAILED, "plot", "this jamscope was built without cairo");
#else
    jam_figure *fig = NULL;
    if (from) {
        rc = figure_from_csv(from, cfg.kind == JAM_FIGURE_TRACER, &fig);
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
