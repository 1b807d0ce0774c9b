/*
 * jamscope sweep --lattice open: the open road's (alpha, beta) grid, each
 * point a road of N sites from empty, run on the library's sweep engine
 * (JAM_SWEEP_OPEN) on every core, and its CSV: one row a grid cell,
 * alpha,beta,seeds,current,current_se,bulk_density,bulk_density_se (the
 * mean over seeds 1..S and its standard error), then predicted_current
 * where the literature has it (V = 1), and the run's N,vmax,p,p0 (p0
 * empty without slow-to-start), for plot phase --from; or that grid's
 * phase diagram (-o FILE.png|.pdf|.svg).
 *
 * In parts as the density sweep is: --shard I/N takes the cells c with
 * c mod N = I - 1 (all their seeds), --merge checks the shards (one
 * sweep's, each once, every row the row that sweep writes) and joins
 * them, and under mpirun the ranks share the points and rank 0 writes.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jam_config.h"
#include "sweep_mpi.h"
#include "sweep_open.h"
#include "sweep_parts.h"

#define OPEN_ROW_MAX 512

/* A sweep's grid: its options and rates, and each cell's means. */
struct open_grid {
    struct jam_nasch_params model;
    size_t n;
    uint64_t seeds, steps, warmup;
    double a_first, a_step, b_first, b_step;
    size_t na, nb;
    double *alphas, *betas;
    struct jam_sweep_open *cells; /* na * nb, alpha-major */
};

static const char header[] = "alpha,beta,seeds,current,current_se,bulk_density,"
                             "bulk_density_se,predicted_current,N,vmax,p,p0\n";

static void grid_free(struct open_grid *g)
{
    free(g->alphas);
    free(g->betas);
    free(g->cells);
}

/* The rates first + i step, i < count, as the sweep has them. */
static double *rates_of(double first, double step, size_t count)
{
    double *r = malloc(count * sizeof *r);
    for (size_t i = 0; r && i < count; i++)
        r[i] = first + (double)i * step;
    return r;
}

static int parse_rates(const char *what, const char *text, double *first, double *step,
                       size_t *count)
{
    char why[256];
    if (jam_parse_rates(text, strlen(text), 100000, first, step, count, why, sizeof why) !=
        JAM_OK)
        return cli_fail(CLI_USAGE, what, "%s", why);
    return CLI_OK;
}

/* The grid's rates and cells, from its first rates and steps. */
static bool grid_alloc(struct open_grid *g)
{
    g->alphas = rates_of(g->a_first, g->a_step, g->na);
    g->betas = rates_of(g->b_first, g->b_step, g->nb);
    size_t cells = g->na * g->nb;
    g->cells = calloc(cells ? cells : 1, sizeof *g->cells);
    return g->alphas && g->betas && g->cells;
}

/* The options that make the sweep what it is, as one line, every number
 * to the last bit. */
static void identity(const struct open_grid *g, char *buf, size_t len)
{
    snprintf(buf, len, "lattice=open N=%zu alpha=%.17g+%.17g*%zu beta=%.17g+%.17g*%zu "
             "seeds=%llu steps=%llu warmup=%llu vmax=%u p=%.17g p0=%.17g sts=%d", g->n,
             g->a_first, g->a_step, g->na, g->b_first, g->b_step, g->nb,
             (unsigned long long)g->seeds, (unsigned long long)g->steps,
             (unsigned long long)g->warmup, g->model.vmax, g->model.p, g->model.p0,
             g->model.slow_to_start ? 1 : 0);
}

static int field(char *buf, size_t len, double x)
{
    return isfinite(x) ? snprintf(buf, len, ",%.12g", x) : snprintf(buf, len, ",");
}

/* Cell c's rates, as the sweep computes them. */
static double alpha_of(const struct open_grid *g, size_t c)
{
    return g->a_first + (double)(c / g->nb) * g->a_step;
}

