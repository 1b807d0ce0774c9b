/*
 * Fuzz target over whole command lines: the input is one argument a line
 * (after "jamscope"), run by the program's own entry point, cli_main, in a
 * child process with its working directory in a scratch folder.  What must
 * hold for every input:
 *  - the exit status is 0, 1 or 2 (a crash, a sanitizer's report, a leak
 *    at exit or any other status aborts the fuzzer);
 *  - a failed run leaves the folder empty, a successful one leaves no
 *    temporary file (but for a sweep's OUT.partial after a failure while
 *    writing: it is kept, by design, for the sweep to resume from).
 * A child is given 5 s of CPU and 10 s of wall time and 64 MiB of file;
 * running out of them is counted as slow, not as a failure.
 *
 * So that a fuzzer never writes outside its folder, an input is skipped if
 * an argument could name a path elsewhere (a leading '/', '/' after
 * punctuation, '..', a short option with a '/'), and so that a run stays
 * short and leak checks stay meaningful: the gallery (which renders a whole
 * folder) and EGL (whose driver LeakSanitizer cannot see into) are skipped.
 */
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "fuzz.h"

#define MAX_ARGS 48
#define MAX_ARG 512

/* Sanitizers report through one death callback: the child then exits 86,
 * which no command returns. */
void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

static void sanitizer_died(void)
{
    _exit(86);
}

static size_t clear(const char *dir, size_t *temporaries);

static char scratch[64];
static char log_path[96];
static unsigned long slow_runs;
static size_t partials;

static pid_t owner;

/* At the fuzzer's exit (a child's exit runs it too, and must not). */
static void remove_scratch(void)
{
    if (getpid() != owner)
        return;
    size_t temporaries = 0;
    clear(scratch, &temporaries);
    rmdir(scratch);
    unlink(log_path);
    if (slow_runs)
        fprintf(stderr, "fuzz_cli: %lu runs stopped as slow\n", slow_runs);
}

static void make_scratch(void)
{
    if (scratch[0])
        return;
    const char *tmp = getenv("TMPDIR");
    snprintf(scratch, sizeof scratch, "%s/jamscope-fuzz-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(scratch)) {
        perror("fuzz_cli: mkdtemp");
        abort();
    }
    snprintf(log_path, sizeof log_path, "%s.stderr", scratch);
    owner = getpid();
    atexit(remove_scratch);
}

static bool safe_argument(const char *a)
{
    if (strstr(a, "..") || strstr(a, "egl") || a[0] == '/')
        return false;
    if (a[0] == '-' && a[1] != '-' && strchr(a, '/'))
        return false;
    for (const char *p = strchr(a, '/'); p; p = strchr(p + 1, '/')) {
        char c = p[-1];
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
              c == '_' || c == '%'))
            return false;
    }
    return true;
}

/* Removes everything in the scratch folder; returns how many entries there
 * were and (in *temporaries) how many were temporary outputs. */
static size_t clear(const char *dir, size_t *temporaries)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    size_t count = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        count++;
        if (strstr(e->d_name, ".tmp."))
            (*temporaries)++;
        if (strstr(e->d_name, ".partial"))
            partials++;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct stat st;
        if (lstat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
            clear(path, temporaries);
            rmdir(path);
        } else {
            unlink(path);
        }
    }
    closedir(d);
    return count;
}

static void show(const char *why, char **argv, int argc)
{
    fprintf(stderr, "fuzz_cli: %s:", why);
    for (int i = 0; i < argc; i++)
        fprintf(stderr, " '%s'", argv[i]);
    fputc('\n', stderr);
    FILE *fp = fopen(log_path, "r");
    if (fp) {
        char line[512];
        while (fgets(line, sizeof line, fp))
            fprintf(stderr, "  | %s", line);
        fclose(fp);
    }
}

static void child(int argc, char **argv)
{
    if (__sanitizer_set_death_callback)
        __sanitizer_set_death_callback(sanitizer_died);
    struct rlimit cpu = { 5, 6 }, fsize = { 64 << 20, 64 << 20 };
    setrlimit(RLIMIT_CPU, &cpu);
    setrlimit(RLIMIT_FSIZE, &fsize);
    alarm(10);
    int in = open("/dev/null", O_RDONLY), out = open("/dev/null", O_WRONLY),
        err = open(log_path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (in < 0 || out < 0 || err < 0 || chdir(scratch) != 0)
        _exit(87);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    exit(cli_main(argc, argv));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[MAX_ARGS + 2], buf[MAX_ARGS][MAX_ARG];
    int argc = 0;
    argv[argc++] = (char *)"jamscope";
    size_t i = 0;
    while (i < size) {
        if (argc > MAX_ARGS)
            return 0;
        size_t len = 0;
        while (i < size && data[i] != '\n') {
            if (data[i] == '\0' || len + 1 >= MAX_ARG)
                return 0;
            buf[argc - 1][len++] = (char)data[i++];
        }
        i++;
        buf[argc - 1][len] = '\0';
        if (!safe_argument(buf[argc - 1]))
            return 0;
        argv[argc] = buf[argc - 1];
        argc++;
    }
    argv[argc] = NULL;
    if (argc > 1 && strcmp(argv[1], "gallery") == 0)
        return 0;
    make_scratch();
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        perror("fuzz_cli: fork");
        abort();
    }
    if (pid == 0)
        child(argc, argv);
    int status;
    while (waitpid(pid, &status, 0) < 0)
        ;
    size_t temporaries = 0;
    partials = 0;
    size_t left = clear(scratch, &temporaries);
    if (WIFSIGNALED(status)) {
        int sig = WTERMSIG(status);
        if (sig == SIGXCPU || sig == SIGALRM || sig == SIGKILL) {
            slow_runs++;
            return 0;
        }
        show(strsignal(sig), argv, argc);
        abort();
    }
    int rc = WEXITSTATUS(status);
    if (rc == 86) {
        show("a sanitizer's report", argv, argc);
        abort();
    }
    if (rc > 2) {
        char why[48];
        snprintf(why, sizeof why, "exit status %d", rc);
        show(why, argv, argc);
        abort();
    }
    if (rc != 0 && left > (rc == 1 ? partials : 0)) {
        show("a failed run left files behind", argv, argc);
        abort();
    }
    if (temporaries || (rc != 1 && partials)) {
        show("a run left a temporary file behind", argv, argc);
        abort();
    }
    return 0;
}
