/*
 * Sweeps in parts: shards, resuming, merging.
 *
 * A sweep's points are numbered i = 0, 1, ... rho-major (density index
 * times seeds plus seed - 1).  Shard I/N owns the points with i mod N =
 * I - 1 (round robin, so every shard gets every density and about the same
 * work); its CSV starts with one comment line naming the sweep and the
 * shard, then the usual header and its rows in point order.  Merging puts
 * the rows back in point order: the result is byte for byte the unsharded
 * sweep's CSV.
 *
 * While a sweep runs, each finished point's row goes to OUT.partial (with
 * its point number, flushed at once); started again with the same options
 * and output, the sweep reads the rows there, skips those points, and
 * redoes a row torn by the interruption (one without its newline).  The
 * partial file goes when the output is complete.
 *
 * Shards and partial files come from other jobs and other people: every
 * number in them is checked against what it can be before it is used or
 * anything is allocated for it, and every row is the sweep's own row for
 * its point, field by field (sweep_rows.c).  The partial file is never
 * opened through a link, and one process at a time holds it (a lock).
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "sweep_parts.h"

#define ROW_MAX 512

void sweep_identity(const struct sweep *sw, char *buf, size_t len)
{
    int n = snprintf(buf, len,
                     "model=%s dual=%d N=%zu densities=%.17g+%.17g*%zu seeds=%llu steps=%llu "
                     "tracer=%d",
                     cli_model_name(sw->road, sw->random, sw->model.rule),
                     sw->model.dual ? 1 : 0,
                     sw->n, sw->rhos[0], sw->rho_count > 1 ? sw->rhos[1] - sw->rhos[0] : 0.0,
                     sw->rho_count, (unsigned long long)sw->seeds,
                     (unsigned long long)sw->steps, sw->tracers ? 1 : 0);
    size_t at = n > 0 && (size_t)n < len ? (size_t)n : len - 1;
    if (sw->random) {
        /* The random model's parameters, p to the last bit. */
        at += (size_t)snprintf(buf + at, len - at, " vmax=%u p=%.17g p0=%.17g sts=%d start=%d "
                               "warmup=%llu", sw->nasch.vmax, sw->nasch.p, sw->nasch.p0,
                               sw->nasch.slow_to_start ? 1 : 0,
                               sw->nasch.start_moving ? 1 : 0,
                               (unsigned long long)sw->warmup);
        return;
    }
    if (!sw->road)
        return;
    /* The road's variants: " K=1,2 lanes=left-first,none rows=closed". */
    at += (size_t)snprintf(buf + at, len - at, " K=");
    for (size_t i = 0; i < sw->k_count && at < len; i++)
        at += (size_t)snprintf(buf + at, len - at, "%s%zu", i ? "," : "", sw->ks[i]);
    if (at < len)
        at += (size_t)snprintf(buf + at, len - at, " lanes=");
    for (size_t i = 0; i < sw->lane_count && at < len; i++)
        at += (size_t)snprintf(buf + at, len - at, "%s%s", i ? "," : "",
                               jam_lane_change_name(sw->lanes[i]));
    if (at < len)
        at += (size_t)snprintf(buf + at, len - at, " rows=%s", jam_rows_name(sw->rows));
    /* Named only when not the paper's, so older parts still match. */
    if (at < len && sw->compete != JAM_COMPETE_OCCUPIED)
        snprintf(buf + at, len - at, " compete=%s", jam_compete_name(sw->compete));
}

/* How reading a line ended. */
enum line_read { LINE_OK, LINE_END, LINE_TORN, LINE_BAD };

/* Reads a line (without its newline) into buf: LINE_TORN for a last line
 * with no newline (an interrupted write), LINE_BAD for one longer than
 * buf or holding a NUL byte. */
static enum line_read read_line(FILE *fp, char *buf, size_t len)
{
    if (!fgets(buf, (int)len, fp))
        return LINE_END;
    size_t n = strlen(buf);
    if (n && buf[n - 1] == '\n') {
        buf[n - 1] = '\0';
        return LINE_OK;
    }
    if (n + 1 < len && feof(fp))
        return LINE_TORN;
    return LINE_BAD;
}

