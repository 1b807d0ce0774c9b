/*
 * The command-line front end's shared pieces: failing with one line on
 * stderr, parsing numbers and the model options, and output files written
 * atomically.
 */
#ifndef JAM_CLI_H
#define JAM_CLI_H

#include <stdio.h>

#include "jamscope.h"

/* Exit codes: bad usage or input, and a failure while working. */
enum { CLI_OK = 0, CLI_FAILED = 1, CLI_USAGE = 2 };

/* Prints "jamscope: WHAT: WHY" and returns `code`. */
int cli_fail(int code, const char *what, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Parses a non-negative decimal integer no larger than `max`; on failure
 * prints why (naming `what`) and returns CLI_USAGE. */
int cli_parse_u64(const char *what, const char *text, uint64_t max,
                  uint64_t *out);

/* The options every simulating command takes. */
struct cli_run {
    struct jam_model model;
    const char *init_text;
    struct jam_init_spec init;
    uint64_t sites_given; /* -N, 0 when absent */
    uint64_t sites;       /* N, after cli_run_finish */
    uint64_t steps;       /* T */
    const char *output;   /* -o, NULL for stdout */
};

/* getopt_long codes and table entries of the shared options. */
enum { OPT_MODEL = 1000, OPT_DUAL, OPT_INIT, OPT_STEPS, OPT_SITES };
#define CLI_RUN_LONG_OPTIONS                                       \
    { "model", required_argument, NULL, OPT_MODEL },               \
    { "dual", no_argument, NULL, OPT_DUAL },                       \
    { "init", required_argument, NULL, OPT_INIT },                 \
    { "steps", required_argument, NULL, OPT_STEPS },               \
    { "sites", required_argument, NULL, OPT_SITES },               \
    { "output", required_argument, NULL, 'o' }
#define CLI_RUN_SHORT_OPTIONS "N:T:o:"
#define CLI_RUN_HELP                                                        \
    "  --model slow|speedy  the model (default slow)\n"                     \
    "  --dual               run the dual map T*Y = (T Y*)* on the init\n"   \
    "  --init SPEC          initial configuration (required):\n"            \
    "                         0011011100010   a literal, site 0 first\n"    \
    "                         random:rho=R[,seed=S]   independent sites\n"  \
    "                         random:m=M[,seed=S]     exactly M particles\n"\
    "                         pattern:BITS    BITS repeated to fill N\n"    \
    "                         jam:m=M[,at=X]  one cluster from site X\n"    \
    "  -N, --sites N        ring size (taken from a literal's length)\n"    \
    "  -T, --steps T        steps to run (default 0)\n"                     \
    "  -o, --output FILE    write to FILE (atomically) instead of stdout\n"

void cli_run_defaults(struct cli_run *run);
/* Handles one shared option; returns 1 if `opt` is not one of them, else
 * CLI_OK or CLI_USAGE. */
int cli_run_option(struct cli_run *run, int opt, const char *arg);
/* Validates the options together and fixes N; CLI_OK or CLI_USAGE. */
int cli_run_finish(struct cli_run *run, unsigned rings_needed);
/* The ring filled from the init spec, or NULL after printing why. */
jam_ring *cli_run_initial(const struct cli_run *run);

/* Reports an unknown option or a missing argument seen by getopt_long. */
int cli_bad_option(const char *command, int opt, char **argv);

/* An output stream: stdout, or a temporary file beside `path` renamed into
 * place by cli_output_close only when everything was written. */
struct cli_output {
    FILE *fp;
    const char *path;
    char *tmp;
};

int cli_output_open(struct cli_output *out, const char *path);
/* Flushes and checks; on success renames into place.  With `ok` false the
 * temporary file is removed.  Returns CLI_OK or CLI_FAILED (printed). */
int cli_output_close(struct cli_output *out, bool ok);

/* The command line as typed, shell-quoted, for the record in outputs. */
void cli_set_command_line(int argc, char **argv);
const char *cli_command_line(void);

/* The commands. */
int cmd_print(int argc, char **argv);
int cmd_stats(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_diagram(int argc, char **argv);

#endif
