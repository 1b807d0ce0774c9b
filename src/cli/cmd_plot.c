/*
 * jamscope plot NAME: the plots the paper implies, one command each, with
 * settings a lecturer need not know:
 *   fundamental  v(rho) with min(1, 1/rho - 1), and the flow q = rho v with
 *                min(rho, 1 - rho) (Fig. av-speed-den)
 *   tracer       forward and backward tracer speed |v| against density with
 *                the theory (Theorem tr-th): where going against the flow wins
 *   variational  v(t) for many configurations of one density, never
 *                decreasing, reaching min(1, 1/rho - 1) by t = min(m, N-m)
 *   transient    the transient against m, with the bound min(m, N-m)
 */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"
#include "sweep.h"

static const char help[] =
    "usage: jamscope plot fundamental|tracer|variational|transient [OPTIONS] -o FILE\n\n"
    "  fundamental  velocity and flow against density, with the paper's curves\n"
    "  tracer       forward and backward tracer speed against density\n"
    "  variational  v(t) of many configurations of one density\n"
    "  transient    the transient against the number of particles m\n\n"
    "  -N, --sites N      ring size (default 1000; variational 400, transient 60)\n"
    "  --seeds S          configurations per density (default 5)\n"
    "  --density R        variational: the density (default 0.4)\n"
    "  --threads J        worker threads (default: all cores)\n"
    "  -o, --output FILE  .png, .pdf or .svg (required; - for stdout)\n"
    "  --format FMT       png, pdf or svg, for a FILE whose name says none\n"
    "  -h, --help         this text\n";

enum { OPT_SEEDS_P = 6000, OPT_DENSITY_P, OPT_THREADS_P, OPT_FORMAT_P };

#if JAM_HAS_CAIRO

struct arrays {
    double *p[8];
};

static double *take(struct arrays *a, size_t count)
{
    for (int i = 0; i < 8; i++)
        if (!a->p[i])
            return a->p[i] = calloc(count ? count : 1, sizeof(double));
    return NULL;
}

static void drop(struct arrays *a)
{
    for (int i = 0; i < 8; i++)
        free(a->p[i]);
}

/* Mean over the seeds of f(result) for each density. */
static void means(const struct sweep *sw, double *out, int what)
{
    for (size_t d = 0; d < sw->rho_count; d++) {
        out[d] = 0;
        for (uint64_t s = 0; s < sw->seeds; s++) {
            const struct jam_sweep_result *r = &sw->results[d * sw->seeds + s];
            double v = what == 0 ? sweep_velocity(r)
                       : what == 1 ? fabs((double)r->fw_num / (double)r->fw_den)
                                   : fabs((double)r->bw_num / (double)r->bw_den);
            out[d] += v / (double)sw->seeds;
        }
    }
}

