/*
 * The CLI's outputs: the library's rules (jam_output_*, render/output.c),
 * each failure said as one line naming what the user gave.
 */
#include <string.h>

#include "cli.h"
#include "jamscope_render.h"

int cli_output_open(struct cli_output *out, const char *path)
{
    *out = (struct cli_output){ .fp = stdout, .path = path };
    if (path && !path[0])
        return cli_fail(CLI_USAGE, "-o", "the file name is empty");
    struct jam_output_error err;
    enum jam_status st = jam_output_open(path, &out->handle, &err);
    if (st != JAM_OK)
        return cli_fail(st == JAM_EINVAL ? CLI_USAGE : CLI_FAILED, path, "%s", err.why);
    out->fp = jam_output_stream(out->handle);
    if (!path || strcmp(path, "-") == 0)
        out->path = NULL;
    return CLI_OK;
}

bool cli_output_is_file(const char *path)
{
    return jam_output_is_file(path);
}

int cli_output_close(struct cli_output *out, bool ok)
{
    struct jam_output_error err;
    enum jam_status st = jam_output_close(out->handle, ok, &err);
    out->handle = NULL;
    out->fp = NULL;
    if (ok && st != JAM_OK)
        return cli_fail(CLI_FAILED, out->path ? out->path : "stdout", "%s", err.why);
    return ok ? CLI_OK : CLI_FAILED;
}
