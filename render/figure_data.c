/*
 * The plots the paper implies, as data: each figure's series computed
 * (sweeps on the library's engine, rings stepped here) into a jam_plot
 * that jam_plot_write draws, `jamscope plot` and the report show, and
 * Python hands out as arrays.  No drawing here: cairo is plot.c's.
 *
 *   fundamental  v(rho) with min(1, 1/rho - 1), and the flow q = rho v with
 *                min(rho, 1 - rho) (Fig. av-speed-den)
 *   tracer       forward and backward tracer speed |v| against density with
 *                the theory (Theorem tr-th): where going against the flow wins
 *   variational  v(t) for many configurations of one density, never
 *                decreasing, reaching min(1, 1/rho - 1) by t = min(m, N-m)
 *   transient    the transient against m, with the bound min(m, N-m)
 *   hysteresis   slow-to-start's two branches of the flow
 * and for the random model (NaSch) its fundamental diagram for several p
 * and its tracers, each point a mean over the seeds with its error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figure_internal.h"

#define LABEL_DENSITY "density " SYM_RHO
#define LABEL_FLOW "flow q = " SYM_RHO "v"

static const char *const kind_names[] = { "fundamental", "tracer", "variational", "transient",
                                          "hysteresis", "profile", "phase" };

const char *jam_figure_kind_name(enum jam_figure_kind kind)
{
    return (unsigned)kind < sizeof kind_names / sizeof *kind_names ? kind_names[kind] : NULL;
}

enum jam_status jam_figure_kind_from_name(const char *name, enum jam_figure_kind *kind)
{
    for (unsigned i = 0; name && i < sizeof kind_names / sizeof *kind_names; i++)
        if (strcmp(name, kind_names[i]) == 0) {
            *kind = (enum jam_figure_kind)i;
            return JAM_OK;
        }
    return JAM_EINVAL;
}

void jam_figure_config_defaults(struct jam_figure_config *cfg)
{
    *cfg = (struct jam_figure_config){ .seeds = 5, .rho = 0.4 };
    jam_nasch_params_defaults(&cfg->nasch);
}

double *jam_figure_take(jam_figure *fig, size_t count)
{
    for (int i = 0; i < FIGURE_ARRAYS; i++)
        if (!fig->arrays[i])
            return fig->arrays[i] = calloc(count ? count : 1, sizeof(double));
    return NULL;
}

enum jam_status jam_figure_nomem(char *why, size_t len)
{
    snprintf(why, len, "out of memory");
    return JAM_ENOMEM;
}

static double *take(jam_figure *fig, size_t count)
{
    return jam_figure_take(fig, count);
}

static enum jam_status nomem(char *why, size_t len)
{
    return jam_figure_nomem(why, len);
}

/* The paper's velocity for density rho (slow: min(1, 1/rho - 1); speedy:
 * 1/rho - 1). */
static double theory(const struct jam_model *model, double rho)
{
    if (rho <= 0)
        return jam_rule_describe(model->rule)->capped ? 1 : NAN;
    return jam_model_predicted_velocity_at(model, rho);
}

/* A sweep over the densities A:B:STEP of `spec`, run; its densities in
 * an array of the figure's. */
static enum jam_status run_sweep(jam_figure *fig, struct jam_sweep_config *cfg,
                                 const char *spec, const struct jam_run_options *opt,
                                 jam_sweep **out, char *why, size_t len)
{
    double first, step;
    size_t count;
    *out = NULL;
    enum jam_status st = jam_parse_density_steps(spec, strlen(spec), 1000000, &first, &step,
                                                 &count, why, len);
    if (st != JAM_OK)
        return st;
    double *rhos = take(fig, count);
    if (!rhos)
        return nomem(why, len);
    for (size_t i = 0; i < count; i++)
        rhos[i] = first + (double)i * step;
    cfg->rhos = rhos;
    cfg->rho_count = count;
    if ((st = jam_sweep_create(cfg, out)) == JAM_OK && (st = jam_sweep_run(*out, opt)) != JAM_OK) {
        jam_sweep_destroy(*out);
        *out = NULL;
    }
    if (st != JAM_OK)
        snprintf(why, len, "%s", jam_strerror(st));
    return st;
}

