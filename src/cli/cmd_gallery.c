/*
 * jamscope gallery: runs every command of a gallery README (gallery_spec.h)
 * into one folder, a few at a time.  Each command runs in a child process
 * (a fork of this one, so no exec and no PATH), from inside the folder, so
 * its `-o NAME` lands there and the command line recorded in the file is
 * the one the README shows.  A child's stderr goes to an anonymous file
 * that is shown only if the command fails: progress lines of parallel
 * commands would interleave.
 */
#include <errno.h>
#include <getopt.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "gallery_spec.h"

#define SPEC_MAX (1u << 20)
#define JOBS_MAX 64

static const char help[] =
    "usage: jamscope gallery [OPTIONS] -o DIR GALLERY.md\n\n"
    "Renders a gallery: runs every jamscope command in the ```sh blocks of\n"
    "GALLERY.md (each writes one file with -o NAME) inside DIR, several at a\n"
    "time, and lists what it made; then DIR/index.html, GALLERY.md as a web\n"
    "page beside the files (every image with the command that made it, the\n"
    "videos playing with their GIF as the fallback), to open from disk or\n"
    "any web server.  gallery/README.md in jamscope's sources is the\n"
    "paper's gallery.\n\n"
    "  -o, --output DIR     the folder to render into (made if missing)\n"
    "  -j, --jobs J         commands run at once (default: the cores)\n"
    "  --images DIR         then copy the files GALLERY.md shows as\n"
    "                       images/NAME into DIR (its committed images)\n"
    "  -h, --help           this text\n";

struct job {
    pid_t pid;
    size_t entry;
    FILE *log;
    double start;
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int read_spec(const char *path, char **text, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return cli_fail(CLI_USAGE, path, "cannot open: %s", strerror(errno));
    char *buf = malloc(SPEC_MAX + 1);
    if (!buf) {
        fclose(fp);
        return cli_fail(CLI_FAILED, path, "out of memory");
    }
    size_t n = fread(buf, 1, SPEC_MAX + 1, fp);
    bool err = ferror(fp);
    fclose(fp);
    if (err || n > SPEC_MAX) {
        free(buf);
        return err ? cli_fail(CLI_FAILED, path, "read failed")
                   : cli_fail(CLI_USAGE, path, "larger than %u bytes", SPEC_MAX);
    }
    *text = buf;
    *len = n;
    return CLI_OK;
}

/* Makes DIR and its missing parents. */
static int make_folder(const char *dir)
{
    char *path = strdup(dir);
    if (!path)
        return cli_fail(CLI_FAILED, dir, "out of memory");
    for (char *p = path + 1;; p++) {
        if (*p != '/' && *p)
            continue;
        char c = *p;
        *p = '\0';
        if (mkdir(path, 0777) != 0 && errno != EEXIST) {
            int e = errno;
            free(path);
            return cli_fail(CLI_FAILED, dir, "cannot make the folder: %s", strerror(e));
        }
        *p = c;
        if (!c)
            break;
    }
    free(path);
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return cli_fail(CLI_FAILED, dir, "is not a folder");
    return CLI_OK;
}

static void child(const char *dir, const struct gallery_entry *e, FILE *log)
{
    if (dup2(fileno(log), STDERR_FILENO) < 0 || chdir(dir) != 0)
        _exit(CLI_FAILED);
    /* A fresh getopt for the command (glibc: optind 0 resets it). */
    optind = 0;
    cli_set_command_line(e->argc, e->argv);
    jam_output_confine(e->output);
    int rc = cli_dispatch(e->argc - 1, e->argv + 1);
    fflush(NULL);
    _exit(rc);
}

/* The failed command's own error line, without its "jamscope: ". */
static void failure_line(FILE *log, char *line, size_t len)
{
    rewind(log);
    line[0] = '\0';
    if (!fgets(line, (int)len, log))
        snprintf(line, len, "failed with no message");
    line[strcspn(line, "\n")] = '\0';
    if (strncmp(line, "jamscope: ", 10) == 0)
        memmove(line, line + 10, strlen(line + 10) + 1);
}

/* Copies DIR/NAME to IMAGES/NAME, atomically. */
static int copy_image(const char *dir, const char *images, const char *name)
{
    size_t a = strlen(dir) + strlen(name) + 2, b = strlen(images) + strlen(name) + 2;
    char *from = malloc(a), *to = malloc(b);
    int rc = CLI_FAILED;
    if (!from || !to) {
        rc = cli_fail(CLI_FAILED, name, "out of memory");
        goto out;
    }
    snprintf(from, a, "%s/%s", dir, name);
    snprintf(to, b, "%s/%s", images, name);
    FILE *in = fopen(from, "rb");
    if (!in) {
        rc = cli_fail(CLI_FAILED, from, "cannot open: %s", strerror(errno));
        goto out;
    }
    struct cli_output o;
    if ((rc = cli_output_open(&o, to)) == CLI_OK) {
        char buf[1 << 16];
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, in)) > 0 && fwrite(buf, 1, n, o.fp) == n) {
        }
        bool ok = !ferror(in) && !ferror(o.fp);
        rc = cli_output_close(&o, ok);
        if (ok == false && rc == CLI_OK)
            rc = cli_fail(CLI_FAILED, from, "read failed");
    }
    fclose(in);
