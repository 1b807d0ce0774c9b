/*
 * Plain per-site implementations of the models and observables, written
 * straight from the paper's words with no bit tricks: the reference the
 * word-parallel core is compared against, bit for bit (tests and bench).
 * Configurations are arrays of 0/1 bytes, site 0 first.
 */
#ifndef JAM_ORACLE_H
#define JAM_ORACLE_H

#include <stddef.h>
#include <stdint.h>

#include "jamscope.h"

/* One step of `model` from x to y (n sites each, distinct arrays); the
 * displacement of each particle in site order goes to disp if not NULL. */
void oracle_step(const struct jam_model *model, const uint8_t *x, uint8_t *y,
                 size_t n, uint64_t *disp);

/* The observables, counted site by site. */
void oracle_observe(const struct jam_model *model, const uint8_t *x, size_t n,
                    struct jam_observables *out);

/* Conversions between a ring and a byte array. */
void oracle_from_ring(const jam_ring *ring, uint8_t *x);
void oracle_to_ring(const uint8_t *x, jam_ring *ring);

#endif
