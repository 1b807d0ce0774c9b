/* check's and report's options, and their run of the claims. */
#include "check.h"
#include "cli.h"

int check_option(int o, const char *arg, struct jam_claims_options *opt)
{
    uint64_t v;
    int rc;
    switch (o) {
    case CHECK_OPT_MAX_N:
        if ((rc = cli_parse_u64("--max-n", arg, JAM_CLAIMS_MAX_N, &v)))
            return rc;
        if (v == 0)
            return cli_fail(CLI_USAGE, "--max-n", "at least 1");
        opt->max_n = (unsigned)v;
        opt->tracer_max_n = opt->max_n < 14 ? opt->max_n : 14;
        return CLI_OK;
    case CHECK_OPT_SEED:
        return cli_parse_u64("--seed", arg, UINT64_MAX, &opt->seed);
    case CHECK_OPT_NO_RANDOM:
        opt->random = false;
        return CLI_OK;
    }
    return -1;
}

int check_run(const struct jam_claims_options *opt, struct jam_claim *claims)
{
    enum jam_status st = jam_claims_run(opt, claims);
    return st == JAM_OK ? CLI_OK : cli_fail(CLI_FAILED, "check", "%s", jam_strerror(st));
}
