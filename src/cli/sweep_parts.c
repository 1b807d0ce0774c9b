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
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sweep_parts.h"

#define ROW_MAX 512

void sweep_identity(const struct sweep *sw, char *buf, size_t len)
{
    int n = snprintf(buf, len,
                     "model=%s dual=%d N=%zu densities=%.17g+%.17g*%zu seeds=%llu steps=%llu "
                     "tracer=%d",
                     sw->road ? "road2d" : sw->random ? "nasch" : jam_rule_name(sw->model.rule),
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

/* Reads a line (without its newline) into buf; false at the end or on a
 * line with no newline (torn); *torn tells which. */
static bool read_line(FILE *fp, char *buf, size_t len, bool *torn)
{
    *torn = false;
    if (!fgets(buf, (int)len, fp))
        return false;
    size_t n = strlen(buf);
    if (n == 0 || buf[n - 1] != '\n') {
        *torn = true;
        return false;
    }
    buf[n - 1] = '\0';
    return true;
}

/* ---- resuming ---------------------------------------------------------- */

static void write_partial(void *ctx, size_t i)
{
    struct sweep_progress *p = ctx;
    char row[ROW_MAX];
    sweep_format_row(p->sw, i, row, sizeof row);
    if (fprintf(p->fp, "%zu\t%s\n", i, row) < 0 || fflush(p->fp) != 0)
        p->write_failed = true;
    p->rows[i] = strdup(row);
    if (!p->rows[i])
        p->write_failed = true;
}

int sweep_progress_open(struct sweep_progress *p, struct sweep *sw, const char *output,
                        const char *identity, uint8_t *skip)
{
    size_t total = sweep_points(sw);
    *p = (struct sweep_progress){ .sw = sw };
    p->rows = calloc(total ? total : 1, sizeof *p->rows);
    size_t len = strlen(output) + sizeof ".partial";
    p->path = malloc(len);
    if (!p->rows || !p->path)
        return cli_fail(CLI_FAILED, "sweep", "out of memory");
    snprintf(p->path, len, "%s.partial", output);
    char head[512];
    snprintf(head, sizeof head, "# jamscope sweep partial: %s", identity);

    /* The rows of an earlier, interrupted run of this sweep. */
    FILE *old = fopen(p->path, "r");
    if (old) {
        char line[ROW_MAX + 32];
        bool torn;
        if (!read_line(old, line, sizeof line, &torn) || strcmp(line, head) != 0) {
            fclose(old);
            return cli_fail(CLI_USAGE, p->path, "left by a different sweep; remove it, or run "
                            "the sweep it was for again to resume it");
        }
        while (read_line(old, line, sizeof line, &torn)) {
            char *tab = strchr(line, '\t'), *end;
            errno = 0;
            unsigned long long i = strtoull(line, &end, 10);
            if (!tab || end != tab || errno || i >= total || p->rows[i] ||
                !sweep_read_row(sw, i, tab + 1) || skip[i])
                continue; /* not a row of this sweep: computed again */
            if (!(p->rows[i] = strdup(tab + 1))) {
                fclose(old);
                return cli_fail(CLI_FAILED, "sweep", "out of memory");
            }
            skip[i] = 1;
            p->resumed++;
        }
        fclose(old);
    }
    /* The partial file again, with the good rows only (a torn one goes). */
    p->fp = fopen(p->path, "w");
    if (!p->fp)
        return cli_fail(CLI_FAILED, p->path, "cannot write: %s", strerror(errno));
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
    if (p->fp)
        fclose(p->fp);
    if (complete && p->path)
        unlink(p->path);
    size_t total = p->sw ? sweep_points(p->sw) : 0;
    for (size_t i = 0; p->rows && i < total; i++)
        free(p->rows[i]);
    free(p->rows);
    free(p->path);
    *p = (struct sweep_progress){ 0 };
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
    uint64_t index, count;
    char **rows;
    size_t row_count;
};

static void free_part(struct part *p)
{
    for (size_t i = 0; i < p->row_count; i++)
        free(p->rows[i]);
    free(p->rows);
}

/* Reads a shard's CSV: its comment line, the header, the rows. */
static int read_part(struct part *p, char *identity, size_t identity_len, char *header,
                     size_t header_len)
{
    FILE *fp = fopen(p->path, "r");
    if (!fp)
        return cli_fail(CLI_USAGE, p->path, "cannot open: %s", strerror(errno));
    char line[1024];
    bool torn;
    int rc = CLI_OK;
    unsigned long long i, n;
    int at = 0;
    if (!read_line(fp, line, sizeof line, &torn) ||
        sscanf(line, "# jamscope sweep shard %llu/%llu: %n", &i, &n, &at) != 2 || !at) {
        rc = cli_fail(CLI_USAGE, p->path, "not a shard of a sweep (made with --shard I/N)");
        goto out;
    }
    p->index = i;
    p->count = n;
    snprintf(identity, identity_len, "%s", line + at);
    if (!read_line(fp, header, header_len, &torn)) {
        rc = cli_fail(CLI_USAGE, p->path, "no CSV header");
        goto out;
    }
    size_t cap = 0;
    while (read_line(fp, line, sizeof line, &torn)) {
        if (p->row_count == cap) {
            cap = cap ? 2 * cap : 64;
            char **grown = realloc(p->rows, cap * sizeof *grown);
            if (!grown) {
                rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
                goto out;
            }
            p->rows = grown;
        }
        if (!(p->rows[p->row_count] = strdup(line))) {
            rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
            goto out;
        }
        p->row_count++;
    }
    if (torn)
        rc = cli_fail(CLI_USAGE, p->path, "its last row is cut short: the shard did not finish");
out:
    fclose(fp);
    return rc;
}

/* The sweep an identity names (for plots of a merge). */
static int sweep_from_identity(const char *identity, struct sweep *sw)
{
    char model[16];
    int dual, tracer;
    size_t n, count;
    double first, step;
    unsigned long long seeds, steps;
    if (sscanf(identity, "model=%15s dual=%d N=%zu densities=%lg+%lg*%zu seeds=%llu "
                         "steps=%llu tracer=%d",
               model, &dual, &n, &first, &step, &count, &seeds, &steps, &tracer) != 9 ||
        !n || !count || !seeds || count > 1000000 || seeds > (1u << 20))
        return CLI_USAGE;
    sw->road = strcmp(model, "road2d") == 0;
    sw->random = strcmp(model, "nasch") == 0;
    if (sw->random) {
        const char *r = strstr(identity, " vmax=");
        int sts, start;
        unsigned long long warmup;
        jam_nasch_params_init(&sw->nasch);
        if (!r || sscanf(r, " vmax=%u p=%lg p0=%lg sts=%d start=%d warmup=%llu",
                         &sw->nasch.vmax, &sw->nasch.p, &sw->nasch.p0, &sts, &start,
                         &warmup) != 6 ||
            jam_nasch_check(&sw->nasch, NULL, 0) != JAM_OK)
            return CLI_USAGE;
        sw->nasch.slow_to_start = sts;
        sw->nasch.start_moving = start;
        sw->warmup = warmup;
    } else if (!sw->road && jam_rule_from_name(model, &sw->model.rule) != JAM_OK) {
        return CLI_USAGE;
    }
    sw->k_count = sw->lane_count = 1;
    sw->ks[0] = 1;
    sw->lanes[0] = JAM_LANE_LEFT_FIRST;
    if (sw->road) {
        const char *k = strstr(identity, " K="), *l = strstr(identity, " lanes="),
                   *r = strstr(identity, " rows=");
        if (!k || !l || !r)
            return CLI_USAGE;
        sw->k_count = 0;
        for (const char *p = k + 3; *p && *p != ' ' && sw->k_count < SWEEP_VARIANTS;) {
            char *end;
            unsigned long v = strtoul(p, &end, 10);
            if (end == p || v == 0)
                return CLI_USAGE;
            sw->ks[sw->k_count++] = v;
            p = *end == ',' ? end + 1 : end;
        }
        sw->lane_count = 0;
        char word[16];
        for (const char *p = l + 7; *p && *p != ' ' && sw->lane_count < SWEEP_VARIANTS;) {
            size_t len = strcspn(p, ", ");
            snprintf(word, sizeof word, "%.*s", (int)len, p);
            if (jam_lane_change_parse(word, &sw->lanes[sw->lane_count++]) != JAM_OK)
                return CLI_USAGE;
            p += len + (p[len] == ',');
        }
        snprintf(word, sizeof word, "%.*s", (int)strcspn(r + 6, " "), r + 6);
        if (jam_rows_parse(word, &sw->rows) != JAM_OK)
            return CLI_USAGE;
        const char *c = strstr(identity, " compete=");
        sw->compete = JAM_COMPETE_OCCUPIED;
        if (c) {
            snprintf(word, sizeof word, "%.*s", (int)strcspn(c + 9, " "), c + 9);
            if (jam_compete_parse(word, &sw->compete) != JAM_OK)
                return CLI_USAGE;
        }
        if (!sw->k_count || !sw->lane_count)
            return CLI_USAGE;
    }
    sw->model.dual = dual;
    sw->n = n;
    sw->rho_count = count;
    sw->seeds = seeds;
    sw->steps = steps;
    sw->tracers = tracer;
    sw->rhos = malloc(count * sizeof *sw->rhos);
    if (!sw->rhos)
        return CLI_FAILED;
    for (size_t k = 0; k < count; k++)
        sw->rhos[k] = first + (double)k * step;
    return CLI_OK;
}

int sweep_merge(char **paths, size_t count, struct sweep *sw, char ***rows_out)
{
    struct part *parts = calloc(count, sizeof *parts);
    char identity[512] = "", header[512] = "";
    int rc = parts ? CLI_OK : cli_fail(CLI_FAILED, "sweep", "out of memory");
    for (size_t k = 0; rc == CLI_OK && k < count; k++) {
        char id[512], head[512];
        parts[k].path = paths[k];
        if ((rc = read_part(&parts[k], id, sizeof id, head, sizeof head)) != CLI_OK)
            break;
        if (k == 0) {
            snprintf(identity, sizeof identity, "%s", id);
            snprintf(header, sizeof header, "%s", head);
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
    }
    if (rc == CLI_OK && (rc = sweep_from_identity(identity, sw)) != CLI_OK)
        rc = cli_fail(rc, paths[0], "its sweep line cannot be read: %s", identity);
    uint64_t shards = rc == CLI_OK ? parts[0].count : 0;
    for (uint64_t s = 1; rc == CLI_OK && s <= shards; s++) {
        bool found = false;
        for (size_t k = 0; k < count && !found; k++)
            found = parts[k].index == s;
        if (!found)
            rc = cli_fail(CLI_USAGE, "--merge", "shard %llu/%llu is missing",
                          (unsigned long long)s, (unsigned long long)shards);
    }
    size_t total = rc == CLI_OK ? sweep_points(sw) : 0;
    char **rows = NULL;
    if (rc == CLI_OK) {
        rows = calloc(total ? total : 1, sizeof *rows);
        sw->results = calloc(total ? total : 1, sizeof *sw->results);
        if (sw->random)
            sw->random_results = calloc(total ? total : 1, sizeof *sw->random_results);
        if (!rows || !sw->results || (sw->random && !sw->random_results))
            rc = cli_fail(CLI_FAILED, "sweep", "out of memory");
    }
    for (size_t k = 0; rc == CLI_OK && k < count; k++) {
        struct part *p = &parts[k];
        size_t expect = total / shards + (p->index - 1 < total % shards ? 1 : 0);
        if (p->row_count != expect) {
            rc = cli_fail(CLI_USAGE, p->path, "holds %zu rows, shard %llu/%llu has %zu",
                          p->row_count, (unsigned long long)p->index,
                          (unsigned long long)shards, expect);
            break;
        }
        for (size_t r = 0; r < p->row_count; r++) {
            size_t i = r * shards + (p->index - 1);
            if (!sweep_read_row(sw, i, p->rows[r])) {
                rc = cli_fail(CLI_USAGE, p->path, "row %zu is not a row of this sweep", r + 1);
                break;
            }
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
    return CLI_OK;
}
