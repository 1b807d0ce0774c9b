/*
 * jamscope report: the paper, verified, as a PDF: the claims run as
 * `check` runs them, set by the library (jam_report_paper,
 * render/report_content.c); here are the options and the exit status.
 */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cli.h"
#include "jam_config.h"
#include "jamscope_render.h"

static const char help[] =
    "usage: jamscope report -o FILE.pdf|FILE.html [--max-n N] [--seed S] [--no-random]\n\n"
    "The paper, verified: runs the claims of `jamscope check` (the same options)\n"
    "and writes a PDF (or one self-contained HTML page, by the name or --format\n"
    "html: a table of contents, every claim an anchor such as\n"
    "report.html#var-pr-unb, the figures as inline SVG, light and dark themes\n"
    "from the reader's setting): a summary table, then section by section the paper's\n"
    "figures reproduced and each claim's statement, reading, verdict with the\n"
    "sizes tried, its counterexamples drawn as small space-time figures (the\n"
    "smallest, and a clear one: N >= 3, a particle and a hole), and the figure\n"
    "that illustrates it.  Exits 1 as check does if a claim that holds\n"
    "mathematically fails.\n\n"
    "  -o, --output FILE  the PDF or HTML page (required; - for stdout)\n"
    "  --format pdf|html  the format for a name that says none (default pdf)\n"
    "  --max-n N          largest ring enumerated exhaustively (default 16)\n"
    "  --seed S           seed of the random rings (default 1)\n"
    "  --no-random        only the exhaustive enumeration\n"
    "  -h, --help         this text\n";

#if JAM_HAS_CAIRO


int cmd_report(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "output", required_argument, NULL, 'o' },
        { "format", required_argument, NULL, 'F' },
        CHECK_LONG_OPTIONS,
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    struct jam_claims_options opt;
    jam_claims_options_defaults(&opt);
    const char *output = NULL, *format_name = NULL;
    int o, rc;
    opterr = 0;
    while ((o = getopt_long(argc, argv, ":ho:", longopts, NULL)) != -1) {
        switch (o) {
        case 'h':
            cli_help(help);
            return CLI_OK;
        case 'o':
            output = optarg;
            break;
        case 'F':
            format_name = optarg;
            break;
        default:
            if ((rc = check_option(o, optarg, &opt)) >= 0) {
                if (rc != CLI_OK)
                    return rc;
                break;
            }
            return cli_bad_option("report", o, argv);
        }
    }
    if (optind < argc)
        return cli_fail(CLI_USAGE, "report", "unexpected argument '%s'", argv[optind]);
    if (!output)
        return cli_fail(CLI_USAGE, "report", "give the output with -o FILE.pdf (- for stdout)");
    enum jam_format format;
    if ((rc = cli_format_pick("report", output, format_name,
                              JAM_FORMAT_BIT(PDF) | JAM_FORMAT_BIT(HTML), JAM_FORMAT_PDF,
                              &format)) != CLI_OK)
        return rc;

    unsigned count = jam_claim_count();
    struct jam_claim *claims = calloc(count, sizeof *claims);
    if (!claims)
        return cli_fail(CLI_FAILED, "report", "out of memory");
    enum jam_status st = jam_claims_run(&opt, claims);
    if (st != JAM_OK) {
        free(claims);
        return cli_fail(CLI_FAILED, "report", "%s", jam_strerror(st));
    }
    bool bug = false;
    for (unsigned i = 0; i < count; i++)
        bug |= claims[i].kind == JAM_CLAIM_MATH && (claims[i].failed || !claims[i].configs);

    struct cli_output out;
    if ((rc = cli_output_open(&out, output)) != CLI_OK) {
        free(claims);
        return rc;
    }
    char why[200];
    struct jam_writer to = jam_writer_of_file(out.fp);
    bool ok = jam_report_paper_to(&to, format, &opt, claims, count, why, sizeof why) == JAM_OK;
    if (!ok)
        cli_fail(CLI_FAILED, output, "%s", why);
    rc = cli_output_close(&out, ok);
    free(claims);
    if (rc == CLI_OK && !ok)
        rc = CLI_FAILED;
    return rc != CLI_OK ? rc : bug ? CLI_FAILED : CLI_OK;
}

#else

int cmd_report(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            cli_help(help);
            return CLI_OK;
        }
    return cli_fail(CLI_FAILED, "report", "this jamscope was built without cairo");
}

#endif
