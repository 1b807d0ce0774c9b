/*
 * Initial configurations from a spec string (the CLI's --init):
 *
 *   0011011100010          a literal, site 0 first; N is its length
 *   0011011100010@X        the literal from site X on (the line: sites
 *                          X..X+len-1; a ring: rotated to start at X mod N)
 *   random:rho=R[,seed=S]  each site independently occupied with
 *                          probability R (R also as P/Q)
 *   random:m=M[,seed=S]    exactly M particles, every placement equally
 *                          likely
 *   pattern:BITS           BITS repeated from site 0 to fill N
 *   jam:m=M[,at=X]         one cluster of M particles from site X on
 *   sturmian:rho=R[,phase=P]  X(x) = floor((x+1)R + P) - floor(xR + P)
 *   halves:left=SPEC,right=SPEC  SPEC's sites x < 0 and x >= 0
 *
 * Randomness is SplitMix64 (splitmix.c) with the spec's seed, 1 by default.
 * random:rho: site x is occupied iff (out(x + 1) >> 11) * 2^-53 < R, so a
 * site's value depends on x and the seed alone.  random:m: Knuth's
 * selection sampling (TAOCP 3.4.2, Algorithm S) walks x = 0..N-1 and takes
 * site x iff a uniform integer below N - x is below the number still to
 * place; uniform integers come from outputs 1, 2, ... in order, rejecting
 * those below 2^64 mod b and reducing the rest mod b.
 *
 * Every generator but random:m is a pure function of the site x in Z
 * (jam_init_site), so any window of the unbounded line is reproducible from
 * the spec alone; a ring of N sites holds the line's sites 0..N-1, except
 * that pattern and jam wrap round the ring.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isa.h"
#include "ring_internal.h"

static enum jam_status fail(enum jam_status status, char *why, size_t len,
                            const char *fmt, ...)
{
    if (why && len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, len, fmt, ap);
        va_end(ap);
    }
    return status;
}

/* A run of bits; `offset` is where it starts in the whole spec, so that a
 * bad character is reported at its position in what the user typed. */
static enum jam_status parse_bits(const char *s, size_t len, size_t offset,
                                  char *why, size_t why_len)
{
    if (len == 0)
        return fail(JAM_EINVAL, why, why_len, "no sites given");
    for (size_t i = 0; i < len; i++) {
        if (s[i] != '0' && s[i] != '1')
            return fail(JAM_EINVAL, why, why_len,
                        "invalid character '%c' at position %zu (expected 0 or 1)",
                        s[i], offset + i + 1);
    }
    return JAM_OK;
}

/* A parameter's value, `offset` bytes into the whole spec: why names the
 * key and the bad character's position in what the user typed. */
static enum jam_status keyed(enum jam_status st, const char *key, char *why, size_t why_len)
{
    if (st != JAM_OK && why && why_len) {
        /* "'VALUE' is ..." reads "key=VALUE is ...". */
        char detail[200];
        snprintf(detail, sizeof detail, "%s", why);
        const char *close = detail[0] == '\'' ? strchr(detail + 1, '\'') : NULL;
        if (close)
            fail(st, why, why_len, "%s=%.*s%s", key, (int)(close - detail - 1), detail + 1,
                 close + 1);
        else
            fail(st, why, why_len, "%s: %s", key, detail);
    }
    return st;
}

/* Parses "key=value,key=value" for the generators; `allowed` lists the
 * keys this generator takes, `seen` collects which appeared (bit i for
 * allowed[i]). */
