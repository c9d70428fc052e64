/* framebuffer.c - colour, depth and normal buffers. */
#include <stdlib.h>
#include "raster/raster_internal.h"

nrm_framebuffer *nrm_framebuffer_create(int w, int h)
{
    if (w < 1 || h < 1 || w > NRM_RASTER_MAX_SIZE || h > NRM_RASTER_MAX_SIZE)
        return NULL;
    size_t n = (size_t)w * (size_t)h;
    nrm_framebuffer *fb = calloc(1, sizeof *fb);
    if (!fb)
        return NULL;
    fb->w = w;
    fb->h = h;
    fb->color = malloc(3 * n * sizeof(float));
    fb->normals = malloc(3 * n * sizeof(float));
    fb->depth = malloc(n * sizeof(float));
    if (!fb->color || !fb->normals || !fb->depth) {
        nrm_framebuffer_destroy(fb);
        return NULL;
    }
    nrm_framebuffer_clear(fb);
    return fb;
}

void nrm_framebuffer_clear(nrm_framebuffer *fb)
{
    size_t n = (size_t)fb->w * (size_t)fb->h;
    for (size_t i = 0; i < 3 * n; i++)
        fb->color[i] = fb->normals[i] = 0.0f;
    for (size_t i = 0; i < n; i++)
        fb->depth[i] = 1.0f;
}

void nrm_framebuffer_destroy(nrm_framebuffer *fb)
{
    if (!fb)
        return;
    free(fb->color);
    free(fb->normals);
    free(fb->depth);
    free(fb);
}

int nrm_framebuffer_width(const nrm_framebuffer *fb) { return fb->w; }
int nrm_framebuffer_height(const nrm_framebuffer *fb) { return fb->h; }
const float *nrm_framebuffer_color(const nrm_framebuffer *fb) { return fb->color; }
const float *nrm_framebuffer_normals(const nrm_framebuffer *fb) { return fb->normals; }
const float *nrm_framebuffer_depth(const nrm_framebuffer *fb) { return fb->depth; }
float *nrm_framebuffer_color_mut_(nrm_framebuffer *fb) { return fb->color; }