static double beta_of(const struct open_grid *g, size_t c)
{
    return g->b_first + (double)(c % g->nb) * g->b_step;
}

/* Cell c's row, without its newline. */
static void format_row(const struct open_grid *g, size_t c, const struct jam_sweep_open *m,
                       char *buf, size_t len)
{
    double alpha = alpha_of(g, c), beta = beta_of(g, c), j;
    bool exact = jam_open_predicted_current(&g->model, alpha, beta, &j);
    int at = snprintf(buf, len, "%.12g,%.12g,%llu", alpha, beta, (unsigned long long)g->seeds);
    const double v[5] = { m->current, m->current_se, m->bulk_density, m->bulk_density_se,
                          exact ? j : NAN };
    for (int k = 0; k < 5 && at > 0 && (size_t)at < len; k++)
        at += field(buf + at, len - (size_t)at, v[k]);
    if (at > 0 && (size_t)at < len)
        at += snprintf(buf + at, len - (size_t)at, ",%zu,%u", g->n, g->model.vmax);
    if (at > 0 && (size_t)at < len)
        at += field(buf + at, len - (size_t)at, g->model.p);
    if (at > 0 && (size_t)at < len)
        field(buf + at, len - (size_t)at, g->model.slow_to_start ? g->model.p0 : NAN);
}

/* The CSV, of every cell or of one shard's. */
static bool write_csv(FILE *fp, const struct open_grid *g, uint64_t shard, uint64_t shards)
{
    fputs(header, fp);
    char row[OPEN_ROW_MAX];
    for (size_t c = 0; c < g->na * g->nb; c++)
        if (!shard || c % shards == shard - 1) {
            format_row(g, c, &g->cells[c], row, sizeof row);
            fprintf(fp, "%s\n", row);
        }
    return true;
}

/* The phase diagram of the grid (plot phase --from's figure). */
static bool write_plot(FILE *fp, enum jam_format format, const struct open_grid *g,
                       const struct jam_figure_style *style)
{
#if JAM_HAS_CAIRO
    const size_t cells = g->na * g->nb;
    double *v = malloc(5 * cells * sizeof *v);
    if (!v) {
        cli_fail(CLI_FAILED, "sweep", "out of memory");
        return false;
    }
    for (size_t c = 0; c < cells; c++) {
        v[c] = g->alphas[c / g->nb];
        v[cells + c] = g->betas[c % g->nb];
        v[2 * cells + c] = g->cells[c].current;
        v[3 * cells + c] = g->cells[c].current_se;
        v[4 * cells + c] = g->cells[c].bulk_density;
    }
    char why[200];
    jam_figure *fig = NULL;
    enum jam_status st = jam_figure_from_phase(&g->model, g->n, cells, v, v + cells,
                                               v + 2 * cells, v + 3 * cells, v + 4 * cells,
                                               &fig, why, sizeof why);
    free(v);
    if (st == JAM_OK) {
        struct jam_plot *plot = jam_figure_plot(fig);
        plot->style = style;
        st = jam_plot_write(plot, (enum jam_figure_format)cli_figure_format(format), fp, why,
                            sizeof why);
    }
    jam_figure_destroy(fig);
    if (st != JAM_OK)
        cli_fail(st == JAM_EINVAL ? CLI_USAGE : CLI_FAILED, "sweep", "%s", why);
    return st == JAM_OK;
#else
    (void)fp;
    (void)format;
    (void)g;
    (void)style;
    cli_fail(CLI_FAILED, "sweep", "this jamscope was built without cairo: no plots");
    return false;
#endif
}

static int write_output(const struct open_grid *g, const char *output, enum jam_format format,
                        const struct jam_figure_style *style, uint64_t shard, uint64_t shards,
                        const char *id)
{
    struct cli_output out;
    int rc = cli_output_open(&out, output);
    if (rc != CLI_OK)
        return rc;
    bool ok;
    if (format == JAM_FORMAT_CSV) {
        /* A shard's CSV starts with the line --merge checks it by. */
        if (shard)
            fprintf(out.fp, "# jamscope sweep shard %llu/%llu: %s\n", (unsigned long long)shard,
                    (unsigned long long)shards, id);
        ok = write_csv(out.fp, g, shard, shards);
    } else {
        ok = write_plot(out.fp, format, g, style);
    }
    rc = cli_output_close(&out, ok);
    return ok ? rc : CLI_FAILED;
}

