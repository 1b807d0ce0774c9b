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



/* The multi-row road, site by site from the rule's words: x is K rows of
 * N bytes (row y at x + y * n).  Counts, per target site, how many
 * particles aim at it into `arrivals` (n * k entries, may be NULL), so a
 * collision is visible; the moves' masks (bytes, may be NULL) are of the
 * particles of x as they move forward, left or right. */
void oracle_road_step(const struct jam_road_rules *rules, const uint8_t *x,
                      uint8_t *y, size_t n, size_t k, uint8_t *arrivals,
                      uint8_t *forward, uint8_t *left, uint8_t *right);

/* The Nagel-Schreckenberg model site by site, from its four rules (see
 * jamscope.h), with the dynamics' generator written out again from its
 * documentation: v[x] is the speed of the car at site x, -1 where there
 * is none; site i of the array is site origin + i for the generator. */
uint32_t oracle_random_u16(uint64_t seed, uint64_t t, int64_t x);
void oracle_nasch_step(const struct jam_nasch_params *params, uint64_t t, int64_t origin,
                       const int8_t *v, int8_t *next, size_t n, uint64_t *disp);
/* The same where a particle with brakes[y * n + x] set, free ahead, stays
 * (the road with braking; brakes NULL: none). */
void oracle_road_step_braking(const struct jam_road_rules *rules, const uint8_t *brakes,
                              const uint8_t *x, uint8_t *y, size_t n, size_t k,
                              uint8_t *arrivals, uint8_t *forward, uint8_t *left,
                              uint8_t *right);
#endif
