/*
 * Pattern files as init specs: "@FILE" (rows of 0 and 1) and "rle:FILE"
 * (Golly's run-length format), - for standard input.  The file is read
 * here, the one place jamscope reads a pattern (the CLI's --init and
 * Python's init= both come here), and turned by the core's parsers
 * (pattern_text.c) into the literal it stands for, which then runs as if
 * it had been typed.  The file is read as a stream and checked byte by
 * byte as it comes (scan_byte).
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "jamscope_render.h"

/* Bytes that are neither sites nor runs (blanks, comments, the RLE
 * header) a file may hold besides 8 a site: what no honest file needs. */
#define FILE_SLACK_BYTES ((uint64_t)16 << 20)

/* The file is checked as it is read, so a stream that cannot be a pattern
 * (/dev/urandom through a FIFO, a sparse file of zeros) stops at its
 * first bad byte, and an endless one at the size a pattern can have. */
struct scan {
    bool rle, comment, at_start, header_done, done;
    uint64_t line, col, cells, slack, run;
};

/* Takes one byte; NULL, or why the file stops being a pattern here. */
static const char *scan_byte(struct scan *s, unsigned char c, char *why, size_t len)
{
    s->col++;
    if (c == '\n') {
        if (s->rle && !s->at_start && !s->comment)
            s->header_done = true;
        s->line++;
        s->col = 0;
        s->comment = false;
        s->at_start = true;
        s->slack++;
        return NULL;
    }
    bool text = c >= 0x20 && c != 0x7f, blank = c == ' ' || c == '\t' || c == '\r';
    if (!text && !blank && !(s->comment && c >= 0x80)) {
        snprintf(why, len, "line %llu, column %llu: byte 0x%02x cannot be in a pattern file",
                 (unsigned long long)s->line, (unsigned long long)s->col, c);
        return why;
    }
    if (c >= 0x80 && !s->comment) {
        snprintf(why, len, "line %llu, column %llu: byte 0x%02x outside a comment",
                 (unsigned long long)s->line, (unsigned long long)s->col, c);
        return why;
    }
    if (s->comment || blank || (c == '#' && s->at_start)) {
        s->comment = s->comment || c == '#';
        s->slack++;
        return s->slack > FILE_SLACK_BYTES + 8 * s->cells
                   ? "more blanks and comments than any pattern needs" : NULL;
    }
    s->at_start = false;
    if (!s->rle) {
        if (c != '0' && c != '1') {
            snprintf(why, len, "line %llu, column %llu: '%c' is not a site (expected 0 or 1)",
                     (unsigned long long)s->line, (unsigned long long)s->col, c);
            return why;
        }
        s->cells++;
    } else if (!s->header_done) {
        s->slack++;
    } else if (c >= '0' && c <= '9') {
        s->run = s->run > JAM_PATTERN_MAX_CELLS ? s->run : s->run * 10 + (c - '0');
    } else {
        if (c == 'b' || c == '.' || c == 'o' || c == 'A')
            s->cells += s->run ? s->run : 1;
        else
            s->slack++;
        s->run = 0;
        /* Past the largest pattern: the parser says where, from what
         * was read. */
        s->done = c == '!' || s->cells > JAM_PATTERN_MAX_CELLS;
    }
    if (s->cells > JAM_PATTERN_MAX_CELLS && !s->rle)
        return "more sites than a pattern file may give (2^31)";
    if (s->slack > FILE_SLACK_BYTES + 8 * s->cells)
        return "more blanks and comments than any pattern needs";
    return NULL;
}

static enum jam_status refuse(struct jam_pattern_file_error *err, enum jam_status st, int errnum,
                              const char *fmt, ...) __attribute__((format(printf, 4, 5)));

static enum jam_status refuse(struct jam_pattern_file_error *err, enum jam_status st, int errnum,
                              const char *fmt, ...)
{
    err->errnum = errnum;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->why, sizeof err->why, fmt, ap);
    va_end(ap);
    return st;
}