/* Splits "a,b,c" in place; the count, or 0 for an empty item or more
 * than max. */
static size_t split_list(char *s, char *items[], size_t max)
{
    size_t n = sweep_split(s, ',', items, max);
    for (size_t k = 0; n <= max && k < n; k++)
        if (!items[k][0])
            return 0;
    return n <= max ? n : 0;
}

/* ---- resuming ---------------------------------------------------------- */

static void write_partial(void *ctx, size_t i)
{
    struct sweep_progress *p = ctx;
    char row[ROW_MAX];
    sweep_format_row(p->sw, i, row, sizeof row);
    if (!p->write_errno && (fprintf(p->fp, "%zu\t%s\n", i, row) < 0 || fflush(p->fp) != 0))
        p->write_errno = errno ? errno : EIO;
    p->rows[i] = strdup(row);
    if (!p->rows[i] && !p->write_errno)
        p->write_errno = ENOMEM;
}

/* Opens OUT.partial for reading and writing, never through a link, and
 * takes its lock: one process at a time runs a sweep into an output.
 * The descriptor, or -1 (printed). */
static int open_partial(const char *path, int *rc)
{
    for (int tries = 0; tries < 8; tries++) {
        int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC, 0666);
        if (fd < 0) {
            *rc = errno == ELOOP
                      ? cli_fail(CLI_USAGE, path, "is a symbolic link; a partial file is not "
                                 "followed through one (remove it)")
                      : cli_fail(CLI_FAILED, path, "cannot open: %s", strerror(errno));
            return -1;
        }
        struct stat st, now;
        if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            close(fd);
            *rc = cli_fail(CLI_USAGE, path, "is not a regular file; remove it");
            return -1;
        }
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            close(fd);
            *rc = e == EWOULDBLOCK
                      ? cli_fail(CLI_USAGE, path, "another jamscope is running this sweep into "
                                 "the same output now; wait for it, or give another -o")
                      : cli_fail(CLI_FAILED, path, "cannot lock: %s", strerror(e));
            return -1;
        }
        /* The lock is on the file we opened: if the run that held it
         * finished and removed it meanwhile, open the name again. */
        if (stat(path, &now) == 0 && now.st_ino == st.st_ino && now.st_dev == st.st_dev)
            return fd;
        close(fd);
    }
    *rc = cli_fail(CLI_FAILED, path, "keeps being replaced by another process");
    return -1;
}

/* Reads back the rows an earlier, interrupted run of this sweep left. */
static int read_partial(struct sweep_progress *p, int fd, const char *head, uint8_t *skip)
{
    size_t total = sweep_points(p->sw);
    int copy = dup(fd);
    FILE *old = copy >= 0 ? fdopen(copy, "r") : NULL;
    if (!old) {
        if (copy >= 0)
            close(copy);
        return cli_fail(CLI_FAILED, p->path, "cannot read: %s", strerror(errno));
    }
    char line[ROW_MAX + 32];
    enum line_read got = read_line(old, line, sizeof line);
    if (got == LINE_END) {
        fclose(old);
        return CLI_OK; /* new, or emptied */
    }
    if (got != LINE_OK || strcmp(line, head) != 0) {
        fclose(old);
        return cli_fail(CLI_USAGE, p->path, "left by a different sweep; remove it, or run "
                        "the sweep it was for again to resume it");
    }
    while (read_line(old, line, sizeof line) == LINE_OK) {
        char *tab = strchr(line, '\t');
        uint64_t i;
        if (!tab)
            continue;
        *tab = '\0';
        if (!cli_canonical_u64(line, &i) || i >= total || p->rows[i] || skip[i] ||
            !sweep_read_row(p->sw, i, tab + 1, NULL, 0))
            continue; /* not a row of this sweep: computed again */
        if (!(p->rows[i] = strdup(tab + 1))) {
            fclose(old);
            return cli_fail(CLI_FAILED, "sweep", "out of memory");
        }
        skip[i] = 1;
        p->resumed++;
    }
    fclose(old);
    return CLI_OK;
}

