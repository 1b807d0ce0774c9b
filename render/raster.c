/*
 * Space-time diagram rows from frames (see raster.h).
 *
 * Cell mode (scale s >= 1): every cell becomes s x s pixels of its class's
 * palette entry; grid lines, when asked for and s >= 4, take the first
 * pixel row and column of every cell but the first.  The two-colour styles
 * at scale 1 pack the bit row straight into PNG bytes.
 *
 * Area mode (scale 0): pixel (i, j) is the exact area-weighted fraction of
 * moving and of blocked particles over the cells it covers.  In units where
 * a cell is W/g wide and a pixel N/g (g = gcd(N, W)), every overlap is an
 * integer, and the same holds in time; a pixel's total area is
 * pix_u * pixh_u.  Fully covered cells are counted with popcount over the
 * bit row, partly covered ones with their overlap, so nothing is dropped and
 * nothing aliases.  Only one accumulator row is open at a time, because
 * frames arrive in order: memory is O(W + N / 64 log(T / H)), the log for
 * the bit planes that count many frames a pixel row (planes_add).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "raster.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__POPCNT__) && \
    !defined(__clang__)
#define JAM_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define JAM_POPCNT_CLONES
#endif

/* The set bits of n whole words: with AVX-512's vector popcount (Zen 4
 * and later, Ice Lake and later) eight words an instruction, where a pixel
 * column spans many words (a million sites into a thousand columns). */
#if defined(__x86_64__) && defined(__GNUC__)
#define JAM_VPOPCNT 1
__attribute__((target("avx512f,avx512vpopcntdq"))) static uint64_t
words_popcount_vp(const uint64_t *w, size_t n)
{
    uint64_t c = 0;
    for (size_t i = 0; i < n; i++)
        c += (uint64_t)__builtin_popcountll(w[i]);
    return c;
}
/* acc[i] += (the set bits of w[i]) << 16 | (those below bit cut[i]): a
 * frame's words counted in place, with the bits of each word a pixel
 * column's edge cuts (at most one a word) that lie left of the edge.
 * Both in one pass: gathering the cut words apart cost as much again. */
__attribute__((target("avx512f,avx512bw,avx512vpopcntdq"))) static void
words_count_cut_vp(const uint64_t *w, const uint8_t *cut, uint32_t *acc, size_t n)
{
    const __m512i ones = _mm512_set1_epi64(-1);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        __m512i x = _mm512_loadu_si512(w + i);
        __m512i pos = _mm512_cvtepu8_epi64(_mm_loadl_epi64((const __m128i *)(cut + i)));
        __m512i low = _mm512_andnot_si512(_mm512_sllv_epi64(ones, pos), x);
        __m512i c = _mm512_add_epi64(_mm512_slli_epi64(_mm512_popcnt_epi64(x), 16),
                                     _mm512_popcnt_epi64(low));
        __m256i a = _mm256_loadu_si256((const __m256i *)(acc + i));
        _mm256_storeu_si256((__m256i *)(acc + i),
                            _mm256_add_epi32(a, _mm512_cvtepi64_epi32(c)));
    }
    for (; i < n; i++)
        acc[i] += ((uint32_t)__builtin_popcountll(w[i]) << 16) +
                  (uint32_t)__builtin_popcountll(w[i] & ~(~UINT64_C(0) << cut[i]));
}
/* The same where no edge cuts a word (columns of whole words). */
__attribute__((target("avx512f,avx512vpopcntdq"))) static void
words_count_whole_vp(const uint64_t *w, uint32_t *acc, size_t n)
{
    for (size_t i = 0; i < n; i++)
        acc[i] += (uint32_t)__builtin_popcountll(w[i]) << 16;
}
static void words_count_vp(const uint64_t *w, const uint8_t *cut, uint32_t *acc, size_t n)
{
    if (cut)
        words_count_cut_vp(w, cut, acc, n);
    else
        words_count_whole_vp(w, acc, n);
}
/* words_count_cut_vp of occ & mov into mv and of occ & ~mov into bk, in
 * one pass over the two rows (cut NULL: no edge cuts a word): the styles
 * that draw moving and blocked particles apart, at about the cost of the
 * one count of the styles that do not. */
__attribute__((target("avx512f,avx512bw,avx512vpopcntdq"))) static void
words_count_split_vp(const uint64_t *occ, const uint64_t *mov, const uint8_t *cut,
                     uint32_t *mv, uint32_t *bk, size_t n)
{
    const __m512i ones = _mm512_set1_epi64(-1);
    const __m128i none = _mm_setzero_si128(); /* a cut at 0: none */
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        __m512i x = _mm512_loadu_si512(occ + i), m = _mm512_loadu_si512(mov + i);
        __m512i xm = _mm512_and_si512(x, m), xb = _mm512_andnot_si512(m, x);
        __m128i c8 = cut ? _mm_loadl_epi64((const __m128i *)(cut + i)) : none;
        __m512i left = _mm512_sllv_epi64(ones, _mm512_cvtepu8_epi64(c8));
        __m512i cm = _mm512_add_epi64(_mm512_slli_epi64(_mm512_popcnt_epi64(xm), 16),
                                      _mm512_popcnt_epi64(_mm512_andnot_si512(left, xm)));
        __m512i cb = _mm512_add_epi64(_mm512_slli_epi64(_mm512_popcnt_epi64(xb), 16),
                                      _mm512_popcnt_epi64(_mm512_andnot_si512(left, xb)));
        __m256i a = _mm256_loadu_si256((const __m256i *)(mv + i));
        _mm256_storeu_si256((__m256i *)(mv + i), _mm256_add_epi32(a, _mm512_cvtepi64_epi32(cm)));
        a = _mm256_loadu_si256((const __m256i *)(bk + i));
        _mm256_storeu_si256((__m256i *)(bk + i), _mm256_add_epi32(a, _mm512_cvtepi64_epi32(cb)));
    }
    for (; i < n; i++) {
        uint64_t xm = occ[i] & mov[i], xb = occ[i] & ~mov[i];
        uint64_t left = cut ? ~(~UINT64_C(0) << cut[i]) : 0;
        mv[i] += ((uint32_t)__builtin_popcountll(xm) << 16) +
                 (uint32_t)__builtin_popcountll(xm & left);
        bk[i] += ((uint32_t)__builtin_popcountll(xb) << 16) +
                 (uint32_t)__builtin_popcountll(xb & left);
    }
}
#else
#define JAM_VPOPCNT 0
#endif

/* 64 bits a word and frame in 16 bits: 1023 frames. */
#define WORDS_MAX_FRAMES 1023

/* The cells under one pixel column, in area mode: the partly covered cells
 * first and last with their overlaps, the fully covered ones between. */