static enum jam_status parse_params(const char *gen, const char *text, const char *s,
                                    const char *const *allowed,
                                    struct jam_init_spec *spec, unsigned *seen,
                                    char *why, size_t why_len)
{
    *seen = 0;
    if (*s == '\0')
        return fail(JAM_EINVAL, why, why_len, "%s: no parameters given", gen);
    while (*s) {
        size_t len = strcspn(s, ",");
        const char *eq = memchr(s, '=', len);
        if (!eq)
            return fail(JAM_EINVAL, why, why_len,
                        "%s: expected key=value, got '%.*s'", gen, (int)len, s);
        size_t klen = (size_t)(eq - s);
        const char *val = eq + 1;
        size_t vlen = len - klen - 1;
        unsigned i = 0;
        while (allowed[i] && (strlen(allowed[i]) != klen ||
                              strncmp(allowed[i], s, klen) != 0))
            i++;
        if (!allowed[i])
            return fail(JAM_EINVAL, why, why_len, "%s: unknown parameter '%.*s'",
                        gen, (int)klen, s);
        if (*seen & (1u << i))
            return fail(JAM_EINVAL, why, why_len, "%s: '%s' given twice", gen,
                        allowed[i]);
        *seen |= 1u << i;

        enum jam_status st;
        const char *key = allowed[i];
        size_t at = (size_t)(val - text);
        if (strcmp(key, "rho") == 0)
            st = jam_parse_density(val, vlen, at, &spec->rho, why, why_len);
        else if (strcmp(key, "m") == 0)
            st = jam_parse_u64(val, vlen, at, UINT64_MAX, &spec->m, why, why_len);
        else if (strcmp(key, "seed") == 0)
            st = jam_parse_u64(val, vlen, at, UINT64_MAX, &spec->seed, why, why_len);
        else if (strcmp(key, "phase") == 0)
            st = jam_parse_real(val, vlen, at, &spec->phase, why, why_len);
        else
            st = jam_parse_i64(val, vlen, at, INT64_MIN, INT64_MAX, &spec->at, why, why_len);
        st = keyed(st, key, why, why_len);
        if (st != JAM_OK)
            return st;
        s += len;
        if (*s == ',') {
            s++;
            if (*s == '\0')
                return fail(JAM_EINVAL, why, why_len, "%s: trailing ','", gen);
        }
    }
    return JAM_OK;
}

/* halves:left=SPEC,right=SPEC.  The specs may hold commas themselves, so
 * the right one starts after the last ",right=". */
static enum jam_status parse_halves(const char *rest, struct jam_init_spec *spec,
                                    char *why, size_t why_len)
{
    const char *split = NULL;
    for (const char *p = strstr(rest, ",right="); p; p = strstr(p + 1, ",right="))
        split = p;
    if (strncmp(rest, "left=", 5) != 0 || !split)
        return fail(JAM_EINVAL, why, why_len,
                    "halves: expected halves:left=SPEC,right=SPEC");
    size_t len = (size_t)(split - rest) - 5;
    /* The left spec must be a string of its own; it lives after the spec
     * struct in one allocation, so jam_init_finish frees both. */
    struct jam_init_spec *left = calloc(1, sizeof *left + len + 1);
    struct jam_init_spec *right = calloc(1, sizeof *right);
    if (!left || !right) {
        free(left);
        free(right);
        return fail(JAM_ENOMEM, why, why_len, "out of memory");
    }
    char *left_text = (char *)(left + 1);
    memcpy(left_text, rest + 5, len);
    char sub[200];
    enum jam_status st = jam_init_parse(left_text, left, sub, sizeof sub);
    if (st != JAM_OK) {
        fail(st, why, why_len, "halves: left: %s", sub);
        goto bad;
    }
    st = jam_init_parse(split + 7, right, sub, sizeof sub);
    if (st != JAM_OK) {
        jam_init_finish(left);
        fail(st, why, why_len, "halves: right: %s", sub);
        goto bad;
    }
    if (left->kind == JAM_INIT_RANDOM_M || right->kind == JAM_INIT_RANDOM_M) {
        jam_init_finish(left);
        jam_init_finish(right);
        st = fail(JAM_EINVAL, why, why_len,
                  "halves: random:m is not defined on a half-line; use random:rho");
        goto bad;
    }
    spec->kind = JAM_INIT_HALVES;
    spec->left = left;
    spec->right = right;
    return JAM_OK;
bad:
    free(left);
    free(right);
    return st;
}

/* A literal's or pattern's bits, checked and copied: the spec owns its
 * text (jam_init_finish frees it), so the caller's string may go. */
static enum jam_status own_bits(struct jam_init_spec *spec, const char *bits, size_t offset,
                                char *why, size_t why_len)
{
    size_t len = strlen(bits);
    enum jam_status st = parse_bits(bits, len, offset, why, why_len);
    if (st != JAM_OK)
        return st;
    char *copy = malloc(len + 1);
    if (!copy)
        return fail(JAM_ENOMEM, why, why_len, "out of memory for the spec's %zu sites", len);
    memcpy(copy, bits, len + 1);
    spec->owned = copy;
    spec->bits = copy;
    spec->bits_len = len;
    return JAM_OK;
}