int sweep_progress_open(struct sweep_progress *p, struct sweep *sw, const char *output,
                        const char *identity, uint8_t *skip)
{
    size_t total = sweep_points(sw);
    *p = (struct sweep_progress){ .sw = sw };
    p->rows = calloc(total ? total : 1, sizeof *p->rows);
    p->path = jam_output_sibling_name(output, ".partial");
    if (!p->rows || !p->path)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    char head[512];
    snprintf(head, sizeof head, "# jamscope sweep partial: %s", identity);
    int rc = CLI_OK, fd = open_partial(p->path, &rc);
    if (fd < 0)
        return rc;
    if ((rc = read_partial(p, fd, head, skip)) != CLI_OK) {
        close(fd);
        return rc;
    }
    /* The partial file again, with the good rows only (a torn one goes). */
    if (ftruncate(fd, 0) != 0 || lseek(fd, 0, SEEK_SET) != 0 || !(p->fp = fdopen(fd, "w"))) {
        rc = cli_fail(CLI_FAILED, p->path, "cannot write: %s", strerror(errno));
        close(fd);
        return rc;
    }
    fprintf(p->fp, "%s\n", head);
    for (size_t i = 0; i < total; i++)
        if (p->rows[i])
            fprintf(p->fp, "%zu\t%s\n", i, p->rows[i]);
    if (fflush(p->fp) != 0)
        return cli_fail(CLI_FAILED, p->path, "write failed: %s", strerror(errno));
    sw->done = write_partial;
    sw->done_ctx = p;
    return CLI_OK;
}

void sweep_progress_close(struct sweep_progress *p, bool complete)
{
    /* Removed while still locked, so no other run takes a finished
     * sweep's file for an interrupted one. */
    if (complete && p->path)
        unlink(p->path);
    if (p->fp)
        fclose(p->fp);
    size_t total = p->sw ? sweep_points(p->sw) : 0;
    for (size_t i = 0; p->rows && i < total; i++)
        free(p->rows[i]);
    free(p->rows);
    free(p->path);
    *p = (struct sweep_progress){ 0 };
}

/* ---- a sweep's identity read back -------------------------------------- */

/* The value of word `key=VALUE` at *s (words are separated by one space),
 * copied into buf; advances *s past it.  False if the next word is not
 * that key's. */
static bool word(const char **s, const char *key, char *buf, size_t len)
{
    size_t k = strlen(key), n;
    if (**s == ' ')
        (*s)++;
    if (strncmp(*s, key, k) != 0 || (*s)[k] != '=')
        return false;
    *s += k + 1;
    n = strcspn(*s, " ");
    if (n == 0 || n >= len)
        return false;
    memcpy(buf, *s, n);
    buf[n] = '\0';
    *s += n;
    return true;
}

static bool word_u64(const char **s, const char *key, uint64_t lo, uint64_t hi, uint64_t *v)
{
    char buf[32];
    return word(s, key, buf, sizeof buf) && cli_canonical_u64(buf, v) && *v >= lo && *v <= hi;
}

static bool word_double(const char **s, const char *key, double *v)
{
    char buf[40], *end;
    if (!word(s, key, buf, sizeof buf))
        return false;
    *v = strtod(buf, &end);
    return !*end && isfinite(*v);
}

#define IDENTITY_BAD(what) (snprintf(why, why_len, "%s", what), CLI_USAGE)

/* The densities "A+STEP*COUNT": every one in [0, 1]. */
static int read_densities(const char **s, struct sweep *sw, char *why, size_t why_len)
{
    char buf[96], *plus, *star, *end;
    if (!word(s, "densities", buf, sizeof buf) || !(plus = strchr(buf + 1, '+')) ||
        !(star = strchr(plus, '*')))
        return IDENTITY_BAD("densities=A+STEP*COUNT expected");
    *plus = *star = '\0';
    double first = strtod(buf, &end), step;
    bool ok = !*end && isfinite(first);
    step = strtod(plus + 1, &end);
    ok = ok && !*end && isfinite(step) && step >= 0;
    uint64_t count;
    if (!ok || !cli_canonical_u64(star + 1, &count) || count == 0 || count > 1000000 ||
        (count > 1 && step == 0))
        return IDENTITY_BAD("densities: A+STEP*COUNT with finite A, STEP > 0 and COUNT in "
                            "1..1000000");
    sw->rhos = malloc(count * sizeof *sw->rhos);
    if (!sw->rhos)
        return IDENTITY_BAD("out of memory");
    sw->rho_count = count;
    for (size_t k = 0; k < count; k++) {
        sw->rhos[k] = first + (double)k * step;
        if (!(sw->rhos[k] >= 0 && sw->rhos[k] <= 1))
            return IDENTITY_BAD("densities: a density outside [0, 1]");
    }
    return CLI_OK;
}

