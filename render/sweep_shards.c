/*
 * A sweep's files: its shards merged, and its partial file resumed.
 *
 * Shard I/N's CSV starts with one line naming the sweep and the shard,
 * then the usual header and its rows in point (cell) order.  Merging puts
 * the rows back in order: the result is byte for byte the unsharded
 * sweep's CSV.
 *
 * While a sweep runs, each finished point's row goes to OUT.partial (with
 * its point number, flushed at once); started again with the same options
 * and output, the sweep reads the rows there, skips those points, and
 * redoes a row torn by the interruption (one without its newline).  The
 * partial file goes when the output is complete.  It is never opened
 * through a link, and one process at a time holds it (a lock).
 *
 * Every number in these files is checked against what it can be before it
 * is used or anything is allocated for it (sweep_rows.c, sweep_identity.c):
 * a merge allocates for the rows it has read, whatever a line claims.
 */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error_internal.h"
#include "sweep_table_internal.h"

#define FAIL jam_error_set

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

enum jam_status jam_sweep_parse_shard(const char *text, uint64_t *index, uint64_t *count,
                                      char *why, size_t why_len)
{
    const char *slash = strchr(text, '/');
    if (!slash) {
        snprintf(why, why_len, "'%s' is not I/N (e.g. 2/8)", text);
        return JAM_EINVAL;
    }
    if (jam_parse_u64(text, (size_t)(slash - text), 0, UINT32_MAX, index, why, why_len) ||
        jam_parse_u64(slash + 1, strlen(slash + 1), (size_t)(slash + 1 - text), UINT32_MAX,
                      count, why, why_len))
        return JAM_EINVAL;
    if (*count == 0 || *index == 0 || *index > *count) {
        snprintf(why, why_len, "'%s': shards are 1/N .. N/N", text);
        return JAM_EINVAL;
    }
    return JAM_OK;
}

/* ---- resuming ---------------------------------------------------------- */

/* Opens OUT.partial for reading and writing, never through a link, and
 * takes its lock: one process at a time runs a sweep into an output. */
static enum jam_status open_partial(const char *path, int *fd_out, struct jam_error *err)
{
    for (int tries = 0; tries < 8; tries++) {
        int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC, 0666);
        if (fd < 0)
            return errno == ELOOP
                       ? FAIL(err, JAM_EINVAL, path, "is a symbolic link; a partial file is "
                              "not followed through one (remove it)")
                       : FAIL(err, JAM_EIO, path, "cannot open: %s", strerror(errno));
        struct stat st, now;
        if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            close(fd);
            return FAIL(err, JAM_EINVAL, path, "is not a regular file; remove it");
        }
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            close(fd);
            return e == EWOULDBLOCK
                       ? FAIL(err, JAM_EINVAL, path, "another jamscope is running this sweep "
                              "into the same output now; wait for it, or give another -o")
                       : FAIL(err, JAM_EIO, path, "cannot lock: %s", strerror(e));
        }
        /* The lock is on the file we opened: if the run that held it
         * finished and removed it meanwhile, open the name again. */
        if (stat(path, &now) == 0 && now.st_ino == st.st_ino && now.st_dev == st.st_dev) {
            *fd_out = fd;
            return JAM_OK;
        }
        close(fd);
    }
    return FAIL(err, JAM_EIO, path, "keeps being replaced by another process");
}

