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
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"
#include "figure_args.h"
#include "figures.h"
#include "sweep.h"

static const char help[] =
    "usage: jamscope plot fundamental|tracer|variational|transient|hysteresis [OPTIONS]\n"
    "                     -o FILE\n\n"
    "  fundamental  velocity and flow against density, with the paper's curves\n"
    "  tracer       forward and backward tracer speed against density\n"
    "  variational  v(t) of many configurations of one density\n"
    "  transient    the transient against the number of particles m\n"
    "  hysteresis   nasch: the flow from a homogeneous start and from a jam\n"
    "               (slow-to-start; default V = 5, p = 1/64, p0 = 0.75, the\n"
    "               values of Barlovic et al. 1998)\n\n"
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

#define PLOT_PS 6

#if JAM_HAS_CAIRO

/* The figure's arrays, freed with it. */
struct arrays {
    double **p;
};

static double *take(struct arrays *a, size_t count)
{
    for (int i = 0; i < 12; i++)
        if (!a->p[i])
            return a->p[i] = calloc(count ? count : 1, sizeof(double));
    return NULL;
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

/* The fundamental or tracer figure of nr densities: m1 the velocity (or
 * the forward tracer's |speed|), m2 the flow (or the backward one's). */
static int sweep_figure(bool tracer, const struct jam_model *model, const double *rhos,
                        size_t nr, struct jam_plot *plot, struct jam_plot_series *series,
                        struct arrays *a, double *m1, double *m2);
/* Drops a figure's theory (the paper's curves) for a random model's data. */
static void without_theory(struct jam_plot *plot);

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
    size_t nr = sw->rho_count;
    double *m1 = take(a, nr), *m2 = take(a, nr);
    if (!m1 || !m2)
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    means(sw, m1, tracer ? 1 : 0);
    if (tracer)
        means(sw, m2, 2);
    else
        for (size_t d = 0; d < nr; d++)
            m2[d] = m1[d] * sw->rhos[d];
    return sweep_figure(tracer, &sw->model, sw->rhos, nr, plot, series, a, m1, m2);
}