/* Runs this process's points (its shard's cells, its MPI rank's share)
 * and, on the writing rank, averages each cell over its seeds. */
static int run_grid(struct open_grid *g, const struct sweep_open_options *o, bool *writer)
{
    struct jam_sweep_config cfg;
    jam_sweep_config_defaults(&cfg);
    cfg.kind = JAM_SWEEP_OPEN;
    cfg.nasch = g->model;
    cfg.n = g->n;
    cfg.seeds = g->seeds;
    cfg.steps = g->steps;
    cfg.warmup = g->warmup;
    cfg.alphas = g->alphas;
    cfg.betas = g->betas;
    cfg.alpha_count = g->na;
    cfg.beta_count = g->nb;
    jam_sweep *sw = NULL;
    enum jam_status st = jam_sweep_create(&cfg, &sw);
    if (st != JAM_OK)
        return cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "sweep", "%s",
                        jam_strerror(st));
    const size_t total = jam_sweep_points(sw), cells = g->na * g->nb;
    uint8_t *skip = calloc(total ? total : 1, 1);
    struct jam_sweep_open *points = calloc(total ? total : 1, sizeof *points);
    int rc = skip && points ? CLI_OK : cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; rc == CLI_OK && i < total; i++)
        skip[i] = o->shard && (i / g->seeds) % o->shards != o->shard - 1;
    struct sweep_mpi mpi = { 0, 1 };
    if (rc == CLI_OK)
        rc = sweep_mpi_begin_points(&mpi, total, skip);
    for (size_t i = 0; rc == CLI_OK && i < total; i++)
        if (skip[i])
            jam_sweep_skip(sw, i);
    if (rc == CLI_OK) {
        struct jam_run_options opt;
        jam_run_options_defaults(&opt);
        opt.threads = o->threads;
        if ((st = jam_sweep_run(sw, &opt)) != JAM_OK)
            rc = cli_fail(CLI_FAILED, "sweep", "%s", jam_strerror(st));
    }
    for (size_t i = 0; rc == CLI_OK && i < total; i++)
        if (!skip[i])
            points[i] = *jam_sweep_open_result(sw, i);
    if (rc == CLI_OK)
        rc = sweep_mpi_gather_points(&mpi, points, sizeof *points, total);
    *writer = mpi.rank == 0;
    sweep_mpi_end(&mpi);
    for (size_t c = 0; rc == CLI_OK && *writer && c < cells; c++)
        jam_sweep_open_mean(points + c * g->seeds, (size_t)g->seeds, &g->cells[c]);
    jam_sweep_destroy(sw);
    free(skip);
    free(points);
    return rc;
}

int sweep_open(const struct sweep_open_options *o)
{
    if (!o->n || o->n < 2)
        return cli_fail(CLI_USAGE, "-N", "give the road's length (at least 2 sites)");
    if (!o->steps)
        return cli_fail(CLI_USAGE, "--steps", "the open road's sweep needs --steps T");
    if (o->warmup > o->steps)
        return cli_fail(CLI_USAGE, "--warmup", "T0 is past the last step T");
    if (!o->alpha || !o->beta)
        return cli_fail(CLI_USAGE, o->alpha ? "--beta" : "--alpha",
                        "give the grid as --alpha A:B:STEP --beta A:B:STEP");
    if (o->shard && o->format != JAM_FORMAT_CSV)
        return cli_fail(CLI_USAGE, "--shard", "a shard is a .csv file, merged with --merge");
    struct open_grid g = { .model = o->model, .n = o->n, .seeds = o->seeds, .steps = o->steps,
                           .warmup = o->warmup };
    int rc = parse_rates("--alpha", o->alpha, &g.a_first, &g.a_step, &g.na);
    if (rc == CLI_OK)
        rc = parse_rates("--beta", o->beta, &g.b_first, &g.b_step, &g.nb);
    if (rc == CLI_OK && !grid_alloc(&g))
        rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
    bool writer = true;
    if (rc == CLI_OK)
        rc = run_grid(&g, o, &writer);
    char id[1024];
    identity(&g, id, sizeof id);
    if (rc == CLI_OK && writer)
        rc = write_output(&g, o->output, o->format, o->style, o->shard, o->shards, id);
    grid_free(&g);
    return rc;
}

