/*
 * What sim.c shares with the lattices' files (sim_ring.c, sim_line.c,
 * sim_road.c, sim_open.c): the simulation object, and the table entry each lattice
 * fills.  sim.c holds what every lattice does alike (the configuration's
 * checks, the tracers, the 1D frame, the step loop) and never asks which
 * lattice it has; a lattice's own state lives in its file, behind `own`.
 *
 * A new lattice is one file defining a `const struct sim_lattice`, its
 * line in sim.c's table, and its tests.
 */
#ifndef JAMSCOPE_SIM_INTERNAL_H
#define JAMSCOPE_SIM_INTERNAL_H

#include "jamscope.h"
#include "jamscope_private.h"

struct sim_lattice {
    const char *name;   /* the configuration's lattice: "ring", "line", "open" */
    bool rows;          /* for the models with rows (road2d) */
    bool periodic;      /* its frames wrap */
    bool zones;         /* takes bottlenecks and on-ramps (the open road) */
    /* Checks what the configuration asks of this lattice and builds it:
     * n, k, own; the 1D lattices parse the init spec first
     * (jam_sim_parse_init).  On failure sim is destroyed by the caller. */
    enum jam_status (*open)(jam_sim *sim, const struct jam_sim_config *cfg,
                            struct jam_sim_error *err);
    void (*close)(jam_sim *sim);
    /* One step of everything (the tracers first, then the flow). */
    enum jam_status (*step)(jam_sim *sim);
    /* The shown sites as a ring (NULL: the lattice has rows). */
    const jam_ring *(*ring)(const jam_sim *sim);
    int (*site)(const jam_sim *sim, size_t x, size_t y);
    size_t (*particles)(const jam_sim *sim);
    const uint64_t *(*moving)(jam_sim *sim);
    enum jam_status (*observe)(jam_sim *sim, struct jam_observables *obs);
    enum jam_status (*next_moves)(jam_sim *sim, uint64_t *moves);
    enum jam_status (*frame)(jam_sim *sim, unsigned flags, struct jam_frame *frame);
    enum jam_status (*summary)(jam_sim *sim, uint64_t limit, struct jam_sim_summary *out);
    /* The random model's speeds of the shown sites (NULL: no speeds), and
     * setting them (NULL: not settable; speeds at empty sites are 0). */
    enum jam_status (*speeds)(jam_sim *sim, uint8_t *speed);
    enum jam_status (*set_speeds)(jam_sim *sim, const uint8_t *speed);
    /* A tracer's jump this step and where it is shown (1D lattices). */
    enum jam_status (*tracer_jump)(jam_sim *sim, const struct jam_tracer *tr, int64_t *jump,
                                   int64_t *shown);
    /* Each shown particle's signed move in the next step into
     * sim->signed_moves (jam_sim_signed_moves does the work). */
    enum jam_status (*moves)(jam_sim *sim, size_t *count);
    /* Optional: tracer i's exact speed from the current step and the
     * paper's prediction (out->exact set), into a zeroed summary. */
    enum jam_status (*tracer_exact)(jam_sim *sim, size_t i, uint64_t limit,
                                    struct jam_tracer_summary *out);
    /* Optional: the next step's flow through an open road's ends and
     * middle (jam_sim_open_flow). */
    enum jam_status (*flow)(jam_sim *sim, struct jam_open_flow *out);
    /* Optional: the marks a viewer draws (jam_sim_marks). */
    size_t (*marks)(const jam_sim *sim, struct jam_sim_mark *out, size_t cap);
    /* Optional: more than one step at once, exactly (*done false: step). */
    enum jam_status (*advance)(jam_sim *sim, uint64_t steps, bool *done);
    void (*set_threads)(jam_sim *sim, unsigned threads);
    bool (*splits)(const jam_sim *sim);
    enum jam_status (*jump_to)(jam_sim *sim, uint64_t steps, const jam_ring *ring);
};

extern const struct sim_lattice jam_sim_ring_lattice, jam_sim_line_lattice, jam_sim_road_lattice,
    jam_sim_open_lattice, jam_sim_open_road_lattice;

struct jam_sim {
    const struct sim_lattice *lattice;
    void *own;                    /* the lattice's own state */
    struct jam_model model;
    struct jam_road_rules rules;
    double road_p;                /* road: braking probability; 0: deterministic */
    char *init_text;              /* ours: the spec points into it */
    struct jam_init_spec init;
    bool parsed;
    size_t n, k;                  /* sites shown, rows */
    uint64_t start, t;            /* the first step, steps taken since */
    jam_nasch *nasch;             /* the random model: its ring, or the line's buffer */
    bool random;                  /* the model is the random one (nasch) */
    struct jam_nasch_params params; /* its parameters, as configured */
    uint64_t *moving;             /* the shown sites' moving (road: changing) mask */
    size_t tracers;
    struct jam_tracer tracer[JAM_SIM_TRACERS];
    struct jam_frame_tracer frame_tracer[JAM_SIM_TRACERS];
    struct jam_frame_tracer last_tracer[JAM_SIM_TRACERS];
    bool jumps_known;
    uint64_t *disp;               /* the particles' displacements, of the ring or buffer */
    int64_t *signed_moves;        /* the shown particles' signed moves */
    size_t disp_cap;
    struct jam_sim_error error;
};

enum jam_status jam_sim_fail(struct jam_sim_error *err, const char *field, enum jam_status st,
                         const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* The step the random model's generator is at. */
uint64_t jam_sim_step_of(const jam_sim *sim);
/* Whether the configuration's model is the random one. */
bool jam_sim_is_random(const struct jam_sim_config *cfg);
/* The init spec, parsed into sim->init. */
enum jam_status jam_sim_parse_init(jam_sim *sim, struct jam_sim_error *err);
/* The tracers move by this step's jumps (wrapping on a ring of n sites). */
enum jam_status jam_sim_tracers_step(jam_sim *sim, bool wrap);
/* Room for `count` signed moves (and displacements). */
enum jam_status jam_sim_moves_room(jam_sim *sim, size_t count);
/* The signed moves of `src`'s particles first..first+count-1 (the
 * displacements of all of them, of the random model's step or the rule). */
enum jam_status jam_sim_signed_moves(jam_sim *sim, const jam_ring *src, size_t first, size_t count);
/* The 1D lattices' shared parts. */
int jam_sim_site_1d(const jam_sim *sim, size_t x, size_t y);
size_t jam_sim_particles_1d(const jam_sim *sim);
enum jam_status jam_sim_frame_1d(jam_sim *sim, unsigned flags, struct jam_frame *frame);
enum jam_status jam_sim_next_moves_1d(jam_sim *sim, uint64_t *moves);
/* The random model's observables: the occupancy's runs (given in *obs),
 * the free particles and moves of its next step. */
enum jam_status jam_sim_observe_random(jam_sim *sim, struct jam_observables *obs);

#endif
