/*
 * Fuzz target: every number parser (parse.c).  The first byte picks the
 * parser, the rest is the text.  Whatever is accepted must lie in range,
 * and an integer is accepted exactly when a slow reference reads it.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "jamscope.h"
#include "jamscope_private.h"

/* 128 bits: the reference cannot overflow where the parser might. */
__extension__ typedef unsigned __int128 u128;

/* The reference: all digits, and the value at most max. */
static bool u64_reference(const char *s, size_t len, uint64_t max, uint64_t *v)
{
    u128 x = 0;
    if (len == 0)
        return false;
    for (size_t i = 0; i < len; i++) {
        if (s[i] < '0' || s[i] > '9')
            return false;
        x = x * 10 + (unsigned)(s[i] - '0');
        if (x > max)
            return false;
    }
    *v = (uint64_t)x;
    return true;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 256)
        return 0;
    const char *s = (const char *)data + 1;
    size_t len = size - 1;
    char why[256] = "";
    enum jam_status st;
    switch (data[0] % 7) {
    case 0: {
        uint64_t v = 0, ref = 0, max = data[0] & 8 ? UINT64_MAX : 4096;
        st = jam_parse_u64(s, len, 0, max, &v, why, sizeof why);
        bool ok = u64_reference(s, len, max, &ref);
        if ((st == JAM_OK) != ok || (ok && v != ref))
            abort();
        break;
    }
    case 1: {
        int64_t v;
        const int64_t lim = INT64_C(1) << 62;
        st = jam_parse_i64(s, len, 3, -lim, lim, &v, why, sizeof why);
        if (st == JAM_OK && (v < -lim || v > lim))
            abort();
        break;
    }
    case 2: {
        double v;
        st = jam_parse_real(s, len, 0, &v, why, sizeof why);
        if (st == JAM_OK && !isfinite(v))
            abort();
        break;
    }
    case 3: {
        double v;
        st = jam_parse_density(s, len, 0, &v, why, sizeof why);
        if (st == JAM_OK && !(v >= 0 && v <= 1))
            abort();
        break;
    }
    case 4: {
        int64_t a, b;
        st = jam_parse_site_range(s, len, &a, &b, why, sizeof why);
        if (st == JAM_OK && (a > b || a < -(INT64_C(1) << 62) || b > INT64_C(1) << 62))
            abort();
        break;
    }
    case 5: {
        uint64_t w, h;
        st = jam_parse_size(s, len, 8192, &w, &h, why, sizeof why);
        if (st == JAM_OK && (w < 1 || h < 1 || w > 8192 || h > 8192))
            abort();
        break;
    }
    default: {
        double first, step;
        size_t count;
        st = jam_parse_density_steps(s, len, 1000000, &first, &step, &count, why, sizeof why);
        if (st == JAM_OK && (count < 1 || count > 1000000 || !(first >= 0 && first <= 1) ||
                             !(step > 0)))
            abort();
        break;
    }
    }
    if (st != JAM_OK && why[0] == '\0')
        abort(); /* a refusal always says why */
    return 0;
}
