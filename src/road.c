/*
 * The multi-row road of section 5, with the paper's verbal rule as the
 * specification (its formula 2D-map is inconsistent with the words; see
 * DESIGN.md).  A particle at (x, y), left first:
 *
 *   forward to (x+1, y)  if (x+1, y) is empty;
 *   else left to (x, y+1) if (x, y+1) and (x-1, y+1) are empty;
 *   else right to (x, y-1) if (x, y-1) and (x-1, y-1) are empty and
 *        (x, y-2) holds no particle;
 *   else it stays.
 *
 * Closed rows: rows outside 0..K-1 are virtual, full, and never move.
 * Walls: the same, but a virtual row passes the (x, y-2) test (its
 * particles never compete).  Periodic rows: row y +- 1 and y +- 2 are
 * taken mod K.  The far test itself may also be read as "the particle at
 * (x, y-2) does not move left" (JAM_COMPETE_MOVING), under which the
 * mirror duality of section 5 holds for every K.  Right first swaps
 * the two lane changes (the left move then needs (x, y+2) free); none
 * keeps every particle in its row.  All sites update at once from the old
 * configuration.  The extra conditions ((x-1, y+-1) empty, (x, y-+2) free)
 * are what makes targets unique: no two particles ever aim at one site,
 * so particles are conserved (check verifies both).
 *
 * Word-parallel, one row at a time: with L/R the row seen one site back or
 * ahead, F = X & ~R(X) move forward, B = X & R(X) are blocked, the lane
 * masks come from the neighbouring rows' words, and
 *     new(y) = L(F(y)) | stay(y) | LM(y-1) | RM(y+1).
 * The dual T*Y = (T Y*)* reads complemented words (virtual rows full in
 * the complemented road) and complements the result.
 */
#include <stdlib.h>
#include <string.h>

#include "isa.h"
#include "ring_internal.h"

/* K rows of N sites: the words of all rows, and each row as a ring over
 * its share of them.  One lattice: a ring is a road with K = 1, and the
 * road's per-row operations are the ring's. */
struct jam_road {
    size_t n, k, stride;
    uint64_t last_mask;
    uint64_t *w;         /* k * stride */
    struct jam_ring *row; /* k rings, row y's words at w + y * stride */
};

/* What a step needs besides the two roads: one per stepping loop. */
struct jam_road_context {
    size_t n, k, stride;
    uint64_t *x;        /* (k + 4) * stride: rows -2 .. k+1 */
    uint64_t *f, *lm, *rm; /* k * stride each: the moves */
};

void jam_road_rules_defaults(struct jam_road_rules *rules)
{
    *rules = (struct jam_road_rules){ JAM_ROWS_CLOSED, JAM_LANE_LEFT_FIRST, false,
                                      JAM_COMPETE_OCCUPIED };
}

static const char *const rows_names[] = { "closed", "periodic", "walls" };
static const char *const lanes_names[] = { "left-first", "right-first", "none" };
static const char *const compete_names[] = { "occupied", "moving" };

#define NAME_OF(names, v) ((unsigned)(v) < sizeof names / sizeof names[0] ? names[v] : NULL)

const char *jam_rows_name(enum jam_rows rows) { return NAME_OF(rows_names, rows); }
const char *jam_lane_change_name(enum jam_lane_change l) { return NAME_OF(lanes_names, l); }
const char *jam_compete_name(enum jam_compete c) { return NAME_OF(compete_names, c); }

/* The index of `name` in names[0..count), or -1. */
static int name_index(const char *name, const char *const *names, int count)
{
    for (int i = 0; name && i < count; i++)
        if (strcmp(name, names[i]) == 0)
            return i;
    return -1;
}

enum jam_status jam_rows_from_name(const char *name, enum jam_rows *rows)
{
    int i = name_index(name, rows_names, 3);
    if (i < 0)
        return JAM_EINVAL;
    *rows = (enum jam_rows)i;
    return JAM_OK;
}

enum jam_status jam_lane_change_from_name(const char *name, enum jam_lane_change *lanes)
{
    int i = name_index(name, lanes_names, 3);
    if (i < 0)
        return JAM_EINVAL;
    *lanes = (enum jam_lane_change)i;
    return JAM_OK;
}