out:
    free(from);
    free(to);
    return rc;
}

/* has() of the page: a file the gallery made. */
static bool made(void *ctx, const char *name)
{
    const struct gallery_spec *spec = ctx;
    for (size_t i = 0; i < spec->count; i++)
        if (strcmp(spec->entries[i].output, name) == 0)
            return true;
    return false;
}

/* DIR/index.html: the spec as a web page beside what it made, written
 * as the commands write theirs: by a child in DIR confined to that one
 * name, so a link planted there is refused, never written through. */
static int write_page(const char *text, size_t len, const struct gallery_spec *spec,
                      const char *dir)
{
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0)
        return cli_fail(CLI_FAILED, "gallery", "cannot start a process: %s", strerror(errno));
    if (pid == 0) {
        if (chdir(dir) != 0)
            _exit(CLI_FAILED);
        jam_output_confine("index.html");
        struct cli_output o;
        int rc = cli_output_open(&o, "index.html");
        if (rc == CLI_OK) {
            char why[200];
            struct jam_writer to = jam_writer_of_file(o.fp);
            bool ok = jam_gallery_page(text, len, made, (void *)spec, &to, why, sizeof why) ==
                      JAM_OK;
            if (!ok)
                cli_fail(CLI_FAILED, "index.html", "%s", why);
            rc = cli_output_close(&o, ok);
            if (rc == CLI_OK && !ok)
                rc = CLI_FAILED;
        }
        fflush(NULL);
        _exit(rc);
    }
    int status;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return cli_fail(CLI_FAILED, "gallery", "wait failed: %s", strerror(errno));
    return WIFEXITED(status) ? WEXITSTATUS(status) : CLI_FAILED;
}

