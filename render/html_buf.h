/* A growing page of HTML in memory, and the theme every page of
 * jamscope's wears (html_buf.c): the report's and the gallery's. */
#ifndef JAMSCOPE_HTML_BUF_H
#define JAMSCOPE_HTML_BUF_H

#include <stdbool.h>
#include <stddef.h>

struct html_buf {
    char *p;      /* NUL-terminated; NULL while empty */
    size_t len, cap;
    bool oom;     /* an allocation failed: later writes are dropped */
};

void jam_html_put_n(struct html_buf *b, const char *s, size_t n);
void jam_html_put(struct html_buf *b, const char *s);
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void jam_html_putf(struct html_buf *b, const char *fmt, ...);
/* Text with & < > " escaped; '\n' as <br> unless pre. */
void jam_html_escaped(struct html_buf *b, const char *s, bool pre);
void jam_html_escaped_n(struct html_buf *b, const char *s, size_t n, bool pre);
/* The page's start up to and including <body>: charset, viewport, the
 * generator, the title and the shared theme (light and dark from the
 * reader's setting) with `css` after it. */
void jam_html_page_head(struct html_buf *b, const char *title, const char *css);

#endif