static struct jam_plot_series point(const char *label, enum jam_series_kind kind,
                                          size_t count, const double *x, const double *y,
                                          const double *lo, const double *hi, unsigned colour,
                                          bool dashed)
{
    return (struct jam_plot_series){ label, kind, count, x, y, lo, hi, colour, dashed };
}

static enum jam_status points_figure(jam_figure *fig, enum jam_figure_kind kind,
                                     const struct jam_model *model, const double *rhos,
                                     size_t nr, const double *m1, const double *m2, char *why,
                                     size_t len);

enum jam_status jam_figure_from_points(enum jam_figure_kind kind, bool random, size_t count,
                                       const double *rho, const double *a, const double *b,
                                       jam_figure **out, char *why, size_t len)
{
    *out = NULL;
    if ((kind != JAM_FIGURE_FUNDAMENTAL && kind != JAM_FIGURE_TRACER) || count == 0) {
        snprintf(why, len, "points make the fundamental or the tracer plot");
        return JAM_EINVAL;
    }
    jam_figure *fig = calloc(1, sizeof *fig);
    double *x = fig ? take(fig, count) : NULL, *y1 = fig ? take(fig, count) : NULL,
           *y2 = fig ? take(fig, count) : NULL;
    if (!x || !y1 || !y2) {
        jam_figure_destroy(fig);
        return nomem(why, len);
    }
    memcpy(x, rho, count * sizeof *x);
    memcpy(y1, a, count * sizeof *y1);
    memcpy(y2, b, count * sizeof *y2);
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    enum jam_status st = points_figure(fig, kind, &slow, x, count, y1, y2, why, len);
    if (st == JAM_OK && random) {
        /* The random model's means over seeds: no paper curve to draw. */
        for (size_t p = 0; p < fig->plot.panel_count; p++) {
            struct jam_plot_panel *panel = &fig->plot.panels[p];
            struct jam_plot_series *kept = (struct jam_plot_series *)panel->series;
            size_t k = 0;
            for (size_t i = 0; i < panel->count; i++)
                if (panel->series[i].kind == JAM_SERIES_POINTS)
                    kept[k++] = panel->series[i];
            panel->count = k;
        }
        fig->plot.title = kind == JAM_FIGURE_TRACER
                              ? "Tracer speeds (random model, from a sweep's CSV)"
                              : "The fundamental diagram (random model, from a sweep's CSV)";
    }
    if (st != JAM_OK) {
        jam_figure_destroy(fig);
        return st;
    }
    *out = fig;
    return JAM_OK;
}

/* The fundamental or tracer figure of nr densities: m1 the velocity (or
 * the forward tracer's |speed|), m2 the flow (or the backward one's). */
