/*
 * What jam_sim_run's two ways of running share: the progress ticker and
 * the split run of a ring on two threads (run_split.c).
 */
#ifndef JAM_RUN_INTERNAL_H
#define JAM_RUN_INTERNAL_H

#include "jamscope_render.h"

/* The progress callback's rate, as the sweep's. */
#define JAM_RUN_TICK_NS 20000000u

struct jam_run_ticker {
    const struct jam_run_options *opt;
    uint64_t total, next;
    bool stopped;
};

/* Calls the progress callback if it is due (`last`: always); whether the
 * run is to stop.  _due reads the clock every 64 frames only. */
bool jam_run_ticker_now(struct jam_run_ticker *tk, uint64_t done, bool last);
bool jam_run_ticker_due(struct jam_run_ticker *tk, uint64_t done, bool last);
unsigned jam_run_threads(const struct jam_run_options *opt);

bool jam_run_split_possible(jam_sim *sim, jam_sink *sink);
/* The frames of a ring counted by two threads into a sink that takes
 * parts; the simulation is at t + steps after it.  JAM_ENOTSUP (and
 * *failed untouched) where it could not start. */
enum jam_status jam_run_split(jam_sim *sim, uint64_t steps, jam_sink *sink,
                              struct jam_run_ticker *tk, enum jam_run_part *failed);

#endif
