/*
 * The open road's figures, as data (the ring's are figure_data.c's):
 *
 *   profile  the density along the road in its three phases' standard
 *            cases: low density, high density, the coexistence line
 *   phase    the phase diagram over the entry and exit rates: the measured
 *            current and bulk density as colour maps, with the measured
 *            phase boundaries; for V = 1 beside them the exact current and
 *            boundaries of the literature (Evans, Rajewsky and Speer 1999;
 *            de Gier and Nienhuis 1999), and the residual in standard errors
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figure_internal.h"

/* One open road's density profile: each site's occupancy averaged over
 * t = steps/2 .. steps and the seeds, into y. */
static enum jam_status profile_of(const struct jam_nasch_params *model, size_t n, double alpha,
                                  double beta, uint64_t steps, uint64_t seeds, double *y)
{
    uint64_t samples = 0;
    for (uint64_t s = 1; s <= seeds; s++) {
        jam_sim *sim;
        enum jam_status st = jam_sim_open_create(model, n, alpha, beta, s, &sim);
        if (st != JAM_OK)
            return st;
        st = jam_sim_step(sim, steps / 2);
        for (uint64_t t = steps / 2; st == JAM_OK && t <= steps; t++) {
            const jam_ring *r = jam_sim_ring(sim);
            const uint64_t *w = jam_ring_words(r);
            for (size_t i = 0; i < jam_ring_word_count(r); i++)
                for (uint64_t bits = w[i]; bits; bits &= bits - 1)
                    y[64 * i + (size_t)__builtin_ctzll(bits)] += 1;
            samples++;
            if (t < steps)
                st = jam_sim_step(sim, 1);
        }
        jam_sim_destroy(sim);
        if (st != JAM_OK)
            return st;
    }
    for (size_t x = 0; x < n; x++)
        y[x] /= (double)samples;
    return JAM_OK;
}

/* The dynamics a figure of the open road runs: the slow model is NaSch
 * with V = 1 and p = 0. */
static struct jam_nasch_params open_model(const struct jam_figure_config *cfg)
{
    struct jam_nasch_params model = { .vmax = 1, .p = 0, .seed = 1 };
    if (cfg->random) {
        model = cfg->nasch;
        model.p = cfg->ps[0];
    }
    return model;
}

static struct jam_plot_series line(const char *label, size_t count, const double *x,
                                   const double *y, unsigned colour, bool dashed)
{
    return (struct jam_plot_series){ label, JAM_SERIES_LINE, count, x, y, NULL, NULL, colour,
                                     dashed };
}

/* The open road's density profiles in its three phases' standard cases:
 * low density (alpha 0.3, beta 0.7: flat at the entry's density, a
 * boundary layer at the exit), high density (0.7, 0.3: the mirror) and
 * the coexistence line (0.3, 0.3), where the domain wall between the two
 * wanders over the whole road and its average is a ramp. */
enum jam_status jam_figure_profile_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                        char *why, size_t len)
{
    /* The phases' names are the slow model's; the others' phase lines lie
     * elsewhere, and their curves are named by the rates alone. */
    static const struct {
        double alpha, beta;
        const char *phase, *rates;
    } cases[] = { { 0.3, 0.7, "low density (" SYM_ALPHA " 0.3, " SYM_BETA " 0.7)",
                    SYM_ALPHA " 0.3, " SYM_BETA " 0.7" },
                  { 0.7, 0.3, "high density (" SYM_ALPHA " 0.7, " SYM_BETA " 0.3)",
                    SYM_ALPHA " 0.7, " SYM_BETA " 0.3" },
                  { 0.3, 0.3, "coexistence (" SYM_ALPHA " = " SYM_BETA " = 0.3)",
                    SYM_ALPHA " = " SYM_BETA " = 0.3" } };
    size_t n = cfg->n ? cfg->n : 200;
    uint64_t steps = cfg->steps ? cfg->steps : 200 * (uint64_t)n;
    struct jam_nasch_params model = open_model(cfg);
    double *x = jam_figure_take(fig, n);
    if (!x)
        return jam_figure_nomem(why, len);
    for (size_t i = 0; i < n; i++)
        x[i] = (double)i;
    for (size_t k = 0; k < 3; k++) {
        double *y = jam_figure_take(fig, n);
        if (!y)
            return jam_figure_nomem(why, len);
        enum jam_status st = profile_of(&model, n, cases[k].alpha, cases[k].beta, steps,
                                        cfg->seeds, y);
        if (st != JAM_OK) {
            snprintf(why, len, "%s", jam_strerror(st));
            return st;
        }
        fig->series[k] = line(cfg->random ? cases[k].rates : cases[k].phase, n, x, y,
                              (unsigned)k + 1, cfg->random && k == 2);
    }
    if (cfg->random)
        snprintf(fig->title, sizeof fig->title, "open road, NaSch V = %u, p = %g, N = %zu",
                 model.vmax, model.p, n);
    else
        snprintf(fig->title, sizeof fig->title, "open road, slow model, N = %zu", n);
    struct jam_plot *plot = &fig->plot;
    /* Room above 1 for the legend, clear of the high-density line. */
    plot->panels[0] = (struct jam_plot_panel){ "density", 0, 1.3, fig->series, 3, false, false };
    plot->panel_count = 1;
    plot->title = fig->title;
    plot->xlabel = "site x";
    plot->xmin = 0;
    plot->xmax = (double)(n - 1);
    return JAM_OK;
}