static enum jam_status points_figure(jam_figure *fig, enum jam_figure_kind kind,
                                     const struct jam_model *model, const double *rhos,
                                     size_t nr, const double *m1, const double *m2, char *why,
                                     size_t len)
{
    const size_t cn = 300;
    struct jam_plot *plot = &fig->plot;
    struct jam_plot_series *series = fig->series;
    double *cx = take(fig, cn), *c1 = take(fig, cn), *c2 = take(fig, cn);
    if (!cx || !c1 || !c2)
        return nomem(why, len);
    for (size_t i = 0; i < cn; i++)
        cx[i] = 0.02 + 0.96 * (double)i / (double)(cn - 1);
    if (kind == JAM_FIGURE_FUNDAMENTAL) {
        for (size_t i = 0; i < cn; i++) {
            c1[i] = theory(model, cx[i]);
            c2[i] = cx[i] < 0.5 ? cx[i] : 1 - cx[i];
        }
        series[0] = point("measured", JAM_SERIES_POINTS, nr, rhos, m1, NULL, NULL, 1, false);
        series[1] = point("min(1, 1/" SYM_RHO " " SYM_MINUS " 1)", JAM_SERIES_LINE, cn, cx, c1,
                          NULL, NULL, 0, true);
        series[2] = point("measured", JAM_SERIES_POINTS, nr, rhos, m2, NULL, NULL, 2, false);
        series[3] = point("min(" SYM_RHO ", 1 " SYM_MINUS " " SYM_RHO ")", JAM_SERIES_LINE, cn,
                          cx, c2, NULL, NULL, 0, true);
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
        double *band_lo = take(fig, cn), *band_hi = take(fig, cn), *band_y = take(fig, cn);
        if (!band_lo || !band_hi || !band_y)
            return nomem(why, len);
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
        series[0] = point("forward, theory: 1 (" SYM_RHO " " SYM_LE " 1/2)", JAM_SERIES_LINE,
                          cn, cx, c1, NULL, NULL, 1, true);
        series[1] = point("backward, theory: max(1, 1/" SYM_RHO " " SYM_MINUS " 1)",
                          JAM_SERIES_LINE, cn, cx, c2, NULL, NULL, 2, true);
        series[2] = point("forward, " SYM_RHO " > 1/2: depends on X", JAM_SERIES_BAND, cn, cx,
                          band_y, band_lo, band_hi, 0, false);
        series[3] = point("forward tracer", JAM_SERIES_POINTS, nr, rhos, m1, NULL, NULL, 1,
                          false);
        series[4] = point("backward tracer", JAM_SERIES_POINTS, nr, rhos, m2, NULL, NULL, 2,
                          false);
        series[5] = point("the paper's N = 8 examples", JAM_SERIES_POINTS, 2, ex_x, ex_y, NULL,
                          NULL, 3, false);
        plot->title = "Why it is worth to go against the flow";
        plot->panels[0] = (struct jam_plot_panel){ "tracer speed |v|", 0, 6.5, series, 6,
                                                   false, false };
        plot->panel_count = 1;
    }
    plot->xlabel = LABEL_DENSITY;
    plot->xmin = 0;
    plot->xmax = 1;
    return JAM_OK;
}

/* The slow model's fundamental or tracer figure from its sweep. */
static enum jam_status sweep_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                  const struct jam_run_options *opt, char *why, size_t len)
{
    const bool tracer = cfg->kind == JAM_FIGURE_TRACER;
    struct jam_sweep_config sc;
    jam_sweep_config_defaults(&sc);
    sc.n = cfg->n ? cfg->n : 1000;
    sc.seeds = cfg->seeds;
    sc.tracers = tracer;
    jam_sweep *sw;
    enum jam_status st = run_sweep(fig, &sc, tracer ? "0.05:0.95:0.025" : "0.02:0.98:0.02",
                                   opt, &sw, why, len);
    if (st != JAM_OK)
        return st;
    const size_t nr = sc.rho_count, seeds = (size_t)sc.seeds;
    double *m1 = take(fig, nr), *m2 = take(fig, nr);
    if (!m1 || !m2) {
        jam_sweep_destroy(sw);
        return nomem(why, len);
    }
    /* Means over the seeds for each density. */
    for (size_t d = 0; d < nr; d++)
        for (size_t s = 0; s < seeds; s++) {
            const struct jam_sweep_result *r = jam_sweep_result(sw, d * seeds + s);
            if (tracer) {
                m1[d] += fabs((double)r->fw_num / (double)r->fw_den) / (double)seeds;
                m2[d] += fabs((double)r->bw_num / (double)r->bw_den) / (double)seeds;
            } else {
                m1[d] += (r->v_den ? (double)r->v_num / (double)r->v_den : 0) / (double)seeds;
            }
        }
    if (!tracer)
        for (size_t d = 0; d < nr; d++)
            m2[d] = m1[d] * sc.rhos[d];
    jam_sweep_destroy(sw);
    return points_figure(fig, cfg->kind, &sc.model, sc.rhos, nr, m1, m2, why, len);
}

