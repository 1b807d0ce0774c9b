/*
 * Fuzz target: pattern files (--init @FILE and rle:FILE).  The first byte
 * picks the parser (and for RLE how many rows are kept); a spec that comes
 * out must be what it promises: 0/1 rows of one width joined by '/', which
 * the init spec parser (1D) or the road's (several rows) then takes.
 */
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "jamscope.h"

static void check_spec(const char *spec)
{
    size_t width = 0, row = 0;
    for (const char *p = spec;; p++) {
        if (*p == '/' || !*p) {
            if (row == 0 || (width && row != width))
                abort();
            width = row;
            row = 0;
            if (!*p)
                break;
        } else if (*p == '0' || *p == '1') {
            row++;
        } else {
            abort();
        }
    }
    if (!strchr(spec, '/')) {
        struct jam_init_spec s;
        if (jam_init_parse(spec, &s, NULL, 0) != JAM_OK)
            abort();
        jam_init_finish(&s);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1 << 16)
        return 0;
    unsigned mode = data[0];
    const char *text = (const char *)data + 1;
    size_t len = size - 1;
    char *spec = NULL, why[256] = "";
    enum jam_status st;
    if (mode & 1) {
        struct jam_rle_info info;
        st = jam_pattern_rle(text, len, (mode >> 1) & 3, &info, &spec, why, sizeof why);
    } else {
        st = jam_pattern_rows(text, len, &spec, why, sizeof why);
    }
    if (st == JAM_OK) {
        /* Small enough to check, and a failure says why. */
        if (strlen(spec) <= 1u << 22)
            check_spec(spec);
    } else if (!why[0] || spec) {
        abort();
    }
    free(spec);
    return 0;
}