static int sweep_plot(const char *name, size_t n, uint64_t seeds, unsigned threads,
                      struct jam_plot *plot, struct jam_plot_series *series, struct arrays *a,
                      struct sweep *sw)
{
    bool tracer = strcmp(name, "tracer") == 0;
    *sw = (struct sweep){ .model = { JAM_RULE_SLOW, false }, .n = n, .seeds = seeds,
                          .tracers = tracer, .threads = threads };
    int rc = sweep_parse_densities(sw, tracer ? "0.05:0.95:0.025" : "0.02:0.98:0.02");
    if (rc == CLI_OK)
        rc = sweep_run(sw);
    if (rc != CLI_OK)
        return rc;
    size_t nr = sw->rho_count, cn = 300;
    double *cx = take(a, cn), *m1 = take(a, nr), *m2 = take(a, nr), *c1 = take(a, cn),
           *c2 = take(a, cn);
    if (!cx || !m1 || !m2 || !c1 || !c2)
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    for (size_t i = 0; i < cn; i++)
        cx[i] = 0.02 + 0.96 * (double)i / (double)(cn - 1);
    if (!tracer) {
        means(sw, m1, 0);
        for (size_t d = 0; d < nr; d++)
            m2[d] = m1[d] * sw->rhos[d];
        for (size_t i = 0; i < cn; i++) {
            c1[i] = sweep_theory(&sw->model, cx[i]);
            c2[i] = cx[i] < 0.5 ? cx[i] : 1 - cx[i];
        }
        series[0] = (struct jam_plot_series){ "measured", JAM_SERIES_POINTS, nr, sw->rhos, m1,
                                              NULL, NULL, 1, false };
        series[1] = (struct jam_plot_series){ "min(1, 1/rho - 1)", JAM_SERIES_LINE, cn, cx, c1,
                                              NULL, NULL, 0, true };
        series[2] = (struct jam_plot_series){ "measured", JAM_SERIES_POINTS, nr, sw->rhos, m2,
                                              NULL, NULL, 2, false };
        series[3] = (struct jam_plot_series){ "min(rho, 1 - rho)", JAM_SERIES_LINE, cn, cx, c2,
                                              NULL, NULL, 0, true };
        plot->title = "The fundamental diagram (slow particles)";
        plot->panels[0] = (struct jam_plot_panel){ "velocity v", 0, 1.1, series, 2, false, true };
        plot->panels[1] = (struct jam_plot_panel){ "flow q = rho v", 0, 0.55, series + 2, 2,
                                                   false, false };
        plot->panel_count = 2;
    } else {
        means(sw, m1, 1);
        means(sw, m2, 2);
        for (size_t i = 0; i < cn; i++) {
            c1[i] = cx[i] <= 0.5 ? 1 : NAN; /* the paper says nothing above 1/2 */
            c2[i] = 1 / cx[i] - 1 > 1 ? 1 / cx[i] - 1 : 1;
        }
        series[0] = (struct jam_plot_series){ "with the flow", JAM_SERIES_POINTS, nr, sw->rhos,
                                              m1, NULL, NULL, 1, false };
        series[1] = (struct jam_plot_series){ "against the flow", JAM_SERIES_POINTS, nr,
                                              sw->rhos, m2, NULL, NULL, 4, false };
        series[2] = (struct jam_plot_series){ "theory: 1 and max(1, 1/rho - 1)", JAM_SERIES_LINE,
                                              cn, cx, c1, NULL, NULL, 0, true };
        series[3] = (struct jam_plot_series){ NULL, JAM_SERIES_LINE, cn, cx, c2, NULL, NULL, 0,
                                              true };
        plot->title = "Why it is worth to go against the flow";
        plot->panels[0] = (struct jam_plot_panel){ "tracer speed |v|", 0, 5, series, 4, false,
                                                   false };
        plot->panel_count = 1;
    }
    plot->xlabel = "density rho";
    plot->xmin = 0;
    plot->xmax = 1;
    return CLI_OK;
}

/* v(t) for `seeds` configurations of density rho, and the limit. */
static int variational_plot(size_t n, uint64_t seeds, double rho, struct jam_plot *plot,
                            struct jam_plot_series *series, size_t max_series, struct arrays *a,
                            double **store)
{
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    uint64_t m = (uint64_t)floor(rho * (double)n + 0.5);
    uint64_t horizon = (m < n - m ? m : n - m) + 10;
    double *t = take(a, horizon + 1), *lim = take(a, horizon + 1);
    if (!t || !lim)
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    size_t count = seeds < max_series - 1 ? (size_t)seeds : max_series - 1;
    *store = calloc(count * (horizon + 1), sizeof(double));
    jam_ring *x = jam_ring_new(n), *y = jam_ring_new(n);
    if (!*store || !x || !y) {
        jam_ring_destroy(x);
        jam_ring_destroy(y);
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    }
    for (uint64_t s = 0; s < count; s++) {
        struct jam_init_spec spec = { .kind = JAM_INIT_RANDOM_M, .m = m, .seed = s + 1 };
        jam_init_fill(&spec, x);
        double *v = *store + s * (horizon + 1);
        for (uint64_t k = 0; k <= horizon; k++) {
            struct jam_observables o;
            jam_observe(&slow, x, &o);
            v[k] = jam_observables_velocity(&o);
            jam_model_step(&slow, x, y);
            jam_ring_copy(x, y);
        }
        series[s] = (struct jam_plot_series){ s ? NULL : "v(t), one line per configuration",
                                              JAM_SERIES_LINE, horizon + 1, t, v, NULL, NULL,
                                              1 + (unsigned)(s % 5), false };
    }
    for (uint64_t k = 0; k <= horizon; k++) {
        t[k] = (double)k;
        lim[k] = sweep_theory(&slow, (double)m / (double)n);
    }
    series[count] = (struct jam_plot_series){ "min(1, N/m - 1)", JAM_SERIES_LINE, horizon + 1, t,
                                              lim, NULL, NULL, 0, true };
    jam_ring_destroy(x);
    jam_ring_destroy(y);
    static char title[96];
    snprintf(title, sizeof title, "The variational principle: N = %zu, m = %llu", n,
             (unsigned long long)m);
    plot->title = title;
    plot->xlabel = "time t";
    plot->xmin = 0;
    plot->xmax = (double)horizon;
    plot->panels[0] = (struct jam_plot_panel){ "velocity v(t)", 0, 1.05, series, count + 1,
                                               false, true };
    plot->panel_count = 1;
    return CLI_OK;
}

