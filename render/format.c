/*
 * Output formats by name, for every front end: the file name's extension
 * picks what a command writes; the format asked for (--format, format=)
 * picks it for a name that says none (`-o -`, /dev/stdout, out, run.dat),
 * which otherwise gets the command's default.  A name that claims a format
 * the command cannot write, or another one than the one asked for, is
 * refused: one format is never written under another's name.
 */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "jamscope_render.h"

static const char *const names[JAM_FORMATS] = {
    [JAM_FORMAT_TXT] = "txt", [JAM_FORMAT_CSV] = "csv", [JAM_FORMAT_JSON] = "json",
    [JAM_FORMAT_PNG] = "png", [JAM_FORMAT_PDF] = "pdf", [JAM_FORMAT_SVG] = "svg",
    [JAM_FORMAT_GIF] = "gif", [JAM_FORMAT_RLE] = "rle", [JAM_FORMAT_MP4] = "mp4",
    [JAM_FORMAT_WEBM] = "webm", [JAM_FORMAT_HTML] = "html",
};

/* Formats (and containers) jamscope never writes: a name ending so is not
 * given another format's bytes. */
static const char *const foreign[] = {
    "jpg", "jpeg", "jpe", "jfif", "tif", "tiff", "bmp", "webp", "avif", "heic", "jxl",
    "apng", "ico", "ppm", "pgm", "pbm", "pnm", "xpm", "eps", "ps", "emf", "wmf",
    "m4v", "mkv", "avi", "mov", "mpg", "mpeg", "ogv", "flv", "xml",
    "yaml", "yml", "tsv", "xls", "xlsx", "ods", "parquet", "npy", "npz", "h5", "hdf5", "mat",
    "gz", "xz", "bz2", "zst", "zip", "tar", "7z", "mc", "tex", "md", "doc", "docx",
};

const char *jam_format_name(enum jam_format f)
{
    return (unsigned)f < JAM_FORMATS ? names[f] : "?";
}

/* 1: one of ours; -1: a format we never write; 0: a name that says none. */
static int lookup(const char *name, enum jam_format *out)
{
    if (strcasecmp(name, "htm") == 0) {
        *out = JAM_FORMAT_HTML;
        return 1;
    }
    for (int f = 0; f < JAM_FORMATS; f++)
        if (strcasecmp(name, names[f]) == 0) {
            *out = (enum jam_format)f;
            return 1;
        }
    for (size_t i = 0; i < sizeof foreign / sizeof foreign[0]; i++)
        if (strcasecmp(name, foreign[i]) == 0)
            return -1;
    return 0;
}

enum jam_status jam_format_from_name(const char *name, enum jam_format *f)
{
    return lookup(name, f) == 1 ? JAM_OK : JAM_EINVAL;
}

const char *jam_format_extension(const char *path)
{
    if (!path || strcmp(path, "-") == 0)
        return NULL;
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    return dot && dot != base && dot[1] ? dot + 1 : NULL;
}

void jam_format_list(unsigned allowed, char *buf, size_t size)
{
    int count = 0, total = 0;
    for (int f = 0; f < JAM_FORMATS; f++)
        total += (allowed >> f) & 1;
    if (size)
        buf[0] = '\0';
    for (int f = 0; f < JAM_FORMATS && size; f++) {
        if (!((allowed >> f) & 1))
            continue;
        size_t len = strlen(buf);
        snprintf(buf + len, size - len, "%s.%s",
                 count == 0 ? "" : count + 1 == total ? " or " : ", ", names[f]);
        count++;
    }
}

static enum jam_status refuse(struct jam_format_error *err, bool about_given, const char *fmt,
                              const char *a, const char *b, const char *c)
{
    if (err) {
        err->about_given = about_given;
        snprintf(err->why, sizeof err->why, fmt, a, b, c);
    }
    return JAM_EINVAL;
}

enum jam_status jam_format_pick(const struct jam_format_rule *rule, const char *path,
                                const char *given, enum jam_format *out,
                                struct jam_format_error *err)
{
    char can[96];
    jam_format_list(rule->allowed, can, sizeof can);
    const char *ext = jam_format_extension(path);
    enum jam_format named = rule->fallback;
    int known = ext ? lookup(ext, &named) : 0;
    if (given) {
        if (lookup(given, out) != 1)
            return refuse(err, true, "unknown format '%s' (%s writes %s)", given, rule->command,
                          can);
        if (!((rule->allowed >> *out) & 1))
            return refuse(err, true, "%s cannot write %s (it writes %s)", rule->command, given,
                          can);
        if (known != 0 && (known < 0 || named != *out))
            return refuse(err, false, "the name says .%s, %s says %s", ext, rule->option,
                          given);
        return JAM_OK;
    }
    *out = known == 1 ? named : rule->fallback;
    if (known < 0 || !((rule->allowed >> *out) & 1))
        return refuse(err, false, "%s cannot write .%s files (it writes %s)", rule->command,
                      ext, can);
    return JAM_OK;
}

enum jam_status jam_figure_format_of(const char *path, enum jam_figure_format *format)
{
    enum jam_format f;
    const char *ext = jam_format_extension(path);
    if (!ext || jam_format_from_name(ext, &f) != JAM_OK)
        return JAM_EINVAL;
    switch (f) {
    case JAM_FORMAT_PNG: *format = JAM_FIGURE_PNG; return JAM_OK;
    case JAM_FORMAT_PDF: *format = JAM_FIGURE_PDF; return JAM_OK;
    case JAM_FORMAT_SVG: *format = JAM_FIGURE_SVG; return JAM_OK;
    default: return JAM_EINVAL;
    }
}
