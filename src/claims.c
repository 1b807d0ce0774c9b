/*
 * The paper's claims, sections 2 to 6 (jamscope_claims.h): section 2
 * (Theorem 1D-th, Lemma cluster-length, Lemma dual-def and its Corollary,
 * the Remark on N = 2m) and section 4 (Theorem 1D-speedy-th) on every
 * configuration of every ring up to max_n sites and on random large
 * rings; section 3 (the unbounded line: Theorems 1D-unb-th and
 * 1D-unb-half-th, Lemma ref-inv, Proposition var-pr-unb) on windows of
 * the line; section 5 (the road: conservation, the bound, the mirror under
 * four readings) on every N x K road; section 6 (the tracers) on every
 * ring up to tracer_max_n sites.
 *
 * Claims about one step (free particles never decrease, no cluster grows,
 * the dual relations, the speedy velocity) are checked on the step X -> TX
 * of every X: the enumeration then covers every step of every orbit.
 * Claims about orbits (transient, period, velocity in the periodic regime)
 * run the period search on every X.  Rings are enumerated by size, then by
 * X read as a binary number with site 0 as the lowest bit, so the first
 * counterexample met is the smallest one.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_claims.h"
#include "jamscope_private.h"

/* The road's readings, checked side by side: which of the road's claims
 * fail because of the boundary and which because of the rule. */
enum reading { R_PAPER, R_WALLS, R_PERIODIC, R_MOVING, R_COUNT };
enum { R_BOUND, R_MIRROR1, R_MIRROR2, R_MIRROR3, R_MIRROR3N, R_CLAIMS };

enum {
    C_TRANSIENT, C_PERIOD, C_VELOCITY, C_FREE, C_CLUSTER, C_MOVES,
    C_DUAL_REL, C_DUAL_THEOREM, C_SPEEDY_V, C_SPEEDY_DUAL, C_PERIOD2,
    C_LONGEST, C_SINGLE, C_FREE_TIME, C_ALTERNATIVE, C_PERIOD2_ALL, C_DUAL_FORMULA,
    C_UNB_VELOCITY, C_UNB_TRANSIENT, C_UNB_HALF, C_UNB_REGULAR, C_UNB_MONOTONE,
    C_TR_FORWARD, C_TR_BACKWARD, C_TR_EXAMPLES, C_TR_DEPENDS, C_TR_RANGE,
    C_RD_CONSERVE, C_RD_XK, C_RD_XK_RULES, C_RD_XK_BOTH,
    /* The road's claims under each reading (enum reading), R_CLAIMS apiece:
     * the bound, then the mirror for K = 1, K = 2, K >= 3, K >= 3 and N >= 3. */
    C_RD_FIRST,
    C_COUNT = C_RD_FIRST + R_COUNT * R_CLAIMS
};


static const struct jam_road_rules reading_rules[R_COUNT] = {
    [R_PAPER] = { JAM_ROWS_CLOSED, JAM_LANE_LEFT_FIRST, false, JAM_COMPETE_OCCUPIED },
    [R_WALLS] = { JAM_ROWS_WALLS, JAM_LANE_LEFT_FIRST, false, JAM_COMPETE_OCCUPIED },
    [R_PERIODIC] = { JAM_ROWS_PERIODIC, JAM_LANE_LEFT_FIRST, false, JAM_COMPETE_OCCUPIED },
    [R_MOVING] = { JAM_ROWS_CLOSED, JAM_LANE_LEFT_FIRST, false, JAM_COMPETE_MOVING },
};

static int road_id(enum reading r, int claim) { return C_RD_FIRST + (int)r * R_CLAIMS + claim; }

#define TRANSIENT_READING "transient: the first t at which T^t X is periodic"
#define LINE_READING "settled: from the first t after which every step's window has no " \
    "clusters (rho < 1/2) or no hole clusters and v within 2/m of the limit"
#define TRACER_READING "the tracer jumps to the nearest particle strictly beyond it, " \
    "then the flow steps; speed: S/t over one period of (X, y)"
#define MIRROR "M(x, y) = (N-1-x, K-1-y); T* Y = (T Y*)*"
#define ROAD_ROWS(label, bound_src, rd)                                                   \
    { .text = "road2d" label ": v <= min(1, 1/rho - 1) when periodic", .source = bound_src,  \
      .kind = JAM_CLAIM_PAPER, .on_road = true, .reading = rd },                            \
    { .text = "road2d" label ": T* = T mirrored in x and y, K = 1",                           \
      .source = "Lemma of section 5", .kind = JAM_CLAIM_PAPER, .on_road = true,                  \
      .reading = rd "; " MIRROR },                                                       \
    { .text = "road2d" label ": T* = T mirrored in x and y, K = 2",                           \
      .source = "Lemma of section 5", .kind = JAM_CLAIM_PAPER, .on_road = true,                  \
      .reading = rd "; " MIRROR },                                                       \
    { .text = "road2d" label ": T* = T mirrored in x and y, K >= 3",                          \
      .source = "Lemma of section 5", .kind = JAM_CLAIM_PAPER, .on_road = true,                  \
      .reading = rd "; " MIRROR },                                                       \
    { .text = "road2d" label ": the same, K >= 3 and N >= 3", .source = "Lemma of section 5",\
      .kind = JAM_CLAIM_PAPER, .on_road = true, .reading = rd "; " MIRROR }

static const struct jam_claim templates[C_COUNT] = {
    [C_TRANSIENT] = { .text = "slow: transient <= min(m, N-m)", .source = "Theorem 1D-th", .kind = JAM_CLAIM_MATH, .reading = TRANSIENT_READING },
    [C_PERIOD] = { .text = "slow: the period divides N", .source = "Theorem 1D-th", .kind = JAM_CLAIM_MATH },
    [C_VELOCITY] = { .text = "slow: periodic velocity = min(1, N/m - 1)", .source = "Theorem 1D-th", .kind = JAM_CLAIM_MATH, .reading = "velocity: free particles / m, at any step of the periodic regime" },
    [C_FREE] = { .text = "slow: free particles never decrease", .source = "Lemma cluster-length", .kind = JAM_CLAIM_MATH },
    [C_CLUSTER] = { .text = "slow: no cluster grows", .source = "Lemma cluster-length", .kind = JAM_CLAIM_MATH, .reading = "a cluster of TX is not longer than the cluster of X it comes from" },
    [C_MOVES] = { .text = "slow, speedy: particle moves give TX", .source = "sections 2, 4", .kind = JAM_CLAIM_MATH },
    [C_DUAL_REL] = { .text = "slow: TX = (T*X*)*", .source = "Lemma dual-def", .kind = JAM_CLAIM_MATH },
    [C_DUAL_THEOREM] = { .text = "slow: T* obeys Theorem 1D-th", .source = "Corollary cor-dual", .kind = JAM_CLAIM_MATH, .reading = "T* Y = (T Y*)*, holes moving back; " TRANSIENT_READING },
    [C_SPEEDY_V] = { .text = "speedy: velocity = N/m - 1 at every step", .source = "Theorem 1D-speedy-th", .kind = JAM_CLAIM_MATH, .reading = "velocity: the sites moved / m (0 < m < N)" },
    [C_SPEEDY_DUAL] = { .text = "speedy: T*X* = TX*", .source = "Theorem 1D-speedy-th", .kind = JAM_CLAIM_MATH },
    [C_PERIOD2] = { .text = "slow: N = 2m has a period-2 configuration", .source = "Remark after 1D-th", .kind = JAM_CLAIM_MATH },
    [C_LONGEST] = { .text = "slow: longest transient = min(m, N-m) - 1", .source = "measured here", .kind = JAM_CLAIM_MEASURED, .reading = TRANSIENT_READING },
    [C_SINGLE] = { .text = "slow: one cluster, m < N-m, has transient m", .source = "paper, after 1D-th", .kind = JAM_CLAIM_PAPER, .reading = "one cluster: m >= 2 particles in a row, the rest empty; " TRANSIENT_READING },
    [C_FREE_TIME] = { .text = "slow: rho <= 1/2, all free after min(m, m~) steps", .source = "proof of 1D-th", .kind = JAM_CLAIM_PAPER, .reading = "m~: the longest run of empty sites of X; all free: no particle has a particle ahead (at rho <= 1/2 the periodic regime, so the time is the transient)" },
    [C_ALTERNATIVE] = { .text = "slow: limit cycle: no clusters or no hole clusters", .source = "Corollary after 1D-th", .kind = JAM_CLAIM_MATH, .reading = "clusters: runs of 2 or more particles; hole clusters: runs of 2 or more empty sites; on T^t X for t at the transient" },
    [C_PERIOD2_ALL] = { .text = "slow: N = 2m, every orbit's smallest period is 2", .source = "Remark after 1D-th", .kind = JAM_CLAIM_PAPER, .reading = "the remark read strongly: the smallest period of the periodic regime of every X with N = 2m (the row above reads it as the paper writes it, one such X)" },
    [C_DUAL_FORMULA] = { .text = "slow: eq. 1D-map-dual as printed is T*", .source = "eq. 1D-map-dual", .kind = JAM_CLAIM_PAPER, .reading = "the formula's x_{i-1}, x_{i+1} taken round the ring; T* Y = (T Y*)*" },
    [C_UNB_VELOCITY] = { .text = "line: regular X, v -> min(1, 1/rho-1), rho!=1/2", .source = "Theorem 1D-unb-th", .kind = JAM_CLAIM_MATH, .on_line = true, .reading = LINE_READING },
    [C_UNB_TRANSIENT] = { .text = "line: transient <= D/|1-2rho|, phi(N) = D/N", .source = "proof of 1D-unb-th", .kind = JAM_CLAIM_PAPER, .on_line = true, .reading = LINE_READING "; phi(N) = D/N: D = 1 for a Sturmian X, 1 plus the largest change an insertion makes to an interval's count" },
    [C_UNB_HALF] = { .text = "line: rho = 1/2, tagged velocity -> 1", .source = "Theorem 1D-unb-half-th", .kind = JAM_CLAIM_MATH, .on_line = true },
    [C_UNB_REGULAR] = { .text = "line: regular X stays regular, phi(N) = D/N", .source = "Lemma ref-inv", .kind = JAM_CLAIM_PAPER, .on_line = true, .reading = "regular: every interval of up to 80 sites (40 with an insertion) holds rho L particles, give or take D (1 for a Sturmian X)" },
    [C_UNB_MONOTONE] = { .text = "line: tagged velocity never decreases", .source = "Prop. var-pr-unb", .kind = JAM_CLAIM_PAPER, .on_line = true, .reading = "V of the subconfiguration between tags at a < b: the free particles of sites a..b-1 over its particles; the tags follow their particles" },
    [C_TR_FORWARD] = { .text = "tracer: forward speed 1 for rho <= 1/2", .source = "Theorem tr-th", .kind = JAM_CLAIM_MATH, .reading = TRACER_READING },
    [C_TR_BACKWARD] = { .text = "tracer: backward speed -max(1, 1/rho - 1)", .source = "Theorem tr-th", .kind = JAM_CLAIM_MATH, .reading = TRACER_READING },
    [C_TR_EXAMPLES] = { .text = "tracer: N=8: 01011111 -> 1, 01111011 -> 5/3", .source = "proof of tr-th", .kind = JAM_CLAIM_PAPER, .reading = "the tracer starts at site 0" },
    [C_TR_DEPENDS] = { .text = "tracer: forward, rho > 1/2, depends on X", .source = "proof of tr-th", .kind = JAM_CLAIM_PAPER, .reading = "it depends on X at (N, m) where two configurations of N sites and m particles (any starting sites) give different speeds" },
    [C_TR_RANGE] = { .text = "tracer: forward, rho > 1/2, speed in [1, 2]", .source = "measured here", .kind = JAM_CLAIM_MEASURED, .reading = TRACER_READING },
    [C_RD_CONSERVE] = { .text = "road2d: particles conserved, one per site", .source = "section 5 (all rules)", .kind = JAM_CLAIM_MATH, .on_road = true, .reading = "every rule the road offers: rows closed, walls or periodic, three lane changes, both far tests, T and T*" },
    [C_RD_XK] = { .text = "road2d: X_k period 2, v = 1/(2k+1)", .source = "proof of 2D-th", .kind = JAM_CLAIM_MATH, .on_road = true },
    [C_RD_XK_RULES] = { .text = "road2d, every rule: X_k period 2, v = 1/(2k+1)", .source = "remark after 2D-th", .kind = JAM_CLAIM_PAPER, .on_road = true, .reading = "every rule the road offers: rows closed, walls or periodic, three lane changes, both far tests" },
    [C_RD_XK_BOTH] = { .text = "road2d, every rule: full rows in 0101 ones, 1/(k+1)", .source = "remark after 2D-th", .kind = JAM_CLAIM_MATH, .on_road = true, .reading = "X_k with row K-1 alternating too (the rows next to the full ones, either side): period 2 under every rule the road offers" },
    ROAD_ROWS("", "Theorem 2D-th", "the paper's: virtual rows full, never moving, and counted in the (x,y-2) test"),
    ROAD_ROWS(" walls", "Theorem 2D-th", "walls: virtual rows full and never moving; they pass the (x,y-2) test"),
    ROAD_ROWS(" periodic", "Theorem 2D-th", "periodic rows: row K-1 next to row 0"),
    ROAD_ROWS(" moving", "Theorem 2D-th", "virtual rows full; the right move waits only if the particle at (x,y-2) moves left into (x,y-1)"),
};

