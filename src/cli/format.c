/*
 * Output formats by name: the file name's extension picks what a command
 * writes; --format picks it for a name that says none (`-o -`, /dev/stdout,
 * out, run.dat), which otherwise gets the command's default.  A name that
 * claims a format the command cannot write, or another one than --format,
 * is refused: one format is never written under another's name.
 */
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "jamscope_render.h"

static const char *const names[CLI_FORMATS] = {
    [CLI_FORMAT_TXT] = "txt", [CLI_FORMAT_CSV] = "csv", [CLI_FORMAT_JSON] = "json",
    [CLI_FORMAT_PNG] = "png", [CLI_FORMAT_PDF] = "pdf", [CLI_FORMAT_SVG] = "svg",
    [CLI_FORMAT_GIF] = "gif", [CLI_FORMAT_RLE] = "rle", [CLI_FORMAT_MP4] = "mp4",
    [CLI_FORMAT_WEBM] = "webm",
};

/* Formats (and containers) jamscope never writes: a name ending so is not
 * given another format's bytes. */
static const char *const foreign[] = {
    "jpg", "jpeg", "jpe", "jfif", "tif", "tiff", "bmp", "webp", "avif", "heic", "jxl",
    "apng", "ico", "ppm", "pgm", "pbm", "pnm", "xpm", "eps", "ps", "emf", "wmf",
    "m4v", "mkv", "avi", "mov", "mpg", "mpeg", "ogv", "flv", "html", "htm", "xml",
    "yaml", "yml", "tsv", "xls", "xlsx", "ods", "parquet", "npy", "npz", "h5", "hdf5", "mat",
    "gz", "xz", "bz2", "zst", "zip", "tar", "7z", "mc", "tex", "md", "doc", "docx",
};

const char *cli_format_name(enum cli_format f)
{
    return f < CLI_FORMATS ? names[f] : "?";
}

int cli_figure_format(enum cli_format f)
{
    return f == CLI_FORMAT_PDF ? JAM_FIGURE_PDF : f == CLI_FORMAT_SVG ? JAM_FIGURE_SVG
                                                                      : JAM_FIGURE_PNG;
}

/* The extension of `path`'s last component, without its dot, or NULL. */
static const char *extension(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    return dot && dot != base && dot[1] ? dot + 1 : NULL;
}

static int lookup(const char *name, enum cli_format *out)
{
    for (int f = 0; f < CLI_FORMATS; f++)
        if (strcasecmp(name, names[f]) == 0) {
            *out = (enum cli_format)f;
            return 1;
        }
    for (size_t i = 0; i < sizeof foreign / sizeof foreign[0]; i++)
        if (strcasecmp(name, foreign[i]) == 0)
            return -1;
    return 0;
}

/* "png, pdf or svg". */
static void list(unsigned allowed, char *buf, size_t size)
{
    int count = 0, total = 0;
    for (int f = 0; f < CLI_FORMATS; f++)
        total += (allowed >> f) & 1;
    buf[0] = '\0';
    for (int f = 0; f < CLI_FORMATS; f++) {
        if (!((allowed >> f) & 1))
            continue;
        size_t len = strlen(buf);
        snprintf(buf + len, size - len, "%s.%s", count == 0 ? "" : count + 1 == total ? " or " : ", ",
                 names[f]);
        count++;
    }
}

int cli_format_pick(const char *command, const char *path, const char *given, unsigned allowed,
                    enum cli_format fallback, enum cli_format *out)
{
    char can[96];
    const char *ext = path && strcmp(path, "-") != 0 ? extension(path) : NULL;
    enum cli_format named = fallback;
    int known = ext ? lookup(ext, &named) : 0;
    if (given) {
        list(allowed, can, sizeof can);
        if (lookup(given, out) != 1)
            return cli_fail(CLI_USAGE, "--format", "unknown format '%s' (%s writes %s)", given,
                            command, can);
        if (!((allowed >> *out) & 1))
            return cli_fail(CLI_USAGE, "--format", "%s cannot write %s (it writes %s)", command,
                            given, can);
        if (known != 0 && (known < 0 || named != *out))
            return cli_fail(CLI_USAGE, path, "the name says .%s, --format says %s", ext, given);
        return CLI_OK;
    }
    *out = known == 1 ? named : fallback;
    if (known < 0 || !((allowed >> *out) & 1)) {
        list(allowed, can, sizeof can);
        return cli_fail(CLI_USAGE, path, "%s cannot write .%s files (it writes %s)", command, ext,
                        can);
    }
    return CLI_OK;
}
