/* crew.h - internal: a framebuffer's worker threads, kept asleep from render
 * to render, so that a frame pays a wake-up rather than a thread's creation
 * (thrd_create and the first touch of its stack: 0.10 to 0.15 ms before the
 * new thread ran, 3 to 4% of a two-thread sphere-16k frame at 1024x1024 on
 * the 2-core VM). */
#ifndef NRM_RASTER_CREW_H
#define NRM_RASTER_CREW_H

/* One job's share: worker `worker` of `workers` (0 .. workers - 1). */
typedef void (*nrm_crew_job_)(void *ctx, int worker, int workers);
typedef struct nrm_crew_ nrm_crew_;

/* Run job on n workers, the caller being the last, and return when all have
 * finished; *crew holds the threads (made as needed; NULL at first).  Runs
 * on fewer where threads cannot be made (at worst the caller alone), so a
 * job must give the same result for any count.  Returns the count. */
int nrm_crew_run_(nrm_crew_ **crew, int n, nrm_crew_job_ job, void *ctx);
/* Stop and join the threads; NULL is a no-op. */
void nrm_crew_destroy_(nrm_crew_ *crew);

#endif
