/*
 * The Nagel-Schreckenberg model (Nagel and Schreckenberg 1992) with
 * parallel update, and its slow-to-start variant (Barlovic, Santen,
 * Schadschneider and Schreckenberg 1998).  Every car, all at once:
 *
 *   1. v = min(v + 1, V)                       accelerate
 *   2. v = min(v, gap)                         do not hit the car ahead
 *   3. v = max(v - 1, 0) with probability p    (p0 if the car stood still)
 *   4. x = x + v                               move
 *
 * The randomness of step 3 is counter-based (jam_random_u16): the number
 * a car at site x draws at step t is a function of (seed, t, x) alone, so
 * the same run gives the same cars whatever the lattice's extent, the
 * threads or the order in which cars are visited.
 *
 * Two kernels, one model:
 *  - V = 1 on bit words (64 sites a word): a car moves iff the site ahead
 *    is empty and it does not brake, T X = stay | arrive, the brakes of 64
 *    sites compared at once (AVX-512: 32 16-bit lanes a compare);
 *  - any V on the cars themselves: positions and speeds in car order, the
 *    gap to the next car a subtraction.
 * Both are checked against a per-site oracle and each other at V = 1
 * (tests/test_nasch.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isa.h"
#include "jamscope_private.h"
#include "orbit.h"
#include "ring_internal.h"

struct jam_nasch {
    struct jam_nasch_params params;
    uint32_t q, q0;          /* p and p0 in units of 2^-16 */
    size_t n;                /* L, the ring's sites */
    int64_t origin;          /* the line site of ring site 0 */
    bool cars;               /* the car kernel (any V), else the words (V = 1) */
    /* The words: occupancy, cars that moved in the last step (speed 1),
     * and the next step's movers (valid when `peeked`). */
    jam_ring *cur, *next;
    uint64_t *moved, *moved_next, *movers;
    /* The cars: positions (ring sites) and speeds in car order, car `head`
     * the one at the smallest position; the _next arrays hold the next
     * step's (valid when `peeked`), so v_next is each car's next move. */
    size_t m, head;
    uint64_t *pos, *pos_next;
    uint8_t *v, *v_next;
    bool ring_valid;         /* `cur` shows the cars */
    bool peeked;             /* the next step is computed, for step `peek_t` */
    uint64_t peek_t;
    uint64_t peek_moves;     /* its total displacement */
    uint64_t peek_movers;    /* how many cars move in it */
    uint64_t *gap_zero;      /* jam_nasch_observe's bits, room for gap_words */
    size_t gap_words;
};

void jam_nasch_params_defaults(struct jam_nasch_params *params)
{
    *params = (struct jam_nasch_params){ .vmax = 5, .p = 0.25, .p0 = 0, .seed = 1 };
}

uint32_t jam_probability_q16(double p)
{
    if (!(p > 0))
        return 0;
    if (p >= 1)
        return 65536;
    return (uint32_t)(p * 65536.0 + 0.5);
}

static inline uint64_t step_key(uint64_t seed, uint64_t t)
{
    return jam_splitmix64(seed, t + 1);
}

uint64_t jam_random_step_key(uint64_t seed, uint64_t t)
{
    return step_key(seed, t);
}

#define GAMMA UINT64_C(0x9E3779B97F4A7C15)