enum jam_status jam_init_parse(const char *text, struct jam_init_spec *spec,
                               char *why, size_t why_len)
{
    *spec = (struct jam_init_spec){ .kind = JAM_INIT_LITERAL, .seed = 1 };
    const char *colon = strchr(text, ':');
    if (!colon) {
        const char *at = strchr(text, '@');
        if (!at)
            return own_bits(spec, text, 0, why, why_len);
        size_t len = (size_t)(at - text);
        enum jam_status st = jam_parse_i64(at + 1, strlen(at + 1), len + 1, -(INT64_C(1) << 62),
                                           INT64_C(1) << 62, &spec->at, why, why_len);
        if (st != JAM_OK)
            return st;
        char *bits = malloc(len + 1);
        if (!bits)
            return fail(JAM_ENOMEM, why, why_len, "out of memory for the spec's %zu sites", len);
        memcpy(bits, text, len);
        bits[len] = '\0';
        st = own_bits(spec, bits, 0, why, why_len);
        free(bits);
        return st;
    }

    size_t glen = (size_t)(colon - text);
    const char *rest = colon + 1;
    unsigned seen;
    enum jam_status st;
    if (glen == 7 && strncmp(text, "pattern", 7) == 0) {
        spec->kind = JAM_INIT_PATTERN;
        return own_bits(spec, rest, glen + 1, why, why_len);
    }
    if (glen == 6 && strncmp(text, "random", 6) == 0) {
        static const char *const keys[] = { "rho", "m", "seed", NULL };
        st = parse_params("random", text, rest, keys, spec, &seen, why, why_len);
        if (st != JAM_OK)
            return st;
        if ((seen & 3u) == 0 || (seen & 3u) == 3u)
            return fail(JAM_EINVAL, why, why_len,
                        "random: give exactly one of rho=R and m=M");
        spec->kind = (seen & 1u) ? JAM_INIT_RANDOM_RHO : JAM_INIT_RANDOM_M;
        return JAM_OK;
    }
    if (glen == 3 && strncmp(text, "jam", 3) == 0) {
        static const char *const keys[] = { "m", "at", NULL };
        st = parse_params("jam", text, rest, keys, spec, &seen, why, why_len);
        if (st != JAM_OK)
            return st;
        if (!(seen & 1u))
            return fail(JAM_EINVAL, why, why_len, "jam: m=M is required");
        spec->kind = JAM_INIT_JAM;
        return JAM_OK;
    }
    if (glen == 8 && strncmp(text, "sturmian", 8) == 0) {
        static const char *const keys[] = { "rho", "phase", NULL };
        st = parse_params("sturmian", text, rest, keys, spec, &seen, why, why_len);
        if (st != JAM_OK)
            return st;
        if (!(seen & 1u))
            return fail(JAM_EINVAL, why, why_len, "sturmian: rho=R is required");
        spec->kind = JAM_INIT_STURMIAN;
        return JAM_OK;
    }
    if (glen == 6 && strncmp(text, "halves", 6) == 0)
        return parse_halves(rest, spec, why, why_len);
    return fail(JAM_EINVAL, why, why_len,
                "unknown generator '%.*s' (expected random, pattern, jam, "
                "sturmian or halves)", (int)glen, text);
}

void jam_init_finish(struct jam_init_spec *spec)
{
    if (spec->left)
        jam_init_finish(spec->left);
    if (spec->right)
        jam_init_finish(spec->right);
    free(spec->left);
    free(spec->right);
    free(spec->owned);
    spec->left = spec->right = NULL;
    spec->owned = NULL;
    spec->bits = NULL;
}