/* v(t) for `seeds` configurations of density rho, and the limit. */
static enum jam_status variational_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                        char *why, size_t len)
{
    const size_t n = cfg->n ? cfg->n : 400, max_series = 16;
    const uint64_t seeds = cfg->seeds < 12 ? cfg->seeds + 7 : cfg->seeds;
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    uint64_t m = (uint64_t)floor(cfg->rho * (double)n + 0.5);
    uint64_t horizon = (m < n - m ? m : n - m) + 10;
    double *t = take(fig, horizon + 1), *lim = take(fig, horizon + 1);
    size_t count = seeds < max_series - 1 ? (size_t)seeds : max_series - 1;
    double *store = take(fig, count * (horizon + 1));
    jam_ring *x = NULL, *y = NULL;
    if (!t || !lim || !store || jam_ring_create(n, &x) != JAM_OK ||
        jam_ring_create(n, &y) != JAM_OK) {
        jam_ring_destroy(x);
        return nomem(why, len);
    }
    struct jam_plot_series *series = fig->series;
    for (uint64_t s = 0; s < count; s++) {
        struct jam_init_spec spec = { .kind = JAM_INIT_RANDOM_M, .m = m, .seed = s + 1 };
        jam_init_fill(&spec, x);
        double *v = store + s * (horizon + 1);
        for (uint64_t k = 0; k <= horizon; k++) {
            struct jam_observables o;
            jam_observe(&slow, x, &o);
            v[k] = jam_observables_velocity(&o);
            jam_model_step(&slow, x, y);
            jam_ring_copy(x, y);
        }
        series[s] = point(s ? NULL : "v(t), one line per configuration", JAM_SERIES_LINE,
                          horizon + 1, t, v, NULL, NULL, 1 + (unsigned)(s % 5), false);
    }
    for (uint64_t k = 0; k <= horizon; k++) {
        t[k] = (double)k;
        lim[k] = theory(&slow, (double)m / (double)n);
    }
    series[count] = point("min(1, N/m - 1)", JAM_SERIES_LINE, horizon + 1, t, lim, NULL, NULL,
                          0, true);
    jam_ring_destroy(x);
    jam_ring_destroy(y);
    snprintf(fig->title, sizeof fig->title, "The variational principle: N = %zu, m = %llu", n,
             (unsigned long long)m);
    struct jam_plot *plot = &fig->plot;
    plot->title = fig->title;
    plot->xlabel = "time t";
    plot->xmin = 0;
    plot->xmax = (double)horizon;
    plot->panels[0] = (struct jam_plot_panel){ "velocity v(t)", 0, 1.05, series, count + 1,
                                               false, true };
    plot->panel_count = 1;
    return JAM_OK;
}

