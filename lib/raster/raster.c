/* raster.c - nrm_render(), the frame: the setup (1_setup) and binning
 * (2_bin) of each chunk, then one band a thread (C11 threads, which the
 * framebuffer keeps between frames: crew/crew.h) drawing strips of
 * NRM_STRIP_ROWS_ rows through pass 1 (3_pass1), pass 2 (4_pass2), the
 * shading (5_shade) and the output (6_output).  Each band takes its own
 * strips (every n-th) first, so that a strip's rows stay in one core's
 * cache from frame to frame, then those of the others that no band has
 * taken yet, so that the threads share the work evenly whatever the
 * scene's layout and however fast each core runs.  A strip's pixels depend
 * on nothing but its triangles, in scene order: the image is the same
 * whichever band draws it.  Up to NRM_RASTER_SETUP_COPIES_ threads, each
 * sets up and bins every chunk itself, so that none waits for the setup
 * and none writes triangles another core has read. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/mat4.h"
#include "nrm/methods.h"
#include "raster/crew/crew.h"
#include "raster/raster_internal.h"
#include "raster/2_bin/bin.h"
#include "raster/3_pass1/planes.h"

#define MAX_THREADS NRM_RASTER_MAX_THREADS_

nrm_raster_tuning nrm_raster_tuning_default(void)
{
    nrm_raster_tuning t = {NRM_SIMD_COUNT, NRM_SETUP_CHUNK_, NRM_SETUP_COPIES_BYTES_, NRM_DEFER_SPANS_, UINT32_MAX};
    return t;
}

void nrm_render_projection(const nrm_scene *s, int w, int h, float proj[16])
{
    nrm_mat4_perspective(proj, s->camera.yfov, (float)w / (float)h, s->camera.znear, s->camera.zfar);
}

/* What a frame's bands share: kept by the framebuffer (fb->frame), since
 * its bands for up to MAX_THREADS threads take 360 KB, too much for the
 * caller's stack. */
typedef struct nrm_frame_ {
    const nrm_scene *s;
    const nrm_raster_options *o;
    nrm_raster_tuning tuning; /* o's, or the defaults */
    nrm_framebuffer *fb;
    const nrm_shade_light_ *lights;
    nrm_vec3 eye;
    int fused;               /* the bands' (nrm_band_.fused, fused_norm, scale_fused_ends) */
    nrm_normalizer fused_norm;
    int scale_fused_ends;
    nrm_simd path;
    nrm_queue_fn_ queue_kernel;
    nrm_planes_kernels_ planes;
    nrm_depth_kernels_ depth;
    nrm_group_kernels_ group_kernels;
    int strips;
    nrm_setup_cursor_ start; /* the setup's cursor at the frame's start, each setup's copy to run on */
    nrm_strip_list_ lists[MAX_THREADS]; /* each band's own strips (take_strip(), 3_pass1/band.c) */
    nrm_barrier_ barrier;
    nrm_status status[2][NRM_RASTER_SETUP_COPIES_]; /* each worker's, at the end of a chunk (two, alternately) */
    nrm_render_stats out[NRM_RASTER_SETUP_COPIES_];
    nrm_band_ bands[MAX_THREADS];
} frame;

/* fb's frame, made at its first render (aligned for the bands' cache lines); NULL if out of memory. */
static frame *frame_of(nrm_framebuffer *fb)
{
    if (!fb->frame)
        fb->frame = aligned_alloc(_Alignof(frame), (sizeof(frame) + _Alignof(frame) - 1) / _Alignof(frame) * _Alignof(frame));
    return fb->frame;
}

/* Band i, to draw a chunk's triangles tris, binned as bins and bin_start. */
static void band_begin(frame *f, int i, int workers, const nrm_rtri_ *tris, const uint32_t *bins, const size_t *bin_start,
                       int clear, int chunk_no)
{
    f->bands[i] = (nrm_band_){.opt = f->o, .tuning = &f->tuning, .fused = f->fused, .fused_norm = f->fused_norm,
                              .scale_fused_ends = f->scale_fused_ends, .fb = f->fb, .tris = tris, .bins = bins,
                              .bin_start = bin_start, .path = f->path, .queue_kernel = f->queue_kernel,
                              .planes = f->planes, .depth = f->depth, .group_kernels = f->group_kernels,
                              .strip_rows = NRM_STRIP_ROWS_, .clear = clear, .index = i, .lists = f->lists,
                              .workers = workers, .chunk_no = chunk_no, .status = NRM_OK};
    f->bands[i].prm = (nrm_shade_params_){{f->eye.x, f->eye.y, f->eye.z}, NULL, 0, f->lights, f->s->light_count,
                                          f->o->unnormalized < 2};
}