static int sweep_figure(bool tracer, const struct jam_model *model, const double *rhos,
                        size_t nr, struct jam_plot *plot, struct jam_plot_series *series,
                        struct arrays *a, double *m1, double *m2)
{
    const size_t cn = 300;
    double *cx = take(a, cn), *c1 = take(a, cn), *c2 = take(a, cn);
    if (!cx || !c1 || !c2)
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    for (size_t i = 0; i < cn; i++)
        cx[i] = 0.02 + 0.96 * (double)i / (double)(cn - 1);
    if (!tracer) {
        for (size_t i = 0; i < cn; i++) {
            c1[i] = sweep_theory(model, cx[i]);
            c2[i] = cx[i] < 0.5 ? cx[i] : 1 - cx[i];
        }
        series[0] = (struct jam_plot_series){ "measured", JAM_SERIES_POINTS, nr, rhos, m1,
                                              NULL, NULL, 1, false };
        series[1] = (struct jam_plot_series){ "min(1, 1/" SYM_RHO " " SYM_MINUS " 1)", JAM_SERIES_LINE, cn, cx, c1,
                                              NULL, NULL, 0, true };
        series[2] = (struct jam_plot_series){ "measured", JAM_SERIES_POINTS, nr, rhos, m2,
                                              NULL, NULL, 2, false };
        series[3] = (struct jam_plot_series){ "min(" SYM_RHO ", 1 " SYM_MINUS " " SYM_RHO ")", JAM_SERIES_LINE, cn, cx, c2,
                                              NULL, NULL, 0, true };
        plot->title = "The fundamental diagram (slow particles)";
        plot->panels[0] = (struct jam_plot_panel){ "velocity v", 0, 1.1, series, 2, false, true };
        plot->panels[1] = (struct jam_plot_panel){ LABEL_FLOW, 0, 0.55, series + 2, 2,
                                                   false, false };
        plot->panel_count = 2;
    } else {
        /* As Theorem tr-th says: the forward line on (0, 1/2] only, in the
         * forward colour; the backward one in its own; above 1/2 the
         * forward speed depends on X and lies in [1, 2] (a band), with the
         * paper's two N = 8 examples marked. */
        double *band_lo = take(a, cn), *band_hi = take(a, cn), *band_y = take(a, cn);
        if (!band_lo || !band_hi || !band_y)
            return cli_fail(CLI_FAILED, "plot", "out of memory");
        for (size_t i = 0; i < cn; i++) {
            c1[i] = cx[i] <= 0.5 ? 1 : NAN;
            c2[i] = 1 / cx[i] - 1 > 1 ? 1 / cx[i] - 1 : 1;
            band_lo[i] = cx[i] > 0.5 ? 1 : NAN;
            band_hi[i] = cx[i] > 0.5 ? 2 : NAN;
            band_y[i] = NAN;
        }
        /* The band's x from 1/2 exactly. */
        for (size_t i = 0; i < cn; i++)
            if (cx[i] > 0.5) {
                cx[i - (i > 0)] = 0.5;
                band_lo[i - (i > 0)] = 1;
                band_hi[i - (i > 0)] = 2;
                c1[i - (i > 0)] = 1;
                c2[i - (i > 0)] = 1;
                break;
            }
        static const double ex_x[2] = { 0.75, 0.75 }, ex_y[2] = { 1, 5.0 / 3 };
        series[0] = (struct jam_plot_series){ "forward, theory: 1 (" SYM_RHO " " SYM_LE " 1/2)",
                                              JAM_SERIES_LINE, cn, cx, c1, NULL, NULL, 1, true };
        series[1] = (struct jam_plot_series){ "backward, theory: max(1, 1/" SYM_RHO " " SYM_MINUS " 1)",
                                              JAM_SERIES_LINE, cn, cx, c2, NULL, NULL, 2, true };
        series[2] = (struct jam_plot_series){ "forward, " SYM_RHO " > 1/2: depends on X",
                                              JAM_SERIES_BAND, cn, cx, band_y, band_lo, band_hi, 0,
                                              false };
        series[3] = (struct jam_plot_series){ "forward tracer", JAM_SERIES_POINTS,
                                              nr, rhos, m1, NULL, NULL, 1, false };
        series[4] = (struct jam_plot_series){ "backward tracer",
                                              JAM_SERIES_POINTS, nr, rhos, m2, NULL, NULL, 2,
                                              false };
        series[5] = (struct jam_plot_series){ "the paper's N = 8 examples",
                                              JAM_SERIES_POINTS, 2, ex_x, ex_y, NULL, NULL, 3,
                                              false };
        plot->title = "Why it is worth to go against the flow";
        plot->panels[0] = (struct jam_plot_panel){ "tracer speed |v|", 0, 6.5, series, 6,
                                                   false, false };
        plot->panel_count = 1;
    }
    plot->xlabel = LABEL_DENSITY;
    plot->xmin = 0;
    plot->xmax = 1;
    return CLI_OK;
}

/* Slow-to-start's two branches: the flow against density from the
 * homogeneous state (cars evenly spaced) and from one jam. */