/* ---- the phase diagram ------------------------------------------------ */

/* The phase plot's grid: at most this many rates an axis. */
#define RATES_MAX 1000
/* Where the measured plateau of maximal current begins: at this share of
 * the largest current measured.  The current reaches its maximum with a
 * zero slope (it is J(alpha)'s maximum at the boundary), so the contour
 * lies a little inside the low- and high-density phases; the legend says
 * what it is. */
#define PLATEAU 0.98

/* The cells' centres of a map: columns x, rows y. */
struct grid {
    size_t columns, rows;
    const double *x, *y;
};

/* The contour of z (row-major on the grid) at `level`, by marching
 * squares: each square of four centres the level crosses holds one
 * segment, or two at a saddle (told apart by the square's mean).  Squares
 * with a corner in skip[] or without a value are left out.  Segments go
 * into (sx, sy) as two points and a NaN break; returns the points
 * written (at most 6 a square). */
static size_t contour(const struct grid *g, const double *z, const bool *skip, double level,
                      double *sx, double *sy)
{
    size_t out = 0;
    for (size_t r = 0; r + 1 < g->rows; r++)
        for (size_t c = 0; c + 1 < g->columns; c++) {
            /* Corners counter-clockwise from the bottom left; edge e joins
             * corner e and e + 1. */
            const size_t at[4] = { r * g->columns + c, r * g->columns + c + 1,
                                   (r + 1) * g->columns + c + 1, (r + 1) * g->columns + c };
            const double cx[4] = { g->x[c], g->x[c + 1], g->x[c + 1], g->x[c] },
                         cy[4] = { g->y[r], g->y[r], g->y[r + 1], g->y[r + 1] };
            bool above[4], bad = false;
            double v[4], mean = 0;
            for (int k = 0; k < 4; k++) {
                v[k] = z[at[k]];
                bad = bad || !isfinite(v[k]) || (skip && skip[at[k]]);
                above[k] = v[k] >= level;
                mean += v[k] / 4;
            }
            if (bad)
                continue;
            double px[4], py[4];
            int n = 0;
            for (int e = 0; e < 4; e++) {
                int f = (e + 1) % 4;
                if (above[e] == above[f])
                    continue;
                double u = (level - v[e]) / (v[f] - v[e]);
                px[n] = cx[e] + u * (cx[f] - cx[e]);
                py[n] = cy[e] + u * (cy[f] - cy[e]);
                n++;
            }
            /* A saddle: the centre on corner 0's side joins 0 and 2, and the
             * segments cut off corners 1 and 3 (edges 0-1 and 2-3);
             * otherwise they cut off 0 and 2 (edges 3-0 and 1-2). */
            int pairs[2][2] = { { 0, 1 }, { 2, 3 } };
            if (n == 4 && (mean >= level) != above[0]) {
                pairs[0][0] = 3, pairs[0][1] = 0;
                pairs[1][0] = 1, pairs[1][1] = 2;
            }
            for (int s = 0; s < n / 2; s++) {
                for (int k = 0; k < 2; k++) {
                    sx[out] = px[pairs[s][k]];
                    sy[out++] = py[pairs[s][k]];
                }
                sx[out] = sy[out] = NAN;
                out++;
            }
        }
    return out;
}