/* The random model's " vmax=V p=P p0=P0 sts=0|1 start=0|1 warmup=W". */
static int read_nasch(const char **s, struct sweep *sw, char *why, size_t why_len)
{
    uint64_t vmax, sts, start, warmup;
    jam_nasch_params_defaults(&sw->nasch);
    if (!word_u64(s, "vmax", 1, JAM_NASCH_VMAX, &vmax) || !word_double(s, "p", &sw->nasch.p) ||
        !word_double(s, "p0", &sw->nasch.p0) || !word_u64(s, "sts", 0, 1, &sts) ||
        !word_u64(s, "start", 0, 1, &start) || !word_u64(s, "warmup", 0, sw->steps, &warmup))
        return IDENTITY_BAD("the random model's vmax=, p=, p0=, sts=, start=, warmup= expected");
    sw->nasch.vmax = (unsigned)vmax;
    sw->nasch.slow_to_start = sts;
    sw->nasch.start_moving = start;
    sw->warmup = warmup;
    if (jam_nasch_check(&sw->nasch, why, why_len) != JAM_OK || !(sw->nasch.p0 >= 0 &&
                                                                 sw->nasch.p0 <= 1))
        return IDENTITY_BAD("the random model's parameters are out of range");
    return CLI_OK;
}

/* The road's " K=1,2 lanes=left-first,none rows=closed[ compete=moving]". */
static int read_road(const char **s, struct sweep *sw, char *why, size_t why_len)
{
    char buf[400], *list[SWEEP_VARIANTS + 1];
    if (!word(s, "K", buf, sizeof buf) ||
        (sw->k_count = split_list(buf, list, SWEEP_VARIANTS)) == 0)
        return IDENTITY_BAD("K=K1,K2,... expected (at most 16)");
    for (size_t k = 0; k < sw->k_count; k++) {
        uint64_t v;
        if (!cli_canonical_u64(list[k], &v) || v == 0 || v > (1u << 20))
            return IDENTITY_BAD("K: row counts are 1..1048576");
        sw->ks[k] = (size_t)v;
    }
    if (!word(s, "lanes", buf, sizeof buf) ||
        (sw->lane_count = split_list(buf, list, SWEEP_VARIANTS)) == 0)
        return IDENTITY_BAD("lanes=RULE,... expected (at most 16)");
    for (size_t k = 0; k < sw->lane_count; k++)
        if (jam_lane_change_from_name(list[k], &sw->lanes[k]) != JAM_OK)
            return IDENTITY_BAD("lanes: unknown lane-change rule");
    if (!word(s, "rows", buf, sizeof buf) || jam_rows_from_name(buf, &sw->rows) != JAM_OK)
        return IDENTITY_BAD("rows=closed|walls|periodic expected");
    sw->compete = JAM_COMPETE_OCCUPIED;
    if (**s && (!word(s, "compete", buf, sizeof buf) ||
                jam_compete_from_name(buf, &sw->compete) != JAM_OK ||
                sw->compete == JAM_COMPETE_OCCUPIED))
        return IDENTITY_BAD("compete=moving expected");
    return CLI_OK;
}

/* The sweep an identity names (sweep_identity's line read back), every
 * field checked: what a merge plots and how many points it expects. */
