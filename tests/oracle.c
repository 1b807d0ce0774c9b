/* The per-site reference: see oracle.h. */
#include <stdlib.h>
#include <string.h>

#include "oracle.h"

static size_t at(size_t x, long off, size_t n)
{
    long v = ((long)x + off) % (long)n;
    return (size_t)(v < 0 ? v + (long)n : v);
}

void oracle_step(const struct jam_model *model, const uint8_t *x, uint8_t *y,
                 size_t n, uint64_t *disp)
{
    memset(y, 0, n);
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        if (!x[i])
            continue;
        size_t d = 0;
        if (model->rule == JAM_RULE_SLOW && !model->dual) {
            /* Forward one site if it is empty. */
            d = x[at(i, 1, n)] ? 0 : 1;
            y[at(i, (long)d, n)] = 1;
        } else if (model->rule == JAM_RULE_SLOW) {
            /* Empty places of the slow model: back one site if empty. */
            d = x[at(i, -1, n)] ? 0 : 1;
            y[at(i, -(long)d, n)] = 1;
        } else {
            /* Speedy (and its dual, the same map): forward over every
             * empty site up to the next particle. */
            while (d + 1 < n && !x[at(i, (long)d + 1, n)])
                d++;
            y[at(i, (long)d, n)] = 1;
        }
        if (disp)
            disp[k++] = d;
    }
}

void oracle_observe(const struct jam_model *model, const uint8_t *x, size_t n,
                    struct jam_observables *out)
{
    memset(out, 0, sizeof *out);
    out->sites = n;
    for (size_t i = 0; i < n; i++)
        out->particles += x[i];
    uint64_t m = out->particles;

    /* Free particles and moves from the step itself. */
    uint8_t *y = malloc(n);
    uint64_t *disp = malloc((m ? m : 1) * sizeof *disp);
    if (y && disp) {
        oracle_step(model, x, y, n, disp);
        for (size_t k = 0; k < m; k++) {
            out->free += disp[k] > 0;
            out->moves += disp[k];
        }
    }
    free(y);
    free(disp);

    if (m == 0 || m == n) {
        if (n >= 2) {
            if (m) {
                out->clusters = 1;
                out->longest_cluster = n;
            } else {
                out->hole_clusters = 1;
                out->longest_hole_cluster = n;
            }
        }
        return;
    }
    /* Walk the runs starting right after a change of value. */
    size_t start = 0;
    while (x[start] == x[at(start, -1, n)])
        start++;
    for (size_t done = 0; done < n;) {
        size_t s = at(start, (long)done, n), len = 0;
        while (done < n && x[at(start, (long)done, n)] == x[s]) {
            len++;
            done++;
        }
        if (x[s]) {
            if (len >= 2)
                out->clusters++;
            if (len >= 2 && len > out->longest_cluster)
                out->longest_cluster = len;
        } else {
            if (len >= 2)
                out->hole_clusters++;
            if (len >= 2 && len > out->longest_hole_cluster)
                out->longest_hole_cluster = len;
        }
    }
}

void oracle_from_ring(const jam_ring *ring, uint8_t *x)
{
    for (size_t i = 0; i < jam_ring_sites(ring); i++)
        x[i] = jam_ring_get(ring, i);
}

void oracle_to_ring(const uint8_t *x, jam_ring *ring)
{
    for (size_t i = 0; i < jam_ring_sites(ring); i++)
        jam_ring_set(ring, i, x[i]);
}

/* Site (x, y) of the road; rows outside 0..K-1 are full (closed) or wrap
 * (periodic).  `inv` complements for the dual. */
static int road_at(const struct jam_road_rules *r, const uint8_t *x, size_t n, size_t k,
                   long px, long py, int inv)
{
    px = ((px % (long)n) + (long)n) % (long)n;
    if (py < 0 || py >= (long)k) {
        if (r->rows != JAM_ROWS_PERIODIC)
            return 1;
        py = ((py % (long)k) + (long)k) % (long)k;
    }
    return x[(size_t)py * n + (size_t)px] ^ inv;
}

/* Whether the particle two rows away, at (px, py), competes for the site
 * between: it is there (occupied reading) or it really moves across
 * (moving reading: it is blocked ahead, the sites between being empty).
 * Virtual rows compete only when closed, read as occupied. */
static int road_far(const struct jam_road_rules *r, const uint8_t *x, size_t n, size_t k,
                    long px, long py, int inv)
{
    bool is_virtual = (py < 0 || py >= (long)k) && r->rows != JAM_ROWS_PERIODIC;
    if (is_virtual)
        return r->rows == JAM_ROWS_CLOSED && r->compete == JAM_COMPETE_OCCUPIED;
    if (r->compete == JAM_COMPETE_OCCUPIED)
        return road_at(r, x, n, k, px, py, inv);
    return road_at(r, x, n, k, px, py, inv) && road_at(r, x, n, k, px + 1, py, inv);
}