enum jam_status jam_compete_from_name(const char *name, enum jam_compete *compete)
{
    int i = name_index(name, compete_names, 2);
    if (i < 0)
        return JAM_EINVAL;
    *compete = (enum jam_compete)i;
    return JAM_OK;
}

enum jam_status jam_road_bytes(uint64_t n, uint64_t k, size_t *bytes)
{
    size_t row;
    if (n == 0 || k == 0)
        return JAM_EINVAL;
    if (jam_ring_bytes(n, &row) != JAM_OK || k > (UINT64_C(1) << 32))
        return JAM_ERANGE;
    uint64_t total;
    /* the road, and its share of a step context: rows -2..K+1 loaded, and
     * the three move masks */
    if (__builtin_mul_overflow((uint64_t)row, 5 * k + 4, &total) || total > SIZE_MAX)
        return JAM_ERANGE;
    *bytes = (size_t)total;
    return JAM_OK;
}

jam_road *jam_road_new(size_t n, size_t k)
{
    size_t bytes;
    if (jam_road_bytes(n, k, &bytes) != JAM_OK)
        return NULL;
    jam_road *r = calloc(1, sizeof *r);
    size_t stride = (n + 63) / 64;
    uint64_t *all = calloc(k * stride, sizeof(uint64_t));
    struct jam_ring *rows = calloc(k, sizeof *rows);
    if (!r || !all || !rows) {
        free(r);
        free(all);
        free(rows);
        return NULL;
    }
    r->n = n;
    r->k = k;
    r->stride = stride;
    r->last_mask = (n % 64) ? (((uint64_t)1 << (n % 64)) - 1) : ~(uint64_t)0;
    r->w = all;
    r->row = rows;
    for (size_t y = 0; y < k; y++)
        rows[y] = (struct jam_ring){ n, stride, r->last_mask, all + y * stride };
    return r;
}

enum jam_status jam_road_context_create(size_t n, size_t k, jam_road_context **out)
{
    size_t bytes;
    *out = NULL;
    enum jam_status st = n && k ? jam_road_bytes(n, k, &bytes) : JAM_EINVAL;
    if (st != JAM_OK)
        return st;
    jam_road_context *c = calloc(1, sizeof *c);
    size_t stride = (n + 63) / 64;
    uint64_t *all = calloc((4 * k + 4) * stride, sizeof(uint64_t));
    if (!c || !all) {
        free(c);
        free(all);
        return JAM_ENOMEM;
    }
    *c = (struct jam_road_context){ n, k, stride, all, all + (k + 4) * stride, NULL, NULL };
    c->lm = c->f + k * stride;
    c->rm = c->lm + k * stride;
    *out = c;
    return JAM_OK;
}

void jam_road_context_destroy(jam_road_context *ctx)
{
    if (!ctx)
        return;
    free(ctx->x);
    free(ctx);
}

enum jam_status jam_road_moves_init(struct jam_road_moves *moves, size_t n, size_t k)
{
    size_t words = k * ((n + 63) / 64);
    *moves = (struct jam_road_moves){ calloc(words, sizeof(uint64_t)),
                                      calloc(words, sizeof(uint64_t)),
                                      calloc(words, sizeof(uint64_t)) };
    if (words && moves->forward && moves->left && moves->right)
        return JAM_OK;
    jam_road_moves_finish(moves);
    return words ? JAM_ENOMEM : JAM_EINVAL;
}

void jam_road_moves_finish(struct jam_road_moves *moves)
{
    free(moves->forward);
    free(moves->left);
    free(moves->right);
    *moves = (struct jam_road_moves){ NULL, NULL, NULL };
}

void jam_road_destroy(jam_road *road)
{
    if (!road)
        return;
    free(road->w);
    free(road->row);
    free(road);
}

const jam_ring *jam_road_row(const jam_road *road, size_t y)
{
    return y < road->k ? &road->row[y] : NULL;
}