/* Reads back the rows an earlier, interrupted run of this sweep left. */
static enum jam_status read_partial(jam_sweep_table *t, int fd, const char *head,
                                    size_t *resumed, struct jam_error *err)
{
    int copy = dup(fd);
    FILE *old = copy >= 0 ? fdopen(copy, "r") : NULL;
    if (!old) {
        if (copy >= 0)
            close(copy);
        return FAIL(err, JAM_EIO, t->partial_path, "cannot read: %s", strerror(errno));
    }
    char line[SWEEP_ROW_MAX + 32];
    enum line_read got = read_line(old, line, sizeof line);
    if (got == LINE_END) {
        fclose(old);
        return JAM_OK; /* new, or emptied */
    }
    if (got != LINE_OK || strcmp(line, head) != 0) {
        fclose(old);
        return FAIL(err, JAM_EINVAL, t->partial_path, "left by a different sweep; remove it, "
                    "or run the sweep it was for again to resume it");
    }
    while (read_line(old, line, sizeof line) == LINE_OK) {
        char *tab = strchr(line, '\t');
        uint64_t i;
        if (!tab)
            continue;
        *tab = '\0';
        /* Not a row of this sweep's (or this shard's): computed again. */
        if (!jam_sweep_canonical_u64(line, &i) || i >= t->points || t->held[i] ||
            !jam_sweep_table_mine(t, i) || !jam_sweep_read_row(t, i, tab + 1, false, NULL, 0))
            continue;
        if (!jam_sweep_read_row(t, i, tab + 1, true, NULL, 0)) {
            fclose(old);
            return FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
        }
        (*resumed)++;
    }
    fclose(old);
    return JAM_OK;
}

enum jam_status jam_sweep_table_resume(jam_sweep_table *t, const char *output,
                                       size_t *resumed, struct jam_error *err)
{
    *resumed = 0;
    if (t->cfg.kind == JAM_SWEEP_OPEN || t->partial_path)
        return FAIL(err, JAM_EINVAL, "sweep", "an open road's sweep is not resumed");
    if (!(t->partial_path = jam_output_sibling_name(output, ".partial")))
        return FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
    char head[1200];
    if (t->shards)
        snprintf(head, sizeof head, "# jamscope sweep partial: shard %llu/%llu %s",
                 (unsigned long long)t->shard, (unsigned long long)t->shards, t->identity);
    else
        snprintf(head, sizeof head, "# jamscope sweep partial: %s", t->identity);
    int fd = -1;
    enum jam_status st = open_partial(t->partial_path, &fd, err);
    if (st != JAM_OK)
        return st;
    if ((st = read_partial(t, fd, head, resumed, err)) != JAM_OK) {
        close(fd);
        return st;
    }
    /* The partial file again, with the good rows only (a torn one goes). */
    if (ftruncate(fd, 0) != 0 || lseek(fd, 0, SEEK_SET) != 0 || !(t->partial = fdopen(fd, "w"))) {
        st = FAIL(err, JAM_EIO, t->partial_path, "cannot write: %s", strerror(errno));
        close(fd);
        return st;
    }
    fprintf(t->partial, "%s\n", head);
    for (size_t i = 0; i < t->points; i++)
        if (t->held[i])
            fprintf(t->partial, "%zu\t%s\n", i, t->texts[i]);
    if (fflush(t->partial) != 0)
        return FAIL(err, JAM_EIO, t->partial_path, "write failed: %s", strerror(errno));
    return JAM_OK;
}

const char *jam_sweep_table_partial_path(const jam_sweep_table *t)
{
    return t->partial_path;
}

enum jam_status jam_sweep_table_partial_error(const jam_sweep_table *t,
                                              struct jam_error *err)
{
    if (!t->partial_errno)
        return JAM_OK;
    return FAIL(err, JAM_EIO, t->partial_path, "write failed: %s", strerror(t->partial_errno));
}

void jam_sweep_table_close_partial(jam_sweep_table *t, bool complete)
{
    /* Removed while still locked, so no other run takes a finished
     * sweep's file for an interrupted one. */
    if (complete && t->partial)
        unlink(t->partial_path);
    if (t->partial)
        fclose(t->partial);
    t->partial = NULL;
}

/* ---- shards and merging ------------------------------------------------ */

static const char shard_prefix[] = "# jamscope sweep shard ";

