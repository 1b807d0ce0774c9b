/*
 * Fuzz target: the gallery's spec (gallery_spec.c), a Markdown file.  A
 * spec that parses holds only commands that start with jamscope and write
 * one plain file each, and shows only files its commands make.
 */
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "gallery_spec.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1 << 16)
        return 0;
    struct gallery_spec spec;
    char why[256] = "";
    if (gallery_spec_parse((const char *)data, size, &spec, why, sizeof why) != 0) {
        if (why[0] == '\0')
            abort();
        return 0;
    }
    for (size_t i = 0; i < spec.count; i++) {
        const struct gallery_entry *e = &spec.entries[i];
        bool found = false;
        if (e->argc < 2 || strcmp(e->argv[0], "jamscope") != 0 || e->argv[e->argc] ||
            !e->output || strchr(e->output, '/') || e->output[0] == '.')
            abort();
        for (int k = 0; k < e->argc; k++)
            found |= e->argv[k] == e->output;
        for (size_t k = 0; k < i; k++)
            if (strcmp(spec.entries[k].output, e->output) == 0)
                abort();
        if (!found)
            abort();
    }
    for (size_t i = 0; i < spec.image_count; i++) {
        bool made = false;
        for (size_t k = 0; k < spec.count; k++)
            made |= strcmp(spec.entries[k].output, spec.images[i].name) == 0;
        if (!made)
            abort();
    }
    gallery_spec_free(&spec);
    return 0;
}