/* The exact phase boundaries of V = 1 (parallel update, hop probability
 * q = 1 - p, exit beta q): the coexistence line alpha = beta q up to
 * alpha_c = 1 - sqrt(1 - q), and the maximal-current phase's edges
 * alpha = alpha_c, beta q = alpha_c beyond it. */
static void exact_boundaries(double p, double *x, double *y)
{
    const double q = 1 - p, pc = 1 - sqrt(1 - q), far = 2;
    const double xs[6] = { 0, pc, pc, NAN, pc, far }, ys[6] = { 0, pc / q, far, NAN, pc / q,
                                                              pc / q };
    memcpy(x, xs, sizeof xs);
    memcpy(y, ys, sizeof ys);
}

/* The figure of the grid's measured points (alpha-major: point a nb + b
 * at alphas[a], betas[b]). */
static enum jam_status phase_figure(jam_figure *fig, const struct jam_nasch_params *model,
                                    size_t n, size_t na, const double *alphas, size_t nb,
                                    const double *betas, const double *current,
                                    const double *current_se, const double *density, char *why,
                                    size_t len)
{
    const size_t cells = na * nb;
    double *ax = jam_figure_take(fig, na), *by = jam_figure_take(fig, nb);
    double *zj = jam_figure_take(fig, cells), *zd = jam_figure_take(fig, cells),
           *ze = jam_figure_take(fig, cells), *zr = jam_figure_take(fig, cells);
    const size_t cap = 6 * cells + 6;
    double *mx = jam_figure_take(fig, cap), *my = jam_figure_take(fig, cap);
    double *ex = jam_figure_take(fig, 6), *ey = jam_figure_take(fig, 6);
    bool *plateau = calloc(cells, sizeof *plateau);
    if (!ax || !by || !zj || !zd || !ze || !zr || !mx || !my || !ex || !ey || !plateau) {
        free(plateau);
        return jam_figure_nomem(why, len);
    }
    memcpy(ax, alphas, na * sizeof *ax);
    memcpy(by, betas, nb * sizeof *by);
    /* The maps' rows are beta's, their columns alpha's. */
    bool exact = model != NULL;
    double jmax = 0, jtop = 0;
    for (size_t a = 0; a < na; a++)
        for (size_t b = 0; b < nb; b++) {
            size_t i = a * nb + b, k = b * na + a;
            zj[k] = current[i];
            zd[k] = density[i];
            exact = exact && jam_open_predicted_current(model, alphas[a], betas[b], &ze[k]);
            jmax = isfinite(zj[k]) && zj[k] > jmax ? zj[k] : jmax;
        }
    jtop = jmax;
    for (size_t k = 0; exact && k < cells; k++) {
        jtop = ze[k] > jtop ? ze[k] : jtop;
        size_t a = k % na, b = k / na;
        double se = current_se[a * nb + b];
        zr[k] = se > 0 ? (zj[k] - ze[k]) / se : NAN;
    }
    /* Measured: the plateau's edge, and the jump of the bulk density
     * outside it (at the plateau's density, the midpoint of a road
     * whose middle jumps from low to high). */
    struct grid g = { na, nb, ax, by };
    double rho_mid = 0;
    size_t on = 0;
    for (size_t k = 0; k < cells; k++)
        if ((plateau[k] = isfinite(zj[k]) && zj[k] >= PLATEAU * jmax) && isfinite(zd[k])) {
            rho_mid += zd[k];
            on++;
        }
    rho_mid = on ? rho_mid / (double)on : 0.5;
    size_t m = contour(&g, zj, NULL, PLATEAU * jmax, mx, my);
    m += contour(&g, zd, plateau, rho_mid, mx + m, my + m);
    free(plateau);

    struct jam_plot_series *lines = fig->series;
    size_t line_count = 0;
    if (exact) {
        exact_boundaries(model->p, ex, ey);
        lines[line_count++] = line("exact phase boundaries", 6, ex, ey, 0, true);
    }
    lines[line_count++] = line("measured: where J reaches 98% of its largest value, and "
                               "where the bulk density jumps", m, mx, my, 2, false);
    struct jam_plot_map base = { NULL, na, nb, ax, by, NULL, 0, 0, JAM_MAP_SEQUENTIAL, lines,
                                 line_count };
    struct jam_plot_map *maps = fig->maps;
    size_t count = 0;
    maps[count] = base;
    maps[count].title = "current J, measured";
    maps[count].z = zj;
    maps[count].zmax = jtop > 0 ? jtop : 1;
    count++;
    if (exact) {
        maps[count] = base;
        maps[count].title = "current J, exact";
        maps[count].z = ze;
        maps[count].zmax = jtop > 0 ? jtop : 1;
        count++;
    }
    maps[count] = base;
    maps[count].title = "bulk density (the middle half)";
    maps[count].z = zd;
    maps[count].zmax = 1;
    count++;
    if (exact) {
        maps[count] = base;
        maps[count].title = "(measured " SYM_MINUS " exact) / standard error";
        maps[count].z = zr;
        maps[count].zmin = -4;
        maps[count].zmax = 4;
        maps[count].scale = JAM_MAP_DIVERGING;
        count++;
    }
    if (model && (model->vmax != 1 || model->p != 0))
        snprintf(fig->title, sizeof fig->title, "open road, NaSch V = %u, p = %g, N = %zu",
                 model->vmax, model->p, n);
    else if (model)
        snprintf(fig->title, sizeof fig->title, "open road, slow model, N = %zu", n);
    else
        snprintf(fig->title, sizeof fig->title, "open road, N = %zu", n);
    struct jam_plot *plot = &fig->plot;
    plot->title = fig->title;
    plot->xlabel = "entry rate " SYM_ALPHA;
    plot->ylabel = "exit rate " SYM_BETA;
    plot->maps = maps;
    plot->map_count = count;
    plot->map_columns = 2;
    return JAM_OK;
}

