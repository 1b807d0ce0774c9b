/*
 * Output files that never harm what is already on disk.
 *
 * The path is resolved first, one symbolic link at a time:
 *  - a link is written through: what is renamed into place is its final
 *    target, and the link stays as it was (a dangling link gets its target
 *    made);
 *  - a link of /proc/PID/fd (/dev/stdout, /dev/fd/N, /proc/self/fd/N) names
 *    an open file, not a place on disk: our own descriptor is duplicated
 *    and written like the shell's redirection (`>>` appends, `>` has
 *    truncated), another process's is opened for appending;
 *  - anything that is not a regular file (a device, a FIFO, a socket) is
 *    opened and streamed into directly; a folder is refused.
 * A regular file (or a new one) is written to a file with no name in the
 * target's folder (Linux's O_TMPFILE), so no signal, not even SIGKILL, can
 * leave a temporary behind; only once it is complete, flushed and synced
 * is it given a name beside the target (linkat, with every signal held
 * off) and renamed over it.  Where the file system has no O_TMPFILE, the
 * temporary is a named file made with O_EXCL (a link planted under its
 * name is never followed), removed by every terminating signal.  Either
 * way it has the mode the target has or else 0666 & ~umask, and a name
 * within the file system's limit however long the target's is.
 * Concurrent writers each rename a whole file: the last rename wins,
 * nothing is ever mixed.
 */
/* O_TMPFILE is Linux's, declared by glibc for _GNU_SOURCE. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "jamscope_render.h"

/* Fills err and returns st: the one way this file reports a failure. */
static enum jam_status fail(struct jam_output_error *err, enum jam_status st, int errnum,
                            const char *fmt, ...) __attribute__((format(printf, 4, 5)));

static enum jam_status fail(struct jam_output_error *err, enum jam_status st, int errnum,
                            const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->why, sizeof err->why, fmt, ap);
        va_end(ap);
        err->errnum = errnum;
    }
    return st;
}

struct jam_output {
    FILE *fp;
    bool own;          /* fp is ours to close (not stdout) */
    char *target;      /* the regular file renamed onto */
    char *tmp;         /* the temporary's name, once it has one */
    bool nameless;     /* the temporary is an O_TMPFILE, named at close */
};

/* The one named temporary file a run may have, for the signal handler. */
static char *volatile pending_tmp;

/* The signals whose default action ends the process (but for SIGKILL and
 * SIGSTOP, which no handler sees, and the core-dumping faults). */
static const int terminating[] = { SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1, SIGUSR2,
                                   SIGALRM, SIGPIPE, SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ,
                                   SIGPOLL };
#define TERMINATING (sizeof terminating / sizeof terminating[0])

static void on_signal(int sig)
{
    char *tmp = pending_tmp;
    if (tmp)
        unlink(tmp);
    signal(sig, SIG_DFL);
    raise(sig);
}

/* Our handler on every terminating signal left at its default (one the
 * caller ignores, as nohup does SIGHUP, stays ignored). */
static void handle_signals(void)
{
    static bool done;
    if (done)
        return;
    done = true;
    for (size_t i = 0; i < TERMINATING; i++) {
        struct sigaction old, sa = { .sa_handler = on_signal };
        sigemptyset(&sa.sa_mask);
        if (sigaction(terminating[i], NULL, &old) == 0 && old.sa_handler == SIG_DFL)
            sigaction(terminating[i], &sa, NULL);
    }
}

static void hold_signals(sigset_t *old)
{
    sigset_t block;
    sigemptyset(&block);
    for (size_t i = 0; i < TERMINATING; i++)
        sigaddset(&block, terminating[i]);
    sigprocmask(SIG_BLOCK, &block, old);
}

char *jam_output_sibling_name(const char *path, const char *suffix)
{
    const char *slash = strrchr(path, '/'), *base = slash ? slash + 1 : path;
    size_t dir = (size_t)(base - path), len = strlen(base), more = strlen(suffix);
    char *name = malloc(dir + NAME_MAX + 1);
    if (!name)
        return NULL;
    if (len + more <= NAME_MAX) {
        snprintf(name, dir + NAME_MAX + 1, "%s%s", path, suffix);
        return name;
    }
    /* Too long with the suffix: a shortened name with a hash of the
     * whole one, the same on every run (a partial file is found again). */
    uint64_t h = UINT64_C(14695981039346656037);
    for (const char *c = base; *c; c++)
        h = (h ^ (unsigned char)*c) * UINT64_C(1099511628211);
    size_t keep = NAME_MAX - more - 17;
    snprintf(name, dir + NAME_MAX + 1, "%.*s%.*s~%016llx%s", (int)dir, path, (int)keep, base,
             (unsigned long long)h, suffix);
    return name;
}

