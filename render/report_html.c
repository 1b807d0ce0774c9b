/*
 * The report as one self-contained HTML page: what report_content.c sets
 * on the PDF's pages, set as a web page instead (headings with anchors, a
 * table of contents, the plots as inline SVG drawn by cairo, the grids as
 * SVG rectangles, light and dark themes from the reader's setting).  The
 * page is kept in memory until the end because its table of contents
 * comes first; a report is a few hundred kB.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "html_buf.h"
#include "report_html.h"

struct report_html {
    struct html_buf body, toc;
    char *title;
    char anchor[4][128]; /* the next heading's ids: its own, then more */
    unsigned anchors;
    unsigned headings;  /* for ids of headings without an anchor */
    unsigned figures;   /* each inline SVG's id prefix */
    bool in_part;       /* the table of contents has a part's list open */
};

struct report_html *jam_report_html_create(const char *title)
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

void jam_report_html_anchor(struct report_html *h, const char *id)
{
    /* Ids are the caller's names: letters, digits, '-', '_', '.'. */
    if (h->anchors == sizeof h->anchor / sizeof h->anchor[0])
        return;
    char *out = h->anchor[h->anchors];
    size_t n = 0;
    for (const char *s = id; *s && n + 1 < sizeof h->anchor[0]; s++)
        if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
            *s == '-' || *s == '_' || *s == '.')
            out[n++] = *s;
    out[n] = '\0';
    h->anchors += n > 0;
}

void jam_report_html_heading(struct report_html *h, int level, const char *text)
{
    char id[128];
    if (h->anchors)
        snprintf(id, sizeof id, "%s", h->anchor[0]);
    else
        snprintf(id, sizeof id, "h%u", h->headings + 1);
    h->headings++;
    int tag = level == 1 ? 2 : 3;
    jam_html_putf(&h->body, "<h%d id=\"%s\">", tag, id);
    /* Its other names: targets inside it. */
    for (unsigned a = 1; a < h->anchors; a++)
        jam_html_putf(&h->body, "<span id=\"%s\"></span>", h->anchor[a]);
    h->anchors = 0;
    jam_html_escaped(&h->body, text, false);
    jam_html_putf(&h->body, "</h%d>\n", tag);
    if (level == 1) {
        if (h->in_part)
            jam_html_put(&h->toc, "</ol></li>\n");
        jam_html_putf(&h->toc, "<li><a href=\"#%s\">", id);
        jam_html_escaped(&h->toc, text, false);
        jam_html_put(&h->toc, "</a><ol>\n");
        h->in_part = true;
    } else {
        jam_html_putf(&h->toc, "<li><a href=\"#%s\">", id);
        jam_html_escaped(&h->toc, text, false);
        jam_html_put(&h->toc, "</a></li>\n");
    }
}

void jam_report_html_text(struct report_html *h, const char *text, bool mono)
{
    jam_html_put(&h->body, mono ? "<pre>" : "<p>");
    jam_html_escaped(&h->body, text, mono);
    jam_html_put(&h->body, mono ? "</pre>\n" : "</p>\n");
}

/* A mark beside the colour, so a verdict reads without colour too. */
static const char *const kind_mark[3] = { "\xe2\x9c\x93", "\xe2\x9c\x97", "\xe2\x80\x93" };

static int kind_of(int kind) { return kind < 0 || kind > 2 ? 2 : kind; }

void jam_report_html_verdict(struct report_html *h, const char *text, int kind)
{
    int k = kind_of(kind);
    jam_html_putf(&h->body, "<p class=\"verdict k%d\"><span class=\"mark\" aria-hidden=\"true\">%s</span> ",
         k, kind_mark[k]);
    jam_html_escaped(&h->body, text, false);
    jam_html_put(&h->body, "</p>\n");
}

void jam_report_html_table(struct report_html *h, size_t rows, size_t cols, const double *widths,
                       const char *const *cells, const int *row_kind)
{
    jam_html_put(&h->body, "<table>\n<colgroup>");
    for (size_t j = 0; j < cols; j++)
        jam_html_putf(&h->body, "<col style=\"width:%.0f%%\">", widths[j] * 100);
    jam_html_put(&h->body, "</colgroup>\n");
    for (size_t i = 0; i < rows; i++) {
        if (i == 0)
            jam_html_put(&h->body, "<thead>");
        if (i == 1)
            jam_html_put(&h->body, "<tbody>\n");
        jam_html_put(&h->body, "<tr>");
        for (size_t j = 0; j < cols; j++) {
            int kind = row_kind && i > 0 && j + 1 == cols ? row_kind[i] : -1;
            const char *cell = i == 0 ? "th" : "td";
            if (kind >= 0)
                jam_html_putf(&h->body, "<%s class=\"k%d\">", cell, kind_of(kind));
            else
                jam_html_putf(&h->body, "<%s>", cell);
            jam_html_escaped(&h->body, cells[i * cols + j], false);
            jam_html_putf(&h->body, "</%s>", cell);
        }
        jam_html_put(&h->body, i == 0 ? "</tr></thead>\n" : "</tr>\n");
    }
    jam_html_put(&h->body, rows > 1 ? "</tbody></table>\n" : "</table>\n");
}