/* ---- merging ----------------------------------------------------------- */

static bool word(const char **s, const char *key, char *value, size_t len)
{
    size_t k = strlen(key), n;
    if (strncmp(*s, key, k) != 0 || (*s)[k] != '=')
        return false;
    *s += k + 1;
    n = strcspn(*s, " ");
    if (n == 0 || n >= len)
        return false;
    memcpy(value, *s, n);
    value[n] = '\0';
    *s += n;
    if (**s == ' ')
        (*s)++;
    return true;
}

/* A number as the identity prints it (%.17g), or an integer (%llu):
 * what it prints back as, and nothing else. */
static bool exact_real(const char *text, double *out)
{
    char *end, back[40];
    *out = strtod(text, &end);
    if (*end || !isfinite(*out))
        return false;
    snprintf(back, sizeof back, "%.17g", *out);
    return strcmp(back, text) == 0;
}

static bool exact_u64(const char *text, uint64_t max, uint64_t *out)
{
    return cli_canonical_u64(text, out) && *out <= max;
}

/* "F+S*C": the first rate, the step and the count. */
static bool rate_words(const char *text, double *first, double *step, size_t *count)
{
    char a[40], b[40], c[24];
    const char *plus = strchr(text, '+'), *star = plus ? strchr(plus, '*') : NULL;
    uint64_t k;
    if (!plus || !star || (size_t)(plus - text) >= sizeof a ||
        (size_t)(star - plus - 1) >= sizeof b || strlen(star + 1) >= sizeof c)
        return false;
    snprintf(a, sizeof a, "%.*s", (int)(plus - text), text);
    snprintf(b, sizeof b, "%.*s", (int)(star - plus - 1), plus + 1);
    snprintf(c, sizeof c, "%s", star + 1);
    if (!exact_real(a, first) || !exact_real(b, step) || !exact_u64(c, 100000, &k) || !k)
        return false;
    *count = (size_t)k;
    /* Every rate of the grid in (0, 1]. */
    return *first > 0 && *step >= 0 && (k == 1 || *step > 0) &&
           *first + (double)(k - 1) * *step <= 1 + 1e-9;
}