/* The longest transient over the seeds for every m, with the bound. */
static int transient_plot(size_t n, uint64_t seeds, unsigned threads, struct jam_plot *plot,
                          struct jam_plot_series *series, struct arrays *a, struct sweep *sw)
{
    *sw = (struct sweep){ .model = { JAM_RULE_SLOW, false }, .n = n, .seeds = seeds,
                          .threads = threads };
    char spec[64];
    snprintf(spec, sizeof spec, "0:1:%.17g", 1.0 / (double)n);
    int rc = sweep_parse_densities(sw, spec);
    if (rc == CLI_OK)
        rc = sweep_run(sw);
    if (rc != CLI_OK)
        return rc;
    size_t nr = sw->rho_count;
    double *mx = take(a, nr), *tr = take(a, nr), *bound = take(a, nr), *one = take(a, nr),
           *jam = take(a, nr);
    jam_ring *ring = jam_ring_new(n);
    if (!mx || !tr || !bound || !one || !jam || !ring) {
        jam_ring_destroy(ring);
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    }
    for (size_t d = 0; d < nr; d++) {
        uint64_t m = sw->results[d * sw->seeds].m, longest = 0;
        for (uint64_t s = 0; s < sw->seeds; s++)
            if (sw->results[d * sw->seeds + s].transient > longest)
                longest = sw->results[d * sw->seeds + s].transient;
        mx[d] = (double)m;
        tr[d] = (double)longest;
        bound[d] = (double)(m < n - m ? m : n - m);
        one[d] = bound[d] > 0 ? bound[d] - 1 : 0;
        /* One cluster of m, the configuration the paper says is slowest. */
        struct jam_init_spec cluster = { .kind = JAM_INIT_JAM, .m = m };
        uint64_t mu = 0, p;
        jam_init_fill(&cluster, ring);
        jam_cycle_find(&sw->model, ring, 16 * (uint64_t)n + 1024, &mu, &p);
        jam[d] = (double)mu;
    }
    jam_ring_destroy(ring);
    series[0] = (struct jam_plot_series){ "longest transient found", JAM_SERIES_POINTS, nr, mx,
                                          tr, NULL, NULL, 1, false };
    series[1] = (struct jam_plot_series){ "bound min(m, N-m)", JAM_SERIES_LINE, nr, mx, bound,
                                          NULL, NULL, 0, true };
    series[2] = (struct jam_plot_series){ "min(m, N-m) - 1", JAM_SERIES_LINE, nr,
                                          mx, one, NULL, NULL, 4, false };
    series[3] = (struct jam_plot_series){ "one cluster (jam:m=M)", JAM_SERIES_POINTS, nr, mx,
                                          jam, NULL, NULL, 2, false };
    static char title[64];
    snprintf(title, sizeof title, "Transients on a ring of N = %zu", n);
    plot->title = title;
    plot->xlabel = "particles m";
    plot->xmin = 0;
    plot->xmax = (double)n;
    plot->panels[0] = (struct jam_plot_panel){ "transient (steps)", 0, (double)n * 0.75,
                                               series, 4, false, false };
    plot->panel_count = 1;
    return CLI_OK;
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
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    uint64_t n = 0, seeds = 5, v;
    double rho = 0.4;
    unsigned threads = 0;
    const char *output = NULL, *format_name = NULL;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:o:", longopts, NULL)) != -1) {
        switch (opt) {
        case 'h':
            fputs(help, stdout);
            return CLI_OK;
        case 'N':
            if ((rc = cli_parse_u64("-N", optarg, 1u << 24, &n)))
                return rc;
            if (n < 4)
                return cli_fail(CLI_USAGE, "-N", "at least 4 sites");
            break;
        case OPT_SEEDS_P:
            if ((rc = cli_parse_u64("--seeds", optarg, 1000, &seeds)))
                return rc;
            if (!seeds)
                return cli_fail(CLI_USAGE, "--seeds", "at least one seed");
            break;
        case OPT_DENSITY_P: {
            char why[256];
            if (jam_parse_density(optarg, strlen(optarg), 0, &rho, why, sizeof why) != JAM_OK)
                return cli_fail(CLI_USAGE, "--density", "%s", why);
            if (!(rho > 0 && rho < 1))
                return cli_fail(CLI_USAGE, "--density", "'%s': the plot needs a density "
                                "strictly between 0 and 1", optarg);
            break;
        }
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
            return cli_bad_option("plot", opt, argv);
        }
    }
    if (optind >= argc)
        return cli_fail(CLI_USAGE, "plot", "name the plot: fundamental, tracer, variational "
                        "or transient");
    const char *name = argv[optind];
    if (strcmp(name, "fundamental") && strcmp(name, "tracer") && strcmp(name, "variational") &&
        strcmp(name, "transient"))
        return cli_fail(CLI_USAGE, "plot", "unknown plot '%s' (expected fundamental, tracer, "
                        "variational or transient)", name);
    if (optind + 1 < argc)
        return cli_fail(CLI_USAGE, "plot", "unexpected argument '%s'", argv[optind + 1]);
    if (!output)
        return cli_fail(CLI_USAGE, "plot", "give the output with -o FILE.png|.pdf|.svg (- for "
                        "stdout)");
    enum cli_format file_format;
    if ((rc = cli_format_pick("plot", output, format_name,
                              CLI_FORMAT_BIT(PNG) | CLI_FORMAT_BIT(PDF) | CLI_FORMAT_BIT(SVG),
                              CLI_FORMAT_PNG, &file_format)) != CLI_OK)
        return rc;
