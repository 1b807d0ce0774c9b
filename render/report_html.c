/*
 * The report as one self-contained HTML page: what report_content.c sets
 * on the PDF's pages, set as a web page instead (headings with anchors, a
 * table of contents, the plots as inline SVG drawn by cairo, the grids as
 * SVG rectangles, light and dark themes from the reader's setting).  The
 * page is kept in memory until the end because its table of contents
 * comes first; a report is a few hundred kB.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_html.h"

struct buf {
    char *p;
    size_t len, cap;
    bool oom;
};

struct report_html {
    struct buf body, toc;
    char *title;
    char anchor[128];   /* the next heading's id, or "" */
    unsigned headings;  /* for ids of headings without an anchor */
    unsigned figures;   /* each inline SVG's id prefix */
    bool in_part;       /* the table of contents has a part's list open */
};

static void put_n(struct buf *b, const char *s, size_t n)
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

static void put(struct buf *b, const char *s) { put_n(b, s, strlen(s)); }

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void putf(struct buf *b, const char *fmt, ...)
{
    char small[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof small) {
        put_n(b, small, (size_t)n);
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
    put_n(b, big, (size_t)n);
    free(big);
}

/* Text as HTML: the markup characters escaped; '\n' as <br> unless pre. */
static void escaped(struct buf *b, const char *s, bool pre)
{
    for (; *s; s++)
        switch (*s) {
        case '&': put(b, "&amp;"); break;
        case '<': put(b, "&lt;"); break;
        case '>': put(b, "&gt;"); break;
        case '"': put(b, "&quot;"); break;
        case '\n': put(b, pre ? "\n" : "<br>"); break;
        default: put_n(b, s, 1);
        }
}

struct report_html *report_html_create(const char *title)
{
    struct report_html *h = calloc(1, sizeof *h);
    if (!h)
        return NULL;
    h->title = strdup(title ? title : "jamscope report");
    if (!h->title) {
        free(h);
        return NULL;
    }
    return h;
}

void report_html_anchor(struct report_html *h, const char *id)
{
    /* Ids are the caller's names: letters, digits, '-', '_', '.'. */
    size_t n = 0;
    for (const char *s = id; *s && n + 1 < sizeof h->anchor; s++)
        if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
            *s == '-' || *s == '_' || *s == '.')
            h->anchor[n++] = *s;
    h->anchor[n] = '\0';
}

void report_html_heading(struct report_html *h, int level, const char *text)
{
    char id[128];
    if (h->anchor[0])
        snprintf(id, sizeof id, "%s", h->anchor);
    else
        snprintf(id, sizeof id, "h%u", h->headings + 1);
    h->anchor[0] = '\0';
    h->headings++;
    int tag = level == 1 ? 2 : 3;
    putf(&h->body, "<h%d id=\"%s\">", tag, id);
    escaped(&h->body, text, false);
    putf(&h->body, "</h%d>\n", tag);
    if (level == 1) {
        if (h->in_part)
            put(&h->toc, "</ol></li>\n");
        putf(&h->toc, "<li><a href=\"#%s\">", id);
        escaped(&h->toc, text, false);
        put(&h->toc, "</a><ol>\n");
        h->in_part = true;
    } else {
        putf(&h->toc, "<li><a href=\"#%s\">", id);
        escaped(&h->toc, text, false);
        put(&h->toc, "</a></li>\n");
    }
}

void report_html_text(struct report_html *h, const char *text, bool mono)
{
    put(&h->body, mono ? "<pre>" : "<p>");
    escaped(&h->body, text, mono);
    put(&h->body, mono ? "</pre>\n" : "</p>\n");
}

/* A mark beside the colour, so a verdict reads without colour too. */
static const char *const kind_mark[3] = { "\xe2\x9c\x93", "\xe2\x9c\x97", "\xe2\x80\x93" };

static int kind_of(int kind) { return kind < 0 || kind > 2 ? 2 : kind; }

void report_html_verdict(struct report_html *h, const char *text, int kind)
{
    int k = kind_of(kind);
    putf(&h->body, "<p class=\"verdict k%d\"><span class=\"mark\" aria-hidden=\"true\">%s</span> ",
         k, kind_mark[k]);
    escaped(&h->body, text, false);
    put(&h->body, "</p>\n");
}

void report_html_table(struct report_html *h, size_t rows, size_t cols, const double *widths,
                       const char *const *cells, const int *row_kind)
{
    put(&h->body, "<table>\n<colgroup>");
    for (size_t j = 0; j < cols; j++)
        putf(&h->body, "<col style=\"width:%.0f%%\">", widths[j] * 100);
    put(&h->body, "</colgroup>\n");
    for (size_t i = 0; i < rows; i++) {
        if (i == 0)
            put(&h->body, "<thead>");
        if (i == 1)
            put(&h->body, "<tbody>\n");
        put(&h->body, "<tr>");
        for (size_t j = 0; j < cols; j++) {
            int kind = row_kind && i > 0 && j + 1 == cols ? row_kind[i] : -1;
            const char *cell = i == 0 ? "th" : "td";
            if (kind >= 0)
                putf(&h->body, "<%s class=\"k%d\">", cell, kind_of(kind));
            else
                putf(&h->body, "<%s>", cell);
            escaped(&h->body, cells[i * cols + j], false);
            putf(&h->body, "</%s>", cell);
        }
        put(&h->body, i == 0 ? "</tr></thead>\n" : "</tr>\n");
    }
    put(&h->body, rows > 1 ? "</tbody></table>\n" : "</table>\n");
}