bool jam_sweep_shard_is_open(const char *path)
{
    FILE *fp = fopen(path, "r");
    char line[1024];
    bool ok = fp && read_line(fp, line, sizeof line) == LINE_OK &&
              strncmp(line, shard_prefix, sizeof shard_prefix - 1) == 0 && strstr(line, ": ") &&
              strncmp(strstr(line, ": ") + 2, "lattice=open ", 13) == 0;
    if (fp)
        fclose(fp);
    return ok;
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
static enum jam_status read_head(struct part *p, char *identity, size_t identity_len,
                                 char *header, size_t header_len, struct jam_error *err)
{
    char line[1024], at[600];
    if (!(p->fp = fopen(p->path, "r")))
        return FAIL(err, JAM_EINVAL, p->path, "cannot open: %s", strerror(errno));
    p->line = 1;
    char *slash, *colon;
    bool ok = read_line(p->fp, line, sizeof line) == LINE_OK &&
              strncmp(line, shard_prefix, sizeof shard_prefix - 1) == 0 &&
              (slash = strchr(line + sizeof shard_prefix - 1, '/')) &&
              (colon = strstr(slash, ": "));
    if (!ok)
        return FAIL(err, JAM_EINVAL, p->path, "not a shard of a sweep (made with --shard I/N)");
    *slash = *colon = '\0';
    const char *index = line + sizeof shard_prefix - 1;
    if (!jam_sweep_canonical_u64(index, &p->index) ||
        !jam_sweep_canonical_u64(slash + 1, &p->count) || p->count == 0 ||
        p->count > UINT32_MAX || p->index == 0 || p->index > p->count)
        return FAIL(err, JAM_EINVAL, where(p, at, sizeof at), "shard '%s/%s' is not I/N with "
                    "1 <= I <= N <= %u", index, slash + 1, UINT32_MAX);
    snprintf(identity, identity_len, "%s", colon + 2);
    p->line = 2;
    if (read_line(p->fp, header, header_len) != LINE_OK)
        return FAIL(err, JAM_EINVAL, p->path, "no CSV header");
    return JAM_OK;
}

/* The shard's rows, each checked against its row of the sweep; no more
 * are read than the shard can have. */
static enum jam_status read_rows(struct part *p, jam_sweep_table *t, uint64_t shards,
                                 struct jam_error *err)
{
    size_t total = jam_sweep_table_rows(t);
    size_t expect = total / shards + (p->index - 1 < total % shards ? 1 : 0);
    char line[SWEEP_ROW_MAX + 2], at[600], why[400];
    enum line_read got;
    while ((got = read_line(p->fp, line, sizeof line)) == LINE_OK) {
        p->line++;
        if (p->row_count == expect)
            return FAIL(err, JAM_EINVAL, where(p, at, sizeof at), "holds more than %zu rows, "
                        "shard %llu/%llu has %zu", expect, (unsigned long long)p->index,
                        (unsigned long long)shards, expect);
        size_t i = p->row_count * shards + (p->index - 1);
        if (!jam_sweep_read_row(t, i, line, false, why, sizeof why))
            return FAIL(err, JAM_EINVAL, where(p, at, sizeof at), "%s", why);
        if (p->row_count % 64 == 0) {
            char **grown = realloc(p->rows, (p->row_count + 64) * sizeof *grown);
            if (!grown)
                return FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
            p->rows = grown;
        }
        if (!(p->rows[p->row_count] = strdup(line)))
            return FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
        p->row_count++;
    }
    p->line++;
    if (got == LINE_TORN)
        return FAIL(err, JAM_EINVAL, p->path, "its last row is cut short: the shard did not "
                    "finish");
    if (got == LINE_BAD)
        return FAIL(err, JAM_EINVAL, where(p, at, sizeof at), "longer than any row of a sweep, "
                    "or not text");
    if (ferror(p->fp))
        return FAIL(err, JAM_EINVAL, p->path, "cannot read: %s", strerror(errno ? errno : EIO));
    if (p->row_count != expect)
        return FAIL(err, JAM_EINVAL, p->path, "holds %zu rows, shard %llu/%llu has %zu",
                    p->row_count, (unsigned long long)p->index, (unsigned long long)shards,
                    expect);
    return JAM_OK;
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

/* Part k's first lines against the first part's: one sweep's, once. */
static enum jam_status check_part(struct part *parts, size_t k, const char *const *paths,
                                  jam_sweep_table **t, const char *id, const char *head,
                                  struct jam_error *err)
{
    char why[300];
    if (k == 0) {
        if (jam_sweep_table_from_identity(id, t, why, sizeof why) != JAM_OK)
            return FAIL(err, JAM_EINVAL, paths[0], "its sweep line cannot be read: %s", why);
        const char *want = jam_sweep_table_header(*t);
        if (strlen(head) + 1 != strlen(want) || strncmp(head, want, strlen(head)))
            return FAIL(err, JAM_EINVAL, paths[0], "line 2 is not the CSV header of its sweep");
        return JAM_OK;
    }
    if (parts[k].count != parts[0].count)
        return FAIL(err, JAM_EINVAL, paths[k], "one of %llu shards, and %s one of %llu",
                    (unsigned long long)parts[k].count, paths[0],
                    (unsigned long long)parts[0].count);
    if (strcmp(id, jam_sweep_table_identity(*t)) != 0 ||
        strncmp(head, jam_sweep_table_header(*t), strlen(head)) != 0 ||
        strlen(head) + 1 != strlen(jam_sweep_table_header(*t)))
        return FAIL(err, JAM_EINVAL, paths[k], "a shard of another sweep than %s (%s, not %s)",
                    paths[0], id, jam_sweep_table_identity(*t));
    for (size_t j = 0; j < k; j++)
        if (parts[j].index == parts[k].index)
            return FAIL(err, JAM_EINVAL, paths[k], "shard %llu/%llu is given twice (also %s)",
                        (unsigned long long)parts[k].index, (unsigned long long)parts[k].count,
                        paths[j]);
    return JAM_OK;
}

/* Every row read, now held: what is allocated is what was read. */
static enum jam_status hold_rows(jam_sweep_table *t, struct part *parts, size_t count,
                                 struct jam_error *err)
{
    if (!jam_sweep_table_alloc(t, true))
        return FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
    uint64_t shards = parts[0].count;
    char why[8];
    for (size_t k = 0; k < count; k++)
        for (size_t r = 0; r < parts[k].row_count; r++)
            if (!jam_sweep_read_row(t, r * shards + (parts[k].index - 1), parts[k].rows[r], true,
                                    why, sizeof why))
                return FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
    return JAM_OK;
}

enum jam_status jam_sweep_table_merge(const char *const *paths, size_t count,
                                      jam_sweep_table **out, struct jam_error *err)
{
    *out = NULL;
    if (!count)
        return FAIL(err, JAM_EINVAL, "--merge", "give the shard CSVs to merge");
    struct part *parts = calloc(count, sizeof *parts);
    jam_sweep_table *t = NULL;
    enum jam_status st = parts ? JAM_OK : FAIL(err, JAM_ENOMEM, "sweep", "out of memory");
    for (size_t k = 0; st == JAM_OK && k < count; k++) {
        char id[1024], head[512];
        parts[k].path = paths[k];
        st = read_head(&parts[k], id, sizeof id, head, sizeof head, err);
        if (st == JAM_OK)
            st = check_part(parts, k, paths, &t, id, head, err);
        if (st == JAM_OK)
            st = read_rows(&parts[k], t, parts[0].count, err);
    }
    uint64_t shards = st == JAM_OK ? parts[0].count : 0;
    if (st == JAM_OK && count < shards)
        st = FAIL(err, JAM_EINVAL, "--merge", "shard %llu/%llu is missing",
                  (unsigned long long)first_missing(parts, count), (unsigned long long)shards);
    if (st == JAM_OK)
        st = hold_rows(t, parts, count, err);
    for (size_t k = 0; parts && k < count; k++)
        free_part(&parts[k]);
    free(parts);
    if (st != JAM_OK) {
        jam_sweep_table_destroy(t);
        return st;
    }
    *out = t;
    return JAM_OK;
}
