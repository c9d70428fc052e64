/* progress.c - the watcher thread behind progress.h. */
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "opts/cli_opts.h"
#include "progress.h"

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t wake = PTHREAD_COND_INITIALIZER;
static struct {
    pthread_t thread;
    int running, stop, printed;
    double delay_s;
    char cmd[32], message[160];
} pg;

static struct timespec after(double s)
{
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    double ns = t.tv_nsec + s * 1e9;
    t.tv_sec += (time_t)(ns / 1e9);
    t.tv_nsec = (long)(ns - (double)(time_t)(ns / 1e9) * 1e9);
    return t;
}

static void *watch(void *arg)
{
    (void)arg;
    pthread_mutex_lock(&lock);
    struct timespec due = after(pg.delay_s);
    while (!pg.stop && pthread_cond_timedwait(&wake, &lock, &due) != ETIMEDOUT)
        ;
    while (!pg.stop) {
        fprintf(stderr, "\rshellrender %s: %s\033[K", pg.cmd, pg.message);
        fflush(stderr);
        pg.printed = 1;
        due = after(0.25);
        while (!pg.stop && pthread_cond_timedwait(&wake, &lock, &due) != ETIMEDOUT)
            ;
    }
    pthread_mutex_unlock(&lock);
    return NULL;
}

void progress_begin(const char *cmd, const char *message)
{
    cli_notes_flush(); /* the steps before the work have succeeded */
    if (pg.running || cli_quiet || !isatty(2))
        return;
    const char *d = getenv("SHELLRENDER_PROGRESS_DELAY");
    pg.delay_s = d && *d ? atof(d) : 2.0;
    if (!(pg.delay_s >= 0))
        pg.delay_s = 2.0;
    snprintf(pg.cmd, sizeof pg.cmd, "%s", cmd);
    snprintf(pg.message, sizeof pg.message, "%s", message);
    pg.stop = pg.printed = 0;
    pg.running = pthread_create(&pg.thread, NULL, watch, NULL) == 0;
}

void progress_set(const char *fmt, ...)
{
    if (!pg.running)
        return;
    va_list ap;
    va_start(ap, fmt);
    pthread_mutex_lock(&lock);
    vsnprintf(pg.message, sizeof pg.message, fmt, ap);
    pthread_mutex_unlock(&lock);
    va_end(ap);
}

void progress_end(void)
{
    if (!pg.running)
        return;
    pthread_mutex_lock(&lock);
    pg.stop = 1;
    pthread_cond_signal(&wake);
    pthread_mutex_unlock(&lock);
    pthread_join(pg.thread, NULL);
    pg.running = 0;
    if (pg.printed) {
        fputs("\r\033[K", stderr);
        fflush(stderr);
    }
}
