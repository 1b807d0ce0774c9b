/* The sweep over (density, seed) points, run on threads, shared by
 * `jamscope sweep` and `jamscope plot`. */
#ifndef JAM_CLI_SWEEP_H
#define JAM_CLI_SWEEP_H

#include "jamscope.h"

#define SWEEP_VARIANTS JAM_SWEEP_VARIANTS

struct sweep {
    struct jam_model model;
    /* road2d: every point for each (K, lane-change rule) variant, K-major;
     * each row holds round(rho N) particles (random:m=M,seed=S + y). */
    bool road;
    enum jam_rows rows;
    enum jam_compete compete;
    const struct jam_figure_style *figure; /* a plot's: size, text, colours */
    size_t ks[SWEEP_VARIANTS], k_count;
    enum jam_lane_change lanes[SWEEP_VARIANTS];
    size_t lane_count;
    size_t n;
    double *rhos;
    size_t rho_count;
    uint64_t seeds;        /* seeds 1..seeds */
    uint64_t steps;        /* 0: to the periodic regime */
    bool tracers;
    unsigned threads;      /* 0: all cores */
    struct jam_sweep_result *results; /* rho_count * seeds, rho-major */
    /* The random model: time averages over t = warmup..steps at each
     * point (seed S: the init's and the dynamics'), in random_results. */
    bool random;
    struct jam_nasch_params nasch;
    uint64_t warmup;
    enum jam_start start;
    struct jam_sweep_random *random_results;
    /* Points not to compute (another shard's, or resumed), or NULL. */
    const uint8_t *skip;
    /* Called for every point computed, one call at a time, in a worker. */
    void (*done)(void *ctx, size_t point);
    void *done_ctx;
};

/* The sweep's points: variants x densities x seeds, in that order. */
size_t sweep_points(const struct sweep *sw);
/* Point i's density, seed, and (road) rows and lane-change rule. */
double sweep_rho(const struct sweep *sw, size_t i);
size_t sweep_k(const struct sweep *sw, size_t i);
enum jam_lane_change sweep_lanes(const struct sweep *sw, size_t i);

/* A point's velocity, v_num / v_den (0 without one). */
double sweep_velocity(const struct jam_sweep_result *r);

/* The CSV header of a sweep (with its newline). */
const char *sweep_csv_header(const struct sweep *sw);
/* Point i's CSV row, without its newline. */
void sweep_format_row(const struct sweep *sw, size_t i, char *buf, size_t len);
/* The same row for a result held elsewhere. */
void sweep_format_exact(const struct sweep *sw, size_t i, const struct jam_sweep_result *r,
                        char *buf, size_t len);
void sweep_format_random(const struct sweep *sw, size_t i, const struct jam_sweep_random *r,
                         char *buf, size_t len);
/* Splits `text` in place at `sep` into fields[]: the count, or max + 1
 * when there are more (sweep_rows.c). */
size_t sweep_split(char *text, char sep, char *fields[], size_t max);
/* Reads back point i's row (sweep_rows.c): every field is checked against
 * the sweep's grid or recomputed from the row's exact numbers, so a row
 * read is byte for byte the row the sweep writes for that result.  Fills
 * sw->results[i] (or sw->random_results[i]) where that array is
 * allocated; false with the field and the reason in why[] otherwise. */
bool sweep_read_row(struct sweep *sw, size_t i, const char *row, char *why, size_t why_len);

/* Runs every point but the skipped ones; CLI_OK or CLI_FAILED (printed).
 * The results do not depend on the number of threads.  sw->results must
 * be NULL (allocated here) or hold rho_count * seeds entries. */
int sweep_run(struct sweep *sw);
void sweep_free(struct sweep *sw);

/* The random model's per-density line (jam_sweep_random_mean). */
void sweep_random_mean(const struct sweep *sw, size_t density, struct jam_sweep_mean *out);
/* The random sweep's CSV header, and density d's row (without newline). */
const char *sweep_random_csv_header(const struct sweep *sw);
void sweep_random_row(const struct sweep *sw, size_t d, char *buf, size_t len);

/* Parses A:B:STEP into sw->rhos (A, A + STEP, ... up to B). */
int sweep_parse_densities(struct sweep *sw, const char *text);

/* The paper's velocity for density rho (slow: min(1, 1/rho - 1); speedy:
 * 1/rho - 1). */
double sweep_theory(const struct jam_model *model, double rho);

#endif
