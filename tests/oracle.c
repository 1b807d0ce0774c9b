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
        if (r->rows == JAM_ROWS_CLOSED)
            return 1;
        py = ((py % (long)k) + (long)k) % (long)k;
    }
    return x[(size_t)py * n + (size_t)px] ^ inv;
}

void oracle_road_step(const struct jam_road_rules *r, const uint8_t *x, uint8_t *y,
                      size_t n, size_t k, uint8_t *arrivals, uint8_t *forward,
                      uint8_t *left, uint8_t *right)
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
                tx = X + 1;
                kind = 1;
            } else if (r->lanes == JAM_LANE_LEFT_FIRST) {
                if (left_ok) {
                    ty = Y + 1;
                    kind = 2;
                } else if (right_ok && !road_at(r, x, n, k, X, Y - 2, inv)) {
                    ty = Y - 1;
                    kind = 3;
                }
            } else if (r->lanes == JAM_LANE_RIGHT_FIRST) {
                if (right_ok) {
                    ty = Y - 1;
                    kind = 3;
                } else if (left_ok && !road_at(r, x, n, k, X, Y + 2, inv)) {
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
