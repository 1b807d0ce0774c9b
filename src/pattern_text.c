/*
 * Pattern files as init specs: the text of a file (read by the caller) in
 * one of two formats becomes the literal spec it stands for, so every
 * command and the Python package see a file exactly as they see the
 * literal typed out.
 *
 * Rows (--init @FILE): one 0/1 row a line (road rows one per line), blanks
 * anywhere and lines starting with '#' ignored.
 *
 * RLE (--init rle:FILE): Golly's run-length encoding.  '#' lines are
 * comments but for "#CXRLE ... Pos=X,Y" (the pattern's top-left cell); the
 * header "x = W, y = H[, rule = R]"; then runs "[count]tag" with tag b or
 * '.' (empty), o or A (a particle), $ (end of row) and ! (end), blanks
 * anywhere.  Row 0 is the pattern's top row.
 *
 * Errors name the line and column (from 1) of the first bad byte.
 */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope.h"

static enum jam_status fail(enum jam_status st, char *why, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static enum jam_status fail(enum jam_status st, char *why, size_t len, const char *fmt, ...)
{
    if (why && len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, len, fmt, ap);
        va_end(ap);
    }
    return st;
}

/* A byte as the user can read it in a message. */
static const char *shown(unsigned char c, char buf[8])
{
    if (isprint(c))
        snprintf(buf, 8, "'%c'", c);
    else
        snprintf(buf, 8, "0x%02x", c);
    return buf;
}

static bool blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/* A growing buffer of the spec being built. */
struct out {
    char *s;
    size_t len, cap;
};

static bool put(struct out *o, char c, size_t count)
{
    if (o->len + count + 1 > o->cap) {
        size_t cap = o->cap ? o->cap : 256;
        while (cap < o->len + count + 1)
            cap *= 2;
        char *s = realloc(o->s, cap);
        if (!s)
            return false;
        o->s = s;
        o->cap = cap;
    }
    memset(o->s + o->len, c, count);
    o->len += count;
    o->s[o->len] = '\0';
    return true;
}

enum jam_status jam_pattern_rows(const char *text, size_t len, char **spec, char *why,
                                 size_t why_len)
{
    *spec = NULL;
    struct out o = { 0 };
    size_t line = 1, rows = 0, width = 0, first_width = 0, first_line = 0;
    bool comment = false, at_start = true;
    for (size_t i = 0, col = 1; i <= len; i++, col++) {
        char c = i < len ? text[i] : '\n';
        if (c == '\n') {
            if (width) {
                if (rows == 0) {
                    first_width = width;
                    first_line = line;
                } else if (width != first_width) {
                    free(o.s);
                    return fail(JAM_EINVAL, why, why_len, "line %zu: a row of %zu sites, but "
                                "the row of line %zu has %zu", line, width, first_line,
                                first_width);
                }
                rows++;
            }
            line++;
            col = 0;
            width = 0;
            comment = false;
            at_start = true;
            continue;
        }
        if (comment || blank(c))
            continue;
        if (c == '#' && at_start) {
            comment = true;
            continue;
        }
        at_start = false;
        if (c != '0' && c != '1') {
            char b[8];
            free(o.s);
            return fail(JAM_EINVAL, why, why_len, "line %zu, column %zu: %s is not a site "
                        "(expected 0 or 1)", line, col, shown((unsigned char)c, b));
        }
        if ((width == 0 && rows > 0 && !put(&o, '/', 1)) || !put(&o, c, 1)) {
            free(o.s);
            return fail(JAM_ENOMEM, why, why_len, "out of memory");
        }
        width++;
    }
    if (rows == 0)
        return fail(JAM_EINVAL, why, why_len, "no sites (only blank and '#' lines)");
    *spec = o.s;
    return JAM_OK;
}

/* ---- RLE ---- */

struct cursor {
    const char *s;
    size_t len, i, line, col;
};

static int peek(const struct cursor *c)
{
    return c->i < c->len ? (unsigned char)c->s[c->i] : -1;
}

static void advance(struct cursor *c)
{
    if (c->i < c->len && c->s[c->i] == '\n') {
        c->line++;
        c->col = 1;
    } else {
        c->col++;
    }
    c->i++;
}

static void skip_blanks(struct cursor *c)
{
    while (peek(c) >= 0 && blank((char)peek(c)))
        advance(c);
}

