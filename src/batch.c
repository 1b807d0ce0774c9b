/*
 * Batch means (e.g. Flyvbjerg and Petersen 1989): successive samples of a
 * stationary run are correlated, so their naive standard error is too
 * small; the means of long consecutive batches are nearly independent,
 * and their spread gives the error of the overall mean.
 */
#include <math.h>

#include "jamscope.h"

void jam_batches_init(struct jam_batches *b, uint64_t n, unsigned batches)
{
    uint64_t k = batches < n ? batches : n;
    *b = (struct jam_batches){ .n = n, .batches = k };
    if (k) {
        b->size = n / k;
        b->skip = n - k * b->size;
    }
}

void jam_batches_add(struct jam_batches *b, double x)
{
    uint64_t i = b->seen++;
    if (i < b->skip || b->done == b->batches)
        return;
    b->current += x;
    if ((i - b->skip + 1) % b->size == 0) {
        double m = b->current / (double)b->size;
        b->sum += m;
        b->squares += m * m;
        b->current = 0;
        b->done++;
    }
}

void jam_batches_result(const struct jam_batches *b, struct jam_mean *out)
{
    *out = (struct jam_mean){ .mean = NAN, .se = NAN, .batches = b->done,
                              .batch_size = b->size };
    if (b->done == 0)
        return;
    double k = (double)b->done;
    out->mean = b->sum / k;
    if (b->done >= 2) {
        double var = (b->squares - b->sum * b->sum / k) / (k - 1);
        out->se = sqrt(var > 0 ? var : 0) / sqrt(k);
    }
}

void jam_batch_means(const double *x, size_t n, unsigned batches, struct jam_mean *out)
{
    struct jam_batches b;
    jam_batches_init(&b, n, batches);
    for (size_t i = 0; i < n; i++)
        jam_batches_add(&b, x[i]);
    jam_batches_result(&b, out);
}
