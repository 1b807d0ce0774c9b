/*
 * jamscope's claims: the statements of M. Blank's paper (and a few
 * measurements of ours stated as formulas), checked on every small
 * configuration and on random large rings (src/claims.c).  `jamscope
 * check` prints them as a table and `jamscope report` as the verified
 * paper; a C program (or the Python package's jamscope.check()) gets the
 * same rows, verdicts and counterexamples here.
 *
 * A claim is either mathematics that must hold (a failure is a bug in
 * jamscope), or a statement of the paper that measurement may contradict
 * (shown with its smallest counterexample), or a measurement of ours.
 */
#ifndef JAMSCOPE_CLAIMS_H
#define JAMSCOPE_CLAIMS_H

#include <stdbool.h>
#include <stdint.h>

#include "jamscope.h"

#ifdef __cplusplus
extern "C" {
#endif

enum jam_claim_kind { JAM_CLAIM_MATH, JAM_CLAIM_PAPER, JAM_CLAIM_MEASURED };

/* A counterexample's configuration, for drawing it: ring bits or road
 * rows ('/'-joined, row 0 first), or a pattern on the empty line with
 * tagged particles at a < b. */
enum jam_claim_config_kind { JAM_CONFIG_NONE, JAM_CONFIG_RING, JAM_CONFIG_ROAD,
                             JAM_CONFIG_LINE };
struct jam_claim_config {
    enum jam_claim_config_kind kind;
    char bits[80];
    unsigned a, b;
};

/* One row: what is claimed, where, how it was tried and what was found. */
struct jam_claim {
    const char *text;
    const char *source;
    enum jam_claim_kind kind;
    const char *reading;  /* how the claim is read where the paper allows more
                             than one reading; NULL: where it does not */
    unsigned section;     /* of the paper: 2..6 */
    const char *statement; /* what the paper says (or, measured here, what we do) */
    const char *gallery;  /* the gallery image that illustrates it, or NULL */
    bool on_line;         /* sizes are window widths on the line */
    bool on_road;         /* sizes are N x K roads */
    uint64_t configs;     /* configurations (or steps) tried */
    uint64_t n_min, n_max; /* ring sizes (road: N) enumerated; n_min = 0: none */
    uint64_t k_min, k_max; /* the road's rows */
    uint64_t random_max;   /* largest random ring tried; 0: none */
    bool failed;
    char example[200];    /* the smallest counterexample */
    struct jam_claim_config smallest, clearest; /* the two as configurations */
    bool clear_found;
    char clear[200];      /* the first clear one: N >= 3, a particle and a
                             hole, and what the claim itself asks (a
                             monotone quantity falling before its maximum) */
    char note[400];       /* what was measured, shown when it holds */
};

/* How far the claims are tried. */
struct jam_claims_options {
    unsigned max_n;        /* exhaustive up to this ring size, 1..JAM_CLAIMS_MAX_N */
    unsigned tracer_max_n; /* the tracer claims, exhaustive up to this size */
    uint64_t seed;         /* for the random rings */
    bool random;           /* also check random large rings */
};
#define JAM_CLAIMS_MAX_N 26

/* Rings up to 16, the tracer's up to 14, seed 1, random rings: `check`'s. */
void jam_claims_options_defaults(struct jam_claims_options *opt);

/* How many claims there are: the rows of every run, always in one order. */
unsigned jam_claim_count(void);

/* Runs every claim into `claims` (jam_claim_count() entries).  JAM_OK;
 * JAM_ERANGE for sizes outside 1..JAM_CLAIMS_MAX_N; JAM_ENOMEM. */
enum jam_status jam_claims_run(const struct jam_claims_options *opt, struct jam_claim *claims);

/* "holds", "FAILS", "confirmed", "contradicted", "differs" or "not tried". */
const char *jam_claim_verdict(const struct jam_claim *c);

/* The sizes tried: terse "N=1..16 K=1..16 r<=4097" (check's table) or
 * spoken "N = 1..16, K = 1..16, random rings up to 4097" (the report). */
void jam_claim_sizes(const struct jam_claim *c, bool terse, char *buf, size_t len);

/* What claim `id` (an index of the rows) is about, for drawing it. */
enum jam_claim_topic { JAM_TOPIC_RING, JAM_TOPIC_DUAL_FORMULA, JAM_TOPIC_LINE_TAGS,
                       JAM_TOPIC_ROAD_MIRROR, JAM_TOPIC_OTHER };
enum jam_claim_topic jam_claim_topic(unsigned id);

/* The road rules of a road claim's reading (the mirror claims). */
void jam_claim_road_rules(unsigned id, struct jam_road_rules *rules);

/* Eq. 1D-map-dual exactly as the paper prints it (x and out of one size). */
void jam_claim_paper_dual(const jam_ring *x, jam_ring *out);

#ifdef __cplusplus
}
#endif

#endif
