/*
 * The paper, verified: the report's content, the one source of `jamscope
 * report` and Python's jamscope.report.  It runs nothing of its own but
 * the paper's figures: the claims come in run (jam_claims_run), and each
 * of the paper's sections is set in order: the paper's figures
 * reproduced (computed here), and for each claim its statement, how it is
 * read, the verdict with the sizes tried, the counterexamples drawn as
 * small space-time figures, and the figure (here, and in the gallery)
 * that shows it.  A summary table comes first.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jamscope_render.h"

static void cited_anchors(jam_report *rep, const struct jam_claim *claims, unsigned count,
                          unsigned k);

static jam_ring *new_ring(size_t n)
{
    jam_ring *r;
    return jam_ring_create(n, &r) == JAM_OK ? r : NULL;
}

static jam_road *new_road(size_t n, size_t k)
{
    jam_road *r;
    return jam_road_create(n, k, &r) == JAM_OK ? r : NULL;
}

static const char *const section_title[7] = {
    NULL, NULL,
    "Section 2: slow particles on a ring",
    "Section 3: the unbounded lattice",
    "Section 4: speedy particles",
    "Section 5: the multi-row road",
    "Section 6: the passive tracer",
};

/* 0 holds or confirmed, 1 contradicted (or fails), 2 not tried. */
static int verdict_kind(const struct jam_claim *c)
{
    return !c->configs ? 2 : c->failed ? 1 : 0;
}

/* Grid rows the report draws: strings it owns until it is done. */
struct rows {
    char *row[48];
    char *label[48];
    size_t count;
};

static char *row_add(struct rows *r, const char *cells, const char *label)
{
    if (r->count == 48)
        return NULL;
    r->row[r->count] = strdup(cells);
    r->label[r->count] = strdup(label);
    return r->row[r->count++];
}

static void rows_free(struct rows *r)
{
    for (size_t i = 0; i < r->count; i++) {
        free(r->row[i]);
        free(r->label[i]);
    }
    r->count = 0;
}

static void ring_cells(const jam_ring *x, char *out)
{
    size_t n = jam_ring_sites(x);
    for (size_t i = 0; i < n; i++)
        out[i] = jam_ring_get(x, i) ? '1' : '0';
    out[n] = '\0';
}

static jam_ring *ring_of(const char *bits)
{
    size_t n = strlen(bits);
    jam_ring *x = new_ring(n);
    for (size_t i = 0; x && i < n; i++)
        jam_ring_set(x, i, bits[i] == '1');
    return x;
}

/* A ring's evolution under the slow rule: t = 0..steps. */
/* The rows t = 0..steps of a ring under the rule, labelled t=..; with
 * `tracer`, the forward tracer from site 0 marked at the start of each
 * step (orange on a particle, blue on an empty site). */
static void evolve_rows(struct rows *r, const char *bits, enum jam_rule rule, unsigned steps,
                        bool tracer)
{
    const struct jam_model model = { rule, false };
    jam_ring *x = ring_of(bits), *y = x ? new_ring(jam_ring_sites(x)) : NULL;
    struct jam_tracer tr = { JAM_FORWARD, 0, 0, 0 };
    char cells[96], name[16];
    for (unsigned t = 0; x && y && jam_ring_sites(x) < sizeof cells && t <= steps; t++) {
        ring_cells(x, cells);
        if (tracer)
            cells[tr.y] = cells[tr.y] == '1' ? '2' : '3';
        snprintf(name, sizeof name, "t=%u", t);
        row_add(r, cells, name);
        if (tracer)
            jam_tracer_step_ring(&tr, x);
        jam_model_step(&model, x, y);
        jam_ring_copy(x, y);
    }
    jam_ring_destroy(x);
    jam_ring_destroy(y);
}

/* Two rings' evolutions side by side. */
static void evolution_pair(jam_report *rep, const char *const bits[2],
                           const char *const labels[2], enum jam_rule rule, unsigned steps,
                           bool tracer, const char *caption)
{
    struct rows r[2];
    memset(r, 0, sizeof r);
    struct jam_report_grid g[2];
    for (int k = 0; k < 2; k++) {
        evolve_rows(&r[k], bits[k], rule, steps, tracer);
        g[k] = (struct jam_report_grid){ labels[k], r[k].count, (const char *const *)r[k].row,
                                         (const char *const *)r[k].label };
    }
    jam_report_grids(rep, g, 2, caption);
    rows_free(&r[0]);
    rows_free(&r[1]);
}

