/*
 * cli_stream: a command's run into its sink through jam_sim_run, with the
 * terminal's percentage and the failure said in the CLI's one line.
 */
#include <stdio.h>
#include <unistd.h>

#include "cli.h"
#include "jamscope_render.h"

int cli_parse_stream_threads(const char *text, unsigned *threads)
{
    uint64_t v;
    int rc = cli_parse_u64("--threads", text, 2, &v);
    if (rc == CLI_OK && v == 0)
        rc = cli_fail(CLI_USAGE, "--threads", "1 (everything in one thread) or 2 (simulate "
                      "while the previous frames are drawn)");
    if (rc == CLI_OK)
        *threads = (unsigned)v;
    return rc;
}

struct ticker {
    uint64_t shown; /* the percentage on the terminal, +1; 0: none yet */
};

static bool tick(void *ctx, uint64_t done, uint64_t total)
{
    struct ticker *tk = ctx;
    uint64_t pct = done >= total ? 100 : 100 * done / total;
    if (pct + 1 != tk->shown) {
        fprintf(stderr, "\rjamscope: diagram: %3llu%%", (unsigned long long)pct);
        tk->shown = pct + 1;
    }
    return false;
}

int cli_stream(const struct cli_run *run, jam_sink *sink, struct cli_output *out)
{
    jam_sim *sim;
    int rc;
    if ((rc = cli_sim_open(run, &sim)) != CLI_OK) {
        if (out)
            cli_output_close(out, false);
        return rc;
    }
    struct ticker ticker = { 0 };
    struct jam_run_options opt;
    jam_run_options_defaults(&opt);
    opt.threads = run->threads;
    if (isatty(STDERR_FILENO) && run->steps >= 100000 && !run->road) {
        opt.progress = tick;
        opt.ctx = &ticker;
    }
    enum jam_run_part failed;
    enum jam_status st = jam_sim_run(sim, run->steps, sink, &opt, &failed);
    if (ticker.shown)
        fputs("\r                          \r", stderr);
    if (st == JAM_OK) {
        rc = out ? cli_output_close(out, true) : CLI_OK;
    } else {
        if (failed == JAM_RUN_SIM)
            rc = cli_sim_failed(sim);
        else if (!cli_reported())
            rc = cli_fail(CLI_FAILED, run->output, "%s", jam_sink_error(sink));
        else
            rc = CLI_FAILED;
        if (out)
            cli_output_close(out, false);
    }
    jam_sim_destroy(sim);
    return rc;
}
