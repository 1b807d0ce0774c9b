/* The paper's claims and a sweep's points through the installed library
 * alone (built by the install test with `pkg-config --cflags --libs
 * jamscope`): the version the headers say is the library's; each claim's
 * verdict on rings up to 6 sites, as `jamscope check --max-n 6
 * --no-random` prints it; the exact velocity of the slow model on a ring
 * of 100 sites at densities 0.1 .. 0.9 (Theorem 1D-th: min(1, 1/rho - 1)). */
#include <jamscope/jamscope.h>
#include <jamscope/jamscope_claims.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void)
{
    char version[32];
    snprintf(version, sizeof version, "%d.%d.%d", JAM_VERSION_MAJOR, JAM_VERSION_MINOR,
             JAM_VERSION_PATCH);
    if (strcmp(version, jam_version()) != 0 || strcmp(JAM_VERSION_STRING, jam_version()) != 0) {
        fprintf(stderr, "claims: headers %s, library %s\n", version, jam_version());
        return 1;
    }
    struct jam_claims_options opt;
    jam_claims_options_defaults(&opt);
    opt.max_n = 6;
    opt.tracer_max_n = 6;
    opt.random = false;
    unsigned count = jam_claim_count();
    struct jam_claim *claims = calloc(count, sizeof *claims);
    enum jam_status st = claims ? jam_claims_run(&opt, claims) : JAM_ENOMEM;
    if (st != JAM_OK) {
        fprintf(stderr, "claims: %s\n", jam_strerror(st));
        return 1;
    }
    for (unsigned i = 0; i < count; i++)
        printf("%s: %s\n", claims[i].text, jam_claim_verdict(&claims[i]));
    free(claims);
    struct jam_model slow = { JAM_RULE_SLOW, false };
    for (int d = 1; d <= 9; d++) {
        struct jam_sweep_result r;
        if (jam_sweep_point(&slow, 100, d / 10.0, 1, 0, false, &r) != JAM_OK)
            return 1;
        printf("rho=%.1f m=%llu velocity=%llu/%llu\n", d / 10.0, (unsigned long long)r.m,
               (unsigned long long)r.v_num, (unsigned long long)r.v_den);
    }
    return 0;
}