/* The longest transient over the seeds for every m, with the bound. */
static enum jam_status transient_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                      const struct jam_run_options *opt, char *why, size_t len)
{
    const size_t n = cfg->n ? cfg->n : 60;
    struct jam_sweep_config sc;
    jam_sweep_config_defaults(&sc);
    sc.n = n;
    sc.seeds = cfg->seeds * 4;
    char spec[64];
    snprintf(spec, sizeof spec, "0:1:%.17g", 1.0 / (double)n);
    jam_sweep *sw;
    enum jam_status st = run_sweep(fig, &sc, spec, opt, &sw, why, len);
    if (st != JAM_OK)
        return st;
    const size_t nr = sc.rho_count, seeds = (size_t)sc.seeds;
    double *mx = take(fig, nr), *tr = take(fig, nr), *bound = take(fig, nr),
           *one = take(fig, nr), *jam = take(fig, nr);
    jam_ring *ring = NULL;
    if (!mx || !tr || !bound || !one || !jam || jam_ring_create(n, &ring) != JAM_OK) {
        jam_sweep_destroy(sw);
        return nomem(why, len);
    }
    for (size_t d = 0; d < nr; d++) {
        uint64_t m = jam_sweep_result(sw, d * seeds)->m, longest = 0;
        for (size_t s = 0; s < seeds; s++) {
            uint64_t tr_s = jam_sweep_result(sw, d * seeds + s)->transient;
            longest = tr_s > longest ? tr_s : longest;
        }
        mx[d] = (double)m;
        tr[d] = (double)longest;
        bound[d] = (double)(m < n - m ? m : n - m);
        one[d] = bound[d] > 0 ? bound[d] - 1 : 0;
        /* One cluster of m, the configuration the paper says is slowest. */
        struct jam_init_spec cluster = { .kind = JAM_INIT_JAM, .m = m };
        uint64_t mu = 0, p;
        jam_init_fill(&cluster, ring);
        jam_cycle_find(&sc.model, ring, 16 * (uint64_t)n + 1024, &mu, &p);
        jam[d] = (double)mu;
    }
    jam_ring_destroy(ring);
    jam_sweep_destroy(sw);
    struct jam_plot_series *series = fig->series;
    series[0] = point("longest transient found", JAM_SERIES_POINTS, nr, mx, tr, NULL, NULL, 1,
                      false);
    series[1] = point("bound min(m, N-m)", JAM_SERIES_LINE, nr, mx, bound, NULL, NULL, 0, true);
    series[2] = point("min(m, N-m) - 1", JAM_SERIES_LINE, nr, mx, one, NULL, NULL, 4, false);
    series[3] = point("one cluster (jam:m=M)", JAM_SERIES_POINTS, nr, mx, jam, NULL, NULL, 2,
                      false);
    snprintf(fig->title, sizeof fig->title, "Transients on a ring of N = %zu", n);
    struct jam_plot *plot = &fig->plot;
    plot->title = fig->title;
    plot->xlabel = "particles m";
    plot->xmin = 0;
    plot->xmax = (double)n;
    plot->panels[0] = (struct jam_plot_panel){ "transient (steps)", 0, (double)n * 0.75,
                                               series, 4, false, false };
    plot->panel_count = 1;
    return JAM_OK;
}

/* A random sweep of the figure's ring: p, start, densities. */
static enum jam_status random_sweep(jam_figure *fig, const struct jam_figure_config *cfg,
                                    double p, enum jam_start start, bool tracers,
                                    const char *densities, const struct jam_run_options *opt,
                                    struct jam_sweep_config *sc, jam_sweep **sw, char *why,
                                    size_t len)
{
    jam_sweep_config_defaults(sc);
    sc->kind = JAM_SWEEP_RANDOM;
    sc->n = cfg->n ? cfg->n : 1000;
    sc->seeds = cfg->seeds;
    sc->tracers = tracers;
    sc->nasch = cfg->nasch;
    sc->nasch.p = p;
    sc->steps = cfg->steps ? cfg->steps : 4 * sc->n;
    sc->warmup = sc->steps / 2;
    sc->start = start;
    return run_sweep(fig, sc, densities, opt, sw, why, len);
}

/* A series of means with their errors: y, y - se, y + se. */
struct bars {
    double *y, *lo, *hi;
};

static bool take_bars(jam_figure *fig, size_t n, struct bars *b)
{
    b->y = take(fig, n);
    b->lo = take(fig, n);
    b->hi = take(fig, n);
    return b->y && b->lo && b->hi;
}

static void bar(struct bars *b, size_t d, double y, double se)
{
    b->y[d] = y;
    b->lo[d] = y - se;
    b->hi[d] = y + se;
}

/* Density d's mean over the seeds. */
static void mean_at(const jam_sweep *sw, size_t d, size_t seeds, struct jam_sweep_mean *mn)
{
    jam_sweep_random_mean(jam_sweep_random_result(sw, d * seeds), seeds, mn);
}

