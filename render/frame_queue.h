/*
 * A producer and a consumer thread joined by a few fixed-size slots: the
 * producer fills the next free slot (the consumer never touches it until
 * it is pushed), the consumer's function takes the slots in order.  The
 * diagram's frames (run.c) and the animation's GIF images go through
 * one, so simulating, drawing and encoding overlap.
 */
#ifndef JAM_FRAME_QUEUE_H
#define JAM_FRAME_QUEUE_H

#include <stddef.h>

#include "jamscope.h"

struct jam_frame_queue;

/* `slots` buffers of `size` bytes; `take` runs in the consumer thread for
 * each pushed slot, in order, and its first failure stops the queue.
 * NULL if out of memory or no thread could start. */
struct jam_frame_queue *jam_frame_queue_start(size_t slots, size_t size,
                                  enum jam_status (*take)(void *ctx, void *slot), void *ctx);
/* The next slot to fill (waits while all are in use), or NULL once the
 * consumer has failed. */
void *jam_frame_queue_slot(struct jam_frame_queue *q);
/* Hands the slot jam_frame_queue_slot gave to the consumer. */
void jam_frame_queue_push(struct jam_frame_queue *q);
/* Waits until every pushed slot is taken, stops the thread, frees the
 * queue; the consumer's first failure, or JAM_OK. */
enum jam_status jam_frame_queue_finish(struct jam_frame_queue *q);

#endif