static int run_gallery(const char *path, const struct gallery_spec *spec, const char *dir,
                       unsigned jobs, const char *images)
{
    struct job running[JOBS_MAX];
    size_t active = 0, next = 0, done = 0;
    int rc = CLI_OK;
    double start = now();
    while ((next < spec->count && rc == CLI_OK) || active) {
        while (active < jobs && next < spec->count && rc == CLI_OK) {
            FILE *log = tmpfile();
            if (!log) {
                rc = cli_fail(CLI_FAILED, "gallery", "cannot make a temporary file: %s",
                              strerror(errno));
                break;
            }
            fflush(NULL);
            pid_t pid = fork();
            if (pid < 0) {
                fclose(log);
                rc = cli_fail(CLI_FAILED, "gallery", "cannot start a command: %s",
                              strerror(errno));
                break;
            }
            if (pid == 0)
                child(dir, &spec->entries[next], log);
            running[active++] = (struct job){ pid, next++, log, now() };
        }
        if (!active)
            break;
        int status;
        pid_t pid = wait(&status);
        if (pid < 0) {
            if (errno == EINTR)
                continue;
            return cli_fail(CLI_FAILED, "gallery", "wait failed: %s", strerror(errno));
        }
        size_t k = 0;
        while (k < active && running[k].pid != pid)
            k++;
        if (k == active)
            continue;
        struct job j = running[k];
        running[k] = running[--active];
        const struct gallery_entry *e = &spec->entries[j.entry];
        int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (code != 0) {
            /* One line for the first failure; the commands still running
             * finish, and nothing new starts. */
            if (rc == CLI_OK) {
                char line[512];
                failure_line(j.log, line, sizeof line);
                char where[300];
                snprintf(where, sizeof where, "%s:%u", path, e->line);
                cli_fail(code == CLI_USAGE ? CLI_USAGE : CLI_FAILED, where, "%s: %s",
                         e->output, line);
                rc = code == CLI_USAGE ? CLI_USAGE : CLI_FAILED;
            }
        } else {
            done++;
            printf("  %-32s %6.2f s\n", e->output, now() - j.start);
            fflush(stdout);
        }
        fclose(j.log);
    }
    if (rc != CLI_OK)
        return rc;
    for (size_t i = 0; images && i < spec->image_count; i++)
        if ((rc = copy_image(dir, images, spec->images[i].name)) != CLI_OK)
            return rc;
    printf("gallery: %zu files in %s (%.1f s)%s%s\n", done, dir, now() - start,
           images ? ", images copied to " : "", images ? images : "");
    return CLI_OK;
}

int cmd_gallery(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "output", required_argument, NULL, 'o' },
        { "jobs", required_argument, NULL, 'j' },
        { "images", required_argument, NULL, 'i' },
        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    const char *dir = NULL, *images = NULL;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    uint64_t jobs = cores < 1 ? 1 : cores > JOBS_MAX ? JOBS_MAX : (uint64_t)cores;
    int opt, rc;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":ho:j:", longopts, NULL)) != -1) {
        switch (opt) {
        case 'h':
            cli_help(help);
            return CLI_OK;
        case 'o':
            dir = optarg;
            break;
        case 'i':
            images = optarg;
            break;
        case 'j':
            if ((rc = cli_parse_u64("--jobs", optarg, JOBS_MAX, &jobs)))
                return rc;
            if (jobs == 0)
                return cli_fail(CLI_USAGE, "--jobs", "at least 1");
            break;
        default:
            return cli_bad_option("gallery", opt, argv);
        }
    }
    if (optind + 1 != argc)
        return cli_fail(CLI_USAGE, "gallery", optind == argc ? "give the gallery's README "
                        "(gallery/README.md)" : "one gallery at a time");
    if (!dir)
        return cli_fail(CLI_USAGE, "gallery", "give the folder to render into with -o DIR");
    const char *path = argv[optind];
    char *text = NULL;
    size_t len = 0;
    if ((rc = read_spec(path, &text, &len)) != CLI_OK)
        return rc;
    struct gallery_spec spec;
    char why[256];
    int parsed = gallery_spec_parse(text, len, &spec, why, sizeof why);
    if (parsed != 0) {
        free(text);
        /* why is "LINE:COLUMN: reason": the place joins the file's name. */
        char where[300];
        const char *reason = strstr(why, ": ");
        int at = reason ? (int)(reason - why) : 0;
        snprintf(where, sizeof where, "%s:%.*s", path, at, why);
        return cli_fail(CLI_USAGE, where, "%s", reason ? reason + 2 : why);
    }
    if (spec.count == 0) {
        free(text);
        gallery_spec_free(&spec);
        return cli_fail(CLI_USAGE, path, "no jamscope commands in its ```sh blocks");
    }
    rc = make_folder(dir);
    if (rc == CLI_OK && images)
        rc = make_folder(images);
    if (rc == CLI_OK)
        rc = run_gallery(path, &spec, dir, (unsigned)jobs, images);
    if (rc == CLI_OK)
        rc = write_page(text, len, &spec, dir);
    free(text);
    gallery_spec_free(&spec);
    return rc;
}