static enum jam_status at(const struct cursor *c, char *why, size_t len, const char *what)
{
    char b[8];
    int ch = peek(c);
    return fail(JAM_EINVAL, why, len, "line %zu, column %zu: %s, got %s", c->line, c->col, what,
                ch < 0 ? "the end of the file" : shown((unsigned char)ch, b));
}

/* Decimal digits at the cursor, at most `max`. */
static enum jam_status number(struct cursor *c, uint64_t max, uint64_t *v, char *why, size_t len)
{
    size_t line = c->line, col = c->col;
    if (peek(c) < '0' || peek(c) > '9')
        return at(c, why, len, "expected a number");
    uint64_t x = 0;
    while (peek(c) >= '0' && peek(c) <= '9') {
        unsigned d = (unsigned)(peek(c) - '0');
        if (x > (max - d) / 10)
            return fail(JAM_ERANGE, why, len, "line %zu, column %zu: the number is larger "
                        "than %llu", line, col, (unsigned long long)max);
        x = 10 * x + d;
        advance(c);
    }
    *v = x;
    return JAM_OK;
}

static enum jam_status signed_number(struct cursor *c, int64_t *v, char *why, size_t len)
{
    bool minus = peek(c) == '-';
    if (minus)
        advance(c);
    uint64_t x;
    enum jam_status st = number(c, UINT64_C(1) << 62, &x, why, len);
    *v = minus ? -(int64_t)x : (int64_t)x;
    return st;
}

/* "#CXRLE ... Pos=X,Y ...": Golly's extended header. */
static enum jam_status cxrle(struct cursor *c, struct jam_rle_info *info, char *why, size_t len)
{
    size_t end = c->i;
    while (end < c->len && c->s[end] != '\n')
        end++;
    const char *pos = NULL;
    for (size_t i = c->i; i + 4 <= end; i++)
        if (memcmp(c->s + i, "Pos=", 4) == 0) {
            pos = c->s + i;
            break;
        }
    if (pos) {
        while (c->s + c->i < pos + 4)
            advance(c);
        enum jam_status st = signed_number(c, &info->pos_x, why, len);
        if (st == JAM_OK && peek(c) != ',')
            st = at(c, why, len, "expected ',' between Pos=X,Y");
        if (st == JAM_OK) {
            advance(c);
            st = signed_number(c, &info->pos_y, why, len);
        }
        if (st != JAM_OK)
            return st;
    }
    while (c->i < end)
        advance(c);
    return JAM_OK;
}

/* '=' between blanks. */
static enum jam_status equals(struct cursor *c, char *why, size_t len)
{
    skip_blanks(c);
    if (peek(c) != '=')
        return at(c, why, len, "expected '='");
    advance(c);
    skip_blanks(c);
    return JAM_OK;
}

/* "x = W, y = H[, rule = R]" */
static enum jam_status header(struct cursor *c, struct jam_rle_info *info, char *why, size_t len)
{
    static const char keys[2] = { 'x', 'y' };
    uint64_t *vals[2] = { &info->width, &info->height };
    for (int k = 0; k < 2; k++) {
        skip_blanks(c);
        if (k == 1) {
            if (peek(c) != ',')
                return at(c, why, len, "expected ', y = H' in the header");
            advance(c);
            skip_blanks(c);
        }
        if (peek(c) != keys[k])
            return at(c, why, len, k ? "expected y = H" : "expected the header x = W, y = H");
        advance(c);
        enum jam_status st = equals(c, why, len);
        if (st == JAM_OK)
            st = number(c, k ? UINT64_C(1) << 32 : JAM_RING_MAX_SITES, vals[k], why, len);
        if (st != JAM_OK)
            return st;
    }
    skip_blanks(c);
    info->rule[0] = '\0';
    if (peek(c) == ',') {
        advance(c);
        skip_blanks(c);
        static const char rule[] = "rule";
        for (size_t i = 0; rule[i]; i++) {
            if (peek(c) != rule[i])
                return at(c, why, len, "expected rule = R");
            advance(c);
        }
        enum jam_status st = equals(c, why, len);
        if (st != JAM_OK)
            return st;
        size_t n = 0;
        while (peek(c) >= 0 && peek(c) != '\n' && !blank((char)peek(c))) {
            if (n + 1 < sizeof info->rule)
                info->rule[n++] = (char)peek(c);
            advance(c);
        }
        info->rule[n] = '\0';
        skip_blanks(c);
    }
    if (peek(c) >= 0 && peek(c) != '\n')
        return at(c, why, len, "expected the end of the header line");
    return JAM_OK;
}

