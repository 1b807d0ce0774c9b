/* jamscope print: the configurations t = 0..T, one line each, in the form
 * of the paper's figures: "0011011100010  t=0". */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char help[] =
    "usage: jamscope print --init SPEC [OPTIONS]\n\n"
    "Prints T+1 lines; line t is the configuration at time t, site 0 first,\n"
    "then two spaces and t=<t>, as in the paper's figures; with tracers, each\n"
    "adds \"  y=<position>  S=<S(t)>\" (position at the start of step t, the\n"
    "signed sum of its first t jumps).  The random model with V > 1 prints each\n"
    "car's speed (0..9, then a.. for 10..) and '.' for an empty site.\n\n"
    "-o FILE.rle (or --format rle) writes the same rows as one pattern in\n"
    "Golly's RLE, time going down (a road: its K rows a step, an empty row\n"
    "between steps; tracers are not drawn), with rule W184 (W226 for --dual)\n"
    "for the slow model (and nasch at V = 1, p = 0: rule 184), none for the\n"
    "random models, on a torus of N cells for a ring: Golly and bgolly\n"
    "open and run it.  With the default --steps 0 it is the initial\n"
    "configuration alone.\n\n"
    CLI_RUN_HELP
    "  -h, --help           this text\n";

/* A car's speed as one character: 0..9, then a, b, ... */
static char speed_char(unsigned v)
{
    return (char)(v < 10 ? '0' + v : 'a' + (v - 10));
}

/* The N sites of a configuration as '0'/'1', site 0 first. */
static void format_line(const jam_ring *ring, char *line)
{
    const uint64_t *w = jam_ring_words(ring);
    size_t n = jam_ring_sites(ring);
    for (size_t x = 0; x < n; x++)
        line[x] = (char)('0' + ((w[x >> 6] >> (x & 63)) & 1));
}

int cmd_print(int argc, char **argv)
{
    static const struct option longopts[] = {
        CLI_RUN_LONG_OPTIONS,
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct cli_run run;
    cli_run_defaults(&run);
    int opt;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h" CLI_RUN_SHORT_OPTIONS, longopts,
                              NULL)) != -1) {
        if (opt == 'h') {
            cli_help(help);
            return CLI_OK;
        }
        if (opt == '?' || opt == ':')
            return cli_bad_option("print", opt, argv);
        int rc = cli_run_option(&run, opt, optarg);
        if (rc != CLI_OK)
            return rc == 1 ? cli_bad_option("print", '?', argv) : rc;
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "print", "unexpected argument '%s'", argv[optind]);
    enum jam_format format;
    int rc = cli_format_pick("print", run.output, run.format,
                             JAM_FORMAT_BIT(TXT) | JAM_FORMAT_BIT(RLE), JAM_FORMAT_TXT, &format);
    if (rc != CLI_OK)
        return rc;
    rc = cli_run_finish(&run, 2);
    if (rc != CLI_OK) {
        cli_run_release(&run);
        return rc;
    }

    jam_sim *sim;
    if ((rc = cli_sim_open(&run, &sim)) != CLI_OK) {
        cli_run_release(&run);
        return rc;
    }
    cli_sim_share_steps(sim, &run);
    /* A road prints its rows joined by '/', row 0 first. */
    size_t rows = run.road ? (size_t)run.rows : 1;
    size_t width = (size_t)run.sites * rows + rows - 1;
    char *line = malloc(width + 1);
    /* The random model's V > 1: the cars' speeds, not just where they are. */
    const struct jam_nasch_params *np = jam_sim_nasch(sim);
    uint8_t *speeds = np && np->vmax > 1 && !(format == JAM_FORMAT_RLE) ? malloc(run.sites) : NULL;
    struct cli_output out = { 0 };
    if (!line || (np && np->vmax > 1 && format != JAM_FORMAT_RLE && !speeds)) {
        rc = cli_fail(CLI_FAILED, "print", "out of memory");
        goto done;
    }
    if ((rc = cli_output_open(&out, run.output)) != CLI_OK)
        goto done;

    /* RLE: the rows printed as one pattern, time going down (a road's K
     * rows a step, an empty row between steps); Golly runs the slow
     * model's as Wolfram's rule 184 (its dual as 226), on a torus for a
     * ring. */
    const bool rle = format == JAM_FORMAT_RLE;
    struct cli_rle pattern;
    if (rle) {
        char rule[48] = "";
        const struct jam_rule_desc *d = jam_rule_describe(run.model.rule);
        unsigned wolfram = run.model.dual ? d->wolfram_dual : d->wolfram;
        if (!run.road && !run.random && wolfram)
            snprintf(rule, sizeof rule, "W%u", wolfram);
        if (rule[0] && !run.line)
            snprintf(rule + strlen(rule), sizeof rule - strlen(rule), ":T%llu,0",
                     (unsigned long long)run.sites);
        uint64_t height = (run.steps + 1) * rows + run.steps * (rows > 1 ? 1 : 0);
        cli_rle_begin(&pattern, out.fp, run.sites, height, run.line ? run.first : 0,
                      rule[0] ? rule : NULL);
    }

    bool ok = true;
    for (uint64_t t = 0;; t++) {
        if (run.road) {
            const jam_road *road = jam_sim_road(sim);
            for (size_t y = 0; y < rows; y++) {
                char *row = line + y * ((size_t)run.sites + 1);
                for (size_t x = 0; x < run.sites; x++)
                    row[x] = jam_road_get(road, x, y) ? '1' : '0';
                if (y + 1 < rows)
                    row[run.sites] = '/';
            }
        } else if (speeds) {
            if (jam_sim_speeds(sim, speeds) != JAM_OK) {
                cli_sim_failed(sim);
                ok = false;
                break;
            }
            const jam_ring *ring = jam_sim_ring(sim);
            for (size_t x = 0; x < run.sites; x++)
                line[x] = jam_ring_get(ring, x) ? speed_char(speeds[x]) : '.';
        } else {
            format_line(jam_sim_ring(sim), line);
        }
        if (rle) {
            if (t > 0 && rows > 1)
                cli_rle_row(&pattern, "", 0);
            for (size_t y = 0; y < rows; y++)
                cli_rle_row(&pattern, line + y * ((size_t)run.sites + 1), (size_t)run.sites);
            if (t == run.steps) {
                cli_rle_end(&pattern);
                break;
            }
            if (ferror(out.fp))
                break;
        } else {
            fwrite(line, 1, width, out.fp);
            fprintf(out.fp, "  t=%llu", (unsigned long long)(run.start + t));
            for (size_t i = 0; i < run.tracers; i++)
                fprintf(out.fp, "  y=%lld  S=%lld", (long long)jam_sim_tracer(sim, i)->y,
                        (long long)jam_sim_tracer(sim, i)->s);
            /* A failed write leaves the stream's error flag set, which
             * cli_output_close reports; there is no point going on. */
            if (fputc('\n', out.fp) == EOF || t == run.steps)
                break;
        }
        if (jam_sim_step(sim, 1) != JAM_OK) {
            cli_sim_failed(sim);
            ok = false;
            break;
        }
    }
    rc = cli_output_close(&out, ok);
done:
    free(line);
    free(speeds);
    jam_sim_destroy(sim);
    cli_run_release(&run);
    return rc;
}