/* Slow-to-start's two branches: the flow against density from the
 * homogeneous state (cars evenly spaced) and from one jam. */
static enum jam_status hysteresis_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                       const struct jam_run_options *opt, char *why,
                                       size_t len)
{
    static const enum jam_start starts[2] = { JAM_START_REGULAR, JAM_START_JAM };
    static const char *const labels[2] = { "from the homogeneous state", "from a jam" };
    /* Barlovic, Santen, Schadschneider and Schreckenberg (1998). */
    struct jam_figure_config c = *cfg;
    if (!c.p_count)
        c.ps[0] = 1.0 / 64;
    if (!c.nasch.slow_to_start) {
        c.nasch.slow_to_start = true;
        c.nasch.p0 = 0.75;
    }
    size_t nr = 0;
    double top = 0;
    for (int j = 0; j < 2; j++) {
        struct jam_sweep_config sc;
        jam_sweep *sw;
        /* The homogeneous state: evenly spaced cars in free flow. */
        c.nasch.start_moving = starts[j] == JAM_START_REGULAR;
        enum jam_status st = random_sweep(fig, &c, c.ps[0], starts[j], false, "0.02:0.4:0.02",
                                          opt, &sc, &sw, why, len);
        if (st != JAM_OK)
            return st;
        nr = sc.rho_count;
        struct bars f;
        if (!take_bars(fig, nr, &f)) {
            jam_sweep_destroy(sw);
            return nomem(why, len);
        }
        for (size_t d = 0; d < nr; d++) {
            struct jam_sweep_mean mn;
            mean_at(sw, d, (size_t)sc.seeds, &mn);
            bar(&f, d, mn.flow, mn.flow_se);
            top = f.y[d] > top ? f.y[d] : top;
            top = f.lo[d] > top ? f.lo[d] : top;
            top = f.hi[d] > top ? f.hi[d] : top;
        }
        jam_sweep_destroy(sw);
        fig->series[j] = point(labels[j], JAM_SERIES_ERRORBARS, nr, sc.rhos, f.y, f.lo, f.hi,
                               j ? 4u : 1u, false);
    }
    snprintf(fig->title, sizeof fig->title, "Slow-to-start: V = %u, p = %.3g, p0 = %.3g",
             c.nasch.vmax, c.ps[0], c.nasch.p0);
    struct jam_plot *plot = &fig->plot;
    plot->title = fig->title;
    plot->xlabel = LABEL_DENSITY;
    plot->xmin = 0;
    plot->xmax = 0.42;
    /* Room above the free-flow branch for the legend. */
    plot->panels[0] = (struct jam_plot_panel){ LABEL_FLOW, 0, top * 1.3, fig->series, 2, false,
                                               false };
    plot->panel_count = 1;
    return JAM_OK;
}

/* The random model's tracers, with and against the flow, for the first p. */
static enum jam_status random_tracer_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                          const struct jam_run_options *opt, char *why,
                                          size_t len)
{
    struct jam_sweep_config sc;
    jam_sweep *sw;
    enum jam_status st = random_sweep(fig, cfg, cfg->ps[0], JAM_START_RANDOM, true,
                                      "0.05:0.95:0.05", opt, &sc, &sw, why, len);
    if (st != JAM_OK)
        return st;
    const size_t nr = sc.rho_count;
    struct bars with, against;
    if (!take_bars(fig, nr, &with) || !take_bars(fig, nr, &against)) {
        jam_sweep_destroy(sw);
        return nomem(why, len);
    }
    for (size_t d = 0; d < nr; d++) {
        struct jam_sweep_mean mn;
        mean_at(sw, d, (size_t)sc.seeds, &mn);
        bar(&with, d, mn.forward, mn.forward_se);
        bar(&against, d, -mn.backward, mn.backward_se);
    }
    jam_sweep_destroy(sw);
    fig->series[0] = point("with the flow", JAM_SERIES_ERRORBARS, nr, sc.rhos, with.y, with.lo,
                           with.hi, 1, false);
    fig->series[1] = point("against the flow", JAM_SERIES_ERRORBARS, nr, sc.rhos, against.y,
                           against.lo, against.hi, 4, false);
    char p0[32] = "";
    if (cfg->nasch.slow_to_start)
        snprintf(p0, sizeof p0, ", p0 = %g", cfg->nasch.p0);
    snprintf(fig->title, sizeof fig->title, "Against the flow: NaSch V = %u, p = %g%s",
             cfg->nasch.vmax, cfg->ps[0], p0);
    struct jam_plot *plot = &fig->plot;
    plot->panels[0] = (struct jam_plot_panel){ "tracer speed |v|", 0, 0, fig->series, 2, false,
                                               false };
    plot->panel_count = 1;
    plot->title = fig->title;
    plot->xlabel = LABEL_DENSITY;
    plot->xmin = 0;
    plot->xmax = 1;
    return JAM_OK;
}

