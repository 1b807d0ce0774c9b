/*
 * One point of a density sweep (jam_sweep_point): the configuration, its
 * periodic regime (Brent) or T steps, the exact velocity there, and
 * optionally the tracers' exact asymptotic speeds.  Pure and reentrant,
 * so a sweep can run its points on any number of threads and get the same
 * numbers.
 */
#include <math.h>
#include <stdio.h>

#include "ring_internal.h"

enum jam_status jam_sweep_point(const struct jam_model *model, size_t n, double rho,
                                uint64_t seed, uint64_t steps, bool tracers,
                                struct jam_sweep_result *out)
{
    *out = (struct jam_sweep_result){ .v_den = 1, .fw_den = 1, .bw_den = 1 };
    double want = floor(rho * (double)n + 0.5);
    uint64_t m = want < 0 ? 0 : want > (double)n ? n : (uint64_t)want;
    struct jam_init_spec spec = { .kind = JAM_INIT_RANDOM_M, .m = m, .seed = seed };
    jam_ring *x = jam_ring_new(n), *y = jam_ring_new(n);
    enum jam_status st = JAM_ENOMEM;
    if (!x || !y)
        goto out;
    jam_init_fill(&spec, x);
    out->m = m;
    uint64_t run = steps;
    if (!steps) {
        st = jam_cycle_find(model, x, 16 * (uint64_t)n + 1024, &out->transient, &out->period);
        if (st != JAM_OK)
            goto out;
        out->periodic = true;
        run = out->transient;
    }
    jam_ring_copy(y, x);
    if ((st = jam_model_advance(model, y, run)) != JAM_OK)
        goto out;
    struct jam_observables o;
    jam_observe(model, y, &o);
    jam_observables_velocity_exact(&o, &out->v_num, &out->v_den);
    st = JAM_OK;
    if (tracers && m >= 2) {
        uint64_t mu, lambda, limit = (uint64_t)n * n * 4 + 4096;
        jam_init_fill(&spec, x);
        st = jam_tracer_speed(model, x, 0, JAM_FORWARD, limit, &out->fw_num, &out->fw_den,
                              &mu, &lambda);
        if (st == JAM_OK)
            st = jam_tracer_speed(model, x, 0, JAM_BACKWARD, limit, &out->bw_num,
                                  &out->bw_den, &mu, &lambda);
        out->tracers = st == JAM_OK;
    }
out:
    jam_ring_destroy(x);
    jam_ring_destroy(y);
    return st;
}
