/*
 * The core's internals that other parts of jamscope use but the installed
 * library does not promise: the one-pass advance and its stepper variant
 * (for the benchmarks and tests that compare them), and the parsers only
 * the command line needs.  Not installed.
 */
#ifndef JAMSCOPE_PRIVATE_H
#define JAMSCOPE_PRIVATE_H

#include "jamscope.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The constructors as the core's own code calls them: the object, or NULL
 * (bad size, out of memory, impossible options); the public *_create
 * functions wrap them with a status. */
jam_ring *jam_ring_new(size_t n);
jam_road *jam_road_new(size_t n, size_t k);
jam_line *jam_line_new(const struct jam_model *model, const struct jam_init_spec *spec,
                       const struct jam_line_options *options);
jam_stepper *jam_stepper_new(const struct jam_model *model, unsigned threads);
/* Changes site x of the line before its first step (the claims insert
 * jams and holes into a regular background): false once it has stepped
 * or for a site outside its buffer. */
bool jam_line_put(jam_line *line, int64_t x, bool occupied);
/* A road from a spec, or NULL with *status and why[]. */
jam_road *jam_road_parse(const char *text, uint64_t n_given, uint64_t k_given,
                         enum jam_status *status, char *why, size_t why_len);

/* dst = T^steps src (src and dst distinct, of one size) for 1 <= steps <=
 * JAM_PASS_STEPS, in one pass over the ring: the slow model by temporal
 * blocking (cache-sized blocks stepped up to 64 times in the cache), the
 * speedy one by a rotation.  What jam_model_advance does between jumps. */
#define JAM_PASS_STEPS 64
void jam_model_advance_pass(const struct jam_model *model, const jam_ring *src,
                            jam_ring *dst, unsigned steps);

/* dst = T^steps src, 1 <= steps <= JAM_PASS_STEPS, as jam_model_advance_pass
 * does it, each thread on its share. */
void jam_stepper_advance(jam_stepper *stepper, const jam_ring *src, jam_ring *dst,
                         unsigned steps);

/* The transient and period of a ring of the slow or speedy model by the
 * theorems' structure (cycle.c), whatever its size, and (if `state` is not
 * NULL) T^transient x0 in `state`; JAM_EINVAL where that structure failed
 * to hold (then only Brent's method can say). */
enum jam_status jam_cycle_fast(const struct jam_model *model, const jam_ring *x0,
                               uint64_t *transient, uint64_t *period, jam_ring *state);

/* Line sites origin..origin+N-1 at step t into `out` (N sites), exact,
 * from the spec at t = 0 (line_start.c): the slow model and its dual by
 * their exact solution over the light cone, the speedy one by its shift.
 * A finite pattern (a literal, a jam) takes any t up to JAM_LINE_START_MAX;
 * other specs a light cone of at most JAM_LINE_CONE_MAX sites (JAM_ERANGE
 * with why[] beyond), JAM_ENOMEM. */
#define JAM_LINE_START_MAX (UINT64_C(1) << 61)
#define JAM_LINE_CONE_MAX (UINT64_C(1) << 26)
enum jam_status jam_line_fill_at(const struct jam_model *model, const struct jam_init_spec *spec,
                                 int64_t origin, uint64_t t, jam_ring *out, char *why,
                                 size_t why_len);

/* A new line's buffer made the configuration at step t0 (the line then
 * runs from there); JAM_EINVAL once it has stepped. */
enum jam_status jam_line_start_at(jam_line *line, const struct jam_init_spec *spec, uint64_t t0,
                                  char *why, size_t why_len);

/* Whether the random model's parameters leave nothing to chance (p = 0,
 * and p0 = 0 with slow-to-start), and then the orbit of x0's state (cars
 * and speeds) by Brent's method: transient, period and the total move of
 * the first periodic step.  JAM_EINVAL for a random one, JAM_ELIMIT past
 * max_steps, JAM_ENOMEM. */
bool jam_nasch_deterministic(const struct jam_nasch_params *params);
enum jam_status jam_nasch_cycle_find(jam_nasch *x0, uint64_t max_steps, uint64_t *transient,
                                     uint64_t *period, uint64_t *moves);

/* jam_nasch_create with the car kernel chosen even at V = 1 (`cars`), so
 * that the tests can hold the two kernels against each other. */
enum jam_status jam_nasch_create_kernel(const struct jam_nasch_params *params,
                                        const jam_ring *init, int64_t origin, bool cars,
                                        jam_nasch **out);

#ifdef __cplusplus
}
#endif

/* The runs of ones round a ring (as of particles, but every run, of
 * length 1 too): how many, and the longest (N when all are ones). */
void jam_ring_ones_runs(const jam_ring *ring, uint64_t *runs, uint64_t *longest);
/* A NaSch configuration's observables from its cars' gaps (the car kernel,
 * 2 <= cars < N): false where the caller must observe its ring. */
bool jam_nasch_observe(jam_nasch *s, uint64_t t, struct jam_observables *out);

#endif
