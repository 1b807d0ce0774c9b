#include "frame_moves.h"

/* The distance from x to the next set bit of a ring of n sites, going
 * up (n when x holds the only one). */
static size_t next_set_distance(const uint64_t *w, size_t n, size_t x)
{
    size_t y = x + 1;
    for (size_t scanned = 0; scanned < n;) {
        if (y == n)
            y = 0;
        size_t k = y >> 6;
        size_t end = (k + 1) * 64 < n ? (k + 1) * 64 : n;
        size_t len = end - y;
        uint64_t word = w[k] >> (y & 63);
        if (len < 64)
            word &= (UINT64_C(1) << len) - 1;
        if (word) {
            size_t z = y + (size_t)__builtin_ctzll(word);
            return z > x ? z - x : z + n - x;
        }
        scanned += len;
        y = end;
    }
    return n;
}

int64_t jam_frame_move(const struct jam_frame *f, size_t x)
{
    if (!frame_bit(f->moving, x))
        return 0;
    const struct jam_model *model = f->model;
    const struct jam_rule_desc *d = model ? jam_rule_describe(model->rule) : NULL;
    if (d && d->whole_gap)
        return (int64_t)next_set_distance(f->occupied, f->sites, x) - 1;
    return model && model->dual && !d->self_dual ? -1 : 1;
}

double jam_frame_velocity(const struct jam_frame *f)
{
    const bool road = f->rows > 1 || f->left;
    uint64_t m = 0, distance = 0;
    if (!road && f->moves) {
        for (size_t i = 0; i < f->move_count; i++)
            distance += (uint64_t)(f->moves[i] < 0 ? -f->moves[i] : f->moves[i]);
        return f->move_count ? (double)distance / (double)f->move_count : 0;
    }
    for (size_t y = 0; y < f->rows; y++) {
        const uint64_t *occ = f->occupied + y * f->stride;
        for (size_t x = 0; x < f->sites; x++) {
            if (!frame_bit(occ, x))
                continue;
            m++;
            if (road) {
                distance += frame_bit(f->moving ? f->moving + y * f->stride : NULL, x);
            } else {
                int64_t d = jam_frame_move(f, x);
                distance += (uint64_t)(d < 0 ? -d : d);
            }
        }
    }
    return m ? (double)distance / (double)m : 0;
}
