/* jamscope check: verify the paper's claims and print them as a table. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cli.h"

static const char help[] =
    "usage: jamscope check [--max-n N] [--seed S] [--no-random]\n\n"
    "Verifies the claims of sections 2 and 4 of the paper on every\n"
    "configuration of every ring of 1..N sites (all 2^N of each size) and on\n"
    "random rings of up to 100003 sites, those of section 3 on windows of\n"
    "the unbounded line (Sturmian configurations of 117 densities and\n"
    "phases, every small configuration with tagged particles), those of\n"
    "section 5 on every road of up to 16 sites under four readings of its\n"
    "rule (closed rows, walls, periodic rows, the moving far test), and\n"
    "prints a table, then how each claim is read.  Exits 1 if a claim that\n"
    "holds mathematically fails (a bug in jamscope); a claim of the paper\n"
    "that measurement contradicts is shown with its smallest counterexample\n"
    "and, where that one is degenerate, a clear one (N >= 3, a particle and a\n"
    "hole), and does not fail the command.  jamscope report sets the same\n"
    "run as a PDF.\n\n"
    "  --max-n N    largest ring enumerated exhaustively (default 16, at most 26;\n"
    "               the tracer claims go up to min(N, 14), every starting site)\n"
    "  --seed S     seed of the random rings (default 1)\n"
    "  --no-random  only the exhaustive enumeration\n"
    "  -h, --help   this text\n";

enum { OPT_MAX_N = 3000, OPT_SEED, OPT_NO_RANDOM };

static const char *verdict(const struct claim *c)
{
    if (!c->configs)
        return "not tried";
    switch (c->kind) {
    case CLAIM_MATH: return c->failed ? "FAILS" : "holds";
    case CLAIM_PAPER: return c->failed ? "contradicted" : "confirmed";
    case CLAIM_MEASURED: return c->failed ? "differs" : "holds";
    }
    return "?";
}

/* "N=1..16", "N=1..16 r<=4097", "W=600..600", "N=1..16 K=1..16". */
static void claim_sizes(const struct claim *c, char *buf, size_t len)
{
    int at = snprintf(buf, len, "%s=%llu..%llu", c->on_line ? "W" : "N",
                      (unsigned long long)c->n_min, (unsigned long long)c->n_max);
    if (c->on_road && at > 0 && (size_t)at < len)
        at += snprintf(buf + at, len - (size_t)at, " K=%llu..%llu",
                       (unsigned long long)c->k_min, (unsigned long long)c->k_max);
    if (c->random_max && at > 0 && (size_t)at < len)
        snprintf(buf + at, len - (size_t)at, " r<=%llu", (unsigned long long)c->random_max);
}

int cmd_check(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "max-n", required_argument, NULL, OPT_MAX_N },
        { "seed", required_argument, NULL, OPT_SEED },
        { "no-random", no_argument, NULL, OPT_NO_RANDOM },
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct check_options opt = { .max_n = 16, .tracer_max_n = 14, .seed = 1,
                                 .random = true };
    uint64_t v;
    int o, rc;
    opterr = 0;
    while ((o = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (o) {
        case 'h':
            fputs(help, stdout);
            return CLI_OK;
        case OPT_MAX_N:
            if ((rc = cli_parse_u64("--max-n", optarg, 26, &v)))
                return rc;
            if (v == 0)
                return cli_fail(CLI_USAGE, "--max-n", "at least 1");
            opt.max_n = (unsigned)v;
            opt.tracer_max_n = opt.max_n < 14 ? opt.max_n : 14;
            break;
        case OPT_SEED:
            if ((rc = cli_parse_u64("--seed", optarg, UINT64_MAX, &opt.seed)))
                return rc;
            break;
        case OPT_NO_RANDOM:
            opt.random = false;
            break;
        default:
            return cli_bad_option("check", o, argv);
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "check", "unexpected argument '%s'", argv[optind]);

    unsigned count = check_claim_count();
    struct claim *claims = calloc(count, sizeof *claims);
    if (!claims || !check_run(&opt, claims)) {
        free(claims);
        return cli_fail(CLI_FAILED, "check", "out of memory");
    }

    printf("%-53s %-22s %-20s %10s  %s\n", "claim", "source", "sizes", "tried", "verdict");
    bool bug = false;
    for (unsigned i = 0; i < count; i++) {
        const struct claim *c = &claims[i];
        char sizes[64];
        claim_sizes(c, sizes, sizeof sizes);
        printf("%-53s %-22s %-20s %10llu  %s", c->text, c->source, sizes,
               (unsigned long long)c->configs, verdict(c));
        if (c->failed)
            printf(" (%s)", c->example);
        else if (c->note[0])
            printf(" (%s)", c->note);
        if (c->failed && c->clear_found && strcmp(c->clear, c->example) != 0)
            printf(" (clear: %s)", c->clear);
        putchar('\n');
        bug |= c->kind == CLAIM_MATH && (c->failed || !c->configs);
    }
    printf("\nsizes: every configuration of each ring size N (road2d: of each N x K\n"
           "road); r<=: also random rings up to that size (seed %llu); W: windows of\n"
           "the unbounded line.  tried: configurations, steps or (line) runs.\n"
           "A contradicted claim shows the smallest counterexample and, where that\n"
           "one is degenerate, the first clear one (N >= 3, a particle and a hole;\n"
           "for a monotone quantity, a fall before its maximum).\n\nreadings:\n",
           (unsigned long long)opt.seed);
    for (unsigned i = 0; i < count; i++)
        if (claims[i].reading)
            printf("  %s: %s\n", claims[i].text, claims[i].reading);
    free(claims);
    if (fflush(stdout) != 0 || ferror(stdout))
        return cli_fail(CLI_FAILED, "stdout", "write failed");
    return bug ? CLI_FAILED : CLI_OK;
}