enum jam_status jam_init_sites(const struct jam_init_spec *spec,
                               uint64_t n_given, uint64_t *n, char *why,
                               size_t why_len)
{
    uint64_t sites = n_given;
    if (spec->kind == JAM_INIT_LITERAL) {
        if (n_given && n_given != spec->bits_len)
            return fail(JAM_EINVAL, why, why_len,
                        "the literal has %zu sites but -N is %llu",
                        spec->bits_len, (unsigned long long)n_given);
        sites = spec->bits_len;
    } else if (n_given == 0) {
        return fail(JAM_EINVAL, why, why_len,
                    "this generator needs the ring size (-N)");
    }
    if (sites > JAM_RING_MAX_SITES)
        return fail(JAM_ERANGE, why, why_len,
                    "N=%llu exceeds the largest ring, %llu sites",
                    (unsigned long long)sites,
                    (unsigned long long)JAM_RING_MAX_SITES);
    if ((spec->kind == JAM_INIT_RANDOM_M || spec->kind == JAM_INIT_JAM) &&
        spec->m > sites)
        return fail(JAM_ERANGE, why, why_len, "m=%llu exceeds N=%llu",
                    (unsigned long long)spec->m, (unsigned long long)sites);
    if (spec->kind == JAM_INIT_JAM && (spec->at < 0 || (uint64_t)spec->at >= sites))
        return fail(JAM_ERANGE, why, why_len, "at=%lld is not a site of N=%llu",
                    (long long)spec->at, (unsigned long long)sites);
    *n = sites;
    return JAM_OK;
}

/* random:rho's sites eight words at a time: SplitMix64 written out (as
 * splitmix.c has it) on vectors of eight lanes, lane j building word
 * i + j, so each variant (isa.h) runs it in its own registers; the test
 * (out >> 11) * 2^-53 < rho made the equal integer test
 * out >> 11 < ceil(rho 2^53) (both sides exact).  Words first..last-1. */
typedef uint64_t u64x8 __attribute__((vector_size(64)));

static inline __attribute__((always_inline)) uint64_t rho_site(uint64_t seed, uint64_t k,
                                                               uint64_t below)
{
    uint64_t z = seed + k * UINT64_C(0x9E3779B97F4A7C15);
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    z ^= z >> 31;
    return (z >> 11) < below;
}

JAM_KERNEL_BODY fill_rho_body(uint64_t *w, size_t first, size_t last, uint64_t seed,
                              uint64_t below)
{
    const u64x8 lane = { 0, 64, 128, 192, 256, 320, 384, 448 };
    size_t i = first;
    for (; i + 8 <= last; i += 8) {
        u64x8 words = { 0 };
        const u64x8 k0 = lane + ((uint64_t)i * 64 + 1);
        for (unsigned b = 0; b < 64; b++) {
            u64x8 z = seed + (k0 + b) * UINT64_C(0x9E3779B97F4A7C15);
            z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
            z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
            z ^= z >> 31;
            words |= ((u64x8)((z >> 11) < below) & 1) << b;
        }
        memcpy(w + i, &words, sizeof words);
    }
    for (; i < last; i++) {
        uint64_t word = 0;
        for (unsigned b = 0; b < 64; b++)
            word |= rho_site(seed, (uint64_t)i * 64 + 1 + b, below) << b;
        w[i] = word;
    }
}
JAM_ISA_VARIANTS(fill_rho, (uint64_t *w, size_t first, size_t last, uint64_t seed,
                            uint64_t below), (w, first, last, seed, below))

static uint64_t rho_threshold(double rho)
{
    return (uint64_t)ceil(rho * 0x1p53);
}

/* A uniform integer below `bound` (> 0) from the stream, by rejection. */
static uint64_t uniform_below(uint64_t seed, uint64_t *k, uint64_t bound)
{
    uint64_t reject_below = (0 - bound) % bound; /* 2^64 mod bound */
    for (;;) {
        uint64_t v = jam_splitmix64(seed, ++*k);
        if (v >= reject_below)
            return v % bound;
    }
}

