/* flush.c - the output stage for one band: its queue shaded (5_shade, in
 * SIMD blocks), then each pixel's normal, linear colour and sRGB bytes
 * stored where the framebuffer keeps them, in the order the pixels came. */
#include "raster/6_output/srgb_rgb8.h"
#include "raster/raster_internal.h"

void nrm_defer_flush_(nrm_band_ *b)
{
    nrm_shade_batch_ *q = b->queue;
    if (q->n == 0)
        return;
    size_t n = q->n, padded = (n + 15) & ~(size_t)15;
    for (size_t i = n; i < padded; i++) { /* benign padding: a unit normal, a point on the far side */
        q->nx[i] = 0; q->ny[i] = 0; q->nz[i] = 1;
        q->qx[i] = 0; q->qy[i] = 0; q->qz[i] = 0; q->qw[i] = 1;
    }
    q->n = padded;
    nrm_shade_batch_on_(b->path, &b->prm, q);
    nrm_framebuffer *fb = b->fb;
    if (fb->normals)
        for (size_t i = 0; i < n; i++) {
            float *no = fb->normals + 3 * (size_t)(q->px[i] & NRM_PX_INDEX_);
            no[0] = q->nx[i]; no[1] = q->ny[i]; no[2] = q->nz[i];
        }
    if (fb->color)
        for (size_t i = 0; i < n; i++) {
            float *c = fb->color + 3 * (size_t)(q->px[i] & NRM_PX_INDEX_);
            c[0] = q->r[i]; c[1] = q->g[i]; c[2] = q->b[i];
        }
    if (fb->srgb)
        nrm_srgb_rgb8_(b->path, fb->lut, q->r, q->g, q->b, q->px, n, fb->srgb);
    q->n = 0;
}