/* Where each claim sits in the paper, what the paper says, and the
 * gallery image that shows it (the report's text). */
static const struct { unsigned section; const char *statement, *gallery; } about[C_COUNT] = {
    [C_TRANSIENT] = { 2, "Theorem 1D-th: for any N and any initial configuration with m <= N particles, after at most min(m, N-m) iterations the configuration becomes periodic in time with the period N and the average velocity v = min(1, N/m - 1).", "fig-av-speed-den.png" },
    [C_PERIOD] = { 2, "Theorem 1D-th: the periodic regime has the period N (its smallest period divides N).", "fig-1d-ex-a.png" },
    [C_VELOCITY] = { 2, "Theorem 1D-th: in the periodic regime the average velocity is min(1, N/m - 1).", "fig-av-speed-den.png" },
    [C_PERIOD2] = { 2, "Remark after Theorem 1D-th: for N = 2m the smallest period is 2: there is an X with T^2 X = X.", NULL },
    [C_SINGLE] = { 2, "After Theorem 1D-th: the estimate min(m, N-m) of the transient is exact, attained by a configuration of one cluster of m < N-m particles.", "fig-1d-ex-a.png" },
    [C_ALTERNATIVE] = { 2, "Corollary after Theorem 1D-th: either the flow consists of only free particles (there are no clusters of particles), or there are no clusters of empty places.", "fig-1d-ex-a.png" },
    [C_PERIOD2_ALL] = { 2, "Remark after Theorem 1D-th, read strongly: for N = 2m the smallest period (in time) of the periodic configuration is equal to 2, for every initial configuration.", NULL },
    [C_FREE_TIME] = { 2, "Proof of Theorem 1D-th, the induction it rests on: for m <= N/2 particles, after at most t_c = min(m, m~) iterations all particles are free, m~ the length of the largest cluster of empty places.", NULL },
    [C_LONGEST] = { 2, "Measured here (the paper's exactness claim, read over all configurations): the longest transient over the configurations of N sites and m particles.", NULL },
    [C_FREE] = { 2, "Lemma cluster-length and Proposition var-pr: the number of free particles, and so the average velocity, never decreases (up to the moment it takes its maximal value).", "fig-1d-ex-b.png" },
    [C_CLUSTER] = { 2, "Lemma cluster-length: the length of a cluster of particles cannot grow (traffic jams cannot appear from nothing).", "fig-1d-ex-b.png" },
    [C_MOVES] = { 2, "The maps are particle systems: TX is X with each particle moved as the rule says (sections 2 and 4).", NULL },
    [C_DUAL_REL] = { 2, "Lemma dual-def: TX = (T* X*)*, X* the complement of X.", "dual-dual.png" },
    [C_DUAL_THEOREM] = { 2, "Corollary cor-dual: all results for the map T hold true also for the dual map and vice versa.", "dual-dual.png" },
    [C_DUAL_FORMULA] = { 2, "Eq. 1D-map-dual: the dual map written out, (T*X)_i = 0 if x_i = 1 and x_{i+1} = 0, or x_i = 0 and x_{i-1} = 1; 1 otherwise.", "dual-dual.png" },
    [C_UNB_VELOCITY] = { 3, "Theorem 1D-unb-th: if X satisfies the regularity assumption with rho != 1/2, after finitely many iterations the average velocity becomes min(1, 1/rho - 1) (checked on Sturmian X, which are already settled, and on Sturmian backgrounds with a jam, a hole cluster or a dense block inserted, which have to move).", "line-sturmian-0.4.png" },
    [C_UNB_TRANSIENT] = { 3, "Proof of Theorem 1D-unb-th: all particles are free after at most t_c <= phi^{-1}(1/2 - rho)/2 iterations (rho < 1/2; the dual above); for phi(N) = D/N that is D/|1 - 2 rho|, and 1/(2|1/2 - rho|) for a Sturmian X (D = 1).", "line-sturmian-0.6.png" },
    [C_UNB_MONOTONE] = { 3, "Proposition var-pr-unb: for any two particles at x'(t) < x''(t), the average velocity of the subconfiguration between them increases monotonically with t up to the moment (maybe infinite) when it takes its maximal value.", NULL },
    [C_UNB_REGULAR] = { 3, "Lemma ref-inv: if X satisfies the regularity assumption, so does T^t X for every t > 0, with the same phi (checked with phi(N) = 1/N on Sturmian configurations and phi(N) = D/N on Sturmian backgrounds with insertions).", "line-sturmian-0.4.png" },
    [C_UNB_HALF] = { 3, "Theorem 1D-unb-half-th: for a regular configuration of density 1/2, the average velocity between two tagged particles tends to 1.", "line-sturmian-0.5.png" },
    [C_SPEEDY_V] = { 4, "Theorem 1D-speedy-th: for speedy particles the average velocity is N/m - 1 at every step (on a ring of N sites with 0 < m < N particles).", "fig-1d-ex-speedy-a.png" },
    [C_SPEEDY_DUAL] = { 4, "Theorem 1D-speedy-th: the dual map is T X* = (T X)*, i.e. T* X* = T X*.", "fig-1d-ex-speedy-b.png" },
    [C_RD_CONSERVE] = { 5, "Section 5: the road's rule moves particles forward or across rows, one particle a site (our reading of its words keeps every target unique).", "road-random.png" },
    [C_RD_XK] = { 5, "Proof of Theorem 2D-th: the configuration X_k (k full rows under one alternating row, the rest empty) is periodic with period 2 and velocity 1/(2k+1).", "road-xk-1.png" },
    [C_RD_XK_RULES] = { 5, "Remark after Theorem 2D-th: for other rules of row changing, periodic boundary conditions between the boundary rows, etc., as long as a particle can follow its row when the next place is free, the example X_k of the proof remains generic.", NULL },
    [C_RD_XK_BOTH] = { 5, "Our example for the remark: with periodic rows the full rows of X_k leave across the wrap; with an alternating row on both sides of the k full rows no particle can change rows under any rule, the full rows stand and the alternating ones move, period 2, velocity 1/(k+1), low at low density.", NULL },
    [C_TR_FORWARD] = { 6, "Theorem tr-th: for density rho <= 1/2 the forward tracer's speed tends to 1.", "fig-tracer-speed.png" },
    [C_TR_BACKWARD] = { 6, "Theorem tr-th: the backward tracer's speed tends to -max(1, 1/rho - 1).", "fig-tracer-speed.png" },
    [C_TR_EXAMPLES] = { 6, "Proof of Theorem tr-th, N = 8, m = 6: from 01011111 the forward tracer's speed tends to 1; from 01111011 its motion is periodic with jumps 2, 2, 1 and speed 5/3.", "tracer-n8-b.png" },
    [C_TR_DEPENDS] = { 6, "Proof of Theorem tr-th: for rho > 1/2 the forward tracer's speed depends on the configuration X (the two N = 8 examples).", "tracer-high.png" },
    [C_TR_RANGE] = { 6, "Measured here: for rho > 1/2 the forward tracer's speed lies between 1 and 2.", "fig-tracer-speed.png" },
};

/* The road's reading rows share their statements. */
static const char *const road_statement[R_CLAIMS] = {
    [R_BOUND] = "Theorem 2D-th: for any initial configuration X, the average velocity in the periodic regime is at most min(1, 1/rho - 1).",
    [R_MIRROR1] = "Lemma of section 5: the dual map T* satisfies the general rule: it is T mirrored in x and y (here K = 1, a ring).",
    [R_MIRROR2] = "Lemma of section 5: T* is T mirrored in x and y (here K = 2).",
    [R_MIRROR3] = "Lemma of section 5: T* is T mirrored in x and y (here K >= 3).",
    [R_MIRROR3N] = "Lemma of section 5: T* is T mirrored in x and y (here K >= 3 and N >= 3, so that x-1 and x+1 are different sites).",
};

enum jam_claim_topic jam_claim_topic(unsigned id)
{
    if (id == C_SINGLE || id == C_FREE_TIME)
        return JAM_TOPIC_RING;
    if (id == C_DUAL_FORMULA)
        return JAM_TOPIC_DUAL_FORMULA;
    if (id == C_UNB_MONOTONE)
        return JAM_TOPIC_LINE_TAGS;
    if (id >= C_RD_FIRST && id < C_COUNT && (id - C_RD_FIRST) % R_CLAIMS != R_BOUND)
        return JAM_TOPIC_ROAD_MIRROR;
    return JAM_TOPIC_OTHER;
}

void jam_claim_road_rules(unsigned id, struct jam_road_rules *rules)
{
    jam_road_rules_defaults(rules);
    if (id >= C_RD_FIRST && id < C_COUNT)
        *rules = reading_rules[(id - C_RD_FIRST) / R_CLAIMS];
}

unsigned jam_claim_count(void) { return C_COUNT; }

