/*
 * --init @FILE and --init rle:FILE: the library reads the file
 * (jam_pattern_file_resolve) into the literal it stands for, which every
 * command then runs as if it had been typed.
 */
#include "cli.h"

int cli_init_resolve(struct cli_run *run)
{
    struct jam_pattern_target to = { run->road, run->line, run->sites_given };
    struct jam_pattern_file_error err;
    char *spec;
    enum jam_status st = jam_pattern_file_resolve(run->init_text, &to, &spec, &err);
    if (st != JAM_OK)
        return cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "--init", "%s", err.why);
    if (spec) {
        run->init_owned = spec;
        run->init_text = spec;
    }
    return CLI_OK;
}
