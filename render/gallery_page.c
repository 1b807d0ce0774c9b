/*
 * The gallery's web page: its spec (the Markdown of gallery/README.md) set
 * as HTML beside the files it made.  The Markdown is the subset the spec
 * uses: headings, paragraphs, fenced blocks (the commands, shown as run),
 * pipe tables, images, links, `code`, *emphasis* and **strong**.  The spec
 * may be anyone's, so its text is always escaped and a link survives only
 * when it is http(s) or stays inside the gallery's folder.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "html_buf.h"
#include "writer_internal.h"

struct page {
    struct html_buf out;
    bool (*has)(void *ctx, const char *name);
    void *ctx;
    unsigned images;
};

static bool starts(const char *s, size_t n, const char *prefix)
{
    size_t k = strlen(prefix);
    return n >= k && memcmp(s, prefix, k) == 0;
}

/* Where a link or an image of the spec points in the folder: images/NAME
 * is NAME (the gallery renders flat), images the folder itself.  False for
 * a target that could leave the folder or run anything. */
static bool target(const char *url, size_t n, char *out, size_t len)
{
    if (n == 0 || n >= len)
        return false;
    if (starts(url, n, "https://") || starts(url, n, "http://")) {
        memcpy(out, url, n);
        out[n] = '\0';
        return !memchr(url, '"', n) && !memchr(url, '<', n);
    }
    if (starts(url, n, "images/")) {
        url += 7;
        n -= 7;
    } else if (n == 6 && memcmp(url, "images", 6) == 0) {
        snprintf(out, len, "./");
        return true;
    }
    if (n == 0 || url[0] == '/' || url[0] == '.')
        return false;
    for (size_t i = 0; i < n; i++) {
        char c = url[i];
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '-' || c == '_' || c == '.' || c == '#';
        if (!ok)
            return false;
    }
    memcpy(out, url, n);
    out[n] = '\0';
    return true;
}


/* ![alt](NAME): a GIF with a video of its name beside it plays as the
 * video, the GIF its fallback. */
static void image(struct page *pg, const char *alt, size_t alt_n, const char *url, size_t n)
{
    char src[512];
    if (!target(url, n, src, sizeof src)) {
        jam_html_escaped_n(&pg->out, alt, alt_n, false);
        return;
    }
    pg->images++;
    size_t sl = strlen(src);
    char stem[512] = "", video[520];
    bool gif = sl > 4 && strcmp(src + sl - 4, ".gif") == 0;
    if (gif)
        snprintf(stem, sizeof stem, "%.*s", (int)(sl - 4), src);
    const char *kinds[2][2] = { { ".webm", "video/webm" }, { ".mp4", "video/mp4" } };
    bool any = false;
    for (int k = 0; gif && k < 2; k++) {
        snprintf(video, sizeof video, "%s%s", stem, kinds[k][0]);
        if (pg->has && pg->has(pg->ctx, video)) {
            if (!any) {
                jam_html_put(&pg->out, "<video controls loop preload=\"auto\" aria-label=\"");
                jam_html_escaped_n(&pg->out, alt, alt_n, false);
                jam_html_put(&pg->out, "\">");
            }
            any = true;
            jam_html_putf(&pg->out, "<source src=\"%s\" type=\"%s\">", video, kinds[k][1]);
        }
    }
    jam_html_put(&pg->out, "<img src=\"");
    jam_html_escaped(&pg->out, src, false);
    jam_html_put(&pg->out, "\" alt=\"");
    jam_html_escaped_n(&pg->out, alt, alt_n, false);
    jam_html_put(&pg->out, "\">");
    if (any)
        jam_html_put(&pg->out, "</video>");
}

/* The end of a [...](...) starting at s[0] == '[': sets the text and the
 * target, returns the length, or 0 when it is not one. */
static size_t bracket(const char *s, size_t n, size_t *text_n, const char **url, size_t *url_n)
{
    size_t depth = 0, i = 0;
    for (; i < n; i++) {
        if (s[i] == '[')
            depth++;
        else if (s[i] == ']' && --depth == 0)
            break;
    }
    if (i >= n || i + 1 >= n || s[i + 1] != '(')
        return 0;
    const char *close = memchr(s + i + 2, ')', n - i - 2);
    if (!close)
        return 0;
    *text_n = i - 1;
    *url = s + i + 2;
    *url_n = (size_t)(close - *url);
    return (size_t)(close - s) + 1;
}

static bool word_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