/* What a path turned out to name once its links were followed. */
enum target_kind { TARGET_FILE, TARGET_NEW, TARGET_STREAM, TARGET_OWN_FD, TARGET_OTHER_FD,
                   TARGET_DIR };

struct target {
    enum target_kind kind;
    char *path; /* the final target (malloc'ed) */
    int fd;     /* TARGET_OWN_FD: our descriptor */
    struct stat st;
};

/* The folder part of `path` ("." for a bare name), malloc'ed. */
static char *folder_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return strdup(".");
    if (slash == path)
        return strdup("/");
    return strndup(path, (size_t)(slash - path));
}

/* `link` read relative to the folder `dir`, malloc'ed. */
static char *join(const char *dir, const char *link)
{
    if (link[0] == '/')
        return strdup(link);
    size_t a = strlen(dir), b = strlen(link);
    char *p = malloc(a + b + 2);
    if (p) {
        memcpy(p, dir, a);
        p[a] = '/';
        memcpy(p + a + 1, link, b + 1);
    }
    return p;
}

/* Whether `dir` (a canonical path) is a process's table of descriptors:
 * /proc/PID/fd or /proc/PID/task/TID/fd.  Sets *pid. */
static bool is_fd_table(const char *dir, long *pid)
{
    if (strncmp(dir, "/proc/", 6) != 0)
        return false;
    char *end;
    *pid = strtol(dir + 6, &end, 10);
    if (end == dir + 6)
        return false;
    if (strcmp(end, "/fd") == 0)
        return true;
    if (strncmp(end, "/task/", 6) != 0)
        return false;
    const char *tid = end + 6;
    strtol(tid, &end, 10);
    return end != tid && strcmp(end, "/fd") == 0;
}

static char *read_link(const char *path)
{
    for (size_t cap = 256; cap <= 65536; cap *= 2) {
        char *buf = malloc(cap);
        if (!buf)
            return NULL;
        ssize_t n = readlink(path, buf, cap);
        if (n < 0) {
            free(buf);
            return NULL;
        }
        if ((size_t)n < cap) {
            buf[n] = '\0';
            return buf;
        }
        free(buf);
    }
    errno = ENAMETOOLONG;
    return NULL;
}

/* A gallery's command may write only its own output (jam_output_confine). */
static const char *confined_to;

void jam_output_confine(const char *name)
{
    confined_to = name;
}

/* Whether a confined command may write `path`: the name its gallery line
 * gives (or, for a frame pattern with '%', a plain name beside it), in the
 * working folder, not a link.  Checked where the file is opened, so every
 * spelling of -o the option parser takes is seen. */
static bool allowed(const char *path)
{
    if (!confined_to)
        return true;
    struct stat st;
    bool plain = path[0] && path[0] != '.' && !strchr(path, '/') &&
                 !(lstat(path, &st) == 0 && S_ISLNK(st.st_mode));
    return plain && (strcmp(path, confined_to) == 0 || strchr(confined_to, '%'));
}

/* Follows `path`'s links: JAM_OK, or JAM_EINVAL (bad input: a folder, an
 * empty name, a confined command's other file) / JAM_EIO, said in err
 * (NULL: quietly). */
