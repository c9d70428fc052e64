/* crew.c - a framebuffer's worker threads (crew.h): asleep on a condition
 * variable between jobs; a job's generation number wakes them. */
#include <stdlib.h>
#include <threads.h>
#include "raster/crew.h"
#include "raster/raster_internal.h"

#define MAX_WORKERS (NRM_RASTER_MAX_THREADS_ - 1) /* besides the caller */

struct nrm_crew_ {
    mtx_t m;
    cnd_t wake, done;
    int threads;            /* made */
    thrd_t th[MAX_WORKERS];
    struct worker { nrm_crew_ *crew; int index; unsigned long seen; } who[MAX_WORKERS]; /* seen: the last job it has been offered */
    unsigned long gen;      /* the job's number: a worker runs each job once */
    int active, running;    /* workers in the job (the caller aside), and those not yet finished */
    int quit;
    nrm_crew_job_ job;
    void *ctx;
};

static int worker_main(void *arg)
{
    struct worker *w = arg;
    nrm_crew_ *c = w->crew;
    mtx_lock(&c->m);
    unsigned long seen = w->seen;
    for (;;) {
        while (!c->quit && c->gen == seen)
            cnd_wait(&c->wake, &c->m);
        if (c->quit)
            break;
        seen = c->gen;
        if (w->index >= c->active)
            continue; /* not in this job */
        nrm_crew_job_ job = c->job;
        void *ctx = c->ctx;
        int workers = c->active + 1;
        mtx_unlock(&c->m);
        job(ctx, w->index, workers);
        mtx_lock(&c->m);
        if (--c->running == 0)
            cnd_signal(&c->done);
    }
    mtx_unlock(&c->m);
    return 0;
}

static nrm_crew_ *crew_create(void)
{
    nrm_crew_ *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    if (mtx_init(&c->m, mtx_plain) != thrd_success)
        return free(c), NULL;
    if (cnd_init(&c->wake) != thrd_success) {
        mtx_destroy(&c->m);
        return free(c), NULL;
    }
    if (cnd_init(&c->done) != thrd_success) {
        cnd_destroy(&c->wake);
        mtx_destroy(&c->m);
        return free(c), NULL;
    }
    return c;
}

/* Threads until the crew has n - 1 (fewer if one cannot be made): how many workers a job can have. */
static int crew_grow(nrm_crew_ *c, int n)
{
    while (c->threads < n - 1 && c->threads < MAX_WORKERS) {
        struct worker *w = &c->who[c->threads];
        *w = (struct worker){c, c->threads, c->gen}; /* no job yet: the next one is its first */
        if (thrd_create(&c->th[c->threads], worker_main, w) != thrd_success)
            break;
        c->threads++;
    }
    return n - 1 < c->threads ? n : c->threads + 1;
}

int nrm_crew_run_(nrm_crew_ **crew, int n, nrm_crew_job_ job, void *ctx)
{
    if (n > 1 && !*crew)
        *crew = crew_create();
    nrm_crew_ *c = *crew;
    if (n <= 1 || !c) {
        job(ctx, 0, 1);
        return 1;
    }
    mtx_lock(&c->m);
    n = crew_grow(c, n);
    c->active = n - 1;
    c->running = n - 1;
    c->job = job;
    c->ctx = ctx;
    c->gen++;
    cnd_broadcast(&c->wake);
    mtx_unlock(&c->m);
    job(ctx, n - 1, n);
    mtx_lock(&c->m);
    while (c->running > 0)
        cnd_wait(&c->done, &c->m);
    mtx_unlock(&c->m);
    return n;
}

void nrm_crew_destroy_(nrm_crew_ *c)
{
    if (!c)
        return;
    mtx_lock(&c->m);
    c->quit = 1;
    cnd_broadcast(&c->wake);
    mtx_unlock(&c->m);
    for (int i = 0; i < c->threads; i++)
        thrd_join(c->th[i], NULL);
    cnd_destroy(&c->done);
    cnd_destroy(&c->wake);
    mtx_destroy(&c->m);
    free(c);
}