static int grid_from_identity(void *ctx, const char *id, char *why, size_t len)
{
    struct open_grid *g = ctx;
    char v[11][64];
    static const char *const keys[11] = { "lattice", "N", "alpha", "beta", "seeds", "steps",
                                          "warmup", "vmax", "p", "p0", "sts" };
    const char *s = id;
    for (int k = 0; k < 11; k++)
        if (!word(&s, keys[k], v[k], sizeof v[k])) {
            snprintf(why, len, "%s= expected", keys[k]);
            return CLI_USAGE;
        }
    uint64_t n, seeds, steps, warmup, vmax, sts;
    double p, p0;
    bool ok = strcmp(v[0], "open") == 0 && !*s && exact_u64(v[1], JAM_RING_MAX_SITES, &n) &&
              n >= 2 && rate_words(v[2], &g->a_first, &g->a_step, &g->na) &&
              rate_words(v[3], &g->b_first, &g->b_step, &g->nb) &&
              exact_u64(v[4], 1u << 20, &seeds) && seeds >= 1 &&
              exact_u64(v[5], UINT64_C(1) << 62, &steps) && steps >= 1 &&
              exact_u64(v[6], steps, &warmup) && exact_u64(v[7], JAM_NASCH_VMAX, &vmax) &&
              vmax >= 1 && exact_real(v[8], &p) && p >= 0 && p <= 1 &&
              exact_real(v[9], &p0) && p0 >= 0 && p0 <= 1 && exact_u64(v[10], 1, &sts) &&
              g->na * g->nb <= 1000000;
    if (!ok) {
        snprintf(why, len, "not an open road's sweep line (a field out of range, or more "
                 "than 10^6 cells)");
        return CLI_USAGE;
    }
    jam_nasch_params_defaults(&g->model);
    g->model.vmax = (unsigned)vmax;
    g->model.p = p;
    g->model.p0 = p0;
    g->model.slow_to_start = sts;
    g->n = (size_t)n;
    g->seeds = seeds;
    g->steps = steps;
    g->warmup = warmup;
    /* Nothing allocated for what the line claims: the rows, once read,
     * are the grid's cells. */
    return CLI_OK;
}

static const char *grid_header(void *ctx)
{
    (void)ctx;
    return header;
}

static size_t grid_rows(void *ctx)
{
    const struct open_grid *g = ctx;
    return g->na * g->nb;
}

/* Row c read back: its measurements parsed, the row formatted again from
 * them and the grid, and the two compared byte for byte; into cells[c]
 * once they are allocated. */
static bool grid_row(void *ctx, size_t c, const char *row, char *why, size_t len)
{
    struct open_grid *g = ctx;
    char copy[OPEN_ROW_MAX], *f[14], again[OPEN_ROW_MAX];
    if (strlen(row) >= sizeof copy) {
        snprintf(why, len, "longer than a row of this sweep");
        return false;
    }
    snprintf(copy, sizeof copy, "%s", row);
    if (sweep_split(copy, ',', f, 13) != 12) {
        snprintf(why, len, "not 12 fields");
        return false;
    }
    double v[4];
    for (int k = 0; k < 4; k++) {
        char *end;
        v[k] = strtod(f[3 + k], &end);
        if (!f[3 + k][0] || *end || !isfinite(v[k]) || v[k] < 0 || (k >= 2 && v[k] > 1)) {
            snprintf(why, len, "field %d ('%s') is not a measurement", 4 + k, f[3 + k]);
            return false;
        }
    }
    struct jam_sweep_open m = { v[0], v[1], v[2], v[3] };
    format_row(g, c, &m, again, sizeof again);
    if (strcmp(again, row) != 0) {
        snprintf(why, len, "not the row this sweep writes for cell %zu (alpha %.12g, beta "
                 "%.12g): expected '%s'", c, alpha_of(g, c), beta_of(g, c), again);
        return false;
    }
    if (g->cells)
        g->cells[c] = m;
    return true;
}

bool sweep_open_is_shard(const char *identity)
{
    return strncmp(identity, "lattice=open ", 13) == 0;
}

int sweep_open_merge(char **paths, size_t count, const char *output, enum jam_format format,
                     const struct jam_figure_style *style)
{
    struct open_grid g = { 0 };
    const struct sweep_shape shape = { &g, grid_from_identity, grid_header, grid_rows,
                                       grid_row };
    char **rows = NULL;
    size_t total = 0;
    int rc = sweep_merge_rows(paths, count, &shape, &rows, &total);
    if (rc == CLI_OK && !grid_alloc(&g))
        rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
    char why[8];
    for (size_t i = 0; rc == CLI_OK && i < total; i++)
        grid_row(&g, i, rows[i], why, sizeof why);
    for (size_t i = 0; rows && i < total; i++)
        free(rows[i]);
    free(rows);
    if (rc == CLI_OK)
        rc = write_output(&g, output, format, style, 0, 0, NULL);
    grid_free(&g);
    return rc;
}