/* The random model's fundamental diagram: a velocity and a flow series
 * for each p, with the exact curve where there is one (V = 1, or p = 0). */
static enum jam_status random_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                   const struct jam_run_options *opt, char *why, size_t len)
{
    const size_t pc = cfg->p_count, cn = 300;
    struct jam_plot_series *velocity = fig->series, *flow = fig->series + 2 * JAM_FIGURE_PS;
    size_t vk = 0, fk = 0, n = cfg->n ? cfg->n : 1000;
    double *cx = take(fig, cn);
    if (!cx)
        return nomem(why, len);
    for (size_t i = 0; i < cn; i++)
        cx[i] = 0.01 + 0.98 * (double)i / (double)(cn - 1);
    for (size_t j = 0; j < pc; j++) {
        struct jam_sweep_config sc;
        jam_sweep *sw;
        enum jam_status st = random_sweep(fig, cfg, cfg->ps[j], JAM_START_RANDOM, false,
                                          "0.02:0.98:0.04", opt, &sc, &sw, why, len);
        if (st != JAM_OK)
            return st;
        const size_t nr = sc.rho_count;
        struct bars v, q;
        if (!take_bars(fig, nr, &v) || !take_bars(fig, nr, &q)) {
            jam_sweep_destroy(sw);
            return nomem(why, len);
        }
        for (size_t d = 0; d < nr; d++) {
            struct jam_sweep_mean mn;
            mean_at(sw, d, (size_t)sc.seeds, &mn);
            bar(&v, d, mn.velocity, mn.velocity_se);
            bar(&q, d, mn.flow, mn.flow_se);
        }
        jam_sweep_destroy(sw);
        snprintf(fig->labels[j], sizeof fig->labels[j], "p = %g", cfg->ps[j]);
        velocity[vk++] = point(fig->labels[j], JAM_SERIES_ERRORBARS, nr, sc.rhos, v.y, v.lo,
                               v.hi, (unsigned)j + 1, false);
        flow[fk++] = point(NULL, JAM_SERIES_ERRORBARS, nr, sc.rhos, q.y, q.lo, q.hi,
                           (unsigned)j + 1, false);
        double exact;
        if (jam_nasch_predicted_velocity(&sc.nasch, 0.5, &exact)) {
            double *c1 = take(fig, cn), *c2 = take(fig, cn);
            if (!c1 || !c2)
                return nomem(why, len);
            for (size_t i = 0; i < cn; i++) {
                c1[i] = jam_nasch_predicted_velocity(&sc.nasch, cx[i], &exact) ? exact : NAN;
                c2[i] = c1[i] * cx[i];
            }
            velocity[vk++] = point(j ? NULL : "exact (V = 1, or p = 0)", JAM_SERIES_LINE, cn,
                                   cx, c1, NULL, NULL, 0, true);
            flow[fk++] = point(NULL, JAM_SERIES_LINE, cn, cx, c2, NULL, NULL, 0, true);
        }
    }
    char p0[32] = "";
    if (cfg->nasch.slow_to_start)
        snprintf(p0, sizeof p0, ", p0 = %g", cfg->nasch.p0);
    snprintf(fig->title, sizeof fig->title, "Nagel-Schreckenberg, V = %u%s, N = %zu",
             cfg->nasch.vmax, p0, n);
    struct jam_plot *plot = &fig->plot;
    plot->panels[0] = (struct jam_plot_panel){ "velocity v", 0, (double)cfg->nasch.vmax * 1.05,
                                               velocity, vk, false, false };
    plot->panels[1] = (struct jam_plot_panel){ LABEL_FLOW, 0, 0, flow, fk, false, false };
    plot->panel_count = 2;
    plot->title = fig->title;
    plot->xlabel = LABEL_DENSITY;
    plot->xmin = 0;
    plot->xmax = 1;
    return JAM_OK;
}

