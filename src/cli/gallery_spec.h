/*
 * The gallery's spec is its README: a Markdown file whose ```sh blocks hold
 * jamscope command lines, each writing one file with `-o NAME`, and whose
 * images (![...](images/NAME)) show some of those files.  The commands are
 * shown to readers exactly as they are run, so they are plain words: no
 * quoting, no shell syntax.  Parsing is a pure function of the text (the
 * fuzz target's entry point).
 */
#ifndef JAM_GALLERY_SPEC_H
#define JAM_GALLERY_SPEC_H

#include <stddef.h>

struct gallery_entry {
    unsigned line;      /* where the command starts (1-based) */
    int argc;           /* argv[0] is "jamscope" */
    char **argv;        /* NULL-terminated */
    const char *output; /* the -o NAME, one of argv */
    char *words;        /* the storage argv points into */
};

struct gallery_image {
    unsigned line;
    char *name;         /* NAME of an images/NAME link */
};

struct gallery_spec {
    struct gallery_entry *entries;
    size_t count;
    struct gallery_image *images;
    size_t image_count;
};

/* Parses `len` bytes of `text`.  On failure returns -1 and writes
 * "LINE:COLUMN: why" into `why`; on success 0, and `spec` owns its memory
 * (gallery_spec_free). */
int gallery_spec_parse(const char *text, size_t len, struct gallery_spec *spec,
                       char *why, size_t why_len);
void gallery_spec_free(struct gallery_spec *spec);

#endif
