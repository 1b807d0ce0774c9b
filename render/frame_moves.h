/*
 * Where each particle of a one-row frame goes in the next step, from the
 * frame alone (occupancy, the moving mask and the model): the animation
 * eases cars along these moves and figures draw them as world lines.  Not
 * a public header.
 */
#ifndef JAM_FRAME_MOVES_H
#define JAM_FRAME_MOVES_H

#include <stdbool.h>
#include <stdint.h>

#include "jamscope.h"

static inline bool frame_bit(const uint64_t *w, size_t x)
{
    return w && ((w[x >> 6] >> (x & 63)) & 1);
}

/* The signed displacement of the particle at site x of row 0: 0 when it
 * is blocked; 1 (or -1 for the slow dual) when it moves; a speedy
 * particle moves up to the site behind the next particle ahead, found
 * over whole words. */
int64_t jam_frame_move(const struct jam_frame *f, size_t x);

/* The same for the particle of rank `rank` (0 for the first particle of
 * row 0): the frame's `moves` where it has them. */
static inline int64_t jam_frame_particle_move(const struct jam_frame *f, size_t x, size_t rank)
{
    return f->moves && rank < f->move_count ? f->moves[rank] : jam_frame_move(f, x);
}

/* The paper's average velocity of the frame: the distance its particles
 * move in the next step over m (the road: forward moves over m); 0 without
 * particles.  Needs the moving mask. */
double jam_frame_velocity(const struct jam_frame *f);

#endif