static int hysteresis_plot(size_t n, uint64_t seeds, unsigned threads,
                           const struct jam_nasch_params *base, double p, uint64_t steps,
                           struct jam_plot *plot, struct jam_plot_series *series,
                           double **store, struct sweep *sws)
{
    static const enum jam_start starts[2] = { JAM_START_REGULAR, JAM_START_JAM };
    static const char *const labels[2] = { "from the homogeneous state", "from a jam" };
    static char title[96];
    int rc = CLI_OK;
    for (int j = 0; j < 2 && rc == CLI_OK; j++) {
        struct sweep *sw = &sws[j];
        *sw = (struct sweep){ .model = { JAM_RULE_SLOW, false }, .n = n, .seeds = seeds,
                              .threads = threads, .random = true, .nasch = *base,
                              .steps = steps, .warmup = steps / 2, .start = starts[j] };
        sw->nasch.p = p;
        /* The homogeneous state: evenly spaced cars in free flow. */
        sw->nasch.start_moving = starts[j] == JAM_START_REGULAR;
        rc = sweep_parse_densities(sw, "0.02:0.4:0.02");
        if (rc == CLI_OK)
            rc = sweep_run(sw);
    }
    if (rc != CLI_OK)
        return rc;
    size_t nr = sws[0].rho_count;
    double *all = calloc(6 * nr, sizeof *all);
    if (!all)
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    *store = all;
    for (int j = 0; j < 2; j++) {
        double *y = all + 3 * nr * (size_t)j, *lo = y + nr, *hi = lo + nr;
        for (size_t d = 0; d < nr; d++) {
            struct sweep_mean mn;
            sweep_random_mean(&sws[j], d, &mn);
            y[d] = mn.flow;
            lo[d] = mn.flow - mn.flow_se;
            hi[d] = mn.flow + mn.flow_se;
        }
        series[j] = (struct jam_plot_series){ labels[j], JAM_SERIES_ERRORBARS, nr, sws[j].rhos,
                                              y, lo, hi, j ? 4u : 1u, false };
    }
    snprintf(title, sizeof title, "Slow-to-start: V = %u, p = %.3g, p0 = %.3g", base->vmax, p,
             base->p0);
    plot->title = title;
    plot->xlabel = LABEL_DENSITY;
    plot->xmin = 0;
    plot->xmax = 0.42;
    /* Room above the free-flow branch for the legend. */
    double top = 0;
    for (size_t i = 0; i < 6 * nr; i++)
        top = all[i] > top ? all[i] : top;
    plot->panels[0] = (struct jam_plot_panel){ LABEL_FLOW, 0, top * 1.3, series, 2, false,
                                               false };
    plot->panel_count = 1;
    return CLI_OK;
}

/* The random model's fundamental diagram (a velocity and a flow series
 * for each p) or its tracers (with and against the flow, for the first p),
 * each point the mean over the seeds with its standard error. */