/* The PDF's cell colours: empty, particle, marked particle, marked hole. */
static const char *const cell_fill[4] = { "#fff", "#1a1a1a", "#d55e00", "#56b4e9" };

static void grid_svg(struct report_html *h, const struct jam_report_grid *g)
{
    const unsigned cell = 10, top = 14;
    size_t n = g->rows ? strlen(g->cells[0]) : 0, label_w = 0;
    for (size_t i = 0; g->row_labels && i < g->rows; i++) {
        size_t w = strlen(g->row_labels[i]) * 6 + 6;
        label_w = w > label_w ? w : label_w;
    }
    size_t w = label_w + n * cell, ht = top + g->rows * cell;
    size_t title_w = g->label ? strlen(g->label) * 6 : 0;
    if (title_w > w)
        w = title_w;
    putf(&h->body, "<svg class=\"grid\" viewBox=\"0 0 %zu %zu\" width=\"%zu\" height=\"%zu\" "
         "role=\"img\" aria-label=\"", w + 1, ht + 1, w + 1, ht + 1);
    escaped(&h->body, g->label ? g->label : "space-time grid", false);
    put(&h->body, "\">");
    if (g->label) {
        put(&h->body, "<text x=\"0\" y=\"10\">");
        escaped(&h->body, g->label, false);
        put(&h->body, "</text>");
    }
    for (size_t i = 0; i < g->rows; i++) {
        if (g->row_labels) {
            putf(&h->body, "<text class=\"rl\" x=\"%zu\" y=\"%zu\">", label_w - 4,
                 top + i * cell + cell - 2);
            escaped(&h->body, g->row_labels[i], false);
            put(&h->body, "</text>");
        }
        const char *row = g->cells[i];
        for (size_t j = 0; row[j]; j++) {
            int k = row[j] >= '0' && row[j] <= '3' ? row[j] - '0' : 0;
            putf(&h->body, "<rect x=\"%zu\" y=\"%zu\" width=\"%u\" height=\"%u\" fill=\"%s\"/>",
                 label_w + j * cell, top + i * cell, cell, cell, cell_fill[k]);
        }
    }
    put(&h->body, "</svg>\n");
}

void report_html_grids(struct report_html *h, const struct jam_report_grid *grids,
                       size_t count, const char *caption)
{
    put(&h->body, "<figure class=\"grids\"><div class=\"row\">\n");
    for (size_t i = 0; i < count; i++)
        grid_svg(h, &grids[i]);
    put(&h->body, "</div>");
    if (caption) {
        put(&h->body, "<figcaption>");
        escaped(&h->body, caption, false);
        put(&h->body, "</figcaption>");
    }
    put(&h->body, "</figure>\n");
}

/* ---- plots: cairo's SVG, made one element of the page ---- */

static bool collect(void *ctx, const void *data, size_t len)
{
    struct buf *b = ctx;
    put_n(b, data, len);
    return !b->oom;
}

static bool no_flush(void *ctx)
{
    return !((struct buf *)ctx)->oom;
}

/* cairo's SVG with its ids made this page's: each prefixed by the figure
 * ("f3-"), its surfaces numbered from 1 in the order they appear (cairo
 * numbers them per process), so every page is the same bytes. */
static void adopt_svg(struct buf *out, const char *svg, unsigned figure, const char *label)
{
    const char *root = strstr(svg, "<svg");
    const char *root_end = root ? strchr(root, '>') : NULL;
    const char *box = root ? strstr(root, "viewBox=\"") : NULL;
    double w = 0, hgt = 0;
    if (!root_end || !box || box > root_end ||
        sscanf(box, "viewBox=\"0 0 %lf %lf\"", &w, &hgt) != 2)
        return;
    /* The page's pixels are 0.75 pt. */
    putf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 %g %g\" width=\"%.0f\" "
         "height=\"%.0f\" role=\"img\" aria-label=\"", w, hgt, w * 4 / 3, hgt * 4 / 3);
    escaped(out, label, false);
    put(out, "\">");
    long surfaces[16];
    size_t known = 0;
    char prefix[16];
    snprintf(prefix, sizeof prefix, "f%u-", figure);
    for (const char *p = root_end + 1; *p;) {
        static const char *const refs[] = { "id=\"", "href=\"#", "url(#" };
        size_t matched = 0;
        for (size_t r = 0; r < 3 && !matched; r++)
            if (strncmp(p, refs[r], strlen(refs[r])) == 0)
                matched = strlen(refs[r]);
        if (matched) {
            put_n(out, p, matched);
            put(out, prefix);
            p += matched;
            if (strncmp(p, "surface", 7) == 0) {
                char *end;
                long s = strtol(p + 7, &end, 10);
                size_t k = 0;
                while (k < known && surfaces[k] != s)
                    k++;
                if (k == known && known < sizeof surfaces / sizeof surfaces[0])
                    surfaces[known++] = s;
                putf(out, "surface%zu", k + 1);
                p = end;
            }
            continue;
        }
        put_n(out, p, 1);
        p++;
    }
}