/* A *span* or **span** at s[0]: its length, 0 if the stars open none. */
static size_t emphasis(const char *s, size_t n, size_t stars)
{
    if (n <= 2 * stars || s[stars] == ' ')
        return 0;
    for (size_t i = stars + 1; i + stars <= n; i++)
        if (memcmp(s + i, "**", stars) == 0 && s[i - 1] != ' ' &&
            (i + stars == n || !word_char(s[i + stars])) && (stars == 2 || s[i + 1] != '*'))
            return i + stars;
    return 0;
}

static void inline_text(struct page *pg, const char *s, size_t n)
{
    for (size_t i = 0; i < n;) {
        const char *p = s + i;
        size_t left = n - i, text_n, url_n, used;
        const char *url;
        if (p[0] == '`') {
            const char *end = memchr(p + 1, '`', left - 1);
            if (end) {
                jam_html_put(&pg->out, "<code>");
                jam_html_escaped_n(&pg->out, p + 1, (size_t)(end - p - 1), true);
                jam_html_put(&pg->out, "</code>");
                i += (size_t)(end - p) + 1;
                continue;
            }
        }
        if (p[0] == '!' && left > 1 && p[1] == '[' &&
            (used = bracket(p + 1, left - 1, &text_n, &url, &url_n))) {
            image(pg, p + 2, text_n, url, url_n);
            i += used + 1;
            continue;
        }
        if (p[0] == '[' && (used = bracket(p, left, &text_n, &url, &url_n))) {
            char href[512];
            bool ok = target(url, url_n, href, sizeof href);
            if (ok) {
                jam_html_put(&pg->out, "<a href=\"");
                jam_html_escaped(&pg->out, href, false);
                jam_html_put(&pg->out, "\">");
            }
            inline_text(pg, p + 1, text_n);
            if (ok)
                jam_html_put(&pg->out, "</a>");
            i += used;
            continue;
        }
        bool opens = p[0] == '*' && (i == 0 || !word_char(s[i - 1]));
        size_t stars = opens && left > 1 && p[1] == '*' ? 2 : 1;
        if (opens && (used = emphasis(p, left, stars))) {
            jam_html_put(&pg->out, stars == 2 ? "<strong>" : "<em>");
            inline_text(pg, p + stars, used - 2 * stars);
            jam_html_put(&pg->out, stars == 2 ? "</strong>" : "</em>");
            i += used;
            continue;
        }
        jam_html_escaped_n(&pg->out, p, 1, p[0] == '\n'); /* a line break is a space */
        i++;
    }
}

/* ---- blocks, a line at a time ---- */

struct line {
    const char *s;
    size_t n;
};

static bool blank(struct line l)
{
    for (size_t i = 0; i < l.n; i++)
        if (l.s[i] != ' ' && l.s[i] != '\t' && l.s[i] != '\r')
            return false;
    return true;
}

/* A table row's cells: the text between its pipes, trimmed. */
static size_t cells(struct line l, struct line *out, size_t max)
{
    size_t count = 0, i = 0;
    while (i < l.n && l.s[i] == ' ')
        i++;
    if (i < l.n && l.s[i] == '|')
        i++;
    while (i < l.n && count < max) {
        size_t start = i;
        while (i < l.n && l.s[i] != '|')
            i++;
        size_t a = start, b = i;
        while (a < b && l.s[a] == ' ')
            a++;
        while (b > a && (l.s[b - 1] == ' ' || l.s[b - 1] == '\r'))
            b--;
        if (i < l.n || b > a)
            out[count++] = (struct line){ l.s + a, b - a };
        i++;
    }
    return count;
}

static bool separator(struct line l)
{
    for (size_t i = 0; i < l.n; i++)
        if (!strchr("|-: \r", l.s[i]))
            return false;
    return memchr(l.s, '-', l.n) != NULL;
}

static size_t table(struct page *pg, const struct line *lines, size_t count)
{
    size_t rows = 0;
    while (rows < count && lines[rows].n && lines[rows].s[0] == '|')
        rows++;
    bool head = rows >= 2 && separator(lines[1]);
    jam_html_put(&pg->out, "<table>\n");
    for (size_t r = 0; r < rows; r++) {
        if (head && r == 1)
            continue;
        struct line c[16];
        size_t k = cells(lines[r], c, 16);
        const char *tag = head && r == 0 ? "th" : "td";
        jam_html_put(&pg->out, "<tr>");
        for (size_t j = 0; j < k; j++) {
            jam_html_putf(&pg->out, "<%s>", tag);
            inline_text(pg, c[j].s, c[j].n);
            jam_html_putf(&pg->out, "</%s>", tag);
        }
        jam_html_put(&pg->out, "</tr>\n");
    }
    jam_html_put(&pg->out, "</table>\n");
    return rows;
}

