/* Fig. 1D-ex-fig (a) of the paper through the installed library alone:
 * built by the install test with `pkg-config --cflags --libs jamscope`. */
#include <jamscope/jamscope.h>
#include <stdio.h>

int main(void)
{
    struct jam_sim_config cfg;
    jam_sim_config_defaults(&cfg);
    cfg.model = "slow";
    cfg.n = 13;
    cfg.k = 1;
    cfg.init = "0011011100010";
    cfg.dual = false;
    jam_sim *sim;
    enum jam_status st = jam_sim_create(&cfg, &sim);
    if (st != JAM_OK) {
        fprintf(stderr, "fig1d: %s\n", jam_strerror(st));
        return 1;
    }
    for (;;) {
        char line[14];
        for (size_t x = 0; x < 13; x++) {
            int bit = jam_sim_site(sim, x, 0);
            line[x] = (char)('0' + bit);
        }
        line[13] = '\0';
        uint64_t t = jam_sim_time(sim);
        printf("%s  t=%llu\n", line, (unsigned long long)t);
        if (t == 7)
            break;
        jam_sim_step(sim, 1);
    }
    size_t m = jam_sim_particles(sim);
    jam_sim_destroy(sim);
    jam_sim_destroy(NULL);
    return m == 6 ? 0 : 1;
}