/* jam_splitmix64, here to be inlined into the kernels. */
static inline uint64_t mix(uint64_t seed, uint64_t k)
{
    uint64_t z = seed + k * GAMMA;
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* Four sites share one 64-bit output: site x reads its 16 bits at x % 4. */
static inline uint32_t u16_at(uint64_t key, int64_t x)
{
    uint64_t block = (uint64_t)(x >> 2);
    return (uint32_t)(mix(key, block + 1) >> (16 * (unsigned)(x & 3))) & 0xFFFFu;
}

uint32_t jam_random_u16(uint64_t seed, uint64_t t, int64_t x)
{
    return u16_at(step_key(seed, t), x);
}

enum jam_status jam_nasch_check(const struct jam_nasch_params *params, char *why, size_t why_len)
{
    const char *bad = NULL;
    if (params->vmax < 1 || params->vmax > JAM_NASCH_VMAX)
        bad = "vmax";
    else if (!(params->p >= 0 && params->p <= 1))
        bad = "p";
    else if (params->slow_to_start && !(params->p0 >= 0 && params->p0 <= 1))
        bad = "p0";
    if (!bad)
        return JAM_OK;
    if (why)
        snprintf(why, why_len, strcmp(bad, "vmax") == 0 ? "V must be 1..%d" :
                 "a probability must lie in [0, 1]", JAM_NASCH_VMAX);
    return strcmp(bad, "vmax") == 0 ? JAM_ERANGE : JAM_EINVAL;
}

bool jam_nasch_is_rule184(const struct jam_nasch_params *p)
{
    return p->vmax == 1 && jam_probability_q16(p->p) == 0 &&
           (!p->slow_to_start || jam_probability_q16(p->p0) == 0);
}

bool jam_nasch_predicted_velocity(const struct jam_nasch_params *params, double rho,
                                  double *v)
{
    uint32_t q = jam_probability_q16(params->p);
    if (params->slow_to_start && jam_probability_q16(params->p0) != q)
        return false;
    if (!(rho > 0) || rho >= 1) {
        *v = 0;
        return rho > 0 ? true : false;
    }
    if (q == 0) {
        double free_flow = 1 / rho - 1;
        *v = free_flow < params->vmax ? free_flow : params->vmax;
        return true;
    }
    if (params->vmax != 1)
        return false;
    double p = q / 65536.0;
    double j = (1 - sqrt(1 - 4 * (1 - p) * rho * (1 - rho))) / 2;
    *v = j / rho;
    return true;
}

/* ---- the words (V = 1) ------------------------------------------------ */

/* Bit j of the result: whether site x0 + j brakes under threshold q (x0 a
 * multiple of 4; the 16 outputs of blocks x0/4 .. x0/4 + 15). */
static inline uint64_t brakes_plain(uint64_t key, int64_t x0, uint32_t q)
{
    /* Four compares a word at once: lanes 0 and 2 (then 1 and 3) spread
     * into 32-bit fields, where u + 65536 - q carries into bit 16 iff
     * u >= q (q is 1..65535 here). */
    const uint64_t spread = UINT64_C(0x0000FFFF0000FFFF), c = (65536u - q) * UINT64_C(0x100000001);
    const uint64_t ones = UINT64_C(0x100000001);
    uint64_t block = (uint64_t)(x0 >> 2), bits = 0;
    for (unsigned j = 0; j < 16; j++) {
        uint64_t h = mix(key, block + j + 1);
        uint64_t even = ~(((h & spread) + c) >> 16) & ones;
        uint64_t odd = ~((((h >> 16) & spread) + c) >> 16) & ones;
        uint64_t nibble = (even & 1) | (odd & 1) << 1 | (even >> 32) << 2 | (odd >> 32) << 3;
        bits |= nibble << (4 * j);
    }
    return bits;
}

#if JAM_ISA_DISPATCH
#include <immintrin.h>

JAM_TARGET_AVX512 static inline __m512i mix512(__m512i z)
{
    z = _mm512_mullo_epi64(_mm512_xor_si512(z, _mm512_srli_epi64(z, 30)),
                           _mm512_set1_epi64((long long)0xBF58476D1CE4E5B9ull));
    z = _mm512_mullo_epi64(_mm512_xor_si512(z, _mm512_srli_epi64(z, 27)),
                           _mm512_set1_epi64((long long)0x94D049BB133111EBull));
    return _mm512_xor_si512(z, _mm512_srli_epi64(z, 31));
}

/* The same 64 brakes: eight SplitMix64 outputs a vector, 32 16-bit lanes
 * compared at once. */
JAM_TARGET_AVX512 static uint64_t brakes_avx512(uint64_t key, int64_t x0, uint32_t q)
{
    const uint64_t gamma = UINT64_C(0x9E3779B97F4A7C15);
    uint64_t block = (uint64_t)(x0 >> 2);
    __m512i k = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
    __m512i base = _mm512_set1_epi64((long long)(key + (block + 1) * gamma));
    __m512i step = _mm512_mullo_epi64(k, _mm512_set1_epi64((long long)gamma));
    __m512i z0 = mix512(_mm512_add_epi64(base, step));
    __m512i z1 = mix512(_mm512_add_epi64(_mm512_add_epi64(base, step),
                                         _mm512_set1_epi64((long long)(8 * gamma))));
    __m512i vq = _mm512_set1_epi16((short)(uint16_t)q);
    uint64_t lo = _mm512_cmplt_epu16_mask(z0, vq), hi = _mm512_cmplt_epu16_mask(z1, vq);
    return lo | hi << 32;
}
#endif

static inline uint64_t brakes(uint64_t key, int64_t x0, uint32_t q)
{
    if (q == 0)
        return 0;
    if (q >= 65536)
        return ~(uint64_t)0;
#if JAM_ISA_DISPATCH
    if (jam_isa_active() == JAM_ISA_AVX512)
        return brakes_avx512(key, x0, q);
#endif
    return brakes_plain(key, x0, q);
}

uint64_t jam_random_brake_word(uint64_t key, int64_t x0, uint32_t q)
{
    return brakes(key, x0, q);
}

/* The next step on the words: movers, then the new occupancy and who moved. */
static uint64_t words_step(jam_nasch *s, uint64_t t)
{
    const jam_ring *x = s->cur;
    const size_t words = x->words;
    const uint64_t key = step_key(s->params.seed, t);
    const bool sts = s->params.slow_to_start;
    uint64_t moves = 0;
    for (size_t i = 0; i < words; i++) {
        uint64_t ahead = i + 1 < words && i > 0 ? (x->w[i] >> 1) | (x->w[i + 1] << 63)
                                                : ring_right_word(x, i);
        uint64_t c = x->w[i] & ~ahead, mv = c;
        if (c) {
            int64_t x0 = s->origin + (int64_t)(64 * i);
            uint64_t b = brakes(key, x0, s->q);
            if (sts)
                b = (s->moved[i] & b) | (~s->moved[i] & brakes(key, x0, s->q0));
            mv = c & ~b;
        }
        s->movers[i] = mv;
        moves += (uint64_t)__builtin_popcountll(mv);
    }
    /* A mover at site x arrives at x + 1; the one at L - 1 at site 0. */
    uint64_t *nw = s->next->w;
    for (size_t i = 0; i < words; i++) {
        uint64_t carry = i ? s->movers[i - 1] >> 63
                           : (s->movers[(x->sites - 1) >> 6] >> ((x->sites - 1) & 63)) & 1;
        uint64_t arrive = (s->movers[i] << 1) | carry;
        if (i == words - 1)
            arrive &= x->last_mask;
        nw[i] = (x->w[i] & ~s->movers[i]) | arrive;
        s->moved_next[i] = arrive;
    }
    return moves;
}

/* ---- the cars (any V) ------------------------------------------------- */

/* What a car step needs besides the cars. */
struct car_step {
    uint64_t n, key;
    int64_t origin;
    uint64_t vmax;
    uint32_t q, q0;          /* q0: a standing car's (q without slow-to-start) */
};

/* Car i of `count` whose next car is at `ahead` (no branches on the
 * random numbers: they are unpredictable). */
/* The empty sites from a car at x to the next car, at `ahead`, round a
 * ring of n sites. */
static inline uint64_t gap_to(uint64_t x, uint64_t ahead, uint64_t n)
{
    return ahead - x - 1 + (ahead <= x ? n : 0);
}

static inline uint64_t car_step_one(const struct car_step *c, uint64_t x, uint64_t ahead,
                                    uint8_t v, uint64_t *x_next, uint8_t *v_next)
{
    uint64_t gap = gap_to(x, ahead, c->n);
    uint64_t w = v + 1u < c->vmax ? v + 1u : c->vmax;
    w = w < gap ? w : gap;
    uint32_t qq = v ? c->q : c->q0;
    w -= (uint64_t)(w > 0 && u16_at(c->key, c->origin + (int64_t)x) < qq);
    uint64_t np = x + w;
    *x_next = np >= c->n ? np - c->n : np;
    *v_next = (uint8_t)w;
    return w;
}

#if JAM_ISA_DISPATCH
/* Eight cars at once, those whose next car is in the array (i + 1 < m):
 * the gaps, the speeds and the same generator in 64-bit lanes. */
JAM_TARGET_AVX512 static size_t cars_avx512(const struct car_step *c, const uint64_t *pos,
                                            const uint8_t *v, uint64_t *pos_next,
                                            uint8_t *v_next, size_t count, uint64_t *moves,
                                            uint64_t *movers)
{
    const __m512i one = _mm512_set1_epi64(1), n = _mm512_set1_epi64((long long)c->n);
    const __m512i vmax = _mm512_set1_epi64((long long)c->vmax);
    const __m512i gamma = _mm512_set1_epi64((long long)GAMMA);
    const __m512i key = _mm512_set1_epi64((long long)c->key);
    const __m512i origin = _mm512_set1_epi64(c->origin);
    const __m512i q = _mm512_set1_epi64(c->q), q0 = _mm512_set1_epi64(c->q0);
    const __m512i low16 = _mm512_set1_epi64(0xFFFF), three = _mm512_set1_epi64(3);
    __m512i sum = _mm512_setzero_si512();
    uint64_t moving = 0;
    size_t i = 0;
    for (; i + 8 <= count; i += 8) {
        __m512i x = _mm512_loadu_si512(pos + i), a = _mm512_loadu_si512(pos + i + 1);
        __m512i gap = _mm512_sub_epi64(_mm512_sub_epi64(a, x), one);
        gap = _mm512_mask_add_epi64(gap, _mm512_cmple_epu64_mask(a, x), gap, n);
        __m512i vv = _mm512_cvtepu8_epi64(_mm_loadl_epi64((const __m128i *)(v + i)));
        __m512i w = _mm512_min_epu64(_mm512_min_epu64(_mm512_add_epi64(vv, one), vmax), gap);
        __m512i site = _mm512_add_epi64(x, origin);
        __m512i block = _mm512_add_epi64(_mm512_srai_epi64(site, 2), one);
        __m512i z = _mm512_add_epi64(key, _mm512_mullo_epi64(block, gamma));
        z = mix512(z);
        __m512i lane = _mm512_slli_epi64(_mm512_and_si512(site, three), 4);
        __m512i u = _mm512_and_si512(_mm512_srlv_epi64(z, lane), low16);
        __m512i qq = _mm512_mask_blend_epi64(_mm512_cmpeq_epi64_mask(vv, _mm512_setzero_si512()),
                                             q, q0);
        __mmask8 brake = _mm512_cmplt_epu64_mask(u, qq) &
                         _mm512_cmpgt_epu64_mask(w, _mm512_setzero_si512());
        w = _mm512_mask_sub_epi64(w, brake, w, one);
        moving += (uint64_t)__builtin_popcount(_mm512_cmpgt_epu64_mask(w, _mm512_setzero_si512()));
        __m512i np = _mm512_add_epi64(x, w);
        np = _mm512_mask_sub_epi64(np, _mm512_cmpge_epu64_mask(np, n), np, n);
        _mm512_storeu_si512(pos_next + i, np);
        _mm_storel_epi64((__m128i *)(v_next + i), _mm512_cvtepi64_epi8(w));
        sum = _mm512_add_epi64(sum, w);
    }
    *moves += (uint64_t)_mm512_reduce_add_epi64(sum);
    *movers += moving;
    return i;
}
#endif

/* The cars' step from t: the total displacement, and in *movers how many
 * cars move. */
static uint64_t cars_step(jam_nasch *s, uint64_t t, uint64_t *movers_out)
{
    const size_t m = s->m;
    const struct car_step c = {
        .n = s->n, .key = step_key(s->params.seed, t), .origin = s->origin,
        .vmax = s->params.vmax, .q = s->q, .q0 = s->params.slow_to_start ? s->q0 : s->q,
    };
    const uint64_t *pos = s->pos;
    const uint8_t *v = s->v;
    uint64_t moves = 0, movers = 0;
    size_t i = 0;
    *movers_out = 0;
    if (m == 0)
        return 0;
#if JAM_ISA_DISPATCH
    if (jam_isa_active() == JAM_ISA_AVX512)
        i = cars_avx512(&c, pos, v, s->pos_next, s->v_next, m - 1, &moves, &movers);
#endif
    for (; i < m; i++) {
        /* The last car's next is the first, round the ring. */
        uint64_t w = car_step_one(&c, pos[i], pos[i + 1 < m ? i + 1 : 0], v[i],
                                  &s->pos_next[i], &s->v_next[i]);
        moves += w;
        movers += w > 0;
    }
    *movers_out = movers;
    return moves;
}

uint64_t jam_nasch_cars_open(uint64_t key, unsigned vmax, uint32_t q, uint32_t q0,
                             const uint64_t *pos, const uint8_t *v, size_t count,
                             uint64_t *pos_next, uint8_t *v_next, uint64_t *movers)
{
    /* A stretch that never wraps: n past any site. */
    const struct car_step c = { .n = UINT64_MAX, .key = key, .origin = 0, .vmax = vmax,
                                .q = q, .q0 = q0 };
    uint64_t moves = 0, moving = 0;
    size_t i = 0;
#if JAM_ISA_DISPATCH
    if (jam_isa_active() == JAM_ISA_AVX512)
        i = cars_avx512(&c, pos, v, pos_next, v_next, count, &moves, &moving);
#endif
    for (; i < count; i++) {
        uint64_t w = car_step_one(&c, pos[i], pos[i + 1], v[i], &pos_next[i], &v_next[i]);
        moves += w;
        moving += w > 0;
    }
    *movers = moving;
    return moves;
}

/* The cars in site order (from the head) a word at a time, each word
 * written once: a car's read-modify-write of its word cost a step's time
 * again (measured, 2 x 10^5 cars on 10^6 sites). */
static void cars_to_ring(const jam_nasch *s, const uint64_t *pos, jam_ring *ring)
{
    size_t word = 0;
    uint64_t acc = 0;
    for (size_t k = 0; k < s->m; k++) {
        size_t i = k + s->head < s->m ? k + s->head : k + s->head - s->m;
        size_t wi = (size_t)(pos[i] >> 6);
        if (wi != word) {
            ring->w[word] = acc;
            for (size_t j = word + 1; j < wi; j++)
                ring->w[j] = 0;
            word = wi;
            acc = 0;
        }
        acc |= UINT64_C(1) << (pos[i] & 63);
    }
    ring->w[word] = acc;
    for (size_t j = word + 1; j < ring->words; j++)
        ring->w[j] = 0;
}

/* ---- the model -------------------------------------------------------- */

enum jam_status jam_nasch_create_kernel(const struct jam_nasch_params *params,
                                        const jam_ring *init, int64_t origin, bool cars,
                                        jam_nasch **out)
{
    *out = NULL;
    if (jam_nasch_check(params, NULL, 0) != JAM_OK || origin % 64 != 0)
        return JAM_EINVAL;
    jam_nasch *s = calloc(1, sizeof *s);
    if (!s)
        return JAM_ENOMEM;
    s->params = *params;
    s->q = jam_probability_q16(params->p);
    s->q0 = params->slow_to_start ? jam_probability_q16(params->p0) : s->q;
    s->n = jam_ring_sites(init);
    s->origin = origin;
    s->cars = cars || params->vmax > 1;
    size_t words = jam_ring_word_count(init);
    s->cur = jam_ring_new(s->n);
    s->next = jam_ring_new(s->n);
    s->movers = calloc(words, sizeof *s->movers);
    if (!s->cur || !s->next || !s->movers)
        goto nomem;
    jam_ring_copy(s->cur, init);
    s->ring_valid = true;
    if (!s->cars) {
        s->moved = calloc(words, sizeof *s->moved);
        s->moved_next = calloc(words, sizeof *s->moved_next);
        if (!s->moved || !s->moved_next)
            goto nomem;
        if (params->start_moving)
            for (size_t i = 0; i < words; i++)
                s->moved[i] = init->w[i] & ~ring_right_word(init, i);
    } else {
        s->m = jam_ring_count(init);
        size_t cap = s->m ? s->m : 1;
        s->pos = malloc(cap * sizeof *s->pos);
        s->pos_next = malloc(cap * sizeof *s->pos_next);
        s->v = calloc(cap, 1);
        s->v_next = calloc(cap, 1);
        if (!s->pos || !s->pos_next || !s->v || !s->v_next)
            goto nomem;
        size_t k = 0;
        for (size_t x = jam_ring_next_set(init, 0); x < s->n; x = jam_ring_next_set(init, x + 1))
            s->pos[k++] = x;
        for (size_t i = 0; params->start_moving && i < s->m; i++) {
            uint64_t gap = gap_to(s->pos[i], s->pos[(i + 1) % s->m], s->n);
            s->v[i] = (uint8_t)(gap < params->vmax ? gap : params->vmax);
        }
    }
    *out = s;
    return JAM_OK;
nomem:
    jam_nasch_destroy(s);
    return JAM_ENOMEM;
}

enum jam_status jam_nasch_create(const struct jam_nasch_params *params, const jam_ring *init,
                                 int64_t origin, jam_nasch **out)
{
    return jam_nasch_create_kernel(params, init, origin, false, out);
}

void jam_nasch_destroy(jam_nasch *s)
{
    if (!s)
        return;
    jam_ring_destroy(s->cur);
    jam_ring_destroy(s->next);
    free(s->moved);
    free(s->moved_next);
    free(s->movers);
    free(s->pos);
    free(s->pos_next);
    free(s->v);
    free(s->v_next);
    free(s->gap_zero);
    free(s);
}

const struct jam_nasch_params *jam_nasch_params(const jam_nasch *s)
{
    return &s->params;
}

/* The next step (from step t), computed once however often it is asked. */
static void peek(jam_nasch *s, uint64_t t)
{
    if (s->peeked && s->peek_t == t)
        return;
    if (s->cars) {
        s->peek_moves = cars_step(s, t, &s->peek_movers);
    } else {
        /* At V = 1 each mover moves one site. */
        s->peek_moves = words_step(s, t);
        s->peek_movers = s->peek_moves;
    }
    s->peeked = true;
    s->peek_t = t;
}

void jam_nasch_step(jam_nasch *s, uint64_t t)
{
    peek(s, t);
    s->peeked = false;
    if (!s->cars) {
        jam_ring *r = s->cur;
        s->cur = s->next;
        s->next = r;
        uint64_t *w = s->moved;
        s->moved = s->moved_next;
        s->moved_next = w;
        return;
    }
    uint64_t *p = s->pos;
    s->pos = s->pos_next;
    s->pos_next = p;
    uint8_t *v = s->v;
    s->v = s->v_next;
    s->v_next = v;
    /* Cars that crossed site L - 1 are now the first ones: the head moves
     * back over them (with two or more cars the head itself never wraps). */
    if (s->m > 1)
        while (s->pos[(s->head + s->m - 1) % s->m] < s->pos[s->head])
            s->head = (s->head + s->m - 1) % s->m;
    s->ring_valid = false;
}

const jam_ring *jam_nasch_ring(jam_nasch *s)
{
    if (!s->ring_valid) {
        cars_to_ring(s, s->pos, s->cur);
        s->ring_valid = true;
    }
    return s->cur;
}

size_t jam_nasch_cars(const jam_nasch *s)
{
    return s->cars ? s->m : jam_ring_count(s->cur);
}

uint64_t jam_nasch_next_moves(jam_nasch *s, uint64_t t)
{
    peek(s, t);
    return s->peek_moves;
}

/* Car i's gap to car i + 1 (the last's to the first, round the ring):
 * bit i of zero set where there is none, and the gaps of two sites or
 * more counted and their longest found, in one pass over the positions. */
JAM_KERNEL_BODY gaps_isa_body(const uint64_t *pos, size_t m, uint64_t n, uint64_t *zero,
                          uint64_t *holes, uint64_t *widest)
{
    uint64_t h = 0, most = 0;
    for (size_t k = 0; k * 64 < m; k++) {
        size_t end = m - k * 64 < 64 ? m - k * 64 : 64;
        uint64_t bits = 0;
        for (size_t j = 0; j < end; j++) {
            size_t i = k * 64 + j;
            uint64_t gap = gap_to(pos[i], pos[i + 1 < m ? i + 1 : 0], n);
            bits |= (uint64_t)(gap == 0) << j;
            h += gap >= 2;
            most = gap > most ? gap : most;
        }
        zero[k] = bits;
    }
    *holes = h;
    *widest = most;
}
JAM_ISA_VARIANTS(gaps_isa, (const uint64_t *pos, size_t m, uint64_t n, uint64_t *zero,
                            uint64_t *holes, uint64_t *widest),
                 (pos, m, n, zero, holes, widest))

#if JAM_ISA_DISPATCH
/* gaps eight cars a vector, the gapless bits straight from the compare's
 * mask: the compiler's version of the loop stayed scalar (1.2 ns a car). */
JAM_TARGET_AVX512 static void gaps_avx512(const uint64_t *pos, size_t m, uint64_t n,
                                          uint64_t *zero, uint64_t *holes, uint64_t *widest)
{
    const __m512i one = _mm512_set1_epi64(1), two = _mm512_set1_epi64(2);
    const __m512i nn = _mm512_set1_epi64((long long)n);
    __m512i most = _mm512_setzero_si512();
    uint64_t h = 0;
    size_t i = 0;
    memset(zero, 0, ((m + 63) / 64) * sizeof *zero);
    for (; i + 9 <= m; i += 8) {
        __m512i x = _mm512_loadu_si512(pos + i), a = _mm512_loadu_si512(pos + i + 1);
        __m512i gap = _mm512_sub_epi64(_mm512_sub_epi64(a, x), one);
        gap = _mm512_mask_add_epi64(gap, _mm512_cmple_epu64_mask(a, x), gap, nn);
        uint64_t z = (uint64_t)_mm512_cmpeq_epi64_mask(gap, _mm512_setzero_si512());
        zero[i >> 6] |= z << (i & 63);
        h += (uint64_t)__builtin_popcount(_mm512_cmpge_epu64_mask(gap, two));
        most = _mm512_max_epu64(most, gap);
    }
    uint64_t w = (uint64_t)_mm512_reduce_max_epu64(most);
    for (; i < m; i++) {
        uint64_t gap = gap_to(pos[i], pos[i + 1 < m ? i + 1 : 0], n);
        zero[i >> 6] |= (uint64_t)(gap == 0) << (i & 63);
        h += gap >= 2;
        w = gap > w ? gap : w;
    }
    *holes = h;
    *widest = w;
}
#endif

static void gaps(const uint64_t *pos, size_t m, uint64_t n, uint64_t *zero, uint64_t *holes,
                 uint64_t *widest)
{
#if JAM_ISA_DISPATCH
    if (jam_isa_active() == JAM_ISA_AVX512) {
        gaps_avx512(pos, m, n, zero, holes, widest);
        return;
    }
#endif
    gaps_isa(pos, m, n, zero, holes, widest);
}

/* A cluster is a run of cars with no gap between them: k gapless cars in
 * a row are a cluster of k + 1, so the clusters and their longest length
 * are the runs of ones of the gapless bits, round the cars as the cars go
 * round the ring; a hole cluster is a gap of two sites or more.  The cars
 * are a fortieth of the ring's sites at density 0.2, V = 5: their gaps
 * cost less than drawing the ring and observing it (measured, 2 x 10^5
 * cars on 10^6 sites, 60 us against 350 us). */
bool jam_nasch_observe(jam_nasch *s, uint64_t t, struct jam_observables *out)
{
    if (!s->cars || s->m < 2 || s->m >= s->n)
        return false;
    const size_t words = (s->m + 63) / 64;
    if (words > s->gap_words) {
        uint64_t *bits = realloc(s->gap_zero, words * sizeof *bits);
        if (!bits)
            return false;
        s->gap_zero = bits;
        s->gap_words = words;
    }
    uint64_t holes, widest, runs, longest;
    gaps(s->pos, s->m, s->n, s->gap_zero, &holes, &widest);
    struct jam_ring bits = { .sites = s->m, .words = words, .w = s->gap_zero,
                             .last_mask = s->m % 64 ? (UINT64_C(1) << (s->m % 64)) - 1
                                                    : ~UINT64_C(0) };
    jam_ring_ones_runs(&bits, &runs, &longest);
    *out = (struct jam_observables){
        .sites = s->n, .particles = s->m, .clusters = runs, .hole_clusters = holes,
        .longest_cluster = runs ? longest + 1 : 0, .longest_hole_cluster = widest >= 2 ? widest : 0,
        .free = jam_nasch_next_movers(s, t), .moves = jam_nasch_next_moves(s, t),
    };
    return true;
}

uint64_t jam_nasch_next_movers(jam_nasch *s, uint64_t t)
{
    peek(s, t);
    return s->peek_movers;
}

/* The next step's movers as a mask of the current configuration. */
const uint64_t *jam_nasch_movers(jam_nasch *s, uint64_t t)
{
    peek(s, t);
    if (s->cars) {
        memset(s->movers, 0, s->cur->words * sizeof *s->movers);
        for (size_t i = 0; i < s->m; i++)
            if (s->v_next[i])
                s->movers[s->pos[i] >> 6] |= UINT64_C(1) << (s->pos[i] & 63);
    }
    return s->movers;
}

enum jam_status jam_nasch_set_speeds(jam_nasch *s, const uint8_t *speed)
{
    /* Checked whole before anything changes. */
    if (s->cars) {
        for (size_t i = 0; i < s->m; i++)
            if (speed[s->pos[i]] > s->params.vmax)
                return JAM_ERANGE;
        for (size_t i = 0; i < s->m; i++)
            s->v[i] = speed[s->pos[i]];
    } else {
        /* V = 1: a car's speed is whether it moved, the words' `moved`. */
        const uint64_t *w = jam_ring_words(s->cur);
        for (size_t i = 0; i < s->cur->words; i++)
            for (uint64_t bits = w[i]; bits; bits &= bits - 1)
                if (speed[64 * i + (size_t)__builtin_ctzll(bits)] > 1)
                    return JAM_ERANGE;
        for (size_t i = 0; i < s->cur->words; i++) {
            uint64_t moved = 0;
            for (uint64_t bits = w[i]; bits; bits &= bits - 1) {
                unsigned j = (unsigned)__builtin_ctzll(bits);
                moved |= (uint64_t)(speed[64 * i + j] > 0) << j;
            }
            s->moved[i] = moved;
        }
    }
    s->peeked = false;
    return JAM_OK;
}

void jam_nasch_displacements(jam_nasch *s, uint64_t t, uint64_t *disp, size_t count)
{
    peek(s, t);
    if (s->cars) {
        /* Site order: the cars from the head on, then those before it. */
        size_t k = 0;
        for (size_t i = s->head; i < s->m && k < count; i++)
            disp[k++] = s->v_next[i];
        for (size_t i = 0; i < s->head && k < count; i++)
            disp[k++] = s->v_next[i];
        return;
    }
    size_t k = 0;
    for (size_t i = 0; i < s->cur->words && k < count; i++)
        for (uint64_t w = s->cur->w[i]; w && k < count; w &= w - 1)
            disp[k++] = (s->movers[i] >> __builtin_ctzll(w)) & 1;
}

void jam_nasch_speeds(jam_nasch *s, uint8_t *speed)
{
    memset(speed, 0, s->n);
    if (s->cars) {
        for (size_t i = 0; i < s->m; i++)
            speed[s->pos[i]] = s->v[i];
        return;
    }
    for (size_t i = 0; i < s->cur->words; i++)
        for (uint64_t w = s->moved[i]; w; w &= w - 1)
            speed[64 * i + (size_t)__builtin_ctzll(w)] = 1;
}

/* ---- the deterministic model's orbit (p = 0) ---------------------------- */

bool jam_nasch_deterministic(const struct jam_nasch_params *p)
{
    return jam_probability_q16(p->p) == 0 &&
           (!p->slow_to_start || jam_probability_q16(p->p0) == 0);
}

/* dst takes src's state (two models of one ring and one kernel). */
static void copy_state(jam_nasch *dst, jam_nasch *src)
{
    jam_ring_copy(dst->cur, jam_nasch_ring(src));
    dst->ring_valid = true;
    dst->peeked = false;
    if (!src->cars) {
        memcpy(dst->moved, src->moved, src->cur->words * sizeof *src->moved);
        return;
    }
    memcpy(dst->pos, src->pos, src->m * sizeof *src->pos);
    memcpy(dst->v, src->v, src->m);
    dst->head = src->head;
}

/* The same configuration and speeds (cars compared from their heads). */
static bool same_state(jam_nasch *a, jam_nasch *b)
{
    if (!jam_ring_equal(jam_nasch_ring(a), jam_nasch_ring(b)))
        return false;
    if (!a->cars)
        return memcmp(a->moved, b->moved, a->cur->words * sizeof *a->moved) == 0;
    for (size_t k = 0; k < a->m; k++) {
        size_t i = (a->head + k) % a->m, j = (b->head + k) % b->m;
        if (a->v[i] != b->v[j])
            return false;
    }
    return true;
}

static jam_nasch *clone(jam_nasch *s)
{
    jam_nasch *c;
    if (jam_nasch_create_kernel(&s->params, jam_nasch_ring(s), s->origin, s->cars, &c) != JAM_OK)
        return NULL;
    copy_state(c, s);
    return c;
}

/* Brent's method (orbit.c) over (cars, speeds): slot 0 the tortoise,
 * slot 1 the hare.  The model is deterministic here, so a step's time
 * (the generator's counter) does not matter. */
struct nasch_orbit {
    jam_nasch *x0, *slot[2];
};

static void orbit_reset(void *ctx, int slot)
{
    struct nasch_orbit *o = ctx;
    copy_state(o->slot[slot], o->x0);
}

static void orbit_step(void *ctx, int slot)
{
    struct nasch_orbit *o = ctx;
    jam_nasch_step(o->slot[slot], 0);
}

static void orbit_save(void *ctx)
{
    struct nasch_orbit *o = ctx;
    copy_state(o->slot[0], o->slot[1]);
}

static bool orbit_equal(void *ctx)
{
    struct nasch_orbit *o = ctx;
    return same_state(o->slot[0], o->slot[1]);
}

enum jam_status jam_nasch_cycle_find(jam_nasch *x0, uint64_t max_steps, uint64_t *transient,
                                     uint64_t *period, uint64_t *moves)
{
    if (!jam_nasch_deterministic(&x0->params))
        return JAM_EINVAL;
    struct nasch_orbit o = { x0, { clone(x0), clone(x0) } };
    enum jam_status st = o.slot[0] && o.slot[1] ? JAM_OK : JAM_ENOMEM;
    uint64_t mu = 0;
    if (st == JAM_OK) {
        struct orbit_ops ops = { &o, orbit_reset, orbit_step, orbit_save, orbit_equal };
        st = jam_orbit_find(&ops, max_steps, &mu, period);
    }
    if (st == JAM_OK) {
        /* Slot 0 holds the configuration at t = mu. */
        *transient = mu;
        *moves = jam_nasch_next_moves(o.slot[0], mu);
    }
    jam_nasch_destroy(o.slot[0]);
    jam_nasch_destroy(o.slot[1]);
    return st;
}