static void ring_evolution(jam_report *rep, const char *bits, unsigned steps,
                           const char *caption)
{
    struct rows r = { 0 };
    evolve_rows(&r, bits, JAM_RULE_SLOW, steps, false);
    struct jam_report_grid g = { NULL, r.count, (const char *const *)r.row,
                                 (const char *const *)r.label };
    jam_report_grids(rep, &g, 1, caption);
    rows_free(&r);
}

/* X, the printed formula's image and T*X. */
static void dual_formula(jam_report *rep, const char *bits, const char *caption)
{
    const struct jam_model dual = { JAM_RULE_SLOW, true };
    jam_ring *x = ring_of(bits), *f = x ? new_ring(jam_ring_sites(x)) : NULL,
             *d = f ? new_ring(jam_ring_sites(x)) : NULL;
    if (!d)
        goto done;
    jam_claim_paper_dual(x, f);
    jam_model_step(&dual, x, d);
    char cx[96], cf[96], cd[96];
    ring_cells(x, cx);
    ring_cells(f, cf);
    ring_cells(d, cd);
    const char *rows[3] = { cx, cf, cd };
    const char *labels[3] = { "X", "eq. 1D-map-dual", "T*X = (T X*)*" };
    struct jam_report_grid g = { NULL, 3, rows, labels };
    jam_report_grids(rep, &g, 1, caption);
done:
    jam_ring_destroy(x);
    jam_ring_destroy(f);
    jam_ring_destroy(d);
}

/* The pattern on the empty line with its two tagged particles ('2'),
 * steps t = 0..steps (the window wide enough for the particles to stay
 * in it: they move at most one site a step). */
static void line_tags(jam_report *rep, const struct jam_claim_config *cfg, unsigned steps,
                      const char *caption)
{
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    size_t len = strlen(cfg->bits), w = len + steps + 2;
    jam_ring *x = new_ring(w), *y = new_ring(w);
    struct rows r = { 0 };
    size_t tag[2] = { cfg->a, cfg->b };
    char cells[128], name[16];
    for (size_t i = 0; x && i < len; i++)
        jam_ring_set(x, i, cfg->bits[i] == '1');
    for (unsigned t = 0; x && y && w < sizeof cells && t <= steps; t++) {
        ring_cells(x, cells);
        cells[tag[0]] = cells[tag[1]] = '2';
        snprintf(name, sizeof name, "t=%u", t);
        row_add(&r, cells, name);
        for (int i = 0; i < 2; i++)
            tag[i] += !jam_ring_get(x, tag[i] + 1);
        jam_model_step(&slow, x, y);
        jam_ring_copy(x, y);
    }
    struct jam_report_grid g = { NULL, r.count, (const char *const *)r.row,
                                 (const char *const *)r.label };
    char legend[640];
    snprintf(legend, sizeof legend, "%s.  Orange: the two tagged particles.", caption);
    jam_report_grids(rep, &g, 1, legend);
    rows_free(&r);
    jam_ring_destroy(x);
    jam_ring_destroy(y);
}

static jam_road *road_of(const char *text)
{
    jam_road *r = NULL;
    return jam_road_from_spec(text, 0, 0, &r, NULL, 0) == JAM_OK ? r : NULL;
}

static void road_rows(const jam_road *r, struct rows *out, const jam_road *other)
{
    size_t n = jam_road_sites(r), k = jam_road_rows(r);
    char cells[40], name[24];
    for (size_t y = 0; y < k && n < sizeof cells; y++) {
        for (size_t x = 0; x < n; x++) {
            bool here = jam_road_get(r, x, y);
            bool differs = other && here != jam_road_get(other, x, y);
            cells[x] = differs ? (here ? '2' : '3') : here ? '1' : '0';
        }
        cells[n] = '\0';
        snprintf(name, sizeof name, "y=%zu", y);
        row_add(out, cells, name);
    }
}

/* X, T*X = (T X*)* and M T M X under the claim's reading; the sites where
 * the last two differ marked. */