size_t jam_road_sites(const jam_road *road) { return road->n; }
size_t jam_road_rows(const jam_road *road) { return road->k; }
size_t jam_road_stride(const jam_road *road) { return road->stride; }
const uint64_t *jam_road_words(const jam_road *road) { return road->w; }
uint64_t *jam_road_words_mut(jam_road *road) { return road->w; }

bool jam_road_get(const jam_road *road, size_t x, size_t y)
{
    return ring_bit(&road->row[y], x);
}

void jam_road_set(jam_road *road, size_t x, size_t y, bool occupied)
{
    jam_ring_set(&road->row[y], x, occupied);
}

size_t jam_road_count(const jam_road *road)
{
    size_t c = 0;
    for (size_t y = 0; y < road->k; y++)
        c += jam_ring_count(&road->row[y]);
    return c;
}

void jam_road_copy(jam_road *dst, const jam_road *src)
{
    memcpy(dst->w, src->w, src->k * src->stride * sizeof(uint64_t));
}

bool jam_road_equal(const jam_road *a, const jam_road *b)
{
    return a->n == b->n && a->k == b->k &&
           memcmp(a->w, b->w, a->k * a->stride * sizeof(uint64_t)) == 0;
}

void jam_road_complement(jam_road *road)
{
    for (size_t y = 0; y < road->k; y++)
        jam_ring_complement(&road->row[y]);
}

/* A bit row seen as a ring, for the neighbour-word helpers. */
static struct jam_ring row_ring(const jam_road *r, uint64_t *words)
{
    return (struct jam_ring){ r->n, r->stride, r->last_mask, words };
}

/* Row y of the (complemented, for the dual) road, with the virtual or
 * periodic rows round it, into the scratch rows -2 .. K+1. */
static void load_rows(const jam_road *src, jam_road_context *c, enum jam_rows rows,
                      uint64_t inv)
{
    const size_t k = src->k, st = src->stride;
    for (long y = -2; y < (long)k + 2; y++) {
        uint64_t *out = c->x + (size_t)(y + 2) * st;
        if (y >= 0 && y < (long)k) {
            const uint64_t *in = src->w + (size_t)y * st;
            for (size_t i = 0; i < st; i++)
                out[i] = in[i] ^ inv;
        } else if (rows == JAM_ROWS_PERIODIC) {
            long wrapped = ((y % (long)k) + (long)k) % (long)k;
            const uint64_t *in = src->w + (size_t)wrapped * st;
            for (size_t i = 0; i < st; i++)
                out[i] = in[i] ^ inv;
        } else {
            memset(out, 0xff, st * sizeof(uint64_t));
        }
        out[st - 1] &= src->last_mask;
    }
}

/* The moves in the source road's own terms.  For the dual, a move of a
 * particle of Y* from p to q is a move of a particle of Y from q to p: a
 * forward move becomes one back, left becomes right. */
static void report_moves(const struct jam_road_rules *rules, const jam_road *src,
                         const jam_road_context *c, const struct jam_road_moves *moves)
{
    const size_t k = src->k, st = src->stride, words = k * st;
    if (!rules->dual) {
        if (moves->forward)
            memcpy(moves->forward, c->f, words * sizeof(uint64_t));
        if (moves->left)
            memcpy(moves->left, c->lm, words * sizeof(uint64_t));
        if (moves->right)
            memcpy(moves->right, c->rm, words * sizeof(uint64_t));
        return;
    }
    for (size_t y = 0; y < k; y++) {
        struct jam_ring fr = row_ring(src, c->f + y * st);
        bool from_above = y + 1 < k || rules->rows == JAM_ROWS_PERIODIC;
        bool from_below = y > 0 || rules->rows == JAM_ROWS_PERIODIC;
        const uint64_t *rm_above = c->rm + ((y + 1) % k) * st;
        const uint64_t *lm_below = c->lm + ((y + k - 1) % k) * st;
        for (size_t i = 0; i < st; i++) {
            if (moves->forward)
                moves->forward[y * st + i] = ring_left_word(&fr, i);
            if (moves->left)
                moves->left[y * st + i] = from_above ? rm_above[i] : 0;
            if (moves->right)
                moves->right[y * st + i] = from_below ? lm_below[i] : 0;
        }
    }
}

