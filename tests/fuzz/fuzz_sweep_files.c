/*
 * Fuzz target: the sweep files other jobs and people hand us (the
 * library's sweep table: render/sweep_shards.c, sweep_rows.c,
 * sweep_identity.c), through the public calls only.  The first byte picks
 * what the rest is:
 *   0 mod 3: up to four shard CSVs, separated by lines "----", merged;
 *   1 mod 3: OUT.partial of a small exact sweep (N=30, 9 densities,
 *            2 seeds, tracers), resumed;
 *   2 mod 3: OUT.partial of a small random sweep (nasch, tracers).
 * What must hold for every input: no crash or sanitizer report; a merge
 * either fails with JAM_EINVAL or JAM_ENOMEM, or holds every point (every
 * open cell) and writes a CSV free of anything but the characters numbers
 * and rule names use; a resume holds exactly the points it counts, and
 * writes such rows.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "jamscope.h"
#include "jamscope_render.h"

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

/* The CSV's rows (after its header) carry digits, signs, '.', 'e', ',',
 * '/', 'nan' and rule names. */
static void check_csv(const jam_sweep_table *t)
{
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    if (!fp || jam_sweep_table_write_csv(t, fp) != JAM_OK)
        abort();
    fclose(fp);
    const char *rows = strchr(text, '\n');
    for (const char *s = rows ? rows + 1 : text; *s; s++)
        if (*s != '\n' && !strchr("0123456789.,+-/eanfilrtghsdpo", *s))
            abort();
    free(text);
}

static void merge(const uint8_t *data, size_t size)
{
    const char *paths[PARTS_MAX];
    char names[PARTS_MAX][96];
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
    jam_sweep_table *t = NULL;
    struct jam_error err;
    enum jam_status st = jam_sweep_table_merge(paths, count, &t, &err);
    if (st != JAM_OK && st != JAM_EINVAL && st != JAM_ENOMEM)
        abort();
    if (st == JAM_OK) {
        const struct jam_sweep_config *cfg = jam_sweep_table_config(t);
        if (cfg->kind == JAM_SWEEP_OPEN) {
            for (size_t c = 0; c < cfg->alpha_count * cfg->beta_count; c++)
                if (!jam_sweep_table_cell(t, c))
                    abort();
        } else {
            for (size_t i = 0; i < jam_sweep_table_points(t); i++)
                if (!jam_sweep_table_has(t, i))
                    abort();
        }
        check_csv(t);
    }
    jam_sweep_table_destroy(t);
}

static void resume(const uint8_t *data, size_t size, bool random)
{
    static const double rhos[9] = { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9 };
    struct jam_sweep_config cfg;
    jam_sweep_config_defaults(&cfg);
    cfg.kind = random ? JAM_SWEEP_RANDOM : JAM_SWEEP_RING;
    cfg.n = 30;
    cfg.rhos = rhos;
    cfg.rho_count = 9;
    cfg.seeds = 2;
    cfg.tracers = true;
    cfg.steps = 40;
    cfg.warmup = 20;
    cfg.nasch.vmax = 3;
    cfg.nasch.p = 0.25;
    jam_sweep_table *t = NULL;
    struct jam_error err;
    if (jam_sweep_table_create(&cfg, 0, 0, &t, &err) != JAM_OK)
        abort();
    char out[96], partial[128];
    snprintf(out, sizeof out, "%s/out.csv", folder);
    snprintf(partial, sizeof partial, "%s.partial", out);
    write_file(partial, data, size);
    size_t resumed = 0, held = 0;
    enum jam_status st = jam_sweep_table_resume(t, out, &resumed, &err);
    if (st == JAM_OK) {
        for (size_t i = 0; i < jam_sweep_table_points(t); i++)
            held += jam_sweep_table_has(t, i);
        if (held != resumed)
            abort();
        /* Only the held points' rows: a shard-free table's CSV of a
         * random sweep is its means, so write the exact one's. */
        if (!random && held == jam_sweep_table_points(t))
            check_csv(t);
    } else if (st != JAM_EINVAL && st != JAM_EIO && st != JAM_ENOMEM) {
        abort();
    }
    jam_sweep_table_close_partial(t, true);
    jam_sweep_table_destroy(t);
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
