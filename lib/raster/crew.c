/* crew.c - a framebuffer's worker threads (crew.h): asleep on a condition
 * variable between jobs; a job's generation number wakes them.  C11 threads;
 * with NRM_CREW_PTHREADS, POSIX threads under the same names, for the
 * ThreadSanitizer build (make check's tsan line), since gcc 12's and clang
 * 14's TSan do not see glibc 2.36's C11 threads and locks. */
#include <stdlib.h>
#include <threads.h>
#include "raster/crew.h"
#include "raster/raster_internal.h"

#ifdef NRM_CREW_PTHREADS
#include <pthread.h>
#include <sched.h>
#define mtx_t pthread_mutex_t
#define cnd_t pthread_cond_t
#define thrd_t pthread_t
#define mtx_init(m, kind) (pthread_mutex_init(m, NULL) ? thrd_error : thrd_success)
#define mtx_lock pthread_mutex_lock
#define mtx_unlock pthread_mutex_unlock
#define mtx_destroy pthread_mutex_destroy
#define cnd_init(c) (pthread_cond_init(c, NULL) ? thrd_error : thrd_success)
#define cnd_wait pthread_cond_wait
#define cnd_signal pthread_cond_signal
#define cnd_broadcast pthread_cond_broadcast
#define cnd_destroy pthread_cond_destroy
#define thrd_yield sched_yield
static int worker_main(void *arg);
static void *worker_start(void *arg) { return worker_main(arg), NULL; }
/* fn is worker_main, the one thread function here */
#define thrd_create(t, fn, arg) (pthread_create(t, NULL, worker_start, arg) ? thrd_error : thrd_success)
#define thrd_join pthread_join
#endif

#define MAX_WORKERS (NRM_RASTER_MAX_THREADS_ - 1) /* besides the caller */

struct nrm_crew_ {
    mtx_t m;
    cnd_t wake, done;
    int threads;            /* made */
    thrd_t th[MAX_WORKERS];
    /* each thread's: its crew, its worker number, the last job it has been offered */
    struct worker { nrm_crew_ *crew; int index; unsigned long seen; } who[MAX_WORKERS];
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

int nrm_crew_ready_(nrm_crew_ **crew, int n)
{
    if (n <= 1)
        return 1;
    if (!*crew && !(*crew = crew_create()))
        return 1;
    nrm_crew_ *c = *crew;
    mtx_lock(&c->m);
    while (c->threads < n - 1 && c->threads < MAX_WORKERS) {
        struct worker *w = &c->who[c->threads];
        *w = (struct worker){c, c->threads, c->gen}; /* no job yet: the next one is its first */
        if (thrd_create(&c->th[c->threads], worker_main, w) != thrd_success)
            break;
        c->threads++;
    }
    int workers = n - 1 < c->threads ? n : c->threads + 1;
    mtx_unlock(&c->m);
    return workers;
}

void nrm_crew_run_(nrm_crew_ *c, int n, nrm_crew_job_ job, void *ctx)
{
    if (n <= 1) {
        job(ctx, 0, 1);
        return;
    }
    mtx_lock(&c->m);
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

void nrm_barrier_init_(nrm_barrier_ *b, int n)
{
    atomic_init(&b->arrived, 0);
    atomic_init(&b->round, 0u);
    b->n = n;
}

void nrm_barrier_wait_(nrm_barrier_ *b)
{
    unsigned round = atomic_load_explicit(&b->round, memory_order_acquire);
    if (atomic_fetch_add_explicit(&b->arrived, 1, memory_order_acq_rel) == b->n - 1) {
        atomic_store_explicit(&b->arrived, 0, memory_order_relaxed);
        atomic_store_explicit(&b->round, round + 1, memory_order_release); /* the last one in lets all go */
        return;
    }
    for (unsigned spins = 0; atomic_load_explicit(&b->round, memory_order_acquire) == round; spins++)
        if (spins > 4096)
            thrd_yield(); /* more workers than cores, or one descheduled */
}