void jam_init_fill(const struct jam_init_spec *spec, jam_ring *ring)
{
    const size_t n = ring->sites;
    jam_ring_clear(ring);
    switch (spec->kind) {
    case JAM_INIT_LITERAL:
    case JAM_INIT_PATTERN: {
        /* A literal from site `at`: bit i on site (at + i) mod N. */
        int64_t shift = spec->kind == JAM_INIT_LITERAL ? spec->at % (int64_t)n : 0;
        size_t first = (size_t)(shift < 0 ? shift + (int64_t)n : shift);
        for (size_t i = 0; i < n; i++)
            if (spec->bits[i % spec->bits_len] == '1') {
                size_t x = (first + i) % n;
                ring->w[x >> 6] |= (uint64_t)1 << (x & 63);
            }
        return;
    }
    case JAM_INIT_RANDOM_RHO: {
        const uint64_t below = rho_threshold(spec->rho);
        fill_rho(ring->w, 0, n / 64, spec->seed, below);
        for (size_t x = n / 64 * 64; x < n; x++)
            if (rho_site(spec->seed, (uint64_t)x + 1, below))
                ring->w[x >> 6] |= (uint64_t)1 << (x & 63);
        return;
    }
    case JAM_INIT_RANDOM_M: {
        uint64_t need = spec->m, k = 0;
        for (size_t x = 0; x < n && need; x++) {
            uint64_t left = n - x;
            if (need == left || uniform_below(spec->seed, &k, left) < need) {
                ring->w[x >> 6] |= (uint64_t)1 << (x & 63);
                need--;
            }
        }
        return;
    }
    case JAM_INIT_JAM:
        for (uint64_t i = 0; i < spec->m; i++)
            jam_ring_set(ring, (size_t)(((uint64_t)spec->at + i) % n), true);
        return;
    case JAM_INIT_STURMIAN:
    case JAM_INIT_HALVES:
        jam_init_fill_line(spec, 0, ring);
        return;
    }
}

bool jam_init_on_line(const struct jam_init_spec *spec)
{
    if (spec->kind == JAM_INIT_HALVES)
        return jam_init_on_line(spec->left) && jam_init_on_line(spec->right);
    return spec->kind != JAM_INIT_RANDOM_M;
}

bool jam_init_site(const struct jam_init_spec *spec, int64_t x)
{
    switch (spec->kind) {
    case JAM_INIT_LITERAL: {
        /* x - at in unsigned arithmetic: exact whenever x >= at, for any
         * at the spec may hold (INT64_MIN too). */
        uint64_t i = (uint64_t)x - (uint64_t)spec->at;
        return x >= spec->at && i < spec->bits_len && spec->bits[i] == '1';
    }
    case JAM_INIT_PATTERN: {
        int64_t len = (int64_t)spec->bits_len, i = x % len;
        return spec->bits[i < 0 ? i + len : i] == '1';
    }
    case JAM_INIT_RANDOM_RHO: {
        /* k = x + 1 in two's complement: the ring's site x >= 0 is the
         * line's site x. */
        uint64_t v = jam_splitmix64(spec->seed, (uint64_t)x + 1);
        return (double)(v >> 11) * 0x1p-53 < spec->rho;
    }
    case JAM_INIT_JAM:
        return x >= spec->at && (uint64_t)x - (uint64_t)spec->at < spec->m;
    case JAM_INIT_STURMIAN: {
        double xd = (double)x;
        return floor((xd + 1) * spec->rho + spec->phase) -
                   floor(xd * spec->rho + spec->phase) != 0;
    }
    case JAM_INIT_HALVES:
        return jam_init_site(x < 0 ? spec->left : spec->right, x);
    case JAM_INIT_RANDOM_M:
        break;
    }
    return false;
}

void jam_init_fill_line(const struct jam_init_spec *spec, int64_t origin,
                        jam_ring *ring)
{
    jam_ring_clear(ring);
    for (size_t i = 0; i < ring->sites; i++)
        if (jam_init_site(spec, origin + (int64_t)i))
            ring->w[i >> 6] |= (uint64_t)1 << (i & 63);
}

bool jam_init_line_density(const struct jam_init_spec *spec, double *rho)
{
    switch (spec->kind) {
    case JAM_INIT_RANDOM_RHO:
    case JAM_INIT_STURMIAN:
        *rho = spec->rho;
        return true;
    case JAM_INIT_PATTERN: {
        size_t ones = 0;
        for (size_t i = 0; i < spec->bits_len; i++)
            ones += spec->bits[i] == '1';
        *rho = (double)ones / (double)spec->bits_len;
        return true;
    }
    case JAM_INIT_LITERAL:
    case JAM_INIT_JAM:
        *rho = 0;
        return true;
    case JAM_INIT_HALVES:
    case JAM_INIT_RANDOM_M:
        break;
    }
    return false;
}
