/*
 * jamscope core: the deterministic traffic models of M. Blank, "Variational
 * principles in the analysis of traffic flows" (2000), with no I/O.
 *
 * Conventions: sites x = 0..N-1, particles move towards larger x, periodic
 * boundary at N.  A configuration is a jam_ring, bit-packed 64 sites per
 * word, site x in bit x % 64 of word x / 64; bits past N are always zero.
 *
 * Errors come back as enum jam_status; results through out-parameters;
 * constructors return NULL on failure.  The library never prints.
 */
#ifndef JAMSCOPE_H
#define JAMSCOPE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "jamscope_version.h"

#ifdef __cplusplus
extern "C" {
#endif

enum jam_status {
    JAM_OK = 0,
    JAM_EINVAL,  /* malformed or inconsistent input */
    JAM_ERANGE,  /* a number or size outside what is allowed */
    JAM_ENOMEM,  /* an allocation failed */
    JAM_ELIMIT,  /* a search gave up at its step limit */
    JAM_EIO,     /* reading or writing failed */
    JAM_ENOTSUP, /* an optional part this jamscope was built without */
    JAM_ECANCELED /* the caller's progress callback asked to stop */
};

/* A static, human-readable description of a status. */
const char *jam_strerror(enum jam_status status);

/* The library's version, "MAJOR.MINOR.PATCH": at build time the macros
 * JAM_VERSION_MAJOR, _MINOR, _PATCH and JAM_VERSION_STRING say the
 * headers' (jamscope_version.h). */
const char *jam_version(void);

/* ---- rings ------------------------------------------------------------ */

typedef struct jam_ring jam_ring;

/* The largest ring size the library accepts (sites). */
#define JAM_RING_MAX_SITES ((uint64_t)1 << 40)

/* Checks that a ring of n sites is allowed and stores the bytes its words
 * take in *bytes.  JAM_EINVAL for n = 0, JAM_ERANGE above
 * JAM_RING_MAX_SITES. */
enum jam_status jam_ring_bytes(uint64_t n, size_t *bytes);

/* A ring of n >= 1 empty sites into *ring: JAM_OK, JAM_EINVAL for n = 0,
 * JAM_ERANGE above JAM_RING_MAX_SITES, JAM_ENOMEM. */
enum jam_status jam_ring_create(size_t n, jam_ring **ring);
void jam_ring_destroy(jam_ring *ring);

size_t jam_ring_sites(const jam_ring *ring);
size_t jam_ring_word_count(const jam_ring *ring);
/* The packed words; writers must keep the bits past N zero. */
const uint64_t *jam_ring_words(const jam_ring *ring);
uint64_t *jam_ring_words_mut(jam_ring *ring);

bool jam_ring_get(const jam_ring *ring, size_t x);
void jam_ring_set(jam_ring *ring, size_t x, bool occupied);
void jam_ring_clear(jam_ring *ring);
/* Number of occupied sites. */
size_t jam_ring_count(const jam_ring *ring);
/* Particles on sites a..b-1 (a <= b <= N). */
size_t jam_ring_count_range(const jam_ring *ring, size_t a, size_t b);
/* Copies src into dst; both must have the same size. */
void jam_ring_copy(jam_ring *dst, const jam_ring *src);
bool jam_ring_equal(const jam_ring *a, const jam_ring *b);
/* Replaces every site by its complement (X -> X*). */
void jam_ring_complement(jam_ring *ring);
/* The first occupied site at or after x (no wrap), or N if there is none. */
size_t jam_ring_next_set(const jam_ring *ring, size_t x);
/* The last occupied site at or before x (no wrap), or SIZE_MAX if none. */
size_t jam_ring_prev_set(const jam_ring *ring, size_t x);
/* The first empty site at or after x (no wrap), or N if there is none. */
size_t jam_ring_next_clear(const jam_ring *ring, size_t x);
/* A 64-bit hash of size and contents, equal on every machine. */
uint64_t jam_ring_hash(const jam_ring *ring);

/* Copies sites first .. first + N(dst) - 1 of src into dst's sites 0..;
 * they must lie within src (no wrap). */
void jam_ring_copy_range(jam_ring *dst, const jam_ring *src, size_t first);

/* ---- models ----------------------------------------------------------- */

enum jam_rule {
    JAM_RULE_SLOW,   /* section 2, eq. 1D-map: rule 184 */
    JAM_RULE_SPEEDY  /* section 4: move up to the next particle */
};

struct jam_model {
    enum jam_rule rule;
    bool dual;       /* apply T*Y = (T Y*)* instead of T */
};

/* What the rest of jamscope (and a program) may know of a model: one entry
 * of the rule table (model.c; each model's in its own file). */
struct jam_rule_desc {
    const char *name;        /* "slow", "speedy" */
    unsigned radius;         /* sites a step reads each side; 0: unbounded */
    bool whole_gap;          /* a moving particle crosses every empty site ahead */
    bool self_dual;          /* T* = T: the dual is the map itself */
    bool capped;             /* the predicted velocity is min(1, 1/rho - 1), else 1/rho - 1 */
    const char *prediction;  /* that law as text */
    bool tracer_theorem;     /* Theorem tr-th predicts its tracers' speeds (not the dual's) */
    /* What the paper proves of its orbits, which the cycle search and the
     * line's exact start use: nothing (they search and step); a rotation
     * (T^t X (x) = X(x + t): transient 0); or the free-flow regime of
     * Theorem 1D-th (periodic exactly when no two particles, or no two
     * holes, are adjacent; on the line, rule 184's exact solution). */
    enum jam_rule_regime { JAM_REGIME_SEARCH, JAM_REGIME_ROTATION, JAM_REGIME_FREE_FLOW } regime;
    /* Its number as an elementary cellular automaton (Wolfram's), and its
     * dual's; 0 if it is none (a rule of radius above 1, or unbounded). */
    unsigned wolfram, wolfram_dual;
};

/* The entry of `rule`, or NULL if there is none. */
const struct jam_rule_desc *jam_rule_describe(enum jam_rule rule);

/* The model's name as the CLI spells it ("slow", "speedy"); NULL if the
 * rule is unknown. */
const char *jam_rule_name(enum jam_rule rule);
/* Looks a rule up by that name. */
enum jam_status jam_rule_from_name(const char *name, enum jam_rule *rule);

/* Every model a simulation runs, as the CLI's --model and Python's model=
 * name them: the deterministic rules of the table above, the multi-row
 * road (section 5) and the random model (NaSch).  Whatever takes a model
 * by name looks it up here (model.c): a new model is named in one place. */
enum jam_model_kind { JAM_MODEL_SLOW, JAM_MODEL_SPEEDY, JAM_MODEL_ROAD2D, JAM_MODEL_NASCH };
#define JAM_MODEL_KINDS 4
struct jam_model_entry {
    bool has_rule;      /* one of the deterministic 1D rules, `rule` */
    enum jam_rule rule;
    bool road;          /* rows and lane changes */
    bool random;        /* seeded: V, p, p0 */
};
/* The entry of `kind`, or NULL. */
const struct jam_model_entry *jam_model_entry_of(enum jam_model_kind kind);
/* Its name ("slow", "road2d"), or NULL. */
const char *jam_model_kind_name(enum jam_model_kind kind);
/* Looks a model up by that name: JAM_OK or JAM_EINVAL. */
enum jam_status jam_model_kind_from_name(const char *name, enum jam_model_kind *kind);
/* The names for a message: "slow, speedy, road2d or nasch". */
const char *jam_model_kind_list(void);

/* One step of the model: dst = T src (or T* src).  Both rings must have
 * the same size and be distinct. */
void jam_model_step(const struct jam_model *model, const jam_ring *src,
                    jam_ring *dst);

/* The vector instructions of the ring kernels (x86-64; elsewhere always
 * the baseline): the best the processor has, chosen at the first step.
 * jam_isa_limit caps it (for tests and benchmarks that compare the
 * variants; call it while nothing is stepping) and returns the one in use. */
enum jam_isa { JAM_ISA_BASELINE, JAM_ISA_AVX2, JAM_ISA_AVX512 };
enum jam_isa jam_isa_best(void);
enum jam_isa jam_isa_active(void);
enum jam_isa jam_isa_limit(enum jam_isa max);
const char *jam_isa_name(enum jam_isa isa);

/* Steps `ring` forward `steps` times in place (one scratch ring is
 * allocated for it); JAM_ENOMEM if that fails. */
enum jam_status jam_model_advance(const struct jam_model *model, jam_ring *ring,
                                  uint64_t steps);

/* A ring stepped by several threads (stepper.c), each on its share of the
 * words; the threads live as long as the stepper and wait for the next
 * step spinning briefly, then asleep.  Worth it from about 2^20 sites.
 * JAM_ENOMEM if out of memory; with fewer threads than asked if they
 * cannot be made. */
typedef struct jam_stepper jam_stepper;
enum jam_status jam_stepper_create(const struct jam_model *model, unsigned threads,
                                   jam_stepper **stepper);
/* dst = T src (src and dst of one size, not the same ring). */
void jam_stepper_step(jam_stepper *stepper, const jam_ring *src, jam_ring *dst);
unsigned jam_stepper_threads(const jam_stepper *stepper);
void jam_stepper_destroy(jam_stepper *stepper);

/* The configuration after `steps` steps, in place, computed directly in
 * O(N) whatever the number of steps (jump.c: the slow model's exact
 * solution by Nishinari and Takahashi; the speedy model is a rotation).
 * JAM_ENOMEM if its scratch memory (about 48 bytes a site) is not there. */
enum jam_status jam_model_jump(const struct jam_model *model, jam_ring *ring,
                               uint64_t steps);

/* The displacement (sites, always >= 0 along the model's direction of
 * motion: +x for T, -x for the slow dual) of each particle of `ring` in
 * the next step, particles taken in increasing site order.  `disp` holds
 * `count` entries, count = jam_ring_count(ring).  O(N/64 + m). */
void jam_model_displacements(const struct jam_model *model,
                             const jam_ring *ring, uint64_t *disp,
                             size_t count);

/* Marks, in `out` (jam_ring_word_count(ring) words, same layout as the
 * ring), the particles that move in the next step: those whose target site
 * is empty.  Word-parallel. */
void jam_model_moving(const struct jam_model *model, const jam_ring *ring,
                      uint64_t *out);

/* ---- the passive tracer (section 6) ------------------------------------ */

/* Before each flow step the tracer jumps, in its direction, to the nearest
 * particle strictly beyond its position (on a ring the jump is 1..N sites);
 * then the flow steps.  S(t) is the signed sum of the first t jumps and
 * v(t) = S(t)/t.  Each jump is a find-next-set-bit over whole words. */
enum jam_direction { JAM_BACKWARD = -1, JAM_FORWARD = 1 };

struct jam_tracer {
    enum jam_direction dir;
    int64_t y;     /* position at the start of the current step */
    int64_t s;     /* S(t), sites */
    uint64_t t;    /* jumps made */
};

/* The jump from y on a ring of configuration x: the signed distance to the
 * nearest particle strictly beyond y (the full circle when y holds the only
 * particle); 0 when there are no particles.  y is a site 0..N-1. */
int64_t jam_tracer_jump_ring(const jam_ring *x, size_t y, enum jam_direction dir);

/* Makes the jump of the current step on a ring: y moves (mod N), s grows. */
void jam_tracer_step_ring(struct jam_tracer *tracer, const jam_ring *x);

/* A tracer as the CLI's --tracer and Python's tracers= give it:
 * "forward" or "backward", with "@X" its starting site (|X| <= 2^62; 0
 * without).  JAM_OK, or JAM_EINVAL / JAM_ERANGE with why[]. */
enum jam_status jam_tracer_parse(const char *text, enum jam_direction *dir, int64_t *start,
                                 char *why, size_t why_len);

/* The exact asymptotic speed of a tracer started at y0 on the orbit of x0
 * (m >= 2): Brent's method over the joint state (configuration, position)
 * gives the joint transient and period, and the speed is S over one period
 * divided by its length, num/den in lowest terms (num signed). */
enum jam_status jam_tracer_speed(const struct jam_model *model,
                                 const jam_ring *x0, size_t y0,
                                 enum jam_direction dir, uint64_t max_steps,
                                 int64_t *num, uint64_t *den,
                                 uint64_t *transient, uint64_t *period);

struct jam_frame_tracer;

/* ---- frames ----------------------------------------------------------- */

/* One time step as the renderers see it: a borrowed, read-only view, valid
 * until the simulation steps again.  Rows are bit rows of `stride` words,
 * site x of row y in bit x % 64 of word y * stride + x / 64. */
struct jam_frame {
    uint64_t t;                     /* the step */
    const struct jam_model *model;
    size_t sites;                   /* N */
    size_t rows;                    /* K; 1 for a ring */
    size_t stride;                  /* words per row */
    const uint64_t *occupied;
    const uint64_t *moving;         /* particles that move next; may be NULL */
    /* Tracers: the position at the start of step t (site of the frame,
     * which on a window of the line may lie outside it) and the signed
     * jump of step t (0 in the last frame). */
    const struct jam_frame_tracer *tracers;
    size_t tracer_count;
    bool periodic;                  /* a ring: world lines wrap at N */
    const uint64_t *changing;       /* road: particles changing rows next */
    const uint64_t *left, *right;   /* road: ... to y + 1 and to y - 1 */
    /* 1D: each particle's signed displacement in the next step, particles
     * in site order (move_count of them); NULL when not asked for.  The
     * one source of a move that needs sites beyond the frame (the speedy
     * model on a window of the line). */
    const int64_t *moves;
    size_t move_count;
};

struct jam_frame_tracer {
    int64_t y;
    int64_t jump;
};

/* ---- numbers ---------------------------------------------------------- */

/* The one place jamscope reads numbers (parse.c): each reads exactly `len`
 * bytes of `s` and, on failure, writes why into `why` naming the bad
 * character by its position, counted from 1 plus `offset` (where `s` sits
 * in a larger text, such as an init spec).  JAM_EINVAL for bad syntax,
 * JAM_ERANGE for a value out of range. */

/* Decimal digits only: no sign, no spaces, no hex; at most `max`. */
enum jam_status jam_parse_u64(const char *s, size_t len, size_t offset, uint64_t max,
                              uint64_t *out, char *why, size_t why_len);
/* An optional '-' and decimal digits, within [min, max]. */
enum jam_status jam_parse_i64(const char *s, size_t len, size_t offset, int64_t min,
                              int64_t max, int64_t *out, char *why, size_t why_len);
/* "WxH", both sides 1..max. */
enum jam_status jam_parse_size(const char *s, size_t len, uint64_t max, uint64_t *w,
                               uint64_t *h, char *why, size_t why_len);
/* "A:B:STEP": densities A, A + STEP, ... up to B, at most max_count of them. */
enum jam_status jam_parse_density_steps(const char *s, size_t len, size_t max_count,
                                        double *first, double *step, size_t *count, char *why,
                                        size_t why_len);
/* The open road's rates: one rate in (0, 1] (*count = 1, *step = 0), or
 * A:B:STEP as jam_parse_density_steps with A above 0. */
enum jam_status jam_parse_rates(const char *s, size_t len, size_t max_count, double *first,
                                double *step, size_t *count, char *why, size_t why_len);

/* A finite decimal (an optional '-', digits, '.', an exponent) or a
 * fraction P/Q of two of them; never inf or nan. */
enum jam_status jam_parse_real(const char *s, size_t len, size_t offset, double *out,
                               char *why, size_t why_len);
/* A real number within [0, 1]. */
enum jam_status jam_parse_density(const char *s, size_t len, size_t offset, double *out,
                                  char *why, size_t why_len);
/* "A:B", sites A <= B, each within +-2^62. */
enum jam_status jam_parse_site_range(const char *s, size_t len, int64_t *a, int64_t *b,
                                     char *why, size_t why_len);

/* ---- observables ------------------------------------------------------ */

/* What the paper measures on one configuration.  A cluster is a group of
 * more than one consecutive particles (or empty sites), section 2. */
struct jam_observables {
    uint64_t sites;                /* N */
    uint64_t particles;            /* m */
    uint64_t free;                 /* particles that move in the next step */
    uint64_t moves;                /* total displacement of the next step */
    uint64_t clusters;             /* particle clusters (runs of >= 2) */
    uint64_t hole_clusters;        /* clusters of empty sites */
    uint64_t longest_cluster;      /* sites; 0 when there is no cluster */
    uint64_t longest_hole_cluster; /* sites; 0 when there is no cluster */
};

/* Measures `ring` under `model`.  O(N/64 + number of runs). */
void jam_observe(const struct jam_model *model, const jam_ring *ring,
                 struct jam_observables *out);

/* The same measures on sites first .. first + count - 1 of `ring` only,
 * for a window of a larger lattice: moves look at the true neighbours in
 * `ring` (which must exist: first >= 1 and first + count < N), runs are
 * clipped to the segment.  A speedy particle's move needs the next particle
 * ahead: JAM_ELIMIT if it is not in `ring`. */
enum jam_status jam_observe_segment(const struct jam_model *model,
                                    const jam_ring *ring, size_t first,
                                    size_t count, struct jam_observables *out);

/* Average velocity, the paper's definition for each model: moves / m
 * (free particles / m for the slow model); 0 when m = 0. */
double jam_observables_velocity(const struct jam_observables *obs);
/* The same as an exact reduced fraction num/den (0/1 when m = 0). */
void jam_observables_velocity_exact(const struct jam_observables *obs,
                                    uint64_t *num, uint64_t *den);

/* The paper's prediction for the average velocity in the periodic regime
 * as an exact fraction num/den: min(1, N/m - 1) for slow (Theorem 1D-th),
 * N/m - 1 for speedy (Theorem 1D-speedy-th); 0/1 without particles or
 * without empty sites. */
void jam_model_predicted_velocity(const struct jam_model *model, uint64_t n,
                                  uint64_t m, uint64_t *num, uint64_t *den);
/* The same law at a real density rho (the unbounded line): min(1, 1/rho -
 * 1) for slow, 1/rho - 1 for speedy; 0 for rho <= 0 or rho >= 1. */
double jam_model_predicted_velocity_at(const struct jam_model *model, double rho);

/* ---- cycles ----------------------------------------------------------- */

/* Finds the transient (first t with T^(t+p) X = T^t X) and the smallest
 * period p of the orbit of x0 with Brent's method: O(1) states stored,
 * at most about 2 (transient + period) + period steps.  Gives up with
 * JAM_ELIMIT once more than `max_steps` steps would be needed. */
enum jam_status jam_cycle_find(const struct jam_model *model,
                               const jam_ring *x0, uint64_t max_steps,
                               uint64_t *transient, uint64_t *period);

/* ---- the unbounded line (sections 3 and 4) ---------------------------- */

/* A window [first, last] of the infinite line, computed exactly.  The slow
 * rule and its dual have radius 1, so after t steps the window depends only
 * on the initial sites first - t .. last + t: the line keeps that light
 * cone (plus `reach` sites each side) in a ring buffer whose wrap never
 * reaches the window.  A speedy step shifts the configuration one site to
 * the left (see speedy.c), so its buffer holds first .. last + steps, plus
 * `reach` each side and `JAM_LINE_LOOKAHEAD` sites where the next particle
 * ahead of the window is looked for. */
typedef struct jam_line jam_line;
struct jam_init_spec;

#define JAM_LINE_LOOKAHEAD 65536

struct jam_line_options {
    int64_t first, last;  /* the window, sites */
    uint64_t steps;       /* the steps that will be taken */
    uint64_t reach;       /* extra exact sites either side (tagged particles) */
};

/* The sites the line's buffer needs, checked for overflow. */
enum jam_status jam_line_sites(const struct jam_model *model,
                               const struct jam_line_options *options,
                               uint64_t *sites);

/* The line into *line: JAM_OK; JAM_EINVAL if the spec is not defined on
 * the line (jam_init_on_line) or the window is empty; JAM_ERANGE if the
 * buffer would be too large; JAM_ENOMEM. */
enum jam_status jam_line_create(const struct jam_model *model, const struct jam_init_spec *spec,
                                const struct jam_line_options *options, jam_line **line);
void jam_line_destroy(jam_line *line);
/* One step; at most options.steps of them. */
void jam_line_step(jam_line *line);
uint64_t jam_line_time(const jam_line *line);
/* The buffer and the line site its site 0 stands for: buffer site i is
 * line site origin + i, exact for every site the window and the reach
 * cover. */
const jam_ring *jam_line_buffer(const jam_line *line);
int64_t jam_line_origin(const jam_line *line);
/* The buffer sites lo..hi that are exact at the current step. */
void jam_line_exact(const jam_line *line, size_t *lo, size_t *hi);

/* ---- the multi-row road (section 5) ----------------------------------- */

/* An N x K strip: rows y = 0..K-1 of N sites each, periodic in x.  "Left"
 * is y + 1, "right" is y - 1.  Row y is a bit row of `stride` words at
 * word y * stride, laid out as a ring's: one lattice, a ring being a road
 * of one row, and every ring function reads a road's rows
 * (jam_road_row). */
typedef struct jam_road jam_road;

enum jam_rows {
    JAM_ROWS_CLOSED,   /* rows outside 0..K-1 are virtual: full, never move;
                          they count as particles in the (x, y-+2) test */
    JAM_ROWS_PERIODIC, /* row K-1's left neighbour is row 0 */
    JAM_ROWS_WALLS     /* virtual rows full, but no particle of theirs ever
                          competes for a site: the (x, y-+2) test passes */
};

/* The far test of a lane change: a particle at (x, y) moving right to
 * (x, y-1) must not meet one from (x, y-2).  The paper asks for (x, y-2)
 * to hold no particle; "moving" asks only that the particle there does not
 * really move left into (x, y-1) (it does when it is blocked ahead: the
 * other conditions are the same sites).  Both keep targets unique.  Mirror
 * for right first. */
enum jam_compete {
    JAM_COMPETE_OCCUPIED, /* the paper's: (x, y-2) holds no particle */
    JAM_COMPETE_MOVING    /* the particle at (x, y-2) does not move left */
};

enum jam_lane_change {
    JAM_LANE_LEFT_FIRST,  /* the paper's: forward, else left, else right */
    JAM_LANE_RIGHT_FIRST, /* forward, else right, else left */
    JAM_LANE_NONE         /* K independent rings */
};

struct jam_road_rules {
    enum jam_rows rows;
    enum jam_lane_change lanes;
    bool dual;         /* T*Y = (T Y*)* */
    enum jam_compete compete;
};

/* The paper's rules: closed rows, left first, not dual, occupied. */
void jam_road_rules_defaults(struct jam_road_rules *rules);
/* The names the CLI and Python use: "closed", "periodic", "walls";
 * "left-first", "right-first", "none"; "occupied", "moving" (NULL for a
 * value out of range); the parsers return JAM_OK or JAM_EINVAL. */
const char *jam_rows_name(enum jam_rows rows);
const char *jam_lane_change_name(enum jam_lane_change lanes);
const char *jam_compete_name(enum jam_compete compete);
enum jam_status jam_rows_from_name(const char *name, enum jam_rows *rows);
enum jam_status jam_lane_change_from_name(const char *name, enum jam_lane_change *lanes);
enum jam_status jam_compete_from_name(const char *name, enum jam_compete *compete);

/* Checks an N x K road's size; the bytes one road and its share of a step
 * context take. */
enum jam_status jam_road_bytes(uint64_t n, uint64_t k, size_t *bytes);
/* An empty N x K road into *road: JAM_OK, JAM_EINVAL / JAM_ERANGE for a
 * bad size, JAM_ENOMEM. */
enum jam_status jam_road_create(size_t n, size_t k, jam_road **road);
void jam_road_destroy(jam_road *road);
size_t jam_road_sites(const jam_road *road);  /* N */
size_t jam_road_rows(const jam_road *road);   /* K */
size_t jam_road_stride(const jam_road *road); /* words per row */
const uint64_t *jam_road_words(const jam_road *road);
uint64_t *jam_road_words_mut(jam_road *road);
/* Row y as a ring over the road's own words (valid while the road lives;
 * it changes as the road does), NULL past K. */
const jam_ring *jam_road_row(const jam_road *road, size_t y);
bool jam_road_get(const jam_road *road, size_t x, size_t y);
void jam_road_set(jam_road *road, size_t x, size_t y, bool occupied);
size_t jam_road_count(const jam_road *road);
void jam_road_copy(jam_road *dst, const jam_road *src);
bool jam_road_equal(const jam_road *a, const jam_road *b);
void jam_road_complement(jam_road *road);

/* Which particles of a step moved how: K * stride words each, the
 * particles of the source road that move forward, left (to y + 1) and
 * right (to y - 1).  The dual's are its own particles' moves. */
struct jam_road_moves {
    uint64_t *forward, *left, *right;
};

/* The move masks of an N x K road's steps, allocated (and released by
 * jam_road_moves_finish); JAM_OK or JAM_ENOMEM. */
enum jam_status jam_road_moves_init(struct jam_road_moves *moves, size_t n, size_t k);
void jam_road_moves_finish(struct jam_road_moves *moves);

/* What a step needs besides the two roads (the rows it reads, the moves
 * it works out): one context for a loop of steps of N x K roads. */
typedef struct jam_road_context jam_road_context;
enum jam_status jam_road_context_create(size_t n, size_t k, jam_road_context **ctx);
void jam_road_context_destroy(jam_road_context *ctx);

/* One step dst = T src (or T* src) under the rules; src and dst distinct,
 * of one size (the context's).  `moves` may be NULL.  Word-parallel over
 * each row, reading the rows two below and two above. */
void jam_road_context_step(jam_road_context *ctx, const struct jam_road_rules *rules,
                           const jam_road *src, jam_road *dst,
                           const struct jam_road_moves *moves);
/* The step from t with random braking: a particle whose site ahead is
 * empty stays with probability p (it draws jam_random_u16(seed_y, t, x),
 * seed_y = jam_splitmix64(seed, y + 1), and stays if that is below
 * jam_probability_q16(p)); blocked particles change lanes as before.  The
 * dual does not brake. */
void jam_road_context_step_random(jam_road_context *ctx, const struct jam_road_rules *rules,
                                  double p, uint64_t seed, uint64_t t, const jam_road *src,
                                  jam_road *dst, const struct jam_road_moves *moves);
/* The same with a context of its own, made and released for the step. */
void jam_road_step(const struct jam_road_rules *rules, const jam_road *src,
                   jam_road *dst, const struct jam_road_moves *moves);

struct jam_road_observables {
    uint64_t sites;          /* N K */
    uint64_t particles;
    uint64_t forward;        /* particles that move forward next */
    uint64_t left, right;    /* particles that change rows next */
    uint64_t clusters, hole_clusters; /* runs of >= 2 along the rows */
    uint64_t longest_cluster, longest_hole_cluster;
};

/* Measures a road, with the moves its next step makes (as jam_road_step
 * reported them); row_particles and row_forward (K entries each, may be
 * NULL) get each row's particles and forward moves.  Runs are counted
 * along each row (round its ring). */
enum jam_status jam_road_observe(const struct jam_road_rules *rules,
                                 const jam_road *road,
                                 const struct jam_road_moves *moves,
                                 struct jam_road_observables *out,
                                 uint64_t *row_particles, uint64_t *row_forward);

/* Transient and smallest period of the road's orbit (Brent). */
enum jam_status jam_road_cycle_find(const struct jam_road_rules *rules,
                                    const jam_road *x0, uint64_t max_steps,
                                    uint64_t *transient, uint64_t *period);

/* A road from an init spec: rows joined by '/' (row 0 first; N and K from
 * them), blocked:k=K0[+SPEC] (rows 0..K0-1 full, row K0 alternating
 * 0101..., the rows above from SPEC or empty: the X_k of Theorem 2D-th),
 * or any 1D spec applied to every row (row y with seed S + y).  n_given
 * and k_given are 0 when not given.  JAM_OK with the road in *road, or
 * why in why[] (if not NULL). */
enum jam_status jam_road_from_spec(const char *text, uint64_t n_given, uint64_t k_given,
                                   jam_road **road, char *why, size_t why_len);

/* ---- a ring in shares, for threads --------------------------------- */

/* A thread's share of a ring (share.c): the ring's words [first, end) and
 * a halo of the rule's radius in words each side, copied out and stepped
 * alone, exact on its own words for up to JAM_SHARE_STEPS steps, after
 * which the halos must come again from the neighbouring shares (their
 * first and last jam_share_halo words, at the same step): how a ring's
 * run is split across threads (the CLI's two-thread diagram).  JAM_EINVAL
 * where that cannot work (a rule of unbounded radius, N not a multiple of
 * 64, shares narrower than the halo), JAM_ENOMEM. */
#define JAM_SHARE_STEPS 64
typedef struct jam_share jam_share;
enum jam_status jam_share_create(const struct jam_model *model, const jam_ring *ring,
                                 size_t first, size_t end, jam_share **out);
void jam_share_step(jam_share *share);
/* Its own words, the ring's first..end-1, now. */
const uint64_t *jam_share_words(const jam_share *share);
size_t jam_share_halo(const jam_share *share);
/* The halo words: the ring's first-halo..first-1 and end..end+halo-1. */
void jam_share_set_halo(jam_share *share, const uint64_t *left, const uint64_t *right);
/* Its own words into the ring's first..end-1. */
void jam_share_store(const jam_share *share, jam_ring *ring);
void jam_share_destroy(jam_share *share);

/* ---- density sweeps -------------------------------------------------- */

/* One point of a sweep: a ring of N sites with exactly round(rho N)
 * particles placed by random:m=M,seed=S, run to its periodic regime (or
 * `steps` steps when that is not 0), measured there. */
struct jam_sweep_result {
    uint64_t m;
    uint64_t v_num, v_den;        /* the velocity, exact */
    bool periodic;                /* transient and period were found */
    uint64_t transient, period;
    bool tracers;                 /* tracer speeds were measured */
    int64_t fw_num, bw_num;       /* tracer speeds from site 0, exact */
    uint64_t fw_den, bw_den;
};

/* A point's particles on a ring (a road's row) of N sites: round(rho N),
 * within 0..N (NaN: none). */
uint64_t jam_sweep_particles(double rho, size_t n);

enum jam_status jam_sweep_point(const struct jam_model *model, size_t n, double rho,
                                uint64_t seed, uint64_t steps, bool tracers,
                                struct jam_sweep_result *out);

/* One point of a road's sweep: K rows of N sites, each with round(rho N)
 * particles (random:m=M,seed=S, row y seeded S + y), run to its periodic
 * regime (or `steps` steps), the velocity there (forward moves / m).  A
 * regime not found within 16 N K + 1024 steps leaves `periodic` false. */
enum jam_status jam_sweep_road_point(const struct jam_road_rules *rules, size_t n, size_t k,
                                     double rho, uint64_t seed, uint64_t steps,
                                     struct jam_sweep_result *out);

/* ---- random numbers --------------------------------------------------- */

/* SplitMix64 (Steele, Lea and Flood 2014): output k >= 1 of the generator
 * seeded with `seed` is mix(seed + k * 0x9E3779B97F4A7C15).  A pure
 * function of (seed, k), identical on every machine. */
uint64_t jam_splitmix64(uint64_t seed, uint64_t k);

/* ---- initial configurations ------------------------------------------ */

enum jam_init_kind {
    JAM_INIT_LITERAL,    /* "0011011100010": N is its length */
    JAM_INIT_RANDOM_RHO, /* random:rho=R[,seed=S] */
    JAM_INIT_RANDOM_M,   /* random:m=M[,seed=S] (rings only) */
    JAM_INIT_PATTERN,    /* pattern:BITS */
    JAM_INIT_JAM,        /* jam:m=M[,at=X] */
    JAM_INIT_STURMIAN,   /* sturmian:rho=R[,phase=P] */
    JAM_INIT_HALVES      /* halves:left=SPEC,right=SPEC */
};

/* A parsed --init spec.  It owns what it holds (a literal's or pattern's
 * bits, the halves of halves:), which jam_init_finish releases. */
struct jam_init_spec {
    enum jam_init_kind kind;
    const char *bits;  /* literal and pattern */
    size_t bits_len;
    double rho;
    double phase;      /* sturmian, 0 unless given */
    uint64_t m;
    uint64_t seed;     /* 1 unless given */
    int64_t at;        /* jam: first site of the cluster */
    struct jam_init_spec *left, *right; /* halves: x < 0 and x >= 0 */
    char *owned;       /* the spec's own copy of its bits */
};

/* Parses an init spec.  On failure stores a one-line reason naming the
 * bad part in why[why_len] (if why is not NULL); the spec then needs no
 * jam_init_finish. */
enum jam_status jam_init_parse(const char *text, struct jam_init_spec *spec,
                               char *why, size_t why_len);
void jam_init_finish(struct jam_init_spec *spec);

/* The ring size the spec asks for: the literal's length, or `n_given`
 * (0 meaning "not given") for the generators.  Checks that the spec fits
 * that size (m <= N, 0 <= at < N, literal length = N when both are
 * given). */
enum jam_status jam_init_sites(const struct jam_init_spec *spec,
                               uint64_t n_given, uint64_t *n, char *why,
                               size_t why_len);

/* Writes the spec's configuration into `ring` (whose size is the one
 * jam_init_sites gave). */
void jam_init_fill(const struct jam_init_spec *spec, jam_ring *ring);

/* Whether the spec defines a configuration on the whole line Z (all but
 * random:m; a literal stands on sites 0..len-1 of an empty line, a jam on
 * an empty line). */
bool jam_init_on_line(const struct jam_init_spec *spec);

/* Site x of the spec's configuration on the line: a pure function of x. */
bool jam_init_site(const struct jam_init_spec *spec, int64_t x);

/* Writes line sites origin, origin + 1, ... into ring sites 0, 1, .... */
void jam_init_fill_line(const struct jam_init_spec *spec, int64_t origin,
                        jam_ring *ring);

/* The density the spec has on the line (R for random:rho and sturmian,
 * the pattern's share of ones, 0 for a literal or a jam); false for
 * halves, whose two sides differ. */
bool jam_init_line_density(const struct jam_init_spec *spec, double *rho);

/* ---- pattern files ---------------------------------------------------- */

/* A file's text (read by the caller) as the literal spec it stands for, in
 * *spec (malloc'ed, the caller frees it): rows joined by '/' for several.
 * On failure why[] names the line and column of the first bad byte;
 * JAM_EINVAL, JAM_ERANGE (a number or pattern too large), JAM_ENOMEM. */

/* One 0/1 row a line (a road's rows one per line, of equal length);
 * blanks anywhere and lines starting with '#' are ignored. */
enum jam_status jam_pattern_rows(const char *text, size_t len, char **spec, char *why,
                                 size_t why_len);

/* The most cells a pattern file may describe. */
#define JAM_PATTERN_MAX_CELLS ((uint64_t)1 << 31)

struct jam_rle_info {
    uint64_t width, height;  /* the header's x and y */
    int64_t pos_x, pos_y;    /* #CXRLE Pos=X,Y; 0 without */
    char rule[64];           /* the header's rule, "" without */
};

/* Golly's RLE: '#' comment lines (and "#CXRLE Pos=X,Y"), the header
 * "x = W, y = H[, rule = R]", runs of b/. (empty) and o/A (particle) with
 * counts, $ ends a row, ! the pattern.  The spec holds the first
 * `rows_wanted` rows (0: all of them), each W sites wide. */
enum jam_status jam_pattern_rle(const char *text, size_t len, size_t rows_wanted,
                                struct jam_rle_info *info, char **spec, char *why,
                                size_t why_len);

/* ---- random traffic: Nagel-Schreckenberg (nasch.c) -------------------- */

/* Parallel update, every car at once: v = min(v + 1, V); v = min(v, gap
 * to the car ahead); with probability p (p0 for a car whose speed is 0
 * when the step begins, if slow_to_start) v = max(v - 1, 0); x = x + v.
 * Cars start with speed 0 (or min(V, gap), start_moving).  V = 1, p = 0
 * is rule 184, the slow model. */
#define JAM_NASCH_VMAX 20

struct jam_nasch_params {
    unsigned vmax;       /* V, 1..JAM_NASCH_VMAX */
    double p;            /* braking probability */
    bool slow_to_start;  /* a car standing still brakes with p0 instead */
    double p0;
    uint64_t seed;       /* the dynamics' seed, apart from the init's */
    bool start_moving;   /* cars start at min(V, gap) instead of 0: in free flow */
};

/* The textbook's V = 5, p = 0.25; no slow-to-start; seed 1. */
void jam_nasch_params_defaults(struct jam_nasch_params *params);
/* JAM_OK, or JAM_ERANGE (V) / JAM_EINVAL (a probability), why in why[]. */
enum jam_status jam_nasch_check(const struct jam_nasch_params *params, char *why,
                                size_t why_len);

/* The dynamics' generator, counter-based: the number a car at site x
 * draws in the step from t to t + 1 is
 *     u = bits 16 (x mod 4) .. 16 (x mod 4) + 15 of
 *         jam_splitmix64(jam_splitmix64(seed, t + 1), floor(x / 4) + 1),
 * a pure function of (seed, t, x), uniform on 0..65535.  A car brakes iff
 * u < round(65536 p): p is used to the nearest multiple of 2^-16. */
uint32_t jam_random_u16(uint64_t seed, uint64_t t, int64_t x);
/* round(65536 p), 0 for p <= 0 and 65536 for p >= 1. */
uint32_t jam_probability_q16(double p);

/* The literature's stationary average velocity at density rho, where it
 * is known exactly: V = 1 (Schreckenberg, Schadschneider, Nagel and Ito
 * 1995: flow J = (1 - sqrt(1 - 4 (1 - p) rho (1 - rho))) / 2, v = J / rho)
 * and p = 0 (v = min(V, 1/rho - 1)); false otherwise (and for
 * slow-to-start with p0 != p). */
bool jam_nasch_predicted_velocity(const struct jam_nasch_params *params, double rho,
                                  double *v);

/* Whether the parameters make the model rule 184 (V = 1, p = 0 and p0,
 * if given, 0): deterministic, with the slow model's exact results. */
bool jam_nasch_is_rule184(const struct jam_nasch_params *params);

/* The model on a ring of L sites whose site 0 is site `origin` of the line
 * (0 for a ring; a multiple of 64) for the generator.  Stepped from step t
 * to t + 1 by jam_nasch_step(s, t); what the next step does can be asked
 * before it is taken (it is computed once). */
typedef struct jam_nasch jam_nasch;
enum jam_status jam_nasch_create(const struct jam_nasch_params *params, const jam_ring *init,
                                 int64_t origin, jam_nasch **out);
void jam_nasch_destroy(jam_nasch *s);
const struct jam_nasch_params *jam_nasch_params(const jam_nasch *s);
void jam_nasch_step(jam_nasch *s, uint64_t t);
/* The configuration now (valid until the next step) and its cars. */
const jam_ring *jam_nasch_ring(jam_nasch *s);
size_t jam_nasch_cars(const jam_nasch *s);
/* The step from t: its total displacement, how many cars move, its movers
 * (a mask of the current configuration), each car's move in site order. */
uint64_t jam_nasch_next_moves(jam_nasch *s, uint64_t t);
uint64_t jam_nasch_next_movers(jam_nasch *s, uint64_t t);
const uint64_t *jam_nasch_movers(jam_nasch *s, uint64_t t);
void jam_nasch_displacements(jam_nasch *s, uint64_t t, uint64_t *disp, size_t count);
/* Each site's car's speed now (L bytes; 0 where there is no car). */
void jam_nasch_speeds(jam_nasch *s, uint8_t *speed);
/* Each car's speed from speed[site] (N bytes, read at the cars' sites),
 * 0..V (V = 1: 0 or 1, whether it moved); JAM_ERANGE, nothing changed,
 * for one above. */
enum jam_status jam_nasch_set_speeds(jam_nasch *s, const uint8_t *speed);

/* ---- time averages ---------------------------------------------------- */

/* The mean of n samples of a correlated series and its standard error by
 * batch means: the samples cut into `batches` consecutive batches of
 * floor(n / batches) each (the first n mod batches dropped), the error the
 * batch means' standard deviation over sqrt(batches).  With fewer samples
 * than batches, one a batch; the error is NaN below two batches. */
struct jam_mean {
    double mean, se;
    uint64_t batches, batch_size;
};
#define JAM_BATCHES 20
void jam_batch_means(const double *x, size_t n, unsigned batches, struct jam_mean *out);

/* The same, sample by sample, for a run whose length n is known at the
 * start (no samples kept). */
struct jam_batches {
    uint64_t n, skip, size, seen;
    uint64_t batches, done;
    double current, sum, squares;
};
void jam_batches_init(struct jam_batches *b, uint64_t n, unsigned batches);
void jam_batches_add(struct jam_batches *b, double x);
void jam_batches_result(const struct jam_batches *b, struct jam_mean *out);

/* How a random sweep's ring starts: round(rho N) cars at random
 * (random:m=M,seed=S), as evenly spaced as they can be (sturmian at M/N:
 * the homogeneous state), or in one jam from site 0 (jam:m=M). */
enum jam_start { JAM_START_RANDOM, JAM_START_REGULAR, JAM_START_JAM };

/* One point of a random model's sweep: a ring of N sites with round(rho N)
 * cars placed as `start` says, the dynamics seeded with S, run
 * `steps` steps; its velocity and flow averaged over t = warmup..steps
 * (each t's next step), with the run's batch-means error, and (if asked)
 * the mean jump a step after the warmup of a tracer from site 0 each way. */
struct jam_sweep_random {
    uint64_t m;
    double velocity, flow;
    double velocity_se, flow_se;  /* within the run (batch means) */
    bool tracers;
    double tracer_forward, tracer_backward;
};

enum jam_status jam_sweep_random_point(const struct jam_nasch_params *params, size_t n,
                                       double rho, enum jam_start start, uint64_t seed,
                                       uint64_t warmup, uint64_t steps, bool tracers,
                                       struct jam_sweep_random *out);

/* One point of an open road's phase diagram: a road of n sites, empty at
 * t = 0, fed with probability alpha and drained with beta (lattice
 * "open"), its dynamics `model` (the slow model is V = 1, p = 0) seeded
 * with `seed`; the time averages over t = warmup..steps of the current
 * through the middle bond and the density of the middle half (sites n/4
 * .. 3n/4 - 1), with their batch-means standard errors. */
struct jam_sweep_open {
    double current, current_se;
    double bulk_density, bulk_density_se;
};
enum jam_status jam_sweep_open_point(const struct jam_nasch_params *model, size_t n,
                                     double alpha, double beta, uint64_t seed, uint64_t warmup,
                                     uint64_t steps, struct jam_sweep_open *out);
/* Over one (alpha, beta)'s `seeds` points: the mean of each average and
 * its standard error over the seeds (with one seed, the run's). */
void jam_sweep_open_mean(const struct jam_sweep_open *points, size_t seeds,
                         struct jam_sweep_open *out);

/* A random sweep's line at one density: over its `seeds` points (seeds
 * 1..seeds), the mean of each point's time average and its standard
 * error (over the seeds; with one seed, the run's batch-means error);
 * the tracers' only if every point has them (else NaN, tracers false). */
struct jam_sweep_mean {
    double velocity, velocity_se, flow, flow_se;
    bool tracers;
    double forward, forward_se, backward, backward_se;
};
void jam_sweep_random_mean(const struct jam_sweep_random *points, size_t seeds,
                           struct jam_sweep_mean *out);

/* ---- a sweep's grid, run on threads ---------------------------------- */

/* A density sweep as `jamscope sweep` runs it: for each variant (a road's
 * K and lane-change rule, K-major; one for the other models), each
 * density and each seed 1..seeds, one point (jam_sweep_point,
 * jam_sweep_road_point or jam_sweep_random_point).  Point i is numbered
 * variant-major, then density, then seed; its results do not depend on
 * the number of threads. */
#define JAM_SWEEP_VARIANTS 16
enum jam_sweep_kind { JAM_SWEEP_RING, JAM_SWEEP_ROAD, JAM_SWEEP_RANDOM, JAM_SWEEP_OPEN };
struct jam_sweep_config {
    enum jam_sweep_kind kind;
    struct jam_model model;          /* a ring's rule and dual */
    struct jam_road_rules rules;     /* a road's rows, dual and compete */
    size_t ks[JAM_SWEEP_VARIANTS], k_count;
    enum jam_lane_change lanes[JAM_SWEEP_VARIANTS];
    size_t lane_count;
    struct jam_nasch_params nasch;   /* the random model's, and: */
    uint64_t warmup;                 /* averages over t = warmup..steps */
    enum jam_start start;
    size_t n;                        /* sites a ring (a road's row) */
    const double *rhos;              /* the densities, copied by create */
    size_t rho_count;
    uint64_t seeds;                  /* seeds 1..seeds (from seed_first on) */
    uint64_t seed_first;             /* the first seed; 0: 1 */
    uint64_t steps;                  /* 0: to the periodic regime (not random) */
    bool tracers;
    /* JAM_SWEEP_OPEN: the (alpha, beta) grid, alpha-major, in place of the
     * densities (copied by create); the dynamics are `nasch`'s. */
    const double *alphas, *betas;
    size_t alpha_count, beta_count;
};
/* The slow model, K = 1 and left-first, one seed, nothing else set. */
void jam_sweep_config_defaults(struct jam_sweep_config *cfg);

/* How a long run is driven.  `progress`, if set, is called on the calling
 * thread about every 20 ms and once at the end with the points done so
 * far; returning true stops the run (JAM_ECANCELED: the points under way
 * finish on their own threads, and jam_sweep_destroy may be called at
 * once).  threads 0: every core. */
struct jam_run_options {
    unsigned threads;
    bool (*progress)(void *ctx, uint64_t done, uint64_t total);
    void *ctx;
};
void jam_run_options_defaults(struct jam_run_options *opt);

/* Point i of a grid as jam_sweep numbers it, without making the sweep:
 * its density, seed, K and lane-change rule. */
struct jam_sweep_index {
    double rho;                      /* JAM_SWEEP_OPEN: 0, and alpha, beta */
    double alpha, beta;
    uint64_t seed;
    size_t k;
    enum jam_lane_change lanes;
};
size_t jam_sweep_config_points(const struct jam_sweep_config *cfg);
void jam_sweep_config_point(const struct jam_sweep_config *cfg, size_t i,
                            struct jam_sweep_index *out);

typedef struct jam_sweep jam_sweep;
/* JAM_OK; JAM_EINVAL / JAM_ERANGE for a grid that cannot be (no density,
 * one outside [0, 1], N or seeds 0, a random sweep without steps or with
 * warmup > steps, more than JAM_SWEEP_VARIANTS K or rules); JAM_ENOMEM. */
enum jam_status jam_sweep_create(const struct jam_sweep_config *cfg, jam_sweep **out);
void jam_sweep_destroy(jam_sweep *sw);
/* The points, and point i's density, seed, K and lane-change rule. */
size_t jam_sweep_points(const jam_sweep *sw);
double jam_sweep_rho(const jam_sweep *sw, size_t i);
uint64_t jam_sweep_seed(const jam_sweep *sw, size_t i);
size_t jam_sweep_k(const jam_sweep *sw, size_t i);
enum jam_lane_change jam_sweep_lanes(const jam_sweep *sw, size_t i);
/* JAM_SWEEP_OPEN: point i's alpha and beta. */
double jam_sweep_alpha(const jam_sweep *sw, size_t i);
double jam_sweep_beta(const jam_sweep *sw, size_t i);
/* Leaves point i out of the run (another shard's, or one resumed). */
void jam_sweep_skip(jam_sweep *sw, size_t i);
/* Calls done(ctx, i) for each point as it is computed, on a worker thread,
 * one call at a time (for writing it down at once). */
void jam_sweep_on_point(jam_sweep *sw, void (*done)(void *ctx, size_t point), void *ctx);
/* Runs every point not skipped: JAM_OK, JAM_ENOMEM, JAM_ECANCELED.  A
 * point whose regime was not found is not a failure (periodic false). */
enum jam_status jam_sweep_run(jam_sweep *sw, const struct jam_run_options *opt);
/* Point i's result once computed (NULL before, or of the other kind). */
const struct jam_sweep_result *jam_sweep_result(const jam_sweep *sw, size_t i);
const struct jam_sweep_random *jam_sweep_random_result(const jam_sweep *sw, size_t i);
const struct jam_sweep_open *jam_sweep_open_result(const jam_sweep *sw, size_t i);

/* ---- simulations ------------------------------------------------------ */

/* One simulation as an object (sim.c): a ring of the slow or speedy model
 * (or its dual), a window of the unbounded line, or the multi-row road,
 * with its tracers and tagged particles.  It steps, jumps ahead where the
 * jump is exact, and hands out frames and observables. */
typedef struct jam_sim jam_sim;

#define JAM_SIM_TRACERS 8

/* The lattices by name, from the simulation's table: whether `name` is
 * one ("ring", "line", "open"), and their names for a message ("ring,
 * line or open", at most `size` bytes with its NUL). */
bool jam_sim_lattice_known(const char *name);
/* The lattice a simulation runs on, by that name. */
const char *jam_sim_lattice_name(const jam_sim *sim);
void jam_sim_lattice_list(char *buf, size_t size);

/* The open road's bottlenecks and on-ramps (at most JAM_OPEN_ZONES of each):
 * a zone is sites first..last where cars go by their own speed limit
 * (vmax 0: the road's) and braking probability (has_p false: the road's)
 * -- a car takes the rules of the site it stands on at the start of the
 * step; a ramp at site x (1 <= x < N) puts a car, at speed 0, on site x
 * after the step if no car stands there, with probability `rate` (its
 * draw: site -2 - k for ramp k). */
#define JAM_OPEN_ZONES 8
struct jam_open_zone {
    uint64_t first, last;
    unsigned vmax;
    bool has_p;
    double p;
};
struct jam_open_ramp {
    uint64_t site;
    double rate;
};

struct jam_sim_config {
    const char *model;     /* "slow" (default), "speedy", "road2d", "nasch" */
    const char *lattice;   /* "ring" (default), "line" or "open" */
    uint64_t n;            /* sites; 0: from the literal init */
    uint64_t k;            /* rows: 1 for the 1D models; road2d: 0 from the literal */
    const char *init;      /* any init spec (copied) */
    bool dual;             /* T*Y = (T Y*)* */
    int64_t window_first, window_last; /* the line's window, sites */
    uint64_t horizon;      /* the line: the steps that will be taken */
    uint64_t start;        /* a ring: begin at this step, computed at once */
    enum jam_rows rows;    /* road2d */
    enum jam_lane_change lane_change;
    size_t tracers;        /* passive tracers, at most JAM_SIM_TRACERS */
    enum jam_direction tracer_dir[JAM_SIM_TRACERS];
    int64_t tracer_start[JAM_SIM_TRACERS];
    bool tagged;           /* the line, slow model: two particles followed */
    int64_t tags[2];       /* their sites at t = 0, tags[0] < tags[1] */
    unsigned threads;      /* 1: one thread; 0 or 2: two for rings of 2^20 sites and more */
    struct jam_nasch_params nasch; /* model "nasch": V, p, p0 and the dynamics' seed */
    double road_p;         /* road2d: braking probability, seeded by nasch.seed (0: none) */
    enum jam_compete compete; /* road2d: the lane change's far test */
    double alpha, beta;    /* the open road: entry and exit probabilities, (0, 1] */
    /* road2d on the open road: each row's own (k of each, copied), or NULL
     * for alpha and beta in every row */
    const double *row_alpha, *row_beta;
    size_t row_alpha_count, row_beta_count;
    struct jam_open_zone zones[JAM_OPEN_ZONES]; /* the open road's, zone_count of them */
    size_t zone_count;
    struct jam_open_ramp ramps[JAM_OPEN_ZONES];
    size_t ramp_count;
};

/* This machine's physical memory in bytes (0 if the system does not say):
 * what a simulation or an array may take, checked before allocating. */
uint64_t jam_physical_memory(void);

/* Defaults: slow, ring, K = 1, closed rows, left first, no tracers;
 * nasch's jam_nasch_params_defaults. */
void jam_sim_config_defaults(struct jam_sim_config *cfg);
/* What a simulation of `cfg` is called (sim_label.c): the model's label
 * ("slow (dual)", "nasch V=5 p=0.25 p0=0.5", a braking road's "road2d
 * p=0.1"; with the seed of a random one unless `brief`), as PNG metadata
 * and animation captions say it; and the title of a figure of `sim`
 * (made from cfg): its label, N, m and rho, the line's window, the road's
 * K, the open road's rates, zones and ramps. */
void jam_sim_label(const struct jam_sim_config *cfg, bool brief, char *buf, size_t len);
void jam_sim_title(const struct jam_sim_config *cfg, const jam_sim *sim, char *buf, size_t len);

/* The sites a window of the line will hold for `cfg` (the window, its
 * light cone over the horizon, room for tracers and tagged particles):
 * JAM_OK, JAM_EINVAL (a bad model), JAM_ERANGE (too large).  For checking
 * memory before jam_sim_create. */
enum jam_status jam_sim_line_sites(const struct jam_sim_config *cfg, uint64_t *sites);

/* Why a simulation could not be made: the config field at fault ("init",
 * "n", "k", "window", "tracers", "tags", "start", "model", "lattice";
 * "" for none) and a one-line reason. */
struct jam_sim_error {
    const char *field;
    char why[256];
};

/* Makes a simulation from `cfg` into *sim: JAM_OK, or JAM_EINVAL /
 * JAM_ERANGE for a bad config, JAM_ENOMEM (then *sim is NULL). */
enum jam_status jam_sim_create(const struct jam_sim_config *cfg, jam_sim **sim);
/* The same, saying why in *err (which may be NULL). */
enum jam_status jam_sim_create_why(const struct jam_sim_config *cfg, jam_sim **sim,
                                   struct jam_sim_error *err);
void jam_sim_destroy(jam_sim *sim);

/* Steps `steps` times (a ring without tracers jumps there exactly, in
 * O(N)).  JAM_ERANGE past the line's horizon, JAM_ELIMIT when a tracer or
 * the speedy model needs sites the line does not hold (jam_sim_error says
 * which), JAM_ENOMEM. */
enum jam_status jam_sim_step(jam_sim *sim, uint64_t steps);
/* 1: step in this thread; 0 or 2: two threads for rings of 2^20 sites and
 * more (for callers with no other thread at work). */
void jam_sim_set_threads(jam_sim *sim, unsigned threads);

uint64_t jam_sim_time(const jam_sim *sim);      /* the current step */
size_t jam_sim_sites(const jam_sim *sim);       /* N (the window's width on the line) */
size_t jam_sim_rows(const jam_sim *sim);        /* K; 1 for the 1D models */
/* Site x (0..N-1; on the line, window site first + x) of row y: 0 or 1,
 * -1 outside. */
int jam_sim_site(const jam_sim *sim, size_t x, size_t y);
size_t jam_sim_particles(const jam_sim *sim);   /* m */
const char *jam_sim_model_name(const jam_sim *sim); /* its jam_model_kind_name */
bool jam_sim_is_road(const jam_sim *sim);
bool jam_sim_is_line(const jam_sim *sim);
const struct jam_model *jam_sim_model(const jam_sim *sim);
const struct jam_road_rules *jam_sim_road_rules(const jam_sim *sim);
/* The configuration shown (the 1D models: the ring, or the window), and
 * the road; NULL for the other kind.  Valid until the next step. */
const jam_ring *jam_sim_ring(const jam_sim *sim);
/* Whether a simulation can be run in shares: a ring of a multiple of 64
 * sites without tracers, of a rule with a bounded radius. */
bool jam_sim_splits(const jam_sim *sim);
/* A run of `steps` steps done elsewhere (by shares of a simulation that
 * splits): the simulation takes the configuration it ended in, `ring`
 * (T^steps of the current one: not checked), and its time.  JAM_EINVAL if
 * it does not split or the sizes differ. */
enum jam_status jam_sim_jump_to(jam_sim *sim, uint64_t steps, const jam_ring *ring);
const jam_road *jam_sim_road(const jam_sim *sim);
/* The random model's parameters (NULL for the deterministic ones), and
 * each shown site's car's speed (N bytes, 0 where there is no car;
 * JAM_EINVAL for the deterministic models). */
const struct jam_nasch_params *jam_sim_nasch(const jam_sim *sim);
enum jam_status jam_sim_speeds(jam_sim *sim, uint8_t *speed);
/* The random model on a ring or an open road: each car's speed from
 * speed[x] (N bytes; a speed at an empty site must be 0), 0..V; the run
 * goes on from these speeds.  JAM_EINVAL elsewhere or for a speed at an
 * empty site, JAM_ERANGE for one above V; nothing changes then. */
enum jam_status jam_sim_set_speeds(jam_sim *sim, const uint8_t *speed);
/* The last step's, frame's or observation's failure: the config field it
 * concerns ("tracers", "model", "horizon") and why, in one line. */
const struct jam_sim_error *jam_sim_error(const jam_sim *sim);

/* The particles that move in the next step (forward, for the road), in
 * the layout of the ring or road; valid until the next step. */
const uint64_t *jam_sim_moving(jam_sim *sim);
/* The road's next step's moves (NULL for the 1D models). */
const struct jam_road_moves *jam_sim_road_moves(jam_sim *sim);

/* The current step as a frame, valid until the next step.  Flags: the
 * moving mask (JAM_FRAME_MOVING), each particle's move (JAM_FRAME_MOVES),
 * and the last frame of a run, whose tracers jump nowhere
 * (JAM_FRAME_LAST).  JAM_ELIMIT if a tracer's jump is
 * not in the computed part of the line. */
#define JAM_FRAME_MOVING 1u
#define JAM_FRAME_LAST 2u
#define JAM_FRAME_MOVES 4u   /* each particle's displacement (1D models) */
enum jam_status jam_sim_frame(jam_sim *sim, unsigned flags, struct jam_frame *frame);

/* The observables of the configuration shown (1D models), and of the road
 * (with each row's particles and forward moves, K entries, may be NULL). */
enum jam_status jam_sim_observe(jam_sim *sim, struct jam_observables *obs);
enum jam_status jam_sim_observe_road(jam_sim *sim, struct jam_road_observables *obs,
                                     uint64_t *row_particles, uint64_t *row_forward);
/* The total displacement of the next step (of the window, on the line;
 * forward moves on the road): the observables' `moves`, cheaply for the
 * random model's ring (no runs counted). */
enum jam_status jam_sim_next_moves(jam_sim *sim, uint64_t *moves);
/* The tagged particles' sites now and (if `between` is not NULL) the
 * observables of the sites between them (Proposition var-pr-unb). */
enum jam_status jam_sim_tags(jam_sim *sim, int64_t tags[2], struct jam_observables *between);
/* The exact summary of the orbit from the current step (rings and the
 * road): the transient (first t with T^t X periodic) and smallest period,
 * the velocity at the start of the periodic regime, and the paper's
 * prediction (Theorems 1D-th and 1D-speedy-th; for the road Theorem
 * 2D-th's bound min(1, 1/rho - 1)), all exact fractions. */
struct jam_sim_summary {
    uint64_t transient, period;
    uint64_t velocity_num, velocity_den;
    uint64_t predicted_num, predicted_den;
};
/* JAM_OK; JAM_ELIMIT past `max_steps` steps of search (0: 16 N K + 1024);
 * JAM_EINVAL on the line (no period); JAM_ENOMEM. */
enum jam_status jam_sim_summary(jam_sim *sim, uint64_t max_steps, struct jam_sim_summary *out);
size_t jam_sim_tracer_count(const jam_sim *sim);
/* Tracer i: its position (ring sites, or line sites), S(t) and jumps. */
const struct jam_tracer *jam_sim_tracer(const jam_sim *sim, size_t i);

/* The open road (lattice "open", sim_open.c): a segment of N sites fed at
 * site 0 and drained past site N - 1, the slow model (V = 1, p = 0) or
 * NaSch inside, every decision of a step read from the configuration at
 * its start (parallel update, as on the ring).  Each step:
 *   - a car enters site 0 if it is empty, with probability alpha; it
 *     starts with speed V (it moves from the next step on);
 *   - every car takes its NaSch step (the slow model: moves iff the site
 *     ahead is empty); the first car sees no car ahead, and if its move
 *     would pass the end it leaves with probability beta, else it stops on
 *     site N - 1;
 * (struct jam_open_zone and jam_open_ramp add bottlenecks and on-ramps;
 * `entered` counts a ramp's cars too);
 * the draws are jam_random_u16(seed, t, x): site -1 for the entry, site N
 * for the exit, a car's own site for its braking, so a run is the same
 * whatever the threads.  alpha = beta = 1 with the slow model is exact
 * (no randomness).  The next step's flow: */
struct jam_open_flow {
    uint64_t entered;   /* 0 or 1: the car entering site 0 */
    uint64_t left;      /* 0 or 1: the car leaving past site N - 1 */
    uint64_t middle;    /* cars crossing the bond from site N/2 - 1 to N/2 */
    uint64_t ramped;    /* of the entered, those from on-ramps */
};
/* JAM_OK, or JAM_EINVAL for a lattice that is not open. */
enum jam_status jam_sim_open_flow(jam_sim *sim, struct jam_open_flow *out);
/* The open road the sweeps and figures measure: n sites from empty, no
 * zones or ramps, `model` inside (its seed replaced by `seed`), one
 * thread.  As jam_sim_create. */
enum jam_status jam_sim_open_create(const struct jam_nasch_params *model, size_t n,
                                    double alpha, double beta, uint64_t seed, jam_sim **sim);
/* What a viewer marks on the road: the open road's bottlenecks (sites
 * first..last) and on-ramps (first = last, the ramp's site), zones first,
 * in the order given.  Writes at most `cap` into out and returns how many
 * there are (0 on a lattice without). */
enum jam_mark_kind { JAM_MARK_ZONE, JAM_MARK_RAMP };
struct jam_sim_mark {
    enum jam_mark_kind kind;
    uint64_t first, last;
};
#define JAM_SIM_MARKS (2 * JAM_OPEN_ZONES)
size_t jam_sim_marks(const jam_sim *sim, struct jam_sim_mark *out, size_t cap);
/* The open road's exact stationary current where the literature has it:
 * V = 1 (any p, no slow-to-start) is the exclusion process with parallel
 * update, hop probability q = 1 - p, entry alpha and exit beta q (the
 * leaving car brakes too), solved by Evans, Rajewsky and Speer (1999) and
 * de Gier and Nienhuis (1999): with p_c = 1 - sqrt(1 - q), the current is
 * p_c / 2 when alpha, beta q >= p_c (maximal current), else
 * a (q - a) / (q - a^2) for a = min(alpha, beta q) (low density when
 * alpha is the smaller, high density when the exit is).  False (and *j
 * unset) elsewhere. */
bool jam_open_predicted_current(const struct jam_nasch_params *model, double alpha, double beta,
                                double *j);

/* Tracer i's speed, and the paper's prediction where it makes one. */
struct jam_tracer_summary {
    bool exact;               /* the joint orbit of tracer and flow was searched (a
                               * deterministic ring), from the current step */
    bool have;                /* a speed: the exact one found, or else S(t)/t so far */
    uint64_t transient, period; /* the joint orbit's, when exact and have */
    int64_t speed_num;        /* the speed, reduced; den 1 without one */
    uint64_t speed_den;
    bool predicted;           /* Theorem tr-th (the slow model on a ring, not the
                               * dual): forward 1 if rho <= 1/2, backward
                               * -max(1, N/m - 1) */
    int64_t predicted_num;
    uint64_t predicted_den;
};
/* JAM_OK (have may still be false: no period within max_steps, 0 for
 * jam_sim_summary's default, or no step taken yet), JAM_EINVAL (no
 * tracer i), JAM_ENOMEM. */
enum jam_status jam_sim_tracer_summary(jam_sim *sim, size_t i, uint64_t max_steps,
                                       struct jam_tracer_summary *out);

#ifdef __cplusplus
}
#endif

#endif