enum jam_status jam_figure_create(const struct jam_figure_config *cfg,
                                  const struct jam_run_options *opt, jam_figure **out,
                                  char *why, size_t len)
{
    *out = NULL;
    if (!jam_figure_kind_name(cfg->kind) || cfg->seeds == 0 ||
        (cfg->n != 0 && cfg->n < 4) || cfg->p_count > JAM_FIGURE_PS ||
        !(cfg->rho > 0 && cfg->rho < 1)) {
        snprintf(why, len, "a figure needs a known kind, seeds, N >= 4, at most %d p and a "
                 "density strictly between 0 and 1", JAM_FIGURE_PS);
        return JAM_EINVAL;
    }
    const bool random = cfg->random || cfg->kind == JAM_FIGURE_HYSTERESIS;
    if (random && cfg->kind != JAM_FIGURE_FUNDAMENTAL && cfg->kind != JAM_FIGURE_TRACER &&
        cfg->kind != JAM_FIGURE_HYSTERESIS && cfg->kind != JAM_FIGURE_PROFILE &&
        cfg->kind != JAM_FIGURE_PHASE) {
        snprintf(why, len, "the random model has the fundamental, tracer and hysteresis plots; "
                 "%s is the paper's slow model's", jam_figure_kind_name(cfg->kind));
        return JAM_EINVAL;
    }
    jam_figure *fig = calloc(1, sizeof *fig);
    if (!fig)
        return nomem(why, len);
    struct jam_figure_config c = *cfg;
    if (!c.p_count && c.kind != JAM_FIGURE_HYSTERESIS) {
        c.ps[0] = 0.25;
        c.p_count = 1;
    }
    cfg = &c;
    enum jam_status st;
    switch (cfg->kind) {
    case JAM_FIGURE_VARIATIONAL:
        st = variational_plot(fig, cfg, why, len);
        break;
    case JAM_FIGURE_TRANSIENT:
        st = transient_plot(fig, cfg, opt, why, len);
        break;
    case JAM_FIGURE_HYSTERESIS:
        st = hysteresis_plot(fig, cfg, opt, why, len);
        break;
    case JAM_FIGURE_PROFILE:
        st = jam_figure_profile_plot(fig, cfg, why, len);
        break;
    case JAM_FIGURE_PHASE:
        st = jam_figure_phase_plot(fig, cfg, opt, why, len);
        break;
    default:
        st = !random                          ? sweep_plot(fig, cfg, opt, why, len)
             : cfg->kind == JAM_FIGURE_TRACER ? random_tracer_plot(fig, cfg, opt, why, len)
                                              : random_plot(fig, cfg, opt, why, len);
    }
    if (st != JAM_OK) {
        jam_figure_destroy(fig);
        return st;
    }
    *out = fig;
    return JAM_OK;
}

struct jam_plot *jam_figure_plot(jam_figure *fig)
{
    return &fig->plot;
}

void jam_figure_destroy(jam_figure *fig)
{
    if (!fig)
        return;
    for (int i = 0; i < FIGURE_ARRAYS; i++)
        free(fig->arrays[i]);
    free(fig);
}