#if !JAM_HAS_CAIRO
    (void)rho;
    (void)threads;
    return cli_fail(CLI_FAILED, "plot", "this jamscope was built without cairo");
#else
    enum jam_figure_format format = (enum jam_figure_format)cli_figure_format(file_format);
    struct jam_plot plot = { 0 };
    struct jam_plot_series series[16];
    struct arrays a = { { 0 } };
    struct sweep sw = { 0 };
    double *store = NULL;
    if (strcmp(name, "variational") == 0)
        rc = variational_plot(n ? n : 400, seeds < 12 ? seeds + 7 : seeds, rho, &plot, series,
                              16, &a, &store);
    else if (strcmp(name, "transient") == 0)
        rc = transient_plot(n ? n : 60, seeds * 4, threads, &plot, series, &a, &sw);
    else
        rc = sweep_plot(name, n ? n : 1000, seeds, threads, &plot, series, &a, &sw);
    struct cli_output out;
    if (rc == CLI_OK && (rc = cli_output_open(&out, output)) == CLI_OK) {
        char why[200];
        bool ok = jam_plot_write(&plot, format, out.fp, why, sizeof why) == JAM_OK;
        if (!ok)
            cli_fail(CLI_FAILED, output, "%s", why);
        rc = cli_output_close(&out, ok);
        if (!ok)
            rc = CLI_FAILED;
    }
    free(store);
    drop(&a);
    sweep_free(&sw);
    return rc;
#endif
}
