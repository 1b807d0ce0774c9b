/*
 * --init @FILE and --init rle:FILE: the file (- for standard input) read
 * here, the one place the CLI reads a pattern, and turned by the core's
 * parsers (pattern_text.c) into the literal it stands for, which every
 * command then runs as if it had been typed.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"

/* More than any pattern of JAM_PATTERN_MAX_CELLS needs, as rows or RLE. */
#define FILE_MAX_BYTES ((size_t)1 << 32)

static int read_all(const char *path, char **text, size_t *len)
{
    bool in = strcmp(path, "-") == 0;
    FILE *fp = in ? stdin : fopen(path, "rb");
    if (!fp)
        return cli_fail(CLI_USAGE, "--init", "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    const char *refused = NULL;
    if (fstat(fileno(fp), &st) == 0) {
        /* A device (/dev/zero, /dev/urandom) would be read to the size
         * limit; a pipe or a terminal comes through standard input (-). */
        if (S_ISDIR(st.st_mode))
            refused = "is a folder, not a file";
        else if (!in && (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)))
            refused = "is a device, not a pattern file (- reads standard input)";
    }
    if (refused) {
        if (!in)
            fclose(fp);
        return cli_fail(CLI_USAGE, "--init", "%s: %s", path, refused);
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    int rc = buf ? CLI_OK : cli_fail(CLI_FAILED, "--init", "%s: out of memory", path);
    while (rc == CLI_OK) {
        if (n == cap) {
            char *bigger = cap < FILE_MAX_BYTES ? realloc(buf, cap * 2) : NULL;
            if (!bigger) {
                rc = cap < FILE_MAX_BYTES
                         ? cli_fail(CLI_FAILED, "--init", "%s: out of memory", path)
                         : cli_fail(CLI_USAGE, "--init", "%s: larger than %zu GiB; a pattern "
                                    "file holds at most 2^31 sites", path, FILE_MAX_BYTES >> 30);
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n, fp);
        n += got;
        if (got == 0) {
            if (ferror(fp))
                rc = cli_fail(CLI_USAGE, "--init", "%s: cannot read: %s", path,
                              strerror(errno ? errno : EIO));
            break;
        }
    }
    if (!in)
        fclose(fp);
    if (rc != CLI_OK) {
        free(buf);
        return rc;
    }
    *text = buf;
    *len = n;
    return CLI_OK;
}

/* Appends `zeros` empty sites, or "@X", to a malloc'ed spec. */
static char *extend(char *spec, size_t zeros, const char *suffix)
{
    size_t len = strlen(spec), more = zeros + strlen(suffix);
    char *s = realloc(spec, len + more + 1);
    if (!s) {
        free(spec);
        return NULL;
    }
    memset(s + len, '0', zeros);
    strcpy(s + len + zeros, suffix);
    return s;
}

int cli_init_resolve(struct cli_run *run)
{
    const char *t = run->init_text;
    bool rows = t[0] == '@', rle = strncmp(t, "rle:", 4) == 0;
    if (!rows && !rle)
        return CLI_OK;
    const char *path = rows ? t + 1 : t + 4;
    if (!path[0])
        return cli_fail(CLI_USAGE, "--init", "%s needs a file name (- for standard input)",
                        rows ? "@FILE" : "rle:FILE");
    char *text = NULL, *spec = NULL, why[256];
    size_t len = 0;
    int rc = read_all(path, &text, &len);
    if (rc != CLI_OK)
        return rc;
    struct jam_rle_info info;
    enum jam_status st = rows ? jam_pattern_rows(text, len, &spec, why, sizeof why)
                              : jam_pattern_rle(text, len, run->road ? 0 : 1, &info, &spec, why,
                                                sizeof why);
    free(text);
    if (st != JAM_OK)
        return cli_fail(st == JAM_ENOMEM ? CLI_FAILED : CLI_USAGE, "--init", "%s: %s", path,
                        why);
    if (!run->road && strchr(spec, '/')) {
        size_t n = 1;
        for (const char *p = spec; *p; p++)
            n += *p == '/';
        free(spec);
        return cli_fail(CLI_USAGE, "--init", "%s: %zu rows; rows are for --model road2d (the "
                        "one-lane models take one)", path, n);
    }
    /* RLE: on the line the row stands at its Pos; on a ring of -N sites it
     * fills sites 0..W-1 and the rest stay empty. */
    if (rle && !run->road) {
        char at[32] = "";
        if (run->line && info.pos_x)
            snprintf(at, sizeof at, "@%lld", (long long)info.pos_x);
        size_t pad = !run->line && run->sites_given > info.width
                         ? (size_t)(run->sites_given - info.width) : 0;
        if ((pad || at[0]) && !(spec = extend(spec, pad, at)))
            return cli_fail(CLI_FAILED, "--init", "out of memory");
    }
    run->init_owned = spec;
    run->init_text = spec;
    return CLI_OK;
}
