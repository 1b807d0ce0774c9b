/*
 * HTML pages built in memory: each page is small (a report is a few
 * hundred kB) and its table of contents comes before what it lists.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "html_buf.h"
#include "jamscope.h"

void jam_html_put_n(struct html_buf *b, const char *s, size_t n)
{
    if (b->oom)
        return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *p = realloc(b->p, cap);
        if (!p) {
            b->oom = true;
            return;
        }
        b->p = p;
        b->cap = cap;
    }
    memcpy(b->p + b->len, s, n);
    b->len += n;
    b->p[b->len] = '\0';
}

void jam_html_put(struct html_buf *b, const char *s) { jam_html_put_n(b, s, strlen(s)); }

void jam_html_putf(struct html_buf *b, const char *fmt, ...)
{
    char small[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof small) {
        jam_html_put_n(b, small, (size_t)n);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        b->oom = true;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    jam_html_put_n(b, big, (size_t)n);
    free(big);
}

void jam_html_escaped_n(struct html_buf *b, const char *s, size_t n, bool pre)
{
    for (size_t i = 0; i < n && s[i]; i++)
        switch (s[i]) {
        case '&': jam_html_put(b, "&amp;"); break;
        case '<': jam_html_put(b, "&lt;"); break;
        case '>': jam_html_put(b, "&gt;"); break;
        case '"': jam_html_put(b, "&quot;"); break;
        case '\n': jam_html_put(b, pre ? "\n" : "<br>"); break;
        default: jam_html_put_n(b, s + i, 1);
        }
}

void jam_html_escaped(struct html_buf *b, const char *s, bool pre)
{
    jam_html_escaped_n(b, s, strlen(s), pre);
}

static const char theme[] =
    ":root{color-scheme:light dark;--bg:#fff;--fg:#1b1b1b;--muted:#4d4d4d;--rule:#c8c8c8;"
    "--head:#e6e6e6;--stripe:#f5f5f5;--ok:#0a6630;--bad:#b3161b;--neutral:#555;--link:#0b57a6;"
    "--card:#fff;--code:#f2f2f2}\n"
    "@media (prefers-color-scheme:dark){:root{--bg:#16181b;--fg:#e8e8e8;--muted:#b4b4b4;"
    "--rule:#4a4d52;--head:#2b2e33;--stripe:#1e2125;--ok:#74d68f;--bad:#ff8f87;"
    "--neutral:#b8b8b8;--link:#8cc2ff;--card:#f2f2f2;--code:#23262b}}\n"
    "*{box-sizing:border-box}\n"
    "body{margin:0;background:var(--bg);color:var(--fg);"
    "font:16px/1.5 \"DejaVu Sans\",system-ui,sans-serif}\n"
    "header,nav,main{max-width:52rem;margin:0 auto;padding:0 1rem}\n"
    "a{color:var(--link)}\n"
    "h1{font-size:1.6rem;margin:1.5rem 0 .5rem}\n"
    "h2{font-size:1.3rem;margin-top:2.5rem;border-bottom:1px solid var(--rule)}\n"
    "h3{font-size:1.05rem;margin-top:2rem}\n"
    "h1,h2,h3,p,li,td,th,figcaption{overflow-wrap:anywhere}\n"
    "h2,h3{scroll-margin-top:.5rem}\n"
    "pre{white-space:break-spaces;overflow-wrap:anywhere;background:var(--code);padding:.5rem;"
    "font:.85rem/1.4 \"DejaVu Sans Mono\",monospace}\n"
    "code{font-family:\"DejaVu Sans Mono\",monospace;font-size:.9em}\n"
    "table{width:100%;border-collapse:collapse;table-layout:fixed}\n"
    "th{background:var(--head);text-align:left}\n"
    "td,th{padding:.3rem;vertical-align:top;border-bottom:1px solid var(--rule)}\n"
    "figure{margin:1rem 0}\n"
    "img,video,svg{max-width:100%;height:auto}\n"
    "figcaption{color:var(--muted);font-size:.9rem}\n";

void jam_html_page_head(struct html_buf *b, const char *title, const char *css)
{
    jam_html_put(b, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
             "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
             /* No icon to fetch: a web server's 404 for it is a console error. */
             "<link rel=\"icon\" href=\"data:,\">\n"
             "<meta name=\"generator\" content=\"jamscope ");
    jam_html_put(b, jam_version());
    jam_html_put(b, "\">\n<title>");
    jam_html_escaped(b, title, false);
    jam_html_put(b, "</title>\n<style>\n");
    jam_html_put(b, theme);
    jam_html_put(b, css);
    jam_html_put(b, "</style>\n</head>\n<body>\n");
}