/* Word i of the particles two rows away that could aim at the site a lane
 * change targets (the rules' far test); `real`: the row is one of the
 * road's (or wraps to one), not a virtual row. */
static uint64_t far_competitors(const struct jam_road_rules *rules, const struct jam_ring *row,
                                bool real, size_t i)
{
    if (!real)
        return rules->rows == JAM_ROWS_CLOSED && rules->compete == JAM_COMPETE_OCCUPIED
                   ? ~(uint64_t)0 : 0;
    if (rules->compete == JAM_COMPETE_OCCUPIED)
        return row->w[i];
    /* It moves across only when blocked ahead; the sites it needs are the
     * ones the lane change itself needs empty. */
    return row->w[i] & ring_right_word(row, i);
}

/* A row's moves on the words away from its ends (1 .. st - 2, no wrap):
 * each neighbour word from the word and the one beside it, and the
 * rules' choices hoisted out of the loop, so it vectorises in each ISA
 * variant (the wrap-aware word accessors per word did not). */
struct row_words {
    const uint64_t *x, *up, *dn, *far; /* far: the row two across, NULL: far_all */
    uint64_t far_all;
    bool far_moving, lanes, left_first;
    uint64_t *f, *lm, *rm;
};

JAM_KERNEL_BODY row_interior_body(const struct row_words *m, size_t end)
{
    const uint64_t *restrict x = m->x, *restrict up = m->up, *restrict dn = m->dn;
    const uint64_t *restrict far = m->far;
    uint64_t *restrict f = m->f, *restrict lm = m->lm, *restrict rm = m->rm;
    const uint64_t far_all = m->far_all;
    const bool far_moving = m->far_moving, lanes = m->lanes, left_first = m->left_first;
    for (size_t i = 1; i < end; i++) {
        uint64_t xi = x[i], ahead = (xi >> 1) | (x[i + 1] << 63), blocked = xi & ahead;
        f[i] = xi & ~ahead;
        uint64_t left_free = ~up[i] & ~((up[i] << 1) | (up[i - 1] >> 63));
        uint64_t right_free = ~dn[i] & ~((dn[i] << 1) | (dn[i - 1] >> 63));
        uint64_t rival = !far ? far_all
                         : far_moving ? far[i] & ((far[i] >> 1) | (far[i + 1] << 63))
                                      : far[i];
        if (!lanes) {
            lm[i] = rm[i] = 0;
        } else if (left_first) {
            lm[i] = blocked & left_free;
            rm[i] = blocked & ~lm[i] & right_free & ~rival;
        } else {
            rm[i] = blocked & right_free;
            lm[i] = blocked & ~rm[i] & left_free & ~rival;
        }
    }
}
JAM_ISA_VARIANTS(row_interior, (const struct row_words *m, size_t end), (m, end))

/* Where a row's particles go: onward, from the row's moves f shifted one
 * site, and from the rows below and above; words 1 .. st - 2, no wrap. */
/* from: bit 0 the row below sends, bit 1 the row above. */
JAM_KERNEL_BODY arrive_interior_body(const uint64_t *x, const uint64_t *f, const uint64_t *lm,
                                     const uint64_t *rm, const uint64_t *lm_in,
                                     const uint64_t *rm_in, uint64_t inv, uint64_t *out,
                                     size_t end, unsigned from)
{
    const uint64_t below = from & 1 ? ~UINT64_C(0) : 0, above = from & 2 ? ~UINT64_C(0) : 0;
    const uint64_t *restrict xx = x, *restrict ff = f, *restrict l = lm, *restrict r = rm;
    const uint64_t *restrict li = lm_in, *restrict ri = rm_in;
    uint64_t *restrict o = out;
    for (size_t i = 1; i < end; i++) {
        uint64_t stay = xx[i] & ~ff[i] & ~l[i] & ~r[i];
        o[i] = (((ff[i] << 1) | (ff[i - 1] >> 63)) | stay | (li[i] & below) | (ri[i] & above)) ^
               inv;
    }
}
JAM_ISA_VARIANTS(arrive_interior, (const uint64_t *x, const uint64_t *f, const uint64_t *lm,
                                   const uint64_t *rm, const uint64_t *lm_in,
                                   const uint64_t *rm_in, uint64_t inv, uint64_t *out,
                                   size_t end, unsigned from),
                 (x, f, lm, rm, lm_in, rm_in, inv, out, end, from))

