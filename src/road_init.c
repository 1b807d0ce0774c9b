/*
 * Initial roads from a spec: literal rows joined by '/', blocked:k=K0 with
 * an optional +SPEC for the rows above, or a 1D spec for every row (row y
 * drawn with seed S + y, so the rows differ).
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "jamscope.h"
#include "jamscope_private.h"

static jam_road *fail(enum jam_status *status, enum jam_status st, char *why,
                      size_t len, const char *fmt, ...)
{
    *status = st;
    if (why && len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, len, fmt, ap);
        va_end(ap);
    }
    return NULL;
}

/* Fills rows first.. of the road from a 1D spec, row y with seed S + y. */
static jam_road *fill_rows(jam_road *road, size_t first, const char *text,
                           enum jam_status *status, char *why, size_t len)
{
    struct jam_init_spec spec;
    char sub[200];
    uint64_t n = jam_road_sites(road), sites;
    enum jam_status st = jam_init_parse(text, &spec, sub, sizeof sub);
    if (st == JAM_OK)
        st = jam_init_sites(&spec, n, &sites, sub, sizeof sub);
    if (st != JAM_OK) {
        jam_init_finish(&spec); /* safe after a failed parse: nothing held */
        jam_road_destroy(road);
        return fail(status, st, why, len, "%s", sub);
    }
    jam_ring *row = jam_ring_new((size_t)n);
    if (!row) {
        jam_init_finish(&spec);
        jam_road_destroy(road);
        return fail(status, JAM_ENOMEM, why, len, "out of memory");
    }
    uint64_t seed = spec.seed;
    for (size_t y = first; y < jam_road_rows(road); y++) {
        spec.seed = seed + y;
        jam_init_fill(&spec, row);
        memcpy(jam_road_words_mut(road) + y * jam_road_stride(road), jam_ring_words(row),
               jam_ring_word_count(row) * sizeof(uint64_t));
    }
    jam_ring_destroy(row);
    jam_init_finish(&spec);
    return road;
}

jam_road *jam_road_parse(const char *text, uint64_t n_given, uint64_t k_given,
                             enum jam_status *status, char *why, size_t why_len)
{
    *status = JAM_OK;
    if (strchr(text, '/') || strspn(text, "01") == strlen(text)) {
        /* Literal rows: every row the same length, only 0 and 1. */
        size_t n = strcspn(text, "/"), k = 1;
        for (const char *p = text; *p; p++) {
            if (*p == '/')
                k++;
            else if (*p != '0' && *p != '1')
                return fail(status, JAM_EINVAL, why, why_len,
                            "invalid character '%c' at position %zu (expected 0, 1 or /)",
                            *p, (size_t)(p - text) + 1);
        }
        for (const char *p = text; *p;) {
            size_t len = strcspn(p, "/");
            if (len != n || len == 0)
                return fail(status, JAM_EINVAL, why, why_len,
                            "the rows must all be of one length (%zu), row %zu has %zu",
                            n, (size_t)(p - text) / (n + 1), len);
            p += len + (p[len] == '/');
        }
        if ((n_given && n_given != n) || (k_given && k_given != k))
            return fail(status, JAM_EINVAL, why, why_len,
                        "the literal is %zu x %zu but -N/-K say %llu x %llu", n, k,
                        (unsigned long long)(n_given ? n_given : n),
                        (unsigned long long)(k_given ? k_given : k));
        jam_road *road = jam_road_new(n, k);
        if (!road)
            return fail(status, JAM_ENOMEM, why, why_len, "out of memory");
        for (size_t y = 0; y < k; y++)
            for (size_t x = 0; x < n; x++)
                jam_road_set(road, x, y, text[y * (n + 1) + x] == '1');
        return road;
    }
    if (!n_given || !k_given)
        return fail(status, JAM_EINVAL, why, why_len,
                    "this generator needs the road's size (-N and -K)");
    size_t bytes;
    if (jam_road_bytes(n_given, k_given, &bytes) != JAM_OK)
        return fail(status, JAM_ERANGE, why, why_len, "a %llu x %llu road is too large",
                    (unsigned long long)n_given, (unsigned long long)k_given);
    jam_road *road = jam_road_new((size_t)n_given, (size_t)k_given);
    if (!road)
        return fail(status, JAM_ENOMEM, why, why_len, "out of memory");
    if (strncmp(text, "blocked:k=", 10) != 0)
        return fill_rows(road, 0, text, status, why, why_len);

    /* blocked:k=K0[+SPEC] */
    const char *num = text + 10, *plus = strchr(num, '+');
    size_t digits = plus ? (size_t)(plus - num) : strlen(num);
    uint64_t k0 = 0;
    char detail[200];
    if (jam_parse_u64(num, digits, 10, UINT32_MAX, &k0, detail, sizeof detail) != JAM_OK) {
        jam_road_destroy(road);
        return fail(status, JAM_EINVAL, why, why_len, "blocked: k: %s (expected "
                    "blocked:k=K0[+SPEC])", detail);
    }
    if (k0 >= k_given) {
        jam_road_destroy(road);
        return fail(status, JAM_ERANGE, why, why_len,
                    "blocked: k=%llu needs at least %llu rows", (unsigned long long)k0,
                    (unsigned long long)k0 + 1);
    }
    if (plus && !fill_rows(road, (size_t)k0 + 1, plus + 1, status, why, why_len))
        return NULL;
    for (size_t y = 0; y <= k0; y++)
        for (size_t x = 0; x < n_given; x++)
            jam_road_set(road, x, y, y < k0 || x % 2 == 1);
    return road;
}

enum jam_status jam_road_from_spec(const char *text, uint64_t n_given, uint64_t k_given,
                                   jam_road **road, char *why, size_t why_len)
{
    enum jam_status st = JAM_OK;
    *road = jam_road_parse(text, n_given, k_given, &st, why, why_len);
    return *road ? JAM_OK : st != JAM_OK ? st : JAM_ENOMEM;
}