/* Rates A:B:STEP as the CLI's sweep has them by default. */
static void default_rates(double *r, size_t *count)
{
    *count = 20;
    for (size_t i = 0; i < 20; i++)
        r[i] = 0.05 * (double)(i + 1);
}

static bool increasing(const double *r, size_t count)
{
    for (size_t i = 0; i < count; i++)
        if (!(r[i] > 0 && r[i] <= 1) || (i && !(r[i] > r[i - 1])))
            return false;
    return count > 0 && count <= RATES_MAX;
}

enum jam_status jam_figure_phase_plot(jam_figure *fig, const struct jam_figure_config *cfg,
                                      const struct jam_run_options *opt, char *why, size_t len)
{
    double da[20], db[20];
    size_t na = cfg->alpha_count, nb = cfg->beta_count;
    const double *alphas = cfg->alphas, *betas = cfg->betas;
    if (!na)
        default_rates(da, &na), alphas = da;
    if (!nb)
        default_rates(db, &nb), betas = db;
    if (!increasing(alphas, na) || !increasing(betas, nb)) {
        snprintf(why, len, "the phase diagram's rates: increasing, in (0, 1], at most %d an "
                 "axis", RATES_MAX);
        return JAM_EINVAL;
    }
    const size_t n = cfg->n ? cfg->n : 400;
    struct jam_sweep_config sc;
    jam_sweep_config_defaults(&sc);
    sc.kind = JAM_SWEEP_OPEN;
    sc.nasch = open_model(cfg);
    sc.n = n;
    sc.seeds = cfg->seeds;
    sc.steps = cfg->steps ? cfg->steps : 100 * (uint64_t)n;
    sc.warmup = sc.steps / 2;
    sc.alphas = alphas;
    sc.betas = betas;
    sc.alpha_count = na;
    sc.beta_count = nb;
    jam_sweep *sw = NULL;
    enum jam_status st = jam_sweep_create(&sc, &sw);
    if (st == JAM_OK)
        st = jam_sweep_run(sw, opt);
    const size_t cells = na * nb;
    double *j = st == JAM_OK ? calloc(3 * cells, sizeof *j) : NULL;
    struct jam_sweep_open *one = st == JAM_OK ? calloc(cfg->seeds, sizeof *one) : NULL;
    if (st == JAM_OK && (!j || !one))
        st = JAM_ENOMEM;
    for (size_t i = 0; st == JAM_OK && i < cells; i++) {
        for (uint64_t s = 0; s < cfg->seeds; s++)
            one[s] = *jam_sweep_open_result(sw, i * cfg->seeds + s);
        struct jam_sweep_open mean;
        jam_sweep_open_mean(one, (size_t)cfg->seeds, &mean);
        j[i] = mean.current;
        j[cells + i] = mean.current_se;
        j[2 * cells + i] = mean.bulk_density;
    }
    jam_sweep_destroy(sw);
    free(one);
    if (st != JAM_OK) {
        free(j);
        snprintf(why, len, "%s", jam_strerror(st));
        return st;
    }
    st = phase_figure(fig, &sc.nasch, n, na, alphas, nb, betas, j, j + cells, j + 2 * cells,
                      why, len);
    free(j);
    return st;
}

