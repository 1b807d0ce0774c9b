/*
 * Sweeps on MPI ranks (built with -Dmpi=enabled): under `mpirun -n P`
 * rank r computes the points i with i mod P = r (the shards' rule, so
 * every rank gets every density), with its threads; rank 0 gathers the
 * results and writes the output, which is the same for any P.  Without
 * MPI, or run on its own, these do nothing and the sweep is one process.
 */
#ifndef JAM_CLI_SWEEP_MPI_H
#define JAM_CLI_SWEEP_MPI_H

#include <stddef.h>
#include <stdint.h>

struct sweep_mpi {
    int rank, size;  /* 0 and 1 without MPI */
};

/* Joins the MPI job (if any). */
int sweep_mpi_begin(struct sweep_mpi *mpi);
/* Marks the other ranks' points of `total` in skip. */
void sweep_mpi_share(const struct sweep_mpi *mpi, size_t total, uint8_t *skip);
/* Rank 0 gets every rank's points of an array of `total` results of
 * `rsize` bytes each at base (point i on rank i mod size). */
int sweep_mpi_gather_points(const struct sweep_mpi *mpi, void *base, size_t rsize,
                            size_t total);
void sweep_mpi_end(struct sweep_mpi *mpi);

#endif
