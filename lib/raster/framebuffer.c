/* framebuffer.c - depth, the colour and normal buffers a render asks for,
 * and the renders' scratch (raster_internal.h). */
#include <stdlib.h>
#include <string.h>
#include "raster/crew/crew.h"
#include "raster/raster_internal.h"

nrm_framebuffer *nrm_framebuffer_create_with(int w, int h, unsigned flags)
{
    if (w < 1 || h < 1 || w > NRM_RASTER_MAX_SIZE || h > NRM_RASTER_MAX_SIZE ||
        (flags & ~(unsigned)(NRM_FB_COLOR_FLOAT | NRM_FB_COLOR_SRGB8 | NRM_FB_NORMALS)) ||
        !(flags & (NRM_FB_COLOR_FLOAT | NRM_FB_COLOR_SRGB8)))
        return NULL;
    size_t n = (size_t)w * (size_t)h;
    nrm_framebuffer *fb = calloc(1, sizeof *fb);
    if (!fb)
        return NULL;
    fb->w = w;
    fb->h = h;
    fb->flags = flags;
    int ok = (fb->depth = malloc(n * sizeof(float))) != NULL;
    if (flags & NRM_FB_COLOR_FLOAT) ok &= (fb->color = malloc(3 * n * sizeof(float))) != NULL;
    if (flags & NRM_FB_COLOR_SRGB8)
        ok &= (fb->srgb = malloc(3 * n)) != NULL && (fb->lut = malloc(sizeof *fb->lut)) != NULL && nrm_srgb_lut_init_(fb->lut);
    if (flags & NRM_FB_NORMALS) ok &= (fb->normals = malloc(3 * n * sizeof(float))) != NULL;
    if (!ok) {
        nrm_framebuffer_destroy(fb);
        return NULL;
    }
    nrm_framebuffer_clear(fb);
    return fb;
}

nrm_framebuffer *nrm_framebuffer_create(int w, int h)
{
    return nrm_framebuffer_create_with(w, h, NRM_FB_COLOR_FLOAT | NRM_FB_NORMALS);
}

void nrm_framebuffer_clear_rows_(nrm_framebuffer *fb, int r0, int r1)
{
    size_t a = (size_t)r0 * (size_t)fb->w, n = (size_t)(r1 - r0 + 1) * (size_t)fb->w;
    if (fb->color) memset(fb->color + 3 * a, 0, 3 * n * sizeof(float)); /* all-zero bits are 0.0f */
    if (fb->normals) memset(fb->normals + 3 * a, 0, 3 * n * sizeof(float));
    if (fb->srgb) memset(fb->srgb + 3 * a, 0, 3 * n);
    /* depth 1, sixteen at a time: a loop of a fixed count, which gcc stores
     * in vectors at -O2 (it leaves a plain float fill loop scalar; copying a
     * block of ones along instead took three times as long: `make bench`'s
     * frames) */
    float *d = fb->depth + a;
    size_t i = 0;
    for (; i + 16 <= n; i += 16)
        for (int k = 0; k < 16; k++)
            d[i + k] = 1.0f;
    for (; i < n; i++)
        d[i] = 1.0f;
}

void nrm_framebuffer_clear(nrm_framebuffer *fb) { nrm_framebuffer_clear_rows_(fb, 0, fb->h - 1); }

void nrm_framebuffer_destroy(nrm_framebuffer *fb)
{
    if (!fb)
        return;
    free(fb->color);
    free(fb->normals);
    free(fb->srgb);
    free(fb->lut);
    free(fb->depth);
    nrm_crew_destroy_(fb->crew);
    free(fb->frame);
    for (int i = 0; i < NRM_SCR_COUNT_; i++)
        free(fb->scratch[i].p);
    for (int b = 0; b < NRM_RASTER_MAX_THREADS_; b++)
        for (int i = 0; i < NRM_BAND_SCR_COUNT_; i++)
            free(fb->band_scratch[b][i].p);
    for (int b = 0; b < NRM_RASTER_SETUP_COPIES_; b++)
        for (int i = 0; i < NRM_SCR_COUNT_; i++)
            free(fb->setup_scratch[b][i].p);
    free(fb);
}

void *nrm_scratch_reserve_(nrm_scratch_ *s, size_t n)
{
    if (n <= s->cap)
        return s->p;
    size_t cap = s->cap + s->cap / 2 > n ? s->cap + s->cap / 2 : n; /* grow by half at least: few reallocs */
    void *p = realloc(s->p, cap);
    if (!p)
        return NULL;
    s->p = p;
    s->cap = cap;
    return p;
}

void *nrm_scratch_reserve64_(nrm_scratch_ *s, size_t n)
{
    unsigned char *p = nrm_scratch_reserve_(s, n + 63);
    return p ? p + (-(uintptr_t)p & 63) : NULL;
}

int nrm_framebuffer_width(const nrm_framebuffer *fb) { return fb->w; }
int nrm_framebuffer_height(const nrm_framebuffer *fb) { return fb->h; }
const float *nrm_framebuffer_color(const nrm_framebuffer *fb) { return fb->color; }
const uint8_t *nrm_framebuffer_srgb8(const nrm_framebuffer *fb) { return fb->srgb; }
const float *nrm_framebuffer_normals(const nrm_framebuffer *fb) { return fb->normals; }
const float *nrm_framebuffer_depth(const nrm_framebuffer *fb) { return fb->depth; }
float *nrm_framebuffer_color_for_writing(nrm_framebuffer *fb) { return fb->color; }