static void road_mirror(jam_report *rep, unsigned id, const char *text, const char *caption)
{
    struct jam_road_rules rules, dual;
    jam_claim_road_rules(id, &rules);
    dual = rules;
    dual.dual = true;
    jam_road *x = road_of(text);
    if (!x)
        return;
    size_t n = jam_road_sites(x), k = jam_road_rows(x);
    jam_road *a = new_road(n, k), *b = new_road(n, k), *m = new_road(n, k);
    if (a && b && m) {
        jam_road_step(&dual, x, a, NULL);
        for (size_t y = 0; y < k; y++)
            for (size_t i = 0; i < n; i++)
                jam_road_set(m, n - 1 - i, k - 1 - y, jam_road_get(x, i, y));
        jam_road_step(&rules, m, b, NULL);
        for (size_t y = 0; y < k; y++)
            for (size_t i = 0; i < n; i++)
                jam_road_set(m, n - 1 - i, k - 1 - y, jam_road_get(b, i, y));
        struct rows rx = { 0 }, ra = { 0 }, rm = { 0 };
        road_rows(x, &rx, NULL);
        road_rows(a, &ra, NULL);
        road_rows(m, &rm, a);
        struct jam_report_grid g[3] = {
            { "X", rx.count, (const char *const *)rx.row, (const char *const *)rx.label },
            { "T*X = (T X*)*", ra.count, (const char *const *)ra.row,
              (const char *const *)ra.label },
            { "M T M X", rm.count, (const char *const *)rm.row, (const char *const *)rm.label },
        };
        char legend[640];
        snprintf(legend, sizeof legend, "%s.  Orange: a particle of M T M X where T*X has "
                 "none; blue: an empty site of M T M X where T*X has a particle.", caption);
        jam_report_grids(rep, g, 3, legend);
        rows_free(&rx);
        rows_free(&ra);
        rows_free(&rm);
    }
    jam_road_destroy(x);
    jam_road_destroy(a);
    jam_road_destroy(b);
    jam_road_destroy(m);
}

/* The steps worth showing of a ring: to the periodic regime and once
 * round a short period. */
static unsigned ring_steps(const char *bits)
{
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    jam_ring *x = ring_of(bits);
    uint64_t mu = 0, lambda = 0;
    if (x)
        jam_cycle_find(&slow, x, 4096, &mu, &lambda);
    jam_ring_destroy(x);
    uint64_t t = mu + (lambda < 4 ? lambda : 4);
    return (unsigned)(t < 3 ? 3 : t > 12 ? 12 : t);
}

static void draw_example(jam_report *rep, unsigned id, const struct jam_claim_config *cfg,
                         const char *which, const char *text)
{
    char caption[320];
    snprintf(caption, sizeof caption, "%s: %s", which, text);
    switch (jam_claim_topic(id)) {
    case JAM_TOPIC_RING:
        if (cfg->kind == JAM_CONFIG_RING)
            ring_evolution(rep, cfg->bits, ring_steps(cfg->bits), caption);
        return;
    case JAM_TOPIC_DUAL_FORMULA:
        if (cfg->kind == JAM_CONFIG_RING)
            dual_formula(rep, cfg->bits, caption);
        return;
    case JAM_TOPIC_LINE_TAGS:
        if (cfg->kind == JAM_CONFIG_LINE)
            line_tags(rep, cfg, (unsigned)(2 * strlen(cfg->bits) < 8 ? 2 * strlen(cfg->bits)
                                                                      : 8),
                      caption);
        return;
    case JAM_TOPIC_ROAD_MIRROR:
        if (cfg->kind == JAM_CONFIG_ROAD)
            road_mirror(rep, id, cfg->bits, caption);
        return;
    case JAM_TOPIC_OTHER:
        break;
    }
    jam_report_text(rep, caption, false);
}

/* The paper's Fig. 1D-ex-fig (slow) or 1D-ex-fig-speedy: N = 13, two
 * initial configurations, t = 0..7. */
static void paper_figure(jam_report *rep, enum jam_rule rule, const char *caption)
{
    static const char *const inits[2] = { "0011011100010", "1011011100110" };
    static const char *const labels[2] = { "(a) m = 6, N = 13", "(b) m = 8, N = 13" };
    evolution_pair(rep, inits, labels, rule, 7, false, caption);
}

/* The paper's two N = 8 tracer examples: the forward tracer marked at the
 * start of each step (orange on a particle, blue on an empty site), then
 * it jumps and the flow steps. */