static enum jam_status resolve(const char *path, struct target *t, struct jam_output_error *err)
{
    *t = (struct target){ .fd = -1 };
    if (!path[0])
        return fail(err, JAM_EINVAL, 0, "the file name is empty");
    if (!allowed(path))
        return fail(err, JAM_EINVAL, 0, "a gallery command writes only its own file (%s) in "
                    "the gallery's folder", confined_to);
    char *cur = strdup(path);
    for (int hops = 0; cur; hops++) {
        if (lstat(cur, &t->st) != 0) {
            int e = errno;
            if (e == ENOENT) {
                t->kind = TARGET_NEW;
                t->path = cur;
                return JAM_OK;
            }
            free(cur);
            return fail(err, JAM_EIO, e, "cannot write here: %s", strerror(e));
        }
        if (!S_ISLNK(t->st.st_mode))
            break;
        if (hops == 40) {
            free(cur);
            return fail(err, JAM_EIO, ELOOP, "too many symbolic links");
        }
        char *dir = folder_of(cur), *canon = dir ? realpath(dir, NULL) : NULL;
        long pid;
        if (canon && is_fd_table(canon, &pid)) {
            const char *name = strrchr(cur, '/');
            char *end;
            long fd = strtol(name ? name + 1 : cur, &end, 10);
            bool own = pid == (long)getpid() && *end == '\0' && fd >= 0 && fd <= INT_MAX;
            t->kind = own ? TARGET_OWN_FD : TARGET_OTHER_FD;
            t->fd = own ? (int)fd : -1;
            t->path = cur;
            free(canon);
            free(dir);
            return JAM_OK;
        }
        free(canon);
        char *link = read_link(cur);
        char *next = link && dir ? join(dir, link) : NULL;
        free(link);
        free(dir);
        free(cur);
        cur = next;
    }
    if (!cur)
        return fail(err, JAM_EIO, errno, "cannot follow the link: %s", strerror(errno));
    t->path = cur;
    if (S_ISDIR(t->st.st_mode)) {
        free(cur);
        t->path = NULL;
        return fail(err, JAM_EINVAL, EISDIR, "is a folder, not a file");
    }
    t->kind = S_ISREG(t->st.st_mode) ? TARGET_FILE : TARGET_STREAM;
    return JAM_OK;
}

/* Opens a stream written directly (no temporary file, no rename). */
static enum jam_status open_direct(struct jam_output *out, struct target *t,
                                   struct jam_output_error *err)
{
    int fd;
    if (t->kind == TARGET_OWN_FD)
        fd = fcntl(t->fd, F_DUPFD_CLOEXEC, 3);
    else
        fd = open(t->path, O_WRONLY | O_NOCTTY | O_CLOEXEC |
                               (t->kind == TARGET_OTHER_FD ? O_APPEND : 0));
    int e = errno;
    free(t->path);
    if (fd < 0)
        return fail(err, JAM_EIO, e, "cannot open: %s", strerror(e));
    out->fp = fdopen(fd, "w");
    if (!out->fp) {
        e = errno;
        close(fd);
        return fail(err, JAM_EIO, e, "cannot open: %s", strerror(e));
    }
    out->own = true;
    return JAM_OK;
}

/* A named temporary file beside the target, made with O_EXCL, the signal
 * handlers in place before it exists; its descriptor or -1 (errno). */
