/*
 * The streamed diagram against bare stepping, in the same run: `jamscope
 * diagram` averaging a ring's whole run into a PNG (both threads, and
 * --threads 1) against the same site updates stepped one frame at a time
 * by the library's one-thread word kernel (jam_model_step, AVX-512 where
 * the processor has it) with nothing else done, and, for scale, by the
 * temporally blocked pass (64 steps a pass in the cache, which makes no
 * frames).  Best of three of each, interleaved.  Prints figures; never
 * passes or fails on time.
 *
 *   bench_stream JAMSCOPE [quick]
 */
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "jamscope.h"
#include "jamscope_private.h"

extern char **environ;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

struct shape {
    const char *init;
    size_t n;
    uint64_t steps;
    unsigned side;
};

/* Steps one thread, one frame at a time (blocked: 64 at a time). */
static double bare(const struct shape *s, bool blocked)
{
    const struct jam_model slow = { JAM_RULE_SLOW, false };
    struct jam_init_spec spec;
    jam_ring *a, *b;
    if (jam_init_parse(s->init, &spec, NULL, 0) != JAM_OK || jam_ring_create(s->n, &a) ||
        jam_ring_create(s->n, &b))
        return -1;
    jam_init_fill(&spec, a);
    double t0 = now();
    for (uint64_t t = 0; t < s->steps;) {
        unsigned k = blocked ? (unsigned)(s->steps - t < JAM_PASS_STEPS ? s->steps - t
                                                                         : JAM_PASS_STEPS)
                             : 1;
        if (blocked)
            jam_model_advance_pass(&slow, a, b, k);
        else
            jam_model_step(&slow, a, b);
        jam_ring *tmp = a;
        a = b;
        b = tmp;
        t += k;
    }
    double dt = now() - t0;
    jam_ring_destroy(a);
    jam_ring_destroy(b);
    jam_init_finish(&spec);
    return dt;
}

/* The whole command, start to exit. */
static double cli(const char *jamscope, const struct shape *s, const char *threads,
                  const char *out)
{
    char n[32], steps[32], side[32];
    snprintf(n, sizeof n, "%zu", s->n);
    snprintf(steps, sizeof steps, "%llu", (unsigned long long)s->steps);
    snprintf(side, sizeof side, "%u", s->side);
    char *argv[] = { (char *)jamscope, "diagram", "--init", (char *)s->init, "-N", n,
                     "--steps", steps, "--width", side, "--height", side, "--threads",
                     (char *)threads, "-o", (char *)out, NULL };
    pid_t pid;
    double t0 = now();
    if (posix_spawn(&pid, jamscope, NULL, NULL, argv, environ) != 0)
        return -1;
    int status;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return -1;
    return now() - t0;
}

static double best(double a, double b)
{
    return a < 0 || (b >= 0 && b < a) ? b : a;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_stream JAMSCOPE [quick]\n");
        return 2;
    }
    bool quick = argc > 2 && strcmp(argv[2], "quick") == 0;
    const struct shape shapes[] = {
        { "random:rho=0.45,seed=4", (size_t)1 << 20, ((uint64_t)1 << 15) - 1, 1024 },
        { "random:rho=0.4,seed=4", 1000000, quick ? 199999 : 999999, 2000 },
    };
    char out[] = "/tmp/bench_stream_XXXXXX.png";
    int fd = mkstemps(out, 4);
    if (fd < 0)
        return 1;
    close(fd);
    printf("streamed diagram (averaged into a PNG, the whole command) against bare stepping "
           "of the same site updates, best of 3\n");
    printf("  %-30s %9s %9s %9s %9s %8s %8s\n", "sites x frames -> pixels", "bare 1t",
           "blocked", "cli 2t", "cli 1t", "2t/bare", "1t/bare");
    for (size_t i = 0; i < sizeof shapes / sizeof *shapes; i++) {
        const struct shape *s = &shapes[i];
        double b = -1, blk = -1, two = -1, one = -1;
        for (int rep = 0; rep < 3; rep++) {
            b = best(b, bare(s, false));
            blk = best(blk, bare(s, true));
            two = best(two, cli(argv[1], s, "2", out));
            one = best(one, cli(argv[1], s, "1", out));
        }
        char what[64];
        snprintf(what, sizeof what, "%zu x %llu -> %u^2", s->n,
                 (unsigned long long)s->steps + 1, s->side);
        printf("  %-30s %8.3fs %8.3fs %8.3fs %8.3fs %7.2fx %7.2fx\n", what, b, blk, two, one,
               two / b, one / b);
    }
    unlink(out);
    return 0;
}
