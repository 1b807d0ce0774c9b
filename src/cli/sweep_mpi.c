#include "sweep_mpi.h"

#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"

#if JAM_HAS_MPI
#include <mpi.h>

int sweep_mpi_begin(struct sweep_mpi *mpi)
{
    *mpi = (struct sweep_mpi){ 0, 1 };
    int provided;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        return cli_fail(CLI_FAILED, "sweep", "MPI_Init failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &mpi->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &mpi->size);
    return CLI_OK;
}

void sweep_mpi_share(const struct sweep_mpi *mpi, size_t total, uint8_t *skip)
{
    for (size_t i = 0; mpi->size > 1 && i < total; i++)
        skip[i] = skip[i] || i % (size_t)mpi->size != (size_t)mpi->rank;
}

/* Rank 0 gets every rank's points of an array of `total` results of
 * `rsize` bytes each (point i on rank i mod size). */
int sweep_mpi_gather_points(const struct sweep_mpi *mpi, void *base, size_t rsize,
                            size_t total)
{
    if (mpi->size == 1)
        return CLI_OK;
    unsigned char *results = base;
    const size_t p = (size_t)mpi->size;
    size_t mine = 0;
    for (size_t i = (size_t)mpi->rank; i < total; i += p)
        mine++;
    unsigned char *send = malloc(mine ? mine * rsize : 1);
    int *counts = malloc(p * sizeof *counts), *displs = malloc(p * sizeof *displs);
    unsigned char *recv = mpi->rank == 0 ? malloc(total ? total * rsize : 1) : NULL;
    if (!send || !counts || !displs || (mpi->rank == 0 && !recv) ||
        total * rsize > (size_t)0x7fffffff) {
        free(send);
        free(counts);
        free(displs);
        free(recv);
        MPI_Abort(MPI_COMM_WORLD, CLI_FAILED);
        return cli_fail(CLI_FAILED, "sweep", "out of memory for the gather");
    }
    size_t k = 0;
    for (size_t i = (size_t)mpi->rank; i < total; i += p)
        memcpy(send + rsize * k++, results + i * rsize, rsize);
    size_t at = 0;
    for (size_t r = 0; r < p; r++) {
        size_t n = r < total ? (total - r + p - 1) / p : 0;
        counts[r] = (int)(n * rsize);
        displs[r] = (int)at;
        at += n * rsize;
    }
    int rc = MPI_Gatherv(send, (int)(mine * rsize), MPI_BYTE, recv, counts, displs, MPI_BYTE, 0,
                         MPI_COMM_WORLD);
    if (rc == MPI_SUCCESS && mpi->rank == 0)
        for (size_t r = 0; r < p; r++) {
            size_t n = (size_t)counts[r] / rsize;
            for (size_t j = 0; j < n; j++)
                memcpy(results + (j * p + r) * rsize, recv + displs[r] + j * rsize, rsize);
        }
    free(send);
    free(counts);
    free(displs);
    free(recv);
    return rc == MPI_SUCCESS ? CLI_OK : cli_fail(CLI_FAILED, "sweep", "MPI_Gatherv failed");
}

void sweep_mpi_end(struct sweep_mpi *mpi)
{
    (void)mpi;
    int done = 0;
    MPI_Finalized(&done);
    if (!done)
        MPI_Finalize();
}
#else
int sweep_mpi_begin(struct sweep_mpi *mpi)
{
    *mpi = (struct sweep_mpi){ 0, 1 };
    return CLI_OK;
}

void sweep_mpi_share(const struct sweep_mpi *mpi, size_t total, uint8_t *skip)
{
    (void)mpi;
    (void)total;
    (void)skip;
}

int sweep_mpi_gather_points(const struct sweep_mpi *mpi, void *base, size_t rsize,
                            size_t total)
{
    (void)mpi;
    (void)base;
    (void)rsize;
    (void)total;
    return CLI_OK;
}

void sweep_mpi_end(struct sweep_mpi *mpi)
{
    (void)mpi;
}
#endif