static void tracer_examples(jam_report *rep)
{
    static const char *const inits[2] = { "01011111", "01111011" };
    static const char *const labels[2] = { "from 01011111", "from 01111011" };
    evolution_pair(rep, inits, labels, JAM_RULE_SLOW, 9, true,
                   "The forward tracer from site 0 (orange on a particle, blue on an empty "
                   "site), t = 0..9: from 01011111 it settles to one site a step; from "
                   "01111011 its jumps repeat 2, 2, 1 (speed 5/3).");
}

/* A figure of `plot`'s, drawn in place; false if it could not be made. */
static bool inline_plot(jam_report *rep, const char *name, const char *caption)
{
    struct jam_figure_config cfg;
    jam_figure_config_defaults(&cfg);
    jam_figure *fig = NULL;
    char why[200];
    bool ok = jam_figure_kind_from_name(name, &cfg.kind) == JAM_OK &&
              jam_figure_create(&cfg, NULL, &fig, why, sizeof why) == JAM_OK;
    if (ok)
        jam_report_plot(rep, jam_figure_plot(fig), caption);
    jam_figure_destroy(fig);
    return ok;
}

static bool section_figures(jam_report *rep, unsigned section)
{
    if (section == 2) {
        jam_report_text(rep, "The paper's Fig. 1D-ex-fig, recomputed (time runs down; a dark "
                        "cell is a particle):", false);
        paper_figure(rep, JAM_RULE_SLOW, "Fig. 1D-ex-fig: two examples of the dynamics of the "
                     "model with slow particles: (a) m = 6, N = 13, rho = 6/13 < 1/2; (b) m = 8, "
                     "N = 13, rho = 8/13 > 1/2.  Equal site by site to the paper's figure "
                     "(tests/golden).");
        return inline_plot(rep, "fundamental", "Fig. av-speed-den: the average velocity and "
                           "the flow against the density, measured on rings of 1000 sites "
                           "(5 configurations a density), against min(1, 1/rho - 1).");
    }
    if (section == 4)
        paper_figure(rep, JAM_RULE_SPEEDY, "Fig. 1D-ex-fig-speedy: two examples of the "
                     "dynamics of the model with speedy particles: (a) m = 6, N = 13; (b) "
                     "m = 8, N = 13.  Equal site by site to the paper's figure.");
    return true;
}

/* The figure that goes with a claim, drawn once in the report. */
static bool claim_figure(jam_report *rep, const struct jam_claim *c, bool drawn[4])
{
    static const struct { const char *text, *plot, *caption; } figs[4] = {
        { "slow: longest transient", "transient", "The transient against the number of "
          "particles m on rings of 60 sites: the longest one is min(m, N-m) - 1, under the "
          "theorem's bound min(m, N-m)." },
        { "slow: free particles never decrease", "variational", "The variational principle: "
          "the average velocity v(t) of many configurations of density 0.4 (400 sites) "
          "never decreases and reaches min(1, 1/rho - 1)." },
        { "tracer: backward speed", "tracer", "Tracer speeds against the density (rings of "
          "1000 sites), with the flow and against it, against Theorem tr-th." },
        { NULL, NULL, NULL },
    };
    for (int i = 0; figs[i].text; i++)
        if (!drawn[i] && strncmp(c->text, figs[i].text, strlen(figs[i].text)) == 0) {
            drawn[i] = true;
            return inline_plot(rep, figs[i].plot, figs[i].caption);
        }
    return true;
}

static void summary(jam_report *rep, const struct jam_claim *claims, unsigned count)
{
    size_t rows = count + 1;
    const char **cells = calloc(rows * 4, sizeof *cells);
    int *kinds = calloc(rows, sizeof *kinds);
    char (*sizes)[96] = calloc(rows, sizeof *sizes);
    if (!cells || !kinds || !sizes)
        goto done;
    cells[0] = "claim";
    cells[1] = "source";
    cells[2] = "sizes tried";
    cells[3] = "verdict";
    size_t i = 1;
    for (unsigned section = 2; section <= 6; section++)
        for (unsigned k = 0; k < count; k++) {
            const struct jam_claim *c = &claims[k];
            if (c->section != section)
                continue;
            jam_claim_sizes(c, false, sizes[i], sizeof sizes[i]);
            cells[4 * i] = c->text;
            cells[4 * i + 1] = c->source;
            cells[4 * i + 2] = sizes[i];
            cells[4 * i + 3] = jam_claim_verdict(c);
            kinds[i] = verdict_kind(c);
            i++;
        }
    static const double widths[4] = { 0.46, 0.2, 0.2, 0.14 };
    jam_report_table(rep, i, 4, widths, cells, kinds);
done:
    free(cells);
    free(kinds);
    free(sizes);
}