struct column {
    uint64_t first, last;        /* cells; first == last: inside one cell */
    uint64_t w_first, w_last;    /* overlaps, in units */
};

struct raster {
    struct jam_raster_layout lay;
    const struct jam_diagram_options *opt;
    size_t sites;
    size_t panels;              /* rows drawn side by side */
    uint64_t panel_w, pitch;    /* pixels of a panel; panel + gap */
    uint64_t frames, seen;      /* frames announced and received */
    uint64_t rows_out;          /* image rows emitted */
    uint8_t *row;               /* one packed image row */
    uint8_t *grid_row;          /* the packed row of a horizontal grid line */
    uint8_t *px;                /* one unpacked row: entry or grey per pixel */
    uint8_t *mark;              /* tracer k + 1 on a pixel of this row, or 0 */
    uint8_t *scratch;           /* a packed row with tracers drawn */
    uint8_t *cell;              /* per cell: entry or grey (cell mode) */
    uint8_t *occ;               /* density style: occupancy per cell */
    uint8_t *grey;              /* density style: grey level per count */
    /* area mode */
    uint64_t cell_u, pix_u, row_u, pixh_u;
    struct column *cols;        /* per pixel column: the cells it covers */
    uint64_t *h_mov, *h_blk;    /* this frame's horizontal sums per pixel */
    uint64_t *a_mov, *a_blk;    /* the open pixel row's accumulators */
    uint64_t *blocked;          /* scratch bit row */
    /* Frames wholly inside the open pixel row, counted per cell in bit
     * planes (see planes_add); planes == 0 where that does not pay. */
    unsigned planes;
    uint64_t *plane;            /* [moving or occupied, blocked][panel][plane][word] */
    uint64_t counted;           /* frames in the planes */
    bool planes_split;          /* some of them went to the blocked planes */
    uint64_t *h_plane;          /* one plane's horizontal sums */
    size_t stride;
    bool vp;                    /* AVX-512's vector popcount is there */
    /* Columns of whole cells spanning many words: frames wholly inside
     * the open pixel row are counted a word at a time (wcount, vectorised:
     * words_count_vp), and where a column's edge cuts a word (at bit
     * cut[word], 0: none), that word's bits left of the edge, so the
     * column left of it gets those and the column right of it the rest;
     * summed per column once a pixel row, or every WORDS_MAX_FRAMES
     * frames, before the 16-bit halves of wcount can overflow. */
    bool words;
    bool wsplit;                /* moving and blocked apart: wcount's two sets */
    uint32_t *wcount;           /* [moving or occupied, blocked][panel][word]:
                                 * set bits << 16 | left of the cut */
    uint8_t *cut;               /* [word] */
    bool cuts;                  /* some edge cuts a word */
    uint64_t wcounted;
};