void report_html_plot(struct report_html *h, const struct jam_plot *plot, const char *caption)
{
    struct buf svg = { 0 };
    struct jam_writer w = { collect, no_flush, &svg };
    char why[200];
    h->figures++;
    put(&h->body, "<figure class=\"plot\">");
    if (jam_plot_write_to(plot, JAM_FIGURE_SVG, &w, why, sizeof why) == JAM_OK && svg.p)
        adopt_svg(&h->body, svg.p, h->figures,
                  caption ? caption : plot->title ? plot->title : "figure");
    else
        h->body.oom = true;
    free(svg.p);
    if (caption) {
        put(&h->body, "<figcaption>");
        escaped(&h->body, caption, false);
        put(&h->body, "</figcaption>");
    }
    put(&h->body, "</figure>\n");
}

static const char style[] =
    ":root{color-scheme:light dark;--bg:#fff;--fg:#1b1b1b;--muted:#4d4d4d;--rule:#c8c8c8;"
    "--head:#e6e6e6;--stripe:#f5f5f5;--ok:#0a6630;--bad:#b3161b;--neutral:#555;--link:#0b57a6;"
    "--card:#fff}\n"
    "@media (prefers-color-scheme:dark){:root{--bg:#16181b;--fg:#e8e8e8;--muted:#b4b4b4;"
    "--rule:#4a4d52;--head:#2b2e33;--stripe:#1e2125;--ok:#74d68f;--bad:#ff8f87;"
    "--neutral:#b8b8b8;--link:#8cc2ff;--card:#f2f2f2}}\n"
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
    "pre{white-space:pre-wrap;overflow-wrap:anywhere;"
    "font:.85rem/1.4 \"DejaVu Sans Mono\",monospace}\n"
    "table{width:100%;border-collapse:collapse;table-layout:fixed;font-size:.8rem}\n"
    "th{background:var(--head);text-align:left}\n"
    "td,th{padding:.3rem;vertical-align:top;border-bottom:1px solid var(--rule)}\n"
    "tbody tr:nth-child(even){background:var(--stripe)}\n"
    ".k0{color:var(--ok)}.k1{color:var(--bad);font-weight:bold}.k2{color:var(--neutral)}\n"
    ".verdict{font-weight:bold;padding-left:.6rem;border-left:.3rem solid}\n"
    ".verdict.k1{border-left:.55rem double}.verdict.k2{border-left-style:dotted}\n"
    "figure{margin:1rem 0}\n"
    "figure svg{max-width:100%;height:auto;background:var(--card);color:#000}\n"
    ".grids .row{display:flex;flex-wrap:wrap;gap:1rem}\n"
    "svg.grid text{font:9px \"DejaVu Sans\",sans-serif;fill:#222}\n"
    "svg.grid text.rl{text-anchor:end;fill:#555}\n"
    "svg.grid rect{stroke:#bfbfbf;stroke-width:.3}\n"
    "figcaption{color:var(--muted);font-size:.9rem}\n"
    "nav ol{padding-left:1.2rem}nav li{margin:.15rem 0}\n";

enum jam_status report_html_finish(struct report_html *h, struct jam_write_target *out,
                                   char *why, size_t why_len)
{
    struct buf page = { 0 };
    put(&page, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<meta name=\"generator\" content=\"jamscope ");
    put(&page, jam_version());
    put(&page, "\">\n<title>");
    escaped(&page, h->title, false);
    put(&page, "</title>\n<style>\n");
    put(&page, style);
    put(&page, "</style>\n</head>\n<body>\n<header><h1>");
    escaped(&page, h->title, false);
    put(&page, "</h1></header>\n<nav aria-label=\"Contents\"><h2>Contents</h2>\n<ol>\n");
    put_n(&page, h->toc.p ? h->toc.p : "", h->toc.len);
    if (h->in_part)
        put(&page, "</ol></li>\n");
    put(&page, "</ol>\n</nav>\n<main>\n");
    put_n(&page, h->body.p ? h->body.p : "", h->body.len);
    put(&page, "</main>\n</body>\n</html>\n");
    enum jam_status st = JAM_OK;
    if (page.oom || h->body.oom || h->toc.oom) {
        snprintf(why, why_len, "out of memory");
        st = JAM_ENOMEM;
    } else if (!jam_target_write(out, page.p, page.len) || !jam_target_flush(out)) {
        snprintf(why, why_len, "%s", jam_target_why(out));
        st = JAM_EIO;
    }
    free(page.p);
    report_html_destroy(h);
    return st;
}

void report_html_destroy(struct report_html *h)
{
    if (!h)
        return;
    free(h->body.p);
    free(h->toc.p);
    free(h->title);
    free(h);
}
