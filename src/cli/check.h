/*
 * check's and report's options (check_options.c): --max-n, --seed and
 * --no-random into the claims' options (jamscope_claims.h).
 */
#ifndef JAM_CHECK_H
#define JAM_CHECK_H

#include "jamscope_claims.h"

/* check's and report's options, for getopt_long. */
enum { CHECK_OPT_MAX_N = 3000, CHECK_OPT_SEED, CHECK_OPT_NO_RANDOM };
#define CHECK_LONG_OPTIONS                                          \
    { "max-n", required_argument, NULL, CHECK_OPT_MAX_N },          \
    { "seed", required_argument, NULL, CHECK_OPT_SEED },            \
    { "no-random", no_argument, NULL, CHECK_OPT_NO_RANDOM }

/* Takes getopt's option o: CLI_OK, a usage error (said), or -1 when o is
 * not one of check's. */
int check_option(int o, const char *arg, struct jam_claims_options *opt);

/* Runs the claims, the failure said: CLI_OK or CLI_FAILED. */
int check_run(const struct jam_claims_options *opt, struct jam_claim *claims);

#endif
