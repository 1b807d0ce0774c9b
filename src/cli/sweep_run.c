/*
 * Sweeps on threads: every (density, seed) point is independent and pure
 * (jam_sweep_point), so workers take the next index from an atomic counter
 * and write its own slot; the output is ordered by index, hence the same
 * for any thread count.
 */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sweep.h"

struct work {
    struct sweep *sw;
    atomic_size_t next;
    atomic_int failed;
};

static void *worker(void *arg)
{
    struct work *w = arg;
    struct sweep *sw = w->sw;
    size_t total = sw->rho_count * (size_t)sw->seeds;
    for (;;) {
        size_t i = atomic_fetch_add(&w->next, 1);
        if (i >= total || atomic_load(&w->failed))
            break;
        double rho = sw->rhos[i / sw->seeds];
        uint64_t seed = 1 + i % sw->seeds;
        if (jam_sweep_point(&sw->model, sw->n, rho, seed, sw->steps, sw->tracers,
                            &sw->results[i]) == JAM_ENOMEM)
            atomic_store(&w->failed, 1);
    }
    return NULL;
}

int sweep_run(struct sweep *sw)
{
    size_t total = sw->rho_count * (size_t)sw->seeds;
    sw->results = calloc(total ? total : 1, sizeof *sw->results);
    if (!sw->results)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    unsigned threads = sw->threads;
    if (!threads) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (unsigned)cores : 1;
    }
    if (threads > total)
        threads = total ? (unsigned)total : 1;
    struct work w = { .sw = sw };
    atomic_init(&w.next, 0);
    atomic_init(&w.failed, 0);
    pthread_t *ids = calloc(threads, sizeof *ids);
    if (!ids)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    unsigned started = 0;
    for (; started < threads; started++)
        if (pthread_create(&ids[started], NULL, worker, &w) != 0)
            break;
    if (started == 0)
        worker(&w); /* no threads to be had: do it here */
    for (unsigned i = 0; i < started; i++)
        pthread_join(ids[i], NULL);
    free(ids);
    if (atomic_load(&w.failed))
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    return CLI_OK;
}

void sweep_free(struct sweep *sw)
{
    free(sw->rhos);
    free(sw->results);
    sw->rhos = NULL;
    sw->results = NULL;
}

int sweep_parse_densities(struct sweep *sw, const char *text)
{
    double first, step;
    size_t count;
    char why[256];
    if (jam_parse_density_steps(text, strlen(text), 1000000, &first, &step, &count, why,
                                sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, "--densities", "%s", why);
    sw->rho_count = count;
    sw->rhos = malloc(sw->rho_count * sizeof *sw->rhos);
    if (!sw->rhos)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t i = 0; i < sw->rho_count; i++)
        sw->rhos[i] = first + (double)i * step;
    return CLI_OK;
}

double sweep_theory(const struct jam_model *model, double rho)
{
    if (rho <= 0)
        return model->rule == JAM_RULE_SPEEDY ? NAN : 1;
    double v = 1 / rho - 1;
    return model->rule == JAM_RULE_SLOW && v > 1 ? 1 : v;
}