enum jam_status jam_pattern_rle(const char *text, size_t len, size_t rows_wanted,
                                struct jam_rle_info *info, char **spec, char *why,
                                size_t why_len)
{
    *spec = NULL;
    *info = (struct jam_rle_info){ 0 };
    struct cursor c = { text, len, 0, 1, 1 };
    /* Comment lines, then the header. */
    for (;;) {
        skip_blanks(&c);
        if (peek(&c) == '\n') {
            advance(&c);
            continue;
        }
        if (peek(&c) != '#')
            break;
        enum jam_status st = JAM_OK;
        if (c.len - c.i >= 6 && memcmp(c.s + c.i, "#CXRLE", 6) == 0)
            st = cxrle(&c, info, why, why_len);
        while (st == JAM_OK && peek(&c) >= 0 && peek(&c) != '\n')
            advance(&c);
        if (st != JAM_OK)
            return st;
    }
    enum jam_status st = header(&c, info, why, why_len);
    if (st != JAM_OK)
        return st;
    if (info->width == 0 || info->height == 0)
        return fail(JAM_EINVAL, why, why_len, "line %zu: an empty pattern (x = %llu, y = %llu)",
                    c.line, (unsigned long long)info->width, (unsigned long long)info->height);
    size_t keep = rows_wanted == 0 || rows_wanted > info->height ? (size_t)info->height
                                                                  : rows_wanted;
    if ((uint64_t)keep * info->width > JAM_PATTERN_MAX_CELLS)
        return fail(JAM_ERANGE, why, why_len, "a pattern of %llu x %zu cells is larger than "
                    "the %llu a file may give", (unsigned long long)info->width, keep,
                    (unsigned long long)JAM_PATTERN_MAX_CELLS);
    /* The rows kept, W sites each, joined by '/'. */
    struct out o = { 0 };
    uint64_t row = 0, x = 0;
    for (bool done = false; !done; advance(&c)) {
        if (peek(&c) < 0) {
            free(o.s);
            return at(&c, why, why_len, "expected '!' at the end of the pattern");
        }
        if (blank((char)peek(&c)) || peek(&c) == '\n')
            continue;
        size_t line = c.line, col = c.col;
        uint64_t count = 1;
        if (peek(&c) >= '0' && peek(&c) <= '9') {
            if ((st = number(&c, JAM_RING_MAX_SITES, &count, why, why_len)) != JAM_OK) {
                free(o.s);
                return st;
            }
            skip_blanks(&c);
        }
        int tag = peek(&c);
        bool empty = tag == 'b' || tag == '.', full = tag == 'o' || tag == 'A';
        if (empty || full) {
            const char *over = row >= info->height ? "more rows than the header's y"
                               : x + count > info->width ? "a row longer than the header's x"
                                                         : NULL;
            if (over) {
                free(o.s);
                return fail(JAM_EINVAL, why, why_len, "line %zu, column %zu: %s = %llu", line,
                            col, over, (unsigned long long)(row >= info->height ? info->height
                                                                               : info->width));
            }
            if (row < keep && !put(&o, full ? '1' : '0', (size_t)count))
                goto oom;
            x += count;
            continue;
        }
        if (tag != '$' && tag != '!') {
            free(o.s);
            return at(&c, why, why_len, "expected b, o, $ or ! (with a count)");
        }
        /* The end of `ends` rows: the open one padded with empty sites,
         * then whole empty rows; rows past the kept ones only counted. */
        uint64_t ends = tag == '!' ? 1 : count;
        while (ends && row < keep) {
            if (!put(&o, '0', (size_t)(info->width - x)) || (row + 1 < keep && !put(&o, '/', 1)))
                goto oom;
            row++;
            x = 0;
            ends--;
        }
        row += ends;
        x = 0;
        done = tag == '!';
    }
    for (; row < keep; row++) /* rows the pattern left out are empty */
        if (!put(&o, '0', (size_t)info->width) || (row + 1 < keep && !put(&o, '/', 1)))
            goto oom;
    *spec = o.s;
    return JAM_OK;
oom:
    free(o.s);
    return fail(JAM_ENOMEM, why, why_len, "out of memory for a %llu-site row",
                (unsigned long long)info->width);
}
