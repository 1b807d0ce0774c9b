/*
 * The claims `jamscope check` verifies and the table it prints.  A claim is
 * either mathematics that must hold (a failure is a bug in jamscope and
 * makes the command fail), or a statement of the paper that measurement may
 * contradict (shown with the smallest counterexample, not a failure), or a
 * measurement of ours stated as a formula.
 */
#ifndef JAM_CHECK_H
#define JAM_CHECK_H

#include <stdbool.h>
#include <stdint.h>

#include "jamscope.h"

enum claim_kind { CLAIM_MATH, CLAIM_PAPER, CLAIM_MEASURED };

/* A counterexample's configuration, for drawing it: ring bits or road
 * rows ('/'-joined, row 0 first), or a pattern on the empty line with
 * tagged particles at a < b. */
enum claim_config_kind { CONFIG_NONE, CONFIG_RING, CONFIG_ROAD, CONFIG_LINE };
struct claim_config {
    enum claim_config_kind kind;
    char bits[80];
    unsigned a, b;
};

struct claim {
    const char *text;
    const char *source;
    enum claim_kind kind;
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
    struct claim_config smallest, clearest; /* the two as configurations */
    bool clear_found;
    char clear[200];      /* the first clear one: N >= 3, a particle and a
                             hole, and what the claim itself asks (a
                             monotone quantity falling before its maximum) */
    char note[400];       /* what was measured, shown when it holds */
};

struct check_options {
    unsigned max_n;    /* exhaustive up to this ring size */
    unsigned tracer_max_n; /* the tracer claims, exhaustive up to this size */
    uint64_t seed;     /* for the random rings */
    bool random;       /* also check random large rings */
};

/* check's and report's options, for getopt_long. */
enum { CHECK_OPT_MAX_N = 3000, CHECK_OPT_SEED, CHECK_OPT_NO_RANDOM };
#define CHECK_LONG_OPTIONS                                          \
    { "max-n", required_argument, NULL, CHECK_OPT_MAX_N },          \
    { "seed", required_argument, NULL, CHECK_OPT_SEED },            \
    { "no-random", no_argument, NULL, CHECK_OPT_NO_RANDOM }
/* The defaults: rings up to 16, the tracer's up to 14, seed 1, random. */
void check_options_defaults(struct check_options *opt);
/* Takes getopt's option o: CLI_OK, a usage error (said), or -1 when o is
 * not one of check's. */
int check_option(int o, const char *arg, struct check_options *opt);

/* "holds", "FAILS", "confirmed", "contradicted", "differs" or "not tried". */
const char *check_verdict(const struct claim *c);
/* The sizes tried: terse "N=1..16 K=1..16 r<=4097" (the table) or spoken
 * "N = 1..16, K = 1..16, random rings up to 4097" (the report). */
void check_sizes(const struct claim *c, bool terse, char *buf, size_t len);

/* Runs every claim; fills `claims` (check_claim_count() entries).  Returns
 * false only when memory ran out. */
bool check_run(const struct check_options *opt, struct claim *claims);
unsigned check_claim_count(void);
/* Which claim (an index of check_run's table) and what it is about: the
 * identifiers the report draws by. */
enum check_topic { TOPIC_RING, TOPIC_DUAL_FORMULA, TOPIC_LINE_TAGS, TOPIC_ROAD_MIRROR,
                   TOPIC_OTHER };
enum check_topic check_claim_topic(unsigned id);
/* The road rules of a road claim's reading (the mirror claims). */
void check_claim_road_rules(unsigned id, struct jam_road_rules *rules);
/* Eq. 1D-map-dual exactly as the paper prints it. */
void check_paper_dual(const jam_ring *x, jam_ring *out);

#endif
