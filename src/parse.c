/*
 * The one place jamscope reads numbers: every size, count, site, density,
 * range and list of the command line and of the init specs goes through
 * these, so they all accept the same spellings and refuse the rest with a
 * message that points at the bad character.  Pure functions of the text.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope.h"
#include "jamscope_private.h"

static enum jam_status fail(enum jam_status st, char *why, size_t why_len, const char *fmt,
                            ...) __attribute__((format(printf, 4, 5)));

static enum jam_status fail(enum jam_status st, char *why, size_t why_len, const char *fmt, ...)
{
    if (why && why_len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, why_len, fmt, ap);
        va_end(ap);
    }
    return st;
}

/* A character as a message shows it. */
static int shown(char c)
{
    return c >= 0x20 && c < 0x7f ? c : '?';
}

enum jam_status jam_parse_u64(const char *s, size_t len, size_t offset, uint64_t max,
                              uint64_t *out, char *why, size_t why_len)
{
    if (len == 0)
        return fail(JAM_EINVAL, why, why_len, "empty value (expected a non-negative integer)");
    uint64_t v = 0;
    bool over = false;
    for (size_t i = 0; i < len; i++) {
        if (s[i] < '0' || s[i] > '9')
            return fail(JAM_EINVAL, why, why_len,
                        "'%.*s' is not a non-negative integer: invalid character '%c' at "
                        "position %zu",
                        (int)len, s, shown(s[i]), offset + i + 1);
        unsigned d = (unsigned)(s[i] - '0');
        if (v > (UINT64_MAX - d) / 10)
            over = true;
        else
            v = v * 10 + d;
    }
    if (over || v > max)
        return fail(JAM_ERANGE, why, why_len, "'%.*s' is too large (at most %llu)", (int)len, s,
                    (unsigned long long)max);
    *out = v;
    return JAM_OK;
}

enum jam_status jam_parse_i64(const char *s, size_t len, size_t offset, int64_t min,
                              int64_t max, int64_t *out, char *why, size_t why_len)
{
    bool neg = len > 0 && s[0] == '-';
    if (len == neg)
        return fail(JAM_EINVAL, why, why_len, "'%.*s' is not an integer", (int)len, s);
    for (size_t i = neg; i < len; i++)
        if (s[i] < '0' || s[i] > '9')
            return fail(JAM_EINVAL, why, why_len,
                        "'%.*s' is not an integer: invalid character '%c' at position %zu",
                        (int)len, s, shown(s[i]), offset + i + 1);
    uint64_t mag;
    uint64_t limit = neg ? (uint64_t)(-(min + 1)) + 1 : (uint64_t)max;
    if (jam_parse_u64(s + neg, len - neg, 0, UINT64_MAX, &mag, NULL, 0) != JAM_OK || mag > limit ||
        (neg && min >= 0))
        return fail(JAM_ERANGE, why, why_len, "'%.*s' is out of range (%lld..%lld)", (int)len,
                    s, (long long)min, (long long)max);
    *out = neg ? (int64_t)(0 - mag) : (int64_t)mag;
    return JAM_OK;
}

/* A plain decimal: digits, at most one '.', an optional exponent; no sign
 * but a leading '-', no spaces, no hex, no inf or nan. */
static enum jam_status decimal(const char *s, size_t len, size_t offset, double *out,
                               char *why, size_t why_len)
{
    char buf[64];
    if (len == 0)
        return fail(JAM_EINVAL, why, why_len, "empty value (expected a number)");
    if (len >= sizeof buf)
        return fail(JAM_EINVAL, why, why_len, "'%.*s...' is too long for a number", 20, s);
    size_t i = s[0] == '-', digits = 0;
    bool dot = false;
    for (; i < len; i++) {
        if (s[i] >= '0' && s[i] <= '9') {
            digits++;
        } else if (s[i] == '.' && !dot) {
            dot = true;
        } else if ((s[i] == 'e' || s[i] == 'E') && digits) {
            size_t k = i + 1;
            if (k < len && (s[k] == '-' || s[k] == '+'))
                k++;
            if (k == len)
                return fail(JAM_EINVAL, why, why_len,
                            "'%.*s' is not a number: the exponent has no digits", (int)len, s);
            for (; k < len; k++)
                if (s[k] < '0' || s[k] > '9')
                    return fail(JAM_EINVAL, why, why_len,
                                "'%.*s' is not a number: invalid character '%c' at position %zu",
                                (int)len, s, shown(s[k]), offset + k + 1);
            break;
        } else {
            return fail(JAM_EINVAL, why, why_len,
                        "'%.*s' is not a number: invalid character '%c' at position %zu",
                        (int)len, s, shown(s[i]), offset + i + 1);
        }
    }
    if (!digits)
        return fail(JAM_EINVAL, why, why_len, "'%.*s' is not a number", (int)len, s);
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *end;
    double v = strtod(buf, &end);
    if (*end || !isfinite(v))
        return fail(JAM_ERANGE, why, why_len, "'%.*s' is out of range", (int)len, s);
    *out = v;
    return JAM_OK;
}

