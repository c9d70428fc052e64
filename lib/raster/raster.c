/* raster.c - nrm_render(): the vertex stage once, then one band of rows per
 * thread (C11 threads). */
#include <math.h>
#include <stdlib.h>
#include <threads.h>
#include "nrm/mat4.h"
#include "nrm/methods.h"
#include "raster/raster_internal.h"

#define MAX_THREADS 256

void nrm_render_projection(const nrm_scene *s, int w, int h, float proj[16])
{
    nrm_mat4_perspective(proj, s->camera.yfov, (float)w / (float)h, s->camera.znear, s->camera.zfar);
}

nrm_status nrm_render(const nrm_scene *s, const nrm_raster_options *o, nrm_framebuffer *fb, nrm_render_stats *stats)
{
    if (!s || !o || !fb || !s->has_camera || o->threads < 1 || o->threads > MAX_THREADS ||
        (!o->plan && !nrm_format_supports(o->kernel.format, o->kernel.method)))
        return NRM_E_ARG;
    float inv[16];
    if (!nrm_mat4_invert(inv, s->camera.view))
        return NRM_E_ARG;
    nrm_rtri_ *tris;
    size_t n;
    nrm_status st = nrm_raster_setup_(s, fb->w, fb->h, &tris, &n);
    if (st != NRM_OK)
        return st;
    nrm_render_stats out = {0};
    for (size_t i = 0; i < n; i++) /* triangles with a pixel row on screen */
        out.triangles_drawn += nrm_tri_first_row_(&tris[i]) <= nrm_tri_last_row_(&tris[i]) &&
                               nrm_tri_last_row_(&tris[i]) >= 0 && nrm_tri_first_row_(&tris[i]) < fb->h;
    int nt = o->threads < fb->h ? o->threads : fb->h;
    nrm_band_ bands[MAX_THREADS];
    thrd_t th[MAX_THREADS];
    nrm_vec3 eye = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    for (int i = 0; i < nt; i++)
        bands[i] = (nrm_band_){s, o, fb, tris, n, (int)((long)fb->h * i / nt), (int)((long)fb->h * (i + 1) / nt), eye, 0,
                               {0}, {0}, NRM_OK};
    int started = 0;
    for (; started < nt - 1; started++) /* the last band runs on this thread */
        if (thrd_create(&th[started], nrm_raster_band_, &bands[started]) != thrd_success)
            break;
    for (int i = started; i < nt; i++)
        nrm_raster_band_(&bands[i]);
    for (int i = 0; i < started; i++)
        thrd_join(th[i], NULL);
    free(tris);
    for (int i = 0; i < nt; i++) {
        out.pixels_shaded += bands[i].shaded;
        for (int c = 0; c < NRM_AUTO_MAX_CANDIDATES; c++) {
            out.auto_spans[c] += bands[i].auto_spans[c];
            out.auto_pixels[c] += bands[i].auto_pixels[c];
        }
        if (bands[i].status != NRM_OK)
            st = bands[i].status;
    }
    if (stats)
        *stats = out;
    return st;
}