static bool write_report(jam_report *rep, const struct jam_claims_options *opt,
                         const struct jam_claim *claims, unsigned count)
{
    char buf[640];
    jam_report_heading(rep, 2, "M. Blank, Variational principles in the analysis of traffic "
                       "flows (2000): the paper, verified");
    snprintf(buf, sizeof buf, "Written by jamscope %s (jamscope report).  Every claim below "
             "was checked on every configuration of every ring of 1..%u sites (the tracer's "
             "up to %u, every starting site), %son windows of the unbounded line, and on "
             "every road of up to 16 sites; the same run as `jamscope check --max-n %u%s`.",
             jam_version(), opt->max_n, opt->tracer_max_n,
             opt->random ? "on random rings of up to 100003 sites, " : "", opt->max_n,
             opt->random ? "" : " --no-random");
    jam_report_text(rep, buf, false);
    jam_report_text(rep, "A claim that holds mathematically reads holds; a statement of the "
                    "paper reads confirmed or contradicted (measurement against the paper); "
                    "a measurement of ours stated as a formula reads holds or differs.  A "
                    "contradicted claim shows its smallest counterexample and, where that one "
                    "is degenerate, the first clear one (N >= 3, a particle and a hole; a "
                    "monotone quantity falling before its maximum).  Where the paper can be "
                    "read more than one way, each claim states the reading used; the road's "
                    "claims are checked under four readings side by side.", false);
    summary(rep, claims, count);

    bool drawn[4] = { false, false, false, false };
    for (unsigned section = 2; section <= 6; section++) {
        snprintf(buf, sizeof buf, "section-%u", section);
        jam_report_anchor(rep, buf);
        jam_report_heading(rep, 1, section_title[section]);
        if (!section_figures(rep, section))
            return false;
        for (unsigned k = 0; k < count; k++) {
            const struct jam_claim *c = &claims[k];
            if (c->section != section)
                continue;
            jam_claim_anchor(claims, k, buf, sizeof buf);
            jam_report_anchor(rep, buf);
            cited_anchors(rep, claims, count, k);
            jam_report_heading(rep, 2, c->text);
            jam_report_text(rep, c->statement ? c->statement : c->source, false);
            if (c->reading) {
                snprintf(buf, sizeof buf, "Read as: %s.", c->reading);
                jam_report_text(rep, buf, false);
            }
            char sizes[96];
            jam_claim_sizes(c, false, sizes, sizeof sizes);
            snprintf(buf, sizeof buf, "%s: %s; %llu %s tried.", jam_claim_verdict(c), sizes,
                     (unsigned long long)c->configs,
                     c->on_line ? "runs" : "configurations or steps");
            jam_report_verdict(rep, buf, verdict_kind(c));
            if (c->failed) {
                bool same = !c->clear_found || strcmp(c->clear, c->example) == 0;
                draw_example(rep, k, &c->smallest, same && c->clear_found
                             ? "The smallest counterexample, also a clear one"
                             : "The smallest counterexample", c->example);
                if (!same)
                    draw_example(rep, k, &c->clearest, "A clear counterexample", c->clear);
            } else if (c->note[0]) {
                snprintf(buf, sizeof buf, "Measured: %s.", c->note);
                jam_report_text(rep, buf, false);
            }
            if (!claim_figure(rep, c, drawn))
                return false;
            if (strncmp(c->text, "tracer: N=8", 11) == 0)
                tracer_examples(rep);
            if (c->gallery) {
                snprintf(buf, sizeof buf, "Illustrated in the gallery: images/%s.", c->gallery);
                jam_report_text(rep, buf, false);
            }
        }
    }
    return true;
}


/* A source's label: "Theorem 1D-th" -> "1D-th"; a longer source as a
 * whole ("proof of tr-th" -> "proof-of-tr-th"); only id characters. */