/* Band b's counts into out. */
static void band_counts(const nrm_band_ *b, nrm_render_stats *out)
{
    out->pixels_shaded += b->shaded;
    out->pixels_passed += b->passed;
    for (int c = 0; c < NRM_AUTO_MAX_CANDIDATES; c++) {
        out->auto_spans[c] += b->auto_spans[c];
        out->auto_pixels[c] += b->auto_pixels[c];
    }
}

/* A worker's counts into the frame's. */
static void stats_add(nrm_render_stats *out, const nrm_render_stats *in)
{
    out->triangles_drawn += in->triangles_drawn;
    out->pixels_shaded += in->pixels_shaded;
    out->pixels_passed += in->pixels_passed;
    for (int c = 0; c < NRM_AUTO_MAX_CANDIDATES; c++) {
        out->auto_spans[c] += in->auto_spans[c];
        out->auto_pixels[c] += in->auto_pixels[c];
    }
}

static void band_job(void *ctx, int worker, int workers)
{
    (void)workers;
    nrm_raster_band_(&((frame *)ctx)->bands[worker]);
}

/* The frame with one setup: each chunk set up and binned by this thread,
 * then drawn by nt bands (threads), the crew's. */
static nrm_status frame_shared(frame *f, int nt, nrm_render_stats *out)
{
    nrm_framebuffer *fb = f->fb;
    nrm_setup_cursor_ cur = f->start;
    nrm_status st = NRM_OK;
    int clear = f->o->clear; /* by the first chunk's bands */
    while (st == NRM_OK && !nrm_raster_setup_done_(f->s, &cur)) { /* chunk by chunk, in the scene's order */
        nrm_rtri_ *tris;
        size_t n, *bin_start;
        uint32_t *bins;
        st = nrm_raster_setup_in_(f->s, fb->w, fb->h, fb->scratch, f->tuning.setup_chunk, &cur, &tris, &n);
        if (st != NRM_OK || n == 0)
            continue;
        if ((st = nrm_bin_triangles_(fb->scratch, fb->h, tris, n, f->strips, &bin_start, &bins, &out->triangles_drawn)) != NRM_OK)
            break;
        for (int i = 0; i < nt; i++) {
            atomic_store(&f->lists[i].taken, 0);
            band_begin(f, i, nt, tris, bins, bin_start, clear, 0);
        }
        nrm_crew_run_(fb->crew, nt, band_job, f);
        for (int i = 0; i < nt; i++) {
            band_counts(&f->bands[i], out);
            if (f->bands[i].status != NRM_OK)
                st = f->bands[i].status;
        }
        clear = 0;
    }
    return st;
}

/* The frame as one worker of `workers` draws it when each sets up every
 * chunk itself, in its own scratch (the same triangles: the setup is
 * deterministic), then draws the strips it takes: no worker waits for
 * another's setup, nor writes what another core reads.  The lists of strips
 * count on from chunk to chunk (take_strip(), 3_pass1/band.c).  The chunks
 * meet at a barrier, where every worker learns whether one failed.  A
 * worker's chunks are its share of the tuning's setup_chunk triangles, so
 * that the workers' triangles take the memory one setup's would, but at
 * least 16384 (or setup_chunk), so that few chunks end in a barrier. */
static void frame_copy_job(void *ctx, int worker, int workers)
{
    frame *f = ctx;
    nrm_framebuffer *fb = f->fb;
    nrm_scratch_ *scr = fb->setup_scratch[worker];
    nrm_render_stats *out = &f->out[worker];
    size_t want = f->tuning.setup_chunk > 0 ? f->tuning.setup_chunk : 1;
    size_t chunk = (want + (size_t)workers - 1) / (size_t)workers;
    chunk = chunk > 16384 ? chunk : want < 16384 ? want : 16384;
    nrm_setup_cursor_ cur = f->start;
    int clear = f->o->clear, chunk_no = 0;
    for (int parity = 0; !nrm_raster_setup_done_(f->s, &cur); parity ^= 1) {
        nrm_rtri_ *tris;
        size_t n = 0, drawn = 0, *bin_start;
        uint32_t *bins;
        nrm_status st = nrm_raster_setup_in_(f->s, fb->w, fb->h, scr, chunk, &cur, &tris, &n);
        if (st == NRM_OK && n > 0 && (st = nrm_bin_triangles_(scr, fb->h, tris, n, f->strips, &bin_start, &bins, &drawn)) == NRM_OK) {
            band_begin(f, worker, workers, tris, bins, bin_start, clear, chunk_no);
            nrm_raster_band_(&f->bands[worker]);
            band_counts(&f->bands[worker], out);
            st = f->bands[worker].status;
        }
        if (worker == 0)
            out->triangles_drawn += drawn;
        if (n > 0) { /* n is every worker's, unless one failed: then all stop below */
            chunk_no++;
            clear = 0;
        }
        f->status[parity][worker] = st;
        nrm_barrier_wait_(&f->barrier);
        for (int k = 0; k < workers; k++)
            if (f->status[parity][k] != NRM_OK)
                return;
    }
}