/* The PDF's cell colours: empty, particle, marked particle, marked hole. */
static const char *const cell_fill[4] = { "#fff", "#1a1a1a", "#d55e00", "#56b4e9" };

static void grid_svg(struct report_html *h, const struct jam_report_grid *g)
{
    size_t n = g->rows ? strlen(g->cells[0]) : 0, label_w = 0;
    const unsigned cell = n <= 16 ? 12 : 8, top = 14;
    for (size_t i = 0; g->row_labels && i < g->rows; i++) {
        size_t w = strlen(g->row_labels[i]) * 6 + 6;
        label_w = w > label_w ? w : label_w;
    }
    size_t w = label_w + n * cell, ht = top + g->rows * cell;
    size_t title_w = g->label ? strlen(g->label) * 6 : 0;
    if (title_w > w)
        w = title_w;
    jam_html_putf(&h->body, "<svg class=\"grid\" viewBox=\"0 0 %zu %zu\" width=\"%zu\" height=\"%zu\" "
         "role=\"img\" aria-label=\"", w + 1, ht + 1, w + 1, ht + 1);
    jam_html_escaped(&h->body, g->label ? g->label : "space-time grid", false);
    jam_html_put(&h->body, "\">");
    if (g->label) {
        jam_html_put(&h->body, "<text x=\"0\" y=\"10\">");
        jam_html_escaped(&h->body, g->label, false);
        jam_html_put(&h->body, "</text>");
    }
    for (size_t i = 0; i < g->rows; i++) {
        if (g->row_labels) {
            jam_html_putf(&h->body, "<text class=\"rl\" x=\"%zu\" y=\"%zu\">", label_w - 4,
                 top + i * cell + cell - 2);
            jam_html_escaped(&h->body, g->row_labels[i], false);
            jam_html_put(&h->body, "</text>");
        }
        const char *row = g->cells[i];
        for (size_t j = 0; row[j]; j++) {
            int k = row[j] >= '0' && row[j] <= '3' ? row[j] - '0' : 0;
            jam_html_putf(&h->body, "<rect x=\"%zu\" y=\"%zu\" width=\"%u\" height=\"%u\" fill=\"%s\"/>",
                 label_w + j * cell, top + i * cell, cell, cell, cell_fill[k]);
        }
    }
    jam_html_put(&h->body, "</svg>\n");
}

void jam_report_html_grids(struct report_html *h, const struct jam_report_grid *grids,
                       size_t count, const char *caption)
{
    jam_html_put(&h->body, "<figure class=\"grids\"><div class=\"row\">\n");
    for (size_t i = 0; i < count; i++)
        grid_svg(h, &grids[i]);
    jam_html_put(&h->body, "</div>");
    if (caption) {
        jam_html_put(&h->body, "<figcaption>");
        jam_html_escaped(&h->body, caption, false);
        jam_html_put(&h->body, "</figcaption>");
    }
    jam_html_put(&h->body, "</figure>\n");
}

/* ---- plots: cairo's SVG, made one element of the page ---- */

static bool collect(void *ctx, const void *data, size_t len)
{
    struct html_buf *b = ctx;
    jam_html_put_n(b, data, len);
    return !b->oom;
}

static bool no_flush(void *ctx)
{
    return !((struct html_buf *)ctx)->oom;
}

/* cairo's SVG with its ids made this page's: each prefixed by the figure
 * ("f3-"), its surfaces numbered from 1 in the order they appear (cairo
 * numbers them per process), so every page is the same bytes. */
