/*
 * jamscope sweep --lattice open: the open road's (alpha, beta) grid, each
 * point a road of N sites from empty, run on the library's sweep engine
 * (JAM_SWEEP_OPEN) on every core, and its CSV: one row a grid cell,
 * alpha,beta,seeds,current,current_se,bulk_density,bulk_density_se (the
 * mean over seeds 1..S and its standard error), then predicted_current
 * where the literature has it (V = 1), and the run's N,vmax,p,p0 (p0
 * empty without slow-to-start), for plot phase --from.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_open.h"

static int parse_rates(const char *what, const char *text, double **out, size_t *count)
{
    double first, step = 0;
    char why[256];
    *count = 1;
    /* One rate, or A:B:STEP. */
    enum jam_status st = strchr(text, ':')
                             ? jam_parse_density_steps(text, strlen(text), 100000, &first,
                                                       &step, count, why, sizeof why)
                             : jam_parse_density(text, strlen(text), 0, &first, why,
                                                 sizeof why);
    if (st != JAM_OK)
        return cli_fail(CLI_USAGE, what, "%s", why);
    if (!(first > 0))
        return cli_fail(CLI_USAGE, what, "rates are in (0, 1]: start above 0");
    if (!(*out = malloc(*count * sizeof **out)))
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; i < *count; i++)
        (*out)[i] = first + (double)i * step;
    return CLI_OK;
}

static void field(FILE *fp, double x)
{
    if (isfinite(x))
        fprintf(fp, ",%.12g", x);
    else
        fputc(',', fp);
}

static void write_csv(FILE *fp, const struct sweep_open_options *o, const jam_sweep *sw,
                      const double *alphas, size_t na, const double *betas, size_t nb)
{
    fputs("alpha,beta,seeds,current,current_se,bulk_density,bulk_density_se,"
          "predicted_current,N,vmax,p,p0\n", fp);
    struct jam_sweep_open *cell = calloc(o->seeds, sizeof *cell);
    for (size_t a = 0; cell && a < na; a++)
        for (size_t b = 0; b < nb; b++) {
            for (uint64_t s = 0; s < o->seeds; s++)
                cell[s] = *jam_sweep_open_result(sw, (a * nb + b) * o->seeds + s);
            struct jam_sweep_open mean;
            jam_sweep_open_mean(cell, (size_t)o->seeds, &mean);
            double j;
            bool exact = jam_open_predicted_current(&o->model, alphas[a], betas[b], &j);
            fprintf(fp, "%.12g,%.12g,%llu", alphas[a], betas[b], (unsigned long long)o->seeds);
            field(fp, mean.current);
            field(fp, mean.current_se);
            field(fp, mean.bulk_density);
            field(fp, mean.bulk_density_se);
            field(fp, exact ? j : NAN);
            fprintf(fp, ",%zu,%u", o->n, o->model.vmax);
            field(fp, o->model.p);
            field(fp, o->model.slow_to_start ? o->model.p0 : NAN);
            fputc('\n', fp);
        }
    free(cell);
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
    double *alphas = NULL, *betas = NULL;
    size_t na = 0, nb = 0;
    int rc = parse_rates("--alpha", o->alpha, &alphas, &na);
    if (rc == CLI_OK)
        rc = parse_rates("--beta", o->beta, &betas, &nb);
    struct jam_sweep_config cfg;
    jam_sweep_config_defaults(&cfg);
    cfg.kind = JAM_SWEEP_OPEN;
    cfg.nasch = o->model;
    cfg.n = o->n;
    cfg.seeds = o->seeds;
    cfg.steps = o->steps;
    cfg.warmup = o->warmup;
    cfg.alphas = alphas;
    cfg.betas = betas;
    cfg.alpha_count = na;
    cfg.beta_count = nb;
    jam_sweep *sw = NULL;
    enum jam_status st = rc == CLI_OK ? jam_sweep_create(&cfg, &sw) : JAM_OK;
    if (rc == CLI_OK && st != JAM_OK)
        rc = cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "sweep", "%s",
                      jam_strerror(st));
    if (rc == CLI_OK) {
        struct jam_run_options opt;
        jam_run_options_defaults(&opt);
        opt.threads = o->threads;
        if ((st = jam_sweep_run(sw, &opt)) != JAM_OK)
            rc = cli_fail(CLI_FAILED, "sweep", "%s", jam_strerror(st));
    }
    struct cli_output out;
    if (rc == CLI_OK && (rc = cli_output_open(&out, o->output)) == CLI_OK) {
        write_csv(out.fp, o, sw, alphas, na, betas, nb);
        rc = cli_output_close(&out, true);
    }
    jam_sweep_destroy(sw);
    free(alphas);
    free(betas);
    return rc;
}