static void source_label(const char *source, char *out, size_t len)
{
    static const char *const kinds[] = { "Theorem ", "Lemma ", "Prop. ", "Proposition ",
                                         "Corollary ", "Remark ", "eq. " };
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        size_t k = strlen(kinds[i]);
        if (strncmp(source, kinds[i], k) == 0 && !strchr(source + k, ' ')) {
            source += k;
            break;
        }
    }
    size_t n = 0;
    for (const char *s = source; *s && n + 1 < len; s++) {
        char c = *s;
        if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
            c == '-')
            out[n++] = c;
        else if ((c == ' ' || c == ',' || c == '.') && n && out[n - 1] != '-')
            out[n++] = '-';
    }
    while (n && out[n - 1] == '-')
        n--;
    if (len)
        out[n] = '\0';
}

/* The paper's label cited at p ("Proposition var-pr" -> "var-pr"): its
 * length in label[], or 0 where p cites none. */
static size_t cited_label(const char *p, char *label, size_t len)
{
    static const char *const kinds[] = { "Theorem ", "Lemma ", "Proposition ", "Prop. ",
                                         "Corollary " };
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        size_t kl = strlen(kinds[i]), n = 0;
        if (strncmp(p, kinds[i], kl) != 0)
            continue;
        for (const char *q = p + kl; n + 1 < len && *q; q++) {
            char c = *q;
            if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '-'))
                break;
            label[n++] = c;
        }
        while (n && label[n - 1] == '-')
            n--;
        label[n] = '\0';
        return n >= 3 && strchr(label, '-') ? n : 0;
    }
    return 0;
}

/* Whether `text`, up to `end` (NULL: all of it), cites `label`. */
static bool cites(const char *text, const char *end, const char *label)
{
    char other[64];
    for (const char *p = text; p && *p && (!end || p < end); p++)
        if (cited_label(p, other, sizeof other) && strcmp(other, label) == 0)
            return true;
    return false;
}

/* The labels claim k's statement cites that no claim has as its source
 * and nothing before cites ("and Proposition var-pr"): more anchors of
 * k's heading, so that every statement the paper labels can be linked. */
static void cited_anchors(jam_report *rep, const struct jam_claim *claims, unsigned count,
                          unsigned k)
{
    const char *text = claims[k].statement;
    char label[64], source[96];
    for (const char *p = text; p && *p; p++) {
        if (!cited_label(p, label, sizeof label) || cites(text, p, label))
            continue;
        bool taken = false;
        for (unsigned c = 0; c < count && !taken; c++) {
            source_label(claims[c].source, source, sizeof source);
            taken = strcmp(source, label) == 0 || (c < k && cites(claims[c].statement, NULL,
                                                                   label));
        }
        if (!taken)
            jam_report_anchor(rep, label);
    }
}

void jam_claim_anchor(const struct jam_claim *claims, unsigned i, char *id, size_t len)
{
    char mine[96], other[96];
    source_label(claims[i].source, mine, sizeof mine);
    unsigned before = 0;
    for (unsigned j = 0; j < i; j++) {
        source_label(claims[j].source, other, sizeof other);
        before += strcmp(mine, other) == 0;
    }
    if (before)
        snprintf(id, len, "%s-%u", mine[0] ? mine : "claim", before + 1);
    else
        snprintf(id, len, "%s", mine[0] ? mine : "claim");
}

enum jam_status jam_report_paper(FILE *fp, const struct jam_claims_options *opt,
                                 const struct jam_claim *claims, unsigned count, char *why,
                                 size_t why_len)
{
    struct jam_writer w = jam_writer_of_file(fp);
    return jam_report_paper_to(&w, JAM_FORMAT_PDF, opt, claims, count, why, why_len);
}

enum jam_status jam_report_paper_to(const struct jam_writer *to, enum jam_format format,
                                    const struct jam_claims_options *opt,
                                    const struct jam_claim *claims, unsigned count, char *why,
                                    size_t why_len)
{
    jam_report *rep;
    const char *title = "jamscope: the paper, verified";
    if (format != JAM_FORMAT_PDF && format != JAM_FORMAT_HTML) {
        snprintf(why, why_len, "the report is a PDF or an HTML page");
        return JAM_EINVAL;
    }
    snprintf(why, why_len, "out of memory");
    if ((format == JAM_FORMAT_HTML ? jam_report_create_html_to(to, title, &rep)
                                   : jam_report_create_to(to, title, &rep)) != JAM_OK)
        return JAM_ENOMEM;
    bool ok = write_report(rep, opt, claims, count);
    enum jam_status st = jam_report_finish(rep, why, why_len);
    if (st == JAM_OK && !ok) {
        snprintf(why, why_len, "out of memory");
        st = JAM_ENOMEM;
    }
    return st;
}