enum jam_status jam_parse_real(const char *s, size_t len, size_t offset, double *out,
                               char *why, size_t why_len)
{
    const char *slash = memchr(s, '/', len);
    if (!slash)
        return decimal(s, len, offset, out, why, why_len);
    size_t nl = (size_t)(slash - s);
    double num, den;
    enum jam_status st = decimal(s, nl, offset, &num, why, why_len);
    if (st == JAM_OK)
        st = decimal(slash + 1, len - nl - 1, offset + nl + 1, &den, why, why_len);
    if (st != JAM_OK)
        return st;
    if (den == 0)
        return fail(JAM_EINVAL, why, why_len, "'%.*s' divides by zero", (int)len, s);
    *out = num / den;
    if (!isfinite(*out))
        return fail(JAM_ERANGE, why, why_len, "'%.*s' is out of range", (int)len, s);
    return JAM_OK;
}

enum jam_status jam_parse_density(const char *s, size_t len, size_t offset, double *out,
                                  char *why, size_t why_len)
{
    double v;
    enum jam_status st = jam_parse_real(s, len, offset, &v, why, why_len);
    if (st != JAM_OK)
        return st;
    if (!(v >= 0.0 && v <= 1.0))
        return fail(JAM_ERANGE, why, why_len, "'%.*s' is outside [0, 1]", (int)len, s);
    *out = v;
    return JAM_OK;
}

enum jam_status jam_parse_site_range(const char *s, size_t len, int64_t *a, int64_t *b,
                                     char *why, size_t why_len)
{
    /* The colon after a possible leading minus sign of A. */
    const char *colon = len > 1 ? memchr(s + 1, ':', len - 1) : NULL;
    if (!colon)
        return fail(JAM_EINVAL, why, why_len, "'%.*s' is not a range A:B of sites", (int)len, s);
    const int64_t lim = INT64_C(1) << 62;
    size_t al = (size_t)(colon - s);
    enum jam_status st = jam_parse_i64(s, al, 0, -lim, lim, a, why, why_len);
    if (st == JAM_OK)
        st = jam_parse_i64(colon + 1, len - al - 1, al + 1, -lim, lim, b, why, why_len);
    if (st != JAM_OK)
        return st;
    if (*b < *a)
        return fail(JAM_EINVAL, why, why_len, "'%.*s' ends before it starts", (int)len, s);
    return JAM_OK;
}

enum jam_status jam_parse_size(const char *s, size_t len, uint64_t max, uint64_t *w,
                               uint64_t *h, char *why, size_t why_len)
{
    const char *x = memchr(s, 'x', len);
    if (!x)
        return fail(JAM_EINVAL, why, why_len, "'%.*s' is not a size WxH (e.g. 960x540)",
                    (int)len, s);
    size_t wl = (size_t)(x - s);
    enum jam_status st = jam_parse_u64(s, wl, 0, max, w, why, why_len);
    if (st == JAM_OK)
        st = jam_parse_u64(x + 1, len - wl - 1, wl + 1, max, h, why, why_len);
    if (st != JAM_OK)
        return st;
    if (*w == 0 || *h == 0)
        return fail(JAM_EINVAL, why, why_len, "'%.*s': a side of 0 pixels", (int)len, s);
    return JAM_OK;
}

enum jam_status jam_parse_density_steps(const char *s, size_t len, size_t max_count,
                                        double *first, double *step, size_t *count, char *why,
                                        size_t why_len)
{
    const char *c1 = memchr(s, ':', len);
    const char *c2 = c1 ? memchr(c1 + 1, ':', len - (size_t)(c1 + 1 - s)) : NULL;
    if (!c2)
        return fail(JAM_EINVAL, why, why_len, "expected A:B:STEP, got '%.*s'", (int)len, s);
    double a, b, d;
    size_t o1 = (size_t)(c1 + 1 - s), o2 = (size_t)(c2 + 1 - s);
    enum jam_status st = jam_parse_density(s, o1 - 1, 0, &a, why, why_len);
    if (st == JAM_OK)
        st = jam_parse_density(c1 + 1, o2 - o1 - 1, o1, &b, why, why_len);
    if (st == JAM_OK)
        st = jam_parse_real(c2 + 1, len - o2, o2, &d, why, why_len);
    if (st != JAM_OK)
        return st;
    if (a > b)
        return fail(JAM_EINVAL, why, why_len, "'%.*s': A is above B", (int)len, s);
    if (!(d > 0))
        return fail(JAM_EINVAL, why, why_len, "'%.*s': the step must be positive", (int)len, s);
    double n = floor((b - a) / d + 1e-9) + 1;
    if (!(n <= (double)max_count))
        return fail(JAM_ERANGE, why, why_len, "'%.*s' makes more than %zu densities", (int)len,
                    s, max_count);
    *first = a;
    *step = d;
    *count = (size_t)n;
    return JAM_OK;
}

enum jam_status jam_parse_rates(const char *s, size_t len, size_t max_count, double *first,
                                double *step, size_t *count, char *why, size_t why_len)
{
    *count = 1;
    *step = 0;
    enum jam_status st = memchr(s, ':', len)
                             ? jam_parse_density_steps(s, len, max_count, first, step, count,
                                                       why, why_len)
                             : jam_parse_density(s, len, 0, first, why, why_len);
    if (st == JAM_OK && !(*first > 0))
        return fail(JAM_EINVAL, why, why_len, "rates are in (0, 1]: start above 0");
    return st;
}
