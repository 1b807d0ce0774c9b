/*
 * The line at step T computed at once (jam_line_fill_at) against the line
 * stepped T times (jam_line, itself held against the per-site oracle in
 * test_line): random windows, specs and steps up to 10^4, the slow model,
 * its dual and the speedy one; and a finite pattern far on (T = 10^12),
 * against its rigid motion once it has spread into free flow.
 */
#include <stdio.h>
#include <stdlib.h>

#include "jamscope.h"
#include "jamscope_private.h"

static int failures;

static void check(const struct jam_model *model, const char *text, int64_t a, int64_t b,
                  uint64_t t)
{
    struct jam_init_spec spec;
    char why[256];
    if (jam_init_parse(text, &spec, why, sizeof why) != JAM_OK) {
        fprintf(stderr, "%s: %s\n", text, why);
        failures++;
        return;
    }
    struct jam_line_options o = { a, b, t, 0 };
    jam_line *line;
    jam_ring *got = jam_ring_new((size_t)(b - a + 1)), *want = jam_ring_new((size_t)(b - a + 1));
    if (jam_line_create(model, &spec, &o, &line) != JAM_OK || !got || !want) {
        failures++;
        return;
    }
    for (uint64_t s = 0; s < t; s++)
        jam_line_step(line);
    jam_ring_copy_range(want, jam_line_buffer(line), (size_t)(a - jam_line_origin(line)));
    enum jam_status st = jam_line_fill_at(model, &spec, a, t, got, why, sizeof why);
    if (st != JAM_OK || !jam_ring_equal(got, want)) {
        if (failures++ < 20) {
            fprintf(stderr, "%s (rule %d dual %d) window %lld:%lld t=%llu: %s\n  got  ", text,
                    (int)model->rule, (int)model->dual, (long long)a, (long long)b,
                    (unsigned long long)t, st == JAM_OK ? "differs" : why);
            for (size_t x = 0; x < jam_ring_sites(got) && x < 100; x++)
                fputc('0' + jam_ring_get(got, x), stderr);
            fputs("\n  want ", stderr);
            for (size_t x = 0; x < jam_ring_sites(want) && x < 100; x++)
                fputc('0' + jam_ring_get(want, x), stderr);
            fputc('\n', stderr);
        }
    }
    jam_line_destroy(line);
    jam_ring_destroy(got);
    jam_ring_destroy(want);
    jam_init_finish(&spec);
}

int main(void)
{
    static const struct jam_model models[] = {
        { JAM_RULE_SLOW, false }, { JAM_RULE_SLOW, true }, { JAM_RULE_SPEEDY, false },
    };
    static const char *const specs[] = {
        "0011011100010", "1101101110101100111@-7", "jam:m=9,at=-4", "random:rho=0.3,seed=%u",
        "random:rho=0.62,seed=%u", "random:rho=1/2,seed=%u", "sturmian:rho=0.4,phase=0.%u",
        "pattern:0110111", "halves:left=random:rho=0.8,right=random:rho=0.2,seed=%u",
        "halves:left=jam:m=0,right=pattern:110",
    };
    uint64_t r = 88172645463325252u;
    for (unsigned k = 0; k < 600; k++) {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        char text[128];
        snprintf(text, sizeof text, specs[k % (sizeof specs / sizeof specs[0])], k % 9 + 1);
        int64_t a = (int64_t)(r % 400) - 200, b = a + (int64_t)(r >> 20) % 300;
        static const uint64_t steps[] = { 0, 1, 2, 3, 7, 64, 65, 500, 1999, 10000 };
        uint64_t t = steps[(r >> 40) % 10];
        check(&models[k % 3], text, a, b, t);
    }

    /* Far on: a finite pattern at T = 10^12 has spread out into free flow
     * (every particle moving one site a step), so the window there is the
     * pattern's state at T0 = 10^4 moved on by T - T0. */
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    struct jam_init_spec spec;
    jam_init_parse("1101101110101100111101", &spec, NULL, 0);
    const uint64_t t0 = 10000, t = 1000000000000;
    jam_ring *near = jam_ring_new(200), *far = jam_ring_new(200);
    char why[256];
    if (jam_line_fill_at(&slow, &spec, (int64_t)t0 - 100, t0, near, why, sizeof why) != JAM_OK ||
        jam_line_fill_at(&slow, &spec, (int64_t)t - 100, t, far, why, sizeof why) != JAM_OK ||
        !jam_ring_equal(near, far) || jam_ring_count(far) == 0) {
        failures++;
        fprintf(stderr, "a pattern at 10^12 is not the pattern at 10^4 moved on\n");
    }
    jam_ring_destroy(near);
    jam_ring_destroy(far);
    jam_init_finish(&spec);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