static const struct jam_model slow = { JAM_RULE_SLOW, false };
static const struct jam_model slow_dual = { JAM_RULE_SLOW, true };
static const struct jam_model speedy = { JAM_RULE_SPEEDY, false };

struct ctx {
    struct jam_claim *claims;
    size_t n;
    jam_ring *a, *b, *c, *d; /* scratch rings of n sites */
    uint64_t *disp;          /* n entries */
    uint64_t *max_mu;        /* longest transient per m, n + 1 entries */
    bool period2;            /* N = 2m: a period-2 configuration seen */
    bool random;             /* trying random rings */
};

static uint64_t min_u64(uint64_t a, uint64_t b) { return a < b ? a : b; }

/* Counts one trial of a claim on a ring of n sites. */
static void tried(struct ctx *c, int id)
{
    struct jam_claim *cl = &c->claims[id];
    cl->configs++;
    if (c->random) {
        if (c->n > cl->random_max)
            cl->random_max = c->n;
        return;
    }
    if (!cl->n_min || c->n < cl->n_min)
        cl->n_min = c->n;
    if (c->n > cl->n_max)
        cl->n_max = c->n;
}

/* Records a counterexample in the claim's smallest slot (the first one
 * met) and, when `clear`, in its clear slot (the first clear one). */
static void record(struct jam_claim *cl, bool clear, const struct jam_claim_config *cfg,
                   const char *fmt, va_list ap)
{
    static const struct jam_claim_config none = { JAM_CONFIG_NONE, "", 0, 0 };
    char *slot = !cl->failed ? cl->example : clear && !cl->clear_found ? cl->clear : NULL;
    if (!slot)
        return;
    if (!cfg)
        cfg = &none;
    va_list again;
    va_copy(again, ap);
    vsnprintf(slot, sizeof cl->example, fmt, again);
    va_end(again);
    if (slot == cl->example)
        cl->smallest = *cfg;
    if (slot == cl->example && clear)
        strcpy(cl->clear, cl->example);
    if (clear)
        cl->clearest = *cfg;
    cl->clear_found |= clear;
    cl->failed = true;
}