/* The sorted distinct values of v[0..count), at most RATES_MAX (0: more,
 * or one not a rate). */
static size_t distinct(const double *v, size_t count, double *out)
{
    size_t n = 0;
    for (size_t i = 0; i < count; i++) {
        if (!(v[i] > 0 && v[i] <= 1))
            return 0;
        size_t k = 0;
        while (k < n && out[k] < v[i])
            k++;
        if (k < n && out[k] == v[i])
            continue;
        if (n == RATES_MAX)
            return 0;
        memmove(out + k + 1, out + k, (n - k) * sizeof *out);
        out[k] = v[i];
        n++;
    }
    return n;
}

static size_t index_of(const double *v, size_t n, double x)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (v[mid] < x)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

enum jam_status jam_figure_from_phase(const struct jam_nasch_params *model, size_t n,
                                      size_t count, const double *alpha, const double *beta,
                                      const double *current, const double *current_se,
                                      const double *bulk_density, jam_figure **out, char *why,
                                      size_t len)
{
    *out = NULL;
    double *alphas = calloc(RATES_MAX, sizeof *alphas), *betas = calloc(RATES_MAX, sizeof *betas);
    double *grid = NULL;
    jam_figure *fig = NULL;
    enum jam_status st = JAM_ENOMEM;
    if (!alphas || !betas)
        goto done;
    size_t na = distinct(alpha, count, alphas), nb = distinct(beta, count, betas);
    st = JAM_EINVAL;
    if (!count || !na || !nb || na * nb != count) {
        snprintf(why, len, "the points do not fill a grid of rates in (0, 1], each once, at "
                 "most %d an axis", RATES_MAX);
        goto done;
    }
    st = JAM_ENOMEM;
    if (!(grid = malloc(3 * count * sizeof *grid)) || !(fig = calloc(1, sizeof *fig)))
        goto done;
    for (size_t i = 0; i < count; i++)
        grid[i] = NAN;
    for (size_t i = 0; i < count; i++) {
        size_t k = index_of(alphas, na, alpha[i]) * nb + index_of(betas, nb, beta[i]);
        if (!isnan(grid[k])) {
            snprintf(why, len, "alpha %g, beta %g given twice", alpha[i], beta[i]);
            st = JAM_EINVAL;
            goto done;
        }
        if (!isfinite(current[i]) || !(current_se[i] >= 0) || !isfinite(current_se[i]) ||
            !(bulk_density[i] >= 0 && bulk_density[i] <= 1) || current[i] < 0) {
            snprintf(why, len, "alpha %g, beta %g: a current, its error or a density that is "
                     "not a finite measurement", alpha[i], beta[i]);
            st = JAM_EINVAL;
            goto done;
        }
        grid[k] = current[i];
        grid[count + k] = current_se[i];
        grid[2 * count + k] = bulk_density[i];
    }
    st = phase_figure(fig, model, n, na, alphas, nb, betas, grid, grid + count,
                      grid + 2 * count, why, len);
done:
    if (st == JAM_ENOMEM)
        jam_figure_nomem(why, len);
    if (st == JAM_OK)
        *out = fig;
    else
        jam_figure_destroy(fig);
    free(alphas);
    free(betas);
    free(grid);
    return st;
}
