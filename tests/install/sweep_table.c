/* A sweep's CSV in shards, merged, through the installed libraries alone
 * (built by the install test with `pkg-config --cflags --libs
 * jamscope-render`): the slow model on rings of 60 sites at densities
 * 0.1 .. 0.9, 2 seeds, run by the library's engine into the sweep table
 * of each of 3 shards, written as shard CSVs into the folder argv[1],
 * merged back and printed: the install test holds it to `jamscope sweep
 * -N 60 --densities 0.1:0.9:0.1 --seeds 2 -o -`. */
#include <jamscope/jamscope.h>
#include <jamscope/jamscope_render.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    double rhos[9];
    for (int d = 0; d < 9; d++)
        rhos[d] = 0.1 + d * 0.1;
    struct jam_sweep_config cfg;
    jam_sweep_config_defaults(&cfg);
    cfg.n = 60;
    cfg.rhos = rhos;
    cfg.rho_count = 9;
    cfg.seeds = 2;
    struct jam_error err;
    char paths[3][512];
    const char *names[3];
    for (unsigned s = 1; s <= 3; s++) {
        jam_sweep_table *t;
        jam_sweep *sw;
        if (jam_sweep_table_create(&cfg, s, 3, &t, &err) != JAM_OK ||
            jam_sweep_create(&cfg, &sw) != JAM_OK)
            return 1;
        for (size_t i = 0; i < jam_sweep_points(sw); i++)
            if (!jam_sweep_table_mine(t, i))
                jam_sweep_skip(sw, i);
        if (jam_sweep_run(sw, NULL) != JAM_OK)
            return 1;
        for (size_t i = 0; i < jam_sweep_points(sw); i++)
            if (jam_sweep_table_mine(t, i))
                jam_sweep_table_take(t, sw, i);
        snprintf(paths[s - 1], sizeof paths[s - 1], "%s/part%u.csv", argv[1], s);
        names[s - 1] = paths[s - 1];
        FILE *fp = fopen(paths[s - 1], "w");
        if (!fp || jam_sweep_table_write_csv(t, fp) != JAM_OK || fclose(fp) != 0)
            return 1;
        jam_sweep_destroy(sw);
        jam_sweep_table_destroy(t);
    }
    jam_sweep_table *merged;
    if (jam_sweep_table_merge(names, 3, &merged, &err) != JAM_OK) {
        fprintf(stderr, "sweep_table: %s: %s\n", err.what, err.why);
        return 1;
    }
    int rc = jam_sweep_table_write_csv(merged, stdout) == JAM_OK ? 0 : 1;
    jam_sweep_table_destroy(merged);
    return rc;
}
