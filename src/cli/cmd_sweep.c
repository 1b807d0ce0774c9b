/* jamscope sweep: the asymptotic velocity (and tracer speeds) over a grid
 * of densities and seeds, as CSV or as a plot with the theory curve and a
 * residual panel. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"
#include "sweep.h"

static const char help[] =
    "usage: jamscope sweep --densities A:B:STEP -N N --seeds S [OPTIONS] -o FILE\n\n"
    "For every density rho in A, A+STEP, ..., B and seed 1..S: a ring of N\n"
    "sites with exactly round(rho N) particles (random:m=M,seed=S), run to\n"
    "its periodic regime (or --steps T steps); its velocity and flow there.\n"
    "FILE.csv gets the columns rho,seed,velocity,flow,transient,period (with\n"
    "--tracer also tracer_forward,tracer_backward), then m,velocity_exact;\n"
    "FILE.png|.pdf|.svg gets the plot: mean velocity with its min-max band\n"
    "against density, the paper's curve, and the residual (measured minus\n"
    "theory).  Points run on all cores; the output does not depend on it.\n\n"
    "  --model slow|speedy  the model (default slow)\n"
    "  --dual               the dual map\n"
    "  -N, --sites N        ring size (required)\n"
    "  --densities A:B:STEP the densities (required)\n"
    "  --seeds S            seeds 1..S per density (default 1)\n"
    "  -T, --steps T        measure after T steps instead of the periodic regime\n"
    "  --tracer             also the tracers' exact speeds from site 0\n"
    "  --threads J          worker threads (default: all cores)\n"
    "  -o, --output FILE    .csv, .png, .pdf or .svg (required)\n"
    "  -h, --help           this text\n";

enum { OPT_MODEL_S = 5000, OPT_DUAL_S, OPT_DENS, OPT_SEEDS, OPT_TRACER_S, OPT_THREADS };

static double frac(uint64_t num, uint64_t den) { return den ? (double)num / (double)den : 0; }

static void write_csv(FILE *fp, const struct sweep *sw)
{
    fputs("rho,seed,velocity,flow,transient,period", fp);
    fputs(sw->tracers ? ",tracer_forward,tracer_backward,m,velocity_exact\n"
                      : ",m,velocity_exact\n", fp);
    for (size_t i = 0; i < sw->rho_count * (size_t)sw->seeds; i++) {
        const struct jam_sweep_result *r = &sw->results[i];
        double v = frac(r->v_num, r->v_den);
        fprintf(fp, "%.12g,%llu,%.12g,%.12g,", sw->rhos[i / sw->seeds],
                (unsigned long long)(1 + i % sw->seeds), v,
                (double)r->m / (double)sw->n * v);
        if (r->periodic)
            fprintf(fp, "%llu,%llu", (unsigned long long)r->transient,
                    (unsigned long long)r->period);
        else
            fputc(',', fp);
        if (sw->tracers) {
            if (r->tracers)
                fprintf(fp, ",%.12g,%.12g", (double)r->fw_num / (double)r->fw_den,
                        (double)r->bw_num / (double)r->bw_den);
            else
                fputs(",,", fp);
        }
        fprintf(fp, ",%llu,%llu/%llu\n", (unsigned long long)r->m,
                (unsigned long long)r->v_num, (unsigned long long)r->v_den);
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
            double v = frac(r->v_num, r->v_den);
            mean[d] += v / (double)sw->seeds;
            lo[d] = v < lo[d] ? v : lo[d];
            hi[d] = v > hi[d] ? v : hi[d];
            res[d] += (v - sweep_theory(&sw->model, (double)r->m / (double)sw->n)) /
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
    const char *theory = sw->model.rule == JAM_RULE_SLOW ? "min(1, 1/rho - 1)" : "1/rho - 1";
    struct jam_plot_series main_series[] = {
        { "measured (min-max band)", JAM_SERIES_BAND, nr, sw->rhos, mean, lo, hi, 1, false },
        { theory, JAM_SERIES_LINE, curve_n, cx, cy, NULL, NULL, 0, true },
    };
    struct jam_plot_series res_series[] = {
        { NULL, nr > 1 ? JAM_SERIES_LINE : JAM_SERIES_POINTS, nr, sw->rhos, res, NULL, NULL,
          1, false },
    };
    double top = sw->model.rule == JAM_RULE_SPEEDY ? 4 : 1.1;
    struct jam_plot plot = {
        .title = title, .xlabel = "density rho", .xmin = x0, .xmax = x1,
        .panels = { { "velocity v", 0, top, main_series, 2, false, true },
                    { "residual", 0, 0, res_series, 1, true, false } },
        .panel_count = 2,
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
        { "output", required_argument, NULL, 'o' },
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct sweep sw = { .model = { JAM_RULE_SLOW, false }, .seeds = 1 };
    const char *output = NULL, *densities = NULL;
    uint64_t v;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":hN:T:o:", longopts, NULL)) != -1) {
        switch (opt) {
        case 'h':
            fputs(help, stdout);
            return CLI_OK;
        case OPT_MODEL_S:
            if (jam_rule_from_name(optarg, &sw.model.rule) != JAM_OK)
                return cli_fail(CLI_USAGE, "--model", "unknown model '%s' (expected slow "
                                "or speedy)", optarg);
            break;
        case OPT_DUAL_S:
            sw.model.dual = true;
            break;
        case 'N':
            if ((rc = cli_parse_u64("-N", optarg, JAM_RING_MAX_SITES, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, "-N", "the ring needs at least one site");
            sw.n = (size_t)v;
            break;
        case OPT_DENS:
            densities = optarg;
            break;
        case OPT_SEEDS:
            if ((rc = cli_parse_u64("--seeds", optarg, 1u << 20, &sw.seeds)))
                return rc;
            if (sw.seeds == 0)
                return cli_fail(CLI_USAGE, "--seeds", "at least one seed");
            break;
        case 'T':
            if ((rc = cli_parse_u64("--steps", optarg, UINT64_C(1) << 40, &sw.steps)))
                return rc;
            break;
        case OPT_TRACER_S:
            sw.tracers = true;
            break;
        case OPT_THREADS:
            if ((rc = cli_parse_u64("--threads", optarg, 1024, &v)))
                return rc;
            sw.threads = (unsigned)v;
            break;
        case 'o':
            output = optarg;
            break;
        default:
            return cli_bad_option("sweep", opt, argv);
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "sweep", "unexpected argument '%s'", argv[optind]);
    if (!output)
        return cli_fail(CLI_USAGE, "sweep", "give the output with -o FILE.csv|.png|.pdf|.svg");
    if (!sw.n)
        return cli_fail(CLI_USAGE, "-N", "give the ring size");
    if (!densities)
        return cli_fail(CLI_USAGE, "--densities", "give the densities as A:B:STEP");
    const char *dot = strrchr(output, '.');
    bool csv = dot && strcmp(dot, ".csv") == 0;
#if JAM_HAS_CAIRO
    enum jam_figure_format format = JAM_FIGURE_PNG;
    if (!csv && jam_figure_format_of(output, &format) != JAM_OK)
        return cli_fail(CLI_USAGE, output, "expected a .csv, .png, .pdf or .svg file");
#else
    if (!csv)
        return cli_fail(CLI_USAGE, output, "this jamscope was built without cairo: .csv only");
#endif
    if ((rc = sweep_parse_densities(&sw, densities)) != CLI_OK)
        return rc;
    if ((rc = sweep_run(&sw)) != CLI_OK) {
        sweep_free(&sw);
        return rc;
    }
    struct cli_output out;
    if ((rc = cli_output_open(&out, output)) != CLI_OK) {
        sweep_free(&sw);
        return rc;
    }
    bool ok = true;
    if (csv) {
        write_csv(out.fp, &sw);
    } else {
#if JAM_HAS_CAIRO
        char title[96];
        snprintf(title, sizeof title, "%s%s, N = %zu, %llu seed%s", jam_rule_name(sw.model.rule),
                 sw.model.dual ? " (dual)" : "", sw.n, (unsigned long long)sw.seeds,
                 sw.seeds == 1 ? "" : "s");
        ok = write_plot(out.fp, format, &sw, title) == CLI_OK;
#endif
    }
    rc = cli_output_close(&out, ok);
    sweep_free(&sw);
    return ok ? rc : CLI_FAILED;
}
