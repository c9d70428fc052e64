/* render_request.h - the options that render, compare and view share, and
 * the one place they become raster options: --method NAME|auto with
 * --tolerance, --format, --size, --threads and --noperspective. */
#ifndef SHELLRENDER_RENDER_REQUEST_H
#define SHELLRENDER_RENDER_REQUEST_H

#include <getopt.h>
#include "nrm/auto.h"
#include "nrm/raster.h"

typedef struct render_request {
    nrm_kernel kernel;     /* --method NAME (default classical), --format F (default f32) */
    int is_auto;           /* --method auto */
    const char *tolerance; /* --tolerance, which auto needs */
    int w, h;              /* --size WxH, default 640x480 */
    int threads;           /* --threads N, default one per core */
    int perspective;       /* 1, or 0 under --noperspective */
} render_request;

/* getopt_long codes of the shared options, past every character code. */
enum { REQ_METHOD = 0x100, REQ_FORMAT, REQ_TOLERANCE, REQ_SIZE, REQ_THREADS, REQ_NOPERSPECTIVE };
#define REQ_OPTION_METHOD {"method", required_argument, 0, REQ_METHOD}
#define REQ_OPTION_FORMAT {"format", required_argument, 0, REQ_FORMAT}
#define REQ_OPTION_TOLERANCE {"tolerance", required_argument, 0, REQ_TOLERANCE}
#define REQ_OPTION_SIZE {"size", required_argument, 0, REQ_SIZE}
#define REQ_OPTION_THREADS {"threads", required_argument, 0, REQ_THREADS}
#define REQ_OPTION_NOPERSPECTIVE {"noperspective", no_argument, 0, REQ_NOPERSPECTIVE}

/* The defaults above. */
void render_request_init(render_request *r);
/* One getopt result c with its argument: 0 when it was a shared option and
 * parsed, -1 when it is not one of them, else the exit code after the error. */
int render_request_option(const char *cmd, render_request *r, int c, const char *arg);
/* After the options: auto and --tolerance go together; the method runs in
 * the format.  0, or the exit code after the error. */
int render_request_check(const char *cmd, const render_request *r);
/* With the scene loaded: the raster options, and under auto the budget
 * (*tol_rad, *length_weight: cli_auto_tolerance()) and the plan (*plan, which the caller destroys; else NULL).
 * 0, or the exit code after the error. */
int render_request_options(const char *cmd, const render_request *r, const nrm_scene *s, nrm_raster_options *ro,
                           nrm_auto_plan **plan, double *tol_rad, double *length_weight);

#endif