/* The next word a row's per-word loop takes: with its interior done by
 * the kernels above, only the two end words. */
static inline size_t next_word(size_t i, bool interior, size_t st)
{
    return interior && i == 0 ? st - 1 : i + 1;
}

/* The step, with braking: a particle that could move forward stays when
 * its number is below q (0: never). */
static void road_step(jam_road_context *c, const struct jam_road_rules *rules, uint32_t q,
                      uint64_t seed, uint64_t t, const jam_road *src, jam_road *dst,
                      const struct jam_road_moves *moves)
{
    const size_t k = src->k, st = src->stride;
    const uint64_t inv = rules->dual ? ~(uint64_t)0 : 0;
    load_rows(src, c, rules->rows, inv);
    bool left_first = rules->lanes == JAM_LANE_LEFT_FIRST;
    bool lanes = rules->lanes != JAM_LANE_NONE;

    /* The moves of every row. */
    for (size_t y = 0; y < k; y++) {
        struct jam_ring xr = row_ring(src, c->x + (y + 2) * st);
        struct jam_ring up = row_ring(src, c->x + (y + 3) * st);
        struct jam_ring dn = row_ring(src, c->x + (y + 1) * st);
        struct jam_ring up2 = row_ring(src, c->x + (y + 4) * st);
        struct jam_ring dn2 = row_ring(src, c->x + y * st);
        bool up2_real = y + 2 < k || rules->rows == JAM_ROWS_PERIODIC;
        bool dn2_real = y >= 2 || rules->rows == JAM_ROWS_PERIODIC;
        uint64_t *f = c->f + y * st, *lm = c->lm + y * st, *rm = c->rm + y * st;
        uint64_t key = q ? jam_random_step_key(jam_splitmix64(seed, y + 1), t) : 0;
        /* Deterministic: the words between the ends at once. */
        const bool interior = !q && st >= 3;
        if (interior) {
            const struct jam_ring *rival = left_first ? &dn2 : &up2;
            const bool real = left_first ? dn2_real : up2_real;
            struct row_words rw = {
                .x = xr.w, .up = up.w, .dn = dn.w, .far = real ? rival->w : NULL,
                .far_all = far_competitors(rules, rival, false, 0),
                .far_moving = rules->compete != JAM_COMPETE_OCCUPIED, .lanes = lanes,
                .left_first = left_first, .f = f, .lm = lm, .rm = rm,
            };
            row_interior(&rw, st - 1);
        }
        for (size_t i = 0; i < st; i = next_word(i, interior, st)) {
            uint64_t x = xr.w[i], ahead = ring_right_word(&xr, i);
            uint64_t blocked = x & ahead;
            f[i] = x & ~ahead;
            if (q && f[i])
                f[i] &= ~jam_random_brake_word(key, (int64_t)(64 * i), q);
            uint64_t left_free = ~up.w[i] & ~ring_left_word(&up, i);
            uint64_t right_free = ~dn.w[i] & ~ring_left_word(&dn, i);
            if (!lanes) {
                lm[i] = rm[i] = 0;
            } else if (left_first) {
                lm[i] = blocked & left_free;
                rm[i] = blocked & ~lm[i] & right_free &
                        ~far_competitors(rules, &dn2, dn2_real, i);
            } else {
                rm[i] = blocked & right_free;
                lm[i] = blocked & ~rm[i] & left_free &
                        ~far_competitors(rules, &up2, up2_real, i);
            }
            if (i == st - 1) {
                lm[i] &= src->last_mask;
                rm[i] &= src->last_mask;
            }
        }
    }
    /* Where they arrive.  Closed rows: the virtual rows send nobody. */
    for (size_t y = 0; y < k; y++) {
        struct jam_ring fr = row_ring(src, c->f + y * st);
        const uint64_t *x = c->x + (y + 2) * st;
        const uint64_t *lm = c->lm + y * st, *rm = c->rm + y * st;
        size_t below = (y + k - 1) % k, above = (y + 1) % k;
        bool from_below = y > 0 || rules->rows == JAM_ROWS_PERIODIC;
        bool from_above = y + 1 < k || rules->rows == JAM_ROWS_PERIODIC;
        const uint64_t *lm_in = c->lm + below * st, *rm_in = c->rm + above * st;
        uint64_t *out = dst->w + y * st;
        const bool interior = st >= 3;
        if (interior)
            arrive_interior(x, fr.w, lm, rm, lm_in, rm_in, inv, out, st - 1,
                            (from_below ? 1u : 0u) | (from_above ? 2u : 0u));
        for (size_t i = 0; i < st; i = next_word(i, interior, st)) {
            uint64_t stay = x[i] & ~fr.w[i] & ~lm[i] & ~rm[i];
            uint64_t v = ring_left_word(&fr, i) | stay | (from_below ? lm_in[i] : 0) |
                         (from_above ? rm_in[i] : 0);
            out[i] = v ^ inv;
        }
        out[st - 1] &= src->last_mask;
    }
    if (moves)
        report_moves(rules, src, c, moves);
}

