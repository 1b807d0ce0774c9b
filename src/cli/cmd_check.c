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

int cmd_check(int argc, char **argv)
{
    static const struct option longopts[] = {
        CHECK_LONG_OPTIONS,
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct jam_claims_options opt;
    jam_claims_options_defaults(&opt);
    int o, rc;
    opterr = 0;
    while ((o = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (o) {
        case 'h':
            cli_help(help);
            return CLI_OK;
        default:
            if ((rc = check_option(o, optarg, &opt)) >= 0) {
                if (rc != CLI_OK)
                    return rc;
                break;
            }
            return cli_bad_option("check", o, argv);
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "check", "unexpected argument '%s'", argv[optind]);

    unsigned count = jam_claim_count();
    struct jam_claim *claims = calloc(count, sizeof *claims);
    if (!claims)
        return cli_fail(CLI_FAILED, "check", "out of memory");
    if (check_run(&opt, claims) != CLI_OK) {
        free(claims);
        return CLI_FAILED;
    }

    printf("%-53s %-22s %-20s %10s  %s\n", "claim", "source", "sizes", "tried", "verdict");
    bool bug = false;
    for (unsigned i = 0; i < count; i++) {
        const struct jam_claim *c = &claims[i];
        char sizes[64];
        jam_claim_sizes(c, true, sizes, sizeof sizes);
        printf("%-53s %-22s %-20s %10llu  %s", c->text, c->source, sizes,
               (unsigned long long)c->configs, jam_claim_verdict(c));
        if (c->failed)
            printf(" (%s)", c->example);
        else if (c->note[0])
            printf(" (%s)", c->note);
        if (c->failed && c->clear_found && strcmp(c->clear, c->example) != 0)
            printf(" (clear: %s)", c->clear);
        putchar('\n');
        bug |= c->kind == JAM_CLAIM_MATH && (c->failed || !c->configs);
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