static void refute_config(struct jam_claim *claims, int id, bool clear,
                          const struct jam_claim_config *cfg, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static void refute_config(struct jam_claim *claims, int id, bool clear,
                          const struct jam_claim_config *cfg, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    record(&claims[id], clear, cfg, fmt, ap);
    va_end(ap);
}

static void refute_line(struct jam_claim *claims, int id, bool clear, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void refute_line(struct jam_claim *claims, int id, bool clear, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    record(&claims[id], clear, NULL, fmt, ap);
    va_end(ap);
}

/* The ring's sites as 0/1, site 0 first, cut short past 40 sites. */
static void ring_bits(const jam_ring *x, char *bits, size_t len)
{
    size_t n = jam_ring_sites(x), shown = n < 40 ? n : 36;
    if (len < 40)
        shown = 0;
    for (size_t i = 0; i < shown; i++)
        bits[i] = jam_ring_get(x, i) ? '1' : '0';
    strcpy(bits + shown, n > shown ? "..." : "");
}

/* A ring that is not degenerate: three sites at least, a particle and a
 * hole. */
static bool ring_clear(const jam_ring *x)
{
    size_t n = jam_ring_sites(x), m = jam_ring_count(x);
    return n >= 3 && m >= 1 && m < n;
}

/* A ring's counterexample, "N=.. m=.. bits: what"; `clear` adds to
 * ring_clear what the claim asks of a clear one. */
static void refute_ring(struct ctx *c, int id, const jam_ring *x, bool clear, const char *fmt,
                        ...) __attribute__((format(printf, 5, 6)));
static void refute_ring(struct ctx *c, int id, const jam_ring *x, bool clear, const char *fmt,
                        ...)
{
    struct jam_claim *cl = &c->claims[id];
    clear = clear && ring_clear(x);
    if (cl->failed && (!clear || cl->clear_found))
        return;
    char bits[48], what[160];
    size_t n = jam_ring_sites(x);
    ring_bits(x, bits, sizeof bits);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    struct jam_claim_config cfg = { JAM_CONFIG_RING, "", 0, 0 };
    ring_bits(x, cfg.bits, sizeof cfg.bits);
    refute_config(c->claims, id, clear, &cfg, "N=%zu m=%zu %s: %s", n, jam_ring_count(x), bits,
                  what);
}

#define refute(c, id, x, ...) refute_ring(c, id, x, true, __VA_ARGS__)

/* Site x + off of the ring, off in -2..1; unsigned wrap-around keeps
 * x + 2n + off right for negative off. */
static bool site(const jam_ring *r, size_t n, size_t x, int off)
{
    return jam_ring_get(r, (x + 2 * n + (size_t)off) % n);
}

/* Lemma cluster-length, site by site: every cluster [a, b] of TX comes from
 * a cluster of X that covers [a+1, b+1], i.e. it lost its front particle and
 * gained at most one from behind, so it is not longer. */
static bool cluster_grew(const jam_ring *x, const jam_ring *tx, size_t n)
{
    for (size_t y = 0; y < n; y++) {
        if (jam_ring_get(x, y))
            continue;
        bool in_cluster = site(tx, n, y, -1) && site(tx, n, y, 0);
        bool cluster_front = site(tx, n, y, -2) && site(tx, n, y, -1) &&
                             !site(tx, n, y, 0);
        if (n >= 2 && (in_cluster || cluster_front))
            return true;
    }
    return false;
}

void jam_claim_paper_dual(const jam_ring *x, jam_ring *out)
{
    size_t n = jam_ring_sites(x);
    for (size_t i = 0; i < n; i++) {
        bool here = site(x, n, i, 0);
        bool zero = (here && !site(x, n, i, 1)) || (!here && site(x, n, i, -1));
        jam_ring_set(out, i, !zero);
    }
}

/* Whether moving every particle of x by its displacement gives tx; `sign`
 * is the direction of motion. */
static bool moves_match(struct ctx *c, const struct jam_model *model,
                        const jam_ring *x, const jam_ring *tx, long sign)
{
    size_t n = c->n, m = jam_ring_count(x);
    jam_model_displacements(model, x, c->disp, m);
    jam_ring_clear(c->d);
    size_t k = 0;
    for (size_t p = jam_ring_next_set(x, 0); p < n; p = jam_ring_next_set(x, p + 1)) {
        size_t d = (size_t)(c->disp[k++] % n);
        jam_ring_set(c->d, sign > 0 ? (p + d) % n : (p + n - d) % n, true);
    }
    return jam_ring_equal(c->d, tx);
}

/* The one-step claims on X -> TX. */
static void step_claims(struct ctx *c, const jam_ring *x)
{
    size_t n = c->n, m = jam_ring_count(x);
    struct jam_observables o0, o1;
    jam_model_step(&slow, x, c->a);

    jam_observe(&slow, x, &o0);
    jam_observe(&slow, c->a, &o1);
    tried(c, C_FREE);
    if (o1.free < o0.free)
        refute(c, C_FREE, x, "free %llu -> %llu", (unsigned long long)o0.free,
               (unsigned long long)o1.free);
    tried(c, C_CLUSTER);
    if (cluster_grew(x, c->a, n))
        refute(c, C_CLUSTER, x, "a cluster of TX is longer than its source");
    tried(c, C_MOVES);
    if (!moves_match(c, &slow, x, c->a, 1))
        refute(c, C_MOVES, x, "slow moves do not give TX");

    /* (T* X*)* with jamscope's dual map. */
    jam_ring_copy(c->b, x);
    jam_ring_complement(c->b);
    jam_model_step(&slow_dual, c->b, c->c);
    tried(c, C_MOVES);
    if (!moves_match(c, &slow_dual, c->b, c->c, -1))
        refute(c, C_MOVES, x, "moves of the dual do not give T*X*");
    jam_ring_complement(c->c);
    tried(c, C_DUAL_REL);
    if (!jam_ring_equal(c->a, c->c))
        refute(c, C_DUAL_REL, x, "(T*X*)* differs from TX");

    /* The paper's explicit formula against T*X. */
    jam_model_step(&slow_dual, x, c->b);
    jam_claim_paper_dual(x, c->c);
    tried(c, C_DUAL_FORMULA);
    if (!jam_ring_equal(c->b, c->c)) {
        /* Clear: the formula does not even keep the particles. */
        char got[48], want[48];
        ring_bits(c->c, got, sizeof got);
        ring_bits(c->b, want, sizeof want);
        size_t mc = jam_ring_count(c->c);
        refute_ring(c, C_DUAL_FORMULA, x, mc != m, "the formula gives %s (%zu particle%s), "
                    "T* gives %s", got, mc, mc == 1 ? "" : "s", want);
    }

    /* Speedy: total move N - m, and T X* = (T X)*. */
    jam_model_step(&speedy, x, c->a);
    tried(c, C_MOVES);
    if (!moves_match(c, &speedy, x, c->a, 1))
        refute(c, C_MOVES, x, "speedy moves do not give TX");
    uint64_t total = 0;
    for (size_t i = 0; i < m; i++)
        total += c->disp[i];
    uint64_t want = (m == 0 || m == n) ? 0 : n - m;
    tried(c, C_SPEEDY_V);
    if (total != want)
        refute(c, C_SPEEDY_V, x, "moves %llu, N - m = %llu",
               (unsigned long long)total, (unsigned long long)want);
    jam_ring_copy(c->b, x);
    jam_ring_complement(c->b);
    jam_model_step(&speedy, c->b, c->c);
    jam_ring_complement(c->c);
    tried(c, C_SPEEDY_DUAL);
    if (!jam_ring_equal(c->a, c->c))
        refute(c, C_SPEEDY_DUAL, x, "T X* differs from (T X)*");
}

/* Steps `from` t times into c->a and returns the free particles there. */
static uint64_t free_after(struct ctx *c, const struct jam_model *model,
                           const jam_ring *from, uint64_t t)
{
    jam_ring_copy(c->a, from);
    if (jam_model_advance(model, c->a, t) != JAM_OK)
        return UINT64_MAX; /* out of memory: no count matches it */
    struct jam_observables o;
    jam_observe(model, c->a, &o);
    return o.free;
}

/* Theorem 1D-th for T (and, with `dual`, for T*) on the orbit of x. */
static void orbit_claims(struct ctx *c, const jam_ring *x, bool dual)
{
    const struct jam_model *model = dual ? &slow_dual : &slow;
    size_t n = c->n, m = jam_ring_count(x);
    uint64_t bound = min_u64(m, n - m), mu, lambda;
    enum jam_status st = jam_cycle_find(model, x, 16 * (uint64_t)n + 1024, &mu, &lambda);
    int id_t = dual ? C_DUAL_THEOREM : C_TRANSIENT;
    int id_p = dual ? C_DUAL_THEOREM : C_PERIOD;
    int id_v = dual ? C_DUAL_THEOREM : C_VELOCITY;
    tried(c, id_t);
    if (st != JAM_OK) {
        refute(c, id_t, x, "no period found: %s", jam_strerror(st));
        return;
    }
    if (mu > bound)
        refute(c, id_t, x, "transient %llu", (unsigned long long)mu);
    if (!dual)
        tried(c, id_p);
    if (n % lambda != 0)
        refute(c, id_p, x, "period %llu", (unsigned long long)lambda);
    if (!dual)
        tried(c, id_v);
    uint64_t f = free_after(c, model, x, mu);
    if (f != bound)
        refute(c, id_v, x, "%llu free of %zu in the periodic regime",
               (unsigned long long)f, m);
    if (dual)
        return;

    if (mu > c->max_mu[m])
        c->max_mu[m] = mu;
    if (2 * m == n && lambda == 2)
        c->period2 = true;
    if (2 * m == n) {
        tried(c, C_PERIOD2_ALL);
        if (lambda != 2)
            refute(c, C_PERIOD2_ALL, x, "smallest period %llu", (unsigned long long)lambda);
    }
    struct jam_observables o;
    /* c->a is T^mu x, from free_after. */
    tried(c, C_ALTERNATIVE);
    jam_observe(&slow, c->a, &o);
    if (f == UINT64_MAX || (o.clusters && o.hole_clusters))
        refute(c, C_ALTERNATIVE, x, "at t=%llu: %llu clusters and %llu hole clusters",
               (unsigned long long)mu, (unsigned long long)o.clusters,
               (unsigned long long)o.hole_clusters);
    jam_observe(&slow, x, &o);
    if (m >= 1 && 2 * m <= n) {
        /* At rho <= 1/2 the periodic regime is the all-free one (velocity
         * 1), so the time to it is the transient. */
        uint64_t holes = o.longest_hole_cluster ? o.longest_hole_cluster : 1;
        uint64_t tc = min_u64(m, holes);
        tried(c, C_FREE_TIME);
        if (mu > tc)
            refute_ring(c, C_FREE_TIME, x, 2 * m < n,
                        "all free at t=%llu, min(m, m~) = %llu (m~ = %llu)",
                        (unsigned long long)mu, (unsigned long long)tc,
                        (unsigned long long)holes);
    }
    if (m >= 2 && m < n - m && o.clusters == 1 && o.free == 1) {
        tried(c, C_SINGLE);
        if (mu != m)
            refute(c, C_SINGLE, x, "transient %llu = m - 1, the paper says %zu",
                   (unsigned long long)mu, m);
    }
}

/* The per-size claims, once every configuration of n sites was seen. */
static void size_claims(struct ctx *c, jam_ring *x)
{
    size_t n = c->n;
    for (size_t m = 1; m < n; m++) {
        uint64_t want = min_u64(m, n - m) - 1;
        tried(c, C_LONGEST);
        if (c->max_mu[m] != want) {
            jam_ring_clear(x);
            refute(c, C_LONGEST, x, "m=%zu: longest transient %llu", m,
                   (unsigned long long)c->max_mu[m]);
        }
    }
    if (n % 2 == 0) {
        tried(c, C_PERIOD2);
        if (!c->period2) {
            jam_ring_clear(x);
            refute(c, C_PERIOD2, x, "no configuration of period 2");
        }
    }
}

static bool ctx_open(struct ctx *c, struct jam_claim *claims, size_t n)
{
    *c = (struct ctx){ .claims = claims, .n = n };
    c->a = jam_ring_new(n);
    c->b = jam_ring_new(n);
    c->c = jam_ring_new(n);
    c->d = jam_ring_new(n);
    c->disp = malloc(n * sizeof *c->disp);
    c->max_mu = calloc(n + 1, sizeof *c->max_mu);
    return c->a && c->b && c->c && c->d && c->disp && c->max_mu;
}

static void ctx_close(struct ctx *c)
{
    jam_ring_destroy(c->a);
    jam_ring_destroy(c->b);
    jam_ring_destroy(c->c);
    jam_ring_destroy(c->d);
    free(c->disp);
    free(c->max_mu);
}

static bool exhaustive(struct jam_claim *claims, unsigned max_n)
{
    for (size_t n = 1; n <= max_n; n++) {
        struct ctx c = { 0 };
        jam_ring *x = jam_ring_new(n);
        bool ok = x && ctx_open(&c, claims, n);
        for (uint64_t bits = 0; ok && bits < (uint64_t)1 << n; bits++) {
            jam_ring_words_mut(x)[0] = bits;
            step_claims(&c, x);
            orbit_claims(&c, x, false);
            orbit_claims(&c, x, true);
        }
        if (ok)
            size_claims(&c, x);
        ctx_close(&c);
        jam_ring_destroy(x);
        if (!ok)
            return false;
    }
    return true;
}

/* Random rings: sizes around word boundaries and some large ones, all
 * densities; the step claims along the whole orbit where it is short
 * enough to walk site by site. */
static bool random_rings(struct jam_claim *claims, uint64_t seed)
{
    static const size_t walked[] = { 65, 1000, 4097 };
    static const size_t large[] = { 100003 };
    static const double rhos[] = { 0.1, 0.3, 0.5, 0.7, 0.9 };
    char spec_text[64];
    for (size_t s = 0; s < sizeof walked / sizeof walked[0] + sizeof large / sizeof large[0]; s++) {
        bool walk = s < sizeof walked / sizeof walked[0];
        size_t n = walk ? walked[s] : large[s - sizeof walked / sizeof walked[0]];
        struct ctx c = { 0 };
        jam_ring *x = jam_ring_new(n), *y = jam_ring_new(n);
        bool ok = x && y && ctx_open(&c, claims, n);
        c.random = true;
        for (size_t r = 0; ok && r < sizeof rhos / sizeof rhos[0]; r++) {
            struct jam_init_spec spec;
            snprintf(spec_text, sizeof spec_text, "random:rho=%g,seed=%llu",
                     rhos[r], (unsigned long long)(seed + s));
            jam_init_parse(spec_text, &spec, NULL, 0);
            jam_init_fill(&spec, x);
            orbit_claims(&c, x, false);
            orbit_claims(&c, x, true);
            if (!walk)
                continue;
            /* Walk the transient (at most n/2 steps) and a little more. */
            jam_ring_copy(y, x);
            for (size_t t = 0; t < n / 2 + 64; t++) {
                step_claims(&c, y);
                jam_model_step(&slow, y, c.a);
                jam_ring_copy(y, c.a);
            }
        }
        ctx_close(&c);
        jam_ring_destroy(x);
        jam_ring_destroy(y);
        if (!ok)
            return false;
    }
    return true;
}

/* ---- section 3: the unbounded line ---- */

/* Counts a trial on the line: `size` is the window's width. */
static void tried_line(struct jam_claim *claims, int id, size_t size)
{
    struct ctx c = { .claims = claims, .n = size };
    tried(&c, id);
}

/* Theorem 1D-unb-th and Lemma ref-inv on Sturmian configurations of many
 * densities and phases: a window of W sites watched for T steps. */
static bool sturmian_claims(struct jam_claim *claims)
{
    enum { W = 600, T = 1500, LEN = 80 };
    static const double phases[] = { 0.0, 0.31, 0.77 };
    const struct jam_model model = { JAM_RULE_SLOW, false };
    char text[80];
    for (int k = 1; k <= 39; k++) {
        double rho = k == 20 ? 0.6180339887498949 : k / 40.0;
        for (size_t p = 0; p < 3; p++) {
            snprintf(text, sizeof text, "sturmian:rho=%.17g,phase=%g", rho, phases[p]);
            struct jam_init_spec spec;
            jam_init_parse(text, &spec, NULL, 0);
            struct jam_line_options lo = { 0, W - 1, T, 0 };
            jam_line *line = jam_line_new(&model, &spec, &lo);
            if (!line)
                return false;
            /* The last step that broke the limit law, and the window's
             * velocity there. */
            uint64_t last_bad = 0;
            bool ever_bad = false, regular = true;
            double v_star = rho < 0.5 ? 1 : 1 / rho - 1;
            for (uint64_t t = 0; t <= T; t++) {
                const jam_ring *buf = jam_line_buffer(line);
                size_t off = (size_t)(0 - jam_line_origin(line));
                struct jam_observables o;
                jam_observe_segment(&model, buf, off, W, &o);
                double v = jam_observables_velocity(&o);
                bool ok = rho < 0.5 ? (o.clusters == 0 && o.free == o.particles)
                                    : (o.hole_clusters == 0 &&
                                       v >= v_star - 2.0 / (double)o.particles &&
                                       v <= v_star + 2.0 / (double)o.particles);
                if (!ok) {
                    last_bad = t;
                    ever_bad = true;
                }
                if (regular && t % 5 == 0) {
                    /* Every interval of up to LEN sites in the window holds
                     * rho * len particles, give or take one. */
                    static int prefix[W + 1];
                    for (size_t i = 0; i < W; i++)
                        prefix[i + 1] = prefix[i] + jam_ring_get(buf, off + i);
                    for (int len = 1; len <= LEN && regular; len++)
                        for (int s0 = 0; s0 + len <= W; s0++) {
                            double d = prefix[s0 + len] - prefix[s0] - rho * len;
                            if (d > 1 + 1e-9 || d < -1 - 1e-9) {
                                regular = false;
                                refute_line(claims, C_UNB_REGULAR, true,
                                            "%s: %d particles in the %d sites from %d "
                                            "at t=%llu", text, prefix[s0 + len] - prefix[s0],
                                            len, s0, (unsigned long long)t);
                                break;
                            }
                        }
                }
                jam_line_step(line);
            }
            jam_line_destroy(line);
            uint64_t settled = ever_bad ? last_bad + 1 : 0;
            tried_line(claims, C_UNB_VELOCITY, W);
            if (settled >= T)
                refute_line(claims, C_UNB_VELOCITY, true, "%s: not settled in %d steps", text, T);
            tried_line(claims, C_UNB_REGULAR, W);
            if (rho != 0.5) {
                double bound = 1 / (2 * fabs(0.5 - rho));
                tried_line(claims, C_UNB_TRANSIENT, W);
                if ((double)settled > bound)
                    refute_line(claims, C_UNB_TRANSIENT, true,
                                "%s: settles at t=%llu, the estimate is %.1f", text,
                                (unsigned long long)settled, bound);
            }
        }
    }
    return true;
}

/* Theorem 1D-unb-th, its transient estimate and Lemma ref-inv on inputs
 * that have to move: a Sturmian background of density rho with a jam, a
 * hole cluster or a dense block (110 repeated) written over sites
 * 0..L-1.  Such an X is regular with phi(N) = D/N, D = 1 plus the largest
 * change the insertion makes to the count of an interval (a Sturmian
 * window of N sites holds rho N particles to within 1), so the proof's
 * estimate t_c <= phi^{-1}(|1/2 - rho|)/2 is D/|1 - 2 rho|.  A window
 * wide enough for everything the insertion sets moving is watched until
 * no cluster is left (rho < 1/2; no hole cluster above 1/2). */
enum { MOVE_T = 1500, MOVE_W = 1600, MOVE_LEN = 40 };
static const char *const move_kinds[] = { "a jam", "a hole cluster", "a dense block (110)" };

struct moving {
    double rho;
    int kind;
    unsigned len;
    long d;                   /* D of phi(N) = D/N */
    uint64_t settled;         /* the first t from which it stays settled */
    uint64_t longest;         /* the longest transient so far, and its input */
    double longest_bound;
    char longest_text[160];
};

/* The input's words for messages. */
static void moving_text(const struct moving *mv, char *buf, size_t len)
{
    snprintf(buf, len, "sturmian:rho=%g,phase=0.31 with %s of %u sites at 0", mv->rho,
             move_kinds[mv->kind], mv->len);
}

/* Whether T^t X keeps the regularity of X (phi(N) = D/N) on every
 * interval of up to MOVE_LEN sites the insertion can have reached. */
static bool moving_regular(const struct moving *mv, const jam_ring *buf, size_t off,
                           uint64_t t, int *at, int *len, int *count)
{
    static int prefix[2 * MOVE_W + 2];
    int64_t lo = -(int64_t)t - MOVE_LEN, hi = (int64_t)(mv->len + t + MOVE_LEN);
    lo = lo < -MOVE_W ? -MOVE_W : lo;
    hi = hi > MOVE_W ? MOVE_W : hi;
    size_t width = (size_t)(hi - lo + 1);
    prefix[0] = 0;
    for (size_t i = 0; i < width; i++)
        prefix[i + 1] = prefix[i] + jam_ring_get(buf, off + (size_t)(lo - -MOVE_W) + i);
    for (int l = 1; l <= MOVE_LEN; l++)
        for (size_t s0 = 0; s0 + (size_t)l <= width; s0++) {
            double d = prefix[s0 + (size_t)l] - prefix[s0] - mv->rho * l;
            if (fabs(d) > (double)mv->d + 1e-9) {
                *at = (int)(lo + (int64_t)s0);
                *len = l;
                *count = prefix[s0 + (size_t)l] - prefix[s0];
                return false;
            }
        }
    return true;
}

/* One input run: its settling time into mv, the ref-inv row tried. */
static bool moving_run(struct jam_claim *claims, struct moving *mv)
{
    const struct jam_model model = { JAM_RULE_SLOW, false };
    char spec_text[80], text[160];
    snprintf(spec_text, sizeof spec_text, "sturmian:rho=%.17g,phase=0.31", mv->rho);
    moving_text(mv, text, sizeof text);
    struct jam_init_spec spec;
    jam_init_parse(spec_text, &spec, NULL, 0);
    struct jam_line_options lo = { -MOVE_W, MOVE_W, MOVE_T, 0 };
    jam_line *line = jam_line_new(&model, &spec, &lo);
    if (!line)
        return false;
    long p = 0, pmax = 0, pmin = 0;
    for (unsigned x = 0; x < mv->len; x++) {
        const jam_ring *buf = jam_line_buffer(line);
        size_t i = (size_t)((int64_t)x - jam_line_origin(line));
        bool want = mv->kind == 0 ? true : mv->kind == 1 ? false : x % 3 != 2;
        p += (long)want - (long)jam_ring_get(buf, i);
        pmax = p > pmax ? p : pmax;
        pmin = p < pmin ? p : pmin;
        jam_line_put(line, x, want);
    }
    mv->d = 1 + pmax - pmin;
    bool below = mv->rho < 0.5, regular = true;
    uint64_t last_bad = 0;
    bool ever_bad = false;
    for (uint64_t t = 0; t <= MOVE_T; t++) {
        const jam_ring *buf = jam_line_buffer(line);
        size_t off = (size_t)(-MOVE_W - jam_line_origin(line));
        struct jam_observables o;
        jam_observe_segment(&model, buf, off, 2 * MOVE_W + 1, &o);
        if (below ? o.clusters != 0 : o.hole_clusters != 0) {
            last_bad = t;
            ever_bad = true;
        }
        int at, len, count;
        if (regular && t % 100 == 0 && !moving_regular(mv, buf, off, t, &at, &len, &count)) {
            regular = false;
            refute_line(claims, C_UNB_REGULAR, true, "%s (D = %ld): %d particles in the %d "
                        "sites from %d at t=%llu", text, mv->d, count, len, at,
                        (unsigned long long)t);
        }
        if (t < MOVE_T)
            jam_line_step(line);
    }
    jam_line_destroy(line);
    jam_init_finish(&spec);
    tried_line(claims, C_UNB_REGULAR, 2 * MOVE_W + 1);
    mv->settled = ever_bad ? last_bad + 1 : 0;
    return true;
}

static bool moving_claims(struct jam_claim *claims)
{
    static const unsigned lengths[] = { 12, 40 };
    struct moving best = { 0 };
    for (int k = 1; k <= 39; k += 2)
        for (int kind = 0; kind < 3; kind++)
            for (size_t l = 0; l < 2; l++) {
                struct moving mv = { .rho = k / 40.0, .kind = kind, .len = lengths[l] };
                if (!moving_run(claims, &mv))
                    return false;
                char text[160];
                moving_text(&mv, text, sizeof text);
                double bound = (double)mv.d / fabs(1 - 2 * mv.rho);
                tried_line(claims, C_UNB_VELOCITY, 2 * MOVE_W + 1);
                if (mv.settled >= MOVE_T)
                    refute_line(claims, C_UNB_VELOCITY, true, "%s: not settled in %d steps",
                                text, MOVE_T);
                tried_line(claims, C_UNB_TRANSIENT, 2 * MOVE_W + 1);
                if ((double)mv.settled > bound)
                    refute_line(claims, C_UNB_TRANSIENT, true, "%s (D = %ld): settles at "
                                "t=%llu, the estimate D/|1 - 2 rho| is %.1f", text, mv.d,
                                (unsigned long long)mv.settled, bound);
                if (mv.settled > best.longest) {
                    best.longest = mv.settled;
                    best.longest_bound = bound;
                    snprintf(best.longest_text, sizeof best.longest_text, "%s", text);
                }
            }
    const int ids[] = { C_UNB_VELOCITY, C_UNB_TRANSIENT };
    for (size_t i = 0; i < 2; i++)
        snprintf(claims[ids[i]].note, sizeof claims[ids[i]].note,
                 "on 120 inputs that move (Sturmian backgrounds with jams, hole clusters and "
                 "dense blocks): the longest transient %llu steps (%s; its estimate %.1f)",
                 (unsigned long long)best.longest, best.longest_text, best.longest_bound);
    return true;
}

/* The velocity of the subconfiguration between tagged particles at x1 < x2
 * (line sites), for the slow model, over `steps` steps; calls back with
 * each step's value.  Returns false if out of memory. */
typedef bool (*tag_visit)(void *ctx, uint64_t t, const struct jam_observables *o);

static bool follow_tags_into(const struct jam_init_spec *spec, const char *insert,
                             int64_t first, int64_t last, int64_t x1, int64_t x2,
                             uint64_t steps, tag_visit visit, void *ctx)
{
    const struct jam_model model = { JAM_RULE_SLOW, false };
    struct jam_line_options lo = { first, last, steps, steps + 2 };
    jam_line *line = jam_line_new(&model, spec, &lo);
    if (!line)
        return false;
    /* The insertion's 0s and 1s over sites 0.. of the spec's X. */
    for (size_t i = 0; insert && insert[i]; i++)
        jam_line_put(line, (int64_t)i, insert[i] == '1');
    int64_t tag[2] = { x1, x2 };
    for (uint64_t t = 0; t <= steps; t++) {
        const jam_ring *buf = jam_line_buffer(line);
        int64_t origin = jam_line_origin(line);
        struct jam_observables o;
        jam_observe_segment(&model, buf, (size_t)(tag[0] - origin),
                            (size_t)(tag[1] - tag[0]), &o);
        if (!visit(ctx, t, &o))
            break;
        for (int i = 0; i < 2; i++)
            if (!jam_ring_get(buf, (size_t)(tag[i] + 1 - origin)))
                tag[i]++;
        jam_line_step(line);
    }
    jam_line_destroy(line);
    return true;
}

static bool follow_tags(const struct jam_init_spec *spec, int64_t first, int64_t last,
                        int64_t x1, int64_t x2, uint64_t steps, tag_visit visit,
                        void *ctx)
{
    return follow_tags_into(spec, NULL, first, last, x1, x2, steps, visit, ctx);
}

/* The velocity between the tags at the last step, and the first t from
 * which it stays 1. */
struct half_ctx { double last; uint64_t settled; };

static bool half_visit(void *ctx, uint64_t t, const struct jam_observables *o)
{
    struct half_ctx *h = ctx;
    h->last = jam_observables_velocity(o);
    if (h->last != 1.0)
        h->settled = t + 1;
    return true;
}

/* The velocities of one run, as fractions free / particles. */
enum { MONO_STEPS = 24 };
struct mono_ctx {
    uint64_t free[MONO_STEPS + 1], particles[MONO_STEPS + 1];
    uint64_t steps;
};

static bool mono_visit(void *ctx, uint64_t t, const struct jam_observables *o)
{
    struct mono_ctx *m = ctx;
    m->free[t] = o->free;
    m->particles[t] = o->particles;
    m->steps = t + 1;
    return t < MONO_STEPS;
}

/* free/particles < free'/particles' exactly. */
static bool frac_below(uint64_t f, uint64_t p, uint64_t g, uint64_t q)
{
    return f * q < g * p;
}
/* Prop. var-pr-unb on one run: the first fall is the smallest
 * counterexample; a clear one falls before the velocity first takes its
 * largest value of the run ("up to the moment when it takes its maximal
 * value" excuses a fall after it). */
static void monotone_verdict(struct jam_claim *claims, const char *text, unsigned a, unsigned b,
                             const struct mono_ctx *m)
{
    uint64_t first_max = 0, fall = 0;
    bool fell = false;
    for (uint64_t t = 1; t < m->steps; t++) {
        if (frac_below(m->free[first_max], m->particles[first_max], m->free[t],
                       m->particles[t]))
            first_max = t;
        if (!fell && frac_below(m->free[t], m->particles[t], m->free[t - 1],
                                m->particles[t - 1])) {
            fell = true;
            fall = t - 1;
        }
    }
    if (!fell)
        return;
    bool clear = fall < first_max;
    struct jam_claim *cl = &claims[C_UNB_MONOTONE];
    if (cl->failed && (!clear || cl->clear_found))
        return;
    /* The velocities up to the maximum (or the fall), as fractions. */
    char seq[120] = "";
    size_t at = 0;
    uint64_t last = clear ? first_max : fall + 1;
    for (uint64_t t = 0; t <= last && at < sizeof seq; t++) {
        uint64_t f = m->free[t], p = m->particles[t];
        for (uint64_t g = f; g > 1; g--)
            if (f % g == 0 && p % g == 0) {
                f /= g;
                p /= g;
            }
        at += (size_t)snprintf(seq + at, sizeof seq - at, "%s%llu%s%.0llu", t ? " -> " : "",
                               (unsigned long long)f, p == 1 || f == 0 ? "" : "/",
                               p == 1 || f == 0 ? 0ULL : (unsigned long long)p);
    }
    struct jam_claim_config cfg = { JAM_CONFIG_LINE, "", a, b };
    snprintf(cfg.bits, sizeof cfg.bits, "%s", text);
    refute_config(claims, C_UNB_MONOTONE, clear, &cfg,
                  "%s, tags at %u,%u: velocity %s at t=0..%llu%s",
                text, a, b, seq, (unsigned long long)last,
                clear ? ", falling before its maximum" : "");
}

/* Theorem 1D-unb-half-th on regular configurations of density 1/2, and
 * Proposition var-pr-unb on every small configuration of an empty line and
 * every pair of its particles. */
/* Theorem 1D-unb-half-th on regular inputs of density 1/2 that are not
 * periodic and have to move: a Sturmian background of density 1/2 with
 * a block of the same density written over sites 0.. (a jam and its
 * holes either way round, dense and sparse thirds), two tags either side
 * of it watched until the velocity between them is 1. */
static bool half_moving_claims(struct jam_claim *claims)
{
    static const char *const blocks[] = { "a jam of %zu, then as many holes",
                                          "%zu holes, then a jam as long",
                                          "%zu sites of 110, then as many of 100" };
    static const unsigned lengths[] = { 10, 40 };
    static const char *const backgrounds[] = { "sturmian:rho=0.5", "sturmian:rho=0.5,phase=0.5" };
    uint64_t longest = 0;
    char longest_text[160] = "";
    for (size_t g = 0; g < 2; g++)
        for (size_t b = 0; b < 3; b++)
            for (size_t l = 0; l < 2; l++) {
                char insert[256] = "";
                size_t n = 0, len = lengths[l];
                for (size_t i = 0; i < 2 * len; i++)
                    insert[n++] = b == 0   ? (i < len ? '1' : '0')
                                  : b == 1 ? (i < len ? '0' : '1')
                                           : (i < len ? (i % 3 != 2 ? '1' : '0')
                                                      : (i % 3 == 0 ? '1' : '0'));
                insert[n] = '\0';
                struct jam_init_spec spec;
                jam_init_parse(backgrounds[g], &spec, NULL, 0);
                int64_t x1 = -200, x2 = (int64_t)(2 * len) + 200;
                while (!jam_init_site(&spec, x1))
                    x1++;
                while (!jam_init_site(&spec, x2))
                    x2++;
                struct half_ctx h = { 0 };
                bool followed = follow_tags_into(&spec, insert, x1, x2, x1, x2, 2000, half_visit,
                                                 &h);
                jam_init_finish(&spec);
                if (!followed)
                    return false;
                char text[160], block[64];
                snprintf(block, sizeof block, blocks[b], len);
                snprintf(text, sizeof text, "%s with %s at 0", backgrounds[g], block);
                tried_line(claims, C_UNB_HALF, (size_t)(x2 - x1 + 1));
                if (h.last != 1.0)
                    refute_line(claims, C_UNB_HALF, true, "%s, tags %lld,%lld: velocity %.6f at "
                                "t=2000", text, (long long)x1, (long long)x2, h.last);
                if (h.settled > longest) {
                    longest = h.settled;
                    snprintf(longest_text, sizeof longest_text, "%s", text);
                }
            }
    snprintf(claims[C_UNB_HALF].note, sizeof claims[C_UNB_HALF].note,
             "on 12 inputs that are not periodic and move (Sturmian backgrounds of density 1/2 "
             "with blocks of density 1/2 inserted): velocity 1 between the tags from t = %llu "
             "at the latest (%s)", (unsigned long long)longest, longest_text);
    return true;
}

static bool tagged_claims(struct jam_claim *claims)
{
    static const char *halves[] = {
        "pattern:10", "pattern:1100", "pattern:111000", "pattern:11110000",
        "pattern:1110100100", "pattern:11111111110000000000",
        "sturmian:rho=0.5", "sturmian:rho=0.5,phase=0.5",
    };
    for (size_t i = 0; i < sizeof halves / sizeof halves[0]; i++) {
        struct jam_init_spec spec;
        jam_init_parse(halves[i], &spec, NULL, 0);
        int64_t x1 = 0, x2;
        while (!jam_init_site(&spec, x1))
            x1++;
        x2 = x1 + 400;
        while (!jam_init_site(&spec, x2))
            x2++;
        struct half_ctx h = { 0 };
        bool followed = follow_tags(&spec, x1, x2, x1, x2, 2000, half_visit, &h);
        jam_init_finish(&spec);
        if (!followed)
            return false;
        tried_line(claims, C_UNB_HALF, (size_t)(x2 - x1 + 1));
        if (h.last != 1.0)
            refute_line(claims, C_UNB_HALF, true, "%s, tags %lld,%lld: velocity %.6f at t=2000",
                        halves[i], (long long)x1, (long long)x2, h.last);
    }

    if (!half_moving_claims(claims))
        return false;
    char text[32];
    for (unsigned len = 2; len <= 10; len++)
        for (unsigned bits = 0; bits < 1u << len; bits++) {
            for (unsigned i = 0; i < len; i++)
                text[i] = (bits >> i) & 1 ? '1' : '0';
            text[len] = '\0';
            struct jam_init_spec spec;
            jam_init_parse(text, &spec, NULL, 0);
            for (unsigned a = 0; a < len; a++)
                for (unsigned b = a + 1; b < len; b++) {
                    if (!((bits >> a) & 1) || !((bits >> b) & 1))
                        continue;
                    struct mono_ctx m = { 0 };
                    if (!follow_tags(&spec, 0, len - 1, a, b, 2 * len, mono_visit, &m))
                        return false;
                    tried_line(claims, C_UNB_MONOTONE, len);
                    monotone_verdict(claims, text, a, b, &m);
                }
            jam_init_finish(&spec);
        }
    return true;
}

/* ---- section 6: the passive tracer ---- */

/* Products of two 64-bit numbers, for comparing fractions exactly. */
__extension__ typedef __int128 wide;

struct speed_range {
    int64_t lo_num, hi_num;
    uint64_t lo_den, hi_den;
    bool any;
};

/* Widens r to hold num/den. */
static bool below(int64_t a, uint64_t b, int64_t c, uint64_t d);
static void range_add(struct speed_range *r, int64_t num, uint64_t den)
{
    if (!r->any || below(num, den, r->lo_num, r->lo_den)) {
        r->lo_num = num;
        r->lo_den = den;
    }
    if (!r->any || below(r->hi_num, r->hi_den, num, den)) {
        r->hi_num = num;
        r->hi_den = den;
    }
    r->any = true;
}

static bool below(int64_t a, uint64_t b, int64_t c, uint64_t d)
{
    return (wide)a * (wide)d < (wide)c * (wide)b;
}

/* Theorem tr-th for the tracer started at every site of x. */
static bool tracer_claims_on(struct ctx *c, const jam_ring *x, struct speed_range *range)
{
    size_t n = c->n, m = jam_ring_count(x);
    if (m < 2)
        return true;
    for (size_t y = 0; y < n; y++)
        for (int d = 0; d < 2; d++) {
            enum jam_direction dir = d ? JAM_BACKWARD : JAM_FORWARD;
            int64_t num;
            uint64_t den, mu, lambda;
            enum jam_status st = jam_tracer_speed(&slow, x, y, dir, 64 * (uint64_t)n * n + 4096,
                                                  &num, &den, &mu, &lambda);
            int id = d ? C_TR_BACKWARD : C_TR_FORWARD;
            if (st == JAM_ENOMEM)
                return false;
            if (dir == JAM_FORWARD && 2 * m > n) {
                /* The paper claims only that it depends on X: the speeds of
                 * each m (range[m]) are compared once the size is done. */
                tried(c, C_TR_RANGE);
                if (st != JAM_OK) {
                    refute(c, C_TR_RANGE, x, "tracer at %zu: %s", y, jam_strerror(st));
                    continue;
                }
                range_add(&range[m], num, den);
                if (below(num, den, 1, 1) || below(2, 1, num, den))
                    refute(c, C_TR_RANGE, x, "tracer at %zu: speed %lld/%llu", y, (long long)num,
                           (unsigned long long)den);
                continue;
            }
            tried(c, id);
            /* forward: 1; backward: -(N-m)/m below half, -1 from it on */
            int64_t want_num = dir == JAM_FORWARD ? 1 : -(int64_t)(n - m > m ? n - m : m);
            uint64_t want_den = dir == JAM_FORWARD ? 1 : m;
            if (st != JAM_OK)
                refute(c, id, x, "tracer at %zu: %s", y, jam_strerror(st));
            else if ((wide)num * (wide)want_den != (wide)want_num * (wide)den)
                refute(c, id, x, "tracer at %zu: speed %lld/%llu, the theorem says %lld/%llu",
                       y, (long long)num, (unsigned long long)den, (long long)want_num,
                       (unsigned long long)want_den);
        }
    return true;
}

/* The paper's two N = 8 examples, through the tracer itself. */
static void tracer_examples(struct jam_claim *claims)
{
    struct ctx c = { .claims = claims, .n = 8 };
    jam_ring *x = jam_ring_new(8), *y = jam_ring_new(8);
    static const char *const inits[] = { "01011111", "01111011" };
    int64_t num[2];
    uint64_t den[2], mu, lambda;
    int64_t jumps[3] = { 0 };
    for (int k = 0; k < 2; k++) {
        for (size_t i = 0; i < 8; i++)
            jam_ring_set(x, i, inits[k][i] == '1');
        jam_tracer_speed(&slow, x, 0, JAM_FORWARD, 100000, &num[k], &den[k], &mu, &lambda);
        if (k == 1) {
            /* The jumps of the periodic regime: step past the transient. */
            struct jam_tracer tr = { JAM_FORWARD, 0, 0, 0 };
            for (uint64_t t = 0; t < mu + 3; t++) {
                int64_t before = tr.s;
                jam_tracer_step_ring(&tr, x);
                if (t >= mu)
                    jumps[t - mu] = tr.s - before;
                jam_model_step(&slow, x, y);
                jam_ring_copy(x, y);
            }
        }
    }
    tried(&c, C_TR_EXAMPLES);
    tried(&c, C_TR_EXAMPLES);
    bool jumps_ok = (jumps[0] + jumps[1] + jumps[2] == 5) &&
                    ((jumps[0] == 1) + (jumps[1] == 1) + (jumps[2] == 1) == 1);
    if (num[0] != 1 || den[0] != 1 || num[1] != 5 || den[1] != 3 || !jumps_ok)
        refute_line(claims, C_TR_EXAMPLES, true,
                    "speeds %lld/%llu and %lld/%llu, periodic jumps %lld %lld %lld",
                    (long long)num[0], (unsigned long long)den[0], (long long)num[1],
                    (unsigned long long)den[1], (long long)jumps[0], (long long)jumps[1],
                    (long long)jumps[2]);
    else
        snprintf(claims[C_TR_EXAMPLES].note, sizeof claims[C_TR_EXAMPLES].note,
                 "speeds 1/1 and 5/3, jumps %lld %lld %lld", (long long)jumps[0],
                 (long long)jumps[1], (long long)jumps[2]);
    jam_ring_destroy(x);
    jam_ring_destroy(y);
}

/* Claim tr-th's "depends on X", per (N, m): where the speeds of one N and
 * m differ.  Appends "N,m" to the list it belongs to. */
static void depends_at(struct jam_claim *claims, size_t n, size_t m, const struct speed_range *r,
                       char *yes, char *no, size_t len, unsigned *count)
{
    struct ctx c = { .claims = claims, .n = n };
    tried(&c, C_TR_DEPENDS);
    bool differ = r->lo_num * (wide)r->hi_den != r->hi_num * (wide)r->lo_den;
    char *list = differ ? yes : no;
    size_t at = strlen(list);
    if (at + 8 < len)
        snprintf(list + at, len - at, "%s%zu,%zu", at ? " " : "", n, m);
    count[differ]++;
}

static bool tracer_claims(struct jam_claim *claims, const struct jam_claims_options *opt)
{
    char yes[160] = "", no[160] = "";
    unsigned count[2] = { 0, 0 };
    struct speed_range all = { 0 };
    for (size_t n = 2; n <= opt->tracer_max_n; n++) {
        struct ctx c = { 0 };
        jam_ring *x = jam_ring_new(n);
        struct speed_range *range = calloc(n + 1, sizeof *range);
        bool ok = x && range && ctx_open(&c, claims, n);
        for (uint64_t bits = 0; ok && bits < (uint64_t)1 << n; bits++) {
            jam_ring_words_mut(x)[0] = bits;
            ok = tracer_claims_on(&c, x, range);
        }
        /* m = N: one configuration, nothing to compare. */
        for (size_t m = n / 2 + 1; ok && m < n; m++)
            if (range[m].any)
                depends_at(claims, n, m, &range[m], yes, no, sizeof yes, count);
        for (size_t m = n / 2 + 1; ok && m <= n; m++)
            if (range[m].any) {
                range_add(&all, range[m].lo_num, range[m].lo_den);
                range_add(&all, range[m].hi_num, range[m].hi_den);
            }
        ctx_close(&c);
        jam_ring_destroy(x);
        free(range);
        if (!ok)
            return false;
    }
    if (opt->random) {
        /* Random rings: a few starting sites each, both directions. */
        static const size_t sizes[] = { 1000, 4097 };
        static const double rhos[] = { 0.1, 0.35, 0.5, 0.65, 0.9 };
        char text[64];
        for (size_t s = 0; s < 2; s++) {
            struct ctx c = { 0 };
            jam_ring *x = jam_ring_new(sizes[s]);
            bool ok = x && ctx_open(&c, claims, sizes[s]);
            c.random = true;
            for (size_t r = 0; ok && r < 5; r++) {
                struct jam_init_spec spec;
                snprintf(text, sizeof text, "random:rho=%g,seed=%llu", rhos[r],
                         (unsigned long long)(opt->seed + 100 + s));
                jam_init_parse(text, &spec, NULL, 0);
                jam_init_fill(&spec, x);
                for (int k = 0; k < 3 && ok; k++) {
                    size_t y = (size_t)(jam_splitmix64(opt->seed, r * 3 + (uint64_t)k + 1) %
                                        sizes[s]);
                    for (int d = 0; d < 2; d++) {
                        enum jam_direction dir = d ? JAM_BACKWARD : JAM_FORWARD;
                        size_t m = jam_ring_count(x), n = sizes[s];
                        if (dir == JAM_FORWARD && 2 * m > n)
                            continue;
                        int64_t num;
                        uint64_t den, mu, lambda;
                        enum jam_status st = jam_tracer_speed(&slow, x, y, dir,
                                                              UINT64_C(1) << 32, &num,
                                                              &den, &mu, &lambda);
                        int id = d ? C_TR_BACKWARD : C_TR_FORWARD;
                        int64_t wn = dir == JAM_FORWARD ? 1 : -(int64_t)(n - m > m ? n - m : m);
                        uint64_t wd = dir == JAM_FORWARD ? 1 : m;
                        tried(&c, id);
                        if (st != JAM_OK ||
                            (wide)num * (wide)wd != (wide)wn * (wide)den)
                            refute(&c, id, x, "tracer at %zu: speed %lld/%llu (%s)", y,
                                   (long long)num, (unsigned long long)den,
                                   jam_strerror(st));
                    }
                }
            }
            ctx_close(&c);
            jam_ring_destroy(x);
            if (!ok)
                return false;
        }
    }
    if (all.any)
        snprintf(claims[C_TR_RANGE].note, sizeof claims[C_TR_RANGE].note,
                 "speeds from %lld/%llu to %lld/%llu", (long long)all.lo_num,
                 (unsigned long long)all.lo_den, (long long)all.hi_num,
                 (unsigned long long)all.hi_den);
    struct jam_claim *dep = &claims[C_TR_DEPENDS];
    if (!count[1] && dep->configs)
        refute_line(claims, C_TR_DEPENDS, true, "the speed is one number at every (N, m)");
    else if (dep->configs)
        snprintf(dep->note, sizeof dep->note, "at %u of %u (N,m): %s; not at %s", count[1],
                 count[0] + count[1], yes, no[0] ? no : "none");
    tracer_examples(claims);
    return true;
}

/* ---- section 5: the multi-row road ---- */

static void road_text(const jam_road *r, char *buf, size_t len)
{
    size_t n = jam_road_sites(r), k = jam_road_rows(r), p = 0;
    for (size_t y = 0; y < k && p + n + 2 < len; y++) {
        for (size_t x = 0; x < n; x++)
            buf[p++] = jam_road_get(r, x, y) ? '1' : '0';
        if (y + 1 < k)
            buf[p++] = '/';
    }
    buf[p] = '\0';
}

/* A road's counterexample; clear ones have N >= 3, a particle and a hole,
 * and what the caller adds. */
static void road_refute(struct jam_claim *claims, int id, const jam_road *r, bool clear,
                        const char *what)
{
    size_t n = jam_road_sites(r), k = jam_road_rows(r), m = jam_road_count(r);
    clear = clear && n >= 3 && m >= 1 && m < n * k;
    if (claims[id].failed && (!clear || claims[id].clear_found))
        return;
    struct jam_claim_config cfg = { JAM_CONFIG_ROAD, "", 0, 0 };
    road_text(r, cfg.bits, sizeof cfg.bits);
    refute_config(claims, id, clear, &cfg, "N=%zu K=%zu %s: %s", n, k, cfg.bits, what);
}

static void road_tried(struct jam_claim *claims, int id, size_t n, size_t k)
{
    struct jam_claim *cl = &claims[id];
    struct ctx c = { .claims = claims, .n = n };
    tried(&c, id);
    if (!cl->k_min || k < cl->k_min)
        cl->k_min = k;
    if (k > cl->k_max)
        cl->k_max = k;
}

/* (x, y) -> (N-1-x, K-1-y). */
static void road_mirror(const jam_road *src, jam_road *dst)
{
    size_t n = jam_road_sites(src), k = jam_road_rows(src);
    for (size_t y = 0; y < k; y++)
        for (size_t x = 0; x < n; x++)
            jam_road_set(dst, n - 1 - x, k - 1 - y, jam_road_get(src, x, y));
}

/* Scratch roads of one size. */
struct road_scratch {
    jam_road *a, *b, *c;
    struct jam_road_moves mv;
    bool have_moves;
    jam_road_context *step;
};

static bool scratch_open(struct road_scratch *s, size_t n, size_t k)
{
    s->a = jam_road_new(n, k);
    s->b = jam_road_new(n, k);
    s->c = jam_road_new(n, k);
    s->have_moves = jam_road_moves_init(&s->mv, n, k) == JAM_OK;
    return s->a && s->b && s->c && s->have_moves &&
           jam_road_context_create(n, k, &s->step) == JAM_OK;
}

static void scratch_close(struct road_scratch *s)
{
    jam_road_destroy(s->a);
    jam_road_destroy(s->b);
    jam_road_destroy(s->c);
    if (s->have_moves)
        jam_road_moves_finish(&s->mv);
    jam_road_context_destroy(s->step);
}

/* Whether the mirror duality fails on x under the rules: (T X*)* against
 * M T M X. */
static bool mirror_fails(const struct jam_road_rules *rules, const jam_road *x,
                         struct road_scratch *s)
{
    struct jam_road_rules dual = *rules;
    dual.dual = true;
    jam_road_context_step(s->step, &dual, x, s->a, NULL);
    road_mirror(x, s->b);
    jam_road_context_step(s->step, rules, s->b, s->c, NULL);
    road_mirror(s->c, s->b);
    return !jam_road_equal(s->a, s->b);
}

static void road_from_bits(jam_road *r, uint64_t bits)
{
    size_t n = jam_road_sites(r), k = jam_road_rows(r);
    for (size_t y = 0; y < k; y++)
        for (size_t i = 0; i < n; i++)
            jam_road_set(r, i, y, (bits >> (y * n + i)) & 1);
}

static uint64_t road_bits(const jam_road *r)
{
    size_t n = jam_road_sites(r), k = jam_road_rows(r);
    uint64_t bits = 0;
    for (size_t y = 0; y < k; y++)
        for (size_t i = 0; i < n; i++)
            bits |= (uint64_t)jam_road_get(r, i, y) << (y * n + i);
    return bits;
}

/* Theorem 2D-th's bound on every periodic orbit of the N x K roads under
 * the rules.  Each road is stepped once: its walk ends at a road an earlier
 * walk saw, or closes a new cycle, which is checked then (the first road in
 * bits order that leads to a cycle is the walk that finds it). */
static bool bound_claims(struct jam_claim *claims, int id, const struct jam_road_rules *rules,
                         size_t n, size_t k, struct road_scratch *s)
{
    const uint64_t total = (uint64_t)1 << (n * k);
    uint32_t *seen = calloc(total, sizeof *seen); /* the walk (start + 1) that saw it */
    uint64_t *path = malloc(total * sizeof *path);
    if (!seen || !path) {
        free(seen);
        free(path);
        return false;
    }
    for (uint64_t start = 1; start < total; start++) {
        if (seen[start])
            continue;
        uint64_t y = start;
        size_t len = 0;
        while (!seen[y]) {
            seen[y] = (uint32_t)(start + 1);
            path[len++] = y;
            road_from_bits(s->a, y);
            jam_road_context_step(s->step, rules, s->a, s->b, NULL);
            y = road_bits(s->b);
        }
        for (size_t i = 0; i < len; i++)
            road_tried(claims, id, n, k);
        if (seen[y] != start + 1)
            continue;
        /* A new cycle through y: every step of it within the bound. */
        road_from_bits(s->a, y);
        size_t m = jam_road_count(s->a);
        uint64_t bound_num = n * k - m < m ? n * k - m : m; /* v <= this / m */
        do {
            jam_road_context_step(s->step, rules, s->a, s->b, &s->mv);
            struct jam_road_observables o;
            jam_road_observe(rules, s->a, &s->mv, &o, NULL, NULL);
            if (o.forward > bound_num) {
                char what[96];
                snprintf(what, sizeof what, "v = %llu/%zu in the periodic regime, above the "
                         "bound", (unsigned long long)o.forward, m);
                road_from_bits(s->c, start);
                road_refute(claims, id, s->c, true, what);
                break;
            }
            jam_road_copy(s->a, s->b);
        } while (road_bits(s->a) != y);
    }
    free(seen);
    free(path);
    return true;
}

/* Whether the road of these bits (site (i, y) at bit y N + i) comes first
 * among its turns round the ring: no rule and no claim sees where x = 0 is
 * (a turn commutes with T, and M turns the other way), so one road of each
 * class is enough. */
static bool first_of_turns(uint64_t bits, size_t n, size_t k)
{
    uint64_t row_mask = (n >= 64 ? ~(uint64_t)0 : ((uint64_t)1 << n) - 1);
    for (size_t r = 1; r < n; r++) {
        uint64_t turned = 0;
        for (size_t y = 0; y < k; y++) {
            uint64_t row = (bits >> (y * n)) & row_mask;
            row = ((row >> r) | (row << (n - r))) & row_mask;
            turned |= row << (y * n);
        }
        if (turned < bits)
            return false;
    }
    return true;
}

/* Whether x (X_k, or with `both` alternating row K-1 too) is of period 2
 * under `rules` with velocity 1/(2k+1) (1/(k+1) with both). */
static bool xk_holds(const struct jam_road_rules *rules, jam_road *x, size_t k0, bool both,
                     bool *ok)
{
    size_t n = jam_road_sites(x), k = jam_road_rows(x);
    jam_road *a = jam_road_new(n, k), *b = jam_road_new(n, k);
    struct jam_road_moves mv;
    bool have_moves = jam_road_moves_init(&mv, n, k) == JAM_OK;
    if (!a || !b || !have_moves) {
        jam_road_destroy(a);
        jam_road_destroy(b);
        if (have_moves)
            jam_road_moves_finish(&mv);
        return false;
    }
    jam_road_copy(a, x);
    *ok = true;
    for (int t = 0; t < 2 && *ok; t++) {
        jam_road_step(rules, a, b, &mv);
        struct jam_road_observables o;
        jam_road_observe(rules, a, &mv, &o, NULL, NULL);
        *ok = o.forward * (both ? k0 + 1 : 2 * k0 + 1) == o.particles &&
              o.left == 0 && o.right == 0;
        jam_road_copy(a, b);
    }
    *ok = *ok && jam_road_equal(a, x);
    jam_road_moves_finish(&mv);
    jam_road_destroy(a);
    jam_road_destroy(b);
    return true;
}

static bool road_claims(struct jam_claim *claims)
{
    struct jam_road_rules paper;
    jam_road_rules_defaults(&paper);
    for (size_t cells = 1; cells <= 16; cells++)
        for (size_t k = 1; k <= cells; k++) {
            if (cells % k)
                continue;
            size_t n = cells / k;
            jam_road *x = jam_road_new(n, k);
            struct road_scratch s = { 0 };
            if (!x || !scratch_open(&s, n, k)) {
                jam_road_destroy(x);
                scratch_close(&s);
                return false;
            }
            int mirror = k == 1 ? R_MIRROR1 : k == 2 ? R_MIRROR2 : R_MIRROR3;
            for (uint64_t bits = 0; bits < (uint64_t)1 << cells; bits++) {
                /* The first of its turns is also the first counterexample
                 * of its class, so the smallest one is still found. */
                if (!first_of_turns(bits, n, k))
                    continue;
                for (size_t y = 0; y < k; y++)
                    for (size_t i = 0; i < n; i++)
                        jam_road_set(x, i, y, (bits >> (y * n + i)) & 1);
                size_t m = jam_road_count(x);
                /* Conservation, for every rule the road offers. */
                for (int v = 0; v < 36; v++) {
                    struct jam_road_rules rules = {
                        (enum jam_rows)(v % 3), (enum jam_lane_change)((v / 3) % 3),
                        (v / 9) % 2 == 1, (enum jam_compete)(v / 18) };
                    jam_road_context_step(s.step, &rules, x, s.a, NULL);
                    road_tried(claims, C_RD_CONSERVE, n, k);
                    if (jam_road_count(s.a) != m)
                        road_refute(claims, C_RD_CONSERVE, x, true,
                                    "a particle lost or doubled");
                }
                /* The mirror under each reading.  A clear counterexample of
                 * the far test read as "occupied" fails under all three
                 * boundaries: the rule's fault, not the boundary's. */
                bool fails[R_COUNT];
                for (int r = 0; r < R_COUNT; r++)
                    fails[r] = mirror_fails(&reading_rules[r], x, &s);
                bool everywhere = fails[R_PAPER] && fails[R_WALLS] && fails[R_PERIODIC];
                for (int r = 0; r < R_COUNT; r++) {
                    bool clear = r == R_MOVING || everywhere;
                    const char *what = everywhere && r != R_MOVING
                                           ? "T* and mirrored T differ, under every boundary"
                                           : "T* and mirrored T differ";
                    road_tried(claims, road_id(r, mirror), n, k);
                    if (fails[r])
                        road_refute(claims, road_id(r, mirror), x, clear, what);
                    if (k >= 3 && n >= 3) {
                        /* Without the one- and two-site rings, where x-1
                         * and x+1 coincide. */
                        road_tried(claims, road_id(r, R_MIRROR3N), n, k);
                        if (fails[r])
                            road_refute(claims, road_id(r, R_MIRROR3N), x, clear, what);
                    }
                }
            }
            bool ok = true;
            for (int r = 0; r < R_COUNT && ok; r++)
                ok = bound_claims(claims, road_id(r, R_BOUND), &reading_rules[r], n, k, &s);
            scratch_close(&s);
            jam_road_destroy(x);
            if (!ok)
                return false;
        }

    /* X_k: k full rows under an alternating one, the rest empty. */
    char spec[32];
    for (size_t k0 = 1; k0 <= 4; k0++)
        for (size_t k = k0 + 1; k <= 8; k++)
            for (size_t n = 2; n <= 64; n += 2) {
                snprintf(spec, sizeof spec, "blocked:k=%zu", k0);
                enum jam_status st;
                jam_road *x = jam_road_parse(spec, n, k, &st, NULL, 0);
                bool ok;
                if (!x || !xk_holds(&paper, x, k0, false, &ok)) {
                    jam_road_destroy(x);
                    return false;
                }
                road_tried(claims, C_RD_XK, n, k);
                if (!ok)
                    road_refute(claims, C_RD_XK, x, true, "not period 2 at 1/(2k+1)");
                jam_road_destroy(x);
            }
    return true;
}

/* The remark closing section 5: X_k (and, where it fails, full rows
 * between two alternating rows) under every rule the road offers. */
static bool xk_rule_claims(struct jam_claim *claims)
{
    char spec[32], what[160];
    unsigned xk_fails = 0, periodic_fails = 0;
    for (int v = 0; v < 18; v++) {
        bool variant_fails = false;
        struct jam_road_rules rules = { (enum jam_rows)(v / 6),
                                        (enum jam_lane_change)((v / 2) % 3), false,
                                        (enum jam_compete)(v % 2) };
        for (size_t k0 = 1; k0 <= 3; k0++)
            for (size_t k = k0 + 2; k <= 6; k++)
                for (size_t n = 2; n <= 24; n += 2) {
                    snprintf(spec, sizeof spec, "blocked:k=%zu", k0);
                    enum jam_status st;
                    jam_road *x = jam_road_parse(spec, n, k, &st, NULL, 0);
                    if (!x)
                        return false;
                    for (int both = 0; both < 2; both++) {
                        if (both)
                            for (size_t i = 0; i < n; i++)
                                jam_road_set(x, i, k - 1, jam_road_get(x, i, k0));
                        bool ok;
                        if (!xk_holds(&rules, x, k0, both, &ok)) {
                            jam_road_destroy(x);
                            return false;
                        }
                        int id = both ? C_RD_XK_BOTH : C_RD_XK_RULES;
                        road_tried(claims, id, n, k);
                        snprintf(what, sizeof what, "%s rows, %s, far test %s: not period 2 "
                                 "at 1/(%s)", jam_rows_name(rules.rows),
                                 jam_lane_change_name(rules.lanes),
                                 jam_compete_name(rules.compete), both ? "k+1" : "2k+1");
                        if (!ok)
                            road_refute(claims, id, x, true, what);
                        variant_fails |= !ok && !both;
                    }
                    jam_road_destroy(x);
                }
        xk_fails += variant_fails;
        periodic_fails += variant_fails && rules.rows == JAM_ROWS_PERIODIC;
    }
    snprintf(claims[C_RD_XK_BOTH].note, sizeof claims[C_RD_XK_BOTH].note,
             "the paper's X_k is of period 2 at 1/(2k+1) under %u of the 18 rules; %s%u it "
             "is not under%s; with its full rows between two alternating rows it is under "
             "all 18", 18 - xk_fails, xk_fails == periodic_fails ? "the " : "", xk_fails,
             xk_fails == periodic_fails ? " have periodic rows, where row 0 borders the "
                                          "empty row K-1" : "");
    return true;
}

void jam_claims_options_defaults(struct jam_claims_options *opt)
{
    *opt = (struct jam_claims_options){ .max_n = 16, .tracer_max_n = 14, .seed = 1,
                                        .random = true };
}

const char *jam_claim_verdict(const struct jam_claim *c)
{
    if (!c->configs)
        return "not tried";
    switch (c->kind) {
    case JAM_CLAIM_MATH: return c->failed ? "FAILS" : "holds";
    case JAM_CLAIM_PAPER: return c->failed ? "contradicted" : "confirmed";
    case JAM_CLAIM_MEASURED: return c->failed ? "differs" : "holds";
    }
    return "?";
}

void jam_claim_sizes(const struct jam_claim *c, bool terse, char *buf, size_t len)
{
    int at = snprintf(buf, len, terse ? "%s=%llu..%llu" : "%s = %llu..%llu",
                      c->on_line ? "W" : "N", (unsigned long long)c->n_min,
                      (unsigned long long)c->n_max);
    if (c->on_road && at > 0 && (size_t)at < len)
        at += snprintf(buf + at, len - (size_t)at, terse ? " K=%llu..%llu" : ", K = %llu..%llu",
                       (unsigned long long)c->k_min, (unsigned long long)c->k_max);
    if (c->random_max && at > 0 && (size_t)at < len)
        snprintf(buf + at, len - (size_t)at, terse ? " r<=%llu" : ", random rings up to %llu",
                 (unsigned long long)c->random_max);
}

enum jam_status jam_claims_run(const struct jam_claims_options *opt, struct jam_claim *claims)
{
    if (opt->max_n < 1 || opt->max_n > JAM_CLAIMS_MAX_N || opt->tracer_max_n > opt->max_n)
        return JAM_ERANGE;
    memcpy(claims, templates, sizeof templates);
    for (int i = 0; i < C_COUNT; i++) {
        bool road = i >= C_RD_FIRST;
        claims[i].section = road ? 5 : about[i].section;
        claims[i].statement = road ? road_statement[(i - C_RD_FIRST) % R_CLAIMS]
                                   : about[i].statement;
        claims[i].gallery = road ? "road-xk-2.png" : about[i].gallery;
    }
    if (!exhaustive(claims, opt->max_n))
        return JAM_ENOMEM;
    if (opt->random && !random_rings(claims, opt->seed))
        return JAM_ENOMEM;
    return sturmian_claims(claims) && moving_claims(claims) && tagged_claims(claims) && tracer_claims(claims, opt) &&
                   road_claims(claims) && xk_rule_claims(claims)
               ? JAM_OK
               : JAM_ENOMEM;
}