static int make_named(struct jam_output *out)
{
    if (!(out->tmp = jam_output_sibling_name(out->target, ".tmp.XXXXXX"))) {
        errno = ENOMEM;
        return -1;
    }
    handle_signals();
    sigset_t old;
    hold_signals(&old);
    int fd = mkstemp(out->tmp);
    int e = errno;
    if (fd >= 0) {
        pending_tmp = out->tmp;
        fcntl(fd, F_SETFD, FD_CLOEXEC);
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (fd < 0) {
        free(out->tmp);
        out->tmp = NULL;
        errno = e;
    }
    return fd;
}

/* The temporary file: nameless in the target's folder where the file
 * system allows, else named; its descriptor or -1 (errno set). */
static int make_temporary(struct jam_output *out)
{
#ifdef O_TMPFILE
    char *dir = folder_of(out->target);
    if (!dir) {
        errno = ENOMEM;
        return -1;
    }
    int fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
    int e = errno;
    free(dir);
    if (fd >= 0) {
        out->nameless = true;
        return fd;
    }
    /* No O_TMPFILE here (the kernel, or the file system): a named one. */
    if (e != EOPNOTSUPP && e != EISDIR && e != EINVAL && e != ENOTSUP) {
        errno = e;
        return -1;
    }
#endif
    return make_named(out);
}

/* Gives the nameless file a name beside the target, to be renamed over
 * it: 0 or an errno.  Signals are held by the caller. */
static int name_it(struct jam_output *out, int fd)
{
    char proc[64];
    snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
    for (unsigned tries = 0; tries < 100; tries++) {
        free(out->tmp);
        if (!(out->tmp = jam_output_sibling_name(out->target, ".tmp.XXXXXX")))
            return ENOMEM;
        static const char letters[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
        struct timespec now;
        clock_gettime(CLOCK_REALTIME, &now);
        uint64_t r = ((uint64_t)getpid() << 32) ^ (uint64_t)now.tv_nsec ^ ((uint64_t)tries << 20);
        char *x = out->tmp + strlen(out->tmp) - 6;
        for (int i = 0; i < 6; i++, r = r * 6364136223846793005u + 1442695040888963407u)
            x[i] = letters[(r >> 33) % (sizeof letters - 1)];
        if (linkat(AT_FDCWD, proc, AT_FDCWD, out->tmp, AT_SYMLINK_FOLLOW) == 0) {
            pending_tmp = out->tmp;
            return 0;
        }
        if (errno != EEXIST)
            return errno;
    }
    return EEXIST;
}

static enum jam_status open_file(struct jam_output *out, struct target *t,
                                 struct jam_output_error *err)
{
    out->target = t->path;
    int fd = make_temporary(out);
    if (fd < 0) {
        int e = errno;
        return fail(err, JAM_EIO, e, "cannot create a file here: %s", strerror(e));
    }
    /* The temporary is made 0600: an existing file keeps its mode (and,
     * for root, its owner); a new one gets what open() would give. */
    if (t->kind == TARGET_FILE) {
        if (geteuid() == 0 && fchown(fd, t->st.st_uid, t->st.st_gid) != 0)
            t->st.st_mode &= 0777; /* no set-id bits for another owner */
        fchmod(fd, t->st.st_mode & 07777);
    } else {
        mode_t mask = umask(0);
        umask(mask);
        fchmod(fd, 0666 & ~mask);
    }
    out->fp = fdopen(fd, "w");
    if (!out->fp) {
        int e = errno;
        close(fd);
        return fail(err, JAM_EIO, e, "cannot open: %s", strerror(e));
    }
    out->own = true;
    return JAM_OK;
}

enum jam_status jam_output_open(const char *path, jam_output **result,
                                struct jam_output_error *err)
{
    *result = NULL;
    if (err)
        *err = (struct jam_output_error){ 0 };
    jam_output *out = calloc(1, sizeof *out);
    if (!out)
        return fail(err, JAM_ENOMEM, ENOMEM, "out of memory");
    if (!path || strcmp(path, "-") == 0) {
        out->fp = stdout;
        *result = out;
        return JAM_OK;
    }
    struct target t;
    enum jam_status st = resolve(path, &t, err);
    if (st == JAM_OK)
        st = t.kind == TARGET_FILE || t.kind == TARGET_NEW ? open_file(out, &t, err)
                                                            : open_direct(out, &t, err);
    if (st != JAM_OK) {
        jam_output_close(out, false, NULL);
        return st;
    }
    *result = out;
    return JAM_OK;
}

FILE *jam_output_stream(jam_output *out)
{
    return out->fp;
}

bool jam_output_is_file(const char *path)
{
    if (!path || strcmp(path, "-") == 0)
        return false;
    struct target t;
    if (resolve(path, &t, NULL) != JAM_OK)
        return false;
    free(t.path);
    return t.kind == TARGET_FILE || t.kind == TARGET_NEW;
}

enum jam_status jam_output_close(jam_output *out, bool ok, struct jam_output_error *err)
{
    if (err)
        *err = (struct jam_output_error){ 0 };
    if (!out)
        return ok ? JAM_OK : JAM_EIO;
    int e = 0;
    errno = 0;
    if (out->fp && (fflush(out->fp) != 0 || ferror(out->fp)))
        e = errno ? errno : EIO;
    if (!out->target) {
        if (out->own && out->fp && fclose(out->fp) != 0 && !e)
            e = errno;
        free(out);
        if (ok && e)
            return fail(err, JAM_EIO, e, "write failed: %s", strerror(e));
        return ok ? JAM_OK : JAM_EIO;
    }
    if (out->fp && ok && !e && fsync(fileno(out->fp)) != 0 && errno != EINVAL)
        e = errno;
    sigset_t old;
    hold_signals(&old);
    /* The nameless file gets its name only now, complete. */
    if (out->nameless && ok && !e && out->fp)
        e = name_it(out, fileno(out->fp));
    if (out->fp && fclose(out->fp) != 0 && !e && ok)
        e = errno;
    if (ok && !e && out->tmp && rename(out->tmp, out->target) != 0)
        e = errno;
    if ((!ok || e) && out->tmp)
        unlink(out->tmp);
    pending_tmp = NULL;
    sigprocmask(SIG_SETMASK, &old, NULL);
    free(out->tmp);
    free(out->target);
    free(out);
    if (ok && e)
        return fail(err, JAM_EIO, e, "write failed: %s", strerror(e));
    return ok ? JAM_OK : JAM_EIO;
}