static size_t fence(struct page *pg, const struct line *lines, size_t count)
{
    size_t i = 1;
    jam_html_put(&pg->out, "<pre><code>");
    for (; i < count && !starts(lines[i].s, lines[i].n, "```"); i++) {
        jam_html_escaped_n(&pg->out, lines[i].s, lines[i].n, true);
        jam_html_put(&pg->out, "\n");
    }
    jam_html_put(&pg->out, "</code></pre>\n");
    return i < count ? i + 1 : i;
}

/* A heading's id: its words in lower case joined by '-'. */
static void heading(struct page *pg, struct line l, size_t level)
{
    const char *text = l.s + level;
    size_t n = l.n - level;
    while (n && *text == ' ') {
        text++;
        n--;
    }
    char id[96];
    size_t k = 0;
    for (size_t i = 0; i < n && k + 1 < sizeof id; i++) {
        char c = text[i];
        if (word_char(c))
            id[k++] = c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c;
        else if (k && id[k - 1] != '-')
            id[k++] = '-';
    }
    while (k && id[k - 1] == '-')
        k--;
    id[k] = '\0';
    jam_html_putf(&pg->out, "<h%zu id=\"%s\">", level, k ? id : "section");
    inline_text(pg, text, n);
    jam_html_putf(&pg->out, "</h%zu>\n", level);
}

static const char style[] =
    "table{font-size:.9rem}\n"
    "td img,td video{display:block}\n"
    "video{background:#000}\n";

enum jam_status jam_gallery_page(const char *markdown, size_t len,
                                 bool (*has)(void *ctx, const char *name), void *ctx,
                                 const struct jam_writer *to, char *why, size_t why_len)
{
    size_t count = 1;
    for (size_t i = 0; i < len; i++)
        count += markdown[i] == '\n';
    struct line *lines = malloc(count * sizeof *lines);
    if (!lines) {
        snprintf(why, why_len, "out of memory");
        return JAM_ENOMEM;
    }
    count = 0;
    for (size_t i = 0; i <= len;) {
        const char *nl = i < len ? memchr(markdown + i, '\n', len - i) : NULL;
        size_t end = nl ? (size_t)(nl - markdown) : len;
        lines[count++] = (struct line){ markdown + i, end - i };
        i = end + 1;
    }
    struct page pg = { .has = has, .ctx = ctx };
    const char *title = "jamscope gallery";
    char first[256];
    for (size_t i = 0; i < count; i++)
        if (starts(lines[i].s, lines[i].n, "# ")) {
            snprintf(first, sizeof first, "%.*s", (int)(lines[i].n - 2), lines[i].s + 2);
            title = first;
            break;
        }
    jam_html_page_head(&pg.out, title, style);
    jam_html_put(&pg.out, "<main>\n");
    for (size_t i = 0; i < count;) {
        struct line l = lines[i];
        size_t level = 0;
        while (level < l.n && level < 7 && l.s[level] == '#')
            level++;
        if (blank(l)) {
            i++;
        } else if (starts(l.s, l.n, "```")) {
            i += fence(&pg, lines + i, count - i);
        } else if (level >= 1 && level <= 6 && level < l.n && l.s[level] == ' ') {
            heading(&pg, l, level);
            i++;
        } else if (l.s[0] == '|') {
            i += table(&pg, lines + i, count - i);
        } else {
            /* A paragraph: its lines up to a blank one or another block. */
            size_t j = i;
            while (j < count && !blank(lines[j]) && !starts(lines[j].s, lines[j].n, "```") &&
                   lines[j].s[0] != '|' && lines[j].s[0] != '#')
                j++;
            if (j == i)
                j = i + 1;
            /* Its lines are one text: `code` and links may span them. */
            jam_html_put(&pg.out, "<p>");
            inline_text(&pg, l.s, (size_t)(lines[j - 1].s + lines[j - 1].n - l.s));
            jam_html_put(&pg.out, "</p>\n");
            i = j;
        }
    }
    jam_html_put(&pg.out, "</main>\n</body>\n</html>\n");
    free(lines);
    enum jam_status st = JAM_OK;
    struct jam_write_target out;
    jam_target_init(&out, to);
    if (pg.out.oom) {
        snprintf(why, why_len, "out of memory");
        st = JAM_ENOMEM;
    } else if (!jam_target_write(&out, pg.out.p, pg.out.len) || !jam_target_flush(&out)) {
        snprintf(why, why_len, "%s", jam_target_why(&out));
        st = JAM_EIO;
    }
    free(pg.out.p);
    return st;
}
