/*
 * Sweeps on MPI ranks (built with -Dmpi=enabled): under `mpirun -n P`
 * rank r computes the points i with i mod P = r (the shards' rule, so
 * every rank gets every density), with its threads; rank 0 gathers the
 * results and writes the output, which is the same for any P.  Without
 * MPI, or run on its own, these do nothing and the sweep is one process.
 */
#ifndef JAM_CLI_SWEEP_MPI_H
#define JAM_CLI_SWEEP_MPI_H

#include "sweep.h"

struct sweep_mpi {
    int rank, size;  /* 0 and 1 without MPI */
};

/* Joins the MPI job (if any); marks the other ranks' points in skip. */
int sweep_mpi_begin(struct sweep_mpi *mpi, const struct sweep *sw, uint8_t *skip);
/* After sweep_run: every rank's results into rank 0's sw->results. */
int sweep_mpi_gather(const struct sweep_mpi *mpi, struct sweep *sw);
void sweep_mpi_end(struct sweep_mpi *mpi);
/* The same for any grid of `total` points, their results `rsize` bytes
 * each at base (the open road's sweep). */
int sweep_mpi_begin_points(struct sweep_mpi *mpi, size_t total, uint8_t *skip);
int sweep_mpi_gather_points(const struct sweep_mpi *mpi, void *base, size_t rsize,
                            size_t total);

#endif