void jam_road_context_step(jam_road_context *c, const struct jam_road_rules *rules,
                           const jam_road *src, jam_road *dst, const struct jam_road_moves *moves)
{
    road_step(c, rules, 0, 0, 0, src, dst, moves);
}

void jam_road_context_step_random(jam_road_context *c, const struct jam_road_rules *rules,
                                  double p, uint64_t seed, uint64_t t, const jam_road *src,
                                  jam_road *dst, const struct jam_road_moves *moves)
{
    road_step(c, rules, rules->dual ? 0 : jam_probability_q16(p), seed, t, src, dst, moves);
}

void jam_road_step(const struct jam_road_rules *rules, const jam_road *src, jam_road *dst,
                   const struct jam_road_moves *moves)
{
    jam_road_context *c;
    if (jam_road_context_create(src->n, src->k, &c) != JAM_OK) {
        /* Without memory for the scratch rows the step cannot be made;
         * dst keeps src (and no one moves) rather than garbage. */
        jam_road_copy(dst, src);
        return;
    }
    jam_road_context_step(c, rules, src, dst, moves);
    jam_road_context_destroy(c);
}

enum jam_status jam_road_observe(const struct jam_road_rules *rules,
                                 const jam_road *road,
                                 const struct jam_road_moves *moves,
                                 struct jam_road_observables *out,
                                 uint64_t *row_particles, uint64_t *row_forward)
{
    (void)rules;
    const size_t st = road->stride;
    const struct jam_model along = { JAM_RULE_SLOW, false };
    *out = (struct jam_road_observables){ .sites = (uint64_t)road->n * road->k };
    for (size_t y = 0; y < road->k; y++) {
        struct jam_observables o;
        jam_observe(&along, &road->row[y], &o);
        uint64_t fw = 0;
        for (size_t i = 0; i < st; i++) {
            fw += (uint64_t)__builtin_popcountll(moves->forward[y * st + i]);
            out->left += (uint64_t)__builtin_popcountll(moves->left[y * st + i]);
            out->right += (uint64_t)__builtin_popcountll(moves->right[y * st + i]);
        }
        out->particles += o.particles;
        out->forward += fw;
        out->clusters += o.clusters;
        out->hole_clusters += o.hole_clusters;
        if (o.longest_cluster > out->longest_cluster)
            out->longest_cluster = o.longest_cluster;
        if (o.longest_hole_cluster > out->longest_hole_cluster)
            out->longest_hole_cluster = o.longest_hole_cluster;
        if (row_particles)
            row_particles[y] = o.particles;
        if (row_forward)
            row_forward[y] = fw;
    }
    return JAM_OK;
}

enum jam_status jam_road_create(size_t n, size_t k, jam_road **road)
{
    size_t bytes;
    enum jam_status st = n && k ? jam_road_bytes(n, k, &bytes) : JAM_EINVAL;
    *road = st == JAM_OK ? jam_road_new(n, k) : NULL;
    return st != JAM_OK ? st : *road ? JAM_OK : JAM_ENOMEM;
}