static int sweep_from_identity(const char *identity, struct sweep *sw, char *why,
                               size_t why_len)
{
    const char *s = identity;
    char model[16];
    uint64_t dual, n, seeds, steps, tracer;
    if (!word(&s, "model", model, sizeof model) || !word_u64(&s, "dual", 0, 1, &dual) ||
        !word_u64(&s, "N", 1, JAM_RING_MAX_SITES, &n))
        return IDENTITY_BAD("model=, dual=0|1, N=1.. expected");
    int rc = read_densities(&s, sw, why, why_len);
    if (rc != CLI_OK)
        return rc;
    if (!word_u64(&s, "seeds", 1, 1u << 20, &seeds) || !word_u64(&s, "steps", 0, UINT64_MAX,
                                                                  &steps) ||
        !word_u64(&s, "tracer", 0, 1, &tracer))
        return IDENTITY_BAD("seeds=1..1048576, steps=, tracer=0|1 expected");
    enum jam_model_kind kind;
    if (jam_model_kind_from_name(model, &kind) != JAM_OK)
        return IDENTITY_BAD("unknown model");
    const struct jam_model_entry *entry = jam_model_entry_of(kind);
    sw->road = entry->road;
    sw->random = entry->random;
    sw->model.rule = entry->has_rule ? entry->rule : JAM_RULE_SLOW;
    sw->model.dual = dual;
    sw->n = (size_t)n;
    sw->seeds = seeds;
    sw->steps = steps;
    sw->tracers = tracer;
    sw->k_count = sw->lane_count = 1;
    sw->ks[0] = 1;
    sw->lanes[0] = JAM_LANE_LEFT_FIRST;
    if (sw->random)
        rc = read_nasch(&s, sw, why, why_len);
    else if (sw->road)
        rc = sw->tracers ? IDENTITY_BAD("tracers follow the 1D models") : read_road(&s, sw, why,
                                                                                  why_len);
    if (rc == CLI_OK && *s)
        rc = IDENTITY_BAD("more words than a sweep's line has");
    return rc;
}

/* ---- shards and merging ------------------------------------------------ */

int sweep_parse_shard(const char *text, uint64_t *index, uint64_t *count)
{
    const char *slash = strchr(text, '/');
    char why[256];
    if (!slash)
        return cli_fail(CLI_USAGE, "--shard", "'%s' is not I/N (e.g. 2/8)", text);
    if (jam_parse_u64(text, (size_t)(slash - text), 0, UINT32_MAX, index, why, sizeof why) ||
        jam_parse_u64(slash + 1, strlen(slash + 1), (size_t)(slash + 1 - text), UINT32_MAX, count,
                      why, sizeof why))
        return cli_fail(CLI_USAGE, "--shard", "%s", why);
    if (*count == 0 || *index == 0 || *index > *count)
        return cli_fail(CLI_USAGE, "--shard", "'%s': shards are 1/N .. N/N", text);
    return CLI_OK;
}

struct part {
    const char *path;
    FILE *fp;
    unsigned line;        /* the last line read */
    uint64_t index, count;
    char **rows;
    size_t row_count;
};

static void free_part(struct part *p)
{
    if (p->fp)
        fclose(p->fp);
    for (size_t i = 0; i < p->row_count; i++)
        free(p->rows[i]);
    free(p->rows);
}

/* "FILE:LINE", for messages. */
static const char *where(const struct part *p, char *buf, size_t len)
{
    snprintf(buf, len, "%s:%u", p->path, p->line);
    return buf;
}

/* A shard's first two lines: "# jamscope sweep shard I/N: IDENTITY" and
 * the CSV header. */
static int read_head(struct part *p, char *identity, size_t identity_len, char *header,
                     size_t header_len)
{
    char line[1024], at[600];
    static const char prefix[] = "# jamscope sweep shard ";
    if (!(p->fp = fopen(p->path, "r")))
        return cli_fail(CLI_USAGE, p->path, "cannot open: %s", strerror(errno));
    p->line = 1;
    char *slash, *colon;
    bool ok = read_line(p->fp, line, sizeof line) == LINE_OK &&
              strncmp(line, prefix, sizeof prefix - 1) == 0 &&
              (slash = strchr(line + sizeof prefix - 1, '/')) &&
              (colon = strstr(slash, ": "));
    if (!ok)
        return cli_fail(CLI_USAGE, p->path, "not a shard of a sweep (made with --shard I/N)");
    *slash = *colon = '\0';
    if (!cli_canonical_u64(line + sizeof prefix - 1, &p->index) ||
        !cli_canonical_u64(slash + 1, &p->count) || p->count == 0 || p->count > UINT32_MAX ||
        p->index == 0 || p->index > p->count)
        return cli_fail(CLI_USAGE, where(p, at, sizeof at), "shard '%s/%s' is not I/N with "
                        "1 <= I <= N <= %u", line + sizeof prefix - 1, slash + 1, UINT32_MAX);
    snprintf(identity, identity_len, "%s", colon + 2);
    p->line = 2;
    if (read_line(p->fp, header, header_len) != LINE_OK)
        return cli_fail(CLI_USAGE, p->path, "no CSV header");
    return CLI_OK;
}