static enum jam_status read_all(const char *path, bool rle, char **text, size_t *len,
                                struct jam_pattern_file_error *err)
{
    bool in = strcmp(path, "-") == 0;
    FILE *fp = in ? stdin : fopen(path, "rb");
    if (!fp)
        return refuse(err, JAM_EINVAL, errno, "%s: cannot open: %s", path, strerror(errno));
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
        return refuse(err, JAM_EINVAL, 0, "%s: %s", path, refused);
    }
    struct scan scan = { .rle = rle, .at_start = true, .line = 1 };
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap), why[160];
    enum jam_status rc = buf ? JAM_OK : refuse(err, JAM_ENOMEM, 0, "%s: out of memory", path);
    while (rc == JAM_OK && !scan.done) {
        if (n == cap) {
            char *bigger = realloc(buf, cap * 2);
            if (!bigger) {
                rc = refuse(err, JAM_ENOMEM, 0, "%s: out of memory", path);
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n < 65536 ? cap - n : 65536, fp);
        if (got == 0) {
            if (ferror(fp))
                rc = refuse(err, JAM_EIO, errno ? errno : EIO, "%s: cannot read: %s", path,
                            strerror(errno ? errno : EIO));
            break;
        }
        for (size_t i = 0; i < got && !scan.done; i++, n++) {
            const char *bad = scan_byte(&scan, (unsigned char)buf[n], why, sizeof why);
            if (bad) {
                rc = refuse(err, JAM_EINVAL, 0, "%s: %s", path, bad);
                break;
            }
        }
    }
    if (!in)
        fclose(fp);
    if (rc != JAM_OK) {
        free(buf);
        return rc;
    }
    *text = buf;
    *len = n;
    return JAM_OK;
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

enum jam_status jam_pattern_file_resolve(const char *init, const struct jam_pattern_target *to,
                                         char **resolved, struct jam_pattern_file_error *err)
{
    *resolved = NULL;
    *err = (struct jam_pattern_file_error){ 0 };
    bool rows = init[0] == '@', rle = strncmp(init, "rle:", 4) == 0;
    if (!rows && !rle)
        return JAM_OK;
    const char *path = rows ? init + 1 : init + 4;
    if (!path[0])
        return refuse(err, JAM_EINVAL, 0, "%s needs a file name (- for standard input)",
                      rows ? "@FILE" : "rle:FILE");
    char *text = NULL, *spec = NULL, why[256];
    size_t len = 0;
    enum jam_status st = read_all(path, rle, &text, &len, err);
    if (st != JAM_OK)
        return st;
    struct jam_rle_info info;
    st = rows ? jam_pattern_rows(text, len, &spec, why, sizeof why)
              : jam_pattern_rle(text, len, to->road ? 0 : 1, &info, &spec, why, sizeof why);
    free(text);
    if (st != JAM_OK)
        return refuse(err, st == JAM_ENOMEM ? JAM_ENOMEM : JAM_EINVAL, 0, "%s: %s", path, why);
    if (!to->road && strchr(spec, '/')) {
        size_t n = 1;
        for (const char *p = spec; *p; p++)
            n += *p == '/';
        free(spec);
        return refuse(err, JAM_EINVAL, 0, "%s: %zu rows; rows are for --model road2d (the "
                      "one-lane models take one)", path, n);
    }
    /* RLE: on the line the row stands at its Pos; on a ring of N sites it
     * fills sites 0..W-1 and the rest stay empty. */
    if (rle && !to->road) {
        char at[32] = "";
        if (to->line && info.pos_x)
            snprintf(at, sizeof at, "@%lld", (long long)info.pos_x);
        size_t pad = !to->line && to->sites > info.width ? (size_t)(to->sites - info.width)
                                                          : 0;
        if ((pad || at[0]) && !(spec = extend(spec, pad, at)))
            return refuse(err, JAM_ENOMEM, 0, "out of memory");
    }
    *resolved = spec;
    return JAM_OK;
}
