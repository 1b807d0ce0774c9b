/*
 * Output files written atomically: everything goes to a temporary file in
 * the target's folder, which is flushed, synced and renamed over the target
 * only when complete.  SIGINT and SIGTERM remove the temporary file and
 * leave any existing target as it was.
 */
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

/* The one temporary file a run may have open, for the signal handler. */
static char *volatile pending_tmp;

static void on_signal(int sig)
{
    char *tmp = pending_tmp;
    if (tmp)
        unlink(tmp);
    signal(sig, SIG_DFL);
    raise(sig);
}

int cli_output_open(struct cli_output *out, const char *path)
{
    *out = (struct cli_output){ .fp = stdout, .path = path };
    if (!path || strcmp(path, "-") == 0) {
        out->path = NULL;
        return CLI_OK;
    }
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return cli_fail(CLI_FAILED, path, "is a folder, not a file");
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* A device or a pipe (/dev/stdout, /dev/full): write to it as it
         * is; renaming over it would replace the device with a file. */
        out->fp = fopen(path, "w");
        if (!out->fp)
            return cli_fail(CLI_FAILED, path, "cannot open: %s", strerror(errno));
        return CLI_OK;
    }
    size_t len = strlen(path);
    out->tmp = malloc(len + sizeof ".tmp.XXXXXX");
    if (!out->tmp)
        return cli_fail(CLI_FAILED, path, "out of memory");
    memcpy(out->tmp, path, len);
    memcpy(out->tmp + len, ".tmp.XXXXXX", sizeof ".tmp.XXXXXX");
    /* The handler is in place, and the signals held, before the temporary
     * file exists: no moment where an interrupt would leave it behind. */
    struct sigaction sa = { .sa_handler = on_signal };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigprocmask(SIG_BLOCK, &block, &old);
    int fd = mkstemp(out->tmp);
    if (fd >= 0)
        pending_tmp = out->tmp;
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (fd < 0) {
        int e = errno;
        free(out->tmp);
        out->tmp = NULL;
        return cli_fail(CLI_FAILED, path, "cannot create a file here: %s",
                        strerror(e));
    }
    /* mkstemp makes 0600; an output should get the usual 0666 & ~umask. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    out->fp = fdopen(fd, "w");
    if (!out->fp) {
        close(fd);
        unlink(out->tmp);
        pending_tmp = NULL;
        free(out->tmp);
        out->tmp = NULL;
        return cli_fail(CLI_FAILED, path, "cannot open: %s", strerror(errno));
    }
    return CLI_OK;
}

int cli_output_close(struct cli_output *out, bool ok)
{
    const char *name = out->path ? out->path : "stdout";
    int err = 0;
    if (fflush(out->fp) != 0 || ferror(out->fp))
        err = errno ? errno : EIO;
    if (!out->tmp) {
        if (out->path && fclose(out->fp) != 0 && !err)
            err = errno;
        if (ok && err)
            return cli_fail(CLI_FAILED, name, "write failed: %s", strerror(err));
        return ok ? CLI_OK : CLI_FAILED;
    }
    if (!err && fsync(fileno(out->fp)) != 0 && errno != EINVAL)
        err = errno;
    if (fclose(out->fp) != 0 && !err)
        err = errno;
    int rc = ok ? CLI_OK : CLI_FAILED;
    if (ok && !err && rename(out->tmp, out->path) != 0)
        err = errno;
    if (!ok || err) {
        unlink(out->tmp);
        if (ok)
            rc = cli_fail(CLI_FAILED, name, "write failed: %s", strerror(err));
    }
    pending_tmp = NULL;
    free(out->tmp);
    out->tmp = NULL;
    return rc;
}