/* The frame with a setup a worker (frame_copy_job()); its status. */
static nrm_status frame_copies(frame *f, int nt, nrm_render_stats *out)
{
    nrm_barrier_init_(&f->barrier, nt);
    for (int k = 0; k < nt; k++) {
        f->out[k] = (nrm_render_stats){0};
        f->status[0][k] = f->status[1][k] = NRM_OK;
    }
    for (int k = 0; k < nt; k++)
        atomic_init(&f->lists[k].taken, 0);
    nrm_crew_run_(f->fb->crew, nt, frame_copy_job, f);
    nrm_status st = NRM_OK;
    for (int k = 0; k < nt; k++) {
        stats_add(out, &f->out[k]);
        for (int p = 0; p < 2; p++)
            if (f->status[p][k] != NRM_OK)
                st = f->status[p][k];
    }
    return st;
}

nrm_status nrm_render(const nrm_scene *s, const nrm_raster_options *o, nrm_framebuffer *fb, nrm_render_stats *stats)
{
    if (!s || !o || !fb || !s->has_camera || o->threads < 1 || o->threads > MAX_THREADS ||
        (!o->plan && !nrm_format_supports(o->kernel.format, o->kernel.method)) ||
        o->unnormalized < 0 || o->unnormalized > 2 ||
        (o->unnormalized && (o->plan || o->kernel.format != NRM_FORMAT_F32 || o->kernel.method.span != NRM_SPAN_NLERP ||
                             o->kernel.method.norm != NRM_CLASSICAL)))
        return NRM_E_ARG;
    float inv[16];
    if (!nrm_mat4_invert(inv, s->camera.view))
        return NRM_E_ARG;
    nrm_shade_light_ *lights = nrm_scratch_reserve_(&fb->scratch[NRM_SCR_LIGHTS_], (s->light_count ? s->light_count : 1) * sizeof *lights);
    if (!lights)
        return NRM_E_NOMEM;
    for (size_t i = 0; i < s->light_count; i++) {
        const nrm_light *l = &s->lights[i];
        int point = l->type == NRM_LIGHT_POINT;
        nrm_vec3 v = point ? l->position : nrm_v3_scale(l->direction, -1.0f);
        lights[i] = (nrm_shade_light_){point, {v.x, v.y, v.z}, {l->color[0], l->color[1], l->color[2]}};
    }
    frame *f = frame_of(fb);
    if (!f)
        return NRM_E_NOMEM;
    f->s = s;
    f->o = o;
    f->fb = fb;
    f->lights = lights;
    f->eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    f->fused = !o->plan && o->kernel.format == NRM_FORMAT_F32 && o->kernel.method.span == NRM_SPAN_NLERP;
    f->fused_norm = o->kernel.method.norm;
    f->scale_fused_ends = f->fused_norm != NRM_CLASSICAL;
    f->tuning = o->tuning ? *o->tuning : nrm_raster_tuning_default();
    f->path = nrm_raster_simd_(&f->tuning);
    f->queue_kernel = nrm_queue_kernel_(f->path);
    f->planes = nrm_planes_kernels_on_(f->path);
    f->depth = nrm_depth_kernels_on_(f->path);
    f->group_kernels = nrm_group_kernels_on_(f->path);
    f->strips = (fb->h + NRM_STRIP_ROWS_ - 1) / NRM_STRIP_ROWS_;
    int nt = nrm_crew_ready_(&fb->crew, o->threads < f->strips ? o->threads : f->strips); /* any count draws every strip */
    nrm_render_stats out = {0};
    nrm_raster_setup_begin_(s, fb->w, fb->h, f->path, &f->start);
    size_t copies_bytes = (size_t)nt * f->start.max_vertices * (sizeof(nrm_rvert_) + 1); /* each thread's vertex stage */
    int copies = nt > 1 && nt <= NRM_RASTER_SETUP_COPIES_ && copies_bytes <= f->tuning.setup_copies_bytes;
    nrm_status st = copies ? frame_copies(f, nt, &out) : frame_shared(f, nt, &out);
    if (o->clear && out.triangles_drawn == 0 && st == NRM_OK) /* nothing drawn: no band may have cleared */
        nrm_framebuffer_clear(fb);
    if (stats)
        *stats = out;
    return st;
}
