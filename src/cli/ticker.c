/*
 * A line on the terminal for work that gives no progress of its own (the
 * exact summary is one library call): after a second, "jamscope: CMD:
 * WHAT: 3 s" is kept up to date once a second until the work ends, then
 * wiped.  Nothing at all when standard error is not a terminal.
 */
#include <pthread.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

struct cli_ticker {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t done_cond;
    bool done, shown;
    const char *command, *what;
};

static void *tick(void *arg)
{
    struct cli_ticker *t = arg;
    struct timespec start, at;
    clock_gettime(CLOCK_REALTIME, &start);
    pthread_mutex_lock(&t->lock);
    for (long s = 1; !t->done; s++) {
        at = start;
        at.tv_sec += s;
        while (!t->done && pthread_cond_timedwait(&t->done_cond, &t->lock, &at) == 0)
            ;
        if (t->done)
            break;
        fprintf(stderr, "\rjamscope: %s: %s: %ld s ", t->command, t->what, s);
        fflush(stderr);
        t->shown = true;
    }
    if (t->shown)
        fputs("\r\033[K", stderr);
    pthread_mutex_unlock(&t->lock);
    return NULL;
}

struct cli_ticker *cli_ticker_start(const char *command, const char *what)
{
    if (!isatty(STDERR_FILENO))
        return NULL;
    struct cli_ticker *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->command = command;
    t->what = what;
    pthread_mutex_init(&t->lock, NULL);
    pthread_cond_init(&t->done_cond, NULL);
    if (pthread_create(&t->thread, NULL, tick, t) != 0) {
        free(t);
        return NULL;
    }
    return t;
}

void cli_ticker_stop(struct cli_ticker *t)
{
    if (!t)
        return;
    pthread_mutex_lock(&t->lock);
    t->done = true;
    pthread_cond_signal(&t->done_cond);
    pthread_mutex_unlock(&t->lock);
    pthread_join(t->thread, NULL);
    pthread_cond_destroy(&t->done_cond);
    pthread_mutex_destroy(&t->lock);
    free(t);
}
