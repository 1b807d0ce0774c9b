/*
 * Fuzz target: init specs (--init).  Parses any bytes; a spec that parses
 * is then sized for a small ring and filled, and, where it is defined on
 * the line, drawn on a window round a site taken from the input, so the
 * generators run on whatever the parser lets through.
 */
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "jamscope_private.h"
#include "jamscope.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 4096)
        return 0;
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    struct jam_init_spec spec;
    char why[256] = "";
    if (jam_init_parse(text, &spec, why, sizeof why) == JAM_OK) {
        uint64_t n, given = 1 + (size * 7919u) % 300;
        if (jam_init_sites(&spec, given, &n, why, sizeof why) == JAM_OK && n <= 1u << 16) {
            jam_ring *ring = jam_ring_new((size_t)n);
            if (ring) {
                jam_init_fill(&spec, ring);
                if (jam_ring_count(ring) > n)
                    abort();
                jam_ring_destroy(ring);
            }
        }
        if (jam_init_on_line(&spec)) {
            jam_ring *window = jam_ring_new(64);
            if (window) {
                int64_t origin = 0;
                memcpy(&origin, data, size < sizeof origin ? size : sizeof origin);
                origin /= 4; /* far from the ends of int64 */
                jam_init_fill_line(&spec, origin, window);
                for (int64_t x = 0; x < 64; x++)
                    if (jam_init_site(&spec, origin + x) != jam_ring_get(window, (size_t)x))
                        abort();
                jam_ring_destroy(window);
            }
            double rho;
            if (jam_init_line_density(&spec, &rho) && !(rho >= 0 && rho <= 1))
                abort();
        }
        jam_init_finish(&spec);
    } else if (why[0] == '\0') {
        abort(); /* a refusal always says why */
    }
    free(text);
    return 0;
}