static int random_plot(const char *name, size_t n, uint64_t seeds, unsigned threads,
                       const struct jam_nasch_params *base, const double *ps, size_t pc,
                       uint64_t steps, struct jam_plot *plot, struct jam_plot_series *series,
                       double **store, struct sweep *sws)
{
    bool tracer = strcmp(name, "tracer") == 0, hysteresis = strcmp(name, "hysteresis") == 0;
    if (tracer)
        pc = 1;
    if (hysteresis)
        return hysteresis_plot(n, seeds, threads, base, ps[0], steps, plot, series, store, sws);
    size_t cn = 300;
    int rc = CLI_OK;
    static char labels[PLOT_PS][2][48], title[96];
    size_t k = 0, nr = 0;
    /* Every array the series point at, in one block. */
    for (size_t j = 0; j < pc && rc == CLI_OK; j++) {
        struct sweep *sw = &sws[j];
        *sw = (struct sweep){ .model = { JAM_RULE_SLOW, false }, .n = n, .seeds = seeds,
                              .tracers = tracer, .threads = threads, .random = true,
                              .nasch = *base, .steps = steps, .warmup = steps / 2 };
        sw->nasch.p = ps[j];
        rc = sweep_parse_densities(sw, tracer ? "0.05:0.95:0.05" : "0.02:0.98:0.04");
        if (rc == CLI_OK)
            rc = sweep_run(sw);
        nr = sw->rho_count;
    }
    if (rc != CLI_OK)
        return rc;
    memset(series, 0, 4 * pc * sizeof *series);
    double *all = calloc(pc * (6 * nr + 2 * cn) + cn, sizeof *all);
    if (!all)
        return cli_fail(CLI_FAILED, "plot", "out of memory");
    *store = all;
    double *cx = all;
    all += cn;
    for (size_t i = 0; i < cn; i++)
        cx[i] = 0.01 + 0.98 * (double)i / (double)(cn - 1);
    size_t vseries = 0;
    for (size_t j = 0; j < pc; j++) {
        const struct sweep *sw = &sws[j];
        double *y1 = all, *lo1 = y1 + nr, *hi1 = lo1 + nr, *y2 = hi1 + nr, *lo2 = y2 + nr,
               *hi2 = lo2 + nr, *c1 = hi2 + nr, *c2 = c1 + cn;
        all = c2 + cn;
        for (size_t d = 0; d < nr; d++) {
            struct sweep_mean mn;
            sweep_random_mean(sw, d, &mn);
            double a = tracer ? mn.forward : mn.velocity, ae = tracer ? mn.forward_se
                                                                      : mn.velocity_se;
            double b = tracer ? -mn.backward : mn.flow, be = tracer ? mn.backward_se
                                                                   : mn.flow_se;
            y1[d] = a;
            lo1[d] = a - ae;
            hi1[d] = a + ae;
            y2[d] = b;
            lo2[d] = b - be;
            hi2[d] = b + be;
        }
        if (tracer) {
            series[k++] = (struct jam_plot_series){ "with the flow", JAM_SERIES_ERRORBARS, nr,
                                                    sw->rhos, y1, lo1, hi1, 1, false };
            series[k++] = (struct jam_plot_series){ "against the flow", JAM_SERIES_ERRORBARS,
                                                    nr, sw->rhos, y2, lo2, hi2, 4, false };
            continue;
        }
        snprintf(labels[j][0], sizeof labels[j][0], "p = %g", ps[j]);
        series[k++] = (struct jam_plot_series){ labels[j][0], JAM_SERIES_ERRORBARS, nr,
                                                sw->rhos, y1, lo1, hi1, (unsigned)j + 1, false };
        double v;
        if (jam_nasch_predicted_velocity(&sw->nasch, 0.5, &v)) {
            for (size_t i = 0; i < cn; i++) {
                c1[i] = jam_nasch_predicted_velocity(&sw->nasch, cx[i], &v) ? v : NAN;
                c2[i] = c1[i] * cx[i];
            }
            series[k++] = (struct jam_plot_series){ j ? NULL : "exact (V = 1, or p = 0)",
                                                    JAM_SERIES_LINE, cn, cx, c1, NULL, NULL,
                                                    0, true };
            series[pc * 2 + 2 * j + 1] = (struct jam_plot_series){ NULL, JAM_SERIES_LINE, cn, cx,
                                                                   c2, NULL, NULL, 0, true };
        }
        series[pc * 2 + 2 * j] = (struct jam_plot_series){ NULL, JAM_SERIES_ERRORBARS, nr,
                                                           sw->rhos, y2, lo2, hi2,
                                                           (unsigned)j + 1, false };
    }
    vseries = k;
    char p0[32] = "";
    if (base->slow_to_start)
        snprintf(p0, sizeof p0, ", p0 = %g", base->p0);
    if (tracer) {
        snprintf(title, sizeof title, "Against the flow: NaSch V = %u, p = %g%s", base->vmax,
                 ps[0], p0);
        plot->panels[0] = (struct jam_plot_panel){ "tracer speed |v|", 0, 0, series, k, false,
                                                   false };
        plot->panel_count = 1;
    } else {
        snprintf(title, sizeof title, "Nagel-Schreckenberg, V = %u%s, N = %zu", base->vmax, p0,
                 n);
        /* The flow panel: its series sit after the velocity ones; drop the
         * empty slots of p without an exact curve. */
        size_t f = 0;
        struct jam_plot_series *flow = series + pc * 2;
        for (size_t i = 0; i < pc * 2; i++)
            if (flow[i].x)
                flow[f++] = flow[i];
        plot->panels[0] = (struct jam_plot_panel){ "velocity v", 0, (double)base->vmax * 1.05,
                                                   series, vseries, false, false };
        plot->panels[1] = (struct jam_plot_panel){ LABEL_FLOW, 0, 0, flow, f, false,
                                                   false };
        plot->panel_count = 2;
    }
    plot->title = title;
    plot->xlabel = LABEL_DENSITY;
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
    jam_ring *x = cli_ring(n), *y = cli_ring(n);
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
    jam_ring *ring = cli_ring(n);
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
static int figure_from_csv(const char *path, bool tracer, const struct jam_model *model,
                           struct cli_figure *fig)
{
    struct arrays a = { fig->arrays };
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
    double *rhos = take(&a, rows), *m1 = take(&a, rows), *m2 = take(&a, rows);
    if (!rhos || !m1 || !m2) {
        rc = cli_fail(CLI_FAILED, "plot", "out of memory");
        goto done;
    }
    for (size_t k = 0; k < rows; k++) {
        rhos[k] = rho[k];
        m1[k] = (tracer ? fw[k] : v[k]) / (double)count[k];
        m2[k] = tracer ? bw[k] / (double)count[k] : v[k] / (double)count[k] * rho[k];
    }
    rc = sweep_figure(tracer, model, rhos, rows, &fig->plot, fig->series, &a, m1, m2);
    if (rc == CLI_OK && random) {
        /* The random model's means over seeds: no paper curve to draw. */
        without_theory(&fig->plot);
        fig->plot.title = tracer ? "Tracer speeds (random model, from a sweep's CSV)"
                                 : "The fundamental diagram (random model, from a sweep's CSV)";
    }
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

static void without_theory(struct jam_plot *plot)
{
    for (size_t p = 0; p < plot->panel_count; p++) {
        struct jam_plot_panel *panel = &plot->panels[p];
        struct jam_plot_series *kept = (struct jam_plot_series *)panel->series;
        size_t k = 0;
        for (size_t i = 0; i < panel->count; i++)
            if (panel->series[i].kind == JAM_SERIES_POINTS)
                kept[k++] = panel->series[i];
        panel->count = k;
    }
}

int cli_figure_build(const char *name, size_t n, uint64_t seeds, double rho, unsigned threads,
                     struct cli_figure *fig)
{
    memset(fig, 0, sizeof *fig);
    struct arrays a = { fig->arrays };
    if (strcmp(name, "variational") == 0)
        return variational_plot(n ? n : 400, seeds < 12 ? seeds + 7 : seeds, rho, &fig->plot,
                                fig->series, 16, &a, &fig->store);
    if (strcmp(name, "transient") == 0)
        return transient_plot(n ? n : 60, seeds * 4, threads, &fig->plot, fig->series, &a,
                              &fig->sw);
    return sweep_plot(name, n ? n : 1000, seeds, threads, &fig->plot, fig->series, &a,
                      &fig->sw);
}

void cli_figure_release(struct cli_figure *fig)
{
    free(fig->store);
    for (int i = 0; i < 12; i++)
        free(fig->arrays[i]);
    sweep_free(&fig->sw);
    memset(fig, 0, sizeof *fig);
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
    uint64_t n = 0, seeds = 5, v, steps = 0;
    double rho = 0.4, ps[PLOT_PS] = { 0.25 };
    size_t pc = 1;
    bool nasch = false;
    unsigned random_given = 0;
    struct jam_nasch_params np;
    jam_nasch_params_init(&np);
    unsigned threads = 0;
    const char *output = NULL, *format_name = NULL;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:o:T:", longopts, NULL)) != -1) {
        switch (opt) {
        case OPT_FROM_P:
            from = optarg;
            break;
        case OPT_MODEL_P:
            if (strcmp(optarg, "nasch") != 0 && strcmp(optarg, "slow") != 0)
                return cli_fail(CLI_USAGE, "--model", "the plots are of the slow model "
                                "(default) or nasch, not '%s'", optarg);
            nasch = strcmp(optarg, "nasch") == 0;
            break;
        case OPT_VMAX_P:
            if ((rc = cli_parse_vmax(optarg, &np.vmax)))
                return rc;
            random_given |= 1;
            break;
        case OPT_P_P:
        case OPT_P0_P: {
            char why[256];
            const char *what = opt == OPT_P_P ? "--p" : "--p0";
            size_t count = 0;
            for (const char *q = optarg;; count++) {
                size_t len = strcspn(q, ",");
                if (count == (opt == OPT_P_P ? PLOT_PS : 1))
                    return cli_fail(CLI_USAGE, what, "at most %d values",
                                    opt == OPT_P_P ? PLOT_PS : 1);
                double *to = opt == OPT_P_P ? &ps[count] : &np.p0;
                if (jam_parse_density(q, len, (size_t)(q - optarg), to, why, sizeof why) !=
                    JAM_OK)
                    return cli_fail(CLI_USAGE, what, "%s", why);
                if (!q[len])
                    break;
                q += len + 1;
            }
            if (opt == OPT_P_P)
                pc = count + 1;
            else
                np.slow_to_start = true;
            random_given |= opt == OPT_P_P ? 2 : 4;
            break;
        }
        case 'T':
            if ((rc = cli_parse_u64("--steps", optarg, UINT64_C(1) << 40, &steps)))
                return rc;
            if (!steps)
                return cli_fail(CLI_USAGE, "--steps", "at least one step");
            random_given |= 8;
            break;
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
                        "transient or hysteresis");
    const char *name = argv[optind];
    if (strcmp(name, "fundamental") && strcmp(name, "tracer") && strcmp(name, "variational") &&
        strcmp(name, "transient") && strcmp(name, "hysteresis"))
        return cli_fail(CLI_USAGE, "plot", "unknown plot '%s' (expected fundamental, tracer, "
                        "variational, transient or hysteresis)", name);
    if (optind + 1 < argc)
        return cli_fail(CLI_USAGE, "plot", "unexpected argument '%s'", argv[optind + 1]);
    if (strcmp(name, "hysteresis") == 0) {
        nasch = true; /* slow-to-start's, whatever --model says */
        /* Barlovic, Santen, Schadschneider and Schreckenberg (1998). */
        if (!(random_given & 2))
            ps[0] = 1.0 / 64;
        if (!np.slow_to_start) {
            np.slow_to_start = true;
            np.p0 = 0.75;
        }
    }
    if (random_given && !nasch)
        return cli_fail(CLI_USAGE, "--model", "--vmax, --p, --p0 and --steps are the random "
                        "model's (--model nasch)");
    if (nasch && strcmp(name, "fundamental") && strcmp(name, "tracer") &&
        strcmp(name, "hysteresis"))
        return cli_fail(CLI_USAGE, "--model", "the random model has the fundamental, tracer "
                        "and hysteresis plots; %s is the paper's slow model's", name);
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
    struct cli_figure fig;
    memset(&fig, 0, sizeof fig);
    struct sweep sws[PLOT_PS];
    memset(sws, 0, sizeof sws);
    if (from && strcmp(name, "fundamental") && strcmp(name, "tracer"))
        rc = cli_fail(CLI_USAGE, "--from", "a sweep's CSV makes the fundamental or the tracer "
                      "plot, not %s", name);
    else if (from) {
        const struct jam_model slow = { JAM_RULE_SLOW, false };
        rc = figure_from_csv(from, strcmp(name, "tracer") == 0, &slow, &fig);
    } else if (nasch)
        rc = random_plot(name, n ? n : 1000, seeds, threads, &np, ps, pc,
                         steps ? steps : 4 * (n ? n : 1000), &fig.plot, fig.series, &fig.store,
                         sws);
    else
        rc = cli_figure_build(name, n, seeds, rho, threads, &fig);
    struct cli_output out;
    if (rc == CLI_OK && (rc = cli_output_open(&out, output)) == CLI_OK) {
        char why[200];
        fig.plot.style = &style;
        bool ok = jam_plot_write(&fig.plot, format, out.fp, why, sizeof why) == JAM_OK;
        if (!ok)
            cli_fail(CLI_FAILED, output, "%s", why);
        rc = cli_output_close(&out, ok);
        if (!ok)
            rc = CLI_FAILED;
    }
    cli_figure_release(&fig);
    for (size_t j = 0; j < PLOT_PS; j++)
        sweep_free(&sws[j]);
    return rc;
#endif
}