static void adopt_svg(struct html_buf *out, const char *svg, unsigned figure, const char *label)
{
    const char *root = strstr(svg, "<svg");
    const char *root_end = root ? strchr(root, '>') : NULL;
    const char *box = root ? strstr(root, "viewBox=\"") : NULL;
    double w = 0, hgt = 0;
    if (!root_end || !box || box > root_end ||
        sscanf(box, "viewBox=\"0 0 %lf %lf\"", &w, &hgt) != 2)
        return;
    /* 1.4 times the paper's size, as in the PDF, in pixels of 0.75 pt. */
    jam_html_putf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 %g %g\" "
              "width=\"%.0f\" height=\"%.0f\" role=\"img\" aria-label=\"", w, hgt,
              w * 1.4 * 4 / 3, hgt * 1.4 * 4 / 3);
    jam_html_escaped(out, label, false);
    jam_html_put(out, "\">");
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
            jam_html_put_n(out, p, matched);
            jam_html_put(out, prefix);
            p += matched;
            if (strncmp(p, "surface", 7) == 0) {
                char *end;
                long s = strtol(p + 7, &end, 10);
                size_t k = 0;
                while (k < known && surfaces[k] != s)
                    k++;
                if (k == known && known < sizeof surfaces / sizeof surfaces[0])
                    surfaces[known++] = s;
                jam_html_putf(out, "surface%zu", k + 1);
                p = end;
            }
            continue;
        }
        jam_html_put_n(out, p, 1);
        p++;
    }
}

void jam_report_html_plot(struct report_html *h, const struct jam_plot *plot, const char *caption)
{
    struct html_buf svg = { 0 };
    struct jam_writer w = { collect, no_flush, &svg };
    char why[200];
    h->figures++;
    jam_html_put(&h->body, "<figure class=\"plot\">");
    if (jam_plot_write_to(plot, JAM_FIGURE_SVG, &w, why, sizeof why) == JAM_OK && svg.p)
        adopt_svg(&h->body, svg.p, h->figures,
                  caption ? caption : plot->title ? plot->title : "figure");
    else
        h->body.oom = true;
    free(svg.p);
    if (caption) {
        jam_html_put(&h->body, "<figcaption>");
        jam_html_escaped(&h->body, caption, false);
        jam_html_put(&h->body, "</figcaption>");
    }
    jam_html_put(&h->body, "</figure>\n");
}

/* The report's own rules, after the shared theme. */
static const char style[] =
    "table{font-size:.8rem}\n"
    "tbody tr:nth-child(even){background:var(--stripe)}\n"
    ".k0{color:var(--ok)}.k1{color:var(--bad);font-weight:bold}.k2{color:var(--neutral)}\n"
    ".verdict{font-weight:bold;padding-left:.6rem;border-left:.3rem solid}\n"
    ".verdict.k1{border-left:.55rem double}.verdict.k2{border-left-style:dotted}\n"
    "figure svg{background:var(--card);color:#000}\n"
    ".grids .row{display:flex;flex-wrap:wrap;gap:1rem}\n"
    "svg.grid text{font:10px \"DejaVu Sans\",sans-serif;fill:#222}\n"
    "svg.grid text.rl{text-anchor:end;fill:#555}\n"
    "svg.grid rect{stroke:#bfbfbf;stroke-width:.3}\n"
    "nav ol{padding-left:1.2rem}nav li{margin:.15rem 0}\n";

enum jam_status jam_report_html_finish(struct report_html *h, struct jam_write_target *out,
                                   char *why, size_t why_len)
{
    struct html_buf page = { 0 };
    jam_html_page_head(&page, h->title, style);
    jam_html_put(&page, "<header><h1>");
    jam_html_escaped(&page, h->title, false);
    jam_html_put(&page, "</h1></header>\n<nav aria-label=\"Contents\"><h2>Contents</h2>\n<ol>\n");
    jam_html_put_n(&page, h->toc.p ? h->toc.p : "", h->toc.len);
    if (h->in_part)
        jam_html_put(&page, "</ol></li>\n");
    jam_html_put(&page, "</ol>\n</nav>\n<main>\n");
    jam_html_put_n(&page, h->body.p ? h->body.p : "", h->body.len);
    jam_html_put(&page, "</main>\n</body>\n</html>\n");
    enum jam_status st = JAM_OK;
    if (page.oom || h->body.oom || h->toc.oom) {
        snprintf(why, why_len, "out of memory");
        st = JAM_ENOMEM;
    } else if (!jam_target_write(out, page.p, page.len) || !jam_target_flush(out)) {
        snprintf(why, why_len, "%s", jam_target_why(out));
        st = JAM_EIO;
    }
    free(page.p);
    jam_report_html_destroy(h);
    return st;
}

void jam_report_html_destroy(struct report_html *h)
{
    if (!h)
        return;
    free(h->body.p);
    free(h->toc.p);
    free(h->title);
    free(h);
}
