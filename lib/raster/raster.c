/* raster.c - nrm_render(): the vertex stage once, then one band a thread
 * (C11 threads, which the framebuffer keeps between frames: crew.h), each
 * band taking the next strip of STRIP_ROWS rows that no band has taken, so
 * that the threads share the work evenly whatever the scene's layout and
 * however fast each core runs.  A strip's pixels depend
 * on nothing but its triangles, in scene order: the image is the same
 * whichever band draws it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nrm/mat4.h"
#include "nrm/methods.h"
#include "raster/crew.h"
#include "raster/raster_internal.h"

#define MAX_THREADS NRM_RASTER_MAX_THREADS_
#define STRIP_ROWS 16 /* rows a strip */

void nrm_render_projection(const nrm_scene *s, int w, int h, float proj[16])
{
    nrm_mat4_perspective(proj, s->camera.yfov, (float)w / (float)h, s->camera.znear, s->camera.zfar);
}

/* The rows triangle t covers on a screen of h rows, clipped; 0 if none. */
static int tri_rows(const nrm_rtri_ *t, int h, int32_t *r0, int32_t *r1)
{
    *r0 = t->row0 < 0 ? 0 : t->row0;
    *r1 = t->row1 > h - 1 ? h - 1 : t->row1;
    return *r0 <= *r1;
}

/* Each strip's triangles, in scene order (a counting sort): *bins lists them,
 * strip s's at [(*start)[s], (*start)[s + 1]); *drawn, those with a row on
 * screen. */
static nrm_status bin_triangles(nrm_framebuffer *fb, const nrm_rtri_ *tris, size_t n, int strips, size_t **start,
                                uint32_t **bins, size_t *drawn)
{
    int h = fb->h;
    size_t *st = nrm_scratch_reserve_(&fb->scratch[NRM_SCR_BIN_START_], ((size_t)strips + 1) * sizeof *st), total = 0;
    if (st)
        memset(st, 0, ((size_t)strips + 1) * sizeof *st);
    int32_t r0, r1;
    for (size_t i = 0; st && i < n; i++)
        if (tri_rows(&tris[i], h, &r0, &r1)) {
            ++*drawn;
            for (int32_t s = r0 / STRIP_ROWS; s <= r1 / STRIP_ROWS; s++)
                st[s + 1]++;
        }
    for (int s = 0; st && s < strips; s++)
        st[s + 1] += st[s];
    total = st ? st[strips] : 0;
    uint32_t *b = nrm_scratch_reserve_(&fb->scratch[NRM_SCR_BINS_], (total ? total : 1) * sizeof *b);
    size_t *cur = nrm_scratch_reserve_(&fb->scratch[NRM_SCR_BIN_CUR_], (size_t)strips * sizeof *cur);
    if (!st || !b || !cur)
        return NRM_E_NOMEM;
    memcpy(cur, st, (size_t)strips * sizeof *cur);
    for (size_t i = 0; i < n; i++)
        if (tri_rows(&tris[i], h, &r0, &r1))
            for (int32_t s = r0 / STRIP_ROWS; s <= r1 / STRIP_ROWS; s++)
                b[cur[s]++] = (uint32_t)i;
    *start = st;
    *bins = b;
    return NRM_OK;
}

static void band_job(void *bands, int worker, int workers)
{
    (void)workers;
    nrm_raster_band_((nrm_band_ *)bands + worker);
}

/* One chunk of triangles: binned, then drawn by nt bands (threads); into out. */
static nrm_status draw_chunk(const nrm_scene *s, const nrm_raster_options *o, nrm_framebuffer *fb, const nrm_rtri_ *tris,
                             size_t n, const nrm_shade_light_ *lights, nrm_vec3 eye, int clear, nrm_render_stats *out)
{
    int strips = (fb->h + STRIP_ROWS - 1) / STRIP_ROWS;
    int nt = o->threads < strips ? o->threads : strips;
    size_t *bin_start;
    uint32_t *bins;
    nrm_status st = bin_triangles(fb, tris, n, strips, &bin_start, &bins, &out->triangles_drawn);
    if (st != NRM_OK)
        return st;
    nrm_band_ bands[MAX_THREADS];
    atomic_int next_strip = 0;
    int fused = !o->plan && o->kernel.format == NRM_FORMAT_F32 && o->kernel.method.span == NRM_SPAN_NLERP &&
                nrm_shade_fuses_(o->kernel.method.norm);
    nrm_simd path = nrm_simd_best();
    nrm_queue_fn_ queue_kernel = nrm_queue_kernel_(path);
    for (int i = 0; i < nt; i++) {
        bands[i] = (nrm_band_){.opt = o, .fused = fused, .fb = fb, .tris = tris, .bins = bins, .bin_start = bin_start,
                               .path = path, .queue_kernel = queue_kernel, .strip_rows = STRIP_ROWS, .clear = clear, .index = i, .next_strip = &next_strip,
                               .status = NRM_OK};
        bands[i].prm = (nrm_shade_params_){{eye.x, eye.y, eye.z}, NULL, 0, lights, s->light_count};
    }
    nrm_crew_run_(&fb->crew, nt, band_job, bands); /* any count of bands draws every strip */
    for (int i = 0; i < nt; i++) {
        out->pixels_shaded += bands[i].shaded;
        out->pixels_passed += bands[i].passed;
        for (int c = 0; c < NRM_AUTO_MAX_CANDIDATES; c++) {
            out->auto_spans[c] += bands[i].auto_spans[c];
            out->auto_pixels[c] += bands[i].auto_pixels[c];
        }
        if (bands[i].status != NRM_OK)
            st = bands[i].status;
    }
    return st;
}

nrm_status nrm_render(const nrm_scene *s, const nrm_raster_options *o, nrm_framebuffer *fb, nrm_render_stats *stats)
{
    if (!s || !o || !fb || !s->has_camera || o->threads < 1 || o->threads > MAX_THREADS ||
        (!o->plan && !nrm_format_supports(o->kernel.format, o->kernel.method)) ||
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
    nrm_vec3 eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    nrm_render_stats out = {0};
    nrm_setup_cursor_ cur;
    nrm_raster_setup_begin_(s, fb->w, fb->h, &cur);
    nrm_status st = NRM_OK;
    int clear = o->clear; /* by the first chunk's bands */
    while (st == NRM_OK && !nrm_raster_setup_done_(s, &cur)) { /* chunk by chunk, in the scene's order */
        nrm_rtri_ *tris;
        size_t n;
        st = nrm_raster_setup_(s, fb, &cur, &tris, &n);
        if (st == NRM_OK && n > 0) {
            st = draw_chunk(s, o, fb, tris, n, lights, eye, clear, &out);
            clear = 0;
        }
    }
    if (st == NRM_OK && clear) /* nothing drawn */
        nrm_framebuffer_clear(fb);
    if (stats)
        *stats = out;
    return st;
}