void oracle_road_step_braking(const struct jam_road_rules *r, const uint8_t *brakes,
                              const uint8_t *x, uint8_t *y, size_t n, size_t k,
                              uint8_t *arrivals, uint8_t *forward, uint8_t *left,
                              uint8_t *right)
{
    int inv = r->dual ? 1 : 0;
    uint8_t count[4096];
    uint8_t *arr = arrivals ? arrivals : count;
    memset(arr, 0, n * k);
    if (forward)
        memset(forward, 0, n * k);
    if (left)
        memset(left, 0, n * k);
    if (right)
        memset(right, 0, n * k);
    for (size_t py = 0; py < k; py++)
        for (size_t px = 0; px < n; px++) {
            long X = (long)px, Y = (long)py;
            if (!road_at(r, x, n, k, X, Y, inv))
                continue;
            long tx = X, ty = Y;
            int kind = 0; /* 0 stay, 1 forward, 2 left, 3 right */
            bool left_ok = r->lanes != JAM_LANE_NONE && !road_at(r, x, n, k, X, Y + 1, inv) &&
                           !road_at(r, x, n, k, X - 1, Y + 1, inv);
            bool right_ok = r->lanes != JAM_LANE_NONE && !road_at(r, x, n, k, X, Y - 1, inv) &&
                            !road_at(r, x, n, k, X - 1, Y - 1, inv);
            if (!road_at(r, x, n, k, X + 1, Y, inv)) {
                /* Free ahead: forward, unless it brakes (then it stays). */
                if (!brakes || !brakes[py * n + px]) {
                    tx = X + 1;
                    kind = 1;
                }
            } else if (r->lanes == JAM_LANE_LEFT_FIRST) {
                if (left_ok) {
                    ty = Y + 1;
                    kind = 2;
                } else if (right_ok && !road_far(r, x, n, k, X, Y - 2, inv)) {
                    ty = Y - 1;
                    kind = 3;
                }
            } else if (r->lanes == JAM_LANE_RIGHT_FIRST) {
                if (right_ok) {
                    ty = Y - 1;
                    kind = 3;
                } else if (left_ok && !road_far(r, x, n, k, X, Y + 2, inv)) {
                    ty = Y + 1;
                    kind = 2;
                }
            }
            /* Periodic rows wrap; closed ones never send anyone outside
             * (the virtual rows are full). */
            tx = ((tx % (long)n) + (long)n) % (long)n;
            ty = ((ty % (long)k) + (long)k) % (long)k;
            arr[(size_t)ty * n + (size_t)tx]++;
            size_t at = py * n + px;
            if (r->dual) {
                /* The dual's particles move where the holes came from:
                 * reported at the hole's target (see road.c). */
                at = (size_t)ty * n + (size_t)tx;
                kind = kind == 2 ? 3 : kind == 3 ? 2 : kind;
            }
            if (kind == 1 && forward)
                forward[at] = 1;
            if (kind == 2 && left)
                left[at] = 1;
            if (kind == 3 && right)
                right[at] = 1;
        }
    for (size_t i = 0; i < n * k; i++)
        y[i] = (uint8_t)((arr[i] > 0) ^ inv);
}

/* SplitMix64's output k for seed s (Steele, Lea and Flood 2014). */
static uint64_t splitmix(uint64_t s, uint64_t k)
{
    uint64_t z = s + k * 0x9E3779B97F4A7C15u;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

uint32_t oracle_random_u16(uint64_t seed, uint64_t t, int64_t x)
{
    int64_t block = x >= 0 ? x / 4 : -((-x + 3) / 4);     /* floor(x / 4) */
    int64_t lane = x - 4 * block;                          /* x mod 4 */
    uint64_t h = splitmix(splitmix(seed, t + 1), (uint64_t)block + 1);
    return (uint32_t)((h >> (16 * lane)) & 0xFFFF);
}

static uint32_t q16(double p)
{
    return p <= 0 ? 0 : p >= 1 ? 65536 : (uint32_t)(p * 65536.0 + 0.5);
}

void oracle_nasch_step(const struct jam_nasch_params *params, uint64_t t, int64_t origin,
                       const int8_t *v, int8_t *next, size_t n, uint64_t *disp)
{
    size_t k = 0;
    for (size_t x = 0; x < n; x++)
        next[x] = -1;
    for (size_t x = 0; x < n; x++) {
        if (v[x] < 0)
            continue;
        int speed = v[x] + 1;                        /* 1. accelerate */
        if (speed > (int)params->vmax)
            speed = (int)params->vmax;
        int gap = 0;                                 /* 2. the empty sites ahead */
        while (gap < speed && gap + 1 < (int)n && v[(x + (size_t)gap + 1) % n] < 0)
            gap++;
        if (speed > gap)
            speed = gap;
        double p = params->slow_to_start && v[x] == 0 ? params->p0 : params->p;
        if (speed > 0 && oracle_random_u16(params->seed, t, origin + (int64_t)x) < q16(p))
            speed--;                                 /* 3. brake */
        next[(x + (size_t)speed) % n] = (int8_t)speed; /* 4. move */
        if (disp)
            disp[k++] = (uint64_t)speed;
    }
}

void oracle_road_step(const struct jam_road_rules *r, const uint8_t *x, uint8_t *y,
                      size_t n, size_t k, uint8_t *arrivals, uint8_t *forward,
                      uint8_t *left, uint8_t *right)
{
    oracle_road_step_braking(r, NULL, x, y, n, k, arrivals, forward, left, right);
}