/* The shard's rows, each checked against its point of the sweep; no more
 * are read than the shard can have. */
static int read_rows(struct part *p, const struct sweep_shape *shape, uint64_t shards,
                     size_t total)
{
    size_t expect = total / shards + (p->index - 1 < total % shards ? 1 : 0);
    char line[ROW_MAX + 2], at[600], why[400];
    enum line_read got;
    while ((got = read_line(p->fp, line, sizeof line)) == LINE_OK) {
        p->line++;
        if (p->row_count == expect)
            return cli_fail(CLI_USAGE, where(p, at, sizeof at), "holds more than %zu rows, "
                            "shard %llu/%llu has %zu", expect, (unsigned long long)p->index,
                            (unsigned long long)shards, expect);
        size_t i = p->row_count * shards + (p->index - 1);
        if (!shape->read_row(shape->ctx, i, line, why, sizeof why))
            return cli_fail(CLI_USAGE, where(p, at, sizeof at), "%s", why);
        if (p->row_count % 64 == 0) {
            char **grown = realloc(p->rows, (p->row_count + 64) * sizeof *grown);
            if (!grown)
                return cli_fail(CLI_FAILED, "sweep", "out of memory");
            p->rows = grown;
        }
        if (!(p->rows[p->row_count] = strdup(line)))
            return cli_fail(CLI_FAILED, "sweep", "out of memory");
        p->row_count++;
    }
    p->line++;
    if (got == LINE_TORN)
        return cli_fail(CLI_USAGE, p->path, "its last row is cut short: the shard did not finish");
    if (got == LINE_BAD)
        return cli_fail(CLI_USAGE, where(p, at, sizeof at), "longer than any row of a sweep, "
                        "or not text");
    if (ferror(p->fp))
        return cli_fail(CLI_USAGE, p->path, "cannot read: %s", strerror(errno ? errno : EIO));
    if (p->row_count != expect)
        return cli_fail(CLI_USAGE, p->path, "holds %zu rows, shard %llu/%llu has %zu",
                        p->row_count, (unsigned long long)p->index, (unsigned long long)shards,
                        expect);
    return CLI_OK;
}

