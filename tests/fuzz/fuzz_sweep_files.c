/*
 * Fuzz target: the sweep files other jobs and people hand us (sweep_parts.c,
 * sweep_rows.c).  The first byte picks what the rest is:
 *   0 mod 3: up to four shard CSVs, separated by lines "----", merged;
 *   1 mod 3: OUT.partial of a small exact sweep (N=30, 9 densities,
 *            2 seeds, tracers), resumed;
 *   2 mod 3: OUT.partial of a small random sweep (nasch, tracers).
 * What must hold for every input: no crash or sanitizer report; a merge
 * either fails with CLI_USAGE or CLI_FAILED, or gives every point's row,
 * each one read back again as its point's and free of anything but the
 * characters numbers and rule names use; a resume takes exactly the rows
 * it marks as done, and only such rows.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "fuzz.h"
#include "sweep.h"
#include "sweep_parts.h"

#define PARTS_MAX 4

static char folder[64];

static void write_file(const char *path, const uint8_t *data, size_t len)
{
    FILE *fp = fopen(path, "wb");
    if (!fp)
        abort();
    if (len && fwrite(data, 1, len, fp) != len)
        abort();
    fclose(fp);
}

/* Rows carry digits, signs, '.', 'e', ',', '/', 'nan' and rule names. */
static void check_row(const char *row)
{
    if (strspn(row, "0123456789.,+-/eanfilrtghsdpo") != strlen(row))
        abort();
}

static void merge(const uint8_t *data, size_t size)
{
    char *paths[PARTS_MAX], names[PARTS_MAX][96];
    size_t count = 0, start = 0;
    for (size_t i = 0; i <= size && count < PARTS_MAX; i++) {
        bool cut = i == size || (i + 6 <= size && memcmp(data + i, "\n----\n", 6) == 0);
        if (!cut)
            continue;
        snprintf(names[count], sizeof names[count], "%s/p%zu.csv", folder, count);
        write_file(names[count], data + start, i - start + (i < size));
        paths[count] = names[count];
        count++;
        start = i + 6;
        i += 5;
    }
    struct sweep sw = { .seeds = 1 };
    char **rows = NULL;
    int rc = sweep_merge(paths, count, &sw, &rows);
    if (rc != CLI_OK && rc != CLI_USAGE && rc != CLI_FAILED)
        abort();
    if (rc == CLI_OK) {
        size_t total = sweep_points(&sw);
        for (size_t i = 0; i < total; i++) {
            if (!rows[i])
                abort();
            check_row(rows[i]);
            if (!sweep_read_row(&sw, i, rows[i], NULL, 0))
                abort();
            free(rows[i]);
        }
        free(rows);
    }
    sweep_free(&sw);
}

static void resume(const uint8_t *data, size_t size, bool random)
{
    static double rhos[9] = { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9 };
    struct sweep sw = { .model = { JAM_RULE_SLOW, false }, .n = 30, .rhos = rhos,
                        .rho_count = 9, .seeds = 2, .tracers = true, .k_count = 1,
                        .ks = { 1 }, .lane_count = 1, .random = random, .steps = 40,
                        .warmup = 20 };
    jam_nasch_params_defaults(&sw.nasch);
    sw.nasch.vmax = 3;
    sw.nasch.p = 0.25;
    size_t total = sweep_points(&sw);
    struct jam_sweep_result results[18];
    struct jam_sweep_random randoms[18];
    uint8_t skip[18] = { 0 };
    sw.results = results;
    sw.random_results = random ? randoms : NULL;
    char out[96], partial[128], id[512];
    snprintf(out, sizeof out, "%s/out.csv", folder);
    snprintf(partial, sizeof partial, "%s.partial", out);
    write_file(partial, data, size);
    sweep_identity(&sw, id, sizeof id);
    struct sweep_progress p;
    int rc = sweep_progress_open(&p, &sw, out, id, skip);
    if (rc == CLI_OK) {
        for (size_t i = 0; i < total; i++) {
            if (!!skip[i] != !!p.rows[i])
                abort();
            if (p.rows[i]) {
                check_row(p.rows[i]);
                if (!sweep_read_row(&sw, i, p.rows[i], NULL, 0))
                    abort();
            }
        }
    } else if (rc != CLI_USAGE && rc != CLI_FAILED) {
        abort();
    }
    sweep_progress_close(&p, true);
    unlink(partial);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1 << 16)
        return 0;
    if (!folder[0]) {
        snprintf(folder, sizeof folder, "/tmp/jamscope-fuzz-sweep-XXXXXX");
        if (!mkdtemp(folder))
            abort();
    }
    switch (data[0] % 3) {
    case 0:
        merge(data + 1, size - 1);
        break;
    default:
        resume(data + 1, size - 1, data[0] % 3 == 2);
        break;
    }
    return 0;
}