static uint64_t gcd(uint64_t a, uint64_t b)
{
    while (b) {
        uint64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

static void pack(const struct raster *r, uint8_t *out);

static enum jam_status refuse(enum jam_status *status, enum jam_status st,
                              char *why, size_t len, const char *msg)
{
    *status = st;
    if (why && msg)
        snprintf(why, len, "%s", msg);
    return st;
}

/* The area mode's exact size, for densities; NULL: the image's. */
struct area_size {
    uint64_t panel_width, height;
};

static struct raster *raster_new(const struct jam_diagram_options *o, size_t sites,
                                 size_t rows, uint64_t frames, size_t tracers,
                                 const struct area_size *area, enum jam_status *status,
                                 char *why, size_t why_len);

struct raster *jam_raster_create(const struct jam_diagram_options *o, size_t sites,
                             size_t rows, uint64_t frames, size_t tracers,
                             enum jam_status *status, char *why, size_t why_len)
{
    return raster_new(o, sites, rows, frames, tracers, NULL, status, why, why_len);
}

struct raster *jam_raster_create_densities(size_t sites, size_t rows, uint64_t frames,
                                           uint64_t panel_width, uint64_t height,
                                           enum jam_status *status, char *why,
                                           size_t why_len)
{
    static const struct jam_diagram_options paper = { .style = JAM_STYLE_PAPER, .window = 1 };
    const struct area_size area = { panel_width, height };
    if (!sites || !frames || !panel_width || !height) {
        refuse(status, JAM_EINVAL, why, why_len, "the diagram and the array need sizes of "
               "at least 1");
        return NULL;
    }
    return raster_new(&paper, sites, rows, frames, 0, &area, status, why, why_len);
}

/* The image's layout (size, scale, pixel format, row bytes) for the
 * diagram, and whether its rows fit in memory; false with *status and
 * why[] when it cannot be drawn. */
static bool layout_for(const struct jam_diagram_options *o, size_t sites, size_t rows,
                       uint64_t frames, size_t tracers, const struct area_size *area,
                       struct jam_raster_layout *out, enum jam_status *status, char *why,
                       size_t why_len)
{
    *out = (struct jam_raster_layout){ .palette = jam_palette_of(o->style), .tracers = tracers,
                                 .panels = rows ? rows : 1 };
    if (tracers > TRACER_COLOURS) {
        refuse(status, JAM_ERANGE, why, why_len, "at most 8 tracers can be drawn");
        return false;
    }
    /* A road's flow style adds the lane-change colour; tracers follow. */
    bool lane_colour = out->panels > 1 && o->style == JAM_STYLE_FLOW;
    out->tracer_base = out->palette->count + (lane_colour ? 1u : 0u);
    out->entries = out->tracer_base + (unsigned)tracers;
    if (area) {
        uint64_t gaps = (out->panels - 1) * JAM_PANEL_GAP, total;
        if (__builtin_mul_overflow(area->panel_width, (uint64_t)out->panels, &total) ||
            total > (UINT64_C(1) << 40) || area->height > (UINT64_C(1) << 40)) {
            refuse(status, JAM_ERANGE, why, why_len, "the array would be too large");
            return false;
        }
        out->width = total + gaps;
        out->panel_width = area->panel_width;
        out->height = area->height;
        out->scale = 0;
    } else {
        *status = jam_diagram_geometry(o, sites, out->panels, frames, &out->width,
                                       &out->panel_width, &out->height, &out->scale, why,
                                       why_len);
        if (*status != JAM_OK)
            return false;
    }
    out->grid = out->scale >= 4 && o->grid;
    if (area) {
        out->format = RASTER_DENSITY;
    } else if (out->scale == 0) {
        out->format = out->palette->grey && !tracers ? RASTER_GREY8 : RASTER_RGB8;
    } else if (o->style == JAM_STYLE_DENSITY) {
        out->format = tracers ? RASTER_RGB8 : RASTER_GREY8;
    } else if (out->palette->grey && !out->grid && !tracers && out->panels == 1) {
        out->format = RASTER_GREY1;
    } else {
        out->format = RASTER_INDEXED;
    }
    out->bit_depth = out->format == RASTER_GREY1 ? 1
                    : out->format == RASTER_INDEXED ? (out->entries <= 2 ? 1
                                                      : out->entries <= 4 ? 2 : 4)
                    : out->format == RASTER_DENSITY ? 64 : 8;
    uint64_t bits = out->width * out->bit_depth * (out->format == RASTER_RGB8 ? 3 : 1);
    out->row_bytes = (size_t)((bits + 7) / 8);
    /* What the rows below take, before any of it is allocated: the row
     * buffers, a byte a pixel, and the cells (cell mode) or the exact
     * accumulators (area mode); at most half the machine's memory. */
    uint64_t need = (bits + 7) / 8 * (1 + (o->grid ? 1 : 0) + (tracers ? 1 : 0)) +
                    out->width * (1 + (tracers ? 1 : 0)) +
                    (out->scale ? (uint64_t)sites * out->panels * (o->style == JAM_STYLE_DENSITY ? 2 : 1)
                               : out->width * (sizeof(struct column) + 4 * sizeof(uint64_t)));
    uint64_t have = jam_physical_memory(), half = have ? have / 2 : UINT64_MAX;
    if (need > half) {
        *status = JAM_ENOMEM;
        snprintf(why, why_len, "a %llu x %llu-pixel image needs %llu MiB for its rows, more "
                 "than half this machine's %llu MiB; use --width/--height or a smaller "
                 "--scale", (unsigned long long)out->width, (unsigned long long)out->height,
                 (unsigned long long)(need >> 20), (unsigned long long)(half >> 19));
        return false;
    }

    return true;
}

/* Cell mode: the panels' cells, the density style's windows, the grid
 * row. */
static bool alloc_cells(struct raster *r, const struct jam_diagram_options *o)
{
    const struct jam_raster_layout lay = r->lay;
    const size_t sites = r->sites;
    bool ok = true;
    r->cell = calloc(sites * lay.panels, 1);
    bool density = o->style == JAM_STYLE_DENSITY;
    size_t span = 2 * (size_t)o->window + 1;
    r->occ = density ? calloc(sites, 1) : NULL;
    r->grey = density ? calloc(span + 1, 1) : NULL;
    for (size_t c = 0; r->grey && c <= span; c++)
        r->grey[c] = (uint8_t)((255 * (span - c) * 2 + span) / (2 * span));
    r->grid_row = lay.grid ? calloc(lay.row_bytes + 8, 1) : NULL;
    ok = ok && r->cell && (!density || (r->occ && r->grey)) &&
         (!lay.grid || r->grid_row);
    if (ok && lay.grid) {
        memset(r->px, (int)lay.palette->grid, (size_t)lay.width);
        pack(r, r->grid_row);
    }
    return ok;
}

/* Area mode: each pixel column's cells and weights, the exact
 * accumulators, and the counters by word or in bit planes. */
static bool alloc_area(struct raster *r, const struct jam_diagram_options *o,
                       enum jam_status *status, char *why, size_t why_len)
{
    const struct jam_raster_layout lay = r->lay;
    const size_t sites = r->sites;
    const uint64_t frames = r->frames;
    bool ok = true;
    uint64_t g = gcd(sites, lay.panel_width), gh = gcd(frames, lay.height);
    r->cell_u = lay.panel_width / g;
    r->pix_u = sites / g;
    r->row_u = lay.height / gh;
    r->pixh_u = frames / gh;
    uint64_t total;
    if (__builtin_mul_overflow(r->pix_u, r->pixh_u, &total) || total >> 54) {
        refuse(status, JAM_ERANGE, why, why_len,
               "the diagram's size and the image's have too few common "
               "factors to average exactly; choose --width/--height that "
               "divide N and T+1");
        return false;
    }
    size_t w = (size_t)lay.width;
    r->cols = calloc(w, sizeof *r->cols);
    for (size_t i = 0; r->cols && i < (size_t)lay.panel_width; i++) {
        uint64_t lo = i * r->pix_u, hi = lo + r->pix_u;
        struct column *c = &r->cols[i];
        c->first = lo / r->cell_u;
        c->last = (hi - 1) / r->cell_u;
        c->w_first = c->first == c->last ? r->pix_u
                                         : (c->first + 1) * r->cell_u - lo;
        c->w_last = hi - c->last * r->cell_u;
    }
    r->h_mov = calloc(w, sizeof *r->h_mov);
    r->h_blk = calloc(w, sizeof *r->h_blk);
    r->a_mov = calloc(w, sizeof *r->a_mov);
    r->a_blk = calloc(w, sizeof *r->a_blk);
    r->blocked = calloc(r->stride, sizeof *r->blocked);
    ok = ok && r->cols && r->h_mov && r->h_blk && r->a_mov && r->a_blk && r->blocked;
    /* Columns of a word or more are counted a word at a time (measured,
     * 2 x 10^5 frames into 2000 columns: 256000 sites 0.36 s against
     * 1.7 s summing each frame over the columns, 128000 sites 0.13 s
     * against 0.51 s in planes), in two sets where moving and blocked
     * particles are drawn apart; other columns from two frames a pixel
     * row in bit planes, where the image has at least as many columns
     * as the ring has words. */
    uint64_t most = r->pixh_u / r->row_u + 1; /* frames wholly in one pixel row */
    const struct style_palette *pal = lay.palette;
    bool alike = pal->entry[CELL_MOVING] == pal->entry[CELL_BLOCKED] ||
                 o->style == JAM_STYLE_DENSITY;
    bool words = r->vp && most >= 2 && sites % lay.panel_width == 0 &&
                 r->pix_u >= 64 && r->cell_u == 1;
    if (ok && !words && most >= 3 && lay.panel_width >= r->stride) {
        r->planes = 64 - (unsigned)__builtin_clzll(most);
        r->plane = calloc(2 * lay.panels * r->planes * r->stride, sizeof *r->plane);
        r->h_plane = calloc(w, sizeof *r->h_plane);
        ok = r->plane && r->h_plane;
    }
    if (ok && words) {
        r->words = true;
        r->wsplit = !alike;
        r->wcount = calloc((r->wsplit ? 2 : 1) * lay.panels * r->stride, sizeof *r->wcount);
        r->cut = calloc(r->stride, 1);
        ok = r->wcount && r->cut;
        for (size_t j = 0; ok && j <= (size_t)lay.panel_width; j++) {
            uint64_t site = j * r->pix_u;
            if (site & 63) {
                r->cut[site >> 6] = (uint8_t)(site & 63);
                r->cuts = true;
            }
        }
    }
    return ok;
}

static struct raster *raster_new(const struct jam_diagram_options *o, size_t sites,
                                 size_t rows, uint64_t frames, size_t tracers,
                                 const struct area_size *area, enum jam_status *status,
                                 char *why, size_t why_len)
{
    struct jam_raster_layout lay;
    if (!layout_for(o, sites, rows, frames, tracers, area, &lay, status, why, why_len))
        return NULL;
    struct raster *r = calloc(1, sizeof *r);
    if (!r) {
        refuse(status, JAM_ENOMEM, why, why_len, "out of memory");
        return NULL;
    }
    r->lay = lay;
    r->opt = o;
    r->sites = sites;
    r->panels = lay.panels;
    r->panel_w = lay.panel_width;
    r->pitch = lay.panel_width + JAM_PANEL_GAP;
    r->frames = frames;
    r->stride = (sites + 63) / 64;
#if JAM_VPOPCNT
    r->vp = __builtin_cpu_supports("avx512vpopcntdq");
#endif
    r->row = calloc(lay.row_bytes + 8, 1);
    r->px = calloc(lay.width + 8, 1);
    r->mark = tracers ? calloc(lay.width + 8, 1) : NULL;
    r->scratch = tracers ? calloc(lay.row_bytes + 8, 1) : NULL;
    bool ok = r->row && r->px && (!tracers || (r->mark && r->scratch));
    enum jam_status too_fine = JAM_OK; /* area mode's refusal, said in why[] */
    if (ok)
        ok = lay.scale ? alloc_cells(r, o) : alloc_area(r, o, &too_fine, why, why_len);
    if (too_fine != JAM_OK) {
        *status = too_fine;
        jam_raster_destroy(r);
        return NULL;
    }
    if (!ok) {
        jam_raster_destroy(r);
        refuse(status, JAM_ENOMEM, why, why_len, "out of memory for one image row");
        return NULL;
    }
    return r;
}

struct rgb jam_raster_entry_colour(const struct jam_raster_layout *l, unsigned i)
{
    if (i < l->palette->count)
        return l->palette->colours[i];
    if (i < l->tracer_base)
        return jam_lane_change_colour;
    return jam_tracer_colours[i - l->tracer_base];
}

const struct jam_raster_layout *jam_raster_layout(const struct raster *r)
{
    return &r->lay;
}

void jam_raster_destroy(struct raster *r)
{
    if (!r)
        return;
    free(r->row);
    free(r->grid_row);
    free(r->px);
    free(r->mark);
    free(r->scratch);
    free(r->cell);
    free(r->occ);
    free(r->grey);
    free(r->cols);
    free(r->h_mov);
    free(r->h_blk);
    free(r->a_mov);
    free(r->a_blk);
    free(r->blocked);
    free(r->plane);
    free(r->h_plane);
    free(r->wcount);
    free(r->cut);
    free(r);
}

/* ---- cell mode ---- */

static bool bit(const uint64_t *w, size_t x)
{
    return (w[x >> 6] >> (x & 63)) & 1;
}

/* Packs r->px (one entry per pixel, or a grey level for density) into
 * `out` at the layout's depth, tracer marks (if any) drawn over it. */
static void pack(const struct raster *r, uint8_t *out)
{
    const struct jam_raster_layout *l = &r->lay;
    size_t w = (size_t)l->width;
    const uint8_t *mark = r->mark;
    if (l->format == RASTER_RGB8) {
        for (size_t x = 0; x < w; x++) {
            const struct rgb *c = mark && mark[x] ? &jam_tracer_colours[mark[x] - 1] : NULL;
            out[3 * x] = c ? c->r : r->px[x];
            out[3 * x + 1] = c ? c->g : r->px[x];
            out[3 * x + 2] = c ? c->b : r->px[x];
        }
        return;
    }
    if (l->bit_depth == 8) {
        memcpy(out, r->px, w);
        return;
    }
    unsigned depth = l->bit_depth, per = 8 / depth;
    memset(out, 0, l->row_bytes);
    for (size_t x = 0; x < w; x++) {
        unsigned v = mark && mark[x] ? l->tracer_base + mark[x] - 1u : r->px[x];
        if (l->format == RASTER_GREY1)
            v = v == 0; /* entry 0 is white, grey sample 1 */
        out[x / per] |= (uint8_t)(v << (8 - depth * (x % per + 1)));
    }
}

/* The two-colour styles at scale 1: PNG packs the leftmost pixel into the
 * top bit, the ring the lowest site into the lowest bit. */
static void pack_bits(struct raster *r, const uint64_t *occ)
{
    static uint8_t rev[256];
    if (!rev[1])
        for (unsigned i = 0; i < 256; i++) {
            unsigned v = 0;
            for (unsigned b = 0; b < 8; b++)
                v |= ((i >> b) & 1u) << (7 - b);
            rev[i] = (uint8_t)v;
        }
    /* Paper: a particle is black (sample 0); holes: a particle is white. */
    uint8_t flip = r->lay.palette->entry[CELL_HOLE] == 0 ? 0xff : 0x00;
    for (size_t k = 0; k < r->lay.row_bytes; k++)
        r->row[k] = rev[(occ[k >> 3] >> (8 * (k & 7))) & 0xff] ^ flip;
}

/* The cells of road row p (the ring: p = 0) into r->cell + p N. */
static void cell_entries_row(struct raster *r, const struct jam_frame *f, size_t p)
{
    const struct style_palette *pal = r->lay.palette;
    const size_t n = r->sites;
    const uint64_t *occ = f->occupied + p * f->stride;
    const uint64_t *mov = f->moving ? f->moving + p * f->stride : NULL;
    const uint64_t *chg = f->changing ? f->changing + p * f->stride : NULL;
    uint8_t *cell = r->cell + p * n;
    if (r->opt->style == JAM_STYLE_DENSITY) {
        /* Grey = 255 (1 - local density) over 2w+1 sites round the cell,
         * rounded half up (r->grey, by count); the window wraps round the
         * ring, several times over if it is longer than the ring. */
        size_t win = r->opt->window, span = 2 * win + 1, count = 0;
        for (size_t x = 0; x < n; x++)
            r->occ[x] = bit(occ, x);
        size_t base = n * (span / n + 1); /* keeps x - win + base >= 0 */
        for (size_t d = 0; d < span; d++)
            count += r->occ[(base + d - win) % n];
        size_t in = (win + 1) % n, out = (base - win) % n;
        for (size_t x = 0; x < n; x++) {
            cell[x] = r->grey[count];
            count += r->occ[in];
            count -= r->occ[out];
            if (++in == n)
                in = 0;
            if (++out == n)
                out = 0;
        }
        return;
    }
    bool lanes = r->lay.tracer_base > pal->count;
    for (size_t x = 0; x < n; x++) {
        enum cell_class c = !bit(occ, x) ? CELL_HOLE
                            : (chg && bit(chg, x)) ? CELL_CHANGING
                            : (!mov || bit(mov, x)) ? CELL_MOVING
                                                    : CELL_BLOCKED;
        unsigned e = pal->entry[c];
        cell[x] = (uint8_t)(c == CELL_CHANGING && !lanes ? pal->entry[CELL_MOVING] : e);
    }
}

static void cell_entries(struct raster *r, const struct jam_frame *f)
{
    for (size_t p = 0; p < r->panels && p < f->rows; p++)
        cell_entries_row(r, f, p);
}

static int64_t floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

/* Marks pixels p0..p1 (unwrapped, either order) of the tracer row with
 * `id`: round the row on a ring, clipped to it on the line. */
static void mark_span(struct raster *r, int64_t p0, int64_t p1, bool wrap, uint8_t id)
{
    const int64_t w = (int64_t)r->lay.width;
    if (p1 < p0) {
        int64_t t = p0;
        p0 = p1;
        p1 = t;
    }
    if (wrap && p1 - p0 + 1 >= w) {
        memset(r->mark, id, (size_t)w);
        return;
    }
    if (!wrap) {
        p0 = p0 < 0 ? 0 : p0;
        p1 = p1 >= w ? w - 1 : p1;
    }
    for (int64_t p = p0; p <= p1; p++) {
        int64_t q = wrap ? ((p % w) + w) % w : p;
        r->mark[q] = id;
    }
}

/* The tracers' pixels in pixel row k of the current cell row: down from
 * the row above to the centre, the jump along the centre, down from the
 * centre towards the next row. */
static bool cell_marks(struct raster *r, const struct jam_frame *f, unsigned k)
{
    const unsigned s = r->lay.scale, c = s / 2;
    bool any = false;
    memset(r->mark, 0, (size_t)r->lay.width);
    for (size_t i = 0; i < f->tracer_count && i < r->lay.tracers; i++) {
        const struct jam_frame_tracer *tr = &f->tracers[i];
        int64_t from = tr->y * (int64_t)s + c, to = (tr->y + tr->jump) * (int64_t)s + c;
        uint8_t id = (uint8_t)(i + 1);
        if (k < c && r->seen > 0)
            mark_span(r, from, from, f->periodic, id);
        else if (k == c)
            mark_span(r, from, to, f->periodic, id);
        else if (k > c && r->seen + 1 < r->frames)
            mark_span(r, to, to, f->periodic, id);
        else
            continue;
        any = true;
    }
    return any;
}

static enum jam_status cell_frame(struct raster *r, const struct jam_frame *f,
                                  raster_emit emit, void *ctx)
{
    const struct jam_raster_layout *l = &r->lay;
    const unsigned s = l->scale;
    if (s == 1 && l->format == RASTER_GREY1)
        pack_bits(r, f->occupied);
    else {
        cell_entries(r, f);
        /* Panels side by side, the rule between them in the grid colour. */
        memset(r->px, (int)l->palette->grid, (size_t)l->width);
        for (size_t pn = 0; pn < r->panels; pn++) {
            uint8_t *px = r->px + pn * r->pitch;
            const uint8_t *cell = r->cell + pn * r->sites;
            for (size_t x = 0, p = 0; x < r->sites; x++)
                for (unsigned k = 0; k < s; k++, p++)
                    px[p] = (l->grid && k == 0 && x > 0) ? (uint8_t)l->palette->grid
                                                         : cell[x];
        }
        if (r->mark)
            memset(r->mark, 0, (size_t)l->width);
        pack(r, r->row);
    }
    for (unsigned k = 0; k < s; k++) {
        bool line = l->grid && k == 0 && r->seen > 0;
        const uint8_t *row = line ? r->grid_row : r->row;
        if (r->mark && cell_marks(r, f, k)) {
            /* Draw the tracers over this pixel row: re-pack it from the
             * cells (or the grid line) with the marks on top. */
            uint8_t *saved = NULL;
            if (line) {
                saved = malloc((size_t)l->width);
                if (!saved)
                    return JAM_ENOMEM;
                memcpy(saved, r->px, (size_t)l->width);
                memset(r->px, (int)l->palette->grid, (size_t)l->width);
            }
            uint8_t *out = r->scratch;
            pack(r, out);
            if (saved) {
                memcpy(r->px, saved, (size_t)l->width);
                free(saved);
            }
            row = out;
        }
        enum jam_status st = emit(ctx, row);
        if (st != JAM_OK)
            return st;
        r->rows_out++;
    }
    return JAM_OK;
}

/* ---- area mode ---- */

/* Set bits among sites [a, b); `vp`: the vector popcount is there. */
static inline __attribute__((always_inline)) uint64_t
count_range(const uint64_t *w, uint64_t a, uint64_t b, bool vp)
{
    if (a >= b)
        return 0;
    uint64_t wa = a >> 6, wb = (b - 1) >> 6;
    uint64_t lo = ~UINT64_C(0) << (a & 63);
    uint64_t hi = ~UINT64_C(0) >> (63 - ((b - 1) & 63));
    if (wa == wb)
        return (uint64_t)__builtin_popcountll(w[wa] & lo & hi);
    uint64_t c = (uint64_t)__builtin_popcountll(w[wa] & lo) +
                 (uint64_t)__builtin_popcountll(w[wb] & hi);
#if JAM_VPOPCNT
    if (vp && wb - wa > 4)
        return c + words_popcount_vp(w + wa + 1, (size_t)(wb - wa - 1));
#else
    (void)vp;
#endif
    for (uint64_t i = wa + 1; i < wb; i++)
        c += (uint64_t)__builtin_popcountll(w[i]);
    return c;
}

/* Area-weighted occupancy of every pixel column, in cell units.  Cloned
 * for processors with the popcnt instruction (chosen at load time), since
 * the portable build would otherwise call libgcc for every popcount. */
JAM_POPCNT_CLONES
static void horizontal(const struct raster *r, const uint64_t *w, uint64_t *h)
{
    const uint64_t cu = r->cell_u;
    const size_t width = (size_t)r->panel_w;
    for (size_t i = 0; i < width; i++) {
        const struct column *c = &r->cols[i];
        uint64_t v = bit(w, (size_t)c->first) * c->w_first;
        if (c->last != c->first)
            v += count_range(w, c->first + 1, c->last, r->vp) * cu +
                 bit(w, (size_t)c->last) * c->w_last;
        h[i] = v;
    }
}

/* --contrast: the occupied share s of a pixel as (s - lo) / (hi - lo),
 * clamped, keeping the moving and blocked parts in proportion. */
static void stretch(const struct jam_diagram_options *o, uint64_t *am, uint64_t *ab,
                    uint64_t total)
{
    uint64_t occ = *am + *ab;
    double s = (double)occ / (double)total, lo = o->contrast_lo, hi = o->contrast_hi;
    double t = (s - lo) / (hi - lo);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    uint64_t want = (uint64_t)(t * (double)total + 0.5);
    if (occ == 0) {
        *am = want; /* an empty pixel stretched up: drawn as moving */
        return;
    }
    uint64_t m = (uint64_t)((double)want * (double)*am / (double)occ + 0.5);
    *am = m < want ? m : want;
    *ab = want - *am;
}

/* The rounded blend (2v + total) / (2 total), v the colour-weighted area:
 * the quotient estimated in double (within 1e-13 of the true one: n <
 * 2^63, q <= 255) and set right by one comparison, as exact as dividing
 * and a third of its time (three a pixel). */
static uint8_t blend(uint8_t hole, uint8_t mov, uint8_t blk, uint64_t am,
                     uint64_t ab, uint64_t total, double inv)
{
    uint64_t v = (uint64_t)hole * (total - am - ab) + (uint64_t)mov * am +
                 (uint64_t)blk * ab;
    uint64_t n = 2 * v + total, d = 2 * total, q = (uint64_t)((double)n * inv);
    if (q * d > n)
        q--;
    else if ((q + 1) * d <= n)
        q++;
    return (uint8_t)q;
}

/*
 * Many frames to one pixel row: instead of summing every frame over the
 * pixel columns, the frames wholly inside the open pixel row are counted
 * per cell, in bit planes (plane p holds bit p of every cell's count, as
 * a bit row), and each plane goes through horizontal() once, weighted
 * 2^p, when the row is emitted.  A frame then costs a few word operations
 * a word instead of work per pixel column; the sums are the same integers.
 */
static uint64_t *plane_at(const struct raster *r, unsigned set, size_t panel, unsigned p)
{
    return r->plane + ((set * r->panels + panel) * r->planes + p) * r->stride;
}

#if JAM_VPOPCNT
/* planes_add's counter eight words at a time: a carry chain for each
 * word stopped where it dies was one mispredicted branch a word (81% of a
 * 10^5-site diagram into 2000 columns); here a chain stops when all
 * eight lanes' carries have died. */
__attribute__((target("avx512f"))) static size_t
planes_add_vp(uint64_t *base, size_t stride, unsigned planes, const uint64_t *occ,
              const uint64_t *mov, bool moving)
{
    size_t k = 0;
    for (; k + 8 <= stride; k += 8) {
        __m512i c = _mm512_loadu_si512(occ + k);
        if (mov) {
            __m512i m = _mm512_loadu_si512(mov + k);
            c = moving ? _mm512_and_si512(c, m) : _mm512_andnot_si512(m, c);
        }
        uint64_t *w = base + k;
        for (unsigned p = 0; p < planes && _mm512_test_epi64_mask(c, c); p++, w += stride) {
            __m512i x = _mm512_loadu_si512(w);
            _mm512_storeu_si512(w, _mm512_xor_si512(x, c));
            c = _mm512_and_si512(x, c);
        }
    }
    return k;
}

/* planes_add_vp of occ & mov into the planes at mv and of occ & ~mov into
 * those at bk, in one pass: the two rows loaded once, the two chains run
 * side by side. */
__attribute__((target("avx512f"))) static size_t
planes_add_split_vp(uint64_t *mv, uint64_t *bk, size_t stride, unsigned planes,
                    const uint64_t *occ, const uint64_t *mov)
{
    size_t k = 0;
    for (; k + 8 <= stride; k += 8) {
        __m512i x = _mm512_loadu_si512(occ + k), m = _mm512_loadu_si512(mov + k);
        __m512i cm = _mm512_and_si512(x, m), cb = _mm512_andnot_si512(m, x);
        uint64_t *wm = mv + k, *wb = bk + k;
        for (unsigned p = 0; p < planes && _mm512_test_epi64_mask(_mm512_or_si512(cm, cb),
                                                                   _mm512_or_si512(cm, cb));
             p++, wm += stride, wb += stride) {
            __m512i a = _mm512_loadu_si512(wm), b = _mm512_loadu_si512(wb);
            _mm512_storeu_si512(wm, _mm512_xor_si512(a, cm));
            _mm512_storeu_si512(wb, _mm512_xor_si512(b, cb));
            cm = _mm512_and_si512(a, cm);
            cb = _mm512_and_si512(b, cb);
        }
    }
    return k;
}
#endif

/* Adds one to the count of every set bit of occ (& mov, & ~mov), in
 * words k and on. */
static void planes_add_from(struct raster *r, unsigned set, size_t panel, const uint64_t *occ,
                            const uint64_t *mov, bool moving, size_t k)
{
    uint64_t *base = plane_at(r, set, panel, 0);
    for (; k < r->stride; k++) {
        uint64_t c = mov ? occ[k] & (moving ? mov[k] : ~mov[k]) : occ[k];
        /* A binary counter's increment, 64 cells at once: the carry dies
         * out after two planes on average. */
        for (uint64_t *w = base + k; c; w += r->stride) {
            uint64_t carry = *w & c;
            *w ^= c;
            c = carry;
        }
    }
}

/* a[i] += weight for every set bit i of the plane, i < n. */
static void plane_bits_add(const uint64_t *plane, uint64_t *a, size_t n, uint64_t weight)
{
    for (size_t k = 0; k * 64 < n; k++) {
        uint64_t x = plane[k];
        size_t m = n - k * 64 < 64 ? n - k * 64 : 64;
        for (size_t b = 0; b < m; b++)
            a[k * 64 + b] += weight & (UINT64_C(0) - ((x >> b) & 1));
    }
}

static void planes_add(struct raster *r, unsigned set, size_t panel, const uint64_t *occ,
                       const uint64_t *mov, bool moving)
{
    size_t k = 0;
#if JAM_VPOPCNT
    if (r->vp)
        k = planes_add_vp(plane_at(r, set, panel, 0), r->stride, r->planes, occ, mov, moving);
#endif
    planes_add_from(r, set, panel, occ, mov, moving, k);
}

/* planes_add of the moving and the blocked particles at once. */
static void planes_add_split(struct raster *r, size_t panel, const uint64_t *occ,
                             const uint64_t *mov)
{
    size_t k = 0;
#if JAM_VPOPCNT
    if (r->vp)
        k = planes_add_split_vp(plane_at(r, 0, panel, 0), plane_at(r, 1, panel, 0), r->stride,
                                r->planes, occ, mov);
#endif
    planes_add_from(r, 0, panel, occ, mov, true, k);
    planes_add_from(r, 1, panel, occ, mov, false, k);
}

static void planes_flush(struct raster *r)
{
    if (!r->counted)
        return;
    /* A cell a column, a unit wide (N = W): the column's sum is its bit. */
    const bool bits = r->cell_u == 1 && r->pix_u == 1;
    for (unsigned set = 0; set < (r->planes_split ? 2u : 1u); set++) {
        uint64_t *acc = set ? r->a_blk : r->a_mov;
        for (size_t pn = 0; pn < r->panels; pn++)
            for (unsigned p = 0; p < r->planes; p++) {
                uint64_t weight = r->row_u << p, *a = acc + pn * r->pitch;
                if (bits) {
                    plane_bits_add(plane_at(r, set, pn, p), a, (size_t)r->panel_w, weight);
                    continue;
                }
                horizontal(r, plane_at(r, set, pn, p), r->h_plane);
                for (size_t i = 0; i < (size_t)r->panel_w; i++)
                    a[i] += weight * r->h_plane[i];
            }
    }
    memset(r->plane, 0, 2 * r->panels * r->planes * r->stride * sizeof *r->plane);
    r->counted = 0;
    r->planes_split = false;
}

/* A frame's row counted: occ, or with mov its moving and blocked sets. */
static void words_add(struct raster *r, size_t panel, const uint64_t *occ, const uint64_t *mov)
{
#if JAM_VPOPCNT
    uint32_t *wc = r->wcount + panel * r->stride;
    const uint8_t *cut = r->cuts ? r->cut : NULL;
    if (mov)
        words_count_split_vp(occ, mov, cut, wc, wc + r->panels * r->stride, r->stride);
    else
        words_count_vp(occ, cut, wc, r->stride);
#else
    (void)r, (void)panel, (void)occ, (void)mov;
#endif
}

/* One panel's word counts into its accumulator row, each frame weighing
 * `weight` units of time, and cleared unless `keep`. */
static void words_flush_one(const struct raster *r, uint32_t *wc, uint64_t *a, uint64_t weight,
                            bool keep)
{
    for (size_t i = 0; i < (size_t)r->panel_w; i++) {
        uint64_t first = i * r->pix_u, end = first + r->pix_u;
        uint64_t ka = (first + 63) / 64, kb = end / 64, total = 0;
        for (uint64_t k = ka; k < kb; k++)
            total += wc[k] >> 16;
        if (first & 63) /* the cut word's bits from the edge up */
            total += (wc[first >> 6] >> 16) - (wc[first >> 6] & 0xffff);
        if (end & 63)
            total += wc[end >> 6] & 0xffff;
        a[i] += weight * total;
    }
    if (!keep)
        memset(wc, 0, r->stride * sizeof *wc);
}

/* Every panel's word counts, each frame weighing `weight`. */
static void words_flush_weighing(struct raster *r, uint64_t weight, bool keep)
{
    for (size_t pn = 0; pn < r->panels; pn++) {
        words_flush_one(r, r->wcount + pn * r->stride, r->a_mov + pn * r->pitch, weight, keep);
        if (r->wsplit)
            words_flush_one(r, r->wcount + (r->panels + pn) * r->stride,
                            r->a_blk + pn * r->pitch, weight, keep);
    }
}

/* The frames counted, each a whole frame's time. */
static void words_flush(struct raster *r)
{
    if (!r->wcounted)
        return;
    words_flush_weighing(r, r->row_u, false);
    r->wcounted = 0;
}

/* One more frame counted a word at a time; flushed before overflow. */
static void words_counted(struct raster *r)
{
    if (++r->wcounted == WORDS_MAX_FRAMES)
        words_flush(r);
}

static enum jam_status area_emit(struct raster *r, raster_emit emit, void *ctx)
{
    planes_flush(r);
    words_flush(r);
    const struct style_palette *p = r->lay.palette;
    const struct rgb *hole = &p->colours[p->entry[CELL_HOLE]];
    const struct rgb *mov = &p->colours[p->entry[CELL_MOVING]];
    const struct rgb *blk = &p->colours[p->entry[CELL_BLOCKED]];
    const uint64_t total = r->pix_u * r->pixh_u;
    const size_t w = (size_t)r->lay.width;
    if (r->lay.format == RASTER_DENSITY) {
        /* Exact integers below 2^54 over the same: the quotient is the
         * correctly rounded share. */
        double *out = (double *)(void *)r->row;
        size_t j = 0;
        for (size_t i = 0; i < w; i++)
            if (i % r->pitch < r->panel_w)
                out[j++] = (double)(r->a_mov[i] + r->a_blk[i]) / (double)total;
    }
    const bool contrast = r->opt->contrast_hi > r->opt->contrast_lo;
    const double inv = 1.0 / (2.0 * (double)total);
    for (size_t i = 0; i < w && r->lay.format != RASTER_DENSITY; i++) {
        uint64_t am = r->a_mov[i], ab = r->a_blk[i];
        if (contrast && total)
            stretch(r->opt, &am, &ab, total);
        if (r->panels > 1 && i % r->pitch >= r->panel_w) {
            const struct rgb *g = &p->colours[p->grid];
            if (r->lay.format == RASTER_GREY8) {
                r->row[i] = g->r;
            } else {
                r->row[3 * i] = g->r;
                r->row[3 * i + 1] = g->g;
                r->row[3 * i + 2] = g->b;
            }
        } else if (r->mark && r->mark[i]) {
            const struct rgb *c = &jam_tracer_colours[r->mark[i] - 1];
            r->row[3 * i] = c->r;
            r->row[3 * i + 1] = c->g;
            r->row[3 * i + 2] = c->b;
        } else if (r->lay.format == RASTER_GREY8) {
            r->row[i] = blend(hole->r, mov->r, blk->r, am, ab, total, inv);
        } else {
            r->row[3 * i] = blend(hole->r, mov->r, blk->r, am, ab, total, inv);
            r->row[3 * i + 1] = blend(hole->g, mov->g, blk->g, am, ab, total, inv);
            r->row[3 * i + 2] = blend(hole->b, mov->b, blk->b, am, ab, total, inv);
        }
    }
    memset(r->a_mov, 0, w * sizeof *r->a_mov);
    memset(r->a_blk, 0, w * sizeof *r->a_blk);
    if (r->mark)
        memset(r->mark, 0, w);
    r->rows_out++;
    return emit(ctx, r->row);
}

/* The tracers' jumps of this step, on the open pixel row (and on every
 * pixel row the step touches): cells y..y+jump map to columns
 * floor(x W / N). */
static void mark_tracers(struct raster *r, const struct jam_frame *f)
{
    for (size_t i = 0; i < f->tracer_count && i < r->lay.tracers; i++) {
        const struct jam_frame_tracer *tr = &f->tracers[i];
        int64_t w64 = (int64_t)r->lay.width, n64 = (int64_t)r->sites;
        mark_span(r, floor_div(tr->y * w64, n64), floor_div((tr->y + tr->jump) * w64, n64),
                  f->periodic, (uint8_t)(i + 1));
    }
}

/* Whether the next frame is counted a word at a time: it lies wholly
 * inside the open pixel row. */
static bool words_fit(const struct raster *r)
{
    uint64_t end = (r->seen + 1) * r->row_u;
    return r->words && end <= (r->rows_out + 1) * r->pixh_u;
}

/* A frame across the open pixel row's end, counted a word at a time once
 * and added to each row it reaches with the time it spends there. */
static enum jam_status words_straddle(struct raster *r, const struct jam_frame *f, bool split,
                                      raster_emit emit, void *ctx)
{
    words_flush(r);
    for (size_t pn = 0; pn < r->panels && pn < f->rows; pn++)
        words_add(r, pn, f->occupied + pn * f->stride,
                  split ? f->moving + pn * f->stride : NULL);
    uint64_t start = r->seen * r->row_u, end = start + r->row_u;
    while (start < end) {
        mark_tracers(r, f);
        uint64_t pix_end = (r->rows_out + 1) * r->pixh_u;
        uint64_t seg = (end < pix_end ? end : pix_end) - start;
        start += seg;
        words_flush_weighing(r, seg, start < end);
        if (start == pix_end) {
            enum jam_status st = area_emit(r, emit, ctx);
            if (st != JAM_OK)
                return st;
        }
    }
    return JAM_OK;
}

static enum jam_status area_frame(struct raster *r, const struct jam_frame *f,
                                  raster_emit emit, void *ctx)
{
    const size_t w = (size_t)r->lay.width;
    /* Moving particles in h_mov, blocked ones in h_blk; styles that draw
     * both alike need only one pass. */
    const struct style_palette *p = r->lay.palette;
    bool split = f->moving && p->entry[CELL_MOVING] != p->entry[CELL_BLOCKED] &&
                 r->opt->style != JAM_STYLE_DENSITY;
    uint64_t start = r->seen * r->row_u, end = start + r->row_u;
    const uint64_t open_end = (r->rows_out + 1) * r->pixh_u; /* of the open pixel row */
    if (words_fit(r)) {
        for (size_t pn = 0; pn < r->panels && pn < f->rows; pn++)
            words_add(r, pn, f->occupied + pn * f->stride,
                      split ? f->moving + pn * f->stride : NULL);
        words_counted(r);
        mark_tracers(r, f);
        return end == open_end ? area_emit(r, emit, ctx) : JAM_OK;
    }
    if (r->words)
        return words_straddle(r, f, split, emit, ctx);
    if (r->planes && end <= open_end) {
        /* Wholly inside the open pixel row: counted in the planes. */
        for (size_t pn = 0; pn < r->panels && pn < f->rows; pn++) {
            const uint64_t *occ = f->occupied + pn * f->stride;
            const uint64_t *mov = split ? f->moving + pn * f->stride : NULL;
            if (split)
                planes_add_split(r, pn, occ, mov);
            else
                planes_add(r, 0, pn, occ, NULL, true);
        }
        r->counted++;
        r->planes_split |= split;
        mark_tracers(r, f);
        return end == open_end ? area_emit(r, emit, ctx) : JAM_OK;
    }
    for (size_t pn = 0; pn < r->panels && pn < f->rows; pn++) {
        const uint64_t *occ = f->occupied + pn * f->stride;
        const uint64_t *mov = split ? f->moving + pn * f->stride : NULL;
        uint64_t *hm = r->h_mov + pn * r->pitch, *hb = r->h_blk + pn * r->pitch;
        if (split) {
            for (size_t k = 0; k < r->stride; k++)
                r->blocked[k] = occ[k] & ~mov[k];
            horizontal(r, r->blocked, hb);
            for (size_t k = 0; k < r->stride; k++)
                r->blocked[k] = occ[k] & mov[k];
            horizontal(r, r->blocked, hm);
        } else {
            horizontal(r, occ, hm);
        }
    }

    while (start < end) {
        mark_tracers(r, f);
        uint64_t pix_end = (r->rows_out + 1) * r->pixh_u;
        uint64_t seg = (end < pix_end ? end : pix_end) - start;
        for (size_t i = 0; i < w; i++)
            r->a_mov[i] += seg * r->h_mov[i];
        if (split)
            for (size_t i = 0; i < w; i++)
                r->a_blk[i] += seg * r->h_blk[i];
        start += seg;
        if (start == pix_end) {
            enum jam_status st = area_emit(r, emit, ctx);
            if (st != JAM_OK)
                return st;
        }
    }
    return JAM_OK;
}

enum jam_status jam_raster_frame(struct raster *r, const struct jam_frame *f,
                             raster_emit emit, void *ctx)
{
    if (r->seen >= r->frames || f->sites != r->sites ||
        (f->rows ? f->rows : 1) != r->panels)
        return JAM_EINVAL;
    enum jam_status st = r->lay.scale ? cell_frame(r, f, emit, ctx)
                                      : area_frame(r, f, emit, ctx);
    r->seen++;
    return st;
}

/* Frames in parts: runs of frames wholly inside the open pixel row, whose
 * words threads count at once into their own counters (jam_sink_parts). */
bool jam_raster_counts_words(const struct raster *r)
{
    return r->words || r->planes;
}

uint64_t jam_raster_parts_ahead(const struct raster *r)
{
    /* Parts carry occupancy only. */
    if (r->panels != 1 || r->seen >= r->frames || r->wsplit || !words_fit(r))
        return 0;
    uint64_t n = (r->rows_out + 1) * r->pixh_u / r->row_u - r->seen;
    if (n > r->frames - r->seen)
        n = r->frames - r->seen;
    return n < WORDS_MAX_FRAMES - r->wcounted ? n : WORDS_MAX_FRAMES - r->wcounted;
}

void jam_raster_frame_part(struct raster *r, const uint64_t *words, size_t first, size_t end)
{
#if JAM_VPOPCNT
    if (first < end && end <= r->stride)
        words_count_vp(words, r->cuts ? r->cut + first : NULL, r->wcount + first, end - first);
#else
    (void)r, (void)words, (void)first, (void)end;
#endif
}

enum jam_status jam_raster_parts_join(struct raster *r, uint64_t frames, raster_emit emit,
                                      void *ctx)
{
    if (frames == 0 || frames > jam_raster_parts_ahead(r))
        return JAM_EINVAL;
    r->seen += frames;
    r->wcounted += frames;
    if (r->seen * r->row_u == (r->rows_out + 1) * r->pixh_u)
        return area_emit(r, emit, ctx);
    if (r->wcounted == WORDS_MAX_FRAMES)
        words_flush(r);
    return JAM_OK;
}

enum jam_status jam_raster_finish(const struct raster *r)
{
    return r->seen == r->frames && r->rows_out == r->lay.height ? JAM_OK
                                                                 : JAM_EINVAL;
}