static int by_index(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* The first shard of 1..shards that none of the parts is. */
static uint64_t first_missing(const struct part *parts, size_t count)
{
    uint64_t *have = malloc(count * sizeof *have), want = 1;
    if (!have)
        return 0;
    for (size_t k = 0; k < count; k++)
        have[k] = parts[k].index;
    qsort(have, count, sizeof *have, by_index);
    for (size_t k = 0; k < count && have[k] == want; k++)
        want++;
    free(have);
    return want;
}

bool sweep_shard_identity(const char *path, char *identity, size_t len)
{
    FILE *fp = fopen(path, "r");
    char line[1024];
    static const char prefix[] = "# jamscope sweep shard ";
    bool ok = fp && read_line(fp, line, sizeof line) == LINE_OK &&
              strncmp(line, prefix, sizeof prefix - 1) == 0 && strstr(line, ": ");
    if (ok)
        snprintf(identity, len, "%s", strstr(line, ": ") + 2);
    if (fp)
        fclose(fp);
    return ok;
}

int sweep_merge_rows(char **paths, size_t count, const struct sweep_shape *shape,
                     char ***rows_out, size_t *total_out)
{
    struct part *parts = calloc(count, sizeof *parts);
    char identity[1024] = "", header[512] = "";
    size_t total = 0;
    int rc = parts ? CLI_OK : cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t k = 0; rc == CLI_OK && k < count; k++) {
        char id[1024], head[512], why[300];
        parts[k].path = paths[k];
        if ((rc = read_head(&parts[k], id, sizeof id, head, sizeof head)) != CLI_OK)
            break;
        if (k == 0) {
            snprintf(identity, sizeof identity, "%s", id);
            snprintf(header, sizeof header, "%s", head);
            if (shape->from_identity(shape->ctx, identity, why, sizeof why) != CLI_OK) {
                rc = cli_fail(CLI_USAGE, paths[0], "its sweep line cannot be read: %s", why);
                break;
            }
            const char *want = shape->header(shape->ctx);
            if (strlen(header) + 1 != strlen(want) || strncmp(header, want, strlen(header))) {
                rc = cli_fail(CLI_USAGE, paths[0], "line 2 is not the CSV header of its sweep");
                break;
            }
            total = shape->rows(shape->ctx);
        } else if (parts[k].count != parts[0].count) {
            rc = cli_fail(CLI_USAGE, paths[k], "one of %llu shards, and %s one of %llu",
                          (unsigned long long)parts[k].count, paths[0],
                          (unsigned long long)parts[0].count);
        } else if (strcmp(id, identity) != 0 || strcmp(head, header) != 0) {
            rc = cli_fail(CLI_USAGE, paths[k], "a shard of another sweep than %s (%s, not %s)",
                          paths[0], id, identity);
        }
        for (size_t j = 0; rc == CLI_OK && j < k; j++)
            if (parts[j].index == parts[k].index)
                rc = cli_fail(CLI_USAGE, paths[k], "shard %llu/%llu is given twice (also %s)",
                              (unsigned long long)parts[k].index,
                              (unsigned long long)parts[k].count, paths[j]);
        if (rc == CLI_OK)
            rc = read_rows(&parts[k], shape, parts[0].count, total);
    }
    uint64_t shards = rc == CLI_OK ? parts[0].count : 0;
    if (rc == CLI_OK && count < shards)
        rc = cli_fail(CLI_USAGE, "--merge", "shard %llu/%llu is missing",
                      (unsigned long long)first_missing(parts, count),
                      (unsigned long long)shards);
    /* Every point's row is in hand now: what is allocated is what was
     * read, whatever the header claims. */
    char **rows = NULL;
    if (rc == CLI_OK && !(rows = calloc(total ? total : 1, sizeof *rows)))
        rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t k = 0; rc == CLI_OK && k < count; k++) {
        struct part *p = &parts[k];
        for (size_t r = 0; r < p->row_count; r++) {
            size_t i = r * shards + (p->index - 1);
            rows[i] = p->rows[r];
            p->rows[r] = NULL;
        }
    }
    for (size_t k = 0; parts && k < count; k++)
        free_part(&parts[k]);
    free(parts);
    if (rc != CLI_OK) {
        for (size_t i = 0; rows && i < total; i++)
            free(rows[i]);
        free(rows);
        return rc;
    }
    *rows_out = rows;
    *total_out = total;
    return CLI_OK;
}

/* The density sweep as merging sees it. */
static int density_identity(void *ctx, const char *identity, char *why, size_t len)
{
    return sweep_from_identity(identity, ctx, why, len);
}

static const char *density_header(void *ctx)
{
    return sweep_csv_header(ctx);
}

static size_t density_rows(void *ctx)
{
    return sweep_points(ctx);
}

static bool density_row(void *ctx, size_t i, const char *row, char *why, size_t len)
{
    return sweep_read_row(ctx, i, row, why, len);
}

int sweep_merge(char **paths, size_t count, struct sweep *sw, char ***rows_out)
{
    const struct sweep_shape shape = { sw, density_identity, density_header, density_rows,
                                       density_row };
    size_t total;
    char **rows;
    int rc = sweep_merge_rows(paths, count, &shape, &rows, &total);
    if (rc != CLI_OK)
        return rc;
    sw->results = calloc(total ? total : 1, sizeof *sw->results);
    if (sw->random)
        sw->random_results = calloc(total ? total : 1, sizeof *sw->random_results);
    if (!sw->results || (sw->random && !sw->random_results)) {
        for (size_t i = 0; i < total; i++)
            free(rows[i]);
        free(rows);
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    }
    /* Read once more, now into the results. */
    for (size_t i = 0; i < total; i++)
        sweep_read_row(sw, i, rows[i], NULL, 0);
    *rows_out = rows;
    return CLI_OK;
}
